//! The program of one LIN or CIRC move given by its values (`rho3 lin`, `rho3 circ`),
//! checked as a program file is.

use crate::var::CpVel;
use rho3_md::{Loc, MdError};
use rho3_t35::df_lin::Ori;
use rho3_t35::timelaw::{Profile, IPO_DEFAULT_S, IPO_MAX_S, IPO_MIN_S};

use super::reader::{percent, positive};
use super::{default_limits, Move, MoveKind, Program, DEFAULT_ACCEL_MM_S2};

/// Where a single move starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    /// Axes MK1..MK6 (deg).
    Axes([f64; 6]),
    /// A pose X, Y, Z (mm), O, A, T (deg); the start axes are its RTRANP35 solution nearest
    /// all-zero axes.
    Pose([f64; 6]),
}

/// One LIN or CIRC move given by its values rather than a file (`rho3 lin`, `rho3 circ`):
/// [`Program::single_move`] checks them as a program file's are checked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SingleMove {
    /// The start.
    pub start: Start,
    /// The target pose X, Y, Z (mm), O, A, T (deg).
    pub to: [f64; 6],
    /// CIRC: the auxiliary point X, Y, Z (mm); `None`: a LIN move.
    pub via: Option<[f64; 3]>,
    /// Path speed (mm/s).
    pub speed_mm_s: f64,
    /// Path acceleration and deceleration (mm/s²); the jerk is ten times it.
    pub accel_mm_s2: f64,
    /// Orientation mode; `None`: `var` for LIN, `path` for CIRC.
    pub ori: Option<Ori>,
    /// The IPO cycle (ms).
    pub ipo_ms: f64,
    /// The time law.
    pub profile: Profile,
    /// Override (percent of the speeds).
    pub override_pct: f64,
}

impl SingleMove {
    /// A move from `start` to `to` with the defaults of a program file's keys (speed 1000
    /// mm/s as `rho3 lin` has it, acceleration [`DEFAULT_ACCEL_MM_S2`], IPO 12 ms, trapezoid,
    /// override 100 %).
    pub fn new(start: Start, to: [f64; 6]) -> SingleMove {
        SingleMove {
            start,
            to,
            via: None,
            speed_mm_s: 1000.0,
            accel_mm_s2: DEFAULT_ACCEL_MM_S2,
            ori: None,
            ipo_ms: IPO_DEFAULT_S * 1000.0,
            profile: Profile::Trapezoid,
            override_pct: 100.0,
        }
    }
}

/// A value of a [`SingleMove`] that breaks its rule.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SingleKey {
    /// [`SingleMove::speed_mm_s`].
    Speed,
    /// [`SingleMove::accel_mm_s2`].
    Accel,
    /// [`SingleMove::override_pct`].
    Override,
    /// [`SingleMove::ipo_ms`].
    IpoMs,
}

impl SingleKey {
    /// The program-file key of the value.
    pub fn key(self) -> &'static str {
        match self {
            SingleKey::Speed => "speed_mm_s",
            SingleKey::Accel => "accel_mm_s2",
            SingleKey::Override => "override_pct",
            SingleKey::IpoMs => "ipo_ms",
        }
    }

    /// The rule the value must keep.
    pub fn rule(self) -> String {
        match self {
            SingleKey::Speed | SingleKey::Accel => "must be a finite number > 0".into(),
            SingleKey::Override => "must be in 0 < x <= 100".into(),
            SingleKey::IpoMs => format!(
                "must be {} to {}",
                rho3_md::tree::fmt_num(IPO_MIN_S * 1000.0),
                rho3_md::tree::fmt_num(IPO_MAX_S * 1000.0)
            ),
        }
    }
}

/// Why a [`SingleMove`] makes no program.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SingleMoveError {
    /// A value out of its range.
    #[error("{} {}, got {}", .key.key(), .key.rule(), rho3_md::tree::fmt_num(*.got))]
    Range {
        /// Which value.
        key: SingleKey,
        /// What it is.
        got: f64,
    },
    /// The orientation mode `path` on a LIN move.
    #[error("orientation `path` is for CIRC moves only")]
    PathOnLin,
    /// The start pose has no solution.
    #[error("the start pose has no solution: {0}")]
    StartPose(rho3_t35::TransErr),
    /// The machine data does not install (needed to solve a start pose).
    #[error(transparent)]
    Md(#[from] MdError),
}

/// The range of `program.ipo_ms` and [`SingleMove::ipo_ms`] (ms).
pub fn ipo_ms_ok(x: f64) -> bool {
    (IPO_MIN_S * 1000.0..=IPO_MAX_S * 1000.0).contains(&x)
}

