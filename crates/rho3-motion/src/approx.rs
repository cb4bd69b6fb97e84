//! Approximate positioning (blending) as a program asks for it: KUKA's C_DIS, C_PTP, C_ORI,
//! C_VEL (`approx = { dis_mm = 50 }`) and ABB's zones (`zone = "z50"`, with ABB's
//! predefined `zonedata`), and what a run applied. The blend itself is made by the core
//! (`rho3_t35::path::blend`); the run decides the window (see `docs/cp-motion.md`).

/// An approximation requested on a move's end point (it blends into the next move). Every
/// criterion given must hold at the start of the blend window; a CP move uses `dis_mm`,
/// `ori_deg` and `vel_pct`, a PTP move `ptp_pct`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Approx {
    /// C_DIS: the blend starts when the TCP's remaining path to the end point is at most this
    /// (mm; for a CIRC the arc length, so the TCP is then inside the sphere of that radius).
    pub dis_mm: Option<f64>,
    /// C_PTP: the blend starts when every axis has at most this percentage of half its travel
    /// left (percent, 0 < x ≤ 100; 100 % = from the middle of the move).
    pub ptp_pct: Option<f64>,
    /// C_ORI: the blend starts when the remaining reorientation is at most this (deg).
    pub ori_deg: Option<f64>,
    /// C_VEL: the blend starts when the braking move has slowed to this percentage of its
    /// peak path speed (percent, 0 < x ≤ 100).
    pub vel_pct: Option<f64>,
    /// The ABB zone the values came from (`z50`), for the summary.
    pub zone: Option<&'static str>,
}

impl Approx {
    /// Some criterion for a CP move is given.
    pub fn has_cp(&self) -> bool {
        self.dis_mm.is_some() || self.ori_deg.is_some() || self.vel_pct.is_some()
    }

    /// The requested approximation as the summary shows it: `dis 50 mm`, `z50 (dis 50 mm,
    /// ori 7.5°)`, `ptp 50 %`, `vel 60 %`.
    pub fn describe(&self, ptp: bool) -> String {
        let mut v = Vec::new();
        if ptp {
            if let Some(x) = self.ptp_pct {
                v.push(format!("ptp {} %", rho3_md::tree::fmt_num(x)));
            }
        } else {
            if let Some(x) = self.dis_mm {
                v.push(format!("dis {} mm", rho3_md::tree::fmt_num(x)));
            }
            if let Some(x) = self.ori_deg {
                v.push(format!("ori {}°", rho3_md::tree::fmt_num(x)));
            }
            if let Some(x) = self.vel_pct {
                v.push(format!("vel {} %", rho3_md::tree::fmt_num(x)));
            }
        }
        let s = v.join(", ");
        match self.zone {
            Some(z) => format!("{z} ({s})"),
            None => s,
        }
    }
}

/// One row of ABB's predefined `zonedata`: name, `pzone_tcp` (mm), `pzone_ori` (mm),
/// `zone_ori` (deg).
pub type ZoneRow = (&'static str, f64, f64, f64);

/// ABB's predefined zones (RAPID reference, `zonedata`): the TCP zone radius `pzone_tcp`,
/// the reorientation zone radius `pzone_ori` and the largest reorientation in the zone
/// `zone_ori`. `fine` is an exact stop. A zone here is `dis_mm = pzone_tcp` with
/// `ori_deg = zone_ori`; `pzone_ori` (≥ `pzone_tcp`) has no separate use, because this
/// blend reorients over the same window as it moves.
pub const ABB_ZONES: &[ZoneRow] = &[
    ("z0", 0.3, 0.3, 0.03),
    ("z1", 1.0, 1.0, 0.1),
    ("z5", 5.0, 8.0, 0.8),
    ("z10", 10.0, 15.0, 1.5),
    ("z15", 15.0, 23.0, 2.3),
    ("z20", 20.0, 30.0, 3.0),
    ("z30", 30.0, 45.0, 4.5),
    ("z40", 40.0, 60.0, 6.0),
    ("z50", 50.0, 75.0, 7.5),
    ("z60", 60.0, 90.0, 9.0),
    ("z80", 80.0, 120.0, 12.0),
    ("z100", 100.0, 150.0, 15.0),
    ("z150", 150.0, 225.0, 23.0),
    ("z200", 200.0, 300.0, 30.0),
];

/// The ABB zone `name`: `Ok(None)` for `fine` (an exact stop), `Err(())` for an unknown name.
#[allow(clippy::result_unit_err)]
pub fn abb_zone(name: &str) -> Result<Option<Approx>, ()> {
    if name == "fine" {
        return Ok(None);
    }
    let row = ABB_ZONES.iter().find(|z| z.0 == name).ok_or(())?;
    Ok(Some(Approx {
        dis_mm: Some(row.1),
        ori_deg: Some(row.3),
        zone: Some(row.0),
        ..Approx::default()
    }))
}

/// What a run did with a move's requested approximation.
#[derive(Clone, Debug, PartialEq)]
pub enum Applied {
    /// None was requested: an exact stop.
    ExactStop,
    /// Blended into the next move over `window_s` seconds (whole IPO cycles), starting with
    /// `dis_mm` of path left (CP) or `pct` percent of half the travel left (PTP); `reduced`
    /// says why it is less than requested.
    Blended {
        /// Length of the window (s).
        window_s: f64,
        /// The TCP path left at the window's start (mm; CP moves).
        dis_mm: Option<f64>,
        /// The percentage of half the axis travel left at the window's start (PTP moves).
        pct: Option<f64>,
        /// Why the window is smaller than the request gives, if it is.
        reduced: Option<String>,
    },
    /// Requested but not applied: an exact stop, with the reason (the last move, a pair of
    /// kinds not blended, `--no-approx`, a limit the look-ahead found).
    Ignored(String),
}
