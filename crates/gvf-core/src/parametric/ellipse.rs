use crate::GvfError;
use crate::error::{length, positive};
use crate::math::{Real, Vec2};
use crate::parametric::{Curve, CurveEval};

/// The ellipse `f(w) = [a cos w, b sin w]ᵀ` with semi-axes `a` along `x` and `b` along `y` (m,
/// `> 0`), `w` in rad, period `2π`. The parametric twin of the level set
/// [`Ellipse`](crate::Ellipse): the same curve, travelled counter-clockwise for `s = +1`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ParametricEllipse<T> {
    a: T,
    b: T,
}

impl<T: Real> ParametricEllipse<T> {
    /// The ellipse of semi-axes `a` along `x` and `b` along `y` (m, both `> 0` and at most
    /// [`Real::MAX_LENGTH`], else [`GvfError::OutOfRange`]).
    pub fn new(a: T, b: T) -> Result<Self, GvfError> {
        Ok(Self {
            a: length(positive(a, "semi_major")?, "semi_major")?,
            b: length(positive(b, "semi_minor")?, "semi_minor")?,
        })
    }
}

impl<T: Real> Curve<T> for ParametricEllipse<T> {
    #[inline]
    fn eval(&self, w: T) -> CurveEval<T> {
        let (s, c) = w.sincos();
        let (a, b) = (self.a, self.b);
        CurveEval {
            point: Vec2::new(a * c, b * s),
            tangent: Vec2::new(-a * s, b * c),
            second: Vec2::new(-a * c, -b * s),
        }
    }
    fn period(&self) -> Option<T> {
        Some(T::two_pi())
    }
}
