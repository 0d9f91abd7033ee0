//! The parametric ABI (feature `parametric`): every built-in gives the core's results bit for
//! bit in both precisions, bad fields are refused by name, and storage that init did not fill
//! whole is refused.

use core::mem::MaybeUninit;
use core::ptr;

use gvf_core::parametric::{
    CubicSpline, Helix, Lissajous, Lissajous3, Paced, ParametricEllipse, ParametricGains,
    ParametricGains3, ParametricGuidance, ParametricGuidance3, ParametricLaw, ParametricState,
    ParametricState3, TiltedEllipse, Trefoil, paparazzi::Paparazzi,
};
use gvf_core::{TargetMotion, Vec2, Vec3};
use gvf_ffi::{
    GVF_FLAG_CLIMB_SATURATED, GVF_FLAG_SATURATED, GVF_FLAG_SINGULAR, GvfError, GvfParametricConfig,
    GvfParametricEvaluation, GvfParametricKind, GvfParametricLaw, GvfParametricLawF64,
    GvfParametricState, GvfStatus, gvf_f32_parametric_config_default, gvf_f32_parametric_evaluate,
    gvf_f32_parametric_init, gvf_f64_parametric_config_default, gvf_f64_parametric_evaluate,
    gvf_f64_parametric_init, gvf_f64_parametric_nearest_w, gvf_f64_parametric_period,
};
use gvf_testkit::Rng;

fn parameter(e: &GvfError) -> String {
    let bytes: Vec<u8> = e
        .parameter
        .iter()
        .take_while(|c| **c != 0)
        .map(|c| *c as u8)
        .collect();
    String::from_utf8(bytes).unwrap()
}

fn init64(c: &GvfParametricConfig<f64>) -> (GvfParametricLawF64, GvfStatus, String) {
    let mut law = MaybeUninit::<GvfParametricLawF64>::zeroed();
    let mut err = MaybeUninit::<GvfError>::zeroed();
    // SAFETY: valid storage, config and report.
    let status = unsafe { gvf_f64_parametric_init(law.as_mut_ptr(), c, err.as_mut_ptr()) };
    // SAFETY: zeroed storage is a valid `GvfParametricLawF64`; init wrote the report.
    unsafe { (law.assume_init(), status, parameter(&err.assume_init())) }
}

fn eval64(
    law: &GvfParametricLawF64,
    t: f64,
    s: &GvfParametricState<f64>,
) -> (GvfStatus, GvfParametricEvaluation<f64>) {
    let mut out = MaybeUninit::<GvfParametricEvaluation<f64>>::zeroed();
    // SAFETY: an initialised law, a state, an output.
    let status =
        unsafe { gvf_f64_parametric_evaluate(law, t, s, out.as_mut_ptr(), ptr::null_mut()) };
    // SAFETY: zeroed is a valid evaluation.
    (status, unsafe { out.assume_init() })
}

