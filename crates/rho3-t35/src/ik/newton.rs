//! Inverse kinematics of the PIAP arm: the report's two-level method, made exact and fast.
//!
//! 1. **Start (the report's step 1).** The wrist point W (on axis 4) is computed from the
//!    target with the old θ4..θ6, and θ1..θ3 follow from W in closed form, each branch
//!    (axis 1 front/back, elbow) chosen nearest the old values.
//! 2. **Level 2 (the report's step 2).** For given θ1..θ3, θ4..θ6 follow from the orientation
//!    `R3_6 = R0_3ᵀ·R` in closed form, the wrist flip chosen nearest the old values. The
//!    orientation is then exact by construction.
//! 3. **Correction.** What is left is the position residual of the arm angles,
//!    `F(θ1..θ3) = P0 − P`: the flange position of (θ1..θ3 with their level-2 wrist) minus the
//!    target. It is driven to zero by Newton's method on θ1..θ3, with the 3×3 Jacobian formed
//!    by forward differences along exact joint rotations (no trigonometry) and solved as
//!    damped least squares, so that a rank-deficient Jacobian (W on axis 1 with L6 = 0) keeps
//!    the undetermined angle at its old value. Steps are limited to [`MAX_STEP_RAD`].
//!
//! The report's plain alternation of steps 1 and 2 converges only linearly and diverges near
//! the stretched arm and near axis 1, where the closed-form arm angles are ill-conditioned;
//! the residual in θ1..θ3 stays well-conditioned there. The outer iterations (evaluations of
//! F) are bounded by `MAX_ITER`; `docs/kinematics.md` gives the measured distribution.
//! Everything is deterministic: no randomness, no restarts, a fixed operation order.
//!
//! The same Newton iteration, with the wrist flip held fixed, polishes every root that
//! [`super::all`] isolates.

use core::f64::consts::PI;

use super::Limits;
use crate::dk::{flange_from_wrist, r03, wrist_point, ArmModel, ArmSinCos};
use crate::error::TransErr;
use crate::frame::{ang_dist, mat_mul, mat_tmul, mat_tvec, mat_vec, Frame, Mat3, Vec3};

/// A converged solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolution {
    /// DH joint variables θ1..θ6 (rad), not yet unwrapped to the old values.
    pub theta: [f64; 6],
    /// Outer iterations used (evaluations of the residual), 1..=`max_iter`.
    pub iterations: i16,
    /// The final flange position error (mm).
    pub error: f64,
    /// Forward-difference Jacobian (mm/rad) of the position residual in θ1..θ3 from the
    /// last Newton step, taken at arm angles `jac_dist` (rad, Euclidean) from the solution.
    pub jac: Mat3,
    /// See `jac`; infinite when the start met the tolerance without a step.
    pub jac_dist: f64,
    /// The wrist flip (sign of sin θ5) `jac` was formed with.
    pub jac_flip: f64,
    /// `jac` is the analytic Jacobian (else a difference one, in the singular band).
    pub jac_analytic: bool,
    /// sin θ5 and cos θ5 of the solution's wrist.
    pub sc5: (f64, f64),
    /// |ρ| of the solution: the wrist point's horizontal distance from axis 1 (mm).
    pub rho: f64,
}

/// Forward-difference step of the Jacobian: 2⁻²³ rad.
pub const FD_STEP_RAD: f64 = 1.1920928955078125e-07;
/// `sin(FD_STEP_RAD)`, written out so that no trigonometry runs per Jacobian.
const FD_SIN: f64 = 1.1920928955078097e-07;
/// `cos(FD_STEP_RAD)`.
const FD_COS: f64 = 0.9999999999999929;
/// Largest flange position error of the old axes for which the IK starts from them rather
/// than from the closed-form arm angles (mm). The start costs no outer iteration of its own.
pub const START_OLD_MAX_MM: f64 = 100.0;
/// Largest change of any of θ1..θ3 in one Newton step (rad).
pub const MAX_STEP_RAD: f64 = 0.1;
/// Damping of the least-squares solve, relative to the largest column norm of the Jacobian
/// (dimensionless). Small enough not to slow Newton on a regular Jacobian (its effect is
/// (1e-10·cond)² relative), large enough to make a rank-deficient one solvable.
pub const DLS_LAMBDA_REL: f64 = 1e-10;

