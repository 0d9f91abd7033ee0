//! The world panel at equal scale: obstacles, the path (at the instants when the target moves)
//! and the trajectories; the obstacles and the path are shared with the sweep's outcome map.

use gvf_sim::contour::Polyline;
use gvf_sim::figure::{
    Bounds, Figure, ObstacleCircles, Point, circle_points, clip, finite_pt, finite_runs, sample_at,
    thin,
};
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::legend::{Key, LegendEntry, SQUARE, entry};
use super::{
    Area, Drawn, FONT, Failed, INK, LEGEND_W, MARGIN, MAX_PLOT_H, MIN_PLOT_H, PATH_INK, REACTIVE,
    REPULSIVE, TARGET_INK, WIDTH, X_LABEL_AREA, Y_LABEL_AREA, chart, grid, instant_alpha,
    vehicle_colour,
};

/// A chart in the world frame, m.
pub(super) type World<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The world box `(x, y)` of `bounds` at equal scale for the width of a figure's charts, and
/// the height of its panel, layout pixels.
pub(super) fn world_box(bounds: &Bounds) -> (Point, Point, u32) {
    let plot_w = WIDTH - LEGEND_W - 2 * MARGIN - Y_LABEL_AREA;
    let (xr, yr, plot_h) = bounds.equal_aspect(f64::from(plot_w), (MIN_PLOT_H, MAX_PLOT_H));
    (xr, yr, plot_h + 2 * MARGIN + X_LABEL_AREA)
}

/// The world chart over `xr × yr` with its grid.
pub(super) fn world_chart<DB: DrawingBackend>(
    area: &Area<DB>,
    xr: Point,
    yr: Point,
    k: u32,
) -> Result<World<'_, DB>, Failed<DB>> {
    let mut chart = chart(area, (xr.0..xr.1, yr.0..yr.1), MARGIN, k)?;
    grid(&mut chart.configure_mesh(), (15, 17), k)
        .x_desc("x (m)")
        .y_desc("y (m)")
        .draw()?;
    Ok(chart)
}

/// The parts of the polyline `pts` inside the chart, thinned to its pixels.
fn visible<DB: DrawingBackend>(chart: &World<'_, DB>, pts: &[Point]) -> Vec<Vec<Point>> {
    let (x, y) = (chart.x_range(), chart.y_range());
    let (pw, _) = chart.plotting_area().dim_in_pixel();
    let mpp = (x.end - x.start) / f64::from(pw.max(1));
    let runs = clip(pts, (x.start, x.end), (y.start, y.end));
    runs.iter().map(|run| thin(run, mpp)).collect()
}

/// Each obstacle's reactive (light fill, dashed edge) and repulsive (red) circles, at each of
/// its centres (lighter earlier), with its track when it moves and its name.
pub(super) fn draw_obstacles<DB: DrawingBackend>(
    chart: &mut World<'_, DB>,
    obstacles: &[ObstacleCircles],
    k: u32,
) -> Drawn<DB> {
    let ki = k as i32;
    let label = TextStyle::from((FONT, 14 * k).into_font());
    for o in obstacles {
        let n = o.centres.len();
        if o.moving {
            let style = TARGET_INK.stroke_width(k);
            let track = DashedLineSeries::new(o.centres.clone(), 4 * k, 5 * k, style);
            chart.draw_series(track)?;
        }
        for (j, &c) in o.centres.iter().enumerate() {
            let a = if o.moving { instant_alpha(j, n) } else { 1.0 };
            let reactive = circle_points(c, o.reactive);
            let repulsive = circle_points(c, o.repulsive);
            let edge = REACTIVE.mix(a).stroke_width(2 * k);
            let fill = REACTIVE.mix(0.10 * a).filled();
            chart.draw_series([Polygon::new(reactive.clone(), fill)])?;
            chart.draw_series([DashedPathElement::new(reactive, 7 * k, 5 * k, edge)])?;
            let edge = REPULSIVE.mix(a).stroke_width(2 * k);
            let fill = REPULSIVE.mix(0.28 * a).filled();
            chart.draw_series([Polygon::new(repulsive.clone(), fill)])?;
            chart.draw_series([PathElement::new(repulsive, edge)])?;
            if j + 1 == n {
                let name = Text::new(o.name.clone(), (4 * ki, -20 * ki), label.color(&REPULSIVE));
                chart.draw_series([EmptyElement::at((c.0, c.1 + o.reactive)) + name])?;
            }
        }
    }
    Ok(())
}

/// The path's polylines `set` at opacity `a`, the closed ones closed.
pub(super) fn draw_path<DB: DrawingBackend>(
    chart: &mut World<'_, DB>,
    set: &[Polyline],
    a: f64,
    k: u32,
) -> Drawn<DB> {
    for l in set {
        let mut pts: Vec<Point> = l.points.iter().map(|p| (p[0], p[1])).collect();
        if l.closed
            && let Some(&first) = pts.first()
        {
            pts.push(first);
        }
        let style = PATH_INK.mix(a).stroke_width(2 * k);
        let runs = visible(chart, &pts).into_iter();
        chart.draw_series(runs.map(|run| PathElement::new(run, style)))?;
    }
    Ok(())
}

/// The legend lines of the obstacles' circles.
pub(super) fn obstacle_legend(out: &mut Vec<LegendEntry>) {
    out.push(entry("reactive area (R1)", Key::Dashed(REACTIVE.into(), 2)));
    out.push(entry("repulsive area (R2)", Key::Patch(REPULSIVE)));
}

