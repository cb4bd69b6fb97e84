#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]
#![deny(unsafe_op_in_unsafe_fn)]
#![deny(clippy::undocumented_unsafe_blocks)]
#![deny(clippy::missing_safety_doc)]
#![allow(non_snake_case)]
//! # rho3-ffi: the C ABI of transformation T35 (`librho3_trafo.a`, `librho3_trafo.so`)
//!
//! A drop-in for the Pascal module of the Bosch rho3 transformation T35 (PIAP 120/150 kg
//! robot): the same entry points, globals and records, with the symbols and the record layout
//! of Free Pascal 3.2 with `{$PACKRECORDS C}` (spec §2). The C header is
//! `include/rho3_trafo.h`, generated from this crate by cbindgen 0.27.0 (see `docs/ffi.md`).
//!
//! ## Exported symbols
//! | C | Pascal | what |
//! |---|---|---|
//! | `void VTRANP35(REALFELD *mk, REALFELD *rk, int8_t kin)` | `VTRANP35(VAR MK, RK: REALFELD; KIN: BYTE)` | machine axes → TCP |
//! | `void RTRANP35(REALFELD *rk, REALFELD *mk, int8_t kin)` | `RTRANP35(VAR RK, MK: REALFELD; KIN: BYTE)` | TCP → machine axes |
//! | `int16_t TRAFO_INIT35(const TTRAN *tran, int8_t kin)` | | initialises slot `kin` |
//! | `int16_t rho3_md_load_toml(int8_t kin, const char *path)` | | machine data from TOML (feature `std`) |
//! | `double ARC_TAN(double z, double n)` | `ARC_TAN(Z, N: REAL): REAL` | the seed's arctangent |
//! | `const char *rho3_trans_err_text(int16_t code)` | | static text of a code |
//! | `FTRAFO_GLOBAL TRAFO_GLOBAL`, `int16_t TRANS_ERR`, `int16_t TRF_CNT` | the globals | |
//!
//! ## Conventions
//! - `VAR` parameters are pointers; `BYTE` is `int8_t`; the calling convention is the
//!   platform's C one (cdecl / SysV x86-64). Arrays are 0-based in C: Pascal `MK[1]` is
//!   `mk[0]`, `TRAFO_GLOBAL[KIN]` is `TRAFO_GLOBAL[kin - 1]`.
//! - Every call sets the global `TRANS_ERR` to 0 or to a code (`RHO3_TRANS_ERR_*`).
//!   `VTRANP35` and `RTRANP35` set the slot's `TRAFO_GLOBAL[kin - 1].TRANS_ERR` too when `kin`
//!   is in 1..10; so does a NULL pointer (11) anywhere. A failed `TRAFO_INIT35` or
//!   `rho3_md_load_toml` leaves the slot exactly as it was, as the Pascal `TRAFO_INIT35` does.
//!   On any failure no output is written (the skeleton's `GOTO 99`). Checks run in this order:
//!   `kin` in 1..10 (code 8), pointers not NULL (11), slot initialised (9), inputs finite (7),
//!   inputs within the documented domain (14), then the kinematics (1..6).
//! - Inputs are copied before any output is written, so `mk == rk` is allowed.
//! - `VTRANP35` counts `TRF_CNT` on every call, failing ones included (wrapping 32767 →
//!   −32768).
//! - The state is per KIN (`TRAFO_GLOBAL[kin - 1]`) and the entry points are **not reentrant
//!   per KIN**, like the original: calls on the same `kin` must not overlap. Calls on different
//!   `kin` may run on different threads; then the shared global `TRANS_ERR` holds the result of
//!   whichever finished last, so read the slot's `TRANS_ERR`. The safe Rust API of
//!   `rho3-t35` (`T35`) stays reentrant.
//! - The library never reads or writes `TRAFO_GLOBAL[k].SEMA_TRAFO`: it is the firmware's.
//! - Nothing unwinds across the boundary. With `std` (the default) every entry point runs
//!   inside `catch_unwind`; a caught panic (a bug) sets code 13 and writes no output. Builds
//!   with `panic = "abort"` abort instead.
//! - Without the `std` feature the crate is `#![no_std]` (no `rho3_md_load_toml`) and needs
//!   the panic strategy `abort`: bare-metal targets have it, a hosted build sets it, e.g.
//!   `CARGO_PROFILE_RELEASE_PANIC=abort cargo build -p rho3-ffi --release
//!   --no-default-features`. Its panic handler halts the calling task (an endless spin loop);
//!   a firmware that links the rlib and brings its own handler uses the staticlib instead.
//!
//! ## Example (C)
//! ```text
//! #include "rho3_trafo.h"
//! REALFELD mk = {10, 20, -30, 40, 50, 60}, rk = {0};
//! if (rho3_md_load_toml(1, "fixtures/md/piap120.toml") != RHO3_TRANS_OK) abort();
//! VTRANP35(&mk, &rk, 1);
//! if (TRANS_ERR != RHO3_TRANS_OK) puts(rho3_trans_err_text(TRANS_ERR));
//! ```
//!
//! ## Example (Rust, through the C ABI)
//! ```
//! use rho3_trafo::*;
//! let tran = core_types::TTRAN::t35(
//!     [450.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0], [0.0; 4], 1, 6);
//! let mut mk: REALFELD = [0.0; 20];
//! mk[..6].copy_from_slice(&[10.0, 20.0, -30.0, 40.0, 50.0, 60.0]);
//! let mut rk: REALFELD = [0.0; 20];
//! // SAFETY: valid pointers; no other thread uses KIN 1.
//! unsafe {
//!     assert_eq!(TRAFO_INIT35(&tran, 1), RHO3_TRANS_OK);
//!     VTRANP35(&mut mk, &mut rk, 1);
//!     assert_eq!(*&raw const TRANS_ERR, RHO3_TRANS_OK);
//!     let mut back = mk;
//!     back[0] += 1.0; // old values near the solution
//!     RTRANP35(&mut rk, &mut back, 1);
//!     assert_eq!(*&raw const TRANS_ERR, RHO3_TRANS_OK);
//!     assert!((back[0] - mk[0]).abs() < 1e-9);
//! }
//! ```

