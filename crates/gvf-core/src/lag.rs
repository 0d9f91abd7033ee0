//! The law on a vehicle whose turn rate lags the command: a first-order lag `τ ṙ_a + r_a = r_c`
//! (a fixed-wing's bank, a boat's yaw under its rudder loop), the law sampled every `T` seconds
//! and held, its inputs `L` seconds old. The derivation, its assumptions and where it fails are
//! in `docs/real-vehicles.md`; this module holds the two closed forms the law adds:
//!
//! - **the lead** ([`Guidance::evaluate_lagged`]): `r_c = r + τ_lead ṙ`, `τ_lead = τ + T/2 + L`,
//!   with `ṙ` the derivative of the ideal law's rate `r` along the vehicle's motion at its
//!   measured turn rate `r_a`, a difference over one loop tick. With `T = L = 0` the lagged
//!   plant's rate error `r_a − r` obeys `τ ė + e = 0`: the heading loop keeps the ideal law's
//!   pole and adds the lag's own, `−1/τ`, whatever `τ`.
//! - **the margin of the `hybrid` barrier** ([`Lag::margin`]): a lagged full-rate turn reaches
//!   its turning circle only after the rate has settled; its centre moves meanwhile by at most
//!   `u τ_b (1 − σ r_a / r_max)`, plus `(4u + ‖d‖)(T + L)` for the command held stale. The
//!   barrier of the turn away keeps `‖z_σ‖ − ρ − R2 − μ ≥ 0`, a control barrier function of the
//!   lagged plant with the commanded rate as its input.

use crate::GvfError;
use crate::error::non_negative;
use crate::evaluation::{Evaluation, Flags, ObstacleEval};
use crate::guidance::Guidance;
use crate::hybrid::Hybrid;
use crate::hybrid::{DEFAULT_TURN_RATE, turning_clearance};
use crate::level_set::LevelSet;
use crate::math::{Real, heading_vector, lit};
use crate::obstacle::{Circulation, Obstacle, ObstacleState};
use crate::vehicle::VehicleState;

/// What the law knows of the vehicle's turn-rate response and of its own loop: all times in
/// seconds, all `≥ 0`; all zero is the ideal unicycle (and [`Guidance::evaluate_lagged`] is
/// then [`Guidance::evaluate`] bit for bit).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lag<T> {
    time_constant: T,
    reversal_time: T,
    period: T,
    latency: T,
}

impl<T: Real> Lag<T> {
    /// The lag `τ` of the turn rate behind its command (`time_constant`), the time a full
    /// reversal of the rate takes at the vehicle's rate-of-change limit (`reversal_time`: a
    /// fixed-wing's `2 φ_max / p_max`; 0 without a limit), the loop period `T` (`period`, 0 for
    /// continuous evaluation) and the age `L` of the state the law sees (`latency`).
    pub fn new(
        time_constant: T,
        reversal_time: T,
        period: T,
        latency: T,
    ) -> Result<Self, GvfError> {
        Ok(Self {
            time_constant: non_negative(time_constant, "time_constant")?,
            reversal_time: non_negative(reversal_time, "reversal_time")?,
            period: non_negative(period, "period")?,
            latency: non_negative(latency, "latency")?,
        })
    }

    /// The ideal vehicle: no lag, continuous evaluation.
    pub fn none() -> Self {
        Self {
            time_constant: T::zero(),
            reversal_time: T::zero(),
            period: T::zero(),
            latency: T::zero(),
        }
    }

    /// Whether this is the ideal vehicle (every time zero).
    pub fn is_none(&self) -> bool {
        let z = T::zero();
        self.time_constant == z && self.reversal_time == z && self.period == z && self.latency == z
    }

    /// `τ`, s.
    pub fn time_constant(&self) -> T {
        self.time_constant
    }
    /// The loop period `T`, s (0: continuous).
    pub fn period(&self) -> T {
        self.period
    }
    /// The latency `L`, s.
    pub fn latency(&self) -> T {
        self.latency
    }

    /// The lead time `τ_lead = τ + T/2 + L`, s: the lag inverted exactly, the hold's mean delay
    /// `T/2` and the latency by a first-order prediction.
    pub fn lead_time(&self) -> T {
        self.time_constant + self.period * lit(0.5) + self.latency
    }

    /// The settling time the barrier assumes, `τ_b = max(τ, reversal_time)`, s: a rate that
    /// approaches its command at least as fast as a first-order lag of `τ_b`.
    pub fn settle_time(&self) -> T {
        self.time_constant.max(self.reversal_time)
    }

    /// The staleness of a held command, `T + L`, s.
    pub fn stale_time(&self) -> T {
        self.period + self.latency
    }

