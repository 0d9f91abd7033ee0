//! The parametric law for one vehicle, and the closed loop that integrates the virtual
//! coordinate `w` with the vehicle.

use crate::GvfError;
use crate::error::{finite, finite_vec, positive};
use crate::frame::TargetMotion;
use crate::guidance::outpaced_by;
use crate::math::{Real, Vec2, heading_vector, lit, wrap_angle};
use crate::parametric::paparazzi::{Paparazzi, paparazzi_2d};
use crate::parametric::{Curve, ParametricGains, ParametricTerms, parametric_law};
use crate::vehicle::{Unicycle, VehicleState};

/// Which course-rate law flies the parametric field.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ParametricLaw<T> {
    /// The paper's law with the field's exact Jacobian ([`parametric_law`]).
    Exact,
    /// Paparazzi's `gvf_parametric` 2-D law as its code computes it, for comparison
    /// ([`paparazzi_2d`]); the curve is evaluated at `β s w` as Paparazzi does.
    Paparazzi(Paparazzi<T>),
}

/// The state of a vehicle flying a parametric path: the vehicle and the virtual coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::Real + serde::Serialize",
        deserialize = "T: crate::Real + serde::Deserialize<'de>"
    ))
)]
pub struct ParametricState<T> {
    /// Position and heading.
    pub vehicle: VehicleState<T>,
    /// The virtual coordinate `w` (units of the curve's parameter).
    pub w: T,
}

impl<T: Real> ParametricState<T> {
    /// A state; rejects non-finite values.
    pub fn new(position: Vec2<T>, heading: T, w: T) -> Result<Self, GvfError> {
        Ok(Self {
            vehicle: VehicleState::new(position, heading)?,
            w: finite(w, "w0")?,
        })
    }
}

/// One evaluation of the parametric guidance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParametricEval<T> {
    /// The commanded turn rate, limited, rad/s.
    pub rate: T,
    /// The rate before the limit, rad/s.
    pub rate_unlimited: T,
    /// `ẇ`, units of `w` per s.
    pub w_dot: T,
    /// The law's terms (for [`ParametricLaw::Paparazzi`]: its `φ`, `ẇ` and rate, the other
    /// terms of the exact field at the same state).
    pub terms: ParametricTerms<T>,
    /// `|r| > r_max`: the command is the limit.
    pub saturated: bool,
}

/// The parametric guidance of one vehicle: a curve `C` in a moving target frame, its gains, and
/// what the law knows of the vehicle (airspeed `u`, wind `w`, turn-rate limit).
#[derive(Clone, Debug, PartialEq)]
pub struct ParametricGuidance<T, C> {
    curve: C,
    direction: T,
    target: TargetMotion<T>,
    gains: ParametricGains<T>,
    speed: T,
    wind: Vec2<T>,
    max_turn_rate: Option<T>,
    eps: T,
    law: ParametricLaw<T>,
}

