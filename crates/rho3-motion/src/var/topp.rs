//! Time-optimal path parameterisation by reachability analysis (TOPP-RA, Pham and Pham,
//! IEEE T-RO 2018) on the grid of the joint path.
//!
//! The state is `x = ṙ²` at the nodes, the control `u = r̈`, constant over each interval, so
//! `x_{j+1} = x_j + 2·Δ_j·u_j`. At node j every constraint is linear in (u, x):
//! - the path parameter's own limits, from the Cartesian channels (path, ORI1, ORI2):
//!   `x ≤ V²`, `−D ≤ u ≤ A`;
//! - each axis's speed: `|q'ᵢ|·√x ≤ vᵢ`, a bound on x;
//! - each axis's acceleration: `−aᵢ ≤ q'ᵢ·u + q''ᵢ·x ≤ aᵢ`.
//!
//! The backward pass computes the controllable sets `K_j = [lo_j, hi_j]`: the x from which
//! rest at the end can still be reached within every constraint; the forward pass takes, from
//! rest, the largest u that stays controllable. This is the time-optimal parameterisation of
//! the grid's problem (Pham and Pham, theorem 1: greedy in the controllable sets is optimal),
//! and it never fails: from rest a creeping u is always admissible.
//!
//! Each stage's sets are the solution of a linear programme in two variables, solved here
//! exactly in closed form: every lower bound on u is a line `p + s·x`, every upper bound
//! another, and the x for which all lower lines lie below all upper lines is an interval,
//! one comparison per pair of lines (at most 8 × 8). A general LP solver would do the same
//! work with allocations and tolerances of its own, a thousand times per plan.

// Axis loops index several arrays in parallel.
#![allow(clippy::needless_range_loop)]

/// Below this |q'ᵢ| (deg per unit r) an axis's acceleration constraint bounds x alone.
const EPS_D1: f64 = 1e-12;

/// Lines per side of a stage: the path parameter's, six axes', two of the S-curve's room.
const MAX_LINES: usize = 10;

/// The limits of one plan: the path parameter's (from the Cartesian channels, with the
/// override) and the axes'.
#[derive(Clone, Copy, Debug)]
pub struct RLimits {
    /// Largest ṙ (1/s).
    pub vel: f64,
    /// Largest r̈ (1/s²).
    pub acc: f64,
    /// Largest −r̈ (1/s²).
    pub dec: f64,
    /// Axis speed limits (deg/s), or `None` for the Cartesian channels alone.
    pub axis_vel: Option<[f64; 6]>,
    /// Axis acceleration limits (deg/s²), with `axis_vel`.
    pub axis_acc: [f64; 6],
}

/// A line `p + s·x` bounding u.
#[derive(Clone, Copy)]
struct Line {
    p: f64,
    s: f64,
}

/// The bounds on u at one node as lines in x, and the bound on x alone.
#[derive(Clone)]
pub(super) struct Stage {
    lower: [Line; MAX_LINES],
    nl: usize,
    upper: [Line; MAX_LINES],
    nu: usize,
    xmax: f64,
}

impl Stage {
    pub(super) fn new(lim: &RLimits, d1: &[f64; 6], d2: &[f64; 6], factor: f64) -> Stage {
        let mut st = Stage {
            lower: [Line { p: 0.0, s: 0.0 }; MAX_LINES],
            nl: 0,
            upper: [Line { p: 0.0, s: 0.0 }; MAX_LINES],
            nu: 0,
            xmax: lim.vel * lim.vel,
        };
        st.push_lower(-lim.dec, 0.0);
        st.push_upper(lim.acc, 0.0);
        if let Some(v) = &lim.axis_vel {
            for i in 0..6 {
                let (c, d) = (d1[i], d2[i]);
                let vi = v[i] * factor;
                let ai = lim.axis_acc[i] * factor;
                if c.abs() > EPS_D1 {
                    st.xmax = st.xmax.min((vi / c) * (vi / c));
                    // −a ≤ c·u + d·x ≤ a.
                    let (lo, hi) = if c > 0.0 { (-ai, ai) } else { (ai, -ai) };
                    st.push_lower(lo / c, -d / c);
                    st.push_upper(hi / c, -d / c);
                } else if d.abs() > 0.0 {
                    st.xmax = st.xmax.min(ai / d.abs());
                }
            }
        }
        st
    }

    /// Adds |u| ≤ p + s·x for each (p, s) of `lines` (the S-curve's jerk room as tangents
    /// from below); past [`MAX_LINES`] a line is left out (two fit beside the path
    /// parameter's and the axes').
    pub(super) fn cap_u(&mut self, lines: &[(f64, f64); 2]) {
        for &(p, s) in lines {
            if self.nu < MAX_LINES && self.nl < MAX_LINES {
                self.push_upper(p, s);
                self.push_lower(-p, -s);
            }
        }
    }

