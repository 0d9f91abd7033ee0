//! The autopilot's loop around a vehicle model (`docs/vehicle-models.md`): the law gives a
//! turn-rate command [`TurnRateLaw`]; without `guidance_rate` it is evaluated continuously (at
//! every RK4 stage, the ideal loop); with it, at the ticks from the sensed state (noisy,
//! [`Noise`]) and held, applied `latency` later. The plant ([`Plant`]) is integrated at `dt` in
//! the true wind, the constant wind plus turbulence ([`Dryden`]).

use std::borrow::Cow;
use std::collections::VecDeque;

use gvf_core::{
    Evaluation, Guidance, Lag, Obstacle, ObstacleEval, ObstacleState, Resized, Unicycle, Vec2,
    VehicleState,
};
use rand_chacha::ChaCha8Rng;

use crate::SimPath;
use crate::disturbance::{Dryden, Noise, gaussian};
use crate::plant::{Plant, PlantState};
use crate::record::Recorder;
use crate::sample::PlantSample;
use crate::scenario::Scenario;

/// A law that gives the turn-rate command `r_c` (rad/s) from the state it sees: where a law
/// plugs into the runner, whatever the vehicle model.
pub trait TurnRateLaw: Sized {
    /// At a step boundary or a loop tick: updates the law's discrete state (`latches`) from
    /// `state` at `t` and evaluates it (`out` filled); whether a latch switched.
    fn update_and_evaluate(
        &self,
        t: f64,
        state: &VehicleState<f64>,
        latches: &mut [ObstacleState],
        out: &mut [ObstacleEval<f64>],
    ) -> (bool, Evaluation<f64>);
    /// The evaluation at `state` without updating anything (what the run records of the true
    /// state while a command is held).
    fn evaluate(
        &self,
        t: f64,
        state: &VehicleState<f64>,
        latches: &[ObstacleState],
        out: &mut [ObstacleEval<f64>],
    ) -> Evaluation<f64>;
    /// At a loop tick: [`update_and_evaluate`](Self::update_and_evaluate) for a vehicle that
    /// turns at `turn_rate` (rad/s, measured): a law that compensates the vehicle's turn-rate
    /// lag uses it (the default ignores it).
    fn command(
        &self,
        t: f64,
        state: &VehicleState<f64>,
        turn_rate: f64,
        latches: &mut [ObstacleState],
        out: &mut [ObstacleEval<f64>],
    ) -> (bool, Evaluation<f64>) {
        let _ = turn_rate;
        self.update_and_evaluate(t, state, latches, out)
    }
    /// The command alone (inside an RK4 step of the continuous loop).
    fn rate(&self, t: f64, state: &VehicleState<f64>, latches: &[ObstacleState]) -> f64;
    /// [`rate`](Self::rate) given the heading vector `m(ψ)` of `state` (the RK4 stage of the
    /// unicycle has it for the model): a law that uses `m(ψ)` takes it rather than recomputing
    /// it (the default ignores it).
    fn rate_along(
        &self,
        t: f64,
        state: &VehicleState<f64>,
        heading: &Vec2<f64>,
        latches: &[ObstacleState],
    ) -> f64 {
        let _ = heading;
        self.rate(t, state, latches)
    }
    /// The wind the law assumes, m/s.
    fn assumed_wind(&self) -> Vec2<f64>;
    /// The same law assuming the wind `wind` (m/s): a noisy wind estimate.
    fn with_wind(&self, wind: Vec2<f64>) -> Self;
}

/// The path gvf's law follows: the scenario's, resized by a coordination.
pub type Path<'a> = Resized<&'a SimPath, f64>;

