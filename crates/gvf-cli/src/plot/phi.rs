//! The bottom panel: `|φ|` and the distance estimate `|φ| / ‖∇φ‖` over time on a log scale,
//! the tolerance, each convergence time, and (one vehicle) the time spent inside an area.

use gvf_sim::figure::{Point, thin_log};
use gvf_sim::sample::Region;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::legend::{Key, LegendEntry, OverWhite as _, entry};
use super::{
    FONT, GRID_BOLD, GRID_LIGHT, MARGIN, REACTIVE, REPULSIVE, RunPlot, TARGET_INK, X_LABEL_AREA,
    Y_LABEL_AREA, tick, vehicle_colour,
};

impl RunPlot {
    pub(super) fn draw_phi<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        k: u32,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let (f, ki) = (&self.fig, k as i32);
        let (lo, hi) = self.phi_range();
        let t1 = if f.duration > 0.0 { f.duration } else { 1.0 };
        let mut chart = ChartBuilder::on(area)
            .margin(MARGIN * k)
            .margin_top(6 * k)
            .x_label_area_size(X_LABEL_AREA * k)
            .y_label_area_size(Y_LABEL_AREA * k)
            .build_cartesian_2d(0.0..t1, (lo..hi).log_scale())?;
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
        chart
            .configure_mesh()
            .x_desc("t (s)")
            .x_label_formatter(&|v| tick(*v))
            .y_desc("|φ|,  distance (m)")
            .y_label_formatter(&|v| decade_label(*v))
            .label_style((FONT, 15 * k))
            .axis_desc_style((FONT, 17 * k))
            .light_line_style(GRID_LIGHT)
            .bold_line_style(GRID_BOLD)
            .draw()?;
        let (pw, _) = chart.plotting_area().dim_in_pixel();
        let spp = t1 / f64::from(pw.max(1));
        chart.draw_series(DashedLineSeries::new(
            [(0.0, f.tolerance), (t1, f.tolerance)],
            3 * k,
            4 * k,
            TARGET_INK.stroke_width(k),
        ))?;
        for (i, v) in f.vehicles.iter().enumerate() {
            let colour = vehicle_colour(i);
            let clamp = |x: f64| x.abs().clamp(lo, hi);
            let phi: Vec<Point> =
                v.t.iter()
                    .zip(&v.phi)
                    .filter(|(t, p)| t.is_finite() && p.is_finite())
                    .map(|(&t, &p)| (t, clamp(p)))
                    .collect();
            let dist: Vec<Point> =
                v.t.iter()
                    .zip(&v.distance)
                    .filter(|(t, d)| t.is_finite() && d.is_finite())
                    .map(|(&t, &d)| (t, clamp(d)))
                    .collect();
            chart.draw_series([PathElement::new(
                thin_log(&phi, spp),
                colour.stroke_width(2 * k),
            )])?;
            chart.draw_series(DashedLineSeries::new(
                thin_log(&dist, spp),
                6 * k,
                4 * k,
                colour.mix(0.8).stroke_width(2 * k),
            ))?;
            if let Some(tc) = v.convergence_time {
                chart.draw_series([PathElement::new(
                    vec![(tc, lo), (tc, hi)],
                    colour.mix(0.7).stroke_width(k),
                )])?;
                chart.draw_series([EmptyElement::at((tc, hi))
                    + Text::new(
                        "converged",
                        (4 * ki, 4 * ki),
                        TextStyle::from((FONT, 13 * k).into_font()).color(&colour),
                    )])?;
            }
        }
        Ok(())
    }

    pub(super) fn phi_legend(&self) -> Vec<LegendEntry> {
        let f = &self.fig;
        let mut out = Vec::new();
        for (i, v) in f.vehicles.iter().enumerate() {
            let colour = vehicle_colour(i);
            out.push(entry(
                format!("{} |φ|", v.name),
                Key::Line(colour.to_rgba(), 2),
            ));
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
                    let key = Key::Patch(colour.into_rgb_over_white());
                    out.push(entry(format!("inside a {what} area"), key));
                }
            }
        }
        out
    }

    /// The log axis range of `|φ|` and the distance: whole decades around the data.
    fn phi_range(&self) -> (f64, f64) {
        let f = &self.fig;
        let mut lo = f64::INFINITY;
        let mut hi = 0.0_f64;
        for v in &f.vehicles {
            for &x in v.phi.iter().chain(&v.distance) {
                let a = x.abs();
                if a.is_finite() && a > 0.0 {
                    lo = lo.min(a);
                    hi = hi.max(a);
                }
            }
        }
        if f.tolerance.is_finite() && f.tolerance > 0.0 {
            lo = lo.min(f.tolerance);
            hi = hi.max(f.tolerance);
        }
        if hi <= 0.0 || !hi.is_finite() || !lo.is_finite() {
            return (1e-3, 1.0);
        }
        let hi = 10_f64.powf(hi.log10().ceil().max(lo.log10().floor() + 1.0));
        let lo = 10_f64.powf(lo.log10().floor()).max(hi * 1e-12);
        (lo, hi)
    }
}

/// Labels decades of a log axis as `10ⁿ` (and anything else as a number).
fn decade_label(v: f64) -> String {
    let e = v.log10();
    if (e - e.round()).abs() > 1e-6 {
        return format!("{v:.2e}");
    }
    let e = e.round() as i64;
    match e {
        0 => "1".into(),
        1 => "10".into(),
        _ => {
            const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
            let mut s = String::from("10");
            if e < 0 {
                s.push('⁻');
            }
            for d in e.unsigned_abs().to_string().bytes() {
                s.push(SUP[usize::from(d - b'0')]);
            }
            s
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
