//! The real-time paths allocate nothing, and the IK's iteration bound holds and is hit.
//!
//! A counting global allocator (the `allocation-counter` crate) replaces the allocator of
//! this test binary; every VTRANP35 and RTRANP35 call below, successes and every kind of
//! failure, must make zero allocations. The bound: `RTRANP35` reports at most
//! `rtran_iteration_bound(MAX_ITER)` = (2 + 48 + 8)·`MAX_ITER` iterations (two fast-path starts,
//! at most 48 polished candidates and 8 starts where the tool axis meets axis 1 after a
//! fallback; docs/kinematics.md) or fails with code 6.
//!
//! One interpolation cycle of every kind of move (`cp_step` of LIN with each orientation
//! mode and of CIRC, `ptp_step`) is measured the same way, planned outside the measurement.

use rho3_t35::blend::{cp_blend_step, mixed_blend_step, ptp_blend_step};
use rho3_t35::consts::{DEFAULT_MAX_ITER, DEFAULT_TOL_POS, DEG_TO_RAD};
use rho3_t35::cp::{
    cp_step, cp_step_at, ptp_step, AxisLimits, AxisState, CpLimits, CpMove, Dyn, PtpMove,
};
use rho3_t35::df_lin::Ori;
use rho3_t35::frame::Frame;
use rho3_t35::timelaw::Profile;
use rho3_t35::{rtran_iteration_bound, Limits, TransErr, REALFELD, T35, TTRAN};

/// The piap_ext fixture's record: coupling, PM_1 = −1, base, tool, 8 axes.
fn slot() -> T35 {
    let mut t = TTRAN::t35(
        [450.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 80.0],
        [0.1, -0.05, 0.02, 1.0],
        -1,
        8,
    );
    t.RK_OFFSET = [1200.0, -350.0, 150.0, 30.0, 4.0, -2.5];
    t.FLANSCH_KORR = [20.0, 10.0, 180.0, 30.0, 45.0, -60.0];
    let mut t35 = T35::default();
    t35.trafo_init35(&t, 1).expect("valid record");
    t35
}

fn field(v: &[f64]) -> REALFELD {
    let mut f = [0.0; 20];
    f[..v.len()].copy_from_slice(v);
    f
}

#[test]
fn real_time_paths_allocate_nothing() {
    // The counter is live: a Vec is seen.
    let probe = allocation_counter::measure(|| {
        std::hint::black_box(vec![1u8; 16]);
    });
    assert!(
        probe.count_total >= 1,
        "the counting allocator is not active"
    );
    let mut t35 = slot();
    let mk = field(&[10.0, 20.0, -30.0, 40.0, 50.0, 60.0, 5.0, -7.0]);
    let mut rk = [0.0; 20];
    t35.vtranp35(&mk, &mut rk, 1).unwrap();
    // Inputs for every path: success, near and multi-turn old values, unreachable, NaN,
    // out of the domain, KIN out of range, slot not initialised.
    let mut cases: Vec<(REALFELD, REALFELD, i8)> = vec![
        (rk, field(&[10.3, 19.8, -30.2, 40.4, 49.6, 60.5]), 1),
        (rk, field(&[370.3, 19.8, -30.2, 760.4, 49.6, -299.5]), 1),
        (field(&[9000.0, 0.0, 0.0, 0.0, 0.0, 0.0]), mk, 1),
        (field(&[f64::NAN; 6]), mk, 1),
        (rk, field(&[1e18, 0.0, 0.0, 0.0, 0.0, 0.0]), 1),
        (rk, mk, 11),
        (rk, mk, 2),
    ];
    cases.push((rk, field(&[100.0, -40.0, 60.0, 0.0, 10.0, 0.0]), 1)); // far start
    let mut codes = Vec::with_capacity(2 * cases.len());
    for (a, b, kin) in &cases {
        let (mut out_v, mut out_r) = (*a, *b);
        let v = allocation_counter::measure(|| {
            let r = t35.vtranp35(b, &mut out_v, *kin);
            std::hint::black_box(&r);
        });
        let r = allocation_counter::measure(|| {
            let r = t35.rtranp35(a, &mut out_r, *kin);
            std::hint::black_box(&r);
        });
        assert_eq!(
            v.count_total, 0,
            "VTRANP35 allocated, KIN {kin}, input {b:?}"
        );
        assert_eq!(
            r.count_total, 0,
            "RTRANP35 allocated, KIN {kin}, input {a:?}"
        );
        codes.push((t35.TRANS_ERR, kin));
    }
    // The cases above did reach the paths they name.
    let got: Vec<i16> = codes.iter().map(|c| c.0).collect();
    assert_eq!(got[..7], [0, 0, 2, 7, 14, 8, 9], "{codes:?}");
}

