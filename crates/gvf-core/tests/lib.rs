//! Integration tests of `gvf-core`: the math against finite differences, the bump weights, no
//! NaN anywhere, constructor errors, and closed-loop convergence (guidance-math.md).
#![allow(
    clippy::cast_precision_loss,
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    clippy::too_many_arguments,
    clippy::unreadable_literal,
    clippy::float_cmp,
    clippy::excessive_precision,
    unreachable_pub,
    missing_docs
)]

mod common;
mod law;
mod math;
