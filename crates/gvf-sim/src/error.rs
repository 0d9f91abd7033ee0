//! Scenario errors: one line naming the key and the problem.

use gvf_core::GvfError;

/// Largest magnitude accepted for a length, speed, rate or gain: its square (which the laws
/// take) stays finite, `|x| ≤ 10¹⁵⁰ < √f64::MAX`.
pub const MAX_MAGNITUDE: f64 = 1e150;

/// A scenario that cannot be read or run: `key: problem`.
///
/// `key` is the dotted TOML key (`obstacles[1].repulsive_radius`), or the file for I/O errors.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{key}{}{message}", if .key.is_empty() { "" } else { ": " })]
pub struct ScenarioError {
    /// The offending key, e.g. `obstacles[1].repulsive_radius`; empty when none applies.
    pub key: String,
    /// What is wrong with it.
    pub message: String,
}

impl ScenarioError {
    /// An error about `key`.
    pub fn new(key: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            key: key.into(),
            message: message.into(),
        }
    }

    /// A core error about a parameter of the table `prefix` (`obstacles[1]`): the key is
    /// `prefix.parameter`.
    pub fn core(prefix: &str, e: GvfError) -> Self {
        Self::new(dotted(prefix, e.parameter()), e.problem())
    }
}

/// `key` under the table `prefix` (`obstacles[1].center`; `key` alone at the top).
pub(crate) fn dotted(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_string()
    } else {
        format!("{prefix}.{key}")
    }
}

/// An error about `key` unless `ok`.
pub(crate) fn ensure(
    ok: bool,
    key: impl Into<String>,
    message: impl Into<String>,
) -> Result<(), ScenarioError> {
    if ok {
        Ok(())
    } else {
        Err(ScenarioError::new(key, message))
    }
}

/// A parser's message on one line.
pub(crate) fn one_line(message: &str) -> String {
    message.trim().replace('\n', " ")
}

/// Deserialises a `T` from any serde data format (a TOML value or document, a Python dict,
/// JSON), naming the dotted key of a structural error. `message` turns the format's error into
/// one line.
pub fn deserialize_named<'de, T: serde::Deserialize<'de>, D: serde::Deserializer<'de>>(
    d: D,
    message: impl FnOnce(&D::Error) -> String,
) -> Result<T, ScenarioError> {
    serde_path_to_error::deserialize(d).map_err(|e| {
        let m = message(e.inner());
        ScenarioError::new(error_key(e.path(), &m), m)
    })
}

/// The dotted key of a structural error at `path`; a missing or unknown field named by the
/// message is appended (serde reports those at their table).
fn error_key(path: &serde_path_to_error::Path, message: &str) -> String {
    let table = path.to_string();
    let table = if table == "." { "" } else { table.as_str() };
    let field = ["missing field `", "unknown field `"]
        .iter()
        .find_map(|p| message.strip_prefix(p)?.split_once('`'))
        .map(|(f, _)| f);
    match field {
        Some(f) if !table.ends_with(f) => dotted(table, f),
        _ => table.to_string(),
    }
}

/// `x` if it is finite and not too large, else an error about `key`.
pub(crate) fn finite(key: &str, x: f64) -> Result<f64, ScenarioError> {
    ensure(x.is_finite(), key, GvfError::NonFinite("").problem())?;
    ensure(
        x.abs() <= MAX_MAGNITUDE,
        key,
        format!(
            "{x:e} is too large (at most {MAX_MAGNITUDE:e} in magnitude, so that its square is finite)"
        ),
    )?;
    Ok(x)
}

/// `x` if it is finite and greater than zero, else an error about `key`.
pub(crate) fn positive(key: &str, x: f64) -> Result<f64, ScenarioError> {
    ensure(
        finite(key, x)? > 0.0,
        key,
        GvfError::NotPositive("").problem(),
    )?;
    Ok(x)
}
