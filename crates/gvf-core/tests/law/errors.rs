//! Constructors reject non-finite and inconsistent input with the right [`GvfError`], and never
//! panic, whatever the numbers.

use crate::common::{config, v2};
use gvf_core::math::lit;
use gvf_core::{
    Blend, Circle, Ellipse, Gains, Guidance, GvfError, Line, Obstacle, Placed, Real, Sinusoid,
    TargetMotion, Unicycle, Vec2, VehicleState,
};
use proptest::prelude::*;

type Law<T> = Guidance<T, Circle<T>, [Obstacle<T>; 1]>;

fn law<T: Real>(
    speed: f64,
    wind: (f64, f64),
    target_velocity: (f64, f64),
    obstacle_velocity: (f64, f64),
) -> Result<Law<T>, GvfError> {
    Guidance::new(
        Circle::new(lit(6.0))?,
        TargetMotion::new(
            v2(0.0, 0.0),
            v2(target_velocity.0, target_velocity.1),
            lit(0.0),
            lit(0.0),
        )?,
        [Obstacle::new(v2(30.0, 20.0), lit(8.0), lit(3.0))?
            .with_velocity(v2(obstacle_velocity.0, obstacle_velocity.1))?],
        Gains::new(lit(0.1), lit(1.0), lit(0.1), lit(1.0))?,
        Blend::new(lit(100.0), lit(1.0))?,
        lit(speed),
        v2(wind.0, wind.1),
    )
}

