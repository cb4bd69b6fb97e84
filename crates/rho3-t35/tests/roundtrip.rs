//! Property and targeted tests of VTRANP35 / RTRANP35 through the module API.
#![allow(clippy::needless_range_loop)]
// Test code: std's float methods check the core against an independent evaluation
// (clippy.toml refuses them in the numerics, issue 14).
#![allow(clippy::disallowed_methods)]

use proptest::prelude::*;
use rho3_t35::consts::{DEG_TO_RAD, RAD_TO_DEG};
use rho3_t35::frame::{mat_tmul, rot_oat};
use rho3_t35::*;

/// Deterministic runs: a fixed seed and no regression files.
fn fixed_seed() -> ProptestConfig {
    ProptestConfig {
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x7335_1996),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

const L_PIAP120: [f64; 7] = [0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0];
/// Tolerance on axis values after a round trip (degrees). The pose is held to 1e-9 mm; near
/// singular configurations of the whole chain that fixes the axes only to about 1e-6°.
const TOL_AXIS_DEG: f64 = 1e-5;
/// TCP position tolerance (mm): the IK's stop, plus 1e-12 mm for re-evaluating the result
/// through degrees, the coupling and VTRAN (the IK holds 1e-9 mm in its own arithmetic).
const TOL_POS_MM: f64 = 1e-9 + 1e-12;
/// Orientation tolerance (rad).
const TOL_ORI_RAD: f64 = 1e-12;

/// A demanding machine data: negative PM_1, all couplings, base and tool offsets, 8 axes.
fn t35_ext() -> T35 {
    let mut t = T35::default();
    t.trafo_init35(&fixtures::ext_tran(8), 3).unwrap();
    t
}

fn t35_plain() -> T35 {
    let mut t = T35::default();
    t.trafo_init35(&TTRAN::t35(L_PIAP120, [0.0; 4], 1, 6), 1)
        .unwrap();
    t
}

fn realfeld(v: &[f64]) -> REALFELD {
    let mut r = [0.0; 20];
    r[..v.len()].copy_from_slice(v);
    r
}

/// Rotation angle between the O, A, T orientations of two RK arrays (rad).
fn ori_err(a: &REALFELD, b: &REALFELD) -> f64 {
    let ra = rot_oat(a[3] * DEG_TO_RAD, a[4] * DEG_TO_RAD, a[5] * DEG_TO_RAD);
    let rb = rot_oat(b[3] * DEG_TO_RAD, b[4] * DEG_TO_RAD, b[5] * DEG_TO_RAD);
    let m = mat_tmul(&ra, &rb);
    let tr = m[0][0] + m[1][1] + m[2][2];
    // Robust small-angle form: |skew part| ≈ sin(angle).
    let s =
        ((m[2][1] - m[1][2]).powi(2) + (m[0][2] - m[2][0]).powi(2) + (m[1][0] - m[0][1]).powi(2))
            .sqrt()
            / 2.0;
    s.atan2((tr - 1.0) / 2.0)
}

fn pos_err(a: &REALFELD, b: &REALFELD) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// Joint ranges (degrees) of the random workspace: axis 3 stays 3° off the stretched arm
/// and axis 5 off ±180°, where the nearest-branch rule is ambiguous.
fn joints() -> impl Strategy<Value = [f64; 6]> {
    (
        -180.0..180.0f64,
        -70.0..70.0f64,
        -85.0..80.0f64,
        -180.0..180.0f64,
        -140.0..140.0f64,
        -180.0..180.0f64,
    )
        .prop_map(|(a, b, c, d, e, f)| [a, b, c, d, e, f])
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 10_000, ..fixed_seed() })]

    /// VTRAN then RTRAN from old values within ±0.1° (one interpolation step at 100°/s and
    /// 1 ms) converges, the pose of the result is the target to 1e-9 mm and 1e-12 rad, and,
    /// away from the stretched and folded arm and from θ5 = 0, the result is the original
    /// axes (near those, two exact solutions can lie closer together than 0.1°).
    #[test]
    fn rtran_inverts_vtran(j in joints(), noise in proptest::array::uniform6(-0.1..0.1f64), ext in -1000.0..1000.0f64) {
        check_round_trip(j, noise, ext)?;
    }

}

