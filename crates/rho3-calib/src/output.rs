//! What a calibration writes: the calibrated machine data (the nominal file edited with
//! `toml_edit`, so its comments, layout and every other key stay), the registration file,
//! the summary table and the Markdown report.

use std::fmt::Write as _;

use toml_edit::{Array, DocumentMut, Item, Table, Value};

use crate::chain::oat_deg_of;
use crate::chain::Pose;
use crate::error::CalibError;
use crate::fit::{FitResult, Stats};
use crate::model::{MdUpdate, Unit};
use crate::poses::Observability;

/// Decimals written for lengths (mm): 1 nm.
pub const DECIMALS_MM: i32 = 6;
/// Decimals written for angles (deg): 1e-7°, 2 nm at 1 m.
pub const DECIMALS_DEG: i32 = 7;
/// Decimals written for coupling factors.
pub const DECIMALS_ONE: i32 = 10;

fn round(x: f64, decimals: i32) -> f64 {
    let f = 10f64.powi(decimals);
    let r = (x * f).round() / f;
    if r == 0.0 {
        0.0
    } else {
        r
    }
}

/// Replaces the value of `item`, keeping its comments and spacing.
fn set(item: &mut Item, v: Value) {
    let mut v = v;
    if let Some(old) = item.as_value() {
        *v.decor_mut() = old.decor().clone();
    }
    *item = Item::Value(v);
}

fn array(xs: &[f64], decimals: i32) -> Value {
    let mut a: Array = xs.iter().map(|&x| round(x, decimals)).collect();
    a.fmt();
    Value::Array(a)
}

fn table<'d>(
    doc: &'d mut DocumentMut,
    name: &str,
    file: &str,
) -> Result<&'d mut Table, CalibError> {
    doc.get_mut(name)
        .and_then(Item::as_table_mut)
        .ok_or_else(|| CalibError::Toml {
            file: file.to_string(),
            msg: format!("no [{name}] table to update"),
        })
}

/// The nominal machine data `text` (file `file`) with the calibrated values of `u`: `[arm]`
/// l1..l7, `[zero] offset_deg` (the table added when missing), `[tool] xyz_mm`, the tool
/// orientation when estimated (as `oat_deg`, replacing a `zxz_deg`), `[coupling]` when
/// estimated. `header` lines are put on top as comments. The result is checked to be valid
/// machine data.
pub fn calibrated_toml(
    text: &str,
    file: &str,
    u: &MdUpdate,
    header: &[String],
) -> Result<String, CalibError> {
    let mut doc: DocumentMut =
        text.parse()
            .map_err(|e: toml_edit::TomlError| CalibError::Toml {
                file: file.to_string(),
                msg: e.to_string().trim_end().replace('\n', " "),
            })?;
    let arm = table(&mut doc, "arm", file)?;
    for i in 0..7 {
        let key = format!("l{}", i + 1);
        set(
            &mut arm[key.as_str()],
            Value::from(round(u.l[i], DECIMALS_MM)),
        );
    }
    if let Some(f) = u.f {
        let c = table(&mut doc, "coupling", file)?;
        for i in 0..4 {
            let key = format!("f{}", i + 1);
            set(&mut c[key.as_str()], Value::from(round(f[i], DECIMALS_ONE)));
        }
    }
    let tool = table(&mut doc, "tool", file)?;
    set(&mut tool["xyz_mm"], array(&u.tool_xyz, DECIMALS_MM));
    if let Some(o) = u.tool_oat {
        if tool.contains_key("zxz_deg") {
            tool.remove("zxz_deg");
        }
        set(&mut tool["oat_deg"], array(&o, DECIMALS_DEG));
    }
    match doc.get_mut("zero").and_then(Item::as_table_mut) {
        Some(z) => set(&mut z["offset_deg"], array(&u.z_deg, DECIMALS_DEG)),
        None => {
            let mut z = Table::new();
            z.decor_mut()
                .set_prefix("\n# axis zero offsets z1..z6 (deg): MK_i + z_i in place of MK_i\n");
            z["offset_deg"] = Item::Value(array(&u.z_deg, DECIMALS_DEG));
            doc.insert("zero", Item::Table(z));
        }
    }
    let mut out = String::new();
    for h in header {
        let _ = writeln!(out, "# {h}");
    }
    out.push_str(&doc.to_string());
    rho3_md::parse_str(&out, file).map_err(|e| CalibError::Toml {
        file: file.to_string(),
        msg: format!("the calibrated machine data would be invalid: {e}"),
    })?;
    Ok(out)
}

