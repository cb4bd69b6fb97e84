//! `[dynamics]`: the axis speed, acceleration and jerk limits of axes 1–6, which the motion
//! layer (CP and PTP moves) checks every IPO cycle. The transformation itself ignores them.
//!
//! Each key is optional; an absent key takes the documented default below. The defaults are
//! typical of a 120–150 kg six-axis robot of the PIAP's class (the seed gives none): the
//! main axes near 120 deg/s, the wrist axes 250–350 deg/s.

use rho3_t35::cp::AxisLimits;

/// Default axis speed limits A1..A6 (deg/s).
pub const DEFAULT_SPEED_DEG_S: [f64; 6] = [120.0, 115.0, 120.0, 280.0, 250.0, 350.0];
/// Default axis acceleration limits A1..A6 (deg/s²).
pub const DEFAULT_ACCEL_DEG_S2: [f64; 6] = [400.0, 400.0, 400.0, 900.0, 900.0, 1200.0];
/// Default axis jerk limits A1..A6 (deg/s³): ten times the acceleration (0.1 s ramps).
pub const DEFAULT_JERK_DEG_S3: [f64; 6] = [4000.0, 4000.0, 4000.0, 9000.0, 9000.0, 12000.0];

/// The keys of `[dynamics]`.
pub(crate) const DYNAMICS_KEYS: &[&str] = &["speed_deg_s", "accel_deg_s2", "jerk_deg_s3"];

/// `[dynamics]` (optional): axis limits of axes 1–6; `None` takes the default.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DynamicsSection {
    /// `speed_deg_s`: speed limits A1..A6 (deg/s, each finite and > 0).
    pub speed_deg_s: Option<[f64; 6]>,
    /// `accel_deg_s2`: acceleration limits A1..A6 (deg/s², each finite and > 0).
    pub accel_deg_s2: Option<[f64; 6]>,
    /// `jerk_deg_s3`: jerk limits A1..A6 (deg/s³, each finite and > 0); S-curve moves only
    /// (planned by PTP and `joint`, checked every cycle of every S-curve move).
    pub jerk_deg_s3: Option<[f64; 6]>,
}

impl DynamicsSection {
    /// `true` when no key is given.
    pub fn is_empty(&self) -> bool {
        *self == DynamicsSection::default()
    }

    /// The limits with the defaults filled in.
    pub fn axis_limits(&self) -> AxisLimits {
        AxisLimits {
            vel: self.speed_deg_s.unwrap_or(DEFAULT_SPEED_DEG_S),
            acc: self.accel_deg_s2.unwrap_or(DEFAULT_ACCEL_DEG_S2),
            jerk: self.jerk_deg_s3.unwrap_or(DEFAULT_JERK_DEG_S3),
        }
    }

    /// The given keys with their values, in schema order.
    pub(crate) fn keys(&self) -> [(&'static str, Option<[f64; 6]>); 3] {
        [
            ("speed_deg_s", self.speed_deg_s),
            ("accel_deg_s2", self.accel_deg_s2),
            ("jerk_deg_s3", self.jerk_deg_s3),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_fill_absent_keys() {
        let mut d = DynamicsSection::default();
        assert!(d.is_empty());
        assert_eq!(d.axis_limits().vel, DEFAULT_SPEED_DEG_S);
        d.accel_deg_s2 = Some([1.0; 6]);
        let l = d.axis_limits();
        assert_eq!((l.acc, l.jerk), ([1.0; 6], DEFAULT_JERK_DEG_S3));
        assert!(DEFAULT_SPEED_DEG_S
            .iter()
            .chain(&DEFAULT_ACCEL_DEG_S2)
            .all(|x| *x > 0.0));
    }
}
