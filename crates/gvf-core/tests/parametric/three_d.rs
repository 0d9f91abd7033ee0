//! The field in `(x, y, z, w)`: the 3-D curves, the exact Jacobian of the horizontal law, the
//! climb command and its limit, the bounded singular command, convergence from anywhere, and
//! Paparazzi's 3-D law against a transcription of its code.

use gvf_core::math::lit;
use gvf_core::parametric::paparazzi::{Paparazzi, paparazzi_3d};
use gvf_core::parametric::{
    Curve3, CurveEval3, Helix, Lissajous3, Paced, ParametricGains, ParametricGains3,
    ParametricGuidance3, ParametricLaw, ParametricState3, TiltedEllipse, min_horizontal_speed,
    nearest_w3, parametric_law_3d,
};
use gvf_core::{GvfError, TargetMotion, Unicycle, Vec2, Vec3};
use gvf_testkit::Rng;

fn curves3() -> Vec<(&'static str, Box<dyn Curve3<f64>>)> {
    vec![
        ("helix", Box::new(Helix::new(150.0, 100.0, 5.0).unwrap())),
        (
            "tilted ellipse",
            Box::new(TiltedEllipse::new(80.0, 40.0, 80.0, 0.7).unwrap()),
        ),
        (
            "lissajous",
            Box::new(
                Lissajous3::new(
                    Vec3::new(200.0, 100.0, 20.0),
                    Vec3::new(1.0, 2.0, 1.0),
                    Vec3::new(0.0, -std::f64::consts::FRAC_PI_2, 0.3),
                    120.0,
                )
                .unwrap(),
            ),
        ),
        (
            "paced",
            Box::new(
                Paced::new(TiltedEllipse::new(80.0, 40.0, 60.0, 0.0).unwrap(), -0.01).unwrap(),
            ),
        ),
    ]
}

/// `f′` and `f″` of every 3-D built-in against central differences of `f` and `f′`, and the
/// period of the closed ones.
#[test]
fn curve3_derivatives_match_finite_differences() {
    let mut rng = Rng(31);
    for (name, c) in curves3() {
        for _ in 0..200 {
            let w = rng.range(-40.0, 40.0);
            let h = 1e-5;
            let (e, a, b) = (c.eval(w), c.eval(w + h), c.eval(w - h));
            let d1 = (a.point - b.point) / (2.0 * h);
            let d2 = (a.tangent - b.tangent) / (2.0 * h);
            assert!(
                (d1 - e.tangent).norm() < 1e-5 * (1.0 + e.tangent.norm()),
                "{name}"
            );
            assert!(
                (d2 - e.second).norm() < 1e-5 * (1.0 + e.second.norm()),
                "{name}"
            );
            if let Some(p) = c.period() {
                assert!((c.eval(w + p).point - e.point).norm() < 1e-9 * (1.0 + e.point.norm()));
            }
        }
    }
    let lj = Lissajous3::new(
        Vec3::new(1.0, 1.0, 1.0),
        Vec3::new(2.0, 3.0, 0.5),
        Vec3::zeros(),
        0.0,
    )
    .unwrap();
    assert!((lj.period().unwrap() - 2.0 * std::f64::consts::TAU).abs() < 1e-12);
}

