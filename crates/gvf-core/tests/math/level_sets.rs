//! Built-in level sets: gradients and Hessians against central finite differences (computed in
//! f64 for both scalars), placement, and the trait's single-quantity methods.

use crate::common::{config, f, fv, placed_spec, v2};
use gvf_core::math::lit;
use gvf_core::{Circle, Ellipse, LevelSet, Line, Mat2, Real, Sinusoid, Vec2};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// Central differences of `value` (→ gradient) and of `gradient` (→ Hessian), in f64.
fn finite_differences<L: LevelSet<f64>>(ls: &L, p: &Vec2<f64>) -> (Vec2<f64>, Mat2<f64>) {
    let h = 1e-4;
    let ex = Vec2::new(h, 0.0);
    let ey = Vec2::new(0.0, h);
    let g = Vec2::new(
        (ls.value(&(p + ex)) - ls.value(&(p - ex))) / (2.0 * h),
        (ls.value(&(p + ey)) - ls.value(&(p - ey))) / (2.0 * h),
    );
    let dx = (ls.gradient(&(p + ex)) - ls.gradient(&(p - ex))) / (2.0 * h);
    let dy = (ls.gradient(&(p + ey)) - ls.gradient(&(p - ey))) / (2.0 * h);
    (g, Mat2::from_columns(&[dx, dy]))
}

/// Compares the analytic `(φ, ∇φ, ∇²φ)` of `ls_t` (scalar `T`) at `p` with `ls_64`'s value and
/// its finite differences. Tolerances are relative to the size of the terms that round.
fn compare<T: Real, A: LevelSet<T>, B: LevelSet<f64>>(
    ls_t: &A,
    ls_64: &B,
    p: &Vec2<f64>,
    tol: f64,
) -> Result<(), TestCaseError> {
    let e = ls_t.eval(&v2(p.x, p.y));
    let (value, gradient, hessian) = (f(e.value), fv(&e.gradient), e.hessian.map(f));
    let (g_fd, h_fd) = finite_differences(ls_64, p);
    let v64 = ls_64.value(p);
    let np = p.norm();
    let (ng, nh) = (g_fd.norm(), h_fd.norm());

    let tol_v = tol * (1.0 + v64.abs() + ng * np + nh * np * np);
    prop_assert!(
        (value - v64).abs() <= tol_v,
        "value {value} vs {v64} at {p:?}"
    );
    let tol_g = tol * (1.0 + ng + nh * np);
    prop_assert!(
        (gradient - g_fd).amax() <= tol_g,
        "gradient {gradient:?} vs FD {g_fd:?} at {p:?}"
    );
    let tol_h = tol * (1.0 + nh * (1.0 + np) + ng);
    prop_assert!(
        (hessian - h_fd).amax() <= tol_h,
        "Hessian {hessian:?} vs FD {h_fd:?} at {p:?}"
    );
    prop_assert!(
        (f(e.hessian[(0, 1)]) - f(e.hessian[(1, 0)])).abs() <= tol * (1.0 + nh),
        "Hessian not symmetric"
    );

    // The single-quantity trait methods agree with `eval`.
    let pt = v2::<T>(p.x, p.y);
    prop_assert_eq!(ls_t.value(&pt), e.value);
    prop_assert_eq!(ls_t.gradient(&pt), e.gradient);
    prop_assert_eq!(ls_t.hessian(&pt), e.hessian);
    Ok(())
}

macro_rules! level_set_tests {
    ($name:ident, $T:ty, $tol:expr) => {
        mod $name {
            use super::*;
            type T = $T;

            proptest! {
                #![proptest_config(config())]

                #[test]
                fn shapes_match_finite_differences(
                    spec in placed_spec(), x in -50.0..50.0f64, y in -50.0..50.0f64,
                ) {
                    let p = Vec2::new(x, y);
                    compare::<T, _, _>(&spec.shape.build::<T>(), &spec.shape.build::<f64>(), &p, $tol)?;
                    compare::<T, _, _>(&spec.build::<T>(), &spec.build::<f64>(), &p, $tol)?;
                }

                #[test]
                fn placement_is_shape_of_rotated_offset_point(
                    spec in placed_spec(), x in -50.0..50.0f64, y in -50.0..50.0f64,
                ) {
                    // φ'(p) = φ(R(θ)ᵀ (p − o)), with the rotation written out here.
                    let (s, c) = spec.rotation.sin_cos();
                    let d = Vec2::new(x - spec.offset.0, y - spec.offset.1);
                    let q = Vec2::new(c * d.x + s * d.y, -s * d.x + c * d.y);
                    let want = spec.shape.build::<f64>().value(&q);
                    let got = f(spec.build::<T>().value(&v2(x, y)));
                    let scale = 1.0 + want.abs() + spec.shape.build::<f64>().gradient(&q).norm() * (1.0 + q.norm());
                    prop_assert!((got - want).abs() <= $tol * scale, "{got} vs {want}");
                }
            }

            #[test]
            fn circle_case_2_values() {
                let c = Circle::<T>::new(lit(6.0)).unwrap();
                assert_eq!(c.value(&v2(6.0, 0.0)), lit::<T>(0.0));
                assert_eq!(c.value(&v2(0.0, 0.0)), lit::<T>(-36.0));
                assert_eq!(c.gradient(&v2(3.0, -1.0)), v2(6.0, -2.0));
                assert_eq!(c.hessian(&v2(3.0, -1.0)), Mat2::identity() * lit::<T>(2.0));
            }

            #[test]
            fn ellipse_with_equal_axes_is_the_circle() {
                let e = Ellipse::<T>::new(lit(4.0), lit::<T>(4.0)).unwrap();
                let c = Circle::<T>::new(lit(4.0)).unwrap();
                for p in [v2::<T>(1.0, 2.0), v2(-7.0, 3.5), v2(0.0, 0.0)] {
                    assert_eq!(e.eval(&p), c.eval(&p));
                }
            }

            #[test]
            fn line_is_signed_distance_positive_to_the_left() {
                let l = Line::<T>::new(v2(1.0, 1.0), lit::<T>(0.0)).unwrap();
                assert_eq!(l.value(&v2(5.0, 3.0)), lit::<T>(2.0));
                assert_eq!(l.value(&v2(-5.0, -1.0)), lit::<T>(-2.0));
                assert_eq!(l.normal(), v2(0.0, 1.0));
            }

            #[test]
            fn sinusoid_case_1_zero_set() {
                let k = 2.0 * core::f64::consts::PI / 25.0;
                let s = Sinusoid::<T>::new(lit(20.0), lit(k), lit(0.0)).unwrap();
                // φ = 0 on y = 20 sin(2π x / 25).
                for x in [0.0, 3.0, 6.25, 12.5, -40.0] {
                    let y = 20.0 * (k * x).sin();
                    assert!(f(s.value(&v2(x, y))).abs() < 1e-4);
                }
            }
        }
    };
}

level_set_tests!(single, f32, 2e-5);
level_set_tests!(double, f64, 1e-7);
