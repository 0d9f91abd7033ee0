//! Paparazzi's `gvf_parametric` 2-D and 3-D laws as its code computes them: a compatibility
//! option, for comparing flights and for measuring what its laws leave out (docs/parametric.md,
//! "Paparazzi's law" and "Paparazzi's 3-D law").

use crate::GvfError;
use crate::error::positive;
use crate::math::{Real, Vec2, Vec3};
use crate::parametric::{CurveEval, CurveEval3};
use nalgebra::{Matrix2, Matrix2x3, Matrix2x4, Matrix3, Matrix4, Vector4};

/// Paparazzi's scaling parameters: `L` (its default 0.1), `β` (0.01) and the direction `s`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Paparazzi<T> {
    /// `L > 0`, the scale of its error signals `φ_i = L (x_i − f_i)` (1/m).
    pub l: T,
    /// `β > 0`, the scale of `w`: the curve is evaluated at `θ = β s w`.
    pub beta: T,
    /// `s = ±1`.
    pub s: T,
}

impl<T: Real> Paparazzi<T> {
    /// The parameters `L > 0`, `β > 0`, `s = ±1` (as `1.0` or `−1.0`).
    pub fn new(l: T, beta: T, s: T) -> Result<Self, GvfError> {
        if s != T::one() && s != -T::one() {
            return Err(GvfError::Direction);
        }
        Ok(Self {
            l: positive(l, "l")?,
            beta: positive(beta, "beta")?,
            s,
        })
    }
}

/// What Paparazzi's 2-D law outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaparazziOutput<T> {
    /// Its `heading_rate`, rad/s, counter-clockwise positive (its roll setpoint is
    /// `−k_roll atan(heading_rate V / g)`, Paparazzi's roll being positive to the right).
    pub heading_rate: T,
    /// Its `ẇ = V X_3 / ‖X_xy‖`, units of `w` per s.
    pub w_dot: T,
    /// Its `(φ_1, φ_2) = L (p − f)`.
    pub phi: Vec2<T>,
}

/// Paparazzi's `gvf_parametric_control_2D` at position `p` (m, x east, y north) and ground
/// velocity `v` (m/s), with `speed` its (averaged) ground speed for `ẇ` (m/s), gains `k_x, k_y`
/// and `k_ψ`, and `f` the curve and its derivatives in `θ = β s w` (not in `w`):
///
/// ```text
/// φ_i = L (x_i − f_i)
/// X   = L [L β f_1′ − k_x φ_1,  L β f_2′ − k_y φ_2,  L + β (k_x φ_1 f_1′ + k_y φ_2 f_2′)]
/// J   = L [[−k_x L, 0, 0],
///          [0, −k_y L, 0],
///          [β L (β f_1″ + k_x f_1′),  β L (β f_2″ + k_y f_2′),
///           β² (k_x (φ_1 f_1″ − L f_1′²) + k_y (φ_2 f_2″ − L f_2′²))]]
/// ẇ   = V X_3 / ‖X_xy‖
/// r   = −Xᵀ G′ (I − X̂ X̂ᵀ) J [v, ẇ] / (Xᵀ G X) − k_ψ hᵀ F′ X / √(Xᵀ G X)
/// ```
///
/// with `β` standing for `β s` as in its code, `h = [sin χ, cos χ]` for the course `χ` from
/// north, `G = diag(1, 1, 0)`, `F′ = [[0, −1, 0], [1, 0, 0]]`, `G′` the same with a zero third
/// row. The Jacobian's `∂χ_xy/∂w` entries stand in its bottom row and the `w` column above the
/// diagonal is zero, so its `r` lacks the curvature feed-forward of the exact law; `ẇ` and the
/// rate are unbounded where `X_xy → 0`. Computed with the same matrix products in the same
/// order as its code (in `T` rather than its `f32`).
// Paparazzi's inputs, one each.
#[allow(clippy::too_many_arguments)]
#[allow(clippy::many_single_char_names)]
pub fn paparazzi_2d<T: Real>(
    params: &Paparazzi<T>,
    k_x: T,
    k_y: T,
    k_psi: T,
    f: &CurveEval<T>,
    p: &Vec2<T>,
    v: &Vec2<T>,
    speed: T,
) -> PaparazziOutput<T> {
    let l = params.l;
    let beta = params.beta * params.s;
    let (f1, f2) = (f.point.x, f.point.y);
    let (f1d, f2d) = (f.tangent.x, f.tangent.y);
    let (f1dd, f2dd) = (f.second.x, f.second.y);
    let phi1 = l * (p.x - f1);
    let phi2 = l * (p.y - f2);

    let x = Vec3::new(
        l * beta * f1d - k_x * phi1,
        l * beta * f2d - k_y * phi2,
        l + beta * (k_x * phi1 * f1d + k_y * phi2 * f2d),
    ) * l;
    let mut j = Matrix3::zeros();
    j[(0, 0)] = -k_x * l;
    j[(1, 1)] = -k_y * l;
    j[(2, 0)] = (beta * l) * (beta * f1dd + k_x * f1d);
    j[(2, 1)] = (beta * l) * (beta * f2dd + k_y * f2d);
    j[(2, 2)] =
        beta * beta * (k_x * (phi1 * f1dd - l * f1d * f1d) + k_y * (phi2 * f2dd - l * f2d * f2d));
    j *= l;

    let w_dot = (speed * x[2]) / (x[0] * x[0] + x[1] * x[1]).sqrt();
    let xi_dot = Vec3::new(v.x, v.y, w_dot);
    let (o, z) = (T::one(), T::zero());
    let g = Matrix3::new(o, z, z, z, o, z, z, z, z);
    let fp = Matrix2x3::new(z, -o, z, o, z, z);
    let gp = Matrix3::new(z, -o, z, o, z, z, z, z, z);
    let course = v.x.atan2(v.y);
    let h = Vec2::new(course.sin(), course.cos());
    let xt = x.transpose();
    let xh = x / x.norm();
    let aux = (h.transpose() * fp * x)[0];
    let xgx = (xt * g * x)[0];
    let proj = Matrix3::identity() - xh * xh.transpose();
    let heading_rate =
        -T::one() / xgx * (xt * gp * proj * j * xi_dot)[0] - (k_psi * aux / xgx.sqrt());
    PaparazziOutput {
        heading_rate,
        w_dot,
        phi: Vec2::new(phi1, phi2),
    }
}

