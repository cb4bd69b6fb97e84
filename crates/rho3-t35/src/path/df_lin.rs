//! `DF_LIN`: the linear drive function of the seed's chapter 4, after R. P. Paul,
//! *Robot Manipulators* (1981), eqs. (46)–(68) rederived.
//!
//! `T_POS(r) = T_POS1 · DF(r)` with `DF(r) = Tr(r) · Ra(r) · Ro(r)`, r = 0..1:
//! - `Tr(r)` translates by `r·(x, y, z)`, the segment P1P2 in the frame of P1;
//! - `Ra(r)` turns by `r·θ` about `k = (−sin ψ, cos ψ, 0)`, the y axis of P1 turned by ψ about
//!   its z: it swings the approach vector **a** (KUKA's ORI1, the swivel);
//! - `Ro(r)` turns by `r·φ` about the approach vector **a** (KUKA's ORI2, the roll).
//!
//! Corrections to the transcription (see `docs/cp-motion.md`):
//! - eq. (52): `sin²(φ)` and `sin(φ)·cos(φ)` must read `sin²(ψ)` and `sin(ψ)·cos(ψ)`;
//! - eq. (55): `−sin(φ)·cos(ψ)` must read `−sin(ψ)·cos(ψ)` and `cos²(φ)` must read `cos²(ψ)`;
//! - eq. (68): `−sin(ψ)·cos(θ)·V(θ)` must read `−sin(ψ)·cos(ψ)·V(θ)`, a bracket closes after
//!   `cos(θ)`, and φ needs its cosine as well (the same row with `o` of P2 in place of `n`),
//!   taken with `atan2` so that φ covers −180°..180°;
//! - eq. (67) is used with `atan2`, so θ lies in 0..180° (a tangent alone loses the sign of
//!   `a1·a2`).
//!
//! Degenerate cases: θ = 0 (no swivel) takes ψ = 0; θ = 180° (the approach vector turns
//! round, ψ undefined) takes the ψ that makes the move one half turn about a single axis
//! (φ = 0), the shortest rotation. Both are decided on `|sin θ|` ≤ [`EPS_DF_AXIS`].

use core::f64::consts::PI;

use crate::frame::{Frame, Mat3};
use crate::geom::{col, cross, dot, from_cols, sub};

/// `|sin θ|` at or below which the swivel axis is undefined (dimensionless). The
/// orientation error the fixed ψ then allows at r = 1 is at most this (rad).
pub const EPS_DF_AXIS: f64 = 1e-13;

/// How the orientation moves along a path (KUKA `$ORI_TYPE`, ABB `MoveC` path frame).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Ori {
    /// KUKA `#VAR`: Paul's swivel and roll, both proportional to r (the seed's DF_LIN).
    Var,
    /// KUKA `#CONSTANT`: the start orientation is held; the programmed end orientation is
    /// not used.
    Constant,
    /// KUKA `#JOINT`: the TCP position follows the path while axes 4–6 move linearly from the
    /// start to the goal solution; passes the wrist singularity θ5 = 0. The drive function
    /// carries the position only ([`crate::cp`] solves axes 1–3).
    Joint,
    /// CIRC only, the seed's DF_CIRC and the default there: the orientation is constant
    /// relative to the path frame, interpolated in that frame towards the programmed end
    /// orientation (ABB `CirPathMode \PathFrame`, KUKA `$CIRC_TYPE = #PATH`).
    Path,
}

/// The parameters of `DF_LIN`, from `T_POS1⁻¹ · T_POS2` (eqs. 63–68).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinParams {
    /// Translation along n of P1 (mm), eq. (63).
    pub x: f64,
    /// Translation along o of P1 (mm), eq. (64).
    pub y: f64,
    /// Translation along a of P1 (mm), eq. (65).
    pub z: f64,
    /// Direction of the swivel axis k in the n-o plane of P1 (rad, −π..π), eq. (66).
    pub psi: f64,
    /// Swivel angle about k (rad, 0..π), eq. (67).
    pub theta: f64,
    /// Roll angle about the approach vector (rad, −π..π), eq. (68) corrected.
    pub phi: f64,
}

