//! Recording one vehicle's run step by step: the metrics at every step, the samples at the log
//! rate, and the stop at the first quantity that is not finite. [`run`](crate::run::run) records
//! its own steps with it, and so does a loop that steps elsewhere (the Python stepper, one's own
//! controller), so that the same trajectory gives the same report and MCAP log.

use gvf_core::{Evaluation, ObstacleEval, VehicleState};
use serde::Serialize;

use crate::metrics::{Comparison, Metrics, MetricsAcc, Objectives};
use crate::parametric::{ParametricReport, ParametricSample};
use crate::sample::{PlantSample, Sample};
use crate::scenario::Scenario;

/// One vehicle's report: the objectives and the metrics.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct VehicleReport {
    /// Vehicle name.
    pub name: String,
    /// O1 / O2.
    pub objectives: Objectives,
    /// Metrics.
    pub metrics: Metrics,
    /// Why the vehicle was stopped before the end, if it was: the first quantity of its state
    /// or of the guidance that was not finite, and when. Its metrics cover the run up to there,
    /// its later samples hold the last finite one, and O1 fails.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stopped: Option<String>,
    /// The law and the comparison metrics (in the JSON when the scenario has `[guidance]`).
    #[serde(skip_serializing_if = "Comparison::hidden")]
    pub comparison: Comparison,
    /// The vehicle model's part (none for the unicycle).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plant: Option<PlantReport>,
    /// The virtual coordinate's part (a parametric path only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub parametric: Option<ParametricReport>,
}

/// A fixed-wing's or a boat's part of the report, over the steps recorded.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct PlantReport {
    /// `"fixed-wing"` or `"boat"`.
    pub model: String,
    /// Largest `|φ|`, rad (fixed-wing).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_abs_bank: Option<f64>,
    /// Largest `|ψ̇|`, rad/s.
    pub max_abs_yaw_rate: f64,
    /// Share of the steps at the bank limit (fixed-wing) or the rudder limit (boat).
    pub limited_fraction: f64,
    /// Largest turbulence speed at the vehicle, m/s.
    pub max_gust: f64,
}

/// One vehicle's run.
#[derive(Clone, Debug, PartialEq)]
pub struct VehicleRun {
    /// Vehicle name.
    pub name: String,
    /// Logged samples, at the log rate from `t = 0` to the end (none when
    /// [`RunOptions::signals`](crate::run::RunOptions::signals) is off).
    pub samples: Vec<Sample>,
    /// The vehicle model's state at the same sample times (empty for the unicycle).
    pub plant: Vec<PlantSample>,
    /// The virtual coordinate at the same sample times (empty unless the path is parametric).
    pub parametric: Vec<ParametricSample>,
}

/// One vehicle's recording, fed one step at a time (time `t = steps · dt`).
#[derive(Clone, Debug)]
pub struct Recorder {
    vehicle: usize,
    dt: f64,
    every: usize,
    /// Keep the samples (`false`: the report only).
    keep: bool,
    steps: usize,
    acc: MetricsAcc,
    samples: Vec<Sample>,
    /// Why the recording stopped, if it did.
    stopped: Option<String>,
    /// Once stopped: the last finite sample, which the later samples repeat.
    held: Option<Sample>,
    plant_samples: Vec<PlantSample>,
    plant: Option<PlantReport>,
    limited_steps: usize,
    plant_instants: usize,
}

/// The first quantity of the evaluation that is not finite (NaN or infinite), if any: these
/// become the log's numbers and the metrics, where a NaN would be `null` or a wrong number
/// (`min_clearance_m -1`).
fn non_finite(ev: &Evaluation<f64>, out: &[ObstacleEval<f64>]) -> Option<&'static str> {
    let scalars = [
        ("r", ev.rate),
        ("r_pd", ev.r_pd),
        ("r_od", ev.r_od),
        ("w_p", ev.w_p),
        ("phi", ev.phi),
        ("m_pd", ev.m_pd.x + ev.m_pd.y),
        ("m_pr", ev.m_pr.x + ev.m_pr.y),
    ];
    if let Some((what, _)) = scalars.iter().find(|(_, x)| !x.is_finite()) {
        return Some(what);
    }
    out.iter()
        .find(|o| !(o.phi_o.is_finite() && o.s_p.is_finite() && o.r_od.is_finite()))
        .map(|_| "an obstacle's phi_o, s_p or r_od")
}

