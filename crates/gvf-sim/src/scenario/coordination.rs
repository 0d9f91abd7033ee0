//! `[coordination]`: the vehicles keep prescribed phase differences on the closed path (a circle
//! or an ellipse) by each resizing its own copy of the path, through a consensus on its phase
//! errors with its neighbours ([`gvf_core::coordination`], `docs/cooperative.md`,
//! "Coordination").

use std::collections::BTreeMap;
use std::f64::consts::TAU;

use gvf_core::coordination::phase;
use gvf_core::math::Rot2;
use gvf_core::{LevelSet, Placed, Shape, TargetMotion, Vec2};
use serde::{Deserialize, Serialize};

use super::Vehicle;
use super::check::short;
use crate::error::{ScenarioError, ensure, positive};
use crate::law::LawName;
use crate::path::SimPath;

/// `coordination.topology`: whom each vehicle hears.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Topology {
    /// Every vehicle hears every other (the default).
    #[default]
    All,
    /// Vehicle `i` hears `i − 1` and `i + 1` (scenario order, the last next to the first).
    Ring,
    /// `coordination.neighbours`: each vehicle's list, by name.
    List,
}

impl Topology {
    /// The topology as written in a scenario (`"ring"`).
    pub fn as_str(self) -> &'static str {
        match self {
            Self::All => "all",
            Self::Ring => "ring",
            Self::List => "list",
        }
    }
}

/// `coordination.spacing`: the phase in which the places are kept.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum SpacingKind {
    /// The time phase: equal intervals of time along the path as a vehicle of the team's
    /// airspeed flies it in the (non-rotating) target frame, in the mean wind (the
    /// default; the angle itself where target and wind are still).
    #[default]
    Time,
    /// The polar angle about the path's centre (Paparazzi's `dcf`).
    Angle,
}

/// Points of the time-phase table over one turn.
const TABLE: usize = 2048;

/// `[coordination]`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CoordinationSpec {
    /// Whom each vehicle hears (default `"all"`).
    #[serde(default)]
    pub topology: Topology,
    /// The phase the places are kept in (default `"time"`).
    #[serde(default)]
    pub spacing: SpacingKind,
    /// With `topology = "list"`: vehicle name → the names it hears.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub neighbours: Option<BTreeMap<String, Vec<String>>>,
    /// Vehicle name → its place `ψ` on the path, rad along the direction of travel (only the
    /// differences count). Default: even, `ψ_i = 2π i / n` in scenario order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub phases: Option<BTreeMap<String, f64>>,
    /// The consensus gain `k`, m/rad.
    pub gain: f64,
    /// The saturation `U` of the correction of the path's mean radius, m (`0 < U < r̄`;
    /// default `r̄ / 4`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_correction: Option<f64>,
}

/// A validated `[coordination]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Coordination {
    /// The law's gain and saturation.
    pub law: gvf_core::Coordination<f64>,
    /// Each vehicle's place `ψ_i` on the path, rad, in scenario order.
    pub places: Vec<f64>,
    /// Each vehicle's neighbours (indices in scenario order), in name order: its sum of phase
    /// errors does not depend on the order of the scenario's vehicles.
    pub neighbours: Vec<Vec<usize>>,
    /// The path's centre in the target frame, m, and its rotation.
    centre: Vec2<f64>,
    rotation: Rot2<f64>,
    /// The path's mean radius `r̄` (`r`, or `√(a b)`), m.
    pub mean_radius: f64,
    /// The direction of travel `s`.
    direction: f64,
    /// With `spacing = "time"`: the time `G(θ_k)` (s) from polar angle 0 to `θ_k = 2π k / N`
    /// along the path, `k = 0..=N`.
    times: Option<Vec<f64>>,
}

impl Coordination {
    /// The phase `σ` (rad) of a point `q` of the target frame (m) on the path: `s atan2` of it
    /// in the path's own axes about its centre.
    /// With `spacing = "time"` this is `s 2π G(θ) / G(2π)` wrapped into `[−π, π)` (`G`
    /// interpolated linearly in the table), which grows at the same constant rate for every vehicle that flies the path.
    pub fn phase(&self, q: &Vec2<f64>) -> f64 {
        let angle = phase(&self.rotation.apply_inv(&(q - self.centre)), self.direction);
        let Some(g) = &self.times else {
            return angle;
        };
        if !angle.is_finite() {
            return angle;
        }
        // The polar angle θ in [0, 2π) (from atan2's (−π, π]; as `rem_euclid` gives it) and
        // its place in the table.
        let theta = self.direction * angle;
        let theta = if theta < 0.0 { theta + TAU } else { theta };
        let x = theta / TAU * TABLE as f64;
        let k = (x.floor() as usize).min(TABLE - 1);
        let f = x - k as f64;
        let time = g[k] + f * (g[k + 1] - g[k]);
        gvf_core::math::wrap_angle(self.direction * TAU * time / g[TABLE])
    }

