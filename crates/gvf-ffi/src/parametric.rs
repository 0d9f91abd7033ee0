//! The parametric paths of `gvf-core` (feature `parametric`) behind the C ABI: the built-in
//! curves `GVF_PATH_PARAMETRIC_*` in the plane and in space, validated once by
//! `gvf_*_parametric_init` into storage the caller owns, evaluated by
//! `gvf_*_parametric_evaluate` with the virtual coordinate `w` in the caller's state
//! (docs/c-abi.md, "Parametric paths"). Formula curves need `std` and stay out of the ABI.

mod build;
pub mod types;

use core::mem::size_of;

use gvf_core::parametric::{
    CubicSpline, Curve, Curve3, CurveEval, CurveEval3, Helix, Lissajous, Lissajous3, Paced,
    ParametricEllipse, ParametricGuidance, ParametricGuidance3, ParametricState, ParametricState3,
    TiltedEllipse, Trefoil,
};
use gvf_core::{Real, Vec3};

use crate::law::Scalar;
use crate::status::{Fault, GvfError, GvfStatus, finish};
use crate::types::{GVF_FLAG_INFEASIBLE, GVF_FLAG_SATURATED, GVF_FLAG_SINGULAR};
use types::{
    GVF_FLAG_CLIMB_SATURATED, GVF_MAX_WAYPOINTS, GvfParametricConfig, GvfParametricEvaluation,
    GvfParametricState,
};

/// Size of [`GvfParametricLawF32`] in 8-byte words.
pub const GVF_PARAMETRIC_LAW_F32_WORDS: usize = 64;
/// Size of [`GvfParametricLawF64`] in 8-byte words.
pub const GVF_PARAMETRIC_LAW_F64_WORDS: usize = 128;

/// A validated `float` parametric law, in storage the caller owns: fill it with
/// `gvf_f32_parametric_init`. It holds no pointer, so a byte copy of an initialised law is a law.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct GvfParametricLawF32 {
    /// Opaque; written only by `gvf_f32_parametric_init`.
    pub opaque: [u64; GVF_PARAMETRIC_LAW_F32_WORDS],
}

/// A validated `double` parametric law, in storage the caller owns: fill it with
/// `gvf_f64_parametric_init`.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct GvfParametricLawF64 {
    /// Opaque; written only by `gvf_f64_parametric_init`.
    pub opaque: [u64; GVF_PARAMETRIC_LAW_F64_WORDS],
}

/// The planar built-ins.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Plane<T> {
    Trefoil(Trefoil<T>),
    Lissajous(Lissajous<T>),
    Ellipse(ParametricEllipse<T>),
    Spline(CubicSpline<T, GVF_MAX_WAYPOINTS>),
}

impl<T: Real> Curve<T> for Plane<T> {
    #[inline]
    fn eval(&self, w: T) -> CurveEval<T> {
        match self {
            Self::Trefoil(c) => c.eval(w),
            Self::Lissajous(c) => c.eval(w),
            Self::Ellipse(c) => c.eval(w),
            Self::Spline(c) => c.eval(w),
        }
    }
    fn period(&self) -> Option<T> {
        match self {
            Self::Trefoil(c) => c.period(),
            Self::Lissajous(c) => c.period(),
            Self::Ellipse(c) => c.period(),
            Self::Spline(c) => c.period(),
        }
    }
}

/// The built-ins in space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Space<T> {
    Helix(Helix<T>),
    Ellipse(TiltedEllipse<T>),
    Lissajous(Lissajous3<T>),
}

impl<T: Real> Curve3<T> for Space<T> {
    #[inline]
    fn eval(&self, w: T) -> CurveEval3<T> {
        match self {
            Self::Helix(c) => c.eval(w),
            Self::Ellipse(c) => c.eval(w),
            Self::Lissajous(c) => c.eval(w),
        }
    }
    fn period(&self) -> Option<T> {
        match self {
            Self::Helix(c) => c.period(),
            Self::Ellipse(c) => c.period(),
            Self::Lissajous(c) => c.period(),
        }
    }
}

/// The law the storage holds: planar or in space.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Flight<T> {
    Plane(ParametricGuidance<T, Paced<Plane<T>, T>>),
    Space(ParametricGuidance3<T, Paced<Space<T>, T>>),
}

/// The storage: a tag (distinct from the level-set law's), a checksum, then the law. The
/// checksum (`SEED + Σ words`, wrapping) covers every word after the header, so a partial copy
/// or a changed word is refused before any of the law's enums is read; the storage is zeroed
/// before the law is written, so the bytes between its fields are zeros it covers too.
#[repr(C)]
struct Stored<T> {
    tag: u32,
    reserved: u32,
    sum: u64,
    flight: Flight<T>,
}