impl LinParams {
    /// The segment length (mm).
    pub fn length(&self) -> f64 {
        libm::sqrt(self.x * self.x + self.y * self.y + self.z * self.z)
    }
}

/// Paul's parameters of the move from `t1` to `t2` (TCP frames in the same base).
pub fn lin_params(t1: &Frame, t2: &Frame) -> LinParams {
    let (n1, o1, a1) = (col(&t1.r, 0), col(&t1.r, 1), col(&t1.r, 2));
    let (n2, o2, a2) = (col(&t2.r, 0), col(&t2.r, 1), col(&t2.r, 2));
    let dp = sub(&t2.p, &t1.p);
    let x = dot(&n1, &dp);
    let y = dot(&o1, &dp);
    let z = dot(&a1, &dp);
    let na = dot(&n1, &a2);
    let oa = dot(&o1, &a2);
    let aa = dot(&a1, &a2);
    let h = libm::sqrt(na * na + oa * oa);
    let (psi, theta);
    if h > EPS_DF_AXIS {
        psi = libm::atan2(oa, na);
        theta = libm::atan2(h, aa);
    } else if aa > 0.0 {
        psi = 0.0;
        theta = 0.0;
    } else {
        // Half turn: Ra(π) with φ = 0 has n1·n2 = −cos 2ψ and o1·n2 = −sin 2ψ.
        psi = 0.5 * libm::atan2(-dot(&o1, &n2), -dot(&n1, &n2));
        theta = PI;
    }
    let sp = libm::sin(psi);
    let cp = libm::cos(psi);
    let st = libm::sin(theta);
    let ct = libm::cos(theta);
    let v = 1.0 - ct;
    // The second column of Ra(θ), dotted with the n and o columns of T_POS1⁻¹·T_POS2.
    let k1 = -sp * cp * v;
    let k2 = cp * cp * v + ct;
    let k3 = -sp * st;
    let s_phi = k1 * dot(&n1, &n2) + k2 * dot(&o1, &n2) + k3 * dot(&a1, &n2);
    let c_phi = k1 * dot(&n1, &o2) + k2 * dot(&o1, &o2) + k3 * dot(&a1, &o2);
    LinParams {
        x,
        y,
        z,
        psi,
        theta,
        phi: libm::atan2(s_phi, c_phi),
    }
}

/// The rotation `Ra(r)·Ro(r)` of eqs. (52)–(61) corrected: columns o and a written out, n
/// as their cross product, as the seed says.
pub fn paul_rot(p: &LinParams, r: f64) -> Mat3 {
    let sp = libm::sin(p.psi);
    let cp = libm::cos(p.psi);
    let srt = libm::sin(r * p.theta);
    let crt = libm::cos(r * p.theta);
    let v = 1.0 - crt;
    let srf = libm::sin(r * p.phi);
    let crf = libm::cos(r * p.phi);
    let o = [
        -srf * (sp * sp * v + crt) + crf * (-sp * cp * v),
        -srf * (-sp * cp * v) + crf * (cp * cp * v + crt),
        -srf * (-cp * srt) + crf * (-sp * srt),
    ];
    let a = [cp * srt, sp * srt, crt];
    let n = cross(&o, &a);
    from_cols(&n, &o, &a)
}