/// The configurations of every kind, with a moving, turning frame, wind and limits.
fn configs() -> Vec<GvfParametricConfig<f64>> {
    let base = {
        let mut c = gvf_f64_parametric_config_default();
        c.gains.k = [0.008, 0.01, 0.012];
        c.speed = 12.0;
        c.wind = [1.0, -0.5];
        c.target.velocity = [2.0, 1.0];
        c.target.heading = 0.3;
        c.target.turn_rate = 0.002;
        c.max_turn_rate = 0.6;
        c.max_climb_rate = 3.0;
        c
    };
    let mut all = Vec::new();
    let mut c = base;
    c.path.kind = GvfParametricKind::GvfPathParametricTrefoil as u32;
    c.path.radius = 160.0;
    c.path.amplitude = [80.0, 0.0, 0.0];
    c.path.frequency = [0.005, 0.0075, 0.0];
    all.push(c);
    let mut c = base;
    c.path.kind = GvfParametricKind::GvfPathParametricLissajous as u32;
    c.path.amplitude = [200.0, 100.0, 0.0];
    c.path.frequency = [1.0, 2.0, 0.0];
    c.path.phase = [0.0, -1.5, 0.0];
    c.path.pace = 0.005;
    c.direction = -1;
    all.push(c);
    let mut c = base;
    c.path.kind = GvfParametricKind::GvfPathParametricEllipse as u32;
    c.path.semi_axes = [120.0, 60.0];
    c.path.pace = 0.01;
    all.push(c);
    let mut c = base;
    c.path.kind = GvfParametricKind::GvfPathParametricSpline as u32;
    c.path.n_waypoints = 5;
    c.path.waypoints[..5].copy_from_slice(&[
        [0.0, 0.0],
        [200.0, 0.0],
        [200.0, 100.0],
        [0.0, 100.0],
        [-50.0, 150.0],
    ]);
    c.path.pace = 0.005;
    all.push(c);
    let mut c = base;
    c.path.kind = GvfParametricKind::GvfPathParametricHelix as u32;
    c.path.radius = 150.0;
    c.path.altitude = 100.0;
    c.path.rise = 5.0;
    c.path.pace = 1.0 / 150.0;
    all.push(c);
    let mut c = base;
    c.path.kind = GvfParametricKind::GvfPathParametricEllipse3d as u32;
    c.path.radius = 80.0;
    c.path.z_range = [40.0, 80.0];
    c.path.alpha = 0.7;
    c.path.pace = 0.01;
    all.push(c);
    let mut c = base;
    c.path.kind = GvfParametricKind::GvfPathParametricLissajous3d as u32;
    c.path.amplitude = [200.0, 100.0, 20.0];
    c.path.frequency = [1.0, 2.0, 1.0];
    c.path.phase = [0.0, -1.5, 0.3];
    c.path.altitude = 120.0;
    c.path.pace = 0.005;
    c.law = GvfParametricLaw::GvfParametricLawPaparazzi as u32;
    all.push(c);
    all
}

/// What the core computes for configuration `c` at `(t, state)`: the same fields.
fn core_eval(c: &GvfParametricConfig<f64>, t: f64, s: &GvfParametricState<f64>) -> [f64; 5] {
    let p = &c.path;
    let target = TargetMotion::new(
        Vec2::from(c.target.position),
        Vec2::from(c.target.velocity),
        c.target.heading,
        c.target.turn_rate,
    )
    .unwrap();
    let g2 = ParametricGains::new(c.gains.k[0], c.gains.k[1], c.gains.k_p2, c.gains.delta).unwrap();
    let wind = Vec2::from(c.wind);
    let law = if c.law == 1 {
        ParametricLaw::Paparazzi(
            Paparazzi::new(c.paparazzi_l, c.paparazzi_beta, f64::from(c.direction)).unwrap(),
        )
    } else {
        ParametricLaw::Exact
    };
    let plane = |curve: &dyn gvf_core::parametric::Curve<f64>| {
        let g = ParametricGuidance::new(
            Paced::new(curve, p.pace).unwrap(),
            target,
            g2,
            c.speed,
            wind,
        )
        .unwrap()
        .with_direction(i8::try_from(c.direction).unwrap())
        .unwrap()
        .with_law(law)
        .unwrap()
        .with_max_turn_rate(c.max_turn_rate)
        .unwrap();
        let e = g.evaluate(
            t,
            &ParametricState::new(Vec2::new(s.position[0], s.position[1]), s.heading, s.w).unwrap(),
        );
        [e.rate, e.rate_unlimited, e.w_dot, 0.0, 0.0]
    };
    let space = |curve: &dyn gvf_core::parametric::Curve3<f64>| {
        let g3 = ParametricGains3::new(g2, c.gains.k[2], c.gains.k_climb).unwrap();
        let g = ParametricGuidance3::new(
            Paced::new(curve, p.pace).unwrap(),
            target,
            g3,
            c.speed,
            wind,
        )
        .unwrap()
        .with_direction(i8::try_from(c.direction).unwrap())
        .unwrap()
        .with_law(law)
        .unwrap()
        .with_max_turn_rate(c.max_turn_rate)
        .unwrap()
        .with_max_climb_rate(c.max_climb_rate)
        .unwrap();
        let e = g.evaluate(
            t,
            &ParametricState3::new(Vec3::from(s.position), s.heading, s.w).unwrap(),
        );
        [
            e.rate,
            e.rate_unlimited,
            e.w_dot,
            e.climb_rate,
            e.climb_rate_unlimited,
        ]
    };
    let v2 = |a: [f64; 3]| Vec2::new(a[0], a[1]);
    match p.kind {
        1 => {
            plane(&Trefoil::new(p.radius, p.amplitude[0], p.frequency[0], p.frequency[1]).unwrap())
        }
        2 => plane(&Lissajous::new(v2(p.amplitude), v2(p.frequency), v2(p.phase)).unwrap()),
        3 => plane(&ParametricEllipse::new(p.semi_axes[0], p.semi_axes[1]).unwrap()),
        4 => {
            let pts: Vec<Vec2<f64>> = p.waypoints[..p.n_waypoints as usize]
                .iter()
                .map(|w| Vec2::new(w[0], w[1]))
                .collect();
            plane(&CubicSpline::<f64, 16>::new(&pts).unwrap())
        }
        5 => space(&Helix::new(p.radius, p.altitude, p.rise).unwrap()),
        6 => space(&TiltedEllipse::new(p.radius, p.z_range[0], p.z_range[1], p.alpha).unwrap()),
        _ => space(
            &Lissajous3::new(
                Vec3::from(p.amplitude),
                Vec3::from(p.frequency),
                Vec3::from(p.phase),
                p.altitude,
            )
            .unwrap(),
        ),
    }
}

