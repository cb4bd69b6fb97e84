//! The continua of solutions on the singular sets (docs/kinematics.md, "The singular sets").
//!
//! Two sets of this arm carry a continuum of solutions:
//!
//! - **Axis 1 free** ([`CONT_AXIS1`]): the flange axis z6 vertical (σ = z6·z0 = ±1) and the
//!   flange origin on axis 1. Turning the whole arm about axis 1 by t maps the flange frame
//!   T to `Rz(t)·T = T·Rz(σt)`, so `(θ1 + t, θ2..θ5, θ6 − σt)` is a solution for every t.
//!   With the eccentric wrist the wrist point W is then *not* on axis 1:
//!   `W = F − L7·z6 + L6·τ·(z3 + z6)`, τ = tan(θ5/2). The set is a condition on the pose
//!   alone, checked by [`axis1_sign`].
//! - **θ5 = 0** ([`CONT_WRIST`]): axes 4 and 6 in line, `A4·A5·A6` depends on θ4 + θ6 only
//!   (the eccentricity L6 cancels at θ5 = 0), so `(θ4 + u, θ6 − u)` is a solution for
//!   every u. Checked on each solution: |sin θ5| ≤ `EPS_WRIST`.
//! - **Both** (axes 1, 4 and 6 in line): two free parameters.
//!
//! On the axis-1 set [`solve_axis1`] solves the IK with θ1 held at its old value in closed
//! form. In the arm's plane, with ψ = θ2 + θ3 (z3 = (cos ψ, sin ψ)) and f = ±1,
//! `W(ψ) = (L6·f·(1 − σ sin ψ), h − L7·σ + L6·f·σ·cos ψ)` (the factor τ·(z3 + z6) written
//! without its removable pole), and the upper arm `L2·(sin θ2, cos θ2) = C + Rot(−ψ)·(L5, k)`
//! with `C = (L3 − L6·f, h − L7·σ − L1)`, `k = L6·f·σ − L4`: the intersection of two
//! circles, at most two ψ for each f, by the law of cosines. Every root is polished by the
//! fast path's Newton iteration (θ1 is a direction of zero slope there and keeps its value).

use core::f64::consts::PI;

use super::all::Solutions;
use super::newton::Problem;
use super::Limits;
use crate::dk::ArmModel;
use crate::error::TransErr;
use crate::frame::{normalise, Frame, Vec3};

/// `Solution::free` bit: axis 1 is free, axis 6 turns with it (σ·t).
pub const CONT_AXIS1: u8 = 1;
/// `Solution::free` bit: θ5 = 0, only θ4 + θ6 is determined.
pub const CONT_WRIST: u8 = 2;
/// The flange origin lies on axis 1 when its horizontal distance from it is at most this
/// (mm). A member of the continuum at any t is then off the pose by at most twice this
/// plus the tilt's share, below `TOL_POS` (and each member is checked).
pub const SET_AXIS1_MM: f64 = 1e-10;
/// z6 counts as vertical when its horizontal part is at most this (dimensionless): 1e-13
/// rad of tilt moves a member 3 m from the flange by 3e-10 mm at most.
pub const SET_AXIS1_TILT: f64 = 1e-13;
/// Capacity of the Newton starts of [`shared_theta5_starts`] (it gives at most two θ1 for each
/// of the two ψ that close the arm, so 4).
pub const MAX_SHARED_STARTS: usize = 8;
/// Beside the axis-1 set ([`near_axis1_sign`]): the flange at most this far from axis 1
/// (mm) ...
pub const NEAR_AXIS1_MM: f64 = 1.0;
/// ... with z6 at most this far from vertical (dimensionless). Larger tilts go through the
/// univariate polynomial as before (their θ1 follows the tilt, not the flange).
pub const NEAR_AXIS1_TILT: f64 = 1e-12;
/// The tool axis counts as passing through axis 1 when the two lines are at most this far
/// apart (mm); [`shared_theta5_starts`] then gives its starts.
pub const SHARED_LINE_MM: f64 = 1.0;

/// σ = z6·z0 (±1) when the flange frame `target` (robot-foot frame) lies on the axis-1 set,
/// else `None`.
pub fn axis1_sign(target: &Frame) -> Option<f64> {
    let (p, r) = (&target.p, &target.r);
    let rho = libm::sqrt(p[0] * p[0] + p[1] * p[1]);
    let tilt = libm::sqrt(r[0][2] * r[0][2] + r[1][2] * r[1][2]);
    if rho <= SET_AXIS1_MM && tilt <= SET_AXIS1_TILT {
        Some(if r[2][2] > 0.0 { 1.0 } else { -1.0 })
    } else {
        None
    }
}

