#![forbid(unsafe_code)]
#![deny(missing_docs)]
// Benches, the soak's independent oracle and its random numbers judge results within
// tolerances; std's float methods are allowed here (clippy.toml, issue 14).
#![allow(clippy::disallowed_methods)]
//! # rho3-bench: measurement tools of rho3-t35 that do not belong in CI's default path
//!
//! - [`poses`]: the pinned pose set of `bench/peers.sh` (fixed seed, one binary file that the
//!   Rust, Pascal and Orocos KDL harnesses all read), made with the core itself.
//! - [`samples`] and [`report`]: the per-call timings the harnesses write, their medians,
//!   p99s, maxima and success counts, the `RESULT` lines and the ratios to Rust.
//! - [`plot`]: the time distribution per implementation (plotters, PNG).
//! - [`soak`]: 10⁷ random VTRAN and RTRAN calls on every KIN slot with the correctness
//!   checks of the fuzz targets.
//!
//! Conventions are the core's: lengths in mm, angles in degrees at the interface, `MK` are
//! the measuring-system values of axes 1–6, `RK` is X, Y, Z, then O, A, T with
//! `R = Rz(O)·Ry(A)·Rx(T)`.
//!
//! ## Example
//! ```
//! use rho3_bench::poses::{generate, PoseSet};
//!
//! let set = generate(&rho3_md::piap120(), 100, 7);
//! assert_eq!(set.poses.len(), 100);
//! let mut bytes = Vec::new();
//! set.write_to(&mut bytes).unwrap();
//! let back = PoseSet::read_from(&mut bytes.as_slice()).unwrap();
//! assert_eq!(back.poses[99].rk, set.poses[99].rk);
//! ```

pub mod cp_cases;
pub mod oracle;
#[cfg(feature = "plot")]
pub mod plot;
pub mod poses;
pub mod report;
pub mod rng;
pub mod samples;
pub mod soak;
