//! The scenario file: what a person writes (TOML, or the same structure as JSON / a Python
//! dict), its validation, and the core objects built from it. Every key is documented in
//! `scenarios/README.md`.

use std::path::Path;

use gvf_core::guidance::outpaced_by;
use gvf_core::{
    Blend, Circulation, Gains, Guidance, Lag, LevelSet, Obstacle, TargetMotion, Unicycle, Vec2,
    VehicleState,
};
use serde::{Deserialize, Serialize};

use crate::autopilot::{Autopilot, Dryden, Noise, Sampling, generator};
use crate::error::{ScenarioError, deserialize_named, dotted, ensure, finite, one_line, positive};
use crate::exact;
use crate::lag::lag_of;
use crate::law::LawName;
use crate::path::{PathKind, PathSpec, SimPath};
use crate::plant::{Plant, PlantState};
use gvf_core::baseline::{Carrot, L1, Nelson, Npfg, Track};

/// Most work one run may take, in vehicle-steps weighted by the obstacles each step evaluates:
/// `vehicles × steps × (1 + obstacles)`. About 0.1–0.2 µs each, so 10⁹ is a few minutes on one
/// core (a typo such as `duration = 1e9` is an error, not a run that never ends).
pub const MAX_WORK: f64 = 1e9;
/// Most memory the logged samples of one run may take, bytes: the signals and the MCAP log
/// take about `500 + 90 × obstacles` bytes per logged sample of each vehicle (measured peak
/// memory of `gvf-cli run`, 2·10⁵ samples with 0, 2 and 8 obstacles: 99, 136, 236 MB).
pub const MAX_LOG_BYTES: f64 = 1024.0 * 1024.0 * 1024.0;
/// Most obstacles (their pairs are checked for overlap, `n²/2`).
pub const MAX_OBSTACLES: usize = 1000;
/// Name of the fixed frame of the log.
pub const WORLD: &str = "world";
/// Name of the target frame of the log.
pub const TARGET: &str = "target";
/// Longest name (scenario, vehicle, obstacle), in characters: names are frame ids and topics,
/// repeated in every message of the log.
pub const MAX_NAME_CHARS: usize = 128;
/// Most overlap warnings listed; the rest are counted in one more.
const MAX_OVERLAP_WARNINGS: usize = 20;
/// Longest simulated time, s: log times are nanoseconds in a `u64` (up to 1.8·10¹⁰ s).
pub const MAX_DURATION: f64 = 1e9;

/// The whole scenario file.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Scenario name (used in reports and logs).
    pub name: String,
    /// Free text: what the scenario shows.
    #[serde(default)]
    pub description: String,
    /// Time settings.
    pub simulation: SimulationSpec,
    /// The desired path, in the target frame.
    pub path: PathSpec,
    /// The target frame's motion.
    #[serde(default)]
    pub target: TargetSpec,
    /// Wind (or current).
    #[serde(default)]
    pub wind: WindSpec,
    /// Gains `k_p1 k_p2 k_o1 k_o2`.
    #[serde(default)]
    pub gains: GainsSpec,
    /// Bump constants `l_p l_o`.
    #[serde(default)]
    pub blend: BlendSpec,
    /// One or more vehicles (each runs independently).
    pub vehicles: Vec<VehicleSpec>,
    /// Circular obstacles.
    #[serde(default)]
    pub obstacles: Vec<ObstacleSpec>,
    /// Drawing settings.
    #[serde(default)]
    pub view: ViewSpec,
    /// Metric settings.
    #[serde(default)]
    pub metrics: MetricsSpec,
    /// Which law the vehicles fly and the baselines' parameters (gvf's by default; given, the
    /// report also compares the laws).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub guidance: Option<GuidanceSpec>,
}

/// `[guidance]`: the law and each baseline's parameters in its own table.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GuidanceSpec {
    /// The law of every vehicle without its own `law` (default `"gvf"`).
    #[serde(default)]
    pub law: LawName,
    /// `[guidance.l1]`: `period`, `damping`, `xtrack_i`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub l1: Option<L1<f64>>,
    /// `[guidance.npfg]`: `period`, `damping`, `roll_time_constant`, ...
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub npfg: Option<Npfg<f64>>,
    /// `[guidance.nelson]`: `chi_inf`, `k_line`, `k_orbit`, `kappa`, `epsilon`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nelson: Option<Nelson<f64>>,
    /// `[guidance.carrot]`: `lookahead`, `gain`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub carrot: Option<Carrot<f64>>,
}

impl GuidanceSpec {
    /// The law tables given, with their law.
    fn tables(&self) -> [(LawName, bool); 4] {
        [
            (LawName::L1, self.l1.is_some()),
            (LawName::Npfg, self.npfg.is_some()),
            (LawName::Nelson, self.nelson.is_some()),
            (LawName::Carrot, self.carrot.is_some()),
        ]
    }

    /// Drops every law table but `law`'s.
    fn keep_only(&mut self, law: LawName) {
        let keep = |l: LawName| l == law;
        if !keep(LawName::L1) {
            self.l1 = None;
        }
        if !keep(LawName::Npfg) {
            self.npfg = None;
        }
        if !keep(LawName::Nelson) {
            self.nelson = None;
        }
        if !keep(LawName::Carrot) {
            self.carrot = None;
        }
    }

    /// Checks each table's numbers (the core's constructors), naming the key.
    fn check(&self) -> Result<(), ScenarioError> {
        fn key(law: &'static str) -> impl Fn(gvf_core::GvfError) -> ScenarioError {
            move |e| ScenarioError::core(&format!("guidance.{law}"), e)
        }
        if let Some(l) = self.l1 {
            L1::new(l.period, l.damping, l.xtrack_i).map_err(key("l1"))?;
        }
        if let Some(n) = self.npfg {
            Npfg::new(
                n.period,
                n.damping,
                n.roll_time_constant,
                n.airspeed_buffer,
                n.period_safety_factor,
            )
            .map_err(key("npfg"))?;
        }
        if let Some(n) = self.nelson {
            Nelson::new(n.chi_inf, n.k_line, n.k_orbit, n.kappa, n.epsilon)
                .map_err(key("nelson"))?;
        }
        if let Some(c) = self.carrot {
            Carrot::new(c.lookahead, c.gain).map_err(key("carrot"))?;
        }
        Ok(())
    }
}

