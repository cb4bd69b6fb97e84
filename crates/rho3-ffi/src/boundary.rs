//! The boundary machinery: the panic guard, the shared globals and the slot copies.
//!
//! No reference to a `static mut` is ever made: the statics are reached through raw pointers
//! (`&raw mut`), slots are copied into locals byte-wise and written back the same way, and
//! `TRANS_ERR` / `TRF_CNT` are accessed atomically where the target has 16-bit atomics.

use core::mem::{offset_of, size_of};
use core::ptr;

use rho3_t35::{kin_index, TransErr, TTRAFO_GLOBAL};

#[cfg(feature = "std")]
use crate::RHO3_TRANS_ERR_INTERNAL;
use crate::{RHO3_TRANS_OK, TRAFO_GLOBAL, TRANS_ERR, TRF_CNT};

/// A slot as the controller's zeroed memory holds it: not initialised.
//
// SAFETY: every field of TTRAFO_GLOBAL is an integer, a float, a bool or a union of floats and
// integers (it derives `FromZeros`), so all-zero bytes are a valid value.
pub(crate) const ZERO_SLOT: TTRAFO_GLOBAL = unsafe { core::mem::zeroed() };

/// The first byte the library copies: everything after `SEMA_TRAFO`, the only field that
/// does not accept every bit pattern (a `bool`) and the firmware's semaphore.
const SLOT_TAIL: usize = offset_of!(TTRAFO_GLOBAL, DUMMY);
const SLOT_SIZE: usize = size_of::<TTRAFO_GLOBAL>();
const _: () = assert!(offset_of!(TTRAFO_GLOBAL, SEMA_TRAFO) == 0 && SLOT_TAIL == 2);

/// Runs `f`, catching a panic: then code 13 goes to `TRANS_ERR` (and to the slot of `kin`
/// when `kin` is valid) and `on_panic` is returned.
#[cfg(feature = "std")]
pub(crate) fn guard<T>(kin: i8, on_panic: T, f: impl FnOnce() -> T) -> T {
    use std::panic::{catch_unwind, AssertUnwindSafe};
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(v) => v,
        Err(payload) => {
            // The payload's destructor is foreign code too: keep it inside a boundary, and
            // leak a second payload rather than risk a third.
            if let Err(again) = catch_unwind(AssertUnwindSafe(move || drop(payload))) {
                core::mem::forget(again);
            }
            if let Ok(slot) = Slot::of(kin) {
                slot.fail(RHO3_TRANS_ERR_INTERNAL);
            }
            set_trans_err(RHO3_TRANS_ERR_INTERNAL);
            on_panic
        }
    }
}

/// Without `std` there is no unwinding: a panic ends in the halting panic handler.
#[cfg(not(feature = "std"))]
pub(crate) fn guard<T>(_kin: i8, _on_panic: T, f: impl FnOnce() -> T) -> T {
    f()
}

#[cfg(all(not(feature = "std"), not(test)))]
#[panic_handler]
fn halt(_: &core::panic::PanicInfo) -> ! {
    loop {
        core::hint::spin_loop();
    }
}

/// The personality routine that the precompiled `core` of a hosted target (built for
/// unwinding, e.g. `x86_64-unknown-linux-gnu`) names in its unwind tables. Nothing unwinds in
/// this build (`panic = "abort"`, no unwinder linked), so it is never called; it only spares
/// the firmware a symbol of the Rust runtime (docs/ffi.md, "Firmware"). Bare-metal targets
/// (`target_os = "none"`) ship a `core` built for `abort` that does not name it, and get none,
/// so that two Rust libraries in one image do not both define it.
#[cfg(all(not(feature = "std"), not(test), not(target_os = "none")))]
#[no_mangle]
pub extern "C" fn rust_eh_personality() -> ! {
    loop {
        core::hint::spin_loop();
    }
}

/// The code of a core result.
pub(crate) fn code_of<T>(r: &Result<T, TransErr>) -> i16 {
    match r {
        Ok(_) => RHO3_TRANS_OK,
        Err(e) => e.code(),
    }
}

#[cfg(target_has_atomic = "16")]
mod cells {
    use core::sync::atomic::{AtomicI16, Ordering::Relaxed};

    const _: () = assert!(core::mem::align_of::<i16>() == core::mem::align_of::<AtomicI16>());

    fn cell(p: *mut i16) -> &'static AtomicI16 {
        // SAFETY: `p` is the address of one of this crate's `static mut i16`, valid for
        // 'static and aligned for AtomicI16 (asserted above). Rust only accesses them through
        // these atomics; C reads them after its own call returned (program order).
        unsafe { AtomicI16::from_ptr(p) }
    }
    pub(super) fn store(p: *mut i16, v: i16) {
        cell(p).store(v, Relaxed);
    }
    pub(super) fn update(p: *mut i16, f: fn(i16) -> i16) {
        let _ = cell(p).fetch_update(Relaxed, Relaxed, |c| Some(f(c)));
    }
}

#[cfg(not(target_has_atomic = "16"))]
mod cells {
    // Without 16-bit atomics calls must not overlap at all (documented in the header).
    pub(super) fn store(p: *mut i16, v: i16) {
        // SAFETY: `p` is the address of a `static mut i16` of this crate; no call overlaps.
        unsafe { p.write(v) }
    }
    pub(super) fn update(p: *mut i16, f: fn(i16) -> i16) {
        // SAFETY: as in `store`.
        unsafe { p.write(f(p.read())) }
    }
}

