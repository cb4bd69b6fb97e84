//! Estimation: the registration start from an SVD best fit of nominal against measured
//! points, the identifiability test at the start, then Levenberg–Marquardt (the
//! `levenberg-marquardt` crate, a MINPACK port) on the residuals in scaled parameters, and the
//! statistics of the result.

use std::cell::{Cell, RefCell};

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::{DMatrix, DVector, Dyn, Matrix3, Owned, Vector3};

use crate::chain::Pose;
use crate::error::CalibError;
use crate::ident::{self, Identifiability};
use crate::meas::Measurement;
use crate::model::{Group, Model, Unit};

/// Largest RMS position error (mm) of the nominal robot after the best-fit registration that
/// a calibration accepts: an uncalibrated arm is off by a few mm, so more means wrong units,
/// a wrong axis order or the wrong machine data.
pub const NO_FIT_RMS_MM: f64 = 50.0;

/// Poses of the reference set that tells which parameters a good pose set identifies.
const REFERENCE_POSES: usize = 200;

/// Strongest correlations reported.
pub const CORRELATIONS_REPORTED: usize = 6;

/// RMS, maximum and the per-pose values of position errors (mm).
#[derive(Clone, Debug, PartialEq)]
pub struct Stats {
    /// Root mean square (mm).
    pub rms: f64,
    /// Maximum (mm).
    pub max: f64,
    /// Per pose (mm), in file order.
    pub errors: Vec<f64>,
}

impl Stats {
    /// Of per-pose errors.
    pub fn of(errors: Vec<f64>) -> Stats {
        let n = errors.len().max(1) as f64;
        Stats {
            rms: (errors.iter().map(|e| e * e).sum::<f64>() / n).sqrt(),
            max: errors.iter().cloned().fold(0.0, f64::max),
            errors,
        }
    }

    /// The position errors of `model` on `meas`.
    pub fn model(model: &Model, meas: &[Measurement]) -> Stats {
        Stats::of(model.position_errors(meas))
    }
}

/// One parameter's result.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    /// Name.
    pub name: String,
    /// Unit.
    pub unit: Unit,
    /// Group.
    pub group: Group,
    /// Nominal value.
    pub nominal: f64,
    /// Estimated value (the nominal one when fixed).
    pub value: f64,
    /// Standard deviation (free parameters).
    pub std: Option<f64>,
    /// Why it was fixed.
    pub fixed: Option<String>,
}

/// The result of a calibration.
#[derive(Clone, Debug)]
pub struct FitResult {
    /// The calibrated model (registration folded into `reg0`).
    pub model: Model,
    /// The nominal model with the start registration (the "before").
    pub start: Model,
    /// Identifiability at the start.
    pub ident: Identifiability,
    /// Every parameter.
    pub estimates: Vec<Estimate>,
    /// Position errors on the fit set before (nominal, start registration).
    pub before: Stats,
    /// Position errors on the fit set after.
    pub after: Stats,
    /// Sum of squared residuals (mm²).
    pub sse: f64,
    /// Degrees of freedom, residuals − free parameters.
    pub dof: usize,
    /// σ = sqrt(SSE / dof) (mm).
    pub sigma: f64,
    /// The strongest correlations between free parameters, |ρ| descending.
    pub correlations: Vec<(String, String, f64)>,
    /// Condition number of the scaled free Jacobian at the solution.
    pub cond: f64,
    /// LM iterations (Jacobian evaluations).
    pub iterations: usize,
    /// Residual evaluations.
    pub evaluations: usize,
    /// How LM stopped.
    pub termination: String,
}

/// The rigid frame `(R, t)` minimising `Σ |R·a + t − b|²` (Kabsch, by SVD), the RMS left, and
/// the similarity scale `|b − b̄| / |a − ā|` (1 for consistent units).
pub fn best_fit(a: &[Vector3<f64>], b: &[Vector3<f64>]) -> (Pose, f64, f64) {
    let n = a.len() as f64;
    let ca = a.iter().sum::<Vector3<f64>>() / n;
    let cb = b.iter().sum::<Vector3<f64>>() / n;
    let mut h = Matrix3::zeros();
    let (mut sa, mut sb) = (0.0, 0.0);
    for (p, q) in a.iter().zip(b) {
        h += (p - ca) * (q - cb).transpose();
        sa += (p - ca).norm_squared();
        sb += (q - cb).norm_squared();
    }
    let svd = h.svd(true, true);
    let (u, vt) = (svd.u.unwrap(), svd.v_t.unwrap());
    let mut d = Matrix3::identity();
    if (vt.transpose() * u.transpose()).determinant() < 0.0 {
        d[(2, 2)] = -1.0;
    }
    let r = vt.transpose() * d * u.transpose();
    let t = cb - r * ca;
    let pose = Pose { r, p: t };
    let sse: f64 = a
        .iter()
        .zip(b)
        .map(|(p, q)| (pose.apply(p) - q).norm_squared())
        .sum();
    let scale = if sa > 0.0 { (sb / sa).sqrt() } else { 1.0 };
    (pose, (sse / n).sqrt(), scale)
}

