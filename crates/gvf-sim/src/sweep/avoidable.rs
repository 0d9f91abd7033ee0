//! Avoidable starts: those from which a full-rate turn keeps out of an obstacle's repulsive
//! circle even when the vehicle starts heading straight at its centre (the acceptance of the
//! `hybrid` mode counts entries from these starts only, `docs/hybrid-avoidance.md`).
//!
//! Heading at the centre from distance `d`, a full-rate turn of radius `ρ` follows a circle
//! whose centre is `√(d² + ρ²)` from the obstacle's, so its closest approach to that centre is
//! `√(d² + ρ²) − ρ`. It stays outside the repulsive circle when that is at least `R2`:
//!
//! `d² ≥ R2² + 2 R2 ρ`,  `ρ = V / r_max`,  `V = u + ‖w − v_i‖`,
//!
//! with `u` the airspeed, `w` the wind and `v_i` the obstacle's velocity (`V` bounds the speed
//! relative to the obstacle, so a larger `ρ` than any heading gives: an avoidable start is
//! avoidable for every heading), `r_max` the vehicle's `max_turn_rate` or, without one, the
//! `hybrid` barrier's 2 rad/s. `d` is measured at `t = 0`; a start inside the repulsive circle
//! is never avoidable.
//!
//! For a vehicle whose turn rate lags its command (a fixed-wing, a boat, a sampled loop) the
//! turning circle is reached only after the rate has settled: `R2` is replaced by `R2 + μ`, the
//! margin of the lagged barrier ([`gvf_core::Lag::margin`] at `V`, from wings level), so that
//! the set is the one the `hybrid` mode guarantees on that vehicle (`docs/real-vehicles.md`).

use gvf_core::hybrid::DEFAULT_TURN_RATE;

use crate::Scenario;

/// Whether `d² ≥ R2² + 2 R2 ρ`: from distance `d` (m) to the centre, a turn of radius `ρ` (m)
/// begun head-on keeps out of the circle of radius `r2` (m).
pub fn clears_head_on(d: f64, r2: f64, rho: f64) -> bool {
    d * d >= r2 * r2 + 2.0 * r2 * rho
}

/// Per obstacle of `scenario`, whether the start of vehicle `vehicle` is avoidable.
pub fn avoidable(scenario: &Scenario, vehicle: usize) -> Vec<bool> {
    let v = &scenario.vehicles()[vehicle];
    let r_max = v.max_turn_rate.unwrap_or(DEFAULT_TURN_RATE);
    let start = v.start.position;
    let wind = scenario.wind();
    scenario
        .obstacles()
        .iter()
        .map(|o| {
            let drift = (wind - o.velocity()).norm();
            let speed = v.speed + drift;
            let margin = v.lag.margin(speed, drift, 0.0, r_max);
            let d = (start - o.center()).norm();
            d >= o.repulsive_radius()
                && clears_head_on(d, o.repulsive_radius() + margin, speed / r_max)
        })
        .collect()
}
