//! Formula curves `p = f(w)`: the two (or, in space, three) coordinates written as text in the
//! variable `w`.

use std::collections::BTreeMap;

use gvf_core::parametric::{Curve, Curve3, CurveEval, CurveEval3};
use gvf_core::{Vec2, Vec3};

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
    formulas: Formulas<2>,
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
        Self::with_parameters(x, y, parameter_map(parameters)?)
    }

    /// As [`new`](Self::new), with the parameters in a map.
    pub fn with_parameters(
        x: &str,
        y: &str,
        parameters: BTreeMap<String, f64>,
    ) -> Result<Self, ExprError> {
        Ok(Self {
            formulas: Formulas::new([x, y], parameters)?,
        })
    }

    /// The formulas `[x(w), y(w)]`, as given.
    pub fn sources(&self) -> [&str; 2] {
        self.formulas.sources()
    }

    /// The parameters, by name.
    pub fn parameters(&self) -> &BTreeMap<String, f64> {
        &self.formulas.parameters
    }

    /// `Ok` if `f`, `f′` and `f″` are all finite at `w`, else [`ExprError::NonFinite`] naming
    /// the point `(w, 0)` (in its `x`, `y` fields) and the first quantity that is not.
    pub fn check_finite_at(&self, w: f64) -> Result<(), ExprError> {
        self.formulas.check_finite_at(w)
    }
}

impl Curve<f64> for ExprCurve {
    #[inline]
    fn eval(&self, w: f64) -> CurveEval<f64> {
        let [a, b] = self.formulas.eval(w);
        CurveEval {
            point: Vec2::new(a.v, b.v),
            tangent: Vec2::new(a.dx, b.dx),
            second: Vec2::new(a.xx, b.xx),
        }
    }
}

/// A parametric curve in space `[x(w), y(w), z(w)]` (m: `x, y` in the target frame, `z` the
/// altitude) given by three formulas in `w`, usable wherever the core wants a
/// [`Curve3<f64>`]; as [`ExprCurve`] otherwise, with `f′` and `f″` exact.
///
/// ```
/// use approx::assert_relative_eq;
/// use gvf_core::parametric::{Curve3, Helix};
/// use gvf_expr::ExprCurve3;
///
/// let curve = ExprCurve3::new("r*cos(w)", "r*sin(w)", "100 + c*w", &[("r", 80.0), ("c", 5.0)])?;
/// let builtin = Helix::new(80.0, 100.0, 5.0).unwrap();
/// let (f, g) = (curve.eval(0.7), builtin.eval(0.7));
/// assert_relative_eq!(f.point, g.point, epsilon = 1e-12);
/// assert_relative_eq!(f.tangent, g.tangent, epsilon = 1e-12);
/// assert_relative_eq!(f.second, g.second, epsilon = 1e-12);
/// # Ok::<(), gvf_expr::ExprError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ExprCurve3 {
    formulas: Formulas<3>,
}

impl ExprCurve3 {
    /// Parses `x`, `y` and `z`, formulas in `w`, with the named `parameters`; errors as for
    /// [`ExprCurve::new`]. Whether the curve is finite and its horizontal part regular is checked
    /// separately, by [`check_finite_at`](Self::check_finite_at) and
    /// [`min_horizontal_speed`](gvf_core::parametric::min_horizontal_speed).
    pub fn new<K: AsRef<str>>(
        x: &str,
        y: &str,
        z: &str,
        parameters: &[(K, f64)],
    ) -> Result<Self, ExprError> {
        Self::with_parameters(x, y, z, parameter_map(parameters)?)
    }

    /// As [`new`](Self::new), with the parameters in a map.
    pub fn with_parameters(
        x: &str,
        y: &str,
        z: &str,
        parameters: BTreeMap<String, f64>,
    ) -> Result<Self, ExprError> {
        Ok(Self {
            formulas: Formulas::new([x, y, z], parameters)?,
        })
    }

    /// The formulas `[x(w), y(w), z(w)]`, as given.
    pub fn sources(&self) -> [&str; 3] {
        self.formulas.sources()
    }

    /// The parameters, by name.
    pub fn parameters(&self) -> &BTreeMap<String, f64> {
        &self.formulas.parameters
    }

    /// As [`ExprCurve::check_finite_at`].
    pub fn check_finite_at(&self, w: f64) -> Result<(), ExprError> {
        self.formulas.check_finite_at(w)
    }
}

impl Curve3<f64> for ExprCurve3 {
    #[inline]
    fn eval(&self, w: f64) -> CurveEval3<f64> {
        let [a, b, c] = self.formulas.eval(w);
        CurveEval3 {
            point: Vec3::new(a.v, b.v, c.v),
            tangent: Vec3::new(a.dx, b.dx, c.dx),
            second: Vec3::new(a.xx, b.xx, c.xx),
        }
    }
}

/// The named parameters as a map; a name given twice is an error.
fn parameter_map<K: AsRef<str>>(
    parameters: &[(K, f64)],
) -> Result<BTreeMap<String, f64>, ExprError> {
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
    Ok(map)
}

/// `N` coordinate formulas in `w`, each compiled to a hyper-dual tape.
#[derive(Clone, Debug, PartialEq)]
struct Formulas<const N: usize> {
    sources: [String; N],
    parameters: BTreeMap<String, f64>,
    tapes: [tape::Tape; N],
}

impl<const N: usize> Formulas<N> {
    fn new(sources: [&str; N], parameters: BTreeMap<String, f64>) -> Result<Self, ExprError> {
        check_parameters(&parameters, &["w"])?;
        let compile = |src: &str| {
            let tree = parse::parse_curve(src, &parameters)?;
            tape::Tape::compile(&tree).ok_or_else(|| ExprError::Syntax {
                column: 1,
                message: "formula too large".to_owned(),
            })
        };
        let mut tapes = Vec::with_capacity(N);
        for src in sources {
            tapes.push(compile(src)?);
        }
        let tapes = tapes
            .try_into()
            .unwrap_or_else(|_| unreachable!("one tape per formula"));
        Ok(Self {
            sources: sources.map(str::to_owned),
            parameters,
            tapes,
        })
    }

    fn sources(&self) -> [&str; N] {
        core::array::from_fn(|i| self.sources[i].as_str())
    }

    #[inline]
    fn eval(&self, w: f64) -> [tape::Hd; N] {
        core::array::from_fn(|i| self.tapes[i].eval(w, 0.0))
    }

    fn check_finite_at(&self, w: f64) -> Result<(), ExprError> {
        let e = self.eval(w);
        let quantity = if !e.iter().all(|d| d.v.is_finite()) {
            "value"
        } else if !e.iter().all(|d| d.dx.is_finite()) {
            "first derivative"
        } else if !e.iter().all(|d| d.xx.is_finite()) {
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
