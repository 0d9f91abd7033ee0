//! The curve of a parametric scenario: a built-in or a formula, paced and placed in the target
//! frame.

use gvf_core::Vec2;
use gvf_core::math::Rot2;
use gvf_core::parametric::{CubicSpline, Curve, CurveEval, Lissajous, ParametricEllipse, Trefoil};
use gvf_expr::ExprCurve;

/// Most waypoints of a `curve = "spline"`.
pub const MAX_WAYPOINTS: usize = 64;

/// The curve `f` as written in `[path]`, before its pace and placement.
#[derive(Clone, Debug, PartialEq)]
pub enum CurveShape {
    /// `curve = "trefoil"`.
    Trefoil(Trefoil<f64>),
    /// `curve = "lissajous"`.
    Lissajous(Lissajous<f64>),
    /// `curve = "ellipse"`.
    Ellipse(ParametricEllipse<f64>),
    /// `curve = "spline"` (boxed: its fixed arrays are large).
    Spline(Box<CubicSpline<f64, MAX_WAYPOINTS>>),
    /// `x = "..."`, `y = "..."`.
    Formula(ExprCurve),
}

impl Curve<f64> for CurveShape {
    #[inline]
    fn eval(&self, w: f64) -> CurveEval<f64> {
        match self {
            Self::Trefoil(c) => c.eval(w),
            Self::Lissajous(c) => c.eval(w),
            Self::Ellipse(c) => c.eval(w),
            Self::Spline(c) => c.eval(w),
            Self::Formula(c) => c.eval(w),
        }
    }
    fn period(&self) -> Option<f64> {
        match self {
            Self::Trefoil(c) => c.period(),
            Self::Lissajous(c) => c.period(),
            Self::Ellipse(c) => c.period(),
            Self::Spline(c) => c.period(),
            Self::Formula(c) => c.period(),
        }
    }
}

/// `g(w) = o + R(θ) f(c w)` in the target frame (m): the shape `f` at pace `c` (`[path] beta`),
/// rotated by `θ` (`rotation`) and moved to `o` (`offset`), so `g′ = c R f′` and
/// `g″ = c² R f″`.
#[derive(Clone, Debug, PartialEq)]
pub struct SimCurve {
    shape: CurveShape,
    pace: f64,
    offset: Vec2<f64>,
    rotation: Rot2<f64>,
}

impl SimCurve {
    /// The curve `o + R(θ) f(c w)` (`pace = c`, nonzero and finite; checked by the scenario).
    pub fn new(shape: CurveShape, pace: f64, offset: Vec2<f64>, rotation: f64) -> Self {
        Self {
            shape,
            pace,
            offset,
            rotation: Rot2::new(rotation),
        }
    }

    /// The same curve at pace 1: what Paparazzi's law is given (it paces the curve itself).
    #[must_use]
    pub fn unpaced(&self) -> Self {
        Self {
            pace: 1.0,
            ..self.clone()
        }
    }

    /// The pace `c`.
    pub fn pace(&self) -> f64 {
        self.pace
    }

    /// The shape.
    pub fn shape(&self) -> &CurveShape {
        &self.shape
    }
}

impl Curve<f64> for SimCurve {
    #[inline]
    fn eval(&self, w: f64) -> CurveEval<f64> {
        let c = self.pace;
        let e = self.shape.eval(c * w);
        let r = &self.rotation;
        CurveEval {
            point: self.offset + r.apply(&e.point),
            tangent: r.apply(&e.tangent) * c,
            second: r.apply(&e.second) * (c * c),
        }
    }
    fn period(&self) -> Option<f64> {
        self.shape.period().map(|p| p / self.pace.abs())
    }
}
