//! The parametric field (feature `parametric`): the curves' derivatives against finite
//! differences, the field's Jacobian, its bounded singular command, closed-loop convergence on a
//! self-intersecting path from anywhere, and Paparazzi's law against a transcription of its code;
//! the same in `(x, y, z, w)` in `three_d`.
#![allow(
    clippy::cast_precision_loss,
    clippy::unreadable_literal,
    clippy::float_cmp,
    missing_docs
)]

use gvf_core::parametric::paparazzi::{Paparazzi, paparazzi_2d};
use gvf_core::parametric::{
    CubicSpline, Curve, CurveEval, Lissajous, Paced, ParametricEllipse, ParametricGains,
    ParametricGuidance, ParametricLaw, ParametricState, Trefoil, min_speed, nearest_w,
    parametric_law,
};
use gvf_core::{GvfError, TargetMotion, Unicycle, Vec2};
use gvf_testkit::Rng;

#[path = "parametric/three_d.rs"]
mod three_d;

fn curves() -> Vec<(&'static str, Box<dyn Curve<f64>>)> {
    let pts = [
        Vec2::new(0.0, 0.0),
        Vec2::new(200.0, 0.0),
        Vec2::new(200.0, 100.0),
        Vec2::new(0.0, 100.0),
        Vec2::new(-50.0, 150.0),
    ];
    vec![
        (
            "trefoil",
            Box::new(Trefoil::new(160.0, 80.0, 1.0, 1.5).unwrap()),
        ),
        (
            "lissajous",
            Box::new(
                Lissajous::new(
                    Vec2::new(150.0, 80.0),
                    Vec2::new(1.0, 2.0),
                    Vec2::new(0.0, -std::f64::consts::FRAC_PI_2),
                )
                .unwrap(),
            ),
        ),
        (
            "ellipse",
            Box::new(ParametricEllipse::new(120.0, 60.0).unwrap()),
        ),
        (
            "spline",
            Box::new(CubicSpline::<f64, 8>::new(&pts).unwrap()),
        ),
        (
            "paced",
            Box::new(Paced::new(Trefoil::new(160.0, 80.0, 0.02, 0.03).unwrap(), -0.01).unwrap()),
        ),
    ]
}

/// `f′` and `f″` of every built-in against central differences of `f` and `f′`.
#[test]
fn curve_derivatives_match_finite_differences() {
    let mut rng = Rng(7);
    for (name, c) in curves() {
        for _ in 0..200 {
            let w = rng.range(-20.0, 20.0);
            let h = 1e-5;
            let (a, b, e) = (c.eval(w - h), c.eval(w + h), c.eval(w));
            let d1 = (b.point - a.point) / (2.0 * h);
            let d2 = (b.tangent - a.tangent) / (2.0 * h);
            let scale1 = e.tangent.norm().max(1.0);
            let scale2 = e.second.norm().max(1.0);
            assert!((d1 - e.tangent).norm() < 1e-6 * scale1, "{name} f' at {w}");
            assert!((d2 - e.second).norm() < 1e-5 * scale2, "{name} f'' at {w}");
        }
    }
}

/// The spline passes through its waypoints, is closed with period n, and `f′`, `f″` are
/// continuous across every knot (C²).
#[test]
fn spline_interpolates_and_is_c2() {
    let pts = [
        Vec2::new(0.0, 0.0),
        Vec2::new(300.0, 20.0),
        Vec2::new(310.0, 200.0),
        Vec2::new(-40.0, 180.0),
    ];
    let s = CubicSpline::<f64, 4>::new(&pts).unwrap();
    assert_eq!(s.period(), Some(4.0));
    for (i, p) in pts.iter().enumerate() {
        let k = i as f64;
        assert!((s.eval(k).point - p).norm() < 1e-9);
        let (lo, hi) = (s.eval(k - 1e-9), s.eval(k + 1e-9));
        assert!(
            (lo.tangent - hi.tangent).norm() < 1e-5,
            "f' jumps at knot {i}"
        );
        assert!(
            (lo.second - hi.second).norm() < 1e-5,
            "f'' jumps at knot {i}"
        );
        assert!((s.eval(k + 4.0).point - p).norm() < 1e-9);
    }
}

