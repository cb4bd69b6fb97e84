//! The start of a calibration (issue 18): the reflector is found wherever it is within 500 mm
//! of the flange with `[tool]` zero, the units hint needs a real scale error, and the complete
//! model's validation RMS does not depend on the tool guess.

mod common;

use nalgebra::Vector3;
use rho3_calib::fit::{self, calibrate, Stats};
use rho3_calib::meas::Measurement;
use rho3_calib::model::{Model, ModelKind, ModelOpts, Nominal};
use rho3_calib::{sim, workflow, CalibError};

/// Reflectors (mm, flange frame) at 0, 50, 200 and 500 mm from the flange.
const REFLECTORS: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [30.0, -40.0, 0.0],
    [-120.0, 0.0, 160.0],
    [200.0, -300.0, 346.4101615137755],
];

/// Tool guesses within 500 mm of the flange: zero, the 20 mm and 65 mm off the
/// reflector, and far ones on every side.
fn guesses(reflector: [f64; 3]) -> Vec<[f64; 3]> {
    let near = |d: [f64; 3]| core::array::from_fn(|i| reflector[i] + d[i]);
    vec![
        [0.0; 3],
        near([20.0, 0.0, 0.0]),
        near([0.0, -65.0, 0.0]),
        [0.0, 0.0, 500.0],
        [0.0, -500.0, 0.0],
        [-250.0, 250.0, -250.0],
    ]
}

/// The complete model's validation RMS from every guess within this factor of the best.
const START_SPREAD: f64 = 1.05;

/// The nominal machine data with `[tool]` at `xyz` (mm), the orientation kept.
fn nominal_with_tool(xyz: [f64; 3]) -> Nominal {
    let mut n = Nominal::from_md(&common::md());
    n.tool_xyz = xyz;
    n
}

/// A robot with `errors` whose reflector sits at `reflector` (flange frame, mm), measured at
/// `poses` with `noise` (mm), seed `seed`.
fn measure(
    errors: &sim::Errors,
    reflector: [f64; 3],
    poses: &[[f64; 6]],
    noise: f64,
    seed: u64,
) -> Vec<Measurement> {
    let truth = errors.truth(&nominal_with_tool(reflector), false);
    sim::measure(&truth, poses, noise, 0.0, seed)
}

fn model(kind: ModelKind, tool: [f64; 3]) -> Model {
    Model::new(ModelOpts::new(kind), &nominal_with_tool(tool))
}

#[test]
fn a_reflector_anywhere_within_500_mm_is_found_with_tool_zero() {
    let mut e = common::t35_errors();
    e.tool.dxyz_mm = [0.0; 3];
    let poses = common::poses(60, 3);
    for r in REFLECTORS {
        let dist = Vector3::from(r).norm();
        let meas = measure(&e, r, &poses, 0.0, 1);
        let m = model(ModelKind::T35, [0.0; 3]);
        let f = fit::start_frames(&m, &meas);
        let res = calibrate(&m, &meas, &mut |_, _| {})
            .unwrap_or_else(|err| panic!("reflector {dist:.0} mm: {err}"));
        let got = Vector3::new(
            res.model.get("tool.x"),
            res.model.get("tool.y"),
            res.model.get("tool.z"),
        );
        let miss = (got - Vector3::from(r)).norm();
        println!(
            "reflector {dist:5.1} mm: start {} rounds, start RMS {:.3} mm, scale {:.5}; \
             found {got:?}, off by {miss:.1e} mm, fit RMS {:.1e} mm",
            f.rounds, f.rms, f.scale, res.after.rms
        );
        assert!(
            miss < 1e-6,
            "reflector {r:?} ({dist:.0} mm): found {got:?}, off by {miss} mm"
        );
        assert!(
            res.after.rms < 1e-7,
            "reflector {dist:.0} mm: fit RMS {}",
            res.after.rms
        );
        assert!(
            (f.scale - 1.0).abs() < 0.01,
            "reflector {dist:.0} mm: start scale {} with the reflector estimated",
            f.scale
        );
    }
}

