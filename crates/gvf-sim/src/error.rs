//! Scenario errors: one line naming the key and the problem.

use std::fmt;

/// A scenario that cannot be read or run: `key: problem`.
///
/// `key` is the dotted TOML key (`obstacles[1].repulsive_radius`), or the file for I/O errors.
#[derive(Clone, Debug, PartialEq, Eq)]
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
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.key.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{}: {}", self.key, self.message)
        }
    }
}

impl std::error::Error for ScenarioError {}

/// Maps a core error to a scenario error under the table `prefix` (`obstacles[1]`).
pub(crate) fn core_error(prefix: &str, e: gvf_core::GvfError) -> ScenarioError {
    let key = if prefix.is_empty() {
        e.parameter().to_string()
    } else {
        format!("{prefix}.{}", e.parameter())
    };
    let text = e.to_string();
    let message = text
        .split_once(": ")
        .map_or(text.clone(), |(_, m)| m.to_string());
    ScenarioError::new(key, message)
}
