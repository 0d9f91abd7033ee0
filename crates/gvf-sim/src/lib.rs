//! # gvf-sim
//!
//! The std side of gvf shared by the command line and the Python module: scenario files
//! (TOML / JSON), validation with errors that name the key, the simulation runner, metrics and
//! the paper's objectives, and Foxglove MCAP logs.

pub mod autopilot;
pub mod contour;
pub mod disturbance;
pub mod draw;
pub mod error;
mod exact;
pub mod figure;
pub mod lag;
pub mod law;
#[cfg(feature = "live")]
pub mod live;
pub mod log;
pub mod metrics;
pub mod path;
pub mod plant;
pub mod record;
pub mod run;
pub mod sample;
pub mod scenario;
pub mod sweep;
pub mod team;

pub use error::ScenarioError;
pub use path::SimPath;
pub use run::{Report, RunOptions, RunResult, run, run_with};
pub use sample::{MemberSample, ObstacleSample, PlantSample, Sample, TeamSample};
pub use scenario::{Scenario, ScenarioFile, Vehicle};
pub use sweep::Sweep;
