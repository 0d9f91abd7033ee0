//! The two precisions of the ABI behind one trait, so that the tests and the bench write each
//! use of an entry point once, generic over `f32` and `f64`.

use core::mem::MaybeUninit;

use gvf_core::Real;
use gvf_ffi::{
    GvfConfig, GvfError, GvfEvaluation, GvfLawF32, GvfLawF64, GvfMode, GvfObstacle,
    GvfObstacleEval, GvfObstacleState, GvfRegion, GvfState, GvfStatus,
};

/// `gvf_*_init`.
pub type Init<T, L> = unsafe extern "C" fn(
    *mut L,
    *const GvfConfig<T>,
    *const GvfObstacle<T>,
    usize,
    *mut GvfError,
) -> GvfStatus;

/// `gvf_*_update_states`.
pub type UpdateStates<T, L> = unsafe extern "C" fn(
    *const L,
    T,
    *const GvfState<T>,
    *mut GvfObstacleState,
    usize,
    *mut u8,
    *mut GvfError,
) -> GvfStatus;

/// `gvf_*_verify`.
pub type Verify<L> = unsafe extern "C" fn(*const L, *mut GvfError) -> GvfStatus;

/// `gvf_*_evaluate`.
pub type Evaluate<T, L> = unsafe extern "C" fn(
    *const L,
    T,
    *const GvfState<T>,
    *const GvfObstacleState,
    usize,
    *mut GvfObstacleEval<T>,
    usize,
    *mut GvfEvaluation<T>,
    *mut GvfError,
) -> GvfStatus;

/// A scalar of the ABI with its law storage and entry points.
pub trait Abi: Real {
    /// `GvfLawF32` or `GvfLawF64`.
    type Law: Copy;
    /// `gvf_*_init`.
    const INIT: Init<Self, Self::Law>;
    /// `gvf_*_verify`.
    const VERIFY: Verify<Self::Law>;
    /// `gvf_*_update_states`.
    const UPDATE_STATES: UpdateStates<Self, Self::Law>;
    /// `gvf_*_evaluate`.
    const EVALUATE: Evaluate<Self, Self::Law>;
    /// `gvf_*_config_default`.
    fn config_default() -> GvfConfig<Self>;
    /// Zeroed law storage (what a C static is before init).
    fn zeroed() -> Self::Law;
    /// The words of law storage, to copy or change them as a C caller may.
    fn words(law: &mut Self::Law) -> &mut [u64];
    /// The words a law occupies, from word 0.
    fn law_words() -> usize;
    /// The words every call checks in a law of `n` obstacles (the seal's).
    fn checked_words(n: usize) -> Vec<usize>;

    /// `gvf_*_verify`: its status (the reported one).
    fn verify(law: &Self::Law) -> GvfStatus {
        let mut e = no_error();
        // SAFETY: pointers from live references.
        let status = unsafe { Self::VERIFY(law, &raw mut e) };
        assert_eq!(status, e.status, "the returned status is the reported one");
        status
    }

    /// `gvf_*_init` on fresh storage: the law, or the report (whose status is the returned one).
    fn init(
        config: &GvfConfig<Self>,
        obstacles: &[GvfObstacle<Self>],
    ) -> Result<Self::Law, GvfError> {
        let mut law = Self::zeroed();
        let mut e = no_error();
        // SAFETY: every pointer comes from a live reference or slice of the stated length.
        let status = unsafe {
            Self::INIT(
                &raw mut law,
                config,
                obstacles.as_ptr(),
                obstacles.len(),
                &raw mut e,
            )
        };
        assert_eq!(status, e.status, "the returned status is the reported one");
        if status == GvfStatus::GvfStatusOk {
            Ok(law)
        } else {
            Err(e)
        }
    }

    /// `gvf_*_evaluate` with per-obstacle output, or the report.
    fn evaluate(
        law: &Self::Law,
        t: Self,
        s: &GvfState<Self>,
        states: &[GvfObstacleState],
        parts: &mut [GvfObstacleEval<Self>],
    ) -> Result<GvfEvaluation<Self>, GvfError> {
        let mut out = MaybeUninit::<GvfEvaluation<Self>>::uninit();
        let mut e = no_error();
        // SAFETY: pointers from live references and slices of the stated lengths; `out` is
        // only written by the call.
        let status = unsafe {
            Self::EVALUATE(
                law,
                t,
                s,
                states.as_ptr(),
                states.len(),
                parts.as_mut_ptr(),
                parts.len(),
                out.as_mut_ptr(),
                &raw mut e,
            )
        };
        assert_eq!(status, e.status);
        if status == GvfStatus::GvfStatusOk {
            // SAFETY: on success the call wrote `out`.
            Ok(unsafe { out.assume_init() })
        } else {
            Err(e)
        }
    }

