//! Shared by the unit tests of the path layer: the piap120 arm (no tool) in a slot, and
//! axis limits.

use crate::consts::DEG_TO_RAD;
use crate::cp::{AxisLimits, CpLimits, Dyn};
use crate::frame::Frame;
use crate::layout::{REALFELD, TTRAFO_GLOBAL, TTRAN};

pub(crate) fn slot() -> TTRAFO_GLOBAL {
    let mut g = TTRAFO_GLOBAL::zeroed();
    let tran = TTRAN::t35(
        [0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0],
        [0.0; 4],
        1,
        6,
    );
    g.trafo_init35(&tran).unwrap();
    g
}

pub(crate) fn axes(v: [f64; 6]) -> REALFELD {
    let mut mk = [0.0; 20];
    mk[..6].copy_from_slice(&v);
    mk
}

/// The TCP frame of `mk` and its O, A, T (deg).
pub(crate) fn pose(g: &mut TTRAFO_GLOBAL, mk: &REALFELD) -> (Frame, [f64; 3]) {
    let mut rk = [0.0; 20];
    g.vtran(mk, &mut rk).unwrap();
    let f = Frame::from_xyz_oat(
        [rk[0], rk[1], rk[2]],
        [rk[3] * DEG_TO_RAD, rk[4] * DEG_TO_RAD, rk[5] * DEG_TO_RAD],
    );
    (f, [rk[3], rk[4], rk[5]])
}

pub(crate) const WIDE: AxisLimits = AxisLimits {
    vel: [1e9; 6],
    acc: [1e12; 6],
    jerk: [1e15; 6],
};

pub(crate) const AXES: AxisLimits = AxisLimits {
    vel: [120.0, 115.0, 120.0, 280.0, 250.0, 350.0],
    acc: [400.0, 400.0, 400.0, 900.0, 900.0, 1200.0],
    jerk: [4000.0, 4000.0, 4000.0, 9000.0, 9000.0, 12000.0],
};

pub(crate) fn cart(v: f64) -> CpLimits {
    let d = |vel: f64, acc: f64| Dyn {
        vel,
        acc,
        dec: acc,
        jerk: 10.0 * acc,
    };
    CpLimits {
        path: d(v, 2300.0),
        ori1: d(90.0, 200.0),
        ori2: d(90.0, 200.0),
    }
}
