//! A serial chain of elementary transforms (rotations and translations about the local x, y,
//! z axes, and fixed frames) and its analytic Jacobian.
//!
//! Every error model of this crate is such a chain: the registration, the DH transforms of the
//! six joints and the tool. Each elementary value depends linearly, at the point of
//! evaluation, on a few model parameters (`deps`: ∂value/∂p). For a rotation about the local
//! axis `u` through the frame origin `q` (both in the device frame), the end point moves by
//! `u × (P − q)` and the end frame turns by `u` per radian; a translation moves the point by
//! `u` per mm. The chain rule over `deps` gives the Jacobian of the end pose with respect to
//! the parameters. The unit tests compare it with central finite differences.

use nalgebra::{Matrix3, Vector3};

/// Most parameters one elementary value depends on (θ6 on z4, z5, z6, F2, F3).
pub const MAX_DEPS: usize = 6;

/// A rigid frame: rotation `r` and origin `p` (mm), mapping local to parent coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Rotation.
    pub r: Matrix3<f64>,
    /// Origin (mm).
    pub p: Vector3<f64>,
}

impl Pose {
    /// The identity.
    pub fn identity() -> Pose {
        Pose {
            r: Matrix3::identity(),
            p: Vector3::zeros(),
        }
    }

    /// `self · b`.
    pub fn mul(&self, b: &Pose) -> Pose {
        Pose {
            r: self.r * b.r,
            p: self.r * b.p + self.p,
        }
    }

    /// The inverse frame.
    pub fn inverse(&self) -> Pose {
        let rt = self.r.transpose();
        Pose {
            r: rt,
            p: -(rt * self.p),
        }
    }

    /// A point of the local frame in the parent frame.
    pub fn apply(&self, v: &Vector3<f64>) -> Vector3<f64> {
        self.r * v + self.p
    }
}

/// A local coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// x.
    X,
    /// y.
    Y,
    /// z.
    Z,
}

impl Axis {
    fn unit(self) -> Vector3<f64> {
        match self {
            Axis::X => Vector3::x(),
            Axis::Y => Vector3::y(),
            Axis::Z => Vector3::z(),
        }
    }
}

/// The rotation by `a` (rad) about a local axis.
pub fn rot(axis: Axis, a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    match axis {
        Axis::X => Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c),
        Axis::Y => Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c),
        Axis::Z => Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0),
    }
}

/// What an elementary transform does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// Rotation about a local axis by `value` (rad).
    Rot(Axis),
    /// Translation along a local axis by `value` (mm).
    Trans(Axis),
    /// A constant frame (`value` and `deps` unused).
    Fixed(Pose),
}

/// One elementary transform with its value and the parameters it depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Op {
    /// The transform.
    pub kind: Kind,
    /// Angle (rad) or length (mm).
    pub value: f64,
    /// `(parameter index, ∂value/∂parameter)`, the first `ndeps` used.
    pub deps: [(usize, f64); MAX_DEPS],
    /// Number of dependencies.
    pub ndeps: usize,
}

impl Op {
    /// A transform depending on no parameter.
    pub fn new(kind: Kind, value: f64) -> Op {
        Op {
            kind,
            value,
            deps: [(0, 0.0); MAX_DEPS],
            ndeps: 0,
        }
    }

    /// A constant frame.
    pub fn fixed(p: Pose) -> Op {
        Op::new(Kind::Fixed(p), 0.0)
    }

    /// Adds the dependency `∂value/∂p[k] = d`.
    pub fn dep(mut self, k: usize, d: f64) -> Op {
        assert!(self.ndeps < MAX_DEPS, "too many dependencies of one value");
        self.deps[self.ndeps] = (k, d);
        self.ndeps += 1;
        self
    }

