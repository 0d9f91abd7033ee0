use crate::GvfError;
use crate::error::{finite, length, non_negative, positive};
use crate::math::{Real, Vec2};
use crate::parametric::{Curve, CurveEval};

/// The planar trefoil of Yao et al. (T-RO 2021, Sec. VII) and Paparazzi's `gvf_parametric`:
///
/// ```text
/// ρ(w) = R + r cos(ω₂ w)
/// f(w) = ρ(w) [cos(ω₁ w), sin(ω₁ w)]ᵀ
/// ```
///
/// with `R` the mean radius (m), `r` the lobe amplitude (m, `0 ≤ r < R`, so `ρ > 0` and the
/// curve is regular) and the frequencies `ω₁ > 0`, `ω₂` (rad per unit of `w`). `ω₂ / ω₁ = 3/2`
/// draws the three-lobed knot diagram, which crosses itself three times. Closed with period
/// `2π / gcd(ω₁, ω₂)` when the ratio is rational; [`Curve::period`] reports it for
/// `ω₂ / ω₁ = p/q` with `p, q ≤ 16`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Trefoil<T> {
    radius: T,
    amplitude: T,
    w1: T,
    w2: T,
}

impl<T: Real> Trefoil<T> {
    /// The trefoil of mean radius `radius` (m, `> 0`), lobe amplitude `amplitude` (m,
    /// `0 ≤ amplitude < radius`) and frequencies `w1 > 0`, `w2` (rad per unit of `w`); the radius
    /// at most [`Real::MAX_LENGTH`] (else [`GvfError::OutOfRange`]), and so the amplitude.
    pub fn new(radius: T, amplitude: T, w1: T, w2: T) -> Result<Self, GvfError> {
        let radius = length(positive(radius, "radius")?, "radius")?;
        let amplitude = non_negative(amplitude, "amplitude")?;
        if amplitude >= radius {
            return Err(GvfError::AmplitudeOrder);
        }
        Ok(Self {
            radius,
            amplitude,
            w1: positive(w1, "w1")?,
            w2: finite(w2, "w2")?,
        })
    }
}

impl<T: Real> Curve<T> for Trefoil<T> {
    #[inline]
    fn eval(&self, w: T) -> CurveEval<T> {
        let (s1, c1) = (self.w1 * w).sincos();
        let (s2, c2) = (self.w2 * w).sincos();
        let (a, b1, b2) = (self.amplitude, self.w1, self.w2);
        // ρ, ρ′, ρ″ and the unit radial u = [c1, s1], u′ = ω₁ E u, u″ = −ω₁² u.
        let rho = self.radius + a * c2;
        let rho_d = -a * b2 * s2;
        let rho_dd = -a * b2 * b2 * c2;
        let u = Vec2::new(c1, s1);
        let v = Vec2::new(-s1, c1);
        let two = T::one() + T::one();
        CurveEval {
            point: u * rho,
            tangent: u * rho_d + v * (rho * b1),
            second: u * (rho_dd - rho * b1 * b1) + v * (two * rho_d * b1),
        }
    }
    fn period(&self) -> Option<T> {
        super::rational_period(self.w1, self.w2)
    }
}
