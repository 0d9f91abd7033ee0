//! The runner of a parametric scenario: each vehicle and its virtual coordinate `w` integrated
//! together by the core's RK4 step ([`ParametricGuidance::step`]), recorded as a level-set run
//! is (the same report, samples and log), plus the `w` row of every sample.

use std::sync::atomic::Ordering;

use gvf_core::parametric::{Curve, ParametricEval, ParametricGuidance, ParametricState};
use gvf_core::{Evaluation, Flags, FrameState, Vec2};
use rayon::prelude::*;
use schemars::JsonSchema;
use serde::Serialize;

use super::{ParametricLawName, ParametricPath, SimCurve};
use crate::record::{Recorder, VehicleReport, VehicleRun};
use crate::run::{CANCEL_EVERY, RunOptions, RunResult};
use crate::sample::Xy;
use crate::scenario::Scenario;

/// The virtual coordinate of one vehicle at one instant: the log's `/vehicle/NAME/parametric`
/// row and Python's `w` columns.
#[derive(Clone, Debug, Default, PartialEq, Serialize, JsonSchema, foxglove::Encode)]
pub struct ParametricSample {
    /// Time, s.
    pub t: f64,
    /// The virtual coordinate `w` (units of the curve's parameter).
    pub w: f64,
    /// `ẇ` from the law, units of `w` per s.
    pub w_dot: f64,
    /// The curve point `f(w)` (in `I`), m.
    pub point: Xy,
    /// `‖φ‖ = ‖p − f(w)‖`, the distance from the vehicle to its curve point, m.
    pub distance: f64,
    /// `χ_w = s + (K φ) · f′`, the field's `w` part (never 0 where `‖K φ‖ ‖f′‖ < 1`).
    pub chi_w: f64,
}

impl ParametricSample {
    fn finite(&self) -> bool {
        [
            self.w,
            self.w_dot,
            self.point.x,
            self.point.y,
            self.distance,
            self.chi_w,
        ]
        .iter()
        .all(|x| x.is_finite())
    }
}

/// A parametric run's part of a vehicle's report.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct ParametricReport {
    /// The law flown, `"exact"` or `"paparazzi"`.
    pub law: String,
    /// `w` at the start (given, or the nearest curve point's).
    pub w0: f64,
    /// `w` at the end.
    pub final_w: f64,
    /// `‖p − f(w)‖` at the end, m.
    pub final_distance_m: f64,
    /// Steps at which `‖χ_xy‖ < δ ‖f′‖` (the horizontal field nearly vanishes): `ẇ` and the
    /// rate there are the bounded ones of the floored denominator.
    pub singular_steps: u64,
    /// Largest `|ẇ|`, units of `w` per s.
    pub max_abs_w_dot: f64,
}

/// Runs every vehicle of a parametric `scenario` (in parallel when there are several; the
/// result does not depend on it); `None` when cancelled.
pub fn run_parametric(
    scenario: &Scenario,
    path: &ParametricPath,
    options: RunOptions<'_>,
) -> Option<RunResult> {
    let n = scenario.vehicles().len();
    let runs: Vec<(VehicleRun, VehicleReport)> = if n == 1 {
        vec![run_vehicle(scenario, path, 0, options)?]
    } else {
        (0..n)
            .into_par_iter()
            .map(|i| run_vehicle(scenario, path, i, options))
            .collect::<Option<Vec<_>>>()?
    };
    Some(RunResult::new(scenario, runs))
}

/// A vehicle's laws: the one it flies and the exact field the log reads (the same for the
/// exact law).
struct Laws {
    flown: ParametricGuidance<f64, SimCurve>,
    field: Option<ParametricGuidance<f64, SimCurve>>,
}

impl Laws {
    /// The evaluation at `(t, state)` as the recorder reads it, from the flown law's `ev`.
    fn evaluation(
        &self,
        t: f64,
        state: &ParametricState<f64>,
        ev: &ParametricEval<f64>,
    ) -> Evaluation<f64> {
        let frame: FrameState<f64> = self.flown.target().state_at(t);
        let field = self.field.as_ref().map(|f| f.evaluate(t, state).terms);
        let terms = field.as_ref().unwrap_or(&ev.terms);
        let rot = frame.rotation();
        let norm = terms.chi_xy.norm();
        let m_pd = if norm > 0.0 {
            rot.apply(&(terms.chi_xy / norm))
        } else {
            Vec2::zeros()
        };
        Evaluation {
            rate: ev.rate,
            rate_unlimited: ev.rate_unlimited,
            r_pd: ev.rate_unlimited,
            r_od: 0.0,
            dominant: None,
            w_p: 1.0,
            phi: ev.terms.error.norm(),
            grad_norm: 1.0,
            m_pd,
            m_pr: rot.apply(&ev.terms.m_pr),
            flags: Flags {
                singular: terms.singular,
                infeasible: ev.terms.infeasible,
                saturated: ev.saturated,
                ..Flags::default()
            },
        }
    }

