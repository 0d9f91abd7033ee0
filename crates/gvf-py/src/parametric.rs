//! `gvf.Parametric`: the parametric law of `gvf-core` (feature `parametric`) on a built-in or
//! formula curve, in the plane or in space, on single states and on NumPy batches with `w`.

use std::f64::consts::TAU;

use gvf_core::parametric::paparazzi::Paparazzi;
use gvf_core::parametric::{
    CubicSpline, Curve, Curve3, CurveEval, CurveEval3, Helix, Lissajous, Lissajous3, Paced,
    ParametricEllipse, ParametricGains, ParametricGains3, ParametricGuidance, ParametricGuidance3,
    ParametricLaw, ParametricState, ParametricState3, TiltedEllipse, Trefoil, min_horizontal_speed,
    min_speed,
};
use gvf_core::{TargetMotion, Vec2, Vec3};
use gvf_expr::{ExprCurve, ExprCurve3};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use crate::arrays::{at, broadcast, check_finite, filled, float_array, to_array};
use crate::errors::{
    core_error, finite, instance, int, pair_or, real, real_opt, real_or, sequence, string,
    type_error, value_error,
};
use crate::params::PyTarget;

/// The most waypoints of a `"spline"` here (the core's spline has a fixed capacity).
const MAX_WAYPOINTS: usize = 64;

/// A planar curve of any kind.
struct Plane(Box<dyn Curve<f64> + Send + Sync>);
impl Curve<f64> for Plane {
    #[inline]
    fn eval(&self, w: f64) -> CurveEval<f64> {
        self.0.eval(w)
    }
    fn period(&self) -> Option<f64> {
        self.0.period()
    }
}

/// A curve in space of any kind.
struct Space(Box<dyn Curve3<f64> + Send + Sync>);
impl Curve3<f64> for Space {
    #[inline]
    fn eval(&self, w: f64) -> CurveEval3<f64> {
        self.0.eval(w)
    }
    fn period(&self) -> Option<f64> {
        self.0.period()
    }
}

/// The law: planar or in space.
enum Law {
    Plane(ParametricGuidance<f64, Paced<Plane, f64>>),
    Space(ParametricGuidance3<f64, Paced<Space, f64>>),
}

/// One evaluation, planar or in space (the vertical parts 0 in the plane).
struct Out {
    rate: f64,
    rate_unlimited: f64,
    w_dot: f64,
    climb_rate: f64,
    climb_rate_unlimited: f64,
    point: [f64; 3],
    error: [f64; 3],
    chi: [f64; 4],
    /// `singular`, `infeasible`, `saturated`, `climb_saturated` (`FLAG_COLUMNS`).
    flags: [bool; 4],
}

impl Law {
    fn evaluate(&self, t: f64, p: [f64; 3], psi: f64, w: f64) -> Out {
        match self {
            Self::Plane(g) => {
                let state = ParametricState {
                    vehicle: gvf_core::VehicleState {
                        position: Vec2::new(p[0], p[1]),
                        heading: psi,
                    },
                    w,
                };
                let e = g.evaluate(t, &state);
                let h = &e.terms;
                Out {
                    rate: e.rate,
                    rate_unlimited: e.rate_unlimited,
                    w_dot: e.w_dot,
                    climb_rate: 0.0,
                    climb_rate_unlimited: 0.0,
                    point: [h.point.x, h.point.y, 0.0],
                    error: [h.error.x, h.error.y, 0.0],
                    chi: [h.chi_xy.x, h.chi_xy.y, 0.0, h.chi_w],
                    flags: [h.singular, h.infeasible, e.saturated, false],
                }
            }
            Self::Space(g) => {
                let state = ParametricState3 {
                    vehicle: gvf_core::VehicleState {
                        position: Vec2::new(p[0], p[1]),
                        heading: psi,
                    },
                    z: p[2],
                    w,
                };
                let e = g.evaluate(t, &state);
                let h = &e.terms.horizontal;
                Out {
                    rate: e.rate,
                    rate_unlimited: e.rate_unlimited,
                    w_dot: e.w_dot,
                    climb_rate: e.climb_rate,
                    climb_rate_unlimited: e.climb_rate_unlimited,
                    point: [h.point.x, h.point.y, e.terms.z_point],
                    error: [h.error.x, h.error.y, e.terms.z_error],
                    chi: [h.chi_xy.x, h.chi_xy.y, e.terms.chi_z, h.chi_w],
                    flags: [h.singular, h.infeasible, e.saturated, e.climb_saturated],
                }
            }
        }
    }
}

