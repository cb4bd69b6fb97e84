//! The time law of a move: the path parameter r(t), 0 → 1, at rest at both ends.
//!
//! The seed takes r = t/t_k; a real move accelerates and brakes. Every quantity that moves
//! in proportion to r is a [`Channel`]: the path length (mm), the swivel θ and the roll φ
//! (rad; KUKA's ORI1 and ORI2), the wrist axes of a `joint` move, every axis of a PTP move
//! (degrees). A channel of extent e with speed, acceleration, deceleration and jerk limits
//! (v, a, d, j) bounds r's own limits to v/e, a/e, d/e, j/e; the tightest of all channels
//! binds, so whichever limit is hardest sets the duration and all channels stay within
//! theirs at every instant.
//!
//! Two profiles on r:
//! - [`Profile::Trapezoid`]: asymmetric, acceleration a then cruise then deceleration d. Without
//!   a cruise phase the peak is `sqrt(2·a·d/(a+d))` (distance 1).
//! - [`Profile::SCurve`]: jerk-limited, seven phases, the acceleration and deceleration each
//!   ramping at ±j (trapezoidal acceleration).
//!
//! The override (percent, 0 < ov ≤ 100) scales the speed limits only, as a feed override.
//!
//! Sampling: the move is given `N = ceil(T/Δt)` IPO cycles and `N + 1` samples, at `k·Δt`;
//! the profile is stretched in time by `T/(N·Δt)` ≤ 1 so that sample N is the end exactly
//! (r = 1.0, not a rounded value) and every cycle is a whole IPO cycle, as a controller runs.
//! Stretching lowers speed, acceleration and jerk, so the limits still hold.

/// Channels whose extent is at or below this are ignored (unit of the channel: mm, rad, deg).
pub const EPS_EXTENT: f64 = 1e-12;

/// Shortest IPO cycle accepted (s): 0.1 ms.
pub const IPO_MIN_S: f64 = 1e-4;
/// Longest IPO cycle accepted (s): 100 ms.
pub const IPO_MAX_S: f64 = 0.1;
/// The default IPO cycle (s): KUKA's 12 ms.
pub const IPO_DEFAULT_S: f64 = 0.012;
/// Most IPO cycles one move may take (about 3.3 hours at 12 ms).
pub const MAX_CYCLES: u32 = 1_000_000;
/// Bisection steps of the S-curve's peak-speed search (planning only, not per cycle).
pub const SCURVE_BISECTION_STEPS: u32 = 200;

/// The shape of the profile on r.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Profile {
    /// Trapezoidal speed (piecewise constant acceleration).
    Trapezoid,
    /// Jerk-limited: trapezoidal acceleration.
    SCurve,
}

/// One quantity that moves in proportion to r, with its limits (all > 0 and finite when
/// the extent is above [`EPS_EXTENT`]; `jerk` only for [`Profile::SCurve`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Channel {
    /// Total change over the move (≥ 0; mm, rad or degrees).
    pub extent: f64,
    /// Speed limit (unit/s).
    pub vel: f64,
    /// Acceleration limit (unit/s²).
    pub acc: f64,
    /// Deceleration limit (unit/s², positive).
    pub dec: f64,
    /// Jerk limit (unit/s³).
    pub jerk: f64,
}

/// Why a time law cannot be planned.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum TimeLawError {
    /// Channel `i` (0-based) has a non-finite or negative extent, or a limit that is not
    /// finite and > 0.
    #[error("time law: channel {0} has a bad extent or a limit that is not finite and > 0")]
    BadChannel(usize),
    /// The override is not in 0 < ov ≤ 100 percent.
    #[error("time law: override must be in 0 < ov <= 100 %")]
    BadOverride,
    /// The IPO cycle is outside [`IPO_MIN_S`]..[`IPO_MAX_S`].
    #[error("time law: IPO cycle must be 0.1 ms to 100 ms")]
    BadCycle,
    /// The move would take more than [`MAX_CYCLES`] IPO cycles.
    #[error("time law: the move would take over 1e6 IPO cycles")]
    TooLong,
}

