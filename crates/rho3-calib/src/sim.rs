//! Simulated measurements: a perturbed robot, seen by a device with Gaussian noise.
//!
//! The perturbed robot is the complete model (Hayati at joint 2) around the nominal machine
//! data plus the T35-level errors, with the DH errors outside T35 on top, so that one file
//! describes errors of both kinds. The errors file (`--errors ERRORS.toml`), every section and
//! key optional, all zero by default:
//!
//! ```toml
//! [arm]            # added to L1..L7 (mm)
//! dl_mm = [0.0, 0.8, -0.5, 0.3, -0.6, 0.25, 0.0]
//! [zero]           # added to the nominal [zero] offset_deg (deg)
//! offset_deg = [0.05, -0.04, 0.03, 0.08, -0.06, 0.0]
//! [coupling]       # added to F1..F4
//! df = [0.0, 0.0, 0.0, 0.0]
//! [tool]           # added to the nominal tool: position (mm) and O, A, T after it (deg)
//! dxyz_mm = [0.3, -0.2, 0.5]
//! doat_deg = [0.0, 0.0, 0.0]
//! [registration]   # the robot foot in the device frame (absolute)
//! xyz_mm = [3000.0, 500.0, -200.0]
//! oat_deg = [150.0, 0.2, -0.1]
//! [dh]             # errors outside T35, joints 1..6: Rz(θ+dθ)·Tz(d+dd)·Tx(a+da)·Rx(α+dα)
//! dtheta_deg = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
//! d_mm = [0.0, 0.0, 0.4, 0.0, -0.3, 0.0]     # d_mm[1] must be 0: joint 2 has beta2
//! a_mm = [0.0, 0.0, 0.0, 0.0, 0.35, 0.0]     # a5 = -L6 + 0.35: a5 != -a4
//! alpha_deg = [0.02, -0.03, 0.0, 0.01, 0.0, 0.0]
//! beta2_deg = 0.015                          # axes 2 and 3 not quite parallel
//! ```

use nalgebra::Vector3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use crate::chain::rot_oat_deg;
use crate::chain::{rot, Axis, Pose};
use crate::error::CalibError;
use crate::meas::{Measurement, PoseRow};
use crate::model::{Model, ModelKind, ModelOpts, Nominal};
use crate::spanned::{Doc, Section};

/// The sections of an errors file.
const SECTIONS: &[&str] = &["arm", "zero", "coupling", "tool", "registration", "dh"];
/// What an array of n numbers must be, by n.
const ARRAY_TEXT: [&str; 8] = [
    "an empty array",
    "an array of 1 number",
    "an array of 2 numbers",
    "an array of 3 numbers",
    "an array of 4 numbers",
    "an array of 5 numbers",
    "an array of 6 numbers",
    "an array of 7 numbers",
];

/// The errors of a simulated robot (the errors file).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Errors {
    /// `[arm]`.
    pub arm: ArmErrors,
    /// `[zero]`.
    pub zero: ZeroErrors,
    /// `[coupling]`.
    pub coupling: CouplingErrors,
    /// `[tool]`.
    pub tool: ToolErrors,
    /// `[registration]`.
    pub registration: RegistrationTruth,
    /// `[dh]`.
    pub dh: DhErrors,
}

/// `[arm] dl_mm`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ArmErrors {
    /// Added to L1..L7 (mm).
    pub dl_mm: [f64; 7],
}

/// `[zero] offset_deg`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ZeroErrors {
    /// Added to the nominal zero offsets (deg).
    pub offset_deg: [f64; 6],
}

/// `[coupling] df`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CouplingErrors {
    /// Added to F1..F4.
    pub df: [f64; 4],
}

/// `[tool]`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ToolErrors {
    /// Added to the tool position (mm).
    pub dxyz_mm: [f64; 3],
    /// `Rz·Ry·Rx` after the nominal tool orientation (deg).
    pub doat_deg: [f64; 3],
}

/// `[registration]`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RegistrationTruth {
    /// Robot foot origin in the device frame (mm).
    pub xyz_mm: [f64; 3],
    /// Its orientation, O, A, T (deg).
    pub oat_deg: [f64; 3],
}

/// `[dh]`: errors outside the T35 model.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DhErrors {
    /// Joint angle offsets (deg), after the coupling.
    pub dtheta_deg: [f64; 6],
    /// Added to d1..d6 (mm); `d_mm[1]` must be 0.
    pub d_mm: [f64; 6],
    /// Added to a1..a6 (mm).
    pub a_mm: [f64; 6],
    /// Added to α1..α6 (deg).
    pub alpha_deg: [f64; 6],
    /// Hayati's tilt of axis 3 against axis 2 (deg).
    pub beta2_deg: f64,
}

