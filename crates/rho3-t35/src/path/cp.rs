//! Continuous-path and PTP motion, one IPO cycle at a time: the real-time step the seed's
//! figure 2 draws (interpolate, transform, command the axes), with the axis checks of a
//! controller.
//!
//! A move is planned once ([`CpMove::plan`], [`PtpMove::plan`]); then every cycle k = 1..=N
//! calls [`cp_step`] (or [`ptp_step`]) with the [`AxisState`] of the previous cycle:
//! 1. `r = r(k)` from the [`TimeLaw`], `T_POS(r) = T_POS1 · DF(r)` (DF_LIN or DF_CIRC);
//! 2. the pose as RK (X, Y, Z, O, A, T; O, A, T unwrapped near the previous target's);
//! 3. `RTRANP35` seeded with the previous cycle's MK;
//! 4. per-axis speed and acceleration by backward differences over the cycle, and under
//!    [`Profile::SCurve`] the jerk by the same difference of accelerations, checked against
//!    [`AxisLimits`]; the first axis over its limit stops the move, naming it.
//!
//! A [`Ori::Joint`] move does not call RTRANP35: axes 4–6 are given by the time law, and
//! axes 1–3 are solved for the TCP position alone by a bounded Newton iteration on VTRANP35
//! (at most [`JOINT_MAX_ITER`] iterations of 4 VTRAN calls each).
//!
//! Work per step (no allocation, no loop without a bound): one drive-function evaluation
//! (≤ 12 `sin`/`cos`), one rotation-to-O-A-T conversion, one RTRANP35 (bounded by its own
//! `MAX_ITER`, see `docs/kinematics.md`), 6 speed and 6 acceleration checks (and 6 jerk
//! checks under the S-curve).
//! [`cp_deviation`] (the simulation's check, not part of the controller step) is one VTRAN.

// Axis loops index several arrays in parallel (MK, speeds, limits): indices read clearer.
#![allow(clippy::needless_range_loop)]

use super::cycle::{failed, finish, tcp};
pub use super::cycle::{AxisLimits, AxisState, Cycle, Step, Stop, LIMIT_TOL_REL};
pub use super::ptp::{ptp_step, PtpMove};
use crate::consts::{AX4, AX_EXT, DEG_TO_RAD, RAD_TO_DEG, RK_O};
use crate::df_circ::{circ_params, circ_pose, CircError, CircParams};
use crate::df_lin::{df_lin, lin_params, LinParams, Ori};
use crate::error::TransErr;
use crate::frame::{oat_from_rot, rot_oat, Frame, Vec3};
use crate::geom::{norm, rot_angle_between, sub};
use crate::layout::{REALFELD, TTRAFO_GLOBAL};
use crate::sing::{WristPatch, MAX_WRIST_PATCHES};
use crate::timelaw::{Channel, Profile, TimeLaw, TimeLawError};

/// Bound on the Newton iterations of a `joint` step (each: 4 VTRAN calls and a 3×3 solve).
pub const JOINT_MAX_ITER: u32 = 12;

/// Forward-difference step of the `joint` Newton Jacobian (degrees of axes 1–3).
pub const JOINT_FD_STEP_DEG: f64 = 1e-6;

/// Smallest |det| of the `joint` Jacobian (mm³/deg³) below which the position is singular.
pub const JOINT_EPS_DET: f64 = 1e-9;

/// Speed, acceleration, deceleration and jerk of one Cartesian quantity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dyn {
    /// Speed (mm/s or deg/s).
    pub vel: f64,
    /// Acceleration (mm/s² or deg/s²).
    pub acc: f64,
    /// Deceleration (mm/s² or deg/s², positive).
    pub dec: f64,
    /// Jerk (mm/s³ or deg/s³); S-curve only.
    pub jerk: f64,
}

impl Dyn {
    fn channel(&self, extent: f64) -> Channel {
        Channel {
            extent,
            vel: self.vel,
            acc: self.acc,
            dec: self.dec,
            jerk: self.jerk,
        }
    }
}