#[cfg(all(not(feature = "std"), panic = "unwind"))]
compile_error!(
    "rho3-ffi without the `std` feature is #![no_std] and needs panic = \"abort\": bare-metal \
     targets have it; on a hosted target set CARGO_PROFILE_<PROFILE>_PANIC=abort"
);

use core::ffi::c_char;
#[cfg(any(feature = "std", test))]
use core::ffi::CStr;

use rho3_t35::TransErr;
pub use rho3_t35::{FTRAFO_GLOBAL, KORRFELD, RAUMFELD, REALFELD, TTRAFO_GLOBAL, TTRAN};

/// The core crate's record types (`TTRAN`, `TTRAFO_GLOBAL`, the unions …) and constructors,
/// re-exported for Rust users of this crate.
pub mod core_types {
    pub use rho3_t35::layout::*;
}

mod boundary;
mod text;

use boundary::{guard, Slot};

// ---------------------------------------------------------------------------------------------
// Constants of the seed (literal here, so that cbindgen writes them; checked against the core)
// ---------------------------------------------------------------------------------------------

/// `MAX_ACHS`: the number of axes a `REALFELD` holds (MK or RK values, 1-based in Pascal).
pub const MAX_ACHS: usize = 20;
/// `MAX_ARMLANG`: the number of arm lengths and of coupling factors in a `TARM_VEKTOR`.
pub const MAX_ARMLANG: usize = 8;
/// `MAX_KIN`: the number of kinematics slots in `TRAFO_GLOBAL` (KIN 1..10).
pub const MAX_KIN: usize = 10;
/// `RTYP` of this transformation, for `TTRAN.RTYP`.
pub const RHO3_RTYP_T35: i8 = 35;

const _: () = assert!(
    MAX_ACHS == rho3_t35::MAX_ACHS
        && MAX_ARMLANG == rho3_t35::MAX_ARMLANG
        && MAX_KIN == rho3_t35::MAX_KIN
        && RHO3_RTYP_T35 == rho3_t35::consts::RTYP_T35
);

// ---------------------------------------------------------------------------------------------
// TRANS_ERR codes
// ---------------------------------------------------------------------------------------------

