//! The figure of a motion run: six panels, the time panels on one shared time axis.

// Axis loops index the colours, limits and record arrays in parallel.
#![allow(clippy::needless_range_loop)]

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;
use rho3_io::output::{check_extension, Staged};
use rho3_motion::Run;

use crate::style::{
    colour, register_fonts, FONT, LIGHT as BOUNDARY, PALETTE, RED as LIMIT_RED, ZONE,
};
use crate::PlotError;

/// Figure size (pixels).
pub const SIZE: (u32, u32) = (1800, 1900);

/// The colours of axes A1..A6.
const AXIS_COLOURS: [RGBColor; 6] = [
    PALETTE[0], PALETTE[1], PALETTE[2], PALETTE[3], PALETTE[4], PALETTE[5],
];

/// The file format of a figure.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// SVG text.
    Svg,
    /// A PNG image.
    Png,
}

impl Format {
    /// The format a file name asks for (`.svg`, `.png`, any case); an error naming the file
    /// otherwise.
    pub fn of(path: &Path) -> Result<Format, rho3_io::OutputError> {
        Ok(
            match check_extension(path, &["svg", "png"], ".svg or .png")? {
                "svg" => Format::Svg,
                _ => Format::Png,
            },
        )
    }
}

/// Draws the figure of `run` as `format` into the file `file` (created or truncated; for an
/// all-or-none write, the temporary path of a [`Staged`] file).
pub fn render(run: &Run, format: Format, file: &Path) -> Result<(), PlotError> {
    if run.records.len() < 2 {
        return Err(PlotError::Empty);
    }
    register_fonts();
    match format {
        Format::Svg => {
            let root = SVGBackend::new(file, SIZE).into_drawing_area();
            draw(run, &root).map_err(PlotError::draw)?;
            root.present().map_err(PlotError::draw)?;
        }
        Format::Png => {
            let root = BitMapBackend::new(file, SIZE).into_drawing_area();
            draw(run, &root).map_err(PlotError::draw)?;
            root.present().map_err(PlotError::draw)?;
        }
    }
    Ok(())
}

/// Height of the extra panel of [`render_with`] (pixels).
pub const EXTRA_HEIGHT: u32 = 560;

/// A panel below the run figure on its time axis (e.g. `rho3 run --accuracy`): a title, the
/// y label and curves of (time in s, value) with a legend label each.
#[derive(Clone, Debug, PartialEq)]
pub struct TimePanel {
    /// Title.
    pub title: String,
    /// y axis label.
    pub y_label: String,
    /// (legend label, points (t, y)).
    pub curves: Vec<(String, Vec<(f64, f64)>)>,
}

/// As [`render`], with `extra` as a full-width panel below the six (the figure
/// [`EXTRA_HEIGHT`] pixels taller), on the same time axis with the move boundaries.
pub fn render_with(
    run: &Run,
    extra: &TimePanel,
    format: Format,
    file: &Path,
) -> Result<(), PlotError> {
    if run.records.len() < 2 {
        return Err(PlotError::Empty);
    }
    register_fonts();
    let size = (SIZE.0, SIZE.1 + EXTRA_HEIGHT);
    match format {
        Format::Svg => {
            let root = SVGBackend::new(file, size).into_drawing_area();
            draw_with(run, extra, &root).map_err(PlotError::draw)?;
            root.present().map_err(PlotError::draw)?;
        }
        Format::Png => {
            let root = BitMapBackend::new(file, size).into_drawing_area();
            draw_with(run, extra, &root).map_err(PlotError::draw)?;
            root.present().map_err(PlotError::draw)?;
        }
    }
    Ok(())
}

