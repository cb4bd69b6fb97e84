//! Property tests on the singular sets (issue 16) with round-number poses as a user types
//! them, on piap120 and on the eccentric arm with couplings, base, tool and PM_1 = −1: a
//! code-0 result is a true solution and is not farther from the old axes than the result
//! 1e-6 or 1e-3 mm away, and no reachable pose beside a set fails. Then firmware-like paths
//! through each set: RTRAN fed its own last result every 12 ms, no failure and no axis jump
//! larger than the path's own step.
#![allow(clippy::needless_range_loop)]
// Test code: std's float methods (clippy.toml refuses them in the numerics, issue 14).
#![allow(clippy::disallowed_methods)]

#[path = "common/lcg.rs"]
mod lcg;
#[path = "common/sets.rs"]
mod sets;

use proptest::prelude::*;
use rho3_t35::frame::{rot_oat, Frame};
use sets::*;

/// Deterministic runs: a fixed seed and no regression files.
fn fixed_seed(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x1634_1996),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// A code-0 result reproduces the pose to this (mm) ...
const TRUE_POS_MM: f64 = 2e-9;
/// ... and this (rad).
const TRUE_ROT_RAD: f64 = 1e-8;
/// The answer on a set may be at most this much farther than a neighbour's (degrees), the
/// criterion of issue 16's table. (How much farther scales with the offset, by the
/// conditioning of the axes the pose fixes: tests/singular_sets.rs bounds it on its poses;
/// here round joints near other singularities reach 9.5°/mm.)
const FARTHER_DEG: f64 = 0.5;
/// The neighbours' offsets along RKS x (mm).
const OFFSETS_MM: [f64; 2] = [1e-6, 1e-3];
/// Plain RTRAN, every solution's rank 0 and RTRAN in that configuration agree to this
/// (degrees): RTRAN may keep its fast path's Newton result where the others polish the root.
const SAME_DEG: f64 = 1e-7;

fn arm(i: usize) -> ArmCase {
    if i == 0 {
        piap120()
    } else {
        eccentric()
    }
}

fn field(v: &[f64]) -> [f64; 20] {
    let mut f = [0.0; 20];
    f[..v.len()].copy_from_slice(v);
    f
}

/// Checks pose `rk` (on a set, reachable) from old axes `old`: true, and not farther than its
/// neighbours, which must solve too.
fn check_on_set(a: &ArmCase, rk: &[f64; 6], old: &[f64; 20]) -> Result<(), TestCaseError> {
    let mut t = a.t35();
    let r = field(rk);
    let mut got = *old;
    let res = t.rtranp35(&r, &mut got, 1);
    prop_assert!(
        res.is_ok(),
        "{}: code {:?} at rk {rk:?} old {:?}",
        a.name,
        res,
        &old[..6]
    );
    let (dp, dr) = pose_error(&mut t, &got, rk);
    prop_assert!(
        dp <= TRUE_POS_MM && dr <= TRUE_ROT_RAD,
        "{}: not a solution ({dp} mm, {dr} rad) at rk {rk:?}",
        a.name
    );
    // One rule for all three (item 3): every solution's rank 0 and RTRAN in that rank's
    // configuration give plain RTRAN's answer.
    let mut sols = [[0.0; 20]; rho3_t35::ik::MAX_SOLUTIONS];
    let mut cfg = [rho3_t35::ik::Config::from_byte(0); rho3_t35::ik::MAX_SOLUTIONS];
    let mut free = [0u8; rho3_t35::ik::MAX_SOLUTIONS];
    let n = t.rtranp35_all_free(&r, old, &mut sols, &mut cfg, &mut free, 1);
    prop_assert!(
        matches!(n, Ok(k) if k >= 1),
        "{}: every solution gives {n:?} at rk {rk:?}",
        a.name
    );
    let mut by_cfg = *old;
    let rc = t.rtranp35_cfg(&r, &mut by_cfg, cfg[0], true, 1);
    prop_assert!(rc.is_ok(), "{}: --cfg {:?} gives {rc:?}", a.name, cfg[0]);
    for k in 0..6 {
        prop_assert!(
            (sols[0][k] - got[k]).abs() <= SAME_DEG && (by_cfg[k] - got[k]).abs() <= SAME_DEG,
            "{}: rk {rk:?} old {:?}: A{} rtran {} vs --all rank 0 {} vs --cfg {}",
            a.name,
            &old[..6],
            k + 1,
            got[k],
            sols[0][k],
            by_cfg[k]
        );
    }
    for dx in OFFSETS_MM {
        let mut nb = r;
        nb[0] += dx;
        let mut got_nb = *old;
        let rn = t.rtranp35(&nb, &mut got_nb, 1);
        prop_assert!(
            rn.is_ok(),
            "{}: {dx} mm beside rk {rk:?}: code {:?}",
            a.name,
            rn
        );
        let (d, dn) = (linf(&got, old), linf(&got_nb, old));
        prop_assert!(
            d <= dn + FARTHER_DEG,
            "{}: rk {rk:?} old {:?}: {d}° from old vs {dn}° {dx} mm beside",
            a.name,
            &old[..6]
        );
    }
    Ok(())
}

