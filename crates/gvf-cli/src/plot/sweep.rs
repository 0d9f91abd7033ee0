//! The plot of a sweep: the outcome map of a start sweep, or each metric against the varied
//! parameter, from [`gvf_sim::figure::SweepFigure`].

use gvf_sim::figure::{METRICS, ParameterRun, Start, SweepFigure, SweepView, number};
use gvf_sim::sweep::{Level, Outcome};
use plotters::prelude::*;

use super::legend::{Key, LegendEntry, draw_legend, entry};
use super::world::{World, draw_obstacles, draw_path, obstacle_legend, world_box, world_chart};
use super::{
    Area, Drawing, Drawn, FONT, INK, PATH_INK, REACTIVE, REPULSIVE, TITLE_H, WIDTH, X_LABEL_AREA,
    chart, grid, span, tick,
};

/// Height of one metric's panel, layout pixels.
const PANEL_H: u32 = 250;
/// Most distinct values drawn as categories (more: a numeric axis).
const MAX_CATEGORIES: usize = 24;
/// Length of a heading arrow on the map, layout pixels.
const ARROW: f64 = 12.0;

/// The classes in the order they are drawn: the failures over the converged runs.
const DRAW_ORDER: [Outcome; 5] = [
    Outcome::Converged,
    Outcome::Rejoining,
    Outcome::Circling,
    Outcome::Repulsive,
    Outcome::Diverged,
];

/// Each class's colour.
fn outcome_colour(o: Outcome) -> RGBColor {
    match o {
        Outcome::Converged => RGBColor(0, 130, 60),
        Outcome::Rejoining => RGBColor(31, 119, 180),
        Outcome::Circling => REACTIVE,
        Outcome::Repulsive => REPULSIVE,
        Outcome::Diverged => RGBColor(90, 30, 120),
    }
}

/// The x axis of the parameter plot: the distinct values as categories, or numbers.
enum XAxis {
    /// The values in order (sorted when numeric), drawn at `0, 1, …`.
    Categories(Vec<Level>),
    /// A numeric axis over `lo..hi`.
    Numeric(f64, f64),
}

impl XAxis {
    fn of(runs: &[ParameterRun]) -> Self {
        let mut distinct: Vec<Level> = Vec::new();
        for r in runs {
            if !distinct.contains(&r.value) {
                distinct.push(r.value.clone());
                if distinct.len() > MAX_CATEGORIES {
                    break;
                }
            }
        }
        let numeric = distinct.iter().all(|l| number(l).is_some());
        if distinct.len() <= MAX_CATEGORIES || !numeric {
            if numeric {
                distinct.sort_by(|a, b| number(a).partial_cmp(&number(b)).expect("finite"));
            }
            return Self::Categories(distinct);
        }
        let xs = runs.iter().filter_map(|r| number(&r.value));
        let (lo, hi) = span(xs).expect("more numbers than categories");
        let pad = ((hi - lo) * 0.04).max(1e-9);
        Self::Numeric(lo - pad, hi + pad)
    }

    fn range(&self) -> (f64, f64) {
        match self {
            Self::Categories(c) => (-0.5, c.len() as f64 - 0.5),
            Self::Numeric(lo, hi) => (*lo, *hi),
        }
    }

    /// Where `l` goes (`None` for a value past the categories).
    fn at(&self, l: &Level) -> Option<f64> {
        match self {
            Self::Categories(c) => c.iter().position(|v| v == l).map(|i| i as f64),
            Self::Numeric(..) => number(l),
        }
    }

    fn label(&self, x: f64) -> String {
        match self {
            Self::Categories(c) => {
                // Only at a category's place; a word without its quotes.
                let i = x.round();
                let on_tick = (x - i).abs() <= 1e-6 && i >= 0.0;
                match c.get(i as usize).filter(|_| on_tick) {
                    Some(Level::Str(s)) => s.clone(),
                    Some(l) => l.to_string(),
                    None => String::new(),
                }
            }
            Self::Numeric(..) => tick(&x),
        }
    }
}

