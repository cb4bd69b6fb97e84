//! Compensation ("filtering" a program, as RoboDK calls it): every Cartesian target is
//! replaced by the target the T35 machine data must be given so that the robot, as the
//! complete model describes it, reaches the original pose.
//!
//! The frames: the controller runs the calibrated T35 machine data `CAL`; its TCP pose of axes
//! `q` in the world frame is `VTRAN_CAL(q) = B·T(q)` (`B` the `[base]` of `CAL`). The
//! calibration registered `CAL`'s robot foot in the measuring device's frame as `REG_t`, and the
//! complete model as `REG_c·C(q)`. So the pose the robot really reaches, in the world frame the
//! controller uses, is `W(q) = B·REG_t⁻¹·REG_c·C(q)·Δ`, `Δ = TOOL_t⁻¹·TOOL_CAL` a change of tool
//! since the calibration (the identity when `CAL`'s `[tool]` is the calibrated one).
//!
//! A target `X` is compensated by the fixed-point iteration `X'₀ = X`, `q_k = RTRAN_CAL(X'_k)`
//! (from the target's own old axes, as the controller will solve it), `E_k = W(q_k) ⊖ X`,
//! `X'_{k+1} = X'_k ⊖ E_k` (the position error subtracted, the orientation error turned back),
//! until `W(q_k)` is within [`TOL_MM`] and [`TOL_RAD`] of `X`. A complete model fitted to
//! positions only (a reflector) has measured no orientation: then only the position is
//! corrected and the target keeps its O, A, T ([`Compensator::orientation`]). The models differ by a few mm and
//! mrad, so the iteration contracts by about that ratio per step: 3 or 4 steps;
//! [`MAX_ITERATIONS`] bounds it. A target that RTRAN cannot solve, or that does not converge,
//! is refused with its id.

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use rho3_md::MachineData;
use rho3_t35::{REALFELD, T35};

use crate::chain::{rot_oat_deg, rot_residual, Pose};
use crate::complete::CompleteFile;
use crate::error::CalibError;
use crate::model::{Model, Nominal};

/// The position a compensated target must reach (mm): 1 µm.
pub const TOL_MM: f64 = 1e-3;
/// The orientation a compensated target must reach (rad): 1 µrad, 1 µm at 1 m.
pub const TOL_RAD: f64 = 1e-6;
/// Iterations of the compensation at most.
pub const MAX_ITERATIONS: usize = 20;
/// The machine data must equal the `[t35]` record of the complete-model file to this
/// (mm, deg, 1): the file's values are written to 1e-6 mm and 1e-7 deg.
pub const MD_MATCH_TOL: f64 = 1e-9;
/// The slot the calibrated machine data is installed in.
const KIN: i8 = 1;

/// A compensated target.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Compensated {
    /// The target to give the controller: X, Y, Z (mm), O, A, T (deg).
    pub rk: [f64; 6],
    /// The axes RTRAN gives for it (deg).
    pub mk: [f64; 6],
    /// Iterations (RTRAN calls).
    pub iterations: usize,
    /// Position error of the uncompensated target against the complete model (mm).
    pub before_mm: f64,
    /// Its orientation error (deg).
    pub before_deg: f64,
    /// Position error of the compensated target against the complete model (mm).
    pub after_mm: f64,
    /// Its orientation error (deg).
    pub after_deg: f64,
}

/// The calibrated controller and the complete model, ready to compensate targets.
pub struct Compensator {
    t35: T35,
    real: Model,
    delta: Pose,
    eps_ca: f64,
    orientation: bool,
}

/// A frame of x, y, z (mm) and O, A, T (deg).
fn frame(xyz: [f64; 3], oat: [f64; 3]) -> Pose {
    Pose {
        r: rot_oat_deg(oat),
        p: Vector3::new(xyz[0], xyz[1], xyz[2]),
    }
}

