//! The 3-D parametric law for one vehicle with altitude, and the closed loop that integrates
//! the virtual coordinate `w` and the altitude with it.

use crate::GvfError;
use crate::error::{finite, finite_vec, positive};
use crate::frame::TargetMotion;
use crate::guidance::outpaced_by;
use crate::math::{Real, Vec2, Vec3, heading_vector, lit, wrap_angle};
use crate::parametric::paparazzi::{Paparazzi, paparazzi_3d};
use crate::parametric::{
    Curve3, ParametricGains3, ParametricLaw, ParametricTerms3, parametric_law_3d,
};
use crate::vehicle::{Unicycle, VehicleState};

/// The state of a vehicle flying a 3-D parametric path: position and heading, altitude, and the
/// virtual coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::Real + serde::Serialize",
        deserialize = "T: crate::Real + serde::Deserialize<'de>"
    ))
)]
pub struct ParametricState3<T> {
    /// Horizontal position and heading.
    pub vehicle: VehicleState<T>,
    /// The altitude `z`, m (up positive).
    pub z: T,
    /// The virtual coordinate `w` (units of the curve's parameter).
    pub w: T,
}

impl<T: Real> ParametricState3<T> {
    /// A state at `position = [x, y, z]` (m); rejects non-finite values.
    pub fn new(position: Vec3<T>, heading: T, w: T) -> Result<Self, GvfError> {
        Ok(Self {
            vehicle: VehicleState::new(position.xy(), heading)?,
            z: finite(position.z, "position")?,
            w: finite(w, "w0")?,
        })
    }
}

/// One evaluation of the 3-D parametric guidance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParametricEval3<T> {
    /// The commanded turn rate, limited, rad/s.
    pub rate: T,
    /// The rate before the limit, rad/s.
    pub rate_unlimited: T,
    /// `ẇ`, units of `w` per s.
    pub w_dot: T,
    /// The commanded climb rate, limited by `max_climb_rate`, m/s.
    pub climb_rate: T,
    /// The climb rate before the limit, m/s.
    pub climb_rate_unlimited: T,
    /// The law's terms (for [`ParametricLaw::Paparazzi`]: its `φ`, `ẇ`, rate and climb, the
    /// other terms of the exact field at the same state).
    pub terms: ParametricTerms3<T>,
    /// `|r| > r_max`: the turn command is the limit.
    pub saturated: bool,
    /// `|ż| > ż_max`: the climb command is the limit.
    pub climb_saturated: bool,
}

/// The 3-D parametric guidance of one vehicle: a curve `C` in space (horizontal coordinates in a
/// moving target frame, altitude absolute), its gains, and what the law knows of the vehicle
/// (horizontal airspeed `u`, wind, turn-rate and climb-rate limits).
#[derive(Clone, Debug, PartialEq)]
pub struct ParametricGuidance3<T, C> {
    curve: C,
    direction: T,
    target: TargetMotion<T>,
    gains: ParametricGains3<T>,
    speed: T,
    wind: Vec2<T>,
    max_turn_rate: Option<T>,
    max_climb_rate: Option<T>,
    eps: T,
    law: ParametricLaw<T>,
}

impl<T: Real, C: Curve3<T>> ParametricGuidance3<T, C> {
    /// The exact law for `curve` in the frame of `target` with `gains`, for a vehicle of
    /// horizontal airspeed `speed` (m/s) in horizontal wind `wind` (m/s). Direction `s = +1`,
    /// no turn-rate or climb-rate limit, `ε = √(machine ε)`. Fails when `u ≤ ‖w − v_T‖` or on a
    /// non-finite value.
    pub fn new(
        curve: C,
        target: TargetMotion<T>,
        gains: ParametricGains3<T>,
        speed: T,
        wind: Vec2<T>,
    ) -> Result<Self, GvfError> {
        let speed = positive(speed, "speed")?;
        finite_vec(wind, "wind")?;
        let target = TargetMotion::new(
            target.position,
            target.velocity,
            target.heading,
            target.turn_rate,
        )?;
        let gains = ParametricGains3::new(gains.horizontal, gains.k_z, gains.k_climb)?;
        if outpaced_by(speed, &wind, &target.velocity).is_some() {
            return Err(GvfError::SlowerThanTarget);
        }
        Ok(Self {
            curve,
            direction: T::one(),
            target,
            gains,
            speed,
            wind,
            max_turn_rate: None,
            max_climb_rate: None,
            eps: T::default_epsilon().sqrt(),
            law: ParametricLaw::Exact,
        })
    }