/// How far the arm of `t35_ext` is from stretched or folded (degrees): the distance of
/// θ3 + γ from ±90°, with the DH θ3 = PM_1·(MK3 + F4·MK2), PM_1 = −1, F4 = 1, γ = atan2(60, 1350).
fn elbow_margin_deg(j: &[f64; 6]) -> f64 {
    let phi = -(j[2] + j[1]) + 60.0f64.atan2(1350.0) * RAD_TO_DEG;
    let p = rho3_t35::frame::normalise(phi * DEG_TO_RAD) * RAD_TO_DEG;
    (p - 90.0).abs().min((p + 90.0).abs())
}

fn check_round_trip(j: [f64; 6], noise: [f64; 6], ext: f64) -> Result<(), TestCaseError> {
    {
        let mut t = t35_ext();
        let mk = realfeld(&[j[0], j[1], j[2], j[3], j[4], j[5], ext, -ext]);
        let mut rk = [0.0; 20];
        t.vtranp35(&mk, &mut rk, 3).unwrap();
        prop_assert_eq!(rk[6], ext);
        prop_assert_eq!(rk[7], -ext);
        let mut back = realfeld(&core::array::from_fn::<f64, 6, _>(|i| j[i] + noise[i]));
        let it = t.rtranp35(&rk, &mut back, 3);
        prop_assert!(it.is_ok(), "joints {:?}: {:?}", j, it);
        prop_assert!(it.unwrap() >= 1);
        // At and near θ5 = 0 the pose fixes the axes only to second order, and near the
        // stretched or folded arm another exact solution can be nearer: there the pose is
        // checked, not the axes (the exact singular cases have their own test).
        if (j[4] + 0.1 * j[3]).abs() > 2.0 && elbow_margin_deg(&j) > 10.0 {
            for i in 0..6 {
                prop_assert!(
                    (back[i] - mk[i]).abs() < TOL_AXIS_DEG,
                    "axis {}: expected {}, got {}",
                    i + 1,
                    mk[i],
                    back[i]
                );
            }
        }
        prop_assert_eq!(back[6], ext);
        let mut again = rk;
        t.vtranp35(&back, &mut again, 3).unwrap();
        prop_assert!(
            pos_err(&again, &rk) <= TOL_POS_MM,
            "pose error {:e} mm",
            pos_err(&again, &rk)
        );
        prop_assert!(ori_err(&again, &rk) <= TOL_ORI_RAD);
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2_000, ..fixed_seed() })]

    /// The closed-form DK equals the plain DH product (independent nalgebra code) to 1e-12.
    #[test]
    fn dk_equals_dh_product(j in proptest::array::uniform6(-7.0..7.0f64)) {
        let arm = fixtures::piap_arm();
        let (f, _) = dk::dk(&arm, &j);
        let h = core::f64::consts::FRAC_PI_2;
        let table = [(j[0] + h, 450.0, 350.0, h), (j[1] + h, 0.0, 1150.0, 0.0), (j[2], 0.0, 41.0, h), (j[3] + h, 1200.0, 120.0, h), (j[4], 0.0, -120.0, -h), (j[5], 80.0, 0.0, 0.0)];
        let mut t = nalgebra::Matrix4::<f64>::identity();
        for (th, d, a, al) in table {
            let rz = nalgebra::Matrix4::new_rotation(nalgebra::Vector3::new(0.0, 0.0, th));
            let tz = nalgebra::Matrix4::new_translation(&nalgebra::Vector3::new(0.0, 0.0, d));
            let tx = nalgebra::Matrix4::new_translation(&nalgebra::Vector3::new(a, 0.0, 0.0));
            let rx = nalgebra::Matrix4::new_rotation(nalgebra::Vector3::new(al, 0.0, 0.0));
            t *= rz * tz * tx * rx;
        }
        for r in 0..3 {
            prop_assert!((f.p[r] - t[(r, 3)]).abs() < 1e-12 * 3000.0);
            for c in 0..3 {
                prop_assert!((f.r[r][c] - t[(r, c)]).abs() < 1e-12, "R[{}][{}]", r, c);
            }
        }
    }
}

