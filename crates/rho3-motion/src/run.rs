//! Runs a program IPO cycle by IPO cycle on one kinematics slot, recording every cycle.
//!
//! Each move is planned from where the previous one ended (its last cycle's axes and their
//! TCP), then its cycles run through [`cp_step`] or [`ptp_step`]. The run stops at the first
//! cycle that breaks an axis limit or whose transformation fails, or at a move that cannot
//! be planned; everything up to there is kept, the stopping cycle included (marked by its
//! `TRANS_ERR` or by the stop message).

use std::time::Instant;

use rho3_md::{Loc, MachineData, MdError};
use rho3_t35::consts::{DEG_TO_RAD, RK_O, RK_T};
use rho3_t35::cp::{
    cp_deviation, cp_step, ptp_step, AxisLimits, AxisState, CpLimits, CpMove, Cycle, PlanError,
    PtpMove, Step,
};
use rho3_t35::df_lin::Ori;
use rho3_t35::frame::{Frame, Vec3};
use rho3_t35::{TransErr, REALFELD, TTRAFO_GLOBAL};

use crate::program::{Move, MoveKind, Program, PtpTarget};

/// One IPO cycle of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Record {
    /// Cycle number from the program's start (0: the start itself).
    pub cycle: u32,
    /// Time (s): `cycle · Δt`.
    pub time_s: f64,
    /// The move, 1-based (0: the start record).
    pub move_no: usize,
    /// The sample of the move (1..=N; 0 for the start record).
    pub k: u32,
    /// The path parameter r.
    pub r: f64,
    /// Commanded axes MK1..MK6 (deg).
    pub mk: [f64; 6],
    /// Axis speeds (deg/s).
    pub vel: [f64; 6],
    /// Axis accelerations (deg/s²).
    pub acc: [f64; 6],
    /// The target pose (PTP: the TCP of the axes) X, Y, Z (mm), O, A, T (deg).
    pub target: [f64; 6],
    /// `TRANS_ERR` of the cycle.
    pub trans_err: i16,
    /// IK iterations (0 for PTP).
    pub iter: i16,
    /// Path deviation (mm): the TCP of VTRANP35(MK) against the target.
    pub dev_mm: f64,
    /// Orientation deviation (deg); 0 for PTP and `joint`.
    pub dev_deg: f64,
    /// TCP speed along the target path (mm/s), by backward difference.
    pub tcp_speed: f64,
    /// Wall time of the step (DF + RTRANP35 + axis checks; PTP: interpolation + VTRANP35),
    /// ns. Not deterministic, so not part of the CSV.
    pub compute_ns: u64,
    /// Wall time of one VTRANP35 call on the same axes, ns, measured right after the step.
    pub vtran_ns: u64,
}

/// What one move did.
#[derive(Clone, Debug, PartialEq)]
pub struct MoveReport {
    /// 1-based.
    pub no: usize,
    /// Its name.
    pub name: String,
    /// `ptp`, `lin` or `circ`, with the orientation mode for CP moves (`lin/var`).
    pub kind: String,
    /// Where it is in the program.
    pub loc: Loc,
    /// Index in [`Run::records`] of its first cycle.
    pub first: usize,
    /// Cycles run (N when complete).
    pub cycles: u32,
    /// Cycles planned, N.
    pub planned: u32,
    /// Path length of a CP move (mm); 0 for PTP.
    pub length_mm: f64,
}

/// Why a run stopped early: `FILE:LINE:COL: move N: MESSAGE`.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{loc}: move {move_no}: {message}")]
pub struct RunStop {
    /// The move, 1-based.
    pub move_no: usize,
    /// The cycle (from the program's start) it stopped at; for a planning failure, the
    /// cycle it would have started at.
    pub cycle: u32,
    /// The controller-style message, ending in "at cycle N".
    pub message: String,
    /// The move's place in the program.
    pub loc: Loc,
}

/// A finished (or stopped) run.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// The program's name.
    pub program: String,
    /// The IPO cycle (s).
    pub ipo_s: f64,
    /// The axis limits the run checked.
    pub limits: AxisLimits,
    /// Every cycle, the start (cycle 0) first.
    pub records: Vec<Record>,
    /// Every move that was planned.
    pub moves: Vec<MoveReport>,
    /// Why it stopped early, if it did.
    pub stop: Option<RunStop>,
}

