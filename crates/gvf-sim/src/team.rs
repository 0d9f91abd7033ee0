//! A team: the vehicles of a scenario in which one sees the others (`vehicles[i].separation`),
//! stepped together. At step `k` (time `t = k dt`) every vehicle first is seen where it is at
//! `t`; then each steps from `t` to `t + dt`, a vehicle with a separation avoiding every other
//! as a circular obstacle at the position and ground velocity seen at its own loop's last tick
//! (every step without `guidance_rate`), moving on at that velocity (`docs/cooperative.md`);
//! the others follow the scenario's obstacles in its law, in name order. No vehicle ever sees
//! another's state after `t`, so the result does not depend on the order of the vehicles.

use std::sync::atomic::Ordering;

use gvf_core::coordination::phase_error;
use gvf_core::math::heading_vector;
use gvf_core::{Obstacle, ObstacleEval, ObstacleState, Resized, Vec2};
use serde::Serialize;

use crate::autopilot::Autopilot;
use crate::law::VehicleLaw;
use crate::record::Recorder;
use crate::run::{CANCEL_EVERY, RunOptions, RunResult};
use crate::sample::{MemberSample, TeamSample};
use crate::scenario::{Coordination, Scenario, Vehicle};

/// The spacing error below which a coordinated team counts as spaced, rad (1°).
pub const SPACED: f64 = std::f64::consts::PI / 180.0;

/// One pair of vehicles over a team run.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct PairReport {
    /// The two vehicles' names, in scenario order.
    pub vehicles: [String; 2],
    /// The least distance between them over the run (at the steps' starts and the end), m.
    pub min_distance_m: f64,
    /// When it was reached, s.
    pub min_distance_at_s: f64,
    /// The distance they must keep: the larger `separation.repulsive_radius` of the two (none
    /// when neither has a separation), m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub repulsive_radius_m: Option<f64>,
    /// Entries into that distance (one if they start within it): separations lost.
    pub repulsive_entries: usize,
}

/// The team's part of a run's report (scenarios in which a vehicle has a `separation`).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct TeamReport {
    /// Every pair of vehicles, `(0, 1), (0, 2), …, (1, 2), …`.
    pub pairs: Vec<PairReport>,
    /// The least distance between any two vehicles, m.
    pub min_distance_m: f64,
    /// Entries into a pair's repulsive radius, all pairs together.
    pub separations_lost: usize,
    /// How well the vehicles kept their places (with `[coordination]`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spacing: Option<SpacingReport>,
}

/// A coordinated team's spacing over a run. The spacing error at an instant is the largest
/// `|e_ij| = |wrap(σ_i − σ_j + ψ_j − ψ_i)|` over every pair of vehicles (not only the
/// neighbours), the phases `σ` of their true positions on the path.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct SpacingReport {
    /// The spacing error at the end, degrees.
    pub final_error_deg: f64,
    /// The largest spacing error over the last 10 % of the run, degrees.
    pub tail_error_deg: f64,
    /// The first time from which the spacing error stays below 1° to the end (none if it does
    /// not end below), s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub converged_at_s: Option<f64>,
}

/// The running record of the spacing error.
struct Spacing {
    /// Time of the last error at or above 1°, s (none yet: below since the start).
    last_apart: Option<f64>,
    last: f64,
    tail: f64,
    tail_from: f64,
}

impl Spacing {
    /// Before the first step of a run of `scenario`.
    fn new(scenario: &Scenario) -> Self {
        Self {
            last_apart: None,
            last: f64::INFINITY,
            tail: 0.0,
            tail_from: 0.9 * scenario.steps() as f64 * scenario.dt(),
        }
    }
    fn see(&mut self, t: f64, error: f64) {
        if error >= SPACED || !error.is_finite() {
            self.last_apart = Some(t);
        }
        if t >= self.tail_from {
            self.tail = self.tail.max(error);
        }
        self.last = error;
    }
    fn report(&self, dt: f64) -> SpacingReport {
        SpacingReport {
            final_error_deg: self.last.to_degrees(),
            tail_error_deg: self.tail.to_degrees(),
            converged_at_s: (self.last < SPACED).then(|| self.last_apart.map_or(0.0, |t| t + dt)),
        }
    }
}

/// Vehicle `i`'s place error: the largest `|e_ij|` over every other vehicle `j`, rad.
fn place_error(c: &Coordination, phases: &[f64], i: usize) -> f64 {
    (0..phases.len())
        .filter(|&j| j != i)
        .map(|j| phase_error(phases[i], phases[j], c.lead(i, j)).abs())
        .fold(0.0, f64::max)
}

/// The spacing error of `phases` (rad, every vehicle's): the largest `|e_ij|` over all pairs
/// (`|e_ji| = |e_ij|` but where the wrap lands on `−π`, which both count as half a turn).
fn spacing_error(c: &Coordination, phases: &[f64]) -> f64 {
    let n = phases.len();
    (0..n)
        .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
        .map(|(i, j)| phase_error(phases[i], phases[j], c.lead(i, j)).abs())
        .fold(0.0, f64::max)
}

