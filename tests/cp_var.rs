//! `cp_vel = "var"` and `sing_ori_tol_deg` (issue 22), across the motion layer, the core and
//! the random moves of `rho3_bench::cp_cases`:
//! - var never breaks a limit (axis speed, acceleration, S-curve jerk, path speed) and
//!   completes where constant stops, stopping only before it moves;
//! - var is constant, cycle for cycle, where the programmed speed holds; constant is as before;
//! - var's time against an analytic time-optimal case;
//! - θ5 = 0 crossings with the tolerance: position exact, orientation within it, the wrist slow.

// Axis loops index the speeds, accelerations and limits in parallel.
#![allow(clippy::needless_range_loop)]

use rho3_bench::cp_cases::{generate, Near};
use rho3_motion::var::CpVel;
use rho3_motion::{csv_text, parse_program, run, run_with, Run, RunOptions};

/// Slack of every limit (dimensionless): the run's own `LIMIT_TOL_REL`.
const TOL: f64 = 1e-9;

fn go(text: &str) -> Run {
    let p = parse_program(text, "case.toml").unwrap_or_else(|e| panic!("{}\n{text}", e[0]));
    run(&p, &rho3_md::piap120(), &mut |_| {}).unwrap()
}

/// Every recorded cycle within every axis limit (the jerk by differences under the S-curve,
/// from the start at rest), and the TCP speed of LIN cycles within `speed`.
fn check_limits(r: &Run, id: &str, scurve: bool, lin_speed: Option<f64>) {
    let l = &r.limits;
    let mut prev_acc = [0.0; 6];
    for x in &r.records[1..] {
        for i in 0..6 {
            assert!(
                x.vel[i].abs() <= l.vel[i] * (1.0 + TOL),
                "{id} cycle {} A{}: speed {} > {}",
                x.cycle,
                i + 1,
                x.vel[i].abs(),
                l.vel[i]
            );
            assert!(
                x.acc[i].abs() <= l.acc[i] * (1.0 + TOL),
                "{id} cycle {} A{}: acceleration {} > {}",
                x.cycle,
                i + 1,
                x.acc[i].abs(),
                l.acc[i]
            );
            if scurve {
                let j = (x.acc[i] - prev_acc[i]) / r.ipo_s;
                assert!(
                    j.abs() <= l.jerk[i] * (1.0 + TOL),
                    "{id} cycle {} A{}: jerk {} > {}",
                    x.cycle,
                    i + 1,
                    j.abs(),
                    l.jerk[i]
                );
            }
        }
        prev_acc = x.acc;
        if let Some(v) = lin_speed {
            assert!(
                x.tcp_speed <= v * (1.0 + TOL),
                "{id} cycle {}: path speed {} > {v}",
                x.cycle,
                x.tcp_speed
            );
        }
    }
}

#[test]
fn var_holds_every_limit_and_completes_where_constant_stops() {
    let md = rho3_md::piap120();
    let cases = generate(&md, 24, 4, 2026);
    for profile in ["trapezoid", "scurve"] {
        let scurve = profile == "scurve";
        let (mut stop_c, mut saved, mut stop_v) = (0, 0, 0);
        for c in &cases {
            let id = format!("{profile} case {} ({})", c.id, c.near.name());
            let rc = go(&c.program(profile, 1500.0, "cp_vel = \"constant\"\n"));
            let rv = go(&c.program(profile, 1500.0, "cp_vel = \"var\"\n"));
            let lin = c.via.is_none().then_some(1500.0);
            check_limits(&rv, &id, scurve, lin);
            match (&rc.stop, &rv.stop) {
                (Some(_), None) => saved += 1,
                (_, Some(s)) => {
                    stop_v += 1;
                    // Only where no parameterisation exists, and before it moves.
                    assert!(rv.is_empty(), "{id}: var stopped mid-move: {}", s.message);
                    assert!(
                        s.message.starts_with("no path speed passes"),
                        "{id}: {}",
                        s.message
                    );
                }
                (None, None) => {
                    // The programmed speed held: var is constant, cycle for cycle.
                    assert_eq!(rv.records.len(), rc.records.len(), "{id}");
                }
            }
            stop_c += rc.stop.is_some() as usize;
        }
        eprintln!(
            "{profile}: {} moves at 1500 mm/s, constant stops {stop_c}, of them var completes \
             {saved}; var stops before moving {stop_v}",
            cases.len()
        );
        assert!(stop_c >= 10, "{profile}: only {stop_c} stop under constant");
        assert!(
            saved * 10 >= stop_c * 8,
            "{profile}: var completes {saved} of {stop_c}"
        );
    }
}

