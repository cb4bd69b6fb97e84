//! `DF_CIRC`: the circular drive function the seed names (chapter 4) and leaves undeveloped.
//!
//! The TCP moves on the circle through the start P1, an auxiliary point and the end P2, in
//! that order, at a constant angular rate in r: `p(r) = c + ρ·(cos(rα)·u + sin(rα)·w)`,
//! where c is the centre, ρ the radius, u the unit vector from c to P1, w = n × u and α the
//! angle from P1 to P2 (0..360°, so arcs above 180° come through the auxiliary point).
//! The normal n = (aux − P1) × (P2 − P1) / |…|: the order of the three points fixes the
//! direction.
//!
//! The orientation ([`Ori`]):
//! - [`Ori::Path`], the seed's definition: `R(r) = Rn(rα) · R1 · Paul(r)`, where `Paul` is
//!   DF_LIN's rotation from R1 to `Rn(−α)·R2`. The tool turns with the path frame, and
//!   within it goes linearly (swivel and roll) to the programmed end orientation; when that
//!   is the start orientation carried round the arc, the orientation relative to the path is
//!   exactly constant.
//! - [`Ori::Var`]: Paul's rotation from R1 to R2 in the base frame, as DF_LIN.
//! - [`Ori::Constant`] and [`Ori::Joint`]: R1 (joint: the axes give the orientation).
//!
//! `DF(r) = T_POS1⁻¹ · T_POS(r)`, so that `T_POS(r) = T_POS1 · DF(r)` as for DF_LIN.
//!
//! Refused (documented tolerances, relative to the largest distance L of the three points):
//! all three within [`EPS_CIRC_ABS_MM`], two of them nearer than [`EPS_CIRC_REL`]·L
//! ([`CircError::Coincident`]), or the middle point nearer the line through the other two
//! than [`EPS_CIRC_REL`]·L ([`CircError::Colinear`]; the circle would be degenerate or huge).

use core::f64::consts::TAU;

use crate::df_lin::{lin_params, paul_rot, LinParams, Ori};
use crate::frame::{mat_mul, Frame, Mat3, Vec3, MAT3_IDENTITY};
use crate::geom::{cross, div, dot, norm, rot_axis, sub};

/// Relative tolerance of the circle's refusals (dimensionless, of the largest distance L
/// between the three points): two points nearer than `EPS_CIRC_REL·L` coincide, and a
/// middle point nearer the others' line than `EPS_CIRC_REL·L` makes them colinear. The
/// radius is then at most about L / (4·EPS_CIRC_REL) = 25 000·L.
pub const EPS_CIRC_REL: f64 = 1e-5;

/// Absolute floor (mm): three points all within this distance of each other coincide.
pub const EPS_CIRC_ABS_MM: f64 = 1e-6;

/// Why three points give no circle. `Display` is [`CircError::text`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{}", self.text())]
pub enum CircError {
    /// Two of the points (or all three) coincide within the tolerance.
    Coincident,
    /// The three points lie on a line within the tolerance.
    Colinear,
}

impl CircError {
    /// A one-line description.
    pub const fn text(self) -> &'static str {
        match self {
            CircError::Coincident => {
                "CIRC: two of start, auxiliary and end point coincide (within 1e-5 of the largest distance)"
            }
            CircError::Colinear => {
                "CIRC: start, auxiliary and end point are colinear (within 1e-5 of the largest distance)"
            }
        }
    }
}

/// The parameters of `DF_CIRC`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CircParams {
    /// The start pose T_POS1.
    pub t1: Frame,
    /// Its inverse, for `DF(r) = T_POS1⁻¹ · T_POS(r)`.
    pub t1_inv: Frame,
    /// Centre c (mm).
    pub center: Vec3,
    /// Radius ρ (mm).
    pub radius: f64,
    /// Unit vector from c to P1.
    pub u: Vec3,
    /// `n × u`, the direction of travel at P1.
    pub w: Vec3,
    /// Unit normal n of the circle's plane (travel is positive about it).
    pub normal: Vec3,
    /// Arc angle α from P1 to P2 (rad, 0..2π).
    pub angle: f64,
    /// Angle of the auxiliary point from P1 (rad, 0..α).
    pub aux_angle: f64,
    /// The orientation mode.
    pub ori: Ori,
    /// Paul's rotation parameters of the orientation (x, y, z unused, 0): in the path frame
    /// for [`Ori::Path`], in the base frame for [`Ori::Var`], zero otherwise.
    pub rot: LinParams,
}

impl CircParams {
    /// The arc length ρ·α (mm).
    pub fn length(&self) -> f64 {
        self.radius * self.angle
    }
}

/// The angle (rad, 0..2π) of `q` on the circle, from u towards w.
fn angle_of(c: &Vec3, u: &Vec3, w: &Vec3, q: &Vec3) -> f64 {
    let d = sub(q, c);
    let a = libm::atan2(dot(w, &d), dot(u, &d));
    if a < 0.0 {
        a + TAU
    } else {
        a
    }
}

