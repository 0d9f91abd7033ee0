//! Teams: vehicles that see each other as moving obstacles (`vehicles[i].separation`,
//! docs/cooperative.md). Without a separation the vehicles fly independently (the golden logs
//! hold that); with one, no pair of the shipped teams comes within its repulsive radius where the
//! same vehicles blind to each other do, the result does not depend on the vehicles' order (no
//! vehicle sees another's future), and bad keys are named.

mod coordination;

use gvf_sim::{RunResult, Sample, Scenario, run};

use super::text;

/// The least distance between two vehicles' logged positions.
fn least_distance(a: &[Sample], b: &[Sample]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p.x - q.x).hypot(p.y - q.y))
        .fold(f64::INFINITY, f64::min)
}

fn without_separation(t: &str) -> String {
    t.lines()
        .filter(|l| !l.starts_with("separation"))
        .collect::<Vec<_>>()
        .join("\n")
}

fn blind_and_seeing(name: &str) -> (RunResult, RunResult) {
    let t = text(name);
    let blind = run(&Scenario::from_toml(&without_separation(&t)).unwrap());
    let seeing = run(&Scenario::from_toml(&t).unwrap());
    (blind, seeing)
}

#[test]
fn separation_keeps_apart_the_pairs_that_collide_blind() {
    for (name, radius) in [("team-crossing", 2.0), ("team-case2-separation", 1.0)] {
        let (blind, seeing) = blind_and_seeing(name);
        assert!(blind.report.team.is_none(), "no separation, no team part");
        let v = &blind.vehicles;
        let closest = (0..v.len())
            .flat_map(|i| (i + 1..v.len()).map(move |j| (i, j)))
            .map(|(i, j)| least_distance(&v[i].samples, &v[j].samples))
            .fold(f64::INFINITY, f64::min);
        let team = seeing.report.team.as_ref().expect("a team part");
        println!(
            "{name}: blind least distance {closest:.3} m; seeing {:.3} m, separations lost {}",
            team.min_distance_m, team.separations_lost
        );
        assert!(closest < radius, "{name}: blind vehicles must collide");
        assert_eq!(team.separations_lost, 0, "{name}");
        assert!(team.min_distance_m > radius, "{name}");
        assert_eq!(team.pairs.len(), v.len() * (v.len() - 1) / 2);
        assert!(
            team.pairs
                .iter()
                .all(|p| p.repulsive_radius_m == Some(radius))
        );
        assert!(seeing.report.vehicles.iter().all(|r| r.objectives.o2));
    }
}

#[test]
fn team_run_does_not_depend_on_the_vehicles_order() {
    let t = text("team-crossing");
    let head = &t[..t.find("[[vehicles]]").unwrap()];
    let blocks: Vec<&str> = t[head.len()..].split("[[vehicles]]").skip(1).collect();
    let reversed = (blocks.iter().rev())
        .map(|b| format!("[[vehicles]]{}\n", b.trim_end()))
        .collect::<Vec<_>>()
        .join("\n");
    let a = run(&Scenario::from_toml(&t).unwrap());
    let b = run(&Scenario::from_toml(&format!("{head}{reversed}")).unwrap());
    let n = a.vehicles.len();
    for i in 0..n {
        let (x, y) = (&a.vehicles[i], &b.vehicles[n - 1 - i]);
        assert_eq!(x.name, y.name);
        assert_eq!(x.samples, y.samples, "{}", x.name);
    }
    let (ta, tb) = (a.report.team.unwrap(), b.report.team.unwrap());
    assert_eq!(ta.min_distance_m, tb.min_distance_m);
    assert_eq!(ta.separations_lost, tb.separations_lost);
}

