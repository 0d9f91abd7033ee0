//! The entry points of the law: each written once in `entry_points!` and stamped out for `float`
//! (`gvf_f32_*`) and `double` (`gvf_f64_*`), a thin shell over the generic code in `crate::law`.
//!
//! Every function that can refuse returns a `GvfStatus` and, when `error` is not `NULL`, writes
//! the status and the offending parameter's name into `*error`. Pointers are checked for null
//! and alignment; array lengths are the caller's word (the ABI cannot see an array's end).

use crate::law::{self, GvfLawF32, GvfLawF64};
use crate::status::{GvfError, GvfStatus, finish};
use crate::types::{
    GvfConfig, GvfEvaluation, GvfObstacle, GvfObstacleEval, GvfObstacleState, GvfState,
};

/// The entry points of one precision: scalar `$t`, law storage `$law`, then the names.
macro_rules! entry_points {
    (
        $t:ty,
        $law:ty,
        $init:ident,
        $verify:ident,
        $update_states:ident,
        $evaluate:ident,
        $config_default:ident
    ) => {
        /// Validates `config` and the `n_obstacles` obstacles at `obstacles` (which may be
        /// `NULL` when `n_obstacles` is 0) and builds the law in `*law`, once, before the
        /// control loop. The law copies them: the arrays may be reused afterwards.
        ///
        /// On failure `*law` is marked not initialised and every other call refuses it with
        /// `GVF_STATUS_NOT_INITIALISED`.
        ///
        /// # Safety
        /// Each non-null pointer points to valid memory of its type: `law` writable, `config`
        /// and the `n_obstacles` entries of `obstacles` readable, `error` writable.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $init(
            law: *mut $law,
            config: *const GvfConfig<$t>,
            obstacles: *const GvfObstacle<$t>,
            n_obstacles: usize,
            error: *mut GvfError,
        ) -> GvfStatus {
            // SAFETY: the caller's contract above is the one `init` and `finish` need.
            unsafe {
                finish(
                    law::build::init(law.cast(), config, obstacles, n_obstacles),
                    error,
                )
            }
        }

        /// Checks every word of `*law` against the checksum its init wrote: `GVF_STATUS_OK`
        /// when it is, word for word, a law init of this precision wrote (or a byte copy of
        /// one), `GVF_STATUS_BAD_STORAGE` when any word differs, `GVF_STATUS_NOT_INITIALISED`
        /// when it has no init's tag. Each `gvf_*_evaluate` and `gvf_*_update_states` checks
        /// only the words that say what the others are (the header, the kinds, the counts and
        /// options, the last word): call this after copying a law into place (from a link,
        /// flash, another task) and at boot, to catch a changed number too.
        ///
        /// # Safety
        /// Each non-null pointer points to valid memory of its type: `law` readable, `error`
        /// writable.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $verify(law: *const $law, error: *mut GvfError) -> GvfStatus {
            // SAFETY: the caller's contract above is the one `verify` and `finish` need.
            unsafe { finish(law::verify::<$t>(law.cast()), error) }
        }

        /// At a step boundary, before `gvf_*_evaluate`: for each `auto` obstacle, latches the
        /// circulation sign on entering its reactive area and releases it once outside; for
        /// each `hybrid` obstacle, also switches its mode (docs/hybrid-avoidance.md); other
        /// obstacles' states are reset to free. `states` has at least as many entries as the
        /// law has obstacles (zero-initialised before the first call) and belongs to the
        /// caller. `*switched` (when `switched` is not `NULL`) is set to 1 when a `hybrid`
        /// obstacle switched mode or sign, else 0.
        ///
        /// Call it once per control step, not at the stages of an integrator: a sign held
        /// through a step is what keeps the avoidance field continuous.
        ///
        /// # Safety
        /// Each non-null pointer points to valid memory of its type: `law` initialised by
        /// `gvf_*_init` of the same precision (or a byte copy of one), `state` readable, the
        /// `n_states` entries of `states` writable, `switched` and `error` writable.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $update_states(
            law: *const $law,
            t: $t,
            state: *const GvfState<$t>,
            states: *mut GvfObstacleState,
            n_states: usize,
            switched: *mut u8,
            error: *mut GvfError,
        ) -> GvfStatus {
            // SAFETY: the caller's contract above is the one `update_states` and `finish` need.
            unsafe {
                finish(
                    law::update_states(law.cast(), t, state, states, n_states, switched),
                    error,
                )
            }
        }

        /// Evaluates the composite law at time `t` (s) and state `*state` with the obstacles'
        /// states `states` (read only), writing the evaluation into `*out` and obstacle `i`'s
        /// part into `obstacle_out[i]` for `i < min(n_out, number of obstacles)`
        /// (`obstacle_out` may be `NULL` with `n_out` 0). `out->rate` is the commanded turn
        /// rate, rad/s, counter-clockwise positive. The law was validated by init: this call
        /// checks only the pointers, the lengths, and that `t`, the state and the obstacle
        /// states hold values (finite numbers, known enumerations).
        ///
        /// With `W_p = prod_i S_p,i` and the active obstacles sharing `1 - W_p` in proportion
        /// to their `S_o,i`: `r_d = W_p r_pd + (1 - W_p) sum S_o,i r_od,i / sum S_o,i` ((27)
        /// with one active obstacle), `rate = clamp(r_d, +-max_turn_rate)`.
        ///
        /// # Safety
        /// Each non-null pointer points to valid memory of its type: `law` initialised by
        /// `gvf_*_init` of the same precision (or a byte copy of one), `state` and the
        /// `n_states` entries of `states` readable, the `n_out` entries of `obstacle_out`,
        /// `out` and `error` writable.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $evaluate(
            law: *const $law,
            t: $t,
            state: *const GvfState<$t>,
            states: *const GvfObstacleState,
            n_states: usize,
            obstacle_out: *mut GvfObstacleEval<$t>,
            n_out: usize,
            out: *mut GvfEvaluation<$t>,
            error: *mut GvfError,
        ) -> GvfStatus {
            // SAFETY: the caller's contract above is the one `evaluate` and `finish` need.
            unsafe {
                finish(
                    law::evaluate(
                        law.cast(),
                        t,
                        state,
                        states,
                        n_states,
                        obstacle_out,
                        n_out,
                        out,
                    ),
                    error,
                )
            }
        }

        /// A configuration with the paper's constants (case-2 gains `k_p1 = 0.1, k_p2 = 1,
        /// k_o1 = 0.1, k_o2 = 1`; `l_p = 100, l_o = 1`; direction +1) and everything else
        /// zero: set the path (its kind is 0, which init refuses), the target and the speed.
        #[unsafe(no_mangle)]
        pub extern "C" fn $config_default() -> GvfConfig<$t> {
            law::build::config_default()
        }
    };
}

entry_points!(
    f32,
    GvfLawF32,
    gvf_f32_init,
    gvf_f32_verify,
    gvf_f32_update_states,
    gvf_f32_evaluate,
    gvf_f32_config_default
);
entry_points!(
    f64,
    GvfLawF64,
    gvf_f64_init,
    gvf_f64_verify,
    gvf_f64_update_states,
    gvf_f64_evaluate,
    gvf_f64_config_default
);
