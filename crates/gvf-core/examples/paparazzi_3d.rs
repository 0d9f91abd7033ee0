//! Paparazzi's `gvf_parametric` 3-D law against the exact law on its 3-D ellipse, with its
//! default gains (docs/parametric.md, "Paparazzi's 3-D law"): the largest horizontal and
//! vertical distance from the path over the last third of two laps at 8, 12, 16 and 20 m/s, and
//! the commands of both laws near the point where the horizontal field vanishes. Prints two
//! Markdown tables.
//!
//! `cargo run --release -p gvf-core --features parametric --example paparazzi_3d`

use gvf_core::parametric::paparazzi::Paparazzi;
use gvf_core::parametric::{
    Curve3, Paced, ParametricGains, ParametricGains3, ParametricGuidance3, ParametricLaw,
    ParametricState3, TiltedEllipse, nearest_w3,
};
use gvf_core::{GvfError, TargetMotion, Unicycle, Vec2, Vec3};

/// Flies `guidance` from the path point at `w0` for `seconds`; returns the largest horizontal
/// and vertical distance from the path over the last third (m, to the nearest sampled point of
/// the curve, refined) and the number of singular steps.
fn offset<C: Curve3<f64>>(
    guidance: &ParametricGuidance3<f64, C>,
    path: &Paced<TiltedEllipse<f64>, f64>,
    speed: f64,
    w0: f64,
    seconds: f64,
) -> Result<(f64, f64, usize), GvfError> {
    let vehicle = Unicycle::new(speed, Vec2::zeros())?;
    let dt = 0.02;
    let start = path.eval(w0);
    // Along the direction the law travels (Paparazzi's `w` decreases for s = +1).
    let heading = (-start.tangent.y).atan2(-start.tangent.x);
    let mut state = ParametricState3::new(start.point, heading, w0)?;
    let period = path.period().unwrap_or(1.0);
    let (mut horizontal, mut vertical, mut singular) = (0.0_f64, 0.0_f64, 0);
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let steps = (seconds / dt) as usize;
    for k in 0..steps {
        #[allow(clippy::cast_precision_loss)]
        let t = k as f64 * dt;
        let (next, ev) = guidance.step(&vehicle, t, dt, &state);
        singular += usize::from(ev.terms.horizontal.singular);
        state = next;
        if t > seconds * 2.0 / 3.0 && k % 25 == 0 {
            let p = Vec3::new(state.vehicle.position.x, state.vehicle.position.y, state.z);
            let w = nearest_w3(path, &p, 0.0, period, 20_000);
            let h = period / 20_000.0;
            let w = nearest_w3(path, &p, w - h, w + h, 200);
            let d = path.eval(w).point - p;
            horizontal = horizontal.max(d.xy().norm());
            vertical = vertical.max(d.z.abs());
        }
    }
    Ok((horizontal, vertical, singular))
}

fn main() -> Result<(), GvfError> {
    // Paparazzi's 3-D ellipse (r = 80 m), tilted between 40 and 80 m, with its defaults
    // k_x = k_y = k_z = 0.001, L = 0.1, β = 0.01, k_ψ = 1, k_climb = 1, s = 1.
    let ellipse = TiltedEllipse::new(80.0, 40.0, 80.0, 0.0)?;
    let pp = Paparazzi::new(0.1, 0.01, 1.0)?;
    let k = 0.001;
    let theirs_gains = ParametricGains3::new(ParametricGains::new(k, k, 1.0, 0.1)?, k, 1.0)?;
    // The mapping: gains k / L, direction −1, the curve paced by β s.
    let kl = k / pp.l;
    let ours_gains = ParametricGains3::new(ParametricGains::new(kl, kl, 1.0, 0.1)?, kl, 1.0)?;
    let paced = Paced::new(ellipse, pp.beta * pp.s)?;
    println!(
        "| speed (m/s) | Paparazzi's law: horizontal / vertical offset (m) | exact law: horizontal / vertical offset (m) | singular steps |"
    );
    println!("|---:|---:|---:|---:|");
    for speed in [8.0, 12.0, 16.0, 20.0] {
        let exact = ParametricGuidance3::new(
            paced,
            TargetMotion::fixed(),
            ours_gains,
            speed,
            Vec2::zeros(),
        )?
        .with_direction(-1)?;
        let theirs = ParametricGuidance3::new(
            ellipse,
            TargetMotion::fixed(),
            theirs_gains,
            speed,
            Vec2::zeros(),
        )?
        .with_law(ParametricLaw::Paparazzi(pp))?;
        // About two laps of the 503 m ellipse.
        let seconds = 1000.0 / speed;
        let (ah, av, sa) = offset(&theirs, &paced, speed, 0.0, seconds)?;
        let (bh, bv, sb) = offset(&exact, &paced, speed, 0.0, seconds)?;
        println!(
            "| {speed:.0} | {ah:.1e} / {av:.1e} | {bh:.1e} / {bv:.1e} | {} |",
            sa + sb
        );
    }

    // Near the point where the horizontal field vanishes, φ_xy = −K⁻¹ g′_xy for the exact law's
    // s = −1: ‖g′_xy‖ / (k / L) = 0.8 / 0.01 = 80 m from the curve point, at its altitude.
    println!();
    println!(
        "| distance from the vanishing point (m) | Paparazzi: ẇ (1/s) | Paparazzi: climb (m/s) | Paparazzi: rate (rad/s) | exact: ẇ (1/s) | exact: climb (m/s) | exact: rate (rad/s) | flagged |"
    );
    println!("|---:|---:|---:|---:|---:|---:|---:|---|");
    let speed = 12.0;
    let exact = ParametricGuidance3::new(
        paced,
        TargetMotion::fixed(),
        ours_gains,
        speed,
        Vec2::zeros(),
    )?
    .with_direction(-1)?;
    let theirs = ParametricGuidance3::new(
        ellipse,
        TargetMotion::fixed(),
        theirs_gains,
        speed,
        Vec2::zeros(),
    )?
    .with_law(ParametricLaw::Paparazzi(pp))?;
    let w = 30.0;
    let g = paced.eval(w);
    let vanishing = g.point.xy() - g.tangent.xy() / kl;
    let outward = (vanishing - g.point.xy()).normalize();
    for d in [10.0, 1.0, 0.1, 0.01, 0.0] {
        let p = vanishing + outward * d;
        let state = ParametricState3::new(Vec3::new(p.x, p.y, g.point.z + 10.0), 0.3, w)?;
        let (a, b) = (theirs.evaluate(0.0, &state), exact.evaluate(0.0, &state));
        println!(
            "| {d} | {:.4e} | {:.4e} | {:.4e} | {:.4e} | {:.4e} | {:.4e} | {} |",
            a.w_dot,
            a.climb_rate,
            a.rate,
            b.w_dot,
            b.climb_rate,
            b.rate,
            b.terms.horizontal.singular
        );
    }
    Ok(())
}
