//! The path of a scenario: its specification (`[path]`, or the same keys from Python), checked
//! against its kind, and the level set it builds, a built-in shape or a formula placed in the
//! target frame.

use std::collections::BTreeMap;

use gvf_core::baseline::Track;
use gvf_core::{Circle, Ellipse, LevelSet, LevelSetEval, Line, Placed, Shape, Sinusoid, Vec2};
use gvf_expr::ExprPath;
use serde::{Deserialize, Serialize};

use crate::error::{ScenarioError, ensure, positive};

/// The kinds of path.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum PathKind {
    /// `φ = −sin θ (x − x₀) + cos θ (y − y₀)`: keys `point`, `angle`.
    Line,
    /// `φ = x² + y² − r²`: key `radius`.
    Circle,
    /// `φ = (b/a) x² + (a/b) y² − a b`: key `semi_axes = [a, b]`.
    Ellipse,
    /// `φ = y − A sin(k x + ϕ)`: keys `amplitude`, `wavelength` or `wavenumber`, `phase`.
    Sinusoid,
    /// A formula: keys `phi`, `params`.
    Expr,
    /// A parametric curve `p = f(w)` flown with the singularity-free field
    /// ([`crate::parametric`]): keys `curve` (or `x`, `y`, `params`), its parameters, `k`,
    /// `delta`, `beta`, `l`, `law`, `w_range`.
    Parametric,
}

impl PathKind {
    /// The kind as written in a scenario (`"circle"`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Line => "line",
            Self::Circle => "circle",
            Self::Ellipse => "ellipse",
            Self::Sinusoid => "sinusoid",
            Self::Expr => "expr",
            Self::Parametric => "parametric",
        }
    }
}

/// The paper's direction of travel, `s = 1`.
fn forward() -> i8 {
    1
}

/// `[path]`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PathSpec {
    /// Which shape.
    pub kind: PathKind,
    /// Circle radius, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// Ellipse semi-axes `[a, b]` along the shape's x and y, m.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "crate::exact::optional"
    )]
    pub semi_axes: Option<[f64; 2]>,
    /// Sinusoid amplitude `A`, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub amplitude: Option<f64>,
    /// Sinusoid wavelength `2π/k`, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wavelength: Option<f64>,
    /// Sinusoid wavenumber `k`, rad/m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wavenumber: Option<f64>,
    /// Sinusoid phase `ϕ`, rad.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub phase: Option<f64>,
    /// Line: a point on it, m.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "crate::exact::optional"
    )]
    pub point: Option<[f64; 2]>,
    /// Line: direction angle, rad.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angle: Option<f64>,
    /// Formula `φ(x, y)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub phi: Option<String>,
    /// Formula parameters.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub params: Option<BTreeMap<String, f64>>,
    /// Parametric: the built-in curve (`kind = "parametric"`, without `x`, `y`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub curve: Option<crate::parametric::CurveName>,
    /// Parametric trefoil: `[R, r]`, mean radius and lobe amplitude, m.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "crate::exact::optional"
    )]
    pub radii: Option<[f64; 2]>,
    /// Parametric trefoil `[ω₁, ω₂]` or Lissajous `[ω_x, ω_y]`, rad per unit of `w`.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "crate::exact::optional"
    )]
    pub frequencies: Option<[f64; 2]>,
    /// Parametric Lissajous `[a_x, a_y]`, m.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "crate::exact::optional"
    )]
    pub amplitudes: Option<[f64; 2]>,
    /// Parametric Lissajous `[δ_x, δ_y]`, rad.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "crate::exact::optional"
    )]
    pub phases: Option<[f64; 2]>,
    /// Parametric spline: the waypoints of the closed curve, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub waypoints: Option<Vec<[f64; 2]>>,
    /// Parametric formula `x(w)`, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub x: Option<String>,
    /// Parametric formula `y(w)`, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y: Option<String>,
    /// Parametric: `[w_from, w_to]`, the range of `w` drawn and searched for a vehicle's
    /// start (default one period of a closed curve).
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "crate::exact::optional"
    )]
    pub w_range: Option<[f64; 2]>,
    /// Parametric: `[k_x, k_y]`, the field's gains, units of `w` per m.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "crate::exact::optional"
    )]
    pub k: Option<[f64; 2]>,
    /// Parametric: `δ ∈ (0, 1)`, the singular threshold of `‖χ_xy‖ / ‖f′‖`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub delta: Option<f64>,
    /// Parametric: `β > 0`, the pace of `w` (the curve flown is `f(β w)`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta: Option<f64>,
    /// Parametric, `law = "paparazzi"`: Paparazzi's `L > 0`, 1/m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub l: Option<f64>,
    /// Parametric: the course-rate law, `"exact"` (default) or `"paparazzi"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub law: Option<crate::parametric::ParametricLawName>,
    /// Offset of the shape's origin in the target frame, m.
    #[serde(default, deserialize_with = "crate::exact::array")]
    pub offset: [f64; 2],
    /// Rotation of the shape in the target frame, rad.
    #[serde(default)]
    pub rotation: f64,
    /// Direction of travel `s`: `1` (the paper's) or `-1`.
    #[serde(default = "forward")]
    pub direction: i8,
}

