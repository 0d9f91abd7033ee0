//! No NaN or infinity anywhere: random composite laws (every shape, placed or not, moving and
//! rotating frames, three possibly overlapping moving obstacles, every circulation and latch
//! state, with and without a turn-rate limit) evaluated at random states and at the special
//! points: the path's critical point (`p` exactly 0), obstacle centres exactly, both circles.
//! At each, the rate-only pass `Guidance::rate` gives the evaluation's rate bit for bit, for
//! every discrete state an obstacle can hold (a `hybrid` one blending or circulating either way).

use crate::common::{PlacedSpec, TargetSpec, config, f, placed_spec, target_spec, v2};
use gvf_core::math::lit;
use gvf_core::{
    Blend, Circle, Circulation, Evaluation, Gains, Guidance, Hybrid, Mode, Obstacle, ObstacleEval,
    ObstacleState, Placed, Real, Region, Shape, TargetMotion, Unicycle, Vec2, VehicleState,
};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

#[derive(Clone, Copy, Debug)]
struct ObstacleSpec {
    center: (f64, f64),
    velocity: (f64, f64),
    r1: f64,
    r2_frac: f64,
    circulation: u8,
    gains: Option<(f64, f64)>,
}

fn obstacle_spec() -> impl Strategy<Value = ObstacleSpec> {
    (
        (-40.0..40.0, -40.0..40.0),
        (-0.3..0.3, -0.3..0.3),
        2.0..20.0,
        0.1..0.9,
        0..4u8,
        prop::option::of((0.0..0.5, 0.0..3.0)),
    )
        .prop_map(
            |(center, velocity, r1, r2_frac, circulation, gains)| ObstacleSpec {
                center,
                velocity,
                r1,
                r2_frac,
                circulation,
                gains,
            },
        )
}

impl ObstacleSpec {
    fn build<T: Real>(&self) -> Obstacle<T> {
        let o = Obstacle::new(
            v2(self.center.0, self.center.1),
            lit(self.r1),
            lit(self.r1 * self.r2_frac),
        )
        .unwrap()
        .with_velocity(v2(self.velocity.0, self.velocity.1))
        .unwrap()
        .with_circulation(
            [
                Circulation::Ccw,
                Circulation::Cw,
                Circulation::Auto,
                Circulation::Hybrid,
            ][usize::from(self.circulation)],
        );
        match self.gains {
            Some((k1, k2)) => o
                .with_gains(lit(k1 / (self.r1 * self.r1)), lit(k2))
                .unwrap(),
            None => o,
        }
    }
}

#[derive(Clone, Copy, Debug)]
struct LawSpec {
    path: PlacedSpec,
    target: TargetSpec,
    obstacles: [ObstacleSpec; 3],
    gains: (f64, f64, f64, f64),
    blend: (f64, f64),
    u: f64,
    wind: (f64, f64),
    direction: bool,
    max_turn_rate: Option<f64>,
}

fn law_spec() -> impl Strategy<Value = LawSpec> {
    (
        placed_spec(),
        target_spec(0.4, 0.2),
        [obstacle_spec(), obstacle_spec(), obstacle_spec()],
        (0.0..1.0, 0.01..3.0, 0.0..0.5, 0.01..3.0),
        (0.1..200.0, 0.1..20.0),
        1.1..3.0,
        (-0.3..0.3, -0.3..0.3),
        prop::bool::ANY,
        prop::option::of(0.05..2.0),
    )
        .prop_map(
            |(path, target, obstacles, gains, blend, u, wind, direction, max_turn_rate)| LawSpec {
                path,
                target,
                obstacles,
                gains,
                blend,
                u,
                wind,
                direction,
                max_turn_rate,
            },
        )
}

type Law<T> = Guidance<T, Placed<Shape<T>, T>, [Obstacle<T>; 3]>;

impl LawSpec {
    fn build<T: Real>(&self) -> Law<T> {
        let (k_p1, k_p2, k_o1, k_o2) = self.gains;
        let g = Guidance::new(
            self.path.build(),
            self.target.build(),
            self.obstacles.map(|o| o.build()),
            Gains::new(lit(k_p1 * 0.01), lit(k_p2), lit(k_o1 * 0.01), lit(k_o2)).unwrap(),
            Blend::new(lit(self.blend.0), lit(self.blend.1)).unwrap(),
            lit(self.u),
            v2(self.wind.0, self.wind.1),
        )
        .unwrap()
        .with_direction(if self.direction { 1 } else { -1 })
        .unwrap();
        match self.max_turn_rate {
            Some(r) => g.with_max_turn_rate(lit(r)).unwrap(),
            None => g,
        }
    }
}

fn latch(i: u8) -> ObstacleState {
    [ObstacleState::Free, ObstacleState::Ccw, ObstacleState::Cw][usize::from(i % 3)]
}

