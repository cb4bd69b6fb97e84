//! Line and marker charts as SVG text or a PNG image, one or more panels side by side: the calibration
//! figure of `rho3 calibrate --plot` and the charts of the documentation are made of them.

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::style::{colour, register_fonts, FONT, GREY};
use crate::PlotError;

/// One curve of a panel.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    /// Legend text.
    pub label: String,
    /// Points (x, y).
    pub points: Vec<(f64, f64)>,
    /// Colour index into [`crate::style::PALETTE`].
    pub colour: usize,
    /// Draw markers at the points as well as the line.
    pub markers: bool,
    /// Draw only the markers, no line.
    pub markers_only: bool,
}

/// One chart.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// Title above the chart.
    pub title: String,
    /// x axis label.
    pub x_label: String,
    /// y axis label.
    pub y_label: String,
    /// Logarithmic x axis.
    pub log_x: bool,
    /// Logarithmic y axis.
    pub log_y: bool,
    /// The curves.
    pub curves: Vec<Curve>,
    /// Vertical lines at these x, with a label each (e.g. where the validation set starts).
    pub vlines: Vec<(f64, String)>,
    /// Where the legend goes.
    pub legend: Legend,
    /// Extra room (factor on a log axis, share of the range on a linear one) above the data
    /// (`.0`, for a legend at the top) and right of it (`.1`, for a legend at the right).
    pub room: (f64, f64),
    /// Integer tick labels on the x axis.
    pub x_integer: bool,
    /// A linear y axis starts at 0.
    pub y_zero: bool,
}

/// A corner of the chart for the legend.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Legend {
    /// Upper left.
    UpperLeft,
    /// Upper right.
    UpperRight,
    /// Lower right.
    LowerRight,
}

/// Font size of titles (px).
const FONT_TITLE: u32 = 20;
/// Font size of labels and legends (px).
const FONT_LABEL: u32 = 16;

fn range(vals: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let v: Vec<f64> = vals
        .filter(|x| x.is_finite() && (!log || *x > 0.0))
        .collect();
    let lo = v.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    if !lo.is_finite() {
        return if log { (1e-3, 1.0) } else { (0.0, 1.0) };
    }
    if log {
        let (lo, hi) = (lo / 1.5, hi * 1.5);
        if hi / lo < 10.0 {
            (lo / 3.0, hi * 3.0)
        } else {
            (lo, hi)
        }
    } else {
        let pad = ((hi - lo) * 0.05).max(1e-9);
        (lo - pad, hi + pad)
    }
}

fn draw<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, p: &Panel) -> Result<(), PlotError> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| PlotError::draw(x);
    let (x0, x1) = range(
        p.curves.iter().flat_map(|c| c.points.iter().map(|q| q.0)),
        p.log_x,
    );
    let (y0, y1) = range(
        p.curves.iter().flat_map(|c| c.points.iter().map(|q| q.1)),
        p.log_y,
    );
    let y0 = if p.y_zero && !p.log_y { 0.0 } else { y0 };
    let grow = |lo: f64, hi: f64, f: f64, log: bool| {
        if log {
            hi * f.max(1.0)
        } else {
            hi + (hi - lo) * f.max(0.0)
        }
    };
    let (x1, y1) = (
        grow(x0, x1, p.room.1, p.log_x),
        grow(y0, y1, p.room.0, p.log_y),
    );
    let mut b = ChartBuilder::on(area);
    b.caption(&p.title, (FONT, FONT_TITLE))
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(72);
    macro_rules! body {
        ($chart:expr) => {{
            let mut chart = $chart;
            let xfmt = |x: &f64| {
                if p.x_integer {
                    format!("{x:.0}")
                } else {
                    tick(*x)
                }
            };
            chart
                .configure_mesh()
                .x_label_formatter(&xfmt)
                .y_label_formatter(&|y: &f64| tick(*y))
                .x_desc(p.x_label.as_str())
                .y_desc(p.y_label.as_str())
                .label_style((FONT, FONT_LABEL))
                .axis_desc_style((FONT, FONT_LABEL))
                .light_line_style(RGBColor(235, 235, 235))
                .draw()
                .map_err(e)?;
            for (x, label) in &p.vlines {
                let style = ShapeStyle::from(&GREY).stroke_width(1);
                chart
                    .draw_series(LineSeries::new(vec![(*x, y0), (*x, y1)], style))
                    .map_err(e)?;
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!(" {label}"),
                        (
                            *x,
                            if p.log_y {
                                y1 / 1.6
                            } else {
                                y1 - 0.04 * (y1 - y0)
                            },
                        ),
                        (FONT, FONT_LABEL).into_font().color(&GREY),
                    )))
                    .map_err(e)?;
            }
            for c in &p.curves {
                let col = colour(c.colour);
                let pts: Vec<(f64, f64)> = c
                    .points
                    .iter()
                    .copied()
                    .filter(|q| (!p.log_x || q.0 > 0.0) && (!p.log_y || q.1 > 0.0))
                    .collect();
                let legend_col = col;
                if c.markers_only {
                    chart
                        .draw_series(pts.iter().map(|&q| Circle::new(q, 3, col.filled())))
                        .map_err(e)?
                        .label(c.label.as_str())
                        .legend(move |(x, y)| Circle::new((x + 10, y), 4, legend_col.filled()));
                } else {
                    chart
                        .draw_series(LineSeries::new(
                            pts.clone(),
                            ShapeStyle::from(&col).stroke_width(2),
                        ))
                        .map_err(e)?
                        .label(c.label.as_str())
                        .legend(move |(x, y)| {
                            PathElement::new(
                                vec![(x, y), (x + 20, y)],
                                ShapeStyle::from(&legend_col).stroke_width(3),
                            )
                        });
                    if c.markers {
                        chart
                            .draw_series(pts.iter().map(|&q| Circle::new(q, 3, col.filled())))
                            .map_err(e)?;
                    }
                }
            }
            chart
                .configure_series_labels()
                .label_font((FONT, FONT_LABEL))
                .background_style(WHITE.mix(0.9))
                .border_style(BLACK)
                .position(match p.legend {
                    Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
                    Legend::UpperRight => SeriesLabelPosition::UpperRight,
                    Legend::LowerRight => SeriesLabelPosition::LowerRight,
                })
                .draw()
                .map_err(e)?;
        }};
    }
    match (p.log_x, p.log_y) {
        (false, false) => body!(b.build_cartesian_2d(x0..x1, y0..y1).map_err(e)?),
        (true, false) => body!(b
            .build_cartesian_2d((x0..x1).log_scale(), y0..y1)
            .map_err(e)?),
        (false, true) => body!(b
            .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
            .map_err(e)?),
        (true, true) => body!(b
            .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
            .map_err(e)?),
    }
    Ok(())
}