/// O, A, T (deg) of `r`, unwrapped near `near` (deg).
fn oat_near(r: &Matrix3<f64>, near: [f64; 3], eps_ca: f64) -> Option<[f64; 3]> {
    let m = [
        [r[(0, 0)], r[(0, 1)], r[(0, 2)]],
        [r[(1, 0)], r[(1, 1)], r[(1, 2)]],
        [r[(2, 0)], r[(2, 1)], r[(2, 2)]],
    ];
    let old = near.map(|x| x.to_radians());
    rho3_t35::frame::oat_from_rot(&m, old, eps_ca).map(|o| o.oat.map(f64::to_degrees))
}

/// The angle of the rotation between `a` and `b` (rad).
fn angle(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    let c = ((a * b.transpose()).trace() - 1.0) / 2.0;
    let s = rot_residual(a, b).norm();
    s.atan2(c.clamp(-1.0, 1.0))
}

impl Compensator {
    /// The compensator of the calibrated machine data `cal` (named `cal_name`) with the
    /// complete model `complete` (named `complete_name`). Refuses machine data whose arm,
    /// zero offsets or coupling are not those the complete model was written with; a
    /// different `[tool]` is taken as a tool change after the calibration.
    pub fn new(
        cal: &MachineData,
        cal_name: &str,
        complete: &CompleteFile,
        complete_name: &str,
    ) -> Result<Compensator, CalibError> {
        let n = Nominal::from_md(cal);
        let rec = &complete.t35.update;
        let f = rec.f.unwrap_or(complete.model.nominal.f);
        let pairs = (0..7)
            .map(|i| (format!("arm.l{}", i + 1), n.l[i], rec.l[i]))
            .chain((0..6).map(|i| (format!("zero.offset_deg[{i}]"), n.z_deg[i], rec.z_deg[i])))
            .chain((0..4).map(|i| (format!("coupling.f{}", i + 1), n.f[i], f[i])));
        for (key, md, c) in pairs {
            if (md - c).abs() > MD_MATCH_TOL {
                return Err(CalibError::MdMismatch {
                    md: cal_name.to_string(),
                    complete: complete_name.to_string(),
                    written: complete.t35.file.clone(),
                    key,
                    md_value: md,
                    complete_value: c,
                });
            }
        }
        let mut t35 = T35::default();
        cal.install(&mut t35, KIN)?;
        let base = frame(cal.base.xyz_mm, cal.base.oat_deg);
        let mut real = complete.model.clone();
        real.reg0 = base
            .mul(&complete.t35.registration.inverse())
            .mul(&complete.model.registration());
        for v in &mut real.values[crate::model::REG..crate::model::REG + 6] {
            *v = 0.0;
        }
        let tool_rec = frame(
            rec.tool_xyz,
            rec.tool_oat
                .unwrap_or_else(|| crate::chain::oat_deg_of(&complete.model.nominal.tool_r)),
        );
        let tool_cal = frame(cal.tool.xyz_mm, cal.tool_oat_deg());
        Ok(Compensator {
            t35,
            real,
            delta: tool_rec.inverse().mul(&tool_cal),
            eps_ca: cal.limits().eps_ca,
            orientation: complete.model.opts.full_pose,
        })
    }

    /// The pose the robot reaches at axes `mk` (deg) according to the complete model, in the
    /// controller's world frame.
    pub fn reached(&self, mk: &[f64; 6]) -> Pose {
        self.real.predict(mk).mul(&self.delta)
    }

    /// The controller's TCP pose at `mk`: VTRANP35 of the calibrated machine data.
    pub fn vtran(&mut self, mk: &[f64; 6], old_oat: [f64; 3]) -> Result<[f64; 6], CalibError> {
        let mut a: REALFELD = [0.0; 20];
        a[..6].copy_from_slice(mk);
        let mut rk: REALFELD = [0.0; 20];
        rk[3..6].copy_from_slice(&old_oat);
        self.t35
            .vtranp35(&a, &mut rk, KIN)
            .map_err(|e| CalibError::Trans(format!("VTRANP35: {e}")))?;
        Ok(core::array::from_fn(|i| rk[i]))
    }

