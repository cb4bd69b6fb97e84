//! Accuracy along a path (`rho3 run --accuracy COMPLETE.toml`): for every interpolation cycle
//! of a motion run, the position the real robot reaches according to the complete model at the
//! commanded axes, and its error against the programmed target; the maximum and RMS over the
//! run, the CSV columns and the figure's panel.
//!
//! The run's machine data must be the calibrated T35 data the complete model was written with
//! ([`crate::compensate::Compensator::new`] checks it). For a PTP cycle the target is the TCP
//! the controller computes for the axes, so its error is the model difference there; for LIN
//! and CIRC cycles it is the path point the program asks for.

use std::fmt::Write as _;

use nalgebra::Vector3;
use rho3_motion::Run;

use crate::compensate::Compensator;

/// The accuracy of one cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CycleAccuracy {
    /// The position reached, in the controller's world frame (mm).
    pub reached: [f64; 3],
    /// Its distance from the programmed target (mm).
    pub err_mm: f64,
}

/// The accuracy of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct RunAccuracy {
    /// Per record of the run, in order.
    pub cycles: Vec<CycleAccuracy>,
    /// Largest error (mm).
    pub max_mm: f64,
    /// RMS error over the cycles (mm).
    pub rms_mm: f64,
    /// The cycle of the largest error and its move.
    pub worst: (u32, usize),
    /// Largest and RMS error over the LIN and CIRC cycles only (mm): the Cartesian path,
    /// which compensation corrects (the start and PTP moves run on axes).
    pub cp: (f64, f64),
}

/// The target position of `run` in move `no` at the path parameter `r` (0..1), linear between
/// the run's cycles; move 0 is the start.
fn target_at(run: &Run, no: usize, r: f64) -> Option<Vector3<f64>> {
    let recs: Vec<&rho3_motion::Record> = run.records.iter().filter(|x| x.move_no == no).collect();
    let p = |x: &rho3_motion::Record| Vector3::new(x.target[0], x.target[1], x.target[2]);
    let first = *recs.first()?;
    let i = recs.partition_point(|x| x.r < r);
    if i == 0 {
        // Before the move's first cycle: between the previous move's end and it.
        let prev = run
            .records
            .iter()
            .rev()
            .find(|x| x.move_no + 1 == no)
            .map_or_else(|| p(first), &p);
        let w = if first.r > 0.0 { r / first.r } else { 1.0 };
        return Some(prev + (p(first) - prev) * w.clamp(0.0, 1.0));
    }
    let Some(b) = recs.get(i) else {
        return recs.last().map(|x| p(x));
    };
    let a = recs[i - 1];
    let w = if b.r > a.r {
        (r - a.r) / (b.r - a.r)
    } else {
        1.0
    };
    Some(p(a) + (p(b) - p(a)) * w.clamp(0.0, 1.0))
}

/// The accuracy of every cycle of `run` with the compensator's complete model, against the
/// run's own targets, or with `intended` (the run of the program before compensation, the same
/// moves) against its targets at the same move and path parameter: what the compensated
/// program was meant to do.
pub fn of_run(run: &Run, c: &Compensator, intended: Option<&Run>) -> RunAccuracy {
    let mut cycles = Vec::with_capacity(run.records.len());
    let (mut max, mut sum, mut worst) = (0.0f64, 0.0, (0, 0));
    for r in &run.records {
        let p = c.reached(&r.mk).p;
        let own = Vector3::new(r.target[0], r.target[1], r.target[2]);
        let want = intended
            .and_then(|i| target_at(i, r.move_no, r.r))
            .unwrap_or(own);
        let e = (p - want).norm();
        if e > max {
            max = e;
            worst = (r.cycle, r.move_no);
        }
        sum += e * e;
        cycles.push(CycleAccuracy {
            reached: [p.x, p.y, p.z],
            err_mm: e,
        });
    }
    let is_cp = |no: usize| {
        run.moves
            .iter()
            .find(|m| m.no == no)
            .is_some_and(|m| !m.kind.starts_with("ptp"))
    };
    let cp: Vec<f64> = run
        .records
        .iter()
        .zip(&cycles)
        .filter(|(r, _)| is_cp(r.move_no))
        .map(|(_, c)| c.err_mm)
        .collect();
    let cp = (
        cp.iter().cloned().fold(0.0, f64::max),
        (cp.iter().map(|e| e * e).sum::<f64>() / cp.len().max(1) as f64).sqrt(),
    );
    RunAccuracy {
        cp,
        rms_mm: (sum / cycles.len().max(1) as f64).sqrt(),
        max_mm: max,
        worst,
        cycles,
    }
}

impl RunAccuracy {
    /// The run's CSV (`rho3_motion::csv_text`, one line per record) with the columns
    /// `real_x,real_y,real_z,real_err_mm` appended.
    pub fn csv(&self, run_csv: &str) -> String {
        let mut out = String::with_capacity(run_csv.len() + self.cycles.len() * 80);
        let mut lines = run_csv.lines();
        if let Some(h) = lines.next() {
            out.push_str(h);
            out.push_str(",real_x,real_y,real_z,real_err_mm\n");
        }
        for (l, a) in lines.zip(&self.cycles) {
            out.push_str(l);
            for x in a.reached.iter().chain([&a.err_mm]) {
                out.push(',');
                rho3_io::number::write_f64(&mut out, *x);
            }
            out.push('\n');
        }
        out
    }

    /// The summary lines `rho3 run --accuracy` adds; `against` names the targets (`the
    /// programmed target`, `the intended target of P.toml`).
    pub fn summary(&self, complete_name: &str, against: &str) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "accuracy ({complete_name}): the real robot against {against} over {} \
             cycles: max {:.4} mm (cycle {}, move {}), RMS {:.4} mm",
            self.cycles.len(),
            self.max_mm,
            self.worst.0,
            self.worst.1,
            self.rms_mm
        );
        let _ = writeln!(
            s,
            "  LIN and CIRC cycles: max {:.4} mm, RMS {:.4} mm",
            self.cp.0, self.cp.1
        );
        s
    }

    /// The figure's panel: the real robot's error and the controller's own path deviation
    /// (VTRANP35 of the axes against the target) over time.
    pub fn panel(&self, run: &Run, complete_name: &str, against: &str) -> rho3_plot::TimePanel {
        let t: Vec<f64> = run.records.iter().map(|r| r.time_s).collect();
        rho3_plot::TimePanel {
            title: format!("Accuracy: the real robot ({complete_name}) against {against}"),
            y_label: "position error (mm)".into(),
            curves: vec![
                (
                    "real robot (complete model)".into(),
                    t.iter()
                        .zip(&self.cycles)
                        .map(|(&t, c)| (t, c.err_mm))
                        .collect(),
                ),
                (
                    "controller (VTRANP35 of the axes)".into(),
                    t.iter()
                        .zip(&run.records)
                        .map(|(&t, r)| (t, r.dev_mm))
                        .collect(),
                ),
            ],
        }
    }
}
