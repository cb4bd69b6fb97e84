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

/// Most rounds of the alternation of [`start`] (rigid fit, then the reflector by linear least
/// squares). Each round costs two passes over the poses; the rounds shrink the change of the
/// reflector by a constant factor (block coordinate descent on a least-squares problem), and
/// poses spread over the joint space make that factor small: 5 to 30 rounds are typical.
pub const START_ROUNDS_MAX: usize = 500;

/// The alternation of [`start`] stops when the reflector moves less than this in a round (mm).
pub const START_TOOL_TOL_MM: f64 = 1e-9;

/// What [`start_frames`] found.
#[derive(Clone, Debug, PartialEq)]
pub struct StartFit {
    /// The registration (robot foot in the device frame).
    pub reg: Pose,
    /// The reflector in the flange frame (mm).
    pub tool_xyz: Vector3<f64>,
    /// The tool orientation in the flange frame (full poses; else the model's).
    pub tool_r: Matrix3<f64>,
    /// RMS position error left (mm).
    pub rms: f64,
    /// Best-fit similarity scale of measured against modelled points (1 for consistent
    /// units).
    pub scale: f64,
    /// Rounds of the alternation.
    pub rounds: usize,
}

/// The registration and the reflector of `model` (at its robot values) that fit `meas` best,
/// together: rounds of the rigid fit of the modelled points to the measured ones ([`best_fit`])
/// and of the reflector position that fits best through that registration (linear least
/// squares, closed form: the mean of `(R·F_i.r)ᵀ·(m_i − R·F_i.p − t)` over the poses, as the
/// flange rotations are orthogonal), from the model's tool, until the reflector moves less
/// than [`START_TOOL_TOL_MM`] ([`START_ROUNDS_MAX`] rounds at most). With full poses the tool
/// orientation is fitted too (the rotation nearest to the mean of `(R·F_i.r)ᵀ·M_i`).
pub fn start_frames(model: &Model, meas: &[Measurement]) -> StartFit {
    let mut flange = model.clone();
    flange.reg0 = Pose::identity();
    for v in &mut flange.values[crate::model::REG..crate::model::REG + 6] {
        *v = 0.0;
    }
    for v in &mut flange.values[crate::model::TOOL..crate::model::TOOL + 3] {
        *v = 0.0;
    }
    let tool_r = model.tool_r();
    let frames: Vec<Pose> = meas
        .iter()
        .map(|x| {
            let e = flange.predict(&x.mk);
            Pose {
                r: e.r * tool_r.transpose(),
                p: e.p,
            }
        })
        .collect();
    let b: Vec<Vector3<f64>> = meas.iter().map(|x| x.p).collect();
    let v = &model.values;
    let t0 = crate::model::TOOL;
    let mut tool = Vector3::new(v[t0], v[t0 + 1], v[t0 + 2]);
    let n = meas.len().max(1) as f64;
    let mut rounds = 0;
    let (reg, rms, scale) = loop {
        rounds += 1;
        let a: Vec<Vector3<f64>> = frames.iter().map(|f| f.apply(&tool)).collect();
        let (reg, rms, scale) = best_fit(&a, &b);
        let rt = reg.r.transpose();
        let next = frames
            .iter()
            .zip(&b)
            .map(|(f, m)| f.r.transpose() * (rt * (m - reg.p) - f.p))
            .sum::<Vector3<f64>>()
            / n;
        let moved = (next - tool).norm();
        if !next.iter().all(|x| x.is_finite()) {
            break (reg, rms, scale);
        }
        tool = next;
        if moved < START_TOOL_TOL_MM || rounds >= START_ROUNDS_MAX {
            let a: Vec<Vector3<f64>> = frames.iter().map(|f| f.apply(&tool)).collect();
            break best_fit(&a, &b);
        }
    };
    let tool_r = if model.opts.full_pose && meas.iter().all(|m| m.r.is_some()) {
        let sum: Matrix3<f64> = frames
            .iter()
            .zip(meas)
            .map(|(f, m)| (reg.r * f.r).transpose() * m.r.unwrap_or_else(Matrix3::identity))
            .sum();
        nearest_rotation(&sum).unwrap_or(tool_r)
    } else {
        tool_r
    };
    StartFit {
        reg,
        tool_xyz: tool,
        tool_r,
        rms,
        scale,
        rounds,
    }
}

/// The rotation nearest to `m` (Frobenius norm), by SVD; `None` for a degenerate `m`.
fn nearest_rotation(m: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    let svd = m.svd(true, true);
    let (u, vt) = (svd.u?, svd.v_t?);
    let mut d = Matrix3::identity();
    if (u * vt).determinant() < 0.0 {
        d[(2, 2)] = -1.0;
    }
    let r = u * d * vt;
    r.iter().all(|x| x.is_finite()).then_some(r)
}

/// `model` with its registration start and its reflector (and with full poses the tool
/// orientation) set by [`start_frames`]; fails with [`CalibError::NoFit`] when even that
/// leaves more than [`NO_FIT_RMS_MM`]. The reflector need not be in the machine data's
/// `[tool]`: the start finds it wherever it is.
pub fn start(model: &Model, meas: &[Measurement]) -> Result<Model, CalibError> {
    let f = start_frames(model, meas);
    if f.rms.is_nan() || f.rms > NO_FIT_RMS_MM {
        return Err(CalibError::NoFit {
            rms_mm: f.rms,
            scale: f.scale,
            limit_mm: NO_FIT_RMS_MM,
        });
    }
    let mut m = model.clone();
    for v in &mut m.values[crate::model::REG..crate::model::REG + 6] {
        *v = 0.0;
    }
    m.reg0 = f.reg;
    for i in 0..3 {
        m.values[crate::model::TOOL + i] = f.tool_xyz[i];
    }
    if m.opts.full_pose {
        for v in &mut m.values[crate::model::TOOL + 3..crate::model::TOOL + 6] {
            *v = 0.0;
        }
        m.tool_r0 = f.tool_r;
    }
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

/// Calibrates `model` (its values are the nominal start) on `meas`, Levenberg–Marquardt from
/// the [`start`] (registration and reflector fitted to the nominal arm). `progress` is called
/// once per LM iteration with the iteration and the RMS residual (mm).
pub fn calibrate(
    model: &Model,
    meas: &[Measurement],
    progress: &mut dyn FnMut(usize, f64),
) -> Result<FitResult, CalibError> {
    calibrate_from(model, None, meas, progress)
}

/// As [`calibrate`], Levenberg–Marquardt started from `init` when given (a model of the same
/// parameters, e.g. the complete model staged from the T35 solution,
/// [`Model::complete_from_t35`]) instead of the [`start`]; `before` and `start` of the result
/// are the nominal model at the [`start`] either way.
pub fn calibrate_from(
    model: &Model,
    init: Option<&Model>,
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
    let lm_start = match init {
        Some(m) if m.params == model.params => m.clone(),
        Some(_) => {
            return Err(CalibError::Mixed(
                "the staged start has other parameters than the model".into(),
            ))
        }
        None => start.clone(),
    };
    let (_, j0) = lm_start.residuals(meas, true);
    let id = ident::analyse(&lm_start, &j0.expect("jacobian"));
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
    let p0: Vec<f64> = free.iter().map(|&k| lm_start.values[k]).collect();
    let problem = Problem {
        model: RefCell::new(lm_start.clone()),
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
            // The machine data's value (the registration's increments are 0).
            nominal: model.values[k],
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