/// A scenario's path: any built-in or a formula, with its placement.
#[derive(Clone, Debug)]
pub enum SimPath {
    /// A built-in shape.
    Builtin(Placed<Shape<f64>, f64>),
    /// A formula `φ(x, y)` (exact derivatives, see `gvf-expr`).
    Formula(Placed<ExprPath, f64>),
}

impl SimPath {
    /// Builds the path of `[path]` (its numbers checked by the scenario: finite, not too large).
    pub fn from_spec(p: &PathSpec) -> Result<Self, ScenarioError> {
        check_path_keys(p)?;
        let kind = p.kind.name();
        let need = |k: &str| {
            ScenarioError::new(
                format!("path.{k}"),
                format!("required for kind = \"{kind}\""),
            )
        };
        let core = |e| ScenarioError::core("path", e);
        let shape = match p.kind {
            PathKind::Line => Shape::Line(
                Line::new(p.point.unwrap_or([0.0, 0.0]).into(), p.angle.unwrap_or(0.0))
                    .map_err(core)?,
            ),
            PathKind::Circle => {
                Shape::Circle(Circle::new(p.radius.ok_or_else(|| need("radius"))?).map_err(core)?)
            }
            PathKind::Ellipse => {
                let [a, b] = p.semi_axes.ok_or_else(|| need("semi_axes"))?;
                positive("path.semi_axes", a)?;
                positive("path.semi_axes", b)?;
                Shape::Ellipse(Ellipse::new(a, b).map_err(core)?)
            }
            PathKind::Sinusoid => {
                let k = match (p.wavelength, p.wavenumber) {
                    (Some(l), None) => std::f64::consts::TAU / positive("path.wavelength", l)?,
                    (None, Some(k)) => k,
                    (Some(_), Some(_)) => {
                        return Err(ScenarioError::new(
                            "path.wavenumber",
                            "give wavelength or wavenumber, not both",
                        ));
                    }
                    (None, None) => {
                        return Err(ScenarioError::new(
                            "path.wavelength",
                            "required for kind = \"sinusoid\" (or wavenumber)",
                        ));
                    }
                };
                let a = p.amplitude.ok_or_else(|| need("amplitude"))?;
                Shape::Sinusoid(Sinusoid::new(a, k, p.phase.unwrap_or(0.0)).map_err(core)?)
            }
            PathKind::Expr => {
                let phi = p.phi.as_deref().ok_or_else(|| need("phi"))?;
                let params = p.params.clone().unwrap_or_default();
                let expr = ExprPath::with_parameters(phi, params).map_err(|e| match e {
                    gvf_expr::ExprError::InvalidParameter { name, reason } => {
                        ScenarioError::new(format!("path.params.{name}"), reason)
                    }
                    other => ScenarioError::new("path.phi", other.to_string()),
                })?;
                return Ok(Self::Formula(place(p, expr)?));
            }
            PathKind::Parametric => {
                return Err(ScenarioError::new(
                    "path.kind",
                    "a parametric curve is not a level set (see gvf_sim::parametric)",
                ));
            }
        };
        Ok(Self::Builtin(place(p, shape)?))
    }
}