macro_rules! error_tests {
    ($name:ident, $T:ty) => {
        mod $name {
            use super::*;
            type T = $T;

            fn x(v: f64) -> T {
                lit(v)
            }

            #[test]
            fn bad_parameters_name_the_parameter() {
                use GvfError::*;
                let nan = f64::NAN;
                let inf = f64::INFINITY;
                assert_eq!(Circle::<T>::new(x(0.0)), Err(NotPositive("radius")));
                assert_eq!(Circle::<T>::new(x(-1.0)), Err(NotPositive("radius")));
                assert_eq!(Circle::<T>::new(x(nan)), Err(NonFinite("radius")));
                assert_eq!(Circle::<T>::new(x(inf)), Err(NonFinite("radius")));
                assert_eq!(Ellipse::<T>::new(x(0.0), x(1.0)), Err(NotPositive("semi_major")));
                assert_eq!(Ellipse::<T>::new(x(1.0), x(-inf)), Err(NonFinite("semi_minor")));
                assert_eq!(Sinusoid::<T>::new(x(-1.0), x(1.0), x(0.0)), Err(Negative("amplitude")));
                assert_eq!(Sinusoid::<T>::new(x(1.0), x(-0.1), x(0.0)), Err(Negative("wavenumber")));
                assert_eq!(Sinusoid::<T>::new(x(1.0), x(0.1), x(nan)), Err(NonFinite("phase")));
                assert!(Sinusoid::<T>::new(x(0.0), x(0.0), x(0.0)).is_ok());
                assert_eq!(Line::<T>::new(v2(nan, 0.0), x(0.0)), Err(NonFinite("point")));
                assert_eq!(Line::<T>::new(v2(0.0, 0.0), x(inf)), Err(NonFinite("angle")));
                let c = Circle::<T>::new(x(1.0)).unwrap();
                assert_eq!(Placed::new(c, v2(0.0, inf), x(0.0)), Err(NonFinite("offset")));
                assert_eq!(Placed::new(c, v2(0.0, 0.0), x(nan)), Err(NonFinite("rotation")));

                assert_eq!(Obstacle::<T>::new(v2(0.0, 0.0), x(3.0), x(3.0)), Err(RadiiOrder));
                assert_eq!(Obstacle::<T>::new(v2(0.0, 0.0), x(3.0), x(8.0)), Err(RadiiOrder));
                assert_eq!(Obstacle::<T>::new(v2(0.0, 0.0), x(3.0), x(0.0)), Err(NotPositive("repulsive_radius")));
                assert_eq!(Obstacle::<T>::new(v2(0.0, 0.0), x(-3.0), x(1.0)), Err(NotPositive("reactive_radius")));
                assert_eq!(Obstacle::<T>::new(v2(nan, 0.0), x(3.0), x(1.0)), Err(NonFinite("center")));
                let o = Obstacle::<T>::new(v2(0.0, 0.0), x(3.0), x(1.0)).unwrap();
                assert_eq!(o.with_velocity(v2(inf, 0.0)), Err(NonFinite("velocity")));
                assert_eq!(o.with_gains(x(-0.1), x(1.0)), Err(Negative("k_o1")));
                assert_eq!(o.with_gains(x(0.1), x(nan)), Err(NonFinite("k_o2")));

                assert_eq!(Gains::<T>::new(x(-0.1), x(1.0), x(0.1), x(1.0)), Err(Negative("k_p1")));
                assert_eq!(Gains::<T>::new(x(0.1), x(0.0), x(0.1), x(1.0)), Err(NotPositive("k_p2")));
                assert_eq!(Gains::<T>::new(x(0.1), x(1.0), x(-1.0), x(1.0)), Err(Negative("k_o1")));
                assert_eq!(Gains::<T>::new(x(0.1), x(1.0), x(0.1), x(-1.0)), Err(NotPositive("k_o2")));
                assert_eq!(Gains::<T>::new(x(nan), x(1.0), x(0.1), x(1.0)), Err(NonFinite("k_p1")));
                assert_eq!(Blend::<T>::new(x(0.0), x(1.0)), Err(NotPositive("l_p")));
                assert_eq!(Blend::<T>::new(x(1.0), x(inf)), Err(NonFinite("l_o")));

                assert_eq!(TargetMotion::<T>::new(v2(nan, 0.0), v2(0.0, 0.0), x(0.0), x(0.0)), Err(NonFinite("target.position")));
                assert_eq!(TargetMotion::<T>::new(v2(0.0, 0.0), v2(0.0, inf), x(0.0), x(0.0)), Err(NonFinite("target.velocity")));
                assert_eq!(TargetMotion::<T>::new(v2(0.0, 0.0), v2(0.0, 0.0), x(nan), x(0.0)), Err(NonFinite("target.heading")));
                assert_eq!(TargetMotion::<T>::new(v2(0.0, 0.0), v2(0.0, 0.0), x(0.0), x(inf)), Err(NonFinite("target.turn_rate")));
                assert_eq!(VehicleState::<T>::new(v2(0.0, nan), x(0.0)), Err(NonFinite("position")));
                assert_eq!(VehicleState::<T>::new(v2(0.0, 0.0), x(inf)), Err(NonFinite("heading")));
                assert_eq!(Unicycle::<T>::new(x(0.0), v2(0.0, 0.0)), Err(NotPositive("speed")));
                assert_eq!(Unicycle::<T>::new(x(1.0), v2(nan, 0.0)), Err(NonFinite("wind")));

                // The composite: u > 0, finite wind, u > ‖w − v_T‖, u > ‖w − v_i‖.
                assert!(law::<T>(1.0, (0.0, 0.0), (0.3, 0.0), (0.0, 0.0)).is_ok());
                assert_eq!(law::<T>(0.0, (0.0, 0.0), (0.3, 0.0), (0.0, 0.0)).err(), Some(NotPositive("speed")));
                assert_eq!(law::<T>(-1.0, (0.0, 0.0), (0.3, 0.0), (0.0, 0.0)).err(), Some(NotPositive("speed")));
                assert_eq!(law::<T>(nan, (0.0, 0.0), (0.3, 0.0), (0.0, 0.0)).err(), Some(NonFinite("speed")));
                assert_eq!(law::<T>(1.0, (nan, 0.0), (0.3, 0.0), (0.0, 0.0)).err(), Some(NonFinite("wind")));
                assert_eq!(law::<T>(1.0, (0.0, 0.0), (1.0, 0.0), (0.0, 0.0)).err(), Some(SlowerThanTarget));
                assert_eq!(law::<T>(1.0, (0.0, 0.0), (0.6, 0.8), (0.0, 0.0)).err(), Some(SlowerThanTarget));
                // Wind and target velocity combine: ‖w − v_T‖ = ‖(−0.7, 0)‖ < 1 is fine, 1.1 is not.
                assert!(law::<T>(1.0, (-0.4, 0.0), (0.3, 0.0), (0.0, 0.0)).is_ok());
                assert_eq!(law::<T>(1.0, (-0.8, 0.0), (0.3, 0.0), (0.0, 0.0)).err(), Some(SlowerThanTarget));
                assert_eq!(law::<T>(1.0, (0.0, 0.0), (0.3, 0.0), (0.0, -1.5)).err(), Some(SlowerThanObstacle));
                assert_eq!(law::<T>(1.0, (0.5, 0.0), (0.3, 0.0), (-0.5, 0.0)).err(), Some(SlowerThanObstacle));

                let g = law::<T>(1.0, (0.0, 0.0), (0.3, 0.0), (0.0, 0.0)).unwrap();
                assert_eq!(g.clone().with_direction(0).err(), Some(Direction));
                assert_eq!(g.clone().with_direction(2).err(), Some(Direction));
                assert!(g.clone().with_direction(-1).is_ok());
                assert_eq!(g.clone().with_max_turn_rate(x(0.0)).err(), Some(NotPositive("max_turn_rate")));
                assert_eq!(g.clone().with_max_turn_rate(x(nan)).err(), Some(NonFinite("max_turn_rate")));
                assert_eq!(g.clone().with_epsilon(x(-1e-6)).err(), Some(NotPositive("epsilon")));
                assert_eq!(GvfError::RadiiOrder.parameter(), "repulsive_radius");
            }

            /// `TargetMotion`, `Gains` and `Blend` have public fields (and serde derives), so
            /// they can be built without their constructors; `Guidance::new` checks them again.
            /// A NaN target velocity would pass a speed check written `speed >= u` (`NaN >= u`
            /// is false) and make every evaluation NaN.
            #[test]
            fn guidance_rechecks_fields_set_without_constructors() {
                use GvfError::*;
                let nan = x(f64::NAN);
                let build = |target: TargetMotion<T>, gains: Gains<T>, blend: Blend<T>| {
                    Guidance::new(Circle::new(x(6.0)).unwrap(), target, [] as [Obstacle<T>; 0], gains, blend, x(1.0), Vec2::zeros())
                        .map(|_| ())
                };
                let gains = Gains::new(x(0.1), x(1.0), x(0.1), x(1.0)).unwrap();
                let blend = Blend::new(x(100.0), x(1.0)).unwrap();
                let fixed = TargetMotion::<T>::fixed();
                assert_eq!(build(fixed, gains, blend), Ok(()));
                let t = TargetMotion { velocity: Vec2::new(nan, x(0.0)), ..fixed };
                assert_eq!(build(t, gains, blend), Err(NonFinite("target.velocity")));
                let t = TargetMotion { turn_rate: x(f64::INFINITY), ..fixed };
                assert_eq!(build(t, gains, blend), Err(NonFinite("target.turn_rate")));
                assert_eq!(build(fixed, Gains { k_p2: x(-1.0), ..gains }, blend), Err(NotPositive("k_p2")));
                assert_eq!(build(fixed, Gains { k_o1: nan, ..gains }, blend), Err(NonFinite("k_o1")));
                assert_eq!(build(fixed, gains, Blend { l_p: nan, ..blend }), Err(NonFinite("l_p")));
            }

            proptest! {
                #![proptest_config(config())]

                /// Any numbers at all, NaN and infinities included: a result, never a panic, and
                /// `Ok` exactly when the input is valid.
                #[test]
                fn constructors_never_panic(
                    a in prop::num::f64::ANY, b in prop::num::f64::ANY, c in prop::num::f64::ANY,
                    d in prop::num::f64::ANY, e in prop::num::f64::ANY,
                ) {
                    let (ta, tb, tc, td) = (x(a), x(b), x(c), x(d));
                    let fin = |v: T| v.is_finite();
                    // A length: finite and within the type's magnitude limit.
                    let len = |v: T| v.abs() <= <T as gvf_core::Real>::MAX_LENGTH;
                    prop_assert_eq!(Circle::<T>::new(ta).is_ok(), len(ta) && ta > 0.0);
                    prop_assert_eq!(Ellipse::<T>::new(ta, tb).is_ok(), len(ta) && len(tb) && ta > 0.0 && tb > 0.0);
                    prop_assert_eq!(Sinusoid::<T>::new(ta, tb, tc).is_ok(), len(ta) && fin(tb) && fin(tc) && ta >= 0.0 && tb >= 0.0);
                    prop_assert_eq!(Line::<T>::new(Vec2::new(ta, tb), tc).is_ok(), len(ta) && len(tb) && fin(tc));
                    let r = Obstacle::<T>::new(Vec2::new(ta, tb), tc, td);
                    prop_assert_eq!(r.is_ok(), len(ta) && len(tb) && len(tc) && fin(td) && tc > td && td > 0.0);
                    prop_assert_eq!(Gains::<T>::new(ta, tb, tc, td).is_ok(), [ta, tb, tc, td].iter().all(|v| fin(*v)) && ta >= 0.0 && tb > 0.0 && tc >= 0.0 && td > 0.0);
                    prop_assert_eq!(Blend::<T>::new(ta, tb).is_ok(), fin(ta) && fin(tb) && ta > 0.0 && tb > 0.0);
                    prop_assert_eq!(TargetMotion::<T>::new(Vec2::new(ta, tb), Vec2::new(tc, td), x(e), x(e)).is_ok(), len(ta) && len(tb) && [tc, td, x(e)].iter().all(|v| fin(*v)));
                    let _ = law::<T>(a, (b, c), (d, e), (e, b));
                    let _ = law::<T>(a.abs(), (b, c), (d, e), (e, b)).map(|g| g.with_max_turn_rate(x(e)));
                }

                /// The speed condition `u > ‖w − v_T‖` and `u > ‖w − v_i‖`, decided exactly.
                #[test]
                fn speed_condition(
                    u in 0.01..3.0f64, w in (-2.0..2.0f64, -2.0..2.0f64), vt in (-2.0..2.0f64, -2.0..2.0f64),
                    vo in (-2.0..2.0f64, -2.0..2.0f64),
                ) {
                    let r = law::<T>(u, w, vt, vo);
                    let (u_t, w_t, vt_t, vo_t) = (x(u), v2::<T>(w.0, w.1), v2::<T>(vt.0, vt.1), v2::<T>(vo.0, vo.1));
                    let want = if (w_t - vt_t).norm() >= u_t {
                        Err(GvfError::SlowerThanTarget)
                    } else if (w_t - vo_t).norm() >= u_t {
                        Err(GvfError::SlowerThanObstacle)
                    } else {
                        Ok(())
                    };
                    prop_assert_eq!(r.map(|_| ()), want);
                }
            }
        }
    };
}

error_tests!(single, f32);
error_tests!(double, f64);
