//! # gvf-py
//!
//! The Python module `gvf._gvf` (imported as `gvf`): the guidance law of `gvf-core` on single
//! states and on NumPy batches (the GIL released, large batches split over the cores), the
//! built-in and formula paths, and the scenarios, runs, reports and MCAP logs of `gvf-sim`, so
//! that Python and the command line share one implementation.
//!
//! Every error a caller can cause becomes a Python exception naming the parameter
//! (`ValueError` for bad values, `TypeError` for wrong types); nothing panics across the FFI.
#![forbid(unsafe_code)]
// pyo3's signatures take arguments by value and `&self` on methods that Python calls.
#![allow(
    clippy::needless_pass_by_value,
    clippy::unused_self,
    clippy::trivially_copy_pass_by_ref
)]
// `__repr__` builders; not hot.
#![allow(clippy::format_push_string)]

use pyo3::prelude::*;

mod arrays;
mod batch;
mod errors;
mod evaluation;
mod figure;
mod guidance;
mod parametric;
mod params;
mod paths;
mod scenario;
mod signals;
mod simulator;
mod sweep;
mod value;

/// The compiled module `gvf._gvf`.
#[pymodule]
#[pyo3(name = "_gvf")]
pub fn gvf_module(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("ScenarioError", m.py().get_type::<errors::ScenarioError>())?;
    m.add_class::<paths::PyPath>()?;
    m.add_class::<paths::PyLine>()?;
    m.add_class::<paths::PyCircle>()?;
    m.add_class::<paths::PyEllipse>()?;
    m.add_class::<paths::PySinusoid>()?;
    m.add_class::<paths::PyExpr>()?;
    m.add_class::<parametric::PyParametric>()?;
    m.add_class::<params::PyTarget>()?;
    m.add_class::<params::PyFrameState>()?;
    m.add_class::<params::PyObstacle>()?;
    m.add_class::<params::PyGains>()?;
    m.add_class::<params::PyBlend>()?;
    m.add_class::<guidance::PyGuidance>()?;
    m.add_class::<evaluation::PyEvaluation>()?;
    m.add_class::<evaluation::PyObstacleEvaluation>()?;
    m.add_class::<scenario::PyScenario>()?;
    m.add_class::<scenario::PyRunResult>()?;
    m.add_class::<scenario::PyVehicleResult>()?;
    m.add_class::<simulator::PySimulator>()?;
    m.add_class::<sweep::PySweep>()?;
    Ok(())
}
