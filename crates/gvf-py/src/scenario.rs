//! `gvf.Scenario`, `gvf.RunResult` and `gvf.VehicleResult`: the scenarios, runs, reports and
//! logs of `gvf-sim`, exactly as the command line produces them.

use std::path::PathBuf;
use std::sync::Arc;

use gvf_sim::{RunResult, Scenario, ScenarioFile};
use numpy::PyArray1;
use pyo3::exceptions::{
    PyFileNotFoundError, PyIndexError, PyIsADirectoryError, PyKeyError, PyOSError, PyTypeError,
};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyInt, PyList, PyString};
use pythonize::Depythonizer;

use crate::errors::{scenario_error, type_error, value_error};
use crate::guidance::PyGuidance;

fn json_loads<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}

fn to_json<T: serde::Serialize>(v: &T) -> PyResult<String> {
    serde_json::to_string(v).map_err(|e| value_error("report", e))
}

/// Calls `gvf._tables.<function>(obj)` (the pandas and xarray views, written in Python).
fn tables<'py>(
    py: Python<'py>,
    function: &str,
    obj: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    py.import("gvf._tables")?.call_method1(function, (obj,))
}

/// A validated scenario (the TOML schema of `scenarios/README.md`), ready to run.
#[pyclass(name = "Scenario", module = "gvf", frozen)]
pub(crate) struct PyScenario {
    inner: Arc<Scenario>,
}

impl PyScenario {
    /// The validated scenario.
    pub(crate) fn arc(&self) -> Arc<Scenario> {
        Arc::clone(&self.inner)
    }
}

fn from_path(py: Python<'_>, path: PathBuf) -> PyResult<PyScenario> {
    if path.is_dir() {
        return Err(PyIsADirectoryError::new_err(format!(
            "{}: is a directory, not a scenario file",
            path.display()
        )));
    }
    if !path.is_file() {
        return Err(PyFileNotFoundError::new_err(format!(
            "{}: no such scenario file",
            path.display()
        )));
    }
    let s = py
        .detach(|| Scenario::from_path(&path))
        .map_err(|e| scenario_error(&e))?;
    Ok(PyScenario { inner: Arc::new(s) })
}

#[pymethods]
impl PyScenario {
    /// Reads a scenario: `source` is a path (str or `os.PathLike`) of an existing TOML file,
    /// or else TOML text. Errors are `gvf.ScenarioError` (a `ValueError`) naming the key.
    #[staticmethod]
    fn from_toml(py: Python<'_>, source: &Bound<'_, PyAny>) -> PyResult<Self> {
        if let Ok(text) = source.cast::<PyString>() {
            let text = text.to_cow()?;
            let text: &str = &text;
            let as_path = PathBuf::from(text);
            if !text.is_empty() && !text.contains('\n') && (as_path.is_file() || as_path.is_dir()) {
                return from_path(py, as_path);
            }
            if !text.contains('\n') && !text.contains('=') && !text.trim().is_empty() {
                return Err(PyFileNotFoundError::new_err(format!(
                    "{text}: no such scenario file (nor TOML text)"
                )));
            }
            let s = Scenario::from_toml(text).map_err(|e| scenario_error(&e))?;
            return Ok(Self { inner: Arc::new(s) });
        }
        from_path(py, path_arg(source, "source", "a path or TOML text (str)")?)
    }

    /// A scenario from a dict with the structure of the TOML file (as `to_dict` returns it).
    /// Errors name the key (`obstacles[1].repulsive_radius: ...`).
    #[staticmethod]
    fn from_dict(py: Python<'_>, d: &Bound<'_, PyAny>) -> PyResult<Self> {
        if !d.is_instance_of::<PyDict>() {
            return Err(type_error("d", "a dict", d));
        }
        let plain = plain(d)?;
        let file: ScenarioFile = gvf_sim::error::deserialize_named(
            &mut Depythonizer::from_object(&plain),
            ToString::to_string,
        )
        .map_err(|e| scenario_error(&e))?;
        let s = py
            .detach(|| Scenario::from_spec(file))
            .map_err(|e| scenario_error(&e))?;
        Ok(Self { inner: Arc::new(s) })
    }

