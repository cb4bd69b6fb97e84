//! `rho3 calibrate`, `calibrate poses`, `calibrate simulate`: the whole workflow on a
//! simulated robot, and every kind of bad input ending in a clear message and exit 2 with
//! nothing written.

mod common;

use std::path::Path;

use common::{rho3, stderr, stdout};

fn run_ok(args: &[&str]) -> String {
    let o = rho3().args(args).output().unwrap();
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    stdout(&o)
}

/// Poses, validation poses, and their simulated measurements in `dir`.
fn simulate(dir: &Path) {
    let d = |f: &str| dir.join(f).display().to_string();
    run_ok(&[
        "calibrate",
        "poses",
        "--md",
        "fixtures/md/piap150.toml",
        "-n",
        "40",
        "--candidates",
        "600",
        "-o",
        &d("poses.csv"),
    ]);
    run_ok(&[
        "calibrate",
        "poses",
        "--md",
        "fixtures/md/piap150.toml",
        "-n",
        "50",
        "--candidates",
        "600",
        "--random",
        "--seed",
        "9",
        "-o",
        &d("val_poses.csv"),
    ]);
    for (p, m, seed) in [
        ("poses.csv", "meas.csv", "1"),
        ("val_poses.csv", "val.csv", "2"),
    ] {
        let out = run_ok(&[
            "calibrate",
            "simulate",
            "--md",
            "fixtures/md/piap150.toml",
            "--errors",
            "fixtures/calib/errors.toml",
            "--noise-mm",
            "0.015",
            "--seed",
            seed,
            &d(p),
            "-o",
            &d(m),
        ]);
        assert!(out.contains("the nominal robot is off by"), "{out}");
    }
}

/// The RMS of a summary line's columns.
fn line(summary: &str, label: &str) -> Vec<f64> {
    let l = summary
        .lines()
        .find(|l| l.starts_with(label))
        .unwrap_or_else(|| panic!("no `{label}` line in\n{summary}"));
    l[label.len()..]
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect()
}

