//! Through the C ABI the law gives the core's results bit for bit, in `double` and `float`, for
//! every field of the configuration mapped onto the core's own constructors.

use gvf_core::{
    Blend, Circulation, Ellipse, Gains, Guidance, Mode, Obstacle, ObstacleEval, ObstacleState,
    Placed, Region, Shape, Sinusoid, TargetMotion, Unicycle, Vec2, VehicleState,
};
use gvf_ffi::{
    GvfCirculation, GvfConfig, GvfEvaluation, GvfObstacle, GvfObstacleState, GvfPathKind,
    GvfRegion, GvfState,
};

use crate::common::{Abi, Rng, case2_config, part};

/// Every field set away from its default: a placed ellipse travelled clockwise around a turning
/// target in wind, a turn-rate limit, a moving obstacle with its own gains, `auto` circulation.
fn rich_config() -> (GvfConfig<f64>, [GvfObstacle<f64>; 3]) {
    let mut c = gvf_ffi::gvf_f64_config_default();
    c.path.kind = GvfPathKind::GvfPathEllipse as u32;
    c.path.semi_axes = [9.0, 5.0];
    c.path.offset = [1.0, -2.0];
    c.path.rotation = 0.3;
    c.direction = -1;
    c.target = gvf_ffi::GvfTarget {
        position: [2.0, 1.0],
        velocity: [0.25, 0.1],
        heading: 0.2,
        turn_rate: 0.01,
    };
    c.gains = gvf_ffi::GvfGains {
        k_p1: 0.05,
        k_p2: 0.8,
        k_o1: 0.2,
        k_o2: 1.5,
    };
    c.blend = gvf_ffi::GvfBlend {
        l_p: 80.0,
        l_o: 2.0,
    };
    c.speed = 1.2;
    c.wind = [0.1, 0.05];
    c.max_turn_rate = 0.2;
    c.epsilon = 1e-7;
    let o = |center: [f64; 2],
             velocity: [f64; 2],
             r1: f64,
             r2: f64,
             circulation: GvfCirculation,
             own: u8| GvfObstacle {
        center,
        velocity,
        reactive_radius: r1,
        repulsive_radius: r2,
        k_o1: 0.3,
        k_o2: 2.0,
        circulation: circulation as u32,
        own_gains: own,
    };
    (
        c,
        [
            o(
                [12.0, 3.0],
                [0.0, 0.0],
                6.0,
                2.0,
                GvfCirculation::GvfCirculationAuto,
                0,
            ),
            o(
                [-8.0, 6.0],
                [0.2, -0.1],
                5.0,
                1.5,
                GvfCirculation::GvfCirculationCw,
                1,
            ),
            o(
                [4.0, -9.0],
                [0.0, 0.0],
                7.0,
                3.0,
                GvfCirculation::GvfCirculationAuto,
                1,
            ),
        ],
    )
}

/// The same law built with the core's constructors.
fn core_law(
    c: &GvfConfig<f64>,
    obstacles: &[GvfObstacle<f64>; 3],
) -> Guidance<f64, Placed<Shape<f64>, f64>, [Obstacle<f64>; 3]> {
    let circulation = |x: u32| match x {
        0 => Circulation::Ccw,
        1 => Circulation::Cw,
        _ => Circulation::Auto,
    };
    let obstacles = obstacles.map(|o| {
        let ob = Obstacle::new(Vec2::from(o.center), o.reactive_radius, o.repulsive_radius)
            .unwrap()
            .with_velocity(Vec2::from(o.velocity))
            .unwrap()
            .with_circulation(circulation(o.circulation));
        if o.own_gains == 0 {
            ob
        } else {
            ob.with_gains(o.k_o1, o.k_o2).unwrap()
        }
    });
    let path = Placed::new(
        Shape::Ellipse(Ellipse::new(c.path.semi_axes[0], c.path.semi_axes[1]).unwrap()),
        Vec2::from(c.path.offset),
        c.path.rotation,
    )
    .unwrap();
    let t = c.target;
    Guidance::new(
        path,
        TargetMotion::new(
            Vec2::from(t.position),
            Vec2::from(t.velocity),
            t.heading,
            t.turn_rate,
        )
        .unwrap(),
        obstacles,
        Gains::new(c.gains.k_p1, c.gains.k_p2, c.gains.k_o1, c.gains.k_o2).unwrap(),
        Blend::new(c.blend.l_p, c.blend.l_o).unwrap(),
        c.speed,
        Vec2::from(c.wind),
    )
    .unwrap()
    .with_direction(-1)
    .unwrap()
    .with_max_turn_rate(c.max_turn_rate)
    .unwrap()
    .with_epsilon(c.epsilon)
    .unwrap()
}