/// The level-2 result for one set of arm angles.
#[derive(Clone, Copy, Debug)]
struct Wrist {
    /// `R3_6 = R0_3ᵀ·R`.
    m: Mat3,
    /// Sign of sin θ5.
    sign: f64,
    s4: f64,
    c4: f64,
    s5: f64,
    c5: f64,
    /// |sin θ5| ≤ `eps_wrist`: θ4 kept at its old value.
    singular: bool,
    /// Flange origin minus W, in the robot-foot frame (mm).
    u: Vec3,
}

/// One evaluation of the residual.
#[derive(Clone, Copy, Debug)]
struct Eval {
    /// Wrist point of the arm angles (mm).
    w: Vec3,
    r03: Mat3,
    wr: Wrist,
    /// Flange position error `P0 − P` (mm).
    f: Vec3,
}

/// Everything the evaluations share.
pub(crate) struct Problem<'a> {
    arm: &'a ArmModel,
    par: &'a Limits,
    target: &'a Frame,
    /// Old θ1..θ6 (rad).
    old: &'a [f64; 6],
    /// The wrist flip (sign of sin θ5) held fixed, or `None`: the one nearest the old values.
    flip: Option<f64>,
    /// sin/cos of the old θ4, θ5, θ6.
    s4_old: f64,
    c4_old: f64,
    s5_old: f64,
    c5_old: f64,
    s6_old: f64,
    c6_old: f64,
}

