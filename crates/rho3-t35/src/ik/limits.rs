//! The tolerances and the iteration bound of the transformation: case 34's `TOL_POS` ..
//! `MAX_ITER`, the `[limits]` of the machine data, and what the IK and VTRAN's orientation
//! conversion read.

use crate::consts::*;
use crate::error::TransErr;

/// Tolerances and bound of the IK (and VTRAN's `EPS_CA`) that machine data may set
/// (`[limits]`); the slot holds them in case 34 ([`crate::TTRAFO_GLOBAL::limits`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// `TOL_POS`: the IK stops when the flange position error is at most this (mm).
    pub tol_pos: f64,
    /// `EPS_WRIST`: |sin θ5| at or below which θ4 keeps its old value (dimensionless).
    pub eps_wrist: f64,
    /// `EPS_AXIS1`: distance of W from axis 1 at or below which the start keeps θ1 old (mm).
    pub eps_axis1: f64,
    /// `EPS_AXIS2`: distance of W from axis 2 at or below which RTRAN fails with code 4 (mm).
    pub eps_axis2: f64,
    /// `EPS_AUSGESTRECKT`: reach tolerance on the elbow sine at the stretched arm
    /// (dimensionless).
    pub eps_stretched: f64,
    /// `EPS_EINGEKLAFFT`: reach tolerance on the elbow sine at the folded arm (dimensionless).
    pub eps_folded: f64,
    /// `EPS_CA`: |cos A| at or below which O, A, T are singular (dimensionless; VTRAN).
    pub eps_ca: f64,
    /// `MAX_ITER`: bound on the outer iterations per Newton start, 1..=[`MAX_ITER_LIMIT`].
    pub max_iter: i16,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            tol_pos: DEFAULT_TOL_POS,
            eps_wrist: DEFAULT_EPS_WRIST,
            eps_axis1: DEFAULT_EPS_AXIS1,
            eps_axis2: DEFAULT_EPS_AXIS2,
            eps_stretched: DEFAULT_EPS_AUSGESTRECKT,
            eps_folded: DEFAULT_EPS_EINGEKLAFFT,
            eps_ca: DEFAULT_EPS_CA,
            max_iter: DEFAULT_MAX_ITER,
        }
    }
}

impl Limits {
    /// `Ok` when every tolerance is finite and > 0 and `max_iter` is in
    /// 1..=[`MAX_ITER_LIMIT`]; else code 10 ([`TransErr::InvalidMachineData`]).
    pub fn validate(&self) -> Result<(), TransErr> {
        let tols = [
            self.tol_pos,
            self.eps_wrist,
            self.eps_axis1,
            self.eps_axis2,
            self.eps_stretched,
            self.eps_folded,
            self.eps_ca,
        ];
        if tols.iter().any(|x| !(x.is_finite() && *x > 0.0))
            || !(1..=MAX_ITER_LIMIT).contains(&self.max_iter)
        {
            return Err(TransErr::InvalidMachineData);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_documented_constants_and_valid() {
        let d = Limits::default();
        assert_eq!(
            (d.tol_pos, d.eps_ca, d.max_iter),
            (DEFAULT_TOL_POS, DEFAULT_EPS_CA, DEFAULT_MAX_ITER)
        );
        assert_eq!(d.validate(), Ok(()));
    }

    #[test]
    fn every_tolerance_and_the_bound_are_checked() {
        let bad: [fn(&mut Limits); 10] = [
            |l| l.tol_pos = 0.0,
            |l| l.eps_wrist = -1e-9,
            |l| l.eps_axis1 = f64::NAN,
            |l| l.eps_axis2 = f64::INFINITY,
            |l| l.eps_stretched = 0.0,
            |l| l.eps_folded = -0.0,
            |l| l.eps_ca = f64::NEG_INFINITY,
            |l| l.max_iter = 0,
            |l| l.max_iter = MAX_ITER_LIMIT + 1,
            |l| l.max_iter = -3,
        ];
        for (k, f) in bad.iter().enumerate() {
            let mut l = Limits::default();
            f(&mut l);
            assert_eq!(
                l.validate(),
                Err(TransErr::InvalidMachineData),
                "case {k}: {l:?}"
            );
        }
        let edge = Limits {
            max_iter: MAX_ITER_LIMIT,
            tol_pos: f64::MIN_POSITIVE,
            ..Limits::default()
        };
        assert_eq!(edge.validate(), Ok(()));
    }
}
