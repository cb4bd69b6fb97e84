//! The IK as one equation in θ5: the branch functions and the polynomial `H(θ5)`.
//!
//! Axes 4 and 6 are both perpendicular to axis 5 at the same distance L6 from the same point
//! of it (d5 = 0, a4 = −a5), so they intersect at `Q`, `L6·tan(θ5/2)` from the flange-side
//! point `O5 = P − L7·z6` of axis 6: `Q = O5 + L6·t·z6`, `t = tan(θ5/2)`, and the wrist point
//! is `W = Q + L6·t·z3`. The arm plane contains axis 1, so for a given θ5 it is the plane
//! through axis 1 and `Q`: θ1 follows from `Q` in two ways (shoulder branch `σ = ±1`). In that
//! plane, axis 4 (`z3 = C·e_r + S·e_z`) must meet `z3·z6 = cos θ5`: a line in (C, S) that cuts
//! the unit circle in two points (the ±φ branch). The arm must then reach W:
//! `e = |V|² − L2² = 0` with `V = (X, Y)` the lower-arm vector, one scalar equation per branch.
//!
//! Everything is written in the half-angle coordinates `(λ, μ) = (cos θ5/2, sin θ5/2)`, with
//! no `t` and no `1/t`, so θ5 = ±180° (Q at infinity) is an ordinary point. The product of the
//! two φ branches, `P_σ = e₊·e₋ = E0² − 4·r²·E1²`, needs no square root of r² and is real
//! also where the two points are complex. The product over the shoulder branches, with the
//! factor `D² = (|Q_xy|²·ρ²)²` that clears the denominators,
//!
//! `H(θ5) = D²·P₊·P₋`,
//!
//! is a trigonometric polynomial of degree 6 in θ5 (the square of the naive degree-8 form
//! divided by `(1 + cos θ5)²`, which the homogeneous coordinates remove). Every IK solution
//! is a root of H, so there are at most 12. `docs/kinematics.md` derives it.

use crate::dk::ArmModel;
use crate::frame::{Frame, Vec3};

/// The flange pose in the form the branch functions need.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Target {
    /// Approach vector of the flange (axis 6), unit.
    pub z6: Vec3,
    /// `O5 = P − L7·z6`: the point of axis 6 at the common normal with axis 5 (mm).
    pub o5: Vec3,
    /// `(z6 × O5)_z` (mm).
    pub cz: f64,
}

impl Target {
    /// From the flange frame in the robot-foot frame.
    pub fn new(arm: &ArmModel, f: &Frame) -> Target {
        let z6 = [f.r[0][2], f.r[1][2], f.r[2][2]];
        let o5 = [
            f.p[0] - arm.l7 * z6[0],
            f.p[1] - arm.l7 * z6[1],
            f.p[2] - arm.l7 * z6[2],
        ];
        Target {
            z6,
            o5,
            cz: z6[0] * o5[1] - z6[1] * o5[0],
        }
    }
}

/// One shoulder branch at one θ5: the quantities of both φ branches.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Branch {
    /// `P_σ = e₊·e₋` (mm⁸).
    pub p: f64,
    /// A bound on the rounding error of `p` (mm⁸).
    pub perr: f64,
    /// `r²`: the φ branches are `± r` (real for r² ≥ 0).
    pub r2: f64,
    /// Lower-arm vector `V = (X0 ± r·Xr, Y0 ± r·Yr)` (mm, mm per unit r).
    pub x0: f64,
    /// See `x0`.
    pub y0: f64,
    /// See `x0`.
    pub xr: f64,
    /// See `x0`.
    pub yr: f64,
    /// Axis-4 direction in the arm plane: `(C, S) = (C0, S0) ± λ·r·(Cd, Sd)`.
    pub c0: f64,
    /// See `c0`.
    pub s0: f64,
    /// See `c0`.
    pub cd: f64,
    /// See `c0`.
    pub sd: f64,
    /// The arm plane's forward direction `e_r = (−sin θ1, cos θ1, 0)`: `(e_r.x, e_r.y)`.
    pub er: [f64; 2],
    /// `|Q_xy|·λ` (mm): zero where Q lies on axis 1.
    pub qn: f64,
    /// `ρ²`: the squared length of z6 projected into the arm plane.
    pub rho2: f64,
}

/// `x²`.
#[inline(always)]
fn sq(x: f64) -> f64 {
    x * x
}

