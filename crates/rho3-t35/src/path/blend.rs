//! Approximate positioning: one IPO cycle inside a blend window, where the outgoing move
//! brakes to its programmed end point while the incoming move already accelerates from it
//! (superposition, as KUKA's and ABB's controllers blend).
//!
//! With the corner C (the outgoing move's end pose, the incoming move's start), the outgoing
//! target `T1(r1)` and the incoming target `T2(r2)` of the same cycle, the blended target is
//! - position: `p = p1(r1) + (p2(r2) − c)`;
//! - orientation: `R = R1(r1) · Cᵀ · R2(r2)`: the incoming move's reorientation, relative
//!   to the corner, applied on top of the outgoing one's.
//!
//! At the window's start r2 = 0 (T2 = C), so the target is T1; at its end r1 = 1 (T1 = C),
//! so it is T2: the blend joins both moves with no jump, and because both time laws are C1
//! (C2 for the S-curve) so is their sum. A PTP pair blends the same way in joint space:
//! `q = q1(r1) + (q2(r2) − q_C)`.
//!
//! Work per cycle (no allocation, no loop without a bound): two drive-function evaluations,
//! two 3×3 products, then the plain cycle's rotation-to-O-A-T, one RTRANP35 and the axis
//! checks; for PTP two interpolations and one VTRANP35. The window itself (which cycles,
//! how many) is the motion layer's decision.

// Axis loops index several arrays in parallel (MK, speeds, limits): indices read clearer.
#![allow(clippy::needless_range_loop)]

use super::cp::{solve_pose, CpMove};
use super::cycle::{axes_cycle, failed, finish, tcp, AxisLimits, AxisState, Cycle, Step};
use super::ptp::PtpMove;
use crate::consts::{DEG_TO_RAD, RAD_TO_DEG};
use crate::error::TransErr;
use crate::frame::{mat_mul, mat_tmul, rot_oat, Frame};
use crate::geom::{norm, rot_angle_between, sub};
use crate::layout::{REALFELD, TTRAFO_GLOBAL};

/// The blended target of a CP pair: `out` at `r_out`, `inn` at `r_in`, `corner` the
/// programmed point between them (see the module text).
pub fn cp_blend_target(out: &CpMove, r_out: f64, inn: &CpMove, r_in: f64, corner: &Frame) -> Frame {
    let a = out.target(r_out);
    let b = inn.target(r_in);
    let rel = mat_tmul(&corner.r, &b.r);
    Frame {
        r: mat_mul(&a.r, &rel),
        p: [
            a.p[0] + (b.p[0] - corner.p[0]),
            a.p[1] + (b.p[1] - corner.p[1]),
            a.p[2] + (b.p[2] - corner.p[2]),
        ],
    }
}

/// One cycle of a CP blend: sample `k_out` of the outgoing move and `k_in` of the incoming,
/// from the state of the previous cycle. As [`super::cp::cp_step`]: without a stop the state
/// moves on; on a stop it stays and the reason comes with the record (whose `r` is the
/// outgoing move's).
///
/// Neither move may be [`crate::df_lin::Ori::Joint`] (its axes 4–6 follow their own law,
/// not a pose): the motion layer does not blend those.
#[allow(clippy::too_many_arguments)]
pub fn cp_blend_step(
    g: &mut TTRAFO_GLOBAL,
    out: &CpMove,
    k_out: u32,
    inn: &CpMove,
    k_in: u32,
    corner: &Frame,
    st: &mut AxisState,
    lim: &AxisLimits,
) -> Step {
    let (r_out, r_in) = (out.law.r_sample(k_out), inn.law.r_sample(k_in));
    cp_blend_step_at(g, out, r_out, inn, r_in, corner, st, lim)
}

/// [`cp_blend_step`] at the two moves' path parameters themselves (moves whose samples
/// were planned ahead, `cp_vel = var`).
#[allow(clippy::too_many_arguments)]
pub fn cp_blend_step_at(
    g: &mut TTRAFO_GLOBAL,
    out: &CpMove,
    r_out: f64,
    inn: &CpMove,
    r_in: f64,
    corner: &Frame,
    st: &mut AxisState,
    lim: &AxisLimits,
) -> Step {
    let r = r_out;
    let t = cp_blend_target(out, r, inn, r_in, corner);
    match solve_pose(g, &t, st) {
        Ok((target, mk, iter)) => finish(st, r, target, mk, iter, &out.law, lim),
        Err((target, e)) => failed(st, r, target, e),
    }
}