/// What Paparazzi's 3-D law outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaparazziOutput3<T> {
    /// Its `heading_rate`, rad/s, counter-clockwise positive.
    pub heading_rate: T,
    /// Its `ẇ = V X_4 / ‖X_xy‖`, units of `w` per s.
    pub w_dot: T,
    /// Its `climbing_rate = V X_3 / ‖X_xy‖`, m/s; its climb setpoint is `k_climb` times it.
    pub climb_rate: T,
    /// Its `(φ_1, φ_2, φ_3) = L (p − f)`.
    pub phi: Vec3<T>,
}

/// Paparazzi's `gvf_parametric_control_3D` at position `p` (m, x east, y north, z up) and
/// ground velocity `v` (m/s), with `speed` its ground speed `V` (m/s), gains `k_x, k_y, k_z` and
/// `k_ψ`, and `f` the curve and its derivatives in `θ = β s w`:
///
/// ```text
/// φ_i = L (x_i − f_i)
/// X   = L [−L² β f′ − K φ,  −L² + β Σ k_i φ_i f_i′]
/// J   = L [[−L K,                       −β L (β L f″ − K f′)],
///          [β L (K f′)ᵀ,  β² Σ k_i (φ_i f_i″ − L f_i′²)]]
/// ẇ   = V X_4 / ‖X_xy‖,     climb = V X_3 / ‖X_xy‖
/// r   = −Xᵀ G′ (I − X̂ X̂ᵀ) J [v, ẇ] / (Xᵀ G X) − k_ψ hᵀ F′ X / √(Xᵀ G X)
/// ```
///
/// (`K = diag(k_x, k_y, k_z)`, `β` standing for `β s`, `G = Fᵀ F`, `F′ = E F`, `G′ = Fᵀ E F` with
/// `F = [I₂ 0]`, `h = [sin χ, cos χ]` for the course `χ` from north). Its Jacobian is the
/// field's; its wedge carries the paper's sign `(−1)³`, so `w` decreases for `s = +1`. `ẇ`, the
/// rate and the climb are unbounded where `X_xy → 0`. The matrix products are its code's, in
/// its order (in `T` rather than its `f32`).
// Paparazzi's inputs, one each.
#[allow(clippy::too_many_arguments)]
#[allow(clippy::many_single_char_names)]
pub fn paparazzi_3d<T: Real>(
    params: &Paparazzi<T>,
    k: &Vec3<T>,
    k_psi: T,
    f: &CurveEval3<T>,
    p: &Vec3<T>,
    v: &Vec3<T>,
    speed: T,
) -> PaparazziOutput3<T> {
    let l = params.l;
    let beta = params.beta * params.s;
    let phi = (p - f.point) * l;
    let (fd, fdd) = (&f.tangent, &f.second);

    let mut x = Vector4::zeros();
    for i in 0..3 {
        x[i] = -fd[i] * l * l * beta - k[i] * phi[i];
    }
    x[3] = -l * l + beta * (k[0] * phi[0] * fd[0] + k[1] * phi[1] * fd[1] + k[2] * phi[2] * fd[2]);
    x *= l;

    let mut j = Matrix4::zeros();
    for i in 0..3 {
        j[(i, i)] = -k[i] * l;
        j[(3, i)] = k[i] * fd[i] * beta * l;
        j[(i, 3)] = -(beta * l) * (beta * l * fdd[i] - k[i] * fd[i]);
    }
    j[(3, 3)] = beta
        * beta
        * (k[0] * (phi[0] * fdd[0] - l * fd[0] * fd[0])
            + k[1] * (phi[1] * fdd[1] - l * fd[1] * fd[1])
            + k[2] * (phi[2] * fdd[2] - l * fd[2] * fd[2]));
    j *= l;

    let nxy = (x[0] * x[0] + x[1] * x[1]).sqrt();
    let w_dot = (speed * x[3]) / nxy;
    let xi_dot = Vector4::new(v.x, v.y, v.z, w_dot);

    let (o, z) = (T::one(), T::zero());
    let course = v.x.atan2(v.y);
    let h = Vec2::new(course.sin(), course.cos());
    let ff = Matrix2x4::new(o, z, z, z, z, o, z, z);
    let e = Matrix2::new(z, -o, o, z);
    let g = ff.transpose() * ff;
    let fp = e * ff;
    let gp = ff.transpose() * e * ff;
    let xt = x.transpose();
    let xh = x / x.norm();
    let aux = (h.transpose() * fp * x)[0];
    let xgx = (xt * g * x)[0];
    let proj = Matrix4::identity() - xh * xh.transpose();
    let heading_rate =
        -T::one() / xgx * (xt * gp * proj * j * xi_dot)[0] - (k_psi * aux / xgx.sqrt());
    PaparazziOutput3 {
        heading_rate,
        w_dot,
        climb_rate: (speed * x[2]) / nxy,
        phi,
    }
}
