//! The controller's checks around the transformation: software limit switches (`[joints]`),
//! the choice of a PTP target among every solution and extra turn, and the reach check of a
//! CP move's end pose before it starts.
//!
//! The transformation (`RTRANP35`) does not know joint ranges (spec §2: they are the
//! controller's job); this module is that job. Everything here runs at planning time or once
//! per cycle on six numbers: no allocation in the per-cycle check.

// Axis loops index the axes and their ranges in parallel: indices read clearer.
#![allow(clippy::needless_range_loop)]

use rho3_md::Joints;
use rho3_t35::consts::{DEG_TO_RAD, RAD_TO_DEG};
use rho3_t35::frame::Frame;
use rho3_t35::geom::{norm, rot_angle_between, sub};
use rho3_t35::ik::Config;
use rho3_t35::reach::{exact_singularity, near_singularity, Singularity};
use rho3_t35::{axis_distance, nearer, TransErr, REALFELD, TTRAFO_GLOBAL};

/// Degrees of one extra turn of an axis.
pub const TURN_DEG: f64 = 360.0;
/// Most extra turns either way a PTP target considers per axis (a range of at most
/// ±(2·360 + 180)° is covered).
pub const MAX_EXTRA_TURNS: i32 = 2;
/// Two TCP positions are the same pose within this (mm) when an axis turns a full turn.
pub const SAME_POSE_MM: f64 = 1e-6;
/// Two TCP orientations are the same within this (rad) when an axis turns a full turn.
pub const SAME_POSE_RAD: f64 = 1e-9;
/// Most solutions of one pose the choice looks at (the core's bound, `ik::MAX_SOLUTIONS`).
pub const MAX_SOLUTIONS: usize = rho3_t35::ik::MAX_SOLUTIONS;

/// An axis outside its `[joints]` range.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("software limit switch A{}: {value:.1}° {} {limit:.1}°", .axis + 1, if *.above { ">" } else { "<" })]
pub struct LimitHit {
    /// Axis index, 0 for A1.
    pub axis: usize,
    /// Its value (deg).
    pub value: f64,
    /// The limit it passed (deg).
    pub limit: f64,
    /// `true`: above `max_deg`; `false`: below `min_deg`.
    pub above: bool,
}

/// The first axis of `mk` outside `j`, if any (NaN counts as outside).
pub fn soft_limit(j: &Joints, mk: &[f64]) -> Option<LimitHit> {
    for i in 0..6 {
        let v = mk[i];
        if v > j.max_deg[i] {
            return Some(LimitHit {
                axis: i,
                value: v,
                limit: j.max_deg[i],
                above: true,
            });
        }
        if v < j.min_deg[i] || v.is_nan() {
            return Some(LimitHit {
                axis: i,
                value: v,
                limit: j.min_deg[i],
                above: false,
            });
        }
    }
    None
}

/// How far `mk` is outside `j` at its worst axis (deg; 0 inside), and that axis's hit.
fn excess(j: &Joints, mk: &[f64; 6]) -> (f64, Option<LimitHit>) {
    let mut worst = (0.0, None);
    for i in 0..6 {
        let (e, hit) = if mk[i] > j.max_deg[i] {
            (mk[i] - j.max_deg[i], (j.max_deg[i], true))
        } else if mk[i] < j.min_deg[i] {
            (j.min_deg[i] - mk[i], (j.min_deg[i], false))
        } else {
            continue;
        };
        if e > worst.0 {
            worst = (
                e,
                Some(LimitHit {
                    axis: i,
                    value: mk[i],
                    limit: hit.0,
                    above: hit.1,
                }),
            );
        }
    }
    worst
}

/// A pinned configuration of a PTP target: `cfg = "LABEL"`, or KUKA's `status` and `turn`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pin {
    /// The configuration; `true` when its branch index is pinned too.
    pub cfg: Option<(Config, bool)>,
    /// KUKA Turn: bit i set means axis i + 1 < 0, clear means ≥ 0.
    pub turn: Option<u8>,
}

