//! CP motion that slows down instead of stopping (`cp_vel = "var"`): the path speed planned
//! ahead, before the move starts, within every axis and Cartesian limit, time-optimal, and
//! (with `sing_ori_tol_deg`) a way through the wrist singularity.
//!
//! The plan of one move, in order:
//! 1. **The programmed speed, if it holds.** The move's own time law (the `constant` one) is
//!    run dry, cycle by cycle with the run's own checks; when no limit breaks it is the plan,
//!    and it is time-optimal already (the Cartesian channels alone need that long).
//! 2. **The joint path** on a grid of r ([`grid`]): the commanded axes by the cycle's own step,
//!    refined until no axis moves more than 0.25° between nodes, with q'(r) and q''(r). A
//!    transformation failure, a software limit switch or a jump of an axis on the path means
//!    no speed passes: the move stops before it moves, naming the place and the cause.
//! 3. **TOPP-RA** on that grid ([`mod@topp`]) with the axis limits less a margin of
//!    [`VAR_MARGIN`]: the fastest x = ṙ² at every node.
//! 4. **Samples.** The trapezoid: r(t) from the nodes (u constant between them). The S-curve:
//!    TOPP-RA carries speed caps from the cubic jerk term `|q'''|·ṙ³`, then the stop-law
//!    tracker (module `jerk`) rides a second TOPP-RA that knows the jerk room, and on the
//!    first plan the riding tracker (module `ride`) too; the faster plan that passes is kept.
//!    Should the stop-law tracker's plan still break a limit after [`TRACK_REPAIRS`] repairs,
//!    the TOPP-RA profile through a moving average of length `T_f` ([`smooth_time`]) instead,
//!    its speed caps eroded by `T_f`: slower, and within every limit. Then, as every move,
//!    N = ceil(T/Δt) cycles, stretched to fit.
//! 5. **Dry run** of every cycle, with the run's own checks (axis speed, acceleration, jerk,
//!    `[joints]`) and three cycles at rest after the end. A cycle over a limit (the grid's
//!    finite differences are not the cycle's) tightens the axis limits around its place by
//!    [`REPAIR_FACTOR`] and the plan is made again, at most [`MAX_REPAIRS`] times.
//!
//! So every limit holds in every cycle by construction, and the move is as fast as the
//! grid's problem allows less the margin. Work per plan: one transformation per grid node,
//! two passes of up to 100 comparisons per node, one dry run per attempt.

// Axis loops index several arrays in parallel.
#![allow(clippy::needless_range_loop)]

pub mod grid;
mod jerk;
pub mod law;
mod ride;
pub mod sing;
pub mod topp;

use std::fmt;

use rho3_md::Joints;
use rho3_t35::cp::{cp_step_at, pose_rk, AxisLimits, AxisState, CpMove, Stop};
use rho3_t35::reach::{near_singularity, Singularity};
use rho3_t35::timelaw::{Profile, MAX_CYCLES};
use rho3_t35::TTRAFO_GLOBAL;

use crate::limits::soft_limit;
use grid::{Grid, GridFailure};
use topp::{topp, RLimits, Stage, Topp};

pub use law::{Cp, CpVel, Law};

/// The margin (dimensionless) of the axis limits the planner plans to: 0.5 %, for the
/// difference between the grid's derivatives and the cycles' backward differences.
pub const VAR_MARGIN: f64 = 0.005;
/// The S-curve tracker's margin (dimensionless): 3 %, for its look-ahead's approximations of
/// the axes' acceleration and jerk between the nodes (fewer repairs).
pub const TRACK_MARGIN: f64 = 0.03;
/// Each repair scales the axis limits around a cycle that broke one by this factor.
pub const REPAIR_FACTOR: f64 = 0.9;
/// Most repairs of one plan.
pub const MAX_REPAIRS: usize = 24;
/// A node counts as reduced when its planned path speed is below the programmed speed's
/// plan by more than this fraction (dimensionless).
pub const REDUCED_REL: f64 = 0.02;
/// Repairs of the S-curve's jerk-limited tracker before the planner falls back to the
/// filtered plan.
pub const TRACK_REPAIRS: usize = 8;
/// Cycles at rest after the end that the dry run checks (the backward differences of the
/// S-curve jerk reach three cycles back).
pub const HOLD_CYCLES: u32 = 3;

