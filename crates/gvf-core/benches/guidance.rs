//! Benchmarks of the composite law in the paper's case-2 configuration (guidance-math.md,
//! "Paper scenarios"): one evaluation (f64 and f32, over 1024 seeded states of which a quarter
//! lie inside a reactive area), one RK4 step, and the whole 450 s run.
//!
//! `cargo bench -p gvf-core -- --warm-up-time 1 --measurement-time 3`; the per-evaluation time is
//! the reported time divided by 1024 (criterion also prints it as throughput).

// `criterion_group!` generates an undocumented function.
#![allow(missing_docs)]

use std::f64::consts::PI;
use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use gvf_core::math::lit;
use gvf_core::{
    Circle, Circulation, Guidance, Mode, Obstacle, ObstacleEval, ObstacleState, Placed, Real,
    Shape, Unicycle, Vec2, VehicleState,
};

const STATES: usize = 1024;

use gvf_testkit::{Rng, paper};

fn v2<T: Real>(x: f64, y: f64) -> Vec2<T> {
    Vec2::new(lit(x), lit(y))
}

/// 1024 `(t, state)` pairs: every fourth inside one obstacle's reactive annulus, the rest
/// anywhere over the scenario's area.
fn states<T: Real>() -> Vec<(T, VehicleState<T>)> {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let obs = paper::case2::<f64>().obstacles;
    (0..STATES)
        .map(|i| {
            let t = rng.range(0.0, 450.0);
            let psi = rng.range(-PI, PI);
            let eta = if i % 4 == 0 {
                let o = &obs[(i / 4) % 2];
                let rad = rng.range(o.repulsive_radius() + 0.05, o.reactive_radius() - 0.05);
                let a = rng.range(-PI, PI);
                o.center_at(t) + Vec2::new(a.cos(), a.sin()) * rad
            } else {
                Vec2::new(rng.range(-10.0, 150.0), rng.range(-10.0, 70.0))
            };
            (
                lit(t),
                VehicleState::new(v2(eta.x, eta.y), lit(psi)).unwrap(),
            )
        })
        .collect()
}

fn evaluate_all<T: Real, L: gvf_core::LevelSet<T>>(
    g: &Guidance<T, L, [Obstacle<T>; 2]>,
    states: &[(T, VehicleState<T>)],
) -> T {
    evaluate_with(g, states, [ObstacleState::Free; 2])
}

fn evaluate_with<T: Real, L: gvf_core::LevelSet<T>>(
    g: &Guidance<T, L, [Obstacle<T>; 2]>,
    states: &[(T, VehicleState<T>)],
    latches: [ObstacleState; 2],
) -> T {
    let mut out = [ObstacleEval::default(); 2];
    let mut acc = T::zero();
    for (t, s) in states {
        acc += black_box(g.evaluate(black_box(*t), black_box(s), &latches, &mut out)).rate;
    }
    acc
}

fn bench_evaluate(c: &mut Criterion) {
    let mut group = c.benchmark_group("evaluate_case2");
    group.throughput(Throughput::Elements(STATES as u64));

    let g64 = paper::case2::<f64>().guidance();
    let s64 = states::<f64>();
    let reactive = s64
        .iter()
        .filter(|(t, s)| g64.obstacles().iter().any(|o| o.phi(*t, &s.position) < 0.0))
        .count();
    eprintln!("{reactive} of {STATES} states inside a reactive area");
    group.bench_function("f64", |b| b.iter(|| evaluate_all(&g64, &s64)));

    let g32 = paper::case2::<f32>().guidance();
    let s32 = states::<f32>();
    group.bench_function("f32", |b| b.iter(|| evaluate_all(&g32, &s32)));

    let placed = Placed::new(Shape::Circle(Circle::new(6.0).unwrap()), Vec2::zeros(), 0.0).unwrap();
    let g_shape = paper::case2::<f64>().on(placed).guidance();
    group.bench_function("f64_placed_shape", |b| {
        b.iter(|| evaluate_all(&g_shape, &s64));
    });
    group.finish();
}

