//! `rho3 calibrate`, `rho3 calibrate poses`, `rho3 calibrate simulate`: thin commands over
//! crates/rho3-calib. Every output is written to a temporary file and renamed into place, and
//! only once everything has been computed.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressStyle};
use rho3_calib::fit::{self, FitResult, Stats};
use rho3_calib::meas::{self, Measurement, PoseRow};
use rho3_calib::model::{Model, ModelKind, ModelOpts, Nominal};
use rho3_calib::output::{self, SummaryRow};
use rho3_calib::poses::{self, CandidateOpts};
use rho3_calib::{plot, sim};

use crate::CliError;

/// Options of `rho3 calibrate`.
#[derive(Debug)]
pub struct CalibrateOpts {
    /// Nominal machine data.
    pub md: PathBuf,
    /// Measurements of the fit set.
    pub meas: PathBuf,
    /// Calibrated machine data to write.
    pub output: PathBuf,
    /// Registration file to write.
    pub registration: Option<PathBuf>,
    /// Validation measurements.
    pub validate: Option<PathBuf>,
    /// The model whose result goes into the machine data.
    pub model: ModelKind,
    /// Estimate F1..F4 too (T35 model).
    pub couplings: bool,
    /// Markdown report to write.
    pub report: Option<PathBuf>,
    /// SVG plot to write.
    pub plot: Option<PathBuf>,
    /// No summary on stdout.
    pub quiet: bool,
}

/// Writes `text` to `path` atomically (temporary file in the same directory, then rename).
fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    Ok(rho3_io::output::write_file(path, text.as_bytes())?)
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
struct Progress(Option<ProgressBar>);

impl Progress {
    fn new(quiet: bool) -> Progress {
        if quiet || !std::io::stderr().is_terminal() {
            return Progress(None);
        }
        let pb = ProgressBar::new_spinner();
        pb.set_style(ProgressStyle::with_template("{spinner} {msg}").expect("template"));
        Progress(Some(pb))
    }

    fn run(&self, label: &str, model: &Model, meas: &[Measurement]) -> Result<FitResult, CliError> {
        let mut cb = |it: usize, rms: f64| {
            if let Some(pb) = &self.0 {
                pb.set_message(format!(
                    "{label}: LM iteration {it}, RMS residual {rms:.4} mm"
                ));
                pb.tick();
            }
        };
        let r = fit::calibrate(model, meas, &mut cb).map_err(CliError::Calib);
        if let Some(pb) = &self.0 {
            pb.set_message(String::new());
        }
        r
    }

    fn finish(self) {
        if let Some(pb) = self.0 {
            pb.finish_and_clear();
        }
    }
}

