//! Nelson's vector field for straight lines and orbits.
//!
//! From D. R. Nelson, D. B. Barber, T. W. McLain, R. W. Beard, "Vector field path following
//! for miniature air vehicles", IEEE Trans. Robotics 23(3), 2007, in the course-command form of
//! R. W. Beard, T. W. McLain, "Small Unmanned Aircraft", Princeton 2012, ch. 10 (eqs. 10.8 and
//! 10.14 for the desired course, Sec. 10.2's sliding-mode law for the course rate). No
//! autopilot implementation was read for it. The course rate is commanded as the turn rate
//! (Nelson's kinematic model `χ̇ = ω`; in wind the course rate differs from the heading rate
//! and the sliding term absorbs the difference).

use super::{Command, Sensed, Track, clamp, unit_or};
use crate::GvfError;
use crate::error::positive;
use crate::math::{Real, Vec2, cross, heading_vector, lit, wrap_angle};

/// The field's parameters.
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
pub struct Nelson<T> {
    /// `χ_∞ ∈ (0, π/2]`, the approach angle far from a line, rad (π/2).
    pub chi_inf: T,
    /// `k`, how sharply the line's field turns toward it, 1/m (0.05).
    pub k_line: T,
    /// `k_orbit`, the same for an orbit, a pure number (`(d − R) / R` is scaled by it) (2).
    pub k_orbit: T,
    /// `κ`, the sliding-mode gain on the course error, rad/s (0.5).
    pub kappa: T,
    /// `ε`, the width of the sliding law's boundary layer, rad (0.5).
    pub epsilon: T,
}

impl<T: Real> Default for Nelson<T> {
    /// `χ_∞ = π/2`, `k_line = 0.05`, `k_orbit = 2`, `κ = 0.5`, `ε = 0.5`.
    fn default() -> Self {
        Self {
            chi_inf: T::frac_pi_2(),
            k_line: lit(0.05),
            k_orbit: lit(2.0),
            kappa: lit(0.5),
            epsilon: lit(0.5),
        }
    }
}

impl<T: Real> Nelson<T> {
    /// Validated parameters: every number `> 0`, `χ_∞ ≤ π/2` (where Nelson's proof holds).
    pub fn new(chi_inf: T, k_line: T, k_orbit: T, kappa: T, epsilon: T) -> Result<Self, GvfError> {
        let chi_inf = positive(chi_inf, "chi_inf")?;
        if chi_inf > T::frac_pi_2() {
            return Err(GvfError::AboveRightAngle("chi_inf"));
        }
        Ok(Self {
            chi_inf,
            k_line: positive(k_line, "k_line")?,
            k_orbit: positive(k_orbit, "k_orbit")?,
            kappa: positive(kappa, "kappa")?,
            epsilon: positive(epsilon, "epsilon")?,
        })
    }

    /// The law at `s` on `track`, with the course `χ = ∠ v_g`:
    ///
    /// ```text
    /// line:   χ_d = χ_q − χ_∞ (2/π) atan(k e),   e = t × (η − p₀)
    /// orbit:  χ_d = γ + λ (π/2 + atan(k_orbit (d − R) / R)),   γ = ∠(η − c)
    /// r = χ̇_d − κ sat((χ − χ_d) / ε)
    /// ```
    ///
    /// `χ̇_d` is the field's rate along the ground velocity (`ė = t × v_g` on a line,
    /// `ḋ`, `γ̇` on an orbit) and `sat` clamps to `[−1, 1]`.
    pub fn command(&self, track: &Track<T>, s: &Sensed<T>) -> Command<T> {
        let vg = s.ground_velocity;
        let two_over_pi = lit::<T>(2.0) / T::pi();
        let (chi_d, chi_d_dot) = match *track {
            Track::Line { point, tangent } => {
                let e = cross(&tangent, &(s.position - point));
                let e_dot = cross(&tangent, &vg);
                let ke = self.k_line * e;
                let chi_q = tangent.y.atan2(tangent.x);
                (
                    chi_q - self.chi_inf * two_over_pi * ke.atan(),
                    -self.chi_inf * two_over_pi * self.k_line / (T::one() + ke * ke) * e_dot,
                )
            }
            Track::Orbit {
                center,
                radius,
                direction,
            } => {
                let rel = s.position - center;
                let d = rel.norm();
                let out = unit_or(&rel, lit(1e-9), Vec2::new(T::one(), T::zero()));
                let gamma = out.y.atan2(out.x);
                let gamma_dot = cross(&out, &vg) / d.max(lit(1e-9));
                let x = self.k_orbit * (d - radius) / radius;
                let d_dot = out.dot(&vg);
                (
                    gamma + direction * (T::frac_pi_2() + x.atan()),
                    gamma_dot + direction * self.k_orbit / radius / (T::one() + x * x) * d_dot,
                )
            }
        };
        let chi = if vg.norm() > T::zero() {
            vg.y.atan2(vg.x)
        } else {
            s.heading
        };
        let error = wrap_angle(chi - chi_d);
        let sat = clamp(error / self.epsilon, -T::one(), T::one());
        Command {
            rate: chi_d_dot - self.kappa * sat,
            bearing: heading_vector(chi_d),
        }
    }
}
