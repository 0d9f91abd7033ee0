//! The cost of a parametric run against a level-set run of the same length: the runner's whole
//! run (law, RK4, metrics; no signals kept, as a sweep runs) of one unicycle at 12 m/s for 100 s
//! (2000 steps of 0.05 s), on an ellipse as a level set (`kind = "ellipse"`) and as a parametric
//! curve, and on the trefoil of `scenarios/parametric-trefoil.toml`.
//!
//! `cargo bench -p gvf-sim --bench parametric -- --warm-up-time 1 --measurement-time 5`, then
//! `scripts/criterion-table.py run_100s/level_set_ellipse,parametric_ellipse
//! run_100s/level_set_ellipse,parametric_trefoil`.

// `criterion_group!` generates an undocumented function.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use gvf_sim::{RunOptions, Scenario, run_with};

const STEPS: u64 = 2000;

/// A scenario of one vehicle flying the `[path]` lines `path`.
fn scenario(path: &str) -> Scenario {
    let text = format!(
        "name = \"bench\"\n[simulation]\nduration = 100.0\ndt = 0.05\n[path]\n{path}\n[gains]\nk_p1 = 0.01\nk_p2 = 1.0\n[[vehicles]]\nname = \"v\"\nposition = [300.0, -200.0]\nheading = 2.0\nspeed = 12.0\n"
    );
    Scenario::from_toml(&text).expect("a valid bench scenario")
}

fn runs(c: &mut Criterion) {
    let cases = [
        (
            "level_set_ellipse",
            "kind = \"ellipse\"\nsemi_axes = [200.0, 120.0]",
        ),
        (
            "parametric_ellipse",
            "kind = \"parametric\"\ncurve = \"ellipse\"\nsemi_axes = [200.0, 120.0]\nbeta = 0.006\nk = [0.008, 0.008]",
        ),
        (
            "parametric_trefoil",
            "kind = \"parametric\"\ncurve = \"trefoil\"\nradii = [160.0, 80.0]\nfrequencies = [0.005, 0.0075]\nk = [0.008, 0.008]",
        ),
    ];
    let mut g = c.benchmark_group("run_100s");
    g.throughput(Throughput::Elements(STEPS));
    let options = RunOptions {
        signals: false,
        cancel: None,
    };
    for (name, path) in cases {
        let s = scenario(path);
        g.bench_function(name, |b| {
            b.iter(|| black_box(run_with(black_box(&s), options)));
        });
    }
    g.finish();
}

criterion_group!(benches, runs);
criterion_main!(benches);
