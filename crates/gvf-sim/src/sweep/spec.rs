//! The `[sweep]` table of a scenario file (every key is documented in `scenarios/README.md`,
//! "Sweeps") and the axes built from it.

use rand::Rng as _;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use toml_edit::DocumentMut;

use super::key::KeyPath;
use super::table::{Cell, Kind};
use crate::ScenarioError;
use crate::error::ensure;

/// Most runs one sweep may have.
pub const MAX_RUNS: u64 = 100_000_000;

/// `mode = "grid" | "random"`.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// The Cartesian product of every axis (the last one varies fastest).
    #[default]
    Grid,
    /// `samples` independent draws of the start and of the `uniform` keys, draw `s` from
    /// stream `s` of a ChaCha8 generator seeded with `seed`, so that a run's values do not
    /// depend on how the runs are split; each draw is run for every combination of the keys
    /// with a list or a range of values (the variants, as a grid): run `i` is draw `i / V`
    /// with variant `i % V`, `V` the number of variants.
    Random,
}

impl Mode {
    /// The mode as written (`"grid"`).
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Grid => "grid",
            Self::Random => "random",
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SweepSpec {
    #[serde(default)]
    pub(crate) mode: Mode,
    pub(crate) samples: Option<u64>,
    pub(crate) seed: Option<u64>,
    pub(crate) start: Option<StartSpec>,
    #[serde(default)]
    pub(crate) vary: Vec<VarySpec>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct StartSpec {
    x: Option<Vec<f64>>,
    y: Option<Vec<f64>>,
    heading: Option<HeadingSpec>,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum HeadingSpec {
    List(Vec<f64>),
    Word(String),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct VarySpec {
    key: Option<String>,
    keys: Option<Vec<String>>,
    name: Option<String>,
    values: Option<Vec<toml::Value>>,
    range: Option<Vec<f64>>,
    uniform: Option<Vec<f64>>,
}

/// One value a run gives a key.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Level {
    /// A number.
    Float(f64),
    /// A whole number.
    Int(i64),
    /// Text (`"ccw"`).
    Str(String),
    /// A boolean.
    Bool(bool),
    /// `{ unset = true }`: the key removed (its default, or none where it is optional).
    Unset,
}

impl Level {
    pub(crate) fn to_toml(&self) -> toml_edit::Value {
        match self {
            Self::Float(x) => (*x).into(),
            Self::Int(i) => (*i).into(),
            Self::Str(s) => s.as_str().into(),
            Self::Bool(b) => (*b).into(),
            Self::Unset => unreachable!("an unset key is removed, not set"),
        }
    }
}

impl std::fmt::Display for Level {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Float(x) => write!(f, "{x:?}"),
            Self::Int(i) => write!(f, "{i}"),
            Self::Str(s) => write!(f, "{s:?}"),
            Self::Bool(b) => write!(f, "{b}"),
            Self::Unset => write!(f, "unset"),
        }
    }
}

/// How an axis takes its values.
#[derive(Clone, Debug)]
pub(crate) enum Values {
    /// A list (grid: each in turn; random: one picked uniformly).
    List(Vec<Level>),
    /// `n` evenly spaced numbers from `lo` to `hi` (both included).
    Range { lo: f64, hi: f64, n: u64 },
    /// Uniform in `[lo, hi)` (random only).
    Uniform { lo: f64, hi: f64 },
}

/// One varied entry: one or more keys given the same value.
#[derive(Clone, Debug)]
pub(crate) struct Axis {
    /// The column's name: `name`, or the one key as written.
    pub(crate) name: String,
    /// Every key it sets, wildcards expanded.
    pub(crate) keys: Vec<KeyPath>,
    pub(crate) values: Values,
    /// Drawn with the start in a random sweep (rather than crossed with every draw).
    pub(crate) drawn: bool,
}

impl Axis {
    /// Number of grid points (`None` for a continuous axis).
    pub(crate) fn len(&self) -> Option<u64> {
        match &self.values {
            Values::List(v) => Some(v.len() as u64),
            Values::Range { n, .. } => Some(*n),
            Values::Uniform { .. } => None,
        }
    }

