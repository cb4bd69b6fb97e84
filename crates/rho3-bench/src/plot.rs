//! The plot of `docs/performance.md`: the distribution of the time per call of every
//! implementation, as cumulative curves on a logarithmic time axis (one panel per
//! operation), so that a 0.5 µs and a 400 µs solver are both readable and the tails show.
//!
//! PNG through plotters' bitmap backend with its pure-Rust font renderer, in the workspace's
//! one plot style (`rho3-plot`: the embedded DejaVu Sans, one palette).

use std::error::Error;
use std::path::Path;

use plotters::prelude::*;
use rho3_plot::style::{self, FONT};

use crate::report::Stats;

/// Points per curve: quantiles, denser in the tails.
const CURVE_POINTS: usize = 1200;

/// One curve: the implementation, its stats and its times (ns).
pub struct Curve<'a> {
    /// Implementation name (`rust`, `pascal`, …).
    pub name: &'a str,
    /// Its stats (the legend shows median and p99).
    pub stats: Stats,
    /// Times of every call (ns).
    pub ns: Vec<f64>,
}

/// The colour of an implementation: fixed, so both panels agree.
fn colour(name: &str) -> RGBColor {
    match name {
        "rust" => style::RED,
        "pascal" => style::PALETTE[0],
        "pascal_o3" => style::PALETTE[7],
        "kdl_nr_jl" => style::PALETTE[2],
        _ => style::PALETTE[3],
    }
}

/// `(t_µs, fraction ≤ t)` points of the empirical distribution of sorted `ns`.
fn ecdf(sorted: &[f64]) -> Vec<(f64, f64)> {
    let n = sorted.len();
    (0..=CURVE_POINTS)
        .map(|k| {
            // u in [0, 1] mapped so that both tails get points: q = (1 − cos πu) / 2.
            let u = k as f64 / CURVE_POINTS as f64;
            let q = (1.0 - (std::f64::consts::PI * u).cos()) / 2.0;
            let i = ((q * n as f64).ceil() as usize).clamp(1, n) - 1;
            (sorted[i].max(1.0) / 1000.0, (i + 1) as f64 / n as f64)
        })
        .collect()
}

/// 1-2-5 ticks within [lo, hi] (µs): plotters' log axis labels only the powers of ten.
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let mut t = Vec::new();
    let mut dec = 10f64.powf(lo.log10().floor());
    while dec <= hi {
        for m in [1.0, 2.0, 5.0] {
            let x = m * dec;
            if (lo..=hi).contains(&x) {
                t.push(x);
            }
        }
        dec *= 10.0;
    }
    t
}

/// A 1-2-5 tick without trailing zeros: 0.2, 5, 2000.
fn fmt_tick(x: f64) -> String {
    let s = format!("{x:.3}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

fn fmt_us(x: f64) -> String {
    if x >= 10.0 {
        format!("{x:.0}")
    } else if x >= 1.0 {
        format!("{x:.1}")
    } else {
        format!("{x:.2}")
    }
}

/// Draws one panel per `(title, curves)` side by side into the PNG `path`.
pub fn plot(
    path: &Path,
    caption: &str,
    panels: &[(&str, Vec<Curve>)],
) -> Result<(), Box<dyn Error>> {
    style::register_fonts();
    let w = 760 * panels.len() as u32;
    let root = BitMapBackend::new(path, (w, 620)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(caption, (FONT, 26))?;
    let areas = root.split_evenly((1, panels.len()));
    for ((title, curves), area) in panels.iter().zip(areas.iter()) {
        let mut sorted: Vec<(&Curve, Vec<f64>)> = curves
            .iter()
            .map(|c| {
                let mut v = c.ns.clone();
                v.sort_by(f64::total_cmp);
                (c, v)
            })
            .collect();
        sorted.retain(|(_, v)| !v.is_empty());
        // The axis spans the 0.1 % quantile of the fastest to the 99.9 % of the slowest:
        // the few calls a shared machine interrupts for milliseconds would squeeze the rest
        // into a corner (the legend and docs/performance.md give p99 and max).
        let q = |v: &[f64], q: f64| v[((q * v.len() as f64) as usize).min(v.len() - 1)];
        let lo = sorted
            .iter()
            .map(|(_, v)| q(v, 0.001))
            .fold(f64::INFINITY, f64::min);
        let hi = sorted.iter().map(|(_, v)| q(v, 0.999)).fold(0.0, f64::max);
        let (lo, hi) = ((lo / 1.6 / 1000.0).max(0.01), hi * 1.6 / 1000.0);
        let mut chart = ChartBuilder::on(area)
            .caption(*title, (FONT, 22))
            .margin(18)
            .x_label_area_size(48)
            .y_label_area_size(62)
            .build_cartesian_2d(
                (lo..hi).log_scale().with_key_points(ticks(lo, hi)),
                0.0..1.0,
            )?;
        chart
            .configure_mesh()
            .x_desc("time per call (µs, log scale)")
            .y_desc("fraction of calls at most this long")
            .x_label_formatter(&|x| fmt_tick(*x))
            .y_label_formatter(&|y| format!("{y:.1}"))
            .label_style((FONT, 16))
            .axis_desc_style((FONT, 17))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        for (c, v) in &sorted {
            let col = colour(c.name);
            let pts: Vec<(f64, f64)> = ecdf(v).into_iter().filter(|p| p.0 <= hi).collect();
            let label = format!(
                "{}: median {} µs, p99 {} µs",
                c.name,
                fmt_us(c.stats.median_ns / 1000.0),
                fmt_us(c.stats.p99_ns / 1000.0)
            );
            chart
                .draw_series(LineSeries::new(pts, col.stroke_width(2)))?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], col.stroke_width(3))
                });
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .label_font((FONT, 15))
            .background_style(WHITE.mix(0.9))
            .border_style(RGBColor(160, 160, 160))
            .draw()?;
    }
    root.present()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ecdf_spans_both_ends_and_rises() {
        let v: Vec<f64> = (1..=10_000).map(|i| 1000.0 + i as f64).collect();
        let p = ecdf(&v);
        assert_eq!(p.len(), CURVE_POINTS + 1);
        assert!((p[0].0 - 1.001).abs() < 1e-9 && p[0].1 == 1e-4);
        assert_eq!(p[CURVE_POINTS], (11.0, 1.0));
        assert!(p.windows(2).all(|w| w[0].0 <= w[1].0 && w[0].1 <= w[1].1));
        assert_eq!(fmt_us(0.456), "0.46");
        assert_eq!(fmt_us(62.3), "62");
        assert_eq!(
            [fmt_tick(0.2), fmt_tick(5.0), fmt_tick(2000.0)],
            ["0.2", "5", "2000"]
        );
        assert_eq!(ticks(0.15, 30.0), [0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0]);
    }
}
