//! The law behind the ABI: validated once by `gvf_*_init` into storage the caller owns, then
//! evaluated as often as the control loop needs, with the caller's per-obstacle state.

pub(crate) mod build;
mod storage;

use storage::{checked_words, initialised, law, law_words};
pub(crate) use storage::{seal, verify};

use core::mem::{align_of, offset_of, size_of};

use gvf_core::{
    Guidance, Hybrid, Mode, Obstacle, ObstacleEval, ObstacleState, Placed, Real, Region, Shape,
    Vec2, VehicleState,
};

use crate::status::{Fault, GvfStatus};
use crate::types::{
    GVF_FLAG_FILTERED, GVF_FLAG_INFEASIBLE, GVF_FLAG_OUT_OF_RANGE, GVF_FLAG_SATURATED,
    GVF_FLAG_SINGULAR, GVF_MAX_OBSTACLES, GvfEvaluation, GvfLatch, GvfMode, GvfObstacleEval,
    GvfObstacleState, GvfRegion, GvfState,
};

/// Size of [`GvfLawF32`] in 8-byte words.
pub const GVF_LAW_F32_WORDS: usize = 64;
/// Size of [`GvfLawF64`] in 8-byte words.
pub const GVF_LAW_F64_WORDS: usize = 128;

/// A validated `float` law, in storage the caller owns (a static, a stack variable): fill it
/// with `gvf_f32_init`. It holds no pointer, so a byte copy of an initialised law is a law.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct GvfLawF32 {
    /// Opaque; written only by `gvf_f32_init`.
    pub opaque: [u64; GVF_LAW_F32_WORDS],
}

/// A validated `double` law, in storage the caller owns: fill it with `gvf_f64_init`. It holds
/// no pointer, so a byte copy of an initialised law is a law.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct GvfLawF64 {
    /// Opaque; written only by `gvf_f64_init`.
    pub opaque: [u64; GVF_LAW_F64_WORDS],
}

/// Marks storage filled by a successful init (distinct per precision).
const TAG_F32: u32 = 0x6776_6633;
const TAG_F64: u32 = 0x6776_6636;

/// The fixed-capacity obstacle list the law keeps: the `len` obstacles in the last slots of
/// `items` (the unused slots first). `repr(C)` and 8-byte aligned, so that every slot starts
/// at the same word offset in each of its words and the storage check finds the words of each
/// slot at constant positions (`storage::SLOT`).
#[repr(C, align(8))]
#[derive(Clone, Copy, Debug)]
pub(crate) struct Obstacles<T> {
    items: [Obstacle<T>; GVF_MAX_OBSTACLES],
    len: usize,
}

impl<T> AsRef<[Obstacle<T>]> for Obstacles<T> {
    fn as_ref(&self) -> &[Obstacle<T>] {
        // `get`, not indexing: no panic path (and no formatting code) in firmware; a count
        // above the capacity is no list.
        GVF_MAX_OBSTACLES
            .checked_sub(self.len)
            .and_then(|first| self.items.get(first..))
            .unwrap_or(&[])
    }
}

/// The path of a law: a built-in kind, placed in the target frame.
pub(crate) type LawPath<T> = Placed<Shape<T>, T>;

/// What the opaque storage holds: a header of three words, the law, and a last word. `repr(C)`
/// so that the header is at offset 0 and the last word last, whatever the law.
///
/// `built` is what the core's constructors returned, written by them in place (a `Result`, not
/// the law taken out of it, so that no law-sized temporary is on the stack); the tag and the
/// two sums are set only when it is `Ok`.
///
/// Two sums, wrapping (adding a word is a bijection, so one changed word always changes the
/// sum): `seal`, which every call checks, over the few words that say what the other words
/// are (the header, the path's kind, the turn-rate limit's option, the obstacle count, each
/// used obstacle's circulation and gains option, the last word); `checksum`, which
/// `gvf_*_verify` checks, over every word. What each catches is in `storage`.
#[repr(C)]
pub(crate) struct Law<T> {
    /// `T::TAG` once `init` succeeded, 0 from its start on.
    tag: u32,
    /// The words of this struct, `size_of::<Law<T>>() / 8`.
    words: u16,
    /// Zero.
    reserved: u16,
    /// `SEED + Σ w` over the checked words (`storage::checked`).
    seal: u64,
    /// `SEED_ALL + Σ w` over every word but `seal` and this one.
    checksum: u64,
    built: Built<T>,
    /// `END`: what a copy cut short or a zeroed tail lacks.
    end: u64,
}

