//! ns per IPO cycle: a plain CP cycle (DF_LIN + RTRANP35 + axis checks), a blended CP cycle
//! of approximate positioning (two DF_LIN + the superposition + RTRANP35 + axis checks) and
//! one VTRANP35 call, side by side in one run.
//!
//! `cargo bench -p rho3-t35 --bench cycle`. Two LIN moves of the piap120 arm at a right
//! angle with a reorientation; the cycles of the first move and of a 20-cycle blend window
//! into the second are recorded once, and each measurement repeats one recorded cycle from
//! its recorded state (the state copy is in all). The plain cycle is measured twice: over the
//! whole move, and on the window's own cycles without the blend (the same states), which is
//! the like-for-like comparison (RTRAN's work depends on the step between cycles).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use rho3_t35::blend::cp_blend_step;
use rho3_t35::consts::DEG_TO_RAD;
use rho3_t35::cp::{cp_step, AxisLimits, AxisState, CpLimits, CpMove, Dyn};
use rho3_t35::df_lin::Ori;
use rho3_t35::frame::{mat_mul, Frame};
use rho3_t35::geom::rot_axis;
use rho3_t35::timelaw::Profile;
use rho3_t35::{REALFELD, TTRAFO_GLOBAL, TTRAN};

/// Cycles of overlap of the window.
const WINDOW: u32 = 20;

const AXES: AxisLimits = AxisLimits {
    vel: [1e9; 6],
    acc: [1e12; 6],
    jerk: [1e15; 6],
};

fn slot() -> TTRAFO_GLOBAL {
    let mut g = TTRAFO_GLOBAL::zeroed();
    g.trafo_init35(&TTRAN::t35(
        [0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0],
        [0.0; 4],
        1,
        6,
    ))
    .unwrap();
    g
}

fn limits() -> CpLimits {
    let d = |vel: f64, acc: f64| Dyn {
        vel,
        acc,
        dec: acc,
        jerk: 10.0 * acc,
    };
    CpLimits {
        path: d(800.0, 2300.0),
        ori1: d(90.0, 200.0),
        ori2: d(90.0, 200.0),
    }
}

fn bench(c: &mut Criterion) {
    let mut g = slot();
    let mut mk1: REALFELD = [0.0; 20];
    mk1[..6].copy_from_slice(&[10.0, 5.0, -10.0, 20.0, 40.0, -30.0]);
    let mut rk = [0.0; 20];
    g.vtran(&mk1, &mut rk).unwrap();
    let t1 = Frame::from_xyz_oat(
        [rk[0], rk[1], rk[2]],
        [rk[3] * DEG_TO_RAD, rk[4] * DEG_TO_RAD, rk[5] * DEG_TO_RAD],
    );
    let mut corner = t1;
    corner.p[0] += 300.0;
    let mut end = corner;
    end.p[1] += 300.0;
    end.r = mat_mul(&end.r, &rot_axis(&[0.0, 0.0, 1.0], 0.3));
    let plan = |g: &mut TTRAFO_GLOBAL, a: &Frame, b: &Frame| {
        CpMove::plan(
            g,
            &mk1,
            a,
            None,
            b,
            Ori::Var,
            &limits(),
            &AXES,
            Profile::Trapezoid,
            100.0,
            0.012,
        )
        .unwrap()
    };
    let m1 = plan(&mut g, &t1, &corner);
    let m2 = plan(&mut g, &corner, &end);
    let n1 = m1.law.cycles;
    // The states before every cycle: plain ones of move 1, then the window's.
    let mut st = AxisState::at_rest(mk1, [rk[3], rk[4], rk[5]]);
    let mut plain = Vec::new();
    for k in 1..=n1 - WINDOW {
        plain.push((k, st));
        assert!(cp_step(&mut g, &m1, k, &mut st, &AXES).stop.is_none());
    }
    let mut window = Vec::new();
    for j in 1..=WINDOW {
        window.push((j, st));
        let s = cp_blend_step(
            &mut g,
            &m1,
            n1 - WINDOW + j,
            &m2,
            j,
            &corner,
            &mut st,
            &AXES,
        );
        assert!(s.stop.is_none(), "{:?}", s.stop);
    }
    let mks: Vec<REALFELD> = plain.iter().map(|(_, s)| s.mk).collect();
    c.bench_function("CP cycle (plain, whole move)", |b| {
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) % plain.len();
            let (k, mut s) = plain[i];
            black_box(cp_step(&mut g, &m1, black_box(k), &mut s, &AXES));
        })
    });
    // The same window cycles, unblended: the outgoing move alone from the same states.
    c.bench_function("CP cycle (plain, window cycles)", |b| {
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) % window.len();
            let (j, mut s) = window[i];
            black_box(cp_step(
                &mut g,
                &m1,
                n1 - WINDOW + black_box(j),
                &mut s,
                &AXES,
            ));
        })
    });
    c.bench_function("CP cycle (blended)", |b| {
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) % window.len();
            let (j, mut s) = window[i];
            black_box(cp_blend_step(
                &mut g,
                &m1,
                n1 - WINDOW + black_box(j),
                &m2,
                j,
                &corner,
                &mut s,
                &AXES,
            ));
        })
    });
    c.bench_function("VTRANP35", |b| {
        let mut i = 0;
        let mut out = [0.0; 20];
        b.iter(|| {
            i = (i + 1) % mks.len();
            out[3..6].copy_from_slice(&rk[3..6]);
            g.vtran(black_box(&mks[i]), &mut out).unwrap();
            black_box(&out);
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
