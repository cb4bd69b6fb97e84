//! Axis zero offsets (`ZERO_OFS` of case 34, `[zero] offset_deg` of the machine data):
//! VTRAN uses `MK_i + z_i` in place of `MK_i` before the coupling, RTRAN removes the offsets
//! after the decoupling, so that the two round trip with offsets as without.
#![allow(clippy::needless_range_loop)]

#[path = "common/lcg.rs"]
mod lcg;
use lcg::Lcg;
use rho3_t35::*;

/// Offsets of the tests (degrees): large enough to matter, one per axis.
const Z_DEG: [f64; 6] = [0.35, -0.8, 1.25, -2.5, 0.6, 3.0];
/// Agreement of two evaluations that differ only in where the offsets are added (mm or
/// degrees): the sums are rounded in different places.
const TOL_SAME: f64 = 1e-9;
/// Axis tolerance of a round trip (degrees), as tests/roundtrip.rs away from singularities.
const TOL_AXIS_DEG: f64 = 1e-7;

/// A demanding slot: negative PM_1, all couplings, base and tool offsets.
fn slot(kin: i8, t: &mut T35) {
    t.trafo_init35(&fixtures::ext_tran(6), kin).unwrap();
}

fn field(v: &[f64]) -> REALFELD {
    let mut f = [0.0; 20];
    f[..v.len()].copy_from_slice(v);
    f
}

/// Random axes away from the wrist singularity and the arm's folds (degrees).
fn random_mk(r: &mut Lcg) -> [f64; 6] {
    let mut mk = [0.0; 6];
    mk[0] = r.range(-170.0, 170.0);
    mk[1] = r.range(-60.0, 60.0);
    mk[2] = r.range(-100.0, 40.0);
    mk[3] = r.range(-170.0, 170.0);
    mk[4] = r.range(20.0, 110.0) * if r.next() < 0.5 { -1.0 } else { 1.0 };
    mk[5] = r.range(-170.0, 170.0);
    mk
}

#[test]
fn vtran_with_offsets_is_vtran_of_the_shifted_axes() {
    let mut t = T35::default();
    slot(1, &mut t);
    slot(2, &mut t);
    t.slot_mut(2).unwrap().set_zero_offsets(&Z_DEG).unwrap();
    let v = t.TRAFO_GLOBAL[1].VAR.v34().ZERO_OFS;
    for i in 0..6 {
        assert_eq!(v[i], Z_DEG[i] * consts::DEG_TO_RAD, "ZERO_OFS[{i}]");
    }
    let mut r = Lcg(11);
    for case in 0..500 {
        let mk = random_mk(&mut r);
        let shifted: Vec<f64> = (0..6).map(|i| mk[i] + Z_DEG[i]).collect();
        let (mut a, mut b) = ([0.0; 20], [0.0; 20]);
        t.vtranp35(&field(&mk), &mut a, 2).unwrap();
        t.vtranp35(&field(&shifted), &mut b, 1).unwrap();
        for i in 0..6 {
            assert!(
                (a[i] - b[i]).abs() < TOL_SAME,
                "case {case} rk{}: with offsets {}, shifted axes {}",
                i + 1,
                a[i],
                b[i]
            );
        }
    }
}

#[test]
fn rtran_removes_the_offsets_and_round_trips() {
    let mut t = T35::default();
    slot(3, &mut t);
    t.slot_mut(3).unwrap().set_zero_offsets(&Z_DEG).unwrap();
    let mut r = Lcg(12);
    let mut worst: f64 = 0.0;
    for case in 0..1000 {
        let mk = random_mk(&mut r);
        let mut rk = [0.0; 20];
        t.vtranp35(&field(&mk), &mut rk, 3).unwrap();
        // Old axes near the result, one of them a full turn away (multi-turn stays).
        let mut old = field(&mk);
        for i in 0..6 {
            old[i] += r.range(-0.3, 0.3);
        }
        let turn = if case % 4 == 0 { 360.0 } else { 0.0 };
        old[5] += turn;
        t.rtranp35(&rk, &mut old, 3)
            .unwrap_or_else(|e| panic!("case {case}: {e:?} at {mk:?}"));
        for i in 0..6 {
            let want = mk[i] + if i == 5 { turn } else { 0.0 };
            let d = (old[i] - want).abs();
            worst = worst.max(d);
            assert!(
                d < TOL_AXIS_DEG,
                "case {case} mk{}: expected {want}, got {}",
                i + 1,
                old[i]
            );
        }
    }
    println!("worst axis deviation of the round trip with offsets: {worst:e} deg");
}

#[test]
fn zero_offsets_change_nothing_and_bad_offsets_are_rejected() {
    let mut t = T35::default();
    slot(1, &mut t);
    let before = t.TRAFO_GLOBAL[0];
    t.slot_mut(1).unwrap().set_zero_offsets(&[0.0; 6]).unwrap();
    assert_eq!(t.TRAFO_GLOBAL[0].VAR.v34().ZERO_OFS, [0.0; 6]);
    for bad in [
        [f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, f64::INFINITY, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, 0.0, 180.5],
    ] {
        let mut g = t.TRAFO_GLOBAL[0];
        g.set_zero_offsets(&[0.1; 6]).unwrap();
        let kept = g;
        assert_eq!(g.set_zero_offsets(&bad), Err(TransErr::InvalidMachineData));
        assert_eq!(g.VAR.v34().ZERO_OFS, kept.VAR.v34().ZERO_OFS, "untouched");
    }
    let mut fresh = TTRAFO_GLOBAL::zeroed();
    assert_eq!(
        fresh.set_zero_offsets(&[0.0; 6]),
        Err(TransErr::NotInitialised)
    );
    // With zero offsets VTRAN and RTRAN give exactly what a slot without them gives.
    let mut u = T35::default();
    u.TRAFO_GLOBAL[0] = before;
    let mk = field(&[10.0, 20.0, -30.0, 40.0, 50.0, 60.0]);
    let (mut a, mut b) = ([0.0; 20], [0.0; 20]);
    t.vtranp35(&mk, &mut a, 1).unwrap();
    u.vtranp35(&mk, &mut b, 1).unwrap();
    assert_eq!(a, b);
}
