//! Formula curves `p = f(w)`: the two coordinates written as text in the variable `w`.

use std::collections::BTreeMap;

use gvf_core::Vec2;
use gvf_core::parametric::{Curve, CurveEval};

use crate::error::ExprError;
use crate::{check_parameters, parse, tape};

/// A parametric curve `[x(w), y(w)]` (m, target frame) given by two formulas in `w`, e.g.
/// `x = "80*cos(w)"`, `y = "40*sin(2*w)"`, with named parameters, usable wherever the core wants
/// a [`Curve<f64>`]. The syntax is [`ExprPath`](crate::ExprPath)'s with `w` the one variable
/// (`x` and `y` are not names here). `f′` and `f″` are exact: each formula is compiled to the
/// same hyper-dual tape, evaluated with `w` in its first slot, whose `∂` and `∂²` parts are the
/// derivatives in `w`.
///
/// ```
/// use approx::assert_relative_eq;
/// use gvf_core::parametric::{Curve, ParametricEllipse};
/// use gvf_expr::ExprCurve;
///
/// let curve = ExprCurve::new("a*cos(w)", "b*sin(w)", &[("a", 120.0), ("b", 60.0)])?;
/// let builtin = ParametricEllipse::new(120.0, 60.0).unwrap();
/// let (f, g) = (curve.eval(0.7), builtin.eval(0.7));
/// assert_relative_eq!(f.point, g.point, epsilon = 1e-12);
/// assert_relative_eq!(f.tangent, g.tangent, epsilon = 1e-12);
/// assert_relative_eq!(f.second, g.second, epsilon = 1e-12);
/// # Ok::<(), gvf_expr::ExprError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ExprCurve {
    sources: [String; 2],
    parameters: BTreeMap<String, f64>,
    tapes: [tape::Tape; 2],
}

impl ExprCurve {
    /// Parses `x` and `y`, formulas in `w`, with the named `parameters`.
    ///
    /// Errors as for [`ExprPath::new`](crate::ExprPath::new); `w` is reserved for parameters.
    /// Whether the curve is finite and regular is checked separately, by
    /// [`check_finite_at`](Self::check_finite_at) and
    /// [`min_speed`](gvf_core::parametric::min_speed).
    pub fn new<K: AsRef<str>>(
        x: &str,
        y: &str,
        parameters: &[(K, f64)],
    ) -> Result<Self, ExprError> {
        let mut map = BTreeMap::new();
        for (k, v) in parameters {
            let k = k.as_ref();
            if map.insert(k.to_owned(), *v).is_some() {
                return Err(ExprError::InvalidParameter {
                    name: k.to_owned(),
                    reason: "given more than once",
                });
            }
        }
        Self::with_parameters(x, y, map)
    }

    /// As [`new`](Self::new), with the parameters in a map.
    pub fn with_parameters(
        x: &str,
        y: &str,
        parameters: BTreeMap<String, f64>,
    ) -> Result<Self, ExprError> {
        check_parameters(&parameters, &["w"])?;
        let compile = |src: &str| {
            let tree = parse::parse_curve(src, &parameters)?;
            tape::Tape::compile(&tree).ok_or_else(|| ExprError::Syntax {
                column: 1,
                message: "formula too large".to_owned(),
            })
        };
        let tapes = [compile(x)?, compile(y)?];
        Ok(Self {
            sources: [x.to_owned(), y.to_owned()],
            parameters,
            tapes,
        })
    }

    /// The formulas `[x(w), y(w)]`, as given.
    pub fn sources(&self) -> [&str; 2] {
        [&self.sources[0], &self.sources[1]]
    }

    /// The parameters, by name.
    pub fn parameters(&self) -> &BTreeMap<String, f64> {
        &self.parameters
    }

    /// `Ok` if `f`, `f′` and `f″` are all finite at `w`, else [`ExprError::NonFinite`] naming
    /// the point `(w, 0)` (in its `x`, `y` fields) and the first quantity that is not.
    pub fn check_finite_at(&self, w: f64) -> Result<(), ExprError> {
        let e = self.eval(w);
        let quantity = if !e.point.iter().all(|v| v.is_finite()) {
            "value"
        } else if !e.tangent.iter().all(|v| v.is_finite()) {
            "first derivative"
        } else if !e.second.iter().all(|v| v.is_finite()) {
            "second derivative"
        } else {
            return Ok(());
        };
        Err(ExprError::NonFinite {
            x: w,
            y: 0.0,
            quantity,
        })
    }
}

impl Curve<f64> for ExprCurve {
    #[inline]
    fn eval(&self, w: f64) -> CurveEval<f64> {
        let a = self.tapes[0].eval(w, 0.0);
        let b = self.tapes[1].eval(w, 0.0);
        CurveEval {
            point: Vec2::new(a.v, b.v),
            tangent: Vec2::new(a.dx, b.dx),
            second: Vec2::new(a.xx, b.xx),
        }
    }
}