/// `TRANS_ERR` 0: success.
pub const RHO3_TRANS_OK: i16 = 0;
/// `TRANS_ERR` 1, VTRAN: degenerate orientation (`CA_QUAD < -EPS_M5`).
pub const RHO3_TRANS_ERR_DEGENERATE_ORIENTATION: i16 = 1;
/// `TRANS_ERR` 2, RTRAN: the wrist point is beyond the arm's reach (`ARG_WURZ < -EPS`).
pub const RHO3_TRANS_ERR_OUT_OF_REACH: i16 = 2;
/// `TRANS_ERR` 3, RTRAN: the wrist point is inside the arm's inner reach limit (folded arm).
pub const RHO3_TRANS_ERR_INSIDE_INNER_LIMIT: i16 = 3;
/// `TRANS_ERR` 4, RTRAN: the wrist point lies on axis 2 (shoulder singularity).
pub const RHO3_TRANS_ERR_SHOULDER_SINGULAR: i16 = 4;
/// `TRANS_ERR` 5, RTRAN: `LHW_QUAD < -EPS_LHW`; reserved, impossible without a lateral offset.
pub const RHO3_TRANS_ERR_LHW_QUAD: i16 = 5;
/// `TRANS_ERR` 6, RTRAN: the inverse kinematics did not converge within `MAX_ITER`.
pub const RHO3_TRANS_ERR_NOT_CONVERGED: i16 = 6;
/// `TRANS_ERR` 7: a non-finite (NaN or infinite) input value.
pub const RHO3_TRANS_ERR_NON_FINITE: i16 = 7;
/// `TRANS_ERR` 8: `kin` outside 1..10.
pub const RHO3_TRANS_ERR_KIN_OUT_OF_RANGE: i16 = 8;
/// `TRANS_ERR` 9: the slot of `kin` is not initialised (no successful `TRAFO_INIT35`).
pub const RHO3_TRANS_ERR_NOT_INITIALISED: i16 = 9;
/// `TRANS_ERR` 10: invalid machine data (`TRAFO_INIT35` or the `[limits]` rejected it).
pub const RHO3_TRANS_ERR_INVALID_MACHINE_DATA: i16 = 10;
/// `TRANS_ERR` 11: a NULL pointer was passed.
pub const RHO3_TRANS_ERR_NULL_POINTER: i16 = 11;
/// `TRANS_ERR` 12: the machine-data file could not be read or parsed.
pub const RHO3_TRANS_ERR_MACHINE_DATA_FILE: i16 = 12;
/// `TRANS_ERR` 13: an internal failure (a panic) was caught at the C boundary; please report.
pub const RHO3_TRANS_ERR_INTERNAL: i16 = 13;
/// `TRANS_ERR` 14: a finite input outside the documented domain: an angle beyond ±1e6°, a
/// position or length beyond ±1e5 mm, a coupling factor beyond ±10 (`docs/robustness.md`).
pub const RHO3_TRANS_ERR_OUT_OF_DOMAIN: i16 = 14;
/// `TRANS_ERR` 15, RTRAN in a configuration (`rho3_rtran_cfg`): the pose has solutions, but
/// none in the requested configuration.
pub const RHO3_TRANS_ERR_CONFIG_NOT_FOUND: i16 = 15;

/// Every named code with its core counterpart, in numeric order (checked at compile time).
const NAMED_CODES: [(i16, TransErr); 15] = [
    (
        RHO3_TRANS_ERR_DEGENERATE_ORIENTATION,
        TransErr::DegenerateOrientation,
    ),
    (RHO3_TRANS_ERR_OUT_OF_REACH, TransErr::OutOfReach),
    (
        RHO3_TRANS_ERR_INSIDE_INNER_LIMIT,
        TransErr::InsideInnerLimit,
    ),
    (RHO3_TRANS_ERR_SHOULDER_SINGULAR, TransErr::ShoulderSingular),
    (RHO3_TRANS_ERR_LHW_QUAD, TransErr::LhwQuad),
    (RHO3_TRANS_ERR_NOT_CONVERGED, TransErr::NotConverged),
    (RHO3_TRANS_ERR_NON_FINITE, TransErr::NonFinite),
    (RHO3_TRANS_ERR_KIN_OUT_OF_RANGE, TransErr::KinOutOfRange),
    (RHO3_TRANS_ERR_NOT_INITIALISED, TransErr::NotInitialised),
    (
        RHO3_TRANS_ERR_INVALID_MACHINE_DATA,
        TransErr::InvalidMachineData,
    ),
    (RHO3_TRANS_ERR_NULL_POINTER, TransErr::NullPointer),
    (RHO3_TRANS_ERR_MACHINE_DATA_FILE, TransErr::MachineDataFile),
    (RHO3_TRANS_ERR_INTERNAL, TransErr::Internal),
    (RHO3_TRANS_ERR_OUT_OF_DOMAIN, TransErr::OutOfDomain),
    (RHO3_TRANS_ERR_CONFIG_NOT_FOUND, TransErr::ConfigNotFound),
];