/// `[simulation]`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SimulationSpec {
    /// Simulated time, s.
    pub duration: f64,
    /// Integration step, s.
    pub dt: f64,
    /// Rate of logged samples, Hz (default 10).
    #[serde(default = "default_log_rate")]
    pub log_rate: f64,
    /// Seed of the sensor noise and the turbulence (default 0; a sweep's runs draw from
    /// their own streams of it).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub seed: u64,
}
#[allow(clippy::trivially_copy_pass_by_ref)] // serde's `skip_serializing_if` signature
fn is_zero(x: &u64) -> bool {
    *x == 0
}
fn default_log_rate() -> f64 {
    10.0
}

/// `[target]`: the target frame at `t = 0` (at rest at the origin by default).
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct TargetSpec {
    /// `η_T(0)`, m.
    #[serde(deserialize_with = "exact::array")]
    pub position: [f64; 2],
    /// `v_T(0)`, m/s (turns with the frame when `turn_rate ≠ 0`).
    #[serde(deserialize_with = "exact::array")]
    pub velocity: [f64; 2],
    /// `ψ_T(0)`, rad.
    pub heading: f64,
    /// `ω_T`, rad/s.
    pub turn_rate: f64,
}

/// `[wind]`; none, and known, by default.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct WindSpec {
    /// Constant wind (or current) `w`, m/s.
    #[serde(deserialize_with = "exact::array")]
    pub velocity: [f64; 2],
    /// Whether the guidance knows `w` (else it uses `w = 0` while the vehicle drifts).
    pub known: bool,
    /// Dryden turbulence on top of `w`: `"none"` (default), `"light"`, `"moderate"`.
    #[serde(skip_serializing_if = "Turbulence::is_none")]
    pub turbulence: Turbulence,
    /// Its intensity `σ` (m/s; default the level's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub turbulence_sigma: Option<f64>,
    /// Its scale length `L` (m; default 200).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub turbulence_length: Option<f64>,
}
impl Default for WindSpec {
    fn default() -> Self {
        Self {
            velocity: [0.0, 0.0],
            known: true,
            turbulence: Turbulence::None,
            turbulence_sigma: None,
            turbulence_length: None,
        }
    }
}

/// `wind.turbulence`: a level of Dryden turbulence.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum Turbulence {
    /// None (unless `turbulence_sigma` is given).
    #[default]
    None,
    /// `σ = 1.06 m/s`.
    Light,
    /// `σ = 2.12 m/s`.
    Moderate,
}
impl Turbulence {
    #[allow(clippy::trivially_copy_pass_by_ref)] // serde's `skip_serializing_if` signature
    fn is_none(&self) -> bool {
        *self == Self::None
    }
    /// The level's `σ`, m/s.
    pub fn sigma(self) -> f64 {
        match self {
            Self::None => 0.0,
            Self::Light => 1.06,
            Self::Moderate => 2.12,
        }
    }
}
/// Default Dryden scale length `L_u = L_v`, m.
pub const TURBULENCE_LENGTH: f64 = 200.0;

/// `[gains]`: `k_p1 k_p2 k_o1 k_o2`, each defaulting to the paper's case 2 (`Gains::default`).
pub type GainsSpec = Gains<f64>;

/// `[blend]`: `l_p l_o`, each defaulting to the paper's (`Blend::default`).
pub type BlendSpec = Blend<f64>;

/// `[[vehicles]]`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    /// Unique name.
    pub name: String,
    /// `η(0)`, m.
    #[serde(deserialize_with = "exact::array")]
    pub position: [f64; 2],
    /// `ψ(0)`, rad.
    pub heading: f64,
    /// Airspeed `u`, m/s.
    pub speed: f64,
    /// Turn-rate limit `r_max`, rad/s (none by default; a unicycle's only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_turn_rate: Option<f64>,
    /// Its own law (default: `guidance.law`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub law: Option<LawName>,
    /// The vehicle model: `"unicycle"` (default), `"fixed-wing"`, `"boat"`.
    #[serde(default, skip_serializing_if = "ModelSpec::is_unicycle")]
    pub model: ModelSpec,
    /// Fixed-wing: bank time constant `τ_φ`, s (default 0.5).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bank_time_constant: Option<f64>,
    /// Fixed-wing: bank limit `φ_max`, rad, below π/2 (default π/4).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_bank: Option<f64>,
    /// Fixed-wing: roll-rate limit, rad/s (default π/2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_roll_rate: Option<f64>,
    /// Boat: Nomoto time constant `T`, s (default 0.5).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw_time_constant: Option<f64>,
    /// Boat: Nomoto gain `K`, 1/s (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rudder_gain: Option<f64>,
    /// Boat: rudder limit `δ_max`, rad (default 35°).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_rudder: Option<f64>,
    /// Boat: the inner loop's yaw-rate feedback `k_r`, s (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw_rate_gain: Option<f64>,
    /// The autopilot's loop rate, Hz: the law evaluated at its ticks and held (default: the
    /// law at every RK4 stage).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub guidance_rate: Option<f64>,
    /// Delay from a tick to its command's application, s (default 0; needs `guidance_rate`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub latency: Option<f64>,
    /// Gaussian noise on what the law sees (needs `guidance_rate`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise: Option<NoiseSpec>,
    /// Whether the law compensates the model's turn-rate lag and the loop's hold and latency
    /// (`docs/real-vehicles.md`; default `true`; no effect on the ideal unicycle).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lag_compensation: Option<bool>,
}

/// `vehicles[i].model`.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum ModelSpec {
    /// `ψ̇ = r`.
    #[default]
    Unicycle,
    /// Coordinated turn with bank lag.
    FixedWing,
    /// First-order Nomoto yaw with a rudder loop.
    Boat,
}
impl ModelSpec {
    #[allow(clippy::trivially_copy_pass_by_ref)] // serde's `skip_serializing_if` signature
    fn is_unicycle(&self) -> bool {
        *self == Self::Unicycle
    }
}

