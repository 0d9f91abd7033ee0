//! What a flight controller does each control tick: one `f32` evaluation with fixed-size
//! obstacle storage and caller-owned latches, no heap:
//! `cargo run -p gvf-core --example firmware_f32`.
use gvf_core::{
    Blend, Circle, Circulation, Gains, Guidance, Obstacle, ObstacleEval, ObstacleState,
    TargetMotion, Vec2, VehicleState,
};

fn main() -> Result<(), gvf_core::GvfError> {
    let obstacles = [
        Obstacle::new(Vec2::new(30.0f32, 20.0), 8.0, 3.0)?.with_circulation(Circulation::Auto),
        Obstacle::new(Vec2::new(40.0f32, 50.0), 6.0, 2.0)?,
    ];
    let target = TargetMotion::new(Vec2::zeros(), Vec2::new(0.3f32, 0.0), 0.0, 0.0)?;
    let law = Guidance::new(
        Circle::new(6.0f32)?,
        target,
        obstacles,
        Gains::new(0.1, 1.0, 0.1, 1.0)?,
        Blend::new(100.0, 1.0)?,
        1.0,
        Vec2::zeros(),
    )?
    .with_max_turn_rate(0.8)?;
    let mut latches = [ObstacleState::Free; 2];
    let mut out = [ObstacleEval::default(); 2];
    // A state inside O1's reactive area.
    let state = VehicleState::new(Vec2::new(36.0f32, 20.0), 3.0)?;
    law.update_latches(10.0, &state, &mut latches);
    let ev = law.evaluate(10.0, &state, &latches, &mut out);
    println!(
        "commanded rate {:.4} rad/s (r_pd {:.4}, r_od {:.4}), W_p {:.4}, saturated {}",
        ev.rate, ev.r_pd, ev.r_od, ev.w_p, ev.flags.saturated
    );
    println!(
        "O1: phi_o {:.2} m^2, region {:?}, latched {:?}",
        out[0].phi_o, out[0].region, latches[0]
    );
    Ok(())
}
