//! What a run reports: the summary table `rho3 run` prints and the per-cycle CSV, so that a
//! library user gets them as the command line shows them.

// Axis loops index the speeds and limits in parallel.
#![allow(clippy::needless_range_loop)]

use std::fmt::Write as _;

use rho3_io::number::write_f64;
use rho3_t35::timelaw::Profile;

use crate::approx::Applied;
use crate::run::Run;

/// Median and maximum of a sample (0 for none).
pub fn median_max(v: &mut [u64]) -> (u64, u64) {
    if v.is_empty() {
        return (0, 0);
    }
    v.sort_unstable();
    (v[v.len() / 2], v[v.len() - 1])
}

fn pct_of(v: f64, lim: f64) -> String {
    format!("{:.0}", 100.0 * v / lim)
}

/// A deviation: `0` when exactly zero (PTP, `joint` orientation), else `8.451e-10`.
fn dev(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else {
        format!("{x:.3e}")
    }
}

fn us(ns: u64) -> String {
    format!("{:.2} µs", ns as f64 / 1000.0)
}

/// The summary `rho3 run` prints: one line per move, the axes' peak speeds against their
/// limits, totals and the compute time per cycle. `prog` and `md` name the program and the
/// machine data in its first line.
pub fn summary(run: &Run, prog: &str, md: &str, profile: Profile) -> String {
    let mut s = String::new();
    let ipo_ms = run.ipo_s * 1000.0;
    let profile = match profile {
        Profile::Trapezoid => "trapezoid",
        Profile::SCurve => "S-curve",
    };
    let _ = writeln!(
        s,
        "rho3 run: {} ({prog}) on {md}, IPO {ipo_ms} ms, {profile}",
        run.program
    );
    let _ = writeln!(
        s,
        "  #  {:<22} {:<14} {:>6} {:>7} {:>9} {:>11} {:>11} {:>4}  peak speed % of limit A1..A6",
        "move", "kind", "cycles", "time s", "path mm", "max dev mm", "max dev deg", "iter"
    );
    for m in &run.moves {
        let recs = run.move_records(m.no);
        let dev_mm = recs.iter().map(|r| r.dev_mm).fold(0.0, f64::max);
        let dev_deg = recs.iter().map(|r| r.dev_deg).fold(0.0, f64::max);
        let iter = recs.iter().map(|r| r.iter).max().unwrap_or(0);
        let mut peak = [0.0f64; 6];
        for r in recs {
            for i in 0..6 {
                peak[i] = peak[i].max(r.vel[i].abs());
            }
        }
        let pcts: Vec<String> = (0..6)
            .map(|i| format!("{:>3}", pct_of(peak[i], run.limits.vel[i])))
            .collect();
        let cycles = if m.cycles == m.planned {
            format!("{}", m.cycles)
        } else {
            format!("{}/{}", m.cycles, m.planned)
        };
        let name: String = m.name.chars().take(22).collect();
        let path = if m.length_mm > 0.0 {
            format!("{:.1}", m.length_mm)
        } else {
            "-".into()
        };
        // A reduced move says so on its own line, as KUKA's $CPVELREDMELD message.
        let red = m
            .var
            .as_ref()
            .and_then(|v| v.reduction.as_ref())
            .map_or(String::new(), |r| format!("  {r}"));
        let _ = writeln!(
            s,
            "{:>3}  {:<22} {:<14} {:>6} {:>7.3} {:>9} {:>11} {:>11} {:>4}  {}{red}",
            m.no,
            name,
            m.kind,
            cycles,
            m.cycles as f64 * run.ipo_s,
            path,
            dev(dev_mm),
            dev(dev_deg),
            iter,
            pcts.join(" ")
        );
    }
    if run.moves.iter().any(|m| m.approx.is_some()) {
        let _ = writeln!(s, "approximation (requested -> applied):");
        for m in run.moves.iter().filter(|m| m.approx.is_some()) {
            let name: String = m.name.chars().take(22).collect();
            let _ = writeln!(
                s,
                "{:>3}  {:<22} {} -> {}",
                m.no,
                name,
                m.approx.as_deref().unwrap_or(""),
                applied_text(&m.applied)
            );
        }
    }
    let vars: Vec<_> = run.moves.iter().filter_map(|m| m.var.as_ref()).collect();
    if !vars.is_empty() {
        let reduced = vars.iter().filter(|v| v.reduction.is_some()).count();
        let mut ns: Vec<u64> = vars.iter().map(|v| v.plan_ns).collect();
        let (med, max) = median_max(&mut ns);
        let _ = writeln!(
            s,
            "path speed planned ahead (cp_vel = var): {reduced} of {} moves reduced; planning per move median {}, max {}",
            vars.len(),
            us(med),
            us(max)
        );
    }
    let bends: Vec<f64> = run
        .moves
        .iter()
        .map(|m| m.patch_deg)
        .filter(|d| *d > 0.0)
        .collect();
    if !bends.is_empty() {
        let _ = writeln!(
            s,
            "wrist singularity (sing_ori_tol_deg): {} of {} moves bent, largest orientation deviation {:.4} deg",
            bends.len(),
            run.moves.len(),
            bends.iter().copied().fold(0.0, f64::max)
        );
    }
    let recs = &run.records[1.min(run.records.len())..];
    let cycles = recs.len();
    let dev_mm = recs.iter().map(|r| r.dev_mm).fold(0.0, f64::max);
    let dev_deg = recs.iter().map(|r| r.dev_deg).fold(0.0, f64::max);
    let iter = recs.iter().map(|r| r.iter).max().unwrap_or(0);
    let _ = writeln!(
        s,
        "total: {} moves, {cycles} cycles, {:.3} s, max path deviation {dev_mm:.3e} mm, {dev_deg:.3e} deg, max IK iterations {iter}",
        run.moves.len(),
        run.duration_s(),
    );
    let _ = write!(s, "peak axis speed vs limit (deg/s):");
    for i in 0..6 {
        let peak = recs.iter().map(|r| r.vel[i].abs()).fold(0.0, f64::max);
        let _ = write!(s, "  A{} {:.1}/{}", i + 1, peak, run.limits.vel[i]);
    }
    let _ = writeln!(s);
    let _ = write!(s, "peak axis accel vs limit (deg/s²):");
    for i in 0..6 {
        let peak = recs.iter().map(|r| r.acc[i].abs()).fold(0.0, f64::max);
        let _ = write!(s, "  A{} {:.0}/{}", i + 1, peak, run.limits.acc[i]);
    }
    let _ = writeln!(s);
    let mut cp: Vec<u64> = recs
        .iter()
        .filter(|r| r.iter > 0)
        .map(|r| r.compute_ns)
        .collect();
    let mut all: Vec<u64> = recs.iter().map(|r| r.compute_ns).collect();
    let mut vt: Vec<u64> = recs.iter().map(|r| r.vtran_ns).collect();
    let (cp_med, cp_max) = median_max(&mut cp);
    let (all_med, all_max) = median_max(&mut all);
    let (vt_med, _) = median_max(&mut vt);
    let ipo_ns = run.ipo_s * 1e9;
    let _ = writeln!(
        s,
        "compute per cycle (DF + RTRANP35 + axis checks, CP cycles): median {} ({:.4} % of the IPO cycle), max {} ({:.4} %)",
        us(cp_med),
        100.0 * cp_med as f64 / ipo_ns,
        us(cp_max),
        100.0 * cp_max as f64 / ipo_ns
    );
    let _ = writeln!(
        s,
        "compute per cycle, all cycles (PTP: interpolation + VTRANP35): median {}, max {}",
        us(all_med),
        us(all_max)
    );
    let mut bl: Vec<u64> = recs
        .iter()
        .filter(|r| r.blend_into > 0 && r.iter > 0)
        .map(|r| r.compute_ns)
        .collect();
    let mut plain: Vec<u64> = recs
        .iter()
        .filter(|r| r.blend_into == 0 && r.iter > 0)
        .map(|r| r.compute_ns)
        .collect();
    if !bl.is_empty() && !plain.is_empty() {
        let (bl_med, _) = median_max(&mut bl);
        let (pl_med, _) = median_max(&mut plain);
        let _ = writeln!(
            s,
            "compute per cycle in blend windows (two DF + RTRANP35 + axis checks): median {}; blended / plain CP cycle = {:.2}",
            us(bl_med),
            bl_med as f64 / pl_med.max(1) as f64
        );
    }
    if vt_med > 0 {
        let _ = writeln!(
            s,
            "one VTRANP35 call, same run: median {}; CP cycle / VTRANP35 = {:.1}",
            us(vt_med),
            cp_med as f64 / vt_med as f64
        );
    }
    match &run.stop {
        None => {
            let _ = writeln!(s, "result: complete");
        }
        Some(st) => {
            let _ = writeln!(s, "result: STOPPED in move {}: {}", st.move_no, st.message);
        }
    }
    s
}