/// `rho3 calibrate`: the summary it prints.
pub fn calibrate(o: &CalibrateOpts) -> Result<String, CliError> {
    let (text, md) = read_md(&o.md)?;
    let md_name = o.md.display().to_string();
    let fitset = meas::read_measurements(&o.meas).map_err(CliError::Calib)?;
    let val = match &o.validate {
        Some(p) => Some(meas::read_measurements(p).map_err(CliError::Calib)?),
        None => None,
    };
    // Full poses when the fit set has o,a,t; the validation compares positions only.
    let full = fitset.iter().all(|m| m.r.is_some());
    let nominal = Nominal::from_md(&md);
    let opts = |kind| {
        let mut x = ModelOpts::new(kind);
        x.full_pose = full;
        x.couplings = kind == ModelKind::T35 && o.couplings;
        x
    };
    let t35_model = Model::new(opts(ModelKind::T35), &nominal);
    let complete_model = Model::new(opts(ModelKind::Complete), &nominal);
    let progress = Progress::new(o.quiet);
    let t35 = progress.run("T35 model", &t35_model, &fitset);
    let complete = t35
        .as_ref()
        .ok()
        .map(|_| progress.run("complete model", &complete_model, &fitset));
    progress.finish();
    let t35 = t35?;
    let complete = complete.expect("after a T35 fit")?;

    let vstats = |m: &Model| val.as_ref().map(|v| Stats::model(m, v));
    let (chosen, chosen_label) = match o.model {
        ModelKind::T35 => (&t35, "T35 model"),
        _ => (&complete, "complete model"),
    };
    let update = chosen.model.t35_update();
    let written = chosen.model.t35_of(&update);
    let mut rows = vec![
        SummaryRow {
            label: "nominal".into(),
            fit: t35.before.clone(),
            val: vstats(&t35.start),
        },
        SummaryRow {
            label: "T35 model".into(),
            fit: t35.after.clone(),
            val: vstats(&t35.model),
        },
        SummaryRow {
            label: "complete model".into(),
            fit: complete.after.clone(),
            val: vstats(&complete.model),
        },
    ];
    if o.model != ModelKind::T35 {
        rows.push(SummaryRow {
            label: "complete -> T35 data".into(),
            fit: Stats::model(&written, &fitset),
            val: vstats(&written),
        });
    }

    let header = vec![
        format!(
            "calibrated by rho3 calibrate ({chosen_label}) from {} ({} poses{}) and {md_name}",
            o.meas.display(),
            fitset.len(),
            if full { ", full poses" } else { "" }
        ),
        format!(
            "fit RMS {:.4} -> {:.4} mm{}",
            rows[0].fit.rms,
            Stats::model(&written, &fitset).rms,
            match (&rows[0].val, vstats(&written)) {
                (Some(b), Some(a)) => format!(
                    ", validation ({}) RMS {:.4} -> {:.4} mm",
                    o.validate
                        .as_ref()
                        .map(|p| p.display().to_string())
                        .unwrap_or_default(),
                    b.rms,
                    a.rms
                ),
                _ => String::new(),
            }
        ),
    ];
    let calibrated =
        output::calibrated_toml(&text, &md_name, &update, &header).map_err(CliError::Calib)?;
    let reg = output::registration_toml(
        &chosen.model.registration(),
        &[format!(
            "registration of {} (rho3 calibrate, {chosen_label})",
            o.meas.display()
        )],
    );
    let ob = poses::observability(
        &poses::blocks(
            &chosen.start,
            &fitset.iter().map(|m| m.mk).collect::<Vec<_>>(),
        ),
        &(0..fitset.len()).collect::<Vec<_>>(),
    );
    let report = o.report.as_ref().map(|_| {
        let mut files = vec![
            ("nominal machine data".to_string(), md_name.clone()),
            ("measurements".to_string(), o.meas.display().to_string()),
            (
                "calibrated machine data".to_string(),
                o.output.display().to_string(),
            ),
        ];
        if let Some(v) = &o.validate {
            files.push(("validation".into(), v.display().to_string()));
        }
        let other = if o.model == ModelKind::T35 {
            &complete
        } else {
            &t35
        };
        let other_label = if o.model == ModelKind::T35 {
            "Complete model (for comparison)"
        } else {
            "T35 model (for comparison)"
        };
        output::report(&output::ReportInput {
            title: format!(
                "{} poses{}, {chosen_label} written to the machine data.",
                fitset.len(),
                if full {
                    " (full poses)"
                } else {
                    " (positions)"
                }
            ),
            files,
            summary: &rows,
            chosen,
            others: vec![(other_label, other)],
            observability: Some(ob),
        })
    });
    let plot_svg = match &o.plot {
        Some(_) => {
            let series: Vec<plot::ErrorSeries> = rows
                .iter()
                .take(3)
                .map(|r| {
                    (
                        r.label.clone(),
                        r.fit.errors.clone(),
                        r.val.as_ref().map(|v| v.errors.clone()),
                    )
                })
                .collect();
            Some(
                plot::calibration_figure(&series)
                    .map_err(|e| CliError::Usage(format!("plot: {e}")))?,
            )
        }
        None => None,
    };

    write_file(&o.output, &calibrated)?;
    if let Some(p) = &o.registration {
        write_file(p, &reg)?;
    }
    if let (Some(p), Some(r)) = (&o.report, &report) {
        write_file(p, r)?;
    }
    if let (Some(p), Some(s)) = (&o.plot, &plot_svg) {
        write_file(p, s)?;
    }

    let mut s = String::new();
    use std::fmt::Write as _;
    let _ = writeln!(
        s,
        "rho3 calibrate: {} poses ({}), {}{}",
        fitset.len(),
        if full { "full poses" } else { "positions" },
        o.meas.display(),
        match &val {
            Some(v) => format!(", validation {} poses", v.len()),
            None => String::new(),
        }
    );
    let _ = writeln!(s, "\n{}", output::summary(&rows));
    let _ = writeln!(
        s,
        "{chosen_label}: {} of {} parameters identified, sigma {:.4} mm, condition number {:.1}, \
         {} LM iterations",
        chosen.ident.free.len(),
        chosen.model.len(),
        chosen.sigma,
        chosen.cond,
        chosen.iterations
    );
    for f in &chosen.ident.fixed {
        let _ = writeln!(s, "  fixed {}: {}", f.name, f.reason);
    }
    let _ = writeln!(s, "\nwritten to {}:", o.output.display());
    let _ = writeln!(
        s,
        "  arm l1..l7 (mm)     {}",
        update
            .l
            .iter()
            .map(|x| format!("{x:.4}"))
            .collect::<Vec<_>>()
            .join(" ")
    );
    let _ = writeln!(
        s,
        "  zero offset_deg     {}",
        update
            .z_deg
            .iter()
            .map(|x| format!("{x:.5}"))
            .collect::<Vec<_>>()
            .join(" ")
    );
    let _ = writeln!(
        s,
        "  tool xyz_mm         {}",
        update
            .tool_xyz
            .iter()
            .map(|x| format!("{x:.4}"))
            .collect::<Vec<_>>()
            .join(" ")
    );
    if let Some(t) = update.tool_oat {
        let _ = writeln!(
            s,
            "  tool oat_deg        {}",
            t.iter()
                .map(|x| format!("{x:.5}"))
                .collect::<Vec<_>>()
                .join(" ")
        );
    }
    if let Some(f) = update.f {
        let _ = writeln!(
            s,
            "  coupling f1..f4     {}",
            f.iter()
                .map(|x| format!("{x:.7}"))
                .collect::<Vec<_>>()
                .join(" ")
        );
    }
    if o.model != ModelKind::T35 {
        let _ = writeln!(
            s,
            "  (the part of the complete model T35 can hold: twists, beta2, d2..d5, a5 + a4 and \
             the last link are dropped; see the last summary line)"
        );
    }
    for (what, p) in [
        ("registration", &o.registration),
        ("report", &o.report),
        ("plot", &o.plot),
    ] {
        if let Some(p) = p {
            let _ = writeln!(s, "{what}: {}", p.display());
        }
    }
    Ok(s)
}

