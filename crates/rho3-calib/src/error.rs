//! The errors of a calibration: bad files, bad data, and data that cannot calibrate.

use std::fmt;

/// An error of this crate. Every one is a clear message for the user (the CLI exits 2).
#[derive(Debug)]
pub enum CalibError {
    /// A file could not be read.
    Io {
        /// The file.
        file: String,
        /// The reason.
        source: std::io::Error,
    },
    /// A CSV file is malformed.
    Csv {
        /// The file.
        file: String,
        /// The line (1-based).
        line: usize,
        /// What is wrong.
        msg: String,
    },
    /// A TOML file (errors, registration) is malformed.
    Toml {
        /// The file.
        file: String,
        /// What is wrong.
        msg: String,
    },
    /// Machine data could not be loaded.
    Md(rho3_md::MdError),
    /// Fewer residuals than the free parameters need.
    TooFewPoses {
        /// The measured poses.
        poses: usize,
        /// Residuals per pose (3 or 6).
        rows: usize,
        /// Free parameters.
        free: usize,
        /// Poses needed at least.
        needed: usize,
    },
    /// The poses leave parameters unidentified that a good pose set identifies.
    PoorPoses {
        /// The parameters the poses do not identify.
        params: Vec<String>,
    },
    /// The measurements do not fit the nominal robot at all.
    NoFit {
        /// RMS position error after the best-fit registration (mm).
        rms_mm: f64,
        /// The best-fit scale factor between nominal and measured points.
        scale: f64,
        /// The limit on the RMS (mm).
        limit_mm: f64,
    },
    /// Measurements with orientations mixed with positions only, or the wrong kind for the
    /// options.
    Mixed(String),
    /// The candidate poses or the pose selection failed.
    Poses(String),
}

impl fmt::Display for CalibError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CalibError::Io { file, source } => write!(f, "{file}: cannot read: {source}"),
            CalibError::Csv { file, line, msg } => write!(f, "{file}:{line}: {msg}"),
            CalibError::Toml { file, msg } => write!(f, "{file}: {msg}"),
            CalibError::Md(e) => write!(f, "{e}"),
            CalibError::TooFewPoses {
                poses,
                rows,
                free,
                needed,
            } => write!(
                f,
                "too few poses: {poses} poses give {} residuals for {free} free parameters; \
                 measure at least {needed} poses (better 3 to 5 times as many)",
                poses * rows
            ),
            CalibError::PoorPoses { params } => write!(
                f,
                "the poses do not identify {}: measure poses that move every axis over its \
                 range (rho3 calibrate poses)",
                params.join(", ")
            ),
            CalibError::NoFit {
                rms_mm,
                scale,
                limit_mm,
            } => {
                write!(
                    f,
                    "the measurements do not fit the robot: {rms_mm:.1} mm RMS after the best \
                     registration (limit {limit_mm} mm)"
                )?;
                if (*scale - 1.0).abs() > 0.05 {
                    write!(
                        f,
                        "; measured distances are {scale:.4} times the nominal ones: \
                         wrong units? (x, y, z must be mm)"
                    )?;
                }
                write!(f, "; check the units, the axis order and the machine data")
            }
            CalibError::Mixed(m) | CalibError::Poses(m) => write!(f, "{m}"),
        }
    }
}

impl std::error::Error for CalibError {}

impl From<rho3_md::MdError> for CalibError {
    fn from(e: rho3_md::MdError) -> Self {
        CalibError::Md(e)
    }
}
