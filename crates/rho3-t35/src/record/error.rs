//! `TRANS_ERR` codes. They cross the C ABI: the numbers are stable, and a retired number is
//! never reused.

/// A `TRANS_ERR` code other than 0. `TransErr as i16` is the number firmware sees.
/// `Display` is `TRANS_ERR <code>: <text>`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, thiserror::Error)]
#[error("TRANS_ERR {}: {}", self.code(), self.text())]
#[repr(i16)]
pub enum TransErr {
    /// 1, VTRAN: `CA_QUAD < −EPS_M5`, a degenerate orientation matrix.
    DegenerateOrientation = 1,
    /// 2, RTRAN: the wrist point is beyond the arm's reach (`ARG_WURZ < −EPS`, stretched side).
    OutOfReach = 2,
    /// 3, RTRAN: the wrist point is inside the arm's inner reach limit (folded side,
    /// nearer axis 2 than |L2 − L56|).
    InsideInnerLimit = 3,
    /// 4, RTRAN: the wrist point lies on axis 2 (shoulder singularity).
    ShoulderSingular = 4,
    /// 5, RTRAN: `LHW_QUAD < −EPS_LHW`. Reserved: impossible without a lateral offset.
    LhwQuad = 5,
    /// 6, RTRAN: the IK did not converge within `MAX_ITER` outer iterations.
    NotConverged = 6,
    /// 7: a non-finite (NaN or infinite) input value.
    NonFinite = 7,
    /// 8: KIN outside 1..10.
    KinOutOfRange = 8,
    /// 9: the KIN slot is not initialised (`TRAFO_INIT35` has not succeeded on it).
    NotInitialised = 9,
    /// 10: invalid machine data (`TRAFO_INIT35` rejected the `TTRAN`).
    InvalidMachineData = 10,
    /// 11: a null pointer was passed (C ABI only).
    NullPointer = 11,
    /// 12: the machine-data file could not be read or parsed (C ABI only).
    MachineDataFile = 12,
    /// 13: an internal failure was caught at the C boundary (a bug: please report).
    Internal = 13,
    /// 14: a finite input outside the documented domain ([`crate::domain`]: angles beyond
    /// ±1e6°, positions and lengths beyond ±1e5 mm, coupling factors beyond ±10).
    OutOfDomain = 14,
    /// 15, RTRAN: the pose has solutions, but none in the requested configuration.
    ConfigNotFound = 15,
}

/// `TRANS_ERR` value of a successful call.
pub const TRANS_OK: i16 = 0;

impl TransErr {
    /// Every code, in numeric order.
    pub const ALL: [TransErr; 15] = [
        Self::DegenerateOrientation,
        Self::OutOfReach,
        Self::InsideInnerLimit,
        Self::ShoulderSingular,
        Self::LhwQuad,
        Self::NotConverged,
        Self::NonFinite,
        Self::KinOutOfRange,
        Self::NotInitialised,
        Self::InvalidMachineData,
        Self::NullPointer,
        Self::MachineDataFile,
        Self::Internal,
        Self::OutOfDomain,
        Self::ConfigNotFound,
    ];

    /// The number firmware sees.
    pub const fn code(self) -> i16 {
        self as i16
    }

    /// The code for a number, if it is one.
    pub fn from_code(code: i16) -> Option<Self> {
        Self::ALL.iter().copied().find(|e| e.code() == code)
    }

    /// A short, static English text.
    pub const fn text(self) -> &'static str {
        match self {
            Self::DegenerateOrientation => "VTRAN: degenerate orientation (CA_QUAD < -EPS_M5)",
            Self::OutOfReach => "RTRAN: wrist point beyond the arm's reach",
            Self::InsideInnerLimit => "RTRAN: wrist point inside the arm's inner reach limit",
            Self::ShoulderSingular => "RTRAN: wrist point on axis 2 (shoulder singularity)",
            Self::LhwQuad => "RTRAN: LHW_QUAD < -EPS_LHW (reserved)",
            Self::NotConverged => "RTRAN: inverse kinematics did not converge",
            Self::NonFinite => "non-finite input value",
            Self::KinOutOfRange => "KIN outside 1..10",
            Self::NotInitialised => "KIN slot not initialised",
            Self::InvalidMachineData => "invalid machine data",
            Self::NullPointer => "null pointer",
            Self::MachineDataFile => "machine-data file could not be read or parsed",
            Self::Internal => "internal failure caught at the C boundary",
            Self::OutOfDomain => "input outside the documented domain",
            Self::ConfigNotFound => "RTRAN: no solution in the requested configuration",
        }
    }
}

/// The static text of any `TRANS_ERR` value, 0 included.
pub fn trans_err_text(code: i16) -> &'static str {
    match TransErr::from_code(code) {
        Some(e) => e.text(),
        None if code == TRANS_OK => "ok",
        None => "unknown TRANS_ERR code",
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_ordered_stable_and_round_trip() {
        for (i, e) in TransErr::ALL.iter().enumerate() {
            assert!(i == 0 || TransErr::ALL[i - 1].code() < e.code());
            assert_eq!(TransErr::from_code(e.code()), Some(*e));
        }
        assert_eq!(TransErr::ConfigNotFound.code(), 15);
        assert_eq!(TransErr::from_code(0), None);
        assert_eq!(trans_err_text(0), "ok");
        assert_eq!(trans_err_text(999), "unknown TRANS_ERR code");
        assert_eq!(TransErr::OutOfReach.code(), 2);
        assert_eq!(TransErr::ShoulderSingular.code(), 4);
    }

    #[test]
    fn display_is_the_code_and_its_text() {
        extern crate std;
        use std::string::ToString;
        assert_eq!(
            TransErr::OutOfReach.to_string(),
            "TRANS_ERR 2: RTRAN: wrist point beyond the arm's reach"
        );
        for e in TransErr::ALL {
            assert_eq!(
                e.to_string(),
                std::format!("TRANS_ERR {}: {}", e.code(), e.text())
            );
        }
        let _: &dyn core::error::Error = &TransErr::Internal;
    }
}