/// `[vehicles.noise]`: standard deviations of the Gaussian noise on what the law sees at a tick
/// (default 0 each).
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct NoiseSpec {
    /// Each position axis, m.
    pub position: f64,
    /// The heading, rad.
    pub heading: f64,
    /// Each axis of the wind estimate, m/s.
    pub wind: f64,
}

/// `[[obstacles]]`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ObstacleSpec {
    /// Name (default `O1`, `O2`, ... by position).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Centre at `t = 0`, m.
    #[serde(deserialize_with = "exact::array")]
    pub center: [f64; 2],
    /// Constant velocity, m/s.
    #[serde(default, deserialize_with = "exact::array")]
    pub velocity: [f64; 2],
    /// `R1`, m.
    pub reactive_radius: f64,
    /// `R2 < R1`, m.
    pub repulsive_radius: f64,
    /// `"ccw"` (default, the paper's), `"cw"`, `"auto"` or `"hybrid"`.
    #[serde(default)]
    pub circulation: Circulation,
    /// Own `k_o1` (default: `gains.k_o1`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_o1: Option<f64>,
    /// Own `k_o2` (default: `gains.k_o2`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_o2: Option<f64>,
}

/// `circulation = "ccw" | "cw" | "auto" | "hybrid"`: the core's [`Circulation`].
pub type CirculationSpec = Circulation;

/// `[view]`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields)]
pub struct ViewSpec {
    /// Box `[xmin, xmax, ymin, ymax]` (m, target frame) over which the path is drawn; default:
    /// around the vehicles, target and obstacles.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "exact::optional"
    )]
    pub bounds: Option<[f64; 4]>,
}

/// `[metrics]`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct MetricsSpec {
    /// Distance to the path, `|φ| / ‖∇φ‖` (m), below which the vehicle counts as converged
    /// (default 0.1).
    pub convergence_tolerance: f64,
}
impl Default for MetricsSpec {
    fn default() -> Self {
        Self {
            convergence_tolerance: 0.1,
        }
    }
}

/// A vehicle of a validated scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Vehicle {
    /// Its unique name.
    pub name: String,
    /// The state at `t = 0`: `η(0)` (m) and `ψ(0)` (rad).
    pub start: VehicleState<f64>,
    /// Airspeed `u`, m/s: faster than the target and every obstacle relative to the air.
    pub speed: f64,
    /// The law's turn-rate limit `r_max`, rad/s (a fixed-wing's `g tan φ_max / u`, a boat's
    /// `K δ_max`).
    pub max_turn_rate: Option<f64>,
    /// The law it flies.
    pub law: LawName,
    /// The model.
    pub plant: Plant,
    /// The digital loop, if any.
    pub sampling: Option<Sampling>,
    /// What the law knows of the model's turn-rate response and of the loop
    /// ([`crate::lag::lag_of`]; [`Lag::none`] for the ideal unicycle).
    pub lag: Lag<f64>,
    /// Whether the law compensates it ([`Guidance::evaluate_lagged`]).
    pub lag_compensation: bool,
}

/// A validated scenario, ready to run: its accessors are what everything downstream reads.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// The parsed file (validated): read through the accessors, [`spec`](Self::spec) to
    /// serialise it.
    file: ScenarioFile,
    /// The text it came from (TOML; for a dict, its TOML rendering).
    pub source: String,
    path: SimPath,
    target: TargetMotion<f64>,
    obstacles: Vec<Obstacle<f64>>,
    obstacle_names: Vec<String>,
    vehicles: Vec<Vehicle>,
    warnings: Vec<String>,
    /// Turbulence `(σ, L)`, if any.
    turbulence: Option<(f64, f64)>,
    /// The stream of the seed this run draws from (a sweep's run index).
    stream: u64,
    /// The index in the file it came from of the first vehicle (a [`single_vehicle`]
    /// scenario's), which keys its noise and turbulence.
    ///
    /// [`single_vehicle`]: Self::single_vehicle
    first_vehicle: usize,
}

/// Checks every number under `key` of the file as a TOML value (its dotted key, tables in
/// arrays indexed): the magnitude check that the core's own validation (finite, positive,
/// ordered) does not make.
fn check_numbers(key: &str, v: &toml::Value) -> Result<(), ScenarioError> {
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
fn check_name(key: &str, name: &str) -> Result<(), ScenarioError> {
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
fn short(x: f64) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
        format!("{}", (x * 1e6).round() / 1e6)
    } else {
        format!("{x:.3e}")
    }
}

/// The first 40 characters of `s`, `…` when cut.
fn shortened(s: &str) -> String {
    let mut out: String = s.chars().take(40).collect();
    if s.chars().nth(40).is_some() {
        out.push('…');
    }
    out
}

