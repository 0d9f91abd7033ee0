//! `gvf._Sweep`, the engine under `gvf.Sweep` (`python/gvf/sweep.py`): a sweep's runs over an
//! index range, the GIL released, interruptible by Ctrl-C, as NumPy columns; and
//! [`interruptible`], which `Scenario.run` uses too.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, mpsc};
use std::time::Duration;

use gvf_sim::sweep::{Cell, Kind, SummaryAcc};
use gvf_sim::{ScenarioError, Sweep};
use numpy::PyArray1;
use pyo3::exceptions::{PyIndexError, PyRuntimeError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use pythonize::Depythonizer;

use crate::errors::scenario_error;

/// How often a waiting call looks for Ctrl-C (and reports progress).
const POLL: Duration = Duration::from_millis(50);

/// Runs `work` on another thread with the GIL released, looking for signals every [`POLL`]:
/// on Ctrl-C (or any exception a signal handler raises) the work is cancelled through its
/// flag, joined, and the exception raised. `tick` is called while waiting.
pub(crate) fn interruptible<T: Send>(
    py: Python<'_>,
    mut tick: impl FnMut() -> PyResult<()>,
    work: impl FnOnce(&AtomicBool) -> T + Send,
) -> PyResult<T> {
    let cancel = AtomicBool::new(false);
    let (tx, rx) = mpsc::channel();
    // `detach` needs a `Send` closure; a locked receiver is shareable.
    let rx = Mutex::new(rx);
    let recv = |timeout: Option<Duration>| {
        let rx = rx.lock().expect("only this thread locks it");
        match timeout {
            Some(t) => rx.recv_timeout(t),
            None => rx.recv().map_err(|_| mpsc::RecvTimeoutError::Disconnected),
        }
    };
    std::thread::scope(|s| {
        let cancel = &cancel;
        s.spawn(move || {
            let _ = tx.send(work(cancel));
        });
        loop {
            match py.detach(|| recv(Some(POLL))) {
                Ok(v) => return Ok(v),
                Err(mpsc::RecvTimeoutError::Disconnected) => {
                    return Err(PyRuntimeError::new_err("the run stopped unexpectedly"));
                }
                Err(mpsc::RecvTimeoutError::Timeout) => {}
            }
            if let Err(e) = py.check_signals().and_then(|()| tick()) {
                cancel.store(true, Ordering::Relaxed);
                // The work sees the flag within a few thousand steps.
                let _ = py.detach(|| recv(None));
                return Err(e);
            }
        }
    })
}

pub(crate) fn pool(threads: Option<usize>) -> PyResult<rayon::ThreadPool> {
    if threads == Some(0) {
        return Err(pyo3::exceptions::PyValueError::new_err(
            "threads: must be at least 1 (None: every core)",
        ));
    }
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| PyRuntimeError::new_err(format!("threads: {e}")))
}

fn kind_name(k: Kind) -> &'static str {
    match k {
        Kind::Float => "float",
        Kind::Int => "int",
        Kind::Bool => "bool",
        Kind::Str => "str",
    }
}

/// A validated sweep (a scenario with a `[sweep]` table); `gvf.Sweep` wraps it.
#[pyclass(name = "_Sweep", module = "gvf", frozen)]
pub(crate) struct PySweep {
    inner: Arc<Sweep>,
    text: String,
}

#[pymethods]
impl PySweep {
    /// Parses a sweep from TOML text (a scenario with a `[sweep]` table); its `base` is found
    /// relative to `base_dir` (the working directory when `None`).
    #[new]
    #[pyo3(signature = (text, base_dir=None))]
    fn new(py: Python<'_>, text: String, base_dir: Option<PathBuf>) -> PyResult<Self> {
        let dir = base_dir.unwrap_or_else(|| PathBuf::from("."));
        let inner = py
            .detach(|| Sweep::from_toml_in(&text, &dir))
            .map_err(|e| scenario_error(&e))?;
        Ok(Self {
            text: inner.text().to_string(),
            inner: Arc::new(inner),
        })
    }

    /// The TOML text of a dict with the structure of the file (`sweep` included).
    #[staticmethod]
    fn dict_to_toml(d: &Bound<'_, PyAny>) -> PyResult<String> {
        if !d.is_instance_of::<PyDict>() {
            return Err(PyTypeError::new_err("d: expected a dict"));
        }
        let value: toml::Table =
            serde_path_to_error::deserialize(&mut Depythonizer::from_object(d)).map_err(|e| {
                let key = e.path().to_string();
                scenario_error(&ScenarioError::new(
                    if key == "." { String::new() } else { key },
                    e.inner().to_string(),
                ))
            })?;
        toml::to_string(&value).map_err(|e| scenario_error(&ScenarioError::new("", e.to_string())))
    }

    /// The TOML text it was made from, its `base` merged in (so that it needs no other file).
    #[getter]
    fn text(&self) -> &str {
        &self.text
    }

    fn __len__(&self) -> usize {
        self.inner.len() as usize
    }

