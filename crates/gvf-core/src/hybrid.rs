//! The hybrid avoidance mode ([`Circulation::Hybrid`]): the paper's
//! blend plus a discrete *circulate* mode with hysteresis, and a turning-circle barrier filter on
//! the commanded rate. The math, its assumptions and the argument for each guarantee are in
//! `docs/hybrid-avoidance.md`; this module holds the caller-owned discrete state, the closed
//! forms the law uses and, with the feature `hybrid`, the state machine and the barrier filter
//! of [`Guidance`].
//!
//! Per obstacle, updated at step boundaries only
//! ([`Guidance::update_latches`]):
//!
//! ```text
//! Free ──(φ_o < 0)──▶ Blend(s) ──(|winding| ≥ 3π/2  or  ‖q‖ ≤ (R1+R2)/2)──▶ Circulate(s)
//!   ▲                   │ (φ_o ≥ 0)                                              │
//!   └───────────────────┘◀──(swept ≥ π/4, φ_o ≥ 0, path flow leaves outward)─────┘
//! ```
//!
//! In every held state the barrier filter keeps the turning circle of the turn away from the
//! obstacle (direction `σ = −s`) outside the repulsive circle.

use crate::math::{Real, Vec2, cross, lit, perp};
#[cfg(feature = "hybrid")]
use crate::{
    evaluation::Flags,
    frame::FrameState,
    guidance::Guidance,
    level_set::LevelSet,
    math::heading_vector,
    obstacle::{Circulation, Obstacle, ObstacleState},
    vehicle::VehicleState,
};

/// The avoidance mode an obstacle is in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
// A byte with the values 0 and 1, so that the C ABI (gvf-ffi) can hand the law its caller's
// per-obstacle states and output arrays in place (see `ObstacleState`, `ObstacleEval`).
#[repr(u8)]
pub enum Mode {
    /// The paper's blend (27)–(29) (every circulation but `hybrid`, and `hybrid` outside its
    /// circulate mode).
    #[default]
    Blend,
    /// `hybrid` only: the pure avoidance field (21) on the circulation circle of radius
    /// [`circulation_radius`] just outside the reactive circle, path weight 0.
    Circulate,
}

impl Mode {
    /// The mode as text (`"blend"`, `"circulate"`).
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Blend => "blend",
            Self::Circulate => "circulate",
        }
    }
}

/// The discrete state of one `hybrid` obstacle during an encounter (from entering its reactive
/// area until leaving it, or leaving the circulation circle), held by the caller inside
/// [`ObstacleState::Hybrid`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
// Four bytes in this order: the C ABI's `GvfObstacleState` after its `latch` byte.
#[repr(C)]
pub struct Hybrid {
    pub(crate) mode: Mode,
    /// `s = ±1`.
    pub(crate) sign: i8,
    /// Octant `0..8` of the bearing `atan2(q)` at the last step boundary.
    pub(crate) octant: u8,
    /// Net octants swept round the obstacle (signed, `+` counter-clockwise) in this mode.
    pub(crate) winding: i8,
}

impl Hybrid {
    /// The state from its parts as a caller outside Rust stored them (the C ABI); `None` when
    /// the sign is not `±1` or the octant not in `0..8`, values no encounter produces.
    pub fn from_parts(mode: Mode, sign: i8, octant: u8, winding: i8) -> Option<Self> {
        (matches!(sign, 1 | -1) && octant < 8).then_some(Self {
            mode,
            sign,
            octant,
            winding,
        })
    }
    /// Octant `0..8` of the bearing from the obstacle at the last step boundary.
    pub fn octant(&self) -> u8 {
        self.octant
    }
    /// The mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }
    /// The circulation sign `s = ±1` held for this encounter.
    pub fn sign(&self) -> i8 {
        self.sign
    }
    /// Net angle swept round the obstacle in the current mode, in octants (`π/4`, signed,
    /// `+` counter-clockwise; exact to one octant).
    pub fn winding(&self) -> i8 {
        self.winding
    }
}

/// Octants of net winding (`3π/2`) in [`Mode::Blend`] after which the vehicle circulates: a
/// vehicle that has gone three quarters of the way round is on a circling limit cycle.
pub const WINDING_TRIGGER: i8 = 6;
/// Octants (`π/4`) the vehicle must sweep in [`Mode::Circulate`] before it may leave: the dwell
/// that, with the radial hysteresis, bounds the time between switches from below.
pub const DWELL_OCTANTS: i8 = 1;
/// `q̂ · v̂` above which the path flow leaves the obstacle "outward" (`cos 75°`).
pub const EXIT_COS: f64 = 0.26;
/// Steps of `R1 / 2` along the path flow that the exit check follows (so `2 R1` ahead).
pub const LOOKAHEAD_STEPS: usize = 4;
/// The full turn rate the barrier assumes when the vehicle has no turn-rate limit, rad/s.
pub const DEFAULT_TURN_RATE: f64 = 2.0;