/// The `hybrid` mode against the paper's `ccw` on the same states. `hybrid`: each state with the
/// latches a run would hold there (an encounter held for the obstacles whose reactive area it is
/// in, so the barrier filter runs for those); `hybrid_circulating`: every obstacle circulating
/// on every state (an upper bound: the circulate field and both barriers everywhere);
/// `*_on_circulation_circle`: states on O1's circulation circle with O1 circulating, where a run
/// circulates (the realistic worst case: `ccw` evaluates only the path law there), one
/// evaluation and one RK4 step (with the mode update) per state. Then one RK4 step each from
/// one state deep in O1's band.
fn bench_circulation(c: &mut Criterion) {
    let mut group = c.benchmark_group("evaluate_case2_circulation");
    group.throughput(Throughput::Elements(STATES as u64));
    let s64 = states::<f64>();
    let ccw = paper::case2().circulation(Circulation::Ccw).guidance();
    group.bench_function("ccw", |b| b.iter(|| evaluate_all(&ccw, &s64)));
    let hybrid = paper::case2().circulation(Circulation::Hybrid).guidance();
    let held: Vec<[ObstacleState; 2]> = s64
        .iter()
        .map(|(t, s)| {
            let mut l = [ObstacleState::Free; 2];
            hybrid.update_latches(*t, s, &mut l);
            l
        })
        .collect();
    group.bench_function("hybrid", |b| {
        b.iter(|| {
            let mut out = [ObstacleEval::default(); 2];
            let mut acc = 0.0;
            for ((t, s), l) in s64.iter().zip(&held) {
                acc += black_box(hybrid.evaluate(black_box(*t), black_box(s), l, &mut out)).rate;
            }
            acc
        });
    });
    let mut circulating = [ObstacleState::Free; 2];
    for (i, o) in hybrid.obstacles().iter().enumerate() {
        let mut l = [ObstacleState::Free; 2];
        let edge = o.center() + Vec2::new(0.0, o.reactive_radius() - 0.5);
        hybrid.update_latches(0.0, &VehicleState::new(edge, 0.0).unwrap(), &mut l);
        let deep = o.center() + Vec2::new(0.0, o.repulsive_radius() + 0.5);
        hybrid.update_latches(0.0, &VehicleState::new(deep, 0.0).unwrap(), &mut l);
        circulating[i] = l[i];
    }
    assert!(circulating.iter().all(|l| l.mode() == Mode::Circulate));
    group.bench_function("hybrid_circulating", |b| {
        b.iter(|| evaluate_with(&hybrid, &s64, circulating));
    });

    // Where circulating costs most: on O1's circulation circle (outside its reactive area, so
    // `ccw` evaluates the path law alone there), heading along it, O1 circulating.
    let o1 = hybrid.obstacles()[0];
    let rc = gvf_core::hybrid::circulation_radius(o1.reactive_radius(), o1.repulsive_radius());
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let on_circle: Vec<(f64, VehicleState<f64>)> = (0..STATES)
        .map(|_| {
            let a = rng.range(-PI, PI);
            let eta = o1.center() + Vec2::new(a.cos(), a.sin()) * rc;
            let psi = a + PI / 2.0 + rng.range(-0.3, 0.3);
            (rng.range(0.0, 450.0), VehicleState::new(eta, psi).unwrap())
        })
        .collect();
    let o1_circulating = [circulating[0], ObstacleState::Free];
    group.bench_function("ccw_on_circulation_circle", |b| {
        b.iter(|| evaluate_all(&ccw, &on_circle));
    });
    group.bench_function("hybrid_on_circulation_circle", |b| {
        b.iter(|| evaluate_with(&hybrid, &on_circle, o1_circulating));
    });
    group.finish();

    let vehicle = Unicycle::new(1.0, Vec2::zeros()).unwrap();
    let mut group = c.benchmark_group("rk4_steps_on_circulation_circle");
    group.throughput(Throughput::Elements(STATES as u64));
    for (name, g, latches) in [
        ("ccw", &ccw, [ObstacleState::Free; 2]),
        ("hybrid", &hybrid, o1_circulating),
    ] {
        group.bench_function(name, |b| {
            let mut out = [ObstacleEval::default(); 2];
            b.iter(|| {
                let mut acc = 0.0;
                for (t, s) in &on_circle {
                    let mut l = latches;
                    let (next, _) =
                        vehicle.step(g, black_box(*t), 0.02, black_box(s), &mut l, &mut out);
                    acc += next.heading;
                }
                acc
            });
        });
    }
    group.finish();

    let state = VehicleState::new(Vec2::new(25.0, 22.0), -1.5).unwrap();
    let mut group = c.benchmark_group("rk4_step_case2_circulation");
    for (name, g) in [("ccw", &ccw), ("hybrid", &hybrid)] {
        group.bench_function(name, |b| {
            let (mut latches, mut out) = ([ObstacleState::Free; 2], [ObstacleEval::default(); 2]);
            b.iter(|| {
                vehicle.step(
                    g,
                    black_box(10.0),
                    0.02,
                    black_box(&state),
                    &mut latches,
                    &mut out,
                )
            });
        });
    }
    group.finish();
}