    /// The scenario as a dict (the structure of the TOML file, defaults filled in).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_loads(py, &to_json(self.inner.spec())?)
    }

    /// Its name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }
    /// Its description.
    #[getter]
    fn description(&self) -> String {
        self.inner.description().to_string()
    }
    /// Validation warnings (e.g. overlapping reactive areas).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.inner.warnings().to_vec()
    }
    /// The TOML text it came from (for a dict, its TOML rendering).
    #[getter]
    fn source(&self) -> String {
        self.inner.source.clone()
    }
    /// The vehicles' names, in order.
    #[getter]
    fn vehicle_names(&self) -> Vec<String> {
        self.inner
            .vehicles()
            .iter()
            .map(|v| v.name.clone())
            .collect()
    }
    /// The obstacles' names, in order (`O1`, `O2`, ... when unnamed).
    #[getter]
    fn obstacle_names(&self) -> Vec<String> {
        self.inner.obstacle_names().to_vec()
    }

    /// The path's zero level set in the world frame at time `t` (s): a list of `(N, 2)`
    /// arrays (m), closed curves repeating their first point, drawn over the scenario's view
    /// box as the CLI's plot and the MCAP scene draw it.
    #[pyo3(signature = (t = 0.0))]
    fn path_polylines<'py>(&self, py: Python<'py>, t: f64) -> PyResult<Bound<'py, PyList>> {
        let t = crate::errors::finite("t", t)?;
        let lines = gvf_sim::draw::path_polylines(&self.inner);
        let world = gvf_sim::draw::path_polylines_at(&self.inner, &lines, t);
        let arrays = world.iter().map(|l| crate::figure::polyline(py, l));
        PyList::new(py, arrays.collect::<PyResult<Vec<_>>>()?)
    }

    /// The guidance law of one vehicle (by index or name), for `course_rate(s)`.
    #[pyo3(signature = (vehicle = None))]
    fn guidance(&self, py: Python<'_>, vehicle: Option<&Bound<'_, PyAny>>) -> PyResult<PyGuidance> {
        let i = vehicle.map_or(Ok(0), |v| vehicle_index(&self.inner, v))?;
        PyGuidance::from_scenario(py, &self.inner, i)
    }

    /// Runs every vehicle in closed loop (the GIL released) and returns the logged signals
    /// and the report, the same as `gvf-cli run`.
    ///
    /// `signals=False` keeps the report only (O(1) memory per vehicle; the result then has
    /// no signals and no log). The vehicles run in parallel on a pool of `threads` threads
    /// (default: rayon's global pool, one thread per core); the result does not depend on it.
    #[pyo3(signature = (*, signals = true, threads = None))]
    fn run(
        &self,
        py: Python<'_>,
        signals: bool,
        threads: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyRunResult> {
        let threads = crate::errors::threads(threads)?;
        let pool = threads
            .map(|n| crate::sweep::pool(Some(n), u64::MAX))
            .transpose()?;
        let s = &self.inner;
        // Ctrl-C cancels the run (through its flag) and raises KeyboardInterrupt.
        let result = crate::sweep::interruptible(
            py,
            || Ok(()),
            |cancel| {
                let options = gvf_sim::run::RunOptions {
                    signals,
                    cancel: Some(cancel),
                };
                let run = || gvf_sim::run::run_with(s, options);
                match &pool {
                    None => run(),
                    Some(pool) => pool.install(run),
                }
            },
        )?;
        // Cancelled only by a signal, which raised above.
        let result = result.ok_or_else(|| PyOSError::new_err("the run was cancelled"))?;
        PyRunResult::new(py, Arc::clone(&self.inner), result, signals)
    }

    fn __repr__(&self) -> String {
        let plural = |n: usize, what: &str| format!("{n} {what}{}", if n == 1 { "" } else { "s" });
        format!(
            "<gvf.Scenario {:?}: {}, {}>",
            self.inner.name(),
            plural(self.inner.vehicles().len(), "vehicle"),
            plural(self.inner.obstacles().len(), "obstacle")
        )
    }
    /// Equal when they describe the same scenario (the same values, whatever the comments or
    /// the layout of their TOML).
    fn __eq__(&self, other: &Self) -> bool {
        self.inner.spec() == other.inner.spec()
    }
    /// Pickled as its TOML text (`from_toml` rebuilds it).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        Ok((
            py.get_type::<Self>().getattr("from_toml")?,
            (self.inner.source.clone(),),
        ))
    }
}