#[test]
fn unwrapping_across_180_and_multi_turn() {
    let mut t = t35_plain();
    let mk = realfeld(&[179.9, 10.0, 20.0, -179.5, 30.0, 170.0]);
    let mut rk = [0.0; 20];
    t.vtranp35(&mk, &mut rk, 1).unwrap();
    // Old values on the other side of ±180° and turns away, each within 2° of the pose's
    // own axes (modulo 360°), so that its solution is the nearest one.
    let mut back = realfeld(&[
        -179.9 - 360.0,
        10.0,
        20.0,
        179.0 + 720.0,
        30.0,
        171.0 + 360.0,
    ]);
    t.rtranp35(&rk, &mut back, 1).unwrap();
    let expect = [
        179.9 - 720.0,
        10.0,
        20.0,
        -179.5 + 1080.0,
        30.0,
        170.0 + 360.0,
    ];
    for i in 0..6 {
        assert!(
            (back[i] - expect[i]).abs() < 1e-9,
            "axis {}: expected {}, got {}",
            i + 1,
            expect[i],
            back[i]
        );
    }
    // VTRAN unwraps O, A, T to the old values too, and keeps A on the old branch.
    let mut rk2 = rk;
    rk2[3] += 720.0;
    rk2[5] -= 360.0;
    t.vtranp35(&mk, &mut rk2, 1).unwrap();
    assert!((rk2[3] - (rk[3] + 720.0)).abs() < 1e-9 && (rk2[5] - (rk[5] - 360.0)).abs() < 1e-9);
    let mut rk3 = rk;
    rk3[4] = 180.0 - rk[4];
    t.vtranp35(&mk, &mut rk3, 1).unwrap();
    assert!(
        (rk3[4] - (180.0 - rk[4])).abs() < 1e-9,
        "A branch: {}",
        rk3[4]
    );
    assert!(ori_err(&rk3, &rk) < TOL_ORI_RAD);
}

#[test]
fn coupled_axes_unwrap_without_changing_the_pose() {
    let mut t = t35_ext();
    let mk = realfeld(&[10.0, 20.0, -30.0, 170.0, 60.0, -150.0]);
    let mut rk = [0.0; 20];
    t.vtranp35(&mk, &mut rk, 3).unwrap();
    // Old axis 4 a turn away: MK5 and MK6 get coupled multiples of 36° (F1 = 0.1).
    let mut back = realfeld(&[10.0, 20.0, -30.0, 170.0 - 360.0, 60.0, -150.0]);
    t.rtranp35(&rk, &mut back, 3).unwrap();
    let mut again = rk;
    t.vtranp35(&back, &mut again, 3).unwrap();
    assert!(pos_err(&again, &rk) < TOL_POS_MM && ori_err(&again, &rk) < TOL_ORI_RAD);
    assert!((back[3] - (170.0 - 360.0)).abs() < 1e-9, "MK4 {}", back[3]);
    for i in [2, 4, 5] {
        assert!(
            (back[i] - mk[i]).abs() <= 180.0,
            "MK{} {} not near old {}",
            i + 1,
            back[i],
            mk[i]
        );
    }
}

/// Joint values (degrees) whose DH θ3 puts the arm stretched: θ3 + γ = 90°.
fn stretched_theta3_deg(l4: f64, l5: f64) -> f64 {
    90.0 - l4.atan2(l5) * RAD_TO_DEG
}

