//! `rho3 calibrate`, `rho3 calibrate poses`, `rho3 calibrate simulate`: thin commands over
//! `rho3_calib::workflow`. Every output path is checked first; the files are written
//! together at the end, and only once everything has been computed.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use clap::{Args, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use rho3_calib::model::ModelKind;
use rho3_calib::workflow::{self, CalibrateInput, PosesInput, SimulateInput};
use rho3_calib::{meas, sim};
use rho3_io::Outputs;

use crate::CliError;

/// `rho3 calibrate` and its subcommands.
#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct CalibrateCmd {
    #[command(subcommand)]
    sub: Option<CalibSub>,
    #[command(flatten)]
    run: CalibrateArgs,
}

/// Which model's result goes into the machine data.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelArg {
    /// L1..L7, zero offsets, tool (what TTRAN and the machine data hold).
    T35,
    /// Four DH errors a joint (Hayati at axes 2/3); only its T35 part is written.
    Complete,
}

impl ModelArg {
    fn kind(self) -> ModelKind {
        match self {
            ModelArg::T35 => ModelKind::T35,
            ModelArg::Complete => ModelKind::Complete,
        }
    }
}

/// `rho3 calibrate`.
#[derive(Args, Debug)]
pub struct CalibrateArgs {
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
    /// Write the figure: error per pose before and after, CDF of the validation errors; SVG
    /// or PNG as the name ends (.svg, .png).
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    plot: Option<PathBuf>,
    /// Also write the complete model: every parameter with its standard deviation, the
    /// registration, and the T35 machine data written with it (for `calibrate compensate`).
    #[arg(long, value_name = "COMPLETE.toml")]
    complete_out: Option<PathBuf>,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
enum CalibSub {
    /// Choose poses to measure: random reachable candidates, then greedy addition and
    /// exchange on the observability index O1; prints O1..O4, writes id,mk1..mk6.
    Poses(PosesArgs),
    /// Measurements of a perturbed robot with Gaussian noise, for planning and tests.
    Simulate(SimulateArgs),
    /// Compensate the Cartesian targets of a point file (.csv, as rtran reads) or a motion
    /// program (.toml) so that the robot, as the complete model describes it, reaches them.
    Compensate(CompensateArgs),
    /// Validate complete-model files: `FILE: ok (...)` per file; exit 0 when all are valid.
    Check(CheckArgs),
    /// Print a complete-model file: every parameter with nominal, estimate, change, sigma.
    Show(ShowArgs),
}

/// `rho3 calibrate compensate`.
#[derive(Args, Debug)]
pub struct CompensateArgs {
    /// The calibrated machine data the controller runs (written with COMPLETE.toml).
    #[arg(long, value_name = "CALIBRATED.toml")]
    md: PathBuf,
    /// The complete model (calibrate --complete-out).
    #[arg(long, value_name = "COMPLETE.toml")]
    complete: PathBuf,
    /// A point file id,kin,rk1..rk6,mk1..mk6 (.csv) or a motion program (.toml).
    #[arg(value_name = "IN")]
    input: PathBuf,
    /// The compensated file (same format).
    #[arg(short, long, value_name = "OUT")]
    output: PathBuf,
}

/// `rho3 calibrate check`.
#[derive(Args, Debug)]
pub struct CheckArgs {
    /// Complete-model files.
    #[arg(value_name = "COMPLETE.toml", required = true)]
    files: Vec<PathBuf>,
}

/// `rho3 calibrate show`.
#[derive(Args, Debug)]
pub struct ShowArgs {
    /// A complete-model file.
    #[arg(value_name = "COMPLETE.toml")]
    file: PathBuf,
}

/// `rho3 calibrate poses`.
#[derive(Args, Debug)]
pub struct PosesArgs {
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
    #[arg(long, value_name = "MM", allow_negative_numbers = true)]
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
}

/// `rho3 calibrate simulate`.
#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// Nominal machine data.
    #[arg(long, value_name = "NOMINAL.toml")]
    md: PathBuf,
    /// The robot's errors and the registration (docs/calibration.md, "Simulation").
    #[arg(long, value_name = "ERRORS.toml")]
    errors: PathBuf,
    /// Noise per coordinate (mm, standard deviation).
    #[arg(
        long,
        value_name = "MM",
        default_value_t = 0.015,
        allow_negative_numbers = true
    )]
    noise_mm: f64,
    /// Orientation noise per axis (deg), with --full-pose.
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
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
}