const _: () = {
    let mut i = 0;
    while i < NAMED_CODES.len() {
        assert!(NAMED_CODES[i].0 == NAMED_CODES[i].1.code());
        assert!(i == 0 || NAMED_CODES[i - 1].0 < NAMED_CODES[i].0);
        assert!(TransErr::ALL[i].code() == NAMED_CODES[i].1.code());
        i += 1;
    }
    assert!(TransErr::ALL.len() == NAMED_CODES.len());
    assert!(RHO3_TRANS_OK == rho3_t35::TRANS_OK);
};

// ---------------------------------------------------------------------------------------------
// The Pascal globals
// ---------------------------------------------------------------------------------------------

/// The ten kinematics slots, `TRAFO_GLOBAL[1..MAX_KIN]` of the Pascal unit: KIN `k` is
/// `TRAFO_GLOBAL[k - 1]` in C.
///
/// Zero (not initialised) at load. Firmware may read any field between calls, e.g.
/// `TRAFO_GLOBAL[kin - 1].VAR.V34.IK_ITER` after `RTRANP35`. Firmware may write fields between
/// calls on that slot (tolerances of case 34, …); the library never touches `SEMA_TRAFO`.
#[no_mangle]
pub static mut TRAFO_GLOBAL: FTRAFO_GLOBAL = [boundary::ZERO_SLOT; MAX_KIN];

/// The result of the last call: 0 or a `RHO3_TRANS_ERR_*` code.
///
/// Shared by all KIN: with calls on several KIN in parallel, read the slot's `TRANS_ERR`.
#[no_mangle]
pub static mut TRANS_ERR: i16 = 0;

/// The seed's 16-bit `VTRANP35` call counter; wraps from 32767 to −32768.
#[no_mangle]
pub static mut TRF_CNT: i16 = 0;

// ---------------------------------------------------------------------------------------------
// Entry points
// ---------------------------------------------------------------------------------------------

/// `VTRANP35(VAR MK, RK: REALFELD; KIN: BYTE)`: machine axes `mk` (degrees) to the TCP,
/// written to `rk` (X, Y, Z in mm, then O, A, T in degrees; external axes copied).
///
/// The incoming `rk[3..5]` are the old O, A, T (branch choice and unwrapping). Results in
/// `TRANS_ERR`: 0, or 8, 11, 9, 7, 14, 1 (in that order of checks); on failure `rk` is left
/// exactly as it was. Counts `TRF_CNT` on every call. `mk == rk` is allowed.
///
/// # Safety
/// `mk` and `rk` are NULL or point to `MAX_ACHS` (20) readable doubles, `rk` also writable
/// (no alignment needed). No other call on the same `kin` runs at the same time.
#[no_mangle]
pub unsafe extern "C" fn VTRANP35(mk: *mut REALFELD, rk: *mut REALFELD, kin: i8) {
    guard(kin, (), || {
        boundary::count_trf_cnt();
        let code = match Slot::of(kin) {
            Err(code) => code,
            Ok(slot) if mk.is_null() || rk.is_null() => slot.fail(RHO3_TRANS_ERR_NULL_POINTER),
            Ok(slot) => {
                // SAFETY: both pointers are non-NULL and, by this function's contract, point
                // to 20 readable doubles; read_unaligned copies them before anything is
                // written, so `mk == rk` is fine.
                let (mk_in, mut rk_io) = unsafe { (mk.read_unaligned(), rk.read_unaligned()) };
                let r = slot.run(|g| g.vtran(&mk_in, &mut rk_io));
                if r == RHO3_TRANS_OK {
                    // SAFETY: `rk` is non-NULL and writable for 20 doubles (contract).
                    unsafe { rk.write_unaligned(rk_io) };
                }
                r
            }
        };
        boundary::set_trans_err(code);
    })
}

