//! The four gains of the law: convergence and heading-error decay of the path law (14), (19)
//! and of the avoidance law (21), (24).

use crate::GvfError;
use crate::error::{non_negative, positive};
use crate::math::{Real, lit};

/// The four gains of the law.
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
pub struct Gains<T> {
    /// `k_p1`: convergence of the path field (14), units 1/\[φ\] so that `k_p1 φ` is a pure
    /// number (case 1: 1, case 2: 0.1).
    pub k_p1: T,
    /// `k_p2`: heading-error decay rate of the path law (19), 1/s.
    pub k_p2: T,
    /// `k_o1`: convergence of the avoidance field (21) to the reactive circle, 1/m².
    pub k_o1: T,
    /// `k_o2`: heading-error decay rate of the avoidance law (24), 1/s.
    pub k_o2: T,
}

impl<T: Real> Default for Gains<T> {
    /// The paper's case 2: `k_p1 = 0.1`, `k_p2 = 1`, `k_o1 = 0.1`, `k_o2 = 1`.
    fn default() -> Self {
        Self {
            k_p1: lit(0.1),
            k_p2: T::one(),
            k_o1: lit(0.1),
            k_o2: T::one(),
        }
    }
}

impl<T: Real> Gains<T> {
    /// Validated gains: all finite and `≥ 0`, `k_p2 > 0` and `k_o2 > 0`.
    pub fn new(k_p1: T, k_p2: T, k_o1: T, k_o2: T) -> Result<Self, GvfError> {
        Ok(Self {
            k_p1: non_negative(k_p1, "k_p1")?,
            k_p2: positive(k_p2, "k_p2")?,
            k_o1: non_negative(k_o1, "k_o1")?,
            k_o2: positive(k_o2, "k_o2")?,
        })
    }
}