impl Program {
    /// The program of one LIN or CIRC move, checked as a program file is: the speeds and the
    /// override in range, the IPO cycle within [`IPO_MIN_S`]..[`IPO_MAX_S`]. A start pose is
    /// solved on `md` (RTRANP35, the solution nearest all-zero axes). Messages name the move
    /// `<command line>`.
    pub fn single_move(
        m: &SingleMove,
        md: &rho3_md::MachineData,
    ) -> Result<Program, SingleMoveError> {
        let range = |key, got: f64, ok: bool| {
            if ok {
                Ok(got)
            } else {
                Err(SingleMoveError::Range { key, got })
            }
        };
        let circ = m.via.is_some();
        let ori = match m.ori {
            None if circ => Ori::Path,
            None => Ori::Var,
            Some(Ori::Path) if !circ => return Err(SingleMoveError::PathOnLin),
            Some(o) => o,
        };
        let speed = range(SingleKey::Speed, m.speed_mm_s, positive(m.speed_mm_s))?;
        let accel = range(SingleKey::Accel, m.accel_mm_s2, positive(m.accel_mm_s2))?;
        range(SingleKey::Override, m.override_pct, percent(m.override_pct))?;
        let ipo_ms = range(SingleKey::IpoMs, m.ipo_ms, ipo_ms_ok(m.ipo_ms))?;
        let start = match m.start {
            Start::Axes(a) => a,
            Start::Pose(p) => {
                let mut t35 = rho3_t35::T35::default();
                md.install(&mut t35, 1)?;
                let mut rk = [0.0; 20];
                rk[..6].copy_from_slice(&p);
                let mut mk = [0.0; 20];
                t35.slot_mut(1)
                    .and_then(|g| g.rtran(&rk, &mut mk))
                    .map_err(SingleMoveError::StartPose)?;
                [mk[0], mk[1], mk[2], mk[3], mk[4], mk[5]]
            }
        };
        let mut lim = default_limits();
        lim.path.vel = speed;
        lim.path.acc = accel;
        lim.path.dec = accel;
        lim.path.jerk = 10.0 * accel;
        let kind = match m.via {
            None => MoveKind::Lin { to: m.to, ori, lim },
            Some(via) => MoveKind::Circ {
                via,
                to: m.to,
                ori,
                lim,
            },
        };
        let name = if circ { "circ" } else { "lin" };
        Ok(Program {
            file: COMMAND_LINE.into(),
            name: format!("rho3 {name}"),
            ipo_s: ipo_ms / 1000.0,
            profile: m.profile,
            start,
            moves: vec![Move {
                name: name.into(),
                loc: Loc::file_only(COMMAND_LINE),
                kind,
                override_pct: m.override_pct,
                approx: None,
                cp_vel: CpVel::Constant,
                sing_ori_tol_deg: None,
            }],
        })
    }
}

/// The file name of a [`Program::single_move`].
pub const COMMAND_LINE: &str = "<command line>";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_single_move_is_checked_as_a_program_is() {
        let md = rho3_md::piap120();
        let m = SingleMove::new(
            Start::Axes([0.0, 0.0, 0.0, -90.0, 90.0, 0.0]),
            [1200.0, 600.0, 1000.0, 30.0, 10.0, 180.0],
        );
        let p = Program::single_move(&m, &md).unwrap();
        assert_eq!(
            (p.file.as_str(), p.ipo_s, p.moves.len()),
            (COMMAND_LINE, 0.012, 1)
        );
        match p.moves[0].kind {
            MoveKind::Lin { ori, lim, .. } => {
                assert_eq!(ori, Ori::Var);
                assert_eq!((lim.path.vel, lim.path.jerk), (1000.0, 23000.0));
            }
            _ => panic!(),
        }
        let bad = |f: &dyn Fn(&mut SingleMove)| {
            let mut x = m;
            f(&mut x);
            Program::single_move(&x, &md).unwrap_err().to_string()
        };
        assert_eq!(
            bad(&|x| x.speed_mm_s = -5.0),
            "speed_mm_s must be a finite number > 0, got -5"
        );
        assert_eq!(
            bad(&|x| x.ipo_ms = 0.05),
            "ipo_ms must be 0.1 to 100, got 0.05"
        );
        assert_eq!(
            bad(&|x| x.override_pct = 0.0),
            "override_pct must be in 0 < x <= 100, got 0"
        );
        assert_eq!(
            bad(&|x| x.ori = Some(Ori::Path)),
            "orientation `path` is for CIRC moves only"
        );
        let e = bad(&|x| x.start = Start::Pose([5000.0, 0.0, 1000.0, 0.0, 90.0, 0.0]));
        assert!(
            e.starts_with("the start pose has no solution: TRANS_ERR 2: "),
            "{e}"
        );
        let mut c = m;
        c.via = Some([700.0, 1300.0, 1200.0]);
        c.start = Start::Pose([0.0, 1430.0, 1311.0, 90.0, 0.0, 180.0]);
        let p = Program::single_move(&c, &md).unwrap();
        assert!(matches!(
            p.moves[0].kind,
            MoveKind::Circ { ori: Ori::Path, .. }
        ));
    }
}
