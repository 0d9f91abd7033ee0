//! The summary of a sweep: how many runs fell in each outcome class, with 95 % Wilson score
//! intervals, and a few example runs of each.

use serde::{Deserialize, Serialize};

use super::spec::Level;
use super::table::{Outcome, Row};

/// `z` of a two-sided 95 % interval.
const Z95: f64 = 1.959_963_984_540_054;

/// Example runs kept per class.
pub const EXAMPLES: usize = 5;

/// Axes with at most this many values are broken down value by value in the summary.
pub const MAX_GROUPS: usize = 64;

/// The Wilson score interval of `k` successes in `n` trials at `z` (Wilson 1927):
/// `(p + z²/2n ± z √(p(1−p)/n + z²/4n²)) / (1 + z²/n)` with `p = k/n`.
pub fn wilson(k: u64, n: u64, z: f64) -> [f64; 2] {
    if n == 0 {
        return [0.0, 1.0];
    }
    let (k, n) = (k as f64, n as f64);
    let p = k / n;
    let z2 = z * z;
    let centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
    let half = z / (1.0 + z2 / n) * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    [(centre - half).max(0.0), (centre + half).min(1.0)]
}

/// A count out of the completed runs.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Rate {
    /// Runs.
    pub count: u64,
    /// `count / completed`.
    pub rate: f64,
    /// 95 % Wilson score interval of the rate.
    pub wilson95: [f64; 2],
}

/// One outcome class.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ClassSummary {
    /// The class.
    pub outcome: Outcome,
    /// Its count and rate.
    #[serde(flatten)]
    pub rate: Rate,
    /// The first few runs of the class (indices).
    pub examples: Vec<u64>,
}

/// The runs that entered a repulsive circle from a start avoidable for it
/// ([`Row::avoidable_entry`]).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct AvoidableEntries {
    /// Their count and rate (of the completed runs).
    #[serde(flatten)]
    pub rate: Rate,
    /// The first few of them (indices).
    pub examples: Vec<u64>,
}

/// The least clearance to a repulsive circle over the sweep.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Extreme {
    /// The value, m.
    pub value: f64,
    /// The run where it occurred (the first such).
    pub run: u64,
}

/// Runs per outcome class.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq, Eq)]
pub struct Counts {
    /// [`Outcome::Diverged`].
    pub diverged: u64,
    /// [`Outcome::Repulsive`].
    pub repulsive: u64,
    /// [`Outcome::Circling`].
    pub circling: u64,
    /// [`Outcome::Converged`].
    pub converged: u64,
    /// [`Outcome::Rejoining`].
    pub rejoining: u64,
}

impl Counts {
    /// The runs of class `o`.
    pub fn get(&self, o: Outcome) -> u64 {
        let all = [
            self.diverged,
            self.repulsive,
            self.circling,
            self.converged,
            self.rejoining,
        ];
        all[o as usize]
    }

    fn add(&mut self, o: Outcome) {
        *match o {
            Outcome::Diverged => &mut self.diverged,
            Outcome::Repulsive => &mut self.repulsive,
            Outcome::Circling => &mut self.circling,
            Outcome::Converged => &mut self.converged,
            Outcome::Rejoining => &mut self.rejoining,
        } += 1;
    }

    fn merge(&mut self, o: &Self) {
        self.diverged += o.diverged;
        self.repulsive += o.repulsive;
        self.circling += o.circling;
        self.converged += o.converged;
        self.rejoining += o.rejoining;
    }
}

/// Completed runs (of one value of a key, or of the whole sweep).
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Tally {
    /// Completed runs.
    pub runs: u64,
    /// Their outcomes.
    pub outcomes: Counts,
    /// Their least clearance, m, as [`Summary::least_clearance_m`].
    pub least_clearance_m: Option<f64>,
    /// Their avoidable entries, as [`Summary::avoidable_entries`].
    pub avoidable_entries: u64,
}

impl Tally {
    /// Adds the runs of `o`.
    fn merge(&mut self, o: &Self) {
        self.runs += o.runs;
        self.outcomes.merge(&o.outcomes);
        self.least_clearance_m = match (self.least_clearance_m, o.least_clearance_m) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        self.avoidable_entries += o.avoidable_entries;
    }
}

/// The runs that gave one key one value.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct LevelSummary {
    /// The value.
    pub value: Level,
    /// Its completed runs.
    #[serde(flatten)]
    pub tally: Tally,
}

/// One varied key, value by value.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct KeySummary {
    /// The key.
    pub key: String,
    /// Each of its values, in the order of the sweep.
    pub values: Vec<LevelSummary>,
}

