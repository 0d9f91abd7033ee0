//! The bottom panel: `|φ|` and the distance estimate `|φ| / ‖∇φ‖` over time on a log scale,
//! the tolerance, each convergence time, and (one vehicle) the time spent inside an area.

use gvf_core::Region;
use gvf_sim::figure::{Figure, Point, thin_log};
use plotters::prelude::*;

use super::legend::{Key, LegendEntry, entry, over_white};
use super::{
    Area, Drawn, FONT, REACTIVE, REPULSIVE, TARGET_INK, chart, grid, span, vehicle_colour,
};

/// The φ panel of a run.
pub(super) fn draw_phi<DB: DrawingBackend>(f: &Figure, area: &Area<DB>, k: u32) -> Drawn<DB> {
    let ki = k as i32;
    let (lo, hi) = phi_range(f);
    let t1 = if f.duration > 0.0 { f.duration } else { 1.0 };
    let mut chart = chart(area, (0.0..t1, (lo..hi).log_scale()), 6, k)?;
    // Background: time inside a reactive / repulsive area (one vehicle only: with several
    // it would be ambiguous).
    if let [v] = f.vehicles.as_slice() {
        for s in &v.inside {
            let style = if s.region == Region::Repulsive {
                REPULSIVE.mix(0.16)
            } else {
                REACTIVE.mix(0.13)
            };
            chart.draw_series([Rectangle::new([(s.t0, lo), (s.t1, hi)], style.filled())])?;
        }
    }
    grid(&mut chart.configure_mesh(), (15, 17), k)
        .x_desc("t (s)")
        .y_desc("|φ|,  distance (m)")
        .y_label_formatter(&|v| decade_label(*v))
        .draw()?;
    let (pw, _) = chart.plotting_area().dim_in_pixel();
    let spp = t1 / f64::from(pw.max(1));
    let tolerance = [(0.0, f.tolerance), (t1, f.tolerance)];
    let style = TARGET_INK.stroke_width(k);
    chart.draw_series(DashedLineSeries::new(tolerance, 3 * k, 4 * k, style))?;
    for (i, v) in f.vehicles.iter().enumerate() {
        let colour = vehicle_colour(i);
        // The finite samples of `values`, clamped into the axis and thinned to its pixels.
        let series = |values: &[f64]| {
            let pts: Vec<Point> =
                v.t.iter()
                    .zip(values)
                    .filter(|(t, x)| t.is_finite() && x.is_finite())
                    .map(|(&t, &x)| (t, x.abs().clamp(lo, hi)))
                    .collect();
            thin_log(&pts, spp)
        };
        let phi = PathElement::new(series(&v.phi), colour.stroke_width(2 * k));
        chart.draw_series([phi])?;
        let style = colour.mix(0.8).stroke_width(2 * k);
        let distance = DashedLineSeries::new(series(&v.distance), 6 * k, 4 * k, style);
        chart.draw_series(distance)?;
        if let Some(tc) = v.convergence_time {
            let style = colour.mix(0.7).stroke_width(k);
            chart.draw_series([PathElement::new(vec![(tc, lo), (tc, hi)], style)])?;
            let style = TextStyle::from((FONT, 13 * k).into_font()).color(&colour);
            let text = Text::new("converged", (4 * ki, 4 * ki), style);
            chart.draw_series([EmptyElement::at((tc, hi)) + text])?;
        }
    }
    Ok(())
}

pub(super) fn phi_legend(f: &Figure) -> Vec<LegendEntry> {
    let mut out = Vec::new();
    for (i, v) in f.vehicles.iter().enumerate() {
        let colour = vehicle_colour(i);
        let label = format!("{} |φ|", v.name);
        out.push(entry(label, Key::Line(colour.to_rgba(), 2)));
        let label = format!("{} distance |φ|/‖∇φ‖ (m)", v.name);
        out.push(entry(label, Key::Dashed(colour.mix(0.8), 2)));
    }
    let label = format!("tolerance {} m", f.tolerance);
    out.push(entry(label, Key::Dashed(TARGET_INK.into(), 1)));
    if f.vehicles.iter().any(|v| v.convergence_time.is_some()) {
        out.push(entry("convergence time", Key::VLine(TARGET_INK)));
    }
    if let [v] = f.vehicles.as_slice() {
        for (region, colour, what) in [
            (Region::Reactive, REACTIVE.mix(0.25), "reactive"),
            (Region::Repulsive, REPULSIVE.mix(0.35), "repulsive"),
        ] {
            if v.inside.iter().any(|s| s.region == region) {
                let key = Key::Patch(over_white(colour));
                out.push(entry(format!("inside a {what} area"), key));
            }
        }
    }
    out
}

/// The log axis range of `|φ|` and the distance: whole decades around the data and the
/// tolerance.
fn phi_range(f: &Figure) -> (f64, f64) {
    let values = f
        .vehicles
        .iter()
        .flat_map(|v| v.phi.iter().chain(&v.distance));
    let positive = values.chain([&f.tolerance]).map(|x| x.abs());
    let Some((lo, hi)) = span(positive.filter(|a| a.is_finite() && *a > 0.0)) else {
        return (1e-3, 1.0);
    };
    let hi = 10_f64.powf(hi.log10().ceil().max(lo.log10().floor() + 1.0));
    let lo = 10_f64.powf(lo.log10().floor()).max(hi * 1e-12);
    (lo, hi)
}

/// Labels decades of a log axis as `10ⁿ` (and anything else as a number).
fn decade_label(v: f64) -> String {
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let e = v.log10();
    if (e - e.round()).abs() > 1e-6 {
        return format!("{v:.2e}");
    }
    match e.round() as i64 {
        0 => "1".into(),
        1 => "10".into(),
        e => {
            let sign = if e < 0 { "⁻" } else { "" };
            let digits = e.unsigned_abs().to_string();
            let exponent: String = digits.bytes().map(|d| SUP[usize::from(d - b'0')]).collect();
            format!("10{sign}{exponent}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decade_labels() {
        assert_eq!(decade_label(1e-3), "10⁻³");
        assert_eq!(decade_label(100.0), "10²");
        assert_eq!(decade_label(1.0), "1");
        assert_eq!(decade_label(1e12), "10¹²");
    }
}
