//! # gvf-plain-c
//!
//! The paper's case-2 composite law (a circle of 6 m around a target moving east at 0.3 m/s,
//! two static obstacles) written plainly in C (`c/plain_case2.c`, built by `build.rs` with the
//! system C compiler at `-O2`), the states the comparison runs on, and gvf's C ABI for the same
//! law, so that `benches/versus_c.rs` times the two on the same states in one process and the
//! tests check that they command the same rate. Not a product crate: a committed, rerunnable
//! comparison (`cargo bench -p gvf-plain-c`, docs/performance.md).

use std::f64::consts::PI;
use std::mem::MaybeUninit;

use gvf_ffi::{
    GvfCirculation, GvfEvaluation, GvfLawF64, GvfObstacle, GvfObstacleState, GvfPathKind, GvfState,
    GvfStatus,
};
use gvf_testkit::Rng;

mod ffi {
    unsafe extern "C" {
        pub(crate) fn plain_case2_rate(t: f64, x: f64, y: f64, psi: f64) -> f64;
    }
}

/// The obstacles of case 2: centre (m), reactive radius `R1`, repulsive radius `R2` (m).
pub const OBSTACLES: [(f64, f64, f64, f64); 2] = [(30.0, 20.0, 8.0, 3.0), (40.0, 50.0, 6.0, 2.0)];

/// The plain C law's commanded turn rate (rad/s) at time `t` (s), position `(x, y)` (m) and
/// heading `psi` (rad).
pub fn plain_rate(t: f64, x: f64, y: f64, psi: f64) -> f64 {
    // SAFETY: a pure C function of four doubles, no pointers, no global state written.
    unsafe { ffi::plain_case2_rate(t, x, y, psi) }
}

/// `n` states `[t, x, y, psi]` from `seed`, in turn a third within 3 m of the moving circle
/// (target at `(0.3 t, 0)`, radius 6 m), a third in an obstacle's reactive annulus (both
/// obstacles alike), a third anywhere in `[−10, 150] × [−10, 70]` m; `t` in `[0, 450)` s and
/// `psi` in `[−π, π)` uniformly.
pub fn states(n: usize, seed: u64) -> Vec<[f64; 4]> {
    let mut rng = Rng(seed);
    (0..n)
        .map(|i| {
            let t = rng.range(0.0, 450.0);
            let psi = rng.range(-PI, PI);
            let (x, y) = match i % 3 {
                0 => {
                    let r = rng.range(3.0, 9.0);
                    let a = rng.range(-PI, PI);
                    (0.3 * t + r * a.cos(), r * a.sin())
                }
                1 => {
                    let (cx, cy, r1, r2) = OBSTACLES[(i / 3) % 2];
                    let r = rng.range(r2 + 0.05, r1 - 0.05);
                    let a = rng.range(-PI, PI);
                    (cx + r * a.cos(), cy + r * a.sin())
                }
                _ => (rng.range(-10.0, 150.0), rng.range(-10.0, 70.0)),
            };
            [t, x, y, psi]
        })
        .collect()
}

/// gvf's `double` law of case 2 through the C ABI (`gvf_f64_init`), counter-clockwise obstacles
/// as in `scenarios/paper-case2-moving-circle.toml`.
pub fn gvf_law() -> GvfLawF64 {
    let mut c = gvf_ffi::gvf_f64_config_default();
    c.path.kind = GvfPathKind::GvfPathCircle as u32;
    c.path.radius = 6.0;
    c.target.velocity = [0.3, 0.0];
    c.speed = 1.0;
    let obstacles = OBSTACLES.map(|(x, y, r1, r2)| GvfObstacle::<f64> {
        center: [x, y],
        velocity: [0.0; 2],
        reactive_radius: r1,
        repulsive_radius: r2,
        k_o1: 0.0,
        k_o2: 0.0,
        circulation: GvfCirculation::GvfCirculationCcw as u32,
        own_gains: 0,
    });
    let mut law = MaybeUninit::<GvfLawF64>::zeroed();
    // SAFETY: pointers from live values; `obstacles` has the stated length; a null error
    // report is allowed.
    let status = unsafe {
        gvf_ffi::gvf_f64_init(
            law.as_mut_ptr(),
            &raw const c,
            obstacles.as_ptr(),
            obstacles.len(),
            std::ptr::null_mut(),
        )
    };
    assert_eq!(status, GvfStatus::GvfStatusOk, "case 2 is a valid law");
    // SAFETY: written by a successful `gvf_f64_init` (and zeroed storage before it).
    unsafe { law.assume_init() }
}

/// `gvf_f64_evaluate`'s signature, called through a pointer as C calls it (nothing inlined).
pub type Evaluate = unsafe extern "C" fn(
    *const GvfLawF64,
    f64,
    *const GvfState<f64>,
    *const GvfObstacleState,
    usize,
    *mut gvf_ffi::GvfObstacleEval<f64>,
    usize,
    *mut GvfEvaluation<f64>,
    *mut gvf_ffi::GvfError,
) -> GvfStatus;

/// The rate (rad/s) of `gvf_f64_evaluate` through `evaluate` at state `s = [t, x, y, psi]`, the
/// obstacles free and no per-obstacle parts asked for (as a control loop calls it); NaN on an
/// error status.
#[inline]
pub fn gvf_rate(evaluate: Evaluate, law: &GvfLawF64, s: &[f64; 4]) -> f64 {
    let [t, x, y, psi] = *s;
    let state = GvfState::<f64> {
        position: [x, y],
        heading: psi,
    };
    let latches = [GvfObstacleState::default(); 2];
    let mut out = MaybeUninit::<GvfEvaluation<f64>>::uninit();
    // SAFETY: pointers from live values and arrays of the stated lengths; `out` is read only
    // after a successful call, which writes it.
    unsafe {
        let status = evaluate(
            law,
            t,
            &raw const state,
            latches.as_ptr(),
            latches.len(),
            std::ptr::null_mut(),
            0,
            out.as_mut_ptr(),
            std::ptr::null_mut(),
        );
        if status == GvfStatus::GvfStatusOk {
            out.assume_init_ref().rate
        } else {
            f64::NAN
        }
    }
}
