//! The law under a first-order turn-rate lag (docs/real-vehicles.md): the lead inverts the lag
//! (the lagged plant flies the ideal law's rate), the ideal vehicle is unchanged bit for bit,
//! the barrier's margin bounds a simulated lagged turn, and the lag-aware barrier keeps a
//! lagged, sampled vehicle out of the repulsive circle from every start the margin calls
//! avoidable.

use gvf_core::math::{heading_vector, perp};
use gvf_core::{
    Blend, Circulation, Gains, Guidance, Lag, Line, Obstacle, ObstacleEval, ObstacleState,
    Sinusoid, TargetMotion, Vec2, VehicleState,
};
use std::f64::consts::TAU;

/// The plant `η̇ = u m + w`, `ψ̇ = r_a`, `τ ṙ_a + r_a = r_c` (clamped to `±r_max`), one RK4
/// step with `r_c = command(t, state, r_a)` at every stage.
fn lagged_step(
    u: f64,
    tau: f64,
    r_max: f64,
    t: f64,
    dt: f64,
    x: (VehicleState<f64>, f64),
    mut command: impl FnMut(f64, &VehicleState<f64>, f64) -> f64,
) -> (VehicleState<f64>, f64) {
    let mut f = |t: f64, s: &VehicleState<f64>, r: f64| {
        let rc = command(t, s, r).clamp(-r_max, r_max);
        (heading_vector(s.heading) * u, r, (rc - r) / tau)
    };
    let shift = |x: &(VehicleState<f64>, f64), k: &(Vec2<f64>, f64, f64), h: f64| {
        (
            VehicleState {
                position: x.0.position + k.0 * h,
                heading: x.0.heading + k.1 * h,
            },
            x.1 + k.2 * h,
        )
    };
    let k1 = f(t, &x.0, x.1);
    let x2 = shift(&x, &k1, dt / 2.0);
    let k2 = f(t + dt / 2.0, &x2.0, x2.1);
    let x3 = shift(&x, &k2, dt / 2.0);
    let k3 = f(t + dt / 2.0, &x3.0, x3.1);
    let x4 = shift(&x, &k3, dt);
    let k4 = f(t + dt, &x4.0, x4.1);
    let s = |a: f64, b: f64, c: f64, d: f64| (a + 2.0 * b + 2.0 * c + d) * dt / 6.0;
    (
        VehicleState {
            position: x.0.position + (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (dt / 6.0),
            heading: x.0.heading + s(k1.1, k2.1, k3.1, k4.1),
        },
        x.1 + s(k1.2, k2.2, k3.2, k4.2),
    )
}

fn case1_path() -> Guidance<f64, Sinusoid<f64>, [Obstacle<f64>; 0]> {
    Guidance::new(
        Sinusoid::new(20.0, TAU / 25.0, 0.0).unwrap(),
        TargetMotion::new(Vec2::zeros(), Vec2::zeros(), 0.0, 0.0).unwrap(),
        [],
        Gains::new(1.0, 1.0, 0.001, 0.5).unwrap(),
        Blend::new(100.0, 1.0).unwrap(),
        1.0,
        Vec2::zeros(),
    )
    .unwrap()
}

/// With continuous evaluation, a lagged plant started at the ideal rate and commanded the lead
/// `r + τ ṙ` turns at the ideal law's rate along its whole run, to integration error; the plain
/// command `r` leaves it oscillating about the sinusoid.
#[test]
fn lead_inverts_a_first_order_lag() {
    let g = case1_path();
    let tau = 0.5;
    let lag = Lag::new(tau, 0.0, 0.0, 0.0).unwrap();
    let start = VehicleState::new(Vec2::new(0.0, 4.0), 0.3).unwrap();
    let ideal = |s: &VehicleState<f64>| g.evaluate(0.0, s, &[], &mut []).rate;
    let run = |lead: bool| {
        let mut x = (start, ideal(&start));
        let mut worst: f64 = 0.0;
        let dt = 0.005;
        for k in 0..12_000 {
            let t = f64::from(k) * dt;
            x = lagged_step(1.0, tau, 10.0, t, dt, x, |t, s, r| {
                if lead {
                    g.evaluate_lagged(&lag, t, s, r, &[], &mut []).rate
                } else {
                    g.evaluate(t, s, &[], &mut []).rate
                }
            });
            worst = worst.max((x.1 - ideal(&x.0)).abs());
        }
        (worst, g.evaluate(0.0, &x.0, &[], &mut []).distance())
    };
    let (lead_err, lead_dist) = run(true);
    let (plain_err, plain_dist) = run(false);
    assert!(lead_err < 5e-3, "lead: |r_a − r| up to {lead_err}");
    assert!(lead_dist < 1e-3, "lead: ends {lead_dist} m off the path");
    assert!(
        plain_err > 100.0 * lead_err,
        "plain: |r_a − r| only up to {plain_err}"
    );
    assert!(
        plain_dist > 10.0 * lead_dist,
        "plain ends {plain_dist} m off"
    );
}

/// All times zero, the lagged law is `evaluate` bit for bit, whatever the measured rate.
#[test]
fn no_lag_is_the_ideal_law_bit_for_bit() {
    let g = case1_path();
    for (x, y, psi, r) in [
        (0.0, 4.0, 0.3, 0.7),
        (12.0, -30.0, -2.0, -1.0),
        (5.5, 20.0, 3.0, 0.0),
    ] {
        let s = VehicleState::new(Vec2::new(x, y), psi).unwrap();
        let a = g.evaluate_lagged(&Lag::none(), 1.5, &s, r, &[], &mut []);
        let b = g.evaluate_lagged(
            &Lag::new(0.0, 0.0, 0.0, 0.0).unwrap(),
            1.5,
            &s,
            r,
            &[],
            &mut [],
        );
        let c = g.evaluate(1.5, &s, &[], &mut []);
        assert_eq!(a, c);
        assert_eq!(b, c);
        assert_eq!(a.rate.to_bits(), c.rate.to_bits());
    }
}

#[test]
fn lag_rejects_negative_and_non_finite_times() {
    assert_eq!(
        Lag::new(-0.1, 0.0, 0.0, 0.0).unwrap_err().parameter(),
        "time_constant"
    );
    assert_eq!(
        Lag::new(0.5, f64::NAN, 0.0, 0.0).unwrap_err().parameter(),
        "reversal_time"
    );
    assert_eq!(
        Lag::new(0.5, 0.0, -1.0, 0.0).unwrap_err().parameter(),
        "period"
    );
    assert_eq!(
        Lag::new(0.5, 0.0, 0.05, f64::INFINITY)
            .unwrap_err()
            .parameter(),
        "latency"
    );
}

/// A full-rate turn in direction σ behind a lag `τ`, from every initial rate: the turning
/// circle's centre `z_σ = q + σ ρ E m` moves by at most the margin `u τ (1 − σ r_a / r_max)`,
/// and by nearly that much (the bound is not loose) when `r_max τ` is small.
#[test]
fn margin_bounds_the_drift_of_a_lagged_turn() {
    let (u, r_max) = (15.0, 0.49);
    let rho = u / r_max;
    for tau in [0.25, 0.5, 1.0] {
        let lag = Lag::new(tau, 0.0, 0.0, 0.0).unwrap();
        for sigma in [1.0, -1.0] {
            for r0 in [-sigma * r_max, 0.0, 0.5 * sigma * r_max] {
                let centre = |x: &(VehicleState<f64>, f64)| {
                    x.0.position + perp(&heading_vector(x.0.heading)) * (sigma * rho)
                };
                let mut x = (VehicleState::new(Vec2::zeros(), 0.4).unwrap(), r0);
                let z0 = centre(&x);
                let mut far: f64 = 0.0;
                let dt = 1e-3;
                for k in 0..(30.0 * tau / dt) as usize {
                    x = lagged_step(u, tau, r_max, k as f64 * dt, dt, x, |_, _, _| sigma * r_max);
                    far = far.max((centre(&x) - z0).norm());
                }
                let mu = lag.margin(u, 0.0, sigma * r0, r_max);
                assert!(
                    far <= mu * (1.0 + 1e-9),
                    "τ {tau} σ {sigma} r0 {r0}: {far} > {mu}"
                );
                if r0 == 0.0 {
                    assert!(far >= 0.85 * mu, "τ {tau} σ {sigma}: {far} ≪ {mu}");
                }
            }
        }
    }
}

/// A lagged (τ = 1 s), sampled (10 Hz) vehicle heading straight at a `hybrid` obstacle on its
/// path: with the lag-aware barrier no run enters the repulsive circle from any start the
/// margin calls avoidable, `d² ≥ (R2 + μ)² + 2 (R2 + μ) ρ` (μ for a start turning toward the
/// obstacle at the full rate, either way); the ideal law's barrier on the same vehicle enters
/// from starts the ideal vehicle could avoid.
#[test]
fn lagged_barrier_keeps_out_from_every_avoidable_start() {
    let (u, r_max, tau, period): (f64, f64, f64, f64) = (1.0, 0.5, 1.0, 0.1);
    let (r1, r2) = (8.0, 3.0);
    let lag = Lag::new(tau, 0.0, period, 0.0).unwrap();
    let rho = u / r_max;
    let mu = lag.margin(u, 0.0, -r_max, r_max);
    let ideal = (r2 * r2 + 2.0 * r2 * rho).sqrt();
    let avoidable = ((r2 + mu) * (r2 + mu) + 2.0 * (r2 + mu) * rho).sqrt();
    let obstacle = Obstacle::new(Vec2::zeros(), r1, r2)
        .unwrap()
        .with_circulation(Circulation::Hybrid);
    let g = Guidance::new(
        Line::new(Vec2::new(0.0, 0.0), 0.0).unwrap(),
        TargetMotion::new(Vec2::zeros(), Vec2::zeros(), 0.0, 0.0).unwrap(),
        [obstacle],
        Gains::new(0.2, 1.0, 0.001, 1.0).unwrap(),
        Blend::new(100.0, 1.0).unwrap(),
        u,
        Vec2::zeros(),
    )
    .unwrap()
    .with_max_turn_rate(r_max)
    .unwrap();
    let closest = |aware: bool, d: f64, bearing: f64, r0: f64| {
        let p = Vec2::new(bearing.cos(), bearing.sin()) * d;
        let mut x = (
            VehicleState::new(p, bearing + std::f64::consts::PI).unwrap(),
            r0,
        );
        let mut latches = [ObstacleState::Free];
        let mut out = [ObstacleEval::default()];
        let dt: f64 = 0.01;
        let per_tick = (period / dt).round() as usize;
        let mut least = f64::INFINITY;
        for tick in 0..600 {
            let t = f64::from(tick) * period;
            g.update_latches(t, &x.0, &mut latches);
            let rc = if aware {
                g.evaluate_lagged(&lag, t, &x.0, x.1, &latches, &mut out)
                    .rate
            } else {
                g.evaluate(t, &x.0, &latches, &mut out).rate
            };
            for k in 0..per_tick {
                x = lagged_step(u, tau, r_max, t + k as f64 * dt, dt, x, |_, _, _| rc);
                least = least.min(x.0.position.norm());
            }
        }
        least
    };
    let mut ideal_entries = 0;
    for i in 0..12 {
        let bearing = f64::from(i) * TAU / 12.0 + 0.1;
        for d in [
            avoidable + 0.01,
            0.5 * (avoidable + r1),
            r1 - 0.01,
            r1 + 3.0,
        ] {
            for r0 in [-r_max, r_max] {
                let aware = closest(true, d, bearing, r0);
                assert!(
                    aware >= r2,
                    "from {d:.2} m at {bearing:.2}: {aware:.3} m < R2"
                );
            }
        }
        // Avoidable for the ideal vehicle, not for this one.
        for d in [ideal + 0.01, 0.5 * (ideal + avoidable)] {
            if closest(false, d, bearing, -r_max) < r2 {
                ideal_entries += 1;
            }
        }
    }
    assert!(
        ideal_entries > 0,
        "the ideal barrier kept out too: the test shows nothing"
    );
}
