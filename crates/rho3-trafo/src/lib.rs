#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
//! tmp
pub mod layout;
