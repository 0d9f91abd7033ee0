//! Carrot chasing.
//!
//! As in P. B. Sujit, S. Saripalli, J. B. Sousa, "Unmanned aerial vehicle path following: a
//! survey and analysis of algorithms for fixed-wing unmanned aerial vehicles", IEEE Control
//! Systems Magazine 34(1), 2014, the straight-line and loiter algorithms: a virtual target (the
//! carrot) `δ` ahead of the vehicle's projection on the path, and a heading law toward it. No
//! autopilot implementation was read for it. On an infinite line the projection is signed (the
//! survey's segment measures it from the first waypoint); on an orbit the carrot leads the
//! projection by the arc `δ`, the angle `δ / R`.

use super::{Command, Sensed, Track, unit_or};
use crate::GvfError;
use crate::error::positive;
use crate::math::{Real, Vec2, heading_vector, lit, wrap_angle};

/// The law's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        deny_unknown_fields,
        default,
        bound(deserialize = "T: Real + serde::Deserialize<'de>")
    )
)]
pub struct Carrot<T> {
    /// `δ`, the look-ahead along the path, m (20).
    pub lookahead: T,
    /// `κ`, the gain on the heading error, 1/s (0.5).
    pub gain: T,
}

impl<T: Real> Default for Carrot<T> {
    /// `δ = 20` m, `κ = 0.5` 1/s.
    fn default() -> Self {
        Self {
            lookahead: lit(20.0),
            gain: lit(0.5),
        }
    }
}

impl<T: Real> Carrot<T> {
    /// Validated parameters: both `> 0`.
    pub fn new(lookahead: T, gain: T) -> Result<Self, GvfError> {
        Ok(Self {
            lookahead: positive(lookahead, "lookahead")?,
            gain: positive(gain, "gain")?,
        })
    }

    /// The law at `s` on `track`:
    ///
    /// ```text
    /// line:   q = p₀ + ((η − p₀) · t + δ) t
    /// orbit:  q = c + R m(γ + λ δ / R),   γ = ∠(η − c)
    /// ψ_d = ∠(q − η),   r = κ wrap(ψ_d − ψ)
    /// ```
    pub fn command(&self, track: &Track<T>, s: &Sensed<T>) -> Command<T> {
        let carrot = match *track {
            Track::Line { point, tangent } => {
                point + tangent * ((s.position - point).dot(&tangent) + self.lookahead)
            }
            Track::Orbit {
                center,
                radius,
                direction,
            } => {
                let out = unit_or(
                    &(s.position - center),
                    lit(1e-9),
                    Vec2::new(T::one(), T::zero()),
                );
                let gamma = out.y.atan2(out.x);
                center + heading_vector(gamma + direction * self.lookahead / radius) * radius
            }
        };
        let to = carrot - s.position;
        let psi_d = to.y.atan2(to.x);
        Command {
            rate: self.gain * wrap_angle(psi_d - s.heading),
            bearing: heading_vector(psi_d),
        }
    }
}
