//! The plot of a sweep: the outcome map of a start sweep, or each metric against the varied
//! parameter, from [`gvf_sim::figure::SweepFigure`].

use gvf_sim::figure::{METRICS, ParameterRun, Point, Start, SweepFigure, SweepView, number};
use gvf_sim::sweep::{Level, Outcome};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::legend::{Key, LegendEntry, draw_legend, entry};
use super::world::{draw_obstacles, draw_path, obstacle_legend, world_box, world_chart};
use super::{
    Drawing, Drawn, FONT, INK, PATH_INK, REACTIVE, REPULSIVE, TITLE_H, WIDTH, X_LABEL_AREA, chart,
    grid, raster, tick,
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

/// Renders the figure of a sweep into the bytes of a file of `format`.
pub(crate) fn render(fig: &SweepFigure, format: raster::Format) -> Result<Vec<u8>, String> {
    raster::render(&SweepPlot::new(fig), format)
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
        let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        });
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
                let i = x.round();
                if (x - i).abs() > 1e-6 || i < 0.0 {
                    return String::new();
                }
                c.get(i as usize).map_or_else(String::new, |l| match l {
                    Level::Str(s) => s.clone(),
                    _ => l.to_string(),
                })
            }
            Self::Numeric(..) => tick(x),
        }
    }
}

/// A sweep's figure laid out.
struct SweepPlot<'a> {
    fig: &'a SweepFigure,
    /// The map's world box and panel height, when it is a map.
    map: Option<(Point, Point, u32)>,
}

impl<'a> SweepPlot<'a> {
    fn new(fig: &'a SweepFigure) -> Self {
        let map = match &fig.view {
            SweepView::Map { bounds, .. } => Some(world_box(bounds)),
            SweepView::Parameter { .. } => None,
        };
        Self { fig, map }
    }

    /// Each class with its count and share.
    fn class_legend(&self, key: impl Fn(RGBColor, Outcome) -> Key) -> Vec<LegendEntry> {
        let done = self.fig.completed().max(1) as f64;
        let mut out = vec![entry("outcome: runs (share)", Key::Gap)];
        for (o, &n) in Outcome::ALL.iter().zip(&self.fig.counts) {
            let label = format!("{}: {n} ({:.1} %)", o.as_str(), 100.0 * n as f64 / done);
            out.push(entry(label, key(outcome_colour(*o), *o)));
        }
        out
    }

