//! `rho3 vtran` and `rho3 rtran` on point files: the round trip, the shared CSV format,
//! failed rows, row-numbered errors for malformed CSV, and the atomic output.

mod common;
use common::{cols, rho3, stderr, stdout, Lcg};
use predicates::prelude::*;

use std::fmt::Write as _;
use std::path::Path;

/// `n` joint vectors away from the singularities (|MK5| >= 15°), for `axes` columns.
fn joints(n: usize, axes: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut g = Lcg(seed);
    (0..n)
        .map(|_| {
            let sign = if g.next(0.0, 1.0) < 0.5 { -1.0 } else { 1.0 };
            let mut v = vec![
                g.next(-150.0, 150.0),
                g.next(-40.0, 50.0),
                g.next(-50.0, 90.0),
                g.next(-170.0, 170.0),
                sign * g.next(15.0, 110.0),
                g.next(-300.0, 300.0),
            ];
            for _ in 6..axes {
                v.push(g.next(-1000.0, 1000.0));
            }
            v
        })
        .collect()
}

fn f(x: f64) -> String {
    format!("{x:?}")
}

/// A VTRAN input: id,kin,mk1..mkN,rk1..rkN with rk = 0.
fn vtran_input(mk: &[Vec<f64>]) -> String {
    let n = mk[0].len();
    let mut s = format!("id,kin,{},{}\n", cols("mk", n), cols("rk", n));
    for (i, v) in mk.iter().enumerate() {
        let _ = write!(s, "p{},1", i + 1);
        for x in v {
            let _ = write!(s, ",{}", f(*x));
        }
        for _ in 0..n {
            s.push_str(",0");
        }
        s.push('\n');
    }
    s
}

/// The fields of a CSV text, header included.
fn rows(text: &str) -> Vec<Vec<String>> {
    text.lines()
        .map(|l| l.split(',').map(String::from).collect())
        .collect()
}

/// Every float field is in the shared format `[-]D.16E[+-]DDD`.
fn is_pascal_float(s: &str) -> bool {
    let b = s.strip_prefix('-').unwrap_or(s).as_bytes();
    b.len() == 23
        && b[0].is_ascii_digit()
        && b[1] == b'.'
        && b[2..18].iter().all(u8::is_ascii_digit)
        && b[18] == b'E'
        && (b[19] == b'+' || b[19] == b'-')
        && b[20..].iter().all(u8::is_ascii_digit)
}

/// Runs `rho3 ARGS... [--md MD] IN -o OUT`; panics unless it succeeds. Returns stderr.
fn run(cmd: &str, md: Option<&str>, input: &Path, output: &Path, quiet: bool) -> String {
    let mut c = rho3();
    c.arg(cmd);
    if let Some(m) = md {
        c.args(["--md", m]);
    }
    if quiet {
        c.arg("-q");
    }
    let o = c.arg(input).arg("-o").arg(output).output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stdout(&o), "", "-o writes nothing to stdout");
    stderr(&o)
}

