//! `rho3 diff`: tolerances, angles modulo 360, code and iter columns, id matching, the
//! report, and exit statuses 0 / 1 / 2.

mod common;
use common::{rho3, stderr, stdout};

use std::path::PathBuf;

const HEAD: &str = "id,trans_err,iter,rk1,rk2,rk3,rk4,rk5,rk6";

fn row(id: &str, err: i32, iter: i32, v: [f64; 6]) -> String {
    let f: Vec<String> = v.iter().map(|x| format!("{x:.16E}")).collect();
    format!("{id},{err},{iter},{}\n", f.join(","))
}

fn base_rows() -> Vec<(String, i32, i32, [f64; 6])> {
    (1..=5)
        .map(|i| {
            let x = i as f64;
            (
                format!("p{i}"),
                0,
                4,
                [
                    100.0 * x,
                    -50.0 * x,
                    1000.0 + x,
                    10.0 * x,
                    -20.0 * x,
                    30.0 * x,
                ],
            )
        })
        .collect()
}

struct Files {
    _dir: tempfile::TempDir,
    a: PathBuf,
    b: PathBuf,
}

fn files(a: &str, b: &str) -> Files {
    let dir = tempfile::tempdir().unwrap();
    let (pa, pb) = (dir.path().join("a.csv"), dir.path().join("b.csv"));
    std::fs::write(&pa, a).unwrap();
    std::fs::write(&pb, b).unwrap();
    Files {
        _dir: dir,
        a: pa,
        b: pb,
    }
}

fn text(rows: &[(String, i32, i32, [f64; 6])]) -> String {
    let mut s = format!("{HEAD}\n");
    for (id, e, it, v) in rows {
        s.push_str(&row(id, *e, *it, *v));
    }
    s
}

fn diff(f: &Files, extra: &[&str]) -> (Option<i32>, String, String) {
    let o = rho3()
        .arg("diff")
        .args(extra)
        .arg(&f.a)
        .arg(&f.b)
        .output()
        .unwrap();
    (o.status.code(), stdout(&o), stderr(&o))
}

#[test]
fn identical_files_are_equal() {
    let t = text(&base_rows());
    let f = files(&t, &t);
    let (code, out, _) = diff(&f, &[]);
    assert_eq!(code, Some(0), "{out}");
    assert!(out.contains("rows matched by id"), "{out}");
    assert!(
        out.contains("rows: 5 compared, 0 differing, 0 only in A, 0 only in B"),
        "{out}"
    );
    assert!(out.ends_with("EQUAL within tolerance\n"), "{out}");
}

#[test]
fn a_planted_1e_6_difference_fails_at_abs_1e_9_and_passes_at_1e_5() {
    let a = base_rows();
    let mut b = a.clone();
    b[2].3[1] += 1e-6;
    let f = files(&text(&a), &text(&b));
    let (code, out, _) = diff(&f, &["--abs", "1e-9"]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("rows: 5 compared, 1 differing"), "{out}");
    let rk2 = out.lines().find(|l| l.starts_with("rk2 ")).unwrap();
    assert!(rk2.contains("abs 1e-9"), "{rk2}");
    assert!(
        rk2.contains(" p3 "),
        "the row of the maximum is named: {rk2}"
    );
    assert!(
        rk2.contains("1.0000e-06") || rk2.contains("9.9999e-07"),
        "{rk2}"
    );
    assert!(
        out.contains("first 1 of 1 differing rows (A | B):"),
        "{out}"
    );
    assert!(out.contains("  id p3 ("), "{out}");
    assert!(out.contains("DIFFERENT: 1 of 5 rows differ"), "{out}");
    // The default tolerance is abs 1e-9 as well.
    assert_eq!(diff(&f, &[]).0, Some(1));
    assert_eq!(diff(&f, &["--abs", "1e-5"]).0, Some(0));
    // Relative: 1e-6 / 150 ≈ 6.7e-9.
    assert_eq!(diff(&f, &["--rel", "1e-8"]).0, Some(0));
    assert_eq!(diff(&f, &["--rel", "1e-9"]).0, Some(1));
    // Either test passes by default; --strict needs both.
    assert_eq!(diff(&f, &["--abs", "1e-9", "--rel", "1e-8"]).0, Some(0));
    assert_eq!(
        diff(&f, &["--abs", "1e-9", "--rel", "1e-8", "--strict"]).0,
        Some(1)
    );
    // A column's own tolerance.
    assert_eq!(diff(&f, &["--col", "rk2=abs:1e-5"]).0, Some(0));
    assert_eq!(diff(&f, &["--col", "rk1=abs:1e-5"]).0, Some(1));
    assert_eq!(diff(&f, &["--ignore", "rk2"]).0, Some(0));
}

#[test]
fn angles_compare_modulo_360() {
    let mut a = base_rows();
    let mut b = a.clone();
    a[0].3[3] = 179.9999999999;
    b[0].3[3] = -180.0000000001;
    a[1].3[5] = 360.0 + 10.0;
    b[1].3[5] = 10.0;
    let f = files(&text(&a), &text(&b));
    let (code, out, _) = diff(&f, &["--abs", "1e-9"]);
    assert_eq!(code, Some(0), "{out}");
    assert!(
        out.lines()
            .any(|l| l.starts_with("rk4 ") && l.contains("angle")),
        "{out}"
    );
    // The same numbers in a number column differ.
    let swap = |t: String| t.replace(HEAD, "id,trans_err,iter,rk1,rk2,rk3,x4,rk5,x6");
    let f = files(&swap(text(&a)), &swap(text(&b)));
    assert_eq!(diff(&f, &[]).0, Some(1));
    assert_eq!(diff(&f, &["--angle", "x4,x6"]).0, Some(0));
}