#[test]
fn a_vehicle_without_separation_is_seen_but_does_not_see() {
    // north1 alone keeps the separation: the others fly blind, and north1 still avoids them.
    let t = text("team-crossing");
    let mut seen = 0;
    let one: String = t
        .lines()
        .filter(|l| {
            let keep = !l.starts_with("separation") || seen == 0;
            seen += usize::from(l.starts_with("separation"));
            keep
        })
        .collect::<Vec<_>>()
        .join("\n");
    let r = run(&Scenario::from_toml(&one).unwrap());
    let team = r.report.team.unwrap();
    let north1 = "north1".to_string();
    let (with, without): (Vec<_>, Vec<_>) = team
        .pairs
        .iter()
        .partition(|p| p.vehicles.contains(&north1));
    assert!(with.iter().all(|p| p.repulsive_radius_m == Some(2.0)));
    assert!(with.iter().all(|p| p.repulsive_entries == 0));
    assert!(without.iter().all(|p| p.repulsive_radius_m.is_none()));
    assert!(without.iter().all(|p| p.repulsive_entries == 0));
    // north2 and south2 are blind to each other and meet on the line.
    let blind = without
        .iter()
        .find(|p| p.vehicles == ["north2".to_string(), "south2".to_string()])
        .unwrap();
    assert!(blind.min_distance_m < 1.0, "{}", blind.min_distance_m);
}

#[test]
fn separation_errors_name_the_key() {
    let t = text("team-crossing");
    let sep = "separation = { reactive_radius = 5.0, repulsive_radius = 2.0 }";
    let cases = [
        (
            "separation = { reactive_radius = 5.0, repulsive_radius = 6.0 }",
            "vehicles[0].separation.repulsive_radius",
            "less than",
        ),
        (
            "separation = { reactive_radius = -5.0, repulsive_radius = 2.0 }",
            "vehicles[0].separation.reactive_radius",
            "",
        ),
        (
            "separation = { reactive_radius = 5.0, repulsive_radius = 2.0, k_o2 = 0.0 }",
            "vehicles[0].separation.k_o2",
            "",
        ),
        (
            "separation = { reactive_radius = 5.0, repulsive_radius = 2.0, radius = 1.0 }",
            "vehicles[0].separation.radius",
            "",
        ),
        (
            "separation = { reactive_radius = 5.0 }",
            "vehicles[0].separation",
            "repulsive_radius",
        ),
        (
            "law = \"l1\"\nseparation = { reactive_radius = 5.0, repulsive_radius = 2.0 }",
            "vehicles[0].separation",
            "only law = \"gvf\"",
        ),
    ];
    for (to, key, words) in cases {
        let e = Scenario::from_toml(&t.replacen(sep, to, 1))
            .expect_err(to)
            .to_string();
        assert!(e.starts_with(key), "{to}: expected {key}, got {e}");
        assert!(e.contains(words), "{e}");
        assert!(!e.contains('\n'), "{e}");
    }
}

#[test]
fn a_separation_without_turn_rate_limit_is_warned() {
    let t = text("team-crossing");
    let s = Scenario::from_toml(&t.replacen("max_turn_rate = 0.6\n", "", 1)).unwrap();
    assert_eq!(s.warnings().len(), 1, "{:?}", s.warnings());
    assert!(s.warnings()[0].starts_with("vehicle north1: a separation without a turn-rate limit"));
    assert!(Scenario::from_toml(&t).unwrap().warnings().is_empty());
}

#[test]
fn a_sampled_loop_sees_the_others_at_its_ticks() {
    // At 50 Hz each vehicle sees the others every step and holds its command; at 5 Hz it sees
    // them every 10 steps and holds both what it saw and its command for 0.2 s: the crossing
    // keeps its separation at 50 Hz and loses it at 5 Hz (docs/cooperative.md, "Where it
    // fails"), and neither flies as the continuous loop does.
    let t = text("team-crossing");
    let at = |hz: &str| {
        let lines = format!("max_turn_rate = 0.6\nguidance_rate = {hz}\n");
        run(&Scenario::from_toml(&t.replace("max_turn_rate = 0.6\n", &lines)).unwrap())
    };
    let continuous = run(&Scenario::from_toml(&t).unwrap());
    let (fast, slow) = (at("50.0"), at("5.0"));
    let (f, s) = (fast.report.team.unwrap(), slow.report.team.unwrap());
    println!(
        "50 Hz: least distance {:.3} m, lost {}; 5 Hz: {:.3} m, lost {}",
        f.min_distance_m, f.separations_lost, s.min_distance_m, s.separations_lost
    );
    assert_eq!(f.separations_lost, 0);
    assert!(f.min_distance_m > 2.0);
    assert!(s.separations_lost > 0);
    assert_ne!(continuous.vehicles[0].samples, fast.vehicles[0].samples);
    assert_ne!(fast.vehicles[0].samples, slow.vehicles[0].samples);
}
