//! `sin`, `cos` and `exp` of an `f64` in IEEE 754 arithmetic only: the four operations (each
//! correctly rounded), comparisons and integer operations, no fused multiply-add, no float
//! library. Every platform whose `f64` is IEEE 754 binary64 (x86-64 with SSE2, aarch64, the
//! software doubles of a Cortex-M) therefore gives the same bits for the same argument, which
//! the platform's `sin`/`cos`/`exp` do not promise (glibc's, musl's, Apple's and a
//! microcontroller's C library differ in the last bit of some results).
//!
//! - Argument reduction for `sin`/`cos`: `x = k π/2 + r`, `|r| ≤ π/4`, kept as a double-double
//!   `r = r_hi + r_lo`. For `|x| < 2¹⁹ π/2` by Cody–Waite: `π/2 = P1 + P2 + P3 + P4` with `P1`,
//!   `P2`, `P3` of 33 significant bits, so that `k P1`, `k P2` and `k P3` are exact for
//!   `|k| ≤ 2²⁰`, the differences accumulated by error-free sums (about 150 bits of `π/2`: the
//!   closest a double comes to a multiple of `π/2` is about `2⁻⁶¹` relative, so `r` keeps at
//!   least 60 good bits where it cancels most). Above: Payne–Hanek, the 53-bit significand
//!   times a 192-bit window of the bits of `2/π` in integers, the fraction kept to `2⁻¹²⁷`.
//! - Kernels on `|r| ≤ π/4`: Taylor polynomials of `sin` to degree 17 and of `cos` to degree
//!   18 (the first term left out is below `2⁻⁶⁰` relative), `cos` with the rounding error of
//!   `1 − r²/2` recovered exactly, and the tail `r_lo` entering to first order.
//! - `exp`: `x = k ln 2 + r`, `|r| ≤ ln 2 / 2`, `ln 2 = L1 + L2` with `L1` of 32 bits (`k L1`
//!   exact for `|k| < 2¹¹`) and the rounding error of `r` kept; the Taylor polynomial of
//!   `e^r − 1` to degree 13 (the first term left out is below `2⁻⁵⁷`); then the exact scaling
//!   by `2^k`, in two steps where the result is subnormal.
//!
//! Error bound: below 1 ulp for `sin` and `cos` over every finite `f64` and for `exp` over its
//! normal range (about 0.5 ulp of final rounding plus the kernels' few rounding errors
//! scaled by terms at most 0.31 of the result), checked against double-double references in
//! `tests/math/float64.rs`; the documented bound is 2 ulp. NaN and infinities give NaN for
//! `sin`/`cos`; `exp` gives `+∞` above `709.78`, `0` below `−745.14`, and NaN for NaN.

/// `π/2` in four parts: three of 33 significant bits and the rest rounded.
const PIO2: [f64; 4] = [
    1.570_796_326_734_125_6,
    6.077_100_506_303_966e-11,
    2.022_266_248_711_166_5e-21,
    8.478_427_660_368_9e-32,
];

/// `π/2` as a double-double.
const PIO2_HI: f64 = core::f64::consts::FRAC_PI_2;
const PIO2_LO: f64 = 6.123_233_995_736_766e-17;

/// `2/π` rounded.
const TWO_OVER_PI: f64 = core::f64::consts::FRAC_2_PI;

/// `|x|` below which Cody–Waite reduces exactly (`|k| ≤ 2¹⁹`).
const MEDIUM: f64 = 823_549.664_582_642_7; // 2^19 π/2, rounded down

