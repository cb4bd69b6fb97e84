//! The golden tests: every case of `fixtures/golden/` (written by the Pascal reference,
//! `make -C pascal_ref golden`) run through the Rust core.
//!
//! For every golden file `<md>_<mode>.csv` the machine data `fixtures/md/<md>.toml` is loaded
//! into KIN 1 (`TTRAN::t35` and its fields, `trafo_init35`, `set_limits`, `set_zero_offsets`),
//! and every row of `fixtures/points/<md>_<mode>.csv` is run through `T35::vtranp35` / `T35::rtranp35`:
//!
//! - `trans_err` must be identical;
//! - on failure the output must equal the incoming array, in the golden file and in Rust;
//! - on success every number must be **bit-identical** (issue 14: both sides use the same
//!   operations in the same order and the same `libm` trigonometry, `pascal_ref/t35_math.pas`
//!   being its port; [`rho3_t35_tests::bits`]);
//! - every RTRAN iteration count must be equal.
//!
//! For every `<md>_all.csv` (RTRANP35_ALL, `t35_golden all`) every pose goes through
//! `T35::rtranp35_all`: the same `trans_err`, the same number of solutions in the same order
//! (nearest first), the same configuration bytes, and every axis bit-identical.
//!
//! No case needs an ulp bound: every value of every file is bit-identical
//! (`pascal_ref/README.md`, "Parity"). Every run prints (use `--nocapture`) per file, per
//! category and per column the values compared, how many are not bit-identical and the
//! largest difference in ulps, and the iteration counts that differ; a failure prints the
//! case id, the column, the expected (Pascal) and the actual (Rust) value with their bits.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use rho3_t35::consts::{DEG_TO_RAD, RAD_TO_DEG};
use rho3_t35::frame::{oat_from_rot, rot_zxz};
use rho3_t35::{Limits, RtranPath, REALFELD, T35, TTRAN};
use rho3_t35_tests::bits::{identical, mismatch, Parity};
use rho3_t35_tests::csv::{self, fmt_f64, parse_f64};
use rho3_t35_tests::md::{self, Md, ToolOri};
use rho3_t35_tests::repo_root;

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

/// Per category: cases, the parity of their values, iteration counts that differ.
#[derive(Default)]
struct Category {
    cases: usize,
    parity: Parity,
    iter_differ: usize,
}

