//! Rotations and homogeneous frames: 3×3 row-major matrices, O-A-T and Z-X-Z angles,
//! and the angle unwrapping of the skeleton.
//!
//! Everything here is plain `f64` arithmetic in a fixed order, so that the Pascal reference
//! can follow it operation for operation.

use core::f64::consts::{PI, TAU};

use crate::layout::{TDREH_MATRIX, THOMO_TRAMA, TPOS_VEKTOR};

/// A 3-vector (mm, or dimensionless for directions).
pub type Vec3 = [f64; 3];
/// A 3×3 rotation matrix, row-major: `m[row][col]`.
pub type Mat3 = [[f64; 3]; 3];

/// The identity rotation.
pub const MAT3_IDENTITY: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// A rigid frame: `r` rotates frame coordinates into the parent, `p` is the origin (mm).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// Orientation.
    pub r: Mat3,
    /// Origin (mm).
    pub p: Vec3,
}

impl Frame {
    /// The identity frame.
    pub const IDENTITY: Frame = Frame {
        r: MAT3_IDENTITY,
        p: [0.0; 3],
    };

    /// `self · other`.
    #[inline]
    pub fn mul(&self, other: &Frame) -> Frame {
        let r = mat_mul(&self.r, &other.r);
        let q = mat_vec(&self.r, &other.p);
        Frame {
            r,
            p: [q[0] + self.p[0], q[1] + self.p[1], q[2] + self.p[2]],
        }
    }

    /// The inverse frame.
    #[inline]
    pub fn inverse(&self) -> Frame {
        let rt = transpose(&self.r);
        let q = mat_vec(&rt, &self.p);
        Frame {
            r: rt,
            p: [-q[0], -q[1], -q[2]],
        }
    }

    /// From x, y, z (mm) and O, A, T (rad).
    pub fn from_xyz_oat(xyz: [f64; 3], oat: [f64; 3]) -> Frame {
        Frame {
            r: rot_oat(oat[0], oat[1], oat[2]),
            p: xyz,
        }
    }

    /// From the Pascal record.
    pub fn from_homo(h: &THOMO_TRAMA) -> Frame {
        Frame {
            r: *h.ORI.mat(),
            p: *h.POS.vec(),
        }
    }

    /// To the Pascal record.
    pub fn to_homo(&self) -> THOMO_TRAMA {
        THOMO_TRAMA {
            ORI: TDREH_MATRIX::from_mat(self.r),
            POS: TPOS_VEKTOR { VEC: self.p },
        }
    }
}

/// `a · b`.
#[inline]
pub fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut m = [[0.0; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, e) in row.iter_mut().enumerate() {
            *e = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    m
}

/// `aᵀ · b`.
#[inline]
pub fn mat_tmul(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut m = [[0.0; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, e) in row.iter_mut().enumerate() {
            *e = a[0][i] * b[0][j] + a[1][i] * b[1][j] + a[2][i] * b[2][j];
        }
    }
    m
}

/// `m · v`.
#[inline]
pub fn mat_vec(m: &Mat3, v: &Vec3) -> Vec3 {
    [
        m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
        m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
        m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
    ]
}

/// `mᵀ · v`.
#[inline]
pub fn mat_tvec(m: &Mat3, v: &Vec3) -> Vec3 {
    [
        m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
        m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
        m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
    ]
}

/// `mᵀ`.
#[inline]
pub fn transpose(m: &Mat3) -> Mat3 {
    [
        [m[0][0], m[1][0], m[2][0]],
        [m[0][1], m[1][1], m[2][1]],
        [m[0][2], m[1][2], m[2][2]],
    ]
}

/// `Rz(o) · Ry(a) · Rx(t)`, the RK orientation convention (angles in rad).
pub fn rot_oat(o: f64, a: f64, t: f64) -> Mat3 {
    let (so, co) = libm::sincos(o);
    let (sa, ca) = libm::sincos(a);
    let (st, ct) = libm::sincos(t);
    [
        [co * ca, co * sa * st - so * ct, co * sa * ct + so * st],
        [so * ca, so * sa * st + co * ct, so * sa * ct - co * st],
        [-sa, ca * st, ca * ct],
    ]
}

/// `Rz(nut) · Rx(prec) · Rz(obr)`, the report's tool angles (rad), eq. (33)–(45) rederived.
pub fn rot_zxz(nut: f64, prec: f64, obr: f64) -> Mat3 {
    let (sn, cn) = (libm::sin(nut), libm::cos(nut));
    let (sp, cp) = (libm::sin(prec), libm::cos(prec));
    let (so, co) = (libm::sin(obr), libm::cos(obr));
    [
        [cn * co - sn * cp * so, -cn * so - sn * cp * co, sn * sp],
        [sn * co + cn * cp * so, -sn * so + cn * cp * co, -cn * sp],
        [sp * so, sp * co, cp],
    ]
}

/// `x` moved by whole turns to within ±π of `old`, as the skeleton's `WHILE` loops do:
/// `WHILE (x − old) > π DO x := x − 2π` and the mirror loop.
///
/// The number of turns is computed in one step, so a multi-turn `old` costs no more than a
/// near one (the loops would run once per turn).
#[inline]
pub fn unwrap_near(x: f64, old: f64) -> f64 {
    let d = x - old;
    if d > PI {
        x - libm::ceil((d - PI) / TAU) * TAU
    } else if d < -PI {
        x + libm::ceil((-d - PI) / TAU) * TAU
    } else {
        x
    }
}

/// `x` normalised to −π..π, as the skeleton's `*_NORM_ALT` loops do.
#[inline]
pub fn normalise(x: f64) -> f64 {
    unwrap_near(x, 0.0)
}

/// The distance between two angles modulo a turn, 0..π (rad).
#[inline]
pub fn ang_dist(x: f64, y: f64) -> f64 {
    libm::fabs(unwrap_near(x, y) - y)
}

/// Result of [`oat_from_rot`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Oat {
    /// O, A, T (rad), each within ±π of its old value.
    pub oat: [f64; 3],
    /// `true` when |cos A| was at or below the singular threshold.
    pub singular: bool,
}

