//! The plain C structs of the parametric ABI: the configuration, the state (with the virtual
//! coordinate `w` and the altitude) and the evaluation.

/// Which built-in parametric curve `p = f(w)` the law follows (the values of
/// `GvfParametricPath::kind`); 0 is no kind. The first four are planar (`(x, y, w)`), the
/// last three in space (`(x, y, z, w)`, with a climb-rate command).
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GvfParametricKind {
    /// The trefoil `f = (R + r cos(w2 w)) [cos(w1 w), sin(w1 w)]` (m) with `R = radius`,
    /// `r = amplitude[0]` (`0 <= r < R`), `w1 = frequency[0]`, `w2 = frequency[1]`
    /// (`w2 / w1 = 3/2` draws the three lobes).
    GvfPathParametricTrefoil = 1,
    /// `f = [a_x cos(w_x w + d_x), a_y cos(w_y w + d_y)]` (m) with `{a_x, a_y} = amplitude`,
    /// `{w_x, w_y} = frequency` (both `> 0`) and `{d_x, d_y} = phase` (first two entries).
    GvfPathParametricLissajous = 2,
    /// `f = [semi_axes[0] cos w, semi_axes[1] sin w]` (m).
    GvfPathParametricEllipse = 3,
    /// The closed C^2 cubic spline through `waypoints[0 .. n_waypoints]` (m, `3 <= n_waypoints
    /// <= GVF_MAX_WAYPOINTS`, no two consecutive equal), segment `i` on `w` in `[i, i + 1)`.
    GvfPathParametricSpline = 4,
    /// `f = [radius cos w, radius sin w, altitude + rise w]` (m; `rise` m per rad), in space.
    GvfPathParametricHelix = 5,
    /// Paparazzi's tilted ellipse in space, `f = [r cos w, r sin w, z(w)]` (m) with
    /// `z(w) = (high + low + (low - high) sin(alpha - w)) / 2`, `r = radius`,
    /// `{low, high} = z_range`.
    GvfPathParametricEllipse3d = 6,
    /// In space: `f_i = a_i cos(w_i w + d_i)` for `i = x, y, z` (`amplitude`, `frequency`,
    /// `phase`), plus `altitude` on `z` (m).
    GvfPathParametricLissajous3d = 7,
}

/// Which course-rate law flies the field (the values of `GvfParametricConfig::law`).
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GvfParametricLaw {
    /// The paper's law with the field's exact Jacobian (the zero value).
    GvfParametricLawExact = 0,
    /// Paparazzi's `gvf_parametric` law as its code computes it: the curve evaluated at
    /// `paparazzi_beta * direction * w`, the gains taken as Paparazzi's numbers
    /// (docs/parametric.md).
    GvfParametricLawPaparazzi = 1,
}

/// The most waypoints of a `GVF_PATH_PARAMETRIC_SPLINE` (its storage is fixed: no heap).
pub const GVF_MAX_WAYPOINTS: usize = 16;

/// Bit of `GvfParametricEvaluation::flags`: `|climb_rate_unlimited| > max_climb_rate`; the
/// commanded climb rate is the limit. (`GVF_FLAG_SINGULAR` there means the horizontal field
/// `chi_xy` fell below `delta |f'_xy|`: the commands are the bounded ones of the floored
/// denominator.)
pub const GVF_FLAG_CLIMB_SATURATED: u32 = 32;

/// The parametric curve, in the target frame (altitudes absolute). Only the fields of `kind`
/// are read.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfParametricPath<T> {
    /// A `GvfParametricKind` value.
    pub kind: u32,
    /// Number of `waypoints` used (spline).
    pub n_waypoints: u32,
    /// Trefoil: mean radius; helix, 3-D ellipse: the cylinder's radius; m, `> 0`.
    pub radius: T,
    /// Trefoil: `{lobe amplitude, -, -}`; Lissajous: `{a_x, a_y, -}`; 3-D Lissajous: `{a_x,
    /// a_y, a_z}`; m.
    pub amplitude: [T; 3],
    /// Trefoil: `{omega_1, omega_2, -}`; Lissajous (2-D, 3-D): per axis; rad per unit of `w`.
    pub frequency: [T; 3],
    /// Lissajous (2-D, 3-D): per axis, rad.
    pub phase: [T; 3],
    /// Ellipse: semi-axes `{a, b} > 0` along x and y, m.
    pub semi_axes: [T; 2],
    /// 3-D ellipse: `{lowest, highest}` altitude, m (`low <= high`).
    pub z_range: [T; 2],
    /// 3-D ellipse: the tilt, rad (the lowest point at `w = alpha - pi/2`).
    pub alpha: T,
    /// Helix: altitude at `w = 0`; 3-D Lissajous: mean altitude; m.
    pub altitude: T,
    /// Helix: climb per rad of `w`, m (0: a level circle).
    pub rise: T,
    /// The curve flown is `f(pace w)` (nonzero; 1 for `f` itself; negative reverses it).
    pub pace: T,
    /// Spline: the waypoints, m.
    pub waypoints: [[T; 2]; GVF_MAX_WAYPOINTS],
}