    fn push_lower(&mut self, p: f64, s: f64) {
        self.lower[self.nl] = Line { p, s };
        self.nl += 1;
    }

    fn push_upper(&mut self, p: f64, s: f64) {
        self.upper[self.nu] = Line { p, s };
        self.nu += 1;
    }

    /// The interval of x in [0, xmax] for which some u lies between every lower and upper
    /// line, with the transition to `[lo, hi]` over `ds` as two more lines; `None` if empty.
    fn feasible_x(&self, ds: f64, lo: f64, hi: f64) -> Option<(f64, f64)> {
        let k = 0.5 / ds;
        let tl = Line { p: lo * k, s: -k };
        let tu = Line { p: hi * k, s: -k };
        let (mut xl, mut xh) = (0.0f64, self.xmax);
        let lowers = self.lower[..self.nl].iter().chain(core::iter::once(&tl));
        for l in lowers {
            let uppers = self.upper[..self.nu].iter().chain(core::iter::once(&tu));
            for h in uppers {
                // l.p + l.s·x ≤ h.p + h.s·x  ⇔  (l.s − h.s)·x ≤ h.p − l.p.
                let a = l.s - h.s;
                let b = h.p - l.p;
                if a > 0.0 {
                    xh = xh.min(b / a);
                } else if a < 0.0 {
                    xl = xl.max(b / a);
                } else if b < 0.0 {
                    return None;
                }
            }
        }
        (xl <= xh).then_some((xl, xh))
    }

    /// The range of u the node's own constraints allow at x (lower, upper).
    pub(super) fn u_range(&self, x: f64) -> (f64, f64) {
        let mut lo = f64::NEG_INFINITY;
        let mut hi = f64::INFINITY;
        for h in &self.upper[..self.nu] {
            hi = hi.min(h.p + h.s * x);
        }
        for l in &self.lower[..self.nl] {
            lo = lo.max(l.p + l.s * x);
        }
        (lo, hi)
    }

    /// The largest u at x with `x + 2·ds·u` in `[lo, hi]`.
    fn max_u(&self, x: f64, ds: f64, lo: f64, hi: f64) -> f64 {
        let mut umax = (hi - x) / (2.0 * ds);
        let mut umin = (lo - x) / (2.0 * ds);
        for h in &self.upper[..self.nu] {
            umax = umax.min(h.p + h.s * x);
        }
        for l in &self.lower[..self.nl] {
            umin = umin.max(l.p + l.s * x);
        }
        // Rounding can cross them by a hair at an active stage; the controllable set wins.
        umax.max(umin)
    }
}

/// The plan on the grid: x = ṙ² at the nodes, u = r̈ per interval.
#[derive(Clone, Debug)]
pub struct Topp {
    /// ṙ² at each node (1/s²).
    pub x: Vec<f64>,
    /// r̈ over each interval (1/s²).
    pub u: Vec<f64>,
}

/// Why a grid has no parameterisation (only on rounding trouble: from rest one always exists).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Empty {
    /// The node whose controllable set is empty.
    pub node: usize,
}

/// TOPP-RA on the grid `s` with derivatives `d1`, `d2`; `factor[j]` (≤ 1) scales the axis
/// limits at node j (the planner's margin and its repairs); `extra_cap[j]` bounds x there
/// besides (the S-curve's caps; infinite for none); `u_cap[j]`, up to two bounds
/// |u| ≤ p + s·x there as (p, s) (p in 1/s², s dimensionless): the S-curve's jerk room.
pub fn topp(
    s: &[f64],
    d1: &[[f64; 6]],
    d2: &[[f64; 6]],
    factor: &[f64],
    lim: &RLimits,
    extra_cap: &[f64],
    u_cap: Option<&[[(f64, f64); 2]]>,
) -> Result<Topp, Empty> {
    let m = s.len() - 1;
    let mut stages: Vec<Stage> = (0..=m)
        .map(|j| Stage::new(lim, &d1[j], &d2[j], factor[j]))
        .collect();
    for (st, cap) in stages.iter_mut().zip(extra_cap) {
        st.xmax = st.xmax.min(*cap);
    }
    if let Some(uc) = u_cap {
        for (st, lines) in stages.iter_mut().zip(uc) {
            st.cap_u(lines);
        }
    }
    let mut lo = vec![0.0; m + 1];
    let mut hi = vec![0.0; m + 1];
    for j in (0..m).rev() {
        let ds = s[j + 1] - s[j];
        let (a, b) = stages[j]
            .feasible_x(ds, lo[j + 1], hi[j + 1])
            .ok_or(Empty { node: j })?;
        lo[j] = a;
        hi[j] = b;
    }
    if lo[0] > 0.0 {
        return Err(Empty { node: 0 });
    }
    let mut x = vec![0.0; m + 1];
    let mut u = vec![0.0; m];
    for j in 0..m {
        let ds = s[j + 1] - s[j];
        let uj = stages[j].max_u(x[j], ds, lo[j + 1], hi[j + 1]);
        let next = (x[j] + 2.0 * ds * uj).clamp(lo[j + 1], hi[j + 1]).max(0.0);
        u[j] = (next - x[j]) / (2.0 * ds);
        x[j + 1] = next;
    }
    x[m] = 0.0;
    u[m - 1] = -x[m - 1] / (2.0 * (s[m] - s[m - 1]));
    Ok(Topp { x, u })
}