/// The registration file: the robot foot in the device frame as `xyz_mm` / `oat_deg`.
pub fn registration_toml(reg: &Pose, header: &[String]) -> String {
    let mut s = String::new();
    for h in header {
        let _ = writeln!(s, "# {h}");
    }
    let o = oat_deg_of(&reg.r);
    let p = reg.p;
    let mm = |x: f64| round(x, DECIMALS_MM);
    let deg = |x: f64| round(x, DECIMALS_DEG);
    let _ = writeln!(
        s,
        "# The robot foot frame in the measuring device frame: a point in the device frame is\n\
         # REG * (TCP of the calibrated machine data in the robot-foot frame), REG =\n\
         # Trans(xyz_mm) * Rz(O) * Ry(A) * Rx(T); [base] of the machine data is not involved."
    );
    let _ = writeln!(s, "xyz_mm = [{:?}, {:?}, {:?}]", mm(p.x), mm(p.y), mm(p.z));
    let _ = writeln!(
        s,
        "oat_deg = [{:?}, {:?}, {:?}]",
        deg(o[0]),
        deg(o[1]),
        deg(o[2])
    );
    s
}

/// One line of the before/after summary.
#[derive(Clone, Debug, PartialEq)]
pub struct SummaryRow {
    /// What the line is: `nominal`, `T35 model`, `complete model`.
    pub label: String,
    /// On the fit set.
    pub fit: Stats,
    /// On the validation set, if any.
    pub val: Option<Stats>,
}

/// The summary table (mm).
pub fn summary(rows: &[SummaryRow]) -> String {
    let mut s = String::new();
    let val = rows.iter().any(|r| r.val.is_some());
    let _ = write!(
        s,
        "{:<26} {:>12} {:>12}",
        "position error (mm)", "fit RMS", "fit max"
    );
    if val {
        let _ = write!(s, " {:>12} {:>12}", "valid. RMS", "valid. max");
    }
    s.push('\n');
    for r in rows {
        let _ = write!(s, "{:<26} {:>12.4} {:>12.4}", r.label, r.fit.rms, r.fit.max);
        if let Some(v) = &r.val {
            let _ = write!(s, " {:>12.4} {:>12.4}", v.rms, v.max);
        }
        s.push('\n');
    }
    s
}

/// The estimates of a fit as a Markdown table.
pub fn estimates_table(r: &FitResult) -> String {
    let mut s = String::from(
        "| parameter | unit | nominal | estimate | change | σ |\n|---|---|---:|---:|---:|---:|\n",
    );
    for e in &r.estimates {
        let d = match e.unit {
            Unit::Mm => 4,
            Unit::Deg => 5,
            Unit::One => 7,
        };
        let std = match (&e.fixed, e.std) {
            (Some(_), _) => "fixed".to_string(),
            (None, Some(x)) => format!("{x:.*}", d),
            (None, None) => "-".into(),
        };
        let _ = writeln!(
            s,
            "| {} | {} | {:.*} | {:.*} | {:+.*} | {} |",
            e.name,
            e.unit.symbol(),
            d,
            e.nominal,
            d,
            e.value,
            d,
            e.value - e.nominal,
            std
        );
    }
    s
}

/// What the report describes besides the fits.
#[derive(Clone, Debug)]
pub struct ReportInput<'a> {
    /// The command line or a description of the run.
    pub title: String,
    /// Files: machine data, measurements, validation.
    pub files: Vec<(String, String)>,
    /// The summary rows.
    pub summary: &'a [SummaryRow],
    /// The fit whose machine data is written.
    pub chosen: &'a FitResult,
    /// The other fits, with labels.
    pub others: Vec<(&'a str, &'a FitResult)>,
    /// O1..O4 of the fit set (identifiable parameters of the chosen model).
    pub observability: Option<Observability>,
}

