//! The PIAP 120/150 kg arm: its Denavit–Hartenberg model and the closed-form direct
//! kinematics.
//!
//! `A_i = Rz(θ_i + θ_i0) · Tz(d_i) · Tx(a_i) · Rx(α_i)` with the table of spec §2:
//!
//! | i | θ_i0 | d_i | a_i | α_i |
//! |---|------|-----|-----|-----|
//! | 1 | +90° | L1 | L3 | +90° |
//! | 2 | +90° | 0 | L2 | 0 |
//! | 3 | 0 | 0 | L4 | +90° |
//! | 4 | +90° | L5 | L6 | +90° |
//! | 5 | 0 | 0 | −L6 | −90° |
//! | 6 | 0 | L7 | 0 | 0 |
//!
//! The products are expanded by hand, as the Bosch code does: the arm lies in the vertical
//! plane through axis 1 spanned by `x1 = (−s1, c1, 0)` and `z0`, and the wrist point
//! `W = O3 + L5·z3` (on axis 4) depends on θ1..θ3 only.

use crate::frame::{Frame, Mat3, Vec3};
use crate::layout::TARM_L;

/// The arm lengths L1..L8 (mm): `TTRAN.ACHS_LANG`, the `[arm]` of the machine data.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Arm {
    /// Base height along axis 1 (spec extension; seed: 0).
    pub l1: f64,
    /// Lower arm, axis 2 to axis 3 (> 0).
    pub l2: f64,
    /// Shoulder offset, axis 1 to axis 2.
    pub l3: f64,
    /// Forearm offset along x3.
    pub l4: f64,
    /// Forearm length along axis 4.
    pub l5: f64,
    /// Eccentricity of axis 5 (0: spherical wrist).
    pub l6: f64,
    /// Flange distance along axis 6 (spec extension; seed: 0).
    pub l7: f64,
    /// Unused; must be 0.
    pub l8: f64,
}

impl Arm {
    /// L1..L8 in `ACHS_LANG` order.
    pub fn to_array(&self) -> [f64; 8] {
        [
            self.l1, self.l2, self.l3, self.l4, self.l5, self.l6, self.l7, self.l8,
        ]
    }

    /// From L1..L8.
    pub fn from_array(l: [f64; 8]) -> Arm {
        Arm {
            l1: l[0],
            l2: l[1],
            l3: l[2],
            l4: l[3],
            l5: l[4],
            l6: l[5],
            l7: l[6],
            l8: l[7],
        }
    }

    /// The most the wrist point can lie from the flange origin: `L7 + 2·L6` (mm).
    pub fn r_wrist(&self) -> f64 {
        self.l7 + 2.0 * self.l6
    }

    /// The Denavit–Hartenberg table of this module's doc, joints 1..6.
    pub fn dh_table(&self) -> [DhRow; 6] {
        let row = |theta0_deg, d, a, alpha_deg| DhRow {
            theta0_deg,
            d,
            a,
            alpha_deg,
        };
        [
            row(90.0, self.l1, self.l3, 90.0),
            row(90.0, 0.0, self.l2, 0.0),
            row(0.0, 0.0, self.l4, 90.0),
            row(90.0, self.l5, self.l6, 90.0),
            row(0.0, 0.0, -self.l6, -90.0),
            row(0.0, self.l7, 0.0, 0.0),
        ]
    }
}

impl From<&TARM_L> for Arm {
    fn from(l: &TARM_L) -> Arm {
        Arm {
            l1: l.L1,
            l2: l.L2,
            l3: l.L3,
            l4: l.L4,
            l5: l.L5,
            l6: l.L6,
            l7: l.L7,
            l8: l.L8,
        }
    }
}

/// One row of the DH table: `A_i = Rz(θ_i + θ_i0)·Tz(d_i)·Tx(a_i)·Rx(α_i)`. The angles are
/// whole degrees, so that a table in degrees (the calibration's) is exact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhRow {
    /// θ_i0 (degrees).
    pub theta0_deg: f64,
    /// d_i (mm).
    pub d: f64,
    /// a_i (mm).
    pub a: f64,
    /// α_i (degrees).
    pub alpha_deg: f64,
}

/// The arm as the kinematics computes with it: the lengths and the constants the closed
/// forms derive from them, computed once per call. Reads as its [`Arm`] (`Deref`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmModel {
    /// The lengths.
    pub arm: Arm,
    /// `sqrt(L4² + L5²)`, axis 3 to the wrist point (mm).
    pub l56: f64,
    /// `atan2(L4, L5)` (rad): the wrist point's angle in the forearm frame.
    pub gamma: f64,
}

