//! The parametric field's convergence sweep (docs/parametric.md, "Sweep"): for a trefoil, a
//! figure-eight and a closed survey spline, in a static and in a moving, turning target frame,
//! runs from every crossing point of the curve and from random points up to 1.5 km away, with
//! random headings and `w` started at the nearest curve point. Prints a Markdown table: runs,
//! converged (final distance to `f(w)` below 0.05 m after 800 s), singular steps, the worst
//! final distance.
//!
//! `cargo run --release -p gvf-core --features parametric --example parametric_sweep`

use gvf_core::parametric::{
    CubicSpline, Curve, Lissajous, Paced, ParametricGains, ParametricGuidance, ParametricState,
    Trefoil, nearest_w,
};
use gvf_core::{GvfError, TargetMotion, Unicycle, Vec2};

/// xorshift64*, a fixed sequence (the tests' generator).
struct Rng(u64);
impl Rng {
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        #[allow(clippy::cast_precision_loss)]
        let u = (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}

/// The points where the curve crosses itself, to 2 m, over one period.
fn crossings(curve: &dyn Curve<f64>, period: f64) -> Vec<Vec2<f64>> {
    let n = 2000_u32;
    let at = |i: u32| curve.eval(period * f64::from(i) / f64::from(n)).point;
    let mut found: Vec<Vec2<f64>> = Vec::new();
    for i in 0..n {
        for j in (i + 50)..(n - 50 + i.min(50)) {
            let p = at(i);
            if (p - at(j)).norm() < 2.0 && found.iter().all(|q| (q - p).norm() > 20.0) {
                found.push(p);
            }
        }
    }
    found
}

fn main() -> Result<(), GvfError> {
    let trefoil = Trefoil::new(160.0, 80.0, 0.005, 0.0075)?;
    let eight = Paced::new(
        Lissajous::new(
            Vec2::new(200.0, 100.0),
            Vec2::new(1.0, 2.0),
            Vec2::new(0.0, -std::f64::consts::FRAC_PI_2),
        )?,
        1.0 / 250.0,
    )?;
    let survey = [
        Vec2::new(0.0, 0.0),
        Vec2::new(300.0, 0.0),
        Vec2::new(300.0, 60.0),
        Vec2::new(0.0, 60.0),
        Vec2::new(0.0, 120.0),
        Vec2::new(300.0, 120.0),
        Vec2::new(150.0, -80.0),
    ];
    let spline = Paced::new(CubicSpline::<f64, 16>::new(&survey)?, 1.0 / 200.0)?;
    let curves: [(&str, &dyn Curve<f64>); 3] = [
        ("trefoil", &trefoil),
        ("figure-eight", &eight),
        ("survey spline", &spline),
    ];
    let gains = ParametricGains::new(0.008, 0.008, 1.0, 0.1)?;
    let frames = [
        ("static", TargetMotion::fixed()),
        (
            "moving, turning",
            TargetMotion::new(Vec2::zeros(), Vec2::new(3.0, 1.0), 0.3, 0.002)?,
        ),
    ];
    let (speed, dt, steps) = (12.0, 0.05, 16_000_u32);
    let vehicle = Unicycle::new(speed, Vec2::zeros())?;
    println!(
        "| curve | frame | runs | from a crossing | converged | singular steps | worst final distance (m) |"
    );
    println!("|---|---|---:|---:|---:|---:|---:|");
    let mut rng = Rng(2024);
    for (name, curve) in curves {
        let period = curve.period().unwrap_or(1.0);
        let cross = crossings(curve, period);
        for (frame_name, target) in frames {
            let guidance = ParametricGuidance::new(curve, target, gains, speed, Vec2::zeros())?;
            let mut starts = cross.clone();
            for _ in 0..40 {
                let (r, a) = (rng.range(0.0, 1500.0), rng.range(-3.2, 3.2));
                starts.push(Vec2::new(r * a.cos(), r * a.sin()));
            }
            let (mut converged, mut singular, mut worst) = (0, 0_u64, 0.0_f64);
            for start in &starts {
                let p0 = target.state_at(0.0).to_frame(start);
                let w0 = nearest_w(curve, &p0, 0.0, period, 4096);
                let mut state = ParametricState::new(*start, rng.range(-3.2, 3.2), w0)?;
                for k in 0..steps {
                    let (next, ev) = guidance.step(&vehicle, f64::from(k) * dt, dt, &state);
                    singular += u64::from(ev.terms.singular);
                    state = next;
                }
                let err = guidance
                    .evaluate(f64::from(steps) * dt, &state)
                    .terms
                    .error
                    .norm();
                converged += usize::from(err < 0.05);
                worst = worst.max(err);
            }
            println!(
                "| {name} | {frame_name} | {} | {} | {converged} | {singular} | {worst:.1e} |",
                starts.len(),
                cross.len()
            );
        }
    }
    Ok(())
}
