//! The calibration workflows behind `rho3 calibrate`, `rho3 calibrate poses` and `rho3
//! calibrate simulate`, as one call each that returns every output as text: the caller
//! decides where it goes (the command line writes the files all or none).

use std::fmt::Write as _;

use crate::compensate::Compensator;
use crate::complete::{CompleteFile, T35Record};
use crate::error::CalibError;
use crate::fit::{self, Stats};
use crate::iso::Accuracy;
use crate::meas::{self, Measurement, PoseRow};
use crate::model::{MdUpdate, Model, ModelKind, ModelOpts, Nominal};
use crate::output::{self, SummaryRow};
use crate::poses::{self, CandidateOpts};
use crate::{plot, sim};

/// What [`calibrate`] works on.
#[derive(Clone, Copy, Debug)]
pub struct CalibrateInput<'a> {
    /// The nominal machine data's TOML text (its comments and other keys are kept).
    pub md_text: &'a str,
    /// Its name in messages and in the outputs' headers.
    pub md_name: &'a str,
    /// The fit set.
    pub meas: &'a [Measurement],
    /// Its name.
    pub meas_name: &'a str,
    /// The validation set and its name, not used for the fit.
    pub validate: Option<(&'a [Measurement], &'a str)>,
    /// The name of the calibrated machine data, for the summary and the report.
    pub output_name: &'a str,
    /// The model whose result goes into the machine data.
    pub model: ModelKind,
    /// Estimate F1..F4 too (T35 model).
    pub couplings: bool,
    /// Make the Markdown report.
    pub report: bool,
    /// Make the figure.
    pub plot: bool,
    /// Make the complete-model file ([`crate::complete`]).
    pub complete_out: bool,
    /// The figure's file name, for the report's link to it.
    pub plot_name: Option<&'a str>,
}

/// Everything [`calibrate`] made.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// The calibrated machine data (TOML).
    pub calibrated: String,
    /// The registration (TOML).
    pub registration: String,
    /// The report (Markdown), when asked for.
    pub report: Option<String>,
    /// The figure, when asked for (drawn as SVG or PNG by the caller).
    pub figure: Option<plot::Figure>,
    /// The complete-model file (TOML), when asked for.
    pub complete: Option<String>,
    /// The summary `rho3 calibrate` prints.
    pub summary: String,
}

