#![forbid(unsafe_code)]
#![deny(missing_docs)]
//! # rho3-plot: the figures of rho3-t35, in one style
//!
//! - [`run`]: the figure of a motion run ([`rho3_motion::Run`]): axis angles, axis speeds
//!   against their limits, TCP speed and path deviation on one shared time axis, and the TCP
//!   path from above (X–Y) and from the side (X–Z), each move in its own colour.
//! - [`panels`]: line and marker charts side by side as SVG (the calibration figure, the
//!   charts of the documentation).
//! - [`style`]: the one font (the embedded DejaVu Sans, registered once) and the one palette
//!   every figure of the workspace uses, the benchmark's too.
//!
//! ## Conventions
//! Time in s, angles in degrees, lengths in mm, as the run records them. The format follows
//! the file name: `.svg` (text as SVG text, laid out with the embedded DejaVu Sans) or `.png`
//! (rendered with it, so no system font is needed). Files are written all or none through
//! `rho3-io` (a temporary file renamed at the end).
//!
//! ## Example
//! ```
//! let run = rho3_motion::run(&rho3_motion::press_tending(), &rho3_md::piap120(), &mut |_| {}).unwrap();
//! let dir = tempfile::tempdir().unwrap();
//! let svg = dir.path().join("run.svg");
//! rho3_plot::plot(&run, &svg).unwrap();
//! assert!(std::fs::read_to_string(&svg).unwrap().contains("TCP path, X–Y (from above)"));
//! ```

pub mod panels;
pub mod run;
pub mod style;

pub use run::{plot, render, render_with, Format, TimePanel, SIZE};

/// A figure that could not be made.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    /// The drawing library failed (its message).
    #[error("drawing failed: {message}")]
    Draw {
        /// What plotters said.
        message: String,
    },
    /// The file cannot be written.
    #[error(transparent)]
    Output(#[from] rho3_io::OutputError),
    /// A run with no cycle has nothing to draw.
    #[error("no cycle ran: nothing to plot")]
    Empty,
}

impl PlotError {
    /// A drawing error from plotters.
    pub(crate) fn draw(e: impl std::fmt::Display) -> PlotError {
        PlotError::Draw {
            message: e.to_string(),
        }
    }
}