/// Radius of the circulation circle, `R_c = R1 + (R1 − R2)/10`, m: just outside the reactive
/// circle so that a vehicle on it is outside the reactive area (the exit condition `φ_o ≥ 0`
/// can hold), close enough that the detour stays short.
#[inline]
pub fn circulation_radius<T: Real>(r1: T, r2: T) -> T {
    r1 + (r1 - r2) * lit(0.1)
}

/// Gain of the circulate field, `k_c = 1 / (R_c² − R2²)`, 1/m²: `k_c |φ_c| = 1` at the repulsive
/// circle, so the field points 45° outward there whatever the scenario's `k_o1`.
#[inline]
pub fn circulation_gain<T: Real>(rc: T, r2: T) -> T {
    T::one() / (rc * rc - r2 * r2)
}

/// The squared radius below which a `Blend` encounter switches to `Circulate`:
/// `((R1 + R2) / 2)²`, the middle of the band.
#[inline]
pub fn depth_trigger<T: Real>(r1: T, r2: T) -> T {
    let m = (r1 + r2) * lit(0.5);
    m * m
}

/// The octant `0..8` of the bearing of `q` (counter-clockwise from `+x`; the origin is octant 0).
#[inline]
pub fn octant<T: Real>(q: &Vec2<T>) -> u8 {
    let zero = T::zero();
    // Rotate q by a multiple of −90° into the quadrant x > 0, y ≥ 0, then split it at 45°.
    let (quadrant, x, y) = if q.x > zero && q.y >= zero {
        (0, q.x, q.y)
    } else if q.x <= zero && q.y > zero {
        (1, q.y, -q.x)
    } else if q.x < zero && q.y <= zero {
        (2, -q.x, -q.y)
    } else if q.x >= zero && q.y < zero {
        (3, -q.y, q.x)
    } else {
        return 0;
    };
    2 * quadrant + u8::from(y >= x)
}

/// The signed octant step from `from` to `to`, in `−3..=4` (the shorter way round).
#[inline]
pub fn octant_step(from: u8, to: u8) -> i8 {
    // Both are in 0..8, so the difference fits.
    #[allow(clippy::cast_possible_wrap)]
    let d = ((i16::from(to) - i16::from(from)).rem_euclid(8)) as i8;
    if d > 4 { d - 8 } else { d }
}

/// The barrier `h_σ = ‖q + σ ρ E m‖ − ρ − R2` (m) of the turn in direction `σ = ±1`
/// (`+1` left): the clearance between the repulsive circle and the circle the vehicle would fly
/// turning at the full rate with turning radius `ρ = u / r_max` (m). `h_σ ≥ 0` implies
/// `‖q‖ ≥ R2`. Returns `(h_σ, ẑ_σ)` with `ẑ_σ` the unit vector from the obstacle to the turning
/// centre.
#[inline]
pub fn turning_clearance<T: Real>(
    q: &Vec2<T>,
    heading: &Vec2<T>,
    rho: T,
    sigma: T,
    r2: T,
) -> (T, Vec2<T>) {
    let z = q + perp(heading) * (sigma * rho);
    let nz = z.norm();
    let zh = if nz > T::zero() { z / nz } else { *heading };
    (nz - rho - r2, zh)
}

/// The barrier filter's lower bound on `σ r` (rad/s) that keeps `ḣ_σ ≥ −α h_σ`:
///
/// ```text
/// z_σ = q + σ ρ E m,   ż_σ = u (1 − σ r / r_max) m + d,   d = w − v_i
/// ḣ_σ = u (1 − σ r / r_max) (ẑ_σ · m) + ẑ_σ · d
/// ẑ_σ · m < 0:  σ r ≥ r_max [1 − (α h_σ + ẑ_σ · d) / (u |ẑ_σ · m|)]
/// ```
///
/// `None` when the heading does not close on the obstacle (`ẑ_σ · m ≥ 0`: no constraint).
/// `α = r_max` (1/s). With `d = 0` the full-rate turn `σ r = r_max` makes `ḣ_σ = 0`, so the
/// bound is always feasible and `{h_σ ≥ 0}` is forward invariant.
#[inline]
pub fn barrier_bound<T: Real>(
    h: T,
    zh: &Vec2<T>,
    heading: &Vec2<T>,
    drift: &Vec2<T>,
    speed: T,
    r_max: T,
) -> Option<T> {
    let closing = zh.dot(heading);
    if closing >= T::zero() {
        return None;
    }
    let alpha = r_max;
    Some(r_max * (T::one() - (alpha * h + zh.dot(drift)) / (speed * (-closing))))
}

