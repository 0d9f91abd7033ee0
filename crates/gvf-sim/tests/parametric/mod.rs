//! Parametric paths in scenarios: the keys refused by name, the runner integrating `w`, the log
//! channel, formula curves against built-ins, and Paparazzi's law against the exact one.

use gvf_sim::{RunResult, Scenario, run};

fn base() -> String {
    super::text("parametric-trefoil")
}

/// `text` with `from` replaced by `to` (which must be there), refused: the message.
fn refused_in(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "{from:?} is not in the scenario");
    match Scenario::from_toml(&text.replacen(from, to, 1)) {
        Ok(_) => panic!("{to:?} was accepted"),
        Err(e) => e.to_string(),
    }
}

fn starts(e: &str, key: &str) {
    assert!(e.starts_with(&format!("{key}: ")), "{e}");
    assert!(!e.contains('\n'), "{e}");
}

const CURVE: &str = "curve = \"trefoil\"\nradii = [160.0, 80.0]\nfrequencies = [0.005, 0.0075]";

/// `(from, to, key)`: the trefoil with `from` replaced by `to` is refused naming `key`.
const BAD: &[(&str, &str, &str)] = &[
    (CURVE, "", "path.curve"),
    (
        "radii = [160.0, 80.0]",
        "radii = [80.0, 160.0]",
        "path.radii",
    ),
    (
        "radii = [160.0, 80.0]",
        "radii = [160.0, 80.0, 1.0]",
        "path.radii",
    ),
    (
        "frequencies = [0.005, 0.0075]",
        "frequencies = [0.0, 0.0075]",
        "path.frequencies",
    ),
    (
        "frequencies = [0.005, 0.0075]",
        "frequencies = [0.005, 0.00707106781]",
        "path.w_range",
    ),
    ("k = [0.008, 0.008]", "", "path.k"),
    ("k = [0.008, 0.008]", "k = [0.0, 0.008]", "path.k"),
    ("k = [0.008, 0.008]", "k = [2.0, 2.0]", "path.k"),
    (
        "k = [0.008, 0.008]",
        "k = [0.008, 0.008]\ndelta = 1.5",
        "path.delta",
    ),
    (
        "k = [0.008, 0.008]",
        "k = [0.008, 0.008]\nbeta = -1.0",
        "path.beta",
    ),
    (
        "k = [0.008, 0.008]",
        "k = [0.008, 0.008]\nl = 0.1",
        "path.l",
    ),
    (
        "k = [0.008, 0.008]",
        "k = [0.008, 0.008]\nradius = 3.0",
        "path.radius",
    ),
    (
        "k = [0.008, 0.008]",
        "k = [0.008, 0.008]\nw_range = [1.0, 0.0]",
        "path.w_range",
    ),
    (
        "k = [0.008, 0.008]",
        "k = [0.008, 0.008]\nlaw = \"other\"",
        "path.law",
    ),
    (
        "k = [0.008, 0.008]",
        "k = [0.008, 0.008]\nsemi_axes = [1.0, 2.0]",
        "path.semi_axes",
    ),
    (
        CURVE,
        "curve = \"ellipse\"\nradii = [1.0, 2.0]",
        "path.radii",
    ),
    (
        CURVE,
        "curve = \"spline\"\nwaypoints = [[0.0, 0.0], [1.0, 0.0]]",
        "path.waypoints",
    ),
    (
        CURVE,
        "curve = \"spline\"\nwaypoints = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.0]]",
        "path.waypoints",
    ),
    (
        CURVE,
        "curve = \"lissajous\"\namplitudes = [1.0, 1.0]\nfrequencies = [1.0, 1.0]\nphases = [0.0, 0.0]",
        "path.phases",
    ),
    (CURVE, "x = \"cos(w)\"", "path.y"),
    (
        CURVE,
        "x = \"cos(w\"\ny = \"sin(w)\"\nw_range = [0.0, 6.0]",
        "path.x",
    ),
    (CURVE, "x = \"cos(w)\"\ny = \"sin(w)\"", "path.w_range"),
    (
        CURVE,
        "x = \"1/w\"\ny = \"w\"\nw_range = [-1.0, 1.0]",
        "path.x",
    ),
    (
        CURVE,
        "x = \"w\"\ny = \"sqrt(w)\"\nw_range = [-1.0, 1.0]",
        "path.y",
    ),
    (
        CURVE,
        "x = \"a*w\"\ny = \"w\"\nparams = { w = 1.0 }\nw_range = [0.0, 1.0]",
        "path.params.w",
    ),
    (
        "speed = 12.0\n",
        "speed = 12.0\nmodel = \"fixed-wing\"\n",
        "vehicles[0].model",
    ),
    (
        "speed = 12.0\n",
        "speed = 12.0\nlaw = \"l1\"\n",
        "vehicles[0].law",
    ),
    (
        "speed = 12.0\n",
        "speed = 12.0\nguidance_rate = 10.0\n",
        "vehicles[0].guidance_rate",
    ),
    (
        "speed = 12.0\n",
        "speed = 12.0\nw0 = inf\n",
        "vehicles[0].w0",
    ),
    (
        "[gains]",
        "[[obstacles]]\ncenter = [0.0, 0.0]\nreactive_radius = 8.0\nrepulsive_radius = 3.0\n\n[gains]",
        "obstacles",
    ),
];

