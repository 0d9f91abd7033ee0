//! The cost of a step per vehicle model against the unicycle's: the runner's whole step (law,
//! plant, metrics; no signals kept, as a sweep runs) on the fixed-wing case 2 × 15 of
//! `tests/plants/fixed-wing-case2-x15.toml`, 60 s (6000 steps) per iteration.
//!
//! `cargo bench -p gvf-sim --bench plants -- --warm-up-time 1 --measurement-time 5`; the time
//! per step is the reported time divided by 6000 (criterion also prints it as throughput), and
//! `scripts/plants-bench.py` prints each model's ratio to the unicycle from criterion's
//! estimates.

// `criterion_group!` generates an undocumented function.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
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

criterion_group!(benches, steps);
criterion_main!(benches);
