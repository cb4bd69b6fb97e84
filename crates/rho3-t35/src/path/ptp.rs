//! PTP motion, one IPO cycle at a time: every axis on one synchronised profile, the TCP by
//! VTRANP35 for the record, the axis checks.

// Axis loops index several arrays in parallel (MK, speeds, limits): indices read clearer.
#![allow(clippy::needless_range_loop)]

use super::cp::PlanError;
use super::cycle::{axes_cycle, AxisLimits, AxisState, Step};
use crate::consts::AX_EXT;
use crate::layout::{REALFELD, TTRAFO_GLOBAL};
use crate::timelaw::{Channel, Profile, TimeLaw, TimeLawError};

/// A planned PTP move: every axis on one synchronised profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PtpMove {
    /// Start axes (deg).
    pub from: REALFELD,
    /// Goal axes (deg).
    pub to: REALFELD,
    /// r(t), shared by all axes.
    pub law: TimeLaw,
}

impl PtpMove {
    /// Plans a PTP move from `from` to `to` (axes 1–6 move; external axes are carried).
    ///
    /// Synchronised: all axes follow one profile on r, whose limits are the tightest of
    /// every axis's `pct_vel`·v_i/|Δq_i| and `pct_acc`·a_i/|Δq_i|, so the axis that needs
    /// longest leads and all arrive together (KUKA PTP, pilz PTP).
    pub fn plan(
        from: &REALFELD,
        to: &REALFELD,
        axis: &AxisLimits,
        pct_vel: f64,
        pct_acc: f64,
        profile: Profile,
        ipo_s: f64,
    ) -> Result<PtpMove, PlanError> {
        if !(pct_acc > 0.0 && pct_acc <= 100.0) {
            return Err(PlanError::TimeLaw(TimeLawError::BadOverride));
        }
        let f = pct_acc / 100.0;
        let ch: [Channel; 6] = core::array::from_fn(|i| Channel {
            extent: libm::fabs(to[i] - from[i]),
            vel: axis.vel[i],
            acc: axis.acc[i] * f,
            dec: axis.acc[i] * f,
            jerk: axis.jerk[i] * f,
        });
        let law = TimeLaw::plan(profile, &ch, pct_vel, ipo_s).map_err(PlanError::TimeLaw)?;
        let mut to2 = *to;
        to2[AX_EXT..].copy_from_slice(&from[AX_EXT..]);
        Ok(PtpMove {
            from: *from,
            to: to2,
            law,
        })
    }

    /// The axes at r.
    pub fn axes(&self, r: f64) -> REALFELD {
        let mut mk = self.from;
        for i in 0..6 {
            mk[i] = if r >= 1.0 {
                self.to[i]
            } else {
                self.from[i] + r * (self.to[i] - self.from[i])
            };
        }
        mk
    }
}

/// One IPO cycle of a PTP move: the axes at r(k), VTRANP35 for the TCP (the record's
/// target), and the axis checks.
pub fn ptp_step(
    g: &mut TTRAFO_GLOBAL,
    mv: &PtpMove,
    k: u32,
    st: &mut AxisState,
    lim: &AxisLimits,
) -> Step {
    let r = mv.law.r_sample(k);
    axes_cycle(g, st, r, mv.axes(r), 0, &mv.law, lim)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::path::testing::{axes, pose, slot, AXES};

    #[test]
    fn ptp_is_synchronised_and_the_slowest_axis_leads() {
        let mut g = slot();
        let from = axes([0.0, 0.0, 0.0, 0.0, 30.0, 0.0]);
        let to = axes([90.0, 10.0, -20.0, 170.0, -30.0, 45.0]);
        let mv = PtpMove::plan(&from, &to, &AXES, 100.0, 100.0, Profile::Trapezoid, 0.012).unwrap();
        // A4: 170° at 280°/s, 900°/s² leads; A1: 90° at 120°/s, 400°/s².
        let a1 = TimeLaw::plan(
            Profile::Trapezoid,
            &[Channel {
                extent: 90.0,
                vel: 120.0,
                acc: 400.0,
                dec: 400.0,
                jerk: 1.0,
            }],
            100.0,
            0.012,
        )
        .unwrap();
        assert!(mv.law.duration >= a1.duration);
        let (_, oat) = pose(&mut g, &from);
        let mut st = AxisState::at_rest(from, oat);
        let mut peak = [0.0f64; 6];
        for k in 1..mv.law.samples() {
            let step = ptp_step(&mut g, &mv, k, &mut st, &AXES);
            assert!(step.stop.is_none());
            let c = step.cycle;
            for i in 0..6 {
                peak[i] = peak[i].max(c.vel[i].abs());
                // All axes at the same fraction of their way.
                let frac = (c.mk[i] - from[i]) / (to[i] - from[i]);
                assert!((frac - c.r).abs() < 1e-12);
            }
        }
        assert_eq!(st.mk, to);
        // Some axis reaches its limit (to rounding), none passes it.
        assert!(
            (0..6).any(|i| peak[i] > 0.97 * AXES.vel[i] || peak[i] > 0.0 && mv.law.cruise == 0.0)
        );
        assert!((0..6).all(|i| peak[i] <= AXES.vel[i] * (1.0 + 1e-9)));
    }
}