const HEADER_WORDS: usize = 2;
const SEED: u64 = 0x7061_7261_6d65_7472;

/// The tag of an initialised parametric law of each precision.
trait Tagged: Scalar {
    const PARAMETRIC_TAG: u32;
}
impl Tagged for f32 {
    const PARAMETRIC_TAG: u32 = 0x6776_7033;
}
impl Tagged for f64 {
    const PARAMETRIC_TAG: u32 = 0x6776_7036;
}

const _: () = assert!(
    size_of::<Stored<f32>>() <= size_of::<GvfParametricLawF32>()
        && size_of::<Stored<f64>>() <= size_of::<GvfParametricLawF64>()
        && core::mem::align_of::<Stored<f64>>() <= 8
        && core::mem::align_of::<Stored<f32>>() <= 8
);

/// `SEED + Σ` the words of the law after the header.
///
/// # Safety
/// `storage` is non-null, aligned and valid for reading `size_of::<Stored<T>>()` bytes, every
/// one written (zeroed by init, then the law).
unsafe fn checksum<T>(storage: *const u64) -> u64 {
    let n = size_of::<Stored<T>>().div_ceil(8);
    // SAFETY: forwarded contract.
    let words = unsafe { core::slice::from_raw_parts(storage, n) };
    words
        .get(HEADER_WORDS..)
        .unwrap_or(&[])
        .iter()
        .fold(SEED, |s, w| s.wrapping_add(*w))
}

/// Validates `config` into `storage`.
///
/// # Safety
/// `storage` is null or valid for writing a `GvfParametricLawF32`/`F64` (of `T`'s precision);
/// `config` is null or points to a readable config.
unsafe fn init<T: Tagged>(
    storage: *mut u64,
    config: *const GvfParametricConfig<T>,
) -> Result<(), Fault> {
    if storage.is_null() || !storage.is_aligned() {
        return Err(Fault::new(GvfStatus::GvfStatusBadPointer, "law"));
    }
    let n = size_of::<Stored<T>>().div_ceil(8);
    // SAFETY: non-null, aligned and by contract valid for the storage's words (at least `n`,
    // asserted at compile time). Zeroed first: a failed init leaves tag 0.
    unsafe { core::ptr::write_bytes(storage, 0, n) };
    // SAFETY: null refused by `as_ref`; otherwise one readable config by contract (every bit
    // pattern of its fields is a value).
    let config = unsafe { config.as_ref() }
        .filter(|_| config.is_aligned())
        .ok_or(Fault::new(GvfStatus::GvfStatusBadPointer, "config"))?;
    let flight = build::build(config)?;
    let stored = storage.cast::<Stored<T>>();
    // SAFETY: the law's field of the zeroed storage, valid for writes; then the checksum over
    // the words written, then the tag, which says the rest is whole.
    unsafe {
        (&raw mut (*stored).flight).write(flight);
        let sum = checksum::<T>(storage);
        (&raw mut (*stored).sum).write(sum);
        (&raw mut (*stored).tag).write(T::PARAMETRIC_TAG);
    }
    Ok(())
}

/// The law in `storage`, if a successful init of this precision filled it and no word changed.
///
/// # Safety
/// `storage` is null or points to a `GvfParametricLawF32`/`F64` of `T`'s precision.
#[inline(always)]
unsafe fn stored_law<'a, T: Tagged>(storage: *const u64) -> Result<&'a Flight<T>, Fault> {
    if storage.is_null() || !storage.is_aligned() {
        return Err(Fault::new(GvfStatus::GvfStatusBadPointer, "law"));
    }
    let stored = storage.cast::<Stored<T>>();
    // SAFETY: non-null, aligned; the tag is the `u32` at offset 0.
    if unsafe { storage.cast::<u32>().read() } != T::PARAMETRIC_TAG {
        return Err(Fault::new(GvfStatus::GvfStatusNotInitialised, "law"));
    }
    // SAFETY: the storage's words, readable by contract; `sum` is the second word.
    if unsafe { checksum::<T>(storage) != (&raw const (*stored).sum).read() } {
        return Err(Fault::new(GvfStatus::GvfStatusBadStorage, "law"));
    }
    // SAFETY: tag and checksum are written by `init` only after a whole law: this is it (or a
    // byte copy of it).
    Ok(unsafe { &(*stored).flight })
}

/// The caller's state, checked finite, with the field named.
fn checked<T: Real>(s: &GvfParametricState<T>) -> Result<(Vec3<T>, T, T), Fault> {
    let bad = |name| Fault::new(GvfStatus::GvfStatusNonFinite, name).within("state");
    if s.position.iter().any(|v| !v.is_finite()) {
        return Err(bad("position"));
    }
    if !s.heading.is_finite() {
        return Err(bad("heading"));
    }
    if !s.w.is_finite() {
        return Err(bad("w"));
    }
    Ok((
        Vec3::new(s.position[0], s.position[1], s.position[2]),
        s.heading,
        s.w,
    ))
}

