//! The composite law: the path law and every obstacle's avoidance law blended by bump
//! functions, (27)–(29) and guidance-math.md, "Blending".

use crate::GvfError;
use crate::blend::Blend;
use crate::error::{finite_vec, positive};
use crate::evaluation::{Evaluation, Flags, ObstacleEval};
use crate::frame::{FrameState, TargetMotion};
use crate::gains::Gains;
use crate::hybrid::{Mode, circulation_gain, circulation_radius};
use crate::law::{PathTerms, path_law};
use crate::level_set::LevelSet;
use crate::math::{Real, Rot2, Vec2, heading_vector, lit, perp};
use crate::obstacle::{Circulation, Obstacle, ObstacleState, Region, avoidance_law};
use crate::vehicle::VehicleState;

/// The path law's part of one evaluation.
struct PathPart<T> {
    pt: PathTerms<T>,
    /// `R(ψ_T) m_pd` in `I`.
    m_pd: Vec2<T>,
    /// `R(ψ_T)`.
    rot: Rot2<T>,
    /// The heading `m(ψ)`.
    m: Vec2<T>,
}

/// The obstacles' part of one evaluation of (27).
struct Blended<T> {
    w_p: T,
    sum_so: T,
    sum_so_r: T,
    /// `(index, S_o, r_od)` of the active obstacle with the largest `S_o`.
    dominant: Option<(usize, T, T)>,
    any_hybrid: bool,
}

/// The feasibility condition of (19) and (24) for one moving frame: `‖w − v‖` (m/s) when a
/// vehicle of airspeed `u` (m/s) in wind `w` is not faster than a frame moving at `v` relative to
/// the air, `u ≤ ‖w − v‖` (the denominator of (19) for the target, `v = v_T`, or of (24) for an
/// obstacle, `v = v_i`, can vanish); `None` when it is faster.
pub fn outpaced_by<T: Real>(speed: T, wind: &Vec2<T>, velocity: &Vec2<T>) -> Option<T> {
    let relative = (wind - velocity).norm();
    (relative >= speed).then_some(relative)
}

/// `r` when finite; otherwise 0 (the course held) with `out_of_range` raised: an obstacle term
/// that overflowed never reaches the turn-rate limit (a NaN passes `|r| > r_max`) or the
/// caller.
#[inline]
fn finite_rate<T: Real>(r: T, flags: &mut Flags) -> T {
    if r.is_finite() {
        r
    } else {
        flags.out_of_range = true;
        T::zero()
    }
}

/// Whether obstacle `o` flies the hybrid mode: `circulation = hybrid` in a build with the
/// feature `hybrid` (on with `std`). Without it this is `false` for every obstacle
/// ([`Guidance::new`] refuses a `hybrid` one), so that the mode's switching and barrier
/// filter are not linked into a firmware that does not fly them.
#[inline]
fn hybrid_mode<T: Real>(o: &Obstacle<T>) -> bool {
    cfg!(feature = "hybrid") && o.circulation() == Circulation::Hybrid
}

/// The composite guidance law for one vehicle: a path `L` (any [`LevelSet`]) in a moving target
/// frame, obstacles `O` (any `AsRef<[Obstacle<T>]>`: a fixed array on firmware, a `Vec` in
/// simulation), gains and bump constants, and what the law knows of the vehicle (airspeed `u`,
/// wind `w`, turn-rate limit).
#[derive(Clone, Debug, PartialEq)]
pub struct Guidance<T, L, O> {
    path: L,
    direction: T,
    pub(crate) target: TargetMotion<T>,
    pub(crate) obstacles: O,
    gains: Gains<T>,
    blend: Blend<T>,
    pub(crate) speed: T,
    pub(crate) wind: Vec2<T>,
    pub(crate) max_turn_rate: Option<T>,
    pub(crate) eps: T,
}

