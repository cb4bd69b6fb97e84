//! Property: over arbitrary inputs — any f64 bit pattern (NaN, ±Inf, subnormals, 1e308),
//! values near and beyond the domain's bounds, reachable poses with arbitrary old values —
//! every `RTRANP35` and `VTRANP35` result is either
//!
//! - a failure that leaves the output bit-identical, or
//! - a success that is true: finite, and the pose of an independent DH product
//!   (`rho3_bench::oracle`) within its tolerance; for RTRAN also VTRAN of the result gives
//!   the target pose within that tolerance, and every axis is within ±180° of its old value.
//!
//! Fixed seed, no regression files. Two slots: the coupled piap_ext record and piap120.
//! 30,000 cases with `cargo test --release -p rho3-t35-tests --test true_or_untouched`,
//! 10,000 in the debug suite.
// Test code: std's float methods check the core against an independent evaluation
// (clippy.toml refuses them in the numerics, issue 14).
#![allow(clippy::disallowed_methods)]

use proptest::prelude::*;
use rho3_bench::oracle::{rot_oat_deg, Model};
use rho3_t35::{REALFELD, T35, TTRAN};

/// `cases` in release builds; a third of them in the debug suite (`cargo test --workspace`),
/// where each case costs about ten times more.
fn fixed_seed(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases: if cfg!(debug_assertions) {
            cases / 3
        } else {
            cases
        },
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x7435_0014),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

fn records() -> [TTRAN; 2] {
    let mut ext = TTRAN::t35(
        [450.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 80.0],
        [0.1, -0.05, 0.02, 1.0],
        -1,
        8,
    );
    ext.RK_OFFSET = [1200.0, -350.0, 150.0, 30.0, 4.0, -2.5];
    ext.FLANSCH_KORR = [20.0, 10.0, 180.0, 30.0, 45.0, -60.0];
    let p120 = TTRAN::t35(
        [0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0],
        [0.0; 4],
        1,
        6,
    );
    [ext, p120]
}

fn setup() -> (T35, [Model; 2]) {
    let r = records();
    let mut t35 = T35::default();
    t35.trafo_init35(&r[0], 1).unwrap();
    t35.trafo_init35(&r[1], 2).unwrap();
    (t35, [Model::new(&r[0]), Model::new(&r[1])])
}

/// Any double: raw bits, the special values, the bounds and their neighbours, plain values.
fn any_double() -> impl Strategy<Value = f64> {
    let next = |x: f64| f64::from_bits(x.to_bits() + 1);
    prop_oneof![
        3 => any::<u64>().prop_map(f64::from_bits),
        2 => proptest::num::f64::ANY,
        2 => prop::sample::select(vec![
            0.0, -0.0, f64::MIN_POSITIVE, 5e-324, -5e-324, f64::MAX, f64::MIN, 1e300, -1e18,
            1e6, -1e6, next(1e6), -next(1e6), 1e5, next(1e5), -next(1e5), 180.0, -180.0, 90.0,
        ]),
        4 => -1e6..1e6f64,
        6 => -400.0..400.0f64,
    ]
}

fn field(s: impl Strategy<Value = f64>) -> impl Strategy<Value = REALFELD> {
    proptest::array::uniform20(s)
}

