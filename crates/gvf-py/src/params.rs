//! The law's parameter classes: `gvf.Target` (and its `FrameState`), `gvf.Obstacle`,
//! `gvf.Gains`, `gvf.Blend`.

use gvf_core::{Blend, Circulation, Gains, Obstacle, TargetMotion, Vec2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::errors::{
    core_error, finite_real, pair, pair_or, real, real_opt, real_or, string, value_error,
};
use crate::value::{self, NewArgs};

pub(crate) fn tuple(v: &Vec2<f64>) -> (f64, f64) {
    (v.x, v.y)
}

/// How the target frame moves: position `η_T(0)` (m), velocity `v_T(0)` (m/s), frame heading
/// `ψ_T(0)` (rad) and constant turn rate `ω_T` (rad/s); the velocity turns with the frame.
#[pyclass(name = "Target", module = "gvf", frozen, eq, from_py_object)]
#[derive(Clone, PartialEq)]
pub(crate) struct PyTarget {
    pub(crate) inner: TargetMotion<f64>,
}

impl Default for PyTarget {
    fn default() -> Self {
        Self {
            inner: TargetMotion::fixed(),
        }
    }
}

#[pymethods]
impl PyTarget {
    #[new]
    #[pyo3(signature = (position = None, velocity = None, heading = None, turn_rate = None), text_signature = "(position=(0.0, 0.0), velocity=(0.0, 0.0), heading=0.0, turn_rate=0.0)")]
    fn new(
        position: Option<&Bound<'_, PyAny>>,
        velocity: Option<&Bound<'_, PyAny>>,
        heading: Option<&Bound<'_, PyAny>>,
        turn_rate: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let position = pair_or(position, "position", (0.0, 0.0))?;
        let velocity = pair_or(velocity, "velocity", (0.0, 0.0))?;
        let heading = real_or(heading, "heading", 0.0)?;
        let turn_rate = real_or(turn_rate, "turn_rate", 0.0)?;
        let inner = TargetMotion::new(
            Vec2::new(position.0, position.1),
            Vec2::new(velocity.0, velocity.1),
            heading,
            turn_rate,
        )
        .map_err(|e| core_error(e, &[]))?;
        Ok(Self { inner })
    }
    /// The exact state of the frame at time `t` (s).
    fn state_at(&self, t: &Bound<'_, PyAny>) -> PyResult<PyFrameState> {
        let f = self.inner.state_at(finite_real(t, "t")?);
        Ok(PyFrameState {
            position: tuple(&f.position),
            velocity: tuple(&f.velocity),
            acceleration: tuple(&f.acceleration),
            heading: f.heading,
            turn_rate: f.turn_rate,
        })
    }
    /// `η_T(0)`, m.
    #[getter]
    fn position(&self) -> (f64, f64) {
        tuple(&self.inner.position)
    }
    /// `v_T(0)`, m/s.
    #[getter]
    fn velocity(&self) -> (f64, f64) {
        tuple(&self.inner.velocity)
    }
    /// `ψ_T(0)`, rad.
    #[getter]
    fn heading(&self) -> f64 {
        self.inner.heading
    }
    /// `ω_T`, rad/s.
    #[getter]
    fn turn_rate(&self) -> f64 {
        self.inner.turn_rate
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        value::repr(slf.as_any())
    }
    /// The arguments that rebuild it (pickling, `copy`), defaults left out.
    fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> PyResult<NewArgs<'py>> {
        let t = &self.inner;
        let zero = (0.0, 0.0);
        let kw = value::kwargs(
            py,
            &[
                ("position", value::unless(py, tuple(&t.position), &zero)?),
                ("velocity", value::unless(py, tuple(&t.velocity), &zero)?),
                ("heading", value::unless(py, t.heading, &0.0)?),
                ("turn_rate", value::unless(py, t.turn_rate, &0.0)?),
            ],
        )?;
        Ok((PyTuple::empty(py), kw))
    }
}

