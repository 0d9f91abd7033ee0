//! The coordination law (`gvf_core::coordination`) against Paparazzi's `dcf` module as
//! published (H. Garcia de Marina, `sw/airborne/modules/multi/dcf/dcf.c`), re-derived here in
//! its own convention: Paparazzi's field `E ∇φ` with `E = [[0, 1], [−1, 0]]` travels a circle
//! clockwise for its `s_p = 1`, gvf's counter-clockwise for `s = 1`, so `s_p = −s`; `dcf` takes
//! the error `e = atan2(sin(θ_i − θ_j), cos(θ_i − θ_j)) − s_p Δ` on each neighbour's polar angle
//! `θ_j` and desired separation `Δ`, sums them and flies the circle of radius `r − s_p k Σ e`.
//! The resized path is the circle of that radius, and `u = 0` leaves the path bit for bit.

use gvf_core::coordination::{Coordination, Resized, phase};
use gvf_core::{Circle, Ellipse, GvfError, LevelSet, Vec2};
use gvf_testkit::Rng;

/// `dcf`'s radius correction, as published: `u = −s_p k Σ_j (atan2(…) − s_p Δ_j)`.
fn dcf(k: f64, s_p: f64, theta_i: f64, neighbours: &[(f64, f64)]) -> f64 {
    let (c1, s1) = (theta_i.cos(), theta_i.sin());
    let sum: f64 = neighbours
        .iter()
        .map(|&(theta_j, delta)| {
            let (c2, s2) = (theta_j.cos(), theta_j.sin());
            (c2 * s1 - s2 * c1).atan2(c1 * c2 + s1 * s2) - s_p * delta
        })
        .sum();
    -s_p * k * sum
}

#[test]
fn the_correction_is_dcf_s_in_gvf_s_convention() {
    let mut rng = Rng(7);
    let mut compared = 0;
    for _ in 0..2000 {
        let s = if rng.next() < 0.5 { 1.0 } else { -1.0 };
        let k = rng.range(0.1, 20.0);
        let p_i = Vec2::new(rng.range(-50.0, 50.0), rng.range(-50.0, 50.0));
        let theta_i = p_i.y.atan2(p_i.x);
        let n = 1 + (rng.next() * 5.0) as usize;
        let neighbours: Vec<(f64, f64)> = (0..n)
            .map(|_| (rng.range(-3.1, 3.1), rng.range(-1.5, 1.5)))
            .collect();
        // dcf's error is not wrapped after subtracting `s_p Δ`; gvf's is. They agree wherever
        // dcf's lies in [−π, π), which these draws keep to (else skip the draw).
        let in_range = neighbours.iter().all(|&(theta_j, delta)| {
            let e = (theta_i - theta_j).sin().atan2((theta_i - theta_j).cos()) + s * delta;
            (-std::f64::consts::PI..std::f64::consts::PI).contains(&e)
        });
        if !in_range {
            continue;
        }
        let expected = dcf(k, -s, theta_i, &neighbours);
        // gvf: phases σ = s θ, leads Δ_ij = σ_j − σ_i wanted = dcf's Δ (neighbour j should
        // lead i by Δ along the direction of travel), no saturation in reach.
        let law = Coordination::new(k, 1e9).unwrap();
        let own = phase(&p_i, s);
        let heard = neighbours
            .iter()
            .map(|&(theta_j, delta)| (s * theta_j, delta));
        let u = law.correction(own, heard);
        approx::assert_relative_eq!(u, expected, epsilon = 1e-9, max_relative = 1e-9);
        compared += 1;
    }
    assert!(compared > 1000, "{compared} draws compared");
}

#[test]
fn the_correction_saturates_and_the_resized_circle_has_that_radius() {
    let law = Coordination::new(10.0, 1.5).unwrap();
    // Far ahead of its place behind one neighbour: the largest orbit; far behind: the least.
    assert_eq!(law.correction(0.0, [(-1.0, 0.0)]), 1.5);
    assert_eq!(law.correction(0.0, [(1.0, 0.0)]), -1.5);
    assert_eq!(law.correction(0.3, []), 0.0);
    assert_eq!(law.correction(f64::NAN, [(1.0, 0.0)]), 0.0);
    let circle = Circle::new(6.0).unwrap();
    for u in [-1.5, -0.2, 0.0, 0.7, 1.5] {
        let resized = Resized::new(circle, 6.0, u).unwrap();
        let r = 6.0 + u;
        for a in [0.0, 1.0, 2.5, -2.0] {
            let p = Vec2::new(r * f64::cos(a), r * f64::sin(a));
            approx::assert_abs_diff_eq!(resized.value(&p), 0.0, epsilon = 1e-12);
            assert_eq!(resized.gradient(&p), circle.gradient(&p));
        }
    }
    // An ellipse keeps its shape: semi-axes scaled by (r̄ + u) / r̄, r̄ = √(a b).
    let (a, b) = (8.0, 4.5);
    let ellipse = Ellipse::new(a, b).unwrap();
    let mean = f64::sqrt(a * b);
    let resized = Resized::new(ellipse, mean, 1.2).unwrap();
    let scaled = Ellipse::new(a * (mean + 1.2) / mean, b * (mean + 1.2) / mean).unwrap();
    for p in [
        Vec2::new(3.0, 1.0),
        Vec2::new(-7.0, 2.0),
        Vec2::new(0.5, -6.0),
    ] {
        // The scaled ellipse's φ is (b/a) x² + (a/b) y² − λ² a b: the same as the shifted one.
        approx::assert_relative_eq!(resized.value(&p), scaled.value(&p), max_relative = 1e-12);
    }
    // u = 0 is the path bit for bit.
    let p = Vec2::new(1.234_567, -9.876_543);
    assert_eq!(Resized::unchanged(circle).eval(&p), circle.eval(&p));
    assert_eq!(
        Resized::new(circle, 6.0, 0.0).unwrap().eval(&p),
        circle.eval(&p)
    );
}

#[test]
fn bad_constants_are_refused() {
    assert_eq!(
        Coordination::new(0.0, 1.0),
        Err(GvfError::NotPositive("gain"))
    );
    assert_eq!(
        Coordination::new(1.0, f64::NAN),
        Err(GvfError::NonFinite("max_correction"))
    );
    let circle = Circle::new(6.0).unwrap();
    assert_eq!(
        Resized::new(circle, 6.0, -6.0),
        Err(GvfError::CorrectionOrder)
    );
}
