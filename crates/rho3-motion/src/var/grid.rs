//! The joint path of a CP move on a grid of the path parameter: the commanded axes at each
//! node, by the cycle's own step (`cp_step_at`, RTRANP35 seeded with the previous node's
//! axes, or the `joint` mode's Newton), refined where an axis moves fast, and the first and
//! second derivatives q'(r), q''(r) that the path-speed planner needs.

// Axis loops index several arrays in parallel.
#![allow(clippy::needless_range_loop)]

use rho3_t35::cp::{cp_step_at, AxisLimits, AxisState, CpMove, Stop};
use rho3_t35::TTRAFO_GLOBAL;

/// Grid spacing (mm of path) of the first, uniform grid; at least [`GRID_MIN_NODES`].
pub const GRID_STEP_MM: f64 = 2.5;
/// Fewest intervals of the first grid (also for pure reorientations).
pub const GRID_MIN_NODES: usize = 200;
/// Most nodes of a grid (bounds the planning work: one transformation per node).
pub const GRID_MAX_NODES: usize = 40_000;
/// An interval is halved while an axis moves more than this over it (deg).
pub const GRID_DQ_MAX_DEG: f64 = 0.25;
/// Intervals are not halved below this width of r (dimensionless): an axis that still
/// moves more than [`GRID_JUMP_DEG`] over it jumps, and no path speed passes it.
pub const GRID_DR_MIN: f64 = 1e-11;
/// The axis change (deg) over an interval of [`GRID_DR_MIN`] that counts as a jump.
pub const GRID_JUMP_DEG: f64 = 1.0;

/// Axis limits that never stop a step: the grid records the joint path, the planner judges it.
const UNLIMITED: AxisLimits = AxisLimits {
    vel: [f64::INFINITY; 6],
    acc: [f64::INFINITY; 6],
    jerk: [f64::INFINITY; 6],
};

/// The joint path at the nodes.
#[derive(Clone, Debug)]
pub struct Grid {
    /// The path parameter of each node, `0 = s[0] < … < s[M] = 1`.
    pub s: Vec<f64>,
    /// The state after each node's step (axes and O, A, T: the next node's old values).
    pub st: Vec<AxisState>,
    /// q'(r) at each node (deg per unit r), per axis.
    pub d1: Vec<[f64; 6]>,
    /// q''(r) at each node (deg per unit r²), per axis.
    pub d2: Vec<[f64; 6]>,
}

/// Why the joint path has no parameterisation at all.
#[derive(Clone, Debug, PartialEq)]
pub enum GridFailure {
    /// The transformation fails at `r` (the path leaves the workspace there).
    Trans {
        /// Where.
        r: f64,
        /// The stop, with the code and the pose.
        stop: Stop,
    },
    /// Axis `axis` (0-based) jumps by `deg` at `r`: no speed passes it.
    Jump {
        /// Where.
        r: f64,
        /// Axis index, 0 for A1.
        axis: usize,
        /// The jump (deg).
        deg: f64,
        /// The axes before the jump.
        at: Box<AxisState>,
    },
}

/// The cycle's own step at `r` from `from`, with no axis limit: the state reached, or the
/// transformation's stop.
pub(super) fn node(
    g: &mut TTRAFO_GLOBAL,
    mv: &CpMove,
    r: f64,
    from: &AxisState,
) -> Result<AxisState, Stop> {
    let mut st = *from;
    let step = cp_step_at(g, mv, r, &mut st, &UNLIMITED);
    match step.stop {
        None => Ok(st),
        Some(s) => Err(s),
    }
}

fn dq(a: &AxisState, b: &AxisState) -> (usize, f64) {
    let mut best = (0, 0.0);
    for i in 0..6 {
        let d = (a.mk[i] - b.mk[i]).abs();
        if d > best.1 {
            best = (i, d);
        }
    }
    best
}

