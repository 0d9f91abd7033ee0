//! `RunResult.figure()`: the figure model of `gvf-sim` (what `gvf-cli run --plot` draws) as
//! dicts and NumPy arrays, which `gvf.plot` draws with matplotlib.

use gvf_sim::contour::Polyline;
use gvf_sim::figure::{Figure, Point};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::to_array;

/// A dict of `key => value` pairs, each value converted by PyO3.
macro_rules! dict {
    ($py:expr, $($k:literal => $v:expr),* $(,)?) => {{
        let d = PyDict::new($py);
        $(d.set_item($k, $v)?;)*
        d
    }};
}

/// Points as an `(N, 2)` array, m.
fn points(py: Python<'_>, pts: impl ExactSizeIterator<Item = Point>) -> PyResult<Bound<'_, PyAny>> {
    let n = pts.len();
    Ok(to_array(py, pts.flat_map(|(x, y)| [x, y]).collect(), &[n, 2])?.into_any())
}

/// A polyline's points as an `(N, 2)` array, m.
pub(crate) fn polyline<'py>(py: Python<'py>, l: &Polyline) -> PyResult<Bound<'py, PyAny>> {
    points(py, l.points.iter().map(|&[x, y]| (x, y)))
}

/// The figure of a run, with the keys and values `RunResult.figure` documents.
pub(crate) fn to_dict<'py>(py: Python<'py>, f: &Figure) -> PyResult<Bound<'py, PyDict>> {
    let xy = |pts: &[Point]| points(py, pts.iter().copied());
    let mut paths = Vec::with_capacity(f.paths.len());
    for set in &f.paths {
        paths.push(
            set.iter()
                .map(|l| polyline(py, l))
                .collect::<PyResult<Vec<_>>>()?,
        );
    }
    let mut vehicles = Vec::with_capacity(f.vehicles.len());
    for (i, v) in f.vehicles.iter().enumerate() {
        let inside: Vec<_> = v
            .inside
            .iter()
            .map(|s| (s.t0, s.t1, s.region.as_str()))
            .collect();
        vehicles.push(dict!(py,
            "name" => &v.name,
            "colour" => gvf_sim::figure::vehicle_colour(i),
            "xy" => xy(&v.xy)?,
            "t" => PyArray1::from_slice(py, &v.t),
            "phi" => PyArray1::from_slice(py, &v.phi),
            "distance" => PyArray1::from_slice(py, &v.distance),
            "convergence_time" => v.convergence_time,
            "inside" => inside,
            "switches" => xy(&v.switches)?,
            "o1" => v.o1,
            "o2" => v.o2,
        ));
    }
    let mut obstacles = Vec::with_capacity(f.obstacles.len());
    for o in &f.obstacles {
        obstacles.push(dict!(py,
            "name" => &o.name,
            "moving" => o.moving,
            "centres" => xy(&o.centres)?,
            "reactive" => o.reactive,
            "repulsive" => o.repulsive,
        ));
    }
    Ok(dict!(py,
        "title" => &f.title,
        "subtitle" => &f.subtitle,
        "instants" => &f.instants,
        "target_moves" => f.target_moves,
        "paths" => paths,
        "target_marks" => xy(&f.target_marks)?,
        "target_track" => xy(&f.target_track)?,
        "vehicles" => vehicles,
        "obstacles" => obstacles,
        "tolerance" => f.tolerance,
        "duration" => f.duration,
        "bounds" => f.bounds.get(),
    ))
}
