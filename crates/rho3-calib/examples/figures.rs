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

fn main() {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "docs/figures".into()),
    );
    std::fs::create_dir_all(&dir).expect("output directory");
    dh_condition(&dir);
    pose_count(&dir);
    println!("written to {}", dir.display());
}