/// Names must not collide with the log's frames: `world`, `target`, `obstacle/NAME` (the
/// obstacles' frames) and each other. Returns the obstacles' names (`O1`, `O2`, ... by
/// position when unnamed).
fn check_names(file: &ScenarioFile) -> Result<Vec<String>, ScenarioError> {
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

impl ScenarioFile {
    /// Parses TOML text; an error names its key and line.
    pub fn from_toml(text: &str) -> Result<Self, ScenarioError> {
        let message = |e: &toml::de::Error| {
            let m = one_line(e.message());
            match e.span() {
                Some(span) => {
                    let line = text[..span.start.min(text.len())].matches('\n').count() + 1;
                    format!("{m} (line {line})")
                }
                None => m,
            }
        };
        let de =
            toml::Deserializer::parse(text).map_err(|e| ScenarioError::new("", message(&e)))?;
        deserialize_named(de, message)
    }
}

impl Scenario {
    /// Parses and validates TOML text.
    pub fn from_toml(text: &str) -> Result<Self, ScenarioError> {
        Self::from_file_spec(ScenarioFile::from_toml(text)?, text.to_string())
    }

    /// Reads, parses and validates a TOML file.
    pub fn from_path(path: &Path) -> Result<Self, ScenarioError> {
        let text = std::fs::read_to_string(path).map_err(|e| {
            ScenarioError::new(path.display().to_string(), format!("cannot read: {e}"))
        })?;
        Self::from_toml(&text)
    }

    /// Validates a parsed file (a dict's, say), its TOML rendering as the source.
    pub fn from_spec(file: ScenarioFile) -> Result<Self, ScenarioError> {
        let source = toml::to_string(&file).unwrap_or_default();
        Self::from_file_spec(file, source)
    }

    /// Validates a parsed file whose text is `source`.
    pub fn from_file_spec(file: ScenarioFile, source: String) -> Result<Self, ScenarioError> {
        let names = check_names(&file)?;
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
        let vehicles = file.vehicles.len().max(1) as f64;
        let work = vehicles * (sim.duration / sim.dt).round() * (1.0 + n_obstacles as f64);
        ensure(
            work <= MAX_WORK,
            "simulation.duration",
            format!(
                "{work:.3e} steps of work (vehicles × duration/dt × (1 + obstacles)); at most {MAX_WORK:.0e} per run (raise dt, lower duration)"
            ),
        )?;
        let samples = vehicles * (sim.duration * sim.log_rate).max(1.0);
        let bytes = samples * (500.0 + 90.0 * n_obstacles as f64);
        ensure(
            bytes <= MAX_LOG_BYTES,
            "simulation.log_rate",
            format!(
                "{samples:.3e} logged samples (all vehicles) would take about {:.1} GB; at most {:.1} GB (lower log_rate or duration)",
                bytes / 1e9,
                MAX_LOG_BYTES / 1e9
            ),
        )?;
        // Every number of the file is finite and not too large from here on.
        let value =
            toml::Value::try_from(&file).map_err(|e| ScenarioError::new("", e.to_string()))?;
        check_numbers("", &value)?;
        let path = SimPath::from_spec(&file.path)?;
        let t = &file.target;
        let target =
            TargetMotion::new(t.position.into(), t.velocity.into(), t.heading, t.turn_rate)
                .map_err(|e| ScenarioError::core("", e))?;
        let wind: Vec2<f64> = file.wind.velocity.into();
        let g = &file.gains;
        // Checked here, read from the file (the same types) after.
        Gains::new(g.k_p1, g.k_p2, g.k_o1, g.k_o2).map_err(|e| ScenarioError::core("gains", e))?;
        Blend::new(file.blend.l_p, file.blend.l_o).map_err(|e| ScenarioError::core("blend", e))?;
        let mut obstacles = Vec::with_capacity(file.obstacles.len());
        for (i, o) in file.obstacles.iter().enumerate() {
            let pre = format!("obstacles[{i}]");
            let mut ob = Obstacle::new(o.center.into(), o.reactive_radius, o.repulsive_radius)
                .map_err(|e| ScenarioError::core(&pre, e))?
                .with_velocity(o.velocity.into())
                .map_err(|e| ScenarioError::core(&pre, e))?
                .with_circulation(o.circulation);
            if o.k_o1.is_some() || o.k_o2.is_some() {
                ob = ob
                    .with_gains(o.k_o1.unwrap_or(g.k_o1), o.k_o2.unwrap_or(g.k_o2))
                    .map_err(|e| ScenarioError::core(&pre, e))?;
            }
            obstacles.push(ob);
        }
        ensure(
            !file.vehicles.is_empty(),
            "vehicles",
            "at least one [[vehicles]] entry is needed",
        )?;
        let laws = check_laws(&file)?;
        let turbulence = turbulence_of(&file.wind)?;
        let mut loop_warnings = Vec::new();
        let mut vehicles = Vec::with_capacity(file.vehicles.len());
        for (i, v) in file.vehicles.iter().enumerate() {
            let pre = format!("vehicles[{i}]");
            let start = VehicleState {
                position: v.position.into(),
                heading: v.heading,
            };
            let u = positive(&format!("{pre}.speed"), v.speed)?;
            if let Some(r) = v.max_turn_rate {
                positive(&format!("{pre}.max_turn_rate"), r)?;
            }
            let law = laws[i];
            // The baselines fly in any wind (above the airspeed no law stays on the path).
            let frames: Vec<_> = if law == LawName::Gvf {
                std::iter::once(("the target".to_string(), target.velocity, "v_T"))
                    .chain(
                        obstacles
                            .iter()
                            .enumerate()
                            .map(|(j, o)| (format!("obstacles[{j}]"), o.velocity(), "v_i")),
                    )
                    .collect()
            } else {
                Vec::new()
            };
            let plant = plant_of(v, &pre)?;
            let (mut sampling, sampling_warning) = sampling_of(v, &pre, sim.dt, sim.duration)?;
            loop_warnings.extend(sampling_warning);
            // gvf's law compensates the lag; the baselines fly as their sources define them.
            let lag_compensation = law == LawName::Gvf && v.lag_compensation.unwrap_or(true);
            if lag_compensation && sampling.is_none() && !lag_of(&plant, None, sim.dt).is_none() {
                // The compensated law needs the measured turn rate, which the runner has at
                // step boundaries: it ticks every step.
                sampling = Some(Sampling {
                    every: 1,
                    delay: 0,
                    noise: Noise::default(),
                });
            }
            let lag = lag_of(&plant, sampling.as_ref(), sim.dt);
            // The path law (19) needs u > |w - v_T|, the avoidance law (24) u > |w - v_i|.
            for (what, velocity, v) in frames {
                if let Some(rel) = outpaced_by(u, &wind, &velocity) {
                    return Err(ScenarioError::new(
                        format!("{pre}.speed"),
                        format!(
                            "{} m/s is not faster than {what} relative to the air (|w - {v}| = {} m/s); the guidance needs u > |w - {v}|",
                            short(u),
                            short(rel)
                        ),
                    ));
                }
            }
            let p = target.state_at(0.0).to_frame(&start.position);
            crate::path::check_finite_at(&path, &p)
                .map_err(|m| ScenarioError::new("path.phi", format!("{m} (at {pre}.position)")))?;
            vehicles.push(Vehicle {
                name: v.name.clone(),
                start,
                speed: u,
                max_turn_rate: v.max_turn_rate.or(plant.implied_max_turn_rate(u)),
                law,
                plant,
                sampling,
                lag,
                lag_compensation,
            });
        }
        if let Some(b) = file.view.bounds {
            ensure(
                b[0] < b[1] && b[2] < b[3],
                "view.bounds",
                "must be [xmin, xmax, ymin, ymax] with xmin < xmax and ymin < ymax",
            )?;
        }
        positive(
            "metrics.convergence_tolerance",
            file.metrics.convergence_tolerance,
        )?;

        let mut warnings = Vec::new();
        let mut overlaps = 0usize;
        for i in 0..obstacles.len() {
            for j in i + 1..obstacles.len() {
                let (a, b) = (&obstacles[i], &obstacles[j]);
                let d = closest_distance(a, b, sim.duration);
                if d < a.reactive_radius() + b.reactive_radius() {
                    overlaps += 1;
                    if overlaps <= MAX_OVERLAP_WARNINGS {
                        warnings.push(format!(
                            "obstacles {} and {} have overlapping reactive areas (centres {d:.2} m apart at closest); the overlap rule of guidance-math.md applies",
                            names[i], names[j]
                        ));
                    }
                }
            }
        }
        if overlaps > MAX_OVERLAP_WARNINGS {
            warnings.push(format!(
                "and {} more pairs of obstacles with overlapping reactive areas ({overlaps} in all)",
                overlaps - MAX_OVERLAP_WARNINGS
            ));
        }
        warnings.extend(hybrid_warnings(&vehicles, &obstacles, wind, &names));
        warnings.extend(lag_warnings(&vehicles, &obstacles, &file.gains));
        warnings.extend(loop_warnings);
        Ok(Self {
            turbulence,
            stream: 0,
            first_vehicle: 0,
            source,
            path,
            target,
            obstacles,
            obstacle_names: names,
            vehicles,
            warnings,
            file,
        })
    }

    /// The scenario with vehicle `i` alone (its run's report and log then describe that
    /// vehicle only).
    pub fn single_vehicle(&self, i: usize) -> Self {
        let mut file = self.file.clone();
        file.vehicles = vec![file.vehicles[i].clone()];
        if let Some(g) = &mut file.guidance {
            // Only its own law's table (another's would name a law no vehicle flies).
            let law = file.vehicles[0].law.unwrap_or(g.law);
            g.keep_only(law);
        }
        let mut one = Self::from_spec(file).expect("one vehicle of a valid scenario is valid");
        one.stream = self.stream;
        one.first_vehicle = self.first_vehicle + i;
        one
    }

    /// The file as parsed (defaults filled in), for serialising and comparing it.
    pub fn spec(&self) -> &ScenarioFile {
        &self.file
    }
    /// Its name.
    pub fn name(&self) -> &str {
        &self.file.name
    }
    /// Its description.
    pub fn description(&self) -> &str {
        &self.file.description
    }
    /// The path's kind.
    pub fn path_kind(&self) -> PathKind {
        self.file.path.kind
    }
    /// The vehicles, in order.
    pub fn vehicles(&self) -> &[Vehicle] {
        &self.vehicles
    }
    /// Simulated time, s.
    pub fn duration(&self) -> f64 {
        self.file.simulation.duration
    }
    /// Integration step `dt`, s.
    pub fn dt(&self) -> f64 {
        self.file.simulation.dt
    }
    /// Distance to the path below which a vehicle counts as converged, m.
    pub fn convergence_tolerance(&self) -> f64 {
        self.file.metrics.convergence_tolerance
    }

    /// Warnings found while validating (e.g. overlapping reactive areas).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }
    /// The path.
    pub fn path(&self) -> &SimPath {
        &self.path
    }
    /// The target motion.
    pub fn target(&self) -> &TargetMotion<f64> {
        &self.target
    }
    /// The obstacles.
    pub fn obstacles(&self) -> &[Obstacle<f64>] {
        &self.obstacles
    }
    /// The true wind (or current) `w`, m/s: what the vehicles drift in (the guidance assumes
    /// it only with `wind.known`).
    pub fn wind(&self) -> Vec2<f64> {
        self.file.wind.velocity.into()
    }
    /// The obstacles' names (`O1`, `O2`, ... when unnamed), in order.
    pub fn obstacle_names(&self) -> &[String] {
        &self.obstacle_names
    }
    /// Number of integration steps, `max(1, round(duration / dt))`.
    pub fn steps(&self) -> usize {
        (self.duration() / self.dt()).round().max(1.0) as usize
    }
    /// Steps between logged samples, `max(1, round(1 / (log_rate dt)))`.
    pub fn log_every(&self) -> usize {
        let sim = &self.file.simulation;
        (1.0 / (sim.log_rate * sim.dt)).round().max(1.0) as usize
    }

    /// The wind the guidance assumes: `w` when `wind.known`, else zero, m/s.
    pub fn assumed_wind(&self) -> Vec2<f64> {
        if self.file.wind.known {
            self.wind()
        } else {
            Vec2::zeros()
        }
    }

    /// The guidance law for vehicle `i` (validated at load, so this cannot fail).
    pub fn guidance(&self, i: usize) -> Guidance<f64, &SimPath, &[Obstacle<f64>]> {
        self.guidance_assuming(i, self.assumed_wind())
    }

    /// The law of vehicle `i` as the runner evaluates it: gvf's or a baseline.
    pub fn law(&self, i: usize) -> crate::law::VehicleLaw<'_> {
        crate::law::for_vehicle(self, i)
    }

    /// The same run drawing its noise and turbulence from stream `stream` of the seed (a
    /// sweep's run index).
    #[must_use]
    pub fn with_stream(mut self, stream: u64) -> Self {
        self.stream = stream;
        self
    }

    /// The autopilot's loop of vehicle `i` at its start: its model, loop, noise and
    /// turbulence generators.
    pub fn autopilot(&self, i: usize) -> Autopilot {
        let v = &self.vehicles[i];
        let seed = self.file.simulation.seed;
        let key = self.first_vehicle + i;
        let turbulence = self.turbulence.map(|(sigma, length)| {
            Dryden::new(
                sigma,
                length,
                v.speed,
                self.dt(),
                generator(seed, self.stream, key, 1),
            )
        });
        Autopilot::new(
            v.plant,
            v.speed,
            self.wind(),
            PlantState::at(v.start),
            v.sampling,
            generator(seed, self.stream, key, 0),
            turbulence,
        )
    }

    /// The guidance law for vehicle `i` assuming the wind `w` (m/s); the configured one when
    /// the law cannot take `w` (slower than the target relative to it).
    pub fn guidance_assuming(
        &self,
        i: usize,
        w: Vec2<f64>,
    ) -> Guidance<f64, &SimPath, &[Obstacle<f64>]> {
        let v = &self.vehicles[i];
        let build = |w| {
            Guidance::new(
                &self.path,
                self.target,
                self.obstacles.as_slice(),
                self.file.gains,
                self.file.blend,
                v.speed,
                w,
            )
        };
        let mut g = build(w)
            .or_else(|_| build(self.assumed_wind()))
            .and_then(|g| g.with_direction(self.file.path.direction))
            .expect("validated at load");
        if let Some(r) = v.max_turn_rate {
            g = g.with_max_turn_rate(r).expect("validated at load");
        }
        g
    }

    /// `[guidance]` as given, else the defaults (every vehicle flies gvf).
    pub fn guidance_spec(&self) -> GuidanceSpec {
        self.file.guidance.clone().unwrap_or_default()
    }

    /// Whether the file has a `[guidance]` table: its report then compares the laws (the law,
    /// whether it avoids, the cross-track error).
    pub fn compares_laws(&self) -> bool {
        self.file.guidance.is_some()
    }

    /// The path as the baselines fly it at time `t` (s), in `I` (where the target is then);
    /// `None` unless a line or a circle.
    pub fn track_at(&self, t: f64) -> Option<Track<f64>> {
        let f = self.target.state_at(t);
        let rot = f.rotation();
        Some(match self.path.track(self.file.path.direction)? {
            Track::Line { point, tangent } => Track::Line {
                point: f.to_world(&point),
                tangent: rot.apply(&tangent),
            },
            Track::Orbit {
                center,
                radius,
                direction,
            } => Track::Orbit {
                center: f.to_world(&center),
                radius,
                direction,
            },
        })
    }

    /// The cross-track error at `eta` (m, `I`) at time `t`: exact and signed on a line (left of
    /// the direction of travel positive) and a circle (outside positive), else the first-order
    /// `φ / ‖∇φ‖` (signed as `φ`).
    pub fn cross_track(&self, t: f64, eta: &Vec2<f64>) -> f64 {
        if let Some(track) = self.track_at(t) {
            return track.cross_track(eta);
        }
        let e = self.path.eval(&self.target.state_at(t).to_frame(eta));
        e.value / e.gradient.norm()
    }

    /// The true dynamics of vehicle `i`.
    pub fn unicycle(&self, i: usize) -> Unicycle<f64> {
        Unicycle::new(self.vehicles[i].speed, self.wind()).expect("validated at load")
    }

    /// The box `[xmin, xmax, ymin, ymax]` (target frame, m) over which the path is drawn:
    /// `view.bounds`, else a square about the target's start that covers the vehicles, the
    /// obstacles and the target's whole motion, with a 20 % margin.
    pub fn view_bounds(&self) -> [f64; 4] {
        if let Some(b) = self.file.view.bounds {
            return b;
        }
        let f0 = self.target.state_at(0.0);
        let mut pts: Vec<Vec2<f64>> = self.vehicles.iter().map(|v| v.start.position).collect();
        let dur = self.duration();
        for o in &self.obstacles {
            for t in [0.0, dur] {
                let c = o.center_at(t);
                let r = o.reactive_radius();
                pts.push(c + Vec2::new(r, r));
                pts.push(c - Vec2::new(r, r));
            }
        }
        for k in 0..=16 {
            pts.push(self.target.state_at(dur * f64::from(k) / 16.0).position);
        }
        let half = pts
            .iter()
            .map(|p| (p - f0.position).amax())
            .fold(10.0_f64, f64::max)
            * 1.2;
        [-half, half, -half, half]
    }
}

