//! The `f32` sine and cosine the law calls (`Real::sincos`, `f32` and integer arithmetic only)
//! against the `f64` float library at the same (exactly representable) argument, over the
//! whole `f32` range: a dense grid of a few turns, every binary exponent, and the floats
//! nearest to multiples of `π/2` (where the argument reduction cancels most).

use gvf_core::Real;

/// The largest error allowed in `sin` or `cos`, absolute (both are at most 1 in magnitude):
/// two units in the last place of a value near 1.
const TOLERANCE: f64 = 2.0 * f32::EPSILON as f64;

/// The larger of the errors of `sin x` and `cos x`.
fn error(x: f32) -> f64 {
    let (s, c) = x.sincos();
    let (s64, c64) = f64::from(x).sin_cos();
    (f64::from(s) - s64).abs().max((f64::from(c) - c64).abs())
}

/// The worst error over `xs`, with its argument.
fn worst(xs: impl Iterator<Item = f32>) -> (f64, f32) {
    xs.map(|x| (error(x), x))
        .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a })
}

/// xorshift64*: a fixed sequence of 64-bit numbers.
fn sequence(mut state: u64) -> impl Iterator<Item = u64> {
    core::iter::repeat_with(move || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        state.wrapping_mul(0x2545_f491_4f6c_dd1d)
    })
}

#[test]
fn ten_turns_on_a_dense_grid() {
    let n = 400_000;
    let xs = (0..=n).map(|i| (-10.0 + 20.0 * f64::from(i) / f64::from(n)) * std::f64::consts::TAU);
    let (e, x) = worst(xs.map(|x| x as f32));
    assert!(e <= TOLERANCE, "error {e:e} at x = {x:e}");
}

#[test]
fn every_exponent_to_the_largest_float() {
    let mut bits = sequence(0x9e37_79b9_7f4a_7c15);
    let xs = (0..=254u32).flat_map(|exponent| {
        let draws: Vec<u32> = bits.by_ref().take(200).map(|b| (b >> 40) as u32).collect();
        draws.into_iter().map(move |d| {
            // Sign from the draw's top bit, then the exponent, then 23 significand bits.
            f32::from_bits((d & 0x8000_0000) | (exponent << 23) | (d & 0x007f_ffff))
        })
    });
    let (e, x) = worst(xs.chain([f32::MAX, -f32::MAX, f32::MIN_POSITIVE, 1e-45]));
    assert!(e <= TOLERANCE, "error {e:e} at x = {x:e}");
}

#[test]
fn next_to_multiples_of_a_quarter_turn() {
    // The float nearest to k π/2 and its neighbours, for k up to 2^20 and a spread of larger k.
    let ks = (1..=1u64 << 20).chain(sequence(7).take(200_000).map(|b| b >> 24));
    let xs = ks.flat_map(|k| {
        let x = (k as f64 * std::f64::consts::FRAC_PI_2) as f32;
        let b = x.to_bits();
        [f32::from_bits(b - 1), x, f32::from_bits(b + 1), -x]
    });
    let (e, x) = worst(xs);
    assert!(e <= TOLERANCE, "error {e:e} at x = {x:e}");
}

#[test]
fn zero_keeps_its_sign_and_non_finite_gives_nan() {
    assert_eq!(0.0f32.sincos(), (0.0, 1.0));
    let (s, c) = (-0.0f32).sincos();
    assert!(s == 0.0 && s.is_sign_negative() && c == 1.0);
    for x in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let (s, c) = x.sincos();
        assert!(s.is_nan() && c.is_nan(), "{x}: ({s}, {c})");
    }
}

/// `f64` keeps the float library's, bit for bit (the golden runs depend on it).
#[test]
fn double_is_the_float_library() {
    for x in [0.0, 0.5, -2.0, 1e6, 3.0e300] {
        assert_eq!(Real::sincos(x), f64::sin_cos(x));
    }
}
