//! The S-curve's path speed: a jerk-limited r(t) under TOPP-RA's time-optimal plan, by a
//! tracker that keeps a way to stop.
//!
//! TOPP-RA ([`super::topp`]) gives the fastest speed at every r within the speed and
//! acceleration constraints, `V(r) = √x(r)`; its acceleration jumps. The tracker steps r(t)
//! in time with a constant jerk per step ([`TRACK_DT_FRAC`] of the IPO cycle) and takes the
//! largest jerk (by bisection) whose next state is *safe*: the stop law run from it comes to
//! rest, before the end or at it, with every constraint holding on the way (ṙ ≤ V, r̈
//! within the acceleration range and the jerk room, r̈ above the rest curve).
//!
//! The stop law depends on the state alone: r̈ bent down at the guaranteed jerk g to the
//! acceleration range's low end or to the rest curve `r̈ = −√(2·c·g·ṙ)` (c: [`REST_SHARE`]),
//! held there, then up that curve at jerk c·g, on which ṙ and r̈ reach zero together. So a
//! safe state's own stop step leads to a safe state, and the tracker can always go on: it
//! rides V where it can and brakes exactly as late as its stop allows. g is what r's jerk
//! has left in any state the checks pass: r's own limit and [`JERK_RESERVE`] of each axis's
//! over |q'ᵢ|, the rest of each axis's limit kept for `3|q''ᵢ|·ṙ·|r̈| + |q'''ᵢ|·ṙ³`. The
//! rest curve is built for c·g, not g, because g falls along a stop that runs toward a
//! singular set; a state passes with g itself.
//!
//! Near the end the bound is also the S-curve's own stop into r = 1 with the end node's
//! deceleration and jerk. r's jerk limit in a step is the Cartesian channels' (path, ORI)
//! and every axis's share, `(jᵢ − 3|q''ᵢ|·ṙ·|r̈| − |q'''ᵢ|·ṙ³)/|q'ᵢ|`.

// Axis loops index several arrays in parallel.
#![allow(clippy::needless_range_loop)]

use super::topp::Stage;