/// gvf's law as the scenario configures it for one vehicle ([`Scenario::law`]).
#[derive(Clone, Debug)]
pub struct GvfLaw<'a> {
    scenario: &'a Scenario,
    vehicle: usize,
    /// Its path, the scenario's or its resized copy a coordinated vehicle flies
    /// ([`with_path`](Self::with_path)), and its obstacles: the scenario's, borrowed, or those and
    /// the other vehicles a team member sees ([`with_neighbours`](Self::with_neighbours)).
    guidance: Guidance<f64, Path<'a>, Cow<'a, [Obstacle<f64>]>>,
    /// The lag the law compensates ([`Lag::none`] when it does not).
    lag: Lag<f64>,
}

impl<'a> GvfLaw<'a> {
    /// The law of vehicle `vehicle` of `scenario` assuming the wind `wind`.
    pub fn new(scenario: &'a Scenario, vehicle: usize, wind: Vec2<f64>) -> Self {
        let v = &scenario.vehicles()[vehicle];
        Self {
            scenario,
            vehicle,
            guidance: Self::borrowing(scenario, scenario.guidance_assuming(vehicle, wind)),
            lag: if v.lag_compensation {
                v.lag
            } else {
                Lag::none()
            },
        }
    }
    /// The core's law.
    pub fn guidance(&self) -> &Guidance<f64, Path<'a>, Cow<'a, [Obstacle<f64>]>> {
        &self.guidance
    }

    fn borrowing(
        scenario: &'a Scenario,
        g: Guidance<f64, &'a SimPath, &'a [Obstacle<f64>]>,
    ) -> Guidance<f64, Path<'a>, Cow<'a, [Obstacle<f64>]>> {
        let path = Resized::unchanged(*g.path());
        (g.with_obstacles(Cow::Borrowed(scenario.obstacles())))
            .expect("validated at load")
            .with_path(path)
    }

    /// The same law following `path` (the scenario's path resized).
    #[must_use]
    pub fn with_path(self, path: Path<'a>) -> Self {
        Self {
            guidance: self.guidance.with_path(path),
            ..self
        }
    }

    /// The same law avoiding the scenario's obstacles and then `neighbours` (the other vehicles
    /// as this one sees them; their indices in the law's obstacles follow the scenario's).
    #[must_use]
    pub fn with_neighbours(&self, neighbours: &[Obstacle<f64>]) -> Self {
        let own = self.scenario.obstacles();
        let obstacles: Vec<Obstacle<f64>> = own.iter().chain(neighbours).copied().collect();
        let guidance = Guidance::clone(&self.guidance);
        Self {
            scenario: self.scenario,
            vehicle: self.vehicle,
            guidance: (guidance.with_obstacles(Cow::Owned(obstacles)))
                .expect("the scenario's circulations, validated at load"),
            lag: self.lag,
        }
    }
}

impl TurnRateLaw for GvfLaw<'_> {
    fn update_and_evaluate(
        &self,
        t: f64,
        state: &VehicleState<f64>,
        latches: &mut [ObstacleState],
        out: &mut [ObstacleEval<f64>],
    ) -> (bool, Evaluation<f64>) {
        self.guidance.update_and_evaluate(t, state, latches, out)
    }
    fn evaluate(
        &self,
        t: f64,
        state: &VehicleState<f64>,
        latches: &[ObstacleState],
        out: &mut [ObstacleEval<f64>],
    ) -> Evaluation<f64> {
        self.guidance.evaluate(t, state, latches, out)
    }
    fn command(
        &self,
        t: f64,
        state: &VehicleState<f64>,
        turn_rate: f64,
        latches: &mut [ObstacleState],
        out: &mut [ObstacleEval<f64>],
    ) -> (bool, Evaluation<f64>) {
        if self.lag.is_none() {
            return self.update_and_evaluate(t, state, latches, out);
        }
        let g = &self.guidance;
        let mut previous = latches.to_vec();
        let switched =
            g.update_latches_lagged(&self.lag, t, state, turn_rate, latches, &mut previous);
        (
            switched,
            g.evaluate_lagged(&self.lag, t, state, turn_rate, latches, out),
        )
    }
    fn rate(&self, t: f64, state: &VehicleState<f64>, latches: &[ObstacleState]) -> f64 {
        self.guidance.rate(t, state, latches)
    }
    fn rate_along(
        &self,
        t: f64,
        state: &VehicleState<f64>,
        heading: &Vec2<f64>,
        latches: &[ObstacleState],
    ) -> f64 {
        self.guidance.rate_along(t, state, heading, latches)
    }
    fn assumed_wind(&self) -> Vec2<f64> {
        self.guidance.wind()
    }
    fn with_wind(&self, wind: Vec2<f64>) -> Self {
        let law = Self::new(self.scenario, self.vehicle, wind);
        let own = self.scenario.obstacles().len();
        let law = match self.guidance.obstacles().get(own..) {
            Some(neighbours) if !neighbours.is_empty() => law.with_neighbours(neighbours),
            _ => law,
        };
        law.with_path(*self.guidance.path())
    }
}

