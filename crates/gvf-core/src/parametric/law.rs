//! The singularity-free parametric field of Yao et al. (T-RO 2021) in `(x, y, w)` and the
//! course-rate law from its exact Jacobian (docs/parametric.md).

use crate::frame::FrameState;
use crate::math::{Real, Vec2, cross};
use crate::parametric::relative::Relative;
use crate::parametric::{Curve, CurveEval};

/// What the parametric law gives at one state. Vectors are in target-frame coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParametricTerms<T> {
    /// `f(w)`, the curve point of the virtual coordinate, m.
    pub point: Vec2<T>,
    /// `φ = p − f(w)`: `(φ_1, φ_2)` of the paper, m.
    pub error: Vec2<T>,
    /// `p = R(ψ_T)ᵀ (η − η_T)`, m.
    pub p: Vec2<T>,
    /// `m_pr`, the velocity relative to the frame, m/s.
    pub m_pr: Vec2<T>,
    /// `χ_xy = s f′ − K φ`, the field's horizontal part (m per unit of `w`).
    pub chi_xy: Vec2<T>,
    /// `χ_w = s + (K φ) · f′`, the field's `w` part.
    pub chi_w: T,
    /// `ẇ = ‖m_pr‖ χ_w / max(‖χ_xy‖, δ ‖f′‖)`, units of `w` per s.
    pub w_dot: T,
    /// The angular rate of `χ_xy` along the motion, `(χ_xy × χ̇_xy) / max(‖χ_xy‖, δ ‖f′‖)²`,
    /// rad/s.
    pub psi_dot_d: T,
    /// `sin(θ_pr − ψ_d) = χ̂_xy × m̂_pr`.
    pub sin_error: T,
    /// The commanded turn rate, rad/s.
    pub rate: T,
    /// `‖χ_xy‖ < δ ‖f′(w)‖`: near a point where the horizontal field vanishes; `ẇ` and the rate
    /// are the bounded ones of the floored denominator (see [`parametric_law`]).
    pub singular: bool,
    /// The denominator of (19) fell below `ε u²` (as for the level-set law).
    pub infeasible: bool,
}

/// The gains of the parametric field, `K = diag(k_x, k_y)`, and `δ`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::Real + serde::Serialize",
        deserialize = "T: crate::Real + serde::Deserialize<'de>"
    ))
)]
pub struct ParametricGains<T> {
    /// `k_x > 0`: convergence gain of `φ_1 = x − f_1(w)`, units of `w` per m (the paper's `k_1`).
    pub k_x: T,
    /// `k_y > 0`: convergence gain of `φ_2 = y − f_2(w)`, units of `w` per m (`k_2`).
    pub k_y: T,
    /// `k_p2 > 0`: heading convergence, 1/s (the level-set law's `k_p2`; Paparazzi's `k_ψ`).
    pub k_p2: T,
    /// `δ ∈ (0, 1)`: where `‖χ_xy‖ < δ ‖f′‖` the law is flagged singular and its denominators
    /// are floored at `δ ‖f′‖` (dimensionless; on the path `‖χ_xy‖ = ‖f′‖`).
    pub delta: T,
}

impl<T: Real> ParametricGains<T> {
    /// The gains `k_x, k_y` (units of `w` per m, `> 0`), `k_p2` (1/s, `> 0`) and the singular
    /// threshold `δ` (`0 < δ < 1`).
    pub fn new(k_x: T, k_y: T, k_p2: T, delta: T) -> Result<Self, crate::GvfError> {
        use crate::error::positive;
        let delta = positive(delta, "delta")?;
        if delta >= T::one() {
            return Err(crate::GvfError::NotBelowOne("delta"));
        }
        Ok(Self {
            k_x: positive(k_x, "k_x")?,
            k_y: positive(k_y, "k_y")?,
            k_p2: positive(k_p2, "k_p2")?,
            delta,
        })
    }
}

