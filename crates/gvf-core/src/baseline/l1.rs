//! L1 / nonlinear guidance logic (NLGL).
//!
//! From S. Park, J. Deyst, J. P. How, "A new nonlinear guidance logic for trajectory
//! tracking", AIAA GNC 2004 (AIAA-2004-4900), in the form ArduPilot flies it: the reference
//! implementation read is ArduPilot `libraries/AP_L1_Control/AP_L1_Control.cpp` at commit
//! 002d3f08f63dbab209b7afd9c8098a9550f471e3 (`update_waypoint`, `update_loiter`), rewritten here
//! in the counter-clockwise-positive frame of `guidance-math.md` (ArduPilot's NED frame turns
//! right for a positive command, so every angle and cross product changes sign). Left out:
//! the segment end points (a [`Track::Line`] is infinite), `_prevent_indecision` (a hysteresis
//! on the sign of `η` near ±π, which needs the previous tick) and the loiter radius's altitude
//! scaling.

use super::{Command, Sensed, Track, clamp, rotate, unit_or};
use crate::GvfError;
use crate::error::{non_negative, positive};
use crate::math::{Real, cross, heading_vector, lit, perp};

/// The L1 law's parameters, ArduPilot's `NAVL1_*` with their defaults.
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
pub struct L1<T> {
    /// `T`, the period of the tracking loop, s (`NAVL1_PERIOD`, 20).
    pub period: T,
    /// `ζ`, its damping ratio (`NAVL1_DAMPING`, 0.75).
    pub damping: T,
    /// `k_i`, the cross-track integrator gain, 1/s (`NAVL1_XTRACK_I`, 0.02; 0 turns it off).
    pub xtrack_i: T,
}

impl<T: Real> Default for L1<T> {
    /// ArduPilot's defaults: `period = 20`, `damping = 0.75`, `xtrack_i = 0.02`.
    fn default() -> Self {
        Self {
            period: lit(20.0),
            damping: lit(0.75),
            xtrack_i: lit(0.02),
        }
    }
}

/// One evaluation of [`L1`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct L1Command<T> {
    /// The turn rate and bearing.
    pub command: Command<T>,
    /// The lateral acceleration `a`, m/s² (positive to the left).
    pub accel: T,
    /// `η₁ = asin(clamp(e / L1, ±sin 45°))` on a line (what the integrator integrates); 0 on an
    /// orbit.
    pub nu1: T,
}

impl<T: Real> L1<T> {
    /// Validated parameters: `period > 0`, `damping > 0`, `xtrack_i ≥ 0`.
    pub fn new(period: T, damping: T, xtrack_i: T) -> Result<Self, GvfError> {
        Ok(Self {
            period: positive(period, "period")?,
            damping: positive(damping, "damping")?,
            xtrack_i: non_negative(xtrack_i, "xtrack_i")?,
        })
    }

    /// The look-ahead distance `L1 = ζ T V / π` at ground speed `v` (m/s), m.
    pub fn distance(&self, v: T) -> T {
        self.damping * self.period * v / T::pi()
    }

    /// The law at `s` on `track`, with the integrator's state `integral` (rad, 0 at the start):
    ///
    /// ```text
    /// line:   η = ∠(v_g → t) − (η₁ + i),   η₁ = asin(clamp(e / L1, ±sin 45°)),  e = t × (η − p₀)
    /// orbit:  capture η = ∠(v_g → c − η) toward the centre, else the PD + centripetal loiter
    ///         a = λ (ω² (d − R) + 2 ζ ω ḋ + v_t² / max(R/2, d))  with ω = 2π / T
    /// a = 4 ζ² V² sin(clamp(η, ±π/2)) / L1,   r = a / V   (V the ground speed)
    /// ```
    ///
    /// The orbit flies the capture law while outside the circle and its command turns less
    /// toward the loiter direction than the loiter law's (ArduPilot's seamless switch).
    pub fn command(&self, track: &Track<T>, s: &Sensed<T>, integral: T) -> L1Command<T> {
        let k = lit::<T>(4.0) * self.damping * self.damping;
        let half_pi = T::frac_pi_2();
        match *track {
            Track::Line { point, tangent } => {
                let min = lit::<T>(0.1);
                let mut vg = s.ground_velocity;
                let mut v = vg.norm();
                if v < min {
                    // ArduPilot: a small ground velocity along the heading.
                    v = min;
                    vg = heading_vector(s.heading) * min;
                }
                let l1 = self.distance(v);
                let e = cross(&tangent, &(s.position - point));
                let nu2 = cross(&vg, &tangent).atan2(vg.dot(&tangent));
                let sin_limit = lit::<T>(core::f64::consts::FRAC_1_SQRT_2);
                let nu1 = clamp(e / l1.max(min), -sin_limit, sin_limit).asin();
                let eta = clamp(nu2 - (nu1 + integral), -half_pi, half_pi);
                let accel = k * v * v / l1 * eta.sin();
                L1Command {
                    command: Command {
                        rate: accel / v,
                        bearing: rotate(&tangent, -(nu1 + integral)),
                    },
                    accel,
                    nu1,
                }
            }
            Track::Orbit {
                center,
                radius,
                direction,
            } => {
                let vg = s.ground_velocity;
                let v = vg.norm().max(T::one());
                let l1 = self.distance(v);
                let rel = s.position - center;
                let d = rel.norm();
                let fallback = unit_or(&vg, lit(0.1), heading_vector(s.heading));
                let out = unit_or(&rel, lit(0.1), fallback);
                let eta = cross(&vg, &(-out)).atan2(-vg.dot(&out));
                let a_capture = k * v * v / l1 * clamp(eta, -half_pi, half_pi).sin();
                let omega = T::two_pi() / self.period;
                let (kx, kv) = (omega * omega, lit::<T>(2.0) * self.damping * omega);
                let radial = vg.dot(&out);
                let e = d - radius;
                let mut pd = e * kx + radial * kv;
                let tangential = direction * cross(&out, &vg);
                if radial > T::zero() && tangential < T::zero() {
                    // Flying outward the wrong way round: never turn away from the circle.
                    pd = pd.max(T::zero());
                }
                let centripetal = tangential * tangential / (radius * lit(0.5)).max(radius + e);
                let a_loiter = direction * (pd + centripetal);
                let capture = e > T::zero() && direction * a_capture < direction * a_loiter;
                let (accel, bearing) = if capture {
                    (a_capture, -out)
                } else {
                    (a_loiter, perp(&out) * direction)
                };
                L1Command {
                    command: Command {
                        rate: accel / v,
                        bearing,
                    },
                    accel,
                    nu1: T::zero(),
                }
            }
        }
    }

    /// The integrator after a tick of `dt` (s) that gave `c`: `i + k_i η₁ dt` while
    /// `|η₁| < 5°` (ArduPilot integrates only near the line), clamped to `±0.1` rad; 0 when
    /// `xtrack_i = 0`.
    pub fn integrate(&self, integral: T, c: &L1Command<T>, dt: T) -> T {
        if self.xtrack_i <= T::zero() {
            return T::zero();
        }
        if c.nu1.abs() < lit::<T>(5.0_f64.to_radians()) {
            let limit = lit::<T>(0.1);
            clamp(integral + c.nu1 * self.xtrack_i * dt, -limit, limit)
        } else {
            integral
        }
    }
}