/// The Cartesian limits of a CP move: the path (mm), the swivel θ and the roll φ
/// (degrees; KUKA's ORI1 and ORI2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CpLimits {
    /// Path speed etc. (mm/s, mm/s², mm/s³).
    pub path: Dyn,
    /// Swivel (deg/s, deg/s², deg/s³); also bounds the turn of the path frame of a
    /// [`Ori::Path`] circle.
    pub ori1: Dyn,
    /// Roll (deg/s, deg/s², deg/s³).
    pub ori2: Dyn,
}

/// The geometry of a CP move.
// No boxing without allocation: the LIN variant simply carries unused room.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Geometry {
    /// DF_LIN.
    Lin(LinParams),
    /// DF_CIRC.
    Circ(CircParams),
}

/// Why a move cannot be planned.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// The three CIRC points give no circle.
    #[error(transparent)]
    Circ(CircError),
    /// The time law rejected the limits, override or cycle.
    #[error(transparent)]
    TimeLaw(TimeLawError),
    /// The goal pose has no solution from the start axes (RTRANP35's code).
    #[error("the target pose has no solution: TRANS_ERR {code} ({0})", code = .0.code())]
    Goal(TransErr),
    /// [`Ori::Path`] on a LIN move.
    #[error("orientation `path` is for CIRC moves only")]
    PathOnLin,
}

/// A planned CP move (LIN or CIRC).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CpMove {
    /// The start pose T_POS1 (TCP in the RKS).
    pub t1: Frame,
    /// The path.
    pub geom: Geometry,
    /// The orientation mode.
    pub ori: Ori,
    /// r(t).
    pub law: TimeLaw,
    /// Axes 4–6 at the start (deg); `joint` only.
    pub wrist_from: [f64; 3],
    /// Axes 4–6 of the goal solution (deg); `joint` only.
    pub wrist_to: [f64; 3],
    /// Orientation patches through the wrist singularity ([`crate::sing`]), in order of r;
    /// none unless the motion layer adds them (`sing_ori_tol_deg`).
    pub patches: [Option<WristPatch>; MAX_WRIST_PATCHES],
}

fn wrist(mk: &REALFELD) -> [f64; 3] {
    [mk[AX4], mk[AX4 + 1], mk[AX4 + 2]]
}