/// Bad parameters name the parameter.
#[test]
fn bad_curves_name_the_key() {
    assert_eq!(
        Trefoil::new(80.0, 80.0, 1.0, 1.5),
        Err(GvfError::AmplitudeOrder)
    );
    assert_eq!(
        Trefoil::new(160.0, 80.0, 0.0, 1.5),
        Err(GvfError::NotPositive("w1"))
    );
    assert_eq!(
        Trefoil::new(160.0, f64::NAN, 1.0, 1.5),
        Err(GvfError::NonFinite("amplitude"))
    );
    let two = [Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0)];
    assert_eq!(
        CubicSpline::<f64, 8>::new(&two),
        Err(GvfError::Capacity("waypoints"))
    );
    let repeated = [
        Vec2::new(0.0, 0.0),
        Vec2::new(1.0, 0.0),
        Vec2::new(1.0, 0.0),
    ];
    assert_eq!(
        CubicSpline::<f64, 8>::new(&repeated),
        Err(GvfError::NotRegular("waypoints"))
    );
    assert_eq!(
        ParametricGains::new(0.01, 0.01, 1.0, 1.0),
        Err(GvfError::NotBelowOne("delta"))
    );
    // Paparazzi's default Lissajous shape (equal phases, frequencies of equal parity) stalls.
    let stall =
        Lissajous::new(Vec2::new(100.0, 100.0), Vec2::new(1.0, 3.0), Vec2::zeros()).unwrap();
    assert!(min_speed(&stall, 0.0, std::f64::consts::TAU, 4096).unwrap() < 1e-9);
    let eight = Lissajous::new(
        Vec2::new(100.0, 50.0),
        Vec2::new(1.0, 2.0),
        Vec2::new(0.0, -std::f64::consts::FRAC_PI_2),
    )
    .unwrap();
    assert!(min_speed(&eight, 0.0, std::f64::consts::TAU, 4096).unwrap() > 10.0);
}

fn random_frame(rng: &mut Rng) -> TargetMotion<f64> {
    TargetMotion::new(
        Vec2::new(rng.range(-50.0, 50.0), rng.range(-50.0, 50.0)),
        Vec2::new(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)),
        rng.range(-3.0, 3.0),
        rng.range(-0.02, 0.02),
    )
    .unwrap()
}

/// The field never vanishes (`‖χ‖ ≥ 1`), and its `w` part is never 0 on the path.
#[test]
fn the_field_never_vanishes() {
    let mut rng = Rng(11);
    let gains = ParametricGains::new(0.02, 0.05, 1.0, 0.1).unwrap();
    for (name, c) in curves() {
        for s in [1.0, -1.0] {
            for _ in 0..2000 {
                let eta = Vec2::new(rng.range(-2000.0, 2000.0), rng.range(-2000.0, 2000.0));
                let frame = TargetMotion::<f64>::fixed().state_at(0.0);
                let m = Vec2::new(1.0, 0.0);
                let w = rng.range(-30.0, 30.0);
                let t = parametric_law(
                    &*c,
                    s,
                    &gains,
                    &frame,
                    &eta,
                    &m,
                    w,
                    12.0,
                    &Vec2::zeros(),
                    1e-8,
                );
                let norm = (t.chi_xy.norm_squared() + t.chi_w * t.chi_w).sqrt();
                assert!(norm >= 1.0 - 1e-12, "{name}: |chi| = {norm}");
                assert!(t.rate.is_finite() && t.w_dot.is_finite(), "{name}");
            }
        }
    }
}

