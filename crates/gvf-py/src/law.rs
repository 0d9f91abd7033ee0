//! The Rust law behind a `gvf.Guidance`, monomorphised per path kind.

use gvf_core::{
    Blend, Circle, Ellipse, Gains, Guidance, GvfError, LevelSet, Line, Obstacle, Shape, Sinusoid,
    TargetMotion, Vec2,
};
use gvf_expr::ExprPath;
use gvf_sim::{Scenario, SimPath};

/// A law owned by a `gvf.Guidance`.
type Own<L> = Guidance<f64, L, Vec<Obstacle<f64>>>;

/// A law built from Python objects, or vehicle `i` of a scenario.
pub(crate) enum Law {
    Line(Box<Own<Line<f64>>>),
    Circle(Box<Own<Circle<f64>>>),
    Ellipse(Box<Own<Ellipse<f64>>>),
    Sinusoid(Box<Own<Sinusoid<f64>>>),
    Expr(Box<Own<ExprPath>>),
    Placed(Box<Own<SimPath>>),
}

/// Everything but the path of a law.
pub(crate) struct LawParts {
    pub(crate) target: TargetMotion<f64>,
    pub(crate) obstacles: Vec<Obstacle<f64>>,
    pub(crate) gains: Gains<f64>,
    pub(crate) blend: Blend<f64>,
    pub(crate) speed: f64,
    pub(crate) wind: Vec2<f64>,
    pub(crate) direction: i8,
    pub(crate) max_turn_rate: Option<f64>,
}

impl LawParts {
    pub(crate) fn build<L: LevelSet<f64>>(self, path: L) -> Result<Box<Own<L>>, GvfError> {
        let mut g = Guidance::new(
            path,
            self.target,
            self.obstacles,
            self.gains,
            self.blend,
            self.speed,
            self.wind,
        )?
        .with_direction(self.direction)?;
        if let Some(r) = self.max_turn_rate {
            g = g.with_max_turn_rate(r)?;
        }
        Ok(Box::new(g))
    }
}

impl Law {
    /// The law for `path`, monomorphised for an unplaced built-in shape or formula (the
    /// batch loop then inlines the shape: about 20% faster than through `Placed<Shape>`).
    pub(crate) fn new(path: &SimPath, parts: LawParts) -> Result<Self, GvfError> {
        let unplaced =
            |offset: &Vec2<f64>, rotation: f64| *offset == Vec2::zeros() && rotation == 0.0;
        Ok(match path {
            SimPath::Builtin(p) if unplaced(&p.offset, p.rotation) => match p.shape {
                Shape::Line(l) => Self::Line(parts.build(l)?),
                Shape::Circle(c) => Self::Circle(parts.build(c)?),
                Shape::Ellipse(e) => Self::Ellipse(parts.build(e)?),
                Shape::Sinusoid(s) => Self::Sinusoid(parts.build(s)?),
            },
            SimPath::Formula(p) if unplaced(&p.offset, p.rotation) => {
                Self::Expr(parts.build(p.shape.clone())?)
            }
            other => Self::Placed(parts.build(other.clone())?),
        })
    }

    /// Vehicle `i`'s law of a scenario, as `Scenario::guidance` builds it.
    pub(crate) fn from_scenario(s: &Scenario, i: usize) -> Result<Self, GvfError> {
        let g = s.guidance(i);
        let parts = LawParts {
            target: *g.target(),
            obstacles: g.obstacles().to_vec(),
            gains: *g.gains(),
            blend: *g.blend(),
            speed: g.speed(),
            wind: g.wind(),
            direction: if g.direction() < 0.0 { -1 } else { 1 },
            max_turn_rate: g.max_turn_rate(),
        };
        Self::new(g.path(), parts)
    }
}

/// Runs `$body` with `$g` bound to the law's `Guidance` (whatever its type parameters).
macro_rules! with_law {
    ($law:expr, |$g:ident| $body:expr) => {
        $crate::law::with_law!(@ $law, $g, $body, Line Circle Ellipse Sinusoid Expr Placed)
    };
    (@ $law:expr, $g:ident, $body:expr, $($kind:ident)*) => {
        match $law {
            $(Law::$kind(own) => {
                let $g = &**own;
                $body
            })*
        }
    };
}

pub(crate) use with_law;
