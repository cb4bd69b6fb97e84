//! Motion programs: a start, then a list of PTP, LIN and CIRC moves with their speeds,
//! orientation mode and override; the TOML form and its validation.
//!
//! Messages are those of the machine data (`rho3-md`): `FILE:LINE:COL: KEY: RULE, got VALUE`.
//! Moves are numbered from 1, as a teach pendant shows them: `move[3].speed_mm_s`.

mod parse;
mod reader;
mod single;

use rho3_md::Loc;
use rho3_t35::cp::CpLimits;
use rho3_t35::df_lin::Ori;
use rho3_t35::timelaw::Profile;

use crate::approx::Approx;
use crate::limits::Pin;
use crate::var::CpVel;

pub use parse::{
    default_limits, load_program, parse_program, sing_tol_ok, SING_TOL_MAX_DEG, SING_TOL_RULE,
};
pub use single::{ipo_ms_ok, SingleKey, SingleMove, SingleMoveError, Start, COMMAND_LINE};

/// Default path speed (mm/s): KUKA `$VEL.CP` 2 m/s.
pub const DEFAULT_SPEED_MM_S: f64 = 2000.0;
/// Default path acceleration and deceleration (mm/s²): KUKA `$ACC.CP` 2.3 m/s².
pub const DEFAULT_ACCEL_MM_S2: f64 = 2300.0;
/// Default path jerk (mm/s³): ten times the acceleration (0.1 s ramps).
pub const DEFAULT_JERK_MM_S3: f64 = 23000.0;
/// Default swivel and roll speed (deg/s): KUKA `$VEL.ORI1`, `$VEL.ORI2` 200 deg/s.
pub const DEFAULT_ORI_DEG_S: f64 = 200.0;
/// Default swivel and roll acceleration (deg/s²): KUKA `$ACC.ORI1`, `$ACC.ORI2` 100 deg/s².
pub const DEFAULT_ORI_DEG_S2: f64 = 100.0;
/// Default swivel and roll jerk (deg/s³): ten times the acceleration.
pub const DEFAULT_ORI_DEG_S3: f64 = 1000.0;

/// The text of `fixtures/programs/press_tending.toml`, embedded: the default program.
pub const PRESS_TENDING_TOML: &str =
    include_str!("../../../../fixtures/programs/press_tending.toml");
/// The file name messages use for [`PRESS_TENDING_TOML`].
pub const PRESS_TENDING_NAME: &str = "<embedded press_tending.toml>";

/// A motion program.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    /// The file name messages use.
    pub file: String,
    /// `program.name`.
    pub name: String,
    /// `program.ipo_ms`, as seconds (default 12 ms).
    pub ipo_s: f64,
    /// `program.profile`: `trapezoid` (default) or `scurve`.
    pub profile: Profile,
    /// `start.axes_deg`: MK1..MK6 at the start (deg).
    pub start: [f64; 6],
    /// The moves, in order.
    pub moves: Vec<Move>,
}

/// One move.
#[derive(Clone, Debug, PartialEq)]
pub struct Move {
    /// `name` (default `ptp 1`, `lin 2`, ...).
    pub name: String,
    /// Where the move's `[[move]]` header is.
    pub loc: Loc,
    /// What it does.
    pub kind: MoveKind,
    /// `override_pct` (0 < ov ≤ 100): scales the speeds.
    pub override_pct: f64,
    /// `approx` or `zone` of the move, else of `[defaults]`: the approximation of its end
    /// point into the next move; `None`: an exact stop.
    pub approx: Option<Approx>,
    /// `cp_vel` (LIN, CIRC): the programmed path speed throughout (`constant`, the default)
    /// or planned ahead within every limit (`var`).
    pub cp_vel: CpVel,
    /// `sing_ori_tol_deg` (LIN, CIRC): how far (deg) the orientation may leave the programmed
    /// one near θ5 = 0 so that the wrist passes; `None`: exact everywhere.
    pub sing_ori_tol_deg: Option<f64>,
}

/// A PTP target.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PtpTarget {
    /// `axes_deg`: MK1..MK6 (deg).
    Axes([f64; 6]),
    /// `pose`: X, Y, Z (mm), O, A, T (deg), solved by RTRANP35 from the start axes.
    Pose([f64; 6]),
}

/// The kind of a move and its own data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MoveKind {
    /// A synchronised joint move.
    Ptp {
        /// Where to.
        target: PtpTarget,
        /// `speed_pct`: percent of each axis's speed limit.
        speed_pct: f64,
        /// `accel_pct`: percent of each axis's acceleration limit.
        accel_pct: f64,
        /// `cfg`, `status`, `turn`: the pinned configuration of a `pose` target.
        pin: Pin,
    },
    /// A straight line.
    Lin {
        /// `to`: X, Y, Z (mm), O, A, T (deg).
        to: [f64; 6],
        /// `ori`: `var` (default), `constant` or `joint`.
        ori: Ori,
        /// Path and orientation limits.
        lim: CpLimits,
    },
    /// A circle through an auxiliary point.
    Circ {
        /// `via`: X, Y, Z (mm) of the auxiliary point (an O, A, T given with it is ignored,
        /// as KUKA's CIRC ignores the auxiliary point's orientation).
        via: [f64; 3],
        /// `to`: X, Y, Z (mm), O, A, T (deg).
        to: [f64; 6],
        /// `ori`: `path` (default), `var`, `constant` or `joint`.
        ori: Ori,
        /// Path and orientation limits.
        lim: CpLimits,
    },
}

impl MoveKind {
    /// `ptp`, `lin` or `circ`.
    pub fn type_name(&self) -> &'static str {
        match self {
            MoveKind::Ptp { .. } => "ptp",
            MoveKind::Lin { .. } => "lin",
            MoveKind::Circ { .. } => "circ",
        }
    }
}

/// The name of an orientation mode in programs and on the command line.
pub fn ori_name(o: Ori) -> &'static str {
    match o {
        Ori::Var => "var",
        Ori::Constant => "constant",
        Ori::Joint => "joint",
        Ori::Path => "path",
    }
}

/// An orientation mode from its name.
pub fn ori_from_name(s: &str) -> Option<Ori> {
    match s {
        "var" => Some(Ori::Var),
        "constant" => Some(Ori::Constant),
        "joint" => Some(Ori::Joint),
        "path" => Some(Ori::Path),
        _ => None,
    }
}

/// The embedded default program ([`PRESS_TENDING_TOML`]).
pub fn press_tending() -> Program {
    // The embedded file is valid: the unit test `embedded_program_is_valid` proves it.
    parse_program(PRESS_TENDING_TOML, PRESS_TENDING_NAME).expect("the embedded program is valid")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_program_is_valid() {
        let p = press_tending();
        assert!(p.moves.len() >= 6);
        assert_eq!(p.ipo_s, 0.012);
    }
}
