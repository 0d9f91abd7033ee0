//! Validating the caller's configuration into the law: `gvf_*_init` and the default
//! configuration.

use core::mem::{MaybeUninit, size_of};

#[cfg(feature = "circle")]
use gvf_core::Circle;
#[cfg(feature = "ellipse")]
use gvf_core::Ellipse;
#[cfg(feature = "line")]
use gvf_core::Line;
#[cfg(feature = "sinusoid")]
use gvf_core::Sinusoid;
use gvf_core::{
    Blend, Circulation, Gains, Guidance, Obstacle, Placed, Real, Shape, TargetMotion, Vec2,
};

use super::{Built, Law, LawGuidance, LawPath, Obstacles, Scalar, seal, slice, v2};
use crate::status::{Fault, GvfStatus};
use crate::types::{
    GVF_MAX_OBSTACLES, GvfBlend, GvfConfig, GvfGains, GvfObstacle, GvfPath, GvfPathKind, GvfTarget,
};

/// The core's refusal of a field of `path`.
#[cfg(any(feature = "line", feature = "circle", feature = "sinusoid"))]
fn in_path(e: gvf_core::GvfError) -> Fault {
    Fault::core(e).within("path")
}

/// The path of `p.kind`, if this build has that kind.
fn path<T: Real>(p: &GvfPath<T>) -> Result<Shape<T>, Fault> {
    // A kind whose feature is off has no arm here: it is unknown.
    Ok(match p.kind {
        #[cfg(feature = "line")]
        k if k == GvfPathKind::GvfPathLine as u32 => {
            Shape::Line(Line::new(v2(p.point), p.angle).map_err(in_path)?)
        }
        #[cfg(feature = "circle")]
        k if k == GvfPathKind::GvfPathCircle as u32 => {
            Shape::Circle(Circle::new(p.radius).map_err(in_path)?)
        }
        #[cfg(feature = "ellipse")]
        k if k == GvfPathKind::GvfPathEllipse as u32 => Shape::Ellipse(
            // The core names `a` or `b`; the caller's field is `semi_axes`.
            Ellipse::new(p.semi_axes[0], p.semi_axes[1])
                .map_err(|e| Fault::named(e, "semi_axes").within("path"))?,
        ),
        #[cfg(feature = "sinusoid")]
        k if k == GvfPathKind::GvfPathSinusoid as u32 => {
            Shape::Sinusoid(Sinusoid::new(p.amplitude, p.wavenumber, p.phase).map_err(in_path)?)
        }
        _ => return Err(Fault::new(GvfStatus::GvfStatusUnknownValue, "kind").within("path")),
    })
}

fn obstacle<T: Real>(o: &GvfObstacle<T>, i: usize) -> Result<Obstacle<T>, Fault> {
    let at = |e| Fault::core(e).at("obstacles", i);
    let circulation = match o.circulation {
        0 => Circulation::Ccw,
        1 => Circulation::Cw,
        2 => Circulation::Auto,
        // Without the feature it is unknown, as a path kind left out is.
        #[cfg(feature = "hybrid")]
        3 => Circulation::Hybrid,
        _ => {
            return Err(
                Fault::new(GvfStatus::GvfStatusUnknownValue, "circulation").at("obstacles", i)
            );
        }
    };
    let mut obstacle = Obstacle::new(v2(o.center), o.reactive_radius, o.repulsive_radius)
        .and_then(|ob| ob.with_velocity(v2(o.velocity)))
        .map_err(at)?
        .with_circulation(circulation);
    if o.own_gains != 0 {
        obstacle = obstacle.with_gains(o.k_o1, o.k_o2).map_err(at)?;
    }
    Ok(obstacle)
}

/// The validated configuration but for the obstacles (small: no obstacle list).
struct Parts<T> {
    path: LawPath<T>,
    target: TargetMotion<T>,
    gains: Gains<T>,
    blend: Blend<T>,
    direction: i8,
}

