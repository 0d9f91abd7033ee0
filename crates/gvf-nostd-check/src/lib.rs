//! A `#![no_std]` static library that links the whole `gvf-core` law (path law, two obstacles
//! with blending, the target frame) with `f32`, as flight-controller firmware would.
//!
//! It has its own `#[panic_handler]`: if `gvf-core` (or anything it depends on) pulled in
//! `std`, linking `std`'s `panic_impl` as well fails the build with a duplicate lang item, on the
//! host as on `thumbv7em-none-eabihf`.
#![no_std]

use core::panic::PanicInfo;

use gvf_core::{
    Blend, Circle, Circulation, Gains, Guidance, Obstacle, ObstacleEval, ObstacleState,
    TargetMotion, Vec2, VehicleState,
};

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    loop {
        core::hint::spin_loop();
    }
}

/// The commanded turn rate (rad/s) of the paper's case-2 law at time `t` (s) for a vehicle at
/// `(x, y)` (m) with heading `psi` (rad); `NaN` if an input is not finite.
///
/// A circle of 6 m around a target moving at 0.3 m/s, obstacles `[30, 20, 8, 3]` (fixed
/// counter-clockwise) and `[40, 50, 6, 2]` (`auto` circulation), u = 1 m/s, no wind.
#[unsafe(no_mangle)]
pub extern "C" fn gvf_rate(t: f32, x: f32, y: f32, psi: f32) -> f32 {
    rate(t, x, y, psi).unwrap_or(f32::NAN)
}

fn rate(t: f32, x: f32, y: f32, psi: f32) -> Result<f32, gvf_core::GvfError> {
    let target = TargetMotion::new(Vec2::zeros(), Vec2::new(0.3, 0.0), 0.0, 0.0)?;
    let obstacles: [Obstacle<f32>; 2] = [
        Obstacle::new(Vec2::new(30.0, 20.0), 8.0, 3.0)?,
        Obstacle::new(Vec2::new(40.0, 50.0), 6.0, 2.0)?.with_circulation(Circulation::Auto),
    ];
    let guidance = Guidance::new(
        Circle::new(6.0)?,
        target,
        obstacles,
        Gains::new(0.1, 1.0, 0.1, 1.0)?,
        Blend::new(100.0, 1.0)?,
        1.0,
        Vec2::zeros(),
    )?
    .with_max_turn_rate(1.0)?;
    let state = VehicleState::new(Vec2::new(x, y), psi)?;
    let mut latches = [ObstacleState::Free; 2];
    guidance.update_latches(t, &state, &mut latches);
    let mut out = [ObstacleEval::default(); 2];
    Ok(guidance.evaluate(t, &state, &latches, &mut out).rate)
}

/// The command of the parametric law: turn rate (rad/s) and `ẇ` (units of `w` per s).
#[cfg(feature = "parametric")]
#[repr(C)]
pub struct ParametricCommand {
    /// Turn rate, rad/s (`NaN` if an input is not finite).
    pub rate: f32,
    /// `ẇ`, units of `w` per s.
    pub w_dot: f32,
}

/// The parametric law on a trefoil (`R = 160`, `r = 80` m, `ω₁ = 0.005`, `ω₂ = 0.0075`) in a
/// target frame moving at `(3, 1)` m/s, `k_x = k_y = 0.008`, `k_p2 = 1`, `δ = 0.1`, u = 12 m/s,
/// at time `t` (s) for a vehicle at `(x, y)` (m), heading `psi` (rad), virtual coordinate `w`.
#[cfg(feature = "parametric")]
#[unsafe(no_mangle)]
pub extern "C" fn gvf_parametric_rate(t: f32, x: f32, y: f32, psi: f32, w: f32) -> ParametricCommand {
    parametric(t, x, y, psi, w).unwrap_or(ParametricCommand {
        rate: f32::NAN,
        w_dot: f32::NAN,
    })
}

#[cfg(feature = "parametric")]
fn parametric(
    t: f32,
    x: f32,
    y: f32,
    psi: f32,
    w: f32,
) -> Result<ParametricCommand, gvf_core::GvfError> {
    use gvf_core::parametric::{ParametricGains, ParametricGuidance, ParametricState, Trefoil};
    let target = TargetMotion::new(Vec2::zeros(), Vec2::new(3.0, 1.0), 0.0, 0.0)?;
    let guidance = ParametricGuidance::new(
        Trefoil::new(160.0, 80.0, 0.005, 0.0075)?,
        target,
        ParametricGains::new(0.008, 0.008, 1.0, 0.1)?,
        12.0,
        Vec2::zeros(),
    )?
    .with_max_turn_rate(1.0)?;
    let ev = guidance.evaluate(t, &ParametricState::new(Vec2::new(x, y), psi, w)?);
    Ok(ParametricCommand {
        rate: ev.rate,
        w_dot: ev.w_dot,
    })
}
