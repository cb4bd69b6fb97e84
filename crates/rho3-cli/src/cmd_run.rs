//! `rho3 run`, `rho3 lin`, `rho3 circ`: a motion program through the CP loop (rho3-motion),
//! its summary, the per-cycle CSV and the plot.
//!
//! Exit status: 0 the program ran to its end, 1 it stopped at a limit, a failed
//! transformation or a move that cannot be planned (the data up to there is still written),
//! 2 an error (bad program file or options, an output that cannot be written).

use std::io::IsTerminal;
use std::path::PathBuf;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rho3_io::Outputs;
use rho3_motion::program::{ori_from_name, SingleKey, PRESS_TENDING_NAME};
use rho3_motion::var::CpVel;
use rho3_motion::{Program, SingleMove, SingleMoveError, Start};
use rho3_plot::Format;
use rho3_t35::df_lin::Ori;
use rho3_t35::timelaw::Profile;

use crate::cmd_trafo::load_md;
use crate::CliError;

/// The outputs of `run`, `lin` and `circ`.
#[derive(Args, Debug)]
pub struct OutArgs {
    /// Machine-data TOML file [default: the embedded fixtures/md/piap120.toml].
    #[arg(long, value_name = "FILE")]
    pub md: Option<PathBuf>,
    /// Write the per-cycle data as CSV (the point-file number format; `rho3 diff` compares
    /// two runs).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write a plot: axis angles, axis speeds against their limits, TCP speed, path
    /// deviation, the path from above and from the side. `.svg` or `.png`.
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    pub plot: Option<PathBuf>,
    /// The complete model of the calibration (`calibrate --complete-out`; --md must be the
    /// calibrated machine data written with it): every cycle gets the position the real robot
    /// reaches and its error against the programmed target (CSV columns real_x..real_err_mm),
    /// the summary the maximum and RMS, the plot a panel.
    #[arg(long, value_name = "COMPLETE.toml")]
    pub accuracy: Option<PathBuf>,
    /// With --accuracy: the program before compensation (`calibrate compensate`'s input); the
    /// error is then taken against its targets at the same move and path parameter.
    #[arg(long, value_name = "ORIGINAL.toml", requires = "accuracy")]
    pub intended: Option<PathBuf>,
}

/// `rho3 run`.
#[derive(Args, Debug)]
pub struct RunArgs {
    /// Program TOML file, `-` for standard input [default: the embedded
    /// fixtures/programs/press_tending.toml].
    #[arg(value_name = "PROGRAM.toml")]
    pub program: Option<PathBuf>,
    /// Program override (percent of every move's speeds, on top of its own override_pct),
    /// 0 < PCT <= 100.
    #[arg(long = "override", value_name = "PCT", allow_negative_numbers = true)]
    pub override_pct: Option<f64>,
    /// IPO cycle (ms), 0.1 to 100, instead of the program's ipo_ms.
    #[arg(long, value_name = "MS", allow_negative_numbers = true)]
    pub ipo_ms: Option<f64>,
    /// Time law, instead of the program's profile.
    #[arg(long, value_enum)]
    pub profile: Option<ProfileArg>,
    /// Exact stops everywhere: every approximation the program asks for is reported and
    /// ignored (to compare cycle times with the blended run).
    #[arg(long)]
    pub no_approx: bool,
    #[command(flatten)]
    pub cp: CpArgs,
    #[command(flatten)]
    pub out: OutArgs,
}

/// The path speed of CP moves and the wrist singularity, over the program's keys.
#[derive(Args, Debug)]
pub struct CpArgs {
    /// Path speed of every CP move: `constant` (the programmed speed; an axis over its limit
    /// stops the program) or `var` (planned ahead within every limit, reduced only where it
    /// must be) [default: each move's cp_vel, else constant].
    #[arg(long, value_enum, value_name = "MODE")]
    pub cp_vel: Option<CpVelArg>,
    /// Near θ5 = 0 the orientation of every CP move may leave the programmed one by up to DEG
    /// degrees (0 < DEG <= 10) so that the wrist passes (position exact) [default: each
    /// move's sing_ori_tol_deg, else none].
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub sing_ori_tol: Option<f64>,
}

