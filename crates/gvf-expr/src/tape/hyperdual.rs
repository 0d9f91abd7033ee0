//! Second-order hyper-dual numbers: the value of a formula with its exact first and second
//! derivatives, by the chain rule.

// The hyper-dual arithmetic is a handful of flops per function; it must inline into the
// evaluation loop, which is the whole point of the tape.
#![allow(clippy::inline_always)]

use crate::parse::{Bin, Un};

/// A second-order hyper-dual number: a value with its exact first and second partial
/// derivatives with respect to `x` and `y`. Arithmetic on it is the chain rule, so a formula
/// evaluated on `x = (x, 1, 0, 0, 0, 0)`, `y = (y, 0, 1, 0, 0, 0)` gives `φ`, `∇φ` and `∇²φ`
/// exactly (to rounding).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(16))]
pub(crate) struct Hd {
    pub(crate) v: f64,
    pub(crate) dx: f64,
    pub(crate) dy: f64,
    pub(crate) xx: f64,
    pub(crate) xy: f64,
    pub(crate) yy: f64,
}

impl Hd {
    pub(super) const ZERO: Self = Self {
        v: 0.0,
        dx: 0.0,
        dy: 0.0,
        xx: 0.0,
        xy: 0.0,
        yy: 0.0,
    };

    #[inline(always)]
    pub(super) fn constant(v: f64) -> Self {
        Self { v, ..Self::ZERO }
    }

    /// `f(a)` given `f(a.v)`, `f'(a.v)`, `f''(a.v)`.
    #[inline(always)]
    pub(super) fn chain(a: Self, f: f64, d1: f64, d2: f64) -> Self {
        Self {
            v: f,
            dx: d1 * a.dx,
            dy: d1 * a.dy,
            xx: d1 * a.xx + d2 * a.dx * a.dx,
            xy: d1 * a.xy + d2 * a.dx * a.dy,
            yy: d1 * a.yy + d2 * a.dy * a.dy,
        }
    }

    /// `f(a, b)` given `f` and its partials `fa, fb, faa, fab, fbb` at `(a.v, b.v)`.
    #[inline(always)]
    pub(super) fn chain2(
        a: Self,
        b: Self,
        f: f64,
        fa: f64,
        fb: f64,
        faa: f64,
        fab: f64,
        fbb: f64,
    ) -> Self {
        Self {
            v: f,
            dx: fa * a.dx + fb * b.dx,
            dy: fa * a.dy + fb * b.dy,
            xx: fa * a.xx
                + fb * b.xx
                + faa * a.dx * a.dx
                + 2.0 * fab * a.dx * b.dx
                + fbb * b.dx * b.dx,
            xy: fa * a.xy
                + fb * b.xy
                + faa * a.dx * a.dy
                + fab * (a.dx * b.dy + a.dy * b.dx)
                + fbb * b.dx * b.dy,
            yy: fa * a.yy
                + fb * b.yy
                + faa * a.dy * a.dy
                + 2.0 * fab * a.dy * b.dy
                + fbb * b.dy * b.dy,
        }
    }

    #[inline(always)]
    pub(super) fn add(a: Self, b: Self) -> Self {
        Self {
            v: a.v + b.v,
            dx: a.dx + b.dx,
            dy: a.dy + b.dy,
            xx: a.xx + b.xx,
            xy: a.xy + b.xy,
            yy: a.yy + b.yy,
        }
    }

    #[inline(always)]
    pub(super) fn sub(a: Self, b: Self) -> Self {
        Self {
            v: a.v - b.v,
            dx: a.dx - b.dx,
            dy: a.dy - b.dy,
            xx: a.xx - b.xx,
            xy: a.xy - b.xy,
            yy: a.yy - b.yy,
        }
    }

    #[inline(always)]
    pub(super) fn scale(a: Self, c: f64) -> Self {
        Self {
            v: a.v * c,
            dx: a.dx * c,
            dy: a.dy * c,
            xx: a.xx * c,
            xy: a.xy * c,
            yy: a.yy * c,
        }
    }

    #[inline(always)]
    pub(super) fn mul(a: Self, b: Self) -> Self {
        Self {
            v: a.v * b.v,
            dx: a.dx * b.v + a.v * b.dx,
            dy: a.dy * b.v + a.v * b.dy,
            xx: a.xx * b.v + 2.0 * a.dx * b.dx + a.v * b.xx,
            xy: a.xy * b.v + a.dx * b.dy + a.dy * b.dx + a.v * b.xy,
            yy: a.yy * b.v + 2.0 * a.dy * b.dy + a.v * b.yy,
        }
    }

