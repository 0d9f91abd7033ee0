//! Parametric paths `p = f(w)` and the singularity-free guiding vector field of Yao et al.,
//! "Singularity-free guiding vector field for robot navigation", IEEE T-RO 2021: the field in
//! the extended space `(x, y, w)`, whose `w`-component never vanishes, so that the path may
//! cross itself and convergence is global (docs/parametric.md). Behind the cargo feature
//! `parametric`.
//!
//! ```
//! use gvf_core::parametric::{Curve, ParametricGains, ParametricGuidance, ParametricState, Trefoil};
//! use gvf_core::{TargetMotion, Unicycle, Vec2};
//! let trefoil = Trefoil::new(160.0, 80.0, 0.005, 0.0075)?;
//! let gains = ParametricGains::new(0.008, 0.008, 1.0, 0.1)?;
//! let guidance = ParametricGuidance::new(trefoil, TargetMotion::fixed(), gains, 12.0, Vec2::zeros())?;
//! let vehicle = Unicycle::new(12.0, Vec2::zeros())?;
//! let start = Vec2::new(400.0, -300.0);
//! let w0 = guidance.nearest_w(&start, 0.0, guidance.curve().period().unwrap(), 4096);
//! let mut state = ParametricState::new(start, 2.0, w0)?;
//! for k in 0..16_000 {
//!     (state, _) = guidance.step(&vehicle, k as f64 * 0.05, 0.05, &state);
//! }
//! let last = guidance.evaluate(800.0, &state);
//! assert!(last.terms.error.norm() < 0.05 && !last.terms.singular);
//! # Ok::<(), gvf_core::GvfError>(())
//! ```

mod curve;
mod curve3;
mod ellipse;
mod ellipse3;
mod guidance;
mod guidance3;
mod helix;
mod law;
mod law3;
mod lissajous;
mod lissajous3;
pub mod paparazzi;
mod relative;
mod spline;
mod trefoil;

pub use curve::{Curve, CurveEval, Paced, min_speed};
pub use curve3::{Curve3, CurveEval3, min_horizontal_speed};
pub use ellipse::ParametricEllipse;
pub use ellipse3::TiltedEllipse;
pub use guidance::{ParametricEval, ParametricGuidance, ParametricLaw, ParametricState, nearest_w};
pub use guidance3::{ParametricEval3, ParametricGuidance3, ParametricState3, nearest_w3};
pub use helix::Helix;
pub use law::{ParametricGains, ParametricTerms, parametric_law};
pub use law3::{ParametricGains3, ParametricTerms3, parametric_law_3d};
pub use lissajous::Lissajous;
pub use lissajous3::Lissajous3;
pub use spline::CubicSpline;
pub use trefoil::Trefoil;

use crate::math::{Real, lit};

/// The common period `2π q / ω_a` of two frequencies with `ω_b / ω_a = p / q` (`p, q ≤ 16`, to
/// a relative `10⁻⁹`), or `None` when the ratio is not such a fraction.
fn rational_period<T: Real>(w_a: T, w_b: T) -> Option<T> {
    common_period(w_a, &[w_b])
}

/// The common period `2π q / ω_a` of `ω_a` and every `ω_b` of `others`, each ratio
/// `ω_b / ω_a = p_b / q` with `q ≤ 16` (to a relative `10⁻⁹`), or `None`.
fn common_period<T: Real>(w_a: T, others: &[T]) -> Option<T> {
    for q in 1..=16u32 {
        let qt: T = lit(f64::from(q));
        let whole = others.iter().all(|&w_b| {
            let ratio = (w_b / w_a).abs();
            let p = (ratio * qt).round();
            p > T::zero() && (ratio * qt - p).abs() <= lit::<T>(1e-9) * ratio * qt
        });
        if whole {
            return Some(T::two_pi() * qt / w_a.abs());
        }
    }
    None
}
