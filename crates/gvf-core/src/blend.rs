//! Smooth bump functions that blend the path law and the avoidance law, (27)–(29) as corrected
//! in guidance-math.md, "Blending".

use crate::GvfError;
use crate::error::positive;
use crate::math::{Real, lit};

/// The bump constants `l_p` and `l_o` (dimension of `φ_o`, m²). Larger `l_p` gives avoidance
/// priority over a wider band.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
// As a scenario's table: every key optional (the default's), no other key.
#[cfg_attr(
    feature = "serde",
    serde(
        deny_unknown_fields,
        default,
        bound(deserialize = "T: Real + serde::Deserialize<'de>")
    )
)]
pub struct Blend<T> {
    /// `l_p`, m² (paper: 100).
    pub l_p: T,
    /// `l_o`, m² (paper: 1).
    pub l_o: T,
}

impl<T: Real> Default for Blend<T> {
    /// The paper's `l_p = 100`, `l_o = 1`.
    fn default() -> Self {
        Self {
            l_p: lit(100.0),
            l_o: T::one(),
        }
    }
}

impl<T: Real> Blend<T> {
    /// Validated constants: both finite and `> 0`.
    pub fn new(l_p: T, l_o: T) -> Result<Self, GvfError> {
        Ok(Self {
            l_p: positive(l_p, "l_p")?,
            l_o: positive(l_o, "l_o")?,
        })
    }

    /// The path weight `S_p = f_p / (f_p + f_o)` for one obstacle (28), given `φ_o` and the
    /// repulsive level `c = R2² − R1²`: `1` for `φ_o ≥ 0`, `0` for `φ_o ≤ c`.
    ///
    /// Computed as the logistic `1 / (1 + exp(l_p/(φ_o − c) − l_o/(−φ_o)))`, which equals the
    /// ratio of bumps but cannot become `0/0` when both bumps underflow (as they do in `f32`).
    #[inline]
    pub fn path_weight(&self, phi_o: T, c: T) -> T {
        if phi_o >= T::zero() {
            return T::one();
        }
        if phi_o <= c {
            return T::zero();
        }
        let z = self.l_p / (phi_o - c) - self.l_o / (-phi_o);
        if z > T::zero() {
            let e = (-z).exponential();
            e / (T::one() + e)
        } else {
            T::one() / (T::one() + z.exponential())
        }
    }

    /// `f_p = exp(−l_p / (φ_o − c))` for `φ_o > c`, else `0` (29): vanishes at the repulsive circle.
    #[inline]
    pub fn f_p(&self, phi_o: T, c: T) -> T {
        if phi_o > c {
            (-self.l_p / (phi_o - c)).exponential()
        } else {
            T::zero()
        }
    }

    /// `f_o = exp(−l_o / (−φ_o))` for `φ_o < 0`, else `0` (29): vanishes at the reactive circle.
    #[inline]
    pub fn f_o(&self, phi_o: T) -> T {
        if phi_o < T::zero() {
            (-self.l_o / (-phi_o)).exponential()
        } else {
            T::zero()
        }
    }
}
