//! The singular-set harness of issue 16: poses exactly on each singular set of piap120 and
//! of an eccentric arm with couplings, base, tool and PM_1 = −1, each compared with its
//! neighbour 1e-3 mm away from the same random old values. Prints the table of
//! docs/kinematics.md ("The singular sets"); run with `--nocapture`.
//!
//! Columns: RTRAN fails on the pose while the neighbour solves; RTRAN's result is farther
//! (L∞, machine-axis degrees) from the old values than the neighbour's by more than
//! [`FARTHER_DEG`]; and (last column) the neighbours [`CLOSE_MM`] away fail where the pose
//! on the set solves (they also count in the second column when farther). All must be 0.
#![allow(clippy::needless_range_loop)]

#[path = "common/lcg.rs"]
mod lcg;
#[path = "common/sets.rs"]
mod sets;

use lcg::Lcg;
use rho3_t35::ik;
use sets::*;

/// A result counts as farther than the neighbour's beyond this (degrees).
const FARTHER_DEG: f64 = 0.5;
/// The neighbour's offset along RKS x (mm).
const NEIGHBOUR_MM: f64 = 1e-3;
/// The documented continuity bound (degrees): the answer on a set is at most this much
/// farther (L∞ from the old axes) than the answer 1e-9, 1e-6 and 1e-3 mm away (10°/mm).
const CONTINUITY_DEG: [f64; 3] = [1e-8, 1e-5, 1e-2];
/// The closer neighbours, which must solve wherever the pose on the set does (mm).
const CLOSE_MM: [f64; 2] = [1e-9, 1e-6];
/// A code-0 result reproduces the pose to this (mm) ...
const TRUE_POS_MM: f64 = 2e-9;
/// ... and this (rad).
const TRUE_ROT_RAD: f64 = 1e-8;

#[test]
fn the_singular_sets_table_is_zero() {
    let mut rows = Vec::new();
    let mut bad = Vec::new();
    // Largest (d_exact − d_neighbour) in degrees per neighbour offset: how much farther the
    // answer on the set is than its neighbour's (the continuity bound of docs/kinematics.md).
    let mut excess = [f64::NEG_INFINITY; 3];
    // Odd solution counts 1e-3 mm beside a set with no solution flagged free.
    let mut odd = 0usize;
    for set in Set::ALL {
        let mut row = (set, [(0usize, 0usize, 0usize, 0usize); 2]);
        for (ai, arm) in [piap120(), eccentric()].iter().enumerate() {
            let mut t = arm.t35();
            let mut rng = Lcg(16 + ai as u64 * 1000 + set as u64);
            for k in 0..set.poses() {
                let p = set_pose(arm, set, k, &mut rng);
                let old = old_values(&mut rng);
                let mut rk = [0.0; 20];
                rk[..6].copy_from_slice(&p.rk);
                let mut nb = rk;
                nb[0] += NEIGHBOUR_MM;
                let mut got = old;
                let r = t.rtranp35(&rk, &mut got, 1);
                let mut got_nb = old;
                let r_nb = t.rtranp35(&nb, &mut got_nb, 1);
                // Every solution beside the set: an even count (nothing is free there).
                let mut sols = [[0.0; 20]; ik::MAX_SOLUTIONS];
                let mut cfg = [ik::Config::from_byte(0); ik::MAX_SOLUTIONS];
                let mut free = [0u8; ik::MAX_SOLUTIONS];
                if let Ok(n) = t.rtranp35_all_free(&nb, &old, &mut sols, &mut cfg, &mut free, 1) {
                    if n % 2 == 1 && free[..n].iter().all(|f| *f == 0) {
                        odd += 1;
                        bad.push(format!(
                            "{} {:?} {k}: {n} solutions 1e-3 mm beside the set, none free",
                            arm.name, set
                        ));
                    }
                }
                let c = &mut row.1[ai];
                c.0 += 1;
                let id = format!("{} {:?} {k}", arm.name, set);
                if r.is_ok() {
                    for dx in CLOSE_MM {
                        let mut close = rk;
                        close[0] += dx;
                        let mut got_c = old;
                        if let Err(e) = t.rtranp35(&close, &mut got_c, 1) {
                            c.3 += 1;
                            bad.push(format!("{id}: {dx} mm off fails with code {}", e.code()));
                            continue;
                        }
                        let e = linf(&got, &old) - linf(&got_c, &old);
                        let j = if dx == CLOSE_MM[0] { 0 } else { 1 };
                        excess[j] = excess[j].max(e);
                        if e > FARTHER_DEG {
                            c.2 += 1;
                            bad.push(format!("{id}: farther than its {dx} mm neighbour"));
                        }
                    }
                }
                match (&r, &r_nb) {
                    (Err(e), Ok(_)) => {
                        c.1 += 1;
                        bad.push(format!("{id}: code {} ({e}) at rk {:?}", e.code(), p.rk));
                    }
                    (Ok(_), Ok(_)) => {
                        let (dp, dr) = pose_error(&mut t, &got, &p.rk);
                        assert!(
                            dp <= TRUE_POS_MM && dr <= TRUE_ROT_RAD,
                            "{id}: code 0 but not a solution: {dp} mm, {dr} rad (mk {:?})",
                            &got[..6]
                        );
                        let (d, dn) = (linf(&got, &old), linf(&got_nb, &old));
                        excess[2] = excess[2].max(d - dn);
                        if d > dn + FARTHER_DEG {
                            c.2 += 1;
                            bad.push(format!(
                                "{id}: {d:.3}° from old vs neighbour's {dn:.3}° (old {:?}, got {:?}, nb {:?})",
                                &old[..6],
                                &got[..6],
                                &got_nb[..6]
                            ));
                        }
                    }
                    _ => {}
                }
            }
        }
        rows.push(row);
    }
    println!("| set | poses | fails where the neighbour solves | result farther than the neighbour's (> {FARTHER_DEG}°) | 1e-9, 1e-6 mm neighbours failing |");
    println!("|---|---|---|---|---|");
    for (set, c) in &rows {
        println!(
            "| {} | {}, {} | {} (piap120), {} (eccentric) | {}, {} | {}, {} |",
            set.label(),
            c[0].0,
            c[1].0,
            c[0].1,
            c[1].1,
            c[0].2,
            c[1].2,
            c[0].3,
            c[1].3
        );
    }
    println!(
        "largest (d on the set − d of the neighbour), L∞ from the old axes: {:.3e}° at 1e-9 mm, \
         {:.3e}° at 1e-6 mm, {:.3e}° at 1e-3 mm",
        excess[0], excess[1], excess[2]
    );
    println!("odd every-solution counts 1e-3 mm beside the sets, none flagged: {odd}");
    for (j, bound) in CONTINUITY_DEG.iter().enumerate() {
        assert!(
            excess[j] <= *bound,
            "the answer on a set is {}° farther than its neighbour's (bound {bound}°)",
            excess[j]
        );
    }
    for b in bad.iter().take(20) {
        println!("{b}");
    }
    assert!(
        bad.is_empty(),
        "{} cases off the rule (first: {})",
        bad.len(),
        bad[0]
    );
}
