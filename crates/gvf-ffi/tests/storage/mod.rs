//! Law storage that `init` did not fill whole (a partial copy, a changed word) is refused as
//! `GVF_STATUS_BAD_STORAGE` (or `NOT_INITIALISED` when the tag is gone), or evaluates exactly as
//! the law it came from: never a crash, never another number. Every case runs in this process,
//! so an out-of-bounds read or an invalid enum read would fail the test binary.

use std::fmt::Write;

use gvf_ffi::{GvfObstacleState, GvfState, GvfStatus};
use proptest::prelude::*;

use crate::common::{Abi, Rng, case2_config, case2_obstacles, part};

const CCW: u32 = 0;
const AUTO: u32 = 2;
const HYBRID: u32 = 3;

/// What one law gives at a few states: each evaluation (with the parts) and the states
/// `update_states` leaves, or the first refusal's status. Debug text, so that two outcomes
/// compare bit for bit (no NaN in a valid law's).
fn outcome<T: Abi + From<f32>>(law: &T::Law) -> Result<String, GvfStatus> {
    let mut text = String::new();
    let mut states = [GvfObstacleState::default(); 2];
    for (x, y, t) in [(20.0, 60.0, 0.0), (30.0, 12.5, 1.0), (36.0, 20.0, 2.5)] {
        let s = GvfState {
            position: [T::from(x), T::from(y)],
            heading: T::from(-1.5),
        };
        let status = T::update_states_status(law, T::from(t), &s, &mut states);
        if status != GvfStatus::GvfStatusOk {
            return Err(status);
        }
        let mut parts = [part::<T>(); 2];
        let ev = T::evaluate(law, T::from(t), &s, &states, &mut parts).map_err(|e| e.status)?;
        writeln!(text, "{ev:?} {parts:?} {states:?}").unwrap();
    }
    Ok(text)
}

/// The refusals that say "no law here".
fn refused(status: GvfStatus) -> bool {
    matches!(
        status,
        GvfStatus::GvfStatusBadStorage | GvfStatus::GvfStatusNotInitialised
    )
}

/// `changed` is refused, or gives what `valid` gives.
fn refused_or_same<T: Abi + From<f32>>(changed: &T::Law, valid: &str, what: &str) {
    match outcome::<T>(changed) {
        Ok(text) => assert_eq!(text, valid, "{what}: evaluates, but not as the law"),
        Err(status) => assert!(refused(status), "{what}: {status:?}"),
    }
}

/// Case 2 with an `auto` and a `hybrid` obstacle (latches the update changes), a turn limit.
fn law<T: Abi + From<f32>>() -> T::Law {
    let mut c = case2_config::<T>();
    c.max_turn_rate = T::from(0.5);
    let circulation = if cfg!(feature = "hybrid") {
        [AUTO, HYBRID]
    } else {
        [AUTO, CCW]
    };
    T::init(&c, &case2_obstacles::<T>(circulation)).unwrap()
}

fn partial_copies<T: Abi + From<f32>>() {
    let mut valid = law::<T>();
    let expected = outcome::<T>(&valid).unwrap();
    let n = T::words(&mut valid).len();
    for kept in [1, 2, 3, 8, 16, 32, 64, n - 1] {
        let mut copy = T::zeroed();
        let k = kept.min(n);
        T::words(&mut copy)[..k].copy_from_slice(&T::words(&mut valid)[..k]);
        refused_or_same::<T>(&copy, &expected, &format!("first {} bytes", 8 * k));
    }
    // The first 8 bytes (tag and gap) alone: refused, not a law of zeros.
    let mut copy = T::zeroed();
    T::words(&mut copy)[0] = T::words(&mut valid)[0];
    assert_eq!(outcome::<T>(&copy), Err(GvfStatus::GvfStatusBadStorage));
}

#[test]
fn partial_copies_are_refused_f64() {
    partial_copies::<f64>();
}

#[test]
fn partial_copies_are_refused_f32() {
    partial_copies::<f32>();
}

