//! The moving target frame `T`: position `η_T`, velocity `v_T`, heading `ψ_T` and turn rate
//! `ω_T`, advanced in closed form.

use crate::GvfError;
use crate::error::{finite, finite_vec, length_vec};
use crate::math::{Real, Rot2, Vec2, lit, perp};

/// The state of the target frame at one instant (guidance-math.md, "Moving path").
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameState<T> {
    /// `η_T`: origin of the frame in `I`, m.
    pub position: Vec2<T>,
    /// `v_T = η̇_T`, m/s.
    pub velocity: Vec2<T>,
    /// `v̇_T`, m/s².
    pub acceleration: Vec2<T>,
    /// `ψ_T`: orientation of the frame's axes, rad.
    pub heading: T,
    /// `ω_T = ψ̇_T`, rad/s.
    pub turn_rate: T,
}

impl<T: Real> FrameState<T> {
    /// `R(ψ_T)`, maps target-frame vectors into `I`.
    #[inline]
    pub fn rotation(&self) -> Rot2<T> {
        Rot2::new(self.heading)
    }
    /// `p = R(ψ_T)ᵀ (η − η_T)` (5): a point of `I` in target-frame coordinates, m.
    #[inline]
    pub fn to_frame(&self, eta: &Vec2<T>) -> Vec2<T> {
        self.rotation().apply_inv(&(eta - self.position))
    }
    /// `η = η_T + R(ψ_T) p`: a target-frame point in `I`, m.
    #[inline]
    pub fn to_world(&self, p: &Vec2<T>) -> Vec2<T> {
        self.position + self.rotation().apply(p)
    }
}

/// How the target moves: a constant-turn ("unicycle") motion. The velocity turns with the frame,
/// `v̇_T = ω_T E v_T`, `ψ̇_T = ω_T`, so with `ω_T = 0` the target moves at constant velocity (the
/// paper's setting, `v_T = u_T m_T`) and with `v_T = 0` the frame only rotates in place.
///
/// [`state_at`](Self::state_at) gives the exact state at any time, so an integrator's stages see
/// the frame exactly where it is.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::Real + serde::Serialize",
        deserialize = "T: crate::Real + serde::Deserialize<'de>"
    ))
)]
pub struct TargetMotion<T> {
    /// `η_T(0)`, m.
    pub position: Vec2<T>,
    /// `v_T(0)`, m/s.
    pub velocity: Vec2<T>,
    /// `ψ_T(0)`, rad.
    pub heading: T,
    /// `ω_T`, rad/s (constant).
    pub turn_rate: T,
}

impl<T: Real> TargetMotion<T> {
    /// A target at `position` (m) with velocity `velocity` (m/s), frame heading `heading` (rad)
    /// and turn rate `turn_rate` (rad/s), all at `t = 0`.
    pub fn new(
        position: Vec2<T>,
        velocity: Vec2<T>,
        heading: T,
        turn_rate: T,
    ) -> Result<Self, GvfError> {
        Ok(Self {
            position: length_vec(position, "target.position")?,
            velocity: finite_vec(velocity, "target.velocity")?,
            heading: finite(heading, "target.heading")?,
            turn_rate: finite(turn_rate, "target.turn_rate")?,
        })
    }

    /// A target fixed at the origin with axes along `I`'s (the paper's case 1).
    pub fn fixed() -> Self {
        Self {
            position: Vec2::zeros(),
            velocity: Vec2::zeros(),
            heading: T::zero(),
            turn_rate: T::zero(),
        }
    }

    /// The exact state at time `t` (s):
    /// `ψ_T = ψ_T0 + ω t`, `v_T = R(ω t) v_T0`,
    /// `η_T = η_T0 + [[sin ωt, −(1 − cos ωt)], [1 − cos ωt, sin ωt]] v_T0 / ω`
    /// (`η_T0 + v_T0 t` as `ω → 0`).
    // The translating frame inline (every evaluation takes it), the turning one out of line.
    #[inline]
    pub fn state_at(&self, t: T) -> FrameState<T> {
        let w = self.turn_rate;
        if w == T::zero() {
            return FrameState {
                position: self.position + self.velocity * t,
                velocity: self.velocity,
                acceleration: Vec2::zeros(),
                heading: self.heading,
                turn_rate: w,
            };
        }
        self.turning_state_at(t)
    }

    /// [`state_at`](Self::state_at) for `ω_T ≠ 0`.
    #[inline(never)]
    fn turning_state_at(&self, t: T) -> FrameState<T> {
        let w = self.turn_rate;
        let wt = w * t;
        let (s, c) = wt.sincos();
        // sin(ωt)/ω and (1 − cos ωt)/ω, by series where ωt is tiny to avoid cancellation.
        let (a, b) = if wt.abs() < lit(1e-4) {
            let t2 = t * t;
            (
                t * (T::one() - wt * wt / lit(6.0)),
                w * t2 / lit(2.0) * (T::one() - wt * wt / lit(12.0)),
            )
        } else {
            (s / w, (T::one() - c) / w)
        };
        let v0 = self.velocity;
        let displacement = Vec2::new(a * v0.x - b * v0.y, b * v0.x + a * v0.y);
        let velocity = Rot2 { cos: c, sin: s }.apply(&v0);
        FrameState {
            position: self.position + displacement,
            velocity,
            acceleration: perp(&velocity) * w,
            heading: self.heading + wt,
            turn_rate: w,
        }
    }
}