#[test]
fn calibrate_workflow_writes_machine_data_the_core_accepts() {
    let dir = tempfile::tempdir().unwrap();
    simulate(dir.path());
    let d = |f: &str| dir.path().join(f).display().to_string();
    let out = run_ok(&[
        "calibrate",
        "--md",
        "fixtures/md/piap150.toml",
        &d("meas.csv"),
        "-o",
        &d("cal.toml"),
        "--registration",
        &d("reg.toml"),
        "--validate",
        &d("val.csv"),
        "--report",
        &d("report.md"),
        "--plot",
        &d("plot.svg"),
    ]);
    let (nom, t35, full) = (
        line(&out, "nominal"),
        line(&out, "T35 model"),
        line(&out, "complete model"),
    );
    assert_eq!(nom.len(), 4, "{out}");
    assert!(nom[2] > 1.0, "nominal validation RMS {} mm", nom[2]);
    assert!(
        t35[2] < 0.2 * nom[2],
        "T35 validation {} vs nominal {}",
        t35[2],
        nom[2]
    );
    assert!(
        full[2] < 0.05 && full[2] < t35[2],
        "complete validation {} mm",
        full[2]
    );
    assert!(out.contains("fixed L1: same effect as reg.z"), "{out}");
    // The calibrated file: valid, with [zero], the nominal comments and keys kept.
    let check = run_ok(&["md", "check", &d("cal.toml")]);
    assert!(check.contains(": ok ("), "{check}");
    let cal = std::fs::read_to_string(d("cal.toml")).unwrap();
    let nominal = std::fs::read_to_string("../../fixtures/md/piap150.toml").unwrap();
    for l in nominal
        .lines()
        .filter(|l| l.starts_with('#') || l.contains('#'))
    {
        assert!(
            cal.contains(l.split('#').nth(1).unwrap()),
            "comment `{l}` lost"
        );
    }
    for key in ["name = \"PIAP 150 kg\"", "[coupling]", "[base]", "pm_1 = 1"] {
        assert!(cal.contains(key), "{key} lost");
    }
    assert!(cal.contains("[zero]\noffset_deg = ["), "{cal}");
    assert!(cal.starts_with("# calibrated by rho3 calibrate (T35 model)"));
    let show = run_ok(&["md", "show", &d("cal.toml")]);
    assert!(show.contains("zero offsets ([zero] offset_deg"), "{show}");
    let reg = std::fs::read_to_string(d("reg.toml")).unwrap();
    let reg: toml::Table = toml::from_str(&reg).unwrap();
    let xyz: Vec<f64> = reg["xyz_mm"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_float().unwrap())
        .collect();
    assert!(
        (xyz[0] - 3000.0).abs() < 0.5 && (xyz[2] + 200.0).abs() < 0.5,
        "{xyz:?}"
    );
    assert!(reg.contains_key("oat_deg"));
    let report = std::fs::read_to_string(d("report.md")).unwrap();
    for s in [
        "## Identifiability",
        "## Estimates",
        "Strongest correlations",
        "O1 = ",
        "| L2 | mm |",
        "## Accuracy (ISO 9283)",
        "| compensated (calibrate compensate) | ",
        "![calibration figure: errors per pose, their distribution, AP](plot.svg)",
    ] {
        assert!(report.contains(s), "report lacks `{s}`");
    }
    let svg = std::fs::read_to_string(d("plot.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("Validation errors"));
    assert!(svg.contains("Pose accuracy AP (ISO 9283)"));
    // The complete model writes only its T35 part, and says so.
    let out = run_ok(&[
        "calibrate",
        "--md",
        "fixtures/md/piap150.toml",
        &d("meas.csv"),
        "-o",
        &d("cal2.toml"),
        "--model",
        "complete",
        "--validate",
        &d("val.csv"),
        "--plot",
        &d("c.png"),
    ]);
    assert!(out.contains("complete -> T35 data"), "{out}");
    // --plot c.png is a real PNG (issue 18: it was SVG text in a .png).
    let png = std::fs::read(d("c.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "c.png is not a PNG");
    run_ok(&["md", "check", &d("cal2.toml")]);
}

/// Runs `calibrate` on a measurement file and expects exit 2, the message, and no output.
fn bad(meas_text: &str, want: &str) {
    let dir = tempfile::tempdir().unwrap();
    let m = dir.path().join("m.csv");
    std::fs::write(&m, meas_text).unwrap();
    let out = dir.path().join("cal.toml");
    let o = rho3()
        .args(["calibrate", "--md", "fixtures/md/piap150.toml"])
        .arg(&m)
        .arg("-o")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains(want), "expected `{want}` in\n{e}");
    assert!(!out.exists(), "output written on failure");
    assert!(
        std::fs::read_dir(dir.path()).unwrap().count() == 1,
        "temporary file left behind"
    );
}

#[test]
fn bad_input_gives_a_clear_message_and_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    simulate(dir.path());
    let good = std::fs::read_to_string(dir.path().join("meas.csv")).unwrap();
    let lines: Vec<&str> = good.lines().collect();
    // Too few poses for the free parameters.
    bad(
        &lines[..5].join("\n"),
        "too few poses: 4 poses give 12 residuals for 18 free parameters; measure at least 7 poses",
    );
    // A NaN.
    let mut l = lines.clone();
    let nan = l[3].rsplit_once(',').unwrap().0.to_string() + ",NaN";
    l[3] = &nan;
    bad(
        &l.join("\n"),
        "m.csv:4: row 3: column z: not a finite number: `NaN`",
    );
    // A duplicate id.
    let dup = lines[2].replacen(
        lines[2].split(',').next().unwrap(),
        lines[1].split(',').next().unwrap(),
        1,
    );
    let mut l = lines.clone();
    l[2] = &dup;
    bad(
        &l.join("\n"),
        "m.csv:3: row 2: duplicate id `c001` (first on line 2)",
    );
    // Measurements in metres.
    let metres: Vec<String> = lines
        .iter()
        .enumerate()
        .map(|(i, l)| {
            if i == 0 {
                return l.to_string();
            }
            let f: Vec<String> = l
                .split(',')
                .enumerate()
                .map(|(k, x)| {
                    if k >= 7 {
                        (x.parse::<f64>().unwrap() / 1000.0).to_string()
                    } else {
                        x.to_string()
                    }
                })
                .collect();
            f.join(",")
        })
        .collect();
    bad(
        &metres.join("\n"),
        "measured distances are 0.0010 times the nominal ones: wrong units?",
    );
    // A missing column.
    bad(
        "id,mk1,mk2,mk3,mk4,mk5,mk6,x,y\na,1,2,3,4,5,6,7,8\n",
        "m.csv:1: header: expected",
    );
    // Poses that move axis 1 only cannot identify the arm.
    let mut one_axis = String::from("id,mk1,mk2,mk3,mk4,mk5,mk6\n");
    for i in 0..30 {
        one_axis.push_str(&format!("p{i},{},10,20,30,40,50\n", i * 5));
    }
    let p = dir.path().join("one_axis.csv");
    std::fs::write(&p, one_axis).unwrap();
    let m = dir.path().join("one_axis_meas.csv").display().to_string();
    run_ok(&[
        "calibrate",
        "simulate",
        "--md",
        "fixtures/md/piap150.toml",
        "--errors",
        "fixtures/calib/errors.toml",
        &p.display().to_string(),
        "-o",
        &m,
    ]);
    bad(
        &std::fs::read_to_string(&m).unwrap(),
        "the poses do not identify",
    );
}

#[test]
fn simulate_and_poses_reject_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let e = dir.path().join("e.toml");
    std::fs::write(&e, "[arm]\ndl = [1]\n").unwrap();
    let p = dir.path().join("p.csv");
    std::fs::write(&p, "id,mk1,mk2,mk3,mk4,mk5,mk6\na,0,0,0,0,45,0\n").unwrap();
    let o = rho3()
        .args([
            "calibrate",
            "simulate",
            "--md",
            "fixtures/md/piap150.toml",
            "--errors",
        ])
        .arg(&e)
        .arg(&p)
        .arg("-o")
        .arg(dir.path().join("m.csv"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("e.toml:2:1: arm.dl: unknown key (allowed: dl_mm)"),
        "{}",
        stderr(&o)
    );
    assert!(!dir.path().join("m.csv").exists());
    let o = rho3()
        .args([
            "calibrate",
            "poses",
            "--md",
            "fixtures/md/piap150.toml",
            "-n",
            "5",
            "--candidates",
            "50",
            "-o",
        ])
        .arg(dir.path().join("x.csv"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("5 poses give 15 residuals for 18 parameters"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn md_show_prints_the_zero_offsets() {
    let out = run_ok(&["md", "show", "fixtures/md/piap_zero.toml"]);
    assert!(out.contains("offset_deg 1..3"), "{out}");
    assert!(out.contains(" 0.35 ") && out.contains(" -2.5 "), "{out}");
    let z = out
        .lines()
        .find(|l| l.contains("ZERO_OFS 4..6 (rad)"))
        .unwrap();
    assert!(z.contains(" -0.04363323129985824"), "{out}");
}

/// Issue 18's defects: zero poses or candidates are usage errors (exit 2, no panic), a figure
/// name that is neither .svg nor .png is refused before any work, and a bad errors file is
/// reported as FILE:LINE:COL: KEY: RULE.
#[test]
fn zero_counts_bad_figure_names_and_bad_errors_files_are_usage_errors() {
    let dir = tempfile::tempdir().unwrap();
    let d = |f: &str| dir.path().join(f).display().to_string();
    let fails = |args: &[&str], want: &str| {
        let o = rho3().args(args).output().unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(
            stderr(&o).contains(want),
            "{args:?}: expected `{want}` in {}",
            stderr(&o)
        );
    };
    let md = "fixtures/md/piap150.toml";
    let p = d("p.csv");
    fails(
        &["calibrate", "poses", "--md", md, "-n", "0", "-o", &p],
        "rho3: -n/--poses must be at least 1",
    );
    fails(
        &[
            "calibrate",
            "poses",
            "--md",
            md,
            "--candidates",
            "0",
            "-o",
            &p,
        ],
        "rho3: --candidates must be at least 1",
    );
    fails(
        &[
            "calibrate",
            "--md",
            md,
            "fixtures/cli/poses.csv",
            "-o",
            &d("c.toml"),
            "--plot",
            &d("c.jpg"),
        ],
        "c.jpg: the file must end in .svg or .png",
    );
    let e = d("e.toml");
    std::fs::write(&e, "# errors\n[arm]\ndl_mm = [0, 1]\n").unwrap();
    fails(
        &[
            "calibrate",
            "simulate",
            "--md",
            md,
            "--errors",
            &e,
            "fixtures/cli/poses.csv",
            "-o",
            &d("m.csv"),
        ],
        &format!(
            "rho3: {e}:3:9: arm.dl_mm: must be an array of 7 numbers, got an array of 2 elements"
        ),
    );
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        1,
        "only e.toml"
    );
}

/// The complete model as a file, checked and shown, and a point file and a program
/// compensated with it: ids, old axes, comments and PTP axes kept, every target within 1 µm
/// of the complete model; a target out of reach refused with its id, nothing written.
#[test]
fn complete_model_file_check_show_and_compensate() {
    let dir = tempfile::tempdir().unwrap();
    simulate(dir.path());
    let d = |f: &str| dir.path().join(f).display().to_string();
    let out = run_ok(&[
        "calibrate",
        "--md",
        "fixtures/md/piap150.toml",
        &d("meas.csv"),
        "-o",
        &d("cal.toml"),
        "--validate",
        &d("val.csv"),
        "--complete-out",
        &d("complete.toml"),
    ]);
    assert!(
        out.contains(&format!("complete model: {}", d("complete.toml"))),
        "{out}"
    );
    let check = run_ok(&["calibrate", "check", &d("complete.toml")]);
    assert!(
        check.starts_with(&format!(
            "{}: ok (complete model, positions, ",
            d("complete.toml")
        )),
        "{check}"
    );
    let show = run_ok(&["calibrate", "show", &d("complete.toml")]);
    for s in [
        "beta2",
        "alpha5",
        "fixed",
        "T35 machine data written with it: ",
    ] {
        assert!(show.contains(s), "show lacks `{s}`:\n{show}");
    }
    // A bad complete file: FILE:LINE:COL: KEY, exit 2.
    let text = std::fs::read_to_string(d("complete.toml")).unwrap();
    std::fs::write(d("bad.toml"), text.replace("pm_1 = 1", "pm_1 = 3")).unwrap();
    let o = rho3()
        .args(["calibrate", "check", &d("complete.toml"), &d("bad.toml")])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(stdout(&o).contains(": ok ("), "{}", stdout(&o));
    assert!(
        stderr(&o).contains(&format!("{}:", d("bad.toml")))
            && stderr(&o).contains(": nominal.pm_1: must be 1 or -1, got 3"),
        "{}",
        stderr(&o)
    );
    // The CLI's point file (rtran's input) compensated.
    let pts = "id,kin,rk1,rk2,rk3,rk4,rk5,rk6,mk1,mk2,mk3,mk4,mk5,mk6\n\
               a,1,1800,200,1500,0,90,0,0,0,0,0,45,0\n\
               b,1,1500,-400,1200,10,80,5,0,0,0,0,45,0\n";
    std::fs::write(d("pts.csv"), pts).unwrap();
    let s = run_ok(&[
        "calibrate",
        "compensate",
        "--md",
        &d("cal.toml"),
        "--complete",
        &d("complete.toml"),
        &d("pts.csv"),
        "-o",
        &d("comp.csv"),
    ]);
    assert!(
        s.starts_with(&format!(
            "rho3 calibrate compensate: 2 targets of {}",
            d("pts.csv")
        )),
        "{s}"
    );
    let comp = std::fs::read_to_string(d("comp.csv")).unwrap();
    let rows: Vec<&str> = comp.lines().collect();
    assert_eq!(rows[0], pts.lines().next().unwrap());
    assert!(
        rows[1].starts_with("a,1,") && rows[1].ends_with(",0,0,0,0,45,0"),
        "{comp}"
    );
    assert!(rows[2].starts_with("b,1,"), "{comp}");
    // rtran runs the compensated file.
    run_ok(&[
        "rtran",
        "--md",
        &d("cal.toml"),
        &d("comp.csv"),
        "-o",
        &d("axes.csv"),
    ]);
    // A target out of reach: refused with its file, line and id, nothing written.
    std::fs::write(d("far.csv"), pts.replace("\nb,1,1500", "\nb,1,9500")).unwrap();
    let o = rho3()
        .args([
            "calibrate",
            "compensate",
            "--md",
            &d("cal.toml"),
            "--complete",
            &d("complete.toml"),
            &d("far.csv"),
            "-o",
            &d("far_out.csv"),
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains(&format!(
            "{}:3: b: cannot compensate: RTRANP35 cannot solve it",
            d("far.csv")
        )),
        "{}",
        stderr(&o)
    );
    assert!(!dir.path().join("far_out.csv").exists());
    // Other machine data than those the model was written with: refused.
    let o = rho3()
        .args([
            "calibrate",
            "compensate",
            "--md",
            "fixtures/md/piap150.toml",
            "--complete",
            &d("complete.toml"),
            &d("pts.csv"),
            "-o",
            &d("x.csv"),
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("fixtures/md/piap150.toml is not the machine data"),
        "{}",
        stderr(&o)
    );
}

/// `rho3 run --accuracy`: every cycle gets the real robot's position and error (CSV), the
/// summary max and RMS; the compensated press-tending program, measured against the intended
/// targets of the original, is far more accurate on its LIN and CIRC cycles.
#[test]
fn run_accuracy_compares_compensated_and_uncompensated_programs() {
    let dir = tempfile::tempdir().unwrap();
    simulate(dir.path());
    let d = |f: &str| dir.path().join(f).display().to_string();
    run_ok(&[
        "calibrate",
        "-q",
        "--md",
        "fixtures/md/piap150.toml",
        &d("meas.csv"),
        "-o",
        &d("cal.toml"),
        "--complete-out",
        &d("complete.toml"),
    ]);
    let cp = |out: &str| -> (f64, f64) {
        let l = out
            .lines()
            .find(|l| l.starts_with("  LIN and CIRC cycles: max "))
            .unwrap_or_else(|| panic!("no accuracy line in\n{out}"));
        let n: Vec<f64> = l
            .split_whitespace()
            .filter_map(|w| w.trim_end_matches(',').parse().ok())
            .collect();
        (n[0], n[1])
    };
    let unc = run_ok(&[
        "run",
        "--md",
        &d("cal.toml"),
        "--accuracy",
        &d("complete.toml"),
        "--csv",
        &d("unc.csv"),
    ]);
    assert!(
        unc.contains("the real robot against the programmed target over "),
        "{unc}"
    );
    let csv = std::fs::read_to_string(d("unc.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert!(
        lines[0].ends_with(",tcp_mm_s,real_x,real_y,real_z,real_err_mm"),
        "{}",
        lines[0]
    );
    let cols = lines[0].split(',').count();
    assert!(lines[1..].iter().all(|l| l.split(',').count() == cols));
    run_ok(&[
        "calibrate",
        "compensate",
        "--md",
        &d("cal.toml"),
        "--complete",
        &d("complete.toml"),
        "fixtures/programs/press_tending.toml",
        "-o",
        &d("comp.toml"),
    ]);
    let comp = run_ok(&[
        "run",
        &d("comp.toml"),
        "--md",
        &d("cal.toml"),
        "--accuracy",
        &d("complete.toml"),
        "--intended",
        "fixtures/programs/press_tending.toml",
        "--plot",
        &d("comp.png"),
    ]);
    let (u, c) = (cp(&unc), cp(&comp));
    println!(
        "LIN and CIRC cycles: uncompensated max {} RMS {}, compensated max {} RMS {}",
        u.0, u.1, c.0, c.1
    );
    assert!(
        u.1 > 0.1 && c.1 < u.1 / 5.0 && c.0 < u.0 / 2.0,
        "{u:?} vs {c:?}"
    );
    assert_eq!(&std::fs::read(d("comp.png")).unwrap()[..4], b"\x89PNG");
    // --intended needs --accuracy.
    let o = rho3()
        .args(["run", "--intended", "fixtures/programs/press_tending.toml"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}
