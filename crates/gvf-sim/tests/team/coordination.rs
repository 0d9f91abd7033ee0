//! `[coordination]` (docs/cooperative.md, "Coordination"): the shipped spaced teams converge to
//! their places within 1°, the time phase is the angle where target and wind are still and
//! keeps a constant rate on the moving circle, and bad keys are named.

use std::f64::consts::TAU;

use gvf_sim::{Scenario, run};

use super::super::text;

#[test]
fn the_spaced_teams_end_within_a_degree_and_on_the_circle() {
    for (name, by) in [
        ("team-case2-spaced", 120.0),
        ("team-case2-spaced-obstacles", 200.0),
    ] {
        let r = run(&Scenario::from_toml(&text(name)).unwrap());
        let team = r.report.team.as_ref().expect("a team part");
        let spacing = team.spacing.as_ref().expect("a spacing part");
        println!("{name}: {spacing:?}");
        assert!(spacing.tail_error_deg < 1.0, "{name}: {spacing:?}");
        let at = spacing.converged_at_s.expect("spaced at the end");
        assert!(at < by, "{name}: spaced from {at} s");
        for v in &r.report.vehicles {
            assert!(v.objectives.o1 && v.objectives.o2, "{name}: {}", v.name);
        }
    }
}

#[test]
fn without_coordination_the_same_team_is_not_spaced() {
    // The same starts without [coordination] fly independently: nothing spaces them, and the
    // phases they arrive at are not the even ones.
    let t = text("team-case2-spaced");
    let head = &t[..t.find("[coordination]").unwrap()];
    let tail = &t[t.find("[[vehicles]]").unwrap()..];
    let blind = run(&Scenario::from_toml(&format!("{head}{tail}")).unwrap());
    assert!(blind.report.team.is_none());
    // Their phases at the end, measured as the coordinated run does.
    let spaced = Scenario::from_toml(&t).unwrap();
    let c = spaced.coordination().unwrap();
    let end = spaced.duration();
    let frame = spaced.target().state_at(end);
    let phases: Vec<f64> = (blind.vehicles.iter())
        .map(|v| {
            let s = v.samples.last().unwrap();
            c.phase(&frame.to_frame(&gvf_core::Vec2::new(s.x, s.y)))
        })
        .collect();
    let worst = (0..4)
        .flat_map(|i| (i + 1..4).map(move |j| (i, j)))
        .map(|(i, j)| {
            gvf_core::coordination::phase_error(phases[i], phases[j], c.lead(i, j))
                .abs()
                .to_degrees()
        })
        .fold(0.0, f64::max);
    assert!(worst > 10.0, "blind spacing error {worst} deg");
}

#[test]
fn the_time_phase_is_the_angle_on_a_still_circle_and_uniform_on_the_moving_one() {
    let t = text("team-case2-spaced");
    let still = t.replace("velocity = [0.3, 0.0]", "velocity = [0.0, 0.0]");
    let s = Scenario::from_toml(&still).unwrap();
    let c = s.coordination().unwrap();
    for a in [0.1_f64, 1.3, 2.9, -2.0, -0.4] {
        let q = gvf_core::Vec2::new(6.0 * a.cos(), 6.0 * a.sin());
        let d = gvf_core::math::wrap_angle(c.phase(&q) - a);
        assert!(d.abs() < 1e-9, "{a}: {}", c.phase(&q));
    }
    // On the moving circle a vehicle flying it at 1 m/s crosses equal time phases in equal
    // times: integrate θ̇ = c(θ) / r, c = −v·τ + √(u² − (v·n)²), and compare.
    let s = Scenario::from_toml(&t).unwrap();
    let c = s.coordination().unwrap();
    let (r, v) = (6.0, gvf_core::Vec2::new(0.3, 0.0));
    let (mut theta, dt) = (0.0_f64, 1e-3);
    let mut samples = Vec::new();
    let mut time = 0.0;
    while theta < TAU {
        let (sin, cos) = theta.sin_cos();
        let n = gvf_core::Vec2::new(cos, sin);
        let tau = gvf_core::Vec2::new(-sin, cos);
        let speed = -v.dot(&tau) + (1.0 - v.dot(&n).powi(2)).sqrt();
        theta += speed / r * dt;
        time += dt;
        if (time / 5.0).fract() < dt / 5.0 {
            samples.push((time, c.phase(&(n * r))));
        }
    }
    let period = time;
    for &(t, phase) in &samples {
        let d = gvf_core::math::wrap_angle(phase - TAU * t / period);
        assert!(
            d.abs() < 2e-3,
            "at {t} s: {phase} against {}",
            TAU * t / period
        );
    }
    assert!(samples.len() > 5);
    // And it is not the angle there: a vehicle sweeps the upwind side faster.
    let q = gvf_core::Vec2::new(0.0, 6.0);
    assert!((c.phase(&q) - std::f64::consts::FRAC_PI_2).abs() > 0.05);
}