/// The target frame at one instant (from `Target.state_at`).
#[pyclass(name = "FrameState", module = "gvf", frozen, get_all)]
pub(crate) struct PyFrameState {
    /// `η_T`, m.
    position: (f64, f64),
    /// `v_T`, m/s.
    velocity: (f64, f64),
    /// `v̇_T`, m/s².
    acceleration: (f64, f64),
    /// `ψ_T`, rad.
    heading: f64,
    /// `ω_T`, rad/s.
    turn_rate: f64,
}

#[pymethods]
impl PyFrameState {
    fn __repr__(&self) -> String {
        format!(
            "FrameState(position={:?}, velocity={:?}, acceleration={:?}, heading={:?}, turn_rate={:?})",
            self.position, self.velocity, self.acceleration, self.heading, self.turn_rate
        )
    }
}

/// A circular obstacle: centre `c(0)` (m) moving at constant `velocity` (m/s), reactive radius
/// `R1` > repulsive radius `R2` > 0 (m), circulation `"ccw"` (the paper's), `"cw"` or `"auto"`
/// (chosen per encounter), and optionally its own `k_o1`, `k_o2` (else the guidance's).
#[pyclass(name = "Obstacle", module = "gvf", frozen, eq, from_py_object)]
#[derive(Clone, PartialEq)]
pub(crate) struct PyObstacle {
    /// Without its own gains: they are resolved against the guidance's gains.
    inner: Obstacle<f64>,
    /// Own `k_o1`, if given.
    #[pyo3(get)]
    k_o1: Option<f64>,
    /// Own `k_o2`, if given.
    #[pyo3(get)]
    k_o2: Option<f64>,
}

impl PyObstacle {
    /// The core obstacle, missing gains taken from `gains`.
    pub(crate) fn resolve(&self, gains: &Gains<f64>) -> PyResult<Obstacle<f64>> {
        if self.k_o1.is_none() && self.k_o2.is_none() {
            return Ok(self.inner);
        }
        self.inner
            .with_gains(
                self.k_o1.unwrap_or(gains.k_o1),
                self.k_o2.unwrap_or(gains.k_o2),
            )
            .map_err(|e| core_error(e, &[]))
    }
    pub(crate) fn from_core(o: &Obstacle<f64>) -> Self {
        let g = o.gains();
        let mut inner =
            Obstacle::new(o.center(), o.reactive_radius(), o.repulsive_radius()).unwrap_or(*o);
        inner = inner
            .with_velocity(o.velocity())
            .unwrap_or(inner)
            .with_circulation(o.circulation());
        Self {
            inner,
            k_o1: g.map(|g| g.0),
            k_o2: g.map(|g| g.1),
        }
    }
}

