//! `rho3`: the command line of the rho3 transformation T35 (PIAP 120/150 kg robot).
//!
//! Commands: `run` (a motion program through the CP loop: the main job), `lin`, `circ` (one
//! move), `vtran`, `rtran` (point files through the transformation), `md check`, `md show`
//! (machine data), `diff` (numeric diff of result files), `layout` (the record layout),
//! `calibrate` (kinematic calibration, its pose selection and simulation), `demo` (a first
//! look). Exit status: 0 success (for `diff`: equal; for `run`: the program ran to its end),
//! 1 `diff` found differences or `run` stopped at a limit, 2 an error. Reference: docs/cli.md.
// The doc comments of the argument structs are clap's help text, where `[zero]` and
// `x,y,z[,o,a,t]` mean TOML tables and optional columns, not intra-doc links.
#![allow(rustdoc::broken_intra_doc_links)]

mod cmd_calib;
mod cmd_md;
mod cmd_run;
mod cmd_trafo;
mod diff;

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};

use crate::cmd_trafo::{Direction, RtranMode, TrafoOpts};
use rho3_io::CsvError;

/// An error that ends a command with exit status 2.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// Machine data could not be loaded.
    #[error(transparent)]
    Md(#[from] rho3_md::MdError),
    /// A CSV file is malformed or unreadable.
    #[error(transparent)]
    Csv(#[from] CsvError),
    /// An output cannot be written.
    #[error(transparent)]
    Output(#[from] rho3_io::OutputError),
    /// Standard output could not be written.
    #[error("<stdout>: {0}")]
    Stdout(std::io::Error),
    /// An output failed while being written.
    #[error("{file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// The reason.
        source: std::io::Error,
    },
    /// Options that do not fit together or name nothing.
    #[error("{0}")]
    Usage(String),
    /// A calibration input is bad or cannot calibrate.
    #[error(transparent)]
    Calib(#[from] rho3_calib::CalibError),
}

impl CliError {
    /// An output error on `file`.
    pub fn io(file: &str, source: std::io::Error) -> CliError {
        CliError::Io {
            file: file.to_string(),
            source,
        }
    }
}

/// The rho3 transformation T35 of the PIAP 120/150 kg robot: machine data, VTRAN/RTRAN over
/// CSV point files, a numeric diff for their results, and the record layout.
///
/// Exit status: 0 success (diff: equal), 1 diff found differences, 2 error.
/// Start with `rho3 run`; the reference is docs/cli.md.
#[derive(Parser, Debug)]
#[command(name = "rho3", version, about, long_about)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand, Debug)]
enum Cmd {
    /// Run a motion program (PTP, LIN, CIRC) IPO cycle by IPO cycle through RTRANP35.
    ///
    /// Without PROGRAM: the embedded press-tending cycle on the embedded piap120 machine
    /// data. Prints a summary per move and in total. Exit 0 when the program ran to its end,
    /// 1 when it stopped (axis limit, failed transformation, a move that cannot be planned;
    /// the data up to there is still written), 2 for a bad program file or option.
    Run(RunArgs),
    /// One LIN move from the command line (see `run` for outputs and exit status).
    Lin(MoveArgs),
    /// One CIRC move through --via from the command line.
    Circ(CircArgs),
    /// VTRANP35 over a point file: machine axes MK (deg) to the TCP RK (mm, deg).
    ///
    /// Input header `id,kin,mk1,...,mkN,rk1,...,rkN` (N = 6..20); rk* are the incoming RK
    /// (rk4..rk6 = old O, A, T). Output header `id,trans_err,iter,rk1,...,rkN`; a failed row
    /// (trans_err > 0) keeps its incoming RK.
    Vtran(TrafoArgs),
    /// RTRANP35 over a point file: the TCP RK (mm, deg) to machine axes MK (deg).
    ///
    /// Input header `id,kin,rk1,...,rkN,mk1,...,mkN` (N = 6..20); mk* are the old axes. The
    /// result is the solution nearest them (the largest axis change, ties by the Euclidean
    /// norm). Output header `id,trans_err,iter,mk1,...,mkN`; a failed row keeps its
    /// incoming MK. --all: every solution, one row each (id ID.RANK), with the
    /// configuration as columns; --cfg LABEL: the nearest solution in that configuration.
    Rtran(RtranArgs),
    /// Machine data: check or show TOML files.
    #[command(subcommand)]
    Md(MdCmd),
    /// Numeric diff of two CSV result files (e.g. Rust vs the Pascal golden output).
    ///
    /// A number passes when |a-b| <= abs or |a-b|/max(|a|,|b|) <= rel (either; --strict:
    /// both). Without --abs/--rel: abs 1e-9. kin and trans_err are compared exactly, iter
    /// exactly but for information only, rk4..rk6 modulo 360. Rows are matched by id.
    /// Exit 0 equal, 1 different, 2 error.
    Diff(DiffArgs),
    /// The record layout this binary was built with: `NAME OFFSET SIZE` per line, the form
    /// of `make -C pascal_ref layout` (pascal_ref/build/layout.txt).
    Layout,
    /// Kinematic calibration from measured positions (or full poses): identifies L1..L7, the
    /// axis zero offsets and the tool, writes them into a copy of the machine data.
    ///
    /// `rho3 calibrate --md NOMINAL.toml MEAS.csv -o CALIBRATED.toml` fits the T35 model and
    /// the complete model and prints both against the nominal robot. MEAS.csv:
    /// `id,mk1..mk6,x,y,z[,o,a,t]` (deg, mm in the measuring device's frame). Subcommands:
    /// `poses` chooses poses to measure, `simulate` measures a perturbed robot.
    /// Reference: docs/calibration.md.
    Calibrate(CalibrateCmd),
    /// A first look: VTRAN then RTRAN on a few joint vectors with the embedded piap120.
    Demo,
}

#[derive(Args, Debug)]
struct OutArgs {
    /// Machine-data TOML file [default: the embedded fixtures/md/piap120.toml].
    #[arg(long, value_name = "FILE")]
    md: Option<PathBuf>,
    /// Write the per-cycle data as CSV (the point-file number format; `rho3 diff` compares
    /// two runs). Written to a temporary file and renamed at the end.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Write a plot: axis angles, axis speeds against their limits, TCP speed, path
    /// deviation, the path from above and from the side. `.svg` or `.png`.
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    plot: Option<PathBuf>,
    /// No progress bar.
    #[arg(short, long)]
    quiet: bool,
}

#[derive(Args, Debug)]
struct RunArgs {
    /// Program TOML file [default: the embedded fixtures/programs/press_tending.toml].
    #[arg(value_name = "PROGRAM.toml")]
    program: Option<PathBuf>,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Args, Debug)]
struct MoveArgs {
    /// Start pose X,Y,Z,O,A,T (mm, deg); the start axes are the RTRANP35 solution nearest
    /// all-zero axes.
    #[arg(long, value_name = "X,Y,Z,O,A,T", value_parser = cmd_run::parse_list::<6>, allow_hyphen_values = true, conflicts_with = "from_axes", required_unless_present = "from_axes")]
    from: Option<[f64; 6]>,
    /// Start axes MK1..MK6 (deg).
    #[arg(long, value_name = "MK1,...,MK6", value_parser = cmd_run::parse_list::<6>, allow_hyphen_values = true)]
    from_axes: Option<[f64; 6]>,
    /// Target pose X,Y,Z,O,A,T (mm, deg).
    #[arg(long, value_name = "X,Y,Z,O,A,T", value_parser = cmd_run::parse_list::<6>, allow_hyphen_values = true)]
    to: [f64; 6],
    /// Path speed (mm/s).
    #[arg(long, value_name = "MM/S", default_value_t = 1000.0)]
    speed: f64,
    /// Path acceleration and deceleration (mm/s²) [default: 2300].
    #[arg(long, value_name = "MM/S2")]
    accel: Option<f64>,
    /// Orientation: var, constant, joint (circ also: path) [default: var; circ: path].
    #[arg(long, value_name = "MODE")]
    ori: Option<String>,
    /// IPO cycle (ms) [default: 12].
    #[arg(long, value_name = "MS")]
    ipo_ms: Option<f64>,
    /// Time law: trapezoid or scurve [default: trapezoid].
    #[arg(long, value_name = "PROFILE")]
    profile: Option<String>,
    /// Override (percent of the speeds).
    #[arg(long = "override", value_name = "PCT", default_value_t = 100.0)]
    override_pct: f64,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Args, Debug)]