    /// `gvf_*_update_states`: its status.
    fn update_states_status(
        law: &Self::Law,
        t: Self,
        s: &GvfState<Self>,
        states: &mut [GvfObstacleState],
    ) -> GvfStatus {
        // SAFETY: pointers from live references; `states.len()` entries.
        unsafe {
            Self::UPDATE_STATES(
                law,
                t,
                s,
                states.as_mut_ptr(),
                states.len(),
                core::ptr::null_mut(),
                core::ptr::null_mut(),
            )
        }
    }

    /// `gvf_*_update_states`, asserting success: whether a `hybrid` obstacle switched.
    fn update_states(
        law: &Self::Law,
        t: Self,
        s: &GvfState<Self>,
        states: &mut [GvfObstacleState],
    ) -> bool {
        let mut switched = 7u8;
        // SAFETY: pointers from live references; `states.len()` entries.
        let status = unsafe {
            Self::UPDATE_STATES(
                law,
                t,
                s,
                states.as_mut_ptr(),
                states.len(),
                &raw mut switched,
                core::ptr::null_mut(),
            )
        };
        assert_eq!(status, GvfStatus::GvfStatusOk);
        assert!(switched <= 1, "switched is written as 0 or 1");
        switched == 1
    }
}

/// `Abi` for one precision: scalar, law storage, its size in words, then the entry points.
macro_rules! abi {
    ($t:ty, $law:ident, $words:ident, $init:ident, $verify:ident, $update:ident, $evaluate:ident,
     $default:ident, $law_words:ident, $checked:ident) => {
        impl Abi for $t {
            type Law = $law;
            const INIT: Init<Self, Self::Law> = gvf_ffi::$init;
            const VERIFY: Verify<Self::Law> = gvf_ffi::$verify;
            const UPDATE_STATES: UpdateStates<Self, Self::Law> = gvf_ffi::$update;
            const EVALUATE: Evaluate<Self, Self::Law> = gvf_ffi::$evaluate;
            fn config_default() -> GvfConfig<Self> {
                gvf_ffi::$default()
            }
            fn zeroed() -> Self::Law {
                $law {
                    opaque: [0; gvf_ffi::$words],
                }
            }
            fn words(law: &mut Self::Law) -> &mut [u64] {
                &mut law.opaque
            }
            fn law_words() -> usize {
                gvf_ffi::law::$law_words()
            }
            fn checked_words(n: usize) -> Vec<usize> {
                gvf_ffi::law::$checked(n).collect()
            }
        }
    };
}

abi!(
    f32,
    GvfLawF32,
    GVF_LAW_F32_WORDS,
    gvf_f32_init,
    gvf_f32_verify,
    gvf_f32_update_states,
    gvf_f32_evaluate,
    gvf_f32_config_default,
    law_words_f32,
    checked_words_f32
);
abi!(
    f64,
    GvfLawF64,
    GVF_LAW_F64_WORDS,
    gvf_f64_init,
    gvf_f64_verify,
    gvf_f64_update_states,
    gvf_f64_evaluate,
    gvf_f64_config_default,
    law_words_f64,
    checked_words_f64
);

/// A report with values no call writes, to see what a call wrote.
pub fn no_error() -> GvfError {
    GvfError {
        status: GvfStatus::GvfStatusOther,
        obstacle: 7,
        parameter: [0; gvf_ffi::GVF_PARAMETER_LEN],
    }
}

/// An obstacle part with zeros, to be written by an evaluation.
pub fn part<T: Real>() -> GvfObstacleEval<T> {
    GvfObstacleEval {
        phi_o: T::zero(),
        s_p: T::zero(),
        r_od: T::zero(),
        sign: T::zero(),
        m_od: [T::zero(); 2],
        region: GvfRegion::GvfRegionSafe,
        mode: GvfMode::GvfModeBlend,
    }
}
