//! Tests of the CP and PTP steps on the piap120 arm (no tool).
#![allow(clippy::needless_range_loop)]

extern crate std;
use std::vec::Vec;

use super::*;
use crate::frame::mat_mul;
use crate::geom::rot_axis;
use crate::layout::TTRAN;
use crate::trafo::trafo_init35;

fn slot() -> TTRAFO_GLOBAL {
    let mut g = TTRAFO_GLOBAL::zeroed();
    let tran = TTRAN::t35(
        [0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0],
        [0.0; 4],
        1,
        6,
    );
    trafo_init35(&tran, &mut g).unwrap();
    g
}

fn axes(v: [f64; 6]) -> REALFELD {
    let mut mk = [0.0; 20];
    mk[..6].copy_from_slice(&v);
    mk
}

/// The TCP frame of `mk` and its O, A, T (deg).
fn pose(g: &mut TTRAFO_GLOBAL, mk: &REALFELD) -> (Frame, [f64; 3]) {
    let mut rk = [0.0; 20];
    vtran(g, mk, &mut rk).unwrap();
    let f = Frame::from_xyz_oat(
        [rk[0], rk[1], rk[2]],
        [rk[3] * DEG_TO_RAD, rk[4] * DEG_TO_RAD, rk[5] * DEG_TO_RAD],
    );
    (f, [rk[3], rk[4], rk[5]])
}

const WIDE: AxisLimits = AxisLimits {
    vel: [1e9; 6],
    acc: [1e12; 6],
    jerk: [1e15; 6],
};

const AXES: AxisLimits = AxisLimits {
    vel: [120.0, 115.0, 120.0, 280.0, 250.0, 350.0],
    acc: [400.0, 400.0, 400.0, 900.0, 900.0, 1200.0],
    jerk: [4000.0, 4000.0, 4000.0, 9000.0, 9000.0, 12000.0],
};

fn cart(v: f64) -> CpLimits {
    let d = |vel: f64, acc: f64| Dyn {
        vel,
        acc,
        dec: acc,
        jerk: 10.0 * acc,
    };
    CpLimits {
        path: d(v, 2300.0),
        ori1: d(90.0, 200.0),
        ori2: d(90.0, 200.0),
    }
}

/// Runs every cycle; returns the cycles done and the stop, if any.
fn run(
    g: &mut TTRAFO_GLOBAL,
    mv: &CpMove,
    mk1: &REALFELD,
    oat1: [f64; 3],
    lim: &AxisLimits,
) -> (Vec<Cycle>, Option<(u32, Stop)>) {
    let mut st = AxisState::at_rest(*mk1, oat1);
    let mut out = Vec::new();
    for k in 1..mv.law.samples() {
        let step = cp_step(g, mv, k, &mut st, lim);
        out.push(step.cycle);
        if let Some(s) = step.stop {
            return (out, Some((k, s)));
        }
    }
    (out, None)
}

#[test]
fn lin_var_follows_the_line_to_within_1e_6_mm_and_ends_on_the_target() {
    let mut g = slot();
    let mk1 = axes([10.0, 5.0, -10.0, 20.0, 40.0, -30.0]);
    let mk2 = axes([-35.0, 25.0, 10.0, -30.0, 60.0, 40.0]);
    let (t1, oat1) = pose(&mut g, &mk1);
    let (t2, _) = pose(&mut g, &mk2);
    let mv = CpMove::plan(
        &mut g,
        &mk1,
        &t1,
        None,
        &t2,
        Ori::Var,
        &cart(1000.0),
        &AXES,
        Profile::Trapezoid,
        100.0,
        0.012,
    )
    .unwrap();
    let (cycles, stop) = run(&mut g, &mv, &mk1, oat1, &AXES);
    assert!(stop.is_none(), "{stop:?}");
    assert_eq!(cycles.len() as u32, mv.law.cycles);
    for (k, c) in cycles.iter().enumerate() {
        let (mm, deg) = cp_deviation(&mut g, &mv, c).unwrap();
        assert!(mm <= 1e-6 && deg <= 1e-6, "cycle {k}: {mm} mm {deg} deg");
    }
    let last = cycles.last().unwrap();
    assert_eq!(last.r, 1.0);
    for i in 0..6 {
        assert!(
            (last.mk[i] - mk2[i]).abs() < 1e-6,
            "A{}: {} vs {}",
            i + 1,
            last.mk[i],
            mk2[i]
        );
    }
}