/// The digital loop: `guidance_rate` as whole steps per tick, `latency` as whole steps.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sampling {
    /// Steps between two ticks (`max(1, round(1 / (guidance_rate dt)))`).
    pub every: usize,
    /// Steps between a tick and its command's application (`round(latency / dt)`).
    pub delay: usize,
    /// Noise on what the law sees.
    pub noise: Noise,
}

/// The command in force: the evaluation it came from (its rate and flags).
#[derive(Clone, Copy, Debug, Default)]
struct Command {
    rate: f64,
    rate_unlimited: f64,
    saturated: bool,
}

/// One vehicle in the loop: its plant, its state, and the loop's own state (the held command,
/// the commands under way, the noise and turbulence generators).
#[derive(Clone, Debug)]
pub struct Autopilot {
    plant: Plant,
    speed: f64,
    wind: Vec2<f64>,
    sampling: Option<Sampling>,
    noise_rng: ChaCha8Rng,
    turbulence: Option<Dryden>,
    pending: VecDeque<(usize, Command)>,
    held: Command,
    /// The command of the last step, rad/s.
    last: f64,
    steps: usize,
    /// The state now.
    pub state: PlantState,
}

/// A change of the law's command over one step (a controller or disturbance of one's own).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Override {
    /// The command is this rate, rad/s.
    Replace(f64),
    /// This rate (rad/s) is added to the law's command.
    Add(f64),
}

/// What one step did: the law's evaluation, what the recording logs, the states.
#[derive(Clone, Copy, Debug)]
pub struct Stepped {
    /// The law's evaluation at the true state of the step's start (in a continuous loop the
    /// one the step starts with; in a sampled loop not the command, which is held).
    pub evaluation: Evaluation<f64>,
    /// What the run records: `evaluation` with the command in force (`rate`,
    /// `rate_unlimited`, `saturated`).
    pub recorded: Evaluation<f64>,
    /// The state at the step's start.
    pub from: PlantState,
    /// The state at its end.
    pub to: PlantState,
    /// The true wind over the step, m/s.
    pub wind: Vec2<f64>,
}

impl Autopilot {
    /// The loop of a vehicle of model `plant`, airspeed `speed`, in the constant wind `wind`,
    /// from `state`; `sampling` for a digital loop, `noise_rng` for its noise, `turbulence`.
    pub fn new(
        plant: Plant,
        speed: f64,
        wind: Vec2<f64>,
        state: PlantState,
        sampling: Option<Sampling>,
        noise_rng: ChaCha8Rng,
        turbulence: Option<Dryden>,
    ) -> Self {
        Self {
            plant,
            speed,
            wind,
            sampling,
            noise_rng,
            turbulence,
            pending: VecDeque::new(),
            held: Command::default(),
            last: 0.0,
            steps: 0,
            state,
        }
    }

    /// The command applied over the last step, rad/s (0 before the first).
    pub fn command(&self) -> f64 {
        self.last
    }