/// The team's sample at time `t`: the phases, place errors and corrections in force.
fn team_sample(
    c: &Coordination,
    vehicles: &[Vehicle],
    t: f64,
    phases: &[f64],
    corrections: &[f64],
) -> TeamSample {
    let members: Vec<MemberSample> = (vehicles.iter().enumerate())
        .map(|(i, v)| MemberSample {
            name: v.name.clone(),
            phase: phases[i],
            place_error_deg: place_error(c, phases, i).to_degrees(),
            correction: corrections[i],
        })
        .collect();
    TeamSample {
        t,
        spacing_error_deg: members
            .iter()
            .map(|m| m.place_error_deg)
            .fold(0.0, f64::max),
        members,
    }
}

/// A pair's running record.
struct Pair {
    a: usize,
    b: usize,
    radius: Option<f64>,
    min: f64,
    at: f64,
    inside: bool,
    entries: usize,
}

impl Pair {
    fn see(&mut self, t: f64, d: f64) {
        if d < self.min {
            self.min = d;
            self.at = t;
        }
        let inside = self.radius.is_some_and(|r| d < r);
        self.entries += usize::from(inside && !self.inside);
        self.inside = inside;
    }
}

/// Where a vehicle is and how fast it moves over the ground (`u m(ψ) + w`, the true wind with
/// its gust), m and m/s.
fn seen(pilot: &Autopilot, speed: f64) -> (Vec2<f64>, Vec2<f64>) {
    let pose = pilot.state.pose;
    (
        pose.position,
        heading_vector(pose.heading) * speed + pilot.true_wind(),
    )
}

/// One vehicle of the team in the loop.
struct Member<'a> {
    law: VehicleLaw<'a>,
    /// The law with the other vehicles as last seen (the law itself without a separation).
    seeing: VehicleLaw<'a>,
    pilot: Autopilot,
    latches: Vec<ObstacleState>,
    out: Vec<ObstacleEval<f64>>,
    rec: Recorder,
    /// Steps between two looks at the others.
    every: usize,
}

impl Member<'_> {
    /// Steps from `t` with the law as last built, and records the step (`n_obs`: the
    /// scenario's obstacles, which the recording reports).
    fn step(&mut self, scenario: &Scenario, t: f64, n_obs: usize) {
        let step = self.pilot.step(
            &self.seeing,
            t,
            scenario.dt(),
            &mut self.latches,
            &mut self.out,
            None,
        );
        self.pilot
            .record(&mut self.rec, t, &step.from, step.recorded.rate, step.wind);
        if !self.rec.step(
            scenario,
            &step.from.pose,
            &step.recorded,
            &self.out[..n_obs],
            &step.to.pose,
        ) {
            self.pilot.set_state(step.from);
        }
    }

    /// The vehicle's run and report, ended at `t_end`.
    fn finish(
        mut self,
        scenario: &Scenario,
        t_end: f64,
        n_obs: usize,
    ) -> (crate::record::VehicleRun, crate::record::VehicleReport) {
        let state = self.pilot.state.pose;
        let ev = self
            .seeing
            .last(t_end, &state, &mut self.latches, &mut self.out);
        let wind = self.pilot.true_wind();
        let (pilot, rec) = (&self.pilot, &mut self.rec);
        pilot.record(rec, t_end, &pilot.state, pilot.command(), wind);
        self.rec.finish(scenario, &state, &ev, &self.out[..n_obs])
    }
}

