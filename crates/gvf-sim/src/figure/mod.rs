//! The figure of a run as data, for any plotting front end (the CLI draws it with plotters):
//! each vehicle's track and signals, the path at a few instants (when the target frame moves),
//! each obstacle's circles, and the world box that holds them; and the figure of a sweep
//! ([`SweepFigure`]). Lengths in m, times in s.

mod geom;
mod sweep;

pub use geom::{
    Bounds, Point, circle_points, clip, finite_pt, finite_runs, sample_at, thin, thin_log,
};

pub use sweep::{METRICS, ParameterRun, Start, SweepFigure, SweepView, number};

use crate::contour::Polyline;
use crate::record::{VehicleReport, VehicleRun};
use crate::{RunResult, Scenario};
use gvf_core::Region;

/// The vehicle colours as RGB in `0..=1`, vehicle `i` taking entry `i` modulo the length: the
/// same in every front end (the CLI's plot, Python's `gvf.plot`, the MCAP log). No red or
/// orange: those are the obstacles'.
pub const VEHICLE_PALETTE: [[f32; 3]; 8] = [
    [0.1, 0.4, 0.9],
    [0.6, 0.2, 0.8],
    [0.0, 0.7, 0.7],
    [0.5, 0.5, 0.5],
    [0.55, 0.35, 0.3],
    [0.9, 0.45, 0.75],
    [0.75, 0.75, 0.15],
    [0.15, 0.6, 0.15],
];

/// The colour of vehicle `i` ([`VEHICLE_PALETTE`]).
pub fn vehicle_colour(i: usize) -> [f32; 3] {
    VEHICLE_PALETTE[i % VEHICLE_PALETTE.len()]
}

/// A time span `[t0, t1]` (s) spent inside some obstacle's area.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span {
    /// Entry time, s.
    pub t0: f64,
    /// Exit time (or the end), s.
    pub t1: f64,
    /// [`Region::Reactive`] (any area: reactive or repulsive) or [`Region::Repulsive`].
    pub region: Region,
}

/// One vehicle's part of the figure.
#[derive(Clone, Debug, PartialEq)]
pub struct VehicleTrack {
    /// The vehicle's name.
    pub name: String,
    /// Positions at the sample times, m.
    pub xy: Vec<Point>,
    /// Sample times, s.
    pub t: Vec<f64>,
    /// `φ` at the samples.
    pub phi: Vec<f64>,
    /// The distance estimate `|φ| / ‖∇φ‖` at the samples, m.
    pub distance: Vec<f64>,
    /// The report's convergence time, s.
    pub convergence_time: Option<f64>,
    /// Spans inside a reactive area (any obstacle's), then spans inside a repulsive one.
    pub inside: Vec<Span>,
    /// Where the `hybrid` mode switched: the sample nearest each of the report's switch times,
    /// m.
    pub switches: Vec<Point>,
    /// Objective O1 met.
    pub o1: bool,
    /// Objective O2 met.
    pub o2: bool,
    /// A fixed-wing's bank angle at the samples, `(t, φ)`: s, rad (empty for other models).
    pub bank: Vec<Point>,
    /// Its bank command `φ_c` at the samples, `(t, φ_c)`: s, rad.
    pub bank_command: Vec<Point>,
}

/// One obstacle's part of the figure.
#[derive(Clone, Debug, PartialEq)]
pub struct ObstacleCircles {
    /// The obstacle's name.
    pub name: String,
    /// Whether it moves.
    pub moving: bool,
    /// Its centres at the figure's instants (one when static), m.
    pub centres: Vec<Point>,
    /// `R1`, m.
    pub reactive: f64,
    /// `R2`, m.
    pub repulsive: f64,
}

/// Everything a figure of one run shows.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// The scenario's name.
    pub title: String,
    /// Its description and timing.
    pub subtitle: String,
    /// Instants at which the path (moving target) and moving obstacles are shown, s: four
    /// evenly spaced from 0 to the end when anything moves, else `[0]`.
    pub instants: Vec<f64>,
    /// Whether the target frame moves.
    pub target_moves: bool,
    /// The path in the world frame, one set of polylines per instant (one set when the target
    /// is static).
    pub paths: Vec<Vec<Polyline>>,
    /// The target frame's origin at each instant of [`Figure::paths`].
    pub target_marks: Vec<Point>,
    /// The target's track (empty when it is static).
    pub target_track: Vec<Point>,
    /// One per vehicle, in scenario order.
    pub vehicles: Vec<VehicleTrack>,
    /// One per obstacle, in scenario order.
    pub obstacles: Vec<ObstacleCircles>,
    /// The convergence tolerance on `|φ|`.
    pub tolerance: f64,
    /// The run's duration, s.
    pub duration: f64,
    /// The box of the trajectories, the obstacles' reactive circles, the target's track and the
    /// closed path curves (open ones, a line or a sinusoid, would span the whole view); the
    /// scenario's view box when there is nothing else.
    pub bounds: Bounds,
}