    /// The varied entries' columns: each entry's `name` or its one key.
    #[getter]
    fn keys(&self) -> Vec<String> {
        self.inner.keys().iter().map(|k| (*k).to_string()).collect()
    }

    /// `(name, kind)` of every column, kind one of `float`, `int`, `bool`, `str`.
    #[getter]
    fn columns(&self) -> Vec<(String, &'static str)> {
        self.inner
            .columns()
            .into_iter()
            .map(|c| (c.name, kind_name(c.kind)))
            .collect()
    }

    /// The scenario of run `i` as TOML text.
    fn scenario_toml(&self, i: u64) -> PyResult<String> {
        if i >= self.inner.len() {
            return Err(PyIndexError::new_err(format!(
                "run {i} of a sweep of {}",
                self.inner.len()
            )));
        }
        Ok(self.inner.scenario_toml(i))
    }

    /// Validates every run (the error names the key and the run's values).
    #[pyo3(signature = (threads=None))]
    fn validate(&self, py: Python<'_>, threads: Option<usize>) -> PyResult<()> {
        let pool = pool(threads)?;
        let sweep = &self.inner;
        interruptible(
            py,
            || Ok(()),
            |cancel| pool.install(|| sweep.validate(Some(cancel))),
        )?
        .map(|_| ())
        .map_err(|e| scenario_error(&e))
    }

    /// Runs `start..end`: `(columns, accumulator)`, the columns a dict of 1-D arrays (lists
    /// for text) and the accumulator the JSON of the summary's counts, to merge with
    /// `summary`. `progress(done)` is called about every 50 ms.
    #[pyo3(signature = (start, end, threads=None, progress=None))]
    fn run_range<'py>(
        &self,
        py: Python<'py>,
        start: u64,
        end: u64,
        threads: Option<usize>,
        progress: Option<Bound<'py, PyAny>>,
    ) -> PyResult<(Bound<'py, PyDict>, String)> {
        if start > end || end > self.inner.len() {
            return Err(PyIndexError::new_err(format!(
                "runs {start}..{end} of a sweep of {}",
                self.inner.len()
            )));
        }
        let pool = pool(threads)?;
        let done = AtomicU64::new(0);
        let sweep = &self.inner;
        let tick = || {
            progress.as_ref().map_or(Ok(()), |p| {
                p.call1((done.load(Ordering::Relaxed),)).map(|_| ())
            })
        };
        let (rows, acc) = interruptible(py, tick, |cancel| {
            let mut rows = Vec::with_capacity((end - start) as usize);
            let mut acc = sweep.summary_acc();
            let bump = || {
                done.fetch_add(1, Ordering::Relaxed);
            };
            let r = pool.install(|| {
                sweep.run_range(start..end, Some(cancel), &bump, |chunk| {
                    for row in &chunk {
                        acc.add(row);
                    }
                    rows.extend(chunk.iter().map(gvf_sim::sweep::Row::cells));
                })
            });
            r.map(|_| (rows, acc))
        })?
        .map_err(|e| scenario_error(&e))?;
        let out = PyDict::new(py);
        for (j, c) in self.inner.columns().into_iter().enumerate() {
            let col = rows.iter().map(|r| &r[j]);
            let value: Bound<'py, PyAny> = match c.kind {
                Kind::Float => PyArray1::from_iter(
                    py,
                    col.map(|x| match x {
                        Cell::Float(v) => v.unwrap_or(f64::NAN),
                        _ => f64::NAN,
                    }),
                )
                .into_any(),
                Kind::Int => PyArray1::from_iter(
                    py,
                    col.map(|x| match x {
                        Cell::Int(i) => *i,
                        _ => 0,
                    }),
                )
                .into_any(),
                Kind::Bool => {
                    PyArray1::from_iter(py, col.map(|x| matches!(x, Cell::Bool(true)))).into_any()
                }
                Kind::Str => PyList::new(
                    py,
                    col.map(|x| match x {
                        Cell::Str(s) => s.clone(),
                        other => other.to_csv(),
                    }),
                )?
                .into_any(),
            };
            out.set_item(c.name, value)?;
        }
        let acc =
            serde_json::to_string(&acc).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        Ok((out, acc))
    }

    /// The summary JSON of the accumulators of consecutive ranges, in order.
    fn summary(&self, accumulators: Vec<String>) -> PyResult<String> {
        let mut acc = self.inner.summary_acc();
        for a in &accumulators {
            let part: SummaryAcc = serde_json::from_str(a)
                .map_err(|e| PyRuntimeError::new_err(format!("accumulator: {e}")))?;
            acc.merge(&part);
        }
        serde_json::to_string(&self.inner.summary(&acc))
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))
    }

    /// Pickled as its TOML text.
    fn __reduce__<'py>(&self, py: Python<'py>) -> (Bound<'py, PyAny>, (String,)) {
        (py.get_type::<Self>().into_any(), (self.text.clone(),))
    }
}
