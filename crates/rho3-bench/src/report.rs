//! Statistics of one run of `bench/peers.sh`: the `RESULT` line per implementation and
//! operation, the ratios to Rust measured in that run, and the targets.

use std::fmt::Write as _;
use std::io;
use std::path::Path;

use crate::samples::{load, Sample};

/// The implementations in report order.
pub const IMPLS: [&str; 5] = ["rust", "pascal", "pascal_o3", "kdl_nr_jl", "kdl_lma"];
/// The operations.
pub const OPS: [&str; 2] = ["vtran", "rtran"];
/// A call counts as ok when it reports success and its TCP is within this of the target
/// (mm): ten times the solvers' 1e-9 mm, room for the rounding of the check's own FK.
pub const OK_TOL_MM: f64 = 1e-8;
/// … and its orientation within this (largest |ΔR| entry, ≈ rad). Not tighter: KDL measures
/// its orientation error through an `acos`, blind below about 1e-8 rad, and reports success
/// with errors up to about 1e-7 rad; the `ORIENT` lines show each implementation's largest.
pub const OK_TOL_ROT: f64 = 1e-6;

/// The figures of one implementation and operation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stats {
    /// Median time (ns).
    pub median_ns: f64,
    /// 99th percentile (ns, nearest rank).
    pub p99_ns: f64,
    /// Largest time (ns).
    pub max_ns: f64,
    /// Calls that succeeded within [`OK_TOL_MM`] and [`OK_TOL_ROT`].
    pub ok: usize,
    /// Calls.
    pub n: usize,
    /// Largest TCP error of the calls that reported success (mm; 0 if none did).
    pub max_err_mm: f64,
    /// Largest orientation error of the calls that reported success (|ΔR| entry).
    pub max_err_rot: f64,
}

/// The value at quantile `q` (nearest rank) of sorted `v`.
fn quantile(v: &[f64], q: f64) -> f64 {
    let k = ((q * v.len() as f64).ceil() as usize).clamp(1, v.len());
    v[k - 1]
}

/// [`Stats`] of a non-empty sample.
pub fn stats(s: &[Sample]) -> Stats {
    let mut ns: Vec<f64> = s.iter().map(|x| x.ns).collect();
    ns.sort_by(f64::total_cmp);
    let success = s.iter().filter(|x| x.code == 0);
    Stats {
        median_ns: quantile(&ns, 0.5),
        p99_ns: quantile(&ns, 0.99),
        max_ns: ns[ns.len() - 1],
        ok: s
            .iter()
            .filter(|x| x.code == 0 && x.err_mm <= OK_TOL_MM && x.err_rot <= OK_TOL_ROT)
            .count(),
        n: s.len(),
        max_err_mm: success.clone().map(|x| x.err_mm).fold(0.0, f64::max),
        max_err_rot: success.map(|x| x.err_rot).fold(0.0, f64::max),
    }
}

/// The `RESULT` line of the format.
pub fn result_line(imp: &str, op: &str, st: &Stats) -> String {
    format!(
        "RESULT impl={imp} op={op} median_ns={:.0} p99_ns={:.0} max_ns={:.0} ok={}/{} max_err_mm={:.3e}",
        st.median_ns, st.p99_ns, st.max_ns, st.ok, st.n, st.max_err_mm
    )
}

/// One implementation and operation: its names, stats and samples.
pub type Entry = (&'static str, &'static str, Stats, Vec<Sample>);

/// Every (implementation, operation, stats) present in `dir`, in report order.
pub fn collect(dir: &Path) -> io::Result<Vec<Entry>> {
    let mut out = Vec::new();
    for imp in IMPLS {
        for op in OPS {
            if let Some(s) = load(dir, imp, op)? {
                if !s.is_empty() {
                    out.push((imp, op, stats(&s), s));
                }
            }
        }
    }
    Ok(out)
}

fn find<'a>(all: &'a [Entry], imp: &str, op: &str) -> Option<&'a Stats> {
    all.iter().find(|x| x.0 == imp && x.1 == op).map(|x| &x.2)
}

