//! A numeric diff made for the point files of this project (`rho3 diff A.csv B.csv`).
//!
//! - Rows are matched by `id` when both files have an `id` column, else by row number. Files
//!   in the same order are compared in constant memory; rows out of order wait in a map
//!   until their partner comes. Ids missing on either side are differences.
//! - Columns are matched by name. Kinds: `kin`, `trans_err` (and `--code`) are code columns
//!   compared exactly; `iter` is compared exactly but is informational unless
//!   `--strict-iter`; `rk4`, `rk5`, `rk6` (and `--angle`) are angles compared modulo 360°;
//!   every other column is a number.
//! - A number passes when `|a − b| ≤ abs` or `|a − b| / max(|a|, |b|) ≤ rel` (either, as
//!   numdiff; `--strict`: both). With no tolerance given: abs 1e-9. `--col NAME=abs:T` and
//!   `--col NAME=rel:T` set a column's own tolerance. NaN equals NaN, and infinities of the
//!   same sign are equal.

use std::collections::{HashMap, HashSet};
use std::fmt::Write as _;
use std::path::PathBuf;

use crate::number::{dev_str, f64_str, parse_f64, parse_i64};
use crate::{CsvError, CsvReader, RowPos};

/// Options of `rho3 diff`.
#[derive(Clone, Debug, Default)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct DiffOpts {
    /// File A (e.g. the Rust output).
    #[cfg_attr(feature = "clap", arg(value_name = "A.csv"))]
    pub a: PathBuf,
    /// File B (e.g. the Pascal golden output).
    #[cfg_attr(feature = "clap", arg(value_name = "B.csv"))]
    pub b: PathBuf,
    /// Absolute tolerance for number and angle columns.
    #[cfg_attr(
        feature = "clap",
        arg(long, value_name = "TOL", allow_negative_numbers = true)
    )]
    pub abs: Option<f64>,
    /// Relative tolerance, |a-b| / max(|a|,|b|).
    #[cfg_attr(
        feature = "clap",
        arg(long, value_name = "TOL", allow_negative_numbers = true)
    )]
    pub rel: Option<f64>,
    /// A field passes only if both the abs and the rel test pass.
    #[cfg_attr(feature = "clap", arg(long))]
    pub strict: bool,
    /// A column's own tolerance, NAME=abs:TOL or NAME=rel:TOL (repeatable).
    #[cfg_attr(feature = "clap", arg(long = "col", value_name = "NAME=KIND:TOL"))]
    pub cols: Vec<String>,
    /// More angle columns, compared modulo 360 (rk4,rk5,rk6 are by default).
    #[cfg_attr(
        feature = "clap",
        arg(long = "angle", value_name = "NAME,...", value_delimiter = ',')
    )]
    pub angles: Vec<String>,
    /// More code columns, compared exactly (kin,trans_err are by default).
    #[cfg_attr(
        feature = "clap",
        arg(long = "code", value_name = "NAME,...", value_delimiter = ',')
    )]
    pub codes: Vec<String>,
    /// Columns left out of the comparison.
    #[cfg_attr(
        feature = "clap",
        arg(long, value_name = "NAME,...", value_delimiter = ',')
    )]
    pub ignore: Vec<String>,
    /// Differing rows shown side by side.
    #[cfg_attr(feature = "clap", arg(long, value_name = "N", default_value_t = 10))]
    pub show: usize,
    /// Count iter differences in the verdict.
    #[cfg_attr(feature = "clap", arg(long))]
    pub strict_iter: bool,
}

/// How a column is compared.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Number,
    Angle,
    Code,
    Iter,
}

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Kind::Number => "number",
            Kind::Angle => "angle",
            Kind::Code => "code",
            Kind::Iter => "iter",
        }
    }
}

/// A tolerance: either test passes, or both with `strict`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Tol {
    abs: Option<f64>,
    rel: Option<f64>,
    strict: bool,
}

impl Tol {
    fn passes(&self, abs_dev: f64, rel_dev: f64) -> bool {
        let a = self.abs.map(|t| abs_dev <= t);
        let r = self.rel.map(|t| rel_dev <= t);
        match (a, r) {
            (Some(a), Some(r)) if self.strict => a && r,
            (Some(a), Some(r)) => a || r,
            (Some(a), None) => a,
            (None, Some(r)) => r,
            (None, None) => abs_dev == 0.0,
        }
    }