impl ArmModel {
    /// The model of `arm`.
    pub fn new(arm: &Arm) -> ArmModel {
        ArmModel {
            arm: *arm,
            l56: libm::sqrt(arm.l4 * arm.l4 + arm.l5 * arm.l5),
            gamma: libm::atan2(arm.l4, arm.l5),
        }
    }

    /// The model of the `L1..L8` view of `ACHS_LANG`.
    pub fn of(l: &TARM_L) -> ArmModel {
        ArmModel::new(&Arm::from(l))
    }
}

impl core::ops::Deref for ArmModel {
    type Target = Arm;
    fn deref(&self) -> &Arm {
        &self.arm
    }
}

/// Sines and cosines of the arm joints, θ2 + θ3 combined as the seed's s3/c3.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmSinCos {
    /// sin θ1.
    pub s1: f64,
    /// cos θ1.
    pub c1: f64,
    /// sin θ2.
    pub s2: f64,
    /// cos θ2.
    pub c2: f64,
    /// sin(θ2 + θ3).
    pub s23: f64,
    /// cos(θ2 + θ3).
    pub c23: f64,
}

impl ArmSinCos {
    /// From θ1, θ2, θ3 (rad).
    pub fn new(t1: f64, t2: f64, t3: f64) -> ArmSinCos {
        let (s1, c1) = libm::sincos(t1);
        let (s2, c2) = libm::sincos(t2);
        let (s23, c23) = libm::sincos(t2 + t3);
        ArmSinCos {
            s1,
            c1,
            s2,
            c2,
            s23,
            c23,
        }
    }
}

/// Largest |angle| for which [`small_sincos`] is exact to rounding (rad).
pub const SMALL_ANGLE_MAX_RAD: f64 = 0.25;

/// sin and cos of `x` with |x| ≤ [`SMALL_ANGLE_MAX_RAD`] by their Taylor polynomials
/// (through x¹³ and x¹⁴: the remainder is below 1e-20 there), without libm's range reduction.
#[inline(always)]
pub fn small_sincos(x: f64) -> (f64, f64) {
    let z = x * x;
    let s = x
        * (1.0
            + z * (-1.0 / 6.0
                + z * (1.0 / 120.0
                    + z * (-1.0 / 5040.0
                        + z * (1.0 / 362880.0
                            + z * (-1.0 / 39916800.0 + z * (1.0 / 6227020800.0)))))));
    let c = 1.0
        + z * (-0.5
            + z * (1.0 / 24.0
                + z * (-1.0 / 720.0
                    + z * (1.0 / 40320.0
                        + z * (-1.0 / 3628800.0
                            + z * (1.0 / 479001600.0 + z * (-1.0 / 87178291200.0)))))));
    (s, c)
}

impl ArmSinCos {
    /// The sines and cosines after turning θ1, θ2, θ3 by `d` (rad), by angle addition: no
    /// libm call when every turn is within [`SMALL_ANGLE_MAX_RAD`] (a Newton step), else
    /// `None`.
    #[inline]
    pub fn turned(&self, d: &[f64; 3]) -> Option<ArmSinCos> {
        let d23 = d[1] + d[2];
        if !(libm::fabs(d[0]) <= SMALL_ANGLE_MAX_RAD
            && libm::fabs(d[1]) <= SMALL_ANGLE_MAX_RAD
            && libm::fabs(d23) <= SMALL_ANGLE_MAX_RAD)
        {
            return None;
        }
        let (sd1, cd1) = small_sincos(d[0]);
        let (sd2, cd2) = small_sincos(d[1]);
        let (sd23, cd23) = small_sincos(d23);
        Some(ArmSinCos {
            s1: self.s1 * cd1 + self.c1 * sd1,
            c1: self.c1 * cd1 - self.s1 * sd1,
            s2: self.s2 * cd2 + self.c2 * sd2,
            c2: self.c2 * cd2 - self.s2 * sd2,
            s23: self.s23 * cd23 + self.c23 * sd23,
            c23: self.c23 * cd23 - self.s23 * sd23,
        })
    }
}

/// `R0_3`, the orientation of frame 3, columns x3, y3, z3.
#[inline]
pub fn r03(a: &ArmSinCos) -> Mat3 {
    [
        [a.s1 * a.s23, a.c1, -a.s1 * a.c23],
        [-a.c1 * a.s23, a.s1, a.c1 * a.c23],
        [a.c23, 0.0, a.s23],
    ]
}

