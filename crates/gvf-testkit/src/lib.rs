//! # gvf-testkit
//!
//! What gvf's tests and benchmarks share (a dev-dependency only):
//!
//! - [`Rng`]: one seeded generator, a fixed sequence whatever the platform;
//! - [`proptest_config`]: one proptest configuration. Each property test keeps its own case
//!   count; the environment variable `PROPTEST_CASES` (proptest's own) sets every count at
//!   once, for a longer search (`PROPTEST_CASES=1000000 cargo test --release ...`);
//! - `paper` (feature `paper`): the paper's two cases as core objects, the numbers of the
//!   shipped scenarios `scenarios/paper-case{1,2}-*.toml`.

use proptest::test_runner::Config;

#[cfg(any(feature = "paper", test))]
pub mod paper;

/// xorshift64*: a fixed, dependency-free sequence from a nonzero seed.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in `[0, 1)`.
    #[allow(clippy::should_implement_trait)] // not an iterator: it never ends
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `[lo, hi)`.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// The configuration of a property test of `cases` cases (`PROPTEST_CASES` instead when set):
/// no regression files written into the source tree (a regression found is kept as a named
/// test instead), and rejections allowed up to the case count (at least 1024).
pub fn proptest_config(cases: u32) -> Config {
    let default = Config::default();
    let cases = if std::env::var_os("PROPTEST_CASES").is_some() {
        default.cases
    } else {
        cases
    };
    Config {
        cases,
        max_global_rejects: cases.max(1024),
        failure_persistence: None,
        ..default
    }
}
