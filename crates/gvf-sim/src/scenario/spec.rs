//! The scenario file as written: one specification type per table, deserialised with the key
//! named in every error.

use gvf_core::baseline::{Carrot, L1, Nelson, Npfg};
use gvf_core::{Blend, Circulation, Gains};
use serde::{Deserialize, Serialize};

use crate::error::ScenarioError;
use crate::exact;
use crate::law::LawName;
use crate::path::PathSpec;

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
    /// The vehicles' spacing on a closed path (none: each keeps the phase it arrives at).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coordination: Option<super::CoordinationSpec>,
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
    pub(super) fn tables(&self) -> [(LawName, bool); 4] {
        [
            (LawName::L1, self.l1.is_some()),
            (LawName::Npfg, self.npfg.is_some()),
            (LawName::Nelson, self.nelson.is_some()),
            (LawName::Carrot, self.carrot.is_some()),
        ]
    }

    /// Drops every law table but `law`'s.
    pub(super) fn keep_only(&mut self, law: LawName) {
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
    pub(super) fn check(&self) -> Result<(), ScenarioError> {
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
    pub(super) fn is_none(&self) -> bool {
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
    /// The other vehicles as moving obstacles of this one (`docs/cooperative.md`; default:
    /// none, the vehicle does not see them).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub separation: Option<super::SeparationSpec>,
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
    pub(super) fn is_unicycle(&self) -> bool {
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