/// Spans of `t` where `inside(k)` holds, as `(t0, t1)`.
fn spans(t: &[f64], inside: impl Fn(usize) -> bool) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut start = None;
    for (k, &tk) in t.iter().enumerate() {
        match (inside(k), start) {
            (true, None) => start = Some(tk),
            (false, Some(s)) => {
                out.push((s, tk));
                start = None;
            }
            _ => {}
        }
    }
    if let (Some(s), Some(&e)) = (start, t.last()) {
        out.push((s, e));
    }
    out
}

/// Each obstacle of `scenario` at `instants` (at 0 only when it is static); moving only when
/// there are several instants.
fn obstacle_circles(scenario: &Scenario, instants: &[f64]) -> Vec<ObstacleCircles> {
    scenario
        .obstacles()
        .iter()
        .enumerate()
        .map(|(i, o)| {
            let moving = o.velocity().norm() > 0.0 && instants.len() > 1;
            let times: &[f64] = if moving { instants } else { &[0.0] };
            ObstacleCircles {
                name: scenario.obstacle_names()[i].clone(),
                moving,
                centres: times
                    .iter()
                    .map(|&t| {
                        let c = o.center_at(t);
                        (c.x, c.y)
                    })
                    .collect(),
                reactive: o.reactive_radius(),
                repulsive: o.repulsive_radius(),
            }
        })
        .collect()
}

/// Grows `b` by each obstacle's reactive circles and the closed curves of `path`.
fn extend_by(b: &mut Bounds, obstacles: &[ObstacleCircles], path: &[Polyline]) {
    for o in obstacles {
        for &(x, y) in &o.centres {
            b.extend([
                (x - o.reactive, y - o.reactive),
                (x + o.reactive, y + o.reactive),
            ]);
        }
    }
    for l in path.iter().filter(|l| l.closed) {
        b.extend(l.points.iter().map(|p| (p[0], p[1])));
    }
}

/// The scenario's description and timing.
fn subtitle(scenario: &Scenario) -> String {
    let description = scenario.description().trim();
    let timing = format!("{:.0} s, dt = {} s", scenario.duration(), scenario.dt());
    if description.is_empty() {
        timing
    } else {
        format!("{description}  ({timing})")
    }
}

impl VehicleTrack {
    /// The track of run `v` and its `report`.
    fn new(v: &VehicleRun, report: &VehicleReport) -> Self {
        let s = &v.samples;
        let t: Vec<f64> = s.iter().map(|p| p.t).collect();
        let xy: Vec<Point> = s.iter().map(|p| (p.x, p.y)).collect();
        let span = |region: Region| {
            spans(&t, |k| s[k].region() >= region)
                .into_iter()
                .map(move |(t0, t1)| Span { t0, t1, region })
        };
        let inside = span(Region::Reactive)
            .chain(span(Region::Repulsive))
            .collect();
        let switches = (report.metrics.switch_times_s.iter())
            .filter_map(|&ts| sample_at(&t, &xy, ts))
            .filter(|&p| finite_pt(p))
            .collect();
        let fixed_wing = (report.plant.as_ref()).is_some_and(|p| p.max_abs_bank.is_some());
        let series = |f: fn(&crate::sample::PlantSample) -> f64| -> Vec<Point> {
            if fixed_wing {
                v.plant.iter().map(|p| (p.t, f(p))).collect()
            } else {
                Vec::new()
            }
        };
        Self {
            bank: series(|p| p.bank),
            bank_command: series(|p| p.bank_command),
            name: v.name.clone(),
            phi: s.iter().map(|p| p.phi).collect(),
            distance: s.iter().map(|p| p.distance).collect(),
            convergence_time: report.metrics.convergence_time_s,
            inside,
            switches,
            o1: report.objectives.o1,
            o2: report.objectives.o2,
            xy,
            t,
        }
    }
}

