//! The path classes: `gvf.Path` (the base, with `eval`) and its built-in and formula kinds.

use std::collections::BTreeMap;
use std::f64::consts::TAU;

use gvf_core::{Circle, Ellipse, LevelSet, Line, Placed, Shape, Sinusoid, Vec2};
use gvf_expr::{ExprError, ExprPath};
use gvf_sim::SimPath;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::value::{self, NewArgs};

use crate::arrays::{at, broadcast, filled, float_array, to_array};
use crate::errors::{
    core_error, finite, pair_or, real, real_opt, real_or, string, type_error, value_error,
};

fn expr_params(params: Option<&Bound<'_, PyAny>>) -> PyResult<BTreeMap<String, f64>> {
    let mut out = BTreeMap::new();
    let Some(params) = params else {
        return Ok(out);
    };
    let d = params
        .cast::<pyo3::types::PyDict>()
        .map_err(|_| type_error("params", "a dict of name: number", params))?;
    for (k, v) in d.iter() {
        let k = string(&k, "params (a key)")?;
        let v = real(&v, &format!("params[{k:?}]"))?;
        out.insert(k, v);
    }
    Ok(out)
}

/// The base class of every path: a C² level-set function `φ(p)` (target-frame coordinates, m)
/// whose zero set is the path, placed by `offset` (m) and `rotation` (rad).
#[pyclass(name = "Path", module = "gvf", subclass, frozen)]
pub(crate) struct PyPath {
    pub(crate) path: SimPath,
    /// Offset of the shape's origin in the target frame, m.
    #[pyo3(get)]
    offset: (f64, f64),
    /// Rotation of the shape's axes in the target frame, rad.
    #[pyo3(get)]
    rotation: f64,
}

impl PyPath {
    /// A kind's initializer: `shape` placed by `offset` and `rotation` (absent: none), with
    /// the kind's own fields `kind`.
    fn kind<L, K: pyo3::PyClass<BaseType = Self>>(
        shape: L,
        wrap: fn(Placed<L, f64>) -> SimPath,
        offset: Option<&Bound<'_, PyAny>>,
        rotation: Option<&Bound<'_, PyAny>>,
        kind: K,
    ) -> PyResult<PyClassInitializer<K>> {
        let offset = pair_or(offset, "offset", (0.0, 0.0))?;
        let rotation = real_or(rotation, "rotation", 0.0)?;
        let placed = Placed::new(shape, Vec2::new(offset.0, offset.1), rotation)
            .map_err(|e| core_error(e, &[]))?;
        let path = wrap(placed);
        Ok(PyClassInitializer::from(Self {
            path,
            offset,
            rotation,
        })
        .add_subclass(kind))
    }

    /// A kind's `__getnewargs_ex__`: `args`, its keyword arguments `kw`, then `offset` and
    /// `rotation`, defaults left out.
    fn new_args<'py>(
        slf: &Bound<'py, Self>,
        args: Bound<'py, PyTuple>,
        kw: &[(&str, Option<Bound<'py, PyAny>>)],
    ) -> PyResult<NewArgs<'py>> {
        let (py, me) = (slf.py(), slf.get());
        let mut items = kw.to_vec();
        items.push(("offset", value::unless(py, me.offset, &(0.0, 0.0))?));
        items.push(("rotation", value::unless(py, me.rotation, &0.0)?));
        Ok((args, value::kwargs(py, &items)?))
    }
}