/// Sets the global `TRANS_ERR`.
pub(crate) fn set_trans_err(code: i16) {
    cells::store(&raw mut TRANS_ERR, code);
}

/// `TRF_CNT := TRF_CNT + 1`, wrapping as the seed's 16-bit counter.
pub(crate) fn count_trf_cnt() {
    cells::update(&raw mut TRF_CNT, rho3_t35::trf_cnt_next);
}

/// A valid KIN: the index of its slot in `TRAFO_GLOBAL`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Slot {
    k: usize,
}

impl Slot {
    /// The slot of a Pascal KIN, or code 8.
    pub(crate) fn of(kin: i8) -> Result<Slot, i16> {
        kin_index(kin).map(|k| Slot { k }).map_err(TransErr::code)
    }

    fn ptr(self) -> *mut TTRAFO_GLOBAL {
        // In bounds: `k < MAX_KIN` (kin_index); wrapping_add keeps this free of `unsafe`.
        (&raw mut TRAFO_GLOBAL)
            .cast::<TTRAFO_GLOBAL>()
            .wrapping_add(self.k)
    }

    /// Stores `code` in the slot's `TRANS_ERR` only, and returns it.
    pub(crate) fn fail(self, code: i16) -> i16 {
        // SAFETY: `ptr()` is in bounds of TRAFO_GLOBAL; only the i16 field is written, through
        // a raw place (no reference); no other call on this KIN runs (contract).
        unsafe { (&raw mut (*self.ptr()).TRANS_ERR).write(code) };
        code
    }

    /// A copy of the slot (with `SEMA_TRAFO` = false in the copy).
    fn load(self) -> TTRAFO_GLOBAL {
        let mut g = ZERO_SLOT;
        // SAFETY: bytes SLOT_TAIL..SLOT_SIZE of the slot lie inside TRAFO_GLOBAL and those of
        // `g` inside the local, which do not overlap. Every field in that range accepts any
        // bit pattern (integers, floats, unions of them), so `g` stays a valid value. No other
        // call on this KIN writes the slot meanwhile (contract).
        unsafe {
            ptr::copy_nonoverlapping(
                self.ptr().cast::<u8>().add(SLOT_TAIL),
                (&raw mut g).cast::<u8>().add(SLOT_TAIL),
                SLOT_SIZE - SLOT_TAIL,
            );
        }
        g
    }

    /// Writes the copy back, all but `SEMA_TRAFO`.
    fn store(self, g: &TTRAFO_GLOBAL) {
        // SAFETY: as in `load`, in the other direction; raw bytes (padding included) into
        // memory owned by the static, which holds no Rust reference.
        unsafe {
            ptr::copy_nonoverlapping(
                (g as *const TTRAFO_GLOBAL).cast::<u8>().add(SLOT_TAIL),
                self.ptr().cast::<u8>().add(SLOT_TAIL),
                SLOT_SIZE - SLOT_TAIL,
            );
        }
    }

    /// Runs a core call on a copy of the slot and writes the copy back (the core records its
    /// result in the slot's `TRANS_ERR` itself).
    pub(crate) fn run(self, f: impl FnOnce(&mut TTRAFO_GLOBAL) -> Result<(), TransErr>) -> i16 {
        let mut g = self.load();
        let r = f(&mut g);
        self.store(&g);
        code_of(&r)
    }

    /// Initialises the slot: `f` builds it in a copy, written back only if `f` succeeds. On
    /// failure the slot is left exactly as it was, `TRANS_ERR` included, as the Pascal
    /// `TRAFO_INIT35` does (only the global `TRANS_ERR` tells).
    pub(crate) fn init(self, f: impl FnOnce(&mut TTRAFO_GLOBAL) -> Result<(), TransErr>) -> i16 {
        let mut g = self.load();
        match f(&mut g) {
            Ok(()) => {
                g.TRANS_ERR = RHO3_TRANS_OK;
                self.store(&g);
                RHO3_TRANS_OK
            }
            Err(e) => e.code(),
        }
    }
}

/// `rho3_md_load_toml` after the argument checks.
#[cfg(feature = "std")]
pub(crate) fn load_toml(slot: Slot, path: &[u8]) -> i16 {
    use std::io::Write;
    let path = match path_of(path) {
        Some(p) => p,
        None => return TransErr::MachineDataFile.code(),
    };
    match rho3_md::load_file(&path) {
        Err(e) => {
            // 12 (unreadable, not TOML, unknown key, wrong type, missing) or 10 (a value
            // breaks a rule), as rho3-md maps it.
            let _ = writeln!(std::io::stderr(), "rho3_md_load_toml: {e}");
            e.code()
        }
        Ok(md) => slot.init(|g| md.init_slot(g).map_err(|e| e.trans_err())),
    }
}

#[cfg(all(feature = "std", unix))]
fn path_of(bytes: &[u8]) -> Option<std::path::PathBuf> {
    use std::os::unix::ffi::OsStrExt;
    Some(std::ffi::OsStr::from_bytes(bytes).into())
}

#[cfg(all(feature = "std", not(unix)))]
fn path_of(bytes: &[u8]) -> Option<std::path::PathBuf> {
    core::str::from_utf8(bytes).ok().map(Into::into)
}