/// Every kind, both laws: the ABI's turn rate, `ẇ` and climb rate are the core's, bit for bit,
/// on random states (saturated turns and climbs included), and its flags say so; a state where the
/// horizontal field vanishes is flagged singular with bounded commands.
#[test]
fn parametric_abi_is_the_core_law() {
    let mut rng = Rng(404);
    let (mut saturated, mut climb_saturated) = (0, 0);
    for c in configs() {
        let (law, status, name) = init64(&c);
        assert_eq!(
            status,
            GvfStatus::GvfStatusOk,
            "kind {}: {name}",
            c.path.kind
        );
        for _ in 0..500 {
            let s = GvfParametricState {
                position: [
                    rng.range(-600.0, 600.0),
                    rng.range(-600.0, 600.0),
                    rng.range(0.0, 300.0),
                ],
                heading: rng.range(-3.2, 3.2),
                w: rng.range(-2000.0, 2000.0),
            };
            let t = rng.range(0.0, 100.0);
            let (status, out) = eval64(&law, t, &s);
            assert_eq!(status, GvfStatus::GvfStatusOk);
            let want = core_eval(&c, t, &s);
            let got = [
                out.rate,
                out.rate_unlimited,
                out.w_dot,
                out.climb_rate,
                out.climb_rate_unlimited,
            ];
            assert_eq!(
                got.map(f64::to_bits),
                want.map(f64::to_bits),
                "kind {}",
                c.path.kind
            );
            saturated += usize::from(out.flags & GVF_FLAG_SATURATED != 0);
            climb_saturated += usize::from(out.flags & GVF_FLAG_CLIMB_SATURATED != 0);
            assert_eq!(
                out.flags & GVF_FLAG_SATURATED != 0,
                out.rate != out.rate_unlimited
            );
        }
    }
    assert!(
        saturated > 0 && climb_saturated > 0,
        "{saturated} {climb_saturated}"
    );
    // Where the horizontal field vanishes, `φ_xy = s K⁻¹ f′_xy`: flagged, and bounded.
    let mut c = configs()[5];
    c.target = gvf_f64_parametric_config_default().target;
    let (law, _, _) = init64(&c);
    let curve = Paced::new(TiltedEllipse::new(80.0, 40.0, 80.0, 0.7).unwrap(), 0.01).unwrap();
    let e = gvf_core::parametric::Curve3::eval(&curve, 1.0);
    let p = e.point.xy() + Vec2::new(e.tangent.x / c.gains.k[0], e.tangent.y / c.gains.k[1]);
    let s = GvfParametricState {
        position: [p.x, p.y, 60.0],
        heading: 0.2,
        w: 1.0,
    };
    let (status, out) = eval64(&law, 0.0, &s);
    assert_eq!(status, GvfStatus::GvfStatusOk);
    assert_ne!(out.flags & GVF_FLAG_SINGULAR, 0);
    assert!(out.w_dot.is_finite() && out.rate.is_finite() && out.climb_rate.abs() <= 3.0);
}