/// Every word of a valid law set to each of several values (and its bits flipped one at a
/// time in a few words): each is refused or evaluates as the law.
fn every_word<T: Abi + From<f32>>() {
    let mut valid = law::<T>();
    let expected = outcome::<T>(&valid).unwrap();
    let mut rng = Rng(22);
    let n = T::words(&mut valid).len();
    for i in 0..n {
        let w = T::words(&mut valid)[i];
        let random =
            (rng.next() * 2f64.powi(53)) as u64 ^ ((rng.next() * 2f64.powi(53)) as u64) << 11;
        for value in [
            0,
            1,
            8,
            0xFFFF_FFFF,
            u64::MAX,
            !w,
            w ^ 1,
            w ^ (1 << 63),
            random,
        ] {
            let mut changed = valid;
            T::words(&mut changed)[i] = value;
            refused_or_same::<T>(&changed, &expected, &format!("word {i} = {value:#x}"));
        }
    }
}

#[test]
fn every_changed_word_is_refused_or_harmless_f64() {
    every_word::<f64>();
}

#[test]
fn every_changed_word_is_refused_or_harmless_f32() {
    every_word::<f32>();
}

/// The words the checksum skips, `2..skip` (the unused obstacle slots), from the header: the
/// `u16` after the `u32` tag.
fn gap(word0: u64) -> (usize, usize) {
    let b = word0.to_ne_bytes();
    (2, usize::from(u16::from_ne_bytes([b[4], b[5]])))
}

/// A changed word of the checksum, the law or a used obstacle is refused as `BAD_STORAGE`,
/// whichever bit changes; and `opaque[84] = 8`, a word inside the law, is refused or harmless.
#[test]
fn a_changed_word_of_the_law_is_bad_storage() {
    for n_obstacles in [0, 1, 2] {
        let o = case2_obstacles::<f64>([AUTO, CCW]);
        let mut valid = f64::init(&case2_config::<f64>(), &o[..n_obstacles]).unwrap();
        let (lo, hi) = gap(f64::words(&mut valid)[0]);
        assert!(lo <= hi && hi < 100, "{lo} {hi}");
        assert!(
            hi - lo + 1 >= 10 * (8 - n_obstacles),
            "the gap is the unused slots"
        );
        let last = f64::words(&mut valid)
            .iter()
            .rposition(|&w| w != 0)
            .unwrap();
        for i in (1..2).chain(hi..=last) {
            for bit in [0, 3, 31, 52, 63] {
                let mut changed = valid;
                f64::words(&mut changed)[i] ^= 1 << bit;
                assert_eq!(
                    outcome::<f64>(&changed),
                    Err(GvfStatus::GvfStatusBadStorage),
                    "{n_obstacles} obstacles, word {i}, bit {bit}"
                );
            }
        }
        let mut changed = valid;
        f64::words(&mut changed)[84] = 8;
        refused_or_same::<f64>(&changed, &outcome::<f64>(&valid).unwrap(), "opaque[84] = 8");
    }
}

/// A byte copy of a law is that law (nothing in it points anywhere).
#[test]
fn a_byte_copy_is_the_law() {
    let valid = law::<f32>();
    let copy = valid;
    assert_eq!(outcome::<f32>(&copy), outcome::<f32>(&valid));
}

proptest! {
    #![proptest_config(gvf_testkit::proptest_config(256))]

    /// Fuzzed storage: a valid law of 0 to 2 obstacles with up to four words set to random
    /// values, or random words throughout: refused or evaluates as the law.
    #[test]
    fn fuzzed_storage_never_crashes(
        n_obstacles in 0usize..=2,
        changes in proptest::collection::vec((0usize..128, any::<u64>()), 0..4),
        all_random in any::<bool>(),
        seed in any::<u64>(),
    ) {
        let c = case2_config::<f64>();
        let o = case2_obstacles::<f64>([AUTO, CCW]);
        let valid = f64::init(&c, &o[..n_obstacles]).unwrap();
        let expected = outcome::<f64>(&valid).unwrap();
        let mut changed = valid;
        let words = f64::words(&mut changed);
        if all_random {
            let mut rng = Rng(seed | 1);
            for w in &mut words[1..] {
                *w = (rng.next() * 2f64.powi(53)) as u64;
            }
        }
        for (i, value) in changes {
            let n = words.len();
            words[i % n] = value;
        }
        refused_or_same::<f64>(&changed, &expected, "fuzzed");
    }
}