fn old_axes() -> impl Strategy<Value = [f64; 20]> {
    prop::array::uniform6(-180i32..=180).prop_map(|v| {
        let mut o = [0.0; 20];
        for i in 0..6 {
            o[i] = v[i] as f64;
        }
        o
    })
}

proptest! {
    #![proptest_config(fixed_seed(96))]

    /// The tool straight up or down, the flange on axis 1 at a round height and turn.
    #[test]
    fn axis1_set_round_poses(
        ai in 0usize..2,
        h10 in 140i32..=190,
        o in -180i32..=180,
        down in any::<bool>(),
        old in old_axes(),
    ) {
        let a = arm(ai);
        let r = rot_oat((o as f64).to_radians(), 0.0, if down { std::f64::consts::PI } else { 0.0 });
        let flange = Frame { r, p: [0.0, 0.0, a.l()[0] + 10.0 * h10 as f64] };
        let rk = a.rk_of_flange(&flange);
        check_on_set(&a, &rk, &old)?;
    }

    /// Round joints (multiples of 5°) with θ5 = 0, and with axes 1, 4, 6 in line.
    #[test]
    fn wrist_set_round_joints(
        ai in 0usize..2,
        j in prop::array::uniform6(-36i32..=36),
        both in any::<bool>(),
        up in any::<bool>(),
        old in old_axes(),
    ) {
        let a = arm(ai);
        let mut th: [f64; 6] = core::array::from_fn(|i| 5.0 * j[i] as f64);
        th[1] = th[1].clamp(-80.0, 80.0);
        th[2] = th[2].clamp(-120.0, 120.0);
        th[4] = 0.0;
        if both {
            let l = a.l();
            let s23 = if up { 1.0 } else { -1.0 };
            th[1] = ((l[2] - l[3] * s23) / l[1]).asin().to_degrees();
            th[2] = 90.0 * s23 - th[1];
        }
        let mk = field(&a.mk_of_dh(&th));
        let mut t = a.t35();
        let mut rk = [0.0; 20];
        t.vtranp35(&mk, &mut rk, 1).unwrap();
        let rk6: [f64; 6] = core::array::from_fn(|i| rk[i]);
        check_on_set(&a, &rk6, &old)?;
    }
}

/// One firmware-like path: RTRAN fed its own last result over the poses `rks` (12 ms apart),
/// from `start`. Returns the L∞ axis change of every step; fails on any code.
fn follow(a: &ArmCase, rks: &[[f64; 6]], start: &[f64; 20]) -> Vec<f64> {
    let mut t = a.t35();
    let mut mk = *start;
    let mut steps = Vec::new();
    for (k, rk) in rks.iter().enumerate() {
        let prev = mk;
        let r = field(rk);
        t.rtranp35(&r, &mut mk, 1).unwrap_or_else(|e| {
            panic!(
                "{}: step {k} fails with code {} at {rk:?}",
                a.name,
                e.code()
            )
        });
        let (dp, dr) = pose_error(&mut t, &mk, rk);
        assert!(
            dp <= TRUE_POS_MM && dr <= TRUE_ROT_RAD,
            "{}: step {k} not a solution ({dp} mm, {dr} rad)",
            a.name
        );
        if k > 0 {
            steps.push(linf(&mk, &prev));
        }
    }
    steps
}

/// The pose of DH joints `th` (degrees).
fn pose_of(a: &ArmCase, th: &[f64; 6]) -> [f64; 6] {
    let mut t = a.t35();
    let mk = field(&a.mk_of_dh(th));
    let mut rk = [0.0; 20];
    t.vtranp35(&mk, &mut rk, 1).unwrap();
    core::array::from_fn(|i| rk[i])
}