/// Every discrete state an obstacle can hold: free, a held sign, a `hybrid` encounter blending
/// or circulating with either sign.
fn every_latch() -> [ObstacleState; 7] {
    let h = |mode, sign| ObstacleState::Hybrid(Hybrid::from_parts(mode, sign, 3, 1).unwrap());
    [
        ObstacleState::Free,
        ObstacleState::Ccw,
        ObstacleState::Cw,
        h(Mode::Blend, 1),
        h(Mode::Blend, -1),
        h(Mode::Circulate, 1),
        h(Mode::Circulate, -1),
    ]
}

/// `rate` is `evaluate(..).rate` bit for bit at `(t, state)` with `latches`.
fn same_rate<T: Real>(
    law: &Law<T>,
    t: T,
    state: &VehicleState<T>,
    latches: &[ObstacleState],
) -> Result<(), TestCaseError> {
    let full = law.evaluate(t, state, latches, &mut []).rate;
    let rate = law.rate(t, state, latches);
    prop_assert!(
        f(rate).to_bits() == f(full).to_bits(),
        "rate {rate:?} but evaluate gives {full:?} with latches {latches:?}"
    );
    Ok(())
}

/// [`same_rate`] for the latches `latches`, then with obstacle `i`'s state replaced by each of
/// [`every_latch`] in turn, for each `i`.
fn same_rate_every_latch<T: Real>(
    law: &Law<T>,
    t: T,
    state: &VehicleState<T>,
    latches: &[ObstacleState; 3],
) -> Result<(), TestCaseError> {
    same_rate(law, t, state, latches)?;
    for i in 0..3 {
        for l in every_latch() {
            let mut varied = *latches;
            varied[i] = l;
            same_rate(law, t, state, &varied)?;
        }
    }
    Ok(())
}

fn finite_eval<T: Real>(ev: &Evaluation<T>, out: &[ObstacleEval<T>]) -> Result<(), TestCaseError> {
    let scalars = [
        ev.rate,
        ev.rate_unlimited,
        ev.r_pd,
        ev.r_od,
        ev.w_p,
        ev.phi,
        ev.m_pd.x,
        ev.m_pd.y,
        ev.m_pr.x,
        ev.m_pr.y,
    ];
    prop_assert!(
        scalars.iter().all(T::is_finite),
        "non-finite evaluation {ev:?}"
    );
    prop_assert!(f(ev.heading_error()).is_finite());
    prop_assert!(ev.w_p >= T::zero() && ev.w_p <= T::one());
    for o in out {
        let s = [o.phi_o, o.s_p, o.r_od, o.sign, o.m_od.x, o.m_od.y];
        prop_assert!(s.iter().all(T::is_finite), "non-finite obstacle part {o:?}");
        prop_assert!(o.s_p >= T::zero() && o.s_p <= T::one());
        prop_assert!(o.sign == T::one() || o.sign == -T::one());
    }
    if let Some(r) = ev.flags.saturated.then_some(ev.rate) {
        prop_assert!(r.abs() <= lit(2.0));
    }
    Ok(())
}

/// Evaluates at `(t, η, ψ)`, checks everything is finite, then takes one RK4 step.
fn check_state<T: Real>(
    law: &Law<T>,
    t: f64,
    eta: Vec2<T>,
    psi: f64,
    latches: [u8; 3],
) -> Result<Evaluation<T>, TestCaseError> {
    let state = VehicleState::new(eta, lit(psi)).unwrap();
    let mut latches = latches.map(latch);
    let mut out = [ObstacleEval::default(); 3];
    let ev = law.evaluate(lit(t), &state, &latches, &mut out);
    finite_eval(&ev, &out)?;
    same_rate_every_latch(law, lit(t), &state, &latches)?;
    // Only the obstacles' parts are written; fewer slots than obstacles is fine.
    let mut short = [ObstacleEval::default(); 1];
    prop_assert_eq!(law.evaluate(lit(t), &state, &latches, &mut short), ev);
    prop_assert_eq!(law.evaluate(lit(t), &state, &[], &mut []).phi, ev.phi);

    let vehicle = Unicycle::new(law.speed(), law.wind()).unwrap();
    let (next, first) = vehicle.step(law, lit(t), lit(0.02), &state, &mut latches, &mut out);
    finite_eval(&first, &out)?;
    prop_assert!(
        next.position.x.is_finite() && next.position.y.is_finite() && next.heading.is_finite()
    );
    for (o, l) in law.obstacles().iter().zip(latches) {
        if !matches!(o.circulation(), Circulation::Auto | Circulation::Hybrid) {
            prop_assert_eq!(l, ObstacleState::Free);
        }
    }
    // The discrete state the step left (a `hybrid` encounter held) evaluates finitely too.
    let after = law.evaluate(lit(t + 0.02), &next, &latches, &mut out);
    finite_eval(&after, &out)?;
    same_rate_every_latch(law, lit(t + 0.02), &next, &latches)?;
    Ok(ev)
}