    #[inline(always)]
    pub(super) fn sq(a: Self) -> Self {
        Self::chain(a, a.v * a.v, 2.0 * a.v, 2.0)
    }

    #[inline(always)]
    pub(super) fn recip(a: Self) -> Self {
        let r = 1.0 / a.v;
        Self::chain(a, r, -r * r, 2.0 * r * r * r)
    }

    #[inline(always)]
    pub(super) fn powi(a: Self, n: i32) -> Self {
        // aⁿ⁻² computed once; aⁿ⁻¹ and aⁿ from it, so a = 0 gives exact zeros for n ≥ 2.
        let p2 = a.v.powi(n - 2);
        let p1 = p2 * a.v;
        let nf = f64::from(n);
        Self::chain(a, p1 * a.v, nf * p1, nf * (nf - 1.0) * p2)
    }

    #[inline(always)]
    pub(super) fn powf(a: Self, c: f64) -> Self {
        let p = a.v.powf(c);
        if a.v == 0.0 {
            return Self::chain(
                a,
                p,
                c * a.v.powf(c - 1.0),
                c * (c - 1.0) * a.v.powf(c - 2.0),
            );
        }
        let d1 = c * p / a.v;
        Self::chain(a, p, d1, (c - 1.0) * d1 / a.v)
    }

    #[inline(always)]
    pub(super) fn unary(a: Self, f: Un) -> Self {
        let v = a.v;
        match f {
            Un::Neg => Self::scale(a, -1.0),
            Un::Sqrt => {
                let s = v.sqrt();
                let d1 = 0.5 / s;
                Self::chain(a, s, d1, -0.5 * d1 / v)
            }
            Un::Exp => {
                let e = v.exp();
                Self::chain(a, e, e, e)
            }
            Un::Ln => {
                let r = 1.0 / v;
                Self::chain(a, v.ln(), r, -r * r)
            }
            Un::Sin => {
                let (s, c) = v.sin_cos();
                Self::chain(a, s, c, -s)
            }
            Un::Cos => {
                let (s, c) = v.sin_cos();
                Self::chain(a, c, -s, -c)
            }
            Un::Tan => {
                let t = v.tan();
                let d1 = 1.0 + t * t;
                Self::chain(a, t, d1, 2.0 * t * d1)
            }
            Un::Sinh => Self::chain(a, v.sinh(), v.cosh(), v.sinh()),
            Un::Cosh => Self::chain(a, v.cosh(), v.sinh(), v.cosh()),
            Un::Tanh => {
                let t = v.tanh();
                let d1 = 1.0 - t * t;
                Self::chain(a, t, d1, -2.0 * t * d1)
            }
            Un::Asin | Un::Acos => {
                let w = 1.0 - v * v;
                let d1 = 1.0 / w.sqrt();
                let d2 = v * d1 / w;
                if f == Un::Asin {
                    Self::chain(a, v.asin(), d1, d2)
                } else {
                    Self::chain(a, v.acos(), -d1, -d2)
                }
            }
            Un::Atan => {
                let d1 = 1.0 / (1.0 + v * v);
                Self::chain(a, v.atan(), d1, -2.0 * v * d1 * d1)
            }
        }
    }

    #[inline(always)]
    pub(super) fn binary(a: Self, b: Self, f: Bin) -> Self {
        let (u, w) = (a.v, b.v);
        match f {
            Bin::Add => Self::add(a, b),
            Bin::Sub => Self::sub(a, b),
            Bin::Mul => Self::mul(a, b),
            Bin::Div => Self::mul(a, Self::recip(b)),
            Bin::Pow => {
                // uʷ = exp(w ln u): the partials of the two-argument power.
                let p = u.powf(w);
                let l = u.ln();
                let pu1 = w * u.powf(w - 1.0);
                Self::chain2(
                    a,
                    b,
                    p,
                    pu1,
                    p * l,
                    w * (w - 1.0) * u.powf(w - 2.0),
                    u.powf(w - 1.0) * (1.0 + w * l),
                    p * l * l,
                )
            }
            Bin::Atan2 => {
                let r2 = u * u + w * w;
                let r4 = r2 * r2;
                Self::chain2(
                    a,
                    b,
                    u.atan2(w),
                    w / r2,
                    -u / r2,
                    -2.0 * u * w / r4,
                    (u * u - w * w) / r4,
                    2.0 * u * w / r4,
                )
            }
            Bin::Hypot => {
                let h = u.hypot(w);
                let h3 = h * h * h;
                Self::chain2(a, b, h, u / h, w / h, w * w / h3, -u * w / h3, u * u / h3)
            }
        }
    }
}
