//! Integration tests of `gvf-ffi`: the C ABI returns the core's results bit for bit, refuses bad
//! parameters with the documented status and parameter name (never undefined behaviour), maps
//! Paparazzi's parameters onto Paparazzi's own field, and the committed header is fresh.
#![allow(
    clippy::borrow_as_ptr,
    clippy::cast_precision_loss,
    clippy::cast_possible_truncation,
    clippy::type_complexity,
    clippy::float_cmp,
    clippy::unreadable_literal,
    unreachable_pub,
    missing_docs
)]

mod agreement;
mod common;
mod coordination;
mod errors;
mod header;
mod magnitudes;
mod paparazzi;
mod parametric;
mod storage;
