//! The one plot style of the workspace: the font (the embedded DejaVu Sans, registered once
//! for every figure, SVG or PNG, so no system font is needed) and the palette.

use plotters::style::{FontStyle, RGBColor};

/// The font family every figure names.
pub const FONT: &str = "sans-serif";

/// The series colours, in order (Tableau 10 without its red, which marks limits and stops,
/// and its grey, which marks lines: distinguishable in print and for most colour vision
/// deficiencies), then a navy and a dark teal, so that a program of up to ten moves gives
/// each its own colour.
pub const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(31, 40, 120),
    RGBColor(0, 95, 95),
];

/// Limits, stops: red.
pub const RED: RGBColor = RGBColor(214, 39, 40);
/// Marker lines and their labels.
pub const GREY: RGBColor = RGBColor(127, 127, 127);
/// Light grid and boundary lines.
pub const LIGHT: RGBColor = RGBColor(170, 170, 170);
/// Blend zones and windows of approximate positioning: a pale grey under the data.
pub const ZONE: RGBColor = RGBColor(205, 205, 205);

/// Colour `i` of the palette (repeating past its end).
pub fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Registers the embedded DejaVu Sans (regular and bold) as [`FONT`]; the first call does it,
/// later ones return at once. Every figure function calls it, so callers need not.
pub fn register_fonts() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // Registration fails only for a bad font file; the embedded one is good.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
        let _ = plotters::style::register_font(FONT, FontStyle::Bold, dejavu::sans::bold());
    });
}