/// `DF(r)` of the linear move: `Tr(r)·Ra(r)·Ro(r)` for [`Ori::Var`], `Tr(r)` alone for
/// [`Ori::Constant`] and [`Ori::Joint`] (whose orientation comes from the axes).
/// [`Ori::Path`] is a CIRC mode and is taken as `Var` here.
pub fn df_lin(p: &LinParams, ori: Ori, r: f64) -> Frame {
    let rot = match ori {
        Ori::Var | Ori::Path => paul_rot(p, r),
        Ori::Constant | Ori::Joint => crate::frame::MAT3_IDENTITY,
    };
    Frame {
        r: rot,
        p: [r * p.x, r * p.y, r * p.z],
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    extern crate std;
    use super::*;
    use crate::frame::{mat_mul, rot_oat, MAT3_IDENTITY};
    use crate::geom::{norm, rot_angle_between};

    /// A small LCG so that the cases are fixed and need no crate.
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
        fn range(&mut self, a: f64, b: f64) -> f64 {
            a + (b - a) * self.next()
        }
        fn frame(&mut self) -> Frame {
            Frame::from_xyz_oat(
                [
                    self.range(-1500.0, 1500.0),
                    self.range(-1500.0, 1500.0),
                    self.range(0.0, 2000.0),
                ],
                [
                    self.range(-PI, PI),
                    self.range(-PI / 2.0, PI / 2.0),
                    self.range(-PI, PI),
                ],
            )
        }
    }

    fn max_diff(a: &Frame, b: &Frame) -> (f64, f64) {
        let mut dr: f64 = 0.0;
        for i in 0..3 {
            for j in 0..3 {
                dr = dr.max((a.r[i][j] - b.r[i][j]).abs());
            }
        }
        (dr, norm(&sub(&a.p, &b.p)))
    }

    #[test]
    fn df_is_identity_at_0_and_reaches_the_target_at_1() {
        let mut g = Lcg(11);
        for case in 0..2000 {
            let (t1, t2) = (g.frame(), g.frame());
            let p = lin_params(&t1, &t2);
            let d0 = df_lin(&p, Ori::Var, 0.0);
            let (dr, dp) = max_diff(&d0, &Frame::IDENTITY);
            assert!(dr == 0.0 && dp == 0.0, "case {case}: DF(0) {dr} {dp}");
            let end = t1.mul(&df_lin(&p, Ori::Var, 1.0));
            let (dr, dp) = max_diff(&end, &t2);
            // Rotation entries absolute; positions relative to the coordinates (mm): 1e-12
            // of 3000 mm is 13 ulps, and p1 + R1·R1ᵀ·(p2 − p1) rounds at a few.
            let scale = norm(&t1.p).max(norm(&t2.p)).max(1.0);
            assert!(
                dr < 1e-12 && dp < 1e-12 * scale,
                "case {case}: {p:?}: {dr} {dp}"
            );
        }
    }

    #[test]
    fn tcp_on_the_segment_swivel_and_roll_monotone() {
        let mut g = Lcg(5);
        for case in 0..300 {
            let (t1, t2) = (g.frame(), g.frame());
            let p = lin_params(&t1, &t2);
            let dir = sub(&t2.p, &t1.p);
            let len = norm(&dir);
            let (mut last_sw, mut last_roll) = (-1.0, f64::NEG_INFINITY);
            for i in 0..=100 {
                let r = i as f64 / 100.0;
                let t = t1.mul(&df_lin(&p, Ori::Var, r));
                // Distance from the line and position along it.
                let d = sub(&t.p, &t1.p);
                let along = dot(&d, &dir) / len;
                let off = norm(&cross(&d, &dir)) / len;
                assert!(off < 1e-9, "case {case} r {r}: {off} mm off the line");
                assert!((along - r * len).abs() < 1e-9, "case {case} r {r}");
                // The swivel: angle between a(r) and a(0), grows as r·θ.
                let sw = libm::acos(dot(&col(&t.r, 2), &col(&t1.r, 2)).clamp(-1.0, 1.0));
                assert!(
                    sw >= last_sw - 1e-12,
                    "case {case} r {r}: swivel {sw} < {last_sw}"
                );
                last_sw = sw;
                // The roll: decompose DF(r) again; φ(r) must be r·φ, monotone in r.
                let q = lin_params(&Frame::IDENTITY, &df_lin(&p, Ori::Var, r));
                if r > 0.0 && p.theta < 3.0 {
                    assert!((q.theta - r * p.theta).abs() < 1e-9, "case {case} r {r}");
                    let roll = q.phi * p.phi.signum();
                    assert!((q.phi - r * p.phi).abs() < 1e-9, "case {case} r {r}");
                    assert!(roll >= last_roll - 1e-12, "case {case} r {r}");
                    last_roll = roll;
                }
            }
        }
    }

    #[test]
    fn degenerate_moves() {
        let t1 = Frame::from_xyz_oat([1000.0, 200.0, 1200.0], [0.3, 0.4, -0.5]);
        // Pure translation: no rotation at any r.
        let t2 = Frame {
            r: t1.r,
            p: [1500.0, -300.0, 900.0],
        };
        let p = lin_params(&t1, &t2);
        assert!(
            p.theta == 0.0 && p.psi == 0.0 && p.phi.abs() < 1e-15,
            "{p:?}"
        );
        for r in [0.25, 0.5, 1.0] {
            let d = df_lin(&p, Ori::Var, r);
            assert!(rot_angle_between(&d.r, &MAT3_IDENTITY) < 1e-15);
        }
        // Pure rotation: position fixed.
        let t3 = Frame {
            r: rot_oat(1.0, -0.2, 2.0),
            p: t1.p,
        };
        let p = lin_params(&t1, &t3);
        assert!(p.length() < 1e-12);
        let (dr, dp) = max_diff(&t1.mul(&df_lin(&p, Ori::Var, 1.0)), &t3);
        assert!(dr < 1e-14 && dp < 1e-12);
        // Zero-length move: all zero.
        let p = lin_params(&t1, &t1);
        assert!(
            p.length() < 1e-12 && p.theta == 0.0 && p.phi.abs() < 1e-15,
            "{p:?}"
        );
        // A half turn of the approach vector, with and without roll: one axis, exact end.
        for extra in [0.0, 0.7, -2.5] {
            let flip = mat_mul(
                &t1.r,
                &mat_mul(
                    &crate::geom::rot_axis(&[0.6, 0.8, 0.0], PI),
                    &crate::geom::rot_axis(&[0.0, 0.0, 1.0], extra),
                ),
            );
            let t4 = Frame { r: flip, p: t2.p };
            let p = lin_params(&t1, &t4);
            assert!((p.theta - PI).abs() < 1e-7, "{p:?}");
            let (dr, dp) = max_diff(&t1.mul(&df_lin(&p, Ori::Var, 1.0)), &t4);
            assert!(dr < 1e-12 && dp < 1e-12, "extra {extra}: {dr} {dp} {p:?}");
            if extra == 0.0 {
                // The pure half turn is a single rotation: no roll, ψ along the axis's normal.
                assert!(p.phi.abs() < 1e-12, "{p:?}");
                let mid = df_lin(&p, Ori::Var, 0.5);
                assert!((rot_angle_between(&mid.r, &MAT3_IDENTITY) - PI / 2.0).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn constant_holds_the_start_orientation() {
        let t1 = Frame::from_xyz_oat([1000.0, 200.0, 1200.0], [0.3, 0.4, -0.5]);
        let t2 = Frame::from_xyz_oat([0.0, 900.0, 700.0], [-1.3, 0.1, 2.5]);
        let p = lin_params(&t1, &t2);
        for r in [0.0, 0.3, 1.0] {
            let t = t1.mul(&df_lin(&p, Ori::Constant, r));
            assert!(rot_angle_between(&t.r, &t1.r) < 1e-15);
        }
        let end = t1.mul(&df_lin(&p, Ori::Constant, 1.0));
        assert!(norm(&sub(&end.p, &t2.p)) < 1e-12);
    }
}
