//! Circular obstacles, static or moving at constant velocity, and their avoidance field
//! (7)–(8), (20)–(25) of the paper as corrected in guidance-math.md, "Obstacles".

use crate::GvfError;
use crate::error::{finite_vec, length, length_vec, non_negative, positive};
use crate::hybrid::{Hybrid, Mode};
use crate::math::{Real, Vec2, angle_rate, lit, perp, sin_between};

/// Which way the avoidance field (21) circulates around an obstacle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "lowercase")
)]
pub enum Circulation {
    /// `s_i = +1`, counter-clockwise: the paper's only choice.
    #[default]
    Ccw,
    /// `s_i = −1`, clockwise.
    Cw,
    /// Chosen per encounter: on entering the reactive area, `s_i = sign((E n_o) · R(ψ_T) m_pd)`
    /// (ties → `+1`), held by a [`ObstacleState`] until the vehicle is back outside.
    Auto,
    /// The sign chosen per encounter as for `Auto` (or for safety), plus a discrete circulate
    /// mode with hysteresis that removes the circling deadlocks, and a turning-circle barrier
    /// filter on the commanded rate that keeps the vehicle out of the repulsive circle under a
    /// turn-rate limit ([`hybrid`](crate::hybrid), `docs/hybrid-avoidance.md`). Its discrete
    /// state is a [`ObstacleState::Hybrid`].
    Hybrid,
}

impl Circulation {
    /// Every circulation, in declaration order.
    pub const ALL: [Self; 4] = [Self::Ccw, Self::Cw, Self::Auto, Self::Hybrid];

    /// The circulation as written in a scenario (`"ccw"`, `"cw"`, `"auto"`, `"hybrid"`).
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Ccw => "ccw",
            Self::Cw => "cw",
            Self::Auto => "auto",
            Self::Hybrid => "hybrid",
        }
    }
}

/// The discrete state of an obstacle, owned by the caller (one per obstacle) so that the core
/// keeps no state: the sign latched for a [`Circulation::Auto`] obstacle, or the mode of a
/// [`Circulation::Hybrid`] one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
// A tag byte (0 to 3 in this order) followed by the `Hybrid` bytes: the layout of the C ABI's
// `GvfObstacleState` (gvf-ffi), so that it reads the caller's array in place.
#[repr(u8)]
pub enum ObstacleState {
    /// No sign held: outside the reactive area, or not yet decided.
    #[default]
    Free,
    /// `s_i = +1` held.
    Ccw,
    /// `s_i = −1` held.
    Cw,
    /// A [`Circulation::Hybrid`] encounter: mode, sign and winding.
    Hybrid(Hybrid),
}

impl ObstacleState {
    /// The held sign, if any.
    pub fn sign(self) -> Option<i8> {
        match self {
            Self::Free => None,
            Self::Ccw => Some(1),
            Self::Cw => Some(-1),
            Self::Hybrid(h) => Some(h.sign),
        }
    }

    /// The avoidance mode: [`Mode::Circulate`] for a circulating `hybrid` obstacle, else
    /// [`Mode::Blend`].
    pub fn mode(self) -> Mode {
        match self {
            Self::Hybrid(h) => h.mode,
            _ => Mode::Blend,
        }
    }
}

/// Where the vehicle is relative to one obstacle (guidance-math.md, "Obstacles").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
// The values 0, 1, 2 in a `u32`, as the C ABI's `GvfRegion` (see `ObstacleEval`).
#[repr(u32)]
pub enum Region {
    /// `φ_o ≥ 0`: outside the reactive circle; only the path law acts.
    #[default]
    Safe,
    /// `c < φ_o < 0`: between the two circles; the laws are blended.
    Reactive,
    /// `φ_o ≤ c`: inside the repulsive circle; only the avoidance law acts.
    Repulsive,
}

impl Region {
    /// Every region, from the outside in.
    pub const ALL: [Self; 3] = [Self::Safe, Self::Reactive, Self::Repulsive];