/// The tilted ellipse and the 3-D Lissajous are the curves of Paparazzi's
/// `gvf_parametric_3d_ellipse_info` and `gvf_parametric_3d_lissajous_info` (centred, `α = 0`
/// for the Lissajous), transcribed here, at `θ = β s w`.
#[test]
fn builtins_are_paparazzis_curves() {
    let mut rng = Rng(8);
    for _ in 0..500 {
        let (r, zl, zh, alpha) = (
            rng.range(10.0, 300.0),
            rng.range(10.0, 50.0),
            rng.range(50.0, 200.0),
            rng.range(-3.0, 3.0),
        );
        let th: f64 = rng.range(-50.0, 50.0);
        let ours = TiltedEllipse::new(r, zl, zh, alpha).unwrap().eval(th);
        let theirs = CurveEval3 {
            point: Vec3::new(
                r * th.cos(),
                r * th.sin(),
                0.5 * (zh + zl + (zl - zh) * (alpha - th).sin()),
            ),
            tangent: Vec3::new(
                -r * th.sin(),
                r * th.cos(),
                -0.5 * (zl - zh) * (alpha - th).cos(),
            ),
            second: Vec3::new(
                -r * th.cos(),
                -r * th.sin(),
                -0.5 * (zl - zh) * (alpha - th).sin(),
            ),
        };
        for (a, b) in [
            (ours.point, theirs.point),
            (ours.tangent, theirs.tangent),
            (ours.second, theirs.second),
        ] {
            assert!((a - b).norm() < 1e-12 * (1.0 + b.norm()));
        }
        let (c, k, d) = (
            Vec3::new(
                rng.range(10.0, 99.0),
                rng.range(10.0, 99.0),
                rng.range(1.0, 30.0),
            ),
            Vec3::new(
                rng.range(0.5, 3.0),
                rng.range(0.5, 3.0),
                rng.range(0.5, 3.0),
            ),
            Vec3::new(
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
            ),
        );
        let zo = rng.range(50.0, 150.0);
        let ours = Lissajous3::new(c, k, d, zo).unwrap().eval(th);
        for i in 0..3 {
            let a = k[i] * th + d[i];
            let base = if i == 2 { zo } else { 0.0 };
            assert!((ours.point[i] - (c[i] * a.cos() + base)).abs() < 1e-9);
            assert!((ours.tangent[i] + k[i] * c[i] * a.sin()).abs() < 1e-9);
            assert!((ours.second[i] + k[i] * k[i] * c[i] * a.cos()).abs() < 1e-9);
        }
    }
}

/// Bad parameters name their key; Paparazzi's default 3-D Lissajous (all frequencies 1, all
/// phases 0) is a back-and-forth segment whose horizontal speed reaches 0, which
/// `min_horizontal_speed` reports so that a front end can refuse it.
#[test]
fn bad_curves3_name_the_key() {
    let err = TiltedEllipse::new(80.0, 90.0, 40.0, 0.0).unwrap_err();
    assert_eq!(err, GvfError::AltitudeOrder);
    assert_eq!(err.parameter(), "z_low");
    assert_eq!(
        TiltedEllipse::new(0.0, 40.0, 40.0, 0.0).unwrap_err(),
        GvfError::NotPositive("radius")
    );
    assert_eq!(
        Helix::new(50.0, f64::NAN, 1.0).unwrap_err(),
        GvfError::NonFinite("altitude")
    );
    assert_eq!(
        Lissajous3::new(
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(1.0, 1.0, 1.0),
            Vec3::zeros(),
            0.0
        )
        .unwrap_err(),
        GvfError::NotPositive("amplitude")
    );
    let default = Lissajous3::new(
        Vec3::new(80.0, 80.0, 80.0),
        Vec3::new(1.0, 1.0, 1.0),
        Vec3::zeros(),
        10.0,
    )
    .unwrap();
    let least = min_horizontal_speed(&default, 0.0, std::f64::consts::TAU, 4096).unwrap();
    assert!(least < 1e-9, "{least}");
    let helix = Helix::new(150.0, 100.0, 5.0).unwrap();
    let least: f64 = min_horizontal_speed(&helix, -10.0, 10.0, 100).unwrap();
    assert!((least - 150.0).abs() < 1e-9);
}

fn gains3() -> ParametricGains3<f64> {
    ParametricGains3::new(
        ParametricGains::new(0.03, 0.02, 1.0, 0.1).unwrap(),
        0.025,
        1.0,
    )
    .unwrap()
}

#[allow(clippy::too_many_arguments)]
fn law3(
    c: &dyn Curve3<f64>,
    s: f64,
    gains: &ParametricGains3<f64>,
    target: &TargetMotion<f64>,
    t: f64,
    eta: &Vec2<f64>,
    z: f64,
    psi: f64,
    w: f64,
) -> gvf_core::parametric::ParametricTerms3<f64> {
    parametric_law_3d(
        c,
        s,
        gains,
        &target.state_at(t),
        eta,
        z,
        &Vec2::new(psi.cos(), psi.sin()),
        w,
        12.0,
        &Vec2::new(1.0, -2.0),
        1e-8,
    )
}

