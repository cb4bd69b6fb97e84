//! Shared setup of the calibration tests: the machine data, reachable poses, errors.
#![allow(dead_code)]

use rho3_calib::model::{Model, ModelKind, ModelOpts, Nominal};
use rho3_calib::poses::{self, CandidateOpts};
use rho3_calib::sim::Errors;
use rho3_md::MachineData;

/// `fixtures/md/piap150.toml`: L1 and L7 non-zero, a tool off axis 6 and tilted.
pub fn md() -> MachineData {
    rho3_md::load_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/md/piap150.toml"
    ))
    .unwrap()
}

/// `n` reachable poses, seed `seed`.
pub fn poses(n: usize, seed: u64) -> Vec<[f64; 6]> {
    let md = md();
    let mut o = CandidateOpts::for_md(&md);
    o.count = n;
    o.seed = seed;
    poses::candidates(&md, &o).unwrap()
}

/// The estimation model.
pub fn model(kind: ModelKind, full: bool) -> Model {
    let mut o = ModelOpts::new(kind);
    o.full_pose = full;
    Model::new(o, &Nominal::from_md(&md()))
}

/// A tracker 3 m in front of the robot, turned half round.
pub fn registration(e: &mut Errors) {
    e.registration.xyz_mm = [3000.0, 500.0, -200.0];
    e.registration.oat_deg = [150.0, 0.2, -0.1];
}

/// Errors the T35 model can hold, none on the redundant parameters (L1, z1, L7, z6), so that
/// every parameter is recovered itself.
pub fn t35_errors() -> Errors {
    let mut e = Errors::default();
    e.arm.dl_mm = [0.0, 0.8, -0.5, 0.3, -0.6, 0.25, 0.0];
    e.zero.offset_deg = [0.0, -0.04, 0.03, 0.08, -0.06, 0.0];
    e.tool.dxyz_mm = [0.3, -0.2, 0.5];
    e.tool.doat_deg = [0.05, -0.03, 0.02];
    registration(&mut e);
    e
}

/// Errors outside the T35 model as well: twists, β2, a5 ≠ −a4, lateral offsets; none on the
/// redundant parameters of the complete model (d1, dtheta1, d6, dtheta6, a6, alpha6).
pub fn complete_errors() -> Errors {
    let mut e = t35_errors();
    e.zero.offset_deg = [0.0; 6];
    e.dh.dtheta_deg = [0.0, -0.04, 0.03, 0.08, -0.06, 0.0];
    e.dh.d_mm = [0.0, 0.0, 0.4, 0.2, -0.3, 0.0];
    e.dh.a_mm = [0.15, 0.0, 0.1, 0.0, 0.35, 0.0];
    e.dh.alpha_deg = [0.02, -0.03, 0.015, 0.01, -0.02, 0.0];
    e.dh.beta2_deg = 0.015;
    e
}
