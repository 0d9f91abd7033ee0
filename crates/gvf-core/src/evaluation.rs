//! What one evaluation of the composite law computed: the rates, the path terms, every
//! obstacle's part and the flags.

use crate::hybrid::Mode;
use crate::math::{Real, Vec2, angle_between};
use crate::obstacle::Region;

/// Flags raised by one evaluation.
// Independent flags: any combination can be raised by one evaluation.
#[allow(clippy::struct_excessive_bools)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Flags {
    /// A degenerate point (`‖∇φ‖`, `‖m_pd‖`, `‖m_pr‖`, `‖m_od‖` or `‖m_or‖` below `ε`): the
    /// affected law held the course (rate 0) (guidance-math.md, "Degenerate points").
    pub singular: bool,
    /// The path law's denominator `u m_pr · Rᵀ m` fell below `ε u²`: its rate is the bounded
    /// turn toward the heading that restores it ([`path_law`](crate::law::path_law)).
    pub infeasible: bool,
    /// `|r_d| > r_max`: the commanded rate is the limit.
    pub saturated: bool,
    /// A `hybrid` obstacle's barrier filter changed the commanded rate
    /// ([`hybrid::barrier_bound`](crate::hybrid::barrier_bound)).
    pub filtered: bool,
    /// The law was evaluated beyond the magnitudes its scalar type honours (guidance-math.md,
    /// "Magnitude limits"): the position in the target frame beyond
    /// [`Real::MAX_LENGTH`], an obstacle's `φ_o` that overflowed (a moving obstacle gone beyond
    /// range), or an intermediate that overflowed. A
    /// rate whose intermediates overflowed is 0 (the course held, as at a degenerate point); the
    /// rates (`rate`, `rate_unlimited`, `r_pd`) are never NaN.
    pub out_of_range: bool,
    /// A `hybrid` obstacle switched mode (or sign) at the step boundary before this evaluation
    /// (set by [`Unicycle::step`](crate::Unicycle::step) from
    /// [`Guidance::update_latches`](crate::Guidance::update_latches)).
    pub switched: bool,
}

/// One obstacle's part of an evaluation.
#[derive(Clone, Copy, Debug, PartialEq)]
// The layout of the C ABI's `GvfObstacleEval` (gvf-ffi), so that the law writes the caller's
// array in place.
#[repr(C)]
pub struct ObstacleEval<T> {
    /// `φ_o = ‖η − c_i‖² − R1²` (7), m².
    pub phi_o: T,
    /// `S_p,i` (28): 1 when safe, 0 inside the repulsive circle.
    pub s_p: T,
    /// `r_od,i` (24), rad/s; 0 when the obstacle is not active (safe).
    pub r_od: T,
    /// The circulation sign `s_i` used (`±1`).
    pub sign: T,
    /// The field `m_od,i` (21) in `I`; zero when safe.
    pub m_od: Vec2<T>,
    /// The region `φ_o` falls in.
    pub region: Region,
    /// The avoidance mode ([`Mode::Circulate`] only for a circulating `hybrid` obstacle).
    pub mode: Mode,
}

impl<T: Real> Default for ObstacleEval<T> {
    fn default() -> Self {
        Self {
            phi_o: T::zero(),
            region: Region::Safe,
            s_p: T::one(),
            r_od: T::zero(),
            sign: T::one(),
            m_od: Vec2::zeros(),
            mode: Mode::Blend,
        }
    }
}

/// Everything one evaluation of the composite law computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation<T> {
    /// The commanded turn rate `r`, rad/s: `r_d` after the optional turn-rate limit.
    pub rate: T,
    /// `r_d`, the composite rate before the limit, rad/s.
    pub rate_unlimited: T,
    /// `r_pd` (19), rad/s.
    pub r_pd: T,
    /// The dominant obstacle's `r_od` (24), rad/s; 0 when none is active.
    pub r_od: T,
    /// The active obstacle with the largest `S_o,i`, if any.
    pub dominant: Option<usize>,
    /// The path weight `W_p = Π_i S_p,i` (`S_p` of (28) with one obstacle).
    pub w_p: T,
    /// `φ(p)`, the path's level-set value at the vehicle.
    pub phi: T,
    /// `‖∇φ(p)‖`, the gradient's norm at the vehicle.
    pub grad_norm: T,
    /// The path field `R(ψ_T) m_pd` (14) in `I`.
    pub m_pd: Vec2<T>,
    /// The relative velocity `R(ψ_T) m_pr` (13) in `I`, m/s.
    pub m_pr: Vec2<T>,
    /// Degenerate / infeasible / saturated.
    pub flags: Flags,
}

impl<T: Real> Evaluation<T> {
    /// `θ_pr − ψ_pd`: the signed angle from the desired path field to the relative velocity,
    /// rad, in `(−π, π]`. The path law drives it to 0 like `exp(−k_p2 t)`.
    pub fn heading_error(&self) -> T {
        angle_between(&self.m_pd, &self.m_pr)
    }

    /// The first-order distance to the path, `|φ| / ‖∇φ‖` (in the units of `p`); infinite where
    /// `∇φ = 0`.
    pub fn distance(&self) -> T {
        if self.grad_norm > T::zero() {
            self.phi.abs() / self.grad_norm
        } else {
            T::one() / T::zero()
        }
    }
}
