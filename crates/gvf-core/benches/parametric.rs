//! A parametric run against a level-set run of the same length (docs/parametric.md,
//! "Cost"): 2,000 closed-loop RK4 steps of 0.05 s each at 12 m/s without obstacles, the
//! parametric trefoil (`parametric_trefoil`) against the level-set ellipse
//! (`level_set_ellipse`) and its parametric twin (`parametric_ellipse`), and the tilted
//! ellipse in space (`parametric_ellipse_3d`: the 3-D law with the climb command and altitude).
//!
//! `cargo bench -p gvf-core --features parametric --bench parametric`
// `criterion_group!` generates an undocumented function.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use gvf_core::parametric::{
    Curve, Curve3, Paced, ParametricEllipse, ParametricGains, ParametricGains3, ParametricGuidance,
    ParametricGuidance3, ParametricState, ParametricState3, TiltedEllipse, Trefoil,
};
use gvf_core::{
    Blend, Ellipse, Gains, Guidance, Obstacle, ObstacleEval, ObstacleState, TargetMotion, Unicycle,
    Vec2, VehicleState,
};

const STEPS: usize = 2000;
const DT: f64 = 0.05;

fn run_parametric<C: Curve<f64>>(g: &ParametricGuidance<f64, C>, v: &Unicycle<f64>) -> f64 {
    let mut state = ParametricState::new(Vec2::new(300.0, -100.0), 1.0, 0.0).unwrap();
    for k in 0..STEPS {
        #[allow(clippy::cast_precision_loss)]
        let t = k as f64 * DT;
        (state, _) = g.step(v, t, DT, &state);
    }
    state.vehicle.position.x + state.w
}

fn run_parametric_3d<C: Curve3<f64>>(g: &ParametricGuidance3<f64, C>, v: &Unicycle<f64>) -> f64 {
    let mut state =
        ParametricState3::new(gvf_core::Vec3::new(300.0, -100.0, 50.0), 1.0, 0.0).unwrap();
    for k in 0..STEPS {
        #[allow(clippy::cast_precision_loss)]
        let t = k as f64 * DT;
        (state, _) = g.step(v, t, DT, &state);
    }
    state.vehicle.position.x + state.z + state.w
}

fn run_level_set(g: &Guidance<f64, Ellipse<f64>, [Obstacle<f64>; 0]>, v: &Unicycle<f64>) -> f64 {
    let mut state = VehicleState::new(Vec2::new(300.0, -100.0), 1.0).unwrap();
    let (mut latches, mut out): ([ObstacleState; 0], [ObstacleEval<f64>; 0]) = ([], []);
    for k in 0..STEPS {
        #[allow(clippy::cast_precision_loss)]
        let t = k as f64 * DT;
        (state, _) = v.step(g, t, DT, &state, &mut latches, &mut out);
    }
    state.position.x
}

fn bench_runs(c: &mut Criterion) {
    let vehicle = Unicycle::new(12.0, Vec2::zeros()).unwrap();
    let gains = ParametricGains::new(0.008, 0.008, 1.0, 0.1).unwrap();
    let trefoil = ParametricGuidance::new(
        Trefoil::new(160.0, 80.0, 0.005, 0.0075).unwrap(),
        TargetMotion::fixed(),
        gains,
        12.0,
        Vec2::zeros(),
    )
    .unwrap();
    let ellipse = ParametricGuidance::new(
        // Paced to `‖f′‖` of order 1 m per unit of `w` (docs/parametric.md, "Choosing the pace").
        Paced::new(ParametricEllipse::new(200.0, 120.0).unwrap(), 1.0 / 160.0).unwrap(),
        TargetMotion::fixed(),
        gains,
        12.0,
        Vec2::zeros(),
    )
    .unwrap();
    let ellipse_3d = ParametricGuidance3::new(
        Paced::new(
            TiltedEllipse::new(160.0, 40.0, 80.0, 0.0).unwrap(),
            1.0 / 160.0,
        )
        .unwrap(),
        TargetMotion::fixed(),
        ParametricGains3::new(gains, 0.008, 1.0).unwrap(),
        12.0,
        Vec2::zeros(),
    )
    .unwrap()
    .with_max_climb_rate(5.0)
    .unwrap();
    let level_set = Guidance::new(
        Ellipse::new(200.0, 120.0).unwrap(),
        TargetMotion::fixed(),
        [],
        Gains::new(0.002, 1.0, 0.1, 1.0).unwrap(),
        Blend::new(100.0, 1.0).unwrap(),
        12.0,
        Vec2::zeros(),
    )
    .unwrap();
    let mut group = c.benchmark_group("run_2000_steps");
    group.bench_function("level_set_ellipse", |b| {
        b.iter(|| run_level_set(black_box(&level_set), &vehicle));
    });
    group.bench_function("parametric_ellipse", |b| {
        b.iter(|| run_parametric(black_box(&ellipse), &vehicle));
    });
    group.bench_function("parametric_trefoil", |b| {
        b.iter(|| run_parametric(black_box(&trefoil), &vehicle));
    });
    group.bench_function("parametric_ellipse_3d", |b| {
        b.iter(|| run_parametric_3d(black_box(&ellipse_3d), &vehicle));
    });
    group.finish();
}

criterion_group!(benches, bench_runs);
criterion_main!(benches);
