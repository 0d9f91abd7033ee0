//! Rust errors as Python exceptions that name the parameter.

use pyo3::PyErr;
use pyo3::exceptions::PyValueError;

pyo3::create_exception!(
    gvf,
    ScenarioError,
    PyValueError,
    "A scenario that cannot be read or run; the message starts with the key, e.g. `obstacles[1].repulsive_radius: ...`."
);

/// A core error as `ValueError("parameter: problem")`, the parameter renamed where the Python
/// name differs from the core's (`renames`: `(core, python)`) and any table prefix stripped
/// (`target.position` is the `position` of `gvf.Target`).
pub(crate) fn core_error(e: gvf_core::GvfError, renames: &[(&str, &str)]) -> PyErr {
    let text = e.to_string();
    let (param, problem) = text.split_once(": ").unwrap_or(("", text.as_str()));
    let param = param.rsplit('.').next().unwrap_or(param);
    let param = renames.iter().find(|(c, _)| *c == param).map_or(param, |(_, p)| p);
    PyValueError::new_err(format!("{param}: {problem}"))
}

/// `ValueError("name: message")`.
pub(crate) fn value_error(name: &str, message: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(format!("{name}: {message}"))
}

/// Checks that `x` is finite, naming `name` if not.
pub(crate) fn finite(name: &str, x: f64) -> Result<f64, PyErr> {
    if x.is_finite() { Ok(x) } else { Err(value_error(name, "must be a finite number")) }
}

/// Checks that both components of `v` are finite.
pub(crate) fn finite2(name: &str, v: (f64, f64)) -> Result<gvf_core::Vec2<f64>, PyErr> {
    finite(name, v.0)?;
    finite(name, v.1)?;
    Ok(gvf_core::Vec2::new(v.0, v.1))
}

/// A scenario error as `gvf.ScenarioError` (a `ValueError`).
pub(crate) fn scenario_error(e: &gvf_sim::ScenarioError) -> PyErr {
    ScenarioError::new_err(e.to_string())
}
