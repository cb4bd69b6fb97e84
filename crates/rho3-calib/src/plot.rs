//! The calibration figure of `rho3 calibrate --plot` (SVG or PNG, as the file name says),
//! drawn with the workspace's one plot style (`rho3-plot`).

use std::path::Path;

pub use rho3_plot::panels::{cdf, png, svg, Curve, Legend, Panel};
pub use rho3_plot::Format;
use rho3_plot::PlotError;

/// Width of one panel of the calibration figures (px).
pub const PANEL_WIDTH: u32 = 620;
/// Height of the calibration figures (px).
pub const PANEL_HEIGHT: u32 = 460;

/// A figure: panels side by side, drawn as SVG text or into a PNG file.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// The panels, left to right.
    pub panels: Vec<Panel>,
}

impl Figure {
    /// As SVG text.
    pub fn svg(&self) -> Result<String, PlotError> {
        svg(&self.panels, PANEL_WIDTH, PANEL_HEIGHT)
    }

    /// As a PNG image into `file` (its name must end in `.png`; see [`rho3_plot::panels::png`]).
    pub fn png(&self, file: &Path) -> Result<(), PlotError> {
        png(&self.panels, PANEL_WIDTH, PANEL_HEIGHT, file)
    }
}

/// A series of the calibration figure: label, fit-set errors, validation errors (mm).
pub type ErrorSeries = (String, Vec<f64>, Option<Vec<f64>>);

/// The calibration figure: the error of every pose before and after (fit set, then the
/// validation set after a marker line), and the CDF of the validation errors (of the fit set
/// when there is no validation set). `series` are (label, fit errors, validation errors).
pub fn calibration_figure(series: &[ErrorSeries]) -> Figure {
    let nfit = series.first().map_or(0, |s| s.1.len());
    let has_val = series.iter().any(|s| s.2.is_some());
    let per_pose = Panel {
        title: "Position error per pose".into(),
        x_label: if has_val {
            "pose (fit set, then validation set)".into()
        } else {
            "pose (fit set)".into()
        },
        y_label: "position error (mm)".into(),
        log_x: false,
        log_y: true,
        curves: series
            .iter()
            .enumerate()
            .map(|(k, (label, fit, val))| Curve {
                label: label.clone(),
                points: fit
                    .iter()
                    .chain(val.iter().flatten())
                    .enumerate()
                    .map(|(i, &e)| ((i + 1) as f64, e))
                    .collect(),
                colour: k,
                markers: false,
                markers_only: true,
            })
            .collect(),
        vlines: if has_val {
            vec![(nfit as f64 + 0.5, "validation".into())]
        } else {
            Vec::new()
        },
        legend: Legend::UpperRight,
        room: (12.0, 0.0),
        x_integer: true,
        y_zero: false,
    };
    let cdf_panel = Panel {
        title: if has_val {
            "Validation errors: cumulative distribution".into()
        } else {
            "Fit-set errors: cumulative distribution".into()
        },
        x_label: "position error (mm)".into(),
        y_label: "share of poses".into(),
        log_x: true,
        log_y: false,
        curves: series
            .iter()
            .enumerate()
            .map(|(k, (label, fit, val))| Curve {
                label: label.clone(),
                points: cdf(val.as_ref().unwrap_or(fit)),
                colour: k,
                markers: false,
                markers_only: false,
            })
            .collect(),
        vlines: Vec::new(),
        legend: Legend::LowerRight,
        room: (0.0, 25.0),
        x_integer: false,
        y_zero: false,
    };
    Figure {
        panels: vec![per_pose, cdf_panel],
    }
}

/// The panel of ISO 9283 pose accuracy: the distribution of AP over the poses, one curve per
/// state (before, T35, complete, compensated).
pub fn accuracy_panel(a: &crate::iso::Accuracy) -> Panel {
    Panel {
        title: "Pose accuracy AP (ISO 9283)".into(),
        x_label: "AP (mm)".into(),
        y_label: "share of poses".into(),
        log_x: true,
        log_y: false,
        curves: {
            let mut c: Vec<Curve> =
                a.ap.iter()
                    .enumerate()
                    .map(|(k, (label, v))| Curve {
                        label: label.split(" (").next().unwrap_or(label).to_string(),
                        points: cdf(v),
                        colour: k,
                        // The compensated curve lies on the complete model's (that is the point of
                        // compensating): its markers show it under that line.
                        markers: k + 1 == a.ap.len(),
                        markers_only: false,
                    })
                    .collect();
            // The complete model's line drawn last, over the compensated markers.
            if c.len() >= 2 {
                let n = c.len();
                c.swap(n - 2, n - 1);
            }
            c
        },
        vlines: Vec::new(),
        legend: Legend::LowerRight,
        room: (0.0, 25.0),
        x_integer: false,
        y_zero: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figure_is_svg_with_the_labels() {
        let s = calibration_figure(&[
            ("nominal".into(), vec![2.0, 3.0, 1.5], Some(vec![2.5, 1.0])),
            (
                "T35 model".into(),
                vec![0.02, 0.03, 0.01],
                Some(vec![0.025, 0.04]),
            ),
        ])
        .svg()
        .unwrap();
        assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
        for t in [
            "Position error per pose",
            "nominal",
            "T35 model",
            "validation",
            "share of poses",
        ] {
            assert!(s.contains(t), "{t}");
        }
    }
}
