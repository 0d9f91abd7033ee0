use crate::error::{length, positive};
use crate::math::{Mat2, Real, Vec2};
use crate::{GvfError, LevelSet, LevelSetEval};

/// A circle of radius `r` about the origin: `φ(p) = p_x² + p_y² − r²` (m²), the paper's case-2
/// path (Sec. IV). `∇φ = 2p`, `∇²φ = 2I`. `E ∇φ = 2 E p` is the counter-clockwise tangent, so
/// the field (14) with `s = +1` circulates counter-clockwise.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Circle<T> {
    radius: T,
}

impl<T: Real> Circle<T> {
    /// A circle of radius `radius` (m, `> 0`) centred at the origin.
    pub fn new(radius: T) -> Result<Self, GvfError> {
        Ok(Self {
            radius: length(positive(radius, "radius")?, "radius")?,
        })
    }
    /// The radius, m.
    pub fn radius(&self) -> T {
        self.radius
    }
}

impl<T: Real> LevelSet<T> for Circle<T> {
    #[inline]
    fn eval(&self, p: &Vec2<T>) -> LevelSetEval<T> {
        let two = T::one() + T::one();
        LevelSetEval {
            value: p.norm_squared() - self.radius * self.radius,
            gradient: p * two,
            hessian: Mat2::identity() * two,
        }
    }
}
