//! NPFG, the nonlinear path-following guidance with excess-wind handling.
//!
//! From T. Stastny, R. Siegwart, "On flying backwards: preventing run-away of small,
//! low-speed, fixed-wing UAVs in strong winds", IROS 2019 (arXiv 1908.01381). The reference
//! implementation read is PX4 `src/lib/npfg/npfg.cpp` at commit
//! 0b40586803a5c2a10aec181b73b812455619c594 (`evaluate`, `adaptPeriod`, `refAirVelocity`,
//! `lateralAccelFF`, `navigateLoiter`). The vehicle here flies one airspeed, so the nominal
//! and the maximum airspeed are both `u` and the minimum-ground-speed and track-keeping
//! increments (which raise the airspeed) have nothing to act on: the reference air velocity
//! is the wind triangle's where the bearing is feasible, else the least-drift mitigation.
//! One difference from the C++: the track-error bound uses this tick's adapted period (PX4's
//! `evaluate` uses the previous tick's time constant).

use super::{Command, Sensed, Track, clamp, unit_or};
use crate::GvfError;
use crate::error::positive;
use crate::math::{Real, Vec2, cross, lit, perp};

/// NPFG's parameters, PX4's `NPFG_*` with their defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        deny_unknown_fields,
        default,
        bound(deserialize = "T: Real + serde::Deserialize<'de>")
    )
)]
pub struct Npfg<T> {
    /// `T`, the nominal period, s (`NPFG_PERIOD`, 10).
    pub period: T,
    /// `ζ`, the damping ratio (`NPFG_DAMPING`, 0.7).
    pub damping: T,
    /// `τ_φ`, the roll time constant the period's lower bound protects, s (`NPFG_ROLL_TC`,
    /// 0.5).
    pub roll_time_constant: T,
    /// The airspeed buffer over which the bearing's feasibility ramps from 0 to 1, m/s
    /// (`NPFG_ASPD_BUF`, 1.5).
    pub airspeed_buffer: T,
    /// The factor on the period's lower bound (`NPFG_PERIOD_SF`, 1.5).
    pub period_safety_factor: T,
    /// Lower-bound the period for stability (`NPFG_LB_PERIOD`, on).
    pub lower_bound_period: bool,
    /// Upper-bound the period for track keeping on curved paths (`NPFG_UB_PERIOD`, on).
    pub upper_bound_period: bool,
}

impl<T: Real> Default for Npfg<T> {
    /// PX4's defaults: `period = 10`, `damping = 0.7`, `roll_time_constant = 0.5`,
    /// `airspeed_buffer = 1.5`, `period_safety_factor = 1.5`, both period bounds on.
    fn default() -> Self {
        Self {
            period: lit(10.0),
            damping: lit(0.7),
            roll_time_constant: lit(0.5),
            airspeed_buffer: lit(1.5),
            period_safety_factor: lit(1.5),
            lower_bound_period: true,
            upper_bound_period: true,
        }
    }
}

/// Below this, a speed or a rate counts as zero (PX4's `EPSILON`).
const EPSILON: f64 = 1.0e-4;
/// The least radius the curvature feed-forward assumes, m (PX4's `MIN_RADIUS`).
const MIN_RADIUS: f64 = 0.5;

impl<T: Real> Npfg<T> {
    /// Validated parameters: every number `> 0`.
    pub fn new(
        period: T,
        damping: T,
        roll_time_constant: T,
        airspeed_buffer: T,
        period_safety_factor: T,
    ) -> Result<Self, GvfError> {
        Ok(Self {
            period: positive(period, "period")?,
            damping: positive(damping, "damping")?,
            roll_time_constant: positive(roll_time_constant, "roll_time_constant")?,
            airspeed_buffer: positive(airspeed_buffer, "airspeed_buffer")?,
            period_safety_factor: positive(period_safety_factor, "period_safety_factor")?,
            ..Self::default()
        })
    }

