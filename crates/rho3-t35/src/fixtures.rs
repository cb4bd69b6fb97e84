//! Reference machines of the unit tests, the integration tests, the benchmarks and the pose
//! sets of `rho3-bench`: one definition, so that they measure the same arm.

use crate::dk::{Arm, ArmModel};
use crate::layout::TTRAN;

/// The PIAP 120 kg arm with L1 = 450 mm and L7 = 80 mm (mm).
pub const PIAP_ARM: Arm = Arm {
    l1: 450.0,
    l2: 1150.0,
    l3: 350.0,
    l4: 41.0,
    l5: 1200.0,
    l6: 120.0,
    l7: 80.0,
    l8: 0.0,
};

/// [`PIAP_ARM`] as the kinematics computes with it.
pub fn piap_arm() -> ArmModel {
    ArmModel::new(&PIAP_ARM)
}

/// A demanding record: other lengths, negative `PM_1`, all couplings, base and tool offsets,
/// `axes` axes.
pub fn ext_tran(axes: i8) -> TTRAN {
    let mut tran = TTRAN::t35(
        [450.0, 1250.0, 400.0, 60.0, 1350.0, 150.0, 90.0],
        [0.1, -0.05, 0.02, 1.0],
        -1,
        axes,
    );
    tran.RK_OFFSET = [1200.0, -300.0, 150.0, 30.0, 5.0, -3.0];
    tran.FLANSCH_KORR = [10.0, -20.0, 250.0, 15.0, -30.0, 45.0];
    tran
}

/// Working ranges of axes 1..6 of an arm of this kind (degrees): the benchmarks' pose sets.
pub const WORKING_RANGES_DEG: [(f64, f64); 6] = [
    (-170.0, 170.0),
    (-60.0, 60.0),
    (-80.0, 70.0),
    (-170.0, 170.0),
    (-120.0, 120.0),
    (-170.0, 170.0),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_records_initialise() {
        let mut t35 = crate::T35::default();
        for axes in [6, 8] {
            assert_eq!(t35.trafo_init35(&ext_tran(axes), 1), Ok(()), "axes {axes}");
        }
        let m = piap_arm();
        assert_eq!(m.arm, PIAP_ARM);
        assert_eq!(m.l56, (41.0f64 * 41.0 + 1200.0 * 1200.0).sqrt());
        assert!(WORKING_RANGES_DEG.iter().all(|(a, b)| a < b));
    }
}