fn read_md(path: &Path) -> Result<(String, rho3_md::MachineData), CliError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| {
        CliError::Md(rho3_md::MdError::Io {
            file: name.clone(),
            source,
        })
    })?;
    let md = rho3_md::parse_str(&text, &name)?;
    Ok((text, md))
}

/// A spinner with the LM iterations, on a terminal only.
fn spinner(quiet: bool) -> Option<ProgressBar> {
    if quiet || !std::io::stderr().is_terminal() {
        return None;
    }
    let pb = ProgressBar::new_spinner();
    pb.set_style(
        ProgressStyle::with_template("{spinner} {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_spinner()),
    );
    Some(pb)
}

/// `rho3 calibrate [poses|simulate]`: the summary it prints (empty with `-q`).
pub fn run(c: &CalibrateCmd, quiet: bool) -> Result<String, CliError> {
    let s = match &c.sub {
        None => calibrate(&c.run, quiet)?,
        Some(CalibSub::Poses(a)) => poses(a)?,
        Some(CalibSub::Simulate(a)) => simulate(a)?,
        Some(CalibSub::Compensate(a)) => compensate(a)?,
        Some(CalibSub::Check(a)) => check(a, quiet)?,
        Some(CalibSub::Show(a)) => rho3_calib::complete::CompleteFile::load(&a.file)?.show(),
    };
    Ok(if quiet { String::new() } else { s })
}

fn calibrate(a: &CalibrateArgs, quiet: bool) -> Result<String, CliError> {
    let (Some(md), Some(meas_path), Some(output)) = (&a.md, &a.meas, &a.output) else {
        return Err(CliError::Usage(
            "calibrate needs --md NOMINAL.toml MEAS.csv -o CALIBRATED.toml".into(),
        ));
    };
    let mut outputs = Outputs::new();
    let out_i = outputs.add(output)?;
    let reg_i = a
        .registration
        .as_deref()
        .map(|p| outputs.add(p))
        .transpose()?;
    let report_i = a.report.as_deref().map(|p| outputs.add(p)).transpose()?;
    let complete_i = a
        .complete_out
        .as_deref()
        .map(|p| outputs.add(p))
        .transpose()?;
    let plot_i = a
        .plot
        .as_deref()
        .map(|p| {
            let format = rho3_calib::plot::Format::of(p)?;
            Ok::<_, CliError>((outputs.add_keeping_extension(p)?, format))
        })
        .transpose()?;
    let (text, _) = read_md(md)?;
    let md_name = md.display().to_string();
    let fitset = meas::read_measurements(meas_path)?;
    let val = a
        .validate
        .as_deref()
        .map(meas::read_measurements)
        .transpose()?;
    let val_name = a.validate.as_ref().map(|p| p.display().to_string());
    let meas_name = meas_path.display().to_string();
    let output_name = output.display().to_string();
    // The report links the figure by its path relative to the report's folder when both are
    // in one folder, else by the path as given.
    let plot_link = a.plot.as_ref().map(|p| {
        let same = a
            .report
            .as_ref()
            .is_some_and(|r| rho3_io::output::parent_dir(r) == rho3_io::output::parent_dir(p));
        match (same, p.file_name()) {
            (true, Some(f)) => f.to_string_lossy().into_owned(),
            _ => p.display().to_string(),
        }
    });
    let pb = spinner(quiet);
    let r = workflow::calibrate(
        &CalibrateInput {
            md_text: &text,
            md_name: &md_name,
            meas: &fitset,
            meas_name: &meas_name,
            validate: val.as_deref().zip(val_name.as_deref()),
            output_name: &output_name,
            model: a.model.kind(),
            couplings: a.couplings,
            report: a.report.is_some(),
            plot: a.plot.is_some(),
            complete_out: a.complete_out.is_some(),
            plot_name: plot_link.as_deref(),
        },
        &mut |label, it, rms| {
            if let Some(pb) = &pb {
                pb.set_message(format!(
                    "{label}: LM iteration {it}, RMS residual {rms:.4} mm"
                ));
                pb.tick();
            }
        },
    );
    if let Some(pb) = pb {
        pb.finish_and_clear();
    }
    let r = r?;
    outputs.write(out_i, r.calibrated.as_bytes())?;
    if let Some(i) = reg_i {
        outputs.write(i, r.registration.as_bytes())?;
    }
    if let (Some(i), Some(t)) = (report_i, &r.report) {
        outputs.write(i, t.as_bytes())?;
    }
    if let (Some(i), Some(t)) = (complete_i, &r.complete) {
        outputs.write(i, t.as_bytes())?;
    }
    if let (Some((i, format)), Some(f)) = (plot_i, &r.figure) {
        match format {
            rho3_calib::plot::Format::Svg => {
                let svg = f.svg().map_err(rho3_calib::CalibError::from)?;
                outputs.write(i, svg.as_bytes())?;
            }
            rho3_calib::plot::Format::Png => f
                .png(outputs.get(i).temp_path())
                .map_err(rho3_calib::CalibError::from)?,
        }
    }
    outputs.commit()?;
    let mut s = r.summary;
    for (what, p) in [
        ("registration", &a.registration),
        ("report", &a.report),
        ("plot", &a.plot),
        ("complete model", &a.complete_out),
    ] {
        if let Some(p) = p {
            s.push_str(&format!("{what}: {}\n", p.display()));
        }
    }
    Ok(s)
}

fn poses(a: &PosesArgs) -> Result<String, CliError> {
    let mut outputs = Outputs::new();
    let i = outputs.add(&a.output)?;
    let (_, md) = read_md(&a.md)?;
    let (csv, s) = workflow::choose_poses(
        &md,
        &PosesInput {
            n: a.n,
            candidates: a.candidates,
            seed: a.seed,
            min_z_mm: a.min_z_mm,
            model: a.model.kind(),
            full_pose: a.full_pose,
            random: a.random,
        },
        &a.output.display().to_string(),
    )?;
    outputs.write(i, csv.as_bytes())?;
    outputs.commit()?;
    Ok(s)
}

fn simulate(a: &SimulateArgs) -> Result<String, CliError> {
    let mut outputs = Outputs::new();
    let i = outputs.add(&a.output)?;
    let (_, md) = read_md(&a.md)?;
    let errors = sim::Errors::load(&a.errors)?;
    let rows = meas::read_poses(&a.poses)?;
    let (csv, s) = workflow::simulate(
        &md,
        &errors,
        &rows,
        &SimulateInput {
            noise_mm: a.noise_mm,
            noise_deg: a.noise_deg,
            full_pose: a.full_pose,
            seed: a.seed,
        },
        &a.output.display().to_string(),
    )?;
    outputs.write(i, csv.as_bytes())?;
    outputs.commit()?;
    Ok(s)
}

fn read(path: &Path) -> Result<String, CliError> {
    std::fs::read_to_string(path).map_err(|source| {
        CliError::Calib(rho3_calib::CalibError::Io {
            file: path.display().to_string(),
            source,
        })
    })
}

fn compensate(a: &CompensateArgs) -> Result<String, CliError> {
    let mut outputs = Outputs::new();
    let i = outputs.add(&a.output)?;
    let names = [&a.md, &a.complete, &a.input].map(|p| p.display().to_string());
    let texts = [read(&a.md)?, read(&a.complete)?, read(&a.input)?];
    let out_name = a.output.display().to_string();
    let (text, s) = workflow::compensate(&workflow::CompensateInput {
        md: (&texts[0], &names[0]),
        complete: (&texts[1], &names[1]),
        input: (&texts[2], &names[2]),
        output: &out_name,
    })?;
    outputs.write(i, text.as_bytes())?;
    outputs.commit()?;
    Ok(s)
}

/// `rho3 calibrate check`: `FILE: ok (...)` per valid file on stdout, the error of a bad one
/// on stderr; a usage error (exit 2) when any is bad.
fn check(a: &CheckArgs, quiet: bool) -> Result<String, CliError> {
    let mut s = String::new();
    let mut bad = 0;
    for f in &a.files {
        match rho3_calib::complete::CompleteFile::load(f) {
            Ok(c) => {
                if !quiet {
                    s.push_str(&format!("{}: ok ({})\n", f.display(), c.check_line()));
                }
            }
            Err(e) => {
                eprintln!("{e}");
                bad += 1;
            }
        }
    }
    if bad > 0 {
        print!("{s}");
        return Err(CliError::Usage(format!(
            "{bad} of {} complete-model files invalid",
            a.files.len()
        )));
    }
    Ok(s)
}
