//! The commands as a user runs them (the built `gvf-cli`): `run`, `check`, `sweep` and their
//! plots write what they say and exit 0; bad input exits 2 with one line naming the key, writes
//! nothing and leaves an existing output as it was; `--help` lists the commands. The inputs are
//! the shipped paper scenarios, parsed and edited.

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use assert_cmd::cargo::cargo_bin_cmd;
use predicates::prelude::*;
use tempfile::TempDir;
use toml_edit::{DocumentMut, value};

const CASE1: &str = "paper-case1-static-sinusoid";
const CASE2: &str = "paper-case2-moving-circle";

fn scenario_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios")
        .join(format!("{name}.toml"))
}

/// A shipped scenario, parsed.
fn scenario(name: &str) -> DocumentMut {
    let path = scenario_path(name);
    std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .parse()
        .unwrap()
}

fn gvf() -> Command {
    cargo_bin_cmd!("gvf-cli")
}

/// The names in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// `doc` written to `dir/name`.
fn write(dir: &Path, name: &str, doc: &DocumentMut) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, doc.to_string()).unwrap();
    path
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap()
}

#[test]
fn help_lists_the_commands() {
    let out = gvf().arg("--help").assert().success();
    let text = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    for command in ["run", "check", "sweep"] {
        assert!(text.contains(command), "{command} missing from:\n{text}");
    }
}

#[test]
fn bad_usage_exits_2() {
    gvf().arg("run").assert().code(2);
    gvf().arg("frobnicate").assert().code(2);
}

#[test]
fn the_paper_cases_run_and_meet_their_objectives() {
    for name in [CASE1, CASE2] {
        let dir = TempDir::new().unwrap();
        let (log, report) = (dir.path().join("log.mcap"), dir.path().join("r.json"));
        gvf()
            .arg("run")
            .arg(scenario_path(name))
            .arg("--output")
            .arg(&log)
            .arg("--report")
            .arg(&report)
            .arg("--strict")
            .assert()
            .success()
            .stdout(predicate::str::contains("O1").and(predicate::str::contains("PASS")));
        let r = json(&report);
        let v = &r["vehicles"].as_array().unwrap()[..];
        assert_eq!(v.len(), 1, "{name}");
        assert_eq!(
            v[0]["objectives"],
            serde_json::json!({"O1": true, "O2": true})
        );
        let m = &v[0]["metrics"];
        assert_eq!(m["repulsive_entries"], 0, "{name}");
        let clearance = m["min_clearance_m"].as_array().unwrap();
        assert!(
            clearance.iter().all(|c| c.as_f64().unwrap() > 0.5),
            "{name}: {m}"
        );
        assert!(m["final_abs_phi"].as_f64().unwrap() < 1e-6, "{name}: {m}");
        assert_eq!(m["reactive_entries"], m["reactive_exits"], "{name}");
        // An MCAP file opens and closes with its magic.
        let bytes = std::fs::read(&log).unwrap();
        assert!(bytes.starts_with(b"\x89MCAP0\r\n") && bytes.ends_with(b"\x89MCAP0\r\n"));
    }
}

