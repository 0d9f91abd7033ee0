//! The `hybrid` circulation from a scenario: it removes a case-1 circling deadlock of `auto`,
//! reports every switch time, and validation warns when the turn-rate condition or the drift
//! assumption of its no-entry guarantee fails (docs/hybrid-avoidance.md).

use gvf_sim::scenario::{CirculationSpec, ScenarioFile};
use gvf_sim::{Scenario, run};

use super::{only_vehicle, text};

fn case1_from(circulation: CirculationSpec) -> Scenario {
    let mut file: ScenarioFile = toml::from_str(&text("paper-case1-static-sinusoid")).unwrap();
    file.vehicles[0].position = [75.0, -7.5];
    file.vehicles[0].heading = std::f64::consts::PI;
    for o in &mut file.obstacles {
        o.circulation = circulation;
    }
    Scenario::from_file_spec(file, String::new()).unwrap()
}

#[test]
fn hybrid_removes_the_case1_circling_deadlock_of_auto() {
    let auto = run(&case1_from(CirculationSpec::Auto));
    let a = only_vehicle(&auto);
    assert!(
        !a.metrics.ended_in_reactive.is_empty(),
        "auto should circle"
    );
    assert!(
        a.metrics.switch_times_s.is_empty(),
        "auto never switches mode"
    );

    let hybrid = run(&case1_from(CirculationSpec::Hybrid));
    let h = only_vehicle(&hybrid);
    assert!(h.objectives.o1 && h.objectives.o2, "{:?}", h.metrics);
    let times = &h.metrics.switch_times_s;
    assert!((1..=8).contains(&times.len()), "switches at {times:?}");
    // The dwell and the radial hysteresis keep switches apart (no chattering).
    let least_gap = times
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min);
    assert!(least_gap > 1.0, "switches at {times:?}");
    let text = hybrid.report.to_text();
    assert!(text.contains("hybrid mode switches"), "{text}");
}

fn with_turn_limit(circulation: &str, r_max: f64) -> Scenario {
    moving(circulation, r_max, 0.0)
}

fn moving(circulation: &str, r_max: f64, velocity: f64) -> Scenario {
    let toml = format!(
        r#"
name = "turn-condition"
[simulation]
duration = 10.0
dt = 0.02
[path]
kind = "line"
[[vehicles]]
name = "v"
position = [-20.0, 0.0]
heading = 0.0
speed = 1.0
max_turn_rate = {r_max}
[[obstacles]]
name = "rock"
center = [0.0, 0.0]
reactive_radius = 4.0
repulsive_radius = 3.0
velocity = [{velocity:?}, 0.0]
circulation = "{circulation}"
"#
    );
    Scenario::from_toml(&toml).unwrap()
}

/// `ρ = u / r_max` against `(R1² − R2²) / (2 R2) = 7/6 m`.
#[test]
fn validation_warns_when_the_turn_rate_condition_fails() {
    let broken = with_turn_limit("hybrid", 0.5);
    assert!(
        broken
            .warnings()
            .iter()
            .any(|w| w.contains("vehicle v and hybrid obstacle rock") && w.contains("2.00 m")),
        "{:?}",
        broken.warnings()
    );
    assert!(with_turn_limit("hybrid", 1.0).warnings().is_empty());
    assert!(with_turn_limit("ccw", 0.5).warnings().is_empty());
}

/// With `ρ = 1 m` the full-rate turn clears the repulsive circle by `√17 − 4 = 0.12 m`: a
/// static obstacle passes, one drifting at 0.1 m/s (`π · 0.1 / 1 = 0.31 m` in a half turn) fails.
#[test]
fn validation_warns_when_the_drift_outruns_the_turn() {
    let head_on = |w: &String| w.contains("head-on approach") && w.contains("0.31 m");
    assert!(!moving("hybrid", 1.0, 0.0).warnings().iter().any(head_on));
    let drifting = moving("hybrid", 1.0, 0.1);
    assert!(
        drifting.warnings().iter().any(head_on),
        "{:?}",
        drifting.warnings()
    );
    assert!(!moving("hybrid", 1.0, 0.02).warnings().iter().any(head_on));
}

#[test]
fn validation_warns_that_drift_voids_the_barrier_guarantee() {
    let s = Scenario::from_toml(&text("moving-obstacle-crossing").replace(
        "repulsive_radius = 2.5",
        "repulsive_radius = 2.5\ncirculation = \"hybrid\"",
    ))
    .unwrap();
    assert!(
        s.warnings().iter().any(|w| w.contains("best effort")),
        "{:?}",
        s.warnings()
    );
    let r = run(&s);
    let v = only_vehicle(&r);
    assert!(v.objectives.o1 && v.objectives.o2, "{:?}", v.metrics);
}