/// Calibrates: fits the T35 and the complete model to the fit set, chooses the one asked
/// for, and makes every output (the calibrated machine data, the registration, the report,
/// the figure, the summary) without writing anything. `progress(label, iteration, rms)` is
/// called at every Levenberg-Marquardt iteration.
pub fn calibrate(
    o: &CalibrateInput<'_>,
    progress: &mut dyn FnMut(&str, usize, f64),
) -> Result<Outcome, CalibError> {
    let md = rho3_md::parse_str(o.md_text, o.md_name)?;
    let (text, md_name) = (o.md_text, o.md_name.to_string());
    let fitset = o.meas;
    let val = o.validate;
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
    let t35 = fit::calibrate(&t35_model, fitset, &mut |it, rms| {
        progress("T35 model", it, rms)
    })?;
    let complete = complete_fit(&complete_model, &t35, fitset, progress)?.best;

    let vstats = |m: &Model| val.map(|(v, _)| Stats::model(m, v));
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
            fit: Stats::model(&written, fitset),
            val: vstats(&written),
        });
    }

    let header = vec![
        format!(
            "calibrated by rho3 calibrate ({chosen_label}) from {} ({} poses{}) and {md_name}",
            o.meas_name,
            fitset.len(),
            if full { ", full poses" } else { "" }
        ),
        format!(
            "fit RMS {:.4} -> {:.4} mm{}",
            rows[0].fit.rms,
            Stats::model(&written, fitset).rms,
            match (&rows[0].val, vstats(&written)) {
                (Some(b), Some(a)) => format!(
                    ", validation ({}) RMS {:.4} -> {:.4} mm",
                    val.map_or("", |(_, name)| name),
                    b.rms,
                    a.rms
                ),
                _ => String::new(),
            }
        ),
    ];
    let calibrated = output::calibrated_toml(text, &md_name, &update, &header)?;
    let cal = rho3_md::parse_str(&calibrated, o.output_name)?;
    let complete_file = {
        let n = Nominal::from_md(&cal);
        let rec = T35Record {
            file: o.output_name.to_string(),
            update: MdUpdate {
                l: n.l,
                z_deg: n.z_deg,
                f: Some(n.f),
                tool_xyz: n.tool_xyz,
                tool_oat: Some(cal.tool_oat_deg()),
            },
            registration: chosen.model.registration(),
        };
        CompleteFile::of_fit(&complete, &md_name, rec)?
    };
    let complete_text = o.complete_out.then(|| {
        let mut h = vec![format!(
            "complete model of rho3 calibrate from {} ({} poses{}) and {md_name}, for {}",
            o.meas_name,
            fitset.len(),
            if full { ", full poses" } else { "" },
            o.output_name
        )];
        h.push(format!(
            "fit RMS {:.4} mm{}",
            complete.after.rms,
            match (val, vstats(&complete.model)) {
                (Some((_, name)), Some(v)) => format!(", validation ({name}) RMS {:.4} mm", v.rms),
                _ => String::new(),
            }
        ));
        complete_file.to_toml(&h)
    });
    // ISO 9283 accuracy of the validation set (the fit set without one), for the report and
    // the figure.
    let accuracy = (o.report || o.plot)
        .then(|| {
            let (set, set_name) = val.unwrap_or((fitset, o.meas_name));
            accuracy(
                &cal,
                o.output_name,
                &complete_file,
                &[&t35.start, &t35.model, &complete.model],
                &written,
                set,
                set_name,
            )
        })
        .transpose()?;
    let reg = output::registration_toml(
        &chosen.model.registration(),
        &[format!(
            "registration of {} (rho3 calibrate, {chosen_label})",
            o.meas_name
        )],
    );
    let ob = poses::observability(
        &poses::blocks(
            &chosen.start,
            &fitset.iter().map(|m| m.mk).collect::<Vec<_>>(),
        ),
        &(0..fitset.len()).collect::<Vec<_>>(),
    );
    let report = o.report.then(|| {
        let mut files = vec![
            ("nominal machine data".to_string(), md_name.clone()),
            ("measurements".to_string(), o.meas_name.to_string()),
            (
                "calibrated machine data".to_string(),
                o.output_name.to_string(),
            ),
        ];
        if let Some((_, v)) = val {
            files.push(("validation".into(), v.to_string()));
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
        }) + &accuracy
            .as_ref()
            .map(|a| output::accuracy_section(a, o.plot_name))
            .unwrap_or_default()
    });
    let figure = match o.plot {
        true => {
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
            let mut f = plot::calibration_figure(&series);
            if let Some(a) = &accuracy {
                f.panels.push(plot::accuracy_panel(a));
            }
            Some(f)
        }
        false => None,
    };

    let mut s = String::new();
    let _ = writeln!(
        s,
        "rho3 calibrate: {} poses ({}), {}{}",
        fitset.len(),
        if full { "full poses" } else { "positions" },
        o.meas_name,
        match val {
            Some((v, _)) => format!(", validation {} poses", v.len()),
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
    let _ = writeln!(s, "\nwritten to {}:", o.output_name);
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
    Ok(Outcome {
        calibrated,
        registration: reg,
        report,
        figure,
        complete: complete_text,
        summary: s,
    })
}

/// [`Accuracy`] of `set`: AP of `models` (nominal, T35, complete: commanded = the model's
/// prediction at the pose's axes), and after compensation (the controller runs `cal`, whose
/// device-frame model is `written`; see [`crate::iso`]).
fn accuracy(
    cal: &rho3_md::MachineData,
    cal_name: &str,
    complete: &CompleteFile,
    models: &[&Model; 3],
    written: &Model,
    set: &[Measurement],
    set_name: &str,
) -> Result<Accuracy, CalibError> {
    let groups = crate::iso::poses(set);
    let mut ap = Vec::new();
    for (label, m) in [
        "before calibration (nominal machine data)",
        "T35 model (calibrated machine data)",
        "complete model",
    ]
    .iter()
    .zip(models)
    {
        ap.push((
            label.to_string(),
            crate::iso::ap(set, &groups, &mut |x| Some(m.predict(&x.mk).p)),
        ));
    }
    let mut comp = Compensator::new(cal, cal_name, complete, "the complete model")?;
    let c = &complete.model;
    let mut refused = 0;
    let mut after = Vec::new();
    for g in &groups {
        let mk = set[g[0]].mk;
        let Ok(x) = comp.vtran(&mk, [0.0; 3]) else {
            refused += 1;
            continue;
        };
        let Ok(k) = comp.compensate(&x, &mk) else {
            refused += 1;
            continue;
        };
        let attained = crate::iso::barycentre(set, g) + c.predict(&k.mk).p - c.predict(&mk).p;
        after.push((attained - written.predict(&mk).p).norm());
    }
    ap.push(("compensated (calibrate compensate)".into(), after));
    Ok(Accuracy {
        set: set_name.to_string(),
        poses: groups.len(),
        rows: set.len(),
        ap,
        rp: crate::iso::rp(set, &groups),
        refused,
    })
}

/// The direct fit of the complete model replaces the staged one only when its sum of squared
/// residuals is lower by more than this share (dimensionless): less is a tie, numerical noise
/// of two minimisations of one minimum.
pub const SSE_TIE_REL: f64 = 1e-6;

/// The two fits of the complete model: one started from the T35 solution, one direct.
#[derive(Clone, Debug)]
pub struct CompleteFits {
    /// The one with the smaller sum of squared residuals on the fit set (the staged one on a
    /// tie, [`SSE_TIE_REL`]).
    pub best: fit::FitResult,
    /// `true` when `best` is the staged one.
    pub staged_won: bool,
    /// SSE (mm²) of the staged fit.
    pub staged_sse: f64,
    /// SSE (mm²) of the direct fit.
    pub direct_sse: f64,
}

/// The complete model fitted twice, staged (Levenberg–Marquardt from the T35 solution `t35`
/// through [`Model::complete_from_t35`]) and direct (from the nominal arm at the [`fit::start`]),
/// the better kept: so that the answer does not depend on the start (issue 18: from a tool
/// guess 20 mm off, the direct start alone stopped in a minimum twice the noise floor).
pub fn complete_fit(
    complete_model: &Model,
    t35: &fit::FitResult,
    fitset: &[Measurement],
    progress: &mut dyn FnMut(&str, usize, f64),
) -> Result<CompleteFits, CalibError> {
    let init = complete_model.complete_from_t35(&t35.model);
    let staged = fit::calibrate_from(complete_model, Some(&init), fitset, &mut |it, rms| {
        progress("complete model (from T35)", it, rms)
    })?;
    let direct = fit::calibrate(complete_model, fitset, &mut |it, rms| {
        progress("complete model (direct)", it, rms)
    })?;
    let (staged_sse, direct_sse) = (staged.sse, direct.sse);
    // A tie (within SSE_TIE_REL) goes to the staged fit: on a degenerate family of equally
    // good answers (a reflector on axis 6 leaves the direction of axis 6 free) it is the one
    // next to the T35 solution, not one with the wrist twisted by tens of degrees.
    let staged_won = direct_sse >= staged_sse * (1.0 - SSE_TIE_REL) || direct_sse.is_nan();
    Ok(CompleteFits {
        best: if staged_won { staged } else { direct },
        staged_won,
        staged_sse,
        direct_sse,
    })
}

/// What [`choose_poses`] does.
#[derive(Clone, Copy, Debug)]
pub struct PosesInput {
    /// Poses to choose.
    pub n: usize,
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

/// Chooses `o.n` poses to measure on `md` (or draws them at random): the pose file's text
/// and the summary `rho3 calibrate poses` prints; `output` names the file in it.
pub fn choose_poses(
    md: &rho3_md::MachineData,
    o: &PosesInput,
    output: &str,
) -> Result<(String, String), CalibError> {
    if o.n == 0 || o.candidates == 0 {
        return Err(CalibError::Usage(format!(
            "{} must be at least 1",
            if o.n == 0 {
                "-n/--poses"
            } else {
                "--candidates"
            }
        )));
    }
    let mut c = CandidateOpts::for_md(md);
    c.count = o.candidates;
    c.seed = o.seed;
    c.min_z_mm = o.min_z_mm;
    let cand = poses::candidates(md, &c)?;
    let mut mo = ModelOpts::new(o.model);
    mo.full_pose = o.full_pose;
    let model = Model::new(mo, &Nominal::from_md(md));
    let b = poses::blocks(&model, &cand);
    let random = poses::random(cand.len(), o.n, o.seed);
    if random.len() < o.n {
        return Err(CalibError::Poses(format!(
            "{} poses asked of {} candidates: draw more candidates",
            o.n,
            cand.len()
        )));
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
        poses::select(&b, o.n)?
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
        output,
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
    Ok((
        meas::poses_csv(&rows),
        text.lines().take(keep).map(|l| format!("{l}\n")).collect(),
    ))
}

/// What [`simulate`] does.
#[derive(Clone, Copy, Debug)]
pub struct SimulateInput {
    /// Position noise (mm, standard deviation per coordinate).
    pub noise_mm: f64,
    /// Orientation noise (deg per axis), full poses.
    pub noise_deg: f64,
    /// Write full poses.
    pub full_pose: bool,
    /// Random seed.
    pub seed: u64,
}

/// Measures the robot `errors` makes of `md` at the poses `rows`, with noise: the
/// measurement file's text and the summary `rho3 calibrate simulate` prints; `output` names
/// the file in it.
pub fn simulate(
    md: &rho3_md::MachineData,
    errors: &sim::Errors,
    rows: &[meas::PoseRow],
    o: &SimulateInput,
    output: &str,
) -> Result<(String, String), CalibError> {
    if !(o.noise_mm.is_finite()
        && o.noise_mm >= 0.0
        && o.noise_deg.is_finite()
        && o.noise_deg >= 0.0)
    {
        return Err(CalibError::Mixed(
            "--noise-mm and --noise-deg must be finite and >= 0".into(),
        ));
    }
    let truth = errors.truth(&Nominal::from_md(md), o.full_pose);
    let m = sim::measure_rows(&truth, rows, o.noise_mm, o.noise_deg, o.seed);
    let nominal = Model::new(ModelOpts::new(ModelKind::T35), &Nominal::from_md(md));
    let start = fit::start(&nominal, &m).map(|s| Stats::model(&s, &m));
    let summary = format!(
        "rho3 calibrate simulate: {} poses, noise {} mm{} -> {}{}\n",
        m.len(),
        o.noise_mm,
        if o.full_pose {
            format!(" and {} deg, full poses", o.noise_deg)
        } else {
            String::new()
        },
        output,
        match start {
            Ok(s) => format!(
                "; the nominal robot is off by {:.3} mm RMS, {:.3} mm max after the best registration and reflector",
                s.rms, s.max
            ),
            Err(_) => String::new(),
        }
    );
    Ok((meas::measurements_csv(&m), summary))
}

/// What [`compensate`] works on.
#[derive(Clone, Copy, Debug)]
pub struct CompensateInput<'a> {
    /// The calibrated machine data's TOML text and its name.
    pub md: (&'a str, &'a str),
    /// The complete-model file's text and its name.
    pub complete: (&'a str, &'a str),
    /// The point file (`.csv`) or motion program (`.toml`): its text and its name, whose
    /// extension tells which.
    pub input: (&'a str, &'a str),
    /// The output's name, for the summary.
    pub output: &'a str,
}

/// `rho3 calibrate compensate`: the compensated point file or program and the summary.
pub fn compensate(o: &CompensateInput<'_>) -> Result<(String, String), CalibError> {
    let ext = std::path::Path::new(o.input.1)
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let is_csv = match ext.as_deref() {
        Some("csv") => true,
        Some("toml") => false,
        _ => {
            return Err(CalibError::Usage(format!(
                "{}: compensate reads a point file (.csv) or a motion program (.toml)",
                o.input.1
            )))
        }
    };
    let md = rho3_md::parse_str(o.md.0, o.md.1)?;
    let complete = CompleteFile::parse(o.complete.0, o.complete.1)?;
    let mut c = Compensator::new(&md, o.md.1, &complete, o.complete.1)?;
    let (text, st) = if is_csv {
        crate::filter::points(o.input.0, o.input.1, &mut c)?
    } else {
        crate::filter::program(o.input.0, o.input.1, &mut c)?
    };
    Ok((text, st.summary(o.input.1, o.output)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poses_simulation_and_calibration_chain_up() {
        let md = rho3_md::piap120();
        let p = PosesInput {
            n: 30,
            candidates: 600,
            seed: 1,
            min_z_mm: None,
            model: ModelKind::T35,
            full_pose: false,
            random: false,
        };
        let (poses_csv, s) = choose_poses(&md, &p, "p.csv").unwrap();
        assert!(
            s.starts_with("rho3 calibrate poses: 30 optimised on O1 of "),
            "{s}"
        );
        let rows = meas::parse_poses(&poses_csv, "p.csv").unwrap();
        let mut e = sim::Errors::default();
        e.arm.dl_mm[1] = 0.8;
        let si = SimulateInput {
            noise_mm: 0.0,
            noise_deg: 0.0,
            full_pose: false,
            seed: 1,
        };
        let (meas_csv, s) = simulate(&md, &e, &rows, &si, "m.csv").unwrap();
        assert!(
            s.starts_with("rho3 calibrate simulate: 30 poses, noise 0 mm -> m.csv"),
            "{s}"
        );
        let m = meas::parse_measurements(&meas_csv, "m.csv").unwrap();
        // A validation set visiting every pose twice, with noise: RP exists.
        let si2 = SimulateInput {
            noise_mm: 0.015,
            seed: 2,
            ..si
        };
        let (v1, _) = simulate(&md, &e, &rows, &si2, "v.csv").unwrap();
        let mut val = meas::parse_measurements(&v1, "v.csv").unwrap();
        let again: Vec<Measurement> = val
            .iter()
            .map(|x| Measurement {
                id: format!("{}b", x.id),
                p: x.p + nalgebra::Vector3::new(0.01, -0.02, 0.005),
                ..x.clone()
            })
            .collect();
        val.extend(again);
        let text = rho3_md::PIAP120_TOML;
        let out = calibrate(
            &CalibrateInput {
                md_text: text,
                md_name: "piap120.toml",
                meas: &m,
                meas_name: "m.csv",
                validate: Some((&val, "v.csv")),
                output_name: "c.toml",
                model: ModelKind::T35,
                couplings: false,
                report: true,
                plot: true,
                complete_out: false,
                plot_name: Some("c.svg"),
            },
            &mut |_, _, _| {},
        )
        .unwrap();
        assert!(
            out.summary.contains("\nwritten to c.toml:\n"),
            "{}",
            out.summary
        );
        let c = rho3_md::parse_str(&out.calibrated, "c.toml").unwrap();
        assert!((c.arm.l2 - md.arm.l2 - 0.8).abs() < 1e-6, "{}", c.arm.l2);
        let report = out.report.unwrap();
        assert!(report.contains("T35 model"));
        assert!(
            report.contains("of the 30 commanded poses of `v.csv` (60 rows;"),
            "{report}"
        );
        assert!(
            report.contains("| compensated (calibrate compensate) | "),
            "{report}"
        );
        // Each pose's two visits are 0.0229 mm apart: l = 0.01146 mm both, S_l = 0.
        let d = nalgebra::Vector3::new(0.01, -0.02, 0.005).norm() / 2.0;
        assert!(
            report.contains(&format!(
                "of the 30 poses measured more than once: mean {d:.4} mm, max {d:.4} mm"
            )),
            "{report}"
        );
        assert!(report
            .contains("![calibration figure: errors per pose, their distribution, AP](c.svg)"));
        assert!(out.figure.unwrap().svg().unwrap().starts_with("<svg"));
    }
}
