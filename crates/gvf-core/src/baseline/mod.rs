//! The baseline path-following laws a GVF paper is compared against, on the same inputs as
//! an autopilot has them: L1 / NLGL ([`L1`]), NPFG ([`Npfg`]), Nelson's vector field
//! ([`Nelson`]) and carrot chasing ([`Carrot`]). Each flies a [`Track`] (a straight line or an
//! orbit, placed where the target is *now*) from what the vehicle senses ([`Sensed`]) and
//! returns the turn-rate command before any turn-rate limit ([`Command`]).
//!
//! Conventions of `guidance-math.md`: angles from `+x` toward `+y`, a positive turn rate turns
//! counter-clockwise, `E v = perp(v)` the rotation by +90°, `a × b = a_x b_y − a_y b_x`. The
//! original static GVF (Kapitanyuk, Proskurnikov, Cao, IEEE TCST 2018) needs no module here:
//! it is [`Guidance`](crate::Guidance) with the target frame at rest.

mod carrot;
mod l1;
mod nelson;
mod npfg;

pub use carrot::Carrot;
pub use l1::{L1, L1Command};
pub use nelson::Nelson;
pub use npfg::Npfg;

use crate::math::{Real, Vec2, cross, heading_vector, perp};

/// A path a baseline can fly, in the inertial frame at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Track<T> {
    /// The infinite straight line through `point` (m) along the unit `tangent`, the direction
    /// of travel.
    Line {
        /// A point of the line, m.
        point: Vec2<T>,
        /// Unit direction of travel.
        tangent: Vec2<T>,
    },
    /// The circle of `radius` (m) about `center` (m), travelled counter-clockwise when
    /// `direction = 1`, clockwise when `−1`.
    Orbit {
        /// Centre, m.
        center: Vec2<T>,
        /// Radius `> 0`, m.
        radius: T,
        /// `λ = ±1`: `1` counter-clockwise.
        direction: T,
    },
}

impl<T: Real> Track<T> {
    /// The signed cross-track error, m: the distance to the path, positive to the left of a
    /// line's direction of travel, positive outside an orbit (`‖p − c‖ − R`).
    pub fn cross_track(&self, p: &Vec2<T>) -> T {
        match *self {
            Self::Line { point, tangent } => cross(&tangent, &(p - point)),
            Self::Orbit { center, radius, .. } => (p - center).norm() - radius,
        }
    }
}

/// What a baseline law sees of the vehicle at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sensed<T> {
    /// Position `η`, m.
    pub position: Vec2<T>,
    /// Heading `ψ`, rad.
    pub heading: T,
    /// Ground velocity `v_g = u m(ψ) + w` (what GPS measures), m/s.
    pub ground_velocity: Vec2<T>,
    /// Airspeed `u` (what the pitot tube measures), m/s.
    pub airspeed: T,
    /// The wind estimate `ŵ`, m/s (NPFG's air velocity is `v_g − ŵ`).
    pub wind: Vec2<T>,
}

impl<T: Real> Sensed<T> {
    /// The senses of a vehicle of airspeed `airspeed` at `position`, heading `heading` in the
    /// true wind `wind`, whose estimate is `wind_estimate`.
    pub fn new(
        position: Vec2<T>,
        heading: T,
        airspeed: T,
        wind: Vec2<T>,
        wind_estimate: Vec2<T>,
    ) -> Self {
        Self {
            position,
            heading,
            ground_velocity: heading_vector(heading) * airspeed + wind,
            airspeed,
            wind: wind_estimate,
        }
    }
}

/// A baseline's output at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command<T> {
    /// Turn-rate command `r`, rad/s, before any turn-rate limit.
    pub rate: T,
    /// The direction the law steers toward (unit, inertial): logged as the desired field.
    pub bearing: Vec2<T>,
}

/// `x` clamped to `[lo, hi]`.
#[inline]
pub(crate) fn clamp<T: Real>(x: T, lo: T, hi: T) -> T {
    if x < lo {
        lo
    } else if x > hi {
        hi
    } else {
        x
    }
}

/// `v / ‖v‖`, or `fallback` where `‖v‖ ≤ min`.
#[inline]
pub(crate) fn unit_or<T: Real>(v: &Vec2<T>, min: T, fallback: Vec2<T>) -> Vec2<T> {
    let n = v.norm();
    if n > min { v / n } else { fallback }
}

/// The unit vector at angle `a` from `v` (unit), counter-clockwise.
#[inline]
pub(crate) fn rotate<T: Real>(v: &Vec2<T>, a: T) -> Vec2<T> {
    let (s, c) = a.sincos();
    v * c + perp(v) * s
}