#[inline]
fn sub(a: &Vec3, b: &Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline]
fn add(a: &Vec3, b: &Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

#[inline]
fn cross(a: &Vec3, b: &Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[inline]
fn norm(v: &Vec3) -> f64 {
    libm::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
}

/// Rotation by the angle with sine `s` and cosine `c` about the unit axis `k` (Rodrigues).
fn rot_axis(k: &Vec3, s: f64, c: f64) -> Mat3 {
    let v = 1.0 - c;
    [
        [
            c + k[0] * k[0] * v,
            k[0] * k[1] * v - k[2] * s,
            k[0] * k[2] * v + k[1] * s,
        ],
        [
            k[1] * k[0] * v + k[2] * s,
            c + k[1] * k[1] * v,
            k[1] * k[2] * v - k[0] * s,
        ],
        [
            k[2] * k[0] * v - k[1] * s,
            k[2] * k[1] * v + k[0] * s,
            c + k[2] * k[2] * v,
        ],
    ]
}

impl<'a> Problem<'a> {
    /// The problem of reaching `target` from the old DH joint variables `old` (rad), with the
    /// wrist flip `flip` held fixed (`Some(±1.0)`) or chosen nearest the old values (`None`).
    pub(crate) fn new(
        arm: &'a ArmModel,
        par: &'a Limits,
        target: &'a Frame,
        old: &'a [f64; 6],
        flip: Option<f64>,
    ) -> Problem<'a> {
        let (s4_old, c4_old) = libm::sincos(old[3]);
        // sincos gives sin and cos bit for bit (libm), so solve needs no second call.
        let (s5_old, c5_old) = libm::sincos(old[4]);
        let (s6_old, c6_old) = libm::sincos(old[5]);
        Problem {
            arm,
            par,
            target,
            old,
            flip,
            s4_old,
            c4_old,
            s5_old,
            c5_old,
            s6_old,
            c6_old,
        }
    }
}

impl Problem<'_> {
    /// The wrist flip nearest the old θ4..θ6 for `m = R3_6`: the sign of sin θ5 whose
    /// (θ4, θ5, θ6) minimise Σ (1 − cos Δθ) against the old values. Of the two flips,
    /// (θ4, θ5, θ6) and (θ4 + π, −θ5, θ6 + π), the first is nearer exactly when
    /// cos Δθ4 + cos Δθ6 + sin θ5·sin θ5_old ≥ 0, which needs no trigonometry.
    fn wrist_sign(&self, m: &Mat3, sabs: f64) -> f64 {
        if sabs <= self.par.eps_wrist {
            return if self.s5_old >= 0.0 { 1.0 } else { -1.0 };
        }
        let (s4, c4) = (m[0][2] / sabs, -m[1][2] / sabs);
        let (s6, c6) = (-m[2][1] / sabs, m[2][0] / sabs);
        let score = s4 * self.s4_old
            + c4 * self.c4_old
            + s6 * self.s6_old
            + c6 * self.c6_old
            + sabs * self.s5_old;
        if score >= 0.0 {
            1.0
        } else {
            -1.0
        }
    }

    /// Level 2: the wrist for the frame-3 orientation `r0_3`; the flip is `sign`, or the one
    /// nearest the old values when `None`.
    #[inline(always)] // hot path: out of line it costs 13 % more instructions (callgrind)
    fn wrist(&self, r0_3: &Mat3, sign: Option<f64>) -> Wrist {
        let m = mat_tmul(r0_3, &self.target.r);
        let sabs = libm::sqrt(m[0][2] * m[0][2] + m[1][2] * m[1][2]);
        let sign = match sign {
            Some(x) => x,
            None => self.wrist_sign(&m, sabs),
        };
        let s5 = sign * sabs;
        let c5 = m[2][2];
        let (s4, c4, singular) = if sabs <= self.par.eps_wrist {
            (self.s4_old, self.c4_old, true)
        } else {
            (m[0][2] / s5, -m[1][2] / s5, false)
        };
        // Flange minus W in frame 3. For θ5 within ±90° it is written with m13 = s4·s5 and
        // m23 = −c4·s5 and tan(θ5/2) = s5/(1 + c5), so it does not depend on how θ4 is
        // chosen and stays continuous into the singular band (where θ4 is the old value).
        let p3 = if c5 >= 0.0 {
            let arm = self.arm;
            let k = arm.l7 - arm.l6 * s5 / (1.0 + c5);
            [m[0][2] * k, m[1][2] * k, arm.l7 * c5 - arm.l6 * s5]
        } else {
            flange_from_wrist(self.arm, s4, c4, s5, c5)
        };
        let u = mat_vec(r0_3, &p3);
        Wrist {
            m,
            sign,
            s4,
            c4,
            s5,
            c5,
            singular,
            u,
        }
    }

    /// The residual for arm angles given by their sines and cosines.
    #[inline(always)] // hot path: out of line it costs 13 % more instructions (callgrind)
    fn eval(&self, a: &ArmSinCos) -> Eval {
        let w = wrist_point(self.arm, a);
        let r0_3 = r03(a);
        let wr = self.wrist(&r0_3, self.flip);
        let f = sub(&add(&w, &wr.u), &self.target.p);
        Eval {
            w,
            r03: r0_3,
            wr,
            f,
        }
    }

    /// The residual after turning joint `axis` (0..3) by [`FD_STEP_RAD`] from `e`.
    #[inline(always)] // hot path: out of line it costs 13 % more instructions (callgrind)
    fn eval_turned(&self, e: &Eval, a: &ArmSinCos, axis: usize) -> Vec3 {
        let (k, o) = self.joint_axis(a, axis);
        let rot = rot_axis(&k, FD_SIN, FD_COS);
        let w = add(&o, &mat_vec(&rot, &sub(&e.w, &o)));
        let wr = self.wrist(&mat_mul(&rot, &e.r03), Some(e.wr.sign));
        sub(&add(&w, &wr.u), &self.target.p)
    }

    /// The axis (unit direction, a point on it) of arm joint `axis` (0..3) at `a`.
    #[inline(always)]
    fn joint_axis(&self, a: &ArmSinCos, axis: usize) -> (Vec3, Vec3) {
        let arm = self.arm;
        match axis {
            0 => ([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]),
            1 => ([a.c1, a.s1, 0.0], [-arm.l3 * a.s1, arm.l3 * a.c1, arm.l1]),
            _ => (
                [a.c1, a.s1, 0.0],
                [
                    -arm.l3 * a.s1 + arm.l2 * a.s1 * a.s2,
                    arm.l3 * a.c1 - arm.l2 * a.c1 * a.s2,
                    arm.l1 + arm.l2 * a.c2,
                ],
            ),
        }
    }

    /// The Jacobian of the residual in θ1..θ3 (mm/rad) at `e`, analytically: with the
    /// wrist re-solved for the fixed target orientation, the flange sits at
    /// `u = −L6·τ·(z3 + z6) + L7·z6` from W (τ = tan(θ5/2), cos θ5 = z3·z6), so turning arm
    /// joint i about its axis `k` through `o` moves it by
    /// `k × (W − o) − L6·(τ̇·(z3 + z6) + τ·k × z3)`, `τ̇ = −(1 + τ²)/(2·sin θ5)·(k × z3)·z6`.
    /// `None` in the singular band, where θ4 is held and the difference Jacobian is used.
    #[inline(always)] // hot path
    fn jacobian_analytic(&self, e: &Eval, a: &ArmSinCos) -> Option<Mat3> {
        let wr = &e.wr;
        if wr.singular {
            return None;
        }
        let z3 = [e.r03[0][2], e.r03[1][2], e.r03[2][2]];
        let r = &self.target.r;
        let z6 = [r[0][2], r[1][2], r[2][2]];
        let tau = if wr.c5 >= 0.0 {
            wr.s5 / (1.0 + wr.c5)
        } else {
            (1.0 - wr.c5) / wr.s5
        };
        let g = (1.0 + tau * tau) / (2.0 * wr.s5);
        let zs = add(&z3, &z6);
        let l6 = self.arm.l6;
        let mut j = [[0.0; 3]; 3];
        for c in 0..3 {
            let (k, o) = self.joint_axis(a, c);
            let kz = cross(&k, &z3);
            let dtau = -g * (kz[0] * z6[0] + kz[1] * z6[1] + kz[2] * z6[2]);
            let kw = cross(&k, &sub(&e.w, &o));
            for (row, jr) in j.iter_mut().enumerate() {
                jr[c] = kw[row] - l6 * (dtau * zs[row] + tau * kz[row]);
            }
        }
        Some(j)
    }

    /// The forward-difference Jacobian of the residual at `e` (mm/rad).
    fn jacobian_fd(&self, e: &Eval, a: &ArmSinCos) -> Mat3 {
        let mut j = [[0.0; 3]; 3];
        for c in 0..3 {
            let fc = self.eval_turned(e, a, c);
            for (r, row) in j.iter_mut().enumerate() {
                row[c] = (fc[r] - e.f[r]) / FD_STEP_RAD;
            }
        }
        j
    }

    /// The Newton step for θ1..θ3 at `e`: damped least squares on the Jacobian (analytic,
    /// or by differences in the singular band).
    #[inline(always)] // hot path: out of line it costs 13 % more instructions (callgrind)
    fn step(&self, e: &Eval, a: &ArmSinCos) -> ([f64; 3], Mat3, bool) {
        let (j, analytic) = self.jacobian(e, a);
        let mut d = solve_dls(&j, &[-e.f[0], -e.f[1], -e.f[2]]);
        let big = libm::fabs(d[0]).max(libm::fabs(d[1])).max(libm::fabs(d[2]));
        if big > MAX_STEP_RAD {
            let s = MAX_STEP_RAD / big;
            d = [d[0] * s, d[1] * s, d[2] * s];
        }
        (d, j, analytic)
    }

    /// The Jacobian of the position residual at arm angles `q` (rad), as Newton forms it,
    /// and whether it is the analytic one.
    pub(crate) fn jacobian_at(&self, q: &[f64; 3]) -> (Mat3, bool) {
        let a = ArmSinCos::new(q[0], q[1], q[2]);
        self.jacobian(&self.eval(&a), &a)
    }

    /// The Jacobian at `e`: analytic, or by differences in the singular band; and which.
    #[inline(always)] // hot path
    fn jacobian(&self, e: &Eval, a: &ArmSinCos) -> (Mat3, bool) {
        match self.jacobian_analytic(e, a) {
            Some(j) => (j, true),
            None => (self.jacobian_fd(e, a), false),
        }
    }

    /// θ1..θ6 (rad) of a converged evaluation with arm angles `q`.
    ///
    /// θ6 is solved for the θ4 and θ5 actually returned, `Rz(θ6) = R3_5(θ4, θ5)ᵀ·M`, so the
    /// orientation stays exact to rounding even where θ4 is ill-determined (θ5 near 0).
    fn angles(&self, q: &[f64; 3], wr: &Wrist) -> [f64; 6] {
        let t4 = if wr.singular {
            self.old[3]
        } else {
            libm::atan2(wr.s4, wr.c4)
        };
        let t5 = libm::atan2(wr.s5, wr.c5);
        let m = &wr.m;
        // First column of R3_5ᵀ·M: c6 = x5·M₁, s6 = y5·M₁.
        let c6 = -wr.s4 * wr.c5 * m[0][0] + wr.c4 * wr.c5 * m[1][0] + wr.s5 * m[2][0];
        let s6 = -wr.c4 * m[0][0] - wr.s4 * m[1][0];
        [q[0], q[1], q[2], t4, t5, libm::atan2(s6, c6)]
    }

    /// Where a failure lies: beyond reach (2), inside the inner limit (3), or neither (6),
    /// judged on the wrist point that the last wrist needs.
    fn classify_failure(&self, e: &Eval, a: &ArmSinCos) -> TransErr {
        let arm = self.arm;
        let need = sub(&self.target.p, &e.wr.u);
        let rho = -need[0] * a.s1 + need[1] * a.c1;
        let (r, h) = (rho - arm.l3, need[2] - arm.l1);
        let k = (r * r + h * h - arm.l2 * arm.l2 - arm.l56 * arm.l56) / (2.0 * arm.l2 * arm.l56);
        if k > 1.0 + self.par.eps_stretched {
            TransErr::OutOfReach
        } else if k < -1.0 - self.par.eps_folded {
            TransErr::InsideInnerLimit
        } else {
            TransErr::NotConverged
        }
    }
}

