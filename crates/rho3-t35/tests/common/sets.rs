//! Poses on the singular sets of the T35 arm (docs/kinematics.md, "The singular sets"), as a
//! user types them or as VTRAN gives them, on piap120 and on an eccentric arm with couplings,
//! base, tool and PM_1 = −1. Shared by the singular-set harness, its property tests and the
//! firmware-like paths through each set.
#![allow(dead_code)]
// Test code: std's float methods (clippy.toml refuses them in the numerics, issue 14).
#![allow(clippy::disallowed_methods)]
#![allow(clippy::needless_range_loop)]

use rho3_t35::frame::{oat_from_rot, rot_oat, Frame};
use rho3_t35::*;

use super::lcg::Lcg;

/// The arm lengths L1..L7 of piap120 (mm).
pub const PIAP120_L: [f64; 7] = [0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0];
/// The eccentric arm with base height and flange distance (mm).
pub const EXT_L: [f64; 7] = [450.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 80.0];
/// Its couplings F1..F4.
pub const EXT_F: [f64; 4] = [0.1, -0.05, 0.02, 1.0];
/// Its base (mm, degrees).
pub const EXT_BASE: [f64; 6] = [1200.0, -350.0, 150.0, 30.0, 4.0, -2.5];
/// Its tool (mm, degrees).
pub const EXT_TOOL: [f64; 6] = [20.0, 10.0, 180.0, 15.0, -30.0, 45.0];

/// One of the two arms of the harness.
pub struct ArmCase {
    /// Its name in the tables.
    pub name: &'static str,
    /// The machine data.
    pub tran: TTRAN,
}

impl ArmCase {
    /// A fresh T35 with this arm in slot 1.
    pub fn t35(&self) -> T35 {
        let mut t = T35::default();
        t.trafo_init35(&self.tran, 1).unwrap();
        t
    }

    /// The lengths.
    pub fn l(&self) -> [f64; 7] {
        core::array::from_fn(|i| self.tran.ACHS_LANG.vec()[i])
    }

    /// The couplings.
    pub fn f(&self) -> [f64; 4] {
        core::array::from_fn(|i| self.tran.KOPPL_FAKTOR.vec()[i])
    }

    /// PM_1.
    pub fn pm(&self) -> f64 {
        self.tran.RESERV1_BYTE as f64
    }

    /// Base and tool frames (rad inside).
    fn frames(&self) -> (Frame, Frame) {
        let f = |v: &[f64; 6]| {
            Frame::from_xyz_oat(
                [v[0], v[1], v[2]],
                [v[3].to_radians(), v[4].to_radians(), v[5].to_radians()],
            )
        };
        (f(&self.tran.RK_OFFSET), f(&self.tran.FLANSCH_KORR))
    }

    /// The TCP (x, y, z mm, O, A, T degrees) of the flange frame `flange` (robot-foot frame).
    pub fn rk_of_flange(&self, flange: &Frame) -> [f64; 6] {
        let (b, t) = self.frames();
        let tcp = b.mul(flange).mul(&t);
        let oat = oat_from_rot(&tcp.r, [0.0; 3], 1e-14).unwrap().oat;
        [
            tcp.p[0],
            tcp.p[1],
            tcp.p[2],
            oat[0].to_degrees(),
            oat[1].to_degrees(),
            oat[2].to_degrees(),
        ]
    }

    /// Machine axes MK1..6 (degrees) of DH joint variables θ (degrees): the inverse of the
    /// coupling (zero offsets 0).
    pub fn mk_of_dh(&self, th: &[f64; 6]) -> [f64; 6] {
        let [f1, f2, f3, f4] = self.f();
        let pm = self.pm();
        let g: [f64; 6] = core::array::from_fn(|i| pm * th[i]);
        let (m1, m2, m4) = (g[0], g[1], g[3]);
        let m3 = g[2] - f4 * m2;
        let m5 = g[4] - f1 * m4;
        let m6 = g[5] - f2 * m4 - f3 * m5;
        [m1, m2, m3, m4, m5, m6]
    }
}

/// piap120 without base and tool.
pub fn piap120() -> ArmCase {
    ArmCase {
        name: "piap120",
        tran: TTRAN::t35(PIAP120_L, [0.0; 4], 1, 6),
    }
}

/// The eccentric arm with couplings, base, tool and PM_1 = −1.
pub fn eccentric() -> ArmCase {
    let mut tran = TTRAN::t35(EXT_L, EXT_F, -1, 6);
    tran.RK_OFFSET = EXT_BASE;
    tran.FLANSCH_KORR = EXT_TOOL;
    ArmCase {
        name: "eccentric",
        tran,
    }
}

/// The singular sets of the harness.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Set {
    /// Tool axis (z6) vertical with the flange on axis 1: axis 1 free.
    Axis1,
    /// θ5 = 0: axes 4 and 6 in line, only θ4 + θ6 is determined.
    Wrist,
    /// Both: axes 1, 4 and 6 in line.
    Both,
}

impl Set {
    /// Every set.
    pub const ALL: [Set; 3] = [Set::Axis1, Set::Wrist, Set::Both];

