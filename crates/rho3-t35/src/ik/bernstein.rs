//! Certified real-root isolation of a degree-12 polynomial in Bernstein form on [−1, 1].
//!
//! The polynomial comes from 13 values at Chebyshev nodes (an exact interpolation: the
//! function is a polynomial of degree 12) together with a bound on their errors. Descartes'
//! rule of signs in the Bernstein basis decides an interval: no sign change in the
//! coefficients means no root, exactly one means exactly one root. A coefficient whose
//! magnitude is within the error bound has no certain sign; intervals that cannot be decided
//! are halved by de Casteljau's algorithm (convex combinations: the error bound of the
//! coefficients carries over unchanged). What remains undecided is reported as such, never
//! dropped: an interval where every coefficient lies within the error bound (`Undecided`,
//! the caller resamples it more finely) or an interval narrower than [`MIN_WIDTH`] that
//! still has sign changes (`Cluster`: roots closer together than the data can separate).

/// Degree of the polynomials.
pub const DEG: usize = 12;
/// Number of coefficients.
pub const NCOEF: usize = DEG + 1;
/// Bernstein coefficients on an interval.
pub type Bern = [f64; NCOEF];

/// The interpolation nodes on [−1, 1]: the 13 Chebyshev points `cos((2j+1)π/26)`, ascending.
pub const NODES: [f64; NCOEF] = [
    -0.992708874098054,
    -0.9350162426854148,
    -0.8229838658936564,
    -0.6631226582407952,
    -0.46472317204376856,
    -0.23931566428755777,
    0.0,
    0.23931566428755777,
    0.46472317204376856,
    0.6631226582407952,
    0.8229838658936564,
    0.9350162426854148,
    0.992708874098054,
];

/// Values at [`NODES`] → Bernstein coefficients on [−1, 1] (the inverse of the 13×13
/// collocation matrix, computed in 60-digit arithmetic and rounded once by
/// `tools/bernstein_matrix.py`).
#[rustfmt::skip]
pub const VAL_TO_BERN: [[f64; NCOEF]; NCOEF] = include!("bernstein_matrix.in");

/// Smallest interval width (on [−1, 1]) that is still halved: 2⁻⁴⁰.
pub const MIN_WIDTH: f64 = 9.094947017729282e-13;
/// Most intervals an isolation reports; more is reported as an overflow.
pub const MAX_PIECES: usize = 24;

/// What is known of the roots in an interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Exactly one simple root; the end values have opposite signs.
    One,
    /// Sign changes left in an interval narrower than [`MIN_WIDTH`].
    Cluster,
    /// Every coefficient lies within the error bound: the data cannot tell.
    Undecided,
}

/// An interval of [−1, 1] and what is known of its roots.
#[derive(Clone, Copy, Debug)]
pub struct Piece {
    /// Left end.
    pub lo: f64,
    /// Right end.
    pub hi: f64,
    /// What is known.
    pub kind: Kind,
    /// For [`Kind::One`]: the root, refined on the polynomial ([`refine`]); otherwise the
    /// middle.
    pub root: f64,
}

/// The result of an isolation.
#[derive(Clone, Copy, Debug)]
pub struct Pieces {
    /// The pieces, in ascending order; adjacent `Undecided` pieces are merged.
    pub list: [Piece; MAX_PIECES],
    /// How many are used.
    pub len: usize,
    /// More than [`MAX_PIECES`] were needed (never seen; the caller treats it as failure).
    pub overflow: bool,
    /// de Casteljau halvings done.
    pub splits: u32,
}

impl Pieces {
    fn push(&mut self, p: Piece) {
        if self.len > 0 {
            let last = &mut self.list[self.len - 1];
            if last.kind == Kind::Undecided && p.kind == Kind::Undecided && last.hi == p.lo {
                last.hi = p.hi;
                return;
            }
        }
        if self.len == MAX_PIECES {
            self.overflow = true;
            return;
        }
        self.list[self.len] = p;
        self.len += 1;
    }

    /// The used pieces.
    pub fn as_slice(&self) -> &[Piece] {
        &self.list[..self.len]
    }
}

/// Bernstein coefficients from the values at [`NODES`], and a bound on their error from the
/// values' error bounds `err`.
pub fn from_values(v: &[f64; NCOEF], err: &[f64; NCOEF]) -> (Bern, f64) {
    apply(&VAL_TO_BERN, v, err)
}