/// Validates the configuration but for the obstacles. Out of line, as `assemble` is: this one
/// reaches the float library (a line's `sin_cos`), that one holds the law-sized temporaries,
/// and the deepest stack is then the larger of the two, not their sum.
#[inline(never)]
fn parts<T: Scalar>(c: &GvfConfig<T>) -> Result<Parts<T>, Fault> {
    let path = Placed::new(path(&c.path)?, v2(c.path.offset), c.path.rotation)
        .map_err(|e| Fault::core(e).within("path"))?;
    let GvfTarget {
        position,
        velocity,
        heading,
        turn_rate,
    } = c.target;
    let target =
        TargetMotion::new(v2(position), v2(velocity), heading, turn_rate).map_err(Fault::core)?;
    let GvfGains {
        k_p1,
        k_p2,
        k_o1,
        k_o2,
    } = c.gains;
    let gains = Gains::new(k_p1, k_p2, k_o1, k_o2).map_err(|e| Fault::core(e).within("gains"))?;
    let GvfBlend { l_p, l_o } = c.blend;
    let blend = Blend::new(l_p, l_o).map_err(|e| Fault::core(e).within("blend"))?;
    let direction = i8::try_from(c.direction)
        .map_err(|_| Fault::new(GvfStatus::GvfStatusDirection, "direction"))?;
    Ok(Parts {
        path,
        target,
        gains,
        blend,
        direction,
    })
}

/// Validates the obstacles into the law's list and builds the law in `*dest`, the caller's
/// storage, without its options (`options`). Each error names the caller's field; on error
/// `*dest` may be partly written (the storage's tag still says it is no law).
#[inline(never)]
fn assemble<T: Scalar>(
    dest: &mut MaybeUninit<Built<T>>,
    c: &GvfConfig<T>,
    parts: &Parts<T>,
    obstacles: &[GvfObstacle<T>],
) -> Result<(), Fault> {
    if obstacles.len() > GVF_MAX_OBSTACLES {
        return Err(Fault::new(
            GvfStatus::GvfStatusTooManyObstacles,
            "n_obstacles",
        ));
    }
    let mut list = Obstacles {
        // A valid placeholder for the unused slots, never read (`as_ref` stops at `len`).
        items: [Obstacle::new(Vec2::zeros(), T::one() + T::one(), T::one()).map_err(Fault::core)?;
            GVF_MAX_OBSTACLES],
        len: obstacles.len(),
    };
    // In the last slots (see `Obstacles`).
    let first = GVF_MAX_OBSTACLES - obstacles.len();
    for (i, (slot, o)) in list.items.iter_mut().skip(first).zip(obstacles).enumerate() {
        *slot = obstacle(o, i)?;
    }
    let Parts {
        path,
        target,
        gains,
        blend,
        ..
    } = *parts;
    dest.write(Guidance::new(
        path,
        target,
        list,
        gains,
        blend,
        c.speed,
        v2(c.wind),
    ));
    Ok(())
}

/// The options of the law in `*dest` (written by `assemble`), each validated by the core and
/// left at the core's default when not given. Called after `assemble` has returned, so that
/// the law-sized copies of the two are never on the stack at once.
#[inline(never)]
fn options<T: Scalar>(
    dest: &mut MaybeUninit<Built<T>>,
    c: &GvfConfig<T>,
    direction: i8,
) -> Result<(), Fault> {
    if direction != 1 {
        set(dest, |g| g.with_direction(direction))?;
    }
    // 0 is "none" for these two, so their domain here is `>= 0`: a negative number is
    // `NEGATIVE`, not the core's `NOT_POSITIVE` (which would say 0 is refused too); an
    // infinite one is the core's `NON_FINITE`.
    for (value, name) in [(c.max_turn_rate, "max_turn_rate"), (c.epsilon, "epsilon")] {
        if value < T::zero() && value.is_finite() {
            return Err(Fault::new(GvfStatus::GvfStatusNegative, name));
        }
    }
    if c.max_turn_rate != T::zero() {
        set(dest, |g| g.with_max_turn_rate(c.max_turn_rate))?;
    }
    if c.epsilon != T::zero() {
        set(dest, |g| g.with_epsilon(c.epsilon))?;
    }
    // SAFETY: written by `assemble` (then by each `set`).
    match unsafe { dest.assume_init_ref() } {
        Ok(_) => Ok(()),
        Err(e) => Err(Fault::core(*e)),
    }
}

