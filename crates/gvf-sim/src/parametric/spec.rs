//! `[path] kind = "parametric"`: the keys, checked one by one, and the curve and law they
//! build.

use gvf_core::parametric::{
    CubicSpline, Curve, Lissajous, ParametricEllipse, ParametricGains, ParametricGuidance,
    ParametricLaw, Trefoil, nearest_w, paparazzi::Paparazzi,
};
use gvf_core::{GvfError, TargetMotion, Vec2};
use gvf_expr::ExprCurve;
use serde::{Deserialize, Serialize};

use super::curve::{CurveShape, MAX_WAYPOINTS, SimCurve};
use crate::error::{ScenarioError, ensure, positive};
use crate::path::{PathSpec, check_path_keys};
use crate::scenario::{ScenarioFile, VehicleSpec};

/// Samples of `w` over `w_range` at which the curve is checked (finite, regular, the stiffness
/// of `w`) and a vehicle's start is searched (the nearest curve point).
pub const CURVE_SAMPLES: u32 = 8192;

/// The largest `λ dt` of the fastest mode of `w` that a scenario accepts: classical RK4 is
/// stable on the negative real axis up to `λ dt ≈ 2.785`; 2.5 leaves a margin for the
/// coupling with the heading.
pub const MAX_STIFFNESS: f64 = 2.5;

/// `curve = "trefoil" | "lissajous" | "ellipse" | "spline"`.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum CurveName {
    /// `(R + r cos ω₂w) [cos ω₁w, sin ω₁w]`: keys `radii = [R, r]`, `frequencies = [ω₁, ω₂]`.
    Trefoil,
    /// `[a_x cos(ω_x w + δ_x), a_y cos(ω_y w + δ_y)]`: keys `amplitudes`, `frequencies`,
    /// `phases`.
    Lissajous,
    /// `[a cos w, b sin w]`: key `semi_axes = [a, b]`.
    Ellipse,
    /// The closed C² cubic through `waypoints` (3 to 64), segment `i` on `w ∈ [i, i + 1)`.
    Spline,
}

impl CurveName {
    /// The name as written in a scenario.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Trefoil => "trefoil",
            Self::Lissajous => "lissajous",
            Self::Ellipse => "ellipse",
            Self::Spline => "spline",
        }
    }
}

/// `law = "exact" | "paparazzi"`.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum ParametricLawName {
    /// The paper's law with the field's exact Jacobian (the default).
    #[default]
    Exact,
    /// Paparazzi's `gvf_parametric` 2-D law as its code computes it.
    Paparazzi,
}

impl ParametricLawName {
    /// The name as written in a scenario.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Paparazzi => "paparazzi",
        }
    }
}

/// A validated parametric path: the curve a vehicle's `w` runs along, the law and its gains.
#[derive(Clone, Debug, PartialEq)]
pub struct ParametricPath {
    /// The curve as a function of the vehicle's `w`: `f(β w)` for the exact law,
    /// `f(β s w)` for Paparazzi's (whose `w` always grows), placed in the target frame.
    curve: SimCurve,
    law: ParametricLawName,
    paparazzi: Option<Paparazzi<f64>>,
    gains: ParametricGains<f64>,
    /// The direction of the exact field on [`curve`](Self::curve).
    direction: i8,
    range: [f64; 2],
}

/// The key of the formula (`path.x` or `path.y`) or of the built-in curve.
fn curve_key(p: &PathSpec, y: bool) -> &'static str {
    match (p.curve, y) {
        (Some(_), _) => "path.curve",
        (None, false) => "path.x",
        (None, true) => "path.y",
    }
}

/// A core error about one of the curve's keys.
fn core(key: &str) -> impl Fn(GvfError) -> ScenarioError + '_ {
    move |e| ScenarioError::new(key, e.problem())
}

/// The formula curve `x(w)`, `y(w)` of `[path]`.
fn formula_of(p: &PathSpec) -> Result<CurveShape, ScenarioError> {
    let need = |k: &str| ScenarioError::new(format!("path.{k}"), "required for a formula curve");
    ensure(
        p.x.is_some() || p.y.is_some(),
        "path.curve",
        "required for kind = \"parametric\" (or the formulas x and y)",
    )?;
    let x = p.x.as_deref().ok_or_else(|| need("x"))?;
    let y = p.y.as_deref().ok_or_else(|| need("y"))?;
    let params = p.params.clone().unwrap_or_default();
    ExprCurve::with_parameters(x, y, params.clone())
        .map_err(|e| match e {
            gvf_expr::ExprError::InvalidParameter { name, reason } => {
                ScenarioError::new(format!("path.params.{name}"), reason)
            }
            other => {
                // Which formula: the one that does not parse alone.
                let key = if ExprCurve::with_parameters(x, "0", params.clone()).is_err() {
                    "path.x"
                } else {
                    "path.y"
                };
                ScenarioError::new(key, other.to_string())
            }
        })
        .map(CurveShape::Formula)
}