    /// The table's label.
    pub fn label(&self) -> &'static str {
        match self {
            Set::Axis1 => "tool vertical, wrist above axis 1",
            Set::Wrist => "θ5 = 0 exactly",
            Set::Both => "both",
        }
    }

    /// Poses per arm.
    pub fn poses(&self) -> usize {
        match self {
            Set::Axis1 | Set::Both => 96,
            Set::Wrist => 400,
        }
    }
}

/// A pose on a set: the TCP (x, y, z mm, O, A, T degrees) and the machine axes of one
/// member (degrees).
pub struct SetPose {
    /// The TCP.
    pub rk: [f64; 6],
    /// One member of the continuum (machine axes, degrees).
    pub member: [f64; 6],
}

/// Pose `k` of set `set` on arm `a`, with round numbers where the set allows them.
pub fn set_pose(a: &ArmCase, set: Set, k: usize, rng: &mut Lcg) -> SetPose {
    let l = a.l();
    match set {
        Set::Axis1 => {
            // The flange on axis 1 at a round height, z6 up or down, round turn about it.
            let heights = [1400.0, 1500.0, 1600.0, 1700.0, 1800.0, 1900.0];
            let h = l[0] + heights[k % heights.len()];
            let down = (k / heights.len()) % 2 == 0;
            let o = [0.0, 30.0, 90.0, 135.0, -45.0, 180.0, -90.0, 10.0][(k / 12) % 8];
            let r = rot_oat(
                f64::to_radians(o),
                0.0,
                if down { core::f64::consts::PI } else { 0.0 },
            );
            let flange = Frame {
                r,
                p: [0.0, 0.0, h],
            };
            let rk = a.rk_of_flange(&flange);
            SetPose {
                rk,
                member: [f64::NAN; 6],
            }
        }
        Set::Wrist => {
            // Round DH joints with θ5 = 0.
            let mut th = [0.0; 6];
            for i in [0, 1, 2, 3, 5] {
                th[i] = (rng.range(-18.0, 18.0).round()) * 10.0;
            }
            th[1] = th[1].clamp(-80.0, 80.0);
            th[2] = th[2].clamp(-120.0, 120.0);
            let mk = a.mk_of_dh(&th);
            let mut t = a.t35();
            let mut m = [0.0; 20];
            m[..6].copy_from_slice(&mk);
            let mut rk = [0.0; 20];
            t.vtranp35(&m, &mut rk, 1).unwrap();
            SetPose {
                rk: core::array::from_fn(|i| rk[i]),
                member: mk,
            }
        }
        Set::Both => {
            // Axes 1, 4, 6 in line: θ2 + θ3 = ±90°, W on axis 1, θ5 = 0.
            let up = k % 2 == 0;
            let s23: f64 = if up { 1.0 } else { -1.0 };
            // ρ = L3 − L2·s2 − L4·s23 = 0.
            let s2 = (l[2] - l[3] * s23) / l[1];
            let mut t2 = s2.asin().to_degrees();
            if (k / 2) % 2 == 1 {
                t2 = 180.0 - t2;
            }
            let t3 = if up { 90.0 } else { -90.0 } - t2;
            let t1 = [0.0, 45.0, -90.0, 170.0, 30.0, -135.0][(k / 4) % 6];
            let t4 = [0.0, 60.0, -120.0, 180.0][(k / 24) % 4];
            let t6 = rng.range(-18.0, 18.0).round() * 10.0;
            let th = [t1, t2, t3, t4, 0.0, t6];
            let mk = a.mk_of_dh(&th);
            let mut t = a.t35();
            let mut m = [0.0; 20];
            m[..6].copy_from_slice(&mk);
            let mut rk = [0.0; 20];
            t.vtranp35(&m, &mut rk, 1).unwrap();
            SetPose {
                rk: core::array::from_fn(|i| rk[i]),
                member: mk,
            }
        }
    }
}

/// Random old values: uniform over ±180° per axis.
pub fn old_values(rng: &mut Lcg) -> [f64; 20] {
    let mut old = [0.0; 20];
    for v in old.iter_mut().take(6) {
        *v = rng.range(-180.0, 180.0);
    }
    old
}

/// The L∞ distance of the first six axes (degrees).
pub fn linf(a: &[f64], b: &[f64]) -> f64 {
    (0..6).fold(0.0f64, |m, i| m.max((a[i] - b[i]).abs()))
}

/// The flange position error of machine axes `mk` for the TCP `rk` (mm) and the orientation
/// error (rad), through VTRAN.
pub fn pose_error(t: &mut T35, mk: &[f64; 20], rk: &[f64; 6]) -> (f64, f64) {
    let mut got = [0.0; 20];
    got[3..6].copy_from_slice(&rk[3..6]);
    t.vtranp35(mk, &mut got, 1).unwrap();
    let dp = (0..3).fold(0.0f64, |m, i| m.max((got[i] - rk[i]).abs()));
    let r = |v: &[f64]| rot_oat(v[3].to_radians(), v[4].to_radians(), v[5].to_radians());
    let dr = rho3_t35::geom::rot_angle_between(&r(&got), &r(rk));
    (dp, dr)
}
