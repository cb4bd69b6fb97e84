//! `RTRANP35` on one slot, with RTRAN's rule: of every solution of the pose, the one nearest
//! the old machine axes ([`axis_distance`], [`nearer`]), found by the fast path when a
//! certificate proves it nearest and else by computing every solution; every solution
//! (`rtran_all`) and the nearest in one configuration (`rtran_cfg`).

use super::{all_finite, axanz, check_initialised, rad6, record};
use crate::consts::*;
use crate::dk::ArmModel;
use crate::error::TransErr;
use crate::frame::{rot_oat, unwrap_near, Frame};
use crate::ik::{self, Limits};
use crate::kin::coupling::Coupling;
use crate::layout::*;

impl TTRAFO_GLOBAL {
    /// `RTRANP35` on this slot: the TCP `rk` (mm, degrees) to machine axes, written to `mk`
    /// (degrees, external axes copied from `rk`).
    ///
    /// The incoming `mk[0..6]` are the old axes: the IK starts from them, every branch is
    /// chosen nearest to them and every result is unwrapped to within ±180° of them. On
    /// failure `mk` is left exactly as it was. Always sets `TRANS_ERR`; on success also
    /// `IK_ITER` and `EPS_RELI`. Returns the outer iterations used.
    pub fn rtran(&mut self, rk: &REALFELD, mk: &mut REALFELD) -> Result<i16, TransErr> {
        let r = rtran_inner(self, rk, mk);
        record(self, r)
    }

    /// RTRAN's answer for diagnostics and benchmarks, without touching the slot: the machine
    /// axes (degrees, first six), the iterations and the path that gave them.
    pub fn rtran_path(
        &self,
        rk: &REALFELD,
        mk_old: &REALFELD,
    ) -> Result<([f64; 6], i16, RtranPath), TransErr> {
        let rv = Reverse::new(self, rk, mk_old)?;
        let (out, it, path) =
            nearest_solution_path(&rv.arm, &rv.par, &rv.cp, &rv.flange, &rv.g_old, &rv.mk_old)?;
        Ok((core::array::from_fn(|i| out[i] * RAD_TO_DEG), it, path))
    }

    /// Every solution of the TCP `rk`: `out[k]` gets solution k in machine axes (degrees,
    /// unwrapped to the old axes `mk_old[0..6]`, external axes copied from `rk`) and `cfg[k]`
    /// its configuration, nearest first by RTRAN's metric ([`axis_distance`]). Returns how
    /// many solutions there are; at most `min(out.len(), cfg.len())` are written. On failure
    /// nothing is written. Always sets `TRANS_ERR`.
    pub fn rtran_all(
        &mut self,
        rk: &REALFELD,
        mk_old: &REALFELD,
        out: &mut [REALFELD],
        cfg: &mut [ik::Config],
    ) -> Result<usize, TransErr> {
        self.rtran_all_free(rk, mk_old, out, cfg, &mut [])
    }

    /// [`Self::rtran_all`], and `free[k]` the machine axes that are free at solution k: a
    /// solution on a singular set is the nearest member of a continuum (docs/kinematics.md,
    /// "The singular sets"), and bit i of `free[k]` is set when axis i + 1 moves along it
    /// (0 for an isolated solution). Entries beyond `free.len()` are not written.
    pub fn rtran_all_free(
        &mut self,
        rk: &REALFELD,
        mk_old: &REALFELD,
        out: &mut [REALFELD],
        cfg: &mut [ik::Config],
        free: &mut [u8],
    ) -> Result<usize, TransErr> {
        let g = &*self;
        let r = (|| {
            let rv = Reverse::new(g, rk, mk_old)?;
            let (v, n) = rv.all()?;
            let mut tmp = *mk_old;
            for s in &v[..n] {
                rv.write(g, &s.0, rk, &mut tmp)?;
            }
            for (k, (o, c)) in out.iter_mut().zip(cfg.iter_mut()).take(n).enumerate() {
                *o = *mk_old;
                rv.write(g, &v[k].0, rk, o)?;
                *c = v[k].1;
            }
            for (f, s) in free.iter_mut().zip(&v[..n]) {
                *f = s.3;
            }
            Ok(n)
        })();
        record(self, r)
    }