/// Each start: a dot with an arrow along its heading, in its class's colour (the failures
/// over the converged runs).
fn draw_starts<DB: DrawingBackend>(
    chart: &mut World<'_, DB>,
    starts: &[Start],
    k: u32,
) -> Drawn<DB> {
    let len = ARROW * f64::from(k);
    for class in DRAW_ORDER {
        let colour = outcome_colour(class);
        let arrow = |s: &Start| {
            // Pixel offsets `l` along the heading turned by `a`: y grows downward.
            let at = |l: f64, a: f64| {
                let (sin, cos) = (s.heading + a).sin_cos();
                ((l * cos).round() as i32, -(l * sin).round() as i32)
            };
            let tip = at(len, 0.0);
            let barb = |a: f64| {
                let (bx, by) = at(len * 0.4, a);
                (tip.0 + bx, tip.1 + by)
            };
            EmptyElement::at(s.position)
                + Circle::new((0, 0), 2 * k, colour.filled())
                + PathElement::new(vec![(0, 0), tip], colour.stroke_width(k))
                + PathElement::new(vec![barb(2.6), tip, barb(-2.6)], colour.stroke_width(k))
        };
        chart.draw_series(starts.iter().filter(|s| s.outcome == class).map(arrow))?;
    }
    Ok(())
}

/// Each class with its count and share, keyed by a dot (with `crosses`: a cross but for the
/// converged runs).
fn class_legend(fig: &SweepFigure, crosses: bool) -> Vec<LegendEntry> {
    let done = fig.completed().max(1) as f64;
    let mut out = vec![entry("outcome: runs (share)", Key::Gap)];
    for (&o, &n) in Outcome::ALL.iter().zip(&fig.counts) {
        let label = format!("{}: {n} ({:.1} %)", o.as_str(), 100.0 * n as f64 / done);
        let c = outcome_colour(o);
        let key = if crosses && o != Outcome::Converged {
            Key::Cross(c)
        } else {
            Key::Dot(c)
        };
        out.push(entry(label, key));
    }
    out
}