#[test]
fn coordination_errors_name_the_key() {
    let t = text("team-case2-spaced");
    let block = "[coordination]\ntopology = \"all\"\ngain = 2.0\n";
    assert!(t.contains(block));
    let cases: [(&str, &str, &str); 13] = [
        (
            "[coordination]\ngain = 0.0\n",
            "coordination.gain",
            "greater than zero",
        ),
        (
            "[coordination]\ngain = 1.0\nmax_correction = 6.0\n",
            "coordination.max_correction",
            "mean radius 6 m",
        ),
        (
            "[coordination]\ngain = 1.0\ntopology = \"list\"\n",
            "coordination.neighbours",
            "required for topology = \"list\"",
        ),
        (
            "[coordination]\ngain = 1.0\nneighbours = { uav1 = [\"uav2\"] }\n",
            "coordination.neighbours",
            "only with topology = \"list\"",
        ),
        (
            "[coordination]\ngain = 1.0\ntopology = \"list\"\nneighbours = { uav1 = [\"uav9\"] }\n",
            "coordination.neighbours.uav1[0]",
            "no vehicle named \"uav9\"",
        ),
        (
            "[coordination]\ngain = 1.0\ntopology = \"list\"\nneighbours = { uav1 = [\"uav1\"] }\n",
            "coordination.neighbours.uav1[0]",
            "not its own neighbour",
        ),
        (
            "[coordination]\ngain = 1.0\ntopology = \"list\"\nneighbours = { uav1 = [\"uav2\"], uav3 = [\"uav4\"] }\n",
            "coordination.neighbours",
            "not connected",
        ),
        (
            "[coordination]\ngain = 1.0\ntopology = \"list\"\nneighbours = { uav3 = [\"uav1\", \"uav2\"], uav4 = [\"uav3\"] }\n",
            "coordination.neighbours",
            "none of uav2 hears \"uav1\"",
        ),
        (
            "[coordination]\ngain = 1.0\nphases = { uav1 = 0.0, uav2 = 1.0, uav3 = 2.0 }\n",
            "coordination.phases",
            "no place for vehicle \"uav4\"",
        ),
        (
            "[coordination]\ngain = 1.0\nphases = { uav1 = 0.0, uav2 = 1.0, uav3 = 2.0, uav4 = 6.283185307179586 }\n",
            "coordination.phases.uav4",
            "the same place",
        ),
        (
            "[coordination]\ngain = 1.0\nphases = { uav1 = 0.0, uav2 = 1.0, uav3 = 2.0, uav5 = 3.0 }\n",
            "coordination.phases.uav5",
            "no vehicle named",
        ),
        (
            "[coordination]\ngain = 1.0\nspacing = \"arc\"\n",
            "coordination.spacing",
            "",
        ),
        (
            "[coordination]\ngain = 1.0\nsize = 1.0\n",
            "coordination.size",
            "",
        ),
    ];
    for (to, key, words) in cases {
        let e = Scenario::from_toml(&t.replacen(block, to, 1))
            .expect_err(to)
            .to_string();
        assert!(e.starts_with(key), "{to}: expected {key}, got {e}");
        assert!(e.contains(words), "{e}");
        assert!(!e.contains('\n'), "{e}");
    }
}

