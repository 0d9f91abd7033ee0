//! The analytic rates of the laws against finite differences along the actual motion: the
//! vehicle flies the exact unicycle arc (3) with a constant turn rate, the target frame moves and
//! turns exactly ([`TargetMotion::state_at`]), obstacles move at constant velocity; the field
//! angles are sampled at `t ± h` in f64 and unwrapped.
//!
//! - `ψ̇_pd` (angle rate of `m_pd` in the target frame) and `ψ̇_od` (of `m_od` in `I`);
//! - with `r = r_pd`, the heading error `θ_pr − ψ_pd` has rate `−k_p2 sin(θ_pr − ψ_pd)`, in a
//!   moving and rotating frame: this checks the drift term `d` of (19);
//! - with `r = r_od`, the obstacle heading error has rate `−k_o2 sin(θ_or − ψ_od)`.

use crate::common::{
    PlacedSpec, TargetSpec, advance, angle, angle_diff, angle_rate_fd, config, f, fv, placed_spec,
    target_spec, tv, v2,
};
use gvf_core::frame::FrameState;
use gvf_core::law::{PathTerms, path_law};
use gvf_core::math::{heading_vector, lit};
use gvf_core::obstacle::{AvoidanceTerms, avoidance_law};
use gvf_core::{LevelSet, Obstacle, Real, Vec2};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// One state of the path law: path, frame, vehicle, gains.
#[derive(Clone, Copy, Debug)]
struct PathCase {
    path: PlacedSpec,
    target: TargetSpec,
    /// Vehicle position in target-frame coordinates at `t`, m.
    p: (f64, f64),
    psi: f64,
    u: f64,
    wind: (f64, f64),
    k_p1: f64,
    k_p2: f64,
    s: f64,
    t: f64,
}

fn path_case() -> impl Strategy<Value = PathCase> {
    (
        placed_spec(),
        target_spec(0.4, 0.1),
        (-40.0..40.0, -40.0..40.0),
        -4.0..4.0,
        1.0..3.0,
        (-0.3..0.3, -0.3..0.3),
        (0.0..1.0, 0.1..3.0),
        prop::bool::ANY,
        0.0..20.0,
    )
        .prop_map(
            |(path, target, p, psi, u, wind, (k_p1, k_p2), s, t)| PathCase {
                path,
                target,
                p,
                psi,
                u,
                wind,
                // k_p1 is 1/[φ]²: scale it down for the quadratic shapes so that both terms of (14)
                // matter.
                k_p1: match path.shape {
                    crate::common::ShapeSpec::Circle { .. }
                    | crate::common::ShapeSpec::Ellipse { .. } => k_p1 * 0.01,
                    _ => k_p1,
                },
                k_p2,
                s: if s { 1.0 } else { -1.0 },
                t,
            },
        )
}

impl PathCase {
    fn frame<T: Real>(&self, t: f64) -> FrameState<T> {
        self.target.build::<T>().state_at(lit(t))
    }
    /// The vehicle `(η, ψ)` at `t`, f64.
    fn vehicle(&self) -> (Vec2<f64>, f64) {
        (
            self.frame::<f64>(self.t)
                .to_world(&Vec2::new(self.p.0, self.p.1)),
            self.psi,
        )
    }
    /// The law at time `t`, vehicle `(eta, psi)`, scalar `T`.
    fn law<T: Real>(&self, t: f64, eta: &Vec2<f64>, psi: f64) -> PathTerms<T> {
        let path = self.path.build::<T>();
        let eps = T::default_epsilon().sqrt();
        path_law(
            &path,
            lit(self.s),
            lit(self.k_p1),
            lit(self.k_p2),
            &self.frame::<T>(t),
            &tv(eta),
            &heading_vector(lit(psi)),
            lit(self.u),
            &v2(self.wind.0, self.wind.1),
            eps,
        )
    }
    /// The f64 law at `t ± h` along the motion with constant rate `r`.
    fn along(&self, r: f64, h: f64) -> (PathTerms<f64>, PathTerms<f64>) {
        let (eta, psi) = self.vehicle();
        let w = Vec2::new(self.wind.0, self.wind.1);
        let (eta_m, psi_m) = advance(&eta, psi, self.u, &w, r, -h);
        let (eta_p, psi_p) = advance(&eta, psi, self.u, &w, r, h);
        (
            self.law(self.t - h, &eta_m, psi_m),
            self.law(self.t + h, &eta_p, psi_p),
        )
    }
    /// `‖∇φ(p)‖` at the case's point.
    fn gradient_norm(&self) -> f64 {
        self.path
            .build::<f64>()
            .gradient(&Vec2::new(self.p.0, self.p.1))
            .norm()
    }
}