/// VTRAN, then RTRAN of its result starting `offset` degrees away from the true axes, then
/// VTRAN of the axes found: the pose must come back (axes may differ where the IK finds
/// another solution of the same pose).
fn round_trip(md: Option<&str>, axes: usize, seed: u64, offset: f64) {
    let dir = tempfile::tempdir().unwrap();
    let p = |n: &str| dir.path().join(n);
    let mk = joints(40, axes, seed);
    std::fs::write(p("v_in.csv"), vtran_input(&mk)).unwrap();
    let err = run("vtran", md, &p("v_in.csv"), &p("v_out.csv"), false);
    assert!(
        err.contains("rho3 vtran: 40 rows, 40 ok, 0 failed"),
        "{err}"
    );
    let v = rows(&std::fs::read_to_string(p("v_out.csv")).unwrap());
    assert_eq!(
        v[0].join(","),
        format!("id,trans_err,iter,{}", cols("rk", axes))
    );
    assert_eq!(v.len(), 41);
    for r in &v[1..] {
        assert_eq!((r[1].as_str(), r[2].as_str()), ("0", "0"), "{r:?}");
        assert!(r[3..].iter().all(|x| is_pascal_float(x)), "{r:?}");
    }

    let mut rin = format!("id,kin,{},{}\n", cols("rk", axes), cols("mk", axes));
    for (r, m) in v[1..].iter().zip(&mk) {
        let _ = write!(rin, "{},1,{}", r[0], r[3..].join(","));
        for (k, x) in m.iter().enumerate() {
            let _ = write!(rin, ",{}", f(if k < 6 { x + offset } else { 0.0 }));
        }
        rin.push('\n');
    }
    std::fs::write(p("r_in.csv"), rin).unwrap();
    let err = run("rtran", md, &p("r_in.csv"), &p("r_out.csv"), true);
    assert_eq!(err, "", "-q prints no summary");
    let r = rows(&std::fs::read_to_string(p("r_out.csv")).unwrap());
    assert_eq!(
        r[0].join(","),
        format!("id,trans_err,iter,{}", cols("mk", axes))
    );
    let mut vin2 = format!("id,kin,{},{}\n", cols("mk", axes), cols("rk", axes));
    for row in &r[1..] {
        assert_eq!(row[1], "0", "{row:?}");
        let iter: i32 = row[2].parse().unwrap();
        assert!(iter >= 1, "{row:?}");
        let _ = writeln!(
            vin2,
            "{},1,{},{}",
            row[0],
            row[3..].join(","),
            vec!["0"; axes].join(",")
        );
    }
    std::fs::write(p("v_in2.csv"), vin2).unwrap();
    run("vtran", md, &p("v_in2.csv"), &p("v_out2.csv"), true);

    // The pose is the same: compared by rho3 diff itself (mm and degrees).
    let o = rho3()
        .args(["diff", "--abs", "1e-7"])
        .arg(p("v_out.csv"))
        .arg(p("v_out2.csv"))
        .output()
        .unwrap();
    let s = stdout(&o);
    assert_eq!(o.status.code(), Some(0), "{s}");
    assert!(s.contains("rows: 40 compared, 0 differing"), "{s}");
    assert!(s.ends_with("EQUAL within tolerance\n"), "{s}");
}

#[test]
fn vtran_then_rtran_round_trips_with_the_embedded_default() {
    round_trip(None, 6, 1, 3.0);
}

#[test]
fn vtran_then_rtran_round_trips_with_coupling_base_tool_and_external_axes() {
    // With F4 = 1 the coupled start is twice as far off in θ3: start nearer.
    round_trip(Some("fixtures/md/piap_ext.toml"), 8, 2, 0.5);
    round_trip(Some("fixtures/md/piap150.toml"), 6, 3, 3.0);
}

#[test]
fn failed_rows_keep_their_incoming_values_and_kin_selects_the_slot() {
    let n = 6;
    let z = "0,0,0,0,0,0";
    let input = format!(
        "id,kin,{},{}\n\
         ok,1,10,20,30,40,50,60,{z}\n\
         slot2,2,10,20,30,40,50,60,1,2,3,4,5,6\n\
         k0,0,10,20,30,40,50,60,{z}\n\
         k99,99,10,20,30,40,50,60,{z}\n\
         kbig,1000,10,20,30,40,50,60,{z}\n\
         nan,1,NaN,20,30,40,50,60,{z}\n\
         inf,1,10,+Inf,30,40,50,60,-1.5,2,3,4,5,6\n",
        cols("mk", n),
        cols("rk", n)
    );
    let o = rho3().arg("vtran").write_stdin(input).output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let r = rows(&stdout(&o));
    let codes: Vec<(&str, &str)> = r[1..]
        .iter()
        .map(|r| (r[0].as_str(), r[1].as_str()))
        .collect();
    assert_eq!(
        codes,
        [
            ("ok", "0"),
            ("slot2", "9"),
            ("k0", "8"),
            ("k99", "8"),
            ("kbig", "8"),
            ("nan", "7"),
            ("inf", "7")
        ]
    );
    assert_eq!(
        r[2][3..].join(","),
        "1.0000000000000000E+000,2.0000000000000000E+000,3.0000000000000000E+000,\
         4.0000000000000000E+000,5.0000000000000000E+000,6.0000000000000000E+000"
    );
    assert_eq!(r[7][3], "-1.5000000000000000E+000");
    assert!(stderr(&o)
        .contains("7 rows, 1 ok, 6 failed (TRANS_ERR 7: 2, TRANS_ERR 8: 3, TRANS_ERR 9: 1)"));

    // --kin 2 loads the machine data into slot 2 instead.
    let input = format!(
        "id,kin,{},{}\na,1,{z},{z}\nb,2,5000,0,1000,0,90,0,{z}\n",
        cols("rk", n),
        cols("mk", n)
    );
    let o = rho3()
        .args(["rtran", "--kin", "2", "-"])
        .write_stdin(input)
        .output()
        .unwrap();
    let r = rows(&stdout(&o));
    assert_eq!(
        r[0].join(","),
        format!("id,trans_err,iter,{}", cols("mk", n))
    );
    assert_eq!((r[1][1].as_str(), r[2][1].as_str()), ("9", "2"), "{r:?}");
}