    /// The region's name in logs and reports: `"safe"`, `"reactive"` or `"repulsive"`.
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::Safe => "safe",
            Self::Reactive => "reactive",
            Self::Repulsive => "repulsive",
        }
    }
}

/// A circular obstacle with centre `c_i(t) = c_i(0) + v_i t`, reactive radius `R1` and repulsive
/// radius `R2` (`R1 > R2 > 0`, m).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::Real + serde::Serialize",
        deserialize = "T: crate::Real + serde::Deserialize<'de>"
    ))
)]
pub struct Obstacle<T> {
    center: Vec2<T>,
    velocity: Vec2<T>,
    reactive_radius: T,
    repulsive_radius: T,
    circulation: Circulation,
    gains: Option<(T, T)>,
}

/// Where an obstacle keeps its fields that are not plain numbers, as for
/// [`Guidance::PATH_OFFSET`](crate::Guidance::PATH_OFFSET).
impl<T> Obstacle<T> {
    /// Byte offset of the circulation, a one-byte enum, in the obstacle.
    pub const CIRCULATION_OFFSET: usize = core::mem::offset_of!(Self, circulation);
    /// Byte offset of the own gains, an `Option<(T, T)>`, in the obstacle.
    pub const GAINS_OFFSET: usize = core::mem::offset_of!(Self, gains);
}

impl<T: Real> Obstacle<T> {
    /// A static obstacle at `center` (m) with reactive radius `R1` and repulsive radius `R2`
    /// (m, `R1 > R2 > 0`), circulating counter-clockwise, using the guidance's `k_o1, k_o2`.
    pub fn new(center: Vec2<T>, reactive_radius: T, repulsive_radius: T) -> Result<Self, GvfError> {
        length_vec(center, "center")?;
        let r1 = length(
            positive(reactive_radius, "reactive_radius")?,
            "reactive_radius",
        )?;
        let r2 = positive(repulsive_radius, "repulsive_radius")?;
        if r2 >= r1 {
            return Err(GvfError::RadiiOrder);
        }
        Ok(Self {
            center,
            velocity: Vec2::zeros(),
            reactive_radius: r1,
            repulsive_radius: r2,
            circulation: Circulation::Ccw,
            gains: None,
        })
    }

    /// The same obstacle moving with constant velocity `v_i` (m/s).
    pub fn with_velocity(mut self, velocity: Vec2<T>) -> Result<Self, GvfError> {
        self.velocity = finite_vec(velocity, "velocity")?;
        Ok(self)
    }

    /// The same obstacle with circulation `circulation`.
    pub fn with_circulation(mut self, circulation: Circulation) -> Self {
        self.circulation = circulation;
        self
    }

    /// The same obstacle with its own gains `k_o1` (1/m², `≥ 0`) and `k_o2` (1/s, `> 0`, as in
    /// [`Gains`](crate::Gains)), overriding the guidance's.
    pub fn with_gains(mut self, k_o1: T, k_o2: T) -> Result<Self, GvfError> {
        self.gains = Some((non_negative(k_o1, "k_o1")?, positive(k_o2, "k_o2")?));
        Ok(self)
    }