proptest! {
    #![proptest_config(fixed_seed(20_000))]

    #[test]
    fn arbitrary_inputs_give_a_truth_or_nothing(
        kin in 1i8..=2,
        a in field(any_double()),
        b in field(any_double()),
        reach in any::<bool>(),
    ) {
        let (mut t35, models) = setup();
        let m = &models[rho3_t35::kin_index(kin).unwrap()];
        // VTRAN of a, old O, A, T from b.
        let mut out = b;
        let code = t35.vtranp35(&a, &mut out, kin).err().map_or(0, |e| e.code());
        prop_assert!(code != 13);
        if let Err(why) = m.check_vtran(&a, &b, &out, code) {
            return Err(TestCaseError::fail(format!("VTRAN code {code}: {why}\n a {a:?}\n b {b:?}")));
        }
        // RTRAN: the target is a, or (reach) the pose of a as joints; the old axes are b.
        let mut target = a;
        if reach && code == 0 {
            target[..6].copy_from_slice(&out[..6]);
        }
        let mut back = b;
        let code = t35.rtranp35(&target, &mut back, kin).err().map_or(0, |e| e.code());
        if let Err(why) = m.check_rtran(&target, &b, &back, code) {
            return Err(TestCaseError::fail(format!("RTRAN code {code}: {why}\n rk {target:?}\n old {b:?}")));
        }
        if code == 0 {
            // … and the core's own VTRAN of the result gives the target pose (old O, A, T 0:
            // the target's own may lie at the domain's edge, where VTRAN's result would not).
            let mut again = [0.0; 20];
            t35.vtranp35(&back, &mut again, kin).unwrap();
            let (tp, tr) = m.tolerance(&back[..6]);
            let ep = (0..3).map(|i| (again[i] - target[i]).powi(2)).sum::<f64>().sqrt();
            let (ra, rt) = (rot_oat_deg(again[3], again[4], again[5]), rot_oat_deg(target[3], target[4], target[5]));
            let er = (0..9).map(|k| (ra[k / 3][k % 3] - rt[k / 3][k % 3]).abs()).fold(0.0, f64::max);
            prop_assert!(ep <= tp && er <= tr, "VTRAN(RTRAN) off by {ep:e} mm, {er:e}\n rk {target:?}\n old {b:?}");
        }
    }
}

/// An old value for a true joint `j`: near, a few degrees off, whole turns off (multi-turn
/// up to the domain), far off, or any double.
fn old_of(j: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => (-0.6..0.6f64).prop_map(move |d| j + d),
        2 => (-60.0..60.0f64).prop_map(move |d| j + d),
        2 => (-2777i32..=2777, -0.6..0.6f64).prop_map(move |(k, d)| j + 360.0 * k as f64 + d),
        1 => (-180.0..180.0f64).prop_map(move |d| j + d),
        1 => any_double(),
    ]
}

proptest! {
    #![proptest_config(fixed_seed(10_000))]

    #[test]
    fn reachable_poses_with_arbitrary_old_values(
        kin in 1i8..=2,
        (j, old) in proptest::array::uniform6(-400.0..400.0f64)
            .prop_flat_map(|j| (Just(j), j.map(old_of))),
        ext in -1e4..1e4f64,
    ) {
        let (mut t35, models) = setup();
        let m = &models[rho3_t35::kin_index(kin).unwrap()];
        let mut mk = [ext; 20];
        mk[..6].copy_from_slice(&j);
        let mut rk = [0.0; 20];
        t35.vtranp35(&mk, &mut rk, kin).unwrap();
        let mut b = [ext; 20];
        b[..6].copy_from_slice(&old);
        let mut back = b;
        let code = t35.rtranp35(&rk, &mut back, kin).err().map_or(0, |e| e.code());
        if let Err(why) = m.check_rtran(&rk, &b, &back, code) {
            return Err(TestCaseError::fail(format!("RTRAN code {code}: {why}\n rk {rk:?}\n old {b:?}")));
        }
    }
}

#[test]
fn the_reachable_share_is_not_trivial() {
    // The property above must see successes of RTRAN, or it proves nothing: count them on
    // the same strategy's reachable branch with in-domain joints.
    let (mut t35, models) = setup();
    let mut ok = 0;
    for k in 0..2000 {
        let f = k as f64;
        let mut mk = [0.0; 20];
        for (i, m) in mk.iter_mut().take(6).enumerate() {
            *m = ((f * (0.37 + i as f64)).sin()) * 170.0 + 360.0 * ((k % 7) as f64 - 3.0);
        }
        let mut rk = [0.0; 20];
        t35.vtranp35(&mk, &mut rk, 1).unwrap();
        let mut old = mk;
        old[0] += 0.4;
        let mut back = old;
        if t35.rtranp35(&rk, &mut back, 1).is_ok() {
            assert_eq!(models[0].check_rtran(&rk, &old, &back, 0), Ok(()));
            ok += 1;
        }
    }
    assert!(ok > 1900, "{ok} of 2000 reachable poses solved");
}
