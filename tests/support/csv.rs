//! The CSV files of the golden tests (`fixtures/points/`, `fixtures/golden/`): a header line,
//! then one row per line, fields separated by `,`, no quoting. As the Pascal driver reads
//! them: blanks around a field and a `\r` before the `\n` are ignored, blank lines skipped.

use std::path::Path;

/// A CSV file: the header fields and the rows, each with its line number.
#[derive(Clone, Debug)]
pub struct Csv {
    /// Header fields.
    pub header: Vec<String>,
    /// `(line, fields)` of every data row.
    pub rows: Vec<(usize, Vec<String>)>,
}

/// Reads `path`; panics with the file name on an I/O error or an empty file.
pub fn read(path: &Path) -> Csv {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text
        .split('\n')
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty());
    let (_, h) = lines
        .next()
        .unwrap_or_else(|| panic!("{}: empty file", path.display()));
    let split = |l: &str| {
        l.split(',')
            .map(|f| f.trim().to_string())
            .collect::<Vec<_>>()
    };
    Csv {
        header: split(h),
        rows: lines.map(|(n, l)| (n, split(l))).collect(),
    }
}

/// A number field as the shared format has it: decimal numbers, and `NaN`, `Inf`, `+Inf`,
/// `-Inf` in any case.
pub fn parse_f64(s: &str) -> Option<f64> {
    match s.to_ascii_lowercase().as_str() {
        "nan" => return Some(f64::NAN),
        "inf" | "+inf" => return Some(f64::INFINITY),
        "-inf" => return Some(f64::NEG_INFINITY),
        _ => {}
    }
    let body = s.strip_prefix(['+', '-']).unwrap_or(s);
    let ok = body
        .bytes()
        .all(|b| b.is_ascii_digit() || matches!(b, b'.' | b'e' | b'E' | b'+' | b'-'))
        && body
            .bytes()
            .next()
            .is_some_and(|b| b.is_ascii_digit() || b == b'.');
    if !ok {
        return None;
    }
    s.parse::<f64>().ok()
}

/// The shared output format of a number: `[-]D.DDDDDDDDDDDDDDDDE[+-]DDD`, `NaN`, `Inf`, `-Inf`.
pub fn fmt_f64(x: f64) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "Inf".into() } else { "-Inf".into() };
    }
    let s = format!("{x:.16E}");
    let (m, e) = s.split_once('E').unwrap_or((&s, "0"));
    let e: i32 = e.parse().unwrap_or(0);
    format!(
        "{m}E{}{:03}",
        if e < 0 { '-' } else { '+' },
        e.unsigned_abs()
    )
}
