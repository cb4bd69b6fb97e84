//! The golden tests: every case of `fixtures/golden/` (written by the Pascal reference,
//! `make -C pascal_ref golden`) run through the Rust core.
//!
//! For every golden file `<md>_<mode>.csv` the machine data `fixtures/md/<md>.toml` is loaded
//! into KIN 1 (`TTRAN::t35` and its fields, `trafo_init35`, `set_limits`, `set_zero_offsets`),
//! and every row of `fixtures/points/<md>_<mode>.csv` is run through `T35::vtranp35` / `T35::rtranp35`:
//!
//! - `trans_err` must be identical;
//! - on failure the output must equal the incoming array, in the golden file and in Rust;
//! - on success every number must agree within [`TOL`] (mm or degrees; the O, A, T columns of
//!   VTRAN modulo 360°, the MK columns plainly), and copied external axes exactly;
//! - the RTRAN iteration counts must agree on at least [`ITER_AGREEMENT`] of the cases.
//!
//! For every `<md>_all.csv` (RTRANP35_ALL, `t35_golden all`) every pose goes through
//! `T35::rtranp35_all`: the same `trans_err`, the same number of solutions in the same order
//! (nearest first), the same configuration bytes, and every axis within [`TOL`].
//!
//! Every run prints (use `--nocapture`) the maximum deviation per column and per category and
//! the iteration-count agreement; a failure prints the case id, the column, the expected
//! (Pascal) and the actual (Rust) value.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use rho3_t35::consts::{DEG_TO_RAD, RAD_TO_DEG};
use rho3_t35::frame::{oat_from_rot, rot_zxz};
use rho3_t35::{Limits, RtranPath, REALFELD, T35, TTRAN};
use rho3_t35_tests::csv::{self, fmt_f64, parse_f64};
use rho3_t35_tests::md::{self, Md, ToolOri};
use rho3_t35_tests::repo_root;

/// Largest deviation allowed between the Pascal reference and the core (mm or degrees).
const TOL: f64 = 1e-9;
/// Share of RTRAN cases whose iteration counts must agree. The counts are informational:
/// after a fallback to every solution they add the Newton evaluations of every polished
/// root, whose closed-form starts have position residuals near `TOL_POS`, so the x87 and
/// libm roundings move them by ±1 on about 1 % of the far-start cases and on 13 % of the
/// `w5z` cases (θ5 = 0 exactly). The fast path alone agreed on 99.99 %; a porting error
/// of it shows on nearly every row.
const ITER_AGREEMENT: f64 = 0.98;
/// Fewest cases a point file must have (issue 3).
const MIN_ROWS: usize = 5000;

/// The machine data into KIN 1 of a fresh module, as the Pascal driver does.
fn install(m: &Md) -> T35 {
    let d = Limits::default();
    let lim = Limits {
        tol_pos: m.limits[0].unwrap_or(d.tol_pos),
        eps_wrist: m.limits[1].unwrap_or(d.eps_wrist),
        eps_axis1: m.limits[2].unwrap_or(d.eps_axis1),
        eps_axis2: m.limits[3].unwrap_or(d.eps_axis2),
        eps_stretched: m.limits[4].unwrap_or(d.eps_stretched),
        eps_folded: m.limits[5].unwrap_or(d.eps_folded),
        eps_ca: m.limits[6].unwrap_or(d.eps_ca),
        max_iter: m
            .max_iter
            .map_or(d.max_iter, |n| i16::try_from(n).expect("max_iter")),
    };
    let byte = |x: i64| i8::try_from(x).expect("robot value outside -128..127");
    let l = m.l;
    let mut t = TTRAN::t35(
        [l[0], l[1], l[2], l[3], l[4], l[5], l[6]],
        m.f,
        byte(m.pm_1),
        byte(m.axes),
    );
    t.RTYP = byte(m.rtyp);
    t.ACHS_LANG.vec_mut()[7] = l[7];
    t.RK_OFFSET[..3].copy_from_slice(&m.base_xyz);
    t.RK_OFFSET[3..].copy_from_slice(&m.base_oat);
    t.FLANSCH_KORR[..3].copy_from_slice(&m.tool_xyz);
    let oat = match m.tool_ori {
        ToolOri::Oat(a) => a,
        ToolOri::Zxz(z) => {
            let r = rot_zxz(z[0] * DEG_TO_RAD, z[1] * DEG_TO_RAD, z[2] * DEG_TO_RAD);
            let o = oat_from_rot(&r, [0.0; 3], lim.eps_ca).expect("zxz tool is a rotation");
            o.oat.map(|x| x * RAD_TO_DEG)
        }
    };
    t.FLANSCH_KORR[3..].copy_from_slice(&oat);
    let mut t35 = T35::default();
    t35.trafo_init35(&t, 1).expect("trafo_init35");
    let g = t35.slot_mut(1).expect("KIN 1");
    g.set_limits(&lim).expect("set_limits");
    g.set_zero_offsets(&m.zero_deg).expect("set_zero_offsets");
    t35
}