impl CpMove {
    /// Plans a LIN move (`aux = None`) or a CIRC move through `aux` from the TCP pose `t1`
    /// (at axes `mk1`) to `t2`.
    ///
    /// `g` is the kinematics slot: a `joint` move solves the goal axes there with RTRANP35
    /// from `mk1`. `axis` bounds the wrist channels of a `joint` move.
    #[allow(clippy::too_many_arguments)]
    pub fn plan(
        g: &mut TTRAFO_GLOBAL,
        mk1: &REALFELD,
        t1: &Frame,
        aux: Option<&Vec3>,
        t2: &Frame,
        ori: Ori,
        lim: &CpLimits,
        axis: &AxisLimits,
        profile: Profile,
        override_pct: f64,
        ipo_s: f64,
    ) -> Result<CpMove, PlanError> {
        let geom = match aux {
            None if ori == Ori::Path => return Err(PlanError::PathOnLin),
            None => Geometry::Lin(lin_params(t1, t2)),
            Some(a) => Geometry::Circ(circ_params(t1, a, t2, ori).map_err(PlanError::Circ)?),
        };
        let (mut wrist_from, mut wrist_to) = ([0.0; 3], [0.0; 3]);
        if ori == Ori::Joint {
            let mut goal = *mk1;
            let oat = oat_from_rot(&t2.r, [0.0; 3], g.VAR.v34().EPS_CA)
                .ok_or(PlanError::Goal(TransErr::DegenerateOrientation))?;
            let mut rk: REALFELD = [0.0; 20];
            rk[..3].copy_from_slice(&t2.p);
            for i in 0..3 {
                rk[RK_O + i] = oat.oat[i] * RAD_TO_DEG;
            }
            rk[AX_EXT..].copy_from_slice(&mk1[AX_EXT..]);
            g.rtran(&rk, &mut goal).map_err(PlanError::Goal)?;
            wrist_from = wrist(mk1);
            wrist_to = wrist(&goal);
        }
        let mut ch = [Channel {
            extent: 0.0,
            vel: 1.0,
            acc: 1.0,
            dec: 1.0,
            jerk: 1.0,
        }; 7];
        let (length, rot) = match &geom {
            Geometry::Lin(p) => (p.length(), *p),
            Geometry::Circ(c) => (c.length(), c.rot),
        };
        ch[0] = lim.path.channel(length);
        match ori {
            Ori::Var | Ori::Path => {
                ch[1] = lim.ori1.channel(libm::fabs(rot.theta) * RAD_TO_DEG);
                ch[2] = lim.ori2.channel(libm::fabs(rot.phi) * RAD_TO_DEG);
                if let (Ori::Path, Geometry::Circ(c)) = (ori, &geom) {
                    ch[3] = lim.ori1.channel(c.angle * RAD_TO_DEG);
                }
            }
            Ori::Joint => {
                for i in 0..3 {
                    ch[4 + i] = Channel {
                        extent: libm::fabs(wrist_to[i] - wrist_from[i]),
                        vel: axis.vel[AX4 + i],
                        acc: axis.acc[AX4 + i],
                        dec: axis.acc[AX4 + i],
                        jerk: axis.jerk[AX4 + i],
                    };
                }
            }
            Ori::Constant => {}
        }
        let law = TimeLaw::plan(profile, &ch, override_pct, ipo_s).map_err(PlanError::TimeLaw)?;
        Ok(CpMove {
            t1: *t1,
            geom,
            ori,
            law,
            wrist_from,
            wrist_to,
            patches: [None; MAX_WRIST_PATCHES],
        })
    }

    /// The commanded `T_POS(r)`: the programmed pose, bent by the wrist patches where they
    /// reach (for `joint`, the orientation is the start's: the axes decide it).
    pub fn target(&self, r: f64) -> Frame {
        let mut t = self.programmed(r);
        for p in self.patches.iter().flatten() {
            t = p.apply(&t, r);
        }
        t
    }

    /// The programmed `T_POS(r)`, without the wrist patches: what deviations are measured
    /// against.
    pub fn programmed(&self, r: f64) -> Frame {
        match &self.geom {
            Geometry::Lin(p) => self.t1.mul(&df_lin(p, self.ori, r)),
            Geometry::Circ(c) => circ_pose(c, r),
        }
    }

    /// The end pose the move reaches (`T_POS(1)`; for `constant`, the start orientation).
    pub fn end(&self) -> Frame {
        self.target(1.0)
    }
}

/// A solved CP target: the RK target (mm, deg), the axes and RTRANP35's iterations.
pub(crate) type Solved = ([f64; 6], REALFELD, i16);

/// RTRANP35 of the pose `t` from `seed` (its axes, external axes and O, A, T as the old
/// values), the orientation converted with the slot's `EPS_CA`: the RK target (mm, deg), the
/// axes and the iterations; on failure the target as far as it was formed (the position alone
/// when `t` has no O, A, T) and the code.
pub(crate) fn solve_pose(
    g: &mut TTRAFO_GLOBAL,
    t: &Frame,
    seed: &AxisState,
) -> Result<Solved, ([f64; 6], TransErr)> {
    let target = pose_rk(t, &seed.oat, g.VAR.v34().EPS_CA)
        .map_err(|e| ([t.p[0], t.p[1], t.p[2], 0.0, 0.0, 0.0], e))?;
    let mut rk: REALFELD = [0.0; 20];
    rk[..6].copy_from_slice(&target);
    rk[AX_EXT..].copy_from_slice(&seed.mk[AX_EXT..]);
    let mut mk = seed.mk;
    let iter = g.rtran(&rk, &mut mk).map_err(|e| (target, e))?;
    Ok((target, mk, iter))
}