    /// The barrier's margin `μ = u τ_b (1 − σ r_a / r_max) + (4u + ‖d‖)(T + L)` (m) for a
    /// vehicle of airspeed `u` (m/s) turning at `r_a` (rad/s) about to turn at the full rate
    /// `r_max` in direction `σ`, with drift `‖d‖` (m/s); `sigma_rate` is `σ r_a`, clamped to
    /// `±r_max`.
    ///
    /// The first term bounds the motion of the turning circle's centre while the rate settles
    /// (`‖ż_σ‖ = u (1 − σ r_a / r_max)`, which decays like `e^{−t/τ_b}`); the second how far
    /// the barrier can fall while a command is held (`|ḣ| ≤ 4u + ‖d‖`).
    pub fn margin(&self, speed: T, drift: T, sigma_rate: T, r_max: T) -> T {
        let ratio = (sigma_rate / r_max).min(T::one()).max(-T::one());
        speed * self.settle_time() * (T::one() - ratio)
            + (speed * lit(4.0) + drift) * self.stale_time()
    }
}

impl<T: Real, L: LevelSet<T>, O: AsRef<[Obstacle<T>]>> Guidance<T, L, O> {
    /// The law for a vehicle with turn-rate lag `lag`: [`evaluate`](Self::evaluate) at
    /// `(t, state)`, then the lead `r_c = r + τ_lead ṙ` ([`Lag::lead_time`]) and, for every
    /// `hybrid` obstacle holding a sign, the barrier with the lag's margin ([`Lag::margin`]).
    /// `turn_rate` is the vehicle's measured turn rate `r_a` (rad/s; a gyro's yaw rate, a
    /// fixed-wing's `g tan φ / V`).
    ///
    /// `ṙ` is the difference of the ideal law's rate over `h = T` (or `h = max(τ, L) / 1000` when
    /// `T = 0`) along the motion `η̇ = u m + w`, `ψ̇ = r_a`, the target and the obstacles moving
    /// with time, the latches held. The returned evaluation is `evaluate`'s with `rate` the
    /// command (clamped to `±r_max` with a turn-rate limit; `rate_unlimited` stays the ideal
    /// `r_d`). With [`Lag::none`] this is `evaluate` bit for bit.
    pub fn evaluate_lagged(
        &self,
        lag: &Lag<T>,
        t: T,
        state: &VehicleState<T>,
        turn_rate: T,
        latches: &[ObstacleState],
        out: &mut [ObstacleEval<T>],
    ) -> Evaluation<T> {
        let mut ev = self.evaluate(t, state, latches, out);
        if lag.is_none() {
            return ev;
        }
        let lead = lag.lead_time();
        let mut rate = ev.rate;
        if lead > T::zero() {
            let h = if lag.period > T::zero() {
                lag.period
            } else {
                lag.time_constant.max(lag.latency) * lit(1e-3)
            };
            let m = heading_vector(state.heading);
            let ahead = VehicleState {
                position: state.position + (m * self.speed() + self.wind()) * h,
                heading: state.heading + turn_rate * h,
            };
            let next = self.rate(t + h, &ahead, latches);
            rate += (next - ev.rate) * (lead / h);
        }
        if let Some(r_max) = self.max_turn_rate()
            && rate.abs() > r_max
        {
            ev.flags.saturated = true;
            rate = if rate > T::zero() { r_max } else { -r_max };
        }
        ev.rate = self.lag_barrier(lag, t, state, turn_rate, latches, rate, &mut ev.flags);
        ev
    }

    /// [`update_latches`](Self::update_latches) for the lagged plant: wherever a `hybrid`
    /// obstacle takes a new sign `s` (an encounter begins, or a switch), the sign is kept only
    /// if the lagged barrier of its turn away ([`lag_clearance`](Self::lag_clearance)) is at
    /// least `ρ/4`, or at least the other sign's; otherwise `−s`. The ideal law's override makes
    /// the same choice with the ideal barrier, which under lag can pick a side the vehicle can
    /// no longer turn away from (turning the other way at the full rate it needs about
    /// `2 τ_b` to reverse). `previous` is scratch of the latches' length, overwritten.
    /// Returns whether a `hybrid` obstacle switched.
    pub fn update_latches_lagged(
        &self,
        lag: &Lag<T>,
        t: T,
        state: &VehicleState<T>,
        turn_rate: T,
        latches: &mut [ObstacleState],
        previous: &mut [ObstacleState],
    ) -> bool {
        for (p, l) in previous.iter_mut().zip(latches.iter()) {
            *p = *l;
        }
        let switched = self.update_latches(t, state, latches);
        if lag.is_none() {
            return switched;
        }
        let r_ref = self.barrier_rate_lagged();
        let rho = self.speed() / r_ref;
        for ((o, l), p) in self
            .obstacles()
            .iter()
            .zip(latches.iter_mut())
            .zip(previous.iter())
        {
            let ObstacleState::Hybrid(hs) = *l else {
                continue;
            };
            if p.sign() == Some(hs.sign()) {
                continue;
            }
            let h =
                |s: i8| self.lag_clearance(lag, t, state, turn_rate, o, -lit::<T>(f64::from(s)));
            let (keep, flip) = (h(hs.sign()), h(-hs.sign()));
            if keep < rho * lit(0.25)
                && flip > keep
                && let Some(f) =
                    Hybrid::from_parts(hs.mode(), -hs.sign(), hs.octant(), hs.winding())
            {
                *l = ObstacleState::Hybrid(f);
            }
        }
        switched
    }