/// The Markdown report.
pub fn report(inp: &ReportInput<'_>) -> String {
    let mut s = String::new();
    let r = inp.chosen;
    let _ = writeln!(s, "# Calibration report\n\n{}\n", inp.title);
    for (k, v) in &inp.files {
        let _ = writeln!(s, "- {k}: `{v}`");
    }
    let _ = writeln!(
        s,
        "\n## Before and after\n\n```text\n{}```\n",
        summary(inp.summary)
    );
    let kind = r.model.opts.kind.name();
    let _ = writeln!(s, "## Identifiability ({kind} model)\n");
    let _ = writeln!(
        s,
        "{} parameters, {} identifiable (column-pivoted QR rank {}), condition number of the \
         scaled Jacobian {:.1} at the start, {:.1} at the solution.\n",
        r.model.len(),
        r.ident.free.len(),
        r.ident.rank_colpiv,
        r.ident.cond,
        r.cond
    );
    if !r.ident.fixed.is_empty() {
        let _ = writeln!(s, "Fixed at nominal:\n");
        for f in &r.ident.fixed {
            let _ = writeln!(s, "- `{}`: {}", f.name, f.reason);
        }
        s.push('\n');
    }
    let _ = writeln!(
        s,
        "## Estimates\n\nσ = sqrt(SSE/(rows − n)) = {:.5} mm ({} residuals − {} parameters = {} \
         degrees of freedom); standard deviations from σ²(JᵀJ)⁻¹.\n",
        r.sigma,
        r.dof + r.ident.free.len(),
        r.ident.free.len(),
        r.dof
    );
    s.push_str(&estimates_table(r));
    let reg = r.model.registration();
    let o = oat_deg_of(&reg.r);
    let _ = writeln!(
        s,
        "\nRegistration (robot foot in the device frame): xyz_mm = [{:.4}, {:.4}, {:.4}], \
         oat_deg = [{:.6}, {:.6}, {:.6}].\n",
        reg.p.x, reg.p.y, reg.p.z, o[0], o[1], o[2]
    );
    let _ = writeln!(s, "Strongest correlations:\n");
    for (a, b, c) in &r.correlations {
        let _ = writeln!(s, "- `{a}` / `{b}`: {c:+.3}");
    }
    let _ = writeln!(
        s,
        "\nLevenberg–Marquardt: {} iterations, {} evaluations, stopped: {}.\n",
        r.iterations, r.evaluations, r.termination
    );
    if let Some(ob) = inp.observability {
        let _ = writeln!(
            s,
            "Observability of the fit set: O1 = {:.4}, O2 = {:.1}, O3 = {:.4}, O4 = {:.5}.\n",
            ob.o1, ob.o2, ob.o3, ob.o4
        );
    }
    for (label, f) in &inp.others {
        let _ = writeln!(
            s,
            "## {label}\n\n{} of {} parameters identifiable, condition number {:.1}, σ = {:.5} mm.\n",
            f.ident.free.len(),
            f.model.len(),
            f.cond,
            f.sigma
        );
        for x in &f.ident.fixed {
            let _ = writeln!(s, "- `{}` fixed: {}", x.name, x.reason);
        }
        s.push('\n');
        s.push_str(&estimates_table(f));
        s.push('\n');
    }
    s
}

