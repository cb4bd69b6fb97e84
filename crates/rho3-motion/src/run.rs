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

use std::time::Instant;

use rho3_md::{Joints, Loc, MachineData, MdError};
use rho3_t35::blend::{
    cp_blend_step, cp_blend_target, frame_deviation, mixed_blend_step, ptp_blend_step,
};
use rho3_t35::consts::{DEG_TO_RAD, RK_O, RK_T};
use rho3_t35::cp::{
    cp_deviation, cp_step, ptp_step, AxisLimits, AxisState, CpLimits, CpMove, Cycle, PlanError,
    PtpMove, Step, Stop,
};
use rho3_t35::df_lin::Ori;
use rho3_t35::frame::{Frame, Vec3};
use rho3_t35::geom::{norm, sub};
use rho3_t35::{TransErr, REALFELD, TTRAFO_GLOBAL};

use crate::approx::Applied;
use crate::limits::{
    check_end, near_cause, ptp_target, soft_limit, LimitHit, ReachError, TargetError,
};
use crate::lookahead::{cp_window, length, mixed_window, ptp_window, Window, WindowBounds};
use crate::program::{Move, MoveKind, Program, PtpTarget};

/// One IPO cycle of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Record {
    /// Cycle number from the program's start (0: the start itself).
    pub cycle: u32,
    /// Time (s): `cycle · Δt`.
    pub time_s: f64,
    /// The move, 1-based (0: the start record). A cycle of a blend window belongs to the
    /// outgoing move.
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
    /// In a blend window: the incoming move (1-based); 0 outside one.
    pub blend_into: usize,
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
    /// Cycles run and recorded as this move's (its own and its outgoing blend window).
    pub cycles: u32,
    /// Cycles planned for this move's records: N, less the first `blend_in` cycles, which
    /// the previous move's blend window records.
    pub planned: u32,
    /// Its first cycles that ran blended with the previous move.
    pub blend_in: u32,
    /// Path length of a CP move (mm); 0 for PTP.
    pub length_mm: f64,
    /// The approximation the program asks for at its end point, as the summary shows it.
    pub approx: Option<String>,
    /// What the run did with it.
    pub applied: Applied,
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
    /// The software limit switches the run checked (`[joints]`), if any.
    pub joints: Option<Joints>,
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

/// How to run a program.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunOptions {
    /// Exact stops everywhere: every requested approximation is reported and ignored
    /// (`rho3 run --no-approx`).
    pub no_approx: bool,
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

/// Why a move cannot be planned, or must not start.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlanFailure {
    /// The core's planner refused the move.
    #[error("{}", plan_text(.0))]
    Plan(PlanError),
    /// No PTP target: no solution, none in the pinned configuration, none inside `[joints]`.
    #[error(transparent)]
    Target(TargetError),
    /// The PTP target axes are outside `[joints]`.
    #[error("the PTP target axes are outside [joints]: {0}")]
    AxesOutside(LimitHit),
    /// The CP move's end pose fails the reach check.
    #[error(transparent)]
    Reach(ReachError),
}

/// The core's planning message, with a goal pose's code said once.
fn plan_text(e: &PlanError) -> String {
    match e {
        PlanError::Goal(t) => format!("the target pose has no solution: {t}"),
        other => other.to_string(),
    }
}

/// A planned move of either kind.
#[derive(Clone, Copy, Debug)]
enum Planned {
    Cp(CpMove),
    Ptp(PtpMove),
}

impl Planned {
    fn cycles(&self) -> u32 {
        match self {
            Planned::Cp(c) => c.law.cycles,
            Planned::Ptp(p) => p.law.cycles,
        }
    }
}

/// A blend of the current move into the next, decided by the look-ahead.
#[derive(Clone, Copy, Debug)]
struct Blend {
    next: Planned,
    /// The programmed corner (CP pairs).
    corner: Frame,
    /// Window cycles.
    b: u32,
    /// The corner's state (axes and O, A, T): where a PTP → CP blend's CP axes start.
    corner_st: AxisState,
}

