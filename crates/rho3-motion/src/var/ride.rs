//! The S-curve's second tracker, which rides TOPP-RA's speed closer than the stop law lets
//! [`super::jerk`]'s: a state is safe when bending r̈ down at the jerk limit to V's lowest
//! acceleration ahead, then holding it, keeps ṙ ≤ V and r̈ within the node's acceleration
//! range (without the jerk room). It is no invariant (a transient that comes to rest counts
//! as safe, and the target changes with the state), so it can brake too late near the end or
//! stall; the planner runs it once beside the stop-law tracker and keeps the faster of the
//! plans that pass the dry run.

use super::jerk::{drive, Bound, Policy, Tracked, TRACK_DT_FRAC};

/// Points of the look-ahead transient that are checked.
const CHECK_POINTS: usize = 8;
/// At rest this close to r = 1 (dimensionless) the ride has ended.
const END_REST: f64 = 1e-10;

/// Whether (ρ, v, a) can bend r̈ down at jerk `jd` to the bound's acceleration and stay
/// under the bound and within the acceleration range meanwhile.
fn safe(b: &Bound<'_>, rho: f64, v: f64, a: f64, jd: f64) -> bool {
    let slack = 1.0 + 1e-9;
    let ok = |rho: f64, v: f64, a: f64| {
        let (vb, _) = b.bound(rho);
        if v > vb * slack + 1e-12 {
            return false;
        }
        let (_, hi) = b.acc_plain(rho, v);
        a <= hi + 1e-9 * hi.abs().max(1.0)
    };
    if !ok(rho, v, a) {
        return false;
    }
    // The transient to the bound's lowest acceleration ahead: as far as bending r̈ all
    // the way down to the node's lowest would carry the state.
    let (lo, _) = b.acc_plain(rho, v);
    let (_, u0) = b.bound(rho);
    let full = ((a - lo) / jd).max(0.0);
    let far = rho + v * full + 0.5 * a * full * full - jd * full * full * full / 6.0;
    let mid = rho + v * 0.5 * full + 0.125 * a * full * full - jd * full * full * full / 48.0;
    let target = u0
        .min(b.bound(far.min(1.0)).1)
        .min(b.bound(mid.min(1.0)).1)
        .max(lo);
    let tau = ((a - target) / jd).max(0.0);
    // Held at the target after the transient for as long again: the bound may fall on.
    let hold = tau.max(0.25 * full);
    for k in 1..=2 * CHECK_POINTS {
        let (rt, vt, at) = if k <= CHECK_POINTS {
            let t = tau * k as f64 / CHECK_POINTS as f64;
            (
                rho + v * t + 0.5 * a * t * t - jd * t * t * t / 6.0,
                v + a * t - 0.5 * jd * t * t,
                a - jd * t,
            )
        } else {
            let r1 = rho + v * tau + 0.5 * a * tau * tau - jd * tau * tau * tau / 6.0;
            let v1 = v + a * tau - 0.5 * jd * tau * tau;
            let t = hold * (k - CHECK_POINTS) as f64 / CHECK_POINTS as f64;
            (r1 + v1 * t + 0.5 * target * t * t, v1 + target * t, target)
        };
        if vt < 0.0 {
            return true;
        }
        if rt >= 1.0 {
            return vt <= 1e-9;
        }
        // The hold only checks the speed: its acceleration is the bound's, an assumption.
        let fine = if k <= CHECK_POINTS {
            ok(rt, vt, at)
        } else {
            vt <= b.bound(rt).0 * slack + 1e-12
        };
        if !fine {
            return false;
        }
    }
    true
}

/// The riding tracker's decisions (module text).
struct Rider<'b, 'a> {
    b: &'b Bound<'a>,
}

impl Policy for Rider<'_, '_> {
    fn jerk_bound(&self, r: f64, v: f64, a: f64) -> f64 {
        self.b.jerk(r, v, a)
    }

    fn safe_next(&self, r: f64, v: f64, a: f64, jm: f64) -> bool {
        safe(self.b, r, v, a, jm)
    }

    fn rescue(&self, _r: f64, _v: f64, _a: f64, jm: f64, _dt: f64) -> f64 {
        -jm
    }

    fn done(&mut self, r: f64, v: f64, _a: f64) -> bool {
        // The braking curve's own end reaches r = 1 at rest.
        1.0 - r < END_REST && v < 1e-6
    }
}

/// The riding r(t) under `b` on IPO cycle `ipo`; `None` when it stalls or would take over
/// [`super::jerk::TRACK_MAX_STEPS`].
pub(super) fn plan(b: &Bound<'_>, ipo: f64) -> Option<Tracked> {
    let dt = ipo * TRACK_DT_FRAC;
    let steps = drive(&mut Rider { b }, dt)?;
    Some(Tracked::from_steps(steps, dt))
}