/// The pose as RK X..T (mm, deg), its O, A, T unwrapped near `old` (deg); code 1 when the
/// orientation has no O, A, T within `eps_ca` (the slot's `EPS_CA`). The one conversion of a
/// frame to RK that the CP cycle, the blends and the motion layer's checks share.
pub fn pose_rk(t: &Frame, old: &[f64; 3], eps_ca: f64) -> Result<[f64; 6], TransErr> {
    let o = [
        old[0] * DEG_TO_RAD,
        old[1] * DEG_TO_RAD,
        old[2] * DEG_TO_RAD,
    ];
    let oat = oat_from_rot(&t.r, o, eps_ca).ok_or(TransErr::DegenerateOrientation)?;
    Ok([
        t.p[0],
        t.p[1],
        t.p[2],
        oat.oat[0] * RAD_TO_DEG,
        oat.oat[1] * RAD_TO_DEG,
        oat.oat[2] * RAD_TO_DEG,
    ])
}

/// One IPO cycle of a CP move: sample `k` (1..=N) from the state of cycle k − 1.
///
/// Without a stop the state moves to this cycle. On a stop (RTRAN failure or an axis over
/// its limit) the state is left as it was and the cycle's record comes with the reason.
pub fn cp_step(
    g: &mut TTRAFO_GLOBAL,
    mv: &CpMove,
    k: u32,
    st: &mut AxisState,
    lim: &AxisLimits,
) -> Step {
    cp_step_at(g, mv, mv.law.r_sample(k), st, lim)
}

/// [`cp_step`] at the path parameter `r` itself: the cycle of a move whose samples were
/// planned ahead (`cp_vel = var`), or a point of its joint path. The same steps, the same
/// checks (on the time law's IPO cycle and profile).
pub fn cp_step_at(
    g: &mut TTRAFO_GLOBAL,
    mv: &CpMove,
    r: f64,
    st: &mut AxisState,
    lim: &AxisLimits,
) -> Step {
    let t = mv.target(r);
    if mv.ori == Ori::Joint {
        return joint_step(g, mv, r, &t.p, st, lim);
    }
    match solve_pose(g, &t, st) {
        Ok((target, mk, iter)) => finish(st, r, target, mk, iter, &mv.law, lim),
        Err((target, e)) => failed(st, r, target, e),
    }
}

/// `joint`: axes 4–6 from the time law, axes 1–3 by Newton on the TCP position.
fn joint_step(
    g: &mut TTRAFO_GLOBAL,
    mv: &CpMove,
    r: f64,
    p: &Vec3,
    st: &mut AxisState,
    lim: &AxisLimits,
) -> Step {
    let mut mk = st.mk;
    for i in 0..3 {
        mk[AX4 + i] = if r >= 1.0 {
            mv.wrist_to[i]
        } else {
            mv.wrist_from[i] + r * (mv.wrist_to[i] - mv.wrist_from[i])
        };
    }
    let tol = g.VAR.v34().TOL_POS;
    let mut oat = st.oat;
    let mut iter: i16 = 0;
    let fail = |st: &AxisState, oat: &[f64; 3], e| {
        failed(st, r, [p[0], p[1], p[2], oat[0], oat[1], oat[2]], e)
    };
    loop {
        let pos = match tcp(g, &mk, &mut oat) {
            Ok(x) => x,
            Err(e) => return fail(st, &oat, e),
        };
        let e = sub(p, &pos);
        if norm(&e) <= tol {
            break;
        }
        if iter as u32 >= JOINT_MAX_ITER {
            return fail(st, &oat, TransErr::NotConverged);
        }
        iter += 1;
        // Jacobian of the position over axes 1–3 (mm/deg), by forward differences.
        let mut jac = [[0.0; 3]; 3];
        for c in 0..3 {
            let mut m = mk;
            m[c] += JOINT_FD_STEP_DEG;
            let mut o = oat;
            let q = match tcp(g, &m, &mut o) {
                Ok(x) => x,
                Err(e) => return fail(st, &oat, e),
            };
            for row in 0..3 {
                jac[row][c] = (q[row] - pos[row]) / JOINT_FD_STEP_DEG;
            }
        }
        match solve3(&jac, &e) {
            Some(d) => {
                for c in 0..3 {
                    mk[c] += d[c];
                }
            }
            None => return fail(st, &oat, TransErr::ShoulderSingular),
        }
    }
    let target = [p[0], p[1], p[2], oat[0], oat[1], oat[2]];
    finish(st, r, target, mk, iter, &mv.law, lim)
}

