//! Inverse kinematics of the PIAP arm: the report's two-level iteration, accelerated.
//!
//! The unknown is the wrist point W (on axis 4, mm). One outer iteration is the report's
//! fig. 3 loop: θ1..θ3 in closed form from W (level 1), θ4..θ6 in closed form from the
//! orientation `R3_6 = R0_3ᵀ·R` (level 2), and from those the wrist point `g(W)` that the
//! eccentric axis 5 implies. A solution is a fixed point `g(W) = W`, and `|g(W) − W|` is
//! exactly the flange position error `|P0 − P|` of the angles that W gives.
//!
//! Plain fixed-point iteration converges linearly (|g'| ≈ L6/L5). Broyden's method on the
//! residual `F(W) = g(W) − W`, started from the plain step (`H0 = −I`), converges
//! superlinearly at the cost of one evaluation of g per outer iteration; see
//! `docs/kinematics.md` for the measured counts. The iteration count is bounded by
//! `MAX_ITER`. Everything is deterministic: no randomness, no restarts.
//!
//! One evaluation of g needs four square roots and no trigonometric function: the angles
//! are formed with `atan2` once, after convergence.

use core::f64::consts::PI;

use crate::dk::{flange_from_wrist, r03, Arm, ArmSinCos};
use crate::error::TransErr;
use crate::frame::{ang_dist, mat_tmul, mat_vec, normalise, Frame, Mat3, Vec3};

/// Tolerances and bound of the IK, from case 34 of the slot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkParams {
    /// Stop when the flange position error is at most this (mm).
    pub tol_pos: f64,
    /// |sin θ5| at or below which θ4 keeps its old value (dimensionless).
    pub eps_wrist: f64,
    /// Distance of W from axis 1 at or below which θ1 keeps its old value (mm).
    pub eps_axis1: f64,
    /// Distance of W from axis 2 at or below which the call fails with code 4 (mm).
    pub eps_axis2: f64,
    /// Reach tolerance on the elbow sine at the stretched arm (dimensionless).
    pub eps_stretched: f64,
    /// Reach tolerance on the elbow sine at the folded arm (dimensionless).
    pub eps_folded: f64,
    /// Bound on the outer iterations.
    pub max_iter: i16,
}

/// A converged solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolution {
    /// DH joint variables θ1..θ6 (rad), not yet unwrapped to the old values.
    pub theta: [f64; 6],
    /// Outer iterations used (evaluations of g), 1..=`max_iter`.
    pub iterations: i16,
    /// The final flange position error (mm).
    pub error: f64,
}

/// Branch signs, chosen once from the old values and then kept.
#[derive(Clone, Copy, Debug)]
struct Branches {
    /// +1: W in front of axis 1 (ρ > 0); −1: behind.
    shoulder: f64,
    /// Sign of cos(θ3 + γ).
    elbow: f64,
    /// Sign of sin θ5.
    wrist: f64,
}

/// What one evaluation of g produced.
#[derive(Clone, Copy, Debug)]
struct Eval {
    /// g(W).
    w_next: Vec3,
    /// The wrist point the arm angles reach: W, or W moved onto the reach limit.
    w_arm: Vec3,
    /// sin/cos θ1 and whether θ1 was kept (W on axis 1).
    s1: f64,
    c1: f64,
    /// sin/cos θ2.
    s2: f64,
    c2: f64,
    /// Elbow sine and cosine of θ3 + γ.
    k: f64,
    ck: f64,
    /// The wrist part of `R3_6`, and sin/cos of θ4, θ5.
    m: Mat3,
    s4: f64,
    c4: f64,
    s5: f64,
    c5: f64,
    wrist_singular: bool,
    /// Set when W was beyond reach (code 2) or inside the inner limit (code 3) and clamped.
    reach: Option<TransErr>,
}

/// Everything the evaluations share.
struct Problem<'a> {
    arm: &'a Arm,
    par: &'a IkParams,
    /// Flange target.
    target: &'a Frame,
    /// Old θ1..θ6 (rad).
    old: &'a [f64; 6],
    /// sin/cos of old θ1 and θ4, used where those are kept.
    s1_old: f64,
    c1_old: f64,
    s4_old: f64,
    c4_old: f64,
}

