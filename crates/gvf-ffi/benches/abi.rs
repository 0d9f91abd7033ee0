//! What the C ABI costs: one evaluation of the paper's case-2 law (two obstacles) through
//! `gvf_f64_evaluate` / `gvf_f32_evaluate` (called through a function pointer, as C calls it:
//! no inlining across the boundary) against the same evaluation in Rust, over 1024 seeded
//! states of which a quarter lie inside a reactive area; with the per-obstacle parts written
//! and for the rate alone (`_rate`). Both sides do the same work: the state validated from its
//! numbers, the caller's obstacle states (not constants), the same parts asked for. The Rust
//! side is one call per evaluation (`rust_*`, as a control loop calls it) and, for reference,
//! the law inlined into the loop (`rust_inlined_*`, where the compiler may hoist the law's
//! loads out of the loop). Each precision is one generic function over the `Abi` trait of the
//! tests.
//!
//! `cargo bench -p gvf-ffi --bench abi -- --warm-up-time 1 --measurement-time 3`; the time per
//! evaluation is the reported time divided by 1024. `benches/instructions.sh` counts the
//! instructions per evaluation instead (independent of the machine's load).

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
use criterion::{BenchmarkGroup, Criterion, Throughput, criterion_group};
use gvf_core::math::lit;
use gvf_core::{
    Blend, Circle, Evaluation, Gains, Guidance, GvfError, Obstacle, ObstacleEval, ObstacleState,
    Placed, Shape, TargetMotion, Vec2, VehicleState,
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

/// What one pass over the states calls.
#[derive(Clone, Copy)]
enum Via {
    /// `Guidance::evaluate` inlined into the pass's loop: the compiler may hoist the law's
    /// loop-invariant loads and products out of the loop, which a control loop (one evaluation
    /// per tick, other work between) does not get, nor does a call through the ABI.
    Inlined,
    /// A Rust call per evaluation (`evaluate_call`, not inlined into the loop): what the ABI
    /// does, without the ABI.
    RustCall,
    /// `gvf_*_evaluate` through a function pointer.
    CAbi,
}

/// The law of the Rust calls: the ABI's path kind and two obstacles in a fixed array.
type RustLaw<T> = Guidance<T, Placed<Shape<T>, T>, [Obstacle<T>; 2]>;

/// Everything a pass needs, built once per precision.
struct Setup<T: Abi> {
    c_states: Vec<(T, GvfState<T>)>,
    g: RustLaw<T>,
    law: T::Law,
}

/// One Rust call per evaluation, as a control loop makes it: the state validated from its
/// numbers (as the ABI does), then the law's evaluation.
#[inline(never)]
fn evaluate_call<T: Abi>(
    g: &RustLaw<T>,
    t: T,
    s: &GvfState<T>,
    latches: &[ObstacleState],
    parts: &mut [ObstacleEval<T>],
) -> Result<Evaluation<T>, GvfError> {
    let s = VehicleState::new(Vec2::new(s.position[0], s.position[1]), s.heading)?;
    Ok(g.evaluate(t, &s, latches, parts))
}

impl<T: Abi> Setup<T> {
    fn new(raw: &[[f64; 4]]) -> Self {
        let rust_states: Vec<(T, VehicleState<T>)> = raw
            .iter()
            .map(|&[t, x, y, psi]| {
                let s = VehicleState::new(Vec2::new(lit(x), lit(y)), lit(psi)).unwrap();
                (lit(t), s)
            })
            .collect();
        let g = core_law::<T>();
        let (config, obstacles) = c_config::<T>();
        let law = T::init(&config, &obstacles).unwrap();
        let c_states = rust_states
            .iter()
            .map(|(t, s)| {
                let position = [s.position.x, s.position.y];
                let heading = s.heading;
                (*t, GvfState { position, heading })
            })
            .collect();
        Self { c_states, g, law }
    }

    /// One evaluation of each state by `call`, asking for `n_parts` per-obstacle parts; the
    /// sum of the rates.
    fn pass(&self, via: Via, n_parts: usize) -> T {
        let mut acc = T::zero();
        match via {
            Via::Inlined => {
                // The caller's latches, as the ABI's states: not constants the compiler sees.
                let latches = black_box([ObstacleState::Free; 2]);
                let mut out = [ObstacleEval::default(); 2];
                for (t, s) in &self.c_states {
                    // The same numbers as the ABI's, validated per call as the ABI does (a
                    // Rust control loop builds its state from its sensors' numbers so).
                    let s = black_box(s);
                    let p = Vec2::new(s.position[0], s.position[1]);
                    let Ok(s) = VehicleState::new(p, s.heading) else {
                        continue;
                    };
                    let ev = self
                        .g
                        .evaluate(black_box(*t), &s, &latches, &mut out[..n_parts]);
                    acc += black_box(ev).rate;
                    // The parts are the caller's, as through the ABI: they must be written.
                    black_box(&mut out);
                }
            }
            Via::RustCall => {
                let latches = black_box([ObstacleState::Free; 2]);
                let mut parts = [ObstacleEval::default(); 2];
                for (t, s) in &self.c_states {
                    let ev =
                        evaluate_call(&self.g, black_box(*t), s, &latches, &mut parts[..n_parts]);
                    if let Ok(ev) = black_box(ev) {
                        acc += ev.rate;
                    }
                }
            }
            Via::CAbi => {
                let evaluate = black_box(T::EVALUATE);
                let states = [GvfObstacleState::default(); 2];
                let mut parts = [abi::part::<T>(); 2];
                let mut out = MaybeUninit::uninit();
                for (t, s) in &self.c_states {
                    // SAFETY: pointers from live values and arrays of the stated lengths; `out`
                    // is written on success, which the debug assertion checks.
                    acc += unsafe {
                        let st = evaluate(
                            &self.law,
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
            }
        }
        acc
    }
}

/// The benchmarks of precision `T`: name, the way it calls, parts asked for. With the per-obstacle parts
/// written (`rust_f64`, `c_abi_f64`, ...), and for the rate alone (`..._rate`: no parts asked
/// for, as the C example calls it).
fn variants<T: Abi>() -> Vec<(String, Via, usize)> {
    let name = std::any::type_name::<T>();
    vec![
        (format!("rust_inlined_{name}"), Via::Inlined, 2),
        (format!("rust_{name}"), Via::RustCall, 2),
        (format!("c_abi_{name}"), Via::CAbi, 2),
        (format!("rust_inlined_{name}_rate"), Via::Inlined, 0),
        (format!("rust_{name}_rate"), Via::RustCall, 0),
        (format!("c_abi_{name}_rate"), Via::CAbi, 0),
    ]
}

fn bench_precision<T: Abi>(group: &mut BenchmarkGroup<'_, WallTime>, raw: &[[f64; 4]]) {
    let setup = Setup::<T>::new(raw);
    for (name, call, n_parts) in variants::<T>() {
        group.bench_function(name, |b| b.iter(|| setup.pass(call, n_parts)));
    }
}

/// Runs benchmark `name` of precision `T` for `passes` passes, if it is one of `T`'s.
fn run<T: Abi>(raw: &[[f64; 4]], name: &str, passes: usize) -> bool {
    let Some((_, call, n_parts)) = variants::<T>().into_iter().find(|v| v.0 == name) else {
        return false;
    };
    let setup = Setup::<T>::new(raw);
    let mut acc = T::zero();
    for _ in 0..passes {
        acc += setup.pass(call, n_parts);
    }
    println!("{name}: {passes} passes of {STATES}, sum of rates {acc}");
    true
}

/// `--count NAME PASSES`: runs benchmark `NAME` for `PASSES` passes over the states and exits,
/// for `perf stat -e instructions` (see `instructions.sh`); `true` if asked.
fn count() -> bool {
    let args: Vec<String> = std::env::args().collect();
    let Some(i) = args.iter().position(|a| a == "--count") else {
        return false;
    };
    let (name, passes) = (&args[i + 1], args[i + 2].parse::<usize>().unwrap());
    let raw = states();
    assert!(
        run::<f64>(&raw, name, passes) || run::<f32>(&raw, name, passes),
        "no benchmark {name}"
    );
    true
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

fn main() {
    if !count() {
        benches();
        Criterion::default().configure_from_args().final_summary();
    }
}