    /// RTRAN restricted to one configuration, as an ABB programmer gives confdata: the
    /// solution whose three flags equal `want`'s (and whose branch index does, when
    /// `with_index`), nearest the old axes `mk` among those, written to `mk`. Code 15 when the
    /// pose has solutions but none in that configuration. Always sets `TRANS_ERR`.
    pub fn rtran_cfg(
        &mut self,
        rk: &REALFELD,
        mk: &mut REALFELD,
        want: ik::Config,
        with_index: bool,
    ) -> Result<(), TransErr> {
        let g = &*self;
        let r = (|| {
            let rv = Reverse::new(g, rk, mk)?;
            let (v, n) = rv.all()?;
            let hit = v[..n]
                .iter()
                .find(|(_, c, _, _)| c.same_flags(&want) && (!with_index || c.index == want.index))
                .ok_or(TransErr::ConfigNotFound)?;
            rv.write(g, &hit.0, rk, mk)
        })();
        record(self, r)
    }
}

/// What every reverse entry point derives from the slot and the pose.
struct Reverse {
    arm: ArmModel,
    par: Limits,
    cp: Coupling,
    /// The flange in the robot-foot frame.
    flange: Frame,
    /// Old DH joint variables (rad).
    g_old: [f64; 6],
    /// Old machine axes (rad).
    mk_old: [f64; 6],
    /// `AXANZ`.
    n: usize,
}

impl Reverse {
    fn new(g: &TTRAFO_GLOBAL, rk: &REALFELD, mk_old: &REALFELD) -> Result<Reverse, TransErr> {
        check_initialised(g)?;
        let n = axanz(g);
        if !all_finite(&rk[..n]) || !all_finite(&mk_old[..AX_EXT]) {
            return Err(TransErr::NonFinite);
        }
        crate::domain::check_rtran(g, rk, mk_old)?;
        let cp = Coupling::of(g);
        let mk_old = rad6(mk_old);
        let g_old = cp.couple(&mk_old);
        let tcp = Frame {
            r: rot_oat(
                rk[RK_O] * DEG_TO_RAD,
                rk[RK_A] * DEG_TO_RAD,
                rk[RK_T] * DEG_TO_RAD,
            ),
            p: [rk[RK_X], rk[RK_Y], rk[RK_Z]],
        };
        let flange = Frame::from_homo(&g.I_RKSYS)
            .mul(&tcp)
            .mul(&Frame::from_homo(&g.IG_MATRIX));
        Ok(Reverse {
            arm: ArmModel::of(g.ARM.l()),
            par: g.limits(),
            cp,
            flange,
            g_old,
            mk_old,
            n,
        })
    }

    /// Writes machine axes `out` (rad) and the external axes of `rk` to `mk`, or code 14
    /// with `mk` untouched when the result, unwrapped to old values at the domain's edge,
    /// leaves the domain.
    fn write(
        &self,
        g: &TTRAFO_GLOBAL,
        out: &[f64; 6],
        rk: &REALFELD,
        mk: &mut REALFELD,
    ) -> Result<(), TransErr> {
        let deg: [f64; AX_EXT] = core::array::from_fn(|i| out[i] * RAD_TO_DEG);
        crate::domain::check_result(g, &deg)?;
        mk[..AX_EXT].copy_from_slice(&deg);
        mk[AX_EXT..self.n].copy_from_slice(&rk[AX_EXT..self.n]);
        Ok(())
    }

    /// Every solution in machine axes (rad, unwrapped to the old ones; a continuum's nearest
    /// member), with its label, distance and free machine axes, nearest first; `len` of them
    /// are valid.
    fn all(&self) -> Result<(Sorted, usize), TransErr> {
        let all = ik::solve_all(&self.arm, &self.par, &self.flange, &self.g_old, self.cp.pm)?;
        let mut v = [(
            [0.0; 6],
            ik::Config::from_byte(0),
            (f64::INFINITY, f64::INFINITY),
            0u8,
        ); ik::MAX_SOLUTIONS];
        let n = all.len();
        let sigma = ik::continuum::axis1_sign(&self.flange).unwrap_or(0.0);
        for (slot, s) in v.iter_mut().zip(all.as_slice()) {
            let out = member(&self.cp, s, &self.g_old, &self.mk_old, sigma);
            let mask = super::continuum::free_axes(&self.cp, s.free, sigma);
            *slot = (out, s.config, axis_distance(&out, &self.mk_old), mask);
        }
        // Insertion sort by the RTRAN metric (at most 16).
        for i in 1..n {
            let mut j = i;
            while j > 0 && nearer(v[j].2, v[j - 1].2) {
                v.swap(j, j - 1);
                j -= 1;
            }
        }
        Ok((v, n))
    }
}

/// Solutions in machine axes (rad) with label, distance and free machine axes, see
/// [`Reverse::all`].
type Sorted = [([f64; 6], ik::Config, (f64, f64), u8); ik::MAX_SOLUTIONS];