impl Problem<'_> {
    /// g(W) with the given branches.
    fn eval(&self, w: &Vec3, br: &Branches) -> Result<Eval, TransErr> {
        let arm = self.arm;
        // Level 1: θ1 from W's x/y.
        let rxy = libm::sqrt(w[0] * w[0] + w[1] * w[1]);
        let (s1, c1, rho);
        if rxy <= self.par.eps_axis1 {
            s1 = self.s1_old;
            c1 = self.c1_old;
            rho = -w[0] * s1 + w[1] * c1;
        } else {
            s1 = -br.shoulder * w[0] / rxy;
            c1 = br.shoulder * w[1] / rxy;
            rho = br.shoulder * rxy;
        }
        // θ2, θ3 from W's height and distance from axis 2 (planar two-link).
        let r = rho - arm.l3;
        let h = w[2] - arm.l1;
        let dq = r * r + h * h;
        if libm::sqrt(dq) <= self.par.eps_axis2 {
            return Err(TransErr::ShoulderSingular);
        }
        let mut k = (dq - arm.l2 * arm.l2 - arm.l56 * arm.l56) / (2.0 * arm.l2 * arm.l56);
        let mut reach = None;
        if k > 1.0 {
            if k - 1.0 > self.par.eps_stretched {
                reach = Some(TransErr::OutOfReach);
            }
            k = 1.0;
        } else if k < -1.0 {
            if -1.0 - k > self.par.eps_folded {
                reach = Some(TransErr::InsideInnerLimit);
            }
            k = -1.0;
        }
        let ck = br.elbow * libm::sqrt(1.0 - k * k);
        // q = (0, L2) + Rot(θ3)·(L5, L4) = (L56·cos(θ3+γ), L2 + L56·sin(θ3+γ)); Rot(θ2)·q = (r, h).
        let qx = arm.l56 * ck;
        let qy = arm.l2 + arm.l56 * k;
        let qq = qx * qx + qy * qy;
        // |q| = |(r, h)| unless the reach was clamped; then W_arm lies on the reach limit.
        let (den, w_arm) = if reach.is_none() && k.abs() < 1.0 {
            (qq, *w)
        } else {
            let scale = libm::sqrt(qq / dq);
            let o1 = [-arm.l3 * s1, arm.l3 * c1, arm.l1];
            (
                libm::sqrt(qq * dq),
                [
                    o1[0] + (w[0] - o1[0]) * scale,
                    o1[1] + (w[1] - o1[1]) * scale,
                    o1[2] + (w[2] - o1[2]) * scale,
                ],
            )
        };
        let c2 = (qx * r + qy * h) / den;
        let s2 = (qx * h - qy * r) / den;
        // θ3 = (θ3 + γ) − γ.
        let (sg, cg) = (arm.l4 / arm.l56, arm.l5 / arm.l56);
        let c3 = ck * cg + k * sg;
        let s3 = k * cg - ck * sg;
        let a = ArmSinCos {
            s1,
            c1,
            s2,
            c2,
            s23: s2 * c3 + c2 * s3,
            c23: c2 * c3 - s2 * s3,
        };
        let r0_3 = r03(&a);
        // Level 2: the wrist from R3_6 = R0_3ᵀ·R.
        let m = mat_tmul(&r0_3, &self.target.r);
        let sabs = libm::sqrt(m[0][2] * m[0][2] + m[1][2] * m[1][2]);
        let s5 = br.wrist * sabs;
        let c5 = m[2][2];
        let (s4, c4, wrist_singular) = if sabs <= self.par.eps_wrist {
            (self.s4_old, self.c4_old, true)
        } else {
            (m[0][2] / s5, -m[1][2] / s5, false)
        };
        // The wrist point the eccentric axis 5 implies.
        let p3 = flange_from_wrist(arm, s4, c4, s5, c5);
        let d = mat_vec(&r0_3, &p3);
        let p = &self.target.p;
        let w_next = [p[0] - d[0], p[1] - d[1], p[2] - d[2]];
        Ok(Eval {
            w_next,
            w_arm,
            s1,
            c1,
            s2,
            c2,
            k,
            ck,
            m,
            s4,
            c4,
            s5,
            c5,
            wrist_singular,
            reach,
        })
    }

    /// θ1..θ6 (rad) from a converged evaluation.
    fn angles(&self, e: &Eval, axis1_kept: bool) -> [f64; 6] {
        let t1 = if axis1_kept {
            self.old[0]
        } else {
            libm::atan2(e.s1, e.c1)
        };
        let t2 = libm::atan2(e.s2, e.c2);
        let t3 = libm::atan2(e.k, e.ck) - self.arm.gamma;
        let t5 = libm::atan2(e.s5, e.c5);
        let (t4, t6);
        if e.wrist_singular {
            t4 = self.old[3];
            // Rz(θ6) = R3_5ᵀ·M, first column: c6 = x5·M₁, s6 = y5·M₁.
            let c6 = -e.s4 * e.c5 * e.m[0][0] + e.c4 * e.c5 * e.m[1][0] + e.s5 * e.m[2][0];
            let s6 = -e.c4 * e.m[0][0] - e.s4 * e.m[1][0];
            t6 = libm::atan2(s6, c6);
        } else {
            t4 = libm::atan2(e.s4, e.c4);
            t6 = libm::atan2(-e.m[2][1] * e.s5, e.m[2][0] * e.s5);
        }
        [t1, t2, t3, t4, t5, t6]
    }
}

