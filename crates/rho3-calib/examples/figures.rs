//! The figures of docs/calibration.md:
//!
//! ```sh
//! cargo run --release -p rho3-calib --example figures -- docs/figures
//! ```
//!
//! - `calib_pose_count.svg`: the model error on 200 validation poses after a T35 calibration
//!   (noise 15 µm) against the number of poses, optimised (O1) against random sets;
//! - `calib_dh_condition.svg`: the condition number of the complete model's scaled Jacobian
//!   against the twist between axes 2 and 3, plain DH against Hayati.
//! - `calib_reflector.svg`: a reflector 0 to 500 mm off the flange, `[tool]` zero: the
//!   validation RMS of both models and how far off the reflector is found (issue 18).
//! - `calib_start.svg`: the complete model's validation RMS from tool guesses within 500 mm,
//!   the start of before issue 18 (LM from the registration fitted with the guessed tool)
//!   against today's (registration and reflector fitted together, staged and direct fits).
//! - `calib_compensation.svg`: targets run through RTRAN with the calibrated T35 data against
//!   the simulated truth, uncompensated and compensated, and the complete model's own
//!   validation errors.
//!
//! `figures DIR [NAME...]` makes only the named ones (`pose_count`, `dh_condition`,
//! `reflector`, `start`, `compensation`); with `RHO3_PNG_DIR` set, PNG copies go there too.
//!
//! The numbers behind them are printed too. Deterministic (fixed seeds).

// Figures of calibration statistics: std's float methods are allowed (clippy.toml).
#![allow(clippy::disallowed_methods)]

use std::path::PathBuf;

use rho3_calib::fit::{self, calibrate, Stats};
use rho3_calib::ident;
use rho3_calib::meas::Measurement;
use rho3_calib::model::{Model, ModelKind, ModelOpts, Nominal};
use rho3_calib::plot::{self, Curve, Legend, Panel};
use rho3_calib::poses::{self, CandidateOpts};
use rho3_calib::sim::{self, Errors};

const NOISE_MM: f64 = 0.015;
const RUNS: usize = 20;

fn md() -> rho3_md::MachineData {
    rho3_md::load_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/md/piap150.toml"
    ))
    .expect("fixtures/md/piap150.toml")
}

fn errors() -> Errors {
    let mut e = Errors::default();
    e.arm.dl_mm = [0.0, 0.8, -0.5, 0.3, -0.6, 0.25, 0.0];
    e.zero.offset_deg = [0.0, -0.04, 0.03, 0.08, -0.06, 0.0];
    e.tool.dxyz_mm = [0.3, -0.2, 0.5];
    e.registration.xyz_mm = [3000.0, 500.0, -200.0];
    e.registration.oat_deg = [150.0, 0.2, -0.1];
    e
}

fn mean_val(model: &Model, truth: &Model, sets: &[Vec<[f64; 6]>], val: &[Measurement]) -> f64 {
    let mut sum = 0.0;
    for (i, s) in sets.iter().enumerate() {
        let meas = sim::measure(truth, s, NOISE_MM, 0.0, 500 + i as u64);
        let r = calibrate(model, &meas, &mut |_, _| {}).expect("calibration");
        sum += Stats::model(&r.model, val).rms;
    }
    sum / sets.len() as f64
}

