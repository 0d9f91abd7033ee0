//! The singularity-free parametric field in `(x, y, z, w)` (Yao et al., T-RO 2021, `n = 3`):
//! the horizontal course-rate law from its exact Jacobian and a climb-rate command
//! (docs/parametric.md, "3-D").

use crate::frame::FrameState;
use crate::math::{Real, Vec2};
use crate::parametric::law::Horizontal;
use crate::parametric::relative::Relative;
use crate::parametric::{Curve3, ParametricGains, ParametricTerms};

/// The gains of the 3-D field: the horizontal ones (`k_x`, `k_y`, `k_p2`, `δ`), `k_z` and the
/// climb gain `k_climb`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::Real + serde::Serialize",
        deserialize = "T: crate::Real + serde::Deserialize<'de>"
    ))
)]
pub struct ParametricGains3<T> {
    /// `k_x`, `k_y` (units of `w` per m), `k_p2` (1/s) and `δ`, as in the plane.
    pub horizontal: ParametricGains<T>,
    /// `k_z > 0`: convergence gain of `φ_3 = z − f_3(w)`, units of `w` per m (the paper's `k_3`).
    pub k_z: T,
    /// `k_climb > 0`: the climb command is `k_climb` times the field's vertical rate
    /// (dimensionless; Paparazzi's `k_climb`; 1 flies the field).
    pub k_climb: T,
}

impl<T: Real> ParametricGains3<T> {
    /// The horizontal gains, `k_z` (units of `w` per m, `> 0`) and `k_climb` (`> 0`).
    pub fn new(
        horizontal: ParametricGains<T>,
        k_z: T,
        k_climb: T,
    ) -> Result<Self, crate::GvfError> {
        use crate::error::positive;
        let h = horizontal;
        Ok(Self {
            horizontal: ParametricGains::new(h.k_x, h.k_y, h.k_p2, h.delta)?,
            k_z: positive(k_z, "k_z")?,
            k_climb: positive(k_climb, "k_climb")?,
        })
    }
}

/// What the 3-D parametric law gives at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParametricTerms3<T> {
    /// The horizontal terms, as [`parametric_law`](crate::parametric::parametric_law) defines
    /// them, with `point = f_xy(w)`, `error = φ_xy` and `χ_w` the 3-D field's (below).
    pub horizontal: ParametricTerms<T>,
    /// `f_3(w)`, the altitude of the curve point, m.
    pub z_point: T,
    /// `φ_3 = z − f_3(w)`, m.
    pub z_error: T,
    /// `χ_z = s f_3′ − k_z φ_3`, the field's vertical part (m per unit of `w`).
    pub chi_z: T,
    /// The commanded climb rate `k_climb ‖m_pr‖ χ_z / h` before any limit, m/s (up positive).
    pub climb_rate: T,
}

/// The 3-D parametric law for curve `f` travelled in direction `s = ±1` with virtual coordinate
/// `w`, the vehicle at `η` (m, world) and altitude `z` (m):
///
/// ```text
/// φ     = [p − f_xy(w),  z − f_3(w)]                            (φ_i = x_i − f_i(w))
/// χ     = s [f′, 1] − Σ k_i φ_i ∇φ_i,   ∇φ_i = [e_i, −f_i′]       (in ℝ⁴)
///       = [s f′_xy − K φ_xy,  s f_3′ − k_z φ_3,  s + Σ_i k_i φ_i f_i′]
///       = [χ_xy, χ_z, χ_w]
/// h     = max(‖χ_xy‖, δ ‖f′_xy‖)
/// ẇ     = ‖m_pr‖ χ_w / h
/// ż_c   = k_climb ‖m_pr‖ χ_z / h                                  (Paparazzi's k_climb V X_z / ‖X_xy‖)
/// χ̇_xy  = −K m_pr + (s f″_xy + K f′_xy) ẇ                          (the exact Jacobian; no z)
/// r     = (19) with ψ̇_d = (χ_xy × χ̇_xy) / h²
/// ```
///
/// `χ` never vanishes (the wedge `[f′, 1]` has `w`-component 1 and is orthogonal to the three
/// gradients), but `χ_xy` does, at `φ_xy = s K⁻¹ f′_xy` whatever `z`: there the floor
/// `h ≥ δ ‖f′_xy‖` bounds `ẇ`, `ψ̇_d` and the climb, and `singular` is raised. The target frame
/// moves and turns in the plane only; `z` is the altitude in every frame. The sign of the wedge
/// is chosen so that `s = +1` travels toward increasing `w`, as in the plane (the paper's
/// `∧` carries `(−1)^n`, which Paparazzi's 3-D code keeps: its `s = +1` is `s = −1` here).
// The law's inputs, one each.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn parametric_law_3d<T: Real, C: Curve3<T> + ?Sized>(
    curve: &C,
    s: T,
    gains: &ParametricGains3<T>,
    frame: &FrameState<T>,
    eta: &Vec2<T>,
    z: T,
    heading: &Vec2<T>,
    w: T,
    speed: T,
    wind: &Vec2<T>,
    eps: T,
) -> ParametricTerms3<T> {
    let g = &gains.horizontal;
    let rel = Relative::new(frame, eta, heading, speed, wind, eps);
    let c3 = curve.eval(w);
    let c = c3.horizontal();
    let k = Vec2::new(g.k_x, g.k_y);
    let error = rel.p - c.point;
    let k_phi = k.component_mul(&error);
    let z_error = z - c3.point.z;
    let kz_phi = gains.k_z * z_error;
    let chi_w = s + k_phi.dot(&c.tangent) + kz_phi * c3.tangent.z;
    let chi_z = s * c3.tangent.z - kz_phi;
    let hz = Horizontal::new(&c, s, &k, &k_phi, chi_w, g.delta, &rel.m_pr, eps);
    let climb_rate = if hz.h > T::zero() {
        gains.k_climb * hz.speed_rel * chi_z / hz.h
    } else {
        T::zero()
    };
    ParametricTerms3 {
        horizontal: hz.terms(&rel, &c, error, chi_w, g.k_p2, frame.turn_rate),
        z_point: c3.point.z,
        z_error,
        chi_z,
        climb_rate,
    }
}
