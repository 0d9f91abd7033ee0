//! Legends: a column of keys (line, patch, marker) with their labels, shortened to fit.

use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::{Area, Drawn, FONT, Failed, INK, MARGIN};

/// Half the side of the square marking a `hybrid` mode switch, layout pixels.
pub(super) const SQUARE: i32 = 4;

/// How an entry's key is drawn.
pub(super) enum Key {
    Line(RGBAColor, u32),
    Dashed(RGBAColor, u32),
    VLine(RGBColor),
    Patch(RGBColor),
    Ring(RGBColor),
    Dot(RGBColor),
    Triangle(RGBColor),
    Cross(RGBColor),
    /// A hollow square.
    Square(RGBColor),
    Gap,
}

/// One line of a legend.
pub(super) struct LegendEntry {
    pub(super) label: String,
    pub(super) key: Key,
}

/// Draws `entries` in a column down `area`.
pub(super) fn draw_legend<DB: DrawingBackend>(
    area: &Area<DB>,
    entries: &[LegendEntry],
    k: u32,
) -> Drawn<DB> {
    let style = TextStyle::from((FONT, 14 * k).into_font()).color(&INK);
    let ki = k as i32;
    let (x0, mut y) = (6 * ki, (MARGIN as i32 + 6) * ki);
    let (kx0, kx1) = (x0, x0 + 34 * ki);
    let max_w = area.dim_in_pixel().0 as i32 - (kx1 + 8 * ki) - 4 * ki;
    for e in entries {
        // The key's centre.
        let (x, cy) = (i32::midpoint(kx0, kx1), y + 9 * ki);
        let line = vec![(kx0, cy), (kx1, cy)];
        match e.key {
            Key::Gap if e.label.is_empty() => {
                y += 10 * ki;
                continue;
            }
            Key::Gap => {
                let label = fit(area, &e.label, &style, max_w + 40 * ki)?;
                area.draw_text(&label, &style, (x0, y + 2 * ki))?;
                y += 24 * ki;
                continue;
            }
            Key::Line(c, w) => area.draw(&PathElement::new(line, c.stroke_width(w * k)))?,
            Key::Dashed(c, w) => {
                let style = c.stroke_width(w * k);
                area.draw(&DashedPathElement::new(line, 6 * k, 4 * k, style))?;
            }
            Key::VLine(c) => {
                let line = vec![(x, cy - 9 * ki), (x, cy + 9 * ki)];
                area.draw(&PathElement::new(line, c.stroke_width(k)))?;
            }
            Key::Patch(c) => {
                let corners = [(kx0 + 4 * ki, cy - 8 * ki), (kx1 - 4 * ki, cy + 8 * ki)];
                area.draw(&Rectangle::new(corners, c.filled()))?;
            }
            Key::Ring(c) => area.draw(&Circle::new((x, cy), 7 * k, c.stroke_width(3 * k)))?,
            Key::Dot(c) => area.draw(&Circle::new((x, cy), 5 * k, c.filled()))?,
            Key::Triangle(c) => area.draw(&TriangleMarker::new((x, cy), 7 * k, c.filled()))?,
            Key::Square(c) => {
                let r = SQUARE * ki;
                let corners = [(x - r, cy - r), (x + r, cy + r)];
                area.draw(&Rectangle::new(corners, WHITE.filled()))?;
                area.draw(&Rectangle::new(corners, c.stroke_width(2 * k)))?;
            }
            Key::Cross(c) => area.draw(&Cross::new((x, cy), 5 * k, c.stroke_width(2 * k)))?,
        }
        let label = fit(area, &e.label, &style, max_w)?;
        area.draw_text(&label, &style, (kx1 + 8 * ki, y + 2 * ki))?;
        y += 24 * ki;
    }
    Ok(())
}

/// `text`, shortened with `…` to at most `max_w` pixels. The longest prefix that fits is found
/// by bisection (widths grow with the prefix) among the first `max_w` characters (no glyph is
/// narrower than a pixel), so a name of a megabyte costs a few measurements, not one per
/// character.
fn fit<DB: DrawingBackend>(
    area: &Area<DB>,
    text: &str,
    style: &TextStyle,
    max_w: i32,
) -> Result<String, Failed<DB>> {
    let fits = |s: &str| {
        area.estimate_text_size(s, style)
            .map(|(w, _)| w as i32 <= max_w)
    };
    let chars: Vec<char> = text.chars().take(max_w.max(0) as usize + 1).collect();
    let whole = chars.len() < max_w.max(0) as usize + 1;
    if whole && fits(text)? {
        return Ok(text.to_string());
    }
    let shortened = |n: usize| chars[..n].iter().collect::<String>() + "…";
    // Invariant: a prefix of `lo` characters fits (0 always does, as "…"), `hi` does not.
    let (mut lo, mut hi) = (0, chars.len());
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if fits(&shortened(mid))? {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(shortened(lo))
}

/// A translucent colour blended over white into an opaque one (for legend patches).
pub(super) fn over_white(c: RGBAColor) -> RGBColor {
    let RGBAColor(r, g, b, a) = c;
    let mix = |c: u8| (f64::from(c) * a + 255.0 * (1.0 - a)).round() as u8;
    RGBColor(mix(r), mix(g), mix(b))
}

/// An entry (a `Key::Gap` with an empty label is a small vertical space).
pub(super) fn entry(label: impl Into<String>, key: Key) -> LegendEntry {
    LegendEntry {
        label: label.into(),
        key,
    }
}
