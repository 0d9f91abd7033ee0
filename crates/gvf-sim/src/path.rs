//! The path a scenario names: a built-in shape or a formula, placed in the target frame.

use gvf_core::{LevelSet, LevelSetEval, Placed, Shape, Vec2};
use gvf_expr::ExprPath;

use crate::error::ScenarioError;
use crate::scenario::{PathKind, PathSpec, builtin_shape, check_path_keys, place};

/// A scenario's path: any built-in or a formula, with its placement.
#[derive(Clone, Debug)]
pub enum SimPath {
    /// A built-in shape.
    Builtin(Placed<Shape<f64>, f64>),
    /// A formula `φ(x, y)` (exact derivatives, see `gvf-expr`).
    Formula(Placed<ExprPath, f64>),
}

impl SimPath {
    /// Builds the path of `[path]`.
    pub fn from_spec(p: &PathSpec) -> Result<Self, ScenarioError> {
        match p.kind {
            PathKind::Expr => {
                check_path_keys(p)?;
                let phi = p.phi.as_deref().ok_or_else(|| {
                    ScenarioError::new("path.phi", "required for kind = \"expr\"")
                })?;
                let params = p.params.clone().unwrap_or_default();
                let expr = ExprPath::with_parameters(phi, params).map_err(|e| match e {
                    gvf_expr::ExprError::InvalidParameter { name, reason } => {
                        ScenarioError::new(format!("path.params.{name}"), reason)
                    }
                    other => ScenarioError::new("path.phi", other.to_string()),
                })?;
                Ok(Self::Formula(place(p, expr)?))
            }
            _ => Ok(Self::Builtin(place(p, builtin_shape(p)?)?)),
        }
    }

    /// Checks `φ`, `∇φ`, `∇²φ` are finite at target-frame point `p`; the message says why not.
    pub fn check_at(&self, p: &Vec2<f64>) -> Result<(), String> {
        let e = self.eval(p);
        let ok = e.value.is_finite()
            && e.gradient.iter().all(|x| x.is_finite())
            && e.hessian.iter().all(|x| x.is_finite());
        if ok {
            Ok(())
        } else {
            Err(format!(
                "not finite at target-frame point ({}, {})",
                p.x, p.y
            ))
        }
    }
}

impl LevelSet<f64> for SimPath {
    #[inline]
    fn eval(&self, p: &Vec2<f64>) -> LevelSetEval<f64> {
        match self {
            Self::Builtin(b) => b.eval(p),
            Self::Formula(f) => f.eval(p),
        }
    }
}
