#![forbid(unsafe_code)]
#![deny(missing_docs)]
// Calibration's results are statistics of noisy fits, not golden or CSV bits: std's float
// methods are allowed here (clippy.toml refuses them where bits must match every CPU).
#![allow(clippy::disallowed_methods)]
// Index loops over parameter and joint numbers read as the formulas do.
#![allow(clippy::needless_range_loop)]
//! # rho3-calib: kinematic calibration of the PIAP 120/150 kg robot
//!
//! Identifies the errors of the arm's kinematic model from positions (or full poses) of the
//! tool measured without contact, e.g. by a laser tracker, and turns them into machine data
//! the T35 module uses: the arm lengths L1..L7, the axis zero offsets `[zero]` and the tool.
//!
//! - [`meas`]: the measurement and pose CSV files.
//! - [`model`]: the T35 error model (what `TTRAN` plus the machine data can hold) and the
//!   complete one (four DH errors a joint, Hayati's β between the parallel axes 2 and 3),
//!   both as chains of elementary transforms with an analytic Jacobian ([`chain`]).
//! - [`ident`]: which parameters the measurements identify, and why the others are fixed.
//! - [`fit`]: the SVD start of the registration, Levenberg–Marquardt, σ, standard deviations,
//!   correlations, the condition number.
//! - [`poses`]: the choice of poses to measure (greedy plus exchange on the observability
//!   index O1), O1..O4.
//! - [`sim`]: measurements of a perturbed robot with noise, for planning and tests.
//! - [`output`]: the calibrated machine data (comments and other keys kept), the
//!   registration file, the report; [`plot`] the SVG figure (in `rho3-plot`'s style).
//! - [`complete`]: the complete model as a file (`--complete-out`); [`compensate`] the
//!   correction of targets with it, [`filter`] of point files and programs.
//! - [`along`]: accuracy along a motion run (`rho3 run --accuracy`).
//! - [`iso`]: ISO 9283 pose accuracy AP and repeatability RP for the report.
//! - [`spanned`]: this crate's TOML files read the way machine data is.
//! - [`workflow`]: `rho3 calibrate`, `calibrate poses` and `calibrate simulate` as one call
//!   each ([`workflow::calibrate`] fits both models, chooses one and returns every output).
//!
//! ## Conventions
//! - Lengths in mm, angles in degrees (radians inside the chains).
//! - Frames as in the core (spec §2): DH `A_i = Rz(θ_i + θ_i0)·Tz(d_i)·Tx(a_i)·Rx(α_i)`, O, A, T
//!   are `Rz(O)·Ry(A)·Rx(T)`, the joint variables `θ = PM_1·C(F)·(MK + z)`.
//! - A measured point is `REG · A1…A6 · TOOL` in the device frame: `REG` is the robot foot in
//!   the device frame; `[base]` of the machine data (the user's world frame) is not involved.
//! - Residuals are `model − measured`; with full poses the orientation residual is
//!   `sin φ · axis` of the error rotation times a weight in mm/rad.
//!
//! ## Example
//! ```
//! use rho3_calib::{fit, model::{Model, ModelKind, ModelOpts, Nominal}, sim};
//!
//! let md = rho3_md::piap120();
//! let mut nominal = Nominal::from_md(&md);
//! nominal.tool_xyz = [40.0, -30.0, 150.0]; // a reflector off axis 6
//! let model = Model::new(ModelOpts::new(ModelKind::T35), &nominal);
//!
//! // A robot whose L2 is 0.8 mm long and whose axis-3 zero is off by 0.05°, seen by a
//! // tracker 3 m away; no noise.
//! let mut truth = model.clone();
//! truth.set("L2", truth.get("L2") + 0.8);
//! truth.set("z3", 0.05);
//! truth.reg0 = sim::registration([3000.0, 500.0, -200.0], [150.0, 0.0, 0.0]);
//! let poses = fit::reference_poses();
//! let meas = sim::measure(&truth, &poses[..40], 0.0, 0.0, 1);
//!
//! let r = fit::calibrate(&model, &meas, &mut |_, _| {}).unwrap();
//! assert!((r.model.get("L2") - truth.get("L2")).abs() < 1e-6);
//! assert!((r.model.get("z3") - 0.05).abs() < 1e-6);
//! assert!(r.after.rms < 1e-6);
//! ```

pub mod along;
pub mod chain;
pub mod compensate;
pub mod complete;
pub mod error;
pub mod filter;
pub mod fit;
pub mod ident;
pub mod iso;
pub mod meas;
pub mod model;
pub mod output;
pub mod plot;
pub mod poses;
pub mod sim;
pub mod spanned;
pub mod workflow;

pub use error::CalibError;
