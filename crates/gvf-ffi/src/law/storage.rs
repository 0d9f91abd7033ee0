//! The storage of a law: finding it behind the caller's pointer, the seal every call checks
//! and the checksum `gvf_*_verify` checks.
//!
//! Every word of a law is one of two sorts. The *checked* words say what the other words are:
//! the header (tag and size, both sums), the path's kind, the turn-rate limit's option, the
//! obstacle count, each used obstacle's circulation and gains option, and the last word. Every
//! byte the law reads as anything but a number lies in them (each enum discriminant, count and
//! option of the law's types), so the seal, a sum over them, is checked before any of them is
//! read; and a copy cut short anywhere lacks the last word. The other words hold numbers (a
//! radius, a gain, a centre): any bits are a number, so a changed one cannot make the law read
//! outside its storage or take a branch its types do not have; only the checksum over every
//! word sees it, which `verify` compares, and which `evaluate` compares too when an evaluation
//! comes out of range (see `docs/c-abi.md`, "Storage check").

use core::mem::{offset_of, size_of};

use gvf_core::Obstacle;

use super::{
    END, HEADER_WORDS, Law, LawGuidance, LawPath, Obstacles, SEED, SEED_ALL, Scalar, usable,
};
use crate::status::{Fault, GvfStatus};
use crate::types::GVF_MAX_OBSTACLES;

/// At most this many checked words outside the obstacle slots, and per slot.
const MAX_FIXED: usize = 12;
const MAX_IN_SLOT: usize = 4;

/// Where the checked words of a law of one precision are, in words from the storage's start:
/// constants of the layout, so that the seal is a few loads at fixed offsets.
#[derive(Clone, Copy)]
pub(super) struct Checked {
    /// The checked words outside the obstacle slots, each once (`fixed[..n_fixed]`).
    fixed: [usize; MAX_FIXED],
    n_fixed: usize,
    /// The byte offset of the obstacle count.
    len: usize,
    /// The first word of obstacle slot 0, and the words of a slot.
    slot_base: usize,
    slot_words: usize,
    /// The checked words of a slot, from its first word, each once.
    in_slot: [usize; MAX_IN_SLOT],
    n_in_slot: usize,
    /// The words of the law.
    words: usize,
}

/// Adds the words touched by the bytes `start..start + len` to `list[..n]`, each once.
const fn add_words<const N: usize>(
    mut list: [usize; N],
    mut n: usize,
    start: usize,
    len: usize,
) -> ([usize; N], usize) {
    let mut w = start / 8;
    while w <= (start + len - 1) / 8 {
        let mut i = 0;
        while i < n && list[i] != w {
            i += 1;
        }
        if i == n {
            assert!(n < N, "more checked words than the list holds");
            list[n] = w;
            n += 1;
        }
        w += 1;
    }
    (list, n)
}

impl Checked {
    /// The layout of `Law<T>`, its sanity asserted at compile time.
    const fn of<T: Scalar>() -> Self {
        let words = size_of::<Law<T>>() / 8;
        // `built` is a `Result` whose discriminant lives in a niche of the law (the size is
        // the law's): in one of the law's enums, every one of which is checked below.
        assert!(size_of::<super::Built<T>>() == size_of::<LawGuidance<T>>());
        let law = 8 * HEADER_WORDS;
        let shape = law + LawGuidance::<T>::PATH_OFFSET + offset_of!(LawPath<T>, shape);
        let limit = law + LawGuidance::<T>::MAX_TURN_RATE_OFFSET;
        let obstacles = law + LawGuidance::<T>::OBSTACLES_OFFSET;
        let len = obstacles + offset_of!(Obstacles<T>, len);
        let items = obstacles + offset_of!(Obstacles<T>, items);
        // Word 0 (tag and size), word 2 (the checksum) and the last word; word 1 is the seal.
        let (list, n) = add_words([0; MAX_FIXED], 0, 0, 8);
        let (list, n) = add_words(list, n, 16, 8);
        let (list, n) = add_words(list, n, 8 * (words - 1), 8);
        // The path's `u32` tag (`Shape` is `repr(u32)`: the tag at its offset 0).
        let (list, n) = add_words(list, n, shape, 4);
        // The turn-rate limit whole, its value too: a changed limit of `-∞` would make the rate
        // `±∞`, which no other guard sees.
        let (list, n) = add_words(list, n, limit, size_of::<Option<T>>());
        let (fixed, n_fixed) = add_words(list, n, len, size_of::<usize>());
        let slot = size_of::<Obstacle<T>>();
        assert!(items.is_multiple_of(8) && slot.is_multiple_of(8));
        let (list, n) = add_words([0; MAX_IN_SLOT], 0, Obstacle::<T>::CIRCULATION_OFFSET, 1);
        let (in_slot, n_in_slot) =
            add_words(list, n, Obstacle::<T>::GAINS_OFFSET, T::PAIR_OPTION_TAG);
        // No fixed word inside a slot: each checked word is summed once.
        let mut i = 0;
        while i < n_fixed {
            assert!(fixed[i] < items / 8 || fixed[i] >= (items + GVF_MAX_OBSTACLES * slot) / 8);
            i += 1;
        }
        Self {
            fixed,
            n_fixed,
            len,
            slot_base: items / 8,
            slot_words: slot / 8,
            in_slot,
            n_in_slot,
            words,
        }
    }
}

