//! The `f64` sine, cosine and exponential the law calls (`Real::sincos`, `Real::exponential`:
//! gvf's own, IEEE 754 operations only) against double-double references (about 106 bits,
//! the argument reduced with `π/2` and `ln 2` to about 230 bits), in units in the last place of
//! the correctly rounded result. Each check runs `CASES` inputs per family in the normal
//! suite; `--ignored` runs the long mode, 10⁷ per family:
//! `cargo test --release -p gvf-core --test lib float64 -- --include-ignored`.
//! Arguments beyond Cody–Waite's range (`|x| ≥ 2¹⁹ π/2`, Payne–Hanek) are compared with the
//! `libm` crate (musl's, whose reduction is exact there and whose kernels are within 1 ulp).
//! A recorded hash of the bits of every result over a fixed set of inputs checks that a
//! platform gives the very bits of x86-64.

use std::fmt::Write as _;

use gvf_core::Real;

/// Inputs per family in the normal suite.
const CASES: usize = 200_000;
/// Inputs per family in the long mode.
const LONG: usize = 10_000_000;

/// The documented bound, ulp.
const BOUND: f64 = 2.0;

/// An unevaluated sum `hi + lo`, `|lo| ≤ ulp(hi) / 2`.
#[derive(Clone, Copy, Debug)]
struct Dd(f64, f64);

fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    Dd(s, (a - (s - bb)) + (b - bb))
}

fn two_prod(a: f64, b: f64) -> Dd {
    let p = a * b;
    Dd(p, a.mul_add(b, -p))
}

impl Dd {
    fn add(self, o: Dd) -> Dd {
        let s = two_sum(self.0, o.0);
        let t = two_sum(self.1, o.1);
        let s = two_sum(s.0, s.1 + t.0);
        two_sum(s.0, s.1 + t.1)
    }
    fn neg(self) -> Dd {
        Dd(-self.0, -self.1)
    }
    fn mul(self, o: Dd) -> Dd {
        let p = two_prod(self.0, o.0);
        two_sum(p.0, p.1 + (self.0 * o.1 + self.1 * o.0))
    }
    fn div_f64(self, b: f64) -> Dd {
        let q1 = self.0 / b;
        let r = self.add(two_prod(q1, b).neg());
        let q2 = r.0 / b;
        let r = r.add(two_prod(q2, b).neg());
        let q3 = r.0 / b;
        two_sum(q1, q2).add(Dd(q3, 0.0))
    }
}

/// `π/2` and `ln 2`, each as six parts of 33 significant bits and a rounded rest.
const PIO2: [f64; 7] = [
    1.5707963267341256,
    6.077100506303966e-11,
    2.0222662487111665e-21,
    8.478427660348229e-32,
    2.0670321098684437e-43,
    -4.2044856255293213e-54,
    -2.5650587247459237e-65,
];
const LN2: [f64; 7] = [
    0.6931471806019545,
    -4.200915072890502e-11,
    2.094174429075368e-21,
    1.9470450922716674e-31,
    1.0908259039915157e-41,
    2.5800148023359644e-52,
    -7.070802356393969e-63,
];

/// `x − k c` as a double-double, `c` given in parts (`k` an integer below `2²⁰`: each `k cᵢ`
/// is exact).
fn reduce(x: f64, k: f64, c: &[f64; 7]) -> Dd {
    c.iter()
        .fold(Dd(x, 0.0), |r, &ci| r.add(two_prod(k, ci).neg()))
}

/// `Σ_{n ≥ n0, step 2 or 1} r^n / n!` with alternating signs for `sin`/`cos`.
fn series(r: Dd, first: Dd, n0: u32, step: u32, alternate: bool) -> Dd {
    let rr = if step == 2 { r.mul(r) } else { r };
    let mut term = first;
    let mut sum = first;
    let mut n = n0;
    while term.0.abs() > 1e-40 * sum.0.abs().max(1e-300) {
        let mut next = term.mul(rr);
        for i in 1..=step {
            next = next.div_f64(f64::from(n + i));
        }
        n += step;
        term = if alternate { next.neg() } else { next };
        sum = sum.add(term);
    }
    sum
}

/// `(sin x, cos x)` in double-double for `|x| < 2¹⁹ π/2`.
fn sin_cos_ref(x: f64) -> (Dd, Dd) {
    let k = (x * std::f64::consts::FRAC_2_PI).round();
    let r = reduce(x, k, &PIO2);
    let s = series(r, r, 1, 2, true);
    let c = series(r, Dd(1.0, 0.0), 0, 2, true);
    match (k as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, s.neg()),
        2 => (s.neg(), c.neg()),
        _ => (c.neg(), s),
    }
}