fn draw_with<DB: DrawingBackend>(run: &Run, extra: &TimePanel, root: &DrawingArea<DB, Shift>) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (top, bottom) = root.split_vertically(SIZE.1);
    draw(run, &top)?;
    let t_end = run.duration_s().max(run.ipo_s);
    let starts: Vec<(usize, f64)> = run
        .moves
        .iter()
        .filter_map(|m| {
            run.records
                .get(m.first)
                .map(|r| (m.no, r.time_s - run.ipo_s))
        })
        .collect();
    let stop_t = run
        .stop
        .as_ref()
        .and_then(|s| run.records.iter().find(|r| r.cycle == s.cycle))
        .map(|r| r.time_s);
    let top_y = extra
        .curves
        .iter()
        .flat_map(|(_, p)| p.iter().map(|q| q.1))
        .filter(|y| y.is_finite())
        .fold(0.0f64, f64::max)
        .max(1e-6)
        * 1.35;
    let bottom = bottom.margin(0, 10, 0, 0);
    let mut c = chart(&bottom, &extra.title, 0.0..t_end, 0.0..top_y)?;
    c.configure_mesh()
        .x_desc("time (s)")
        .y_desc(extra.y_label.as_str())
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| format!("{v:.3}"))
        .label_style((FONT, 20))
        .axis_desc_style((FONT, 22))
        .light_line_style(WHITE.mix(0.0))
        .bold_line_style(BLACK.mix(0.08))
        .draw()?;
    for (k, (label, pts)) in extra.curves.iter().enumerate() {
        let col = colour(k);
        c.draw_series(LineSeries::new(pts.iter().copied(), col.stroke_width(2)))?
            .label(label.as_str())
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], col.stroke_width(3)));
    }
    boundaries(&mut c, &starts, stop_t, 0.0..top_y)?;
    legend(&mut c)?;
    Ok(())
}

/// Writes the figure of `run` to `path` (`.svg` or `.png`), all or nothing.
pub fn plot(run: &Run, path: &Path) -> Result<(), PlotError> {
    let format = Format::of(path)?;
    let staged = Staged::keeping_extension(path)?;
    render(run, format, staged.temp_path())?;
    staged.commit()?;
    Ok(())
}

type Res = Result<(), Box<dyn std::error::Error>>;