    /// The controller's axes for `rk` from the old axes `old`: RTRANP35 of the calibrated
    /// machine data.
    pub fn rtran(&mut self, rk: &[f64; 6], old: &[f64; 6]) -> Result<[f64; 6], String> {
        let mut a: REALFELD = [0.0; 20];
        a[..6].copy_from_slice(rk);
        let mut mk: REALFELD = [0.0; 20];
        mk[..6].copy_from_slice(old);
        self.t35
            .rtranp35(&a, &mut mk, KIN)
            .map_err(|e| format!("RTRANP35 cannot solve it: {e}"))?;
        Ok(core::array::from_fn(|i| mk[i]))
    }

    /// Position (mm) and orientation (deg) error of the robot at `mk` against `target`.
    pub fn error(&self, mk: &[f64; 6], target: &[f64; 6]) -> (f64, f64) {
        let x = frame(
            [target[0], target[1], target[2]],
            [target[3], target[4], target[5]],
        );
        let w = self.reached(mk);
        ((w.p - x.p).norm(), angle(&w.r, &x.r).to_degrees())
    }

    /// Compensates `target` (X, Y, Z mm, O, A, T deg), RTRAN from the old axes `old` (deg).
    /// The error is the reason, for the caller to name the target.
    pub fn compensate(&mut self, target: &[f64; 6], old: &[f64; 6]) -> Result<Compensated, String> {
        let x = frame(
            [target[0], target[1], target[2]],
            [target[3], target[4], target[5]],
        );
        let mut xc = x;
        let mut rk = *target;
        let mut before = (0.0, 0.0);
        for it in 1..=MAX_ITERATIONS {
            let q = self.rtran(&rk, old)?;
            let w = self.reached(&q);
            let dp = w.p - x.p;
            let ang = angle(&w.r, &x.r);
            if it == 1 {
                before = (dp.norm(), ang.to_degrees());
            }
            if dp.norm() < TOL_MM && (ang < TOL_RAD || !self.orientation) {
                return Ok(Compensated {
                    rk,
                    mk: q,
                    iterations: it,
                    before_mm: before.0,
                    before_deg: before.1,
                    after_mm: dp.norm(),
                    after_deg: ang.to_degrees(),
                });
            }
            if !(dp.norm().is_finite() && ang.is_finite()) {
                break;
            }
            // The error rotation w·xᵀ turned back on the target (full-pose models only).
            let e = if self.orientation {
                w.r * x.r.transpose()
            } else {
                Matrix3::identity()
            };
            xc = Pose {
                r: e.transpose() * xc.r,
                p: xc.p - dp,
            };
            let oat = oat_near(&xc.r, [rk[3], rk[4], rk[5]], self.eps_ca)
                .ok_or_else(|| "its orientation has no O, A, T".to_string())?;
            rk = [xc.p.x, xc.p.y, xc.p.z, oat[0], oat[1], oat[2]];
        }
        Err(format!(
            "the compensation does not converge to {} µm in {MAX_ITERATIONS} iterations",
            TOL_MM * 1000.0
        ))
    }
}

/// The orientation halfway between `a` and `b` (deg, O, A, T), unwrapped near `a`: the
/// orientation a CIRC's via point is compensated with (the via point has no orientation of
/// its own; the path turns from the start to the end orientation).
pub fn halfway_oat(a: [f64; 3], b: [f64; 3], eps_ca: f64) -> [f64; 3] {
    let qa =
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(rot_oat_deg(a)));
    let qb =
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(rot_oat_deg(b)));
    let m = qa.slerp(&qb, 0.5).to_rotation_matrix().into_inner();
    oat_near(&m, a, eps_ca).unwrap_or(a)
}

impl Compensator {
    /// `true` when orientations are compensated too: the complete model was fitted to full
    /// poses. A model fitted to positions has seen no orientation (and with a reflector near
    /// axis 6 cannot tell the direction of axis 6), so its targets keep their O, A, T and only
    /// the position is corrected.
    pub fn orientation(&self) -> bool {
        self.orientation
    }

    /// The singular threshold of O, A, T of the machine data.
    pub fn eps_ca(&self) -> f64 {
        self.eps_ca
    }
}
