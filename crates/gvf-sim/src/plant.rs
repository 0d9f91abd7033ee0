//! The vehicle models (`docs/vehicle-models.md`): each an ODE in the state `(η, ψ, x)`, with
//! `x` the model's own state (the bank angle of the fixed-wing, the yaw rate of the boat, none
//! for the unicycle), driven by the law's turn-rate command `r_c` and integrated by the same
//! fixed-step RK4 as the core's unicycle.
//!
//! The plants live here, not in the no_std core: they are what the simulation flies in place of
//! a real vehicle; firmware runs the law (the core) on the real one and has no use for them.

use gvf_core::{Vec2, VehicleState};

/// Standard gravity `g`, m/s².
pub const GRAVITY: f64 = 9.80665;

/// A vehicle model and its parameters (validated by the scenario).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Plant {
    /// `η̇ = u m(ψ) + w`, `ψ̇ = r_c`: the turn rate is the command.
    Unicycle,
    /// Coordinated turn `ψ̇ = g tan φ / u`; the bank `φ` follows `φ_c = atan(u r_c / g)`
    /// (clamped to `±max_bank`) with a first-order lag, its rate clamped to `±max_roll_rate`.
    FixedWing {
        /// `τ_φ`, s.
        bank_time_constant: f64,
        /// `φ_max`, rad, in `(0, π/2)`.
        max_bank: f64,
        /// `p_max`, rad/s.
        max_roll_rate: f64,
    },
    /// First-order Nomoto yaw `T ṙ + r = K δ`, `ψ̇ = r`, the rudder
    /// `δ = clamp(r_c / K + k_r (r_c − r), ±δ_max)`.
    Boat {
        /// Nomoto `T`, s.
        yaw_time_constant: f64,
        /// Nomoto `K`, 1/s (steady yaw rate per radian of rudder).
        rudder_gain: f64,
        /// `δ_max`, rad.
        max_rudder: f64,
        /// `k_r`, rad of rudder per rad/s of yaw-rate error (s).
        yaw_rate_gain: f64,
    },
}

/// A plant's state: the pose `(η, ψ)` and the model's own state `x` (bank angle `φ`, rad, of a
/// fixed-wing; yaw rate `r`, rad/s, of a boat; 0 for the unicycle).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantState {
    /// Position `η` (m) and heading `ψ` (rad, in `[−π, π)`).
    pub pose: VehicleState<f64>,
    /// `φ` (rad) or `r` (rad/s); 0 for the unicycle.
    pub internal: f64,
}

impl PlantState {
    /// At rest in its own state (wings level, no yaw rate) at `pose`.
    pub fn at(pose: VehicleState<f64>) -> Self {
        Self {
            pose,
            internal: 0.0,
        }
    }
}

impl Plant {
    /// The model's name as the scenario spells it.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Unicycle => "unicycle",
            Self::FixedWing { .. } => "fixed-wing",
            Self::Boat { .. } => "boat",
        }
    }

    /// The steady turn rate the model cannot exceed at airspeed `speed`, rad/s: `g tan φ_max / u`
    /// (fixed-wing), `K δ_max` (boat); none for the unicycle.
    pub fn implied_max_turn_rate(&self, speed: f64) -> Option<f64> {
        match *self {
            Self::Unicycle => None,
            Self::FixedWing { max_bank, .. } => Some(GRAVITY * max_bank.tan() / speed),
            Self::Boat {
                rudder_gain,
                max_rudder,
                ..
            } => Some(rudder_gain * max_rudder),
        }
    }

    /// The fixed-wing's bank command for the rate `r_c` at airspeed `speed`,
    /// `clamp(atan(u r_c / g), ±φ_max)`, rad.
    pub fn bank_command(max_bank: f64, speed: f64, rate: f64) -> f64 {
        (speed * rate / GRAVITY).atan().clamp(-max_bank, max_bank)
    }

    /// The boat's rudder for the rate reference `r_c` at yaw rate `r`, rad.
    pub fn rudder(rudder_gain: f64, max_rudder: f64, yaw_rate_gain: f64, rate: f64, r: f64) -> f64 {
        (rate / rudder_gain + yaw_rate_gain * (rate - r)).clamp(-max_rudder, max_rudder)
    }

    /// `(ψ̇, ẋ)` at the model state `x` under the command `rate`, at airspeed `speed`.
    #[inline]
    fn turn(&self, speed: f64, x: f64, rate: f64) -> (f64, f64) {
        match *self {
            Self::Unicycle => (rate, 0.0),
            Self::FixedWing {
                bank_time_constant,
                max_bank,
                max_roll_rate,
            } => {
                let target = Self::bank_command(max_bank, speed, rate);
                let roll = ((target - x) / bank_time_constant).clamp(-max_roll_rate, max_roll_rate);
                (GRAVITY * x.tan() / speed, roll)
            }
            Self::Boat {
                yaw_time_constant,
                rudder_gain,
                max_rudder,
                yaw_rate_gain,
            } => {
                let delta = Self::rudder(rudder_gain, max_rudder, yaw_rate_gain, rate, x);
                (x, (rudder_gain * delta - x) / yaw_time_constant)
            }
        }
    }

    /// The turn rate `ψ̇` of the state `x` at airspeed `speed`, rad/s.
    pub fn yaw_rate(&self, speed: f64, x: f64, command: f64) -> f64 {
        match self {
            Self::Unicycle => command,
            Self::FixedWing { .. } => GRAVITY * x.tan() / speed,
            Self::Boat { .. } => x,
        }
    }

    /// One classical RK4 step of length `dt` (s) from `(t, s)` at airspeed `speed` in the wind
    /// `wind` (held over the step), the command `control(t, pose) -> r_c` evaluated at every
    /// stage (a held command is a constant closure). The heading is wrapped into `[−π, π)`.
    pub fn rk4_step<F: FnMut(f64, &VehicleState<f64>) -> f64>(
        &self,
        speed: f64,
        wind: Vec2<f64>,
        t: f64,
        dt: f64,
        s: &PlantState,
        mut control: F,
    ) -> PlantState {
        let f = |s: &PlantState, rate: f64| {
            let (psi_dot, x_dot) = self.turn(speed, s.internal, rate);
            let v = gvf_core::math::heading_vector(s.pose.heading) * speed + wind;
            (v, psi_dot, x_dot)
        };
        let shift = |s: &PlantState, k: &(Vec2<f64>, f64, f64), h: f64| PlantState {
            pose: VehicleState {
                position: s.pose.position + k.0 * h,
                heading: s.pose.heading + k.1 * h,
            },
            internal: s.internal + k.2 * h,
        };
        let half = 0.5 * dt;
        let k1 = f(s, control(t, &s.pose));
        let s2 = shift(s, &k1, half);
        let k2 = f(&s2, control(t + half, &s2.pose));
        let s3 = shift(s, &k2, half);
        let k3 = f(&s3, control(t + half, &s3.pose));
        let s4 = shift(s, &k3, dt);
        let k4 = f(&s4, control(t + dt, &s4.pose));
        let sixth = dt / 6.0;
        let mut next = PlantState {
            pose: VehicleState {
                position: s.pose.position + (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * sixth,
                heading: gvf_core::math::wrap_angle(
                    s.pose.heading + (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1) * sixth,
                ),
            },
            internal: s.internal + (k1.2 + 2.0 * k2.2 + 2.0 * k3.2 + k4.2) * sixth,
        };
        if let Self::FixedWing { max_bank, .. } = *self {
            // The lag never overshoots its clamped command; RK4's rounding must not either.
            next.internal = next.internal.clamp(-max_bank, max_bank);
        }
        next
    }
}
