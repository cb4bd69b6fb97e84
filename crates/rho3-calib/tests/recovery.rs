//! Noise-free synthetic data: every identifiable parameter is recovered to 1e-6 (mm and
//! degrees), for both models, positions and full poses; the redundant ones are absorbed
//! exactly; the calibrated machine data runs in the T35 core and reproduces the measurements.

#![allow(clippy::needless_range_loop)]

mod common;

use nalgebra::Vector3;
use rho3_calib::chain::{oat_deg_of, rot_oat_deg};
use rho3_calib::fit::calibrate;
use rho3_calib::model::{Group, Model, ModelKind};
use rho3_calib::output;
use rho3_calib::sim;
use rho3_t35::{REALFELD, T35};

/// Recovery tolerance (mm and degrees), the issue's.
const TOL: f64 = 1e-6;
/// The registration recovered to this (mm, and rad of its rotation).
const TOL_REG: f64 = 1e-6;

/// Compares every free robot and tool parameter of `est` with `truth` (same parameters).
fn compare(est: &Model, truth: &Model, fixed: &[String]) {
    for (k, p) in est.params.iter().enumerate() {
        if p.group == Group::Registration || fixed.contains(&p.name) {
            continue;
        }
        if p.name.starts_with("tool.r") {
            continue; // the tool orientation is compared as a rotation below
        }
        let (e, t) = (est.values[k], truth.get(&p.name));
        assert!(
            (e - t).abs() < TOL,
            "{}: estimate {e}, truth {t}, error {:e} {}",
            p.name,
            e - t,
            p.unit.symbol()
        );
    }
    let (a, b) = (est.registration(), truth.registration());
    assert!(
        (a.p - b.p).norm() < TOL_REG,
        "registration origin {} vs {}",
        a.p,
        b.p
    );
    assert!((a.r - b.r).norm() < TOL_REG, "registration rotation");
    if est.opts.full_pose {
        let d = (est.tool_r() - truth.tool_r()).norm();
        assert!(d < TOL.to_radians(), "tool orientation off by {d:e}");
    }
}

fn run(kind: ModelKind, full: bool, errors: &sim::Errors) {
    let model = common::model(kind, full);
    let truth_c = errors.truth(&rho3_calib::model::Nominal::from_md(&common::md()), full);
    let meas = sim::measure(&truth_c, &common::poses(60, 3), 0.0, 0.0, 1);
    let r = calibrate(&model, &meas, &mut |_, _| {}).unwrap();
    let fixed: Vec<String> = r.ident.fixed.iter().map(|f| f.name.clone()).collect();
    // The truth in the estimated model's own parameters.
    let truth = match kind {
        ModelKind::T35 => {
            let mut t = model.t35_of(&truth_c.t35_update());
            t.reg0 = truth_c.registration();
            t.tool_r0 = truth_c.tool_r();
            t
        }
        _ => truth_c.clone(),
    };
    compare(&r.model, &truth, &fixed);
    assert!(
        r.after.rms < 1e-7,
        "{kind:?} full {full}: fit RMS {}",
        r.after.rms
    );
    let val = sim::measure(&truth_c, &common::poses(50, 4), 0.0, 0.0, 2);
    let v = rho3_calib::fit::Stats::model(&r.model, &val);
    assert!(
        v.max < 1e-6,
        "{kind:?} full {full}: validation max {} mm",
        v.max
    );
    println!(
        "{kind:?} full {full}: {} free, fixed {fixed:?}, before {:.3} mm RMS, after {:.1e}, {} iterations",
        r.ident.free.len(),
        r.before.rms,
        r.after.rms,
        r.iterations
    );
}

#[test]
fn t35_model_recovers_every_identifiable_parameter() {
    run(ModelKind::T35, false, &common::t35_errors());
    run(ModelKind::T35, true, &common::t35_errors());
}

#[test]
fn complete_model_recovers_errors_outside_t35() {
    run(ModelKind::Complete, false, &common::complete_errors());
    run(ModelKind::Complete, true, &common::complete_errors());
}

