//! # gvf-expr
//!
//! Formula paths for gvf: an implicit curve `φ(x, y) = 0` written as text, e.g.
//! `"y - A*sin(2*pi*x/L)"`, with named parameters, usable wherever the core wants a
//! [`gvf_core::LevelSet<f64>`]. `x`, `y` are target-frame coordinates in m (guidance-math.md,
//! "Moving path": the path is the zero set of a C² function `φ(p)` given in the frame `T`).
//!
//! ```
//! use approx::assert_relative_eq;
//! use gvf_core::{LevelSet, Sinusoid, Vec2};
//! use gvf_expr::ExprPath;
//!
//! let path = ExprPath::new("y - A*sin(k*x + phase)", &[("A", 20.0), ("k", 0.25), ("phase", 0.5)])?;
//! let builtin = Sinusoid::new(20.0, 0.25, 0.5).unwrap();
//! let p = Vec2::new(3.0, -1.0);
//! let (f, g) = (path.eval(&p), builtin.eval(&p));
//! assert_relative_eq!(f.value, g.value, epsilon = 1e-12);
//! assert_relative_eq!(f.gradient, g.gradient, epsilon = 1e-12);
//! assert_relative_eq!(f.hessian, g.hessian, epsilon = 1e-12);
//! # Ok::<(), gvf_expr::ExprError>(())
//! ```
//!
//! ## Syntax
//!
//! Numbers (`2`, `0.5`, `1e-3`), `x`, `y`, parameters, the constants `pi` and `e`; the operators
//! `+ - * / ^` (`^` right-associative and tighter than unary minus: `-x^2 = -(x^2)`),
//! parentheses; the functions `sin cos tan asin acos atan sinh cosh tanh exp ln sqrt` and
//! `atan2(u, w) hypot(u, w) pow(u, w)`. `abs`, `min`, `max`, `floor` and the like are left out
//! on purpose: they are not C², and the guidance law needs `∇²φ` (17). A parameter shadows
//! nothing: `x`, `y`, `pi`, `e` and the function names are reserved.
//!
//! Limits, so that no text can exhaust memory or the stack: at most 65,536 bytes (checked
//! before anything is read), 4,096 tokens and 128 levels of nesting.
//!
//! ## How the derivatives are computed, and why
//!
//! The guidance law needs `φ`, `∇φ` and `∇²φ` together, once per step, so this crate computes
//! all three exactly (to rounding) in one pass by forward-mode automatic differentiation with
//! second-order hyper-dual numbers `(v, ∂x, ∂y, ∂xx, ∂xy, ∂yy)`. The formula is parsed once, at
//! construction, by a small recursive-descent parser; parameters and constants are substituted
//! and constant sub-trees folded; the tree is compiled to a flat tape of instructions with
//! shared common sub-expressions, every linear part fused into one instruction
//! (`k₀ a + k₁ b + k₂`), one-argument functions of an affine argument fused (`sin(k x + ϕ)`,
//! `(x − x₀)²`, integer powers), and the operand that the previous instruction just produced
//! kept in an accumulator in CPU registers (only values needed later are stored). Evaluating is a
//! loop over the tape on a small stack array: no recursion, no allocation, no finite
//! differences. Existing expression crates (e.g. `exmex`) differentiate symbolically one partial
//! at a time: `∇²φ` would then be six separately evaluated expressions, several times slower
//! than one hyper-dual pass.
//!
//! A formula that is a polynomial of degree ≤ 2 in `(x, y)` (lines, circles, ellipses, any
//! conic: [`ExprPath::is_quadratic`]) is its own second-order Taylor expansion, so its
//! coefficients are taken from the tape once, at construction, and each evaluation is the
//! quadratic form about its stationary point: as exact, and as fast as a built-in shape.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod curve;
mod error;
mod parse;
mod tape;

use std::collections::BTreeMap;

use gvf_core::{LevelSet, LevelSetEval, Mat2, Vec2};

pub use curve::{ExprCurve, ExprCurve3};
pub use error::ExprError;

