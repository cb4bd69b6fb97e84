//! `rho3 md check`, `rho3 md show` and `rho3 md export-c` on the fixtures, and the table of invalid files: one
//! per rule, each with its exact message (file, line, column, key path, rule, value).

mod common;
use common::{rho3, stderr, stdout};

/// (file under fixtures/md/invalid, the exact message after `fixtures/md/invalid/FILE:`).
const INVALID: &[(&str, &str)] = &[
    ("unknown_key.toml", "20:1: arm.l9: unknown key (allowed: l1, l2, l3, l4, l5, l6, l7, l8)"),
    (
        "unknown_section.toml",
        "33:2: gripper: unknown section (allowed: robot, arm, coupling, base, tool, limits, joints, dynamics, zero)",
    ),
    ("wrong_type.toml", "15:6: arm.l3: must be a number (mm), got string \"350\""),
    ("nan.toml", "17:6: arm.l5: must be a finite length >= 0 mm, got nan"),
    ("negative_length.toml", "14:6: arm.l2: must be a finite length >= 0 mm, got -5"),
    ("pm_1_two.toml", "9:8: robot.pm_1: must be +1 or -1 (PM_1), got 2"),
    ("axes_25.toml", "7:8: robot.axes: must be an integer in 6..20 (AXANZ), got 25"),
    ("missing_section.toml", "1:1: coupling: required section [coupling] is missing"),
    ("missing_key.toml", "12:2: arm.l4: required key is missing"),
    ("broken_syntax.toml", "12:5: syntax: invalid table header, expected `.`, `]`"),
    (
        "oat_and_zxz.toml",
        "37:1: tool.zxz_deg: give either tool.oat_deg or tool.zxz_deg, not both",
    ),
    ("l8_nonzero.toml", "20:6: arm.l8: must be 0 (L8 is unused), got 10"),
    ("rtyp_34.toml", "5:8: robot.rtyp: must be 35 (this is transformation T35), got 34"),
    ("l2_zero.toml", "14:6: arm.l2: must be > 0 mm (the lower arm needs a length), got 0"),
    ("inf_offset.toml", "30:16: base.xyz_mm[1]: must be a finite offset in mm, got inf"),
    (
        "array_length.toml",
        "35:10: tool.xyz_mm: must be an array of 3 numbers (mm), got an array of 2 elements",
    ),
    (
        "no_tool_orientation.toml",
        "34:2: tool.oat_deg or tool.zxz_deg: required key is missing",
    ),
    ("max_iter_zero.toml", "39:12: limits.max_iter: must be an integer in 1..200 (MAX_ITER), got 0"),
    (
        "joints_reversed.toml",
        "40:25: joints.max_deg[2] (A3): must be >= joints.min_deg[2] = -80, got -90",
    ),
    (
        "dynamics_zero_speed.toml",
        "34:37: dynamics.speed_deg_s[3] (A4): must be a finite limit > 0, got 0",
    ),
];

#[test]
fn every_invalid_file_fails_with_its_own_message() {
    for (file, msg) in INVALID {
        let path = format!("fixtures/md/invalid/{file}");
        let out = rho3().args(["md", "check", &path]).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{file}");
        assert_eq!(stderr(&out), format!("{path}:{msg}\n"), "{file}");
        assert_eq!(stdout(&out), "", "{file}");
    }
}

#[test]
fn the_table_covers_every_invalid_file() {
    let dir = common::root().join("fixtures/md/invalid");
    let mut files: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".toml"))
        .collect();
    files.sort();
    let mut table: Vec<String> = INVALID.iter().map(|(f, _)| f.to_string()).collect();
    table.sort();
    assert_eq!(files, table);
}

#[test]
fn the_fixtures_pass_and_a_mixed_list_fails() {
    let out = rho3()
        .args([
            "md",
            "check",
            "fixtures/md/piap120.toml",
            "fixtures/md/piap150.toml",
        ])
        .arg("fixtures/md/piap_ext.toml")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let s = stdout(&out);
    let lines: Vec<&str> = s.lines().collect();
    assert_eq!(lines.len(), 3, "{s}");
    assert!(lines[0].starts_with("fixtures/md/piap120.toml: ok (PIAP 120 kg, 6 axes, PM_1 +1)"));
    assert!(
        lines[1].starts_with("fixtures/md/piap150.toml: ok ("),
        "{s}"
    );
    assert!(
        lines[2].starts_with("fixtures/md/piap_ext.toml: ok (")
            && lines[2].ends_with(", 8 axes, PM_1 -1)"),
        "{s}"
    );
    let out = rho3()
        .args(["md", "check", "fixtures/md/piap120.toml"])
        .args(["fixtures/md/invalid/nan.toml", "fixtures/md/no_such.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(stdout(&out).lines().count(), 1);
    let err = stderr(&out);
    assert_eq!(err.lines().count(), 2, "{err}");
    assert!(
        err.contains("fixtures/md/no_such.toml: cannot read: "),
        "{err}"
    );
}

#[test]
fn check_all_lists_every_error() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("two.toml");
    let text = rho3_md::PIAP120_TOML
        .replace("pm_1 = 1", "pm_1 = 0")
        .replace("l6 = 120.0", "l6 = -120.0");
    std::fs::write(&f, &text).unwrap();
    let out = rho3()
        .args(["md", "check", "--all"])
        .arg(&f)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 2, "{err}");
    let line_of = |p: &str| 1 + text.lines().position(|l| l.starts_with(p)).unwrap();
    let want0 = format!(
        "two.toml:{}:8: robot.pm_1: must be +1 or -1 (PM_1), got 0",
        line_of("pm_1 =")
    );
    let want1 = format!(
        "two.toml:{}:6: arm.l6: must be a finite length >= 0 mm, got -120",
        line_of("l6 =")
    );
    assert!(lines[0].ends_with(&want0), "{err}");
    assert!(lines[1].ends_with(&want1), "{err}");
}