fn pose_count(dir: &std::path::Path) {
    let md = md();
    let model = Model::new(ModelOpts::new(ModelKind::T35), &Nominal::from_md(&md));
    let truth = errors().truth(&model.nominal, false);
    let mut o = CandidateOpts::for_md(&md);
    o.seed = 31;
    let cand = poses::candidates(&md, &o).expect("candidates");
    o.count = 200;
    o.seed = 32;
    let val = sim::measure(&truth, &poses::candidates(&md, &o).unwrap(), 0.0, 0.0, 1);
    let b = poses::blocks(&model, &cand);
    let (mut opt, mut rnd) = (Vec::new(), Vec::new());
    println!("poses  optimised_mm  random_mm  O1_opt  O1_random");
    for n in [8, 12, 16, 24, 32, 48, 64, 96, 128] {
        let sel = poses::select(&b, n).expect("selection");
        let set: Vec<[f64; 6]> = sel.chosen.iter().map(|&i| cand[i]).collect();
        let rsets: Vec<Vec<usize>> = (0..RUNS as u64)
            .map(|s| poses::random(cand.len(), n, 900 + s))
            .collect();
        let o1r = rsets
            .iter()
            .map(|s| poses::observability(&b, s).o1)
            .sum::<f64>()
            / RUNS as f64;
        let rposes: Vec<Vec<[f64; 6]>> = rsets
            .iter()
            .map(|s| s.iter().map(|&i| cand[i]).collect())
            .collect();
        let vo = mean_val(&model, &truth, &vec![set; RUNS], &val);
        let vr = mean_val(&model, &truth, &rposes, &val);
        println!(
            "{n:5}  {vo:12.5}  {vr:9.5}  {:6.4}  {o1r:9.4}",
            sel.index.o1
        );
        opt.push((n as f64, vo));
        rnd.push((n as f64, vr));
    }
    let p = Panel {
        title: "T35 calibration, 15 µm noise: model error on 200 poses".into(),
        x_label: "poses measured".into(),
        y_label: "validation RMS (mm)".into(),
        log_x: false,
        log_y: false,
        curves: vec![
            Curve {
                label: "optimised (O1, greedy + exchange)".into(),
                points: opt,
                colour: 1,
                markers: true,
                markers_only: false,
            },
            Curve {
                label: format!("random (mean of {RUNS} sets)"),
                points: rnd,
                colour: 0,
                markers: true,
                markers_only: false,
            },
        ],
        vlines: Vec::new(),
        legend: Legend::UpperRight,
        room: (0.15, 0.0),
        x_integer: true,
        y_zero: true,
    };
    let svg = plot::svg(&[p], 760, 480).expect("svg");
    std::fs::write(dir.join("calib_pose_count.svg"), svg).expect("write");
}

fn dh_condition(dir: &std::path::Path) {
    let md = md();
    let nom = Nominal::from_md(&md);
    let alphas: Vec<f64> = (0..=12).map(|k| 10f64.powf(1.0 - 0.5 * k as f64)).collect();
    let mut curves = Vec::new();
    println!("alpha2_deg  kappa_hayati  kappa_dh");
    let mut rows = [Vec::new(), Vec::new()];
    for (c, kind) in [ModelKind::Complete, ModelKind::CompleteDh]
        .into_iter()
        .enumerate()
    {
        let mut m = Model::new(ModelOpts::new(kind), &nom);
        m.set("alpha2", 5.0);
        let cols = fit::structural(&m).free;
        for &a in &alphas {
            m.set("alpha2", a);
            rows[c].push((a, ident::cond_of(&fit::reference_jacobian(&m), &cols)));
        }
        curves.push(Curve {
            label: if kind == ModelKind::Complete {
                "Hayati: beta2 about y in place of d2".into()
            } else {
                "plain DH: d2".into()
            },
            points: rows[c].clone(),
            colour: if c == 0 { 2 } else { 0 },
            markers: true,
            markers_only: false,
        });
    }
    for i in 0..alphas.len() {
        println!(
            "{:10.2e}  {:12.1}  {:8.3e}",
            alphas[i], rows[0][i].1, rows[1][i].1
        );
    }
    let p = Panel {
        title: "Complete model: conditioning near parallel axes 2 and 3".into(),
        x_label: "twist alpha2 between axes 2 and 3 (deg)".into(),
        y_label: "condition number, scaled Jacobian".into(),
        log_x: true,
        log_y: true,
        curves,
        vlines: Vec::new(),
        legend: Legend::UpperRight,
        room: (1.0, 1.0),
        x_integer: false,
        y_zero: false,
    };
    let svg = plot::svg(&[p], 760, 480).expect("svg");
    std::fs::write(dir.join("calib_dh_condition.svg"), svg).expect("write");
}