/// The words of `Law`'s header (tag and size; seal; checksum), before the law.
const HEADER_WORDS: usize = 3;
/// The seal's start, so that zeroed storage (and a zeroed copy of a header) never matches.
const SEED: u64 = 0x9e37_79b9_7f4a_7c15;
/// The checksum's start.
const SEED_ALL: u64 = 0xc2b2_ae3d_27d4_eb4f;
/// The last word of a law.
const END: u64 = 0x6776_665f_656e_6421;

/// The core law the storage holds.
pub(crate) type LawGuidance<T> = Guidance<T, LawPath<T>, Obstacles<T>>;

/// What building the law gave.
type Built<T> = Result<LawGuidance<T>, gvf_core::GvfError>;

// The storage must hold the law, on every target this is built for, in whole words (the
// sums' unit) whose count fits the header's `u16`.
const _: () =
    assert!(size_of::<Law<f32>>().is_multiple_of(8) && size_of::<Law<f64>>().is_multiple_of(8));
const _: () = assert!(GVF_LAW_F64_WORDS <= u16::MAX as usize);
const _: () = assert!(size_of::<Law<f32>>() <= size_of::<GvfLawF32>());
const _: () = assert!(align_of::<Law<f32>>() <= align_of::<GvfLawF32>());
const _: () = assert!(size_of::<Law<f64>>() <= size_of::<GvfLawF64>());
const _: () = assert!(align_of::<Law<f64>>() <= align_of::<GvfLawF64>());
const _: () = assert!(offset_of!(Law<f64>, built) == 8 * HEADER_WORDS);
const _: () = assert!(offset_of!(Law<f32>, built) == 8 * HEADER_WORDS);

/// The scalars of the ABI, their storage tags and where the tag of their gains' option lies.
pub(crate) trait Scalar: Real {
    /// The tag an initialised law of this precision carries.
    const TAG: u32;
    /// The bytes of an `Option<(Self, Self)>` before its value: where its discriminant lies.
    const PAIR_OPTION_TAG: usize;
}

/// Where the value of `Some` lies in an `Option<P>`, checked to be its end: the bytes before it
/// are the discriminant (and padding), whatever the compiler chose.
// The option itself, not `Option<&P>`: its address is what the offset is measured from.
#[allow(clippy::ref_option)]
const fn value_offset<P>(o: &Option<P>) -> usize {
    let Some(value) = o else {
        panic!("a `Some` is needed")
    };
    // SAFETY: both pointers are into the one `Option` `o` refers to.
    let offset = unsafe {
        core::ptr::from_ref(value)
            .cast::<u8>()
            .offset_from(core::ptr::from_ref(o).cast::<u8>())
    };
    assert!(
        offset > 0,
        "an option without a discriminant before its value"
    );
    #[allow(clippy::cast_sign_loss)] // positive, asserted just above
    let offset = offset as usize;
    assert!(
        offset + size_of::<P>() == size_of::<Option<P>>(),
        "an option with bytes after its value"
    );
    offset
}

impl Scalar for f32 {
    const TAG: u32 = TAG_F32;
    const PAIR_OPTION_TAG: usize = value_offset(&Some((0f32, 0f32)));
}
impl Scalar for f64 {
    const TAG: u32 = TAG_F64;
    const PAIR_OPTION_TAG: usize = value_offset(&Some((0f64, 0f64)));
}

/// The words every call of a `float` law with `n_obstacles` obstacles checks (its seal), as
/// word indices into `GvfLawF32::opaque`; every other word of the law holds numbers (or an
/// unused obstacle slot, never read). For tests of the storage check; not part of the C ABI.
#[doc(hidden)]
pub fn checked_words_f32(n_obstacles: usize) -> impl Iterator<Item = usize> {
    checked_words::<f32>(n_obstacles)
}

/// As [`checked_words_f32`], for a `double` law.
#[doc(hidden)]
pub fn checked_words_f64(n_obstacles: usize) -> impl Iterator<Item = usize> {
    checked_words::<f64>(n_obstacles)
}

/// The words a `float` law occupies (from word 0; the rest of `GvfLawF32` is unused).
#[doc(hidden)]
pub fn law_words_f32() -> usize {
    law_words::<f32>()
}

