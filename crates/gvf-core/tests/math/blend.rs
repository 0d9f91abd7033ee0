//! The bump weights (27)–(28): `S_p ∈ [0, 1]`, `S_p + S_o = 1`, the limits at both circles, and
//! `S_p = f_p / (f_p + f_o)` wherever the bumps do not underflow; and the composite rate (26)
//! built from them.

use crate::common::{config, f, v2};
use gvf_core::law::path_law;
use gvf_core::math::{heading_vector, lit};
use gvf_core::obstacle::avoidance_law;
use gvf_core::{
    Blend, Circle, Gains, Guidance, Obstacle, ObstacleEval, ObstacleState, Real, Region,
    TargetMotion, VehicleState,
};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

fn check_weights<T: Real>(
    l_p: f64,
    l_o: f64,
    r1: f64,
    r2_frac: f64,
    x: f64,
    tol: f64,
) -> Result<(), TestCaseError> {
    let b = Blend::<T>::new(lit(l_p), lit(l_o)).unwrap();
    let r2 = r1 * r2_frac;
    let c = r2 * r2 - r1 * r1;
    // φ_o from a bit inside the repulsive circle to a bit outside the reactive one.
    let phi = c * 1.2 - x * (c * 1.4);
    let (phi_t, c_t) = (lit::<T>(phi), lit::<T>(c));
    let s_p = b.path_weight(phi_t, c_t);
    let s_o = T::one() - s_p;
    prop_assert!(s_p >= T::zero() && s_p <= T::one(), "S_p = {s_p:?}");
    prop_assert!(s_o >= T::zero() && s_o <= T::one());
    prop_assert_eq!(s_p + s_o, T::one());
    if phi_t >= T::zero() {
        prop_assert_eq!(s_p, T::one());
    }
    if phi_t <= c_t {
        prop_assert_eq!(s_p, T::zero());
    }
    // The ratio of bumps, where both are representable.
    let (fp, fo) = (b.f_p(phi_t, c_t), b.f_o(phi_t));
    let min = lit::<T>(if size_of::<T>() == 4 { 1e-32 } else { 1e-300 });
    if fp + fo > min && fp.is_finite() && fo.is_finite() {
        let ratio = fp / (fp + fo);
        prop_assert!(
            (f(s_p) - f(ratio)).abs() <= tol,
            "S_p {s_p:?} vs f_p/(f_p+f_o) {ratio:?}"
        );
        prop_assert!((f(s_o) - f(fo / (fp + fo))).abs() <= tol);
    }
    // Monotone: S_p does not decrease outwards.
    let further = lit::<T>(phi + (-c) * 1e-3);
    prop_assert!(b.path_weight(further, c_t) >= s_p);
    Ok(())
}

fn check_limits<T: Real>(l_p: f64, l_o: f64, r1: f64, r2_frac: f64) {
    let b = Blend::<T>::new(lit(l_p), lit(l_o)).unwrap();
    let r2 = r1 * r2_frac;
    let c = lit::<T>(r2 * r2 - r1 * r1);
    assert_eq!(b.path_weight(T::zero(), c), T::one());
    assert_eq!(b.path_weight(c, c), T::zero());
    // Approaching the reactive circle from inside: S_p → 1; the repulsive one from outside: → 0.
    // "Close" depends on l_p, l_o and c: take the distances at which the logistic's exponent
    // is at least 60 in size.
    let cm = -(r2 * r2 - r1 * r1);
    let d_in = (0.5 * cm).min(0.5 * l_o / (l_p / cm + 30.0));
    let d_out = (0.5 * cm).min(0.5 * l_p / (2.0 * l_o / cm + 30.0));
    let inside = b.path_weight(lit(-d_in), c);
    let outside = b.path_weight(c + lit(d_out), c);
    assert!(
        f(inside) > 1.0 - 1e-6,
        "S_p just inside the reactive circle: {inside:?}"
    );
    assert!(
        f(outside) < 1e-6,
        "S_p just outside the repulsive circle: {outside:?}"
    );
    // And the bumps themselves vanish at their circles.
    assert_eq!(b.f_p(c, c), T::zero());
    assert_eq!(b.f_o(T::zero()), T::zero());
}

