//! The storage of a law: finding it behind the caller's pointer, and the checksum that seals
//! what `init` wrote so that a partial copy or a changed word is refused before it is read.

use core::mem::size_of;

use gvf_core::Obstacle;

use super::{HEADER_WORDS, Law, LawGuidance, SEED, Scalar, usable};
use crate::status::{Fault, GvfStatus};
use crate::types::GVF_MAX_OBSTACLES;

/// The law in `storage`, if a successful init of this precision filled it.
///
/// # Safety
/// `storage` is null or points to a `GvfLawF32`/`GvfLawF64` (of the precision of `T`) that
/// only `init` has written.
#[inline(always)]
pub(super) unsafe fn law<'a, T: Scalar>(storage: *const u64) -> Result<&'a LawGuidance<T>, Fault> {
    if !usable(storage) {
        return Err(Fault::new(GvfStatus::GvfStatusBadPointer, "law"));
    }
    // SAFETY: forwarded contract.
    if let Some(g) = unsafe { initialised(storage) } {
        return Ok(g);
    }
    // SAFETY: non-null and aligned; the tag is the `u32` at offset 0, as in `initialised`.
    let status = if unsafe { storage.cast::<u32>().read() } == T::TAG {
        GvfStatus::GvfStatusBadStorage
    } else {
        GvfStatus::GvfStatusNotInitialised
    };
    Err(Fault::new(status, "law"))
}

/// `law` without the report: the law, or `None` for any refusal.
///
/// # Safety
/// As for `law`.
#[inline(always)]
pub(super) unsafe fn initialised<'a, T: Scalar>(storage: *const u64) -> Option<&'a LawGuidance<T>> {
    if !usable(storage) {
        return None;
    }
    let law = storage.cast::<Law<T>>();
    // SAFETY: non-null and aligned; the tag is the `u32` at offset 0, initialised memory of the
    // caller's storage whatever it holds.
    if unsafe { law.cast::<u32>().read() } != T::TAG {
        return None;
    }
    // SAFETY: forwarded contract: the storage is a `Law<T>`'s size of words.
    if !unsafe { intact::<T>(storage) } {
        return None;
    }
    // SAFETY: the tag and checksum are only written by `init`, after a whole valid `Law<T>`
    // whose `built` is `Ok`; the checksum says that every byte the law reads is what `init`
    // wrote (or a copy of it), so this is that law.
    unsafe { &(*law).built }.as_ref().ok()
}

/// Whether the checksum of the tagged storage matches its words, and its first summed word
/// lies within them: what tells a law from a partial copy or a changed word. Reads the storage
/// as words only (every bit pattern is a `u64`), never as the law's types.
///
/// # Safety
/// `storage` is non-null, aligned and valid for reading `size_of::<Law<T>>()` bytes, which
/// hold a law's bytes if `init` wrote them (then the padding between the law's fields is the
/// zeros `init` wrote before building it in place, or a copy of those bytes).
// Out of line: one copy per precision for every entry point, not one inlined into each (the
// loop is most of its flash, and a call is a few instructions of ~100).
#[inline(never)]
unsafe fn intact<T: Scalar>(storage: *const u64) -> bool {
    // SAFETY: forwarded contract.
    let words = unsafe { core::slice::from_raw_parts(storage, size_of::<Law<T>>() / 8) };
    // SAFETY: as above; `skip` is a `u16` after the tag, any bit pattern a value.
    let skip = unsafe { (&raw const (*storage.cast::<Law<T>>()).skip).read() };
    // `get`, not indexing: a corrupt `skip` is refused, never a panic (nor an out-of-bounds
    // read); below the header it would sum the checksum itself.
    let (Some(&[head, stored]), Some(summed)) = (
        words.get(..HEADER_WORDS),
        words
            .get(usize::from(skip)..)
            .filter(|_| usize::from(skip) >= HEADER_WORDS),
    ) else {
        return false;
    };
    checksum(head, summed) == stored
}

/// `SEED + head + Σ summed`, wrapping: the storage's checksum, written by `init` and compared
/// by `intact`. Four lanes, which the compiler keeps in two vector registers on x86-64 and in
/// eight on a Cortex-M: about one instruction per word.
#[inline(always)]
fn checksum(head: u64, summed: &[u64]) -> u64 {
    let mut lanes = [0u64; 4];
    let mut chunks = summed.chunks_exact(4);
    for chunk in &mut chunks {
        for (lane, &w) in lanes.iter_mut().zip(chunk) {
            *lane = lane.wrapping_add(w);
        }
    }
    let add = |s: u64, w: &u64| s.wrapping_add(*w);
    let rest = chunks.remainder().iter().fold(SEED.wrapping_add(head), add);
    lanes.iter().fold(rest, add)
}

/// Seals storage that holds a whole law: the first word to sum (past the unused obstacle
/// slots when they follow the header, as the layout of this build puts them), the checksum,
/// then the tag (the header word the checksum includes).
///
/// # Safety
/// `storage` is non-null, aligned, valid for writing a `Law<T>` and holds one whose `built` is
/// `Ok` (with `tag` 0), every byte of it written (`init` zeroes the storage first).
pub(crate) unsafe fn seal<T: Scalar>(storage: *mut u64) {
    let law = storage.cast::<Law<T>>();
    let n = size_of::<Law<T>>() / 8;
    // SAFETY: by contract a whole law, built `Ok`.
    let skip = match unsafe { &(*law).built } {
        Ok(g) => {
            // The unused slots `0..GVF_MAX_OBSTACLES - len` of the list, before the used ones
            // `as_ref` slices: skipped when they start right after the header (every word
            // before the first used slot is then unused), else nothing is.
            let used = g.obstacles().as_ptr() as usize - storage as usize;
            let unused = GVF_MAX_OBSTACLES - g.obstacles().len();
            let start = used - unused * size_of::<Obstacle<T>>();
            if start.div_ceil(8) <= HEADER_WORDS {
                (used / 8).clamp(HEADER_WORDS, n)
            } else {
                HEADER_WORDS
            }
        }
        Err(_) => n,
    };
    // Within `n <= GVF_LAW_F64_WORDS` words, asserted to fit a `u16`.
    let skip = u16::try_from(skip).unwrap_or(u16::MAX);
    // SAFETY: the header's fields, valid for writes by contract.
    unsafe {
        (&raw mut (*law).skip).write(skip);
        (&raw mut (*law).tag).write(T::TAG);
    }
    // SAFETY: by contract `n` words of storage, every byte written.
    let words = unsafe { core::slice::from_raw_parts(storage.cast_const(), n) };
    let sum = checksum(
        words.first().copied().unwrap_or(0),
        words.get(usize::from(skip)..).unwrap_or(&[]),
    );
    // SAFETY: as above; nothing borrows the words any more.
    unsafe { (&raw mut (*law).sum).write(sum) };
}
