use crate::error::{length, positive};
use crate::math::{Mat2, Real, Vec2};
use crate::{GvfError, LevelSet, LevelSetEval};

/// An axis-aligned ellipse with semi-axes `a` (along `x`) and `b` (along `y`), m:
/// `φ(p) = (b/a) p_x² + (a/b) p_y² − a b` (m²). This is `a b (p_x²/a² + p_y²/b² − 1)`, scaled so
/// that `a = b = r` gives exactly the [`Circle`](super::Circle) `p_x² + p_y² − r²` and the same
/// gains behave alike. `∇φ = [2 (b/a) p_x, 2 (a/b) p_y]ᵀ`, `∇²φ = diag(2b/a, 2a/b)`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Ellipse<T> {
    a: T,
    b: T,
}

impl<T: Real> Ellipse<T> {
    /// An ellipse with semi-axes `a` along `x` and `b` along `y` (m, both `> 0`).
    pub fn new(a: T, b: T) -> Result<Self, GvfError> {
        Ok(Self {
            a: length(positive(a, "semi_major")?, "semi_major")?,
            b: length(positive(b, "semi_minor")?, "semi_minor")?,
        })
    }
    /// The semi-axes `(a, b)`, m.
    pub fn axes(&self) -> (T, T) {
        (self.a, self.b)
    }
}

impl<T: Real> LevelSet<T> for Ellipse<T> {
    #[inline]
    fn eval(&self, p: &Vec2<T>) -> LevelSetEval<T> {
        let ca = self.b / self.a;
        let cb = self.a / self.b;
        let two = T::one() + T::one();
        LevelSetEval {
            value: ca * p.x * p.x + cb * p.y * p.y - self.a * self.b,
            gradient: Vec2::new(two * ca * p.x, two * cb * p.y),
            hessian: Mat2::new(two * ca, T::zero(), T::zero(), two * cb),
        }
    }
}