    /// Grid point `j`.
    pub(crate) fn at(&self, j: u64) -> Level {
        match &self.values {
            Values::List(v) => v[j as usize].clone(),
            // The ends exactly `lo` and `hi`.
            Values::Range { lo, hi, n } => Level::Float(match j {
                0 => *lo,
                j if j + 1 == *n => *hi,
                j => lo + (hi - lo) * j as f64 / (n - 1) as f64,
            }),
            Values::Uniform { .. } => unreachable!("grid sweeps have no uniform axes"),
        }
    }

    /// The type of its column (an unset key is a number's `null`).
    pub(crate) fn kind(&self) -> Kind {
        match &self.values {
            Values::List(v) => v
                .iter()
                .find(|l| **l != Level::Unset)
                .map_or(Kind::Float, |l| Cell::from(l).kind()),
            _ => Kind::Float,
        }
    }

    /// A random draw.
    pub(crate) fn draw(&self, rng: &mut ChaCha8Rng) -> Level {
        match &self.values {
            Values::Uniform { lo, hi } => Level::Float(lo + (hi - lo) * rng.random::<f64>()),
            _ => self.at(rng.random_range(0..self.len().expect("finite axis"))),
        }
    }
}

impl VarySpec {
    /// The column's name and every key the entry sets (wildcards expanded in `doc`).
    fn keys(&self, pre: &str, doc: &DocumentMut) -> Result<(String, Vec<KeyPath>), ScenarioError> {
        let written: Vec<(String, &str)> = match (&self.key, &self.keys) {
            (Some(k), None) => vec![(format!("{pre}.key"), k.as_str())],
            (None, Some(ks)) => {
                ensure(!ks.is_empty(), format!("{pre}.keys"), "must not be empty")?;
                ks.iter()
                    .enumerate()
                    .map(|(j, k)| (format!("{pre}.keys[{j}]"), k.as_str()))
                    .collect()
            }
            _ => {
                return Err(ScenarioError::new(
                    pre,
                    "give exactly one of key = \"...\" and keys = [...]",
                ));
            }
        };
        let name = match (&self.name, written.as_slice()) {
            (Some(n), _) => {
                ensure(!n.is_empty(), format!("{pre}.name"), "must not be empty")?;
                n.clone()
            }
            (None, [(_, k)]) => (*k).to_string(),
            (None, _) => {
                return Err(ScenarioError::new(
                    format!("{pre}.name"),
                    "required with more than one key (the table's column is named by it)",
                ));
            }
        };
        let mut keys = Vec::new();
        for (at, k) in written {
            let path = KeyPath::parse(k).map_err(|m| ScenarioError::new(&at, m))?;
            keys.extend(
                path.expand(doc)
                    .map_err(|m| ScenarioError::new(&at, format!("{k}: {m}")))?,
            );
        }
        Ok((name, keys))
    }
}

fn finite_all(key: &str, v: &[f64]) -> Result<(), ScenarioError> {
    ensure(
        v.iter().all(|x| x.is_finite()),
        key,
        "must hold finite numbers",
    )
}

/// `lo < hi`.
fn ordered(key: &str, lo: f64, hi: f64) -> Result<(), ScenarioError> {
    ensure(
        lo < hi,
        key,
        format!("empty range: lo = {lo} must be less than hi = {hi}"),
    )
}

fn range(key: &str, v: &[f64]) -> Result<Values, ScenarioError> {
    finite_all(key, v)?;
    let &[lo, hi, n] = v else {
        return Err(ScenarioError::new(key, "must be [lo, hi, n]"));
    };
    ensure(
        n.fract() == 0.0 && n >= 1.0,
        key,
        format!("n = {n} must be a whole number >= 1"),
    )?;
    if n > 1.0 {
        ordered(key, lo, hi)?;
    }
    Ok(Values::Range {
        lo,
        hi,
        n: n as u64,
    })
}

fn uniform(key: &str, v: &[f64], mode: Mode) -> Result<Values, ScenarioError> {
    finite_all(key, v)?;
    ensure(
        mode == Mode::Random,
        key,
        "uniform draws need mode = \"random\"",
    )?;
    let &[lo, hi] = v else {
        return Err(ScenarioError::new(key, "must be [lo, hi]"));
    };
    ordered(key, lo, hi)?;
    Ok(Values::Uniform { lo, hi })
}

fn level(key: &str, v: &toml::Value) -> Result<Level, ScenarioError> {
    Ok(match v {
        toml::Value::Float(x) if x.is_finite() => Level::Float(*x),
        toml::Value::Integer(i) => Level::Int(*i),
        toml::Value::String(s) => Level::Str(s.clone()),
        toml::Value::Boolean(b) => Level::Bool(*b),
        toml::Value::Table(t)
            if t.len() == 1 && t.get("unset") == Some(&toml::Value::Boolean(true)) =>
        {
            Level::Unset
        }
        _ => {
            return Err(ScenarioError::new(
                key,
                format!("{v} is not a finite number, a string, a boolean or {{ unset = true }}"),
            ));
        }
    })
}

/// The levels of a list share one type (whole numbers among numbers become numbers); an unset
/// key stands only among numbers (its cell is a number's `null`).
fn one_type(key: &str, mut v: Vec<Level>) -> Result<Vec<Level>, ScenarioError> {
    let unset = v.contains(&Level::Unset);
    let numbers = |l: &Level| matches!(l, Level::Float(_) | Level::Int(_) | Level::Unset);
    ensure(
        !unset || v.iter().all(numbers),
        key,
        "{ unset = true } stands only among numbers (a text or boolean key is given its default by writing it)",
    )?;
    if unset || v.iter().any(|l| matches!(l, Level::Float(_))) {
        for l in &mut v {
            if let Level::Int(i) = l {
                *l = Level::Float(*i as f64);
            }
        }
    }
    let set: Vec<&Level> = v.iter().filter(|l| **l != Level::Unset).collect();
    let same = set
        .windows(2)
        .all(|w| std::mem::discriminant(w[0]) == std::mem::discriminant(w[1]));
    ensure(
        same,
        key,
        "must all be numbers, all strings or all booleans",
    )?;
    Ok(v)
}

impl StartSpec {
    /// The axes of the start: x, y, heading of the swept vehicle (key prefix `vehicle`), each
    /// one given; in a random sweep every one is drawn.
    fn axes(&self, vehicle: &str, mode: Mode) -> Result<Vec<Axis>, ScenarioError> {
        let random = mode == Mode::Random;
        let start = |key: String, values: Values| {
            let path = KeyPath::parse(&key).expect("a well-formed start key");
            Axis {
                name: key,
                keys: vec![path],
                values,
                drawn: random,
            }
        };
        let mut axes = Vec::new();
        for (axis, v, at) in [("x", &self.x, 0), ("y", &self.y, 1)] {
            if let Some(v) = v {
                // Grid `[lo, hi, n]`, random `[lo, hi]`.
                let key = format!("sweep.start.{axis}");
                let values = match mode {
                    Mode::Grid => range(&key, v)?,
                    Mode::Random => uniform(&key, v, mode)?,
                };
                axes.push(start(format!("{vehicle}.position[{at}]"), values));
            }
        }
        if let Some(values) = self.headings(random)? {
            axes.push(start(format!("{vehicle}.heading"), values));
        }
        Ok(axes)
    }

