//! `(φ, ∇φ, ∇²φ)` of the built-in circle and sinusoid against the same curves as formulas,
//! over a fixed set of 1024 pseudo-random points. Reported time is per point.

use criterion::{Criterion, Throughput, criterion_main};
use gvf_core::{Circle, LevelSet, Sinusoid, Vec2};
use gvf_expr::ExprPath;
use std::hint::black_box;

const N: usize = 1024;

/// Points in `[-50, 50]²` from a fixed linear congruential sequence (reproducible).
fn points() -> Vec<Vec2<f64>> {
    let mut s: u64 = 0x2545_F491_4F6C_DD1D;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) * 100.0 - 50.0
    };
    (0..N).map(|_| Vec2::new(next(), next())).collect()
}

fn sweep<L: LevelSet<f64>>(c: &mut Criterion, group: &str, name: &str, l: &L, pts: &[Vec2<f64>]) {
    let mut g = c.benchmark_group(group);
    g.throughput(Throughput::Elements(pts.len() as u64));
    g.bench_function(name, |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for p in pts {
                let e = black_box(l).eval(black_box(p));
                acc += e.value + e.gradient.x + e.hessian.m11 + e.hessian.m12;
            }
            acc
        });
    });
    g.finish();
}

fn bench(c: &mut Criterion) {
    let pts = points();
    let (a, k, ph) = (20.0, 2.0 * std::f64::consts::PI / 25.0, 0.3);
    sweep(c, "circle", "builtin", &Circle::new(6.0).unwrap(), &pts);
    sweep(
        c,
        "circle",
        "formula",
        &ExprPath::new("x^2 + y^2 - r^2", &[("r", 6.0)]).unwrap(),
        &pts,
    );
    sweep(
        c,
        "sinusoid",
        "builtin",
        &Sinusoid::new(a, k, ph).unwrap(),
        &pts,
    );
    let f = ExprPath::new(
        "y - A*sin(k*x + phase)",
        &[("A", a), ("k", k), ("phase", ph)],
    )
    .unwrap();
    sweep(c, "sinusoid", "formula", &f, &pts);
}

#[allow(missing_docs)]
mod group {
    criterion::criterion_group!(benches, super::bench);
}
use group::benches;
criterion_main!(benches);