/// The words a `double` law occupies.
#[doc(hidden)]
pub fn law_words_f64() -> usize {
    law_words::<f64>()
}

fn v2<T: Real>(a: [T; 2]) -> Vec2<T> {
    Vec2::new(a[0], a[1])
}

/// `n` entries from `ptr` (any pointer when `n == 0`); `None` when null or misaligned with
/// `n > 0`.
///
/// # Safety
/// When `n > 0` and `ptr` is non-null and aligned, it points to `n` initialised values of `A`
/// that nothing writes while the slice lives.
#[inline(always)]
unsafe fn slice<'a, A>(ptr: *const A, n: usize) -> Option<&'a [A]> {
    if n == 0 {
        return Some(&[]);
    }
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: non-null, aligned, and by the caller's contract valid for `n` reads.
    Some(unsafe { core::slice::from_raw_parts(ptr, n) })
}

/// The mutable counterpart of `slice`.
///
/// # Safety
/// When `n > 0` and `ptr` is non-null and aligned, it points to `n` values of `A` that nothing
/// else accesses while the slice lives.
unsafe fn slice_mut<'a, A>(ptr: *mut A, n: usize) -> Option<&'a mut [A]> {
    if n == 0 {
        return Some(&mut []);
    }
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: non-null, aligned, and by the caller's contract exclusively ours for `n` values.
    Some(unsafe { core::slice::from_raw_parts_mut(ptr, n) })
}

/// Whether `p` is non-null and aligned.
#[inline(always)]
fn usable<A>(p: *const A) -> bool {
    !p.is_null() && p.is_aligned()
}

/// The state, checked finite.
#[inline(always)]
fn state<T: Real>(s: &GvfState<T>) -> Result<VehicleState<T>, Fault> {
    VehicleState::new(v2(s.position), s.heading).map_err(|e| Fault::core(e).within("state"))
}

/// The caller's first `n` obstacle states as the core's latches, read in place (see
/// `as_latches`), each checked to hold values an encounter has.
#[inline(always)]
fn latches(states: &[GvfObstacleState], n: usize) -> Result<&[ObstacleState], Fault> {
    let Some(states) = states.get(..n) else {
        return Err(Fault::new(GvfStatus::GvfStatusTooShort, "n_states"));
    };
    // No indexing: no panic path (and no formatting code) in firmware.
    if let Some((i, s)) = states.iter().enumerate().find(|(_, s)| !known(s)) {
        return Err(unknown_state(*s, i));
    }
    // SAFETY: every state is `known` (checked just above).
    Ok(unsafe { as_latches(states) })
}

/// The obstacle states as the core's, in place: the core's `ObstacleState` has the layout of
/// `GvfObstacleState` (asserted below).
///
/// # Safety
/// Every state is `known`.
#[inline(always)]
unsafe fn as_latches(states: &[GvfObstacleState]) -> &[ObstacleState] {
    // SAFETY: `ObstacleState` is `repr(u8)` with the tags 0 (`Free`), 1 (`Ccw`), 2 (`Cw`) and 3
    // (`Hybrid`), the last followed by the `repr(C)` bytes of `Hybrid` (a `repr(u8)` `Mode`,
    // then `sign`, `octant`, `winding`): the size, alignment and field order of
    // `GvfObstacleState` (asserted below). Each state is `known` (the caller's promise): its
    // tag is one of these and, for `Hybrid`, `mode` is a `Mode` and `sign`, `octant` hold
    // values the core's `Hybrid::from_parts` accepts; the other bytes of a dataless variant
    // are not read. The slice borrows `states`, so nothing writes them while it lives.
    unsafe { &*(core::ptr::from_ref(states) as *const [ObstacleState]) }
}

/// Whether an obstacle state holds values an encounter has (the values of `GvfLatch` and
/// `GvfMode`; a sign of `+1` or `-1` and an octant in `0..8` for `hybrid`).
#[inline(always)]
fn known(s: &GvfObstacleState) -> bool {
    s.latch < GvfLatch::GvfLatchHybrid as u8
        || (s.latch == GvfLatch::GvfLatchHybrid as u8
            && s.mode <= GvfMode::GvfModeCirculate as u8
            && Hybrid::from_parts(Mode::Blend, s.sign, s.octant, s.winding).is_some())
}

