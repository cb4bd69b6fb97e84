//! Finding the wrist patches of a CP move (`sing_ori_tol_deg`): where its path passes θ5 = 0
//! closer than the tolerance, the rotation that makes it pass exactly, and how far along the
//! path the bend reaches. The bend itself is the core's [`rho3_t35::sing`].
//!
//! 1. The programmed path's joint path on a uniform grid; every local minimum of |θ5| below
//!    twice the tolerance is a candidate.
//! 2. Its r0 by golden section on |θ5(r)| (to 1e-13 in r).
//! 3. The rotation δ in the TCP frame from the programmed orientation at r0 to the
//!    orientation on the set (θ5 set to 0, θ4 + θ6 kept), refined by re-solving the bent
//!    pose, since holding the position moves the arm and with it the set: until the bent
//!    pose's own θ5 is below [`EXACT_RAD`].
//! 4. Accepted when |δ| ≤ the tolerance: the orientation then stays within it. The bend's
//!    half-width w reaches, on the nearer side, to where the unbent path's tilt |θ5| is the
//!    larger of [`PATCH_REACH`] × |δ| and [`PATCH_EDGE_RAD`] (10°), and never past the
//!    move's ends (which stay exact). Over the patch the tilt axis turns by a few degrees
//!    instead of half a turn; outside it the unbent path's own turn is slow.

use rho3_t35::cp::{pose_rk, AxisState, CpMove};
use rho3_t35::frame::{mat_mul, mat_tmul, normalise, Frame};
use rho3_t35::geom::norm;
use rho3_t35::sing::{
    rot_exp, rot_log, singular_orientation, theta5, WristPatch, MAX_WRIST_PATCHES,
};
use rho3_t35::{REALFELD, TTRAFO_GLOBAL};

/// Nodes of the search grid.
pub const SEARCH_NODES: usize = 400;
/// The bend reaches at least to where the unbent tilt is this multiple of |δ|
/// (dimensionless)...
pub const PATCH_REACH: f64 = 6.0;
/// ... and at least to where it is this far from the set (rad; 10°): beyond it the unbent
/// path's own turn of axis 4 is slow (its rate falls with the square of the tilt). The bend
/// never exceeds |δ| however wide it reaches.
pub const PATCH_EDGE_RAD: f64 = 10.0 * core::f64::consts::PI / 180.0;
/// The bent pose counts as on the set when its |θ5| is below this (rad).
pub const EXACT_RAD: f64 = 1e-12;
/// A path whose closest |θ5| is below this (rad) crosses the set exactly already.
pub const CROSSES_RAD: f64 = 1e-10;
/// Golden-section steps for r0 (each one transformation): 0.618⁸⁰ ≈ 2e-17 of the bracket.
pub const GOLDEN_STEPS: usize = 80;
/// Refinements of δ.
pub const DELTA_STEPS: usize = 6;

/// The joint path's state at `r` from `from` (the grid's own step), if it solves.
fn solve(g: &mut TTRAFO_GLOBAL, mv: &CpMove, r: f64, from: &AxisState) -> Option<AxisState> {
    super::grid::node(g, mv, r, from).ok()
}

fn tilt(g: &TTRAFO_GLOBAL, mk: &REALFELD) -> f64 {
    normalise(theta5(g, mk)).abs()
}

/// RTRANP35 of frame `t` from `seed`.
fn rtran(g: &mut TTRAFO_GLOBAL, t: &Frame, seed: &AxisState) -> Option<REALFELD> {
    let rk6 = pose_rk(t, &seed.oat, g.VAR.v34().EPS_CA).ok()?;
    let mut rk: REALFELD = [0.0; 20];
    rk[..6].copy_from_slice(&rk6);
    rk[6..].copy_from_slice(&seed.mk[6..]);
    let mut mk = seed.mk;
    g.rtran(&rk, &mut mk).ok()?;
    Some(mk)
}