/// A joint path through θ5 = 0 (exactly at one step) and, with `both`, through the pose with
/// axes 1, 4 and 6 in line. Returns the largest step's axis change over the path's own
/// largest step (machine axes of its generating joints).
///
/// At the crossing RTRAN returns the continuum's member nearest the last result, which is at
/// most the path's own step s away (the path's member is a candidate); the step after it is
/// then at most s + 2s. So the ratio is at most 3, and 1 where the nearest member is the
/// path's own (θ4 and θ6 changing alike).
fn joint_path(a: &ArmCase, both: bool, w4: f64, w6: f64) -> f64 {
    let l = a.l();
    let n = 81;
    let mut ths = Vec::new();
    for k in 0..n {
        let s = k as f64 - 40.0; // step 40 is on the set
        let mut th = [
            20.0 + 0.3 * s,
            30.0 - 0.2 * s,
            -40.0 + 0.25 * s,
            10.0 + w4 * s,
            0.5 * s,
            -30.0 + w6 * s,
        ];
        if both {
            // θ2 + θ3 = 90° and W on axis 1 at step 40; the arm moving through it.
            let t2 = ((l[2] - l[3]) / l[1]).asin().to_degrees();
            th[1] = t2 + 0.1 * s;
            th[2] = 90.0 - t2 - 0.05 * s;
        }
        ths.push(th);
    }
    let rks: Vec<[f64; 6]> = ths.iter().map(|th| pose_of(a, th)).collect();
    let start = field(&a.mk_of_dh(&ths[0]));
    let steps = follow(a, &rks, &start);
    // The path's own step: the largest machine-axis change between its generating joints.
    let own = (1..n)
        .map(|k| linf(&a.mk_of_dh(&ths[k]), &a.mk_of_dh(&ths[k - 1])))
        .fold(0.0, f64::max);
    let worst = steps.iter().fold(0.0f64, |m, s| m.max(*s));
    println!(
        "{} (both {both}, θ4 {w4}°/step, θ6 {w6}°/step): largest step {worst:.4}°, the path's own {own:.4}°",
        a.name
    );
    worst / own
}

#[test]
fn firmware_paths_through_the_wrist_set() {
    for ai in 0..2 {
        let a = arm(ai);
        // θ4 and θ6 changing alike: without couplings the nearest member is the path's own,
        // no larger step (with F1..F3 "alike" in DH is not alike in machine axes).
        let r = joint_path(&a, false, 0.4, 0.4);
        let cap = if ai == 0 { 1.0 + 1e-9 } else { 3.0 };
        assert!(r <= cap, "{}: a step {r} times the path's own", a.name);
        // At different speeds, and through axes 1, 4, 6 in line: at most 3 times (the bound).
        for (both, w4, w6) in [(false, 0.6, -0.2), (true, 0.4, 0.3), (true, 0.2, 0.2)] {
            let r = joint_path(&a, both, w4, w6);
            assert!(r <= 3.0, "{}: a step {r} times the path's own", a.name);
        }
    }
}

#[test]
fn firmware_path_through_the_axis1_set() {
    // The tool straight down, the flange moving along x through axis 1 at 500 mm/s (6 mm
    // every 12 ms), exactly on axis 1 at step 25, turning about z at 30°/s.
    for ai in 0..2 {
        let a = arm(ai);
        let h = a.l()[0] + 1800.0;
        let rks: Vec<[f64; 6]> = (0..51)
            .map(|k| {
                let s = k as f64 - 25.0;
                let r = rot_oat((0.36 * s).to_radians(), 0.0, std::f64::consts::PI);
                a.rk_of_flange(&Frame {
                    r,
                    p: [6.0 * s, 0.0, h],
                })
            })
            .collect();
        let mut t = a.t35();
        let mut start = field(&[0.0, 0.0, 0.0, 0.0, 90.0, 0.0]);
        t.rtranp35(&field(&rks[0]), &mut start, 1).unwrap();
        let steps = follow(&a, &rks, &start);
        // No spike at the crossing: no step larger than twice the largest step away from it.
        let away = steps
            .iter()
            .enumerate()
            .filter(|(k, _)| !(22..=27).contains(k))
            .map(|(_, s)| *s)
            .fold(0.0, f64::max);
        for (k, s) in steps.iter().enumerate() {
            assert!(
                *s <= 2.0 * away + 1e-6,
                "{}: step {} changes the axes by {s}° (largest away from axis 1: {away}°)",
                a.name,
                k + 1
            );
        }
    }
}