/// The deepest nesting of dicts and lists a scenario or sweep dict may have (a scenario file
/// nests five levels at most): deeper, or a dict or list that contains itself, is refused
/// before anything recurses into it.
pub(crate) const MAX_DEPTH: usize = 32;

/// `o` with every NumPy value made a plain Python one (arrays as lists, scalars as `int`,
/// `float` or `bool`), so that a dict built with NumPy deserialises like one built by hand; a
/// tree at most [`MAX_DEPTH`] deep (`ScenarioError` naming the key where it goes deeper).
pub(crate) fn plain<'py>(o: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    plain_at(o, &mut Vec::new())
}

/// [`plain`] of `o` found at `key` (the dict keys and list indices from the top).
fn plain_at<'py>(o: &Bound<'py, PyAny>, key: &mut Vec<String>) -> PyResult<Bound<'py, PyAny>> {
    let py = o.py();
    let nested = o.is_instance_of::<PyDict>()
        || o.is_instance_of::<PyList>()
        || o.is_instance_of::<pyo3::types::PyTuple>();
    if nested && key.len() >= MAX_DEPTH {
        let e = gvf_sim::ScenarioError::new(
            key.concat(),
            format!("nested deeper than {MAX_DEPTH} levels (a dict or list that contains itself?)"),
        );
        return Err(scenario_error(&e));
    }
    if let Ok(d) = o.cast::<PyDict>() {
        let out = PyDict::new(py);
        for (k, v) in d.iter() {
            let dot = if key.is_empty() { "" } else { "." };
            key.push(format!("{dot}{}", k.str()?));
            out.set_item(k, plain_at(&v, key)?)?;
            key.pop();
        }
        return Ok(out.into_any());
    }
    if nested {
        let mut items = Vec::new();
        for (i, v) in o.try_iter()?.enumerate() {
            key.push(format!("[{i}]"));
            items.push(plain_at(&v?, key)?);
            key.pop();
        }
        return Ok(PyList::new(py, items)?.into_any());
    }
    // An array or a NumPy scalar (`numpy.generic`): `tolist()` gives lists or a plain scalar.
    let numpy = py.import("numpy")?;
    if o.is_instance(&numpy.getattr("ndarray")?)? || o.is_instance(&numpy.getattr("generic")?)? {
        return plain_at(&o.call_method0("tolist")?, key);
    }
    Ok(o.clone())
}

/// A path (str or `os.PathLike`; bytes are not one here).
fn path_arg(o: &Bound<'_, PyAny>, name: &str, what: &str) -> PyResult<PathBuf> {
    if o.is_instance_of::<PyBytes>() {
        return Err(type_error(name, what, o));
    }
    o.extract().map_err(|_| type_error(name, what, o))
}

pub(crate) fn vehicle_index(s: &Scenario, v: &Bound<'_, PyAny>) -> PyResult<usize> {
    let n = s.vehicles().len();
    if let Ok(name) = v.cast::<PyString>() {
        let name = name.to_cow()?;
        let name: &str = &name;
        return s
            .vehicles()
            .iter()
            .position(|x| x.name == name)
            .ok_or_else(|| PyKeyError::new_err(format!("vehicle: no vehicle named {name:?}")));
    }
    if v.is_instance_of::<PyInt>() {
        let i: i64 = v.extract()?;
        let j = if i < 0 { i + n as i64 } else { i };
        return usize::try_from(j).ok().filter(|&j| j < n).ok_or_else(|| {
            PyIndexError::new_err(format!("vehicle: index {i} out of range ({n} vehicles)"))
        });
    }
    Err(PyTypeError::new_err(
        "vehicle: expected an index (int) or a name (str)",
    ))
}

/// One vehicle's run: its name, its logged signals and its part of the report.
#[pyclass(name = "VehicleResult", module = "gvf", frozen)]
pub(crate) struct PyVehicleResult {
    name: String,
    signals: Py<PyDict>,
    samples: usize,
    report_json: String,
}