/// The 3-D field never vanishes (`‖χ‖ ≥ 1`) and the law is finite everywhere.
#[test]
fn the_field_never_vanishes_3d() {
    let mut rng = Rng(12);
    let gains = gains3();
    let frame = TargetMotion::<f64>::fixed();
    for (name, c) in curves3() {
        for s in [1.0, -1.0] {
            for _ in 0..2000 {
                let eta = Vec2::new(rng.range(-2000.0, 2000.0), rng.range(-2000.0, 2000.0));
                let (z, psi, w) = (
                    rng.range(-500.0, 500.0),
                    rng.range(-3.2, 3.2),
                    rng.range(-30.0, 30.0),
                );
                let t = law3(&*c, s, &gains, &frame, 0.0, &eta, z, psi, w);
                let h = &t.horizontal;
                let norm = (h.chi_xy.norm_squared() + t.chi_z * t.chi_z + h.chi_w * h.chi_w).sqrt();
                assert!(norm >= 1.0 - 1e-12, "{name}: |chi| = {norm}");
                assert!(h.rate.is_finite() && h.w_dot.is_finite() && t.climb_rate.is_finite());
            }
        }
    }
}

/// `ψ̇_d` is the exact rate of the direction of `χ_xy` along the motion (`ṗ`, `ż` the climb
/// command, `ẇ`), in a moving, turning frame; `ẇ` and the climb are `‖m_pr‖ / ‖χ_xy‖` times
/// `χ_w` and `k_climb χ_z`, so that a vehicle flying along `χ_xy` follows the 3-D field.
#[test]
fn course_rate_is_the_exact_jacobian_3d() {
    let mut rng = Rng(4);
    let gains = gains3();
    for (name, c) in curves3() {
        let mut checked = 0;
        while checked < 200 {
            let target = TargetMotion::new(
                Vec2::new(rng.range(-50.0, 50.0), rng.range(-50.0, 50.0)),
                Vec2::new(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)),
                rng.range(-3.0, 3.0),
                rng.range(-0.02, 0.02),
            )
            .unwrap();
            let t0 = rng.range(0.0, 50.0);
            let eta = Vec2::new(rng.range(-300.0, 300.0), rng.range(-300.0, 300.0));
            let (z, psi, w) = (
                rng.range(0.0, 200.0),
                rng.range(-3.0, 3.0),
                rng.range(-10.0, 10.0),
            );
            let s = if rng.next() < 0.5 { 1.0 } else { -1.0 };
            let a = law3(&*c, s, &gains, &target, t0, &eta, z, psi, w);
            if a.horizontal.singular {
                continue;
            }
            let n = a.horizontal.chi_xy.norm();
            let speed = a.horizontal.m_pr.norm();
            assert!(
                (a.horizontal.w_dot - speed * a.horizontal.chi_w / n).abs()
                    < 1e-9 * (1.0 + a.horizontal.w_dot.abs())
            );
            assert!((a.climb_rate - speed * a.chi_z / n).abs() < 1e-9 * (1.0 + a.climb_rate.abs()));
            let h = 1e-6;
            let eta_dot = Vec2::new(psi.cos(), psi.sin()) * 12.0 + Vec2::new(1.0, -2.0);
            let (wd, zd) = (a.horizontal.w_dot, a.climb_rate);
            let b = law3(
                &*c,
                s,
                &gains,
                &target,
                t0 + h,
                &(eta + eta_dot * h),
                z + zd * h,
                psi,
                w + wd * h,
            );
            let bm = law3(
                &*c,
                s,
                &gains,
                &target,
                t0 - h,
                &(eta - eta_dot * h),
                z - zd * h,
                psi,
                w - wd * h,
            );
            let angle = |v: &Vec2<f64>| v.y.atan2(v.x);
            let mut d = angle(&b.horizontal.chi_xy) - angle(&bm.horizontal.chi_xy);
            d = (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
            let fd = d / (2.0 * h);
            let exact = a.horizontal.psi_dot_d;
            assert!(
                (fd - exact).abs() < 1e-5 * (1.0 + exact.abs()),
                "{name}: {fd} vs {exact}"
            );
            checked += 1;
        }
    }
}

