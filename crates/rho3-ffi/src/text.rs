//! Static NUL-terminated texts of the `TRANS_ERR` codes, built at compile time from the core's
//! `TransErr::text`, so the C texts cannot drift from the Rust ones.

use core::ffi::CStr;

use rho3_t35::TransErr;

/// The bytes of `s` followed by a NUL; `N` must be `s.len() + 1`.
const fn nul_terminated<const N: usize>(s: &str) -> [u8; N] {
    let b = s.as_bytes();
    assert!(b.len() + 1 == N);
    let mut out = [0u8; N];
    let mut i = 0;
    while i < b.len() {
        out[i] = b[i];
        i += 1;
    }
    out
}

/// A `&'static CStr` from a constant `&str` (compile error if it contains a NUL).
macro_rules! c_text {
    ($s:expr) => {{
        const S: &str = $s;
        const B: [u8; S.len() + 1] = nul_terminated::<{ S.len() + 1 }>(S);
        const C: &CStr = match CStr::from_bytes_with_nul(&B) {
            Ok(c) => c,
            Err(_) => panic!("a TRANS_ERR text contains a NUL"),
        };
        C
    }};
}

/// The text of code 0 (the same as `rho3_t35::trans_err_text(0)`).
const OK_TEXT: &CStr = c_text!("ok");
/// The text of a number that is no code (the same as `rho3_t35::trans_err_text`).
const UNKNOWN_TEXT: &CStr = c_text!("unknown TRANS_ERR code");
/// The text of code 13, also returned if the lookup itself failed.
pub(crate) const INTERNAL_TEXT: &CStr = c_text!(TransErr::Internal.text());

/// Codes 1..=13 in order.
const CODE_TEXTS: [&CStr; 13] = [
    c_text!(TransErr::DegenerateOrientation.text()),
    c_text!(TransErr::OutOfReach.text()),
    c_text!(TransErr::InsideInnerLimit.text()),
    c_text!(TransErr::ShoulderSingular.text()),
    c_text!(TransErr::LhwQuad.text()),
    c_text!(TransErr::NotConverged.text()),
    c_text!(TransErr::NonFinite.text()),
    c_text!(TransErr::KinOutOfRange.text()),
    c_text!(TransErr::NotInitialised.text()),
    c_text!(TransErr::InvalidMachineData.text()),
    c_text!(TransErr::NullPointer.text()),
    c_text!(TransErr::MachineDataFile.text()),
    INTERNAL_TEXT,
];

/// The text of code 15.
const CONFIG_NOT_FOUND_TEXT: &CStr = c_text!(TransErr::ConfigNotFound.text());

/// The static text of any `TRANS_ERR` value.
pub(crate) fn trans_err_c_text(code: i16) -> &'static CStr {
    match code {
        0 => OK_TEXT,
        1..=13 => CODE_TEXTS[(code - 1) as usize],
        15 => CONFIG_NOT_FOUND_TEXT,
        _ => UNKNOWN_TEXT,
    }
}
