//! The 3-D parametric-curve capability: a C² map `w ↦ f(w)` of space whose image is the path.

use crate::math::{Real, Vec3};
use crate::parametric::{CurveEval, Paced};

/// `f(w)`, `f′(w)` and `f″(w)` of a 3-D curve at one value of the curve parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveEval3<T> {
    /// `f(w) = [x, y, z]`, m (`x, y` in the target frame, `z` the altitude above the datum).
    pub point: Vec3<T>,
    /// `f′(w) = df/dw`, m per unit of `w`.
    pub tangent: Vec3<T>,
    /// `f″(w) = d²f/dw²`, m per unit of `w` squared.
    pub second: Vec3<T>,
}

impl<T: Real> CurveEval3<T> {
    /// The horizontal part `(f_xy, f′_xy, f″_xy)`: what the course-rate law steers by.
    #[inline]
    pub fn horizontal(&self) -> CurveEval<T> {
        CurveEval {
            point: self.point.xy(),
            tangent: self.tangent.xy(),
            second: self.second.xy(),
        }
    }
}

/// A C² parametric curve `p = f(w)` in space: `x, y` (m) in the target frame `T`, `z` (m) the
/// altitude, which the frame does not move (the target frame is planar). The 3-D law needs `f`,
/// `f′` and `f″`, and a horizontal tangent `f′_xy ≠ 0` (a fixed-wing vehicle cannot fly a
/// vertical piece of path; docs/parametric.md, "3-D").
pub trait Curve3<T: Real> {
    /// `(f, f′, f″)` at `w`: the one call the law makes.
    fn eval(&self, w: T) -> CurveEval3<T>;
    /// The period `P > 0` of a closed curve, `f(w + P) = f(w)`; `None` for an open curve (a
    /// helix) or an unknown period (the default).
    fn period(&self) -> Option<T> {
        None
    }
}

impl<T: Real, C: Curve3<T> + ?Sized> Curve3<T> for &C {
    #[inline]
    fn eval(&self, w: T) -> CurveEval3<T> {
        (**self).eval(w)
    }
    #[inline]
    fn period(&self) -> Option<T> {
        (**self).period()
    }
}

/// `g(w) = f(c w)` in space, as [`Paced`] in the plane.
impl<T: Real, C: Curve3<T>> Curve3<T> for Paced<C, T> {
    #[inline]
    fn eval(&self, w: T) -> CurveEval3<T> {
        let c = self.pace;
        let e = self.curve.eval(c * w);
        CurveEval3 {
            point: e.point,
            tangent: e.tangent * c,
            second: e.second * (c * c),
        }
    }
    fn period(&self) -> Option<T> {
        self.curve.period().map(|p| p / self.pace.abs())
    }
}

/// The smallest horizontal speed `‖f′_xy(w)‖` (m per unit of `w`) over `samples + 1` evenly
/// spaced values of `w` in `[from, to]`, or `None` if `f`, `f′` or `f″` is not finite at one of
/// them: a front end refuses a curve whose horizontal speed reaches 0 (the 3-D law divides by
/// it).
pub fn min_horizontal_speed<T: Real, C: Curve3<T> + ?Sized>(
    curve: &C,
    from: T,
    to: T,
    samples: u32,
) -> Option<T> {
    crate::parametric::curve::least_over(from, to, samples, |w| {
        let e = curve.eval(w);
        let finite = e
            .point
            .iter()
            .chain(e.tangent.iter())
            .chain(e.second.iter())
            .all(nalgebra::ComplexField::is_finite);
        finite.then(|| e.tangent.xy().norm())
    })
}
