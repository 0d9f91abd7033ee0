//! The law a vehicle flies, behind the one interface the runner calls: gvf's moving-path
//! guidance or a baseline ([`gvf_core::baseline`]). A law is evaluated at the start of every
//! step (where it updates its own state: gvf's circulation latches, L1's integrator), its rate
//! at every stage of the step's RK4 (continuous feedback, the state held), and once more at
//! the end for the report.

use gvf_core::baseline::{Carrot, L1, Nelson, Npfg, Sensed, Track};
use gvf_core::{
    Evaluation, Flags, Guidance, Latch, LevelSet, Obstacle, ObstacleEval, Vec2, VehicleState,
};
use serde::{Deserialize, Serialize};

use crate::SimPath;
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

/// A law as the runner drives it.
pub trait Law {
    /// At the start of a step at time `t` (s) in state `s`: updates the law's own state and
    /// returns its evaluation (the command and what the log needs), `out` filled with the
    /// obstacles' part.
    fn start(
        &mut self,
        t: f64,
        s: &VehicleState<f64>,
        out: &mut [ObstacleEval<f64>],
    ) -> Evaluation<f64>;
    /// The commanded rate (after the turn-rate limit) at an RK4 stage, the law's state held.
    fn rate(&self, t: f64, s: &VehicleState<f64>) -> f64;
    /// The evaluation at the end of the run, for the report.
    fn last(
        &mut self,
        t: f64,
        s: &VehicleState<f64>,
        out: &mut [ObstacleEval<f64>],
    ) -> Evaluation<f64>;
}

/// gvf's guidance and its obstacles' latches.
struct Gvf<'a> {
    guidance: Guidance<f64, &'a SimPath, &'a [Obstacle<f64>]>,
    latches: Vec<Latch>,
}

impl Law for Gvf<'_> {
    fn start(
        &mut self,
        t: f64,
        s: &VehicleState<f64>,
        out: &mut [ObstacleEval<f64>],
    ) -> Evaluation<f64> {
        let (switched, mut ev) = self
            .guidance
            .update_and_evaluate(t, s, &mut self.latches, out);
        ev.flags.switched = switched;
        ev
    }
    fn rate(&self, t: f64, s: &VehicleState<f64>) -> f64 {
        self.guidance.rate(t, s, &self.latches)
    }
    fn last(
        &mut self,
        t: f64,
        s: &VehicleState<f64>,
        out: &mut [ObstacleEval<f64>],
    ) -> Evaluation<f64> {
        self.guidance.update_latches(t, s, &mut self.latches);
        self.guidance.evaluate(t, s, &self.latches, out)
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
struct Baseline<'a> {
    which: Which,
    scenario: &'a Scenario,
    speed: f64,
    wind: Vec2<f64>,
    wind_estimate: Vec2<f64>,
    max_turn_rate: Option<f64>,
    dt: f64,
    /// L1's cross-track integrator, rad.
    integral: f64,
}

impl Baseline<'_> {
    fn sensed(&self, s: &VehicleState<f64>) -> Sensed<f64> {
        Sensed::new(
            s.position,
            s.heading,
            self.speed,
            self.wind,
            self.wind_estimate,
        )
    }

    /// The unlimited rate and the bearing.
    fn command(&self, track: &Track<f64>, s: &Sensed<f64>) -> (f64, Vec2<f64>) {
        let c = match self.which {
            Which::L1(l) => l.command(track, s, self.integral).command,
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

impl Law for Baseline<'_> {
    fn start(
        &mut self,
        t: f64,
        s: &VehicleState<f64>,
        out: &mut [ObstacleEval<f64>],
    ) -> Evaluation<f64> {
        if let Which::L1(l) = self.which {
            // ArduPilot's tick: this tick's η₁ is integrated, then flown.
            let track = self.scenario.track_at(t).expect("validated at load");
            let c = l.command(&track, &self.sensed(s), self.integral);
            self.integral = l.integrate(self.integral, &c, self.dt);
        }
        self.evaluate(t, s, out)
    }
    fn rate(&self, t: f64, s: &VehicleState<f64>) -> f64 {
        let track = self.scenario.track_at(t).expect("validated at load");
        self.limited(self.command(&track, &self.sensed(s)).0).0
    }
    fn last(
        &mut self,
        t: f64,
        s: &VehicleState<f64>,
        out: &mut [ObstacleEval<f64>],
    ) -> Evaluation<f64> {
        self.evaluate(t, s, out)
    }
}

/// The law of vehicle `i` of `scenario` (validated at load, so this cannot fail).
pub fn for_vehicle(scenario: &Scenario, i: usize) -> Box<dyn Law + Send + '_> {
    let v = &scenario.vehicles()[i];
    let spec = scenario.guidance_spec();
    let which = match v.law {
        LawName::Gvf => {
            return Box::new(Gvf {
                guidance: scenario.guidance(i),
                latches: vec![Latch::Free; scenario.obstacles().len()],
            });
        }
        LawName::L1 => Which::L1(spec.l1.unwrap_or_default()),
        LawName::Npfg => Which::Npfg(spec.npfg.unwrap_or_default()),
        LawName::Nelson => Which::Nelson(spec.nelson.unwrap_or_default()),
        LawName::Carrot => Which::Carrot(spec.carrot.unwrap_or_default()),
    };
    Box::new(Baseline {
        which,
        scenario,
        speed: v.speed,
        wind: scenario.wind(),
        wind_estimate: scenario.wind_estimate(),
        max_turn_rate: v.max_turn_rate,
        dt: scenario.dt(),
        integral: 0.0,
    })
}
