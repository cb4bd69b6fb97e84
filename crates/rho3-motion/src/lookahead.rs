//! The look-ahead of approximate positioning: which cycles of two neighbouring moves
//! overlap (the blend window), and the checks every cycle of a window must pass before the
//! run commits to it.
//!
//! A window of `b` cycles overlaps the outgoing move's last `b` samples with the incoming
//! move's first `b`: the incoming move starts `b` cycles before the outgoing one ends, so
//! both move starts stay on the IPO grid and the program is `b` cycles shorter. `b` is the
//! largest whole number of cycles that
//! - lies inside the outgoing move's deceleration and the incoming move's acceleration
//!   (so the path speed of the sum never exceeds the larger of the two moves' peaks, and
//!   the TCP's distance from the corner is convex over the window: it never leaves the
//!   zone);
//! - meets every criterion of the approximation at the window's start (remaining path ≤
//!   `dis_mm`, remaining reorientation ≤ `ori_deg`, speed ≤ `vel_pct`, remaining axis travel
//!   ≤ `ptp_pct` of half) and the same distance criteria for the incoming move at its end;
//! - with the radius reduced to at most half of the shorter neighbour (ABB's rule): the
//!   outgoing move's remaining path and the incoming move's path so far are each at most
//!   half of the move;
//! - leaves the outgoing move's own incoming window alone (no cycle in three moves).
//!
//! The checks ([`WindowBounds`]) are the ones the tests hold every blended cycle to: the
//! axis limits (by the cycle's own checks), `[joints]`, the zone, the path speed and the
//! reorientation rate. A window that fails them is halved until it passes or vanishes (an
//! exact stop), so the limits hold by construction, not by hope.

use crate::approx::Approx;
use crate::var::{Cp, Law};
use rho3_t35::consts::RAD_TO_DEG;
use rho3_t35::cp::{CpMove, Geometry, PtpMove};
use rho3_t35::df_lin::Ori;
use rho3_t35::frame::Frame;
use rho3_t35::geom::{norm, rot_angle_between, sub};

/// Relative slack of the window checks (dimensionless), as the axis checks'
/// [`rho3_t35::cp::LIMIT_TOL_REL`]: rounding of the differences, not a margin.
pub const WINDOW_TOL_REL: f64 = 1e-9;
/// Absolute slack of the zone check (mm, or deg for a PTP zone): rounding of the sums.
pub const ZONE_TOL_ABS: f64 = 1e-9;

/// Path length of a CP move (mm).
pub fn length(m: &CpMove) -> f64 {
    match &m.geom {
        Geometry::Lin(p) => p.length(),
        Geometry::Circ(c) => c.length(),
    }
}

/// Total reorientation extent of a CP move (deg): swivel, roll and, for `path`, the turn of
/// the path frame; an upper bound of the rotation angle's growth per unit of r.
fn ori_extent(m: &CpMove) -> f64 {
    let rot = match &m.geom {
        Geometry::Lin(p) => *p,
        Geometry::Circ(c) => c.rot,
    };
    let mut e = (rot.theta.abs() + rot.phi.abs()) * RAD_TO_DEG;
    if let (Ori::Path, Geometry::Circ(c)) = (m.ori, &m.geom) {
        e += c.angle.abs() * RAD_TO_DEG;
    }
    e
}

/// Peak dr/dt on the controller's clock (1/s): the planned peak, stretched as the samples are.
fn peak_rate(l: &dyn Law) -> f64 {
    l.peak_rate()
}

/// dr/dt at sample `k` on the controller's clock (1/s).
fn rate_at(l: &dyn Law, k: u32) -> f64 {
    l.rate_at(k)
}

/// Most cycles a window may have from the phases alone: within the outgoing move's
/// deceleration and the incoming move's acceleration, and after the outgoing move's own
/// incoming window `b_in`.
fn phase_bound(out: &dyn Law, inn: &dyn Law, ipo: f64, b_in: u32) -> u32 {
    let t = out.decel_time().min(inn.accel_time());
    let b = (t / ipo * (1.0 + WINDOW_TOL_REL)).floor();
    let b = if b.is_finite() && b > 0.0 {
        b as u32
    } else {
        0
    };
    b.min(out.cycles().saturating_sub(b_in)).min(inn.cycles())
}

