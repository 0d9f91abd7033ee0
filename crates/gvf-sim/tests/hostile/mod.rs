//! Hostile scenarios, one line each: every one is refused with a one-line error
//! naming its key, or (for the warnings) bounded.

use std::fmt::Write as _;

use gvf_sim::Scenario;

fn base() -> String {
    super::text("paper-case2-moving-circle")
}

/// `base` with `from` replaced by `to` (which must be there), refused: the message.
fn refused(from: &str, to: &str) -> String {
    let b = base();
    assert!(b.contains(from), "{from}");
    let e = Scenario::from_toml(&b.replacen(from, to, 1))
        .map(|_| ())
        .expect_err(to)
        .to_string();
    assert!(!e.contains('\n'), "one line: {e:?}");
    assert!(e.len() < 400, "short: {e}");
    e
}

fn starts(e: &str, key: &str) {
    assert!(e.starts_with(key), "expected key {key}: {e}");
}

#[test]
fn vehicle_names_colliding_with_frames() {
    for name in ["target", "world", "obstacle/O1"] {
        let e = refused("name = \"uav1\"", &format!("name = \"{name}\""));
        starts(&e, "vehicles[0].name");
        assert!(e.contains("frame"), "{e}");
    }
}

#[test]
fn obstacle_names_colliding_or_blank() {
    let e = refused("name = \"O2\"", "name = \"O1\"");
    starts(&e, "obstacles[1].name");
    assert!(e.contains("also the name of obstacles[0]"), "{e}");
    // An explicit name equal to another's automatic name (the second is O2 by position).
    let b = base()
        .replacen("name = \"O1\"", "name = \"O2\"", 1)
        .replacen("name = \"O2\"\n", "", 2)
        .replacen("[[obstacles]]\n", "[[obstacles]]\nname = \"O2\"\n", 1);
    let e = Scenario::from_toml(&b).map(|_| ()).unwrap_err().to_string();
    starts(&e, "obstacles[1].name");
    for blank in ["\"\"", "\"   \""] {
        let e = refused("name = \"O2\"", &format!("name = {blank}"));
        starts(&e, "obstacles[1].name");
    }
}

#[test]
fn control_characters_and_long_names() {
    for (from, to, key) in [
        (
            "name = \"uav1\"",
            "name = \"uav1\\nO1 PASS\"",
            "vehicles[0].name",
        ),
        (
            "name = \"uav1\"",
            "name = \"\\u001b[31muav\"",
            "vehicles[0].name",
        ),
        ("name = \"O2\"", "name = \"O\\t2\"", "obstacles[1].name"),
        (
            "name = \"paper-case2-moving-circle\"",
            "name = \"a\\rb\"",
            "name",
        ),
    ] {
        let e = refused(from, to);
        starts(&e, key);
        assert!(
            !e.contains('\u{1b}') && !e.contains('\r') && !e.contains('\t'),
            "{e:?}"
        );
    }
    let long = "v".repeat(20_000);
    let e = refused("name = \"uav1\"", &format!("name = \"{long}\""));
    starts(&e, "vehicles[0].name");
}

#[test]
fn vectors_of_the_wrong_length() {
    for (from, to, key) in [
        (
            "position = [45.0, 65.0]",
            "position = [45.0, 65.0, 7.0]",
            "vehicles[0].position",
        ),
        (
            "position = [45.0, 65.0]",
            "position = [45.0]",
            "vehicles[0].position",
        ),
        (
            "velocity = [0.3, 0.0]",
            "velocity = [0.3, 0.0, \"junk\"]",
            "target.velocity",
        ),
        (
            "center = [30.0, 20.0]",
            "center = [30.0, 20.0, 1.0]",
            "obstacles[0].center",
        ),
        (
            "radius = 6.0",
            "radius = 6.0\noffset = [1.0, 2.0, 3.0]",
            "path.offset",
        ),
    ] {
        let e = refused(from, to);
        starts(&e, key);
    }
    let ellipse = base().replace(
        "kind = \"circle\"\nradius = 6.0",
        "kind = \"ellipse\"\nsemi_axes = [6.0, 4.0, 1.0]",
    );
    let e = Scenario::from_toml(&ellipse).unwrap_err().to_string();
    starts(&e, "path.semi_axes");
    let bounds = format!("{}\n[view]\nbounds = [0.0, 1.0, 0.0, 1.0, 9.0]\n", base());
    let e = Scenario::from_toml(&bounds).unwrap_err().to_string();
    starts(&e, "view.bounds");
}

