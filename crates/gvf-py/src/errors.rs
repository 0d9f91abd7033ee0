//! Rust errors as Python exceptions that name the parameter.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyBytes, PyFloat, PyInt, PyString};

pyo3::create_exception!(
    gvf,
    ScenarioError,
    PyValueError,
    "A scenario that cannot be read or run; the message starts with the key, e.g. `obstacles[1].repulsive_radius: ...`."
);

/// A core error as `ValueError("parameter: problem")`: the parameter is the error's own
/// (`GvfError::parameter`), renamed where the Python name differs from the core's (`renames`:
/// `(core, python)`) and without its table (`target.position` is the `position` of
/// `gvf.Target`).
pub(crate) fn core_error(e: gvf_core::GvfError, renames: &[(&str, &str)]) -> PyErr {
    let core = e.parameter();
    let name = core.rsplit('.').next().unwrap_or(core);
    let name = renames
        .iter()
        .find(|(c, _)| *c == name)
        .map_or(name, |(_, p)| p);
    value_error(name, e.problem())
}

/// `ValueError("name: message")`.
pub(crate) fn value_error(name: &str, message: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(format!("{name}: {message}"))
}

/// Checks that `x` is finite, naming `name` if not.
pub(crate) fn finite(name: &str, x: f64) -> Result<f64, PyErr> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(value_error(name, "must be a finite number"))
    }
}

/// A scenario error as `gvf.ScenarioError` (a `ValueError`).
pub(crate) fn scenario_error(e: &gvf_sim::ScenarioError) -> PyErr {
    ScenarioError::new_err(e.to_string())
}

/// `TypeError("name: expected what, got TYPE")`, `TYPE` the name of `o`'s type.
pub(crate) fn type_error(name: &str, what: &str, o: &Bound<'_, PyAny>) -> PyErr {
    let got = o
        .get_type()
        .name()
        .map_or_else(|_| "?".to_string(), |n| n.to_string());
    PyTypeError::new_err(format!("{name}: expected {what}, got {got}"))
}

/// Whether `o` is a complex number that is not a real one (`numbers.Complex` but not
/// `numbers.Real`: NumPy's complex scalars, whose `__float__` drops the imaginary part).
fn complex(o: &Bound<'_, PyAny>) -> PyResult<bool> {
    if o.is_exact_instance_of::<PyFloat>() || o.is_exact_instance_of::<PyInt>() {
        return Ok(false);
    }
    let numbers = o.py().import("numbers")?;
    Ok(
        o.is_instance(&numbers.getattr("Complex")?)?
            && !o.is_instance(&numbers.getattr("Real")?)?,
    )
}

/// A real number (int, float, NumPy scalar, anything with `__float__` but str, bytes, bool and
/// complex numbers): `TypeError("name: ...")` otherwise. Not checked for finiteness.
pub(crate) fn real(o: &Bound<'_, PyAny>, name: &str) -> PyResult<f64> {
    if o.is_instance_of::<PyString>()
        || o.is_instance_of::<PyBytes>()
        || o.is_instance_of::<PyBool>()
        || o.is_none()
        || complex(o)?
    {
        return Err(type_error(name, "a real number", o));
    }
    o.extract::<f64>()
        .map_err(|_| type_error(name, "a real number", o))
}

/// A finite real number: [`real`], then [`finite`].
pub(crate) fn finite_real(o: &Bound<'_, PyAny>, name: &str) -> PyResult<f64> {
    finite(name, real(o, name)?)
}

/// A vehicle state: position `(x, y)` (m) and heading `psi` (rad), each a finite real number.
pub(crate) fn state(
    x: &Bound<'_, PyAny>,
    y: &Bound<'_, PyAny>,
    psi: &Bound<'_, PyAny>,
) -> PyResult<gvf_core::VehicleState<f64>> {
    Ok(gvf_core::VehicleState {
        position: gvf_core::Vec2::new(finite_real(x, "x")?, finite_real(y, "y")?),
        heading: finite_real(psi, "psi")?,
    })
}

// The optional arguments below are PyO3's: `None` from Python arrives as `None`, absent.