impl Recorder {
    /// An empty recording of vehicle `vehicle` of `scenario`; `keep`: keep the samples.
    pub fn new(scenario: &Scenario, vehicle: usize, keep: bool) -> Self {
        Self {
            vehicle,
            dt: scenario.dt(),
            every: scenario.log_every(),
            keep,
            steps: 0,
            acc: MetricsAcc::new(scenario),
            samples: Vec::new(),
            stopped: None,
            held: None,
            plant_samples: Vec::new(),
            plant: None,
            limited_steps: 0,
            plant_instants: 0,
        }
    }

    /// Records the vehicle model's state at the step about to be recorded (before
    /// [`step`](Self::step), or before [`finish`](Self::finish) for the end): `sample()` its
    /// state (called at the log times only), `limited` whether it is at its bank or rudder
    /// limit. Not called for the unicycle, whose report and log have no model part.
    pub fn plant(
        &mut self,
        model: &str,
        bank: Option<f64>,
        yaw_rate: f64,
        gust: f64,
        limited: bool,
        sample: impl FnOnce() -> PlantSample,
    ) {
        if self.stopped.is_some() {
            return;
        }
        let p = self.plant.get_or_insert_with(|| PlantReport {
            model: model.to_string(),
            ..PlantReport::default()
        });
        if let Some(b) = bank {
            p.max_abs_bank = Some(p.max_abs_bank.unwrap_or(0.0).max(b.abs()));
        }
        p.max_abs_yaw_rate = p.max_abs_yaw_rate.max(yaw_rate.abs());
        p.max_gust = p.max_gust.max(gust);
        self.limited_steps += usize::from(limited);
        self.plant_instants += 1;
        if self.logs_now() {
            self.plant_samples.push(sample());
        }
    }

