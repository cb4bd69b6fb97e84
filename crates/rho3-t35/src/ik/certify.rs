//! When the fast path's answer is provably the nearest solution.
//!
//! RTRAN starts Newton from the old axes and converges to some solution θ*. Every solution
//! nearer to the old axes (L∞ in machine axes, see `trafo`) than θ* lies in a box around θ*
//! whose half-widths `h` (DH joint space, rad) follow from that distance and the coupling.
//! This module proves, cheaply, that θ* is the only solution in the box; RTRAN then keeps
//! it, and otherwise falls back to [`super::solve_all`].
//!
//! - **The other wrist flip.** A solution with the opposite sign of sin θ5 has its θ5 on the
//!   other side of 0 or of ±180°: outside the box when `min(|θ5*|, 180° − |θ5*|) > h5`.
//! - **The same flip.** Its arm angles q are a root of the position residual `F(q)` with
//!   the closed-form wrist. Newton–Kantorovich: if `‖F''‖ ≤ M` on the ball of radius `r`
//!   around q* and the Jacobian there has smallest singular value at least σ, then
//!   `|F(q)| ≥ σ|q − q*| − M|q − q*|²/2 − |F(q*)|`, so F has no other root with
//!   `|q − q*| < 2σ/M − 2|F(q*)|/σ`. The box (radius `r = |(h1, h2, h3)|`) must lie inside.
//!
//! When that bound is too weak (the reduced residual steepens towards θ5 = ±180°, where
//! the orientation alone leaves θ4 free although the eccentric wrist does not), a second,
//! dearer test decides with the polynomial `H(θ5)` of `univariate`: every solution
//! in the box has its θ5 within `h5` of θ5*, and a local chart of H around θ5* (13
//! evaluations, certified isolation) that shows exactly one simple root there leaves no room
//! for another (two solutions with one θ5 would make that root multiple).
//!
//! `M` is written from the geometry (derivation in docs/kinematics.md): with z3 the axis-4
//! direction, `|ż3| ≤ √3|Δq|` and `|z̈3| ≤ 5|Δq|²`; `F = W(q) − L6·τ·z3 + (L7 − L6·τ)·z6 − P`,
//! τ = tan(θ5/2), and `|θ̇5| ≤ |ż3|`, `|θ̈5| ≤ (3|cos θ5|/|sin θ5| + 5)|Δq|²`. It grows like
//! 1/|sin θ5| towards θ5 = 0 (the cone of the wrist singularity) and like tan²(θ5/2) towards
//! ±180°, so the certificate gives way near both, as it must.

use core::f64::consts::PI;

use super::bernstein::{self, Kind, NCOEF, NODES};
use super::newton::{IkSolution, Problem, FD_STEP_RAD};
use super::univariate::{h_value, Target};
use super::Limits;
use crate::dk::{small_sincos, ArmModel, SMALL_ANGLE_MAX_RAD};
use crate::frame::{normalise, Frame, Mat3};

/// `|ż3| ≤ A_Z3·|Δq|` in the plain norm (dimensionless): √3.
const A_Z3: f64 = 1.7320508075688772;
/// Rounding noise allowed in one residual evaluation (mm), for the difference Jacobian's
/// error `2·FD_NOISE_MM/FD_STEP_RAD`: 1e-10 mm is above the rounding of positions of a few
/// metres (≈ 1e-12 mm).
const FD_NOISE_MM: f64 = 1e-10;
/// Relative rounding allowed in an analytic Jacobian entry (dimensionless): a few dozen
/// roundings on terms of the size of the largest entry.
const JAC_ROUNDING: f64 = 1e-13;
/// Safety factor on the Kantorovich radius (dimensionless).
const RADIUS_SAFETY: f64 = 0.9;