/// Each vehicle's law, checked: every law table given is one a vehicle flies, and a baseline
/// flies a line or a circle.
fn check_laws(file: &ScenarioFile) -> Result<Vec<LawName>, ScenarioError> {
    let spec = file.guidance.clone().unwrap_or_default();
    spec.check()?;
    let laws: Vec<LawName> = (file.vehicles.iter())
        .map(|v| v.law.unwrap_or(spec.law))
        .collect();
    for (law, given) in spec.tables() {
        let flown: Vec<&str> = laws.iter().map(|l| l.as_str()).collect();
        ensure(
            !given || laws.contains(&law),
            format!("guidance.{}", law.as_str()),
            format!(
                "a table of law = \"{}\", which no vehicle flies (they fly {})",
                law.as_str(),
                flown.join(", ")
            ),
        )?;
    }
    let kind = file.path.kind;
    for (i, (v, law)) in file.vehicles.iter().zip(&laws).enumerate() {
        let key = if v.law.is_some() {
            format!("vehicles[{i}].law")
        } else {
            "guidance.law".to_string()
        };
        ensure(
            *law == LawName::Gvf || matches!(kind, PathKind::Line | PathKind::Circle),
            key,
            format!(
                "law = \"{}\" flies a line or a circle, not path kind = \"{}\" (only \"gvf\" flies every kind)",
                law.as_str(),
                kind.name()
            ),
        )?;
    }
    Ok(laws)
}