    /// The model.
    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    /// The true wind over the next step: the constant wind plus the gust at the heading now.
    pub fn true_wind(&self) -> Vec2<f64> {
        match &self.turbulence {
            Some(d) => self.wind + d.gust(self.state.pose.heading),
            None => self.wind,
        }
    }

    /// Sets the state (the loop's held command and pending commands are kept).
    pub fn set_state(&mut self, state: PlantState) {
        self.state = state;
    }

    /// Advances one step `dt` from time `t` under `law` (its discrete state `latches`, the
    /// obstacles' parts `out` filled for recording); `change` replaces the law's command or
    /// adds to it (the plant's input `r_c`; at every RK4 stage of a continuous loop).
    pub fn step<L: TurnRateLaw>(
        &mut self,
        law: &L,
        t: f64,
        dt: f64,
        latches: &mut [ObstacleState],
        out: &mut [ObstacleEval<f64>],
        change: Option<Override>,
    ) -> Stepped {
        let from = self.state;
        let wind = self.true_wind();
        let k = self.steps;
        self.steps += 1;
        let (evaluation, recorded, to) = match self.sampling {
            None => self.continuous(law, t, dt, wind, latches, out, change),
            Some(sampling) => {
                let switched = if k.is_multiple_of(sampling.every) {
                    self.tick(law, sampling, k, t, latches, out)
                } else {
                    false
                };
                while let Some(&(at, c)) = self.pending.front()
                    && at <= k
                {
                    self.held = c;
                    self.pending.pop_front();
                }
                let mut evaluation = law.evaluate(t, &from.pose, latches, out);
                evaluation.flags.switched = switched;
                let c = match change {
                    Some(Override::Replace(r)) => Command {
                        rate: r,
                        rate_unlimited: r,
                        saturated: false,
                    },
                    Some(Override::Add(a)) => Command {
                        rate: self.held.rate + a,
                        ..self.held
                    },
                    None => self.held,
                };
                let mut recorded = evaluation;
                recorded.rate = c.rate;
                recorded.rate_unlimited = c.rate_unlimited;
                recorded.flags.saturated = c.saturated;
                let to = self
                    .plant
                    .rk4_step(self.speed, wind, t, dt, &from, |_, _| c.rate);
                (evaluation, recorded, to)
            }
        };
        if let Some(d) = &mut self.turbulence {
            d.advance();
        }
        self.state = to;
        self.last = recorded.rate;
        Stepped {
            evaluation,
            recorded,
            from,
            to,
            wind,
        }
    }

    /// A tick of the sampled loop at step `k`: the law at the sensed state (and wind
    /// estimate), its command queued for step `k + delay`; whether a latch switched.
    fn tick<L: TurnRateLaw>(
        &mut self,
        law: &L,
        sampling: Sampling,
        k: usize,
        t: f64,
        latches: &mut [ObstacleState],
        out: &mut [ObstacleEval<f64>],
    ) -> bool {
        let sensed = self.sense(sampling.noise);
        // The turn rate now, as a gyro measures it (the lag-compensated law uses it).
        let measured = self
            .plant
            .yaw_rate(self.speed, self.state.internal, self.held.rate);
        let (switched, e) = if sampling.noise.wind > 0.0 {
            let n = sampling.noise.wind;
            let w = Vec2::new(
                n * gaussian(&mut self.noise_rng),
                n * gaussian(&mut self.noise_rng),
            );
            law.with_wind(law.assumed_wind() + w)
                .command(t, &sensed, measured, latches, out)
        } else {
            law.command(t, &sensed, measured, latches, out)
        };
        self.pending.push_back((
            k.saturating_add(sampling.delay),
            Command {
                rate: e.rate,
                rate_unlimited: e.rate_unlimited,
                saturated: e.flags.saturated,
            },
        ));
        switched
    }