#[test]
fn constant_is_todays_run_and_var_is_constant_where_the_speed_holds() {
    let md = rho3_md::piap120();
    let p = rho3_motion::press_tending();
    let base = csv_text(&run(&p, &md, &mut |_| {}).unwrap());
    let text = rho3_motion::program::PRESS_TENDING_TOML.replace(
        "speed_mm_s = 1500           # path speed",
        "speed_mm_s = 1500\ncp_vel = \"constant\"",
    );
    let explicit = parse_program(&text, "p.toml").unwrap();
    assert_eq!(csv_text(&run(&explicit, &md, &mut |_| {}).unwrap()), base);
    // Under var nothing is reduced on the press-tending program: the same cycles, and the
    // CSV gains only the planned path speed.
    let opts = RunOptions {
        cp_vel: Some(CpVel::Var),
        ..Default::default()
    };
    let v = run_with(&p, &md, &opts, &mut |_| {}).unwrap();
    assert!(v
        .moves
        .iter()
        .all(|m| m.var.as_ref().map_or(true, |x| x.reduction.is_none())));
    let vcsv = csv_text(&v);
    for (a, b) in base.lines().zip(vcsv.lines()) {
        assert!(b.starts_with(a), "{a}\n{b}");
    }
}

#[test]
fn var_against_an_analytic_time_optimum() {
    // A roll of 180° about the tool axis at a fixed point: only A6 turns, linearly in r, and
    // its limits (350 deg/s, 1200 deg/s²) bind, not ORI2's (set far above). The time-optimal
    // profile is A6's trapezoid: T = 180/350 + 350/1200 s.
    let start = [20.0, 10.0, 5.0, 10.0, 50.0, -90.0];
    let mut g = rho3_t35::TTRAFO_GLOBAL::zeroed();
    rho3_md::piap120().init_slot(&mut g).unwrap();
    let mut mk = [0.0; 20];
    mk[..6].copy_from_slice(&start);
    let mut rk = [0.0; 20];
    g.vtran(&mk, &mut rk).unwrap();
    let mut a6 = |x: f64| {
        let mut m = mk;
        m[5] = x;
        let mut r = [0.0; 20];
        g.vtran(&m, &mut r).unwrap();
        r
    };
    let end = a6(start[5] + 180.0);
    let text = format!(
        "[program]\nname = \"roll\"\n[start]\naxes_deg = {start:?}\n[[move]]\ntype = \"lin\"\n\
         to = [{}, {}, {}, {}, {}, {}]\nori2_deg_s = 5000\nori2_deg_s2 = 50000\nori1_deg_s = 5000\nori1_deg_s2 = 50000\ncp_vel = \"{{}}\"\n",
        end[0], end[1], end[2], end[3], end[4], end[5]
    );
    let rc = go(&text.replace("{}", "constant"));
    assert!(
        rc.stop.is_some(),
        "the programmed roll must break A6's limits"
    );
    let rv = go(&text.replace("{}", "var"));
    assert!(rv.stop.is_none(), "{:?}", rv.stop);
    check_limits(&rv, "roll", false, None);
    let last = rv.records.last().unwrap().mk;
    assert!((last[5] - (start[5] + 180.0)).abs() < 1e-6);
    let optimum = 180.0 / 350.0 + 350.0 / 1200.0;
    let on_grid = (optimum / rv.ipo_s).ceil() * rv.ipo_s;
    let t = rv.duration_s();
    eprintln!(
        "roll 180°: var {t:.3} s, analytic optimum {optimum:.4} s ({on_grid:.3} s on whole \
         IPO cycles): ratio {:.4}, {:.4} on the grid",
        t / optimum,
        t / on_grid
    );
    assert!(t >= optimum - 1e-9, "faster than the optimum: {t} s");
    assert!(t / optimum <= 1.03, "{t} s against {optimum} s");
}

