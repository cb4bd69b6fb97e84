//! What every IPO cycle of a move shares, CP or PTP: the axis state carried from cycle to
//! cycle, the cycle's record, the axis speed, acceleration and (S-curve) jerk checks against
//! the machine's limits, and why a move stops.

// Axis loops index several arrays in parallel (MK, speeds, limits): indices read clearer.
#![allow(clippy::needless_range_loop)]

use crate::consts::{RK_O, RK_T};
use crate::error::TransErr;
use crate::frame::Vec3;
use crate::layout::{REALFELD, TTRAFO_GLOBAL};
use crate::timelaw::{Profile, TimeLaw};

/// Relative slack of the axis checks (dimensionless): a speed, acceleration or jerk is over its
/// limit when it exceeds `limit·(1 + LIMIT_TOL_REL)`. It absorbs the rounding of the
/// backward differences (about 1e-12 relative at 12 ms), so that a move planned exactly at
/// a limit passes.
pub const LIMIT_TOL_REL: f64 = 1e-9;

/// Axis speed, acceleration and jerk limits of axes 1–6 (machine data).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisLimits {
    /// Speed (deg/s), each > 0.
    pub vel: [f64; 6],
    /// Acceleration (deg/s²), each > 0.
    pub acc: [f64; 6],
    /// Jerk (deg/s³), each > 0: planned by S-curve PTP and `joint` moves, checked every
    /// cycle of every S-curve move (not under the trapezoid, whose jerk is unbounded).
    pub jerk: [f64; 6],
}

/// The state the next cycle starts from: the previous cycle's axes, speeds and accelerations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisState {
    /// MK of the previous cycle (deg): RTRANP35's old values.
    pub mk: REALFELD,
    /// Axis speeds of the previous cycle (deg/s).
    pub vel: [f64; 6],
    /// Axis accelerations of the previous cycle (deg/s²): the S-curve jerk check's
    /// previous value.
    pub acc: [f64; 6],
    /// O, A, T of the previous target (deg): the old values of the next target's angles.
    pub oat: [f64; 3],
}

impl AxisState {
    /// At rest at `mk`, with `oat` the O, A, T of its TCP (deg): speeds and accelerations 0,
    /// as if the axes had stood there for ever (so the first cycle's acceleration and jerk
    /// are differences against 0, as a user's would be from the recorded start).
    pub fn at_rest(mk: REALFELD, oat: [f64; 3]) -> AxisState {
        AxisState {
            mk,
            vel: [0.0; 6],
            acc: [0.0; 6],
            oat,
        }
    }
}

/// What one cycle produced.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cycle {
    /// The path parameter r.
    pub r: f64,
    /// The target T_POS(r) as RK: X, Y, Z (mm), O, A, T (deg).
    pub target: [f64; 6],
    /// The commanded axes (deg); on an RTRAN failure the previous ones.
    pub mk: REALFELD,
    /// Axis speeds (deg/s).
    pub vel: [f64; 6],
    /// Axis accelerations (deg/s²).
    pub acc: [f64; 6],
    /// IK iterations (RTRAN outer iterations; Newton iterations for `joint`; 0 for PTP).
    pub iter: i16,
    /// `TRANS_ERR` of the cycle's transformation (0 on success).
    pub trans_err: i16,
}

/// The outcome of one cycle: its record, and the reason the move stops there, if it does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// What the cycle produced (on a stop: what it would have commanded, or for a failed
    /// transformation the previous axes and the code).
    pub cycle: Cycle,
    /// `None`: the cycle is done and the state has moved on. `Some`: the move stops here and
    /// the state is as it was.
    pub stop: Option<Stop>,
}

/// Why a move stopped at a cycle.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum Stop {
    /// The transformation failed on the target pose (RK, mm and deg).
    #[error(
        "transformation failed: TRANS_ERR {} ({err}) at X {:.3} Y {:.3} Z {:.3} O {:.3} A {:.3} T {:.3}",
        .err.code(), .pose[0], .pose[1], .pose[2], .pose[3], .pose[4], .pose[5]
    )]
    Trans {
        /// The code.
        err: TransErr,
        /// The pose.
        pose: [f64; 6],
    },
    /// An axis (0-based) would exceed its speed limit (deg/s).
    #[error("axis speed exceeded A{}: {value:.1} deg/s > {limit} deg/s", .axis + 1)]
    AxisSpeed {
        /// Axis index, 0 for A1.
        axis: usize,
        /// The speed it would reach.
        value: f64,
        /// Its limit.
        limit: f64,
    },
    /// An axis (0-based) would exceed its acceleration limit (deg/s²).
    #[error("axis acceleration exceeded A{}: {value:.1} deg/s² > {limit} deg/s²", .axis + 1)]
    AxisAccel {
        /// Axis index, 0 for A1.
        axis: usize,
        /// The acceleration it would reach (absolute value).
        value: f64,
        /// Its limit.
        limit: f64,
    },
    /// An axis (0-based) would exceed its jerk limit (deg/s³); S-curve moves only.
    #[error("axis jerk exceeded A{}: {value:.1} deg/s³ > {limit} deg/s³", .axis + 1)]
    AxisJerk {
        /// Axis index, 0 for A1.
        axis: usize,
        /// The jerk it would reach (absolute value).
        value: f64,
        /// Its limit.
        limit: f64,
    },
}