/// The samples the planner wrote for one move.
#[derive(Clone, Debug, PartialEq)]
pub struct VarLaw {
    /// r at every sample, `r[0] = 0`, `r[N] = 1.0` exactly.
    pub r: Vec<f64>,
    /// dr/dt at every sample, controller clock (1/s).
    pub rate: Vec<f64>,
    /// The IPO cycle (s).
    pub ipo: f64,
    /// The plan's duration before rounding to whole cycles (s).
    pub duration: f64,
    /// Where and why the speed is below the programmed; `None`: the programmed speed holds.
    pub reduction: Option<Reduction>,
    /// Dry runs it took (1 when the first plan held).
    pub attempts: usize,
}

/// Which limit of an axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LimitKind {
    /// `speed_deg_s`.
    Speed,
    /// `accel_deg_s2`.
    Accel,
    /// `jerk_deg_s3`.
    Jerk,
}

impl fmt::Display for LimitKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            LimitKind::Speed => "speed",
            LimitKind::Accel => "acceleration",
            LimitKind::Jerk => "jerk",
        })
    }
}

/// A reduced move, as KUKA's `$CPVELREDMELD` reports it.
#[derive(Clone, Debug, PartialEq)]
pub struct Reduction {
    /// The lowest planned path speed on the reduced stretch, in percent of the programmed
    /// speed's plan at the same place.
    pub min_pct: f64,
    /// Path length over which it is reduced (mm; for a pure reorientation, 0).
    pub over_mm: f64,
    /// Share of the move's r that is reduced (0..1).
    pub share: f64,
    /// The binding axis (0-based) and limit.
    pub axis: usize,
    /// Which of its limits binds.
    pub kind: LimitKind,
    /// The singular set the lowest point is near, if any.
    pub near: Option<Singularity>,
    /// Where the speed is lowest (mm of path from the start).
    pub at_mm: f64,
}

fn near_text(s: Singularity) -> &'static str {
    match s {
        Singularity::Wrist => "near θ5 = 0",
        Singularity::Elbow => "near the stretched or folded arm",
        Singularity::Shoulder => "near axis 1",
    }
}

impl fmt::Display for Reduction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.min_pct < 9.95 {
            write!(f, "path speed reduced to {:.1} % over ", self.min_pct)?;
        } else {
            write!(f, "path speed reduced to {:.0} % over ", self.min_pct)?;
        }
        if self.over_mm > 0.0 {
            write!(f, "{:.0} mm", self.over_mm)?;
        } else {
            write!(f, "{:.0} % of the move", 100.0 * self.share)?;
        }
        write!(f, ", bound by A{} {}", self.axis + 1, self.kind)?;
        if let Some(n) = self.near {
            write!(f, ", {}", near_text(n))?;
        }
        Ok(())
    }
}

/// Where on the path: path length from the start (mm) and the pose (RK).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Place {
    /// Path length from the start (mm).
    pub mm: f64,
    /// X, Y, Z (mm), O, A, T (deg) of the programmed target there.
    pub pose: [f64; 6],
}

impl fmt::Display for Place {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let p = &self.pose;
        write!(
            f,
            "at {:.1} mm of the path (X {:.3} Y {:.3} Z {:.3} O {:.3} A {:.3} T {:.3})",
            self.mm, p[0], p[1], p[2], p[3], p[4], p[5]
        )
    }
}

