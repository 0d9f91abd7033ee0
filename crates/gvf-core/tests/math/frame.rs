//! The target frame's closed-form motion: its derivatives are the velocity, acceleration and turn
//! rate it reports, across the small-`ωt` series switch; `to_frame` inverts `to_world`.

use crate::common::{config, f, fv, target_spec, v2};
use gvf_core::math::lit;
use gvf_core::{Real, TargetMotion};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

fn check_derivatives<T: Real>(
    spec: &crate::common::TargetSpec,
    t: f64,
    tol: f64,
) -> Result<(), TestCaseError> {
    let m64 = spec.build::<f64>();
    let s = spec.build::<T>().state_at(lit(t));
    let h = 1e-4;
    let (a, b) = (m64.state_at(t - h), m64.state_at(t + h));
    let v_fd = (b.position - a.position) / (2.0 * h);
    let acc_fd = (b.velocity - a.velocity) / (2.0 * h);
    let w_fd = (b.heading - a.heading) / (2.0 * h);
    let scale = 1.0 + fv(&s.velocity).norm() * (1.0 + t);
    prop_assert!(
        (fv(&s.velocity) - v_fd).amax() <= tol * scale,
        "v {:?} vs FD {v_fd:?}",
        s.velocity
    );
    prop_assert!(
        (fv(&s.acceleration) - acc_fd).amax() <= tol * scale,
        "a {:?} vs FD {acc_fd:?}",
        s.acceleration
    );
    prop_assert!((f(s.turn_rate) - w_fd).abs() <= tol * (1.0 + t));
    // The speed is constant and the velocity turns with the frame.
    let v0 = fv(&spec.build::<T>().velocity).norm();
    prop_assert!((fv(&s.velocity).norm() - v0).abs() <= tol * scale);
    // to_world ∘ to_frame = id.
    let p = v2::<T>(3.0, -7.0);
    let back = s.to_frame(&s.to_world(&p));
    prop_assert!((fv(&back) - fv(&p)).amax() <= tol * (1.0 + fv(&s.position).norm()));
    Ok(())
}

/// Near `ωt = 10⁻⁴` the displacement switches from the series to the closed form: both sides
/// agree with the exact integral (here by 2000-interval Simpson quadrature).
fn check_series_switch(w: f64) {
    let m = TargetMotion::new(v2(1.0, -2.0), v2(0.3, 0.4), 0.5, w).unwrap();
    for t in [
        0.5e-4 / w.abs(),
        0.99e-4 / w.abs(),
        1.01e-4 / w.abs(),
        2e-4 / w.abs(),
    ] {
        let n = 2000;
        let h = t / f64::from(n);
        let vel = |s: f64| {
            let (sn, c) = (w * s).sin_cos();
            nalgebra::Vector2::new(c * 0.3 - sn * 0.4, sn * 0.3 + c * 0.4)
        };
        let mut integral = vel(0.0) + vel(t);
        for k in 1..n {
            integral += vel(f64::from(k) * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        let want = m.position + integral * (h / 3.0);
        let got = m.state_at(t).position;
        assert!(
            (got - want).amax() < 1e-9 * (1.0 + t),
            "ω = {w}, t = {t}: {got:?} vs {want:?}"
        );
    }
}

macro_rules! frame_tests {
    ($name:ident, $T:ty, $tol:expr) => {
        mod $name {
            use super::*;
            type T = $T;

            proptest! {
                #![proptest_config(config())]

                #[test]
                fn state_at_is_consistent(spec in target_spec(1.0, 0.5), t in 0.0..50.0f64) {
                    check_derivatives::<T>(&spec, t, $tol)?;
                }
            }
        }
    };
}

frame_tests!(single, f32, 2e-4);
frame_tests!(double, f64, 1e-7);

#[test]
fn series_switch_is_seamless() {
    for w in [1e-3, -0.05, 2.0] {
        check_series_switch(w);
    }
}