/// Start and end of a LIN whose midpoint is 0.05° from the singular wrist θ5 = 0: the
/// move is a rotation by ±`beta` about a tool axis k ⟂ a, and a translation ±`s` along k.
/// (A path exactly through θ5 = 0 along a line can be benign: θ5 changes sign with θ4
/// still; passing near it is what makes axes 4 and 6 turn fast.)
fn through_singularity(g: &mut TTRAFO_GLOBAL) -> (REALFELD, Frame, [f64; 3], Frame) {
    let mid = axes([15.0, 10.0, 5.0, 30.0, 0.05, -20.0]);
    let (tm, _) = pose(g, &mid);
    let k = [0.6, 0.8, 0.0];
    let (beta, s) = (15f64.to_radians(), 150.0);
    let delta = |sign: f64| Frame {
        r: rot_axis(&k, sign * beta),
        p: [sign * s * k[0], sign * s * k[1], 0.0],
    };
    let ts = tm.mul(&delta(-1.0));
    let te = tm.mul(&delta(1.0));
    // The start axes: RTRAN from the singular midpoint's axes, slightly off.
    let mut mk1 = axes([15.0, 10.0, 5.0, 30.0, 8.0, -20.0]);
    let rk = pose_rk(&ts, &[0.0; 3], 1e-14).unwrap();
    let mut rkf = [0.0; 20];
    rkf[..6].copy_from_slice(&rk);
    rtran(g, &rkf, &mut mk1).unwrap();
    (mk1, ts, [rk[3], rk[4], rk[5]], te)
}

#[test]
fn lin_through_the_wrist_singularity_stops_under_var_and_passes_under_joint() {
    let mut g = slot();
    let (mk1, ts, oat1, te) = through_singularity(&mut g);
    let plan = |g: &mut TTRAFO_GLOBAL, ori| {
        CpMove::plan(
            g,
            &mk1,
            &ts,
            None,
            &te,
            ori,
            &cart(500.0),
            &AXES,
            Profile::Trapezoid,
            100.0,
            0.012,
        )
        .unwrap()
    };
    let var = plan(&mut g, Ori::Var);
    let (cycles, stop) = run(&mut g, &var, &mk1, oat1, &AXES);
    let (k, s) = stop.expect("var must stop at the wrist singularity");
    match s {
        Stop::AxisSpeed { axis, value, limit } | Stop::AxisAccel { axis, value, limit } => {
            assert!(axis == 3 || axis == 5, "{s}");
            assert!(value > limit);
            let msg = std::format!("{s}");
            assert!(msg.contains(&std::format!("A{}", axis + 1)), "{msg}");
        }
        Stop::Trans { .. } => panic!("expected an axis limit, got {s}"),
    }
    // It stops near the middle, where θ5 passes 0, and keeps every cycle before.
    assert!(
        k > var.law.cycles / 4 && k < 3 * var.law.cycles / 4,
        "stop at {k}"
    );
    assert_eq!(cycles.len() as u32, k);

    let joint = plan(&mut g, Ori::Joint);
    let (cycles, stop) = run(&mut g, &joint, &mk1, oat1, &AXES);
    assert!(stop.is_none(), "{stop:?}");
    let mut crossed = false;
    for c in &cycles {
        let (mm, _) = cp_deviation(&mut g, &joint, c).unwrap();
        assert!(mm <= 1e-6, "{mm}");
        crossed |= c.mk[4].abs() < 1.0;
    }
    assert!(crossed, "the joint move must pass near θ5 = 0");
    // Axes 4–6 move linearly in r.
    for c in &cycles {
        for i in 0..3 {
            let want = joint.wrist_from[i] + c.r * (joint.wrist_to[i] - joint.wrist_from[i]);
            assert!((c.mk[3 + i] - want).abs() < 1e-9);
        }
    }
    let end = cycles.last().unwrap();
    let (te2, _) = pose(&mut g, &end.mk);
    assert!(norm(&sub(&te2.p, &te.p)) < 1e-6);
    assert!(rot_angle_between(&te2.r, &te.r) < 1e-9);
}

