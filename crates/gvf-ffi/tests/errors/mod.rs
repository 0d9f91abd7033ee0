//! Bad parameters through the C ABI: the documented status and the caller's field name, and no
//! undefined behaviour (null pointers, short arrays, unknown enum values, storage never
//! initialised).

use core::ptr;

use gvf_ffi::{
    GVF_MAX_OBSTACLES, GvfCirculation, GvfLawF64, GvfObstacleState, GvfPathKind, GvfState,
    GvfStatus, gvf_f32_evaluate, gvf_f64_evaluate, gvf_f64_init, gvf_f64_update_states,
    gvf_status_message,
};

use crate::common::{Abi, case2_config, case2_obstacles, no_error, parameter, part};

const CCW: u32 = GvfCirculation::GvfCirculationCcw as u32;
const AUTO: u32 = GvfCirculation::GvfCirculationAuto as u32;

/// The status and parameter name `init` reports.
fn refusal(
    config: &gvf_ffi::GvfConfig<f64>,
    obstacles: &[gvf_ffi::GvfObstacle<f64>],
) -> (GvfStatus, String, i32) {
    let e = f64::init(config, obstacles).expect_err("init must refuse");
    (e.status, parameter(&e), e.obstacle)
}

#[test]
fn nan_speed_is_named() {
    let mut c = case2_config::<f64>();
    c.speed = f64::NAN;
    let r = refusal(&c, &case2_obstacles::<f64>([CCW, CCW]));
    assert_eq!(r, (GvfStatus::GvfStatusNonFinite, "speed".into(), -1));
}

#[test]
fn nan_in_each_struct_is_named_with_its_struct() {
    let obstacles = case2_obstacles::<f64>([CCW, CCW]);
    let cases: [(fn(&mut gvf_ffi::GvfConfig<f64>), &str); 6] = [
        (|c| c.path.radius = f64::NAN, "path.radius"),
        (|c| c.path.offset[1] = f64::INFINITY, "path.offset"),
        (|c| c.target.velocity[0] = f64::NAN, "target.velocity"),
        (|c| c.gains.k_p2 = f64::NAN, "gains.k_p2"),
        (|c| c.blend.l_o = f64::NAN, "blend.l_o"),
        (|c| c.wind[0] = f64::NAN, "wind"),
    ];
    for (set, name) in cases {
        let mut c = case2_config::<f64>();
        set(&mut c);
        assert_eq!(
            refusal(&c, &obstacles),
            (GvfStatus::GvfStatusNonFinite, name.to_string(), -1)
        );
    }
    let mut o = obstacles;
    o[1].center[0] = f64::NAN;
    assert_eq!(
        refusal(&case2_config::<f64>(), &o),
        (
            GvfStatus::GvfStatusNonFinite,
            "obstacles[1].center".into(),
            1
        )
    );
}

#[test]
fn slower_than_the_target_or_an_obstacle() {
    let mut c = case2_config::<f64>();
    c.target.velocity = [1.0, 0.0];
    assert_eq!(
        refusal(&c, &case2_obstacles::<f64>([CCW, CCW])),
        (GvfStatus::GvfStatusSlowerThanTarget, "speed".into(), -1)
    );
    let mut o = case2_obstacles::<f64>([CCW, CCW]);
    o[0].velocity = [0.0, -1.5];
    assert_eq!(
        refusal(&case2_config::<f64>(), &o).0,
        GvfStatus::GvfStatusSlowerThanObstacle
    );
}

#[test]
fn radii_order_names_the_obstacle() {
    let mut o = case2_obstacles::<f64>([CCW, CCW]);
    o[1].repulsive_radius = 6.0;
    assert_eq!(
        refusal(&case2_config::<f64>(), &o),
        (
            GvfStatus::GvfStatusRadiiOrder,
            "obstacles[1].repulsive_radius".into(),
            1
        )
    );
    // The same in float.
    let mut o32 = case2_obstacles::<f32>([CCW, CCW]);
    o32[0].repulsive_radius = 9.0;
    let e = f32::init(&case2_config::<f32>(), &o32).unwrap_err();
    assert_eq!(e.status, GvfStatus::GvfStatusRadiiOrder);
    assert_eq!(parameter(&e), "obstacles[0].repulsive_radius");
}

