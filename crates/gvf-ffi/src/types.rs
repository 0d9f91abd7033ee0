//! The plain C structs of the ABI: what the caller fills in (configuration, obstacles, state)
//! and what the law writes back (evaluation, per-obstacle part, per-obstacle state).
//!
//! Every struct is generic over the scalar; the header has one copy per precision
//! (`GvfConfigF32`, `GvfConfigF64`, ...). Fields that hold one of a set of values are plain
//! integers on input (a C caller can store any number there; the law checks it and reports
//! `GVF_STATUS_UNKNOWN_VALUE`), and typed enums on output.

/// Which built-in path `phi = 0` the law follows (the values of `GvfPath::kind`).
///
/// 0 is deliberately no kind, so that a zero-initialised configuration fails validation
/// instead of following a line nobody asked for. Each kind is a cargo feature of the library
/// (`line`, `circle`, `ellipse`, `sinusoid`); a kind the library was built without is refused by
/// `gvf_*_init` as unknown.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GvfPathKind {
    /// A straight line through `point` with direction angle `angle`:
    /// `phi = -sin(angle) (x - x0) + cos(angle) (y - y0)` (m, signed distance, positive to the
    /// left of the direction).
    GvfPathLine = 1,
    /// A circle of radius `radius` about the origin: `phi = x^2 + y^2 - radius^2` (m^2), the
    /// paper's case-2 path.
    GvfPathCircle = 2,
    /// An ellipse with semi-axes `semi_axes = {a, b}` along x and y:
    /// `phi = (b/a) x^2 + (a/b) y^2 - a b` (m^2; `a = b = r` is exactly the circle).
    GvfPathEllipse = 3,
    /// A sinusoid along x: `phi = y - amplitude sin(wavenumber x + phase)` (m), the paper's
    /// case-1 path.
    GvfPathSinusoid = 4,
}

/// How an obstacle chooses the direction of its avoidance field (the values of
/// `GvfObstacle::circulation`).
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GvfCirculation {
    /// `s_i = +1`, counter-clockwise: the paper's only choice (and the zero value).
    GvfCirculationCcw = 0,
    /// `s_i = -1`, clockwise.
    GvfCirculationCw = 1,
    /// Chosen per encounter on entering the reactive area, held in the caller's
    /// `GvfObstacleState` until the vehicle is back outside.
    GvfCirculationAuto = 2,
    /// `auto`'s sign plus a circulate mode with hysteresis that removes circling deadlocks and
    /// a turning-circle barrier filter on the rate (docs/hybrid-avoidance.md); its mode, sign
    /// and winding live in the caller's `GvfObstacleState`. A cargo feature of the library
    /// (`hybrid`): a library built without it refuses this value as unknown.
    GvfCirculationHybrid = 3,
}

/// What an obstacle's state holds (the values of `GvfObstacleState::latch`).
#[repr(u8)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GvfLatch {
    /// No sign held (outside the reactive area, or not decided yet): the zero value.
    GvfLatchFree = 0,
    /// `s_i = +1` held.
    GvfLatchCcw = 1,
    /// `s_i = -1` held.
    GvfLatchCw = 2,
    /// A `hybrid` encounter: `mode`, `sign`, `octant` and `winding` of `GvfObstacleState`.
    GvfLatchHybrid = 3,
}

/// The avoidance mode of an obstacle.
#[repr(u8)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GvfMode {
    /// The paper's blend (27)-(29): every circulation but `hybrid`, and `hybrid` outside its
    /// circulate mode (the zero value).
    GvfModeBlend = 0,
    /// `hybrid` only: the pure avoidance field on a circle just outside the reactive circle,
    /// path weight 0.
    GvfModeCirculate = 1,
}

/// Where the vehicle is relative to one obstacle.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GvfRegion {
    /// `phi_o >= 0`: outside the reactive circle; only the path law acts.
    GvfRegionSafe = 0,
    /// `c < phi_o < 0`: between the two circles; the laws are blended.
    GvfRegionReactive = 1,
    /// `phi_o <= c = R2^2 - R1^2`: inside the repulsive circle; only the avoidance law acts.
    GvfRegionRepulsive = 2,
}

/// Bit of `GvfEvaluation::flags`: a degenerate point (a field or gradient shorter than
/// `epsilon`); the affected law held the course (rate 0).
pub const GVF_FLAG_SINGULAR: u32 = 1;
/// Bit of `GvfEvaluation::flags`: the path law's denominator `u m_pr . R^T m` fell below
/// `epsilon u^2` (the target frame outruns the vehicle there); the path law's rate is then the
/// bounded turn toward the heading that restores it, `|r_pd| <= |omega_T| + k_p2`.
pub const GVF_FLAG_INFEASIBLE: u32 = 2;
/// Bit of `GvfEvaluation::flags`: `|r_d| > max_turn_rate`; the commanded rate is the limit.
pub const GVF_FLAG_SATURATED: u32 = 4;
/// Bit of `GvfEvaluation::flags`: a `hybrid` obstacle's barrier filter changed the rate.
pub const GVF_FLAG_FILTERED: u32 = 8;