#[test]
fn the_iteration_bound_is_hit_and_reported() {
    let mut t35 = slot();
    let mk = field(&[10.0, 20.0, -30.0, 40.0, 50.0, 60.0]);
    let mut rk = [0.0; 20];
    t35.vtranp35(&mk, &mut rk, 1).unwrap();
    let old = field(&[10.5, 19.5, -29.5, 40.5, 49.5, 60.5]);
    let solve = |t35: &mut T35, max_iter: i16| {
        let lim = Limits {
            max_iter,
            // Below the rounding of the residual at MAX_ITER = 1: no start can converge.
            tol_pos: if max_iter == 1 {
                1e-15
            } else {
                DEFAULT_TOL_POS
            },
            ..Limits::default()
        };
        t35.slot_mut(1).unwrap().set_limits(&lim).unwrap();
        let mut out = old;
        let r = t35.rtranp35(&rk, &mut out, 1);
        (r, out)
    };
    // With the default bound the call converges within it.
    let (r, out) = solve(&mut t35, DEFAULT_MAX_ITER);
    let used = r.expect("converges with the default bound");
    assert!(
        (1..=rtran_iteration_bound(DEFAULT_MAX_ITER) as i16).contains(&used),
        "{used} iterations"
    );
    for i in 0..6 {
        assert!(
            (out[i] - mk[i]).abs() < 1e-9,
            "axis {i}: {} vs {}",
            out[i],
            mk[i]
        );
    }
    // One iteration per start and a tolerance below rounding: every Newton start hits the
    // bound, the call says so (code 6) and leaves MK untouched; it allocates nothing either.
    let mut hit = None;
    let info = allocation_counter::measure(|| hit = Some(solve(&mut t35, 1)));
    let (r, out) = hit.unwrap();
    assert_eq!(r, Err(TransErr::NotConverged));
    assert_eq!(out.map(f64::to_bits), old.map(f64::to_bits));
    assert_eq!(info.count_total, 0);
    // Every success reports at most the documented bound, for every MAX_ITER from 2 up.
    for k in 2..=DEFAULT_MAX_ITER {
        if let (Ok(used), _) = solve(&mut t35, k) {
            assert!(
                used as i32 <= rtran_iteration_bound(k),
                "{used} iterations with MAX_ITER = {k}"
            );
        }
    }
}

/// The TCP frame of `mk` on slot 1 and its O, A, T (degrees).
fn tcp(t35: &mut T35, mk: &REALFELD) -> (Frame, [f64; 3]) {
    let mut rk = [0.0; 20];
    t35.vtranp35(mk, &mut rk, 1).unwrap();
    let f = Frame::from_xyz_oat(
        [rk[0], rk[1], rk[2]],
        [rk[3] * DEG_TO_RAD, rk[4] * DEG_TO_RAD, rk[5] * DEG_TO_RAD],
    );
    (f, [rk[3], rk[4], rk[5]])
}

