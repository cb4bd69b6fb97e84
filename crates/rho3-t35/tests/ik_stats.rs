//! Convergence statistics of the IK over 20,000 random poses per noise level, with bounds.
//! Run with `--nocapture` to see the histograms (the figures in docs/kinematics.md).
#![allow(clippy::needless_range_loop)]
// Test code: std's float methods check the core against an independent evaluation
// (clippy.toml refuses them in the numerics, issue 14).
#![allow(clippy::disallowed_methods)]

use rho3_t35::dk::dk;
use rho3_t35::ik::solve;
use rho3_t35::*;

#[path = "common/lcg.rs"]
mod lcg;
use lcg::Lcg;

struct Stats {
    fails: usize,
    other: usize,
    p50: usize,
    p99: usize,
    max: usize,
}

fn run(noise: f64, n: usize) -> Stats {
    let arm = fixtures::piap_arm();
    let par = Limits::default();
    let mut rng = Lcg(42);
    let mut hist = [0usize; 256];
    let (mut fails, mut other) = (0, 0);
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
                // The IK's stop (1e-9 mm in its own arithmetic) plus the rounding of
                // re-evaluating the result through the DK (as in roundtrip.rs).
                assert!(e <= 1e-9 + 1e-12, "pose error {e} mm for {th:?}");
                let d_sol: f64 = (0..6).map(|i| (s.theta[i] - old[i]).abs()).sum();
                let d_th: f64 = (0..6).map(|i| (th[i] - old[i]).abs()).sum();
                let dj = (0..6)
                    .map(|i| (s.theta[i] - th[i]).abs())
                    .fold(0.0f64, f64::max);
                // Another exact solution that is farther from the old values than the truth
                // (θ5 within 0.03 rad of 0 leaves θ4/θ6 to the singular rule).
                if dj > 1e-7 && th[4].abs() > 0.03 && d_sol > d_th {
                    other += 1;
                }
            }
            Err(_) => fails += 1,
        }
    }
    let (mut acc, mut p50, mut p99, mut max) = (0, 0, 0, 0);
    for (i, &h) in hist.iter().enumerate() {
        acc += h;
        if p50 == 0 && acc * 2 >= n - fails {
            p50 = i;
        }
        if p99 == 0 && acc * 100 >= (n - fails) * 99 {
            p99 = i;
        }
        if h > 0 {
            max = i;
        }
    }
    println!("noise ±{noise} rad: failures {fails}, other solution {other}, iterations p50 {p50} p99 {p99} max {max}, histogram {:?}", &hist[..=max]);
    Stats {
        fails,
        other,
        p50,
        p99,
        max,
    }
}

#[test]
fn iteration_counts_and_success_rates_stay_within_their_bounds() {
    const N: usize = 20_000;
    // Old values of a CP interpolation step and up: bounds are the measured figures plus margin.
    let s = run(0.001, N);
    assert!(
        s.fails == 0 && s.other <= 2 && s.p50 <= 3 && s.p99 <= 4,
        "±0.001"
    );
    let s = run(0.01, N);
    assert!(
        s.fails == 0 && s.other <= 15 && s.p50 <= 4 && s.p99 <= 6,
        "±0.01"
    );
    let s = run(0.03, N);
    assert!(s.fails == 0 && s.other <= 40 && s.p99 <= 8, "±0.03");
    // The bound: MAX_ITER from the old values, then MAX_ITER from the closed-form start.
    assert!(s.max <= 2 * Limits::default().max_iter as usize);
}
