//! What the C ABI costs: one evaluation of the paper's case-2 law (two obstacles, per-obstacle
//! parts written) through `gvf_f64_evaluate` / `gvf_f32_evaluate` (called through a function
//! pointer, as C calls it: no inlining across the boundary) against the same call on the core's
//! `Guidance`, over 1024 seeded states of which a quarter lie inside a reactive area. Each
//! precision is one generic function over the `Abi` trait of the tests.
//!
//! `cargo bench -p gvf-ffi --bench abi -- --warm-up-time 1 --measurement-time 3`; the time per
//! evaluation is the reported time divided by 1024.

// `criterion_group!` generates an undocumented function.
#![allow(missing_docs, unreachable_pub, clippy::borrow_as_ptr)]

// Shared with the tests, which use the rest of it.
#[allow(dead_code)]
#[path = "../tests/common/abi.rs"]
mod abi;

use std::f64::consts::PI;
use std::hint::black_box;
use std::mem::MaybeUninit;

use abi::Abi;
use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, Throughput, criterion_group, criterion_main};
use gvf_core::math::lit;
use gvf_core::{
    Blend, Circle, Gains, Guidance, Latch, Obstacle, ObstacleEval, Placed, Shape, TargetMotion,
    Vec2, VehicleState,
};
use gvf_ffi::{GvfCirculation, GvfConfig, GvfObstacle, GvfObstacleState, GvfPathKind, GvfState};

const STATES: usize = 1024;

/// xorshift64*: a fixed, dependency-free sequence.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// `(t, x, y, psi)`: every fourth inside one obstacle's reactive annulus.
fn states() -> Vec<[f64; 4]> {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let obs = [(30.0, 20.0, 8.0, 3.0), (40.0, 50.0, 6.0, 2.0)];
    (0..STATES)
        .map(|i| {
            let t = rng.range(0.0, 450.0);
            let psi = rng.range(-PI, PI);
            let (x, y) = if i % 4 == 0 {
                let (cx, cy, r1, r2) = obs[(i / 4) % 2];
                let r = rng.range(r2 + 0.05, r1 - 0.05);
                let a = rng.range(-PI, PI);
                (cx + r * f64::cos(a), cy + r * f64::sin(a))
            } else {
                (rng.range(-10.0, 150.0), rng.range(-10.0, 70.0))
            };
            [t, x, y, psi]
        })
        .collect()
}

fn core_law<T: Abi>() -> Guidance<T, Placed<Shape<T>, T>, [Obstacle<T>; 2]> {
    let v2 = |x: f64, y: f64| Vec2::new(lit::<T>(x), lit(y));
    Guidance::new(
        Placed::new(
            Shape::Circle(Circle::new(lit(6.0)).unwrap()),
            Vec2::zeros(),
            T::zero(),
        )
        .unwrap(),
        TargetMotion::new(Vec2::zeros(), v2(0.3, 0.0), T::zero(), T::zero()).unwrap(),
        [
            Obstacle::new(v2(30.0, 20.0), lit(8.0), lit(3.0)).unwrap(),
            Obstacle::new(v2(40.0, 50.0), lit(6.0), lit(2.0)).unwrap(),
        ],
        Gains::new(lit(0.1), lit(1.0), lit(0.1), lit(1.0)).unwrap(),
        Blend::new(lit(100.0), lit(1.0)).unwrap(),
        T::one(),
        Vec2::zeros(),
    )
    .unwrap()
}

fn c_config<T: Abi>() -> (GvfConfig<T>, [GvfObstacle<T>; 2]) {
    let mut c = T::config_default();
    c.path.kind = GvfPathKind::GvfPathCircle as u32;
    c.path.radius = lit(6.0);
    c.target.velocity = [lit(0.3), T::zero()];
    c.speed = T::one();
    let o = |x: f64, y: f64, r1: f64, r2: f64| GvfObstacle {
        center: [lit(x), lit(y)],
        velocity: [T::zero(); 2],
        reactive_radius: lit(r1),
        repulsive_radius: lit(r2),
        k_o1: T::zero(),
        k_o2: T::zero(),
        circulation: GvfCirculation::GvfCirculationCcw as u32,
        own_gains: 0,
    };
    (c, [o(30.0, 20.0, 8.0, 3.0), o(40.0, 50.0, 6.0, 2.0)])
}

