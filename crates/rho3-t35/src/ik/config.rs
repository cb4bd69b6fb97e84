//! Configuration labels of IK solutions: three geometric flags and a branch index.
//!
//! - **Shoulder**: the wrist point W in front of or behind axis 1, i.e. the sign of
//!   `ρ = W·e_r`, the horizontal distance of W from axis 1 measured along the direction the
//!   arm faces (`e_r = (−sin θ1, cos θ1, 0)`, the side of the shoulder offset L3).
//! - **Elbow**: W above or below the line of the lower arm (axis 2 to axis 3). "Above" is the
//!   side the forearm points to in the home pose (θ3 = 0, forearm horizontal and forward):
//!   `cos(θ3 + γ) > 0`, γ = atan2(L4, L5). The stretched and the folded arm, `cos(θ3 + γ)`
//!   = 0, are the boundary.
//! - **Wrist**: the sign of axis 5 as the machine counts it, `PM_1·θ5` normalised to
//!   (−180°, 180°] (the sign of MK5 when F1 = 0).
//!
//! This arm has up to 12 solutions, so the flags (8 combinations) cannot tell them apart.
//! The **branch index** numbers the solutions that share all three flags by ascending
//! normalised θ5 (then θ1): 0, 1, … It moves only where two solutions with the same flags
//! merge (a singular pose) or exchange their θ5 order, so it stays put under small changes of
//! a non-singular pose.
//!
//! Mappings (see docs/kinematics.md): KUKA Status `S = 1·back + 2·above + 4·(A5 < 0)` (the
//! issue's reading: bit 2 = W in front of the A2–A3 line); ABB `cfx = 4·back + 2·below +
//! 1·(A5 < 0)`. ABB's cf1, cf4, cf6 are the quadrants of the unwrapped axis values, not
//! branch properties; `trafo` computes them.

use crate::dk::{Arm, ArmSinCos};

/// The configuration label of one solution.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Config {
    /// W behind axis 1.
    pub back: bool,
    /// W below the lower-arm line (`cos(θ3 + γ) < 0`).
    pub below: bool,
    /// Axis 5 negative as the machine counts it.
    pub wrist_neg: bool,
    /// Branch index among the solutions with the same three flags.
    pub index: u8,
}

/// Bit of [`Config::to_byte`]: W behind axis 1.
pub const CFG_BACK: u8 = 1;
/// Bit of [`Config::to_byte`]: W below the lower-arm line.
pub const CFG_BELOW: u8 = 2;
/// Bit of [`Config::to_byte`]: axis 5 negative.
pub const CFG_WRIST_NEG: u8 = 4;
/// Shift of the branch index in [`Config::to_byte`] (bits 3..7).
pub const CFG_INDEX_SHIFT: u8 = 3;
/// Largest branch index a byte holds.
pub const CFG_INDEX_MAX: u8 = 31;

impl Config {
    /// The flags of DH joint variables `th` (rad) of `arm`, with the sign `pm` (`PM_1`),
    /// branch index 0.
    pub fn flags(arm: &Arm, th: &[f64; 6], pm: f64) -> Config {
        let a = ArmSinCos::new(th[0], th[1], th[2]);
        let rho = arm.l3 - arm.l2 * a.s2 - arm.l4 * a.s23 + arm.l5 * a.c23;
        let (s3, c3) = libm::sincos(th[2]);
        let t5 = crate::frame::normalise(pm * th[4]);
        Config {
            back: rho < 0.0,
            below: c3 * arm.l5 - s3 * arm.l4 < 0.0,
            wrist_neg: t5 < 0.0,
            index: 0,
        }
    }

    /// The three flags as bits (no index): bit 0 back, bit 1 below, bit 2 wrist negative.
    pub fn flag_bits(&self) -> u8 {
        ((self.back as u8) * CFG_BACK)
            | ((self.below as u8) * CFG_BELOW)
            | ((self.wrist_neg as u8) * CFG_WRIST_NEG)
    }

    /// The C ABI byte: [`Config::flag_bits`] plus the index in bits 3..7.
    pub fn to_byte(&self) -> u8 {
        self.flag_bits() | (self.index.min(CFG_INDEX_MAX) << CFG_INDEX_SHIFT)
    }

    /// The inverse of [`Config::to_byte`].
    pub fn from_byte(b: u8) -> Config {
        Config {
            back: b & CFG_BACK != 0,
            below: b & CFG_BELOW != 0,
            wrist_neg: b & CFG_WRIST_NEG != 0,
            index: b >> CFG_INDEX_SHIFT,
        }
    }

    /// KUKA's Status `S`: 1 = W behind A1, 2 = W in front of (above) the A2–A3 line,
    /// 4 = A5 < 0.
    pub fn kuka_status(&self) -> u8 {
        (self.back as u8) | (!self.below as u8) << 1 | (self.wrist_neg as u8) << 2
    }

    /// ABB's `cfx` (0..7): 4 = W behind axis 1, 2 = W below the lower arm, 1 = axis 5 < 0.
    pub fn abb_cfx(&self) -> u8 {
        (self.back as u8) << 2 | (self.below as u8) << 1 | (self.wrist_neg as u8)
    }

    /// The flags from KUKA's Status (index 0).
    pub fn from_kuka_status(s: u8) -> Config {
        Config {
            back: s & 1 != 0,
            below: s & 2 == 0,
            wrist_neg: s & 4 != 0,
            index: 0,
        }
    }