/// The checked words of each precision.
pub(super) trait Layout: Scalar {
    /// Where they are.
    const CHECKED: Checked;
}
impl<T: Scalar> Layout for T {
    const CHECKED: Checked = Checked::of::<T>();
}

/// The seal of the words at `storage`: `SEED + Σ w` over the checked words. The obstacle
/// count says which slots are used (the last ones); it is read as a number (any bits are a
/// `usize`), bounded, and is itself a checked word, so a wrong one fails the seal. An unused
/// slot is never read (`Obstacles::as_ref`), so its words are not summed.
///
/// # Safety
/// `storage` is non-null, aligned and valid for reading `size_of::<Law<T>>()` bytes.
#[inline(always)]
unsafe fn seal_of<T: Scalar>(storage: *const u64) -> u64 {
    let c = &T::CHECKED;
    // SAFETY: every index below is a word of the law (`Checked::of`), readable by contract;
    // every bit pattern is a `u64`.
    let word = |i: usize| unsafe { storage.add(i).read() };
    let mut sum = SEED;
    for &i in &c.fixed[..c.n_fixed] {
        sum = sum.wrapping_add(word(i));
    }
    // SAFETY: as above; the count is a `usize` at an aligned offset.
    #[allow(clippy::cast_ptr_alignment)] // a `usize` field's offset in an 8-aligned law
    let len = unsafe { storage.cast::<u8>().add(c.len).cast::<usize>().read() };
    let mut slot = c.slot_base + GVF_MAX_OBSTACLES * c.slot_words;
    for _ in 0..len.min(GVF_MAX_OBSTACLES) {
        slot -= c.slot_words;
        for &j in &c.in_slot[..c.n_in_slot] {
            sum = sum.wrapping_add(word(slot + j));
        }
    }
    sum
}

/// The checksum of the words at `storage`: `SEED_ALL + Σ w` over word 0 and every word from
/// the header's end on. Four lanes, which the compiler keeps in vector registers on x86-64:
/// about one instruction per word.
///
/// # Safety
/// As for `seal_of`.
unsafe fn checksum_of<T: Scalar>(storage: *const u64) -> u64 {
    // SAFETY: forwarded contract: the law's words.
    let words = unsafe { core::slice::from_raw_parts(storage, T::CHECKED.words) };
    let (head, rest) = (words[0], &words[HEADER_WORDS..]);
    let mut lanes = [0u64; 4];
    let mut chunks = rest.chunks_exact(4);
    for chunk in &mut chunks {
        for (lane, &w) in lanes.iter_mut().zip(chunk) {
            *lane = lane.wrapping_add(w);
        }
    }
    let add = |s: u64, w: &u64| s.wrapping_add(*w);
    let rest = chunks
        .remainder()
        .iter()
        .fold(SEED_ALL.wrapping_add(head), add);
    lanes.iter().fold(rest, add)
}

/// The law in `storage`, if a successful init of this precision filled it; else the refusal.
///
/// # Safety
/// `storage` is null or points to a `GvfLawF32`/`GvfLawF64` (of the precision of `T`).
#[inline(always)]
pub(super) unsafe fn law<'a, T: Scalar>(storage: *const u64) -> Result<&'a LawGuidance<T>, Fault> {
    // SAFETY: forwarded contract.
    if let Some(g) = unsafe { initialised(storage) } {
        return Ok(g);
    }
    // SAFETY: forwarded contract.
    Err(unsafe { refusal::<T>(storage) })
}