#[test]
fn own_gains_are_validated_only_when_used() {
    let mut o = case2_obstacles::<f64>([CCW, CCW]);
    o[0].k_o2 = -1.0;
    assert!(
        f64::init(&case2_config::<f64>(), &o).is_ok(),
        "own_gains = 0"
    );
    o[0].own_gains = 1;
    assert_eq!(
        refusal(&case2_config::<f64>(), &o),
        (
            GvfStatus::GvfStatusNotPositive,
            "obstacles[0].k_o2".into(),
            0
        )
    );
}

/// A library built without the feature `hybrid` refuses the hybrid circulation as unknown
/// (`cargo test -p gvf-ffi --no-default-features --features std,circle,line --test lib
/// hybrid` checks that half).
#[test]
fn hybrid_left_out_of_the_build_is_unknown() {
    let o = case2_obstacles::<f64>([CCW, GvfCirculation::GvfCirculationHybrid as u32]);
    let result = f64::init(&case2_config::<f64>(), &o)
        .map(|_| ())
        .map_err(|e| (e.status, parameter(&e), e.obstacle));
    if cfg!(feature = "hybrid") {
        assert_eq!(result, Ok(()), "hybrid is built but was refused");
    } else {
        let unknown = (
            GvfStatus::GvfStatusUnknownValue,
            "obstacles[1].circulation".to_string(),
            1,
        );
        assert_eq!(result, Err(unknown), "hybrid is not built but was accepted");
    }
}

#[test]
fn enum_fields_with_unknown_values_are_refused() {
    // A zero-initialised configuration has no path kind.
    let mut c = case2_config::<f64>();
    c.path.kind = 0;
    assert_eq!(
        refusal(&c, &[]),
        (GvfStatus::GvfStatusUnknownValue, "path.kind".into(), -1)
    );
    c.path.kind = 99;
    assert_eq!(refusal(&c, &[]).0, GvfStatus::GvfStatusUnknownValue);
    let mut o = case2_obstacles::<f64>([CCW, 4]);
    assert_eq!(
        refusal(&case2_config::<f64>(), &o),
        (
            GvfStatus::GvfStatusUnknownValue,
            "obstacles[1].circulation".into(),
            1
        )
    );
    o[1].circulation = AUTO;
    let law = f64::init(&case2_config::<f64>(), &o).unwrap();
    let s = GvfState {
        position: [30.0, 25.0],
        heading: 0.0,
    };
    let states = [
        GvfObstacleState::default(),
        GvfObstacleState {
            latch: 4,
            ..Default::default()
        },
    ];
    let e = f64::evaluate(&law, 0.0, &s, &states, &mut []).unwrap_err();
    assert_eq!(e.status, GvfStatus::GvfStatusUnknownValue);
    assert_eq!(parameter(&e), "states[1].latch");
    assert_eq!(e.obstacle, 1);
    // A hybrid state with values no encounter has.
    let hybrid = |mode: u8, sign: i8, octant: u8| GvfObstacleState {
        latch: 3,
        mode,
        sign,
        octant,
        winding: -3,
    };
    for (bad, name) in [
        (hybrid(2, 1, 0), "states[0].mode"),
        (hybrid(1, 0, 0), "states[0].sign"),
        (hybrid(0, -1, 8), "states[0].octant"),
    ] {
        let e =
            f64::evaluate(&law, 0.0, &s, &[bad, GvfObstacleState::default()], &mut []).unwrap_err();
        assert_eq!(
            (e.status, parameter(&e).as_str()),
            (GvfStatus::GvfStatusUnknownValue, name)
        );
    }
    assert!(
        f64::evaluate(
            &law,
            0.0,
            &s,
            &[hybrid(1, -1, 7), GvfObstacleState::default()],
            &mut []
        )
        .is_ok()
    );
}

