//! Property tests of approximate positioning over random programs of LIN, CIRC and PTP moves
//! with random approximations under both time laws: every recorded cycle keeps every axis
//! speed and acceleration within its limit, and under the S-curve every axis jerk (all by
//! finite differences of the commanded axes, as a user measures them), the TCP stays on the programmed path outside the zones and inside
//! the sphere of the zone within them, the path speed stays within the programmed one, it
//! never drops to zero inside a CP zone, and a rerun gives byte-identical CSV.

use std::cell::RefCell;

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use rho3_motion::approx::Applied;
use rho3_motion::{parse_program, run, MoveKind, Program, Run};

/// Slack of the bounds (dimensionless): the rounding of the differences, as the run's own.
const TOL: f64 = 1e-9;

/// Slack of the S-curve axis jerk bound (dimensionless, relative to the limit): the run's
/// own `LIMIT_TOL_REL`; the test's differences are the run's, in the same order.
const JERK_TOL: f64 = 1e-9;

#[derive(Clone, Debug)]
enum Spec {
    Lin([f64; 3], f64, f64),
    Circ([f64; 3], [f64; 3], f64),
    PtpPose([f64; 3], f64),
}

fn point() -> impl Strategy<Value = [f64; 3]> {
    (1100.0..1700.0f64, -500.0..500.0f64, 800.0..1200.0f64).prop_map(|(x, y, z)| [x, y, z])
}

fn approx() -> impl Strategy<Value = String> {
    prop_oneof![
        Just(String::new()),
        (5.0..250.0f64).prop_map(|d| format!("approx = {{ dis_mm = {d:.3} }}\n")),
        (1.0..30.0f64).prop_map(|d| format!("approx = {{ ori_deg = {d:.3} }}\n")),
        (5.0..100.0f64).prop_map(|d| format!("approx = {{ vel_pct = {d:.3} }}\n")),
        prop::sample::select(vec!["z10", "z50", "z100", "z200", "fine"])
            .prop_map(|z| format!("zone = \"{z}\"\n")),
    ]
}

fn spec() -> impl Strategy<Value = (Spec, String, f64)> {
    let m = prop_oneof![
        (point(), -40.0..40.0f64, 200.0..1200.0f64).prop_map(|(p, o, v)| Spec::Lin(p, o, v)),
        (point(), point(), -40.0..40.0f64).prop_map(|(v, p, o)| Spec::Circ(v, p, o)),
        (point(), -40.0..40.0f64).prop_map(|(p, o)| Spec::PtpPose(p, o)),
    ];
    (m, approx(), (10.0..100.0f64))
}

fn text(moves: &[(Spec, String, f64)], scurve: bool) -> String {
    let mut t = format!(
        "[program]\nname = \"random\"\nprofile = \"{}\"\n[start]\naxes_deg = [0.0, 0.0, 0.0, -90.0, 90.0, 0.0]\n\
         [[move]]\ntype = \"ptp\"\npose = [1400.0, 0.0, 1000.0, 0.0, 0.0, 180.0]\n",
        if scurve { "scurve" } else { "trapezoid" }
    );
    for (m, a, pct) in moves {
        match m {
            Spec::Lin(p, o, v) => t.push_str(&format!(
                "[[move]]\ntype = \"lin\"\nto = [{}, {}, {}, {o}, 0.0, 180.0]\nspeed_mm_s = {v}\n{a}",
                p[0], p[1], p[2]
            )),
            Spec::Circ(v, p, o) => t.push_str(&format!(
                "[[move]]\ntype = \"circ\"\nvia = [{}, {}, {}]\nto = [{}, {}, {}, {o}, 0.0, 180.0]\n{a}",
                v[0], v[1], v[2], p[0], p[1], p[2]
            )),
            Spec::PtpPose(p, o) => {
                let a = if a.is_empty() || a.starts_with("zone") {
                    String::new()
                } else {
                    format!("approx = {{ ptp_pct = {pct:.3} }}\n")
                };
                t.push_str(&format!(
                    "[[move]]\ntype = \"ptp\"\npose = [{}, {}, {}, {o}, 0.0, 180.0]\n{a}",
                    p[0], p[1], p[2]
                ))
            }
        }
    }
    t
}

/// The programmed end point of a CP move (mm), and its path speed (mm/s).
fn cp_end(p: &Program, no: usize) -> Option<([f64; 3], f64)> {
    match &p.moves[no - 1].kind {
        MoveKind::Lin { to, lim, .. } | MoveKind::Circ { to, lim, .. } => Some((
            [to[0], to[1], to[2]],
            lim.path.vel * p.moves[no - 1].override_pct / 100.0,
        )),
        MoveKind::Ptp { .. } => None,
    }
}

/// The peak ratios seen: axis speed and acceleration to limit, path speed to programmed,
/// TCP distance to the zone radius.
#[derive(Default, Debug)]
struct Peaks {
    vel: f64,
    acc: f64,
    path: f64,
    zone: f64,
    blended_cycles: usize,
    other_blend_cycles: usize,
    stopped: usize,
    /// Of those, stopped at an axis jerk limit (S-curve).
    stopped_jerk: usize,
    /// S-curve programs: axis jerk by finite differences over its limit, in blend windows and
    /// outside them (bounded by 1 + [`JERK_TOL`]: checked every cycle, blends dry-run).
    jerk_blend: f64,
    jerk_plain: f64,
    /// S-curve cycles whose jerk was measured.
    jerk_cycles: usize,
    programs: usize,
}