/// Where the horizontal field vanishes (`φ_xy = s K⁻¹ f′_xy`, at any altitude) the law is
/// flagged and `ẇ`, the rate and the climb are bounded by the floor `δ ‖f′_xy‖`.
#[test]
fn singular_points_are_flagged_and_bounded_3d() {
    let gains = gains3();
    let g = &gains.horizontal;
    let c = TiltedEllipse::new(80.0, 40.0, 80.0, 0.7).unwrap();
    let frame = TargetMotion::<f64>::fixed();
    for w in [0.0, 0.7, 2.0, 5.5] {
        let e = c.eval(w);
        let eta = e.point.xy() + Vec2::new(e.tangent.x / g.k_x, e.tangent.y / g.k_y);
        for (psi, z) in [(0.0, 0.0), (1.0, 60.0), (2.5, 500.0), (-2.0, -100.0)] {
            let t = law3(&c, 1.0, &gains, &frame, 0.0, &eta, z, psi, w);
            let fxy = e.tangent.xy().norm();
            assert!(t.horizontal.singular);
            let speed = t.horizontal.m_pr.norm();
            let bound = speed / (g.delta * fxy);
            assert!(t.horizontal.w_dot.abs() <= bound * t.horizontal.chi_w.abs() * (1.0 + 1e-12));
            assert!(t.climb_rate.abs() <= bound * t.chi_z.abs() * (1.0 + 1e-12));
            assert!(t.horizontal.rate.is_finite() && t.horizontal.rate.abs() < 100.0);
        }
    }
}

/// The climb command: on the path, flying along it, `ż = k_climb u s f_3′ / ‖f′_xy‖` (the
/// path's own climb); the limit `max_climb_rate` bounds it, descent included.
#[test]
fn climb_follows_the_path_and_is_limited() {
    let helix = Helix::new(150.0, 100.0, 30.0).unwrap();
    let gains = ParametricGains3::new(
        ParametricGains::new(0.01, 0.01, 1.0, 0.1).unwrap(),
        0.01,
        0.8,
    )
    .unwrap();
    for s in [1_i8, -1] {
        let g = ParametricGuidance3::new(helix, TargetMotion::fixed(), gains, 12.0, Vec2::zeros())
            .unwrap()
            .with_direction(s)
            .unwrap();
        let e = helix.eval(0.4);
        let heading = (f64::from(s) * e.tangent.y).atan2(f64::from(s) * e.tangent.x);
        let state = ParametricState3::new(e.point, heading, 0.4).unwrap();
        let ev = g.evaluate(0.0, &state);
        let want = 0.8 * 12.0 * f64::from(s) * 30.0 / 150.0;
        assert!(
            (ev.climb_rate - want).abs() < 1e-9,
            "{} vs {want}",
            ev.climb_rate
        );
        assert!(!ev.climb_saturated);
        let limited = g
            .clone()
            .with_max_climb_rate(1.0)
            .unwrap()
            .evaluate(0.0, &state);
        assert_eq!(limited.climb_rate, f64::from(s));
        assert!(limited.climb_saturated);
        assert_eq!(limited.climb_rate_unlimited, ev.climb_rate);
    }
    assert_eq!(
        ParametricGuidance3::new(helix, TargetMotion::fixed(), gains, 12.0, Vec2::zeros())
            .unwrap()
            .with_max_climb_rate(0.0)
            .unwrap_err(),
        GvfError::NotPositive("max_climb_rate")
    );
}