/// Each path kind is a cargo feature: a kind built in is flown, one left out is refused as
/// unknown (`cargo test -p gvf-ffi --no-default-features --features std,circle,line --test lib
/// path_kinds` checks the second half).
#[test]
fn path_kinds_left_out_of_the_build_are_unknown() {
    let kinds = [
        (GvfPathKind::GvfPathLine, cfg!(feature = "line")),
        (GvfPathKind::GvfPathCircle, cfg!(feature = "circle")),
        (GvfPathKind::GvfPathEllipse, cfg!(feature = "ellipse")),
        (GvfPathKind::GvfPathSinusoid, cfg!(feature = "sinusoid")),
    ];
    for (kind, built) in kinds {
        let mut c = case2_config::<f64>();
        c.path.kind = kind as u32;
        c.path.semi_axes = [6.0, 4.0];
        c.path.amplitude = 2.0;
        c.path.wavenumber = 0.1;
        match f64::init(&c, &[]) {
            Ok(_) => assert!(built, "{kind:?} is not built but was accepted"),
            Err(e) => {
                assert!(
                    !built,
                    "{kind:?} is built but was refused: {}",
                    parameter(&e)
                );
                assert_eq!(
                    (e.status, parameter(&e).as_str()),
                    (GvfStatus::GvfStatusUnknownValue, "path.kind")
                );
            }
        }
    }
}

#[test]
fn direction_other_than_plus_or_minus_one() {
    for d in [0, 2, -2, 1000] {
        let mut c = case2_config::<f64>();
        c.direction = d;
        assert_eq!(
            refusal(&c, &[]),
            (GvfStatus::GvfStatusDirection, "direction".into(), -1)
        );
    }
}

/// `max_turn_rate` and `epsilon`: 0 is none (the default), so any negative number is
/// `NEGATIVE` (not `NOT_POSITIVE`), an infinite one `NON_FINITE`, in both precisions.
#[test]
fn turn_rate_limit_and_epsilon_zero_is_none_negative_is_negative() {
    fn check<T: Abi + From<f32>>(set: fn(&mut gvf_ffi::GvfConfig<T>, T), name: &str) {
        let mut c = case2_config::<T>();
        for v in [
            -1e-30_f32,
            -1e-3,
            -0.5,
            -1.0,
            -1e30,
            -f32::MIN_POSITIVE,
            -0.0,
        ] {
            set(&mut c, T::from(v));
            match T::init(&c, &[]) {
                // -0.0 is 0: none.
                Ok(_) => assert!(v == 0.0, "{name} = {v} accepted"),
                Err(e) => assert_eq!(
                    (e.status, parameter(&e)),
                    (GvfStatus::GvfStatusNegative, name.into()),
                    "{name} = {v}"
                ),
            }
        }
        for v in [f32::NEG_INFINITY, f32::INFINITY, f32::NAN] {
            set(&mut c, T::from(v));
            let Err(e) = T::init(&c, &[]) else {
                panic!("{name} = {v} accepted")
            };
            assert_eq!(e.status, GvfStatus::GvfStatusNonFinite, "{name} = {v}");
        }
        set(&mut c, T::from(0.0));
        assert!(T::init(&c, &[]).is_ok());
    }
    check::<f64>(|c, v| c.max_turn_rate = v, "max_turn_rate");
    check::<f64>(|c, v| c.epsilon = v, "epsilon");
    check::<f32>(|c, v| c.max_turn_rate = v, "max_turn_rate");
    check::<f32>(|c, v| c.epsilon = v, "epsilon");
}