/// `true` when both are NaN, or equal (the sign of zero ignored).
fn same(a: f64, b: f64) -> bool {
    (a.is_nan() && b.is_nan()) || a == b
}

/// `true` when the bits are equal (any NaN equals any NaN: the files spell them `NaN`).
fn bits_same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// The deviation of `act` from `exp`; modulo 360 for angles. NaN against a number is ∞.
fn dev(exp: f64, act: f64, angle: bool) -> f64 {
    if same(exp, act) {
        return 0.0;
    }
    if !exp.is_finite() || !act.is_finite() {
        return f64::INFINITY;
    }
    let d = (exp - act).abs();
    if angle {
        let m = d % 360.0;
        m.min(360.0 - m)
    } else {
        d
    }
}

#[derive(Default)]
struct Max {
    dev: f64,
    id: String,
}

impl Max {
    fn see(&mut self, d: f64, id: &str) {
        if d > self.dev || (self.id.is_empty() && d == 0.0) {
            if d > self.dev {
                self.dev = d;
            }
            self.id = id.to_string();
        }
    }
}

struct FileReport {
    name: String,
    rows: usize,
    failures: Vec<String>,
    columns: Vec<(String, Max)>,
    categories: BTreeMap<String, (usize, Max, usize)>,
    /// RTRAN successes per category by the path that gave them: fast (Kantorovich), local
    /// chart, fallback.
    paths: BTreeMap<String, [usize; 3]>,
    codes: BTreeMap<i16, usize>,
    iter_total: usize,
    iter_equal: usize,
    iter_diff: Vec<String>,
}

fn category(id: &str) -> String {
    match id.rsplit_once('-') {
        Some((c, n)) if n.bytes().all(|b| b.is_ascii_digit()) => c.to_string(),
        _ => id.to_string(),
    }
}