/// Metric `m` of the runs against the parameter `key`: each run a dot (converged) or a cross
/// (any other class), in its class's colour, and the median of each category.
fn draw_metric<DB: DrawingBackend>(
    area: &Area<DB>,
    (key, runs): (&str, &[ParameterRun]),
    x: &XAxis,
    m: usize,
    last: bool,
    k: u32,
) -> Drawn<DB> {
    // Each run's place on the x axis, its value (if any) and its class.
    type Run = (f64, Option<f64>, Outcome);
    let pts: Vec<Run> = runs
        .iter()
        .filter_map(|r| {
            let v = r.metrics[m].filter(|v| v.is_finite());
            Some((x.at(&r.value)?, v, r.outcome))
        })
        .collect();
    let (lo, hi) = span(pts.iter().filter_map(|p| p.1)).unwrap_or((0.0, 1.0));
    let pad = ((hi - lo) * 0.06).max(hi.abs().max(1.0) * 1e-3);
    // Runs without the value (never converged) sit on a line above the others.
    let any_never = pts.iter().any(|p| p.1.is_none());
    let never = hi + 3.0 * pad;
    let y_hi = if any_never {
        never + 2.0 * pad
    } else {
        hi + pad
    };
    let (x0, x1) = x.range();
    let mut chart = chart(area, (x0..x1, (lo - pad)..y_hi), 6, k)?;
    let x_label = |v: &f64| x.label(*v);
    let mut mesh = chart.configure_mesh();
    grid(&mut mesh, (14, 15), k)
        .y_desc(METRICS[m].1)
        .x_label_formatter(&x_label);
    if let XAxis::Categories(c) = x {
        mesh.x_labels(c.len());
    }
    if last {
        mesh.x_desc(key);
    }
    mesh.draw()?;
    // Within a category the runs are spread over its width (by index, the same every time) so
    // that equal values do not hide each other.
    let spread = match x {
        XAxis::Categories(_) => 0.6,
        XAxis::Numeric(..) => 0.0,
    };
    let at = |i: usize, px: f64| px + spread * ((i as f64 * 0.618_034).fract() - 0.5);
    for class in DRAW_ORDER {
        let colour = outcome_colour(class);
        let mine = pts.iter().enumerate().filter(|(_, p)| p.2 == class);
        if class == Outcome::Converged {
            let style = colour.mix(0.6).filled();
            let dot =
                |(i, &(px, v, _)): (usize, &Run)| Some(Circle::new((at(i, px), v?), 3 * k, style));
            chart.draw_series(mine.filter_map(dot))?;
        } else {
            let cross = |(i, &(px, v, _)): (usize, &Run)| {
                let y = v.unwrap_or(never);
                Cross::new((at(i, px), y), 4 * k, colour.stroke_width(k))
            };
            chart.draw_series(mine.map(cross))?;
        }
    }
    if let XAxis::Categories(c) = x {
        for i in 0..c.len() {
            let mut v: Vec<f64> = pts
                .iter()
                .filter(|p| p.0 == i as f64)
                .filter_map(|p| p.1)
                .collect();
            v.sort_by(f64::total_cmp);
            if let (Some(a), Some(b)) = (v.get((v.len().max(1) - 1) / 2), v.get(v.len() / 2)) {
                let (y, x) = (0.5 * (a + b), i as f64);
                let bar = vec![(x - spread / 2.0, y), (x + spread / 2.0, y)];
                chart.draw_series([PathElement::new(bar, INK.stroke_width(2 * k))])?;
            }
        }
    }
    if any_never {
        let style = TextStyle::from((FONT, 13 * k).into_font()).color(&INK);
        let text = Text::new("never", (4 * k as i32, -16 * k as i32), style);
        chart.draw_series([EmptyElement::at((x0, never)) + text])?;
    }
    Ok(())
}

impl Drawing for SweepFigure {
    fn size(&self) -> (u32, u32) {
        let body = match &self.view {
            SweepView::Map { bounds, .. } => world_box(bounds).2,
            SweepView::Parameter { .. } => METRICS.len() as u32 * PANEL_H + X_LABEL_AREA,
        };
        (WIDTH, TITLE_H + body)
    }

    /// The scenario's name and what is shown; the runs drawn and the other varied keys.
    fn title(&self) -> (Vec<(String, RGBColor)>, String) {
        let (what, others) = match &self.view {
            SweepView::Map { .. } => ("outcome of each start".to_string(), String::new()),
            SweepView::Parameter { key, others, .. } => (
                format!("metrics against {key}"),
                if others.is_empty() {
                    String::new()
                } else {
                    format!("; also varied: {}", others.join(", "))
                },
            ),
        };
        let pieces = vec![(self.title.clone(), INK), (format!("   —   {what}"), INK)];
        let sub = format!("{} of {} runs{others}", self.completed(), self.runs);
        (pieces, sub)
    }

