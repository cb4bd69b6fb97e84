//! `rho3 md check`, `rho3 md show` and `rho3 layout`.

use std::fmt::Write as _;
use std::path::PathBuf;

use rho3_md::{MachineData, ToolOrientation};
use rho3_t35::layout::{layout_entries, variant_entries};
use rho3_t35::{FTRAFO_GLOBAL, THOMO_TRAMA, TTRAFO_GLOBAL};

use rho3_md::tree::fmt_num;

use crate::CliError;

/// `rho3 md check`: one line per file, `FILE: ok (...)` on stdout or the error on stderr.
/// Returns `true` when every file is valid.
pub fn check(files: &[PathBuf], all: bool, quiet: bool) -> bool {
    let mut ok = true;
    for f in files {
        let name = f.display().to_string();
        let text = match std::fs::read_to_string(f) {
            Ok(t) => t,
            Err(source) => {
                eprintln!("{}", rho3_md::MdError::Io { file: name, source });
                ok = false;
                continue;
            }
        };
        match rho3_md::parse_str_all(&text, &name) {
            Ok(md) => match md.init_slot(&mut TTRAFO_GLOBAL::zeroed()) {
                Ok(()) if quiet => {}
                Ok(()) => println!(
                    "{name}: ok ({}, {} axes, PM_1 {:+})",
                    md.robot.name, md.robot.axes, md.robot.pm_1
                ),
                Err(e) => {
                    ok = false;
                    eprintln!("{e}");
                }
            },
            Err(errs) => {
                ok = false;
                let shown = if all { errs.len() } else { 1 };
                for e in &errs[..shown] {
                    eprintln!("{e}");
                }
            }
        }
    }
    ok
}

/// A number as `md show` prints it: the shortest form that reads back to the same value,
/// `0` for either zero.
fn num(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else {
        fmt_num(x)
    }
}

fn row(s: &mut String, name: &str, v: &[f64]) {
    let _ = write!(s, "  {name:<24}");
    for &x in v {
        let _ = write!(s, " {:>22}", num(x));
    }
    s.push('\n');
}

/// A key of a section: its value, or the default it takes, marked.
fn keyed(s: &mut String, key: &str, given: Option<&[f64]>, default: &[f64]) {
    let (v, mark) = match given {
        Some(v) => (v, ""),
        None => (default, "  (default)"),
    };
    let vals: Vec<String> = v.iter().map(|x| num(*x)).collect();
    let _ = writeln!(s, "  {key:<24} {}{mark}", vals.join("  "));
}

/// Every section of the file as the product uses it, with the defaults marked.
fn sections(s: &mut String, md: &MachineData) {
    let _ = writeln!(s, "\nsections (mm, deg; (default): not in the file)");
    let _ = writeln!(
        s,
        "  [robot]                  rtyp {}, axes {}, pm_1 {:+}",
        md.robot.rtyp, md.robot.axes, md.robot.pm_1
    );
    keyed(s, "[arm] l1..l8", Some(&md.arm.to_array()), &[]);
    keyed(s, "[coupling] f1..f4", Some(&md.coupling.to_array()), &[]);
    keyed(s, "[base] xyz_mm", Some(&md.base.xyz_mm), &[]);
    keyed(s, "[base] oat_deg", Some(&md.base.oat_deg), &[]);
    keyed(s, "[tool] xyz_mm", Some(&md.tool.xyz_mm), &[]);
    match md.tool.orientation {
        ToolOrientation::Oat(o) => keyed(s, "[tool] oat_deg", Some(&o), &[]),
        ToolOrientation::Zxz(z) => keyed(s, "[tool] zxz_deg", Some(&z), &[]),
    }
    let l = &md.limits;
    let d = rho3_t35::Limits::default();
    for (k, v, def) in [
        ("[limits] tol_pos_mm", l.tol_pos_mm, d.tol_pos),
        ("[limits] eps_wrist", l.eps_wrist, d.eps_wrist),
        ("[limits] eps_axis1_mm", l.eps_axis1_mm, d.eps_axis1),
        ("[limits] eps_axis2_mm", l.eps_axis2_mm, d.eps_axis2),
        ("[limits] eps_stretched", l.eps_stretched, d.eps_stretched),
        ("[limits] eps_folded", l.eps_folded, d.eps_folded),
        ("[limits] eps_ca", l.eps_ca, d.eps_ca),
        (
            "[limits] max_iter",
            l.max_iter.map(|x| x as f64),
            f64::from(d.max_iter),
        ),
    ] {
        keyed(s, k, v.as_ref().map(std::slice::from_ref), &[def]);
    }
    match &md.joints {
        Some(j) => {
            keyed(s, "[joints] min_deg A1..A6", Some(&j.min_deg), &[]);
            keyed(s, "[joints] max_deg A1..A6", Some(&j.max_deg), &[]);
        }
        None => {
            let _ = writeln!(s, "  {:<24} none (no ranges reported)", "[joints]");
        }
    }
    let dy = &md.dynamics;
    keyed(
        s,
        "[dynamics] speed_deg_s",
        dy.speed_deg_s.as_ref().map(|v| &v[..]),
        &rho3_md::DEFAULT_SPEED_DEG_S,
    );
    keyed(
        s,
        "[dynamics] accel_deg_s2",
        dy.accel_deg_s2.as_ref().map(|v| &v[..]),
        &rho3_md::DEFAULT_ACCEL_DEG_S2,
    );
    keyed(
        s,
        "[dynamics] jerk_deg_s3",
        dy.jerk_deg_s3.as_ref().map(|v| &v[..]),
        &rho3_md::DEFAULT_JERK_DEG_S3,
    );
    keyed(s, "[zero] offset_deg", Some(&md.zero.offset_deg), &[]);
}