impl Figure {
    /// The figure of `result`, a run of `scenario`.
    pub fn new(scenario: &Scenario, result: &RunResult) -> Self {
        let duration = result
            .target
            .t
            .last()
            .copied()
            .filter(|t| t.is_finite() && *t > 0.0)
            .unwrap_or(scenario.duration());
        let target = scenario.target();
        let target_moves = target.velocity.iter().any(|c| *c != 0.0) || target.turn_rate != 0.0;
        let any_obstacle_moves = scenario
            .obstacles()
            .iter()
            .any(|o| o.velocity().norm() > 0.0);
        let instants: Vec<f64> = if target_moves || any_obstacle_moves {
            (0..4).map(|k| duration * f64::from(k) / 3.0).collect()
        } else {
            vec![0.0]
        };

        let lines = crate::draw::path_polylines(scenario);
        let path_times: &[f64] = if target_moves { &instants } else { &[0.0] };
        let paths: Vec<Vec<Polyline>> = path_times
            .iter()
            .map(|&t| crate::draw::path_polylines_at(scenario, &lines, t))
            .collect();
        let target_marks = path_times
            .iter()
            .map(|&t| {
                let p = target.state_at(t).position;
                (p.x, p.y)
            })
            .collect();
        let target_track: Vec<Point> = if target_moves {
            result
                .target
                .x
                .iter()
                .zip(&result.target.y)
                .map(|(&x, &y)| (x, y))
                .filter(|&p| finite_pt(p))
                .collect()
        } else {
            Vec::new()
        };

        // The runs and their reports, in the same order.
        let vehicles: Vec<VehicleTrack> = (result.vehicles.iter())
            .zip(&result.report.vehicles)
            .map(|(v, report)| VehicleTrack::new(v, report))
            .collect();

        let obstacles = obstacle_circles(scenario, &instants);

        let mut bounds = Bounds::default();
        for v in &vehicles {
            bounds.extend(v.xy.iter().copied());
        }
        bounds.extend(target_track.iter().copied());
        for set in &paths {
            extend_by(&mut bounds, &obstacles, set);
        }
        if bounds.get().is_none() {
            let vb = scenario.view_bounds();
            bounds.extend([(vb[0], vb[2]), (vb[1], vb[3])]);
        }

        Self {
            title: scenario.name().to_string(),
            subtitle: subtitle(scenario),
            instants,
            target_moves,
            paths,
            target_marks,
            target_track,
            vehicles,
            obstacles,
            tolerance: scenario.convergence_tolerance(),
            duration,
            bounds,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spans_close_at_the_end() {
        let t = [0.0, 1.0, 2.0, 3.0, 4.0];
        let inside = [false, true, true, false, true];
        assert_eq!(spans(&t, |k| inside[k]), [(1.0, 3.0), (4.0, 4.0)]);
        assert!(spans(&t, |_| false).is_empty());
    }

    #[test]
    fn hybrid_switches_are_on_the_track() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios/hybrid-case1.toml");
        let s = Scenario::from_path(&path).unwrap();
        let r = crate::run(&s);
        let fig = Figure::new(&s, &r);
        let (v, times) = (
            &fig.vehicles[0],
            &r.report.vehicles[0].metrics.switch_times_s,
        );
        assert!(!times.is_empty(), "the shipped hybrid scenario switches");
        assert_eq!(v.switches.len(), times.len());
        for (p, &ts) in v.switches.iter().zip(times) {
            let k =
                v.xy.iter()
                    .position(|q| q == p)
                    .expect("a sample of the track");
            // The nearest sample: within half a log interval of the switch.
            let half = (v.t[1] - v.t[0]) / 2.0;
            assert!((v.t[k] - ts).abs() <= half + 1e-9, "{} vs {ts}", v.t[k]);
        }
        // Without the hybrid mode, nothing to mark.
        let ccw = Scenario::from_toml(
            &std::fs::read_to_string(&path)
                .unwrap()
                .replace("\"hybrid\"", "\"ccw\""),
        )
        .unwrap();
        let fig = Figure::new(&ccw, &crate::run(&ccw));
        assert!(fig.vehicles[0].switches.is_empty());
    }

    #[test]
    fn only_what_moves_is_shown_at_several_instants() {
        let figure = |name: &str| {
            let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
            let s = Scenario::from_path(&path.join(name)).unwrap();
            Figure::new(&s, &crate::run(&s))
        };
        let still = figure("paper-case1-static-sinusoid.toml");
        assert!(!still.target_moves);
        assert_eq!((still.paths.len(), still.instants.len()), (1, 1));
        assert!(still.obstacles.iter().all(|o| o.centres.len() == 1));
        let target = figure("paper-case2-moving-circle.toml");
        assert_eq!((target.paths.len(), target.instants.len()), (4, 4));
        assert!(target.obstacles.iter().all(|o| o.centres.len() == 1));
        let obstacle = figure("moving-obstacle-crossing.toml");
        assert_eq!((obstacle.paths.len(), obstacle.instants.len()), (1, 4));
        assert_eq!(obstacle.obstacles[0].centres.len(), 4);
    }
}
