//! The math, piece by piece: level sets, the target frame, the laws' rates, the bump weights,
//! the `f32` sine and cosine, the `f64` sine, cosine and exponential.

mod blend;
mod float64;
mod frame;
mod level_sets;
mod rates;
mod trig;
