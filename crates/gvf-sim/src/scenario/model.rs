//! The file's obstacles and vehicles as core objects: a vehicle's law, model and loop as the
//! file gives them, checked key by key.

use gvf_core::guidance::outpaced_by;
use gvf_core::{Obstacle, TargetMotion, Vec2, VehicleState};

use super::check::short;
use super::separation::Separation;
use super::{
    ModelSpec, ScenarioFile, TURBULENCE_LENGTH, Turbulence, Vehicle, VehicleSpec, WindSpec,
};
use crate::autopilot::Sampling;
use crate::disturbance::Noise;
use crate::error::{ScenarioError, ensure, positive};
use crate::lag::lag_of;
use crate::law::LawName;
use crate::path::{PathKind, SimPath};
use crate::plant::Plant;

/// The file's obstacles, each checked by the core.
pub(super) fn obstacles_of(file: &ScenarioFile) -> Result<Vec<Obstacle<f64>>, ScenarioError> {
    let g = &file.gains;
    let mut obstacles = Vec::with_capacity(file.obstacles.len());
    for (i, o) in file.obstacles.iter().enumerate() {
        let pre = format!("obstacles[{i}]");
        let mut ob = Obstacle::new(o.center.into(), o.reactive_radius, o.repulsive_radius)
            .map_err(|e| ScenarioError::core(&pre, e))?
            .with_velocity(o.velocity.into())
            .map_err(|e| ScenarioError::core(&pre, e))?
            .with_circulation(o.circulation);
        if o.k_o1.is_some() || o.k_o2.is_some() {
            ob = ob
                .with_gains(o.k_o1.unwrap_or(g.k_o1), o.k_o2.unwrap_or(g.k_o2))
                .map_err(|e| ScenarioError::core(&pre, e))?;
        }
        obstacles.push(ob);
    }
    Ok(obstacles)
}

/// What a vehicle flies in, validated before it: the path, the target, the obstacles, the wind.
pub(super) struct World<'a> {
    /// The level set (`None` for a parametric path).
    pub(super) path: Option<&'a SimPath>,
    pub(super) target: &'a TargetMotion<f64>,
    pub(super) obstacles: &'a [Obstacle<f64>],
    /// The wind `w`, m/s.
    pub(super) wind: Vec2<f64>,
}

/// The vehicle of `[[vehicles]]` entry `v` (key prefix `pre`) flying `law` in `world`, and the
/// warning of its loop's rate, if any: its speed outpaces every frame the law needs it to, and
/// the path is finite at its start.
pub(super) fn vehicle_of(
    v: &VehicleSpec,
    pre: &str,
    law: LawName,
    file: &ScenarioFile,
    world: &World<'_>,
) -> Result<(Vehicle, Option<String>), ScenarioError> {
    let sim = &file.simulation;
    let start = VehicleState {
        position: v.position.into(),
        heading: v.heading,
    };
    let u = positive(&format!("{pre}.speed"), v.speed)?;
    if let Some(r) = v.max_turn_rate {
        positive(&format!("{pre}.max_turn_rate"), r)?;
    }
    let plant = plant_of(v, pre)?;
    let (mut sampling, warning) = sampling_of(v, pre, sim.dt, sim.duration)?;
    // gvf's law compensates the lag; the baselines fly as their sources define them.
    let lag_compensation = law == LawName::Gvf && v.lag_compensation.unwrap_or(true);
    if lag_compensation && sampling.is_none() && !lag_of(&plant, None, sim.dt).is_none() {
        // The compensated law needs the measured turn rate, which the runner has at
        // step boundaries: it ticks every step.
        sampling = Some(Sampling {
            every: 1,
            delay: 0,
            noise: Noise::default(),
        });
    }
    let lag = lag_of(&plant, sampling.as_ref(), sim.dt);
    // The baselines fly in any wind (above the airspeed no law stays on the path).
    if law == LawName::Gvf {
        check_outpaces(u, pre, world)?;
    }
    let p = world.target.state_at(0.0).to_frame(&start.position);
    if let Some(path) = world.path {
        crate::path::check_finite_at(path, &p)
            .map_err(|m| ScenarioError::new("path.phi", format!("{m} (at {pre}.position)")))?;
    }
    let vehicle = Vehicle {
        name: v.name.clone(),
        start,
        speed: u,
        max_turn_rate: v.max_turn_rate.or(plant.implied_max_turn_rate(u)),
        law,
        plant,
        sampling,
        lag,
        lag_compensation,
        separation: (v.separation.as_ref())
            .map(|sp| Separation::from_spec(sp, pre, law, (file.gains.k_o1, file.gains.k_o2)))
            .transpose()?,
    };
    Ok((vehicle, warning))
}

