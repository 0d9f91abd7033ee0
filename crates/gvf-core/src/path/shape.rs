#[cfg(feature = "circle")]
use super::Circle;
#[cfg(feature = "ellipse")]
use super::Ellipse;
#[cfg(feature = "line")]
use super::Line;
#[cfg(feature = "sinusoid")]
use super::Sinusoid;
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
// One variant per cargo feature (`line`, `circle`, `ellipse`, `sinusoid`): a kind left out is not
// linked.
// A `u32` tag at offset 0 (the layout of a primitive representation), so that code holding a
// law in raw storage can check the kind before reading it (the C ABI's storage check). Not on
// the empty enum of a build with no path kind, which has no representation.
#[cfg_attr(
    any(
        feature = "line",
        feature = "circle",
        feature = "ellipse",
        feature = "sinusoid"
    ),
    repr(u32)
)]
pub enum Shape<T> {
    /// A [`Line`].
    #[cfg(feature = "line")]
    Line(Line<T>),
    /// A [`Circle`].
    #[cfg(feature = "circle")]
    Circle(Circle<T>),
    /// An [`Ellipse`].
    #[cfg(feature = "ellipse")]
    Ellipse(Ellipse<T>),
    /// A [`Sinusoid`].
    #[cfg(feature = "sinusoid")]
    Sinusoid(Sinusoid<T>),
}

impl<T: Real> LevelSet<T> for Shape<T> {
    #[inline]
    fn eval(&self, p: &Vec2<T>) -> LevelSetEval<T> {
        match self {
            #[cfg(feature = "line")]
            Self::Line(l) => l.eval(p),
            #[cfg(feature = "circle")]
            Self::Circle(c) => c.eval(p),
            #[cfg(feature = "ellipse")]
            Self::Ellipse(e) => e.eval(p),
            #[cfg(feature = "sinusoid")]
            Self::Sinusoid(s) => s.eval(p),
        }
    }
}