/// The C state the core's latch must be stored as.
fn state_of(l: ObstacleState) -> GvfObstacleState {
    match l {
        ObstacleState::Free => GvfObstacleState::default(),
        ObstacleState::Ccw => GvfObstacleState {
            latch: 1,
            ..Default::default()
        },
        ObstacleState::Cw => GvfObstacleState {
            latch: 2,
            ..Default::default()
        },
        ObstacleState::Hybrid(h) => GvfObstacleState {
            latch: 3,
            mode: u8::from(h.mode() == Mode::Circulate),
            sign: h.sign(),
            octant: h.octant(),
            winding: h.winding(),
        },
    }
}

fn region(r: Region) -> GvfRegion {
    match r {
        Region::Safe => GvfRegion::GvfRegionSafe,
        Region::Reactive => GvfRegion::GvfRegionReactive,
        Region::Repulsive => GvfRegion::GvfRegionRepulsive,
    }
}

fn assert_same(ffi: &GvfEvaluation<f64>, core: &gvf_core::Evaluation<f64>) {
    assert_eq!(ffi.rate.to_bits(), core.rate.to_bits());
    assert_eq!(ffi.rate_unlimited.to_bits(), core.rate_unlimited.to_bits());
    assert_eq!(ffi.r_pd.to_bits(), core.r_pd.to_bits());
    assert_eq!(ffi.r_od.to_bits(), core.r_od.to_bits());
    assert_eq!(ffi.s_p.to_bits(), core.w_p.to_bits());
    assert_eq!(ffi.phi.to_bits(), core.phi.to_bits());
    assert_eq!(ffi.grad_norm.to_bits(), core.grad_norm.to_bits());
    assert_eq!(ffi.m_pd, [core.m_pd.x, core.m_pd.y]);
    assert_eq!(ffi.m_pr, [core.m_pr.x, core.m_pr.y]);
    assert_eq!(ffi.dominant, core.dominant.map_or(-1, |d| d as i32));
    let bit = |on: bool, flag: u32| if on { flag } else { 0 };
    let flags = bit(core.flags.singular, gvf_ffi::GVF_FLAG_SINGULAR)
        | bit(core.flags.infeasible, gvf_ffi::GVF_FLAG_INFEASIBLE)
        | bit(core.flags.saturated, gvf_ffi::GVF_FLAG_SATURATED)
        | bit(core.flags.filtered, gvf_ffi::GVF_FLAG_FILTERED);
    assert_eq!(ffi.flags, flags);
}

#[test]
fn double_law_is_the_core_law_bit_for_bit() {
    let (c, obstacles) = rich_config();
    let law = f64::init(&c, &obstacles).unwrap();
    let g = core_law(&c, &obstacles);
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let mut latches = [ObstacleState::Free; 3];
    let mut states = [GvfObstacleState::default(); 3];
    let (mut saturated, mut active) = (0, 0);
    for i in 0..4000 {
        let t = rng.range(0.0, 60.0);
        let eta = if i % 2 == 0 {
            // Near an obstacle, so that latches, blending and avoidance all take part.
            let o = g.obstacles()[(i / 2) % 3];
            let a = rng.range(-3.2, 3.2);
            o.center_at(t) + Vec2::new(a.cos(), a.sin()) * rng.range(1.0, 8.0)
        } else {
            Vec2::new(rng.range(-30.0, 40.0), rng.range(-30.0, 30.0))
        };
        let psi = rng.range(-3.2, 3.2);
        let s = VehicleState::new(eta, psi).unwrap();
        let cs = GvfState {
            position: [eta.x, eta.y],
            heading: psi,
        };
        g.update_latches(t, &s, &mut latches);
        f64::update_states(&law, t, &cs, &mut states);
        assert_eq!(states, latches.map(state_of));
        let mut parts = [ObstacleEval::default(); 3];
        let expected = g.evaluate(t, &s, &latches, &mut parts);
        let mut ffi_parts = [part::<f64>(); 3];
        let got = f64::evaluate(&law, t, &cs, &states, &mut ffi_parts).unwrap();
        assert_same(&got, &expected);
        for (f, p) in ffi_parts.iter().zip(&parts) {
            assert_eq!(
                (f.phi_o, f.s_p, f.r_od, f.sign, f.m_od, f.region),
                (
                    p.phi_o,
                    p.s_p,
                    p.r_od,
                    p.sign,
                    [p.m_od.x, p.m_od.y],
                    region(p.region)
                )
            );
        }
        saturated += usize::from(expected.flags.saturated);
        active += usize::from(expected.dominant.is_some());
    }
    // The comparison covered the limit and the avoidance, not only free flight.
    assert!(saturated > 100 && active > 1000, "{saturated} {active}");
}