/// An implicit path `φ(x, y) = 0` given by a formula, with exact `φ`, `∇φ`, `∇²φ`
/// (see the crate docs for the syntax and the method).
#[derive(Clone, Debug, PartialEq)]
pub struct ExprPath {
    source: String,
    parameters: BTreeMap<String, f64>,
    tape: tape::Tape,
    quadratic: Option<Quadratic>,
}

/// A formula of degree ≤ 2 in `(x, y)` (a line, circle, ellipse, any conic) is its own exact
/// second-order Taylor expansion, `φ(p) = c + g·d + ½ dᵀ H d` with `d = p − p₀`: `∇φ = g + H d`,
/// `∇²φ = H`. Its coefficients come from the tape at construction; `p₀` is the stationary point
/// `−H⁻¹ ∇φ(0)` when `H` is invertible (the centre of a circle or ellipse, so no cancellation
/// near the curve), else the origin.
#[derive(Clone, Debug, PartialEq)]
struct Quadratic {
    p0: Vec2<f64>,
    c: f64,
    g: Vec2<f64>,
    h: Mat2<f64>,
}

impl Quadratic {
    fn of(tape: &tape::Tape) -> Option<Self> {
        let at = |p: &Vec2<f64>| {
            let e = tape.eval(p.x, p.y);
            (
                e.v,
                Vec2::new(e.dx, e.dy),
                Mat2::new(e.xx, e.xy, e.xy, e.yy),
            )
        };
        let (_, g0, h) = at(&Vec2::zeros());
        let p0 = match h.try_inverse() {
            Some(inv) if h.determinant().abs() > 1e-12 * h.norm_squared() => -(inv * g0),
            _ => Vec2::zeros(),
        };
        let (c, g, _) = at(&p0);
        let finite = c.is_finite()
            && g.iter()
                .chain(h.iter())
                .chain(p0.iter())
                .all(|v| v.is_finite());
        finite.then_some(Self { p0, c, g, h })
    }
}

impl ExprPath {
    /// Parses `source` with the named `parameters` (`&[("A", 20.0)]`, or `&[(String, f64)]`).
    ///
    /// Errors: [`ExprError::Syntax`], [`ExprError::UnknownName`], [`ExprError::Arity`] for the
    /// text; [`ExprError::InvalidParameter`] for a reserved, duplicated, malformed or non-finite
    /// parameter. Whether the formula is finite somewhere is checked separately, by
    /// [`check_finite_at`](Self::check_finite_at).
    pub fn new<K: AsRef<str>>(source: &str, parameters: &[(K, f64)]) -> Result<Self, ExprError> {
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
        Self::with_parameters(source, map)
    }

    /// As [`new`](Self::new), with the parameters in a map.
    pub fn with_parameters(
        source: &str,
        parameters: BTreeMap<String, f64>,
    ) -> Result<Self, ExprError> {
        check_parameters(&parameters, &[])?;
        let tree = parse::parse(source, &parameters)?;
        let tape = tape::Tape::compile(&tree).ok_or_else(|| ExprError::Syntax {
            column: 1,
            message: "formula too large".to_owned(),
        })?;
        let quadratic = if tree.degree().is_some_and(|d| d <= 2) {
            Quadratic::of(&tape)
        } else {
            None
        };
        Ok(Self {
            source: source.to_owned(),
            parameters,
            tape,
            quadratic,
        })
    }

    /// The formula text, as given.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The parameters, by name.
    pub fn parameters(&self) -> &BTreeMap<String, f64> {
        &self.parameters
    }

    /// Whether the formula is a polynomial of degree ≤ 2 evaluated by its exact quadratic form
    /// (see the crate docs).
    pub fn is_quadratic(&self) -> bool {
        self.quadratic.is_some()
    }

    /// The number of instructions of the compiled tape (after folding and sharing).
    pub fn instructions(&self) -> usize {
        self.tape.len()
    }

    /// The number of hyper-dual registers an evaluation uses.
    pub fn registers(&self) -> usize {
        self.tape.registers()
    }

