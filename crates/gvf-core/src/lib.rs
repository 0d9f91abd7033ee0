//! # gvf-core
//!
//! Guiding-vector-field (GVF) guidance for a unicycle with wind: follow a path `φ = 0` given in
//! the frame of a moving (and possibly turning) target while reactively avoiding static and
//! moving circular obstacles, the path law and the avoidance laws blended by smooth bump
//! functions. It implements "Guiding vector field for moving path following with collision
//! avoidance" as corrected and generalised by `docs/guidance-math.md` in the repository; equation numbers
//! `(n)` in these docs are the paper's.
//!
//! `#![no_std]`, no heap, generic over the scalar ([`Real`]: `f32` or `f64`). Enable `std`
//! (default) or `libm` for the float functions.
//!
//! ```
//! use gvf_core::{Blend, Circle, Gains, Guidance, Obstacle, TargetMotion, Unicycle, Vec2,
//!                VehicleState, ObstacleState, ObstacleEval};
//! // The paper's case 2: a circle of 6 m around a target moving at 0.3 m/s.
//! let target = TargetMotion::new(Vec2::zeros(), Vec2::new(0.3, 0.0), 0.0, 0.0)?;
//! let obstacles = [Obstacle::new(Vec2::new(30.0, 20.0), 8.0, 3.0)?,
//!                  Obstacle::new(Vec2::new(40.0, 50.0), 6.0, 2.0)?];
//! let guidance = Guidance::new(Circle::new(6.0)?, target, obstacles,
//!                              Gains::new(0.1, 1.0, 0.1, 1.0)?, Blend::new(100.0, 1.0)?,
//!                              1.0, Vec2::zeros())?;
//! let vehicle = Unicycle::new(1.0, Vec2::zeros())?;
//! let mut state = VehicleState::new(Vec2::new(20.0, 60.0), -1.5)?;
//! let (mut latches, mut out) = ([ObstacleState::Free; 2], [ObstacleEval::default(); 2]);
//! let dt = 0.02;
//! for k in 0..22_500 {
//!     (state, _) = vehicle.step(&guidance, k as f64 * dt, dt, &state, &mut latches, &mut out);
//! }
//! let last = guidance.evaluate(450.0, &state, &latches, &mut out);
//! approx::assert_abs_diff_eq!(last.phi, 0.0, epsilon = 1e-6);
//! # Ok::<(), gvf_core::GvfError>(())
//! ```
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("gvf-core needs the `std` or the `libm` feature for its float functions");

#[cfg(feature = "std")]
extern crate std;

pub mod baseline;
pub mod blend;
pub mod coordination;
mod error;
pub mod evaluation;
mod float64;
#[cfg(feature = "foxglove")]
mod foxglove;
pub mod frame;
pub mod gains;
pub mod guidance;
pub mod hybrid;
pub mod lag;
pub mod law;
pub mod level_set;
pub mod math;
pub mod obstacle;
#[cfg(feature = "parametric")]
pub mod parametric;
pub mod path;
mod trig;
pub mod vehicle;

pub use blend::Blend;
pub use coordination::{Coordination, Resized};
pub use error::GvfError;
pub use evaluation::{Evaluation, Flags, ObstacleEval};
pub use frame::{FrameState, TargetMotion};
pub use gains::Gains;
pub use guidance::Guidance;
pub use hybrid::{Hybrid, Mode};
pub use lag::Lag;
pub use level_set::{LevelSet, LevelSetEval, Placed};
pub use math::{Mat2, Real, Vec2, Vec3};
pub use obstacle::{Circulation, Obstacle, ObstacleState, Region};
#[cfg(any(
    feature = "line",
    feature = "circle",
    feature = "ellipse",
    feature = "sinusoid"
))]
pub use path::Shape;
pub use path::{Circle, Ellipse, Line, Sinusoid};
pub use vehicle::{Unicycle, VehicleState};

/// The README's Rust example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
struct ReadmeDoctests;