#[test]
fn wrong_units_are_told_only_when_the_scale_is_really_off() {
    let e = common::complete_errors();
    let r = REFLECTORS[3];
    let meas = measure(&e, r, &common::poses(60, 5), 0.015, 2);
    let m = model(ModelKind::T35, [0.0; 3]);
    // In mm, with the reflector 500 mm away and unknown: no complaint.
    let f = fit::start_frames(&m, &meas);
    assert!(f.rms < 10.0 && (f.scale - 1.0).abs() < 0.01, "{f:?}");
    calibrate(&m, &meas, &mut |_, _| {}).unwrap();
    // In metres: refused, and the scale says why.
    let metres: Vec<Measurement> = meas
        .iter()
        .map(|x| Measurement {
            p: x.p / 1000.0,
            ..x.clone()
        })
        .collect();
    match calibrate(&m, &metres, &mut |_, _| {}) {
        Err(err @ CalibError::NoFit { scale, .. }) => {
            assert!(scale < 0.01, "scale {scale}");
            assert!(err.to_string().contains("wrong units?"), "{err}");
        }
        other => panic!("metres accepted: {other:?}"),
    }
}

/// The complete model's validation RMS from every tool guess of [`GUESSES`]; returns them.
fn from_every_guess(
    label: &str,
    reflector: [f64; 3],
    fitset: &[Measurement],
    val: &[Measurement],
) -> Vec<f64> {
    let mut out = Vec::new();
    for guess in guesses(reflector) {
        let t35 = calibrate(&model(ModelKind::T35, guess), fitset, &mut |_, _| {}).unwrap();
        let c = workflow::complete_fit(
            &model(ModelKind::Complete, guess),
            &t35,
            fitset,
            &mut |_, _, _| {},
        )
        .unwrap();
        let v = Stats::model(&c.best.model, val).rms;
        println!(
            "{label}: tool guess {guess:?}: T35 validation RMS {:.4} mm, complete {:.4} mm \
             (staged SSE {:.5}, direct SSE {:.5} mm², {} kept)",
            Stats::model(&t35.model, val).rms,
            v,
            c.staged_sse,
            c.direct_sse,
            if c.staged_won { "staged" } else { "direct" }
        );
        out.push(v);
    }
    out
}

fn assert_spread(label: &str, reflector: [f64; 3], v: &[f64]) {
    let best = v.iter().cloned().fold(f64::INFINITY, f64::min);
    for (g, x) in guesses(reflector).iter().zip(v) {
        assert!(
            *x <= START_SPREAD * best,
            "{label}: from the tool guess {g:?} the complete model's validation RMS is \
             {x:.5} mm, the best found {best:.5} mm (limit {START_SPREAD}×)"
        );
    }
}

/// The case: 60 poses, 300 for validation, 15 µm noise, the reflector on a nest
/// 182 mm off the flange, the nominal `[tool]` zero or guessed.
#[test]
fn the_complete_model_does_not_depend_on_the_tool_guess() {
    let reflector = [40.0, -60.0, 167.2];
    let e = common::complete_errors();
    let fitset = measure(&e, reflector, &common::poses(60, 11), 0.015, 1);
    let val = measure(&e, reflector, &common::poses(300, 12), 0.015, 2);
    let v = from_every_guess("nest 182 mm", reflector, &fitset, &val);
    assert_spread("nest 182 mm", reflector, &v);
}

/// The same on the robot of `fixtures/calib/errors.toml` (the README's data), whose
/// reflector is piap150's tool plus the file's error.
#[test]
fn the_complete_model_does_not_depend_on_the_tool_guess_on_fixtures_calib() {
    let e = sim::Errors::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/calib/errors.toml"
    )))
    .unwrap();
    let md_tool = common::md().tool.xyz_mm;
    let fitset = measure(&e, md_tool, &common::poses(60, 13), 0.015, 1);
    let val = measure(&e, md_tool, &common::poses(300, 14), 0.015, 2);
    let reflector = core::array::from_fn(|i| md_tool[i] + e.tool.dxyz_mm[i]);
    let v = from_every_guess("fixtures/calib", reflector, &fitset, &val);
    assert_spread("fixtures/calib", reflector, &v);
}