    /// How far vehicle `j` should lead vehicle `i`, `Δ_ij = ψ_j − ψ_i`, rad.
    pub fn lead(&self, i: usize, j: usize) -> f64 {
        self.places[j] - self.places[i]
    }

    /// Validates `spec` for `vehicles` on `path` (`[path] direction`) in the frame of `target`
    /// in the mean wind `wind` (m/s).
    pub(super) fn from_spec(
        spec: &CoordinationSpec,
        path: &SimPath,
        direction: i8,
        vehicles: &[Vehicle],
        target: &TargetMotion<f64>,
        wind: Vec2<f64>,
    ) -> Result<Self, ScenarioError> {
        let (centre, rotation, mean_radius, least_radius) = closed(path)?;
        let n = vehicles.len();
        ensure(
            n >= 2,
            "coordination",
            "needs at least two [[vehicles]] to space",
        )?;
        for (i, v) in vehicles.iter().enumerate() {
            ensure(
                v.law == LawName::Gvf,
                format!("vehicles[{i}].law"),
                format!(
                    "law = \"{}\" cannot be coordinated; only law = \"gvf\" flies a resized path",
                    v.law.as_str()
                ),
            )?;
        }
        let gain = positive("coordination.gain", spec.gain)?;
        let max_correction = positive(
            "coordination.max_correction",
            spec.max_correction.unwrap_or(mean_radius / 4.0),
        )?;
        ensure(
            max_correction < mean_radius,
            "coordination.max_correction",
            format!(
                "{} m; must be less than the path's mean radius {} m",
                short(max_correction),
                short(mean_radius)
            ),
        )?;
        let law = gvf_core::Coordination::new(gain, max_correction)
            .map_err(|e| ScenarioError::core("coordination", e))?;
        let index: BTreeMap<&str, usize> = (vehicles.iter().enumerate())
            .map(|(i, v)| (v.name.as_str(), i))
            .collect();
        let places = places(spec, vehicles, &index)?;
        check_room(spec, vehicles, &places, least_radius)?;
        let mut neighbours = neighbours(spec, n, &index)?;
        check_connected(&neighbours, vehicles)?;
        for list in &mut neighbours {
            list.sort_by(|&a, &b| vehicles[a].name.cmp(&vehicles[b].name));
        }
        let times = match spec.spacing {
            SpacingKind::Angle => None,
            SpacingKind::Time => {
                ensure(
                    target.turn_rate == 0.0,
                    "coordination.spacing",
                    format!(
                        "\"time\" needs a target frame that does not rotate (target.turn_rate = {}); give spacing = \"angle\"",
                        short(target.turn_rate)
                    ),
                )?;
                let speed = vehicles.iter().map(|v| v.speed).sum::<f64>() / n as f64;
                // The target's velocity relative to the air, in the target frame's axes.
                let drift = Rot2::new(target.heading).apply_inv(&(target.velocity - wind));
                Some(times_along(path, centre, rotation, direction, speed, drift))
            }
        };
        Ok(Self {
            law,
            places,
            neighbours,
            centre,
            rotation: Rot2::new(rotation),
            mean_radius,
            direction: f64::from(direction),
            times,
        })
    }
}