/// Why no path speed within the limits exists: the move stops before it moves.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum VarError {
    /// The path leaves the workspace (a failed transformation).
    #[error("no path speed passes: the path leaves the workspace {place}: {stop}")]
    Workspace {
        /// Where.
        place: Place,
        /// The failed cycle's stop.
        stop: Stop,
    },
    /// An axis jumps on the path (a singular set passed exactly, or so near that the joint
    /// path turns faster than any grid resolves).
    #[error("no path speed passes: A{} jumps {deg:.1}° {place}{}", .axis + 1, near_suffix(.near))]
    Jump {
        /// Where.
        place: Place,
        /// The axis, 0-based.
        axis: usize,
        /// The jump (deg).
        deg: f64,
        /// The singular set it is near.
        near: Option<Singularity>,
    },
    /// The path passes a software limit switch.
    #[error("no path speed passes: {hit} {place}")]
    SoftLimit {
        /// Where.
        place: Place,
        /// The switch.
        hit: String,
    },
    /// The slowest plan within the limits takes over `MAX_CYCLES`.
    #[error("the path speed within the limits would take over 1e6 IPO cycles, bound {place}{}", near_suffix(.near))]
    TooLong {
        /// Where the speed is lowest.
        place: Place,
        /// The singular set it is near.
        near: Option<Singularity>,
    },
    /// Every repair of the plan still broke a limit.
    #[error(
        "no path speed found within the limits after {MAX_REPAIRS} repairs: {message} {place}"
    )]
    Unrepaired {
        /// Where.
        place: Place,
        /// The last limit broken.
        message: String,
    },
}

fn near_suffix(n: &Option<Singularity>) -> String {
    match n {
        Some(s) => format!(" ({})", near_text(*s)),
        None => String::new(),
    }
}

/// What the planner needs of the move besides the move itself.
pub struct VarInput<'a> {
    /// The slot (copied, never changed).
    pub g: &'a TTRAFO_GLOBAL,
    /// The move's start state.
    pub start: &'a AxisState,
    /// Axis limits.
    pub axis: &'a AxisLimits,
    /// Software limit switches.
    pub joints: Option<&'a Joints>,
    /// Path length (mm).
    pub length_mm: f64,
}

/// A cycle the dry run stopped at.
struct Violation {
    k: u32,
    stop: Option<Stop>,
    message: String,
}

/// Runs the samples `r` of `mv` on copies, with the run's checks; `hold`: and
/// [`HOLD_CYCLES`] cycles at rest after the end.
fn dry_run(inp: &VarInput<'_>, mv: &CpMove, r: &[f64], hold: bool) -> Result<(), Violation> {
    let mut g = *inp.g;
    let mut st = *inp.start;
    let n = r.len() as u32 - 1;
    let last = if hold { n + HOLD_CYCLES } else { n };
    for k in 1..=last {
        let rk = r[(k as usize).min(r.len() - 1)];
        let step = cp_step_at(&mut g, mv, rk, &mut st, inp.axis);
        if let Some(s) = step.stop {
            return Err(Violation {
                k: k.min(n),
                stop: Some(s),
                message: s.to_string(),
            });
        }
        if let Some(hit) = inp.joints.and_then(|j| soft_limit(j, &step.cycle.mk)) {
            return Err(Violation {
                k: k.min(n),
                stop: None,
                message: hit.to_string(),
            });
        }
    }
    Ok(())
}

fn place(g: &TTRAFO_GLOBAL, mv: &CpMove, r: f64, length_mm: f64, oat: &[f64; 3]) -> Place {
    let t = mv.programmed(r);
    let pose = pose_rk(&t, oat, g.VAR.v34().EPS_CA).unwrap_or([
        t.p[0],
        t.p[1],
        t.p[2],
        f64::NAN,
        f64::NAN,
        f64::NAN,
    ]);
    Place {
        mm: r * length_mm,
        pose,
    }
}

/// The profile between the grid's nodes: r(t) with u constant over each interval.
struct Pieces<'a> {
    s: &'a [f64],
    t: Vec<f64>,
    v: Vec<f64>,
    u: &'a [f64],
    /// ∫₀ᵗ r dt at the nodes.
    area: Vec<f64>,
}

