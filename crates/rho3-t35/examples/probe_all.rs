//! Exploration probe (temporary): completeness and counts of solve_all.
use rho3_t35::dk::{dk, Arm};
use rho3_t35::frame::ang_dist;
use rho3_t35::ik::{solve_all, IkParams};
use rho3_t35::*;

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
    }
    fn range(&mut self, a: f64, b: f64) -> f64 { a + (b - a) * self.next() }
}

fn main() {
    let n: usize = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(10000);
    let l7: f64 = std::env::args().nth(2).map(|s| s.parse().unwrap()).unwrap_or(80.0);
    let arm = Arm::new(&TARM_L { L1: 450.0, L2: 1150.0, L3: 350.0, L4: 41.0, L5: 1200.0, L6: 120.0, L7: l7, L8: 0.0 });
    let par = IkParams::from(&Limits::default());
    let mut rng = Lcg(7);
    let mut hist = [0usize; 20];
    let (mut missed, mut odd, mut unc, mut errs) = (0, 0, 0, 0);
    let t0 = std::time::Instant::now();
    let mut evals = 0u64; let (mut ch, mut sp, mut st) = (0u64, 0u64, 0u64); let mut chh = [0usize; 20];
    for _ in 0..n {
        let th: [f64; 6] = core::array::from_fn(|_| rng.range(-3.14159, 3.14159));
        let (f, _) = dk(&arm, &th);
        match solve_all(&arm, &par, &f, &[0.0; 6], 1.0) {
            Ok(all) => {
                hist[all.len()] += 1;
                evals += all.evaluations as u64; ch += all.charts as u64; sp += all.splits as u64; st += all.starts as u64; chh[(all.charts as usize).min(19)] += 1;
                if all.uncertain { unc += 1; }
                if all.len() % 2 == 1 { odd += 1; }
                let found = all.as_slice().iter().any(|s| (0..6).all(|k| ang_dist(s.theta[k], th[k]) < 1e-6));
                if !found {
                    missed += 1;
                    if missed <= 10 { eprintln!("missed {th:?} n={} unc={}", all.len(), all.uncertain); }
                }
            }
            Err(e) => { errs += 1; if errs <= 5 { eprintln!("err {e:?} for {th:?}"); } }
        }
    }
    let dt = t0.elapsed();
    println!("n={n} missed={missed} odd={odd} uncertain={unc} errs={errs} time/call={:.2} us evals/call={:.1}", dt.as_secs_f64() * 1e6 / n as f64, evals as f64 / n as f64);
    for (k, c) in hist.iter().enumerate() { if *c > 0 { print!("{k}:{c} "); } }
    println!();
    println!("charts/call={:.2} splits/call={:.1} starts/call={:.2}", ch as f64 / n as f64, sp as f64 / n as f64, st as f64 / n as f64);
    for (k, c) in chh.iter().enumerate() { if *c > 0 { print!("charts {k}:{c} "); } }
    println!();
}
