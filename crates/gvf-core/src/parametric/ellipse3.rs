use crate::GvfError;
use crate::error::{finite, positive};
use crate::math::{Real, Vec3, lit};
use crate::parametric::{Curve3, CurveEval3};

/// Paparazzi's 3-D ellipse: the intersection of the vertical cylinder of radius `r` (m) about
/// the target frame's origin with a tilted plane, lowest at `z_low` and highest at `z_high`
/// (m, altitude):
///
/// ```text
/// f(w) = [r cos w,  r sin w,  (z_high + z_low + (z_low − z_high) sin(α − w)) / 2]
/// ```
///
/// with `w` in rad (period `2π`) and `α` (rad) placing the tilt: the lowest point is at
/// `w = α − π/2`. `z_low = z_high` is a level circle. The horizontal speed is `r`, never 0.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TiltedEllipse<T> {
    radius: T,
    z_low: T,
    z_high: T,
    alpha: T,
}

impl<T: Real> TiltedEllipse<T> {
    /// The ellipse on the cylinder of `radius` (m, `> 0`) between the altitudes `z_low ≤ z_high`
    /// (m, finite), its lowest point at the angle `alpha − π/2` (rad, finite).
    pub fn new(radius: T, z_low: T, z_high: T, alpha: T) -> Result<Self, GvfError> {
        let z_low = finite(z_low, "z_low")?;
        let z_high = finite(z_high, "z_high")?;
        if z_low > z_high {
            return Err(GvfError::AltitudeOrder);
        }
        Ok(Self {
            radius: positive(radius, "radius")?,
            z_low,
            z_high,
            alpha: finite(alpha, "alpha")?,
        })
    }
}

impl<T: Real> Curve3<T> for TiltedEllipse<T> {
    #[inline]
    fn eval(&self, w: T) -> CurveEval3<T> {
        let (s, c) = w.sincos();
        let (sa, ca) = (self.alpha - w).sincos();
        let r = self.radius;
        let half = lit::<T>(0.5);
        let dz = self.z_low - self.z_high;
        CurveEval3 {
            point: Vec3::new(r * c, r * s, half * (self.z_high + self.z_low + dz * sa)),
            tangent: Vec3::new(-r * s, r * c, -half * dz * ca),
            second: Vec3::new(-r * c, -r * s, -half * dz * sa),
        }
    }
    fn period(&self) -> Option<T> {
        Some(T::two_pi())
    }
}