impl<'a> Pieces<'a> {
    fn new(s: &'a [f64], p: &'a Topp) -> Pieces<'a> {
        let t = p.times(s);
        let v: Vec<f64> = p.x.iter().map(|x| x.sqrt()).collect();
        let mut area = vec![0.0; s.len()];
        for j in 0..s.len() - 1 {
            let dt = t[j + 1] - t[j];
            area[j + 1] = area[j] + s[j] * dt + 0.5 * v[j] * dt * dt + p.u[j] * dt * dt * dt / 6.0;
        }
        Pieces {
            s,
            t,
            v,
            u: &p.u,
            area,
        }
    }

    fn duration(&self) -> f64 {
        self.t[self.t.len() - 1]
    }

    fn piece(&self, t: f64) -> (usize, f64) {
        let j = self.t.partition_point(|&x| x <= t).saturating_sub(1);
        let j = j.min(self.s.len() - 2);
        (j, t - self.t[j])
    }

    /// r and dr/dt at t.
    fn at(&self, t: f64) -> (f64, f64) {
        if t <= 0.0 {
            return (0.0, 0.0);
        }
        if t >= self.duration() {
            return (1.0, 0.0);
        }
        let (j, tau) = self.piece(t);
        let r = self.s[j] + self.v[j] * tau + 0.5 * self.u[j] * tau * tau;
        (r.min(1.0), self.v[j] + self.u[j] * tau)
    }

    /// ∫₀ᵗ r dt (r = 1 after the end).
    fn integral(&self, t: f64) -> f64 {
        if t <= 0.0 {
            return 0.0;
        }
        let end = self.duration();
        if t >= end {
            return self.area[self.area.len() - 1] + (t - end);
        }
        let (j, tau) = self.piece(t);
        self.area[j]
            + self.s[j] * tau
            + 0.5 * self.v[j] * tau * tau
            + self.u[j] * tau * tau * tau / 6.0
    }
}

/// The moving-average length (s) that bounds the S-curve's jerk: r̈ ranges over at most
/// A + D, so its average over `T_f` changes at most (A + D)/T_f per second; likewise an
/// axis's q'·r̈ ranges over at most 2·aᵢ.
pub fn smooth_time(mv: &CpMove, axis: &AxisLimits) -> f64 {
    let law = &mv.law;
    let mut t = if law.jerk.is_finite() && law.jerk > 0.0 {
        (law.acc + law.dec) / law.jerk
    } else {
        0.0
    };
    for i in 0..6 {
        t = t.max(2.0 * axis.acc[i] / axis.jerk[i]);
    }
    t
}

/// The samples of `pieces` (the S-curve: through the moving average of `tf` s) on the IPO
/// grid, by [`sample_fn`].
fn sample(pieces: &Pieces<'_>, tf: f64, ipo: f64) -> Option<(Vec<f64>, Vec<f64>, f64)> {
    let at = |t: f64| {
        if tf > 0.0 {
            let a = (pieces.integral(t) - pieces.integral(t - tf)) / tf;
            let v = (pieces.at(t).0 - pieces.at(t - tf).0) / tf;
            (a, v)
        } else {
            pieces.at(t)
        }
    };
    sample_fn(at, pieces.duration() + tf, ipo)
}

/// The samples of a profile `at(t) → (r, ṙ)` of `total` s on the IPO grid: N = ceil(T/Δt)
/// cycles, stretched to fit (r(N) = 1.0 exactly).
fn sample_fn(
    at: impl Fn(f64) -> (f64, f64),
    total: f64,
    ipo: f64,
) -> Option<(Vec<f64>, Vec<f64>, f64)> {
    let n = (total / ipo).ceil();
    if !(n.is_finite() && n <= MAX_CYCLES as f64) {
        return None;
    }
    let n = (n as u32).max(1);
    let scale = total / (n as f64 * ipo);
    let mut r = Vec::with_capacity(n as usize + 1);
    let mut rate = Vec::with_capacity(n as usize + 1);
    for k in 0..=n {
        let (rk, vk) = at(k as f64 * ipo * scale);
        r.push(if k == n { 1.0 } else { rk.clamp(0.0, 1.0) });
        rate.push(if k == n { 0.0 } else { vk * scale });
    }
    Some((r, rate, total))
}

