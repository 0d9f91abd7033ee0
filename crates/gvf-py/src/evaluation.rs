//! `gvf.Evaluation` and `gvf.ObstacleEvaluation`: everything one evaluation of the law computed.

use gvf_core::{Evaluation, ObstacleEval};
use pyo3::prelude::*;

use crate::params::tuple;

/// One obstacle's part of an evaluation.
#[pyclass(name = "ObstacleEvaluation", module = "gvf", frozen, get_all)]
#[derive(Clone)]
pub(crate) struct PyObstacleEvaluation {
    /// `φ_o = ‖η − c‖² − R1²`, m².
    phi_o: f64,
    /// `"safe"`, `"reactive"` or `"repulsive"`.
    region: &'static str,
    /// `S_p,i`: 1 when safe, 0 inside the repulsive circle.
    s_p: f64,
    /// `r_od,i`, rad/s (0 when safe).
    r_od: f64,
    /// The circulation sign `s_i` used, ±1.
    sign: f64,
    /// The avoidance field `m_od,i` (zero when safe).
    m_od: (f64, f64),
}

#[pymethods]
impl PyObstacleEvaluation {
    fn __repr__(&self) -> String {
        format!(
            "ObstacleEvaluation(phi_o={:?}, region={:?}, s_p={:?}, r_od={:?}, sign={:?})",
            self.phi_o, self.region, self.s_p, self.r_od, self.sign
        )
    }
}