/// A bound on `‖F''‖` (mm/rad²) in the norm `|D·Δq|`, `D = diag(w, 1, 1)`, over the ball of
/// radius `r` in that norm around arm angles whose wrist point lies `rho` (mm) from axis 1
/// and whose wrist has `(sin θ5, cos θ5)` = `sc5`; `None` when the ball reaches θ5 = 0 or
/// ±180° (or is too wide for the small-angle formulas). No libm call: the range of θ5
/// follows by angle addition. With `w < 1` axis 1 counts less, which suits poses with W
/// near axis 1 (small ρ), where the residual changes little with θ1.
pub(crate) fn hessian_bound(
    arm: &ArmModel,
    rho: f64,
    sc5: (f64, f64),
    r: f64,
    w: f64,
) -> Option<f64> {
    // |ż3| ≤ |Δ1| + |Δ2+Δ3| ≤ a·|DΔ| and |z̈3| ≤ (5/4)(|Δ1| + |Δ2+Δ3|)² ≤ b·|DΔ|².
    let a2 = 1.0 / (w * w) + 2.0;
    let a = libm::sqrt(a2);
    let b = 1.25 * a2;
    let dt5 = a * r;
    if !(dt5 <= SMALL_ANGLE_MAX_RAD) {
        return None;
    }
    let (sd, cd) = small_sincos(dt5);
    let (sa, c5) = (libm::fabs(sc5.0), sc5.1);
    // θ5 ranges over |θ5*| ± dt5 within (0, π): sin is concave and |cos| has its maximum at
    // an end there, tan(θ5/2) grows.
    let (s_lo, s_hi) = (sa * cd - c5 * sd, sa * cd + c5 * sd);
    if !(s_lo > 0.0 && s_hi > 0.0) {
        return None;
    }
    let (c_lo, c_hi) = (c5 * cd + sa * sd, c5 * cd - sa * sd);
    let s = s_lo.min(s_hi);
    let c = libm::fabs(c_lo).max(libm::fabs(c_hi));
    let tau = s_hi / (1.0 + c_hi);
    let q1 = libm::sqrt(1.0 + tau * tau);
    let m_u = arm.l6 * (q1 * (a2 * c / s + b + tau * a2) + (1.0 + tau * tau) * a2 + tau * b);
    // W(q) = ρ·e_r + z·e_z: |W''| ≤ ρ·Δ1² + 2|Δ1|(L2|Δ2| + L56|Δ2+Δ3|) + L2Δ2² + L56(Δ2+Δ3)²,
    // a quadratic form with a nonnegative matrix: its largest eigenvalue is at most
    // max_i (Mx)_i / x_i for any positive x (Collatz–Wielandt); two power steps make x close.
    let rho = rho + (arm.l2 + core::f64::consts::SQRT_2 * arm.l56) * r;
    let (l2, l56) = (arm.l2, arm.l56);
    let form = [
        [rho / (w * w), (l2 + l56) / w, l56 / w],
        [(l2 + l56) / w, l2 + l56, l56],
        [l56 / w, l56, l56],
    ];
    let mut x = [1.0, 1.0, 0.5];
    for _ in 0..2 {
        x = crate::frame::mat_vec(&form, &x);
    }
    let mx = crate::frame::mat_vec(&form, &x);
    let m_w = (mx[0] / x[0]).max(mx[1] / x[1]).max(mx[2] / x[2]) * (1.0 + 64.0 * f64::EPSILON);
    Some(m_w + m_u)
}

/// Whether the smallest eigenvalue of the symmetric 3×3 `a` exceeds `mu`: the LDLᵀ pivots of
/// `a − mu·I` are positive, each by more than its rounding.
pub(crate) fn lambda_min_exceeds(a: &Mat3, mu: f64) -> bool {
    let margin = 64.0 * f64::EPSILON * (a[0][0] + a[1][1] + a[2][2]);
    let b = |i: usize, k: usize| a[i][k] - if i == k { mu } else { 0.0 };
    let d1 = b(0, 0);
    if !(d1 > margin) {
        return false;
    }
    let (l21, l31) = (b(1, 0) / d1, b(2, 0) / d1);
    let d2 = b(1, 1) - l21 * l21 * d1;
    if !(d2 > margin) {
        return false;
    }
    let l32 = (b(2, 1) - l31 * l21 * d1) / d2;
    let d3 = b(2, 2) - l31 * l31 * d1 - l32 * l32 * d2;
    d3 > margin
}

/// Which test, if any, proved a solution the only one in its box.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Proof {
    /// The Newton–Kantorovich bound.
    Kantorovich,
    /// A local chart of H with exactly one simple root.
    LocalRoot,
    /// Neither: another solution may lie in the box.
    None,
}

/// The local chart of the second test spans this multiple of `h5` on each side (its centre
/// is moved so that θ5* sits at s = −1/3, never a halving point; see [`local_root_unique`]).
const LOCAL_SPAN: f64 = 1.6;

/// Slack on the arm angles of another root of H when it is compared with the box (rad):
/// the root is refined to the polynomial's resolution, far below this.
const OTHER_ROOT_SLACK_RAD: f64 = 1e-6;

