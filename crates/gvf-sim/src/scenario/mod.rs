//! The scenario file: what a person writes (TOML, or the same structure as JSON / a Python
//! dict), its validation, and the core objects built from it. Every key is documented in
//! `scenarios/README.md`.

use std::path::Path;

use gvf_core::{
    Blend, Gains, Guidance, Lag, LevelSet, Obstacle, TargetMotion, Unicycle, Vec2, VehicleState,
};

use crate::autopilot::{Autopilot, Sampling};
use crate::disturbance::{Dryden, generator};
use crate::error::{ScenarioError, deserialize_named, ensure, one_line, positive};
use crate::law::LawName;
use crate::path::{PathKind, SimPath};
use crate::plant::{Plant, PlantState};
use gvf_core::baseline::Track;

/// Most work one run may take, in vehicle-steps weighted by the obstacles each step evaluates:
/// `steps × Σ (1 + obstacles)` over the vehicles, the other vehicles counted as obstacles of
/// one that keeps a separation. About 0.1–0.2 µs each, so 10⁹ is a few minutes on one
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
/// Longest simulated time, s: log times are nanoseconds in a `u64` (up to 1.8·10¹⁰ s).
pub const MAX_DURATION: f64 = 1e9;

mod check;
mod coordination;
mod model;
mod separation;
mod spec;
mod warnings;

pub use model::{
    BANK_TIME_CONSTANT, MAX_BANK, MAX_ROLL_RATE, MAX_RUDDER, RUDDER_GAIN, YAW_TIME_CONSTANT,
};
pub use spec::{
    BlendSpec, CirculationSpec, GainsSpec, GuidanceSpec, MetricsSpec, ModelSpec, NoiseSpec,
    ObstacleSpec, ScenarioFile, SimulationSpec, TURBULENCE_LENGTH, TargetSpec, Turbulence,
    VehicleSpec, ViewSpec, WindSpec,
};

pub use coordination::{Coordination, CoordinationSpec, SpacingKind, Topology};
pub use separation::{Separation, SeparationSpec};

use check::{check_budget, check_names, check_numbers};
use model::{World, check_laws, obstacles_of, turbulence_of, vehicle_of};
use warnings::{hybrid_warnings, lag_warnings, overlap_warnings};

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
    /// The separation it keeps from the other vehicles, if it sees them.
    pub separation: Option<Separation>,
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
    coordination: Option<Coordination>,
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
        check_budget(&file)?;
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
        let obstacles = obstacles_of(&file)?;
        ensure(
            !file.vehicles.is_empty(),
            "vehicles",
            "at least one [[vehicles]] entry is needed",
        )?;
        let laws = check_laws(&file)?;
        let turbulence = turbulence_of(&file.wind)?;
        let world = World {
            path: &path,
            target: &target,
            obstacles: &obstacles,
            wind,
        };
        let mut loop_warnings = Vec::new();
        let mut vehicles = Vec::with_capacity(file.vehicles.len());
        for (i, (v, law)) in file.vehicles.iter().zip(laws).enumerate() {
            let (vehicle, warning) = vehicle_of(v, &format!("vehicles[{i}]"), law, &file, &world)?;
            vehicles.push(vehicle);
            loop_warnings.extend(warning);
        }
        let coordination = (file.coordination.as_ref())
            .map(|c| {
                Coordination::from_spec(c, &path, file.path.direction, &vehicles, &target, wind)
            })
            .transpose()?;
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
        let mut warnings = overlap_warnings(&obstacles, &names, file.simulation.duration);
        warnings.extend(hybrid_warnings(&vehicles, &obstacles, wind, &names));
        warnings.extend(lag_warnings(&vehicles, &obstacles, &file.gains));
        warnings.extend(loop_warnings);
        warnings.extend(separation::separation_warnings(&vehicles));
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
            coordination,
            warnings,
            file,
        })
    }

    /// The scenario with vehicle `i` alone (its run's report and log then describe that
    /// vehicle only).
    pub fn single_vehicle(&self, i: usize) -> Self {
        let mut file = self.file.clone();
        file.vehicles = vec![file.vehicles[i].clone()];
        file.coordination = None;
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

    /// Whether a vehicle sees the others (has a `separation`) or the vehicles are coordinated:
    /// they are then stepped together ([`crate::team`]).
    pub fn is_team(&self) -> bool {
        self.coordination.is_some() || self.vehicles.iter().any(|v| v.separation.is_some())
    }

    /// `[coordination]`, validated.
    pub fn coordination(&self) -> Option<&Coordination> {
        self.coordination.as_ref()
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
