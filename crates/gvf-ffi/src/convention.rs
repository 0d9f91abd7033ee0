//! Autopilot conventions: NED and ENU frames, course clockwise from north, and Paparazzi's
//! `gvf` parameters (`gvf_trajectory.p`, `ke`, `kn`, `s`), mapped onto the law's own (x east,
//! y north, angles counter-clockwise from east). The table is in `docs/c-abi.md`.
//!
//! Paparazzi's fields, from its `gvf_line`, `gvf_ellipse` and `gvf_sin` (positions ENU, `α` in
//! rad), as the law's:
//!
//! ```text
//! line     p = {a, b, α}:  φ = −(x−a) cos α + (y−b) sin α  = our Line(point {a, b}, angle π/2 − α)
//! ellipse  p = {x0, y0, a, b, α}:  (x_e, y_e) = R(α)(η − η0),  φ = x_e²/a² + y_e²/b² − 1
//!          = our Ellipse {a, b} placed at offset {x0, y0}, rotation −α, divided by a b
//! sinusoid p = {a, b, α, w, off, A}:  x_s = (x−a) sin α − (y−b) cos α,
//!          y_s = −(x−a) cos α − (y−b) sin α,  φ = y_s − A sin(w x_s + off)
//!          = −(our Sinusoid placed at offset {a, b}, rotation α − π/2)
//! ```
//!
//! Paparazzi's tangent is `s (n_y, −n_x) = −s E n`, ours `s E n`, so `s` flips where `φ` keeps
//! its sign (line, ellipse) and stays where `φ` changes sign (sinusoid). Its convergence term
//! `ke e n` (with `ke` scaled by 0.01 for line and sinusoid in Paparazzi's calls) becomes
//! `k_p1 = 0.01 ke` (line, sinusoid) and `k_p1 = ke / (a b)` (ellipse: `φ` is scaled by `a b`);
//! `kn` is `k_p2`; Paparazzi's `omega` is our rate (counter-clockwise positive in ENU).

use core::f64::consts::{FRAC_PI_2, PI};

use gvf_core::Real;
use gvf_core::math::lit;

use crate::status::{Fault, GvfError, GvfStatus, finish};
use crate::types::{GvfConfig, GvfPathKind, GvfState};

fn heading_from_course<T: Real>(course: T) -> T {
    lit::<T>(FRAC_PI_2) - course
}

/// The convention helpers of one precision: scalar `$t`, then the names.
macro_rules! conventions {
    ($t:ty, $heading_from_course:ident, $course_rate:ident, $state_from_ned:ident,
     $state_from_enu:ident, $paparazzi:ident) => {
        /// The heading `psi` (rad, counter-clockwise from east) of a course `chi` (rad,
        /// clockwise from north): `psi = pi/2 - chi`. Not wrapped (the law only takes its sine
        /// and cosine).
        #[unsafe(no_mangle)]
        pub extern "C" fn $heading_from_course(course: $t) -> $t {
            heading_from_course(course)
        }

        /// The course rate `chi_dot` (rad/s, clockwise positive, as NED yaw rates are) of a
        /// commanded rate `r` (counter-clockwise positive): `chi_dot = -r`.
        #[unsafe(no_mangle)]
        pub extern "C" fn $course_rate(rate: $t) -> $t {
            -rate
        }

        /// The state of a vehicle at `north`, `east` (m, NED) with course `course` (rad,
        /// clockwise from north): position `{east, north}`, heading `pi/2 - course`.
        #[unsafe(no_mangle)]
        pub extern "C" fn $state_from_ned(north: $t, east: $t, course: $t) -> GvfState<$t> {
            GvfState {
                position: [east, north],
                heading: heading_from_course(course),
            }
        }

        /// The state of a vehicle at `east`, `north` (m, ENU, as Paparazzi's
        /// `stateGetPositionEnu_f`) with course `course` (rad, clockwise from north): heading
        /// `pi/2 - course`.
        #[unsafe(no_mangle)]
        pub extern "C" fn $state_from_enu(east: $t, north: $t, course: $t) -> GvfState<$t> {
            $state_from_ned(north, east, course)
        }

        /// Sets `config->path`, `config->gains.k_p1`, `config->gains.k_p2` and
        /// `config->direction` from Paparazzi's `gvf` parameters, so that the law flies
        /// Paparazzi's field: `kind` is `GVF_PATH_LINE` (`p = {a, b, heading}`),
        /// `GVF_PATH_ELLIPSE` (`p = {x, y, a, b, alpha}`; a circle is `a = b`) or
        /// `GVF_PATH_SINUSOID` (`p = {a, b, alpha, w, off, A}`), exactly as in Paparazzi's
        /// `gvf_trajectory.p` (ENU, m, rad); `ke`, `kn` and `s` are Paparazzi's gains and
        /// direction. The other fields of `config` are left as they are; `gvf_*_init`
        /// validates the result. The mapping is tabulated in `docs/c-abi.md`.
        ///
        /// # Safety
        /// Each non-null pointer points to valid memory of its type: `config` writable, the
        /// `n_p` entries of `p` readable, `error` writable.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $paparazzi(
            config: *mut GvfConfig<$t>,
            kind: u32,
            p: *const $t,
            n_p: usize,
            ke: $t,
            kn: $t,
            s: i32,
            error: *mut GvfError,
        ) -> GvfStatus {
            // SAFETY: the caller's contract above is the one `paparazzi_at` and `finish` need.
            unsafe { finish(paparazzi_at(config, kind, p, n_p, ke, kn, s), error) }
        }
    };
}