fn run_file(root: &Path, md_name: &str, vtran: bool) -> FileReport {
    let mode = if vtran { "vtran" } else { "rtran" };
    let name = format!("{md_name}_{mode}");
    let m = md::load(&root.join("fixtures/md").join(format!("{md_name}.toml")))
        .unwrap_or_else(|e| panic!("{e}"));
    let mut t35 = install(&m);
    let points = csv::read(&root.join("fixtures/points").join(format!("{name}.csv")));
    let golden = csv::read(&root.join("fixtures/golden").join(format!("{name}.csv")));
    let (ga, gb) = if vtran { ("mk", "rk") } else { ("rk", "mk") };
    let n = (points.header.len() - 2) / 2;
    let mut want: Vec<String> = vec!["id".into(), "kin".into()];
    want.extend((1..=n).map(|i| format!("{ga}{i}")));
    want.extend((1..=n).map(|i| format!("{gb}{i}")));
    assert_eq!(points.header, want, "{name}: point-file header");
    let mut gwant: Vec<String> = vec!["id".into(), "trans_err".into(), "iter".into()];
    gwant.extend((1..=n).map(|i| format!("{gb}{i}")));
    assert_eq!(golden.header, gwant, "{name}: golden-file header");
    assert_eq!(
        points.rows.len(),
        golden.rows.len(),
        "{name}: point and golden files differ in length"
    );

    let mut rep = FileReport {
        name: name.clone(),
        rows: points.rows.len(),
        failures: Vec::new(),
        columns: (1..=n)
            .map(|i| (format!("{gb}{i}"), Max::default()))
            .collect(),
        categories: BTreeMap::new(),
        paths: BTreeMap::new(),
        codes: BTreeMap::new(),
        iter_total: 0,
        iter_equal: 0,
        iter_diff: Vec::new(),
    };
    let num = |s: &str, what: &str, line: usize| {
        parse_f64(s).unwrap_or_else(|| panic!("{name}:{line}: {what}: not a number: `{s}`"))
    };
    for ((pl, p), (gl, g)) in points.rows.iter().zip(&golden.rows) {
        assert_eq!(p.len(), 2 + 2 * n, "{name}: points line {pl}: field count");
        assert_eq!(g.len(), 3 + n, "{name}: golden line {gl}: field count");
        let id = &p[0];
        assert_eq!(
            id, &g[0],
            "{name}: points line {pl} and golden line {gl}: ids differ"
        );
        let kin: i64 = p[1].parse().unwrap_or_else(|_| panic!("{name}:{pl}: kin"));
        let mut a: REALFELD = [0.0; 20];
        let mut b: REALFELD = [0.0; 20];
        for i in 0..n {
            a[i] = num(&p[2 + i], "input", *pl);
            b[i] = num(&p[2 + n + i], "input", *pl);
        }
        let g_code: i16 = g[1].parse().expect("golden trans_err");
        let g_iter: i16 = g[2].parse().expect("golden iter");
        let g_out: Vec<f64> = (0..n).map(|i| num(&g[3 + i], "golden", *gl)).collect();

        let b_in = b;
        if !vtran && kin == 1 {
            if let Ok((_, _, path)) = t35.slot(1).expect("KIN 1").rtran_path(&a, &b) {
                let k = match path {
                    RtranPath::Fast => 0,
                    RtranPath::LocalRoot => 1,
                    RtranPath::Fallback => 2,
                };
                rep.paths.entry(category(id)).or_default()[k] += 1;
            }
        }
        let (code, iter) = match i8::try_from(kin) {
            Err(_) => (8, 0),
            Ok(k) => {
                let r = if vtran {
                    t35.vtranp35(&a, &mut b, k).map(|_| 0)
                } else {
                    t35.rtranp35(&a, &mut b, k)
                };
                let code = r.map_or_else(|e| e.code(), |_| 0);
                assert_eq!(code, t35.TRANS_ERR, "{name}: {id}: global TRANS_ERR");
                if let Ok(slot) = t35.slot(k) {
                    assert_eq!(code, slot.TRANS_ERR, "{name}: {id}: slot TRANS_ERR");
                }
                (code, r.unwrap_or(0))
            }
        };
        *rep.codes.entry(g_code).or_default() += 1;
        let cat = rep
            .categories
            .entry(category(id))
            .or_insert_with(|| (0, Max::default(), 0));
        cat.0 += 1;
        if code != g_code {
            rep.failures.push(format!(
                "{name}: {id}: trans_err: expected {g_code}, actual {code}"
            ));
            continue;
        }
        if !vtran {
            rep.iter_total += 1;
            if iter == g_iter {
                rep.iter_equal += 1;
            } else {
                cat.2 += 1;
                rep.iter_diff.push(format!("{id}: {g_iter} vs {iter}"));
            }
        }
        if code != 0 {
            // The output array must be untouched, in the reference and here.
            for i in 0..n {
                if !bits_same(g_out[i], b_in[i]) {
                    rep.failures.push(format!(
                        "{name}: {id}: {gb}{}: Pascal changed the output on failure: in {}, out {}",
                        i + 1,
                        fmt_f64(b_in[i]),
                        fmt_f64(g_out[i])
                    ));
                }
                if !bits_same(b[i], b_in[i]) {
                    rep.failures.push(format!(
                        "{name}: {id}: {gb}{}: Rust changed the output on failure: in {}, out {}",
                        i + 1,
                        fmt_f64(b_in[i]),
                        fmt_f64(b[i])
                    ));
                }
            }
            for x in &b[n..] {
                assert_eq!(*x, 0.0, "{name}: {id}: output beyond N touched");
            }
            continue;
        }
        for i in 0..n {
            let d = if i >= 6 {
                // External axes are copied: exactly.
                if bits_same(g_out[i], b[i]) {
                    0.0
                } else {
                    f64::INFINITY
                }
            } else {
                dev(g_out[i], b[i], vtran && (3..6).contains(&i))
            };
            rep.columns[i].1.see(d, id);
            cat.1.see(d, id);
            if d > TOL || d.is_nan() {
                rep.failures.push(format!(
                    "{name}: {id}: {gb}{}: expected {}, actual {}, deviation {d:.3e}",
                    i + 1,
                    fmt_f64(g_out[i]),
                    fmt_f64(b[i])
                ));
            }
        }
    }
    rep
}

