//! Constants: the seed's Bosch declarations, the full-precision unit factors the kinematics
//! uses instead, the default tolerances and the named joint and field indices.

// The seed's truncated values of π are the point: kept for firmware, never used inside.
#![allow(clippy::approx_constant)]

/// Seed `GRAD_RAD_FAKTOR = 0.017453292`, kept for firmware that reads it. The kinematics uses
/// [`DEG_TO_RAD`]: the truncated value is off by 5e-10 relative, 1.6e-6 mm at 1 m and 180°.
pub const GRAD_RAD_FAKTOR: f64 = 0.017453292;
/// Seed `RAD_GRAD_FAKTOR = 57.29577951`, kept; the kinematics uses [`RAD_TO_DEG`].
pub const RAD_GRAD_FAKTOR: f64 = 57.29577951;
/// Seed `GRAD_90 = 1.570796327` (rad), kept.
pub const GRAD_90: f64 = 1.570796327;
/// Seed `GRAD_180 = 3.141592654` (rad), kept; the kinematics unwraps with [`core::f64::consts::PI`].
pub const GRAD_180: f64 = 3.141592654;
/// Seed `GRAD_360 = 6.283185307` (rad), kept; the kinematics unwraps with [`core::f64::consts::TAU`].
pub const GRAD_360: f64 = 6.283185307;
/// Seed `PI_ = 3.1415927` (rad), used by [`crate::ARC_TAN`] only.
pub const PI_: f64 = 3.1415927;
/// Seed `PI_HALBE = 1.5707963` (rad), used by [`crate::ARC_TAN`] only.
pub const PI_HALBE: f64 = 1.5707963;
/// Seed `RESET = 0`.
pub const RESET: i16 = 0;
/// Seed `NICHT_AUFGETRETEN = 0`.
pub const NICHT_AUFGETRETEN: i16 = 0;
/// Seed `AUFGETRETEN = 1000`.
pub const AUFGETRETEN: i16 = 1000;
/// Seed `EPS_M5 = 0.00001` ("Rechenungenauigkeit"), the `CA_QUAD` test of VTRAN (dimensionless).
pub const EPS_M5: f64 = 0.00001;
/// Seed `EPS_ARC = 0.000001`, the zero test of [`crate::ARC_TAN`] (dimensionless).
pub const EPS_ARC: f64 = 0.000001;

/// Degrees to radians, full precision (rad/°).
pub const DEG_TO_RAD: f64 = core::f64::consts::PI / 180.0;
/// Radians to degrees, full precision (°/rad).
pub const RAD_TO_DEG: f64 = 180.0 / core::f64::consts::PI;

/// The robot type this transformation serves (`TTRAN.RTYP`, `TTRAFO_GLOBAL.RTYP`).
pub const RTYP_T35: i8 = 35;
/// Fewest axes a T35 kinematics has (`AXANZ`).
pub const AXANZ_MIN: i16 = 6;
/// Most axes a kinematics has (`AXANZ`), `MAX_ACHS`.
pub const AXANZ_MAX: i16 = crate::layout::MAX_ACHS as i16;

/// Default IK stop: TCP position error at most this (mm).
pub const DEFAULT_TOL_POS: f64 = 1e-9;
/// Default singular-wrist threshold on |sin θ5| (dimensionless). Below it θ4 keeps its old
/// value and θ6 takes the rest; the orientation error this allows is at most 2·EPS_WRIST rad,
/// and only for targets within 1e-10 rad of θ5 = 0. It must exceed the |sin θ5| that rounding
/// leaves at an exactly singular target after the IK has converged (measured up to 1e-12).
pub const DEFAULT_EPS_WRIST: f64 = 1e-10;
/// Default distance of the wrist point from axis 1 below which θ1 keeps its old value (mm).
/// The position error this allows is at most this distance, well below [`DEFAULT_TOL_POS`].
pub const DEFAULT_EPS_AXIS1: f64 = 1e-11;
/// Default distance of the wrist point from axis 2 below which RTRAN fails with code 4 (mm).
pub const DEFAULT_EPS_AXIS2: f64 = 1e-6;
/// Default reach tolerance at the stretched arm, on the sine of the elbow angle (dimensionless).
/// 1e-12 moves the reach limit by about 6e-10 mm with the piap120 lengths.
pub const DEFAULT_EPS_AUSGESTRECKT: f64 = 1e-12;
/// Default reach tolerance at the folded arm, on the sine of the elbow angle (dimensionless).
pub const DEFAULT_EPS_EINGEKLAFFT: f64 = 1e-12;
/// Default `EPS_LHW` (mm²): unused, the PIAP arm has no lateral offset (code 5 is reserved).
pub const DEFAULT_EPS_LHW: f64 = 1e-9;
/// Default singular threshold on |cos A| of the O, A, T angles (dimensionless). Below it O
/// keeps its old value; the orientation error this allows is at most this (rad).
pub const DEFAULT_EPS_CA: f64 = 1e-14;
/// Default iteration bound of the IK per start (outer iterations; a call makes at most two
/// starts). The measured p99 is 5 with old values within 0.6°; see `docs/kinematics.md`.
pub const DEFAULT_MAX_ITER: i16 = 30;
/// Largest iteration bound machine data may set (outer iterations).
pub const MAX_ITER_LIMIT: i16 = 200;

/// Largest axis zero offset machine data may set (degrees, `[zero] offset_deg`): a zero
/// offset corrects a calibration error, not a turn of the axis.
pub const MAX_ZERO_OFFSET_DEG: f64 = 180.0;

/// Index of axis 1 in `MK` / of X in `RK` (0-based; Pascal `MK[1]`).
pub const AX1: usize = 0;
/// Index of axis 2 / of Y.
pub const AX2: usize = 1;
/// Index of axis 3 / of Z.
pub const AX3: usize = 2;
/// Index of axis 4 / of O.
pub const AX4: usize = 3;
/// Index of axis 5 / of A.
pub const AX5: usize = 4;
/// Index of axis 6 / of T.
pub const AX6: usize = 5;
/// Index of the first external axis (Pascal `MK[7]`).
pub const AX_EXT: usize = 6;
/// Index of X in `RK`, `RK_OFFSET` and `FLANSCH_KORR`.
pub const RK_X: usize = 0;
/// Index of Y.
pub const RK_Y: usize = 1;
/// Index of Z.
pub const RK_Z: usize = 2;
/// Index of O.
pub const RK_O: usize = 3;
/// Index of A.
pub const RK_A: usize = 4;
/// Index of T.
pub const RK_T: usize = 5;
