//! `vehicles[i].separation`: the other vehicles of the scenario as moving circular obstacles of
//! vehicle `i` (`docs/cooperative.md`, "Separation").

use gvf_core::{Circulation, Obstacle, Vec2};
use serde::{Deserialize, Serialize};

use super::check::short;
use crate::error::{ScenarioError, ensure, positive};
use crate::law::LawName;

/// `vehicles[i].separation`: how far vehicle `i` keeps from every other vehicle.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SeparationSpec {
    /// `R1`, m: another vehicle closer than this is avoided (the reactive circle around it).
    pub reactive_radius: f64,
    /// `R2`, m (`0 < R2 < R1`): the distance the vehicle must never come within (the
    /// repulsive circle; an entry is a separation lost).
    pub repulsive_radius: f64,
    /// Which way it circulates around another vehicle (default `"auto"`).
    #[serde(default = "auto", skip_serializing_if = "is_auto")]
    pub circulation: Circulation,
    /// Its own `k_o1`, 1/m² (default `gains.k_o1`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_o1: Option<f64>,
    /// Its own `k_o2`, 1/s (default `gains.k_o2`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_o2: Option<f64>,
}

fn auto() -> Circulation {
    Circulation::Auto
}

#[allow(clippy::trivially_copy_pass_by_ref)] // serde's `skip_serializing_if` signature
fn is_auto(c: &Circulation) -> bool {
    *c == Circulation::Auto
}

/// A validated `separation`: the obstacle another vehicle is to this one, placed where that
/// vehicle is seen ([`Separation::obstacle`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Separation {
    /// `R1`, m.
    pub reactive_radius: f64,
    /// `R2`, m.
    pub repulsive_radius: f64,
    /// The circulation around another vehicle.
    pub circulation: Circulation,
    /// `(k_o1, k_o2)`.
    pub gains: (f64, f64),
}

impl Separation {
    /// `spec` of `[[vehicles]]` entry `pre` flying `law`, with the scenario's `(k_o1, k_o2)`.
    pub(super) fn from_spec(
        spec: &SeparationSpec,
        pre: &str,
        law: LawName,
        gains: (f64, f64),
    ) -> Result<Self, ScenarioError> {
        let key = |k: &str| format!("{pre}.separation.{k}");
        ensure(
            law.avoids(),
            format!("{pre}.separation"),
            format!(
                "law = \"{}\" does not avoid; only law = \"gvf\" keeps a separation",
                law.as_str()
            ),
        )?;
        let r1 = positive(&key("reactive_radius"), spec.reactive_radius)?;
        let r2 = positive(&key("repulsive_radius"), spec.repulsive_radius)?;
        ensure(
            r2 < r1,
            key("repulsive_radius"),
            format!(
                "{} m; must be less than {} = {} m",
                short(r2),
                key("reactive_radius"),
                short(r1)
            ),
        )?;
        let k_o1 = spec.k_o1.unwrap_or(gains.0);
        ensure(
            k_o1 >= 0.0,
            key("k_o1"),
            format!("{}; must be >= 0", short(k_o1)),
        )?;
        let k_o2 = positive(&key("k_o2"), spec.k_o2.unwrap_or(gains.1))?;
        Ok(Self {
            reactive_radius: r1,
            repulsive_radius: r2,
            circulation: spec.circulation,
            gains: (k_o1, k_o2),
        })
    }

    /// The obstacle another vehicle is, seen at time `t` (s) at `position` (m) with ground
    /// velocity `velocity` (m/s): its centre moves on at that velocity, `c(τ) = position +
    /// velocity (τ − t)`, the constant-velocity obstacle of (20)–(25) (the relative-velocity
    /// field `m_or = u m + w − v_j`). `None` when the position or velocity is not finite.
    pub fn obstacle(
        &self,
        t: f64,
        position: Vec2<f64>,
        velocity: Vec2<f64>,
    ) -> Option<Obstacle<f64>> {
        Obstacle::new(
            position - velocity * t,
            self.reactive_radius,
            self.repulsive_radius,
        )
        .and_then(|o| o.with_velocity(velocity))
        .and_then(|o| o.with_gains(self.gains.0, self.gains.1))
        .map(|o| o.with_circulation(self.circulation))
        .ok()
    }
}

/// A warning per vehicle with a separation and no turn-rate limit: near another vehicle of its
/// airspeed flying almost parallel, the denominator `u m_or · m` of (24) is near zero and the
/// command unbounded (`docs/cooperative.md`, "Where it fails").
pub(super) fn separation_warnings(vehicles: &[super::Vehicle]) -> Vec<String> {
    (vehicles.iter())
        .filter(|v| v.separation.is_some() && v.max_turn_rate.is_none())
        .map(|v| {
            format!(
                "vehicle {}: a separation without a turn-rate limit; near another vehicle flying parallel at its speed the avoidance command is unbounded (give max_turn_rate or a model with a bank or rudder limit)",
                v.name
            )
        })
        .collect()
}