/// The wrist point W (mm): the point of axis 4 at `L5` from frame 3.
#[inline]
pub fn wrist_point(arm: &Arm, a: &ArmSinCos) -> Vec3 {
    let rho = arm.l3 - arm.l2 * a.s2 - arm.l4 * a.s23 + arm.l5 * a.c23;
    [
        -a.s1 * rho,
        a.c1 * rho,
        arm.l1 + arm.l2 * a.c2 + arm.l4 * a.c23 + arm.l5 * a.s23,
    ]
}

/// `R3_6` from the wrist sines and cosines.
#[inline]
pub fn r36(s4: f64, c4: f64, s5: f64, c5: f64, s6: f64, c6: f64) -> Mat3 {
    [
        [-s4 * c5 * c6 - c4 * s6, s4 * c5 * s6 - c4 * c6, s4 * s5],
        [c4 * c5 * c6 - s4 * s6, -c4 * c5 * s6 - s4 * c6, -c4 * s5],
        [s5 * c6, -s5 * s6, c5],
    ]
}

/// The flange origin relative to W, in frame 3 (mm): `L6·(x4 − x5) + L7·z5`.
#[inline]
pub fn flange_from_wrist(arm: &Arm, s4: f64, c4: f64, s5: f64, c5: f64) -> Vec3 {
    let v = 1.0 - c5;
    [
        -arm.l6 * s4 * v + arm.l7 * s4 * s5,
        arm.l6 * c4 * v - arm.l7 * c4 * s5,
        -arm.l6 * s5 + arm.l7 * c5,
    ]
}

/// Direct kinematics: the flange frame in the robot-foot frame for the DH joint variables
/// θ1..θ6 (rad). Also returns the arm sines and cosines, which VTRAN exports.
pub fn dk(arm: &Arm, th: &[f64; 6]) -> (Frame, ArmSinCos) {
    let a = ArmSinCos::new(th[0], th[1], th[2]);
    let (s4, c4) = libm::sincos(th[3]);
    let (s5, c5) = libm::sincos(th[4]);
    let (s6, c6) = libm::sincos(th[5]);
    let r0_3 = r03(&a);
    let w = wrist_point(arm, &a);
    let p3 = flange_from_wrist(arm, s4, c4, s5, c5);
    let d = crate::frame::mat_vec(&r0_3, &p3);
    let r = crate::frame::mat_mul(&r0_3, &r36(s4, c4, s5, c5, s6, c6));
    (
        Frame {
            r,
            p: [w[0] + d[0], w[1] + d[1], w[2] + d[2]],
        },
        a,
    )
}

#[cfg(test)]
// Test code: std's float methods as an independent check (clippy.toml).
#[allow(clippy::disallowed_methods)]
#[allow(clippy::needless_range_loop)]
pub(crate) mod tests {
    use super::*;
    use crate::frame::Frame;

    fn piap120() -> ArmModel {
        crate::fixtures::piap_arm()
    }

    #[test]
    fn small_sincos_and_turned_match_libm() {
        let mut x = -SMALL_ANGLE_MAX_RAD;
        while x <= SMALL_ANGLE_MAX_RAD {
            let (s, c) = small_sincos(x);
            assert!(
                (s - x.sin()).abs() <= 2e-16 && (c - x.cos()).abs() <= 2e-16,
                "{x}"
            );
            x += 0.0137;
        }
        let a = ArmSinCos::new(0.3, -1.2, 2.0);
        let d = [0.1, -0.05, 0.2];
        let b = a.turned(&d).unwrap();
        let w = ArmSinCos::new(0.4, -1.25, 2.2);
        for (got, want) in [
            (b.s1, w.s1),
            (b.c1, w.c1),
            (b.s2, w.s2),
            (b.c2, w.c2),
            (b.s23, w.s23),
            (b.c23, w.c23),
        ] {
            assert!((got - want).abs() < 1e-15, "{got} vs {want}");
        }
        assert!(a.turned(&[0.3, 0.0, 0.0]).is_none());
    }

    /// `Rz(θ) · Tz(d) · Tx(a) · Rx(α)`, straight from the definition.
    fn dh(theta: f64, d: f64, a: f64, alpha: f64) -> Frame {
        let (st, ct) = (theta.sin(), theta.cos());
        let (sa, ca) = (alpha.sin(), alpha.cos());
        Frame {
            r: [
                [ct, -st * ca, st * sa],
                [st, ct * ca, -ct * sa],
                [0.0, sa, ca],
            ],
            p: [a * ct, a * st, d],
        }
    }

