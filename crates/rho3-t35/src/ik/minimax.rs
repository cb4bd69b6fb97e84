//! The nearest member of a continuum of solutions, exactly.
//!
//! On a singular set the machine axes of a continuum are affine in its free parameters
//! x (one or two, docs/kinematics.md "The singular sets"): `mk(x) − old = b + Σ_j x_j·a_j`.
//! RTRAN's rule picks the member with the smallest largest axis change (L∞), ties within
//! [`crate::NEAREST_TIE_RAD`] broken by the Euclidean norm. That is a small linear
//! programme, `min z` subject to `|b_i + a_i·x| ≤ z`, solved here exactly, without sampling:
//!
//! - **One parameter.** `f(t) = max_i |b_i + a_i t|` is convex and piecewise linear; its
//!   minimum lies at a breakpoint: a kink `b_i + a_i t = 0` or a crossing
//!   `b_i + a_i t = ±(b_j + a_j t)`. At most 6 + 30 candidates are evaluated.
//! - **Two parameters.** The minimum of the LP lies at a vertex where three of the twelve
//!   planes `±(b_i + a_i·x)` are equal: at most C(12, 3) = 220 candidates, each a 2×2
//!   solve.
//! - **Ties.** Where the minimum is flat (axes that do not move dominate), every member with
//!   `f ≤ z* + tie` is a tie; of those the one with the smallest Σ (b_i + a_i·x)² is taken:
//!   the unconstrained least-squares point when it lies in that polygon (an interval for
//!   one parameter), else the best point on its edges (a clamped 1-D quadratic each).
//!
//! No allocation, no iteration beyond those fixed enumerations.

/// Most free parameters a continuum of this arm has (axis 1 and the θ4/θ6 pair).
pub const MAX_FREE: usize = 2;

/// `a` is nearer than `b` by RTRAN's rule: smaller L∞, ties within `tie` broken by L2.
fn nearer(a: (f64, f64), b: (f64, f64), tie: f64) -> bool {
    if libm::fabs(a.0 - b.0) <= tie {
        a.1 < b.1
    } else {
        a.0 < b.0
    }
}

/// The axis changes `b + Σ_j x_j·a_j` of parameters `x` (first `m` used).
fn changes(b: &[f64; 6], a: &[[f64; 6]; MAX_FREE], m: usize, x: &[f64; MAX_FREE]) -> [f64; 6] {
    core::array::from_fn(|i| {
        let mut v = b[i];
        for j in 0..m {
            v += a[j][i] * x[j];
        }
        v
    })
}

/// (L∞, L2) of axis changes.
fn norms(l: &[f64; 6]) -> (f64, f64) {
    let (mut inf, mut two) = (0.0f64, 0.0f64);
    for v in l {
        inf = inf.max(libm::fabs(*v));
        two += v * v;
    }
    (inf, libm::sqrt(two))
}