#[test]
fn the_same_scenario_gives_the_same_log_and_the_default_is_the_stem_here() {
    let dir = TempDir::new().unwrap();
    let a = dir.path().join("a.mcap");
    gvf()
        .args(["run", "-q", "--output"])
        .arg(&a)
        .arg(scenario_path(CASE2))
        .assert()
        .success()
        .stdout("");
    gvf()
        .args(["run", "-q"])
        .arg(scenario_path(CASE2))
        .current_dir(dir.path())
        .assert()
        .success();
    let b = dir.path().join(format!("{CASE2}.mcap"));
    assert_eq!(std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
}

#[test]
fn check_validates_without_running_or_writing() {
    let dir = TempDir::new().unwrap();
    gvf()
        .arg("check")
        .arg(scenario_path(CASE2))
        .current_dir(dir.path())
        .assert()
        .success()
        .stdout(predicate::str::contains("22500 steps"));
    assert!(names(dir.path()).is_empty());
}

#[test]
fn strict_exits_3_when_an_objective_fails() {
    let dir = TempDir::new().unwrap();
    let mut doc = scenario(CASE2);
    doc["simulation"]["duration"] = value(5.0);
    let file = write(dir.path(), "short.toml", &doc);
    gvf()
        .arg("run")
        .arg(file)
        .arg("--output")
        .arg(dir.path().join("s.mcap"))
        .arg("--strict")
        .assert()
        .code(3)
        .stdout(predicate::str::contains("FAIL"));
}

#[test]
fn overlapping_reactive_areas_warn_then_run() {
    let dir = TempDir::new().unwrap();
    let mut doc = scenario(CASE2);
    doc["obstacles"][1]["center"] = value(toml_edit::Array::from_iter([33.0, 27.0]));
    let file = write(dir.path(), "overlap.toml", &doc);
    let log = dir.path().join("o.mcap");
    gvf()
        .arg("run")
        .arg(file)
        .arg("--output")
        .arg(&log)
        .assert()
        .success()
        .stderr(
            predicate::str::contains("warning")
                .and(predicate::str::contains("overlapping reactive areas")),
        );
    assert!(log.exists());
}

#[test]
fn plots_are_svg_or_png_by_their_extension() {
    let dir = TempDir::new().unwrap();
    for ext in ["svg", "png"] {
        let fig = dir.path().join(format!("case1.{ext}"));
        gvf()
            .arg("run")
            .arg(scenario_path(CASE1))
            .arg("--output")
            .arg(dir.path().join("c1.mcap"))
            .arg("--plot")
            .arg(&fig)
            .assert()
            .success();
        let data = std::fs::read(&fig).unwrap();
        if ext == "png" {
            assert!(data.starts_with(b"\x89PNG\r\n\x1a\n"));
        } else {
            let text = String::from_utf8(data).unwrap();
            assert!(text.starts_with("<svg") && text.contains(CASE1));
        }
    }
    assert_eq!(names(dir.path()), ["c1.mcap", "case1.png", "case1.svg"]);
}

#[test]
fn a_plot_of_unknown_extension_is_a_usage_error_before_any_work() {
    let dir = TempDir::new().unwrap();
    gvf()
        .arg("run")
        .arg(scenario_path(CASE1))
        .arg("--output")
        .arg(dir.path().join("c1.mcap"))
        .arg("--plot")
        .arg(dir.path().join("fig.gif"))
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--plot"));
    assert!(names(dir.path()).is_empty());
}

/// Case 2 with one edit, and the key its error must name.
type Edit = (&'static str, fn(&mut DocumentMut), &'static str);

const BAD_SCENARIOS: [Edit; 11] = [
    (
        "unknown key",
        |d| d["path"]["radious"] = value(2.0),
        "path.radious",
    ),
    (
        "wrong type",
        |d| d["simulation"]["duration"] = value("long"),
        "simulation.duration",
    ),
    (
        "missing value",
        |d| drop(d["path"].as_table_mut().unwrap().remove("radius")),
        "path.radius",
    ),
    (
        "radii in the wrong order",
        |d| d["obstacles"][1]["repulsive_radius"] = value(6.0),
        "obstacles[1].repulsive_radius",
    ),
    (
        "slower than the target",
        |d| d["target"]["velocity"] = value(toml_edit::Array::from_iter([1.0, 0.0])),
        "vehicles[0].speed",
    ),
    (
        "dt zero",
        |d| d["simulation"]["dt"] = value(0.0),
        "simulation.dt",
    ),
    (
        "dt negative",
        |d| d["simulation"]["dt"] = value(-0.02),
        "simulation.dt",
    ),
    (
        "dt above the duration",
        |d| d["simulation"]["dt"] = value(500.0),
        "simulation.dt",
    ),
    (
        "nan",
        |d| d["vehicles"][0]["heading"] = value(f64::NAN),
        "vehicles[0].heading",
    ),
    (
        "inf",
        |d| d["obstacles"][0]["reactive_radius"] = value(f64::INFINITY),
        "obstacles[0].reactive_radius",
    ),
    (
        "negative gain",
        |d| d["gains"]["k_o1"] = value(-0.1),
        "gains.k_o1",
    ),
];

/// `gvf-cli ARGS FILE` on the scenario `text` exits 2 with one line naming `key`, and `dir`
/// holds nothing but the scenario afterwards.
fn refused(args: &[&str], text: &str, key: &str, what: &str) {
    let dir = TempDir::new().unwrap();
    let file = dir.path().join("bad.toml");
    std::fs::write(&file, text).unwrap();
    let out = gvf()
        .args(args)
        .arg(&file)
        .current_dir(dir.path())
        .assert()
        .code(2)
        .get_output()
        .clone();
    let stderr = String::from_utf8(out.stderr).unwrap();
    let lines: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(lines.len(), 1, "{what}: {stderr}");
    assert!(lines[0].contains(key), "{what}: {key} not in {}", lines[0]);
    assert_eq!(names(dir.path()), ["bad.toml"], "{what}");
}

#[test]
fn bad_scenarios_exit_2_naming_the_key_and_write_nothing() {
    for (what, edit, key) in BAD_SCENARIOS {
        let mut doc = scenario(CASE2);
        edit(&mut doc);
        let text = doc.to_string();
        refused(
            &["run", "--output", "bad.mcap", "--report", "r.json"],
            &text,
            key,
            what,
        );
        refused(&["check"], &text, key, what);
    }
    refused(&["run"], "[simulation\nduration = 1.0\n", "", "bad TOML");
}

/// A parametric path's bad keys: each `(what, edit of the trefoil, key)` is refused as a level
/// set's are.
const BAD_PARAMETRIC: [Edit; 4] = [
    (
        "a formula not finite on its range",
        |d| {
            let p = d["path"].as_table_mut().unwrap();
            for k in ["curve", "radii", "frequencies"] {
                p.remove(k);
            }
            p.insert("x", value("1/w"));
            p.insert("y", value("w"));
            p.insert("w_range", value(toml_edit::Array::from_iter([-1.0, 1.0])));
        },
        "path.x",
    ),
    (
        "a stiff w for the step",
        |d| d["path"]["k"] = value(toml_edit::Array::from_iter([2.0, 2.0])),
        "path.k",
    ),
    (
        "delta out of range",
        |d| d["path"]["delta"] = value(1.0),
        "path.delta",
    ),
    (
        "an obstacle",
        |d| {
            let case2 = scenario(CASE2);
            d["obstacles"] = case2["obstacles"].clone();
        },
        "obstacles",
    ),
];

#[test]
fn bad_parametric_scenarios_exit_2_naming_the_key_and_write_nothing() {
    for (what, edit, key) in BAD_PARAMETRIC {
        let mut doc = scenario("parametric-trefoil");
        edit(&mut doc);
        let text = doc.to_string();
        refused(
            &["run", "--output", "bad.mcap", "--report", "r.json"],
            &text,
            key,
            what,
        );
        refused(&["check"], &text, key, what);
    }
}

#[test]
fn bad_input_leaves_an_existing_output_as_it_was() {
    let dir = TempDir::new().unwrap();
    let mut doc = scenario(CASE2);
    doc["obstacles"][1]["repulsive_radius"] = value(6.0);
    let file = write(dir.path(), "bad.toml", &doc);
    let log = dir.path().join("keep.mcap");
    std::fs::write(&log, b"previous").unwrap();
    gvf()
        .arg("run")
        .arg(file)
        .arg("--output")
        .arg(&log)
        .assert()
        .code(2);
    assert_eq!(std::fs::read(&log).unwrap(), b"previous");
}

#[test]
fn an_unreadable_scenario_exits_2_and_an_unwritable_output_1() {
    let dir = TempDir::new().unwrap();
    gvf()
        .arg("run")
        .arg(dir.path().join("missing.toml"))
        .arg("--output")
        .arg(dir.path().join("x.mcap"))
        .assert()
        .code(2)
        .stderr(
            predicate::str::contains("missing.toml").and(predicate::str::contains("cannot read")),
        );
    gvf()
        .arg("run")
        .arg(scenario_path(CASE2))
        .arg("--output")
        .arg(dir.path().join("no/such/dir/x.mcap"))
        .assert()
        .code(1)
        .stderr(predicate::str::contains("cannot write"));
    assert!(names(dir.path()).is_empty());
}

/// Case 1 cut to 60 s with the `[sweep]` table of `sweep` (TOML).
fn case1_sweep(sweep: &str) -> DocumentMut {
    let mut doc = scenario(CASE1);
    doc["simulation"]["duration"] = value(60.0);
    let sweep: DocumentMut = sweep.parse().unwrap();
    for (k, v) in sweep.iter() {
        doc[k] = v.clone();
    }
    doc
}

/// 30 starts of case 1 from both sides of O2, each with O2 circulating `ccw` and `auto`.
const SMALL: &str = r#"
[sweep.start]
x = [55.0, 95.0, 5]
y = [-30.0, 10.0, 3]
heading = [0.0, 3.14159]
[[sweep.vary]]
key = "obstacles[1].circulation"
values = ["ccw", "auto"]
"#;

#[test]
fn a_sweep_writes_its_table_summary_and_plot() {
    let dir = TempDir::new().unwrap();
    let file = write(dir.path(), "s.toml", &case1_sweep(SMALL));
    gvf()
        .arg("check")
        .arg(&file)
        .assert()
        .success()
        .stdout(predicate::str::starts_with("ok: sweep of 60 runs"));
    let (table, summary, plot) = (
        dir.path().join("t.csv"),
        dir.path().join("s.json"),
        dir.path().join("m.png"),
    );
    gvf()
        .arg("sweep")
        .arg(&file)
        .arg("--out")
        .arg(&table)
        .arg("--summary")
        .arg(&summary)
        .arg("--plot")
        .arg(&plot)
        .assert()
        .success()
        .stdout(predicate::str::contains("60 runs"));
    let text = std::fs::read_to_string(&table).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "index");
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 60);
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), header.len());
        assert_eq!(row[0], i.to_string());
    }
    let s = json(&summary);
    assert_eq!(s["complete"], true);
    assert_eq!(s["completed"], 60);
    let counted: u64 = (s["outcomes"].as_array().unwrap().iter())
        .map(|c| c["count"].as_u64().unwrap())
        .sum();
    assert_eq!(counted, 60);
    assert!(
        std::fs::read(&plot)
            .unwrap()
            .starts_with(b"\x89PNG\r\n\x1a\n")
    );
}