/// The circle through `t1.p`, `aux`, `t2.p` and the orientation parameters of `ori`.
pub fn circ_params(t1: &Frame, aux: &Vec3, t2: &Frame, ori: Ori) -> Result<CircParams, CircError> {
    let p1 = t1.p;
    let p2 = t2.p;
    let a = sub(aux, &p1);
    let b = sub(&p2, &p1);
    let e = sub(&p2, aux);
    let (la, lb, le) = (norm(&a), norm(&b), norm(&e));
    let l = la.max(lb).max(le);
    if l <= EPS_CIRC_ABS_MM || la.min(lb).min(le) < EPS_CIRC_REL * l {
        return Err(CircError::Coincident);
    }
    let nx = cross(&a, &b);
    let nn = norm(&nx);
    // |a × b| is twice the area; over L it is the height of the middle point.
    if nn / l < EPS_CIRC_REL * l {
        return Err(CircError::Colinear);
    }
    // Circumcentre: p1 + ((|a|²·b − |b|²·a) × (a × b)) / (2·|a × b|²).
    let m = [
        la * la * b[0] - lb * lb * a[0],
        la * la * b[1] - lb * lb * a[1],
        la * la * b[2] - lb * lb * a[2],
    ];
    let q = cross(&m, &nx);
    let s = 2.0 * nn * nn;
    let center = [p1[0] + q[0] / s, p1[1] + q[1] / s, p1[2] + q[2] / s];
    let d1 = sub(&p1, &center);
    let radius = norm(&d1);
    let u = div(&d1, radius);
    let normal = div(&nx, nn);
    let w = cross(&normal, &u);
    let angle = angle_of(&center, &u, &w, &p2);
    let aux_angle = angle_of(&center, &u, &w, aux);
    let start = Frame {
        r: t1.r,
        p: [0.0; 3],
    };
    let rot = match ori {
        Ori::Path => {
            let back = rot_axis(&normal, -angle);
            let end = Frame {
                r: mat_mul(&back, &t2.r),
                p: [0.0; 3],
            };
            lin_params(&start, &end)
        }
        Ori::Var => lin_params(
            &start,
            &Frame {
                r: t2.r,
                p: [0.0; 3],
            },
        ),
        Ori::Constant | Ori::Joint => lin_params(&start, &start),
    };
    Ok(CircParams {
        t1: *t1,
        t1_inv: t1.inverse(),
        center,
        radius,
        u,
        w,
        normal,
        angle,
        aux_angle,
        ori,
        rot: LinParams {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            ..rot
        },
    })
}

/// The orientation `R(r)` of the circular move.
fn circ_rot(c: &CircParams, r: f64) -> Mat3 {
    match c.ori {
        Ori::Path => mat_mul(
            &rot_axis(&c.normal, r * c.angle),
            &mat_mul(&c.t1.r, &paul_rot(&c.rot, r)),
        ),
        Ori::Var => mat_mul(&c.t1.r, &paul_rot(&c.rot, r)),
        Ori::Constant | Ori::Joint => c.t1.r,
    }
}

/// The TCP position on the circle at r (mm).
pub fn circ_point(c: &CircParams, r: f64) -> Vec3 {
    let s = libm::sin(r * c.angle);
    let k = libm::cos(r * c.angle);
    [
        c.center[0] + c.radius * (k * c.u[0] + s * c.w[0]),
        c.center[1] + c.radius * (k * c.u[1] + s * c.w[1]),
        c.center[2] + c.radius * (k * c.u[2] + s * c.w[2]),
    ]
}

/// `T_POS(r)`, the TCP pose on the circular move.
pub fn circ_pose(c: &CircParams, r: f64) -> Frame {
    Frame {
        r: circ_rot(c, r),
        p: circ_point(c, r),
    }
}

