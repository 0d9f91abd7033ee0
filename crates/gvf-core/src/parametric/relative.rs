//! The vehicle's motion relative to the target frame, for the parametric law.

use crate::frame::FrameState;
use crate::math::{Real, Vec2, cross, perp};

/// The vehicle's motion relative to a moving, turning target frame: what (19) needs besides the
/// path's field. The same formulas as [`path_law`](crate::law::path_law), which writes them
/// inline (the level-set law is left as firmware has it, size and all).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Relative<T> {
    /// `p = R(ψ_T)ᵀ (η − η_T)` (5), m.
    pub(crate) p: Vec2<T>,
    /// `m_pr = R(ψ_T)ᵀ a − ω_T E p` (13), m/s.
    pub(crate) m_pr: Vec2<T>,
    /// `R(ψ_T)ᵀ m`.
    m_t: Vec2<T>,
    /// `d = −Rᵀ v̇_T − ω_T E Rᵀ a − ω_T E m_pr`, m/s².
    d: Vec2<T>,
    /// `u m_pr · Rᵀ m`, m²/s².
    den: T,
    /// `u`, m/s.
    speed: T,
    /// `den < ε u²`.
    pub(crate) infeasible: bool,
}

impl<T: Real> Relative<T> {
    #[inline]
    pub(crate) fn new(
        frame: &FrameState<T>,
        eta: &Vec2<T>,
        heading: &Vec2<T>,
        speed: T,
        wind: &Vec2<T>,
        eps: T,
    ) -> Self {
        let rot = frame.rotation();
        let w_t = frame.turn_rate;
        let p = rot.apply_inv(&(eta - frame.position));
        let a = heading * speed + wind - frame.velocity;
        let a_t = rot.apply_inv(&a);
        let m_pr = a_t - perp(&p) * w_t;
        let m_t = rot.apply_inv(heading);
        let d = -rot.apply_inv(&frame.acceleration) - perp(&a_t) * w_t - perp(&m_pr) * w_t;
        let den = speed * m_pr.dot(&m_t);
        Self {
            p,
            m_pr,
            m_t,
            d,
            den,
            speed,
            infeasible: den < eps * speed * speed,
        }
    }

    /// The bounded turn toward the heading that restores the denominator,
    /// `ω_T + k_p2 (Rᵀm × ĉ)` with `c = m_pr − u Rᵀm` (see [`path_law`](crate::law::path_law)). Infeasible means
    /// `‖c‖ > u (1 − ε) > 0` for `ε < 1`; an `ε ≥ 1` may leave `c = 0`, where holding the
    /// heading in the frame is all there is.
    #[inline]
    pub(crate) fn toward_drift(&self, w_t: T, k_p2: T) -> T {
        let drift = self.m_pr - self.m_t * self.speed;
        let norm = drift.norm();
        if norm > T::zero() {
            w_t + k_p2 * cross(&self.m_t, &drift) / norm
        } else {
            w_t
        }
    }

    /// (19) for a desired direction of angular rate `ψ̇_d` (rad/s) and `sin(θ_pr − ψ_d)`:
    /// `[‖m_pr‖² (ψ̇_d − k_p2 sin) − m_pr × d] / (u m_pr · Rᵀ m)`, or
    /// [`toward_drift`](Self::toward_drift) where infeasible.
    #[inline]
    pub(crate) fn steer(&self, psi_dot_d: T, sin_error: T, k_p2: T, w_t: T) -> T {
        if self.infeasible {
            self.toward_drift(w_t, k_p2)
        } else {
            (self.m_pr.norm_squared() * (psi_dot_d - k_p2 * sin_error) - cross(&self.m_pr, &self.d))
                / self.den
        }
    }
}
