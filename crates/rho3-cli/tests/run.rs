//! `rho3 run`, `rho3 lin`, `rho3 circ`: the summary, exit status, CSV, plot and the errors of a
//! bad program file.

mod common;
use common::{rho3, stderr, stdout};

#[test]
fn run_without_arguments_runs_the_embedded_program_and_prints_the_summary() {
    let out = rho3().args(["run"]).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let s = stdout(&out);
    assert!(s.starts_with("rho3 run: press tending (PIAP 120 kg) (<embedded press_tending.toml>) on <embedded piap120.toml>, IPO 12 ms, trapezoid\n"), "{s}");
    for want in [
        "swing to the press",
        "total: 9 moves, ",
        "peak axis speed vs limit (deg/s):  A1 ",
        "compute per cycle (DF + RTRANP35 + axis checks, CP cycles): median ",
        "one VTRANP35 call, same run: median ",
        "result: complete",
    ] {
        assert!(s.contains(want), "missing {want:?} in\n{s}");
    }
    assert_eq!(stderr(&out), "");
}

#[test]
fn the_same_program_twice_gives_byte_identical_csv_that_rho3_diff_accepts() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a.csv"), dir.path().join("b.csv"));
    for p in [&a, &b] {
        let out = rho3().args(["run", "-q", "--csv"]).arg(p).output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    }
    let (ta, tb) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    assert!(ta == tb, "two runs differ");
    let text = String::from_utf8(ta).unwrap();
    let header = text.lines().next().unwrap();
    assert!(header.starts_with("id,move,k,t_s,r,mk1,"), "{header}");
    assert!(
        header.ends_with(",rk6,trans_err,iter,dev_mm,dev_deg,tcp_mm_s"),
        "{header}"
    );
    // The blended run: 779 cycles and the start.
    assert_eq!(text.lines().count(), 781);
    let out = rho3().arg("diff").arg(&a).arg(&b).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stdout(&out));
    assert!(stdout(&out).contains("EQUAL"));
}

