//! `gvf.Guidance`: the composite law on one state (`course_rate`) or on NumPy batches
//! (`course_rates`).

use std::sync::Arc;

use gvf_core::obstacle::ObstacleState;
use gvf_core::{Guidance, GvfError, Obstacle, ObstacleEval, Vec2};
use gvf_sim::{Scenario, SimPath};
use pyo3::IntoPyObjectExt;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyInt, PyString};

use crate::arrays::{broadcast, check_finite, float_array};
use crate::batch;
use crate::errors::{
    core_error, finite_real, instance, int, pair_or, real_opt, real_or, sequence, state, string,
    type_error, value_error,
};
use crate::evaluation::{PyEvaluation, evaluation};
use crate::params::{PyBlend, PyGains, PyObstacle, PyTarget, tuple};
use crate::paths::PyPath;
use crate::value::{self, NewArgs};

/// The composite guidance law for one vehicle: `path` in the frame of `target`, avoiding
/// `obstacles`, for airspeed `speed` (m/s) in the wind `wind` (m/s) the guidance assumes,
/// direction `+1` (the paper's) or `−1`, and an optional turn-rate limit (rad/s).
#[pyclass(name = "Guidance", module = "gvf", frozen)]
pub(crate) struct PyGuidance {
    law: Law,
    path: Py<PyPath>,
}

/// The law a `gvf.Guidance` owns.
type Law = Guidance<f64, SimPath, Vec<Obstacle<f64>>>;

/// The law `g` travelling its path in `direction` (`+1` or `−1`), with the optional turn-rate
/// limit `max_turn_rate` (rad/s).
fn with_limits(
    g: Result<Law, GvfError>,
    direction: i8,
    max_turn_rate: Option<f64>,
) -> PyResult<Law> {
    let g = g.and_then(|g| g.with_direction(direction));
    let g = match max_turn_rate {
        Some(r) => g.and_then(|g| g.with_max_turn_rate(r)),
        None => g,
    };
    g.map_err(|e| core_error(e, &[]))
}

fn latches_from(obj: Option<&Bound<'_, PyAny>>, n: usize) -> PyResult<Vec<ObstacleState>> {
    let Some(obj) = obj else {
        return Ok(vec![ObstacleState::Free; n]);
    };
    let items = sequence(obj, "latches", "a sequence of -1, 0, 1 or None")?;
    if items.len() != n {
        return Err(value_error(
            "latches",
            format!(
                "expected {n} entries (one per obstacle), got {}",
                items.len()
            ),
        ));
    }
    let latch = |(i, item): (usize, &Bound<'_, PyAny>)| {
        let name = format!("latches[{i}]");
        let v = match item {
            _ if item.is_none() => 0,
            _ if item.is_instance_of::<PyInt>() => item.extract::<i64>()?,
            _ => return Err(type_error(&name, "-1, 0, 1 or None", item)),
        };
        match v {
            0 => Ok(ObstacleState::Free),
            1 => Ok(ObstacleState::Ccw),
            -1 => Ok(ObstacleState::Cw),
            v => Err(value_error(
                &name,
                format!("must be -1, 0 or 1 (or None), got {v}"),
            )),
        }
    };
    items.iter().enumerate().map(latch).collect()
}

fn optional<T: pyo3::PyClass + pyo3::PyTypeInfo + Clone + Sync>(
    o: Option<&Bound<'_, PyAny>>,
    name: &str,
    what: &str,
) -> PyResult<Option<T>> {
    match o {
        Some(o) => Ok(Some(instance::<T>(o, name, what)?.borrow().clone())),
        None => Ok(None),
    }
}