/// `params[key]`, a real number.
fn number(params: &Bound<'_, PyDict>, key: &str) -> PyResult<f64> {
    let name = format!("params.{key}");
    let v = params
        .get_item(key)?
        .ok_or_else(|| value_error(&name, "missing"))?;
    real(&v, &name)
}

/// `params[key]`, `n` real numbers.
fn numbers<const N: usize>(params: &Bound<'_, PyDict>, key: &str) -> PyResult<[f64; N]> {
    let name = format!("params.{key}");
    let v = params
        .get_item(key)?
        .ok_or_else(|| value_error(&name, "missing"))?;
    let what = format!("a sequence of {N} real numbers");
    let items = sequence(&v, &name, &what)?;
    if items.len() != N {
        return Err(value_error(
            &name,
            format!("expected {N} numbers, got {}", items.len()),
        ));
    }
    let mut out = [0.0; N];
    for (slot, item) in out.iter_mut().zip(&items) {
        *slot = real(item, &name)?;
    }
    Ok(out)
}

/// The core's refusal of a curve parameter, named `params.<name>` (`renames`: the core's name
/// to the caller's).
fn curve_error(e: gvf_core::GvfError, renames: &[(&str, &str)]) -> PyErr {
    let core = e.parameter();
    let name = renames
        .iter()
        .find(|(c, _)| *c == core)
        .map_or(core, |(_, ours)| ours);
    value_error(&format!("params.{name}"), e.problem())
}

/// A curve whose (horizontal) speed reaches 0 or that is not finite over `[0, span]`.
fn regular(least: Option<f64>, what: &str) -> PyResult<()> {
    match least {
        Some(v) if v > 0.0 => Ok(()),
        Some(_) => Err(value_error(
            what,
            "must give a regular curve: its (horizontal) speed |f'(w)| reaches 0",
        )),
        None => Err(value_error(
            what,
            "must give a finite curve: f, f' or f'' is not finite",
        )),
    }
}

/// The built-in curve in space of `kind`.
fn space(kind: &str, params: &Bound<'_, PyDict>) -> PyResult<Space> {
    let v3 = |a: [f64; 3]| Vec3::new(a[0], a[1], a[2]);
    Ok(match kind {
        "helix" => Space(Box::new(
            Helix::new(
                number(params, "radius")?,
                number(params, "altitude")?,
                number(params, "rise")?,
            )
            .map_err(|e| curve_error(e, &[]))?,
        )),
        "ellipse3d" => Space(Box::new(
            TiltedEllipse::new(
                number(params, "radius")?,
                number(params, "z_low")?,
                number(params, "z_high")?,
                number(params, "alpha")?,
            )
            .map_err(|e| curve_error(e, &[]))?,
        )),
        "lissajous3d" => {
            let c = Lissajous3::new(
                v3(numbers(params, "amplitude")?),
                v3(numbers(params, "frequency")?),
                v3(numbers(params, "phase")?),
                number(params, "altitude")?,
            )
            .map_err(|e| curve_error(e, &[]))?;
            let span = c.period().unwrap_or(TAU);
            regular(min_horizontal_speed(&c, 0.0, span, 4096), "params.phase")?;
            Space(Box::new(c))
        }
        _ => {
            return Err(value_error(
                "kind",
                format!("{kind:?} is no curve in space"),
            ));
        }
    })
}

