//! `VTRANP35`, `RTRANP35` and `TRAFO_INIT35` over one kinematics slot: degrees, the axis
//! coupling with `PM_1`, base and tool frames, old values, unwrapping and `TRANS_ERR`.

use crate::consts::*;
use crate::dk::{dk, Arm};
use crate::error::{TransErr, TRANS_OK};
use crate::frame::{oat_from_rot, rot_oat, unwrap_near, Frame};
use crate::ik::{self, IkParams};
use crate::layout::*;

/// Sign, coupling factors and zero offsets of the slot, for the coupling in both directions.
#[derive(Clone, Copy, Debug)]
struct Coupling {
    pm: f64,
    f1: f64,
    f2: f64,
    f3: f64,
    f4: f64,
    /// Zero offsets z1..z6 (rad), `ZERO_OFS` of case 34.
    z: [f64; 6],
}

impl Coupling {
    fn of(g: &TTRAFO_GLOBAL) -> Coupling {
        let f = g.KOPPL.f();
        let v = g.VAR.v34();
        Coupling {
            pm: v.PM_1 as f64,
            f1: f.F1,
            f2: f.F2,
            f3: f.F3,
            f4: f.F4,
            z: v.ZERO_OFS,
        }
    }

    /// Measuring-system values MK1..6 (rad) to DH joint variables G1..G6 (rad): the zero
    /// offsets are added to MK first (`MK_i + z_i` in place of `MK_i`), then the coupling.
    fn couple(&self, mk: &[f64; 6]) -> [f64; 6] {
        let pm = self.pm;
        let m: [f64; 6] = core::array::from_fn(|i| mk[i] + self.z[i]);
        [
            pm * m[0],
            pm * m[1],
            pm * (m[2] + self.f4 * m[1]),
            pm * m[3],
            pm * (m[4] + self.f1 * m[3]),
            pm * (m[5] + self.f2 * m[3] + self.f3 * m[4]),
        ]
    }

    /// The skeleton's `ENTKOPPLUNG`: G1..G6 (rad, unwrapped) to MK1..6 (rad), with the
    /// coupled MK3, MK5, MK6 brought near their old values, then the zero offsets removed.
    ///
    /// Deviation: MK6 is formed after MK5 has been unwrapped. The skeleton forms it before,
    /// which moves G6 by F3·360° whenever MK5 wraps.
    fn decouple(&self, g: &[f64; 6], mk_old: &[f64; 6]) -> [f64; 6] {
        let (pm, z) = (self.pm, &self.z);
        let mk1 = pm * g[0];
        let mk2 = pm * g[1];
        let mk3 = unwrap_near(pm * g[2] - self.f4 * mk2, mk_old[2] + z[2]);
        let mk4 = pm * g[3];
        let mk5 = unwrap_near(pm * g[4] - self.f1 * mk4, mk_old[4] + z[4]);
        let mk6 = unwrap_near(pm * g[5] - self.f2 * mk4 - self.f3 * mk5, mk_old[5] + z[5]);
        [
            mk1 - z[0],
            mk2 - z[1],
            mk3 - z[2],
            mk4 - z[3],
            mk5 - z[4],
            mk6 - z[5],
        ]
    }
}

/// The number of axes the slot moves (`AXANZ`, 6..20).
fn axanz(g: &TTRAFO_GLOBAL) -> usize {
    g.AXANZ.clamp(AXANZ_MIN, AXANZ_MAX) as usize
}

