//! Runs a program IPO cycle by IPO cycle on one kinematics slot, recording every cycle, as
//! the controller would: software limit switches, reach checks and approximate positioning.
//!
//! Each move is planned from where the previous one ended (its last cycle's axes and their
//! TCP), or, when the previous move blends into it, from the programmed corner by the
//! look-ahead ([`crate::lookahead`]). Before a CP move starts its end pose is checked
//! (reachable, inside `[joints]`, not exactly singular); a PTP to a pose picks its target
//! among every solution and extra turn inside `[joints]` ([`crate::limits`]). Then its
//! cycles run through [`cp_step`] or [`ptp_step`], and through [`cp_blend_step`] or
//! [`ptp_blend_step`] in a blend window. The run stops at the first cycle that breaks an axis
//! limit or a software limit switch or whose transformation fails, or at a move that cannot
//! be planned; everything up to there is kept, the stopping cycle included.
//!
//! [`cp_step`]: rho3_t35::cp::cp_step
//! [`cp_blend_step`]: rho3_t35::blend::cp_blend_step
//! [`ptp_blend_step`]: rho3_t35::blend::ptp_blend_step

mod blend;
mod plan;
mod records;

use std::time::Instant;

use rho3_md::{Joints, Loc, MachineData, MdError};
use rho3_t35::consts::{DEG_TO_RAD, RK_O, RK_T};
use rho3_t35::cp::{cp_deviation, cp_step_at, ptp_step, AxisLimits, AxisState, Cycle, Step, Stop};
use rho3_t35::frame::Frame;
use rho3_t35::{TransErr, REALFELD, TTRAFO_GLOBAL};

use crate::approx::Applied;
use crate::limits::{near_cause, soft_limit};
use crate::lookahead::length;
use crate::program::{Move, Program};
use crate::var::CpVel;

use blend::{virt_start, Blend};
pub use plan::PlanFailure;
use plan::{plan, Origin, Planned};
pub use records::{MoveReport, Progress, Record, Run, RunOptions, RunStop, VarReport};

/// The planned path speed (mm/s) of sample `k` of a CP move: its length times dr/dt.
fn plan_speed(planned: &Planned, k: u32) -> f64 {
    match planned {
        Planned::Cp(c) => length(&c.mv) * c.law().rate_at(k),
        Planned::Ptp(_) => 0.0,
    }
}

fn frame_of(rk: &[f64]) -> Frame {
    Frame::from_xyz_oat(
        [rk[0], rk[1], rk[2]],
        [rk[3] * DEG_TO_RAD, rk[4] * DEG_TO_RAD, rk[5] * DEG_TO_RAD],
    )
}

fn realfeld(v: &[f64; 6]) -> REALFELD {
    let mut a = [0.0; 20];
    a[..6].copy_from_slice(v);
    a
}

fn six(v: &[f64]) -> [f64; 6] {
    [v[0], v[1], v[2], v[3], v[4], v[5]]
}

/// VTRAN of `mk` with `oat` as the old O, A, T; the RK (X..T).
fn tcp_rk(g: &mut TTRAFO_GLOBAL, mk: &REALFELD, oat: &[f64; 3]) -> Result<[f64; 6], TransErr> {
    let mut rk = [0.0; 20];
    rk[RK_O..=RK_T].copy_from_slice(oat);
    g.vtran(mk, &mut rk)?;
    Ok(six(&rk))
}

/// The run in progress.
struct Runner<'p> {
    program: &'p Program,
    g: TTRAFO_GLOBAL,
    limits: AxisLimits,
    joints: Option<Joints>,
    out: Run,
    st: AxisState,
    /// In a PTP–CP window: the axes the CP move alone would command.
    virt: AxisState,
    cycle: u32,
}

/// Runs `program` on `md` (installed into a fresh slot) with the default options (blending
/// as programmed). `progress` is called after every cycle. Fails only when the core
/// rejects the machine data.
pub fn run(
    program: &Program,
    md: &MachineData,
    progress: &mut dyn FnMut(Progress),
) -> Result<Run, MdError> {
    run_with(program, md, &RunOptions::default(), progress)
}

