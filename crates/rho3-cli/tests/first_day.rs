//! The command line on its first day (issue 15, part B): each item as a new user tries it.

mod common;
use common::{rho3, stderr, stdout};

const LIN: [&str; 5] = [
    "lin",
    "--from-axes",
    "0,0,0,-90,90,0",
    "--to",
    "1200,600,1000,30,10,180",
];

#[test]
fn b1_one_point_without_a_file_and_rtran_reads_vtrans_output() {
    let out = rho3()
        .args(["vtran", "--axes", "0,10,-10,0,45,0"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let s = stdout(&out);
    assert_eq!(
        s.lines().next(),
        Some("id,trans_err,iter,rk1,rk2,rk3,rk4,rk5,rk6"),
        "{s}"
    );
    assert!(
        s.contains("\npoint,0,0,3.5147186257614294E+001,1.2654517819406444E+003,"),
        "{s}"
    );
    assert_eq!(stderr(&out), "");
    // vtran's output is rtran's input.
    let back = rho3().arg("rtran").write_stdin(s).output().unwrap();
    assert_eq!(back.status.code(), Some(0), "{}", stderr(&back));
    let row: Vec<f64> = stdout(&back)
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .skip(3)
        .map(|x| x.parse().unwrap())
        .collect();
    for (got, want) in row.iter().zip([0.0, 10.0, -10.0, 0.0, 45.0, 0.0]) {
        assert!((got - want).abs() < 1e-9, "{row:?}");
    }
    // One pose, nearest the given old axes; a pose out of reach exits 1 with one message.
    let out = rho3()
        .args([
            "rtran",
            "--pose",
            "35.147186257614294,1265.4517819406444,1173.5289159640392,45,0,-90",
        ])
        .args(["--old", "2,12,-8,2,47,2"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stdout(&out).contains("\npoint,0,"), "{}", stdout(&out));
    let out = rho3()
        .args(["rtran", "--pose", "5000,0,1000,0,90,0"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(
        stderr(&out),
        "rho3: <command line>: TRANS_ERR 2: RTRAN: wrist point beyond the arm's reach\n"
    );
    // A terminal gets fixed decimals: `readable` in cmd_trafo.rs, unit-tested there.
}

#[test]
fn b2_every_output_path_is_checked_before_any_work_and_written_all_or_none() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir(d.join("adir")).unwrap();
    let out = rho3()
        .current_dir(d)
        .args(["run", "--csv", "adir"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(stdout(&out), "", "nothing runs before the check");
    assert_eq!(stderr(&out), "rho3: adir: is a directory\n");
    let out = rho3()
        .current_dir(d)
        .args(["run", "--csv", "ok.csv", "--plot", "nodir/x.png"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        stderr(&out),
        "rho3: nodir/x.png: directory nodir does not exist\n"
    );
    assert!(!d.join("ok.csv").exists(), "all outputs or none");
    let out = rho3()
        .current_dir(d)
        .args(["vtran", "--axes", "0,0,0,0,45,0", "-o", "nodir/rk.csv"])
        .output()
        .unwrap();
    assert_eq!(
        stderr(&out),
        "rho3: nodir/rk.csv: directory nodir does not exist\n"
    );
    let out = rho3()
        .current_dir(d)
        .args([
            "calibrate",
            "--md",
            "x.toml",
            "m.csv",
            "-o",
            "c.toml",
            "--report",
            "nodir/r.md",
        ])
        .output()
        .unwrap();
    assert_eq!(
        stderr(&out),
        "rho3: nodir/r.md: directory nodir does not exist\n"
    );
    assert_eq!(
        std::fs::read_dir(d).unwrap().count(),
        1,
        "no temporary file left"
    );
}

#[test]
fn b3_negative_numbers_are_values_and_meet_their_range() {
    let out = rho3().args(LIN).args(["--speed", "-5"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        stderr(&out),
        "rho3: --speed must be a finite number > 0, got -5\n"
    );
    let out = rho3().args(LIN).args(["--ipo-ms", "-1"]).output().unwrap();
    assert_eq!(stderr(&out), "rho3: --ipo-ms must be 0.1 to 100, got -1\n");
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.csv");
    std::fs::write(&a, "id,x\np,1\n").unwrap();
    let out = rho3()
        .args(["diff", "--abs", "-1"])
        .arg(&a)
        .arg(&a)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        stderr(&out),
        "rho3: --abs -1: the tolerance must be a finite number >= 0\n"
    );
}

#[test]
fn b4_one_meaning_per_flag_and_one_exit_code_story() {
    let help = stdout(&rho3().arg("--help").output().unwrap());
    assert!(help.contains("`run`, `lin` or `circ` stopped"), "{help}");
    assert!(help.contains("-q, --quiet"), "{help}");
    let lin = stdout(&rho3().args(["lin", "--help"]).output().unwrap());
    assert!(
        lin.contains("One of --from and --from-axes is required"),
        "{lin}"
    );
    assert!(lin.contains("IPO cycle (ms), 0.1 to 100"), "{lin}");
    let f = |x: f64| rho3_md::tree::fmt_num(x);
    assert_eq!(
        format!(
            "{} to {}",
            f(rho3_t35::timelaw::IPO_MIN_S * 1e3),
            f(rho3_t35::timelaw::IPO_MAX_S * 1e3)
        ),
        "0.1 to 100",
        "the help text states the core's IPO range"
    );
    let out = rho3()
        .args(["lin", "--to", "1200,600,1000,30,10,180"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    // -q: no summary, the same everywhere.
    for args in [
        &["run", "-q"][..],
        &["vtran", "-q", "--axes", "0,0,0,0,45,0", "-o", "-"][..],
    ] {
        let out = rho3().args(args).output().unwrap();
        assert_eq!(stderr(&out), "", "{args:?}");
    }
    assert_eq!(stdout(&rho3().args(["run", "-q"]).output().unwrap()), "");
}

#[test]
fn b5_messages_name_axes_and_md_show_prints_every_section() {
    let out = rho3()
        .args([
            "md",
            "check",
            "fixtures/md/invalid/dynamics_zero_speed.toml",
        ])
        .output()
        .unwrap();
    assert!(
        stderr(&out).contains("dynamics.speed_deg_s[3] (A4): must be a finite limit > 0"),
        "{}",
        stderr(&out)
    );
    let s = stdout(
        &rho3()
            .args([
                "md",
                "show",
                "fixtures/md/examples/piap150_limits_joints.toml",
            ])
            .output()
            .unwrap(),
    );
    for want in [
        "[dynamics] speed_deg_s",
        "(default)",
        "[joints] min_deg A1..A6",
        "[limits] max_iter",
        "[zero] offset_deg",
    ] {
        assert!(s.contains(want), "{want} missing in\n{s}");
    }
    assert!(!s.contains("E+00"), "readable numbers:\n{s}");
}

#[test]
fn b6_a_run_that_stops_before_its_first_cycle_prints_one_message_and_draws_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("e.png");
    let out = rho3()
        .args([
            "lin",
            "--from",
            "5000,0,1000,0,90,0",
            "--to",
            "1200,600,1000,30,10,180",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        stderr(&out),
        "rho3: --from: the pose has no solution: TRANS_ERR 2: RTRAN: wrist point beyond the arm's reach\n"
    );
    let out = rho3()
        .args([
            "circ",
            "--from-axes",
            "0,0,0,-90,90,0",
            "--via",
            "0,1430,1311.0000001",
        ])
        .args(["--to", "0,1430,1311,90,0,180", "--plot"])
        .arg(&png)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(stdout(&out), "");
    let e = stderr(&out);
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(
        e.starts_with(
            "rho3: <command line>: move 1: CIRC: two of start, auxiliary and end point coincide"
        ),
        "{e}"
    );
    assert!(e.ends_with("(no cycle ran, nothing written)\n"), "{e}");
    assert!(!png.exists());
}
