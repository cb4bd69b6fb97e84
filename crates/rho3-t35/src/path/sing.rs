//! Through the wrist singularity with an orientation tolerance (ABB `SingArea \Wrist`,
//! KUKA's singularity strategy): near θ5 = 0 the programmed orientation is bent by a small,
//! smooth rotation so that the path passes **exactly** through θ5 = 0, where axes 4 and 6
//! need not turn, instead of a hair's breadth beside it, where they turn half a revolution.
//!
//! The wrist's orientation relative to the forearm is `Rz(θ4)·R5(θ5)·Rz(θ6)`: near θ5 = 0 it
//! is a tilt of angle |θ5| about an axis that turns with θ4, times a roll θ4 + θ6. A path that
//! passes the set at a closest tilt ε has its tilt axis swing by up to 180° over a stretch of
//! path of the order of ε, and axis 4 (and 6 against it) must follow. Removing the closest
//! tilt, a rotation `δ` of angle ≈ ε, makes the tilt pass through zero: θ5 changes sign and
//! θ4 keeps its course (the wrist flips, as it does on ABB's and KUKA's controllers).
//!
//! A [`WristPatch`] is that rotation, applied in the TCP frame with a smooth weight
//! `β(u) = (1 − u²)⁴` (u = (r − r0)/w, zero outside |u| < 1, three continuous derivatives at
//! the edges, 1 at r0): `T'(r) = T(r)·exp(β(u)·[δ]×)`. The position is untouched (the
//! transformation holds it to its `TOL_POS`); the orientation leaves the programmed one by
//! `β(u)·|δ| ≤ |δ|`, and not at all outside the patch. The motion layer finds r0, δ and w
//! (`rho3_motion::var`); here is the evaluation, a few flops per cycle, and the singular
//! orientation it aims at ([`singular_orientation`]).

use crate::consts::{DEG_TO_RAD, RAD_TO_DEG, RK_O};
use crate::frame::{mat_mul, rot_oat, Frame, Mat3, Vec3};
use crate::geom::{norm, rot_axis};
use crate::kin::coupling::Coupling;
use crate::layout::{REALFELD, TTRAFO_GLOBAL};

/// Most wrist patches one move carries (each a crossing of θ5 = 0 along its path).
pub const MAX_WRIST_PATCHES: usize = 4;

/// Below this rotation angle (rad) a patch rotation is the identity (no axis to turn about).
pub const EPS_PATCH_ANGLE: f64 = 1e-15;

/// One orientation patch of a CP move (see the module text).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WristPatch {
    /// The path parameter of the crossing (0 < r0 < 1).
    pub r0: f64,
    /// The half-width w of the patch in r (> 0).
    pub half_width: f64,
    /// The rotation at r0 in the TCP frame: axis times angle (rad).
    pub delta: Vec3,
}

impl WristPatch {
    /// The weight β at `r` (0 outside the patch, 1 at r0).
    pub fn weight(&self, r: f64) -> f64 {
        let u = (r - self.r0) / self.half_width;
        if !(u > -1.0 && u < 1.0) {
            return 0.0;
        }
        let v = 1.0 - u * u;
        let v2 = v * v;
        v2 * v2
    }

    /// `t` bent by the patch at `r` (unchanged outside it).
    pub fn apply(&self, t: &Frame, r: f64) -> Frame {
        let b = self.weight(r);
        if b == 0.0 {
            return *t;
        }
        Frame {
            r: mat_mul(&t.r, &rot_exp(&scale(&self.delta, b))),
            p: t.p,
        }
    }

    /// The largest orientation deviation the patch makes (deg): |δ|.
    pub fn max_deviation_deg(&self) -> f64 {
        norm(&self.delta) * RAD_TO_DEG
    }
}

fn scale(v: &Vec3, s: f64) -> Vec3 {
    [v[0] * s, v[1] * s, v[2] * s]
}

/// The rotation `exp([v]×)`: about `v/|v|` by `|v|` (rad).
pub fn rot_exp(v: &Vec3) -> Mat3 {
    let a = norm(v);
    if a <= EPS_PATCH_ANGLE {
        return crate::frame::MAT3_IDENTITY;
    }
    rot_axis(&scale(v, 1.0 / a), a)
}

/// The rotation vector (axis times angle, rad, angle in 0..π) of a rotation matrix.
pub fn rot_log(m: &Mat3) -> Vec3 {
    let w = [m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]];
    let s = 0.5 * norm(&w);
    let c = 0.5 * (m[0][0] + m[1][1] + m[2][2] - 1.0);
    let a = libm::atan2(s, c);
    if s <= EPS_PATCH_ANGLE {
        // Identity (or a half turn, which no patch comes near: |δ| is a small tolerance).
        return [0.0; 3];
    }
    scale(&w, 0.5 * a / s)
}

/// The signed θ5 (DH, rad) of machine axes `mk` on slot `g`: 0 on the wrist singularity.
pub fn theta5(g: &TTRAFO_GLOBAL, mk: &REALFELD) -> f64 {
    let cp = Coupling::of(g);
    let m: [f64; 6] = core::array::from_fn(|i| mk[i] * DEG_TO_RAD);
    cp.couple(&m)[4]
}