/// `x` with `m·x = b` by Cramer's rule, or `None` when |det| < [`JOINT_EPS_DET`].
fn solve3(m: &[[f64; 3]; 3], b: &Vec3) -> Option<Vec3> {
    let det = |a: &[[f64; 3]; 3]| {
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
            - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    };
    let d = det(m);
    if d.is_nan() || libm::fabs(d) < JOINT_EPS_DET {
        return None;
    }
    let mut x = [0.0; 3];
    for (c, xc) in x.iter_mut().enumerate() {
        let mut a = *m;
        for row in 0..3 {
            a[row][c] = b[row];
        }
        *xc = det(&a) / d;
    }
    Some(x)
}

/// Path deviation of a cycle's axes against its programmed target: the TCP of
/// VTRANP35(`mk`) vs `T_POS(r)` without the wrist patches, as (mm, deg); so a patch's bend
/// shows as orientation deviation. For `joint` the orientation has no target and reads 0.
pub fn cp_deviation(g: &mut TTRAFO_GLOBAL, mv: &CpMove, c: &Cycle) -> Result<(f64, f64), TransErr> {
    let mut oat = [c.target[3], c.target[4], c.target[5]];
    let pos = tcp(g, &c.mk, &mut oat)?;
    let t = mv.programmed(c.r);
    let mm = norm(&sub(&pos, &t.p));
    if mv.ori == Ori::Joint {
        return Ok((mm, 0.0));
    }
    let actual = rot_oat(
        oat[0] * DEG_TO_RAD,
        oat[1] * DEG_TO_RAD,
        oat[2] * DEG_TO_RAD,
    );
    Ok((mm, rot_angle_between(&actual, &t.r) * RAD_TO_DEG))
}

#[cfg(test)]
mod tests {
    //! The CP steps on the piap120 arm (no tool).
    #![allow(clippy::needless_range_loop)]

    extern crate std;
    use std::vec::Vec;