#[pymethods]
impl PyPath {
    /// `(φ, ∇φ, ∇²φ)` at target-frame point(s) `(x, y)` (m).
    ///
    /// Scalars give `(float, ndarray (2,), ndarray (2, 2))`; arrays (broadcast together) give
    /// `φ` of their shape `S`, `∇φ` of shape `S + (2,)` and `∇²φ` of shape `S + (2, 2)`.
    fn eval<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        y: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let arrays = [float_array("x", x)?, float_array("y", y)?];
        // Inputs are not checked for finiteness here: φ of a non-finite point is NaN, not an
        // error; but the values must be copied in logical order and the outputs must fit.
        let b = broadcast(&["x", "y"], &arrays, 7 * size_of::<f64>())?;
        let (xs, ys, n) = (&b.data[0], &b.data[1], b.len);
        let path = &self.path;
        let (mut phi, mut grad, mut hess) =
            (filled(n, 0.0)?, filled(2 * n, 0.0)?, filled(4 * n, 0.0)?);
        py.detach(|| {
            for i in 0..n {
                let e = path.eval(&Vec2::new(at(xs, i), at(ys, i)));
                phi[i] = e.value;
                grad[2 * i..2 * i + 2].copy_from_slice(e.gradient.as_slice());
                // Row-major, as NumPy's (2, 2) (the matrix is symmetric anyway).
                hess[4 * i..4 * i + 4].copy_from_slice(e.hessian.transpose().as_slice());
            }
        });
        // Scalars broadcast to the shape `()`: then φ is a float, ∇φ (2,) and ∇²φ (2, 2).
        let mut gs = b.shape.clone();
        gs.push(2);
        let mut hs = gs.clone();
        hs.push(2);
        let phi = if b.shape.is_empty() {
            phi[0].into_pyobject(py)?.into_any()
        } else {
            to_array(py, phi, &b.shape)?.into_any()
        };
        PyTuple::new(
            py,
            [
                phi,
                to_array(py, grad, &gs)?.into_any(),
                to_array(py, hess, &hs)?.into_any(),
            ],
        )
    }

    // Every kind's, from its `__getnewargs_ex__`.
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        value::repr(slf.as_any())
    }
    fn __eq__(slf: &Bound<'_, Self>, other: &Bound<'_, Self>) -> PyResult<bool> {
        value::eq(slf.as_any(), other.as_any())
    }
}

/// A straight line through `point` (m) with direction angle `angle` (rad):
/// `φ = −sin θ (x − x₀) + cos θ (y − y₀)`, the signed distance (m). With direction `+1` the
/// field travels it against its angle.
#[pyclass(name = "Line", module = "gvf", extends = PyPath, frozen)]
pub(crate) struct PyLine {
    /// A point on the line, m.
    #[pyo3(get)]
    point: (f64, f64),
    /// Direction angle, rad.
    #[pyo3(get)]
    angle: f64,
}

#[pymethods]
impl PyLine {
    #[new]
    #[pyo3(signature = (point = None, angle = None, *, offset = None, rotation = None), text_signature = "(point=(0.0, 0.0), angle=0.0, *, offset=(0.0, 0.0), rotation=0.0)")]
    fn new(
        point: Option<&Bound<'_, PyAny>>,
        angle: Option<&Bound<'_, PyAny>>,
        offset: Option<&Bound<'_, PyAny>>,
        rotation: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let point = pair_or(point, "point", (0.0, 0.0))?;
        let angle = real_or(angle, "angle", 0.0)?;
        let line = Line::new(Vec2::new(point.0, point.1), angle).map_err(|e| core_error(e, &[]))?;
        let kind = Self { point, angle };
        PyPath::kind(Shape::Line(line), SimPath::Builtin, offset, rotation, kind)
    }
    /// The arguments that rebuild it (pickling, `copy`), defaults left out.
    fn __getnewargs_ex__<'py>(slf: &Bound<'py, Self>) -> PyResult<NewArgs<'py>> {
        let (py, me) = (slf.py(), slf.get());
        let kw = [
            ("point", value::unless(py, me.point, &(0.0, 0.0))?),
            ("angle", value::unless(py, me.angle, &0.0)?),
        ];
        PyPath::new_args(slf.as_super(), PyTuple::empty(py), &kw)
    }
}

/// A circle of radius `radius` (m) about the shape origin: `φ = x² + y² − r²` (m²), the paper's
/// case-2 path. Direction `+1` circulates counter-clockwise.
#[pyclass(name = "Circle", module = "gvf", extends = PyPath, frozen)]
pub(crate) struct PyCircle {
    /// Radius, m.
    #[pyo3(get)]
    radius: f64,
}

#[pymethods]
impl PyCircle {
    #[new]
    #[pyo3(signature = (radius, *, offset = None, rotation = None), text_signature = "(radius, *, offset=(0.0, 0.0), rotation=0.0)")]
    fn new(
        radius: &Bound<'_, PyAny>,
        offset: Option<&Bound<'_, PyAny>>,
        rotation: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let radius = real(radius, "radius")?;
        let c = Circle::new(radius).map_err(|e| core_error(e, &[]))?;
        PyPath::kind(
            Shape::Circle(c),
            SimPath::Builtin,
            offset,
            rotation,
            Self { radius },
        )
    }
    /// The arguments that rebuild it (pickling, `copy`), defaults left out.
    fn __getnewargs_ex__<'py>(slf: &Bound<'py, Self>) -> PyResult<NewArgs<'py>> {
        let args = (slf.get().radius,).into_pyobject(slf.py())?;
        PyPath::new_args(slf.as_super(), args, &[])
    }
}

