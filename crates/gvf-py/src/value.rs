//! Value semantics for the parameter classes, from one source: each class's
//! `__getnewargs_ex__` (the constructor arguments that rebuild it, defaults left out) gives its
//! pickling and copying and its `__repr__` in Python syntax (`Gains(k_p1=0.5)`); and the
//! `__eq__` of the classes that hold Python objects (paths, `Guidance`; the others compare
//! their fields, `#[pyclass(eq)]`).

use pyo3::IntoPyObjectExt;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

/// The constructor arguments of a value: positional ones and keyword ones.
pub(crate) type NewArgs<'py> = (Bound<'py, PyTuple>, Bound<'py, PyDict>);

fn new_args<'py>(o: &Bound<'py, PyAny>) -> PyResult<NewArgs<'py>> {
    o.call_method0("__getnewargs_ex__")?.extract()
}

/// `Name(arg, ..., key=value, ...)`, every argument by its own `repr`.
pub(crate) fn repr(o: &Bound<'_, PyAny>) -> PyResult<String> {
    let (args, kwargs) = new_args(o)?;
    let mut parts = Vec::with_capacity(args.len() + kwargs.len());
    for a in args.iter() {
        parts.push(a.repr()?.to_string());
    }
    for (k, v) in kwargs.iter() {
        parts.push(format!("{}={}", k.str()?, v.repr()?));
    }
    Ok(format!("{}({})", o.get_type().name()?, parts.join(", ")))
}

/// Equal when built from equal arguments (`other` is of the same class: PyO3 answers
/// `NotImplemented` for another type).
pub(crate) fn eq(a: &Bound<'_, PyAny>, b: &Bound<'_, PyAny>) -> PyResult<bool> {
    if !a.get_type().is(b.get_type()) {
        return Ok(false);
    }
    let (x, y) = (new_args(a)?, new_args(b)?);
    Ok(x.0.eq(&y.0)? && x.1.eq(&y.1)?)
}

/// Keyword arguments: `(name, value)` pairs, each kept only when it differs from its default.
pub(crate) fn kwargs<'py>(
    py: Python<'py>,
    items: &[(&str, Option<Bound<'py, PyAny>>)],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in items {
        if let Some(v) = v {
            d.set_item(k, v)?;
        }
    }
    Ok(d)
}

/// `Some(value as Python)` when `value != default`.
pub(crate) fn unless<'py, T: PartialEq + IntoPyObject<'py>>(
    py: Python<'py>,
    value: T,
    default: &T,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    if value == *default {
        return Ok(None);
    }
    Ok(Some(value.into_bound_py_any(py)?))
}
