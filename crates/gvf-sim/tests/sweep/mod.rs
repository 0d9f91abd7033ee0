//! Sweeps: the same table whatever the thread count, rows equal to the run done alone, and bad
//! sweep specs named by their key.

use gvf_sim::sweep::{Outcome, Row, clears_head_on, wilson};
use gvf_sim::{Scenario, Sweep, run};

mod compose;

/// Paper case 1 cut to 60 s at a step of 0.05 s (parsed and edited), so that a sweep of a few
/// dozen runs takes a moment, then `sweep`.
fn case1(sweep: &str) -> String {
    let mut base: toml_edit::DocumentMut =
        super::text("paper-case1-static-sinusoid").parse().unwrap();
    base["simulation"]["duration"] = toml_edit::value(60.0);
    base["simulation"]["dt"] = toml_edit::value(0.05);
    format!("{base}\n{sweep}")
}

const GRID: &str = r#"
[sweep]
[sweep.start]
x = [50.0, 100.0, 3]
y = [-30.0, 30.0, 3]
heading = [0.0, 3.0]
[[sweep.vary]]
key = "obstacles[1].circulation"
values = ["ccw", "auto"]
"#;

fn rows(sweep: &Sweep, threads: usize) -> Vec<Row> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let mut out = Vec::new();
    let complete = pool
        .install(|| sweep.run_range(0..sweep.len(), None, &|| {}, |r| out.extend(r)))
        .unwrap();
    assert!(complete);
    out
}

#[test]
fn grid_is_the_cartesian_product_last_key_fastest() {
    let s = Sweep::from_toml(&case1(GRID)).unwrap();
    assert_eq!(s.len(), 3 * 3 * 2 * 2);
    assert_eq!(
        s.keys(),
        [
            "vehicles[0].position[0]",
            "vehicles[0].position[1]",
            "vehicles[0].heading",
            "obstacles[1].circulation"
        ]
    );
    assert_eq!(
        s.describe(0),
        "vehicles[0].position[0] = 50.0, vehicles[0].position[1] = -30.0, vehicles[0].heading = 0.0, obstacles[1].circulation = \"ccw\""
    );
    assert_eq!(
        s.describe(35),
        "vehicles[0].position[0] = 100.0, vehicles[0].position[1] = 30.0, vehicles[0].heading = 3.0, obstacles[1].circulation = \"auto\""
    );
    assert!(
        s.describe(1)
            .ends_with("heading = 0.0, obstacles[1].circulation = \"auto\"")
    );
}

/// The table does not depend on the thread count, and a sample of rows equals the report of
/// the same scenario written out by hand and run alone.
#[test]
fn rows_do_not_depend_on_threads_and_equal_runs_done_alone() {
    let s = Sweep::from_toml(&case1(GRID)).unwrap();
    let one = rows(&s, 1);
    let two = rows(&s, 2);
    assert_eq!(one.len() as u64, s.len());
    assert_eq!(one, two);
    assert!(one.iter().enumerate().all(|(i, r)| r.index == i as u64));
    for i in [0_usize, 7, 35] {
        let r = &one[i];
        let (x, y, h) = (
            50.0 + 25.0 * (i / 12) as f64,
            -30.0 + 30.0 * (i / 4 % 3) as f64,
            [0.0, 3.0][i / 2 % 2],
        );
        let circ = ["ccw", "auto"][i % 2];
        let text = case1("")
            .replace(
                "position = [95.0, -10.0]",
                &format!("position = [{x:?}, {y:?}]"),
            )
            .replace("heading = 3.14159", &format!("heading = {h:?}"))
            .replace(
                "reactive_radius = 12.0",
                &format!("reactive_radius = 12.0\ncirculation = \"{circ}\""),
            );
        let alone = run(&Scenario::from_toml(&text).unwrap());
        assert_eq!(r.report, alone.report.vehicles[0], "run {i}");
        assert_eq!(r.outcome, Outcome::of(&alone.report.vehicles[0]));
    }
}