/// The machine axes of `mk` moved onto the wrist singularity: θ5 set to 0 and θ4 + θ6 kept
/// (through the coupling factors), axes 1–4 unchanged. `None` when θ5 is nearer ±180° than 0
/// (the other alignment is not this singular set).
pub fn onto_wrist_set(g: &TTRAFO_GLOBAL, mk: &REALFELD) -> Option<REALFELD> {
    let cp = Coupling::of(g);
    let m: [f64; 6] = core::array::from_fn(|i| mk[i] * DEG_TO_RAD);
    let mut th = cp.couple(&m);
    let t5 = crate::frame::normalise(th[4]);
    if libm::fabs(t5) > 0.5 * core::f64::consts::PI {
        return None;
    }
    // Keep θ4 + θ6 (the orientation on the set depends on it alone) and θ4, set θ5 = 0.
    th[4] -= t5;
    let back = cp.decouple(&th, &m);
    // Only MK5 and MK6 move (θ5, and θ6 through the coupling); axes 1–4 stay as given, bit
    // for bit.
    let mut out = *mk;
    out[4] = back[4] * RAD_TO_DEG;
    out[5] = back[5] * RAD_TO_DEG;
    Some(out)
}

/// The TCP orientation of `mk` moved onto the wrist singularity ([`onto_wrist_set`]), by
/// VTRANP35; `None` when that fails or θ5 is nearer ±180°.
pub fn singular_orientation(g: &mut TTRAFO_GLOBAL, mk: &REALFELD) -> Option<Mat3> {
    let on = onto_wrist_set(g, mk)?;
    let mut rk: REALFELD = [0.0; 20];
    g.vtran(&on, &mut rk).ok()?;
    Some(rot_oat(
        rk[RK_O] * DEG_TO_RAD,
        rk[RK_O + 1] * DEG_TO_RAD,
        rk[RK_O + 2] * DEG_TO_RAD,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::mat_tmul;
    use crate::geom::rot_angle_between;
    use crate::path::testing::{axes, pose, slot};

    #[test]
    fn exp_and_log_are_inverse() {
        for v in [[0.1, -0.2, 0.05], [1e-7, 0.0, 2e-7], [0.0, 2.5, 0.0]] {
            let w = rot_log(&rot_exp(&v));
            for i in 0..3 {
                assert!((w[i] - v[i]).abs() < 1e-12, "{v:?} -> {w:?}");
            }
        }
        assert_eq!(rot_log(&crate::frame::MAT3_IDENTITY), [0.0; 3]);
    }

    #[test]
    fn the_weight_is_smooth_and_local() {
        let p = WristPatch {
            r0: 0.5,
            half_width: 0.1,
            delta: [0.0, 0.01, 0.0],
        };
        assert_eq!(p.weight(0.5), 1.0);
        // At the edge u = ±1 (up to the rounding of r − r0) and beyond it, nothing.
        assert!(p.weight(0.6) < 1e-30);
        assert_eq!(p.weight(0.61), 0.0);
        assert_eq!(p.weight(0.39), 0.0);
        // Symmetric, falling, and flat at the edges (β ~ (2·(1 − |u|))⁴ there).
        assert!((p.weight(0.45) - p.weight(0.55)).abs() < 1e-15);
        assert!(p.weight(0.52) > p.weight(0.45) && p.weight(0.45) > p.weight(0.58));
        assert!(p.weight(0.5999) < 2e-11);
        let t = Frame::IDENTITY;
        let bent = p.apply(&t, 0.5);
        assert!((rot_angle_between(&bent.r, &t.r) - 0.01).abs() < 1e-15);
        assert_eq!(p.apply(&t, 0.7), t);
        assert!((p.max_deviation_deg() - 0.01 * RAD_TO_DEG).abs() < 1e-12);
    }

    #[test]
    fn onto_the_set_keeps_axes_1_to_4_and_the_roll() {
        let mut g = slot();
        let mk = axes([15.0, 10.0, 5.0, 30.0, 0.05, -20.0]);
        let on = onto_wrist_set(&g, &mk).unwrap();
        assert_eq!(&on[..4], &mk[..4]);
        assert!(theta5(&g, &on).abs() < 1e-15);
        // The orientation on the set is the one the axes had, tilted back by θ5 (0.05°).
        let r = singular_orientation(&mut g, &mk).unwrap();
        let (t, _) = pose(&mut g, &mk);
        let ang = rot_angle_between(&r, &t.r) * RAD_TO_DEG;
        assert!((ang - 0.05).abs() < 1e-9, "{ang}");
        // Any split of θ4 + θ6 on the set gives the same orientation.
        let mut other = on;
        other[3] += 40.0;
        other[5] -= 40.0;
        let (t2, _) = pose(&mut g, &other);
        assert!(rot_angle_between(&mat_tmul(&t2.r, &r), &crate::frame::MAT3_IDENTITY) < 1e-12);
        // θ5 near 180° is not this set.
        assert!(onto_wrist_set(&g, &axes([0.0, 0.0, 0.0, 0.0, 179.0, 0.0])).is_none());
    }
}
