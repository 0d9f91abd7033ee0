//! One row per run, and the one list of its columns (the CSV header, Python's table).

use serde::Serialize;

use super::spec::Level;
use crate::metrics::ObstacleMetrics;
use crate::parametric::ParametricReport;
use crate::record::VehicleReport;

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
    /// Whether the table has a parametric path's columns.
    pub parametric: bool,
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

    /// The type of its column.
    pub fn kind(&self) -> Kind {
        match self {
            Self::Float(_) => Kind::Float,
            Self::Int(_) => Kind::Int,
            Self::Bool(_) => Kind::Bool,
            Self::Str(_) => Kind::Str,
        }
    }
}

impl From<&Level> for Cell {
    fn from(l: &Level) -> Self {
        match l {
            Level::Float(x) => Self::Float(Some(*x)),
            Level::Int(i) => Self::Int(*i),
            Level::Str(s) => Self::Str(s.clone()),
            Level::Bool(b) => Self::Bool(*b),
            Level::Unset => Self::Float(None),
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

/// The report's columns: name, value (whose type is the column's).
const VEHICLE: &[(&str, Get<VehicleReport>)] = &[
    ("stopped", |r| {
        Cell::Str(r.stopped.clone().unwrap_or_default())
    }),
    ("O1", |r| Cell::Bool(r.objectives.o1)),
    ("O2", |r| Cell::Bool(r.objectives.o2)),
    ("final_abs_phi", |r| f(r.metrics.final_abs_phi)),
    ("final_distance_m", |r| f(r.metrics.final_distance_m)),
    ("max_abs_phi_after_convergence", |r| {
        Cell::Float(r.metrics.max_abs_phi_after_convergence)
    }),
    ("convergence_time_s", |r| {
        Cell::Float(r.metrics.convergence_time_s)
    }),
    ("reactive_entries", |r| n(r.metrics.reactive_entries)),
    ("reactive_exits", |r| n(r.metrics.reactive_exits)),
    ("repulsive_entries", |r| n(r.metrics.repulsive_entries)),
    ("started_in_repulsive", |r| {
        Cell::Bool(r.metrics.started_in_repulsive)
    }),
    ("max_abs_turn_rate", |r| f(r.metrics.max_abs_turn_rate)),
    ("control_effort", |r| f(r.metrics.control_effort)),
    ("saturated_fraction", |r| f(r.metrics.saturated_fraction)),
    ("singular_steps", |r| n(r.metrics.singular_steps as i64)),
    ("infeasible_steps", |r| n(r.metrics.infeasible_steps as i64)),
    ("switches", |r| n(r.metrics.switch_times_s.len() as i64)),
    ("law", |r| Cell::Str(r.comparison.law.as_str().to_string())),
    ("cross_track_rms_m", |r| {
        Cell::Float(r.comparison.cross_track_rms_m)
    }),
    ("cross_track_max_m", |r| {
        Cell::Float(r.comparison.cross_track_max_m)
    }),
];

/// A parametric path's number from its part of the report.
type ParametricGet = fn(&ParametricReport) -> f64;

/// A parametric path's columns (after the report's; `NaN` for a run without its part).
const PARAMETRIC: &[(&str, ParametricGet)] = &[
    ("w0", |p| p.w0),
    ("final_w", |p| p.final_w),
    ("max_abs_w_dot", |p| p.max_abs_w_dot),
];

/// An obstacle's cell from its metrics and whether the start was avoidable for it.
type ObstacleGet = fn(&ObstacleMetrics, bool) -> Cell;

/// Each obstacle's columns, named `obstacles[j].NAME`.
const OBSTACLE: &[(&str, ObstacleGet)] = &[
    ("avoidable", |_, a| Cell::Bool(a)),
    ("min_clearance_m", |o, _| f(o.min_clearance_m)),
    ("reactive_entries", |o, _| n(o.reactive_entries)),
    ("reactive_exits", |o, _| n(o.reactive_exits)),
    ("repulsive_entries", |o, _| n(o.repulsive_entries)),
    ("final_region", |o, _| {
        Cell::Str(o.final_region.as_str().to_string())
    }),
    ("time_in_reactive_s", |o, _| f(o.time_in_reactive_s)),
];

/// A column of the table.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Column {
    /// Its name (the CSV header; a key path for a varied value).
    pub name: String,
    /// Its type.
    pub kind: Kind,
}

/// The columns: `index`, one per axis (`axes`: its name and type), `outcome`, the report's,
/// a parametric path's (`parametric`), then each obstacle's.
pub(crate) fn columns(axes: &[(&str, Kind)], n_obstacles: usize, parametric: bool) -> Vec<Column> {
    let col = |name: String, cell: Cell| Column {
        name,
        kind: cell.kind(),
    };
    let (report, obstacle) = (VehicleReport::default(), ObstacleMetrics::default());
    let mut c = vec![col("index".into(), Cell::Int(0))];
    c.extend(axes.iter().map(|&(k, kind)| Column {
        name: k.to_string(),
        kind,
    }));
    c.push(col("outcome".into(), Cell::Str(String::new())));
    c.extend(
        VEHICLE
            .iter()
            .map(|(k, g)| col((*k).to_string(), g(&report))),
    );
    if parametric {
        c.extend(
            PARAMETRIC
                .iter()
                .map(|(k, _)| col((*k).to_string(), Cell::Float(None))),
        );
    }
    for j in 0..n_obstacles {
        c.extend(
            OBSTACLE
                .iter()
                .map(|(k, g)| col(format!("obstacles[{j}].{k}"), g(&obstacle, false))),
        );
    }
    c
}

impl Row {
    /// The cells, in the order of the columns.
    pub fn cells(&self) -> Vec<Cell> {
        let mut c = vec![Cell::Int(self.index as i64)];
        c.extend(self.levels.iter().map(Cell::from));
        c.push(Cell::Str(self.outcome.as_str().to_string()));
        c.extend(VEHICLE.iter().map(|(_, g)| g(&self.report)));
        if self.parametric {
            let p = self.report.parametric.as_ref();
            c.extend(PARAMETRIC.iter().map(|(_, g)| Cell::Float(p.map(g))));
        }
        for (o, &a) in self.report.metrics.obstacles.iter().zip(&self.avoidable) {
            c.extend(OBSTACLE.iter().map(|(_, g)| g(o, a)));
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
