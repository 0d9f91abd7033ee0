//! The law a vehicle flies, behind the runner's one interface ([`TurnRateLaw`]): gvf's
//! moving-path guidance or a baseline ([`gvf_core::baseline`]). A law updates its own state at
//! a step boundary or a loop tick (gvf's circulation latches, L1's integrator), and its rate is
//! evaluated at every stage of the step's RK4 (the continuous loop) or held between ticks, for
//! every vehicle model alike.

use std::cell::Cell;
use std::rc::Rc;

use gvf_core::baseline::{Carrot, L1, Nelson, Npfg, Sensed, Track};
use gvf_core::{Evaluation, Flags, LevelSet, ObstacleEval, ObstacleState, Vec2, VehicleState};
use serde::{Deserialize, Serialize};

use crate::autopilot::{GvfLaw, TurnRateLaw};
use crate::scenario::Scenario;

/// `law = "gvf" | "l1" | "npfg" | "nelson" | "carrot"`.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq, Eq, PartialOrd, Ord)]
#[serde(rename_all = "lowercase")]
pub enum LawName {
    /// gvf's moving-path guidance with its avoidance (the default).
    #[default]
    Gvf,
    /// L1 / NLGL ([`L1`]).
    L1,
    /// NPFG ([`Npfg`]).
    Npfg,
    /// Nelson's vector field ([`Nelson`]).
    Nelson,
    /// Carrot chasing ([`Carrot`]).
    Carrot,
}

impl LawName {
    /// Every law, in the order above.
    pub const ALL: [Self; 5] = [Self::Gvf, Self::L1, Self::Npfg, Self::Nelson, Self::Carrot];

    /// The law as written in a scenario (`"l1"`).
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Gvf => "gvf",
            Self::L1 => "l1",
            Self::Npfg => "npfg",
            Self::Nelson => "nelson",
            Self::Carrot => "carrot",
        }
    }

    /// Whether the law avoids obstacles (only gvf's does; the others fly through them, and
    /// the report still counts the entries).
    pub fn avoids(self) -> bool {
        self == Self::Gvf
    }
}

/// The law of one vehicle as the runner evaluates it ([`Scenario::law`]).
#[derive(Clone, Debug)]
pub enum VehicleLaw<'a> {
    /// gvf's law.
    Gvf(GvfLaw<'a>),
    /// A baseline.
    Baseline(Baseline<'a>),
}

impl VehicleLaw<'_> {
    /// The evaluation at the end of the run, for the report (gvf's latches released or set
    /// first, as at a step boundary).
    pub fn last(
        &self,
        t: f64,
        s: &VehicleState<f64>,
        latches: &mut [ObstacleState],
        out: &mut [ObstacleEval<f64>],
    ) -> Evaluation<f64> {
        match self {
            Self::Gvf(g) => {
                let guidance = g.guidance();
                guidance.update_latches(t, s, latches);
                guidance.evaluate(t, s, latches, out)
            }
            Self::Baseline(b) => b.evaluate(t, s, out),
        }
    }
}

impl TurnRateLaw for VehicleLaw<'_> {
    fn update_and_evaluate(
        &self,
        t: f64,
        state: &VehicleState<f64>,
        latches: &mut [ObstacleState],
        out: &mut [ObstacleEval<f64>],
    ) -> (bool, Evaluation<f64>) {
        match self {
            Self::Gvf(g) => g.update_and_evaluate(t, state, latches, out),
            Self::Baseline(b) => {
                b.tick(t, state);
                (false, b.evaluate(t, state, out))
            }
        }
    }
    fn evaluate(
        &self,
        t: f64,
        state: &VehicleState<f64>,
        latches: &[ObstacleState],
        out: &mut [ObstacleEval<f64>],
    ) -> Evaluation<f64> {
        match self {
            Self::Gvf(g) => g.evaluate(t, state, latches, out),
            Self::Baseline(b) => b.evaluate(t, state, out),
        }
    }
    fn command(
        &self,
        t: f64,
        state: &VehicleState<f64>,
        turn_rate: f64,
        latches: &mut [ObstacleState],
        out: &mut [ObstacleEval<f64>],
    ) -> (bool, Evaluation<f64>) {
        match self {
            // gvf's law compensates the vehicle's lag from the measured turn rate.
            Self::Gvf(g) => g.command(t, state, turn_rate, latches, out),
            Self::Baseline(_) => self.update_and_evaluate(t, state, latches, out),
        }
    }
    fn rate(&self, t: f64, state: &VehicleState<f64>, latches: &[ObstacleState]) -> f64 {
        match self {
            Self::Gvf(g) => g.rate(t, state, latches),
            Self::Baseline(b) => b.rate(t, state),
        }
    }
    fn rate_along(
        &self,
        t: f64,
        state: &VehicleState<f64>,
        heading: &Vec2<f64>,
        latches: &[ObstacleState],
    ) -> f64 {
        match self {
            Self::Gvf(g) => g.rate_along(t, state, heading, latches),
            Self::Baseline(b) => b.rate(t, state),
        }
    }
    fn assumed_wind(&self) -> Vec2<f64> {
        match self {
            Self::Gvf(g) => g.assumed_wind(),
            Self::Baseline(b) => b.assumed_wind,
        }
    }
    fn with_wind(&self, wind: Vec2<f64>) -> Self {
        match self {
            Self::Gvf(g) => Self::Gvf(g.with_wind(wind)),
            Self::Baseline(b) => Self::Baseline(Baseline {
                assumed_wind: wind,
                ..b.clone()
            }),
        }
    }
}