fn check_psi_dot_pd<T: Real>(case: &PathCase, r: f64, tol: f64) -> Result<(), TestCaseError> {
    prop_assume!(case.gradient_norm() > 0.2);
    let (eta, psi) = case.vehicle();
    let at = case.law::<T>(case.t, &eta, psi);
    prop_assume!(!at.singular);
    let h = 1e-5;
    let (before, after) = case.along(r, h);
    let fd = angle_rate_fd(&before.m_pd, &after.m_pd, h);
    // Rounding of ψ̇ = (m × ṁ)/‖m‖² is relative to ‖ṁ‖/‖m‖; take ṁ from the same differences.
    let m = fv(&at.m_pd);
    let m_dot = (after.m_pd - before.m_pd) / (2.0 * h);
    let scale = 1.0 + m_dot.norm() / m.norm();
    let got = f(at.psi_dot_pd);
    prop_assert!(
        (got - fd).abs() <= tol * scale,
        "ψ̇_pd = {got}, FD {fd}, scale {scale}, {case:?}"
    );
    Ok(())
}

fn check_r_pd<T: Real>(case: &PathCase, tol: f64) -> Result<(), TestCaseError> {
    prop_assume!(case.gradient_norm() > 0.2);
    let (eta, psi) = case.vehicle();
    let at = case.law::<T>(case.t, &eta, psi);
    prop_assume!(!at.singular && !at.infeasible);
    let r = f(at.r_pd);
    let m_pr = fv(&at.m_pr);
    prop_assume!(m_pr.norm() > 0.2 && r.abs() < 20.0);
    let h = 1e-5;
    let (before, after) = case.along(r, h);
    let err = |t: &PathTerms<f64>| angle_diff(angle(&t.m_pr), angle(&t.m_pd));
    let fd = angle_diff(err(&after), err(&before)) / (2.0 * h);
    let want = -case.k_p2 * f(at.sin_error);
    // An error δr in r_pd changes θ̇_pr by δr u (m̂_pr · Rᵀ m)/‖m_pr‖.
    let scale = 1.0 + case.k_p2 + (1.0 + r.abs()) * case.u / m_pr.norm();
    prop_assert!(
        (fd - want).abs() <= tol * scale,
        "heading-error rate {fd}, want −k_p2 sin = {want}, r_pd = {r}, {case:?}"
    );
    Ok(())
}

/// One state of the avoidance law.
#[derive(Clone, Copy, Debug)]
struct ObstacleCase {
    center: (f64, f64),
    velocity: (f64, f64),
    r1: f64,
    /// Vehicle position relative to the obstacle centre at `t`, in units of `R1`.
    q: (f64, f64),
    psi: f64,
    u: f64,
    wind: (f64, f64),
    k_o1: f64,
    k_o2: f64,
    sign: f64,
    t: f64,
}