/// `model` with its registration start set by the best fit of its points to the measured
/// ones; fails with [`CalibError::NoFit`] when even that leaves more than [`NO_FIT_RMS_MM`].
pub fn start(model: &Model, meas: &[Measurement]) -> Result<Model, CalibError> {
    let mut m = model.clone();
    m.reg0 = Pose::identity();
    for v in &mut m.values[crate::model::REG..crate::model::REG + 6] {
        *v = 0.0;
    }
    let a: Vec<Vector3<f64>> = meas.iter().map(|x| m.predict(&x.mk).p).collect();
    let b: Vec<Vector3<f64>> = meas.iter().map(|x| x.p).collect();
    let (reg, rms, scale) = best_fit(&a, &b);
    if rms.is_nan() || rms > NO_FIT_RMS_MM {
        return Err(CalibError::NoFit {
            rms_mm: rms,
            scale,
            limit_mm: NO_FIT_RMS_MM,
        });
    }
    m.reg0 = reg;
    Ok(m)
}

/// Poses spread over the whole joint space, deterministic: the reference for which
/// parameters a good pose set identifies.
pub fn reference_poses() -> Vec<[f64; 6]> {
    let mut s: u64 = 0x7435_ca1b;
    let mut u = move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let range = [170.0, 70.0, 90.0, 180.0, 110.0, 180.0];
    (0..REFERENCE_POSES)
        .map(|_| core::array::from_fn(|i| (2.0 * u() - 1.0) * range[i]))
        .collect()
}

/// The identifiability of `model` on the reference poses (what a good pose set identifies).
pub fn structural(model: &Model) -> Identifiability {
    ident::analyse(model, &reference_jacobian(model))
}

/// The Jacobian of `model` (all parameters) on the reference poses, full poses as the model's
/// options say.
pub fn reference_jacobian(model: &Model) -> DMatrix<f64> {
    let meas = crate::sim::measure(model, &reference_poses(), 0.0, 0.0, 0);
    let (_, j) = model.residuals(&meas, true);
    j.expect("jacobian")
}

struct Problem<'a> {
    model: RefCell<Model>,
    meas: &'a [Measurement],
    free: Vec<usize>,
    p0: Vec<f64>,
    s: Vec<f64>,
    x: DVector<f64>,
    evals: Cell<usize>,
    jacs: Cell<usize>,
    progress: RefCell<&'a mut dyn FnMut(usize, f64)>,
}

impl Problem<'_> {
    fn apply(&self, x: &DVector<f64>) {
        let mut m = self.model.borrow_mut();
        for (i, &k) in self.free.iter().enumerate() {
            m.values[k] = self.p0[i] + x[i] / self.s[i];
        }
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        self.x = x.clone();
        self.apply(x);
    }

    fn params(&self) -> DVector<f64> {
        self.x.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        self.evals.set(self.evals.get() + 1);
        let (r, _) = self.model.borrow().residuals(self.meas, false);
        r.iter().all(|x| x.is_finite()).then_some(r)
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        let (r, j) = self.model.borrow().residuals(self.meas, true);
        let j = j?;
        let n = self.jacs.get() + 1;
        self.jacs.set(n);
        let rms = (r.norm_squared() / r.len() as f64).sqrt();
        (self.progress.borrow_mut())(n, rms);
        let out = DMatrix::from_fn(j.nrows(), self.free.len(), |r, c| {
            j[(r, self.free[c])] / self.s[c]
        });
        out.iter().all(|x| x.is_finite()).then_some(out)
    }
}