/// Default bank time constant `τ_φ`, s (PX4 `NPFG_ROLL_TC`, ArduPilot `RLL2SRV_TCONST`).
pub const BANK_TIME_CONSTANT: f64 = 0.5;
/// Default bank limit, rad (45°).
pub const MAX_BANK: f64 = std::f64::consts::FRAC_PI_4;
/// Default roll-rate limit, rad/s (90°/s).
pub const MAX_ROLL_RATE: f64 = std::f64::consts::FRAC_PI_2;
/// Default Nomoto time constant `T`, s.
pub const YAW_TIME_CONSTANT: f64 = 0.5;
/// Default Nomoto gain `K`, 1/s.
pub const RUDDER_GAIN: f64 = 1.0;
/// Default rudder limit, rad (35°).
pub const MAX_RUDDER: f64 = 35.0 * std::f64::consts::PI / 180.0;

/// The model of `[[vehicles]]` entry `v` (key prefix `pre`): its keys checked, another
/// model's keys refused.
fn plant_of(v: &VehicleSpec, pre: &str) -> Result<Plant, ScenarioError> {
    let key = |k: &str| format!("{pre}.{k}");
    let wing = [
        ("bank_time_constant", v.bank_time_constant),
        ("max_bank", v.max_bank),
        ("max_roll_rate", v.max_roll_rate),
    ];
    let boat = [
        ("yaw_time_constant", v.yaw_time_constant),
        ("rudder_gain", v.rudder_gain),
        ("max_rudder", v.max_rudder),
        ("yaw_rate_gain", v.yaw_rate_gain),
    ];
    let model = match v.model {
        ModelSpec::Unicycle => "unicycle",
        ModelSpec::FixedWing => "fixed-wing",
        ModelSpec::Boat => "boat",
    };
    let foreign = |keys: &[(&str, Option<f64>)], of: &str| -> Result<(), ScenarioError> {
        match keys.iter().find(|(_, x)| x.is_some()) {
            Some((k, _)) => Err(ScenarioError::new(
                key(k),
                format!("is a key of model = \"{of}\", not of {pre}.model = \"{model}\""),
            )),
            None => Ok(()),
        }
    };
    if v.model != ModelSpec::FixedWing {
        foreign(&wing, "fixed-wing")?;
    }
    if v.model != ModelSpec::Boat {
        foreign(&boat, "boat")?;
    }
    let no_limit = |implied: &str| {
        ensure(
            v.max_turn_rate.is_none(),
            key("max_turn_rate"),
            format!(
                "must not be given with {pre}.model = \"{model}\": its turn-rate limit is implied by {}",
                key(implied)
            ),
        )
    };
    let positive_or = |k: &str, x: Option<f64>, default: f64| match x {
        Some(x) => positive(&key(k), x),
        None => Ok(default),
    };
    Ok(match v.model {
        ModelSpec::Unicycle => Plant::Unicycle,
        ModelSpec::FixedWing => {
            no_limit("max_bank")?;
            let max_bank = v.max_bank.unwrap_or(MAX_BANK);
            ensure(
                max_bank > 0.0 && max_bank < std::f64::consts::FRAC_PI_2,
                key("max_bank"),
                format!(
                    "{} rad; must be in (0, pi/2) rad (a bank of 90° or more cannot hold a level turn)",
                    short(max_bank)
                ),
            )?;
            Plant::FixedWing {
                bank_time_constant: positive_or(
                    "bank_time_constant",
                    v.bank_time_constant,
                    BANK_TIME_CONSTANT,
                )?,
                max_bank,
                max_roll_rate: positive_or("max_roll_rate", v.max_roll_rate, MAX_ROLL_RATE)?,
            }
        }
        ModelSpec::Boat => {
            no_limit("max_rudder")?;
            let max_rudder = v.max_rudder.unwrap_or(MAX_RUDDER);
            ensure(
                max_rudder > 0.0 && max_rudder <= std::f64::consts::FRAC_PI_2,
                key("max_rudder"),
                format!("{} rad; must be in (0, pi/2] rad", short(max_rudder)),
            )?;
            let yaw_rate_gain = v.yaw_rate_gain.unwrap_or(0.0);
            ensure(
                yaw_rate_gain >= 0.0,
                key("yaw_rate_gain"),
                format!("{}; must be >= 0", short(yaw_rate_gain)),
            )?;
            Plant::Boat {
                yaw_time_constant: positive_or(
                    "yaw_time_constant",
                    v.yaw_time_constant,
                    YAW_TIME_CONSTANT,
                )?,
                rudder_gain: positive_or("rudder_gain", v.rudder_gain, RUDDER_GAIN)?,
                max_rudder,
                yaw_rate_gain,
            }
        }
    })
}