/// `real` or `default` when absent.
pub(crate) fn real_or(o: Option<&Bound<'_, PyAny>>, name: &str, default: f64) -> PyResult<f64> {
    o.map_or(Ok(default), |o| real(o, name))
}

/// An optional real number.
pub(crate) fn real_opt(o: Option<&Bound<'_, PyAny>>, name: &str) -> PyResult<Option<f64>> {
    o.map(|o| real(o, name)).transpose()
}

/// A pair of real numbers `(x, y)` from any sequence of two (tuple, list) or a NumPy array of
/// shape `(2,)`.
pub(crate) fn pair(o: &Bound<'_, PyAny>, name: &str) -> PyResult<(f64, f64)> {
    let bad = || type_error(name, "a pair of real numbers (x, y)", o);
    if o.is_instance_of::<PyString>() || o.is_instance_of::<PyBytes>() {
        return Err(bad());
    }
    if let Ok(seq) = o.cast::<pyo3::types::PySequence>() {
        let n = seq.len().map_err(|_| bad())?;
        if n != 2 {
            return Err(value_error(
                name,
                format!("expected a pair of real numbers (x, y), got {n} values"),
            ));
        }
        return Ok((
            real(&seq.get_item(0)?, &format!("{name}[0]"))?,
            real(&seq.get_item(1)?, &format!("{name}[1]"))?,
        ));
    }
    if !o.hasattr("__array__")? {
        return Err(bad());
    }
    let a = crate::arrays::float_array(name, o)?;
    let v = a.as_array();
    if v.shape() != [2] {
        return Err(value_error(
            name,
            format!(
                "expected a pair of real numbers (x, y), got an array of shape {}",
                crate::arrays::shape_text(v.shape())
            ),
        ));
    }
    Ok((v[0], v[1]))
}

/// `pair` or `default` when absent.
pub(crate) fn pair_or(
    o: Option<&Bound<'_, PyAny>>,
    name: &str,
    default: (f64, f64),
) -> PyResult<(f64, f64)> {
    o.map_or(Ok(default), |o| pair(o, name))
}

/// An int (not bool), range-checked into `i64`.
pub(crate) fn int(o: &Bound<'_, PyAny>, name: &str) -> PyResult<i64> {
    if !o.is_instance_of::<PyInt>() || o.is_instance_of::<PyBool>() {
        return Err(type_error(name, "an int", o));
    }
    o.extract::<i64>()
        .map_err(|_| value_error(name, "out of range"))
}

/// A thread count: an int of at least 1, or absent (the default).
pub(crate) fn threads(o: Option<&Bound<'_, PyAny>>) -> PyResult<Option<usize>> {
    let at_least_1 = |t| {
        usize::try_from(int(t, "threads")?)
            .ok()
            .filter(|&n| n >= 1)
            .ok_or_else(|| value_error("threads", "must be at least 1"))
    };
    o.map(at_least_1).transpose()
}

/// The items of a sequence (a str is not one here), or `TypeError("name: expected what, ...")`.
pub(crate) fn sequence<'py>(
    o: &Bound<'py, PyAny>,
    name: &str,
    what: &str,
) -> PyResult<Vec<Bound<'py, PyAny>>> {
    if o.is_instance_of::<PyString>() {
        return Err(type_error(name, what, o));
    }
    let seq = o
        .cast::<pyo3::types::PySequence>()
        .map_err(|_| type_error(name, what, o))?;
    (0..seq.len()?).map(|i| seq.get_item(i)).collect()
}

/// `o` as a `T` pyclass instance, or `TypeError("name: expected gvf.What, got ...")`.
pub(crate) fn instance<'a, 'py, T: pyo3::PyTypeInfo>(
    o: &'a Bound<'py, PyAny>,
    name: &str,
    what: &str,
) -> PyResult<&'a Bound<'py, T>> {
    o.cast::<T>().map_err(|_| type_error(name, what, o))
}

/// A `str`.
pub(crate) fn string(o: &Bound<'_, PyAny>, name: &str) -> PyResult<String> {
    o.cast::<PyString>()
        .map_err(|_| type_error(name, "a str", o))?
        .to_cow()
        .map(std::borrow::Cow::into_owned)
}