/// Solves `J·x = b` as `(JᵀJ + λ²I)·x = Jᵀb` by Cholesky, λ = [`DLS_LAMBDA_REL`]·max column norm.
fn solve_dls(j: &Mat3, b: &Vec3) -> Vec3 {
    let mut a = mat_tmul(j, j);
    let jb = [
        j[0][0] * b[0] + j[1][0] * b[1] + j[2][0] * b[2],
        j[0][1] * b[0] + j[1][1] * b[1] + j[2][1] * b[2],
        j[0][2] * b[0] + j[1][2] * b[1] + j[2][2] * b[2],
    ];
    let lam2 = DLS_LAMBDA_REL * DLS_LAMBDA_REL * a[0][0].max(a[1][1]).max(a[2][2]);
    for (i, row) in a.iter_mut().enumerate() {
        row[i] += lam2;
    }
    // Cholesky A = L·Lᵀ.
    let l00 = libm::sqrt(a[0][0]);
    let l10 = a[1][0] / l00;
    let l20 = a[2][0] / l00;
    let l11 = libm::sqrt(a[1][1] - l10 * l10);
    let l21 = (a[2][1] - l20 * l10) / l11;
    let l22 = libm::sqrt(a[2][2] - l20 * l20 - l21 * l21);
    let y0 = jb[0] / l00;
    let y1 = (jb[1] - l10 * y0) / l11;
    let y2 = (jb[2] - l20 * y0 - l21 * y1) / l22;
    let x2 = y2 / l22;
    let x1 = (y1 - l21 * x2) / l11;
    let x0 = (y0 - l10 * x1 - l20 * x2) / l00;
    [x0, x1, x2]
}

