//! Zero-level-set extraction: shapes, clipping, orientation, saddles and bad arguments.

use gvf_core::{Circle, Ellipse, LevelSet, LevelSetEval, Mat2, Sinusoid, Vec2};
use gvf_sim::contour::{ContourError, zero_level_set};

/// `φ = φ₁ φ₂` for two circles: zero on both circles, a formula-free custom level set.
struct TwoCircles {
    a: Vec2<f64>,
    b: Vec2<f64>,
    r: f64,
}

impl LevelSet<f64> for TwoCircles {
    fn eval(&self, p: &Vec2<f64>) -> LevelSetEval<f64> {
        let (da, db) = (p - self.a, p - self.b);
        let (f1, f2) = (
            da.norm_squared() - self.r * self.r,
            db.norm_squared() - self.r * self.r,
        );
        let (g1, g2) = (da * 2.0, db * 2.0);
        let h = Mat2::identity() * 2.0;
        LevelSetEval {
            value: f1 * f2,
            gradient: g1 * f2 + g2 * f1,
            hessian: h * f2 + h * f1 + g1 * g2.transpose() + g2 * g1.transpose(),
        }
    }
}

#[test]
fn circle_is_one_closed_ccw_polyline_on_the_radius() {
    let c = Circle::new(6.0).unwrap();
    let lines = zero_level_set(&c, [-10.0, 10.0], [-10.0, 10.0], 80, true).unwrap();
    assert_eq!(lines.len(), 1);
    let l = &lines[0];
    assert!(l.closed);
    assert_eq!(l.points.first(), l.points.last());
    for p in &l.points {
        let r = p[0].hypot(p[1]);
        assert!((r - 6.0).abs() < 1e-3, "r = {r}");
    }
    let len = l.length();
    assert!(
        (len - 2.0 * std::f64::consts::PI * 6.0).abs() < 0.01 * len,
        "length {len}"
    );
    // Counter-clockwise: positive signed area.
    let area: f64 = l
        .points
        .windows(2)
        .map(|w| w[0][0] * w[1][1] - w[1][0] * w[0][1])
        .sum::<f64>()
        / 2.0;
    assert!(area > 0.0);
}

#[test]
fn refinement_beats_interpolation() {
    let c = Circle::new(6.0).unwrap();
    let err = |refine| {
        let l = &zero_level_set(&c, [-10.0, 10.0], [-10.0, 10.0], 40, refine).unwrap()[0];
        l.points
            .iter()
            .map(|p| (p[0].hypot(p[1]) - 6.0).abs())
            .fold(0.0, f64::max)
    };
    assert!(
        err(true) < 0.1 * err(false),
        "{} vs {}",
        err(true),
        err(false)
    );
}

#[test]
fn sinusoid_is_one_open_polyline_across_the_box() {
    let s = Sinusoid::new(20.0, 2.0 * std::f64::consts::PI / 25.0, 0.0).unwrap();
    let lines = zero_level_set(&s, [-50.0, 50.0], [-30.0, 30.0], 200, true).unwrap();
    assert_eq!(lines.len(), 1);
    let l = &lines[0];
    assert!(!l.closed);
    let (a, b) = (l.points[0], *l.points.last().unwrap());
    let (lo, hi) = if a[0] < b[0] { (a, b) } else { (b, a) };
    assert!(
        (lo[0] + 50.0).abs() < 1e-9 && (hi[0] - 50.0).abs() < 1e-9,
        "{lo:?} {hi:?}"
    );
    for p in &l.points {
        assert!(s.value(&Vec2::new(p[0], p[1])).abs() < 1e-3, "{p:?}");
    }
    // With s = +1 the field travels along E∇φ = [−1, −A k cos]: toward −x.
    assert!(a[0] > b[0]);
}

