//! The vehicle models and the autopilot's loop: each model's textbook behaviour, the zero-order
//! hold and the latency, the noise and turbulence statistics, the seeds of a sweep, bad input.

use std::path::Path;

use gvf_core::{ObstacleEval, ObstacleState, Vec2, VehicleState};
use gvf_sim::autopilot::TurnRateLaw;
use gvf_sim::disturbance::{Dryden, generator};
use gvf_sim::plant::{GRAVITY, Plant, PlantState};
use gvf_sim::{Scenario, run};

fn here(name: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/plants")
        .join(name);
    std::fs::read_to_string(p).unwrap()
}

const WING: Plant = Plant::FixedWing {
    bank_time_constant: 0.5,
    max_bank: 0.6458,
    max_roll_rate: 100.0,
};

fn start() -> PlantState {
    PlantState::at(VehicleState {
        position: Vec2::zeros(),
        heading: 0.0,
    })
}

/// Flies `plant` at 15 m/s for `seconds` under the constant command `rate`, every state.
fn fly(plant: Plant, rate: f64, seconds: f64, dt: f64) -> Vec<PlantState> {
    let mut s = start();
    let mut out = vec![s];
    for k in 0..(seconds / dt).round() as usize {
        s = plant.rk4_step(15.0, Vec2::zeros(), k as f64 * dt, dt, &s, |_, _| rate);
        out.push(s);
    }
    out
}

#[test]
fn a_steady_turn_at_the_bank_limit_has_the_rate_g_tan_phi_max_over_v() {
    let last = *fly(WING, 10.0, 20.0, 0.01).last().unwrap();
    assert!(
        (last.internal - 0.6458).abs() < 1e-9,
        "bank {}",
        last.internal
    );
    let r = WING.yaw_rate(15.0, last.internal, 10.0);
    let expected = GRAVITY * 0.6458_f64.tan() / 15.0;
    assert!((r - expected).abs() < 1e-9, "{r} vs {expected}");
    assert_eq!(WING.implied_max_turn_rate(15.0), Some(expected));
}

#[test]
fn the_bank_reaches_63_percent_of_its_command_at_the_time_constant() {
    // A command inside the limit: φ_c = atan(u r_c / g).
    let rate = 0.2;
    let target = (15.0 * rate / GRAVITY).atan();
    let states = fly(WING, rate, 2.0, 0.001);
    let at_tau = states[500].internal / target;
    assert!((at_tau - (1.0 - (-1.0_f64).exp())).abs() < 1e-6, "{at_tau}");
    let at_3tau = states[1500].internal / target;
    assert!(
        (at_3tau - (1.0 - (-3.0_f64).exp())).abs() < 1e-6,
        "{at_3tau}"
    );
}

#[test]
fn the_roll_rate_limit_caps_the_bank_rate() {
    let wing = Plant::FixedWing {
        bank_time_constant: 0.1,
        max_bank: 1.2,
        max_roll_rate: std::f64::consts::FRAC_PI_2,
    };
    let states = fly(wing, 100.0, 0.5, 0.01);
    // (1.2 − φ)/0.1 > π/2 until φ ≈ 1.04: the bank climbs at exactly π/2 rad/s meanwhile.
    for k in 1..=50 {
        let p = (states[k].internal - states[k - 1].internal) / 0.01;
        assert!(
            (p - std::f64::consts::FRAC_PI_2).abs() < 1e-9,
            "step {k}: {p}"
        );
    }
}