fn draw<DB: DrawingBackend>(run: &Run, root: &DrawingArea<DB, Shift>) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let title = match &run.stop {
        None => format!(
            "{} — {} moves, {:.2} s, IPO {} ms",
            run.program,
            run.moves.len(),
            run.duration_s(),
            run.ipo_s * 1000.0
        ),
        Some(s) => format!(
            "{} — STOPPED in move {}: {}",
            run.program, s.move_no, s.message
        ),
    };
    let root = root.titled(&title, (FONT, 34).into_font().style(FontStyle::Bold))?;
    let panels = root.split_evenly((3, 2));
    let t_end = run.duration_s().max(run.ipo_s);
    let recs = &run.records;
    let t: Vec<f64> = recs.iter().map(|r| r.time_s).collect();
    let starts: Vec<(usize, f64)> = run
        .moves
        .iter()
        .filter_map(|m| recs.get(m.first).map(|r| (m.no, r.time_s - run.ipo_s)))
        .collect();
    let stop_t = run
        .stop
        .as_ref()
        .and_then(|s| recs.iter().find(|r| r.cycle == s.cycle))
        .map(|r| r.time_s);

    // 1. Axis angles.
    {
        let (lo, hi) = range(recs.iter().flat_map(|r| r.mk.iter().copied()));
        // Headroom above the data for the legend.
        let hi = hi + 0.45 * (hi - lo);
        let mut c = chart(&panels[0], "Axis angles MK1..MK6", 0.0..t_end, lo..hi)?;
        mesh(&mut c, "time (s)", "angle (deg)")?;
        for i in 0..6 {
            c.draw_series(LineSeries::new(
                t.iter().zip(recs).map(|(&t, r)| (t, r.mk[i])),
                AXIS_COLOURS[i].stroke_width(2),
            ))?
            .label(format!("A{}", i + 1))
            .legend(move |(x, y)| {
                PathElement::new([(x, y), (x + 24, y)], AXIS_COLOURS[i].stroke_width(3))
            });
        }
        boundaries(&mut c, &starts, stop_t, lo..hi)?;
        legend(&mut c)?;
    }
    // 2. Axis speeds against their limits.
    {
        let pct = |r: &rho3_motion::Record, i: usize| 100.0 * r.vel[i].abs() / run.limits.vel[i];
        let top = recs
            .iter()
            .flat_map(|r| (0..6).map(move |i| pct(r, i)))
            .fold(100.0f64, f64::max)
            * 1.6; // headroom for the legend
        let mut c = chart(
            &panels[1],
            "Axis speeds |v| against their limits",
            0.0..t_end,
            0.0..top,
        )?;
        mesh(&mut c, "time (s)", "speed (% of the axis limit)")?;
        for i in 0..6 {
            let lim = run.limits.vel[i];
            c.draw_series(LineSeries::new(
                t.iter().zip(recs).map(|(&t, r)| (t, pct(r, i))),
                AXIS_COLOURS[i].stroke_width(2),
            ))?
            .label(format!("A{} (limit {lim} deg/s)", i + 1))
            .legend(move |(x, y)| {
                PathElement::new([(x, y), (x + 24, y)], AXIS_COLOURS[i].stroke_width(3))
            });
        }
        c.draw_series(LineSeries::new(
            [(0.0, 100.0), (t_end, 100.0)],
            LIMIT_RED.stroke_width(3),
        ))?
        .label("limit (100 %)")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 24, y)], LIMIT_RED.stroke_width(3)));
        boundaries(&mut c, &starts, stop_t, 0.0..top)?;
        legend(&mut c)?;
    }
    // 3. TCP speed, the blend windows shaded.
    let zones = blend_windows(run);
    {
        let top = recs
            .iter()
            .map(|r| r.tcp_speed.max(r.plan_speed))
            .chain(
                run.moves
                    .iter()
                    .filter_map(|m| m.var.as_ref().map(|v| v.prog_speed_mm_s)),
            )
            .fold(1.0f64, f64::max)
            * 1.3;
        let mut c = chart(&panels[2], "TCP speed along the path", 0.0..t_end, 0.0..top)?;
        mesh(&mut c, "time (s)", "TCP speed (mm/s)")?;
        if !zones.is_empty() {
            c.draw_series(zones.iter().map(|&(a, b)| {
                Rectangle::new(
                    [(recs[a].time_s - run.ipo_s, 0.0), (recs[b].time_s, top)],
                    ZONE.filled(),
                )
            }))?
            .label("blend window (approximate positioning)")
            .legend(|(x, y)| Rectangle::new([(x, y - 8), (x + 24, y + 8)], ZONE.filled()));
        }
        // cp_vel = var: the programmed speed of each planned move and the planned speed, so
        // that a reduction shows as the gap between them.
        let planned: Vec<(f64, f64, f64)> = run
            .moves
            .iter()
            .filter_map(|m| {
                let v = m.var.as_ref()?;
                let a = run.records.get(m.first)?.time_s - run.ipo_s;
                let b = run.records.get(m.first + m.cycles as usize - 1)?.time_s;
                Some((a, b, v.prog_speed_mm_s))
            })
            .collect();
        if !planned.is_empty() {
            let grey = RGBColor(120, 120, 120);
            let mut first = true;
            for &(a, b, v) in &planned {
                let s = c.draw_series(DashedLineSeries::new(
                    [(a, v), (b, v)],
                    6,
                    4,
                    grey.stroke_width(2),
                ))?;
                if first {
                    s.label("programmed path speed (cp_vel = var)")
                        .legend(move |(x, y)| {
                            PathElement::new([(x, y), (x + 24, y)], grey.stroke_width(2))
                        });
                    first = false;
                }
            }
            let orange = AXIS_COLOURS[1];
            let mut first = true;
            for m in run.moves.iter().filter(|m| m.var.is_some()) {
                let end = (m.first + m.cycles as usize).min(run.records.len());
                let pts = run.records[m.first.min(end)..end]
                    .iter()
                    .map(|r| (r.time_s, r.plan_speed));
                let s = c.draw_series(LineSeries::new(pts, orange.stroke_width(2)))?;
                if first {
                    s.label("planned path speed (reduced where a limit binds)")
                        .legend(move |(x, y)| {
                            PathElement::new([(x, y), (x + 24, y)], orange.stroke_width(3))
                        });
                    first = false;
                }
            }
        }
        c.draw_series(LineSeries::new(
            t.iter().zip(recs).map(|(&t, r)| (t, r.tcp_speed)),
            BLACK.stroke_width(2),
        ))?
        .label("TCP speed")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 24, y)], BLACK.stroke_width(3)));
        boundaries(&mut c, &starts, stop_t, 0.0..top)?;
        legend(&mut c)?;
    }
    // 4. Path deviation, logarithmic; exact zeros (PTP, joint orientation) are left out.
    {
        let floor = 1e-14;
        let vals = recs
            .iter()
            .flat_map(|r| [r.dev_mm, r.dev_deg])
            .filter(|x| *x > 0.0 && x.is_finite());
        let hi = vals.clone().fold(1e-9f64, f64::max) * 10.0;
        let lo = vals.fold(hi, f64::min).max(floor) / 10.0;
        let mut c = ChartBuilder::on(&panels[3])
            .caption(
                "Path deviation: VTRANP35 of the axes against the target",
                (FONT, 26),
            )
            .margin(18)
            .x_label_area_size(60)
            .y_label_area_size(90)
            .build_cartesian_2d(0.0..t_end, (lo..hi).log_scale())?;
        // The same time axis as the other time panels: area, range and tick labels.
        c.configure_mesh()
            .x_desc("time (s)")
            .x_label_formatter(&|v| tick(*v))
            .y_desc("deviation (mm, deg)")
            .label_style((FONT, 20))
            .axis_desc_style((FONT, 22))
            .y_label_formatter(&|y| format!("{y:.0e}"))
            .light_line_style(WHITE.mix(0.0))
            .draw()?;
        let pts = |f: fn(&rho3_motion::Record) -> f64| {
            t.iter()
                .zip(recs)
                .filter(|(_, r)| f(r) > 0.0 && f(r).is_finite())
                .map(|(&t, r)| (t, f(r)))
                .collect::<Vec<_>>()
        };
        let blue = AXIS_COLOURS[0];
        let orange = AXIS_COLOURS[1];
        c.draw_series(
            pts(|r| r.dev_mm)
                .into_iter()
                .map(|p| Circle::new(p, 2, blue.filled())),
        )?
        .label("position (mm)")
        .legend(move |(x, y)| Circle::new((x + 12, y), 5, blue.filled()));
        c.draw_series(
            pts(|r| r.dev_deg)
                .into_iter()
                .map(|p| Circle::new(p, 2, orange.filled())),
        )?
        .label("orientation (deg)")
        .legend(move |(x, y)| Circle::new((x + 12, y), 5, orange.filled()));
        for (no, ts) in &starts {
            c.draw_series(LineSeries::new(
                [(*ts, lo), (*ts, hi)],
                BOUNDARY.stroke_width(1),
            ))?;
            c.draw_series([Text::new(
                format!("{no}"),
                (*ts, lo * 1.6),
                (FONT, 18).into_font().color(&BLACK.mix(0.6)),
            )])?;
        }
        legend(&mut c)?;
    }
    // 5, 6. The path from above and from the side.
    for (panel, (a, b), name) in [
        (&panels[4], (0usize, 1usize), "X–Y (from above)"),
        (&panels[5], (0, 2), "X–Z (from the side)"),
    ] {
        let axes = ["X (mm)", "Y (mm)", "Z (mm)"];
        let (lo_a, hi_a) = range(recs.iter().map(|r| r.target[a]));
        let (lo_b, hi_b) = range(recs.iter().map(|r| r.target[b]));
        // Room above the path for the legend of the moves.
        let hi_b = hi_b + 0.7 * (hi_b - lo_b);
        // Equal scales on both axes, so that circles look round.
        let (w, h) = panel.dim_in_pixel();
        let (span_a, span_b) = (hi_a - lo_a, hi_b - lo_b);
        let px_a = (w as f64 - 150.0).max(1.0);
        let px_b = (h as f64 - 140.0).max(1.0);
        let scale = (span_a / px_a).max(span_b / px_b);
        let (ca, cb) = ((lo_a + hi_a) / 2.0, (lo_b + hi_b) / 2.0);
        let (ha, hb) = (scale * px_a / 2.0, scale * px_b / 2.0);
        let mut c = chart(
            panel,
            &format!("TCP path, {name}"),
            (ca - ha)..(ca + ha),
            (cb - hb)..(cb + hb),
        )?;
        mesh(&mut c, axes[a], axes[b])?;
        // The blend zones under the path: where it leaves the programmed corner.
        for (i, &(za, zb)) in zones.iter().enumerate() {
            let pts: Vec<(f64, f64)> = recs[za.saturating_sub(1)..=zb]
                .iter()
                .map(|r| (r.target[a], r.target[b]))
                .collect();
            let s = c.draw_series(LineSeries::new(pts, ZONE.stroke_width(20)))?;
            if i == 0 {
                s.label("blend zone").legend(|(x, y)| {
                    PathElement::new([(x, y), (x + 24, y)], ZONE.stroke_width(12))
                });
            }
        }
        for m in &run.moves {
            let seg = run.move_records(m.no);
            let from = m.first.saturating_sub(1);
            let pts: Vec<(f64, f64)> = recs[from..m.first + seg.len()]
                .iter()
                .map(|r| (r.target[a], r.target[b]))
                .collect();
            let col = colour(m.no - 1);
            let name: String = m.name.chars().take(22).collect();
            c.draw_series(LineSeries::new(pts.clone(), col.stroke_width(3)))?
                .label(format!("{} {name}", m.no))
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], col.stroke_width(3)));
            if let Some(&(x, y)) = pts.last() {
                // The number beside its dot, not on it.
                c.draw_series([EmptyElement::at((x, y))
                    + Circle::new((0, 0), 5, BLACK.filled())
                    + Text::new(
                        format!("{}", m.no),
                        (8, -22),
                        (FONT, 20).into_font().color(&BLACK),
                    )])?;
            }
        }
        if let Some(r) = recs.first() {
            c.draw_series([TriangleMarker::new(
                (r.target[a], r.target[b]),
                9,
                BLACK.filled(),
            )])?
            .label("start; dots: end of move N")
            .legend(|(x, y)| TriangleMarker::new((x + 12, y), 7, BLACK.filled()));
        }
        legend(&mut c)?;
    }
    Ok(())
}

