//! The bank panel of fixed-wing runs: each fixed-wing's bank angle `φ` and its command `φ_c`
//! over time, in degrees.

use gvf_sim::figure::Figure;
use plotters::prelude::*;

use super::legend::{Key, LegendEntry, entry};
use super::{Area, Drawn, chart, grid, span, vehicle_colour};

/// Whether any vehicle of the run is a fixed-wing (it has a bank series).
pub(super) fn any(f: &Figure) -> bool {
    f.vehicles.iter().any(|v| !v.bank.is_empty())
}

/// The bank panel of a run.
pub(super) fn draw_bank<DB: DrawingBackend>(f: &Figure, area: &Area<DB>, k: u32) -> Drawn<DB> {
    let degrees = |series: &[(f64, f64)]| -> Vec<(f64, f64)> {
        series
            .iter()
            .filter(|(t, b)| t.is_finite() && b.is_finite())
            .map(|&(t, b)| (t, b.to_degrees()))
            .collect()
    };
    let all = f.vehicles.iter().flat_map(|v| {
        v.bank
            .iter()
            .chain(&v.bank_command)
            .map(|p| p.1.to_degrees().abs())
    });
    let hi = span(all).map_or(45.0, |(_, hi)| (hi * 1.1).max(1.0));
    let t1 = if f.duration > 0.0 { f.duration } else { 1.0 };
    let mut chart = chart(area, (0.0..t1, -hi..hi), 6, k)?;
    grid(&mut chart.configure_mesh(), (15, 17), k)
        .x_desc("t (s)")
        .y_desc("bank (°)")
        .draw()?;
    for (i, v) in f.vehicles.iter().enumerate() {
        let colour = vehicle_colour(i);
        chart.draw_series([PathElement::new(
            degrees(&v.bank),
            colour.stroke_width(2 * k),
        )])?;
        let style = colour.mix(0.6).stroke_width(k);
        chart.draw_series(DashedLineSeries::new(
            degrees(&v.bank_command),
            5 * k,
            4 * k,
            style,
        ))?;
    }
    Ok(())
}

/// Its legend.
pub(super) fn bank_legend(f: &Figure) -> Vec<LegendEntry> {
    let mut out = Vec::new();
    for (i, v) in f
        .vehicles
        .iter()
        .enumerate()
        .filter(|(_, v)| !v.bank.is_empty())
    {
        let colour = vehicle_colour(i);
        out.push(entry(
            format!("{} bank φ", v.name),
            Key::Line(colour.to_rgba(), 2),
        ));
        let key = Key::Dashed(colour.mix(0.6), 1);
        out.push(entry(format!("{} bank command φ_c", v.name), key));
    }
    out
}