/// Sweep tables that cannot run, and the key each error names.
const BAD_SWEEPS: [(&str, &str); 6] = [
    (
        "[[sweep.vary]]\nkey = \"gains.k_o3\"\nvalues = [0.1]",
        "gains.k_o3",
    ),
    (
        "[[sweep.vary]]\nkey = \"obstacles[5].reactive_radius\"\nvalues = [1.0]",
        "obstacles[5].reactive_radius",
    ),
    (
        "[[sweep.vary]]\nkey = \"gains.k_o1\"\nrange = [0.5, 0.1, 4]",
        "sweep.vary[0].range",
    ),
    (
        "[[sweep.vary]]\nkey = \"gains.k_o1\"\nrange = [0.1, 0.5, 0]",
        "sweep.vary[0].range",
    ),
    (
        "[[sweep.vary]]\nkey = \"gains.k_o1\"\nvalues = [\"high\"]",
        "gains.k_o1",
    ),
    (
        "[sweep]\nmode = \"random\"\nsamples = 0\n[sweep.start]\nx = [0.0, 1.0]",
        "sweep.samples",
    ),
];

#[test]
fn bad_sweeps_exit_2_naming_the_key_and_write_nothing() {
    for (spec, key) in BAD_SWEEPS {
        let text = case1_sweep(spec).to_string();
        let key = format!("{key}:");
        refused(
            &[
                "sweep",
                "--out",
                "t.csv",
                "--summary",
                "s.json",
                "--plot",
                "m.svg",
            ],
            &text,
            &key,
            spec,
        );
        refused(&["check"], &text, &key, spec);
    }
    // Some runs make the vehicle (1 m/s) slower than the target.
    let mut doc =
        case1_sweep("[[sweep.vary]]\nkey = \"target.velocity[0]\"\nvalues = [0.0, 0.5, 1.5]");
    doc["target"]["velocity"] = value(toml_edit::Array::from_iter([0.0, 0.0]));
    let text = doc.to_string();
    refused(
        &["sweep", "--out", "t.csv"],
        &text,
        "vehicles[0].speed:",
        "slow",
    );
}