/// The refusal of obstacle state `i`, naming its first field that no encounter has.
#[cold]
fn unknown_state(s: GvfObstacleState, i: usize) -> Fault {
    let name = if s.latch != GvfLatch::GvfLatchHybrid as u8 {
        "latch"
    } else if s.mode > 1 {
        "mode"
    } else if !matches!(s.sign, 1 | -1) {
        "sign"
    } else {
        "octant"
    };
    Fault::new(GvfStatus::GvfStatusUnknownValue, name).at("states", i)
}

// The layouts that let the law read the caller's states and write its parts in place.
const _: () = assert!(
    GvfLatch::GvfLatchFree as u8 == 0
        && GvfLatch::GvfLatchCcw as u8 == 1
        && GvfLatch::GvfLatchCw as u8 == 2
        && GvfLatch::GvfLatchHybrid as u8 == 3
        && GvfMode::GvfModeBlend as u8 == Mode::Blend as u8
        && GvfMode::GvfModeCirculate as u8 == Mode::Circulate as u8
        && GvfRegion::GvfRegionSafe as u32 == Region::Safe as u32
        && GvfRegion::GvfRegionReactive as u32 == Region::Reactive as u32
        && GvfRegion::GvfRegionRepulsive as u32 == Region::Repulsive as u32
        && size_of::<ObstacleState>() == size_of::<GvfObstacleState>()
        && align_of::<ObstacleState>() == align_of::<GvfObstacleState>()
        && size_of::<Hybrid>() == 4
);
/// `ObstacleEval<T>` and `GvfObstacleEval<T>` field by field (both `repr(C)`).
macro_rules! same_layout {
    ($($t:ty),*) => {$(
        const _: () = assert!(
            size_of::<ObstacleEval<$t>>() == size_of::<GvfObstacleEval<$t>>()
                && align_of::<ObstacleEval<$t>>() == align_of::<GvfObstacleEval<$t>>()
                && offset_of!(ObstacleEval<$t>, phi_o) == offset_of!(GvfObstacleEval<$t>, phi_o)
                && offset_of!(ObstacleEval<$t>, s_p) == offset_of!(GvfObstacleEval<$t>, s_p)
                && offset_of!(ObstacleEval<$t>, r_od) == offset_of!(GvfObstacleEval<$t>, r_od)
                && offset_of!(ObstacleEval<$t>, sign) == offset_of!(GvfObstacleEval<$t>, sign)
                && offset_of!(ObstacleEval<$t>, m_od) == offset_of!(GvfObstacleEval<$t>, m_od)
                && size_of::<Vec2<$t>>() == size_of::<[$t; 2]>()
                && offset_of!(ObstacleEval<$t>, region) == offset_of!(GvfObstacleEval<$t>, region)
                && size_of::<Region>() == size_of::<GvfRegion>()
                && offset_of!(ObstacleEval<$t>, mode) == offset_of!(GvfObstacleEval<$t>, mode)
                && size_of::<Mode>() == size_of::<GvfMode>()
        );
    )*};
}
same_layout!(f32, f64);

fn mode_out(m: Mode) -> GvfMode {
    match m {
        Mode::Blend => GvfMode::GvfModeBlend,
        Mode::Circulate => GvfMode::GvfModeCirculate,
    }
}

fn latch_out(l: ObstacleState) -> GvfObstacleState {
    let plain = |latch: GvfLatch| GvfObstacleState {
        latch: latch as u8,
        mode: 0,
        sign: 0,
        octant: 0,
        winding: 0,
    };
    match l {
        ObstacleState::Free => plain(GvfLatch::GvfLatchFree),
        ObstacleState::Ccw => plain(GvfLatch::GvfLatchCcw),
        ObstacleState::Cw => plain(GvfLatch::GvfLatchCw),
        ObstacleState::Hybrid(h) => GvfObstacleState {
            latch: GvfLatch::GvfLatchHybrid as u8,
            mode: mode_out(h.mode()) as u8,
            sign: h.sign(),
            octant: h.octant(),
            winding: h.winding(),
        },
    }
}

#[inline(always)]
fn finite_time<T: Real>(t: T) -> Result<T, Fault> {
    if t.is_finite() {
        Ok(t)
    } else {
        Err(Fault::new(GvfStatus::GvfStatusNonFinite, "t"))
    }
}