/// Plans the samples of `mv` under `cp_vel = "var"` (see the module text); `None` when the
/// programmed speed holds (its time law is then the plan, unchanged).
pub fn plan(inp: &VarInput<'_>, mv: &CpMove) -> Result<Option<VarLaw>, VarError> {
    let len = inp.length_mm;
    let oat0 = inp.start.oat;
    let fixed: Vec<f64> = (0..=mv.law.cycles).map(|k| mv.law.r_sample(k)).collect();
    if dry_run(inp, mv, &fixed, false).is_ok() {
        return Ok(None);
    }
    let grid = Grid::build(inp.g, mv, inp.start, len).map_err(|e| match e {
        GridFailure::Trans { r, stop } => VarError::Workspace {
            place: place(inp.g, mv, r, len, &oat0),
            stop,
        },
        GridFailure::Jump { r, axis, deg, at } => VarError::Jump {
            place: place(inp.g, mv, r, len, &at.oat),
            axis,
            deg,
            near: near_singularity(inp.g, &at.mk).map(|x| x.0),
        },
    })?;
    if let Some(j) = inp.joints {
        for (k, st) in grid.st.iter().enumerate() {
            if let Some(hit) = soft_limit(j, &st.mk) {
                return Err(VarError::SoftLimit {
                    place: place(inp.g, mv, grid.s[k], len, &st.oat),
                    hit: hit.to_string(),
                });
            }
        }
    }
    let law = &mv.law;
    let lim = RLimits {
        vel: law.vel_max,
        acc: law.acc,
        dec: law.dec,
        axis_vel: Some(inp.axis.vel),
        axis_acc: inp.axis.acc,
    };
    let tf = match law.profile {
        Profile::Trapezoid => 0.0,
        Profile::SCurve => smooth_time(mv, inp.axis),
    };
    let m = grid.intervals();
    let mut tracker = law.profile == Profile::SCurve;
    let margin = if tracker { TRACK_MARGIN } else { VAR_MARGIN };
    let mut factor = vec![1.0 - margin; m + 1];
    let d3 = third(&grid.s, &grid.d2);
    let mut last: Option<Violation> = None;
    // The riding tracker's plan (once, at the first tracker attempt) if it passed its dry run.
    let mut ride_plan: Option<(Vec<f64>, Vec<f64>, f64, usize)> = None;
    // Under the S-curve the jerk-limited tracker first; should its plan still break a limit
    // after TRACK_REPAIRS repairs, the filtered plan (slower, and always within them).
    let mut attempt = 0;
    while attempt <= MAX_REPAIRS {
        attempt += 1;
        if tracker && attempt > TRACK_REPAIRS + 1 {
            tracker = false;
            attempt = 1;
            factor.fill(1.0 - VAR_MARGIN);
        }
        let caps = match law.profile {
            Profile::Trapezoid => vec![f64::INFINITY; m + 1],
            Profile::SCurve => jerk_caps(&d3, &inp.axis.jerk, &factor),
        };
        // A plan over MAX_CYCLES (or an empty controllable set), named at node j.
        let too_long = |j: usize| {
            let st = &grid.st[j];
            VarError::TooLong {
                place: place(inp.g, mv, grid.s[j], len, &st.oat),
                near: near_singularity(inp.g, &st.mk).map(|x| x.0),
            }
        };
        let caps = if tf > 0.0 && !tracker {
            // The S-curve's filter averages the speed over tf: every node's cap lowered to the
            // lowest plan within the distance the plan travels in tf either side.
            let first = topp(&grid.s, &grid.d1, &grid.d2, &factor, &lim, &caps, None)
                .map_err(|e| too_long(e.node))?;
            let speed: Vec<f64> = (0..=m)
                .map(|j| {
                    let mut c = caps[j].min(lim.vel * lim.vel);
                    for i in 0..6 {
                        let d = grid.d1[j][i].abs();
                        if d > 0.0 {
                            let v = inp.axis.vel[i] * factor[j] / d;
                            c = c.min(v * v);
                        }
                    }
                    c
                })
                .collect();
            erode(&grid.s, &speed, &first.x, tf)
        } else {
            caps
        };
        let p = topp(&grid.s, &grid.d1, &grid.d2, &factor, &lim, &caps, None)
            .map_err(|e| too_long(e.node))?;
        let sampled = if tracker {
            let stages: Vec<Stage> = (0..=m)
                .map(|j| Stage::new(&lim, &grid.d1[j], &grid.d2[j], factor[j]))
                .collect();
            let end = end_stop(&grid, &lim, law.jerk, &inp.axis.jerk, &factor);
            let first = jerk::Bound {
                s: &grid.s,
                x: &p.x,
                d1: &grid.d1,
                d2: &grid.d2,
                d3: &d3,
                stages: &stages,
                r_jerk: law.jerk,
                axis_jerk: inp.axis.jerk,
                factor: &factor,
                end,
                g: Vec::new(),
            }
            .with_guaranteed();
            if attempt == 1 {
                // The riding tracker once, on the first plan: kept if it passes.
                ride_plan = ride::plan(&first, law.ipo)
                    .and_then(|tr| sample_fn(|t| tr.at(t), tr.duration(), law.ipo))
                    .filter(|(r, _, _)| dry_run(inp, mv, r, true).is_ok())
                    .map(|(r, rate, d)| (r, rate, d, attempt));
            }
            // TOPP-RA again with the jerk room as an acceleration bound: a speed the tracker
            // can follow. Its jerk shares stay those of the first, faster plan (conservative).
            let u_cap = first.u_lines();
            let p2 = topp(
                &grid.s,
                &grid.d1,
                &grid.d2,
                &factor,
                &lim,
                &caps,
                Some(&u_cap),
            )
            .map_err(|e| too_long(e.node))?;
            let mut capped = stages.clone();
            for (st, lines) in capped.iter_mut().zip(&u_cap) {
                st.cap_u(lines);
            }
            let bound = jerk::Bound {
                x: &p2.x,
                stages: &capped,
                ..first
            };
            match jerk::plan(&bound, law.ipo) {
                Some(tr) => sample_fn(|t| tr.at(t), tr.duration(), law.ipo),
                None => {
                    if let Some((r, rate, duration, attempts)) = ride_plan.take() {
                        // It stalled, but the riding plan passed its dry run.
                        let reduction = reduction(inp, &grid, &p, &factor, &lim);
                        return Ok(Some(var_law(
                            r, rate, law.ipo, duration, reduction, attempts,
                        )));
                    }
                    // It stalled: the filtered plan from here on.
                    tracker = false;
                    attempt = 0;
                    factor.fill(1.0 - VAR_MARGIN);
                    continue;
                }
            }
        } else {
            sample(&Pieces::new(&grid.s, &p), tf, law.ipo)
        };
        let Some((r, rate, duration)) = sampled else {
            return Err(too_long(slowest(&p.x)));
        };
        let checked = dry_run(inp, mv, &r, true);
        // The riding plan where it passed and this one is slower or does not pass.
        let ride_wins = ride_plan
            .as_ref()
            .is_some_and(|rp| checked.is_err() || rp.2 < duration);
        if ride_wins || checked.is_ok() {
            let (r, rate, duration, attempts) = match ride_plan.take() {
                Some(rp) if ride_wins => rp,
                _ => (r, rate, duration, attempt),
            };
            let reduction = reduction(inp, &grid, &p, &factor, &lim);
            return Ok(Some(var_law(
                r, rate, law.ipo, duration, reduction, attempts,
            )));
        }
        if let Err(v) = checked {
            if matches!(v.stop, Some(Stop::Trans { .. })) {
                let st = v.stop.expect("matched");
                return Err(VarError::Workspace {
                    place: place(inp.g, mv, r[v.k as usize], len, &oat0),
                    stop: st,
                });
            }
            // Tighten around the cycle, the three before it (its differences) and, under
            // the S-curve, the filter's length before them (the average reaches back).
            let k = v.k as usize;
            let back = (tf / law.ipo).ceil() as usize;
            let lo_k = k.saturating_sub(4 + back);
            let hi_k = (k + 2).min(r.len() - 1);
            let (a, b) = (r[lo_k], r[hi_k]);
            for (j, s) in grid.s.iter().enumerate() {
                if *s >= a && *s <= b {
                    factor[j] *= REPAIR_FACTOR;
                }
            }
            last = Some(v);
        }
    }
    let v = last.expect("at least one attempt failed");
    Err(VarError::Unrepaired {
        place: place(inp.g, mv, mv.law.r_sample(v.k), len, &oat0),
        message: v.message,
    })
}