/// Random draws: run `i` has the same values however the runs are split, in the box given.
#[test]
fn random_runs_are_reproducible_per_index() {
    let spec = r#"
[sweep]
mode = "random"
samples = 40
seed = 7
[sweep.start]
x = [0.0, 10.0]
y = [-5.0, 5.0]
heading = "uniform"
[[sweep.vary]]
key = "gains.k_o1"
uniform = [0.0005, 0.002]
"#;
    let s = Sweep::from_toml(&case1(spec)).unwrap();
    let t = Sweep::from_toml(&case1(spec)).unwrap();
    for i in 0..40 {
        assert_eq!(s.levels(i), t.levels(i));
        let v: Vec<f64> = s
            .levels(i)
            .iter()
            .map(|l| match l {
                gvf_sim::sweep::Level::Float(x) => *x,
                other => panic!("{other:?}"),
            })
            .collect();
        assert!((0.0..10.0).contains(&v[0]) && (-5.0..5.0).contains(&v[1]));
        assert!((-std::f64::consts::PI..std::f64::consts::PI).contains(&v[2]));
        assert!((0.0005..0.002).contains(&v[3]));
    }
    assert_ne!(s.levels(0), s.levels(1));
    let other = Sweep::from_toml(&case1(&spec.replace("seed = 7", "seed = 8"))).unwrap();
    assert_ne!(s.levels(0), other.levels(0));
    // Split into pieces, the table is the same.
    let mut pieces = Vec::new();
    for r in [0..13, 13..14, 14..40] {
        s.run_range(r, None, &|| {}, |rows| pieces.extend(rows))
            .unwrap();
    }
    assert_eq!(pieces, rows(&s, 2));
    let mut acc = s.summary_acc();
    for r in &pieces {
        acc.add(r).unwrap();
    }
    let sum = s.summary(&acc);
    assert_eq!(sum.completed, 40);
    assert!(sum.complete);
    assert_eq!(sum.outcomes.iter().map(|c| c.rate.count).sum::<u64>(), 40);
}

/// Every bad spec fails with the key it is about.
#[test]
fn bad_specs_name_the_key() {
    let cases: &[(&str, &str)] = &[
        (
            "[sweep]\n[[sweep.vary]]\nkey = \"gains.k_o3\"\nvalues = [0.1]",
            "gains.k_o3",
        ),
        (
            "[sweep]\n[[sweep.vary]]\nkey = \"obstacles[2].reactive_radius\"\nvalues = [5.0]",
            "obstacles[2].reactive_radius",
        ),
        (
            "[sweep]\n[[sweep.vary]]\nkey = \"gains.k_o1\"\nrange = [1.0, 0.5, 3]",
            "sweep.vary[0].range",
        ),
        (
            "[sweep]\n[[sweep.vary]]\nkey = \"gains.k_o1\"\nrange = [0.1, 0.5, 0]",
            "sweep.vary[0].range",
        ),
        (
            "[sweep]\n[[sweep.vary]]\nkey = \"gains.k_o1\"\nvalues = [\"x\"]",
            "gains.k_o1",
        ),
        (
            "[sweep]\n[[sweep.vary]]\nkey = \"gains.k_o1\"\nvalues = []",
            "sweep.vary[0].values",
        ),
        (
            "[sweep]\nmode = \"random\"\nsamples = 0\n[sweep.start]\nx = [0.0, 1.0]",
            "sweep.samples",
        ),
        (
            "[sweep]\nmode = \"random\"\n[sweep.start]\nx = [0.0, 1.0]",
            "sweep.samples",
        ),
        (
            "[sweep]\n[sweep.start]\nheading = \"uniform\"",
            "sweep.start.heading",
        ),
        ("[sweep]\n[sweep.start]\nx = [0.0, 1.0]", "sweep.start.x"),
        (
            "[sweep]\nmode = \"grid\"\nsamples = 3\n[sweep.start]\nx = [0.0, 1.0, 2]",
            "sweep.samples",
        ),
        ("[sweep]\nmood = 1", "sweep.mood"),
        (
            "[sweep]\n[[sweep.vary]]\nkey = \"gains..k\"\nvalues = [1.0]",
            "sweep.vary[0].key",
        ),
        ("[sweep]", "sweep"),
        (
            "[sweep]\n[[sweep.vary]]\nkey = \"wind.velocity[0]\"\nvalues = [0.1]",
            "wind.velocity[0]",
        ),
        // A wind that makes the vehicle slower than the target in some runs.
        (
            "[wind]\nvelocity = [0.0, 0.0]\n[sweep]\n[[sweep.vary]]\nkey = \"wind.velocity[0]\"\nvalues = [0.0, 0.5, 2.0]",
            "vehicles[0].speed",
        ),
    ];
    for (spec, key) in cases {
        let text = case1(spec);
        let e = match Sweep::from_toml(&text) {
            Err(e) => e,
            Ok(s) => s.validate(None).expect_err(spec),
        };
        assert_eq!(e.key, *key, "{spec}: {e}");
        assert!(!e.to_string().contains('\n'), "{e}");
    }
    // The failing run is the first in index order, shown with its values.
    let s = Sweep::from_toml(&case1(cases.last().unwrap().0)).unwrap();
    let e = s.validate(None).unwrap_err().to_string();
    assert!(e.contains("run 2 of 3: wind.velocity[0] = 2.0"), "{e}");
}

