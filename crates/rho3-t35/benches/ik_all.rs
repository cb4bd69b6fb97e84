//! Per-call medians of VTRANP35, RTRANP35 (CP-like old values, and old values anywhere, which
//! makes it fall back to every solution) and `ik::solve_all`, measured side by side in one
//! run, with their ratios to VTRANP35 (issue 9's targets: the fast path's median ≤ 6×, the
//! fallback's and solve_all's ≤ 40× the VTRAN median).
//!
//! `cargo bench -p rho3-t35 --bench ik_all`. Each call is timed alone with `Instant`, less the
//! median cost of timing an empty call; the four kinds are interleaved pose by pose so that a
//! change of the shared machine's load hits all of them alike.

use std::hint::black_box;
use std::time::Instant;

use rho3_t35::dk::{Arm, ArmModel};
use rho3_t35::fixtures::WORKING_RANGES_DEG;
use rho3_t35::frame::{rot_oat, Frame};
use rho3_t35::ik::solve_all;
use rho3_t35::{Limits, RtranPath, REALFELD, T35, TTRAN};

#[path = "../tests/common/lcg.rs"]
mod lcg;
use lcg::Lcg;

const N: usize = 20_000;
const ROUNDS: usize = 3;
const L: [f64; 7] = [0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0];

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

fn p99(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[(v.len() * 99) / 100]
}

fn main() {
    let mut t = T35::default();
    t.trafo_init35(&TTRAN::t35(L, [0.0; 4], 1, 6), 1).unwrap();
    let arm = ArmModel::new(&Arm::from_array([
        L[0], L[1], L[2], L[3], L[4], L[5], L[6], 0.0,
    ]));
    let par = Limits::default();
    let mut rng = Lcg(2026);
    let mut set = Vec::with_capacity(N);
    while set.len() < N {
        let mut mk: REALFELD = [0.0; 20];
        for (i, (a, b)) in WORKING_RANGES_DEG.iter().enumerate() {
            mk[i] = rng.range(*a, *b);
        }
        let mut rk: REALFELD = [0.0; 20];
        t.vtranp35(&mk, &mut rk, 1).unwrap();
        let mut near = mk;
        let mut far = mk;
        for i in 0..6 {
            near[i] += rng.range(-0.573, 0.573);
            far[i] = rng.range(-180.0, 180.0);
        }
        let flange = Frame {
            r: rot_oat(rk[3].to_radians(), rk[4].to_radians(), rk[5].to_radians()),
            p: [rk[0], rk[1], rk[2]],
        };
        set.push((mk, rk, near, far, flange));
    }
    let empty = {
        let mut v: Vec<f64> = (0..N)
            .map(|_| {
                let s = Instant::now();
                black_box(0);
                s.elapsed().as_nanos() as f64
            })
            .collect();
        median(&mut v)
    };
    let (mut vt, mut rt, mut fb, mut sa) = (vec![], vec![], vec![], vec![]);
    let mut fallback_share = 0usize;
    for _ in 0..ROUNDS {
        for (mk, rk, near, far, flange) in &set {
            let mut out = *rk;
            let s = Instant::now();
            t.vtranp35(black_box(mk), &mut out, 1).unwrap();
            vt.push(s.elapsed().as_nanos() as f64 - empty);
            let mut out = *near;
            let s = Instant::now();
            t.rtranp35(black_box(rk), &mut out, 1).unwrap();
            rt.push(s.elapsed().as_nanos() as f64 - empty);
            let mut out = *far;
            let s = Instant::now();
            t.rtranp35(black_box(rk), &mut out, 1).unwrap();
            fb.push(s.elapsed().as_nanos() as f64 - empty);
            let s = Instant::now();
            black_box(solve_all(&arm, &par, black_box(flange), &[0.0; 6], 1.0).unwrap());
            sa.push(s.elapsed().as_nanos() as f64 - empty);
        }
    }
    for (_, rk, near, _, _) in &set {
        let (_, _, path) = t.slot(1).unwrap().rtran_path(rk, near).unwrap();
        fallback_share += usize::from(path == RtranPath::Fallback);
    }
    let mv = median(&mut vt);
    println!(
        "ik_all bench: {N} poses (piap120, working ranges), {ROUNDS} interleaved rounds, \
         timer overhead {empty:.0} ns subtracted"
    );
    for (name, v) in [
        ("VTRANP35", &mut vt),
        ("RTRANP35, old values within ±0.573°", &mut rt),
        ("RTRANP35, old values anywhere (fallback)", &mut fb),
        ("ik::solve_all", &mut sa),
    ] {
        let (m, p) = (median(v), p99(v));
        println!(
            "  {name:42} median {m:8.0} ns  p99 {p:8.0} ns  median/VTRAN {:6.2}  p99/VTRAN {:6.2}",
            m / mv,
            p / mv
        );
    }
    println!(
        "  CP-like set: {fallback_share} of {N} calls ({:.2} %) fell back to every solution",
        100.0 * fallback_share as f64 / N as f64
    );
}