/// The built-in curve or the formula of `[path]`.
fn shape_of(p: &PathSpec) -> Result<CurveShape, ScenarioError> {
    let need = |k: &str, what: &str| {
        ScenarioError::new(format!("path.{k}"), format!("required for {what}"))
    };
    let Some(name) = p.curve else {
        return formula_of(p);
    };
    let what = format!("curve = \"{}\"", name.as_str());
    let own: &[&str] = match name {
        CurveName::Trefoil => &["radii", "frequencies"],
        CurveName::Lissajous => &["amplitudes", "frequencies", "phases"],
        CurveName::Ellipse => &["semi_axes"],
        CurveName::Spline => &["waypoints"],
    };
    let given = [
        ("radii", p.radii.is_some()),
        ("frequencies", p.frequencies.is_some()),
        ("amplitudes", p.amplitudes.is_some()),
        ("phases", p.phases.is_some()),
        ("semi_axes", p.semi_axes.is_some()),
        ("waypoints", p.waypoints.is_some()),
        ("x", p.x.is_some()),
        ("y", p.y.is_some()),
        ("params", p.params.is_some()),
    ];
    for (k, g) in given {
        ensure(
            !g || own.contains(&k),
            format!("path.{k}"),
            format!("not a key of {what} (its keys: {})", own.join(", ")),
        )?;
    }
    Ok(match name {
        CurveName::Trefoil => {
            let [r0, r1] = p.radii.ok_or_else(|| need("radii", &what))?;
            let [w1, w2] = p.frequencies.ok_or_else(|| need("frequencies", &what))?;
            positive("path.radii", r0)?;
            ensure(
                (0.0..r0).contains(&r1),
                "path.radii",
                "must be [R, r] with 0 <= r < R (the trefoil's radius stays positive)",
            )?;
            positive("path.frequencies", w1)?;
            CurveShape::Trefoil(Trefoil::new(r0, r1, w1, w2).map_err(core("path.frequencies"))?)
        }
        CurveName::Lissajous => {
            let [ax, ay] = p.amplitudes.ok_or_else(|| need("amplitudes", &what))?;
            let [wx, wy] = p.frequencies.ok_or_else(|| need("frequencies", &what))?;
            let phases = p.phases.unwrap_or([0.0, 0.0]);
            positive("path.amplitudes", ax.min(ay))?;
            positive("path.frequencies", wx.min(wy))?;
            CurveShape::Lissajous(
                Lissajous::new(Vec2::new(ax, ay), Vec2::new(wx, wy), phases.into())
                    .map_err(core("path.phases"))?,
            )
        }
        CurveName::Ellipse => {
            let [a, b] = p.semi_axes.ok_or_else(|| need("semi_axes", &what))?;
            positive("path.semi_axes", a.min(b))?;
            CurveShape::Ellipse(ParametricEllipse::new(a, b).map_err(core("path.semi_axes"))?)
        }
        CurveName::Spline => {
            let pts = p
                .waypoints
                .as_ref()
                .ok_or_else(|| need("waypoints", &what))?;
            ensure(
                (3..=MAX_WAYPOINTS).contains(&pts.len()),
                "path.waypoints",
                format!("needs 3 to {MAX_WAYPOINTS} waypoints, got {}", pts.len()),
            )?;
            let pts: Vec<Vec2<f64>> = pts.iter().map(|&w| w.into()).collect();
            let spline = CubicSpline::new(&pts).map_err(|e| match e {
                GvfError::NotRegular(_) => ScenarioError::new(
                    "path.waypoints",
                    "two consecutive waypoints (the last and the first included) are equal",
                ),
                e => ScenarioError::new("path.waypoints", e.problem()),
            })?;
            CurveShape::Spline(Box::new(spline))
        }
    })
}

