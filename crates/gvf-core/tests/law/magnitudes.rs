//! The magnitude limit of each scalar type (guidance-math.md, "Magnitude limits"): a length
//! beyond `Real::MAX_LENGTH` is refused at construction, naming it; an evaluation beyond it, or
//! whose intermediates overflow, is flagged `out_of_range` and its rates are never NaN, with or
//! without a turn-rate limit.

use crate::common::v2;
use gvf_core::math::lit;
use gvf_core::{
    Blend, Circle, Gains, Guidance, GvfError, Obstacle, Real, TargetMotion, Vec2, VehicleState,
};
use proptest::prelude::*;

fn law<T: Real>(radius: T, limit: Option<f64>) -> Guidance<T, Circle<T>, [Obstacle<T>; 0]> {
    let g = Guidance::new(
        Circle::new(radius).unwrap(),
        TargetMotion::new(v2(0.0, 0.0), v2(0.0, 0.0), T::zero(), T::zero()).unwrap(),
        [],
        Gains::new(lit(0.1), lit(1.0), lit(0.1), lit(1.0)).unwrap(),
        Blend::new(lit(100.0), lit(1.0)).unwrap(),
        T::one(),
        v2(0.0, 0.0),
    )
    .unwrap();
    match limit {
        Some(r) => g.with_max_turn_rate(lit(r)).unwrap(),
        None => g,
    }
}

#[test]
fn lengths_beyond_the_limit_are_refused_by_name() {
    assert_eq!(Circle::new(1e150f64), Err(GvfError::OutOfRange("radius")));
    assert_eq!(Circle::new(1e300f64), Err(GvfError::OutOfRange("radius")));
    assert_eq!(Circle::new(1e18f32), Err(GvfError::OutOfRange("radius")));
    assert!(Circle::new(f32::MAX_LENGTH).is_ok() && Circle::new(f64::MAX_LENGTH).is_ok());
    assert_eq!(
        Obstacle::new(v2::<f32>(2e6, 0.0), 8.0, 3.0).err(),
        Some(GvfError::OutOfRange("center"))
    );
    assert_eq!(
        TargetMotion::new(v2::<f64>(0.0, -1e60), v2(0.0, 0.0), 0.0, 0.0).err(),
        Some(GvfError::OutOfRange("target.position"))
    );
}

#[test]
fn far_states_are_flagged_and_finite() {
    for limit in [None, Some(0.5)] {
        let g = law::<f64>(6.0, limit);
        let ev = g.evaluate(
            0.0,
            &VehicleState::new(v2(1e100, 0.0), 1.0).unwrap(),
            &[],
            &mut [],
        );
        assert!(ev.flags.out_of_range && ev.rate.is_finite() && ev.r_pd.is_finite());
        // The float law 3e6 m from a 60 m circle: flagged, not a silent number.
        let g = law::<f32>(60.0, limit);
        let ev = g.evaluate(
            0.0,
            &VehicleState::new(v2(3e6, 0.0), 1.0).unwrap(),
            &[],
            &mut [],
        );
        assert!(ev.flags.out_of_range && ev.rate.is_finite());
        let ev = g.evaluate(
            0.0,
            &VehicleState::new(v2(300.0, 0.0), 1.0).unwrap(),
            &[],
            &mut [],
        );
        assert!(!ev.flags.out_of_range);
    }
}

fn over_exponents<T: Real>(radius_exp: i32, x_exp: i32, psi: f64) -> Result<(), TestCaseError> {
    let ten: f64 = 10.0;
    let r: T = lit(ten.powi(radius_exp));
    let Ok(c) = Circle::new(r) else {
        prop_assert!(r > T::MAX_LENGTH);
        return Ok(());
    };
    prop_assert!(c.radius() <= T::MAX_LENGTH);
    let x: T = lit(ten.powi(x_exp));
    if !x.is_finite() {
        return Ok(());
    }
    for limit in [None, Some(0.5)] {
        let g = law::<T>(r, limit);
        let s = VehicleState::new(Vec2::new(x, x), lit(psi)).unwrap();
        let ev = g.evaluate(T::zero(), &s, &[], &mut []);
        prop_assert!(ev.rate.is_finite() && ev.rate_unlimited.is_finite() && ev.r_pd.is_finite());
        if x > T::MAX_LENGTH {
            prop_assert!(ev.flags.out_of_range);
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(gvf_testkit::proptest_config(512))]

    #[test]
    fn f64_over_exponents(r in -3i32..308, x in -3i32..308, psi in -3.2f64..3.2) {
        over_exponents::<f64>(r, x, psi)?;
    }

    #[test]
    fn f32_over_exponents(r in -3i32..38, x in -3i32..38, psi in -3.2f64..3.2) {
        over_exponents::<f32>(r, x, psi)?;
    }
}
