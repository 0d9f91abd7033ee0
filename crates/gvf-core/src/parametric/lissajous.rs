use crate::GvfError;
use crate::error::{finite, length, positive};
use crate::math::{Real, Vec2};
use crate::parametric::{Curve, CurveEval};

/// A Lissajous curve `f(w) = [a_x cos(ω_x w + δ_x), a_y cos(ω_y w + δ_y)]ᵀ` (m), amplitudes
/// `a_x, a_y > 0` (m), frequencies `ω_x, ω_y > 0` (rad per unit of `w`) and phases `δ_x, δ_y`
/// (rad). `ω_x = 1, ω_y = 2, δ_x = 0, δ_y = −π/2` is the figure-eight `[a_x cos w, a_y sin 2w]`.
///
/// Some choices are not regular: where both sines vanish at once, `f′ = 0` and the curve
/// doubles back on itself (the default Lissajous of Paparazzi, `δ_x = δ_y = 0` with equal
/// parities, is such a segment). A front end checks with
/// [`min_speed`](crate::parametric::min_speed) over a period.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::Real + serde::Serialize",
        deserialize = "T: crate::Real + serde::Deserialize<'de>"
    ))
)]
pub struct Lissajous<T> {
    amplitude: Vec2<T>,
    frequency: Vec2<T>,
    phase: Vec2<T>,
}

impl<T: Real> Lissajous<T> {
    /// The curve of amplitudes `[a_x, a_y]` (m, `> 0`), frequencies `[ω_x, ω_y]` (rad per unit
    /// of `w`, `> 0`) and phases `[δ_x, δ_y]` (rad, finite); the amplitudes at most
    /// [`Real::MAX_LENGTH`] (else [`GvfError::OutOfRange`]).
    pub fn new(amplitude: Vec2<T>, frequency: Vec2<T>, phase: Vec2<T>) -> Result<Self, GvfError> {
        length(positive(amplitude.x, "amplitude")?, "amplitude")?;
        length(positive(amplitude.y, "amplitude")?, "amplitude")?;
        positive(frequency.x, "frequency")?;
        positive(frequency.y, "frequency")?;
        finite(phase.x, "phase")?;
        finite(phase.y, "phase")?;
        Ok(Self {
            amplitude,
            frequency,
            phase,
        })
    }
}

impl<T: Real> Curve<T> for Lissajous<T> {
    #[inline]
    fn eval(&self, w: T) -> CurveEval<T> {
        let (sx, cx) = (self.frequency.x * w + self.phase.x).sincos();
        let (sy, cy) = (self.frequency.y * w + self.phase.y).sincos();
        let (a, k) = (self.amplitude, self.frequency);
        CurveEval {
            point: Vec2::new(a.x * cx, a.y * cy),
            tangent: Vec2::new(-a.x * k.x * sx, -a.y * k.y * sy),
            second: Vec2::new(-a.x * k.x * k.x * cx, -a.y * k.y * k.y * cy),
        }
    }
    fn period(&self) -> Option<T> {
        super::rational_period(self.frequency.x, self.frequency.y)
    }
}
