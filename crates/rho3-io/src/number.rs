//! Numbers in the CSV format shared with the Pascal golden driver.
//!
//! Written: `[-]D.DDDDDDDDDDDDDDDDE[+-]DDD`, 17 significant digits and a 3-digit exponent, as
//! Free Pascal's `Str(X:24)` without its leading blank (`1.2345678901234567E+002`,
//! `-0.0000000000000000E+000`); non-finite values as `NaN`, `Inf`, `-Inf`. The text reads back
//! to the same `f64`.
//!
//! Read: anything Rust's `f64` parser takes (`1`, `1.5e3`, `-0.0`, `inf`, `infinity`, `nan`,
//! in any case), plus Pascal's `Nan` and `+Inf`, with blanks around the field ignored.

use std::fmt::Write as _;

/// Appends `x` in the shared format to `out`.
pub fn write_f64(out: &mut String, x: f64) {
    if x.is_nan() {
        out.push_str("NaN");
        return;
    }
    if x.is_infinite() {
        out.push_str(if x > 0.0 { "Inf" } else { "-Inf" });
        return;
    }
    // Rust's `{:.16E}` is correctly rounded: `1.2345678901234567E2`, `-0.0000000000000000E0`.
    let s = format!("{x:.16E}");
    let (mant, exp) = s.split_once('E').unwrap_or((&s, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    let sign = if exp < 0 { '-' } else { '+' };
    let _ = write!(out, "{mant}E{sign}{:03}", exp.unsigned_abs());
}

/// `x` in the shared format.
pub fn f64_str(x: f64) -> String {
    let mut s = String::with_capacity(24);
    write_f64(&mut s, x);
    s
}

/// Reads one number field; `None` when it is not a number.
pub fn parse_f64(field: &str) -> Option<f64> {
    let t = field.trim();
    if let Some(rest) = t.strip_prefix('+') {
        // Rust takes `+inf` and `+1` too; a second sign is not a number.
        if rest.starts_with(['+', '-']) {
            return None;
        }
    }
    t.parse::<f64>().ok()
}

/// Reads one integer field (`kin`, `trans_err`, `iter`); `None` when it is not an integer.
pub fn parse_i64(field: &str) -> Option<i64> {
    field.trim().parse::<i64>().ok()
}

/// A deviation as reports show it: `1.0000e-06`, `5.0000e+00`, `0`, `inf`.
pub fn dev_str(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.is_infinite() {
        "inf".into()
    } else if x.is_nan() {
        "nan".into()
    } else {
        let s = format!("{x:.4e}");
        let (mant, exp) = s.split_once('e').unwrap_or((&s, "0"));
        let exp: i32 = exp.parse().unwrap_or(0);
        let sign = if exp < 0 { '-' } else { '+' };
        format!("{mant}e{sign}{:02}", exp.unsigned_abs())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_the_pascal_form() {
        assert_eq!(f64_str(123.45678901234567), "1.2345678901234567E+002");
        assert_eq!(f64_str(-0.5), "-5.0000000000000000E-001");
        assert_eq!(f64_str(0.0), "0.0000000000000000E+000");
        assert_eq!(f64_str(-0.0), "-0.0000000000000000E+000");
        assert_eq!(f64_str(-1.0000000000000002e-6), "-1.0000000000000002E-006");
        assert_eq!(f64_str(1e300), "1.0000000000000001E+300");
        assert_eq!(f64_str(5e-324), "4.9406564584124654E-324");
        assert_eq!(f64_str(f64::NAN), "NaN");
        assert_eq!(f64_str(f64::INFINITY), "Inf");
        assert_eq!(f64_str(f64::NEG_INFINITY), "-Inf");
        assert_eq!(f64_str(f64::MAX).len(), 23);
    }

    #[test]
    fn round_trips_exactly() {
        for x in [
            0.1,
            -1.0 / 3.0,
            std::f64::consts::PI * 1e7,
            1e-310,
            f64::MAX,
            f64::MIN_POSITIVE,
            -0.0,
        ] {
            let y = parse_f64(&f64_str(x)).unwrap();
            assert_eq!(x.to_bits(), y.to_bits(), "{x}");
        }
    }

    #[test]
    fn reads_what_rust_and_pascal_write() {
        assert_eq!(parse_f64(" 1E+002 "), Some(100.0));
        assert_eq!(parse_f64("1.5"), Some(1.5));
        assert_eq!(parse_f64("+2"), Some(2.0));
        // A decimal beyond the f64 range reads as ±Inf (strtod, and the Pascal reference's
        // VAL), so the row fails with TRANS_ERR 7; below it, as 0. Found by fuzz/csv_reader.
        assert_eq!(parse_f64("1e400"), Some(f64::INFINITY));
        assert_eq!(
            parse_f64("-6.1069727567229620e+01302101"),
            Some(f64::NEG_INFINITY)
        );
        assert_eq!(parse_f64("1e-400"), Some(0.0));
        assert_eq!(
            parse_f64(&format!("-24{}", "4".repeat(320))),
            Some(f64::NEG_INFINITY)
        );
        assert!(parse_f64("Nan").unwrap().is_nan());
        assert!(parse_f64("NaN").unwrap().is_nan());
        assert_eq!(parse_f64("+Inf"), Some(f64::INFINITY));
        assert_eq!(parse_f64("inf"), Some(f64::INFINITY));
        assert_eq!(parse_f64("-INF"), Some(f64::NEG_INFINITY));
        assert_eq!(parse_f64("abc"), None);
        assert_eq!(parse_f64(""), None);
        assert_eq!(parse_f64("+-1"), None);
        assert_eq!(parse_i64(" -1 "), Some(-1));
        assert_eq!(parse_i64("1.0"), None);
        assert_eq!(dev_str(1e-6), "1.0000e-06");
        assert_eq!(dev_str(5.0), "5.0000e+00");
        assert_eq!(dev_str(1.5e-300), "1.5000e-300");
    }
}