/// `ψ̇_d` is the exact rate of the direction of `χ_xy` along the motion `(ṗ, ẇ) = (m_pr, ẇ)`:
/// a finite difference of the angle of `χ_xy` in time, in a moving, turning frame.
#[test]
fn course_rate_is_the_exact_jacobian() {
    let mut rng = Rng(3);
    let gains = ParametricGains::new(0.03, 0.02, 1.0, 0.1).unwrap();
    for (name, c) in curves() {
        let mut checked = 0;
        while checked < 200 {
            let target = random_frame(&mut rng);
            let t0 = rng.range(0.0, 50.0);
            let eta = Vec2::new(rng.range(-300.0, 300.0), rng.range(-300.0, 300.0));
            let psi: f64 = rng.range(-3.0, 3.0);
            let w = rng.range(-10.0, 10.0);
            let (u, wind) = (12.0, Vec2::new(1.0, -2.0));
            let law = |tt: f64, eta: &Vec2<f64>, w: f64| {
                parametric_law(
                    &*c,
                    1.0,
                    &gains,
                    &target.state_at(tt),
                    eta,
                    &Vec2::new(psi.cos(), psi.sin()),
                    w,
                    u,
                    &wind,
                    1e-8,
                )
            };
            let a = law(t0, &eta, w);
            if a.singular {
                continue;
            }
            let h = 1e-6;
            let eta_dot = Vec2::new(psi.cos(), psi.sin()) * u + wind;
            let b = law(t0 + h, &(eta + eta_dot * h), w + a.w_dot * h);
            let bm = law(t0 - h, &(eta - eta_dot * h), w - a.w_dot * h);
            let angle = |v: &Vec2<f64>| v.y.atan2(v.x);
            let mut d = angle(&b.chi_xy) - angle(&bm.chi_xy);
            d = (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
            let fd = d / (2.0 * h);
            assert!(
                (fd - a.psi_dot_d).abs() < 1e-5 * (1.0 + a.psi_dot_d.abs()),
                "{name}: {fd} vs {}",
                a.psi_dot_d
            );
            checked += 1;
        }
    }
}

/// At a point where the horizontal field vanishes (`φ = s K⁻¹ f′`) the law is flagged
/// singular and its outputs stay within the documented bounds.
#[test]
fn singular_points_are_flagged_and_bounded() {
    let gains = ParametricGains::new(0.02, 0.02, 1.0, 0.1).unwrap();
    let c = Trefoil::new(160.0, 80.0, 1.0, 1.5).unwrap();
    let frame = TargetMotion::<f64>::fixed().state_at(0.0);
    for w in [0.0, 0.7, 2.0, 5.5] {
        let e = c.eval(w);
        let eta = e.point + Vec2::new(e.tangent.x / gains.k_x, e.tangent.y / gains.k_y);
        for psi in [0.0_f64, 1.0, 2.5, -2.0] {
            let m = Vec2::new(psi.cos(), psi.sin());
            let t = parametric_law(
                &c,
                1.0,
                &gains,
                &frame,
                &eta,
                &m,
                w,
                12.0,
                &Vec2::zeros(),
                1e-8,
            );
            assert!(t.singular);
            assert!(t.chi_xy.norm() < 1e-9 * e.tangent.norm());
            let bound = 12.0 * t.chi_w.abs() / (gains.delta * e.tangent.norm());
            assert!(t.w_dot.abs() <= bound * (1.0 + 1e-12));
            assert!(t.rate.is_finite() && t.rate.abs() < 100.0);
        }
    }
}

fn fly(
    g: &ParametricGuidance<f64, &dyn Curve<f64>>,
    start: Vec2<f64>,
    heading: f64,
    w0: f64,
    steps: usize,
) -> (f64, usize) {
    let vehicle = Unicycle::new(g_speed(), Vec2::zeros()).unwrap();
    let dt = 0.05;
    let mut state = ParametricState::new(start, heading, w0).unwrap();
    let mut singular = 0;
    for k in 0..steps {
        let (next, ev) = g.step(&vehicle, k as f64 * dt, dt, &state);
        singular += usize::from(ev.terms.singular);
        state = next;
    }
    let last = g.evaluate(steps as f64 * dt, &state);
    (last.terms.error.norm(), singular)
}

fn g_speed() -> f64 {
    12.0
}

/// From random starts and headings, on the trefoil's crossing points and far outside, in a
/// static and in a moving frame, the vehicle converges to the path (not to an offset) with no
/// singular step.
#[test]
fn converges_from_anywhere_with_no_singular_step() {
    let trefoil = Trefoil::new(160.0, 80.0, 0.005, 0.0075).unwrap();
    let curve: &dyn Curve<f64> = &trefoil;
    let period = curve.period().unwrap();
    let gains = ParametricGains::new(0.008, 0.008, 1.0, 0.1).unwrap();
    let moving = TargetMotion::new(Vec2::zeros(), Vec2::new(3.0, 1.0), 0.3, 0.002).unwrap();
    // The crossing points of the trefoil: where two parameters give one point.
    let mut crossings = Vec::new();
    let n = 2000_u32;
    for i in 0..n {
        for j in (i + 50)..n {
            let (wi, wj) = (
                period * f64::from(i) / f64::from(n),
                period * f64::from(j) / f64::from(n),
            );
            if (curve.eval(wi).point - curve.eval(wj).point).norm() < 2.0 && (j - i) < n - 50 {
                crossings.push(curve.eval(wi).point);
            }
        }
    }
    assert!(!crossings.is_empty());
    let mut rng = Rng(2024);
    for target in [TargetMotion::fixed(), moving] {
        let g = ParametricGuidance::new(curve, target, gains, g_speed(), Vec2::zeros()).unwrap();
        let mut starts: Vec<Vec2<f64>> = crossings
            .iter()
            .step_by(crossings.len().div_ceil(3))
            .copied()
            .collect();
        for _ in 0..6 {
            let r = rng.range(0.0, 1500.0);
            let a = rng.range(-3.2, 3.2);
            starts.push(Vec2::new(r * a.cos(), r * a.sin()));
        }
        for start in starts {
            let heading = rng.range(-3.2, 3.2);
            let p0 = target.state_at(0.0).to_frame(&start);
            let w0 = nearest_w(curve, &p0, 0.0, period, 4096);
            let (err, singular) = fly(&g, start, heading, w0, 16_000);
            assert_eq!(singular, 0, "start {start:?}");
            assert!(err < 0.05, "start {start:?}: error {err} m");
        }
    }
}

/// What Paparazzi's `gvf_parametric_control_2D` computes, transcribed here by hand from its code
/// as scalar formulas (cross products instead of its matrix products, no projection: it drops
/// out of `Xᵀ G′ (I − X̂X̂ᵀ)` in the plane).
fn transcription(
    l: f64,
    beta_s: f64,
    kx: f64,
    ky: f64,
    kpsi: f64,
    f: &CurveEval<f64>,
    p: Vec2<f64>,
    v: Vec2<f64>,
    speed: f64,
) -> (f64, f64) {
    let b = beta_s;
    let (e1, e2) = (l * (p.x - f.point.x), l * (p.y - f.point.y));
    let x0 = l * (l * b * f.tangent.x - kx * e1);
    let x1 = l * (l * b * f.tangent.y - ky * e2);
    let x2 = l * (l + b * (kx * e1 * f.tangent.x + ky * e2 * f.tangent.y));
    let nxy = (x0 * x0 + x1 * x1).sqrt();
    let w_dot = speed * x2 / nxy;
    // The rows of its J times [v, ẇ]; only the first two enter.
    let jx = l * (-kx * l) * v.x;
    let jy = l * (-ky * l) * v.y;
    let course = v.x.atan2(v.y);
    let (hx, hy) = (course.sin(), course.cos());
    let first = (x0 * jy - x1 * jx) / (nxy * nxy);
    // hᵀ F′ X = −h_x X_1 + h_y X_0.
    let second = kpsi * (-hx * x1 + hy * x0) / nxy;
    (first - second, w_dot)
}

/// The compatibility option reproduces its outputs to 1e-9 relative on random states.
#[test]
fn paparazzi_matches_its_code() {
    let mut rng = Rng(99);
    let trefoil = Trefoil::new(160.0, 80.0, 0.02, 0.03).unwrap();
    for _ in 0..5000 {
        let s = if rng.next() < 0.5 { 1.0 } else { -1.0 };
        let pp = Paparazzi::new(rng.range(0.05, 1.0), rng.range(0.005, 0.05), s).unwrap();
        let (kx, ky, kpsi) = (
            rng.range(1e-4, 1e-2),
            rng.range(1e-4, 1e-2),
            rng.range(0.2, 2.0),
        );
        let w = rng.range(-5000.0, 5000.0);
        let f = trefoil.eval(pp.beta * s * w);
        let p = Vec2::new(rng.range(-500.0, 500.0), rng.range(-500.0, 500.0));
        let a = rng.range(-3.2, 3.2);
        let v = Vec2::new(a.cos(), a.sin()) * rng.range(5.0, 25.0);
        let speed = v.norm() * rng.range(0.9, 1.1);
        let out = paparazzi_2d(&pp, kx, ky, kpsi, &f, &p, &v, speed);
        let (rate, w_dot) = transcription(pp.l, pp.beta * s, kx, ky, kpsi, &f, p, v, speed);
        let rel = |a: f64, b: f64| (a - b).abs() / a.abs().max(b.abs()).max(1e-300);
        assert!(
            rel(out.heading_rate, rate) < 1e-9,
            "{} vs {rate}",
            out.heading_rate
        );
        assert!(rel(out.w_dot, w_dot) < 1e-9);
    }
}

/// The parameter mapping: Paparazzi's field with `(L, β, s, k)` on `f` is `L²` times the exact
/// field on `g(w) = f(β s w)` with the same `k`, so `ẇ` agrees exactly (`L` drops out) while
/// the rates differ by the Jacobian entries Paparazzi leaves out.
#[test]
fn paparazzi_mapping_gives_the_same_field() {
    let mut rng = Rng(5);
    let trefoil = Trefoil::new(160.0, 80.0, 0.02, 0.03).unwrap();
    let (kx, ky) = (0.001, 0.0015);
    let gains = ParametricGains::new(kx, ky, 1.0, 0.01).unwrap();
    let mut differ = 0;
    for _ in 0..500 {
        let s = if rng.next() < 0.5 { 1.0 } else { -1.0 };
        let pp = Paparazzi::new(rng.range(0.05, 1.0), 0.01, s).unwrap();
        let paced = Paced::new(trefoil, pp.beta * s).unwrap();
        let eta = Vec2::new(rng.range(-300.0, 300.0), rng.range(-300.0, 300.0));
        let psi = rng.range(-3.2, 3.2);
        let w = rng.range(-3000.0, 3000.0);
        let g = ParametricGuidance::new(paced, TargetMotion::fixed(), gains, 12.0, Vec2::zeros())
            .unwrap();
        let state = ParametricState::new(eta, psi, w).unwrap();
        let exact = g.evaluate(0.0, &state);
        let pz =
            ParametricGuidance::new(trefoil, TargetMotion::fixed(), gains, 12.0, Vec2::zeros())
                .unwrap()
                .with_law(ParametricLaw::Paparazzi(pp))
                .unwrap()
                .evaluate(0.0, &state);
        if exact.terms.singular {
            continue;
        }
        assert!((exact.w_dot - pz.w_dot).abs() <= 1e-9 * exact.w_dot.abs().max(1e-3));
        differ += usize::from((exact.rate - pz.rate).abs() > 1e-6);
    }
    assert!(
        differ > 100,
        "the rates should differ (the Jacobian), {differ}"
    );
}

/// The law in `f32`, as firmware flies it: from 400 m outside the trefoil, the same convergence
/// to the path (to f32's resolution of positions and `w`), no singular step.
#[test]
fn converges_in_f32() {
    let trefoil = Trefoil::<f32>::new(160.0, 80.0, 0.005, 0.0075).unwrap();
    let gains = ParametricGains::<f32>::new(0.008, 0.008, 1.0, 0.1).unwrap();
    let target = TargetMotion::<f32>::new(Vec2::zeros(), Vec2::new(3.0, 1.0), 0.3, 0.0).unwrap();
    let g = ParametricGuidance::new(trefoil, target, gains, 12.0, Vec2::zeros()).unwrap();
    let vehicle = Unicycle::<f32>::new(12.0, Vec2::zeros()).unwrap();
    let start = Vec2::new(-400.0_f32, 250.0);
    let period = trefoil.period().unwrap();
    let w0 = nearest_w(
        &trefoil,
        &target.state_at(0.0).to_frame(&start),
        0.0,
        period,
        4096,
    );
    let mut state = ParametricState::new(start, 0.5, w0).unwrap();
    let dt = 0.05_f32;
    let mut singular = 0;
    for k in 0..16_000_u16 {
        let (next, ev) = g.step(&vehicle, f32::from(k) * dt, dt, &state);
        singular += usize::from(ev.terms.singular);
        state = next;
    }
    let last = g.evaluate(800.0, &state);
    assert_eq!(singular, 0);
    assert!(
        last.terms.error.norm() < 0.05,
        "{}",
        last.terms.error.norm()
    );
}

/// No NaN anywhere, in `f32` and `f64`: every curve, both directions, any frame, position,
/// heading and `w`, singular points included, gives finite `ẇ` and rate.
macro_rules! finite_everywhere {
    ($name:ident, $T:ty) => {
        mod $name {
            use super::*;
            use gvf_core::math::lit;
            use proptest::prelude::*;
            type T = $T;

            proptest! {
                #![proptest_config(gvf_testkit::proptest_config(2000))]

                #[test]
                fn law_is_finite_everywhere(
                    x in -3000.0..3000.0f64, y in -3000.0..3000.0f64, psi in -4.0..4.0f64,
                    w in -2000.0..2000.0f64, t in 0.0..300.0f64, which in 0..4u8,
                    vx in -5.0..5.0f64, turn in -0.05..0.05f64, backwards in any::<bool>(),
                ) {
                    let v = |a: f64, b: f64| Vec2::<T>::new(lit(a), lit(b));
                    let target = TargetMotion::<T>::new(v(10.0, -20.0), v(vx, 1.0), lit(0.4), lit(turn)).unwrap();
                    let gains = ParametricGains::<T>::new(lit(0.008), lit(0.012), lit(1.0), lit(0.1)).unwrap();
                    let pts = [v(0.0, 0.0), v(300.0, 0.0), v(300.0, 100.0), v(0.0, 100.0)];
                    let eval = |c: &dyn Curve<T>| {
                        let s: T = if backwards { lit(-1.0) } else { lit(1.0) };
                        let frame = target.state_at(lit(t));
                        let (sin, cos) = (psi.sin(), psi.cos());
                        parametric_law(c, s, &gains, &frame, &v(x, y), &v(cos, sin), lit(w), lit(12.0), &v(1.0, 2.0), lit(1e-4))
                    };
                    let terms = match which {
                        0 => eval(&Trefoil::<T>::new(lit(160.0), lit(80.0), lit(0.005), lit(0.0075)).unwrap()),
                        1 => eval(&Lissajous::<T>::new(v(200.0, 100.0), v(0.004, 0.008), v(0.0, -1.5)).unwrap()),
                        2 => eval(&Paced::new(ParametricEllipse::<T>::new(lit(120.0), lit(60.0)).unwrap(), lit(0.01)).unwrap()),
                        _ => eval(&Paced::new(CubicSpline::<T, 4>::new(&pts).unwrap(), lit(0.005)).unwrap()),
                    };
                    prop_assert!(terms.rate.is_finite() && terms.w_dot.is_finite());
                    prop_assert!(terms.psi_dot_d.is_finite() && terms.sin_error.abs() <= lit::<T>(1.0) + lit::<T>(1e-5));
                }
            }
        }
    };
}
finite_everywhere!(finite_f64, f64);
finite_everywhere!(finite_f32, f32);

/// Every length beyond `Real::MAX_LENGTH` and every non-finite parameter of a curve is refused
/// at construction, naming it (as the level-set kinds are), in both precisions; the largest
/// length is accepted.
#[test]
fn curves_refuse_lengths_beyond_the_limit_and_non_finite_parameters() {
    use gvf_core::Real;
    macro_rules! each {
        ($t:ty) => {{
            let max = <$t as Real>::MAX_LENGTH;
            let far = max * 4.0;
            let v = |x: $t, y: $t| Vec2::new(x, y);
            for (bad, name) in [
                (far, GvfError::OutOfRange("semi_major")),
                (<$t>::INFINITY, GvfError::NonFinite("semi_major")),
            ] {
                assert_eq!(ParametricEllipse::<$t>::new(bad, 1.0).unwrap_err(), name);
            }
            assert_eq!(
                ParametricEllipse::<$t>::new(1.0, far).unwrap_err(),
                GvfError::OutOfRange("semi_minor")
            );
            assert!(ParametricEllipse::<$t>::new(max, max).is_ok());
            assert_eq!(
                Trefoil::<$t>::new(far, 1.0, 1.0, 1.5).unwrap_err(),
                GvfError::OutOfRange("radius")
            );
            assert!(Trefoil::<$t>::new(max, 1.0, 1.0, 1.5).is_ok());
            for (w1, w2, name) in [(<$t>::NAN, 1.5, "w1"), (1.0, <$t>::INFINITY, "w2")] {
                assert_eq!(
                    Trefoil::<$t>::new(160.0, 80.0, w1, w2).unwrap_err(),
                    GvfError::NonFinite(name)
                );
            }
            for amplitude in [v(far, 1.0), v(1.0, -far)] {
                assert_eq!(
                    Lissajous::<$t>::new(amplitude, v(1.0, 2.0), v(0.0, 0.0)).unwrap_err(),
                    if amplitude.y < 0.0 {
                        GvfError::NotPositive("amplitude")
                    } else {
                        GvfError::OutOfRange("amplitude")
                    }
                );
            }
            assert_eq!(
                Lissajous::<$t>::new(v(1.0, far), v(1.0, 2.0), v(0.0, 0.0)).unwrap_err(),
                GvfError::OutOfRange("amplitude")
            );
            for (frequency, phase, name) in [
                (v(<$t>::NAN, 2.0), v(0.0, 0.0), "frequency"),
                (v(1.0, 2.0), v(0.0, <$t>::NEG_INFINITY), "phase"),
            ] {
                assert_eq!(
                    Lissajous::<$t>::new(v(1.0, 1.0), frequency, phase).unwrap_err(),
                    GvfError::NonFinite(name)
                );
            }
            assert!(Lissajous::<$t>::new(v(max, max), v(1.0, 2.0), v(0.0, 0.5)).is_ok());
            for corner in [v(far, 0.0), v(0.0, -far)] {
                let points = [v(0.0, 0.0), corner, v(10.0, 10.0)];
                assert_eq!(
                    CubicSpline::<$t, 8>::new(&points).unwrap_err(),
                    GvfError::OutOfRange("waypoints")
                );
            }
            let points = [v(0.0, 0.0), v(<$t>::NAN, 0.0), v(10.0, 10.0)];
            assert_eq!(
                CubicSpline::<$t, 8>::new(&points).unwrap_err(),
                GvfError::NonFinite("waypoints")
            );
            let ellipse = ParametricEllipse::<$t>::new(10.0, 5.0).unwrap();
            for (pace, e) in [
                (<$t>::NAN, GvfError::NonFinite("pace")),
                (<$t>::INFINITY, GvfError::NonFinite("pace")),
                (0.0, GvfError::NotPositive("pace")),
            ] {
                assert_eq!(Paced::new(ellipse, pace).unwrap_err(), e);
            }
        }};
    }
    each!(f32);
    each!(f64);
}