/// The digital loop of `[[vehicles]]` entry `v` (key prefix `pre`) at the step `dt` in a run of
/// `duration` (s), and a warning when its rate is not a whole number of steps.
fn sampling_of(
    v: &VehicleSpec,
    pre: &str,
    dt: f64,
    duration: f64,
) -> Result<(Option<Sampling>, Option<String>), ScenarioError> {
    let key = |k: &str| format!("{pre}.{k}");
    let Some(rate) = v.guidance_rate else {
        for (k, given) in [
            ("latency", v.latency.is_some()),
            ("noise", v.noise.is_some()),
        ] {
            ensure(
                !given,
                key(k),
                format!(
                    "needs {} (the law sees the delayed, noisy state at the loop's ticks)",
                    key("guidance_rate")
                ),
            )?;
        }
        return Ok((None, None));
    };
    positive(&key("guidance_rate"), rate)?;
    ensure(
        rate * dt <= 1.0 + 1e-9,
        key("guidance_rate"),
        format!(
            "{} Hz is above 1 / simulation.dt = {} Hz",
            short(rate),
            short(1.0 / dt)
        ),
    )?;
    let latency = v.latency.unwrap_or(0.0);
    ensure(
        (0.0..=duration).contains(&latency),
        key("latency"),
        format!(
            "{} s; must be >= 0 and at most simulation.duration",
            short(latency)
        ),
    )?;
    let n = v.noise.unwrap_or_default();
    for (k, x) in [
        ("position", n.position),
        ("heading", n.heading),
        ("wind", n.wind),
    ] {
        ensure(
            x >= 0.0,
            format!("{pre}.noise.{k}"),
            format!("{}; a standard deviation must be >= 0", short(x)),
        )?;
    }
    let every = (1.0 / (rate * dt)).round().max(1.0);
    let actual = 1.0 / (every * dt);
    let warning = ((actual - rate).abs() > 1e-6 * rate).then(|| {
        format!(
            "vehicle {}: guidance_rate {} Hz is not a whole number of steps of {} s; the law ticks every {every} steps ({} Hz)",
            v.name,
            short(rate),
            short(dt),
            short(actual)
        )
    });
    Ok((
        Some(Sampling {
            every: every as usize,
            delay: (latency / dt).round() as usize,
            noise: Noise {
                position: n.position,
                heading: n.heading,
                wind: n.wind,
            },
        }),
        warning,
    ))
}