/// Both shoulder branches (σ = +1, −1) at half-angle coordinates `(lam, mu)` =
/// (cos, sin)(θ5/2). They share everything but the signs of the in-plane components.
///
/// `None` where the arm plane is undefined (`Q` on axis 1) or z6 is perpendicular to it.
#[inline]
pub(crate) fn branches(arm: &ArmModel, tg: &Target, lam: f64, mu: f64) -> Option<[Branch; 2]> {
    let z6 = &tg.z6;
    let qx = lam * tg.o5[0] + mu * arm.l6 * z6[0];
    let qy = lam * tg.o5[1] + mu * arm.l6 * z6[1];
    let qn = libm::sqrt(qx * qx + qy * qy);
    if !(qn > 0.0) {
        return None;
    }
    let (erx, ery) = (qx / qn, qy / qn);
    let z6r = z6[0] * erx + z6[1] * ery;
    let z6z = z6[2];
    // z6·n1 = λ·k, computed without cancellation: z6 × Qh = λ·z6 × O5.
    let k = tg.cz / qn;
    let rho2 = z6r * z6r + z6z * z6z;
    if !(rho2 > 0.0) {
        return None;
    }
    let rho = libm::sqrt(rho2);
    let c5 = lam * lam - mu * mu;
    // t·(ρ² + cos θ5) = λμ(2 − k²): finite at θ5 = ±180°.
    let trc = lam * mu * (2.0 - k * k) / rho2;
    let r2 = (4.0 * mu * mu - k * k) / rho2;
    let r2m = (4.0 * mu * mu + k * k) / rho2;
    let o5r = tg.o5[0] * erx + tg.o5[1] * ery;
    let kap = arm.l6 * mu - arm.l5 * lam;
    let one = |sigma: f64| {
        let z6r = sigma * z6r;
        let o5r = sigma * o5r;
        let (c0, s0) = (c5 * z6r / rho2, c5 * z6z / rho2);
        let (cd, sd) = (-z6z / rho, z6r / rho);
        let wr0 = o5r + arm.l6 * z6r * trc;
        let wz0 = tg.o5[2] + arm.l6 * z6z * trc;
        let x0 = wr0 - arm.l3 - arm.l5 * c0 + arm.l4 * s0;
        let y0 = wz0 - arm.l1 - arm.l4 * c0 - arm.l5 * s0;
        let xr = kap * cd + arm.l4 * lam * sd;
        let yr = kap * sd - arm.l4 * lam * cd;
        let l2q = arm.l2 * arm.l2;
        let e0 = x0 * x0 + y0 * y0 - l2q + r2 * (xr * xr + yr * yr);
        let e1 = x0 * xr + y0 * yr;
        // Rounding-error bounds (first order, in units of EPSILON·BRANCH_ERR_ULPS): each of
        // X0, Y0 is a sum of terms up to `xm`, `ym`; r² of terms up to `r2m`.
        let xm = libm::fabs(o5r)
            + libm::fabs(arm.l6 * z6r * trc)
            + arm.l3
            + libm::fabs(arm.l5 * c0)
            + libm::fabs(arm.l4 * s0);
        let ym = libm::fabs(tg.o5[2])
            + libm::fabs(arm.l6 * z6z * trc)
            + arm.l1
            + libm::fabs(arm.l4 * c0)
            + libm::fabs(arm.l5 * s0);
        let u = BRANCH_ERR_ULPS * f64::EPSILON;
        let vr = xr * xr + yr * yr;
        let de0 = u * (xm * xm + ym * ym + l2q + (libm::fabs(r2) + r2m) * vr);
        let de1 = u * (xm * libm::fabs(xr) + ym * libm::fabs(yr));
        let dr2 = u * r2m;
        // P = E0² − 4r²E1² = e₊·e₋ with e± = E0 ± 2r·E1. Where the two terms nearly
        // cancel, the product of the φ branches is the accurate form; elsewhere the
        // difference is.
        let (ae0, ae1) = (libm::fabs(e0), libm::fabs(e1));
        let direct = e0 * e0 - 4.0 * r2 * e1 * e1;
        let direct_err = 2.0 * ae0 * de0
            + 8.0 * libm::fabs(r2) * ae1 * de1
            + 4.0 * e1 * e1 * dr2
            + u * (e0 * e0 + 4.0 * libm::fabs(r2) * e1 * e1);
        let (p, perr) = if r2 > 0.0 {
            let r = libm::sqrt(r2);
            let (ep, em) = (e0 + 2.0 * r * e1, e0 - 2.0 * r * e1);
            let de = de0 + 2.0 * r * de1 + ae1 * dr2 / r;
            let prod = ep * em;
            let prod_err = (libm::fabs(ep) + libm::fabs(em)) * de + u * libm::fabs(prod);
            if prod_err < direct_err {
                (prod, prod_err)
            } else {
                (direct, direct_err)
            }
        } else {
            (direct, direct_err)
        };
        Branch {
            p,
            perr,
            r2,
            x0,
            y0,
            xr,
            yr,
            c0,
            s0,
            cd,
            sd,
            er: [sigma * erx, sigma * ery],
            qn,
            rho2,
        }
    };
    Some([one(1.0), one(-1.0)])
}