/// `DF(r) = T_POS1⁻¹ · T_POS(r)`; `DF(0)` is the identity up to rounding (exactly I in
/// rotation for every mode but `Path` and `Var`, where it is `R1ᵀ·R1`).
pub fn df_circ(c: &CircParams, r: f64) -> Frame {
    if r == 0.0 {
        return Frame {
            r: MAT3_IDENTITY,
            p: [0.0; 3],
        };
    }
    c.t1_inv.mul(&circ_pose(c, r))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::rot_angle_between;

    fn on_circle(center: Vec3, rad: f64, deg: f64) -> Vec3 {
        let a = deg.to_radians();
        [
            center[0] + rad * libm::cos(a),
            center[1] + 0.6 * rad * libm::sin(a),
            center[2] + 0.8 * rad * libm::sin(a),
        ]
    }

    fn frame_at(p: Vec3, oat: [f64; 3]) -> Frame {
        Frame::from_xyz_oat(p, oat)
    }

    #[test]
    fn radius_constant_passes_aux_reaches_end_for_arcs_above_180() {
        let c0 = [800.0, 100.0, 1100.0];
        let rad = 600.0;
        for (a_aux, a_end) in [(40.0, 90.0), (100.0, 200.0), (170.0, 300.0), (200.0, 350.0)] {
            let t1 = frame_at(on_circle(c0, rad, 0.0), [0.2, 0.3, 0.4]);
            let aux = on_circle(c0, rad, a_aux);
            let t2 = frame_at(on_circle(c0, rad, a_end), [1.0, -0.3, 2.0]);
            for ori in [Ori::Path, Ori::Var, Ori::Constant] {
                let c = circ_params(&t1, &aux, &t2, ori).unwrap();
                assert!(norm(&sub(&c.center, &c0)) < 1e-9, "{:?}", c.center);
                assert!((c.angle.to_degrees() - a_end).abs() < 1e-9, "{}", c.angle);
                for i in 0..=200 {
                    let r = i as f64 / 200.0;
                    let p = circ_point(&c, r);
                    let d = (norm(&sub(&p, &c.center)) - c.radius).abs();
                    assert!(d < 1e-9, "r {r}: radius off by {d} mm");
                    let off = dot(&sub(&p, &c.center), &c.normal).abs();
                    assert!(off < 1e-9, "r {r}: {off} mm off the plane");
                }
                let pa = circ_point(&c, c.aux_angle / c.angle);
                assert!(
                    norm(&sub(&pa, &aux)) < 1e-9,
                    "aux missed by {:?}",
                    sub(&pa, &aux)
                );
                let d0 = df_circ(&c, 0.0);
                assert_eq!(d0, Frame::IDENTITY);
                let end = c.t1.mul(&df_circ(&c, 1.0));
                assert!(norm(&sub(&end.p, &t2.p)) < 1e-9);
                let want = match ori {
                    Ori::Constant => t1.r,
                    _ => t2.r,
                };
                assert!(rot_angle_between(&end.r, &want) < 1e-12, "{ori:?}");
            }
        }
    }

    #[test]
    fn path_mode_keeps_the_orientation_relative_to_the_path() {
        let c0 = [800.0, 100.0, 1100.0];
        let t1 = frame_at(on_circle(c0, 500.0, 0.0), [0.2, 0.3, 0.4]);
        let aux = on_circle(c0, 500.0, 120.0);
        let p2 = on_circle(c0, 500.0, 250.0);
        // The end orientation the path carries the start to.
        let probe = circ_params(&t1, &aux, &Frame { r: t1.r, p: p2 }, Ori::Constant).unwrap();
        let carried = mat_mul(&rot_axis(&probe.normal, probe.angle), &t1.r);
        let c = circ_params(&t1, &aux, &Frame { r: carried, p: p2 }, Ori::Path).unwrap();
        assert!(
            c.rot.theta.abs() < 1e-9 && c.rot.phi.abs() < 1e-9,
            "{:?}",
            c.rot
        );
        for i in 0..=50 {
            let r = i as f64 / 50.0;
            let pose = circ_pose(&c, r);
            // Path frame: radial, tangent, normal at r.
            let ang = r * c.angle;
            let frame = rot_axis(&c.normal, ang);
            let rel = crate::frame::mat_tmul(&frame, &pose.r);
            assert!(rot_angle_between(&rel, &t1.r) < 1e-12, "r {r}");
        }
    }

    #[test]
    fn refusals() {
        let t1 = frame_at([1000.0, 0.0, 1000.0], [0.0; 3]);
        let t2 = frame_at([1000.0, 600.0, 1000.0], [0.0; 3]);
        let cases: [(Vec3, &Frame, CircError); 5] = [
            ([1000.0, 300.0, 1000.0], &t2, CircError::Colinear),
            ([1000.0, 300.0, 1000.0 + 1e-4], &t2, CircError::Colinear),
            ([1000.0, 1e-8, 1000.0], &t2, CircError::Coincident),
            ([1000.0, 600.0 + 1e-8, 1000.0], &t2, CircError::Coincident),
            ([1000.0 + 1e-8, 0.0, 1000.0], &t1, CircError::Coincident),
        ];
        for (i, (aux, end, want)) in cases.iter().enumerate() {
            let got = circ_params(&t1, aux, end, Ori::Path);
            assert_eq!(got.err(), Some(*want), "case {i}");
        }
        // Just outside the colinear band: accepted, and a huge but finite radius.
        let ok = circ_params(&t1, &[1000.0, 300.0, 1000.0 + 0.01], &t2, Ori::Path).unwrap();
        assert!(ok.radius > 1e6 && ok.radius.is_finite());
        assert!(CircError::Colinear.text().contains("colinear"));
    }

    #[test]
    fn var_mode_matches_lin_rotation() {
        let t1 = frame_at([1000.0, 0.0, 1000.0], [0.1, 0.2, 0.3]);
        let t2 = Frame::from_xyz_oat([1000.0, 600.0, 1000.0], [1.1, -0.4, -0.3]);
        let c = circ_params(&t1, &[1300.0, 300.0, 1000.0], &t2, Ori::Var).unwrap();
        let l = lin_params(&t1, &t2);
        for r in [0.1, 0.5, 0.9] {
            let want = mat_mul(&t1.r, &paul_rot(&l, r));
            assert!(rot_angle_between(&circ_pose(&c, r).r, &want) < 1e-14);
        }
    }
}
