//! Coordination on a closed path for firmware (`gvf_core::coordination`, `docs/cooperative.md`,
//! "Coordination"): at each tick a vehicle computes its phase on the circle or ellipse, takes
//! its neighbours' phases (as received) and the leads it wants them to keep, and flies its path
//! resized by the correction: a circle of radius `r + u`, an ellipse of semi-axes
//! `(a, b) (r̄ + u) / r̄`, `r̄ = √(a b)` (re-`init` the law with it, or keep two storages). The
//! same law as the simulator's, the formula in one place.
//!
//! ```text
//! double phases[3], leads[3];                       // neighbours' phases, wanted leads (rad)
//! double own = gvf_f64_coordination_phase(x - xc, y - yc, 1);   // in the path's axes
//! gvf_f64_coordination_correction(2.0, 1.5, own, phases, leads, 3, &u, &err);
//! config.path.radius = 6.0 + u;                     // then gvf_f64_init(&law, &config, ...)
//! ```

use gvf_core::Real;
use gvf_core::Vec2;
use gvf_core::coordination::{Coordination, phase};

use crate::status::{Fault, GvfError, GvfStatus, finish};

/// The coordination entry points of one precision: scalar `$t`, then the names.
macro_rules! coordination {
    ($t:ty, $phase:ident, $correction:ident) => {
        /// The phase `sigma = s atan2(y, x)` (rad, in `(-pi, pi]` times `s`) of a vehicle at
        /// `(x, y)` (m) in the path's own axes about its centre (for a circle, the position
        /// minus the centre), travelled in direction `direction` (`+1` counter-clockwise, `-1`
        /// clockwise; `dcf`'s polar angle `theta` is `s sigma`). NaN for a non-finite input.
        #[unsafe(no_mangle)]
        pub extern "C" fn $phase(x: $t, y: $t, direction: i32) -> $t {
            let s: $t = if direction < 0 { -1.0 } else { 1.0 };
            phase(&Vec2::new(x, y), s)
        }

        /// The correction `u = sat_U(k sum_j wrap(sigma_i - sigma_j + lead_j))` (m) of the
        /// path's mean radius for a vehicle of phase `own` (rad) and its `n` neighbours: their
        /// phases `phases[j]` (rad) and how far each should lead it along the direction of
        /// travel, `leads[j]` (rad; `psi_j - psi_i` for places `psi`). `gain` is `k` (m/rad,
        /// `> 0`), `max_correction` is `U` (m, `> 0`; keep it below the path's mean radius).
        /// Writes `*correction` (0 without neighbours, and 0 when a phase is not finite).
        /// Paparazzi's `dcf` with `s_p = -s`, saturated (`docs/cooperative.md`).
        ///
        /// # Safety
        /// Each non-null pointer points to valid memory of its type: `phases` and `leads` `n`
        /// readable scalars each (either may be null when `n` is 0), `correction` writable,
        /// `error` writable.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $correction(
            gain: $t,
            max_correction: $t,
            own: $t,
            phases: *const $t,
            leads: *const $t,
            n: usize,
            correction: *mut $t,
            error: *mut GvfError,
        ) -> GvfStatus {
            // SAFETY: the caller's contract above is the one `correction_at` and `finish`
            // need.
            unsafe {
                finish(
                    correction_at(gain, max_correction, own, phases, leads, n, correction),
                    error,
                )
            }
        }
    };
}

coordination!(
    f32,
    gvf_f32_coordination_phase,
    gvf_f32_coordination_correction
);
coordination!(
    f64,
    gvf_f64_coordination_phase,
    gvf_f64_coordination_correction
);

/// `n` readable scalars at `p` (none when `n` is 0), or the refusal naming `name`.
///
/// # Safety
/// `p` null, or `n` readable scalars.
unsafe fn scalars<'a, T>(p: *const T, n: usize, name: &'static str) -> Result<&'a [T], Fault> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() || !p.is_aligned() {
        return Err(Fault::new(GvfStatus::GvfStatusBadPointer, name));
    }
    // SAFETY: non-null and aligned; the caller promises `n` readable scalars.
    Ok(unsafe { core::slice::from_raw_parts(p, n) })
}

/// # Safety
/// `phases`, `leads` null or `n` readable scalars each; `correction` null or writable.
unsafe fn correction_at<T: Real>(
    gain: T,
    max_correction: T,
    own: T,
    phases: *const T,
    leads: *const T,
    n: usize,
    correction: *mut T,
) -> Result<(), Fault> {
    let law = Coordination::new(gain, max_correction).map_err(Fault::core)?;
    // SAFETY: the caller's contract.
    let (phases, leads) = unsafe { (scalars(phases, n, "phases")?, scalars(leads, n, "leads")?) };
    if correction.is_null() || !correction.is_aligned() {
        return Err(Fault::new(GvfStatus::GvfStatusBadPointer, "correction"));
    }
    let u = law.correction(own, phases.iter().copied().zip(leads.iter().copied()));
    // SAFETY: non-null and aligned, writable by the caller's contract.
    unsafe { correction.write(u) };
    Ok(())
}
