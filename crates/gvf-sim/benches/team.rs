//! The cost of a team against its vehicles flown independently: the four vehicles of
//! `scenarios/team-case2-separation.toml` over 60 s (3000 steps), as one team (each seeing the
//! three others, stepped together) and as four separate one-vehicle runs one after the other
//! (the same vehicles without `separation`), no signals kept, as a sweep runs.
//!
//! Group `coordination`: the four vehicles of `scenarios/team-case2-spaced.toml` over 60 s as one
//! coordinated team (`[coordination]`, no separation) and as four one-vehicle runs (the
//! scenario's [`Scenario::single_vehicle`], which drops the coordination).
//!
//! `cargo bench -p gvf-sim --bench team -- --warm-up-time 1 --measurement-time 5`, then
//! `scripts/criterion-table.py team/independent,team coordination/independent,coordinated`
//! prints the ratios.

// `criterion_group!` generates an undocumented function.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use gvf_sim::{RunOptions, Scenario, run_with};

fn scenarios() -> (Scenario, Vec<Scenario>) {
    let text = include_str!("../../../scenarios/team-case2-separation.toml")
        .replace("duration = 300.0", "duration = 60.0");
    let blind = (text.lines())
        .filter(|l| !l.starts_with("separation"))
        .collect::<Vec<_>>()
        .join("\n");
    let team = Scenario::from_toml(&text).unwrap();
    assert!(team.is_team());
    let blind = Scenario::from_toml(&blind).unwrap();
    let alone = (0..blind.vehicles().len())
        .map(|i| blind.single_vehicle(i))
        .collect();
    (team, alone)
}

fn team(c: &mut Criterion) {
    let (team, alone) = scenarios();
    let options = RunOptions {
        signals: false,
        cancel: None,
    };
    let mut group = c.benchmark_group("team");
    group.bench_function("independent", |b| {
        b.iter(|| {
            for s in &alone {
                black_box(run_with(black_box(s), options));
            }
        });
    });
    group.bench_function("team", |b| {
        b.iter(|| run_with(black_box(&team), options));
    });
    group.finish();
}

fn coordination(c: &mut Criterion) {
    let text = include_str!("../../../scenarios/team-case2-spaced.toml")
        .replace("duration = 300.0", "duration = 60.0");
    let team = Scenario::from_toml(&text).unwrap();
    assert!(team.coordination().is_some());
    let alone: Vec<Scenario> = (0..team.vehicles().len())
        .map(|i| team.single_vehicle(i))
        .collect();
    assert!(alone.iter().all(|s| !s.is_team()));
    let options = RunOptions {
        signals: false,
        cancel: None,
    };
    let mut group = c.benchmark_group("coordination");
    group.bench_function("independent", |b| {
        b.iter(|| {
            for s in &alone {
                black_box(run_with(black_box(s), options));
            }
        });
    });
    group.bench_function("coordinated", |b| {
        b.iter(|| run_with(black_box(&team), options));
    });
    group.finish();
}

criterion_group!(benches, team, coordination);
criterion_main!(benches);