/// The Rust calls (a fixed array and a `Vec` of obstacles) and the C ABI's, in precision `T`:
/// with the per-obstacle parts written (`rust_f64`, `c_abi_f64`, ...), and for the rate alone
/// (`..._rate`: no parts asked for, as the C example calls it).
fn bench_precision<T: Abi>(group: &mut BenchmarkGroup<'_, WallTime>, raw: &[[f64; 4]]) {
    let name = std::any::type_name::<T>();
    let rust_states: Vec<(T, VehicleState<T>)> = raw
        .iter()
        .map(|&[t, x, y, psi]| {
            let s = VehicleState::new(Vec2::new(lit(x), lit(y)), lit(psi)).unwrap();
            (lit(t), s)
        })
        .collect();
    let g = core_law::<T>();
    let gv = Guidance::new(
        *g.path(),
        *g.target(),
        g.obstacles().to_vec(),
        *g.gains(),
        *g.blend(),
        g.speed(),
        g.wind(),
    )
    .unwrap();
    let (config, obstacles) = c_config::<T>();
    let law = T::init(&config, &obstacles).unwrap();
    let c_states: Vec<(T, GvfState<T>)> = rust_states
        .iter()
        .map(|(t, s)| {
            let position = [s.position.x, s.position.y];
            (
                *t,
                GvfState {
                    position,
                    heading: s.heading,
                },
            )
        })
        .collect();
    let evaluate = black_box(T::EVALUATE);
    for (n_parts, suffix) in [(2, ""), (0, "_rate")] {
        group.bench_function(format!("rust_{name}{suffix}"), |b| {
            let latches = [Latch::Free; 2];
            let mut out = [ObstacleEval::default(); 2];
            b.iter(|| {
                let mut acc = T::zero();
                for (t, s) in &rust_states {
                    let parts = &mut out[..n_parts];
                    acc += black_box(g.evaluate(black_box(*t), black_box(s), &latches, parts)).rate;
                    // The parts are the caller's, as through the ABI: they must be written.
                    black_box(&mut out);
                }
                acc
            });
        });
        if n_parts > 0 {
            group.bench_function(format!("rust_{name}_vec"), |b| {
                let latches = [Latch::Free; 2];
                let mut out = [ObstacleEval::default(); 2];
                b.iter(|| {
                    let mut acc = T::zero();
                    for (t, s) in &rust_states {
                        let ev = gv.evaluate(black_box(*t), black_box(s), &latches, &mut out);
                        acc += black_box(ev).rate;
                        black_box(&mut out);
                    }
                    acc
                });
            });
        }
        group.bench_function(format!("c_abi_{name}{suffix}"), |b| {
            let states = [GvfObstacleState::default(); 2];
            let mut parts = [abi::part::<T>(); 2];
            let mut out = MaybeUninit::uninit();
            b.iter(|| {
                let mut acc = T::zero();
                for (t, s) in &c_states {
                    // SAFETY: pointers from live values and arrays of the stated lengths; `out`
                    // is written on success, which the debug assertion checks.
                    acc += unsafe {
                        let st = evaluate(
                            &law,
                            black_box(*t),
                            black_box(s),
                            states.as_ptr(),
                            2,
                            parts.as_mut_ptr(),
                            n_parts,
                            out.as_mut_ptr(),
                            std::ptr::null_mut(),
                        );
                        debug_assert_eq!(st, gvf_ffi::GvfStatus::GvfStatusOk);
                        black_box(out.assume_init_ref()).rate
                    };
                }
                acc
            });
        });
    }
}

fn bench(c: &mut Criterion) {
    let raw = states();
    let mut group = c.benchmark_group("evaluate_case2");
    group.throughput(Throughput::Elements(STATES as u64));
    bench_precision::<f64>(&mut group, &raw);
    bench_precision::<f32>(&mut group, &raw);
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