impl Errors {
    /// Parses an errors file's text; `file` names it in messages, which are those of machine
    /// data: `FILE:LINE:COL: KEY: RULE, got VALUE`.
    pub fn parse(text: &str, file: &str) -> Result<Errors, CalibError> {
        let d = Doc::parse(text, file, SECTIONS)?;
        let mut e = Errors::default();
        let arr = |s: &Section<'_>, key: &str, out: &mut [f64]| -> Result<(), CalibError> {
            let n = out.len();
            if let Some(v) = d.array(s, key, n, ARRAY_TEXT[n])? {
                out.copy_from_slice(&v);
            }
            Ok(())
        };
        let s = d.section("arm", &["dl_mm"])?;
        arr(&s, "dl_mm", &mut e.arm.dl_mm)?;
        let s = d.section("zero", &["offset_deg"])?;
        arr(&s, "offset_deg", &mut e.zero.offset_deg)?;
        let s = d.section("coupling", &["df"])?;
        arr(&s, "df", &mut e.coupling.df)?;
        let s = d.section("tool", &["dxyz_mm", "doat_deg"])?;
        arr(&s, "dxyz_mm", &mut e.tool.dxyz_mm)?;
        arr(&s, "doat_deg", &mut e.tool.doat_deg)?;
        let s = d.section("registration", &["xyz_mm", "oat_deg"])?;
        arr(&s, "xyz_mm", &mut e.registration.xyz_mm)?;
        arr(&s, "oat_deg", &mut e.registration.oat_deg)?;
        let s = d.section(
            "dh",
            &["dtheta_deg", "d_mm", "a_mm", "alpha_deg", "beta2_deg"],
        )?;
        arr(&s, "dtheta_deg", &mut e.dh.dtheta_deg)?;
        arr(&s, "d_mm", &mut e.dh.d_mm)?;
        arr(&s, "a_mm", &mut e.dh.a_mm)?;
        arr(&s, "alpha_deg", &mut e.dh.alpha_deg)?;
        if let Some(b) = d.number(&s, "beta2_deg")? {
            e.dh.beta2_deg = b;
        }
        if e.dh.d_mm[1] != 0.0 {
            return Err(d
                .invalid(
                    &s,
                    "d_mm",
                    "d_mm[1] must be 0: joint 2 has Hayati's beta2 in place of d2 (axes 2 and \
                     3 are parallel); give dh.beta2_deg or dh.d_mm[2]",
                    Some(e.dh.d_mm[1]),
                )
                .into());
        }
        Ok(e)
    }

    /// Reads an errors file.
    pub fn load(path: &std::path::Path) -> Result<Errors, CalibError> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| CalibError::Io {
            file: name.clone(),
            source,
        })?;
        Errors::parse(&text, &name)
    }

    /// The perturbed robot: the complete model around `nominal` plus these errors, the
    /// registration set, full poses when `full_pose`.
    pub fn truth(&self, nominal: &Nominal, full_pose: bool) -> Model {
        let mut n = *nominal;
        for i in 0..7 {
            n.l[i] += self.arm.dl_mm[i];
        }
        for i in 0..6 {
            n.z_deg[i] += self.zero.offset_deg[i];
        }
        for i in 0..4 {
            n.f[i] += self.coupling.df[i];
        }
        for i in 0..3 {
            n.tool_xyz[i] += self.tool.dxyz_mm[i];
        }
        n.tool_r *= rot_oat_deg(self.tool.doat_deg);
        let mut opts = ModelOpts::new(ModelKind::Complete);
        opts.full_pose = full_pose;
        let mut m = Model::new(opts, &n);
        let d = &self.dh;
        for i in 0..6 {
            let j = i + 1;
            m.set(&format!("dtheta{j}"), d.dtheta_deg[i]);
            if i != 1 {
                let k = format!("d{j}");
                m.set(&k, m.get(&k) + d.d_mm[i]);
            }
            let k = format!("a{j}");
            m.set(&k, m.get(&k) + d.a_mm[i]);
            let k = format!("alpha{j}");
            m.set(&k, m.get(&k) + d.alpha_deg[i]);
        }
        m.set("beta2", d.beta2_deg);
        m.reg0 = registration(self.registration.xyz_mm, self.registration.oat_deg);
        m
    }
}

/// A frame from x, y, z (mm) and O, A, T (deg).
pub fn registration(xyz: [f64; 3], oat_deg: [f64; 3]) -> Pose {
    Pose {
        r: rot_oat_deg(oat_deg),
        p: Vector3::new(xyz[0], xyz[1], xyz[2]),
    }
}