#[test]
fn float_law_is_the_core_law_bit_for_bit() {
    let mut c = case2_config::<f32>();
    c.max_turn_rate = 0.2;
    let o = |center: [f32; 2], r1: f32, r2: f32| GvfObstacle {
        center,
        velocity: [0.0; 2],
        reactive_radius: r1,
        repulsive_radius: r2,
        k_o1: 0.0,
        k_o2: 0.0,
        circulation: GvfCirculation::GvfCirculationAuto as u32,
        own_gains: 0,
    };
    let obstacles = [o([30.0, 20.0], 8.0, 3.0), o([40.0, 50.0], 6.0, 2.0)];
    let law = f32::init(&c, &obstacles).unwrap();
    let core_obstacles = [
        Obstacle::new(Vec2::new(30.0f32, 20.0), 8.0, 3.0)
            .unwrap()
            .with_circulation(Circulation::Auto),
        Obstacle::new(Vec2::new(40.0f32, 50.0), 6.0, 2.0)
            .unwrap()
            .with_circulation(Circulation::Auto),
    ];
    let g = Guidance::new(
        Placed::new(
            Shape::Circle(gvf_core::Circle::new(6.0f32).unwrap()),
            Vec2::zeros(),
            0.0,
        )
        .unwrap(),
        TargetMotion::new(Vec2::zeros(), Vec2::new(0.3f32, 0.0), 0.0, 0.0).unwrap(),
        core_obstacles,
        Gains::new(0.1, 1.0, 0.1, 1.0).unwrap(),
        Blend::new(100.0, 1.0).unwrap(),
        1.0,
        Vec2::zeros(),
    )
    .unwrap()
    .with_max_turn_rate(0.2)
    .unwrap();
    let mut rng = Rng(7);
    let mut latches = [ObstacleState::Free; 2];
    let mut states = [GvfObstacleState::default(); 2];
    for i in 0..2000 {
        let t = rng.range(0.0, 100.0) as f32;
        let (x, y) = if i % 2 == 0 {
            let a = rng.range(-3.2, 3.2);
            let r = rng.range(2.0, 8.5);
            (30.0 + r * a.cos(), 20.0 + r * a.sin())
        } else {
            (rng.range(-10.0, 80.0), rng.range(-10.0, 70.0))
        };
        let s =
            VehicleState::new(Vec2::new(x as f32, y as f32), rng.range(-3.2, 3.2) as f32).unwrap();
        let cs = GvfState {
            position: [s.position.x, s.position.y],
            heading: s.heading,
        };
        g.update_latches(t, &s, &mut latches);
        f32::update_states(&law, t, &cs, &mut states);
        assert_eq!(states, latches.map(state_of));
        let expected = g.evaluate(t, &s, &latches, &mut []);
        let got = f32::evaluate(&law, t, &cs, &states, &mut []).unwrap();
        assert_eq!(got.rate.to_bits(), expected.rate.to_bits());
        assert_eq!(got.phi.to_bits(), expected.phi.to_bits());
        assert_eq!(got.s_p.to_bits(), expected.w_p.to_bits());
        assert_eq!(
            got.flags & gvf_ffi::GVF_FLAG_SATURATED != 0,
            expected.flags.saturated
        );
    }
}