    /// `c_i(0)`, m.
    pub fn center(&self) -> Vec2<T> {
        self.center
    }
    /// `c_i(t) = c_i(0) + v_i t`, m.
    #[inline]
    pub fn center_at(&self, t: T) -> Vec2<T> {
        self.center + self.velocity * t
    }
    /// `v_i`, m/s.
    pub fn velocity(&self) -> Vec2<T> {
        self.velocity
    }
    /// `R1`, m.
    pub fn reactive_radius(&self) -> T {
        self.reactive_radius
    }
    /// `R2`, m.
    pub fn repulsive_radius(&self) -> T {
        self.repulsive_radius
    }
    /// The circulation rule.
    pub fn circulation(&self) -> Circulation {
        self.circulation
    }
    /// The obstacle's own `(k_o1, k_o2)`, if it has them.
    pub fn gains(&self) -> Option<(T, T)> {
        self.gains
    }
    /// The repulsive level `c = R2² − R1² < 0`, m².
    #[inline]
    pub fn repulsive_level(&self) -> T {
        self.repulsive_radius * self.repulsive_radius - self.reactive_radius * self.reactive_radius
    }
    /// `φ_o = ‖η − c_i(t)‖² − R1²` (7), m².
    #[inline]
    pub fn phi(&self, t: T, eta: &Vec2<T>) -> T {
        (eta - self.center_at(t)).norm_squared() - self.reactive_radius * self.reactive_radius
    }
    /// The clearance `‖η − c_i‖ − R2` (m, negative inside the repulsive circle) for a value of
    /// `φ_o`, from `‖η − c_i‖ = √(φ_o + R1²)`: the evaluation's own distance.
    #[inline]
    pub fn clearance(&self, phi_o: T) -> T {
        (phi_o + self.reactive_radius * self.reactive_radius)
            .max(T::zero())
            .sqrt()
            - self.repulsive_radius
    }
    /// The region for a value of `φ_o`.
    #[inline]
    pub fn region(&self, phi_o: T) -> Region {
        if phi_o >= T::zero() {
            Region::Safe
        } else if phi_o <= self.repulsive_level() {
            Region::Repulsive
        } else {
            Region::Reactive
        }
    }
}

/// What the avoidance law (21)–(25) gives for one obstacle at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AvoidanceTerms<T> {
    /// `m_od = s_i E n_o − k_o1 φ_o n_o` (21), in `I`.
    pub m_od: Vec2<T>,
    /// `ψ̇_od = (m_od × ṁ_od) / ‖m_od‖²`, rad/s.
    pub psi_dot_od: T,
    /// `r_od` (24), rad/s.
    pub r_od: T,
    /// `‖m_od‖` or `‖m_or‖` below `ε`: `r_od` held at 0.
    pub singular: bool,
}

/// The avoidance law for one obstacle (guidance-math.md, "Obstacles"):
///
/// ```text
/// q = η − c_i,  φ_o = ‖q‖² − R1²,  n_o = 2q,  H_o = 2I,  m_or = u m + w − v_i       (20)
/// m_od = s_i E n_o − k_o1 φ_o n_o                                                   (21)
/// ṁ_od = (s_i E − k_o1 φ_o I) H_o m_or − k_o1 (n_o · m_or) n_o                       (25)
/// r_od = ‖m_or‖² (ψ̇_od − k_o2 (m̂_od × m̂_or)) / (u m_or · m)                         (24)
/// ```
///
/// `q` in m, `m_or` in m/s, `heading` the unit vector `m(ψ)`, `u` the airspeed (m/s), `sign`
/// `s_i = ±1`. `eps` is the singularity threshold.
#[inline]
pub fn avoidance_law<T: Real>(
    q: &Vec2<T>,
    phi_o: T,
    m_or: &Vec2<T>,
    heading: &Vec2<T>,
    speed: T,
    sign: T,
    k_o1: T,
    k_o2: T,
    eps: T,
) -> AvoidanceTerms<T> {
    let two = lit::<T>(2.0);
    let n_o = q * two;
    let m_od = perp(&n_o) * sign - n_o * (k_o1 * phi_o);
    // H_o m_or = 2 m_or.
    let h_m = m_or * two;
    let m_od_dot = perp(&h_m) * sign - h_m * (k_o1 * phi_o) - n_o * (k_o1 * n_o.dot(m_or));
    let den = speed * m_or.dot(heading);
    match (
        angle_rate(&m_od, &m_od_dot, eps),
        sin_between(&m_od, m_or, eps),
    ) {
        (Some(psi_dot_od), Some(sin_err)) if den > eps * speed * speed => AvoidanceTerms {
            m_od,
            psi_dot_od,
            r_od: m_or.norm_squared() * (psi_dot_od - k_o2 * sin_err) / den,
            singular: false,
        },
        (psi_dot, _) => AvoidanceTerms {
            m_od,
            psi_dot_od: psi_dot.unwrap_or(T::zero()),
            r_od: T::zero(),
            singular: true,
        },
    }
}