/// The `float` entry points give the core's `f32` law.
#[test]
fn parametric_abi_in_f32() {
    let mut c = gvf_f32_parametric_config_default();
    c.path.kind = GvfParametricKind::GvfPathParametricEllipse3d as u32;
    c.path.radius = 80.0;
    c.path.z_range = [40.0, 80.0];
    c.path.pace = 0.01;
    c.gains.k = [0.01, 0.01, 0.01];
    c.speed = 12.0;
    let mut law = MaybeUninit::<gvf_ffi::GvfParametricLawF32>::zeroed();
    // SAFETY: valid storage and config; no report.
    let status = unsafe { gvf_f32_parametric_init(law.as_mut_ptr(), &c, ptr::null_mut()) };
    assert_eq!(status, GvfStatus::GvfStatusOk);
    let s = GvfParametricState {
        position: [100.0_f32, -20.0, 50.0],
        heading: 1.0,
        w: 3.0,
    };
    let mut out = MaybeUninit::<GvfParametricEvaluation<f32>>::zeroed();
    // SAFETY: an initialised law, a state, an output.
    let status = unsafe {
        gvf_f32_parametric_evaluate(law.as_ptr(), 0.0, &s, out.as_mut_ptr(), ptr::null_mut())
    };
    assert_eq!(status, GvfStatus::GvfStatusOk);
    // SAFETY: written.
    let out = unsafe { out.assume_init() };
    let g = ParametricGuidance3::new(
        Paced::new(
            TiltedEllipse::<f32>::new(80.0, 40.0, 80.0, 0.0).unwrap(),
            0.01,
        )
        .unwrap(),
        TargetMotion::fixed(),
        ParametricGains3::new(
            ParametricGains::new(0.01, 0.01, 1.0, 0.1).unwrap(),
            0.01,
            1.0,
        )
        .unwrap(),
        12.0,
        Vec2::zeros(),
    )
    .unwrap();
    let e = g.evaluate(
        0.0,
        &ParametricState3::new(Vec3::new(100.0, -20.0, 50.0), 1.0, 3.0).unwrap(),
    );
    assert_eq!(
        [out.rate, out.w_dot, out.climb_rate],
        [e.rate, e.w_dot, e.climb_rate]
    );
}

/// A change to one of `configs()` each, the status and the field it is refused with.
type BadField = (
    usize,
    Box<dyn Fn(&mut GvfParametricConfig<f64>)>,
    GvfStatus,
    &'static str,
);