fn obstacle_list(o: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<PyObstacle>> {
    let Some(o) = o else {
        return Ok(Vec::new());
    };
    let items = sequence(o, "obstacles", "a sequence of gvf.Obstacle")?;
    let obstacle = |(i, o)| {
        let o = instance::<PyObstacle>(o, &format!("obstacles[{i}]"), "a gvf.Obstacle")?;
        Ok(o.get().clone())
    };
    items.iter().enumerate().map(obstacle).collect()
}

/// The columns `fields` names (a str or a sequence of str; `None`: all).
fn wanted_fields(fields: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<&'static str>> {
    let known = batch::Columns::NAMES;
    let Some(f) = fields else {
        return Ok(known.to_vec());
    };
    let names: Vec<String> = if f.is_instance_of::<PyString>() {
        vec![string(f, "fields")?]
    } else {
        let items = sequence(f, "fields", "a str or a sequence of str")?;
        let name = |(i, item)| string(item, &format!("fields[{i}]"));
        items
            .iter()
            .enumerate()
            .map(name)
            .collect::<PyResult<_>>()?
    };
    names
        .iter()
        .map(|n| {
            known.iter().copied().find(|k| k == n).ok_or_else(|| {
                value_error(
                    "fields",
                    format!("unknown field {n:?} (known: {})", known.join(", ")),
                )
            })
        })
        .collect()
}

/// An error unless vehicle `i` of `s` flies gvf's law (`what` serves no other).
pub(crate) fn gvf_law_only(s: &Scenario, i: usize, what: &str) -> PyResult<()> {
    let law = s.vehicles()[i].law;
    if law == gvf_sim::law::LawName::Gvf {
        return Ok(());
    }
    Err(crate::errors::value_error(
        &format!("vehicles[{i}].law"),
        format!(
            "{what} serves law = \"gvf\" only; this vehicle flies {:?} (Scenario.run() flies every law)",
            law.as_str()
        ),
    ))
}

impl PyGuidance {
    pub(crate) fn from_scenario(py: Python<'_>, s: &Arc<Scenario>, i: usize) -> PyResult<Self> {
        gvf_law_only(s, i, "gvf.Guidance")?;
        let Some(level_set) = s.path() else {
            return Err(crate::errors::value_error(
                "path.kind",
                "gvf.Guidance flies level sets; a parametric path runs with Scenario.run()",
            ));
        };
        let g = s.guidance(i);
        let (path, obstacles) = (level_set.clone(), g.obstacles().to_vec());
        let law = Guidance::new(
            path,
            *g.target(),
            obstacles,
            *g.gains(),
            *g.blend(),
            g.speed(),
            g.wind(),
        );
        let direction = if g.direction() < 0.0 { -1 } else { 1 };
        Ok(Self {
            law: with_limits(law, direction, g.max_turn_rate())?,
            path: crate::paths::from_sim(py, level_set)?,
        })
    }
}

#[pymethods]
impl PyGuidance {
    #[new]
    #[pyo3(signature = (path, target = None, obstacles = None, gains = None, blend = None, speed = None, wind = None, direction = None, max_turn_rate = None), text_signature = "(path, target=None, obstacles=(), gains=None, blend=None, speed=1.0, wind=(0.0, 0.0), direction=1, max_turn_rate=None)")]
    fn new(
        path: &Bound<'_, PyAny>,
        target: Option<&Bound<'_, PyAny>>,
        obstacles: Option<&Bound<'_, PyAny>>,
        gains: Option<&Bound<'_, PyAny>>,
        blend: Option<&Bound<'_, PyAny>>,
        speed: Option<&Bound<'_, PyAny>>,
        wind: Option<&Bound<'_, PyAny>>,
        direction: Option<&Bound<'_, PyAny>>,
        max_turn_rate: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let path = instance::<PyPath>(
            path,
            "path",
            "a gvf.Path (Line, Circle, Ellipse, Sinusoid or Expr)",
        )?;
        let target = optional::<PyTarget>(target, "target", "a gvf.Target or None")?;
        let gains = optional::<PyGains>(gains, "gains", "a gvf.Gains or None")?;
        let blend = optional::<PyBlend>(blend, "blend", "a gvf.Blend or None")?;
        let obstacles = obstacle_list(obstacles)?;
        let speed = real_or(speed, "speed", 1.0)?;
        let wind = pair_or(wind, "wind", (0.0, 0.0))?;
        let direction = direction.map_or(Ok(1), |d| int(d, "direction"))?;
        let max_turn_rate = real_opt(max_turn_rate, "max_turn_rate")?;
        let (gains, blend) = (
            gains.unwrap_or_default().inner,
            blend.unwrap_or_default().inner,
        );
        let target = target.unwrap_or_default().inner;
        let obs = obstacles
            .iter()
            .map(|o| o.resolve(&gains))
            .collect::<PyResult<Vec<_>>>()?;
        let direction =
            i8::try_from(direction).map_err(|_| value_error("direction", "must be +1 or -1"))?;
        let wind = Vec2::new(wind.0, wind.1);
        let law = Guidance::new(
            path.get().path.clone(),
            target,
            obs,
            gains,
            blend,
            speed,
            wind,
        );
        Ok(Self {
            law: with_limits(law, direction, max_turn_rate)?,
            path: path.clone().unbind(),
        })
    }

    /// The composite law at time `t` (s) for position `(x, y)` (m) and heading `psi` (rad).
    ///
    /// `latches` (one per obstacle: `1` ccw held, `-1` cw held, `0` or `None` free) are the
    /// held signs of `"auto"` obstacles, as `update_latches` returns them; by default all
    /// free (an `"auto"` obstacle then uses the sign of this very state).
    #[pyo3(signature = (t, x, y, psi, latches = None))]
    fn course_rate(
        &self,
        t: &Bound<'_, PyAny>,
        x: &Bound<'_, PyAny>,
        y: &Bound<'_, PyAny>,
        psi: &Bound<'_, PyAny>,
        latches: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyEvaluation> {
        let (t, s) = (finite_real(t, "t")?, state(x, y, psi)?);
        let g = &self.law;
        let n = g.obstacles().len();
        let latches = latches_from(latches, n)?;
        let p = g.target().state_at(t).to_frame(&s.position);
        gvf_sim::path::check_finite_at(g.path(), &p).map_err(|m| value_error("path", m))?;
        let mut out = vec![ObstacleEval::default(); n];
        let ev = g.evaluate(t, &s, &latches, &mut out);
        Ok(evaluation(&ev, &out))
    }

    /// The `"auto"` circulation latches after a step boundary at `(t, x, y, psi)`: inside a
    /// reactive area with no sign held, the sign is latched; outside, released. Returns the
    /// new latches (`1`, `-1` or `0` per obstacle).
    #[pyo3(signature = (t, x, y, psi, latches = None))]
    fn update_latches(
        &self,
        t: &Bound<'_, PyAny>,
        x: &Bound<'_, PyAny>,
        y: &Bound<'_, PyAny>,
        psi: &Bound<'_, PyAny>,
        latches: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Vec<i8>> {
        let (t, s) = (finite_real(t, "t")?, state(x, y, psi)?);
        let mut l = latches_from(latches, self.law.obstacles().len())?;
        self.law.update_latches(t, &s, &mut l);
        Ok(l.iter().map(|l| l.sign().unwrap_or(0)).collect())
    }

    /// The law for many states at once: `x`, `y`, `psi` (and `t`, a scalar or an array)
    /// broadcast together to a shape `S`; returns a dict of arrays of shape `S`: `rate`,
    /// `rate_unlimited`, `r_pd`, `r_od`, `dominant` (int64, -1 for none), `w_p` (`W_p`), `phi`,
    /// `distance`, `heading_error`, `m_pd_x`, `m_pd_y`, `m_pr_x`, `m_pr_y`, `singular`,
    /// `infeasible`, `saturated`, `filtered`, `switched` (bool; `switched` always false: no
    /// step boundary); the field to draw: `psi_d` (rad), the heading the composite field
    /// points to (each law's zero-heading-error heading blended with the law's weights; where
    /// only the path law acts, flying `psi_d` makes `heading_error` 0) and `course_x`,
    /// `course_y`, the unit ground course flying `psi_d` in the guidance's wind gives (NaN
    /// where the field vanishes); and per obstacle, of shape `S + (n_obstacles,)`: `phi_o`,
    /// `region` (uint8: 0 safe, 1 reactive, 2 repulsive), `obstacle_s_p` (`S_p,i`), `m_od_x`,
    /// `m_od_y`. `fields` (a name or a list of names) keeps only those (faster: `heading_error`
    /// costs an `atan2`). Every state is evaluated with all latches free, exactly as
    /// `course_rate` with `latches=None`.
    ///
    /// The GIL is released; batches above 20 000 states are split over `threads` threads
    /// (default: the available cores; results do not depend on it). Non-finite inputs raise
    /// `ValueError`; a formula path that is not finite somewhere gives NaN there.
    #[pyo3(signature = (t, x, y, psi, *, threads = None, fields = None))]
    fn course_rates<'py>(
        &self,
        py: Python<'py>,
        t: &Bound<'py, PyAny>,
        x: &Bound<'py, PyAny>,
        y: &Bound<'py, PyAny>,
        psi: &Bound<'py, PyAny>,
        threads: Option<&Bound<'py, PyAny>>,
        fields: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let arrays = [
            float_array("t", t)?,
            float_array("x", x)?,
            float_array("y", y)?,
            float_array("psi", psi)?,
        ];
        let wanted = wanted_fields(fields)?;
        let threads = crate::errors::threads(threads)?;
        let b = broadcast(
            &["t", "x", "y", "psi"],
            &arrays,
            batch::Columns::bytes_per_state(&wanted, self.law.obstacles().len()),
        )?;
        for (name, d) in ["t", "x", "y", "psi"].iter().zip(&b.data) {
            check_finite(name, d, &b.shape)?;
        }
        let n = b.len;
        let threads = threads.unwrap_or_else(|| {
            std::thread::available_parallelism().map_or(1, std::num::NonZero::get)
        });
        let inputs = batch::Inputs {
            t: &b.data[0],
            x: &b.data[1],
            y: &b.data[2],
            psi: &b.data[3],
        };
        let cols = py.detach(|| batch::evaluate(&self.law, &inputs, n, threads, wanted))?;
        cols.into_dict(py, &b.shape)
    }

    /// The path.
    #[getter]
    fn path(&self, py: Python<'_>) -> Py<PyPath> {
        self.path.clone_ref(py)
    }
    /// The target motion.
    #[getter]
    fn target(&self) -> PyTarget {
        PyTarget {
            inner: *self.law.target(),
        }
    }
    /// The obstacles; `k_o1` and `k_o2` are `None` where the guidance's gains apply.
    #[getter]
    fn obstacles(&self) -> Vec<PyObstacle> {
        let obstacles = self.law.obstacles().iter();
        obstacles.map(PyObstacle::from_core).collect()
    }
    /// The gains.
    #[getter]
    fn gains(&self) -> PyGains {
        PyGains {
            inner: *self.law.gains(),
        }
    }
    /// The bump constants.
    #[getter]
    fn blend(&self) -> PyBlend {
        PyBlend {
            inner: *self.law.blend(),
        }
    }
    /// Airspeed `u`, m/s.
    #[getter]
    fn speed(&self) -> f64 {
        self.law.speed()
    }
    /// The wind the guidance assumes, m/s.
    #[getter]
    fn wind(&self) -> (f64, f64) {
        tuple(&self.law.wind())
    }
    /// Direction of travel `s`, `1` or `-1`.
    #[getter]
    fn direction(&self) -> i8 {
        if self.law.direction() < 0.0 { -1 } else { 1 }
    }
    /// Turn-rate limit, rad/s, or `None`.
    #[getter]
    fn max_turn_rate(&self) -> Option<f64> {
        self.law.max_turn_rate()
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        value::repr(slf.as_any())
    }
    fn __eq__(slf: &Bound<'_, Self>, other: &Bound<'_, Self>) -> PyResult<bool> {
        value::eq(slf.as_any(), other.as_any())
    }
    /// The arguments that rebuild it (pickling, `copy`), defaults left out.
    fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> PyResult<NewArgs<'py>> {
        let obstacles = self.obstacles();
        let kw = value::kwargs(
            py,
            &[
                (
                    "target",
                    value::unless(py, self.target(), &PyTarget::default())?,
                ),
                (
                    "obstacles",
                    (!obstacles.is_empty())
                        .then(|| obstacles.into_bound_py_any(py))
                        .transpose()?,
                ),
                (
                    "gains",
                    value::unless(py, self.gains(), &PyGains::default())?,
                ),
                (
                    "blend",
                    value::unless(py, self.blend(), &PyBlend::default())?,
                ),
                ("speed", value::unless(py, self.speed(), &1.0)?),
                ("wind", value::unless(py, self.wind(), &(0.0, 0.0))?),
                ("direction", value::unless(py, self.direction(), &1)?),
                (
                    "max_turn_rate",
                    value::unless(py, self.max_turn_rate(), &None)?,
                ),
            ],
        )?;
        Ok(((self.path.clone_ref(py),).into_pyobject(py)?, kw))
    }
}
