//! One row per run, and the one list of its columns (the CSV header, Python's table).

use serde::Serialize;

use super::spec::Level;
use crate::metrics::ObstacleMetrics;
use crate::run::VehicleReport;

/// What became of a run, the first that applies in this order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Outcome {
    /// The runner stopped the vehicle: a quantity of its state or of the guidance was not
    /// finite (`VehicleReport::stopped` says which, and when).
    Diverged,
    /// Entered a repulsive area (or ended inside one).
    Repulsive,
    /// Ended inside a reactive area (a circling deadlock).
    Circling,
    /// Converged to the path (O1) without entering a repulsive area.
    Converged,
    /// None of the above: still rejoining the path at the end.
    Rejoining,
}

impl Outcome {
    /// Every class, in the order above.
    pub const ALL: [Self; 5] = [
        Self::Diverged,
        Self::Repulsive,
        Self::Circling,
        Self::Converged,
        Self::Rejoining,
    ];

    /// The class as written in the table and the summary (`"converged"`).
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Diverged => "diverged",
            Self::Repulsive => "repulsive",
            Self::Circling => "circling",
            Self::Converged => "converged",
            Self::Rejoining => "rejoining",
        }
    }

    /// The class of a vehicle's report.
    pub fn of(r: &VehicleReport) -> Self {
        let m = &r.metrics;
        if r.stopped.is_some() {
            Self::Diverged
        } else if m.repulsive_entries > 0
            || m.obstacles
                .iter()
                .any(|o| o.final_region == gvf_core::Region::Repulsive)
        {
            Self::Repulsive
        } else if !m.ended_in_reactive.is_empty() {
            Self::Circling
        } else if r.objectives.o1 {
            Self::Converged
        } else {
            Self::Rejoining
        }
    }
}

/// One run's result.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// The run's index in the sweep.
    pub index: u64,
    /// The varied values, one per axis.
    pub levels: Vec<Level>,
    /// Its class.
    pub outcome: Outcome,
    /// The vehicle's report.
    pub report: VehicleReport,
    /// Per obstacle, whether the start was avoidable ([`avoidable`](super::avoidable())).
    pub avoidable: Vec<bool>,
}

/// The type of a column.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `f64` (`NaN` where the report has `null`).
    Float,
    /// Counts and indices.
    Int,
    /// Flags.
    Bool,
    /// Text (outcome, region, string levels).
    Str,
}

/// One cell.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    /// A number; `None` is the report's `null` (empty in CSV).
    Float(Option<f64>),
    /// A count or index.
    Int(i64),
    /// A flag.
    Bool(bool),
    /// Text.
    Str(String),
}

impl Cell {
    /// The CSV text: numbers round-trip exactly (`{:?}`), `null` is empty.
    pub fn to_csv(&self) -> String {
        match self {
            Self::Float(Some(x)) => format!("{x:?}"),
            Self::Float(None) => String::new(),
            Self::Int(i) => i.to_string(),
            Self::Bool(b) => b.to_string(),
            Self::Str(s) => s.clone(),
        }
    }
}

type Get<T> = fn(&T) -> Cell;

fn f(x: f64) -> Cell {
    Cell::Float(Some(x))
}
fn n(x: impl Into<i64>) -> Cell {
    Cell::Int(x.into())
}

/// The report's columns: name, type, value.
const VEHICLE: &[(&str, Kind, Get<VehicleReport>)] = &[
    ("stopped", Kind::Str, |r| {
        Cell::Str(r.stopped.clone().unwrap_or_default())
    }),
    ("O1", Kind::Bool, |r| Cell::Bool(r.objectives.o1)),
    ("O2", Kind::Bool, |r| Cell::Bool(r.objectives.o2)),
    ("final_abs_phi", Kind::Float, |r| f(r.metrics.final_abs_phi)),
    ("final_distance_m", Kind::Float, |r| {
        f(r.metrics.final_distance_m)
    }),
    ("max_abs_phi_after_convergence", Kind::Float, |r| {
        Cell::Float(r.metrics.max_abs_phi_after_convergence)
    }),
    ("convergence_time_s", Kind::Float, |r| {
        Cell::Float(r.metrics.convergence_time_s)
    }),
    ("reactive_entries", Kind::Int, |r| {
        n(r.metrics.reactive_entries)
    }),
    ("reactive_exits", Kind::Int, |r| n(r.metrics.reactive_exits)),
    ("repulsive_entries", Kind::Int, |r| {
        n(r.metrics.repulsive_entries)
    }),
    ("started_in_repulsive", Kind::Bool, |r| {
        Cell::Bool(r.metrics.started_in_repulsive)
    }),
    ("max_abs_turn_rate", Kind::Float, |r| {
        f(r.metrics.max_abs_turn_rate)
    }),
    ("control_effort", Kind::Float, |r| {
        f(r.metrics.control_effort)
    }),
    ("saturated_fraction", Kind::Float, |r| {
        f(r.metrics.saturated_fraction)
    }),
    ("singular_steps", Kind::Int, |r| {
        n(r.metrics.singular_steps as i64)
    }),
    ("infeasible_steps", Kind::Int, |r| {
        n(r.metrics.infeasible_steps as i64)
    }),
    ("switches", Kind::Int, |r| {
        n(r.metrics.switch_times_s.len() as i64)
    }),
];