#[test]
fn wrist_crossings_bend_the_orientation_within_the_tolerance_and_keep_speed() {
    let md = rho3_md::piap120();
    let cases: Vec<_> = generate(&md, 60, 0, 7)
        .into_iter()
        .filter(|c| c.near == Near::Wrist && c.nearness < 0.9)
        .collect();
    assert!(cases.len() >= 5, "{} wrist cases", cases.len());
    let tol = 1.0;
    let mut worst: f64 = 0.0;
    let mut bent = 0;
    for c in &cases {
        let id = format!("case {} (θ5 {:.3}°)", c.id, c.nearness);
        for (cp_vel, profile) in [("constant", "trapezoid"), ("var", "scurve")] {
            let extra = format!("cp_vel = \"{cp_vel}\"\nsing_ori_tol_deg = {tol}\n");
            let r = go(&c.program(profile, 800.0, &extra));
            let id = format!("{id} {cp_vel} {profile}");
            let Some(m) = r.moves.first() else { continue };
            if let Some(s) = &r.stop {
                // Only under constant, and not at the wrist (A1 or A2 can still bind there).
                assert_eq!(cp_vel, "constant", "{id}: {}", s.message);
                assert!(!s.message.contains("wrist"), "{id}: {}", s.message);
                continue;
            }
            check_limits(&r, &id, profile == "scurve", Some(800.0));
            if m.patch_deg > 0.0 {
                bent += 1;
            }
            for x in &r.records[1..] {
                assert!(x.dev_mm <= 1e-6, "{id} cycle {}: {} mm", x.cycle, x.dev_mm);
                assert!(x.dev_deg <= tol, "{id} cycle {}: {}°", x.cycle, x.dev_deg);
                worst = worst.max(x.dev_deg);
            }
            // The wrist passes slowly: A4 and A6 far below their limits.
            let peak = |i: usize| r.records.iter().map(|x| x.vel[i].abs()).fold(0.0, f64::max);
            assert!(peak(3) < 0.5 * r.limits.vel[3], "{id}: A4 {}", peak(3));
            assert!(peak(5) < 0.5 * r.limits.vel[5], "{id}: A6 {}", peak(5));
        }
    }
    eprintln!(
        "{} wrist crossings: {bent} runs bent, worst orientation deviation {worst:.4}° (tolerance {tol}°)",
        cases.len()
    );
    assert!(
        bent >= cases.len(),
        "{bent} of {} runs bent",
        2 * cases.len()
    );
}

#[test]
fn var_runs_through_blended_chains_within_every_limit() {
    // Across the front of the robot and back, 450–900 mm from axis 1, blended at every
    // corner: under constant axis 1 breaks its limits on the first LIN.
    let chain = |profile: &str, cp_vel: &str| {
        format!(
            "[program]\nname = \"chain\"\nprofile = \"{profile}\"\n[start]\naxes_deg = [-45.0, 10.0, 20.0, 0.0, 60.0, 0.0]\n\
             [defaults]\nspeed_mm_s = 1500\ncp_vel = \"{cp_vel}\"\napprox = {{ dis_mm = 100.0 }}\n\
             [[move]]\ntype = \"ptp\"\npose = [450.0, -800.0, 1200.0, 0.0, 0.0, 180.0]\nspeed_pct = 60\n\
             [[move]]\ntype = \"lin\"\nto = [450.0, 800.0, 1200.0, 0.0, 0.0, 180.0]\n\
             [[move]]\ntype = \"lin\"\nto = [900.0, 800.0, 1000.0, 20.0, 0.0, 180.0]\n\
             [[move]]\ntype = \"circ\"\nvia = [1100.0, 0.0, 1100.0]\nto = [600.0, -700.0, 1250.0, -10.0, 0.0, 180.0]\n\
             [[move]]\ntype = \"lin\"\nto = [500.0, 600.0, 1200.0, 0.0, 0.0, 180.0]\n"
        )
    };
    for profile in ["trapezoid", "scurve"] {
        let rc = go(&chain(profile, "constant"));
        assert!(rc.stop.is_some(), "{profile}: constant must stop");
        let rv = go(&chain(profile, "var"));
        assert!(rv.stop.is_none(), "{profile}: {:?}", rv.stop);
        check_limits(&rv, &format!("{profile} chain"), profile == "scurve", None);
        let blended = rv
            .moves
            .iter()
            .filter(|m| matches!(m.applied, rho3_motion::approx::Applied::Blended { .. }))
            .count();
        let reduced = rv
            .moves
            .iter()
            .filter(|m| m.var.as_ref().is_some_and(|v| v.reduction.is_some()))
            .count();
        eprintln!(
            "{profile} chain: {blended} blends, {reduced} moves reduced, {:.3} s",
            rv.duration_s()
        );
        assert!(
            blended >= 3 && reduced >= 1,
            "{profile}: {blended} {reduced}"
        );
        // The path speed of the CP moves never exceeds the programmed 1500 mm/s, their
        // blends included (the PTP's TCP speed and its joint-space window are not bound).
        for x in rv.records[1..].iter().filter(|x| x.move_no >= 2) {
            assert!(
                x.tcp_speed <= 1500.0 * (1.0 + TOL),
                "cycle {}: {}",
                x.cycle,
                x.tcp_speed
            );
        }
    }
}