/// `RTRANP35(VAR RK, MK: REALFELD; KIN: BYTE)`: the TCP `rk` (mm, degrees) to machine axes,
/// written to `mk` (degrees; external axes copied from `rk`).
///
/// The incoming `mk[0..5]` are the old axes: the iteration starts from them, every branch is
/// chosen nearest to them and every result is unwrapped to within ±180° of them. Results in
/// `TRANS_ERR`: 0, or 8, 11, 9, 7, 14, 2..6 (in that order of checks); on failure `mk` is left
/// exactly as it was. On success the slot's `VAR.V34.IK_ITER` holds the outer iterations
/// used. `mk == rk` is allowed.
///
/// # Safety
/// `rk` and `mk` are NULL or point to `MAX_ACHS` (20) readable doubles, `mk` also writable
/// (no alignment needed). No other call on the same `kin` runs at the same time.
#[no_mangle]
pub unsafe extern "C" fn RTRANP35(rk: *mut REALFELD, mk: *mut REALFELD, kin: i8) {
    guard(kin, (), || {
        let code = match Slot::of(kin) {
            Err(code) => code,
            Ok(slot) if mk.is_null() || rk.is_null() => slot.fail(RHO3_TRANS_ERR_NULL_POINTER),
            Ok(slot) => {
                // SAFETY: both pointers are non-NULL and point to 20 readable doubles
                // (contract); both are copied before anything is written.
                let (rk_in, mut mk_io) = unsafe { (rk.read_unaligned(), mk.read_unaligned()) };
                let r = slot.run(|g| g.rtran(&rk_in, &mut mk_io).map(drop));
                if r == RHO3_TRANS_OK {
                    // SAFETY: `mk` is non-NULL and writable for 20 doubles (contract).
                    unsafe { mk.write_unaligned(mk_io) };
                }
                r
            }
        };
        boundary::set_trans_err(code);
    })
}

/// Most solutions `rho3_rtran_all` can report: the IK's fixed capacity (a pose of this arm
/// has at most 12).
pub const RHO3_MAX_SOLUTIONS: i16 = 16;
/// Bit of a configuration byte (`rho3_rtran_all`): the wrist point behind axis 1.
pub const RHO3_CFG_BACK: u8 = 1;
/// Bit of a configuration byte: the wrist point below the lower-arm line (elbow down).
pub const RHO3_CFG_BELOW: u8 = 2;
/// Bit of a configuration byte: axis 5 negative as the machine counts it.
pub const RHO3_CFG_WRIST_NEG: u8 = 4;
/// Shift of the branch index in a configuration byte (bits 3..7).
pub const RHO3_CFG_INDEX_SHIFT: u8 = 3;

const _: () = assert!(
    RHO3_MAX_SOLUTIONS as usize == rho3_t35::ik::MAX_SOLUTIONS
        && RHO3_CFG_BACK == rho3_t35::ik::config::CFG_BACK
        && RHO3_CFG_BELOW == rho3_t35::ik::config::CFG_BELOW
        && RHO3_CFG_WRIST_NEG == rho3_t35::ik::config::CFG_WRIST_NEG
        && RHO3_CFG_INDEX_SHIFT == rho3_t35::ik::config::CFG_INDEX_SHIFT
);

/// Every solution of the TCP `rk` (mm, degrees): solution k goes to `mk_out[k]` (machine
/// axes in degrees, unwrapped to the old axes, external axes copied from `rk`) and its
/// configuration byte to `cfg_out[k]` (`RHO3_CFG_*` bits, branch index in bits 3..7),
/// nearest first by RTRANP35's metric: the largest axis change, ties within 1e-9° broken by
/// the Euclidean norm. The old axes are the incoming `mk_out[0][0..5]`. A solution on a
/// singular set stands for a continuum and is written as its member nearest the old axes;
/// `rho3_rtran_all_free` also says which axes are free.
///
/// Returns the number of solutions (0..16; at most `cap` are written, the rest are counted
/// only), or a negative code: −8, −11 (a NULL pointer, or `cap` < 1, which leaves no room
/// for the old axes), −9, −7, −2..−4, −6. `TRANS_ERR` (global and slot) is 0 or that code.
/// On failure nothing is written.
///
/// # Safety
/// `rk` is NULL or points to 20 readable doubles; `mk_out` is NULL or points to `cap`
/// writable `REALFELD`s, the first one readable; `cfg_out` is NULL or points to `cap`
/// writable bytes. No alignment needed; `rk` may be `mk_out[0]`. No other call on the same
/// `kin` runs at the same time.
#[no_mangle]
pub unsafe extern "C" fn rho3_rtran_all(
    kin: i8,
    rk: *const REALFELD,
    mk_out: *mut REALFELD,
    cfg_out: *mut u8,
    cap: i16,
) -> i16 {
    // SAFETY: the caller's contract is this function's, with no free axes requested.
    unsafe { rtran_all_impl(kin, rk, mk_out, cfg_out, core::ptr::null_mut(), false, cap) }
}

