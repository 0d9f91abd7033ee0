//! Parametric paths `p = f(w)` in a scenario (`[path] kind = "parametric"`): the curve, the
//! singularity-free field of `gvf_core::parametric` and its law, validated key by key, and the
//! runner that integrates the virtual coordinate `w` with each vehicle (docs/parametric.md).

mod curve;
mod run;
mod spec;

pub use curve::{CurveShape, MAX_WAYPOINTS, SimCurve};
pub use run::{ParametricReport, ParametricSample, run_parametric};
pub use spec::{CURVE_SAMPLES, CurveName, MAX_STIFFNESS, ParametricLawName, ParametricPath};

pub(crate) use run::curve_polyline;
pub(crate) use spec::check_supported;