fn bench_step(c: &mut Criterion) {
    let g = paper::case2::<f64>().guidance();
    let vehicle = Unicycle::new(1.0, Vec2::zeros()).unwrap();
    let state = VehicleState::new(Vec2::new(25.0, 22.0), -1.5).unwrap();
    let (mut latches, mut out) = ([ObstacleState::Free; 2], [ObstacleEval::default(); 2]);
    c.bench_function("rk4_step_case2_f64", |b| {
        b.iter(|| {
            vehicle.step(
                &g,
                black_box(10.0),
                0.02,
                black_box(&state),
                &mut latches,
                &mut out,
            )
        });
    });
}

fn bench_run(c: &mut Criterion) {
    let g = paper::case2::<f64>().guidance();
    let vehicle = Unicycle::new(1.0, Vec2::zeros()).unwrap();
    let mut group = c.benchmark_group("run_case2");
    group.sample_size(10);
    group.bench_function("f64_450s_dt0.02", |b| {
        b.iter(|| {
            let mut state = VehicleState::new(Vec2::new(20.0, 60.0), -1.5).unwrap();
            let (mut latches, mut out) = ([ObstacleState::Free; 2], [ObstacleEval::default(); 2]);
            let dt = 0.02;
            for k in 0..22_500 {
                (state, _) =
                    vehicle.step(&g, f64::from(k) * dt, dt, &state, &mut latches, &mut out);
            }
            state
        });
    });
    group.finish();
}

/// A whole case-1 run (300 s) from the start where `auto` circles O2 for ever
/// (`scenarios/hybrid-case1.toml`, without its turn-rate limit), every obstacle `ccw` or
/// `hybrid` (which circulates round both obstacles on the way).
fn bench_case1_run(c: &mut Criterion) {
    let vehicle = Unicycle::new(1.0, Vec2::zeros()).unwrap();
    let mut group = c.benchmark_group("run_case1_deadlock_start");
    group.sample_size(10);
    for (name, circulation) in [("ccw", Circulation::Ccw), ("hybrid", Circulation::Hybrid)] {
        let g = paper::case1().circulation(circulation).guidance();
        group.bench_function(name, |b| {
            b.iter(|| {
                let mut state = VehicleState::new(Vec2::new(75.0, -7.5), PI).unwrap();
                let (mut latches, mut out) =
                    ([ObstacleState::Free; 2], [ObstacleEval::default(); 2]);
                for k in 0..15_000 {
                    (state, _) = vehicle.step(
                        &g,
                        f64::from(k) * 0.02,
                        0.02,
                        &state,
                        &mut latches,
                        &mut out,
                    );
                }
                state
            });
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    bench_evaluate,
    bench_circulation,
    bench_case1_run,
    bench_step,
    bench_run
);
criterion_main!(benches);