#[test]
fn the_boat_yaw_rate_follows_nomoto_first_order_step_response() {
    let boat = Plant::Boat {
        yaw_time_constant: 0.5,
        rudder_gain: 2.0,
        max_rudder: 0.6,
        yaw_rate_gain: 0.0,
    };
    let states = fly(boat, 0.4, 3.0, 0.001);
    // δ = r_c / K = 0.2 inside the limit: r(t) = r_c (1 − e^(−t/T)).
    for (k, t) in [(500, 0.5), (1000, 1.0), (3000, 3.0)] {
        let expected = 0.4 * (1.0 - (-t / 0.5_f64).exp());
        assert!((states[k].internal - expected).abs() < 1e-9, "t {t}");
    }
    // Beyond the rudder limit the rate settles at K δ_max.
    let last = fly(boat, 5.0, 10.0, 0.001).last().unwrap().internal;
    assert!((last - 1.2).abs() < 1e-6, "{last}");
    assert_eq!(boat.implied_max_turn_rate(15.0), Some(1.2));
    // Yaw-rate feedback shortens the closed loop to T / (1 + K k_r).
    let fast = Plant::Boat {
        yaw_time_constant: 0.5,
        rudder_gain: 2.0,
        max_rudder: 0.6,
        yaw_rate_gain: 0.5,
    };
    let s = fly(fast, 0.4, 1.0, 0.001);
    let expected = 0.4 * (1.0 - (-0.25 / 0.25_f64).exp());
    assert!(
        (s[250].internal - expected).abs() < 1e-9,
        "{}",
        s[250].internal
    );
}

/// A scenario without obstacles: the law is then a function of the state alone.
fn open_sky(vehicle_extra: &str) -> Scenario {
    Scenario::from_toml(&format!(
        r#"
name = "open"
[simulation]
duration = 20.0
dt = 0.01
[path]
kind = "circle"
radius = 90.0
[[vehicles]]
name = "v"
position = [300.0, 0.0]
heading = 1.0
speed = 15.0
{vehicle_extra}
"#
    ))
    .unwrap()
}

/// Steps vehicle 0 of `s` to the end: per step, the applied rate and the state at its start.
fn steps(s: &Scenario) -> Vec<(f64, VehicleState<f64>)> {
    let law = s.law(0);
    let mut ap = s.autopilot(0);
    let mut latches: Vec<ObstacleState> = vec![];
    let mut out: Vec<ObstacleEval<f64>> = vec![];
    (0..s.steps())
        .map(|k| {
            let st = ap.step(
                &law,
                k as f64 * s.dt(),
                s.dt(),
                &mut latches,
                &mut out,
                None,
            );
            (st.recorded.rate, st.from.pose)
        })
        .collect()
}

#[test]
fn a_sampled_loop_holds_the_command_between_its_ticks() {
    // The plain law, so that the held command is the law's rate at the tick.
    let s = open_sky("model = \"fixed-wing\"\nguidance_rate = 20.0\nlag_compensation = false");
    let law = s.law(0);
    let run = steps(&s);
    for (k, (rate, _)) in run.iter().enumerate() {
        let tick = k - k % 5;
        let (_, at_tick) = run[tick];
        let fresh = law.rate(tick as f64 * 0.01, &at_tick, &[]);
        assert_eq!(
            *rate, fresh,
            "step {k}: the command of the tick at step {tick}"
        );
    }
    // Not a constant: the command does change at the ticks.
    assert!(run.windows(2).any(|w| w[0].0 != w[1].0));
}

#[test]
fn latency_delays_the_command_by_whole_steps() {
    let s = open_sky(
        "model = \"fixed-wing\"\nguidance_rate = 20.0\nlatency = 0.12\nlag_compensation = false",
    );
    let law = s.law(0);
    let run = steps(&s);
    for (k, (rate, _)) in run.iter().enumerate() {
        if k < 12 {
            assert_eq!(*rate, 0.0, "no command has arrived at step {k}");
            continue;
        }
        let tick = (k - 12) - (k - 12) % 5;
        let fresh = law.rate(tick as f64 * 0.01, &run[tick].1, &[]);
        assert_eq!(
            *rate, fresh,
            "step {k}: the command of step {tick}, 0.12 s earlier"
        );
    }
}

#[test]
fn the_position_noise_the_law_sees_has_its_standard_deviation() {
    let s = open_sky("guidance_rate = 100.0\nnoise = { position = 2.0, heading = 0.1 }");
    let mut rng = generator(0, 0, 0, 0);
    let n = 200_000;
    let draws: Vec<f64> = (0..n)
        .map(|_| gvf_sim::disturbance::gaussian(&mut rng))
        .collect();
    let mean = draws.iter().sum::<f64>() / f64::from(n);
    let var = draws.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / f64::from(n);
    assert!(
        mean.abs() < 0.01 && (var - 1.0).abs() < 0.01,
        "{mean} {var}"
    );
    // The noisy run differs from the clean one and repeats itself.
    let clean = run(&open_sky("guidance_rate = 100.0"));
    let a = run(&s);
    let b = run(&s);
    assert_eq!(a.vehicles, b.vehicles);
    assert_ne!(a.vehicles, clean.vehicles);
}

