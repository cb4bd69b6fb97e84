//! Small vector and rotation helpers of the path generators: dot and cross products,
//! norms, matrix columns, the rotation about an arbitrary axis and the angle between two
//! rotations.
//!
//! Plain `f64` arithmetic in a fixed order, so that the Pascal reference (`pascal_ref/t35_df.pas`)
//! follows it operation for operation.

use crate::frame::{Mat3, Vec3};

/// `a · b`.
#[inline]
pub fn dot(a: &Vec3, b: &Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a × b`.
#[inline]
pub fn cross(a: &Vec3, b: &Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `|a|`.
#[inline]
pub fn norm(a: &Vec3) -> f64 {
    libm::sqrt(dot(a, a))
}

/// `a − b`.
#[inline]
pub fn sub(a: &Vec3, b: &Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `a / s`.
#[inline]
pub fn div(a: &Vec3, s: f64) -> Vec3 {
    [a[0] / s, a[1] / s, a[2] / s]
}

/// Column `j` of `m` (0: n, 1: o, 2: a in Paul's names).
#[inline]
pub fn col(m: &Mat3, j: usize) -> Vec3 {
    [m[0][j], m[1][j], m[2][j]]
}

/// The matrix with columns `n`, `o`, `a`.
#[inline]
pub fn from_cols(n: &Vec3, o: &Vec3, a: &Vec3) -> Mat3 {
    [[n[0], o[0], a[0]], [n[1], o[1], a[1]], [n[2], o[2], a[2]]]
}

/// The rotation by `angle` (rad) about the unit axis `k` (Rodrigues, in Paul's expanded form
/// `k kᵀ vers + I cos + [k]× sin`).
pub fn rot_axis(k: &Vec3, angle: f64) -> Mat3 {
    let s = libm::sin(angle);
    let c = libm::cos(angle);
    let v = 1.0 - c;
    let (x, y, z) = (k[0], k[1], k[2]);
    [
        [x * x * v + c, x * y * v - z * s, x * z * v + y * s],
        [x * y * v + z * s, y * y * v + c, y * z * v - x * s],
        [x * z * v - y * s, y * z * v + x * s, z * z * v + c],
    ]
}

/// The angle (rad, 0..π) of the rotation `aᵀ·b`: how far orientation `b` is from `a`.
///
/// From `atan2(|axis part|, (trace − 1)/2)`, accurate near 0 and near π, unlike `acos`.
pub fn rot_angle_between(a: &Mat3, b: &Mat3) -> f64 {
    let m = crate::frame::mat_tmul(a, b);
    let tr = m[0][0] + m[1][1] + m[2][2];
    let w = [m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]];
    libm::atan2(0.5 * norm(&w), 0.5 * (tr - 1.0))
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::frame::{mat_mul, rot_oat, transpose, MAT3_IDENTITY};

    #[test]
    fn rot_axis_is_a_rotation_about_its_axis() {
        let k = div(&[1.0, -2.0, 0.5], norm(&[1.0, -2.0, 0.5]));
        let r = rot_axis(&k, 0.7);
        let rt = mat_mul(&r, &transpose(&r));
        for i in 0..3 {
            for j in 0..3 {
                let e = if i == j { 1.0 } else { 0.0 };
                assert!((rt[i][j] - e).abs() < 1e-15);
            }
        }
        let rk = crate::frame::mat_vec(&r, &k);
        assert!(norm(&sub(&rk, &k)) < 1e-15);
        assert!((rot_angle_between(&MAT3_IDENTITY, &r) - 0.7).abs() < 1e-15);
        let half = rot_axis(&k, core::f64::consts::PI);
        assert!((rot_angle_between(&MAT3_IDENTITY, &half) - core::f64::consts::PI).abs() < 1e-15);
    }

    #[test]
    fn angle_between_is_small_for_near_rotations() {
        let a = rot_oat(0.3, 0.2, -1.0);
        let b = rot_oat(0.3 + 1e-9, 0.2, -1.0);
        let d = rot_angle_between(&a, &b);
        assert!((d - 1e-9).abs() < 1e-15, "{d}");
        assert_eq!(cross(&[1.0, 0.0, 0.0], &[0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]);
        assert_eq!(
            col(&from_cols(&[1.0, 2.0, 3.0], &[0.0; 3], &[0.0; 3]), 0),
            [1.0, 2.0, 3.0]
        );
    }
}