#[pymethods]
impl PyObstacle {
    #[new]
    #[pyo3(signature = (center, reactive_radius, repulsive_radius, velocity = None, circulation = None, k_o1 = None, k_o2 = None), text_signature = "(center, reactive_radius, repulsive_radius, velocity=(0.0, 0.0), circulation='ccw', k_o1=None, k_o2=None)")]
    fn new(
        center: &Bound<'_, PyAny>,
        reactive_radius: &Bound<'_, PyAny>,
        repulsive_radius: &Bound<'_, PyAny>,
        velocity: Option<&Bound<'_, PyAny>>,
        circulation: Option<&Bound<'_, PyAny>>,
        k_o1: Option<&Bound<'_, PyAny>>,
        k_o2: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let center = pair(center, "center")?;
        let reactive_radius = real(reactive_radius, "reactive_radius")?;
        let repulsive_radius = real(repulsive_radius, "repulsive_radius")?;
        let velocity = pair_or(velocity, "velocity", (0.0, 0.0))?;
        let circulation =
            circulation.map_or(Ok("ccw".to_string()), |c| string(c, "circulation"))?;
        let circulation: &str = &circulation;
        let k_o1 = real_opt(k_o1, "k_o1")?;
        let k_o2 = real_opt(k_o2, "k_o2")?;
        let circ = Circulation::ALL
            .into_iter()
            .find(|c| c.as_str() == circulation)
            .ok_or_else(|| {
                value_error(
                    "circulation",
                    format!("must be \"ccw\", \"cw\", \"auto\" or \"hybrid\", got {circulation:?}"),
                )
            })?;
        let inner = Obstacle::new(
            Vec2::new(center.0, center.1),
            reactive_radius,
            repulsive_radius,
        )
        .and_then(|o| o.with_velocity(Vec2::new(velocity.0, velocity.1)))
        .map_err(|e| core_error(e, &[]))?
        .with_circulation(circ);
        // Validate the gains now (the missing one with a harmless value).
        if k_o1.is_some() || k_o2.is_some() {
            inner
                .with_gains(k_o1.unwrap_or(0.0), k_o2.unwrap_or(1.0))
                .map_err(|e| core_error(e, &[]))?;
        }
        Ok(Self { inner, k_o1, k_o2 })
    }
    /// `c(0)`, m.
    #[getter]
    fn center(&self) -> (f64, f64) {
        tuple(&self.inner.center())
    }
    /// `c(t) = c(0) + v t`, m.
    fn center_at(&self, t: &Bound<'_, PyAny>) -> PyResult<(f64, f64)> {
        Ok(tuple(&self.inner.center_at(finite_real(t, "t")?)))
    }
    /// `v`, m/s.
    #[getter]
    fn velocity(&self) -> (f64, f64) {
        tuple(&self.inner.velocity())
    }
    /// `R1`, m.
    #[getter]
    fn reactive_radius(&self) -> f64 {
        self.inner.reactive_radius()
    }
    /// `R2`, m.
    #[getter]
    fn repulsive_radius(&self) -> f64 {
        self.inner.repulsive_radius()
    }
    /// `"ccw"`, `"cw"` or `"auto"`.
    #[getter]
    fn circulation(&self) -> &'static str {
        self.inner.circulation().as_str()
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        value::repr(slf.as_any())
    }
    /// The arguments that rebuild it (pickling, `copy`), defaults left out.
    fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> PyResult<NewArgs<'py>> {
        let o = &self.inner;
        let args = (
            tuple(&o.center()),
            o.reactive_radius(),
            o.repulsive_radius(),
        )
            .into_pyobject(py)?;
        let kw = value::kwargs(
            py,
            &[
                (
                    "velocity",
                    value::unless(py, tuple(&o.velocity()), &(0.0, 0.0))?,
                ),
                (
                    "circulation",
                    value::unless(py, o.circulation().as_str(), &"ccw")?,
                ),
                ("k_o1", value::unless(py, self.k_o1, &None)?),
                ("k_o2", value::unless(py, self.k_o2, &None)?),
            ],
        )?;
        Ok((args, kw))
    }
}

/// The gains: `k_p1` (path field convergence, ≥ 0), `k_p2` (heading-error decay, 1/s, > 0),
/// `k_o1` (avoidance field convergence, 1/m², ≥ 0), `k_o2` (1/s, > 0). Defaults: the paper's
/// case 2.
#[pyclass(name = "Gains", module = "gvf", frozen, eq, from_py_object)]
#[derive(Clone, Default, PartialEq)]
pub(crate) struct PyGains {
    pub(crate) inner: Gains<f64>,
}

