//! The logged sample row: the one list of a vehicle's signals. The runner fills it, the MCAP
//! state channel serialises it (`#[derive(foxglove::Encode)]`: protobuf, its schema derived from
//! these types; `Region` and `Mode` as their index) and the Python signals are its columns.

use gvf_core::{Evaluation, Mode, ObstacleEval, Region, Vec2, VehicleState};
use schemars::{JsonSchema, Schema, SchemaGenerator, json_schema};
use serde::{Serialize, Serializer};

use crate::scenario::Scenario;

/// A planar vector `{x, y}`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, JsonSchema, foxglove::Encode)]
pub struct Xy {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
}

impl From<Vec2<f64>> for Xy {
    fn from(v: Vec2<f64>) -> Self {
        Self { x: v.x, y: v.y }
    }
}

/// One vehicle's state and one evaluation of the composite guidance law at one instant.
// The core's independent flags, one column each.
#[allow(clippy::struct_excessive_bools)]
#[derive(Clone, Debug, Default, PartialEq, Serialize, JsonSchema, foxglove::Encode)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Position `η` x (in `I`), m.
    pub x: f64,
    /// Position `η` y (in `I`), m.
    pub y: f64,
    /// Heading `ψ`, rad.
    pub psi: f64,
    /// The commanded turn rate `r` (after the optional limit), rad/s.
    pub rate: f64,
    /// `r_d`, the composite rate before the limit, rad/s.
    pub rate_unlimited: f64,
    /// The path law's rate `r_pd`, rad/s.
    pub r_pd: f64,
    /// The dominant obstacle's `r_od`, rad/s (0 when none).
    pub r_od: f64,
    /// Index of the dominant obstacle, −1 when none.
    #[schemars(range(min = -1))]
    pub dominant: i64,
    /// The path weight `W_p = Π_i S_p,i` (`S_p` with one obstacle).
    #[schemars(range(min = 0, max = 1))]
    pub w_p: f64,
    /// `φ` at the vehicle.
    pub phi: f64,
    /// Distance estimate `|φ| / ‖∇φ‖`, m; null where `∇φ = 0`.
    #[schemars(with = "Option<f64>")]
    pub distance: f64,
    /// Angle from `m_pd` to `m_pr`, rad.
    pub heading_error: f64,
    /// The path field `m_pd` (in `I`).
    pub m_pd: Xy,
    /// The relative velocity `m_pr` (in `I`), m/s.
    pub m_pr: Xy,
    /// A degenerate point: the affected law held the course.
    pub singular: bool,
    /// The path law's denominator was clamped.
    pub infeasible: bool,
    /// The commanded rate is the turn-rate limit.
    pub saturated: bool,
    /// A `hybrid` obstacle's barrier filter changed the commanded rate.
    pub filtered: bool,
    /// A `hybrid` obstacle switched mode (or sign) at the step before this sample.
    pub switched: bool,
    /// Per obstacle, in scenario order.
    pub obstacles: Vec<ObstacleSample>,
}

/// One obstacle's part of a sample.
#[derive(Clone, Debug, Default, PartialEq, Serialize, JsonSchema, foxglove::Encode)]
pub struct ObstacleSample {
    /// The obstacle's name.
    pub name: String,
    /// `φ_o = ‖η − c_i‖² − R1²`, m².
    pub phi_o: f64,
    /// The region `φ_o` falls in.
    #[serde(serialize_with = "region_name")]
    #[schemars(schema_with = "region_schema")]
    pub region: Region,
    /// `S_p,i`.
    #[schemars(range(min = 0, max = 1))]
    pub s_p: f64,
    /// `r_od,i`, rad/s (0 when safe).
    pub r_od: f64,
    /// The circulation sign `s_i` used.
    #[schemars(schema_with = "sign_schema")]
    pub sign: f64,
    /// The centre `c_i` (in `I`), m.
    pub center: Xy,
    /// Distance from the vehicle to the repulsive circle, `‖η − c_i‖ − R2`, m (negative inside;
    /// `Obstacle::clearance`, as the report's `min_clearance_m`).
    pub clearance_m: f64,
    /// The avoidance mode (`circulate` only for a circulating `hybrid` obstacle).
    #[serde(serialize_with = "mode_name")]
    #[schemars(schema_with = "mode_schema")]
    pub mode: Mode,
}

