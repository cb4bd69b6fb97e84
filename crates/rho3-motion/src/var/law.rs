//! A CP move's samples of r, whichever way they were planned: the time law of the
//! programmed speed (`cp_vel = "constant"`, the rho3 controller's) or the table the
//! path-speed planner wrote (`cp_vel = "var"`), behind one interface for the run, the
//! look-ahead and the reports.

use std::sync::Arc;

use rho3_t35::cp::CpMove;
use rho3_t35::timelaw::TimeLaw;

use super::VarLaw;

/// The path speed of CP moves: the program key `cp_vel`, KUKA's `$CP_VEL_TYPE`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum CpVel {
    /// The programmed path speed throughout; an axis over its limit stops the program (the
    /// rho3 controller, KUKA `#CONSTANT`). The default.
    #[default]
    Constant,
    /// The path speed planned ahead within every axis and Cartesian limit, reduced only
    /// where it must be (KUKA `#VAR_ALL`, ABB's automatic reduction).
    Var,
}

impl CpVel {
    /// Its name in programs and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            CpVel::Constant => "constant",
            CpVel::Var => "var",
        }
    }

    /// From its name.
    pub fn from_name(s: &str) -> Option<CpVel> {
        match s {
            "constant" => Some(CpVel::Constant),
            "var" => Some(CpVel::Var),
            _ => None,
        }
    }
}

/// A planned CP move with its samples.
#[derive(Clone, Debug)]
pub struct Cp {
    /// The move (geometry, orientation, wrist patches, the time law of the programmed speed).
    pub mv: CpMove,
    /// The planner's samples under `cp_vel = "var"`; `None`: the time law's (under `var`
    /// too, when the programmed speed holds).
    pub var: Option<Arc<VarLaw>>,
    /// How its path speed was asked for.
    pub cp_vel: CpVel,
    /// Wall time of the path-speed plan (ns; 0 under `constant`).
    pub plan_ns: u64,
}

/// The interface of a move's samples of r (controller clock: cycle k at k·Δt).
pub trait Law {
    /// N, the number of IPO cycles.
    fn cycles(&self) -> u32;
    /// r at sample k (0..=N); exactly 1.0 at k ≥ N.
    fn r_sample(&self, k: u32) -> f64;
    /// dr/dt at sample k (1/s).
    fn rate_at(&self, k: u32) -> f64;
    /// The largest dr/dt (1/s).
    fn peak_rate(&self) -> f64;
    /// Time from the start while r's speed rises (s): the starting phase a blend may use.
    fn accel_time(&self) -> f64;
    /// Time to the end while r's speed falls (s): the braking phase a blend may use.
    fn decel_time(&self) -> f64;
}

impl Law for TimeLaw {
    fn cycles(&self) -> u32 {
        self.cycles
    }
    fn r_sample(&self, k: u32) -> f64 {
        TimeLaw::r_sample(self, k)
    }
    fn rate_at(&self, k: u32) -> f64 {
        self.at(k as f64 * self.ipo * self.scale).1 * self.scale
    }
    fn peak_rate(&self) -> f64 {
        self.vel * self.scale
    }
    fn accel_time(&self) -> f64 {
        TimeLaw::accel_time(self)
    }
    fn decel_time(&self) -> f64 {
        TimeLaw::decel_time(self)
    }
}

impl Law for VarLaw {
    fn cycles(&self) -> u32 {
        (self.r.len() - 1) as u32
    }
    fn r_sample(&self, k: u32) -> f64 {
        self.r.get(k as usize).copied().unwrap_or(1.0)
    }
    fn rate_at(&self, k: u32) -> f64 {
        self.rate.get(k as usize).copied().unwrap_or(0.0)
    }
    fn peak_rate(&self) -> f64 {
        self.rate.iter().copied().fold(0.0, f64::max)
    }
    fn accel_time(&self) -> f64 {
        let k = self.rate.windows(2).position(|w| w[1] < w[0]).unwrap_or(0);
        k as f64 * self.ipo
    }
    fn decel_time(&self) -> f64 {
        let n = self.rate.len();
        let k = self
            .rate
            .windows(2)
            .rposition(|w| w[1] > w[0])
            .map_or(0, |i| i + 1);
        (n - 1 - k.min(n - 1)) as f64 * self.ipo
    }
}

impl Cp {
    /// A move on its time law alone (`cp_vel = "constant"`).
    pub fn fixed(mv: CpMove) -> Cp {
        Cp {
            mv,
            var: None,
            cp_vel: CpVel::Constant,
            plan_ns: 0,
        }
    }

    /// Its samples.
    pub fn law(&self) -> &dyn Law {
        match &self.var {
            Some(v) => v.as_ref(),
            None => &self.mv.law,
        }
    }

    /// r at sample k.
    pub fn r(&self, k: u32) -> f64 {
        self.law().r_sample(k)
    }

    /// N.
    pub fn cycles(&self) -> u32 {
        self.law().cycles()
    }
}
