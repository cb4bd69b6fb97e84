//! `rho3 run`, `rho3 lin`, `rho3 circ`: motion programs through the CP loop, with the
//! summary, the per-cycle CSV and the plot.
//!
//! Exit status: 0 the program ran to its end, 1 it stopped at a limit, a failed
//! transformation or a move that cannot be planned (the data up to there is still written),
//! 2 an error (bad program file or options, an output that cannot be written).

// Axis loops index the speeds and limits in parallel.
#![allow(clippy::needless_range_loop)]

use std::fmt::Write as _;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressStyle};
use rho3_motion::program::{ori_from_name, DEFAULT_ACCEL_MM_S2, PRESS_TENDING_NAME};
use rho3_motion::run::median_max;
use rho3_motion::{Move, MoveKind, Program, Run};
use rho3_t35::df_lin::Ori;
use rho3_t35::timelaw::{Profile, IPO_DEFAULT_S};
use rho3_t35::{rtran, REALFELD};

use crate::cmd_trafo::load_md;
use rho3_io::number::write_f64;
use crate::CliError;

/// Options shared by `run`, `lin` and `circ`.
#[derive(Clone, Debug, Default)]
pub struct OutOpts {
    /// Machine data; `None`: the embedded piap120.
    pub md: Option<PathBuf>,
    /// Per-cycle CSV.
    pub csv: Option<PathBuf>,
    /// Plot (.svg or .png).
    pub plot: Option<PathBuf>,
    /// No progress bar.
    pub quiet: bool,
}

/// A single LIN or CIRC move from the command line.
#[derive(Clone, Debug)]
pub struct OneMove {
    /// Start pose X,Y,Z,O,A,T.
    pub from: Option<[f64; 6]>,
    /// Start axes MK1..MK6.
    pub from_axes: Option<[f64; 6]>,
    /// Target pose.
    pub to: [f64; 6],
    /// CIRC auxiliary point.
    pub via: Option<[f64; 3]>,
    /// Path speed (mm/s).
    pub speed: f64,
    /// Path acceleration (mm/s²).
    pub accel: Option<f64>,
    /// Orientation mode name.
    pub ori: Option<String>,
    /// IPO cycle (ms).
    pub ipo_ms: Option<f64>,
    /// `trapezoid` or `scurve`.
    pub profile: Option<String>,
    /// Override (percent).
    pub override_pct: f64,
}

/// Parses `X,Y,Z,...` with exactly `N` numbers.
pub fn parse_list<const N: usize>(s: &str) -> Result<[f64; N], String> {
    let v: Vec<&str> = s.split(',').map(str::trim).collect();
    if v.len() != N {
        return Err(format!(
            "expected {N} comma-separated numbers, got {}",
            v.len()
        ));
    }
    let mut out = [0.0; N];
    for (i, f) in v.iter().enumerate() {
        out[i] = f
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("`{f}` is not a finite number"))?;
    }
    Ok(out)
}

fn program_error(errs: Vec<rho3_md::MdError>) -> CliError {
    CliError::Usage(
        errs.iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join("\nrho3: "),
    )
}

/// `rho3 run [PROGRAM]`.
pub fn run_program(path: Option<&Path>, o: &OutOpts) -> Result<bool, CliError> {
    let program = match path {
        Some(p) => rho3_motion::load_program(p).map_err(program_error)?,
        None => rho3_motion::press_tending(),
    };
    execute(&program, o)
}

