//! `gvf.Evaluation` and `gvf.ObstacleEvaluation`: everything one evaluation of the law computed.

use gvf_core::{Evaluation, ObstacleEval};
use pyo3::prelude::*;

use crate::params::tuple;

/// One obstacle's part of an evaluation.
#[pyclass(name = "ObstacleEvaluation", module = "gvf", frozen, get_all)]
#[derive(Clone)]
pub(crate) struct PyObstacleEvaluation {
    /// `φ_o = ‖η − c‖² − R1²`, m².
    phi_o: f64,
    /// `"safe"`, `"reactive"` or `"repulsive"`.
    region: &'static str,
    /// `S_p,i`: 1 when safe, 0 inside the repulsive circle.
    s_p: f64,
    /// `r_od,i`, rad/s (0 when safe).
    r_od: f64,
    /// The circulation sign `s_i` used, ±1.
    sign: f64,
    /// The avoidance field `m_od,i` (zero when safe).
    m_od: (f64, f64),
}

#[pymethods]
impl PyObstacleEvaluation {
    fn __repr__(&self) -> String {
        format!(
            "ObstacleEvaluation(phi_o={:?}, region={:?}, s_p={:?}, r_od={:?}, sign={:?})",
            self.phi_o, self.region, self.s_p, self.r_od, self.sign
        )
    }
}

/// Everything one evaluation of the composite law computed.
#[pyclass(name = "Evaluation", module = "gvf", frozen, get_all)]
#[allow(clippy::struct_excessive_bools)] // the core's flags, one attribute each for Python
pub(crate) struct PyEvaluation {
    /// The commanded turn rate `r`, rad/s (after the turn-rate limit).
    rate: f64,
    /// `r_d` before the limit, rad/s.
    rate_unlimited: f64,
    /// `r_pd` (19), rad/s.
    r_pd: f64,
    /// The dominant obstacle's `r_od` (24), rad/s; 0 when none is active.
    r_od: f64,
    /// Index of the active obstacle with the largest `S_o,i`, or `None`.
    dominant: Option<usize>,
    /// The path weight `W_p = Π S_p,i`.
    w_p: f64,
    /// `φ` at the vehicle.
    phi: f64,
    /// Angle from `m_pd` to `m_pr`, rad, in (−π, π].
    heading_error: f64,
    /// The path field `m_pd` (14) in the world frame.
    m_pd: (f64, f64),
    /// The relative velocity `m_pr` (13) in the world frame, m/s.
    m_pr: (f64, f64),
    /// A degenerate point: the affected law held the course.
    singular: bool,
    /// The path law's denominator was clamped.
    infeasible: bool,
    /// The rate was limited by `max_turn_rate`.
    saturated: bool,
    /// A `"hybrid"` obstacle switched mode or sign at the step boundary before this
    /// evaluation (from `Simulator.step`; always `False` from `course_rate`).
    switched: bool,
    /// Per obstacle, in order.
    obstacles: Vec<PyObstacleEvaluation>,
}

#[pymethods]
impl PyEvaluation {
    fn __repr__(&self) -> String {
        format!(
            "Evaluation(rate={:?}, r_pd={:?}, r_od={:?}, dominant={}, w_p={:?}, phi={:?}, singular={}, infeasible={}, saturated={})",
            self.rate,
            self.r_pd,
            self.r_od,
            self.dominant.map_or("None".to_string(), |d| d.to_string()),
            self.w_p,
            self.phi,
            if self.singular { "True" } else { "False" },
            if self.infeasible { "True" } else { "False" },
            if self.saturated { "True" } else { "False" }
        )
    }
}

pub(crate) fn evaluation(ev: &Evaluation<f64>, out: &[ObstacleEval<f64>]) -> PyEvaluation {
    PyEvaluation {
        rate: ev.rate,
        rate_unlimited: ev.rate_unlimited,
        r_pd: ev.r_pd,
        r_od: ev.r_od,
        dominant: ev.dominant,
        w_p: ev.w_p,
        phi: ev.phi,
        heading_error: ev.heading_error(),
        m_pd: tuple(&ev.m_pd),
        m_pr: tuple(&ev.m_pr),
        singular: ev.flags.singular,
        infeasible: ev.flags.infeasible,
        saturated: ev.flags.saturated,
        switched: ev.flags.switched,
        obstacles: out
            .iter()
            .map(|o| PyObstacleEvaluation {
                phi_o: o.phi_o,
                region: o.region.as_str(),
                s_p: o.s_p,
                r_od: o.r_od,
                sign: o.sign,
                m_od: tuple(&o.m_od),
            })
            .collect(),
    }
}
