//! Blend windows: the look-ahead that plans the next move from the corner and sizes the
//! window, its dry run on copies, and the blended cycles.

use std::time::Instant;

use rho3_t35::blend::{
    cp_blend_step_at, cp_blend_target, frame_deviation, mixed_blend_step_at, ptp_blend_step,
};
use rho3_t35::cp::{cp_step_at, ptp_step, AxisLimits, AxisState, Step};
use rho3_t35::df_lin::Ori;
use rho3_t35::frame::Frame;
use rho3_t35::geom::{norm, sub};
use rho3_t35::{REALFELD, TTRAFO_GLOBAL};

use super::plan::{plan, Origin, Planned};
use super::{frame_of, tcp_rk, Progress, RunOptions, Runner};
use crate::approx::Applied;
use crate::limits::soft_limit;
use crate::lookahead::{cp_window, length, mixed_window, ptp_window, Window, WindowBounds};
use crate::program::Move;

/// A blend of the current move into the next, decided by the look-ahead.
#[derive(Clone, Debug)]
pub(super) struct Blend {
    pub(super) next: Planned,
    /// The programmed corner (CP pairs).
    pub(super) corner: Frame,
    /// Window cycles.
    pub(super) b: u32,
    /// The corner's state (axes and O, A, T): where a PTP → CP blend's CP axes start.
    pub(super) corner_st: AxisState,
}

impl Runner<'_> {
    /// The outgoing move's path left (mm) or travel left (percent of half) at the start of
    /// the window.
    pub(super) fn window_start(&self, planned: &Planned, bl: &Blend) -> f64 {
        match planned {
            Planned::Cp(c) => length(&c.mv) * (1.0 - c.r(c.cycles() - bl.b)),
            Planned::Ptp(p) => 200.0 * (1.0 - p.law.r_sample(p.law.cycles - bl.b)),
        }
    }

    /// Plans the blend of move `i` (planned, `b_in` cycles blended in) into move `i + 1`, or
    /// says why there is none.
    pub(super) fn look_ahead(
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
                let end = c.mv.end();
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
        // The next move starts from the corner at rest on its own time law (the window
        // superposes the braking): its plan, the path-speed planner's dry run included,
        // starts there at rest.
        let corner_st = AxisState::at_rest(corner_st.mk, corner_st.oat);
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
            opts,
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
                if c1.mv.ori == Ori::Joint || c2.mv.ori == Ori::Joint {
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
                if c.mv.ori == Ori::Joint {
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

    /// Cycle `j` (1..=b) of the window of `bl`; `false` when the run stops there.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn blend_cycle(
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
                let t = cp_blend_target(&a.mv, step.cycle.r, &b.mv, b.r(j), &bl.corner);
                frame_deviation(&mut self.g, &t, &step.cycle).unwrap_or((f64::NAN, f64::NAN))
            }
            _ => (0.0, 0.0),
        };
        let plan = super::plan_speed(planned, k) + super::plan_speed(&bl.next, j);
        self.record(
            no,
            mv,
            planned,
            k,
            n,
            step,
            dev,
            (no + 1, plan),
            compute_ns,
            progress,
        )
    }

    /// The window of `bl` from the state reached, on copies: every cycle within the axis
    /// limits (the jerk too under the S-curve), `[joints]` and the window's bounds, and the
    /// incoming move's first [`AFTER_WINDOW`] cycles after it within the axis limits. The
    /// first bound broken, as a message.
    pub(super) fn dry_run(&self, planned: &Planned, bl: &Blend) -> Result<(), String> {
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
                let end = c.mv.target(c.r(bl.b)).p;
                let d0 = norm(&sub(&[start[0], start[1], start[2]], &bl.corner.p));
                let d1 = norm(&sub(&end, &bl.corner.p));
                WindowBounds::Mixed {
                    corner: bl.corner.p,
                    zone_mm: d0.max(d1),
                }
            }
            (Planned::Cp(c), Planned::Ptp(p)) => {
                let mut w = g;
                let start = c.mv.target(c.r(n - bl.b)).p;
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
                Planned::Cp(c) => cp_step_at(&mut g, &c.mv, c.r(k), &mut st, &self.limits),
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
pub(super) fn virt_start(planned: &Planned, bl: &Blend, st: &AxisState) -> AxisState {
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
        (Planned::Cp(a), Planned::Cp(b)) => {
            cp_blend_step_at(g, &a.mv, a.r(k), &b.mv, b.r(j), &bl.corner, st, lim)
        }
        (Planned::Ptp(a), Planned::Ptp(b)) => ptp_blend_step(g, a, k, b, j, st, lim),
        (Planned::Ptp(p), Planned::Cp(c)) => {
            let (rp, rc) = (p.law.r_sample(k), c.r(j));
            mixed_blend_step_at(g, p, &c.mv, true, rp, rc, virt, st, lim)
        }
        (Planned::Cp(c), Planned::Ptp(p)) => {
            let (rp, rc) = (p.law.r_sample(j), c.r(k));
            mixed_blend_step_at(g, p, &c.mv, false, rp, rc, virt, st, lim)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::program::parse_program;
    use crate::run::{run, run_with, Run};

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
            let exact = run_with(
                &p,
                &md,
                &RunOptions {
                    no_approx: true,
                    ..Default::default()
                },
                &mut |_| {},
            )
            .unwrap();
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
}