impl Pin {
    /// Nothing pinned.
    pub fn is_empty(&self) -> bool {
        self.cfg.is_none() && self.turn.is_none()
    }
}

/// KUKA's Turn bits of axes `mk` (deg): bit i set when axis i + 1 is negative.
pub fn kuka_turn(mk: &[f64]) -> u8 {
    (0..6).fold(0u8, |t, i| t | (((mk[i] < 0.0) as u8) << i))
}

/// Why no PTP target was chosen.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TargetError {
    /// The pose has no solution at all.
    #[error("the PTP target pose has no solution: {0}")]
    Pose(TransErr),
    /// None of its solutions has the pinned configuration (and turn).
    #[error("the PTP target pose has no solution in the pinned configuration {0}")]
    NoConfig(String),
    /// Every solution (with every extra turn the ranges allow) has an axis outside
    /// `[joints]`; the nearest miss.
    #[error("no solution of the PTP target pose lies inside [joints]: the nearest has {0}")]
    Outside(LimitHit),
}

/// The machine axes of a PTP to pose `rk` (X..T, mm and deg) from axes `start`: among every
/// solution (`rtran_all`) and every extra turn of an axis that keeps the pose and that its
/// range allows, the one nearest `start` by RTRAN's metric (L∞, then L2) that lies inside
/// `joints` and matches `pin`. Without ranges and pin it is RTRANP35's own answer. The slot is
/// not changed (the work is done on a copy).
pub fn ptp_target(
    g: &TTRAFO_GLOBAL,
    start: &REALFELD,
    rk: &[f64; 6],
    joints: Option<&Joints>,
    pin: &Pin,
) -> Result<REALFELD, TargetError> {
    let mut w = *g;
    let mut rkf: REALFELD = [0.0; 20];
    rkf[..6].copy_from_slice(rk);
    rkf[6..].copy_from_slice(&start[6..]);
    if joints.is_none() && pin.is_empty() {
        let mut to = *start;
        w.rtran(&rkf, &mut to).map_err(TargetError::Pose)?;
        return Ok(to);
    }
    let mut out = [[0.0; 20]; MAX_SOLUTIONS];
    let mut cfg = [Config::from_byte(0); MAX_SOLUTIONS];
    let n = w
        .rtran_all(&rkf, start, &mut out, &mut cfg)
        .map_err(TargetError::Pose)?;
    let safe = turn_safe(&mut w, &out[0]);
    let mut best: Option<(REALFELD, (f64, f64))> = None;
    let mut miss: Option<(f64, LimitHit)> = None;
    let mut any_cfg = false;
    for k in 0..n.min(MAX_SOLUTIONS) {
        if let Some((want, idx)) = pin.cfg {
            if !(cfg[k].same_flags(&want) && (!idx || cfg[k].index == want.index)) {
                continue;
            }
        }
        let mut mk = out[k];
        let mut free = out[k];
        let mut pinned_ok = true;
        let mut ok = true;
        for i in 0..6 {
            let neg = pin.turn.map(|t| t & (1 << i) != 0);
            // The pinned sign alone, then the range too.
            match nearest_turn(out[k][i], start[i], safe[i], None, neg) {
                Some(v) => free[i] = v,
                None => pinned_ok = false,
            }
            let range = joints.map(|j| (j.min_deg[i], j.max_deg[i]));
            match nearest_turn(out[k][i], start[i], safe[i], range, neg) {
                Some(v) => mk[i] = v,
                None => ok = false,
            }
        }
        if !pinned_ok {
            continue;
        }
        any_cfg = true;
        if !ok {
            if let Some(j) = joints {
                let m6: [f64; 6] = core::array::from_fn(|i| free[i]);
                if let (e, Some(hit)) = excess(j, &m6) {
                    if miss.as_ref().map_or(true, |m| e < m.0) {
                        miss = Some((e, hit));
                    }
                }
            }
            continue;
        }
        let d = axis_distance(&rad(&mk), &rad(start));
        if best.as_ref().map_or(true, |b| nearer(d, b.1)) {
            best = Some((mk, d));
        }
    }
    if let Some((mk, _)) = best {
        return Ok(mk);
    }
    if !any_cfg {
        return Err(TargetError::NoConfig(pin_label(pin)));
    }
    match miss {
        Some((_, hit)) => Err(TargetError::Outside(hit)),
        None => Err(TargetError::NoConfig(pin_label(pin))),
    }
}