/// The progress of a run, for a progress bar: move `no` of `of`, cycle `k` of `n`.
#[derive(Clone, Copy, Debug)]
pub struct Progress {
    /// Move, 1-based.
    pub no: usize,
    /// Moves in the program.
    pub of: usize,
    /// Cycles done in the move.
    pub k: u32,
    /// Cycles of the move.
    pub n: u32,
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

/// Why a move cannot be planned.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlanFailure {
    /// The core's planner refused the move.
    #[error("{}", plan_text(.0))]
    Plan(PlanError),
    /// The PTP target pose has no solution from the axes reached.
    #[error("the PTP target pose has no solution: {0}")]
    PtpPose(TransErr),
}

/// The core's planning message, with a goal pose's code said once.
fn plan_text(e: &PlanError) -> String {
    match e {
        PlanError::Goal(t) => format!("the target pose has no solution: {t}"),
        other => other.to_string(),
    }
}

/// A planned move of either kind.
enum Planned {
    Cp(Box<CpMove>),
    Ptp(Box<PtpMove>),
}

/// Runs `program` on `md` (installed into a fresh slot). `progress` is called after every
/// cycle. Fails only when the core rejects the machine data.
pub fn run(
    program: &Program,
    md: &MachineData,
    progress: &mut dyn FnMut(Progress),
) -> Result<Run, MdError> {
    let mut slot = TTRAFO_GLOBAL::zeroed();
    md.init_slot(&mut slot)?;
    let limits = md.dynamics.axis_limits();
    let g = &mut slot;
    let ipo = program.ipo_s;
    let mut out = Run {
        program: program.name.clone(),
        ipo_s: ipo,
        limits,
        records: Vec::new(),
        moves: Vec::new(),
        stop: None,
    };
    let start_loc = Loc::file_only(&program.file);
    let mk0 = realfeld(&program.start);
    let rk0 = match tcp_rk(g, &mk0, &[0.0; 3]) {
        Ok(rk) => rk,
        Err(e) => {
            out.stop = Some(RunStop {
                move_no: 0,
                cycle: 0,
                message: format!("start axes: {e}"),
                loc: start_loc,
            });
            return Ok(out);
        }
    };
    out.records.push(Record {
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
        compute_ns: 0,
        vtran_ns: 0,
    });
    let mut st = AxisState::at_rest(mk0, [rk0[3], rk0[4], rk0[5]]);
    let mut pose = frame_of(&rk0);
    let mut cycle: u32 = 0;
    for (i, mv) in program.moves.iter().enumerate() {
        let no = i + 1;
        let planned = match plan(g, program, mv, &st, &pose, &limits) {
            Ok(p) => p,
            Err(msg) => {
                out.stop = Some(RunStop {
                    move_no: no,
                    cycle: cycle + 1,
                    message: format!("{msg} (planning, before cycle {})", cycle + 1),
                    loc: mv.loc.clone(),
                });
                return Ok(out);
            }
        };
        let (n, kind, length) = match &planned {
            Planned::Cp(c) => {
                let len = match &c.geom {
                    rho3_t35::cp::Geometry::Lin(p) => p.length(),
                    rho3_t35::cp::Geometry::Circ(p) => p.length(),
                };
                let kind = format!(
                    "{}/{}",
                    mv.kind.type_name(),
                    crate::program::ori_name(c.ori)
                );
                (c.law.cycles, kind, len)
            }
            Planned::Ptp(p) => (p.law.cycles, "ptp".to_string(), 0.0),
        };
        out.moves.push(MoveReport {
            no,
            name: mv.name.clone(),
            kind,
            loc: mv.loc.clone(),
            first: out.records.len(),
            cycles: 0,
            planned: n,
            length_mm: length,
        });
        for k in 1..=n {
            cycle += 1;
            let t0 = Instant::now();
            let step: Step = match &planned {
                Planned::Cp(c) => cp_step(g, c, k, &mut st, &limits),
                Planned::Ptp(p) => ptp_step(g, p, k, &mut st, &limits),
            };
            let compute_ns = t0.elapsed().as_nanos() as u64;
            let c: Cycle = step.cycle;
            let mut scratch = [0.0; 20];
            scratch[RK_O..=RK_T].copy_from_slice(&c.target[3..6]);
            let t1 = Instant::now();
            let _ = g.vtran(&c.mk, &mut scratch);
            let vtran_ns = t1.elapsed().as_nanos() as u64;
            let (dev_mm, dev_deg) = match (&planned, c.trans_err) {
                (Planned::Cp(m), 0) => cp_deviation(g, m, &c).unwrap_or((f64::NAN, f64::NAN)),
                _ => (0.0, 0.0),
            };
            let prev = out.records.last().map_or(c.target, |r| r.target);
            let d = [
                c.target[0] - prev[0],
                c.target[1] - prev[1],
                c.target[2] - prev[2],
            ];
            let tcp_speed = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() / ipo;
            out.records.push(Record {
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
                compute_ns,
                vtran_ns,
            });
            if let Some(m) = out.moves.last_mut() {
                m.cycles = k;
            }
            progress(Progress {
                no,
                of: program.moves.len(),
                k,
                n,
            });
            if let Some(s) = step.stop {
                out.stop = Some(RunStop {
                    move_no: no,
                    cycle,
                    message: format!("{s} at cycle {cycle}"),
                    loc: mv.loc.clone(),
                });
                return Ok(out);
            }
        }
        // The next move starts at the TCP of the axes reached.
        match tcp_rk(g, &st.mk, &st.oat) {
            Ok(rk) => pose = frame_of(&rk),
            Err(e) => {
                out.stop = Some(RunStop {
                    move_no: no,
                    cycle,
                    message: format!("end of move: VTRAN failed, {e}"),
                    loc: mv.loc.clone(),
                });
                return Ok(out);
            }
        }
    }
    Ok(out)
}