    /// `Ok` if `φ`, `∇φ` and `∇²φ` are all finite at `p` (m, target frame), else
    /// [`ExprError::NonFinite`] naming the point and the first quantity that is not
    /// (e.g. `ln(x)` at `x = −1`, `1/x` at `x = 0`).
    pub fn check_finite_at(&self, p: &Vec2<f64>) -> Result<(), ExprError> {
        let e = self.eval(p);
        let quantity = if !e.value.is_finite() {
            "value"
        } else if !e.gradient.iter().all(|v| v.is_finite()) {
            "gradient"
        } else if !e.hessian.iter().all(|v| v.is_finite()) {
            "Hessian"
        } else {
            return Ok(());
        };
        Err(ExprError::NonFinite {
            x: p.x,
            y: p.y,
            quantity,
        })
    }
}

impl LevelSet<f64> for ExprPath {
    #[inline]
    fn eval(&self, p: &Vec2<f64>) -> LevelSetEval<f64> {
        if let Some(q) = &self.quadratic {
            let d = p - q.p0;
            let hd = q.h * d;
            return LevelSetEval {
                value: q.c + q.g.dot(&d) + 0.5 * d.dot(&hd),
                gradient: q.g + hd,
                hessian: q.h,
            };
        }
        let h = self.tape.eval(p.x, p.y);
        LevelSetEval {
            value: h.v,
            gradient: Vec2::new(h.dx, h.dy),
            hessian: Mat2::new(h.xx, h.xy, h.xy, h.yy),
        }
    }
}

/// Checks the parameters: valid identifiers, not reserved (nor one of `extra`), finite.
pub(crate) fn check_parameters(
    parameters: &BTreeMap<String, f64>,
    extra: &[&str],
) -> Result<(), ExprError> {
    for (name, v) in parameters {
        let reason = if !parse::is_identifier(name) {
            "not a valid name (letters, digits and `_`, not starting with a digit)"
        } else if parse::RESERVED.contains(&name.as_str()) {
            "reserved (x, y, pi, e and the function names)"
        } else if extra.contains(&name.as_str()) {
            "reserved (the curve's variable)"
        } else if !v.is_finite() {
            "must be a finite number"
        } else {
            continue;
        };
        return Err(ExprError::InvalidParameter {
            name: name.clone(),
            reason,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The quadratic form is taken for exactly the polynomials of degree ≤ 2, and agrees with
    /// the hyper-dual tape (value, gradient, Hessian) everywhere.
    #[test]
    fn quadratic_form_matches_the_tape() {
        let quadratic = [
            "x^2 + y^2 - 36",
            "(x - 3)^2 + (y + 4)^2 - 25",
            "0.5*x^2 + 2*y^2 - x*y + 3*x - 7",
            "-0.5*x + 0.8*y - 2",
            "x*y - 1",
            "(x - 1000)^2/4 + (y - 2000)^2 - 9",
        ];
        let not = [
            "y - 20*sin(x)",
            "(x^2 + y^2)^2 - 2*(x^2 - y^2)",
            "x^3 - y",
            "1/x + y",
            "sqrt(x^2 + y^2) - 6",
        ];
        for src in not {
            assert!(
                !ExprPath::new::<&str>(src, &[]).unwrap().is_quadratic(),
                "{src}"
            );
        }
        for src in quadratic {
            let f = ExprPath::new::<&str>(src, &[]).unwrap();
            assert!(f.is_quadratic(), "{src}");
            for k in 0..200 {
                let t = f64::from(k);
                let p = Vec2::new(
                    1000.0 + 30.0 * (0.37 * t).sin(),
                    2000.0 + 30.0 * (0.91 * t).cos(),
                ) * f64::from(k % 2)
                    + Vec2::new(20.0 * (1.3 * t).cos(), 20.0 * (0.7 * t).sin());
                let q = f.eval(&p);
                let h = f.tape.eval(p.x, p.y);
                let scale = 1.0 + h.v.abs() + h.dx.abs() + h.dy.abs();
                assert!(
                    (q.value - h.v).abs() <= 1e-12 * scale,
                    "{src} at {p:?}: {} vs {}",
                    q.value,
                    h.v
                );
                assert!(
                    (q.gradient - Vec2::new(h.dx, h.dy)).norm() <= 1e-12 * scale,
                    "{src}"
                );
                assert!(
                    (q.hessian - Mat2::new(h.xx, h.xy, h.xy, h.yy)).norm() <= 1e-12,
                    "{src}"
                );
            }
        }
    }
}