#[pymethods]
impl PyVehicleResult {
    /// The vehicle's name.
    #[getter]
    fn name(&self) -> String {
        self.name.clone()
    }
    /// Every logged signal as a 1-D NumPy array, one entry per sample: the fields of the log's
    /// sample row (`t`, `x`, `y`, `psi`, `rate`, ..., `m_pd_x`, `m_pd_y`, the flags) and per
    /// obstacle `phi_o[O1]`, `region[O1]` (`"safe"`, `"reactive"`, `"repulsive"`), `s_p[O1]`,
    /// `r_od[O1]`, `sign[O1]`, `center_x[O1]`, `center_y[O1]`; for a parametric path also
    /// `w`, `w_dot`, `point_x`, `point_y` (the curve point `g(w)`) and `chi_w`.
    #[getter]
    fn signals(&self, py: Python<'_>) -> Py<PyDict> {
        self.signals.clone_ref(py)
    }
    /// This vehicle's part of the report (`objectives`, `metrics`).
    #[getter]
    fn report<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_loads(py, &self.report_json)
    }
    /// The signals as a `pandas.DataFrame`, one row per sample (needs pandas).
    fn to_pandas<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        tables(slf.py(), "vehicle_frame", slf.as_any())
    }
    /// `signals[key]`.
    fn __getitem__<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Bound<'py, PyAny>> {
        self.signals
            .bind(py)
            .get_item(key)?
            .ok_or_else(|| PyKeyError::new_err(format!("no signal {key:?}")))
    }
    fn __repr__(&self) -> String {
        format!(
            "VehicleResult(name={:?}, samples={})",
            self.name, self.samples
        )
    }
}

/// A parametric run's columns beside the sample row's (one entry per sample): `w`, `w_dot`,
/// the curve point `point_x`, `point_y` (`g(w)` in the world frame, m) and `chi_w`.
fn parametric_signals(
    py: Python<'_>,
    signals: &Bound<'_, PyDict>,
    rows: &[gvf_sim::parametric::ParametricSample],
) -> PyResult<()> {
    type Get = fn(&gvf_sim::parametric::ParametricSample) -> f64;
    let columns: [(&str, Get); 5] = [
        ("w", |r| r.w),
        ("w_dot", |r| r.w_dot),
        ("point_x", |r| r.point.x),
        ("point_y", |r| r.point.y),
        ("chi_w", |r| r.chi_w),
    ];
    for (name, get) in columns {
        let values: Vec<f64> = rows.iter().map(get).collect();
        signals.set_item(name, PyArray1::from_vec(py, values))?;
    }
    Ok(())
}

/// The result of `Scenario.run()`.
#[pyclass(name = "RunResult", module = "gvf", frozen)]
pub(crate) struct PyRunResult {
    scenario: Arc<Scenario>,
    result: Arc<RunResult>,
    vehicles: Vec<Py<PyVehicleResult>>,
    target: Py<PyDict>,
    report_json: String,
    /// Whether the signals were kept (`run(signals=False)` keeps the report only).
    signals: bool,
}

impl PyRunResult {
    fn has_signals(&self) -> PyResult<()> {
        if self.signals {
            Ok(())
        } else {
            Err(pyo3::exceptions::PyValueError::new_err(
                "signals: this run kept the report only (run(signals=False)), so it has no log",
            ))
        }
    }

    pub(crate) fn new(
        py: Python<'_>,
        scenario: Arc<Scenario>,
        result: RunResult,
        kept: bool,
    ) -> PyResult<Self> {
        let names = scenario.obstacle_names();
        let mut vehicles = Vec::with_capacity(result.vehicles.len());
        for (v, rep) in result.vehicles.iter().zip(&result.report.vehicles) {
            let signals = crate::signals::signals(py, &v.samples, names)?;
            if scenario.parametric().is_some() {
                parametric_signals(py, &signals, &v.parametric)?;
            }
            vehicles.push(Py::new(
                py,
                PyVehicleResult {
                    name: v.name.clone(),
                    signals: signals.unbind(),
                    samples: v.samples.len(),
                    report_json: to_json(rep)?,
                },
            )?);
        }
        let target = PyDict::new(py);
        target.set_item("t", PyArray1::from_slice(py, &result.target.t))?;
        target.set_item("x", PyArray1::from_slice(py, &result.target.x))?;
        target.set_item("y", PyArray1::from_slice(py, &result.target.y))?;
        target.set_item("heading", PyArray1::from_slice(py, &result.target.heading))?;
        let report_json =
            serde_json::to_string_pretty(&result.report).map_err(|e| value_error("report", e))?;
        Ok(Self {
            scenario,
            result: Arc::new(result),
            vehicles,
            target: target.unbind(),
            report_json,
            signals: kept,
        })
    }
}