/// The wrist patches of `mv` (which has none yet) from `start`, for a tolerance of `tol_deg`;
/// at most [`MAX_WRIST_PATCHES`], in order of r.
pub fn find(g: &TTRAFO_GLOBAL, mv: &CpMove, start: &AxisState, tol_deg: f64) -> Vec<WristPatch> {
    let mut g = *g;
    let tol = tol_deg.to_radians();
    let m = SEARCH_NODES;
    let mut s = vec![0.0];
    let mut st = vec![*start];
    for j in 1..=m {
        let r = j as f64 / m as f64;
        match solve(&mut g, mv, r, &st[j - 1]) {
            Some(x) => {
                s.push(r);
                st.push(x);
            }
            None => break,
        }
    }
    let th: Vec<f64> = st.iter().map(|x| tilt(&g, &x.mk)).collect();
    let mut out: Vec<WristPatch> = Vec::new();
    for j in 1..s.len().saturating_sub(1) {
        if !(th[j] <= th[j - 1] && th[j] <= th[j + 1] && th[j] < 2.0 * tol) {
            continue;
        }
        if out.len() == MAX_WRIST_PATCHES {
            break;
        }
        // r0: golden section on |θ5| over the two neighbouring intervals.
        let seed = st[j - 1];
        let mut f = |r: f64| solve(&mut g, mv, r, &seed).map_or(f64::INFINITY, |x| tilt(&g, &x.mk));
        let (mut a, mut b) = (s[j - 1], s[j + 1]);
        let k = 0.5 * (5f64.sqrt() - 1.0);
        let (mut c, mut d) = (b - k * (b - a), a + k * (b - a));
        let (mut fc, mut fd) = (f(c), f(d));
        for _ in 0..GOLDEN_STEPS {
            if fc < fd {
                b = d;
                d = c;
                fd = fc;
                c = b - k * (b - a);
                fc = f(c);
            } else {
                a = c;
                c = d;
                fc = fd;
                d = a + k * (b - a);
                fd = f(d);
            }
        }
        let r0 = 0.5 * (a + b);
        let Some(q0) = solve(&mut g, mv, r0, &seed) else {
            continue;
        };
        if tilt(&g, &q0.mk) < CROSSES_RAD {
            continue;
        }
        let Some(delta) = bend(&mut g, mv, r0, &q0) else {
            continue;
        };
        let ang = norm(&delta);
        if ang > tol || ang <= 0.0 {
            continue;
        }
        // The reach on each side: where the unbent tilt grows to PATCH_REACH·|δ|.
        let want = (PATCH_REACH * ang).max(PATCH_EDGE_RAD);
        let left = (0..j).rev().find(|&i| th[i] >= want).map_or(0.0, |i| s[i]);
        let right = (j + 1..s.len())
            .find(|&i| th[i] >= want)
            .map_or(1.0, |i| s[i]);
        let w = (r0 - left).min(right - r0).min(r0).min(1.0 - r0);
        if w.is_nan() || w <= 1e-9 {
            continue;
        }
        if let Some(p) = out.last() {
            if r0 - w < p.r0 + p.half_width {
                continue;
            }
        }
        out.push(WristPatch {
            r0,
            half_width: w,
            delta,
        });
    }
    out
}

/// δ (TCP frame, rad) that puts the pose at `r0` on the wrist set with its position kept.
fn bend(g: &mut TTRAFO_GLOBAL, mv: &CpMove, r0: f64, q0: &AxisState) -> Option<[f64; 3]> {
    let t = mv.programmed(r0);
    let mut q = *q0;
    let mut delta = rot_log(&mat_tmul(&t.r, &singular_orientation(g, &q.mk)?));
    for _ in 0..DELTA_STEPS {
        let bent = Frame {
            r: mat_mul(&t.r, &rot_exp(&delta)),
            p: t.p,
        };
        let mk = rtran(g, &bent, &q)?;
        if tilt(g, &mk) < EXACT_RAD {
            break;
        }
        q.mk = mk;
        delta = rot_log(&mat_tmul(&t.r, &singular_orientation(g, &q.mk)?));
    }
    Some(delta)
}