/// Whether the known solution (arm angles `q`, wrist angle `t5`, rad) is the only one in
/// the box of half-widths `h`: H has exactly one certified simple root at θ5* within `h5`
/// of it, and every other certified root in that window gives arm angles outside the box on
/// all four branches.
pub(crate) fn local_root_unique(
    arm: &ArmModel,
    tg: &Target,
    q: &[f64; 3],
    t5: f64,
    h: &[f64; 6],
) -> bool {
    let h5 = h[4];
    let w = LOCAL_SPAN * h5;
    if !(w > 0.0 && w < 0.5 * PI) {
        return false;
    }
    let tau = libm::tan(0.5 * w);
    // Centre c with tan((t5 − c)/2) = −τ/3: θ5* at s = −1/3; the chart then covers
    // [t5 − h5, t5 + h5] since w ≥ h5 + |t5 − c|.
    let c = t5 + 2.0 * libm::atan(tau / 3.0);
    let (sc, cc) = libm::sincos(0.5 * c);
    let mut v = [0.0; NCOEF];
    let mut err = [0.0; NCOEF];
    for j in 0..NCOEF {
        let u = tau * NODES[j];
        let n = libm::sqrt(1.0 + u * u);
        let (lam, mu) = ((cc - sc * u) / n, (sc + cc * u) / n);
        let (h, e) = h_value(arm, tg, lam, mu);
        let wgt = bernstein::pow12(n);
        v[j] = h * wgt;
        err[j] = e * wgt;
    }
    let (b, bound) = bernstein::from_values(&v, &err);
    let p = bernstein::isolate(&b, bound);
    // The box [t5 − h5, t5 + h5] in chart coordinates; only pieces meeting it matter.
    let s_of = |th: f64| libm::tan(0.5 * (th - c)) / tau;
    let (blo, bhi) = (s_of(t5 - h5), s_of(t5 + h5));
    let star = -1.0 / 3.0;
    let qr = *q;
    let mut ours = 0;
    for q in p.as_slice() {
        if q.hi < blo || q.lo > bhi {
            continue;
        }
        if q.kind != Kind::One {
            return false;
        }
        if q.lo <= star && star <= q.hi {
            ours += 1;
            continue;
        }
        // Another root in the window: its solution is one of the four branches there.
        let u = tau * q.root;
        let n = libm::sqrt(1.0 + u * u);
        let (lam, mu) = ((cc - sc * u) / n, (sc + cc * u) / n);
        let Some(bs) = super::univariate::branches(arm, tg, lam, mu) else {
            return false;
        };
        for b in &bs {
            for pm in [1.0, -1.0] {
                let qa = super::univariate::arm_angles(b, lam, pm);
                let inside = (0..3)
                    .all(|i| crate::frame::ang_dist(qa[i], qr[i]) <= h[i] + OTHER_ROOT_SLACK_RAD);
                if inside {
                    return false;
                }
            }
        }
    }
    !p.overflow && ours == 1
}

/// Whether `sol` (from `Problem` for `target` and `old`) is the only solution in the box of
/// half-widths `h` (DH, rad) around it, and by which test.
pub fn prove_unique(
    arm: &ArmModel,
    par: &Limits,
    target: &Frame,
    old: &[f64; 6],
    sol: &IkSolution,
    h: &[f64; 6],
) -> Proof {
    if unique_in_box(arm, par, target, old, sol, h) {
        return Proof::Kantorovich;
    }
    let tg = Target::new(arm, target);
    let q = [sol.theta[0], sol.theta[1], sol.theta[2]];
    if local_root_unique(arm, &tg, &q, normalise(sol.theta[4]), h) {
        Proof::LocalRoot
    } else {
        Proof::None
    }
}

