//! Times gvf against the plain C reference of the case-2 law on the same 1,000,000 states in
//! one process, alternating: per round one pass of each over every state (the order swapped
//! from round to round), then the medians and their ratios.
//!
//! - `plain_c`: `plain_case2_rate` (`c/plain_case2.c`, system `cc -O2`);
//! - `c_abi_f64`: `gvf_f64_evaluate` through a function pointer, as C calls it (no parts);
//! - `rust_f64`, `rust_f32`: gvf-core's `Guidance::rate`, one call per state (not inlined).
//!
//! `cargo bench -p gvf-plain-c --bench versus_c` (environment: `STATES`, default 1000000;
//! `ROUNDS`, default 6; `ONLY`, one name: that pass alone, for counting its instructions with
//! valgrind, `scripts/bench-c.sh`).

use std::fmt::Write as _;
use std::hint::black_box;
use std::time::Instant;

use gvf_core::math::lit;
use gvf_core::{
    Blend, Circle, Gains, Guidance, Obstacle, ObstacleState, Real, TargetMotion, Vec2, VehicleState,
};
use gvf_plain_c::{OBSTACLES, gvf_law, gvf_rate, plain_rate, states};

/// One pass over every state: the sum of the rates.
type Pass<'a> = Box<dyn Fn() -> f64 + 'a>;

type CoreLaw<T> = Guidance<T, Circle<T>, [Obstacle<T>; 2]>;

fn core_law<T: Real>() -> CoreLaw<T> {
    let v2 = |x: f64, y: f64| Vec2::new(lit::<T>(x), lit(y));
    Guidance::new(
        Circle::new(lit(6.0)).unwrap(),
        TargetMotion::new(Vec2::zeros(), v2(0.3, 0.0), T::zero(), T::zero()).unwrap(),
        OBSTACLES.map(|(x, y, r1, r2)| Obstacle::new(v2(x, y), lit(r1), lit(r2)).unwrap()),
        Gains::new(lit(0.1), lit(1.0), lit(0.1), lit(1.0)).unwrap(),
        Blend::new(lit(100.0), lit(1.0)).unwrap(),
        T::one(),
        Vec2::zeros(),
    )
    .unwrap()
}

#[inline(never)]
fn core_rate<T: Real>(g: &CoreLaw<T>, t: T, s: &VehicleState<T>) -> T {
    g.rate(t, s, &[ObstacleState::Free; 2])
}

fn env(name: &str, default: usize) -> usize {
    std::env::var(name).map_or(default, |v| {
        v.parse()
            .unwrap_or_else(|_| panic!("{name}: not a count: {v}"))
    })
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn main() {
    // `cargo bench` passes `--bench`; a filter or other flags are not used.
    let n = env("STATES", 1_000_000);
    let rounds = env("ROUNDS", 6);
    let raw = states(n, 0x2545_f491_4f6c_dd1d);
    let law = gvf_law();
    let evaluate = black_box(gvf_ffi::gvf_f64_evaluate as gvf_plain_c::Evaluate);
    let g64 = core_law::<f64>();
    let g32 = core_law::<f32>();
    let s64: Vec<(f64, VehicleState<f64>)> = raw
        .iter()
        .map(|&[t, x, y, psi]| (t, VehicleState::new(Vec2::new(x, y), psi).unwrap()))
        .collect();
    let s32: Vec<(f32, VehicleState<f32>)> = raw
        .iter()
        .map(|&[t, x, y, psi]| {
            let p = Vec2::new(x as f32, y as f32);
            (t as f32, VehicleState::new(p, psi as f32).unwrap())
        })
        .collect();
    let mut passes: Vec<(&str, Pass)> = vec![
        (
            "plain_c",
            Box::new(|| {
                raw.iter()
                    .map(|s| plain_rate(black_box(s[0]), s[1], s[2], s[3]))
                    .sum()
            }),
        ),
        (
            "c_abi_f64",
            Box::new(|| {
                raw.iter()
                    .map(|s| gvf_rate(evaluate, &law, black_box(s)))
                    .sum()
            }),
        ),
        (
            "rust_f64",
            Box::new(|| {
                s64.iter()
                    .map(|(t, s)| core_rate(&g64, black_box(*t), s))
                    .sum()
            }),
        ),
        (
            "rust_f32",
            Box::new(|| {
                s32.iter()
                    .map(|(t, s)| f64::from(core_rate(&g32, black_box(*t), s)))
                    .sum()
            }),
        ),
    ];
    if let Ok(only) = std::env::var("ONLY") {
        passes.retain(|(name, _)| *name == only);
        assert!(!passes.is_empty(), "ONLY: no pass {only}");
    }
    let mut times = vec![Vec::new(); passes.len()];
    println!("{n} states, {rounds} rounds, ns per evaluation:");
    for round in 0..rounds {
        // Alternate the order so that neither side always runs first in a round.
        let order: Vec<usize> = if round % 2 == 0 {
            (0..passes.len()).collect()
        } else {
            (0..passes.len()).rev().collect()
        };
        let mut line = format!("round {round}:");
        for &i in &order {
            let start = Instant::now();
            black_box((passes[i].1)());
            let ns = start.elapsed().as_secs_f64() * 1e9 / n as f64;
            times[i].push(ns);
            let _ = write!(line, " {} {ns:.1}", passes[i].0);
        }
        println!("{line}");
    }
    let medians: Vec<f64> = times.iter_mut().map(|t| median(t)).collect();
    for (i, (name, _)) in passes.iter_mut().enumerate() {
        println!(
            "{name:>10}: median {:6.1} ns, {:.2} x the first",
            medians[i],
            medians[i] / medians[0],
        );
    }
}