/// Options of `rho3 calibrate poses`.
#[derive(Debug)]
pub struct PosesOpts {
    /// Nominal machine data.
    pub md: PathBuf,
    /// Poses to choose.
    pub n: usize,
    /// Pose file to write.
    pub output: PathBuf,
    /// Candidates to draw.
    pub candidates: usize,
    /// Random seed.
    pub seed: u64,
    /// TCP floor in the robot-foot frame (mm).
    pub min_z_mm: Option<f64>,
    /// The model whose parameters the poses should identify.
    pub model: ModelKind,
    /// Full poses will be measured.
    pub full_pose: bool,
    /// Random poses instead of optimised ones.
    pub random: bool,
}

/// `rho3 calibrate poses`: the summary it prints.
pub fn poses(o: &PosesOpts) -> Result<String, CliError> {
    let (_, md) = read_md(&o.md)?;
    let mut c = CandidateOpts::for_md(&md);
    c.count = o.candidates;
    c.seed = o.seed;
    c.min_z_mm = o.min_z_mm;
    let cand = poses::candidates(&md, &c).map_err(CliError::Calib)?;
    let mut mo = ModelOpts::new(o.model);
    mo.full_pose = o.full_pose;
    let model = Model::new(mo, &Nominal::from_md(&md));
    let b = poses::blocks(&model, &cand);
    let random = poses::random(cand.len(), o.n, o.seed);
    if random.len() < o.n {
        return Err(CliError::Calib(rho3_calib::CalibError::Poses(format!(
            "{} poses asked of {} candidates: draw more candidates",
            o.n,
            cand.len()
        ))));
    }
    let rnd = poses::observability(&b, &random);
    let sel = if o.random {
        poses::Selection {
            chosen: random,
            index: rnd,
            sweeps: 0,
            swaps: 0,
        }
    } else {
        poses::select(&b, o.n).map_err(CliError::Calib)?
    };
    let rows: Vec<PoseRow> = sel
        .chosen
        .iter()
        .enumerate()
        .map(|(i, &k)| PoseRow {
            id: format!("c{:03}", i + 1),
            mk: cand[k],
        })
        .collect();
    write_file(&o.output, &meas::poses_csv(&rows))?;
    let i = sel.index;
    let text = format!(
        "rho3 calibrate poses: {} {} of {} reachable candidates ({} model, {} identifiable \
         parameters, {}), {} exchange sweeps, {} swaps -> {}\n\
         {:<18} {:>10} {:>12} {:>10} {:>12}\n\
         {:<18} {:>10.4} {:>12.1} {:>10.4} {:>12.6}\n\
         {:<18} {:>10.4} {:>12.1} {:>10.4} {:>12.6}\n",
        o.n,
        if o.random {
            "chosen at random"
        } else {
            "optimised on O1"
        },
        cand.len(),
        o.model.name(),
        b.free.len(),
        if o.full_pose {
            "full poses"
        } else {
            "positions"
        },
        sel.sweeps,
        sel.swaps,
        o.output.display(),
        "observability",
        "O1",
        "O2 (cond)",
        "O3",
        "O4",
        if o.random {
            "written (random)"
        } else {
            "optimised"
        },
        i.o1,
        i.o2,
        i.o3,
        i.o4,
        "random, same n",
        rnd.o1,
        rnd.o2,
        rnd.o3,
        rnd.o4,
    );
    // A random set has no baseline of its own.
    let keep = if o.random { 3 } else { 4 };
    Ok(text.lines().take(keep).map(|l| format!("{l}\n")).collect())
}

