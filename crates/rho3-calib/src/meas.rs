//! Measurement and pose files (CSV, read with the `csv` crate).
//!
//! The project's CSV conventions: a header line, one row per line, `,` between fields, blanks
//! around a field and blank lines ignored, ids are tokens `[A-Za-z0-9_.+-]+`.
//!
//! - Measurements: `id,mk1,…,mk6,x,y,z` (positions) or `id,mk1,…,mk6,x,y,z,o,a,t` (full
//!   poses): the commanded machine axes (degrees) and the measured TCP in the measuring
//!   device's frame (mm; O, A, T in degrees, `R = Rz(O)·Ry(A)·Rx(T)`).
//! - Poses: `id,mk1,…,mk6` (what `rho3 calibrate poses` writes); further columns are ignored,
//!   so a measurement file is also a pose file.
//!
//! Every error names the file and line: a missing or unknown column, a row with the wrong
//! number of fields, a field that is not a finite number, a bad or duplicate id.

use std::collections::HashMap;
use std::fmt::Write as _;

use nalgebra::{Matrix3, Vector3};

use crate::error::CalibError;
use crate::model::rot_oat_deg;

/// One measured pose.
#[derive(Clone, Debug, PartialEq)]
pub struct Measurement {
    /// The row's id.
    pub id: String,
    /// The line of the file (1-based), for messages.
    pub line: usize,
    /// Commanded machine axes MK1..MK6 (degrees).
    pub mk: [f64; 6],
    /// Measured TCP position in the device frame (mm).
    pub p: Vector3<f64>,
    /// Measured TCP orientation in the device frame (full poses only).
    pub r: Option<Matrix3<f64>>,
}

/// One pose to measure.
#[derive(Clone, Debug, PartialEq)]
pub struct PoseRow {
    /// Id.
    pub id: String,
    /// Machine axes MK1..MK6 (degrees).
    pub mk: [f64; 6],
}

const MK: [&str; 6] = ["mk1", "mk2", "mk3", "mk4", "mk5", "mk6"];

/// `true` for an id token `[A-Za-z0-9_.+-]+`.
pub fn is_id_token(s: &str) -> bool {
    !s.is_empty()
        && s.bytes()
            .all(|b| b.is_ascii_alphanumeric() || matches!(b, b'_' | b'.' | b'+' | b'-'))
}

struct Table {
    header: Vec<String>,
    rows: Vec<(usize, Vec<String>)>,
}

fn read_table(text: &str, file: &str) -> Result<Table, CalibError> {
    let err = |line: usize, msg: String| CalibError::Csv {
        file: file.to_string(),
        line,
        msg,
    };
    let mut rd = csv::ReaderBuilder::new()
        .has_headers(true)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let header: Vec<String> = rd
        .headers()
        .map_err(|e| err(1, format!("header: {e}")))?
        .iter()
        .map(str::to_string)
        .collect();
    if header.iter().all(String::is_empty) {
        return Err(err(1, "empty file, no header line".into()));
    }
    // The csv crate's line numbers skip blank lines: count from the byte offset instead.
    // A record's position is where its reading began, before the blank lines it skipped.
    let line_at = |byte: u64| {
        let b = text.as_bytes();
        let mut i = (byte as usize).min(b.len());
        while i < b.len() && (b[i] == b'\n' || b[i] == b'\r') {
            i += 1;
        }
        1 + b[..i].iter().filter(|&&c| c == b'\n').count()
    };
    let mut rows = Vec::new();
    for rec in rd.records() {
        let rec = rec.map_err(|e| {
            let line = e.position().map_or(0, |p| line_at(p.byte()));
            err(line, e.to_string())
        })?;
        let line = rec.position().map_or(0, |p| line_at(p.byte()));
        if rec.len() != header.len() {
            return Err(err(
                line,
                format!("expected {} fields, got {}", header.len(), rec.len()),
            ));
        }
        rows.push((line, rec.iter().map(str::to_string).collect()));
    }
    Ok(Table { header, rows })
}

fn number(file: &str, line: usize, col: &str, s: &str) -> Result<f64, CalibError> {
    match s.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(CalibError::Csv {
            file: file.to_string(),
            line,
            msg: format!("column {col}: not a finite number: `{s}`"),
        }),
    }
}

fn id_of(
    file: &str,
    line: usize,
    s: &str,
    seen: &mut HashMap<String, usize>,
) -> Result<String, CalibError> {
    let err = |msg: String| CalibError::Csv {
        file: file.to_string(),
        line,
        msg,
    };
    if !is_id_token(s) {
        return Err(err(format!("column id: not an id token: `{s}`")));
    }
    if let Some(first) = seen.insert(s.to_string(), line) {
        return Err(err(format!("duplicate id `{s}` (first on line {first})")));
    }
    Ok(s.to_string())
}