/// The distance from the obstacle's centre beyond which the barrier filter cannot bind,
/// `R2 + 4ρ + ‖d‖ / r_max` (m), while `|r| ≤ r_max`: there `‖q‖ − 2ρ − R2 ≥ 2ρ + ‖d‖ / r_max`
/// bounds `h_σ` from below, so `α h_σ + ẑ_σ · d ≥ 2u` and [`barrier_bound`] is at most
/// `r_max (1 − 2 / |ẑ_σ · m|) ≤ −r_max ≤ σ r`. The filter skips such obstacles.
#[inline]
pub fn barrier_reach<T: Real>(r2: T, rho: T, drift: T, r_max: T) -> T {
    r2 + rho * lit(4.0) + drift / r_max
}

/// Whether the flow of the path field leaves the obstacle here: the velocity relative to the
/// obstacle `v` that following the path field would give points outward, `q̂ · v̂ ≥ EXIT_COS`.
#[inline]
pub fn leaves_outward<T: Real>(q: &Vec2<T>, v: &Vec2<T>) -> bool {
    let n = (q.norm_squared() * v.norm_squared()).sqrt();
    n > T::zero() && q.dot(v) >= lit::<T>(EXIT_COS) * n
}

/// The sense the vehicle moves round the obstacle, `sign(q × v)` (`+1` counter-clockwise, ties
/// `+1`), for its velocity `v` relative to the obstacle.
#[inline]
pub fn motion_sign<T: Real>(q: &Vec2<T>, v: &Vec2<T>) -> i8 {
    if cross(q, v) < T::zero() { -1 } else { 1 }
}

#[cfg(feature = "hybrid")]
impl<T: Real, L: LevelSet<T>, O: AsRef<[Obstacle<T>]>> Guidance<T, L, O> {
    /// The full turn rate of the barrier, `r_max` or [`DEFAULT_TURN_RATE`], rad/s.
    #[inline]
    fn barrier_rate(&self) -> T {
        self.max_turn_rate.unwrap_or_else(|| lit(DEFAULT_TURN_RATE))
    }

    /// The barrier filter of every `hybrid` obstacle holding a sign `s`: keeps the turning
    /// circle of the turn away, `σ = −s`, outside the repulsive circle by raising `σ r` to
    /// [`barrier_bound`] (capped at the full rate) when it is below it.
    pub(crate) fn barrier_filter(
        &self,
        t: T,
        eta: &Vec2<T>,
        m: &Vec2<T>,
        latches: &[ObstacleState],
        mut rate: T,
        flags: &mut Flags,
    ) -> T {
        let r_ref = self.barrier_rate();
        let rho = self.speed / r_ref;
        for (o, latch) in self.obstacles.as_ref().iter().zip(latches) {
            let (Circulation::Hybrid, Some(s)) = (o.circulation(), latch.sign()) else {
                continue;
            };
            let sigma: T = -lit::<T>(f64::from(s));
            if sigma * rate >= r_ref {
                // Already turning away at the full rate: the bound (at most r_ref) cannot bind.
                continue;
            }
            let q = eta - o.center_at(t);
            let drift = self.wind - o.velocity();
            if rate.abs() <= r_ref {
                // Far out the bound is at most −r_ref (`barrier_reach`): nothing to do.
                let q2 = q.norm_squared();
                let still = drift == Vec2::zeros();
                let d = if still { T::zero() } else { drift.norm() };
                let reach = barrier_reach(o.repulsive_radius(), rho, d, r_ref);
                if q2 >= reach * reach {
                    continue;
                }
            }
            let (h, zh) = turning_clearance(&q, m, rho, sigma, o.repulsive_radius());
            if let Some(bound) = barrier_bound(h, &zh, m, &drift, self.speed, r_ref) {
                let bound = bound.min(r_ref);
                if sigma * rate < bound {
                    rate = sigma * bound;
                    flags.filtered = true;
                }
            }
        }
        rate
    }

    /// The velocity relative to obstacle `o` that following the path field `f` would give,
    /// `u f̂ + v_T − v_i` (m/s; exact for a vehicle aligned with the field without wind).
    fn flow_of(&self, frame: &FrameState<T>, f: Vec2<T>, o: &Obstacle<T>) -> Vec2<T> {
        let n = f.norm();
        let dir = if n > self.eps { f / n } else { f };
        dir * self.speed + frame.velocity - o.velocity()
    }