/// The closed-form arm angles for the wrist point `w` (level 1), with the shoulder and elbow
/// branches nearest the old θ1, θ3. `None` when W lies within `eps_axis2` of axis 2.
fn arm_from_wrist(
    arm: &ArmModel,
    par: &Limits,
    w: &Vec3,
    old: &[f64; 6],
) -> Option<([f64; 3], ArmSinCos)> {
    let rxy = libm::sqrt(w[0] * w[0] + w[1] * w[1]);
    let (t1, s1, c1, rho);
    if rxy <= par.eps_axis1 {
        t1 = old[0];
        s1 = libm::sin(t1);
        c1 = libm::cos(t1);
        rho = -w[0] * s1 + w[1] * c1;
    } else {
        let front = libm::atan2(-w[0], w[1]);
        if ang_dist(front, old[0]) <= PI / 2.0 {
            (t1, s1, c1, rho) = (front, -w[0] / rxy, w[1] / rxy, rxy);
        } else {
            (t1, s1, c1, rho) = (libm::atan2(w[0], -w[1]), w[0] / rxy, -w[1] / rxy, -rxy);
        }
    }
    let r = rho - arm.l3;
    let h = w[2] - arm.l1;
    let dq = r * r + h * h;
    let d = libm::sqrt(dq);
    if d <= par.eps_axis2 {
        return None;
    }
    // sin(θ3 + γ), clamped to the reach limits: a start beyond reach still gives angles.
    let k =
        ((dq - arm.l2 * arm.l2 - arm.l56 * arm.l56) / (2.0 * arm.l2 * arm.l56)).clamp(-1.0, 1.0);
    let root = libm::sqrt(1.0 - k * k);
    let ta = libm::atan2(k, root) - arm.gamma;
    let tb = libm::atan2(k, -root) - arm.gamma;
    let (t3, ck) = if ang_dist(ta, old[2]) <= ang_dist(tb, old[2]) {
        (ta, root)
    } else {
        (tb, -root)
    };
    // Rot(θ2)·q = (r, h)·|q|/D with q = (L56·cos(θ3+γ), L2 + L56·sin(θ3+γ)).
    let qx = arm.l56 * ck;
    let qy = arm.l2 + arm.l56 * k;
    let den = libm::sqrt(qx * qx + qy * qy) * d;
    let c2 = (qx * r + qy * h) / den;
    let s2 = (qx * h - qy * r) / den;
    let t2 = libm::atan2(s2, c2);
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
    Some(([t1, t2, t3], a))
}

