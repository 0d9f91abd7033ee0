//! `Guidance::with_obstacles`: the same obstacles give the same law bit for bit, and an obstacle
//! as fast as the vehicle (another vehicle of a team), which `new` refuses, is avoided, with
//! (24) held at `r_od = 0` and flagged singular where the relative velocity vanishes.

use gvf_core::{
    Blend, Circle, Gains, Guidance, GvfError, Obstacle, ObstacleState, TargetMotion, Vec2,
    VehicleState,
};

fn parts() -> (Circle<f64>, TargetMotion<f64>, Gains<f64>, Blend<f64>) {
    (
        Circle::new(6.0).unwrap(),
        TargetMotion::new(Vec2::zeros(), Vec2::new(0.3, 0.0), 0.0, 0.0).unwrap(),
        Gains::new(0.1, 1.0, 0.1, 1.0).unwrap(),
        Blend::new(100.0, 1.0).unwrap(),
    )
}

#[test]
fn same_obstacles_same_law_and_an_equal_speed_neighbour_is_avoided() {
    let (path, target, gains, blend) = parts();
    let slow = [Obstacle::new(Vec2::new(30.0, 20.0), 8.0, 3.0).unwrap()];
    let g = Guidance::new(path, target, slow, gains, blend, 1.0, Vec2::zeros()).unwrap();
    let h = g.clone().with_obstacles(slow.to_vec()).unwrap();
    let s = VehicleState {
        position: Vec2::new(25.0, 16.0),
        heading: 0.7,
    };
    let (mut a, mut b) = ([ObstacleState::Free], [ObstacleState::Free]);
    assert_eq!(
        g.evaluate(3.0, &s, &a, &mut []),
        h.evaluate(3.0, &s, &b, &mut [])
    );
    assert_eq!(
        g.update_latches(3.0, &s, &mut a),
        h.update_latches(3.0, &s, &mut b)
    );

    // A neighbour at 1 m/s (the vehicle's airspeed) 2 m ahead: `new` refuses it.
    let heading = 0.7_f64;
    let m = Vec2::new(heading.cos(), heading.sin());
    let neighbour = Obstacle::new(s.position + m * 2.0, 2.5, 1.0)
        .unwrap()
        .with_velocity(Vec2::new(0.0, 1.0))
        .unwrap();
    assert_eq!(
        Guidance::new(path, target, [neighbour], gains, blend, 1.0, Vec2::zeros()).err(),
        Some(GvfError::SlowerThanObstacle)
    );
    let law = g.clone().with_obstacles([neighbour]).unwrap();
    let e = law.evaluate(0.0, &s, &[ObstacleState::Free], &mut []);
    assert!(
        e.rate.is_finite() && e.r_od != 0.0 && !e.flags.singular,
        "{e:?}"
    );
    // The same neighbour flying the vehicle's own velocity: m_or = 0, (24) is held at 0.
    let parallel = neighbour.with_velocity(m).unwrap();
    let e =
        (g.with_obstacles([parallel]).unwrap()).evaluate(0.0, &s, &[ObstacleState::Free], &mut []);
    assert!(
        e.flags.singular && e.r_od == 0.0 && e.rate.is_finite(),
        "{e:?}"
    );
}
