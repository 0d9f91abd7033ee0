//! The figure of a sweep as data: for a sweep of starts only, an outcome map (each start with
//! its heading, coloured by its run's outcome, over the path and the obstacles); otherwise each
//! metric against the first varied key that is not the start's.

use super::{Bounds, ObstacleCircles, Point, extend_by, obstacle_circles};
use crate::ScenarioError;
use crate::contour::Polyline;
use crate::sweep::{Level, Outcome, Row, Sweep};

/// The metrics plotted against a parameter: the table's column name and a label with its unit.
pub const METRICS: [(&str, &str); 4] = [
    ("convergence_time_s", "convergence time (s)"),
    ("control_effort", "control effort ∫r² dt (rad²/s)"),
    ("min_clearance_m", "least clearance (m)"),
    ("max_abs_turn_rate", "max |r| (rad/s)"),
];

/// The value of a numeric level (`None` for a word or a boolean).
pub fn number(level: &Level) -> Option<f64> {
    match level {
        Level::Float(x) => Some(*x),
        Level::Int(i) => Some(*i as f64),
        _ => None,
    }
}

/// One run on the outcome map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Start {
    /// The start position, m.
    pub position: Point,
    /// The start heading, rad.
    pub heading: f64,
    /// The run's outcome.
    pub outcome: Outcome,
}

/// One run against the parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterRun {
    /// The parameter's value.
    pub value: Level,
    /// The run's outcome.
    pub outcome: Outcome,
    /// The [`METRICS`], in order (`None`: no convergence, or no obstacle for the clearance).
    pub metrics: [Option<f64>; 4],
}

/// What the figure shows.
#[derive(Clone, Debug, PartialEq)]
pub enum SweepView {
    /// Every varied key is the start's (`vehicles[0].position`, `.heading`).
    Map {
        /// One per run, in index order.
        starts: Vec<Start>,
        /// The path at `t = 0`, world frame.
        path: Vec<Polyline>,
        /// The obstacles at `t = 0`.
        obstacles: Vec<ObstacleCircles>,
        /// The box of the starts, the obstacles and the closed path curves.
        bounds: Bounds,
    },
    /// The metrics against `key`.
    Parameter {
        /// The varied key on the x axis.
        key: String,
        /// The other varied keys.
        others: Vec<String>,
        /// One per run, in index order.
        runs: Vec<ParameterRun>,
    },
}

/// A sweep's figure, filled run by run.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepFigure {
    /// The scenario's name.
    pub title: String,
    /// The runs of the sweep (the figure may hold fewer: an interrupted sweep).
    pub runs: u64,
    /// Runs added, per class in the order of [`Outcome::ALL`].
    pub counts: [u64; 5],
    /// The map or the parameter plot.
    pub view: SweepView,
    /// The columns of the start `x`, `y`, heading among the levels, and the base start.
    start_axes: [Option<usize>; 3],
    base: [f64; 3],
    /// The column of the parameter.
    axis: usize,
}

impl SweepFigure {
    /// An empty figure of `sweep` (its path and obstacles are those of run 0).
    pub fn new(sweep: &Sweep) -> Result<Self, ScenarioError> {
        let keys = sweep.keys();
        let start_keys = [
            "vehicles[0].position[0]",
            "vehicles[0].position[1]",
            "vehicles[0].heading",
        ];
        let start_axes = start_keys.map(|k| keys.iter().position(|&key| key == k));
        // A key given one value is not varied.
        let varied = |k: usize| sweep.values(k).is_none_or(|v| v.len() > 1);
        let axis = (0..keys.len()).find(|&k| !start_keys.contains(&keys[k]) && varied(k));
        let s = sweep.scenario(0)?;
        let v = &s.vehicles()[0].start;
        let view = match axis {
            None => {
                let lines = crate::draw::path_polylines(&s);
                let path = crate::draw::path_polylines_at(&s, &lines, 0.0);
                let obstacles = obstacle_circles(&s, &[0.0]);
                let mut bounds = Bounds::default();
                extend_by(&mut bounds, &obstacles, &path);
                SweepView::Map {
                    starts: Vec::new(),
                    path,
                    obstacles,
                    bounds,
                }
            }
            Some(a) => SweepView::Parameter {
                key: keys[a].to_string(),
                others: keys
                    .iter()
                    .enumerate()
                    .filter(|&(i, _)| i != a)
                    .map(|(_, k)| (*k).to_string())
                    .collect(),
                runs: Vec::new(),
            },
        };
        Ok(Self {
            title: sweep.name().to_string(),
            runs: sweep.len(),
            counts: [0; 5],
            view,
            start_axes,
            base: [v.position.x, v.position.y, v.heading],
            axis: axis.unwrap_or(0),
        })
    }

