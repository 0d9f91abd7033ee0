//! The `hybrid` avoidance mode (docs/hybrid-avoidance.md): its octant bookkeeping, the barrier's
//! invariance under a full-rate turn, no entry from head-on approaches that the turn-rate
//! condition allows (where the paper's `ccw` enters), and every switch flagged.

use gvf_core::hybrid::{barrier_bound, barrier_reach, octant, octant_step, turning_clearance};
use gvf_core::math::heading_vector;
use gvf_core::{
    Blend, Circulation, Gains, Guidance, Line, Mode, Obstacle, ObstacleEval, ObstacleState,
    TargetMotion, Unicycle, Vec2, VehicleState,
};
use std::f64::consts::{FRAC_PI_4, FRAC_PI_8, PI, TAU};

#[test]
fn octants_follow_the_bearing_and_steps_wrap() {
    for k in 0..8u8 {
        for r in [1e-3, 1.0, 1e3] {
            let a = f64::from(k) * FRAC_PI_4 + FRAC_PI_8;
            assert_eq!(
                octant(&Vec2::new(r * a.cos(), r * a.sin())),
                k,
                "{k} at {r}"
            );
            assert_eq!(
                octant(&Vec2::new((r * a.cos()) as f32, (r * a.sin()) as f32)),
                k
            );
        }
    }
    assert_eq!(octant_step(7, 0), 1);
    assert_eq!(octant_step(0, 7), -1);
    assert_eq!(octant_step(2, 6), 4);
    assert_eq!(octant_step(6, 1), 3);
    assert_eq!(octant_step(3, 3), 0);
}

/// A static obstacle without wind: turning at the full rate in direction σ keeps the turning
/// centre fixed, so `h_σ` is constant (the barrier's fixed point).
#[test]
fn full_rate_turn_keeps_the_turning_clearance() {
    let (u, r_max, r2) = (1.0, 0.4, 2.0);
    let rho = u / r_max;
    for sigma in [1.0, -1.0] {
        let (mut eta, mut psi) = (Vec2::new(7.0, -3.0), 2.5_f64);
        let h0 = turning_clearance(&eta, &heading_vector(psi), rho, sigma, r2).0;
        let dt = 1e-3;
        for _ in 0..20_000 {
            // Exact arc of the turn over one step.
            let next = psi + sigma * r_max * dt;
            eta += (Vec2::new(next.sin() - psi.sin(), psi.cos() - next.cos())) * (sigma * rho);
            psi = next;
            let h = turning_clearance(&eta, &heading_vector(psi), rho, sigma, r2).0;
            assert!((h - h0).abs() < 1e-9, "σ = {sigma}: h {h} vs {h0}");
        }
    }
}

/// Line `y = 0` through an obstacle at the origin (`R1 = 6`, `R2 = 2`), travelled `+x`.
fn through_obstacle(
    circulation: Circulation,
    r_max: f64,
) -> Guidance<f64, Line<f64>, [Obstacle<f64>; 1]> {
    Guidance::new(
        Line::new(Vec2::zeros(), 0.0).unwrap(),
        TargetMotion::new(Vec2::zeros(), Vec2::zeros(), 0.0, 0.0).unwrap(),
        [Obstacle::new(Vec2::zeros(), 6.0, 2.0)
            .unwrap()
            .with_circulation(circulation)],
        Gains::new(0.5, 1.0, 0.1, 1.0).unwrap(),
        Blend::new(100.0, 1.0).unwrap(),
        1.0,
        Vec2::zeros(),
    )
    .unwrap()
    .with_direction(-1)
    .unwrap()
    .with_max_turn_rate(r_max)
    .unwrap()
}

/// Least `‖q‖ − R2` over 120 s from `start`.
fn least_clearance(
    g: &Guidance<f64, Line<f64>, [Obstacle<f64>; 1]>,
    start: VehicleState<f64>,
) -> f64 {
    let vehicle = Unicycle::new(1.0, Vec2::zeros()).unwrap();
    let (mut latches, mut out) = ([ObstacleState::Free], [ObstacleEval::default()]);
    let (mut s, dt, mut least) = (start, 0.02, f64::INFINITY);
    for k in 0..6_000 {
        (s, _) = vehicle.step(g, f64::from(k) * dt, dt, &s, &mut latches, &mut out);
        least = least.min(s.position.norm() - 2.0);
    }
    least
}