#[test]
fn sweep_options_are_checked_before_any_work() {
    let text = case1_sweep(SMALL).to_string();
    for plot in ["map.gif", "map"] {
        refused(
            &["sweep", "--out", "t.csv", "--plot", plot],
            &text,
            "--plot",
            plot,
        );
    }
    // A usage error (clap's own message, then its pointer to --help).
    for threads in ["0", "1025", "70000", "-1", "x"] {
        let dir = TempDir::new().unwrap();
        let file = write(dir.path(), "s.toml", &case1_sweep(SMALL));
        gvf()
            .args(["sweep", "--out", "t.csv"])
            .arg(format!("--threads={threads}"))
            .arg(file)
            .current_dir(dir.path())
            .assert()
            .code(2)
            .stderr(predicate::str::contains("--threads"));
        assert_eq!(names(dir.path()), ["s.toml"], "{threads}");
    }
}

/// The thread count is the command line's (or the cores'), never an environment variable's:
/// a sweep under `RAYON_NUM_THREADS` of 0, 100,000 or text writes the table it writes without.
#[test]
fn a_thread_count_in_the_environment_changes_nothing() {
    let dir = TempDir::new().unwrap();
    let file = write(dir.path(), "s.toml", &case1_sweep(SMALL));
    gvf()
        .args(["sweep", "--out", "plain.csv"])
        .arg(&file)
        .current_dir(dir.path())
        .assert()
        .success();
    let plain = std::fs::read(dir.path().join("plain.csv")).unwrap();
    for value in ["0", "100000", "x"] {
        gvf()
            .args(["sweep", "--out", "env.csv", "--threads=2"])
            .arg(&file)
            .env("RAYON_NUM_THREADS", value)
            .current_dir(dir.path())
            .assert()
            .success();
        let with_env = std::fs::read(dir.path().join("env.csv")).unwrap();
        assert_eq!(with_env, plain, "RAYON_NUM_THREADS={value}");
        gvf()
            .args(["sweep", "--out", "env.csv"])
            .arg(&file)
            .env("RAYON_NUM_THREADS", value)
            .current_dir(dir.path())
            .assert()
            .success();
        let with_env = std::fs::read(dir.path().join("env.csv")).unwrap();
        assert_eq!(with_env, plain, "RAYON_NUM_THREADS={value}, no --threads");
    }
}