/// Calibrates `model` (its values are the nominal start) on `meas`. `progress` is called
/// once per LM iteration with the iteration and the RMS residual (mm).
pub fn calibrate(
    model: &Model,
    meas: &[Measurement],
    progress: &mut dyn FnMut(usize, f64),
) -> Result<FitResult, CalibError> {
    if model.opts.full_pose {
        if let Some(m) = meas.iter().find(|m| m.r.is_none()) {
            return Err(CalibError::Mixed(format!(
                "full-pose calibration needs o,a,t for every pose; `{}` (line {}) has none",
                m.id, m.line
            )));
        }
    }
    let rows = model.opts.rows();
    let reference = structural(model);
    let needed_rows = reference.free.len() + 1;
    if meas.len() * rows < needed_rows {
        return Err(CalibError::TooFewPoses {
            poses: meas.len(),
            rows,
            free: reference.free.len(),
            needed: needed_rows.div_ceil(rows),
        });
    }
    let start = start(model, meas)?;
    let before = Stats::model(&start, meas);
    let (_, j0) = start.residuals(meas, true);
    let id = ident::analyse(&start, &j0.expect("jacobian"));
    let missing: Vec<String> = reference
        .free
        .iter()
        .filter(|k| !id.free.contains(k))
        .map(|&k| start.params[k].name.clone())
        .collect();
    if !missing.is_empty() {
        return Err(CalibError::PoorPoses { params: missing });
    }
    let free = id.free.clone();
    let s: Vec<f64> = free.iter().map(|&k| id.col_norm[k]).collect();
    let p0: Vec<f64> = free.iter().map(|&k| start.values[k]).collect();
    let problem = Problem {
        model: RefCell::new(start.clone()),
        meas,
        free: free.clone(),
        p0,
        s: s.clone(),
        x: DVector::zeros(free.len()),
        evals: Cell::new(0),
        jacs: Cell::new(0),
        progress: RefCell::new(progress),
    };
    let (problem, report) = LevenbergMarquardt::new().minimize(problem);
    let (iterations, evaluations) = (problem.jacs.get(), problem.evals.get());
    let mut m = problem.model.into_inner();
    let (r, j) = m.residuals(meas, true);
    let j = j.expect("jacobian");
    let sse = r.norm_squared();
    let dof = r.len() - free.len();
    let sigma = (sse / dof as f64).sqrt();
    let jx = DMatrix::from_fn(j.nrows(), free.len(), |r, c| j[(r, free[c])] / s[c]);
    let (cond, _) = ident::condition(&jx);
    let cov_x = (jx.transpose() * &jx)
        .pseudo_inverse(1e-14)
        .unwrap_or_else(|_| DMatrix::zeros(free.len(), free.len()))
        * (sigma * sigma);
    let std: Vec<f64> = (0..free.len())
        .map(|i| cov_x[(i, i)].max(0.0).sqrt() / s[i])
        .collect();
    let mut corr = Vec::new();
    for a in 0..free.len() {
        for b in a + 1..free.len() {
            let d = (cov_x[(a, a)] * cov_x[(b, b)]).sqrt();
            if d > 0.0 {
                corr.push((a, b, cov_x[(a, b)] / d));
            }
        }
    }
    corr.sort_by(|x, y| y.2.abs().total_cmp(&x.2.abs()));
    let correlations = corr
        .iter()
        .take(CORRELATIONS_REPORTED)
        .map(|&(a, b, c)| {
            (
                m.params[free[a]].name.clone(),
                m.params[free[b]].name.clone(),
                c,
            )
        })
        .collect();
    let estimates = (0..m.len())
        .map(|k| Estimate {
            name: m.params[k].name.clone(),
            unit: m.params[k].unit,
            group: m.params[k].group,
            nominal: start.values[k],
            value: m.values[k],
            std: free.iter().position(|&f| f == k).map(|i| std[i]),
            fixed: id
                .fixed
                .iter()
                .find(|f| f.index == k)
                .map(|f| f.reason.clone()),
        })
        .collect();
    m.rebase();
    let after = Stats::model(&m, meas);
    Ok(FitResult {
        model: m,
        start,
        ident: id,
        estimates,
        before,
        after,
        sse,
        dof,
        sigma,
        correlations,
        cond,
        iterations,
        evaluations,
        termination: format!("{:?}", report.termination),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::{rot, Axis};

    #[test]
    fn best_fit_recovers_a_frame_and_reports_the_scale() {
        let r = rot(Axis::Z, 0.7) * rot(Axis::Y, -0.3) * rot(Axis::X, 2.0);
        let t = Vector3::new(1000.0, -2000.0, 300.0);
        let a: Vec<Vector3<f64>> = (0..20)
            .map(|i| {
                let f = i as f64;
                Vector3::new(f * 37.0 % 900.0, f * 53.0 % 700.0 - 300.0, f * 11.0 % 500.0)
            })
            .collect();
        let b: Vec<Vector3<f64>> = a.iter().map(|p| r * p + t).collect();
        let (pose, rms, scale) = best_fit(&a, &b);
        assert!((pose.r - r).norm() < 1e-12 && (pose.p - t).norm() < 1e-9 && rms < 1e-9);
        assert!((scale - 1.0).abs() < 1e-12);
        let metres: Vec<Vector3<f64>> = b.iter().map(|p| p / 1000.0).collect();
        assert!((best_fit(&a, &metres).2 - 1e-3).abs() < 1e-12);
    }
}
