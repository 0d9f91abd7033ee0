//! Scenarios, the simulation runner, metrics and logs.

pub mod contour;
pub mod foxglove;