/// Accumulators of consecutive pieces, sent as JSON and merged in order, give the summary of
/// the whole; a key with a list of values is broken down value by value.
#[test]
fn merged_pieces_give_the_whole_summary() {
    let s = Sweep::from_toml(&case1(GRID)).unwrap();
    let all = rows(&s, 2);
    let mut whole = s.summary_acc();
    for r in &all {
        whole.add(r).unwrap();
    }
    let mut merged = s.summary_acc();
    for piece in [&all[..5], &all[5..6], &all[6..]] {
        let mut acc = s.summary_acc();
        for r in piece {
            acc.add(r).unwrap();
        }
        let sent = serde_json::to_string(&acc).unwrap();
        merged.merge(&serde_json::from_str(&sent).unwrap()).unwrap();
    }
    let (a, b) = (s.summary(&whole), s.summary(&merged));
    assert_eq!(a, b);
    let circ = a
        .by_key
        .iter()
        .find(|k| k.key == "obstacles[1].circulation")
        .unwrap();
    assert_eq!(circ.values.len(), 2);
    for v in &circ.values {
        assert_eq!(v.tally.runs, 18);
        let o = &v.tally.outcomes;
        assert_eq!(
            o.diverged + o.repulsive + o.circling + o.converged + o.rejoining,
            18
        );
    }
    let converged: u64 = circ.values.iter().map(|v| v.tally.outcomes.converged).sum();
    assert_eq!(
        converged,
        all.iter()
            .filter(|r| r.outcome == Outcome::Converged)
            .count() as u64
    );
}