/// The ψ (rad) at which the upper arm `L2·(sin θ2, cos θ2) = (a0, b0) + Rot(−ψ)·(m, k)`
/// closes, by the law of cosines, each with its θ2; `n` of the two are valid (a double
/// root, the stretched or folded arm, counts once). `Err(true)` when the circles are too
/// far apart (beyond reach), `Err(false)` when one lies inside the other, with the reach
/// tolerances of `par`.
pub fn close_arm(
    l2: f64,
    par: &Limits,
    (a0, b0): (f64, f64),
    (m, k): (f64, f64),
) -> Result<([(f64, f64); 2], usize), bool> {
    let rf = libm::sqrt(m * m + k * k);
    let d = libm::sqrt(a0 * a0 + b0 * b0);
    if !(d > 0.0 && rf > 0.0) {
        return Err(false);
    }
    let kappa = (l2 * l2 - d * d - rf * rf) / (2.0 * rf * d);
    if kappa < -1.0 - par.eps_stretched {
        return Err(d > rf);
    }
    if !(kappa <= 1.0 + par.eps_folded) {
        return Err(false);
    }
    let kappa = kappa.clamp(-1.0, 1.0);
    let gamma = libm::atan2(b0, a0);
    let beta = libm::atan2(k, m);
    let w = libm::atan2(libm::sqrt(1.0 - kappa * kappa), kappa);
    let mut out = [(0.0, 0.0); 2];
    let mut n = 0;
    for pm_root in [1.0, -1.0] {
        if w == 0.0 && pm_root < 0.0 {
            continue;
        }
        let psi = beta - (gamma + pm_root * w);
        let (s, c) = libm::sincos(psi);
        let aa = a0 + k * s + m * c;
        let bb = b0 + k * c - m * s;
        out[n] = (psi, libm::atan2(aa, bb));
        n += 1;
    }
    Ok((out, n))
}

/// σ = z6·z0 (±1) when the flange frame `target` lies beside the axis-1 set: z6 within
/// [`NEAR_AXIS1_TILT`] of vertical and the flange farther than [`SET_AXIS1_MM`] but at most
/// [`NEAR_AXIS1_MM`] from axis 1. There the continuum breaks into isolated solutions whose
/// θ1 turns the arm's plane through the flange (a vertical z6 keeps the flange in that
/// plane), which [`solve_axis1`] gives in closed form; the univariate polynomial of
/// [`super::solve_all`] is too flat there for its isolation (H vanishes identically on the
/// set).
pub fn near_axis1_sign(target: &Frame) -> Option<f64> {
    let (p, r) = (&target.p, &target.r);
    let rho = libm::sqrt(p[0] * p[0] + p[1] * p[1]);
    let tilt = libm::sqrt(r[0][2] * r[0][2] + r[1][2] * r[1][2]);
    if rho > SET_AXIS1_MM && rho <= NEAR_AXIS1_MM && tilt <= NEAR_AXIS1_TILT {
        Some(if r[2][2] > 0.0 { 1.0 } else { -1.0 })
    } else {
        None
    }
}

/// Every solution of a flange pose on the axis-1 set (σ = `sigma`, `near` false), with θ1 at
/// its old value `old[0]` (DH, rad): each one member of its continuum, flagged
/// [`CONT_AXIS1`] (and [`CONT_WRIST`] when its θ5 is 0); or beside it (`near`, see
/// [`near_axis1_sign`]): θ1 turning the arm's plane through the flange, front (the flange at
/// ρ = +|ρ|) and back (−|ρ|), each solution isolated. Errors as [`super::solve_all`]'s: 2 or
/// 3 when no branch reaches, 4 when a solution has W on axis 2, 6 when no root could be
/// polished.
pub fn solve_axis1(
    arm: &ArmModel,
    par: &Limits,
    target: &Frame,
    old: &[f64; 6],
    pm: f64,
    sigma: f64,
    near: bool,
) -> Result<Solutions, TransErr> {
    let h = target.p[2];
    let mut out = Solutions::new();
    let (mut far, mut roots, mut shoulder) = (false, 0u32, false);
    // (θ1, the flange's ρ in that plane, the continuum flag).
    let (x, y) = (target.p[0], target.p[1]);
    let rho = libm::sqrt(x * x + y * y);
    let sides = if near {
        [
            (libm::atan2(-x, y), rho, 0u8),
            (libm::atan2(x, -y), -rho, 0u8),
        ]
    } else {
        [(old[0], 0.0, CONT_AXIS1), (0.0, 0.0, 0u8)]
    };
    let nsides = if near { 2 } else { 1 };
    for &(t1, rho_f, cont) in &sides[..nsides] {
        for fp in [1.0, -1.0] {
            let k = arm.l6 * fp * sigma - arm.l4;
            let a0 = arm.l3 - arm.l6 * fp - rho_f;
            let b0 = h - arm.l7 * sigma - arm.l1;
            let (psis, n) = match close_arm(arm.l2, par, (a0, b0), (arm.l5, k)) {
                Ok(r) => r,
                Err(beyond) => {
                    far |= beyond;
                    continue;
                }
            };
            for &(psi, t2) in &psis[..n] {
                roots += 1;
                let t3 = psi - t2;
                let c = libm::cos(psi);
                // sin θ5 = f·|cos ψ| with f' = f·sign(cos ψ): the flip is fp·sign(cos ψ).
                let flip = if libm::fabs(c) <= par.eps_wrist {
                    None
                } else if c > 0.0 {
                    Some(fp)
                } else {
                    Some(-fp)
                };
                let pr = Problem::new(arm, par, target, old, flip);
                let r = pr.newton_from([t1, t2, t3], par.max_iter);
                out.starts += 1;
                out.evaluations = out.evaluations.saturating_add(match &r {
                    Ok(s) => s.iterations as u32,
                    Err(_) => par.max_iter as u32,
                });
                match r {
                    Ok(sol) => {
                        let free = cont
                            | if libm::fabs(sol.sc5.0) <= par.eps_wrist {
                                CONT_WRIST
                            } else {
                                0
                            };
                        out.insert(super::all::Solution {
                            theta: core::array::from_fn(|i| normalise(sol.theta[i])),
                            config: Solutions::EMPTY.config,
                            residual: sol.error,
                            free,
                        });
                    }
                    Err(TransErr::ShoulderSingular) => shoulder = true,
                    Err(_) => {}
                }
            }
        }
    }
    if shoulder {
        return Err(TransErr::ShoulderSingular);
    }
    if out.is_empty() {
        return Err(if roots > 0 {
            TransErr::NotConverged
        } else if far {
            TransErr::OutOfReach
        } else {
            TransErr::InsideInnerLimit
        });
    }
    super::all::label(arm, pm, &mut out);
    Ok(out)
}