    use super::*;
    use crate::frame::mat_mul;
    use crate::geom::rot_axis;
    use crate::path::testing::{axes, cart, pose, slot, AXES, WIDE};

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
        g.rtran(&rkf, &mut mk1).unwrap();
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
            Stop::AxisSpeed { axis, value, limit }
            | Stop::AxisAccel { axis, value, limit }
            | Stop::AxisJerk { axis, value, limit } => {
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
    fn a_scurve_lin_over_a_small_jerk_limit_stops_naming_the_axis_and_trapezoid_does_not_check_it()
    {
        let mut g = slot();
        let mk1 = axes([10.0, 5.0, -10.0, 20.0, 40.0, -30.0]);
        let mk2 = axes([-35.0, 25.0, 10.0, -30.0, 60.0, 40.0]);
        let (t1, oat1) = pose(&mut g, &mk1);
        let (t2, _) = pose(&mut g, &mk2);
        // A1 turns by 45° on this LIN: its jerk limit 100 deg/s³ instead of 4000.
        let mut soft = AXES;
        soft.jerk[0] = 100.0;
        let plan = |g: &mut TTRAFO_GLOBAL, profile| {
            CpMove::plan(
                g,
                &mk1,
                &t1,
                None,
                &t2,
                Ori::Var,
                &cart(1000.0),
                &AXES,
                profile,
                100.0,
                0.012,
            )
            .unwrap()
        };
        // Within the machine's own jerk limits the S-curve LIN runs through.
        let scurve = plan(&mut g, Profile::SCurve);
        let (_, stop) = run(&mut g, &scurve, &mk1, oat1, &AXES);
        assert!(stop.is_none(), "{stop:?}");
        // Over the small one it stops, and the stopping cycle's jerk is the finite difference
        // of its acceleration: every cycle before it was within the limit.
        let (cycles, stop) = run(&mut g, &scurve, &mk1, oat1, &soft);
        let (k, s) = stop.expect("the S-curve LIN must stop at A1's jerk limit");
        let Stop::AxisJerk { axis, value, limit } = s else {
            panic!("expected an axis jerk stop, got {s}")
        };
        assert_eq!((axis, limit), (0, 100.0));
        assert!(value > 100.0 * (1.0 + LIMIT_TOL_REL));
        let dt = scurve.law.ipo;
        let jerk = |i: usize, a: usize| {
            let before = if i == 0 { 0.0 } else { cycles[i - 1].acc[a] };
            (cycles[i].acc[a] - before) / dt
        };
        assert_eq!(cycles.len() as u32, k);
        assert!((jerk(cycles.len() - 1, 0).abs() - value).abs() <= 1e-9 * value);
        for i in 0..cycles.len() - 1 {
            assert!(
                jerk(i, 0).abs() <= 100.0 * (1.0 + LIMIT_TOL_REL),
                "cycle {}",
                i + 1
            );
        }
        let msg = std::format!("{s}");
        assert!(msg.starts_with("axis jerk exceeded A1: "), "{msg}");
        assert!(msg.ends_with(" deg/s³ > 100 deg/s³"), "{msg}");
        // The trapezoid's jerk is unbounded by design: not checked, the same limits pass.
        let trap = plan(&mut g, Profile::Trapezoid);
        let (cycles, stop) = run(&mut g, &trap, &mk1, oat1, &soft);
        assert!(stop.is_none(), "{stop:?}");
        let peak = (1..cycles.len())
            .map(|i| ((cycles[i].acc[0] - cycles[i - 1].acc[0]) / dt).abs())
            .fold(0.0, f64::max);
        assert!(
            peak > 100.0,
            "the trapezoid LIN's A1 jerk peaks at {peak} deg/s³"
        );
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

    #[test]
    fn plan_errors_read_as_their_cause() {
        use std::string::ToString;
        assert_eq!(
            PlanError::Goal(TransErr::OutOfReach).to_string(),
            "the target pose has no solution: TRANS_ERR 2 (TRANS_ERR 2: RTRAN: wrist point \
             beyond the arm's reach)"
        );
        assert_eq!(
            PlanError::Circ(CircError::Colinear).to_string(),
            CircError::Colinear.text()
        );
        assert_eq!(
            PlanError::TimeLaw(TimeLawError::BadChannel(3)).to_string(),
            "time law: channel 3 has a bad extent or a limit that is not finite and > 0"
        );
        assert_eq!(
            PlanError::PathOnLin.to_string(),
            "orientation `path` is for CIRC moves only"
        );
        let e = Stop::AxisAccel {
            axis: 0,
            value: 410.04,
            limit: 400.0,
        };
        assert_eq!(
            e.to_string(),
            "axis acceleration exceeded A1: 410.0 deg/s² > 400 deg/s²"
        );
        let e = Stop::AxisJerk {
            axis: 5,
            value: 12345.67,
            limit: 12000.0,
        };
        assert_eq!(
            e.to_string(),
            "axis jerk exceeded A6: 12345.7 deg/s³ > 12000 deg/s³"
        );
    }
}