    /// The flags from ABB's cfx (index 0).
    pub fn from_abb_cfx(c: u8) -> Config {
        Config {
            back: c & 4 != 0,
            below: c & 2 != 0,
            wrist_neg: c & 1 != 0,
            index: 0,
        }
    }

    /// Same three flags (the index aside).
    pub fn same_flags(&self, o: &Config) -> bool {
        self.flag_bits() == o.flag_bits()
    }
}

impl core::fmt::Display for Config {
    /// `front|back,up|down,pos|neg,INDEX`, e.g. `front,up,pos,0`.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "{},{},{},{}",
            if self.back { "back" } else { "front" },
            if self.below { "down" } else { "up" },
            if self.wrist_neg { "neg" } else { "pos" },
            self.index
        )
    }
}

/// Why a configuration label did not parse.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ConfigParseError;

impl core::str::FromStr for Config {
    type Err = ConfigParseError;

    /// Accepts `front|back,up|down,pos|neg[,INDEX]`, `S=<0..7>[,INDEX]` (KUKA Status) and
    /// `cfx=<0..7>[,INDEX]` (ABB); the index defaults to 0.
    fn from_str(s: &str) -> Result<Config, ConfigParseError> {
        let mut it = s.split(',').map(str::trim);
        let first = it.next().ok_or(ConfigParseError)?;
        let num = |x: &str| x.parse::<u8>().map_err(|_| ConfigParseError);
        let mut cfg = if let Some(v) = first.strip_prefix("S=") {
            let v = num(v)?;
            if v > 7 {
                return Err(ConfigParseError);
            }
            Config::from_kuka_status(v)
        } else if let Some(v) = first.strip_prefix("cfx=") {
            let v = num(v)?;
            if v > 7 {
                return Err(ConfigParseError);
            }
            Config::from_abb_cfx(v)
        } else {
            let back = match first {
                "front" => false,
                "back" => true,
                _ => return Err(ConfigParseError),
            };
            let below = match it.next() {
                Some("up") => false,
                Some("down") => true,
                _ => return Err(ConfigParseError),
            };
            let wrist_neg = match it.next() {
                Some("pos") => false,
                Some("neg") => true,
                _ => return Err(ConfigParseError),
            };
            Config {
                back,
                below,
                wrist_neg,
                index: 0,
            }
        };
        if let Some(i) = it.next() {
            let i = num(i)?;
            if i > CFG_INDEX_MAX {
                return Err(ConfigParseError);
            }
            cfg.index = i;
        }
        if it.next().is_some() {
            return Err(ConfigParseError);
        }
        Ok(cfg)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::piap_arm as piap120;

    #[test]
    fn home_pose_is_front_up_pos() {
        let c = Config::flags(&piap120(), &[0.0, 0.0, 0.0, 0.0, 0.5, 0.0], 1.0);
        assert_eq!((c.back, c.below, c.wrist_neg), (false, false, false));
        assert_eq!(c.kuka_status(), 2);
        assert_eq!(c.abb_cfx(), 0);
    }

    #[test]
    fn flags_follow_the_geometry() {
        let a = piap120();
        // Arm swung over the top: W behind axis 1.
        assert!(Config::flags(&a, &[0.0, 1.8, 0.0, 0.0, 0.5, 0.0], 1.0).back);
        // Elbow folded past the stretched line.
        assert!(Config::flags(&a, &[0.0, 0.0, 2.0, 0.0, 0.5, 0.0], 1.0).below);
        // PM_1 = −1 turns the machine's sign of axis 5.
        assert!(Config::flags(&a, &[0.0, 0.0, 0.0, 0.0, 0.5, 0.0], -1.0).wrist_neg);
    }

    #[test]
    fn byte_kuka_abb_and_text_round_trip() {
        for bits in 0..8u8 {
            for index in [0u8, 1, 5, 31] {
                let c = Config {
                    back: bits & 1 != 0,
                    below: bits & 2 != 0,
                    wrist_neg: bits & 4 != 0,
                    index,
                };
                assert_eq!(Config::from_byte(c.to_byte()), c);
                let k = Config::from_kuka_status(c.kuka_status());
                let b = Config::from_abb_cfx(c.abb_cfx());
                assert!(k.same_flags(&c) && b.same_flags(&c));
                let mut text = [0u8; 32];
                let n = {
                    use core::fmt::Write;
                    struct W<'a>(&'a mut [u8], usize);
                    impl Write for W<'_> {
                        fn write_str(&mut self, s: &str) -> core::fmt::Result {
                            self.0[self.1..self.1 + s.len()].copy_from_slice(s.as_bytes());
                            self.1 += s.len();
                            Ok(())
                        }
                    }
                    let mut w = W(&mut text, 0);
                    write!(w, "{c}").unwrap();
                    w.1
                };
                let s = core::str::from_utf8(&text[..n]).unwrap();
                assert_eq!(s.parse::<Config>(), Ok(c), "{s}");
            }
        }
        assert_eq!("S=2".parse::<Config>().map(|c| c.abb_cfx()), Ok(0));
        assert_eq!("cfx=7,3".parse::<Config>().map(|c| c.index), Ok(3));
        for bad in [
            "",
            "front",
            "front,up",
            "S=8",
            "cfx=1,99",
            "left,up,pos",
            "front,up,pos,1,2",
        ] {
            assert_eq!(bad.parse::<Config>(), Err(ConfigParseError), "{bad}");
        }
    }
}