/// Where the law keeps its fields that are not plain numbers, for code that holds a law in raw
/// storage and checks those bytes before it reads the law (the C ABI's storage check).
impl<T, L, O> Guidance<T, L, O> {
    /// Byte offset of the path `L` in the law.
    pub const PATH_OFFSET: usize = core::mem::offset_of!(Self, path);
    /// Byte offset of the obstacle list `O` in the law.
    pub const OBSTACLES_OFFSET: usize = core::mem::offset_of!(Self, obstacles);
    /// Byte offset of the turn-rate limit, an `Option<T>`, in the law.
    pub const MAX_TURN_RATE_OFFSET: usize = core::mem::offset_of!(Self, max_turn_rate);
}

impl<T: Real, L: LevelSet<T>, O: AsRef<[Obstacle<T>]>> Guidance<T, L, O> {
    /// The law for `path` in the frame of `target`, avoiding `obstacles`, for a vehicle of
    /// airspeed `speed` (m/s) in wind `wind` (m/s; pass zero when the wind is unknown to the
    /// guidance). Direction `s = +1`, no turn-rate limit, `ε = √(machine ε)`.
    ///
    /// Fails when `u ≤ ‖w − v_T‖` or `u ≤ ‖w − v_i‖` for an obstacle (the denominators of (19)
    /// and (24) could vanish), on a non-finite value, and for a `hybrid` obstacle in a build
    /// without the feature `hybrid` ([`GvfError::Unsupported`]).
    // Inlined into the caller, which then builds the law in place: a firmware's init (the C
    // ABI's) does not hold the law twice on its stack.
    #[allow(clippy::inline_always)]
    #[inline(always)]
    pub fn new(
        path: L,
        target: TargetMotion<T>,
        obstacles: O,
        gains: Gains<T>,
        blend: Blend<T>,
        speed: T,
        wind: Vec2<T>,
    ) -> Result<Self, GvfError> {
        let speed = positive(speed, "speed")?;
        finite_vec(wind, "wind")?;
        // The fields are public (and deserialisable), so check them again: a NaN target
        // velocity would otherwise pass the speed test below (`NaN >= u` is false).
        let target = TargetMotion::new(
            target.position,
            target.velocity,
            target.heading,
            target.turn_rate,
        )?;
        let gains = Gains::new(gains.k_p1, gains.k_p2, gains.k_o1, gains.k_o2)?;
        let blend = Blend::new(blend.l_p, blend.l_o)?;
        if outpaced_by(speed, &wind, &target.velocity).is_some() {
            return Err(GvfError::SlowerThanTarget);
        }
        if obstacles
            .as_ref()
            .iter()
            .any(|o| outpaced_by(speed, &wind, &o.velocity()).is_some())
        {
            return Err(GvfError::SlowerThanObstacle);
        }
        if !cfg!(feature = "hybrid")
            && obstacles
                .as_ref()
                .iter()
                .any(|o| o.circulation() == Circulation::Hybrid)
        {
            return Err(GvfError::Unsupported("circulation"));
        }
        Ok(Self {
            path,
            direction: T::one(),
            target,
            obstacles,
            gains,
            blend,
            speed,
            wind,
            max_turn_rate: None,
            eps: T::default_epsilon().sqrt(),
        })
    }

    /// The same law avoiding `obstacles` instead (moving obstacles rebuilt at every loop tick:
    /// the other vehicles of a team, each seen at its position and velocity of the tick).
    ///
    /// Unlike [`new`](Self::new) this does not refuse an obstacle as fast as the vehicle
    /// (`u ≤ ‖w − v_i‖`, another vehicle of the same airspeed): the denominator
    /// `u m_or · m` of (24) then vanishes where the relative velocity `m_or` does or is
    /// perpendicular to the heading, and there [`avoidance_law`] holds `r_od` at 0 and flags the
    /// evaluation singular. Fails on a `hybrid` obstacle in a build without the feature
    /// `hybrid`, as `new` does.
    pub fn with_obstacles<P: AsRef<[Obstacle<T>]>>(
        self,
        obstacles: P,
    ) -> Result<Guidance<T, L, P>, GvfError> {
        if !cfg!(feature = "hybrid")
            && obstacles
                .as_ref()
                .iter()
                .any(|o| o.circulation() == Circulation::Hybrid)
        {
            return Err(GvfError::Unsupported("circulation"));
        }
        Ok(Guidance {
            path: self.path,
            direction: self.direction,
            target: self.target,
            obstacles,
            gains: self.gains,
            blend: self.blend,
            speed: self.speed,
            wind: self.wind,
            max_turn_rate: self.max_turn_rate,
            eps: self.eps,
        })
    }