/// A tick label: plain decimals without trailing zeros (0.001, 0.5, 20, 1e6 for large).
pub(crate) fn tick(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && !(1e-4..1e5).contains(&a) {
        return format!("{x:.0e}");
    }
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

/// The panels side by side, `width` × `height` pixels each, as SVG text.
pub fn svg(panels: &[Panel], width: u32, height: u32) -> Result<String, PlotError> {
    register_fonts();
    let mut out = String::new();
    {
        let n = panels.len().max(1) as u32;
        let root = SVGBackend::with_string(&mut out, (width * n, height)).into_drawing_area();
        root.fill(&WHITE).map_err(PlotError::draw)?;
        let areas = root.split_evenly((1, n as usize));
        for (a, p) in areas.iter().zip(panels) {
            draw(a, p)?;
        }
        root.present().map_err(PlotError::draw)?;
    }
    Ok(out)
}

/// The panels side by side, `width` × `height` pixels each, as a PNG image written to `file`
/// (created or truncated; for an all-or-none write, the temporary path of a
/// [`rho3_io::output::Staged`] file made with `keeping_extension`: the encoder chooses the
/// format by the extension, which must be `.png`).
pub fn png(
    panels: &[Panel],
    width: u32,
    height: u32,
    file: &std::path::Path,
) -> Result<(), PlotError> {
    register_fonts();
    let n = panels.len().max(1) as u32;
    let root = BitMapBackend::new(file, (width * n, height)).into_drawing_area();
    root.fill(&WHITE).map_err(PlotError::draw)?;
    let areas = root.split_evenly((1, n as usize));
    for (a, p) in areas.iter().zip(panels) {
        draw(a, p)?;
    }
    root.present().map_err(PlotError::draw)?;
    Ok(())
}

/// The empirical CDF of `errors`: (error, share of poses with at most that error).
pub fn cdf(errors: &[f64]) -> Vec<(f64, f64)> {
    let mut e: Vec<f64> = errors.to_vec();
    e.sort_by(f64::total_cmp);
    let n = e.len() as f64;
    e.iter()
        .enumerate()
        .map(|(i, &x)| (x, (i + 1) as f64 / n))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panels_are_svg_with_their_labels() {
        let p = Panel {
            title: "Errors".into(),
            x_label: "pose".into(),
            y_label: "error (mm)".into(),
            log_x: false,
            log_y: true,
            curves: vec![Curve {
                label: "nominal".into(),
                points: vec![(1.0, 2.0), (2.0, 0.5)],
                colour: 0,
                markers: true,
                markers_only: false,
            }],
            vlines: vec![(1.5, "validation".into())],
            legend: Legend::UpperRight,
            room: (2.0, 0.0),
            x_integer: true,
            y_zero: false,
        };
        let s = svg(&[p.clone(), p.clone()], 300, 200).unwrap();
        assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
        for t in ["Errors", "nominal", "validation", "error (mm)"] {
            assert!(s.contains(t), "{t}");
        }
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("p.png");
        png(&[p], 300, 200, &f).unwrap();
        let bytes = std::fs::read(&f).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "not a PNG signature");
        // IHDR: width and height, big-endian, right after the signature and chunk header.
        let wh =
            |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
        assert_eq!((wh(16), wh(20)), (300, 200));
        assert_eq!(
            cdf(&[3.0, 1.0, 2.0]),
            [(1.0, 1.0 / 3.0), (2.0, 2.0 / 3.0), (3.0, 1.0)]
        );
        assert_eq!(
            [tick(0.5), tick(20.0), tick(-0.0), tick(1e6)],
            ["0.5", "20", "0", "1e6"]
        );
    }
}