/// The time `G(θ_k)` (s) a vehicle of airspeed `speed` (m/s) takes along the closed `path` from
/// polar angle 0 to `θ_k = 2π k / N` about `centre` (axes rotated by `rotation`), travelled in
/// `direction`, in a frame that drifts at `drift` (m/s) relative to the air. On the path its
/// velocity relative to the frame is `c τ`, `τ = s E n` the unit tangent (`n = ∇φ / ‖∇φ‖`),
/// with `‖c τ + drift‖ = u`: `c = −drift·τ + √(u² − (drift·n)²)`. The polar angle then turns at
/// `|dθ/dt| = c |τ·e_θ| / ρ`, so `G` is the integral of `ρ / (c |τ·e_θ|)` over `θ` (trapezoids).
fn times_along(
    path: &SimPath,
    centre: Vec2<f64>,
    rotation: f64,
    direction: i8,
    speed: f64,
    drift: Vec2<f64>,
) -> Vec<f64> {
    let rot = Rot2::new(rotation);
    let s = f64::from(direction);
    let rate = |k: usize| {
        let theta = TAU * k as f64 / TABLE as f64;
        let (sin, cos) = theta.sin_cos();
        let e_r = rot.apply(&Vec2::new(cos, sin));
        let e_theta = rot.apply(&Vec2::new(-sin, cos));
        // Where the ray at θ meets φ = 0: φ(centre + ρ e_r) is a ρ² − a b on a circle or an
        // ellipse (q homogeneous of degree two), so ρ = √(−φ(centre) / (φ(centre + e_r) − φ(centre))).
        let at_centre = path.eval(&centre).value;
        let rho = (-at_centre / (path.eval(&(centre + e_r)).value - at_centre)).sqrt();
        let grad = path.eval(&(centre + e_r * rho)).gradient;
        let n = grad / grad.norm();
        let tau = gvf_core::math::perp(&n) * s;
        let c = -drift.dot(&tau) + (speed * speed - drift.dot(&n).powi(2)).sqrt();
        rho / (c * tau.dot(&e_theta).abs())
    };
    let mut g = Vec::with_capacity(TABLE + 1);
    let (mut total, mut last) = (0.0, rate(0));
    g.push(0.0);
    for k in 1..=TABLE {
        let next = rate(k);
        total += 0.5 * (last + next) * TAU / TABLE as f64;
        g.push(total);
        last = next;
    }
    g
}

/// The path's centre, rotation, mean radius `r̄` and least radius (circle: `r`, `r`, ellipse:
/// `√(a b)`, `min(a, b)`), or the error: only a circle or an ellipse has an angular spacing.
fn closed(path: &SimPath) -> Result<(Vec2<f64>, f64, f64, f64), ScenarioError> {
    let refuse = |kind: &str| {
        ScenarioError::new(
            "coordination",
            format!(
                "spaces vehicles by their angle on a circle or an ellipse; path.kind = \"{kind}\" has none"
            ),
        )
    };
    match path {
        SimPath::Builtin(Placed {
            shape,
            offset,
            rotation,
        }) => {
            let (mean, least) = match shape {
                Shape::Circle(c) => (c.radius(), c.radius()),
                Shape::Ellipse(e) => {
                    let (a, b) = e.axes();
                    ((a * b).sqrt(), a.min(b))
                }
                Shape::Line(_) => return Err(refuse("line")),
                Shape::Sinusoid(_) => return Err(refuse("sinusoid")),
            };
            Ok((*offset, *rotation, mean, least))
        }
        SimPath::Formula(_) => Err(refuse("expr")),
    }
}

/// Each vehicle's place `ψ_i`: `coordination.phases`, else `2π i / n`.
fn places(
    spec: &CoordinationSpec,
    vehicles: &[Vehicle],
    index: &BTreeMap<&str, usize>,
) -> Result<Vec<f64>, ScenarioError> {
    let n = vehicles.len();
    let Some(given) = &spec.phases else {
        return Ok((0..n).map(|i| TAU * i as f64 / n as f64).collect());
    };
    let mut places = vec![None; n];
    for (name, &psi) in given {
        let i = *index.get(name.as_str()).ok_or_else(|| {
            ScenarioError::new(
                format!("coordination.phases.{name}"),
                format!("no vehicle named {name:?}"),
            )
        })?;
        places[i] = Some(psi);
    }
    let places: Vec<f64> = (places.iter().zip(vehicles))
        .map(|(p, v)| {
            p.ok_or_else(|| {
                ScenarioError::new(
                    "coordination.phases",
                    format!("no place for vehicle {:?} (give every vehicle one)", v.name),
                )
            })
        })
        .collect::<Result<_, _>>()?;
    for i in 0..n {
        for j in 0..i {
            let apart = gvf_core::math::wrap_angle(places[i] - places[j]).abs();
            ensure(
                apart > 1e-9,
                format!("coordination.phases.{}", vehicles[i].name),
                format!(
                    "the same place on the closed path as {:?}; no two vehicles can be there",
                    vehicles[j].name
                ),
            )?;
        }
    }
    Ok(places)
}

