#![forbid(unsafe_code)]
#![deny(missing_docs)]
//! # rho3-motion: motion programs for the rho3 T35 robot
//!
//! PTP, LIN and CIRC moves of the PIAP 120/150 kg robot, read from a validated TOML program
//! ([`program`]) and run IPO cycle by IPO cycle ([`run()`]): every cycle interpolates the
//! path (`DF_LIN`, `DF_CIRC` of the core), transforms it with `RTRANP35` seeded with the
//! previous cycle's axes, and checks each axis's speed and acceleration (and, under the
//! S-curve, its jerk) against the machine data's `[dynamics]`, as the seed's figure 2 draws
//! it, and the commanded axes
//! against the software limit switches of its `[joints]` ([`limits`]). The run stops at the
//! first cycle over a limit, or whose transformation fails, with a controller-style message
//! ("axis speed exceeded A4: 412.3 deg/s > 280 deg/s at cycle 117", "axis jerk exceeded A3:
//! 760.6 deg/s³ > 300 deg/s³ at cycle 200", "software limit switch A4: -352.1° < -350.0° at
//! cycle 117"), keeping every cycle up to there; a CP target out of
//! reach or range stops it before the move. Moves blend as the program asks ([`approx`]):
//! the look-ahead ([`lookahead`]) sizes and dry-runs each blend window so that every limit
//! holds. Under `cp_vel = "var"` ([`var`]) a CP move's path speed is planned ahead within
//! every limit (TOPP-RA on its joint path, every cycle dry-run) and reduced only where it must
//! be, instead of stopping; `sing_ori_tol_deg` bends the orientation near θ5 = 0 within a
//! tolerance so that the wrist passes. [`report`] gives the run's summary table and per-cycle CSV as `rho3 run` prints
//! and writes them; [`Program::single_move`] makes the program of one LIN or CIRC move.
//! Method and decisions: `docs/cp-motion.md`.
//!
//! ## Conventions
//! - Lengths in mm, angles in degrees, time in s (the IPO cycle in ms in program files).
//! - Poses are X, Y, Z, O, A, T of the TCP in the robot coordinate system, with
//!   `R = Rz(O)·Ry(A)·Rx(T)` (the RK convention of `rho3-t35`); axes are MK1..MK6.
//! - Moves are numbered from 1 in messages (`move[3].speed_mm_s`), as a pendant shows them.
//!
//! ## Example
//! ```
//! // The embedded press-tending cycle on the embedded piap120 machine data.
//! let program = rho3_motion::press_tending();
//! let md = rho3_md::piap120();
//! let run = rho3_motion::run(&program, &md, &mut |_| {}).unwrap();
//! assert!(run.stop.is_none());
//! let worst = run.records.iter().map(|r| r.dev_mm).fold(0.0, f64::max);
//! assert!(worst <= 1e-6, "path deviation {worst} mm");
//! ```

pub mod approx;
pub mod limits;
pub mod lookahead;
pub mod program;
pub mod report;
pub mod run;
pub mod var;

pub use program::{
    load_program, parse_program, press_tending, Move, MoveKind, Program, PtpTarget, SingleMove,
    SingleMoveError, Start,
};
pub use report::{csv_text, summary};
pub use run::{run, run_with, MoveReport, PlanFailure, Progress, Record, Run, RunOptions, RunStop};