#[test]
fn trans_err_0_vs_2_is_a_difference_and_iter_is_informational() {
    let a = base_rows();
    let mut b = a.clone();
    b[4].1 = 2;
    let f = files(&text(&a), &text(&b));
    let (code, out, _) = diff(&f, &["--abs", "1"]);
    assert_eq!(code, Some(1), "{out}");
    let te = out.lines().find(|l| l.starts_with("trans_err ")).unwrap();
    assert!(
        te.contains("code") && te.contains("exact") && te.contains(" p5 "),
        "{te}"
    );
    assert!(out.contains("  id p5 ("), "{out}");

    let mut b = a.clone();
    b[1].2 = 9;
    let f = files(&text(&a), &text(&b));
    let (code, out, _) = diff(&f, &[]);
    assert_eq!(code, Some(0), "{out}");
    assert!(
        out.contains("iter differs in 1 row(s): informational"),
        "{out}"
    );
    assert_eq!(diff(&f, &["--strict-iter"]).0, Some(1));
    assert_eq!(
        diff(&f, &["--strict-iter", "--col", "iter=abs:5"]).0,
        Some(0)
    );
}

#[test]
fn rows_are_matched_by_id_and_missing_ids_are_differences() {
    let a = base_rows();
    let mut b = a.clone();
    b.reverse();
    let f = files(&text(&a), &text(&b));
    assert_eq!(diff(&f, &[]).0, Some(0), "order does not matter");

    let mut b = a.clone();
    b.remove(1);
    b.push(("q9".into(), 0, 0, [0.0; 6]));
    let f = files(&text(&a), &text(&b));
    let (code, out, _) = diff(&f, &[]);
    assert_eq!(code, Some(1), "{out}");
    assert!(
        out.contains("rows: 4 compared, 0 differing, 1 only in A, 1 only in B"),
        "{out}"
    );
    assert!(
        out.contains("rows only in A (")
            && out.contains("a.csv): 1, first 1:")
            && out.contains("  id p2 ("),
        "{out}"
    );
    assert!(out.contains("  id q9 ("), "{out}");
    assert!(out.contains("DIFFERENT: 2 row(s) unmatched"), "{out}");
}

#[test]
fn without_ids_rows_are_matched_by_number() {
    let a = "x,y\n1,2\n3,4\n";
    let f = files(a, "x,y\n1,2\n3,4.5\n5,6\n");
    let (code, out, _) = diff(&f, &[]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("rows matched by row number"), "{out}");
    assert!(
        out.contains("rows: 2 compared, 1 differing, 0 only in A, 1 only in B"),
        "{out}"
    );
    assert!(out.contains("  row 2 ("), "{out}");
}

#[test]
fn nan_equals_nan_and_infinities_by_sign() {
    let f = files(
        "id,v\na,NaN\nb,Inf\nc,-inf\n",
        "id,v\na,Nan\nb,+Inf\nc,-Inf\n",
    );
    assert_eq!(diff(&f, &[]).0, Some(0));
    let f = files("id,v\na,NaN\n", "id,v\na,1\n");
    assert_eq!(diff(&f, &["--abs", "1e9"]).0, Some(1));
    let f = files("id,v\na,Inf\n", "id,v\na,-Inf\n");
    assert_eq!(diff(&f, &[]).0, Some(1));
}

#[test]
fn columns_missing_on_one_side_are_differences() {
    let f = files("id,a,b\nx,1,2\n", "id,a\nx,1\n");
    let (code, out, _) = diff(&f, &[]);
    assert_eq!(code, Some(1));
    assert!(out.contains("columns only in A: b"), "{out}");
}

#[test]
fn errors_exit_2() {
    let f = files("id,v\na,1\nb\n", "id,v\na,1\nb,2\n");
    let (code, _, err) = diff(&f, &[]);
    assert_eq!(code, Some(2));
    assert!(
        err.contains("a.csv:3: row 2: expected 2 fields, got 1"),
        "{err}"
    );
    let f = files("id,v\na,zz\n", "id,v\na,1\n");
    let (code, _, err) = diff(&f, &[]);
    assert_eq!(code, Some(2));
    assert!(
        err.contains("a.csv:2: row 1: column v: not a number: `zz`"),
        "{err}"
    );
    let f = files("id,v\na,1\na,2\n", "id,v\na,1\n");
    let (code, _, err) = diff(&f, &[]);
    assert_eq!(code, Some(2));
    assert!(err.contains("a.csv:3: row 2: duplicate id `a`"), "{err}");
    let f = files("id,v\na,1\n", "id,v\na,1\n");
    let (code, _, err) = diff(&f, &["--col", "w=abs:1"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("no column `w`"), "{err}");
    assert_eq!(diff(&f, &["--col", "v=abs"]).0, Some(2));
    assert_eq!(diff(&f, &["--abs", "-1"]).0, Some(2));
    let o = rho3()
        .args(["diff", "/nonexistent/a.csv", "/nonexistent/b.csv"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn show_limits_the_rows_listed() {
    let a = base_rows();
    let b: Vec<_> = a
        .iter()
        .cloned()
        .map(|mut r| {
            r.3[0] += 1.0;
            r
        })
        .collect();
    let f = files(&text(&a), &text(&b));
    let (code, out, _) = diff(&f, &["--show", "2"]);
    assert_eq!(code, Some(1));
    assert!(out.contains("first 2 of 5 differing rows"), "{out}");
    assert_eq!(out.matches("  id p").count(), 2, "{out}");
}