/// A formula curve: `x`, `y` (and `z` in space) in `w`, with the named constants `params`.
fn formula(
    params: &Bound<'_, PyDict>,
    formulas: [Option<String>; 3],
) -> PyResult<Result<Plane, Space>> {
    let mut constants = std::collections::BTreeMap::new();
    for (k, v) in params.iter() {
        let k = string(&k, "params (a key)")?;
        let v = real(&v, &format!("params[{k:?}]"))?;
        constants.insert(k, v);
    }
    let expr = |e: gvf_expr::ExprError| value_error("formula", e);
    let [x, y, z] = formulas;
    let (Some(x), Some(y)) = (x, y) else {
        return Err(value_error(
            "x, y",
            "a formula curve needs x and y (and z in space)",
        ));
    };
    match z {
        None => {
            let c = ExprCurve::with_parameters(&x, &y, constants).map_err(expr)?;
            regular(min_speed(&c, 0.0, TAU, 4096), "x, y")?;
            Ok(Ok(Plane(Box::new(c))))
        }
        Some(z) => {
            let c = ExprCurve3::with_parameters(&x, &y, &z, constants).map_err(expr)?;
            regular(min_horizontal_speed(&c, 0.0, TAU, 4096), "x, y, z")?;
            Ok(Err(Space(Box::new(c))))
        }
    }
}

/// The curve of `kind`: planar or in space.
fn curve(
    kind: &str,
    params: &Bound<'_, PyDict>,
    formulas: [Option<String>; 3],
) -> PyResult<Result<Plane, Space>> {
    let v2 = |a: [f64; 2]| Vec2::new(a[0], a[1]);
    Ok(match kind {
        "trefoil" => Ok(Plane(Box::new(
            Trefoil::new(
                number(params, "radius")?,
                number(params, "amplitude")?,
                number(params, "w1")?,
                number(params, "w2")?,
            )
            .map_err(|e| curve_error(e, &[]))?,
        ))),
        "lissajous" => {
            let c = Lissajous::new(
                v2(numbers(params, "amplitude")?),
                v2(numbers(params, "frequency")?),
                v2(numbers(params, "phase")?),
            )
            .map_err(|e| curve_error(e, &[]))?;
            let span = c.period().unwrap_or(TAU);
            regular(min_speed(&c, 0.0, span, 4096), "params.phase")?;
            Ok(Plane(Box::new(c)))
        }
        "ellipse" => Ok(Plane(Box::new(
            ParametricEllipse::new(number(params, "a")?, number(params, "b")?)
                .map_err(|e| curve_error(e, &[("semi_major", "a"), ("semi_minor", "b")]))?,
        ))),
        "spline" => {
            let name = "params.waypoints";
            let v = params
                .get_item("waypoints")?
                .ok_or_else(|| value_error(name, "missing"))?;
            let items = sequence(&v, name, "a sequence of (x, y) pairs")?;
            let mut pts = Vec::with_capacity(items.len());
            for (i, item) in items.iter().enumerate() {
                let (x, y) = crate::errors::pair(item, &format!("{name}[{i}]"))?;
                pts.push(Vec2::new(x, y));
            }
            Ok(Plane(Box::new(
                CubicSpline::<f64, MAX_WAYPOINTS>::new(&pts).map_err(|e| match e {
                    gvf_core::GvfError::Capacity(_) => value_error(
                        name,
                        format!(
                            "must have 3 to {MAX_WAYPOINTS} waypoints, got {}",
                            pts.len()
                        ),
                    ),
                    e => curve_error(e, &[]),
                })?,
            )))
        }
        "helix" | "ellipse3d" | "lissajous3d" => Err(space(kind, params)?),
        "formula" => formula(params, formulas)?,
        other => {
            return Err(value_error(
                "kind",
                format!(
                    "unknown curve {other:?}: expected \"trefoil\", \"lissajous\", \"ellipse\", \
                     \"spline\", \"helix\", \"ellipse3d\", \"lissajous3d\" or \"formula\""
                ),
            ));
        }
    })
}

