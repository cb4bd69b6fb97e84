//! Planning one move from where the run is: the planned move of either kind, and why a
//! move cannot be planned or must not start.

use std::sync::Arc;

use rho3_md::Joints;
use rho3_t35::cp::{AxisLimits, AxisState, CpLimits, CpMove, PlanError, PtpMove};
use rho3_t35::df_lin::Ori;
use rho3_t35::frame::{Frame, Vec3};
use rho3_t35::TTRAFO_GLOBAL;

use super::frame_of;
use super::RunOptions;
use crate::limits::{check_end, ptp_target, soft_limit, LimitHit, ReachError, TargetError};
use crate::lookahead::length;
use crate::program::{Move, MoveKind, Program, PtpTarget};
use crate::var::{self, Cp, CpVel, VarError, VarInput};

/// Why a move cannot be planned, or must not start.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlanFailure {
    /// The core's planner refused the move.
    #[error("{}", plan_text(.0))]
    Plan(PlanError),
    /// No PTP target: no solution, none in the pinned configuration, none inside `[joints]`.
    #[error(transparent)]
    Target(TargetError),
    /// The PTP target axes are outside `[joints]`.
    #[error("the PTP target axes are outside [joints]: {0}")]
    AxesOutside(LimitHit),
    /// The CP move's end pose fails the reach check.
    #[error(transparent)]
    Reach(ReachError),
    /// `cp_vel = "var"`: no path speed within the limits passes the path.
    #[error(transparent)]
    Var(VarError),
}

/// The core's planning message, with a goal pose's code said once.
fn plan_text(e: &PlanError) -> String {
    match e {
        PlanError::Goal(t) => format!("the target pose has no solution: {t}"),
        other => other.to_string(),
    }
}

/// A planned move of either kind.
// One per move, not per cycle: the CP variant's size costs nothing worth a box.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub(super) enum Planned {
    Cp(Cp),
    Ptp(PtpMove),
}

impl Planned {
    pub(super) fn cycles(&self) -> u32 {
        match self {
            Planned::Cp(c) => c.cycles(),
            Planned::Ptp(p) => p.law.cycles,
        }
    }
}

/// Where a move is planned from: the axes (and O, A, T) reached or the corner's, and the
/// TCP pose.
pub(super) struct Origin<'a> {
    pub(super) st: &'a AxisState,
    pub(super) pose: &'a Frame,
}

/// Plans move `mv` from `from`; the reason on failure (a CP move's end pose checked, a PTP
/// target chosen inside `[joints]`).
pub(super) fn plan(
    g: &mut TTRAFO_GLOBAL,
    program: &Program,
    mv: &Move,
    from: &Origin<'_>,
    axis: &AxisLimits,
    joints: Option<&Joints>,
    opts: &RunOptions,
) -> Result<Planned, PlanFailure> {
    let ipo = program.ipo_s;
    let cp_vel = opts.cp_vel.unwrap_or(mv.cp_vel);
    let sing_tol = opts.sing_ori_tol_deg.or(mv.sing_ori_tol_deg);
    let st = from.st;
    let plan_err = PlanFailure::Plan;
    // LIN (no via point) and CIRC, then the end pose's reach check.
    let plan_cp =
        |g: &mut TTRAFO_GLOBAL, via: Option<&Vec3>, to: &[f64; 6], ori: Ori, lim: &CpLimits| {
            let t2 = frame_of(to);
            let mut c = CpMove::plan(
                g,
                &st.mk,
                from.pose,
                via,
                &t2,
                ori,
                lim,
                axis,
                program.profile,
                mv.override_pct,
                ipo,
            )
            .map_err(plan_err)?;
            check_end(g, &st.mk, &st.oat, &c.end(), joints).map_err(PlanFailure::Reach)?;
            if let (Some(tol), false) = (sing_tol, ori == Ori::Joint) {
                let found = var::sing::find(g, &c, st, tol);
                for (slot, p) in c.patches.iter_mut().zip(found) {
                    *slot = Some(p);
                }
            }
            let t0 = std::time::Instant::now();
            let var = match cp_vel {
                CpVel::Constant => None,
                CpVel::Var => {
                    let inp = VarInput {
                        g,
                        start: st,
                        axis,
                        joints,
                        length_mm: length(&c),
                    };
                    var::plan(&inp, &c).map_err(PlanFailure::Var)?.map(Arc::new)
                }
            };
            let plan_ns = t0.elapsed().as_nanos() as u64;
            Ok(Planned::Cp(Cp {
                mv: c,
                var,
                cp_vel,
                plan_ns,
            }))
        };
    match &mv.kind {
        MoveKind::Ptp {
            target,
            speed_pct,
            accel_pct,
            pin,
        } => {
            let to = match target {
                PtpTarget::Axes(a) => {
                    let mut to = st.mk;
                    to[..6].copy_from_slice(a);
                    if let Some(hit) = joints.and_then(|j| soft_limit(j, &to)) {
                        return Err(PlanFailure::AxesOutside(hit));
                    }
                    to
                }
                PtpTarget::Pose(p) => {
                    ptp_target(g, &st.mk, p, joints, pin).map_err(PlanFailure::Target)?
                }
            };
            let vel_pct = speed_pct * mv.override_pct / 100.0;
            PtpMove::plan(&st.mk, &to, axis, vel_pct, *accel_pct, program.profile, ipo)
                .map(Planned::Ptp)
                .map_err(plan_err)
        }
        MoveKind::Lin { to, ori, lim } => plan_cp(g, None, to, *ori, lim),
        MoveKind::Circ { via, to, ori, lim } => plan_cp(g, Some(via), to, *ori, lim),
    }
}
