//! # gvf-ffi
//!
//! A C ABI over `gvf-core` for autopilots written in C and C++ (Paparazzi, PX4, ArduPilot):
//! plain C structs for the configuration, the obstacles, the state and the evaluation;
//! validation that returns a status code and the offending parameter's name; per-obstacle state
//! in an array the caller owns; `float` (`gvf_f32_*`) and `double` (`gvf_f64_*`) entry points;
//! no heap, `#![no_std]`, nothing that unwinds. The header is `include/gvf.h` (generated from
//! these docs by cbindgen and checked in CI to be fresh); the calling conventions and the
//! Paparazzi mapping are in `docs/c-abi.md`; a 50 Hz control loop in C is `examples/c/`.
//!
//! ```text
//! GvfLawF64 law;                                   // caller-owned storage, no heap
//! GvfObstacleState states[2] = {0};                // caller-owned per-obstacle state
//! gvf_f64_init(&law, &config, obstacles, 2, &err); // validate once
//! gvf_f64_verify(&law, &err);                      // every word: after a copy, at boot
//! every tick:
//!   gvf_f64_update_states(&law, t, &state, states, 2, NULL, &err);
//!   gvf_f64_evaluate(&law, t, &state, states, 2, NULL, 0, &out, &err);   // out.rate, rad/s
//! ```
//!
//! Build for firmware without `std`: `cargo build -p gvf-ffi --release --no-default-features
//! --features libm,paths,hybrid --target thumbv7em-none-eabihf` gives `libgvf_ffi.a`; name only
//! the path kinds flown, and `hybrid` only if an obstacle flies it (`--features
//! libm,circle,line`), and the rest is not linked.
#![no_std]
#![warn(missing_docs)]
// The hot entry point inlines its checks and the whole law, so that a call costs little more
// than the law (counted by `benches/instructions.sh`).
#![allow(clippy::inline_always)]

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("gvf-ffi needs the `std` or the `libm` feature (as gvf-core does)");
#[cfg(not(any(
    feature = "line",
    feature = "circle",
    feature = "ellipse",
    feature = "sinusoid"
)))]
compile_error!(
    "gvf-ffi needs a path kind: a feature `line`, `circle`, `ellipse` or `sinusoid` (all: `paths`)"
);

pub mod api;
pub mod convention;
pub mod coordination;
pub mod law;
#[cfg(feature = "parametric")]
pub mod parametric;
pub mod status;
pub mod types;

pub use api::*;
pub use convention::*;
pub use coordination::*;
pub use law::{GVF_LAW_F32_WORDS, GVF_LAW_F64_WORDS, GvfLawF32, GvfLawF64};
#[cfg(feature = "parametric")]
pub use parametric::types::*;
#[cfg(feature = "parametric")]
pub use parametric::{
    GVF_PARAMETRIC_LAW_F32_WORDS, GVF_PARAMETRIC_LAW_F64_WORDS, GvfParametricLawF32,
    GvfParametricLawF64, gvf_f32_parametric_config_default, gvf_f32_parametric_evaluate,
    gvf_f32_parametric_init, gvf_f32_parametric_nearest_w, gvf_f32_parametric_period,
    gvf_f64_parametric_config_default, gvf_f64_parametric_evaluate, gvf_f64_parametric_init,
    gvf_f64_parametric_nearest_w, gvf_f64_parametric_period,
};
pub use status::{GVF_PARAMETER_LEN, GvfError, GvfStatus, gvf_status_message};
pub use types::*;

/// Without `std` nothing provides a panic handler. The law returns errors and does not panic;
/// should it ever, a flight controller must stop here rather than run on corrupted state.
#[cfg(all(not(feature = "std"), not(test)))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {
        core::hint::spin_loop();
    }
}
