//! The S-curve's path speed: a jerk-limited r(t) under TOPP-RA's time-optimal plan, by a
//! tracker with a short look-ahead.
//!
//! TOPP-RA ([`super::topp`]) gives the fastest speed at every r within the speed and
//! acceleration constraints, `V(r) = √x(r)`; its acceleration jumps. The tracker steps r(t)
//! in time with a constant jerk per step ([`TRACK_DT_FRAC`] of the IPO cycle) and takes the
//! largest jerk (by bisection) whose next state is safe: bending r̈ down at the jerk limit to
//! V's own acceleration keeps ṙ ≤ V(r) and r̈ within the node's acceleration range over that
//! transient. So it rides V where V's acceleration changes slowly and rounds its corners,
//! starting to bend early enough before V turns from speeding up to slowing down.
//!
//! The end at rest: V ends as a trapezoid's stop, √(2·D·(1 − r)), which no jerk limit can
//! follow to rest. Near the end the bound is also the S-curve's own stop, run backwards from
//! r = 1 (jerk J for D/J, then deceleration D), with the end node's D and J: the tracker
//! bends onto it and reaches r = 1 at rest. r's jerk limit is the Cartesian channels' (path,
//! ORI) and every axis's share, `(jᵢ − 3|q''ᵢ|·ṙ·|r̈| − |q'''ᵢ|·ṙ³)/|q'ᵢ|`.

// Axis loops index several arrays in parallel.
#![allow(clippy::needless_range_loop)]

use super::topp::Stage;

/// The tracker's time step as a fraction of the IPO cycle: 1/6 (2 ms at 12 ms).
pub const TRACK_DT_FRAC: f64 = 1.0 / 6.0;
/// Bisection steps for each step's jerk.
pub const TRACK_BISECTION: usize = 10;
/// Most tracker steps (bounds the work: about an hour of motion at 12 ms).
pub const TRACK_MAX_STEPS: usize = 2_000_000;
/// Points of the look-ahead transient that are checked.
const CHECK_POINTS: usize = 8;
/// The end is reached within this of r = 1 (dimensionless).
const END_EPS: f64 = 1e-12;
/// The lowest jerk bound the tracker uses, as a share of r's own (the dry run decides).
const JERK_FLOOR: f64 = 0.02;

/// What the tracker rides: the nodes, TOPP-RA's x = ṙ² at them, the axes' derivatives and
/// the nodes' acceleration constraints.
pub(super) struct Bound<'a> {
    /// Nodes, increasing.
    pub s: &'a [f64],
    /// x = ṙ² at the nodes.
    pub x: &'a [f64],
    /// q' at the nodes.
    pub d1: &'a [[f64; 6]],
    /// q'' at the nodes.
    pub d2: &'a [[f64; 6]],
    /// q''' at the nodes.
    pub d3: &'a [[f64; 6]],
    /// The nodes' constraints.
    pub stages: &'a [Stage],
    /// r's own jerk limit (1/s³).
    pub r_jerk: f64,
    /// Axis jerk limits (deg/s³), scaled per node by `factor`.
    pub axis_jerk: [f64; 6],
    /// The planner's margin and repairs per node.
    pub factor: &'a [f64],
    /// The S-curve stop into the end: its deceleration (1/s²) and jerk (1/s³).
    pub end: (f64, f64),
}

/// The S-curve stop at rest at distance `d` (in r) before the end, decelerating at `dd` and
/// jerk `jj`: its speed and acceleration there.
fn stop_curve(d: f64, dd: f64, jj: f64) -> (f64, f64) {
    if d <= 0.0 {
        return (0.0, 0.0);
    }
    // Backwards from rest: jerk jj for t1 = dd/jj (distance jj·t1³/6), then dd.
    let t1 = dd / jj;
    let d1 = jj * t1 * t1 * t1 / 6.0;
    if d <= d1 {
        let t = libm::cbrt(6.0 * d / jj);
        return (0.5 * jj * t * t, -jj * t);
    }
    let v1 = 0.5 * jj * t1 * t1;
    // d − d1 = v1·t + dd·t²/2.
    let t = (-v1 + (v1 * v1 + 2.0 * dd * (d - d1)).sqrt()) / dd;
    (v1 + dd * t, -dd)
}