    fn describe(&self) -> String {
        let a = self.abs.map(|t| format!("abs {t:e}"));
        let r = self.rel.map(|t| format!("rel {t:e}"));
        match (a, r) {
            (Some(a), Some(r)) => format!("{a} {} {r}", if self.strict { "and" } else { "or" }),
            (Some(x), None) | (None, Some(x)) => x,
            (None, None) => "exact".into(),
        }
    }
}

/// A parsed field.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Val {
    Int(i64),
    Num(f64),
}

impl Val {
    fn f(self) -> f64 {
        match self {
            Val::Int(i) => i as f64,
            Val::Num(x) => x,
        }
    }
    fn show(self) -> String {
        match self {
            Val::Int(i) => i.to_string(),
            Val::Num(x) => f64_str(x),
        }
    }
}

/// Absolute and relative deviation of two numbers; `(0, 0)` when they count as the same.
fn deviation(a: f64, b: f64, angle: bool) -> (f64, f64) {
    if a.is_nan() || b.is_nan() {
        return if a.is_nan() && b.is_nan() {
            (0.0, 0.0)
        } else {
            (f64::INFINITY, f64::INFINITY)
        };
    }
    if a.is_infinite() || b.is_infinite() {
        return if a == b {
            (0.0, 0.0)
        } else {
            (f64::INFINITY, f64::INFINITY)
        };
    }
    let mut d = (a - b).abs();
    if angle {
        d = d.rem_euclid(360.0);
        if d > 180.0 {
            d = 360.0 - d;
        }
    }
    let m = a.abs().max(b.abs());
    let rel = if d == 0.0 {
        0.0
    } else if m == 0.0 {
        f64::INFINITY
    } else {
        d / m
    };
    (d, rel)
}

/// One compared column.
#[derive(Debug)]
struct Col {
    name: String,
    ia: usize,
    ib: usize,
    kind: Kind,
    tol: Tol,
    /// Counts for the verdict.
    verdict: bool,
    differing: u64,
    max_abs: f64,
    max_abs_at: String,
    max_rel: f64,
    max_rel_at: String,
}

/// One row kept for the report.
#[derive(Debug)]
struct Shown {
    key: String,
    pa: RowPos,
    pb: RowPos,
    fields: Vec<(usize, Val, Val, f64, f64)>,
}

/// A row waiting for its partner.
struct Pending {
    pos: RowPos,
    vals: Vec<Val>,
}

/// Why a diff could not be made (the command line exits 2).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DiffError {
    /// A file is unreadable or malformed, or has an id twice.
    #[error(transparent)]
    Csv(#[from] CsvError),
    /// A `--col` option that is not `NAME=abs:TOL` or `NAME=rel:TOL`.
    #[error("--col {0}: expected NAME=abs:TOL or NAME=rel:TOL")]
    ColSpec(String),
    /// A tolerance that is not a finite number >= 0 (`--abs -1`).
    #[error("{option} {value}: the tolerance must be a finite number >= 0")]
    Tolerance {
        /// The option (`--abs`, `--rel`, `--col NAME=abs:TOL`).
        option: String,
        /// The value given.
        value: String,
    },
    /// A column named in an option that neither file has.
    #[error("no column `{column}` in {a} or {b}")]
    NoColumn {
        /// The column.
        column: String,
        /// File A.
        a: String,
        /// File B.
        b: String,
    },
}

fn parse_col_tol(spec: &str) -> Result<(String, &'static str, f64), DiffError> {
    let bad = || DiffError::ColSpec(spec.to_string());
    let (name, rest) = spec.split_once('=').ok_or_else(bad)?;
    let (kind, tol) = rest.split_once(':').ok_or_else(bad)?;
    let kind = match kind.trim() {
        "abs" => "abs",
        "rel" => "rel",
        _ => return Err(bad()),
    };
    let tol = parse_f64(tol)
        .filter(|t| t.is_finite() && *t >= 0.0)
        .ok_or_else(|| DiffError::Tolerance {
            option: "--col".into(),
            value: spec.to_string(),
        })?;
    Ok((name.trim().to_string(), kind, tol))
}

struct Diff {
    cols: Vec<Col>,
    compared: u64,
    differing: u64,
    iter_differing: u64,
    shown: Vec<Shown>,
    show: usize,
}