#[test]
fn every_bad_key_is_named() {
    let b = base();
    for &(from, to, key) in BAD {
        starts(&refused_in(&b, from, to), key);
    }
    // A level-set path has no virtual coordinate.
    let circle = super::text("paper-case2-moving-circle");
    starts(
        &refused_in(&circle, "speed = 1.0\n", "speed = 1.0\nw0 = 3.0\n"),
        "vehicles[0].w0",
    );
}

fn distances(r: &RunResult, i: usize) -> Vec<f64> {
    r.vehicles[i]
        .parametric
        .iter()
        .map(|p| p.distance)
        .collect()
}

/// The shipped trefoil: both vehicles converge to within 5 cm of `f(w)`, none of their steps
/// is singular, and `w` has one row per logged sample, with `f(w)` where the report says.
#[test]
fn trefoil_converges_with_w_in_every_sample() {
    let s = super::load("parametric-trefoil");
    let r = run(&s);
    for (i, v) in r.report.vehicles.iter().enumerate() {
        let p = v.parametric.as_ref().expect("a parametric part");
        assert!(v.objectives.o1, "{}", v.name);
        assert!(
            p.final_distance_m < 0.05,
            "{}: {}",
            v.name,
            p.final_distance_m
        );
        assert_eq!((p.singular_steps, v.metrics.singular_steps), (0, 0));
        let run = &r.vehicles[i];
        assert_eq!(run.parametric.len(), run.samples.len());
        for (row, sample) in run.parametric.iter().zip(&run.samples) {
            assert_eq!(row.t, sample.t);
            let d = ((row.point.x - sample.x).powi(2) + (row.point.y - sample.y).powi(2)).sqrt();
            assert!((d - row.distance).abs() < 1e-9 * (1.0 + d));
            assert!(row.chi_w > 0.0, "w runs forward: {row:?}");
        }
        assert_eq!(run.parametric.last().unwrap().w, p.final_w);
    }
    // The far vehicle starts ~450 m out and converges.
    assert!(distances(&r, 0)[0] > 100.0);
}

/// The log carries the `w` channel of every vehicle (a level-set log has none: the golden
/// logs).
#[test]
fn the_log_has_a_parametric_channel() {
    let s = super::load("parametric-trefoil");
    let r = run(&s);
    let bytes = gvf_sim::log::mcap_bytes(&s, &r).unwrap();
    for v in s.vehicles() {
        let topic = format!("/vehicle/{}/parametric", v.name);
        assert!(
            bytes.windows(topic.len()).any(|w| w == topic.as_bytes()),
            "{topic}"
        );
    }
}

/// A formula curve flies as the built-in curve it writes out (exact derivatives in `w`).
#[test]
fn formula_ellipse_flies_as_the_builtin() {
    let builtin = base().replacen(
        CURVE,
        "curve = \"ellipse\"\nsemi_axes = [120.0, 60.0]\nbeta = 0.01",
        1,
    );
    let formula = base().replacen(
        CURVE,
        "x = \"a*cos(w)\"\ny = \"b*sin(w)\"\nparams = { a = 120.0, b = 60.0 }\nbeta = 0.01\nw_range = [0.0, 628.3185307179586]",
        1,
    );
    let go = |t: &str| {
        let t = t.replace("speed = 12.0\n", "speed = 12.0\nw0 = 100.0\n");
        run(&Scenario::from_toml(&t).unwrap())
    };
    let (a, b) = (go(&builtin), go(&formula));
    for (x, y) in a.vehicles.iter().zip(&b.vehicles) {
        let (p, q) = (x.samples.last().unwrap(), y.samples.last().unwrap());
        assert!(
            (p.x - q.x).abs() < 1e-6 && (p.y - q.y).abs() < 1e-6,
            "{p:?} {q:?}"
        );
        let (u, v) = (x.parametric.last().unwrap(), y.parametric.last().unwrap());
        assert!((u.w - v.w).abs() < 1e-6, "{u:?} {v:?}");
    }
    for v in &a.report.vehicles {
        assert!(v.parametric.as_ref().unwrap().final_distance_m < 0.05);
    }
}