/// `--cp-vel`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum CpVelArg {
    /// The programmed path speed throughout (KUKA #CONSTANT, the rho3 controller).
    Constant,
    /// The path speed planned within every limit (KUKA #VAR_ALL).
    Var,
}

impl CpArgs {
    /// The run options they set.
    fn options(&self, no_approx: bool) -> Result<rho3_motion::RunOptions, CliError> {
        if let Some(d) = self.sing_ori_tol {
            if !rho3_motion::program::sing_tol_ok(d) {
                return Err(CliError::Usage(format!(
                    "--sing-ori-tol {}, got {}",
                    rho3_motion::program::SING_TOL_RULE,
                    rho3_md::tree::fmt_num(d)
                )));
            }
        }
        Ok(rho3_motion::RunOptions {
            no_approx,
            cp_vel: self.cp_vel.map(|v| match v {
                CpVelArg::Constant => CpVel::Constant,
                CpVelArg::Var => CpVel::Var,
            }),
            sing_ori_tol_deg: self.sing_ori_tol,
        })
    }
}

/// `rho3 lin` (and, with `--via`, `rho3 circ`).
#[derive(Args, Debug)]
#[command(group(clap::ArgGroup::new("start").required(true).args(["from", "from_axes"])))]
pub struct MoveArgs {
    /// Start pose X,Y,Z,O,A,T (mm, deg); the start axes are the RTRANP35 solution nearest
    /// all-zero axes. One of --from and --from-axes is required.
    #[arg(long, value_name = "X,Y,Z,O,A,T", value_parser = parse_list::<6>, allow_hyphen_values = true)]
    pub from: Option<[f64; 6]>,
    /// Start axes MK1,...,MK6 (deg), instead of --from.
    #[arg(long, value_name = "MK1,...,MK6", value_parser = parse_list::<6>, allow_hyphen_values = true)]
    pub from_axes: Option<[f64; 6]>,
    /// Target pose X,Y,Z,O,A,T (mm, deg).
    #[arg(long, value_name = "X,Y,Z,O,A,T", value_parser = parse_list::<6>, allow_hyphen_values = true)]
    pub to: [f64; 6],
    /// Path speed (mm/s), > 0.
    #[arg(
        long,
        value_name = "MM/S",
        default_value_t = 1000.0,
        allow_negative_numbers = true
    )]
    pub speed: f64,
    /// Path acceleration and deceleration (mm/s²), > 0.
    #[arg(long, value_name = "MM/S2", default_value_t = rho3_motion::program::DEFAULT_ACCEL_MM_S2, allow_negative_numbers = true)]
    pub accel: f64,
    /// Orientation: var, constant, joint (circ also: path) [default: var; circ: path].
    #[arg(long, value_name = "MODE", value_parser = parse_ori)]
    pub ori: Option<Ori>,
    /// IPO cycle (ms), 0.1 to 100.
    #[arg(
        long,
        value_name = "MS",
        default_value_t = 12.0,
        allow_negative_numbers = true
    )]
    pub ipo_ms: f64,
    /// Time law.
    #[arg(long, value_enum, default_value_t = ProfileArg::Trapezoid)]
    pub profile: ProfileArg,
    /// Override (percent of the speeds), 0 < PCT <= 100.
    #[arg(
        long = "override",
        value_name = "PCT",
        default_value_t = 100.0,
        allow_negative_numbers = true
    )]
    pub override_pct: f64,
    #[command(flatten)]
    pub cp: CpArgs,
    #[command(flatten)]
    pub out: OutArgs,
}

/// `rho3 circ`.
#[derive(Args, Debug)]
pub struct CircArgs {
    /// Auxiliary point X,Y,Z (mm): the circle runs from the start through it to --to.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_list::<3>, allow_hyphen_values = true)]
    pub via: [f64; 3],
    #[command(flatten)]
    pub m: MoveArgs,
}

