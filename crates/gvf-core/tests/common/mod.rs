//! Shared helpers: scalar conversion, shape specifications and their strategies, exact motion.

use gvf_core::math::lit;
use gvf_core::{Circle, Ellipse, Line, Placed, Real, Shape, Sinusoid, TargetMotion, Vec2};
use proptest::prelude::*;
use proptest::test_runner::Config;

/// Moderate case count: 256 (gvf-testkit's configuration).
pub fn config() -> Config {
    gvf_testkit::proptest_config(256)
}

/// `T → f64`.
pub fn f<T: Real>(x: T) -> f64 {
    nalgebra::convert_unchecked::<T, f64>(x)
}

/// `Vec2<T> → Vec2<f64>`.
pub fn fv<T: Real>(v: &Vec2<T>) -> Vec2<f64> {
    Vec2::new(f(v.x), f(v.y))
}

/// `(x, y) → Vec2<T>`.
pub fn v2<T: Real>(x: f64, y: f64) -> Vec2<T> {
    Vec2::new(lit(x), lit(y))
}

/// `Vec2<f64> → Vec2<T>`.
pub fn tv<T: Real>(v: &Vec2<f64>) -> Vec2<T> {
    v2(v.x, v.y)
}

/// A built-in path, by its parameters (f64, converted to the scalar under test).
#[derive(Clone, Copy, Debug)]
pub enum ShapeSpec {
    /// [`Line`] through `(x0, y0)` with direction `angle`.
    Line { x0: f64, y0: f64, angle: f64 },
    /// [`Circle`] of radius `r`.
    Circle { r: f64 },
    /// [`Ellipse`] with semi-axes `a`, `b`.
    Ellipse { a: f64, b: f64 },
    /// [`Sinusoid`] `y = amp sin(k x + phase)`.
    Sinusoid { amp: f64, k: f64, phase: f64 },
}

impl ShapeSpec {
    pub fn build<T: Real>(&self) -> Shape<T> {
        match *self {
            Self::Line { x0, y0, angle } => Shape::Line(Line::new(v2(x0, y0), lit(angle)).unwrap()),
            Self::Circle { r } => Shape::Circle(Circle::new(lit(r)).unwrap()),
            Self::Ellipse { a, b } => Shape::Ellipse(Ellipse::new(lit(a), lit(b)).unwrap()),
            Self::Sinusoid { amp, k, phase } => {
                Shape::Sinusoid(Sinusoid::new(lit(amp), lit(k), lit(phase)).unwrap())
            }
        }
    }
}

/// A built-in path placed by an offset and a rotation.
#[derive(Clone, Copy, Debug)]
pub struct PlacedSpec {
    pub shape: ShapeSpec,
    pub offset: (f64, f64),
    pub rotation: f64,
}

impl PlacedSpec {
    pub fn build<T: Real>(&self) -> Placed<Shape<T>, T> {
        Placed::new(
            self.shape.build(),
            v2(self.offset.0, self.offset.1),
            lit(self.rotation),
        )
        .unwrap()
    }
}

pub fn shape_spec() -> impl Strategy<Value = ShapeSpec> {
    prop_oneof![
        (-20.0..20.0, -20.0..20.0, -4.0..4.0).prop_map(|(x0, y0, angle)| ShapeSpec::Line {
            x0,
            y0,
            angle
        }),
        (0.5..30.0).prop_map(|r| ShapeSpec::Circle { r }),
        (0.5..30.0, 0.5..30.0).prop_map(|(a, b)| ShapeSpec::Ellipse { a, b }),
        (0.0..25.0, 0.0..1.0, -4.0..4.0).prop_map(|(amp, k, phase)| ShapeSpec::Sinusoid {
            amp,
            k,
            phase
        }),
    ]
}

/// A shape, unplaced (offset 0, rotation 0) in a quarter of the cases.
pub fn placed_spec() -> impl Strategy<Value = PlacedSpec> {
    (shape_spec(), -20.0..20.0, -20.0..20.0, -4.0..4.0, 0..4u8).prop_map(
        |(shape, ox, oy, rot, plain)| {
            if plain == 0 {
                PlacedSpec {
                    shape,
                    offset: (0.0, 0.0),
                    rotation: 0.0,
                }
            } else {
                PlacedSpec {
                    shape,
                    offset: (ox, oy),
                    rotation: rot,
                }
            }
        },
    )
}

/// A target frame: position, velocity, heading, turn rate (all f64).
#[derive(Clone, Copy, Debug)]
pub struct TargetSpec {
    pub position: (f64, f64),
    pub velocity: (f64, f64),
    pub heading: f64,
    pub turn_rate: f64,
}

impl TargetSpec {
    pub fn build<T: Real>(&self) -> TargetMotion<T> {
        TargetMotion::new(
            v2(self.position.0, self.position.1),
            v2(self.velocity.0, self.velocity.1),
            lit(self.heading),
            lit(self.turn_rate),
        )
        .unwrap()
    }
}

/// Target frames moving at up to `max_speed` per axis and turning at up to `max_turn` rad/s
/// (exactly 0 in a quarter of the cases).
pub fn target_spec(max_speed: f64, max_turn: f64) -> impl Strategy<Value = TargetSpec> {
    (
        -10.0..10.0,
        -10.0..10.0,
        -max_speed..max_speed,
        -max_speed..max_speed,
        -4.0..4.0,
        -max_turn..max_turn,
        0..4u8,
    )
        .prop_map(|(x, y, vx, vy, heading, w, still)| TargetSpec {
            position: (x, y),
            velocity: (vx, vy),
            heading,
            turn_rate: if still == 0 { 0.0 } else { w },
        })
}

/// The exact unicycle motion (3) over `h` seconds (h may be negative) with constant rate `r`:
/// `η(h) = η + w h + u ∫₀ʰ m(ψ + r s) ds`, `ψ(h) = ψ + r h`.
pub fn advance(
    eta: &Vec2<f64>,
    psi: f64,
    u: f64,
    w: &Vec2<f64>,
    r: f64,
    h: f64,
) -> (Vec2<f64>, f64) {
    let psi1 = psi + r * h;
    let arc = if (r * h).abs() < 1e-6 {
        // Second-order series of the integral; the remainder is O((r h)² h).
        let mid = psi + 0.5 * r * h;
        Vec2::new(mid.cos(), mid.sin()) * h
    } else {
        Vec2::new(psi1.sin() - psi.sin(), psi.cos() - psi1.cos()) / r
    };
    (eta + w * h + arc * u, psi1)
}

/// The angle of `v`, rad.
pub fn angle(v: &Vec2<f64>) -> f64 {
    v.y.atan2(v.x)
}

/// `a − b` wrapped into `(−π, π]`.
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = a - b;
    d.sin().atan2(d.cos())
}

/// Central difference of an angle sampled at `t − h` and `t + h`, unwrapped.
pub fn angle_rate_fd(before: &Vec2<f64>, after: &Vec2<f64>, h: f64) -> f64 {
    angle_diff(angle(after), angle(before)) / (2.0 * h)
}
