//! The simulation runner: every vehicle of a scenario in closed loop, sampled at the log rate,
//! with metrics taken at every step.

use std::sync::atomic::{AtomicBool, Ordering};

use gvf_core::{ObstacleEval, ObstacleState};
use rayon::prelude::*;
use serde::Serialize;

use crate::metrics::Metrics;
use crate::record::{Recorder, VehicleReport, VehicleRun};
use crate::scenario::Scenario;
use crate::team::{TeamReport, run_team};

/// The target frame at the sample times.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TargetSeries {
    /// Time, s.
    pub t: Vec<f64>,
    /// `η_T` x, m.
    pub x: Vec<f64>,
    /// `η_T` y, m.
    pub y: Vec<f64>,
    /// `ψ_T`, rad.
    pub heading: Vec<f64>,
}

/// The report of a whole run (the CLI's `--report` JSON).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Report {
    /// Scenario name.
    pub scenario: String,
    /// One per vehicle.
    pub vehicles: Vec<VehicleReport>,
    /// Validation warnings.
    pub warnings: Vec<String>,
    /// The team's part: the distances between the vehicles (when one has a `separation`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub team: Option<TeamReport>,
}

impl Report {
    /// Whether every vehicle met O1 and O2.
    pub fn all_objectives_met(&self) -> bool {
        self.vehicles
            .iter()
            .all(|v| v.objectives.o1 && v.objectives.o2)
    }
}

/// The result of [`run`].
#[derive(Clone, Debug, PartialEq)]
pub struct RunResult {
    /// Per vehicle, in scenario order.
    pub vehicles: Vec<VehicleRun>,
    /// The target frame at the sample times.
    pub target: TargetSeries,
    /// A coordinated team's spacing at the sample times (empty without `[coordination]`).
    pub team: Vec<crate::sample::TeamSample>,
    /// The report.
    pub report: Report,
}

/// What a run keeps, and when it stops early.
#[derive(Clone, Copy, Debug)]
pub struct RunOptions<'a> {
    /// Keep the signals at the log rate (`false`: the report only, O(1) memory per vehicle, as
    /// a sweep runs).
    pub signals: bool,
    /// Checked every few thousand steps: once set, the run stops and returns `None`.
    pub cancel: Option<&'a AtomicBool>,
}

impl Default for RunOptions<'_> {
    fn default() -> Self {
        Self {
            signals: true,
            cancel: None,
        }
    }
}

/// Steps between two looks at [`RunOptions::cancel`].
pub(crate) const CANCEL_EVERY: usize = 4096;

/// Runs every vehicle of `scenario` (in parallel on rayon's pool when there are several; the
/// result does not depend on it); a team, in which a vehicle sees the others, steps them
/// together ([`crate::team`]).
pub fn run(scenario: &Scenario) -> RunResult {
    run_with(scenario, RunOptions::default()).expect("no cancel flag, so never cancelled")
}

/// [`run`] with options; `None` when cancelled.
pub fn run_with(scenario: &Scenario, options: RunOptions<'_>) -> Option<RunResult> {
    if scenario.is_team() {
        return run_team(scenario, options);
    }
    let n = scenario.vehicles().len();
    let vehicles: Vec<(VehicleRun, VehicleReport)> = if n == 1 {
        vec![run_vehicle(scenario, 0, options)?]
    } else {
        (0..n)
            .into_par_iter()
            .map(|i| run_vehicle(scenario, i, options))
            .collect::<Option<Vec<_>>>()?
    };
    Some(RunResult::new(scenario, vehicles))
}

