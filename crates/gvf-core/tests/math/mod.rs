//! The math, piece by piece: level sets, the target frame, the laws' rates, the bump weights.

mod blend;
mod frame;
mod level_sets;
mod rates;