/// Updates the `auto` latches at a step boundary (see `Guidance::update_latches`).
///
/// # Safety
/// `storage` as for `law`; `state` null or one readable state; `states` null or `n_states`
/// writable entries; `switched` null or one writable byte.
pub(crate) unsafe fn update_states<T: Scalar>(
    storage: *const u64,
    t: T,
    state_ptr: *const GvfState<T>,
    states: *mut GvfObstacleState,
    n_states: usize,
    switched: *mut u8,
) -> Result<(), Fault> {
    // SAFETY: forwarded contract.
    let g = unsafe { law::<T>(storage) }?;
    // SAFETY: null and misalignment are refused; otherwise one readable state by contract.
    let s = unsafe { state_ptr.as_ref() }
        .filter(|_| state_ptr.is_aligned())
        .ok_or(Fault::new(GvfStatus::GvfStatusBadPointer, "state"))?;
    let s = state(s)?;
    let t = finite_time(t)?;
    // SAFETY: forwarded contract for `n_states` entries.
    let states = unsafe { slice_mut(states, n_states) }
        .ok_or(Fault::new(GvfStatus::GvfStatusBadPointer, "states"))?;
    // At most `GVF_MAX_OBSTACLES` (init checked it); the `min` lets the compiler see it, so
    // that the slicing below has no panic path.
    let n = g.obstacles().len().min(GVF_MAX_OBSTACLES);
    let mut l = [ObstacleState::Free; GVF_MAX_OBSTACLES];
    l[..n].copy_from_slice(latches(states, n)?);
    let changed = g.update_latches(t, &s, &mut l[..n]);
    for (slot, &latch) in states.iter_mut().zip(&l[..n]) {
        *slot = latch_out(latch);
    }
    if !switched.is_null() {
        // SAFETY: non-null (a `u8` needs no alignment) and by contract writable.
        unsafe { switched.write(u8::from(changed)) };
    }
    Ok(())
}

/// Why `evaluate` refuses: its checks one by one, in the order of its documentation, with
/// the report of the first that fails. Out of line: the hot path only tests whether all pass.
///
/// # Safety
/// As for `evaluate`.
#[cold]
#[inline(never)]
unsafe fn refusal<T: Scalar>(
    storage: *const u64,
    t: T,
    state_ptr: *const GvfState<T>,
    states: *const GvfObstacleState,
    n_states: usize,
    obstacle_out: *mut GvfObstacleEval<T>,
    n_out: usize,
    out: *mut GvfEvaluation<T>,
) -> Fault {
    let checks = || -> Result<(), Fault> {
        // SAFETY: forwarded contract.
        let g = unsafe { law::<T>(storage) }?;
        if !usable(out.cast_const()) {
            return Err(Fault::new(GvfStatus::GvfStatusBadPointer, "out"));
        }
        // SAFETY: null and misalignment are refused; otherwise one readable state by contract.
        let s = unsafe { state_ptr.as_ref() }
            .filter(|_| state_ptr.is_aligned())
            .ok_or(Fault::new(GvfStatus::GvfStatusBadPointer, "state"))?;
        state(s)?;
        finite_time(t)?;
        // SAFETY: forwarded contract for `n_states` entries.
        let states = unsafe { slice(states, n_states) }
            .ok_or(Fault::new(GvfStatus::GvfStatusBadPointer, "states"))?;
        latches(states, g.obstacles().len())?;
        if n_out > 0 && !usable(obstacle_out.cast_const()) {
            return Err(Fault::new(GvfStatus::GvfStatusBadPointer, "obstacle_out"));
        }
        Ok(())
    };
    // Called only when a check fails; `Other` should none.
    checks()
        .err()
        .unwrap_or(Fault::new(GvfStatus::GvfStatusOther, "law"))
}