#[test]
fn init_checks_its_pointers_and_count() {
    let c = case2_config::<f64>();
    let o = case2_obstacles::<f64>([CCW, AUTO]);
    let mut law = f64::zeroed();
    let mut e = no_error();
    // SAFETY (all calls below): every non-null pointer is a live reference; null ones are what
    // is tested.
    let status = unsafe { gvf_f64_init(ptr::null_mut(), &c, o.as_ptr(), 2, &raw mut e) };
    assert_eq!(
        (status, parameter(&e).as_str()),
        (GvfStatus::GvfStatusBadPointer, "law")
    );
    let status = unsafe { gvf_f64_init(&raw mut law, ptr::null(), o.as_ptr(), 2, &raw mut e) };
    assert_eq!(
        (status, parameter(&e).as_str()),
        (GvfStatus::GvfStatusBadPointer, "config")
    );
    let status = unsafe { gvf_f64_init(&raw mut law, &c, ptr::null(), 2, &raw mut e) };
    assert_eq!(
        (status, parameter(&e).as_str()),
        (GvfStatus::GvfStatusBadPointer, "obstacles")
    );
    // A null array of length 0 is no obstacles; a null error report is allowed.
    let status = unsafe { gvf_f64_init(&raw mut law, &c, ptr::null(), 0, ptr::null_mut()) };
    assert_eq!(status, GvfStatus::GvfStatusOk);
    let many = [o[0]; GVF_MAX_OBSTACLES + 1];
    let status = unsafe { gvf_f64_init(&raw mut law, &c, many.as_ptr(), many.len(), &raw mut e) };
    assert_eq!(
        (status, parameter(&e).as_str()),
        (GvfStatus::GvfStatusTooManyObstacles, "n_obstacles")
    );
}

/// Case 2's law with two `ccw`/`auto` obstacles, a state, and two free obstacle states.
fn law_state_states() -> (GvfLawF64, GvfState<f64>, [GvfObstacleState; 2]) {
    let law = f64::init(&case2_config::<f64>(), &case2_obstacles::<f64>([CCW, AUTO])).unwrap();
    let s = GvfState {
        position: [20.0, 60.0],
        heading: -1.5,
    };
    (law, s, [GvfObstacleState::default(); 2])
}

#[test]
fn evaluate_checks_its_pointers_and_lengths() {
    let (law, s, states) = law_state_states();
    let mut e = no_error();
    // Fewer states than obstacles.
    let err = f64::evaluate(&law, 0.0, &s, &states[..1], &mut []).unwrap_err();
    assert_eq!(
        (err.status, parameter(&err).as_str()),
        (GvfStatus::GvfStatusTooShort, "n_states")
    );
    let mut parts = [part::<f64>(); 2];
    let mut out = core::mem::MaybeUninit::uninit();
    // SAFETY (all calls below): every non-null pointer is a live reference; null ones are what
    // is tested.
    let calls = [
        (
            unsafe {
                gvf_f64_evaluate(
                    ptr::null(),
                    0.0,
                    &s,
                    states.as_ptr(),
                    2,
                    ptr::null_mut(),
                    0,
                    out.as_mut_ptr(),
                    &raw mut e,
                )
            },
            "law",
        ),
        (
            unsafe {
                gvf_f64_evaluate(
                    &law,
                    0.0,
                    ptr::null(),
                    states.as_ptr(),
                    2,
                    ptr::null_mut(),
                    0,
                    out.as_mut_ptr(),
                    &raw mut e,
                )
            },
            "state",
        ),
        (
            unsafe {
                gvf_f64_evaluate(
                    &law,
                    0.0,
                    &s,
                    ptr::null(),
                    2,
                    ptr::null_mut(),
                    0,
                    out.as_mut_ptr(),
                    &raw mut e,
                )
            },
            "states",
        ),
        (
            unsafe {
                gvf_f64_evaluate(
                    &law,
                    0.0,
                    &s,
                    states.as_ptr(),
                    2,
                    ptr::null_mut(),
                    2,
                    out.as_mut_ptr(),
                    &raw mut e,
                )
            },
            "obstacle_out",
        ),
        (
            unsafe {
                gvf_f64_evaluate(
                    &law,
                    0.0,
                    &s,
                    states.as_ptr(),
                    2,
                    parts.as_mut_ptr(),
                    2,
                    ptr::null_mut(),
                    &raw mut e,
                )
            },
            "out",
        ),
    ];
    for (status, name) in calls {
        assert_eq!(status, GvfStatus::GvfStatusBadPointer, "{name}");
    }
}

