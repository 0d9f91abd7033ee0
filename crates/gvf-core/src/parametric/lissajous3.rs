use crate::GvfError;
use crate::error::{finite, positive};
use crate::math::{Real, Vec3};
use crate::parametric::{Curve3, CurveEval3};

/// A 3-D Lissajous curve, Paparazzi's `lissajous` in 3-D:
///
/// ```text
/// f(w) = [c_x cos(ω_x w + δ_x),  c_y cos(ω_y w + δ_y),  z_0 + c_z cos(ω_z w + δ_z)]
/// ```
///
/// amplitudes `c > 0` (m), frequencies `ω > 0` (rad per unit of `w`), phases `δ` (rad) and the
/// mean altitude `z_0` (m). Its horizontal part stalls (`f′_xy = 0`) where
/// `sin(ω_x w + δ_x) = sin(ω_y w + δ_y) = 0` at once: Paparazzi's default (`ω = 1`, `δ = 0`)
/// is such a back-and-forth segment; a front end refuses it with
/// [`min_horizontal_speed`](crate::parametric::min_horizontal_speed).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: crate::Real + serde::Serialize",
        deserialize = "T: crate::Real + serde::Deserialize<'de>"
    ))
)]
pub struct Lissajous3<T> {
    amplitude: Vec3<T>,
    frequency: Vec3<T>,
    phase: Vec3<T>,
    altitude: T,
}

impl<T: Real> Lissajous3<T> {
    /// The curve of amplitudes `[c_x, c_y, c_z]` (m, `> 0`), frequencies `[ω_x, ω_y, ω_z]` (rad
    /// per unit of `w`, `> 0`), phases `[δ_x, δ_y, δ_z]` (rad) and mean altitude `z_0` (m).
    pub fn new(
        amplitude: Vec3<T>,
        frequency: Vec3<T>,
        phase: Vec3<T>,
        altitude: T,
    ) -> Result<Self, GvfError> {
        for i in 0..3 {
            positive(amplitude[i], "amplitude")?;
            positive(frequency[i], "frequency")?;
            finite(phase[i], "phase")?;
        }
        Ok(Self {
            amplitude,
            frequency,
            phase,
            altitude: finite(altitude, "altitude")?,
        })
    }
}

impl<T: Real> Curve3<T> for Lissajous3<T> {
    #[inline]
    fn eval(&self, w: T) -> CurveEval3<T> {
        let (a, k) = (self.amplitude, self.frequency);
        let mut e = CurveEval3 {
            point: Vec3::new(T::zero(), T::zero(), self.altitude),
            tangent: Vec3::zeros(),
            second: Vec3::zeros(),
        };
        for i in 0..3 {
            let (s, c) = (k[i] * w + self.phase[i]).sincos();
            e.point[i] += a[i] * c;
            e.tangent[i] = -a[i] * k[i] * s;
            e.second[i] = -a[i] * k[i] * k[i] * c;
        }
        e
    }
    fn period(&self) -> Option<T> {
        let k = self.frequency;
        super::common_period(k.x, &[k.y, k.z])
    }
}
