//! What disturbs the loop: Gaussian noise on what the law sees at a tick ([`Noise`]), Dryden
//! turbulence on top of the constant wind ([`Dryden`]), and their seeded generators
//! ([`generator`]), independent per run, vehicle and kind of randomness.

use gvf_core::Vec2;
use rand::{Rng as _, SeedableRng as _};
use rand_chacha::ChaCha8Rng;

/// Gaussian noise on what the law sees at a tick: standard deviations of the position (each
/// axis, m), the heading (rad) and the wind estimate (each axis, m/s).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Noise {
    /// σ of each position axis, m.
    pub position: f64,
    /// σ of the heading, rad.
    pub heading: f64,
    /// σ of each axis of the wind estimate, m/s.
    pub wind: f64,
}

/// A standard normal draw (Box–Muller on two uniform draws).
pub fn gaussian(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>(); // in (0, 1]: ln is finite
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * gvf_core::Real::sincos(std::f64::consts::TAU * u2).1
}

/// The random generator of one vehicle's `kind` of randomness (0: sensor noise, 1: turbulence)
/// in a run of `seed`, stream `stream` (a sweep's run index): independent of the other
/// vehicles, of the other kind and of how runs are split over threads.
pub fn generator(seed: u64, stream: u64, vehicle: usize, kind: u64) -> ChaCha8Rng {
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed.to_le_bytes());
    key[8..16].copy_from_slice(&(vehicle as u64).to_le_bytes());
    key[16..24].copy_from_slice(&kind.to_le_bytes());
    let mut rng = ChaCha8Rng::from_seed(key);
    rng.set_stream(stream);
    rng
}

/// Dryden turbulence (MIL-F-8785C, MIL-HDBK-1797) in the horizontal plane, frozen and flown
/// through at airspeed `u`: the longitudinal gust `u_g` (along the heading) with the spectrum of
/// `σ √(2L/(πu)) / (1 + (L/u) s)`, the lateral `v_g` of `σ √(L/(πu)) (1 + √3 (L/u) s) /
/// (1 + (L/u) s)²`. Discretised at `dt`: `u_g` exactly (a first-order Gauss–Markov process,
/// `x' = a x + σ √(1 − a²) n`, `a = e^(−u dt / L)`), `v_g` as two such cascaded poles and their
/// zero (`y = √3 x₁ + (1 − √3) x₂`) scaled to the variance `σ²` of the discrete process.
#[derive(Clone, Debug)]
pub struct Dryden {
    sigma: f64,
    a: f64,
    /// `σ √(1 − a²)`.
    drive: f64,
    /// Scale of the lateral output to variance `σ²`.
    lateral_scale: f64,
    u: f64,
    x1: f64,
    x2: f64,
    rng: ChaCha8Rng,
}

/// `√3`.
const SQRT_3: f64 = 1.732_050_807_568_877_2;

impl Dryden {
    /// Turbulence of intensity `sigma` (m/s) and scale length `length` (m) flown through at
    /// `speed` (m/s), sampled every `dt` (s), drawn from `rng`; starts from a stationary draw.
    pub fn new(sigma: f64, length: f64, speed: f64, dt: f64, mut rng: ChaCha8Rng) -> Self {
        let a = gvf_core::Real::exponential(-speed * dt / length);
        let drive = (1.0 - a * a).sqrt();
        // Stationary covariance of x1' = a x1 + b n, x2' = a x2 + (1 − a) x1 with b = √(1 − a²)
        // (so var x1 = 1).
        let p11 = 1.0;
        let p12 = a * p11 / (1.0 + a);
        let p22 = (2.0 * a * (1.0 - a) * p12 + (1.0 - a) * (1.0 - a) * p11) / (1.0 - a * a);
        let c = 1.0 - SQRT_3;
        let var = 3.0 * p11 + 2.0 * SQRT_3 * c * p12 + c * c * p22;
        // A stationary start: x1, x2 jointly Gaussian with that covariance (Cholesky).
        let (l11, l21) = (1.0, p12);
        let l22 = (p22 - l21 * l21).max(0.0).sqrt();
        let (n1, n2) = (gaussian(&mut rng), gaussian(&mut rng));
        let u = gaussian(&mut rng);
        Self {
            sigma,
            a,
            drive,
            lateral_scale: sigma / var.sqrt(),
            u,
            x1: l11 * n1,
            x2: l21 * n1 + l22 * n2,
            rng,
        }
    }

    /// The gust now, in the body axes `(along, across)` the heading, m/s.
    pub fn body(&self) -> (f64, f64) {
        (
            self.sigma * self.u,
            self.lateral_scale * (SQRT_3 * self.x1 + (1.0 - SQRT_3) * self.x2),
        )
    }

    /// The gust now in the fixed frame for the heading `psi`, m/s.
    pub fn gust(&self, psi: f64) -> Vec2<f64> {
        let (along, across) = self.body();
        let (s, c) = gvf_core::Real::sincos(psi);
        Vec2::new(along * c - across * s, along * s + across * c)
    }

    /// Advances one sample.
    pub fn advance(&mut self) {
        let a = self.a;
        self.u = a * self.u + self.drive * gaussian(&mut self.rng);
        let x1 = self.x1;
        self.x1 = a * x1 + self.drive * gaussian(&mut self.rng);
        self.x2 = a * self.x2 + (1.0 - a) * x1;
    }
}