#[test]
fn values_whose_squares_overflow() {
    for (from, to, key) in [
        ("radius = 6.0", "radius = 1e308", "path.radius"),
        ("speed = 1.0", "speed = 1e300", "vehicles[0].speed"),
        (
            "reactive_radius = 8.0",
            "reactive_radius = 1e300",
            "obstacles[0].reactive_radius",
        ),
        ("k_o1 = 0.1", "k_o1 = 1e308", "gains.k_o1"),
        (
            "position = [45.0, 65.0]",
            "position = [1e200, 65.0]",
            "vehicles[0].position",
        ),
    ] {
        let e = refused(from, to);
        starts(&e, key);
        assert!(!e.contains("0000000000"), "numbers shortened: {e}");
    }
}

#[test]
fn whole_run_work_and_memory_are_bounded() {
    let b = base();
    let vehicle = &b[b.find("[[vehicles]]").unwrap()..b.find("[[obstacles]]").unwrap()];
    // 1,000 vehicles × 10⁶ steps: each alone is allowed, all together are not.
    let mut many = b.replace("duration = 450.0", "duration = 20000.0\nlog_rate = 0.001");
    for i in 0..1000 {
        many.push_str(&vehicle.replace("name = \"uav1\"", &format!("name = \"v{i}\"")));
    }
    let e = Scenario::from_toml(&many).unwrap_err().to_string();
    starts(&e, "simulation.duration");
    // 8 vehicles × 10⁶ samples: about 4 GB of signals and log.
    let mut samples = b.replace("duration = 450.0", "duration = 20000.0\nlog_rate = 50.0");
    for i in 0..7 {
        samples.push_str(&vehicle.replace("name = \"uav1\"", &format!("name = \"v{i}\"")));
    }
    let e = Scenario::from_toml(&samples).unwrap_err().to_string();
    starts(&e, "simulation.log_rate");
    assert!(e.contains("GB"), "{e}");
    // Log times are u64 nanoseconds: a duration past their range is refused.
    let long = b
        .replace("duration = 450.0", "duration = 1e12")
        .replace("dt = 0.02", "dt = 1e5");
    let e = Scenario::from_toml(&long)
        .map(|_| ())
        .unwrap_err()
        .to_string();
    starts(&e, "simulation.duration");
}

#[test]
fn overlap_warnings_are_bounded() {
    let mut b = base();
    for i in 0..300 {
        write!(
            b,
            "\n[[obstacles]]\nname = \"X{i}\"\ncenter = [{}.0, -80.0]\nreactive_radius = 3.0\nrepulsive_radius = 1.0\n",
            i % 10
        )
        .unwrap();
    }
    let s = Scenario::from_toml(&b).unwrap();
    assert!(s.warnings().len() <= 30, "{} warnings", s.warnings().len());
    assert!(s.warnings().iter().any(|w| w.contains("more pairs")));
    let mut too_many = base();
    for i in 0..1001 {
        write!(
            too_many,
            "\n[[obstacles]]\nname = \"X{i}\"\ncenter = [{i}.0, -80.0]\nreactive_radius = 0.3\nrepulsive_radius = 0.1\n"
        )
        .unwrap();
    }
    let e = Scenario::from_toml(&too_many).unwrap_err().to_string();
    starts(&e, "obstacles");
}

/// A formula that turns NaN mid-run (`0*sqrt(...)` of a negative number) exited 0 with `null` in the
/// log and `singular_steps 0`, `min_clearance_m -1` in the report. The vehicle is stopped at
/// the first non-finite quantity, the report says why, O1 fails, and every logged number is
/// finite (the log stays valid).
#[test]
fn non_finite_state_stops_the_vehicle() {
    let text = super::text("paper-case1-static-sinusoid").replace(
        "kind = \"sinusoid\"\namplitude = 20.0\nwavelength = 25.0",
        "kind = \"expr\"\nphi = \"y - 5 + 0*sqrt(1 - ((x - 95)/20)^2)\"",
    );
    assert!(text.contains("sqrt"));
    let s = Scenario::from_toml(&text).unwrap();
    let r = gvf_sim::run(&s);
    let v = &r.report.vehicles[0];
    let why = v.stopped.as_deref().expect("stopped");
    assert!(why.contains("not finite"), "{why}");
    assert!(!v.objectives.o1);
    assert!(r.report.to_text().contains("stopped:"));
    let json = serde_json::to_value(&r.report).unwrap();
    let m = &json["vehicles"][0]["metrics"];
    for c in m["min_clearance_m"].as_array().unwrap() {
        assert!(c.as_f64().is_some_and(f64::is_finite), "{m}");
    }
    let run = &r.vehicles[0];
    let expected = s.steps() / s.log_every() + 1;
    assert_eq!(run.samples.len(), expected, "one sample per log time");
    let samples = serde_json::to_string(&run.samples).unwrap();
    // serde_json writes a NaN or an infinity as null; only the distance may be null (at a
    // critical point), and here nothing is.
    assert!(!samples.contains("null"), "no null in the samples");
    gvf_sim::log::mcap_bytes(&s, &r).unwrap();
}