/// `1.5 · 2⁵²`: adding and subtracting it rounds a value below `2⁵¹` to the nearest integer
/// (ties to even) in the current rounding mode, with no call to a float library.
const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// The first 1344 bits of `2/π` after the binary point, most significant first (computed with
/// 1600-bit arithmetic; the first 224 are the `f32` reduction's table).
const TWO_OVER_PI_BITS: [u64; 21] = [
    0xa2f9_836e_4e44_1529,
    0xfc27_57d1_f534_ddc0,
    0xdb62_9599_3c43_9041,
    0xfe51_63ab_debb_c561,
    0xb724_6e3a_424d_d2e0,
    0x0649_2eea_09d1_921c,
    0xfe1d_eb1c_b129_a73e,
    0xe882_35f5_2ebb_4484,
    0xe99c_7026_b45f_7e41,
    0x3991_d639_8353_39f4,
    0x9c84_5f8b_bdf9_283b,
    0x1ff8_97ff_de05_980f,
    0xef2f_118b_5a0a_6d1f,
    0x6d36_7ecf_27cb_09b7,
    0x4f46_3f66_9e5f_ea2d,
    0x7527_bac7_ebe5_f17b,
    0x3d07_39f7_8a52_92ea,
    0x6bfb_5fb1_1f8d_5d08,
    0x5603_3046_fc7b_6bab,
    0xf0cf_bc20_9af4_361d,
    0xa9e3_9161_5ee6_1b08,
];

/// `(s, e)` with `s = fl(a + b)` and `s + e = a + b` exactly (Knuth's two-sum).
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// [`two_sum`] for `|a| ≥ |b|` (Dekker's fast two-sum).
#[inline]
fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// `(p, e)` with `p = fl(a b)` and `p + e = a b` exactly (Dekker's product with Veltkamp's
/// split; no fused multiply-add). For the Payne–Hanek path only.
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    const SPLIT: f64 = 134_217_729.0; // 2^27 + 1
    let split = |v: f64| {
        let c = SPLIT * v;
        let hi = c - (c - v);
        (hi, v - hi)
    };
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

/// `x = k π/2 + r_hi + r_lo`: `(k mod 4, r_hi, r_lo)` for a finite `x` with `|x| ≥ π/4`.
#[inline]
fn reduce(x: f64) -> (u32, f64, f64) {
    if x.abs() < MEDIUM {
        let k = (x * TWO_OVER_PI + ROUNDER) - ROUNDER;
        // x − k P1 is exact (x and k P1 are within a factor of 2); k P2 and k P3 are exact.
        let a = x - k * PIO2[0];
        let (s, e1) = two_sum(a, -(k * PIO2[1]));
        let (hi, e2) = two_sum(s, -(k * PIO2[2]));
        let lo = (e1 + e2) - k * PIO2[3];
        let (r_hi, r_lo) = fast_two_sum(hi, lo);
        ((k as i64 & 3) as u32, r_hi, r_lo)
    } else {
        reduce_large(x)
    }
}

