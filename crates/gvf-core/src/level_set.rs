//! The level-set capability: a C² function `φ(p)` whose zero set is the path.

use crate::math::{Mat2, Real, Rot2, Vec2};

/// `φ`, `∇φ` and `∇²φ` at one point, evaluated together (they share work).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LevelSetEval<T> {
    /// `e = φ(p)`.
    pub value: T,
    /// `n = ∇φ(p)`.
    pub gradient: Vec2<T>,
    /// `H = ∇²φ(p)` (symmetric).
    pub hessian: Mat2<T>,
}

/// A C² scalar field `φ(p)` on the plane whose zero level set `φ = 0` is the desired path
/// (guidance-math.md, "Moving path", the paper's (4)). Coordinates are those of the target
/// frame `T`, in m.
pub trait LevelSet<T: Real> {
    /// `φ(p)`.
    fn value(&self, p: &Vec2<T>) -> T {
        self.eval(p).value
    }
    /// `∇φ(p)`.
    fn gradient(&self, p: &Vec2<T>) -> Vec2<T> {
        self.eval(p).gradient
    }
    /// `∇²φ(p)`.
    fn hessian(&self, p: &Vec2<T>) -> Mat2<T> {
        self.eval(p).hessian
    }
    /// `(φ, ∇φ, ∇²φ)` at `p`: the one call the guidance law makes.
    fn eval(&self, p: &Vec2<T>) -> LevelSetEval<T>;
}

impl<T: Real, L: LevelSet<T> + ?Sized> LevelSet<T> for &L {
    #[inline]
    fn eval(&self, p: &Vec2<T>) -> LevelSetEval<T> {
        (**self).eval(p)
    }
}

/// Any level set placed in the target frame by an offset and a rotation:
/// `φ'(p) = φ(R(θ)ᵀ (p − o))`, so `∇φ' = R ∇φ` and `∇²φ' = R ∇²φ Rᵀ`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "L: serde::Serialize, T: crate::Real + serde::Serialize",
        deserialize = "L: serde::Deserialize<'de>, T: crate::Real + serde::Deserialize<'de>"
    ))
)]
pub struct Placed<L, T> {
    /// The shape in its own coordinates.
    pub shape: L,
    /// Offset `o` of the shape's origin in the target frame, m.
    pub offset: Vec2<T>,
    /// Rotation `θ` of the shape's axes relative to the target frame, rad.
    pub rotation: T,
}

impl<L, T: Real> Placed<L, T> {
    /// Places `shape` with its origin at `offset` and its axes rotated by `rotation` (rad).
    pub fn new(shape: L, offset: Vec2<T>, rotation: T) -> Result<Self, crate::GvfError> {
        crate::error::length_vec(offset, "offset")?;
        crate::error::finite(rotation, "rotation")?;
        Ok(Self {
            shape,
            offset,
            rotation,
        })
    }
}

impl<T: Real, L: LevelSet<T>> LevelSet<T> for Placed<L, T> {
    #[inline]
    fn eval(&self, p: &Vec2<T>) -> LevelSetEval<T> {
        let r = Rot2::new(self.rotation);
        let q = r.apply_inv(&(p - self.offset));
        let e = self.shape.eval(&q);
        if self.rotation == T::zero() {
            return e;
        }
        LevelSetEval {
            value: e.value,
            gradient: r.apply(&e.gradient),
            hessian: r.conjugate(&e.hessian),
        }
    }
}