/// Samples `curve` over `range`: `f`, `f′`, `f″` finite and `f′ ≠ 0` (relative to its largest
/// value) at every sample, or an error naming the key.
fn sample(p: &PathSpec, curve: &SimCurve, range: [f64; 2]) -> Result<(), ScenarioError> {
    let n = CURVE_SAMPLES;
    let (mut min_speed, mut max_speed) = (f64::INFINITY, 0.0_f64);
    let mut slowest = range[0];
    for i in 0..=n {
        let w = range[0] + (range[1] - range[0]) * f64::from(i) / f64::from(n);
        // The shape's own coordinates name the formula (a rotation mixes them).
        let raw = curve.shape().eval(curve.pace() * w);
        for (what, v) in [
            ("value", raw.point),
            ("first derivative", raw.tangent),
            ("second derivative", raw.second),
        ] {
            for (axis, c) in [(false, v.x), (true, v.y)] {
                ensure(
                    c.is_finite() && c.abs() <= crate::error::MAX_MAGNITUDE,
                    curve_key(p, axis),
                    format!("the curve's {what} is not finite at w = {w}"),
                )?;
            }
        }
        let v = curve.eval(w).tangent.norm();
        if v < min_speed {
            (min_speed, slowest) = (v, w);
        }
        max_speed = max_speed.max(v);
    }
    ensure(
        min_speed > 1e-6 * max_speed,
        if p.curve == Some(CurveName::Lissajous) {
            "path.phases"
        } else {
            curve_key(p, false)
        },
        format!(
            "the curve is not regular: f'(w) vanishes near w = {slowest} (the field needs f' != 0)"
        ),
    )
}

impl ParametricPath {
    /// The parametric path of `[path]` (`kind = "parametric"`) with the heading gain `k_p2`
    /// (1/s, `[gains]`); its numbers are checked by the scenario (finite, not too large).
    pub fn from_spec(p: &PathSpec, k_p2: f64) -> Result<Self, ScenarioError> {
        check_path_keys(p)?;
        ensure(
            p.direction == 1 || p.direction == -1,
            "path.direction",
            "must be 1 or -1",
        )?;
        let shape = shape_of(p)?;
        let law = p.law.unwrap_or_default();
        let beta = positive("path.beta", p.beta.unwrap_or(1.0))?;
        let s = f64::from(p.direction);
        let k =
            p.k.ok_or_else(|| ScenarioError::new("path.k", "required for kind = \"parametric\""))?;
        positive("path.k", k[0].min(k[1]))?;
        let delta = p.delta.unwrap_or(0.1);
        ensure(
            delta > 0.0 && delta < 1.0,
            "path.delta",
            "must be between 0 and 1 (exclusive)",
        )?;
        let gains = ParametricGains::new(k[0], k[1], k_p2, delta)
            .map_err(|e| ScenarioError::core("gains", e))?;
        let (pace, paparazzi, direction) = match law {
            ParametricLawName::Exact => {
                ensure(
                    p.l.is_none(),
                    "path.l",
                    "only for law = \"paparazzi\" (the exact field does not depend on L)",
                )?;
                (beta, None, p.direction)
            }
            ParametricLawName::Paparazzi => {
                let l = positive("path.l", p.l.unwrap_or(0.1))?;
                let pp = Paparazzi::new(l, beta, s).map_err(core("path.l"))?;
                // Its `w` always grows: `f(β s w)` travelled forward.
                (beta * s, Some(pp), 1)
            }
        };
        let curve = SimCurve::new(shape, pace, p.offset.into(), p.rotation);
        ensure(p.rotation.is_finite(), "path.rotation", "must be finite")?;
        let range = match (p.w_range, curve.period()) {
            (Some([a, b]), _) => {
                ensure(a < b, "path.w_range", "must be [from, to] with from < to")?;
                [a, b]
            }
            (None, Some(period)) => [0.0, period],
            (None, None) => {
                return Err(ScenarioError::new(
                    "path.w_range",
                    "required for a curve without a known period (a formula, or frequencies whose ratio is not p/q with p, q <= 16)",
                ));
            }
        };
        let path = Self {
            curve,
            law,
            paparazzi,
            gains,
            direction,
            range,
        };
        sample(p, &path.curve, range)?;
        Ok(path)
    }

    /// The curve `w ↦ f` the vehicles' `w` runs along (target frame, m).
    pub fn curve(&self) -> &SimCurve {
        &self.curve
    }
    /// The law flown.
    pub fn law(&self) -> ParametricLawName {
        self.law
    }
    /// The gains.
    pub fn gains(&self) -> &ParametricGains<f64> {
        &self.gains
    }
    /// `[w_from, w_to]`: where the curve is drawn and a start is searched.
    pub fn range(&self) -> [f64; 2] {
        self.range
    }
    /// Whether the curve is closed with `range` one period (it is drawn as a loop).
    pub fn closed(&self) -> bool {
        self.curve
            .period()
            .is_some_and(|p| ((self.range[1] - self.range[0]) - p).abs() <= 1e-9 * p)
    }