fn check(p: &Program, r: &Run, peaks: &mut Peaks) -> Result<(), TestCaseError> {
    let ipo = r.ipo_s;
    let n = r.records.len();
    // A stopping cycle carries what would have been commanded: not held to the bounds.
    let upto = if r.stop.is_some() { n - 1 } else { n };
    if p.profile == rho3_t35::timelaw::Profile::SCurve {
        // From the commanded axes alone, the start record at rest (speed and acceleration 0
        // before it): v = ΔMK/Δt, a = Δv/Δt, j = Δa/Δt, over every cycle that ran.
        let (mut v0, mut a0) = ([0.0f64; 6], [0.0f64; 6]);
        for i in 1..upto {
            let (x, w) = (&r.records[i], &r.records[i - 1]);
            for a in 0..6 {
                let v = (x.mk[a] - w.mk[a]) / ipo;
                let acc = (v - v0[a]) / ipo;
                let j = (acc - a0[a]) / ipo;
                let rj = j.abs() / r.limits.jerk[a];
                let window = x.blend_into > 0;
                if window {
                    peaks.jerk_blend = peaks.jerk_blend.max(rj);
                } else {
                    peaks.jerk_plain = peaks.jerk_plain.max(rj);
                }
                prop_assert!(
                    rj <= 1.0 + JERK_TOL,
                    "cycle {}{}: A{} jerk {} of {} deg/s³",
                    x.cycle,
                    if window { " (blend window)" } else { "" },
                    a + 1,
                    j,
                    r.limits.jerk[a]
                );
                (v0[a], a0[a]) = (v, acc);
            }
            peaks.jerk_cycles += 1;
        }
    }
    for (i, x) in r.records[..upto].iter().enumerate() {
        for a in 0..6 {
            let rv = x.vel[a].abs() / r.limits.vel[a];
            let ra = x.acc[a].abs() / r.limits.acc[a];
            peaks.vel = peaks.vel.max(rv);
            peaks.acc = peaks.acc.max(ra);
            prop_assert!(
                rv <= 1.0 + TOL,
                "cycle {}: A{} speed {} of {}",
                x.cycle,
                a + 1,
                x.vel[a],
                r.limits.vel[a]
            );
            prop_assert!(
                ra <= 1.0 + TOL,
                "cycle {}: A{} accel {} of {}",
                x.cycle,
                a + 1,
                x.acc[a],
                r.limits.acc[a]
            );
            // The recorded speeds are the commanded axes' finite differences.
            if i > 0 {
                let v = (x.mk[a] - r.records[i - 1].mk[a]) / ipo;
                prop_assert!(
                    (v - x.vel[a]).abs() <= 1e-6 * (1.0 + v.abs()),
                    "cycle {}",
                    x.cycle
                );
            }
        }
        // No speed step (C1): between two CP cycles the path speed changes by at most what
        // the two moves' path accelerations together allow in one cycle (both default).
        if i > 1 {
            let (a, b) = (&r.records[i - 1], &r.records[i - 2]);
            let cp = |x: &rho3_motion::Record| {
                x.move_no > 0
                    && cp_end(p, x.move_no).is_some()
                    && (x.blend_into == 0 || cp_end(p, x.blend_into).is_some())
            };
            if cp(x) && cp(a) && cp(b) {
                let dv = (x.tcp_speed - a.tcp_speed).abs();
                let bound = 2.0 * rho3_motion::program::DEFAULT_ACCEL_MM_S2 * ipo;
                prop_assert!(
                    dv <= bound * (1.0 + TOL) + 1e-6,
                    "cycle {}: speed step {dv} mm/s",
                    x.cycle
                );
            }
        }
        // On the path (outside a zone: its own; inside a CP zone: the blended target).
        prop_assert!(
            x.dev_mm <= 1e-6,
            "cycle {}: {} mm off the path",
            x.cycle,
            x.dev_mm
        );
        if x.move_no == 0 {
            continue;
        }
        let Some((c, v1)) = cp_end(p, x.move_no) else {
            if x.blend_into > 0 {
                peaks.other_blend_cycles += 1;
            }
            continue;
        };
        let prev_mixed = i > 0
            && r.records[i - 1].blend_into > 0
            && cp_end(p, r.records[i - 1].blend_into).is_none()
                != cp_end(p, r.records[i - 1].move_no).is_none();
        if x.blend_into == 0 {
            if !prev_mixed && i > 0 && r.records[i - 1].move_no != 0 {
                let prev_cp = cp_end(p, r.records[i - 1].move_no).is_some();
                if prev_cp {
                    peaks.path = peaks.path.max(x.tcp_speed / v1);
                    prop_assert!(
                        x.tcp_speed <= v1 * (1.0 + TOL) + 1e-9,
                        "cycle {}: {} mm/s > {v1}",
                        x.cycle,
                        x.tcp_speed
                    );
                }
            }
            continue;
        }
        let Some((_, v2)) = cp_end(p, x.blend_into) else {
            peaks.other_blend_cycles += 1;
            continue;
        };
        peaks.blended_cycles += 1;
        // Inside the zone: the sphere of the requested radius, reduced to half of the shorter
        // neighbour.
        let (m1, m2) = (&r.moves[x.move_no - 1], &r.moves[x.blend_into - 1]);
        let half = 0.5 * m1.length_mm.min(m2.length_mm);
        let req = p.moves[x.move_no - 1]
            .approx
            .and_then(|a| a.dis_mm)
            .unwrap_or(f64::INFINITY);
        let radius = req.min(half);
        let e = [x.target[0] - c[0], x.target[1] - c[1], x.target[2] - c[2]];
        let d = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
        peaks.zone = peaks.zone.max(d / radius);
        prop_assert!(
            d <= radius * (1.0 + TOL) + 1e-9,
            "cycle {}: {d} mm from the corner, zone {radius}",
            x.cycle
        );
        let v = v1.max(v2);
        peaks.path = peaks.path.max(x.tcp_speed / v);
        prop_assert!(
            x.tcp_speed <= v * (1.0 + TOL) + 1e-9,
            "cycle {}: {} mm/s > {v}",
            x.cycle,
            x.tcp_speed
        );
        prop_assert!(x.tcp_speed > 0.0, "cycle {}: stop inside a zone", x.cycle);
    }
    // The last move ends at rest on its point and never blends.
    if r.stop.is_none() {
        let last = r.moves.last().unwrap();
        let blended = matches!(last.applied, Applied::Blended { .. });
        prop_assert!(!blended, "the last move blended");
        let x = r.records.last().unwrap();
        prop_assert_eq!(x.r, 1.0);
        prop_assert_eq!(x.blend_into, 0);
    }
    peaks.programs += 1;
    peaks.stopped += r.stop.is_some() as usize;
    peaks.stopped_jerk +=
        r.stop
            .as_ref()
            .is_some_and(|s| s.message.starts_with("axis jerk exceeded")) as usize;
    // The look-ahead ran every window on a copy first: no stop inside one.
    if let Some(s) = &r.stop {
        let last = r.records.last().unwrap();
        prop_assert_eq!(last.blend_into, 0, "stopped in a blend window: {}", s);
    }
    Ok(())
}

