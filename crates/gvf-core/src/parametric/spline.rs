use crate::GvfError;
use crate::error::length_vec;
use crate::math::{Real, Vec2, lit};
use crate::parametric::{Curve, CurveEval};

/// A closed C² cubic spline through `n` waypoints `P_0 … P_{n−1}` (m), `3 ≤ n ≤ N`, stored in
/// fixed arrays (no heap). The parameter is uniform: segment `i` runs from `P_i` at `w = i` to
/// `P_{i+1}` at `w = i + 1` (indices mod `n`), period `n`, so `‖f′‖` is about a segment's
/// length (m per unit of `w`).
///
/// On segment `i` with `t = w − i`, the second derivatives `M_i` at the knots give
///
/// ```text
/// f(t)  = (1 − t) P_i + t P_{i+1} + ((1 − t)³ − (1 − t)) M_i / 6 + (t³ − t) M_{i+1} / 6
/// f′(t) = P_{i+1} − P_i + (1 − 3 (1 − t)²) M_i / 6 + (3 t² − 1) M_{i+1} / 6
/// f″(t) = (1 − t) M_i + t M_{i+1}
/// ```
///
/// and continuity of `f′` at every knot is the cyclic system
/// `M_{i−1} + 4 M_i + M_{i+1} = 6 (P_{i+1} − 2 P_i + P_{i−1})`, strictly diagonally dominant,
/// solved at construction by Gauss–Seidel sweeps (each divides the error by at least 2) until
/// nothing changes. `f″` is continuous too: the law's Jacobian has no jump at a knot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubicSpline<T, const N: usize> {
    len: usize,
    points: [Vec2<T>; N],
    second: [Vec2<T>; N],
}

impl<T: Real, const N: usize> CubicSpline<T, N> {
    /// The closed spline through `waypoints` (m, finite and within [`Real::MAX_LENGTH`] of the
    /// origin, else [`GvfError::OutOfRange`]; `3 ≤ len ≤ N`, no two consecutive ones equal, the
    /// last and the first included).
    pub fn new(waypoints: &[Vec2<T>]) -> Result<Self, GvfError> {
        let n = waypoints.len();
        if n < 3 || n > N {
            return Err(GvfError::Capacity("waypoints"));
        }
        let mut points = [Vec2::zeros(); N];
        for (p, w) in points.iter_mut().zip(waypoints) {
            *p = length_vec(*w, "waypoints")?;
        }
        // Indices mod n without `%` and reads with `get`: no panic path in firmware (n >= 3).
        let next = |i: usize| if i + 1 >= n { 0 } else { i + 1 };
        let prev = |i: usize| if i == 0 { n - 1 } else { i - 1 };
        let at = |a: &[Vec2<T>; N], i: usize| a.get(i).copied().unwrap_or_else(Vec2::zeros);
        if (0..n).any(|i| at(&points, i) == at(&points, next(i))) {
            return Err(GvfError::NotRegular("waypoints"));
        }
        let mut rhs = [Vec2::zeros(); N];
        for (i, r) in rhs.iter_mut().enumerate().take(n) {
            let (before, after) = (at(&points, prev(i)), at(&points, next(i)));
            *r = (after - at(&points, i) * lit::<T>(2.0) + before) * lit::<T>(6.0);
        }
        let mut second = [Vec2::zeros(); N];
        let quarter = lit::<T>(0.25);
        // The error contracts by 1/2 per sweep at worst: 128 sweeps reach any float's rounding.
        for _ in 0..128 {
            let mut changed = false;
            for i in 0..n {
                let m = (at(&rhs, i) - at(&second, prev(i)) - at(&second, next(i))) * quarter;
                if let Some(slot) = second.get_mut(i) {
                    changed |= m != *slot;
                    *slot = m;
                }
            }
            if !changed {
                break;
            }
        }
        let spline = Self {
            len: n,
            points,
            second,
        };
        if super::min_speed(
            &spline,
            T::zero(),
            lit(f64::from(u32::try_from(n).unwrap_or(0))),
            64 * 32,
        )
        .is_none_or(|v| v <= T::zero())
        {
            return Err(GvfError::NotRegular("waypoints"));
        }
        Ok(spline)
    }

    /// The waypoints, m.
    pub fn waypoints(&self) -> &[Vec2<T>] {
        &self.points[..self.len]
    }
}

impl<T: Real, const N: usize> Curve<T> for CubicSpline<T, N> {
    #[inline]
    fn eval(&self, w: T) -> CurveEval<T> {
        let n_t: T = lit(f64::from(u32::try_from(self.len).unwrap_or(0)));
        let mut u = w % n_t;
        if u < T::zero() {
            u += n_t;
        }
        let k = u.floor();
        let t = u - k;
        // `k` is an integer in [0, n] (n only by rounding of `u`), held exactly by the float.
        let k64: f64 = nalgebra::try_convert(k).unwrap_or(0.0);
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let i = (k64 as usize).min(self.len.saturating_sub(1));
        // `(i + 1) mod n` and reads with `get`: no panic path in firmware.
        let i1 = if i + 1 >= self.len { 0 } else { i + 1 };
        let at = |a: &[Vec2<T>; N], j: usize| a.get(j).copied().unwrap_or_else(Vec2::zeros);
        let (p0, p1, m0, m1) = (
            at(&self.points, i),
            at(&self.points, i1),
            at(&self.second, i),
            at(&self.second, i1),
        );
        let (one, three, sixth) = (T::one(), lit::<T>(3.0), lit::<T>(1.0 / 6.0));
        let s = one - t;
        CurveEval {
            point: p0 * s
                + p1 * t
                + m0 * ((s * s * s - s) * sixth)
                + m1 * ((t * t * t - t) * sixth),
            tangent: p1 - p0
                + m0 * ((one - three * s * s) * sixth)
                + m1 * ((three * t * t - one) * sixth),
            second: m0 * s + m1 * t,
        }
    }
    fn period(&self) -> Option<T> {
        Some(lit(f64::from(u32::try_from(self.len).unwrap_or(0))))
    }
}