fn pin_label(pin: &Pin) -> String {
    let mut s = Vec::new();
    if let Some((c, idx)) = pin.cfg {
        if idx {
            s.push(format!("{c} (S={})", c.kuka_status()));
        } else {
            let l = c.to_string();
            let flags = l.rsplit_once(',').map_or(l.as_str(), |x| x.0).to_string();
            s.push(format!("{flags} (S={})", c.kuka_status()));
        }
    }
    if let Some(t) = pin.turn {
        s.push(format!("turn {t:06b}"));
    }
    s.join(", ")
}

fn rad(mk: &REALFELD) -> [f64; 6] {
    core::array::from_fn(|i| mk[i] * DEG_TO_RAD)
}

/// The value `v + k·360` (|k| ≤ [`MAX_EXTRA_TURNS`]; k = 0 only unless `safe`) nearest
/// `start` inside `range` and of sign `neg` when given; `None` when there is none.
fn nearest_turn(
    v: f64,
    start: f64,
    safe: bool,
    range: Option<(f64, f64)>,
    neg: Option<bool>,
) -> Option<f64> {
    let ks = if safe { MAX_EXTRA_TURNS } else { 0 };
    let mut best: Option<f64> = None;
    for k in -ks..=ks {
        let x = v + k as f64 * TURN_DEG;
        if range.is_some_and(|(lo, hi)| !(x >= lo && x <= hi)) {
            continue;
        }
        if neg.is_some_and(|n| (x < 0.0) != n) {
            continue;
        }
        if best.map_or(true, |b| (x - start).abs() < (b - start).abs()) {
            best = Some(x);
        }
    }
    best
}

/// Which axes can turn a full turn without moving the TCP (the coupling can make a turn of
/// one axis move another joint by a fraction of a turn): checked by VTRANP35 at `mk`.
fn turn_safe(g: &mut TTRAFO_GLOBAL, mk: &REALFELD) -> [bool; 6] {
    let Some(base) = tcp(g, mk) else {
        return [false; 6];
    };
    core::array::from_fn(|i| {
        let mut m = *mk;
        m[i] += TURN_DEG;
        tcp(g, &m).is_some_and(|f| {
            norm(&sub(&f.p, &base.p)) <= SAME_POSE_MM
                && rot_angle_between(&f.r, &base.r) <= SAME_POSE_RAD
        })
    })
}

fn tcp(g: &mut TTRAFO_GLOBAL, mk: &REALFELD) -> Option<Frame> {
    let mut rk = [0.0; 20];
    g.vtran(mk, &mut rk).ok()?;
    Some(Frame::from_xyz_oat(
        [rk[0], rk[1], rk[2]],
        [rk[3] * DEG_TO_RAD, rk[4] * DEG_TO_RAD, rk[5] * DEG_TO_RAD],
    ))
}

/// A frame as RK X..T (mm, deg), its O, A, T unwrapped near `old` (deg); `None` when the
/// orientation has no O, A, T (degenerate within the slot's `EPS_CA`): the core's
/// [`rho3_t35::cp::pose_rk`] with the slot's threshold.
pub fn pose_rk(g: &TTRAFO_GLOBAL, f: &Frame, old: &[f64; 3]) -> Option<[f64; 6]> {
    rho3_t35::cp::pose_rk(f, old, g.VAR.v34().EPS_CA).ok()
}