/// Plans move `mv` from the state reached; the message on failure.
fn plan(
    g: &mut TTRAFO_GLOBAL,
    program: &Program,
    mv: &Move,
    st: &AxisState,
    pose: &Frame,
    axis: &AxisLimits,
) -> Result<Planned, PlanFailure> {
    let ipo = program.ipo_s;
    let plan_err = PlanFailure::Plan;
    // LIN (no via point) and CIRC.
    let plan_cp =
        |g: &mut TTRAFO_GLOBAL, via: Option<&Vec3>, to: &[f64; 6], ori: Ori, lim: &CpLimits| {
            let t2 = frame_of(to);
            CpMove::plan(
                g,
                &st.mk,
                pose,
                via,
                &t2,
                ori,
                lim,
                axis,
                program.profile,
                mv.override_pct,
                ipo,
            )
            .map(|c| Planned::Cp(Box::new(c)))
            .map_err(plan_err)
        };
    match &mv.kind {
        MoveKind::Ptp {
            target,
            speed_pct,
            accel_pct,
        } => {
            let to = match target {
                PtpTarget::Axes(a) => {
                    let mut to = st.mk;
                    to[..6].copy_from_slice(a);
                    to
                }
                PtpTarget::Pose(p) => {
                    let mut to = st.mk;
                    let rk = realfeld(p);
                    g.rtran(&rk, &mut to).map_err(PlanFailure::PtpPose)?;
                    to
                }
            };
            let vel_pct = speed_pct * mv.override_pct / 100.0;
            PtpMove::plan(&st.mk, &to, axis, vel_pct, *accel_pct, program.profile, ipo)
                .map(|p| Planned::Ptp(Box::new(p)))
                .map_err(plan_err)
        }
        MoveKind::Lin { to, ori, lim } => plan_cp(g, None, to, *ori, lim),
        MoveKind::Circ { via, to, ori, lim } => plan_cp(g, Some(via), to, *ori, lim),
    }
}

impl Run {
    /// The records of move `no` (1-based).
    pub fn move_records(&self, no: usize) -> &[Record] {
        match self.moves.get(no.wrapping_sub(1)) {
            Some(m) => &self.records[m.first..m.first + m.cycles as usize],
            None => &[],
        }
    }

    /// `true` when no cycle ran (the start record only): a stop before the first cycle.
    pub fn is_empty(&self) -> bool {
        self.records.len() < 2
    }

    /// Total program time run (s).
    pub fn duration_s(&self) -> f64 {
        self.records.last().map_or(0.0, |r| r.time_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::program::parse_program;

    fn run_text(text: &str, md: &MachineData) -> Run {
        let p = parse_program(text, "t.toml").unwrap_or_else(|e| panic!("{}", e[0]));
        run(&p, md, &mut |_| {}).unwrap()
    }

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