impl Topp {
    /// Time at each node (s) from the start, with u constant over each interval.
    pub fn times(&self, s: &[f64]) -> Vec<f64> {
        let mut t = vec![0.0; s.len()];
        for j in 0..s.len() - 1 {
            let v = self.x[j].sqrt() + self.x[j + 1].sqrt();
            t[j + 1] = t[j]
                + if v > 0.0 {
                    2.0 * (s[j + 1] - s[j]) / v
                } else {
                    0.0
                };
        }
        t
    }
}

/// [`topp`] with unit factors, no caps and no jerk room: the tests' plain problem.
#[cfg(test)]
pub(super) fn topp_plain(s: &[f64], d1: &[[f64; 6]], d2: &[[f64; 6]], lim: &RLimits) -> Topp {
    let n = s.len();
    topp(s, d1, d2, &vec![1.0; n], lim, &vec![f64::INFINITY; n], None).expect("plan")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cartesian_limits_alone_give_the_trapezoid() {
        // r from 0 to 1 with ṙ ≤ 1, r̈ within ±2: T = 1/1 + 1/2 = 1.5 s.
        let m = 2000;
        let s: Vec<f64> = (0..=m).map(|j| j as f64 / m as f64).collect();
        let z = vec![[0.0; 6]; m + 1];
        let lim = RLimits {
            vel: 1.0,
            acc: 2.0,
            dec: 2.0,
            axis_vel: None,
            axis_acc: [0.0; 6],
        };
        let p = topp_plain(&s, &z, &z, &lim);
        let t = p.times(&s);
        assert!((t[m] - 1.5).abs() < 1e-9, "{}", t[m]);
        assert!(p.x.iter().all(|&x| x <= 1.0 + 1e-12));
        assert!(p.u.iter().all(|&u| u.abs() <= 2.0 + 1e-9));
    }

    #[test]
    fn an_axis_speed_cap_slows_only_its_stretch() {
        // Axis 1 turns 100° per unit r between r = 0.4 and 0.6 (else not), limit 50°/s:
        // ṙ ≤ 0.5 there, 1 elsewhere; r̈ within ±20.
        let m = 8000;
        let s: Vec<f64> = (0..=m).map(|j| j as f64 / m as f64).collect();
        let mut d1 = vec![[0.0; 6]; m + 1];
        for j in 0..=m {
            if (0.4..=0.6).contains(&s[j]) {
                d1[j][0] = 100.0;
            }
        }
        let z = vec![[0.0; 6]; m + 1];
        let lim = RLimits {
            vel: 1.0,
            acc: 20.0,
            dec: 20.0,
            axis_vel: Some([50.0, 1.0, 1.0, 1.0, 1.0, 1.0]),
            axis_acc: [1e9; 6],
        };
        let p = topp_plain(&s, &d1, &z, &lim);
        for j in 0..=m {
            if (0.4..=0.6).contains(&s[j]) {
                assert!(p.x[j].sqrt() <= 0.5 + 1e-9, "r {}: {}", s[j], p.x[j].sqrt());
            }
        }
        // Full speed between the start's ramp and the stretch's braking.
        assert!((p.x[m / 4].sqrt() - 1.0).abs() < 1e-9);
        // Ramps 0→1 and 1→0: 0.05 s, 0.025 each; 1↔0.5: 0.025 s, 0.01875 each; the stretch
        // 0.4 s; the rest cruises at 1: T = 0.15 + 0.4 + (1 − 0.2875) = 1.2625 s.
        let t = p.times(&s);
        assert!((t[m] - 1.2625).abs() < 1e-3, "{}", t[m]);
    }
}