/// Checks that the airspeed `u` (m/s) of the vehicle `pre` outpaces the target and every
/// obstacle relative to the air: the path law (19) needs `u > |w - v_T|`, the avoidance law
/// (24) `u > |w - v_i|`.
fn check_outpaces(u: f64, pre: &str, world: &World<'_>) -> Result<(), ScenarioError> {
    let frames = std::iter::once(("the target".to_string(), world.target.velocity, "v_T")).chain(
        (world.obstacles.iter().enumerate())
            .map(|(j, o)| (format!("obstacles[{j}]"), o.velocity(), "v_i")),
    );
    for (what, velocity, v) in frames {
        if let Some(rel) = outpaced_by(u, &world.wind, &velocity) {
            return Err(ScenarioError::new(
                format!("{pre}.speed"),
                format!(
                    "{} m/s is not faster than {what} relative to the air (|w - {v}| = {} m/s); the guidance needs u > |w - {v}|",
                    short(u),
                    short(rel)
                ),
            ));
        }
    }
    Ok(())
}

/// Each vehicle's law, checked: every law table given is one a vehicle flies, and a baseline
/// flies a line or a circle.
pub(super) fn check_laws(file: &ScenarioFile) -> Result<Vec<LawName>, ScenarioError> {
    let spec = file.guidance.clone().unwrap_or_default();
    spec.check()?;
    let laws: Vec<LawName> = (file.vehicles.iter())
        .map(|v| v.law.unwrap_or(spec.law))
        .collect();
    for (law, given) in spec.tables() {
        let flown: Vec<&str> = laws.iter().map(|l| l.as_str()).collect();
        ensure(
            !given || laws.contains(&law),
            format!("guidance.{}", law.as_str()),
            format!(
                "a table of law = \"{}\", which no vehicle flies (they fly {})",
                law.as_str(),
                flown.join(", ")
            ),
        )?;
    }
    let kind = file.path.kind;
    for (i, (v, law)) in file.vehicles.iter().zip(&laws).enumerate() {
        let key = if v.law.is_some() {
            format!("vehicles[{i}].law")
        } else {
            "guidance.law".to_string()
        };
        ensure(
            *law == LawName::Gvf || matches!(kind, PathKind::Line | PathKind::Circle),
            key,
            format!(
                "law = \"{}\" flies a line or a circle, not path kind = \"{}\" (only \"gvf\" flies every kind)",
                law.as_str(),
                kind.name()
            ),
        )?;
    }
    Ok(laws)
}

/// Default bank time constant `τ_φ`, s (PX4 `NPFG_ROLL_TC`, ArduPilot `RLL2SRV_TCONST`).
pub const BANK_TIME_CONSTANT: f64 = 0.5;
/// Default bank limit, rad (45°).
pub const MAX_BANK: f64 = std::f64::consts::FRAC_PI_4;
/// Default roll-rate limit, rad/s (90°/s).
pub const MAX_ROLL_RATE: f64 = std::f64::consts::FRAC_PI_2;
/// Default Nomoto time constant `T`, s.
pub const YAW_TIME_CONSTANT: f64 = 0.5;
/// Default Nomoto gain `K`, 1/s.
pub const RUDDER_GAIN: f64 = 1.0;
/// Default rudder limit, rad (35°).
pub const MAX_RUDDER: f64 = 35.0 * std::f64::consts::PI / 180.0;

/// The model of `[[vehicles]]` entry `v` (key prefix `pre`): its keys checked, another
/// model's keys refused.
pub(super) fn plant_of(v: &VehicleSpec, pre: &str) -> Result<Plant, ScenarioError> {
    let key = |k: &str| format!("{pre}.{k}");
    let wing = [
        ("bank_time_constant", v.bank_time_constant),
        ("max_bank", v.max_bank),
        ("max_roll_rate", v.max_roll_rate),
    ];
    let boat = [
        ("yaw_time_constant", v.yaw_time_constant),
        ("rudder_gain", v.rudder_gain),
        ("max_rudder", v.max_rudder),
        ("yaw_rate_gain", v.yaw_rate_gain),
    ];
    let model = match v.model {
        ModelSpec::Unicycle => "unicycle",
        ModelSpec::FixedWing => "fixed-wing",
        ModelSpec::Boat => "boat",
    };
    let foreign = |keys: &[(&str, Option<f64>)], of: &str| -> Result<(), ScenarioError> {
        match keys.iter().find(|(_, x)| x.is_some()) {
            Some((k, _)) => Err(ScenarioError::new(
                key(k),
                format!("is a key of model = \"{of}\", not of {pre}.model = \"{model}\""),
            )),
            None => Ok(()),
        }
    };
    if v.model != ModelSpec::FixedWing {
        foreign(&wing, "fixed-wing")?;
    }
    if v.model != ModelSpec::Boat {
        foreign(&boat, "boat")?;
    }
    let no_limit = |implied: &str| {
        ensure(
            v.max_turn_rate.is_none(),
            key("max_turn_rate"),
            format!(
                "must not be given with {pre}.model = \"{model}\": its turn-rate limit is implied by {}",
                key(implied)
            ),
        )
    };
    let positive_or = |k: &str, x: Option<f64>, default: f64| match x {
        Some(x) => positive(&key(k), x),
        None => Ok(default),
    };
    Ok(match v.model {
        ModelSpec::Unicycle => Plant::Unicycle,
        ModelSpec::FixedWing => {
            no_limit("max_bank")?;
            let max_bank = v.max_bank.unwrap_or(MAX_BANK);
            ensure(
                max_bank > 0.0 && max_bank < std::f64::consts::FRAC_PI_2,
                key("max_bank"),
                format!(
                    "{} rad; must be in (0, pi/2) rad (a bank of 90° or more cannot hold a level turn)",
                    short(max_bank)
                ),
            )?;
            Plant::FixedWing {
                bank_time_constant: positive_or(
                    "bank_time_constant",
                    v.bank_time_constant,
                    BANK_TIME_CONSTANT,
                )?,
                max_bank,
                max_roll_rate: positive_or("max_roll_rate", v.max_roll_rate, MAX_ROLL_RATE)?,
            }
        }
        ModelSpec::Boat => {
            no_limit("max_rudder")?;
            let max_rudder = v.max_rudder.unwrap_or(MAX_RUDDER);
            ensure(
                max_rudder > 0.0 && max_rudder <= std::f64::consts::FRAC_PI_2,
                key("max_rudder"),
                format!("{} rad; must be in (0, pi/2] rad", short(max_rudder)),
            )?;
            let yaw_rate_gain = v.yaw_rate_gain.unwrap_or(0.0);
            ensure(
                yaw_rate_gain >= 0.0,
                key("yaw_rate_gain"),
                format!("{}; must be >= 0", short(yaw_rate_gain)),
            )?;
            Plant::Boat {
                yaw_time_constant: positive_or(
                    "yaw_time_constant",
                    v.yaw_time_constant,
                    YAW_TIME_CONSTANT,
                )?,
                rudder_gain: positive_or("rudder_gain", v.rudder_gain, RUDDER_GAIN)?,
                max_rudder,
                yaw_rate_gain,
            }
        }
    })
}