/// The plan of a move from its samples (see [`VarLaw`]).
fn var_law(
    r: Vec<f64>,
    rate: Vec<f64>,
    ipo: f64,
    duration: f64,
    reduction: Option<Reduction>,
    attempts: usize,
) -> VarLaw {
    VarLaw {
        r,
        rate,
        ipo,
        duration,
        reduction,
        attempts,
    }
}

fn slowest(x: &[f64]) -> usize {
    let n = x.len();
    (1..n.saturating_sub(1))
        .min_by(|&a, &b| x[a].total_cmp(&x[b]))
        .unwrap_or(0)
}

/// Where the plan is below the programmed speed's, how far and why.
fn reduction(
    inp: &VarInput<'_>,
    grid: &Grid,
    p: &Topp,
    factor: &[f64],
    lim: &RLimits,
) -> Option<Reduction> {
    let cart = RLimits {
        axis_vel: None,
        ..*lim
    };
    let ones = vec![1.0; factor.len()];
    let free = vec![f64::INFINITY; factor.len()];
    let c = topp(&grid.s, &grid.d1, &grid.d2, &ones, &cart, &free, None).ok()?;
    let peak = c.x.iter().copied().fold(0.0, f64::max).sqrt();
    let mut share = 0.0;
    let mut worst: Option<(usize, f64)> = None;
    let m = grid.intervals();
    for j in 0..m {
        let (vp, vc) = (p.x[j].sqrt(), c.x[j].sqrt());
        if vc <= 0.1 * peak || vp >= vc * (1.0 - REDUCED_REL) {
            continue;
        }
        share += grid.s[j + 1] - grid.s[j];
        let ratio = vp / vc;
        if worst.map_or(true, |w| ratio < w.1) {
            worst = Some((j, ratio));
        }
    }
    let (jw, ratio) = worst?;
    // The binding limit: the highest use of any axis's speed or acceleration on the stretch.
    let mut bind = (0usize, LimitKind::Speed, 0.0f64);
    for j in 0..m {
        let (vp, vc) = (p.x[j].sqrt(), c.x[j].sqrt());
        if vc <= 0.1 * peak || vp >= vc * (1.0 - REDUCED_REL) {
            continue;
        }
        for i in 0..6 {
            let sp = grid.d1[j][i].abs() * vp / (inp.axis.vel[i] * factor[j]);
            let ac = (grid.d1[j][i] * p.u[j] + grid.d2[j][i] * p.x[j]).abs()
                / (inp.axis.acc[i] * factor[j]);
            if sp > bind.2 {
                bind = (i, LimitKind::Speed, sp);
            }
            if ac > bind.2 {
                bind = (i, LimitKind::Accel, ac);
            }
        }
    }
    let st = &grid.st[jw];
    Some(Reduction {
        min_pct: 100.0 * ratio,
        over_mm: share * inp.length_mm,
        share,
        axis: bind.0,
        kind: bind.1,
        near: near_singularity(inp.g, &st.mk).map(|x| x.0),
        at_mm: grid.s[jw] * inp.length_mm,
    })
}