/// Runs `rho3 vtran IN -o OUT` on `text` and returns (stderr, whether OUT exists).
fn vtran_file(text: &str) -> (Option<i32>, String, bool, usize) {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("points.csv");
    std::fs::write(&input, text).unwrap();
    let out = dir.path().join("out.csv");
    let o = rho3()
        .current_dir(dir.path())
        .args(["vtran", "points.csv", "-o", "out.csv"])
        .output()
        .unwrap();
    let files = std::fs::read_dir(dir.path()).unwrap().count();
    (o.status.code(), stderr(&o), Path::new(&out).exists(), files)
}

#[test]
fn malformed_csv_gives_a_row_numbered_error_and_no_output_file() {
    let head = format!("id,kin,{},{}\n", cols("mk", 6), cols("rk", 6));
    let good = "p1,1,0,0,0,0,45,0,0,0,0,0,0,0\n";
    let cases = [
        (
            format!("{head}{good}{good}p3,1,0,0,0,0,45,0,0,0,0,0,0\n"),
            "rho3: points.csv:4: row 3: expected 14 fields, got 13\n".to_string(),
        ),
        (
            format!("{head}{good}p2,1,0,0,abc,0,45,0,0,0,0,0,0,0\n"),
            "rho3: points.csv:3: row 2: column mk3: not a number: `abc`\n".to_string(),
        ),
        (
            format!("{head}p1,1.5,0,0,0,0,45,0,0,0,0,0,0,0\n"),
            "rho3: points.csv:2: row 1: column kin: not an integer: `1.5`\n".to_string(),
        ),
        (
            format!("{head}{good}\np 3,1,0,0,0,0,45,0,0,0,0,0,0,0\n"),
            "rho3: points.csv:4: row 2: column id: not an id token [A-Za-z0-9_.+-]+: `p 3`\n"
                .to_string(),
        ),
        (
            "id,kin,mk1,mk2,mk3,mk4,mk5,mk6,rk1,rk2,rk3,rk4,rk5\n".to_string(),
            "rho3: points.csv:1: header: expected `id,kin,mk1,...,mkN,rk1,...,rkN` with N = 6..20, \
             got `id,kin,mk1,mk2,mk3,mk4,mk5,mk6,rk1,rk2,rk3,rk4,rk5`\n"
                .to_string(),
        ),
        (String::new(), "rho3: points.csv: empty file, no header line\n".to_string()),
    ];
    for (text, want) in cases {
        let (code, err, exists, files) = vtran_file(&text);
        assert_eq!(code, Some(2), "{want}");
        assert_eq!(err, want);
        assert!(!exists, "no output file may be left: {want}");
        assert_eq!(files, 1, "no temporary file may be left: {want}");
    }
}

#[test]
fn joint_ranges_are_reported_on_stderr() {
    let md = "fixtures/md/examples/piap150_limits_joints.toml";
    let input = format!(
        "id,kin,{},{}\nin,1,0,0,0,0,45,0,{z}\nout2,1,0,100,0,0,45,0,{z}\nout15,1,175,0,0,0,130,0,{z}\n",
        cols("mk", 6),
        cols("rk", 6),
        z = "0,0,0,0,0,0"
    );
    rho3()
        .args(["vtran", "-q", "--md", md])
        .write_stdin(input)
        .assert()
        .success()
        .stderr(predicate::eq(format!(
            "joints: 2 of 3 rows outside the [joints] ranges of {md} (axis 1: 1, axis 2: 1, axis 5: 1)\n"
        )));
}