impl RunResult {
    /// The result of the vehicles' runs and reports `vehicles` of `scenario` (the target frame
    /// at the first one's sample times).
    pub fn new(scenario: &Scenario, vehicles: Vec<(VehicleRun, VehicleReport)>) -> Self {
        let mut target = TargetSeries::default();
        if let Some((v, _)) = vehicles.first() {
            for s in &v.samples {
                let f = scenario.target().state_at(s.t);
                target.t.push(s.t);
                target.x.push(f.position.x);
                target.y.push(f.position.y);
                target.heading.push(f.heading);
            }
        }
        let (vehicles, reports) = vehicles.into_iter().unzip();
        Self {
            vehicles,
            target,
            team: Vec::new(),
            report: Report {
                scenario: scenario.name().to_string(),
                vehicles: reports,
                warnings: scenario.warnings().to_vec(),
                team: None,
            },
        }
    }
}

fn run_vehicle(
    scenario: &Scenario,
    i: usize,
    options: RunOptions<'_>,
) -> Option<(VehicleRun, VehicleReport)> {
    let law = scenario.law(i);
    let mut vehicle = scenario.autopilot(i);
    let n_obs = scenario.obstacles().len();
    let mut latches = vec![ObstacleState::Free; n_obs];
    let mut out = vec![ObstacleEval::default(); n_obs];
    let mut rec = Recorder::new(scenario, i, options.signals);
    for k in 0..scenario.steps() {
        if k % CANCEL_EVERY == 0 && options.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return None;
        }
        if rec.stopped().is_some() {
            rec.hold();
            continue;
        }
        let t = rec.time();
        let step = vehicle.step(&law, t, scenario.dt(), &mut latches, &mut out, None);
        vehicle.record(&mut rec, t, &step.from, step.recorded.rate, step.wind);
        if !rec.step(
            scenario,
            &step.from.pose,
            &step.recorded,
            &out,
            &step.to.pose,
        ) {
            vehicle.set_state(step.from);
        }
    }
    let t_end = rec.time();
    let state = vehicle.state.pose;
    let ev = law.last(t_end, &state, &mut latches, &mut out);
    let wind = vehicle.true_wind();
    vehicle.record(&mut rec, t_end, &vehicle.state, vehicle.command(), wind);
    Some(rec.finish(scenario, &state, &ev, &out))
}

fn fmt_opt(x: Option<f64>, unit: &str) -> String {
    x.map_or_else(|| "never".to_string(), |v| format!("{v:.2}{unit}"))
}

impl Report {
    /// The report as people read it (the CLI prints this).
    pub fn to_text(&self) -> String {
        use std::fmt::Write as _;
        let mut s = String::new();
        let _ = writeln!(s, "scenario {}", self.scenario);
        for w in &self.warnings {
            let _ = writeln!(s, "warning: {w}");
        }
        for v in &self.vehicles {
            let _ = writeln!(s, "vehicle {}", v.name);
            write_path_lines(&mut s, v);
            write_obstacle_lines(&mut s, &v.metrics);
            write_effort_lines(&mut s, v);
        }
        if let Some(team) = &self.team {
            let _ = writeln!(
                s,
                "team: least distance {:.2} m, separations lost {}",
                team.min_distance_m, team.separations_lost
            );
            for p in &team.pairs {
                let _ = writeln!(
                    s,
                    "  {} - {}: least distance {:.2} m at {:.2} s{}",
                    p.vehicles[0],
                    p.vehicles[1],
                    p.min_distance_m,
                    p.min_distance_at_s,
                    p.repulsive_radius_m.map_or_else(String::new, |r| format!(
                        ", within {r:.2} m: {} entries",
                        p.repulsive_entries
                    ))
                );
            }
            if let Some(sp) = &team.spacing {
                let _ = writeln!(
                    s,
                    "  spacing: error {:.3} deg at the end, {:.3} deg at most over the last 10 %, {}",
                    sp.final_error_deg,
                    sp.tail_error_deg,
                    sp.converged_at_s.map_or_else(
                        || "not within 1 deg at the end".to_string(),
                        |t| format!("within 1 deg from {t:.2} s")
                    )
                );
            }
        }
        s
    }
}