/// `e^x` in double-double (its value `hi + lo` times `2^k`, returned scaled) for
/// `−745 < x < 709.7`.
fn exp_ref(x: f64) -> (Dd, i32) {
    let k = (x * std::f64::consts::LOG2_E).round();
    let r = reduce(x, k, &LN2);
    (series(r, Dd(1.0, 0.0), 0, 1, false), k as i32)
}

/// The distance from `got` to `exact` in units in the last place of `exact` (the spacing of
/// doubles at `exact`, subnormal spacing `2⁻¹⁰⁷⁴` below the normal range).
fn ulps(got: f64, exact: Dd, scale: i32) -> f64 {
    let e = exact.0;
    if e == 0.0 {
        return if got == 0.0 { 0.0 } else { f64::INFINITY };
    }
    let exponent = e.abs().log2().floor() as i32 + scale;
    let ulp_exp = (exponent - 52).max(-1074);
    // (got 2^−scale − e − lo) / 2^(ulp_exp − scale)
    let g = ldexp(got, -scale);
    ldexp(((g - e) - exact.1).abs(), scale - ulp_exp)
}

/// `x 2^n`, in steps that stay within the exponent range.
fn ldexp(x: f64, n: i32) -> f64 {
    let half = n / 2;
    x * 2f64.powi(half) * 2f64.powi(n - half)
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

/// Uniform in `[lo, hi)` from 64 random bits.
fn uniform(b: u64, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * ((b >> 11) as f64 / (1u64 << 53) as f64)
}

/// The sine and cosine families: uniform over ten turns, random bits over every exponent from
/// `2⁻³⁰` to `2¹⁹`, and the doubles nearest to multiples of `π/2` up to `2¹⁹ π/2` (where the
/// reduction cancels most).
fn trig_inputs(n: usize) -> Vec<(&'static str, Vec<f64>)> {
    let turns = sequence(1)
        .take(n)
        .map(|b| uniform(b, -10.0, 10.0) * std::f64::consts::TAU)
        .collect();
    let exponents = sequence(2)
        .take(n)
        .map(|b| {
            let e = 993 + (b >> 58) % 50; // 2^−30 … 2^19
            let x = f64::from_bits((e << 52) | (b & ((1 << 52) - 1)));
            if b >> 63 == 1 { -x } else { x }
        })
        .filter(|x| x.abs() < 823_549.0)
        .collect();
    let quarter_turns = sequence(3)
        .take(n / 3)
        .flat_map(|b| {
            let k = (b >> 45) as f64; // up to 2^19
            let x = k * std::f64::consts::FRAC_PI_2;
            [x, x.next_up(), x.next_down()]
        })
        .filter(|x| x.abs() < 823_549.0 && *x != 0.0)
        .collect();
    vec![
        ("ten turns", turns),
        ("every exponent", exponents),
        ("next to k pi/2", quarter_turns),
    ]
}

/// The exponential's families: the whole finite range, `[−1, 1]`, the law's `[−60, 0]`, the
/// subnormal results, and the doubles next to `(k + 1/2) ln 2` (where the reduction's `k`
/// changes).
fn exp_inputs(n: usize) -> Vec<(&'static str, Vec<f64>)> {
    let range = |seed, lo, hi| sequence(seed).take(n).map(move |b| uniform(b, lo, hi));
    let halfway = sequence(9)
        .take(n / 3)
        .flat_map(|b| {
            let k = ((b >> 53) % 2100) as f64 - 1075.0;
            let x = (k + 0.5) * std::f64::consts::LN_2;
            [x, x.next_up(), x.next_down()]
        })
        .filter(|x| (-745.0..709.7).contains(x))
        .collect();
    vec![
        ("whole range", range(5, -745.0, 709.7).collect()),
        ("[-1, 1]", range(6, -1.0, 1.0).collect()),
        ("[-60, 0]", range(7, -60.0, 0.0).collect()),
        ("subnormal results", range(8, -745.0, -708.4).collect()),
        ("next to (k + 1/2) ln 2", halfway),
    ]
}

/// The largest error of `sin`/`cos` and of `exp` over their families, with the argument, each
/// asserted within the bound; returns the worst errors for the message.
fn check(n: usize) -> String {
    let mut report = String::new();
    for (name, xs) in trig_inputs(n) {
        let mut worst = (0.0f64, 0.0);
        for &x in &xs {
            let (s, c) = x.sincos();
            let (rs, rc) = sin_cos_ref(x);
            let e = ulps(s, rs, 0).max(ulps(c, rc, 0));
            if e > worst.0 {
                worst = (e, x);
            }
        }
        assert!(
            worst.0 <= BOUND,
            "sin/cos, {name}: {} ulp at x = {:e}",
            worst.0,
            worst.1
        );
        let _ = writeln!(
            report,
            "sin/cos {name}: {:.3} ulp at {:e}",
            worst.0, worst.1
        );
    }
    for (name, xs) in exp_inputs(n) {
        let mut worst = (0.0f64, 0.0);
        for &x in &xs {
            let (r, k) = exp_ref(x);
            let e = ulps(x.exponential(), r, k);
            if e > worst.0 {
                worst = (e, x);
            }
        }
        assert!(
            worst.0 <= BOUND,
            "exp, {name}: {} ulp at x = {:e}",
            worst.0,
            worst.1
        );
        let _ = writeln!(report, "exp {name}: {:.3} ulp at {:e}", worst.0, worst.1);
    }
    report
}

#[test]
fn within_the_bound_of_a_double_double_reference() {
    println!("{}", check(CASES));
}

#[test]
#[ignore = "the long mode: 10^7 inputs per family, 5 to 30 minutes in release"]
fn within_the_bound_of_a_double_double_reference_long() {
    println!("{}", check(LONG));
}

#[test]
fn huge_arguments_agree_with_musl() {
    // Every exponent from 2^19 to the largest double, random significands.
    let mut worst = (0.0f64, 0.0);
    for b in sequence(4).take(CASES) {
        let e = 1042 + (b >> 53) % 982;
        let x = f64::from_bits((e << 52) | (b & ((1 << 52) - 1)));
        let x = if b >> 63 == 1 { -x } else { x };
        let (s, c) = x.sincos();
        let (ms, mc) = (libm::sin(x), libm::cos(x));
        let ulp = |v: f64| (v.abs().next_up() - v.abs()).max(f64::from_bits(1));
        let e = ((s - ms).abs() / ulp(ms)).max((c - mc).abs() / ulp(mc));
        if e > worst.0 {
            worst = (e, x);
        }
    }
    // Each within 1 ulp of the exact value, so within 2 of each other.
    assert!(
        worst.0 <= BOUND,
        "{} ulp from musl at x = {:e}",
        worst.0,
        worst.1
    );
    for x in [f64::MAX, -f64::MAX, 1e300, 823_549.664_582_642_7, 823_550.0] {
        let (s, c) = x.sincos();
        assert!((s - libm::sin(x)).abs() <= 2.0 * f64::EPSILON, "sin {x:e}");
        assert!((c - libm::cos(x)).abs() <= 2.0 * f64::EPSILON, "cos {x:e}");
    }
}

#[test]
fn special_values() {
    assert_eq!(0.0f64.sincos(), (0.0, 1.0));
    let (s, c) = (-0.0f64).sincos();
    assert!(s == 0.0 && s.is_sign_negative() && c == 1.0);
    assert_eq!(f64::from_bits(1).sincos(), (f64::from_bits(1), 1.0));
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let (s, c) = x.sincos();
        assert!(s.is_nan() && c.is_nan(), "{x}: ({s}, {c})");
    }
    assert_eq!(0.0f64.exponential(), 1.0);
    assert_eq!((-0.0f64).exponential(), 1.0);
    assert_eq!(1.0f64.exponential(), std::f64::consts::E);
    assert_eq!(f64::INFINITY.exponential(), f64::INFINITY);
    assert_eq!(f64::NEG_INFINITY.exponential(), 0.0);
    assert_eq!(710.0f64.exponential(), f64::INFINITY);
    assert_eq!((-746.0f64).exponential(), 0.0);
    assert_eq!((-745.0f64).exponential(), f64::from_bits(1));
    assert!(f64::NAN.exponential().is_nan());
    // The largest argument with a finite result, near the top of the range.
    let top = 709.782_712_893_384f64.exponential();
    assert!(top.is_finite() && (top - libm::exp(709.782_712_893_384)).abs() <= top * f64::EPSILON);
}

/// FNV-1a over the bits of `sin`, `cos` and `exp` of a fixed set of inputs from every range.
fn bits_hash() -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    let mut eat = |v: f64| {
        for byte in v.to_bits().to_le_bytes() {
            h = (h ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3);
        }
    };
    for b in sequence(11).take(100_000) {
        // Any finite double (random bits), then one in the law's ranges.
        let x = f64::from_bits(b & !(0x7ff << 52) | (((b >> 52) & 0x7ff) % 0x7ff) << 52);
        let (s, c) = x.sincos();
        eat(s);
        eat(c);
        let y = uniform(b, -20.0, 20.0);
        let (s, c) = y.sincos();
        eat(s);
        eat(c);
        eat(uniform(b, -745.0, 709.0).exponential());
    }
    h
}

#[test]
fn the_same_bits_as_on_x86_64() {
    // Recorded on x86-64 (Linux); an IEEE 754 platform without fused contraction gives the
    // same. A difference here is a platform whose doubles are not IEEE 754's.
    assert_eq!(bits_hash(), RECORDED, "{:#018x}", bits_hash());
}

const RECORDED: u64 = 0x7ccd_7bc1_46f6_4526;