/// Bit of a free-axes byte (`rho3_rtran_all_free`) for machine axis 1; axis i has bit
/// `i − 1`. A byte of 0 is an isolated solution.
pub const RHO3_FREE_AXIS1: u8 = 1;

/// `rho3_rtran_all`, and `free_out[k]` the machine axes free at solution k: on a singular set
/// (docs/kinematics.md, "The singular sets") a solution stands for a continuum, written as its
/// member nearest the old axes, and bit `i − 1` is set for every axis i that moves along it:
/// 33 (axes 1 and 6) where the tool axis is vertical with the flange on axis 1, 40 (axes 4
/// and 6) at θ5 = 0, 56 when the coupling F1 moves axis 5 with them, their union where both
/// hold. 0 for an isolated solution. Same returns and codes as `rho3_rtran_all`; a NULL
/// `free_out` is −11.
///
/// # Safety
/// As `rho3_rtran_all`; `free_out` is NULL or points to `cap` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn rho3_rtran_all_free(
    kin: i8,
    rk: *const REALFELD,
    mk_out: *mut REALFELD,
    cfg_out: *mut u8,
    free_out: *mut u8,
    cap: i16,
) -> i16 {
    // SAFETY: the caller's contract is this function's.
    unsafe { rtran_all_impl(kin, rk, mk_out, cfg_out, free_out, true, cap) }
}

/// The body of `rho3_rtran_all` (`want_free` false, `free_out` unused) and
/// `rho3_rtran_all_free`.
///
/// # Safety
/// As `rho3_rtran_all_free` when `want_free`, else as `rho3_rtran_all`.
unsafe fn rtran_all_impl(
    kin: i8,
    rk: *const REALFELD,
    mk_out: *mut REALFELD,
    cfg_out: *mut u8,
    free_out: *mut u8,
    want_free: bool,
    cap: i16,
) -> i16 {
    guard(kin, -RHO3_TRANS_ERR_INTERNAL, || {
        let r = match Slot::of(kin) {
            Err(code) => -code,
            Ok(slot)
                if rk.is_null()
                    || mk_out.is_null()
                    || cfg_out.is_null()
                    || (want_free && free_out.is_null())
                    || cap < 1 =>
            {
                -slot.fail(RHO3_TRANS_ERR_NULL_POINTER)
            }
            Ok(slot) => {
                // SAFETY: non-NULL, 20 readable doubles each (contract); copied before
                // anything is written.
                let (rk_in, old) = unsafe { (rk.read_unaligned(), mk_out.read_unaligned()) };
                let mut out = [[0.0f64; MAX_ACHS]; rho3_t35::ik::MAX_SOLUTIONS];
                let mut cfg = [rho3_t35::ik::Config::from_byte(0); rho3_t35::ik::MAX_SOLUTIONS];
                let mut free = [0u8; rho3_t35::ik::MAX_SOLUTIONS];
                let mut n = 0usize;
                let code = slot.run(|g| {
                    n = g.rtran_all_free(&rk_in, &old, &mut out, &mut cfg, &mut free)?;
                    Ok(())
                });
                if code == RHO3_TRANS_OK {
                    let w = n.min(cap as usize);
                    for k in 0..w {
                        // SAFETY: k < cap: `mk_out`, `cfg_out` (and `free_out` when wanted)
                        // have `cap` writable elements (contract); `wrapping_add` stays
                        // inside them.
                        unsafe {
                            mk_out.wrapping_add(k).write_unaligned(out[k]);
                            cfg_out.wrapping_add(k).write(cfg[k].to_byte());
                            if want_free {
                                free_out.wrapping_add(k).write(free[k]);
                            }
                        }
                    }
                    n as i16
                } else {
                    -code
                }
            }
        };
        boundary::set_trans_err(if r < 0 { -r } else { RHO3_TRANS_OK });
        r
    })
}

