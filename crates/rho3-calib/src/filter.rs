//! `rho3 calibrate compensate`: point files and motion programs with every Cartesian target
//! compensated ([`crate::compensate`]), everything else as it was.
//!
//! - A point file is what `rho3 rtran` reads, `id,kin,rk1..rk6,mk1..mk6`: the targets `rk`
//!   are replaced, the ids, `kin`, the old axes `mk` and the order of the rows stay; RTRAN
//!   of a row solves from its own old axes, as `rho3 rtran` will.
//! - A motion program (TOML) is edited in place with `toml_edit`: the `pose` of a PTP, the `to`
//!   of a LIN or CIRC and the `via` of a CIRC get new numbers, every comment, key and the
//!   layout stay, a PTP's `axes_deg` and the `[start]` axes stay as they are. The targets are
//!   solved in program order, each from the axes of the one before (as the planner does); a
//!   CIRC's via point, which has no orientation, is compensated with the orientation halfway
//!   between the move's start and end and only its position written.
//!
//! A target that cannot be compensated refuses the whole file, naming the target.

use std::fmt::Write as _;

use toml_edit::{Array, DocumentMut, Item, Value};

use crate::compensate::{halfway_oat, Compensated, Compensator};
use crate::error::CalibError;
use crate::fit::Stats;

/// What a compensation did, for the summary.
#[derive(Clone, Debug, PartialEq)]
pub struct FilterStats {
    /// Targets compensated.
    pub targets: usize,
    /// Position errors against the complete model, uncompensated (mm).
    pub before: Stats,
    /// The same, compensated (mm).
    pub after: Stats,
    /// Largest orientation error, uncompensated (deg).
    pub before_deg_max: f64,
    /// Largest orientation error, compensated (deg).
    pub after_deg_max: f64,
    /// Iterations at most.
    pub iterations_max: usize,
    /// Orientations compensated too (a full-pose model).
    pub orientation: bool,
}

impl FilterStats {
    fn of(c: &[Compensated], orientation: bool) -> FilterStats {
        FilterStats {
            orientation,
            targets: c.len(),
            before: Stats::of(c.iter().map(|x| x.before_mm).collect()),
            after: Stats::of(c.iter().map(|x| x.after_mm).collect()),
            before_deg_max: c.iter().map(|x| x.before_deg).fold(0.0, f64::max),
            after_deg_max: c.iter().map(|x| x.after_deg).fold(0.0, f64::max),
            iterations_max: c.iter().map(|x| x.iterations).max().unwrap_or(0),
        }
    }

    /// The summary `rho3 calibrate compensate` prints: `input` → `output`.
    pub fn summary(&self, input: &str, output: &str) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "rho3 calibrate compensate: {} targets of {input} -> {output}, {} iterations at most",
            self.targets, self.iterations_max
        );
        let _ = writeln!(
            s,
            "against the complete model     RMS (mm)     max (mm)   max (deg)"
        );
        let _ = writeln!(
            s,
            "uncompensated               {:>11.4} {:>12.4} {:>11.5}",
            self.before.rms, self.before.max, self.before_deg_max
        );
        let _ = writeln!(
            s,
            "compensated                 {:>11.6} {:>12.6} {:>11.7}",
            self.after.rms, self.after.max, self.after_deg_max
        );
        if !self.orientation {
            let _ = writeln!(
                s,
                "(positions corrected; O, A, T kept: the complete model was fitted to positions)"
            );
        }
        s
    }
}

/// A refused target: its id (or move), and why.
fn refuse(file: &str, line: usize, id: &str, reason: String) -> CalibError {
    CalibError::Target {
        file: file.to_string(),
        line,
        id: id.to_string(),
        reason,
    }
}

/// The point file `text` (named `file`) with its targets compensated.
pub fn points(
    text: &str,
    file: &str,
    c: &mut Compensator,
) -> Result<(String, FilterStats), CalibError> {
    let mut r = rho3_io::CsvReader::new(
        file,
        Box::new(std::io::Cursor::new(text.as_bytes().to_vec())),
    )?;
    if rho3_io::points::point_header_axes(&r.header, "rk", "mk") != Some(6) {
        return Err(r
            .header_error("`id,kin,rk1,...,rk6,mk1,...,mk6` (6 axes)".into())
            .into());
    }
    let mut out = r.header.join(",");
    out.push('\n');
    let mut done = Vec::new();
    while let Some(pos) = r.next_row()? {
        let id = r.id_at(0)?.to_string();
        r.i64_at(1)?;
        let mut rk = [0.0; 6];
        let mut mk = [0.0; 6];
        for i in 0..6 {
            rk[i] = r.finite_at(2 + i)?;
            mk[i] = r.finite_at(8 + i)?;
        }
        let x = c
            .compensate(&rk, &mk)
            .map_err(|e| refuse(file, pos.line, &id, e))?;
        // The targets replaced; kin and the old axes as the file wrote them.
        let _ = write!(out, "{id},{}", r.field(1));
        for v in &x.rk {
            out.push(',');
            rho3_io::number::write_f64(&mut out, *v);
        }
        for i in 0..6 {
            out.push(',');
            out.push_str(r.field(8 + i));
        }
        out.push('\n');
        done.push(x);
    }
    if done.is_empty() {
        return Err(rho3_io::CsvError::NoRows {
            file: file.to_string(),
            line: r.header_line(),
            what: "point",
        }
        .into());
    }
    Ok((out, FilterStats::of(&done, c.orientation())))
}