/// Paparazzi's default trefoil at 12 m/s: its law settles metres off the path, the exact law
/// on the same curve (`f(β w)`) millimetres (docs/parametric.md, "What differs").
#[test]
fn paparazzi_law_settles_off_the_path_and_the_exact_law_on_it() {
    let text = |law: &str| {
        format!(
            r#"name = "paparazzi-trefoil"
[simulation]
duration = 340.0
dt = 0.02
log_rate = 10.0
[path]
kind = "parametric"
curve = "trefoil"
radii = [160.0, 80.0]
frequencies = [0.02, 0.03]
k = [0.001, 0.001]
beta = 0.01
law = "{law}"
[gains]
k_p2 = 1.0
[[vehicles]]
name = "v"
position = [240.0, 0.0]
heading = 1.5707963267948966
speed = 12.0
w0 = 0.0
"#
        )
    };
    let offset = |law: &str| {
        let r = run(&Scenario::from_toml(&text(law)).unwrap());
        let d = distances(&r, 0);
        let tail = &d[2 * d.len() / 3..];
        (
            tail.iter().copied().fold(0.0, f64::max),
            r.report.vehicles[0].parametric.clone().unwrap(),
        )
    };
    let (paparazzi, pp) = offset("paparazzi");
    let (exact, ex) = offset("exact");
    assert!(paparazzi > 2.0 && paparazzi < 4.5, "{paparazzi}");
    assert!(exact < 0.01, "{exact}");
    assert_eq!((pp.law.as_str(), ex.law.as_str()), ("paparazzi", "exact"));
    assert_eq!((pp.singular_steps, ex.singular_steps), (0, 0));
}

/// A moving, turning target frame: the vehicle converges onto the figure-eight that moves
/// with it.
#[test]
fn figure_eight_of_a_moving_turning_target_converges() {
    let s = super::load("parametric-figure-eight-moving-target");
    let r = run(&s);
    for v in &r.report.vehicles {
        let p = v.parametric.as_ref().unwrap();
        assert!(v.objectives.o1, "{}", v.name);
        assert!(
            p.final_distance_m < 0.05,
            "{}: {}",
            v.name,
            p.final_distance_m
        );
        assert_eq!(p.singular_steps, 0);
    }
}

/// A sweep of a parametric path has the `w` columns, filled from each run's report; a level
/// set's has none.
#[test]
fn a_parametric_sweep_has_w_columns() {
    use gvf_sim::Sweep;
    use gvf_sim::sweep::Cell;
    let text = base()
        .replace("duration = 600.0", "duration = 60.0")
        .replacen(
            "[[vehicles]]\nname = \"on-path\"",
            "[[not_vehicles]]\nname = \"on-path\"",
            1,
        );
    let text = text[..text.find("[[not_vehicles]]").unwrap()].to_string()
        + "[sweep]\nmode = \"grid\"\n[sweep.start]\nheading = [0.0, 2.0]\n";
    let sweep = Sweep::from_toml(&text).unwrap();
    let names: Vec<String> = sweep.columns().into_iter().map(|c| c.name).collect();
    let at = |k: &str| {
        names
            .iter()
            .position(|n| n == k)
            .unwrap_or_else(|| panic!("{k}"))
    };
    let mut rows = Vec::new();
    assert!(
        sweep
            .run_range(0..sweep.len(), None, &|| {}, |r| rows.extend(r))
            .unwrap()
    );
    assert_eq!(rows.len(), 2);
    for row in &rows {
        let cells = row.cells();
        assert_eq!(cells.len(), names.len());
        let p = row.report.parametric.as_ref().unwrap();
        assert_eq!(cells[at("final_w")], Cell::Float(Some(p.final_w)));
        assert_eq!(cells[at("w0")], Cell::Float(Some(p.w0)));
    }
    let level_set = Sweep::from_toml(&super::text("paper-case2-moving-circle").replacen(
        "[[obstacles]]",
        "[sweep]\nmode = \"grid\"\n[sweep.start]\nheading = [0.0, 2.0]\n\n[[obstacles]]",
        1,
    ));
    let level_set = level_set.unwrap();
    assert!(level_set.columns().iter().all(|c| c.name != "final_w"));
}
