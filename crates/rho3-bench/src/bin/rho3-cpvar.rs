//! `rho3-cpvar`: random LIN and CIRC moves (`rho3_bench::cp_cases`) run under
//! `cp_vel = "constant"` and `"var"`, side by side: which stop, how long each takes, the
//! planning cost, and (with `--export DIR`) each var move's joint path for the time-optimal
//! reference of `bench/toppra_ref.py`.
//!
//! `cargo run --release -p rho3-bench --bin rho3-cpvar -- [N] [SPEED] [--profile scurve]
//! [--export DIR] [--sing-tol DEG] [--programs DIR]`
//!
//! `--cost`: instead, the planner's cost (issue 22): every LIN of 1,200–1,500 mm among the
//! cases whose speed is reduced, planned 50 times each (median), and in the same run a
//! `var` cycle (its table's r through `cp_step_at`), a `constant` cycle of the same move
//! (`cp_step` on its time law) and one VTRANP35, each the median over every cycle of 20
//! runs, with the ratios.

use std::fmt::Write as _;
use std::time::Instant;

use rho3_bench::cp_cases::generate;
use rho3_motion::var::{self, VarInput};
use rho3_motion::{parse_program, run, Run};
use rho3_t35::cp::{cp_step, cp_step_at, AxisLimits, AxisState, CpMove};
use rho3_t35::df_lin::Ori;
use rho3_t35::frame::Frame;
use rho3_t35::timelaw::Profile;
use rho3_t35::TTRAFO_GLOBAL;

