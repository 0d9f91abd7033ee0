//! Validating the caller's parametric configuration into the law, each refusal naming the
//! caller's field.

use gvf_core::parametric::paparazzi::Paparazzi;
use gvf_core::parametric::{
    CubicSpline, Curve, Curve3, Helix, Lissajous, Lissajous3, Paced, ParametricEllipse,
    ParametricGains, ParametricGains3, ParametricGuidance, ParametricGuidance3, ParametricLaw,
    TiltedEllipse, Trefoil, min_horizontal_speed, min_speed,
};
use gvf_core::{GvfError as CoreError, Real, TargetMotion, Vec2, Vec3};

use super::types::{
    GVF_MAX_WAYPOINTS, GvfParametricConfig, GvfParametricGains, GvfParametricKind,
    GvfParametricLaw, GvfParametricPath,
};
use super::{Flight, Plane, Space};
use crate::status::{Fault, GvfStatus};
use crate::types::GvfTarget;

/// The caller's name of the field the core names.
fn field(core: &'static str) -> &'static str {
    match core {
        "w1" | "w2" => "frequency",
        "semi_major" | "semi_minor" => "semi_axes",
        "z_low" | "z_high" => "z_range",
        "k_x" | "k_y" | "k_z" => "k",
        "l" => "paparazzi_l",
        "beta" => "paparazzi_beta",
        other => other,
    }
}

/// The core's refusal `e` against the caller's field `name`, with the statuses of the
/// parametric curves' own refusals (kept out of `Fault::named`, which the level-set law links).
fn fault(e: CoreError, name: &'static str) -> Fault {
    let status = match e {
        CoreError::AmplitudeOrder | CoreError::AltitudeOrder => GvfStatus::GvfStatusOrder,
        CoreError::NotRegular(_) => GvfStatus::GvfStatusNotRegular,
        CoreError::NotBelowOne(_) => GvfStatus::GvfStatusNotBelowOne,
        CoreError::Capacity(_) => GvfStatus::GvfStatusCapacity,
        _ => return Fault::named(e, name),
    };
    Fault::new(status, name)
}

/// The core's refusal, against the caller's field within `scope`.
fn within(scope: &'static str) -> impl Fn(CoreError) -> Fault {
    move |e| fault(e, field(e.parameter())).within(scope)
}

/// Samples of `‖f′‖` over a period when checking that a curve does not stall.
const REGULAR_SAMPLES: u32 = 4096;

fn v3<T: Real>(a: [T; 3]) -> Vec3<T> {
    Vec3::new(a[0], a[1], a[2])
}

/// A stalling or non-finite curve (`‖f′_xy‖` reaches 0 over a period, or `f` is not finite):
/// refused against its phases, the parameters that make the stall.
fn regular<T: Real>(least: Option<T>) -> Result<(), Fault> {
    match least {
        Some(v) if v > T::zero() => Ok(()),
        _ => Err(fault(CoreError::NotRegular("phase"), "phase").within("path")),
    }
}

/// The planar curve of `p.kind`, or `None` for a kind in space.
fn plane<T: Real>(p: &GvfParametricPath<T>) -> Result<Option<Plane<T>>, Fault> {
    let e = within("path");
    Ok(Some(match p.kind {
        k if k == GvfParametricKind::GvfPathParametricTrefoil as u32 => Plane::Trefoil(
            Trefoil::new(p.radius, p.amplitude[0], p.frequency[0], p.frequency[1]).map_err(e)?,
        ),
        k if k == GvfParametricKind::GvfPathParametricLissajous as u32 => {
            let v2 = |a: [T; 3]| Vec2::new(a[0], a[1]);
            let c = Lissajous::new(v2(p.amplitude), v2(p.frequency), v2(p.phase)).map_err(e)?;
            // Over a period when it closes, else over the first 2π of its slower axis.
            let span = c
                .period()
                .unwrap_or(T::two_pi() / p.frequency[0].min(p.frequency[1]));
            regular(min_speed(&c, T::zero(), span, REGULAR_SAMPLES))?;
            Plane::Lissajous(c)
        }
        k if k == GvfParametricKind::GvfPathParametricEllipse as u32 => {
            Plane::Ellipse(ParametricEllipse::new(p.semi_axes[0], p.semi_axes[1]).map_err(e)?)
        }
        k if k == GvfParametricKind::GvfPathParametricSpline as u32 => {
            let n = usize::try_from(p.n_waypoints).unwrap_or(usize::MAX);
            let Some(points) = p.waypoints.get(..n).filter(|_| n >= 3) else {
                return Err(fault(CoreError::Capacity("n_waypoints"), "n_waypoints").within("path"));
            };
            let mut pts = [Vec2::zeros(); GVF_MAX_WAYPOINTS];
            for (slot, w) in pts.iter_mut().zip(points) {
                *slot = Vec2::new(w[0], w[1]);
            }
            let pts = pts.get(..n).unwrap_or(&[]);
            Plane::Spline(CubicSpline::new(pts).map_err(e)?)
        }
        _ => return Ok(None),
    }))
}

/// The curve in space of `p.kind`, or `None` for an unknown kind.
fn space<T: Real>(p: &GvfParametricPath<T>) -> Result<Option<Space<T>>, Fault> {
    let e = within("path");
    Ok(Some(match p.kind {
        k if k == GvfParametricKind::GvfPathParametricHelix as u32 => {
            Space::Helix(Helix::new(p.radius, p.altitude, p.rise).map_err(e)?)
        }
        k if k == GvfParametricKind::GvfPathParametricEllipse3d as u32 => Space::Ellipse(
            TiltedEllipse::new(p.radius, p.z_range[0], p.z_range[1], p.alpha).map_err(e)?,
        ),
        k if k == GvfParametricKind::GvfPathParametricLissajous3d as u32 => {
            let c = Lissajous3::new(v3(p.amplitude), v3(p.frequency), v3(p.phase), p.altitude)
                .map_err(e)?;
            let slowest = p.frequency[0].min(p.frequency[1]);
            let span = c.period().unwrap_or(T::two_pi() / slowest);
            regular(min_horizontal_speed(&c, T::zero(), span, REGULAR_SAMPLES))?;
            Space::Lissajous(c)
        }
        _ => return Ok(None),
    }))
}

/// The law's options common to both dimensions.
struct Common<T> {
    target: TargetMotion<T>,
    direction: i8,
    law: ParametricLaw<T>,
    pace: T,
}

fn common<T: Real>(c: &GvfParametricConfig<T>) -> Result<Common<T>, Fault> {
    let GvfTarget {
        position,
        velocity,
        heading,
        turn_rate,
    } = c.target;
    let v2 = |a: [T; 2]| Vec2::new(a[0], a[1]);
    // The core names the target's fields (`target.heading`).
    let target =
        TargetMotion::new(v2(position), v2(velocity), heading, turn_rate).map_err(within(""))?;
    let direction = i8::try_from(c.direction)
        .ok()
        .filter(|d| *d == 1 || *d == -1)
        .ok_or(Fault::new(GvfStatus::GvfStatusDirection, "direction"))?;
    let law = match c.law {
        l if l == GvfParametricLaw::GvfParametricLawExact as u32 => ParametricLaw::Exact,
        l if l == GvfParametricLaw::GvfParametricLawPaparazzi as u32 => {
            let s = if direction == 1 { T::one() } else { -T::one() };
            ParametricLaw::Paparazzi(
                Paparazzi::new(c.paparazzi_l, c.paparazzi_beta, s).map_err(within(""))?,
            )
        }
        _ => return Err(Fault::new(GvfStatus::GvfStatusUnknownValue, "law")),
    };
    for (value, name) in [
        (c.max_turn_rate, "max_turn_rate"),
        (c.max_climb_rate, "max_climb_rate"),
    ] {
        if value < T::zero() && value.is_finite() {
            return Err(Fault::new(GvfStatus::GvfStatusNegative, name));
        }
    }
    // Paced::new's checks, against the caller's field.
    Paced::new((), c.path.pace).map_err(within("path"))?;
    Ok(Common {
        target,
        direction,
        law,
        pace: c.path.pace,
    })
}

fn gains2<T: Real>(g: &GvfParametricGains<T>) -> Result<ParametricGains<T>, Fault> {
    ParametricGains::new(g.k[0], g.k[1], g.k_p2, g.delta).map_err(within("gains"))
}

/// The validated law of `c`.
pub(super) fn build<T: Real>(c: &GvfParametricConfig<T>) -> Result<Flight<T>, Fault> {
    let o = common(c)?;
    let core = within("");
    if let Some(curve) = plane(&c.path)? {
        let curve = Paced::new(curve, o.pace).map_err(within("path"))?;
        let mut g = ParametricGuidance::new(
            curve,
            o.target,
            gains2(&c.gains)?,
            c.speed,
            Vec2::new(c.wind[0], c.wind[1]),
        )
        .map_err(&core)?
        .with_direction(o.direction)
        .map_err(&core)?
        .with_law(o.law)
        .map_err(&core)?;
        if c.max_turn_rate != T::zero() {
            g = g.with_max_turn_rate(c.max_turn_rate).map_err(&core)?;
        }
        return Ok(Flight::Plane(g));
    }
    let Some(curve) = space(&c.path)? else {
        return Err(Fault::new(GvfStatus::GvfStatusUnknownValue, "kind").within("path"));
    };
    let curve = Paced::new(curve, o.pace).map_err(within("path"))?;
    let gains = ParametricGains3::new(gains2(&c.gains)?, c.gains.k[2], c.gains.k_climb)
        .map_err(within("gains"))?;
    let mut g = ParametricGuidance3::new(
        curve,
        o.target,
        gains,
        c.speed,
        Vec2::new(c.wind[0], c.wind[1]),
    )
    .map_err(&core)?
    .with_direction(o.direction)
    .map_err(&core)?
    .with_law(o.law)
    .map_err(&core)?;
    if c.max_turn_rate != T::zero() {
        g = g.with_max_turn_rate(c.max_turn_rate).map_err(&core)?;
    }
    if c.max_climb_rate != T::zero() {
        g = g.with_max_climb_rate(c.max_climb_rate).map_err(&core)?;
    }
    Ok(Flight::Space(g))
}

/// A configuration of the exact law with the pace 1, direction `+1`, `k_p2 = 1`, `δ = 0.1`,
/// `k_climb = 1` and Paparazzi's `L = 0.1`, `β = 0.01`, everything else zero: the caller sets
/// the curve (its kind is 0, none), the gains `k`, the target and the speed.
pub(super) fn config_default<T: Real>() -> GvfParametricConfig<T> {
    let lit = gvf_core::math::lit::<T>;
    let z = T::zero();
    GvfParametricConfig {
        path: GvfParametricPath {
            kind: 0,
            n_waypoints: 0,
            radius: z,
            amplitude: [z; 3],
            frequency: [z; 3],
            phase: [z; 3],
            semi_axes: [z; 2],
            z_range: [z; 2],
            alpha: z,
            altitude: z,
            rise: z,
            pace: T::one(),
            waypoints: [[z; 2]; GVF_MAX_WAYPOINTS],
        },
        direction: 1,
        law: GvfParametricLaw::GvfParametricLawExact as u32,
        target: GvfTarget {
            position: [z; 2],
            velocity: [z; 2],
            heading: z,
            turn_rate: z,
        },
        gains: GvfParametricGains {
            k: [z; 3],
            k_p2: T::one(),
            delta: lit(0.1),
            k_climb: T::one(),
        },
        speed: z,
        wind: [z; 2],
        max_turn_rate: z,
        max_climb_rate: z,
        paparazzi_l: lit(0.1),
        paparazzi_beta: lit(0.01),
    }
}
