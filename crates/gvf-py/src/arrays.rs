//! NumPy inputs: conversion with errors that name the argument, broadcasting, finiteness.

use std::borrow::Cow;

use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{
    AllowTypeChange, IntoPyArray, PyArrayDyn, PyArrayLikeDyn, PyArrayMethods, PyReadonlyArrayDyn,
};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyString};

/// `obj` as a read-only `float64` array (numbers, sequences and arrays of any real dtype).
/// Strings, `None` and other objects are a `TypeError` naming `name`.
pub(crate) fn float_array<'py>(
    name: &str,
    obj: &Bound<'py, PyAny>,
) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    let type_error = |why: String| {
        PyTypeError::new_err(format!(
            "{name}: expected a real number or an array of real numbers, {why}"
        ))
    };
    if obj.is_instance_of::<PyString>() || obj.is_instance_of::<PyBytes>() || obj.is_none() {
        return Err(type_error(format!("got {}", obj.get_type().name()?)));
    }
    if let Ok(kind) = obj
        .getattr("dtype")
        .and_then(|d| d.getattr("kind"))
        .and_then(|k| k.extract::<String>())
    {
        if !matches!(kind.as_str(), "f" | "i" | "u" | "b") {
            return Err(type_error(format!("got an array of dtype kind {kind:?}")));
        }
    } else if obj.is_instance_of::<pyo3::types::PyComplex>() {
        return Err(type_error("got complex".to_string()));
    }
    match obj.extract::<PyArrayLikeDyn<'py, f64, AllowTypeChange>>() {
        Ok(a) => Ok(a.readonly()),
        Err(e) => Err(type_error(format!(
            "got {} ({})",
            obj.get_type().name()?,
            e.value(obj.py())
        ))),
    }
}

/// The broadcast shape of `shapes` (NumPy's rules); the error names the arguments.
pub(crate) fn broadcast_shape(names: &[&str], shapes: &[&[usize]]) -> PyResult<Vec<usize>> {
    let ndim = shapes.iter().map(|s| s.len()).max().unwrap_or(0);
    let mut out = vec![1usize; ndim];
    for s in shapes {
        for (k, &d) in s.iter().rev().enumerate() {
            let slot = &mut out[ndim - 1 - k];
            if *slot == 1 {
                *slot = d;
            } else if d != 1 && d != *slot {
                let listed: Vec<String> = names
                    .iter()
                    .zip(shapes)
                    .map(|(n, s)| format!("{n} {s:?}"))
                    .collect();
                return Err(PyValueError::new_err(format!(
                    "{}: shapes do not broadcast together ({})",
                    names.join(", "),
                    listed.join(", ")
                )));
            }
        }
    }
    Ok(out)
}

/// The values of `a` for every element of `shape` in C order, or a single value when `a` has
/// one element (then index 0 serves every element). Borrowed when no copy is needed.
pub(crate) fn broadcast_data<'a>(
    a: &'a PyReadonlyArrayDyn<'_, f64>,
    shape: &[usize],
) -> Cow<'a, [f64]> {
    let view = a.as_array();
    if view.len() == 1 {
        return Cow::Owned(vec![view.iter().copied().next().unwrap_or(f64::NAN)]);
    }
    if view.shape() == shape {
        if let Ok(s) = a.as_slice() {
            return Cow::Borrowed(s);
        }
        return Cow::Owned(view.iter().copied().collect());
    }
    match view.broadcast(IxDyn(shape)) {
        Some(b) => Cow::Owned(b.iter().copied().collect()),
        // `broadcast_shape` was checked first; keep a total function anyway.
        None => Cow::Owned(vec![f64::NAN; shape.iter().product()]),
    }
}

/// `ValueError` naming `name` and the index of its first non-finite element, if any.
pub(crate) fn check_finite(name: &str, data: &[f64], shape: &[usize]) -> PyResult<()> {
    let Some(flat) = data.iter().position(|v| !v.is_finite()) else {
        return Ok(());
    };
    if data.len() == 1 {
        return Err(PyValueError::new_err(format!(
            "{name}: must be a finite number, got {}",
            data[0]
        )));
    }
    let mut idx = vec![0usize; shape.len()];
    let mut rest = flat;
    for (k, &d) in shape.iter().enumerate().rev() {
        idx[k] = rest % d.max(1);
        rest /= d.max(1);
    }
    Err(PyValueError::new_err(format!(
        "{name}: must be finite, got {} at index {idx:?}",
        data[flat]
    )))
}

/// Element `i` of broadcast data.
#[inline]
pub(crate) fn at(data: &[f64], i: usize) -> f64 {
    if data.len() == 1 { data[0] } else { data[i] }
}

/// A `Vec` as an array of `shape` (its length is the product of `shape`).
pub(crate) fn to_array<'py, T: numpy::Element>(
    py: Python<'py>,
    data: Vec<T>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
    let a = ArrayD::from_shape_vec(IxDyn(shape), data)
        .map_err(|e| PyValueError::new_err(format!("internal shape error: {e}")))?;
    Ok(a.into_pyarray(py))
}