/// The report's section on accuracy in ISO 9283's terms; `figure` the figure's file to link.
pub fn accuracy_section(a: &crate::iso::Accuracy, figure: Option<&str>) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "## Accuracy (ISO 9283)\n\nPose accuracy AP (ISO 9283 §7.2.1: the distance of the \
         barycentre of the attained positions from the commanded one) of the {} commanded poses \
         of `{}` ({} rows; rows with the same axes are visits of one pose). Commanded: what the \
         controller is told with each model; after compensation the attained position is the \
         measured one moved by the complete model from the pose to the compensated axes.\n",
        a.poses, a.set, a.rows
    );
    let _ = writeln!(
        s,
        "| state | AP mean (mm) | AP max (mm) | poses |\n|---|---:|---:|---:|"
    );
    for (label, v) in &a.ap {
        let (mean, max) = crate::iso::mean_max(v);
        let _ = writeln!(s, "| {label} | {mean:.4} | {max:.4} | {} |", v.len());
    }
    if a.refused > 0 {
        let _ = writeln!(
            s,
            "\n{} poses could not be compensated (out of reach) and are left out of the last row.",
            a.refused
        );
    }
    if a.rp.is_empty() {
        let _ = writeln!(
            s,
            "\nRepeatability RP (ISO 9283 §7.2.2) needs poses measured more than once (the same \
             axes under several ids); `{}` has none.",
            a.set
        );
    } else {
        let (mean, max) = crate::iso::mean_max(&a.rp);
        let _ = writeln!(
            s,
            "\nRepeatability RP = l̄ + 3·S_l (ISO 9283 §7.2.2) of the {} poses measured more \
             than once: mean {mean:.4} mm, max {max:.4} mm (the same for every model: it is the \
             robot's scatter).",
            a.rp.len()
        );
    }
    if let Some(f) = figure {
        let _ = writeln!(
            s,
            "\n![calibration figure: errors per pose, their distribution, AP]({f})"
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn upd() -> MdUpdate {
        MdUpdate {
            l: [0.0, 1150.8123456789, 350.0, 41.0, 1200.0, 120.0, 0.0],
            z_deg: [0.05, -0.04, 0.0, 0.0, 0.0, 0.1],
            f: None,
            tool_xyz: [50.0, 30.25, 150.0],
            tool_oat: None,
        }
    }

    #[test]
    fn keeps_comments_and_keys_adds_zero_and_validates() {
        let text = rho3_md::PIAP120_TOML;
        let out = calibrated_toml(text, "n.toml", &upd(), &["calibrated".into()]).unwrap();
        assert!(
            out.starts_with("# calibrated\n# PIAP 120 kg robot"),
            "{out}"
        );
        assert!(out.contains("l2 = 1150.812346\n"), "{out}");
        assert!(out.contains("[arm]             # ACHS_LANG, mm\n"), "{out}");
        assert!(out.contains("axes = 6          # AXANZ, 6..20\n"));
        assert!(out.contains("xyz_mm = [50.0, 30.25, 150.0]"), "{out}");
        let md = rho3_md::parse_str(&out, "x").unwrap();
        assert_eq!(md.zero.offset_deg, [0.05, -0.04, 0.0, 0.0, 0.0, 0.1]);
        assert_eq!(md.arm.l2, 1150.812346);
        assert_eq!(md.robot.name, "PIAP 120 kg");
        // A second calibration edits the [zero] it finds, and a zxz tool becomes oat.
        let mut u = upd();
        u.z_deg[0] = 0.5;
        u.tool_oat = Some([1.0, 2.0, 3.0]);
        let zxz = out.replace(
            "oat_deg = [0.0, 0.0, 0.0]\n\n[zero]",
            "zxz_deg = [1, 2, 3]\n\n[zero]",
        );
        let again = calibrated_toml(&zxz, "n.toml", &u, &[]).unwrap();
        let md = rho3_md::parse_str(&again, "x").unwrap();
        assert_eq!(md.zero.offset_deg[0], 0.5);
        assert_eq!(
            md.tool.orientation,
            rho3_md::ToolOrientation::Oat([1.0, 2.0, 3.0])
        );
        assert_eq!(again.matches("[zero]").count(), 1);
        // A length that breaks a rule is refused, not written.
        let mut bad = upd();
        bad.l[1] = -1.0;
        let e = calibrated_toml(text, "n.toml", &bad, &[])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("would be invalid") && e.contains("arm.l2"),
            "{e}"
        );
    }
}
