//! `gvf.Simulator`: one vehicle of a scenario advanced one step at a time, with the scheme of
//! `Scenario.run()` (the same trajectory, bit for bit, when nothing is overridden), for loops
//! that put one's own controller, disturbance or vehicle model in the loop.

use std::sync::Arc;

use gvf_core::obstacle::ObstacleState;
use gvf_core::{Evaluation, ObstacleEval};
use gvf_sim::autopilot::{Autopilot, Override};
use gvf_sim::plant::PlantState;
use gvf_sim::record::Recorder;
use gvf_sim::{RunResult, Scenario};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{finite, real_opt, value_error};
use crate::evaluation::{PyEvaluation, evaluation};
use crate::guidance::PyGuidance;
use crate::scenario::{PyRunResult, PyScenario, vehicle_index};

/// One vehicle of a scenario in closed loop, stepped from Python.
///
/// Each `step()` does what one step of `Scenario.run()` does: at the step boundary the `"auto"`
/// circulation latches are updated and the law is evaluated (that evaluation is returned: it
/// is what the run logs), then the vehicle's model (`model`: the unicycle by default, a
/// fixed-wing, a boat) in the true wind advances `dt` by RK4 with the law evaluated again at
/// every stage (continuous feedback; the target and the obstacles move inside the step), or,
/// with the vehicle's `guidance_rate`, with the command of the loop's last tick held.
/// `rate=` replaces the command `r_c` for the whole step (held over the stages, as a
/// zero-order hold): the unicycle's turn rate itself, a fixed-wing's bank command
/// `atan(u r_c / g)`, a boat's yaw-rate reference; `add=` adds a term to the law's command
/// (at every stage of a continuous loop, to the held one of a sampled loop).
/// Every step is recorded as `Scenario.run()` records it, so `result()` gives the report,
/// signals and MCAP log of the trajectory flown. `live=port` also serves the run as it goes
/// over the Foxglove WebSocket protocol on 127.0.0.1 (the channels of the log, each sample as
/// it is recorded; port 0: any free port, see `live_port`).
#[pyclass(name = "Simulator", module = "gvf")]
pub(crate) struct PySimulator {
    /// The scenario reduced to the simulated vehicle (vehicle 0), so that the recording's
    /// report and log describe that vehicle alone.
    scenario: Arc<Scenario>,
    /// The vehicle model in its loop, with its state.
    pilot: Autopilot,
    step: usize,
    latches: Vec<ObstacleState>,
    out: Vec<ObstacleEval<f64>>,
    /// Per step taken: time, state at the step start and the rate applied at its start.
    log: Vec<[f64; 5]>,
    /// The steps recorded as `run` records them.
    rec: Recorder,
    /// The live view, when serving.
    #[cfg(feature = "live")]
    live: Option<gvf_sim::live::LiveStream>,
}

impl PySimulator {
    fn dt(&self) -> f64 {
        self.scenario.dt()
    }
    fn t(&self) -> f64 {
        self.step as f64 * self.dt()
    }
    /// The law at the current state with the latches the next step will use, the simulator
    /// unchanged.
    fn peek(&self) -> (Evaluation<f64>, Vec<ObstacleEval<f64>>) {
        let g = self.scenario.guidance(0);
        let (mut latches, mut out) = (self.latches.clone(), self.out.clone());
        let state = self.pilot.state.pose;
        g.update_latches(self.t(), &state, &mut latches);
        (g.evaluate(self.t(), &state, &latches, &mut out), out)
    }
}

#[cfg(feature = "live")]
fn live_stream(scenario: &Scenario, port: u16) -> PyResult<gvf_sim::live::LiveStream> {
    gvf_sim::live::LiveStream::start(scenario, port)
        .map_err(|e| pyo3::exceptions::PyOSError::new_err(format!("live: {e}")))
}

#[pymethods]
impl PySimulator {
    #[new]
    #[pyo3(signature = (scenario, vehicle = None, *, live = None))]
    fn new(
        scenario: &Bound<'_, PyAny>,
        vehicle: Option<&Bound<'_, PyAny>>,
        live: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let s = crate::errors::instance::<PyScenario>(scenario, "scenario", "a gvf.Scenario")?;
        let whole = s.get().arc();
        let i = vehicle.map_or(Ok(0), |v| vehicle_index(&whole, v))?;
        crate::guidance::gvf_law_only(&whole, i, "gvf.Simulator")?;
        if whole.is_team() {
            return Err(value_error(
                "scenario",
                "its vehicles see each other (a vehicle has a separation) or are coordinated ([coordination]) and step together: run it with Scenario.run(); gvf.Simulator steps one vehicle alone",
            ));
        }
        let port = |p| {
            u16::try_from(crate::errors::int(p, "live")?)
                .map_err(|_| value_error("live", "must be a TCP port, 0 to 65535"))
        };
        let port = live.map(port).transpose()?;
        #[cfg(not(feature = "live"))]
        if port.is_some() {
            return Err(value_error(
                "live",
                "this gvf was built without its `live` feature",
            ));
        }
        let inner = Arc::new(whole.single_vehicle(i));
        let n = inner.obstacles().len();
        Ok(Self {
            #[cfg(feature = "live")]
            live: port.map(|p| live_stream(&inner, p)).transpose()?,
            pilot: inner.autopilot(0),
            rec: Recorder::new(&inner, 0, true),
            scenario: inner,
            step: 0,
            latches: vec![ObstacleState::Free; n],
            out: vec![ObstacleEval::default(); n],
            log: Vec::new(),
        })
    }