    /// Whether a circulating vehicle at `q` from obstacle `o` may leave: the path flow points
    /// outward here and, followed for [`LOOKAHEAD_STEPS`] steps of `R1 / 2`, stays
    /// outside the circulation circle.
    fn exit_clear(&self, t: T, q: &Vec2<T>, o: &Obstacle<T>, field: Vec2<T>) -> bool {
        let frame = self.target.state_at(t);
        let c = o.center_at(t);
        let mut p = c + q;
        let mut v = self.flow_of(&frame, field, o);
        if !leaves_outward(q, &v) {
            return false;
        }
        let rot = frame.rotation();
        let (r1, r2) = (o.reactive_radius(), o.repulsive_radius());
        let rc = circulation_radius(r1, r2);
        let step = r1 * lit(0.5);
        for _ in 0..LOOKAHEAD_STEPS {
            let n = v.norm();
            if n <= self.eps {
                return false;
            }
            p += v * (step / n);
            if (p - c).norm_squared() < rc * rc {
                return false;
            }
            v = self.flow_of(&frame, self.field_in(&frame, &rot, &p), o);
        }
        true
    }

    /// `s` unless the turn away for `s` (`σ = −s`) is within `ρ/4` of the repulsive circle and
    /// the other one is clearer: then `−s`.
    fn safest_sign(&self, q: &Vec2<T>, m: &Vec2<T>, o: &Obstacle<T>, s: i8) -> i8 {
        let rho = self.speed / self.barrier_rate();
        let r2 = o.repulsive_radius();
        let h = |s: i8| turning_clearance(q, m, rho, -lit::<T>(f64::from(s)), r2).0;
        let (keep, flip) = (h(s), h(-s));
        if keep < rho * lit(0.25) && flip > keep {
            -s
        } else {
            s
        }
    }

    /// One `hybrid` obstacle's transition at a step boundary (this module); `true` when
    /// its mode or sign switched.
    pub(crate) fn update_hybrid(
        &self,
        t: T,
        state: &VehicleState<T>,
        o: &Obstacle<T>,
        latch: &mut ObstacleState,
        m_pd: &mut Option<Vec2<T>>,
    ) -> bool {
        let q = state.position - o.center_at(t);
        let (r1, r2) = (o.reactive_radius(), o.repulsive_radius());
        let phi_o = q.norm_squared() - r1 * r1;
        if *latch == ObstacleState::Free && phi_o >= T::zero() {
            return false;
        }
        let m = || heading_vector(state.heading);
        let oct = octant(&q);
        let here = || self.path_field(t, &state.position);
        let ObstacleState::Hybrid(hs) = *latch else {
            *latch = if phi_o < T::zero() {
                let field = *m_pd.get_or_insert_with(here);
                let s = if Self::auto_sign(&q, &field) > T::zero() {
                    1
                } else {
                    -1
                };
                ObstacleState::Hybrid(Hybrid {
                    mode: Mode::Blend,
                    sign: self.safest_sign(&q, &m(), o, s),
                    octant: oct,
                    winding: 0,
                })
            } else {
                ObstacleState::Free
            };
            return false;
        };
        let winding = hs.winding.saturating_add(octant_step(hs.octant, oct));
        match hs.mode {
            Mode::Blend => {
                if phi_o >= T::zero() {
                    *latch = ObstacleState::Free;
                    return false;
                }
                let wound = winding.abs() >= WINDING_TRIGGER;
                if wound || q.norm_squared() <= depth_trigger(r1, r2) {
                    let s = if wound {
                        winding.signum()
                    } else {
                        motion_sign(&q, &(m() * self.speed + self.wind - o.velocity()))
                    };
                    *latch = ObstacleState::Hybrid(Hybrid {
                        mode: Mode::Circulate,
                        sign: self.safest_sign(&q, &m(), o, s),
                        octant: oct,
                        winding: 0,
                    });
                    return true;
                }
            }
            Mode::Circulate => {
                if hs.sign * winding >= DWELL_OCTANTS
                    && phi_o >= T::zero()
                    && self.exit_clear(t, &q, o, *m_pd.get_or_insert_with(here))
                {
                    *latch = ObstacleState::Free;
                    return true;
                }
            }
        }
        *latch = ObstacleState::Hybrid(Hybrid {
            octant: oct,
            winding,
            ..hs
        });
        false
    }
}

/// Without the feature `hybrid` no obstacle flies the mode (`Guidance::new` refuses one), so the
/// law never calls these: the filter passes the rate, the state machine never switches.
#[cfg(not(feature = "hybrid"))]
impl<T: Real, L: crate::LevelSet<T>, O: AsRef<[crate::Obstacle<T>]>> crate::Guidance<T, L, O> {
    #[allow(clippy::unused_self)]
    pub(crate) fn barrier_filter(
        &self,
        _: T,
        _: &Vec2<T>,
        _: &Vec2<T>,
        _: &[crate::ObstacleState],
        rate: T,
        _: &mut crate::Flags,
    ) -> T {
        rate
    }

    #[allow(clippy::unused_self)]
    pub(crate) fn update_hybrid(
        &self,
        _: T,
        _: &crate::VehicleState<T>,
        _: &crate::Obstacle<T>,
        _: &mut crate::ObstacleState,
        _: &mut Option<Vec2<T>>,
    ) -> bool {
        false
    }
}