/// A baseline's parameters.
#[derive(Clone, Copy, Debug)]
enum Which {
    L1(L1<f64>),
    Npfg(Npfg<f64>),
    Nelson(Nelson<f64>),
    Carrot(Carrot<f64>),
}

/// A baseline flying the scenario's line or circle where the target is at each instant.
#[derive(Clone, Debug)]
pub struct Baseline<'a> {
    which: Which,
    scenario: &'a Scenario,
    speed: f64,
    /// The mean wind, m/s: the ground velocity the law senses is `u m(ψ) + w` (what GPS
    /// measures of the state it sees, gusts aside).
    wind: Vec2<f64>,
    assumed_wind: Vec2<f64>,
    max_turn_rate: Option<f64>,
    /// Time between two ticks (the loop's period, else `dt`), s.
    tick: f64,
    /// L1's cross-track integrator, rad: shared by the copies a noisy wind estimate makes.
    integral: Rc<Cell<f64>>,
}

impl Baseline<'_> {
    fn sensed(&self, s: &VehicleState<f64>) -> Sensed<f64> {
        Sensed::new(
            s.position,
            s.heading,
            self.speed,
            self.wind,
            self.assumed_wind,
        )
    }

    /// The unlimited rate and the bearing.
    fn command(&self, track: &Track<f64>, s: &Sensed<f64>) -> (f64, Vec2<f64>) {
        let c = match self.which {
            Which::L1(l) => l.command(track, s, self.integral.get()).command,
            Which::Npfg(n) => n.command(track, s),
            Which::Nelson(n) => n.command(track, s),
            Which::Carrot(c) => c.command(track, s),
        };
        (c.rate, c.bearing)
    }

    fn limited(&self, r: f64) -> (f64, bool) {
        match self.max_turn_rate {
            Some(m) if r.abs() > m => (m.copysign(r), true),
            _ => (r, false),
        }
    }

    /// A tick at `t` in state `s`: L1 integrates this tick's `η₁`, then flies it (ArduPilot's
    /// order).
    fn tick(&self, t: f64, s: &VehicleState<f64>) {
        if let Which::L1(l) = self.which {
            let track = self.scenario.track_at(t).expect("validated at load");
            let c = l.command(&track, &self.sensed(s), self.integral.get());
            self.integral
                .set(l.integrate(self.integral.get(), &c, self.tick));
        }
    }

    fn rate(&self, t: f64, s: &VehicleState<f64>) -> f64 {
        let track = self.scenario.track_at(t).expect("validated at load");
        self.limited(self.command(&track, &self.sensed(s)).0).0
    }

    /// The evaluation as the log and the metrics read it: the command, the path's `φ` at the
    /// vehicle, the bearing as the desired field, each obstacle's region (no avoidance).
    fn evaluate(
        &self,
        t: f64,
        st: &VehicleState<f64>,
        out: &mut [ObstacleEval<f64>],
    ) -> Evaluation<f64> {
        let track = self.scenario.track_at(t).expect("validated at load");
        let s = self.sensed(st);
        let (r, bearing) = self.command(&track, &s);
        let (rate, saturated) = self.limited(r);
        let frame = self.scenario.target().state_at(t);
        let ls = self.scenario.path().eval(&frame.to_frame(&st.position));
        for (o, e) in self.scenario.obstacles().iter().zip(out.iter_mut()) {
            let phi_o = o.phi(t, &st.position);
            *e = ObstacleEval {
                phi_o,
                region: o.region(phi_o),
                ..ObstacleEval::default()
            };
        }
        Evaluation {
            rate,
            rate_unlimited: r,
            r_pd: r,
            r_od: 0.0,
            dominant: None,
            w_p: 1.0,
            phi: ls.value,
            grad_norm: ls.gradient.norm(),
            m_pd: bearing,
            m_pr: s.ground_velocity - frame.velocity,
            flags: Flags {
                saturated,
                ..Flags::default()
            },
        }
    }
}

/// The law of vehicle `i` of `scenario` (validated at load, so this cannot fail).
pub fn for_vehicle(scenario: &Scenario, i: usize) -> VehicleLaw<'_> {
    let v = &scenario.vehicles()[i];
    let spec = scenario.guidance_spec();
    let which = match v.law {
        LawName::Gvf => {
            return VehicleLaw::Gvf(GvfLaw::new(scenario, i, scenario.assumed_wind()));
        }
        LawName::L1 => Which::L1(spec.l1.unwrap_or_default()),
        LawName::Npfg => Which::Npfg(spec.npfg.unwrap_or_default()),
        LawName::Nelson => Which::Nelson(spec.nelson.unwrap_or_default()),
        LawName::Carrot => Which::Carrot(spec.carrot.unwrap_or_default()),
    };
    let tick = v
        .sampling
        .map_or(scenario.dt(), |s| s.every as f64 * scenario.dt());
    VehicleLaw::Baseline(Baseline {
        which,
        scenario,
        speed: v.speed,
        wind: scenario.wind(),
        assumed_wind: scenario.assumed_wind(),
        max_turn_rate: v.max_turn_rate,
        tick,
        integral: Rc::new(Cell::new(0.0)),
    })
}