/// Writes `panels` as `DIR/NAME.svg` (and a PNG copy into `RHO3_PNG_DIR` when set).
fn save(dir: &std::path::Path, name: &str, panels: Vec<Panel>) {
    let f = plot::Figure { panels };
    std::fs::write(dir.join(format!("{name}.svg")), f.svg().expect("svg")).expect("write");
    if let Ok(png) = std::env::var("RHO3_PNG_DIR") {
        f.png(&PathBuf::from(png).join(format!("{name}.png")))
            .expect("png");
    }
}

/// piap150 with `[tool]` zero: the nominal file knows no reflector.
fn nominal_no_tool() -> Nominal {
    let mut n = Nominal::from_md(&md());
    n.tool_xyz = [0.0; 3];
    n
}

/// The arm of `fixtures/calib/errors.toml` with the reflector at `r` (mm, flange frame).
fn nest_errors(r: [f64; 3]) -> Errors {
    let mut e = Errors::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/calib/errors.toml"
    )))
    .expect("fixtures/calib/errors.toml");
    e.tool.dxyz_mm = r;
    e
}

/// A direction of the unit sphere, deterministic in `k`.
fn direction(k: usize) -> [f64; 3] {
    let z = 1.0 - 2.0 * ((k as f64 * 0.618_034) % 1.0);
    let phi = k as f64 * 2.399_963;
    let s = (1.0 - z * z).sqrt();
    [s * phi.cos(), s * phi.sin(), z]
}

fn cand(n: usize, seed: u64) -> Vec<[f64; 6]> {
    let md = md();
    let mut o = CandidateOpts::for_md(&md);
    o.count = n;
    o.seed = seed;
    poses::candidates(&md, &o).expect("candidates")
}