fn obstacle_case() -> impl Strategy<Value = ObstacleCase> {
    (
        (-30.0..30.0, -30.0..30.0),
        (-0.5..0.5, -0.5..0.5),
        2.0..15.0,
        (-1.5..1.5, -1.5..1.5),
        -4.0..4.0,
        1.0..3.0,
        (-0.3..0.3, -0.3..0.3),
        (0.0..0.5, 0.1..3.0),
        prop::bool::ANY,
        0.0..20.0,
    )
        .prop_map(
            |(center, velocity, r1, q, psi, u, wind, (k_o1, k_o2), s, t)| ObstacleCase {
                center,
                velocity,
                r1,
                q,
                psi,
                u,
                wind,
                // k_o1 is 1/m²: scale by 1/R1² so that both terms of (21) matter.
                k_o1: k_o1 / (r1 * r1),
                k_o2,
                sign: if s { 1.0 } else { -1.0 },
                t,
            },
        )
}

impl ObstacleCase {
    fn obstacle<T: Real>(&self) -> Obstacle<T> {
        Obstacle::new(
            v2(self.center.0, self.center.1),
            lit(self.r1),
            lit(self.r1 * 0.5),
        )
        .unwrap()
        .with_velocity(v2(self.velocity.0, self.velocity.1))
        .unwrap()
    }
    fn vehicle(&self) -> (Vec2<f64>, f64) {
        let c = self.obstacle::<f64>().center_at(self.t);
        (c + Vec2::new(self.q.0, self.q.1) * self.r1, self.psi)
    }
    /// The avoidance law at `(t, η, ψ)` and the relative velocity `m_or` it used.
    fn law<T: Real>(&self, t: f64, eta: &Vec2<f64>, psi: f64) -> (AvoidanceTerms<T>, Vec2<T>) {
        let o = self.obstacle::<T>();
        let (t, eta) = (lit::<T>(t), tv::<T>(eta));
        let q = eta - o.center_at(t);
        let m = heading_vector(lit::<T>(psi));
        let u = lit::<T>(self.u);
        let m_or = m * u + v2(self.wind.0, self.wind.1) - o.velocity();
        let terms = avoidance_law(
            &q,
            o.phi(t, &eta),
            &m_or,
            &m,
            u,
            lit(self.sign),
            lit(self.k_o1),
            lit(self.k_o2),
            T::default_epsilon().sqrt(),
        );
        (terms, m_or)
    }
    fn along(&self, r: f64, h: f64) -> [(AvoidanceTerms<f64>, Vec2<f64>); 2] {
        let (eta, psi) = self.vehicle();
        let w = Vec2::new(self.wind.0, self.wind.1);
        [-h, h].map(|dt| {
            let (e, p) = advance(&eta, psi, self.u, &w, r, dt);
            self.law(self.t + dt, &e, p)
        })
    }
}

fn check_psi_dot_od<T: Real>(case: &ObstacleCase, r: f64, tol: f64) -> Result<(), TestCaseError> {
    prop_assume!(case.q.0.hypot(case.q.1) > 0.05);
    let (eta, psi) = case.vehicle();
    let (at, _) = case.law::<T>(case.t, &eta, psi);
    prop_assume!(!at.singular);
    let h = 1e-5;
    let [(before, _), (after, _)] = case.along(r, h);
    let fd = angle_rate_fd(&before.m_od, &after.m_od, h);
    let m_dot = (after.m_od - before.m_od) / (2.0 * h);
    let scale = 1.0 + m_dot.norm() / fv(&at.m_od).norm();
    let got = f(at.psi_dot_od);
    prop_assert!(
        (got - fd).abs() <= tol * scale,
        "ψ̇_od = {got}, FD {fd}, scale {scale}, {case:?}"
    );
    Ok(())
}