/// `obstacles[j].avoidable` is `d² ≥ R2² + 2 R2 ρ` with `ρ = (u + ‖w − v_j‖) / r_max` at the
/// run's own start and turn-rate limit; the summary counts the entries from avoidable starts.
#[test]
fn avoidable_column_is_the_head_on_turn_condition() {
    let spec = r#"
[wind]
velocity = [0.3, 0.0]
[sweep]
[sweep.start]
x = [57.0, 73.0, 9]
y = [-26.0, -10.0, 9]
heading = [0.0]
[[sweep.vary]]
key = "vehicles[0].max_turn_rate"
values = [0.5, 2.0]
"#;
    let text = case1(spec).replace("duration = 60.0", "duration = 20.0");
    let s = Sweep::from_toml(&text).unwrap();
    let all = rows(&s, 2);
    let header: Vec<String> = s.columns().into_iter().map(|c| c.name).collect();
    let col = header
        .iter()
        .position(|c| c == "obstacles[1].avoidable")
        .unwrap();
    let mut seen = [false, false];
    for r in &all {
        let num = |k: usize| match r.levels[k] {
            gvf_sim::sweep::Level::Float(x) => x,
            ref other => panic!("{other:?}"),
        };
        let (x, y, r_max) = (num(0), num(1), num(3));
        // O2: centre (65, -18), R2 = 5; u = 1, w = (0.3, 0), static.
        let rho = (1.0 + 0.3) / r_max;
        let d2 = (x - 65.0).powi(2) + (y + 18.0).powi(2);
        let want = d2 >= 25.0 + 10.0 * rho;
        assert_eq!(r.avoidable[1], want, "run {}", r.index);
        assert_eq!(
            r.cells()[col],
            gvf_sim::sweep::Cell::Bool(want),
            "run {}",
            r.index
        );
        seen[usize::from(want)] = true;
        let entry =
            (0..2).any(|j| r.avoidable[j] && r.report.metrics.obstacles[j].repulsive_entries > 0);
        assert_eq!(r.avoidable_entry(), entry);
    }
    assert_eq!(seen, [true, true], "both kinds of start");
    let mut acc = s.summary_acc();
    for r in &all {
        acc.add(r).unwrap();
    }
    let sum = s.summary(&acc);
    let entries: Vec<u64> = all
        .iter()
        .filter(|r| r.avoidable_entry())
        .map(|r| r.index)
        .collect();
    assert_eq!(sum.avoidable_entries.rate.count, entries.len() as u64);
    assert_eq!(
        sum.avoidable_entries.examples,
        entries.iter().copied().take(5).collect::<Vec<_>>()
    );
    assert_eq!(
        sum.avoidable_starts,
        all.iter()
            .filter(|r| r.avoidable.iter().all(|&a| a))
            .count() as u64
    );
}

/// A run whose guidance turns non-finite is `diverged` because the runner stopped it, and the
/// `stopped` column says why; the others are not.
#[test]
fn diverged_is_the_runners_non_finite_stop() {
    // Finite only for |x - 95| <= 60: runs that leave that band (heading -x) are stopped.
    let text = case1("[sweep]\n[sweep.start]\nx = [80.0, 110.0, 4]\ny = [-10.0, 10.0, 2]\n")
        .replace(
            "kind = \"sinusoid\"\namplitude = 20.0\nwavelength = 25.0",
            "kind = \"expr\"\nphi = \"y - 5 + 0*sqrt(1 - ((x - 95)/60)^2)\"",
        );
    let s = Sweep::from_toml(&text).unwrap();
    let all = rows(&s, 1);
    let header: Vec<String> = s.columns().into_iter().map(|c| c.name).collect();
    let col = header.iter().position(|c| c == "stopped").unwrap();
    let mut diverged = 0;
    for r in &all {
        let stopped = r.report.stopped.as_deref().unwrap_or_default();
        assert_eq!(r.outcome == Outcome::Diverged, !stopped.is_empty());
        assert_eq!(
            r.cells()[col],
            gvf_sim::sweep::Cell::Str(stopped.to_string())
        );
        diverged += usize::from(r.outcome == Outcome::Diverged);
    }
    assert!(
        diverged > 0 && diverged < all.len(),
        "{diverged} of {}",
        all.len()
    );
}

#[test]
fn switches_column_counts_the_hybrid_modes_switches() {
    // Starts east of O2 heading west: the hybrid mode circulates round it and leaves again.
    let spec = r#"
[sweep]
[sweep.start]
x = [60.0, 100.0, 3]
y = [-20.0, 0.0, 2]
heading = [3.14159]
[[sweep.vary]]
key = "obstacles[1].circulation"
values = ["ccw", "hybrid"]
"#;
    let s = Sweep::from_toml(&case1(spec)).unwrap();
    let header: Vec<String> = s.columns().into_iter().map(|c| c.name).collect();
    let col = header.iter().position(|c| c == "switches").unwrap();
    let mut switched = 0;
    for r in rows(&s, 2) {
        let gvf_sim::sweep::Cell::Int(n) = r.cells()[col] else {
            panic!("switches is an integer column")
        };
        assert_eq!(n, r.report.metrics.switch_times_s.len() as i64);
        let hybrid = r.levels[3] == gvf_sim::sweep::Level::Str("hybrid".into());
        if !hybrid {
            assert_eq!(n, 0, "run {}: only the hybrid mode switches", r.index);
        }
        switched += usize::from(hybrid && n > 0);
    }
    assert!(switched > 0, "no hybrid run switched");
}

