//! Layer 1, the Pascal records: the `#[repr(C)]` mirrors of the Bosch records ([`layout`]),
//! the seed's constants with this project's defaults ([`consts`]) and the `TRANS_ERR` codes
//! ([`error`]).

pub mod consts;
mod dump;
pub mod error;
pub mod layout;