    /// The same law following `path` instead (a coordinated vehicle's resized copy of its
    /// path, [`Resized`](crate::coordination::Resized)).
    pub fn with_path<M: LevelSet<T>>(self, path: M) -> Guidance<T, M, O> {
        Guidance {
            path,
            direction: self.direction,
            target: self.target,
            obstacles: self.obstacles,
            gains: self.gains,
            blend: self.blend,
            speed: self.speed,
            wind: self.wind,
            max_turn_rate: self.max_turn_rate,
            eps: self.eps,
        }
    }

    /// The same law travelling the path in direction `s` (`+1`, the paper's, or `−1`).
    pub fn with_direction(mut self, s: i8) -> Result<Self, GvfError> {
        self.direction = match s {
            1 => T::one(),
            -1 => -T::one(),
            _ => return Err(GvfError::Direction),
        };
        Ok(self)
    }

    /// The same law with the turn-rate limit `|r| ≤ r_max` (rad/s, `> 0`).
    pub fn with_max_turn_rate(mut self, r_max: T) -> Result<Self, GvfError> {
        self.max_turn_rate = Some(positive(r_max, "max_turn_rate")?);
        Ok(self)
    }

    /// The same law with singularity threshold `ε` (`> 0`).
    pub fn with_epsilon(mut self, eps: T) -> Result<Self, GvfError> {
        self.eps = positive(eps, "epsilon")?;
        Ok(self)
    }

    /// The path.
    pub fn path(&self) -> &L {
        &self.path
    }
    /// The target motion.
    pub fn target(&self) -> &TargetMotion<T> {
        &self.target
    }
    /// The obstacles.
    pub fn obstacles(&self) -> &[Obstacle<T>] {
        self.obstacles.as_ref()
    }
    /// The gains.
    pub fn gains(&self) -> &Gains<T> {
        &self.gains
    }
    /// The bump constants.
    pub fn blend(&self) -> &Blend<T> {
        &self.blend
    }
    /// The airspeed `u`, m/s.
    pub fn speed(&self) -> T {
        self.speed
    }
    /// The wind the guidance assumes, m/s.
    pub fn wind(&self) -> Vec2<T> {
        self.wind
    }
    /// The direction `s = ±1`.
    pub fn direction(&self) -> T {
        self.direction
    }
    /// The turn-rate limit, rad/s.
    pub fn max_turn_rate(&self) -> Option<T> {
        self.max_turn_rate
    }

    /// The automatic circulation sign `sign((E n_o) · R(ψ_T) m_pd)`, ties → `+1`.
    #[inline]
    pub(crate) fn auto_sign(q: &Vec2<T>, m_pd_world: &Vec2<T>) -> T {
        if perp(q).dot(m_pd_world) < T::zero() {
            -T::one()
        } else {
            T::one()
        }
    }

    #[inline]
    fn obstacle_gains(&self, o: &Obstacle<T>) -> (T, T) {
        o.gains().unwrap_or((self.gains.k_o1, self.gains.k_o2))
    }

    /// Evaluates the composite law at time `t` (s) and state `state`.
    ///
    /// `latches[i]` is obstacle `i`'s held circulation sign (see
    /// [`update_latches`](Self::update_latches)); a missing entry counts as
    /// [`ObstacleState::Free`], for which an `auto` obstacle uses the sign of this very state. `out[i]` receives obstacle `i`'s part (pass
    /// `&mut []` when not needed). With `W_p = Π S_p,i` over all obstacles and the active ones
    /// (`φ_o,i < 0`) sharing `1 − W_p` in proportion to `S_o,i`:
    ///
    /// `r_d = W_p r_pd + (1 − W_p) Σ S_o,i r_od,i / Σ S_o,i`,
    ///
    /// which is (27) exactly with one active obstacle; `r = clamp(r_d, ±r_max)`.
    // Inlined with its parts into the caller (a C ABI entry point, a control loop): the
    // evaluation is written where the caller keeps it, not copied out of a chain of calls
    // (gvf-ffi's `benches/instructions.sh` counts the difference).
    #[allow(clippy::inline_always)]
    #[inline(always)]
    pub fn evaluate(
        &self,
        t: T,
        state: &VehicleState<T>,
        latches: &[ObstacleState],
        out: &mut [ObstacleEval<T>],
    ) -> Evaluation<T> {
        let m = heading_vector(state.heading);
        self.evaluate_path(t, state, latches, out, self.path_terms(t, state, m))
    }