    fn frame(&self) -> Pose {
        match self.kind {
            Kind::Rot(a) => Pose {
                r: rot(a, self.value),
                p: Vector3::zeros(),
            },
            Kind::Trans(a) => Pose {
                r: Matrix3::identity(),
                p: a.unit() * self.value,
            },
            Kind::Fixed(p) => p,
        }
    }
}

/// The end frame of a chain and, when asked, its Jacobian: `dp[k]` the motion of the end
/// point and `dw[k]` the rotation of the end frame (rad), both in the chain's base frame, per
/// unit of parameter `k`.
#[derive(Clone, Debug)]
pub struct ChainEval {
    /// The end frame.
    pub end: Pose,
    /// ∂(end point)/∂p\[k\] (mm per unit).
    pub dp: Vec<Vector3<f64>>,
    /// ∂(end rotation)/∂p\[k\] as an angular vector (rad per unit).
    pub dw: Vec<Vector3<f64>>,
}

/// Evaluates `ops` left to right; with `nparams > 0` also the Jacobian over that many
/// parameters.
pub fn eval(ops: &[Op], nparams: usize) -> ChainEval {
    let mut t = Pose::identity();
    // Axis and origin (base frame) of every op that has dependencies.
    let mut seen: Vec<(usize, Vector3<f64>, Vector3<f64>)> = Vec::new();
    for (j, op) in ops.iter().enumerate() {
        if nparams > 0 && op.ndeps > 0 {
            if let Kind::Rot(a) | Kind::Trans(a) = op.kind {
                seen.push((j, t.r * a.unit(), t.p));
            }
        }
        t = t.mul(&op.frame());
    }
    let mut dp = vec![Vector3::zeros(); nparams];
    let mut dw = vec![Vector3::zeros(); nparams];
    for (j, u, q) in seen {
        let op = &ops[j];
        let (mp, mw) = match op.kind {
            Kind::Rot(_) => (u.cross(&(t.p - q)), u),
            _ => (u, Vector3::zeros()),
        };
        for &(k, d) in &op.deps[..op.ndeps] {
            dp[k] += mp * d;
            dw[k] += mw * d;
        }
    }
    ChainEval { end: t, dp, dw }
}

/// `Rz(O)·Ry(A)·Rx(T)` of angles in degrees.
pub fn rot_oat_deg(oat: [f64; 3]) -> Matrix3<f64> {
    rot(Axis::Z, oat[0] * rho3_t35::consts::DEG_TO_RAD)
        * rot(Axis::Y, oat[1] * rho3_t35::consts::DEG_TO_RAD)
        * rot(Axis::X, oat[2] * rho3_t35::consts::DEG_TO_RAD)
}

/// O, A, T (degrees) of a rotation, the branch with |A| ≤ 90° (spec §2 with old values 0).
pub fn oat_deg_of(r: &Matrix3<f64>) -> [f64; 3] {
    let m = [
        [r[(0, 0)], r[(0, 1)], r[(0, 2)]],
        [r[(1, 0)], r[(1, 1)], r[(1, 2)]],
        [r[(2, 0)], r[(2, 1)], r[(2, 2)]],
    ];
    let o = rho3_t35::frame::oat_from_rot(&m, [0.0; 3], rho3_t35::consts::DEFAULT_EPS_CA)
        .map(|o| o.oat)
        .unwrap_or([f64::NAN; 3]);
    o.map(|x| x * rho3_t35::consts::RAD_TO_DEG)
}

/// The orientation residual of a modelled rotation against a measured one: the axial vector
/// `½·vee(E − Eᵀ)` of `E = R_model·R_measᵀ`, which is `sin φ · axis` of the error rotation
/// (rad, device frame).
pub fn rot_residual(r_model: &Matrix3<f64>, r_meas: &Matrix3<f64>) -> Vector3<f64> {
    let e = r_model * r_meas.transpose();
    0.5 * Vector3::new(
        e[(2, 1)] - e[(1, 2)],
        e[(0, 2)] - e[(2, 0)],
        e[(1, 0)] - e[(0, 1)],
    )
}

