//! Times a sweep's runs against a bare stepping loop over the same runs, on 1 and 2 threads:
//! `cargo run --release -p gvf-sim --example sweep_timing -- SWEEP.toml [RUNS] [PAIRS]`
//! (`scripts/bench-sweep.sh` runs it on `scenarios/sweeps/case2-random-starts.toml`).
//!
//! *bare*: the scenarios built beforehand (not timed), then per run only `Unicycle::step` (the
//! latch update, the law and RK4) for the scenario's steps. *sweep*: `Sweep::run_range`, what
//! `gvf-cli sweep` does per run (the scenario built from the sweep, the runner with its metrics
//! and non-finite checks, the table row). The two alternate, `PAIRS` times, so that a load that
//! drifts affects both alike; medians are printed.
use std::hint::black_box;
use std::time::Instant;

use gvf_core::{ObstacleEval, ObstacleState};
use gvf_sim::{Scenario, Sweep};
use rayon::prelude::*;

/// The runner's loop without metrics, checks or samples; returns the final x (kept so that the
/// loop is not optimised away).
fn bare(s: &Scenario) -> f64 {
    let guidance = s.guidance(0);
    let vehicle = s.unicycle(0);
    let n_obs = s.obstacles().len();
    let mut latches = vec![ObstacleState::Free; n_obs];
    let mut out = vec![ObstacleEval::default(); n_obs];
    let dt = s.dt();
    let mut state = s.vehicles()[0].start;
    for k in 0..s.steps() {
        let t = k as f64 * dt;
        state = vehicle
            .step(&guidance, t, dt, &state, &mut latches, &mut out)
            .0;
    }
    state.position.x
}

fn seconds(f: impl FnOnce()) -> f64 {
    let t0 = Instant::now();
    f();
    t0.elapsed().as_secs_f64()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let mut args = std::env::args().skip(1);
    let path = args
        .next()
        .expect("usage: sweep_timing SWEEP.toml [RUNS] [PAIRS]");
    let runs: u64 = args.next().map_or(1000, |r| r.parse().expect("RUNS"));
    let pairs: usize = args.next().map_or(3, |r| r.parse().expect("PAIRS"));
    let text = std::fs::read_to_string(&path).expect("readable sweep file");
    let dir = std::path::Path::new(&path)
        .parent()
        .unwrap_or(std::path::Path::new("."));
    let sweep = Sweep::from_toml_in(&text, dir).unwrap_or_else(|e| {
        eprintln!("error: {path}: {e}");
        std::process::exit(2);
    });
    let n = runs.min(sweep.len());
    let built: Vec<Scenario> = (0..n)
        .map(|i| sweep.scenario(i).expect("valid run"))
        .collect();
    // Validation builds every run's scenario (as the run does again): its cost per run.
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("thread pool");
    let validate = seconds(|| {
        one.install(|| sweep.validate(None)).expect("valid sweep");
    });
    println!(
        "{path}: first {n} of {} runs, {} steps each; validating (building) a run's scenario {:.1} us",
        sweep.len(),
        built[0].steps(),
        validate / sweep.len() as f64 * 1e6
    );
    let mut medians = Vec::new();
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("thread pool");
        let (mut tb, mut ts, mut ratio) = (Vec::new(), Vec::new(), Vec::new());
        for _ in 0..pairs {
            let b = seconds(|| {
                black_box(pool.install(|| built.par_iter().map(bare).sum::<f64>()));
            });
            let s = seconds(|| {
                pool.install(|| {
                    sweep
                        .run_range(0..n, None, &|| {}, |rows| {
                            black_box(rows);
                        })
                        .expect("valid runs");
                });
            });
            tb.push(b);
            ts.push(s);
            ratio.push(s / b);
        }
        let (b, s) = (median(tb), median(ts));
        println!(
            "{threads} thread(s): bare {:.0} runs/s, sweep {:.0} runs/s, sweep / bare {:.3} (median of {pairs} pairs)",
            n as f64 / b,
            n as f64 / s,
            median(ratio)
        );
        medians.push((b, s));
    }
    let (one, two) = (medians[0], medians[1]);
    println!(
        "2 threads / 1 thread: bare {:.2}x, sweep {:.2}x",
        one.0 / two.0,
        one.1 / two.1
    );
}