/// The every-solution files `fixtures/golden/<md>_all.csv`, by machine-data name.
fn all_files(root: &Path) -> Vec<String> {
    let dir = root.join("fixtures/golden");
    let mut v: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| {
            let f = e.ok()?.file_name().into_string().ok()?;
            f.strip_suffix("_all.csv").map(str::to_string)
        })
        .collect();
    v.sort();
    v
}

fn golden_files(root: &Path) -> Vec<(String, bool)> {
    let dir = root.join("fixtures/golden");
    let mut v: Vec<(String, bool)> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| {
            let f = e.ok()?.file_name().into_string().ok()?;
            if let Some(m) = f.strip_suffix("_vtran.csv") {
                Some((m.to_string(), true))
            } else {
                f.strip_suffix("_rtran.csv").map(|m| (m.to_string(), false))
            }
        })
        .collect();
    v.sort();
    v
}

fn md_names(root: &Path) -> Vec<String> {
    let dir: PathBuf = root.join("fixtures/md");
    let mut v: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| {
            let e = e.ok()?;
            if !e.file_type().ok()?.is_file() {
                return None;
            }
            e.file_name()
                .into_string()
                .ok()?
                .strip_suffix(".toml")
                .map(str::to_string)
        })
        .collect();
    v.sort();
    v
}

#[test]
fn every_machine_data_file_has_its_golden_files() {
    let root = repo_root();
    let files = golden_files(&root);
    let mds = md_names(&root);
    assert!(!mds.is_empty(), "no machine data in fixtures/md");
    for m in &mds {
        for vt in [true, false] {
            assert!(
                files.contains(&(m.clone(), vt)),
                "fixtures/golden/{m}_{}.csv is missing: run make -C pascal_ref golden",
                if vt { "vtran" } else { "rtran" }
            );
        }
    }
    for (m, _) in &files {
        assert!(
            mds.contains(m),
            "fixtures/golden/{m}_*.csv has no fixtures/md/{m}.toml"
        );
    }
    assert_eq!(
        all_files(&root),
        mds,
        "fixtures/golden/<md>_all.csv for exactly the machine data: run make -C pascal_ref golden"
    );
}