impl Diff {
    fn compare(&mut self, key: &str, pa: RowPos, a: &[Val], pb: RowPos, b: &[Val]) {
        self.compared += 1;
        let mut row_differs = false;
        let mut iter_differs = false;
        let mut fields = Vec::new();
        for (ci, c) in self.cols.iter_mut().enumerate() {
            let (va, vb) = (a[ci], b[ci]);
            let (abs, rel) = match (va, vb) {
                // Integers compared as integers: exact beyond 2^53.
                (Val::Int(x), Val::Int(y)) if matches!(c.kind, Kind::Code | Kind::Iter) => {
                    let d = x.abs_diff(y) as f64;
                    let m = x.unsigned_abs().max(y.unsigned_abs()) as f64;
                    (d, if d == 0.0 { 0.0 } else { d / m })
                }
                _ => deviation(va.f(), vb.f(), c.kind == Kind::Angle),
            };
            if abs > c.max_abs || (abs.is_nan() && !c.max_abs.is_nan()) {
                c.max_abs = abs;
                c.max_abs_at = key.to_string();
            }
            if rel > c.max_rel {
                c.max_rel = rel;
                c.max_rel_at = key.to_string();
            }
            if !c.tol.passes(abs, rel) {
                c.differing += 1;
                if c.verdict {
                    row_differs = true;
                } else {
                    iter_differs = true;
                }
                fields.push((ci, va, vb, abs, rel));
            }
        }
        if row_differs {
            self.differing += 1;
            if self.shown.len() < self.show {
                self.shown.push(Shown {
                    key: key.to_string(),
                    pa,
                    pb,
                    fields,
                });
            }
        }
        self.iter_differing += u64::from(iter_differs);
    }
}

fn read_vals(r: &CsvReader, idx: &[(usize, Kind)]) -> Result<Vec<Val>, CsvError> {
    idx.iter()
        .map(|&(i, k)| match k {
            Kind::Code | Kind::Iter => match parse_i64(r.field(i)) {
                Some(v) => Ok(Val::Int(v)),
                None => r.f64_at(i).map(Val::Num),
            },
            Kind::Number | Kind::Angle => r.f64_at(i).map(Val::Num),
        })
        .collect()
}

