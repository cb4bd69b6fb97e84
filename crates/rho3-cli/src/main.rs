//! `rho3`: the command line of the rho3 transformation T35 (PIAP 120/150 kg robot).
//!
//! Commands: `run` (a motion program through the CP loop: the main job), `lin`, `circ` (one
//! move), `vtran`, `rtran` (point files through the transformation), `md check`, `md show`
//! (machine data), `diff` (numeric diff of result files), `layout` (the record layout),
//! `calibrate` (kinematic calibration, its pose selection and simulation), `demo` (a first
//! look). Exit status: 0 success, 1 a "no" (`diff` found differences, a program stopped, a
//! single point has no solution), 2 an error. Reference: docs/cli.md. The work is in the
//! library crates; this binary parses arguments, handles files and prints.
// The doc comments of the argument structs are clap's help text, where `[zero]` and
// `x,y,z[,o,a,t]` mean TOML tables and optional columns, not intra-doc links.
#![allow(rustdoc::broken_intra_doc_links)]

mod cmd_calib;
mod cmd_md;
mod cmd_run;
mod cmd_trafo;

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::cmd_trafo::{Direction, RtranMode};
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
    /// A point file cannot be run through the transformation.
    #[error(transparent)]
    Trafo(#[from] rho3_io::trafo::TrafoError),
    /// Two result files cannot be compared.
    #[error(transparent)]
    Diff(#[from] rho3_io::diff::DiffError),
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

/// The rho3 transformation T35 of the PIAP 120/150 kg robot: motion programs, VTRAN/RTRAN
/// over points and point files, machine data, a numeric diff, calibration.
///
/// Exit status: 0 success; 1 a result that is "no": `diff` found differences, `run`, `lin`
/// or `circ` stopped (an axis limit, a failed transformation, a move that cannot be
/// planned), `vtran --axes` or `rtran --pose` has no solution; 2 an error (bad file,
/// option or machine data; an output that cannot be written). Start with `rho3 run`; the
/// reference is docs/cli.md.
#[derive(Parser, Debug)]
#[command(name = "rho3", version, about, long_about)]
struct Cli {
    /// Quiet: no progress bar and no summary, only errors and warnings (results on stdout
    /// or in the output files are unchanged).
    #[arg(short, long, global = true)]
    quiet: bool,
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
    Run(cmd_run::RunArgs),
    /// One LIN move from the command line (see `run` for outputs and exit status).
    Lin(cmd_run::MoveArgs),
    /// One CIRC move through --via from the command line.
    Circ(cmd_run::CircArgs),
    /// VTRANP35: machine axes MK (deg) to the TCP RK (mm, deg), over a point file or one
    /// point (--axes).
    ///
    /// Input header `id,kin,mk1,...,mkN,rk1,...,rkN` (N = 6..20); rk* are the incoming RK
    /// (rk4..rk6 = old O, A, T). Output header `id,trans_err,iter,rk1,...,rkN`; a failed row
    /// (trans_err > 0) keeps its incoming RK. Exit 0 (a file: failed rows are counted), 1
    /// when the one point of --axes fails.
    Vtran(cmd_trafo::VtranArgs),
    /// RTRANP35: the TCP RK (mm, deg) to machine axes MK (deg), over a point file or one
    /// pose (--pose).
    ///
    /// Input header `id,kin,rk1,...,rkN,mk1,...,mkN` (N = 6..20), mk* the old axes, or
    /// vtran's output `id,trans_err,iter,rk1,...,rkN` (slot --kin, old axes 0). The result is
    /// the solution nearest the old axes (the largest axis change, ties by the Euclidean
    /// norm). Output header `id,trans_err,iter,mk1,...,mkN`; a failed row keeps its incoming
    /// MK. --all: every solution, one row each (id ID.RANK), with the configuration as
    /// columns; --cfg LABEL: the nearest solution in that configuration.
    Rtran(cmd_trafo::RtranArgs),
    /// Machine data: check or show TOML files.
    #[command(subcommand)]
    Md(MdCmd),
    /// Numeric diff of two CSV result files (e.g. Rust vs the Pascal golden output).
    ///
    /// A number passes when |a-b| <= abs or |a-b|/max(|a|,|b|) <= rel (either; --strict:
    /// both). Without --abs/--rel: abs 1e-9. kin and trans_err are compared exactly, iter
    /// exactly but for information only, rk4..rk6 modulo 360. Rows are matched by id.
    /// Exit 0 equal, 1 different, 2 error.
    Diff(rho3_io::diff::DiffOpts),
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
    Calibrate(cmd_calib::CalibrateCmd),
    /// A first look: VTRAN then RTRAN on a few joint vectors with the embedded piap120.
    Demo,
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
    /// Write the machine data as C to stdout: a TTRAN initialiser and an init function for
    /// firmware without a file system (docs/ffi.md, "Firmware").
    ExportC {
        /// The file.
        #[arg(value_name = "FILE")]
        file: PathBuf,
        /// The C name: RHO3_MD_{NAME} and rho3_md_init_{name} [default: the file stem].
        #[arg(long)]
        name: Option<String>,
    },
}

fn print(s: &str) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    out.write_all(s.as_bytes())
        .and_then(|()| out.flush())
        .map_err(CliError::Stdout)
}

fn finished(complete: bool) -> ExitCode {
    if complete {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

fn run(cli: Cli) -> Result<ExitCode, CliError> {
    let q = cli.quiet;
    match cli.cmd {
        Cmd::Run(a) => Ok(finished(cmd_run::run_program(&a, q)?)),
        Cmd::Lin(a) => Ok(finished(cmd_run::run_one(&a, None, q)?)),
        Cmd::Circ(a) => Ok(finished(cmd_run::run_one(&a.m, Some(a.via), q)?)),
        Cmd::Vtran(a) => match &a.axes {
            Some(mk) => Ok(finished(cmd_trafo::run_point(
                Direction::Vtran,
                &a.t,
                RtranMode::Nearest,
                &mk.0,
                &[],
                q,
            )?)),
            None => cmd_trafo::run(Direction::Vtran, &a.t, RtranMode::Nearest, q)
                .map(|_| ExitCode::SUCCESS),
        },
        Cmd::Rtran(a) => match a.pose {
            Some(p) => Ok(finished(cmd_trafo::run_point(
                Direction::Rtran,
                &a.t,
                a.mode(),
                &p,
                &a.old.unwrap_or([0.0; 6]),
                q,
            )?)),
            None => cmd_trafo::run(Direction::Rtran, &a.t, a.mode(), q).map(|_| ExitCode::SUCCESS),
        },
        Cmd::Md(MdCmd::Check { files, all }) => Ok(if cmd_md::check(&files, all, q) {
            ExitCode::SUCCESS
        } else {
            ExitCode::from(2)
        }),
        Cmd::Md(MdCmd::Show { file }) => {
            print(&cmd_md::show(file.as_ref())?).map(|()| ExitCode::SUCCESS)
        }
        Cmd::Md(MdCmd::ExportC { file, name }) => {
            let stem = file.file_stem().map(|s| s.to_string_lossy().into_owned());
            let name = name.or(stem).unwrap_or_default();
            let c = rho3_md::load_file(&file)?.to_c(&name, &file.display().to_string())?;
            print(&c).map(|()| ExitCode::SUCCESS)
        }
        Cmd::Diff(a) => {
            let (report, equal) = rho3_io::diff::run(&a)?;
            if !q {
                print(&report)?;
            }
            Ok(finished(equal))
        }
        Cmd::Layout => print(&cmd_md::layout()).map(|()| ExitCode::SUCCESS),
        Cmd::Calibrate(c) => print(&cmd_calib::run(&c, q)?).map(|()| ExitCode::SUCCESS),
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