#[test]
fn update_states_checks_its_pointers() {
    let (law, s, _) = law_state_states();
    let mut e = no_error();
    // SAFETY: every non-null pointer is a live reference; the null one is what is tested.
    let status = unsafe {
        gvf_f64_update_states(
            &law,
            0.0,
            &s,
            ptr::null_mut(),
            2,
            ptr::null_mut(),
            &raw mut e,
        )
    };
    assert_eq!(
        (status, parameter(&e).as_str()),
        (GvfStatus::GvfStatusBadPointer, "states")
    );
}

#[test]
fn non_finite_state_or_time_is_refused() {
    let law = f64::init(&case2_config::<f64>(), &case2_obstacles::<f64>([CCW, CCW])).unwrap();
    let states = [GvfObstacleState::default(); 2];
    let mut s = GvfState {
        position: [20.0, f64::NAN],
        heading: 0.0,
    };
    let e = f64::evaluate(&law, 0.0, &s, &states, &mut []).unwrap_err();
    assert_eq!(
        (e.status, parameter(&e).as_str()),
        (GvfStatus::GvfStatusNonFinite, "state.position")
    );
    s.position[1] = 0.0;
    s.heading = f64::INFINITY;
    let e = f64::evaluate(&law, 0.0, &s, &states, &mut []).unwrap_err();
    assert_eq!(parameter(&e), "state.heading");
    s.heading = 0.0;
    let e = f64::evaluate(&law, f64::NAN, &s, &states, &mut []).unwrap_err();
    assert_eq!(
        (e.status, parameter(&e).as_str()),
        (GvfStatus::GvfStatusNonFinite, "t")
    );
    assert!(f64::evaluate(&law, 1.0, &s, &states, &mut []).is_ok());
}

#[test]
fn storage_that_init_did_not_fill_is_refused() {
    let states = [GvfObstacleState::default(); 2];
    let s = GvfState {
        position: [20.0, 60.0],
        heading: -1.5,
    };
    // Never initialised (zeroed, as a C static).
    let law = f64::zeroed();
    let e = f64::evaluate(&law, 0.0, &s, &states, &mut []).unwrap_err();
    assert_eq!(e.status, GvfStatus::GvfStatusNotInitialised);
    // A failed init leaves it refused, even where a good law was before.
    let mut law = f64::init(&case2_config::<f64>(), &case2_obstacles::<f64>([CCW, CCW])).unwrap();
    let mut bad = case2_config::<f64>();
    bad.speed = -1.0;
    // SAFETY: pointers from live references.
    let status = unsafe { gvf_f64_init(&raw mut law, &bad, ptr::null(), 0, ptr::null_mut()) };
    assert_eq!(status, GvfStatus::GvfStatusNotPositive);
    let e = f64::evaluate(&law, 0.0, &s, &states, &mut []).unwrap_err();
    assert_eq!(e.status, GvfStatus::GvfStatusNotInitialised);
    // A float law is not a double law: zeroed f32 storage is refused by the f32 entry point.
    let law32 = f32::zeroed();
    let s32 = GvfState {
        position: [20.0f32, 60.0],
        heading: -1.5,
    };
    let mut out = core::mem::MaybeUninit::uninit();
    // SAFETY: pointers from live references.
    let status = unsafe {
        gvf_f32_evaluate(
            &law32,
            0.0,
            &s32,
            states.as_ptr(),
            2,
            ptr::null_mut(),
            0,
            out.as_mut_ptr(),
            ptr::null_mut(),
        )
    };
    assert_eq!(status, GvfStatus::GvfStatusNotInitialised);
}

#[test]
fn every_status_has_a_message() {
    for code in 0..=19 {
        // SAFETY: the function returns a static NUL-terminated string.
        let m = unsafe { core::ffi::CStr::from_ptr(gvf_status_message(code)) };
        assert_ne!(m.to_str().unwrap(), "unknown status", "{code}");
    }
    // SAFETY: as above.
    let m = unsafe { core::ffi::CStr::from_ptr(gvf_status_message(20)) };
    assert_eq!(m.to_str().unwrap(), "unknown status");
}

