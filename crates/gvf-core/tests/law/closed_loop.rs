//! Closed loop without obstacles (f64, RK4 with continuous feedback): the heading error
//! `θ = θ_pr − ψ_pd` follows the exact solution of `θ̇ = −k_p2 sin θ`,
//! `tan(θ/2) = tan(θ₀/2) e^{−k_p2 t}`, and `|φ| → 0`; with wind the guidance does not know, it
//! does not vanish. Plus the paper's case 2 with obstacles, approached from the north.

use gvf_core::{
    Blend, Circle, Ellipse, Gains, Guidance, LevelSet, Obstacle, ObstacleEval, Placed, Region,
    Sinusoid, TargetMotion, Unicycle, Vec2, VehicleState,
};

/// What a run measured.
#[derive(Debug)]
struct Run {
    /// `max_k |θ_k − θ_exact(t_k)|`, rad.
    max_deviation: f64,
    /// The heading error at the end, rad.
    final_error: f64,
    /// `|φ|` over the last 5 s.
    tail_phi: f64,
}

fn run<L: LevelSet<f64>>(
    guidance: &Guidance<f64, L, [Obstacle<f64>; 0]>,
    vehicle: &Unicycle<f64>,
    start: VehicleState<f64>,
    dt: f64,
    duration: f64,
) -> Run {
    let k_p2 = guidance.gains().k_p2;
    let mut state = start;
    let steps = (duration / dt).round() as usize;
    let mut theta0 = None;
    let (mut max_deviation, mut tail_phi) = (0.0f64, 0.0f64);
    for k in 0..steps {
        let t = k as f64 * dt;
        let (next, ev) = vehicle.step(guidance, t, dt, &state, &mut [], &mut []);
        assert!(
            !ev.flags.singular && !ev.flags.infeasible,
            "t = {t}: {ev:?}"
        );
        let theta = ev.heading_error();
        let theta0 = *theta0.get_or_insert(theta);
        let exact = 2.0 * ((theta0 / 2.0).tan() * (-k_p2 * t).exp()).atan();
        max_deviation = max_deviation.max((theta - exact).abs());
        if t > duration - 5.0 {
            tail_phi = tail_phi.max(ev.phi.abs());
        }
        state = next;
    }
    let last = guidance.evaluate(duration, &state, &[], &mut []);
    Run {
        max_deviation,
        final_error: last.heading_error(),
        tail_phi: tail_phi.max(last.phi.abs()),
    }
}

fn gains(k_p1: f64) -> Gains<f64> {
    Gains::new(k_p1, 1.0, 0.1, 1.0).unwrap()
}

fn blend() -> Blend<f64> {
    Blend::new(100.0, 1.0).unwrap()
}

fn assert_converges(name: &str, r: &Run) {
    eprintln!("{name}: {r:?}");
    assert!(
        r.max_deviation < 1e-8,
        "{name}: heading error off the exact decay by {}",
        r.max_deviation
    );
    assert!(
        r.final_error.abs() < 1e-10,
        "{name}: final heading error {}",
        r.final_error
    );
    assert!(
        r.tail_phi < 1e-8,
        "{name}: |φ| over the last 5 s up to {}",
        r.tail_phi
    );
}

/// Case 1's path, static target: `φ = p_y − 20 sin(2π p_x / 25)`, `k_p1 = 1`.
#[test]
fn static_sinusoid_error_decays_exactly() {
    let path = Sinusoid::new(20.0, 2.0 * core::f64::consts::PI / 25.0, 0.0).unwrap();
    let g = Guidance::new(
        path,
        TargetMotion::fixed(),
        [],
        gains(1.0),
        blend(),
        1.0,
        Vec2::zeros(),
    )
    .unwrap();
    let vehicle = Unicycle::new(1.0, Vec2::zeros()).unwrap();
    let r = run(
        &g,
        &vehicle,
        VehicleState::new(Vec2::new(10.0, 35.0), 0.3).unwrap(),
        0.01,
        60.0,
    );
    assert_converges("static sinusoid", &r);
}

/// Case 2's path: a circle of 6 m about a target moving at 0.3 m/s, `k_p1 = 0.1`.
#[test]
fn moving_circle_error_decays_exactly() {
    let target = TargetMotion::new(Vec2::zeros(), Vec2::new(0.3, 0.0), 0.0, 0.0).unwrap();
    let g = Guidance::new(
        Circle::new(6.0).unwrap(),
        target,
        [],
        gains(0.1),
        blend(),
        1.0,
        Vec2::zeros(),
    )
    .unwrap();
    let vehicle = Unicycle::new(1.0, Vec2::zeros()).unwrap();
    let r = run(
        &g,
        &vehicle,
        VehicleState::new(Vec2::new(20.0, 15.0), 2.5).unwrap(),
        0.01,
        60.0,
    );
    assert_converges("moving circle", &r);
}

/// A placed ellipse in a frame that moves and turns at `ω_T = 0.05 rad/s` (so `v̇_T ≠ 0`): only
/// the drift term `d` of (19) makes the decay exact.
#[test]
fn rotating_ellipse_error_decays_exactly() {
    let target = TargetMotion::new(Vec2::new(-3.0, 2.0), Vec2::new(0.15, 0.05), 0.4, 0.05).unwrap();
    let path = Placed::new(Ellipse::new(10.0, 6.0).unwrap(), Vec2::new(1.0, -0.5), 0.3).unwrap();
    let g = Guidance::new(path, target, [], gains(0.1), blend(), 1.0, Vec2::zeros()).unwrap();
    let vehicle = Unicycle::new(1.0, Vec2::zeros()).unwrap();
    let r = run(
        &g,
        &vehicle,
        VehicleState::new(Vec2::new(6.0, 9.0), -2.0).unwrap(),
        0.01,
        60.0,
    );
    assert_converges("rotating ellipse", &r);
}