/// The digital loop of `[[vehicles]]` entry `v` (key prefix `pre`) at the step `dt` in a run of
/// `duration` (s), and a warning when its rate is not a whole number of steps.
pub(super) fn sampling_of(
    v: &VehicleSpec,
    pre: &str,
    dt: f64,
    duration: f64,
) -> Result<(Option<Sampling>, Option<String>), ScenarioError> {
    let key = |k: &str| format!("{pre}.{k}");
    let Some(rate) = v.guidance_rate else {
        for (k, given) in [
            ("latency", v.latency.is_some()),
            ("noise", v.noise.is_some()),
        ] {
            ensure(
                !given,
                key(k),
                format!(
                    "needs {} (the law sees the delayed, noisy state at the loop's ticks)",
                    key("guidance_rate")
                ),
            )?;
        }
        return Ok((None, None));
    };
    positive(&key("guidance_rate"), rate)?;
    ensure(
        rate * dt <= 1.0 + 1e-9,
        key("guidance_rate"),
        format!(
            "{} Hz is above 1 / simulation.dt = {} Hz",
            short(rate),
            short(1.0 / dt)
        ),
    )?;
    let latency = v.latency.unwrap_or(0.0);
    ensure(
        (0.0..=duration).contains(&latency),
        key("latency"),
        format!(
            "{} s; must be >= 0 and at most simulation.duration",
            short(latency)
        ),
    )?;
    let n = v.noise.unwrap_or_default();
    for (k, x) in [
        ("position", n.position),
        ("heading", n.heading),
        ("wind", n.wind),
    ] {
        ensure(
            x >= 0.0,
            format!("{pre}.noise.{k}"),
            format!("{}; a standard deviation must be >= 0", short(x)),
        )?;
    }
    let every = (1.0 / (rate * dt)).round().max(1.0);
    let actual = 1.0 / (every * dt);
    let warning = ((actual - rate).abs() > 1e-6 * rate).then(|| {
        format!(
            "vehicle {}: guidance_rate {} Hz is not a whole number of steps of {} s; the law ticks every {every} steps ({} Hz)",
            v.name,
            short(rate),
            short(dt),
            short(actual)
        )
    });
    Ok((
        Some(Sampling {
            every: every as usize,
            delay: (latency / dt).round() as usize,
            noise: Noise {
                position: n.position,
                heading: n.heading,
                wind: n.wind,
            },
        }),
        warning,
    ))
}

/// `[wind]`'s turbulence `(σ, L)`, if any.
pub(super) fn turbulence_of(w: &WindSpec) -> Result<Option<(f64, f64)>, ScenarioError> {
    let sigma = w.turbulence_sigma.unwrap_or_else(|| w.turbulence.sigma());
    ensure(
        sigma >= 0.0,
        "wind.turbulence_sigma",
        format!("{} m/s; must be >= 0", short(sigma)),
    )?;
    let length = match w.turbulence_length {
        Some(l) => positive("wind.turbulence_length", l)?,
        None => TURBULENCE_LENGTH,
    };
    ensure(
        w.turbulence_length.is_none()
            || w.turbulence_sigma.is_some()
            || w.turbulence != Turbulence::None,
        "wind.turbulence_length",
        "needs wind.turbulence or wind.turbulence_sigma",
    )?;
    Ok((sigma > 0.0).then_some((sigma, length)))
}
