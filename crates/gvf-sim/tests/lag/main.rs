//! The law under a vehicle model's lag in the runner (docs/real-vehicles.md): the avoidable set
//! per model, the warnings of the lag's assumptions, the key's validation, and a small part of a
//! shipped campaign.
#![allow(missing_docs, clippy::unreadable_literal)]

use gvf_sim::sweep::avoidable;
use gvf_sim::{Scenario, Sweep};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

fn read(path: &str) -> String {
    std::fs::read_to_string(format!("{ROOT}/{path}")).unwrap()
}

/// The fixed-wing case 2 x 15 at bank lag `tau` and loop `rate`, started `d` m south of O1.
fn fixed_wing(tau: f64, rate: f64, d: f64) -> Scenario {
    let text = read("scenarios/fixed-wing-case2-x15.toml")
        .replace(
            "bank_time_constant = 0.5",
            &format!("bank_time_constant = {tau}"),
        )
        .replace("guidance_rate = 20.0", &format!("guidance_rate = {rate}"))
        .replace(
            "position = [675.0, 975.0]",
            &format!("position = [450.0, {}]", 300.0 - d),
        );
    Scenario::from_toml(&text).unwrap()
}

/// O1 (R2 = 45 m) for the fixed-wing at 1 s / 10 Hz: `ρ = u / r_max` with `r_max = g tan 37° / u`,
/// the margin `μ₀ = u max(τ, 2 φ_max / p_max) + 4 u (T + L) = 15 + 6 m`, and the avoidable distance
/// `√((R2 + μ₀)² + 2 (R2 + μ₀) ρ)` = 91.5 m against the ideal vehicle's √(R2² + 2 R2 ρ) = 69.0 m.
#[test]
fn avoidable_set_shrinks_by_the_model_margin() {
    let rho = 15.0 / (9.80665 * 0.6458_f64.tan() / 15.0);
    let lagged = ((66.0_f64).powi(2) + 2.0 * 66.0 * rho).sqrt();
    let ideal = (45.0_f64.powi(2) + 2.0 * 45.0 * rho).sqrt();
    assert!(
        (lagged - 91.5).abs() < 0.05 && (ideal - 69.0).abs() < 0.05,
        "{lagged} {ideal}"
    );
    for (d, expect) in [(lagged - 0.1, false), (lagged + 0.1, true)] {
        assert_eq!(
            avoidable(&fixed_wing(1.0, 10.0, d), 0)[0],
            expect,
            "fixed-wing at {d}"
        );
    }
    // The same start on the ideal unicycle with the fixed-wing's turn-rate limit.
    let unicycle = |d: f64| {
        let text = read("scenarios/fixed-wing-case2-x15.toml")
            .replace("model = \"fixed-wing\"\nmax_bank = 0.6458\nbank_time_constant = 0.5\nguidance_rate = 20.0", &format!("max_turn_rate = {}", 15.0 / rho))
            .replace("position = [675.0, 975.0]", &format!("position = [450.0, {}]", 300.0 - d));
        let s = Scenario::from_toml(&text).unwrap();
        assert!(s.vehicles()[0].lag.is_none());
        avoidable(&s, 0)[0]
    };
    assert!(!unicycle(ideal - 0.1));
    assert!(unicycle(ideal + 0.1));
    assert!(
        unicycle(lagged - 0.1),
        "the ideal vehicle avoids where the lagged one cannot"
    );
}