/// The blended axes of a PTP pair at `r_out`, `r_in`: `q1 + (q2 − q_C)`, `q_C` the outgoing
/// move's goal (the incoming one's start).
pub fn ptp_blend_axes(out: &PtpMove, r_out: f64, inn: &PtpMove, r_in: f64) -> REALFELD {
    let a = out.axes(r_out);
    let b = inn.axes(r_in);
    let mut mk = a;
    for i in 0..6 {
        mk[i] = a[i] + (b[i] - out.to[i]);
    }
    mk
}

/// One cycle of a PTP blend, as [`super::cp::ptp_step`] on the blended axes.
pub fn ptp_blend_step(
    g: &mut TTRAFO_GLOBAL,
    out: &PtpMove,
    k_out: u32,
    inn: &PtpMove,
    k_in: u32,
    st: &mut AxisState,
    lim: &AxisLimits,
) -> Step {
    let r = out.law.r_sample(k_out);
    let mk = ptp_blend_axes(out, r, inn, inn.law.r_sample(k_in));
    axes_cycle(g, st, r, mk, 0, &out.law, lim)
}

/// One cycle of a blend between a PTP and a CP move, in joint space as KUKA blends PTP–LIN
/// and LIN–PTP: the CP move's own axes `q_cp` (RTRANP35 of its target, seeded with the
/// previous cycle's `virt`, the axes the CP move alone would command) superposed on the PTP
/// move's, relative to the corner axes. `ptp_first`: PTP → CP (`k_out` is the PTP's sample,
/// the corner its goal); else CP → PTP (`k_out` is the CP's sample, the corner the PTP's
/// start). The record's target is the TCP of the commanded axes (VTRANP35), its `r` the
/// outgoing move's. `virt` moves on with the CP's axes unless the CP's transformation fails.
#[allow(clippy::too_many_arguments)]
pub fn mixed_blend_step(
    g: &mut TTRAFO_GLOBAL,
    ptp: &PtpMove,
    cp: &CpMove,
    ptp_first: bool,
    k_out: u32,
    k_in: u32,
    virt: &mut AxisState,
    st: &mut AxisState,
    lim: &AxisLimits,
) -> Step {
    let (k_ptp, k_cp) = if ptp_first {
        (k_out, k_in)
    } else {
        (k_in, k_out)
    };
    let (r_ptp, r_cp) = (ptp.law.r_sample(k_ptp), cp.law.r_sample(k_cp));
    mixed_blend_step_at(g, ptp, cp, ptp_first, r_ptp, r_cp, virt, st, lim)
}

/// [`mixed_blend_step`] at the PTP's and the CP move's path parameters themselves (a CP
/// move whose samples were planned ahead, `cp_vel = var`).
#[allow(clippy::too_many_arguments)]
pub fn mixed_blend_step_at(
    g: &mut TTRAFO_GLOBAL,
    ptp: &PtpMove,
    cp: &CpMove,
    ptp_first: bool,
    r_ptp: f64,
    r_cp: f64,
    virt: &mut AxisState,
    st: &mut AxisState,
    lim: &AxisLimits,
) -> Step {
    let r = if ptp_first { r_ptp } else { r_cp };
    let t = cp.target(r_cp);
    let (target, q_cp, iter) = match solve_pose(g, &t, virt) {
        Ok(x) => x,
        Err((target, e)) => return failed(st, r, target, e),
    };
    virt.mk = q_cp;
    virt.oat = [target[3], target[4], target[5]];
    let q_ptp = ptp.axes(r_ptp);
    let corner = if ptp_first { &ptp.to } else { &ptp.from };
    let mut mk = st.mk;
    for i in 0..6 {
        mk[i] = q_ptp[i] + q_cp[i] - corner[i];
    }
    axes_cycle(g, st, r, mk, iter, &ptp.law, lim)
}