/// Whether the old flange orientation `R0_3(old)·r36_old` is turned by more than 90° from
/// the target `R`, given `m = R0_3(old)ᵀ·R`: the trace of `r36_oldᵀ·m` (1 + 2·cos of the
/// angle) below 1. False for NaN.
fn far_turn(r36_old: &Mat3, m: &Mat3) -> bool {
    let mut tr = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            tr += r36_old[i][j] * m[i][j];
        }
    }
    tr < FAR_TURN_TRACE
}

/// RTRAN skips its fast path when the trace of `R_oldᵀ·R` is below this (dimensionless):
/// the old flange orientation more than 90° from the target's. Measured on piap120 with 5,000
/// poses each (`rtran_path`), the certificate held on 8 of the 1,608 calls beyond it with old
/// values within ±60° and on none of the 4,107 with old values anywhere; skipping saves the
/// fast path's Newton iterations, about 12 % of a fallback's instructions (callgrind).
pub const FAR_TURN_TRACE: f64 = 1.0;

/// The quick reject: every wrist point lies within L7 + 2·L6 of the flange; if even the
/// nearest shoulder position cannot reach that ball, nothing can.
pub(crate) fn beyond_reach(arm: &ArmModel, par: &Limits, target: &Frame) -> bool {
    let pxy = libm::sqrt(target.p[0] * target.p[0] + target.p[1] * target.p[1]);
    let dz = target.p[2] - arm.l1;
    let dmin = libm::sqrt((pxy - arm.l3) * (pxy - arm.l3) + dz * dz);
    dmin - arm.r_wrist() > (arm.l2 + arm.l56) * (1.0 + par.eps_stretched)
}

/// Solves the IK for the flange frame `target` (robot-foot frame), starting from, and
/// choosing every branch nearest to, the old DH joint variables `old` (rad).
///
/// Errors: code 2 (beyond reach), 3 (inside the inner limit), 4 (W on axis 2), 6 (no
/// convergence within `max_iter`).
pub fn solve(
    arm: &ArmModel,
    par: &Limits,
    target: &Frame,
    old: &[f64; 6],
) -> Result<IkSolution, TransErr> {
    solve_turn_limited(arm, par, target, old, false)
}

