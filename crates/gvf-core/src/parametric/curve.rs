//! The parametric-curve capability: a C² map `w ↦ f(w)` of the plane whose image is the path.

use crate::GvfError;
use crate::math::{Real, Vec2};

/// `f(w)`, `f′(w)` and `f″(w)` at one value of the curve parameter, evaluated together.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveEval<T> {
    /// `f(w)`, m (target frame).
    pub point: Vec2<T>,
    /// `f′(w) = df/dw`, m per unit of `w`.
    pub tangent: Vec2<T>,
    /// `f″(w) = d²f/dw²`, m per unit of `w` squared.
    pub second: Vec2<T>,
}

/// A C² parametric curve `p = f(w)` in the target frame `T` (m): the desired path of the
/// parametric field (docs/parametric.md). The law needs `f`, `f′` and `f″`; a regular curve
/// (`f′ ≠ 0`) makes the field's horizontal part nonzero on the path.
pub trait Curve<T: Real> {
    /// `(f, f′, f″)` at `w`: the one call the law makes.
    fn eval(&self, w: T) -> CurveEval<T>;
    /// The period `P > 0` of a closed curve, `f(w + P) = f(w)`; `None` for an open curve or an
    /// unknown period (the default).
    fn period(&self) -> Option<T> {
        None
    }
}

impl<T: Real, C: Curve<T> + ?Sized> Curve<T> for &C {
    #[inline]
    fn eval(&self, w: T) -> CurveEval<T> {
        (**self).eval(w)
    }
    #[inline]
    fn period(&self) -> Option<T> {
        (**self).period()
    }
}

/// A curve run at another pace: `g(w) = f(c w)`, so `g′ = c f′(c w)` and `g″ = c² f″(c w)`.
/// With `c = β s` it is the curve Paparazzi's `gvf_parametric` flies when its trajectory is `f`
/// and its parameters are `β` and `s` (docs/parametric.md, "Paparazzi's parameters").
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Paced<C, T> {
    /// The curve `f`.
    pub curve: C,
    /// The pace `c` (nonzero, finite).
    pub pace: T,
}

impl<C, T: Real> Paced<C, T> {
    /// `f(c w)` for `pace = c` (finite, nonzero; a negative pace reverses the direction).
    pub fn new(curve: C, pace: T) -> Result<Self, GvfError> {
        crate::error::finite(pace, "pace")?;
        if pace == T::zero() {
            return Err(GvfError::NotPositive("pace"));
        }
        Ok(Self { curve, pace })
    }
}

impl<T: Real, C: Curve<T>> Curve<T> for Paced<C, T> {
    #[inline]
    fn eval(&self, w: T) -> CurveEval<T> {
        let c = self.pace;
        let e = self.curve.eval(c * w);
        CurveEval {
            point: e.point,
            tangent: e.tangent * c,
            second: e.second * (c * c),
        }
    }
    fn period(&self) -> Option<T> {
        self.curve.period().map(|p| p / self.pace.abs())
    }
}

/// The smallest speed `‖f′(w)‖` (m per unit of `w`) over `samples + 1` evenly spaced values of
/// `w` in `[from, to]`, or `None` if `f`, `f′` or `f″` is not finite at one of them. A front end
/// checks a curve with it before flying it: the law divides by `‖f′‖` near the path.
pub fn min_speed<T: Real, C: Curve<T> + ?Sized>(
    curve: &C,
    from: T,
    to: T,
    samples: u32,
) -> Option<T> {
    least_over(from, to, samples, |w| {
        let e = curve.eval(w);
        let finite = e
            .point
            .iter()
            .chain(e.tangent.iter())
            .chain(e.second.iter())
            .all(nalgebra::ComplexField::is_finite);
        finite.then(|| e.tangent.norm())
    })
}

/// The least of `speed(w)` over `samples + 1` evenly spaced values of `w` in `[from, to]`, or
/// `None` as soon as `speed` is `None` at one of them (the curve is not finite there).
pub(crate) fn least_over<T: Real>(
    from: T,
    to: T,
    samples: u32,
    speed: impl Fn(T) -> Option<T>,
) -> Option<T> {
    let n = samples.max(1);
    let step = (to - from) / crate::math::lit(f64::from(n));
    let mut least: Option<T> = None;
    for i in 0..=n {
        let v = speed(from + step * crate::math::lit(f64::from(i)))?;
        least = Some(least.map_or(v, |l| if v < l { v } else { l }));
    }
    least
}