/// The gains of the parametric field.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfParametricGains<T> {
    /// `{k_x, k_y, k_z} > 0`: convergence gains of `phi_i = x_i - f_i(w)`, units of `w` per m
    /// (`k_z` read by the kinds in space only).
    pub k: [T; 3],
    /// `k_p2 > 0`: heading-error decay rate, 1/s.
    pub k_p2: T,
    /// `0 < delta < 1`: below `|chi_xy| < delta |f'_xy|` the commands are floored (flag
    /// `GVF_FLAG_SINGULAR`).
    pub delta: T,
    /// `k_climb > 0`: gain of the climb-rate command (kinds in space; 1 flies the field).
    pub k_climb: T,
}

/// Everything of the parametric law.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfParametricConfig<T> {
    /// The curve.
    pub path: GvfParametricPath<T>,
    /// Direction of travel `s`: `+1` (toward increasing `w`) or `-1`.
    pub direction: i32,
    /// A `GvfParametricLaw` value.
    pub law: u32,
    /// The target frame's motion (the frame moves and turns in the plane).
    pub target: crate::types::GvfTarget<T>,
    /// The gains.
    pub gains: GvfParametricGains<T>,
    /// Horizontal airspeed `u > 0`, m/s.
    pub speed: T,
    /// The horizontal wind the guidance assumes, m/s.
    pub wind: [T; 2],
    /// Turn-rate limit, rad/s; `0` for none.
    pub max_turn_rate: T,
    /// Climb-rate limit `|climb| <= max_climb_rate` (descent too), m/s; `0` for none.
    pub max_climb_rate: T,
    /// Paparazzi's law: its `L > 0` (its default 0.1).
    pub paparazzi_l: T,
    /// Paparazzi's law: its `beta > 0` (its default 0.01).
    pub paparazzi_beta: T,
}

/// The state of a vehicle on a parametric path.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfParametricState<T> {
    /// `{x, y, z}`, m (`z`, the altitude, read by the kinds in space only).
    pub position: [T; 3],
    /// `psi`, rad, from +x toward +y.
    pub heading: T,
    /// The virtual coordinate `w`, integrated by the caller: `w += w_dot dt` every tick.
    pub w: T,
}

/// One evaluation of the parametric law.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfParametricEvaluation<T> {
    /// The commanded turn rate, rad/s, counter-clockwise positive (after the limit).
    pub rate: T,
    /// The rate before the limit, rad/s.
    pub rate_unlimited: T,
    /// `dw/dt`, units of `w` per s: what the caller integrates into `w`.
    pub w_dot: T,
    /// The commanded climb rate, m/s, up positive (after the limit; 0 for planar kinds).
    pub climb_rate: T,
    /// The climb rate before the limit, m/s.
    pub climb_rate_unlimited: T,
    /// `f(w)`: the curve point, m (`x, y` in the target frame; `z` 0 for planar kinds).
    pub point: [T; 3],
    /// `phi = p - f(w)`, m (`p` in the target frame; `phi_z` 0 for planar kinds).
    pub error: [T; 3],
    /// The field `{chi_x, chi_y, chi_z, chi_w}` (`chi_z` 0 for planar kinds).
    pub chi: [T; 4],
    /// `GVF_FLAG_SINGULAR`, `GVF_FLAG_INFEASIBLE`, `GVF_FLAG_SATURATED`,
    /// `GVF_FLAG_CLIMB_SATURATED` bits.
    pub flags: u32,
}