/// Payne–Hanek for `|x| ≥ 2¹⁹ π/2` (finite).
#[inline(never)]
fn reduce_large(x: f64) -> (u32, f64, f64) {
    let bits = x.to_bits();
    // |x| = m 2^e with the 53-bit integer significand m (|x| is normal here).
    let m = u128::from((bits & ((1 << 52) - 1)) | (1 << 52));
    let e = ((bits >> 52) & 0x7ff) as i32 - 1075;
    // |x| 2/π = m Σ b_i 2^(e−i) over the bits b_1 b_2 … of 2/π; the bits i ≤ e − 2 add
    // multiples of 4. From bit s = max(1, e − 1) on, a window W of 192 bits: |x| 2/π ≡
    // m W 2^−shift (mod 4) with shift = s + 191 − e (190 or more).
    let s = (e - 1).max(1) as u32;
    let shift = (s as i32 + 191 - e) as u32;
    let (word, offset) = (((s - 1) / 64) as usize, (s - 1) % 64);
    // The window: four words shifted left by `offset`, the top three kept.
    let w = |i: usize| TWO_OVER_PI_BITS.get(word + i).copied().unwrap_or(0);
    let take = |i: usize| {
        if offset == 0 {
            w(i)
        } else {
            (w(i) << offset) | (w(i + 1) >> (64 - offset))
        }
    };
    let (w0, w1, w2) = (take(0), take(1), take(2));
    // P = m (w0 2^128 + w1 2^64 + w2) in four 64-bit limbs, least significant first.
    let mut p = [0u64; 4];
    let p2 = m * u128::from(w2);
    let p1 = m * u128::from(w1);
    let p0 = m * u128::from(w0);
    p[0] = p2 as u64;
    let acc = (p2 >> 64) + u128::from(p1 as u64);
    p[1] = acc as u64;
    let acc = (acc >> 64) + (p1 >> 64) + u128::from(p0 as u64);
    p[2] = acc as u64;
    p[3] = ((acc >> 64) + (p0 >> 64)) as u64;
    // Bits [lo, lo + 64) of P (lo < 256).
    let bits_at = |lo: u32| -> u64 {
        let (i, o) = ((lo / 64) as usize, lo % 64);
        let low = p[i] >> o;
        match (o, p.get(i + 1)) {
            (0, _) | (_, None) => low,
            (_, Some(&next)) => low | (next << (64 - o)),
        }
    };
    let mut q = (bits_at(shift) & 3) as u32;
    // The 128 bits of the fraction below the binary point.
    let frac = (u128::from(bits_at(shift - 64)) << 64) | u128::from(bits_at(shift - 128));
    // Round to the nearest quarter turn: the fraction in [−1/2, 1/2) scaled by 2^128, halved
    // (one bit less, to keep the conversions below clear of the i128 range).
    // (Read as an i128, a fraction of 1/2 or more is the fraction minus 1.)
    let f = frac as i128;
    if f < 0 {
        q += 1;
    }
    let g = f >> 1;
    // g 2^−127 as a double-double, times π/2.
    let scale = 1.0 / 170_141_183_460_469_231_731_687_303_715_884_105_728.0; // 2^−127
    let hi = g as f64;
    let lo = (g - hi as i128) as f64;
    let (hi, lo) = (hi * scale, lo * scale);
    let (p_hi, p_lo) = two_prod(hi, PIO2_HI);
    let p_lo = p_lo + (hi * PIO2_LO + lo * PIO2_HI);
    let (r_hi, r_lo) = fast_two_sum(p_hi, p_lo);
    if x.is_sign_negative() {
        ((4 - (q & 3)) & 3, -r_hi, -r_lo)
    } else {
        (q & 3, r_hi, r_lo)
    }
}

/// `sin(x + y)` for `|x| ≤ π/4` (a little more after rounding), `|y| ≤ ulp(x)`.
#[inline]
fn sin_kernel(x: f64, y: f64) -> f64 {
    // (−1)^j / (2j + 1)! for j = 1 … 8, rounded.
    const S: [f64; 8] = [
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5_040.0,
        1.0 / 362_880.0,
        -1.0 / 39_916_800.0,
        1.0 / 6_227_020_800.0,
        -1.0 / 1_307_674_368_000.0,
        1.0 / 355_687_428_096_000.0,
    ];
    let z = x * x;
    let p = S[6] + z * S[7];
    let p = S[5] + z * p;
    let p = S[4] + z * p;
    let p = S[3] + z * p;
    let p = S[2] + z * p;
    let p = S[1] + z * p;
    let p = S[0] + z * p;
    // sin(x + y) = sin x + y cos x + O(y²), cos x = 1 − z/2 + O(z²) (the rest below 2⁻⁵⁹ x).
    x + (x * z * p + (y - y * z * 0.5))
}

/// `cos(x + y)` for `|x| ≤ π/4` (a little more after rounding), `|y| ≤ ulp(x)`.
#[inline]
fn cos_kernel(x: f64, y: f64) -> f64 {
    // (−1)^j / (2j)! for j = 2 … 9, rounded.
    const C: [f64; 8] = [
        1.0 / 24.0,
        -1.0 / 720.0,
        1.0 / 40_320.0,
        -1.0 / 3_628_800.0,
        1.0 / 479_001_600.0,
        -1.0 / 87_178_291_200.0,
        1.0 / 20_922_789_888_000.0,
        -1.0 / 6_402_373_705_728_000.0,
    ];
    let z = x * x;
    let p = C[6] + z * C[7];
    let p = C[5] + z * p;
    let p = C[4] + z * p;
    let p = C[3] + z * p;
    let p = C[2] + z * p;
    let p = C[1] + z * p;
    let p = C[0] + z * p;
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    // (1 − w) − hz is the rounding error of w, exactly (both differences are exact by
    // Sterbenz's lemma); cos(x + y) = cos x − y sin x + O(y²), sin x = x + O(x³).
    w + (((1.0 - w) - hz) + (z * z * p - x * y))
}