/// `[wind]`'s turbulence `(σ, L)`, if any.
fn turbulence_of(w: &WindSpec) -> Result<Option<(f64, f64)>, ScenarioError> {
    let sigma = w.turbulence_sigma.unwrap_or_else(|| w.turbulence.sigma());
    ensure(
        sigma >= 0.0,
        "wind.turbulence_sigma",
        format!("{} m/s; must be >= 0", short(sigma)),
    )?;
    let length = match w.turbulence_length {
        Some(l) => positive("wind.turbulence_length", l)?,
        None => TURBULENCE_LENGTH,
    };
    ensure(
        w.turbulence_length.is_none()
            || w.turbulence_sigma.is_some()
            || w.turbulence != Turbulence::None,
        "wind.turbulence_length",
        "needs wind.turbulence or wind.turbulence_sigma",
    )?;
    Ok((sigma > 0.0).then_some((sigma, length)))
}

/// The assumptions of the `hybrid` mode's no-entry guarantee (`docs/hybrid-avoidance.md`) that
/// a scenario breaks, one warning each: the turn condition of a head-on approach from the
/// reactive circle, `√(R1² + ρ²) − ρ − R2 ≥ π ‖d‖ / r_max` and `(u − ‖d‖) R1 ≥ (2 + π) ρ ‖d‖`
/// with `ρ = u / r_max` and the drift `d = w − v_i` (without a limit `r_max` = 2 rad/s, the rate
/// the barrier assumes; with `d = 0` it is `ρ ≤ (R1² − R2²) / (2 R2)`), and a drift `d ≠ 0`, for
/// which the barrier is best effort only.
fn hybrid_warnings(
    vehicles: &[Vehicle],
    obstacles: &[Obstacle<f64>],
    wind: Vec2<f64>,
    names: &[String],
) -> Vec<String> {
    use std::f64::consts::PI;
    let mut out = Vec::new();
    for (o, name) in obstacles.iter().zip(names) {
        if o.circulation() != Circulation::Hybrid {
            continue;
        }
        let (r1, r2) = (o.reactive_radius(), o.repulsive_radius());
        let drift = (wind - o.velocity()).norm();
        for v in vehicles {
            let r_max = v
                .max_turn_rate
                .unwrap_or(gvf_core::hybrid::DEFAULT_TURN_RATE);
            let rho = v.speed / r_max;
            let clearance = (r1 * r1 + rho * rho).sqrt() - rho - r2;
            let drifted = PI * drift / r_max;
            if clearance < drifted || (v.speed - drift) * r1 < (2.0 + PI) * rho * drift {
                out.push(format!(
                    "vehicle {} and hybrid obstacle {name}: a head-on approach can enter the repulsive circle: turning radius u / r_max = {rho:.2} m, clearance of the full-rate turn sqrt(R1^2 + rho^2) - rho - R2 = {clearance:.2} m against the drift in a half turn pi |w - v_i| / r_max = {drifted:.2} m (docs/hybrid-avoidance.md)",
                    v.name
                ));
            }
            if !v.lag.is_none() {
                let mu = v.lag.margin(v.speed, drift, 0.0, r_max);
                let lagged = (r1 * r1 + rho * rho).sqrt() - rho - r2 - mu;
                if lagged < drifted {
                    out.push(format!(
                        "vehicle {} and hybrid obstacle {name}: its turn-rate lag breaks the no-entry guarantee from the reactive circle: clearance of the lagged full-rate turn sqrt(R1^2 + rho^2) - rho - R2 - mu = {lagged:.2} m (margin mu = {mu:.2} m for tau_b = {:.2} s, T + L = {:.2} s; docs/real-vehicles.md)",
                        v.name,
                        v.lag.settle_time(),
                        v.lag.stale_time()
                    ));
                }
            }
        }
        if drift > 0.0 {
            out.push(format!(
                "hybrid obstacle {name}: the wind relative to it |w - v_i| = {drift:.2} m/s is not zero, so its no-entry barrier is best effort, not guaranteed (docs/hybrid-avoidance.md)"
            ));
        }
    }
    out
}

/// The heading loop's bounds under lag (`docs/real-vehicles.md`, "Assumptions"): with the
/// compensation, the hold and latency are predicted to first order only, and the loop stays
/// non-oscillatory while `k (T/2 + L) ≤ 1/e` for the largest heading gain `k` (`k_p2`, every
/// `k_o2`); without it, the lagged loop `τ' s² + s + k` (`τ' = τ + T/2 + L`) is underdamped
/// when `4 k τ' > 1`.
fn lag_warnings(
    vehicles: &[Vehicle],
    obstacles: &[Obstacle<f64>],
    gains: &Gains<f64>,
) -> Vec<String> {
    let k = obstacles
        .iter()
        .map(|o| o.gains().map_or(gains.k_o2, |g| g.1))
        .fold(gains.k_p2, f64::max);
    let mut out = Vec::new();
    for v in vehicles
        .iter()
        .filter(|v| v.law == LawName::Gvf && !v.lag.is_none())
    {
        let lag = &v.lag;
        let delay = lag.lead_time() - lag.time_constant();
        if v.lag_compensation && k * delay > (-1.0f64).exp() {
            out.push(format!(
                "vehicle {}: its loop period and latency exceed the lag compensation's bound: k (T/2 + L) = {:.2} > 1/e for the heading gain k = {k} 1/s (docs/real-vehicles.md)",
                v.name,
                k * delay
            ));
        }
        if !v.lag_compensation && 4.0 * k * lag.lead_time() > 1.0 {
            out.push(format!(
                "vehicle {}: without lag compensation its heading loop is underdamped: 4 k (tau + T/2 + L) = {:.2} > 1 for the heading gain k = {k} 1/s (docs/real-vehicles.md)",
                v.name,
                4.0 * k * lag.lead_time()
            ));
        }
    }
    out
}

/// Least distance between two constant-velocity centres over `[0, duration]`.
fn closest_distance(a: &Obstacle<f64>, b: &Obstacle<f64>, duration: f64) -> f64 {
    let d0 = a.center() - b.center();
    let dv = a.velocity() - b.velocity();
    let vv = dv.norm_squared();
    let t = if vv > 0.0 {
        (-d0.dot(&dv) / vv).clamp(0.0, duration)
    } else {
        0.0
    };
    (d0 + dv * t).norm()
}