/// The blend windows of a run: first and last record index of each run of blended cycles.
fn blend_windows(run: &Run) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut open: Option<usize> = None;
    for (i, r) in run.records.iter().enumerate() {
        match (r.blend_into > 0, open) {
            (true, None) => open = Some(i),
            (false, Some(a)) => {
                out.push((a, i - 1));
                open = None;
            }
            _ => {}
        }
    }
    if let Some(a) = open {
        out.push((a, run.records.len() - 1));
    }
    out
}

/// A tick label: no decimals for whole numbers, else one.
fn tick(v: f64) -> String {
    if (v - v.round()).abs() < 1e-9 {
        format!("{v:.0}")
    } else {
        format!("{v:.1}")
    }
}

fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for x in v.filter(|x| x.is_finite()) {
        lo = lo.min(x);
        hi = hi.max(x);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.06).max(1.0);
    (lo - pad, hi + pad)
}

type Chart<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

fn chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    caption: &str,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
) -> Result<Chart<'a, DB>, Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    Ok(ChartBuilder::on(area)
        .caption(caption, (FONT, 26))
        .margin(18)
        .x_label_area_size(60)
        .y_label_area_size(90)
        .build_cartesian_2d(x, y)?)
}

fn mesh<'a, DB: DrawingBackend + 'a>(c: &mut Chart<'a, DB>, x: &str, y: &str) -> Res
where
    DB::ErrorType: 'static,
{
    c.configure_mesh()
        .x_desc(x)
        .y_desc(y)
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .label_style((FONT, 20))
        .axis_desc_style((FONT, 22))
        .light_line_style(WHITE.mix(0.0))
        .bold_line_style(BLACK.mix(0.08))
        .draw()?;
    Ok(())
}

fn legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(c: &mut ChartContext<'a, DB, CT>) -> Res
where
    DB::ErrorType: 'static,
{
    c.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.3))
        .label_font((FONT, 18))
        .position(SeriesLabelPosition::UpperRight)
        .draw()?;
    Ok(())
}