/// A time law.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProfileArg {
    /// Trapezoidal speed.
    Trapezoid,
    /// Jerk-limited S-curve.
    Scurve,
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

fn parse_ori(s: &str) -> Result<Ori, String> {
    ori_from_name(s).ok_or_else(|| format!("`{s}` is not one of var, constant, joint, path"))
}

fn program_error(errs: Vec<rho3_md::MdError>) -> CliError {
    CliError::Usage(
        errs.iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join("\nrho3: "),
    )
}

/// The file name messages use for a program read from standard input.
pub const STDIN_NAME: &str = "<stdin>";

/// `rho3 run [PROGRAM]`.
pub fn run_program(a: &RunArgs, quiet: bool) -> Result<bool, CliError> {
    let mut program = match &a.program {
        Some(p) if p.as_os_str() == "-" => {
            let mut text = String::new();
            std::io::Read::read_to_string(&mut std::io::stdin(), &mut text)
                .map_err(|e| CliError::Usage(format!("{STDIN_NAME}: cannot read: {e}")))?;
            rho3_motion::parse_program(&text, STDIN_NAME).map_err(program_error)?
        }
        Some(p) => rho3_motion::load_program(p).map_err(program_error)?,
        None => rho3_motion::press_tending(),
    };
    if let Some(ov) = a.override_pct {
        if !(ov > 0.0 && ov <= 100.0) {
            return Err(range_error(SingleKey::Override, ov));
        }
        for m in &mut program.moves {
            m.override_pct *= ov / 100.0;
        }
    }
    if let Some(ms) = a.ipo_ms {
        if !rho3_motion::program::ipo_ms_ok(ms) {
            return Err(range_error(SingleKey::IpoMs, ms));
        }
        program.ipo_s = ms / 1000.0;
    }
    if let Some(p) = a.profile {
        program.profile = profile_of(p);
    }
    let opts = a.cp.options(a.no_approx)?;
    execute(&program, &a.out, &opts, quiet)
}

fn range_error(key: SingleKey, got: f64) -> CliError {
    CliError::Usage(format!(
        "{} {}, got {}",
        flag(key),
        key.rule(),
        rho3_md::tree::fmt_num(got)
    ))
}

fn profile_of(p: ProfileArg) -> Profile {
    match p {
        ProfileArg::Trapezoid => Profile::Trapezoid,
        ProfileArg::Scurve => Profile::SCurve,
    }
}

/// The command-line name of a single move's value.
fn flag(k: SingleKey) -> &'static str {
    match k {
        SingleKey::Speed => "--speed",
        SingleKey::Accel => "--accel",
        SingleKey::Override => "--override",
        SingleKey::IpoMs => "--ipo-ms",
    }
}

/// `rho3 lin` / `rho3 circ`.
pub fn run_one(a: &MoveArgs, via: Option<[f64; 3]>, quiet: bool) -> Result<bool, CliError> {
    let (md, _) = load_md(a.md_path())?;
    let start = match (a.from_axes, a.from) {
        (Some(x), None) => Start::Axes(x),
        (None, Some(p)) => Start::Pose(p),
        _ => {
            return Err(CliError::Usage(
                "give exactly one of --from and --from-axes".into(),
            ))
        }
    };
    let m = SingleMove {
        via,
        speed_mm_s: a.speed,
        accel_mm_s2: a.accel,
        ori: a.ori,
        ipo_ms: a.ipo_ms,
        profile: profile_of(a.profile),
        override_pct: a.override_pct,
        ..SingleMove::new(start, a.to)
    };
    let program = Program::single_move(&m, &md).map_err(|e| match e {
        SingleMoveError::Range { key, got } => range_error(key, got),
        SingleMoveError::PathOnLin => CliError::Usage("--ori path is for `rho3 circ` only".into()),
        SingleMoveError::StartPose(e) => {
            CliError::Usage(format!("--from: the pose has no solution: {e}"))
        }
        SingleMoveError::Md(e) => CliError::Md(e),
        other => CliError::Usage(other.to_string()),
    })?;
    let opts = a.cp.options(false)?;
    execute(&program, &a.out, &opts, quiet)
}