    /// The start headings, rad: a list, or `"uniform"` on `[-π, π)` in a random sweep.
    fn headings(&self, random: bool) -> Result<Option<Values>, ScenarioError> {
        let key = "sweep.start.heading";
        Ok(match &self.heading {
            None => None,
            Some(HeadingSpec::List(h)) => {
                finite_all(key, h)?;
                ensure(!h.is_empty(), key, "must not be empty")?;
                Some(Values::List(h.iter().map(|&x| Level::Float(x)).collect()))
            }
            Some(HeadingSpec::Word(w)) if w == "uniform" => {
                ensure(random, key, "\"uniform\" needs mode = \"random\"")?;
                Some(Values::Uniform {
                    lo: -std::f64::consts::PI,
                    hi: std::f64::consts::PI,
                })
            }
            Some(HeadingSpec::Word(w)) => {
                return Err(ScenarioError::new(
                    key,
                    format!("{w:?}: give a list of headings (rad) or \"uniform\""),
                ));
            }
        })
    }
}

impl VarySpec {
    /// The entry's values (key prefix `pre`): a list of one type, a grid range or, in a random
    /// sweep, a uniform draw.
    fn values(&self, pre: &str, mode: Mode) -> Result<Values, ScenarioError> {
        Ok(match (&self.values, &self.range, &self.uniform) {
            (Some(list), None, None) => {
                let key = format!("{pre}.values");
                ensure(!list.is_empty(), &key, "must not be empty")?;
                Values::List(one_type(
                    &key,
                    list.iter()
                        .map(|x| level(&key, x))
                        .collect::<Result<_, _>>()?,
                )?)
            }
            (None, Some(r), None) => range(&format!("{pre}.range"), r)?,
            (None, None, Some(u)) => uniform(&format!("{pre}.uniform"), u, mode)?,
            _ => {
                return Err(ScenarioError::new(
                    pre,
                    "give exactly one of values = [...], range = [lo, hi, n], uniform = [lo, hi]",
                ));
            }
        })
    }
}

impl SweepSpec {
    /// The axes, in order: start x, y, heading, then `vary` as written. `vehicle` is the key
    /// prefix of the swept vehicle (`vehicles[0]`); `doc` is the scenario (for the wildcards).
    pub(crate) fn axes(
        &self,
        vehicle: &str,
        doc: &DocumentMut,
    ) -> Result<Vec<Axis>, ScenarioError> {
        let mut axes: Vec<Axis> = Vec::new();
        let mut push = |axis: Axis| -> Result<(), ScenarioError> {
            for (j, k) in axis.keys.iter().enumerate() {
                let before = axes.iter().flat_map(|a| &a.keys).chain(&axis.keys[..j]);
                let twice = before.into_iter().any(|o| o == k);
                ensure(!twice, "sweep", format!("{} is varied twice", k.as_str()))?;
            }
            axes.push(axis);
            Ok(())
        };
        if let Some(s) = &self.start {
            for axis in s.axes(vehicle, self.mode)? {
                push(axis)?;
            }
        }
        for (i, v) in self.vary.iter().enumerate() {
            let pre = format!("sweep.vary[{i}]");
            let (name, keys) = v.keys(&pre, doc)?;
            let values = v.values(&pre, self.mode)?;
            let drawn = matches!(values, Values::Uniform { .. });
            push(Axis {
                name,
                keys,
                values,
                drawn,
            })
            .map_err(|e| ScenarioError::new(format!("{pre}.key"), e.message))?;
        }
        ensure(
            !axes.is_empty(),
            "sweep",
            "varies nothing: add [sweep.start] or [[sweep.vary]]",
        )?;
        ensure(
            axes.iter().all(|a| a.name != "index"),
            "sweep.vary",
            "\"index\" is the table's first column; name the entry otherwise",
        )?;
        Ok(axes)
    }