/// Runs the diff; `Ok(report, equal)`.
pub fn run(o: &DiffOpts) -> Result<(String, bool), DiffError> {
    let (mut ra, _) = CsvReader::open(Some(&o.a))?;
    let (mut rb, _) = CsvReader::open(Some(&o.b))?;
    let (na, nb) = (ra.name().to_string(), rb.name().to_string());

    let mut per_col: HashMap<String, Tol> = HashMap::new();
    for spec in &o.cols {
        let (name, kind, tol) = parse_col_tol(spec)?;
        let t = per_col.entry(name).or_insert(Tol {
            abs: None,
            rel: None,
            strict: o.strict,
        });
        match kind {
            "abs" => t.abs = Some(tol),
            _ => t.rel = Some(tol),
        }
    }
    for (what, v) in [("--abs", o.abs), ("--rel", o.rel)] {
        if let Some(t) = v {
            if !(t.is_finite() && t >= 0.0) {
                return Err(DiffError::Tolerance {
                    option: what.into(),
                    value: t.to_string(),
                });
            }
        }
    }
    let global = match (o.abs, o.rel) {
        (None, None) => Tol {
            abs: Some(1e-9),
            rel: None,
            strict: o.strict,
        },
        (abs, rel) => Tol {
            abs,
            rel,
            strict: o.strict,
        },
    };
    let known = |n: &str| ra.header.iter().chain(rb.header.iter()).any(|h| h == n);
    for n in per_col
        .keys()
        .chain(o.angles.iter())
        .chain(o.codes.iter())
        .chain(o.ignore.iter())
    {
        if !known(n) {
            return Err(DiffError::NoColumn {
                column: n.clone(),
                a: na.clone(),
                b: nb.clone(),
            });
        }
    }

    let id_a = ra.header.iter().position(|h| h == "id");
    let id_b = rb.header.iter().position(|h| h == "id");
    let by_id = id_a.is_some() && id_b.is_some();
    let ignored = |n: &str| o.ignore.iter().any(|x| x == n) || (by_id && n == "id");

    let mut cols = Vec::new();
    let mut only_a = Vec::new();
    for (ia, name) in ra.header.iter().enumerate() {
        if ignored(name) {
            continue;
        }
        let Some(ib) = rb.header.iter().position(|h| h == name) else {
            only_a.push(name.clone());
            continue;
        };
        let default_kind = match name.as_str() {
            "kin" | "trans_err" => Kind::Code,
            "iter" => Kind::Iter,
            "rk4" | "rk5" | "rk6" => Kind::Angle,
            _ => Kind::Number,
        };
        let kind = if o.codes.contains(name) {
            Kind::Code
        } else if o.angles.contains(name) {
            Kind::Angle
        } else {
            default_kind
        };
        let (kind, tol, verdict) = match (per_col.get(name), kind) {
            (Some(t), Kind::Angle) => (Kind::Angle, *t, true),
            (Some(t), _) => (Kind::Number, *t, true),
            (None, Kind::Code) => (
                Kind::Code,
                Tol {
                    abs: None,
                    rel: None,
                    strict: false,
                },
                true,
            ),
            (None, Kind::Iter) => (
                Kind::Iter,
                Tol {
                    abs: None,
                    rel: None,
                    strict: false,
                },
                o.strict_iter,
            ),
            (None, k) => (k, global, true),
        };
        cols.push(Col {
            name: name.clone(),
            ia,
            ib,
            kind,
            tol,
            verdict,
            differing: 0,
            max_abs: 0.0,
            max_abs_at: String::new(),
            max_rel: 0.0,
            max_rel_at: String::new(),
        });
    }
    let only_b: Vec<String> = rb
        .header
        .iter()
        .filter(|h| !ignored(h) && !ra.header.contains(h))
        .cloned()
        .collect();
    let idx_a: Vec<(usize, Kind)> = cols.iter().map(|c| (c.ia, c.kind)).collect();
    let idx_b: Vec<(usize, Kind)> = cols.iter().map(|c| (c.ib, c.kind)).collect();

    let mut d = Diff {
        cols,
        compared: 0,
        differing: 0,
        iter_differing: 0,
        shown: Vec::new(),
        show: o.show,
    };
    let mut missing_a: Vec<(String, RowPos)> = Vec::new(); // only in A
    let mut missing_b: Vec<(String, RowPos)> = Vec::new(); // only in B

    if let (true, Some(ia), Some(ib)) = (by_id, id_a, id_b) {
        let mut pend_a: HashMap<String, Pending> = HashMap::new();
        let mut pend_b: HashMap<String, Pending> = HashMap::new();
        let mut seen_a: HashSet<String> = HashSet::new();
        let mut seen_b: HashSet<String> = HashSet::new();
        let (mut done_a, mut done_b) = (false, false);
        while !(done_a && done_b) {
            let row_a = if done_a { None } else { ra.next_row()? };
            done_a |= row_a.is_none();
            let row_b = if done_b { None } else { rb.next_row()? };
            done_b |= row_b.is_none();
            let ka = match row_a {
                Some(p) => {
                    let id = ra.id_at(ia)?.to_string();
                    if !seen_a.insert(id.clone()) {
                        return Err(dup(&na, p, &id));
                    }
                    Some((id, p, read_vals(&ra, &idx_a)?))
                }
                None => None,
            };
            let kb = match row_b {
                Some(p) => {
                    let id = rb.id_at(ib)?.to_string();
                    if !seen_b.insert(id.clone()) {
                        return Err(dup(&nb, p, &id));
                    }
                    Some((id, p, read_vals(&rb, &idx_b)?))
                }
                None => None,
            };
            match (ka, kb) {
                (Some((ida, pa, va)), Some((idb, pb, vb))) if ida == idb => {
                    d.compare(&ida, pa, &va, pb, &vb);
                }
                (ka, kb) => {
                    if let Some((id, pa, va)) = ka {
                        match pend_b.remove(&id) {
                            Some(p) => d.compare(&id, pa, &va, p.pos, &p.vals),
                            None => {
                                pend_a.insert(id, Pending { pos: pa, vals: va });
                            }
                        }
                    }
                    if let Some((id, pb, vb)) = kb {
                        match pend_a.remove(&id) {
                            Some(p) => d.compare(&id, p.pos, &p.vals, pb, &vb),
                            None => {
                                pend_b.insert(id, Pending { pos: pb, vals: vb });
                            }
                        }
                    }
                }
            }
        }
        missing_a = pend_a.into_iter().map(|(k, p)| (k, p.pos)).collect();
        missing_b = pend_b.into_iter().map(|(k, p)| (k, p.pos)).collect();
        missing_a.sort_by_key(|(_, p)| p.line);
        missing_b.sort_by_key(|(_, p)| p.line);
    } else {
        loop {
            let row_a = ra.next_row()?;
            let row_b = rb.next_row()?;
            match (row_a, row_b) {
                (Some(pa), Some(pb)) => {
                    let (va, vb) = (read_vals(&ra, &idx_a)?, read_vals(&rb, &idx_b)?);
                    d.compare(&format!("row {}", pa.row), pa, &va, pb, &vb);
                }
                (Some(pa), None) => {
                    missing_a.push((format!("row {}", pa.row), pa));
                    while let Some(p) = ra.next_row()? {
                        missing_a.push((format!("row {}", p.row), p));
                    }
                    break;
                }
                (None, Some(pb)) => {
                    missing_b.push((format!("row {}", pb.row), pb));
                    while let Some(p) = rb.next_row()? {
                        missing_b.push((format!("row {}", p.row), p));
                    }
                    break;
                }
                (None, None) => break,
            }
        }
    }

    let equal = d.differing == 0
        && missing_a.is_empty()
        && missing_b.is_empty()
        && only_a.is_empty()
        && only_b.is_empty();
    let report = render(
        &d, &na, &nb, by_id, &only_a, &only_b, &missing_a, &missing_b, o, equal,
    );
    Ok((report, equal))
}

