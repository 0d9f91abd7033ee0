//! Scalar trait, 2-D aliases and the few planar operations every law uses.
//!
//! Conventions of `guidance-math.md`: angles from `+x` toward `+y`, `m(ψ) = [cos ψ, sin ψ]ᵀ`,
//! `E = [[0, −1], [1, 0]]` (rotation by +90°), `R(θ)` the rotation by `θ`, and the scalar cross
//! product `a × b = a_x b_y − a_y b_x`.

use nalgebra::RealField;

/// The scalar the core is generic over: `f32` on a flight controller, `f64` in simulation.
pub trait Real: RealField + Copy {
    /// `(sin x, cos x)`, what the law calls (not `RealField::sin_cos`). `f64`: gvf's own
    /// (`IEEE 754` operations only, within 1 ulp, the same bits on every platform: module
    /// `float64`, `docs/guidance-math.md`, "Deterministic doubles"). `f32`: `f32` and integer
    /// arithmetic only, for every finite `x` (the float library's `sinf`/`cosf` reduce the
    /// argument in `f64`, software arithmetic on an FPU without doubles such as the
    /// Cortex-M4F's).
    fn sincos(self) -> (Self, Self);

    /// The largest length (m) the law evaluates in this type: every path length, offset,
    /// target position and obstacle centre or radius, and every position in the target frame,
    /// within `±MAX_LENGTH`. From guidance-math.md, "Magnitude limits": the largest intermediate
    /// of a quadratic path, `‖m_pd‖² ≈ 4 k_p1² L⁶` and `m_pd × ṁ_pd ≈ 12 k_p1² L⁵ (|v| + |ω_T| L)`,
    /// stays below `MAX / 32` for `k_p1 ≤ 1`, speeds to 10³ m/s and `|ω_T| ≤ 1` rad/s:
    /// `L = 10⁶` m for `f32` (resolving 0.12 m there), `10⁵¹` m for `f64`.
    const MAX_LENGTH: Self;

    /// `e^x`, what the law calls (not `ComplexField::exp`). `f64`: gvf's own, as
    /// [`sincos`](Self::sincos). `f32`: the float library's `expf`.
    fn exponential(self) -> Self;
}
impl Real for f64 {
    const MAX_LENGTH: Self = 1e51;
    #[inline]
    fn sincos(self) -> (Self, Self) {
        crate::float64::sin_cos(self)
    }
    #[inline]
    fn exponential(self) -> Self {
        crate::float64::exp(self)
    }
}
impl Real for f32 {
    const MAX_LENGTH: Self = 1e6;
    #[inline]
    fn sincos(self) -> (Self, Self) {
        crate::trig::sin_cos_f32(self)
    }
    #[inline]
    fn exponential(self) -> Self {
        nalgebra::ComplexField::exp(self)
    }
}

/// A 2-D column vector.
pub type Vec2<T> = nalgebra::Vector2<T>;
/// A 2×2 matrix.
pub type Mat2<T> = nalgebra::Matrix2<T>;
/// A 3-D column vector (`[x, y, z]`, m; the parametric paths in 3-D).
pub type Vec3<T> = nalgebra::Vector3<T>;

/// Converts an `f64` literal into the scalar `T` (exact for the constants the laws use).
#[inline]
pub fn lit<T: Real>(x: f64) -> T {
    nalgebra::convert(x)
}

/// The scalar 2-D cross product `a × b = a_x b_y − a_y b_x`.
#[inline]
pub fn cross<T: Real>(a: &Vec2<T>, b: &Vec2<T>) -> T {
    a.x * b.y - a.y * b.x
}

/// `E v`: `v` rotated by +90°, `E = [[0, −1], [1, 0]]`.
#[inline]
pub fn perp<T: Real>(v: &Vec2<T>) -> Vec2<T> {
    Vec2::new(-v.y, v.x)
}

/// The unit heading vector `m(ψ) = [cos ψ, sin ψ]ᵀ`.
#[inline]
pub fn heading_vector<T: Real>(psi: T) -> Vec2<T> {
    let (s, c) = psi.sincos();
    Vec2::new(c, s)
}

/// A rotation `R(θ)` stored as `(cos θ, sin θ)`, applied without building a matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rot2<T> {
    /// `cos θ`.
    pub cos: T,
    /// `sin θ`.
    pub sin: T,
}

impl<T: Real> Rot2<T> {
    /// `R(θ)`.
    #[inline]
    pub fn new(theta: T) -> Self {
        if theta == T::zero() {
            return Self::identity();
        }
        let (sin, cos) = theta.sincos();
        Self { cos, sin }
    }
    /// The identity rotation.
    #[inline]
    pub fn identity() -> Self {
        Self {
            cos: T::one(),
            sin: T::zero(),
        }
    }
    /// `R v`.
    #[inline]
    pub fn apply(&self, v: &Vec2<T>) -> Vec2<T> {
        Vec2::new(
            self.cos * v.x - self.sin * v.y,
            self.sin * v.x + self.cos * v.y,
        )
    }
    /// `Rᵀ v` (the inverse rotation).
    #[inline]
    pub fn apply_inv(&self, v: &Vec2<T>) -> Vec2<T> {
        Vec2::new(
            self.cos * v.x + self.sin * v.y,
            -self.sin * v.x + self.cos * v.y,
        )
    }
    /// `R M Rᵀ`: a symmetric tensor (a Hessian) expressed in the rotated frame.
    #[inline]
    pub fn conjugate(&self, m: &Mat2<T>) -> Mat2<T> {
        let r = Mat2::new(self.cos, -self.sin, self.sin, self.cos);
        r * m * r.transpose()
    }
}

/// The angular rate of a nonzero vector `v(t)`: `θ̇_v = (v × v̇) / ‖v‖²` (guidance-math.md,
/// "Conventions"; it replaces the paper's normalised-derivative chains (15)–(17), (22), (25)).
/// `None` when `‖v‖ < eps`.
#[inline]
pub fn angle_rate<T: Real>(v: &Vec2<T>, v_dot: &Vec2<T>, eps: T) -> Option<T> {
    let n2 = v.norm_squared();
    if n2 < eps * eps {
        None
    } else {
        Some(cross(v, v_dot) / n2)
    }
}

/// `sin` of the angle from `a` to `b`, `â × b̂ = (a × b) / √(‖a‖² ‖b‖²)`; `None` when either is
/// shorter than `eps`.
#[inline]
pub fn sin_between<T: Real>(a: &Vec2<T>, b: &Vec2<T>, eps: T) -> Option<T> {
    let na2 = a.norm_squared();
    let nb2 = b.norm_squared();
    let e2 = eps * eps;
    if na2 < e2 || nb2 < e2 {
        None
    } else {
        Some(cross(a, b) / (na2 * nb2).sqrt())
    }
}

/// The signed angle from `a` to `b` in `(−π, π]`, rad.
#[inline]
pub fn angle_between<T: Real>(a: &Vec2<T>, b: &Vec2<T>) -> T {
    cross(a, b).atan2(a.dot(b))
}

/// Wraps an angle into `[−π, π)`, rad.
#[inline]
pub fn wrap_angle<T: Real>(a: T) -> T {
    let two_pi = T::two_pi();
    let shifted = a + T::pi();
    // Already in [0, 2π): the remainder below is `shifted` itself (an exact operation), so this
    // skips a software `fmod` with the same result bit for bit.
    if shifted >= T::zero() && shifted < two_pi {
        return shifted - T::pi();
    }
    let mut x = shifted % two_pi;
    if x < T::zero() {
        x += two_pi;
    }
    x - T::pi()
}
