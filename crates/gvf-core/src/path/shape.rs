use super::{Circle, Ellipse, Line, Sinusoid};
use crate::math::{Real, Vec2};
use crate::{LevelSet, LevelSetEval};

/// One of the built-in paths, chosen at run time (a scenario file, a Python call).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::Real + serde::Serialize",
        deserialize = "T: crate::Real + serde::Deserialize<'de>"
    ))
)]
pub enum Shape<T> {
    /// A [`Line`].
    Line(Line<T>),
    /// A [`Circle`].
    Circle(Circle<T>),
    /// An [`Ellipse`].
    Ellipse(Ellipse<T>),
    /// A [`Sinusoid`].
    Sinusoid(Sinusoid<T>),
}

impl<T: Real> LevelSet<T> for Shape<T> {
    #[inline]
    fn eval(&self, p: &Vec2<T>) -> LevelSetEval<T> {
        match self {
            Self::Line(l) => l.eval(p),
            Self::Circle(c) => c.eval(p),
            Self::Ellipse(e) => e.eval(p),
            Self::Sinusoid(s) => s.eval(p),
        }
    }
}
