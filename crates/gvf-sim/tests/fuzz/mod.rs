//! Fuzzing the scenario loader by proptest (`cargo fuzz` needs nightly): arbitrary text, and the
//! shipped scenarios with values replaced by hostile ones, lines dropped or repeated. Loading
//! never panics; whatever loads and is small enough also runs, reports and logs without
//! panicking. `GVF_FUZZ_CASES` sets the number of inputs per test (default: a few seconds;
//! the long campaign: `GVF_FUZZ_CASES=1000000`).

use gvf_sim::Scenario;
use proptest::prelude::*;

fn config(default: u32) -> ProptestConfig {
    let cases = std::env::var("GVF_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default);
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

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