fn rtran_inner(g: &mut TTRAFO_GLOBAL, rk: &REALFELD, mk: &mut REALFELD) -> Result<i16, TransErr> {
    let rv = Reverse::new(g, rk, mk)?;
    let g3_norm_old = crate::frame::normalise(rv.g_old[2]);
    let v34 = g.VAR.v34();
    // As the skeleton: the tolerance of the side the old elbow is on.
    let eps_reli = if g3_norm_old > 0.0 && g3_norm_old < core::f64::consts::PI {
        v34.EPS_AUSGESTRECKT
    } else {
        v34.EPS_EINGEKLAFFT
    };
    let (out, iterations) =
        nearest_solution(&rv.arm, &rv.par, &rv.cp, &rv.flange, &rv.g_old, &rv.mk_old)?;
    rv.write(g, &out, rk, mk)?;
    let v = g.VAR.v34_mut();
    v.IK_ITER = iterations;
    v.EPS_RELI = eps_reli;
    Ok(iterations)
}

/// The bound on the iterations RTRANP35 reports (and stores in `IK_ITER`) for an iteration
/// bound `max_iter` per Newton start: the fast path makes at most two starts; a fallback to
/// every solution polishes at most [`ik::MAX_CANDIDATES`] more, and at most
/// [`ik::continuum::MAX_SHARED_STARTS`] where the tool axis meets axis 1 (on the axis-1 set
/// at most 4 starts, fewer).
pub const fn rtran_iteration_bound(max_iter: i16) -> i32 {
    (2 + ik::MAX_CANDIDATES as i32 + ik::continuum::MAX_SHARED_STARTS as i32) * max_iter as i32
}

/// Two machine-axis distances (L∞, rad) within this are a tie, broken by the Euclidean
/// norm: 1e-9° in radians.
pub const NEAREST_TIE_RAD: f64 = 1e-9 * DEG_TO_RAD;

/// The distance RTRAN minimises between machine axes `mk` and the old ones (rad): the
/// largest axis change (L∞, the axis that takes longest), then the Euclidean norm.
pub fn axis_distance(mk: &[f64; 6], mk_old: &[f64; 6]) -> (f64, f64) {
    let (mut inf, mut two) = (0.0f64, 0.0f64);
    for i in 0..6 {
        let d = libm::fabs(mk[i] - mk_old[i]);
        inf = inf.max(d);
        two += d * d;
    }
    (inf, libm::sqrt(two))
}

/// `a` is nearer than `b` by [`axis_distance`]: smaller L∞, ties within [`NEAREST_TIE_RAD`]
/// broken by the smaller Euclidean norm.
pub fn nearer(a: (f64, f64), b: (f64, f64)) -> bool {
    if libm::fabs(a.0 - b.0) <= NEAREST_TIE_RAD {
        a.1 < b.1
    } else {
        a.0 < b.0
    }
}

/// The machine axes (rad) of solution `s`, unwrapped to the old values; for a member of a
/// continuum, the member nearest the old values (`continuum::nearest_member`, σ =
/// `sigma` on the axis-1 set).
fn member(
    cp: &Coupling,
    s: &ik::Solution,
    g_old: &[f64; 6],
    mk_old: &[f64; 6],
    sigma: f64,
) -> [f64; 6] {
    let out = to_machine(cp, &s.theta, g_old, mk_old);
    if s.free == 0 {
        return out;
    }
    super::continuum::nearest_member(cp, &out, mk_old, s.free, sigma)
}

/// The machine axes (rad) of DH joint variables `theta` unwrapped to the old values.
fn to_machine(cp: &Coupling, theta: &[f64; 6], g_old: &[f64; 6], mk_old: &[f64; 6]) -> [f64; 6] {
    let th: [f64; 6] = core::array::from_fn(|i| unwrap_near(theta[i], g_old[i]));
    cp.decouple(&th, mk_old)
}

/// RTRAN's rule: the solution nearest the old machine axes (rad), and the IK work spent.
///
/// The fast path (Newton from the old axes) is kept when `ik::certify::prove_unique`
/// proves that no other solution lies as near; otherwise every solution is computed
/// ([`ik::solve_all`]) and the nearest taken. The iterations returned are the fast path's
/// outer iterations plus, after a fallback, the Newton evaluations of every polished root.
fn nearest_solution(
    arm: &ArmModel,
    par: &Limits,
    cp: &Coupling,
    flange: &Frame,
    g_old: &[f64; 6],
    mk_old: &[f64; 6],
) -> Result<([f64; 6], i16), TransErr> {
    nearest_solution_path(arm, par, cp, flange, g_old, mk_old).map(|(o, i, _)| (o, i))
}

