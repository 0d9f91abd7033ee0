//! Coordination on a closed path: vehicles on one circle (or ellipse) keep prescribed phase
//! differences by each changing the size of its own copy of the path, through a consensus on
//! its phase errors with its neighbours. The distributed circular formation of Paparazzi's
//! `dcf` module (H. Garcia de Marina), saturated; derivation, convergence condition and where
//! it fails in `docs/cooperative.md` of the repository.
//!
//! Vehicle `i` at `p_i` (the shape's own coordinates, its centre at the origin) has the phase
//! `σ_i = s atan2(p_y, p_x)` (rad; `s` the direction of travel, so `σ` grows along it). It wants
//! neighbour `j` to lead it by `Δ_ij` (`σ_j − σ_i = Δ_ij`). Its phase error on `j` and its
//! correction of the path's size are
//!
//! ```text
//! e_ij = wrap(σ_i − σ_j + Δ_ij)          ∈ [−π, π)
//! u_i  = sat_U(k Σ_j e_ij)               m, |u_i| ≤ U
//! ```
//!
//! and it flies the path scaled about its centre so that its mean radius `r̄` becomes `r̄ + u_i`
//! ([`Resized`]): a vehicle ahead of its place (`e > 0`) flies a larger orbit, which takes
//! longer at the same airspeed, until its neighbours catch up.

use crate::error::{finite, positive};
use crate::math::{Real, Vec2, wrap_angle};
use crate::{GvfError, LevelSet, LevelSetEval};

/// The consensus law's constants.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Coordination<T> {
    gain: T,
    max_correction: T,
}

impl<T: Real> Coordination<T> {
    /// The law of gain `k` (m/rad, `> 0`) saturated at `|u| ≤ U` (`max_correction`, m, `> 0`).
    pub fn new(gain: T, max_correction: T) -> Result<Self, GvfError> {
        Ok(Self {
            gain: positive(gain, "gain")?,
            max_correction: positive(max_correction, "max_correction")?,
        })
    }
    /// `k`, m/rad.
    pub fn gain(&self) -> T {
        self.gain
    }
    /// `U`, m.
    pub fn max_correction(&self) -> T {
        self.max_correction
    }

    /// `u_i = sat_U(k Σ_j e_ij)` (m) for a vehicle of phase `own` (rad) and its neighbours,
    /// each `(σ_j, Δ_ij)`: the neighbour's phase and how far it should lead this vehicle (rad).
    /// Zero without neighbours; a non-finite phase yields a non-finite sum, held at zero.
    pub fn correction(&self, own: T, neighbours: impl IntoIterator<Item = (T, T)>) -> T {
        let sum = neighbours
            .into_iter()
            .fold(T::zero(), |acc, (sigma, lead)| {
                acc + phase_error(own, sigma, lead)
            });
        let u = self.gain * sum;
        if !u.is_finite() {
            return T::zero();
        }
        u.max(-self.max_correction).min(self.max_correction)
    }
}

/// `e_ij = wrap(σ_i − σ_j + Δ_ij)` (rad, in `[−π, π)`): positive when vehicle `i` (phase `own`)
/// is ahead of its place behind neighbour `j` (phase `neighbour`), which should lead it by
/// `lead`.
#[inline]
pub fn phase_error<T: Real>(own: T, neighbour: T, lead: T) -> T {
    wrap_angle(own - neighbour + lead)
}

/// `σ = s atan2(p_y, p_x)` (rad, in `(−π, π]` times `s`): the phase of the point `p` (m, in the
/// shape's own coordinates) along the direction of travel `s` (`±1`).
#[inline]
pub fn phase<T: Real>(p: &Vec2<T>, direction: T) -> T {
    direction * p.y.atan2(p.x)
}

/// A circle or an ellipse (any level set `φ = q(p) − a b` with `q` homogeneous of degree two,
/// mean radius `r̄ = √(a b)`) scaled about its centre so that its mean radius is `r̄ + u`:
/// `φ'(p) = φ(p) − ((r̄ + u)² − r̄²)`, the same gradient and Hessian. For a circle of radius
/// `r` this is the circle of radius `r + u`; for the ellipse of semi-axes `(a, b)`, the one of
/// semi-axes `(a, b) (r̄ + u) / r̄`. `u = 0` is the path itself, bit for bit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Resized<L, T> {
    path: L,
    shift: T,
}

impl<L, T: Real> Resized<L, T> {
    /// `path` of mean radius `mean_radius` (m, `> 0`) resized by `correction` (m,
    /// `|u| < r̄`).
    pub fn new(path: L, mean_radius: T, correction: T) -> Result<Self, GvfError> {
        let r = positive(mean_radius, "mean_radius")?;
        let u = finite(correction, "correction")?;
        if u.abs() >= r {
            return Err(GvfError::CorrectionOrder);
        }
        // (r̄ + u)² − r̄², without the cancellation of the difference of squares.
        let two = T::one() + T::one();
        Ok(Self {
            path,
            shift: u * (two * r + u),
        })
    }
    /// The path itself (`u = 0`).
    pub fn unchanged(path: L) -> Self {
        Self {
            path,
            shift: T::zero(),
        }
    }
    /// The path before resizing.
    pub fn path(&self) -> &L {
        &self.path
    }
    /// `(r̄ + u)² − r̄²`, m².
    pub fn shift(&self) -> T {
        self.shift
    }
}

impl<T: Real, L: LevelSet<T>> LevelSet<T> for Resized<L, T> {
    #[inline]
    fn eval(&self, p: &Vec2<T>) -> LevelSetEval<T> {
        let e = self.path.eval(p);
        LevelSetEval {
            value: e.value - self.shift,
            ..e
        }
    }
}