/// The paper's case 1 from a start where `auto` circles an obstacle forever, with both
/// obstacles `hybrid`: flown in closed loop through the ABI (the caller's RK4, the states
/// round-tripped through the C struct at every step) and by the core's `Unicycle::step`, the
/// two runs are the same bit for bit, circulate mode, switches and barrier filter included (a
/// turn-rate limit of 0.2 rad/s makes the filter act).
#[cfg(feature = "hybrid")]
#[test]
fn hybrid_closed_loop_is_the_core_bit_for_bit() {
    let mut c = gvf_ffi::gvf_f64_config_default();
    c.path.kind = GvfPathKind::GvfPathSinusoid as u32;
    c.path.amplitude = 20.0;
    c.path.wavenumber = std::f64::consts::TAU / 25.0;
    c.gains = gvf_ffi::GvfGains {
        k_p1: 1.0,
        k_p2: 1.0,
        k_o1: 0.001,
        k_o2: 0.5,
    };
    c.speed = 1.0;
    c.max_turn_rate = 0.2;
    let o = |center: [f64; 2], r1: f64, r2: f64| GvfObstacle {
        center,
        velocity: [0.0; 2],
        reactive_radius: r1,
        repulsive_radius: r2,
        k_o1: 0.0,
        k_o2: 0.0,
        circulation: GvfCirculation::GvfCirculationHybrid as u32,
        own_gains: 0,
    };
    let obstacles = [o([35.0, 5.0], 10.0, 3.0), o([65.0, -18.0], 12.0, 5.0)];
    let law = f64::init(&c, &obstacles).unwrap();
    let core_obstacles = obstacles.map(|o| {
        Obstacle::new(Vec2::from(o.center), o.reactive_radius, o.repulsive_radius)
            .unwrap()
            .with_circulation(Circulation::Hybrid)
    });
    let g = Guidance::new(
        Placed::new(
            Shape::Sinusoid(Sinusoid::new(20.0, c.path.wavenumber, 0.0).unwrap()),
            Vec2::zeros(),
            0.0,
        )
        .unwrap(),
        TargetMotion::new(Vec2::zeros(), Vec2::zeros(), 0.0, 0.0).unwrap(),
        core_obstacles,
        Gains::new(1.0, 1.0, 0.001, 0.5).unwrap(),
        Blend::new(100.0, 1.0).unwrap(),
        1.0,
        Vec2::zeros(),
    )
    .unwrap()
    .with_max_turn_rate(0.2)
    .unwrap();
    let vehicle = Unicycle::new(1.0, Vec2::zeros()).unwrap();
    let (mut latches, mut out) = ([ObstacleState::Free; 2], [ObstacleEval::default(); 2]);
    let mut states = [GvfObstacleState::default(); 2];
    let start = VehicleState::new(Vec2::new(75.0, -7.5), std::f64::consts::PI).unwrap();
    let (mut s, mut cs) = (start, start);
    let (dt, mut circulated, mut switches, mut filtered) = (0.02, 0, 0, 0);
    let c_state = |s: &VehicleState<f64>| GvfState {
        position: [s.position.x, s.position.y],
        heading: s.heading,
    };
    for k in 0..12_500 {
        let t = f64::from(k) * dt;
        let (next, ev) = vehicle.step(&g, t, dt, &s, &mut latches, &mut out);
        let switched = f64::update_states(&law, t, &c_state(&cs), &mut states);
        assert_eq!(states, latches.map(state_of), "step {k}");
        assert_eq!(switched, ev.flags.switched, "step {k}");
        let start_ev = f64::evaluate(&law, t, &c_state(&cs), &states, &mut []).unwrap();
        assert_same(&start_ev, &ev);
        let mut first = Some(start_ev.rate);
        let c_next = vehicle.rk4_step(t, dt, &cs, |tau, st| match first.take() {
            Some(r) => r,
            None => {
                f64::evaluate(&law, tau, &c_state(st), &states, &mut [])
                    .unwrap()
                    .rate
            }
        });
        assert_eq!(c_next, next, "step {k}");
        circulated += usize::from(out.iter().any(|o| o.mode == Mode::Circulate));
        switches += usize::from(switched);
        filtered += usize::from(start_ev.flags & gvf_ffi::GVF_FLAG_FILTERED != 0);
        (s, cs) = (next, c_next);
    }
    // The run exercised the hybrid machinery, not only the blend.
    assert!(
        circulated > 100 && switches > 0 && filtered > 0,
        "circulate steps {circulated}, switches {switches}, filtered steps {filtered}"
    );
}