fn frame(s: &mut String, name: &str, what: &str, h: &THOMO_TRAMA) {
    let _ = writeln!(s, "  {name}: {what}; rows of ORI.MAT, then POS");
    let m = h.ORI.mat();
    for r in m {
        row(s, "", r);
    }
    row(s, "", h.POS.vec());
}

/// `rho3 md show`: the `TTRAN` fields, and the matrices and case-34 constants of a slot
/// initialised with them.
pub fn show(file: Option<&PathBuf>) -> Result<String, CliError> {
    let (md, name) = crate::cmd_trafo::load_md(file.map(PathBuf::as_path))?;
    let mut slot = TTRAFO_GLOBAL::zeroed();
    md.init_slot(&mut slot)?;
    Ok(render(&md, &name, &slot))
}

fn render(md: &MachineData, name: &str, g: &TTRAFO_GLOBAL) -> String {
    let t = md.to_ttran();
    let mut s = String::new();
    let _ = writeln!(s, "machine data: {name}");
    let _ = writeln!(s, "  name                     {}", md.robot.name);
    sections(&mut s, md);
    let _ = writeln!(s, "\nTTRAN (lengths mm, angles deg)");
    let _ = writeln!(s, "  RTYP                     {}", t.RTYP);
    let _ = writeln!(s, "  GK_ERLAUBT               {}", t.GK_ERLAUBT);
    let _ = writeln!(s, "  RESERV1_BYTE (PM_1)      {}", t.RESERV1_BYTE);
    let _ = writeln!(s, "  RESERV2_BYTE (AXANZ)     {}", t.RESERV2_BYTE);
    row(&mut s, "RK_OFFSET x y z", &t.RK_OFFSET[..3]);
    row(&mut s, "RK_OFFSET O A T", &t.RK_OFFSET[3..]);
    row(&mut s, "FLANSCH_KORR x y z", &t.FLANSCH_KORR[..3]);
    row(&mut s, "FLANSCH_KORR O A T", &t.FLANSCH_KORR[3..]);
    if let ToolOrientation::Zxz(z) = md.tool.orientation {
        row(&mut s, "  from zxz_deg", &z);
    }
    let l = t.ACHS_LANG.vec();
    row(&mut s, "ACHS_LANG L1..L4", &l[..4]);
    row(&mut s, "ACHS_LANG L5..L8", &l[4..]);
    let f = t.KOPPL_FAKTOR.vec();
    row(&mut s, "KOPPL_FAKTOR F1..F4", &f[..4]);
    row(&mut s, "KOPPL_FAKTOR F5..F8", &f[4..]);

    let _ = writeln!(
        s,
        "\nslot after TRAFO_INIT35, the limits and the zero offsets (TTRAFO_GLOBAL, RTYP {}, AXANZ {})",
        g.RTYP, g.AXANZ
    );
    frame(&mut s, "RKSYS", "robot foot in the RKS", &g.RKSYS);
    frame(&mut s, "I_RKSYS", "inverse of RKSYS", &g.I_RKSYS);
    frame(&mut s, "G_MATRIX", "TCP in the flange frame", &g.G_MATRIX);
    frame(&mut s, "IG_MATRIX", "inverse of G_MATRIX", &g.IG_MATRIX);
    row(&mut s, "X0 Y0 Z0", &[g.X0, g.Y0, g.Z0]);
    row(&mut s, "O10 O20 O30 (rad)", &[g.O10, g.O20, g.O30]);
    row(&mut s, "RKS_SA RKS_CA", &[g.RKS_SA, g.RKS_CA]);

    let v = g.VAR.v34();
    let _ = writeln!(s, "\ncase 34 (RTYP 35)");
    let consts: &[(&str, f64)] = &[
        ("L56 = sqrt(L4^2+L5^2)", v.L56),
        ("L2Q = L2^2", v.L2Q),
        ("L3Q = L56^2", v.L3Q),
        ("L2_MAL_2 = 2*L2", v.L2_MAL_2),
        ("EPS_LHW", v.EPS_LHW),
        ("EPS_RELI", v.EPS_RELI),
        ("EPS_EINGEKLAFFT", v.EPS_EINGEKLAFFT),
        ("EPS_AUSGESTRECKT", v.EPS_AUSGESTRECKT),
        ("TOL_POS (mm)", v.TOL_POS),
        ("EPS_WRIST", v.EPS_WRIST),
        ("EPS_AXIS1 (mm)", v.EPS_AXIS1),
        ("EPS_AXIS2 (mm)", v.EPS_AXIS2),
        ("EPS_CA", v.EPS_CA),
        ("GAMMA = atan2(L4,L5) rad", v.GAMMA),
        ("R_WRIST = L7+2*L6", v.R_WRIST),
    ];
    for (n, x) in consts {
        row(&mut s, n, &[*x]);
    }
    let _ = writeln!(s, "  {:<24} {:>22}", "PM_1", v.PM_1);
    let _ = writeln!(s, "  {:<24} {:>22}", "MAX_ITER", v.MAX_ITER);
    let _ = writeln!(
        s,
        "\nzero offsets ([zero] offset_deg, deg; ZERO_OFS in rad)"
    );
    row(&mut s, "offset_deg 1..3", &md.zero.offset_deg[..3]);
    row(&mut s, "offset_deg 4..6", &md.zero.offset_deg[3..]);
    row(&mut s, "ZERO_OFS 1..3 (rad)", &v.ZERO_OFS[..3]);
    row(&mut s, "ZERO_OFS 4..6 (rad)", &v.ZERO_OFS[3..]);
    if let Some(j) = &md.joints {
        let _ = writeln!(
            s,
            "\njoints (deg, software limit switches of run, lin, circ)"
        );
        row(&mut s, "min_deg 1..3", &j.min_deg[..3]);
        row(&mut s, "min_deg 4..6", &j.min_deg[3..]);
        row(&mut s, "max_deg 1..3", &j.max_deg[..3]);
        row(&mut s, "max_deg 4..6", &j.max_deg[3..]);
    }
    s
}

