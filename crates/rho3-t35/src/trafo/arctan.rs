//! `ARC_TAN`: the seed's 4-quadrant arctangent, ported bug for bug.

use crate::consts::{EPS_ARC, PI_, PI_HALBE};

/// The seed's `ARC_TAN(Z, N)`: the angle of (N, Z) in −180°..180°, in radians.
///
/// Kept bug-compatible because firmware may call it: it uses `PI_ = 3.1415927` and
/// `PI_HALBE = 1.5707963` (off by 4.6e-8 rad), treats |N| ≤ `EPS_ARC` as zero (so it returns
/// ±`PI_HALBE` for |Z| > `EPS_ARC`, else 0), and for N < 0 with Z = 0 returns
/// `ARCTAN(0) − PI_` = −`PI_`. The kinematics never calls it; it uses `atan2`.
#[allow(non_snake_case)]
pub fn ARC_TAN(Z: f64, N: f64) -> f64 {
    if libm::fabs(N) > EPS_ARC {
        if N > 0.0 {
            libm::atan(Z / N)
        } else if Z > 0.0 {
            libm::atan(Z / N) + PI_
        } else {
            libm::atan(Z / N) - PI_
        }
    } else if libm::fabs(Z) > EPS_ARC {
        if Z > 0.0 {
            PI_HALBE
        } else {
            -PI_HALBE
        }
    } else {
        0.0
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;

    #[test]
    fn quadrants_and_quirks() {
        assert_eq!(ARC_TAN(0.0, 1.0), 0.0);
        assert!((ARC_TAN(1.0, 1.0) - core::f64::consts::FRAC_PI_4).abs() < 1e-15);
        // Second and third quadrants use the truncated PI_.
        assert_eq!(ARC_TAN(1.0, -1.0), libm::atan(-1.0) + PI_);
        assert_eq!(ARC_TAN(-1.0, -1.0), libm::atan(1.0) - PI_);
        // Z = 0, N < 0 falls into the "Z <= 0" branch: -PI_, not +PI.
        assert_eq!(ARC_TAN(0.0, -1.0), -PI_);
    }

    #[test]
    fn eps_arc_edges() {
        // |N| exactly EPS_ARC counts as zero.
        assert_eq!(ARC_TAN(1.0, EPS_ARC), PI_HALBE);
        assert_eq!(ARC_TAN(-1.0, -EPS_ARC), -PI_HALBE);
        // Just above EPS_ARC the true arctangent is used.
        let n = EPS_ARC * 1.0000001;
        assert_eq!(ARC_TAN(1.0, n), libm::atan(1.0 / n));
        // Both within EPS_ARC: 0.
        assert_eq!(ARC_TAN(EPS_ARC, EPS_ARC), 0.0);
        assert_eq!(ARC_TAN(-EPS_ARC, 0.0), 0.0);
        assert_eq!(ARC_TAN(EPS_ARC * 1.0000001, 0.0), PI_HALBE);
        assert_eq!(ARC_TAN(0.0, -0.0), 0.0);
    }
}