impl Grid {
    /// The joint path of `mv` from `start` (the move's start state), on slot `g` (a copy is
    /// used); `length_mm` sizes the first grid.
    pub fn build(
        g: &TTRAFO_GLOBAL,
        mv: &CpMove,
        start: &AxisState,
        length_mm: f64,
    ) -> Result<Grid, GridFailure> {
        let mut g = *g;
        let m0 =
            ((length_mm / GRID_STEP_MM).ceil() as usize).clamp(GRID_MIN_NODES, GRID_MAX_NODES / 4);
        let h0 = 1.0 / m0 as f64;
        let mut s = Vec::with_capacity(m0 + 1);
        let mut st = Vec::with_capacity(m0 + 1);
        s.push(0.0);
        st.push(*start);
        // March from r = 0 to 1, each node seeded with the one before (so the joint path
        // stays on one branch), halving the step while an axis moves too far over it.
        let (mut r, mut h) = (0.0f64, h0);
        while r < 1.0 {
            if s.len() >= GRID_MAX_NODES {
                let (axis, d) = dq(&st[st.len() - 2], &st[st.len() - 1]);
                return Err(GridFailure::Jump {
                    r,
                    axis,
                    deg: d,
                    at: Box::new(st[st.len() - 1]),
                });
            }
            let next = if r + h >= 1.0 - 1e-12 { 1.0 } else { r + h };
            let cur = st[st.len() - 1];
            let x = node(&mut g, mv, next, &cur)
                .map_err(|stop| GridFailure::Trans { r: next, stop })?;
            let (axis, d) = dq(&cur, &x);
            if d > GRID_DQ_MAX_DEG && next - r > GRID_DR_MIN {
                h = 0.5 * (next - r);
                continue;
            }
            if d > GRID_JUMP_DEG {
                return Err(GridFailure::Jump {
                    r,
                    axis,
                    deg: d,
                    at: Box::new(cur),
                });
            }
            s.push(next);
            st.push(x);
            r = next;
            if d < 0.25 * GRID_DQ_MAX_DEG {
                h = (2.0 * h).min(h0);
            }
        }
        let (d1, d2) = derivatives(&s, &st);
        Ok(Grid { s, st, d1, d2 })
    }

    /// Number of intervals M.
    pub fn intervals(&self) -> usize {
        self.s.len() - 1
    }
}

/// q' and q'' at every node from the quadratic through it and its neighbours (one-sided
/// at the ends), on the non-uniform grid.
fn derivatives(s: &[f64], st: &[AxisState]) -> (Vec<[f64; 6]>, Vec<[f64; 6]>) {
    let m = s.len();
    let mut d1 = vec![[0.0; 6]; m];
    let mut d2 = vec![[0.0; 6]; m];
    if m < 3 {
        if m == 2 {
            let h = s[1] - s[0];
            for i in 0..6 {
                let v = (st[1].mk[i] - st[0].mk[i]) / h;
                d1[0][i] = v;
                d1[1][i] = v;
            }
        }
        return (d1, d2);
    }
    for j in 0..m {
        // The three nodes of the quadratic, and where its derivatives are taken.
        let c = j.clamp(1, m - 2);
        let (a, b) = (c - 1, c + 1);
        let h1 = s[c] - s[a];
        let h2 = s[b] - s[c];
        let x = s[j] - s[c];
        for i in 0..6 {
            let (qa, qc, qb) = (st[a].mk[i], st[c].mk[i], st[b].mk[i]);
            // Divided differences: q(x) = qc + f1·x + f2·x·(x − h2)... written in Newton form.
            let sa = (qc - qa) / h1;
            let sb = (qb - qc) / h2;
            let curv = 2.0 * (sb - sa) / (h1 + h2);
            // Slope at c of the quadratic, then at x = s[j] − s[c].
            let slope_c = (sa * h2 + sb * h1) / (h1 + h2);
            d1[j][i] = slope_c + curv * x;
            d2[j][i] = curv;
        }
    }
    (d1, d2)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn st(q: f64) -> AxisState {
        let mut mk = [0.0; 20];
        mk[0] = q;
        AxisState::at_rest(mk, [0.0; 3])
    }

    #[test]
    fn derivatives_are_exact_for_a_quadratic_on_an_uneven_grid() {
        let s = [0.0, 0.1, 0.15, 0.4, 0.7, 1.0];
        let f = |x: f64| 3.0 + 2.0 * x - 5.0 * x * x;
        let v: Vec<AxisState> = s.iter().map(|&x| st(f(x))).collect();
        let (d1, d2) = derivatives(&s, &v);
        for (j, &x) in s.iter().enumerate() {
            assert!(
                (d1[j][0] - (2.0 - 10.0 * x)).abs() < 1e-9,
                "node {j}: {}",
                d1[j][0]
            );
            assert!((d2[j][0] + 10.0).abs() < 1e-9, "node {j}: {}", d2[j][0]);
        }
    }
}