impl MoveArgs {
    fn md_path(&self) -> Option<&std::path::Path> {
        self.out.md.as_deref()
    }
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
/// Every output path is checked before the run; the files are written together at the end.
fn execute(
    program: &Program,
    o: &OutArgs,
    opts: &rho3_motion::RunOptions,
    quiet: bool,
) -> Result<bool, CliError> {
    let format = o.plot.as_deref().map(Format::of).transpose()?;
    let mut outputs = Outputs::new();
    let csv = o.csv.as_deref().map(|p| outputs.add(p)).transpose()?;
    let plot = o
        .plot
        .as_deref()
        .map(|p| outputs.add_keeping_extension(p))
        .transpose()?;
    let (md, md_name) = load_md(o.md.as_deref())?;
    let accuracy = o
        .accuracy
        .as_deref()
        .map(|p| {
            let name = p.display().to_string();
            let cf = rho3_calib::complete::CompleteFile::load(p)?;
            let c = rho3_calib::compensate::Compensator::new(&md, &md_name, &cf, &name)?;
            Ok::<_, CliError>((c, name))
        })
        .transpose()?;
    let pb = progress_bar(program.moves.len(), quiet);
    let mut last_no = 0;
    let run = rho3_motion::run_with(program, &md, opts, &mut |p| {
        if p.no != last_no {
            pb.set_position(p.no as u64 - 1);
            last_no = p.no;
        }
        if p.k % 16 == 0 || p.k == p.n {
            pb.set_message(format!("cycle {}/{}", p.k, p.n));
        }
    })?;
    pb.finish_and_clear();
    if run.is_empty() {
        // Stopped before its first cycle: one message, and nothing to show or write.
        let stop = run.stop.as_ref().map_or(String::new(), ToString::to_string);
        eprintln!("rho3: {stop} (no cycle ran, nothing written)");
        return Ok(false);
    }
    let intended = match &o.intended {
        Some(p) => {
            let prog = rho3_motion::load_program(p).map_err(program_error)?;
            if prog.moves.len() != program.moves.len() {
                return Err(CliError::Usage(format!(
                    "--intended {}: {} moves, the program has {}",
                    p.display(),
                    prog.moves.len(),
                    program.moves.len()
                )));
            }
            Some(rho3_motion::run(&prog, &md, &mut |_| {})?)
        }
        None => None,
    };
    let against = match &o.intended {
        Some(p) => format!("the intended target of {}", p.display()),
        None => "the programmed target".to_string(),
    };
    let acc = accuracy
        .as_ref()
        .map(|(c, name)| (rho3_calib::along::of_run(&run, c, intended.as_ref()), name));
    if !quiet {
        let prog_name = if program.file == PRESS_TENDING_NAME {
            PRESS_TENDING_NAME
        } else {
            &program.file
        };
        let mut s = rho3_motion::summary(&run, prog_name, &md_name, program.profile);
        if let Some((a, name)) = &acc {
            s.push_str(&a.summary(name, &against));
        }
        crate::print(&s)?;
    }
    if let Some(i) = csv {
        let text = rho3_motion::csv_text(&run);
        let text = match &acc {
            Some((a, _)) => a.csv(&text),
            None => text,
        };
        outputs.write(i, text.as_bytes())?;
    }
    if let (Some(i), Some(f)) = (plot, format) {
        let path = outputs.get(i).temp_path().to_path_buf();
        match &acc {
            Some((a, name)) => {
                rho3_plot::render_with(&run, &a.panel(&run, name, &against), f, &path)
            }
            None => rho3_plot::render(&run, f, &path),
        }
        .map_err(|e| CliError::Usage(format!("--plot: {e}")))?;
    }
    outputs.commit()?;
    if let Some(s) = &run.stop {
        eprintln!("rho3: {s}");
    }
    Ok(run.stop.is_none())
}