/// Refuses places two vehicles with a separation cannot keep: their chord on the path
/// (`2 ρ sin(|ψ_i − ψ_j| / 2)` with `ρ` the least radius, a lower bound on an ellipse) within
/// the pair's repulsive radius.
fn check_room(
    spec: &CoordinationSpec,
    vehicles: &[Vehicle],
    places: &[f64],
    least_radius: f64,
) -> Result<(), ScenarioError> {
    let key = if spec.phases.is_some() {
        "coordination.phases"
    } else {
        "coordination"
    };
    for i in 0..vehicles.len() {
        for j in 0..i {
            let Some(radius) = [&vehicles[i], &vehicles[j]]
                .iter()
                .filter_map(|v| v.separation.map(|s| s.repulsive_radius))
                .reduce(f64::max)
            else {
                continue;
            };
            let apart = gvf_core::math::wrap_angle(places[i] - places[j]).abs();
            let chord = 2.0 * least_radius * (apart / 2.0).sin();
            ensure(
                chord > radius,
                key,
                format!(
                    "cannot be met: {:?} and {:?} would be {} m apart on the path, within their separation's repulsive radius {} m",
                    vehicles[j].name,
                    vehicles[i].name,
                    short(chord),
                    short(radius)
                ),
            )?;
        }
    }
    Ok(())
}

/// Each vehicle's neighbours by `coordination.topology`.
fn neighbours(
    spec: &CoordinationSpec,
    n: usize,
    index: &BTreeMap<&str, usize>,
) -> Result<Vec<Vec<usize>>, ScenarioError> {
    let listed = spec.neighbours.as_ref();
    ensure(
        (spec.topology == Topology::List) == listed.is_some(),
        "coordination.neighbours",
        if listed.is_some() {
            format!(
                "only with topology = \"list\" (topology = \"{}\")",
                spec.topology.as_str()
            )
        } else {
            "required for topology = \"list\"".to_string()
        },
    )?;
    Ok(match spec.topology {
        Topology::All => (0..n)
            .map(|i| (0..n).filter(|&j| j != i).collect())
            .collect(),
        Topology::Ring => (0..n)
            .map(|i| {
                let mut r = vec![(i + n - 1) % n, (i + 1) % n];
                r.dedup();
                r
            })
            .collect(),
        Topology::List => {
            let mut out = vec![Vec::new(); n];
            for (name, list) in listed.into_iter().flatten() {
                let key = format!("coordination.neighbours.{name}");
                let i = *index.get(name.as_str()).ok_or_else(|| {
                    ScenarioError::new(&key, format!("no vehicle named {name:?}"))
                })?;
                for (k, other) in list.iter().enumerate() {
                    let key = format!("{key}[{k}]");
                    let j = *index.get(other.as_str()).ok_or_else(|| {
                        ScenarioError::new(&key, format!("no vehicle named {other:?}"))
                    })?;
                    ensure(j != i, &key, "a vehicle is not its own neighbour")?;
                    ensure(
                        !out[i].contains(&j),
                        &key,
                        format!("{other:?} is listed twice"),
                    )?;
                    out[i].push(j);
                }
            }
            out
        }
    })
}

/// Refuses links through which the consensus cannot reach agreement: a directed consensus on
/// the phase errors converges when some vehicle (a root) is heard, directly or through others,
/// by every other (a spanning tree of "hears" links, `docs/cooperative.md`, "Coordination");
/// two vehicles that hear nobody, or two groups that never hear each other, have none.
fn check_connected(neighbours: &[Vec<usize>], vehicles: &[Vehicle]) -> Result<(), ScenarioError> {
    let n = neighbours.len();
    // The vehicles that hear `root`, directly or through others (those its phase reaches).
    let following = |root: usize| {
        let mut reached = vec![false; n];
        reached[root] = true;
        let mut stack = vec![root];
        while let Some(j) = stack.pop() {
            for i in 0..n {
                if !reached[i] && neighbours[i].contains(&j) {
                    reached[i] = true;
                    stack.push(i);
                }
            }
        }
        reached
    };
    if (0..n).any(|r| following(r).iter().all(|&x| x)) {
        return Ok(());
    }
    // Say which vehicles the first one's phase never reaches.
    let apart: Vec<&str> = (following(0).iter().zip(vehicles))
        .filter(|(r, _)| !**r)
        .map(|(_, v)| v.name.as_str())
        .collect();
    Err(ScenarioError::new(
        "coordination.neighbours",
        format!(
            "not connected: no vehicle is heard, directly or through others, by every other (none of {} hears {:?})",
            apart.join(", "),
            vehicles[0].name
        ),
    ))
}