impl Bound<'_> {
    fn node(&self, r: f64) -> usize {
        let j = self.s.partition_point(|&x| x <= r).saturating_sub(1);
        j.min(self.s.len() - 2)
    }

    /// V(r) and its acceleration ½·dx/dr, under the S-curve stop into the end.
    fn bound(&self, r: f64) -> (f64, f64) {
        let j = self.node(r);
        let h = self.s[j + 1] - self.s[j];
        let w = ((r - self.s[j]) / h).clamp(0.0, 1.0);
        let x = self.x[j] + w * (self.x[j + 1] - self.x[j]);
        let (v, u) = (x.max(0.0).sqrt(), 0.5 * (self.x[j + 1] - self.x[j]) / h);
        let (ve, ue) = stop_curve(1.0 - r, self.end.0, self.end.1);
        if ve < v {
            (ve, ue)
        } else {
            (v, u)
        }
    }

    fn jerk(&self, r: f64, v: f64, a: f64) -> f64 {
        let j0 = self.node(r);
        let mut jm = self.r_jerk;
        // The interval's both nodes: q's derivatives change across it.
        for j in [j0, j0 + 1] {
            for i in 0..6 {
                let c = self.d1[j][i].abs();
                if c > 1e-12 {
                    let rest =
                        3.0 * self.d2[j][i].abs() * v * a.abs() + self.d3[j][i].abs() * v * v * v;
                    jm = jm.min((self.axis_jerk[i] * self.factor[j] - rest) / c);
                }
            }
        }
        jm.max(JERK_FLOOR * self.r_jerk)
    }

    /// The acceleration range at r and speed v: the tighter of the interval's two nodes'.
    fn acc(&self, rho: f64, v: f64) -> (f64, f64) {
        let j = self.node(rho);
        let (l0, h0) = self.stages[j].u_range(v * v);
        let (l1, h1) = self.stages[j + 1].u_range(v * v);
        (l0.max(l1), h0.min(h1))
    }

    /// Whether (ρ, v, a) can bend r̈ down at jerk `jd` to the bound's acceleration and stay
    /// under the bound and within the acceleration range meanwhile.
    fn safe(&self, rho: f64, v: f64, a: f64, jd: f64) -> bool {
        let slack = 1.0 + 1e-9;
        let ok = |rho: f64, v: f64, a: f64| {
            let (vb, _) = self.bound(rho);
            if v > vb * slack + 1e-12 {
                return false;
            }
            let (_, hi) = self.acc(rho, v);
            a <= hi + 1e-9 * hi.abs().max(1.0)
        };
        if !ok(rho, v, a) {
            return false;
        }
        // The transient to the bound's lowest acceleration ahead: as far as bending r̈ all
        // the way down to the node's lowest would carry the state.
        let (lo, _) = self.acc(rho, v);
        let (_, u0) = self.bound(rho);
        let full = ((a - lo) / jd).max(0.0);
        let far = rho + v * full + 0.5 * a * full * full - jd * full * full * full / 6.0;
        let mid = rho + v * 0.5 * full + 0.125 * a * full * full - jd * full * full * full / 48.0;
        let target = u0
            .min(self.bound(far.min(1.0)).1)
            .min(self.bound(mid.min(1.0)).1)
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
                vt <= self.bound(rt).0 * slack + 1e-12
            };
            if !fine {
                return false;
            }
        }
        true
    }
}

/// One step: ρ, ṙ, r̈ at its start and its constant jerk.
#[derive(Clone, Copy, Debug)]
struct Step {
    r: f64,
    v: f64,
    a: f64,
    j: f64,
}

fn advance(st: &Step, dt: f64) -> (f64, f64, f64) {
    (
        st.r + st.v * dt + 0.5 * st.a * dt * dt + st.j * dt * dt * dt / 6.0,
        st.v + st.a * dt + 0.5 * st.j * dt * dt,
        st.a + st.j * dt,
    )
}

/// Tracks from rest at r = 0 to r = 1; `None` on stalling or past [`TRACK_MAX_STEPS`].
fn track(b: &Bound<'_>, dt: f64) -> Option<Vec<Step>> {
    let mut steps = Vec::new();
    let (mut r, mut v, mut a) = (0.0f64, 0.0f64, 0.0f64);
    let mut idle = 0;
    while r < 1.0 - END_EPS {
        if steps.len() >= TRACK_MAX_STEPS {
            return None;
        }
        let jm = b.jerk(r, v, a);
        let ok = |j: f64| {
            let (r1, v1, a1) = advance(&Step { r, v, a, j }, dt);
            v1 >= 0.0 && b.safe(r1.min(1.0), v1, a1, jm)
        };
        let mut j = if ok(jm) {
            jm
        } else if !ok(-jm) {
            -jm
        } else {
            let (mut lo, mut hi) = (-jm, jm);
            for _ in 0..TRACK_BISECTION {
                let m = 0.5 * (lo + hi);
                if ok(m) {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            lo
        };
        // Never backwards: where the speed would turn negative, the jerk that stops at rest.
        let (_, v1, _) = advance(&Step { r, v, a, j }, dt);
        if v1 < 0.0 {
            j = -2.0 * (v + a * dt) / (dt * dt);
        }
        let st = Step { r, v, a, j };
        let (r1, v1, a1) = advance(&st, dt);
        steps.push(st);
        idle = if v1 <= 1e-15 { idle + 1 } else { 0 };
        if idle > 1000 {
            return None;
        }
        r = r1.min(1.0);
        v = v1.max(0.0);
        a = a1;
        // The last bit: the braking curve's own end reaches r = 1 at rest.
        if 1.0 - r < 1e-10 && v < 1e-6 {
            break;
        }
    }
    Some(steps)
}

/// A jerk-limited r(t) in steps of `dt`.
pub(super) struct Tracked {
    steps: Vec<Step>,
    dt: f64,
}

impl Tracked {
    /// Duration (s).
    pub fn duration(&self) -> f64 {
        self.steps.len() as f64 * self.dt
    }

    /// r and ṙ at t.
    pub fn at(&self, t: f64) -> (f64, f64) {
        if t <= 0.0 {
            return (0.0, 0.0);
        }
        let k = (t / self.dt).floor() as usize;
        if k >= self.steps.len() {
            return (1.0, 0.0);
        }
        let st = &self.steps[k];
        let tau = t - k as f64 * self.dt;
        let (r, v, _) = advance(st, tau);
        (r.clamp(0.0, 1.0), v.max(0.0))
    }
}

/// The jerk-limited r(t) under `b` (see the module text), on IPO cycle `ipo`; `None` when it
/// stalls or would take over [`TRACK_MAX_STEPS`].
pub(super) fn plan(b: &Bound<'_>, ipo: f64) -> Option<Tracked> {
    let dt = ipo * TRACK_DT_FRAC;
    let steps = track(b, dt)?;
    Some(Tracked { steps, dt })
}