/// `(sin x, cos x)` (NaN for NaN and infinities).
#[inline]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() < 7.450_580_596_923_828e-9 {
        // |x| < 2⁻²⁷: sin x rounds to x (which keeps the sign of zero) and cos x to 1.
        return (x, 1.0);
    }
    if x.abs() <= core::f64::consts::FRAC_PI_4 {
        return (sin_kernel(x, 0.0), cos_kernel(x, 0.0));
    }
    if !x.is_finite() {
        return (f64::NAN, f64::NAN);
    }
    let (q, r, y) = reduce(x);
    let (s, c) = (sin_kernel(r, y), cos_kernel(r, y));
    match q {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// `e^x`.
#[inline]
pub(crate) fn exp(x: f64) -> f64 {
    // 1/n! for n = 2 … 13, rounded.
    const E: [f64; 12] = [
        1.0 / 2.0,
        1.0 / 6.0,
        1.0 / 24.0,
        1.0 / 120.0,
        1.0 / 720.0,
        1.0 / 5_040.0,
        1.0 / 40_320.0,
        1.0 / 362_880.0,
        1.0 / 3_628_800.0,
        1.0 / 39_916_800.0,
        1.0 / 479_001_600.0,
        1.0 / 6_227_020_800.0,
    ];
    const LN2_1: f64 = 0.693_147_180_601_954_5; // 32 significant bits
    const LN2_2: f64 = -4.200_915_072_681_084_6e-11;
    const INV_LN2: f64 = core::f64::consts::LOG2_E;
    // e^709.782712893384 is the largest double; below −745.1332191019412 the result rounds to 0.
    if x.is_nan() {
        return x;
    }
    if x > 709.782_712_893_384 {
        return f64::INFINITY;
    }
    if x < -745.133_219_101_941_2 {
        return 0.0;
    }
    let k = (x * INV_LN2 + ROUNDER) - ROUNDER;
    // k L1 is exact (|k| ≤ 1075) and x − k L1 too (for k ≠ 0, x and k L1 are within a factor
    // of 2: Sterbenz); then r + e = x − k L1 − k L2 exactly, k L2 within 2⁻⁵³ of k ln 2 − k L1.
    let (r, e) = two_sum(x - k * LN2_1, -(k * LN2_2));
    let p = E[10] + r * E[11];
    let p = E[9] + r * p;
    let p = E[8] + r * p;
    let p = E[7] + r * p;
    let p = E[6] + r * p;
    let p = E[5] + r * p;
    let p = E[4] + r * p;
    let p = E[3] + r * p;
    let p = E[2] + r * p;
    let p = E[1] + r * p;
    let p = E[0] + r * p;
    // e^(r + e) − 1 = (r + r² p) + e (1 + r) + O(e²).
    let em1 = r + (r * r * p + (e + e * r));
    let y = 1.0 + em1;
    let k = k as i32;
    if k >= -1021 {
        // y 2^k = (2 y) 2^(k−1), both steps exact (2^(k−1) is a normal double for
        // −1021 ≤ k ≤ 1024, and so is the result, y ≥ 1/√2).
        (y * 2.0) * f64::from_bits(((k + 1022) as u64) << 52)
    } else {
        // A subnormal result: y 2^(k+64) exactly, then 2^−64, the one rounding.
        y * f64::from_bits(((k + 64 + 1023) as u64) << 52)
            * f64::from_bits(((1023 - 64) as u64) << 52)
    }
}