/// An array of finite numbers with its layout kept, the numbers replaced.
fn set_numbers(item: &mut Item, xs: &[f64]) {
    if let Some(Value::Array(old)) = item.as_value() {
        let mut a: Array = xs.iter().copied().collect();
        for (new, o) in a.iter_mut().zip(old.iter()) {
            *new.decor_mut() = o.decor().clone();
        }
        a.set_trailing(old.trailing().clone());
        a.set_trailing_comma(old.trailing_comma());
        let mut v = Value::Array(a);
        *v.decor_mut() = old.decor().clone();
        *item = Item::Value(v);
    }
}

/// `[a, b, …]` of an array item.
fn numbers(item: Option<&Item>) -> Option<Vec<f64>> {
    item?
        .as_array()?
        .iter()
        .map(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)))
        .collect()
}

/// Rounds to 1e-9 mm or deg, so that the program stays readable (far below [`crate::compensate::TOL_MM`]).
fn tidy(x: f64) -> f64 {
    let r = (x * 1e9).round() / 1e9;
    if r == 0.0 {
        0.0
    } else {
        r
    }
}

/// The first of a program's errors.
fn first(e: Vec<rho3_md::MdError>, file: &str) -> CalibError {
    e.into_iter()
        .next()
        .map(CalibError::Md)
        .unwrap_or_else(|| CalibError::Toml {
            file: file.to_string(),
            msg: "invalid program".into(),
        })
}

/// The motion program `text` (named `file`) with its Cartesian targets compensated.
pub fn program(
    text: &str,
    file: &str,
    c: &mut Compensator,
) -> Result<(String, FilterStats), CalibError> {
    // The program must be valid as it is: the motion crate's own messages.
    let prog = rho3_motion::program::parse_program(text, file).map_err(|e| first(e, file))?;
    let mut doc: DocumentMut =
        text.parse()
            .map_err(|e: toml_edit::TomlError| CalibError::Toml {
                file: file.to_string(),
                msg: e.to_string().trim_end().replace('\n', " "),
            })?;
    let mut axes = prog.start;
    let mut pose = c.vtran(&axes, [0.0; 3])?;
    let mut done = Vec::new();
    let moves = doc.get_mut("move").and_then(Item::as_array_of_tables_mut);
    let Some(moves) = moves else {
        return Ok((doc.to_string(), FilterStats::of(&done, c.orientation())));
    };
    let eps_ca = c.eps_ca();
    for (k, (t, mv)) in moves.iter_mut().zip(&prog.moves).enumerate() {
        let who = format!("move[{}] ({})", k + 1, mv.name);
        let line = mv.loc.line;
        let kind = t.get("type").and_then(Item::as_str).unwrap_or("");
        let mut solve = |target: [f64; 6], axes: &[f64; 6]| {
            c.compensate(&target, axes)
                .map_err(|e| refuse(file, line, &who, e))
        };
        match kind {
            "ptp" if t.contains_key("axes_deg") => {
                let a = numbers(t.get("axes_deg")).unwrap_or_default();
                axes = core::array::from_fn(|i| a.get(i).copied().unwrap_or(0.0));
                pose = c.vtran(&axes, [pose[3], pose[4], pose[5]])?;
            }
            "ptp" | "lin" | "circ" => {
                let key = if kind == "ptp" { "pose" } else { "to" };
                let to = numbers(t.get(key)).unwrap_or_default();
                let to: [f64; 6] = core::array::from_fn(|i| to.get(i).copied().unwrap_or(0.0));
                if kind == "circ" {
                    let via = numbers(t.get("via")).unwrap_or_default();
                    let o = halfway_oat([pose[3], pose[4], pose[5]], [to[3], to[4], to[5]], eps_ca);
                    let target = [via[0], via[1], via[2], o[0], o[1], o[2]];
                    let x = solve(target, &axes)?;
                    set_numbers(
                        &mut t["via"],
                        &x.rk[..3].iter().map(|v| tidy(*v)).collect::<Vec<_>>(),
                    );
                    done.push(x);
                    axes = x.mk;
                }
                let x = solve(to, &axes)?;
                set_numbers(
                    &mut t[key],
                    &x.rk.iter().map(|v| tidy(*v)).collect::<Vec<_>>(),
                );
                done.push(x);
                axes = x.mk;
                pose = to;
            }
            _ => {}
        }
    }
    let out = doc.to_string();
    rho3_motion::program::parse_program(&out, file).map_err(|e| CalibError::Toml {
        file: file.to_string(),
        msg: format!(
            "the compensated program would be invalid: {}",
            first(e, file)
        ),
    })?;
    Ok((out, FilterStats::of(&done, c.orientation())))
}
