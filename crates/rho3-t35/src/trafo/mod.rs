//! The Pascal module's entry points over the records: `VTRANP35` ([`vtran`]), `RTRANP35` with
//! RTRAN's nearest rule ([`rtran`]), `TRAFO_INIT35` with the limits and zero offsets
//! ([`init`]), the seed's `ARC_TAN` ([`arctan`]) and the [`T35`] facade over the ten slots
//! ([`t35`]).
//!
//! Every call on one slot is a method of [`TTRAFO_GLOBAL`]: it records its outcome in the
//! slot's `TRANS_ERR` and leaves its output untouched on failure.

mod arctan;
mod continuum;
mod init;
mod rtran;
mod t35;
mod vtran;

pub use arctan::ARC_TAN;
pub use rtran::{axis_distance, nearer, rtran_iteration_bound, RtranPath, NEAREST_TIE_RAD};
pub use t35::{kin_index, trf_cnt_next, T35};

use crate::consts::{AXANZ_MAX, AXANZ_MIN, DEG_TO_RAD, RTYP_T35};
use crate::error::{TransErr, TRANS_OK};
use crate::layout::{REALFELD, TTRAFO_GLOBAL};

/// The number of axes the slot moves (`AXANZ`, 6..20).
fn axanz(g: &TTRAFO_GLOBAL) -> usize {
    g.AXANZ.clamp(AXANZ_MIN, AXANZ_MAX) as usize
}

/// `Err` unless the slot was initialised by [`TTRAFO_GLOBAL::trafo_init35`].
fn check_initialised(g: &TTRAFO_GLOBAL) -> Result<(), TransErr> {
    if g.RTYP == RTYP_T35 {
        Ok(())
    } else {
        Err(TransErr::NotInitialised)
    }
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Degrees to radians of the first six values.
fn rad6(v: &REALFELD) -> [f64; 6] {
    core::array::from_fn(|i| v[i] * DEG_TO_RAD)
}

/// Records the outcome in the slot's `TRANS_ERR`.
fn record<T>(g: &mut TTRAFO_GLOBAL, r: Result<T, TransErr>) -> Result<T, TransErr> {
    g.TRANS_ERR = match &r {
        Ok(_) => TRANS_OK,
        Err(e) => e.code(),
    };
    r
}
