#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
//! # rho3-t35: the Bosch rho3 transformation T35 for the PIAP 120/150 kg robot
//!
//! A `no_std`, allocation-free, `unsafe`-free reimplementation of the Pascal module that PIAP
//! (Warsaw) wrote in 1996 for the rho3 controller: `VTRANP35` (machine axes to the TCP),
//! `RTRANP35` (the reverse, iterative: the fifth axis is eccentric, so the wrist is not
//! spherical), `TRAFO_INIT35` and the seed's `ARC_TAN`, over `#[repr(C)]` mirrors of the
//! Bosch records ([`layout`]) that match Free Pascal 3.2 with `{$PACKRECORDS C}` byte for byte.
//!
//! ## Layers
//! The folders of `src/` are the layers, each built on the ones before:
//! 1. `record/`, the Pascal records: [`layout`], [`consts`], [`error`].
//! 2. `kin/`, the kinematics: [`frame`], [`geom`], [`dk`], the axis coupling, [`domain`]; and
//!    `ik/`, the inverse kinematics ([`ik`]).
//! 3. `path/`, the continuous path: [`df_lin`], [`df_circ`], [`timelaw`], [`cp`].
//! 4. `trafo/`, the Pascal entry points over one slot (methods of [`TTRAFO_GLOBAL`]:
//!    `vtran`, `rtran` with its nearest rule, `trafo_init35`, `set_limits`,
//!    `set_zero_offsets`), [`ARC_TAN`] and the [`T35`] facade over the ten slots, reached by
//!    `KIN` ([`T35::slot`]).
//!
//! [`fixtures`] holds the reference arms of the tests and benchmarks.
//!
//! ## Conventions
//! - Lengths in mm. Angles in degrees at the interface (`MK`, `RK`), radians inside.
//! - `MK[0..6]` are the measuring-system values of axes 1–6; with the coupling factors
//!   F1..F4 and the sign `PM_1` they give the DH joint variables θ (spec §2).
//! - The DH model is `A_i = Rz(θ_i + θ_i0)·Tz(d_i)·Tx(a_i)·Rx(α_i)` ([`dk`]).
//! - `RK` is X, Y, Z of the TCP in the robot coordinate system (RKS), then O, A, T as
//!   intrinsic Z-Y'-X'' angles, `R = Rz(O)·Ry(A)·Rx(T)`. The TCP is `RKSYS·T(θ)·G_MATRIX`.
//! - Indices are 0-based here (Pascal `MK[1]` is `mk[0]`); see [`consts`] for named indices.
//!   A `KIN` (1..10) reaches its slot only through [`T35::slot`] / [`T35::slot_mut`] (or
//!   [`kin_index`] for an array of slots of one's own).
//! - `TRANS_ERR` codes are in [`error`]; on failure the output array is left untouched.
//! - Every entry point accepts the input domain of [`domain`] (angles within ±1e6°,
//!   positions within ±1e5 mm) and refuses anything beyond it with code 14.
//!
//! ## Continuous-path motion
//! The seed's CP generator around the transformation: [`df_lin`] (Paul's drive function,
//! eqs. 46–68 rederived), [`df_circ`] (the circle through an auxiliary point), [`timelaw`]
//! (trapezoid and S-curve on the path parameter) and [`cp`] (one IPO cycle: `T_POS(r)` →
//! `RTRANP35` seeded with the previous cycle's axes, and the axis speed and acceleration
//! checks, jerk too under the S-curve). All of it allocation-free and bounded; `docs/cp-motion.md` has the method.
//!
//! ## Example
//! ```
//! use rho3_t35::{T35, TTRAN, REALFELD};
//!
//! let mut t35 = T35::default();
//! let tran = TTRAN::t35([450.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0], [0.0; 4], 1, 6);
//! t35.trafo_init35(&tran, 1).unwrap();
//!
//! let mut mk: REALFELD = [0.0; 20];
//! mk[..6].copy_from_slice(&[10.0, 20.0, -30.0, 40.0, 50.0, 60.0]);
//! let mut rk: REALFELD = [0.0; 20];
//! t35.vtranp35(&mk, &mut rk, 1).unwrap();          // axes -> TCP
//!
//! let mut back: REALFELD = [0.0; 20];
//! back[..6].copy_from_slice(&[9.0, 21.0, -29.0, 41.0, 49.0, 61.0]); // old axes, near
//! let iterations = t35.rtranp35(&rk, &mut back, 1).unwrap();   // TCP -> axes
//! assert!(iterations <= 10);
//! for i in 0..6 {
//!     assert!((back[i] - mk[i]).abs() < 1e-9);
//! }
//! ```

pub mod fixtures;
pub mod ik;
mod kin;
mod path;
mod record;
mod trafo;

pub use ik::Limits;
pub use kin::{dk, domain, frame, geom};
pub use path::{blend, cp, df_circ, df_lin, reach, sing, timelaw};
pub use record::error::{trans_err_text, TransErr, TRANS_OK};
pub use record::layout::*;
pub use record::{consts, error, layout};
pub use trafo::{
    axis_distance, kin_index, nearer, rtran_iteration_bound, trf_cnt_next, RtranPath, ARC_TAN,
    NEAREST_TIE_RAD, T35,
};
