//! Fuzzing the scenario loader by proptest (`cargo fuzz` needs nightly): arbitrary text, and the
//! shipped scenarios with values replaced by hostile ones, lines dropped or repeated. Loading
//! never panics; whatever loads and is small enough also runs, reports and logs without
//! panicking. `PROPTEST_CASES` sets the number of inputs per test (default: a few seconds;
//! the long campaign: `PROPTEST_CASES=1000000`).

use gvf_sim::Scenario;
use proptest::prelude::*;

use gvf_testkit::proptest_config as config;

/// The shipped scenarios, shortened to 4 s so that a mutant that loads can be run.
fn bases() -> &'static [String] {
    static BASES: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    BASES.get_or_init(read_bases)
}

fn read_bases() -> Vec<String> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let mut texts: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| {
            std::fs::read_to_string(p)
                .unwrap()
                .lines()
                .map(|l| {
                    if l.trim_start().starts_with("duration") {
                        "duration = 4.0"
                    } else {
                        l
                    }
                })
                .collect::<Vec<_>>()
                .join("\n")
        })
        .collect();
    texts.sort();
    texts
}

/// Values an attacker or a careless user might write.
const HOSTILE: &[&str] = &[
    "0",
    "0.0",
    "-0.0",
    "-1",
    "1e308",
    "-1e308",
    "1e-308",
    "5e-324",
    "1e300",
    "1e155",
    "nan",
    "inf",
    "-inf",
    "9223372036854775807",
    "-9223372036854775808",
    "\"\"",
    "\" \"",
    "\"x\"",
    "\"target\"",
    "\"world\"",
    "\"obstacle/O1\"",
    "\"a\\nb\"",
    "\"\\u001b[31m\"",
    "[]",
    "[1.0]",
    "[1.0, 2.0, 3.0]",
    "[1.0, \"junk\"]",
    "[nan, 0.0]",
    "[1e308, 1e308]",
    "{}",
    "true",
    "\"y - 5 + 0*sqrt(25 - x)\"",
    "\"1/x\"",
    "\"ln(x)\"",
    "\"x^1e9\"",
];

#[derive(Clone, Debug)]
enum Mutation {
    /// Replace the value of line `i` (counted among the lines with `=`) by `HOSTILE[v]`.
    Value(usize, usize),
    /// Drop line `i`.
    Drop(usize),
    /// Repeat line `i`.
    Repeat(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        4 => (any::<usize>(), 0..HOSTILE.len()).prop_map(|(i, v)| Mutation::Value(i, v)),
        1 => any::<usize>().prop_map(Mutation::Drop),
        1 => any::<usize>().prop_map(Mutation::Repeat),
    ]
}

fn apply(text: &str, mutations: &[Mutation]) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    for m in mutations {
        let n = lines.len();
        match *m {
            Mutation::Value(i, v) => {
                let keyed: Vec<usize> = (0..n).filter(|&k| lines[k].contains('=')).collect();
                if let Some(&k) = keyed.get(i % keyed.len().max(1)) {
                    let key = lines[k].split('=').next().unwrap_or("").to_owned();
                    lines[k] = format!("{key}= {}", HOSTILE[v]);
                }
            }
            Mutation::Drop(i) if n > 0 => {
                lines.remove(i % n);
            }
            Mutation::Repeat(i) if n > 0 => {
                let l = lines[i % n].clone();
                lines.insert(i % n, l);
            }
            _ => {}
        }
    }
    lines.join("\n")
}

/// Loads `text`; if it loads and is small, runs it and builds its log and report.
fn exercise(text: &str) {
    let Ok(s) = Scenario::from_toml(text) else {
        return;
    };
    let _ = s.warnings();
    let work = s.steps().saturating_mul(s.vehicles().len().max(1));
    let obstacles = s.obstacles().len();
    if work <= 2_000 && obstacles <= 8 {
        let r = gvf_sim::run(&s);
        let _ = r.report.to_text();
        let _ = serde_json::to_string(&r.report);
        let _ = gvf_sim::log::mcap_bytes(&s, &r);
    }
}

proptest! {
    #![proptest_config(config(20_000))]

    #[test]
    fn any_text_loads_or_is_refused(text in any::<String>()) {
        exercise(&text);
        // The same text as JSON, through the one serde path Python's dicts take.
        let mut de = serde_json::Deserializer::from_str(&text);
        if let Ok(file) = gvf_sim::error::deserialize_named::<gvf_sim::ScenarioFile, _>(&mut de, ToString::to_string) {
            let _ = Scenario::from_file_spec(file, text.clone());
        }
    }
}

proptest! {
    #![proptest_config(config(2_000))]

    #[test]
    fn hostile_values_in_shipped_scenarios(
        base in 0usize..64,
        mutations in proptest::collection::vec(mutation(), 1..4),
    ) {
        let bases = bases();
        let text = apply(&bases[base % bases.len()], &mutations);
        exercise(&text);
    }
}