/// The vehicle model's state at one instant (a fixed-wing's or a boat's; none for the
/// unicycle): the log's `/vehicle/NAME/plant` row.
#[derive(Clone, Debug, Default, PartialEq, Serialize, JsonSchema, foxglove::Encode)]
pub struct PlantSample {
    /// Time, s.
    pub t: f64,
    /// Bank angle `φ`, rad (fixed-wing; 0 for a boat).
    pub bank: f64,
    /// Bank command `φ_c = clamp(atan(u r_c / g), ±φ_max)`, rad (fixed-wing; 0 for a boat).
    pub bank_command: f64,
    /// Turn rate `ψ̇`, rad/s (`g tan φ / u` of a fixed-wing, a boat's yaw rate `r`).
    pub yaw_rate: f64,
    /// Rudder `δ`, rad (boat; 0 for a fixed-wing).
    pub rudder: f64,
    /// The turbulence at the vehicle, m/s (in `I`; zero without).
    pub gust: Xy,
}

#[allow(clippy::trivially_copy_pass_by_ref)] // serde's `serialize_with` signature
pub(crate) fn region_name<S: Serializer>(r: &Region, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(r.as_str())
}

fn region_schema(_: &mut SchemaGenerator) -> Schema {
    json_schema!({"enum": Region::ALL.map(Region::as_str)})
}

#[allow(clippy::trivially_copy_pass_by_ref)] // serde's `serialize_with` signature
fn mode_name<S: Serializer>(m: &Mode, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(m.as_str())
}

fn mode_schema(_: &mut SchemaGenerator) -> Schema {
    json_schema!({"enum": [Mode::Blend.as_str(), Mode::Circulate.as_str()]})
}

fn sign_schema(_: &mut SchemaGenerator) -> Schema {
    json_schema!({"enum": [-1.0, 1.0]})
}

impl Sample {
    /// The row of vehicle state `s` and its evaluation `ev` (with the parts `out` of the
    /// obstacles of `scenario`) at time `t`.
    pub fn new(
        t: f64,
        s: &VehicleState<f64>,
        ev: &Evaluation<f64>,
        out: &[ObstacleEval<f64>],
        scenario: &Scenario,
    ) -> Self {
        Self {
            t,
            x: s.position.x,
            y: s.position.y,
            psi: s.heading,
            rate: ev.rate,
            rate_unlimited: ev.rate_unlimited,
            r_pd: ev.r_pd,
            r_od: ev.r_od,
            dominant: ev.dominant.map_or(-1, |d| d as i64),
            w_p: ev.w_p,
            phi: ev.phi,
            distance: ev.distance(),
            heading_error: ev.heading_error(),
            m_pd: ev.m_pd.into(),
            m_pr: ev.m_pr.into(),
            singular: ev.flags.singular,
            infeasible: ev.flags.infeasible,
            saturated: ev.flags.saturated,
            filtered: ev.flags.filtered,
            switched: ev.flags.switched,
            obstacles: out
                .iter()
                .zip(scenario.obstacle_names())
                .zip(scenario.obstacles())
                .map(|((o, name), ob)| ObstacleSample {
                    name: name.clone(),
                    phi_o: o.phi_o,
                    region: o.region,
                    s_p: o.s_p,
                    r_od: o.r_od,
                    sign: o.sign,
                    center: ob.center_at(t).into(),
                    clearance_m: ob.clearance(o.phi_o),
                    mode: o.mode,
                })
                .collect(),
        }
    }

    /// The most inward region of any obstacle (safe when there are none).
    pub fn region(&self) -> Region {
        self.obstacles
            .iter()
            .map(|o| o.region)
            .max()
            .unwrap_or_default()
    }
}