    fn draw<DB: DrawingBackend>(&self, charts: &Area<DB>, legend: &Area<DB>, k: u32) -> Drawn<DB> {
        let (key, runs) = match &self.view {
            SweepView::Map {
                starts,
                path,
                obstacles,
                bounds,
            } => {
                let (xr, yr, _) = world_box(bounds);
                let mut chart = world_chart(charts, xr, yr, k)?;
                draw_obstacles(&mut chart, obstacles, k)?;
                draw_path(&mut chart, path, 1.0, k)?;
                draw_starts(&mut chart, starts, k)?;
                let mut out = class_legend(self, false);
                out.push(entry("a dot at each start, its arrow", Key::Gap));
                out.push(entry("along the start heading", Key::Gap));
                out.push(entry("path at t = 0 s", Key::Line(PATH_INK.into(), 2)));
                if !obstacles.is_empty() {
                    out.push(entry("", Key::Gap));
                    obstacle_legend(&mut out);
                }
                return draw_legend(legend, &out, k);
            }
            SweepView::Parameter { key, runs, .. } => (key.as_str(), runs.as_slice()),
        };
        let x = XAxis::of(runs);
        let mut rest = charts.clone();
        for m in 0..METRICS.len() {
            let last = m + 1 == METRICS.len();
            let h = if last {
                rest.dim_in_pixel().1
            } else {
                PANEL_H * k
            };
            let (panel, below) = rest.split_vertically(h);
            draw_metric(&panel, (key, runs), &x, m, last, k)?;
            rest = below;
        }
        let mut out = class_legend(self, true);
        out.push(entry("", Key::Gap));
        out.push(entry("median of each value", Key::Line(INK.into(), 2)));
        draw_legend(legend, &out, k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use gvf_sim::Sweep;
    use std::path::Path;

    fn runs(values: &[Level]) -> Vec<ParameterRun> {
        let run = |v: &Level| ParameterRun {
            value: v.clone(),
            outcome: Outcome::Converged,
            metrics: [Some(1.0); 4],
        };
        values.iter().map(run).collect()
    }

    #[test]
    fn few_values_are_categories() {
        let x = XAxis::of(&runs(&[0.5, 0.02, 0.5].map(Level::Float)));
        assert_eq!(x.range(), (-0.5, 1.5));
        assert_eq!(x.at(&Level::Float(0.02)), Some(0.0), "numbers sorted");
        assert_eq!((x.label(1.0), x.label(0.5)), ("0.5".into(), String::new()));
        let words = ["ccw", "auto"].map(|w| Level::Str(w.into()));
        let x = XAxis::of(&runs(&words));
        assert_eq!(x.label(0.0), "ccw", "words in the sweep's order");
    }

    #[test]
    fn many_numbers_are_a_numeric_axis() {
        let v: Vec<Level> = (0..100).map(|i| Level::Float(f64::from(i))).collect();
        let x = XAxis::of(&runs(&v));
        let (lo, hi) = x.range();
        assert!(lo < 0.0 && hi > 99.0);
        assert_eq!(x.at(&Level::Float(42.0)), Some(42.0));
    }

    /// Paper case 1 from three starts, and `extra`.
    fn svg(extra: &str) -> (SweepFigure, String) {
        let case1 = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios/paper-case1-static-sinusoid.toml");
        let base = std::fs::read_to_string(case1).unwrap();
        let starts = "[sweep]\n[sweep.start]\ny = [-8.0, 8.0, 3]\n";
        let sweep = Sweep::from_toml(&format!("{base}{starts}{extra}")).unwrap();
        let mut fig = SweepFigure::new(&sweep).unwrap();
        for i in 0..sweep.len() {
            fig.add(&sweep.run_one(i, None).unwrap().unwrap());
        }
        let bytes = crate::plot::render(&fig, crate::plot::Format::Svg).unwrap();
        (fig, String::from_utf8(bytes).unwrap())
    }

    #[test]
    fn both_views_count_each_class_in_the_legend() {
        let vary = "[[sweep.vary]]\nkey = \"gains.k_o1\"\nvalues = [0.01, 0.1]\n";
        for (extra, what) in [("", "outcome of each start"), (vary, "metrics against")] {
            let (fig, text) = svg(extra);
            assert!(text.contains(what), "{what}");
            for (o, n) in Outcome::ALL.iter().zip(fig.counts) {
                let share = 100.0 * n as f64 / fig.completed() as f64;
                let label = format!("{}: {n} ({share:.1} %)", o.as_str());
                assert!(text.contains(&label), "{label}");
            }
        }
    }
}