/// `H(θ5) = D²·P₊·P₋` at half-angle coordinates `(lam, mu)`, and a bound on its rounding
/// error (the same units).
///
/// Where a branch is undefined (Q on axis 1) H is 0 with a zero error bound: D vanishes
/// there, and so does H.
pub(crate) fn h_value(arm: &ArmModel, tg: &Target, lam: f64, mu: f64) -> (f64, f64) {
    let Some([bp, bm]) = branches(arm, tg, lam, mu) else {
        return (0.0, 0.0);
    };
    let d = sq(bp.qn) * bp.rho2;
    let d2 = d * d;
    let h = d2 * bp.p * bm.p;
    // D = |Qh_xy|²·ρ²: |Qh_xy| sums terms up to `qm`.
    let z6 = &tg.z6;
    let qm = libm::fabs(lam) * libm::sqrt(sq(tg.o5[0]) + sq(tg.o5[1]))
        + libm::fabs(mu) * arm.l6 * libm::sqrt(sq(z6[0]) + sq(z6[1]));
    let u = BRANCH_ERR_ULPS * f64::EPSILON;
    let rel_d2 = 2.0 * u * (2.0 * qm / bp.qn + 1.0);
    let err =
        d2 * (libm::fabs(bm.p) * bp.perr + libm::fabs(bp.p) * bm.perr) + rel_d2 * libm::fabs(h);
    (h, err)
}

/// Rounding-error unit of the branch functions: every bound above is a multiple of
/// `BRANCH_ERR_ULPS · EPSILON` times the magnitudes of the terms summed. 16 covers the
/// roundings of each sum with a margin; the tests check the bounds against 60-digit
/// evaluations.
pub(crate) const BRANCH_ERR_ULPS: f64 = 16.0;

/// `e = |V|² − L2²` of the φ branch `pm` (±1) of `b`, and its scale `|V|² + L2²` (mm²),
/// with r² clipped at 0 (the least-squares point where the two φ branches meet).
#[inline]
pub(crate) fn phi_residual(arm: &ArmModel, b: &Branch, pm: f64) -> (f64, f64) {
    let r = pm * libm::sqrt(b.r2.max(0.0));
    let x = b.x0 + r * b.xr;
    let y = b.y0 + r * b.yr;
    let l2q = arm.l2 * arm.l2;
    (x * x + y * y - l2q, x * x + y * y + l2q)
}

/// The squared distance of the wrist point W from axis 2 in the arm plane (mm²) on the φ
/// branch `pm` (±1) of `b` at half-angle cosine `lam`: `W − O1 = V + f`, f the forearm
/// vector `(L5·C − L4·S, L4·C + L5·S)`.
pub(crate) fn wrist_distance2(arm: &ArmModel, b: &Branch, lam: f64, pm: f64) -> f64 {
    let r = pm * libm::sqrt(b.r2.max(0.0));
    let c = b.c0 + lam * r * b.cd;
    let s = b.s0 + lam * r * b.sd;
    let x = b.x0 + r * b.xr + arm.l5 * c - arm.l4 * s;
    let y = b.y0 + r * b.yr + arm.l4 * c + arm.l5 * s;
    x * x + y * y
}

/// θ1..θ3 (rad) of the φ branch `pm` (±1) of `b` at half-angle cosine `lam`, r² clipped
/// at 0.
pub(crate) fn arm_angles(b: &Branch, lam: f64, pm: f64) -> [f64; 3] {
    let r = pm * libm::sqrt(b.r2.max(0.0));
    let x = b.x0 + r * b.xr;
    let y = b.y0 + r * b.yr;
    let c = b.c0 + lam * r * b.cd;
    let s = b.s0 + lam * r * b.sd;
    let t1 = libm::atan2(-b.er[0], b.er[1]);
    // V = L2·(−sin θ2, cos θ2); z3 = cos(θ2+θ3)·e_r + sin(θ2+θ3)·e_z.
    let t2 = libm::atan2(-x, y);
    [t1, t2, libm::atan2(s, c) - t2]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dk::dk;
    use crate::fixtures::piap_arm as piap120;

    /// Every joint vector's own θ5 is a root of its branch function, on the branch its
    /// θ1 and θ2 + θ3 lie on.
    #[test]
    fn generating_theta5_is_a_root_of_its_branch() {
        let a = piap120();
        let cases = [
            [0.4, 0.3, 0.2, 1.0, 0.8, -0.6],
            [-2.0, -1.1, 2.4, 3.0, -2.9, 0.3],
            [1.0, 0.5, -0.7, -1.2, 3.1, 2.0],
            [0.1, -0.2, 0.3, 0.4, 0.5, 0.6],
        ];
        for (i, th) in cases.iter().enumerate() {
            let (f, _) = dk(&a, th);
            let tg = Target::new(&a, &f);
            let (lam, mu) = (libm::cos(th[4] / 2.0), libm::sin(th[4] / 2.0));
            let mut best = f64::INFINITY;
            for b in branches(&a, &tg, lam, mu).unwrap() {
                for pm in [1.0, -1.0] {
                    let q = arm_angles(&b, lam, pm);
                    let (e, emag) = phi_residual(&a, &b, pm);
                    let d = (0..3).fold(0.0f64, |m, i| m.max(crate::frame::ang_dist(q[i], th[i])));
                    if d < 1e-9 {
                        best = best.min(libm::fabs(e) / emag);
                    }
                }
            }
            assert!(best < 1e-12, "case {i}: relative e = {best}");
        }
    }
}
