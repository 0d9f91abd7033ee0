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

/// The evaluation's fields as the std side shows them, declared once: the log's [`Sample`]
/// row, Python's `gvf.Evaluation` getters and signals come from this table, and tests hold
/// the batch columns (`Guidance.course_rates`), the `.pyi` stub and the C ABI's
/// `GvfEvaluation` to it.
///
/// Calls `$callback!` with one entry per field, in the row's order:
/// `#[schema attributes] name: kind = |ev| value, "unit", "doc";` where `kind` is `real`
/// (`f64`), `index` (`Option<usize>`, −1 for none in the log), `vector` (`Vec2<f64>`) or
/// `flag` (`bool`), `value` reads the field from an `&Evaluation<f64>` and `unit` is empty
/// for a pure number.
#[macro_export]
macro_rules! evaluation_fields {
    ($callback:ident) => {
        $callback! {
            rate: real = |e| e.rate, "rad/s",
                "The commanded turn rate `r` (after the optional limit), rad/s.";
            rate_unlimited: real = |e| e.rate_unlimited, "rad/s",
                "`r_d`, the composite rate before the limit, rad/s.";
            r_pd: real = |e| e.r_pd, "rad/s", "The path law's rate `r_pd`, rad/s.";
            r_od: real = |e| e.r_od, "rad/s",
                "The dominant obstacle's `r_od`, rad/s (0 when none).";
            #[schemars(range(min = -1))]
            dominant: index = |e| e.dominant, "", "Index of the dominant obstacle, −1 when none.";
            #[schemars(range(min = 0, max = 1))]
            w_p: real = |e| e.w_p, "",
                "The path weight `W_p = Π_i S_p,i` (`S_p` with one obstacle).";
            phi: real = |e| e.phi, "", "`φ` at the vehicle.";
            #[schemars(with = "Option<f64>")]
            distance: real = |e| e.distance(), "m",
                "Distance estimate `|φ| / ‖∇φ‖`, m; null where `∇φ = 0`.";
            heading_error: real = |e| e.heading_error(), "rad",
                "Angle from `m_pd` to `m_pr`, rad.";
            m_pd: vector = |e| e.m_pd, "", "The path field `m_pd` (in `I`).";
            m_pr: vector = |e| e.m_pr, "m/s", "The relative velocity `m_pr` (in `I`), m/s.";
            singular: flag = |e| e.flags.singular, "",
                "A degenerate point: the affected law held the course.";
            infeasible: flag = |e| e.flags.infeasible, "",
                "The path law's denominator was clamped.";
            saturated: flag = |e| e.flags.saturated, "",
                "The commanded rate is the turn-rate limit.";
            filtered: flag = |e| e.flags.filtered, "",
                "A `hybrid` obstacle's barrier filter changed the commanded rate.";
            switched: flag = |e| e.flags.switched, "",
                "A `hybrid` obstacle switched mode (or sign) at the step boundary before this evaluation.";
        }
    };
}

/// One field of [`evaluation_fields!`](crate::evaluation_fields).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Field {
    /// The field's name (the log's, Python's).
    pub name: &'static str,
    /// `real`, `index`, `vector` or `flag`.
    pub kind: &'static str,
    /// Its unit, empty for a pure number.
    pub unit: &'static str,
    /// What it is.
    pub doc: &'static str,
}

macro_rules! field_table {
    ($($(#[$meta:meta])* $name:ident: $kind:ident = |$e:ident| $get:expr, $unit:literal, $doc:literal;)*) => {
        /// The fields of [`evaluation_fields!`](crate::evaluation_fields), in order.
        pub const EVALUATION_FIELDS: &[Field] = &[$(Field {
            name: stringify!($name),
            kind: stringify!($kind),
            unit: $unit,
            doc: $doc,
        },)*];
    };
}
evaluation_fields!(field_table);

/// The sample row: a muncher, so that the derives see each kind's concrete type.
macro_rules! sample_struct {
    (@ [$($acc:tt)*]) => {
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
            $($acc)*
            /// Per obstacle, in scenario order.
            pub obstacles: Vec<ObstacleSample>,
        }
    };
    (@ [$($acc:tt)*] $(#[$meta:meta])* $name:ident: real = |$e:ident| $get:expr,
        $unit:literal, $doc:literal; $($rest:tt)*) => {
        sample_struct!(@ [$($acc)* #[doc = $doc] $(#[$meta])* pub $name: f64,] $($rest)*);
    };
    (@ [$($acc:tt)*] $(#[$meta:meta])* $name:ident: index = |$e:ident| $get:expr,
        $unit:literal, $doc:literal; $($rest:tt)*) => {
        sample_struct!(@ [$($acc)* #[doc = $doc] $(#[$meta])* pub $name: i64,] $($rest)*);
    };
    (@ [$($acc:tt)*] $(#[$meta:meta])* $name:ident: vector = |$e:ident| $get:expr,
        $unit:literal, $doc:literal; $($rest:tt)*) => {
        sample_struct!(@ [$($acc)* #[doc = $doc] $(#[$meta])* pub $name: Xy,] $($rest)*);
    };
    (@ [$($acc:tt)*] $(#[$meta:meta])* $name:ident: flag = |$e:ident| $get:expr,
        $unit:literal, $doc:literal; $($rest:tt)*) => {
        sample_struct!(@ [$($acc)* #[doc = $doc] $(#[$meta])* pub $name: bool,] $($rest)*);
    };
    ($($entries:tt)*) => { sample_struct!(@ [] $($entries)*); };
}
evaluation_fields!(sample_struct);

macro_rules! sample_row {
    ($($(#[$meta:meta])* $name:ident: $kind:ident = |$e:ident| $get:expr, $unit:literal, $doc:literal;)*) => {
        impl Sample {
            /// The row of state `s` and evaluation `ev` at time `t` with the obstacles' parts.
            fn row(t: f64, s: &VehicleState<f64>, ev: &Evaluation<f64>, obstacles: Vec<ObstacleSample>) -> Self {
                Self {
                    t,
                    x: s.position.x,
                    y: s.position.y,
                    psi: s.heading,
                    $($name: sample_row!(@$kind (|$e: &Evaluation<f64>| $get)(ev)),)*
                    obstacles,
                }
            }
        }
    };
    (@index $v:expr) => { $v.map_or(-1, |d| d as i64) };
    (@vector $v:expr) => { Xy::from($v) };
    (@$kind:ident $v:expr) => { $v };
}
evaluation_fields!(sample_row);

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
        let obstacles = out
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
            .collect();
        Self::row(t, s, ev, obstacles)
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

/// One vehicle's part of a [`TeamSample`].
#[derive(Clone, Debug, Default, PartialEq, Serialize, JsonSchema, foxglove::Encode)]
pub struct MemberSample {
    /// The vehicle's name.
    pub name: String,
    /// Its phase `σ_i` on the path at its true position, rad.
    pub phase: f64,
    /// Its place error against the others, `max_j |e_ij|` over every other vehicle, degrees.
    pub place_error_deg: f64,
    /// The correction `u_i` of its path's mean radius in force, m.
    pub correction: f64,
}

/// A coordinated team at one instant (`docs/cooperative.md`, "Coordination"): the log's
/// `/team` channel.
#[derive(Clone, Debug, Default, PartialEq, Serialize, JsonSchema, foxglove::Encode)]
pub struct TeamSample {
    /// Time, s.
    pub t: f64,
    /// The spacing error, the largest `|e_ij|` over every pair, degrees.
    pub spacing_error_deg: f64,
    /// Every vehicle, in scenario order.
    pub members: Vec<MemberSample>,
}