/// The law of `law` (`"exact"` or `"paparazzi"` with its `L` and `β`).
fn law_of(
    law: Option<&Bound<'_, PyAny>>,
    paparazzi_l: Option<&Bound<'_, PyAny>>,
    paparazzi_beta: Option<&Bound<'_, PyAny>>,
    direction: i8,
) -> PyResult<ParametricLaw<f64>> {
    let law_name = law.map_or(Ok("exact".to_owned()), |l| string(l, "law"))?;
    let s = f64::from(direction);
    Ok(match law_name.as_str() {
        "exact" => ParametricLaw::Exact,
        "paparazzi" => ParametricLaw::Paparazzi(
            Paparazzi::new(
                real_or(paparazzi_l, "paparazzi_l", 0.1)?,
                real_or(paparazzi_beta, "paparazzi_beta", 0.01)?,
                if s < 0.0 { -1.0 } else { 1.0 },
            )
            .map_err(|e| core_error(e, &[("l", "paparazzi_l"), ("beta", "paparazzi_beta")]))?,
        ),
        other => {
            return Err(value_error(
                "law",
                format!("unknown law {other:?}: expected \"exact\" or \"paparazzi\""),
            ));
        }
    })
}

/// The gains `k`: `dims` of them (default 0.01 each).
fn gains_of(k: Option<&Bound<'_, PyAny>>, dims: usize) -> PyResult<Vec<f64>> {
    let gains: Vec<f64> = match k {
        Some(k) => sequence(k, "k", "a sequence of gains")?
            .iter()
            .map(|v| real(v, "k"))
            .collect::<PyResult<_>>()?,
        None => vec![0.01; dims],
    };
    if gains.len() != dims {
        return Err(value_error(
            "k",
            format!(
                "expected {dims} gains ({}), got {}",
                if dims == 2 {
                    "k_x, k_y"
                } else {
                    "k_x, k_y, k_z"
                },
                gains.len()
            ),
        ));
    }
    Ok(gains)
}

/// A parametric path `p = f(w)` and the singularity-free field's law that flies it
/// (docs/parametric.md), in the plane or in space.
#[pyclass(name = "Parametric", module = "gvf", frozen)]
pub(crate) struct PyParametric {
    law: Law,
    kind: String,
}