/// O, A, T (rad) of `r = Rz(O)·Ry(A)·Rx(T)`, chosen and unwrapped near `old` (rad).
///
/// Of the two branches A and π − A, the one nearer the old A (normalised) is taken. When
/// |cos A| ≤ `eps_ca` the angles are singular: O keeps its old value and T takes the rest.
/// `None` is the skeleton's code 1 (`CA_QUAD < −EPS_M5`), possible only for a matrix that is
/// not a rotation.
pub fn oat_from_rot(r: &Mat3, old: [f64; 3], eps_ca: f64) -> Option<Oat> {
    let sa = -r[2][0];
    let ca_quad = 1.0 - sa * sa;
    if ca_quad < -crate::consts::EPS_M5 {
        return None;
    }
    let ca = libm::sqrt(r[0][0] * r[0][0] + r[1][0] * r[1][0]);
    let (o, a, t, singular);
    if ca > eps_ca {
        let a_norm_old = normalise(old[1]);
        let a1 = libm::atan2(sa, ca);
        // atan2(sa, −ca) = ±π − a1, the other branch, without a second atan2.
        let a2 = if a1 >= 0.0 { PI - a1 } else { -PI - a1 };
        let sign = if ang_dist(a1, a_norm_old) <= ang_dist(a2, a_norm_old) {
            1.0
        } else {
            -1.0
        };
        a = if sign > 0.0 { a1 } else { a2 };
        o = libm::atan2(sign * r[1][0], sign * r[0][0]);
        // T for exactly this O and A: Rx(T) = (Rz(O)·Ry(A))ᵀ·R, so that the three angles
        // reproduce R to rounding even near A = ±90°, where O alone is ill-determined.
        let (so, co) = (sign * r[1][0] / ca, sign * r[0][0] / ca);
        let ca_s = sign * ca;
        let st = co * sa * r[0][1] + so * sa * r[1][1] + ca_s * r[2][1];
        let ct = -so * r[0][1] + co * r[1][1];
        t = libm::atan2(st, ct);
        singular = false;
    } else {
        o = old[0];
        if sa > 0.0 {
            a = PI / 2.0;
            t = o + libm::atan2(r[0][1], r[1][1]);
        } else {
            a = -PI / 2.0;
            t = libm::atan2(-r[0][1], r[1][1]) - o;
        }
        singular = true;
    }
    Some(Oat {
        oat: [
            unwrap_near(o, old[0]),
            unwrap_near(a, old[1]),
            unwrap_near(t, old[2]),
        ],
        singular,
    })
}