    /// At a step boundary: [`update_latches`](Self::update_latches), then
    /// [`evaluate`](Self::evaluate) with the updated latches, the two sharing one evaluation
    /// of the path field. Returns whether a `hybrid` obstacle switched, and the evaluation.
    pub fn update_and_evaluate(
        &self,
        t: T,
        state: &VehicleState<T>,
        latches: &mut [ObstacleState],
        out: &mut [ObstacleEval<T>],
    ) -> (bool, Evaluation<T>) {
        let path = self.path_terms(t, state, heading_vector(state.heading));
        let switched = self.update_latches_from(t, state, latches, Some(path.m_pd));
        (switched, self.evaluate_path(t, state, latches, out, path))
    }

    /// The path law (19) at `(t, state)`, `m` the heading `m(ψ)`.
    #[allow(clippy::inline_always)] // as for `evaluate`
    #[inline(always)]
    fn path_terms(&self, t: T, state: &VehicleState<T>, m: Vec2<T>) -> PathPart<T> {
        let frame = self.target.state_at(t);
        let pt = path_law(
            &self.path,
            self.direction,
            self.gains.k_p1,
            self.gains.k_p2,
            &frame,
            &state.position,
            &m,
            self.speed,
            &self.wind,
            self.eps,
        );
        let rot = frame.rotation();
        PathPart {
            m_pd: rot.apply(&pt.m_pd),
            pt,
            rot,
            m,
        }
    }

    /// [`evaluate`](Self::evaluate) given the path terms at `(t, state)`.
    #[allow(clippy::inline_always)] // as for `evaluate`
    #[inline(always)]
    fn evaluate_path(
        &self,
        t: T,
        state: &VehicleState<T>,
        latches: &[ObstacleState],
        out: &mut [ObstacleEval<T>],
        PathPart { pt, m_pd, rot, m }: PathPart<T>,
    ) -> Evaluation<T> {
        let eta = state.position;
        let mut flags = Flags {
            singular: pt.singular,
            infeasible: pt.infeasible,
            out_of_range: pt.out_of_range,
            ..Flags::default()
        };
        let b = self.blend_obstacles(t, &eta, &m, latches, out, || m_pd, &mut flags);
        let r_d = if b.sum_so > T::zero() {
            b.w_p * pt.r_pd + (T::one() - b.w_p) * (b.sum_so_r / b.sum_so)
        } else {
            pt.r_pd
        };
        let r_d = finite_rate(r_d, &mut flags);
        let rate = self.limit_and_filter(t, &eta, &m, latches, r_d, b.any_hybrid, &mut flags);
        let dominant = b.dominant;
        Evaluation {
            rate,
            rate_unlimited: r_d,
            r_pd: if pt.r_pd.is_finite() {
                pt.r_pd
            } else {
                T::zero()
            },
            r_od: dominant.map_or(T::zero(), |(_, _, r)| r),
            dominant: dominant.map(|(i, _, _)| i),
            w_p: b.w_p,
            phi: pt.phi,
            grad_norm: pt.grad_norm,
            m_pd,
            m_pr: rot.apply(&pt.m_pr),
            flags,
        }
    }

    /// The rate alone, `evaluate(t, state, latches, &mut []).rate` bit for bit, with only the
    /// work the rate needs (the integrator's stages call this): one pass over the obstacles that
    /// stops at `φ_o ≥ 0` for one that does not circulate (no sign, region or part for it), then
    /// the path law (19) unless a `hybrid` obstacle circulates (its weight is then `W_p = 0`);
    /// the path field `R(ψ_T) m_pd` is evaluated, once, only if an unlatched obstacle in its
    /// reactive area needs it for its sign. No flags, dominant obstacle or parts.
    pub fn rate(&self, t: T, state: &VehicleState<T>, latches: &[ObstacleState]) -> T {
        self.rate_along(t, state, &heading_vector(state.heading), latches)
    }