    /// Advances one step `dt` and returns the law's evaluation at the step's start.
    ///
    /// `rate` (rad/s): the turn rate applied during the whole step instead of the law's (your
    /// own controller); `add` (rad/s): added to the law's rate at every RK4 stage (a
    /// disturbance or a correction). With neither, the step is `Scenario.run()`'s exactly.
    #[pyo3(signature = (rate = None, *, add = None))]
    fn step(
        &mut self,
        py: Python<'_>,
        rate: Option<&Bound<'_, PyAny>>,
        add: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyEvaluation> {
        let rate = real_opt(rate, "rate")?
            .map(|r| finite("rate", r))
            .transpose()?;
        let add = real_opt(add, "add")?
            .map(|a| finite("add", a))
            .transpose()?;
        let (t, dt) = (self.t(), self.dt());
        let scenario = Arc::clone(&self.scenario);
        let change = rate.map(Override::Replace).or(add.map(Override::Add));
        let (pilot, latches, out) = (&mut self.pilot, &mut self.latches, &mut self.out);
        let stepped = py.detach(|| pilot.step(&scenario.law(0), t, dt, latches, out, change));
        let (state, next, ev) = (stepped.from.pose, stepped.to.pose, stepped.evaluation);
        let applied = stepped.recorded.rate;
        // The recording logs the rate flown (yours when overridden or added to).
        self.pilot
            .record(&mut self.rec, t, &stepped.from, applied, stepped.wind);
        self.rec
            .step(&self.scenario, &state, &stepped.recorded, &self.out, &next);
        #[cfg(feature = "live")]
        if let Some(live) = &mut self.live {
            live.send(&self.scenario, self.rec.samples());
        }
        self.log.push([
            t,
            state.position.x,
            state.position.y,
            state.heading,
            applied,
        ]);
        self.step += 1;
        Ok(evaluation(&ev, &self.out))
    }

    /// The law at the current state, with the latches the next `step()` will use (the
    /// simulator is not changed).
    fn evaluate(&self) -> PyEvaluation {
        let (ev, out) = self.peek();
        evaluation(&ev, &out)
    }

    /// Sets the state: position `(x, y)` (m) and heading `psi` (rad), e.g. from your own
    /// vehicle model; time, latches and the model's own state (`model_state`) are kept.
    fn set_state(
        &mut self,
        x: &Bound<'_, PyAny>,
        y: &Bound<'_, PyAny>,
        psi: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        let pose = crate::errors::state(x, y, psi)?;
        let internal = self.pilot.state.internal;
        self.pilot.set_state(PlantState { pose, internal });
        Ok(())
    }

    /// Back to the scenario's initial state, `t = 0`, latches free, nothing recorded.
    fn reset(&mut self) {
        self.pilot = self.scenario.autopilot(0);
        self.step = 0;
        self.latches.fill(ObstacleState::Free);
        self.log.clear();
        self.rec = Recorder::new(&self.scenario, 0, true);
    }

    /// The run so far as `Scenario.run()` would give it for this trajectory: the report
    /// (objectives and metrics), the signals at the log rate (the rate flown as `rate`) and
    /// the MCAP log (`write_mcap`), for this one vehicle, ended at the current state. With
    /// plain `step()` calls to the end it equals `Scenario.run()` of that vehicle exactly.
    fn result(&self, py: Python<'_>) -> PyResult<PyRunResult> {
        let (ev, out) = self.peek();
        let mut rec = self.rec.clone();
        let p = &self.pilot;
        p.record(&mut rec, self.t(), &p.state, p.command(), p.true_wind());
        let vehicle = rec.finish(&self.scenario, &p.state.pose, &ev, &out);
        let r = RunResult::new(&self.scenario, vec![vehicle]);
        PyRunResult::new(py, Arc::clone(&self.scenario), r, true)
    }

    /// The time `t = step_index · dt`, s.
    #[getter(t)]
    fn get_t(&self) -> f64 {
        self.t()
    }
    /// Steps taken.
    #[getter]
    fn step_index(&self) -> usize {
        self.step
    }
    /// The scenario's number of steps, `round(duration / dt)`.
    #[getter]
    fn steps(&self) -> usize {
        self.scenario.steps()
    }
    /// Whether the scenario's duration is reached (stepping further is allowed).
    #[getter]
    fn done(&self) -> bool {
        self.step >= self.scenario.steps()
    }
    /// The step `dt`, s.
    #[getter(dt)]
    fn get_dt(&self) -> f64 {
        self.dt()
    }
    /// The state `(x, y, psi)`: m, m, rad.
    #[getter]
    fn state(&self) -> (f64, f64, f64) {
        let s = &self.pilot.state.pose;
        (s.position.x, s.position.y, s.heading)
    }
    /// The vehicle model: `"unicycle"`, `"fixed-wing"` or `"boat"`.
    #[getter]
    fn model(&self) -> &'static str {
        self.pilot.plant().name()
    }
    /// The model's own state: a fixed-wing's bank angle `φ` (rad), a boat's yaw rate `r`
    /// (rad/s); 0 for the unicycle.
    #[getter]
    fn model_state(&self) -> f64 {
        self.pilot.state.internal
    }
    /// The `"auto"` circulation latches held, per obstacle: `1` ccw, `-1` cw, `0` free.
    #[getter]
    fn latches(&self) -> Vec<i8> {
        self.latches.iter().map(|l| l.sign().unwrap_or(0)).collect()
    }
    /// The avoidance mode per obstacle: `"circulate"` for a `"hybrid"` obstacle circulating,
    /// else `"blend"`.
    #[getter]
    fn modes(&self) -> Vec<&'static str> {
        self.latches.iter().map(|l| l.mode().as_str()).collect()
    }
    /// The vehicle's name.
    #[getter]
    fn vehicle(&self) -> String {
        self.scenario.vehicles()[0].name.clone()
    }
    /// The vehicle's guidance law (for your own evaluations).
    fn guidance(&self, py: Python<'_>) -> PyResult<PyGuidance> {
        PyGuidance::from_scenario(py, &self.scenario, 0)
    }
    /// The TCP port of the live view (`live=`), or `None` when not serving.
    #[getter]
    fn live_port(&self) -> Option<u16> {
        #[cfg(feature = "live")]
        {
            self.live.as_ref().map(gvf_sim::live::LiveStream::port)
        }
        #[cfg(not(feature = "live"))]
        {
            None
        }
    }
    /// Waits until a client of the live view subscribes (so that it sees the run from its
    /// start), at most `timeout` seconds (`None`: for ever; Ctrl-C interrupts); whether one
    /// did. Without `live=` there is nothing to wait for: `ValueError`.
    #[pyo3(signature = (timeout = None))]
    fn wait_for_viewer(&self, py: Python<'_>, timeout: Option<f64>) -> PyResult<bool> {
        let timeout = timeout
            .map(|t| {
                std::time::Duration::try_from_secs_f64(t)
                    .map_err(|_| value_error("timeout", "must be a number of seconds, >= 0"))
            })
            .transpose()?;
        #[cfg(feature = "live")]
        if let Some(live) = &self.live {
            // In slices, so that Ctrl-C is seen between them.
            let slice = std::time::Duration::from_millis(100);
            let start = std::time::Instant::now();
            loop {
                let left = timeout.map(|t| t.saturating_sub(start.elapsed()));
                let wait = left.map_or(slice, |l| l.min(slice));
                if py.detach(|| live.wait_for_client(Some(wait))) {
                    return Ok(true);
                }
                py.check_signals()?;
                if left.is_some_and(|l| l.is_zero()) {
                    return Ok(false);
                }
            }
        }
        let _ = (py, timeout);
        Err(value_error(
            "live",
            "this simulator does not serve a live view (Simulator(..., live=port))",
        ))
    }
    /// The steps taken so far: arrays `t`, `x`, `y`, `psi` (the state at each step's start)
    /// and `rate` (the rate applied at its start), then the current state as the last entry
    /// of `t`, `x`, `y`, `psi` (so they have one entry more than `rate`).
    fn trajectory<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let col = |j: usize, last: Option<f64>| -> Vec<f64> {
            self.log.iter().map(|r| r[j]).chain(last).collect()
        };
        let s = &self.pilot.state.pose;
        d.set_item("t", PyArray1::from_vec(py, col(0, Some(self.t()))))?;
        d.set_item("x", PyArray1::from_vec(py, col(1, Some(s.position.x))))?;
        d.set_item("y", PyArray1::from_vec(py, col(2, Some(s.position.y))))?;
        d.set_item("psi", PyArray1::from_vec(py, col(3, Some(s.heading))))?;
        d.set_item("rate", PyArray1::from_vec(py, col(4, None)))?;
        Ok(d)
    }
    fn __repr__(&self) -> String {
        format!(
            "<gvf.Simulator {:?} of {:?}: t = {} s, step {} of {}>",
            self.scenario.vehicles()[0].name,
            self.scenario.name(),
            self.t(),
            self.step,
            self.scenario.steps()
        )
    }
}