    /// The same guidance travelling the curve in direction `s` (`+1`: increasing `w`, or `−1`).
    pub fn with_direction(mut self, s: i8) -> Result<Self, GvfError> {
        self.direction = match s {
            1 => T::one(),
            -1 => -T::one(),
            _ => return Err(GvfError::Direction),
        };
        Ok(self)
    }

    /// The same guidance with the turn-rate limit `|r| ≤ r_max` (rad/s, `> 0`).
    pub fn with_max_turn_rate(mut self, r_max: T) -> Result<Self, GvfError> {
        self.max_turn_rate = Some(positive(r_max, "max_turn_rate")?);
        Ok(self)
    }

    /// The same guidance with the climb-rate limit `|ż| ≤ ż_max` (m/s, `> 0`; descent too).
    pub fn with_max_climb_rate(mut self, max: T) -> Result<Self, GvfError> {
        self.max_climb_rate = Some(positive(max, "max_climb_rate")?);
        Ok(self)
    }

    /// The same guidance flying `law`. [`ParametricLaw::Paparazzi`] evaluates the curve at
    /// `β s w` and takes the gains as Paparazzi's numbers (docs/parametric.md, "Paparazzi's 3-D
    /// law").
    pub fn with_law(mut self, law: ParametricLaw<T>) -> Result<Self, GvfError> {
        if let ParametricLaw::Paparazzi(p) = law {
            Paparazzi::new(p.l, p.beta, p.s)?;
        }
        self.law = law;
        Ok(self)
    }

    /// The curve.
    pub fn curve(&self) -> &C {
        &self.curve
    }
    /// The target motion.
    pub fn target(&self) -> &TargetMotion<T> {
        &self.target
    }
    /// The gains.
    pub fn gains(&self) -> &ParametricGains3<T> {
        &self.gains
    }
    /// The direction `s = ±1`.
    pub fn direction(&self) -> T {
        self.direction
    }
    /// The law flown.
    pub fn law(&self) -> &ParametricLaw<T> {
        &self.law
    }

    /// Evaluates the law at time `t` (s) and state `state`.
    #[inline]
    pub fn evaluate(&self, t: T, state: &ParametricState3<T>) -> ParametricEval3<T> {
        self.evaluate_with(t, state, &heading_vector(state.vehicle.heading))
    }

    /// [`evaluate`](Self::evaluate) given the heading vector `m = m(ψ)`.
    #[inline]
    fn evaluate_with(&self, t: T, state: &ParametricState3<T>, m: &Vec2<T>) -> ParametricEval3<T> {
        let frame = self.target.state_at(t);
        let mut terms = parametric_law_3d(
            &self.curve,
            self.direction,
            &self.gains,
            &frame,
            &state.vehicle.position,
            state.z,
            m,
            state.w,
            self.speed,
            &self.wind,
            self.eps,
        );
        if let ParametricLaw::Paparazzi(pp) = self.law {
            let g = &self.gains.horizontal;
            let f = self.curve.eval(pp.beta * pp.s * state.w);
            let h = &mut terms.horizontal;
            // Its outputs do not depend on the vertical velocity (the rows of `J` that the rate
            // reads have no `z` column), which the kinematic model does not carry: 0 here.
            let out = paparazzi_3d(
                &pp,
                &Vec3::new(g.k_x, g.k_y, self.gains.k_z),
                g.k_p2,
                &f,
                &Vec3::new(h.p.x, h.p.y, state.z),
                &Vec3::new(h.m_pr.x, h.m_pr.y, T::zero()),
                h.m_pr.norm(),
            );
            h.point = f.point.xy();
            h.error = h.p - h.point;
            h.w_dot = out.w_dot;
            h.rate = out.heading_rate + frame.turn_rate;
            terms.z_point = f.point.z;
            terms.z_error = state.z - f.point.z;
            terms.climb_rate = self.gains.k_climb * out.climb_rate;
        }
        let limit = |v: T, max: Option<T>| match max {
            Some(m) if v.abs() > m => (m.copysign(v), true),
            _ => (v, false),
        };
        let (rate, saturated) = limit(terms.horizontal.rate, self.max_turn_rate);
        let (climb_rate, climb_saturated) = limit(terms.climb_rate, self.max_climb_rate);
        ParametricEval3 {
            rate,
            rate_unlimited: terms.horizontal.rate,
            w_dot: terms.horizontal.w_dot,
            climb_rate,
            climb_rate_unlimited: terms.climb_rate,
            terms,
            saturated,
            climb_saturated,
        }
    }