#[pymethods]
impl PyParametric {
    #[new]
    #[pyo3(signature = (kind, params = None, *, x = None, y = None, z = None, pace = None, k = None, k_p2 = None, delta = None, k_climb = None, direction = None, law = None, paparazzi_l = None, paparazzi_beta = None, target = None, speed = None, wind = None, max_turn_rate = None, max_climb_rate = None), text_signature = "(kind, params=None, *, x=None, y=None, z=None, pace=1.0, k=None, k_p2=1.0, delta=0.1, k_climb=1.0, direction=1, law='exact', paparazzi_l=0.1, paparazzi_beta=0.01, target=None, speed=1.0, wind=(0.0, 0.0), max_turn_rate=None, max_climb_rate=None)")]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        kind: &Bound<'_, PyAny>,
        params: Option<&Bound<'_, PyAny>>,
        x: Option<&Bound<'_, PyAny>>,
        y: Option<&Bound<'_, PyAny>>,
        z: Option<&Bound<'_, PyAny>>,
        pace: Option<&Bound<'_, PyAny>>,
        k: Option<&Bound<'_, PyAny>>,
        k_p2: Option<&Bound<'_, PyAny>>,
        delta: Option<&Bound<'_, PyAny>>,
        k_climb: Option<&Bound<'_, PyAny>>,
        direction: Option<&Bound<'_, PyAny>>,
        law: Option<&Bound<'_, PyAny>>,
        paparazzi_l: Option<&Bound<'_, PyAny>>,
        paparazzi_beta: Option<&Bound<'_, PyAny>>,
        target: Option<&Bound<'_, PyAny>>,
        speed: Option<&Bound<'_, PyAny>>,
        wind: Option<&Bound<'_, PyAny>>,
        max_turn_rate: Option<&Bound<'_, PyAny>>,
        max_climb_rate: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let kind = string(kind, "kind")?;
        let empty = PyDict::new(py);
        let params = match params {
            Some(p) => p
                .cast::<PyDict>()
                .map_err(|_| type_error("params", "a dict of name: value", p))?
                .clone(),
            None => empty,
        };
        let formula = |o: Option<&Bound<'_, PyAny>>, name: &str| -> PyResult<Option<String>> {
            o.map(|o| string(o, name)).transpose()
        };
        let formulas = [formula(x, "x")?, formula(y, "y")?, formula(z, "z")?];
        if kind != "formula" && formulas.iter().any(Option::is_some) {
            return Err(value_error(
                "x, y, z",
                "are the formulas of kind \"formula\" only",
            ));
        }
        let curve = curve(&kind, &params, formulas)?;
        let pace = real_or(pace, "pace", 1.0)?;
        let k_p2 = real_or(k_p2, "k_p2", 1.0)?;
        let delta = real_or(delta, "delta", 0.1)?;
        let k_climb = real_or(k_climb, "k_climb", 1.0)?;
        let direction = direction.map_or(Ok(1), |d| int(d, "direction"))?;
        let direction =
            i8::try_from(direction).map_err(|_| value_error("direction", "must be +1 or -1"))?;
        let speed = real_or(speed, "speed", 1.0)?;
        let (wx, wy) = pair_or(wind, "wind", (0.0, 0.0))?;
        let wind = Vec2::new(wx, wy);
        let target = match target {
            Some(t) => {
                instance::<PyTarget>(t, "target", "a gvf.Target or None")?
                    .get()
                    .inner
            }
            None => TargetMotion::fixed(),
        };
        let law_kind = law_of(law, paparazzi_l, paparazzi_beta, direction)?;
        let dims = if curve.is_ok() { 2 } else { 3 };
        let gains = gains_of(k, dims)?;
        let renames = [("k_x", "k"), ("k_y", "k"), ("k_z", "k")];
        let g2 = ParametricGains::new(gains[0], gains[1], k_p2, delta)
            .map_err(|e| core_error(e, &renames))?;
        let err = |e| core_error(e, &renames);
        let max_turn_rate = real_opt(max_turn_rate, "max_turn_rate")?;
        let max_climb_rate = real_opt(max_climb_rate, "max_climb_rate")?;
        let law = match curve {
            Ok(plane) => {
                if max_climb_rate.is_some() {
                    return Err(value_error(
                        "max_climb_rate",
                        "applies to curves in space only",
                    ));
                }
                let mut g = ParametricGuidance::new(
                    Paced::new(plane, pace).map_err(|e| value_error("pace", e.problem()))?,
                    target,
                    g2,
                    speed,
                    wind,
                )
                .map_err(err)?
                .with_direction(direction)
                .map_err(err)?
                .with_law(law_kind)
                .map_err(err)?;
                if let Some(r) = max_turn_rate {
                    g = g.with_max_turn_rate(r).map_err(err)?;
                }
                Law::Plane(g)
            }
            Err(space) => {
                let g3 = ParametricGains3::new(g2, gains[2], k_climb).map_err(err)?;
                let mut g = ParametricGuidance3::new(
                    Paced::new(space, pace).map_err(|e| value_error("pace", e.problem()))?,
                    target,
                    g3,
                    speed,
                    wind,
                )
                .map_err(err)?
                .with_direction(direction)
                .map_err(err)?
                .with_law(law_kind)
                .map_err(err)?;
                if let Some(r) = max_turn_rate {
                    g = g.with_max_turn_rate(r).map_err(err)?;
                }
                if let Some(r) = max_climb_rate {
                    g = g.with_max_climb_rate(r).map_err(err)?;
                }
                Law::Space(g)
            }
        };
        Ok(Self { law, kind })
    }

    /// The law at time `t` (s) for position `(x, y)` (m, and altitude `z` for a curve in
    /// space), heading `psi` (rad) and virtual coordinate `w`: a dict of the evaluation.
    #[pyo3(signature = (t, x, y, psi, w, z = None))]
    #[allow(clippy::too_many_arguments)]
    fn course_rate<'py>(
        &self,
        py: Python<'py>,
        t: &Bound<'py, PyAny>,
        x: &Bound<'py, PyAny>,
        y: &Bound<'py, PyAny>,
        psi: &Bound<'py, PyAny>,
        w: &Bound<'py, PyAny>,
        z: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let get = |o: &Bound<'py, PyAny>, name: &str| finite(name, real(o, name)?);
        let z = self.altitude(z.map(|z| get(z, "z")).transpose()?)?;
        let out = self.law.evaluate(
            get(t, "t")?,
            [get(x, "x")?, get(y, "y")?, z],
            get(psi, "psi")?,
            get(w, "w")?,
        );
        let d = PyDict::new(py);
        for (name, v) in [
            ("rate", out.rate),
            ("rate_unlimited", out.rate_unlimited),
            ("w_dot", out.w_dot),
            ("climb_rate", out.climb_rate),
            ("climb_rate_unlimited", out.climb_rate_unlimited),
        ] {
            d.set_item(name, v)?;
        }
        d.set_item("point", PyTuple::new(py, out.point)?)?;
        d.set_item("error", PyTuple::new(py, out.error)?)?;
        d.set_item("chi", PyTuple::new(py, out.chi)?)?;
        for (name, v) in FLAG_COLUMNS.iter().zip(out.flags) {
            d.set_item(name, v)?;
        }
        Ok(d)
    }

    /// The law for many states at once: `t`, `x`, `y`, `psi`, `w` (and `z`) broadcast together
    /// to a shape `S`; a dict of arrays of shape `S`.
    #[pyo3(signature = (t, x, y, psi, w, z = None))]
    #[allow(clippy::too_many_arguments)]
    fn course_rates<'py>(
        &self,
        py: Python<'py>,
        t: &Bound<'py, PyAny>,
        x: &Bound<'py, PyAny>,
        y: &Bound<'py, PyAny>,
        psi: &Bound<'py, PyAny>,
        w: &Bound<'py, PyAny>,
        z: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let space = matches!(self.law, Law::Space(_));
        if space && z.is_none() {
            return Err(value_error("z", "a curve in space needs the altitude z"));
        }
        if !space && z.is_some() {
            return Err(value_error("z", "a planar curve takes no altitude"));
        }
        let zero = 0.0_f64.into_pyobject(py)?.into_any();
        let z = z.unwrap_or(&zero);
        let names = ["t", "x", "y", "psi", "w", "z"];
        let arrays = [
            float_array("t", t)?,
            float_array("x", x)?,
            float_array("y", y)?,
            float_array("psi", psi)?,
            float_array("w", w)?,
            float_array("z", z)?,
        ];
        let b = broadcast(&names, &arrays, 21 * size_of::<f64>())?;
        for (name, d) in names.iter().zip(&b.data) {
            check_finite(name, d, &b.shape)?;
        }
        let n = b.len;
        let mut reals: Vec<Vec<f64>> = (0..REAL_COLUMNS.len())
            .map(|_| filled(n, 0.0))
            .collect::<PyResult<_>>()?;
        let mut flags: Vec<Vec<bool>> = (0..FLAG_COLUMNS.len())
            .map(|_| filled(n, false))
            .collect::<PyResult<_>>()?;
        let d = &b.data;
        py.detach(|| {
            for i in 0..n {
                let o = self.law.evaluate(
                    at(&d[0], i),
                    [at(&d[1], i), at(&d[2], i), at(&d[5], i)],
                    at(&d[3], i),
                    at(&d[4], i),
                );
                let r = [
                    o.rate,
                    o.rate_unlimited,
                    o.w_dot,
                    o.climb_rate,
                    o.climb_rate_unlimited,
                    o.point[0],
                    o.point[1],
                    o.point[2],
                    o.error[0],
                    o.error[1],
                    o.error[2],
                    o.chi[0],
                    o.chi[1],
                    o.chi[2],
                    o.chi[3],
                ];
                for (col, v) in reals.iter_mut().zip(r) {
                    col[i] = v;
                }
                for (col, v) in flags.iter_mut().zip(o.flags) {
                    col[i] = v;
                }
            }
        });
        let out = PyDict::new(py);
        for (name, col) in REAL_COLUMNS.iter().zip(reals) {
            out.set_item(name, to_array(py, col, &b.shape)?)?;
        }
        for (name, col) in FLAG_COLUMNS.iter().zip(flags) {
            out.set_item(name, to_array(py, col, &b.shape)?)?;
        }
        Ok(out)
    }

    /// The curve flown, `f(pace w)`, at `w`: points of shape `S + (2,)` (or `(3,)` in space)
    /// for `w` of shape `S`.
    fn points<'py>(&self, py: Python<'py>, w: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let arrays = [float_array("w", w)?];
        let dims = self.dimension();
        let b = broadcast(&["w"], &arrays, dims * size_of::<f64>())?;
        let mut out = filled(dims * b.len, 0.0)?;
        for i in 0..b.len {
            let w = at(&b.data[0], i);
            let p = match &self.law {
                Law::Plane(g) => {
                    let e = g.curve().eval(w).point;
                    vec![e.x, e.y]
                }
                Law::Space(g) => {
                    let e = g.curve().eval(w).point;
                    vec![e.x, e.y, e.z]
                }
            };
            out[dims * i..dims * (i + 1)].copy_from_slice(&p);
        }
        let mut shape = b.shape.clone();
        shape.push(dims);
        Ok(to_array(py, out, &shape)?.into_any())
    }

    /// The `w` of the curve point nearest to the vehicle at time `t` among `samples + 1` values
    /// evenly spaced in `[start, stop]` (default: one period, or `[0, 2π / |pace|]` for an open
    /// curve); in space by the 3-D distance.
    #[pyo3(signature = (x, y, z = None, *, t = 0.0, start = None, stop = None, samples = 4096))]
    #[allow(clippy::too_many_arguments)]
    fn nearest_w(
        &self,
        x: f64,
        y: f64,
        z: Option<f64>,
        t: f64,
        start: Option<f64>,
        stop: Option<f64>,
        samples: u32,
    ) -> PyResult<f64> {
        let z = self.altitude(z)?;
        for (name, v) in [("x", x), ("y", y), ("z", z), ("t", t)] {
            finite(name, v)?;
        }
        let start = start.unwrap_or(0.0);
        let stop = match stop {
            Some(s) => s,
            None => start + self.period().unwrap_or_else(|| TAU / self.pace().abs()),
        };
        finite("start", start)?;
        finite("stop", stop)?;
        Ok(match &self.law {
            Law::Plane(g) => {
                let p = g.target().state_at(t).to_frame(&Vec2::new(x, y));
                g.nearest_w(&p, start, stop, samples)
            }
            Law::Space(g) => {
                let p = g.target().state_at(t).to_frame(&Vec2::new(x, y));
                g.nearest_w(&Vec3::new(p.x, p.y, z), start, stop, samples)
            }
        })
    }

    /// The curve's kind, as given.
    #[getter]
    fn kind(&self) -> &str {
        &self.kind
    }

    /// 2 for a planar curve, 3 for a curve in space.
    #[getter]
    fn dimension(&self) -> usize {
        match self.law {
            Law::Plane(_) => 2,
            Law::Space(_) => 3,
        }
    }

    /// The period of the curve flown in units of `w`, or `None` (open, or not known).
    #[getter]
    fn period(&self) -> Option<f64> {
        match &self.law {
            Law::Plane(g) => g.curve().period(),
            Law::Space(g) => g.curve().period(),
        }
    }

    fn __repr__(&self) -> String {
        format!(
            "gvf.Parametric({:?}, dimension={})",
            self.kind,
            self.dimension()
        )
    }
}

