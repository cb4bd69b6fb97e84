//! Continuous-path and PTP motion, one IPO cycle at a time: the real-time step the seed's
//! figure 2 draws (interpolate, transform, command the axes), with the axis checks of a
//! controller.
//!
//! A move is planned once ([`CpMove::plan`], [`PtpMove::plan`]); then every cycle k = 1..=N
//! calls [`cp_step`] (or [`ptp_step`]) with the [`AxisState`] of the previous cycle:
//! 1. `r = r(k)` from the [`TimeLaw`], `T_POS(r) = T_POS1 · DF(r)` (DF_LIN or DF_CIRC);
//! 2. the pose as RK (X, Y, Z, O, A, T; O, A, T unwrapped near the previous target's);
//! 3. `RTRANP35` seeded with the previous cycle's MK;
//! 4. per-axis speed and acceleration by backward differences over the cycle, checked
//!    against [`AxisLimits`]; the first axis over its limit stops the move, naming it.
//!
//! A [`Ori::Joint`] move does not call RTRANP35: axes 4–6 are given by the time law, and
//! axes 1–3 are solved for the TCP position alone by a bounded Newton iteration on VTRANP35
//! (at most [`JOINT_MAX_ITER`] iterations of 4 VTRAN calls each).
//!
//! Work per step (no allocation, no loop without a bound): one drive-function evaluation
//! (≤ 12 `sin`/`cos`), one rotation-to-O-A-T conversion, one RTRANP35 (bounded by its own
//! `MAX_ITER`, see `docs/kinematics.md`), 6 speed and 6 acceleration checks.
//! [`cp_deviation`] (the simulation's check, not part of the controller step) is one VTRAN.

// Axis loops index several arrays in parallel (MK, speeds, limits): indices read clearer.
#![allow(clippy::needless_range_loop)]

use crate::consts::{AX4, AX_EXT, DEG_TO_RAD, RAD_TO_DEG, RK_O, RK_T};
use crate::df_circ::{circ_params, circ_pose, CircError, CircParams};
use crate::df_lin::{df_lin, lin_params, LinParams, Ori};
use crate::error::TransErr;
use crate::frame::{oat_from_rot, rot_oat, Frame, Vec3};
use crate::geom::{norm, rot_angle_between, sub};
use crate::layout::{REALFELD, TTRAFO_GLOBAL};
use crate::timelaw::{Channel, Profile, TimeLaw, TimeLawError};
use crate::trafo::{rtran, vtran};

/// Relative slack of the axis checks (dimensionless): a speed or acceleration is over its
/// limit when it exceeds `limit·(1 + LIMIT_TOL_REL)`. It absorbs the rounding of the
/// backward differences (about 1e-12 relative at 12 ms), so that a move planned exactly at
/// a limit passes.
pub const LIMIT_TOL_REL: f64 = 1e-9;

/// Bound on the Newton iterations of a `joint` step (each: 4 VTRAN calls and a 3×3 solve).
pub const JOINT_MAX_ITER: u32 = 12;

/// Forward-difference step of the `joint` Newton Jacobian (degrees of axes 1–3).
pub const JOINT_FD_STEP_DEG: f64 = 1e-6;

/// Smallest |det| of the `joint` Jacobian (mm³/deg³) below which the position is singular.
pub const JOINT_EPS_DET: f64 = 1e-9;

/// Axis speed, acceleration and jerk limits of axes 1–6 (machine data).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisLimits {
    /// Speed (deg/s), each > 0.
    pub vel: [f64; 6],
    /// Acceleration (deg/s²), each > 0.
    pub acc: [f64; 6],
    /// Jerk (deg/s³), each > 0; used by S-curve PTP and `joint` moves only.
    pub jerk: [f64; 6],
}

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
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PlanError {
    /// The three CIRC points give no circle.
    Circ(CircError),
    /// The time law rejected the limits, override or cycle.
    TimeLaw(TimeLawError),
    /// The goal pose has no solution from the start axes (RTRANP35's code).
    Goal(TransErr),
    /// [`Ori::Path`] on a LIN move.
    PathOnLin,
}

impl core::fmt::Display for PlanError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            PlanError::Circ(e) => write!(f, "{e}"),
            PlanError::TimeLaw(e) => write!(f, "{e}"),
            PlanError::Goal(e) => write!(
                f,
                "the target pose has no solution: TRANS_ERR {} ({e})",
                e.code()
            ),
            PlanError::PathOnLin => f.write_str("orientation `path` is for CIRC moves only"),
        }
    }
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
}