#[test]
fn coordination_needs_a_closed_path_gvf_s_law_room_and_two_vehicles() {
    let t = text("team-case2-spaced");
    // The path: only a circle or an ellipse has an angle.
    let line = t.replace(
        "kind = \"circle\"\nradius = 6.0",
        "kind = \"line\"\nangle = 0.0",
    );
    let e = Scenario::from_toml(&line).unwrap_err().to_string();
    assert!(
        e.starts_with("coordination:") && e.contains("\"line\""),
        "{e}"
    );
    // A turning target has no time phase.
    let turning = t.replace(
        "velocity = [0.3, 0.0]",
        "velocity = [0.3, 0.0]\nturn_rate = 0.05",
    );
    let e = Scenario::from_toml(&turning).unwrap_err().to_string();
    assert!(
        e.starts_with("coordination.spacing") && e.contains("\"angle\""),
        "{e}"
    );
    let angle = turning.replace("gain = 2.0", "gain = 2.0\nspacing = \"angle\"");
    assert!(Scenario::from_toml(&angle).is_ok());
    // A baseline is not coordinated.
    let l1 = t.replacen("speed = 1.0", "speed = 1.0\nlaw = \"l1\"", 1);
    let e = Scenario::from_toml(&l1).unwrap_err().to_string();
    assert!(e.starts_with("vehicles[0].law"), "{e}");
    // Places a separation cannot keep: four vehicles 90° apart on a 6 m circle are 8.49 m
    // apart; a repulsive radius of 9 m cannot be kept.
    let tight = t.replacen(
        "max_turn_rate = 0.6\n",
        "max_turn_rate = 0.6\nseparation = { reactive_radius = 10.0, repulsive_radius = 9.0 }\n",
        1,
    );
    let e = Scenario::from_toml(&tight).unwrap_err().to_string();
    assert!(
        e.starts_with("coordination:") && e.contains("cannot be met"),
        "{e}"
    );
    // One vehicle alone is not a team.
    let one = &t[..t.find("[[vehicles]]\nname = \"uav2\"").unwrap()];
    let e = Scenario::from_toml(one).unwrap_err().to_string();
    assert!(e.starts_with("coordination:") && e.contains("two"), "{e}");
}

#[test]
fn the_log_carries_the_team_and_its_links_only_when_coordinated() {
    let s = Scenario::from_toml(&text("team-case2-spaced")).unwrap();
    let r = run(&s);
    let v = &r.vehicles[0];
    assert_eq!(r.team.len(), v.samples.len());
    assert!(r.team.iter().zip(&v.samples).all(|(a, b)| a.t == b.t));
    let last = r.team.last().unwrap();
    let spacing = r.report.team.as_ref().unwrap().spacing.as_ref().unwrap();
    assert_eq!(last.spacing_error_deg, spacing.final_error_deg);
    assert_eq!(last.members.len(), 4);
    // At the end each vehicle is at its place, on its nominal circle (u back near 0).
    assert!(last.members.iter().all(|m| m.place_error_deg < 1.0));
    assert!(
        last.members.iter().all(|m| m.correction.abs() < 0.05),
        "{last:?}"
    );
    // Early on the corrections act, saturated at r / 4.
    let most = (r.team.iter())
        .flat_map(|t| t.members.iter().map(|m| m.correction.abs()))
        .fold(0.0, f64::max);
    assert!((most - 1.5).abs() < 1e-12, "{most}");
    let log = gvf_sim::log::mcap_bytes(&s, &r).unwrap();
    let has = |log: &[u8], needle: &[u8]| log.windows(needle.len()).any(|w| w == needle);
    assert!(has(&log, b"/team/links") && has(&log, b"sample.TeamSample"));
    let plain = Scenario::from_toml(&text("team-case2-separation")).unwrap();
    let rp = run(&plain);
    assert!(rp.team.is_empty());
    let plain_log = gvf_sim::log::mcap_bytes(&plain, &rp).unwrap();
    assert!(!has(&plain_log, b"/team/links") && !has(&plain_log, b"sample.TeamSample"));
}
