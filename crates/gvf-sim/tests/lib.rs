//! Golden runs of the shipped scenarios against the paper's objectives, formula paths against
//! built-ins, and scenario validation errors.

use std::path::{Path, PathBuf};

use gvf_sim::{RunResult, Scenario, run};

mod baselines;
mod contour;
mod fuzz;
mod hostile;

mod hybrid;
mod metrics;
mod parametric;
mod sweep;
mod team;

fn scenario_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios")
        .join(format!("{name}.toml"))
}

fn load(name: &str) -> Scenario {
    Scenario::from_path(&scenario_path(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn text(name: &str) -> String {
    std::fs::read_to_string(scenario_path(name)).unwrap()
}

fn only_vehicle(r: &RunResult) -> &gvf_sim::record::VehicleReport {
    assert_eq!(r.report.vehicles.len(), 1);
    &r.report.vehicles[0]
}

/// Paper case 1 and case 2 meet O1 and O2, crossing both reactive areas, with the clearance
/// margin printed (see the closing notes for the figures).
#[test]
fn paper_cases_meet_o1_and_o2() {
    for name in ["paper-case1-static-sinusoid", "paper-case2-moving-circle"] {
        let r = run(&load(name));
        let v = only_vehicle(&r);
        let m = &v.metrics;
        println!(
            "{name}: clearances {:?} m, converged at {:?} s, final |phi| {:e}",
            m.min_clearance_m, m.convergence_time_s, m.final_abs_phi
        );
        assert!(
            v.objectives.o1 && v.objectives.o2,
            "{name}: {:?}",
            v.objectives
        );
        assert_eq!(m.repulsive_entries, 0);
        assert!(
            m.obstacles.iter().all(|o| o.reactive_entries >= 1),
            "{name}: the approach must cross every reactive area"
        );
        assert!(
            m.min_clearance_m.iter().all(|&c| c > 0.5),
            "{name}: {:?}",
            m.min_clearance_m
        );
        assert!(m.final_abs_phi < 1e-6, "{name}: {}", m.final_abs_phi);
    }
}

/// The spec's "Known behaviour": an approach that meets O1 against the fixed counter-clockwise
/// circulation enters the repulsive circle; `auto` stays out on the same geometry. The
/// objectives say so honestly.
#[test]
fn ccw_enters_repulsive_circle_where_auto_stays_out() {
    let ccw = run(&load("avoidance-ccw"));
    let auto = run(&load("avoidance-auto"));
    let (c, a) = (only_vehicle(&ccw), only_vehicle(&auto));
    println!(
        "ccw clearance {:?}, auto clearance {:?}",
        c.metrics.min_clearance_m, a.metrics.min_clearance_m
    );
    assert!(c.metrics.repulsive_entries >= 1);
    assert!(c.metrics.min_clearance_m[0] < 0.0);
    assert!(!c.objectives.o2, "an entry into a repulsive area fails O2");
    assert_eq!(a.metrics.repulsive_entries, 0);
    assert!(a.metrics.min_clearance_m[0] > 4.0);
    assert!(a.objectives.o1 && a.objectives.o2);
}

/// Every shipped scenario validates and runs to a finite end.
#[test]
fn every_scenario_runs() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let mut n = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.extension().is_some_and(|e| e == "toml") {
            let s = Scenario::from_path(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            let r = run(&s);
            for v in &r.vehicles {
                assert!(
                    v.samples
                        .iter()
                        .all(|s| s.phi.is_finite() && s.rate.is_finite()),
                    "{}",
                    p.display()
                );
            }
            n += 1;
        }
    }
    assert!(n >= 8);
}

/// The largest difference in position or heading between two runs' samples.
fn max_diff(a: &[gvf_sim::Sample], b: &[gvf_sim::Sample]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(p, q)| {
            (p.x - q.x)
                .abs()
                .max((p.y - q.y).abs())
                .max((p.psi - q.psi).abs())
        })
        .fold(0.0, f64::max)
}

/// The paper's scenarios written with formula paths give the built-ins' trajectories to 1e-9.
#[test]
fn formula_paths_reproduce_builtin_trajectories() {
    let cases = [
        (
            "paper-case1-static-sinusoid",
            "kind = \"sinusoid\"\namplitude = 20.0\nwavelength = 25.0",
            "kind = \"expr\"\nphi = \"y - A*sin(2*pi*x/L)\"\nparams = { A = 20.0, L = 25.0 }",
        ),
        (
            "paper-case2-moving-circle",
            "kind = \"circle\"\nradius = 6.0",
            "kind = \"expr\"\nphi = \"x^2 + y^2 - r^2\"\nparams = { r = 6.0 }",
        ),
    ];
    for (name, builtin, formula) in cases {
        let t = text(name);
        assert!(t.contains(builtin), "{name}");
        let a = run(&Scenario::from_toml(&t).unwrap());
        let b = run(&Scenario::from_toml(&t.replace(builtin, formula)).unwrap());
        let d = max_diff(&a.vehicles[0].samples, &b.vehicles[0].samples);
        println!("{name}: max trajectory difference formula vs built-in {d:e}");
        assert!(d < 1e-9, "{name}: {d}");
    }
}

fn err(toml: &str) -> String {
    Scenario::from_toml(toml)
        .expect_err("must be rejected")
        .to_string()
}

/// Each class of bad input names its key.
#[test]
fn validation_errors_name_the_key() {
    let base = text("paper-case2-moving-circle");
    let cases: &[(&str, &str, &str)] = &[
        (
            "repulsive_radius = 2.0",
            "repulsive_radius = 7.0",
            "obstacles[1].repulsive_radius",
        ),
        (
            "reactive_radius = 8.0",
            "reactive_radius = -8.0",
            "obstacles[0].reactive_radius",
        ),
        (
            "velocity = [0.3, 0.0]",
            "velocity = [1.5, 0.0]",
            "vehicles[0].speed",
        ),
        ("speed = 1.0", "speed = 0.0", "vehicles[0].speed"),
        ("dt = 0.02", "dt = 0.0", "simulation.dt"),
        ("dt = 0.02", "dt = 1000.0", "simulation.dt"),
        ("duration = 450.0", "duration = nan", "simulation.duration"),
        ("duration = 450.0", "duration = 1e12", "simulation.duration"),
        (
            "duration = 450.0",
            "duration = 1e6\nlog_rate = 50.0",
            "simulation.log_rate",
        ),
        ("k_p2 = 1.0", "k_p2 = -1.0", "gains.k_p2"),
        ("l_p = 100.0", "l_p = 0.0", "blend.l_p"),
        (
            "radius = 6.0",
            "radius = 6.0\nsemi_axes = [1.0, 2.0]",
            "path.semi_axes",
        ),
        (
            "radius = 6.0",
            "radius = 6.0\nradious = 1.0",
            "path.radious",
        ),
        (
            "name = \"uav1\"",
            "name = \"uav1\"\ncolour = \"red\"",
            "vehicles[0].colour",
        ),
        ("radius = 6.0\n", "", "path.radius"),
        (
            "duration = 450.0",
            "duration = \"long\"",
            "simulation.duration",
        ),
        (
            "[[obstacles]]\nname = \"O2\"",
            "[[obstacles]]\nname = \"O2\"\ncirculation = \"sideways\"",
            "obstacles[1].circulation",
        ),
        ("name = \"paper-case2-moving-circle\"\n", "", "name"),
        ("center = [30.0, 20.0]\n", "", "obstacles[0].center"),
        ("dt = 0.02\n", "", "simulation.dt"),
    ];
    for (from, to, key) in cases {
        assert!(base.contains(from), "{from}");
        let e = err(&base.replacen(from, to, 1));
        assert!(e.starts_with(key), "{to:?}: expected key {key}, got {e}");
        assert!(!e.contains('\n'), "one line: {e}");
    }
}

/// Formula errors: syntax with its column, unknown names, and a formula that is not finite at
/// a vehicle's initial position, all under `path.phi`.
#[test]
fn formula_errors_name_path_phi() {
    let base = text("paper-case2-moving-circle").replace(
        "kind = \"circle\"\nradius = 6.0",
        "kind = \"expr\"\nphi = \"PHI\"",
    );
    let e = err(&base.replace("PHI", "x^2 + * y"));
    assert!(e.starts_with("path.phi") && e.contains("column 7"), "{e}");
    let e = err(&base.replace("PHI", "x^2 + z^2 - 36"));
    assert!(e.starts_with("path.phi") && e.contains("`z`"), "{e}");
    // The vehicle starts at (45, 65): ln(x - 50) is not finite there.
    let e = err(&base.replace("PHI", "ln(x - 50) - y"));
    assert!(
        e.starts_with("path.phi") && e.contains("vehicles[0].position"),
        "{e}"
    );
    let e = err(&base
        .replace("PHI", "x - y")
        .replace("kind = \"expr\"", "kind = \"expr\"\nradius = 2.0"));
    assert!(e.starts_with("path.radius"), "{e}");
}

/// The MCAP log of a scenario is the same bytes every time.
#[test]
fn log_is_deterministic() {
    let s = load("paper-case2-moving-circle");
    let a = gvf_sim::log::mcap_bytes(&s, &run(&s)).unwrap();
    let b = gvf_sim::log::mcap_bytes(&s, &run(&s)).unwrap();
    assert_eq!(a, b);
    assert!(a.len() > 1000);
}

/// Several vehicles run independently: each vehicle's run equals its run alone.
#[test]
fn vehicles_are_independent() {
    let t = text("paper-case2-moving-circle");
    let two = t.clone()
        + "\n[[vehicles]]\nname = \"uav2\"\nposition = [-30.0, -20.0]\nheading = 0.0\nspeed = 1.2\n";
    let r2 = run(&Scenario::from_toml(&two).unwrap());
    let r1 = run(&Scenario::from_toml(&t).unwrap());
    assert_eq!(r2.vehicles.len(), 2);
    assert_eq!(r2.vehicles[0].samples, r1.vehicles[0].samples);
    assert!(r2.report.vehicles[1].objectives.o1);
}

/// Wind the guidance does not know leaves a residual error (O1 fails honestly); the same
/// geometry with the wind known converges.
#[test]
fn unknown_wind_fails_o1_known_wind_converges() {
    let t = text("unknown-wind");
    let unknown = run(&Scenario::from_toml(&t).unwrap());
    let known = run(&Scenario::from_toml(&t.replace("known = false", "known = true")).unwrap());
    let (u, k) = (only_vehicle(&unknown), only_vehicle(&known));
    println!(
        "final distance: unknown wind {} m, known wind {} m",
        u.metrics.final_distance_m, k.metrics.final_distance_m
    );
    assert!(!u.objectives.o1);
    assert!(u.metrics.convergence_time_s.is_none());
    assert!(k.objectives.o1 && k.metrics.final_distance_m < 1e-6);
}

/// The rows of `sweep` run on a pool of `threads`.
fn sweep_rows(sweep: &gvf_sim::Sweep, threads: usize) -> Vec<gvf_sim::sweep::Row> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let mut out = Vec::new();
    let complete = pool
        .install(|| sweep.run_range(0..sweep.len(), None, &|| {}, |r| out.extend(r)))
        .unwrap();
    assert!(complete);
    out.sort_by_key(|r| r.index);
    out
}
