//! Validation warnings: what the guarantees assume that a scenario may break.

use gvf_core::{Circulation, Gains, Obstacle, Vec2};

use super::Vehicle;
use crate::law::LawName;

/// Most overlap warnings listed; the rest are counted in one more.
const MAX_OVERLAP_WARNINGS: usize = 20;

/// A warning for each pair of obstacles (named `names`) whose reactive areas overlap at their
/// closest within `duration` (s), at most [`MAX_OVERLAP_WARNINGS`] and a count of the rest.
pub(super) fn overlap_warnings(
    obstacles: &[Obstacle<f64>],
    names: &[String],
    duration: f64,
) -> Vec<String> {
    let mut warnings = Vec::new();
    let mut overlaps = 0usize;
    for i in 0..obstacles.len() {
        for j in i + 1..obstacles.len() {
            let (a, b) = (&obstacles[i], &obstacles[j]);
            let d = closest_distance(a, b, duration);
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
    warnings
}

/// The assumptions of the `hybrid` mode's no-entry guarantee (`docs/hybrid-avoidance.md`) that
/// a scenario breaks, one warning each: the turn condition of a head-on approach from the
/// reactive circle, `√(R1² + ρ²) − ρ − R2 ≥ π ‖d‖ / r_max` and `(u − ‖d‖) R1 ≥ (2 + π) ρ ‖d‖`
/// with `ρ = u / r_max` and the drift `d = w − v_i` (without a limit `r_max` = 2 rad/s, the rate
/// the barrier assumes; with `d = 0` it is `ρ ≤ (R1² − R2²) / (2 R2)`), and a drift `d ≠ 0`, for
/// which the barrier is best effort only.
pub(super) fn hybrid_warnings(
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
pub(super) fn lag_warnings(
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
pub(super) fn closest_distance(a: &Obstacle<f64>, b: &Obstacle<f64>, duration: f64) -> f64 {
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
