use crate::GvfError;
use crate::error::{finite, positive};
use crate::math::{Real, Vec3};
use crate::parametric::{Curve3, CurveEval3};

/// A helix about the vertical axis through the target frame's origin:
///
/// ```text
/// f(w) = [r cos w,  r sin w,  z_0 + c w]
/// ```
///
/// radius `r > 0` (m), altitude `z_0` at `w = 0` (m) and rise `c` (m per rad: the climb per
/// turn is `2π c`; negative descends, 0 is a level circle). Open (no period); its horizontal
/// speed is `r`, and its flight-path angle `atan(c / r)`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Helix<T> {
    radius: T,
    altitude: T,
    rise: T,
}

impl<T: Real> Helix<T> {
    /// The helix of `radius` (m, `> 0`) from `altitude` (m) rising `rise` (m per rad, finite).
    pub fn new(radius: T, altitude: T, rise: T) -> Result<Self, GvfError> {
        Ok(Self {
            radius: positive(radius, "radius")?,
            altitude: finite(altitude, "altitude")?,
            rise: finite(rise, "rise")?,
        })
    }
}

impl<T: Real> Curve3<T> for Helix<T> {
    #[inline]
    fn eval(&self, w: T) -> CurveEval3<T> {
        let (s, c) = w.sincos();
        let r = self.radius;
        CurveEval3 {
            point: Vec3::new(r * c, r * s, self.altitude + self.rise * w),
            tangent: Vec3::new(-r * s, r * c, self.rise),
            second: Vec3::new(-r * c, -r * s, T::zero()),
        }
    }
}