/// With one obstacle the composite rate is (26): `S_p r_pd + S_o r_od`, and each part is the
/// law it names.
fn check_composite<T: Real>(x: f64, y: f64, psi: f64, tol: f64) -> Result<(), TestCaseError> {
    let target = TargetMotion::new(v2(0.0, 0.0), v2(0.3, 0.0), lit(0.0), lit(0.0)).unwrap();
    let o = Obstacle::<T>::new(v2(30.0, 20.0), lit(8.0), lit(3.0)).unwrap();
    let gains = Gains::new(lit(0.1), lit(1.0), lit(0.1), lit(1.0)).unwrap();
    let blend = Blend::new(lit(100.0), lit(1.0)).unwrap();
    let path = Circle::new(lit(6.0)).unwrap();
    let g = Guidance::new(path, target, [o], gains, blend, lit(1.0), v2(0.0, 0.0)).unwrap();
    let t = lit::<T>(3.0);
    let state = VehicleState::new(v2(x, y), lit(psi)).unwrap();
    let mut out = [ObstacleEval::default()];
    let ev = g.evaluate(t, &state, &[ObstacleState::Free], &mut out);

    let eps = T::default_epsilon().sqrt();
    let m = heading_vector(state.heading);
    let frame = target.state_at(t);
    let pt = path_law(
        &path,
        T::one(),
        gains.k_p1,
        gains.k_p2,
        &frame,
        &state.position,
        &m,
        lit(1.0),
        &v2(0.0, 0.0),
        eps,
    );
    prop_assert_eq!(ev.r_pd, pt.r_pd);
    prop_assert_eq!(ev.phi, pt.phi);
    let q = state.position - o.center_at(t);
    let phi_o = o.phi(t, &state.position);
    prop_assert_eq!(out[0].phi_o, phi_o);
    prop_assert_eq!(out[0].region, o.region(phi_o));
    if out[0].region == Region::Safe {
        prop_assert_eq!(ev.rate, pt.r_pd);
        prop_assert_eq!(ev.w_p, T::one());
        prop_assert_eq!(ev.dominant, None);
        return Ok(());
    }
    let av = avoidance_law(
        &q,
        phi_o,
        &(m - o.velocity()),
        &m,
        T::one(),
        T::one(),
        gains.k_o1,
        gains.k_o2,
        eps,
    );
    let s_p = blend.path_weight(phi_o, o.repulsive_level());
    prop_assert_eq!(out[0].r_od, av.r_od);
    prop_assert_eq!(out[0].s_p, s_p);
    prop_assert_eq!(ev.w_p, s_p);
    prop_assert_eq!(ev.dominant, Some(0));
    let want = f(s_p) * f(pt.r_pd) + (1.0 - f(s_p)) * f(av.r_od);
    let scale = 1.0 + f(pt.r_pd).abs() + f(av.r_od).abs();
    prop_assert!(
        (f(ev.rate) - want).abs() <= tol * scale,
        "{:?} vs {want}",
        ev.rate
    );
    Ok(())
}

macro_rules! blend_tests {
    ($name:ident, $T:ty, $tol:expr) => {
        mod $name {
            use super::*;
            type T = $T;

            proptest! {
                #![proptest_config(config())]

                #[test]
                fn weights_are_a_partition_of_unity(
                    l_p in 0.1..200.0f64, l_o in 0.1..20.0f64, r1 in 0.5..20.0f64, r2 in 0.05..0.95f64,
                    x in 0.0..1.0f64,
                ) {
                    check_weights::<T>(l_p, l_o, r1, r2, x, $tol)?;
                }

                #[test]
                fn weights_reach_their_limits(
                    l_p in 0.1..200.0f64, l_o in 0.1..20.0f64, r1 in 0.5..20.0f64, r2 in 0.05..0.95f64,
                ) {
                    check_limits::<T>(l_p, l_o, r1, r2);
                }

                #[test]
                fn composite_rate_is_the_blend_of_both_laws(
                    x in 18.0..42.0f64, y in 8.0..32.0f64, psi in -4.0..4.0f64,
                ) {
                    check_composite::<T>(x, y, psi, $tol)?;
                }
            }
        }
    };
}

blend_tests!(single, f32, 1e-5);
blend_tests!(double, f64, 1e-12);