/// Reference values of the Wilson interval (Newcombe 1998, Table I: 81/263 → 0.2553–0.3662;
/// 0/10 → 0–0.2775).
#[test]
fn wilson_matches_published_values() {
    let [lo, hi] = wilson(81, 263, 1.959_963_984_540_054);
    assert!(
        (lo - 0.2553).abs() < 1e-4 && (hi - 0.3662).abs() < 1e-4,
        "{lo} {hi}"
    );
    let [lo, hi] = wilson(0, 10, 1.959_963_984_540_054);
    assert!(lo.abs() < 1e-12 && (hi - 0.2775).abs() < 1e-4, "{hi}");
    let [lo, hi] = wilson(10, 10, 1.959_963_984_540_054);
    assert!(
        (lo - 0.7225).abs() < 1e-4 && (hi - 1.0).abs() < 1e-12,
        "{lo} {hi}"
    );
}

/// The boundary: `R2 = 3`, `ρ = 2` gives `d = √21`; a turn from there just touches the
/// circle, closest approach `√(21 + 4) − 2 = 3`.
#[test]
fn boundary_is_where_the_turning_circle_touches() {
    let d = 21.0_f64.sqrt();
    assert!(((d * d + 4.0).sqrt() - 2.0 - 3.0).abs() < 1e-12);
    assert!(clears_head_on(d + 1e-9, 3.0, 2.0));
    assert!(!clears_head_on(d - 1e-9, 3.0, 2.0));
    assert!(!clears_head_on(2.9, 3.0, 0.0));
    assert!(clears_head_on(3.0, 3.0, 0.0));
}

/// A varied key is set in the document: nested keys, array entries, a table that is missing;
/// an index out of range, a table, or a malformed path is an error that says so.
#[test]
fn keys_are_set_in_the_document() {
    let vary = |keys: &[(&str, f64)]| {
        let vary = keys
            .iter()
            .map(|(k, v)| format!("key = \"{k}\"\nvalues = [{v:?}]"));
        let vary = vary.collect::<Vec<_>>().join("\n[[sweep.vary]]\n");
        case1(&format!(
            "[wind]\nvelocity = [0.1, 0.2]\n[sweep]\n[[sweep.vary]]\n{vary}"
        ))
    };
    let s = Sweep::from_toml(&vary(&[
        ("wind.velocity[1]", 0.5),
        ("obstacles[0].reactive_radius", 9.5),
        ("metrics.convergence_tolerance", 0.2),
    ]))
    .unwrap();
    let t: toml::Table = toml::from_str(&s.scenario_toml(0)).unwrap();
    assert_eq!(t["wind"]["velocity"][1].as_float(), Some(0.5));
    assert_eq!(t["obstacles"][0]["reactive_radius"].as_float(), Some(9.5));
    assert_eq!(t["metrics"]["convergence_tolerance"].as_float(), Some(0.2));
    for (key, says) in [
        (
            "obstacles[2].reactive_radius",
            "out of range: obstacles has 2 entries",
        ),
        ("wind", "wind is a table"),
        ("obstacles[x].center", "an index is a whole number"),
        ("gains..k_o1", "not a key path"),
        ("", "not a key path"),
    ] {
        let e = Sweep::from_toml(&vary(&[(key, 1.0)])).unwrap_err();
        assert!(e.message.contains(says), "{key}: {e}");
    }
}
