//! Checks of the file as written: the run's size, magnitudes of every number, names.

use super::{
    MAX_DURATION, MAX_LOG_BYTES, MAX_NAME_CHARS, MAX_OBSTACLES, MAX_WORK, ScenarioFile, TARGET,
    WORLD,
};
use crate::error::{ScenarioError, dotted, ensure, finite, positive};

/// Checks `[simulation]`'s step, duration and log rate, and that the run's work and log fit
/// [`MAX_WORK`] and [`MAX_LOG_BYTES`].
pub(super) fn check_budget(file: &ScenarioFile) -> Result<(), ScenarioError> {
    let sim = &file.simulation;
    positive("simulation.duration", sim.duration)?;
    ensure(
        sim.duration <= MAX_DURATION,
        "simulation.duration",
        format!("{:e} s; at most {MAX_DURATION:e} s", sim.duration),
    )?;
    positive("simulation.dt", sim.dt)?;
    ensure(
        sim.dt <= sim.duration,
        "simulation.dt",
        "must not exceed simulation.duration",
    )?;
    positive("simulation.log_rate", sim.log_rate)?;
    ensure(
        sim.log_rate * sim.dt <= 1.0 + 1e-9,
        "simulation.log_rate",
        "must not exceed 1 / simulation.dt",
    )?;
    let n_obstacles = file.obstacles.len();
    ensure(
        n_obstacles <= MAX_OBSTACLES,
        "obstacles",
        format!("{n_obstacles} obstacles; at most {MAX_OBSTACLES}"),
    )?;
    // A vehicle that keeps a separation evaluates every other vehicle as an obstacle too.
    let n = file.vehicles.len();
    let per_step: f64 = (file.vehicles.iter())
        .map(|v| 1.0 + (n_obstacles + if v.separation.is_some() { n - 1 } else { 0 }) as f64)
        .sum::<f64>()
        .max(1.0);
    let work = (sim.duration / sim.dt).round() * per_step;
    ensure(
        work <= MAX_WORK,
        "simulation.duration",
        format!(
            "{work:.3e} steps of work (vehicles × duration/dt × (1 + obstacles)); at most {MAX_WORK:.0e} per run (raise dt, lower duration)"
        ),
    )?;
    let samples = n.max(1) as f64 * (sim.duration * sim.log_rate).max(1.0);
    let bytes = samples * (500.0 + 90.0 * n_obstacles as f64);
    ensure(
        bytes <= MAX_LOG_BYTES,
        "simulation.log_rate",
        format!(
            "{samples:.3e} logged samples (all vehicles) would take about {:.1} GB; at most {:.1} GB (lower log_rate or duration)",
            bytes / 1e9,
            MAX_LOG_BYTES / 1e9
        ),
    )
}

/// Checks every number under `key` of the file as a TOML value (its dotted key, tables in
/// arrays indexed): the magnitude check that the core's own validation (finite, positive,
/// ordered) does not make.
pub(super) fn check_numbers(key: &str, v: &toml::Value) -> Result<(), ScenarioError> {
    match v {
        toml::Value::Float(x) => finite(key, *x).map(drop),
        toml::Value::Table(t) => t
            .iter()
            .try_for_each(|(k, v)| check_numbers(&dotted(key, k), v)),
        toml::Value::Array(a) => a.iter().enumerate().try_for_each(|(i, v)| match v {
            toml::Value::Table(_) => check_numbers(&format!("{key}[{i}]"), v),
            _ => check_numbers(key, v),
        }),
        _ => Ok(()),
    }
}

/// A name is a frame id, a topic and a report line: not blank, no control characters (a
/// newline would forge a report line; an escape would reach the terminal), not too long.
pub(super) fn check_name(key: &str, name: &str) -> Result<(), ScenarioError> {
    ensure(!name.trim().is_empty(), key, "must not be empty or blank")?;
    let quoted = || format!("{:?}", shortened(name));
    ensure(
        !name.chars().any(char::is_control),
        key,
        format!(
            "{} contains a control character (a newline, a tab, an escape)",
            quoted()
        ),
    )?;
    ensure(
        name.chars().count() <= MAX_NAME_CHARS,
        key,
        format!("{} is longer than {MAX_NAME_CHARS} characters", quoted()),
    )
}

/// `x` for a message: plain when short, else in scientific notation (never 150 digits).
pub(super) fn short(x: f64) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
        format!("{}", (x * 1e6).round() / 1e6)
    } else {
        format!("{x:.3e}")
    }
}

/// The first 40 characters of `s`, `…` when cut.
pub(super) fn shortened(s: &str) -> String {
    let mut out: String = s.chars().take(40).collect();
    if s.chars().nth(40).is_some() {
        out.push('…');
    }
    out
}

/// Names must not collide with the log's frames: `world`, `target`, `obstacle/NAME` (the
/// obstacles' frames) and each other. Returns the obstacles' names (`O1`, `O2`, ... by
/// position when unnamed).
pub(super) fn check_names(file: &ScenarioFile) -> Result<Vec<String>, ScenarioError> {
    check_name("name", &file.name)?;
    let names: Vec<String> = (file.obstacles.iter().enumerate())
        .map(|(i, o)| o.name.clone().unwrap_or_else(|| format!("O{}", i + 1)))
        .collect();
    let mut obstacles = std::collections::BTreeMap::new();
    for (i, name) in names.iter().enumerate() {
        let key = format!("obstacles[{i}].name");
        check_name(&key, name)?;
        if let Some(j) = obstacles.insert(name, i) {
            return Err(ScenarioError::new(
                key,
                format!(
                    "{name:?} is also the name of obstacles[{j}] (unnamed obstacles are O1, O2, ... by position)"
                ),
            ));
        }
    }
    let mut vehicles = std::collections::BTreeMap::new();
    for (i, v) in file.vehicles.iter().enumerate() {
        let key = format!("vehicles[{i}].name");
        check_name(&key, &v.name)?;
        let frame = v.name.as_str();
        ensure(
            ![WORLD, TARGET].contains(&frame) && !frame.starts_with("obstacle/"),
            &key,
            format!(
                "{frame:?} is a frame of the log (world, target, obstacle/NAME); choose another name"
            ),
        )?;
        if let Some(j) = vehicles.insert(frame, i) {
            return Err(ScenarioError::new(
                key,
                format!("duplicate vehicle name {frame:?} (also vehicles[{j}])"),
            ));
        }
    }
    Ok(names)
}