/// Runs the team of `scenario` (every vehicle sequentially, stepped together).
pub(crate) fn run_team(scenario: &Scenario, options: RunOptions<'_>) -> Option<RunResult> {
    let vehicles = scenario.vehicles();
    let n = vehicles.len();
    let n_obs = scenario.obstacles().len();
    let mut members = members(scenario, options.signals);
    let mut pairs = pairs(vehicles);
    // Every vehicle sees the others in name order: its law's sums over its obstacles then do not
    // depend on the order of the scenario's vehicles, nor does its run.
    let mut by_name: Vec<usize> = (0..n).collect();
    by_name.sort_by(|&a, &b| vehicles[a].name.cmp(&vehicles[b].name));
    let mut states = vec![(Vec2::zeros(), Vec2::zeros()); n];
    let mut phases = vec![0.0; n];
    let coordination = scenario.coordination();
    let mut spacing = Spacing::new(scenario);
    let mut neighbours: Vec<Obstacle<f64>> = Vec::with_capacity(n);
    let mut corrections = vec![0.0; n];
    let mut samples: Vec<TeamSample> = Vec::new();
    let log_every = scenario.log_every();
    let mut observe = |members: &[Member<'_>],
                       states: &mut [(Vec2<f64>, Vec2<f64>)],
                       phases: &mut [f64],
                       pairs: &mut [Pair],
                       t: f64| {
        for (s, (m, v)) in states.iter_mut().zip(members.iter().zip(vehicles)) {
            *s = seen(&m.pilot, v.speed);
        }
        for p in pairs.iter_mut() {
            p.see(t, (states[p.a].0 - states[p.b].0).norm());
        }
        if let Some(c) = coordination {
            let frame = scenario.target().state_at(t);
            for (sigma, s) in phases.iter_mut().zip(states.iter()) {
                *sigma = c.phase(&frame.to_frame(&s.0));
            }
            spacing.see(t, spacing_error(c, phases));
        }
    };
    for k in 0..scenario.steps() {
        if k % CANCEL_EVERY == 0 && options.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return None;
        }
        let t = k as f64 * scenario.dt();
        observe(&members, &mut states, &mut phases, &mut pairs, t);
        if let Some(c) = coordination
            && options.signals
            && k.is_multiple_of(log_every)
        {
            samples.push(team_sample(c, vehicles, t, &phases, &corrections));
        }
        for (i, m) in members.iter_mut().enumerate() {
            if m.rec.stopped().is_some() {
                m.rec.hold();
                continue;
            }
            if let VehicleLaw::Gvf(g) = &m.law
                && k.is_multiple_of(m.every)
                && (coordination.is_some() || vehicles[i].separation.is_some())
            {
                let mut law = if let Some(sep) = vehicles[i].separation {
                    neighbours.clear();
                    neighbours.extend(
                        (by_name.iter())
                            .filter(|&&j| j != i)
                            .filter_map(|&j| sep.obstacle(t, states[j].0, states[j].1)),
                    );
                    g.with_neighbours(&neighbours)
                } else {
                    g.clone()
                };
                if let Some(c) = coordination {
                    let heard = c.neighbours[i].iter().map(|&j| (phases[j], c.lead(i, j)));
                    let u = c.law.correction(phases[i], heard);
                    corrections[i] = u;
                    let path = Resized::new(scenario.path(), c.mean_radius, u)
                        .expect("|u| <= max_correction < mean radius, validated at load");
                    law = law.with_path(path);
                }
                m.seeing = VehicleLaw::Gvf(law);
            }
            m.step(scenario, t, n_obs);
        }
    }
    let t_end = scenario.steps() as f64 * scenario.dt();
    observe(&members, &mut states, &mut phases, &mut pairs, t_end);
    if let Some(c) = coordination
        && options.signals
        && scenario.steps().is_multiple_of(log_every)
    {
        samples.push(team_sample(c, vehicles, t_end, &phases, &corrections));
    }
    let runs = (members.into_iter())
        .map(|m| m.finish(scenario, t_end, n_obs))
        .collect();
    let mut result = RunResult::new(scenario, runs);
    result.team = samples;
    let mut team = team_report(pairs, vehicles);
    team.spacing = coordination.map(|_| spacing.report(scenario.dt()));
    result.report.team = Some(team);
    Some(result)
}

/// One member per vehicle of `scenario`, with an obstacle slot per other vehicle if it keeps a
/// separation.
fn members(scenario: &Scenario, signals: bool) -> Vec<Member<'_>> {
    let vehicles = scenario.vehicles();
    let n = vehicles.len();
    let n_obs = scenario.obstacles().len();
    (0..n)
        .map(|i| {
            let v = &vehicles[i];
            let law = scenario.law(i);
            let slots = n_obs + if v.separation.is_some() { n - 1 } else { 0 };
            Member {
                seeing: law.clone(),
                law,
                pilot: scenario.autopilot(i),
                latches: vec![ObstacleState::Free; slots],
                out: vec![ObstacleEval::default(); slots],
                rec: Recorder::new(scenario, i, signals),
                every: v.sampling.map_or(1, |s| s.every),
            }
        })
        .collect()
}

/// Every pair of the team's vehicles, with the repulsive radius the larger of theirs.
fn pairs(vehicles: &[Vehicle]) -> Vec<Pair> {
    let n = vehicles.len();
    (0..n)
        .flat_map(|a| (a + 1..n).map(move |b| (a, b)))
        .map(|(a, b)| Pair {
            a,
            b,
            radius: [&vehicles[a], &vehicles[b]]
                .iter()
                .filter_map(|v| v.separation.map(|s| s.repulsive_radius))
                .reduce(f64::max),
            min: f64::INFINITY,
            at: 0.0,
            inside: false,
            entries: 0,
        })
        .collect()
}

/// The report's team part from the pairs seen through the run.
fn team_report(pairs: Vec<Pair>, vehicles: &[Vehicle]) -> TeamReport {
    let pairs: Vec<PairReport> = pairs
        .into_iter()
        .map(|p| PairReport {
            vehicles: [vehicles[p.a].name.clone(), vehicles[p.b].name.clone()],
            min_distance_m: p.min,
            min_distance_at_s: p.at,
            repulsive_radius_m: p.radius,
            repulsive_entries: p.entries,
        })
        .collect();
    TeamReport {
        min_distance_m: pairs
            .iter()
            .map(|p| p.min_distance_m)
            .fold(f64::INFINITY, f64::min),
        separations_lost: pairs.iter().map(|p| p.repulsive_entries).sum(),
        pairs,
        spacing: None,
    }
}