#[test]
fn show_prints_ttran_matrices_and_constants() {
    let out = rho3()
        .args(["md", "show", "fixtures/md/piap150.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let s = stdout(&out);
    for want in [
        "machine data: fixtures/md/piap150.toml",
        "RESERV2_BYTE (AXANZ)     6",
        "G_MATRIX: TCP in the flange frame",
        "IG_MATRIX",
        "RKSYS",
        "L2_MAL_2 = 2*L2                            2500\n",
        "R_WRIST = L7+2*L6                           390\n",
        "MAX_ITER",
        // Every section the product uses, the defaults marked (issue 15, B5).
        "[dynamics] speed_deg_s   120  115  120  280  250  350  (default)\n",
        "[tool] xyz_mm            12.5  -4  210\n",
        "[limits] tol_pos_mm      1e-9  (default)\n",
    ] {
        assert!(s.contains(want), "`{want}` missing in\n{s}");
    }
    let out = rho3().args(["md", "show"]).output().unwrap();
    assert!(stdout(&out).contains("<embedded piap120.toml>"));
    let out = rho3()
        .args(["md", "show", "fixtures/md/invalid/axes_25.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("axes_25.toml:7:8: robot.axes"));
}

#[test]
fn every_command_has_help() {
    for args in [
        &["--help"][..],
        &["vtran", "--help"],
        &["rtran", "--help"],
        &["md", "--help"],
        &["md", "check", "--help"],
        &["md", "show", "--help"],
        &["diff", "--help"],
        &["layout", "--help"],
        &["demo", "--help"],
    ] {
        let out = rho3().args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        assert!(stdout(&out).contains("Usage: rho3"), "{args:?}");
    }
    let out = rho3().args(["vtran", "--kin", "11"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn layout_matches_the_pascal_dump_when_built() {
    let out = rho3().arg("layout").output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    let s = stdout(&out);
    assert!(s.ends_with("FTRAFO_GLOBAL 0 11200\n"));
    let pascal = common::root().join("pascal_ref/build/layout.txt");
    match std::fs::read_to_string(&pascal) {
        Ok(p) => assert_eq!(s, p, "rho3 layout differs from {}", pascal.display()),
        Err(_) => eprintln!(
            "{} not built: skipping the byte comparison",
            pascal.display()
        ),
    }
}

#[test]
fn demo_runs() {
    let out = rho3().arg("demo").output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let s = stdout(&out);
    assert!(s.contains("round trip: max |MK - MK_in| = "), "{s}");
    assert!(s.contains("TRANS_ERR 2"), "{s}");
}

#[test]
fn export_c_writes_the_initialiser_or_the_error() {
    let out = rho3()
        .args(["md", "export-c", "fixtures/md/piap_ext.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let s = stdout(&out);
    for want in [
        "static const TTRAN RHO3_MD_PIAP_EXT = {",
        ".RESERV1_BYTE = -1, /* PM_1 */",
        ".RESERV2_BYTE = 8, /* AXANZ */",
        "static inline int16_t rho3_md_init_piap_ext(int8_t kin)",
        "rho3_md_load_toml(kin, \"fixtures/md/piap_ext.toml\")",
    ] {
        assert!(s.contains(want), "`{want}` missing in\n{s}");
    }
    let out = rho3()
        .args([
            "md",
            "export-c",
            "--name",
            "arm 2",
            "fixtures/md/piap120.toml",
        ])
        .output()
        .unwrap();
    assert!(stdout(&out).contains("RHO3_MD_ARM_2 ="), "{}", stdout(&out));
    let out = rho3()
        .args(["md", "export-c", "fixtures/md/invalid/pm_1_two.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(stdout(&out).is_empty());
    assert!(
        stderr(&out).contains("pm_1_two.toml:9:8: robot.pm_1"),
        "{}",
        stderr(&out)
    );
}