/// The same ellipse at `dt = 0.02`, the paper's step.
#[test]
fn rotating_ellipse_at_paper_step() {
    let target = TargetMotion::new(Vec2::zeros(), Vec2::zeros(), 0.0, -0.05).unwrap();
    let g = Guidance::new(
        Ellipse::new(10.0, 6.0).unwrap(),
        target,
        [],
        gains(0.1),
        blend(),
        1.0,
        Vec2::zeros(),
    )
    .unwrap();
    let vehicle = Unicycle::new(1.0, Vec2::zeros()).unwrap();
    let r = run(
        &g,
        &vehicle,
        VehicleState::new(Vec2::new(-4.0, 9.0), 1.0).unwrap(),
        0.02,
        60.0,
    );
    assert_converges("rotating ellipse, dt 0.02", &r);
}

const WIND: Vec2<f64> = Vec2::new(0.2, -0.1);

/// Wind known to the guidance (`w` in (13) equals the true wind): still exact.
#[test]
fn known_wind_error_decays_exactly() {
    let target = TargetMotion::new(Vec2::zeros(), Vec2::new(0.3, 0.0), 0.0, 0.0).unwrap();
    let g = Guidance::new(
        Circle::new(6.0).unwrap(),
        target,
        [],
        gains(0.1),
        blend(),
        1.0,
        WIND,
    )
    .unwrap();
    let vehicle = Unicycle::new(1.0, WIND).unwrap();
    let r = run(
        &g,
        &vehicle,
        VehicleState::new(Vec2::new(20.0, 15.0), 2.5).unwrap(),
        0.01,
        60.0,
    );
    assert_converges("known wind", &r);
}

/// Wind unknown to the guidance (it assumes `w = 0`): the law's model of `m_pr` is wrong, so the
/// decay is not exact and the vehicle settles off the path. Measured, not a property to hold.
#[test]
fn unknown_wind_leaves_an_error() {
    let target = TargetMotion::new(Vec2::zeros(), Vec2::new(0.3, 0.0), 0.0, 0.0).unwrap();
    let g = Guidance::new(
        Circle::new(6.0).unwrap(),
        target,
        [],
        gains(0.1),
        blend(),
        1.0,
        Vec2::zeros(),
    )
    .unwrap();
    let vehicle = Unicycle::new(1.0, WIND).unwrap();
    let mut state = VehicleState::new(Vec2::new(20.0, 15.0), 2.5).unwrap();
    let (dt, duration) = (0.01f64, 60.0);
    let steps = (duration / dt).round() as usize;
    let (mut tail_phi, mut tail_true_error) = (0.0f64, 0.0f64);
    for k in 0..steps {
        let t = k as f64 * dt;
        let (next, ev) = vehicle.step(&g, t, dt, &state, &mut [], &mut []);
        assert!(ev.rate.is_finite() && ev.phi.is_finite());
        // The true relative velocity, in I: u m + w − v_T.
        let true_m_pr =
            Vec2::new(state.heading.cos(), state.heading.sin()) + WIND - target.velocity;
        let true_error = gvf_core::math::angle_between(&ev.m_pd, &true_m_pr);
        if t > duration - 20.0 {
            tail_phi = tail_phi.max(ev.phi.abs());
            tail_true_error = tail_true_error.max(true_error.abs());
        }
        state = next;
    }
    eprintln!(
        "unknown wind {WIND:?}: over the last 20 s max |φ| = {tail_phi:.3e} m², max |true heading error| = {tail_true_error:.3e} rad"
    );
    assert!(tail_phi.is_finite() && tail_true_error.is_finite());
    assert!(
        tail_phi > 1e-3,
        "the unknown wind was expected to leave a visible error"
    );
}

/// The paper's case 2 (guidance-math.md, "Paper scenarios") approached from the north, as in the
/// known-behaviour list: heading south from (40, 70) it crosses O2's reactive area, then O1's,
/// stays out of both repulsive circles and encloses the target (`|φ| < 1e-8`).
#[test]
fn case_2_from_the_north() {
    let g = gvf_testkit::paper::case2().guidance();
    let vehicle = Unicycle::new(1.0, Vec2::zeros()).unwrap();
    let mut state =
        VehicleState::new(Vec2::new(40.0, 70.0), -core::f64::consts::FRAC_PI_2).unwrap();
    let (mut latches, mut out) = (
        [gvf_core::ObstacleState::default(); 2],
        [ObstacleEval::default(); 2],
    );
    let dt = 0.02;
    let mut clearance = [f64::INFINITY; 2];
    let mut entered_reactive = [false; 2];
    for k in 0..22_500 {
        let t = f64::from(k) * dt;
        let ev;
        (state, ev) = vehicle.step(&g, t, dt, &state, &mut latches, &mut out);
        assert!(ev.rate.is_finite());
        for (i, o) in g.obstacles().iter().enumerate() {
            let d = (state.position - o.center_at(t + dt)).norm() - o.repulsive_radius();
            clearance[i] = clearance[i].min(d);
            entered_reactive[i] |= out[i].region != Region::Safe;
        }
    }
    let last = g.evaluate(450.0, &state, &latches, &mut out);
    eprintln!(
        "case 2 from (40, 70) heading south: repulsive clearance {clearance:?} m, reactive entered {entered_reactive:?}, final φ {:.3e}",
        last.phi
    );
    assert!(
        clearance.iter().all(|&c| c > 0.0),
        "entered a repulsive circle: {clearance:?}"
    );
    assert!(last.phi.abs() < 1e-8, "final φ {}", last.phi);
}
