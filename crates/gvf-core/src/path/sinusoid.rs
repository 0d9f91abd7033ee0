use crate::error::{finite, length, non_negative};
use crate::math::{Mat2, Real, Vec2};
use crate::{GvfError, LevelSet, LevelSetEval};

/// A sinusoid along `x`: `φ(p) = p_y − A sin(k p_x + ϕ)` (m), the paper's case-1 path with
/// `A = 20`, `k = 2π/25` (guidance-math.md, "Paper scenarios").
/// `∇φ = [−A k cos(k p_x + ϕ), 1]ᵀ`, `∇²φ = [[A k² sin(k p_x + ϕ), 0], [0, 0]]`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Sinusoid<T> {
    amplitude: T,
    wavenumber: T,
    phase: T,
}

impl<T: Real> Sinusoid<T> {
    /// Amplitude `A` (m, `≥ 0`), wavenumber `k` (rad/m, `≥ 0`) and phase `ϕ` (rad).
    pub fn new(amplitude: T, wavenumber: T, phase: T) -> Result<Self, GvfError> {
        Ok(Self {
            amplitude: length(non_negative(amplitude, "amplitude")?, "amplitude")?,
            wavenumber: non_negative(wavenumber, "wavenumber")?,
            phase: finite(phase, "phase")?,
        })
    }
    /// `(A, k, ϕ)`.
    pub fn parameters(&self) -> (T, T, T) {
        (self.amplitude, self.wavenumber, self.phase)
    }
}

impl<T: Real> LevelSet<T> for Sinusoid<T> {
    #[inline]
    fn eval(&self, p: &Vec2<T>) -> LevelSetEval<T> {
        let k = self.wavenumber;
        let (s, c) = (k * p.x + self.phase).sincos();
        LevelSetEval {
            value: p.y - self.amplitude * s,
            gradient: Vec2::new(-self.amplitude * k * c, T::one()),
            hessian: Mat2::new(self.amplitude * k * k * s, T::zero(), T::zero(), T::zero()),
        }
    }
}