/// One every-solution file: (poses, solutions, failures, max deviation per column).
fn run_all_file(root: &Path, md_name: &str) -> (usize, usize, Vec<String>, Vec<Max>) {
    let name = format!("{md_name}_all");
    let m = md::load(&root.join("fixtures/md").join(format!("{md_name}.toml")))
        .unwrap_or_else(|e| panic!("{e}"));
    let mut t35 = install(&m);
    let points = csv::read(&root.join("fixtures/points").join(format!("{name}.csv")));
    let golden = csv::read(&root.join("fixtures/golden").join(format!("{name}.csv")));
    let n = (points.header.len() - 2) / 2;
    let mut gwant: Vec<String> = ["id", "trans_err", "count", "k", "cfg"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    gwant.extend((1..=n).map(|i| format!("mk{i}")));
    assert_eq!(golden.header, gwant, "{name}: golden-file header");
    let num = |s: &str, line: usize| {
        parse_f64(s).unwrap_or_else(|| panic!("{name}:{line}: not a number: `{s}`"))
    };
    let int = |s: &str, line: usize| -> i64 {
        s.parse()
            .unwrap_or_else(|_| panic!("{name}:{line}: not an integer: `{s}`"))
    };
    let mut failures = Vec::new();
    let mut cols: Vec<Max> = (0..n).map(|_| Max::default()).collect();
    let (mut poses, mut solutions) = (0usize, 0usize);
    let mut g = golden.rows.iter().peekable();
    let mut out = [[0.0; 20]; rho3_t35::ik::MAX_SOLUTIONS];
    let mut cfg = [rho3_t35::ik::Config::from_byte(0); rho3_t35::ik::MAX_SOLUTIONS];
    for (pl, p) in &points.rows {
        assert_eq!(p.len(), 2 + 2 * n, "{name}: points line {pl}: field count");
        let id = &p[0];
        let kin: i64 = int(&p[1], *pl);
        let mut a: REALFELD = [0.0; 20];
        let mut b: REALFELD = [0.0; 20];
        for i in 0..n {
            a[i] = num(&p[2 + i], *pl);
            b[i] = num(&p[2 + n + i], *pl);
        }
        let rows: Vec<&(usize, Vec<String>)> = {
            let mut v = Vec::new();
            while let Some(r) = g.next_if(|r| &r.1[0] == id) {
                v.push(r);
            }
            v
        };
        assert!(!rows.is_empty(), "{name}: no golden rows for {id}");
        poses += 1;
        let g_code = int(&rows[0].1[1], rows[0].0) as i16;
        let g_count = int(&rows[0].1[2], rows[0].0) as usize;
        let r = match i8::try_from(kin) {
            Err(_) => Err(rho3_t35::TransErr::KinOutOfRange),
            Ok(k) => t35.rtranp35_all(&a, &b, &mut out, &mut cfg, k),
        };
        let (code, count) = match r {
            Ok(c) => (0, c),
            Err(e) => (e.code(), 0),
        };
        if code != g_code || count != g_count {
            failures.push(format!(
                "{name}: {id}: trans_err/count: expected {g_code}/{g_count}, actual {code}/{count}"
            ));
            continue;
        }
        assert_eq!(rows.len(), count.max(1), "{name}: {id}: golden rows");
        if count == 0 {
            for (i, f) in rows[0].1[5..].iter().enumerate() {
                let x = num(f, rows[0].0);
                if !bits_same(x, b[i]) {
                    failures.push(format!(
                        "{name}: {id}: mk{}: Pascal changed the old values on failure",
                        i + 1
                    ));
                }
            }
            continue;
        }
        solutions += count;
        for (k, (gl, gr)) in rows.iter().map(|r| (&r.0, &r.1)).enumerate() {
            assert_eq!(
                int(&gr[3], *gl) as usize,
                k + 1,
                "{name}: {id}: solution order"
            );
            let g_cfg = int(&gr[4], *gl);
            if g_cfg != cfg[k].to_byte() as i64 {
                failures.push(format!(
                    "{name}: {id}: solution {}: cfg: expected {g_cfg}, actual {} ({})",
                    k + 1,
                    cfg[k].to_byte(),
                    cfg[k]
                ));
            }
            for i in 0..n {
                let e = num(&gr[5 + i], *gl);
                let d = if i >= 6 {
                    if bits_same(e, out[k][i]) {
                        0.0
                    } else {
                        f64::INFINITY
                    }
                } else {
                    dev(e, out[k][i], false)
                };
                cols[i].see(d, id);
                if d > TOL || d.is_nan() {
                    failures.push(format!(
                        "{name}: {id}: solution {}: mk{}: expected {}, actual {}, deviation {d:.3e}",
                        k + 1,
                        i + 1,
                        fmt_f64(e),
                        fmt_f64(out[k][i])
                    ));
                }
            }
        }
    }
    assert!(g.next().is_none(), "{name}: golden rows beyond the points");
    (poses, solutions, failures, cols)
}

#[test]
fn golden_all_solutions_agree_with_the_pascal_reference() {
    let root = repo_root();
    let files = all_files(&root);
    assert!(!files.is_empty(), "no fixtures/golden/*_all.csv");
    let mut failures = Vec::new();
    for m in &files {
        let (poses, solutions, f, cols) = run_all_file(&root, m);
        let c: Vec<String> = cols
            .iter()
            .enumerate()
            .map(|(i, x)| format!("mk{} {:.2e} ({})", i + 1, x.dev, x.id))
            .collect();
        eprintln!(
            "== {m}_all: {poses} poses, {solutions} solutions; max deviation {}",
            c.join(", ")
        );
        assert!(poses >= 250, "{m}_all: only {poses} poses");
        failures.extend(f);
    }
    for f in failures.iter().take(60) {
        eprintln!("FAIL {f}");
    }
    assert!(
        failures.is_empty(),
        "{} every-solution mismatches",
        failures.len()
    );
}

#[test]
fn golden_cases_agree_with_the_pascal_reference() {
    let root = repo_root();
    let files = golden_files(&root);
    assert!(!files.is_empty(), "no golden files under fixtures/golden");
    let mut failures = Vec::new();
    let (mut it_total, mut it_equal) = (0usize, 0usize);
    let mut overall: BTreeMap<String, Max> = BTreeMap::new();
    let mut small = Vec::new();
    for (m, vt) in &files {
        let rep = run_file(&root, m, *vt);
        eprintln!(
            "\n== {} ({} cases; trans_err {})",
            rep.name,
            rep.rows,
            rep.codes
                .iter()
                .map(|(c, k)| format!("{c}: {k}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        let cols: Vec<String> = rep
            .columns
            .iter()
            .map(|(c, x)| format!("{c} {:.2e} ({})", x.dev, x.id))
            .collect();
        eprintln!("   max deviation per column: {}", cols.join(", "));
        for (c, (k, x, di)) in &rep.categories {
            eprintln!(
                "   {c:<6} {k:>5} cases, max deviation {:.2e} ({}){}",
                x.dev,
                x.id,
                if *di > 0 {
                    format!(", {di} iteration counts differ")
                } else {
                    String::new()
                }
            );
        }
        if !*vt {
            let shares: Vec<String> = rep
                .paths
                .iter()
                .map(|(c, n)| {
                    let t = (n[0] + n[1] + n[2]).max(1) as f64;
                    format!(
                        "{c} {:.0}/{:.0}/{:.0}",
                        100.0 * n[0] as f64 / t,
                        100.0 * n[1] as f64 / t,
                        100.0 * n[2] as f64 / t
                    )
                })
                .collect();
            eprintln!(
                "   RTRAN path, % Kantorovich/local chart/fallback: {}",
                shares.join(", ")
            );
            eprintln!(
                "   iteration counts equal: {} of {} ({:.3} %)",
                rep.iter_equal,
                rep.iter_total,
                100.0 * rep.iter_equal as f64 / rep.iter_total.max(1) as f64
            );
            for d in rep.iter_diff.iter().take(10) {
                eprintln!("     differs: {d}");
            }
            it_total += rep.iter_total;
            it_equal += rep.iter_equal;
            if (rep.iter_equal as f64) < ITER_AGREEMENT * rep.iter_total as f64 {
                failures.push(format!(
                    "{}: iteration counts equal on only {} of {}",
                    rep.name, rep.iter_equal, rep.iter_total
                ));
            }
        }
        for (c, x) in rep.columns {
            let o = overall
                .entry(format!("{}{}", if *vt { "vtran " } else { "rtran " }, c))
                .or_default();
            o.see(x.dev, &format!("{}: {}", rep.name, x.id));
        }
        if rep.rows < MIN_ROWS {
            small.push(format!(
                "{}: {} cases, fewer than {MIN_ROWS}",
                rep.name, rep.rows
            ));
        }
        failures.extend(rep.failures);
    }
    eprintln!("\n== all files: maximum deviation per column");
    for (c, x) in &overall {
        eprintln!("   {c:<10} {:.3e}  ({})", x.dev, x.id);
    }
    eprintln!(
        "== RTRAN iteration counts equal: {it_equal} of {it_total} ({:.3} %)",
        100.0 * it_equal as f64 / it_total.max(1) as f64
    );
    failures.extend(small);
    if !failures.is_empty() {
        // GOLDEN_ALL=1 prints every mismatch.
        let all = std::env::var_os("GOLDEN_ALL").is_some();
        for f in failures.iter().take(if all { usize::MAX } else { 60 }) {
            eprintln!("FAIL {f}");
        }
        panic!("{} golden mismatches (first 60 above)", failures.len());
    }
}