struct CircArgs {
    /// Auxiliary point X,Y,Z (mm): the circle runs from the start through it to --to.
    #[arg(long, value_name = "X,Y,Z", value_parser = cmd_run::parse_list::<3>, allow_hyphen_values = true)]
    via: [f64; 3],
    #[command(flatten)]
    m: MoveArgs,
}

fn out_opts(a: OutArgs) -> cmd_run::OutOpts {
    cmd_run::OutOpts {
        md: a.md,
        csv: a.csv,
        plot: a.plot,
        quiet: a.quiet,
    }
}

fn one_move(a: MoveArgs, via: Option<[f64; 3]>) -> Result<ExitCode, CliError> {
    let m = cmd_run::OneMove {
        from: a.from,
        from_axes: a.from_axes,
        to: a.to,
        via,
        speed: a.speed,
        accel: a.accel,
        ori: a.ori,
        ipo_ms: a.ipo_ms,
        profile: a.profile,
        override_pct: a.override_pct,
    };
    finished(cmd_run::run_one(&m, &out_opts(a.out))?)
}

fn finished(complete: bool) -> Result<ExitCode, CliError> {
    Ok(if complete {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
struct CalibrateCmd {
    #[command(subcommand)]
    sub: Option<CalibSub>,
    #[command(flatten)]
    run: CalibrateArgs,
}

/// Which model's result goes into the machine data.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
enum ModelArg {
    /// L1..L7, zero offsets, tool (what TTRAN and the machine data hold).
    T35,
    /// Four DH errors a joint (Hayati at axes 2/3); only its T35 part is written.
    Complete,
}

impl ModelArg {
    fn kind(self) -> rho3_calib::model::ModelKind {
        match self {
            ModelArg::T35 => rho3_calib::model::ModelKind::T35,
            ModelArg::Complete => rho3_calib::model::ModelKind::Complete,
        }
    }
}

#[derive(Args, Debug)]
struct CalibrateArgs {
    /// Nominal machine data (TOML).
    #[arg(long, value_name = "NOMINAL.toml", required = true)]
    md: Option<PathBuf>,
    /// Measurements: id,mk1..mk6,x,y,z[,o,a,t].
    #[arg(value_name = "MEAS.csv", required = true)]
    meas: Option<PathBuf>,
    /// The calibrated machine data: the nominal file with l1..l7, [zero] and the tool replaced,
    /// comments and every other key kept.
    #[arg(short, long, value_name = "CALIBRATED.toml", required = true)]
    output: Option<PathBuf>,
    /// Also write the registration (robot foot in the device frame) as xyz_mm / oat_deg.
    #[arg(long, value_name = "REG.toml")]
    registration: Option<PathBuf>,
    /// Validation measurements (same format), not used for the fit.
    #[arg(long, value_name = "VAL.csv")]
    validate: Option<PathBuf>,
    /// The model whose result is written.
    #[arg(long, value_enum, default_value_t = ModelArg::T35)]
    model: ModelArg,
    /// Estimate the coupling factors F1..F4 too (T35 model).
    #[arg(long)]
    couplings: bool,
    /// Write a Markdown report: estimates with standard deviations, fixed parameters and why,
    /// correlations, condition number.
    #[arg(long, value_name = "REPORT.md")]
    report: Option<PathBuf>,
    /// Write an SVG plot: error per pose before and after, CDF of the validation errors.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// No summary on stdout.
    #[arg(short, long)]
    quiet: bool,
}

#[derive(Subcommand, Debug)]
enum CalibSub {
    /// Choose poses to measure: random reachable candidates, then greedy addition and
    /// exchange on the observability index O1; prints O1..O4, writes id,mk1..mk6.
    Poses {
        /// Nominal machine data (its [joints] ranges bound the candidates).
        #[arg(long, value_name = "NOMINAL.toml")]
        md: PathBuf,
        /// Poses to choose.
        #[arg(short = 'n', long = "poses", value_name = "N", default_value_t = rho3_calib::poses::DEFAULT_POSES)]
        n: usize,
        /// The pose file to write.
        #[arg(short, long, value_name = "POSES.csv")]
        output: PathBuf,
        /// Random reachable candidates to choose from.
        #[arg(long, value_name = "N", default_value_t = rho3_calib::poses::DEFAULT_CANDIDATES)]
        candidates: usize,
        /// Random seed of the candidates.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Only poses with the TCP at least this high in the robot-foot frame (mm).
        #[arg(long, value_name = "MM")]
        min_z_mm: Option<f64>,
        /// The model whose parameters the poses should identify.
        #[arg(long, value_enum, default_value_t = ModelArg::T35)]
        model: ModelArg,
        /// Full poses (position and orientation) will be measured.
        #[arg(long)]
        full_pose: bool,
        /// Choose the poses at random instead (a validation set, or the baseline).
        #[arg(long)]
        random: bool,
    },
    /// Measurements of a perturbed robot with Gaussian noise, for planning and tests.
    Simulate {
        /// Nominal machine data.
        #[arg(long, value_name = "NOMINAL.toml")]
        md: PathBuf,
        /// The robot's errors and the registration (docs/calibration.md, "Simulation").
        #[arg(long, value_name = "ERRORS.toml")]
        errors: PathBuf,
        /// Noise per coordinate (mm, standard deviation).
        #[arg(long, value_name = "MM", default_value_t = 0.015)]
        noise_mm: f64,
        /// Orientation noise per axis (deg), with --full-pose.
        #[arg(long, value_name = "DEG", default_value_t = 0.0)]
        noise_deg: f64,
        /// Write full poses (o,a,t too).
        #[arg(long)]
        full_pose: bool,
        /// Random seed of the noise.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Poses: id,mk1..mk6 (further columns ignored).
        #[arg(value_name = "POSES.csv")]
        poses: PathBuf,
        /// The measurement file to write.
        #[arg(short, long, value_name = "MEAS.csv")]
        output: PathBuf,
    },
}

#[derive(Args, Debug)]
struct TrafoArgs {
    /// Machine-data TOML file [default: the embedded fixtures/md/piap120.toml].
    #[arg(long, value_name = "FILE")]
    md: Option<PathBuf>,
    /// The KIN slot (1..10) the machine data is loaded into; rows with another kin get
    /// TRANS_ERR 9 (slot not initialised) or 8 (kin out of 1..10).
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(i8).range(1..=10))]
    kin: i8,
    /// Input CSV file, `-` or nothing for standard input.
    #[arg(value_name = "INPUT")]
    input: Option<PathBuf>,
    /// Output CSV file [default: standard output]. Written to a temporary file in the same
    /// directory and renamed at the end: an error or interruption leaves no partial file.
    #[arg(short, long, value_name = "OUTPUT")]
    output: Option<PathBuf>,
    /// No summary line on stderr.
    #[arg(short, long)]
    quiet: bool,
}

#[derive(Args, Debug)]
struct RtranArgs {
    #[command(flatten)]
    t: TrafoArgs,
    /// Every solution of each pose, nearest first: one output row per solution (id
    /// `ID.RANK`), with columns n, rank, cfg, back, below, wrist_neg, index, kuka_s, abb_cfx,
    /// abb_cf1, abb_cf4, abb_cf6 after `iter`.
    #[arg(long, conflicts_with = "cfg")]
    all: bool,
    /// The nearest solution in one configuration: `front|back,up|down,pos|neg[,INDEX]`,
    /// `S=<0..7>[,INDEX]` (KUKA Status) or `cfx=<0..7>[,INDEX]` (ABB). Without INDEX any
    /// branch index; a row whose pose has no solution there gets TRANS_ERR 15.
    #[arg(long, value_name = "LABEL", value_parser = parse_cfg)]
    cfg: Option<(rho3_t35::ik::Config, bool)>,
}

/// A `--cfg` label, and whether it names a branch index.
fn parse_cfg(s: &str) -> Result<(rho3_t35::ik::Config, bool), String> {
    let c = s.parse::<rho3_t35::ik::Config>().map_err(|_| {
        format!(
            "{s:?} is no configuration: use front|back,up|down,pos|neg[,INDEX], S=<0..7>[,INDEX] \
             or cfx=<0..7>[,INDEX]"
        )
    })?;
    let parts = s.split(',').count();
    let with_index = if s.starts_with("S=") || s.starts_with("cfx=") {
        parts == 2
    } else {
        parts == 4
    };
    Ok((c, with_index))
}

#[derive(Subcommand, Debug)]
enum MdCmd {
    /// Validate machine-data files: one line per file; exit 0 when all are valid, 2 otherwise.
    Check {
        /// The files.
        #[arg(required = true, value_name = "FILE")]
        files: Vec<PathBuf>,
        /// Every error of a bad file, not just the first.
        #[arg(long)]
        all: bool,
    },
    /// Show the TTRAN fields and the matrices and case-34 constants of a slot initialised
    /// with them.
    Show {
        /// The file [default: the embedded piap120].
        #[arg(value_name = "FILE")]
        file: Option<PathBuf>,
    },
}

#[derive(Args, Debug)]
struct DiffArgs {
    /// File A (e.g. the Rust output).
    #[arg(value_name = "A.csv")]
    a: PathBuf,
    /// File B (e.g. the Pascal golden output).
    #[arg(value_name = "B.csv")]
    b: PathBuf,
    /// Absolute tolerance for number and angle columns.
    #[arg(long, value_name = "TOL")]
    abs: Option<f64>,
    /// Relative tolerance, |a-b| / max(|a|,|b|).
    #[arg(long, value_name = "TOL")]
    rel: Option<f64>,
    /// A field passes only if both the abs and the rel test pass.
    #[arg(long)]
    strict: bool,
    /// A column's own tolerance, NAME=abs:TOL or NAME=rel:TOL (repeatable).
    #[arg(long = "col", value_name = "NAME=KIND:TOL")]
    cols: Vec<String>,
    /// More angle columns, compared modulo 360 (rk4,rk5,rk6 are by default).
    #[arg(long = "angle", value_name = "NAME,...", value_delimiter = ',')]
    angles: Vec<String>,
    /// More code columns, compared exactly (kin,trans_err are by default).
    #[arg(long = "code", value_name = "NAME,...", value_delimiter = ',')]
    codes: Vec<String>,
    /// Columns left out of the comparison.
    #[arg(long, value_name = "NAME,...", value_delimiter = ',')]
    ignore: Vec<String>,
    /// Differing rows shown side by side.
    #[arg(long, value_name = "N", default_value_t = 10)]
    show: usize,
    /// Count iter differences in the verdict.
    #[arg(long)]
    strict_iter: bool,
}

fn trafo_opts(a: TrafoArgs, mode: RtranMode) -> TrafoOpts {
    TrafoOpts {
        md: a.md,
        kin: a.kin,
        input: a.input,
        output: a.output,
        quiet: a.quiet,
        mode,
    }
}

fn print(s: &str) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    out.write_all(s.as_bytes())
        .and_then(|()| out.flush())
        .map_err(CliError::Stdout)
}