/// `Err` unless the slot was initialised by [`trafo_init35`].
fn check_initialised(g: &TTRAFO_GLOBAL) -> Result<(), TransErr> {
    if g.RTYP == RTYP_T35 {
        Ok(())
    } else {
        Err(TransErr::NotInitialised)
    }
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Degrees to radians of the first six values.
fn rad6(v: &REALFELD) -> [f64; 6] {
    core::array::from_fn(|i| v[i] * DEG_TO_RAD)
}

/// The IK parameters stored in case 34 of the slot.
pub fn ik_params(g: &TTRAFO_GLOBAL) -> IkParams {
    let v = g.VAR.v34();
    IkParams {
        tol_pos: v.TOL_POS,
        eps_wrist: v.EPS_WRIST,
        eps_axis1: v.EPS_AXIS1,
        eps_axis2: v.EPS_AXIS2,
        eps_stretched: v.EPS_AUSGESTRECKT,
        eps_folded: v.EPS_EINGEKLAFFT,
        max_iter: v.MAX_ITER,
    }
}

/// Records the outcome in the slot's `TRANS_ERR`.
fn record<T>(g: &mut TTRAFO_GLOBAL, r: Result<T, TransErr>) -> Result<T, TransErr> {
    g.TRANS_ERR = match &r {
        Ok(_) => TRANS_OK,
        Err(e) => e.code(),
    };
    r
}

/// `VTRANP35` on one slot: machine axes `mk` (degrees) to the TCP in the RKS, written to
/// `rk` (X, Y, Z in mm, O, A, T in degrees, external axes copied).
///
/// The incoming `rk[3..6]` are the old O, A, T. On failure `rk` is left exactly as it was.
/// Always sets `g.TRANS_ERR`. Does not count `TRF_CNT`; [`T35::vtranp35`] does.
pub fn vtran(g: &mut TTRAFO_GLOBAL, mk: &REALFELD, rk: &mut REALFELD) -> Result<(), TransErr> {
    let r = vtran_inner(g, mk, rk);
    record(g, r)
}

fn vtran_inner(g: &mut TTRAFO_GLOBAL, mk: &REALFELD, rk: &mut REALFELD) -> Result<(), TransErr> {
    check_initialised(g)?;
    let n = axanz(g);
    if !all_finite(&mk[..n]) || !all_finite(&rk[RK_O..=RK_T]) {
        return Err(TransErr::NonFinite);
    }
    crate::domain::check_vtran(g, mk, rk)?;
    let th = Coupling::of(g).couple(&rad6(mk));
    let arm = Arm::new(g.ARM.l());
    let (flange, sc) = dk(&arm, &th);
    let tcp = Frame::from_homo(&g.RKSYS)
        .mul(&flange)
        .mul(&Frame::from_homo(&g.G_MATRIX));
    let old = [
        rk[RK_O] * DEG_TO_RAD,
        rk[RK_A] * DEG_TO_RAD,
        rk[RK_T] * DEG_TO_RAD,
    ];
    let oat =
        oat_from_rot(&tcp.r, old, g.VAR.v34().EPS_CA).ok_or(TransErr::DegenerateOrientation)?;
    let oat_deg = oat.oat.map(|x| x * RAD_TO_DEG);
    crate::domain::check_oat_result(&oat_deg)?;
    let e = g.SINCOS_EXPORT.sc_mut();
    (e.SIN1, e.SIN2, e.SIN3) = (sc.s1, sc.s2, sc.s23);
    (e.COS1, e.COS2, e.COS3) = (sc.c1, sc.c2, sc.c23);
    (e.WIN1, e.WIN2, e.WIN3) = (th[0], th[1], th[1] + th[2]);
    rk[RK_X] = tcp.p[0];
    rk[RK_Y] = tcp.p[1];
    rk[RK_Z] = tcp.p[2];
    rk[RK_O..=RK_T].copy_from_slice(&oat_deg);
    rk[AX_EXT..n].copy_from_slice(&mk[AX_EXT..n]);
    Ok(())
}

/// `RTRANP35` on one slot: the TCP `rk` (mm, degrees) to machine axes, written to `mk`
/// (degrees, external axes copied from `rk`).
///
/// The incoming `mk[0..6]` are the old axes: the IK starts from them, every branch is
/// chosen nearest to them and every result is unwrapped to within ±180° of them. On failure
/// `mk` is left exactly as it was. Always sets `g.TRANS_ERR`; on success also `IK_ITER` and
/// `EPS_RELI`. Returns the outer iterations used.
pub fn rtran(g: &mut TTRAFO_GLOBAL, rk: &REALFELD, mk: &mut REALFELD) -> Result<i16, TransErr> {
    let r = rtran_inner(g, rk, mk);
    record(g, r)
}

/// What every reverse entry point derives from the slot and the pose.
struct Reverse {
    arm: Arm,
    par: IkParams,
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
            arm: Arm::new(g.ARM.l()),
            par: ik_params(g),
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

    /// Every solution in machine axes (rad, unwrapped to the old ones), with its label and
    /// distance, nearest first; `len` of them are valid.
    fn all(&self) -> Result<(Sorted, usize), TransErr> {
        let all = ik::solve_all(&self.arm, &self.par, &self.flange, &self.g_old, self.cp.pm)?;
        let mut v = [(
            [0.0; 6],
            ik::Config::from_byte(0),
            (f64::INFINITY, f64::INFINITY),
        ); ik::MAX_SOLUTIONS];
        let n = all.len();
        for (slot, s) in v.iter_mut().zip(all.as_slice()) {
            let out = to_machine(&self.cp, &s.theta, &self.g_old, &self.mk_old);
            *slot = (out, s.config, axis_distance(&out, &self.mk_old));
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

/// Solutions in machine axes (rad) with label and distance, see [`Reverse::all`].
type Sorted = [([f64; 6], ik::Config, (f64, f64)); ik::MAX_SOLUTIONS];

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

/// RTRAN's answer for diagnostics and benchmarks, without touching the slot: the machine
/// axes (degrees, first six), the iterations and the path that gave them.
pub fn rtran_path(
    g: &TTRAFO_GLOBAL,
    rk: &REALFELD,
    mk_old: &REALFELD,
) -> Result<([f64; 6], i16, RtranPath), TransErr> {
    let rv = Reverse::new(g, rk, mk_old)?;
    let (out, it, path) =
        nearest_solution_path(&rv.arm, &rv.par, &rv.cp, &rv.flange, &rv.g_old, &rv.mk_old)?;
    Ok((core::array::from_fn(|i| out[i] * RAD_TO_DEG), it, path))
}

/// Every solution of the TCP `rk`: `out[k]` gets solution k in machine axes (degrees,
/// unwrapped to the old axes `mk_old[0..6]`, external axes copied from `rk`) and `cfg[k]`
/// its configuration, nearest first by RTRAN's metric ([`axis_distance`]). Returns how many
/// solutions there are; at most `min(out.len(), cfg.len())` are written. On failure nothing
/// is written. Always sets `g.TRANS_ERR`.
pub fn rtran_all(
    g: &mut TTRAFO_GLOBAL,
    rk: &REALFELD,
    mk_old: &REALFELD,
    out: &mut [REALFELD],
    cfg: &mut [ik::Config],
) -> Result<usize, TransErr> {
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
        Ok(n)
    })();
    record(g, r)
}

/// RTRAN restricted to one configuration, as an ABB programmer gives confdata: the solution
/// whose three flags equal `want`'s (and whose branch index does, when `with_index`),
/// nearest the old axes `mk` among those, written to `mk`. Code 15 when the pose has
/// solutions but none in that configuration. Always sets `g.TRANS_ERR`.
pub fn rtran_cfg(
    g: &mut TTRAFO_GLOBAL,
    rk: &REALFELD,
    mk: &mut REALFELD,
    want: ik::Config,
    with_index: bool,
) -> Result<(), TransErr> {
    let r = (|| {
        let rv = Reverse::new(g, rk, mk)?;
        let (v, n) = rv.all()?;
        let hit = v[..n]
            .iter()
            .find(|(_, c, _)| c.same_flags(&want) && (!with_index || c.index == want.index))
            .ok_or(TransErr::ConfigNotFound)?;
        rv.write(g, &hit.0, rk, mk)
    })();
    record(g, r)
}

/// The bound on the iterations RTRANP35 reports (and stores in `IK_ITER`) for an iteration
/// bound `max_iter` per Newton start: the fast path makes at most two starts; a fallback to
/// every solution polishes at most [`ik::all::MAX_CANDIDATES`] more.
pub const fn rtran_iteration_bound(max_iter: i16) -> i32 {
    (2 + ik::all::MAX_CANDIDATES as i32) * max_iter as i32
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

/// The machine axes (rad) of DH joint variables `theta` unwrapped to the old values.
fn to_machine(cp: &Coupling, theta: &[f64; 6], g_old: &[f64; 6], mk_old: &[f64; 6]) -> [f64; 6] {
    let th: [f64; 6] = core::array::from_fn(|i| unwrap_near(theta[i], g_old[i]));
    cp.decouple(&th, mk_old)
}

/// RTRAN's rule: the solution nearest the old machine axes (rad), and the IK work spent.
///
/// The fast path (Newton from the old axes) is kept when [`ik::certify::prove_unique`]
/// proves that no other solution lies as near; otherwise every solution is computed
/// ([`ik::solve_all`]) and the nearest taken. The iterations returned are the fast path's
/// outer iterations plus, after a fallback, the Newton evaluations of every polished root.
fn nearest_solution(
    arm: &Arm,
    par: &IkParams,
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
    arm: &Arm,
    par: &IkParams,
    cp: &Coupling,
    flange: &Frame,
    g_old: &[f64; 6],
    mk_old: &[f64; 6],
) -> Result<([f64; 6], i16, RtranPath), TransErr> {
    let fast = ik::solve_turn_limited(arm, par, flange, g_old, true);
    let mut iterations = 0i16;
    if let Ok(sol) = &fast {
        iterations = sol.iterations;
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
        let out = to_machine(cp, &s.theta, g_old, mk_old);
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

/// `TRAFO_INIT35`: validates `tran` and fills `g` from it (matrices, case 34, default
/// tolerances). On error `g` is left untouched.
///
/// Rules: `RTYP` = 35; `PM_1` (`RESERV1_BYTE`) ±1; `AXANZ` (`RESERV2_BYTE`) 6..20; L1..L7
/// finite and ≥ 0 with L2 > 0 and L4² + L5² > 0; L8 = 0; F1..F4 finite, F5..F8 = 0;
/// `RK_OFFSET` and `FLANSCH_KORR` finite (code 10); then the domain of [`crate::domain`]
/// (code 14).
pub fn trafo_init35(tran: &TTRAN, g: &mut TTRAFO_GLOBAL) -> Result<(), TransErr> {
    validate_tran(tran)?;
    crate::domain::check_tran(tran)?;
    let mut s = TTRAFO_GLOBAL::zeroed();
    s.GK_ERLAUBT = tran.GK_ERLAUBT;
    s.AXANZ = tran.RESERV2_BYTE as i16;
    s.ARM = tran.ACHS_LANG;
    s.KOPPL = tran.KOPPL_FAKTOR;
    let off = &tran.RK_OFFSET;
    let oat = [
        off[RK_O] * DEG_TO_RAD,
        off[RK_A] * DEG_TO_RAD,
        off[RK_T] * DEG_TO_RAD,
    ];
    (s.X0, s.Y0, s.Z0) = (off[RK_X], off[RK_Y], off[RK_Z]);
    (s.O10, s.O20, s.O30) = (oat[0], oat[1], oat[2]);
    let sc = s.SICO.sc_mut();
    (sc.SIN1, sc.SIN2, sc.SIN3) = (libm::sin(oat[0]), libm::sin(oat[1]), libm::sin(oat[2]));
    (sc.COS1, sc.COS2, sc.COS3) = (libm::cos(oat[0]), libm::cos(oat[1]), libm::cos(oat[2]));
    (sc.WIN1, sc.WIN2, sc.WIN3) = (oat[0], oat[1], oat[2]);
    let base = Frame::from_xyz_oat([off[RK_X], off[RK_Y], off[RK_Z]], oat);
    s.RKSYS = base.to_homo();
    s.I_RKSYS = base.inverse().to_homo();
    s.RKSYS_VEC = *off;
    s.RKS_SA = libm::sin(oat[1]);
    s.RKS_CA = libm::cos(oat[1]);
    let t = &tran.FLANSCH_KORR;
    let tool = Frame::from_xyz_oat(
        [t[RK_X], t[RK_Y], t[RK_Z]],
        [
            t[RK_O] * DEG_TO_RAD,
            t[RK_A] * DEG_TO_RAD,
            t[RK_T] * DEG_TO_RAD,
        ],
    );
    s.G_MATRIX = tool.to_homo();
    s.IG_MATRIX = tool.inverse().to_homo();
    let arm = Arm::new(tran.ACHS_LANG.l());
    let v = s.VAR.v34_mut();
    v.L56 = arm.l56;
    v.L2Q = arm.l2 * arm.l2;
    v.L3Q = arm.l56 * arm.l56;
    v.L2_MAL_2 = 2.0 * arm.l2;
    v.PM_1 = tran.RESERV1_BYTE;
    v.EPS_LHW = DEFAULT_EPS_LHW;
    v.EPS_RELI = DEFAULT_EPS_AUSGESTRECKT;
    v.EPS_EINGEKLAFFT = DEFAULT_EPS_EINGEKLAFFT;
    v.EPS_AUSGESTRECKT = DEFAULT_EPS_AUSGESTRECKT;
    v.TOL_POS = DEFAULT_TOL_POS;
    v.EPS_WRIST = DEFAULT_EPS_WRIST;
    v.EPS_AXIS1 = DEFAULT_EPS_AXIS1;
    v.EPS_AXIS2 = DEFAULT_EPS_AXIS2;
    v.EPS_CA = DEFAULT_EPS_CA;
    v.GAMMA = arm.gamma;
    v.R_WRIST = arm.r_wrist();
    v.MAX_ITER = DEFAULT_MAX_ITER;
    v.IK_ITER = 0;
    s.RTYP = RTYP_T35;
    *g = s;
    Ok(())
}

fn validate_tran(t: &TTRAN) -> Result<(), TransErr> {
    let bad = Err(TransErr::InvalidMachineData);
    if t.RTYP != RTYP_T35 || (t.RESERV1_BYTE != 1 && t.RESERV1_BYTE != -1) {
        return bad;
    }
    if !(AXANZ_MIN..=AXANZ_MAX).contains(&(t.RESERV2_BYTE as i16)) {
        return bad;
    }
    let l = t.ACHS_LANG.vec();
    if !all_finite(l) || l[..7].iter().any(|&x| x < 0.0) || l[7] != 0.0 {
        return bad;
    }
    let al = t.ACHS_LANG.l();
    if al.L2 <= 0.0 || al.L4 * al.L4 + al.L5 * al.L5 <= 0.0 {
        return bad;
    }
    let f = t.KOPPL_FAKTOR.vec();
    if !all_finite(f) || f[4..].iter().any(|&x| x != 0.0) {
        return bad;
    }
    if !all_finite(&t.RK_OFFSET) || !all_finite(&t.FLANSCH_KORR) {
        return bad;
    }
    Ok(())
}

/// Tolerances and bound of the IK that machine data may set (`[limits]`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// `TOL_POS` (mm).
    pub tol_pos: f64,
    /// `EPS_WRIST` (dimensionless).
    pub eps_wrist: f64,
    /// `EPS_AXIS1` (mm).
    pub eps_axis1: f64,
    /// `EPS_AXIS2` (mm).
    pub eps_axis2: f64,
    /// `EPS_AUSGESTRECKT` (dimensionless).
    pub eps_stretched: f64,
    /// `EPS_EINGEKLAFFT` (dimensionless).
    pub eps_folded: f64,
    /// `EPS_CA` (dimensionless).
    pub eps_ca: f64,
    /// `MAX_ITER` (outer iterations), 1..=[`MAX_ITER_LIMIT`].
    pub max_iter: i16,
}

impl From<&Limits> for IkParams {
    fn from(l: &Limits) -> IkParams {
        IkParams {
            tol_pos: l.tol_pos,
            eps_wrist: l.eps_wrist,
            eps_axis1: l.eps_axis1,
            eps_axis2: l.eps_axis2,
            eps_stretched: l.eps_stretched,
            eps_folded: l.eps_folded,
            max_iter: l.max_iter,
        }
    }
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            tol_pos: DEFAULT_TOL_POS,
            eps_wrist: DEFAULT_EPS_WRIST,
            eps_axis1: DEFAULT_EPS_AXIS1,
            eps_axis2: DEFAULT_EPS_AXIS2,
            eps_stretched: DEFAULT_EPS_AUSGESTRECKT,
            eps_folded: DEFAULT_EPS_EINGEKLAFFT,
            eps_ca: DEFAULT_EPS_CA,
            max_iter: DEFAULT_MAX_ITER,
        }
    }
}

/// Writes `lim` into case 34 of an initialised slot. Every tolerance must be finite and > 0
/// and `max_iter` in 1..=[`MAX_ITER_LIMIT`]; otherwise code 10 and the slot is untouched.
pub fn set_limits(g: &mut TTRAFO_GLOBAL, lim: &Limits) -> Result<(), TransErr> {
    check_initialised(g)?;
    let tols = [
        lim.tol_pos,
        lim.eps_wrist,
        lim.eps_axis1,
        lim.eps_axis2,
        lim.eps_stretched,
        lim.eps_folded,
        lim.eps_ca,
    ];
    if tols.iter().any(|x| !(x.is_finite() && *x > 0.0))
        || !(1..=MAX_ITER_LIMIT).contains(&lim.max_iter)
    {
        return Err(TransErr::InvalidMachineData);
    }
    let v = g.VAR.v34_mut();
    v.TOL_POS = lim.tol_pos;
    v.EPS_WRIST = lim.eps_wrist;
    v.EPS_AXIS1 = lim.eps_axis1;
    v.EPS_AXIS2 = lim.eps_axis2;
    v.EPS_AUSGESTRECKT = lim.eps_stretched;
    v.EPS_EINGEKLAFFT = lim.eps_folded;
    v.EPS_CA = lim.eps_ca;
    v.MAX_ITER = lim.max_iter;
    Ok(())
}

/// Writes the axis zero offsets `z_deg` (degrees, `[zero] offset_deg`) into case 34 of an
/// initialised slot, as `ZERO_OFS` in radians. Every offset must be finite and within
/// ±[`MAX_ZERO_OFFSET_DEG`]; otherwise code 10 and the slot is untouched.
pub fn set_zero_offsets(g: &mut TTRAFO_GLOBAL, z_deg: &[f64; 6]) -> Result<(), TransErr> {
    check_initialised(g)?;
    if z_deg
        .iter()
        .any(|z| !(z.is_finite() && z.abs() <= MAX_ZERO_OFFSET_DEG))
    {
        return Err(TransErr::InvalidMachineData);
    }
    g.VAR.v34_mut().ZERO_OFS = core::array::from_fn(|i| z_deg[i] * DEG_TO_RAD);
    Ok(())
}

/// The seed's 16-bit call counter step: `TRF_CNT := TRF_CNT + 1`, wrapping from 32767 to
/// −32768 as the unchecked Pascal increment does.
pub const fn trf_cnt_next(c: i16) -> i16 {
    c.wrapping_add(1)
}

/// The index into `FTRAFO_GLOBAL` of a Pascal KIN (1..10).
pub fn kin_index(kin: i8) -> Result<usize, TransErr> {
    if kin >= 1 && kin as usize <= MAX_KIN {
        Ok(kin as usize - 1)
    } else {
        Err(TransErr::KinOutOfRange)
    }
}

/// The whole module state as the Pascal unit has it: `TRAFO_GLOBAL`, `TRANS_ERR`, `TRF_CNT`.
///
/// The safe Rust API is reentrant: each `T35` value is independent.
#[derive(Clone, Debug)]
#[allow(non_snake_case)]
pub struct T35 {
    /// The ten kinematics slots, KIN 1..10 at index 0..9.
    pub TRAFO_GLOBAL: FTRAFO_GLOBAL,
    /// The global `TRANS_ERR` of the last call.
    pub TRANS_ERR: i16,
    /// The VTRAN call counter.
    pub TRF_CNT: i16,
}

impl Default for T35 {
    fn default() -> Self {
        T35 {
            TRAFO_GLOBAL: [TTRAFO_GLOBAL::zeroed(); MAX_KIN],
            TRANS_ERR: TRANS_OK,
            TRF_CNT: 0,
        }
    }
}

impl T35 {
    fn finish<T>(&mut self, r: Result<T, TransErr>) -> Result<T, TransErr> {
        self.TRANS_ERR = match &r {
            Ok(_) => TRANS_OK,
            Err(e) => e.code(),
        };
        r
    }

    /// `VTRANP35(MK, RK, KIN)`; counts `TRF_CNT` on every call, as the seed's first statement.
    pub fn vtranp35(&mut self, mk: &REALFELD, rk: &mut REALFELD, kin: i8) -> Result<(), TransErr> {
        self.TRF_CNT = trf_cnt_next(self.TRF_CNT);
        let r = kin_index(kin).and_then(|k| vtran(&mut self.TRAFO_GLOBAL[k], mk, rk));
        self.finish(r)
    }

    /// `RTRANP35(RK, MK, KIN)`; returns the outer iterations used.
    pub fn rtranp35(&mut self, rk: &REALFELD, mk: &mut REALFELD, kin: i8) -> Result<i16, TransErr> {
        let r = kin_index(kin).and_then(|k| rtran(&mut self.TRAFO_GLOBAL[k], rk, mk));
        self.finish(r)
    }

    /// Every solution of `rk` ([`rtran_all`]).
    pub fn rtranp35_all(
        &mut self,
        rk: &REALFELD,
        mk_old: &REALFELD,
        out: &mut [REALFELD],
        cfg: &mut [ik::Config],
        kin: i8,
    ) -> Result<usize, TransErr> {
        let r =
            kin_index(kin).and_then(|k| rtran_all(&mut self.TRAFO_GLOBAL[k], rk, mk_old, out, cfg));
        self.finish(r)
    }

    /// RTRAN in one configuration ([`rtran_cfg`]).
    pub fn rtranp35_cfg(
        &mut self,
        rk: &REALFELD,
        mk: &mut REALFELD,
        want: ik::Config,
        with_index: bool,
        kin: i8,
    ) -> Result<(), TransErr> {
        let r = kin_index(kin)
            .and_then(|k| rtran_cfg(&mut self.TRAFO_GLOBAL[k], rk, mk, want, with_index));
        self.finish(r)
    }

    /// `TRAFO_INIT35(TRAN, KIN)`.
    pub fn trafo_init35(&mut self, tran: &TTRAN, kin: i8) -> Result<(), TransErr> {
        let r = kin_index(kin).and_then(|k| trafo_init35(tran, &mut self.TRAFO_GLOBAL[k]));
        self.finish(r)
    }
}