#[test]
fn bad_machine_data_stops_before_any_output() {
    rho3()
        .args(["vtran", "--md", "fixtures/md/invalid/pm_1_two.toml"])
        .write_stdin("id,kin\n")
        .assert()
        .code(2)
        .stdout("")
        .stderr(predicate::str::contains(
            "fixtures/md/invalid/pm_1_two.toml:9:8: robot.pm_1: must be +1 or -1 (PM_1), got 2",
        ));
}

/// `rtran --all --in-limits`: every solution and extra turn inside `[joints]`, each a true
/// solution inside the ranges, nearest first; without `[joints]` a usage error.
#[test]
fn rtran_all_in_limits_lists_the_turns_inside_the_ranges() {
    let md = "fixtures/md/examples/piap150_limits_joints.toml";
    let o = rho3()
        .args([
            "rtran",
            "-q",
            "--all",
            "--in-limits",
            "--md",
            md,
            "fixtures/cli/poses.csv",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let all = rows(&stdout(&o));
    let (min, max) = (
        [-170.0, -60.0, -80.0, -300.0, -120.0, -360.0],
        [170.0, 85.0, 150.0, 300.0, 120.0, 360.0],
    );
    let mut turned = 0;
    for row in &all[1..] {
        let n: usize = row[3].parse().unwrap();
        if n == 0 || row[1] != "0" {
            continue;
        }
        let mk: Vec<f64> = row[17..23].iter().map(|x| x.parse().unwrap()).collect();
        for k in 0..6 {
            assert!(
                mk[k] >= min[k] && mk[k] <= max[k],
                "{}: A{} = {}",
                row[0],
                k + 1,
                mk[k]
            );
        }
        turned += mk.iter().any(|x| x.abs() > 180.0) as usize;
    }
    assert!(turned > 0, "no extra turn listed: {all:?}");
    let o = rho3()
        .args([
            "rtran",
            "-q",
            "--all",
            "--in-limits",
            "fixtures/cli/poses.csv",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        stderr(&o),
        "rho3: --in-limits: <embedded piap120.toml> has no [joints] ranges\n"
    );
}

/// `rtran --all`: one row per solution, nearest first, the first one what plain `rtran`
/// returns, each a true solution; `--cfg` finds every configuration `--all` lists and gives
/// TRANS_ERR 15 for one the pose lacks.
#[test]
fn rtran_all_and_cfg() {
    let dir = tempfile::tempdir().unwrap();
    let p = |n: &str| dir.path().join(n);
    let mk = joints(12, 6, 77);
    std::fs::write(p("v_in.csv"), vtran_input(&mk)).unwrap();
    run("vtran", None, &p("v_in.csv"), &p("v_out.csv"), true);
    let v = rows(&std::fs::read_to_string(p("v_out.csv")).unwrap());
    // Old axes 30° away from the generating ones.
    let mut rin = format!("id,kin,{},{}\n", cols("rk", 6), cols("mk", 6));
    for (r, m) in v[1..].iter().zip(&mk) {
        let _ = write!(rin, "{},1,{}", r[0], r[3..].join(","));
        for x in m {
            let _ = write!(rin, ",{}", f(x + 30.0));
        }
        rin.push('\n');
    }
    std::fs::write(p("r_in.csv"), &rin).unwrap();
    run("rtran", None, &p("r_in.csv"), &p("nearest.csv"), true);
    let nearest = rows(&std::fs::read_to_string(p("nearest.csv")).unwrap());
    let o = rho3()
        .args(["rtran", "--all", "-q"])
        .arg(p("r_in.csv"))
        .arg("-o")
        .arg(p("all.csv"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let all = rows(&std::fs::read_to_string(p("all.csv")).unwrap());
    assert_eq!(
        all[0].join(","),
        format!(
            "id,trans_err,iter,n,rank,cfg,back,below,wrist_neg,index,kuka_s,kuka_t,abb_cfx,\
             abb_cf1,abb_cf4,abb_cf6,free,{}",
            cols("mk", 6)
        )
    );
    let mut vin = format!("id,kin,{},{}\n", cols("mk", 6), cols("rk", 6));
    let mut labels = Vec::new();
    for row in &all[1..] {
        let (id, rank) = row[0].rsplit_once('.').unwrap();
        let n: usize = row[3].parse().unwrap();
        assert!(n >= 2 && n % 2 == 0, "{row:?}");
        assert_eq!(row[4], rank);
        if rank == "0" {
            let near = nearest.iter().find(|r| r[0] == id).unwrap();
            for k in 0..6 {
                let (a, b): (f64, f64) =
                    (row[17 + k].parse().unwrap(), near[3 + k].parse().unwrap());
                assert!(
                    (a - b).abs() < 1e-7,
                    "{id} axis {}: --all {a} vs rtran {b}",
                    k + 1
                );
            }
        }
        let _ = writeln!(vin, "{},1,{},0,0,0,0,0,0", row[0], row[17..23].join(","));
        let flags = ["front", "back"][row[6].parse::<usize>().unwrap()].to_string()
            + ","
            + ["up", "down"][row[7].parse::<usize>().unwrap()]
            + ","
            + ["pos", "neg"][row[8].parse::<usize>().unwrap()]
            + ","
            + &row[9];
        // KUKA's Turn bits are the signs of the axes.
        let turn: u8 = row[11].parse().unwrap();
        for k in 0..6 {
            let neg = row[17 + k].parse::<f64>().unwrap() < 0.0;
            assert_eq!(
                turn & (1 << k) != 0,
                neg,
                "{}: turn {turn} axis {}",
                row[0],
                k + 1
            );
        }
        labels.push((id.to_string(), flags, row[17..23].to_vec()));
    }
    // Every solution is one: VTRAN gives the pose back.
    std::fs::write(p("back_in.csv"), vin).unwrap();
    run("vtran", None, &p("back_in.csv"), &p("back.csv"), true);
    let back = rows(&std::fs::read_to_string(p("back.csv")).unwrap());
    for row in &back[1..] {
        let id = row[0].rsplit_once('.').unwrap().0;
        let want = v.iter().find(|r| r[0] == id).unwrap();
        for k in 0..3 {
            let (a, b): (f64, f64) = (row[3 + k].parse().unwrap(), want[3 + k].parse().unwrap());
            assert!((a - b).abs() < 1e-8, "{}: {a} vs {b}", row[0]);
        }
    }
    // --cfg finds each listed configuration: the same axes.
    for (id, label, axes) in labels.iter().take(40) {
        let one: String = rin
            .lines()
            .take(1)
            .chain(rin.lines().filter(|l| l.starts_with(&format!("{id},"))))
            .map(|l| format!("{l}\n"))
            .collect();
        std::fs::write(p("one.csv"), one).unwrap();
        let o = rho3()
            .args(["rtran", "-q", "--cfg", label])
            .arg(p("one.csv"))
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let r = rows(&stdout(&o));
        assert_eq!(r[1][1], "0", "{id} {label}: {:?}", r[1]);
        for k in 0..6 {
            let (a, b): (f64, f64) = (r[1][3 + k].parse().unwrap(), axes[k].parse().unwrap());
            assert!(
                (a - b).abs() < 1e-7,
                "{id} {label} axis {}: {a} vs {b}",
                k + 1
            );
        }
    }
    // A configuration no pose of the file has in branch 9: TRANS_ERR 15, MK untouched.
    let o = rho3()
        .args(["rtran", "-q", "--cfg", "front,up,pos,9"])
        .arg(p("r_in.csv"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    for (row, inp) in rows(&stdout(&o))[1..].iter().zip(rows(&rin)[1..].iter()) {
        assert_eq!(row[1], "15", "{row:?}");
        for k in 0..6 {
            let (a, b): (f64, f64) = (row[3 + k].parse().unwrap(), inp[8 + k].parse().unwrap());
            assert_eq!(a, b);
        }
    }
    // A malformed label is a usage error.
    rho3()
        .args(["rtran", "--cfg", "sideways"])
        .arg(p("r_in.csv"))
        .assert()
        .code(2)
        .stderr(predicate::str::contains("is no configuration"));
}
