//! Sweeps that compose: a base file, tied keys and wildcards, a value that unsets a key,
//! variants crossed with random draws, and range ends exactly as written.

use std::path::{Path, PathBuf};

use gvf_sim::Sweep;
use gvf_sim::sweep::{Cell, Level};

use super::{case1, rows};

/// A fresh directory for one test's files.
fn dir(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("gvf-sweep-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write(dir: &Path, name: &str, text: &str) {
    std::fs::write(dir.join(name), text).unwrap();
}

fn scenario(s: &Sweep, i: u64) -> toml::Table {
    toml::from_str(&s.scenario_toml(i)).unwrap()
}

const STARTS: &str = "[sweep]\n[sweep.start]\nx = [50.0, 100.0, 2]\ny = [-30.0, 30.0, 2]\n";

/// The sweep file's tables merge into the base's key by key; an array of tables replaces the
/// base's whole; the runs are those of the same file written out in full.
#[test]
fn base_tables_merge_and_arrays_of_tables_replace() {
    let d = dir("base-merge");
    write(&d, "case1.toml", &case1(""));
    std::fs::create_dir_all(d.join("sweeps")).unwrap();
    let over = format!(
        "base = \"../case1.toml\"\nname = \"shorter\"\n[simulation]\nduration = 30.0\n{STARTS}"
    );
    let s = Sweep::from_toml_in(&over, &d.join("sweeps")).unwrap();
    assert_eq!(s.name(), "shorter");
    let t = scenario(&s, 0);
    assert_eq!(t["simulation"]["duration"].as_float(), Some(30.0));
    assert_eq!(
        t["simulation"]["dt"].as_float(),
        Some(0.05),
        "kept from the base"
    );
    assert_eq!(t["obstacles"].as_array().unwrap().len(), 2);
    let whole = case1(STARTS).replace("duration = 60.0", "duration = 30.0");
    assert_eq!(rows(&s, 1), rows(&Sweep::from_toml(&whole).unwrap(), 1));
    assert!(
        !s.text().contains("base ="),
        "the text is whole: {}",
        s.text()
    );
    assert_eq!(
        rows(&Sweep::from_toml(s.text()).unwrap(), 1),
        rows(&s, 1),
        "the merged text alone makes the same sweep"
    );
    // `[[obstacles]]` in the sweep file is the whole list.
    let one = format!(
        "{over}\n[[obstacles]]\nname = \"only\"\ncenter = [10.0, 0.0]\nreactive_radius = 4.0\nrepulsive_radius = 1.0\n"
    );
    let s = Sweep::from_toml_in(&one, &d.join("sweeps")).unwrap();
    assert_eq!(s.obstacle_names(), ["only"]);
    // A base of a base, each relative to its own file.
    write(&d, "sweeps/mid.toml", &over);
    let top = "base = \"mid.toml\"\n[sweep.start]\nx = [60.0, 90.0, 3]\n";
    let s = Sweep::from_toml_in(top, &d.join("sweeps")).unwrap();
    assert_eq!(s.len(), 3 * 2, "[sweep.start] merged key by key");
    assert_eq!(
        scenario(&s, 0)["simulation"]["duration"].as_float(),
        Some(30.0)
    );
}

/// A missing base, a cycle of bases and a base that is not a string are errors naming `base`.
#[test]
fn bad_bases_name_base() {
    let d = dir("base-bad");
    let missing = Sweep::from_toml_in(&format!("base = \"nope.toml\"\n{STARTS}"), &d).unwrap_err();
    assert_eq!(missing.key, "base", "{missing}");
    assert!(missing.message.contains("nope.toml") && missing.message.contains("cannot read"));
    write(&d, "a.toml", "base = \"b.toml\"\n");
    write(&d, "b.toml", "base = \"a.toml\"\n");
    let cycle = Sweep::from_toml_in(&format!("base = \"a.toml\"\n{STARTS}"), &d).unwrap_err();
    assert_eq!(cycle.key, "base", "{cycle}");
    assert!(cycle.message.contains("cycle"), "{cycle}");
    write(&d, "self.toml", "base = \"self.toml\"\n");
    let itself = Sweep::from_toml_in(&format!("base = \"self.toml\"\n{STARTS}"), &d).unwrap_err();
    assert!(itself.message.contains("cycle"), "{itself}");
    let number = Sweep::from_toml_in(&format!("base = 3\n{STARTS}"), &d).unwrap_err();
    assert_eq!(number.key, "base", "{number}");
    // An error inside the base names the base file and the key.
    write(
        &d,
        "broken.toml",
        &case1("").replace("k_o1 = 0.001", "k_o1 = \"x\""),
    );
    let e = Sweep::from_toml_in(&format!("base = \"broken.toml\"\n{STARTS}"), &d);
    let e = match e {
        Err(e) => e,
        Ok(s) => s.validate(None).unwrap_err(),
    };
    assert!(e.to_string().contains("gains.k_o1"), "{e}");
}

/// One entry sets several keys (a list, a wildcard) to the same value; its column is the
/// entry's `name`, or its one key as written.
#[test]
fn tied_keys_take_one_value() {
    let wild = case1(&format!(
        "{STARTS}[[sweep.vary]]\nkey = \"obstacles[*].circulation\"\nvalues = [\"ccw\", \"hybrid\"]\n"
    ));
    let s = Sweep::from_toml(&wild).unwrap();
    assert_eq!(s.len(), 2 * 2 * 2);
    assert_eq!(s.keys()[2], "obstacles[*].circulation");
    assert_eq!(s.columns()[3].name, "obstacles[*].circulation");
    for i in 0..s.len() {
        let want = ["ccw", "hybrid"][i as usize % 2];
        let t = scenario(&s, i);
        for o in t["obstacles"].as_array().unwrap() {
            assert_eq!(o["circulation"].as_str(), Some(want), "run {i}");
        }
    }
    let list = case1(&format!(
        "{STARTS}[[sweep.vary]]\nkeys = [\"obstacles[0].reactive_radius\", \"obstacles[1].reactive_radius\"]\nname = \"reactive_radius\"\nvalues = [13.0, 14.0]\n"
    ));
    let s = Sweep::from_toml(&list).unwrap();
    assert_eq!(s.keys()[2], "reactive_radius");
    let t = scenario(&s, 1);
    assert_eq!(t["obstacles"][0]["reactive_radius"].as_float(), Some(14.0));
    assert_eq!(t["obstacles"][1]["reactive_radius"].as_float(), Some(14.0));
    assert!(
        s.describe(1).ends_with("reactive_radius = 14.0"),
        "{}",
        s.describe(1)
    );
}

/// Bad tied keys and wildcards are errors naming the key.
#[test]
fn bad_tied_keys_name_the_key() {
    let cases: &[(&str, &str, &str)] = &[
        (
            "keys = [\"obstacles[0].circulation\", \"obstacles[5].circulation\"]\nname = \"c\"\nvalues = [\"ccw\"]",
            "obstacles[5].circulation",
            "out of range",
        ),
        (
            "keys = [\"obstacles[0].circulation\", \"obstacles[0].spin\"]\nname = \"c\"\nvalues = [\"ccw\"]",
            "obstacles[0].spin",
            "",
        ),
        (
            "key = \"gains[*].k_o1\"\nvalues = [0.1]",
            "sweep.vary[0].key",
            "gains is not an array",
        ),
        (
            "key = \"wind[*].velocity\"\nvalues = [0.1]",
            "sweep.vary[0].key",
            "wind is not in the file",
        ),
        (
            "keys = [\"gains.k_o1\", \"gains.k_o2\"]\nvalues = [0.1]",
            "sweep.vary[0].name",
            "required",
        ),
        (
            "key = \"gains.k_o1\"\nkeys = [\"gains.k_o2\"]\nvalues = [0.1]",
            "sweep.vary[0]",
            "exactly one",
        ),
        (
            "keys = [\"obstacles[*].circulation\", \"obstacles[1].circulation\"]\nname = \"c\"\nvalues = [\"ccw\"]",
            "sweep.vary[0].key",
            "obstacles[1].circulation is varied twice",
        ),
    ];
    for (entry, key, says) in cases {
        let text = case1(&format!("{STARTS}[[sweep.vary]]\n{entry}\n"));
        let e = match Sweep::from_toml(&text) {
            Err(e) => e,
            Ok(s) => s.validate(None).expect_err(entry),
        };
        assert_eq!(e.key, *key, "{entry}: {e}");
        assert!(e.message.contains(says), "{entry}: {e}");
    }
}

/// `{ unset = true }` removes the key (no turn-rate limit); its cell is a number's null. On a
/// required key, among strings, or on an array's entry, it is an error naming the key.
#[test]
fn unset_removes_the_key() {
    let text = case1(&format!(
        "{STARTS}[[sweep.vary]]\nkey = \"vehicles[0].max_turn_rate\"\nvalues = [{{ unset = true }}, 1.5]\n"
    ))
    .replace("speed = 1.0", "speed = 1.0\nmax_turn_rate = 0.7");
    let s = Sweep::from_toml(&text).unwrap();
    let t = scenario(&s, 0);
    assert!(
        !t["vehicles"][0]
            .as_table()
            .unwrap()
            .contains_key("max_turn_rate")
    );
    assert_eq!(
        scenario(&s, 1)["vehicles"][0]["max_turn_rate"].as_float(),
        Some(1.5)
    );
    assert_eq!(s.levels(0)[2], Level::Unset);
    assert!(s.describe(0).ends_with("vehicles[0].max_turn_rate = unset"));
    let r = rows(&s, 2);
    assert_eq!(r[0].cells()[3], Cell::Float(None));
    assert_eq!(r[1].cells()[3], Cell::Float(Some(1.5)));
    assert!(r[1].report.metrics.max_abs_turn_rate <= 1.5 + 1e-12);
    let cases: &[(&str, &str)] = &[
        (
            "key = \"obstacles[*].center\"\nvalues = [{ unset = true }]",
            "obstacles[0].center",
        ),
        (
            "key = \"obstacles[0].circulation\"\nvalues = [\"ccw\", { unset = true }]",
            "sweep.vary[0].values",
        ),
        (
            "key = \"vehicles[0].position[0]\"\nvalues = [{ unset = true }]",
            "vehicles[0].position[0]",
        ),
        (
            "key = \"gains.k_o1\"\nvalues = [{ unset = false }]",
            "sweep.vary[0].values",
        ),
    ];
    for (entry, key) in cases {
        let text = case1(&format!("[sweep]\n[[sweep.vary]]\n{entry}\n"));
        let e = match Sweep::from_toml(&text) {
            Err(e) => e,
            Ok(s) => s.validate(None).expect_err(entry),
        };
        assert_eq!(e.key, *key, "{entry}: {e}");
    }
}

const RANDOM: &str = "[sweep]\nmode = \"random\"\nsamples = 7\nseed = 5\n[sweep.start]\nx = [40.0, 100.0]\ny = [-30.0, 30.0]\nheading = \"uniform\"\n";

/// In a random sweep the variants run on the same draws: run `i` is draw `i / V` with variant
/// `i % V` (the last entry fastest); the draws are those of the file without the variants, and
/// each run is the run of that file with the variant's values written in; the table does not
/// depend on the thread count.
#[test]
fn random_draws_are_crossed_with_the_variants() {
    let crossed = Sweep::from_toml(&case1(&format!(
        "{RANDOM}[[sweep.vary]]\nkey = \"obstacles[*].circulation\"\nvalues = [\"ccw\", \"auto\", \"hybrid\"]\n[[sweep.vary]]\nkey = \"vehicles[0].max_turn_rate\"\nvalues = [{{ unset = true }}, 1.5]\n"
    )))
    .unwrap();
    assert_eq!(crossed.len(), 7 * 6);
    assert_eq!(crossed.variants(), 6);
    let plain = Sweep::from_toml(&case1(RANDOM)).unwrap();
    let (one, two) = (rows(&crossed, 1), rows(&crossed, 2));
    assert_eq!(one, two);
    for (ci, circulation) in ["ccw", "auto", "hybrid"].iter().enumerate() {
        for (li, limit) in ["", "max_turn_rate = 1.5\n"].iter().enumerate() {
            let text = case1(RANDOM)
                .replace("speed = 1.0\n", &format!("speed = 1.0\n{limit}"))
                .replace(
                    "repulsive_radius = 3.0\n",
                    &format!("repulsive_radius = 3.0\ncirculation = \"{circulation}\"\n"),
                )
                .replace(
                    "repulsive_radius = 5.0\n",
                    &format!("repulsive_radius = 5.0\ncirculation = \"{circulation}\"\n"),
                );
            let alone = rows(&Sweep::from_toml(&text).unwrap(), 1);
            for (s, r) in alone.iter().enumerate() {
                let i = s * 6 + ci * 2 + li;
                assert_eq!(one[i].levels[..3], plain.levels(s as u64)[..], "run {i}");
                assert_eq!(
                    one[i].report, r.report,
                    "run {i}: draw {s}, {circulation} {limit}"
                );
            }
        }
    }
    // A `uniform` entry is drawn with the start, after it.
    let drawn = Sweep::from_toml(&case1(&format!(
        "{RANDOM}[[sweep.vary]]\nkey = \"gains.k_o1\"\nuniform = [0.0005, 0.002]\n[[sweep.vary]]\nkey = \"obstacles[1].circulation\"\nvalues = [\"ccw\", \"auto\"]\n"
    )))
    .unwrap();
    assert_eq!(drawn.len(), 14);
    assert_eq!(drawn.levels(0)[..4], drawn.levels(1)[..4]);
    assert_eq!(drawn.levels(0)[..3], plain.levels(0)[..]);
    assert_ne!(drawn.levels(0)[3], drawn.levels(2)[3]);
}

/// `n` values from `lo` to `hi`: the ends are exactly `lo` and `hi`.
#[test]
fn range_ends_are_lo_and_hi() {
    let text = case1(
        "[sweep]\n[sweep.start]\ny = [-3.3, 10.1, 3]\n[[sweep.vary]]\nkey = \"simulation.dt\"\nrange = [4.04, 20.0, 11]\n",
    )
    .replace("duration = 60.0", "duration = 20.0\nlog_rate = 0.05");
    let s = Sweep::from_toml(&text).unwrap();
    assert_eq!(s.levels(0), [Level::Float(-3.3), Level::Float(4.04)]);
    let last = s.len() - 1;
    assert_eq!(s.levels(last), [Level::Float(10.1), Level::Float(20.0)]);
    // A step as long as the run is allowed; one longer is not.
    s.scenario(last).unwrap();
}

proptest::proptest! {
    #![proptest_config(gvf_testkit::proptest_config(256))]

    /// Generated ranges and grids with decimal ends of one to three places (the kind a user
    /// writes, most not exact in binary), `n` from 2 to 40: the first value is exactly `lo`, the
    /// last exactly `hi`, and the values in between are in order, within `[lo, hi]`.
    #[test]
    fn generated_range_and_grid_ends_are_exactly_lo_and_hi(
        lo_milli in -20_000i64..20_000,
        span_milli in 1i64..40_000,
        places in 1u32..=3,
        n in 2u32..=40,
        grid in proptest::bool::ANY,
    ) {
        let scale = 10i64.pow(3 - places);
        let (lo, hi) = (lo_milli / scale * scale, (lo_milli + span_milli) / scale * scale);
        proptest::prop_assume!(hi > lo);
        let p = places as usize;
        let text_of = |m: i64| format!("{:.p$}", m as f64 / 1000.0);
        let (lo_s, hi_s) = (text_of(lo), text_of(hi));
        let (lo_v, hi_v): (f64, f64) = (lo_s.parse().unwrap(), hi_s.parse().unwrap());
        let sweep = if grid {
            format!("[sweep]\n[sweep.start]\ny = [{lo_s}, {hi_s}, {n}]\n")
        } else {
            format!("[sweep]\n[[sweep.vary]]\nkey = \"path.phase\"\nrange = [{lo_s}, {hi_s}, {n}]\n")
        };
        let s = Sweep::from_toml(&case1(&sweep)).unwrap();
        let values: Vec<f64> = (0..s.len())
            .map(|i| match s.levels(i)[0] {
                Level::Float(x) => x,
                ref other => panic!("{other:?}"),
            })
            .collect();
        proptest::prop_assert_eq!(values.len(), n as usize);
        proptest::prop_assert_eq!(values[0].to_bits(), lo_v.to_bits(), "{}", sweep);
        proptest::prop_assert_eq!(values[values.len() - 1].to_bits(), hi_v.to_bits(), "{}", sweep);
        proptest::prop_assert!(values.windows(2).all(|w| w[0] < w[1]), "{:?}", values);
    }
}