/// Deviation of a cycle's axes from a target frame `t`: the TCP of VTRANP35(`mk`) against it,
/// as (mm, deg). The simulation's check of a blended cycle, as
/// [`super::cp::cp_deviation`] is of a plain one.
pub fn frame_deviation(
    g: &mut TTRAFO_GLOBAL,
    t: &Frame,
    c: &Cycle,
) -> Result<(f64, f64), TransErr> {
    let mut oat = [c.target[3], c.target[4], c.target[5]];
    let pos = tcp(g, &c.mk, &mut oat)?;
    let actual = rot_oat(
        oat[0] * DEG_TO_RAD,
        oat[1] * DEG_TO_RAD,
        oat[2] * DEG_TO_RAD,
    );
    Ok((
        norm(&sub(&pos, &t.p)),
        rot_angle_between(&actual, &t.r) * RAD_TO_DEG,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cp::{cp_step, ptp_step};
    use crate::df_lin::Ori;
    use crate::path::testing::{axes, cart, pose, slot, AXES};
    use crate::timelaw::Profile;

    #[test]
    fn a_lin_blend_starts_on_the_outgoing_move_and_ends_on_the_incoming() {
        let mut g = slot();
        let mk1 = axes([10.0, 5.0, -10.0, 20.0, 40.0, -30.0]);
        let (t1, oat1) = pose(&mut g, &mk1);
        let mut c = t1;
        c.p[0] += 200.0;
        let mut e = c;
        e.p[1] += 200.0;
        e.r = mat_mul(&e.r, &crate::geom::rot_axis(&[0.0, 0.0, 1.0], 0.3));
        let plan = |g: &mut TTRAFO_GLOBAL, a: &Frame, b: &Frame| {
            CpMove::plan(
                g,
                &mk1,
                a,
                None,
                b,
                Ori::Var,
                &cart(800.0),
                &AXES,
                Profile::Trapezoid,
                100.0,
                0.012,
            )
            .unwrap()
        };
        let m1 = plan(&mut g, &t1, &c);
        let m2 = plan(&mut g, &c, &e);
        // r2 = 0: the outgoing target; r1 = 1: the incoming one.
        let a = cp_blend_target(&m1, 0.7, &m2, 0.0, &c);
        let b = m1.target(0.7);
        assert!(norm(&sub(&a.p, &b.p)) < 1e-12 && rot_angle_between(&a.r, &b.r) < 1e-12);
        let a = cp_blend_target(&m1, 1.0, &m2, 0.4, &c);
        let b = m2.target(0.4);
        assert!(norm(&sub(&a.p, &b.p)) < 1e-9 && rot_angle_between(&a.r, &b.r) < 1e-12);
        // A window of 10 cycles runs through RTRAN, close to its targets.
        let mut st = AxisState::at_rest(mk1, oat1);
        let n1 = m1.law.cycles;
        for k in 1..=n1 - 10 {
            assert!(cp_step(&mut g, &m1, k, &mut st, &AXES).stop.is_none());
        }
        for j in 1..=10 {
            let s = cp_blend_step(&mut g, &m1, n1 - 10 + j, &m2, j, &c, &mut st, &AXES);
            assert!(s.stop.is_none(), "{:?}", s.stop);
            let t = cp_blend_target(&m1, s.cycle.r, &m2, m2.law.r_sample(j), &c);
            let (mm, deg) = frame_deviation(&mut g, &t, &s.cycle).unwrap();
            assert!(mm < 1e-6 && deg < 1e-6, "{mm} {deg}");
        }
    }

    #[test]
    fn a_ptp_blend_is_the_sum_of_both_moves_relative_to_the_corner() {
        let mut g = slot();
        let a = axes([0.0, 0.0, 0.0, 0.0, 30.0, 0.0]);
        let b = axes([40.0, 10.0, -20.0, 30.0, 60.0, 45.0]);
        let c = axes([80.0, 0.0, 0.0, 60.0, 30.0, 90.0]);
        let m1 = PtpMove::plan(&a, &b, &AXES, 100.0, 100.0, Profile::Trapezoid, 0.012).unwrap();
        let m2 = PtpMove::plan(&b, &c, &AXES, 100.0, 100.0, Profile::Trapezoid, 0.012).unwrap();
        assert_eq!(ptp_blend_axes(&m1, 0.3, &m2, 0.0), m1.axes(0.3));
        let q = ptp_blend_axes(&m1, 1.0, &m2, 0.2);
        for i in 0..6 {
            assert!((q[i] - m2.axes(0.2)[i]).abs() < 1e-12);
        }
        let (_, oat) = pose(&mut g, &a);
        let mut st = AxisState::at_rest(a, oat);
        let n1 = m1.law.cycles;
        for k in 1..=n1 - 5 {
            assert!(ptp_step(&mut g, &m1, k, &mut st, &AXES).stop.is_none());
        }
        for j in 1..=5 {
            let s = ptp_blend_step(&mut g, &m1, n1 - 5 + j, &m2, j, &mut st, &AXES);
            assert!(s.stop.is_none(), "{:?}", s.stop);
        }
    }
}