/// Where the tool axis (z6 through O5) meets axis 1 at `X = O5 + λ·z6`, two solutions share
/// their θ2, θ3 and θ5 (with `L6·tan(θ5/2) = λ`) and differ in θ1: `W − L6·τ·z3 = X` for
/// both, so their wrist points are turned about axis 1 into each other. The univariate
/// polynomial of [`super::solve_all`] vanishes there to fourth order (its branches are
/// undefined at that θ5), so its isolation cannot see them. Every pose with θ5 = 0 has its
/// tool axis on axis 4, which meets axis 1 in the arm's plane.
///
/// In the arm's plane, `W = (L6·τ·cos ψ, X_z + L6·τ·sin ψ)` closes the arm by the law of
/// cosines ([`close_arm`]); then `z3·z6 = cos θ5` gives θ1 (two values). Writes up to 8 Newton
/// starts `(θ1, θ2, θ3, flip)` to `out` when the lines are within [`SHARED_LINE_MM`] and
/// returns how many; none for a vertical tool axis (the axis-1 set) or `L6 = 0`.
pub fn shared_theta5_starts(
    arm: &ArmModel,
    par: &Limits,
    z6: &Vec3,
    o5: &Vec3,
    out: &mut [([f64; 3], Option<f64>); MAX_SHARED_STARTS],
) -> usize {
    let zxy2 = z6[0] * z6[0] + z6[1] * z6[1];
    if !(zxy2 > SET_AXIS1_TILT * SET_AXIS1_TILT) || arm.l6 == 0.0 {
        return 0;
    }
    let zxy = libm::sqrt(zxy2);
    let cz = z6[0] * o5[1] - z6[1] * o5[0];
    if !(libm::fabs(cz) / zxy <= SHARED_LINE_MM) {
        return 0;
    }
    let lam = -(o5[0] * z6[0] + o5[1] * z6[1]) / zxy2;
    let xz = o5[2] + lam * z6[2];
    let tau = lam / arm.l6;
    let c5 = (1.0 - tau * tau) / (1.0 + tau * tau);
    let flip = if tau > 0.0 {
        Some(1.0)
    } else if tau < 0.0 {
        Some(-1.0)
    } else {
        None
    };
    let lt = arm.l6 * tau;
    let Ok((psis, n)) = close_arm(arm.l2, par, (arm.l3, xz - arm.l1), (arm.l5 - lt, -arm.l4))
    else {
        return 0;
    };
    // z3·z6 = cos ψ·(−s1·z6x + c1·z6y) + sin ψ·z6z, and −s1·z6x + c1·z6y = |z6xy|·sin(β − θ1).
    let beta = libm::atan2(z6[1], z6[0]);
    let mut k = 0;
    for &(psi, t2) in &psis[..n] {
        let (s, c) = libm::sincos(psi);
        if libm::fabs(c) <= par.eps_wrist {
            continue;
        }
        let v = ((c5 - s * z6[2]) / (c * zxy)).clamp(-1.0, 1.0);
        let a = libm::atan2(v, libm::sqrt(1.0 - v * v));
        for t1 in [beta - a, beta - PI + a] {
            out[k] = ([t1, t2, psi - t2], flip);
            k += 1;
        }
    }
    k
}
