//! ns per VTRANP35 and RTRANP35 call over a fixed pose set, and the IK iteration histogram.
//!
//! `cargo bench -p rho3-t35`. The pose set: 1024 random joint vectors of the piap120 arm
//! (fixed seed), old values within ±0.01 rad of the truth (a CP interpolation step and more).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use rho3_t35::{REALFELD, T35, TTRAN};

#[path = "../tests/common/lcg.rs"]
mod lcg;
use lcg::Lcg;
use rho3_t35::fixtures::WORKING_RANGES_DEG;

const N: usize = 1024;

fn setup() -> (T35, Vec<REALFELD>, Vec<REALFELD>, Vec<REALFELD>) {
    let mut t = T35::default();
    t.trafo_init35(
        &TTRAN::t35(
            [0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0],
            [0.0; 4],
            1,
            6,
        ),
        1,
    )
    .unwrap();
    let mut rng = Lcg(7);
    let (mut mks, mut rks, mut olds) = (vec![], vec![], vec![]);
    while mks.len() < N {
        let mut mk = [0.0; 20];
        for (i, (a, b)) in WORKING_RANGES_DEG.iter().enumerate() {
            mk[i] = rng.range(*a, *b);
        }
        let mut rk = [0.0; 20];
        t.vtranp35(&mk, &mut rk, 1).unwrap();
        let mut old = mk;
        for v in old.iter_mut().take(6) {
            *v += rng.range(-0.573, 0.573);
        }
        if t.rtranp35(&rk, &mut old.clone(), 1).is_ok() {
            mks.push(mk);
            rks.push(rk);
            olds.push(old);
        }
    }
    (t, mks, rks, olds)
}

fn bench(c: &mut Criterion) {
    let (mut t, mks, rks, olds) = setup();
    let mut hist = [0usize; 32];
    for i in 0..N {
        let mut mk = olds[i];
        hist[t.rtranp35(&rks[i], &mut mk, 1).unwrap() as usize] += 1;
    }
    let last = hist.iter().rposition(|&h| h > 0).unwrap_or(0);
    eprintln!(
        "RTRANP35 outer iterations over {N} poses (index = iterations): {:?}",
        &hist[..=last]
    );

    c.bench_function("VTRANP35", |b| {
        let mut i = 0;
        let mut rk = [0.0; 20];
        b.iter(|| {
            i = (i + 1) % N;
            rk[3..6].copy_from_slice(&rks[i][3..6]);
            t.vtranp35(black_box(&mks[i]), &mut rk, 1).unwrap();
            black_box(&rk);
        })
    });
    c.bench_function("RTRANP35", |b| {
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) % N;
            let mut mk = olds[i];
            t.rtranp35(black_box(&rks[i]), &mut mk, 1).unwrap();
            black_box(&mk);
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