/// Speeds and accelerations of `mk` after `prev` over one cycle, and the first limit broken:
/// every speed, then every acceleration, then (when `jerk` is set: S-curve moves) every jerk
/// `(acc − prev.acc)/dt`, each against its limit with the slack [`LIMIT_TOL_REL`].
pub(crate) fn axis_check(
    prev: &AxisState,
    mk: &REALFELD,
    dt: f64,
    jerk: bool,
    lim: &AxisLimits,
) -> ([f64; 6], [f64; 6], Option<Stop>) {
    let mut vel = [0.0; 6];
    let mut acc = [0.0; 6];
    for i in 0..6 {
        vel[i] = (mk[i] - prev.mk[i]) / dt;
        acc[i] = (vel[i] - prev.vel[i]) / dt;
    }
    for i in 0..6 {
        if libm::fabs(vel[i]) > lim.vel[i] * (1.0 + LIMIT_TOL_REL) {
            let s = Stop::AxisSpeed {
                axis: i,
                value: libm::fabs(vel[i]),
                limit: lim.vel[i],
            };
            return (vel, acc, Some(s));
        }
    }
    for i in 0..6 {
        if libm::fabs(acc[i]) > lim.acc[i] * (1.0 + LIMIT_TOL_REL) {
            let s = Stop::AxisAccel {
                axis: i,
                value: libm::fabs(acc[i]),
                limit: lim.acc[i],
            };
            return (vel, acc, Some(s));
        }
    }
    if jerk {
        for i in 0..6 {
            let j = libm::fabs((acc[i] - prev.acc[i]) / dt);
            if j > lim.jerk[i] * (1.0 + LIMIT_TOL_REL) {
                let s = Stop::AxisJerk {
                    axis: i,
                    value: j,
                    limit: lim.jerk[i],
                };
                return (vel, acc, Some(s));
            }
        }
    }
    (vel, acc, None)
}

/// Finishes a cycle of a move on `law`: the axis checks (jerk under [`Profile::SCurve`]
/// only), then the state moves on unless a limit is broken.
pub(crate) fn finish(
    st: &mut AxisState,
    r: f64,
    target: [f64; 6],
    mk: REALFELD,
    iter: i16,
    law: &TimeLaw,
    lim: &AxisLimits,
) -> Step {
    let jerk = law.profile == Profile::SCurve;
    let (vel, acc, stop) = axis_check(st, &mk, law.ipo, jerk, lim);
    let cycle = Cycle {
        r,
        target,
        mk,
        vel,
        acc,
        iter,
        trans_err: 0,
    };
    if stop.is_none() {
        st.mk = mk;
        st.vel = vel;
        st.acc = acc;
        st.oat = [target[3], target[4], target[5]];
    }
    Step { cycle, stop }
}

/// The cycle record of a failed transformation: the previous axes, the code.
pub(crate) fn failed(st: &AxisState, r: f64, target: [f64; 6], err: TransErr) -> Step {
    Step {
        stop: Some(Stop::Trans { err, pose: target }),
        cycle: Cycle {
            r,
            target,
            mk: st.mk,
            vel: st.vel,
            acc: [0.0; 6],
            iter: 0,
            trans_err: err.code(),
        },
    }
}

/// A cycle on commanded axes `mk` (PTP and the blends in joint space): VTRANP35 for the
/// record's target (O, A, T unwrapped to the previous target's), then [`finish`].
pub(crate) fn axes_cycle(
    g: &mut TTRAFO_GLOBAL,
    st: &mut AxisState,
    r: f64,
    mk: REALFELD,
    iter: i16,
    law: &TimeLaw,
    lim: &AxisLimits,
) -> Step {
    let mut oat = st.oat;
    match tcp(g, &mk, &mut oat) {
        Ok(p) => finish(
            st,
            r,
            [p[0], p[1], p[2], oat[0], oat[1], oat[2]],
            mk,
            iter,
            law,
            lim,
        ),
        Err(e) => failed(st, r, [0.0; 6], e),
    }
}

/// TCP position (mm) of `mk`, with `oat` as VTRAN's old O, A, T; the orientation to `oat`.
pub(crate) fn tcp(
    g: &mut TTRAFO_GLOBAL,
    mk: &REALFELD,
    oat: &mut [f64; 3],
) -> Result<Vec3, TransErr> {
    let mut rk: REALFELD = [0.0; 20];
    rk[RK_O..=RK_T].copy_from_slice(oat);
    g.vtran(mk, &mut rk)?;
    oat.copy_from_slice(&rk[RK_O..=RK_T]);
    Ok([rk[0], rk[1], rk[2]])
}

#[cfg(test)]
mod tests {
    extern crate std;
    use std::string::ToString;

    use super::*;
    use crate::path::testing::AXES;