fn reflector(dir: &std::path::Path) {
    let nom = nominal_no_tool();
    let fit_poses = cand(60, 31);
    let val_poses = cand(200, 32);
    let (mut t35v, mut compv, mut miss, mut miss_t35) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    println!(
        "reflector_mm  start_rounds  t35_val_rms  complete_val_rms  t35_found-true_mm  complete_found-true_mm"
    );
    for k in 0..=10 {
        let dist = 50.0 * k as f64;
        let d = direction(k + 3);
        let r = [dist * d[0], dist * d[1], dist * d[2]];
        let truth = nest_errors(r).truth(&nom, false);
        let meas = sim::measure(&truth, &fit_poses, NOISE_MM, 0.0, 1);
        let val = sim::measure(&truth, &val_poses, NOISE_MM, 0.0, 2);
        let t35m = Model::new(ModelOpts::new(ModelKind::T35), &nom);
        let cm = Model::new(ModelOpts::new(ModelKind::Complete), &nom);
        let rounds = fit::start_frames(&t35m, &meas).rounds;
        let t35 = calibrate(&t35m, &meas, &mut |_, _| {}).expect("T35");
        let c = rho3_calib::workflow::complete_fit(&cm, &t35, &meas, &mut |_, _, _| {})
            .expect("complete")
            .best;
        // The distance of the reflector from the flange centre: what the tool cannot trade
        // with the axis-6 zero (a turn about axis 6 moves the reflector but keeps it).
        let norm = |m: &Model| {
            ["tool.x", "tool.y", "tool.z"]
                .iter()
                .map(|k| m.get(k).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        let off = norm(&c.model) - norm(&truth);
        let off_t35 = norm(&t35.model) - norm(&truth);
        let (a, b) = (
            Stats::model(&t35.model, &val).rms,
            Stats::model(&c.model, &val).rms,
        );
        println!("{dist:12.0}  {rounds:12}  {a:11.4}  {b:16.4}  {off_t35:17.4}  {off:22.4}");
        t35v.push((dist, a));
        compv.push((dist, b));
        // At 0 mm the reflector is on axis 6: positions cannot tell axis 6's direction, the
        // complete model's wrist and tool trade freely (its positions stay right): not drawn.
        if dist > 0.0 {
            miss.push((dist, off));
            miss_t35.push((dist, off_t35));
        }
    }
    let curve = |label: &str, points, colour| Curve {
        label: label.into(),
        points,
        colour,
        markers: true,
        markers_only: false,
    };
    let p1 = Panel {
        title: "[tool] zero, reflector unknown: validation RMS".into(),
        x_label: "reflector distance from the flange (mm)".into(),
        y_label: "validation RMS (mm)".into(),
        log_x: false,
        log_y: false,
        curves: vec![
            curve("T35 model", t35v, 1),
            curve("complete model", compv, 2),
        ],
        vlines: Vec::new(),
        legend: Legend::UpperRight,
        room: (0.35, 0.0),
        x_integer: true,
        y_zero: true,
    };
    let p2 = Panel {
        title: "The reflector found: its distance from the flange".into(),
        x_label: "reflector distance from the flange (mm)".into(),
        y_label: "found minus true (mm)".into(),
        log_x: false,
        log_y: false,
        curves: vec![
            curve("T35 model", miss_t35, 1),
            curve("complete model", miss, 2),
        ],
        vlines: Vec::new(),
        legend: Legend::UpperRight,
        room: (0.4, 0.0),
        x_integer: true,
        y_zero: false,
    };
    save(dir, "calib_reflector", vec![p1, p2]);
}

/// The start of before issue 18: the registration fitted with the guessed tool, then LM.
fn old_start(model: &Model, meas: &[Measurement]) -> Option<Model> {
    let mut m = model.clone();
    let a: Vec<_> = meas.iter().map(|x| m.predict(&x.mk).p).collect();
    let b: Vec<_> = meas.iter().map(|x| x.p).collect();
    let (reg, rms, _) = fit::best_fit(&a, &b);
    if rms > fit::NO_FIT_RMS_MM {
        return None;
    }
    m.reg0 = reg;
    Some(m)
}

fn start_independence(dir: &std::path::Path) {
    let reflector = [40.0, -60.0, 167.2];
    let fit_poses = cand(60, 41);
    let val_poses = cand(300, 42);
    let truth = nest_errors(reflector).truth(&nominal_no_tool(), false);
    let meas = sim::measure(&truth, &fit_poses, NOISE_MM, 0.0, 1);
    let val = sim::measure(&truth, &val_poses, NOISE_MM, 0.0, 2);
    let (mut new, mut old) = (Vec::new(), Vec::new());
    let mut refused_from = f64::INFINITY;
    println!("guess_off_mm  guess_from_flange_mm  old_start_val_rms  new_val_rms");
    for k in 0..24 {
        // Guesses from the true reflector outwards, up to 500 mm from the flange.
        let off = 25.0 * k as f64;
        let d = direction(k + 11);
        let g: [f64; 3] = core::array::from_fn(|i| reflector[i] + off * d[i]);
        let from_flange = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
        if from_flange > 500.0 {
            continue;
        }
        let mut nom = nominal_no_tool();
        nom.tool_xyz = g;
        let t35m = Model::new(ModelOpts::new(ModelKind::T35), &nom);
        let cm = Model::new(ModelOpts::new(ModelKind::Complete), &nom);
        let t35 = calibrate(&t35m, &meas, &mut |_, _| {}).expect("T35");
        let c = rho3_calib::workflow::complete_fit(&cm, &t35, &meas, &mut |_, _, _| {})
            .expect("complete")
            .best;
        let v_new = Stats::model(&c.model, &val).rms;
        let v_old = old_start(&cm, &meas).and_then(|s| {
            fit::calibrate_from(&cm, Some(&s), &meas, &mut |_, _| {})
                .ok()
                .map(|r| Stats::model(&r.model, &val).rms)
        });
        println!(
            "{off:12.0}  {from_flange:20.1}  {:>17}  {v_new:11.4}",
            v_old.map_or("refused".into(), |v| format!("{v:.4}"))
        );
        new.push((off, v_new));
        match v_old {
            Some(v) => old.push((off, v)),
            None => refused_from = refused_from.min(off),
        }
    }
    let p = Panel {
        title: "Complete model from tool guesses (reflector 182 mm off the flange)".into(),
        x_label: "tool guess: distance from the true reflector (mm)".into(),
        y_label: "complete model: validation RMS (mm)".into(),
        log_x: false,
        log_y: false,
        curves: vec![
            Curve {
                label: "registration + reflector, staged and direct".into(),
                points: new,
                colour: 2,
                markers: true,
                markers_only: false,
            },
            Curve {
                label: format!(
                    "before issue 18: registration with the guess (refused from {refused_from:.0} mm)"
                ),
                points: old,
                colour: 0,
                markers: true,
                markers_only: true,
            },
        ],
        vlines: Vec::new(),
        legend: Legend::UpperLeft,
        room: (0.6, 0.0),
        x_integer: true,
        y_zero: true,
    };
    save(dir, "calib_start", vec![p]);
}

fn compensation(dir: &std::path::Path) {
    use rho3_calib::compensate::Compensator;
    use rho3_calib::complete::CompleteFile;
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/calib/piap150_no_tool.toml"
    ))
    .expect("piap150_no_tool.toml");
    let md = rho3_md::parse_str(&text, "piap150_no_tool.toml").expect("md");
    let e = Errors::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/calib/nest.toml"
    )))
    .expect("nest.toml");
    let truth = e.truth(&Nominal::from_md(&md), false);
    let meas = sim::measure(&truth, &cand(60, 51), NOISE_MM, 0.0, 1);
    let val_poses = cand(300, 52);
    let val = sim::measure(&truth, &val_poses, NOISE_MM, 0.0, 2);
    let out = rho3_calib::workflow::calibrate(
        &rho3_calib::workflow::CalibrateInput {
            md_text: &text,
            md_name: "piap150_no_tool.toml",
            meas: &meas,
            meas_name: "meas.csv",
            validate: Some((&val, "val.csv")),
            output_name: "calibrated.toml",
            model: ModelKind::T35,
            couplings: false,
            report: false,
            plot: false,
            complete_out: true,
            plot_name: None,
        },
        &mut |_, _, _| {},
    )
    .expect("calibrate");
    let cal = rho3_md::parse_str(&out.calibrated, "calibrated.toml").expect("cal");
    let complete =
        CompleteFile::parse(&out.complete.expect("complete"), "complete.toml").expect("complete");
    let mut c =
        Compensator::new(&cal, "calibrated.toml", &complete, "complete.toml").expect("compensator");
    let to_device = complete
        .t35
        .registration
        .mul(&sim::registration(cal.base.xyz_mm, cal.base.oat_deg).inverse());
    let (mut before, mut after) = (Vec::new(), Vec::new());
    for mk in &val_poses {
        let x = c.vtran(mk, [0.0; 3]).expect("vtran");
        let want = to_device.apply(&nalgebra::Vector3::new(x[0], x[1], x[2]));
        let (Ok(q), Ok(k)) = (c.rtran(&x, mk), c.compensate(&x, mk)) else {
            continue;
        };
        before.push((truth.predict(&q).p - want).norm());
        after.push((truth.predict(&k.mk).p - want).norm());
    }
    lin_between_compensated_ends(&mut c);
    let cv = Stats::model(&complete.model, &val);
    let (b, a) = (Stats::of(before), Stats::of(after));
    println!(
        "compensation, {} targets against the truth: uncompensated RMS {:.4} max {:.4} mm, \
         compensated RMS {:.4} max {:.4} mm; complete model validation RMS {:.4} mm; ratio {:.3}",
        a.errors.len(),
        b.rms,
        b.max,
        a.rms,
        a.max,
        cv.rms,
        a.rms / cv.rms
    );
    let curve = |label: String, v: &[f64], colour| Curve {
        label,
        points: plot::cdf(v),
        colour,
        markers: false,
        markers_only: false,
    };
    let p = Panel {
        title: "Targets through RTRAN with the calibrated T35 data, against the truth".into(),
        x_label: "position error (mm)".into(),
        y_label: "share of targets".into(),
        log_x: true,
        log_y: false,
        curves: vec![
            curve("uncompensated".into(), &b.errors, 1),
            curve("compensated".into(), &a.errors, 2),
            curve("complete model (validation)".into(), &cv.errors, 4),
        ],
        vlines: Vec::new(),
        legend: Legend::LowerRight,
        room: (0.0, 60.0),
        x_integer: false,
        y_zero: false,
    };
    save(dir, "calib_compensation", vec![p]);
}