/// An obstacle's cell from its metrics and whether the start was avoidable for it.
type ObstacleGet = fn(&ObstacleMetrics, bool) -> Cell;

/// Each obstacle's columns, named `obstacles[j].NAME`.
const OBSTACLE: &[(&str, Kind, ObstacleGet)] = &[
    ("avoidable", Kind::Bool, |_, a| Cell::Bool(a)),
    ("min_clearance_m", Kind::Float, |o, _| f(o.min_clearance_m)),
    ("reactive_entries", Kind::Int, |o, _| n(o.reactive_entries)),
    ("reactive_exits", Kind::Int, |o, _| n(o.reactive_exits)),
    (
        "repulsive_entries",
        Kind::Int,
        |o, _| n(o.repulsive_entries),
    ),
    ("final_region", Kind::Str, |o, _| {
        Cell::Str(o.final_region.as_str().to_string())
    }),
    ("time_in_reactive_s", Kind::Float, |o, _| {
        f(o.time_in_reactive_s)
    }),
];

/// A column of the table.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Column {
    /// Its name (the CSV header; a key path for a varied value).
    pub name: String,
    /// Its type.
    pub kind: Kind,
}

fn level_kind(l: &Level) -> Kind {
    match l {
        Level::Float(_) => Kind::Float,
        Level::Int(_) => Kind::Int,
        Level::Str(_) => Kind::Str,
        Level::Bool(_) => Kind::Bool,
    }
}

/// The columns: `index`, one per axis (named by its key), `outcome`, the report's, then each
/// obstacle's. `first` is any level set of the sweep (all share their types).
pub(crate) fn columns(keys: &[&str], first: &[Level], n_obstacles: usize) -> Vec<Column> {
    let col = |name: String, kind| Column { name, kind };
    let mut c = vec![col("index".into(), Kind::Int)];
    c.extend(
        keys.iter()
            .zip(first)
            .map(|(k, l)| col((*k).to_string(), level_kind(l))),
    );
    c.push(col("outcome".into(), Kind::Str));
    c.extend(VEHICLE.iter().map(|(k, t, _)| col((*k).to_string(), *t)));
    for j in 0..n_obstacles {
        c.extend(
            OBSTACLE
                .iter()
                .map(|(k, t, _)| col(format!("obstacles[{j}].{k}"), *t)),
        );
    }
    c
}

impl Row {
    /// The cells, in the order of the columns.
    pub fn cells(&self) -> Vec<Cell> {
        let mut c = vec![Cell::Int(self.index as i64)];
        c.extend(self.levels.iter().map(|l| match l {
            Level::Float(x) => Cell::Float(Some(*x)),
            Level::Int(i) => Cell::Int(*i),
            Level::Str(s) => Cell::Str(s.clone()),
            Level::Bool(b) => Cell::Bool(*b),
        }));
        c.push(Cell::Str(self.outcome.as_str().to_string()));
        c.extend(VEHICLE.iter().map(|(_, _, g)| g(&self.report)));
        for (o, &a) in self.report.metrics.obstacles.iter().zip(&self.avoidable) {
            c.extend(OBSTACLE.iter().map(|(_, _, g)| g(o, a)));
        }
        c
    }

    /// Whether the run entered the repulsive circle of an obstacle from a start avoidable for
    /// it (an *avoidable entry*).
    pub fn avoidable_entry(&self) -> bool {
        self.report
            .metrics
            .obstacles
            .iter()
            .zip(&self.avoidable)
            .any(|(o, &a)| a && o.repulsive_entries > 0)
    }
}