/// The report's lines of how vehicle `v` met the path: its objectives, `|φ|`, and the law's
/// cross-track error when the report compares laws.
fn write_path_lines(s: &mut String, v: &VehicleReport) {
    use std::fmt::Write as _;
    let pf = |b: bool| if b { "PASS" } else { "FAIL" };
    let m = &v.metrics;
    if let Some(why) = &v.stopped {
        let _ = writeln!(s, "  stopped: {why}");
    }
    let _ = writeln!(
        s,
        "  O1 path (bounded, converged, ends outside reactive areas): {}",
        pf(v.objectives.o1)
    );
    let _ = writeln!(
        s,
        "  O2 avoidance (no repulsive entry, every reactive area left): {}",
        pf(v.objectives.o2)
    );
    let _ = writeln!(
        s,
        "  final |phi| {:.3e} (distance {:.3e} m), converged at {}, max |phi| after {}",
        m.final_abs_phi,
        m.final_distance_m,
        fmt_opt(m.convergence_time_s, " s"),
        m.max_abs_phi_after_convergence
            .map_or_else(|| "-".to_string(), |x| format!("{x:.3e}"))
    );
    let c = &v.comparison;
    if c.shown {
        let opt = |x: Option<f64>| x.map_or_else(|| "-".to_string(), |x| format!("{x:.3}"));
        let _ = writeln!(
            s,
            "  law {}{}, cross-track after convergence: RMS {} m, max {} m",
            c.law.as_str(),
            if c.avoids_obstacles || m.obstacles.is_empty() {
                ""
            } else {
                " (no avoidance: flies through obstacles, their entries counted)"
            },
            opt(c.cross_track_rms_m),
            opt(c.cross_track_max_m)
        );
    }
}

/// The report's lines of a vehicle's obstacles (metrics `m`): each one's clearance and
/// entries, a deadlock at the end, the `hybrid` mode's switches.
fn write_obstacle_lines(s: &mut String, m: &Metrics) {
    use std::fmt::Write as _;
    for o in &m.obstacles {
        let _ = writeln!(
            s,
            "  obstacle {}: min clearance {:.2} m, reactive entries {} exits {}, repulsive entries {}, {:.1} s inside, ends {}",
            o.name,
            o.min_clearance_m,
            o.reactive_entries,
            o.reactive_exits,
            o.repulsive_entries,
            o.time_in_reactive_s,
            o.final_region.as_str()
        );
    }
    if !m.ended_in_reactive.is_empty() {
        let _ = writeln!(
            s,
            "  still inside the reactive area of {} at the end (circling deadlock)",
            m.ended_in_reactive.join(", ")
        );
    }
    if !m.switch_times_s.is_empty() {
        let _ = writeln!(
            s,
            "  hybrid mode switches {} (first at {:.2} s)",
            m.switch_times_s.len(),
            m.switch_times_s[0]
        );
    }
}

/// The report's lines of what vehicle `v`'s model and law did: bank or rudder, turn rate,
/// effort, saturation.
fn write_effort_lines(s: &mut String, v: &VehicleReport) {
    use std::fmt::Write as _;
    let m = &v.metrics;
    if let Some(p) = &v.plant {
        let bank = p
            .max_abs_bank
            .map_or_else(String::new, |b| format!("max |bank| {b:.3} rad, "));
        let limit = if p.max_abs_bank.is_some() {
            "bank"
        } else {
            "rudder"
        };
        let _ = writeln!(
            s,
            "  {}: {bank}max |yaw rate| {:.3} rad/s, at the {limit} limit {:.1}%, max gust {:.2} m/s",
            p.model,
            p.max_abs_yaw_rate,
            100.0 * p.limited_fraction,
            p.max_gust
        );
    }
    let _ = writeln!(
        s,
        "  max |r| {:.3} rad/s, effort {:.3} rad^2/s, saturated {:.1}%, singular steps {}, infeasible steps {}",
        m.max_abs_turn_rate,
        m.control_effort,
        100.0 * m.saturated_fraction,
        m.singular_steps,
        m.infeasible_steps
    );
}
