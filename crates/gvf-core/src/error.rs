//! The core's one error type: bad parameters are reported, never panicked on.

use core::fmt;

/// What was wrong with a parameter given to a constructor of the core.
///
/// Every variant names the parameter (`"repulsive_radius"`, `"speed"`, ...), so that a front end
/// can prefix it with its own context (`obstacles[1].repulsive_radius`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum GvfError {
    /// The parameter is NaN or infinite.
    NonFinite(&'static str),
    /// The parameter must be strictly positive.
    NotPositive(&'static str),
    /// The parameter must be zero or positive.
    Negative(&'static str),
    /// The repulsive radius `R2` must be below the reactive radius `R1` (guidance-math.md,
    /// "Obstacles": the reactive circle is the outer one).
    RadiiOrder,
    /// The vehicle is not faster than the target relative to the air, `u ≤ ‖w − v_T‖`, so the
    /// path law's denominator in (19) can vanish (guidance-math.md, "Feasibility").
    SlowerThanTarget,
    /// The vehicle is not faster than an obstacle relative to the air, `u ≤ ‖w − v_i‖`, so the
    /// avoidance law's denominator in (24) can vanish.
    SlowerThanObstacle,
    /// The path direction `s` must be `+1` or `−1`.
    Direction,
    /// The parameter's value needs a cargo feature this build of the core was made without
    /// (`circulation = hybrid` without `hybrid`).
    Unsupported(&'static str),
    /// The angle must not exceed `π/2` (Nelson's approach angle `χ_∞`).
    AboveRightAngle(&'static str),
    /// The length exceeds the largest the scalar type evaluates finitely,
    /// [`Real::MAX_LENGTH`](crate::Real::MAX_LENGTH) (`10⁶` m in `f32`, `10⁵¹` m in `f64`).
    OutOfRange(&'static str),
    /// A trefoil's lobe amplitude `r` must be below its mean radius `R`, so that the curve
    /// never passes through its centre and stays regular (docs/parametric.md).
    AmplitudeOrder,
    /// The parametric curve is not regular (`f′ = 0` somewhere: two consecutive waypoints of a
    /// spline coincide, or a curve stalls), or not finite; the law divides by `‖f′‖`.
    NotRegular(&'static str),
    /// The parameter must be below 1 (the parametric law's singular threshold `δ`).
    NotBelowOne(&'static str),
    /// A 3-D ellipse's lowest altitude above its highest (feature `parametric`: a build
    /// without it has no such variant, and its error text is not linked).
    #[cfg(feature = "parametric")]
    AltitudeOrder,
    /// More entries than the fixed capacity of the type, or fewer than it needs.
    Capacity(&'static str),
    /// A coordination's correction of a closed path's size must be smaller than its mean
    /// radius, `|u| < r̄`, so that the resized path keeps a positive size
    /// ([`Resized`](crate::coordination::Resized)).
    CorrectionOrder,
}

impl GvfError {
    /// The name of the offending parameter.
    pub fn parameter(&self) -> &'static str {
        match self {
            Self::NonFinite(p)
            | Self::NotPositive(p)
            | Self::Negative(p)
            | Self::Unsupported(p)
            | Self::AboveRightAngle(p)
            | Self::OutOfRange(p)
            | Self::NotRegular(p)
            | Self::Capacity(p)
            | Self::NotBelowOne(p) => p,
            Self::AmplitudeOrder => "amplitude",
            Self::CorrectionOrder => "correction",
            #[cfg(feature = "parametric")]
            Self::AltitudeOrder => "z_low",
            Self::RadiiOrder => "repulsive_radius",
            Self::SlowerThanTarget | Self::SlowerThanObstacle => "speed",
            Self::Direction => "direction",
        }
    }

    /// What is wrong with [`parameter`](Self::parameter), without its name.
    pub fn problem(&self) -> &'static str {
        match self {
            Self::NonFinite(_) => "must be a finite number",
            Self::NotPositive(_) => "must be greater than zero",
            Self::Negative(_) => "must not be negative",
            Self::RadiiOrder => "must be smaller than reactive_radius (R1 > R2 > 0)",
            Self::SlowerThanTarget => {
                "the vehicle must be faster than the target relative to the air (u > |w - v_T|)"
            }
            Self::SlowerThanObstacle => {
                "the vehicle must be faster than every obstacle relative to the air (u > |w - v_i|)"
            }
            Self::Direction => "must be +1 or -1",
            Self::Unsupported(_) => "needs a feature this build of gvf-core was made without",
            Self::AboveRightAngle(_) => "must not exceed pi/2 rad",
            Self::OutOfRange(_) => {
                "must not exceed the largest length this precision evaluates (1e6 m in f32, 1e51 m in f64)"
            }
            Self::AmplitudeOrder => "must be smaller than radius (R > r >= 0)",
            #[cfg(feature = "parametric")]
            Self::AltitudeOrder => "must not exceed z_high",
            Self::NotRegular(_) => {
                "must give a finite, regular curve (no stall where f'(w) = 0, no repeated point)"
            }
            Self::NotBelowOne(_) => "must be smaller than 1",
            Self::Capacity(_) => "has a number of entries outside the supported range",
            Self::CorrectionOrder => "must be smaller than the path's mean radius (|u| < r)",
        }
    }
}

impl fmt::Display for GvfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.parameter(), self.problem())
    }
}

impl core::error::Error for GvfError {}

/// Checks that `x` is finite.
pub(crate) fn finite<T: crate::Real>(x: T, name: &'static str) -> Result<T, GvfError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(GvfError::NonFinite(name))
    }
}

/// Checks that `x` is finite and `> 0`.
pub(crate) fn positive<T: crate::Real>(x: T, name: &'static str) -> Result<T, GvfError> {
    if finite(x, name)? > T::zero() {
        Ok(x)
    } else {
        Err(GvfError::NotPositive(name))
    }
}

/// Checks that `x` is finite and `≥ 0`.
pub(crate) fn non_negative<T: crate::Real>(x: T, name: &'static str) -> Result<T, GvfError> {
    if finite(x, name)? >= T::zero() {
        Ok(x)
    } else {
        Err(GvfError::Negative(name))
    }
}

/// Checks that `x` is finite and `|x| ≤ T::MAX_LENGTH` (a length the law evaluates finitely).
pub(crate) fn length<T: crate::Real>(x: T, name: &'static str) -> Result<T, GvfError> {
    if finite(x, name)?.abs() <= T::MAX_LENGTH {
        Ok(x)
    } else {
        Err(GvfError::OutOfRange(name))
    }
}

/// Checks that both components of `v` are [`length`]s.
pub(crate) fn length_vec<T: crate::Real>(
    v: crate::Vec2<T>,
    name: &'static str,
) -> Result<crate::Vec2<T>, GvfError> {
    length(v.x, name)?;
    length(v.y, name)?;
    Ok(v)
}

/// Checks that both components of `v` are finite.
pub(crate) fn finite_vec<T: crate::Real>(
    v: crate::Vec2<T>,
    name: &'static str,
) -> Result<crate::Vec2<T>, GvfError> {
    finite(v.x, name)?;
    finite(v.y, name)?;
    Ok(v)
}