/// The shipped sweeps, shortened to 2 s a run.
fn sweep_bases() -> &'static [String] {
    static BASES: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    BASES.get_or_init(|| {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/sweeps");
        let mut paths: Vec<_> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        paths.sort();
        paths
            .iter()
            .map(|p| {
                let text = std::fs::read_to_string(p).unwrap();
                let short: Vec<&str> = text
                    .lines()
                    .map(|l| {
                        if l.trim_start().starts_with("duration") {
                            "duration = 2.0"
                        } else {
                            l
                        }
                    })
                    .collect();
                short.join("\n")
            })
            .collect()
    })
}

/// Loads a mutated sweep; if it loads, checks every run (warnings included) when there are
/// few, and runs a few of them in pieces: the pieces' accumulators merged in order give the
/// summary of the whole, a piece merged twice or out of order is refused.
fn exercise_sweep(text: &str, threads: usize, cut: usize) {
    use gvf_sim::sweep::{MAX_THREADS, threads_for};
    let Ok(sweep) = gvf_sim::Sweep::from_toml(text) else {
        return;
    };
    let n = sweep.len();
    match threads_for(Some(threads), n) {
        Ok(t) => assert!((1..=MAX_THREADS).contains(&t) && t as u64 <= n.max(1)),
        Err(e) => assert!(threads == 0 || threads > MAX_THREADS, "{threads}: {e}"),
    }
    if n > 64 || sweep.warnings().is_err() {
        return;
    }
    let runs = n.min(6);
    let rows: Vec<_> = (0..runs)
        .filter_map(|i| sweep.run_one(i, None).ok().flatten())
        .collect();
    if rows.len() as u64 != runs {
        return;
    }
    let mut whole = sweep.summary_acc();
    for r in &rows {
        whole.add(r).unwrap();
    }
    let cut = cut % (rows.len() + 1);
    let (mut first, mut second) = (sweep.summary_acc(), sweep.summary_acc());
    rows[..cut].iter().for_each(|r| first.add(r).unwrap());
    rows[cut..].iter().for_each(|r| second.add(r).unwrap());
    let sent: gvf_sim::sweep::SummaryAcc =
        serde_json::from_str(&serde_json::to_string(&second).unwrap()).unwrap();
    let mut merged = first.clone();
    merged.merge(&sent).unwrap();
    assert_eq!(sweep.summary(&merged), sweep.summary(&whole));
    if !rows[cut..].is_empty() {
        assert!(merged.clone().merge(&sent).is_err(), "merged twice");
        assert!(whole.add(&rows[cut]).is_err(), "a row added twice");
    }
    if !rows[..cut].is_empty() && !rows[cut..].is_empty() {
        assert!(sent.clone().merge(&first).is_err(), "merged out of order");
    }
}

/// Values for a sweep's own keys.
const SWEEP_HOSTILE: &[&str] = &[
    "0",
    "1",
    "-1",
    "2",
    "100000001",
    "18446744073709551615",
    "1e308",
    "nan",
    "\"grid\"",
    "\"random\"",
    "\"uniform\"",
    "\"none\"",
    "[]",
    "[0.0, 1.0]",
    "[1.0, 0.0, 3]",
    "[0.0, 1.0, 0]",
    "[0.0, 1.0, 1]",
    "[4.04, 20.0, 11]",
    "[-3.3, 10.1, 3]",
    "[0.0, 1e308, 2]",
    "[nan, 1.0, 2]",
    "[\"ccw\", \"auto\"]",
    "\"gains.k_o1\"",
    "\"obstacles[9].reactive_radius\"",
    "\"simulation.duration\"",
    "\"vehicles[0].start.x\"",
];

proptest! {
    #![proptest_config(config(300))]

    /// The sweep's options: its own keys given hostile values, lines dropped or repeated.
    #[test]
    fn hostile_sweep_options(
        base in 0usize..64,
        edits in proptest::collection::vec((any::<usize>(), 0..SWEEP_HOSTILE.len()), 1..4),
        threads in prop_oneof![Just(0usize), 1usize..8, Just(1024), Just(1025), Just(65535), Just(usize::MAX)],
        cut in any::<usize>(),
    ) {
        let bases = sweep_bases();
        let text = &bases[base % bases.len()];
        // Only the lines of the `[sweep]` tables are edited.
        let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
        let start = lines.iter().position(|l| l.starts_with("[sweep")).unwrap_or(0);
        for (i, v) in edits {
            let keyed: Vec<usize> = (start..lines.len()).filter(|&k| lines[k].contains('=')).collect();
            if let Some(&k) = keyed.get(i % keyed.len().max(1)) {
                let key = lines[k].split('=').next().unwrap_or("").to_owned();
                lines[k] = format!("{key}= {}", SWEEP_HOSTILE[v]);
            }
        }
        exercise_sweep(&lines.join("\n"), threads, cut);
    }
}