/// Parses a measurement file's text; `file` names it in messages.
pub fn parse_measurements(text: &str, file: &str) -> Result<Vec<Measurement>, CalibError> {
    let t = read_table(text, file)?;
    let pos: Vec<&str> = ["id"]
        .into_iter()
        .chain(MK)
        .chain(["x", "y", "z"])
        .collect();
    let full: Vec<&str> = pos.iter().copied().chain(["o", "a", "t"]).collect();
    let h: Vec<&str> = t.header.iter().map(String::as_str).collect();
    let is_full = if h == full {
        true
    } else if h == pos {
        false
    } else {
        let want = if h.len() > pos.len() { &full } else { &pos };
        let missing: Vec<&str> = want.iter().copied().filter(|c| !h.contains(c)).collect();
        let unknown: Vec<&str> = h.iter().copied().filter(|c| !full.contains(c)).collect();
        let mut msg = format!(
            "header: expected `{}` or `{}`",
            pos.join(","),
            full.join(",")
        );
        if !missing.is_empty() {
            let _ = write!(msg, "; missing column(s) {}", missing.join(", "));
        }
        if !unknown.is_empty() {
            let _ = write!(msg, "; unknown column(s) {}", unknown.join(", "));
        }
        return Err(CalibError::Csv {
            file: file.to_string(),
            line: 1,
            msg,
        });
    };
    let mut seen = HashMap::new();
    let mut out = Vec::with_capacity(t.rows.len());
    for (line, row) in &t.rows {
        let line = *line;
        let id = id_of(file, line, &row[0], &mut seen)?;
        let mut v = [0.0; 12];
        for (i, x) in v.iter_mut().enumerate().take(row.len() - 1) {
            *x = number(file, line, h[i + 1], &row[i + 1])?;
        }
        out.push(Measurement {
            id,
            line,
            mk: [v[0], v[1], v[2], v[3], v[4], v[5]],
            p: Vector3::new(v[6], v[7], v[8]),
            r: is_full.then(|| rot_oat_deg([v[9], v[10], v[11]])),
        });
    }
    if out.is_empty() {
        return Err(CalibError::Csv {
            file: file.to_string(),
            line: 1,
            msg: "no measurement rows after the header".into(),
        });
    }
    Ok(out)
}

/// Reads a measurement file.
pub fn read_measurements(path: &std::path::Path) -> Result<Vec<Measurement>, CalibError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| CalibError::Io {
        file: name.clone(),
        source,
    })?;
    parse_measurements(&text, &name)
}

/// Parses a pose file's text: the columns `id,mk1..mk6` first, others ignored.
pub fn parse_poses(text: &str, file: &str) -> Result<Vec<PoseRow>, CalibError> {
    let t = read_table(text, file)?;
    let want: Vec<&str> = ["id"].into_iter().chain(MK).collect();
    let h: Vec<&str> = t.header.iter().map(String::as_str).collect();
    if h.len() < 7 || h[..7] != want[..] {
        return Err(CalibError::Csv {
            file: file.to_string(),
            line: 1,
            msg: format!(
                "header: expected the columns `{}` first, got `{}`",
                want.join(","),
                h.join(",")
            ),
        });
    }
    let mut seen = HashMap::new();
    let mut out = Vec::new();
    for (line, row) in &t.rows {
        let id = id_of(file, *line, &row[0], &mut seen)?;
        let mut mk = [0.0; 6];
        for i in 0..6 {
            mk[i] = number(file, *line, MK[i], &row[i + 1])?;
        }
        out.push(PoseRow { id, mk });
    }
    if out.is_empty() {
        return Err(CalibError::Csv {
            file: file.to_string(),
            line: 1,
            msg: "no pose rows after the header".into(),
        });
    }
    Ok(out)
}

/// Reads a pose file.
pub fn read_poses(path: &std::path::Path) -> Result<Vec<PoseRow>, CalibError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| CalibError::Io {
        file: name.clone(),
        source,
    })?;
    parse_poses(&text, &name)
}

/// A pose file's text.
pub fn poses_csv(rows: &[PoseRow]) -> String {
    let mut s = String::from("id,mk1,mk2,mk3,mk4,mk5,mk6\n");
    for r in rows {
        let _ = write!(s, "{}", r.id);
        for x in r.mk {
            let _ = write!(s, ",{x}");
        }
        s.push('\n');
    }
    s
}

