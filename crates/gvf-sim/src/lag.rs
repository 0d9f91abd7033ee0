//! What the law knows of a vehicle model's turn-rate response ([`gvf_core::Lag`]): its lag, its
//! settling when the response saturates, and the loop's period and latency
//! (`docs/real-vehicles.md`).

use gvf_core::Lag;

use crate::autopilot::Sampling;
use crate::plant::Plant;

/// The lag of `plant` in a loop `sampling` with steps of `dt` (s):
/// - fixed-wing: `τ = τ_φ` (the bank's, which is the turn rate's for small banks,
///   `ψ̇ = g tan φ / u ≈ g φ / u`), a reversal of the bank at the roll-rate limit in
///   `2 φ_max / p_max`;
/// - boat: the rudder loop `δ = r_c / K + k_r (r_c − r)` closes the Nomoto yaw into
///   `T/(1 + K k_r) ṙ + r = r_c`, so `τ = T / (1 + K k_r)`; a saturated rudder leaves the open
///   loop's `T`;
/// - unicycle: none;
///
/// with the period `every · dt` and latency `delay · dt` of the loop (0 without one).
pub fn lag_of(plant: &Plant, sampling: Option<&Sampling>, dt: f64) -> Lag<f64> {
    let (tau, reversal) = match *plant {
        Plant::Unicycle => (0.0, 0.0),
        Plant::FixedWing {
            bank_time_constant,
            max_bank,
            max_roll_rate,
        } => (bank_time_constant, 2.0 * max_bank / max_roll_rate),
        Plant::Boat {
            yaw_time_constant,
            rudder_gain,
            yaw_rate_gain,
            ..
        } => (
            yaw_time_constant / (1.0 + rudder_gain * yaw_rate_gain),
            yaw_time_constant,
        ),
    };
    #[allow(clippy::cast_precision_loss)] // step counts far below 2^52
    let (period, latency) =
        sampling.map_or((0.0, 0.0), |s| (s.every as f64 * dt, s.delay as f64 * dt));
    Lag::new(tau, reversal, period, latency).expect("validated model and loop")
}
