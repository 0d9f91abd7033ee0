//! The paper's case 2 as C structs, a seeded generator, and the entry points of both precisions
//! behind one trait (`abi`).

pub mod abi;

use gvf_core::math::lit;
use gvf_ffi::{GvfConfig, GvfError, GvfObstacle, GvfPathKind};

pub use abi::{Abi, no_error, part};

pub use gvf_testkit::Rng;

/// Case 2: a circle of 6 m around a target moving east at 0.3 m/s, u = 1 m/s.
pub fn case2_config<T: Abi>() -> GvfConfig<T> {
    let mut c = T::config_default();
    c.path.kind = GvfPathKind::GvfPathCircle as u32;
    c.path.radius = lit(6.0);
    c.target.velocity = [lit(0.3), T::zero()];
    c.speed = T::one();
    c
}

/// Case 2's obstacles `[30, 20, 8, 3]` and `[40, 50, 6, 2]`, with the given circulations.
pub fn case2_obstacles<T: Abi>(circulation: [u32; 2]) -> [GvfObstacle<T>; 2] {
    let o = |center: [f64; 2], r1: f64, r2: f64, circulation: u32| GvfObstacle {
        center: center.map(lit),
        velocity: [T::zero(); 2],
        reactive_radius: lit(r1),
        repulsive_radius: lit(r2),
        k_o1: T::zero(),
        k_o2: T::zero(),
        circulation,
        own_gains: 0,
    };
    [
        o([30.0, 20.0], 8.0, 3.0, circulation[0]),
        o([40.0, 50.0], 6.0, 2.0, circulation[1]),
    ]
}

/// The parameter name of a report.
pub fn parameter(e: &GvfError) -> String {
    let bytes: Vec<u8> = e
        .parameter
        .iter()
        .take_while(|&&c| c != 0)
        .map(|&c| c as u8)
        .collect();
    String::from_utf8(bytes).unwrap()
}