fn check_r_od<T: Real>(case: &ObstacleCase, tol: f64) -> Result<(), TestCaseError> {
    prop_assume!(case.q.0.hypot(case.q.1) > 0.05);
    let (eta, psi) = case.vehicle();
    let (at, m_or) = case.law::<T>(case.t, &eta, psi);
    prop_assume!(!at.singular);
    let r = f(at.r_od);
    let m_or = fv(&m_or);
    prop_assume!(m_or.norm() > 0.2 && r.abs() < 20.0);
    let h = 1e-5;
    let [before, after] = case.along(r, h);
    let err =
        |(t, m_or): &(AvoidanceTerms<f64>, Vec2<f64>)| angle_diff(angle(m_or), angle(&t.m_od));
    let fd = angle_diff(err(&after), err(&before)) / (2.0 * h);
    let want = -case.k_o2 * angle_diff(angle(&m_or), angle(&fv(&at.m_od))).sin();
    let scale = 1.0 + case.k_o2 + (1.0 + r.abs()) * case.u / m_or.norm();
    prop_assert!(
        (fd - want).abs() <= tol * scale,
        "obstacle heading-error rate {fd}, want {want}, {case:?}"
    );
    Ok(())
}

macro_rules! rate_tests {
    ($name:ident, $T:ty, $tol:expr) => {
        mod $name {
            use super::*;
            type T = $T;

            proptest! {
                #![proptest_config(config())]

                #[test]
                fn psi_dot_pd_is_the_rate_of_the_field_angle(case in path_case(), r in -1.0..1.0f64) {
                    check_psi_dot_pd::<T>(&case, r, $tol)?;
                }

                #[test]
                fn r_pd_makes_the_heading_error_decay_at_k_p2(case in path_case()) {
                    check_r_pd::<T>(&case, $tol)?;
                }

                #[test]
                fn psi_dot_od_is_the_rate_of_the_field_angle(case in obstacle_case(), r in -1.0..1.0f64) {
                    check_psi_dot_od::<T>(&case, r, $tol)?;
                }

                #[test]
                fn r_od_makes_the_heading_error_decay_at_k_o2(case in obstacle_case()) {
                    check_r_od::<T>(&case, $tol)?;
                }
            }
        }
    };
}

rate_tests!(single, f32, 1e-3);
rate_tests!(double, f64, 1e-6);

/// The drift term `d` matters: in a rotating frame whose velocity turns with it, dropping `d`
/// (the paper's (19), exact only for `ω_T = 0`, `v̇_T = 0`) leaves a heading-error rate that is
/// not `−k_p2 sin(θ_pr − ψ_pd)`. Guards the finite-difference check above against being blind.
#[test]
fn rotating_frame_needs_the_drift_term() {
    let case = PathCase {
        path: PlacedSpec {
            shape: crate::common::ShapeSpec::Ellipse { a: 10.0, b: 6.0 },
            offset: (1.0, -2.0),
            rotation: 0.3,
        },
        target: TargetSpec {
            position: (2.0, 3.0),
            velocity: (0.3, 0.1),
            heading: 0.2,
            turn_rate: 0.05,
        },
        p: (14.0, 3.0),
        psi: 2.0,
        u: 1.0,
        wind: (0.1, -0.05),
        k_p1: 0.01,
        k_p2: 1.0,
        s: 1.0,
        t: 7.0,
    };
    let (eta, psi) = case.vehicle();
    let at = case.law::<f64>(case.t, &eta, psi);
    assert!(!at.singular && !at.infeasible);
    let want = -case.k_p2 * at.sin_error;
    let rate = |r: f64| {
        let (b, a) = case.along(r, 1e-5);
        let err = |t: &PathTerms<f64>| angle_diff(angle(&t.m_pr), angle(&t.m_pd));
        angle_diff(err(&a), err(&b)) / 2e-5
    };
    assert!(
        (rate(at.r_pd) - want).abs() < 1e-7,
        "{} vs {want}",
        rate(at.r_pd)
    );
    // The paper's (19) without d.
    let frame = case.frame::<f64>(case.t);
    let m_t = frame.rotation().apply_inv(&heading_vector(psi));
    let r_paper = at.m_pr.norm_squared() * (at.psi_dot_pd - case.k_p2 * at.sin_error)
        / (case.u * at.m_pr.dot(&m_t));
    assert!(
        (rate(r_paper) - want).abs() > 1e-3,
        "without d: {} vs {want}",
        rate(r_paper)
    );
}
