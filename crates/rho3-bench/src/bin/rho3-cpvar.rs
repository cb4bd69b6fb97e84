//! `rho3-cpvar`: random LIN and CIRC moves (`rho3_bench::cp_cases`) run under
//! `cp_vel = "constant"` and `"var"`, side by side: which stop, how long each takes, the
//! planning cost, and (with `--export DIR`) each var move's joint path for the time-optimal
//! reference of `bench/toppra_ref.py`.
//!
//! `cargo run --release -p rho3-bench --bin rho3-cpvar -- [N] [SPEED] [--profile scurve]
//! [--export DIR] [--sing-tol DEG]`

use std::fmt::Write as _;
use std::time::Instant;

use rho3_bench::cp_cases::generate;
use rho3_motion::{parse_program, run, Run};

fn arg_after(args: &[String], flag: &str) -> Option<String> {
    args.iter()
        .position(|a| a == flag)
        .and_then(|i| args.get(i + 1).cloned())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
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
            "{:>3} {:<9} {:<8} {:>5.0}  {:<22} {:<7} {red}{why}",
            c.id,
            c.near.name(),
            if c.via.is_some() { "circ" } else { c.ori },
            c.length_mm,
            cs,
            vs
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
