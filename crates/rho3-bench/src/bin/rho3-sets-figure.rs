//! The figure of docs/kinematics.md, "The singular sets": `docs/img/singular-sets.png`.
//!
//! Left: the axis-1 set of piap120 from the real kinematics. The tool points straight down
//! with the flange on axis 1 (`0, 0, 1800, 0, 0, 180`); every solution RTRAN's every-solution
//! call returns is drawn in its arm plane (ρ along the arm, z up), and its continuum turns the
//! whole picture about axis 1. The wrist point W is *not* on axis 1: the eccentric fifth axis
//! puts it L6·tan(θ5/2)·|z3 + z6| beside it. Right: the nearest member of a θ5 = 0 continuum
//! on the eccentric arm with couplings (F1 = 0.1 moves axis 5 with axis 4): every machine-axis
//! change against the free parameter t (the change of MK4 from RTRAN's answer), their largest
//! (L∞, what RTRAN minimises exactly), Bosch's convention (axis 4 kept old) and RTRAN's answer.
//!
//! `cargo run --release -p rho3-bench --bin rho3-sets-figure [OUT.png]`
#![allow(clippy::disallowed_methods)] // a picture: std's float methods are fine here

use std::error::Error;

use plotters::prelude::*;
use rho3_plot::style::{self, FONT};
use rho3_t35::dk::{dk, wrist_point, Arm, ArmSinCos};
use rho3_t35::*;

fn t35(l: [f64; 7], f: [f64; 4], pm: i8) -> T35 {
    let mut t = T35::default();
    t.trafo_init35(&TTRAN::t35(l, f, pm, 6), 1).unwrap();
    t
}

fn field(v: &[f64]) -> REALFELD {
    let mut f = [0.0; 20];
    f[..v.len()].copy_from_slice(v);
    f
}

/// One solution's points in its arm plane: base, shoulder, elbow, W, flange (ρ, z in mm).
fn stick(arm: &Arm, th: &[f64; 6]) -> Vec<(f64, f64)> {
    let a = ArmSinCos::new(th[0], th[1], th[2]);
    let plane = |p: [f64; 3]| (-p[0] * a.s1 + p[1] * a.c1, p[2]);
    let w = wrist_point(arm, &a);
    let (f, _) = dk(arm, th);
    vec![
        (0.0, 0.0),
        (0.0, arm.l1),
        (arm.l3, arm.l1),
        (arm.l3 - arm.l2 * a.s2, arm.l1 + arm.l2 * a.c2),
        plane(w),
        plane(f.p),
    ]
}