/// `sqrt(x·x)` of a 3-vector (mm).
#[inline]
fn norm(v: &Vec3) -> f64 {
    libm::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
}

/// debug
pub static DEBUG: core::sync::atomic::AtomicBool = core::sync::atomic::AtomicBool::new(false);
/// Solves the IK for the flange frame `target` (robot-foot frame), starting from and
/// choosing every branch nearest to the old DH joint variables `old` (rad).
///
/// Errors: code 2 (beyond reach), 3 (inside the inner limit), 4 (W on axis 2), 6 (no
/// convergence within `max_iter`).
pub fn solve(
    arm: &Arm,
    par: &IkParams,
    target: &Frame,
    old: &[f64; 6],
) -> Result<IkSolution, TransErr> {
    let pr = Problem {
        arm,
        par,
        target,
        old,
        s1_old: libm::sin(old[0]),
        c1_old: libm::cos(old[0]),
        s4_old: libm::sin(old[3]),
        c4_old: libm::cos(old[3]),
    };
    // Step 1 of the report: W from the current θ4..θ6.
    let (s5o, c5o) = (libm::sin(old[4]), libm::cos(old[4]));
    let (s6o, c6o) = (libm::sin(old[5]), libm::cos(old[5]));
    let r36_old = crate::dk::r36(pr.s4_old, pr.c4_old, s5o, c5o, s6o, c6o);
    let p3_old = flange_from_wrist(arm, pr.s4_old, pr.c4_old, s5o, c5o);
    // Flange offset in the flange frame, then in the base frame.
    let v6 = crate::frame::mat_vec(&crate::frame::transpose(&r36_old), &p3_old);
    let v0 = mat_vec(&target.r, &v6);
    let mut w = [
        target.p[0] - v0[0],
        target.p[1] - v0[1],
        target.p[2] - v0[2],
    ];

    // Quick reject: every wrist point lies within R_WRIST of the flange; if even the nearest
    // shoulder position is out of reach of that whole ball, no configuration reaches it.
    let pxy = libm::sqrt(target.p[0] * target.p[0] + target.p[1] * target.p[1]);
    let dz = target.p[2] - arm.l1;
    let dmin = libm::sqrt((pxy - arm.l3) * (pxy - arm.l3) + dz * dz);
    if dmin - arm.r_wrist() > (arm.l2 + arm.l56) * (1.0 + par.eps_stretched) {
        return Err(TransErr::OutOfReach);
    }

    let br = choose_branches(&pr, &w);
    let mut h: Mat3 = MINUS_I;
    let mut prev: Option<(Vec3, Vec3, f64)> = None;
    let mut last_reach = None;
    for it in 1..=par.max_iter {
        let e = pr.eval(&w, &br)?;
        let f = sub(&e.w_next, &w);
        // The flange error of these angles: g(W) minus the wrist point the arm reaches.
        let err = norm(&sub(&e.w_next, &e.w_arm));
        last_reach = e.reach;
        if err <= par.tol_pos {
            let rxy = libm::sqrt(w[0] * w[0] + w[1] * w[1]);
            return Ok(IkSolution {
                theta: pr.angles(&e, rxy <= par.eps_axis1),
                iterations: it,
                error: err,
            });
        }
        if !err.is_finite() {
            break;
        }
        match prev {
            Some((w_prev, f_prev, err_prev)) if err < err_prev => {
                broyden_update(&mut h, &w_prev, &f_prev, &w, &f)
            }
            // First step, or the secant model misled the step: a fresh Jacobian.
            _ => h = pr.inverse_jacobian(&w, &f, &br).unwrap_or(MINUS_I),
        }
        prev = Some((w, f, err));
        // Newton step: W <- W - H·F.
        let d = mat_vec(&h, &f);
        w = sub(&w, &d);
    }
    Err(last_reach.unwrap_or(TransErr::NotConverged))
}

