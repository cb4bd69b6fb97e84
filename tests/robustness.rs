//! The bad-input matrix of docs/robustness.md through the safe Rust API (the C ABI runs the
//! same matrix in tests/c/harness.c, also under ASan and UBSan). Each test names its rows.

use rho3_bench::oracle::Model;
use rho3_t35::{TransErr, REALFELD, T35, TTRAN};

fn piap120() -> (T35, Model) {
    let t = TTRAN::t35(
        [0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0],
        [0.0; 4],
        1,
        6,
    );
    let mut t35 = T35::default();
    t35.trafo_init35(&t, 1).unwrap();
    (t35, Model::new(&t))
}

const MK: [f64; 6] = [10.0, 20.0, -30.0, 40.0, 50.0, 60.0];

fn field(v: &[f64]) -> REALFELD {
    let mut f = [0.0; 20];
    f[..v.len()].copy_from_slice(v);
    f
}

fn code<T>(r: Result<T, TransErr>) -> i16 {
    r.err().map_or(0, |e| e.code())
}

/// Rows: NaN, +Inf, −Inf, 1e300, −1e308, f64::MAX, 1e18, the next double beyond 1e6° / 1e5 mm,
/// subnormals, 2777 turns, in every input column of both calls.
#[test]
fn values_in_every_column() {
    let (mut t35, model) = piap120();
    let mut pose = [0.0; 20];
    t35.vtranp35(&field(&MK), &mut pose, 1).unwrap();
    let next = |x: f64| f64::from_bits(x.to_bits() + 1);
    let cases: [(f64, i16, i16); 9] = [
        // value, VTRAN code (axis), RTRAN code (old axis)
        (f64::NAN, 7, 7),
        (f64::INFINITY, 7, 7),
        (f64::NEG_INFINITY, 7, 7),
        (1e300, 14, 14),
        (-1e308, 14, 14),
        (f64::MAX, 14, 14),
        (1e18, 14, 14),
        (next(1e6), 14, 14),
        (5e-324, 0, 0),
    ];
    for (x, want_v, want_r) in cases {
        for i in 0..6 {
            let mut mk = field(&MK);
            mk[i] = x;
            let rk0 = [0.0; 20];
            let mut rk = rk0;
            let c = code(t35.vtranp35(&mk, &mut rk, 1));
            assert_eq!(c, want_v, "VTRAN mk[{i}] = {x:e}");
            assert_eq!(
                model.check_vtran(&mk, &rk0, &rk, c),
                Ok(()),
                "VTRAN mk[{i}] = {x:e}"
            );
            // RTRAN with that value as an old axis: the pose is that of MK.
            let mut old = field(&MK);
            old[i] = x;
            let keep = old;
            let c = code(t35.rtranp35(&pose, &mut old, 1));
            // A subnormal old axis is valid; the IK then starts far (0°) but still answers.
            if x.is_finite() && x.abs() < 1.0 {
                assert!(c == 0 || c == 6, "RTRAN old mk[{i}] = {x:e}: {c}");
            } else {
                assert_eq!(c, want_r, "RTRAN old mk[{i}] = {x:e}");
            }
            assert_eq!(
                model.check_rtran(&pose, &keep, &old, c),
                Ok(()),
                "RTRAN old mk[{i}] = {x:e}"
            );
            // RTRAN with that value in the target.
            let mut target = pose;
            target[i] = if i < 3 && x == next(1e6) {
                next(1e5)
            } else {
                x
            };
            let mut out = field(&MK);
            let c = code(t35.rtranp35(&target, &mut out, 1));
            assert!(c != 0 || x.abs() < 1.0, "RTRAN rk[{i}] = {x:e} succeeded");
            assert_eq!(model.check_rtran(&target, &field(&MK), &out, c), Ok(()));
        }
    }
}

