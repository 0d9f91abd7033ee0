//! No wrong number silently: a configuration beyond `GVF_MAX_LENGTH_F32`/`_F64` is refused by
//! init as `GVF_STATUS_OUT_OF_RANGE` naming the field, and an evaluation beyond what the
//! precision honours is flagged `GVF_FLAG_OUT_OF_RANGE`, its rate never NaN (0 where the law's
//! intermediates overflowed), with or without a turn-rate limit.

use gvf_ffi::{
    GVF_FLAG_OUT_OF_RANGE, GVF_MAX_LENGTH_F32, GVF_MAX_LENGTH_F64, GvfObstacleState, GvfState,
    GvfStatus,
};
use proptest::prelude::*;

use crate::common::{Abi, case2_config, case2_obstacles, parameter};

/// The circle of `radius` around a still target, `u = 1` m/s, an optional turn limit.
fn circle<T: Abi>(radius: T, max_turn_rate: T) -> Result<T::Law, gvf_ffi::GvfError> {
    let mut c = case2_config::<T>();
    c.path.radius = radius;
    c.target.velocity = [T::zero(); 2];
    c.max_turn_rate = max_turn_rate;
    T::init(&c, &[])
}

/// The evaluation at `(x, y)` heading `psi`: `(rate, rate_unlimited, out of range)`.
fn at<T: Abi>(law: &T::Law, x: T, y: T, psi: T) -> (T, T, bool) {
    let s = GvfState {
        position: [x, y],
        heading: psi,
    };
    let ev = T::evaluate(law, T::zero(), &s, &[], &mut []).unwrap();
    (
        ev.rate,
        ev.rate_unlimited,
        ev.flags & GVF_FLAG_OUT_OF_RANGE != 0,
    )
}

#[test]
fn init_refuses_a_radius_beyond_the_limit_by_name() {
    for r in [1e150, 1e300, 1e52] {
        let e = circle::<f64>(r, 0.0).unwrap_err();
        assert_eq!(
            (e.status, parameter(&e).as_str()),
            (GvfStatus::GvfStatusOutOfRange, "path.radius"),
            "{r}"
        );
    }
    let e = circle::<f32>(1e18, 0.0).unwrap_err();
    assert_eq!(
        (e.status, parameter(&e).as_str()),
        (GvfStatus::GvfStatusOutOfRange, "path.radius")
    );
    assert!(circle::<f64>(GVF_MAX_LENGTH_F64, 0.0).is_ok());
    assert!(circle::<f32>(GVF_MAX_LENGTH_F32, 0.0).is_ok());
}

#[test]
fn init_refuses_far_offsets_target_and_obstacles_by_name() {
    let mut c = case2_config::<f32>();
    c.path.offset = [2e6, 0.0];
    let e = f32::init(&c, &[]).unwrap_err();
    assert_eq!(parameter(&e), "path.offset");
    let mut c = case2_config::<f32>();
    c.target.position = [0.0, -3e6];
    let e = f32::init(&c, &[]).unwrap_err();
    assert_eq!(parameter(&e), "target.position");
    let mut o = case2_obstacles::<f64>([0, 0]);
    o[1].center = [1e60, 0.0];
    let e = f64::init(&case2_config::<f64>(), &o).unwrap_err();
    assert_eq!(
        (e.status, parameter(&e).as_str()),
        (GvfStatus::GvfStatusOutOfRange, "obstacles[1].center")
    );
}

#[test]
fn a_far_state_is_flagged_with_a_finite_rate() {
    for limit in [0.0, 0.5] {
        let law = circle::<f64>(6.0, limit).unwrap();
        let (rate, unlimited, flagged) = at::<f64>(&law, 1e100, 0.0, 1.0);
        assert!(
            flagged && rate.is_finite() && unlimited.is_finite(),
            "{limit}"
        );
        let (rate, _, flagged) = at::<f64>(&law, 20.0, 1.0, 1.0);
        assert!(!flagged && rate.is_finite());
    }
    // The float law 3e6 m from a 60 m circle (beyond 1e6 m): flagged, not a silent number.
    let law = circle::<f32>(60.0, 0.0).unwrap();
    let (rate, _, flagged) = at::<f32>(&law, 3e6, 0.0, 1.0);
    assert!(flagged && rate.is_finite());
    let (_, _, flagged) = at::<f32>(&law, 3e5, 0.0, 1.0);
    assert!(!flagged);
}

/// Obstacle terms that overflow (huge gains) are flagged with rate 0, and a NaN never reaches
/// the turn-rate limit.
#[test]
fn an_overflowing_obstacle_term_is_flagged_not_nan() {
    let mut c = case2_config::<f32>();
    c.max_turn_rate = 0.5;
    let mut o = case2_obstacles::<f32>([0, 0]);
    o[0].own_gains = 1;
    o[0].k_o1 = 3e38;
    o[0].k_o2 = 3e38;
    let law = f32::init(&c, &o).unwrap();
    let s = GvfState {
        position: [30.0, 25.0],
        heading: 0.3,
    };
    let states = [GvfObstacleState::default(); 2];
    let ev = f32::evaluate(&law, 0.0, &s, &states, &mut []).unwrap();
    assert!(ev.rate.is_finite() && ev.rate_unlimited.is_finite() && ev.r_pd.is_finite());
    assert!(ev.flags & GVF_FLAG_OUT_OF_RANGE != 0, "{ev:?}");
}