/// An ellipse with semi-axes `a` (along x) and `b` (along y), m:
/// `φ = (b/a) x² + (a/b) y² − a b` (m²; equals the circle's `φ` when `a = b`).
#[pyclass(name = "Ellipse", module = "gvf", extends = PyPath, frozen)]
pub(crate) struct PyEllipse {
    /// Semi-axis along x, m.
    #[pyo3(get)]
    a: f64,
    /// Semi-axis along y, m.
    #[pyo3(get)]
    b: f64,
}

#[pymethods]
impl PyEllipse {
    #[new]
    #[pyo3(signature = (a, b, *, offset = None, rotation = None), text_signature = "(a, b, *, offset=(0.0, 0.0), rotation=0.0)")]
    fn new(
        a: &Bound<'_, PyAny>,
        b: &Bound<'_, PyAny>,
        offset: Option<&Bound<'_, PyAny>>,
        rotation: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let (a, b) = (real(a, "a")?, real(b, "b")?);
        let e = Ellipse::new(a, b)
            .map_err(|e| core_error(e, &[("semi_major", "a"), ("semi_minor", "b")]))?;
        PyPath::kind(
            Shape::Ellipse(e),
            SimPath::Builtin,
            offset,
            rotation,
            Self { a, b },
        )
    }
    /// The arguments that rebuild it (pickling, `copy`), defaults left out.
    fn __getnewargs_ex__<'py>(slf: &Bound<'py, Self>) -> PyResult<NewArgs<'py>> {
        let me = slf.get();
        PyPath::new_args(slf.as_super(), (me.a, me.b).into_pyobject(slf.py())?, &[])
    }
}

/// A sinusoid along x: `φ = y − A sin(k x + ϕ)` (m), the paper's case-1 path (`A = 20`,
/// wavelength 25 m). Give exactly one of `wavenumber` (rad/m) and `wavelength` (m, `k = 2π/λ`).
#[pyclass(name = "Sinusoid", module = "gvf", extends = PyPath, frozen)]
pub(crate) struct PySinusoid {
    /// Amplitude `A`, m.
    #[pyo3(get)]
    amplitude: f64,
    /// Wavenumber `k`, rad/m.
    #[pyo3(get)]
    wavenumber: f64,
    /// Phase `ϕ`, rad.
    #[pyo3(get)]
    phase: f64,
}

#[pymethods]
impl PySinusoid {
    #[new]
    #[pyo3(signature = (amplitude, wavenumber = None, wavelength = None, phase = None, *, offset = None, rotation = None), text_signature = "(amplitude, wavenumber=None, wavelength=None, phase=0.0, *, offset=(0.0, 0.0), rotation=0.0)")]
    fn new(
        amplitude: &Bound<'_, PyAny>,
        wavenumber: Option<&Bound<'_, PyAny>>,
        wavelength: Option<&Bound<'_, PyAny>>,
        phase: Option<&Bound<'_, PyAny>>,
        offset: Option<&Bound<'_, PyAny>>,
        rotation: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let amplitude = real(amplitude, "amplitude")?;
        let wavenumber = real_opt(wavenumber, "wavenumber")?;
        let wavelength = real_opt(wavelength, "wavelength")?;
        let phase = real_or(phase, "phase", 0.0)?;
        let k = match (wavenumber, wavelength) {
            (Some(k), None) => k,
            (None, Some(l)) => {
                if finite("wavelength", l)? <= 0.0 {
                    return Err(value_error("wavelength", "must be greater than zero"));
                }
                TAU / l
            }
            (Some(_), Some(_)) => {
                return Err(value_error(
                    "wavelength",
                    "give wavelength or wavenumber, not both",
                ));
            }
            (None, None) => return Err(value_error("wavelength", "give wavelength or wavenumber")),
        };
        let s = Sinusoid::new(amplitude, k, phase).map_err(|e| core_error(e, &[]))?;
        let kind = Self {
            amplitude,
            wavenumber: k,
            phase,
        };
        PyPath::kind(Shape::Sinusoid(s), SimPath::Builtin, offset, rotation, kind)
    }
    /// Wavelength `2π/k`, m (infinite when `k = 0`).
    #[getter]
    fn wavelength(&self) -> f64 {
        TAU / self.wavenumber
    }
    /// The arguments that rebuild it (pickling, `copy`), defaults left out.
    fn __getnewargs_ex__<'py>(slf: &Bound<'py, Self>) -> PyResult<NewArgs<'py>> {
        let (py, me) = (slf.py(), slf.get());
        let kw = [
            (
                "wavenumber",
                Some(me.wavenumber.into_pyobject(py)?.into_any()),
            ),
            ("phase", value::unless(py, me.phase, &0.0)?),
        ];
        PyPath::new_args(slf.as_super(), (me.amplitude,).into_pyobject(py)?, &kw)
    }
}