fn fly3<C: Curve3<f64>>(
    g: &ParametricGuidance3<f64, C>,
    start: Vec3<f64>,
    heading: f64,
    w0: f64,
    steps: usize,
) -> (f64, f64, usize) {
    let vehicle = Unicycle::new(12.0, Vec2::zeros()).unwrap();
    let dt = 0.05;
    let mut state = ParametricState3::new(start, heading, w0).unwrap();
    let mut singular = 0;
    for k in 0..steps {
        let (next, ev) = g.step(&vehicle, k as f64 * dt, dt, &state);
        singular += usize::from(ev.terms.horizontal.singular);
        state = next;
    }
    let last = g.evaluate(steps as f64 * dt, &state);
    (
        last.terms.horizontal.error.norm(),
        last.terms.z_error.abs(),
        singular,
    )
}

/// From random starts up to 1.5 km out and 200 m above or below, random headings, in a static
/// and in a moving, turning frame, with the climb limited to 5 m/s: the vehicle converges to
/// the 3-D path (horizontally and in altitude, to 5 cm) with no singular step.
#[test]
fn converges_in_3d_from_anywhere() {
    let paced_helix = Paced::new(Helix::new(150.0, 100.0, 5.0).unwrap(), 1.0 / 150.0).unwrap();
    let paced_ellipse = Paced::new(
        TiltedEllipse::new(200.0, 60.0, 140.0, 0.5).unwrap(),
        1.0 / 200.0,
    )
    .unwrap();
    let paced_eight = Paced::new(
        Lissajous3::new(
            Vec3::new(300.0, 150.0, 30.0),
            Vec3::new(1.0, 2.0, 1.0),
            Vec3::new(0.0, -std::f64::consts::FRAC_PI_2, 0.0),
            100.0,
        )
        .unwrap(),
        1.0 / 300.0,
    )
    .unwrap();
    let curves: [(&str, &dyn Curve3<f64>); 3] = [
        ("helix", &paced_helix),
        ("tilted ellipse", &paced_ellipse),
        ("figure-eight", &paced_eight),
    ];
    let gains = ParametricGains3::new(
        ParametricGains::new(0.008, 0.008, 1.0, 0.1).unwrap(),
        0.008,
        1.0,
    )
    .unwrap();
    let moving = TargetMotion::new(Vec2::zeros(), Vec2::new(3.0, 1.0), 0.3, 0.002).unwrap();
    let mut rng = Rng(77);
    for (name, curve) in curves {
        let (from, to) = curve.period().map_or((-3000.0, 3000.0), |p| (0.0, p));
        for target in [TargetMotion::fixed(), moving] {
            let g = ParametricGuidance3::new(curve, target, gains, 12.0, Vec2::zeros())
                .unwrap()
                .with_max_climb_rate(5.0)
                .unwrap();
            for _ in 0..5 {
                let (r, a) = (rng.range(0.0, 1500.0), rng.range(-3.2, 3.2));
                let xy = Vec2::new(r * a.cos(), r * a.sin());
                let z = 100.0 + rng.range(-200.0, 200.0);
                let p0 = target.state_at(0.0).to_frame(&xy);
                let w0 = nearest_w3(curve, &Vec3::new(p0.x, p0.y, z), from, to, 8192);
                let (exy, ez, singular) = fly3(
                    &g,
                    Vec3::new(xy.x, xy.y, z),
                    rng.range(-3.2, 3.2),
                    w0,
                    16_000,
                );
                assert_eq!(singular, 0, "{name} from {xy:?}, {z}");
                assert!(
                    exy < 0.05 && ez < 0.05,
                    "{name} from {xy:?}, {z}: {exy} m, {ez} m"
                );
            }
        }
    }
}