/// The share of an axis's jerk limit the cubic term `|q'''|·ṙ³` of its jerk may take at the
/// speed cap (dimensionless): cruising there leaves the rest for r's own jerk.
pub const CUBIC_SHARE: f64 = 0.5;

/// The speed caps `cap` lowered at every node to their lowest within the distance r travels
/// in `tf` at the plan's speed √`x` there, either side.
fn erode(s: &[f64], cap: &[f64], x: &[f64], tf: f64) -> Vec<f64> {
    let m = s.len();
    let mut out = vec![0.0; m];
    for j in 0..m {
        let w = x[j].max(0.0).sqrt() * tf;
        let mut low = cap[j];
        let mut k = j;
        while k > 0 && s[j] - s[k - 1] <= w {
            k -= 1;
            low = low.min(cap[k]);
        }
        let mut k = j;
        while k + 1 < m && s[k + 1] - s[j] <= w {
            k += 1;
            low = low.min(cap[k]);
        }
        out[j] = low;
    }
    out
}

/// The S-curve stop into the end (deceleration, jerk; r units): the end node's deceleration
/// at rest (its axes' accelerations over q', r's own) and its jerk at rest.
fn end_stop(
    grid: &Grid,
    lim: &RLimits,
    r_jerk: f64,
    axis_jerk: &[f64; 6],
    factor: &[f64],
) -> (f64, f64) {
    let m = grid.intervals();
    let st = Stage::new(lim, &grid.d1[m], &grid.d2[m], factor[m]);
    let dd = (-st.u_range(0.0).0).max(1e-12);
    let mut jj = r_jerk;
    for i in 0..6 {
        let c = grid.d1[m][i].abs();
        if c > 1e-12 {
            jj = jj.min(axis_jerk[i] * factor[m] / c);
        }
    }
    (dd, jj)
}