/// Whether `sol` (from `Problem` for `target` and `old`) is the only solution in the box of
/// half-widths `h` (DH, rad) around it, by the Newton–Kantorovich bound alone.
pub fn unique_in_box(
    arm: &ArmModel,
    par: &Limits,
    target: &Frame,
    old: &[f64; 6],
    sol: &IkSolution,
    h: &[f64; 6],
) -> bool {
    let t5 = normalise(sol.theta[4]);
    let a5 = libm::fabs(t5);
    if !(a5.min(PI - a5) > h[4]) {
        return false;
    }
    let q = [sol.theta[0], sol.theta[1], sol.theta[2]];
    // The ball must reach past the box by the Jacobian's distance too (where it was formed).
    let flip = if t5 >= 0.0 { 1.0 } else { -1.0 };
    let (jac, dist, analytic) = if sol.jac_dist.is_finite() && sol.jac_flip == flip {
        (sol.jac, sol.jac_dist, sol.jac_analytic)
    } else {
        let pr = Problem::new(arm, par, target, old, Some(flip));
        let (j, analytic) = pr.jacobian_at(&q);
        (j, 0.0, analytic)
    };
    let jmax = jac.iter().flatten().fold(0.0f64, |x, y| x.max(y.abs()));
    CERT_WEIGHTS.iter().any(|&w| {
        // In the norm |DΔq|, D = diag(w, 1, 1): the box's radius, the Jacobian J·D⁻¹.
        let r = libm::sqrt(w * w * h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
        let reach = r.max(dist + FD_STEP_RAD);
        let Some(m) = hessian_bound(arm, sol.rho, sol.sc5, reach, w) else {
            return false;
        };
        // |J(q*) − J| ≤ M·dist, plus for a difference Jacobian M·h_fd/2 + 2·noise/h_fd, per
        // column (divided by w in the first), √3 columns; an analytic one carries rounding
        // only.
        let per_col = if analytic {
            m * dist + JAC_ROUNDING * jmax
        } else {
            m * (dist + 0.5 * FD_STEP_RAD) + 2.0 * FD_NOISE_MM / FD_STEP_RAD
        };
        let fd_err = A_Z3 * per_col / w;
        // r < RADIUS_SAFETY·2σ/M − 2|F(q*)|/σ holds exactly when σ exceeds the positive root
        // of 2·RADIUS_SAFETY·σ² − r·M·σ − 2·|F(q*)|·M: test σ_min(J·D⁻¹)² against it,
        // without the eigenvalues.
        let k = 2.0 * RADIUS_SAFETY;
        let need = (r * m + libm::sqrt(r * r * m * m + 8.0 * k * sol.error * m)) / (2.0 * k);
        let mu = (need + fd_err) * (need + fd_err);
        let js: Mat3 = core::array::from_fn(|i| [jac[i][0] / w, jac[i][1], jac[i][2]]);
        lambda_min_exceeds(&crate::frame::mat_tmul(&js, &js), mu)
    })
}

/// The weights of axis 1 tried by [`unique_in_box`], first the plain norm.
const CERT_WEIGHTS: [f64; 3] = [1.0, 0.3, 0.1];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dk::{flange_from_wrist, r03, wrist_point, ArmSinCos};
    use crate::fixtures::piap_arm as piap120;
    use crate::frame::mat_vec;

    #[test]
    fn lambda_min_test_is_sharp() {
        let j = [[3.0, 1.0, 0.5], [0.2, 2.0, 0.1], [0.3, 0.4, 1.0]];
        // The smallest singular value of this matrix is 0.907330508351088 (numpy).
        let a = crate::frame::mat_tmul(&j, &j);
        assert!(lambda_min_exceeds(&a, 0.9073 * 0.9073));
        assert!(!lambda_min_exceeds(&a, 0.9074 * 0.9074));
        let singular = [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]];
        assert!(!lambda_min_exceeds(
            &crate::frame::mat_tmul(&singular, &singular),
            0.0
        ));
    }

    /// The residual with the wrist held on its flip, straight from the DK pieces.
    fn residual(arm: &ArmModel, r: &Mat3, q: &[f64; 3], flip: f64) -> [f64; 3] {
        let a = ArmSinCos::new(q[0], q[1], q[2]);
        let r3 = r03(&a);
        let m = crate::frame::mat_tmul(&r3, r);
        let s5 = flip * libm::sqrt(m[0][2] * m[0][2] + m[1][2] * m[1][2]);
        let (s4, c4) = (m[0][2] / s5, -m[1][2] / s5);
        let w = wrist_point(arm, &a);
        let u = mat_vec(&r3, &flange_from_wrist(arm, s4, c4, s5, m[2][2]));
        [w[0] + u[0], w[1] + u[1], w[2] + u[2]]
    }

    /// Second differences of the residual along random directions never exceed the bound.
    #[test]
    fn hessian_bound_dominates_second_differences() {
        let arm = piap120();
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64) / ((1u64 << 53) as f64) * 2.0 - 1.0
        };
        let mut worst = 0.0f64;
        for _ in 0..3000 {
            let th = [
                3.0 * rnd(),
                1.5 * rnd(),
                2.0 * rnd(),
                3.0 * rnd(),
                3.0 * rnd(),
                3.0 * rnd(),
            ];
            let (f, _) = crate::dk::dk(&arm, &th);
            let flip = if th[4] >= 0.0 { 1.0 } else { -1.0 };
            let r = 0.02;
            let sc = ArmSinCos::new(th[0], th[1], th[2]);
            let rho = libm::fabs(arm.l3 - arm.l2 * sc.s2 - arm.l4 * sc.s23 + arm.l5 * sc.c23);
            let Some(m) = hessian_bound(&arm, rho, libm::sincos(th[4]), r, 1.0) else {
                continue;
            };
            let d = [rnd(), rnd(), rnd()];
            let n = libm::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            let step = 1e-3;
            let at = |t: f64| {
                let q = [
                    th[0] + t * d[0] / n,
                    th[1] + t * d[1] / n,
                    th[2] + t * d[2] / n,
                ];
                residual(&arm, &f.r, &q, flip)
            };
            let (a, b, c) = (at(-step), at(0.0), at(step));
            let dd = (0..3)
                .map(|k| (a[k] - 2.0 * b[k] + c[k]) / (step * step))
                .map(|x| x * x)
                .sum::<f64>();
            worst = worst.max(libm::sqrt(dd) / m);
        }
        extern crate std;
        std::eprintln!("worst second difference / bound = {worst}");
        assert!(worst < 1.0, "second difference / bound = {worst}");
        assert!(worst > 0.05, "bound far too loose: {worst}");
    }
}