// A table, one case an entry.
#[allow(clippy::too_many_lines)]
fn bad_fields() -> Vec<BadField> {
    vec![
        (
            0,
            Box::new(|c| c.path.kind = 0),
            GvfStatus::GvfStatusUnknownValue,
            "path.kind",
        ),
        (
            0,
            Box::new(|c| c.path.kind = 99),
            GvfStatus::GvfStatusUnknownValue,
            "path.kind",
        ),
        (
            0,
            Box::new(|c| c.path.amplitude[0] = 200.0),
            GvfStatus::GvfStatusOrder,
            "path.amplitude",
        ),
        (
            0,
            Box::new(|c| c.path.frequency[0] = 0.0),
            GvfStatus::GvfStatusNotPositive,
            "path.frequency",
        ),
        (
            0,
            Box::new(|c| c.path.pace = 0.0),
            GvfStatus::GvfStatusNotPositive,
            "path.pace",
        ),
        (
            0,
            Box::new(|c| c.gains.k[1] = -1.0),
            GvfStatus::GvfStatusNotPositive,
            "gains.k",
        ),
        (
            0,
            Box::new(|c| c.gains.delta = 1.0),
            GvfStatus::GvfStatusNotBelowOne,
            "gains.delta",
        ),
        (
            0,
            Box::new(|c| c.direction = 2),
            GvfStatus::GvfStatusDirection,
            "direction",
        ),
        (
            0,
            Box::new(|c| c.law = 7),
            GvfStatus::GvfStatusUnknownValue,
            "law",
        ),
        (
            0,
            Box::new(|c| c.speed = 0.0),
            GvfStatus::GvfStatusNotPositive,
            "speed",
        ),
        (
            0,
            Box::new(|c| c.target.velocity = [30.0, 0.0]),
            GvfStatus::GvfStatusSlowerThanTarget,
            "speed",
        ),
        (
            0,
            Box::new(|c| c.max_turn_rate = -1.0),
            GvfStatus::GvfStatusNegative,
            "max_turn_rate",
        ),
        (
            0,
            Box::new(|c| c.target.heading = f64::NAN),
            GvfStatus::GvfStatusNonFinite,
            "target.heading",
        ),
        (
            1,
            Box::new(|c| c.path.phase = [0.0, 0.0, 0.0]),
            GvfStatus::GvfStatusNotRegular,
            "path.phase",
        ),
        (
            2,
            Box::new(|c| c.path.semi_axes[1] = 0.0),
            GvfStatus::GvfStatusNotPositive,
            "path.semi_axes",
        ),
        (
            3,
            Box::new(|c| c.path.n_waypoints = 17),
            GvfStatus::GvfStatusCapacity,
            "path.n_waypoints",
        ),
        (
            3,
            Box::new(|c| c.path.n_waypoints = 2),
            GvfStatus::GvfStatusCapacity,
            "path.n_waypoints",
        ),
        (
            3,
            Box::new(|c| c.path.waypoints[1] = [0.0, 0.0]),
            GvfStatus::GvfStatusNotRegular,
            "path.waypoints",
        ),
        (
            4,
            Box::new(|c| c.path.rise = f64::INFINITY),
            GvfStatus::GvfStatusNonFinite,
            "path.rise",
        ),
        (
            4,
            Box::new(|c| c.max_climb_rate = -2.0),
            GvfStatus::GvfStatusNegative,
            "max_climb_rate",
        ),
        (
            4,
            Box::new(|c| c.gains.k[2] = 0.0),
            GvfStatus::GvfStatusNotPositive,
            "gains.k",
        ),
        (
            4,
            Box::new(|c| c.gains.k_climb = 0.0),
            GvfStatus::GvfStatusNotPositive,
            "gains.k_climb",
        ),
        (
            5,
            Box::new(|c| c.path.z_range = [90.0, 40.0]),
            GvfStatus::GvfStatusOrder,
            "path.z_range",
        ),
        (
            6,
            Box::new(|c| c.path.phase = [0.0, 0.0, 0.0]),
            GvfStatus::GvfStatusNotRegular,
            "path.phase",
        ),
        (
            6,
            Box::new(|c| {
                // Paparazzi's default: a back-and-forth segment.
                c.path.frequency = [1.0, 1.0, 1.0];
                c.path.phase = [0.0, 0.0, 0.0];
            }),
            GvfStatus::GvfStatusNotRegular,
            "path.phase",
        ),
        (
            6,
            Box::new(|c| c.paparazzi_beta = 0.0),
            GvfStatus::GvfStatusNotPositive,
            "paparazzi_beta",
        ),
    ]
}

/// Bad fields are refused with the documented status and the caller's field name.
#[test]
fn parametric_fields_are_named() {
    let good = configs();
    let cases = bad_fields();
    for (i, change, status, name) in cases {
        let mut c = good[i];
        change(&mut c);
        let (law, got, got_name) = init64(&c);
        assert_eq!((got, got_name.as_str()), (status, name), "config {i}");
        // A refused init leaves storage the other calls refuse.
        let s = GvfParametricState {
            position: [0.0; 3],
            heading: 0.0,
            w: 0.0,
        };
        assert_eq!(eval64(&law, 0.0, &s).0, GvfStatus::GvfStatusNotInitialised);
    }
}

