//! The errors of a calibration: bad files, bad data, and data that cannot calibrate.

/// An error of this crate. Every one is a clear message for the user (the CLI exits 2).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CalibError {
    /// A file could not be read.
    #[error("{file}: cannot read: {source}")]
    Io {
        /// The file.
        file: String,
        /// The reason.
        source: std::io::Error,
    },
    /// A CSV file is malformed (the file, line and row are in the message).
    #[error(transparent)]
    Csv(#[from] rho3_io::CsvError),
    /// A TOML file (errors, registration) is malformed.
    #[error("{file}: {msg}")]
    Toml {
        /// The file.
        file: String,
        /// What is wrong.
        msg: String,
    },
    /// Machine data could not be loaded.
    #[error(transparent)]
    Md(#[from] rho3_md::MdError),
    /// Fewer residuals than the free parameters need.
    #[error(
        "too few poses: {poses} poses give {} residuals for {free} free parameters; \
         measure at least {needed} poses (better 3 to 5 times as many)",
        .poses * .rows
    )]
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
    #[error(
        "the poses do not identify {}: measure poses that move every axis over its \
         range (rho3 calibrate poses)",
        .params.join(", ")
    )]
    PoorPoses {
        /// The parameters the poses do not identify.
        params: Vec<String>,
    },
    /// The measurements do not fit the nominal robot at all.
    #[error(
        "the measurements do not fit the robot: {rms_mm:.1} mm RMS after the best \
         registration and reflector (limit {limit_mm} mm){}; check the units, the axis order and the \
         machine data",
        scale_hint(*.scale)
    )]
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
    #[error("{0}")]
    Mixed(String),
    /// The candidate poses or the pose selection failed.
    #[error("{0}")]
    Poses(String),
    /// The machine data are not those a complete model was written with.
    #[error(
        "{md} is not the machine data {complete} was written with ({written}): {key} is {md_value} \
         there, {complete_value} in {complete}"
    )]
    MdMismatch {
        /// The machine data's name.
        md: String,
        /// The complete model's name.
        complete: String,
        /// The machine data the complete model names.
        written: String,
        /// The key that differs.
        key: String,
        /// Its value in the machine data.
        md_value: f64,
        /// Its value in the complete model's record.
        complete_value: f64,
    },
    /// A target that cannot be compensated.
    #[error("{file}:{line}: {id}: cannot compensate: {reason}")]
    Target {
        /// The file.
        file: String,
        /// The target's line.
        line: usize,
        /// Its id (a point's id, a program's move).
        id: String,
        /// Why.
        reason: String,
    },
    /// The core refused a transformation.
    #[error("{0}")]
    Trans(String),
    /// An option out of its range (the command line's usage error).
    #[error("{0}")]
    Usage(String),
    /// A figure could not be drawn.
    #[error("plot: {0}")]
    Plot(#[from] rho3_plot::PlotError),
}

/// The hint of [`CalibError::NoFit`] when the scale is off by more than 5 %.
fn scale_hint(scale: f64) -> String {
    if (scale - 1.0).abs() > 0.05 {
        format!(
            "; measured distances are {scale:.4} times the nominal ones: wrong units? (x, y, z \
             must be mm)"
        )
    } else {
        String::new()
    }
}