/// Bit of `GvfEvaluation::flags`: the law was evaluated beyond the magnitudes its precision
/// honours: the position in the target frame beyond `GVF_MAX_LENGTH_F32` / `GVF_MAX_LENGTH_F64`
/// m, an obstacle's `phi_o` overflowed (a moving obstacle gone beyond range), or an
/// intermediate overflowed (then the rate is 0, the course held). No rate is ever NaN.
pub const GVF_FLAG_OUT_OF_RANGE: u32 = 16;

/// The largest length (m) a `float` law evaluates: every length of the configuration (path,
/// offset, target position, obstacle centre and radius) within it, or init returns
/// `GVF_STATUS_OUT_OF_RANGE`; a position beyond it is flagged `GVF_FLAG_OUT_OF_RANGE`.
pub const GVF_MAX_LENGTH_F32: f32 = 1e6;
/// The largest length (m) a `double` law evaluates (as `GVF_MAX_LENGTH_F32`).
pub const GVF_MAX_LENGTH_F64: f64 = 1e51;

// The ABI's limits are the core's.
const _: () = assert!(
    GVF_MAX_LENGTH_F32 == <f32 as gvf_core::Real>::MAX_LENGTH
        && GVF_MAX_LENGTH_F64 == <f64 as gvf_core::Real>::MAX_LENGTH
);

/// The most obstacles one law holds (its storage is fixed: no heap).
pub const GVF_MAX_OBSTACLES: usize = 8;

/// The desired path, in the target frame. Only the fields of `kind` are read; the shape is then
/// placed with its origin at `offset` and its axes rotated by `rotation`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfPath<T> {
    /// A `GvfPathKind` value.
    pub kind: u32,
    /// Circle: radius `r > 0`, m.
    pub radius: T,
    /// Ellipse: semi-axes `{a, b} > 0` along the shape's x and y, m.
    pub semi_axes: [T; 2],
    /// Line: a point on it, m.
    pub point: [T; 2],
    /// Line: direction angle from +x toward +y, rad.
    pub angle: T,
    /// Sinusoid: amplitude `A >= 0`, m.
    pub amplitude: T,
    /// Sinusoid: wavenumber `k >= 0` (`2 pi / wavelength`), rad/m.
    pub wavenumber: T,
    /// Sinusoid: phase, rad.
    pub phase: T,
    /// Offset of the shape's origin in the target frame, m.
    pub offset: [T; 2],
    /// Rotation of the shape's axes relative to the target frame, rad.
    pub rotation: T,
}

/// The target frame's motion: a constant turn (`turn_rate = 0`: constant velocity).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfTarget<T> {
    /// `eta_T(0)`, m.
    pub position: [T; 2],
    /// `v_T(0)`, m/s (turns with the frame when `turn_rate != 0`).
    pub velocity: [T; 2],
    /// `psi_T(0)`, rad.
    pub heading: T,
    /// `omega_T`, rad/s.
    pub turn_rate: T,
}

/// The four gains of the law.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfGains<T> {
    /// `k_p1 >= 0`: convergence of the path field (14), 1/(unit of phi) (case 2: 0.1).
    pub k_p1: T,
    /// `k_p2 > 0`: heading-error decay rate of the path law (19), 1/s.
    pub k_p2: T,
    /// `k_o1 >= 0`: convergence of the avoidance field (21) to the reactive circle, 1/m^2.
    pub k_o1: T,
    /// `k_o2 > 0`: heading-error decay rate of the avoidance law (24), 1/s.
    pub k_o2: T,
}

/// The bump constants of the blend (27)-(29), m^2.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfBlend<T> {
    /// `l_p > 0`, m^2 (paper: 100).
    pub l_p: T,
    /// `l_o > 0`, m^2 (paper: 1).
    pub l_o: T,
}

/// Everything of the law except the obstacles (which come in their own caller-owned array).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfConfig<T> {
    /// The path, in the target frame.
    pub path: GvfPath<T>,
    /// Direction of travel `s`: `+1` (the paper's) or `-1`.
    pub direction: i32,
    /// The target frame's motion.
    pub target: GvfTarget<T>,
    /// The gains.
    pub gains: GvfGains<T>,
    /// The bump constants.
    pub blend: GvfBlend<T>,
    /// Airspeed `u > 0`, m/s.
    pub speed: T,
    /// The wind the guidance assumes, m/s (`{0, 0}` when unknown).
    pub wind: [T; 2],
    /// Turn-rate limit `|r| <= max_turn_rate`, rad/s; `0` for none.
    pub max_turn_rate: T,
    /// Singularity threshold; `0` for the default `sqrt(machine epsilon)`.
    pub epsilon: T,
}