#[test]
fn random_blended_programs_keep_every_bound() {
    let md = rho3_md::piap120();
    let peaks = RefCell::new(Peaks::default());
    // A fixed seed: the peaks the test prints are reproducible.
    let mut runner = TestRunner::new_with_rng(
        Config {
            cases: 128,
            failure_persistence: None,
            ..Config::default()
        },
        TestRng::deterministic_rng(RngAlgorithm::ChaCha),
    );
    let strategy = (prop::collection::vec(spec(), 2..7), any::<bool>());
    let result = runner.run(&strategy, |(moves, scurve)| {
        let t = text(&moves, scurve);
        let p = match parse_program(&t, "random.toml") {
            Ok(p) => p,
            Err(e) => return Err(TestCaseError::fail(format!("{}\n{t}", e[0]))),
        };
        let r = run(&p, &md, &mut |_| {}).unwrap();
        check(&p, &r, &mut peaks.borrow_mut()).map_err(|e| TestCaseError::fail(format!("{e}\n{t}")))
    });
    let pk = peaks.borrow();
    eprintln!(
        "S-curve axis jerk / limit (bounded by 1 + {JERK_TOL:e}) over {} cycles: blend windows {:.6}, elsewhere {:.6}",
        pk.jerk_cycles, pk.jerk_blend, pk.jerk_plain
    );
    eprintln!(
        "{} programs ({} stopped at a limit of a plain move, {} of them at an axis jerk limit), {} blended CP cycles, {} PTP and PTP-CP: peak axis speed/limit {:.6}, accel/limit {:.6}, path speed/programmed {:.6}, distance/zone {:.6}",
        pk.programs, pk.stopped, pk.stopped_jerk, pk.blended_cycles, pk.other_blend_cycles, pk.vel, pk.acc, pk.path, pk.zone
    );
    if let Err(e) = result {
        panic!("{e}");
    }
    assert!(
        pk.blended_cycles > 100 && pk.other_blend_cycles > 20,
        "too few blends to test: {pk:?}"
    );
    assert!(
        pk.jerk_cycles > 1000,
        "too few S-curve cycles to test: {pk:?}"
    );
}

#[test]
fn a_blended_run_gives_byte_identical_csv_twice() {
    let md = rho3_md::piap120();
    let p = rho3_motion::press_tending();
    let a = rho3_motion::csv_text(&run(&p, &md, &mut |_| {}).unwrap());
    let b = rho3_motion::csv_text(&run(&p, &md, &mut |_| {}).unwrap());
    assert!(a == b, "the CSV of two runs differs");
    assert!(a.lines().count() > 700);
}