/// The parameters `x` of the member nearest by RTRAN's rule for axis changes
/// `b + Σ_j x_j·a_j` (`m` = 1 or 2 free parameters; rad), and its distance (L∞, L2).
/// `tie` is the L∞ tie width (rad).
pub fn nearest_affine(
    b: &[f64; 6],
    a: &[[f64; 6]; MAX_FREE],
    m: usize,
    tie: f64,
) -> ([f64; MAX_FREE], (f64, f64)) {
    let m = m.clamp(1, MAX_FREE);
    let eval = |x: &[f64; MAX_FREE]| norms(&changes(b, a, m, x));
    let mut best = [0.0; MAX_FREE];
    let mut best_d = eval(&best);
    let consider = |x: [f64; MAX_FREE], best: &mut [f64; MAX_FREE], bd: &mut (f64, f64)| {
        if !(x[0].is_finite() && x[1].is_finite()) {
            return;
        }
        let d = eval(&x);
        // Strictly smaller L∞ first: the LP's optimum, ties settled below.
        if d.0 < bd.0 {
            *best = x;
            *bd = d;
        }
    };
    if m == 1 {
        for i in 0..6 {
            let ai = a[0][i];
            if ai != 0.0 {
                consider([-b[i] / ai, 0.0], &mut best, &mut best_d);
            }
            for j in i + 1..6 {
                for sg in [1.0, -1.0] {
                    let den = ai - sg * a[0][j];
                    if den != 0.0 {
                        consider([-(b[i] - sg * b[j]) / den, 0.0], &mut best, &mut best_d);
                    }
                }
            }
        }
    } else {
        // Pieces p = 2i + k: sign s = +1 (k = 0) or −1 (k = 1) times b_i + a_i·x.
        let piece = |p: usize| {
            let (i, s) = (p / 2, if p % 2 == 0 { 1.0 } else { -1.0 });
            (s * b[i], s * a[0][i], s * a[1][i])
        };
        for p in 0..12 {
            let (bp, ap0, ap1) = piece(p);
            for q in p + 1..12 {
                let (bq, aq0, aq1) = piece(q);
                for r in q + 1..12 {
                    let (br, ar0, ar1) = piece(r);
                    // (P_p − P_q)(x) = 0 and (P_p − P_r)(x) = 0.
                    let (m00, m01, c0) = (ap0 - aq0, ap1 - aq1, bq - bp);
                    let (m10, m11, c1) = (ap0 - ar0, ap1 - ar1, br - bp);
                    let det = m00 * m11 - m01 * m10;
                    if det != 0.0 {
                        let x = [(c0 * m11 - m01 * c1) / det, (m00 * c1 - c0 * m10) / det];
                        consider(x, &mut best, &mut best_d);
                    }
                }
            }
        }
    }
    let zp = best_d.0 + tie;
    let mut pick = (best, best_d);
    let offer = |x: [f64; MAX_FREE], pick: &mut ([f64; MAX_FREE], (f64, f64))| {
        if !(x[0].is_finite() && x[1].is_finite()) {
            return;
        }
        let d = eval(&x);
        if d.0 <= zp && nearer(d, pick.1, tie) {
            *pick = (x, d);
        }
    };
    // Least squares: G·x = −h with G = Σ a_i a_iᵀ, h = Σ b_i a_i.
    let mut g = [[0.0; MAX_FREE]; MAX_FREE];
    let mut h = [0.0; MAX_FREE];
    for i in 0..6 {
        for j in 0..m {
            h[j] += b[i] * a[j][i];
            for k in 0..m {
                g[j][k] += a[j][i] * a[k][i];
            }
        }
    }
    if m == 1 {
        if g[0][0] > 0.0 {
            // The tie interval of t, then the least-squares t clamped into it.
            let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
            for i in 0..6 {
                let ai = a[0][i];
                if ai != 0.0 {
                    let (t1, t2) = ((-zp - b[i]) / ai, (zp - b[i]) / ai);
                    lo = lo.max(t1.min(t2));
                    hi = hi.min(t1.max(t2));
                }
            }
            if lo <= hi {
                let t = (-h[0] / g[0][0]).clamp(lo, hi);
                offer([t, 0.0], &mut pick);
            }
        }
        return pick;
    }
    let det = g[0][0] * g[1][1] - g[0][1] * g[1][0];
    if det != 0.0 {
        let x0 = [
            (-h[0] * g[1][1] + h[1] * g[0][1]) / det,
            (-h[1] * g[0][0] + h[0] * g[1][0]) / det,
        ];
        offer(x0, &mut pick);
    }
    // The edges of the tie polygon: n·x ≤ c for n = s·a_i, c = zp − s·b_i.
    let cons = |p: usize| {
        let (i, s) = (p / 2, if p % 2 == 0 { 1.0 } else { -1.0 });
        ([s * a[0][i], s * a[1][i]], zp - s * b[i])
    };
    for p in 0..12 {
        let (n, c) = cons(p);
        let nn = n[0] * n[0] + n[1] * n[1];
        if nn == 0.0 {
            continue;
        }
        let xp = [n[0] * c / nn, n[1] * c / nn];
        let d = [-n[1], n[0]];
        let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
        let mut empty = false;
        for q in 0..12 {
            if q == p {
                continue;
            }
            let (nq, cq) = cons(q);
            let nd = nq[0] * d[0] + nq[1] * d[1];
            let rest = cq - (nq[0] * xp[0] + nq[1] * xp[1]);
            if nd > 0.0 {
                hi = hi.min(rest / nd);
            } else if nd < 0.0 {
                lo = lo.max(rest / nd);
            } else if rest < 0.0 {
                empty = true;
            }
        }
        if empty || !(lo <= hi) {
            continue;
        }
        // Q(xp + u·d) = const + 2u·d·(G·xp + h) + u²·dᵀGd.
        let gd = [
            g[0][0] * d[0] + g[0][1] * d[1],
            g[1][0] * d[0] + g[1][1] * d[1],
        ];
        let dgd = d[0] * gd[0] + d[1] * gd[1];
        let gx = [
            g[0][0] * xp[0] + g[0][1] * xp[1] + h[0],
            g[1][0] * xp[0] + g[1][1] * xp[1] + h[1],
        ];
        let lin = d[0] * gx[0] + d[1] * gx[1];
        let u = if dgd > 0.0 { -lin / dgd } else { 0.0 };
        let u = u.clamp(lo, hi);
        offer([xp[0] + u * d[0], xp[1] + u * d[1]], &mut pick);
    }
    pick
}