    /// [`rate`](Self::rate) given the heading vector `m = m(ψ)` of `state` (the same bits as
    /// `rate` for `m = (cos ψ, sin ψ)` from [`Real::sincos`]): the integrator's stage, which
    /// needs `m(ψ)` for the model (3) too, computes it once ([`Unicycle::rk4_step_along`]).
    ///
    /// [`Unicycle::rk4_step_along`]: crate::Unicycle::rk4_step_along
    pub fn rate_along(
        &self,
        t: T,
        state: &VehicleState<T>,
        m: &Vec2<T>,
        latches: &[ObstacleState],
    ) -> T {
        let eta = state.position;
        let m = *m;
        let eps = self.eps;
        let mut field: Option<Vec2<T>> = None;
        let mut flags = Flags::default();
        let mut any_hybrid = false;
        let mut circulating = false;
        let mut w_p = T::one();
        let mut sum_so = T::zero();
        let mut sum_so_r = T::zero();
        for (i, o) in self.obstacles.as_ref().iter().enumerate() {
            let hybrid = hybrid_mode(o);
            any_hybrid |= hybrid;
            let latch = || latches.get(i).copied().unwrap_or_default();
            let circulate = hybrid && latch().mode() == Mode::Circulate;
            let q = eta - o.center_at(t);
            let phi_o = q.norm_squared() - o.reactive_radius() * o.reactive_radius();
            // `Region::Safe` exactly (a NaN `φ_o` is not safe, as in `Obstacle::region`).
            if !circulate && phi_o >= T::zero() {
                continue;
            }
            let latch = latch();
            let sign = match (o.circulation(), latch.sign()) {
                (Circulation::Ccw, _) => T::one(),
                (Circulation::Cw, _) => -T::one(),
                (Circulation::Auto | Circulation::Hybrid, Some(s)) => lit(f64::from(s)),
                (Circulation::Auto | Circulation::Hybrid, None) => {
                    Self::auto_sign(&q, field.get_or_insert_with(|| self.path_field(t, &eta)))
                }
            };
            let m_or = m * self.speed + self.wind - o.velocity();
            if circulate {
                // As in `blend_obstacles`: the pure avoidance field (21) on the circulation
                // circle, path weight 0.
                let (_, k2) = self.obstacle_gains(o);
                let (r1, r2) = (o.reactive_radius(), o.repulsive_radius());
                let rc = circulation_radius(r1, r2);
                let phi_c = q.norm_squared() - rc * rc;
                let k_c = circulation_gain(rc, r2);
                let av = avoidance_law(&q, phi_c, &m_or, &m, self.speed, sign, k_c, k2, eps);
                circulating = true;
                w_p = T::zero();
                sum_so += T::one();
                sum_so_r += av.r_od;
            } else {
                let (k1, k2) = self.obstacle_gains(o);
                let av = avoidance_law(&q, phi_o, &m_or, &m, self.speed, sign, k1, k2, eps);
                let s_p = self.blend.path_weight(phi_o, o.repulsive_level());
                let s_o = T::one() - s_p;
                w_p *= s_p;
                sum_so += s_o;
                sum_so_r += s_o * av.r_od;
            }
        }
        let r_d = if circulating {
            // W_p = 0 and Σ S_o ≥ 1: r_d = Σ S_o r_od / Σ S_o.
            sum_so_r / sum_so
        } else {
            let r_pd = self.path_terms(t, state, m).pt.r_pd;
            if sum_so > T::zero() {
                w_p * r_pd + (T::one() - w_p) * (sum_so_r / sum_so)
            } else {
                r_pd
            }
        };
        let r_d = finite_rate(r_d, &mut flags);
        self.limit_and_filter(t, &eta, &m, latches, r_d, any_hybrid, &mut flags)
    }