#[test]
fn an_axis_over_its_limit_stops_the_move_and_leaves_the_state() {
    let mut g = slot();
    let mk1 = axes([10.0, 5.0, -10.0, 20.0, 40.0, -30.0]);
    let mk2 = axes([-35.0, 25.0, 10.0, -30.0, 60.0, 40.0]);
    let (t1, oat1) = pose(&mut g, &mk1);
    let (t2, _) = pose(&mut g, &mk2);
    let mut slow = AXES;
    slow.vel[0] = 20.0;
    let mv = CpMove::plan(
        &mut g,
        &mk1,
        &t1,
        None,
        &t2,
        Ori::Var,
        &cart(1500.0),
        &AXES,
        Profile::Trapezoid,
        100.0,
        0.012,
    )
    .unwrap();
    let mut st = AxisState::at_rest(mk1, oat1);
    let mut k = 1;
    let (s, c) = loop {
        let before = st;
        let step = cp_step(&mut g, &mv, k, &mut st, &slow);
        match step.stop {
            None => k += 1,
            Some(s) => {
                assert_eq!(st, before, "a stop must leave the state");
                break (s, step.cycle);
            }
        }
    };
    match s {
        Stop::AxisSpeed {
            axis: 0,
            value,
            limit,
        } => {
            assert_eq!(limit, 20.0);
            assert!(value > 20.0 && (value - c.vel[0].abs()).abs() < 1e-12);
            let msg = std::format!("{s}");
            assert!(msg.starts_with("axis speed exceeded A1: "), "{msg}");
            assert!(msg.ends_with("deg/s > 20 deg/s"), "{msg}");
        }
        other => panic!("{other}"),
    }
    // Every completed cycle was within the limit.
    assert!(k > 1);
}

#[test]
fn no_axis_jumps_more_than_its_limit_allows_between_cycles() {
    let mut g = slot();
    let mk1 = axes([10.0, 5.0, -10.0, 20.0, 40.0, -30.0]);
    let (t1, oat1) = pose(&mut g, &mk1);
    let aux = [t1.p[0] + 300.0, t1.p[1] + 200.0, t1.p[2] - 100.0];
    let t2 = Frame {
        r: mat_mul(&t1.r, &rot_axis(&[0.0, 0.0, 1.0], 0.5)),
        p: [t1.p[0] + 500.0, t1.p[1] - 100.0, t1.p[2] - 300.0],
    };
    for ori in [Ori::Path, Ori::Var, Ori::Constant, Ori::Joint] {
        for profile in [Profile::Trapezoid, Profile::SCurve] {
            let mv = CpMove::plan(
                &mut g,
                &mk1,
                &t1,
                Some(&aux),
                &t2,
                ori,
                &cart(800.0),
                &AXES,
                profile,
                100.0,
                0.012,
            )
            .unwrap();
            let (cycles, stop) = run(&mut g, &mv, &mk1, oat1, &AXES);
            assert!(stop.is_none(), "{ori:?} {profile:?}: {stop:?}");
            let mut prev = mk1;
            for c in &cycles {
                for i in 0..6 {
                    let step = (c.mk[i] - prev[i]).abs();
                    assert!(
                        step <= AXES.vel[i] * 0.012 * (1.0 + 1e-9),
                        "{ori:?} A{}",
                        i + 1
                    );
                }
                prev = c.mk;
                let (mm, deg) = cp_deviation(&mut g, &mv, c).unwrap();
                assert!(mm <= 1e-6 && deg <= 1e-6, "{ori:?}: {mm} {deg}");
            }
        }
    }
}

