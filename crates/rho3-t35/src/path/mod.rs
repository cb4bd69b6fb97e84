//! Layer 3, the path: the seed's drive functions ([`df_lin`], [`df_circ`]), the time law on
//! the path parameter ([`timelaw`]) and one IPO cycle of a move ([`cp`]: CP moves, with the
//! PTP moves and what every cycle shares re-exported from their own files).

pub mod blend;
pub mod cp;
mod cycle;
pub mod df_circ;
pub mod df_lin;
mod ptp;
pub mod reach;
pub mod sing;
#[cfg(test)]
mod testing;
pub mod timelaw;