    /// The `w` row at `(t, state)`.
    fn sample(
        &self,
        t: f64,
        state: &ParametricState<f64>,
        ev: &ParametricEval<f64>,
    ) -> ParametricSample {
        let frame = self.flown.target().state_at(t);
        let chi_w = match &self.field {
            Some(f) => f.evaluate(t, state).terms.chi_w,
            None => ev.terms.chi_w,
        };
        ParametricSample {
            t,
            w: state.w,
            w_dot: ev.w_dot,
            point: frame.to_world(&ev.terms.point).into(),
            distance: ev.terms.error.norm(),
            chi_w,
        }
    }
}

fn run_vehicle(
    scenario: &Scenario,
    path: &ParametricPath,
    i: usize,
    options: RunOptions<'_>,
) -> Option<(VehicleRun, VehicleReport)> {
    let v = &scenario.vehicles()[i];
    let (target, wind) = (*scenario.target(), scenario.assumed_wind());
    let flown = path
        .guidance(target, v.speed, wind, v.max_turn_rate)
        .expect("validated at load");
    let field = (path.law() == ParametricLawName::Paparazzi).then(|| {
        path.field(target, v.speed, wind)
            .expect("validated at load")
    });
    let laws = Laws { flown, field };
    let unicycle = scenario.unicycle(i);
    let w0 = scenario.w0(i);
    let mut state = ParametricState {
        vehicle: v.start,
        w: w0,
    };
    let every = scenario.log_every();
    let mut rec = Recorder::new(scenario, i, options.signals);
    let mut rows: Vec<ParametricSample> = Vec::new();
    let mut held: Option<ParametricSample> = None;
    let mut report = ParametricReport {
        law: path.law().as_str().to_string(),
        w0,
        ..ParametricReport::default()
    };
    let dt = scenario.dt();
    // One row per log time, as the recorder keeps one sample: once stopped, the last finite
    // row again.
    let held_at = |held: &Option<ParametricSample>, t: f64| ParametricSample {
        t,
        ..held.clone().unwrap_or_default()
    };
    for k in 0..scenario.steps() {
        if k % CANCEL_EVERY == 0 && options.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return None;
        }
        let t = rec.time();
        let logs = options.signals && k % every == 0;
        if rec.stopped().is_some() {
            rec.hold();
            if logs {
                rows.push(held_at(&held, t));
            }
            continue;
        }
        let (next, ev) = laws.flown.step(&unicycle, t, dt, &state);
        let e = laws.evaluation(t, &state, &ev);
        let row = laws.sample(t, &state, &ev);
        let going = rec.step(scenario, &state.vehicle, &e, &[], &next.vehicle);
        let row = if row.finite() { row } else { held_at(&held, t) };
        if logs {
            rows.push(row.clone());
        }
        held = Some(row);
        if going {
            report.singular_steps += u64::from(e.flags.singular);
            report.max_abs_w_dot = report.max_abs_w_dot.max(ev.w_dot.abs());
            if next.w.is_finite() {
                state = next;
            } else {
                rec.stop(format!("w not finite at t = {} s", t + dt));
            }
        }
    }
    let t_end = rec.time();
    let ev = laws.flown.evaluate(t_end, &state);
    if options.signals && scenario.steps().is_multiple_of(every) {
        let row = laws.sample(t_end, &state, &ev);
        rows.push(if rec.stopped().is_none() && row.finite() {
            row
        } else {
            held_at(&held, t_end)
        });
    }
    let e = laws.evaluation(t_end, &state, &ev);
    report.final_w = state.w;
    report.final_distance_m = ev.terms.error.norm();
    let (mut run, mut vehicle_report) = rec.finish(scenario, &state.vehicle, &e, &[]);
    run.parametric = rows;
    vehicle_report.parametric = Some(report);
    // No cross-track function of the position alone (`Scenario::cross_track`).
    vehicle_report.comparison.cross_track_rms_m = None;
    vehicle_report.comparison.cross_track_max_m = None;
    Some((run, vehicle_report))
}

/// The curve of `path` drawn over its range, in target-frame coordinates (m): `points + 1`
/// points of `f(w)`, a loop when the range is one period.
pub(crate) fn curve_polyline(path: &ParametricPath, points: u32) -> crate::contour::Polyline {
    let [a, b] = path.range();
    let closed = path.closed();
    let n = points.max(2);
    let last = if closed { n - 1 } else { n };
    crate::contour::Polyline {
        points: (0..=last)
            .map(|i| {
                let p = path
                    .curve()
                    .eval(a + (b - a) * f64::from(i) / f64::from(n))
                    .point;
                [p.x, p.y]
            })
            .collect(),
        closed,
    }
}