proptest! {
    #![proptest_config(gvf_testkit::proptest_config(512))]

    /// Radii and positions over every exponent of `double`: init accepts exactly the radii up
    /// to the limit, and every evaluation's rate is finite, flagged when the position is
    /// beyond the limit.
    #[test]
    fn double_over_exponents(
        radius_exp in -3i32..308, position_exp in -3i32..308, angle in -3.2f64..3.2,
        psi in -3.2f64..3.2, limit in prop_oneof![Just(0.0), Just(0.5)],
    ) {
        let r = 10f64.powi(radius_exp);
        let law = circle::<f64>(r, limit);
        prop_assert_eq!(law.is_ok(), r <= GVF_MAX_LENGTH_F64);
        let Ok(law) = law else { return Ok(()) };
        let d = 10f64.powi(position_exp);
        let (rate, unlimited, flagged) = at::<f64>(&law, d * angle.cos(), d * angle.sin(), psi);
        prop_assert!(rate.is_finite() && unlimited.is_finite());
        if d * angle.cos().abs().max(angle.sin().abs()) > GVF_MAX_LENGTH_F64 {
            prop_assert!(flagged);
        }
    }

    /// The same for `float`; and within the limit, unflagged, the float law gives the double
    /// law's rate (to 1e-3 of `1 + |r|`) away from the path (≥ 1 % of the radius off it).
    #[test]
    fn float_over_exponents(
        radius_exp in -3i32..38, position_exp in -3i32..38, angle in -3.2f64..3.2,
        psi in -3.2f64..3.2, limit in prop_oneof![Just(0.0f32), Just(0.5)],
    ) {
        let r = 10f32.powi(radius_exp);
        let law = circle::<f32>(r, limit);
        prop_assert_eq!(law.is_ok(), r <= GVF_MAX_LENGTH_F32);
        let Ok(law) = law else { return Ok(()) };
        let d = 10f32.powi(position_exp);
        let (x, y) = (d * angle.cos() as f32, d * angle.sin() as f32);
        let (rate, unlimited, flagged) = at::<f32>(&law, x, y, psi as f32);
        prop_assert!(rate.is_finite() && unlimited.is_finite());
        if x.abs().max(y.abs()) > GVF_MAX_LENGTH_F32 {
            prop_assert!(flagged);
        }
        let off = (f64::from(x).hypot(f64::from(y)) - f64::from(r)).abs();
        if !flagged && off >= 0.01 * f64::from(r) && r >= 1.0 && d <= 1e5 {
            let law64 = circle::<f64>(f64::from(r), f64::from(limit)).unwrap();
            let (r64, _, _) = at::<f64>(&law64, f64::from(x), f64::from(y), f64::from(psi as f32));
            prop_assert!((f64::from(rate) - r64).abs() <= 1e-3 * (1.0 + r64.abs()), "{} vs {}", rate, r64);
        }
    }
}

/// An obstacle that moved beyond the type's lengths (a valid law at a late time) is flagged out
/// of range, its `φ_o` infinite and the rate finite, and the evaluation is `OK`: the checksum an
/// out-of-range evaluation runs finds the storage intact.
fn a_far_moving_obstacle_is_flagged<T: Abi + From<f32>>(t: T) {
    let mut c = case2_config::<T>();
    c.target.velocity = [T::zero(); 2];
    let mut o = case2_obstacles::<T>([0, 0]);
    o[0].velocity = [T::from(0.5), T::zero()];
    let law = T::init(&c, &o).unwrap();
    let s = GvfState {
        position: [T::from(20.0), T::from(60.0)],
        heading: T::from(-1.5),
    };
    let states = [GvfObstacleState::default(); 2];
    let mut parts = [crate::common::part::<T>(); 2];
    let near = T::evaluate(&law, T::zero(), &s, &states, &mut parts).unwrap();
    assert_eq!(near.flags & GVF_FLAG_OUT_OF_RANGE, 0);
    let far = T::evaluate(&law, t, &s, &states, &mut parts).unwrap();
    assert_ne!(far.flags & GVF_FLAG_OUT_OF_RANGE, 0);
    assert!(
        !parts[0].phi_o.is_finite() && far.rate.is_finite(),
        "{far:?} {parts:?}"
    );
    assert_eq!(T::verify(&law), GvfStatus::GvfStatusOk);
}

#[test]
fn a_far_moving_obstacle_is_flagged_f64() {
    a_far_moving_obstacle_is_flagged::<f64>(1e300);
}

#[test]
fn a_far_moving_obstacle_is_flagged_f32() {
    a_far_moving_obstacle_is_flagged::<f32>(1e38);
}
