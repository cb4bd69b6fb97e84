//! Measurement and pose files (CSV, read through `rho3-io`, the workspace's one CSV layer).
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
//! Every error names the file, the line and the data row: a missing or unknown column, a row
//! with the wrong number of fields, a field that is not a finite number, a bad or duplicate id.

use std::collections::HashMap;
use std::fmt::Write as _;

use nalgebra::{Matrix3, Vector3};

use rho3_io::{CsvError, CsvReader};

use crate::chain::rot_oat_deg;
use crate::error::CalibError;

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

pub use rho3_io::points::is_id_token;

/// Reads every row of `text` with `each`, checking ids (tokens, unique); `what` names the
/// rows when there are none.
fn read_rows(
    text: &str,
    file: &str,
    check_header: impl FnOnce(&CsvReader) -> Result<(), CsvError>,
    what: &'static str,
    mut each: impl FnMut(&CsvReader, String, usize) -> Result<(), CsvError>,
) -> Result<usize, CsvError> {
    let mut r = CsvReader::new(
        file,
        Box::new(std::io::Cursor::new(text.as_bytes().to_vec())),
    )?;
    if r.header.iter().all(String::is_empty) {
        return Err(CsvError::Empty {
            file: file.to_string(),
        });
    }
    check_header(&r)?;
    let mut seen: HashMap<String, usize> = HashMap::new();
    let mut rows = 0;
    while let Some(pos) = r.next_row()? {
        let id = r.id_at(0)?.to_string();
        if let Some(&first) = seen.get(&id) {
            return Err(r.duplicate_id(&id, Some(first)));
        }
        seen.insert(id.clone(), pos.line);
        each(&r, id, pos.line)?;
        rows += 1;
    }
    if rows == 0 {
        return Err(CsvError::NoRows {
            file: file.to_string(),
            line: r.header_line(),
            what,
        });
    }
    Ok(rows)
}

/// Parses a measurement file's text; `file` names it in messages.
pub fn parse_measurements(text: &str, file: &str) -> Result<Vec<Measurement>, CalibError> {
    let pos: Vec<&str> = ["id"]
        .into_iter()
        .chain(MK)
        .chain(["x", "y", "z"])
        .collect();
    let full: Vec<&str> = pos.iter().copied().chain(["o", "a", "t"]).collect();
    let mut is_full = false;
    let mut out = Vec::new();
    read_rows(
        text,
        file,
        |r| {
            let h: Vec<&str> = r.header.iter().map(String::as_str).collect();
            if h == full {
                is_full = true;
                return Ok(());
            }
            if h == pos {
                return Ok(());
            }
            let want = if h.len() > pos.len() { &full } else { &pos };
            Err(CsvError::HeaderColumns {
                file: file.to_string(),
                line: r.header_line(),
                expected: format!("`{}` or `{}`", pos.join(","), full.join(",")),
                missing: want
                    .iter()
                    .filter(|c| !h.contains(c))
                    .map(|c| c.to_string())
                    .collect(),
                unknown: h
                    .iter()
                    .filter(|c| !full.contains(c))
                    .map(|c| c.to_string())
                    .collect(),
            })
        },
        "measurement",
        |r, id, line| {
            let mut v = [0.0; 12];
            for (i, x) in v.iter_mut().enumerate().take(r.header.len() - 1) {
                *x = r.finite_at(i + 1)?;
            }
            out.push(Measurement {
                id,
                line,
                mk: [v[0], v[1], v[2], v[3], v[4], v[5]],
                p: Vector3::new(v[6], v[7], v[8]),
                r: (r.header.len() == full.len()).then(|| rot_oat_deg([v[9], v[10], v[11]])),
            });
            Ok(())
        },
    )?;
    Ok(out)
}

fn read_text(path: &std::path::Path) -> Result<(String, String), CalibError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| CalibError::Io {
        file: name.clone(),
        source,
    })?;
    Ok((text, name))
}

/// Reads a measurement file.
pub fn read_measurements(path: &std::path::Path) -> Result<Vec<Measurement>, CalibError> {
    let (text, name) = read_text(path)?;
    parse_measurements(&text, &name)
}

/// Parses a pose file's text: the columns `id,mk1..mk6` first, others ignored.
pub fn parse_poses(text: &str, file: &str) -> Result<Vec<PoseRow>, CalibError> {
    let want: Vec<&str> = ["id"].into_iter().chain(MK).collect();
    let mut out = Vec::new();
    read_rows(
        text,
        file,
        |r| {
            if r.header.len() < 7 || r.header[..7] != want[..] {
                return Err(r.header_error(format!("the columns `{}` first", want.join(","))));
            }
            Ok(())
        },
        "pose",
        |r, id, _| {
            let mut mk = [0.0; 6];
            for (i, x) in mk.iter_mut().enumerate() {
                *x = r.finite_at(i + 1)?;
            }
            out.push(PoseRow { id, mk });
            Ok(())
        },
    )?;
    Ok(out)
}

/// Reads a pose file.
pub fn read_poses(path: &std::path::Path) -> Result<Vec<PoseRow>, CalibError> {
    let (text, name) = read_text(path)?;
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
            let o = crate::chain::oat_deg_of(&r);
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
            "m.csv:2: row 1: column z: not a finite number: `NaN`"
        );
        assert_eq!(
            msg(&format!(
                "{H}a,1,2,3,4,5,6,7,8,9\nb,1,2,3,4,5,6,7,8,9\na,1,2,3,4,5,6,7,8,9\n"
            )),
            "m.csv:4: row 3: duplicate id `a` (first on line 2)"
        );
        assert_eq!(
            msg("id,mk1,mk2,mk3,mk4,mk5,mk6,x,y\na,1,2,3,4,5,6,7,8\n"),
            "m.csv:1: header: expected `id,mk1,mk2,mk3,mk4,mk5,mk6,x,y,z` or \
             `id,mk1,mk2,mk3,mk4,mk5,mk6,x,y,z,o,a,t`; missing column(s) z"
        );
        assert_eq!(
            msg(&format!("{H}a,1,2,3,4,5,6,7,8\n")),
            "m.csv:2: row 1: expected 10 fields, got 9"
        );
        assert_eq!(
            msg(&format!("{H}a b,1,2,3,4,5,6,7,8,9\n")),
            "m.csv:2: row 1: column id: not an id token [A-Za-z0-9_.+-]+: `a b`"
        );
        assert_eq!(msg(H), "m.csv:1: no measurement rows after the header");
        assert_eq!(msg(""), "m.csv: empty file, no header line");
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
                "p.csv:1: header: expected the columns `id,mk1,mk2,mk3,mk4,mk5,mk6` first, got `id,mk1,mk2`"
            ),
            "{e}"
        );
    }
}