/// `rho3 layout`: `NAME OFFSET SIZE` per line, as `pascal_ref/build/layout.txt`.
pub fn layout() -> String {
    let mut s = String::new();
    for e in layout_entries().iter().chain(variant_entries().iter()) {
        let _ = writeln!(s, "{} {} {}", e.name, e.offset, e.size);
    }
    let _ = writeln!(
        s,
        "FTRAFO_GLOBAL 0 {}",
        std::mem::size_of::<FTRAFO_GLOBAL>()
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_ends_with_the_slot_array() {
        let l = layout();
        assert!(l.starts_with("BYTEFELD 0 20\n"), "{l}");
        assert!(l.ends_with("FTRAFO_GLOBAL 0 11200\n"));
        assert!(l.contains("\nTTRAN 0 248\n"));
    }

    #[test]
    fn show_has_the_matrices_and_constants() {
        let s = show(None).unwrap();
        for want in [
            "RKSYS",
            "I_RKSYS",
            "G_MATRIX",
            "IG_MATRIX",
            "L56",
            "MAX_ITER",
            "RESERV2_BYTE (AXANZ)     6",
        ] {
            assert!(s.contains(want), "{want} missing in\n{s}");
        }
        // L2_MAL_2 = 2 * 1150.
        let l2 = s.lines().find(|l| l.contains("L2_MAL_2 = 2*L2")).unwrap();
        assert_eq!(l2.split_whitespace().last(), Some("2300"), "{s}");
        // Every section, the defaults marked.
        for want in [
            "[dynamics] speed_deg_s   120  115  120  280  250  350  (default)",
            "[limits] max_iter        30  (default)",
            "[zero] offset_deg",
            "[joints]                 none",
        ] {
            assert!(s.contains(want), "{want} missing in\n{s}");
        }
    }
}