    /// Adds a run.
    pub fn add(&mut self, row: &Row) {
        // `Outcome::ALL` is in the order of declaration.
        self.counts[row.outcome as usize] += 1;
        match &mut self.view {
            SweepView::Map { starts, bounds, .. } => {
                let [x, y, heading] = std::array::from_fn(|i| {
                    let level = self.start_axes[i].map(|a| &row.levels[a]);
                    level.and_then(number).unwrap_or(self.base[i])
                });
                bounds.extend([(x, y)]);
                starts.push(Start {
                    position: (x, y),
                    heading,
                    outcome: row.outcome,
                });
            }
            SweepView::Parameter { runs, .. } => {
                let m = &row.report.metrics;
                let clearance = m
                    .obstacles
                    .iter()
                    .map(|o| o.min_clearance_m)
                    .reduce(f64::min);
                runs.push(ParameterRun {
                    value: row.levels[self.axis].clone(),
                    outcome: row.outcome,
                    metrics: [
                        m.convergence_time_s,
                        Some(m.control_effort),
                        clearance,
                        Some(m.max_abs_turn_rate),
                    ],
                });
            }
        }
    }

    /// Runs added.
    pub fn completed(&self) -> u64 {
        self.counts.iter().sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A line path with one obstacle, 20 s, so a few runs take a moment.
    const BASE: &str = r#"
name = "figure-sweep"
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
"#;

    fn figure(sweep: &str) -> SweepFigure {
        let sweep = Sweep::from_toml(&format!("{BASE}{sweep}")).unwrap();
        let mut fig = SweepFigure::new(&sweep).unwrap();
        for i in 0..sweep.len() {
            fig.add(&sweep.run_one(i, None).unwrap().unwrap());
        }
        fig
    }

    #[test]
    fn a_start_sweep_is_a_map_of_its_starts() {
        let fig = figure("[sweep]\n[sweep.start]\ny = [-8.0, 8.0, 3]\nheading = [0.5]\n");
        assert_eq!((fig.runs, fig.completed()), (3, 3));
        let SweepView::Map {
            starts,
            obstacles,
            bounds,
            ..
        } = &fig.view
        else {
            panic!("a map: {:?}", fig.view);
        };
        // x was not varied: the base start's; y and the heading as the runs had them.
        let got: Vec<_> = starts.iter().map(|s| (s.position, s.heading)).collect();
        assert_eq!(
            got,
            [((0.0, -8.0), 0.5), ((0.0, 0.0), 0.5), ((0.0, 8.0), 0.5)]
        );
        assert_eq!(obstacles.len(), 1);
        // The box holds the starts and the reactive circle.
        let [x0, x1, y0, y1] = bounds.get().unwrap();
        assert!(x0 <= 0.0 && x1 >= 14.0 && y0 <= -8.0 && y1 >= 8.0);
        let converged = starts.iter().filter(|s| s.outcome == Outcome::Converged);
        assert_eq!(
            fig.counts[Outcome::Converged as usize],
            converged.count() as u64
        );
    }

    #[test]
    fn a_parameter_sweep_has_each_runs_metrics() {
        let fig = figure(
            "[sweep]\n[sweep.start]\ny = [-8.0, 8.0, 2]\n[[sweep.vary]]\nkey = \"gains.k_o1\"\nvalues = [0.01, 0.1]\n",
        );
        let SweepView::Parameter { key, others, runs } = &fig.view else {
            panic!("a parameter plot: {:?}", fig.view);
        };
        assert_eq!(key, "gains.k_o1");
        assert_eq!(others, &["vehicles[0].position[1]"]);
        let values: Vec<_> = runs.iter().map(|r| r.value.clone()).collect();
        assert_eq!(
            values,
            [0.01, 0.1, 0.01, 0.1].map(Level::Float).to_vec(),
            "the grid's last key varies fastest"
        );
        for r in runs {
            // Effort and max |r| are always there; the clearance with one obstacle too.
            assert!(r.metrics[1].is_some() && r.metrics[2].is_some() && r.metrics[3].is_some());
            if r.outcome == Outcome::Converged {
                assert!(
                    r.metrics[0].is_some(),
                    "a converged run has a convergence time"
                );
            }
        }
    }
}
