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

/// Every code with its text, in numeric order.
const CODE_TEXTS: [(TransErr, &CStr); 15] = [
    (
        TransErr::DegenerateOrientation,
        c_text!(TransErr::DegenerateOrientation.text()),
    ),
    (TransErr::OutOfReach, c_text!(TransErr::OutOfReach.text())),
    (
        TransErr::InsideInnerLimit,
        c_text!(TransErr::InsideInnerLimit.text()),
    ),
    (
        TransErr::ShoulderSingular,
        c_text!(TransErr::ShoulderSingular.text()),
    ),
    (TransErr::LhwQuad, c_text!(TransErr::LhwQuad.text())),
    (
        TransErr::NotConverged,
        c_text!(TransErr::NotConverged.text()),
    ),
    (TransErr::NonFinite, c_text!(TransErr::NonFinite.text())),
    (
        TransErr::KinOutOfRange,
        c_text!(TransErr::KinOutOfRange.text()),
    ),
    (
        TransErr::NotInitialised,
        c_text!(TransErr::NotInitialised.text()),
    ),
    (
        TransErr::InvalidMachineData,
        c_text!(TransErr::InvalidMachineData.text()),
    ),
    (TransErr::NullPointer, c_text!(TransErr::NullPointer.text())),
    (
        TransErr::MachineDataFile,
        c_text!(TransErr::MachineDataFile.text()),
    ),
    (TransErr::Internal, INTERNAL_TEXT),
    (TransErr::OutOfDomain, c_text!(TransErr::OutOfDomain.text())),
    (
        TransErr::ConfigNotFound,
        c_text!(TransErr::ConfigNotFound.text()),
    ),
];

const _: () = assert!(CODE_TEXTS.len() == TransErr::ALL.len());

/// The static text of any `TRANS_ERR` value.
pub(crate) fn trans_err_c_text(code: i16) -> &'static CStr {
    if code == 0 {
        return OK_TEXT;
    }
    CODE_TEXTS
        .iter()
        .find(|(e, _)| e.code() == code)
        .map_or(UNKNOWN_TEXT, |(_, t)| t)
}