#[test]
fn dryden_gusts_have_the_variance_sigma_squared_on_both_axes() {
    // u dt / L = 15 · 0.05 / 200: correlated over 267 samples; 4·10⁶ samples ≈ 15 000
    // correlation lengths, so the sample variance is within a few percent.
    let mut d = Dryden::new(1.06, 200.0, 15.0, 0.05, generator(7, 0, 0, 1));
    let n = 4_000_000;
    let (mut su, mut sv, mut suu, mut svv) = (0.0, 0.0, 0.0, 0.0);
    for _ in 0..n {
        let (u, v) = d.body();
        su += u;
        sv += v;
        suu += u * u;
        svv += v * v;
        d.advance();
    }
    let nf = f64::from(n);
    let var_u = suu / nf - (su / nf).powi(2);
    let var_v = svv / nf - (sv / nf).powi(2);
    let s2 = 1.06 * 1.06;
    assert!((var_u / s2 - 1.0).abs() < 0.05, "var u {var_u}");
    assert!((var_v / s2 - 1.0).abs() < 0.05, "var v {var_v}");
}

#[test]
fn a_fixed_wing_flies_case_2_at_15_times_its_scale_from_a_scenario_file() {
    let s = Scenario::from_toml(&here("fixed-wing-case2-x15.toml")).unwrap();
    let r = run(&s);
    let v = &r.report.vehicles[0];
    assert!(v.objectives.o1 && v.objectives.o2, "{}", r.report.to_text());
    // The law saturates at the bank limit's rate, never beyond.
    let r_max = GRAVITY * 0.6458_f64.tan() / 15.0;
    assert!(v.metrics.max_abs_turn_rate <= r_max + 1e-12);
}

/// The error of the open-sky scenario with `extra` in its vehicle, or of the scenario with
/// `wind` as its `[wind]` table.
fn error(vehicle_extra: &str, wind: &str) -> String {
    let text = format!(
        r#"
name = "bad"
[simulation]
duration = 10.0
dt = 0.01
[path]
kind = "circle"
radius = 90.0
[wind]
{wind}
[[vehicles]]
name = "v"
position = [300.0, 0.0]
heading = 1.0
speed = 15.0
{vehicle_extra}
"#
    );
    Scenario::from_toml(&text).unwrap_err().to_string()
}

/// Each case (the vehicle's extra keys, the wind's, the key named) is refused with one line
/// that starts with its key.
fn assert_refused(cases: &[(String, &str, &str)]) {
    for (vehicle, wind, key) in cases {
        let e = error(vehicle, wind);
        assert!(e.starts_with(key), "{vehicle} {wind}: {e}");
        assert!(!e.contains('\n'), "{e}");
    }
}

#[test]
fn bad_model_keys_are_refused_with_their_key() {
    let fw = "model = \"fixed-wing\"\n";
    let boat = "model = \"boat\"\n";
    assert_refused(&[
        (
            format!("{fw}bank_time_constant = 0.0"),
            "",
            "vehicles[0].bank_time_constant",
        ),
        (
            format!("{fw}bank_time_constant = -0.5"),
            "",
            "vehicles[0].bank_time_constant",
        ),
        (format!("{fw}max_bank = 1.5708"), "", "vehicles[0].max_bank"),
        (
            format!("{fw}max_roll_rate = 0"),
            "",
            "vehicles[0].max_roll_rate",
        ),
        (
            format!("{fw}max_turn_rate = 0.5"),
            "",
            "vehicles[0].max_turn_rate",
        ),
        (
            format!("{boat}yaw_time_constant = -1"),
            "",
            "vehicles[0].yaw_time_constant",
        ),
        (
            format!("{boat}rudder_gain = 0"),
            "",
            "vehicles[0].rudder_gain",
        ),
        (
            format!("{boat}max_rudder = 2"),
            "",
            "vehicles[0].max_rudder",
        ),
        (
            format!("{boat}yaw_rate_gain = -1"),
            "",
            "vehicles[0].yaw_rate_gain",
        ),
        (
            format!("{boat}bank_time_constant = 0.5"),
            "",
            "vehicles[0].bank_time_constant",
        ),
        (
            format!("{fw}rudder_gain = 1"),
            "",
            "vehicles[0].rudder_gain",
        ),
    ]);
    let both = error(&format!("{fw}max_turn_rate = 0.5"), "");
    assert!(both.contains("max_bank"), "names both keys: {both}");
}

