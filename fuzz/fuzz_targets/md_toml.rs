//! The TOML machine-data loader with arbitrary bytes.
//!
//! Checks: parsing returns (no panic); an error has a message, a key or location where the
//! kind has one, and code 10 or 12; accepted data is never refused by the core
//! (`TRAFO_INIT35` and the limits succeed on it, as rho3-md promises), and it survives a
//! write and re-read unchanged.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rho3_t35::TTRAFO_GLOBAL;
use zerocopy::{FromZeros, IntoBytes};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match rho3_md::parse_str(text, "fuzz.toml") {
        Err(e) => {
            let msg = e.to_string();
            assert!(
                msg.starts_with("fuzz.toml"),
                "message without the file: {msg}"
            );
            assert!(matches!(e.code(), 10 | 12), "code {} for {msg}", e.code());
            if let Err(all) = rho3_md::parse_str_all(text, "fuzz.toml") {
                assert!(!all.is_empty());
            } else {
                panic!("parse_str failed but parse_str_all did not: {msg}");
            }
        }
        Ok(md) => {
            let tran = md.to_ttran();
            let mut g = TTRAFO_GLOBAL::new_zeroed();
            g.trafo_init35(&tran)
                .unwrap_or_else(|e| panic!("accepted machine data refused by the core: {e}"));
            g.set_limits(&md.limits())
                .unwrap_or_else(|e| panic!("accepted limits refused by the core: {e}"));
            let again = rho3_md::parse_str(&md.to_toml(), "again.toml")
                .unwrap_or_else(|e| panic!("written machine data does not parse: {e}"));
            assert_eq!(
                again.to_ttran().as_bytes(),
                tran.as_bytes(),
                "write/read changed the record"
            );
        }
    }
});
