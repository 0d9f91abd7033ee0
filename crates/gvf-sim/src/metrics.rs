//! Metrics of a run and the paper's objectives O1 and O2 as pass/fail (definitions in
//! `scenarios/README.md`, "Report").

use gvf_core::{Evaluation, Obstacle, ObstacleEval, Region};
use serde::Serialize;

use crate::scenario::Scenario;

/// The verdicts on the paper's objectives.
#[derive(Clone, Debug, Default, Serialize, PartialEq, Eq)]
pub struct Objectives {
    /// O1: `|φ|` stays finite, the vehicle converges to the path (distance `|φ|/‖∇φ‖` within the
    /// tolerance from some time to the end) and ends outside every reactive area.
    #[serde(rename = "O1")]
    pub o1: bool,
    /// O2: no entry into a repulsive area (a start inside one must be left for good), and every
    /// reactive area entered (or started in) has been left by the end.
    #[serde(rename = "O2")]
    pub o2: bool,
}

/// Per-obstacle metrics.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct ObstacleMetrics {
    /// The obstacle's name.
    pub name: String,
    /// Least `‖η − c_i‖ − R2` over the run, m (negative: inside the repulsive circle).
    pub min_clearance_m: f64,
    /// Safe → reactive-or-repulsive transitions.
    pub reactive_entries: u32,
    /// Reactive-or-repulsive → safe transitions.
    pub reactive_exits: u32,
    /// Transitions into the repulsive area.
    pub repulsive_entries: u32,
    /// Region at the end: `"safe"`, `"reactive"` or `"repulsive"`.
    #[serde(serialize_with = "crate::sample::region_name")]
    pub final_region: Region,
    /// Time spent inside the reactive circle, s.
    pub time_in_reactive_s: f64,
}

/// The metrics of one vehicle's run. Field names are the report's JSON keys.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct Metrics {
    /// `|φ|` at the end.
    pub final_abs_phi: f64,
    /// The distance estimate `|φ| / ‖∇φ‖` at the end, m.
    pub final_distance_m: f64,
    /// Largest `|φ|` from the convergence time on; `null` if never converged.
    pub max_abs_phi_after_convergence: Option<f64>,
    /// First time from which the distance estimate stays within the tolerance to the end, s;
    /// `null` if never.
    pub convergence_time_s: Option<f64>,
    /// Per obstacle, least distance to the centre minus the repulsive radius, m.
    pub min_clearance_m: Vec<f64>,
    /// Total reactive-area entries over all obstacles.
    pub reactive_entries: u32,
    /// Total reactive-area exits.
    pub reactive_exits: u32,
    /// Total repulsive-area entries.
    pub repulsive_entries: u32,
    /// Started inside some repulsive area.
    pub started_in_repulsive: bool,
    /// Obstacles whose reactive area the vehicle is still inside at the end (a deadlock when
    /// it circles there).
    pub ended_in_reactive: Vec<String>,
    /// Largest `|r|` commanded, rad/s.
    pub max_abs_turn_rate: f64,
    /// `∫ r² dt`, rad²/s.
    pub control_effort: f64,
    /// Fraction of steps whose rate was limited by `max_turn_rate`.
    pub saturated_fraction: f64,
    /// Steps flagged singular.
    pub singular_steps: u64,
    /// Steps flagged infeasible.
    pub infeasible_steps: u64,
    /// Per-obstacle details.
    pub obstacles: Vec<ObstacleMetrics>,
    /// Times of the `hybrid` mode switches, s (absent when there were none).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub switch_times_s: Vec<f64>,
}

/// Accumulates metrics step by step.
#[derive(Clone, Debug, Default)]
pub(crate) struct MetricsAcc {
    tol: f64,
    dt: f64,
    steps: u64,
    finite: bool,
    /// The run since the last step too far from the path: its first time and largest `|φ|`
    /// (`None` while the latest step is too far). At the end this is `t_c` and the maximum after
    /// it, with no history kept.
    within: Option<(f64, f64)>,
    /// Over the same stretch: `Σ e²`, the number of records and `max |e|` of the cross-track
    /// error `e` (m).
    cross_track: Option<(f64, u64, f64)>,
    saturated: u64,
    obstacles: Vec<ObsAcc>,
    /// The metrics kept up to date step by step (the others are made at the end).
    m: Metrics,
}

#[derive(Clone, Debug)]
struct ObsAcc {
    obstacle: Obstacle<f64>,
    /// The region at the latest step (`None` before the first).
    region: Option<Region>,
    m: ObstacleMetrics,
}

impl MetricsAcc {
    /// Metrics of a run of `scenario`.
    pub(crate) fn new(scenario: &Scenario) -> Self {
        let obstacles = scenario.obstacles().iter().zip(scenario.obstacle_names());
        Self {
            tol: scenario.convergence_tolerance(),
            dt: scenario.dt(),
            finite: true,
            obstacles: obstacles
                .map(|(&obstacle, name)| ObsAcc {
                    obstacle,
                    region: None,
                    m: ObstacleMetrics {
                        name: name.clone(),
                        min_clearance_m: f64::INFINITY,
                        ..ObstacleMetrics::default()
                    },
                })
                .collect(),
            m: Metrics {
                final_abs_phi: f64::NAN,
                final_distance_m: f64::NAN,
                ..Metrics::default()
            },
            ..Self::default()
        }
    }