    /// Every obstacle's part of (27): `W_p`, `Σ S_o`, `Σ S_o r_od`, the dominant obstacle;
    /// `m_pd` gives the path field `R(ψ_T) m_pd` for the sign of an unlatched obstacle.
    // The law's inputs, one each.
    #[allow(clippy::too_many_arguments)]
    #[allow(clippy::inline_always)] // as for `evaluate`
    #[inline(always)]
    fn blend_obstacles<F: FnMut() -> Vec2<T>>(
        &self,
        t: T,
        eta: &Vec2<T>,
        m: &Vec2<T>,
        latches: &[ObstacleState],
        out: &mut [ObstacleEval<T>],
        mut m_pd: F,
        flags: &mut Flags,
    ) -> Blended<T> {
        let eps = self.eps;
        let m = *m;
        let mut any_hybrid = false;
        let mut w_p = T::one();
        let mut sum_so = T::zero();
        let mut sum_so_r = T::zero();
        let mut dominant: Option<(usize, T, T)> = None;
        // `Σ 0 x` over each obstacle's `φ_o` and, where active, its `S_p` and `r_od`: 0 while
        // they are finite, NaN once one is not. An obstacle beyond the magnitudes the type
        // honours (its centre moved out of range, a term that overflowed) is flagged as the path
        // is (guidance-math.md, "Magnitude limits"), even where it does not reach the rate.
        let mut beyond = T::zero();
        for (i, o) in self.obstacles.as_ref().iter().enumerate() {
            let q = eta - o.center_at(t);
            let phi_o = q.norm_squared() - o.reactive_radius() * o.reactive_radius();
            beyond += phi_o * T::zero();
            let region = o.region(phi_o);
            let latch = latches.get(i).copied().unwrap_or_default();
            let sign = match (o.circulation(), latch) {
                (Circulation::Ccw, _) => T::one(),
                (Circulation::Cw, _) => -T::one(),
                (Circulation::Auto | Circulation::Hybrid, l) => match l.sign() {
                    Some(s) => lit(f64::from(s)),
                    None => Self::auto_sign(&q, &m_pd()),
                },
            };
            let mode = if hybrid_mode(o) {
                any_hybrid = true;
                latch.mode()
            } else {
                Mode::Blend
            };
            let mut ev = ObstacleEval {
                phi_o,
                region,
                s_p: T::one(),
                r_od: T::zero(),
                sign,
                m_od: Vec2::zeros(),
                mode,
            };
            if mode == Mode::Circulate {
                // The pure avoidance field (21) on the circulation circle: path weight 0.
                let (_, k2) = self.obstacle_gains(o);
                let (r1, r2) = (o.reactive_radius(), o.repulsive_radius());
                let rc = circulation_radius(r1, r2);
                let phi_c = q.norm_squared() - rc * rc;
                let m_or = m * self.speed + self.wind - o.velocity();
                let k_c = circulation_gain(rc, r2);
                let av = avoidance_law(&q, phi_c, &m_or, &m, self.speed, sign, k_c, k2, eps);
                flags.singular |= av.singular;
                w_p = T::zero();
                sum_so += T::one();
                sum_so_r += av.r_od;
                beyond += av.r_od * T::zero();
                if dominant.is_none_or(|(_, best, _)| T::one() > best) {
                    dominant = Some((i, T::one(), av.r_od));
                }
                ev.s_p = T::zero();
                ev.r_od = av.r_od;
                ev.m_od = av.m_od;
            } else if region != Region::Safe {
                let (k1, k2) = self.obstacle_gains(o);
                let m_or = m * self.speed + self.wind - o.velocity();
                let av = avoidance_law(&q, phi_o, &m_or, &m, self.speed, sign, k1, k2, eps);
                flags.singular |= av.singular;
                let s_p = self.blend.path_weight(phi_o, o.repulsive_level());
                let s_o = T::one() - s_p;
                // A part that overflowed may not reach the rate (`S_o = 0`, or `Σ S_o` NaN).
                beyond += (s_p + av.r_od) * T::zero();
                w_p *= s_p;
                sum_so += s_o;
                sum_so_r += s_o * av.r_od;
                if dominant.is_none_or(|(_, best, _)| s_o > best) {
                    dominant = Some((i, s_o, av.r_od));
                }
                ev.s_p = s_p;
                ev.r_od = av.r_od;
                ev.m_od = av.m_od;
            }
            if let Some(slot) = out.get_mut(i) {
                *slot = ev;
            }
        }
        flags.out_of_range |= beyond != T::zero();
        Blended {
            w_p,
            sum_so,
            sum_so_r,
            dominant,
            any_hybrid,
        }
    }

