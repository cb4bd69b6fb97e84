//! Planning one move from where the run is: the planned move of either kind, and why a
//! move cannot be planned or must not start.

use rho3_md::Joints;
use rho3_t35::cp::{AxisLimits, AxisState, CpLimits, CpMove, PlanError, PtpMove};
use rho3_t35::df_lin::Ori;
use rho3_t35::frame::{Frame, Vec3};
use rho3_t35::TTRAFO_GLOBAL;

use super::frame_of;
use crate::limits::{check_end, ptp_target, soft_limit, LimitHit, ReachError, TargetError};
use crate::program::{Move, MoveKind, Program, PtpTarget};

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
}

/// The core's planning message, with a goal pose's code said once.
fn plan_text(e: &PlanError) -> String {
    match e {
        PlanError::Goal(t) => format!("the target pose has no solution: {t}"),
        other => other.to_string(),
    }
}

/// A planned move of either kind.
#[derive(Clone, Copy, Debug)]
pub(super) enum Planned {
    Cp(CpMove),
    Ptp(PtpMove),
}

impl Planned {
    pub(super) fn cycles(&self) -> u32 {
        match self {
            Planned::Cp(c) => c.law.cycles,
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
) -> Result<Planned, PlanFailure> {
    let ipo = program.ipo_s;
    let st = from.st;
    let plan_err = PlanFailure::Plan;
    // LIN (no via point) and CIRC, then the end pose's reach check.
    let plan_cp =
        |g: &mut TTRAFO_GLOBAL, via: Option<&Vec3>, to: &[f64; 6], ori: Ori, lim: &CpLimits| {
            let t2 = frame_of(to);
            let c = CpMove::plan(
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
            Ok(Planned::Cp(c))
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