/// Why `storage` holds no law of this precision: a bad pointer, no init's tag, or a tag
/// whose seal or checksum does not match.
///
/// # Safety
/// As for `law`.
#[cold]
unsafe fn refusal<T: Scalar>(storage: *const u64) -> Fault {
    if !usable(storage) {
        return Fault::new(GvfStatus::GvfStatusBadPointer, "law");
    }
    // SAFETY: non-null and aligned; the tag is the `u32` at offset 0.
    let status = if unsafe { storage.cast::<u32>().read() } == T::TAG {
        GvfStatus::GvfStatusBadStorage
    } else {
        GvfStatus::GvfStatusNotInitialised
    };
    Fault::new(status, "law")
}

/// `law` without the report: the law, or `None` for any refusal. The hot check: the seal.
///
/// # Safety
/// As for `law`.
#[inline(always)]
pub(super) unsafe fn initialised<'a, T: Scalar>(storage: *const u64) -> Option<&'a LawGuidance<T>> {
    if !usable(storage) {
        return None;
    }
    // SAFETY: non-null and aligned, and by contract a law's size of words; word 1 is the seal.
    if unsafe { seal_of::<T>(storage) != storage.add(1).read() } {
        return None;
    }
    let law = storage.cast::<Law<T>>();
    // SAFETY: the seal matches: the checked words are the ones `init` wrote when it built a
    // law `Ok` (or a copy of them), and they hold every byte the law reads as other than a
    // number; the other words hold numbers, and any bits are one. So this is a valid law.
    unsafe { &(*law).built }.as_ref().ok()
}

/// Whether `storage` holds, word for word, a law init of this precision wrote: the seal and
/// the checksum over every word (`gvf_*_verify`).
///
/// # Safety
/// As for `law`.
#[cold]
#[inline(never)]
pub(crate) unsafe fn verify<T: Scalar>(storage: *const u64) -> Result<(), Fault> {
    // SAFETY: forwarded contract.
    unsafe { law::<T>(storage) }?;
    // SAFETY: a law's words (the seal matched, with the law's size in word 0); word 2 is the
    // checksum.
    if unsafe { checksum_of::<T>(storage) == storage.add(2).read() } {
        Ok(())
    } else {
        Err(Fault::new(GvfStatus::GvfStatusBadStorage, "law"))
    }
}

/// Seals storage that holds a whole law: its size, the last word, the checksum, then the seal
/// over the checked words (the checksum among them), then the tag.
///
/// # Safety
/// `storage` is non-null, aligned, valid for writing a `Law<T>` and holds one whose `built` is
/// `Ok` (with `tag` 0), every byte of it written (`init` zeroes the storage first).
pub(crate) unsafe fn seal<T: Scalar>(storage: *mut u64) {
    let law = storage.cast::<Law<T>>();
    // Within `GVF_LAW_F64_WORDS`, asserted to fit a `u16`.
    let words = u16::try_from(T::CHECKED.words).unwrap_or(u16::MAX);
    // SAFETY: the header's and the last word's fields, valid for writes by contract; every
    // read is of the law's words, all written.
    unsafe {
        (&raw mut (*law).tag).write(T::TAG);
        (&raw mut (*law).words).write(words);
        (&raw mut (*law).end).write(END);
        (&raw mut (*law).checksum).write(checksum_of::<T>(storage));
        (&raw mut (*law).seal).write(seal_of::<T>(storage));
    }
}

/// The checked words of a law of precision `T` with `n_obstacles` obstacles, as word indices:
/// those outside the slots, then those of the used slots.
pub(super) fn checked_words<T: Scalar>(n_obstacles: usize) -> impl Iterator<Item = usize> {
    let c = T::CHECKED;
    let slots = GVF_MAX_OBSTACLES - n_obstacles.min(GVF_MAX_OBSTACLES)..GVF_MAX_OBSTACLES;
    c.fixed
        .into_iter()
        .take(c.n_fixed)
        .chain(slots.flat_map(move |s| {
            c.in_slot
                .into_iter()
                .take(c.n_in_slot)
                .map(move |j| c.slot_base + s * c.slot_words + j)
        }))
}

/// The words of a law of precision `T`.
pub(super) fn law_words<T: Scalar>() -> usize {
    T::CHECKED.words
}