/// The state the next cycle starts from: the previous cycle's axes and speeds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisState {
    /// MK of the previous cycle (deg): RTRANP35's old values.
    pub mk: REALFELD,
    /// Axis speeds of the previous cycle (deg/s).
    pub vel: [f64; 6],
    /// O, A, T of the previous target (deg): the old values of the next target's angles.
    pub oat: [f64; 3],
}

impl AxisState {
    /// At rest at `mk`, with `oat` the O, A, T of its TCP (deg).
    pub fn at_rest(mk: REALFELD, oat: [f64; 3]) -> AxisState {
        AxisState {
            mk,
            vel: [0.0; 6],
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
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stop {
    /// The transformation failed on the target pose (RK, mm and deg).
    Trans {
        /// The code.
        err: TransErr,
        /// The pose.
        pose: [f64; 6],
    },
    /// An axis (0-based) would exceed its speed limit (deg/s).
    AxisSpeed {
        /// Axis index, 0 for A1.
        axis: usize,
        /// The speed it would reach.
        value: f64,
        /// Its limit.
        limit: f64,
    },
    /// An axis (0-based) would exceed its acceleration limit (deg/s²).
    AxisAccel {
        /// Axis index, 0 for A1.
        axis: usize,
        /// The acceleration it would reach (absolute value).
        value: f64,
        /// Its limit.
        limit: f64,
    },
}

impl core::fmt::Display for Stop {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Stop::Trans { err, pose } => write!(
                f,
                "transformation failed: TRANS_ERR {} ({err}) at X {:.3} Y {:.3} Z {:.3} O {:.3} A {:.3} T {:.3}",
                err.code(),
                pose[0],
                pose[1],
                pose[2],
                pose[3],
                pose[4],
                pose[5]
            ),
            Stop::AxisSpeed { axis, value, limit } => write!(
                f,
                "axis speed exceeded A{}: {:.1} deg/s > {} deg/s",
                axis + 1,
                value,
                limit
            ),
            Stop::AxisAccel { axis, value, limit } => write!(
                f,
                "axis acceleration exceeded A{}: {:.1} deg/s² > {} deg/s²",
                axis + 1,
                value,
                limit
            ),
        }
    }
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
            rtran(g, &rk, &mut goal).map_err(PlanError::Goal)?;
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
        })
    }

    /// `T_POS(r)` (for `joint`, the orientation is the start's: the axes decide it).
    pub fn target(&self, r: f64) -> Frame {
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

/// Speeds and accelerations of `mk` after `prev` over one cycle, and the first limit broken.
fn axis_check(
    prev: &AxisState,
    mk: &REALFELD,
    dt: f64,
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
    (vel, acc, None)
}

/// The pose as RK, its O, A, T unwrapped near `old` (deg).
fn pose_rk(t: &Frame, old: &[f64; 3], eps_ca: f64) -> Result<[f64; 6], TransErr> {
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

/// Finishes a cycle: the axis checks, then the state moves on unless a limit is broken.
fn finish(
    st: &mut AxisState,
    r: f64,
    target: [f64; 6],
    mk: REALFELD,
    iter: i16,
    dt: f64,
    lim: &AxisLimits,
) -> Step {
    let (vel, acc, stop) = axis_check(st, &mk, dt, lim);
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
        st.oat = [target[3], target[4], target[5]];
    }
    Step { cycle, stop }
}

/// The cycle record of a failed transformation: the previous axes, the code.
fn failed(st: &AxisState, r: f64, target: [f64; 6], err: TransErr) -> Step {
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
    let r = mv.law.r_sample(k);
    let t = mv.target(r);
    let eps_ca = g.VAR.v34().EPS_CA;
    if mv.ori == Ori::Joint {
        return joint_step(g, mv, r, &t.p, st, lim);
    }
    let target = match pose_rk(&t, &st.oat, eps_ca) {
        Ok(x) => x,
        Err(e) => return failed(st, r, [t.p[0], t.p[1], t.p[2], 0.0, 0.0, 0.0], e),
    };
    let mut rk: REALFELD = [0.0; 20];
    rk[..6].copy_from_slice(&target);
    rk[AX_EXT..].copy_from_slice(&st.mk[AX_EXT..]);
    let mut mk = st.mk;
    match rtran(g, &rk, &mut mk) {
        Ok(iter) => finish(st, r, target, mk, iter, mv.law.ipo, lim),
        Err(e) => failed(st, r, target, e),
    }
}

/// TCP position (mm) of `mk`, with `oat` as VTRAN's old O, A, T; the orientation to `oat`.
fn tcp(g: &mut TTRAFO_GLOBAL, mk: &REALFELD, oat: &mut [f64; 3]) -> Result<Vec3, TransErr> {
    let mut rk: REALFELD = [0.0; 20];
    rk[RK_O..=RK_T].copy_from_slice(oat);
    vtran(g, mk, &mut rk)?;
    oat.copy_from_slice(&rk[RK_O..=RK_T]);
    Ok([rk[0], rk[1], rk[2]])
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
    finish(st, r, target, mk, iter, mv.law.ipo, lim)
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

/// Path deviation of a cycle's axes against its target: the TCP of VTRANP35(`mk`) vs
/// `T_POS(r)`, as (mm, deg). For `joint` the orientation has no target and reads 0.
pub fn cp_deviation(g: &mut TTRAFO_GLOBAL, mv: &CpMove, c: &Cycle) -> Result<(f64, f64), TransErr> {
    let mut oat = [c.target[3], c.target[4], c.target[5]];
    let pos = tcp(g, &c.mk, &mut oat)?;
    let t = mv.target(c.r);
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

/// A planned PTP move: every axis on one synchronised profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PtpMove {
    /// Start axes (deg).
    pub from: REALFELD,
    /// Goal axes (deg).
    pub to: REALFELD,
    /// r(t), shared by all axes.
    pub law: TimeLaw,
}

impl PtpMove {
    /// Plans a PTP move from `from` to `to` (axes 1–6 move; external axes are carried).
    ///
    /// Synchronised: all axes follow one profile on r, whose limits are the tightest of
    /// every axis's `pct_vel`·v_i/|Δq_i| and `pct_acc`·a_i/|Δq_i|, so the axis that needs
    /// longest leads and all arrive together (KUKA PTP, pilz PTP).
    pub fn plan(
        from: &REALFELD,
        to: &REALFELD,
        axis: &AxisLimits,
        pct_vel: f64,
        pct_acc: f64,
        profile: Profile,
        ipo_s: f64,
    ) -> Result<PtpMove, PlanError> {
        if !(pct_acc > 0.0 && pct_acc <= 100.0) {
            return Err(PlanError::TimeLaw(TimeLawError::BadOverride));
        }
        let f = pct_acc / 100.0;
        let ch: [Channel; 6] = core::array::from_fn(|i| Channel {
            extent: libm::fabs(to[i] - from[i]),
            vel: axis.vel[i],
            acc: axis.acc[i] * f,
            dec: axis.acc[i] * f,
            jerk: axis.jerk[i] * f,
        });
        let law = TimeLaw::plan(profile, &ch, pct_vel, ipo_s).map_err(PlanError::TimeLaw)?;
        let mut to2 = *to;
        to2[AX_EXT..].copy_from_slice(&from[AX_EXT..]);
        Ok(PtpMove {
            from: *from,
            to: to2,
            law,
        })
    }

    /// The axes at r.
    pub fn axes(&self, r: f64) -> REALFELD {
        let mut mk = self.from;
        for i in 0..6 {
            mk[i] = if r >= 1.0 {
                self.to[i]
            } else {
                self.from[i] + r * (self.to[i] - self.from[i])
            };
        }
        mk
    }
}

/// One IPO cycle of a PTP move: the axes at r(k), VTRANP35 for the TCP (the record's
/// target), and the axis checks.
pub fn ptp_step(
    g: &mut TTRAFO_GLOBAL,
    mv: &PtpMove,
    k: u32,
    st: &mut AxisState,
    lim: &AxisLimits,
) -> Step {
    let r = mv.law.r_sample(k);
    let mk = mv.axes(r);
    let mut oat = st.oat;
    match tcp(g, &mk, &mut oat) {
        Ok(p) => finish(
            st,
            r,
            [p[0], p[1], p[2], oat[0], oat[1], oat[2]],
            mk,
            0,
            mv.law.ipo,
            lim,
        ),
        Err(e) => failed(st, r, [0.0; 6], e),
    }
}

#[cfg(test)]
mod tests;