/// A planned window and why it is smaller than asked, if it is.
#[derive(Clone, Debug, PartialEq)]
pub struct Window {
    /// Cycles of overlap.
    pub cycles: u32,
    /// The outgoing move's remaining path at the window's start (mm; CP), or remaining
    /// fraction of its travel in percent of half (PTP).
    pub at_start: f64,
    /// The reason it is less than the request (radius halved to the shorter neighbour, the
    /// phases of the time laws).
    pub reduced: Option<String>,
}

/// The window of a CP pair for `a` (the outgoing move's approximation); `b_in` the
/// outgoing move's own incoming window.
pub fn cp_window(cout: &Cp, cinn: &Cp, corner: &Frame, a: &Approx, b_in: u32) -> Window {
    let (out, inn) = (&cout.mv, &cinn.mv);
    let (lout, linn) = (cout.law(), cinn.law());
    let ipo = out.law.ipo;
    let (l1, l2) = (length(out), length(inn));
    let half = 0.5 * l1.min(l2);
    let mut reduced = None;
    let radius = match a.dis_mm {
        Some(d) if d > half => {
            reduced = Some(format!(
                "radius reduced to half of the shorter neighbour ({:.1} mm)",
                l1.min(l2)
            ));
            half
        }
        Some(d) => d,
        None => half,
    };
    let phase = phase_bound(lout, linn, ipo, b_in);
    let n1 = lout.cycles();
    let ok = |b: u32| {
        let k1 = n1 - b;
        let r1 = lout.r_sample(k1);
        let r2 = linn.r_sample(b);
        if l1 * (1.0 - r1) > radius * (1.0 + WINDOW_TOL_REL)
            || l2 * r2 > radius * (1.0 + WINDOW_TOL_REL)
        {
            return false;
        }
        if l1 * (1.0 - r1) > 0.5 * l1 || l2 * r2 > 0.5 * l2 {
            return false;
        }
        if let Some(deg) = a.ori_deg {
            let o1 = rot_angle_between(&out.target(r1).r, &corner.r) * RAD_TO_DEG;
            let o2 = rot_angle_between(&inn.target(r2).r, &corner.r) * RAD_TO_DEG;
            if o1 > deg || o2 > deg {
                return false;
            }
        }
        if let Some(p) = a.vel_pct {
            if rate_at(lout, k1) > p / 100.0 * peak_rate(lout) * (1.0 + WINDOW_TOL_REL) {
                return false;
            }
        }
        true
    };
    let mut b = phase;
    while b > 0 && !ok(b) {
        b -= 1;
    }
    if b > 0 && reduced.is_none() && a.dis_mm.is_some() {
        let left = l1 * (1.0 - lout.r_sample(n1 - b));
        // The time laws' phases, not the radius, bound the window.
        if b == phase && left + 1e-6 < radius {
            reduced = Some(format!(
                "window bound by braking and starting ({:.3} s)",
                b as f64 * ipo
            ));
        }
    }
    Window {
        cycles: b,
        at_start: l1 * (1.0 - lout.r_sample(n1 - b)),
        reduced,
    }
}

/// The window of a PTP pair for `ptp_pct` (percent of half of each move's travel).
pub fn ptp_window(out: &PtpMove, inn: &PtpMove, ptp_pct: f64, b_in: u32) -> Window {
    let frac = 0.5 * ptp_pct / 100.0;
    let phase = phase_bound(&out.law, &inn.law, out.law.ipo, b_in);
    let n1 = out.law.cycles;
    let ok = |b: u32| {
        1.0 - out.law.r_sample(n1 - b) <= frac * (1.0 + WINDOW_TOL_REL)
            && inn.law.r_sample(b) <= frac * (1.0 + WINDOW_TOL_REL)
    };
    let mut b = phase;
    while b > 0 && !ok(b) {
        b -= 1;
    }
    let left = 1.0 - out.law.r_sample(n1 - b);
    let reduced = if b > 0 && b == phase && left + 1e-9 < frac {
        Some(format!(
            "window bound by braking and starting ({:.3} s)",
            b as f64 * out.law.ipo
        ))
    } else {
        None
    };
    Window {
        cycles: b,
        at_start: 200.0 * left,
        reduced,
    }
}