#[test]
fn an_rtran_failure_mid_path_keeps_the_cycles_before() {
    let mut g = slot();
    let mk1 = axes([0.0, 10.0, 0.0, 0.0, 30.0, 0.0]);
    let (t1, oat1) = pose(&mut g, &mk1);
    // Straight out along the arm's direction, far beyond the reach.
    let t2 = Frame {
        r: t1.r,
        p: [t1.p[0], t1.p[1] + 2500.0, t1.p[2]],
    };
    let mv = CpMove::plan(
        &mut g,
        &mk1,
        &t1,
        None,
        &t2,
        Ori::Constant,
        &cart(1000.0),
        &WIDE,
        Profile::Trapezoid,
        100.0,
        0.012,
    )
    .unwrap();
    let (cycles, stop) = run(&mut g, &mv, &mk1, oat1, &WIDE);
    let (k, s) = stop.expect("must leave the reach");
    assert!(
        matches!(
            s,
            Stop::Trans {
                err: TransErr::OutOfReach,
                ..
            }
        ),
        "{s}"
    );
    assert!(k > 10 && k < mv.law.cycles);
    let last = cycles.last().unwrap();
    assert_eq!(last.trans_err, 2);
    assert_eq!(
        last.mk,
        cycles[cycles.len() - 2].mk,
        "a failed cycle repeats the axes"
    );
    assert!(std::format!("{s}").starts_with("transformation failed: TRANS_ERR 2"));
}

#[test]
fn ptp_is_synchronised_and_the_slowest_axis_leads() {
    let mut g = slot();
    let from = axes([0.0, 0.0, 0.0, 0.0, 30.0, 0.0]);
    let to = axes([90.0, 10.0, -20.0, 170.0, -30.0, 45.0]);
    let mv = PtpMove::plan(&from, &to, &AXES, 100.0, 100.0, Profile::Trapezoid, 0.012).unwrap();
    // A4: 170° at 280°/s, 900°/s² leads; A1: 90° at 120°/s, 400°/s².
    let a1 = TimeLaw::plan(
        Profile::Trapezoid,
        &[Channel {
            extent: 90.0,
            vel: 120.0,
            acc: 400.0,
            dec: 400.0,
            jerk: 1.0,
        }],
        100.0,
        0.012,
    )
    .unwrap();
    assert!(mv.law.duration >= a1.duration);
    let (_, oat) = pose(&mut g, &from);
    let mut st = AxisState::at_rest(from, oat);
    let mut peak = [0.0f64; 6];
    for k in 1..mv.law.samples() {
        let step = ptp_step(&mut g, &mv, k, &mut st, &AXES);
        assert!(step.stop.is_none());
        let c = step.cycle;
        for i in 0..6 {
            peak[i] = peak[i].max(c.vel[i].abs());
            // All axes at the same fraction of their way.
            let frac = (c.mk[i] - from[i]) / (to[i] - from[i]);
            assert!((frac - c.r).abs() < 1e-12);
        }
    }
    assert_eq!(st.mk, to);
    // Some axis reaches its limit (to rounding), none passes it.
    assert!((0..6).any(|i| peak[i] > 0.97 * AXES.vel[i] || peak[i] > 0.0 && mv.law.cruise == 0.0));
    assert!((0..6).all(|i| peak[i] <= AXES.vel[i] * (1.0 + 1e-9)));
}

#[test]
fn path_on_lin_and_bad_circles_are_refused_at_planning() {
    let mut g = slot();
    let mk1 = axes([0.0, 10.0, 0.0, 0.0, 30.0, 0.0]);
    let (t1, _) = pose(&mut g, &mk1);
    let t2 = Frame {
        r: t1.r,
        p: [t1.p[0] + 100.0, t1.p[1], t1.p[2]],
    };
    let plan = |g: &mut TTRAFO_GLOBAL, aux: Option<&Vec3>, ori| {
        CpMove::plan(
            g,
            &mk1,
            &t1,
            aux,
            &t2,
            ori,
            &cart(1000.0),
            &AXES,
            Profile::Trapezoid,
            100.0,
            0.012,
        )
    };
    assert_eq!(
        plan(&mut g, None, Ori::Path).unwrap_err(),
        PlanError::PathOnLin
    );
    let mid = [t1.p[0] + 50.0, t1.p[1], t1.p[2]];
    assert_eq!(
        plan(&mut g, Some(&mid), Ori::Path).unwrap_err(),
        PlanError::Circ(CircError::Colinear)
    );
}
