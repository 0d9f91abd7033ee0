//! Foxglove MCAP writing.
