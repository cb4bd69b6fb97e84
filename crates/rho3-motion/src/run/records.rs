//! What a run gives: its records cycle by cycle, a report per move, why it stopped, and
//! the options and progress of a run.

use rho3_md::{Joints, Loc};
use rho3_t35::cp::AxisLimits;

use crate::approx::Applied;
use crate::var::{CpVel, Reduction};

/// One IPO cycle of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Record {
    /// Cycle number from the program's start (0: the start itself).
    pub cycle: u32,
    /// Time (s): `cycle · Δt`.
    pub time_s: f64,
    /// The move, 1-based (0: the start record). A cycle of a blend window belongs to the
    /// outgoing move.
    pub move_no: usize,
    /// The sample of the move (1..=N; 0 for the start record).
    pub k: u32,
    /// The path parameter r.
    pub r: f64,
    /// Commanded axes MK1..MK6 (deg).
    pub mk: [f64; 6],
    /// Axis speeds (deg/s).
    pub vel: [f64; 6],
    /// Axis accelerations (deg/s²).
    pub acc: [f64; 6],
    /// The target pose (PTP: the TCP of the axes) X, Y, Z (mm), O, A, T (deg).
    pub target: [f64; 6],
    /// `TRANS_ERR` of the cycle.
    pub trans_err: i16,
    /// IK iterations (0 for PTP).
    pub iter: i16,
    /// Path deviation (mm): the TCP of VTRANP35(MK) against the target.
    pub dev_mm: f64,
    /// Orientation deviation (deg); 0 for PTP and `joint`.
    pub dev_deg: f64,
    /// TCP speed along the target path (mm/s), by backward difference.
    pub tcp_speed: f64,
    /// The planned path speed (mm/s): a CP move's length times its planned dr/dt at the
    /// sample (in a blend window, the sum of both moves'); 0 for PTP.
    pub plan_speed: f64,
    /// In a blend window: the incoming move (1-based); 0 outside one.
    pub blend_into: usize,
    /// Wall time of the step (DF + RTRANP35 + axis checks; PTP: interpolation + VTRANP35),
    /// ns. Not deterministic, so not part of the CSV.
    pub compute_ns: u64,
    /// Wall time of one VTRANP35 call on the same axes, ns, measured right after the step.
    pub vtran_ns: u64,
}

/// What one move did.
#[derive(Clone, Debug, PartialEq)]
pub struct MoveReport {
    /// 1-based.
    pub no: usize,
    /// Its name.
    pub name: String,
    /// `ptp`, `lin` or `circ`, with the orientation mode for CP moves (`lin/var`).
    pub kind: String,
    /// Where it is in the program.
    pub loc: Loc,
    /// Index in [`Run::records`] of its first cycle.
    pub first: usize,
    /// Cycles run and recorded as this move's (its own and its outgoing blend window).
    pub cycles: u32,
    /// Cycles planned for this move's records: N, less the first `blend_in` cycles, which
    /// the previous move's blend window records.
    pub planned: u32,
    /// Its first cycles that ran blended with the previous move.
    pub blend_in: u32,
    /// Path length of a CP move (mm); 0 for PTP.
    pub length_mm: f64,
    /// The approximation the program asks for at its end point, as the summary shows it.
    pub approx: Option<String>,
    /// What the run did with it.
    pub applied: Applied,
    /// The path-speed plan of a `cp_vel = "var"` move; `None` otherwise.
    pub var: Option<VarReport>,
    /// The largest orientation bend of its wrist patches (deg; `sing_ori_tol_deg`), 0 if none.
    pub patch_deg: f64,
}

/// What the path-speed planner did for one move.
#[derive(Clone, Debug, PartialEq)]
pub struct VarReport {
    /// Where and why it is slower than programmed; `None`: the programmed speed holds.
    pub reduction: Option<Reduction>,
    /// The plan's duration before rounding to whole cycles (s).
    pub planned_s: f64,
    /// Dry runs the plan took.
    pub attempts: usize,
    /// The path parameter's own limits from the Cartesian channels: ṙ ≤ .0 (1/s), r̈ in
    /// [−.2, .1] (1/s²); what a time-optimal reference needs besides the axes' limits.
    pub r_limits: (f64, f64, f64),
    /// The programmed speed's time law's duration (s): the time the Cartesian channels alone
    /// need, a lower bound of any plan (under the S-curve, with their jerk).
    pub fixed_s: f64,
    /// The programmed path speed (mm/s): the path length times r's speed limit (the
    /// programmed speed with the override, or less where an orientation channel binds).
    pub prog_speed_mm_s: f64,
    /// Wall time of the plan (ns; not deterministic, so only in the summary).
    pub plan_ns: u64,
}

/// Why a run stopped early: `FILE:LINE:COL: move N: MESSAGE`.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{loc}: move {move_no}: {message}")]
pub struct RunStop {
    /// The move, 1-based.
    pub move_no: usize,
    /// The cycle (from the program's start) it stopped at; for a planning failure, the
    /// cycle it would have started at.
    pub cycle: u32,
    /// The controller-style message, ending in "at cycle N".
    pub message: String,
    /// The move's place in the program.
    pub loc: Loc,
}

/// A finished (or stopped) run.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// The program's name.
    pub program: String,
    /// The IPO cycle (s).
    pub ipo_s: f64,
    /// The axis limits the run checked.
    pub limits: AxisLimits,
    /// The software limit switches the run checked (`[joints]`), if any.
    pub joints: Option<Joints>,
    /// Every cycle, the start (cycle 0) first.
    pub records: Vec<Record>,
    /// Every move that was planned.
    pub moves: Vec<MoveReport>,
    /// Why it stopped early, if it did.
    pub stop: Option<RunStop>,
}

/// The progress of a run, for a progress bar: move `no` of `of`, cycle `k` of `n`.
#[derive(Clone, Copy, Debug)]
pub struct Progress {
    /// Move, 1-based.
    pub no: usize,
    /// Moves in the program.
    pub of: usize,
    /// Cycles done in the move.
    pub k: u32,
    /// Cycles of the move.
    pub n: u32,
}

/// How to run a program.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunOptions {
    /// Exact stops everywhere: every requested approximation is reported and ignored
    /// (`rho3 run --no-approx`).
    pub no_approx: bool,
    /// `cp_vel` for every CP move, over the program's (`rho3 run --cp-vel`).
    pub cp_vel: Option<CpVel>,
    /// `sing_ori_tol_deg` for every CP move, over the program's (`--sing-ori-tol`).
    pub sing_ori_tol_deg: Option<f64>,
}

impl Run {
    /// The records of move `no` (1-based).
    pub fn move_records(&self, no: usize) -> &[Record] {
        match self.moves.get(no.wrapping_sub(1)) {
            Some(m) => &self.records[m.first..m.first + m.cycles as usize],
            None => &[],
        }
    }

    /// `true` when no cycle ran (the start record only): a stop before the first cycle.
    pub fn is_empty(&self) -> bool {
        self.records.len() < 2
    }

    /// Total program time run (s).
    pub fn duration_s(&self) -> f64 {
        self.records.last().map_or(0.0, |r| r.time_s)
    }
}
