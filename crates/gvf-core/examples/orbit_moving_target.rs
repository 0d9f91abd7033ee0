//! Orbit a moving target (the paper's case 2 without obstacles) and print how `|φ|` and the
//! heading error decay: `cargo run -p gvf-core --example orbit_moving_target`.
use gvf_core::{
    Blend, Circle, Gains, Guidance, Obstacle, TargetMotion, Unicycle, Vec2, VehicleState,
};

fn main() -> Result<(), gvf_core::GvfError> {
    let target = TargetMotion::new(Vec2::zeros(), Vec2::new(0.3, 0.0), 0.0, 0.0)?;
    let no_obstacles: [Obstacle<f64>; 0] = [];
    let law = Guidance::new(
        Circle::new(6.0)?,
        target,
        no_obstacles,
        Gains::new(0.1, 1.0, 0.1, 1.0)?,
        Blend::new(100.0, 1.0)?,
        1.0,
        Vec2::zeros(),
    )?;
    let vehicle = Unicycle::new(1.0, Vec2::zeros())?;
    let mut state = VehicleState::new(Vec2::new(-20.0, 15.0), 0.0)?;
    let dt = 0.02;
    for k in 0..=5000 {
        let t = f64::from(k) * dt;
        let (next, ev) = vehicle.step(&law, t, dt, &state, &mut [], &mut []);
        if k % 500 == 0 {
            println!(
                "t = {t:5.1} s   |phi| = {:9.3e}   heading error = {:9.3e} rad",
                ev.phi.abs(),
                ev.heading_error()
            );
        }
        state = next;
    }
    Ok(())
}