/// Where a move is planned from: the axes (and O, A, T) reached or the corner's, and the
/// TCP pose.
struct Origin<'a> {
    st: &'a AxisState,
    pose: &'a Frame,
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
                        crate::program::ori_name(c.ori)
                    ),
                    length(c),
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
                        pending = Some((bl.next, bl.b));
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
                            blend = Some(Blend { b: b2, ..bl });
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
                pose = c.end();
            }
        }
    }

    /// The outgoing move's path left (mm) or travel left (percent of half) at the start of
    /// the window.
    fn window_start(&self, planned: &Planned, bl: &Blend) -> f64 {
        match planned {
            Planned::Cp(c) => length(c) * (1.0 - c.law.r_sample(c.law.cycles - bl.b)),
            Planned::Ptp(p) => 200.0 * (1.0 - p.law.r_sample(p.law.cycles - bl.b)),
        }
    }

    /// Plans the blend of move `i` (planned, `b_in` cycles blended in) into move `i + 1`, or
    /// says why there is none.
    fn look_ahead(
        &mut self,
        opts: &RunOptions,
        i: usize,
        cur: &Planned,
        b_in: u32,
    ) -> (Option<Blend>, Applied) {
        let program = self.program;
        let mv = &program.moves[i];
        let Some(a) = mv.approx else {
            return (None, Applied::ExactStop);
        };
        if opts.no_approx {
            return (None, Applied::Ignored("--no-approx: exact stop".into()));
        }
        let Some(next_mv) = program.moves.get(i + 1) else {
            return (None, Applied::Ignored("last move: it ends at rest".into()));
        };
        // The next move as planned from the programmed corner.
        let (corner, corner_st) = match cur {
            Planned::Cp(c) => {
                let end = c.end();
                let mut w = self.g;
                let mut st = self.st;
                // The corner's axes: RTRANP35 of the end pose from the axes reached.
                let mut rk: REALFELD = [0.0; 20];
                match crate::limits::pose_rk(&w, &end, &st.oat) {
                    Some(x) => {
                        rk[..6].copy_from_slice(&x);
                        st.oat = [x[3], x[4], x[5]];
                    }
                    None => return (None, Applied::Ignored("the corner has no O, A, T".into())),
                }
                rk[6..].copy_from_slice(&st.mk[6..]);
                if w.rtran(&rk, &mut st.mk).is_err() {
                    return (None, Applied::Ignored("the corner has no solution".into()));
                }
                (end, st)
            }
            Planned::Ptp(p) => {
                let mut w = self.g;
                let mut st = self.st;
                st.mk = p.to;
                match tcp_rk(&mut w, &p.to, &st.oat) {
                    Ok(rk) => {
                        st.oat = [rk[3], rk[4], rk[5]];
                        (frame_of(&rk), st)
                    }
                    Err(_) => return (None, Applied::Ignored("the corner has no TCP".into())),
                }
            }
        };
        let from = Origin {
            st: &corner_st,
            pose: &corner,
        };
        let next = match plan(
            &mut self.g,
            program,
            next_mv,
            &from,
            &self.limits,
            self.joints.as_ref(),
        ) {
            Ok(p) => p,
            Err(e) => {
                return (
                    None,
                    Applied::Ignored(format!("the next move cannot be planned ({e})")),
                )
            }
        };
        let w: Window = match (cur, &next) {
            (Planned::Cp(c1), Planned::Cp(c2)) => {
                if c1.ori == Ori::Joint || c2.ori == Ori::Joint {
                    return (
                        None,
                        Applied::Ignored("`joint` orientation is not blended: exact stop".into()),
                    );
                }
                if !a.has_cp() {
                    return (
                        None,
                        Applied::Ignored("no CP criterion (dis_mm, ori_deg, vel_pct)".into()),
                    );
                }
                cp_window(c1, c2, &corner, &a, b_in)
            }
            (Planned::Ptp(p1), Planned::Ptp(p2)) => match a.ptp_pct {
                Some(pct) => ptp_window(p1, p2, pct, b_in),
                None => return (None, Applied::Ignored("a PTP blends with ptp_pct".into())),
            },
            (Planned::Ptp(p), Planned::Cp(c)) | (Planned::Cp(c), Planned::Ptp(p)) => {
                if c.ori == Ori::Joint {
                    return (
                        None,
                        Applied::Ignored("`joint` orientation is not blended: exact stop".into()),
                    );
                }
                mixed_window(p, c, matches!(cur, Planned::Ptp(_)), &a, b_in)
            }
        };
        if w.cycles == 0 {
            return (
                None,
                Applied::Ignored(
                    w.reduced
                        .unwrap_or_else(|| "no whole cycle fits the criteria".into()),
                ),
            );
        }
        let ptp = matches!(cur, Planned::Ptp(_));
        (
            Some(Blend {
                next,
                corner,
                b: w.cycles,
                corner_st,
            }),
            Applied::Blended {
                window_s: w.cycles as f64 * program.ipo_s,
                dis_mm: (!ptp).then_some(w.at_start),
                pct: ptp.then_some(w.at_start),
                reduced: w.reduced,
            },
        )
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
            Planned::Cp(c) => cp_step(g, c, k, &mut self.st, &self.limits),
            Planned::Ptp(p) => ptp_step(g, p, k, &mut self.st, &self.limits),
        };
        let compute_ns = t0.elapsed().as_nanos() as u64;
        let dev = match (planned, step.cycle.trans_err) {
            (Planned::Cp(m), 0) => cp_deviation(g, m, &step.cycle).unwrap_or((f64::NAN, f64::NAN)),
            _ => (0.0, 0.0),
        };
        self.record(no, mv, planned, k, n, step, dev, 0, compute_ns, progress)
    }

    /// Cycle `j` (1..=b) of the window of `bl`; `false` when the run stops there.
    #[allow(clippy::too_many_arguments)]
    fn blend_cycle(
        &mut self,
        no: usize,
        mv: &Move,
        planned: &Planned,
        bl: &Blend,
        j: u32,
        n: u32,
        progress: &mut dyn FnMut(Progress),
    ) -> bool {
        self.cycle += 1;
        let k = n - bl.b + j;
        let t0 = Instant::now();
        let step = blend_step(
            &mut self.g,
            planned,
            bl,
            k,
            j,
            &mut self.virt,
            &mut self.st,
            &self.limits,
        );
        let compute_ns = t0.elapsed().as_nanos() as u64;
        let dev = match (planned, &bl.next, step.cycle.trans_err) {
            (Planned::Cp(a), Planned::Cp(b), 0) => {
                let t = cp_blend_target(a, step.cycle.r, b, b.law.r_sample(j), &bl.corner);
                frame_deviation(&mut self.g, &t, &step.cycle).unwrap_or((f64::NAN, f64::NAN))
            }
            _ => (0.0, 0.0),
        };
        self.record(
            no,
            mv,
            planned,
            k,
            n,
            step,
            dev,
            no + 1,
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
        blend_into: usize,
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

    /// The window of `bl` from the state reached, on copies: every cycle within the axis
    /// limits (the jerk too under the S-curve), `[joints]` and the window's bounds, and the
    /// incoming move's first [`AFTER_WINDOW`] cycles after it within the axis limits. The
    /// first bound broken, as a message.
    fn dry_run(&self, planned: &Planned, bl: &Blend) -> Result<(), String> {
        let mut g = self.g;
        let mut st = self.st;
        let mut virt = virt_start(planned, bl, &self.st);
        let n = planned.cycles();
        let bounds = match (planned, &bl.next) {
            (Planned::Cp(a), Planned::Cp(b)) => WindowBounds::cp(a, b, &bl.corner, bl.b),
            (Planned::Ptp(a), Planned::Ptp(b)) => WindowBounds::ptp(a, b, bl.b),
            (Planned::Ptp(p), Planned::Cp(c)) => {
                let mut w = g;
                let start = tcp_rk(&mut w, &p.axes(p.law.r_sample(n - bl.b)), &st.oat)
                    .map_err(|e| e.to_string())?;
                let end = c.target(c.law.r_sample(bl.b)).p;
                let d0 = norm(&sub(&[start[0], start[1], start[2]], &bl.corner.p));
                let d1 = norm(&sub(&end, &bl.corner.p));
                WindowBounds::Mixed {
                    corner: bl.corner.p,
                    zone_mm: d0.max(d1),
                }
            }
            (Planned::Cp(c), Planned::Ptp(p)) => {
                let mut w = g;
                let start = c.target(c.law.r_sample(n - bl.b)).p;
                let end = tcp_rk(&mut w, &p.axes(p.law.r_sample(bl.b)), &st.oat)
                    .map_err(|e| e.to_string())?;
                let d0 = norm(&sub(&start, &bl.corner.p));
                let d1 = norm(&sub(&[end[0], end[1], end[2]], &bl.corner.p));
                WindowBounds::Mixed {
                    corner: bl.corner.p,
                    zone_mm: d0.max(d1),
                }
            }
        };
        let mut prev = self
            .out
            .records
            .last()
            .map_or(Frame::IDENTITY, |r| frame_of(&r.target));
        for j in 1..=bl.b {
            let step = blend_step(
                &mut g,
                planned,
                bl,
                n - bl.b + j,
                j,
                &mut virt,
                &mut st,
                &self.limits,
            );
            if let Some(s) = step.stop {
                return Err(s.to_string());
            }
            if let Some(hit) = self
                .joints
                .as_ref()
                .and_then(|jt| soft_limit(jt, &step.cycle.mk))
            {
                return Err(hit.to_string());
            }
            let cur = frame_of(&step.cycle.target);
            if let Some(why) = bounds.check(&prev, &cur, &step.cycle.mk, self.program.ipo_s) {
                return Err(why);
            }
            prev = cur;
        }
        // The incoming move's first cycles after the window, as long as their differences
        // reach back into it: the acceleration two, the S-curve jerk three.
        let after = bl.next.cycles().min(bl.b + AFTER_WINDOW);
        for k in bl.b + 1..=after {
            let step = match &bl.next {
                Planned::Cp(c) => cp_step(&mut g, c, k, &mut st, &self.limits),
                Planned::Ptp(p) => ptp_step(&mut g, p, k, &mut st, &self.limits),
            };
            if let Some(s) = step.stop {
                return Err(format!("after the window: {s}"));
            }
        }
        Ok(())
    }
}

/// Cycles of the incoming move after a window that the dry run also checks: a cycle's third
/// backward difference (its S-curve jerk) reaches three cycles back, into the window.
const AFTER_WINDOW: u32 = 3;

/// Where the CP axes of a PTP–CP window start: the corner's (PTP → CP), or the axes
/// reached (CP → PTP, whose CP axes run on from there).
fn virt_start(planned: &Planned, bl: &Blend, st: &AxisState) -> AxisState {
    match planned {
        Planned::Ptp(_) => bl.corner_st,
        Planned::Cp(_) => *st,
    }
}

/// One blended cycle: sample `k` of the outgoing move, `j` of the incoming.
#[allow(clippy::too_many_arguments)]
fn blend_step(
    g: &mut TTRAFO_GLOBAL,
    planned: &Planned,
    bl: &Blend,
    k: u32,
    j: u32,
    virt: &mut AxisState,
    st: &mut AxisState,
    lim: &AxisLimits,
) -> Step {
    match (planned, &bl.next) {
        (Planned::Cp(a), Planned::Cp(b)) => cp_blend_step(g, a, k, b, j, &bl.corner, st, lim),
        (Planned::Ptp(a), Planned::Ptp(b)) => ptp_blend_step(g, a, k, b, j, st, lim),
        (Planned::Ptp(p), Planned::Cp(c)) => mixed_blend_step(g, p, c, true, k, j, virt, st, lim),
        (Planned::Cp(c), Planned::Ptp(p)) => mixed_blend_step(g, p, c, false, k, j, virt, st, lim),
    }
}

/// Plans move `mv` from `from`; the reason on failure (a CP move's end pose checked, a PTP
/// target chosen inside `[joints]`).
fn plan(
    g: &mut TTRAFO_GLOBAL,
    program: &Program,
    mv: &Move,
    from: &Origin<'_>,
    axis: &AxisLimits,
    joints: Option<&Joints>,
) -> Result<Planned, PlanFailure> {
    let ipo = program.ipo_s;
    let st = from.st;
    let plan_err = PlanFailure::Plan;
    // LIN (no via point) and CIRC, then the end pose's reach check.
    let plan_cp =
        |g: &mut TTRAFO_GLOBAL, via: Option<&Vec3>, to: &[f64; 6], ori: Ori, lim: &CpLimits| {
            let t2 = frame_of(to);
            let c = CpMove::plan(
                g,
                &st.mk,
                from.pose,
                via,
                &t2,
                ori,
                lim,
                axis,
                program.profile,
                mv.override_pct,
                ipo,
            )
            .map_err(plan_err)?;
            check_end(g, &st.mk, &st.oat, &c.end(), joints).map_err(PlanFailure::Reach)?;
            Ok(Planned::Cp(c))
        };
    match &mv.kind {
        MoveKind::Ptp {
            target,
            speed_pct,
            accel_pct,
            pin,
        } => {
            let to = match target {
                PtpTarget::Axes(a) => {
                    let mut to = st.mk;
                    to[..6].copy_from_slice(a);
                    if let Some(hit) = joints.and_then(|j| soft_limit(j, &to)) {
                        return Err(PlanFailure::AxesOutside(hit));
                    }
                    to
                }
                PtpTarget::Pose(p) => {
                    ptp_target(g, &st.mk, p, joints, pin).map_err(PlanFailure::Target)?
                }
            };
            let vel_pct = speed_pct * mv.override_pct / 100.0;
            PtpMove::plan(&st.mk, &to, axis, vel_pct, *accel_pct, program.profile, ipo)
                .map(Planned::Ptp)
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

    /// 20 LIN points 10 mm apart (a zig-zag of ±3 mm across), every one `dis_mm = 30`.
    fn chain(profile: &str) -> String {
        let mut t = format!(
            "[program]\nname = \"chain\"\nprofile = \"{profile}\"\n[start]\naxes_deg = [0.0, 0.0, 0.0, -90.0, 90.0, 0.0]\n\
             [defaults]\napprox = {{ dis_mm = 30.0 }}\nspeed_mm_s = 1000\n\
             [[move]]\ntype = \"lin\"\nto = [1300.0, 0.0, 1000.0, 0.0, 0.0, 180.0]\napprox = {{ vel_pct = 1 }}\nspeed_mm_s = 200\n"
        );
        for i in 1..=20 {
            let y = if i % 2 == 0 { 3.0 } else { -3.0 };
            t.push_str(&format!(
                "[[move]]\ntype = \"lin\"\nto = [{}.0, {y}, 1000.0, 0.0, 0.0, 180.0]\n",
                1300 + 10 * i
            ));
        }
        t
    }

    #[test]
    fn a_chain_of_short_blended_segments_runs_without_a_stop() {
        for profile in ["trapezoid", "scurve"] {
            let md = rho3_md::piap120();
            let p =
                parse_program(&chain(profile), "chain.toml").unwrap_or_else(|e| panic!("{}", e[0]));
            let r = run(&p, &md, &mut |_| {}).unwrap();
            assert!(r.stop.is_none(), "{profile}: {:?}", r.stop);
            let exact = run_with(&p, &md, &RunOptions { no_approx: true }, &mut |_| {}).unwrap();
            // Moves 2..20 blend, radius reduced to half of 10 mm.
            for m in &r.moves[1..20] {
                match &m.applied {
                    Applied::Blended {
                        dis_mm: Some(d),
                        reduced,
                        ..
                    } => {
                        assert!(*d <= 5.0 + 1e-9, "{profile} move {}: {d}", m.no);
                        assert!(
                            reduced.as_deref().is_some_and(|x| x.contains("half")),
                            "{profile} move {}: {reduced:?}",
                            m.no
                        );
                    }
                    other => panic!("{profile} move {}: {other:?}", m.no),
                }
            }
            // The last move's blend is reported and ignored; it ends at rest on its point.
            assert!(
                matches!(&r.moves[20].applied, Applied::Ignored(w) if w.starts_with("last move"))
            );
            // No stop from the first blend to the end of move 20: the TCP never rests.
            let first = r.moves[1].first;
            let last = r.moves[20].first;
            let slow = r.records[first..last]
                .iter()
                .map(|x| x.tcp_speed)
                .fold(f64::MAX, f64::min);
            assert!(slow > 1.0, "{profile}: path speed down to {slow} mm/s");
            for x in &r.records {
                for i in 0..6 {
                    assert!(
                        x.vel[i].abs() <= r.limits.vel[i] * (1.0 + 1e-9)
                            && x.acc[i].abs() <= r.limits.acc[i] * (1.0 + 1e-9)
                    );
                }
            }
            // The chain (moves 2..21) against its exact-stop run.
            let chain_s = |x: &Run| x.duration_s() - x.records[x.moves[1].first].time_s;
            let (b, e) = (chain_s(&r), chain_s(&exact));
            assert!(b < 0.85 * e, "{profile}: {b} s blended vs {e} s exact");
            eprintln!("{profile}: chain {b} s blended, {e} s exact");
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