/// Vertical lines at the move starts, with the move number; a red line where it stopped.
fn boundaries<'a, DB: DrawingBackend + 'a>(
    c: &mut Chart<'a, DB>,
    starts: &[(usize, f64)],
    stop: Option<f64>,
    y: std::ops::Range<f64>,
) -> Res
where
    DB::ErrorType: 'static,
{
    // Move numbers along the bottom: the legends sit at the top.
    let label_y = y.start + (y.end - y.start) * 0.05;
    for (no, t) in starts {
        c.draw_series(LineSeries::new(
            [(*t, y.start), (*t, y.end)],
            BOUNDARY.stroke_width(1),
        ))?;
        c.draw_series([Text::new(
            format!("{no}"),
            (*t, label_y),
            (FONT, 18).into_font().color(&BLACK.mix(0.6)),
        )])?;
    }
    if let Some(t) = stop {
        c.draw_series(LineSeries::new(
            [(t, y.start), (t, y.end)],
            LIMIT_RED.stroke_width(3),
        ))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stopped_run_is_drawn_with_its_stop_and_bad_names_are_refused() {
        let text =
            "[start]\naxes_deg = [0.0, 0.0, 0.0, -90.0, 90.0, 0.0]\n[[move]]\ntype = \"lin\"\n\
                    to = [1200.0, 600.0, 1000.0, 30.0, 10.0, 180.0]\n";
        let p = rho3_motion::parse_program(text, "t.toml").unwrap();
        let mut md = rho3_md::piap120();
        md.dynamics.speed_deg_s = Some([20.0, 115.0, 120.0, 280.0, 250.0, 350.0]);
        let run = rho3_motion::run(&p, &md, &mut |_| {}).unwrap();
        assert!(run.stop.is_some());
        let dir = tempfile::tempdir().unwrap();
        let svg = dir.path().join("s.svg");
        plot(&run, &svg).unwrap();
        let t = std::fs::read_to_string(&svg).unwrap();
        assert!(
            t.contains("STOPPED in move 1: axis speed exceeded A1"),
            "title"
        );
        assert!(t.contains("TCP path, X–Y (from above)"));
        let e = plot(&run, &dir.path().join("s.jpg")).unwrap_err();
        assert!(
            e.to_string()
                .ends_with("s.jpg: the file must end in .svg or .png"),
            "{e}"
        );
        assert_eq!(
            std::fs::read_dir(dir.path()).unwrap().count(),
            1,
            "no temporary file left"
        );
    }

    #[test]
    fn a_run_without_a_cycle_draws_nothing() {
        let mut run = rho3_motion::run(
            &rho3_motion::press_tending(),
            &rho3_md::piap120(),
            &mut |_| {},
        )
        .unwrap();
        run.records.truncate(1);
        run.moves.clear();
        let dir = tempfile::tempdir().unwrap();
        let e = plot(&run, &dir.path().join("e.png")).unwrap_err();
        assert!(matches!(e, PlotError::Empty), "{e}");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    }
}