/// The model's lag as the law receives it: the fixed-wing's bank lag and roll-rate reversal, the
/// boat's closed rudder loop, the loop's period and latency in whole steps.
#[test]
fn the_law_receives_the_model_lag() {
    let s = fixed_wing(1.0, 10.0, 200.0);
    let lag = s.vehicles()[0].lag;
    assert_eq!(lag.time_constant(), 1.0);
    assert!((lag.period() - 0.1).abs() < 1e-12);
    assert!((lag.settle_time() - 1.0).abs() < 1e-12);
    let s = fixed_wing(0.5, 20.0, 200.0);
    let reversal = 2.0 * 0.6458 / std::f64::consts::FRAC_PI_2;
    assert!((s.vehicles()[0].lag.settle_time() - reversal).abs() < 1e-12);
    let boat = read("scenarios/boat-case1.toml").replace(
        "guidance_rate = 20.0",
        "guidance_rate = 20.0\nyaw_rate_gain = 0.4\nlatency = 0.03",
    );
    let lag = Scenario::from_toml(&boat).unwrap().vehicles()[0].lag;
    assert!((lag.time_constant() - 0.5 / (1.0 + 2.5 * 0.4)).abs() < 1e-12);
    assert!((lag.settle_time() - 0.5).abs() < 1e-12);
    assert!((lag.latency() - 0.03).abs() < 1e-12);
}

fn warnings(text: &str) -> Vec<String> {
    Scenario::from_toml(text).unwrap().warnings().to_vec()
}

/// Validation warns where a guarantee's assumption fails: a lag that breaks the hybrid mode's
/// no-entry condition, a loop too slow for the compensation, an uncompensated underdamped loop;
/// the shipped scenarios meet every one.
#[test]
fn validation_warns_where_the_lag_breaks_an_assumption() {
    let base = read("scenarios/fixed-wing-case2-x15.toml");
    let has = |w: &[String], what: &str| w.iter().any(|x| x.contains(what));
    for file in [
        "scenarios/fixed-wing-case2-x15.toml",
        "scenarios/boat-case1.toml",
    ] {
        let w = warnings(&read(file));
        assert!(!has(&w, "lag") && !has(&w, "loop"), "{file}: {w:?}");
    }
    let slow = base.replace("bank_time_constant = 0.5", "bank_time_constant = 3.0");
    assert!(has(
        &warnings(&slow),
        "turn-rate lag breaks the no-entry guarantee"
    ));
    let coarse = base.replace("guidance_rate = 20.0", "guidance_rate = 1.0");
    assert!(has(
        &warnings(&coarse),
        "exceed the lag compensation's bound"
    ));
    let off = base.replace(
        "guidance_rate = 20.0",
        "guidance_rate = 20.0\nlag_compensation = false",
    );
    let w = warnings(&off);
    assert!(
        has(
            &w,
            "without lag compensation its heading loop is underdamped"
        ),
        "{w:?}"
    );
    assert!(!has(&w, "compensation's bound"));
}

#[test]
fn lag_compensation_must_be_a_boolean() {
    let text = read("scenarios/boat-case1.toml").replace(
        "guidance_rate = 20.0",
        "guidance_rate = 20.0\nlag_compensation = \"yes\"",
    );
    let e = Scenario::from_toml(&text).unwrap_err().to_string();
    assert!(e.contains("vehicles[0].lag_compensation"), "{e}");
}

/// The first runs of the shipped 1 s / 10 Hz fixed-wing campaign, `hybrid` with compensation:
/// every run converges and ends outside every reactive area, none enters a repulsive circle
/// from a start avoidable for the model.
#[test]
fn shipped_fixed_wing_campaign_keeps_its_acceptance() {
    let dir = format!("{ROOT}/scenarios/sweeps");
    let text = read("scenarios/sweeps/fixed-wing-case2-lag1.0.toml")
        .replace("samples = 300", "samples = 6")
        .replace(
            "values = [\"ccw\", \"auto\", \"hybrid\"]",
            "values = [\"hybrid\"]",
        )
        .replace("values = [true, false]", "values = [true]");
    let sweep = Sweep::from_toml_in(&text, std::path::Path::new(&dir)).unwrap();
    assert_eq!(sweep.len(), 6);
    for i in 0..sweep.len() {
        let row = sweep.run_one(i, None).unwrap().unwrap();
        let r = &row.report;
        assert!(r.objectives.o1, "run {i}: {}", sweep.describe(i));
        assert!(r.metrics.ended_in_reactive.is_empty(), "run {i}");
        for (o, avoidable) in r.metrics.obstacles.iter().zip(&row.avoidable) {
            assert!(
                !(*avoidable && o.repulsive_entries > 0),
                "run {i} enters {}",
                o.name
            );
        }
    }
}