/// The parametric law for curve `f` travelled in direction `s = ±1` with virtual coordinate `w`:
///
/// ```text
/// φ     = p − f(w)                                                  (φ_i = x_i − f_i(w))
/// χ     = s ∧(∇φ_1, ∇φ_2) − Σ k_i φ_i ∇φ_i
///       = [s f′ − K φ,  s + (K φ) · f′]                             ∇φ_i = [e_i, −f_i′]
/// ẇ     = ‖m_pr‖ χ_w / h,   h = max(‖χ_xy‖, δ ‖f′‖)
/// χ̇_xy  = −K m_pr + (s f″ + K f′) ẇ                                (the exact Jacobian)
/// ψ̇_d   = (χ_xy × χ̇_xy) / h²
/// r     = [‖m_pr‖² (ψ̇_d − k_p2 (χ̂_xy × m̂_pr)) − m_pr × d] / (u m_pr · Rᵀ m)       (19)
/// ```
///
/// with `p`, `m_pr`, `d` and the denominator of the level-set law (the path given in the
/// target's frame, which moves and turns). `χ` never vanishes (its wedge part is orthogonal to
/// `∇φ_1, ∇φ_2` and has `w`-component `s`), but `χ_xy` does, at `φ = s K⁻¹ f′`: there `ẇ` and
/// `ψ̇_d` of the unfloored law are unbounded. With the floor `h ≥ δ ‖f′‖`,
/// `|ẇ| ≤ ‖m_pr‖ |χ_w| / (δ ‖f′‖)` and `|ψ̇_d| ≤ ‖χ̇_xy‖ / (δ ‖f′‖)`, continuous across the
/// threshold; `singular` is raised. Where `m_pr = 0` or `χ_xy = 0` exactly the heading error
/// term is 0.
// The law's inputs, one each.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn parametric_law<T: Real, C: Curve<T> + ?Sized>(
    curve: &C,
    s: T,
    gains: &ParametricGains<T>,
    frame: &FrameState<T>,
    eta: &Vec2<T>,
    heading: &Vec2<T>,
    w: T,
    speed: T,
    wind: &Vec2<T>,
    eps: T,
) -> ParametricTerms<T> {
    let rel = Relative::new(frame, eta, heading, speed, wind, eps);
    let c = curve.eval(w);
    let k = Vec2::new(gains.k_x, gains.k_y);
    let error = rel.p - c.point;
    let k_phi = k.component_mul(&error);
    let chi_w = s + k_phi.dot(&c.tangent);
    let hz = Horizontal::new(&c, s, &k, &k_phi, chi_w, gains.delta, &rel.m_pr, eps);
    hz.terms(&rel, &c, error, chi_w, gains.k_p2, frame.turn_rate)
}

/// The horizontal part of the law, the same in the plane and in space: `χ_xy`, the floored
/// denominator `h`, `ẇ` for the given `χ_w`, and `ψ̇_d` from the exact Jacobian of `χ_xy`
/// (which does not depend on `z`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Horizontal<T> {
    /// `χ_xy = s f′_xy − K φ_xy`.
    pub(crate) chi_xy: Vec2<T>,
    /// `h = max(‖χ_xy‖, δ ‖f′_xy‖)`, the denominator of `ẇ` and of the climb.
    pub(crate) h: T,
    /// `‖m_pr‖`, m/s.
    pub(crate) speed_rel: T,
    /// `ẇ = ‖m_pr‖ χ_w / h` (0 where `h = 0`).
    pub(crate) w_dot: T,
    psi_dot_d: T,
    sin_error: T,
    /// `‖χ_xy‖ < δ ‖f′_xy‖`.
    pub(crate) singular: bool,
}

impl<T: Real> Horizontal<T> {
    /// From the horizontal curve point `c`, `K = diag(k)`, `K φ_xy` and `χ_w`.
    // The law's inputs, one each.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub(crate) fn new(
        c: &CurveEval<T>,
        s: T,
        k: &Vec2<T>,
        k_phi: &Vec2<T>,
        chi_w: T,
        delta: T,
        m_pr: &Vec2<T>,
        eps: T,
    ) -> Self {
        let chi_xy = c.tangent * s - k_phi;
        // Two square roots per evaluation: ‖χ_xy‖ and ‖m_pr‖ serve ẇ, the floor and the error.
        let norm = chi_xy.norm();
        let tangent2 = c.tangent.norm_squared();
        let singular = norm * norm < delta * delta * tangent2;
        let h = if singular {
            delta * tangent2.sqrt()
        } else {
            norm
        };
        let speed_rel = m_pr.norm();
        let (w_dot, psi_dot_d) = if h > T::zero() {
            let w_dot = speed_rel * chi_w / h;
            let chi_dot =
                -k.component_mul(m_pr) + (c.second * s + k.component_mul(&c.tangent)) * w_dot;
            (w_dot, cross(&chi_xy, &chi_dot) / (h * h))
        } else {
            // `f′ = 0` and `χ_xy = 0`: a curve that is not regular; nothing to steer by.
            (T::zero(), T::zero())
        };
        // `sin_between(χ_xy, m_pr, ε)` with the norms at hand.
        let sin_error = if norm < eps || speed_rel < eps {
            T::zero()
        } else {
            cross(&chi_xy, m_pr) / (norm * speed_rel)
        };
        Self {
            chi_xy,
            h,
            speed_rel,
            w_dot,
            psi_dot_d,
            sin_error,
            singular,
        }
    }

    /// The terms, with the turn rate (19) of the relative motion `rel`.
    #[inline]
    pub(crate) fn terms(
        &self,
        rel: &Relative<T>,
        c: &CurveEval<T>,
        error: Vec2<T>,
        chi_w: T,
        k_p2: T,
        turn_rate: T,
    ) -> ParametricTerms<T> {
        ParametricTerms {
            point: c.point,
            error,
            p: rel.p,
            m_pr: rel.m_pr,
            chi_xy: self.chi_xy,
            chi_w,
            w_dot: self.w_dot,
            psi_dot_d: self.psi_dot_d,
            sin_error: self.sin_error,
            rate: rel.steer(self.psi_dot_d, self.sin_error, k_p2, turn_rate),
            singular: self.singular,
            infeasible: rel.infeasible,
        }
    }
}