#[test]
fn one_interpolation_cycle_allocates_nothing() {
    let mut t35 = slot();
    let mk1 = field(&[10.0, 20.0, -30.0, 40.0, 50.0, 60.0, 5.0, -7.0]);
    let mk2 = field(&[25.0, 10.0, -15.0, 20.0, 65.0, 80.0, 5.0, -7.0]);
    let (t1, oat1) = tcp(&mut t35, &mk1);
    let (t2, _) = tcp(&mut t35, &mk2);
    let (t_aux, _) = tcp(
        &mut t35,
        &field(&[18.0, 16.0, -22.0, 30.0, 57.0, 70.0, 5.0, -7.0]),
    );
    let axis = AxisLimits {
        vel: [1e6; 6],
        acc: [1e9; 6],
        jerk: [1e12; 6],
    };
    let d = |vel: f64, acc: f64| Dyn {
        vel,
        acc,
        dec: acc,
        jerk: 10.0 * acc,
    };
    let lim = CpLimits {
        path: d(500.0, 2000.0),
        ori1: d(90.0, 200.0),
        ori2: d(90.0, 200.0),
    };
    let g = t35.slot_mut(1).unwrap();
    let moves = [
        (None, Ori::Var),
        (None, Ori::Constant),
        (None, Ori::Joint),
        (Some(&t_aux.p), Ori::Path),
    ];
    for (aux, ori) in moves {
        let mv = CpMove::plan(
            g,
            &mk1,
            &t1,
            aux,
            &t2,
            ori,
            &lim,
            &axis,
            Profile::SCurve,
            100.0,
            0.012,
        )
        .unwrap_or_else(|e| panic!("{ori:?}: {e}"));
        let mut st = AxisState::at_rest(mk1, oat1);
        let n = mv.law.samples();
        assert!(n > 4, "{ori:?}: {n} samples");
        for k in 1..n {
            let m = allocation_counter::measure(|| {
                let step = cp_step(g, &mv, k, &mut st, &axis);
                std::hint::black_box(&step);
            });
            assert_eq!(m.count_total, 0, "cp_step allocated: {ori:?}, cycle {k}");
        }
        assert_eq!(
            st.mk[..6]
                .iter()
                .zip(&mk2[..6])
                .all(|(a, b)| (a - b).abs() < 1e-6),
            ori != Ori::Constant,
            "{ori:?}: the move ends at the goal axes (unless the orientation is held): {:?}",
            st.mk
        );
    }
    let mv = PtpMove::plan(&mk1, &mk2, &axis, 100.0, 100.0, Profile::Trapezoid, 0.012).unwrap();
    let mut st = AxisState::at_rest(mk1, oat1);
    for k in 1..mv.law.samples() {
        let m = allocation_counter::measure(|| {
            let step = ptp_step(g, &mv, k, &mut st, &axis);
            std::hint::black_box(&step);
        });
        assert_eq!(m.count_total, 0, "ptp_step allocated, cycle {k}");
    }
    assert_eq!(st.mk, mk2);
    // Blend windows: a LIN into a CIRC, a PTP into a PTP, a PTP into the LIN (and back).
    let plan = |g: &mut rho3_t35::TTRAFO_GLOBAL, a: &Frame, aux, b: &Frame| {
        CpMove::plan(
            g,
            &mk1,
            a,
            aux,
            b,
            Ori::Var,
            &lim,
            &axis,
            Profile::Trapezoid,
            100.0,
            0.012,
        )
        .unwrap()
    };
    let lin = plan(g, &t1, None, &t2);
    let back = plan(g, &t2, Some(&t_aux.p), &t1);
    let out_ptp =
        PtpMove::plan(&mk1, &mk2, &axis, 100.0, 100.0, Profile::Trapezoid, 0.012).unwrap();
    let in_ptp = PtpMove::plan(&mk2, &mk1, &axis, 100.0, 100.0, Profile::Trapezoid, 0.012).unwrap();
    let b = 4u32;
    let n = lin.law.cycles;
    let mut st = AxisState::at_rest(mk1, oat1);
    for k in 1..=n - b {
        assert!(cp_step(g, &lin, k, &mut st, &axis).stop.is_none());
    }
    let (mut v1, mut v2) = (st, st);
    let mut st2 = st;
    for j in 1..=b {
        let m = allocation_counter::measure(|| {
            let s = cp_blend_step(g, &lin, n - b + j, &back, j, &t2, &mut st, &axis);
            std::hint::black_box(&s);
            let s = ptp_blend_step(
                g,
                &out_ptp,
                out_ptp.law.cycles.saturating_sub(b) + j,
                &in_ptp,
                j,
                &mut st2,
                &axis,
            );
            std::hint::black_box(&s);
            let s = mixed_blend_step(
                g,
                &in_ptp,
                &lin,
                true,
                in_ptp.law.cycles.saturating_sub(b) + j,
                j,
                &mut v1,
                &mut st2,
                &axis,
            );
            std::hint::black_box(&s);
            let s = mixed_blend_step(
                g,
                &in_ptp,
                &lin,
                false,
                n - b + j,
                j,
                &mut v2,
                &mut st2,
                &axis,
            );
            std::hint::black_box(&s);
        });
        assert_eq!(m.count_total, 0, "a blend step allocated, window cycle {j}");
    }
}

#[test]
fn a_var_cycle_and_a_bent_cycle_allocate_nothing() {
    // A LIN whose programmed speed breaks slow axis limits, planned ahead (cp_vel = var, the
    // plan allocates before the move), with a wrist patch: every cycle from the table
    // through cp_step_at allocates nothing.
    let mut t35 = slot();
    let mk1 = field(&[10.0, 20.0, -30.0, 40.0, 50.0, 60.0, 5.0, -7.0]);
    let mk2 = field(&[25.0, 10.0, -15.0, 20.0, 65.0, 80.0, 5.0, -7.0]);
    let (t1, oat1) = tcp(&mut t35, &mk1);
    let (t2, _) = tcp(&mut t35, &mk2);
    let axis = AxisLimits {
        vel: [20.0; 6],
        acc: [100.0; 6],
        jerk: [1000.0; 6],
    };
    let lim = rho3_motion::program::default_limits();
    let g = t35.slot_mut(1).unwrap();
    for profile in [Profile::Trapezoid, Profile::SCurve] {
        let mut mv = CpMove::plan(
            g,
            &mk1,
            &t1,
            None,
            &t2,
            Ori::Var,
            &lim,
            &axis,
            profile,
            100.0,
            0.012,
        )
        .unwrap();
        mv.patches[0] = Some(rho3_t35::sing::WristPatch {
            r0: 0.5,
            half_width: 0.2,
            delta: [0.0, 1e-3, 0.0],
        });
        let st0 = AxisState::at_rest(mk1, oat1);
        let inp = rho3_motion::var::VarInput {
            g,
            start: &st0,
            axis: &axis,
            joints: None,
            length_mm: rho3_motion::lookahead::length(&mv),
        };
        let law = rho3_motion::var::plan(&inp, &mv)
            .unwrap()
            .expect("the programmed speed breaks the slow limits");
        let mut st = st0;
        for (k, r) in law.r.iter().enumerate().skip(1) {
            let m = allocation_counter::measure(|| {
                let step = cp_step_at(g, &mv, *r, &mut st, &axis);
                std::hint::black_box(&step);
            });
            assert_eq!(
                m.count_total, 0,
                "{profile:?}: cp_step_at allocated at cycle {k}"
            );
        }
    }
}
