//! Law storage that `init` did not fill whole: every call checks the seal (the words that say
//! what the others are), so a partial copy, a zeroed tail or any changed bit of a checked word
//! is `GVF_STATUS_BAD_STORAGE` (`NOT_INITIALISED` when the tag is gone); a changed number
//! (any other word) is `BAD_STORAGE` from `gvf_*_verify`, and under the seal alone never a
//! crash nor a non-finite number with `GVF_STATUS_OK`. Every case runs in this process, so an
//! out-of-bounds read, an invalid enum read or a panic would fail the test binary.

use std::collections::BTreeSet;
use std::fmt::Write;

use gvf_ffi::{GvfObstacle, GvfObstacleState, GvfPathKind, GvfState, GvfStatus};
use proptest::prelude::*;

use crate::common::{Abi, Rng, case2_config, case2_obstacles, part};

const CCW: u32 = 0;
const CW: u32 = 1;
const AUTO: u32 = 2;
const HYBRID: u32 = 3;

/// The circulations this build has.
fn circulations() -> Vec<u32> {
    let mut c = vec![CCW, CW, AUTO];
    if cfg!(feature = "hybrid") {
        c.push(HYBRID);
    }
    c
}

/// The states every law is evaluated at: far, inside an obstacle's reactive area, near both.
const STATES: [(f32, f32, f32); 4] = [
    (20.0, 60.0, 0.0),
    (30.0, 12.5, 1.0),
    (36.0, 20.0, 2.5),
    (41.0, 45.0, 3.0),
];

/// What one law gives at `STATES`: each evaluation (with the parts) and the states
/// `update_states` leaves, or the first refusal's status. Debug text, so that two outcomes
/// compare bit for bit. Asserts that every number of an `OK` evaluation is finite.
fn outcome<T: Abi + From<f32>>(law: &T::Law, what: &str) -> Result<String, GvfStatus> {
    let mut text = String::new();
    let mut states = [GvfObstacleState::default(); gvf_ffi::GVF_MAX_OBSTACLES];
    for (x, y, t) in STATES {
        let s = GvfState {
            position: [T::from(x), T::from(y)],
            heading: T::from(-1.5),
        };
        let status = T::update_states_status(law, T::from(t), &s, &mut states);
        if status != GvfStatus::GvfStatusOk {
            return Err(status);
        }
        let mut parts = [part::<T>(); gvf_ffi::GVF_MAX_OBSTACLES];
        let ev = T::evaluate(law, T::from(t), &s, &states, &mut parts).map_err(|e| e.status)?;
        let numbers = [
            ev.rate,
            ev.rate_unlimited,
            ev.r_pd,
            ev.r_od,
            ev.s_p,
            ev.phi,
            ev.grad_norm,
            ev.m_pd[0],
            ev.m_pd[1],
            ev.m_pr[0],
            ev.m_pr[1],
        ];
        let parts_numbers = parts
            .iter()
            .flat_map(|p| [p.phi_o, p.s_p, p.r_od, p.sign, p.m_od[0], p.m_od[1]]);
        assert!(
            numbers
                .into_iter()
                .chain(parts_numbers)
                .all(|x| x.is_finite()),
            "{what}: OK with a non-finite number: {ev:?} {parts:?}"
        );
        writeln!(text, "{ev:?} {parts:?} {states:?}").unwrap();
    }
    Ok(text)
}

/// The refusals that say "no law here": `BAD_STORAGE`, or `NOT_INITIALISED` when the change
/// is in the tag.
fn refused(status: GvfStatus) -> bool {
    matches!(
        status,
        GvfStatus::GvfStatusBadStorage | GvfStatus::GvfStatusNotInitialised
    )
}

/// An obstacle of case 2 with the given circulation, and own gains when `own`.
fn obstacle<T: Abi>(i: usize, circulation: u32, own: bool) -> GvfObstacle<T> {
    let mut o = case2_obstacles::<T>([circulation; 2])[i % 2];
    // Eight obstacles apart from each other: the case's two, then shifted copies.
    o.center[0] += gvf_core::math::lit::<T>(60.0 * (i / 2) as f64);
    if own {
        o.own_gains = 1;
        o.k_o1 = gvf_core::math::lit::<T>(0.2);
        o.k_o2 = gvf_core::math::lit::<T>(0.5);
    }
    o
}

/// Laws of every path kind, with and without a turn-rate limit, of 0, 1, 2 and 8 obstacles of
/// every circulation, own gains or not: `(name, law, obstacles)`.
fn laws<T: Abi + From<f32>>() -> Vec<(String, T::Law, usize)> {
    let kinds = [
        GvfPathKind::GvfPathCircle,
        GvfPathKind::GvfPathLine,
        GvfPathKind::GvfPathEllipse,
        GvfPathKind::GvfPathSinusoid,
    ];
    let cs = circulations();
    let mut out = Vec::new();
    for (k, kind) in kinds.into_iter().enumerate() {
        for n in [0, 1, 2, 8] {
            let mut c = case2_config::<T>();
            c.path.kind = kind as u32;
            c.path.semi_axes = [T::from(6.0), T::from(4.0)];
            c.path.angle = T::from(0.3);
            c.path.amplitude = T::from(3.0);
            c.path.wavenumber = T::from(0.1);
            if (k + n) % 2 == 0 {
                c.max_turn_rate = T::from(0.5);
            }
            let o: Vec<_> = (0..n)
                .map(|i| obstacle::<T>(i, cs[(i + k) % cs.len()], (i + k) % 3 == 1))
                .collect();
            let law = T::init(&c, &o).unwrap();
            out.push((format!("kind {kind:?}, {n} obstacles"), law, n));
        }
    }
    out
}