/// Bernstein coefficients `m·v` from values `v` with errors `err`, and the coefficients'
/// error bound.
pub fn apply(m: &[[f64; NCOEF]; NCOEF], v: &[f64; NCOEF], err: &[f64; NCOEF]) -> (Bern, f64) {
    let mut b = [0.0; NCOEF];
    let mut bound = 0.0f64;
    for (i, row) in m.iter().enumerate() {
        let (mut s, mut e, mut a) = (0.0, 0.0, 0.0);
        for j in 0..NCOEF {
            s += row[j] * v[j];
            e += libm::fabs(row[j]) * err[j];
            a += libm::fabs(row[j] * v[j]);
        }
        b[i] = s;
        // The product itself rounds at most 13 times per coefficient.
        bound = bound.max(e + 2.0 * NCOEF as f64 * f64::EPSILON * a);
    }
    (b, bound)
}

/// de Casteljau at the midpoint: the coefficients on the left and the right half.
pub fn split(b: &Bern) -> (Bern, Bern) {
    let mut w = *b;
    let mut left = [0.0; NCOEF];
    let mut right = [0.0; NCOEF];
    left[0] = w[0];
    right[DEG] = w[DEG];
    // One level per call with a constant trip count, so that every level unrolls without
    // bounds checks: the isolation's hottest loop (callgrind). The same operations in the
    // same order as the plain double loop, so the results are bit for bit the same.
    casteljau_level::<1>(&mut w, &mut left, &mut right);
    casteljau_level::<2>(&mut w, &mut left, &mut right);
    casteljau_level::<3>(&mut w, &mut left, &mut right);
    casteljau_level::<4>(&mut w, &mut left, &mut right);
    casteljau_level::<5>(&mut w, &mut left, &mut right);
    casteljau_level::<6>(&mut w, &mut left, &mut right);
    casteljau_level::<7>(&mut w, &mut left, &mut right);
    casteljau_level::<8>(&mut w, &mut left, &mut right);
    casteljau_level::<9>(&mut w, &mut left, &mut right);
    casteljau_level::<10>(&mut w, &mut left, &mut right);
    casteljau_level::<11>(&mut w, &mut left, &mut right);
    casteljau_level::<12>(&mut w, &mut left, &mut right);
    (left, right)
}

// `split` spells out the levels 1..=12.
const _: () = assert!(DEG == 12);

/// Level `R` of de Casteljau's triangle at the midpoint.
#[inline(always)]
fn casteljau_level<const R: usize>(w: &mut Bern, left: &mut Bern, right: &mut Bern) {
    for i in 0..=DEG - R {
        w[i] = 0.5 * (w[i] + w[i + 1]);
    }
    left[R] = w[0];
    right[DEG - R] = w[DEG - R];
}

/// The polynomial at `x` ∈ [0, 1] of its interval (0 = left end), by Horner's scheme in
/// `x/(1−x)` or `(1−x)/x`, whichever is at most 1.
pub fn eval(b: &Bern, x: f64) -> f64 {
    // Binomial coefficients C(12, i).
    const BINOM: [f64; NCOEF] = [
        1.0, 12.0, 66.0, 220.0, 495.0, 792.0, 924.0, 792.0, 495.0, 220.0, 66.0, 12.0, 1.0,
    ];
    if x <= 0.5 {
        let y = x / (1.0 - x);
        let mut s = b[DEG] * BINOM[DEG];
        for i in (0..DEG).rev() {
            s = s * y + b[i] * BINOM[i];
        }
        s * pow12(1.0 - x)
    } else {
        let y = (1.0 - x) / x;
        let mut s = b[0] * BINOM[0];
        for i in 1..=DEG {
            s = s * y + b[i] * BINOM[i];
        }
        s * pow12(x)
    }
}

/// `x¹²` by four multiplications.
#[inline(always)]
pub fn pow12(x: f64) -> f64 {
    let x2 = x * x;
    let x4 = x2 * x2;
    x4 * x4 * x4
}

/// What Descartes' rule says of coefficients `c`: `Some(Kind)` when decided, `None` when the
/// interval must be halved, and `Err(())` when it holds no root.
#[inline]
fn classify(c: &Bern, bound: f64, narrow: bool) -> Result<Option<Kind>, ()> {
    let mut small = 0usize;
    let mut v = 0u32;
    let mut prev = 0.0f64;
    // Branch-free: the signs are random, so branches would mispredict half the time.
    for &x in c {
        let big = libm::fabs(x) > bound;
        small += usize::from(!big);
        v += u32::from(big && prev != 0.0 && (x > 0.0) != (prev > 0.0));
        prev = if big { x } else { prev };
    }
    Ok(if small == NCOEF {
        Some(Kind::Undecided)
    } else if small == 0 && v == 0 {
        return Err(());
    } else if small == 0 && v == 1 {
        Some(Kind::One)
    } else if narrow {
        Some(Kind::Cluster)
    } else {
        None
    })
}

