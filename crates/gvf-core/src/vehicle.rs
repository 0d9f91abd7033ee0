//! The unicycle with wind (3) and a fixed-step RK4 integrator with continuous feedback.

use crate::GvfError;
use crate::error::{finite, finite_vec, positive};
use crate::evaluation::{Evaluation, ObstacleEval};
use crate::guidance::Guidance;
use crate::level_set::LevelSet;
use crate::math::{Real, Vec2, heading_vector, lit, wrap_angle};
use crate::obstacle::{Obstacle, ObstacleState};

/// The vehicle as it really moves: airspeed `u` (m/s) and the true wind `w` (m/s).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::Real + serde::Serialize",
        deserialize = "T: crate::Real + serde::Deserialize<'de>"
    ))
)]
pub struct Unicycle<T> {
    /// `u > 0`, m/s.
    pub speed: T,
    /// `w`, m/s.
    pub wind: Vec2<T>,
}

impl<T: Real> Unicycle<T> {
    /// A vehicle of airspeed `speed` (m/s, `> 0`) in wind `wind` (m/s).
    pub fn new(speed: T, wind: Vec2<T>) -> Result<Self, GvfError> {
        Ok(Self {
            speed: positive(speed, "speed")?,
            wind: finite_vec(wind, "wind")?,
        })
    }

    /// The model (3): `η̇ = u m(ψ) + w`, `ψ̇ = r`.
    #[inline]
    pub fn derivative(&self, state: &VehicleState<T>, rate: T) -> (Vec2<T>, T) {
        self.derivative_along(&heading_vector(state.heading), rate)
    }

    /// The model (3) given the heading vector `m = m(ψ)`.
    #[inline]
    fn derivative_along(&self, m: &Vec2<T>, rate: T) -> (Vec2<T>, T) {
        (m * self.speed + self.wind, rate)
    }

    /// One classical RK4 step of length `dt` (s) from `(t, state)` with the control evaluated at
    /// every stage, `control(t, state) -> r` (continuous feedback). The heading is wrapped into
    /// `[−π, π)`.
    #[inline]
    pub fn rk4_step<F: FnMut(T, &VehicleState<T>) -> T>(
        &self,
        t: T,
        dt: T,
        state: &VehicleState<T>,
        mut control: F,
    ) -> VehicleState<T> {
        self.rk4_step_along(t, dt, state, |tau, s, _| control(tau, s))
    }

    /// [`rk4_step`](Self::rk4_step) with the control given each stage's heading vector too,
    /// `control(t, state, m(ψ)) -> r`: the stage computes `m(ψ)` once for the model (3) and a
    /// law that takes it ([`Guidance::rate_along`]), not once in each. The same step bit for bit.
    #[inline]
    pub fn rk4_step_along<F: FnMut(T, &VehicleState<T>, &Vec2<T>) -> T>(
        &self,
        t: T,
        dt: T,
        state: &VehicleState<T>,
        mut control: F,
    ) -> VehicleState<T> {
        let half = dt * lit(0.5);
        let shift = |s: &VehicleState<T>, k: &(Vec2<T>, T), h: T| VehicleState {
            position: s.position + k.0 * h,
            heading: s.heading + k.1 * h,
        };
        let mut stage = |tau: T, s: &VehicleState<T>| {
            let m = heading_vector(s.heading);
            self.derivative_along(&m, control(tau, s, &m))
        };
        let k1 = stage(t, state);
        let s2 = shift(state, &k1, half);
        let k2 = stage(t + half, &s2);
        let s3 = shift(state, &k2, half);
        let k3 = stage(t + half, &s3);
        let s4 = shift(state, &k3, dt);
        let k4 = stage(t + dt, &s4);
        let two = lit::<T>(2.0);
        let sixth = dt / lit(6.0);
        VehicleState {
            position: state.position + (k1.0 + k2.0 * two + k3.0 * two + k4.0) * sixth,
            heading: wrap_angle(state.heading + (k1.1 + k2.1 * two + k3.1 * two + k4.1) * sixth),
        }
    }

    /// One closed-loop step under `guidance`: releases or latches the `auto` circulation signs
    /// at the step boundary, evaluates the law at `(t, state)` (returned, with `out` filled, for
    /// logging), then advances with [`rk4_step`](Self::rk4_step), the target frame and the
    /// obstacles moving with time inside the step.
    pub fn step<L: LevelSet<T>, O: AsRef<[Obstacle<T>]>>(
        &self,
        guidance: &Guidance<T, L, O>,
        t: T,
        dt: T,
        state: &VehicleState<T>,
        latches: &mut [ObstacleState],
        out: &mut [ObstacleEval<T>],
    ) -> (VehicleState<T>, Evaluation<T>) {
        let (switched, mut start) = guidance.update_and_evaluate(t, state, latches, out);
        start.flags.switched = switched;
        let mut first = Some(start.rate);
        let next = self.rk4_step_along(t, dt, state, |tau, s, m| match first.take() {
            Some(r) => r,
            None => guidance.rate_along(tau, s, m, latches),
        });
        (next, start)
    }
}

/// The state of the vehicle: position `η` in `I` (m) and heading `ψ` (rad).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::Real + serde::Serialize",
        deserialize = "T: crate::Real + serde::Deserialize<'de>"
    ))
)]
pub struct VehicleState<T> {
    /// `η`, m.
    pub position: Vec2<T>,
    /// `ψ`, rad.
    pub heading: T,
}

impl<T: Real> VehicleState<T> {
    /// A state; rejects non-finite values.
    pub fn new(position: Vec2<T>, heading: T) -> Result<Self, GvfError> {
        Ok(Self {
            position: finite_vec(position, "position")?,
            heading: finite(heading, "heading")?,
        })
    }
}