    /// The product of the six DH transforms of [`Arm::dh_table`].
    fn dk_product(arm: &Arm, th: &[f64; 6]) -> Frame {
        let r = crate::consts::DEG_TO_RAD;
        let t = arm.dh_table();
        let a: [Frame; 6] = core::array::from_fn(|i| {
            dh(
                th[i] + t[i].theta0_deg * r,
                t[i].d,
                t[i].a,
                t[i].alpha_deg * r,
            )
        });
        a.iter().skip(1).fold(a[0], |acc, x| acc.mul(x))
    }

    #[test]
    fn closed_form_equals_product_on_a_grid() {
        let arm = piap120();
        let mut worst: f64 = 0.0;
        for k in 0..500 {
            let f = k as f64;
            let th = [
                f * 0.37,
                f * -0.21 + 0.1,
                f * 0.53,
                f * 1.7,
                f * 0.91 - 2.0,
                f * -2.3,
            ];
            let (c, _) = dk(&arm, &th);
            let p = dk_product(&arm, &th);
            for i in 0..3 {
                worst = worst.max((c.p[i] - p.p[i]).abs() / 1000.0);
                for j in 0..3 {
                    worst = worst.max((c.r[i][j] - p.r[i][j]).abs());
                }
            }
        }
        assert!(worst < 1e-12, "worst relative deviation {worst}");
    }

    #[test]
    fn seed_equations_16_to_27_with_l1_l7_zero() {
        // The seed's (16)-(27), s3/c3 read as sin/cos(θ2+θ3). Its printed p_x, p_y carry OCR
        // slips; n, o, a and p_z are compared as printed, p_x and p_y rederived.
        let arm = ArmModel::new(&Arm {
            l1: 0.0,
            l7: 0.0,
            ..*piap120()
        });
        let th = [0.3, -0.4, 0.9, 1.2, 0.7, -0.5];
        let (f, _) = dk(&arm, &th);
        let (s1, c1) = (th[0].sin(), th[0].cos());
        let (s2, c2) = (th[1].sin(), th[1].cos());
        let (s3, c3) = ((th[1] + th[2]).sin(), (th[1] + th[2]).cos());
        let (s4, c4) = (th[3].sin(), th[3].cos());
        let (s5, c5) = (th[4].sin(), th[4].cos());
        let (s6, c6) = (th[5].sin(), th[5].cos());
        let (l2, l3, l4, l5, l6) = (arm.l2, arm.l3, arm.l4, arm.l5, arm.l6);
        let nz = (-c3 * s4 * c5 + s3 * s5) * c6 - c3 * c4 * s6;
        let oz = -(-c3 * s4 * c5 + s3 * s5) * s6 - c3 * c4 * c6;
        let ax = -(-s1 * s3 * s4 + c1 * c4) * s5 - s1 * c3 * c5;
        let ay = -(c1 * s3 * s4 + s1 * c4) * s5 + c1 * c3 * c5;
        let az = c3 * s4 * s5 + s3 * c5;
        let nx =
            ((-s1 * s3 * s4 + c1 * c4) * c5 - s1 * c3 * s5) * c6 + (-s1 * s3 * c4 - c1 * s4) * s6;
        let pz = c3 * s4 * c5 * l6 - s3 * s5 * l6 - c3 * s4 * l6 + s3 * l5 + c3 * l4 + c2 * l2;
        let rho = l3 - s3 * l4 - s2 * l2 + c3 * l5;
        let px = -(-s1 * s3 * s4 + c1 * c4) * c5 * l6
            + s1 * c3 * s5 * l6
            + (-s1 * s3 * s4 + c1 * c4) * l6
            - s1 * rho;
        let expect = [
            (f.r[2][0], nz),
            (f.r[2][1], oz),
            (f.r[0][2], ax),
            (f.r[1][2], ay),
            (f.r[2][2], az),
            (f.r[0][0], nx),
            (f.p[2], pz),
            (f.p[0], px),
        ];
        for (k, (got, want)) in expect.iter().enumerate() {
            assert!(
                (got - want).abs() < 1e-9,
                "term {k}: got {got}, seed {want}"
            );
        }
    }

    #[test]
    fn wrist_point_is_on_axis_4_and_independent_of_the_wrist() {
        let arm = piap120();
        let a = ArmSinCos::new(0.2, 0.3, -0.4);
        let w = wrist_point(&arm, &a);
        let f = dk_product(&arm, &[0.2, 0.3, -0.4, 0.0, 0.0, 0.0]);
        // With θ5 = 0 the flange is W + L7·z6, z6 = z3.
        let z = [f.r[0][2], f.r[1][2], f.r[2][2]];
        for i in 0..3 {
            assert!((f.p[i] - arm.l7 * z[i] - w[i]).abs() < 1e-9);
        }
    }
}