    /// The guidance a vehicle of airspeed `speed` (m/s, outpacing the target in `wind`) flies,
    /// with its turn-rate limit.
    pub fn guidance(
        &self,
        target: TargetMotion<f64>,
        speed: f64,
        wind: Vec2<f64>,
        max_turn_rate: Option<f64>,
    ) -> Result<ParametricGuidance<f64, SimCurve>, GvfError> {
        let curve = match self.paparazzi {
            Some(_) => self.curve.unpaced(),
            None => self.curve.clone(),
        };
        let mut g = ParametricGuidance::new(curve, target, self.gains, speed, wind)?
            .with_direction(self.direction)?;
        if let Some(pp) = self.paparazzi {
            g = g.with_law(ParametricLaw::Paparazzi(pp))?;
        }
        if let Some(r) = max_turn_rate {
            g = g.with_max_turn_rate(r)?;
        }
        Ok(g)
    }

    /// The exact field on [`curve`](Self::curve), which the log and the metrics read (for the
    /// exact law the guidance itself; for Paparazzi's, the field its `X` equals).
    pub fn field(
        &self,
        target: TargetMotion<f64>,
        speed: f64,
        wind: Vec2<f64>,
    ) -> Result<ParametricGuidance<f64, SimCurve>, GvfError> {
        ParametricGuidance::new(self.curve.clone(), target, self.gains, speed, wind)?
            .with_direction(self.direction)
    }

    /// The nearest `w` to target-frame point `p` over [`range`](Self::range): the documented
    /// default start of a vehicle's `w`.
    pub fn nearest_w(&self, p: &Vec2<f64>) -> f64 {
        nearest_w(&self.curve, p, self.range[0], self.range[1], CURVE_SAMPLES)
    }

    /// Checks that the `w` dynamics of a vehicle of airspeed `speed` (m/s) is not stiff for the
    /// step `dt` (s): along the field the tangential part of `φ` decays at
    /// `u k (1 + ‖f′‖²) / ‖f′‖` (docs/parametric.md, "Choosing the pace of w").
    pub fn check_stiffness(&self, pre: &str, speed: f64, dt: f64) -> Result<(), ScenarioError> {
        let n = CURVE_SAMPLES;
        let k = self.gains.k_x.max(self.gains.k_y);
        let mut worst: f64 = 0.0;
        for i in 0..=n {
            let w = self.range[0] + (self.range[1] - self.range[0]) * f64::from(i) / f64::from(n);
            let v = self.curve.eval(w).tangent.norm();
            if v > 0.0 {
                worst = worst.max((1.0 + v * v) / v);
            }
        }
        let stiffness = speed * k * worst * dt;
        ensure(
            stiffness <= MAX_STIFFNESS,
            "path.k",
            format!(
                "the w dynamics is too stiff for simulation.dt: u k (1 + |f'|^2) / |f'| dt = {stiffness:.3} for {pre} (at most {MAX_STIFFNESS}); lower k, pace the curve to |f'| of order 1 m (beta) or shorten simulation.dt"
            ),
        )
    }
}

/// Checks the keys a parametric scenario cannot have: the vehicle models, loops, baselines,
/// separations and obstacles that only the level-set runner flies.
pub(crate) fn check_supported(file: &ScenarioFile) -> Result<(), ScenarioError> {
    let only = "not supported with [path] kind = \"parametric\" (only the ideal unicycle in a continuous loop flies it)";
    ensure(file.guidance.is_none(), "guidance", only)?;
    ensure(
        file.obstacles.is_empty(),
        "obstacles",
        "not supported with [path] kind = \"parametric\" (the parametric field has no avoidance blend)",
    )?;
    for (i, v) in file.vehicles.iter().enumerate() {
        let pre = format!("vehicles[{i}]");
        check_vehicle(v, &pre, only)?;
    }
    Ok(())
}

fn check_vehicle(v: &VehicleSpec, pre: &str, only: &str) -> Result<(), ScenarioError> {
    let keys = [
        ("law", v.law.is_some_and(|l| l != crate::law::LawName::Gvf)),
        ("model", v.model != crate::scenario::ModelSpec::Unicycle),
        ("guidance_rate", v.guidance_rate.is_some()),
        ("latency", v.latency.is_some()),
        ("noise", v.noise.is_some()),
        ("separation", v.separation.is_some()),
    ];
    for (k, given) in keys {
        ensure(!given, format!("{pre}.{k}"), only)?;
    }
    Ok(())
}