/// The summary JSON of a sweep.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// `"grid"` or `"random"`.
    pub mode: &'static str,
    /// The seed of a random sweep.
    pub seed: Option<u64>,
    /// The varied keys.
    pub keys: Vec<String>,
    /// Runs in the sweep.
    pub runs: u64,
    /// Runs completed (all of them unless interrupted).
    pub completed: u64,
    /// Whether every run completed.
    pub complete: bool,
    /// Each class, in the order of [`Outcome::ALL`].
    pub outcomes: Vec<ClassSummary>,
    /// Objectives met.
    #[serde(rename = "O1")]
    pub o1: Rate,
    /// See `O1`.
    #[serde(rename = "O2")]
    pub o2: Rate,
    /// Runs that started inside a repulsive circle.
    pub started_in_repulsive: u64,
    /// Runs whose start was avoidable for every obstacle (`obstacles[j].avoidable`).
    pub avoidable_starts: u64,
    /// Runs that entered the repulsive circle of an obstacle from a start avoidable for it.
    pub avoidable_entries: AvoidableEntries,
    /// Least `min_clearance_m` over every obstacle and every run that did not start inside a
    /// repulsive circle (`null` without such runs or obstacles).
    pub least_clearance_m: Option<Extreme>,
    /// Per key with a list of at most [`MAX_GROUPS`] values, the outcomes value by value.
    pub by_key: Vec<KeySummary>,
}

/// The first few runs of a kind (indices), [`EXAMPLES`] at most.
fn keep_examples(examples: &mut Vec<u64>, more: &[u64]) {
    let room = EXAMPLES.saturating_sub(examples.len());
    examples.extend(more.iter().take(room));
}

/// Why rows or accumulators were not added to a [`SummaryAcc`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum MergeError {
    /// Run `.0` is not after the runs held (up to `.1`, excluded): merged twice or out of order.
    #[error("run {0} is not after the runs already held (up to {1}): merged twice or out of order")]
    Overlap(u64, u64),
    /// An accumulator that counts `.0` runs but holds the index ranges of `.1` (not one this
    /// library made).
    #[error("counts {0} runs but holds {1}: not an accumulator of this sweep's runs")]
    Inconsistent(u64, u64),
}

/// Builds a [`Summary`] row by row. Rows in index order, or accumulators of consecutive index
/// ranges merged in order ([`SummaryAcc::merge`]; they travel as JSON), give the same summary
/// however the runs were split. It knows the runs it holds, so that no run counts twice: an
/// accumulator merged twice, or out of order, is refused.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct SummaryAcc {
    /// The broken-down keys: axis and values (not sent: the receiver has the sweep).
    #[serde(skip)]
    keys: Vec<(usize, String, Vec<Level>)>,
    /// Per broken-down key, per value.
    by_key: Vec<Vec<Tally>>,
    /// Every run (its least clearance unused: `least` says where it was).
    all: Tally,
    /// Per class, in the order of [`Outcome::ALL`].
    examples: [Vec<u64>; 5],
    o1: u64,
    o2: u64,
    started_in_repulsive: u64,
    avoidable_starts: u64,
    avoidable_examples: Vec<u64>,
    least: Option<Extreme>,
    /// The index ranges of the runs held, `[start, end)`, increasing and disjoint.
    #[serde(default)]
    held: Vec<[u64; 2]>,
}

impl SummaryAcc {
    /// An accumulator that also breaks the runs down by the values of these keys: `(axis,
    /// key, values)`.
    pub(crate) fn with_keys(keys: Vec<(usize, String, Vec<Level>)>) -> Self {
        Self {
            by_key: keys
                .iter()
                .map(|(_, _, v)| vec![Tally::default(); v.len()])
                .collect(),
            keys,
            ..Self::default()
        }
    }

    /// Adds a row: the rows come in increasing index order (a row at or before the last one
    /// held is refused).
    pub fn add(&mut self, row: &Row) -> Result<(), MergeError> {
        let i = row.index;
        match self.held.last_mut() {
            Some(last) if i < last[1] => return Err(MergeError::Overlap(i, last[1])),
            Some(last) if i == last[1] => last[1] = i + 1,
            _ => self.held.push([i, i + 1]),
        }
        let m = &row.report.metrics;
        let entry = row.avoidable_entry();
        let mut one = Tally {
            runs: 1,
            // A start inside a repulsive circle says nothing of the law's clearance.
            least_clearance_m: (!m.started_in_repulsive)
                .then(|| m.min_clearance_m.iter().copied().reduce(f64::min))
                .flatten(),
            avoidable_entries: u64::from(entry),
            ..Tally::default()
        };
        one.outcomes.add(row.outcome);
        self.all.merge(&one);
        for ((axis, _, values), acc) in self.keys.iter().zip(&mut self.by_key) {
            if let Some(j) = values.iter().position(|v| *v == row.levels[*axis]) {
                acc[j].merge(&one);
            }
        }
        keep_examples(&mut self.examples[row.outcome as usize], &[row.index]);
        if entry {
            keep_examples(&mut self.avoidable_examples, &[row.index]);
        }
        self.o1 += u64::from(row.report.objectives.o1);
        self.o2 += u64::from(row.report.objectives.o2);
        self.started_in_repulsive += u64::from(m.started_in_repulsive);
        self.avoidable_starts += u64::from(row.avoidable.iter().all(|&a| a));
        if let Some(value) = one.least_clearance_m {
            self.lower(&Extreme {
                value,
                run: row.index,
            });
        }
        Ok(())
    }