/// Which way RTRAN found its answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RtranPath {
    /// Newton from the old axes, proven nearest by the Kantorovich bound.
    Fast,
    /// Newton from the old axes, proven nearest by a local chart of H(θ5).
    LocalRoot,
    /// Every solution computed, the nearest taken.
    Fallback,
}

/// [`nearest_solution`], also saying which path answered.
fn nearest_solution_path(
    arm: &ArmModel,
    par: &Limits,
    cp: &Coupling,
    flange: &Frame,
    g_old: &[f64; 6],
    mk_old: &[f64; 6],
) -> Result<([f64; 6], i16, RtranPath), TransErr> {
    // On the axis-1 set, and for a fast-path answer with θ5 = 0, the solution is one member
    // of a continuum: every solution is computed and each continuum's nearest member taken.
    let sigma = ik::continuum::axis1_sign(flange);
    let fast = match sigma {
        Some(_) => Err(TransErr::NotConverged),
        None => ik::solve_turn_limited(arm, par, flange, g_old, true),
    };
    let mut iterations = 0i16;
    if let Ok(sol) = &fast {
        iterations = sol.iterations;
    }
    let on_wrist_set = matches!(&fast, Ok(s) if libm::fabs(s.sc5.0) <= par.eps_wrist);
    if let (Ok(sol), false) = (&fast, on_wrist_set) {
        let out = to_machine(cp, &sol.theta, g_old, mk_old);
        let (d, _) = axis_distance(&out, mk_old);
        // Any solution at most as near lies within d of the old axes on every machine axis,
        // so within d + |out_i − old_i| of this one on axis i; the coupling maps that to
        // these DH half-widths.
        let w: [f64; 6] = core::array::from_fn(|i| d + libm::fabs(out[i] - mk_old[i]));
        let h = [
            w[0],
            w[1],
            w[2] + libm::fabs(cp.f4) * w[1],
            w[3],
            w[4] + libm::fabs(cp.f1) * w[3],
            w[5] + libm::fabs(cp.f2) * w[3] + libm::fabs(cp.f3) * w[4],
        ];
        match ik::certify::prove_unique(arm, par, flange, g_old, sol, &h) {
            ik::certify::Proof::Kantorovich => return Ok((out, iterations, RtranPath::Fast)),
            ik::certify::Proof::LocalRoot => return Ok((out, iterations, RtranPath::LocalRoot)),
            ik::certify::Proof::None => {}
        }
    }
    let all = match (ik::solve_all(arm, par, flange, g_old, cp.pm), fast) {
        (Ok(all), _) => all,
        (Err(TransErr::ShoulderSingular), _) => return Err(TransErr::ShoulderSingular),
        // A safeguard that no test has reached: the fast path's solution is a true one.
        (Err(_), Ok(sol)) => {
            let out = to_machine(cp, &sol.theta, g_old, mk_old);
            return Ok((out, iterations, RtranPath::Fallback));
        }
        (Err(e), Err(_)) => return Err(e),
    };
    let mut best: Option<([f64; 6], (f64, f64))> = None;
    for s in all.as_slice() {
        let out = member(cp, s, g_old, mk_old, sigma.unwrap_or(0.0));
        let d = axis_distance(&out, mk_old);
        if best.map_or(true, |(_, bd)| nearer(d, bd)) {
            best = Some((out, d));
        }
    }
    let spent = all.evaluations.min(i16::MAX as u32) as i16;
    match best {
        Some((out, _)) => Ok((out, iterations.saturating_add(spent), RtranPath::Fallback)),
        None => Err(TransErr::NotConverged),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::ext_tran;

    fn slot() -> TTRAFO_GLOBAL {
        let mut g = TTRAFO_GLOBAL::zeroed();
        g.trafo_init35(&ext_tran(6)).unwrap();
        g
    }

    fn field(v: [f64; 6]) -> REALFELD {
        let mut f = [0.0; 20];
        f[..6].copy_from_slice(&v);
        f
    }

    const MK: [f64; 6] = [10.0, 20.0, -30.0, 40.0, 50.0, 60.0];

    #[test]
    fn the_nearest_rule_is_l_infinity_then_the_euclidean_norm() {
        let old = [0.0; 6];
        assert_eq!(
            axis_distance(&[0.3, -0.4, 0.0, 0.0, 0.0, 0.0], &old),
            (0.4, 0.5)
        );
        assert!(nearer((0.1, 9.0), (0.2, 0.2)), "smaller L∞ wins");
        // Within NEAREST_TIE_RAD the Euclidean norm decides.
        assert!(nearer((0.2 + 0.5 * NEAREST_TIE_RAD, 0.3), (0.2, 0.4)));
        assert!(!nearer((0.2, 0.4), (0.2 + 0.5 * NEAREST_TIE_RAD, 0.3)));
        assert!(!nearer((0.2 + 2.0 * NEAREST_TIE_RAD, 0.1), (0.2, 0.4)));
        assert_eq!(rtran_iteration_bound(30), (2 + 48 + 8) * 30);
    }

    #[test]
    fn rtran_inverts_vtran_and_records_its_work() {
        let mut g = slot();
        let mut rk = [0.0; 20];
        g.vtran(&field(MK), &mut rk).unwrap();
        let mut mk = field(MK.map(|x| x + 2.0));
        let it = g.rtran(&rk, &mut mk).unwrap();
        for i in 0..6 {
            assert!((mk[i] - MK[i]).abs() < 1e-9, "axis {}: {}", i + 1, mk[i]);
        }
        let v = g.VAR.v34();
        assert_eq!((g.TRANS_ERR, v.IK_ITER), (0, it));
        assert!(it >= 1 && i32::from(it) <= rtran_iteration_bound(v.MAX_ITER));
        // Without touching the slot, rtran_path gives the same axes.
        let (deg, it2, _) = g.rtran_path(&rk, &field(MK.map(|x| x + 2.0))).unwrap();
        assert_eq!((&deg[..], it2), (&mk[..6], it));
    }

    #[test]
    fn every_solution_nearest_first_and_the_configured_one() {
        let mut g = slot();
        let mut rk = [0.0; 20];
        g.vtran(&field(MK), &mut rk).unwrap();
        let old = field(MK.map(|x| x + 1.0));
        let mut out = [[0.0; 20]; ik::MAX_SOLUTIONS];
        let mut cfg = [ik::Config::from_byte(0); ik::MAX_SOLUTIONS];
        let n = g.rtran_all(&rk, &old, &mut out, &mut cfg).unwrap();
        assert!(n >= 2, "{n} solutions");
        let rad = |v: &REALFELD| rad6(v);
        for k in 1..n {
            let (a, b) = (
                axis_distance(&rad(&out[k - 1]), &rad(&old)),
                axis_distance(&rad(&out[k]), &rad(&old)),
            );
            assert!(!nearer(b, a), "rank {k} nearer than rank {}", k - 1);
        }
        let mut nearest = old;
        g.rtran(&rk, &mut nearest).unwrap();
        for i in 0..6 {
            // The fast path's Newton and the polished root agree to the IK tolerance.
            assert!(
                (nearest[i] - out[0][i]).abs() < 1e-9,
                "rank 0 is RTRAN's answer"
            );
        }
        // The nearest of another configuration is that configuration's first entry.
        let other = (1..n).find(|&k| !cfg[k].same_flags(&cfg[0])).unwrap();
        let mut mk = old;
        g.rtran_cfg(&rk, &mut mk, cfg[other], false).unwrap();
        let first = (0..n).find(|&k| cfg[k].same_flags(&cfg[other])).unwrap();
        assert_eq!(&mk[..6], &out[first][..6]);
        // A pose out of reach: code 2, the outputs untouched.
        let mut far = rk;
        far[0] = 5000.0;
        let keep = out;
        assert_eq!(
            g.rtran_all(&far, &old, &mut out, &mut cfg),
            Err(TransErr::OutOfReach)
        );
        assert_eq!((out, g.TRANS_ERR), (keep, 2));
        let mut mk = old;
        assert_eq!(g.rtran(&far, &mut mk), Err(TransErr::OutOfReach));
        assert_eq!(mk, old);
    }

    #[test]
    fn a_configuration_without_solution_is_code_15() {
        let mut g = slot();
        let mut rk = [0.0; 20];
        g.vtran(&field(MK), &mut rk).unwrap();
        let old = field(MK);
        let mut out = [[0.0; 20]; ik::MAX_SOLUTIONS];
        let mut cfg = [ik::Config::from_byte(0); ik::MAX_SOLUTIONS];
        let n = g.rtran_all(&rk, &old, &mut out, &mut cfg).unwrap();
        // A branch index no solution of this pose has.
        let mut want = cfg[0];
        want.index = (0..=31u8)
            .find(|i| cfg[..n].iter().all(|c| c.index != *i))
            .unwrap();
        let mut mk = old;
        assert_eq!(
            g.rtran_cfg(&rk, &mut mk, want, true),
            Err(TransErr::ConfigNotFound)
        );
        assert_eq!((mk, g.TRANS_ERR), (old, 15));
    }
}
