//! Where the target frame outruns the vehicle (a turning target far away, `ω_T ‖p‖ > u`), the
//! law's denominator `u m_pr · Rᵀm` falls below `ε u²`: the command is then the bounded turn
//! toward the heading that restores it, `|r_pd| ≤ |ω_T| + k_p2`, flagged, in both precisions
//! and with no turn-rate limit set (guidance-math.md, "Feasibility").

use crate::common::{config, f, v2};
use gvf_core::math::lit;
use gvf_core::{Blend, Circle, Gains, Guidance, Obstacle, Real, TargetMotion, VehicleState};
use proptest::prelude::*;

/// A circle of `radius` about a target at the origin turning at `turn_rate`, flown at `u`.
fn law<T: Real>(
    radius: f64,
    turn_rate: f64,
    k_p2: f64,
    u: f64,
) -> Guidance<T, Circle<T>, [Obstacle<T>; 0]> {
    let target = TargetMotion::new(v2(0.0, 0.0), v2(0.0, 0.0), T::zero(), lit(turn_rate)).unwrap();
    Guidance::new(
        Circle::new(lit(radius)).unwrap(),
        target,
        [],
        Gains::new(lit(0.01), lit(k_p2), lit(0.1), lit(1.0)).unwrap(),
        Blend::new(lit(100.0), lit(1.0)).unwrap(),
        lit(u),
        v2(0.0, 0.0),
    )
    .unwrap()
}

fn check<T: Real>(
    radius: f64,
    turn_rate: f64,
    k_p2: f64,
    u: f64,
    distance: f64,
    bearing: f64,
    heading: f64,
) -> Result<bool, TestCaseError> {
    let g = law::<T>(radius, turn_rate, k_p2, u);
    let state = VehicleState {
        position: v2(distance * bearing.cos(), distance * bearing.sin()),
        heading: lit(heading),
    };
    let ev = g.evaluate(T::zero(), &state, &[], &mut []);
    let rate = f(ev.rate);
    prop_assert!(rate.is_finite(), "rate {rate}");
    if ev.flags.infeasible {
        let bound = turn_rate.abs() + k_p2;
        prop_assert!(
            rate.abs() <= bound * (1.0 + 1e-5),
            "infeasible: |{rate}| > {bound}"
        );
    }
    Ok(ev.flags.infeasible)
}

proptest! {
    #![proptest_config(config())]

    /// Far from a turning target at every bearing and heading: finite, and bounded where flagged.
    #[test]
    fn infeasible_commands_are_bounded(
        radius in 1.0_f64..100.0,
        turn_rate in prop_oneof![-0.5_f64..-0.01, 0.01_f64..0.5],
        k_p2 in 0.1_f64..2.0,
        u in 1.0_f64..30.0,
        reach in 1.0_f64..50.0,
        bearing in -3.2_f64..3.2,
        heading in -3.2_f64..3.2,
    ) {
        // Beyond u / |ω_T| the frame outruns the vehicle for some headings.
        let distance = reach * u / turn_rate.abs();
        check::<f64>(radius, turn_rate, k_p2, u, distance, bearing, heading)?;
        check::<f32>(radius, turn_rate, k_p2, u, distance, bearing, heading)?;
    }
}

/// The case that commanded 1.6·10⁹ rad/s: a target turning at 0.05 rad/s, a vehicle (1 m/s)
/// 100 m from it heading against the frame's motion there.
#[test]
fn a_vehicle_outrun_by_a_turning_frame_turns_at_a_bounded_rate() {
    let mut flagged = 0;
    for k in 0..360 {
        let heading = f64::from(k).to_radians();
        for bearing in [0.0, 1.0, 2.0, 3.0, -1.5] {
            flagged +=
                usize::from(check::<f64>(60.0, 0.05, 1.0, 1.0, 100.0, bearing, heading).unwrap());
        }
    }
    assert!(flagged > 0, "some headings are infeasible there");
}