/// `rho3 lin` / `rho3 circ`.
pub fn run_one(m: &OneMove, o: &OutOpts) -> Result<bool, CliError> {
    let (md, md_name) = load_md(o.md.as_deref())?;
    let circ = m.via.is_some();
    let ori = match &m.ori {
        None if circ => Ori::Path,
        None => Ori::Var,
        Some(s) => match ori_from_name(s) {
            Some(Ori::Path) if !circ => {
                return Err(CliError::Usage("--ori path is for `rho3 circ` only".into()))
            }
            Some(x) => x,
            None => {
                return Err(CliError::Usage(format!(
                    "--ori: `{s}` is not one of var, constant, joint{}",
                    if circ { ", path" } else { "" }
                )))
            }
        },
    };
    let profile = match m.profile.as_deref() {
        None | Some("trapezoid") => Profile::Trapezoid,
        Some("scurve") => Profile::SCurve,
        Some(s) => {
            return Err(CliError::Usage(format!(
                "--profile: `{s}` is not trapezoid or scurve"
            )))
        }
    };
    let positive = |name: &str, x: f64| {
        if x.is_finite() && x > 0.0 {
            Ok(x)
        } else {
            Err(CliError::Usage(format!(
                "{name} must be a finite number > 0, got {x}"
            )))
        }
    };
    let speed = positive("--speed", m.speed)?;
    let accel = positive("--accel", m.accel.unwrap_or(DEFAULT_ACCEL_MM_S2))?;
    if !(m.override_pct > 0.0 && m.override_pct <= 100.0) {
        return Err(CliError::Usage(format!(
            "--override must be in 0 < x <= 100, got {}",
            m.override_pct
        )));
    }
    let ipo_s = match m.ipo_ms {
        None => IPO_DEFAULT_S,
        Some(ms) if (0.1..=100.0).contains(&ms) => ms / 1000.0,
        Some(ms) => {
            return Err(CliError::Usage(format!(
                "--ipo-ms must be 0.1 to 100, got {ms}"
            )))
        }
    };
    let start = match (m.from_axes, m.from) {
        (Some(a), None) => a,
        (None, Some(p)) => {
            // The solution nearest all-zero axes.
            let mut t35 = rho3_t35::T35::default();
            md.install(&mut t35, 1).map_err(|err| {
                CliError::Md(rho3_md::MdError::Core {
                    file: md_name.clone(),
                    err,
                })
            })?;
            let mut rk: REALFELD = [0.0; 20];
            rk[..6].copy_from_slice(&p);
            let mut mk: REALFELD = [0.0; 20];
            rtran(&mut t35.TRAFO_GLOBAL[0], &rk, &mut mk).map_err(|e| {
                CliError::Usage(format!(
                    "--from: the pose has no solution: TRANS_ERR {} ({e})",
                    e.code()
                ))
            })?;
            [mk[0], mk[1], mk[2], mk[3], mk[4], mk[5]]
        }
        _ => {
            return Err(CliError::Usage(
                "give exactly one of --from and --from-axes".into(),
            ))
        }
    };
    let mut lim = rho3_motion::program::default_limits();
    lim.path.vel = speed;
    lim.path.acc = accel;
    lim.path.dec = accel;
    lim.path.jerk = 10.0 * accel;
    let kind = match m.via {
        None => MoveKind::Lin { to: m.to, ori, lim },
        Some(via) => MoveKind::Circ {
            via,
            to: m.to,
            ori,
            lim,
        },
    };
    let name = if circ { "circ" } else { "lin" };
    let program = Program {
        file: "<command line>".into(),
        name: format!("rho3 {name}"),
        ipo_s,
        profile,
        start,
        moves: vec![Move {
            name: name.into(),
            loc: rho3_md::Loc::file_only("<command line>"),
            kind,
            override_pct: m.override_pct,
        }],
    };
    execute(&program, o)
}

fn progress_bar(moves: usize, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    ProgressBar::new(moves as u64).with_style(
        ProgressStyle::with_template("{bar:30} move {pos}/{len} {msg} {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    )
}

/// Runs, prints the summary, writes the CSV and the plot. `Ok(true)`: ran to the end.
fn execute(program: &Program, o: &OutOpts) -> Result<bool, CliError> {
    if let Some(p) = &o.plot {
        let ext = p
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        if !matches!(ext.as_deref(), Some("svg" | "png")) {
            return Err(CliError::Usage(format!(
                "--plot {}: the file must end in .svg or .png",
                p.display()
            )));
        }
    }
    let (md, md_name) = load_md(o.md.as_deref())?;
    let pb = progress_bar(program.moves.len(), o.quiet);
    let mut last_no = 0;
    let run = rho3_motion::run(program, &md, &mut |p| {
        if p.no != last_no {
            pb.set_position(p.no as u64 - 1);
            last_no = p.no;
        }
        if p.k % 16 == 0 || p.k == p.n {
            pb.set_message(format!("cycle {}/{}", p.k, p.n));
        }
    })?;
    pb.finish_and_clear();
    let prog_name = if program.file == PRESS_TENDING_NAME {
        PRESS_TENDING_NAME.to_string()
    } else {
        program.file.clone()
    };
    let text = summary(&run, &prog_name, &md_name, program);
    crate::print(&text)?;
    if let Some(p) = &o.csv {
        write_csv(&run, p)?;
    }
    if let Some(p) = &o.plot {
        rho3_plot::plot(&run, p).map_err(|e| CliError::io(&p.display().to_string(), e))?;
    }
    if let Some(s) = &run.stop {
        eprintln!("rho3: {s}");
    }
    Ok(run.stop.is_none())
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

/// The summary: one line per move, the axes' peak speeds against their limits, totals and
/// the compute time per cycle.
pub fn summary(run: &Run, prog: &str, md: &str, program: &Program) -> String {
    let mut s = String::new();
    let ipo_ms = run.ipo_s * 1000.0;
    let profile = match program.profile {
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
        let _ = writeln!(
            s,
            "{:>3}  {:<22} {:<14} {:>6} {:>7.3} {:>9} {:>11} {:>11} {:>4}  {}",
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
    s.push_str(",trans_err,iter,dev_mm,dev_deg,tcp_mm_s\n");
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
        s.push('\n');
    }
    s
}

fn write_csv(run: &Run, path: &Path) -> Result<(), CliError> {
    Ok(rho3_io::output::write_file(path, csv_text(run).as_bytes())?)
}