fn dup(file: &str, p: RowPos, id: &str) -> DiffError {
    DiffError::Csv(CsvError::DuplicateId {
        file: file.to_string(),
        line: p.line,
        row: p.row,
        id: id.to_string(),
        first_line: None,
    })
}

#[allow(clippy::too_many_arguments)]
fn render(
    d: &Diff,
    na: &str,
    nb: &str,
    by_id: bool,
    only_a: &[String],
    only_b: &[String],
    missing_a: &[(String, RowPos)],
    missing_b: &[(String, RowPos)],
    o: &DiffOpts,
    equal: bool,
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "rho3 diff: A = {na}, B = {nb}, rows matched by {}",
        if by_id { "id" } else { "row number" }
    );
    let _ = writeln!(
        s,
        "rows: {} compared, {} differing, {} only in A, {} only in B",
        d.compared,
        d.differing,
        missing_a.len(),
        missing_b.len()
    );
    if !only_a.is_empty() {
        let _ = writeln!(s, "columns only in A: {}", only_a.join(", "));
    }
    if !only_b.is_empty() {
        let _ = writeln!(s, "columns only in B: {}", only_b.join(", "));
    }
    let w = d
        .cols
        .iter()
        .map(|c| c.name.len())
        .max()
        .unwrap_or(6)
        .max(6);
    let tw = d
        .cols
        .iter()
        .map(|c| c.tol.describe().len() + if c.verdict { 0 } else { 7 })
        .max()
        .unwrap_or(9)
        .max(9);
    let head = format!(
        "{:<w$}  {:<6}  {:<tw$}  {:>9}  {:>11}  {:<12}  {:>11}  at",
        "column", "kind", "tolerance", "differing", "max abs dev", "at", "max rel dev"
    );
    let _ = writeln!(s, "\n{head}");
    for c in &d.cols {
        let tol = if c.verdict {
            c.tol.describe()
        } else {
            format!("{} (info)", c.tol.describe())
        };
        let at = |x: f64, k: &str| {
            if x == 0.0 {
                "-".to_string()
            } else {
                k.to_string()
            }
        };
        let line = format!(
            "{:<w$}  {:<6}  {:<tw$}  {:>9}  {:>11}  {:<12}  {:>11}  {}",
            c.name,
            c.kind.name(),
            tol,
            c.differing,
            dev_str(c.max_abs),
            at(c.max_abs, &c.max_abs_at),
            dev_str(c.max_rel),
            at(c.max_rel, &c.max_rel_at),
        );
        let _ = writeln!(s, "{}", line.trim_end());
    }
    if d.iter_differing > 0 && !o.strict_iter {
        let _ = writeln!(
            s,
            "\niter differs in {} row(s): informational, not part of the verdict (--strict-iter makes it count)",
            d.iter_differing
        );
    }
    if !d.shown.is_empty() {
        let _ = writeln!(
            s,
            "\nfirst {} of {} differing rows (A | B):",
            d.shown.len(),
            d.differing
        );
        for r in &d.shown {
            let _ = writeln!(
                s,
                "  {}{} ({na}:{}, {nb}:{})",
                if by_id { "id " } else { "" },
                r.key,
                r.pa.line,
                r.pb.line
            );
            for &(ci, va, vb, abs, rel) in &r.fields {
                let c = &d.cols[ci];
                let _ = writeln!(
                    s,
                    "    {:<w$}  {:>24} | {:<24}  abs {}  rel {}{}",
                    c.name,
                    va.show(),
                    vb.show(),
                    dev_str(abs),
                    dev_str(rel),
                    if c.verdict { "" } else { "  (info)" }
                );
            }
        }
    }
    for (side, file, list) in [("A", na, missing_a), ("B", nb, missing_b)] {
        if list.is_empty() {
            continue;
        }
        let n = list.len().min(o.show.max(1));
        let _ = writeln!(
            s,
            "\nrows only in {side} ({file}): {}, first {n}:",
            list.len()
        );
        for (k, p) in &list[..n] {
            let _ = writeln!(
                s,
                "  {}{k} ({file}:{})",
                if by_id { "id " } else { "" },
                p.line
            );
        }
    }
    let _ = writeln!(
        s,
        "\n{}",
        if equal {
            "EQUAL within tolerance".to_string()
        } else {
            let mut why = Vec::new();
            if d.differing > 0 {
                why.push(format!("{} of {} rows differ", d.differing, d.compared));
            }
            if !missing_a.is_empty() || !missing_b.is_empty() {
                why.push(format!(
                    "{} row(s) unmatched",
                    missing_a.len() + missing_b.len()
                ));
            }
            if !only_a.is_empty() || !only_b.is_empty() {
                why.push("the columns differ".to_string());
            }
            format!("DIFFERENT: {}", why.join(", "))
        }
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deviations_angles_and_specials() {
        assert_eq!(deviation(1.0, 1.0, false), (0.0, 0.0));
        let (a, r) = deviation(179.9999999999, -180.0000000001, true);
        assert!(a < 1e-9 && r < 1e-12, "{a} {r}");
        assert!(deviation(179.9999999999, -180.0000000001, false).0 > 359.0);
        assert_eq!(deviation(350.0, -10.0, true).0, 0.0);
        assert_eq!(deviation(10.0, 370.0, false).0, 360.0);
        assert_eq!(deviation(f64::NAN, f64::NAN, false), (0.0, 0.0));
        assert_eq!(deviation(f64::NAN, 1.0, false).0, f64::INFINITY);
        assert_eq!(deviation(f64::INFINITY, f64::INFINITY, false), (0.0, 0.0));
        assert_eq!(
            deviation(f64::INFINITY, f64::NEG_INFINITY, true).0,
            f64::INFINITY
        );
        assert_eq!(deviation(0.0, 1e-20, false).1, 1.0);
    }

    #[test]
    fn tolerances_either_or_both() {
        let t = Tol {
            abs: Some(1e-9),
            rel: Some(1e-12),
            strict: false,
        };
        assert!(t.passes(1e-6, 1e-13) && t.passes(1e-10, 1.0) && !t.passes(1e-6, 1e-6));
        let s = Tol { strict: true, ..t };
        assert!(!s.passes(1e-6, 1e-13) && s.passes(1e-10, 1e-13));
        assert_eq!(t.describe(), "abs 1e-9 or rel 1e-12");
        assert_eq!(s.describe(), "abs 1e-9 and rel 1e-12");
        let exact = Tol {
            abs: None,
            rel: None,
            strict: false,
        };
        assert!(exact.passes(0.0, 0.0) && !exact.passes(1.0, 0.5));
    }

    #[test]
    fn column_tolerance_specs() {
        assert_eq!(
            parse_col_tol("rk1=abs:1e-9").unwrap(),
            ("rk1".into(), "abs", 1e-9)
        );
        assert_eq!(
            parse_col_tol("mk2=rel:1e-12").unwrap(),
            ("mk2".into(), "rel", 1e-12)
        );
        assert!(parse_col_tol("rk1").is_err());
        assert!(parse_col_tol("rk1=max:1").is_err());
        assert!(parse_col_tol("rk1=abs:-1").is_err());
        assert!(parse_col_tol("rk1=abs:nan").is_err());
    }
}