/// [`solve`], but when `skip_far_turn` gives up at once (code 6, no iteration) if the old
/// flange orientation is turned by more than 90° from the target's, where RTRAN's
/// certificate practically never holds (docs/kinematics.md) and every solution is computed
/// anyway.
pub(crate) fn solve_turn_limited(
    arm: &ArmModel,
    par: &Limits,
    target: &Frame,
    old: &[f64; 6],
    skip_far_turn: bool,
) -> Result<IkSolution, TransErr> {
    if beyond_reach(arm, par, target) {
        return Err(TransErr::OutOfReach);
    }
    let pr = Problem::new(arm, par, target, old, None);
    let (s4o, c4o) = (pr.s4_old, pr.c4_old);
    let (s5o, c5o) = (pr.s5_old, pr.c5_old);
    let (s6o, c6o) = (pr.s6_old, pr.c6_old);
    let r36_old = crate::dk::r36(s4o, c4o, s5o, c5o, s6o, c6o);
    // Start from the old arm angles when they are near the target: Newton then finds the
    // solution nearest to them even where two solutions lie close together (near the
    // stretched arm). Otherwise, or when that does not converge (within a few centimetres of
    // axis 1 the eccentric wrist makes θ1 ill-conditioned), start from the report's step 1:
    // W from the old wrist, then the arm in closed form with the branches nearest the old
    // values.
    let q_old = [old[0], old[1], old[2]];
    let a_old = ArmSinCos::new(old[0], old[1], old[2]);
    let e_old = pr.eval(&a_old);
    if skip_far_turn && far_turn(&r36_old, &e_old.wr.m) {
        return Err(TransErr::NotConverged);
    }
    let near = norm(&e_old.f) <= START_OLD_MAX_MM; // false for NaN too
    let mut used = 0;
    if near {
        match pr.newton(q_old, a_old, e_old, par.max_iter) {
            Err(TransErr::NotConverged) => used = par.max_iter,
            r => return r,
        }
    }
    // Flange minus W in the flange frame, then in the robot-foot frame.
    let v6 = mat_tvec(&r36_old, &flange_from_wrist(arm, s4o, c4o, s5o, c5o));
    let w0 = sub(&target.p, &mat_vec(&target.r, &v6));
    let r = match arm_from_wrist(arm, par, &w0, old) {
        Some((q, a)) => pr.newton(q, a, pr.eval(&a), par.max_iter),
        None if !near => pr.newton(q_old, a_old, e_old, par.max_iter),
        None => Err(TransErr::NotConverged),
    };
    r.map(|mut s| {
        s.iterations = s.iterations.saturating_add(used);
        s
    })
}

impl Problem<'_> {
    /// Newton's method from the arm angles `q` (rad), at most `max_iter` evaluations.
    pub(crate) fn newton_from(&self, q: [f64; 3], max_iter: i16) -> Result<IkSolution, TransErr> {
        let a = ArmSinCos::new(q[0], q[1], q[2]);
        self.newton(q, a, self.eval(&a), max_iter)
    }

    /// Newton's method on θ1..θ3 from `q` (sines and cosines `a`, residual `e`), at most
    /// `max_iter` evaluations of the residual, the given one included.
    fn newton(
        &self,
        mut q: [f64; 3],
        mut a: ArmSinCos,
        mut e: Eval,
        max_iter: i16,
    ) -> Result<IkSolution, TransErr> {
        let (arm, par) = (self.arm, self.par);
        let (mut jac, mut jac_dist, mut jac_flip) = ([[0.0; 3]; 3], f64::INFINITY, 0.0);
        let mut jac_analytic = false;
        for it in 1..=max_iter {
            let err = norm(&e.f);
            if err <= par.tol_pos {
                let o1 = [-arm.l3 * a.s1, arm.l3 * a.c1, arm.l1];
                if norm(&sub(&e.w, &o1)) <= par.eps_axis2 {
                    return Err(TransErr::ShoulderSingular);
                }
                return Ok(IkSolution {
                    theta: self.angles(&q, &e.wr),
                    iterations: it,
                    error: err,
                    jac,
                    jac_dist,
                    jac_flip,
                    jac_analytic,
                    sc5: (e.wr.s5, e.wr.c5),
                    rho: libm::fabs(-e.w[0] * a.s1 + e.w[1] * a.c1),
                });
            }
            if !err.is_finite() || it == max_iter {
                break;
            }
            let (d, j, analytic) = self.step(&e, &a);
            (jac, jac_dist, jac_flip, jac_analytic) = (j, norm(&d), e.wr.sign, analytic);
            q = [q[0] + d[0], q[1] + d[1], q[2] + d[2]];
            // Steps are at most MAX_STEP_RAD per angle: the sines and cosines follow by
            // angle addition, without libm.
            a = a
                .turned(&d)
                .unwrap_or_else(|| ArmSinCos::new(q[0], q[1], q[2]));
            e = self.eval(&a);
        }
        Err(self.classify_failure(&e, &a))
    }
}