    /// `r = clamp(r_d, ±r_max)`, then the barrier filter when an obstacle is `hybrid`.
    // The law's inputs, one each.
    #[allow(clippy::too_many_arguments)]
    #[allow(clippy::inline_always)] // as for `evaluate`
    #[inline(always)]
    fn limit_and_filter(
        &self,
        t: T,
        eta: &Vec2<T>,
        m: &Vec2<T>,
        latches: &[ObstacleState],
        r_d: T,
        any_hybrid: bool,
        flags: &mut Flags,
    ) -> T {
        let rate = match self.max_turn_rate {
            Some(r_max) if r_d.abs() > r_max => {
                flags.saturated = true;
                if r_d > T::zero() { r_max } else { -r_max }
            }
            _ => r_d,
        };
        if any_hybrid {
            let rate = self.barrier_filter(t, eta, m, latches, rate, flags);
            finite_rate(rate, flags)
        } else {
            rate
        }
    }

    /// Updates the discrete state of the obstacles at a step boundary: the `auto` circulation
    /// latches (guidance-math.md, "Obstacles": inside the reactive area with no sign held, latch
    /// `sign((E n_o) · R(ψ_T) m_pd)`; outside (`φ_o ≥ 0`), release) and the `hybrid` modes
    /// (module [`hybrid`](crate::hybrid)). Obstacles with a fixed circulation keep
    /// [`ObstacleState::Free`]. Returns whether a `hybrid` obstacle switched mode or sign.
    pub fn update_latches(
        &self,
        t: T,
        state: &VehicleState<T>,
        latches: &mut [ObstacleState],
    ) -> bool {
        self.update_latches_from(t, state, latches, None)
    }

    /// [`update_latches`](Self::update_latches) given the path field `R(ψ_T) m_pd` at the
    /// state, if known.
    fn update_latches_from(
        &self,
        t: T,
        state: &VehicleState<T>,
        latches: &mut [ObstacleState],
        mut m_pd: Option<Vec2<T>>,
    ) -> bool {
        let mut switched = false;
        for (o, latch) in self.obstacles.as_ref().iter().zip(latches.iter_mut()) {
            if hybrid_mode(o) {
                switched |= self.update_hybrid(t, state, o, latch, &mut m_pd);
                continue;
            }
            if o.circulation() != Circulation::Auto {
                *latch = ObstacleState::Free;
                continue;
            }
            let q = state.position - o.center_at(t);
            if q.norm_squared() >= o.reactive_radius() * o.reactive_radius() {
                *latch = ObstacleState::Free;
            } else if latch.sign().is_none() || matches!(latch, ObstacleState::Hybrid(_)) {
                let field = *m_pd.get_or_insert_with(|| self.path_field(t, &state.position));
                *latch = if Self::auto_sign(&q, &field) > T::zero() {
                    ObstacleState::Ccw
                } else {
                    ObstacleState::Cw
                };
            }
        }
        switched
    }

    /// The path field `R(ψ_T) m_pd` (14) in `I` at point `eta` (m) and time `t` (s).
    pub fn path_field(&self, t: T, eta: &Vec2<T>) -> Vec2<T> {
        let frame = self.target.state_at(t);
        self.field_in(&frame, &frame.rotation(), eta)
    }

    /// [`path_field`](Self::path_field) in the frame `frame` with rotation `rot = R(ψ_T)`.
    #[inline]
    pub(crate) fn field_in(&self, frame: &FrameState<T>, rot: &Rot2<T>, eta: &Vec2<T>) -> Vec2<T> {
        let ls = self.path.eval(&rot.apply_inv(&(eta - frame.position)));
        let n = ls.gradient;
        rot.apply(&(perp(&n) * self.direction - n * (self.gains.k_p1 * ls.value)))
    }
}
