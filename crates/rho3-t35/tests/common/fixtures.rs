//! Arms and records shared by the integration tests and the benchmarks (each binary
//! includes this file with `#[path]` and uses a part of it).
#![allow(dead_code)]

use rho3_t35::dk::Arm;
use rho3_t35::{TARM_L, TTRAN};

/// The PIAP 120 kg arm with L1 = 450 mm and L7 = 80 mm (the unit tests' `piap120`).
pub fn piap_arm() -> Arm {
    Arm::new(&TARM_L {
        L1: 450.0,
        L2: 1150.0,
        L3: 350.0,
        L4: 41.0,
        L5: 1200.0,
        L6: 120.0,
        L7: 80.0,
        L8: 0.0,
    })
}

/// A demanding record: other lengths, negative PM_1, all couplings, base and tool offsets,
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