    fn draw_map<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, k: u32) -> Drawn<DB> {
        let SweepView::Map {
            starts,
            path,
            obstacles,
            ..
        } = &self.fig.view
        else {
            return Ok(());
        };
        let (xr, yr, _) = self.map.expect("a map");
        let mut chart = world_chart(area, xr, yr, k)?;
        draw_obstacles(&mut chart, obstacles, k)?;
        draw_path(&mut chart, path, 1.0, k)?;
        let len = ARROW * f64::from(k);
        for class in DRAW_ORDER {
            let colour = outcome_colour(class);
            let arrow = |s: &Start| {
                let (c, si) = (s.heading.cos(), s.heading.sin());
                // Pixel offsets: y grows downward.
                let at = |l: f64, a: f64| {
                    let (ca, sa) = (a.cos(), a.sin());
                    let (dx, dy) = (l * (c * ca - si * sa), l * (si * ca + c * sa));
                    (dx.round() as i32, -dy.round() as i32)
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

    fn map_legend(&self) -> Vec<LegendEntry> {
        let mut out = self.class_legend(|c, _| Key::Dot(c));
        out.push(entry("a dot at each start, its arrow", Key::Gap));
        out.push(entry("along the start heading", Key::Gap));
        out.push(entry("path at t = 0 s", Key::Line(PATH_INK.into(), 2)));
        if let SweepView::Map { obstacles, .. } = &self.fig.view
            && !obstacles.is_empty()
        {
            out.push(entry("", Key::Gap));
            obstacle_legend(&mut out);
        }
        out
    }

    /// Metric `m` of the runs against the parameter: each run a dot (converged) or a cross
    /// (any other class), in its class's colour, and the median of each category.
    fn draw_metric<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        x: &XAxis,
        m: usize,
        last: bool,
        k: u32,
    ) -> Drawn<DB> {
        let SweepView::Parameter { key, runs, .. } = &self.fig.view else {
            return Ok(());
        };
        let pts: Vec<(f64, Option<f64>, Outcome)> = runs
            .iter()
            .filter_map(|r| {
                let v = r.metrics[m].filter(|v| v.is_finite());
                Some((x.at(&r.value)?, v, r.outcome))
            })
            .collect();
        let (lo, hi) = pts
            .iter()
            .filter_map(|p| p.1)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
        let (lo, hi) = if lo.is_finite() { (lo, hi) } else { (0.0, 1.0) };
        let pad = ((hi - lo) * 0.06).max(hi.abs().max(1.0) * 1e-3);
        // Runs without the value (never converged) sit on a line above the others.
        let never = hi + 3.0 * pad;
        let y_hi = if pts.iter().any(|p| p.1.is_none()) {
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
            mesh.x_desc(key.as_str());
        }
        mesh.draw()?;
        // Within a category the runs are spread over its width (by index, the same every
        // time) so that equal values do not hide each other.
        let spread = match x {
            XAxis::Categories(_) => 0.6,
            XAxis::Numeric(..) => 0.0,
        };
        let at = |i: usize, px: f64| px + spread * ((i as f64 * 0.618_034).fract() - 0.5);
        for class in DRAW_ORDER {
            let colour = outcome_colour(class);
            let mine = pts.iter().enumerate().filter(|(_, p)| p.2 == class);
            if class == Outcome::Converged {
                chart.draw_series(mine.filter_map(|(i, &(px, v, _))| {
                    Some(Circle::new(
                        (at(i, px), v?),
                        3 * k,
                        colour.mix(0.6).filled(),
                    ))
                }))?;
            } else {
                chart.draw_series(mine.map(|(i, &(px, v, _))| {
                    let y = v.unwrap_or(never);
                    Cross::new((at(i, px), y), 4 * k, colour.stroke_width(k))
                }))?;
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
        if pts.iter().any(|p| p.1.is_none()) {
            chart.draw_series([EmptyElement::at((x0, never))
                + Text::new(
                    "never",
                    (4 * k as i32, -16 * k as i32),
                    TextStyle::from((FONT, 13 * k).into_font()).color(&INK),
                )])?;
        }
        Ok(())
    }

    fn parameter_legend(&self) -> Vec<LegendEntry> {
        let mut out = self.class_legend(|c, o| {
            if o == Outcome::Converged {
                Key::Dot(c)
            } else {
                Key::Cross(c)
            }
        });
        out.push(entry("", Key::Gap));
        out.push(entry("median of each value", Key::Line(INK.into(), 2)));
        out
    }
}

impl Drawing for SweepPlot<'_> {
    fn size(&self) -> (u32, u32) {
        let body = match self.map {
            Some((_, _, panel_h)) => panel_h,
            None => METRICS.len() as u32 * PANEL_H + X_LABEL_AREA,
        };
        (WIDTH, TITLE_H + body)
    }

    /// The title: the scenario's name and what is shown; the runs drawn and the other keys.
    fn title(&self) -> (Vec<(String, RGBColor)>, String) {
        let f = &self.fig;
        let (what, others) = match &f.view {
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
        let pieces = vec![(f.title.clone(), INK), (format!("   —   {what}"), INK)];
        let done = f.completed();
        let sub = format!("{done} of {} runs{others}", f.runs);
        (pieces, sub)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        charts: &DrawingArea<DB, Shift>,
        legend: &DrawingArea<DB, Shift>,
        k: u32,
    ) -> Drawn<DB> {
        let SweepView::Parameter { runs, .. } = &self.fig.view else {
            self.draw_map(charts, k)?;
            return draw_legend(legend, &self.map_legend(), k);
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
            self.draw_metric(&panel, &x, m, last, k)?;
            rest = below;
        }
        draw_legend(legend, &self.parameter_legend(), k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use gvf_sim::Sweep;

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

    const BASE: &str = r#"
name = "sweep-plot"
[simulation]
duration = 20.0
dt = 0.05
[path]
kind = "line"
point = [0.0, 0.0]
angle = 0.0
[[vehicles]]
name = "v"
position = [0.0, 10.0]
heading = 0.0
speed = 1.0
[[obstacles]]
center = [10.0, 0.0]
reactive_radius = 4.0
repulsive_radius = 1.5
[sweep]
[sweep.start]
y = [-8.0, 8.0, 3]
"#;

    fn svg(extra: &str) -> (SweepFigure, String) {
        let sweep = Sweep::from_toml(&format!("{BASE}{extra}")).unwrap();
        let mut fig = SweepFigure::new(&sweep).unwrap();
        for i in 0..sweep.len() {
            fig.add(&sweep.run_one(i, None).unwrap().unwrap());
        }
        let bytes = render(&fig, raster::Format::Svg).unwrap();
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