/// The derivative of [`rot_residual`] when the modelled frame turns by the angular vector
/// `w` (device frame): `½·(tr E · I − E)·w`, exact (from `dE = [w]× E`).
pub fn rot_residual_rate(
    r_model: &Matrix3<f64>,
    r_meas: &Matrix3<f64>,
    w: &Vector3<f64>,
) -> Vector3<f64> {
    let e = r_model * r_meas.transpose();
    0.5 * (Matrix3::identity() * e.trace() - e) * w
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chain(p: &[f64]) -> Vec<Op> {
        vec![
            Op::new(Kind::Trans(Axis::X), 100.0 + p[0]).dep(0, 1.0),
            Op::new(Kind::Rot(Axis::Z), 0.3 + 2.0 * p[1]).dep(1, 2.0),
            Op::fixed(Pose {
                r: rot(Axis::X, 1.1),
                p: Vector3::new(5.0, -7.0, 30.0),
            }),
            Op::new(Kind::Rot(Axis::Y), -0.7 + p[1] - 0.5 * p[2])
                .dep(1, 1.0)
                .dep(2, -0.5),
            Op::new(Kind::Trans(Axis::Z), 400.0 + p[2]).dep(2, 1.0),
            Op::new(Kind::Rot(Axis::X), 0.2 + p[3]).dep(3, 1.0),
            Op::new(Kind::Trans(Axis::Y), 50.0),
        ]
    }

    #[test]
    fn jacobian_equals_central_differences() {
        let p = [0.5, 0.01, -2.0, 0.03];
        let e = eval(&chain(&p), 4);
        let r_meas = rot(Axis::Z, 0.4) * rot(Axis::Y, -0.2);
        let h = 1e-6;
        for k in 0..4 {
            let (mut a, mut b) = (p, p);
            a[k] += h;
            b[k] -= h;
            let (ea, eb) = (eval(&chain(&a), 0), eval(&chain(&b), 0));
            let fd_p = (ea.end.p - eb.end.p) / (2.0 * h);
            assert!(
                (fd_p - e.dp[k]).norm() < 1e-6,
                "dp[{k}]: fd {fd_p}, analytic {}",
                e.dp[k]
            );
            // The angular rate: (R(p+h) − R(p−h))/2h = [w]× R.
            let dr = (ea.end.r - eb.end.r) / (2.0 * h);
            let w = dr * e.end.r.transpose();
            let fd_w = Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
            assert!(
                (fd_w - e.dw[k]).norm() < 1e-8,
                "dw[{k}]: fd {fd_w}, analytic {}",
                e.dw[k]
            );
            // The orientation residual's rate, away from zero residual.
            let fd_r =
                (rot_residual(&ea.end.r, &r_meas) - rot_residual(&eb.end.r, &r_meas)) / (2.0 * h);
            let an_r = rot_residual_rate(&e.end.r, &r_meas, &e.dw[k]);
            assert!(
                (fd_r - an_r).norm() < 1e-8,
                "residual rate [{k}]: fd {fd_r}, analytic {an_r}"
            );
        }
    }

    #[test]
    fn pose_algebra() {
        let a = Pose {
            r: rot(Axis::Z, 0.3) * rot(Axis::X, -1.0),
            p: Vector3::new(1.0, 2.0, 3.0),
        };
        let i = a.mul(&a.inverse());
        assert!((i.r - Matrix3::identity()).norm() < 1e-15 && i.p.norm() < 1e-15);
        let r = rot_residual(&a.r, &a.r);
        assert!(r.norm() < 1e-16);
        // A small rotation about z by 1e-3 rad gives sin(1e-3) along z.
        let r = rot_residual(&(rot(Axis::Z, 1e-3) * a.r), &a.r);
        assert!((r - Vector3::new(0.0, 0.0, (1e-3f64).sin())).norm() < 1e-15);
    }
}
