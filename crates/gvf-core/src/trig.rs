//! `sin` and `cos` of an `f32` in `f32` and integer arithmetic only.
//!
//! The float library's `sinf`/`cosf` (musl's, as the `libm` crate ports them) reduce the
//! argument and evaluate their polynomials in `f64`: software arithmetic on a microcontroller
//! whose FPU has no doubles (the Cortex-M4F), about 4 KiB of flash and slow. Here the argument
//! is reduced by `π/2` exactly in integers (Payne–Hanek: the 24-bit significand times a 96-bit
//! window of the bits of `2/π`, so the remainder keeps its precision for every finite `f32`),
//! then `sin` and `cos` of the remainder `|r| ≤ π/4` are Taylor polynomials (degree 9 and 10,
//! truncation below `2⁻²⁸`). Accuracy against `f64` over the whole range: `tests/math/trig.rs`.

use core::f32::consts::FRAC_PI_4;

/// The first 224 bits of `2/π` after the binary point, most significant first.
const TWO_OVER_PI: [u32; 7] = [
    0xa2f9_836e,
    0x4e44_1529,
    0xfc27_57d1,
    0xf534_ddc0,
    0xdb62_9599,
    0x3c43_9041,
    0xfe51_63ab,
];

/// `π/2 · 2⁻⁶³`: a fraction of a quarter turn held in an `i64` scaled by `2⁶³`, in radians
/// (`π/2` rounded to `f32`, times a power of two: exact).
const QUARTER_TURN_SCALE: f32 = core::f32::consts::FRAC_PI_2 / 9_223_372_036_854_775_808.0;

/// `(sin x, cos x)` for an `f32` (NaN for NaN and infinities).
#[inline]
pub(crate) fn sin_cos_f32(x: f32) -> (f32, f32) {
    if !x.is_finite() {
        return (f32::NAN, f32::NAN);
    }
    let a = x.abs();
    let (q, r) = if a < FRAC_PI_4 { (0, a) } else { reduce(a) };
    let (s, c) = (sin_kernel(r), cos_kernel(r));
    let (s, c) = match q & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    };
    if x.is_sign_negative() {
        (-s, c)
    } else {
        (s, c)
    }
}

/// `a = (4k + q) π/2 + r` with `|r| ≤ π/4`, for a finite `a ≥ π/4`: `(q, r)`.
#[inline(never)]
fn reduce(a: f32) -> (u32, f32) {
    let bits = a.to_bits();
    // a = m 2^e with the 24-bit integer significand m (a ≥ π/4 is normal).
    let m = u128::from((bits & 0x007f_ffff) | 0x0080_0000);
    let e = ((bits >> 23) & 0xff) as i32 - 150;
    // a 2/π = m Σ b_i 2^(e−i) over the bits b_1 b_2 … of 2/π. The bits i ≤ e − 2 add
    // multiples of 4 (nothing to the quadrant or the remainder): start the window at bit
    // s = max(1, e − 1). Then a 2/π ≡ m W 2^−shift (mod 4), W the 96 bits from s on.
    let s = (e - 1).max(1) as u32;
    let shift = 95 - e + s as i32;
    // `e ≤ 104`, so `s ≤ 103` and `word ≤ 3` (the `min` lets the compiler see it).
    let (word, offset) = ((((s - 1) / 32) as usize).min(3), (s - 1) % 32);
    let wide = TWO_OVER_PI[word..word + 4]
        .iter()
        .fold(0u128, |acc, &w| (acc << 32) | u128::from(w));
    let window = (wide << offset) >> 32;
    let p = m * window;
    let shift = shift as u32;
    let mut q = (p >> shift) as u32 & 3;
    let mut frac = (p & ((1u128 << shift) - 1)) as i128;
    // Round to the nearest quarter turn: the remainder is then within ±1/2 of one.
    if frac >= 1i128 << (shift - 1) {
        q += 1;
        frac -= 1i128 << shift;
    }
    // The fraction in [−1/2, 1/2) scaled by 2^63 (its bits below 2^−63 are dropped).
    let scaled = ((frac << (127 - shift)) >> 64) as i64;
    (q, scaled as f32 * QUARTER_TURN_SCALE)
}

/// `sin r` for `|r| ≤ π/4`: `r − r³/3! + r⁵/5! − r⁷/7! + r⁹/9!` (the next term is below
/// `2⁻²⁸ |r|`).
#[inline]
fn sin_kernel(r: f32) -> f32 {
    let z = r * r;
    let p = -1.0 / 5040.0 + z * (1.0 / 362_880.0);
    let p = 1.0 / 120.0 + z * p;
    let p = -1.0 / 6.0 + z * p;
    r + r * z * p
}

/// `cos r` for `|r| ≤ π/4`: `1 − r²/2! + r⁴/4! − … + r¹⁰/10!` (the next term is below
/// `2⁻³³`).
#[inline]
fn cos_kernel(r: f32) -> f32 {
    let z = r * r;
    let p = 1.0 / 40_320.0 - z * (1.0 / 3_628_800.0);
    let p = -1.0 / 720.0 + z * p;
    let p = 1.0 / 24.0 + z * p;
    1.0 - 0.5 * z + z * z * p
}