#[pymethods]
impl PyGains {
    #[new]
    #[pyo3(signature = (k_p1 = None, k_p2 = None, k_o1 = None, k_o2 = None), text_signature = "(k_p1=0.1, k_p2=1.0, k_o1=0.1, k_o2=1.0)")]
    fn new(
        k_p1: Option<&Bound<'_, PyAny>>,
        k_p2: Option<&Bound<'_, PyAny>>,
        k_o1: Option<&Bound<'_, PyAny>>,
        k_o2: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let d = Gains::default();
        let (k_p1, k_p2) = (
            real_or(k_p1, "k_p1", d.k_p1)?,
            real_or(k_p2, "k_p2", d.k_p2)?,
        );
        let (k_o1, k_o2) = (
            real_or(k_o1, "k_o1", d.k_o1)?,
            real_or(k_o2, "k_o2", d.k_o2)?,
        );
        Ok(Self {
            inner: Gains::new(k_p1, k_p2, k_o1, k_o2).map_err(|e| core_error(e, &[]))?,
        })
    }
    /// `k_p1`.
    #[getter]
    fn k_p1(&self) -> f64 {
        self.inner.k_p1
    }
    /// `k_p2`, 1/s.
    #[getter]
    fn k_p2(&self) -> f64 {
        self.inner.k_p2
    }
    /// `k_o1`, 1/m².
    #[getter]
    fn k_o1(&self) -> f64 {
        self.inner.k_o1
    }
    /// `k_o2`, 1/s.
    #[getter]
    fn k_o2(&self) -> f64 {
        self.inner.k_o2
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        value::repr(slf.as_any())
    }
    /// The arguments that rebuild it (pickling, `copy`), defaults left out.
    fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> PyResult<NewArgs<'py>> {
        let (g, d) = (&self.inner, &Gains::default());
        let kw = value::kwargs(
            py,
            &[
                ("k_p1", value::unless(py, g.k_p1, &d.k_p1)?),
                ("k_p2", value::unless(py, g.k_p2, &d.k_p2)?),
                ("k_o1", value::unless(py, g.k_o1, &d.k_o1)?),
                ("k_o2", value::unless(py, g.k_o2, &d.k_o2)?),
            ],
        )?;
        Ok((PyTuple::empty(py), kw))
    }
}

/// The bump constants `l_p`, `l_o` (m², > 0) of the blending (27)–(29). Defaults: the paper's.
#[pyclass(name = "Blend", module = "gvf", frozen, eq, from_py_object)]
#[derive(Clone, Default, PartialEq)]
pub(crate) struct PyBlend {
    pub(crate) inner: Blend<f64>,
}

#[pymethods]
impl PyBlend {
    #[new]
    #[pyo3(signature = (l_p = None, l_o = None), text_signature = "(l_p=100.0, l_o=1.0)")]
    fn new(l_p: Option<&Bound<'_, PyAny>>, l_o: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let d = Blend::default();
        let (l_p, l_o) = (real_or(l_p, "l_p", d.l_p)?, real_or(l_o, "l_o", d.l_o)?);
        Ok(Self {
            inner: Blend::new(l_p, l_o).map_err(|e| core_error(e, &[]))?,
        })
    }
    /// `l_p`, m².
    #[getter]
    fn l_p(&self) -> f64 {
        self.inner.l_p
    }
    /// `l_o`, m².
    #[getter]
    fn l_o(&self) -> f64 {
        self.inner.l_o
    }
    /// The path weight `S_p` (28) for `phi_o` and the repulsive level `c = R2² − R1²`.
    fn path_weight(&self, phi_o: &Bound<'_, PyAny>, c: &Bound<'_, PyAny>) -> PyResult<f64> {
        let (phi_o, c) = (finite_real(phi_o, "phi_o")?, finite_real(c, "c")?);
        Ok(self.inner.path_weight(phi_o, c))
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        value::repr(slf.as_any())
    }
    /// The arguments that rebuild it (pickling, `copy`), defaults left out.
    fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> PyResult<NewArgs<'py>> {
        let (b, d) = (&self.inner, &Blend::default());
        let kw = value::kwargs(
            py,
            &[
                ("l_p", value::unless(py, b.l_p, &d.l_p)?),
                ("l_o", value::unless(py, b.l_o, &d.l_o)?),
            ],
        )?;
        Ok((PyTuple::empty(py), kw))
    }
}