/// Options of `rho3 calibrate simulate`.
#[derive(Debug)]
pub struct SimulateOpts {
    /// Nominal machine data.
    pub md: PathBuf,
    /// Errors file.
    pub errors: PathBuf,
    /// Position noise (mm).
    pub noise_mm: f64,
    /// Orientation noise (deg), full poses.
    pub noise_deg: f64,
    /// Write full poses.
    pub full_pose: bool,
    /// Random seed.
    pub seed: u64,
    /// Pose file.
    pub poses: PathBuf,
    /// Measurement file to write.
    pub output: PathBuf,
}

/// `rho3 calibrate simulate`: the summary it prints.
pub fn simulate(o: &SimulateOpts) -> Result<String, CliError> {
    let (_, md) = read_md(&o.md)?;
    if !(o.noise_mm.is_finite()
        && o.noise_mm >= 0.0
        && o.noise_deg.is_finite()
        && o.noise_deg >= 0.0)
    {
        return Err(CliError::Usage(
            "--noise-mm and --noise-deg must be finite and >= 0".into(),
        ));
    }
    let errors = sim::Errors::load(&o.errors).map_err(CliError::Calib)?;
    let rows = meas::read_poses(&o.poses).map_err(CliError::Calib)?;
    let truth = errors.truth(&Nominal::from_md(&md), o.full_pose);
    let m = sim::measure_rows(&truth, &rows, o.noise_mm, o.noise_deg, o.seed);
    write_file(&o.output, &meas::measurements_csv(&m))?;
    let nominal = Model::new(ModelOpts::new(ModelKind::T35), &Nominal::from_md(&md));
    let start = fit::start(&nominal, &m).map(|s| Stats::model(&s, &m));
    Ok(format!(
        "rho3 calibrate simulate: {} poses, noise {} mm{} -> {}{}\n",
        m.len(),
        o.noise_mm,
        if o.full_pose {
            format!(" and {} deg, full poses", o.noise_deg)
        } else {
            String::new()
        },
        o.output.display(),
        match start {
            Ok(s) => format!(
                "; the nominal robot is off by {:.3} mm RMS, {:.3} mm max after the best registration",
                s.rms, s.max
            ),
            Err(_) => String::new(),
        }
    ))
}