    /// One closed-loop step of length `dt` (s) from `(t, state)`: classical RK4 on
    /// `(η, ψ, z, w)` with `η̇ = u m(ψ) + w_true`, `ψ̇ = r`, `ż` the limited climb command (the
    /// vehicle holds its commanded climb rate) and `ẇ` from the law, the law evaluated at every
    /// stage. Returns the next state and the evaluation at the start. The heading is wrapped
    /// into `[−π, π)`.
    pub fn step(
        &self,
        vehicle: &Unicycle<T>,
        t: T,
        dt: T,
        state: &ParametricState3<T>,
    ) -> (ParametricState3<T>, ParametricEval3<T>) {
        type Rates<T> = (Vec2<T>, T, T, T);
        let half = dt * lit(0.5);
        let stage = |tau: T, s: &ParametricState3<T>| {
            let m = heading_vector(s.vehicle.heading);
            let ev = self.evaluate_with(tau, s, &m);
            (
                (
                    m * vehicle.speed + vehicle.wind,
                    ev.rate,
                    ev.climb_rate,
                    ev.w_dot,
                ),
                ev,
            )
        };
        let shift = |s: &ParametricState3<T>, k: &Rates<T>, h: T| ParametricState3 {
            vehicle: VehicleState {
                position: s.vehicle.position + k.0 * h,
                heading: s.vehicle.heading + k.1 * h,
            },
            z: s.z + k.2 * h,
            w: s.w + k.3 * h,
        };
        let (k1, start) = stage(t, state);
        let (k2, _) = stage(t + half, &shift(state, &k1, half));
        let (k3, _) = stage(t + half, &shift(state, &k2, half));
        let (k4, _) = stage(t + dt, &shift(state, &k3, dt));
        let two = lit::<T>(2.0);
        let sixth = dt / lit(6.0);
        let mean: Rates<T> = (
            (k1.0 + k2.0 * two + k3.0 * two + k4.0) * sixth,
            (k1.1 + k2.1 * two + k3.1 * two + k4.1) * sixth,
            (k1.2 + k2.2 * two + k3.2 * two + k4.2) * sixth,
            (k1.3 + k2.3 * two + k3.3 * two + k4.3) * sixth,
        );
        let mut next = shift(state, &mean, T::one());
        next.vehicle.heading = wrap_angle(next.vehicle.heading);
        (next, start)
    }

    /// The `w` of the curve point nearest to `[p, z]` (m; `p` in the target frame) among
    /// `samples + 1` evenly spaced values in `[from, to]`: a start for the virtual coordinate.
    pub fn nearest_w(&self, p: &Vec3<T>, from: T, to: T, samples: u32) -> T {
        nearest_w3(&self.curve, p, from, to, samples)
    }
}

/// See [`ParametricGuidance3::nearest_w`].
pub fn nearest_w3<T: Real, C: Curve3<T> + ?Sized>(
    curve: &C,
    p: &Vec3<T>,
    from: T,
    to: T,
    samples: u32,
) -> T {
    let n = samples.max(1);
    let step = (to - from) / lit(f64::from(n));
    let mut best = (
        from,
        T::max_value().unwrap_or(T::one() / T::default_epsilon()),
    );
    for i in 0..=n {
        let w = from + step * lit(f64::from(i));
        let d = (curve.eval(w).point - p).norm_squared();
        if d < best.1 {
            best = (w, d);
        }
    }
    best.0
}