/// The window of a PTP–CP pair (`ptp_first`) or CP–PTP pair, blended in joint space. The
/// PTP side keeps `ptp_pct` of half its travel (PTP → CP; half when not given), the CP side
/// `dis_mm`, `ori_deg` and `vel_pct` (CP → PTP) and at most half its path either way.
pub fn mixed_window(ptp: &PtpMove, ccp: &Cp, ptp_first: bool, a: &Approx, b_in: u32) -> Window {
    let cp = &ccp.mv;
    let (out, inn): (&dyn Law, &dyn Law) = if ptp_first {
        (&ptp.law, ccp.law())
    } else {
        (ccp.law(), &ptp.law)
    };
    let phase = phase_bound(out, inn, ptp.law.ipo, b_in);
    let l = length(cp);
    let frac = if ptp_first {
        0.5 * a.ptp_pct.unwrap_or(100.0) / 100.0
    } else {
        0.5
    };
    let radius = a.dis_mm.unwrap_or(f64::INFINITY).min(0.5 * l);
    let n1 = out.cycles();
    let ok = |b: u32| {
        let r1 = out.r_sample(n1 - b);
        let r2 = inn.r_sample(b);
        let (ptp_left, cp_part) = if ptp_first {
            (1.0 - r1, l * r2)
        } else {
            (r2, l * (1.0 - r1))
        };
        if ptp_left > frac * (1.0 + WINDOW_TOL_REL) || cp_part > radius * (1.0 + WINDOW_TOL_REL) {
            return false;
        }
        if !ptp_first {
            if let Some(p) = a.vel_pct {
                if rate_at(out, n1 - b) > p / 100.0 * peak_rate(out) * (1.0 + WINDOW_TOL_REL) {
                    return false;
                }
            }
        }
        true
    };
    let mut b = phase;
    while b > 0 && !ok(b) {
        b -= 1;
    }
    let at_start = if ptp_first {
        200.0 * (1.0 - out.r_sample(n1 - b))
    } else {
        l * (1.0 - out.r_sample(n1 - b))
    };
    Window {
        cycles: b,
        at_start,
        reduced: None,
    }
}

/// What every cycle of a window must keep, besides the axis limits and `[joints]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WindowBounds {
    /// A CP window.
    Cp {
        /// The corner (mm).
        corner: [f64; 3],
        /// The zone radius (mm): the larger of the outgoing move's path left and the
        /// incoming move's path done over the window.
        zone_mm: f64,
        /// The larger of the two moves' planned peak path speeds (mm/s), ≤ the programmed.
        speed: f64,
        /// The larger of the two moves' planned peak reorientation rates (deg/s).
        ori_rate: f64,
    },
    /// A PTP–CP or CP–PTP window: the TCP within the sphere around the corner through the
    /// farther of the two window ends (mm).
    Mixed {
        /// The corner (mm).
        corner: [f64; 3],
        /// The zone radius (mm).
        zone_mm: f64,
    },
    /// A PTP window.
    Ptp {
        /// The corner axes (deg).
        corner: [f64; 6],
        /// Per axis, the larger of the outgoing travel left and the incoming travel done
        /// over the window (deg).
        zone_deg: [f64; 6],
    },
}

impl WindowBounds {
    /// The bounds of a CP window of `b` cycles.
    pub fn cp(cout: &Cp, cinn: &Cp, corner: &Frame, b: u32) -> WindowBounds {
        let (out, inn) = (&cout.mv, &cinn.mv);
        let (lout, linn) = (cout.law(), cinn.law());
        let (l1, l2) = (length(out), length(inn));
        let zone = (l1 * (1.0 - lout.r_sample(lout.cycles() - b))).max(l2 * linn.r_sample(b));
        WindowBounds::Cp {
            corner: corner.p,
            zone_mm: zone,
            speed: (l1 * peak_rate(lout)).max(l2 * peak_rate(linn)),
            ori_rate: (ori_extent(out) * peak_rate(lout)).max(ori_extent(inn) * peak_rate(linn)),
        }
    }