    /// The continuous loop: the law at every RK4 stage (the core's unicycle step, bit for bit,
    /// for the ideal vehicle).
    #[allow(clippy::too_many_arguments)]
    fn continuous<L: TurnRateLaw>(
        &self,
        law: &L,
        t: f64,
        dt: f64,
        wind: Vec2<f64>,
        latches: &mut [ObstacleState],
        out: &mut [ObstacleEval<f64>],
        change: Option<Override>,
    ) -> (Evaluation<f64>, Evaluation<f64>, PlantState) {
        let from = self.state;
        let (switched, mut evaluation) = law.update_and_evaluate(t, &from.pose, latches, out);
        evaluation.flags.switched = switched;
        let mut recorded = evaluation;
        match change {
            Some(Override::Replace(r)) => recorded.rate = r,
            Some(Override::Add(a)) => recorded.rate += a,
            None => {}
        }
        let latches = &*latches;
        let mut first = Some(evaluation.rate);
        // The stage's heading vector when the integrator has it (the unicycle's), else none.
        let mut control = |tau: f64, s: &VehicleState<f64>, m: Option<&Vec2<f64>>| {
            let mut law_rate = || match (first.take(), m) {
                (Some(r), _) => r,
                (None, Some(m)) => law.rate_along(tau, s, m, latches),
                (None, None) => law.rate(tau, s, latches),
            };
            match change {
                Some(Override::Replace(r)) => r,
                Some(Override::Add(a)) => law_rate() + a,
                None => law_rate(),
            }
        };
        let to = if self.plant == Plant::Unicycle {
            let pose = Unicycle {
                speed: self.speed,
                wind,
            }
            .rk4_step_along(t, dt, &from.pose, |tau, s, m| control(tau, s, Some(m)));
            PlantState {
                pose,
                internal: 0.0,
            }
        } else {
            self.plant
                .rk4_step(self.speed, wind, t, dt, &from, |tau, s| {
                    control(tau, s, None)
                })
        };
        (evaluation, recorded, to)
    }

    /// The state the law sees at a tick: the pose with Gaussian noise.
    fn sense(&mut self, noise: Noise) -> VehicleState<f64> {
        let mut pose = self.state.pose;
        if noise.position > 0.0 {
            pose.position += Vec2::new(
                noise.position * gaussian(&mut self.noise_rng),
                noise.position * gaussian(&mut self.noise_rng),
            );
        }
        if noise.heading > 0.0 {
            pose.heading = gvf_core::math::wrap_angle(
                pose.heading + noise.heading * gaussian(&mut self.noise_rng),
            );
        }
        pose
    }

    /// Records the model's part of the instant `t` at `state` under the command `rate` in the
    /// true wind `wind` (nothing for the unicycle).
    pub fn record(
        &self,
        rec: &mut Recorder,
        t: f64,
        state: &PlantState,
        rate: f64,
        wind: Vec2<f64>,
    ) {
        let x = state.internal;
        let (bank, bank_command, rudder, limited) = match self.plant {
            Plant::Unicycle => return,
            Plant::FixedWing { max_bank, .. } => (
                Some(x),
                Plant::bank_command(max_bank, self.speed, rate),
                0.0,
                x.abs() >= max_bank * (1.0 - 1e-9),
            ),
            Plant::Boat {
                rudder_gain,
                max_rudder,
                yaw_rate_gain,
                ..
            } => {
                let d = Plant::rudder(rudder_gain, max_rudder, yaw_rate_gain, rate, x);
                (None, 0.0, d, d.abs() >= max_rudder)
            }
        };
        let yaw_rate = self.plant.yaw_rate(self.speed, x, rate);
        let gust = wind - self.wind;
        rec.plant(
            self.plant.name(),
            bank,
            yaw_rate,
            gust.norm(),
            limited,
            || PlantSample {
                t,
                bank: bank.unwrap_or(0.0),
                bank_command,
                yaw_rate,
                rudder,
                gust: gust.into(),
            },
        );
    }
}
