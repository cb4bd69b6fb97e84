//! How close axes are to the arm's singular sets, for the motion layer's reach checks: a
//! controller checks a CP move's end pose before it moves (reachable, inside the joint
//! ranges, not exactly singular), and names the cause when a move stops mid-path.
//!
//! Three measures of the machine axes, from the DH joint variables of the slot's coupling:
//! - **wrist**: `|sin θ5|`: axes 4 and 6 aligned at θ5 = 0 (or 180°), where only θ4 + θ6 is
//!   fixed;
//! - **elbow**: `|cos(θ3 + γ)|`, γ = atan2(L4, L5): 0 with the arm stretched or folded, the
//!   reach boundary (the elbow flag of the configuration labels changes there);
//! - **shoulder**: the wrist point's distance ρ from axis 1 (mm), measured as the
//!   configuration labels measure it; 0 with the wrist point on axis 1.
//!
//! A pose is *exactly* singular when a measure is at or below the slot's own threshold
//! (`EPS_WRIST`, `EPS_AUSGESTRECKT`, `EPS_AXIS1`): there RTRANP35 keeps old values and the
//! configuration is not defined. *Near* uses the wider thresholds below, for messages only.
//! Work: one coupling and a handful of `sin`/`cos`; no iteration, no allocation.

use crate::consts::DEG_TO_RAD;
use crate::dk::{ArmModel, ArmSinCos};
use crate::kin::coupling::Coupling;
use crate::layout::{REALFELD, TTRAFO_GLOBAL};

/// A message calls the wrist near-singular below this `|sin θ5|` (dimensionless; 5°).
pub const NEAR_WRIST_SIN: f64 = 0.087_155_742_747_658_17;
/// A message calls the arm near-stretched (or near-folded) below this `|cos(θ3 + γ)|`
/// (dimensionless; about 3° from the boundary).
pub const NEAR_ELBOW_COS: f64 = 0.052_335_956_242_943_83;
/// A message calls the shoulder near-singular below this wrist-point distance from axis 1
/// (mm).
pub const NEAR_SHOULDER_MM: f64 = 50.0;

/// The three singularity measures of one set of axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmMeasures {
    /// `|sin θ5|` (dimensionless).
    pub wrist: f64,
    /// `|cos(θ3 + γ)|` (dimensionless).
    pub elbow: f64,
    /// `|ρ|`, the wrist point's distance from axis 1 along the arm's facing (mm).
    pub shoulder_mm: f64,
}

/// Which singular set.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Singularity {
    /// θ5 = 0: axes 4 and 6 aligned.
    #[error("wrist singularity (axes 4 and 6 aligned)")]
    Wrist,
    /// The arm stretched or folded: the reach boundary.
    #[error("reach boundary (arm stretched or folded)")]
    Elbow,
    /// The wrist point on axis 1.
    #[error("shoulder singularity (wrist point on axis 1)")]
    Shoulder,
}

/// The measures of machine axes `mk` (deg) on slot `g`.
pub fn measures(g: &TTRAFO_GLOBAL, mk: &REALFELD) -> ArmMeasures {
    let cp = Coupling::of(g);
    let m: [f64; 6] = core::array::from_fn(|i| mk[i] * DEG_TO_RAD);
    let th = cp.couple(&m);
    let arm = ArmModel::of(g.ARM.l());
    let a = ArmSinCos::new(th[0], th[1], th[2]);
    let rho = arm.l3 - arm.l2 * a.s2 - arm.l4 * a.s23 + arm.l5 * a.c23;
    ArmMeasures {
        wrist: libm::fabs(libm::sin(th[4])),
        elbow: libm::fabs(libm::cos(th[2] + arm.gamma)),
        shoulder_mm: libm::fabs(rho),
    }
}

/// The singular set `mk` lies on exactly (within the slot's thresholds), if any.
pub fn exact_singularity(g: &TTRAFO_GLOBAL, mk: &REALFELD) -> Option<Singularity> {
    let v = g.VAR.v34();
    let m = measures(g, mk);
    if m.wrist <= v.EPS_WRIST {
        Some(Singularity::Wrist)
    } else if m.elbow <= v.EPS_AUSGESTRECKT.max(v.EPS_EINGEKLAFFT) {
        Some(Singularity::Elbow)
    } else if m.shoulder_mm <= v.EPS_AXIS1 {
        Some(Singularity::Shoulder)
    } else {
        None
    }
}

/// The singular set `mk` is nearest to, relative to the `NEAR_*` thresholds, when it is
/// within one of them; with the measure (`|sin θ5|`, `|cos(θ3 + γ)|` or mm).
pub fn near_singularity(g: &TTRAFO_GLOBAL, mk: &REALFELD) -> Option<(Singularity, f64)> {
    let m = measures(g, mk);
    let cands = [
        (Singularity::Wrist, m.wrist, NEAR_WRIST_SIN),
        (Singularity::Elbow, m.elbow, NEAR_ELBOW_COS),
        (Singularity::Shoulder, m.shoulder_mm, NEAR_SHOULDER_MM),
    ];
    let mut best: Option<(Singularity, f64, f64)> = None;
    for (s, x, lim) in cands {
        let rel = x / lim;
        if rel < 1.0 && best.map_or(true, |b| rel < b.2) {
            best = Some((s, x, rel));
        }
    }
    best.map(|(s, x, _)| (s, x))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::path::testing::{axes, slot};

    #[test]
    fn the_measures_find_each_singular_set() {
        let g = slot();
        // A5 = 0 with no coupling of axis 5 on piap120: the wrist is singular.
        let w = axes([10.0, 5.0, -10.0, 20.0, 0.0, -30.0]);
        assert_eq!(exact_singularity(&g, &w), Some(Singularity::Wrist));
        assert_eq!(
            near_singularity(&g, &w).map(|x| x.0),
            Some(Singularity::Wrist)
        );
        let ok = axes([10.0, 5.0, -10.0, 20.0, 40.0, -30.0]);
        assert_eq!(exact_singularity(&g, &ok), None);
        assert_eq!(near_singularity(&g, &ok), None);
        let m = measures(&g, &ok);
        assert!(
            (m.wrist - libm::sin(40.0 * DEG_TO_RAD)).abs() < 1e-12,
            "{m:?}"
        );
        // 2° from the wrist singularity: near, not exact.
        let n = axes([10.0, 5.0, -10.0, 20.0, 2.0, -30.0]);
        assert_eq!(exact_singularity(&g, &n), None);
        let (s, x) = near_singularity(&g, &n).unwrap();
        assert_eq!(s, Singularity::Wrist);
        assert!((x - libm::sin(2.0 * DEG_TO_RAD)).abs() < 1e-12);
        // The elbow angle that stretches the arm: θ3 = -γ.
        let arm = ArmModel::of(g.ARM.l());
        let stretched = axes([10.0, 5.0, -arm.gamma / DEG_TO_RAD + 90.0, 20.0, 40.0, -30.0]);
        let e = measures(&g, &stretched).elbow;
        let straight = axes([10.0, 5.0, -arm.gamma / DEG_TO_RAD, 20.0, 40.0, -30.0]);
        let e0 = measures(&g, &straight).elbow;
        // One of the two is the boundary (cos = 0), the other the elbow straight up (cos = 1).
        assert!(e.min(e0) < 1e-12 && e.max(e0) > 1.0 - 1e-12, "{e} {e0}");
    }
}
