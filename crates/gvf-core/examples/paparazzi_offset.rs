//! The steady offset from the trefoil of Paparazzi's `gvf_parametric` 2-D law and of the exact
//! law, at 8, 12, 16 and 20 m/s, with Paparazzi's default trefoil and gains (docs/parametric.md,
//! "Paparazzi's law"). Prints a Markdown table.
//!
//! `cargo run --release -p gvf-core --features parametric --example paparazzi_offset`

use gvf_core::parametric::paparazzi::Paparazzi;
use gvf_core::parametric::{
    Curve, Paced, ParametricGains, ParametricGuidance, ParametricLaw, ParametricState, Trefoil,
    nearest_w,
};
use gvf_core::{GvfError, TargetMotion, Unicycle, Vec2};

/// Flies `guidance` from a point of the path for `seconds` and returns the largest distance from
/// the path over the last third (m), with the number of singular steps: the distance is the
/// one to the nearest sampled point of the curve, refined to 1 mm.
fn offset<C: Curve<f64>>(
    guidance: &ParametricGuidance<f64, C>,
    path: &Paced<Trefoil<f64>, f64>,
    speed: f64,
    w0: f64,
    seconds: f64,
) -> Result<(f64, usize), GvfError> {
    let vehicle = Unicycle::new(speed, Vec2::zeros())?;
    let dt = 0.02;
    let start = path.eval(w0);
    let heading = start.tangent.y.atan2(start.tangent.x);
    let mut state = ParametricState::new(start.point, heading, w0)?;
    let period = path.period().unwrap_or(1.0);
    let (mut worst, mut singular) = (0.0_f64, 0);
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let steps = (seconds / dt) as usize;
    for k in 0..steps {
        #[allow(clippy::cast_precision_loss)]
        let t = k as f64 * dt;
        let (next, ev) = guidance.step(&vehicle, t, dt, &state);
        singular += usize::from(ev.terms.singular);
        state = next;
        if t > seconds * 2.0 / 3.0 && k % 25 == 0 {
            let p = state.vehicle.position;
            let w = nearest_w(path, &p, 0.0, period, 20_000);
            let h = period / 20_000.0;
            let w = nearest_w(path, &p, w - h, w + h, 200);
            worst = worst.max((path.eval(w).point - p).norm());
        }
    }
    Ok((worst, singular))
}

fn main() -> Result<(), GvfError> {
    // Paparazzi's defaults: trefoil (ω₁, ω₂, ratio, r) = (0.02, 0.03, 160, 80), k_x = k_y =
    // 0.001, L = 0.1, β = 0.01, k_ψ = 1, s = 1.
    let trefoil = Trefoil::new(160.0, 80.0, 0.02, 0.03)?;
    let pp = Paparazzi::new(0.1, 0.01, 1.0)?;
    let gains = ParametricGains::new(0.001, 0.001, 1.0, 0.01)?;
    let paced = Paced::new(trefoil, pp.beta * pp.s)?;
    println!(
        "| speed (m/s) | Paparazzi's law: offset (m) | exact law: offset (m) | singular steps |"
    );
    println!("|---:|---:|---:|---:|");
    for speed in [8.0, 12.0, 16.0, 20.0] {
        let exact =
            ParametricGuidance::new(paced, TargetMotion::fixed(), gains, speed, Vec2::zeros())?;
        let theirs =
            ParametricGuidance::new(trefoil, TargetMotion::fixed(), gains, speed, Vec2::zeros())?
                .with_law(ParametricLaw::Paparazzi(pp))?;
        // About two laps of the 2.9 km trefoil.
        let seconds = 6000.0 / speed;
        let (a, sa) = offset(&theirs, &paced, speed, 0.0, seconds)?;
        let (b, sb) = offset(&exact, &paced, speed, 0.0, seconds)?;
        println!("| {speed:.0} | {a:.2} | {b:.3} | {} |", sa + sb);
    }
    Ok(())
}