/// One acceleration ramp (from rest to `v`, or its mirror image to rest).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Ramp {
    /// Jerk (1/s³); infinite for the trapezoid.
    j: f64,
    /// Peak acceleration (1/s²).
    a: f64,
    /// Duration of each jerk phase (s); 0 for the trapezoid.
    tj: f64,
    /// Duration of the constant-acceleration phase (s).
    tc: f64,
}

impl Ramp {
    /// The ramp from rest to `v` with acceleration limit `a` and jerk `j` (None: trapezoid).
    fn new(v: f64, a: f64, j: Option<f64>) -> Ramp {
        match j {
            None => Ramp {
                j: f64::INFINITY,
                a,
                tj: 0.0,
                tc: v / a,
            },
            Some(j) if v * j >= a * a => Ramp {
                j,
                a,
                tj: a / j,
                tc: v / a - a / j,
            },
            Some(j) => {
                let tj = libm::sqrt(v / j);
                Ramp {
                    j,
                    a: j * tj,
                    tj,
                    tc: 0.0,
                }
            }
        }
    }

    fn duration(&self) -> f64 {
        2.0 * self.tj + self.tc
    }

    /// Distance, speed and acceleration at `t` (0..duration) from rest.
    fn at(&self, t: f64) -> (f64, f64, f64) {
        let (j, a, tj, tc) = (self.j, self.a, self.tj, self.tc);
        if tj == 0.0 {
            let t = t.min(tc);
            return (0.5 * a * t * t, a * t, a);
        }
        if t <= tj {
            return (j * t * t * t / 6.0, 0.5 * j * t * t, j * t);
        }
        let s1 = j * tj * tj * tj / 6.0;
        let v1 = 0.5 * j * tj * tj;
        if t <= tj + tc {
            let u = t - tj;
            return (s1 + v1 * u + 0.5 * a * u * u, v1 + a * u, a);
        }
        let s2 = s1 + v1 * tc + 0.5 * a * tc * tc;
        let v2 = v1 + a * tc;
        let u = (t - tj - tc).min(tj);
        (
            s2 + v2 * u + 0.5 * a * u * u - j * u * u * u / 6.0,
            v2 + a * u - 0.5 * j * u * u,
            a - j * u,
        )
    }
}

/// A planned time law: r(t) and its sampling.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeLaw {
    /// The profile.
    pub profile: Profile,
    /// Peak speed of r (1/s).
    pub vel: f64,
    /// The speed limit on r (1/s): the tightest channel's speed (with the override) over its
    /// extent; the peak `vel` is below it when the move is too short to cruise.
    pub vel_max: f64,
    /// Limits on r that bound it (1/s², 1/s², 1/s³; jerk infinite for the trapezoid).
    pub acc: f64,
    /// Deceleration limit on r (1/s²).
    pub dec: f64,
    /// Jerk limit on r (1/s³).
    pub jerk: f64,
    up: Ramp,
    down: Ramp,
    /// Cruise time (s).
    pub cruise: f64,
    /// Duration T of the profile (s), before rounding up to whole IPO cycles.
    pub duration: f64,
    /// The IPO cycle Δt (s).
    pub ipo: f64,
    /// Number of IPO cycles N = ceil(T/Δt); N + 1 samples.
    pub cycles: u32,
    /// Time scale T/(N·Δt) ≤ 1 from cycle time to profile time.
    pub scale: f64,
}

