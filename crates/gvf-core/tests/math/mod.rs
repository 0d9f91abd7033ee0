//! The math, piece by piece: level sets, the target frame, the laws' rates, the bump weights,
//! the `f32` sine and cosine.

mod blend;
mod frame;
mod level_sets;
mod rates;
mod trig;