/// Evaluates the law at `t` and `*state` into `*out`.
///
/// # Safety
/// As for the entry point.
#[inline(always)]
unsafe fn evaluate<T: Tagged>(
    storage: *const u64,
    t: T,
    state: *const GvfParametricState<T>,
    out: *mut GvfParametricEvaluation<T>,
) -> Result<(), Fault> {
    // SAFETY: forwarded contract.
    let flight = unsafe { stored_law::<T>(storage) }?;
    // SAFETY: null refused; otherwise readable by contract.
    let state = unsafe { state.as_ref() }
        .filter(|_| state.is_aligned())
        .ok_or(Fault::new(GvfStatus::GvfStatusBadPointer, "state"))?;
    if out.is_null() || !out.is_aligned() {
        return Err(Fault::new(GvfStatus::GvfStatusBadPointer, "out"));
    }
    if !t.is_finite() {
        return Err(Fault::new(GvfStatus::GvfStatusNonFinite, "t"));
    }
    let (position, heading, w) = checked(state)?;
    let z = T::zero();
    let flag = |on: bool, bit: u32| if on { bit } else { 0 };
    let evaluation = match flight {
        Flight::Plane(g) => {
            let s = ParametricState::new(position.xy(), heading, w).map_err(Fault::core)?;
            let e = g.evaluate(t, &s);
            let h = &e.terms;
            GvfParametricEvaluation {
                rate: e.rate,
                rate_unlimited: e.rate_unlimited,
                w_dot: e.w_dot,
                climb_rate: z,
                climb_rate_unlimited: z,
                point: [h.point.x, h.point.y, z],
                error: [h.error.x, h.error.y, z],
                chi: [h.chi_xy.x, h.chi_xy.y, z, h.chi_w],
                flags: flag(h.singular, GVF_FLAG_SINGULAR)
                    | flag(h.infeasible, GVF_FLAG_INFEASIBLE)
                    | flag(e.saturated, GVF_FLAG_SATURATED),
            }
        }
        Flight::Space(g) => {
            let s = ParametricState3::new(position, heading, w).map_err(Fault::core)?;
            let e = g.evaluate(t, &s);
            let h = &e.terms.horizontal;
            GvfParametricEvaluation {
                rate: e.rate,
                rate_unlimited: e.rate_unlimited,
                w_dot: e.w_dot,
                climb_rate: e.climb_rate,
                climb_rate_unlimited: e.climb_rate_unlimited,
                point: [h.point.x, h.point.y, e.terms.z_point],
                error: [h.error.x, h.error.y, e.terms.z_error],
                chi: [h.chi_xy.x, h.chi_xy.y, e.terms.chi_z, h.chi_w],
                flags: flag(h.singular, GVF_FLAG_SINGULAR)
                    | flag(h.infeasible, GVF_FLAG_INFEASIBLE)
                    | flag(e.saturated, GVF_FLAG_SATURATED)
                    | flag(e.climb_saturated, GVF_FLAG_CLIMB_SATURATED),
            }
        }
    };
    // SAFETY: non-null, aligned, writable by contract.
    unsafe { out.write(evaluation) };
    Ok(())
}

/// The `w` nearest to the vehicle among `samples + 1` values in `[from, to]`, into `*w`.
///
/// # Safety
/// As for the entry point.
unsafe fn nearest<T: Tagged>(
    storage: *const u64,
    t: T,
    state: *const GvfParametricState<T>,
    from: T,
    to: T,
    samples: u32,
    w: *mut T,
) -> Result<(), Fault> {
    // SAFETY: forwarded contract.
    let flight = unsafe { stored_law::<T>(storage) }?;
    // SAFETY: null refused; otherwise readable by contract.
    let state = unsafe { state.as_ref() }
        .filter(|_| state.is_aligned())
        .ok_or(Fault::new(GvfStatus::GvfStatusBadPointer, "state"))?;
    if w.is_null() || !w.is_aligned() {
        return Err(Fault::new(GvfStatus::GvfStatusBadPointer, "w"));
    }
    for (v, name) in [(t, "t"), (from, "from"), (to, "to")] {
        if !v.is_finite() {
            return Err(Fault::new(GvfStatus::GvfStatusNonFinite, name));
        }
    }
    let (position, _, _) = checked(state)?;
    let nearest = match flight {
        Flight::Plane(g) => {
            let p = g.target().state_at(t).to_frame(&position.xy());
            g.nearest_w(&p, from, to, samples)
        }
        Flight::Space(g) => {
            let p = g.target().state_at(t).to_frame(&position.xy());
            g.nearest_w(&Vec3::new(p.x, p.y, position.z), from, to, samples)
        }
    };
    // SAFETY: non-null, aligned, writable by contract.
    unsafe { w.write(nearest) };
    Ok(())
}