    /// The full turn rate the barrier assumes, `r_max` or [`DEFAULT_TURN_RATE`], rad/s.
    fn barrier_rate_lagged(&self) -> T {
        self.max_turn_rate()
            .unwrap_or_else(|| lit(DEFAULT_TURN_RATE))
    }

    /// The lagged barrier `h_L = ‖z_σ‖ − ρ − R2 − μ` (m) of obstacle `o` for the turn in
    /// direction `σ` of a vehicle at `state` turning at `turn_rate`.
    pub fn lag_clearance(
        &self,
        lag: &Lag<T>,
        t: T,
        state: &VehicleState<T>,
        turn_rate: T,
        o: &Obstacle<T>,
        sigma: T,
    ) -> T {
        let r_ref = self.barrier_rate_lagged();
        let u = self.speed();
        let q = state.position - o.center_at(t);
        let drift = (self.wind() - o.velocity()).norm();
        let mu = lag.margin(u, drift, sigma * turn_rate, r_ref);
        let m = heading_vector(state.heading);
        turning_clearance(&q, &m, u / r_ref, sigma, o.repulsive_radius() + mu).0
    }

    /// The barrier filter of every `hybrid` obstacle holding a sign `s` for the lagged plant:
    /// with `σ = −s`, `z_σ = q + σ ρ E m`, `μ` = [`Lag::margin`] and
    /// `h_L = ‖z_σ‖ − ρ − R2 − μ`,
    ///
    /// ```text
    /// ḣ_L = u (1 − σ r_a / r_max) (ẑ_σ · m) + ẑ_σ · d + u σ τ_b ṙ_a / r_max,   τ_b ṙ_a = r_c − r_a
    /// σ r_c ≥ σ r_a − (r_max / u) [α h_L + u (1 − σ r_a / r_max) (ẑ_σ · m) + ẑ_σ · d],   α = r_max
    /// ```
    ///
    /// so that `ḣ_L ≥ −α h_L`; the bound is capped at the full rate, which satisfies it whenever
    /// `h_L ≥ 0` and `d = 0`. Where `h_L < 0` it binds only while `ẑ_σ · m < 0`.
    // The law's inputs, one each.
    #[allow(clippy::too_many_arguments)]
    fn lag_barrier(
        &self,
        lag: &Lag<T>,
        t: T,
        state: &VehicleState<T>,
        turn_rate: T,
        latches: &[ObstacleState],
        mut rate: T,
        flags: &mut Flags,
    ) -> T {
        let tau_b = lag.settle_time();
        let r_ref = self.barrier_rate_lagged();
        let u = self.speed();
        let rho = u / r_ref;
        let m = heading_vector(state.heading);
        for (o, latch) in self.obstacles().iter().zip(latches) {
            if !cfg!(feature = "hybrid") || o.circulation() != Circulation::Hybrid {
                continue;
            }
            let Some(s) = latch.sign() else { continue };
            let sigma: T = -lit::<T>(f64::from(s));
            if sigma * rate >= r_ref {
                continue;
            }
            let q = state.position - o.center_at(t);
            let drift = self.wind() - o.velocity();
            let sigma_ra = (sigma * turn_rate).min(r_ref).max(-r_ref);
            let mu = lag.margin(u, drift.norm(), sigma_ra, r_ref);
            let (h, zh) = turning_clearance(&q, &m, rho, sigma, o.repulsive_radius() + mu);
            let closing = zh.dot(&m);
            if h < T::zero() && closing >= T::zero() {
                // Outside its safe set (a start it cannot guarantee) the barrier binds only
                // while the heading closes on the obstacle, as the ideal one always does: a
                // full-rate turn would otherwise hold the vehicle on its turning circle.
                continue;
            }
            let settle = u * (T::one() - sigma_ra / r_ref);
            let slack = r_ref * h + settle * closing + zh.dot(&drift);
            // `τ_b` cancels from the bound, but it needs `τ_b > 0`: without settling the
            // margin's derivative is not a function of `r_c` (`evaluate`'s barrier applies).
            if tau_b <= T::zero() {
                continue;
            }
            let bound = sigma_ra - slack * r_ref / u;
            let bound = bound.min(r_ref);
            if sigma * rate < bound {
                rate = sigma * bound;
                flags.filtered = true;
            }
        }
        rate
    }
}