fn check_law<T: Real>(
    spec: &LawSpec,
    t: f64,
    x: f64,
    y: f64,
    psi: f64,
    latches: [u8; 3],
    which: u8,
) -> Result<(), TestCaseError> {
    let law = spec.build::<T>();
    let tt = lit::<T>(t);
    let frame = law.target().state_at(tt);
    let obstacles = law.obstacles();
    let o = &obstacles[usize::from(which % 3)];
    let c = o.center_at(tt);
    let eta = match which / 3 {
        // Anywhere in a wide box.
        0 => v2(x, y),
        // The target-frame origin exactly: p = 0, the critical point of unplaced circles and ellipses.
        1 => frame.position,
        // The shape's own origin (its critical point, up to rounding of the placement).
        2 => frame.to_world(&v2(spec.path.offset.0, spec.path.offset.1)),
        // An obstacle's centre exactly.
        3 => c,
        // On its reactive and repulsive circles (up to rounding).
        4 => c + v2::<T>(psi.cos(), psi.sin()) * o.reactive_radius(),
        _ => c + v2::<T>(psi.cos(), psi.sin()) * o.repulsive_radius(),
    };
    let ev = check_state(&law, t, eta, psi, latches)?;
    if which / 3 == 3 {
        let mut out = [ObstacleEval::default(); 3];
        let state = VehicleState::new(eta, lit(psi)).unwrap();
        law.evaluate(tt, &state, &latches.map(latch), &mut out);
        let i = usize::from(which % 3);
        prop_assert_eq!(out[i].region, Region::Repulsive);
        prop_assert!(ev.flags.singular);
    }
    Ok(())
}

macro_rules! finite_tests {
    ($name:ident, $T:ty) => {
        mod $name {
            use super::*;
            type T = $T;

            proptest! {
                #![proptest_config(config())]

                #[test]
                fn composite_law_is_finite_everywhere(
                    spec in law_spec(), t in 0.0..100.0f64, x in -100.0..100.0f64, y in -100.0..100.0f64,
                    psi in -4.0..4.0f64, latches in [0..3u8, 0..3u8, 0..3u8], which in 0..18u8,
                ) {
                    check_law::<T>(&spec, t, x, y, psi, latches, which)?;
                }
            }

            /// The centre of a circle path in a moving, rotating frame: `∇φ = 0`, `m_pd = 0`.
            #[test]
            fn circle_centre_holds_the_course() {
                let target = TargetMotion::new(v2(1.0, 2.0), v2(0.3, -0.1), lit(0.4), lit(0.05)).unwrap();
                let g = Guidance::new(
                    Circle::<T>::new(lit(6.0)).unwrap(),
                    target,
                    [] as [Obstacle<T>; 0],
                    Gains::new(lit(0.1), lit(1.0), lit(0.1), lit(1.0)).unwrap(),
                    Blend::new(lit(100.0), lit(1.0)).unwrap(),
                    lit(1.0),
                    v2(0.0, 0.0),
                )
                .unwrap();
                for t in [0.0, 3.7] {
                    let eta = target.state_at(lit(t)).position;
                    let state = VehicleState::new(eta, lit(0.3)).unwrap();
                    let ev = g.evaluate(lit(t), &state, &[], &mut []);
                    assert!(ev.flags.singular, "{ev:?}");
                    assert_eq!(ev.r_pd, 0.0);
                    assert_eq!(ev.rate, 0.0);
                    assert_eq!(ev.m_pd, Vec2::zeros());
                    assert!(f(ev.heading_error()).is_finite());
                }
            }

            /// An obstacle's centre exactly: `n_o = 0`, repulsive, the course is held.
            #[test]
            fn obstacle_centre_holds_the_course() {
                let o = Obstacle::<T>::new(v2(30.0, 20.0), lit(8.0), lit(3.0)).unwrap().with_velocity(v2(0.1, 0.2)).unwrap();
                for circulation in [Circulation::Ccw, Circulation::Cw, Circulation::Auto] {
                    let g = Guidance::new(
                        Circle::<T>::new(lit(6.0)).unwrap(),
                        TargetMotion::fixed(),
                        [o.with_circulation(circulation)],
                        Gains::new(lit(0.1), lit(1.0), lit(0.1), lit(1.0)).unwrap(),
                        Blend::new(lit(100.0), lit(1.0)).unwrap(),
                        lit(1.0),
                        v2(0.0, 0.0),
                    )
                    .unwrap();
                    let t = lit::<T>(2.5);
                    let state = VehicleState::new(o.center_at(t), lit(1.0)).unwrap();
                    let mut out = [ObstacleEval::default()];
                    let ev = g.evaluate(t, &state, &[ObstacleState::Free], &mut out);
                    assert_eq!(out[0].region, Region::Repulsive);
                    assert_eq!(out[0].s_p, 0.0);
                    assert!(ev.flags.singular);
                    assert_eq!(ev.rate, 0.0);
                    assert_eq!(out[0].m_od, Vec2::zeros());
                }
            }
        }
    };
}

finite_tests!(single, f32);
finite_tests!(double, f64);