/// Why a CP move's end pose fails the check before the move.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ReachError {
    /// Beyond the arm's reach or inside its inner limit (or the wrist point on axis 2).
    #[error("target out of reach ({0})")]
    OutOfReach(TransErr),
    /// No solution for another reason.
    #[error("target has no solution ({0})")]
    NoSolution(TransErr),
    /// The axes that reach it are outside `[joints]`.
    #[error("target outside the software limits: {0}")]
    Outside(LimitHit),
    /// Exactly on a singular set.
    #[error("target exactly singular: {0}")]
    Singular(Singularity),
}

/// The check a controller makes before a CP move starts: its end pose `end` is reachable
/// from the axes `start` (RTRANP35 seeded with them), those axes are inside `joints`, and
/// they are not exactly singular. The slot is not changed.
pub fn check_end(
    g: &TTRAFO_GLOBAL,
    start: &REALFELD,
    start_oat: &[f64; 3],
    end: &Frame,
    joints: Option<&Joints>,
) -> Result<(), ReachError> {
    let mut w = *g;
    let x = pose_rk(&w, end, start_oat)
        .ok_or(ReachError::NoSolution(TransErr::DegenerateOrientation))?;
    let mut rk: REALFELD = [0.0; 20];
    rk[..6].copy_from_slice(&x);
    rk[6..].copy_from_slice(&start[6..]);
    let mut mk = *start;
    match w.rtran(&rk, &mut mk) {
        Ok(_) => {}
        Err(
            e @ (TransErr::OutOfReach | TransErr::InsideInnerLimit | TransErr::ShoulderSingular),
        ) => return Err(ReachError::OutOfReach(e)),
        Err(e) => return Err(ReachError::NoSolution(e)),
    }
    if let Some(hit) = joints.and_then(|j| soft_limit(j, &mk)) {
        return Err(ReachError::Outside(hit));
    }
    if let Some(s) = exact_singularity(&w, &mk) {
        return Err(ReachError::Singular(s));
    }
    Ok(())
}