impl<T: Real, C: Curve<T>> ParametricGuidance<T, C> {
    /// The exact law for `curve` in the frame of `target` with `gains`, for a vehicle of airspeed
    /// `speed` (m/s) in wind `wind` (m/s). Direction `s = +1`, no turn-rate limit,
    /// `ε = √(machine ε)`. Fails when `u ≤ ‖w − v_T‖` or on a non-finite value.
    pub fn new(
        curve: C,
        target: TargetMotion<T>,
        gains: ParametricGains<T>,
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
        let gains = ParametricGains::new(gains.k_x, gains.k_y, gains.k_p2, gains.delta)?;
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

    /// The same guidance flying `law`.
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
    pub fn gains(&self) -> &ParametricGains<T> {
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
    pub fn evaluate(&self, t: T, state: &ParametricState<T>) -> ParametricEval<T> {
        self.evaluate_with(t, state, &heading_vector(state.vehicle.heading))
    }

    /// [`evaluate`](Self::evaluate) given the heading vector `m = m(ψ)`.
    #[inline]
    fn evaluate_with(&self, t: T, state: &ParametricState<T>, m: &Vec2<T>) -> ParametricEval<T> {
        let frame = self.target.state_at(t);
        let mut terms = parametric_law(
            &self.curve,
            self.direction,
            &self.gains,
            &frame,
            &state.vehicle.position,
            m,
            state.w,
            self.speed,
            &self.wind,
            self.eps,
        );
        if let ParametricLaw::Paparazzi(pp) = self.law {
            let theta = pp.beta * pp.s * state.w;
            let f = self.curve.eval(theta);
            let out = paparazzi_2d(
                &pp,
                self.gains.k_x,
                self.gains.k_y,
                self.gains.k_p2,
                &f,
                &terms.p,
                &terms.m_pr,
                terms.m_pr.norm(),
            );
            terms.error = terms.p - f.point;
            terms.point = f.point;
            terms.w_dot = out.w_dot;
            terms.rate = out.heading_rate + frame.turn_rate;
        }
        let r_d = terms.rate;
        let (rate, saturated) = match self.max_turn_rate {
            Some(r_max) if r_d.abs() > r_max => (r_max.copysign(r_d), true),
            _ => (r_d, false),
        };
        ParametricEval {
            rate,
            rate_unlimited: r_d,
            w_dot: terms.w_dot,
            terms,
            saturated,
        }
    }

    /// One closed-loop step of length `dt` (s) from `(t, state)`: classical RK4 on
    /// `(η, ψ, w)` with `η̇ = u m(ψ) + w_true`, `ψ̇ = r`, `ẇ` from the law, the law evaluated at
    /// every stage (the target frame moving with time inside the step). Returns the next state
    /// and the evaluation at the start (for logging). The heading is wrapped into `[−π, π)`.
    pub fn step(
        &self,
        vehicle: &Unicycle<T>,
        t: T,
        dt: T,
        state: &ParametricState<T>,
    ) -> (ParametricState<T>, ParametricEval<T>) {
        let half = dt * lit(0.5);
        // The model (3), `η̇ = u m + w`, with the `m` the law was evaluated with (one `sincos` per
        // stage, not two).
        let stage = |tau: T, s: &ParametricState<T>| {
            let m = heading_vector(s.vehicle.heading);
            let ev = self.evaluate_with(tau, s, &m);
            ((m * vehicle.speed + vehicle.wind, ev.rate, ev.w_dot), ev)
        };
        let shift = |s: &ParametricState<T>, k: &(Vec2<T>, T, T), h: T| ParametricState {
            vehicle: VehicleState {
                position: s.vehicle.position + k.0 * h,
                heading: s.vehicle.heading + k.1 * h,
            },
            w: s.w + k.2 * h,
        };
        let (k1, start) = stage(t, state);
        let s2 = shift(state, &k1, half);
        let (k2, _) = stage(t + half, &s2);
        let s3 = shift(state, &k2, half);
        let (k3, _) = stage(t + half, &s3);
        let s4 = shift(state, &k3, dt);
        let (k4, _) = stage(t + dt, &s4);
        let two = lit::<T>(2.0);
        let sixth = dt / lit(6.0);
        let next = ParametricState {
            vehicle: VehicleState {
                position: state.vehicle.position + (k1.0 + k2.0 * two + k3.0 * two + k4.0) * sixth,
                heading: wrap_angle(
                    state.vehicle.heading + (k1.1 + k2.1 * two + k3.1 * two + k4.1) * sixth,
                ),
            },
            w: state.w + (k1.2 + k2.2 * two + k3.2 * two + k4.2) * sixth,
        };
        (next, start)
    }

    /// The `w` of the curve point nearest to `p` (m, target frame) among `samples + 1` evenly
    /// spaced values in `[from, to]`: a start for the virtual coordinate with `φ` orthogonal to
    /// `f′` up to the sampling step, away from the points where the horizontal field vanishes
    /// (docs/parametric.md, "Where the horizontal field vanishes").
    pub fn nearest_w(&self, p: &Vec2<T>, from: T, to: T, samples: u32) -> T {
        nearest_w(&self.curve, p, from, to, samples)
    }
}

/// See [`ParametricGuidance::nearest_w`].
pub fn nearest_w<T: Real, C: Curve<T> + ?Sized>(
    curve: &C,
    p: &Vec2<T>,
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