#[pymethods]
impl PyRunResult {
    /// The report as a dict: the same as the JSON of `gvf-cli run --report`.
    #[getter]
    fn report<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_loads(py, &self.report_json)
    }
    /// The report as JSON text, exactly as `gvf-cli run --report` writes it.
    #[getter]
    fn report_json(&self) -> String {
        self.report_json.clone()
    }
    /// The report as people read it (what the CLI prints).
    #[getter]
    fn report_text(&self) -> String {
        self.result.report.to_text()
    }
    /// Whether every vehicle met the paper's objectives O1 and O2.
    #[getter]
    fn objectives_met(&self) -> bool {
        self.result.report.all_objectives_met()
    }
    /// Per vehicle, in scenario order.
    #[getter]
    fn vehicles<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.vehicles.iter().map(|v| v.clone_ref(py)))
    }
    /// The target frame at the sample times: arrays `t`, `x`, `y`, `heading`.
    #[getter]
    fn target(&self, py: Python<'_>) -> Py<PyDict> {
        self.target.clone_ref(py)
    }
    /// The scenario that was run.
    #[getter]
    fn scenario(&self) -> PyScenario {
        PyScenario {
            inner: Arc::clone(&self.scenario),
        }
    }
    /// Every vehicle's signals as one `pandas.DataFrame` in long format: a `vehicle` column,
    /// then one column per signal (needs pandas).
    fn to_pandas<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        tables(slf.py(), "run_frame", slf.as_any())
    }
    /// Every signal as an `xarray.Dataset` with dimensions `vehicle`, `t` and, for the
    /// per-obstacle signals, `obstacle`; the target frame as `target_x` ... (needs xarray).
    fn to_xarray<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        tables(slf.py(), "run_dataset", slf.as_any())
    }
    /// The report as a `pandas.DataFrame`, one row per vehicle: `o1`, `o2` and every metric,
    /// the per-obstacle ones as `metric[obstacle]` (needs pandas).
    fn report_to_pandas<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        tables(slf.py(), "report_frame", slf.as_any())
    }
    /// The figure of the run as data (what `gvf-cli run --plot` draws and `gvf.plot` draws
    /// with matplotlib): a dict of the title, the instants, the path at each instant, the
    /// target's marks and track, per vehicle its track and φ series, per obstacle its circles,
    /// and the box that holds them.
    fn figure<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let f = gvf_sim::figure::Figure::new(&self.scenario, &self.result);
        crate::figure::to_dict(py, &f)
    }
    /// A vehicle by name (or index).
    fn __getitem__(&self, py: Python<'_>, key: &Bound<'_, PyAny>) -> PyResult<Py<PyVehicleResult>> {
        let i = vehicle_index(&self.scenario, key)?;
        Ok(self.vehicles[i].clone_ref(py))
    }
    fn __len__(&self) -> usize {
        self.vehicles.len()
    }
    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(self.vehicles(py)?.try_iter()?.into_any())
    }
    /// Writes the Foxglove MCAP log to `path` (atomically), byte for byte what `gvf-cli run`
    /// writes; returns its size in bytes.
    fn write_mcap(&self, py: Python<'_>, path: &Bound<'_, PyAny>) -> PyResult<u64> {
        let path = path_arg(path, "path", "a str or os.PathLike")?;
        self.has_signals()?;
        let (s, r) = (Arc::clone(&self.scenario), Arc::clone(&self.result));
        py.detach(|| gvf_sim::log::write_mcap(&s, &r, &path))
            .map_err(PyOSError::new_err)
    }
    /// The MCAP log as bytes.
    fn mcap_bytes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        self.has_signals()?;
        let (s, r) = (Arc::clone(&self.scenario), Arc::clone(&self.result));
        let bytes = py
            .detach(|| gvf_sim::log::mcap_bytes(&s, &r))
            .map_err(|e| PyOSError::new_err(format!("building the log: {e}")))?;
        Ok(PyBytes::new(py, &bytes))
    }
    fn __repr__(&self) -> String {
        format!(
            "RunResult(scenario={:?}, vehicles={:?})",
            self.scenario.name(),
            self.result
                .vehicles
                .iter()
                .map(|v| v.name.as_str())
                .collect::<Vec<_>>()
        )
    }
}