/// Measurements of `model` at `rows` with Gaussian noise: `noise_mm` per coordinate (mm),
/// and with full poses `noise_deg` per axis of a small rotation (deg). Deterministic in
/// `seed` (ChaCha8).
pub fn measure_rows(
    model: &Model,
    rows: &[PoseRow],
    noise_mm: f64,
    noise_deg: f64,
    seed: u64,
) -> Vec<Measurement> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let np = Normal::new(0.0, noise_mm.max(0.0)).expect("finite noise");
    let nr = Normal::new(0.0, noise_deg.max(0.0).to_radians()).expect("finite noise");
    rows.iter()
        .enumerate()
        .map(|(i, row)| {
            let t = model.predict(&row.mk);
            let e = Vector3::new(
                np.sample(&mut rng),
                np.sample(&mut rng),
                np.sample(&mut rng),
            );
            let r = model.opts.full_pose.then(|| {
                let (a, b, c) = (
                    nr.sample(&mut rng),
                    nr.sample(&mut rng),
                    nr.sample(&mut rng),
                );
                rot(Axis::Z, a) * rot(Axis::Y, b) * rot(Axis::X, c) * t.r
            });
            Measurement {
                id: row.id.clone(),
                line: i + 2,
                mk: row.mk,
                p: t.p + e,
                r,
            }
        })
        .collect()
}

/// As [`measure_rows`] for bare axes, ids `p1`, `p2`, ….
pub fn measure(
    model: &Model,
    poses: &[[f64; 6]],
    noise_mm: f64,
    noise_deg: f64,
    seed: u64,
) -> Vec<Measurement> {
    let rows: Vec<PoseRow> = poses
        .iter()
        .enumerate()
        .map(|(i, mk)| PoseRow {
            id: format!("p{}", i + 1),
            mk: *mk,
        })
        .collect();
    measure_rows(model, &rows, noise_mm, noise_deg, seed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_file_parses_and_rejects() {
        let e = Errors::parse(
            "[arm]\ndl_mm = [0, 0.8, 0, 0, 0, 0, 0]\n[dh]\nbeta2_deg = 0.01\n",
            "e.toml",
        )
        .unwrap();
        assert_eq!(e.arm.dl_mm[1], 0.8);
        assert_eq!(e.dh.beta2_deg, 0.01);
        let msg = |t: &str| Errors::parse(t, "e.toml").unwrap_err().to_string();
        assert_eq!(
            msg("[arm]\ndl = 1\n"),
            "e.toml:2:1: arm.dl: unknown key (allowed: dl_mm)"
        );
        assert_eq!(
            msg("[dh]\nd_mm = [0, 1, 0, 0, 0, 0]\n"),
            "e.toml:2:8: dh.d_mm: d_mm[1] must be 0: joint 2 has Hayati's beta2 in place of d2 \
             (axes 2 and 3 are parallel); give dh.beta2_deg or dh.d_mm[2], got 1"
        );
        assert_eq!(
            msg("# comment\n[arm]\ndl_mm = [0, 1, 0]\n"),
            "e.toml:3:9: arm.dl_mm: must be an array of 7 numbers, got an array of 3 elements"
        );
        assert_eq!(
            msg("[tool]\ndxyz_mm = [0, \"1\", 0]\n"),
            "e.toml:2:15: tool.dxyz_mm[1]: must be a number, got string \"1\""
        );
        assert_eq!(
            msg("[tools]\n"),
            "e.toml:1:2: tools: unknown section (allowed: arm, zero, coupling, tool, \
             registration, dh)"
        );
        assert_eq!(
            msg("[zero]\noffset_deg = [0, 0, inf, 0, 0, 0]\n"),
            "e.toml:2:21: zero.offset_deg[2] (A3): must be a finite number, got inf"
        );
    }

    #[test]
    fn zero_errors_measure_the_nominal_robot() {
        let nominal = Nominal::from_md(&rho3_md::piap120());
        let truth = Errors::default().truth(&nominal, true);
        let t35 = Model::new(
            {
                let mut o = ModelOpts::new(ModelKind::T35);
                o.full_pose = true;
                o
            },
            &nominal,
        );
        let poses = crate::fit::reference_poses();
        let m = measure(&truth, &poses[..20], 0.0, 0.0, 7);
        for (x, mk) in m.iter().zip(&poses) {
            let p = t35.predict(mk);
            assert!((x.p - p.p).norm() < 1e-9 && (x.r.unwrap() - p.r).norm() < 1e-12);
        }
        let noisy = measure(&truth, &poses[..2000.min(poses.len())], 0.015, 0.0, 7);
        let var: f64 = noisy
            .iter()
            .zip(&poses)
            .map(|(x, mk)| (x.p - t35.predict(mk).p).norm_squared())
            .sum::<f64>()
            / (3.0 * noisy.len() as f64);
        assert!(
            (var.sqrt() - 0.015).abs() < 0.0015,
            "noise sigma {}",
            var.sqrt()
        );
    }
}