/// Isolates the roots of `b` (coefficients on [−1, 1], each within `bound` of the truth).
pub fn isolate(b: &Bern, bound: f64) -> Pieces {
    isolate_within(b, bound, MAX_SPLITS)
}

/// [`isolate`] with at most `max_splits` halvings: one more sets `overflow` and stops.
///
/// Depth first, left half first, so pieces come out in ascending order, as a recursion
/// would visit them; the pending right halves wait on a fixed stack of [`MAX_DEPTH`]
/// entries (a halving happens only above that depth, and each one leaves one right half
/// per level), so the stack use is fixed instead of 41 nested frames.
fn isolate_within(b: &Bern, bound: f64, max_splits: u32) -> Pieces {
    let mut out = Pieces {
        list: [Piece {
            lo: 0.0,
            hi: 0.0,
            kind: Kind::One,
            root: 0.0,
        }; MAX_PIECES],
        len: 0,
        overflow: false,
        splits: 0,
    };
    let mut pending = [Pending {
        c: [0.0; NCOEF],
        lo: 0.0,
        hi: 0.0,
        depth: 0,
    }; MAX_DEPTH as usize];
    let mut top = 0usize;
    let mut cur = Pending {
        c: *b,
        lo: -1.0,
        hi: 1.0,
        depth: 0,
    };
    loop {
        let Pending { c, lo, hi, depth } = cur;
        let narrow = hi - lo < MIN_WIDTH || depth >= MAX_DEPTH;
        match classify(&c, bound, narrow) {
            Err(()) => {}
            Ok(Some(kind)) => {
                let root = if kind == Kind::One {
                    lo + (hi - lo) * refine(&c, bound)
                } else {
                    0.5 * (lo + hi)
                };
                out.push(Piece { lo, hi, kind, root });
            }
            Ok(None) => {
                if out.splits >= max_splits {
                    out.overflow = true;
                    return out;
                }
                let mid = 0.5 * (lo + hi);
                let (l, r) = split(&c);
                out.splits += 1;
                // depth < MAX_DEPTH here (narrow decides), so at most MAX_DEPTH wait.
                pending[top] = Pending {
                    c: r,
                    lo: mid,
                    hi,
                    depth: depth + 1,
                };
                top += 1;
                cur = Pending {
                    c: l,
                    lo,
                    hi: mid,
                    depth: depth + 1,
                };
                continue;
            }
        }
        if top == 0 {
            return out;
        }
        top -= 1;
        cur = pending[top];
    }
}

/// An interval still to be classified: its coefficients, ends and depth.
#[derive(Clone, Copy)]
struct Pending {
    c: Bern,
    lo: f64,
    hi: f64,
    depth: u32,
}

/// Most de Casteljau halvings of one isolation; one more is reported as an overflow (code 6
/// for the caller), so that the isolation's cost has a counted bound. 2.4× the most seen
/// (857 in one whole `solve_all` of 60,000 random and singular poses, issue 19).
pub const MAX_SPLITS: u32 = 2048;

/// Deepest halving: log2(2 / MIN_WIDTH) = 41.
pub const MAX_DEPTH: u32 = 41;

/// The root of `c` in its interval (which holds exactly one, with end values of opposite
/// signs), as a fraction of the interval. Newton's method on the polynomial, safeguarded by
/// the bracket (bisection when a step leaves it), stopped when the value is within `bound`
/// (nothing more can be known) or after [`REFINE_ITER`] steps.
pub fn refine(c: &Bern, bound: f64) -> f64 {
    // Derivative coefficients: 12·(b_{i+1} − b_i), degree 11.
    let mut d = [0.0; DEG];
    for i in 0..DEG {
        d[i] = DEG as f64 * (c[i + 1] - c[i]);
    }
    let (mut a, mut b) = (0.0f64, 1.0f64);
    let fa_pos = c[0] > 0.0;
    let (fa, fb) = (c[0], c[DEG]);
    let mut x = a - fa * (b - a) / (fb - fa);
    if !(x > a && x < b) {
        x = 0.5;
    }
    for _ in 0..REFINE_ITER {
        let fx = eval(c, x);
        if !(libm::fabs(fx) > bound) {
            return x;
        }
        if (fx > 0.0) == fa_pos {
            a = x;
        } else {
            b = x;
        }
        let dx = eval11(&d, x);
        let mut xn = x - fx / dx;
        if !(xn > a && xn < b) {
            xn = 0.5 * (a + b);
        }
        if libm::fabs(xn - x) <= 2.0 * f64::EPSILON * libm::fabs(x).max(f64::MIN_POSITIVE) {
            return xn;
        }
        x = xn;
    }
    x
}