/// `gvf.Evaluation`: the fields of `gvf_sim::evaluation_fields!` (a muncher, so that
/// `#[pyclass]` sees each kind's concrete type), then the obstacles' parts.
macro_rules! py_evaluation {
    (@ [$($acc:tt)*]) => {
        /// Everything one evaluation of the composite law computed.
        #[pyclass(name = "Evaluation", module = "gvf", frozen, get_all)]
        #[allow(clippy::struct_excessive_bools)] // the core's flags, one attribute each for Python
        pub(crate) struct PyEvaluation {
            $($acc)*
            /// The law evaluated beyond the magnitudes `f64` honours (the position, or an
            /// obstacle, beyond `Real::MAX_LENGTH` (10⁵¹ m) from the target frame's origin, or an
            /// intermediate that overflowed): the numbers are the law's beyond its stated
            /// precision, the rate 0 where an intermediate overflowed. Not a column of the
            /// log, whose rows are the fields above.
            out_of_range: bool,
            /// Per obstacle, in order.
            obstacles: Vec<PyObstacleEvaluation>,
        }
    };
    (@ [$($acc:tt)*] $(#[$meta:meta])* $name:ident: real = |$e:ident| $get:expr,
        $unit:literal, $doc:literal; $($rest:tt)*) => {
        py_evaluation!(@ [$($acc)* #[doc = $doc] $name: f64,] $($rest)*);
    };
    (@ [$($acc:tt)*] $(#[$meta:meta])* $name:ident: index = |$e:ident| $get:expr,
        $unit:literal, $doc:literal; $($rest:tt)*) => {
        py_evaluation!(@ [$($acc)* #[doc = $doc] $name: Option<usize>,] $($rest)*);
    };
    (@ [$($acc:tt)*] $(#[$meta:meta])* $name:ident: vector = |$e:ident| $get:expr,
        $unit:literal, $doc:literal; $($rest:tt)*) => {
        py_evaluation!(@ [$($acc)* #[doc = $doc] $name: (f64, f64),] $($rest)*);
    };
    (@ [$($acc:tt)*] $(#[$meta:meta])* $name:ident: flag = |$e:ident| $get:expr,
        $unit:literal, $doc:literal; $($rest:tt)*) => {
        py_evaluation!(@ [$($acc)* #[doc = $doc] $name: bool,] $($rest)*);
    };
    ($($entries:tt)*) => { py_evaluation!(@ [] $($entries)*); };
}
gvf_sim::evaluation_fields!(py_evaluation);

#[pymethods]
impl PyEvaluation {
    fn __repr__(&self) -> String {
        format!(
            "Evaluation(rate={:?}, r_pd={:?}, r_od={:?}, dominant={}, w_p={:?}, phi={:?}, singular={}, infeasible={}, saturated={})",
            self.rate,
            self.r_pd,
            self.r_od,
            self.dominant.map_or("None".to_string(), |d| d.to_string()),
            self.w_p,
            self.phi,
            if self.singular { "True" } else { "False" },
            if self.infeasible { "True" } else { "False" },
            if self.saturated { "True" } else { "False" }
        )
    }
}

macro_rules! py_evaluation_new {
    ($($(#[$meta:meta])* $name:ident: $kind:ident = |$e:ident| $get:expr, $unit:literal, $doc:literal;)*) => {
        pub(crate) fn evaluation(ev: &Evaluation<f64>, out: &[ObstacleEval<f64>]) -> PyEvaluation {
            PyEvaluation {
                $($name: py_evaluation_new!(@$kind (|$e: &Evaluation<f64>| $get)(ev)),)*
                out_of_range: ev.flags.out_of_range,
                obstacles: out.iter().map(obstacle_evaluation).collect(),
            }
        }
    };
    (@vector $v:expr) => { tuple(&$v) };
    (@$kind:ident $v:expr) => { $v };
}
gvf_sim::evaluation_fields!(py_evaluation_new);

fn obstacle_evaluation(o: &ObstacleEval<f64>) -> PyObstacleEvaluation {
    PyObstacleEvaluation {
        phi_o: o.phi_o,
        region: o.region.as_str(),
        s_p: o.s_p,
        r_od: o.r_od,
        sign: o.sign,
        m_od: tuple(&o.m_od),
    }
}

#[cfg(test)]
mod tests {
    use gvf_sim::sample::EVALUATION_FIELDS;

    /// `(name, return type, docstring)` of each property of class `class` in the stub, the
    /// docstring's lines joined by spaces.
    fn stub_properties(stub: &str, class: &str) -> Vec<(String, String, String)> {
        let body = stub
            .split(&format!("\nclass {class}:\n"))
            .nth(1)
            .expect("the class is in the stub");
        let body = body.split("\nclass ").next().unwrap_or(body);
        body.split("    @property\n    def ")
            .skip(1)
            .map(|prop| {
                let (sig, doc) = prop.split_once(":\n").expect("a property body");
                let (name, ty) = sig.split_once("(self) -> ").expect("a property signature");
                let doc = doc.split("\"\"\"").nth(1).expect("a docstring");
                let doc = doc.split_whitespace().collect::<Vec<_>>().join(" ");
                (name.to_string(), ty.to_string(), doc)
            })
            .collect()
    }

    /// `gvf.Evaluation` in `_gvf.pyi`: the table's fields in its order, each with its kind's
    /// Python type and its doc (the stub's ``code`` for the table's `code`), then `out_of_range`
    /// and `obstacles`.
    #[test]
    fn the_stub_declares_the_evaluation_fields() {
        let stub = include_str!("../python/gvf/_gvf.pyi");
        let props = stub_properties(stub, "Evaluation");
        let expected: Vec<(String, String, String)> = EVALUATION_FIELDS
            .iter()
            .map(|f| {
                let ty = match f.kind {
                    "real" => "float",
                    "index" => "Optional[int]",
                    "vector" => "_Vec2",
                    "flag" => "bool",
                    other => panic!("no Python type for kind {other}"),
                };
                (f.name.to_string(), ty.to_string(), f.doc.replace('`', "``"))
            })
            .collect();
        let names: Vec<(&str, &str)> = props[expected.len()..]
            .iter()
            .map(|p| (p.0.as_str(), p.1.as_str()))
            .collect();
        assert_eq!(props[..expected.len()], expected);
        // Then the attributes that are not columns of the log.
        assert_eq!(
            names,
            [
                ("out_of_range", "bool"),
                ("obstacles", "List[ObstacleEvaluation]")
            ]
        );
    }
}
