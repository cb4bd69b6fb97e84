//! Inverse kinematics of the PIAP arm.
//!
//! - [`solve`] (module `newton`): the fast path. Newton's method on θ1..θ3 with the exact
//!   closed-form wrist, from the old axes. A controller calls it cycle after cycle.
//! - [`solve_all`] (module `all`): every solution of a flange pose, with its configuration.
//!   The IK reduces to one equation in θ5 whose product over the four branches is a
//!   trigonometric polynomial of degree 6 (`univariate`); its real roots are isolated with
//!   certainty (`bernstein`) and each is polished by the same Newton iteration.
//! - [`config`]: the configuration label of a solution (shoulder, elbow, wrist flags and a
//!   branch index), with the mapping to KUKA's Status and ABB's confdata.

// `!(x > bound)` is deliberate throughout: a NaN must fail every such test.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod all;
pub(crate) mod bernstein;
pub(crate) mod certify;
pub mod config;
pub mod continuum;
mod limits;
pub mod minimax;
mod newton;
pub(crate) mod univariate;

pub use all::{solve_all, Solution, Solutions, MAX_CANDIDATES, MAX_SOLUTIONS};
pub use config::Config;
pub use limits::Limits;
pub(crate) use newton::solve_turn_limited;
pub use newton::{
    solve, IkSolution, DLS_LAMBDA_REL, FAR_TURN_TRACE, FD_STEP_RAD, MAX_STEP_RAD, START_OLD_MAX_MM,
};