/// The checked words of a law of `n` obstacles, and the other words it occupies.
fn sorts<T: Abi>(n: usize) -> (BTreeSet<usize>, Vec<usize>) {
    let checked: BTreeSet<usize> = T::checked_words(n).into_iter().collect();
    assert_eq!(
        checked.len(),
        T::checked_words(n).len(),
        "each checked word once"
    );
    assert!(checked.iter().all(|&w| w < T::law_words()));
    let values = (0..T::law_words())
        .filter(|w| !checked.contains(w))
        .collect();
    (checked, values)
}

fn partial_copies_and_zeroed_tails<T: Abi + From<f32>>() {
    for (name, mut valid, _) in laws::<T>() {
        let expected = outcome::<T>(&valid, &name).unwrap();
        let n = T::law_words();
        for kept in 1..=T::words(&mut valid).len() {
            // A copy of the first `kept` words into zeroed storage and into storage that held
            // something else; the law with its words from `kept` on zeroed.
            let mut zeroed = T::zeroed();
            let mut dirty = T::zeroed();
            T::words(&mut dirty).fill(0xA5A5_A5A5_A5A5_A5A5);
            let mut tail = valid;
            for copy in [&mut zeroed, &mut dirty] {
                T::words(copy)[..kept].copy_from_slice(&T::words(&mut valid)[..kept]);
            }
            T::words(&mut tail)[kept..].fill(0);
            for (what, law) in [
                ("copy", &zeroed),
                ("copy over 0xA5", &dirty),
                ("tail", &tail),
            ] {
                let what = format!("{name}: {what} of {} bytes", 8 * kept);
                if kept >= n {
                    assert_eq!(outcome::<T>(law, &what).as_ref(), Ok(&expected), "{what}");
                    assert_eq!(T::verify(law), GvfStatus::GvfStatusOk, "{what}");
                } else {
                    assert_eq!(
                        outcome::<T>(law, &what),
                        Err(GvfStatus::GvfStatusBadStorage),
                        "{what}"
                    );
                    assert_eq!(T::verify(law), GvfStatus::GvfStatusBadStorage, "{what}");
                }
            }
        }
    }
}

#[test]
fn partial_copies_and_zeroed_tails_are_refused_f64() {
    partial_copies_and_zeroed_tails::<f64>();
}

#[test]
fn partial_copies_and_zeroed_tails_are_refused_f32() {
    partial_copies_and_zeroed_tails::<f32>();
}

/// Every bit of every checked word flipped: refused by every call. Every bit of every other
/// word of the law flipped: refused by `verify`; evaluate and update never crash and never
/// give a non-finite number with `OK` (asserted in `outcome`).
fn every_bit<T: Abi + From<f32>>() {
    for (name, mut valid, n) in laws::<T>() {
        let expected = outcome::<T>(&valid, &name).unwrap();
        assert_eq!(T::verify(&valid), GvfStatus::GvfStatusOk);
        let (checked, values) = sorts::<T>(n);
        for word in 0..T::law_words() {
            for bit in 0..64 {
                let mut changed = valid;
                T::words(&mut changed)[word] ^= 1 << bit;
                let what = format!("{name}: word {word} bit {bit}");
                let verified = T::verify(&changed);
                assert!(refused(verified), "{what}: verify {verified:?}");
                let got = outcome::<T>(&changed, &what);
                if checked.contains(&word) {
                    // The tag's bits say "not initialised"; every other bit "bad storage".
                    let tag_bit = word == 0 && bit < 32;
                    let status = if tag_bit {
                        GvfStatus::GvfStatusNotInitialised
                    } else {
                        GvfStatus::GvfStatusBadStorage
                    };
                    assert_eq!(got, Err(status), "{what}");
                } else if let Err(status) = got {
                    assert_eq!(status, GvfStatus::GvfStatusBadStorage, "{what}");
                }
            }
        }
        // The unused words of the storage are no part of the law.
        let unused = T::words(&mut valid).len() - T::law_words();
        for word in T::law_words()..T::law_words() + unused {
            let mut changed = valid;
            T::words(&mut changed)[word] = u64::MAX;
            assert_eq!(outcome::<T>(&changed, &name).as_ref(), Ok(&expected));
            assert_eq!(T::verify(&changed), GvfStatus::GvfStatusOk);
        }
        assert!(
            values.len() > checked.len(),
            "{name}: most words are numbers"
        );
    }
}