#[cfg(test)]
// Test code: std's float methods as an independent check (clippy.toml).
#[allow(clippy::disallowed_methods)]
mod tests {
    use super::*;

    /// A brute-force check on a fine grid: nothing on it is nearer than the exact answer.
    fn grid_check(b: [f64; 6], a: [[f64; 6]; 2], m: usize) {
        let (x, d) = nearest_affine(&b, &a, m, 1e-12);
        let dd = norms(&changes(&b, &a, m, &x));
        assert_eq!(d, dd, "reported distance is the member's");
        let steps = if m == 1 { 20_000 } else { 400 };
        for i in 0..=steps {
            for j in 0..=(if m == 1 { 0 } else { steps }) {
                let y = [
                    -4.0 + 8.0 * i as f64 / steps as f64,
                    -4.0 + 8.0 * j as f64 / steps as f64,
                ];
                let e = norms(&changes(&b, &a, m, &y));
                assert!(
                    e.0 >= d.0 - 1e-12,
                    "b {b:?} a {a:?}: grid point {y:?} has L∞ {} < {}",
                    e.0,
                    d.0
                );
            }
        }
    }

    #[test]
    fn one_parameter_minimax_is_exact() {
        // θ4/θ6 pair without coupling: max(|b4 + t|, |b6 − t|) is minimal at the midpoint.
        let b = [0.1, 0.0, 0.0, 1.0, 0.0, 0.6];
        let a = [[0.0, 0.0, 0.0, 1.0, 0.0, -1.0], [0.0; 6]];
        let (x, d) = nearest_affine(&b, &a, 1, 1e-12);
        assert!((x[0] - (-0.2)).abs() < 1e-15, "t = {}", x[0]);
        assert!((d.0 - 0.8).abs() < 1e-15);
        grid_check(b, a, 1);
        // Coupled: axis 5 moves too.
        grid_check(
            [0.3, -0.2, 0.1, 2.0, -0.5, -1.0],
            [[0.0, 0.0, 0.0, -1.0, 0.1, 1.07], [0.0; 6]],
            1,
        );
    }

    #[test]
    fn a_flat_minimum_is_settled_by_the_euclidean_norm() {
        // Axis 1 (fixed) dominates: every t with |0.5 + t| ≤ 2 and |−0.1 − t| ≤ 2 ties; the
        // least-squares member splits the pair evenly.
        let b = [2.0, 0.0, 0.0, 0.5, 0.0, -0.1];
        let a = [[0.0, 0.0, 0.0, 1.0, 0.0, -1.0], [0.0; 6]];
        let (x, d) = nearest_affine(&b, &a, 1, 1e-12);
        assert!((x[0] - (-0.3)).abs() < 1e-15, "t = {}", x[0]);
        assert_eq!(d.0, 2.0);
        // Bosch's convention (t = 0, keep the old θ4) has the same L∞ but a larger L2.
        assert!(d.1 < norms(&b).1);
    }

    #[test]
    fn two_parameter_minimax_is_exact() {
        // Axes 1, 4 and 6 in line: axis 1 and the θ4/θ6 pair, θ6 moving with both.
        let a = [
            [1.0, 0.0, 0.0, 0.0, 0.0, -1.0],
            [0.0, 0.0, 0.0, 1.0, 0.0, -1.0],
        ];
        for b in [
            [0.9, 0.1, 0.0, -0.4, 0.0, 1.5],
            [-2.0, 0.0, 0.3, 2.5, 0.0, -3.0],
            [0.0, 0.0, 0.0, 0.0, 0.2, 0.0],
        ] {
            grid_check(b, a, 2);
        }
        // With couplings (axis 5 moves with axis 4).
        let a = [
            [-1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
            [0.0, 0.0, 0.0, -1.0, 0.1, 1.07],
        ];
        grid_check([1.0, -0.3, 0.2, 2.0, -1.0, 0.4], a, 2);
    }
}