impl TimeLaw {
    /// Plans r(t) for the channels, or a zero-length move when all extents are ≤
    /// [`EPS_EXTENT`] (0 cycles, one sample: the target).
    pub fn plan(
        profile: Profile,
        channels: &[Channel],
        override_pct: f64,
        ipo_s: f64,
    ) -> Result<TimeLaw, TimeLawError> {
        if !(override_pct > 0.0 && override_pct <= 100.0) {
            return Err(TimeLawError::BadOverride);
        }
        if !(IPO_MIN_S..=IPO_MAX_S).contains(&ipo_s) {
            return Err(TimeLawError::BadCycle);
        }
        let ov = override_pct / 100.0;
        let (mut v, mut a, mut d, mut j) =
            (f64::INFINITY, f64::INFINITY, f64::INFINITY, f64::INFINITY);
        for (i, c) in channels.iter().enumerate() {
            if !(c.extent.is_finite() && c.extent >= 0.0) {
                return Err(TimeLawError::BadChannel(i));
            }
            if c.extent <= EPS_EXTENT {
                continue;
            }
            let ok = |x: f64| x.is_finite() && x > 0.0;
            let jerk_ok = profile == Profile::Trapezoid || ok(c.jerk);
            if !(ok(c.vel) && ok(c.acc) && ok(c.dec) && jerk_ok) {
                return Err(TimeLawError::BadChannel(i));
            }
            v = v.min(c.vel * ov / c.extent);
            a = a.min(c.acc / c.extent);
            d = d.min(c.dec / c.extent);
            if profile == Profile::SCurve {
                j = j.min(c.jerk / c.extent);
            }
        }
        let zero = Ramp {
            j: f64::INFINITY,
            a: 0.0,
            tj: 0.0,
            tc: 0.0,
        };
        if v.is_infinite() {
            return Ok(TimeLaw {
                profile,
                vel: 0.0,
                vel_max: 0.0,
                acc: 0.0,
                dec: 0.0,
                jerk: 0.0,
                up: zero,
                down: zero,
                cruise: 0.0,
                duration: 0.0,
                ipo: ipo_s,
                cycles: 0,
                scale: 1.0,
            });
        }
        let jj = match profile {
            Profile::Trapezoid => None,
            Profile::SCurve => Some(j),
        };
        // Distance of the two ramps to and from peak speed `p`.
        let dist =
            |p: f64| 0.5 * p * (Ramp::new(p, a, jj).duration() + Ramp::new(p, d, jj).duration());
        let cruising = dist(v) <= 1.0;
        let peak = if cruising {
            v
        } else if profile == Profile::Trapezoid {
            // No cruise: ½p²/a + ½p²/d = 1.
            libm::sqrt(2.0 * a * d / (a + d))
        } else {
            let (mut lo, mut hi) = (0.0, v);
            for _ in 0..SCURVE_BISECTION_STEPS {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if dist(mid) <= 1.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            lo
        };
        let up = Ramp::new(peak, a, jj);
        let down = Ramp::new(peak, d, jj);
        let cruise = if cruising {
            ((1.0 - dist(peak)) / peak).max(0.0)
        } else {
            0.0
        };
        let duration = up.duration() + cruise + down.duration();
        let n = libm::ceil(duration / ipo_s);
        if n.is_nan() || n > MAX_CYCLES as f64 {
            return Err(TimeLawError::TooLong);
        }
        let cycles = (n as u32).max(1);
        Ok(TimeLaw {
            profile,
            vel: peak,
            vel_max: v,
            acc: a,
            dec: d,
            jerk: j,
            up,
            down,
            cruise,
            duration,
            ipo: ipo_s,
            cycles,
            scale: duration / (cycles as f64 * ipo_s),
        })
    }

    /// Number of samples, N + 1 (the first is the start, the last the target).
    pub fn samples(&self) -> u32 {
        self.cycles + 1
    }

    /// r, dr/dt, d²r/dt² at profile time `t` (s), 0 before the start and 1 after the end.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        if self.cycles == 0 || t >= self.duration {
            return (1.0, 0.0, 0.0);
        }
        if t <= 0.0 {
            return (0.0, 0.0, 0.0);
        }
        let ta = self.up.duration();
        if t < ta {
            return self.up.at(t);
        }
        let da = 0.5 * self.vel * ta;
        if t < ta + self.cruise {
            return (da + self.vel * (t - ta), self.vel, 0.0);
        }
        let (s, v, a) = self.down.at(self.duration - t);
        (1.0 - s, v, -a)
    }

    /// r at sample `k` (0..=N): the profile at `k·Δt` stretched; exactly 1.0 at k ≥ N.
    pub fn r_sample(&self, k: u32) -> f64 {
        if k >= self.cycles {
            1.0
        } else {
            self.at(k as f64 * self.ipo * self.scale).0
        }
    }

    /// The move's time on the controller, N·Δt (s).
    pub fn cycle_time(&self) -> f64 {
        self.cycles as f64 * self.ipo
    }

    /// Time of the acceleration phase on the controller's clock (s): the profile's ramp up,
    /// stretched as the samples are (÷ [`TimeLaw::scale`]). 0 for a zero-length move.
    pub fn accel_time(&self) -> f64 {
        if self.cycles == 0 {
            0.0
        } else {
            self.up.duration() / self.scale
        }
    }

    /// Time of the deceleration phase on the controller's clock (s), as
    /// [`TimeLaw::accel_time`].
    pub fn decel_time(&self) -> f64 {
        if self.cycles == 0 {
            0.0
        } else {
            self.down.duration() / self.scale
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ch(extent: f64, vel: f64, acc: f64, dec: f64, jerk: f64) -> Channel {
        Channel {
            extent,
            vel,
            acc,
            dec,
            jerk,
        }
    }

    /// Checks |v| ≤ vmax, |a| ≤ amax (and |jerk| ≤ jmax) of the sampled channel by finite
    /// differences over whole cycles, and r(T) = 1 exactly.
    fn check_sampled(law: &TimeLaw, c: &Channel, jerk: bool) {
        let dt = law.ipo;
        let n = law.samples();
        assert_eq!(law.r_sample(n - 1), 1.0);
        assert_eq!(law.r_sample(0), 0.0);
        let (mut v_prev, mut a_prev) = (0.0, 0.0);
        let mut r_prev = 0.0;
        let tol = 1e-9;
        for k in 1..n {
            let r = law.r_sample(k);
            assert!(r >= r_prev, "k {k}: r not monotone");
            let v = (r - r_prev) * c.extent / dt;
            let a = (v - v_prev) / dt;
            assert!(v <= c.vel * (1.0 + tol), "k {k}: v {v} > {}", c.vel);
            assert!(a.abs() <= c.acc.max(c.dec) * (1.0 + tol), "k {k}: a {a}");
            if a > 0.0 {
                assert!(a <= c.acc * (1.0 + tol), "k {k}: a {a} > {}", c.acc);
            } else {
                assert!(-a <= c.dec * (1.0 + tol), "k {k}: a {a} < -{}", c.dec);
            }
            if jerk && k > 1 {
                let j = (a - a_prev) / dt;
                assert!(
                    j.abs() <= c.jerk * (1.0 + tol),
                    "k {k}: jerk {j} > {}",
                    c.jerk
                );
            }
            (r_prev, v_prev, a_prev) = (r, v, a);
        }
        // The last cycle brings the channel to rest: the speed into the end is small.
        assert!(v_prev <= c.vel);
    }

    #[test]
    fn trapezoid_closed_form_with_and_without_cruise() {
        // Cruise: d = 1500 mm, v 1000 mm/s, a 2000, dec 1000.
        let c = ch(1500.0, 1000.0, 2000.0, 1000.0, 0.0);
        let law = TimeLaw::plan(Profile::Trapezoid, &[c], 100.0, 0.012).unwrap();
        let t = 1500.0 / 1000.0 + 1000.0 / (2.0 * 2000.0) + 1000.0 / (2.0 * 1000.0);
        assert!((law.duration - t).abs() < 1e-12, "{} vs {t}", law.duration);
        assert!((law.vel * 1500.0 - 1000.0).abs() < 1e-9);
        assert_eq!(law.cycles, libm::ceil(t / 0.012) as u32);
        check_sampled(&law, &c, false);
        // No cruise: peak sqrt(2·d·a·dec/(a+dec)).
        let c = ch(200.0, 5000.0, 2000.0, 1000.0, 0.0);
        let law = TimeLaw::plan(Profile::Trapezoid, &[c], 100.0, 0.012).unwrap();
        let vp = libm::sqrt(2.0 * 200.0 * 2000.0 * 1000.0 / 3000.0);
        assert!(
            (law.vel * 200.0 - vp).abs() < 1e-9,
            "{} vs {vp}",
            law.vel * 200.0
        );
        assert!((law.duration - (vp / 2000.0 + vp / 1000.0)).abs() < 1e-12);
        assert_eq!(law.cruise, 0.0);
        check_sampled(&law, &c, false);
        // Analytic speeds and accelerations over a fine grid.
        for i in 0..=1000 {
            let t = law.duration * i as f64 / 1000.0;
            let (r, v, a) = law.at(t);
            assert!((0.0..=1.0).contains(&r));
            assert!(v * 200.0 <= vp * (1.0 + 1e-12));
            assert!(a * 200.0 <= 2000.0 + 1e-9 && a * 200.0 >= -1000.0 - 1e-9);
        }
    }

    #[test]
    fn the_binding_channel_sets_the_duration_and_override_scales_speed() {
        let path = ch(1000.0, 2000.0, 2300.0, 2300.0, 0.0);
        let swivel = ch(
            3.0,
            200f64.to_radians(),
            100f64.to_radians(),
            100f64.to_radians(),
            0.0,
        );
        let law = TimeLaw::plan(Profile::Trapezoid, &[path, swivel], 100.0, 0.012).unwrap();
        // The swivel binds: 3 rad at 100°/s² without cruise is slower than 1 m at 2.3 m/s².
        let alone = TimeLaw::plan(Profile::Trapezoid, &[swivel], 100.0, 0.012).unwrap();
        assert_eq!(law.duration, alone.duration);
        check_sampled(&law, &path, false);
        check_sampled(&law, &swivel, false);
        let slow = TimeLaw::plan(
            Profile::Trapezoid,
            &[ch(3000.0, 1000.0, 500.0, 500.0, 0.0)],
            50.0,
            0.012,
        )
        .unwrap();
        assert!((slow.vel * 3000.0 - 500.0).abs() < 1e-9);
        assert_eq!(
            TimeLaw::plan(Profile::Trapezoid, &[path], 0.0, 0.012),
            Err(TimeLawError::BadOverride)
        );
        assert_eq!(
            TimeLaw::plan(Profile::Trapezoid, &[path], 101.0, 0.012),
            Err(TimeLawError::BadOverride)
        );
        assert_eq!(
            TimeLaw::plan(Profile::Trapezoid, &[path], 100.0, 0.0),
            Err(TimeLawError::BadCycle)
        );
        let bad = ch(10.0, f64::NAN, 1.0, 1.0, 1.0);
        assert_eq!(
            TimeLaw::plan(Profile::Trapezoid, &[path, bad], 100.0, 0.012),
            Err(TimeLawError::BadChannel(1))
        );
        assert_eq!(
            TimeLaw::plan(Profile::SCurve, &[path], 100.0, 0.012),
            Err(TimeLawError::BadChannel(0))
        );
    }

    #[test]
    fn scurve_keeps_jerk_and_reaches_the_end() {
        for (ext, v, a, d, j) in [
            (1500.0, 1000.0, 2000.0, 1500.0, 10000.0), // cruise, full ramps
            (100.0, 1000.0, 2000.0, 1500.0, 10000.0),  // no cruise
            (5.0, 1000.0, 2000.0, 2000.0, 5000.0),     // no constant-acceleration phase
            (1500.0, 500.0, 5000.0, 5000.0, 8000.0),   // jerk-limited ramps to cruise
        ] {
            let c = ch(ext, v, a, d, j);
            for ipo in [0.004, 0.012] {
                let law = TimeLaw::plan(Profile::SCurve, &[c], 100.0, ipo).unwrap();
                check_sampled(&law, &c, true);
                let mut prev = 0.0;
                for i in 0..=2000 {
                    let t = law.duration * i as f64 / 2000.0;
                    let (r, vv, aa) = law.at(t);
                    assert!(r >= prev - 1e-15, "{ext}: r not monotone at {t}");
                    prev = r;
                    assert!(vv * ext <= v * (1.0 + 1e-9) && aa * ext <= a * (1.0 + 1e-9));
                    assert!(-aa * ext <= d * (1.0 + 1e-9));
                }
                let (r_end, v_end, _) = law.at(law.duration * (1.0 - 1e-12));
                assert!((r_end - 1.0).abs() < 1e-9 && v_end * ext < 1e-3, "{ext}");
            }
        }
    }

    #[test]
    fn zero_move_has_one_sample() {
        let law = TimeLaw::plan(
            Profile::Trapezoid,
            &[ch(0.0, 1.0, 1.0, 1.0, 0.0)],
            100.0,
            0.012,
        )
        .unwrap();
        assert_eq!((law.cycles, law.samples()), (0, 1));
        assert_eq!(law.r_sample(0), 1.0);
    }
}