/// `TRAFO_INIT35(TRAN, KIN)`: validates the machine data `tran` and initialises the slot of
/// `kin` from it (frames, case 34, default tolerances). Returns the code it also stores in
/// `TRANS_ERR`: 0, 8, 11, 10 or 14 (machine data beyond the domain).
///
/// On failure the slot is left exactly as it was (a slot that was initialised stays usable),
/// as the Pascal `TRAFO_INIT35` does; a NULL `tran` also sets the slot's `TRANS_ERR` to 11. On
/// success every field but `SEMA_TRAFO` is rewritten.
///
/// # Safety
/// `tran` is NULL or points to a readable `TTRAN` (248 bytes, no alignment needed). No other
/// call on the same `kin` runs at the same time.
#[no_mangle]
pub unsafe extern "C" fn TRAFO_INIT35(tran: *const TTRAN, kin: i8) -> i16 {
    guard(kin, RHO3_TRANS_ERR_INTERNAL, || {
        let code = match Slot::of(kin) {
            Err(code) => code,
            Ok(slot) if tran.is_null() => slot.fail(RHO3_TRANS_ERR_NULL_POINTER),
            Ok(slot) => {
                // SAFETY: non-NULL and readable for a TTRAN (contract); every bit pattern is
                // a valid TTRAN (integers, doubles and unions of doubles).
                let t = unsafe { tran.read_unaligned() };
                slot.init(|g| g.trafo_init35(&t))
            }
        };
        boundary::set_trans_err(code);
        code
    })
}

/// Loads machine data from the TOML file `path` (the schema of spec §3) and
/// initialises the slot of `kin` with it, `[limits]` and `[zero]` (the zero offsets,
/// `VAR.V34.ZERO_OFS`) included. Returns the code it also stores
/// in `TRANS_ERR`: 0; 8 (`kin`); 11 (`path` NULL); 12 when the file cannot be read or is not
/// machine data in form (not TOML, unknown or missing key, wrong type); 10 when a value breaks
/// a rule (negative length, `pm_1` not ±1, …) or `TRAFO_INIT35`, the limits or the zero
/// offsets reject the data. The message of a 12 or 10 from the file, with file, line and key, goes to stderr.
///
/// On failure the slot is left exactly as it was (a NULL `path` sets its `TRANS_ERR` to 11).
/// Only with the `std` feature.
///
/// # Safety
/// `path` is NULL or points to a NUL-terminated string (bytes of a file name, no encoding
/// assumed on Unix). No other call on the same `kin` runs at the same time.
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn rho3_md_load_toml(kin: i8, path: *const c_char) -> i16 {
    guard(kin, RHO3_TRANS_ERR_INTERNAL, || {
        let code = match Slot::of(kin) {
            Err(code) => code,
            Ok(slot) if path.is_null() => slot.fail(RHO3_TRANS_ERR_NULL_POINTER),
            Ok(slot) => {
                // SAFETY: non-NULL and NUL-terminated (contract); only read during this call.
                let bytes = unsafe { CStr::from_ptr(path) }.to_bytes();
                boundary::load_toml(slot, bytes)
            }
        };
        boundary::set_trans_err(code);
        code
    })
}

/// The seed's `ARC_TAN(Z, N)`: the angle of the point (N, Z) in −π..π (radians), bug for bug
/// (`PI_ = 3.1415927`, |N| ≤ `EPS_ARC` = 1e-6 counts as 0, Z = 0 with N < 0 gives −`PI_`).
/// Does not touch `TRANS_ERR` (except code 13 after a caught internal failure, with NaN
/// returned).
#[no_mangle]
pub extern "C" fn ARC_TAN(z: f64, n: f64) -> f64 {
    guard(0, f64::NAN, || rho3_t35::ARC_TAN(z, n))
}

/// The static English text of a `TRANS_ERR` code: "ok" for 0, "unknown TRANS_ERR code" for a
/// number that is no code. Never NULL; the string is NUL-terminated and must not be freed.
#[no_mangle]
pub extern "C" fn rho3_trans_err_text(code: i16) -> *const c_char {
    guard(0, text::INTERNAL_TEXT.as_ptr(), || {
        text::trans_err_c_text(code).as_ptr()
    })
}

#[cfg(test)]
mod tests;