#[cfg(test)]
// Test code: std's float methods as an independent check (clippy.toml).
#[allow(clippy::disallowed_methods)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;

    fn rot_x(a: f64) -> Mat3 {
        let (s, c) = (a.sin(), a.cos());
        [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
    }
    fn rot_y(a: f64) -> Mat3 {
        let (s, c) = (a.sin(), a.cos());
        [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
    }
    fn rot_z(a: f64) -> Mat3 {
        let (s, c) = (a.sin(), a.cos());
        [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    }
    fn max_diff(a: &Mat3, b: &Mat3) -> f64 {
        let mut d: f64 = 0.0;
        for i in 0..3 {
            for j in 0..3 {
                d = d.max((a[i][j] - b[i][j]).abs());
            }
        }
        d
    }

    #[test]
    fn oat_and_zxz_match_elementary_products() {
        let (o, a, t) = (0.3, -1.1, 2.7);
        let m = mat_mul(&mat_mul(&rot_z(o), &rot_y(a)), &rot_x(t));
        assert!(max_diff(&m, &rot_oat(o, a, t)) < 1e-15);
        let z = mat_mul(&mat_mul(&rot_z(o), &rot_x(a)), &rot_z(t));
        assert!(max_diff(&z, &rot_zxz(o, a, t)) < 1e-15);
    }

    #[test]
    fn frame_inverse_is_exact_enough() {
        let f = Frame::from_xyz_oat([100.0, -20.0, 3.0], [0.4, 0.2, -2.0]);
        let i = f.mul(&f.inverse());
        assert!(max_diff(&i.r, &MAT3_IDENTITY) < 1e-15);
        assert!(i.p.iter().all(|x| x.abs() < 1e-13), "{:?}", i.p);
    }

    #[test]
    fn unwrap_matches_the_while_loops() {
        fn loops(mut x: f64, old: f64) -> f64 {
            while x - old > PI {
                x -= TAU;
            }
            while old - x > PI {
                x += TAU;
            }
            x
        }
        for &(x, old) in &[
            (3.5, 0.0),
            (-3.5, 0.0),
            (0.1, 12.3),
            (12.3, -40.0),
            (PI, 0.0),
            (-PI, 0.0),
            (3.0 * PI, 0.0),
        ] {
            let (a, b) = (unwrap_near(x, old), loops(x, old));
            assert!((a - b).abs() < 1e-12, "x={x} old={old}: {a} vs {b}");
            assert!((a - old).abs() <= PI + 1e-12);
        }
    }

    #[test]
    fn oat_round_trip_branches_and_singularity() {
        let r = rot_oat(0.5, 0.7, -0.2);
        let got = oat_from_rot(&r, [0.0; 3], 1e-14).unwrap();
        assert!(!got.singular);
        assert!((got.oat[0] - 0.5).abs() < 1e-15 && (got.oat[1] - 0.7).abs() < 1e-15);
        // Old A near π − 0.7: the other branch, same rotation.
        let other = oat_from_rot(&r, [0.0, PI - 0.7, 0.0], 1e-14).unwrap();
        assert!((other.oat[1] - (PI - 0.7)).abs() < 1e-14);
        let (o, a, t) = (other.oat[0], other.oat[1], other.oat[2]);
        assert!(max_diff(&rot_oat(o, a, t), &r) < 1e-15);
        // A = +90°: O kept, T takes the rest.
        let r = rot_oat(0.3, PI / 2.0, 1.0);
        let s = oat_from_rot(&r, [2.0, 1.5, 0.0], 1e-14).unwrap();
        assert!(s.singular);
        assert_eq!(s.oat[0], 2.0);
        assert!(max_diff(&rot_oat(s.oat[0], s.oat[1], s.oat[2]), &r) < 1e-15);
        let r = rot_oat(0.3, -PI / 2.0, 1.0);
        let s = oat_from_rot(&r, [-1.0, -1.5, 0.0], 1e-14).unwrap();
        assert!(s.singular && s.oat[0] == -1.0);
        assert!(max_diff(&rot_oat(s.oat[0], s.oat[1], s.oat[2]), &r) < 1e-15);
    }

    #[test]
    fn non_rotation_gives_code_1() {
        let mut r = MAT3_IDENTITY;
        r[2][0] = 1.1;
        assert!(oat_from_rot(&r, [0.0; 3], 1e-14).is_none());
    }
}