    /// Steps recorded.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// The time of the next step, `steps · dt`, s.
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.dt
    }

    /// The samples recorded so far.
    pub fn samples(&self) -> &[Sample] {
        &self.samples
    }

    /// Why the recording stopped (the first quantity of the state or of the guidance that was
    /// not finite, and when), if it did.
    pub fn stopped(&self) -> Option<&str> {
        self.stopped.as_deref()
    }

    fn logs_now(&self) -> bool {
        self.keep && self.steps.is_multiple_of(self.every)
    }

    /// Stops when a quantity of the evaluation at time `t` is not finite (the later samples
    /// repeat the last logged one); whether it did.
    fn stops_at(&mut self, t: f64, ev: &Evaluation<f64>, out: &[ObstacleEval<f64>]) -> bool {
        let Some(what) = non_finite(ev, out) else {
            return false;
        };
        self.stopped = Some(format!("{what} not finite at t = {t} s"));
        self.held = self.samples.last().cloned();
        true
    }

    /// Records the next step: the state `s` at its start, the law's evaluation there, `ev`
    /// with the obstacles' parts `out` (what `Unicycle::step` returns), and the state `next`
    /// it reached. Returns whether the recording goes on: once a quantity is not finite it
    /// stops (the metrics end there, later samples repeat the last finite one, O1 fails).
    pub fn step(
        &mut self,
        scenario: &Scenario,
        s: &VehicleState<f64>,
        ev: &Evaluation<f64>,
        out: &[ObstacleEval<f64>],
        next: &VehicleState<f64>,
    ) -> bool {
        let t = self.time();
        if self.stopped.is_none() && !self.stops_at(t, ev, out) {
            let e = scenario.cross_track(t, &s.position);
            self.acc.record(t, ev, out, true, e);
            let finite = next.position.x.is_finite()
                && next.position.y.is_finite()
                && next.heading.is_finite();
            if self.logs_now() || (self.keep && !finite) {
                let sample = Sample::new(t, s, ev, out, scenario);
                if self.logs_now() {
                    self.samples.push(sample.clone());
                }
                self.held = Some(sample);
            }
            if !finite {
                self.stopped = Some(format!("the state not finite at t = {} s", t + self.dt));
            }
            self.steps += 1;
            return finite;
        }
        if self.keep && self.held.is_none() {
            // Stopped before any sample was kept: the log repeats the start state (its command
            // zero), so that every vehicle has a sample at every log time.
            let zero = Evaluation {
                rate: 0.0,
                rate_unlimited: 0.0,
                r_pd: 0.0,
                r_od: 0.0,
                w_p: 1.0,
                phi: 0.0,
                grad_norm: 0.0,
                m_pd: gvf_core::Vec2::zeros(),
                m_pr: gvf_core::Vec2::zeros(),
                ..*ev
            };
            let free = vec![ObstacleEval::default(); out.len()];
            self.held = Some(Sample::new(t, s, &zero, &free, scenario));
        }
        self.hold();
        false
    }

    /// Stops the recording because of `why` (a quantity of the vehicle's state the recording
    /// does not see was not finite, and when): as for one it sees, the later samples repeat
    /// the last finite one and O1 fails.
    pub fn stop(&mut self, why: String) {
        if self.stopped.is_none() {
            self.stopped = Some(why);
            self.held = self.samples.last().cloned();
        }
    }

    /// Records a step of a stopped vehicle: at a log time, the last finite sample again.
    pub fn hold(&mut self) {
        if self.logs_now()
            && let Some(h) = &self.held
        {
            self.samples.push(Sample {
                t: self.time(),
                ..h.clone()
            });
        }
        self.steps += 1;
    }

    /// The run of this one vehicle, ended at the state `s` reached after the last step (the
    /// law's evaluation there `ev`, `out`; not a step, and ignored once stopped).
    pub fn finish(
        mut self,
        scenario: &Scenario,
        s: &VehicleState<f64>,
        ev: &Evaluation<f64>,
        out: &[ObstacleEval<f64>],
    ) -> (VehicleRun, VehicleReport) {
        let t = self.time();
        if self.stopped.is_none() && !self.stops_at(t, ev, out) {
            self.acc
                .record(t, ev, out, false, scenario.cross_track(t, &s.position));
            if self.logs_now() {
                self.samples.push(Sample::new(t, s, ev, out, scenario));
            }
        }
        if self.stopped.is_some() {
            self.hold();
        }
        let cross_track = self.acc.cross_track();
        let (mut objectives, metrics) = self.acc.finish();
        let law = scenario.vehicles()[self.vehicle].law;
        let comparison = Comparison {
            shown: scenario.compares_laws(),
            law,
            avoids_obstacles: law.avoids(),
            cross_track_rms_m: cross_track.map(|c| c.0),
            cross_track_max_m: cross_track.map(|c| c.1),
        };
        if self.stopped.is_some() {
            objectives.o1 = false;
        }
        let name = scenario.vehicles()[self.vehicle].name.clone();
        let instants = self.plant_instants.max(1) as f64;
        let plant = self.plant.map(|p| PlantReport {
            limited_fraction: self.limited_steps as f64 / instants,
            ..p
        });
        (
            VehicleRun {
                name: name.clone(),
                samples: self.samples,
                plant: self.plant_samples,
                parametric: Vec::new(),
            },
            VehicleReport {
                name,
                objectives,
                metrics,
                stopped: self.stopped,
                comparison,
                plant,
                parametric: None,
            },
        )
    }
}