/// The period of the curve flown (`f(pace w)`), or 0 for an open curve (a helix).
fn period<T: Real>(flight: &Flight<T>) -> T {
    match flight {
        Flight::Plane(g) => g.curve().period(),
        Flight::Space(g) => g.curve().period(),
    }
    .unwrap_or(T::zero())
}

/// The entry points of one precision.
macro_rules! parametric_entry_points {
    ($t:ty, $law:ty, $init:ident, $evaluate:ident, $nearest:ident, $period:ident, $default:ident) => {
        /// Validates `config` and builds the parametric law in `*law`, once, before the control
        /// loop. On failure `*law` is marked not initialised (every other call refuses it with
        /// `GVF_STATUS_NOT_INITIALISED`) and `*error` names the field, e.g. `"path.radius"`,
        /// `"gains.k"`, `"path.phase"` (a Lissajous whose horizontal speed reaches 0).
        ///
        /// # Safety
        /// Each non-null pointer points to valid memory of its type: `law` writable, `config`
        /// readable, `error` writable.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $init(
            law: *mut $law,
            config: *const GvfParametricConfig<$t>,
            error: *mut GvfError,
        ) -> GvfStatus {
            // SAFETY: the caller's contract above is the one `init` and `finish` need.
            unsafe { finish(init(law.cast(), config), error) }
        }

        /// Evaluates the parametric law at time `t` (s) and `*state`, writing `*out`:
        /// `out->rate` (rad/s, counter-clockwise positive), `out->w_dot` (integrate it into
        /// `state->w` every tick) and, for the kinds in space, `out->climb_rate` (m/s, up).
        ///
        /// # Safety
        /// Each non-null pointer points to valid memory of its type: `law` initialised by
        /// `gvf_*_parametric_init` of the same precision (or a byte copy of one), `state`
        /// readable, `out` and `error` writable.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $evaluate(
            law: *const $law,
            t: $t,
            state: *const GvfParametricState<$t>,
            out: *mut GvfParametricEvaluation<$t>,
            error: *mut GvfError,
        ) -> GvfStatus {
            // SAFETY: the caller's contract above is the one `evaluate` and `finish` need.
            unsafe { finish(evaluate(law.cast(), t, state, out), error) }
        }

        /// A start for `w`: the value among `samples + 1` evenly spaced in `[from, to]` whose
        /// curve point is nearest to the vehicle at time `t` (in space: by the 3-D distance),
        /// written into `*w`. Over one period (`gvf_*_parametric_period`) it starts `w` away
        /// from the points where the horizontal field vanishes (docs/parametric.md).
        ///
        /// # Safety
        /// As for `gvf_*_parametric_evaluate`, with `w` writable.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $nearest(
            law: *const $law,
            t: $t,
            state: *const GvfParametricState<$t>,
            from: $t,
            to: $t,
            samples: u32,
            w: *mut $t,
            error: *mut GvfError,
        ) -> GvfStatus {
            // SAFETY: the caller's contract above is the one `nearest` and `finish` need.
            unsafe { finish(nearest(law.cast(), t, state, from, to, samples, w), error) }
        }

        /// The period of the curve flown, in units of `w` (a firmware wraps `w` by it to keep
        /// `float` resolution), or 0 for an open curve or a law that is not initialised.
        ///
        /// # Safety
        /// `law` is null or points to a `GvfParametricLaw*` of this precision.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $period(law: *const $law) -> $t {
            // SAFETY: forwarded contract.
            unsafe { stored_law::<$t>(law.cast()) }.map_or(0.0, period)
        }

        /// A configuration of the exact law: pace 1, direction `+1`, `k_p2 = 1`, `delta = 0.1`,
        /// `k_climb = 1`, Paparazzi's `L = 0.1` and `beta = 0.01`, everything else zero. The
        /// caller sets the curve (its kind is 0, none), the gains `k`, the target and the
        /// speed.
        #[unsafe(no_mangle)]
        pub extern "C" fn $default() -> GvfParametricConfig<$t> {
            build::config_default()
        }
    };
}

parametric_entry_points!(
    f32,
    GvfParametricLawF32,
    gvf_f32_parametric_init,
    gvf_f32_parametric_evaluate,
    gvf_f32_parametric_nearest_w,
    gvf_f32_parametric_period,
    gvf_f32_parametric_config_default
);
parametric_entry_points!(
    f64,
    GvfParametricLawF64,
    gvf_f64_parametric_init,
    gvf_f64_parametric_evaluate,
    gvf_f64_parametric_nearest_w,
    gvf_f64_parametric_period,
    gvf_f64_parametric_config_default
);