/// A degree-11 Bernstein polynomial at `x` ∈ [0, 1] (the derivative in [`refine`]).
fn eval11(d: &[f64; DEG], x: f64) -> f64 {
    const BINOM: [f64; DEG] = [
        1.0, 11.0, 55.0, 165.0, 330.0, 462.0, 462.0, 330.0, 165.0, 55.0, 11.0, 1.0,
    ];
    let n = DEG - 1;
    if x <= 0.5 {
        let y = x / (1.0 - x);
        let mut s = d[n] * BINOM[n];
        for i in (0..n).rev() {
            s = s * y + d[i] * BINOM[i];
        }
        s * pow12(1.0 - x) / (1.0 - x)
    } else {
        let y = (1.0 - x) / x;
        let mut s = d[0] * BINOM[0];
        for i in 1..=n {
            s = s * y + d[i] * BINOM[i];
        }
        s * pow12(x) / x
    }
}

/// Bound on the steps of [`refine`] (safeguarded Newton converges quadratically; 60 also
/// covers plain bisection to the double-precision resolution of [0, 1]).
pub const REFINE_ITER: usize = 60;

#[cfg(test)]
mod tests {

    /// The unrolled `split` is the plain de Casteljau double loop, bit for bit.
    #[test]
    fn split_is_the_plain_double_loop() {
        let mut b = [0.0; NCOEF];
        for (i, x) in b.iter_mut().enumerate() {
            *x = libm::sin(1.7 * i as f64 + 0.3) * (1.0 + i as f64 * 1e-3);
        }
        let (l, r) = split(&b);
        let mut w = b;
        let (mut lw, mut rw) = ([0.0; NCOEF], [0.0; NCOEF]);
        lw[0] = w[0];
        rw[DEG] = w[DEG];
        for k in 1..=DEG {
            for i in 0..=DEG - k {
                w[i] = 0.5 * (w[i] + w[i + 1]);
            }
            lw[k] = w[0];
            rw[DEG - k] = w[DEG - k];
        }
        for i in 0..NCOEF {
            assert_eq!(l[i].to_bits(), lw[i].to_bits(), "left {i}");
            assert_eq!(r[i].to_bits(), rw[i].to_bits(), "right {i}");
        }
    }

    use super::*;

    /// A polynomial given by its roots (times a constant), sampled at the nodes, and the
    /// error bound of its coefficients.
    fn from_roots(roots: &[f64], scale: f64) -> (Bern, f64) {
        let mut v = [0.0; NCOEF];
        for (j, s) in NODES.iter().enumerate() {
            let mut p = scale;
            for r in roots {
                p *= s - r;
            }
            // Pad to degree 12 with a positive factor.
            for _ in roots.len()..DEG {
                p *= 2.5 + s;
            }
            v[j] = p;
        }
        from_values(&v, &[0.0; NCOEF])
    }

    #[test]
    fn interpolation_reproduces_a_polynomial() {
        let (b, _) = from_roots(&[-0.3, 0.1, 0.7], 1.0);
        for &s in &[-1.0, -0.5, 0.0, 0.25, 0.9, 1.0] {
            let want = (s + 0.3) * (s - 0.1) * (s - 0.7) * libm::pow(2.5 + s, 9.0);
            let got = eval(&b, 0.5 * (s + 1.0));
            assert!(
                (got - want).abs() < 1e-11 * want.abs().max(1.0),
                "s {s}: {got} vs {want}"
            );
        }
    }

    #[test]
    fn isolates_separated_roots() {
        let roots = [-0.9, -0.2, 0.3, 0.31, 0.8];
        let (b, bound) = from_roots(&roots, 1.0);
        let p = isolate(&b, bound);
        assert!(!p.overflow);
        assert_eq!(p.len, 5, "{:?}", p.as_slice());
        for (q, want) in p.as_slice().iter().zip(roots) {
            assert_eq!(q.kind, Kind::One, "{q:?}");
            let r = q.root;
            assert!((r - want).abs() < 1e-12, "{r} vs {want}");
        }
    }