/// Rows: huge old values (1e18°: code 14, no double unwraps onto it; 2777 turns: solved).
#[test]
fn huge_and_multi_turn_old_values() {
    let (mut t35, model) = piap120();
    let mut pose = [0.0; 20];
    t35.vtranp35(&field(&MK), &mut pose, 1).unwrap();
    let mut old = field(&MK);
    old[5] = 1e18;
    let keep = old;
    assert_eq!(t35.rtranp35(&pose, &mut old, 1), Err(TransErr::OutOfDomain));
    assert_eq!(old, keep);
    let mut old = field(&MK.map(|x| x + 360.0 * 2777.0));
    let o = old;
    t35.rtranp35(&pose, &mut old, 1).unwrap();
    assert_eq!(model.check_rtran(&pose, &o, &old, 0), Ok(()));
    assert!(
        (old[0] - (MK[0] + 360.0 * 2777.0)).abs() < 1e-6,
        "{}",
        old[0]
    );
}

/// Rows: KIN 0, 11, −1, 127, −128 (code 8), KIN 2..10 not loaded (code 9).
#[test]
fn kin_out_of_range_and_not_loaded() {
    let (mut t35, _) = piap120();
    let mk = field(&MK);
    for kin in [0i8, 11, -1, 127, -128] {
        let mut rk = [1.0; 20];
        assert_eq!(
            t35.vtranp35(&mk, &mut rk, kin),
            Err(TransErr::KinOutOfRange)
        );
        assert_eq!(rk, [1.0; 20]);
        let mut out = mk;
        assert_eq!(
            t35.rtranp35(&rk, &mut out, kin),
            Err(TransErr::KinOutOfRange)
        );
        assert_eq!(out, mk);
        assert_eq!(t35.TRANS_ERR, 8);
    }
    for kin in 2..=10 {
        let mut rk = [1.0; 20];
        assert_eq!(
            t35.vtranp35(&mk, &mut rk, kin),
            Err(TransErr::NotInitialised)
        );
        assert_eq!(rk, [1.0; 20]);
        assert_eq!(t35.slot(kin).unwrap().TRANS_ERR, 9);
    }
}

/// Rows: machine data beyond the domain (TRAFO_INIT35 code 14), the slot kept.
#[test]
fn machine_data_beyond_the_domain() {
    let (mut t35, _) = piap120();
    let before = t35.slot(1).unwrap().ARM.l().L2;
    let mut t = TTRAN::t35(
        [0.0, 1e300, 350.0, 41.0, 1200.0, 120.0, 0.0],
        [0.0; 4],
        1,
        6,
    );
    assert_eq!(t35.trafo_init35(&t, 1), Err(TransErr::OutOfDomain));
    t.ACHS_LANG.vec_mut()[1] = 1150.0;
    t.KOPPL_FAKTOR.vec_mut()[0] = 11.0;
    assert_eq!(t35.trafo_init35(&t, 1), Err(TransErr::OutOfDomain));
    assert_eq!(t35.slot(1).unwrap().ARM.l().L2, before);
}

/// Rows: truncated TOML (every prefix of a fixture), garbage bytes, an empty file: never a
/// panic, code 12 or 10, or (a prefix that happens to be complete) valid data the core takes.
#[test]
fn truncated_and_garbage_toml() {
    let text = include_str!("../fixtures/md/piap_ext.toml");
    let mut seen = [0usize; 3];
    for end in (0..=text.len()).filter(|&e| text.is_char_boundary(e)) {
        match rho3_md::parse_str(&text[..end], "cut.toml") {
            Ok(md) => {
                let mut t35 = T35::default();
                md.install(&mut t35, 1).expect("accepted data installs");
                seen[0] += 1;
            }
            Err(e) => {
                assert!(matches!(e.code(), 10 | 12), "prefix {end}: {e}");
                assert!(e.to_string().starts_with("cut.toml"), "{e}");
                seen[if e.code() == 12 { 1 } else { 2 }] += 1;
            }
        }
    }
    assert!(seen[1] > 100, "{seen:?}");
    for garbage in [
        "\u{1}\u{2}[[[",
        "[robot\nname = ",
        "= = =",
        "\u{feff}[arm]\nl2 = nan",
        "",
    ] {
        let e = rho3_md::parse_str(garbage, "g.toml").unwrap_err();
        assert!(matches!(e.code(), 10 | 12), "{garbage:?}: {e}");
    }
}