/// The world panel of a run: obstacles, the path at each instant (with the target's track and
/// marks when it moves), each trajectory with its start, end, positions at the instants and
/// `hybrid` mode switches.
pub(super) fn draw_world<DB: DrawingBackend>(f: &Figure, area: &Area<DB>, k: u32) -> Drawn<DB> {
    let ki = k as i32;
    let (xr, yr, _) = world_box(&f.bounds);
    let mut chart = world_chart(area, xr, yr, k)?;
    let label = TextStyle::from((FONT, 14 * k).into_font());
    draw_obstacles(&mut chart, &f.obstacles, k)?;

    // Target track and the path.
    for run in visible(&chart, &f.target_track) {
        let style = TARGET_INK.stroke_width(2 * k);
        chart.draw_series(DashedLineSeries::new(run, 3 * k, 5 * k, style))?;
    }
    let n_paths = f.paths.len();
    for (j, set) in f.paths.iter().enumerate() {
        let a = instant_alpha(j, n_paths);
        draw_path(&mut chart, set, a, k)?;
        if f.target_moves {
            let m = f.target_marks[j];
            chart.draw_series([Cross::new(m, 5 * k, PATH_INK.mix(a).stroke_width(2 * k))])?;
            let text = format!("t = {:.0} s", f.instants[j]);
            let (tw, _) = chart.plotting_area().estimate_text_size(&text, &label)?;
            // Under the closed curves of the path if there are any, else by the target.
            let bottom = set
                .iter()
                .filter(|l| l.closed)
                .flat_map(|l| l.points.iter())
                .map(|p| p[1])
                .fold(f64::INFINITY, f64::min);
            let (at, dy) = if bottom.is_finite() {
                ((m.0, bottom), 5 * ki)
            } else {
                (m, 9 * ki)
            };
            let colour = PATH_INK.mix(a.max(0.6));
            let text = Text::new(text, (-(tw as i32) / 2, dy), label.color(&colour));
            chart.draw_series([EmptyElement::at(at) + text])?;
        }
    }

    // Trajectories, start and end markers, and positions at the instants.
    for (i, v) in f.vehicles.iter().enumerate() {
        let colour = vehicle_colour(i);
        for seg in finite_runs(&v.xy) {
            let runs = visible(&chart, seg).into_iter();
            chart.draw_series(runs.map(|run| PathElement::new(run, colour.stroke_width(2 * k))))?;
        }
        let mut finite = v.xy.iter().copied().filter(|&p| finite_pt(p));
        if let Some(s) = finite.next() {
            let e = finite.next_back().unwrap_or(s);
            chart.draw_series([Circle::new(s, 7 * k, colour.stroke_width(3 * k))])?;
            chart.draw_series([Circle::new(s, 5 * k, WHITE.filled())])?;
            chart.draw_series([TriangleMarker::new(e, 7 * k, colour.filled())])?;
        }
        let inner = f.instants.len().saturating_sub(2);
        for &t in f.instants.iter().skip(1).take(inner) {
            if let Some(p) = sample_at(&v.t, &v.xy, t).filter(|&p| finite_pt(p)) {
                chart.draw_series([Circle::new(p, 5 * k, colour.filled())])?;
                chart.draw_series([Circle::new(p, 5 * k, WHITE.stroke_width(k))])?;
            }
        }
        // Where the `hybrid` mode switched: a hollow square each.
        let r = SQUARE * ki;
        chart.draw_series(v.switches.iter().map(|&p| {
            EmptyElement::at(p)
                + Rectangle::new([(-r, -r), (r, r)], WHITE.filled())
                + Rectangle::new([(-r, -r), (r, r)], INK.stroke_width(2 * k))
        }))?;
    }
    Ok(())
}

pub(super) fn world_legend(f: &Figure) -> Vec<LegendEntry> {
    let seconds = |ts: &[f64]| {
        ts.iter()
            .map(|t| format!("{t:.0}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut out: Vec<LegendEntry> = (0..f.vehicles.len())
        .map(|i| {
            let label = format!("{} trajectory", f.vehicles[i].name);
            entry(label, Key::Line(vehicle_colour(i).to_rgba(), 2))
        })
        .collect();
    if !f.vehicles.is_empty() {
        let c = if f.vehicles.len() == 1 {
            vehicle_colour(0)
        } else {
            INK
        };
        out.push(entry("start", Key::Ring(c)));
        out.push(entry("end", Key::Triangle(c)));
        if f.instants.len() > 2 {
            let inner = &f.instants[1..f.instants.len() - 1];
            out.push(entry(
                format!("position at t = {} s", seconds(inner)),
                Key::Dot(c),
            ));
        }
        if f.vehicles.iter().any(|v| !v.switches.is_empty()) {
            out.push(entry("hybrid mode switch", Key::Square(INK)));
        }
    }
    out.push(entry("", Key::Gap));
    if f.target_moves {
        let n = f.paths.len();
        for (k, t) in f.instants.iter().enumerate() {
            let key = Key::Line(PATH_INK.mix(instant_alpha(k, n)), 2);
            out.push(entry(format!("path at t = {t:.0} s"), key));
        }
        out.push(entry("target (frame origin)", Key::Cross(PATH_INK)));
        out.push(entry("target track", Key::Dashed(TARGET_INK.into(), 2)));
    } else {
        out.push(entry("path", Key::Line(PATH_INK.into(), 2)));
    }
    if !f.obstacles.is_empty() {
        out.push(entry("", Key::Gap));
        obstacle_legend(&mut out);
        if f.obstacles.iter().any(|o| o.moving) {
            let label = format!("moving obstacles at t = {} s", seconds(&f.instants));
            out.push(entry(label, Key::Gap));
            out.push(entry("obstacle track", Key::Dashed(TARGET_INK.into(), 1)));
        }
    }
    out
}