/// q''' at the nodes from the differences of q''.
fn third(s: &[f64], d2: &[[f64; 6]]) -> Vec<[f64; 6]> {
    let m = s.len();
    let mut d3 = vec![[0.0; 6]; m];
    for j in 0..m {
        let (a, b) = (j.saturating_sub(1), (j + 1).min(m - 1));
        let h = s[b] - s[a];
        if h > 0.0 {
            for i in 0..6 {
                d3[j][i] = (d2[b][i] - d2[a][i]) / h;
            }
        }
    }
    d3
}

/// Speed caps (on x = ṙ²) that keep the cubic jerk term `|q'''ᵢ|·ṙ³` within
/// [`CUBIC_SHARE`] of each axis's jerk limit.
fn jerk_caps(d3: &[[f64; 6]], axis_jerk: &[f64; 6], factor: &[f64]) -> Vec<f64> {
    d3.iter()
        .zip(factor)
        .map(|(q3, f)| {
            let mut cap = f64::INFINITY;
            for i in 0..6 {
                if q3[i].abs() > 0.0 {
                    let v = libm::cbrt(CUBIC_SHARE * axis_jerk[i] * f / q3[i].abs());
                    cap = cap.min(v * v);
                }
            }
            cap
        })
        .collect()
}

/// The largest orientation deviation (deg) the wrist patches of `mv` make.
pub fn patch_deviation_deg(mv: &CpMove) -> f64 {
    mv.patches
        .iter()
        .flatten()
        .map(|p| p.max_deviation_deg())
        .fold(0.0, f64::max)
}