    /// A trapezoid time law on the 12 ms IPO cycle.
    fn law() -> TimeLaw {
        let ch = crate::timelaw::Channel {
            extent: 1.0,
            vel: 1.0,
            acc: 1.0,
            dec: 1.0,
            jerk: 1.0,
        };
        TimeLaw::plan(Profile::Trapezoid, &[ch], 100.0, 0.012).unwrap()
    }

    fn state() -> AxisState {
        let mut mk = [0.0; 20];
        mk[..6].copy_from_slice(&[10.0, 20.0, 30.0, 40.0, 50.0, 60.0]);
        let mut st = AxisState::at_rest(mk, [1.0, 2.0, 3.0]);
        st.vel[1] = 100.0;
        st
    }

    #[test]
    fn the_first_axis_over_its_speed_limit_stops_before_any_acceleration() {
        let st = state();
        let mut mk = st.mk;
        mk[1] += 0.012 * 110.0; // A2 at 110 deg/s of 115: its acceleration 833 of 400 deg/s²
        mk[3] -= 0.012 * 300.0; // A4 at 300 deg/s of 280
        let (vel, acc, stop) = axis_check(&st, &mk, 0.012, false, &AXES);
        assert!((vel[3] + 300.0).abs() < 1e-9 && (acc[1] - 833.33).abs() < 0.01);
        let Some(Stop::AxisSpeed { axis, value, limit }) = stop else {
            panic!("{stop:?}")
        };
        assert_eq!((axis, limit), (3, 280.0));
        assert!((value - 300.0).abs() < 1e-9);
        let s = Stop::AxisSpeed { axis, value, limit };
        assert_eq!(
            s.to_string(),
            "axis speed exceeded A4: 300.0 deg/s > 280 deg/s"
        );
    }

    #[test]
    fn the_jerk_is_checked_after_the_accelerations_under_the_scurve_only() {
        // From rest: A1 at 1.2 deg/s, 100 deg/s², jerk 100/0.012 = 8333 deg/s³ of 4000.
        let st = AxisState::at_rest(state().mk, [0.0; 3]);
        let mut mk = st.mk;
        mk[0] += 0.012 * 1.2;
        let (_, acc, stop) = axis_check(&st, &mk, 0.012, false, &AXES);
        assert_eq!(stop, None, "no jerk check without the flag (trapezoid)");
        let (_, _, stop) = axis_check(&st, &mk, 0.012, true, &AXES);
        let Some(Stop::AxisJerk { axis, value, limit }) = stop else {
            panic!("{stop:?}")
        };
        assert_eq!((axis, limit), (0, 4000.0));
        assert!((value - 100.0 / 0.012).abs() < 1e-6, "{value}");
        // With the previous acceleration carried in the state, the same step is within.
        let mut moving = st;
        moving.acc[0] = acc[0] - 0.5 * 4000.0 * 0.012;
        let (_, _, stop) = axis_check(&moving, &mk, 0.012, true, &AXES);
        assert_eq!(stop, None);
        moving.acc[0] = acc[0] - 1.01 * 4000.0 * 0.012;
        let (_, _, stop) = axis_check(&moving, &mk, 0.012, true, &AXES);
        assert!(
            matches!(stop, Some(Stop::AxisJerk { axis: 0, .. })),
            "{stop:?}"
        );
        // A speed or acceleration over its limit is named first.
        let mut fast = mk;
        fast[0] += 0.012 * 200.0;
        let (_, _, stop) = axis_check(&st, &fast, 0.012, true, &AXES);
        assert!(
            matches!(stop, Some(Stop::AxisSpeed { axis: 0, .. })),
            "{stop:?}"
        );
        assert_eq!(
            Stop::AxisJerk {
                axis: 1,
                value: 4100.04,
                limit: 4000.0
            }
            .to_string(),
            "axis jerk exceeded A2: 4100.0 deg/s³ > 4000 deg/s³"
        );
    }

    #[test]
    fn a_stop_leaves_the_state_and_a_pass_moves_it_on() {
        let mut st = state();
        let before = st;
        let mut mk = st.mk;
        mk[0] += 0.012 * 1.2; // 1.2 deg/s, 100 deg/s² from rest
        let step = finish(&mut st, 0.5, [0.0; 6], mk, 3, &law(), &AXES);
        assert!(step.stop.is_some(), "A2 brakes from 100 deg/s at once");
        assert_eq!(st, before);
        st.vel[1] = 0.0;
        let step = finish(
            &mut st,
            0.5,
            [1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
            mk,
            3,
            &law(),
            &AXES,
        );
        assert_eq!(step.stop, None);
        assert_eq!((st.mk, st.oat), (mk, [4.0, 5.0, 6.0]));
        let f = failed(&st, 0.7, [0.0; 6], TransErr::OutOfReach);
        assert_eq!((f.cycle.trans_err, f.cycle.mk), (2, st.mk));
        let e = Stop::Trans {
            err: TransErr::OutOfReach,
            pose: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
        };
        assert_eq!(
            e.to_string(),
            "transformation failed: TRANS_ERR 2 (TRANS_ERR 2: RTRAN: wrist point beyond the \
             arm's reach) at X 1.000 Y 2.000 Z 3.000 O 4.000 A 5.000 T 6.000"
        );
    }
}