conventions!(
    f32,
    gvf_f32_heading_from_course,
    gvf_f32_course_rate,
    gvf_f32_state_from_ned,
    gvf_f32_state_from_enu,
    gvf_f32_paparazzi
);
conventions!(
    f64,
    gvf_f64_heading_from_course,
    gvf_f64_course_rate,
    gvf_f64_state_from_ned,
    gvf_f64_state_from_enu,
    gvf_f64_paparazzi
);

/// Sets `config`'s path, `k_p1`, `k_p2` and direction from Paparazzi's parameters.
fn paparazzi<T: Real>(
    config: &mut GvfConfig<T>,
    kind: u32,
    p: &[T],
    ke: T,
    kn: T,
    s: i32,
) -> Result<(), Fault> {
    let need = match kind {
        k if k == GvfPathKind::GvfPathLine as u32 => 3,
        k if k == GvfPathKind::GvfPathEllipse as u32 => 5,
        k if k == GvfPathKind::GvfPathSinusoid as u32 => 6,
        // Paparazzi's circle is its ellipse with a = b.
        _ => return Err(Fault::new(GvfStatus::GvfStatusUnknownValue, "kind")),
    };
    if p.len() < need {
        return Err(Fault::new(GvfStatus::GvfStatusTooShort, "n_p"));
    }
    if s != 1 && s != -1 {
        return Err(Fault::new(GvfStatus::GvfStatusDirection, "s"));
    }
    // Paparazzi takes these (`kn = 0` drops the heading term, `ke < 0` drives away from the
    // path); the law does not, and says so in Paparazzi's names rather than in `gains.*`.
    if ke < T::zero() && ke.is_finite() {
        return Err(Fault::new(GvfStatus::GvfStatusNegative, "ke"));
    }
    if kn <= T::zero() && kn.is_finite() {
        return Err(Fault::new(GvfStatus::GvfStatusNotPositive, "kn"));
    }
    let path = &mut config.path;
    let hundredth = lit::<T>(0.01);
    path.kind = kind;
    match need {
        3 => {
            path.point = [p[0], p[1]];
            path.angle = lit::<T>(FRAC_PI_2) - p[2];
            path.offset = [T::zero(); 2];
            path.rotation = T::zero();
            config.gains.k_p1 = hundredth * ke;
            config.direction = -s;
        }
        5 => {
            path.offset = [p[0], p[1]];
            path.semi_axes = [p[2], p[3]];
            path.rotation = -p[4];
            config.gains.k_p1 = ke / (p[2] * p[3]);
            config.direction = -s;
        }
        _ => {
            let (alpha, w, off, a) = (p[2], p[3], p[4], p[5]);
            path.offset = [p[0], p[1]];
            path.rotation = alpha - lit(FRAC_PI_2);
            // Ours is y − A' sin(k x + ϕ) = −(Paparazzi's), with A' ≥ 0 and k ≥ 0, so
            // −A' sin(k x + ϕ) = A sin(w x + off): for A ≥ 0, k = w, ϕ = off + π when w ≥ 0,
            // and k = −w, ϕ = −off when w < 0 (sin(w x + off) = −sin(k x − off)).
            let (k, phase) = if w < T::zero() {
                (-w, -off)
            } else {
                (w, off + lit(PI))
            };
            // A negative amplitude is the positive one half a period later.
            path.amplitude = a.abs();
            path.wavenumber = k;
            path.phase = if a < T::zero() {
                phase + lit(PI)
            } else {
                phase
            };
            config.gains.k_p1 = hundredth * ke;
            config.direction = s;
        }
    }
    config.gains.k_p2 = kn;
    Ok(())
}

/// # Safety
/// `config` null or one writable config; `p` null or `n_p` readable scalars.
unsafe fn paparazzi_at<T: Real>(
    config: *mut GvfConfig<T>,
    kind: u32,
    p: *const T,
    n_p: usize,
    ke: T,
    kn: T,
    s: i32,
) -> Result<(), Fault> {
    if p.is_null() || !p.is_aligned() {
        return Err(Fault::new(GvfStatus::GvfStatusBadPointer, "p"));
    }
    // SAFETY: non-null and aligned; the caller promises `n_p` readable scalars.
    let p = unsafe { core::slice::from_raw_parts(p, n_p) };
    // The raw pointer's alignment, before any reference exists: a reference is aligned by
    // definition, so asking one would always answer yes.
    if !config.is_aligned() {
        return Err(Fault::new(GvfStatus::GvfStatusBadPointer, "config"));
    }
    // SAFETY: aligned, and null is refused; otherwise one writable, initialised config that
    // nothing else accesses during the call.
    let config =
        unsafe { config.as_mut() }.ok_or(Fault::new(GvfStatus::GvfStatusBadPointer, "config"))?;
    paparazzi(config, kind, p, ke, kn, s)
}