#[test]
fn bad_loop_keys_are_refused_with_their_key() {
    assert_refused(&[
        ("max_bank = 0.5".into(), "", "vehicles[0].max_bank"),
        ("model = \"glider\"".into(), "", "vehicles[0].model"),
        (
            "guidance_rate = 101.0".into(),
            "",
            "vehicles[0].guidance_rate",
        ),
        (
            "guidance_rate = 0.0".into(),
            "",
            "vehicles[0].guidance_rate",
        ),
        ("latency = 0.1".into(), "", "vehicles[0].latency"),
        (
            "guidance_rate = 20.0\nlatency = -0.1".into(),
            "",
            "vehicles[0].latency",
        ),
        ("noise = { position = 1.0 }".into(), "", "vehicles[0].noise"),
        (
            "guidance_rate = 20.0\nnoise = { heading = -1.0 }".into(),
            "",
            "vehicles[0].noise.heading",
        ),
        (
            "guidance_rate = 20.0\nnoise = { colour = 1.0 }".into(),
            "",
            "vehicles[0].noise",
        ),
    ]);
}

#[test]
fn bad_wind_keys_are_refused_with_their_key() {
    assert_refused(&[
        (String::new(), "turbulence = \"severe\"", "wind.turbulence"),
        (
            String::new(),
            "turbulence_sigma = -1.0",
            "wind.turbulence_sigma",
        ),
        (
            String::new(),
            "turbulence = \"light\"\nturbulence_length = 0.0",
            "wind.turbulence_length",
        ),
        (
            String::new(),
            "turbulence_length = 100.0",
            "wind.turbulence_length",
        ),
    ]);
}

#[test]
fn the_report_and_the_log_carry_the_model_state_of_a_fixed_wing_only() {
    let s = Scenario::from_toml(&here("fixed-wing-case2-x15.toml")).unwrap();
    let r = run(&s);
    let p = r.report.vehicles[0].plant.as_ref().unwrap();
    assert_eq!(p.model, "fixed-wing");
    let bank = p.max_abs_bank.unwrap();
    assert!(bank > 0.5 && bank <= 0.6458 + 1e-12, "{bank}");
    assert!(r.report.to_text().contains("max |bank|"));
    let v = &r.vehicles[0];
    assert_eq!(v.plant.len(), v.samples.len());
    assert!(v.plant.iter().zip(&v.samples).all(|(p, s)| p.t == s.t));
    let log = gvf_sim::log::mcap_bytes(&s, &r).unwrap();
    let has = |needle: &[u8]| log.windows(needle.len()).any(|w| w == needle);
    assert!(has(b"/vehicle/plane/plant"));
    // The unicycle has none of it.
    let u = Scenario::from_toml(&here("fixed-wing-case2-x15.toml").replace(
        "model = \"fixed-wing\"\nmax_bank = 0.6458\nbank_time_constant = 0.5\n",
        "",
    ))
    .unwrap();
    let ru = run(&u);
    assert!(ru.report.vehicles[0].plant.is_none() && ru.vehicles[0].plant.is_empty());
    let json = serde_json::to_string(&ru.report).unwrap();
    assert!(!json.contains("plant"));
    let log = gvf_sim::log::mcap_bytes(&u, &ru).unwrap();
    assert!(!log.windows(6).any(|w| w == b"/plant"));
}