impl PyParametric {
    fn pace(&self) -> f64 {
        match &self.law {
            Law::Plane(g) => g.curve().pace,
            Law::Space(g) => g.curve().pace,
        }
    }

    /// The altitude a state needs: given for a curve in space, absent in the plane.
    fn altitude(&self, z: Option<f64>) -> PyResult<f64> {
        match (&self.law, z) {
            (Law::Space(_), Some(z)) => Ok(z),
            (Law::Space(_), None) => Err(value_error("z", "a curve in space needs the altitude z")),
            (Law::Plane(_), None) => Ok(0.0),
            (Law::Plane(_), Some(_)) => Err(value_error("z", "a planar curve takes no altitude")),
        }
    }
}

/// The real columns of `course_rates`, in the order `Law::evaluate` fills them.
const REAL_COLUMNS: [&str; 15] = [
    "rate",
    "rate_unlimited",
    "w_dot",
    "climb_rate",
    "climb_rate_unlimited",
    "point_x",
    "point_y",
    "point_z",
    "error_x",
    "error_y",
    "error_z",
    "chi_x",
    "chi_y",
    "chi_z",
    "chi_w",
];
/// Its boolean columns.
const FLAG_COLUMNS: [&str; 4] = ["singular", "infeasible", "saturated", "climb_saturated"];
