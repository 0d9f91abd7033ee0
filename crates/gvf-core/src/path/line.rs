use crate::error::{finite, length_vec};
use crate::math::{Mat2, Real, Vec2};
use crate::{GvfError, LevelSet, LevelSetEval};

/// A straight line through `point` with direction angle `angle`:
/// `φ(p) = −sin θ (p_x − x₀) + cos θ (p_y − y₀)`, the signed distance in m (positive to the
/// left of the direction). `∇φ = [−sin θ, cos θ]ᵀ`, `∇²φ = 0`. Since `E ∇φ = −[cos θ, sin θ]ᵀ`,
/// the field (14) with `s = +1` travels the line against its direction angle; `s = −1` along it.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::Real + serde::Serialize",
        deserialize = "T: crate::Real + serde::Deserialize<'de>"
    ))
)]
pub struct Line<T> {
    point: Vec2<T>,
    normal: Vec2<T>,
}

impl<T: Real> Line<T> {
    /// The line through `point` (m) with direction angle `angle` (rad, from `+x`).
    pub fn new(point: Vec2<T>, angle: T) -> Result<Self, GvfError> {
        length_vec(point, "point")?;
        finite(angle, "angle")?;
        let (s, c) = angle.sincos();
        Ok(Self {
            point,
            normal: Vec2::new(-s, c),
        })
    }
    /// The unit normal `n = ∇φ`.
    pub fn normal(&self) -> Vec2<T> {
        self.normal
    }
    /// A point on the line, m.
    pub fn point(&self) -> Vec2<T> {
        self.point
    }
}

impl<T: Real> LevelSet<T> for Line<T> {
    #[inline]
    fn eval(&self, p: &Vec2<T>) -> LevelSetEval<T> {
        LevelSetEval {
            value: self.normal.dot(&(p - self.point)),
            gradient: self.normal,
            hessian: Mat2::zeros(),
        }
    }
}