/// A measurement file's text; with orientations when every row has one.
pub fn measurements_csv(rows: &[Measurement]) -> String {
    let full = rows.iter().all(|m| m.r.is_some());
    let mut s = String::from("id,mk1,mk2,mk3,mk4,mk5,mk6,x,y,z");
    s.push_str(if full { ",o,a,t\n" } else { "\n" });
    for m in rows {
        let _ = write!(s, "{}", m.id);
        for x in m.mk {
            let _ = write!(s, ",{x}");
        }
        let _ = write!(s, ",{},{},{}", m.p.x, m.p.y, m.p.z);
        if let (true, Some(r)) = (full, m.r) {
            let o = crate::model::oat_deg_of(&r);
            let _ = write!(s, ",{},{},{}", o[0], o[1], o[2]);
        }
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    const H: &str = "id,mk1,mk2,mk3,mk4,mk5,mk6,x,y,z\n";

    fn msg(text: &str) -> String {
        parse_measurements(text, "m.csv").unwrap_err().to_string()
    }

    #[test]
    fn reads_positions_and_full_poses_and_round_trips() {
        let m = parse_measurements(
            &format!("{H}a, 1,2,3,4,5,6, 100.5,-2,3e2\n\nb,0,0,0,0,0,0,1,2,3\n"),
            "m.csv",
        )
        .unwrap();
        assert_eq!(m.len(), 2);
        assert_eq!((m[0].id.as_str(), m[0].line, m[1].line), ("a", 2, 4));
        assert_eq!(m[0].p, Vector3::new(100.5, -2.0, 300.0));
        assert!(m[0].r.is_none());
        let back = parse_measurements(&measurements_csv(&m), "x").unwrap();
        assert_eq!((back[0].clone(), back[1].p), (m[0].clone(), m[1].p));
        let f = parse_measurements(
            "id,mk1,mk2,mk3,mk4,mk5,mk6,x,y,z,o,a,t\np,1,2,3,4,5,6,7,8,9,10,20,30\n",
            "f.csv",
        )
        .unwrap();
        let back = parse_measurements(&measurements_csv(&f), "x").unwrap();
        assert!((back[0].r.unwrap() - f[0].r.unwrap()).norm() < 1e-14);
    }

    #[test]
    fn bad_files_name_file_line_and_what() {
        assert_eq!(
            msg(&format!("{H}a,1,2,3,4,5,6,7,8,NaN\n")),
            "m.csv:2: column z: not a finite number: `NaN`"
        );
        assert_eq!(
            msg(&format!(
                "{H}a,1,2,3,4,5,6,7,8,9\nb,1,2,3,4,5,6,7,8,9\na,1,2,3,4,5,6,7,8,9\n"
            )),
            "m.csv:4: duplicate id `a` (first on line 2)"
        );
        assert_eq!(
            msg("id,mk1,mk2,mk3,mk4,mk5,mk6,x,y\na,1,2,3,4,5,6,7,8\n"),
            "m.csv:1: header: expected `id,mk1,mk2,mk3,mk4,mk5,mk6,x,y,z` or \
             `id,mk1,mk2,mk3,mk4,mk5,mk6,x,y,z,o,a,t`; missing column(s) z"
        );
        assert_eq!(
            msg(&format!("{H}a,1,2,3,4,5,6,7,8\n")),
            "m.csv:2: expected 10 fields, got 9"
        );
        assert_eq!(
            msg(&format!("{H}a b,1,2,3,4,5,6,7,8,9\n")),
            "m.csv:2: column id: not an id token: `a b`"
        );
        assert_eq!(msg(H), "m.csv:1: no measurement rows after the header");
        assert_eq!(msg(""), "m.csv:1: empty file, no header line");
        assert_eq!(
            msg("id,mk1,mk2,mk3,mk4,mk5,mk6,x,y,z,w\n"),
            "m.csv:1: header: expected `id,mk1,mk2,mk3,mk4,mk5,mk6,x,y,z` or \
             `id,mk1,mk2,mk3,mk4,mk5,mk6,x,y,z,o,a,t`; missing column(s) o, a, t; unknown column(s) w"
        );
    }

    #[test]
    fn pose_files() {
        let rows = vec![PoseRow {
            id: "c1".into(),
            mk: [1.0, -2.5, 3.0, 0.0, 45.0, 1e-3],
        }];
        assert_eq!(parse_poses(&poses_csv(&rows), "p").unwrap(), rows);
        let e = parse_poses("id,mk1,mk2\n", "p.csv")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with(
                "p.csv:1: header: expected the columns `id,mk1,mk2,mk3,mk4,mk5,mk6` first"
            ),
            "{e}"
        );
    }
}