/// A misaligned pointer's expected refusal: `BAD_POINTER` naming the argument.
fn bad_pointer(status: GvfStatus, e: &gvf_ffi::GvfError, name: &str, offset: usize) {
    assert_eq!(status, GvfStatus::GvfStatusBadPointer, "{name} +{offset}");
    assert_eq!(parameter(e), name, "{name} +{offset}");
}

/// Every pointer argument of every entry point of both precisions, misaligned by every offset
/// below its type's alignment (a byte buffer of whole words, shifted): `GVF_STATUS_BAD_POINTER`
/// naming that argument, and nothing written through it. First the law, of every call.
fn every_misaligned_law<T: Abi + From<f32>>() {
    let c = case2_config::<T>();
    let o = case2_obstacles::<T>([CCW, AUTO]);
    let s = GvfState {
        position: [T::from(20.0), T::from(60.0)],
        heading: T::from(-1.5),
    };
    let states = [GvfObstacleState::default(); 2];
    // Words, so that the buffer is aligned for every argument; each argument then at +offset.
    let mut buf = vec![0u64; 2 * size_of::<T::Law>() / 8 + 64];
    let base = buf.as_mut_ptr().cast::<u8>();
    // SAFETY (every call below): each pointer is into a live buffer or value large enough for
    // its type at its offset; misaligned ones are what the entry points must refuse unread.
    unsafe {
        for offset in 1..align_of::<T::Law>() {
            let at = base.add(offset);
            // A misaligned law: init must not write it, the others must not read it.
            let before = buf.clone();
            let mut e = no_error();
            let status = T::INIT(at.cast(), &c, o.as_ptr(), 2, &raw mut e);
            bad_pointer(status, &e, "law", offset);
            assert_eq!(buf, before, "init wrote through a misaligned law");
            let mut e = no_error();
            bad_pointer(T::VERIFY(at.cast(), &raw mut e), &e, "law", offset);
            let mut st = states;
            let mut e = no_error();
            let status = T::UPDATE_STATES(
                at.cast(),
                T::zero(),
                &s,
                st.as_mut_ptr(),
                2,
                ptr::null_mut(),
                &raw mut e,
            );
            bad_pointer(status, &e, "law", offset);
            let mut out = core::mem::MaybeUninit::uninit();
            let mut e = no_error();
            let status = T::EVALUATE(
                at.cast(),
                T::zero(),
                &s,
                states.as_ptr(),
                2,
                ptr::null_mut(),
                0,
                out.as_mut_ptr(),
                &raw mut e,
            );
            bad_pointer(status, &e, "law", offset);
        }
    }
}