/// The cause of an axis-limit stop mid-path, when the axes are near a singular set: e.g.
/// "near the wrist singularity: θ5 1.2° from axes 4 and 6 aligned".
pub fn near_cause(g: &TTRAFO_GLOBAL, mk: &REALFELD) -> Option<String> {
    let (s, x) = near_singularity(g, mk)?;
    Some(match s {
        Singularity::Wrist => format!(
            "near the wrist singularity: θ5 {:.2}° from axes 4 and 6 aligned",
            libm::asin(x.min(1.0)) * RAD_TO_DEG
        ),
        Singularity::Elbow => format!(
            "near the reach boundary: the arm {:.2}° from stretched or folded",
            libm::asin(x.min(1.0)) * RAD_TO_DEG
        ),
        Singularity::Shoulder => {
            format!("near the shoulder singularity: the wrist point {x:.1} mm from axis 1")
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn slot() -> TTRAFO_GLOBAL {
        let mut g = TTRAFO_GLOBAL::zeroed();
        rho3_md::piap120().init_slot(&mut g).unwrap();
        g
    }

    fn mk(v: [f64; 6]) -> REALFELD {
        let mut m = [0.0; 20];
        m[..6].copy_from_slice(&v);
        m
    }

    fn pose_of(g: &mut TTRAFO_GLOBAL, m: &REALFELD) -> [f64; 6] {
        let mut rk = [0.0; 20];
        g.vtran(m, &mut rk).unwrap();
        core::array::from_fn(|i| rk[i])
    }

    /// The configuration of the solution of `rk` nearest `m` (itself, for a solution).
    fn config_of(g: &TTRAFO_GLOBAL, rk: &[f64; 6], m: &REALFELD) -> Config {
        let mut w = *g;
        let mut out = [[0.0; 20]; MAX_SOLUTIONS];
        let mut cfg = [Config::from_byte(0); MAX_SOLUTIONS];
        let mut r = [0.0; 20];
        r[..6].copy_from_slice(rk);
        w.rtran_all(&r, m, &mut out, &mut cfg).unwrap();
        cfg[0]
    }

    const WIDE: Joints = Joints {
        min_deg: [-350.0; 6],
        max_deg: [350.0; 6],
    };

    #[test]
    fn the_switch_names_axis_value_and_limit() {
        let h = soft_limit(&WIDE, &[0.0, 0.0, 0.0, -352.1, 0.0, 0.0]).unwrap();
        assert_eq!(h.to_string(), "software limit switch A4: -352.1° < -350.0°");
        let h = soft_limit(&WIDE, &[0.0, 351.0, 0.0, 0.0, 0.0, 0.0]).unwrap();
        assert_eq!(h.to_string(), "software limit switch A2: 351.0° > 350.0°");
        assert_eq!(
            soft_limit(&WIDE, &[350.0, -350.0, 0.0, 0.0, 0.0, 0.0]),
            None
        );
        assert!(soft_limit(&WIDE, &[f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0]).is_some());
        assert_eq!(kuka_turn(&[-1.0, 2.0, -3.0, 0.0, 5.0, -6.0]), 0b100101);
    }

    #[test]
    fn a_ptp_target_takes_the_extra_turn_the_range_allows() {
        let mut g = slot();
        let goal = mk([10.0, 5.0, -10.0, 20.0, 40.0, -30.0]);
        let rk = pose_of(&mut g, &goal);
        let start = mk([10.0, 5.0, -10.0, -300.0, 40.0, -30.0]);
        // Without ranges: RTRAN's answer, A4 unwrapped near the start to 20 − 360.
        let free = ptp_target(&g, &start, &rk, None, &Pin::default()).unwrap();
        assert!((free[3] + 340.0).abs() < 1e-6, "{:?}", &free[..6]);
        // With A4 ≥ −330° and the goal's configuration pinned, the nearest in range is the
        // extra turn back to 20°. (Unpinned, another configuration is nearer by L∞.)
        let mut j = WIDE;
        j.min_deg[3] = -330.0;
        let own = config_of(&g, &rk, &goal);
        let pinned = Pin {
            cfg: Some((own, true)),
            turn: None,
        };
        let other = ptp_target(&g, &start, &rk, Some(&j), &Pin::default()).unwrap();
        assert_ne!(config_of(&g, &rk, &other), own);
        let t = ptp_target(&g, &start, &rk, Some(&j), &pinned).unwrap();
        assert!((t[3] - 20.0).abs() < 1e-6, "{:?}", &t[..6]);
        for i in [0, 1, 2, 4, 5] {
            assert!(
                (t[i] - goal[i]).abs() < 1e-6,
                "A{}: {} vs {}",
                i + 1,
                t[i],
                goal[i]
            );
        }
        // The same pose either way.
        let a = pose_of(&mut g, &t);
        for i in 0..3 {
            assert!((a[i] - rk[i]).abs() < 1e-6);
        }
        // Turn bits pin the sign: A4 negative forces −340 even though 20 is nearer in range.
        let pin = Pin {
            cfg: Some((own, true)),
            turn: Some(kuka_turn(&[10.0, 5.0, -10.0, -1.0, 40.0, -30.0])),
        };
        let t = ptp_target(&g, &start, &rk, Some(&WIDE), &pin).unwrap();
        assert!((t[3] + 340.0).abs() < 1e-6, "{:?}", &t[..6]);
    }

    #[test]
    fn nothing_inside_names_the_axis_and_a_pin_picks_the_configuration() {
        let mut g = slot();
        let goal = mk([10.0, 5.0, -10.0, 20.0, 40.0, -30.0]);
        let rk = pose_of(&mut g, &goal);
        let start = mk([0.0, 0.0, 0.0, 0.0, 90.0, 0.0]);
        let mut j = WIDE;
        j.max_deg[0] = 5.0;
        j.min_deg[0] = -5.0;
        let e = ptp_target(&g, &start, &rk, Some(&j), &Pin::default()).unwrap_err();
        let TargetError::Outside(hit) = e else {
            panic!("{e:?}")
        };
        assert_eq!(hit.axis, 0, "{e}");
        assert!(
            e.to_string().starts_with(
                "no solution of the PTP target pose lies inside [joints]: the nearest has software limit switch A1: "
            ),
            "{e}"
        );
        // Every other configuration of the pose, pinned, is the one returned.
        let mut out = [[0.0; 20]; MAX_SOLUTIONS];
        let mut cfg = [Config::from_byte(0); MAX_SOLUTIONS];
        let n = g
            .rtran_all(
                &{
                    let mut r = [0.0; 20];
                    r[..6].copy_from_slice(&rk);
                    r
                },
                &start,
                &mut out,
                &mut cfg,
            )
            .unwrap();
        assert!(n >= 2, "{n} solutions");
        for k in 0..n {
            let pin = Pin {
                cfg: Some((cfg[k], true)),
                turn: None,
            };
            let t = ptp_target(&g, &start, &rk, Some(&WIDE), &pin).unwrap();
            let mut w = g;
            let mut o2 = [[0.0; 20]; MAX_SOLUTIONS];
            let mut c2 = [Config::from_byte(0); MAX_SOLUTIONS];
            let mut r = [0.0; 20];
            r[..6].copy_from_slice(&rk);
            let _ = w.rtran_all(&r, &t, &mut o2, &mut c2).unwrap();
            // The nearest solution to the chosen axes is itself, in the pinned configuration.
            assert_eq!(c2[0], cfg[k], "solution {k}");
        }
        // A configuration the pose does not have.
        let none = Pin {
            cfg: Some((
                Config {
                    index: 30,
                    ..cfg[0]
                },
                true,
            )),
            turn: None,
        };
        let e = ptp_target(&g, &start, &rk, None, &none).unwrap_err();
        assert!(matches!(e, TargetError::NoConfig(_)), "{e}");
    }

    #[test]
    fn the_reach_check_names_the_cause() {
        let mut g = slot();
        let start = mk([0.0, 0.0, 0.0, -90.0, 90.0, 0.0]);
        let rk = pose_of(&mut g, &start);
        let f = |p: [f64; 6]| {
            Frame::from_xyz_oat(
                [p[0], p[1], p[2]],
                [p[3] * DEG_TO_RAD, p[4] * DEG_TO_RAD, p[5] * DEG_TO_RAD],
            )
        };
        let oat = [rk[3], rk[4], rk[5]];
        let far = f([4000.0, 0.0, 1000.0, rk[3], rk[4], rk[5]]);
        let e = check_end(&g, &start, &oat, &far, None).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("target out of reach (TRANS_ERR 2: "),
            "{e}"
        );
        let goal = mk([10.0, 5.0, -10.0, 20.0, 40.0, -30.0]);
        let p = pose_of(&mut g, &goal);
        assert_eq!(check_end(&g, &start, &oat, &f(p), None), Ok(()));
        let mut j = WIDE;
        j.max_deg[3] = 15.0;
        let e = check_end(&g, &start, &oat, &f(p), Some(&j)).unwrap_err();
        assert!(
            e.to_string().starts_with(
                "target outside the software limits: software limit switch A4: 20.0° > 15.0°"
            ),
            "{e}"
        );
        // A5 = 0: the wrist is exactly singular.
        let sing = mk([10.0, 5.0, -10.0, 20.0, 0.0, -30.0]);
        let p = pose_of(&mut g, &sing);
        let e = check_end(&g, &sing, &oat, &f(p), None).unwrap_err();
        assert_eq!(
            e.to_string(),
            "target exactly singular: wrist singularity (axes 4 and 6 aligned)"
        );
        let c = near_cause(&g, &mk([10.0, 5.0, -10.0, 20.0, 1.0, -30.0])).unwrap();
        assert_eq!(
            c,
            "near the wrist singularity: θ5 1.00° from axes 4 and 6 aligned"
        );
        assert_eq!(near_cause(&g, &goal), None);
    }
}