/// Applies one option of the core's builder (`with_*`) to the law in `*dest`, if it is one.
#[inline(never)]
fn set<T: Scalar>(
    dest: &mut MaybeUninit<Built<T>>,
    option: impl FnOnce(LawGuidance<T>) -> Built<T>,
) -> Result<(), Fault> {
    // SAFETY: `assemble` wrote `dest` before `options` calls `set`. The law has no drop glue (plain
    // numbers), so reading a copy out and writing another over it is sound.
    match unsafe { dest.assume_init_read() } {
        Ok(g) => {
            dest.write(option(g));
            Ok(())
        }
        Err(e) => Err(Fault::core(e)),
    }
}

/// Fills `storage` with the validated law, or marks it not initialised.
///
/// # Safety
/// `storage` is null or valid for writing one `GvfLawF32` (for `T = f32`) or `GvfLawF64`,
/// which holds a `Law<T>` (checked at compile time for both precisions).
pub(crate) unsafe fn init<T: Scalar>(
    storage: *mut u64,
    config: *const GvfConfig<T>,
    obstacles: *const GvfObstacle<T>,
    n_obstacles: usize,
) -> Result<(), Fault> {
    if storage.is_null() || !storage.is_aligned() {
        return Err(Fault::new(GvfStatus::GvfStatusBadPointer, "law"));
    }
    let law = storage.cast::<Law<T>>();
    // SAFETY: `storage` is non-null, aligned for `u64` (hence for `Law<T>`, asserted above)
    // and by contract valid for writing a `Law<T>`, a whole number of words. Zeroed first: a
    // failed init leaves storage that later calls refuse (tag 0), and the bytes the law's
    // fields leave between them are zeros the checksum covers.
    unsafe { core::ptr::write_bytes(storage, 0, size_of::<Law<T>>() / 8) };
    // SAFETY: null is refused by `as_ref`; otherwise the caller promises one readable,
    // initialised config (every bit pattern of its fields is a valid value).
    let config = unsafe { config.as_ref() }
        .filter(|_| config.is_aligned())
        .ok_or(Fault::new(GvfStatus::GvfStatusBadPointer, "config"))?;
    // SAFETY: as for `config`, for `n_obstacles` entries.
    let obstacles = unsafe { slice(obstacles, n_obstacles) }
        .ok_or(Fault::new(GvfStatus::GvfStatusBadPointer, "obstacles"))?;
    // SAFETY: the `built` field of the storage, valid for writes as above, which nothing else
    // accesses during the call; `MaybeUninit` (same layout) claims nothing of its bytes.
    let built = unsafe { &mut *(&raw mut (*law).built).cast::<MaybeUninit<_>>() };
    let parts = parts(config)?;
    assemble(built, config, &parts, obstacles)?;
    options(built, config, parts.direction)?;
    // SAFETY: as for the first write; `assemble` and `options` succeeded: the storage holds a
    // whole law, built `Ok`, every byte written (zeroed first).
    unsafe { seal::<T>(storage) };
    Ok(())
}

/// The paper's constants with everything else zero: gains of case 2 (`k_p1 = 0.1`, `k_p2 = 1`,
/// `k_o1 = 0.1`, `k_o2 = 1`), `l_p = 100`, `l_o = 1`, direction `+1`, no wind, no turn-rate
/// limit, the default epsilon. The caller still sets the path (its kind is 0, none), the
/// target and the speed.
pub(crate) fn config_default<T: Real>() -> GvfConfig<T> {
    let lit = gvf_core::math::lit::<T>;
    let z = T::zero();
    GvfConfig {
        path: GvfPath {
            kind: 0,
            radius: z,
            semi_axes: [z; 2],
            point: [z; 2],
            angle: z,
            amplitude: z,
            wavenumber: z,
            phase: z,
            offset: [z; 2],
            rotation: z,
        },
        direction: 1,
        target: GvfTarget {
            position: [z; 2],
            velocity: [z; 2],
            heading: z,
            turn_rate: z,
        },
        gains: GvfGains {
            k_p1: lit(0.1),
            k_p2: T::one(),
            k_o1: lit(0.1),
            k_o2: T::one(),
        },
        blend: GvfBlend {
            l_p: lit(100.0),
            l_o: T::one(),
        },
        speed: z,
        wind: [z; 2],
        max_turn_rate: z,
        epsilon: z,
    }
}