fn run(cli: Cli) -> Result<ExitCode, CliError> {
    match cli.cmd {
        Cmd::Run(a) => finished(cmd_run::run_program(
            a.program.as_deref(),
            &out_opts(a.out),
        )?),
        Cmd::Lin(a) => one_move(a, None),
        Cmd::Circ(a) => one_move(a.m, Some(a.via)),
        Cmd::Vtran(a) => cmd_trafo::run(Direction::Vtran, &trafo_opts(a, RtranMode::Nearest))
            .map(|_| ExitCode::SUCCESS),
        Cmd::Rtran(a) => {
            let mode = match (a.all, a.cfg) {
                (true, _) => RtranMode::All,
                (false, Some((c, i))) => RtranMode::Config(c, i),
                (false, None) => RtranMode::Nearest,
            };
            cmd_trafo::run(Direction::Rtran, &trafo_opts(a.t, mode)).map(|_| ExitCode::SUCCESS)
        }
        Cmd::Md(MdCmd::Check { files, all }) => Ok(if cmd_md::check(&files, all) {
            ExitCode::SUCCESS
        } else {
            ExitCode::from(2)
        }),
        Cmd::Md(MdCmd::Show { file }) => {
            print(&cmd_md::show(file.as_ref())?).map(|()| ExitCode::SUCCESS)
        }
        Cmd::Diff(a) => {
            let o = diff::DiffOpts {
                a: a.a,
                b: a.b,
                abs: a.abs,
                rel: a.rel,
                strict: a.strict,
                cols: a.cols,
                angles: a.angles,
                codes: a.codes,
                ignore: a.ignore,
                show: a.show,
                strict_iter: a.strict_iter,
            };
            let (report, equal) = diff::run(&o)?;
            print(&report)?;
            Ok(if equal {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            })
        }
        Cmd::Layout => print(&cmd_md::layout()).map(|()| ExitCode::SUCCESS),
        Cmd::Calibrate(c) => {
            let out = match c.sub {
                None => {
                    let a = c.run;
                    let (Some(md), Some(meas), Some(output)) = (a.md, a.meas, a.output) else {
                        return Err(CliError::Usage(
                            "calibrate needs --md NOMINAL.toml MEAS.csv -o CALIBRATED.toml".into(),
                        ));
                    };
                    let quiet = a.quiet;
                    let s = cmd_calib::calibrate(&cmd_calib::CalibrateOpts {
                        md,
                        meas,
                        output,
                        registration: a.registration,
                        validate: a.validate,
                        model: a.model.kind(),
                        couplings: a.couplings,
                        report: a.report,
                        plot: a.plot,
                        quiet,
                    })?;
                    if quiet {
                        String::new()
                    } else {
                        s
                    }
                }
                Some(CalibSub::Poses {
                    md,
                    n,
                    output,
                    candidates,
                    seed,
                    min_z_mm,
                    model,
                    full_pose,
                    random,
                }) => cmd_calib::poses(&cmd_calib::PosesOpts {
                    md,
                    n,
                    output,
                    candidates,
                    seed,
                    min_z_mm,
                    model: model.kind(),
                    full_pose,
                    random,
                })?,
                Some(CalibSub::Simulate {
                    md,
                    errors,
                    noise_mm,
                    noise_deg,
                    full_pose,
                    seed,
                    poses,
                    output,
                }) => cmd_calib::simulate(&cmd_calib::SimulateOpts {
                    md,
                    errors,
                    noise_mm,
                    noise_deg,
                    full_pose,
                    seed,
                    poses,
                    output,
                })?,
            };
            print(&out).map(|()| ExitCode::SUCCESS)
        }
        Cmd::Demo => print(&cmd_trafo::demo()?).map(|()| ExitCode::SUCCESS),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("rho3: {e}");
            ExitCode::from(2)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn cli_definition_is_consistent() {
        Cli::command().debug_assert();
    }
}