fn arg_after(args: &[String], flag: &str) -> Option<String> {
    args.iter()
        .position(|a| a == flag)
        .and_then(|i| args.get(i + 1).cloned())
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// `--cost` (see the module text).
fn cost(profile: Profile) {
    let md = rho3_md::piap120();
    let axis = md.dynamics.axis_limits();
    let free = AxisLimits {
        vel: [f64::INFINITY; 6],
        acc: [f64::INFINITY; 6],
        jerk: [f64::INFINITY; 6],
    };
    let mut g = TTRAFO_GLOBAL::zeroed();
    md.init_slot(&mut g).unwrap();
    let (mut plan_ms, mut var_us, mut con_us, mut vt_us) = (vec![], vec![], vec![], vec![]);
    let mut n = 0;
    for c in generate(&md, 120, 0, 2026) {
        if !(1200.0..=1500.0).contains(&c.length_mm) || c.via.is_some() {
            continue;
        }
        let mut mk = [0.0; 20];
        mk[..6].copy_from_slice(&c.start);
        let mut rk = [0.0; 20];
        g.vtran(&mk, &mut rk).unwrap();
        let oat = [rk[3], rk[4], rk[5]];
        let t1 = Frame::from_xyz_oat(
            [rk[0], rk[1], rk[2]],
            [
                oat[0].to_radians(),
                oat[1].to_radians(),
                oat[2].to_radians(),
            ],
        );
        let to = c.to;
        let t2 = Frame::from_xyz_oat(
            [to[0], to[1], to[2]],
            [to[3].to_radians(), to[4].to_radians(), to[5].to_radians()],
        );
        let mut lim = rho3_motion::program::default_limits();
        lim.path.vel = 1500.0;
        let ori = if c.ori == "var" {
            Ori::Var
        } else {
            Ori::Constant
        };
        let Ok(mv) = CpMove::plan(
            &mut g, &mk, &t1, None, &t2, ori, &lim, &axis, profile, 100.0, 0.012,
        ) else {
            continue;
        };
        let st = AxisState::at_rest(mk, oat);
        let inp = VarInput {
            g: &g,
            start: &st,
            axis: &axis,
            joints: None,
            length_mm: c.length_mm,
        };
        let Ok(Some(law)) = var::plan(&inp, &mv) else {
            continue;
        };
        n += 1;
        let mut t = Vec::new();
        for _ in 0..50 {
            let t0 = Instant::now();
            let p = var::plan(&inp, &mv);
            t.push(t0.elapsed().as_secs_f64() * 1e3);
            assert!(matches!(p, Ok(Some(_))));
        }
        plan_ms.push(median(&mut t));
        if std::env::var("RHO3_COST_EACH").is_ok() {
            eprintln!(
                "case {} ({}): {:.3} ms, {} attempts, {:.3} s",
                c.id,
                c.near.name(),
                plan_ms[plan_ms.len() - 1],
                law.attempts,
                law.duration
            );
        }
        for _ in 0..20 {
            let (mut gv, mut sv) = (g, st);
            for r in &law.r[1..] {
                let t0 = Instant::now();
                let s = cp_step_at(&mut gv, &mv, *r, &mut sv, &axis);
                var_us.push(t0.elapsed().as_secs_f64() * 1e6);
                assert!(s.stop.is_none());
                let mut out = [0.0; 20];
                let t0 = Instant::now();
                let _ = gv.vtran(&sv.mk, &mut out);
                vt_us.push(t0.elapsed().as_secs_f64() * 1e6);
            }
            let (mut gc, mut sc) = (g, st);
            for k in 1..=mv.law.cycles {
                let t0 = Instant::now();
                let _ = cp_step(&mut gc, &mv, k, &mut sc, &free);
                con_us.push(t0.elapsed().as_secs_f64() * 1e6);
            }
        }
    }
    let (p, v, cst, vt) = (
        median(&mut plan_ms),
        median(&mut var_us),
        median(&mut con_us),
        median(&mut vt_us),
    );
    println!(
        "{n} reduced LINs of 1,200-1,500 mm ({profile:?}): planning median {p:.3} ms (max of the medians {:.3} ms) = {:.0} VTRANP35 calls; \
         var cycle median {v:.3} µs, constant cycle {cst:.3} µs, VTRANP35 {vt:.3} µs: var / constant = {:.2}, var / VTRANP35 = {:.1}",
        plan_ms.last().copied().unwrap_or(0.0),
        p * 1e3 / vt,
        v / cst,
        v / vt
    );
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--cost") {
        let scurve = arg_after(&args, "--profile").as_deref() == Some("scurve");
        cost(if scurve {
            Profile::SCurve
        } else {
            Profile::Trapezoid
        });
        return;
    }
    let pos: Vec<&String> = args
        .iter()
        .enumerate()
        .filter(|(i, a)| !a.starts_with("--") && (*i == 0 || !args[i - 1].starts_with("--")))
        .map(|(_, a)| a)
        .collect();
    let n: usize = pos.first().and_then(|s| s.parse().ok()).unwrap_or(30);
    let speed: f64 = pos.get(1).and_then(|s| s.parse().ok()).unwrap_or(1500.0);
    let profile = arg_after(&args, "--profile").unwrap_or_else(|| "trapezoid".into());
    let export = arg_after(&args, "--export");
    let tol = arg_after(&args, "--sing-tol");
    let md = rho3_md::piap120();
    let cases = generate(&md, n, n / 5, 2026);
    let (mut stop_c, mut stop_v, mut saved) = (0, 0, 0);
    let mut plan_us = Vec::new();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "id  near       ori       mm  constant              var (s)  reduction"
    );
    for c in &cases {
        let extra = |v: &str| {
            let mut s = format!("cp_vel = \"{v}\"\n");
            if let Some(t) = &tol {
                s.push_str(&format!("sing_ori_tol_deg = {t}\n"));
            }
            s
        };
        let go = |text: &str| -> Run {
            let p = parse_program(text, "case.toml").unwrap_or_else(|e| panic!("{}", e[0]));
            run(&p, &md, &mut |_| {}).unwrap()
        };
        if let Some(dir) = arg_after(&args, "--programs") {
            let _ = std::fs::create_dir_all(&dir);
            let _ = std::fs::write(
                format!("{dir}/case{:03}.toml", c.id),
                c.program(&profile, speed, ""),
            );
        }
        let rc = go(&c.program(&profile, speed, &extra("constant")));
        let t0 = Instant::now();
        let rv = go(&c.program(&profile, speed, &extra("var")));
        let us = t0.elapsed().as_secs_f64() * 1e6;
        let cs = match &rc.stop {
            None => format!("{:.3} s", rc.duration_s()),
            Some(s) => {
                stop_c += 1;
                let m: String = s.message.chars().take(18).collect();
                format!("STOP {m}")
            }
        };
        let vs = match &rv.stop {
            None => format!("{:.3}", rv.duration_s()),
            Some(_) => {
                stop_v += 1;
                "STOP".into()
            }
        };
        if rc.stop.is_some() && rv.stop.is_none() {
            saved += 1;
        }
        plan_us.push(us);
        let red = rv
            .moves
            .first()
            .and_then(|m| m.var.as_ref())
            .and_then(|v| v.reduction.as_ref())
            .map_or(String::new(), |r| r.to_string());
        let att = rv
            .moves
            .first()
            .and_then(|m| m.var.as_ref())
            .map_or(0, |v| v.attempts);
        let red = format!("[{att}] {red}");
        let why = rv
            .stop
            .as_ref()
            .map_or(String::new(), |s| s.message.clone());
        let _ = writeln!(
            out,
            "{:>3} {:<9} {:<8} {:>5.0}  {:<22} {:<7} {red}{why}{}",
            c.id,
            c.near.name(),
            if c.via.is_some() { "circ" } else { c.ori },
            c.length_mm,
            cs,
            vs,
            if c.near == rho3_bench::cp_cases::Near::Wrist {
                format!(
                    " (θ5 {:.4}°, bend {:.4}°)",
                    c.nearness,
                    rv.moves.first().map_or(0.0, |m| m.patch_deg)
                )
            } else {
                String::new()
            }
        );
        let var = rv.moves.first().and_then(|m| m.var.as_ref());
        if let (Some(dir), None, Some(v)) = (&export, &rv.stop, var) {
            // The joint path as run (r, MK1..6 per cycle), and every limit.
            let _ = std::fs::create_dir_all(dir);
            let (vr, ar, dr) = v.r_limits;
            let l = &rv.limits;
            let mut csv = format!(
                "# case {} {} time_s {} ipo_s {} r_vel {vr} r_acc {ar} r_dec {dr} fixed_s {}\n# vel {:?}\n# acc {:?}\n# jerk {:?}\nr,mk1,mk2,mk3,mk4,mk5,mk6\n",
                c.id,
                c.near.name(),
                rv.duration_s(),
                rv.ipo_s,
                v.fixed_s,
                l.vel,
                l.acc,
                l.jerk
            );
            for r in &rv.records {
                let _ = writeln!(
                    csv,
                    "{},{},{},{},{},{},{}",
                    r.r, r.mk[0], r.mk[1], r.mk[2], r.mk[3], r.mk[4], r.mk[5]
                );
            }
            let _ = std::fs::write(format!("{dir}/case{:03}.csv", c.id), csv);
        }
    }
    plan_us.sort_by(f64::total_cmp);
    print!("{out}");
    println!(
        "{} cases at {speed} mm/s ({profile}): constant stops {stop_c}, var stops {stop_v}, stop under constant and complete under var: {saved}; whole var run median {:.0} µs",
        cases.len(),
        plan_us[plan_us.len() / 2]
    );
}