/// Evaluates the law (see `Guidance::evaluate`). The hot call: every check is a test without
/// a report, and the first refusal is named by `refusal`.
///
/// # Safety
/// `storage` as for `law`; `state` null or one readable state; `states` null or `n_states`
/// readable entries; `obstacle_out` null or `n_out` writable entries; `out` null or one
/// writable evaluation.
#[inline(always)]
pub(crate) unsafe fn evaluate<T: Scalar>(
    storage: *const u64,
    t: T,
    state_ptr: *const GvfState<T>,
    states: *const GvfObstacleState,
    n_states: usize,
    obstacle_out: *mut GvfObstacleEval<T>,
    n_out: usize,
    out: *mut GvfEvaluation<T>,
) -> Result<(), Fault> {
    // SAFETY (of every call of `refusal` below): the caller's contract, forwarded.
    let refuse = || unsafe {
        refusal(
            storage,
            t,
            state_ptr,
            states,
            n_states,
            obstacle_out,
            n_out,
            out,
        )
    };
    // SAFETY: forwarded contract.
    let Some(g) = (unsafe { initialised::<T>(storage) }) else {
        return Err(refuse());
    };
    let n = g.obstacles().len();
    let pointers = usable(out.cast_const())
        && usable(state_ptr)
        && (n_states == 0 || usable(states))
        && n_states >= n
        && (n_out == 0 || usable(obstacle_out.cast_const()));
    if !pointers {
        return Err(refuse());
    }
    // SAFETY: usable (checked above), and one readable state by contract.
    let raw = unsafe { &*state_ptr };
    let st: &[GvfObstacleState] = if n == 0 {
        &[]
    } else {
        // SAFETY: usable and `n <= n_states` (checked above): by contract `n` readable states,
        // which nothing writes during the call.
        unsafe { core::slice::from_raw_parts(states, n) }
    };
    let finite = raw.position[0].is_finite()
        & raw.position[1].is_finite()
        & raw.heading.is_finite()
        & t.is_finite();
    if !(finite && st.iter().all(known)) {
        return Err(refuse());
    }
    // What `VehicleState::new` builds from finite numbers.
    let s = VehicleState {
        position: v2(raw.position),
        heading: raw.heading,
    };
    // SAFETY: every state is `known` (checked above).
    let l = unsafe { as_latches(st) };
    // The parts of the first `m` obstacles, written by the core into the caller's array.
    let m = n.min(n_out);
    let parts: &mut [ObstacleEval<T>] = if m == 0 {
        &mut []
    } else {
        let parts = obstacle_out.cast::<ObstacleEval<T>>();
        for i in 0..m {
            // SAFETY: usable (checked above, `n_out >= m > 0`), and by contract `n_out`
            // writable entries; `write` does not read what the caller left there (which may
            // be no valid value).
            unsafe { parts.add(i).write(ObstacleEval::default()) };
        }
        // SAFETY: the `m` entries hold valid `ObstacleEval`s (written just above), the layout
        // of `GvfObstacleEval` (asserted above, and `GvfRegion`, `GvfMode` hold every value
        // `Region`, `Mode` do), and by contract nothing else accesses them during the call.
        unsafe { core::slice::from_raw_parts_mut(parts, m) }
    };
    let ev = g.evaluate(t, &s, l, parts);
    let bit = |on: bool, flag: u32| if on { flag } else { 0 };
    let flags = bit(ev.flags.singular, GVF_FLAG_SINGULAR)
        | bit(ev.flags.infeasible, GVF_FLAG_INFEASIBLE)
        | bit(ev.flags.saturated, GVF_FLAG_SATURATED)
        | bit(ev.flags.filtered, GVF_FLAG_FILTERED)
        | bit(ev.flags.out_of_range, GVF_FLAG_OUT_OF_RANGE);
    let value = GvfEvaluation {
        rate: ev.rate,
        rate_unlimited: ev.rate_unlimited,
        r_pd: ev.r_pd,
        r_od: ev.r_od,
        s_p: ev.w_p,
        phi: ev.phi,
        grad_norm: ev.grad_norm,
        m_pd: [ev.m_pd.x, ev.m_pd.y],
        m_pr: [ev.m_pr.x, ev.m_pr.y],
        // At most `GVF_MAX_OBSTACLES` obstacles, so the index fits.
        dominant: ev.dominant.map_or(-1, |d| d as i32),
        flags,
    };
    // SAFETY: usable (checked above), and by contract valid for one write; `write` does not
    // read.
    unsafe { out.write(value) };
    // Out of range (a number overflowed, the position or an obstacle lies beyond the type's
    // lengths) is where a changed number of the law shows as a non-finite one, which the seal
    // does not cover: then the checksum of every word decides (out of line, and on such
    // evaluations only). After the write, so that the hot path builds the evaluation where
    // the caller keeps it. (The rate itself is finite: the core's guards, and the limit is
    // sealed.)
    let suspect = ev.flags.out_of_range;
    if suspect {
        // SAFETY: forwarded contract; the seal matched, so the storage holds a law's words.
        return unsafe { verify::<T>(storage) };
    }
    Ok(())
}