#[cfg(test)]
// Test code: std's float methods as an independent check (clippy.toml).
#[allow(clippy::disallowed_methods)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::dk::dk;

    use crate::fixtures::piap_arm as arm;

    /// The defaults a freshly initialised slot holds.
    fn par() -> Limits {
        Limits::default()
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
    fn near_stretched_arm_converges_from_a_start_beyond_reach() {
        let a = arm();
        let th = [-0.98, -1.08, 1.4878, -1.69, -0.366, 1.45];
        let (f, _) = dk(&a, &th);
        let old: [f64; 6] = core::array::from_fn(|i| th[i] + 0.03);
        let sol = solve(&a, &par(), &f, &old).unwrap();
        let (g, _) = dk(&a, &sol.theta);
        assert!(norm(&sub(&g.p, &f.p)) < 1e-9);
        for i in 0..6 {
            assert!((sol.theta[i] - th[i]).abs() < 1e-8, "axis {}", i + 1);
        }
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

    /// The analytic Jacobian equals the difference Jacobian to its truncation error.
    #[test]
    fn analytic_jacobian_equals_differences() {
        let a = arm();
        let p = par();
        let cases = [
            [0.4, 0.3, 0.2, 1.0, 0.8, -0.6],
            [-2.0, -1.1, 2.4, 3.0, -2.9, 0.3],
            [1.0, 0.5, -0.7, -1.2, 3.1, 2.0],
            [0.1, -0.2, 0.3, 0.4, 0.05, 0.6],
            [2.5, 1.2, -1.4, -2.2, -1.9, -2.4],
        ];
        for (i, th) in cases.iter().enumerate() {
            let (f, _) = dk(&a, th);
            // Away from the solution too, where the residual is not zero.
            for dq in [0.0, 0.05] {
                let q = [th[0] + dq, th[1] - dq, th[2] + dq];
                let flip = if th[4] >= 0.0 { 1.0 } else { -1.0 };
                let pr = Problem::new(&a, &p, &f, th, Some(flip));
                let sc = ArmSinCos::new(q[0], q[1], q[2]);
                let e = pr.eval(&sc);
                let ja = pr.jacobian_analytic(&e, &sc).unwrap();
                let jf = pr.jacobian_fd(&e, &sc);
                for r in 0..3 {
                    for c in 0..3 {
                        let tol = 1e-5 * (1.0 + jf[r][c].abs()) * (1.0 + 1.0 / th[4].sin().powi(2));
                        assert!(
                            (ja[r][c] - jf[r][c]).abs() < tol,
                            "case {i} dq {dq} J[{r}][{c}]: analytic {} vs differences {}",
                            ja[r][c],
                            jf[r][c]
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn dls_solves_regular_and_keeps_a_free_variable() {
        let j = [[2.0, 1.0, 0.0], [0.0, 3.0, 1.0], [1.0, 0.0, 4.0]];
        let x = solve_dls(&j, &[3.0, 4.0, 5.0]);
        assert!(
            (x[0] - 1.0).abs() < 1e-12 && (x[1] - 1.0).abs() < 1e-12 && (x[2] - 1.0).abs() < 1e-12
        );
        let j = [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 1.0]];
        let x = solve_dls(&j, &[1.0, 2.0, 3.0]);
        assert_eq!(x[0], 0.0);
        assert!((x[1] - 1.0).abs() < 1e-9 && (x[2] - 2.0).abs() < 1e-9);
    }
}
