use rho3_trafo::dk::{dk, Arm};
use rho3_trafo::ik::{solve, IkParams};
use rho3_trafo::*;

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

#[test]
fn probe() {
    let arm = Arm::new(&TARM_L {
        L1: 450.0,
        L2: 1150.0,
        L3: 350.0,
        L4: 41.0,
        L5: 1200.0,
        L6: 120.0,
        L7: 80.0,
        L8: 0.0,
    });
    let par = IkParams {
        tol_pos: 1e-9,
        eps_wrist: 1e-14,
        eps_axis1: 1e-11,
        eps_axis2: 1e-6,
        eps_stretched: 1e-12,
        eps_folded: 1e-12,
        max_iter: 30,
    };
    for &noise in &[0.001, 0.03, 0.3, 1.0] {
        let mut rng = Lcg(42);
        let mut hist = [0usize; 32];
        let mut fails = 0;
        let mut wrong = 0;
        let n = 20000;
        for _ in 0..n {
            let th = [
                rng.range(-3.1, 3.1),
                rng.range(-1.2, 1.2),
                rng.range(-1.5, 1.5),
                rng.range(-3.1, 3.1),
                rng.range(-2.5, 2.5),
                rng.range(-3.1, 3.1),
            ];
            let old: [f64; 6] = core::array::from_fn(|i| th[i] + rng.range(-noise, noise));
            let (f, _) = dk(&arm, &th);
            match solve(&arm, &par, &f, &old) {
                Ok(s) => {
                    hist[s.iterations as usize] += 1;
                    let (g, _) = dk(&arm, &s.theta);
                    let e = ((g.p[0] - f.p[0]).powi(2)
                        + (g.p[1] - f.p[1]).powi(2)
                        + (g.p[2] - f.p[2]).powi(2))
                    .sqrt();
                    if e > 1e-9 {
                        wrong += 1;
                        if wrong < 4 {
                            println!(
                                "WRONG th {:?} sol {:?} it {} err {} dk {}",
                                th, s.theta, s.iterations, s.error, e
                            );
                        }
                    }
                }
                Err(x) => {
                    fails += 1;
                    if fails < 12 && noise == 0.03 {
                        let a = rho3_trafo::dk::ArmSinCos::new(th[0], th[1], th[2]);
                        let w = rho3_trafo::dk::wrist_point(&arm, &a);
                        println!(
                            "FAIL {:?} rxy {:.3} th3+g {:.4} th5 {:.4} dth {:?}",
                            x,
                            (w[0] * w[0] + w[1] * w[1]).sqrt(),
                            th[2] + arm.gamma,
                            th[4],
                            core::array::from_fn::<f64, 6, _>(|i| old[i] - th[i])
                        );
                    }
                }
            }
        }
        let mut acc = 0;
        let mut p50 = 0;
        let mut p99 = 0;
        for (i, &h) in hist.iter().enumerate() {
            acc += h;
            if p50 == 0 && acc * 2 >= n {
                p50 = i;
            }
            if p99 == 0 && acc * 100 >= n * 99 {
                p99 = i;
            }
        }
        println!(
            "noise {noise}: fails {fails} wrong {wrong} p50 {p50} p99 {p99} hist {:?}",
            &hist[..20]
        );
    }
}