/// The law in `f32`, as firmware flies it, on the paced tilted ellipse from 400 m out and 100 m
/// below: the same convergence, no singular step.
#[test]
fn converges_in_3d_in_f32() {
    let v3 = |x: f64, y: f64, z: f64| Vec3::<f32>::new(lit(x), lit(y), lit(z));
    let curve = Paced::new(
        TiltedEllipse::<f32>::new(200.0, 60.0, 140.0, 0.5).unwrap(),
        1.0 / 200.0,
    )
    .unwrap();
    let gains = ParametricGains3::<f32>::new(
        ParametricGains::new(0.008, 0.008, 1.0, 0.1).unwrap(),
        0.008,
        1.0,
    )
    .unwrap();
    let g = ParametricGuidance3::new(curve, TargetMotion::fixed(), gains, 12.0, Vec2::zeros())
        .unwrap()
        .with_max_climb_rate(5.0)
        .unwrap();
    let start = v3(-400.0, 250.0, 0.0);
    let w0 = nearest_w3(&curve, &start, 0.0, curve.period().unwrap(), 4096);
    let vehicle = Unicycle::<f32>::new(12.0, Vec2::zeros()).unwrap();
    let mut state = ParametricState3::new(start, 0.5, w0).unwrap();
    let mut singular = 0;
    for k in 0..16_000_u16 {
        let (next, ev) = g.step(&vehicle, f32::from(k) * 0.05, 0.05, &state);
        singular += usize::from(ev.terms.horizontal.singular);
        state = next;
    }
    let last = g.evaluate(800.0, &state);
    assert_eq!(singular, 0);
    assert!(last.terms.horizontal.error.norm() < 0.05 && last.terms.z_error.abs() < 0.05);
}

/// What Paparazzi's `gvf_parametric_control_3D` computes, transcribed by hand from its code as
/// scalar formulas: the rows of `J ξ̇` that the rate reads, the cross product instead of
/// `Xᵀ G′ (I − X̂X̂ᵀ)` (whose projection drops out: `Xᵀ G′ X = 0`). Returns (rate, ẇ, climb).
#[allow(clippy::too_many_arguments)]
fn transcription_3d(
    l: f64,
    b: f64,
    k: [f64; 3],
    kpsi: f64,
    f: &CurveEval3<f64>,
    p: Vec3<f64>,
    v: Vec3<f64>,
    speed: f64,
) -> (f64, f64, f64) {
    let e: Vec<f64> = (0..3).map(|i| l * (p[i] - f.point[i])).collect();
    let x: Vec<f64> = (0..3)
        .map(|i| l * (-f.tangent[i] * l * l * b - k[i] * e[i]))
        .collect();
    let x3 = l * (-l * l + b * (0..3).map(|i| k[i] * e[i] * f.tangent[i]).sum::<f64>());
    let nxy = x[0].hypot(x[1]);
    let w_dot = speed * x3 / nxy;
    let row = |i: usize| {
        l * (-k[i] * l * v[i] - (b * l) * (b * l * f.second[i] - k[i] * f.tangent[i]) * w_dot)
    };
    let (jx, jy) = (row(0), row(1));
    let course = v.x.atan2(v.y);
    let (hx, hy) = (course.sin(), course.cos());
    let first = (x[0] * jy - x[1] * jx) / (nxy * nxy);
    let second = kpsi * (-hx * x[1] + hy * x[0]) / nxy;
    (first - second, w_dot, speed * x[2] / nxy)
}