/// [`run`] with options.
pub fn run_with(
    program: &Program,
    md: &MachineData,
    opts: &RunOptions,
    progress: &mut dyn FnMut(Progress),
) -> Result<Run, MdError> {
    let mut g = TTRAFO_GLOBAL::zeroed();
    md.init_slot(&mut g)?;
    let limits = md.dynamics.axis_limits();
    let mut r = Runner {
        program,
        g,
        limits,
        joints: md.joints,
        out: Run {
            program: program.name.clone(),
            ipo_s: program.ipo_s,
            limits,
            joints: md.joints,
            records: Vec::new(),
            moves: Vec::new(),
            stop: None,
        },
        st: AxisState::at_rest(realfeld(&program.start), [0.0; 3]),
        virt: AxisState::at_rest(realfeld(&program.start), [0.0; 3]),
        cycle: 0,
    };
    r.go(opts, progress);
    Ok(r.out)
}

impl Runner<'_> {
    fn stop(&mut self, move_no: usize, cycle: u32, message: String, loc: Loc) {
        self.out.stop = Some(RunStop {
            move_no,
            cycle,
            message,
            loc,
        });
    }

    fn go(&mut self, opts: &RunOptions, progress: &mut dyn FnMut(Progress)) {
        let program = self.program;
        let start_loc = Loc::file_only(&program.file);
        let mk0 = realfeld(&program.start);
        let rk0 = match tcp_rk(&mut self.g, &mk0, &[0.0; 3]) {
            Ok(rk) => rk,
            Err(e) => return self.stop(0, 0, format!("start axes: {e}"), start_loc),
        };
        self.out.records.push(Record {
            cycle: 0,
            time_s: 0.0,
            move_no: 0,
            k: 0,
            r: 0.0,
            mk: program.start,
            vel: [0.0; 6],
            acc: [0.0; 6],
            target: rk0,
            trans_err: 0,
            iter: 0,
            dev_mm: 0.0,
            dev_deg: 0.0,
            tcp_speed: 0.0,
            plan_speed: 0.0,
            blend_into: 0,
            compute_ns: 0,
            vtran_ns: 0,
        });
        if let Some(hit) = self.joints.as_ref().and_then(|j| soft_limit(j, &mk0)) {
            return self.stop(0, 0, format!("start axes: {hit}"), start_loc);
        }
        self.st = AxisState::at_rest(mk0, [rk0[3], rk0[4], rk0[5]]);
        let mut pose = frame_of(&rk0);
        // The move planned by the look-ahead, and its first cycles run in the window.
        let mut pending: Option<(Planned, u32)> = None;
        for (i, mv) in program.moves.iter().enumerate() {
            let no = i + 1;
            let (planned, b_in) = match pending.take() {
                Some(p) => p,
                None => {
                    let from = Origin {
                        st: &self.st,
                        pose: &pose,
                    };
                    match plan(
                        &mut self.g,
                        program,
                        mv,
                        &from,
                        &self.limits,
                        self.joints.as_ref(),
                        opts,
                    ) {
                        Ok(p) => (p, 0),
                        Err(msg) => {
                            let c = self.cycle + 1;
                            return self.stop(
                                no,
                                c,
                                format!("{msg} (planning, before cycle {c})"),
                                mv.loc.clone(),
                            );
                        }
                    }
                }
            };
            let n = planned.cycles();
            let (kind, len) = match &planned {
                Planned::Cp(c) => (
                    format!(
                        "{}/{}",
                        mv.kind.type_name(),
                        crate::program::ori_name(c.mv.ori)
                    ),
                    length(&c.mv),
                ),
                Planned::Ptp(_) => ("ptp".to_string(), 0.0),
            };
            let is_ptp = matches!(planned, Planned::Ptp(_));
            self.out.moves.push(MoveReport {
                no,
                name: mv.name.clone(),
                kind,
                loc: mv.loc.clone(),
                first: self.out.records.len(),
                cycles: 0,
                planned: n - b_in,
                blend_in: b_in,
                length_mm: len,
                approx: mv.approx.map(|a| a.describe(is_ptp)),
                applied: Applied::ExactStop,
                var: match &planned {
                    Planned::Cp(c) if c.cp_vel == CpVel::Var => {
                        let law = &c.mv.law;
                        // No table: the programmed speed held, its time law is the plan.
                        let (reduction, planned_s, attempts) = match &c.var {
                            Some(v) => (v.reduction.clone(), v.duration, v.attempts),
                            None => (None, law.duration, 1),
                        };
                        Some(VarReport {
                            reduction,
                            planned_s,
                            attempts,
                            r_limits: (law.vel_max, law.acc, law.dec),
                            fixed_s: law.duration,
                            prog_speed_mm_s: law.vel_max * length(&c.mv),
                            plan_ns: c.plan_ns,
                        })
                    }
                    _ => None,
                },
                patch_deg: match &planned {
                    Planned::Cp(c) => crate::var::patch_deviation_deg(&c.mv),
                    Planned::Ptp(_) => 0.0,
                },
            });
            // The look-ahead: plan the next move and the window into it.
            let (mut blend, mut applied) = self.look_ahead(opts, i, &planned, b_in);
            let mut k = b_in + 1;
            loop {
                let b = blend.as_ref().map_or(0, |x| x.b);
                while k <= n - b {
                    if !self.plain_cycle(no, mv, &planned, k, n, progress) {
                        return;
                    }
                    k += 1;
                }
                let Some(bl) = blend else { break };
                // The window's cycles on a copy first; a window that breaks a bound halves.
                match self.dry_run(&planned, &bl) {
                    Ok(()) => {
                        self.virt = virt_start(&planned, &bl, &self.st);
                        for j in 1..=bl.b {
                            if !self.blend_cycle(no, mv, &planned, &bl, j, n, progress) {
                                return;
                            }
                        }
                        if let Applied::Blended { window_s, .. } = &mut applied {
                            *window_s = bl.b as f64 * program.ipo_s;
                        }
                        if let Applied::Blended { dis_mm, pct, .. } = &mut applied {
                            let w = self.window_start(&planned, &bl);
                            if dis_mm.is_some() {
                                *dis_mm = Some(w);
                            } else {
                                *pct = Some(w);
                            }
                        }
                        pending = Some((bl.next.clone(), bl.b));
                        break;
                    }
                    Err(why) => {
                        let b2 = bl.b / 2;
                        if b2 == 0 {
                            applied = Applied::Ignored(format!("look-ahead: {why}"));
                            blend = None;
                        } else {
                            if let Applied::Blended { reduced, .. } = &mut applied {
                                *reduced = Some(format!("window halved by the look-ahead: {why}"));
                            }
                            blend = Some(Blend {
                                b: b2,
                                ..bl.clone()
                            });
                        }
                    }
                }
            }
            if let Some(m) = self.out.moves.last_mut() {
                m.applied = applied;
            }
            if pending.is_none() {
                // The next move starts at the TCP of the axes reached.
                match tcp_rk(&mut self.g, &self.st.mk, &self.st.oat) {
                    Ok(rk) => pose = frame_of(&rk),
                    Err(e) => {
                        let c = self.cycle;
                        return self.stop(
                            no,
                            c,
                            format!("end of move: VTRAN failed, {e}"),
                            mv.loc.clone(),
                        );
                    }
                }
            } else if let Planned::Cp(c) = &planned {
                pose = c.mv.end();
            }
        }
    }

    /// One cycle of a move alone; `false` when the run stops there.
    fn plain_cycle(
        &mut self,
        no: usize,
        mv: &Move,
        planned: &Planned,
        k: u32,
        n: u32,
        progress: &mut dyn FnMut(Progress),
    ) -> bool {
        self.cycle += 1;
        let g = &mut self.g;
        let t0 = Instant::now();
        let step: Step = match planned {
            Planned::Cp(c) => cp_step_at(g, &c.mv, c.r(k), &mut self.st, &self.limits),
            Planned::Ptp(p) => ptp_step(g, p, k, &mut self.st, &self.limits),
        };
        let compute_ns = t0.elapsed().as_nanos() as u64;
        let dev = match (planned, step.cycle.trans_err) {
            (Planned::Cp(m), 0) => {
                cp_deviation(g, &m.mv, &step.cycle).unwrap_or((f64::NAN, f64::NAN))
            }
            _ => (0.0, 0.0),
        };
        let plan = plan_speed(planned, k);
        self.record(
            no,
            mv,
            planned,
            k,
            n,
            step,
            dev,
            (0, plan),
            compute_ns,
            progress,
        )
    }

    /// Records a cycle, checks the software limit switches; `false` when the run stops.
    #[allow(clippy::too_many_arguments)]
    fn record(
        &mut self,
        no: usize,
        mv: &Move,
        planned: &Planned,
        k: u32,
        n: u32,
        step: Step,
        (dev_mm, dev_deg): (f64, f64),
        (blend_into, plan_speed): (usize, f64),
        compute_ns: u64,
        progress: &mut dyn FnMut(Progress),
    ) -> bool {
        let ipo = self.program.ipo_s;
        let cycle = self.cycle;
        let c: Cycle = step.cycle;
        let mut scratch = [0.0; 20];
        scratch[RK_O..=RK_T].copy_from_slice(&c.target[3..6]);
        let t1 = Instant::now();
        let _ = self.g.vtran(&c.mk, &mut scratch);
        let vtran_ns = t1.elapsed().as_nanos() as u64;
        let prev = self.out.records.last().map_or(c.target, |r| r.target);
        let d = [
            c.target[0] - prev[0],
            c.target[1] - prev[1],
            c.target[2] - prev[2],
        ];
        let tcp_speed = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() / ipo;
        self.out.records.push(Record {
            cycle,
            time_s: cycle as f64 * ipo,
            move_no: no,
            k,
            r: c.r,
            mk: six(&c.mk),
            vel: c.vel,
            acc: c.acc,
            target: c.target,
            trans_err: c.trans_err,
            iter: c.iter,
            dev_mm,
            dev_deg,
            tcp_speed,
            plan_speed,
            blend_into,
            compute_ns,
            vtran_ns,
        });
        if let Some(m) = self.out.moves.last_mut() {
            m.cycles += 1;
        }
        progress(Progress {
            no,
            of: self.program.moves.len(),
            k,
            n,
        });
        if let Some(s) = step.stop {
            let cause = match (planned, s) {
                (
                    Planned::Cp(_),
                    Stop::AxisSpeed { .. } | Stop::AxisAccel { .. } | Stop::AxisJerk { .. },
                ) => near_cause(&self.g, &c.mk),
                _ => None,
            };
            let msg = match cause {
                Some(cause) => format!("{s} at cycle {cycle} ({cause})"),
                None => format!("{s} at cycle {cycle}"),
            };
            self.stop(no, cycle, msg, mv.loc.clone());
            return false;
        }
        if let Some(hit) = self.joints.as_ref().and_then(|j| soft_limit(j, &c.mk)) {
            self.stop(no, cycle, format!("{hit} at cycle {cycle}"), mv.loc.clone());
            return false;
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::limits::ptp_target;
    use crate::program::{parse_program, MoveKind};

    fn run_text(text: &str, md: &MachineData) -> Run {
        let p = parse_program(text, "t.toml").unwrap_or_else(|e| panic!("{}", e[0]));
        run(&p, md, &mut |_| {}).unwrap()
    }

    #[test]
    fn a_cp_move_over_an_axis_jerk_limit_stops_the_scurve_run_and_not_the_trapezoid() {
        let mut md = rho3_md::piap120();
        md.dynamics.jerk_deg_s3 = Some([JERK_TEST; 6]);
        let mut p = crate::press_tending();
        let trap = run(&p, &md, &mut |_| {}).unwrap();
        assert!(trap.stop.is_none(), "{:?}", trap.stop);
        p.profile = rho3_t35::timelaw::Profile::SCurve;
        let r = run(&p, &md, &mut |_| {}).unwrap();
        let s = r
            .stop
            .as_ref()
            .expect("the S-curve run must stop at the jerk limit");
        assert!(
            s.message.starts_with("axis jerk exceeded A"),
            "{}",
            s.message
        );
        let tail = format!(" deg/s³ > {JERK_TEST} deg/s³ at cycle {}", s.cycle);
        assert!(s.message.contains(&tail), "{}", s.message);
        assert!(
            !matches!(p.moves[s.move_no - 1].kind, MoveKind::Ptp { .. }),
            "stopped in a PTP move: {}",
            s.message
        );
        // The value named is the finite difference of the recorded accelerations, and no
        // cycle before the stopping one was over the limit.
        let n = r.records.len();
        assert_eq!(r.records[n - 1].cycle, s.cycle);
        assert_eq!(r.records[n - 1].blend_into, 0, "{}", s.message);
        let axis: usize = s.message["axis jerk exceeded A".len()..][..1]
            .parse()
            .unwrap();
        let jerk = |i: usize, a: usize| (r.records[i].acc[a] - r.records[i - 1].acc[a]) / r.ipo_s;
        let value = jerk(n - 1, axis - 1).abs();
        assert!(
            s.message.contains(&format!("A{axis}: {value:.1} deg/s³")),
            "{} vs {value}",
            s.message
        );
        for i in 1..n - 1 {
            for a in 0..6 {
                assert!(
                    jerk(i, a).abs() <= JERK_TEST * (1.0 + 1e-9),
                    "cycle {i} A{}",
                    a + 1
                );
            }
        }
    }

    /// A deliberately small axis jerk limit (deg/s³): the press-tending CP moves exceed it.
    const JERK_TEST: f64 = 300.0;

    #[test]
    fn the_default_program_runs_cleanly_within_1e_6_mm() {
        let r = run(&crate::press_tending(), &rho3_md::piap120(), &mut |_| {}).unwrap();
        assert!(r.stop.is_none(), "{:?}", r.stop);
        assert_eq!(r.moves.len(), crate::press_tending().moves.len());
        let cp: Vec<&Record> = r.records.iter().filter(|x| x.iter > 0).collect();
        assert!(cp.len() > 500);
        for x in &r.records {
            assert!(x.dev_mm <= 1e-6, "cycle {}: {} mm", x.cycle, x.dev_mm);
            assert!(x.dev_deg <= 1e-6, "cycle {}: {} deg", x.cycle, x.dev_deg);
            assert_eq!(x.trans_err, 0);
            for i in 0..6 {
                assert!(x.vel[i].abs() <= r.limits.vel[i] && x.acc[i].abs() <= r.limits.acc[i]);
            }
        }
        // Cycle numbers and times are continuous; every move ends at rest.
        for (i, x) in r.records.iter().enumerate() {
            assert_eq!(x.cycle as usize, i);
        }
        for m in &r.moves {
            assert_eq!(m.cycles, m.planned);
            assert_eq!(r.move_records(m.no).last().unwrap().r, 1.0);
        }
        // Long moves with orientation changes, as the issue asks.
        assert!(r
            .moves
            .iter()
            .any(|m| m.kind.starts_with("circ") && m.length_mm > 1500.0));
        assert!(r.moves.iter().filter(|m| m.kind == "ptp").count() >= 2);
    }

    const START: &str =
        "[program]\nname = \"t\"\n[start]\naxes_deg = [0.0, 0.0, 0.0, -90.0, 90.0, 0.0]\n";

    #[test]
    fn a_speed_limit_stops_the_run_naming_the_axis_and_keeps_the_data() {
        let mut md = rho3_md::piap120();
        md.dynamics.speed_deg_s = Some([30.0, 115.0, 120.0, 280.0, 250.0, 350.0]);
        let text = format!(
            "{START}[[move]]\ntype = \"lin\"\nto = [1200.0, 600.0, 1000.0, 30.0, 10.0, 180.0]\nspeed_mm_s = 1500\n"
        );
        let r = run_text(&text, &md);
        let s = r.stop.as_ref().expect("must stop");
        assert!(
            s.message.starts_with("axis speed exceeded A1: "),
            "{}",
            s.message
        );
        assert!(
            s.message
                .ends_with(&format!("deg/s > 30 deg/s at cycle {}", s.cycle)),
            "{}",
            s.message
        );
        assert_eq!(r.records.last().unwrap().cycle, s.cycle);
        assert_eq!(s.loc.line, 5);
        assert!(r.records.len() > 2, "cycles before the stop are kept");
        assert!(r.records[..r.records.len() - 1]
            .iter()
            .all(|x| x.vel[0].abs() <= 30.0));
    }

    #[test]
    fn a_failure_mid_path_keeps_the_data_up_to_it() {
        // Start, auxiliary and end are reachable; the arc between bulges out of reach.
        let text = format!(
            "{START}[[move]]\ntype = \"ptp\"\npose = [1800.0, -600.0, 500.0, 90.0, 0.0, 180.0]\n\
             [[move]]\ntype = \"circ\"\nvia = [1800.0, 600.0, 500.0]\nto = [1700.0, 0.0, 500.0, 90.0, 0.0, 180.0]\nori = \"constant\"\nspeed_mm_s = 500\n"
        );
        let mut md = rho3_md::piap120();
        md.dynamics.speed_deg_s = Some([1e6; 6]);
        md.dynamics.accel_deg_s2 = Some([1e9; 6]);
        let r = run_text(&text, &md);
        let s = r.stop.as_ref().expect("must stop");
        assert!(
            s.message.starts_with("transformation failed: TRANS_ERR 2"),
            "{}",
            s.message
        );
        assert_eq!(s.move_no, 2);
        let last = r.records.last().unwrap();
        assert_eq!((last.trans_err, last.move_no), (2, 2));
        let m2 = &r.moves[1];
        assert!(
            m2.cycles > 5 && m2.cycles < m2.planned,
            "{} of {}",
            m2.cycles,
            m2.planned
        );
        assert!(r.move_records(2)[..m2.cycles as usize - 1]
            .iter()
            .all(|x| x.trans_err == 0));
    }

    #[test]
    fn a_move_that_cannot_be_planned_stops_before_its_first_cycle() {
        let text = format!(
            "{START}[[move]]\ntype = \"circ\"\nvia = [0.0, 1430.0, 1311.0000001]\nto = [0.0, 1430.0, 1311.0, 90.0, 0.0, 180.0]\n"
        );
        let r = run_text(&text, &rho3_md::piap120());
        let s = r.stop.as_ref().unwrap();
        assert!(
            s.message
                .starts_with("CIRC: two of start, auxiliary and end point coincide"),
            "{}",
            s.message
        );
        assert_eq!(r.records.len(), 1);
        assert_eq!(s.to_string(), format!("t.toml:5:1: move 1: {}", s.message));
    }

    fn with_joints(min: [f64; 6], max: [f64; 6]) -> MachineData {
        let mut md = rho3_md::piap120();
        md.joints = Some(Joints {
            min_deg: min,
            max_deg: max,
        });
        md
    }

    #[test]
    fn a_ptp_outside_the_software_limits_stops_before_moving() {
        let md = with_joints([-170.0; 6], [170.0; 6]);
        let text = format!(
            "{START}[[move]]\ntype = \"ptp\"\naxes_deg = [175.0, 0.0, 0.0, -90.0, 90.0, 0.0]\n"
        );
        let r = run_text(&text, &md);
        let s = r.stop.as_ref().expect("must stop");
        assert_eq!(
            s.message,
            "the PTP target axes are outside [joints]: software limit switch A1: 175.0° > 170.0° (planning, before cycle 1)"
        );
        assert!(r.is_empty());
        // Without [joints] it runs (the transformation knows no ranges).
        assert!(run_text(&text, &rho3_md::piap120()).stop.is_none());
    }

    #[test]
    fn a_cp_move_stops_at_the_cycle_an_axis_passes_its_switch() {
        // The line passes the robot's foot closer than its ends: A3 peaks mid-path.
        let text = format!(
            "{START}[[move]]\ntype = \"ptp\"\npose = [1500.0, -900.0, 1000.0, 90.0, 0.0, 180.0]\n\
             [[move]]\ntype = \"lin\"\nto = [1500.0, 900.0, 1000.0, 90.0, 0.0, 180.0]\nspeed_mm_s = 500\n"
        );
        let free = run_text(&text, &rho3_md::piap120());
        assert!(free.stop.is_none(), "{:?}", free.stop);
        let lin = free.move_records(2);
        let a3: Vec<f64> = lin.iter().map(|x| x.mk[2]).collect();
        let (lo, hi) = a3
            .iter()
            .fold((f64::MAX, f64::MIN), |m, &v| (m.0.min(v), m.1.max(v)));
        let ends = a3[0].abs().max(a3[a3.len() - 1].abs());
        // A range that holds both ends and the start but not the middle of the line.
        let (mut min, mut max) = ([-350.0; 6], [350.0; 6]);
        if hi - a3[a3.len() - 1] > a3[a3.len() - 1] - lo {
            max[2] = 0.5 * (hi + a3[0].max(a3[a3.len() - 1]));
        } else {
            min[2] = 0.5 * (lo + a3[0].min(a3[a3.len() - 1]));
        }
        assert!(ends < 350.0);
        let r = run_text(&text, &with_joints(min, max));
        let s = r.stop.as_ref().expect("must stop");
        let last = r.records.last().unwrap();
        assert_eq!((s.move_no, s.cycle, last.cycle), (2, last.cycle, s.cycle));
        let (sign, lim) = if max[2] < 350.0 {
            (">", max[2])
        } else {
            ("<", min[2])
        };
        assert_eq!(
            s.message,
            format!(
                "software limit switch A3: {:.1}° {sign} {lim:.1}° at cycle {}",
                last.mk[2], s.cycle
            )
        );
        // Every cycle before it is inside, and is the free run's.
        for (a, b) in r.records[..r.records.len() - 1].iter().zip(&free.records) {
            assert!(a.mk[2] >= min[2] && a.mk[2] <= max[2], "cycle {}", a.cycle);
            assert_eq!(a.mk, b.mk, "cycle {}", a.cycle);
        }
    }

    #[test]
    fn an_unreachable_lin_target_stops_before_moving_with_the_cause() {
        let text = format!(
            "{START}[[move]]\ntype = \"lin\"\nto = [3500.0, 0.0, 1000.0, 90.0, 0.0, 180.0]\n"
        );
        let r = run_text(&text, &rho3_md::piap120());
        let s = r.stop.as_ref().unwrap();
        assert!(
            s.message.starts_with("target out of reach (TRANS_ERR 2: "),
            "{}",
            s.message
        );
        assert!(
            s.message.ends_with("(planning, before cycle 1)"),
            "{}",
            s.message
        );
        assert!(r.is_empty());
        assert_eq!(s.to_string(), format!("t.toml:5:1: move 1: {}", s.message));
    }

    #[test]
    fn a_ptp_pose_with_no_solution_inside_names_the_axis() {
        let md = with_joints(
            [-5.0, -170.0, -170.0, -350.0, -130.0, -350.0],
            [5.0, 170.0, 170.0, 350.0, 130.0, 350.0],
        );
        let text = format!(
            "{START}[[move]]\ntype = \"ptp\"\npose = [1500.0, 900.0, 1000.0, 90.0, 0.0, 180.0]\n"
        );
        let r = run_text(&text, &md);
        let s = r.stop.as_ref().unwrap();
        assert!(
            s.message.starts_with(
                "no solution of the PTP target pose lies inside [joints]: the nearest has software limit switch A1: "
            ),
            "{}",
            s.message
        );
        assert!(r.is_empty());
        // Pinned: the run ends on the pinned configuration's solution nearest the start.
        let wide = with_joints([-350.0; 6], [350.0; 6]);
        let mut g = TTRAFO_GLOBAL::zeroed();
        wide.init_slot(&mut g).unwrap();
        let pose = [1500.0, 900.0, 1000.0, 90.0, 0.0, 180.0];
        let start = realfeld(&[0.0, 0.0, 0.0, -90.0, 90.0, 0.0]);
        for label in ["front,up,pos", "front,down,neg", "back,up,pos"] {
            let pin = crate::limits::Pin {
                cfg: Some((label.parse().unwrap(), false)),
                turn: None,
            };
            let text = text.replace("180.0]\n", &format!("180.0]\ncfg = \"{label}\"\n"));
            let r = run_text(&text, &wide);
            match ptp_target(&g, &start, &pose, wide.joints.as_ref(), &pin) {
                Ok(want) => {
                    assert!(r.stop.is_none(), "{label}: {:?}", r.stop);
                    let got = r.records.last().unwrap().mk;
                    for i in 0..6 {
                        assert!(
                            (got[i] - want[i]).abs() < 1e-9,
                            "{label} A{}: {} vs {}",
                            i + 1,
                            got[i],
                            want[i]
                        );
                    }
                }
                Err(e) => {
                    let s = r.stop.as_ref().expect("must stop");
                    assert!(
                        s.message.starts_with(&e.to_string()),
                        "{label}: {}",
                        s.message
                    );
                }
            }
        }
    }

    #[test]
    fn the_same_program_twice_gives_the_same_records() {
        let md = rho3_md::piap120();
        let p = crate::press_tending();
        let strip = |r: Run| {
            r.records
                .into_iter()
                .map(|mut x| {
                    x.compute_ns = 0;
                    x.vtran_ns = 0;
                    x
                })
                .collect::<Vec<_>>()
        };
        let a = strip(run(&p, &md, &mut |_| {}).unwrap());
        let b = strip(run(&p, &md, &mut |_| {}).unwrap());
        assert!(a == b);
    }
}