struct FileReport {
    name: String,
    rows: usize,
    failures: Vec<String>,
    columns: Vec<(String, Parity)>,
    categories: BTreeMap<String, Category>,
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
            .map(|i| (format!("{gb}{i}"), Parity::default()))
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
        let cat = rep.categories.entry(category(id)).or_default();
        cat.cases += 1;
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
                cat.iter_differ += 1;
                rep.iter_diff.push(format!("{id}: {g_iter} vs {iter}"));
                rep.failures.push(format!(
                    "{name}: {id}: iterations: expected (Pascal) {g_iter}, actual (Rust) {iter}"
                ));
            }
        }
        if code != 0 {
            // The output array must be untouched, in the reference and here.
            for i in 0..n {
                if !identical(g_out[i], b_in[i]) {
                    rep.failures.push(format!(
                        "{name}: {id}: {gb}{}: Pascal changed the output on failure: in {}, out {}",
                        i + 1,
                        fmt_f64(b_in[i]),
                        fmt_f64(g_out[i])
                    ));
                }
                if !identical(b[i], b_in[i]) {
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
            let at = format!("{id} {gb}{}", i + 1);
            rep.columns[i].1.see(g_out[i], b[i], &at);
            if !cat.parity.see(g_out[i], b[i], &at) {
                rep.failures
                    .push(format!("{name}: {}", mismatch(&at, g_out[i], b[i])));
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

/// One every-solution file: (poses, solutions, failures, parity per column, parity per
/// category).
type AllReport = (
    usize,
    usize,
    Vec<String>,
    Vec<Parity>,
    BTreeMap<String, Parity>,
);

fn run_all_file(root: &Path, md_name: &str) -> AllReport {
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
    let mut cols: Vec<Parity> = (0..n).map(|_| Parity::default()).collect();
    let mut cats: BTreeMap<String, Parity> = BTreeMap::new();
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
                if !identical(x, b[i]) {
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
            let cat = cats.entry(category(id)).or_default();
            for i in 0..n {
                let e = num(&gr[5 + i], *gl);
                let at = format!("{id} solution {} mk{}", k + 1, i + 1);
                cols[i].see(e, out[k][i], &at);
                if !cat.see(e, out[k][i], &at) {
                    failures.push(format!("{name}: {}", mismatch(&at, e, out[k][i])));
                }
            }
        }
    }
    assert!(g.next().is_none(), "{name}: golden rows beyond the points");
    (poses, solutions, failures, cols, cats)
}

#[test]
fn golden_all_solutions_agree_with_the_pascal_reference() {
    let root = repo_root();
    let files = all_files(&root);
    assert!(!files.is_empty(), "no fixtures/golden/*_all.csv");
    let mut failures = Vec::new();
    let mut total = Parity::default();
    for m in &files {
        let (poses, solutions, f, cols, cats) = run_all_file(&root, m);
        eprintln!("== {m}_all: {poses} poses, {solutions} solutions");
        for (i, x) in cols.iter().enumerate() {
            eprintln!("   mk{:<3} {}", i + 1, x.summary());
            total.merge(x);
        }
        for (c, x) in &cats {
            eprintln!("   {c:<6} {}", x.summary());
        }
        assert!(poses >= 250, "{m}_all: only {poses} poses");
        failures.extend(f);
    }
    eprintln!("== every-solution files: {}", total.summary());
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
    let mut overall: BTreeMap<String, Parity> = BTreeMap::new();
    let mut by_category: BTreeMap<String, Category> = BTreeMap::new();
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
        for (c, x) in &rep.columns {
            eprintln!("   {c:<6} {}", x.summary());
        }
        for (c, x) in &rep.categories {
            eprintln!(
                "   {c:<6} {:>5} cases, {}{}",
                x.cases,
                x.parity.summary(),
                if *vt {
                    String::new()
                } else {
                    format!(", {} iteration counts differ", x.iter_differ)
                }
            );
            let key = format!("{} {c}", if *vt { "vtran" } else { "rtran" });
            let o = by_category.entry(key).or_default();
            o.cases += x.cases;
            o.parity.merge(&x.parity);
            o.iter_differ += x.iter_differ;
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
        }
        for (c, x) in rep.columns {
            let mut x = x;
            if !x.worst.is_empty() {
                x.worst = format!("{}: {}", rep.name, x.worst);
            }
            overall
                .entry(format!("{}{}", if *vt { "vtran " } else { "rtran " }, c))
                .or_default()
                .merge(&x);
        }
        if rep.rows < MIN_ROWS {
            small.push(format!(
                "{}: {} cases, fewer than {MIN_ROWS}",
                rep.name, rep.rows
            ));
        }
        failures.extend(rep.failures);
    }
    eprintln!("\n== all files, per category (bit identity; RTRAN iteration counts)");
    let mut cases = 0;
    for (c, x) in &by_category {
        cases += x.cases;
        eprintln!(
            "   {c:<12} {:>6} cases, {}{}",
            x.cases,
            x.parity.summary(),
            if c.starts_with("rtran") {
                format!(", {} iteration counts differ", x.iter_differ)
            } else {
                String::new()
            }
        );
    }
    eprintln!("\n== all files, per column");
    let mut total = Parity::default();
    for (c, x) in &overall {
        eprintln!("   {c:<10} {}", x.summary());
        total.merge(x);
    }
    eprintln!("== {cases} cases: {}", total.summary());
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