/// The compatibility option reproduces its 3-D outputs (turn rate, `ẇ`, climb) to 1e-9
/// relative on random states, on its ellipse and Lissajous.
#[test]
fn paparazzi_3d_matches_its_code() {
    let mut rng = Rng(101);
    let ellipse = TiltedEllipse::new(80.0, 40.0, 80.0, 0.3).unwrap();
    let lissajous = Lissajous3::new(
        Vec3::new(80.0, 60.0, 20.0),
        Vec3::new(1.0, 2.0, 1.0),
        Vec3::new(0.0, 1.0, 0.5),
        60.0,
    )
    .unwrap();
    let rel = |a: f64, b: f64| (a - b).abs() / a.abs().max(b.abs()).max(1e-300);
    for i in 0..5000 {
        let s = if rng.next() < 0.5 { 1.0 } else { -1.0 };
        let pp = Paparazzi::new(rng.range(0.05, 1.0), rng.range(0.005, 0.05), s).unwrap();
        let k = [
            rng.range(1e-4, 1e-2),
            rng.range(1e-4, 1e-2),
            rng.range(1e-4, 1e-2),
        ];
        let kpsi = rng.range(0.2, 2.0);
        let theta = pp.beta * s * rng.range(-5000.0, 5000.0);
        let f = if i % 2 == 0 {
            ellipse.eval(theta)
        } else {
            lissajous.eval(theta)
        };
        let p = Vec3::new(
            rng.range(-500.0, 500.0),
            rng.range(-500.0, 500.0),
            rng.range(0.0, 200.0),
        );
        let a = rng.range(-3.2, 3.2);
        let v = Vec3::new(a.cos(), a.sin(), rng.range(-0.3, 0.3)) * rng.range(5.0, 25.0);
        let speed = v.xy().norm();
        let out = paparazzi_3d(&pp, &Vec3::from(k), kpsi, &f, &p, &v, speed);
        let (rate, w_dot, climb) = transcription_3d(pp.l, pp.beta * s, k, kpsi, &f, p, v, speed);
        assert!(
            rel(out.heading_rate, rate) < 1e-9,
            "{} vs {rate}",
            out.heading_rate
        );
        assert!(rel(out.w_dot, w_dot) < 1e-9, "{} vs {w_dot}", out.w_dot);
        assert!(
            rel(out.climb_rate, climb) < 1e-9,
            "{} vs {climb}",
            out.climb_rate
        );
    }
}

/// The 3-D parameter mapping: Paparazzi's field with `(L, β, s, k)` on `f` is `L³` times the
/// exact field on `g(w) = f(β s w)` with gains `k / L` and direction `−1`; its Jacobian is
/// right, so off the singular region the rate, `ẇ` and the climb agree to round-off.
#[test]
fn paparazzi_3d_mapping_gives_the_exact_law() {
    let mut rng = Rng(6);
    let ellipse = TiltedEllipse::new(80.0, 40.0, 80.0, 0.3).unwrap();
    let (kx, ky, kz) = (0.001, 0.0015, 0.002);
    let mut compared = 0;
    for _ in 0..500 {
        let s = if rng.next() < 0.5 { 1.0 } else { -1.0 };
        let pp = Paparazzi::new(rng.range(0.05, 1.0), 0.01, s).unwrap();
        let l = pp.l;
        let ours = ParametricGains3::new(
            ParametricGains::new(kx / l, ky / l, 1.0, 0.01).unwrap(),
            kz / l,
            1.0,
        )
        .unwrap();
        let theirs =
            ParametricGains3::new(ParametricGains::new(kx, ky, 1.0, 0.01).unwrap(), kz, 1.0)
                .unwrap();
        let paced = Paced::new(ellipse, pp.beta * s).unwrap();
        let position = Vec3::new(
            rng.range(-300.0, 300.0),
            rng.range(-300.0, 300.0),
            rng.range(0.0, 150.0),
        );
        let state =
            ParametricState3::new(position, rng.range(-3.2, 3.2), rng.range(-3000.0, 3000.0))
                .unwrap();
        let exact =
            ParametricGuidance3::new(paced, TargetMotion::fixed(), ours, 12.0, Vec2::zeros())
                .unwrap()
                .with_direction(-1)
                .unwrap()
                .evaluate(0.0, &state);
        let pz =
            ParametricGuidance3::new(ellipse, TargetMotion::fixed(), theirs, 12.0, Vec2::zeros())
                .unwrap()
                .with_law(ParametricLaw::Paparazzi(pp))
                .unwrap()
                .evaluate(0.0, &state);
        if exact.terms.horizontal.singular {
            continue;
        }
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1e-3);
        assert!(
            close(exact.w_dot, pz.w_dot),
            "{} vs {}",
            exact.w_dot,
            pz.w_dot
        );
        assert!(close(exact.rate, pz.rate), "{} vs {}", exact.rate, pz.rate);
        assert!(
            close(exact.climb_rate, pz.climb_rate),
            "{} vs {}",
            exact.climb_rate,
            pz.climb_rate
        );
        compared += 1;
    }
    assert!(compared > 400, "{compared}");
}
