//! Sweeps: one scenario run many times over a grid or random draws of its start and of any
//! scalar key (the `[sweep]` table, `scenarios/README.md` "Sweeps"). Every run is a scenario
//! like any other, validated the same way; a run keeps no signals (O(1) memory per run) and
//! becomes one [`Row`] of the table.

mod avoidable;
mod base;
mod key;
mod spec;
mod summary;
mod table;

use std::ops::Range;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

use rand::SeedableRng as _;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use toml_edit::DocumentMut;

use crate::error::{deserialize_named, one_line};
use crate::run::{RunOptions, run_with};
use crate::{Scenario, ScenarioError};
pub use avoidable::{avoidable, clears_head_on};
use spec::{Axis, SweepSpec};
pub use spec::{Level, MAX_RUNS, Mode};
pub use summary::{
    AvoidableEntries, ClassSummary, Counts, EXAMPLES, Extreme, KeySummary, LevelSummary,
    MAX_GROUPS, MergeError, Rate, Summary, SummaryAcc, Tally, wilson,
};
pub use table::{Cell, Column, Kind, Outcome, Row};

/// Runs done together between two looks at the cancel flag and two hand-overs of rows.
pub const CHUNK: u64 = 512;

/// The most worker threads a sweep takes (the command line's `--threads`, Python's
/// `threads=`): more only costs stacks and start-up time (a thread per run at most is used).
pub const MAX_THREADS: usize = 1024;

/// The worker threads for `runs` runs when `threads` are asked for (`None`: every core): at most
/// one a run, at least one; `Err` names the limit when `threads` is 0 or above [`MAX_THREADS`].
pub fn threads_for(threads: Option<usize>, runs: u64) -> Result<usize, String> {
    let cores = std::thread::available_parallelism().map_or(1, std::num::NonZero::get);
    match threads {
        Some(t) if !(1..=MAX_THREADS).contains(&t) => {
            Err(format!("must be between 1 and {MAX_THREADS}, not {t}"))
        }
        t => Ok(t
            .unwrap_or(cores)
            .min(usize::try_from(runs).unwrap_or(usize::MAX))
            .max(1)),
    }
}

/// A warning of some runs of a sweep: its text and the runs it applies to (consecutive runs as
/// one range), from [`Sweep::warnings`].
pub type RunWarning = (String, Vec<Range<u64>>);

/// A validated sweep.
#[derive(Clone, Debug)]
pub struct Sweep {
    base: DocumentMut,
    text: String,
    axes: Vec<Axis>,
    mode: Mode,
    seed: u64,
    runs: u64,
    variants: u64,
    name: String,
    obstacles: Vec<String>,
    /// Whether the path is parametric (the table then has its columns).
    parametric: bool,
}

/// The `[sweep]` table alone.
#[derive(serde::Deserialize)]
struct SweepTable {
    sweep: SweepSpec,
}

impl Sweep {
    /// Parses a scenario file with a `[sweep]` table and checks the sweep and its base scenario
    /// (not yet every run: see [`Sweep::validate`]); a `base` file is found relative to the
    /// working directory.
    pub fn from_toml(text: &str) -> Result<Self, ScenarioError> {
        Self::from_toml_in(text, Path::new("."))
    }

    /// [`Sweep::from_toml`] of the text of a file in `dir`: its `base` is found relative to
    /// `dir`.
    pub fn from_toml_in(text: &str, dir: &Path) -> Result<Self, ScenarioError> {
        let mut base = base::resolve(text, dir)?;
        let resolved = base.to_string();
        let Some(item) = base.remove("sweep") else {
            return Err(ScenarioError::new(
                "sweep",
                "this scenario has no [sweep] table (see scenarios/README.md, \"Sweeps\")",
            ));
        };
        let mut only = DocumentMut::new();
        only.insert("sweep", item);
        let SweepTable { sweep: spec } =
            deserialize_named(toml_edit::de::Deserializer::from(only), |e| {
                one_line(e.message())
            })?;
        let scenario = Scenario::from_toml(&base.to_string())?;
        if scenario.vehicles().len() != 1 {
            return Err(ScenarioError::new(
                "vehicles",
                format!(
                    "a sweep runs one vehicle per run; this file has {} [[vehicles]] entries",
                    scenario.vehicles().len()
                ),
            ));
        }
        let axes = spec.axes("vehicles[0]", &base)?;
        let (runs, variants) = spec.runs(&axes)?;
        let sweep = Self {
            base,
            text: resolved,
            axes,
            mode: spec.mode,
            seed: spec.seed.unwrap_or(0),
            runs,
            variants,
            name: scenario.name().to_string(),
            obstacles: scenario.obstacle_names().to_vec(),
            parametric: scenario.parametric().is_some(),
        };
        sweep.check_keys()?;
        Ok(sweep)
    }

