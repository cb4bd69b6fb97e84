//! Noisy data: the estimates scatter as their predicted standard deviations say, the complete
//! model reaches the noise floor where the T35 model cannot, and the validation error falls
//! with the pose count, faster with optimised poses than with random ones.
//!
//! The full Monte Carlo run (300 calibrations a model) is slow in a debug build and ignored
//! by default:
//!
//! ```sh
//! cargo test -p rho3-calib --release --test statistics -- --ignored --nocapture
//! ```

mod common;

use rho3_calib::fit::{calibrate, Stats};
use rho3_calib::model::{Group, ModelKind};
use rho3_calib::poses::{self, CandidateOpts};
use rho3_calib::sim::{self, Errors};

/// Laser-tracker noise per coordinate (mm).
const NOISE_MM: f64 = 0.015;

/// The share of |z| ≤ 2 over `runs` noisy calibrations, z = (estimate − truth)/σ of every
/// free robot and tool parameter, and how many z-scores that was.
fn z_scores(kind: ModelKind, errors: &Errors, runs: u64) -> (f64, usize) {
    let model = common::model(kind, false);
    let truth_c = errors.truth(&model.nominal, false);
    let truth = match kind {
        ModelKind::T35 => model.t35_of(&truth_c.t35_update()),
        _ => truth_c.clone(),
    };
    let poses = common::poses(60, 11);
    let (mut inside, mut total) = (0usize, 0usize);
    for run in 0..runs {
        let meas = sim::measure(&truth_c, &poses, NOISE_MM, 0.0, 1000 + run);
        let r = calibrate(&model, &meas, &mut |_, _| {}).unwrap();
        for e in &r.estimates {
            if e.group == Group::Registration {
                continue;
            }
            let Some(s) = e.std else { continue };
            let z = (e.value - truth.get(&e.name)) / s;
            total += 1;
            if z.abs() <= 2.0 {
                inside += 1;
            }
        }
        assert!(
            (r.sigma / NOISE_MM - 1.0).abs() < 0.25,
            "run {run}: sigma {} mm",
            r.sigma
        );
    }
    (inside as f64 / total as f64, total)
}

#[test]
fn z_scores_fast() {
    let (share, n) = z_scores(ModelKind::T35, &common::t35_errors(), 20);
    println!("T35: {:.1} % of {n} z-scores within 2 sigma", 100.0 * share);
    // 20 runs × 12 robot and tool parameters: the binomial spread of the share is 1.4 %.
    assert!((0.91..=0.99).contains(&share), "{share}");
}

#[test]
#[ignore = "slow: 2 x 300 calibrations; run with --release --ignored"]
fn z_scores_monte_carlo() {
    for (kind, e) in [
        (ModelKind::T35, common::t35_errors()),
        (ModelKind::Complete, common::complete_errors()),
    ] {
        let (share, n) = z_scores(kind, &e, 300);
        println!(
            "{kind:?}: {:.2} % of {n} z-scores within 2 sigma",
            100.0 * share
        );
        assert!((0.935..=0.965).contains(&share), "{kind:?}: {share}");
    }
}

#[test]
fn complete_model_reaches_the_noise_floor_where_t35_cannot() {
    let e = common::complete_errors();
    let nominal = common::model(ModelKind::T35, false).nominal;
    let truth = e.truth(&nominal, false);
    let meas = sim::measure(&truth, &common::poses(60, 12), NOISE_MM, 0.0, 5);
    let val_clean = sim::measure(&truth, &common::poses(100, 13), 0.0, 0.0, 6);
    let t35 = calibrate(&common::model(ModelKind::T35, false), &meas, &mut |_, _| {}).unwrap();
    let full = calibrate(
        &common::model(ModelKind::Complete, false),
        &meas,
        &mut |_, _| {},
    )
    .unwrap();
    let (vt, vc) = (
        Stats::model(&t35.model, &val_clean),
        Stats::model(&full.model, &val_clean),
    );
    println!(
        "before {:.3} mm; fit sigma: T35 {:.4}, complete {:.4} mm; model error on 100 \
         validation poses: T35 {:.4}, complete {:.4} mm RMS",
        t35.before.rms, t35.sigma, full.sigma, vt.rms, vc.rms
    );
    // The complete model's residual σ is the noise; its model error is a fraction of it.
    assert!((full.sigma / NOISE_MM - 1.0).abs() < 0.2, "{}", full.sigma);
    assert!(vc.rms < NOISE_MM, "{}", vc.rms);
    // The T35 model cannot describe twists, β2 and a5 ≠ −a4: several times the noise.
    assert!(t35.sigma > 3.0 * NOISE_MM, "{}", t35.sigma);
    assert!(vt.rms > 5.0 * vc.rms, "{} vs {}", vt.rms, vc.rms);
}

/// Mean model error (mm RMS on clean validation poses) of T35 calibrations on `sets` of
/// poses, each with its own noise.
fn mean_val(
    sets: &[Vec<[f64; 6]>],
    truth: &rho3_calib::model::Model,
    val: &[rho3_calib::meas::Measurement],
) -> f64 {
    let model = common::model(ModelKind::T35, false);
    let mut sum = 0.0;
    for (i, s) in sets.iter().enumerate() {
        let meas = sim::measure(truth, s, NOISE_MM, 0.0, 77 + i as u64);
        let r = calibrate(&model, &meas, &mut |_, _| {}).unwrap();
        sum += Stats::model(&r.model, val).rms;
    }
    sum / sets.len() as f64
}

/// Noise realisations (optimised set) and random sets per pose count.
const RUNS: usize = 8;

#[test]
fn validation_error_falls_with_pose_count_and_optimised_beats_random() {
    let md = common::md();
    let model = common::model(ModelKind::T35, false);
    let truth = common::t35_errors().truth(&model.nominal, false);
    let val = sim::measure(&truth, &common::poses(100, 21), 0.0, 0.0, 1);
    let mut o = CandidateOpts::for_md(&md);
    o.count = 1500;
    o.seed = 22;
    let cand = poses::candidates(&md, &o).unwrap();
    let b = poses::blocks(&model, &cand);
    let mut last_opt = f64::INFINITY;
    for n in [12, 24, 48] {
        let sel = poses::select(&b, n).unwrap();
        let opt: Vec<[f64; 6]> = sel.chosen.iter().map(|&i| cand[i]).collect();
        let opt_sets = vec![opt; RUNS];
        let rnd_sets: Vec<Vec<[f64; 6]>> = (0..RUNS as u64)
            .map(|s| {
                poses::random(cand.len(), n, 100 + s)
                    .iter()
                    .map(|&i| cand[i])
                    .collect()
            })
            .collect();
        let (vo, vr) = (
            mean_val(&opt_sets, &truth, &val),
            mean_val(&rnd_sets, &truth, &val),
        );
        let ro: f64 = rnd_sets
            .iter()
            .map(|s| {
                let idx: Vec<usize> = s
                    .iter()
                    .map(|p| cand.iter().position(|c| c == p).unwrap())
                    .collect();
                poses::observability(&b, &idx).o1
            })
            .sum::<f64>()
            / RUNS as f64;
        println!(
            "{n} poses: optimised {vo:.4} mm (O1 {:.4}), random {vr:.4} mm (O1 {ro:.4})",
            sel.index.o1
        );
        assert!(vo < vr, "{n} poses: optimised {vo} vs random {vr}");
        assert!(sel.index.o1 > ro);
        assert!(vo < last_opt, "{n} poses: {vo} not below {last_opt}");
        last_opt = vo;
    }
}