/// Checks that `φ`, `∇φ`, `∇²φ` of `path` are finite at target-frame point `p`; the message
/// says where not.
pub fn check_finite_at(path: &impl LevelSet<f64>, p: &Vec2<f64>) -> Result<(), String> {
    let e = path.eval(p);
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

impl SimPath {
    /// The path as a baseline flies it, in target-frame coordinates, travelled in direction
    /// `s` as gvf's field travels it (`s E ∇φ`: a circle counter-clockwise for `s = 1`); `None`
    /// for a kind other than a line or a circle.
    pub fn track(&self, s: i8) -> Option<Track<f64>> {
        let Self::Builtin(placed) = self else {
            return None;
        };
        let rot = gvf_core::math::Rot2::new(placed.rotation);
        let s = f64::from(s);
        match &placed.shape {
            Shape::Line(l) => Some(Track::Line {
                point: placed.offset + rot.apply(&l.point()),
                tangent: gvf_core::math::perp(&rot.apply(&l.normal())) * s,
            }),
            Shape::Circle(c) => Some(Track::Orbit {
                center: placed.offset,
                radius: c.radius(),
                direction: s,
            }),
            _ => None,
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

/// Checks that `[path]` has only the keys of its kind.
pub(crate) fn check_path_keys(p: &PathSpec) -> Result<(), ScenarioError> {
    use PathKind::{Circle, Ellipse, Expr, Line, Parametric, Sinusoid};
    // The kinds each key belongs to, and whether it is given.
    let keys: [(&[PathKind], &str, bool); 24] = [
        (&[Circle], "radius", p.radius.is_some()),
        (&[Ellipse, Parametric], "semi_axes", p.semi_axes.is_some()),
        (&[Sinusoid], "amplitude", p.amplitude.is_some()),
        (&[Sinusoid], "wavelength", p.wavelength.is_some()),
        (&[Sinusoid], "wavenumber", p.wavenumber.is_some()),
        (&[Sinusoid], "phase", p.phase.is_some()),
        (&[Line], "point", p.point.is_some()),
        (&[Line], "angle", p.angle.is_some()),
        (&[Expr], "phi", p.phi.is_some()),
        (&[Expr, Parametric], "params", p.params.is_some()),
        (&[Parametric], "curve", p.curve.is_some()),
        (&[Parametric], "radii", p.radii.is_some()),
        (&[Parametric], "frequencies", p.frequencies.is_some()),
        (&[Parametric], "amplitudes", p.amplitudes.is_some()),
        (&[Parametric], "phases", p.phases.is_some()),
        (&[Parametric], "waypoints", p.waypoints.is_some()),
        (&[Parametric], "x", p.x.is_some()),
        (&[Parametric], "y", p.y.is_some()),
        (&[Parametric], "w_range", p.w_range.is_some()),
        (&[Parametric], "k", p.k.is_some()),
        (&[Parametric], "delta", p.delta.is_some()),
        (&[Parametric], "beta", p.beta.is_some()),
        (&[Parametric], "l", p.l.is_some()),
        (&[Parametric], "law", p.law.is_some()),
    ];
    let own: Vec<&str> = (keys.iter().filter(|k| k.0.contains(&p.kind)))
        .map(|k| k.1)
        .collect();
    keys.iter().try_for_each(|&(kinds, k, given)| {
        ensure(
            !given || kinds.contains(&p.kind),
            format!("path.{k}"),
            format!(
                "not a key of kind = \"{}\" (its keys: {})",
                p.kind.name(),
                own.join(", ")
            ),
        )
    })
}

/// Places a shape with `[path] offset, rotation`.
pub(crate) fn place<L>(p: &PathSpec, shape: L) -> Result<Placed<L, f64>, ScenarioError> {
    ensure(
        p.direction == 1 || p.direction == -1,
        "path.direction",
        "must be 1 or -1",
    )?;
    Placed::new(shape, p.offset.into(), p.rotation).map_err(|e| ScenarioError::core("path", e))
}