/// A formula path `φ(x, y) = 0`, e.g. `Expr("y - A*sin(2*pi*x/L)", {"A": 20, "L": 25})`, with
/// exact gradient and Hessian (gvf-expr: `+ - * / ^`, `sin cos tan asin acos atan sinh cosh
/// tanh exp ln sqrt atan2 hypot pow`, constants `pi`, `e`).
#[pyclass(name = "Expr", module = "gvf", extends = PyPath, frozen)]
pub(crate) struct PyExpr {
    /// The formula, as given.
    #[pyo3(get)]
    phi: String,
    /// The parameters, by name.
    #[pyo3(get)]
    params: BTreeMap<String, f64>,
}

fn expr_error(e: &ExprError) -> PyErr {
    match e {
        ExprError::InvalidParameter { .. } => value_error("params", e),
        _ => value_error("phi", e),
    }
}

#[pymethods]
impl PyExpr {
    #[new]
    #[pyo3(signature = (phi, params = None, *, offset = None, rotation = None), text_signature = "(phi, params=None, *, offset=(0.0, 0.0), rotation=0.0)")]
    fn new(
        phi: &Bound<'_, PyAny>,
        params: Option<&Bound<'_, PyAny>>,
        offset: Option<&Bound<'_, PyAny>>,
        rotation: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let phi = string(phi, "phi")?;
        let params = expr_params(params)?;
        let expr = ExprPath::with_parameters(&phi, params.clone()).map_err(|e| expr_error(&e))?;
        PyPath::kind(
            expr,
            SimPath::Formula,
            offset,
            rotation,
            Self { phi, params },
        )
    }
    /// The arguments that rebuild it (pickling, `copy`), defaults left out.
    fn __getnewargs_ex__<'py>(slf: &Bound<'py, Self>) -> PyResult<NewArgs<'py>> {
        let (py, me) = (slf.py(), slf.get());
        let args = if me.params.is_empty() {
            (me.phi.as_str(),).into_pyobject(py)?
        } else {
            (me.phi.as_str(), me.params.clone()).into_pyobject(py)?
        };
        PyPath::new_args(slf.as_super(), args, &[])
    }
}

/// A scenario's path as the `gvf.Path` that builds the same level set (a line's angle
/// recovered from its normal).
pub(crate) fn from_sim(py: Python<'_>, p: &SimPath) -> PyResult<Py<PyPath>> {
    let placement = |offset: &Vec2<f64>, rotation: f64| -> PyResult<_> {
        let kw = pyo3::types::PyDict::new(py);
        kw.set_item("offset", (offset.x, offset.y))?;
        kw.set_item("rotation", rotation)?;
        Ok(kw)
    };
    let obj = match p {
        SimPath::Builtin(b) => {
            let kw = placement(&b.offset, b.rotation)?;
            match b.shape {
                Shape::Line(l) => {
                    let (pt, n) = (l.point(), l.normal());
                    kw.set_item("point", (pt.x, pt.y))?;
                    kw.set_item("angle", (-n.x).atan2(n.y))?;
                    py.get_type::<PyLine>().call((), Some(&kw))?
                }
                Shape::Circle(c) => py.get_type::<PyCircle>().call((c.radius(),), Some(&kw))?,
                Shape::Ellipse(e) => py.get_type::<PyEllipse>().call(e.axes(), Some(&kw))?,
                Shape::Sinusoid(s) => {
                    let (a, k, phase) = s.parameters();
                    kw.set_item("wavenumber", k)?;
                    kw.set_item("phase", phase)?;
                    py.get_type::<PySinusoid>().call((a,), Some(&kw))?
                }
            }
        }
        SimPath::Formula(f) => py.get_type::<PyExpr>().call(
            (f.shape.source(), f.shape.parameters().clone()),
            Some(&placement(&f.offset, f.rotation)?),
        )?,
    };
    Ok(obj.cast_into::<PyPath>()?.unbind())
}