    /// Records the evaluation at the start of a step (`stepped`) or the final state.
    pub(crate) fn record(
        &mut self,
        t: f64,
        ev: &Evaluation<f64>,
        obs: &[ObstacleEval<f64>],
        stepped: bool,
        cross_track: f64,
    ) {
        let d = ev.distance();
        self.finite &= ev.phi.is_finite() && ev.rate.is_finite();
        let abs_phi = ev.phi.abs();
        self.within = if d.is_nan() || d > self.tol {
            None
        } else {
            Some(
                self.within
                    .map_or((t, abs_phi), |(tc, m)| (tc, m.max(abs_phi))),
            )
        };
        self.cross_track = self.within.map(|_| {
            let (sum, n, max) = self.cross_track.unwrap_or((0.0, 0, 0.0));
            (
                sum + cross_track * cross_track,
                n + 1,
                max.max(cross_track.abs()),
            )
        });
        let m = &mut self.m;
        (m.final_abs_phi, m.final_distance_m) = (abs_phi, d);
        if stepped {
            self.steps += 1;
            m.max_abs_turn_rate = m.max_abs_turn_rate.max(ev.rate.abs());
            m.control_effort += ev.rate * ev.rate * self.dt;
            self.saturated += u64::from(ev.flags.saturated);
            m.singular_steps += u64::from(ev.flags.singular);
            m.infeasible_steps += u64::from(ev.flags.infeasible);
        }
        if ev.flags.switched {
            m.switch_times_s.push(t);
        }
        for (acc, o) in self.obstacles.iter_mut().zip(obs) {
            let a = &mut acc.m;
            a.min_clearance_m = a.min_clearance_m.min(acc.obstacle.clearance(o.phi_o));
            match acc.region {
                None => m.started_in_repulsive |= o.region == Region::Repulsive,
                Some(prev) => {
                    if prev == Region::Safe && o.region != Region::Safe {
                        a.reactive_entries += 1;
                    }
                    if prev != Region::Safe && o.region == Region::Safe {
                        a.reactive_exits += 1;
                    }
                    if prev != Region::Repulsive && o.region == Region::Repulsive {
                        a.repulsive_entries += 1;
                    }
                }
            }
            if stepped && o.region != Region::Safe {
                a.time_in_reactive_s += self.dt;
            }
            acc.region = Some(o.region);
        }
    }

    /// The cross-track error's RMS and maximum |e| from the convergence time on, m; `None`
    /// if never converged.
    pub(crate) fn cross_track(&self) -> Option<(f64, f64)> {
        self.cross_track
            .map(|(sum, n, max)| ((sum / n as f64).sqrt(), max))
    }

    pub(crate) fn finish(self) -> (Objectives, Metrics) {
        let obstacles: Vec<ObstacleMetrics> = (self.obstacles.into_iter())
            .map(|a| ObstacleMetrics {
                final_region: a.region.unwrap_or_default(),
                ..a.m
            })
            .collect();
        let ended_in: Vec<String> = obstacles
            .iter()
            .filter(|o| o.final_region != Region::Safe)
            .map(|o| o.name.clone())
            .collect();
        let repulsive_entries: u32 = obstacles.iter().map(|o| o.repulsive_entries).sum();
        let ended_repulsive = obstacles
            .iter()
            .any(|o| o.final_region == Region::Repulsive);
        let convergence_time = self.within.map(|(tc, _)| tc);
        let o1 = self.finite && convergence_time.is_some() && ended_in.is_empty();
        let o2 = repulsive_entries == 0 && !ended_repulsive && ended_in.is_empty();
        let metrics = Metrics {
            max_abs_phi_after_convergence: self.within.map(|(_, m)| m),
            convergence_time_s: convergence_time,
            min_clearance_m: obstacles.iter().map(|o| o.min_clearance_m).collect(),
            reactive_entries: obstacles.iter().map(|o| o.reactive_entries).sum(),
            reactive_exits: obstacles.iter().map(|o| o.reactive_exits).sum(),
            repulsive_entries,
            ended_in_reactive: ended_in,
            saturated_fraction: if self.steps > 0 {
                self.saturated as f64 / self.steps as f64
            } else {
                0.0
            },
            obstacles,
            ..self.m
        };
        (Objectives { o1, o2 }, metrics)
    }
}

/// How a run compares with other laws' (in the report when the scenario has `[guidance]`).
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct Comparison {
    /// Whether the report shows it (the scenario has `[guidance]`).
    #[serde(skip)]
    pub shown: bool,
    /// The law flown.
    pub law: crate::law::LawName,
    /// Whether the law avoids obstacles (a law that does not flies through them; their
    /// entries are still counted).
    pub avoids_obstacles: bool,
    /// RMS of the cross-track error (the distance to the path, exact on a line and a circle)
    /// from the convergence time on, m; `null` if never converged.
    pub cross_track_rms_m: Option<f64>,
    /// Largest |cross-track error| from the convergence time on, m; `null` if never converged.
    pub cross_track_max_m: Option<f64>,
}

impl Comparison {
    /// Whether the report leaves it out.
    pub fn hidden(&self) -> bool {
        !self.shown
    }
}