/// Starts on the reactive circle heading straight at the centre, with a turning radius 90 % of
/// the largest the condition `ρ ≤ (R1² − R2²) / (2 R2) = 8 m` allows: `hybrid` never enters the
/// repulsive circle; the paper's `ccw` does from some of the same starts.
#[test]
fn head_on_approaches_never_enter_under_the_turn_rate_condition() {
    let r_max = 1.0 / (0.9 * 8.0);
    let hybrid = through_obstacle(Circulation::Hybrid, r_max);
    let ccw = through_obstacle(Circulation::Ccw, r_max);
    let mut ccw_entries = 0;
    for k in 0..24 {
        for aim in [-0.2, 0.0, 0.2] {
            let b = TAU * f64::from(k) / 24.0;
            let start =
                VehicleState::new(Vec2::new(b.cos(), b.sin()) * 5.99, b + PI + aim).unwrap();
            let h = least_clearance(&hybrid, start);
            assert!(
                h >= 0.0,
                "bearing {b:.3}, aim {aim}: hybrid entered, clearance {h}"
            );
            ccw_entries += usize::from(least_clearance(&ccw, start) < 0.0);
        }
    }
    eprintln!("ccw entered from {ccw_entries} of 72 starts");
    assert!(ccw_entries > 0, "ccw should enter from some head-on start");
}

/// The paper's case 1 from a start where `auto` circles O2 forever: `hybrid` switches a few
/// times, each switch flagged exactly when a latch changes mode or sign, and rejoins the path.
#[test]
fn hybrid_flags_every_switch_and_rejoins_case_1() {
    let g = gvf_testkit::paper::case1()
        .circulation(Circulation::Hybrid)
        .guidance();
    let vehicle = Unicycle::new(1.0, Vec2::zeros()).unwrap();
    let (mut latches, mut out) = ([ObstacleState::Free; 2], [ObstacleEval::default(); 2]);
    let mut s = VehicleState::new(Vec2::new(75.0, -7.5), PI).unwrap();
    let (dt, mut switches, mut circulated) = (0.02, 0, false);
    for k in 0..12_500 {
        let before = latches.map(|l| (l.mode(), l.sign()));
        let (next, ev) = vehicle.step(&g, f64::from(k) * dt, dt, &s, &mut latches, &mut out);
        let changed = before
            .iter()
            .zip(&latches)
            .any(|(b, l)| b.0 != l.mode() || (b.0 == Mode::Circulate && b.1 != l.sign()));
        assert_eq!(
            ev.flags.switched, changed,
            "step {k}: {before:?} -> {latches:?}"
        );
        switches += usize::from(changed);
        circulated |= out.iter().any(|o| o.mode == Mode::Circulate);
        // The integrator's stages take `rate`, which skips the path law while circulating.
        let t = f64::from(k) * dt + dt / 2.0;
        let full = g.evaluate(t, &next, &latches, &mut []).rate;
        assert_eq!(
            g.rate(t, &next, &latches).to_bits(),
            full.to_bits(),
            "step {k}"
        );
        s = next;
    }
    let last = g.evaluate(250.0, &s, &latches, &mut out);
    assert!(
        circulated,
        "the deadlock start should need the circulate mode"
    );
    assert!((1..=8).contains(&switches), "{switches} switches");
    assert!(
        out.iter().all(|o| o.phi_o > 0.0),
        "ends outside the reactive areas"
    );
    assert!(last.phi.abs() < 1e-3, "|φ| at the end {}", last.phi);
}

/// Beyond `barrier_reach` the barrier's bound is at most `−r_max`, so skipping the filter there
/// (as the law does while `|r| ≤ r_max`) changes nothing; a little inside it the bound can bind.
#[test]
fn the_barrier_cannot_bind_beyond_its_reach() {
    let (u, r2) = (1.0, 2.5);
    let mut binds_inside = false;
    for r_max in [0.25, 0.5, 2.0] {
        let rho = u / r_max;
        for drift in [Vec2::zeros(), Vec2::new(0.0, 0.4), Vec2::new(-0.3, -0.5)] {
            let reach = barrier_reach(r2, rho, drift.norm(), r_max);
            for k in 0..72 {
                for j in 0..24 {
                    let b = TAU * f64::from(k) / 72.0;
                    let m = heading_vector(TAU * f64::from(j) / 24.0);
                    for (d, outside) in [(reach, true), (reach * 1.5, true), (r2 + rho, false)] {
                        let q = Vec2::new(b.cos(), b.sin()) * d;
                        for sigma in [1.0, -1.0] {
                            let (h, zh) = turning_clearance(&q, &m, rho, sigma, r2);
                            let Some(bound) = barrier_bound(h, &zh, &m, &drift, u, r_max) else {
                                continue;
                            };
                            if outside {
                                assert!(bound <= -r_max * (1.0 - 1e-12), "{d} m: {bound}");
                            } else {
                                binds_inside |= bound > -r_max;
                            }
                        }
                    }
                }
            }
        }
    }
    assert!(
        binds_inside,
        "inside the reach the bound should bind somewhere"
    );
}