/// The trackers' time step as a fraction of the IPO cycle: 1/4 (3 ms at 12 ms).
pub const TRACK_DT_FRAC: f64 = 1.0 / 4.0;
/// Bisection steps for each step's jerk.
pub const TRACK_BISECTION: usize = 6;
/// Most tracker steps (bounds the work: about 1.7 hours of motion at 12 ms).
pub const TRACK_MAX_STEPS: usize = 2_000_000;
/// Points of the stop law's run that are checked, over its estimated length.
const STOP_STEPS: usize = 16;
/// Most points of one stop law's run: a stop not at rest by then is no proof of safety.
const STOP_MAX_POINTS: usize = 8 * STOP_STEPS;
/// The end is reached within this of r = 1 (dimensionless).
pub(super) const END_EPS: f64 = 1e-12;
/// Within this of r = 1 (dimensionless) the tracker tries to end on its stop law.
const TAIL_ZONE: f64 = 0.05;
/// At rest this close to r = 1 (dimensionless: 1.5 µm on 1,500 mm) the move has ended.
const END_GAP: f64 = 1e-6;
/// The lowest jerk bound the tracker uses, as a share of r's own (the dry run decides).
const JERK_FLOOR: f64 = 0.02;
/// The share of each axis's jerk limit kept for r's own jerk `q'·r⃛`: a safe state's other
/// terms, `3q''·ṙ·r̈ + q'''·ṙ³`, take at most the rest (dimensionless).
pub const JERK_RESERVE: f64 = 0.3;
/// The stop law aims this share of the acceleration range's low end's magnitude above it
/// (dimensionless): the low end moves with r and ṙ along the stop.
pub const LO_MARGIN: f64 = 0.1;
/// The stop law holds r̈ once within this share of the low end's magnitude of it.
pub const HOLD_BAND: f64 = 1e-3;
/// The share of the guaranteed jerk the stop law's rest curve is built for, while a state
/// passes with the whole of it: the margin for the jerk that falls along the stop.
pub const REST_SHARE: f64 = 0.6;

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
    /// The jerk r keeps at each node (1/s³): filled by [`Self::with_guaranteed`].
    pub g: Vec<f64>,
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
    /// Fills [`Self::g`]: at each node the jerk r keeps in every state the checks pass, for
    /// ṙ up to TOPP-RA's speed there (and its neighbours') and |r̈| up to the acceleration
    /// range's widest. An axis whose other terms, `3|q''ᵢ|·ṙ·|r̈| + |q'''ᵢ|·ṙ³`, stay within
    /// 1 − [`JERK_RESERVE`] of its limit there leaves r the rest; one whose terms could take
    /// more leaves r [`JERK_RESERVE`] of it, and [`Self::room`] caps |r̈| to keep that.
    pub fn with_guaranteed(mut self) -> Self {
        let m = self.s.len();
        let mut g = vec![0.0; m];
        for j in 0..m {
            let xs = self.x_near(j);
            let v = xs.sqrt();
            let (l0, h0) = self.stages[j].u_range(0.0);
            let (l1, h1) = self.stages[j].u_range(xs);
            let acc = l0.abs().max(h0.abs()).max(l1.abs()).max(h1.abs());
            let mut gj = self.r_jerk;
            for i in 0..6 {
                let c = self.d1[j][i].abs();
                if c > 1e-12 {
                    let lim = self.axis_jerk[i] * self.factor[j];
                    let rest = 3.0 * self.d2[j][i].abs() * v * acc + self.d3[j][i].abs() * v * xs;
                    let left = if rest <= (1.0 - JERK_RESERVE) * lim {
                        lim - rest
                    } else {
                        JERK_RESERVE * lim
                    };
                    gj = gj.min(left / c);
                }
            }
            g[j] = gj;
        }
        self.g = g;
        self
    }

    /// TOPP-RA's x at node k and its neighbours, the largest (≥ 0): the speed the node's
    /// jerk shares are made for.
    fn x_near(&self, k: usize) -> f64 {
        let m = self.s.len();
        self.x[k.saturating_sub(1)]
            .max(self.x[k])
            .max(self.x[(k + 1).min(m - 1)])
            .max(0.0)
    }

    fn node(&self, r: f64) -> usize {
        let j = self.s.partition_point(|&x| x <= r).saturating_sub(1);
        j.min(self.s.len() - 2)
    }

    /// V(r) and its acceleration ½·dx/dr, under the S-curve stop into the end.
    pub(super) fn bound(&self, r: f64) -> (f64, f64) {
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

    /// r's jerk bound at a state (1/s³): r's own limit and every axis's share (module text).
    pub(super) fn jerk(&self, r: f64, v: f64, a: f64) -> f64 {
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

    /// The largest |r̈| at node j and speed v that leaves r the node's jerk [`Self::g`] on
    /// every axis, with the other terms `3|q''ᵢ|·ṙ·|r̈| + |q'''ᵢ|·ṙ³` (1/s²; negative where
    /// the cubic term alone takes more).
    fn room_at(&self, j: usize, v: f64) -> f64 {
        let mut room = f64::INFINITY;
        for i in 0..6 {
            let c2 = 3.0 * self.d2[j][i].abs() * v;
            let left = self.axis_jerk[i] * self.factor[j]
                - self.g[j] * self.d1[j][i].abs()
                - self.d3[j][i].abs() * v * v * v;
            if c2 > 0.0 {
                room = room.min(left / c2);
            } else if left < 0.0 {
                room = room.min(left);
            }
        }
        room
    }

    /// [`Self::room_at`] at both nodes of r's interval.
    fn room(&self, r: f64, v: f64) -> f64 {
        let j = self.node(r);
        self.room_at(j, v).min(self.room_at(j + 1, v))
    }

    /// The room at each stage as lines |u| ≤ p + s·x for a second TOPP-RA (node j's and
    /// node j+1's binding axis): each the tangent, at TOPP-RA's x there (and its
    /// neighbours'), of `(Lᵢ − |q'''ᵢ|·x^1.5)/(3|q''ᵢ|·√x)` with Lᵢ = jᵢ − g·|q'ᵢ|, which is
    /// convex in x, so the tangent lies below it at every x: the second plan's acceleration
    /// stays within the room at its own speed.
    pub fn u_lines(&self) -> Vec<[(f64, f64); 2]> {
        let m = self.s.len();
        let line = |k: usize| -> (f64, f64) {
            let x = self.x_near(k);
            if x <= 0.0 {
                return (f64::INFINITY, 0.0);
            }
            let (mut best, mut out) = (f64::INFINITY, (f64::INFINITY, 0.0));
            for i in 0..6 {
                let c2 = 3.0 * self.d2[k][i].abs();
                if c2 <= 0.0 {
                    continue;
                }
                let l = self.axis_jerk[i] * self.factor[k] - self.g[k] * self.d1[k][i].abs();
                let c3 = self.d3[k][i].abs();
                let sx = x.sqrt();
                let f = (l - c3 * x * sx) / (c2 * sx);
                if f < best {
                    let df = -l / (2.0 * c2 * x * sx) - c3 / c2;
                    best = f;
                    out = (f - df * x, df);
                }
            }
            out
        };
        (0..m)
            .map(|j| [line(j), line((j + 1).min(m - 1))])
            .collect()
    }

    /// The jerk r has at r in any state that passes [`Self::ok`]: the lower of its
    /// interval's two nodes' [`Self::g`] (1/s³).
    fn guaranteed(&self, r: f64) -> f64 {
        let j = self.node(r);
        self.g[j].min(self.g[j + 1])
    }

    /// The acceleration range at r and speed v: the tighter of the interval's two nodes'.
    pub(super) fn acc_plain(&self, rho: f64, v: f64) -> (f64, f64) {
        let j = self.node(rho);
        let (l0, h0) = self.stages[j].u_range(v * v);
        let (l1, h1) = self.stages[j + 1].u_range(v * v);
        (l0.max(l1), h0.min(h1))
    }

    /// [`Self::acc_plain`] within ±[`Self::room`].
    fn acc(&self, rho: f64, v: f64) -> (f64, f64) {
        let (lo, hi) = self.acc_plain(rho, v);
        let room = self.room(rho, v);
        (lo.max(-room), hi.min(room))
    }

    /// Whether (ρ, ṙ, r̈) is within every constraint: ṙ under the bound, r̈ within the
    /// acceleration range, the jerk terms with [`Self::room`], and r̈ not below the rest
    /// curve −√(2·g·ṙ) (g: [`Self::guaranteed`]), from which jerk +g brings ṙ and r̈ to zero
    /// together.
    fn ok(&self, rho: f64, v: f64, a: f64) -> bool {
        let slack = 1.0 + 1e-9;
        let (vb, _) = self.bound(rho);
        if v > vb * slack + 1e-12 {
            return false;
        }
        let g = self.guaranteed(rho);
        if a < 0.0 && a * a > 2.0 * g * v * slack + 1e-18 {
            return false;
        }
        let (lo, hi) = self.acc(rho, v);
        let tol = 1e-9 * hi.abs().max(lo.abs()).max(1.0);
        a <= hi + tol && a >= lo - tol
    }

    /// The stop law at a state: its jerk, how long it holds (at most `h`, s), and whether
    /// the state is on the rest curve. r̈ is bent down at −g to the larger of the
    /// acceleration range's low end and the rest curve (of jerk c·g), held there, then
    /// taken up the rest curve at +c·g to rest.
    fn stop_jerk(&self, rho: f64, v: f64, a: f64, h: f64) -> (f64, f64, bool) {
        let g = self.guaranteed(rho);
        let c = REST_SHARE;
        let gc = c * g;
        let v = v.max(0.0);
        // The range's low end, less a margin: it moves along the stop.
        let (lo, _) = self.acc(rho, v);
        let lo = lo + LO_MARGIN * lo.abs();
        let floor = -(2.0 * gc * v).sqrt();
        let eps = 1e-9 * g.max(1.0) * h.max(1e-6);
        if floor >= lo - eps {
            if a > floor + eps {
                // Jerk −g meets the curve of jerk c·g after
                // ((1+c)·r̈ + √((1+c)·(c·r̈² + 2c·g·ṙ))) / ((1+c)·g).
                let root = ((1.0 + c) * (c * a * a + 2.0 * c * g * v)).sqrt();
                let t = ((1.0 + c) * a + root) / ((1.0 + c) * g);
                (-g, h.min(t).max(1e-9), false)
            } else if a < floor - eps {
                // Below it (within the curve of jerk g): up at +g until it meets it, after
                // (−(1−c)·r̈ − √((1−c)·c·(2g·ṙ − r̈²))) / ((1−c)·g).
                let root = ((1.0 - c) * c * (2.0 * g * v - a * a).max(0.0)).sqrt();
                let t = (-(1.0 - c) * a - root) / ((1.0 - c) * g);
                (g, h.min(t).max(1e-9), false)
            } else {
                (gc, h.min(-a / gc).max(1e-9), true)
            }
        } else if a > lo + HOLD_BAND * lo.abs() + eps {
            (-g, h.min((a - lo) / g).max(1e-9), false)
        } else if a < lo - HOLD_BAND * lo.abs() - eps {
            (g, h.min((lo - a) / g).max(1e-9), false)
        } else {
            // Held at the low end (within HOLD_BAND of it: it moves, and chasing it by a
            // hair would take steps without end) until the rest curve rises to it.
            let v_switch = lo * lo / (2.0 * gc);
            let t = if lo < 0.0 { (v - v_switch) / -lo } else { h };
            (0.0, h.min(t.max(1e-9)), false)
        }
    }

    /// Whether the stop law from (ρ, ṙ, r̈) (see [`Self::stop_jerk`]) comes to rest within
    /// every constraint of [`Self::ok`], checked at up to [`STOP_MAX_POINTS`] points, and before
    /// the end (or at it, at rest). Since the law depends on the state alone, a state it
    /// keeps safe has a safe successor, its own next step, up to the sampling of the
    /// checks (the dry run has the last word).
    fn safe(&self, rho: f64, v: f64, a: f64) -> bool {
        self.stop_run(rho, v, a, None).is_some()
    }

    /// The stop law's run from (ρ, ṙ, r̈) as in [`Self::safe`]: where it comes to rest, or
    /// `None`; its pieces (a step and its length, s) go to `tail` if given.
    fn stop_run(&self, rho: f64, v: f64, a: f64, mut tail: Option<&mut Vec<Piece>>) -> Option<f64> {
        let (mut r, mut vt, mut at) = (rho, v, a);
        // The step: the stop's own length over the check points (ramp, hold, rest curve).
        let g = self.guaranteed(rho);
        // (Where the range's low end is positive, braking waits: its width sets the pace.)
        let (lo, hi) = self.acc(rho, v);
        let dec = (-lo).max(0.25 * (hi - lo)).max(1e-9);
        let t_stop = a.max(0.0) / g + v / dec + 2.0 * (dec / g);
        let h = (t_stop / STOP_STEPS as f64).max(1e-6);
        for _ in 0..STOP_MAX_POINTS {
            if !self.ok(r, vt, at) {
                return None;
            }
            if vt <= 1e-12 && at >= -1e-9 {
                return (r <= 1.0 + 1e-12).then_some(r);
            }
            if r >= 1.0 {
                return (vt <= 1e-9).then_some(r);
            }
            let (j, hh, on_curve) = self.stop_jerk(r, vt, at, h);
            if on_curve {
                // On the rest curve: ṙ and r̈ fall to zero together, |r̈|³/(6(c·g)²) on.
                let gc = REST_SHARE * self.guaranteed(r);
                let end = r + at * at * -at / (6.0 * gc * gc);
                if end > 1.0 + 1e-12 || !self.ok(end.min(1.0), 0.0, 0.0) {
                    return None;
                }
                if let Some(t) = tail.as_deref_mut() {
                    t.push((
                        Step {
                            r,
                            v: vt,
                            a: at,
                            j: gc,
                        },
                        -at / gc,
                    ));
                }
                return Some(end);
            }
            if j < 0.0 && at > 0.0 && at / -j < hh {
                // The speed's peak inside the step, where r̈ crosses zero: checked itself.
                let (rp, vp, ap) = advance(&Step { r, v: vt, a: at, j }, at / -j);
                if !self.ok(rp.min(1.0), vp, ap) {
                    return None;
                }
            }
            let st = Step { r, v: vt, a: at, j };
            let (r1, v1, a1) = advance(&st, hh);
            if v1 < -1e-12 {
                // It would turn back: no stop.
                return None;
            }
            if let Some(t) = tail.as_deref_mut() {
                t.push((st, hh));
            }
            (r, vt, at) = (r1, v1.max(0.0), a1);
        }
        // Not at rest after that many points: a braking that slow is no proof.
        None
    }
}

/// A step and how long it lasts (s): the stop law's pieces.
pub(super) type Piece = (Step, f64);

/// One step: ρ, ṙ, r̈ at its start and its constant jerk.
#[derive(Clone, Copy, Debug)]
pub(super) struct Step {
    /// r at the start.
    pub r: f64,
    /// ṙ at the start (1/s).
    pub v: f64,
    /// r̈ at the start (1/s²).
    pub a: f64,
    /// The jerk over the step (1/s³).
    pub j: f64,
}

/// The state `dt` into a step: r, ṙ, r̈.
pub(super) fn advance(st: &Step, dt: f64) -> (f64, f64, f64) {
    (
        st.r + st.v * dt + 0.5 * st.a * dt * dt + st.j * dt * dt * dt / 6.0,
        st.v + st.a * dt + 0.5 * st.j * dt * dt,
        st.a + st.j * dt,
    )
}

/// What a tracker decides at each state (r, ṙ, r̈): its jerk bound, whether a step's end
/// is safe (given that bound), the jerk when no step is, and whether to end after a step.
pub(super) trait Policy {
    /// r's jerk bound at the state (1/s³).
    fn jerk_bound(&self, r: f64, v: f64, a: f64) -> f64;
    /// Whether the state a step leads to is safe; `jm` is the step's own bound.
    fn safe_next(&self, r: f64, v: f64, a: f64, jm: f64) -> bool;
    /// The jerk where neither end of [−jm, jm] is safe.
    fn rescue(&self, r: f64, v: f64, a: f64, jm: f64, dt: f64) -> f64;
    /// Whether the tracker ends at this state (after a step).
    fn done(&mut self, r: f64, v: f64, a: f64) -> bool;
}

/// Steps r(t) from rest at r = 0 in steps of `dt`, each with the largest jerk (by
/// bisection) whose end `policy` calls safe; `None` on stalling or past
/// [`TRACK_MAX_STEPS`].
pub(super) fn drive(policy: &mut impl Policy, dt: f64) -> Option<Vec<Step>> {
    let mut steps: Vec<Step> = Vec::new();
    let (mut r, mut v, mut a) = (0.0f64, 0.0f64, 0.0f64);
    let mut idle = 0;
    while r < 1.0 - END_EPS {
        if steps.len() >= TRACK_MAX_STEPS {
            return None;
        }
        let jm = policy.jerk_bound(r, v, a);
        let ok = |j: f64| {
            let (r1, v1, a1) = advance(&Step { r, v, a, j }, dt);
            v1 >= 0.0 && policy.safe_next(r1.min(1.0), v1, a1, jm)
        };
        let mut j = if ok(jm) {
            jm
        } else if !ok(-jm) {
            policy.rescue(r, v, a, jm, dt)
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
        if policy.done(r, v, a) {
            break;
        }
    }
    Some(steps)
}

/// The stop-law tracker (the module text) and its tail: the stop law's pieces to rest.
struct StopTracker<'b, 'a> {
    b: &'b Bound<'a>,
    tail: Vec<Piece>,
}

impl Policy for StopTracker<'_, '_> {
    fn jerk_bound(&self, r: f64, v: f64, a: f64) -> f64 {
        self.b.jerk(r, v, a).max(self.b.guaranteed(r))
    }

    fn safe_next(&self, r: f64, v: f64, a: f64, _jm: f64) -> bool {
        self.b.safe(r, v, a)
    }

    fn rescue(&self, r: f64, v: f64, a: f64, jm: f64, dt: f64) -> f64 {
        // No jerk keeps it safe (the checks sample the stop): the stop law's own.
        let (js, hs, _) = self.b.stop_jerk(r, v, a, dt);
        (js * (hs / dt).min(1.0)).clamp(-jm, jm)
    }

    fn done(&mut self, r: f64, v: f64, a: f64) -> bool {
        // At rest within END_GAP of the end (the samples' last step closes that; the dry
        // run checks it).
        if 1.0 - r < END_GAP && v < 1e-6 {
            return true;
        }
        // Close to the end, the stop law itself once its rest falls within END_GAP of it:
        // its pieces end exactly at rest, which whole steps of dt cannot.
        if 1.0 - r < TAIL_ZONE {
            self.tail.clear();
            if let Some(end) = self.b.stop_run(r, v, a, Some(&mut self.tail)) {
                if end >= 1.0 - END_GAP {
                    return true;
                }
            }
            self.tail.clear();
        }
        false
    }
}

/// Tracks from rest at r = 0 to r = 1: the steps and the tail; `None` on stalling or past
/// [`TRACK_MAX_STEPS`].
fn track(b: &Bound<'_>, dt: f64) -> Option<(Vec<Step>, Vec<Piece>)> {
    let mut policy = StopTracker {
        b,
        tail: Vec::new(),
    };
    let steps = drive(&mut policy, dt)?;
    Some((steps, policy.tail))
}

/// A jerk-limited r(t) in steps of `dt`, then the stop law's pieces to rest.
pub(super) struct Tracked {
    steps: Vec<Step>,
    dt: f64,
    tail: Vec<Piece>,
}

impl Tracked {
    /// Whole steps of `dt` alone.
    pub(super) fn from_steps(steps: Vec<Step>, dt: f64) -> Tracked {
        Tracked {
            steps,
            dt,
            tail: Vec::new(),
        }
    }

    /// Duration (s).
    pub fn duration(&self) -> f64 {
        self.steps.len() as f64 * self.dt + self.tail.iter().map(|p| p.1).sum::<f64>()
    }

    /// r and ṙ at t.
    pub fn at(&self, t: f64) -> (f64, f64) {
        if t <= 0.0 {
            return (0.0, 0.0);
        }
        let k = (t / self.dt).floor() as usize;
        if k >= self.steps.len() {
            let mut tau = t - self.steps.len() as f64 * self.dt;
            for (st, len) in &self.tail {
                if tau <= *len {
                    let (r, v, _) = advance(st, tau);
                    return (r.clamp(0.0, 1.0), v.max(0.0));
                }
                tau -= len;
            }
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
    let (steps, tail) = track(b, dt)?;
    Some(Tracked { steps, dt, tail })
}

#[cfg(test)]
mod tests {
    use super::super::topp::{topp_plain, RLimits};
    use super::*;

    /// A1 turns 100° linearly over the path: q'' = q''' = 0, so r's limits are constant and
    /// the time-optimal S-curve is the 1-D one, `1/V + V/A + A/J`.
    #[test]
    fn tracker_on_a_straight_joint_path_is_within_limits_and_near_the_s_curve_optimum() {
        let n = 201;
        let s: Vec<f64> = (0..n).map(|k| k as f64 / (n - 1) as f64).collect();
        let d1 = vec![[100.0, 0.0, 0.0, 0.0, 0.0, 0.0]; n];
        let d2 = vec![[0.0; 6]; n];
        let d3 = vec![[0.0; 6]; n];
        let factor = vec![1.0; n];
        let lim = RLimits {
            vel: 2.0,
            acc: 3.0,
            dec: 3.0,
            axis_vel: Some([120.0; 6]),
            axis_acc: [400.0; 6],
        };
        let p = topp_plain(&s, &d1, &d2, &lim);
        let stages: Vec<Stage> = (0..n)
            .map(|j| Stage::new(&lim, &d1[j], &d2[j], factor[j]))
            .collect();
        let (r_jerk, axis_jerk) = (30.0, [4000.0; 6]);
        let b = Bound {
            s: &s,
            x: &p.x,
            d1: &d1,
            d2: &d2,
            d3: &d3,
            stages: &stages,
            r_jerk,
            axis_jerk,
            factor: &factor,
            end: (3.0, 30.0),
            g: Vec::new(),
        }
        .with_guaranteed();
        // No other jerk terms: r keeps all of its own jerk limit (the axis allows 40/s³).
        assert!(
            b.g.iter().all(|&g| (g - r_jerk).abs() < 1e-12),
            "g {:?}",
            &b.g[..3]
        );
        let dt = 0.012 * TRACK_DT_FRAC;
        let (steps, tail) = track(&b, dt).expect("the tracker reaches the end");
        let pieces = steps.iter().map(|st| (*st, dt)).chain(tail.iter().copied());
        for (k, (st, _)) in pieces.enumerate() {
            let (vb, _) = b.bound(st.r);
            assert!(
                st.v <= vb * (1.0 + 1e-6) + 1e-9,
                "step {k}: v {} > V {vb}",
                st.v
            );
            assert!(st.a.abs() <= 3.0 * (1.0 + 1e-6), "step {k}: a {}", st.a);
            assert!(st.j.abs() <= r_jerk * (1.0 + 1e-9), "step {k}: j {}", st.j);
        }
        let (last, len) = tail
            .last()
            .copied()
            .unwrap_or((*steps.last().expect("steps"), dt));
        let (r1, v1, a1) = advance(&last, len);
        assert!(
            1.0 - r1 < END_GAP && v1 < 1e-6,
            "ends at r {r1}, v {v1}, a {a1}"
        );
        let optimum = 1.0 / 1.2 + 1.2 / 3.0 + 3.0 / 30.0;
        let t = steps.len() as f64 * dt + tail.iter().map(|p| p.1).sum::<f64>();
        let ratio = t / optimum;
        println!(
            "straight path: tracker {t:.4} s, S-curve optimum {optimum:.4} s, ratio {ratio:.4}"
        );
        assert!((1.0 - 1e-9..=1.05).contains(&ratio), "ratio {ratio}");
    }
}
