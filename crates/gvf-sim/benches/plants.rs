//! The cost of a step per vehicle model against the unicycle's: the runner's whole step (law,
//! plant, metrics; no signals kept, as a sweep runs) on the fixed-wing case 2 × 15 of
//! `tests/plants/fixed-wing-case2-x15.toml`, 60 s (6000 steps) per iteration.
//!
//! A second group, `step-from-states`, times one step from each of the same 600 states for every
//! model (the continuous loop), so that the models' different trajectories, which change what
//! the law costs, do not enter the ratio.
//!
//! `cargo bench -p gvf-sim --bench plants -- --warm-up-time 1 --measurement-time 5`; the time
//! per step is the reported time divided by 6000 (600 for the second group; criterion also
//! prints it as throughput), and
//! `scripts/plants-bench.py` prints each model's ratio to the unicycle from criterion's
//! estimates.

// `criterion_group!` generates an undocumented function.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use gvf_core::{ObstacleEval, ObstacleState};
use gvf_sim::{RunOptions, Scenario, run_with};

/// The vehicle lines of the base file that each variant replaces.
const MODEL: &str =
    "model = \"fixed-wing\"\nmax_bank = 0.6458\nbank_time_constant = 0.5\nguidance_rate = 20.0\n";

/// `(name, vehicle lines)`: the unicycle with the fixed-wing's turn-rate limit, then the models
/// (`-turbulence`: with light Dryden turbulence).
const VARIANTS: [(&str, &str); 6] = [
    ("unicycle", "max_turn_rate = 0.4927\n"),
    ("fixed-wing", "model = \"fixed-wing\"\nmax_bank = 0.6458\n"),
    (
        "fixed-wing-20hz",
        "model = \"fixed-wing\"\nmax_bank = 0.6458\nguidance_rate = 20.0\n",
    ),
    (
        "boat-20hz",
        "model = \"boat\"\nrudder_gain = 1.0\nmax_rudder = 0.4927\nguidance_rate = 20.0\n",
    ),
    (
        "fixed-wing-20hz-noise-latency",
        "model = \"fixed-wing\"\nmax_bank = 0.6458\nguidance_rate = 20.0\nlatency = 0.05\nnoise = { position = 1.0, heading = 0.02, wind = 0.5 }\n",
    ),
    (
        "fixed-wing-turbulence",
        "model = \"fixed-wing\"\nmax_bank = 0.6458\n",
    ),
];

const STEPS: u64 = 6000;

fn scenario(name: &str, lines: &str) -> Scenario {
    let base = include_str!("../tests/plants/fixed-wing-case2-x15.toml");
    let mut text = base
        .replace(MODEL, lines)
        .replace("duration = 450.0", "duration = 60.0");
    if name.ends_with("turbulence") {
        text = text.replace("[gains]", "[wind]\nturbulence = \"light\"\n\n[gains]");
    }
    assert!(
        text.contains(lines),
        "the base file's vehicle lines changed"
    );
    let s = Scenario::from_toml(&text).unwrap();
    assert_eq!(s.steps() as u64, STEPS);
    s
}

fn steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("step");
    group.throughput(Throughput::Elements(STEPS));
    for (name, lines) in VARIANTS {
        let s = scenario(name, lines);
        let options = RunOptions {
            signals: false,
            cancel: None,
        };
        group.bench_function(name, |b| b.iter(|| run_with(black_box(&s), options)));
    }
    group.finish();
}

/// One step of the loop from each of the same 600 states (every 10th step of the unicycle's
/// run), per model: the cost of a step with the trajectory's influence on the law's cost
/// removed (the continuous loop: the law at every RK4 stage).
fn steps_from_states(c: &mut Criterion) {
    let uni = scenario(VARIANTS[0].0, VARIANTS[0].1);
    let (law, mut pilot) = (uni.law(0), uni.autopilot(0));
    let n = uni.obstacles().len();
    let (mut latches, mut out) = (
        vec![ObstacleState::Free; n],
        vec![ObstacleEval::default(); n],
    );
    let mut states = Vec::new();
    for k in 0..STEPS as usize {
        if k % 10 == 0 {
            states.push((k as f64 * uni.dt(), pilot.state, latches.clone()));
        }
        pilot.step(
            &law,
            k as f64 * uni.dt(),
            uni.dt(),
            &mut latches,
            &mut out,
            None,
        );
    }
    let mut group = c.benchmark_group("step-from-states");
    group.throughput(Throughput::Elements(states.len() as u64));
    for (name, lines) in &VARIANTS[..4] {
        let s = scenario(name, lines);
        let law = s.law(0);
        let mut pilot = s.autopilot(0);
        let dt = s.dt();
        group.bench_function(*name, |b| {
            b.iter(|| {
                for (t, state, l) in &states {
                    latches.clone_from(l);
                    pilot.set_state(*state);
                    black_box(pilot.step(&law, *t, dt, &mut latches, &mut out, None));
                }
            });
        });
    }
    group.finish();
}

criterion_group!(benches, steps, steps_from_states);
criterion_main!(benches);