/// `-I`: the inverse Jacobian of F when g is taken as constant (the plain fixed-point step).
const MINUS_I: Mat3 = [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];

/// Forward-difference step for the Jacobian of F (mm).
pub const FD_STEP_MM: f64 = 1e-4;

/// `a - b`.
#[inline]
fn sub(a: &Vec3, b: &Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The inverse of `m`, or `None` when it is numerically singular.
fn inverse3(m: &Mat3) -> Option<Mat3> {
    let c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    let c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    let c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    let det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    let scale = m
        .iter()
        .flatten()
        .fold(0.0, |a: f64, x| a.max(libm::fabs(*x)));
    if !(libm::fabs(det) > 1e-12 * scale * scale * scale) {
        return None;
    }
    let inv = 1.0 / det;
    Some([
        [
            c00 * inv,
            (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * inv,
            (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * inv,
        ],
        [
            c01 * inv,
            (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * inv,
            (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * inv,
        ],
        [
            c02 * inv,
            (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * inv,
            (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * inv,
        ],
    ])
}

impl Problem<'_> {
    /// The inverse of dF/dW at `w` by forward differences (three evaluations of g).
    fn inverse_jacobian(&self, w: &Vec3, f: &Vec3, br: &Branches) -> Option<Mat3> {
        let mut j = [[0.0; 3]; 3];
        for c in 0..3 {
            let mut wc = *w;
            wc[c] += FD_STEP_MM;
            let e = self.eval(&wc, br).ok()?;
            let fc = sub(&e.w_next, &wc);
            for r in 0..3 {
                j[r][c] = (fc[r] - f[r]) / FD_STEP_MM;
            }
        }
        inverse3(&j)
    }
}

/// Broyden's "good" update of the inverse Jacobian estimate `h` (Sherman–Morrison form).
fn broyden_update(h: &mut Mat3, w0: &Vec3, f0: &Vec3, w1: &Vec3, f1: &Vec3) {
    let s = [w1[0] - w0[0], w1[1] - w0[1], w1[2] - w0[2]];
    let y = [f1[0] - f0[0], f1[1] - f0[1], f1[2] - f0[2]];
    let hy = mat_vec(h, &y);
    // sᵀH
    let sh = [
        s[0] * h[0][0] + s[1] * h[1][0] + s[2] * h[2][0],
        s[0] * h[0][1] + s[1] * h[1][1] + s[2] * h[2][1],
        s[0] * h[0][2] + s[1] * h[1][2] + s[2] * h[2][2],
    ];
    let den = sh[0] * y[0] + sh[1] * y[1] + sh[2] * y[2];
    let ss = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
    if !(libm::fabs(den) > 1e-12 * ss) {
        *h = [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
        return;
    }
    let u = [
        (s[0] - hy[0]) / den,
        (s[1] - hy[1]) / den,
        (s[2] - hy[2]) / den,
    ];
    for (i, row) in h.iter_mut().enumerate() {
        for (j, e) in row.iter_mut().enumerate() {
            *e += u[i] * sh[j];
        }
    }
}

/// The branches nearest the old values, from the first wrist-point estimate.
fn choose_branches(pr: &Problem<'_>, w: &Vec3) -> Branches {
    let old = pr.old;
    // Axis 1: front (θ1 = atan2(−Wx, Wy)) or back (that + π), whichever is nearer old θ1.
    let t1_front = libm::atan2(-w[0], w[1]);
    let shoulder = if ang_dist(t1_front, old[0]) <= PI / 2.0 {
        1.0
    } else {
        -1.0
    };
    // Elbow: θ3 = atan2(K, ±sqrt(1−K²)) − γ, whichever is nearer old θ3.
    let elbow = {
        let probe = Branches {
            shoulder,
            elbow: 1.0,
            wrist: 1.0,
        };
        match pr.eval(w, &probe) {
            Ok(e) => {
                let ta = libm::atan2(e.k, e.ck) - pr.arm.gamma;
                let tb = libm::atan2(e.k, -e.ck) - pr.arm.gamma;
                if ang_dist(ta, old[2]) <= ang_dist(tb, old[2]) {
                    1.0
                } else {
                    -1.0
                }
            }
            Err(_) => 1.0,
        }
    };
    // Wrist flip: (θ4, θ5, θ6) or (θ4 + π, −θ5, θ6 + π), whichever is nearer in sum.
    let wrist = {
        let probe = Branches {
            shoulder,
            elbow,
            wrist: 1.0,
        };
        match pr.eval(w, &probe) {
            Ok(e) if !e.wrist_singular => {
                let t4 = libm::atan2(e.s4, e.c4);
                let t5 = libm::atan2(e.s5, e.c5);
                let t6 = libm::atan2(-e.m[2][1], e.m[2][0]);
                let plus = ang_dist(t4, old[3]) + ang_dist(t5, old[4]) + ang_dist(t6, old[5]);
                let minus =
                    ang_dist(t4 + PI, old[3]) + ang_dist(-t5, old[4]) + ang_dist(t6 + PI, old[5]);
                if plus <= minus {
                    1.0
                } else {
                    -1.0
                }
            }
            _ => {
                if normalise(old[4]) >= 0.0 {
                    1.0
                } else {
                    -1.0
                }
            }
        }
    };
    Branches {
        shoulder,
        elbow,
        wrist,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dk::dk;
    use crate::layout::TARM_L;

    fn arm() -> Arm {
        Arm::new(&TARM_L {
            L1: 450.0,
            L2: 1150.0,
            L3: 350.0,
            L4: 41.0,
            L5: 1200.0,
            L6: 120.0,
            L7: 80.0,
            L8: 0.0,
        })
    }
    fn par() -> IkParams {
        IkParams {
            tol_pos: 1e-9,
            eps_wrist: 1e-14,
            eps_axis1: 1e-11,
            eps_axis2: 1e-6,
            eps_stretched: 1e-12,
            eps_folded: 1e-12,
            max_iter: 30,
        }
    }

    #[test]
    fn recovers_a_pose_from_distant_old_values() {
        let a = arm();
        let th = [0.4, 0.3, 0.2, 1.0, 0.8, -0.6];
        let (f, _) = dk(&a, &th);
        let old = [0.3, 0.2, 0.3, 0.8, 0.6, -0.4];
        let sol = solve(&a, &par(), &f, &old).unwrap();
        for i in 0..6 {
            assert!(
                (sol.theta[i] - th[i]).abs() < 1e-9,
                "axis {}: {} vs {}",
                i + 1,
                sol.theta[i],
                th[i]
            );
        }
        assert!(sol.iterations <= 8, "{} iterations", sol.iterations);
    }

    #[test]
    fn far_target_is_code_2() {
        let a = arm();
        let f = Frame {
            r: crate::frame::MAT3_IDENTITY,
            p: [5000.0, 0.0, 0.0],
        };
        assert_eq!(solve(&a, &par(), &f, &[0.0; 6]), Err(TransErr::OutOfReach));
    }
}