    /// The number of runs and of variants (the grid of the axes that are not drawn).
    pub(crate) fn runs(&self, axes: &[Axis]) -> Result<(u64, u64), ScenarioError> {
        let too_many = || ScenarioError::new("sweep", format!("more than {MAX_RUNS} runs"));
        let mut variants: u64 = 1;
        for a in axes.iter().filter(|a| !a.drawn) {
            variants = variants
                .checked_mul(a.len().expect("crossed axes are finite"))
                .filter(|&n| n <= MAX_RUNS)
                .ok_or_else(too_many)?;
        }
        let samples = match self.mode {
            Mode::Grid => {
                let given = [("samples", self.samples), ("seed", self.seed)];
                for (k, v) in given {
                    ensure(
                        v.is_none(),
                        format!("sweep.{k}"),
                        "only for mode = \"random\" (a grid runs every combination)",
                    )?;
                }
                1
            }
            Mode::Random => match self.samples {
                None => {
                    return Err(ScenarioError::new(
                        "sweep.samples",
                        "required for mode = \"random\"",
                    ));
                }
                Some(0) => return Err(ScenarioError::new("sweep.samples", "must be at least 1")),
                Some(n) if n > MAX_RUNS => {
                    return Err(ScenarioError::new(
                        "sweep.samples",
                        format!("at most {MAX_RUNS}"),
                    ));
                }
                Some(n) => n,
            },
        };
        let runs = samples
            .checked_mul(variants)
            .filter(|&n| n <= MAX_RUNS)
            .ok_or_else(too_many)?;
        Ok((runs, variants))
    }
}