#[test]
fn t35_model_with_couplings_recovers_them() {
    let mut e = common::t35_errors();
    e.coupling.df = [0.002, -0.001, 0.0015, 0.003];
    let mut model = common::model(ModelKind::T35, false);
    model.opts.couplings = true;
    let model = Model::new(model.opts, &model.nominal);
    let truth = e.truth(&model.nominal, false);
    let meas = sim::measure(&truth, &common::poses(80, 5), 0.0, 0.0, 1);
    let r = calibrate(&model, &meas, &mut |_, _| {}).unwrap();
    let nominal_f = common::md().coupling.to_array();
    for i in 0..4 {
        let got = r.model.get(&format!("F{}", i + 1));
        let want = nominal_f[i] + e.coupling.df[i];
        assert!((got - want).abs() < 1e-9, "F{}: {got} vs {want}", i + 1);
    }
}

/// The redundant parameters are fixed, and what they would have been goes exactly into the
/// parameter they are redundant with: ΔL7 into tool.z, ΔL1 and Δz1 into the registration.
#[test]
fn redundant_errors_are_absorbed_exactly() {
    let mut e = common::t35_errors();
    e.arm.dl_mm[0] = 1.2; // L1
    e.arm.dl_mm[6] = -0.7; // L7
    e.zero.offset_deg[0] = 0.06; // z1
    let model = common::model(ModelKind::T35, false);
    let truth = e.truth(&model.nominal, false);
    let meas = sim::measure(&truth, &common::poses(60, 6), 0.0, 0.0, 1);
    let r = calibrate(&model, &meas, &mut |_, _| {}).unwrap();
    assert_eq!(r.model.get("L7"), model.get("L7"), "L7 fixed at nominal");
    assert_eq!(r.model.get("L1"), model.get("L1"), "L1 fixed at nominal");
    let tz = model.get("tool.z") + e.tool.dxyz_mm[2] - 0.7;
    assert!(
        (r.model.get("tool.z") - tz).abs() < TOL,
        "tool.z takes L7's error"
    );
    let val = sim::measure(&truth, &common::poses(40, 7), 0.0, 0.0, 2);
    let v = rho3_calib::fit::Stats::model(&r.model, &val);
    assert!(v.max < 1e-6, "validation max {} mm", v.max);
}

/// The calibrated machine data, written as TOML, loaded and installed in the T35 core,
/// reproduces the measured points through the registration: firmware can use it.
#[test]
fn calibrated_machine_data_runs_in_the_core() {
    let e = common::t35_errors();
    let model = common::model(ModelKind::T35, true);
    let truth = e.truth(&model.nominal, true);
    let meas = sim::measure(&truth, &common::poses(60, 8), 0.0, 0.0, 1);
    let r = calibrate(&model, &meas, &mut |_, _| {}).unwrap();
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/md/piap150.toml"
    ))
    .unwrap();
    let out = output::calibrated_toml(&text, "piap150.toml", &r.model.t35_update(), &[]).unwrap();
    let md = rho3_md::parse_str(&out, "calibrated.toml").unwrap();
    assert!(md.zero.offset_deg.iter().any(|&z| z != 0.0));
    let reg = r.model.registration();
    let reg_text = output::registration_toml(&reg, &[]);
    let reg_back: toml::Table = toml::from_str(&reg_text).unwrap();
    assert!(reg_back.contains_key("xyz_mm") && reg_back.contains_key("oat_deg"));
    let mut t35 = T35::default();
    md.install(&mut t35, 1).unwrap();
    let mut worst: f64 = 0.0;
    for m in &meas {
        let mut mk: REALFELD = [0.0; 20];
        mk[..6].copy_from_slice(&m.mk);
        let mut rk: REALFELD = [0.0; 20];
        t35.vtranp35(&mk, &mut rk, 1).unwrap();
        // [base] of piap150 is the identity: RK is the robot-foot frame.
        let p = reg.apply(&Vector3::new(rk[0], rk[1], rk[2]));
        worst = worst.max((p - m.p).norm());
        let r_dev = reg.r * rot_oat_deg([rk[3], rk[4], rk[5]]);
        let o = oat_deg_of(&(r_dev * m.r.unwrap().transpose()));
        assert!(o.iter().all(|x| x.abs() < 1e-5), "orientation {o:?}");
    }
    // Rounded to 1e-6 mm / 1e-7 deg in the file: a few µm at most over 2 m.
    assert!(
        worst < 5e-6,
        "core with the calibrated machine data: {worst} mm"
    );
}