/// A circular obstacle with centre `c_i(t) = center + velocity t` and radii `R1 > R2 > 0`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfObstacle<T> {
    /// `c_i(0)`, m.
    pub center: [T; 2],
    /// `v_i`, m/s.
    pub velocity: [T; 2],
    /// Reactive radius `R1`, m: the avoidance law starts acting inside it.
    pub reactive_radius: T,
    /// Repulsive radius `R2 < R1`, m: inside it only the avoidance law acts.
    pub repulsive_radius: T,
    /// Own `k_o1` (1/m^2), read when `own_gains` is nonzero.
    pub k_o1: T,
    /// Own `k_o2` (1/s), read when `own_gains` is nonzero.
    pub k_o2: T,
    /// A `GvfCirculation` value.
    pub circulation: u32,
    /// Nonzero: use `k_o1`, `k_o2` above instead of the configuration's gains.
    pub own_gains: u8,
}

/// The state of the vehicle: position `eta` (m) and heading `psi` (rad, from +x toward +y).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfState<T> {
    /// `eta`, m.
    pub position: [T; 2],
    /// `psi`, rad.
    pub heading: T,
}

/// One obstacle's state across calls, owned by the caller (one per obstacle, zero-initialised
/// before the first call), written only by `gvf_*_update_states` at each step boundary.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct GvfObstacleState {
    /// A `GvfLatch` value: nothing held, the sign an `auto` obstacle holds, or a `hybrid`
    /// encounter (the fields below are read only then).
    pub latch: u8,
    /// `hybrid`: a `GvfMode` value.
    pub mode: u8,
    /// `hybrid`: the circulation sign held, `+1` or `-1`.
    pub sign: i8,
    /// `hybrid`: octant `0..8` of the bearing from the obstacle at the last step boundary.
    pub octant: u8,
    /// `hybrid`: net octants (`pi/4`) swept round the obstacle in the current mode, `+`
    /// counter-clockwise.
    pub winding: i8,
}

/// One obstacle's part of an evaluation.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfObstacleEval<T> {
    /// `phi_o = |eta - c_i|^2 - R1^2` (7), m^2.
    pub phi_o: T,
    /// `S_p,i` (28): 1 when safe, 0 inside the repulsive circle.
    pub s_p: T,
    /// `r_od,i` (24), rad/s; 0 when safe.
    pub r_od: T,
    /// The circulation sign `s_i` used (`+1` or `-1`).
    pub sign: T,
    /// The avoidance field `m_od,i` (21) in the inertial frame; zero when safe.
    pub m_od: [T; 2],
    /// The region `phi_o` falls in.
    pub region: GvfRegion,
    /// The avoidance mode (`GVF_MODE_CIRCULATE` only for a circulating `hybrid` obstacle).
    pub mode: GvfMode,
}

/// Everything one evaluation of the composite law computed.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GvfEvaluation<T> {
    /// The commanded turn rate `r` (rad/s, counter-clockwise positive): `r_d` after the
    /// turn-rate limit.
    pub rate: T,
    /// `r_d`, the composite rate before the limit, rad/s.
    pub rate_unlimited: T,
    /// The path law's rate `r_pd` (19), rad/s.
    pub r_pd: T,
    /// The dominant obstacle's `r_od` (24), rad/s; 0 when none is active.
    pub r_od: T,
    /// The path weight `W_p = prod_i S_p,i` (28).
    pub s_p: T,
    /// `phi` at the vehicle (the path's level-set value).
    pub phi: T,
    /// `|grad phi|` at the vehicle; `|phi| / |grad phi|` estimates the distance to the path.
    pub grad_norm: T,
    /// The path field `R(psi_T) m_pd` (14) in the inertial frame.
    pub m_pd: [T; 2],
    /// The relative velocity `R(psi_T) m_pr` (13) in the inertial frame, m/s. The heading
    /// error the path law drives to 0 is `atan2(m_pd x m_pr, m_pd . m_pr)` (not computed here:
    /// an `atan2` per call would cost more than the rest of the ABI).
    pub m_pr: [T; 2],
    /// Index of the active obstacle with the largest avoidance weight; -1 when none.
    pub dominant: i32,
    /// `GVF_FLAG_*` bits.
    pub flags: u32,
}