    /// The bounds of a PTP window of `b` cycles.
    pub fn ptp(out: &PtpMove, inn: &PtpMove, b: u32) -> WindowBounds {
        let left = 1.0 - out.law.r_sample(out.law.cycles - b);
        let done = inn.law.r_sample(b);
        WindowBounds::Ptp {
            corner: core::array::from_fn(|i| out.to[i]),
            zone_deg: core::array::from_fn(|i| {
                ((out.to[i] - out.from[i]).abs() * left).max((inn.to[i] - inn.from[i]).abs() * done)
            }),
        }
    }

    /// The first bound the cycle from `prev` (the previous cycle's target, X..T) to `cur`
    /// (target, and commanded axes for PTP) breaks, as a message; `dt` the IPO cycle (s).
    pub fn check(&self, prev: &Frame, cur: &Frame, mk: &[f64], dt: f64) -> Option<String> {
        let slack = 1.0 + WINDOW_TOL_REL;
        match self {
            WindowBounds::Cp {
                corner,
                zone_mm,
                speed,
                ori_rate,
            } => {
                let d = norm(&sub(&cur.p, corner));
                if d > zone_mm * slack + ZONE_TOL_ABS {
                    return Some(format!(
                        "the TCP leaves the zone: {d:.6} mm > {zone_mm:.6} mm"
                    ));
                }
                let v = norm(&sub(&cur.p, &prev.p)) / dt;
                if v > speed * slack {
                    return Some(format!("path speed {v:.3} mm/s > {speed:.3} mm/s"));
                }
                let w = rot_angle_between(&cur.r, &prev.r) * RAD_TO_DEG / dt;
                if w > ori_rate * slack + ZONE_TOL_ABS / dt {
                    return Some(format!(
                        "reorientation rate {w:.3} deg/s > {ori_rate:.3} deg/s"
                    ));
                }
                None
            }
            WindowBounds::Mixed { corner, zone_mm } => {
                let d = norm(&sub(&cur.p, corner));
                if d > zone_mm * slack + ZONE_TOL_ABS {
                    return Some(format!(
                        "the TCP leaves the zone: {d:.6} mm > {zone_mm:.6} mm"
                    ));
                }
                None
            }
            WindowBounds::Ptp { corner, zone_deg } => {
                for i in 0..6 {
                    let d = (mk[i] - corner[i]).abs();
                    if d > zone_deg[i] * slack + ZONE_TOL_ABS {
                        return Some(format!(
                            "A{} leaves the zone: {d:.6}° > {:.6}°",
                            i + 1,
                            zone_deg[i]
                        ));
                    }
                }
                None
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rho3_t35::consts::DEG_TO_RAD;
    use rho3_t35::cp::AxisLimits;
    use rho3_t35::timelaw::Profile;
    use rho3_t35::{REALFELD, TTRAFO_GLOBAL};

    const AXES: AxisLimits = AxisLimits {
        vel: [1e6; 6],
        acc: [1e9; 6],
        jerk: [1e12; 6],
    };

    fn slot() -> (TTRAFO_GLOBAL, REALFELD, Frame) {
        let mut g = TTRAFO_GLOBAL::zeroed();
        rho3_md::piap120().init_slot(&mut g).unwrap();
        let mut mk = [0.0; 20];
        mk[..6].copy_from_slice(&[10.0, 5.0, -10.0, 20.0, 40.0, -30.0]);
        let mut rk = [0.0; 20];
        g.vtran(&mk, &mut rk).unwrap();
        let f = Frame::from_xyz_oat(
            [rk[0], rk[1], rk[2]],
            [rk[3] * DEG_TO_RAD, rk[4] * DEG_TO_RAD, rk[5] * DEG_TO_RAD],
        );
        (g, mk, f)
    }

    fn lin(g: &mut TTRAFO_GLOBAL, mk: &REALFELD, a: &Frame, b: &Frame, v: f64) -> Cp {
        let mut lim = crate::program::default_limits();
        lim.path.vel = v;
        Cp::fixed(
            CpMove::plan(
                g,
                mk,
                a,
                None,
                b,
                Ori::Var,
                &lim,
                &AXES,
                Profile::Trapezoid,
                100.0,
                0.012,
            )
            .unwrap(),
        )
    }

    fn shifted(f: &Frame, d: [f64; 3]) -> Frame {
        let mut x = *f;
        for (p, d) in x.p.iter_mut().zip(d) {
            *p += d;
        }
        x
    }

    #[test]
    fn the_radius_is_reduced_to_half_of_the_shorter_neighbour() {
        let (mut g, mk, t1) = slot();
        let c = shifted(&t1, [200.0, 0.0, 0.0]);
        let e = shifted(&c, [0.0, 60.0, 0.0]);
        let (m1, m2) = (
            lin(&mut g, &mk, &t1, &c, 1000.0),
            lin(&mut g, &mk, &c, &e, 1000.0),
        );
        let a = Approx {
            dis_mm: Some(100.0),
            ..Approx::default()
        };
        let w = cp_window(&m1, &m2, &c, &a, 0);
        assert!(w.cycles > 0);
        assert!(w.at_start <= 30.0 + 1e-9, "{w:?}");
        assert_eq!(
            w.reduced.as_deref(),
            Some("radius reduced to half of the shorter neighbour (60.0 mm)")
        );
        // The incoming move's path in the window is within the radius too.
        assert!(60.0 * m2.mv.law.r_sample(w.cycles) <= 30.0 + 1e-9);
        // A small radius is kept and bounds the window.
        let a = Approx {
            dis_mm: Some(10.0),
            ..Approx::default()
        };
        let w2 = cp_window(&m1, &m2, &c, &a, 0);
        assert!(w2.cycles < w.cycles && w2.at_start <= 10.0 + 1e-9, "{w2:?}");
        assert_eq!(w2.reduced, None);
        // One cycle more would break it.
        let n1 = m1.mv.law.cycles;
        let left = 200.0 * (1.0 - m1.mv.law.r_sample(n1 - w2.cycles - 1));
        let done = 60.0 * m2.mv.law.r_sample(w2.cycles + 1);
        assert!(left > 10.0 || done > 10.0, "{left} {done}");
    }

    #[test]
    fn the_window_stays_in_the_braking_and_the_starting_phases() {
        let (mut g, mk, t1) = slot();
        let c = shifted(&t1, [800.0, 0.0, 0.0]);
        let e = shifted(&c, [0.0, 800.0, 0.0]);
        let (m1, m2) = (
            lin(&mut g, &mk, &t1, &c, 1000.0),
            lin(&mut g, &mk, &c, &e, 1000.0),
        );
        let a = Approx {
            dis_mm: Some(300.0),
            ..Approx::default()
        };
        let w = cp_window(&m1, &m2, &c, &a, 0);
        let t = w.cycles as f64 * 0.012;
        assert!(t <= m1.mv.law.decel_time() + 1e-9 && t <= m2.mv.law.accel_time() + 1e-9);
        let why = w.reduced.clone().unwrap_or_default();
        assert!(
            why.starts_with("window bound by braking and starting"),
            "{why}"
        );
        // A window already taken at the start of the outgoing move leaves no overlap of three.
        let w3 = cp_window(&m1, &m2, &c, &a, m1.mv.law.cycles - 3);
        assert!(w3.cycles <= 3);
        // C_VEL: the window starts once the braking move is down to the percentage.
        let v = Approx {
            vel_pct: Some(50.0),
            ..Approx::default()
        };
        let wv = cp_window(&m1, &m2, &c, &v, 0);
        assert!(wv.cycles > 0 && wv.cycles < w.cycles, "{wv:?} {w:?}");
        let k = m1.mv.law.cycles - wv.cycles;
        assert!(rate_at(m1.law(), k) <= 0.5 * peak_rate(m1.law()) * (1.0 + 1e-9));
    }
}