/// Storage that init did not fill, or whose words changed, is refused; so are null or
/// misaligned pointers and a state that is not finite, each by name.
#[test]
fn parametric_storage_and_pointers_are_checked() {
    let c = configs()[5];
    let (law, status, _) = init64(&c);
    assert_eq!(status, GvfStatus::GvfStatusOk);
    let s = GvfParametricState {
        position: [10.0, 20.0, 30.0],
        heading: 0.5,
        w: 1.0,
    };
    assert_eq!(eval64(&law, 0.0, &s).0, GvfStatus::GvfStatusOk);
    for word in [2, 5, 11, 20] {
        let mut changed = law;
        changed.opaque[word] ^= 1 << 17;
        assert_eq!(
            eval64(&changed, 0.0, &s).0,
            GvfStatus::GvfStatusBadStorage,
            "word {word}"
        );
    }
    let zeroed = GvfParametricLawF64 {
        opaque: [0; gvf_ffi::GVF_PARAMETRIC_LAW_F64_WORDS],
    };
    assert_eq!(
        eval64(&zeroed, 0.0, &s).0,
        GvfStatus::GvfStatusNotInitialised
    );
    let bad = GvfParametricState { w: f64::NAN, ..s };
    let mut err = MaybeUninit::<GvfError>::zeroed();
    let mut out = MaybeUninit::<GvfParametricEvaluation<f64>>::zeroed();
    // SAFETY: valid pointers.
    let status =
        unsafe { gvf_f64_parametric_evaluate(&law, 0.0, &bad, out.as_mut_ptr(), err.as_mut_ptr()) };
    assert_eq!(status, GvfStatus::GvfStatusNonFinite);
    // SAFETY: written by the call.
    assert_eq!(parameter(&unsafe { err.assume_init() }), "state.w");
    // SAFETY: null pointers are refused.
    let status =
        unsafe { gvf_f64_parametric_evaluate(&law, 0.0, &s, ptr::null_mut(), ptr::null_mut()) };
    assert_eq!(status, GvfStatus::GvfStatusBadPointer);
    // SAFETY: null pointers are refused.
    let status = unsafe { gvf_f64_parametric_init(ptr::null_mut(), &c, ptr::null_mut()) };
    assert_eq!(status, GvfStatus::GvfStatusBadPointer);
    let words = [0u64; gvf_ffi::GVF_PARAMETRIC_LAW_F64_WORDS + 1];
    // SAFETY: a misaligned pointer is refused before it is read.
    #[allow(clippy::cast_ptr_alignment)]
    let misaligned = unsafe { words.as_ptr().cast::<u8>().add(4) }.cast::<GvfParametricLawF64>();
    // SAFETY: as above.
    let status = unsafe {
        gvf_f64_parametric_evaluate(misaligned, 0.0, &s, out.as_mut_ptr(), ptr::null_mut())
    };
    assert_eq!(status, GvfStatus::GvfStatusBadPointer);
}

/// `nearest_w` over a period starts `w` at the nearest curve point; with `w += w_dot dt` (the
/// caller's Euler step, as Paparazzi integrates) at 50 Hz the vehicle converges to the 3-D path.
#[test]
fn parametric_abi_flies_the_path() {
    let mut c = configs()[5];
    // Relative to the moving frame and in the wind the tilted ellipse needs up to about 4 m/s
    // of climb: a limit below it would hold the vehicle off the path.
    c.max_climb_rate = 6.0;
    let (law, _, _) = init64(&c);
    // SAFETY: an initialised law.
    let period = unsafe { gvf_f64_parametric_period(&law) };
    assert!((period - std::f64::consts::TAU / 0.01).abs() < 1e-9);
    let mut s = GvfParametricState {
        position: [300.0, -200.0, 0.0],
        heading: 2.0,
        w: 0.0,
    };
    let mut w = 0.0;
    // SAFETY: valid pointers.
    let status = unsafe {
        gvf_f64_parametric_nearest_w(&law, 0.0, &s, 0.0, period, 4096, &mut w, ptr::null_mut())
    };
    assert_eq!(status, GvfStatus::GvfStatusOk);
    s.w = w;
    let dt = 0.02;
    let (mut worst, mut saturated) = (0.0_f64, 0);
    for k in 0..60_000 {
        let t = f64::from(k) * dt;
        let (status, out) = eval64(&law, t, &s);
        assert_eq!(status, GvfStatus::GvfStatusOk);
        assert_eq!(out.flags & GVF_FLAG_SINGULAR, 0);
        // The vehicle: the unicycle in the wind the law assumes, climbing as commanded.
        s.position[0] += (12.0 * s.heading.cos() + c.wind[0]) * dt;
        s.position[1] += (12.0 * s.heading.sin() + c.wind[1]) * dt;
        s.position[2] += out.climb_rate * dt;
        s.heading += out.rate * dt;
        s.w += out.w_dot * dt;
        if t > 800.0 {
            let e = out.error;
            worst = worst.max((e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt());
            saturated |= out.flags & GVF_FLAG_CLIMB_SATURATED;
        }
    }
    assert_eq!(saturated, 0);
    assert!(worst < 0.3, "{worst} m");
}