/// The whole report: `RESULT` lines, then `RATIO` lines (to Rust, same run), then the
/// issue's targets with `met` or `MISSED`.
pub fn render(all: &[Entry]) -> String {
    let mut s = String::new();
    for (imp, op, st, _) in all {
        let _ = writeln!(s, "{}", result_line(imp, op, st));
    }
    let _ = writeln!(s);
    for (imp, op, st, _) in all {
        let _ = writeln!(
            s,
            "ORIENT impl={imp} op={op} max_err_rot={:.3e} (largest |ΔR| entry of a reported success)",
            st.max_err_rot
        );
    }
    let _ = writeln!(s);
    for (imp, op, st, _) in all.iter().filter(|x| x.0 != "rust") {
        if let Some(r) = find(all, "rust", op) {
            let _ = writeln!(
                s,
                "RATIO impl={imp} op={op} median={:.2} p99={:.2} (impl / rust, same run)",
                st.median_ns / r.median_ns,
                st.p99_ns / r.p99_ns
            );
        }
    }
    if let (Some(v), Some(r)) = (find(all, "rust", "vtran"), find(all, "rust", "rtran")) {
        let _ = writeln!(
            s,
            "RATIO impl=rust op=rtran/vtran median={:.2} p99={:.2} (rtran median and p99 / vtran median)",
            r.median_ns / v.median_ns,
            r.p99_ns / v.median_ns
        );
    }
    let _ = writeln!(s);
    let mut target = |name: &str, value: Option<f64>, ok: fn(f64) -> bool, want: &str| {
        if let Some(x) = value {
            let _ = writeln!(
                s,
                "TARGET {name}: {x:.2} (want {want}) {}",
                if ok(x) { "met" } else { "MISSED" }
            );
        }
    };
    let rv = find(all, "rust", "vtran");
    let rr = find(all, "rust", "rtran");
    let ratio = |a: Option<&Stats>,
                 b: Option<&Stats>,
                 f: fn(&Stats) -> f64,
                 g: fn(&Stats) -> f64| { a.zip(b).map(|(a, b)| f(a) / g(b)) };
    let med = |x: &Stats| x.median_ns;
    let p99 = |x: &Stats| x.p99_ns;
    target(
        "rust rtran median / rust vtran median",
        ratio(rr, rv, med, med),
        |x| x <= 3.0,
        "<= 3",
    );
    target(
        "rust rtran p99 / rust vtran median",
        ratio(rr, rv, p99, med),
        |x| x <= 10.0,
        "<= 10",
    );
    let po_v = find(all, "pascal_o3", "vtran");
    let po_r = find(all, "pascal_o3", "rtran");
    target(
        "pascal_o3 vtran median / rust",
        ratio(po_v, rv, med, med),
        |x| x >= 2.0,
        ">= 2",
    );
    target(
        "pascal_o3 rtran median / rust",
        ratio(po_r, rr, med, med),
        |x| x >= 3.0,
        ">= 3",
    );
    let nr = find(all, "kdl_nr_jl", "rtran");
    target(
        "kdl_nr_jl rtran median / rust",
        ratio(nr, rr, med, med),
        |x| x >= 50.0,
        ">= 50",
    );
    if let (Some(nr), Some(rr)) = (nr, rr) {
        let (a, b) = (rr.ok as f64 / rr.n as f64, nr.ok as f64 / nr.n as f64);
        let _ = writeln!(
            s,
            "TARGET rust rtran success rate >= kdl_nr_jl: {:.5} vs {:.5} {}",
            a,
            b,
            if a >= b { "met" } else { "MISSED" }
        );
    }
    s
}

/// [`collect`] then [`render`].
pub fn report(dir: &Path) -> io::Result<String> {
    Ok(render(&collect(dir)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok(ns: f64) -> Sample {
        Sample {
            ns,
            code: 0,
            err_mm: 1e-10,
            err_rot: 1e-15,
        }
    }

    #[test]
    fn quantiles_by_nearest_rank() {
        let v: Vec<f64> = (1..=200).map(f64::from).collect();
        assert_eq!(quantile(&v, 0.5), 100.0);
        assert_eq!(quantile(&v, 0.99), 198.0);
        assert_eq!(quantile(&[5.0], 0.99), 5.0);
    }

    #[test]
    fn ok_needs_success_and_a_true_answer() {
        let mut s: Vec<Sample> = (0..100).map(|i| ok(100.0 + i as f64)).collect();
        s[3].code = 6;
        s[4].err_mm = 2e-8; // success reported, answer too far off: not ok, seen in max_err
        s[5].err_rot = 2e-6;
        let st = stats(&s);
        assert_eq!((st.ok, st.n), (97, 100));
        assert_eq!(st.max_err_mm, 2e-8);
        assert_eq!(st.median_ns, 149.0);
        assert_eq!(st.max_ns, 199.0);
        let line = result_line("rust", "rtran", &st);
        assert!(
            line.starts_with(
                "RESULT impl=rust op=rtran median_ns=149 p99_ns=198 max_ns=199 ok=97/100 "
            ),
            "{line}"
        );
    }

    #[test]
    fn ratios_and_targets() {
        let mk = |ns: f64| vec![ok(ns); 10];
        let all = vec![
            ("rust", "vtran", stats(&mk(100.0)), vec![]),
            ("rust", "rtran", stats(&mk(400.0)), vec![]),
            ("pascal_o3", "vtran", stats(&mk(250.0)), vec![]),
            ("kdl_nr_jl", "rtran", stats(&mk(30000.0)), vec![]),
        ];
        let r = render(&all);
        assert!(
            r.contains("RATIO impl=pascal_o3 op=vtran median=2.50"),
            "{r}"
        );
        assert!(
            r.contains("RATIO impl=kdl_nr_jl op=rtran median=75.00"),
            "{r}"
        );
        assert!(
            r.contains("TARGET rust rtran median / rust vtran median: 4.00 (want <= 3) MISSED"),
            "{r}"
        );
        assert!(
            r.contains("TARGET pascal_o3 vtran median / rust: 2.50 (want >= 2) met"),
            "{r}"
        );
    }
}