#[test]
fn exact_singular_cases_round_trip() {
    let mut t = t35_plain();
    let s3 = stretched_theta3_deg(41.0, 1200.0);
    // W on axis 1: ρ = L3 − L2·s2 − L4·s23 + L5·c23 = 0 for θ2 = 20°: solve for θ23 numerically.
    let (l2, l3, l4, l5) = (1150.0f64, 350.0f64, 41.0f64, 1200.0f64);
    let t2 = 20.0 * DEG_TO_RAD;
    let c = l3 - l2 * t2.sin();
    // L5·cos φ − L4·sin φ = −c  →  L56·cos(φ + γ) = −c.
    let l56 = (l4 * l4 + l5 * l5).sqrt();
    let phi = (-c / l56).acos() - l4.atan2(l5);
    let t3_axis1 = (phi - t2) * RAD_TO_DEG;
    let cases: [(&str, [f64; 6]); 5] = [
        ("theta5=0", [30.0, 10.0, 20.0, 40.0, 0.0, 60.0]),
        ("theta5=0 pm", [-100.0, -20.0, 45.0, -170.0, 0.0, 175.0]),
        ("stretched", [15.0, 30.0, s3, 10.0, 40.0, 20.0]),
        ("W on axis 1", [25.0, 20.0, t3_axis1, 30.0, 50.0, -40.0]),
        ("A=90", [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
    ];
    for (name, j) in cases {
        let mk = realfeld(&j);
        let mut rk = [0.0; 20];
        t.vtranp35(&mk, &mut rk, 1)
            .unwrap_or_else(|e| panic!("{name}: vtran {e}"));
        let mut back = mk;
        let it = t
            .rtranp35(&rk, &mut back, 1)
            .unwrap_or_else(|e| panic!("{name}: rtran {e}"));
        let mut again = rk;
        t.vtranp35(&back, &mut again, 1).unwrap();
        assert!(
            pos_err(&again, &rk) < TOL_POS_MM,
            "{name}: pos {}",
            pos_err(&again, &rk)
        );
        assert!(
            ori_err(&again, &rk) < TOL_ORI_RAD,
            "{name}: ori {}",
            ori_err(&again, &rk)
        );
        for i in 0..6 {
            assert!(
                (back[i] - j[i]).abs() < 1e-7,
                "{name}: axis {} expected {} got {} ({it} it)",
                i + 1,
                j[i],
                back[i]
            );
        }
    }
}

#[test]
fn wrist_singularity_returns_the_nearest_member_not_the_old_axis_4() {
    // θ5 = 0: only θ4 + θ6 = 100° is fixed. Bosch's skeleton keeps axis 4 old (55°) and puts
    // the rest into axis 6 (45°, L∞ 45°); the nearest member splits the change: 77.5°, 22.5°.
    let mut t = t35_plain();
    let mk = realfeld(&[30.0, 10.0, 20.0, 40.0, 0.0, 60.0]);
    let mut rk = [0.0; 20];
    t.vtranp35(&mk, &mut rk, 1).unwrap();
    let mut back = realfeld(&[30.0, 10.0, 20.0, 55.0, 0.0, 0.0]);
    t.rtranp35(&rk, &mut back, 1).unwrap();
    assert!((back[3] - 77.5).abs() < 1e-9, "axis 4 {}", back[3]);
    assert!((back[5] - 22.5).abs() < 1e-9, "axis 6 {}", back[5]);
}

#[test]
fn a_plus_minus_90_keeps_o_old() {
    let mut t = t35_plain();
    // With the DH zero pose the flange z points along the world... find A = ±90° by search.
    for (mk, sign) in [
        ([0.0, 0.0, 0.0, 0.0, 0.0, 0.0], 1.0),
        ([0.0, 0.0, 0.0, 0.0, 180.0, 0.0], -1.0),
    ] {
        let mk = realfeld(&mk);
        let mut rk = [0.0; 20];
        rk[3] = 33.0;
        t.vtranp35(&mk, &mut rk, 1).unwrap();
        if (rk[4].abs() - 90.0).abs() < 1e-9 {
            assert_eq!(rk[3], 33.0, "O kept at its old value");
            assert!((rk[4] - 90.0 * rk[4].signum()).abs() < 1e-12);
            let _ = sign;
        }
    }
    // Direct check of the O, A, T extraction at A = ±90° lives in kin/frame.rs; here the RK
    // path: a pose with A = 90° exactly, from RTRAN then VTRAN.
    let rk = realfeld(&[1500.0, 200.0, 1400.0, 10.0, 90.0, 25.0]);
    let mut mk = [0.0; 20];
    t.rtranp35(&rk, &mut mk, 1).unwrap();
    let mut out = realfeld(&[0.0, 0.0, 0.0, 77.0, 80.0, 0.0]);
    t.vtranp35(&mk, &mut out, 1).unwrap();
    assert_eq!(out[3], 77.0);
    assert!((out[4] - 90.0).abs() < 1e-9);
    assert!(ori_err(&out, &rk) < TOL_ORI_RAD && pos_err(&out, &rk) < TOL_POS_MM);
}

#[test]
fn failures_leave_outputs_untouched_and_set_codes() {
    let mut t = t35_plain();
    let sentinel = realfeld(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]);
    let far = realfeld(&[9000.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let mut mk = sentinel;
    assert_eq!(t.rtranp35(&far, &mut mk, 1), Err(TransErr::OutOfReach));
    assert_eq!(
        (mk, t.TRANS_ERR, t.TRAFO_GLOBAL[0].TRANS_ERR),
        (sentinel, 2, 2)
    );
    // Inside the inner limit: a short forearm (L56 = 400 mm, inner radius 750 mm) and a
    // target on axis 1, 350 mm from axis 2 whichever way axis 1 turns: every wrist point
    // is at least 750 mm from axis 2 and the flange within 2·L6 = 240 mm of it.
    let mut short = T35::default();
    short
        .trafo_init35(
            &TTRAN::t35([0.0, 1150.0, 350.0, 0.0, 400.0, 120.0, 0.0], [0.0; 4], 1, 6),
            1,
        )
        .unwrap();
    let near = realfeld(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert_eq!(
        short.rtranp35(&near, &mut mk, 1),
        Err(TransErr::InsideInnerLimit)
    );
    assert_eq!(mk, sentinel);
    // Iteration bound: with one evaluation per Newton start and a tolerance below rounding,
    // no root can be polished: code 6, outputs untouched.
    let lim = Limits {
        max_iter: 1,
        tol_pos: 1e-15,
        ..Limits::default()
    };
    t.slot_mut(1).unwrap().set_limits(&lim).unwrap();
    let target = realfeld(&[1500.0, 200.0, 1400.0, 10.0, 20.0, 25.0]);
    assert_eq!(t.rtranp35(&target, &mut mk, 1), Err(TransErr::NotConverged));
    assert_eq!(mk, sentinel);
    t.slot_mut(1)
        .unwrap()
        .set_limits(&Limits::default())
        .unwrap();
    let bad = Limits {
        tol_pos: -1.0,
        ..Limits::default()
    };
    assert_eq!(
        t.slot_mut(1).unwrap().set_limits(&bad),
        Err(TransErr::InvalidMachineData)
    );
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for pos in 0..6 {
            let mut rk = realfeld(&[1500.0, 200.0, 1400.0, 10.0, 20.0, 25.0]);
            rk[pos] = bad;
            assert_eq!(t.rtranp35(&rk, &mut mk, 1), Err(TransErr::NonFinite));
            assert_eq!(mk, sentinel);
            let mut m2 = sentinel;
            m2[pos] = bad;
            let mut out = sentinel;
            assert_eq!(t.vtranp35(&m2, &mut out, 1), Err(TransErr::NonFinite));
            assert_eq!(out, sentinel);
        }
    }
    let mut out = sentinel;
    assert_eq!(
        t.vtranp35(&sentinel, &mut out, 0),
        Err(TransErr::KinOutOfRange)
    );
    assert_eq!(
        t.vtranp35(&sentinel, &mut out, 11),
        Err(TransErr::KinOutOfRange)
    );
    assert_eq!(
        t.vtranp35(&sentinel, &mut out, -1),
        Err(TransErr::KinOutOfRange)
    );
    assert_eq!(
        t.vtranp35(&sentinel, &mut out, 2),
        Err(TransErr::NotInitialised)
    );
    assert_eq!(
        t.rtranp35(&sentinel, &mut out, 2),
        Err(TransErr::NotInitialised)
    );
    assert_eq!((out, t.TRANS_ERR), (sentinel, 9));
    // A success resets the codes.
    t.vtranp35(&sentinel, &mut out, 1).unwrap();
    assert_eq!((t.TRANS_ERR, t.TRAFO_GLOBAL[0].TRANS_ERR), (0, 0));
}

#[test]
fn trafo_init35_validates_and_leaves_the_slot_alone_on_error() {
    let mut t = T35::default();
    let good = TTRAN::t35(L_PIAP120, [0.0; 4], 1, 6);
    let mut cases = vec![];
    let mut b = good;
    b.RTYP = 34;
    cases.push(("rtyp", b));
    let mut b = good;
    b.RESERV1_BYTE = 2;
    cases.push(("pm_1", b));
    let mut b = good;
    b.RESERV2_BYTE = 25;
    cases.push(("axanz", b));
    let mut b = good;
    b.ACHS_LANG.vec_mut()[1] = -5.0;
    cases.push(("negative L2", b));
    let mut b = good;
    b.ACHS_LANG.vec_mut()[5] = f64::NAN;
    cases.push(("NaN L6", b));
    let mut b = good;
    b.ACHS_LANG.vec_mut()[7] = 1.0;
    cases.push(("L8", b));
    let mut b = good;
    b.KOPPL_FAKTOR.vec_mut()[2] = f64::INFINITY;
    cases.push(("F3", b));
    let mut b = good;
    b.FLANSCH_KORR[4] = f64::NAN;
    cases.push(("tool", b));
    for (name, tran) in cases {
        assert_eq!(
            t.trafo_init35(&tran, 1),
            Err(TransErr::InvalidMachineData),
            "{name}"
        );
        assert_eq!((t.TRAFO_GLOBAL[0].RTYP, t.TRANS_ERR), (0, 10), "{name}");
    }
    assert_eq!(t.trafo_init35(&good, 11), Err(TransErr::KinOutOfRange));
    t.trafo_init35(&good, 1).unwrap();
    let v = t.TRAFO_GLOBAL[0].VAR.v34();
    assert_eq!(v.PM_1, 1);
    assert!((v.L56 - (41.0f64.hypot(1200.0))).abs() < 1e-12);
    assert_eq!(v.L2_MAL_2, 2300.0);
    assert_eq!(t.TRAFO_GLOBAL[0].AXANZ, 6);
}

#[test]
fn trf_cnt_counts_every_vtran_and_wraps() {
    let mut t = t35_plain();
    t.TRF_CNT = 32766;
    let mk = [0.0; 20];
    let mut rk = [0.0; 20];
    t.vtranp35(&mk, &mut rk, 1).unwrap();
    assert_eq!(t.TRF_CNT, 32767);
    let _ = t.vtranp35(&mk, &mut rk, 0);
    assert_eq!(t.TRF_CNT, -32768);
    let _ = t.rtranp35(&rk, &mut rk.clone(), 1);
    assert_eq!(t.TRF_CNT, -32768, "RTRAN does not count");
}

#[test]
fn results_are_deterministic() {
    let mut t = t35_ext();
    let mk = realfeld(&[12.0, -23.0, 34.0, -45.0, 56.0, -67.0]);
    let mut rk = [0.0; 20];
    t.vtranp35(&mk, &mut rk, 3).unwrap();
    let old = realfeld(&[11.0, -22.0, 33.0, -44.0, 55.0, -66.0]);
    let mut a = old;
    let mut b = old;
    t.rtranp35(&rk, &mut a, 3).unwrap();
    t.rtranp35(&rk, &mut b, 3).unwrap();
    assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
}