#[test]
fn ellipse() {
    let e = Ellipse::new(8.0, 3.0).unwrap();
    let lines = zero_level_set(&e, [-10.0, 10.0], [-5.0, 5.0], 100, true).unwrap();
    assert_eq!(lines.len(), 1);
    assert!(lines[0].closed);
    for p in &lines[0].points {
        let q = (p[0] / 8.0).powi(2) + (p[1] / 3.0).powi(2);
        assert!((q - 1.0).abs() < 1e-4, "{p:?}");
    }
}

#[test]
fn two_disjoint_circles() {
    let f = TwoCircles {
        a: Vec2::new(-5.0, 0.0),
        b: Vec2::new(5.0, 1.0),
        r: 3.0,
    };
    let lines = zero_level_set(&f, [-10.0, 10.0], [-6.0, 6.0], 120, true).unwrap();
    assert_eq!(lines.len(), 2);
    for l in &lines {
        assert!(l.closed);
        let len = l.length();
        assert!(
            (len - 2.0 * std::f64::consts::PI * 3.0).abs() < 0.05,
            "{len}"
        );
    }
}

#[test]
fn clipped_circle_is_open() {
    let c = Circle::new(6.0).unwrap();
    let lines = zero_level_set(&c, [0.0, 10.0], [-10.0, 10.0], 50, true).unwrap();
    assert_eq!(lines.len(), 1);
    let l = &lines[0];
    assert!(!l.closed);
    for p in [l.points[0], *l.points.last().unwrap()] {
        assert!(
            p[0].abs() < 1e-9 && (p[1].abs() - 6.0).abs() < 1e-6,
            "{p:?}"
        );
    }
}

#[test]
fn curve_outside_the_box_gives_nothing() {
    let c = Circle::new(6.0).unwrap();
    assert!(
        zero_level_set(&c, [20.0, 30.0], [20.0, 30.0], 50, true)
            .unwrap()
            .is_empty()
    );
    // Entirely inside the curve, too.
    assert!(
        zero_level_set(&c, [-1.0, 1.0], [-1.0, 1.0], 50, true)
            .unwrap()
            .is_empty()
    );
}

#[test]
fn works_through_dyn() {
    let c: &dyn LevelSet<f64> = &Circle::new(2.0).unwrap();
    assert_eq!(
        zero_level_set(c, [-3.0, 3.0], [-3.0, 3.0], 30, false)
            .unwrap()
            .len(),
        1
    );
}

#[test]
fn bad_arguments() {
    let c = Circle::new(6.0).unwrap();
    assert_eq!(
        zero_level_set(&c, [1.0, 0.0], [0.0, 1.0], 10, true),
        Err(ContourError::Bounds)
    );
    assert_eq!(
        zero_level_set(&c, [0.0, f64::NAN], [0.0, 1.0], 10, true),
        Err(ContourError::Bounds)
    );
    assert_eq!(
        zero_level_set(&c, [0.0, 1.0], [0.0, 1.0], 0, true),
        Err(ContourError::Cells(0))
    );
}

#[test]
fn saddle_is_resolved_by_the_centre() {
    // φ = x y − ε: a hyperbola near the origin; the cell around (0, 0) is a saddle.
    struct Saddle(f64);
    impl LevelSet<f64> for Saddle {
        fn eval(&self, p: &Vec2<f64>) -> LevelSetEval<f64> {
            LevelSetEval {
                value: p.x * p.y - self.0,
                gradient: Vec2::new(p.y, p.x),
                hessian: Mat2::new(0.0, 1.0, 1.0, 0.0),
            }
        }
    }
    for eps in [0.01, -0.01] {
        let lines = zero_level_set(&Saddle(eps), [-1.0, 1.0], [-1.0, 1.0], 1, false).unwrap();
        assert_eq!(lines.len(), 2, "eps {eps}");
        for l in &lines {
            // Each branch stays in one quadrant pair: x y has the sign of eps throughout.
            for p in &l.points {
                assert!(p[0] * p[1] * eps >= 0.0, "eps {eps}: {p:?}");
            }
        }
    }
}