/// The other pointer arguments: config, obstacles, state.
fn every_misaligned_argument<T: Abi + From<f32>>() {
    let c = case2_config::<T>();
    let o = case2_obstacles::<T>([CCW, AUTO]);
    let law = T::init(&c, &o).unwrap();
    let s = GvfState {
        position: [T::from(20.0), T::from(60.0)],
        heading: T::from(-1.5),
    };
    let states = [GvfObstacleState::default(); 2];
    // Words, so that the buffer is aligned for every argument; each argument then at +offset.
    let mut buf = vec![0u64; 2 * size_of::<T::Law>() / 8 + 64];
    let base = buf.as_mut_ptr().cast::<u8>();
    // SAFETY (every call below): as in `every_misaligned_law`.
    unsafe {
        for offset in 1..align_of::<gvf_ffi::GvfConfig<T>>() {
            let at = base.add(offset).cast::<gvf_ffi::GvfConfig<T>>();
            at.write_unaligned(c);
            let mut fresh = T::zeroed();
            let mut e = no_error();
            bad_pointer(
                T::INIT(&raw mut fresh, at, o.as_ptr(), 2, &raw mut e),
                &e,
                "config",
                offset,
            );
        }
        for offset in 1..align_of::<gvf_ffi::GvfObstacle<T>>() {
            let at = base.add(offset).cast::<gvf_ffi::GvfObstacle<T>>();
            at.write_unaligned(o[0]);
            at.add(1).write_unaligned(o[1]);
            let mut fresh = T::zeroed();
            let mut e = no_error();
            bad_pointer(
                T::INIT(&raw mut fresh, &c, at, 2, &raw mut e),
                &e,
                "obstacles",
                offset,
            );
        }
        for offset in 1..align_of::<GvfState<T>>() {
            let at = base.add(offset).cast::<GvfState<T>>();
            at.write_unaligned(s);
            let mut st = states;
            let mut e = no_error();
            let status = T::UPDATE_STATES(
                &law,
                T::zero(),
                at,
                st.as_mut_ptr(),
                2,
                ptr::null_mut(),
                &raw mut e,
            );
            bad_pointer(status, &e, "state", offset);
            let mut out = core::mem::MaybeUninit::uninit();
            let mut e = no_error();
            let status = T::EVALUATE(
                &law,
                T::zero(),
                at,
                states.as_ptr(),
                2,
                ptr::null_mut(),
                0,
                out.as_mut_ptr(),
                &raw mut e,
            );
            bad_pointer(status, &e, "state", offset);
        }
    }
    // `GvfObstacleState` is bytes (alignment 1): no misalignment exists to refuse.
    assert_eq!(align_of::<GvfObstacleState>(), 1);
}

/// The outputs: out, obstacle_out.
fn every_misaligned_output<T: Abi + From<f32>>() {
    let c = case2_config::<T>();
    let o = case2_obstacles::<T>([CCW, AUTO]);
    let law = T::init(&c, &o).unwrap();
    let s = GvfState {
        position: [T::from(20.0), T::from(60.0)],
        heading: T::from(-1.5),
    };
    let states = [GvfObstacleState::default(); 2];
    // Words, so that the buffer is aligned for every argument; each argument then at +offset.
    let mut buf = vec![0u64; 2 * size_of::<T::Law>() / 8 + 64];
    let base = buf.as_mut_ptr().cast::<u8>();
    // SAFETY (every call below): as in `every_misaligned_law`.
    unsafe {
        for offset in 1..align_of::<gvf_ffi::GvfEvaluation<T>>() {
            let at = base.add(offset).cast::<gvf_ffi::GvfEvaluation<T>>();
            let before = buf.clone();
            let mut e = no_error();
            let status = T::EVALUATE(
                &law,
                T::zero(),
                &s,
                states.as_ptr(),
                2,
                ptr::null_mut(),
                0,
                at,
                &raw mut e,
            );
            bad_pointer(status, &e, "out", offset);
            assert_eq!(buf, before, "evaluate wrote through a misaligned out");
        }
        for offset in 1..align_of::<gvf_ffi::GvfObstacleEval<T>>() {
            let at = base.add(offset).cast::<gvf_ffi::GvfObstacleEval<T>>();
            let before = buf.clone();
            let mut out = core::mem::MaybeUninit::uninit();
            let mut e = no_error();
            let status = T::EVALUATE(
                &law,
                T::zero(),
                &s,
                states.as_ptr(),
                2,
                at,
                2,
                out.as_mut_ptr(),
                &raw mut e,
            );
            bad_pointer(status, &e, "obstacle_out", offset);
            assert_eq!(
                buf, before,
                "evaluate wrote through a misaligned obstacle_out"
            );
        }
    }
}

#[test]
fn every_misaligned_pointer_of_every_entry_point_is_refused_f64() {
    every_misaligned_law::<f64>();
    every_misaligned_argument::<f64>();
    every_misaligned_output::<f64>();
}

#[test]
fn every_misaligned_pointer_of_every_entry_point_is_refused_f32() {
    every_misaligned_law::<f32>();
    every_misaligned_argument::<f32>();
    every_misaligned_output::<f32>();
}