fn main() -> Result<(), Box<dyn Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/img/singular-sets.png".into());
    style::register_fonts();
    let root = BitMapBackend::new(&out, (1500, 680)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled("The singular sets of T35", (FONT, 26))?;
    let areas = root.split_evenly((1, 2));

    // Left: the axis-1 set of piap120.
    let l = [0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0];
    let mut t = t35(l, [0.0; 4], 1);
    let arm = Arm::from_array([l[0], l[1], l[2], l[3], l[4], l[5], l[6], 0.0]);
    let rk = field(&[0.0, 0.0, 1800.0, 0.0, 0.0, 180.0]);
    let old = field(&[0.0, 0.0, 0.0, 0.0, 90.0, 0.0]);
    let mut sols = [[0.0; 20]; ik::MAX_SOLUTIONS];
    let mut cfg = [ik::Config::from_byte(0); ik::MAX_SOLUTIONS];
    let mut free = [0u8; ik::MAX_SOLUTIONS];
    let n = t.rtranp35_all_free(&rk, &old, &mut sols, &mut cfg, &mut free, 1)?;
    let mut chart = ChartBuilder::on(&areas[0])
        .caption(
            format!(
                "tool down, flange on axis 1: axes 1 and 6 free (mask {}), piap120",
                free[0]
            ),
            (FONT, 20),
        )
        .margin(18)
        .x_label_area_size(48)
        .y_label_area_size(62)
        .build_cartesian_2d(-900.0..1900.0, -150.0..2150.0)?;
    chart
        .configure_mesh()
        .x_desc("ρ in the arm's plane (mm)")
        .y_desc("z (mm)")
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 16))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    chart.draw_series(DashedLineSeries::new(
        vec![(0.0, -150.0), (0.0, 2150.0)],
        8,
        6,
        style::GREY.stroke_width(2),
    ))?;
    chart.draw_series(std::iter::once(Text::new(
        "axis 1",
        (20.0, 2080.0),
        (FONT, 15).into_font().color(&style::GREY),
    )))?;
    for k in 0..n {
        let th: [f64; 6] = core::array::from_fn(|i| sols[k][i].to_radians());
        let pts = stick(&arm, &th);
        let col = style::colour(k);
        let w = pts[4];
        chart
            .draw_series(LineSeries::new(pts.clone(), col.stroke_width(3)))?
            .label(format!(
                "cfg {}: θ5 {:.1}°, W {:.0} mm off axis 1",
                cfg[k].to_byte(),
                sols[k][4],
                w.0.abs()
            ))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], col.stroke_width(3)));
        chart.draw_series(pts.iter().map(|p| Circle::new(*p, 4, col.filled())))?;
        chart.draw_series(std::iter::once(Circle::new(w, 7, col.stroke_width(2))))?;
    }
    chart
        .draw_series(std::iter::once(Cross::new(
            (0.0, 1800.0),
            9,
            style::RED.stroke_width(3),
        )))?
        .label("flange (0, 0, 1800); rings: W")
        .legend(|(x, y)| Cross::new((x + 12, y), 6, style::RED.stroke_width(3)));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .label_font((FONT, 14))
        .background_style(WHITE.mix(0.9))
        .border_style(RGBColor(160, 160, 160))
        .draw()?;

    // Right: the nearest member of a θ5 = 0 continuum on the eccentric arm.
    let le = [450.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 80.0];
    let f = [0.1, -0.05, 0.02, 1.0];
    let mut t = t35(le, f, -1);
    // Round machine axes with DH θ5 = 0: PM_1 = −1, so θ5 = −(MK5 + F1·MK4) = 0.
    let mk = field(&[30.0, 20.0, -40.0, 60.0, -6.0, 10.0]);
    let mut rk = [0.0; 20];
    t.vtranp35(&mk, &mut rk, 1)?;
    let old = field(&[25.0, 22.0, -35.0, -50.0, 5.0, 40.0]);
    let mut got = old;
    t.rtranp35(&rk, &mut got, 1)?;
    // The free direction in machine axes (trafo/continuum.rs machine_dir of e4 − e6).
    let pm = -1.0;
    let a = [
        0.0,
        0.0,
        0.0,
        pm,
        -f[0] * pm,
        -pm - f[1] * pm + f[2] * f[0] * pm,
    ];
    let a4 = a[3];
    let dev = |i: usize, s: f64| (got[i] + a[i] * s / a4 - old[i]).abs();
    let (lo, hi) = (-150.0, 150.0);
    let ts: Vec<f64> = (0..=600)
        .map(|k| lo + (hi - lo) * k as f64 / 600.0)
        .collect();
    let envelope: Vec<(f64, f64)> = ts
        .iter()
        .map(|&s| (s, (0..6).map(|i| dev(i, s)).fold(0.0, f64::max)))
        .collect();
    let bosch = old[3] - got[3]; // t at which MK4 keeps its old value
    let mut chart = ChartBuilder::on(&areas[1])
        .caption(
            "θ5 = 0: only θ4 + θ6 fixed; the nearest member (eccentric arm, couplings)",
            (FONT, 20),
        )
        .margin(18)
        .x_label_area_size(48)
        .y_label_area_size(62)
        .build_cartesian_2d(lo..hi, 0.0..200.0)?;
    chart
        .configure_mesh()
        .x_desc("t: change of MK4 from RTRAN's answer (°)")
        .y_desc("|MK_i(t) − old MK_i| (°)")
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 16))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    for i in 0..6 {
        let col = style::colour(i);
        chart
            .draw_series(LineSeries::new(
                ts.iter().map(|&s| (s, dev(i, s))),
                col.stroke_width(2),
            ))?
            .label(format!("axis {}", i + 1))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], col.stroke_width(2)));
    }
    chart
        .draw_series(LineSeries::new(envelope, BLACK.stroke_width(4)))?
        .label("largest change (L∞)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], BLACK.stroke_width(4)));
    let d_got = (0..6).map(|i| dev(i, 0.0)).fold(0.0, f64::max);
    let d_bosch = (0..6).map(|i| dev(i, bosch)).fold(0.0, f64::max);
    chart
        .draw_series(std::iter::once(Circle::new(
            (0.0, d_got),
            8,
            style::RED.filled(),
        )))?
        .label(format!("RTRAN: nearest member, L∞ {d_got:.1}°"))
        .legend(|(x, y)| Circle::new((x + 12, y), 6, style::RED.filled()));
    chart
        .draw_series(std::iter::once(TriangleMarker::new(
            (bosch, d_bosch),
            9,
            style::GREY.filled(),
        )))?
        .label(format!("Bosch: MK4 kept old, L∞ {d_bosch:.1}°"))
        .legend(|(x, y)| TriangleMarker::new((x + 12, y), 7, style::GREY.filled()));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperMiddle)
        .label_font((FONT, 14))
        .background_style(WHITE.mix(0.9))
        .border_style(RGBColor(160, 160, 160))
        .draw()?;
    root.present()?;
    println!("wrote {out}: {n} solutions on the axis-1 set; θ5 = 0: RTRAN L∞ {d_got:.2}°, Bosch {d_bosch:.2}°");
    Ok(())
}
