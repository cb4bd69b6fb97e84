//! RTRANP35 returns the nearest solution from any old values: on 10,000 poses for each of
//! old values within ±1°, ±5°, ±20°, ±60° of a solution and uniform over the axis ranges,
//! RTRAN converges on every reachable pose and its result equals the nearest member of
//! `rtran_all` (every solution, sorted by the documented metric). Run with `--nocapture`
//! for the fast-path share and the iteration figures quoted in docs/kinematics.md.
#![allow(clippy::needless_range_loop)]

use rho3_t35::*;

#[path = "common/lcg.rs"]
mod lcg;
use lcg::Lcg;

/// Poses per old-value set.
const POSES: usize = 10_000;
/// Agreement of RTRAN with the nearest member of `rtran_all` (degrees): both are polished by
/// the same Newton iteration to 1e-9 mm, which fixes the axes to about 1e-9° away from
/// singular poses.
const TOL_DEG: f64 = 1e-7;
/// Near a singular pose 1e-9 mm fixes the axes less tightly: there the two results must
/// agree to this fraction of the distance to the next solution (dimensionless).
const TOL_REL_GAP: f64 = 1e-3;

/// A demanding machine data: negative PM_1, all couplings, base and tool offsets, 8 axes.
fn t35_ext() -> T35 {
    let mut tran = TTRAN::t35(
        [450.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 80.0],
        [0.1, -0.05, 0.02, 1.0],
        -1,
        8,
    );
    tran.RK_OFFSET = [1200.0, -350.0, 150.0, 30.0, 4.0, -2.5];
    tran.FLANSCH_KORR = [20.0, 10.0, 180.0, 15.0, -30.0, 45.0];
    let mut t = T35::default();
    t.trafo_init35(&tran, 1).unwrap();
    t
}

struct Outcome {
    fallbacks: usize,
    local: usize,
    max_iter: i16,
}

fn run(noise_deg: Option<f64>, seed: u64) -> Outcome {
    let mut t = t35_ext();
    let mut rng = Lcg(seed);
    let (mut fallbacks, mut local, mut max_iter) = (0, 0, 0i16);
    let mut out = [[0.0; 20]; ik::MAX_SOLUTIONS];
    let mut cfg = [ik::Config::from_byte(0); ik::MAX_SOLUTIONS];
    for case in 0..POSES {
        let mut mk = [0.0; 20];
        for i in 0..6 {
            mk[i] = rng.range(-180.0, 180.0);
        }
        mk[6] = 12.5;
        mk[7] = -3.0;
        let mut rk = [0.0; 20];
        t.vtranp35(&mk, &mut rk, 1).unwrap();
        let mut old = [0.0; 20];
        for i in 0..6 {
            old[i] = match noise_deg {
                Some(n) => mk[i] + rng.range(-n, n),
                None => rng.range(-180.0, 180.0),
            };
        }
        let mut got = old;
        let iters = t.rtranp35(&rk, &mut got, 1).unwrap_or_else(|e| {
            panic!("case {case}: {e} for mk {:?} old {:?}", &mk[..6], &old[..6])
        });
        max_iter = max_iter.max(iters);
        let n = t.rtranp35_all(&rk, &old, &mut out, &mut cfg, 1).unwrap();
        assert!(n >= 1, "case {case}: no solution");
        let want = &out[0];
        let linf =
            |a: &[f64; 20], b: &[f64; 20]| (0..8).fold(0.0f64, |m, i| m.max((a[i] - b[i]).abs()));
        let gap = if n > 1 {
            linf(&out[0], &out[1])
        } else {
            f64::INFINITY
        };
        let tol = TOL_DEG.max(TOL_REL_GAP * gap);
        for i in 0..8 {
            assert!(
                (got[i] - want[i]).abs() <= tol,
                "case {case} axis {}: RTRAN {} vs nearest {} (old {:?}, all {:?})",
                i + 1,
                got[i],
                want[i],
                &old[..6],
                &out[..n].iter().map(|o| o[..6].to_vec()).collect::<Vec<_>>()
            );
        }
        // The metric is the documented one: nothing in the set is nearer than the result.
        let d = |m: &[f64; 20]| {
            let a: [f64; 6] = core::array::from_fn(|i| m[i].to_radians());
            let b: [f64; 6] = core::array::from_fn(|i| old[i].to_radians());
            axis_distance(&a, &b)
        };
        for k in 1..n {
            assert!(
                !nearer(d(&out[k]), d(&got)),
                "case {case}: solution {k} is nearer"
            );
        }
        let (_, _, path) = t.slot(1).unwrap().rtran_path(&rk, &old).unwrap();
        match path {
            RtranPath::Fallback => fallbacks += 1,
            RtranPath::LocalRoot => local += 1,
            RtranPath::Fast => {}
        }
    }
    Outcome {
        fallbacks,
        local,
        max_iter,
    }
}

#[test]
fn nearest_from_old_values_within_a_tenth_deg() {
    let o = run(Some(0.1), 9);
    println!("±0.1°: of {POSES}, {} proven by a local chart, {} fell back to solve_all; max {} iterations", o.local, o.fallbacks, o.max_iter);
}

#[test]
fn nearest_from_old_values_within_cp_step() {
    let o = run(Some(0.57), 10);
    println!("±0.57°: of {POSES}, {} proven by a local chart, {} fell back to solve_all; max {} iterations", o.local, o.fallbacks, o.max_iter);
}

#[test]
fn nearest_from_old_values_within_1_deg() {
    let o = run(Some(1.0), 11);
    println!(
        "±1°: of {POSES}, {} proven by a local chart, {} fell back to solve_all; max {} iterations",
        o.local, o.fallbacks, o.max_iter
    );
}

#[test]
fn nearest_from_old_values_within_5_deg() {
    let o = run(Some(5.0), 12);
    println!(
        "±5°: of {POSES}, {} proven by a local chart, {} fell back to solve_all; max {} iterations",
        o.local, o.fallbacks, o.max_iter
    );
}

#[test]
fn nearest_from_old_values_within_20_deg() {
    let o = run(Some(20.0), 13);
    println!("±20°: of {POSES}, {} proven by a local chart, {} fell back to solve_all; max {} iterations", o.local, o.fallbacks, o.max_iter);
}

#[test]
fn nearest_from_old_values_within_60_deg() {
    let o = run(Some(60.0), 14);
    println!("±60°: of {POSES}, {} proven by a local chart, {} fell back to solve_all; max {} iterations", o.local, o.fallbacks, o.max_iter);
}

#[test]
fn nearest_from_old_values_anywhere() {
    let o = run(None, 15);
    println!("uniform: of {POSES}, {} proven by a local chart, {} fell back to solve_all; max {} iterations", o.local, o.fallbacks, o.max_iter);
}