    /// Keeps `e` if it is the least clearance so far.
    fn lower(&mut self, e: &Extreme) {
        if self.least.as_ref().is_none_or(|l| e.value < l.value) {
            self.least = Some(e.clone());
        }
    }

    /// Adds the runs of `later`, an accumulator of runs that all follow this one's; refused (and
    /// nothing added) when they do not, or when `later` does not hold as many runs as it counts.
    pub fn merge(&mut self, later: &Self) -> Result<(), MergeError> {
        let held: u64 = later.held.iter().map(|[a, b]| b.saturating_sub(*a)).sum();
        let ordered = later
            .held
            .windows(2)
            .all(|w| w[0][0] < w[0][1] && w[0][1] <= w[1][0]);
        if held != later.all.runs || !ordered {
            return Err(MergeError::Inconsistent(later.all.runs, held));
        }
        if let (Some(mine), Some(theirs)) = (self.held.last(), later.held.first())
            && theirs[0] < mine[1]
        {
            return Err(MergeError::Overlap(theirs[0], mine[1]));
        }
        for &[a, b] in &later.held {
            match self.held.last_mut() {
                Some(last) if last[1] == a => last[1] = b,
                _ => self.held.push([a, b]),
            }
        }
        self.all.merge(&later.all);
        for (mine, theirs) in self.examples.iter_mut().zip(&later.examples) {
            keep_examples(mine, theirs);
        }
        self.o1 += later.o1;
        self.o2 += later.o2;
        self.started_in_repulsive += later.started_in_repulsive;
        self.avoidable_starts += later.avoidable_starts;
        keep_examples(&mut self.avoidable_examples, &later.avoidable_examples);
        if let Some(l) = &later.least {
            self.lower(l);
        }
        for (mine, theirs) in self.by_key.iter_mut().zip(&later.by_key) {
            for (a, b) in mine.iter_mut().zip(theirs) {
                a.merge(b);
            }
        }
        Ok(())
    }

    /// The index ranges of the runs held, `[start, end)`, increasing and disjoint.
    pub fn held(&self) -> &[[u64; 2]] {
        &self.held
    }

    /// Runs added so far.
    pub fn completed(&self) -> u64 {
        self.all.runs
    }

    /// The summary of `sweep` from the runs added.
    pub(crate) fn finish(&self, sweep: &super::Sweep) -> Summary {
        let (n, runs) = (self.all.runs, sweep.len());
        let rate = |k: u64| Rate {
            count: k,
            rate: if n > 0 { k as f64 / n as f64 } else { 0.0 },
            wilson95: wilson(k, n, Z95),
        };
        Summary {
            scenario: sweep.name().to_string(),
            mode: sweep.mode().as_str(),
            seed: sweep.seed(),
            keys: sweep.keys().into_iter().map(str::to_string).collect(),
            runs,
            completed: n,
            complete: n == runs,
            outcomes: Outcome::ALL
                .iter()
                .map(|&outcome| ClassSummary {
                    outcome,
                    rate: rate(self.all.outcomes.get(outcome)),
                    examples: self.examples[outcome as usize].clone(),
                })
                .collect(),
            o1: rate(self.o1),
            o2: rate(self.o2),
            started_in_repulsive: self.started_in_repulsive,
            avoidable_starts: self.avoidable_starts,
            avoidable_entries: AvoidableEntries {
                rate: rate(self.all.avoidable_entries),
                examples: self.avoidable_examples.clone(),
            },
            least_clearance_m: self.least.clone(),
            by_key: self
                .keys
                .iter()
                .zip(&self.by_key)
                .map(|((_, key, values), acc)| KeySummary {
                    key: key.clone(),
                    values: values
                        .iter()
                        .zip(acc)
                        .map(|(value, tally)| LevelSummary {
                            value: value.clone(),
                            tally: tally.clone(),
                        })
                        .collect(),
                })
                .collect(),
        }
    }
}