const SWEEP: &str = r#"
[sweep]
mode = "random"
samples = 12
seed = 3
[sweep.start]
x = [400.0, 900.0]
y = [600.0, 1100.0]
heading = [-3.14159, 3.14159]
[[sweep.vary]]
key = "vehicles[0].bank_time_constant"
values = [0.25, 1.0]
[[sweep.vary]]
key = "vehicles[0].guidance_rate"
values = [10.0, 50.0]
[[sweep.vary]]
key = "vehicles[0].noise.position"
values = [0.0, 3.0]
[[sweep.vary]]
key = "wind.turbulence_sigma"
values = [0.0, 2.12]
"#;

#[test]
fn a_sweep_varies_the_new_keys_and_its_noisy_table_does_not_depend_on_the_threads() {
    let base = here("fixed-wing-case2-x15.toml")
        .replace("duration = 450.0", "duration = 40.0")
        .replace("dt = 0.01", "dt = 0.02");
    let sweep = gvf_sim::Sweep::from_toml(&format!("{base}\n{SWEEP}")).unwrap();
    let rows = |threads| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let mut out = Vec::new();
        let done = pool
            .install(|| sweep.run_range(0..sweep.len(), None, &|| {}, |r| out.extend(r)))
            .unwrap();
        assert!(done);
        out
    };
    let one = rows(1);
    assert_eq!(one, rows(2));
    // Each row is the run of its scenario alone (its own stream of the seed).
    for i in [0u64, 5, 11] {
        let s = sweep.scenario(i).unwrap();
        let alone = run(&s).report.vehicles[0].metrics.final_abs_phi;
        assert_eq!(
            format!("{alone}"),
            format!("{}", one[i as usize].report.metrics.final_abs_phi)
        );
    }
    // The varied keys reach the runs.
    let s = sweep.scenario(0).unwrap();
    let text = sweep.scenario_toml(0);
    assert!(text.contains("bank_time_constant") && text.contains("turbulence_sigma"));
    assert!(s.vehicles()[0].sampling.is_some());
}

#[test]
fn a_vehicle_run_alone_draws_the_same_noise_and_gusts_as_in_its_scenario() {
    let text = here("fixed-wing-case2-x15.toml")
        .replace("duration = 450.0", "duration = 30.0")
        .replace("[gains]", "[wind]\nturbulence = \"moderate\"\n\n[gains]")
        .replace(
            "guidance_rate = 20.0\n",
            "guidance_rate = 20.0\nnoise = { position = 2.0, heading = 0.05 }\n",
        );
    let second = "\n[[vehicles]]\nname = \"two\"\nposition = [700.0, 900.0]\nheading = 0.0\nspeed = 15.0\nmodel = \"fixed-wing\"\nguidance_rate = 20.0\nnoise = { position = 2.0 }\n";
    let s = Scenario::from_toml(&(text + second)).unwrap();
    let both = run(&s);
    let alone = run(&s.single_vehicle(1));
    assert_eq!(both.vehicles[1], alone.vehicles[0]);
    assert_ne!(
        both.vehicles[0].samples[100].x,
        both.vehicles[1].samples[100].x
    );
}

#[test]
fn a_run_records_the_command_in_force_and_its_effort() {
    // Logged every step: the run's rate column is the loop's held, delayed command.
    let s = open_sky("model = \"fixed-wing\"\nguidance_rate = 20.0\nlatency = 0.12\n");
    let mut file = s.spec().clone();
    file.simulation.log_rate = 100.0;
    let s = Scenario::from_spec(file).unwrap();
    let flown = steps(&s);
    let r = run(&s);
    let logged: Vec<f64> = r.vehicles[0].samples.iter().map(|x| x.rate).collect();
    let applied: Vec<f64> = flown.iter().map(|f| f.0).collect();
    assert_eq!(logged[..applied.len()], applied[..]);
    let effort: f64 = applied.iter().map(|r| r * r * s.dt()).sum();
    let m = &r.report.vehicles[0].metrics;
    assert!((m.control_effort - effort).abs() < 1e-9 * effort.max(1.0));
}
