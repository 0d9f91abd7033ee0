//! The moving-path law (13)–(19), generalised to a rotating target frame (guidance-math.md,
//! "Moving path").

use crate::frame::FrameState;
use crate::level_set::LevelSet;
use crate::math::{Real, Vec2, angle_rate, cross, perp, sin_between};

/// What the path law gives at one state. Vectors are in target-frame coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathTerms<T> {
    /// `e = φ(p)`.
    pub phi: T,
    /// `‖n‖ = ‖∇φ(p)‖`.
    pub grad_norm: T,
    /// `p = R(ψ_T)ᵀ (η − η_T)` (5), m.
    pub p: Vec2<T>,
    /// `m_pr = R(ψ_T)ᵀ a − ω_T E p` (13), m/s.
    pub m_pr: Vec2<T>,
    /// `m_pd = s E n − k_p1 e n` (14).
    pub m_pd: Vec2<T>,
    /// `ψ̇_pd = (m_pd × ṁ_pd) / ‖m_pd‖²`, rad/s.
    pub psi_dot_pd: T,
    /// `sin(θ_pr − ψ_pd) = m̂_pd × m̂_pr`.
    pub sin_error: T,
    /// `r_pd` (19), rad/s.
    pub r_pd: T,
    /// `‖n‖`, `‖m_pd‖` or `‖m_pr‖` below `ε`: `r_pd` held at 0.
    pub singular: bool,
    /// `p` beyond `T::MAX_LENGTH`, or `m_pd`, `ṁ_pd` or `m_pr` overflowed (then `r_pd` is 0).
    pub out_of_range: bool,
    /// The denominator `u m_pr · R(ψ_T)ᵀ m` fell below `ε u²`: (19) cannot steer there, and
    /// `r_pd` is the bounded turn toward the heading that restores it instead (see
    /// [`path_law`]).
    pub infeasible: bool,
}

/// The path law for level set `path` travelled in direction `s = ±1`:
///
/// ```text
/// a     = u m + w − v_T,   m_pr = Rᵀ a − ω_T E p                                   (13)
/// m_pd  = s E n − k_p1 e n                                                         (14)
/// ṁ_pd  = (s E − k_p1 e I) H m_pr − k_p1 (n · m_pr) n                               (17)
/// d     = −Rᵀ v̇_T − ω_T E Rᵀ a − ω_T E m_pr
/// r_pd  = [‖m_pr‖² (ψ̇_pd − k_p2 (m̂_pd × m̂_pr)) − m_pr × d] / (u m_pr · Rᵀ m)       (19)
/// ```
///
/// Where the denominator is below `ε u²` the target frame outruns the vehicle there (a turning
/// target far away, `ω_T ‖p‖ > u`): (19) would divide by almost nothing and command an unbounded
/// rate. With `c = m_pr − u Rᵀm` (the frame-relative drift) the denominator is
/// `u (u + c · Rᵀm)`, largest for `Rᵀm` along `c`, so the law turns toward that heading
/// instead, `r_pd = ω_T + k_p2 (Rᵀm × ĉ)`: `|r_pd| ≤ |ω_T| + k_p2`, flagged `infeasible`.
///
/// `eta` and `heading` (the unit vector `m(ψ)`) are in `I`; `speed` is `u` (m/s), `wind` the
/// wind the guidance knows (m/s). `k_p1` has units 1/\[φ\], `k_p2` 1/s.
#[inline]
pub fn path_law<T: Real, L: LevelSet<T> + ?Sized>(
    path: &L,
    s: T,
    k_p1: T,
    k_p2: T,
    frame: &FrameState<T>,
    eta: &Vec2<T>,
    heading: &Vec2<T>,
    speed: T,
    wind: &Vec2<T>,
    eps: T,
) -> PathTerms<T> {
    let rot = frame.rotation();
    let w_t = frame.turn_rate;
    let p = rot.apply_inv(&(eta - frame.position));
    let a = heading * speed + wind - frame.velocity;
    let a_t = rot.apply_inv(&a);
    let m_pr = a_t - perp(&p) * w_t;
    let m_t = rot.apply_inv(heading);

    let ls = path.eval(&p);
    let (e, n, h) = (ls.value, ls.gradient, ls.hessian);
    let m_pd = perp(&n) * s - n * (k_p1 * e);
    let h_m = h * m_pr;
    let m_pd_dot = perp(&h_m) * s - h_m * (k_p1 * e) - n * (k_p1 * n.dot(&m_pr));

    let d = -rot.apply_inv(&frame.acceleration) - perp(&a_t) * w_t - perp(&m_pr) * w_t;
    let den = speed * m_pr.dot(&m_t);
    let infeasible = den < eps * speed * speed;
    // Infeasible means `‖c‖ > u (1 − ε) > 0` for `ε < 1`; an `ε ≥ 1` may leave `c = 0`,
    // where holding the heading in the frame is all there is.
    let drift = m_pr - m_t * speed;
    let toward_drift = || {
        let norm = drift.norm();
        if norm > T::zero() {
            w_t + k_p2 * cross(&m_t, &drift) / norm
        } else {
            w_t
        }
    };

    // Beyond the magnitudes the type honours (guidance-math.md, "Magnitude limits"). One sum
    // of squares: finite only when each of them is, so an overflowed field is never turned
    // into a rate (`cross / ‖m_pd‖²` of two infinities is NaN, of a finite over an infinite a
    // silent 0).
    let overflowed =
        !(m_pd.norm_squared() + m_pd_dot.norm_squared() + m_pr.norm_squared()).is_finite();
    let out_of_range = overflowed || !(p.x.abs() <= T::MAX_LENGTH && p.y.abs() <= T::MAX_LENGTH);
    let psi_dot = if overflowed || n.norm_squared() < eps * eps {
        None
    } else {
        angle_rate(&m_pd, &m_pd_dot, eps)
    };
    match (psi_dot, sin_between(&m_pd, &m_pr, eps)) {
        (Some(psi_dot_pd), Some(sin_error)) => PathTerms {
            phi: e,
            grad_norm: n.norm(),
            p,
            m_pr,
            m_pd,
            psi_dot_pd,
            sin_error,
            r_pd: if infeasible {
                toward_drift()
            } else {
                (m_pr.norm_squared() * (psi_dot_pd - k_p2 * sin_error) - cross(&m_pr, &d)) / den
            },
            singular: false,
            infeasible,
            out_of_range,
        },
        (psi_dot, sin_error) => PathTerms {
            phi: e,
            grad_norm: n.norm(),
            p,
            m_pr,
            m_pd,
            psi_dot_pd: psi_dot.unwrap_or(T::zero()),
            sin_error: sin_error.unwrap_or(T::zero()),
            r_pd: if infeasible && !overflowed {
                toward_drift()
            } else {
                T::zero()
            },
            singular: !overflowed,
            infeasible,
            out_of_range,
        },
    }
}