/// What a run did with a requested approximation, for the summary.
pub fn applied_text(a: &Applied) -> String {
    match a {
        Applied::ExactStop => "exact stop".into(),
        Applied::Ignored(why) => format!("ignored ({why})"),
        Applied::Blended {
            window_s,
            dis_mm,
            pct,
            reduced,
        } => {
            let at = match (dis_mm, pct) {
                (Some(d), _) => format!(" from {d:.1} mm before the point"),
                (None, Some(p)) => format!(" from {p:.1} % of half the travel left"),
                _ => String::new(),
            };
            let why = reduced
                .as_deref()
                .map_or(String::new(), |r| format!("; {r}"));
            format!("blended {window_s:.3} s{at}{why}")
        }
    }
}

/// The per-cycle CSV, in the number format of the point files (`rho3 diff` compares it:
/// rows by `id`, `trans_err` exactly, `rk4..rk6` modulo 360).
pub fn csv_text(run: &Run) -> String {
    let mut s = String::with_capacity(run.records.len() * 700);
    s.push_str("id,move,k,t_s,r");
    for p in ["mk", "v", "a", "rk"] {
        for i in 1..=6 {
            let _ = write!(s, ",{p}{i}");
        }
    }
    // The planned path speed only when a move plans it: a `constant` run's CSV is as before.
    let plan = run.moves.iter().any(|m| m.var.is_some());
    s.push_str(",trans_err,iter,dev_mm,dev_deg,tcp_mm_s");
    s.push_str(if plan { ",plan_mm_s\n" } else { "\n" });
    for r in &run.records {
        let _ = write!(s, "c{:06},{},{}", r.cycle, r.move_no, r.k);
        for x in [r.time_s, r.r] {
            s.push(',');
            write_f64(&mut s, x);
        }
        for arr in [&r.mk, &r.vel, &r.acc, &r.target] {
            for x in arr.iter() {
                s.push(',');
                write_f64(&mut s, *x);
            }
        }
        let _ = write!(s, ",{},{}", r.trans_err, r.iter);
        for x in [r.dev_mm, r.dev_deg, r.tcp_speed] {
            s.push(',');
            write_f64(&mut s, x);
        }
        if plan {
            s.push(',');
            write_f64(&mut s, r.plan_speed);
        }
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_summary_and_the_csv_show_every_move_and_cycle() {
        let p = crate::press_tending();
        let run = crate::run(&p, &rho3_md::piap120(), &mut |_| {}).unwrap();
        let s = summary(&run, "p.toml", "m.toml", p.profile);
        assert!(
            s.starts_with(
                "rho3 run: press tending (PIAP 120 kg) (p.toml) on m.toml, IPO 12 ms, trapezoid\n"
            ),
            "{s}"
        );
        assert_eq!(
            s.lines().filter(|l| l.contains("lin/var")).count(),
            4,
            "{s}"
        );
        assert!(s.contains("\ntotal: 9 moves, 779 cycles, 9.348 s,"), "{s}");
        assert!(s.ends_with("result: complete\n"), "{s}");
        // Every requested approximation has its line; the exact-stop run is the old one.
        assert!(s.contains("\napproximation (requested -> applied):\n  1  above infeed table     ptp 100 % -> blended 0.252 s"), "{s}");
        assert_eq!(
            s.lines().filter(|l| l.contains(" -> blended ")).count(),
            5,
            "{s}"
        );
        let exact = crate::run_with(
            &p,
            &rho3_md::piap120(),
            &crate::RunOptions {
                no_approx: true,
                ..Default::default()
            },
            &mut |_| {},
        )
        .unwrap();
        let e = summary(&exact, "p.toml", "m.toml", p.profile);
        assert!(e.contains("\ntotal: 9 moves, 928 cycles, 11.136 s,"), "{e}");
        assert!(
            e.contains(
                "  3  lift, level the blank  dis 200 mm -> ignored (--no-approx: exact stop)\n"
            ),
            "{e}"
        );
        let c = csv_text(&run);
        assert_eq!(c.lines().count(), run.records.len() + 1);
        assert!(c.starts_with("id,move,k,t_s,r,mk1,"), "{c}");
        assert!(c
            .lines()
            .nth(1)
            .unwrap()
            .starts_with("c000000,0,0,0.0000000000000000E+000,"));
        assert_eq!(median_max(&mut [5, 1, 3]), (3, 5));
    }
}