    /// The law at `s` on `track`. With the unit tangent `t`, the signed track error `e`
    /// (positive on the side of `E t`) and the curvature `κ` at the closest point:
    ///
    /// ```text
    /// e_b = V_g T ζ  (V_g > 1)             track-error bound
    /// θ_l = π/2 (clamp(|e| / e_b, 0, 1) − 1)²                look-ahead angle
    /// b   = cos θ_l (−sign(e) E t) + sin θ_l t               bearing
    /// v_a,ref = (√(u² − (w × b)²)) b + (w × b) E b   where the bearing is feasible,
    ///           u (√(‖w‖² − u²) b − w) / ‖…‖          else (the least drift)
    /// a   = (4π ζ / T) (v_a × v_a,ref) / ‖v_a,ref‖ + F F_t sin² θ_l a_ff,   r = a / u
    /// ```
    ///
    /// `F`, `F_t` are the bearing's and the track's feasibility, `a_ff` the curvature
    /// feed-forward, and `T` the period adapted to its bounds.
    pub fn command(&self, track: &Track<T>, s: &Sensed<T>) -> Command<T> {
        let (tangent, e, kappa) = match *track {
            Track::Line { point, tangent } => {
                (tangent, cross(&tangent, &(s.position - point)), T::zero())
            }
            Track::Orbit {
                center,
                radius,
                direction,
            } => {
                let radius = radius.max(lit(MIN_RADIUS));
                let rel = s.position - center;
                let fallback =
                    unit_or(&s.ground_velocity, lit(0.1), Vec2::new(T::one(), T::zero()));
                let out = unit_or(&rel, lit(0.1), fallback);
                (
                    perp(&out) * direction,
                    -direction * (rel.norm() - radius),
                    direction / radius,
                )
            }
        };
        let vg = s.ground_velocity;
        let w = s.wind;
        let gs = vg.norm();
        let air = vg - w;
        let va = air.norm();
        let ws = w.norm();
        let te = e.abs();
        let (w_x_t, w_d_t) = (cross(&w, &tangent), w.dot(&tangent));
        let feas_track = self.feasibility(w_x_t, w_d_t, va, ws);
        let period = self.adapt_period(gs, va, ws, te, kappa, feas_track);
        let p_gain = lit::<T>(4.0) * T::pi() * self.damping / period;
        let bound = track_error_bound(gs, period * self.damping);
        let look_ahead = look_ahead_angle(clamp(te / bound, T::zero(), T::one()));
        let side = if e < T::zero() { -T::one() } else { T::one() };
        let (sin_l, cos_l) = look_ahead.sincos();
        let bearing = perp(&tangent) * (-side * cos_l) + tangent * sin_l;
        let proximity = sin_l * sin_l;
        let (w_x_b, w_d_b) = (cross(&w, &bearing), w.dot(&bearing));
        let feas = self.feasibility(w_x_b, w_d_b, va, ws);
        let u = s.airspeed;
        let air_ref = if w_x_b.abs() < u && (w_d_b > T::zero() || ws < u) {
            let along = (u * u - w_x_b * w_x_b).max(T::zero()).sqrt();
            bearing * along + perp(&bearing) * w_x_b
        } else {
            let v = bearing * (ws * ws - u * u).max(T::zero()).sqrt() - w;
            v / v.norm() * u
        };
        let dot = air.dot(&air_ref);
        let cr = cross(&air, &air_ref);
        let a_fb = if dot < T::zero() {
            p_gain * if cr < T::zero() { -va } else { va }
        } else {
            p_gain * cr / air_ref.norm()
        };
        // Curvature feed-forward, at the closest point as if on track.
        let kappa_here = kappa / (T::one() - kappa * e).max(kappa * lit(MIN_RADIUS));
        let along_ground = vg.dot(&tangent).max(T::zero());
        let air_along = (va * va - w_x_t * w_x_t).max(T::zero()).sqrt();
        let ratio = T::one() + w_d_t / air_along.max(lit(EPSILON));
        let a_ff = va * ratio * kappa_here * along_ground;
        let accel = a_fb + feas * feas_track * proximity * a_ff;
        Command {
            rate: accel / u,
            bearing,
        }
    }

    /// The bearing's feasibility in `[0, 1]`: `sin²(π/2 clamp((V_a − |w × b|) / buffer, 0, 1))`,
    /// with `‖w‖` for `|w × b|` when the wind has a head component (`w · b < 0`).
    fn feasibility(&self, w_x_b: T, w_d_b: T, va: T, ws: T) -> T {
        let cross_wind = if w_d_b < T::zero() { ws } else { w_x_b.abs() };
        let x = (T::frac_pi_2()
            * clamp(
                (va - cross_wind) / self.airspeed_buffer,
                T::zero(),
                T::one(),
            ))
        .sin();
        x * x
    }

    /// The period between its stability lower bound and its track-keeping upper bound.
    fn adapt_period(&self, gs: T, va: T, ws: T, te: T, kappa: T, feas_track: T) -> T {
        let eps = lit::<T>(EPSILON);
        let mut period = self.period;
        if !self.lower_bound_period {
            return period;
        }
        let air_turn_rate = (kappa * va).abs();
        let wind_factor = if ws > va || va < eps {
            lit(2.0)
        } else {
            lit::<T>(2.0) * (T::one() - (T::one() - (ws / va).min(T::one())).sqrt())
        };
        let pi = T::pi();
        let zeta = self.damping;
        let plain = pi * self.roll_time_constant / zeta;
        let lower = if air_turn_rate * wind_factor < eps || zeta < lit(0.5) {
            plain
        } else {
            let curved = lit::<T>(4.0) * pi * self.roll_time_constant * zeta;
            curved * feas_track + (T::one() - feas_track) * plain
        };
        period = (lower * self.period_safety_factor).max(period);
        if self.upper_bound_period && air_turn_rate * wind_factor > eps {
            let upper = lit::<T>(4.0) * pi * zeta / (air_turn_rate * wind_factor * feas_track);
            if upper.is_finite() && period > upper {
                let adapted = (lower * self.period_safety_factor).max(upper);
                let bound = track_error_bound(gs, period * zeta);
                let la = look_ahead_angle(clamp(te / bound, T::zero(), T::one()));
                let proximity = la.sin() * la.sin();
                period = adapted * proximity + (T::one() - proximity) * period;
            }
        }
        period
    }
}

/// `e_b = V_g τ`, or `τ (V_g² + 1) / 2` below 1 m/s (no division by a vanishing bound).
fn track_error_bound<T: Real>(gs: T, time_constant: T) -> T {
    if gs > T::one() {
        gs * time_constant
    } else {
        lit::<T>(0.5) * time_constant * (gs * gs + T::one())
    }
}

/// `θ_l = π/2 (ê − 1)²` for the normalised track error `ê ∈ [0, 1]`.
fn look_ahead_angle<T: Real>(normalized: T) -> T {
    let x = normalized - T::one();
    T::frac_pi_2() * x * x
}
