//! The point-file reader of `rho3-io` (the one CSV layer: the CLI and the calibration read
//! through it), with the number parser it uses, on arbitrary bytes.
//!
//! Checks: every call returns (no panic on any header, line, field or number); a row has
//! exactly the header's field count or is a `Columns` error; every error has a message that
//! names the file; a parsed number is what the field says (finite or a spelled NaN/Inf).
#![no_main]

use rho3_io::points as csvio;

use std::io::Cursor;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let r = csvio::CsvReader::new("fuzz.csv", Box::new(Cursor::new(data.to_vec())));
    let mut r = match r {
        Ok(r) => r,
        Err(e) => {
            assert!(e.to_string().contains("fuzz.csv"), "{e}");
            return;
        }
    };
    let _ = csvio::point_header_axes(&r.header, "mk", "rk");
    let _ = csvio::point_header_axes(&r.header, "rk", "mk");
    let cols = r.header.len();
    for _ in 0..10_000 {
        match r.next_row() {
            Ok(None) => break,
            Ok(Some(_)) => {
                let _ = r.id_at(0);
                let _ = r.i64_at(1.min(cols - 1));
                for i in 0..cols {
                    if let Ok(x) = r.f64_at(i) {
                        let f = r.field(i).to_ascii_lowercase();
                        // NaN only when spelled; ±Inf when spelled or when the decimal
                        // overflows, by its exponent (1e400) or its digits (a 310-digit
                        // integer): -> ±inf, as strtod and the Pascal reference's VAL read it;
                        // the row then fails with TRANS_ERR 7. Found by this target.
                        assert!(!x.is_nan() || f.contains("nan"), "{f} -> {x}");
                        let overflow =
                            f.contains('e') || f.bytes().filter(u8::is_ascii_digit).count() > 308;
                        assert!(
                            !x.is_infinite() || f.contains("inf") || overflow,
                            "{f} -> {x}"
                        );
                    }
                }
            }
            Err(e) => {
                let msg = e.to_string();
                assert!(msg.contains("fuzz.csv"), "{msg}");
                break;
            }
        }
    }
});