    /// Roots closer than the data can separate are covered by pieces that say so, and no
    /// piece claims a single root there.
    fn covered_not_lost(roots: &[f64]) {
        let (b, bound) = from_roots(roots, 1.0);
        let p = isolate(&b, bound);
        assert!(!p.overflow);
        for r in roots {
            let near = p
                .as_slice()
                .iter()
                .any(|q| q.kind != Kind::One && q.lo - 1e-4 <= *r && *r <= q.hi + 1e-4);
            assert!(near, "root {r} not covered: {:?}", p.as_slice());
        }
        for q in p.as_slice() {
            assert!(q.kind != Kind::One, "{q:?}");
        }
    }

    #[test]
    fn close_pair_is_covered() {
        covered_not_lost(&[0.3, 0.30001]);
    }

    #[test]
    fn double_root_is_covered() {
        covered_not_lost(&[0.25, 0.25]);
    }

    #[test]
    fn below_the_error_bound_is_undecided_and_merged() {
        let (b, _) = from_roots(&[0.0], 1e-20);
        let p = isolate(&b, 1.0);
        assert_eq!(p.len, 1);
        assert_eq!(p.list[0].kind, Kind::Undecided);
        assert_eq!((p.list[0].lo, p.list[0].hi), (-1.0, 1.0));
    }

    #[test]
    fn no_root_no_piece() {
        let (b, bound) = from_roots(&[], 3.0);
        assert_eq!(isolate(&b, bound).len, 0);
    }

    /// The recursion the isolation replaces, kept as the test's oracle: the same pieces, bit
    /// for bit, and the same halvings.
    fn descend(c: &Bern, lo: f64, hi: f64, bound: f64, depth: u32, out: &mut Pieces) {
        let narrow = hi - lo < MIN_WIDTH || depth >= MAX_DEPTH;
        match classify(c, bound, narrow) {
            Err(()) => {}
            Ok(Some(kind)) => {
                let root = if kind == Kind::One {
                    lo + (hi - lo) * refine(c, bound)
                } else {
                    0.5 * (lo + hi)
                };
                out.push(Piece { lo, hi, kind, root });
            }
            Ok(None) => {
                let mid = 0.5 * (lo + hi);
                let (l, r) = split(c);
                out.splits += 1;
                descend(&l, lo, mid, bound, depth + 1, out);
                descend(&r, mid, hi, bound, depth + 1, out);
            }
        }
    }

    #[test]
    fn the_loop_visits_as_the_recursion() {
        let sets: [&[f64]; 5] = [
            &[-0.9, -0.2, 0.3, 0.31, 0.8],
            &[0.3, 0.30001],
            &[0.25, 0.25],
            &[-0.5, -0.5 + 1e-9, 0.1, 0.6, 0.6 + 1e-7, 0.99],
            &[],
        ];
        for roots in sets {
            let (b, bound) = from_roots(roots, 1.0);
            let got = isolate(&b, bound);
            let mut want = isolate_within(&b, bound, 0);
            want.len = 0;
            want.overflow = false;
            want.splits = 0;
            descend(&b, -1.0, 1.0, bound, 0, &mut want);
            assert_eq!(got.splits, want.splits, "{roots:?}: halvings");
            assert_eq!(got.len, want.len, "{roots:?}: pieces");
            for (g, w) in got.as_slice().iter().zip(want.as_slice()) {
                assert_eq!(g.kind, w.kind, "{roots:?}");
                for (a, b) in [(g.lo, w.lo), (g.hi, w.hi), (g.root, w.root)] {
                    assert_eq!(a.to_bits(), b.to_bits(), "{roots:?}: {g:?} vs {w:?}");
                }
            }
        }
    }

    #[test]
    fn the_halving_budget_is_an_overflow() {
        let (b, bound) = from_roots(&[-0.9, -0.2, 0.3, 0.31, 0.8], 1.0);
        let all = isolate(&b, bound);
        assert!(!all.overflow && all.splits > 3, "{}", all.splits);
        let cut = isolate_within(&b, bound, 3);
        assert!(cut.overflow, "3 halvings of {} must overflow", all.splits);
        assert_eq!(cut.splits, 3);
        let exact = isolate_within(&b, bound, all.splits);
        assert!(!exact.overflow, "exactly the halvings needed must suffice");
    }
}