    /// Each key can be set (an index in range, not a table) and, where a value unsets it,
    /// removed, which does not depend on the values; the values are checked with every run.
    fn check_keys(&self) -> Result<(), ScenarioError> {
        for a in &self.axes {
            let levels: Vec<Level> = match a.len() {
                Some(n) => (0..n).map(|j| a.at(j)).collect(),
                None => vec![Level::Float(0.0)],
            };
            let (unset, set) = (
                levels.contains(&Level::Unset),
                levels.iter().find(|l| **l != Level::Unset),
            );
            for key in &a.keys {
                let mut doc = self.base.clone();
                let mut r = set.map_or(Ok(()), |l| key.set(&mut doc, l.to_toml()));
                if unset {
                    r = r.and_then(|()| key.unset(&mut doc));
                }
                r.map_err(|m| ScenarioError::new(key.as_str(), format!("cannot be varied: {m}")))?;
            }
        }
        Ok(())
    }

    /// The file's text with its `base` merged in (what a worker needs to rebuild it).
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Whether `text` is TOML with a `[sweep]` table or a `base` (what [`Sweep::from_toml`]
    /// reads; only a sweep file has a base).
    pub fn is_sweep(text: &str) -> bool {
        text.parse::<DocumentMut>()
            .is_ok_and(|d| d.contains_key("sweep") || d.contains_key("base"))
    }

    /// Number of runs.
    pub fn len(&self) -> u64 {
        self.runs
    }

    /// Whether the sweep has no runs (never: validation needs one).
    pub fn is_empty(&self) -> bool {
        self.runs == 0
    }

    /// The scenario's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// `grid` or `random`.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The seed of a random sweep.
    pub fn seed(&self) -> Option<u64> {
        (self.mode == Mode::Random).then_some(self.seed)
    }

    /// The varied entries' columns, in order: each entry's `name` or its one key.
    pub fn keys(&self) -> Vec<&str> {
        self.axes.iter().map(|a| a.name.as_str()).collect()
    }

    /// The values of column `k` of [`Sweep::keys`] (`None` for one drawn from a continuum).
    pub fn values(&self, k: usize) -> Option<Vec<Level>> {
        let a = &self.axes[k];
        a.len().map(|n| (0..n).map(|j| a.at(j)).collect())
    }

    /// The number of variants each random draw is run with (1 in a grid, whose every run is one).
    pub fn variants(&self) -> u64 {
        match self.mode {
            Mode::Grid => 1,
            Mode::Random => self.variants,
        }
    }

    /// The obstacles' names.
    pub fn obstacle_names(&self) -> &[String] {
        &self.obstacles
    }

    /// The values run `i` gives the varied entries: draw `i / V` (random) with variant `i % V`
    /// (the crossed entries, the last fastest), `V` the number of variants.
    pub fn levels(&self, i: u64) -> Vec<Level> {
        assert!(i < self.runs, "run {i} of a sweep of {}", self.runs);
        let (draw, mut rest) = (i / self.variants, i % self.variants);
        let mut out = vec![Level::Unset; self.axes.len()];
        for (k, a) in self.axes.iter().enumerate().rev().filter(|(_, a)| !a.drawn) {
            let n = a.len().expect("crossed axes are finite");
            out[k] = a.at(rest % n);
            rest /= n;
        }
        if self.mode == Mode::Random {
            let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
            rng.set_stream(draw);
            for (k, a) in self.axes.iter().enumerate().filter(|(_, a)| a.drawn) {
                out[k] = a.draw(&mut rng);
            }
        }
        out
    }

    /// `key = value, ...` of run `i`, as errors show it.
    pub fn describe(&self, i: u64) -> String {
        self.axes
            .iter()
            .zip(self.levels(i))
            .map(|(a, l)| format!("{} = {l}", a.name))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The base document with run `i`'s values set; an error names a key that cannot be set.
    fn document(&self, i: u64) -> Result<DocumentMut, ScenarioError> {
        let mut doc = self.base.clone();
        for (a, l) in self.axes.iter().zip(self.levels(i)) {
            for key in &a.keys {
                match &l {
                    Level::Unset => key.unset(&mut doc),
                    l => key.set(&mut doc, l.to_toml()),
                }
                .map_err(|m| ScenarioError::new(key.as_str(), format!("cannot be varied: {m}")))?;
            }
        }
        Ok(doc)
    }

    /// The scenario text of run `i` (TOML).
    pub fn scenario_toml(&self, i: u64) -> String {
        self.document(i)
            .expect("every key was set at load")
            .to_string()
    }

    /// Run `i`'s scenario, validated, deserialised from its document (no TOML text is written
    /// or read); it keeps `source(doc)` as its text. The error names the key and the run's
    /// values.
    fn build(
        &self,
        i: u64,
        source: impl FnOnce(&DocumentMut) -> String,
    ) -> Result<Scenario, ScenarioError> {
        let doc = self.document(i)?;
        let text = source(&doc);
        deserialize_named(toml_edit::de::Deserializer::from(doc), |e| {
            one_line(e.message())
        })
        .and_then(|file| Scenario::from_file_spec(file, text))
        .map(|s| s.with_stream(i))
        .map_err(|e| {
            ScenarioError::new(
                e.key,
                format!(
                    "{} (run {i} of {}: {})",
                    e.message,
                    self.runs,
                    self.describe(i)
                ),
            )
        })
    }

    /// The scenario of run `i` with its TOML text, validated; the error names the key and the
    /// run's values.
    pub fn scenario(&self, i: u64) -> Result<Scenario, ScenarioError> {
        self.build(i, DocumentMut::to_string)
    }

    /// Run `i`'s scenario for running only: without its text (which only a log shows).
    fn scenario_to_run(&self, i: u64) -> Result<Scenario, ScenarioError> {
        self.build(i, |_| String::new())
    }

    /// The columns of the table.
    pub fn columns(&self) -> Vec<Column> {
        let axes: Vec<(&str, Kind)> = self
            .axes
            .iter()
            .map(|a| (a.name.as_str(), a.kind()))
            .collect();
        table::columns(&axes, self.obstacles.len(), self.parametric)
    }

    /// Validates every run (on the current rayon pool); the error is that of the first invalid
    /// run. `Ok(false)` when cancelled.
    pub fn validate(&self, cancel: Option<&AtomicBool>) -> Result<bool, ScenarioError> {
        for start in (0..self.runs).step_by(16 * CHUNK as usize) {
            if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Ok(false);
            }
            let end = (start + 16 * CHUNK).min(self.runs);
            (start..end)
                .into_par_iter()
                .find_map_first(|i| self.scenario_to_run(i).err())
                .map_or(Ok(()), Err)?;
        }
        Ok(true)
    }

    /// Validates every run (on the current rayon pool) and gathers their warnings: each distinct
    /// warning with the runs it applies to (consecutive runs as one range), in the order of the
    /// first run that has it. The error is that of the first invalid run.
    pub fn warnings(&self) -> Result<Vec<RunWarning>, ScenarioError> {
        let mut out: Vec<RunWarning> = Vec::new();
        for start in (0..self.runs).step_by(16 * CHUNK as usize) {
            let end = (start + 16 * CHUNK).min(self.runs);
            let chunk: Vec<_> = (start..end)
                .into_par_iter()
                .map(|i| self.scenario_to_run(i).map(|s| s.warnings().to_vec()))
                .collect();
            for (i, warnings) in (start..).zip(chunk) {
                for w in warnings? {
                    let at = out.iter().position(|(seen, _)| *seen == w);
                    let runs = if let Some(k) = at {
                        &mut out[k].1
                    } else {
                        out.push((w, Vec::new()));
                        &mut out.last_mut().expect("just pushed").1
                    };
                    match runs.last_mut() {
                        Some(r) if r.end == i => r.end = i + 1,
                        _ => runs.push(i..i + 1),
                    }
                }
            }
        }
        Ok(out)
    }

    /// Runs `i` and returns its row (`None` when cancelled).
    pub fn run_one(
        &self,
        i: u64,
        cancel: Option<&AtomicBool>,
    ) -> Result<Option<Row>, ScenarioError> {
        let s = self.scenario_to_run(i)?;
        let Some(mut result) = run_with(
            &s,
            RunOptions {
                signals: false,
                cancel,
            },
        ) else {
            return Ok(None);
        };
        let report = result.report.vehicles.remove(0);
        Ok(Some(Row {
            index: i,
            levels: self.levels(i),
            outcome: Outcome::of(&report),
            avoidable: avoidable(&s, 0),
            parametric: self.parametric,
            report,
        }))
    }

    /// Runs `range` on the current rayon pool, [`CHUNK`] runs at a time, handing each chunk's
    /// rows to `sink` in index order; `tick` is called after every run (for progress). Stops
    /// after the chunk in which `cancel` is set, handing over only the runs that completed.
    /// Returns whether every run completed.
    pub fn run_range(
        &self,
        range: Range<u64>,
        cancel: Option<&AtomicBool>,
        tick: &(dyn Fn() + Sync),
        mut sink: impl FnMut(Vec<Row>),
    ) -> Result<bool, ScenarioError> {
        for start in range.clone().step_by(CHUNK as usize) {
            let end = (start + CHUNK).min(range.end);
            let rows: Vec<Option<Row>> = (start..end)
                .into_par_iter()
                .map(|i| {
                    if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                        return Ok(None);
                    }
                    let row = self.run_one(i, cancel)?;
                    tick();
                    Ok(row)
                })
                .collect::<Result<_, ScenarioError>>()?;
            let done = rows.iter().all(Option::is_some);
            sink(rows.into_iter().flatten().collect());
            if !done {
                return Ok(false);
            }
        }
        Ok(true)
    }

    /// An empty summary of this sweep (keys with a list of values are broken down by value).
    pub fn summary_acc(&self) -> SummaryAcc {
        SummaryAcc::with_keys(
            self.axes
                .iter()
                .enumerate()
                .filter_map(|(i, a)| {
                    let n = a.len().filter(|&n| n as usize <= MAX_GROUPS)?;
                    Some((i, a.name.clone(), (0..n).map(|j| a.at(j)).collect()))
                })
                .collect(),
        )
    }

    /// The summary of `acc`'s rows.
    pub fn summary(&self, acc: &SummaryAcc) -> Summary {
        acc.finish(self)
    }
}
