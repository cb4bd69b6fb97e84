//! RTRAN's rule on a continuum: the member nearest the old machine axes.
//!
//! A solution flagged free by the IK ([`ik::continuum`]) stands for a line or a plane of
//! solutions. In DH joint variables the free directions are `e1 − σ·e6` (axis 1, σ = z6·z0)
//! and `e4 − e6` (θ5 = 0); the coupling maps them to machine-axis directions (its linear
//! part, [`machine_dir`]), so the machine axes are affine in the free parameters. The
//! member nearest by L∞ then L2 is found exactly by [`ik::minimax::nearest_affine`], on
//! every 2π-shift of the unwrapped axes 5 and 6 in −1..=1 ([`SHIFTS`]) that can be nearer.
//!
//! Every member is a true solution: on the θ5 = 0 set the flange does not depend on the
//! split of θ4 + θ6 (its orientation error is at most 2·`EPS_WRIST` rad, as for the held θ4
//! of the Newton iteration); on the axis-1 set the member at t reaches `Rz(t)·T·Rz(−σt)`,
//! which moves the flange by at most twice its distance from axis 1 and turns it by at most
//! twice the tilt of z6, so its position error is at most `TOL_POS + 2·SET_AXIS1_MM`.
//!
//! Bosch's skeleton keeps the old value of the free axis (θ4 at θ5 = 0) and puts the whole
//! remaining angle into the other one. The product's rule differs: where the other axes
//! dominate the distance, both are equally near by L∞ and the smaller Euclidean norm
//! splits the change between the pair; where the free pair dominates, its L∞-optimal split
//! is taken, which can be far from keeping the old value.

use core::f64::consts::PI;

use super::NEAREST_TIE_RAD;
use crate::ik::continuum::{CONT_AXIS1, CONT_WRIST};
use crate::ik::minimax::{nearest_affine, MAX_FREE};
use crate::kin::coupling::Coupling;

/// The 2π-shifts of machine axes 5 and 6 tried: −1..=1 turns each. The unwrapped member is
/// within half a turn on every axis, so the optimum is at most half a turn; a further turn
/// of axis 5 or 6 would need a free parameter beyond a turn, moving axis 1 or 4 farther.
pub const SHIFTS: i32 = 1;

/// The machine-axis change (rad) of a DH change `d` (rad): the linear part of
/// [`Coupling::decouple`].
pub(crate) fn machine_dir(cp: &Coupling, d: &[f64; 6]) -> [f64; 6] {
    let pm = cp.pm;
    let m2 = pm * d[1];
    let m4 = pm * d[3];
    let m5 = pm * d[4] - cp.f1 * m4;
    [
        pm * d[0],
        m2,
        pm * d[2] - cp.f4 * m2,
        m4,
        m5,
        pm * d[5] - cp.f2 * m4 - cp.f3 * m5,
    ]
}

/// The machine axes that move along a continuum with the free bits `free` (σ = `sigma`): bit
/// i for axis i + 1 (so 33 for axes 1 and 6, 40 for axes 4 and 6, 56 when a coupling F1 moves
/// axis 5 with axis 4); 0 for an isolated solution.
pub(crate) fn free_axes(cp: &Coupling, free: u8, sigma: f64) -> u8 {
    let mut mask = 0u8;
    let mut add = |d: [f64; 6]| {
        let m = machine_dir(cp, &d);
        for (i, v) in m.iter().enumerate() {
            if *v != 0.0 {
                mask |= 1 << i;
            }
        }
    };
    if free & CONT_AXIS1 != 0 {
        add([1.0, 0.0, 0.0, 0.0, 0.0, -sigma]);
    }
    if free & CONT_WRIST != 0 {
        add([0.0, 0.0, 0.0, 1.0, 0.0, -1.0]);
    }
    mask
}

/// The nearest member (machine axes, rad) of the continuum through `mk` (machine axes of one
/// member, unwrapped to `mk_old`, rad) with the free bits `free` and σ = `sigma`.
/// `mk` itself when nothing is free.
pub(crate) fn nearest_member(
    cp: &Coupling,
    mk: &[f64; 6],
    mk_old: &[f64; 6],
    free: u8,
    sigma: f64,
) -> [f64; 6] {
    let mut a = [[0.0; 6]; MAX_FREE];
    let mut m = 0;
    if free & CONT_AXIS1 != 0 {
        a[m] = machine_dir(cp, &[1.0, 0.0, 0.0, 0.0, 0.0, -sigma]);
        m += 1;
    }
    if free & CONT_WRIST != 0 {
        a[m] = machine_dir(cp, &[0.0, 0.0, 0.0, 1.0, 0.0, -1.0]);
        m += 1;
    }
    if m == 0 {
        return *mk;
    }
    let b0: [f64; 6] = core::array::from_fn(|i| mk[i] - mk_old[i]);
    let mut best: Option<([f64; 6], (f64, f64))> = None;
    for k5 in -SHIFTS..=SHIFTS {
        for k6 in -SHIFTS..=SHIFTS {
            let mut b = b0;
            b[4] += 2.0 * PI * k5 as f64;
            b[5] += 2.0 * PI * k6 as f64;
            let (x, d) = nearest_affine(&b, &a, m, NEAREST_TIE_RAD);
            if best.map_or(true, |(_, bd)| super::nearer(d, bd)) {
                let out: [f64; 6] = core::array::from_fn(|i| {
                    let mut v = b[i];
                    for j in 0..m {
                        v += a[j][i] * x[j];
                    }
                    mk_old[i] + v
                });
                best = Some((out, d));
            }
        }
    }
    match best {
        Some((out, _)) => out,
        None => *mk,
    }
}