/// A LIN between compensated end points: the controller interpolates the straight line
/// between the compensated targets in its own (T35) space; how far does the robot, as the
/// complete model says, leave the straight line between the original ones? The LIN moves of
/// the press-tending program (on the calibrated 150 kg arm), sampled every 1 % of the path.
fn lin_between_compensated_ends(c: &mut rho3_calib::compensate::Compensator) {
    let prog = rho3_motion::press_tending();
    let mut axes = prog.start;
    let mut from = c.vtran(&axes, [0.0; 3]).expect("vtran");
    println!("LIN between compensated end points (press tending on the calibrated 150 kg arm):");
    println!("move                        length_mm  max_dev_mm  dev_uncompensated_mm");
    let mut worst: f64 = 0.0;
    for mv in &prog.moves {
        let to = match mv.kind {
            rho3_motion::program::MoveKind::Lin { to, .. } => to,
            rho3_motion::program::MoveKind::Ptp { target, .. } => {
                let p = match target {
                    rho3_motion::program::PtpTarget::Pose(p) => p,
                    rho3_motion::program::PtpTarget::Axes(a) => {
                        c.vtran(&a, [0.0; 3]).expect("vtran")
                    }
                };
                from = p;
                axes = c.compensate(&p, &axes).map(|k| k.mk).unwrap_or(axes);
                continue;
            }
            rho3_motion::program::MoveKind::Circ { to, .. } => {
                from = to;
                axes = c.compensate(&to, &axes).map(|k| k.mk).unwrap_or(axes);
                continue;
            }
        };
        let (Ok(a), Ok(b)) = (c.compensate(&from, &axes), c.compensate(&to, &axes)) else {
            from = to;
            continue;
        };
        let (mut dev, mut dev0) = (0.0f64, 0.0f64);
        let mut q = a.mk;
        for k in 0..=100 {
            let s = k as f64 / 100.0;
            // Position straight, O, A, T linear (the LIN's orientation moves little here).
            let lerp = |x: &[f64; 6], y: &[f64; 6]| -> [f64; 6] {
                core::array::from_fn(|i| x[i] + s * (y[i] - x[i]))
            };
            let want = lerp(&from, &to);
            let cmd = lerp(&a.rk, &b.rk);
            let Ok(qc) = c.rtran(&cmd, &q) else { continue };
            q = qc;
            dev = dev.max(c.error(&qc, &want).0);
            if let Ok(q0) = c.rtran(&want, &qc) {
                dev0 = dev0.max(c.error(&q0, &want).0);
            }
        }
        let len = ((0..3).map(|i| (to[i] - from[i]).powi(2)).sum::<f64>()).sqrt();
        println!("{:<27} {len:10.1}  {dev:10.4}  {dev0:20.4}", mv.name);
        worst = worst.max(dev);
        from = to;
        axes = b.mk;
    }
    println!("largest deviation between compensated end points: {worst:.4} mm");
}

fn main() {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().unwrap_or_else(|| "docs/figures".into()));
    let names: Vec<String> = args.collect();
    let want = |n: &str| names.is_empty() || names.iter().any(|x| x == n);
    std::fs::create_dir_all(&dir).expect("output directory");
    if want("dh_condition") {
        dh_condition(&dir);
    }
    if want("pose_count") {
        pose_count(&dir);
    }
    if want("reflector") {
        reflector(&dir);
    }
    if want("start") {
        start_independence(&dir);
    }
    if want("compensation") {
        compensation(&dir);
    }
    println!("written to {}", dir.display());
}