#[test]
fn the_options_of_run_change_the_program_and_no_approx_gives_the_exact_stop_run() {
    let dir = tempfile::tempdir().unwrap();
    let exact = dir.path().join("exact.csv");
    let out = rho3()
        .args(["run", "-q", "--no-approx", "--csv"])
        .arg(&exact)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    // The exact-stop run of before blending: 928 cycles and the start.
    assert_eq!(
        std::fs::read_to_string(&exact).unwrap().lines().count(),
        930
    );
    let out = rho3()
        .args([
            "run",
            "--override",
            "50",
            "--ipo-ms",
            "4",
            "--profile",
            "scurve",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let s = stdout(&out);
    assert!(s.starts_with("rho3 run: press tending (PIAP 120 kg) (<embedded press_tending.toml>) on <embedded piap120.toml>, IPO 4 ms, S-curve\n"), "{s}");
    for (args, want) in [
        (
            ["--override", "0"],
            "rho3: --override must be in 0 < x <= 100, got 0\n",
        ),
        (
            ["--ipo-ms", "500"],
            "rho3: --ipo-ms must be 0.1 to 100, got 500\n",
        ),
    ] {
        let out = rho3().arg("run").args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(2));
        assert_eq!(stderr(&out), want);
    }
}

#[test]
fn a_program_on_standard_input_runs_and_its_messages_name_stdin() {
    let text = rho3_motion::program::PRESS_TENDING_TOML;
    let out = rho3()
        .args(["run", "-q", "-"])
        .write_stdin(text)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let out = rho3()
        .args(["run", "-"])
        .write_stdin("[program]\nname = \"t\"\n[start]\naxes_deg = [0, 0, 0, 0, 90, 0]\n[[move]]\ntype = \"lin\"\nto = [1, 2, 3, 0, 0, 0]\nzone = \"z7\"\n")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let e = stderr(&out);
    assert!(
        e.starts_with(
            "rho3: <stdin>:8:8: move[1].zone: must be fine or one of ABB's zones z0, z1, z5,"
        ),
        "{e}"
    );
}

#[test]
fn a_bad_program_file_exits_2_with_file_line_key_messages() {
    let out = rho3()
        .args(["run", "fixtures/programs/invalid/bad_move.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(stdout(&out), "");
    let f = "fixtures/programs/invalid/bad_move.toml";
    assert_eq!(
        stderr(&out),
        format!(
            "rho3: {f}:10:6: move[1].to: must be an array of 6 numbers (X, Y, Z mm, O, A, T deg), got an array of 5 elements\n\
             rho3: {f}:11:14: move[1].speed_mm_s: must be a finite number > 0, got -100\n\
             rho3: {f}:13:1: move[2].via: required key is missing\n\
             rho3: {f}:16:7: move[2].ori: must be one of path, var, constant, joint, got \"sideways\"\n"
        )
    );
    let out = rho3()
        .args(["run", "fixtures/programs/none.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).starts_with("rho3: fixtures/programs/none.toml: cannot read: "));
}

#[test]
fn lin_and_circ_from_the_command_line() {
    let out = rho3()
        .args([
            "lin",
            "--from-axes",
            "0,0,0,-90,90,0",
            "--to",
            "1200,600,1000,30,10,180",
        ])
        .args(["--speed", "800", "--ipo-ms", "4"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stdout(&out).contains("lin/var"), "{}", stdout(&out));
    assert!(stdout(&out).contains("IPO 4 ms"));
    let out = rho3()
        .args([
            "circ",
            "--from",
            "0,1430,1311,90,0,180",
            "--via",
            "700,1300,1200",
        ])
        .args(["--to", "1200,600,1000,30,10,180", "--profile", "scurve"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stdout(&out).contains("circ/path"), "{}", stdout(&out));
    assert!(stdout(&out).contains("S-curve"));
    // Colinear points: the move cannot be planned (a stop, exit 1).
    let out = rho3()
        .args([
            "circ",
            "--from-axes",
            "0,0,0,-90,90,0",
            "--via",
            "0,1430,1311.0000001",
        ])
        .args(["--to", "0,1430,1311,90,0,180"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("CIRC: two of start, auxiliary and end point coincide"),
        "{}",
        stderr(&out)
    );
    let out = rho3()
        .args(["lin", "--from-axes", "0,0,0,0,0,0", "--to", "1,2,3"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = rho3()
        .args([
            "lin",
            "--from-axes",
            "0,0,0,-90,90,0",
            "--to",
            "1200,600,1000,30,10,180",
            "--ori",
            "path",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(stderr(&out), "rho3: --ori path is for `rho3 circ` only\n");
}

#[test]
fn a_stop_exits_1_names_the_axis_and_still_writes_the_csv() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, md) = (dir.path().join("stop.csv"), dir.path().join("slow.toml"));
    let text = std::fs::read_to_string(common::root().join("fixtures/md/piap120.toml")).unwrap();
    std::fs::write(
        &md,
        format!("{text}\n[dynamics]\nspeed_deg_s = [20, 115, 120, 280, 250, 350]\n"),
    )
    .unwrap();
    let out = rho3()
        .args([
            "lin",
            "--from-axes",
            "0,0,0,-90,90,0",
            "--to",
            "1200,600,1000,30,10,180",
        ])
        .arg("--md")
        .arg(&md)
        .arg("--csv")
        .arg(&csv)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let err = stderr(&out);
    assert!(
        err.starts_with("rho3: <command line>: move 1: axis speed exceeded A1: "),
        "{err}"
    );
    assert!(err.contains(" deg/s > 20 deg/s at cycle "), "{err}");
    assert!(stdout(&out).contains("result: STOPPED in move 1: axis speed exceeded A1"));
    let rows = std::fs::read_to_string(&csv).unwrap().lines().count();
    assert!(
        rows > 3,
        "the cycles up to the stop are written: {rows} lines"
    );
}

#[test]
fn plot_writes_png_and_svg() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["p.png", "p.svg"] {
        let p = dir.path().join(name);
        let out = rho3()
            .args(["run", "-q", "--plot"])
            .arg(&p)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        let bytes = std::fs::read(&p).unwrap();
        assert!(bytes.len() > 50_000, "{name}: {} bytes", bytes.len());
        if name.ends_with("png") {
            assert_eq!(&bytes[1..4], b"PNG");
        } else {
            let t = String::from_utf8(bytes).unwrap();
            assert!(t.contains("<svg") && t.contains("Axis speeds"));
        }
    }
    let out = rho3()
        .args(["run", "-q", "--plot", "x.pdf"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}