#[test]
fn every_flipped_bit_is_refused_or_a_finite_number_f64() {
    every_bit::<f64>();
}

#[test]
fn every_flipped_bit_is_refused_or_a_finite_number_f32() {
    every_bit::<f32>();
}

/// `opaque[84] = 8` (a word inside the law, which once crashed evaluate): refused by verify,
/// and by evaluate or a finite number.
#[test]
fn word_84_set_to_8() {
    for (name, valid, _) in laws::<f64>() {
        let mut changed = valid;
        f64::words(&mut changed)[84] = 8;
        if changed.opaque == valid.opaque {
            continue;
        }
        assert!(refused(f64::verify(&changed)), "{name}");
        if let Err(status) = outcome::<f64>(&changed, &name) {
            assert!(refused(status), "{name}: {status:?}");
        }
    }
}

/// A byte copy of a law is that law (nothing in it points anywhere).
#[test]
fn a_byte_copy_is_the_law() {
    let valid = laws::<f32>().swap_remove(5).1;
    let copy = valid;
    assert_eq!(outcome::<f32>(&copy, "copy"), outcome::<f32>(&valid, "law"));
    assert_eq!(f32::verify(&copy), GvfStatus::GvfStatusOk);
}

/// Storage never given to init, and the last round's case: a law zeroed after its first 8 or
/// 512 bytes.
#[test]
fn zeroed_and_cut_storage() {
    let zeroed = f64::zeroed();
    assert_eq!(f64::verify(&zeroed), GvfStatus::GvfStatusNotInitialised);
    assert_eq!(
        outcome::<f64>(&zeroed, "zeroed"),
        Err(GvfStatus::GvfStatusNotInitialised)
    );
    for kept in [1, 64] {
        let mut cut = f64::zeroed();
        let mut valid = laws::<f64>().swap_remove(2).1;
        f64::words(&mut cut)[..kept].copy_from_slice(&f64::words(&mut valid)[..kept]);
        assert_eq!(
            outcome::<f64>(&cut, "cut"),
            Err(GvfStatus::GvfStatusBadStorage)
        );
    }
}

/// A valid law of `n` obstacles of the given circulations, with up to four words set to
/// random values (or every word after the tag random): `verify` refuses any change, the other
/// calls refuse a change of a checked word and otherwise give finite numbers or refuse.
fn fuzzed<T: Abi + From<f32>>(
    n: usize,
    circulation: u32,
    changes: &[(usize, u64)],
    all_random: bool,
    seed: u64,
) {
    let mut c = case2_config::<T>();
    c.max_turn_rate = T::from(0.5);
    let o: Vec<_> = (0..n)
        .map(|i| obstacle::<T>(i, circulation, i == 1))
        .collect();
    let mut valid = T::init(&c, &o).unwrap();
    let (checked, _) = sorts::<T>(n);
    let mut changed = valid;
    let words = T::words(&mut changed);
    if all_random {
        let mut rng = Rng(seed | 1);
        for w in &mut words[1..] {
            *w = (rng.next() * 2f64.powi(53)) as u64 ^ ((rng.next() * 2f64.powi(53)) as u64) << 11;
        }
    }
    for &(i, value) in changes {
        let len = words.len();
        words[i % len] = value;
    }
    let differs: Vec<usize> = (0..T::law_words())
        .filter(|&i| T::words(&mut changed)[i] != T::words(&mut valid)[i])
        .collect();
    let got = outcome::<T>(&changed, "fuzzed");
    if differs.is_empty() {
        assert_eq!(T::verify(&changed), GvfStatus::GvfStatusOk);
        assert!(got.is_ok());
        return;
    }
    assert!(refused(T::verify(&changed)), "{differs:?}");
    if differs.iter().any(|w| checked.contains(w)) {
        assert!(got.is_err_and(refused), "{differs:?}");
    } else if let Err(status) = got {
        assert_eq!(status, GvfStatus::GvfStatusBadStorage);
    }
}

proptest! {
    #![proptest_config(gvf_testkit::proptest_config(512))]

    /// Fuzzed `double` storage.
    #[test]
    fn fuzzed_storage_f64(
        n in 0usize..=8,
        circulation in 0u32..4,
        changes in proptest::collection::vec((0usize..128, any::<u64>()), 0..4),
        all_random in proptest::bool::weighted(0.1),
        seed in any::<u64>(),
    ) {
        let circulation = circulation.min(*circulations().last().unwrap());
        fuzzed::<f64>(n, circulation, &changes, all_random, seed);
    }

    /// Fuzzed `float` storage, single bits and whole words.
    #[test]
    fn fuzzed_storage_f32(
        n in 0usize..=8,
        circulation in 0u32..4,
        changes in proptest::collection::vec((0usize..64, any::<u64>()), 0..4),
        all_random in proptest::bool::weighted(0.1),
        seed in any::<u64>(),
    ) {
        let circulation = circulation.min(*circulations().last().unwrap());
        fuzzed::<f32>(n, circulation, &changes, all_random, seed);
    }
}
