"""Typed stubs of the compiled module ``gvf._gvf`` (re-exported by ``gvf``).

Units: positions in m, angles in rad (from +x toward +y), rates in rad/s, speeds in m/s, level-set
values ``phi`` in the path's own unit (m² for circles and ellipses, m for lines and sinusoids).
Errors: bad values raise ``ValueError`` whose message starts with the parameter's name
(``"repulsive_radius: must be smaller than reactive_radius ..."``); wrong types raise
``TypeError``. Numbers may be Python or NumPy scalars, pairs tuples, lists or NumPy arrays.

Values: the parameter classes (paths, ``Target``, ``Obstacle``, ``Gains``, ``Blend``,
``Guidance``) and ``Scenario`` compare equal by value, pickle and copy (so ``multiprocessing``
and Dask can ship them), and the parameter classes print as the Python call that builds them.
"""

from __future__ import annotations

import os
from typing import Any, final, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
from typing_extensions import Self, disjoint_base
import numpy.typing as npt

__version__: str

_ArrayLike = Union[float, Sequence[float], npt.NDArray[Any]]
_Vec2 = Tuple[float, float]
#: A pair accepted as input: a tuple, a list or a NumPy array of shape (2,).
_PairLike = Union[Tuple[float, float], Sequence[float], npt.NDArray[Any]]
_Latches = Optional[Sequence[Optional[int]]]

class ScenarioError(ValueError):
    """A scenario that cannot be read or run; the message starts with the key, e.g.
    ``obstacles[1].repulsive_radius: ...``."""

@disjoint_base
class Path:
    """The base class of every path: a C² level-set function ``φ(p)`` (target-frame
    coordinates, m) whose zero set is the path, placed by ``offset`` (m) and ``rotation`` (rad)."""

    @property
    def offset(self) -> _Vec2:
        """Offset of the shape's origin in the target frame, m."""
    @property
    def rotation(self) -> float:
        """Rotation of the shape's axes in the target frame, rad."""
    def eval(self, x: _ArrayLike, y: _ArrayLike) -> Tuple[Any, npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """``(φ, ∇φ, ∇²φ)`` at target-frame point(s) ``(x, y)`` (m).

        Scalars give ``(float, ndarray (2,), ndarray (2, 2))``; arrays (broadcast together) give
        ``φ`` of their shape ``S``, ``∇φ`` of shape ``S + (2,)`` and ``∇²φ`` of shape ``S + (2, 2)``.
        """

@final
class Line(Path):
    """A straight line through ``point`` (m) with direction angle ``angle`` (rad):
    ``φ = −sin θ (x − x₀) + cos θ (y − y₀)``, the signed distance (m). With direction ``+1`` the
    field travels it against its angle."""

    def __new__(
        cls, point: _PairLike = (0.0, 0.0), angle: float = 0.0, *, offset: _PairLike = (0.0, 0.0), rotation: float = 0.0) -> Self: ...
    def __getnewargs_ex__(self) -> Tuple[Tuple[Any, ...], Dict[str, Any]]:
        """The arguments that rebuild it (pickling, ``copy``), defaults left out."""
    @property
    def point(self) -> _Vec2:
        """A point on the line, m."""
    @property
    def angle(self) -> float:
        """Direction angle, rad."""

@final
class Circle(Path):
    """A circle of radius ``radius`` (m) about the shape origin: ``φ = x² + y² − r²`` (m²), the
    paper's case-2 path. Direction ``+1`` circulates counter-clockwise."""

    def __new__(
        cls, radius: float, *, offset: _PairLike = (0.0, 0.0), rotation: float = 0.0) -> Self: ...
    def __getnewargs_ex__(self) -> Tuple[Tuple[Any, ...], Dict[str, Any]]:
        """The arguments that rebuild it (pickling, ``copy``), defaults left out."""
    @property
    def radius(self) -> float:
        """Radius, m."""

@final
class Ellipse(Path):
    """An ellipse with semi-axes ``a`` (along x) and ``b`` (along y), m:
    ``φ = (b/a) x² + (a/b) y² − a b`` (m²; equals the circle's ``φ`` when ``a = b``)."""

    def __new__(
        cls, a: float, b: float, *, offset: _PairLike = (0.0, 0.0), rotation: float = 0.0) -> Self: ...
    def __getnewargs_ex__(self) -> Tuple[Tuple[Any, ...], Dict[str, Any]]:
        """The arguments that rebuild it (pickling, ``copy``), defaults left out."""
    @property
    def a(self) -> float:
        """Semi-axis along x, m."""
    @property
    def b(self) -> float:
        """Semi-axis along y, m."""

@final
class Sinusoid(Path):
    """A sinusoid along x: ``φ = y − A sin(k x + ϕ)`` (m), the paper's case-1 path (``A = 20``,
    wavelength 25 m). Give exactly one of ``wavenumber`` (rad/m) and ``wavelength`` (m, ``k = 2π/λ``)."""

    def __new__(
        cls,
        amplitude: float,
        wavenumber: Optional[float] = None,
        wavelength: Optional[float] = None,
        phase: float = 0.0,
        *,
        offset: _PairLike = (0.0, 0.0),
        rotation: float = 0.0,
    ) -> Self: ...
    def __getnewargs_ex__(self) -> Tuple[Tuple[Any, ...], Dict[str, Any]]:
        """The arguments that rebuild it (pickling, ``copy``), defaults left out."""
    @property
    def amplitude(self) -> float:
        """Amplitude ``A``, m."""
    @property
    def wavenumber(self) -> float:
        """Wavenumber ``k``, rad/m."""
    @property
    def wavelength(self) -> float:
        """Wavelength ``2π/k``, m (infinite when ``k = 0``)."""
    @property
    def phase(self) -> float:
        """Phase ``ϕ``, rad."""

@final
class Expr(Path):
    """A formula path ``φ(x, y) = 0``, e.g. ``Expr("y - A*sin(2*pi*x/L)", {"A": 20, "L": 25})``,
    with exact gradient and Hessian (gvf-expr: ``+ - * / ^``, ``sin cos tan asin acos atan sinh
    cosh tanh exp ln sqrt atan2 hypot pow``, constants ``pi``, ``e``). Syntax errors raise
    ``ValueError("phi: ...")``, bad parameters ``ValueError("params: ...")``."""

    def __new__(
        cls, phi: str, params: Optional[Mapping[str, float]] = None, *, offset: _PairLike = (0.0, 0.0), rotation: float = 0.0) -> Self: ...
    def __getnewargs_ex__(self) -> Tuple[Tuple[Any, ...], Dict[str, Any]]:
        """The arguments that rebuild it (pickling, ``copy``), defaults left out."""
    @property
    def phi(self) -> str:
        """The formula, as given."""
    @property
    def params(self) -> Dict[str, float]:
        """The parameters, by name."""

@final
class Parametric:
    """A parametric path ``p = f(w)`` and the singularity-free field's law that flies it
    (docs/parametric.md): in the plane (``(x, y, w)``: a turn rate and ``ẇ``) or in space
    (``(x, y, z, w)``: also a climb rate). The virtual coordinate ``w`` is part of the state.

    ``kind`` and its ``params``: ``"trefoil"`` (``radius``, ``amplitude``, ``w1``, ``w2``),
    ``"lissajous"`` (``amplitude``, ``frequency``, ``phase``: pairs), ``"ellipse"`` (``a``,
    ``b``), ``"spline"`` (``waypoints``: 3 to 64 ``(x, y)`` pairs, a closed C² spline), in
    space ``"helix"`` (``radius``, ``altitude``, ``rise``), ``"ellipse3d"`` (Paparazzi's tilted
    ellipse: ``radius``, ``z_low``, ``z_high``, ``alpha``), ``"lissajous3d"`` (``amplitude``,
    ``frequency``, ``phase``: triples, ``altitude``); or ``"formula"`` with ``x``, ``y`` (and
    ``z`` in space) formulas in ``w`` (gvf-expr, exact derivatives) and ``params`` their named
    constants. The curve flown is ``f(pace w)``, in the frame of ``target``; ``k`` holds
    ``(k_x, k_y)`` (``(k_x, k_y, k_z)`` in space; units of ``w`` per m, default 0.01 each),
    ``k_p2`` (1/s), ``delta`` (the singular threshold, ``0 < delta < 1``), ``k_climb``.
    ``law="paparazzi"`` computes Paparazzi's ``gvf_parametric`` law as its code does (the curve
    at ``paparazzi_beta * direction * w``, times ``pace``, then left at 1; the gains as its
    numbers). Bad values raise
    ``ValueError`` naming the key (``"params.radius: must be greater than zero"``,
    ``"params.phase: must give a regular curve ..."`` for a curve that stalls). Not picklable."""

    def __new__(
        cls,
        kind: str,
        params: Optional[Mapping[str, Any]] = None,
        *,
        x: Optional[str] = None,
        y: Optional[str] = None,
        z: Optional[str] = None,
        pace: float = 1.0,
        k: Optional[Sequence[float]] = None,
        k_p2: float = 1.0,
        delta: float = 0.1,
        k_climb: float = 1.0,
        direction: int = 1,
        law: str = "exact",
        paparazzi_l: float = 0.1,
        paparazzi_beta: float = 0.01,
        target: Optional[Target] = None,
        speed: float = 1.0,
        wind: _PairLike = (0.0, 0.0),
        max_turn_rate: Optional[float] = None,
        max_climb_rate: Optional[float] = None,
    ) -> Self: ...
    def course_rate(
        self, t: float, x: float, y: float, psi: float, w: float, z: Optional[float] = None
    ) -> Dict[str, Any]:
        """The law at time ``t`` (s), position ``(x, y)`` (m; altitude ``z``, m, for a curve in
        space, absent in the plane), heading ``psi`` (rad) and virtual coordinate ``w``: a dict
        with ``rate``, ``rate_unlimited`` (rad/s), ``w_dot`` (units of ``w`` per s),
        ``climb_rate``, ``climb_rate_unlimited`` (m/s, 0 in the plane), ``point`` (``f(w)``),
        ``error`` (``p − f(w)``, target frame; 3 entries, ``z`` 0 in the plane), ``chi``
        (``(χ_x, χ_y, χ_z, χ_w)``) and the flags ``singular`` (the horizontal field is below
        ``delta |f′_xy|``: the commands are the bounded ones), ``infeasible``, ``saturated``,
        ``climb_saturated``."""
    def course_rates(
        self,
        t: _ArrayLike,
        x: _ArrayLike,
        y: _ArrayLike,
        psi: _ArrayLike,
        w: _ArrayLike,
        z: Optional[_ArrayLike] = None,
    ) -> Dict[str, npt.NDArray[Any]]:
        """The law on many states: ``t``, ``x``, ``y``, ``psi``, ``w`` (and ``z`` in space)
        broadcast together to a shape ``S`` (a grid with ``w``); a dict of arrays of shape
        ``S``: ``rate``, ``rate_unlimited``, ``w_dot``, ``climb_rate``,
        ``climb_rate_unlimited``, ``point_x``, ``point_y``, ``point_z``, ``error_x``,
        ``error_y``, ``error_z``, ``chi_x``, ``chi_y``, ``chi_z``, ``chi_w`` (float64) and
        ``singular``, ``infeasible``, ``saturated``, ``climb_saturated`` (bool), each state as
        ``course_rate`` gives it. The GIL is released; non-finite inputs raise ``ValueError``."""
    def points(self, w: _ArrayLike) -> npt.NDArray[np.float64]:
        """The curve flown at ``w`` (shape ``S``): points of shape ``S + (2,)``, or
        ``S + (3,)`` in space (target frame, m): to draw the path."""
    def nearest_w(
        self,
        x: float,
        y: float,
        z: Optional[float] = None,
        *,
        t: float = 0.0,
        start: Optional[float] = None,
        stop: Optional[float] = None,
        samples: int = 4096,
    ) -> float:
        """A start for ``w``: the value among ``samples + 1`` evenly spaced in ``[start, stop]``
        (default: one period from 0, or ``2π / |pace|`` for an open curve) whose curve point is
        nearest to the vehicle at time ``t`` (in space by the 3-D distance)."""
    @property
    def kind(self) -> str:
        """The curve's kind, as given."""
    @property
    def dimension(self) -> int:
        """2 for a planar curve, 3 for a curve in space."""
    @property
    def period(self) -> Optional[float]:
        """The period of the curve flown in units of ``w``, or ``None`` (open or not known)."""

@final
class FrameState:
    """The target frame at one instant (from ``Target.state_at``)."""

    @property
    def position(self) -> _Vec2:
        """``η_T``, m."""
    @property
    def velocity(self) -> _Vec2:
        """``v_T``, m/s."""
    @property
    def acceleration(self) -> _Vec2:
        """``v̇_T``, m/s²."""
    @property
    def heading(self) -> float:
        """``ψ_T``, rad."""
    @property
    def turn_rate(self) -> float:
        """``ω_T``, rad/s."""

@final
class Target:
    """How the target frame moves: position ``η_T(0)`` (m), velocity ``v_T(0)`` (m/s), frame
    heading ``ψ_T(0)`` (rad) and constant turn rate ``ω_T`` (rad/s); the velocity turns with the
    frame."""

    def __new__(
        cls, position: _PairLike = (0.0, 0.0), velocity: _PairLike = (0.0, 0.0), heading: float = 0.0, turn_rate: float = 0.0) -> Self: ...
    def __getnewargs_ex__(self) -> Tuple[Tuple[Any, ...], Dict[str, Any]]:
        """The arguments that rebuild it (pickling, ``copy``), defaults left out."""
    def state_at(self, t: float) -> FrameState:
        """The exact state of the frame at time ``t`` (s)."""
    @property
    def position(self) -> _Vec2:
        """``η_T(0)``, m."""
    @property
    def velocity(self) -> _Vec2:
        """``v_T(0)``, m/s."""
    @property
    def heading(self) -> float:
        """``ψ_T(0)``, rad."""
    @property
    def turn_rate(self) -> float:
        """``ω_T``, rad/s."""

@final
class Obstacle:
    """A circular obstacle: centre ``c(0)`` (m) moving at constant ``velocity`` (m/s), reactive
    radius ``R1`` > repulsive radius ``R2`` > 0 (m), circulation ``"ccw"`` (the paper's), ``"cw"``
    or ``"auto"`` (chosen per encounter), and optionally its own ``k_o1``, ``k_o2`` (else the
    guidance's)."""

    def __new__(
        cls,
        center: _PairLike,
        reactive_radius: float,
        repulsive_radius: float,
        velocity: _PairLike = (0.0, 0.0),
        circulation: str = "ccw",
        k_o1: Optional[float] = None,
        k_o2: Optional[float] = None,
    ) -> Self: ...
    def __getnewargs_ex__(self) -> Tuple[Tuple[Any, ...], Dict[str, Any]]:
        """The arguments that rebuild it (pickling, ``copy``), defaults left out."""
    @property
    def center(self) -> _Vec2:
        """``c(0)``, m."""
    def center_at(self, t: float) -> _Vec2:
        """``c(t) = c(0) + v t``, m."""
    @property
    def velocity(self) -> _Vec2:
        """``v``, m/s."""
    @property
    def reactive_radius(self) -> float:
        """``R1``, m."""
    @property
    def repulsive_radius(self) -> float:
        """``R2``, m."""
    @property
    def circulation(self) -> str:
        """``"ccw"``, ``"cw"`` or ``"auto"``."""
    @property
    def k_o1(self) -> Optional[float]:
        """Own ``k_o1``, if given."""
    @property
    def k_o2(self) -> Optional[float]:
        """Own ``k_o2``, if given."""

@final
class Gains:
    """The gains: ``k_p1`` (path field convergence, ≥ 0), ``k_p2`` (heading-error decay, 1/s,
    > 0), ``k_o1`` (avoidance field convergence, 1/m², ≥ 0), ``k_o2`` (1/s, > 0). Defaults: the
    paper's case 2."""

    def __new__(
        cls, k_p1: float = 0.1, k_p2: float = 1.0, k_o1: float = 0.1, k_o2: float = 1.0) -> Self: ...
    def __getnewargs_ex__(self) -> Tuple[Tuple[Any, ...], Dict[str, Any]]:
        """The arguments that rebuild it (pickling, ``copy``), defaults left out."""
    @property
    def k_p1(self) -> float:
        """``k_p1``."""
    @property
    def k_p2(self) -> float:
        """``k_p2``, 1/s."""
    @property
    def k_o1(self) -> float:
        """``k_o1``, 1/m²."""
    @property
    def k_o2(self) -> float:
        """``k_o2``, 1/s."""

@final
class Blend:
    """The bump constants ``l_p``, ``l_o`` (m², > 0) of the blending (27)–(29). Defaults: the
    paper's."""

    def __new__(
        cls, l_p: float = 100.0, l_o: float = 1.0) -> Self: ...
    def __getnewargs_ex__(self) -> Tuple[Tuple[Any, ...], Dict[str, Any]]:
        """The arguments that rebuild it (pickling, ``copy``), defaults left out."""
    @property
    def l_p(self) -> float:
        """``l_p``, m²."""
    @property
    def l_o(self) -> float:
        """``l_o``, m²."""
    def path_weight(self, phi_o: float, c: float) -> float:
        """The path weight ``S_p`` (28) for ``phi_o`` and the repulsive level ``c = R2² − R1²``."""

@final
class ObstacleEvaluation:
    """One obstacle's part of an evaluation."""

    @property
    def phi_o(self) -> float:
        """``φ_o = ‖η − c‖² − R1²``, m²."""
    @property
    def region(self) -> str:
        """``"safe"``, ``"reactive"`` or ``"repulsive"``."""
    @property
    def s_p(self) -> float:
        """``S_p,i``: 1 when safe, 0 inside the repulsive circle."""
    @property
    def r_od(self) -> float:
        """``r_od,i``, rad/s (0 when safe)."""
    @property
    def sign(self) -> float:
        """The circulation sign ``s_i`` used, ±1."""
    @property
    def m_od(self) -> _Vec2:
        """The avoidance field ``m_od,i`` (zero when safe)."""

@final
class Evaluation:
    """Everything one evaluation of the composite law computed."""

    @property
    def rate(self) -> float:
        """The commanded turn rate ``r`` (after the optional limit), rad/s."""
    @property
    def rate_unlimited(self) -> float:
        """``r_d``, the composite rate before the limit, rad/s."""
    @property
    def r_pd(self) -> float:
        """The path law's rate ``r_pd``, rad/s."""
    @property
    def r_od(self) -> float:
        """The dominant obstacle's ``r_od``, rad/s (0 when none)."""
    @property
    def dominant(self) -> Optional[int]:
        """Index of the dominant obstacle, −1 when none."""
    @property
    def w_p(self) -> float:
        """The path weight ``W_p = Π_i S_p,i`` (``S_p`` with one obstacle)."""
    @property
    def phi(self) -> float:
        """``φ`` at the vehicle."""
    @property
    def distance(self) -> float:
        """Distance estimate ``|φ| / ‖∇φ‖``, m; null where ``∇φ = 0``."""
    @property
    def heading_error(self) -> float:
        """Angle from ``m_pd`` to ``m_pr``, rad."""
    @property
    def m_pd(self) -> _Vec2:
        """The path field ``m_pd`` (in ``I``)."""
    @property
    def m_pr(self) -> _Vec2:
        """The relative velocity ``m_pr`` (in ``I``), m/s."""
    @property
    def singular(self) -> bool:
        """A degenerate point: the affected law held the course."""
    @property
    def infeasible(self) -> bool:
        """The path law's denominator was clamped."""
    @property
    def saturated(self) -> bool:
        """The commanded rate is the turn-rate limit."""
    @property
    def filtered(self) -> bool:
        """A ``hybrid`` obstacle's barrier filter changed the commanded rate."""
    @property
    def switched(self) -> bool:
        """A ``hybrid`` obstacle switched mode (or sign) at the step boundary before this
        evaluation."""
    @property
    def out_of_range(self) -> bool:
        """The law evaluated beyond the magnitudes ``f64`` honours (the position or an obstacle
        beyond 10⁵¹ m from the target frame's origin, or an intermediate that
        overflowed): the numbers are the law's beyond its stated precision, the rate 0 where an
        intermediate overflowed. Not a column of the log."""
    @property
    def obstacles(self) -> List[ObstacleEvaluation]:
        """Per obstacle, in order."""

@final
class Guidance:
    """The composite guidance law for one vehicle: ``path`` in the frame of ``target``, avoiding
    ``obstacles``, for airspeed ``speed`` (m/s) in the wind ``wind`` (m/s) the guidance assumes,
    direction ``+1`` (the paper's) or ``−1``, and an optional turn-rate limit (rad/s)."""

    def __new__(
        cls,
        path: Path,
        target: Optional[Target] = None,
        obstacles: Sequence[Obstacle] = ...,
        gains: Optional[Gains] = None,
        blend: Optional[Blend] = None,
        speed: float = 1.0,
        wind: _PairLike = (0.0, 0.0),
        direction: int = 1,
        max_turn_rate: Optional[float] = None,
    ) -> Self: ...
    def __getnewargs_ex__(self) -> Tuple[Tuple[Any, ...], Dict[str, Any]]:
        """The arguments that rebuild it (pickling, ``copy``), defaults left out."""
    def course_rate(self, t: float, x: float, y: float, psi: float, latches: _Latches = None) -> Evaluation:
        """The composite law at time ``t`` (s) for position ``(x, y)`` (m) and heading ``psi`` (rad).

        ``latches`` (one per obstacle: ``1`` ccw held, ``-1`` cw held, ``0`` or ``None`` free) are
        the held signs of ``"auto"`` obstacles, as ``update_latches`` returns them; by default all
        free (an ``"auto"`` obstacle then uses the sign of this very state).
        """
    def update_latches(self, t: float, x: float, y: float, psi: float, latches: _Latches = None) -> List[int]:
        """The ``"auto"`` circulation latches after a step boundary at ``(t, x, y, psi)``: inside
        a reactive area with no sign held, the sign is latched; outside, released. Returns the
        new latches (``1``, ``-1`` or ``0`` per obstacle)."""
    def course_rates(
        self,
        t: _ArrayLike,
        x: _ArrayLike,
        y: _ArrayLike,
        psi: _ArrayLike,
        *,
        threads: Optional[int] = None,
        fields: Union[str, Sequence[str], None] = None,
    ) -> Dict[str, npt.NDArray[Any]]:
        """The law for many states at once: ``x``, ``y``, ``psi`` (and ``t``, a scalar or an
        array) broadcast together to a shape ``S``; returns a dict of arrays of shape ``S``:
        ``rate``, ``rate_unlimited``, ``r_pd``, ``r_od``, ``dominant`` (int64, -1 for none),
        ``w_p`` (``W_p``), ``phi``, ``distance``, ``heading_error``, ``m_pd_x``, ``m_pd_y``,
        ``m_pr_x``, ``m_pr_y``, ``singular``, ``infeasible``, ``saturated``, ``filtered``,
        ``switched`` (bool; ``switched`` always ``False``: no step boundary); the field to draw: ``psi_d`` (rad),
        the heading the composite field points to (each law's zero-heading-error heading blended
        with the law's weights; where only the path law acts, flying ``psi_d`` makes
        ``heading_error`` 0) and ``course_x``, ``course_y``, the unit ground course flying
        ``psi_d`` in the guidance's wind gives (NaN where the field vanishes); and per obstacle,
        of shape ``S + (n_obstacles,)``: ``phi_o``, ``region`` (uint8: 0 safe, 1 reactive,
        2 repulsive), ``obstacle_s_p`` (``S_p,i``), ``m_od_x``, ``m_od_y``. ``fields`` (a name
        or a list of names) keeps only those (faster: ``heading_error`` costs an ``atan2``).
        Every state is evaluated with all latches free, exactly as ``course_rate`` with
        ``latches=None``.

        The GIL is released; batches above 20 000 states are split over ``threads`` threads
        (default: the available cores; results do not depend on it). Non-finite inputs raise
        ``ValueError``; a formula path that is not finite somewhere gives NaN there.
        """
    @property
    def path(self) -> Path:
        """The path."""
    @property
    def target(self) -> Target:
        """The target motion."""
    @property
    def obstacles(self) -> List[Obstacle]:
        """The obstacles; ``k_o1`` and ``k_o2`` are ``None`` where the guidance's gains apply."""
    @property
    def gains(self) -> Gains:
        """The gains."""
    @property
    def blend(self) -> Blend:
        """The bump constants."""
    @property
    def speed(self) -> float:
        """Airspeed ``u``, m/s."""
    @property
    def wind(self) -> _Vec2:
        """The wind the guidance assumes, m/s."""
    @property
    def direction(self) -> int:
        """Direction of travel ``s``, ``1`` or ``-1``."""
    @property
    def max_turn_rate(self) -> Optional[float]:
        """Turn-rate limit, rad/s, or ``None``."""

@final
class Scenario:
    """A validated scenario (the TOML schema of ``scenarios/README.md``), ready to run."""

    @staticmethod
    def from_toml(source: Union[str, os.PathLike[str]]) -> Scenario:
        """Reads a scenario: ``source`` is a path (str or ``os.PathLike``) of an existing TOML
        file, or else TOML text. Errors are ``gvf.ScenarioError`` (a ``ValueError``) naming the
        key; a missing file is ``FileNotFoundError``."""
    @staticmethod
    def from_dict(d: Mapping[str, Any]) -> Scenario:
        """A scenario from a dict with the structure of the TOML file (as ``to_dict`` returns
        it). Errors name the key (``obstacles[1].repulsive_radius: ...``)."""
    def to_dict(self) -> Dict[str, Any]:
        """The scenario as a dict (the structure of the TOML file, defaults filled in)."""
    @property
    def name(self) -> str:
        """Its name."""
    @property
    def description(self) -> str:
        """Its description."""
    @property
    def warnings(self) -> List[str]:
        """Validation warnings (e.g. overlapping reactive areas)."""
    @property
    def source(self) -> str:
        """The TOML text it came from (for a dict, its TOML rendering)."""
    @property
    def vehicle_names(self) -> List[str]:
        """The vehicles' names, in order."""
    @property
    def obstacle_names(self) -> List[str]:
        """The obstacles' names, in order (``O1``, ``O2``, ... when unnamed)."""
    def path_polylines(self, t: float = 0.0) -> List[npt.NDArray[np.float64]]:
        """The path's zero level set in the world frame at time ``t`` (s): a list of ``(N, 2)``
        arrays (m), closed curves repeating their first point, drawn over the scenario's view
        box as the CLI's plot and the MCAP scene draw it."""
    def guidance(self, vehicle: Union[int, str, None] = None) -> Guidance:
        """The guidance law of one vehicle (by index or name), for ``course_rate(s)``."""
    def run(self, *, signals: bool = True, threads: Optional[int] = None) -> RunResult:
        """Runs every vehicle in closed loop (the GIL released) and returns the logged signals
        and the report, the same as ``gvf-cli run``. ``signals=False`` keeps the report only
        (O(1) memory per vehicle; no signals and no log). The vehicles run in parallel on a
        pool of ``threads`` threads (default: one per core); the result does not depend on it."""

@final
class VehicleResult:
    """One vehicle's run: its name, its logged signals and its part of the report."""

    @property
    def name(self) -> str:
        """The vehicle's name."""
    @property
    def signals(self) -> Dict[str, npt.NDArray[Any]]:
        """Every logged signal as a 1-D NumPy array, one entry per sample: the fields of the
        log's sample row (the MCAP state message) flattened: ``t``, ``x``, ``y``, ``psi``,
        ``rate``, ``rate_unlimited``, ``r_pd``, ``r_od``, ``dominant`` (int64, -1 none),
        ``w_p`` (``W_p``), ``phi``, ``distance`` (NaN where the log has null), ``heading_error``,
        ``m_pd_x``, ``m_pd_y``, ``m_pr_x``, ``m_pr_y``, ``singular``, ``infeasible``,
        ``saturated``, ``filtered``, ``switched`` (bool), and per obstacle ``O`` (named as in
        ``Scenario.obstacle_names``): ``phi_o[O]``, ``region[O]`` (str: ``"safe"``,
        ``"reactive"``, ``"repulsive"``), ``s_p[O]`` (``S_p,i``), ``r_od[O]``, ``sign[O]``, ``center_x[O]``,
        ``center_y[O]``, ``clearance_m[O]`` (m to the repulsive circle), ``mode[O]`` (str:
        ``"blend"``, ``"circulate"``); for a parametric path (``[path] kind = "parametric"``)
        also ``w`` (the virtual coordinate), ``w_dot``, ``point_x``, ``point_y`` (the curve
        point ``g(w)``, m) and ``chi_w``, with ``phi`` and ``distance`` the distance to
        ``g(w)``. All 1-D, so ``pandas.DataFrame(signals)`` works."""
    def to_pandas(self) -> Any:
        """The signals as a ``pandas.DataFrame``, one row per sample (needs pandas)."""
    @property
    def report(self) -> Dict[str, Any]:
        """This vehicle's part of the report (``name``, ``objectives``, ``metrics``)."""
    def __getitem__(self, key: str, /) -> npt.NDArray[Any]:
        """``signals[key]``."""

@final
class RunResult:
    """The result of ``Scenario.run()``."""

    @property
    def report(self) -> Dict[str, Any]:
        """The report as a dict: the same as the JSON of ``gvf-cli run --report`` (a team's
        ``team`` part with its pairs and, coordinated, its ``spacing``)."""
    @property
    def report_json(self) -> str:
        """The report as JSON text, exactly as ``gvf-cli run --report`` writes it."""
    @property
    def report_text(self) -> str:
        """The report as people read it (what the CLI prints)."""
    @property
    def objectives_met(self) -> bool:
        """Whether every vehicle met the paper's objectives O1 and O2."""
    @property
    def vehicles(self) -> List[VehicleResult]:
        """Per vehicle, in scenario order."""
    @property
    def target(self) -> Dict[str, npt.NDArray[np.float64]]:
        """The target frame at the sample times: arrays ``t``, ``x``, ``y``, ``heading``."""
    @property
    def scenario(self) -> Scenario:
        """The scenario that was run."""
    def to_pandas(self) -> Any:
        """Every vehicle's signals as one ``pandas.DataFrame`` in long format: a ``vehicle``
        column, then one column per signal (needs pandas)."""
    def to_xarray(self) -> Any:
        """Every signal as an ``xarray.Dataset`` with dimensions ``vehicle``, ``t`` and, for the
        per-obstacle signals (``phi_o``, ``region`` ...), ``obstacle``; the target frame as
        ``target_x``, ``target_y``, ``target_heading`` (needs xarray)."""
    def report_to_pandas(self) -> Any:
        """The report as a ``pandas.DataFrame``, one row per vehicle: ``O1``, ``O2`` and every
        metric, the per-obstacle ones as ``metric[obstacle]`` (needs pandas)."""
    def figure(self) -> Dict[str, Any]:
        """The figure of the run as data, the model ``gvf-cli run --plot`` draws (and ``gvf.plot``
        with matplotlib): ``title``, ``subtitle``, ``instants`` (s), ``target_moves``, ``paths``
        (per instant a list of ``(N, 2)`` arrays, m), ``target_marks`` and ``target_track``
        (``(N, 2)``), ``vehicles`` (dicts: ``name``, ``colour`` (RGB in 0..1, the palette the CLI
        plot and the MCAP log use), ``xy``, ``t``, ``phi``, ``distance``, ``convergence_time``,
        ``inside`` as ``(t0, t1, region)``, ``switches``, ``o1``, ``o2``),
        ``obstacles`` (dicts: ``name``, ``moving``, ``centres``, ``reactive``, ``repulsive``),
        ``tolerance``, ``duration`` and ``bounds`` (``[x0, x1, y0, y1]`` or ``None``)."""
    def __getitem__(self, key: Union[str, int], /) -> VehicleResult:
        """A vehicle by name (or index)."""
    def __len__(self) -> int: ...
    def __iter__(self) -> Iterator[VehicleResult]: ...
    def write_mcap(self, path: Union[str, os.PathLike[str]]) -> int:
        """Writes the Foxglove MCAP log to ``path`` (atomically), byte for byte what
        ``gvf-cli run`` writes; returns its size in bytes."""
    def mcap_bytes(self) -> bytes:
        """The MCAP log as bytes."""

@final
class Simulator:
    """One vehicle of a scenario in closed loop, stepped from Python.

    Each ``step()`` does what one step of ``Scenario.run()`` does: at the step boundary the
    ``"auto"`` circulation latches are updated and the law is evaluated (that evaluation is
    returned: it is what the run logs), then the vehicle's model (``model``: the unicycle by
    default, a fixed-wing, a boat) in the true wind advances ``dt`` by RK4 with the law evaluated
    again at every stage (continuous feedback; the target and the obstacles move inside the
    step), or, with the vehicle's ``guidance_rate``, with the command of the loop's last tick
    held. With no argument the trajectory is ``Scenario.run()``'s bit for bit. ``rate=``
    replaces the command ``r_c`` for the whole step (held over the stages): the unicycle's turn
    rate itself, a fixed-wing's bank command ``atan(u r_c / g)``, a boat's yaw-rate reference;
    ``add=`` adds a term to the law's command (at every stage of a continuous loop, to the held
    one of a sampled loop). ``live=port`` also serves
    the run as it goes over the Foxglove WebSocket protocol on 127.0.0.1 (the log's channels,
    each sample as it is recorded; port 0: any free port, see ``live_port``). A scenario whose
    vehicles see each other (a ``separation``) or are coordinated (``[coordination]``) is
    refused (``ValueError``): its vehicles step together, and ``Scenario.run()`` runs it."""

    def __new__(
        cls,
        scenario: Scenario,
        vehicle: Union[int, str, None] = None,
        *,
        live: Optional[int] = None,
    ) -> Self: ...
    def step(self, rate: Optional[float] = None, *, add: Optional[float] = None) -> Evaluation:
        """Advances one step ``dt`` and returns the law's evaluation at the step's start.
        ``rate`` (rad/s): the command ``r_c`` applied during the whole step instead of the
        law's (the unicycle's turn rate; a fixed-wing's bank command ``atan(u r_c / g)``, a
        boat's yaw-rate reference); ``add`` (rad/s): added to the law's command."""
    def evaluate(self) -> Evaluation:
        """The law at the current state, with the latches the next ``step()`` will use (the
        simulator is not changed)."""
    def set_state(self, x: float, y: float, psi: float) -> None:
        """Sets the state (m, m, rad), e.g. from your own vehicle model; time, latches and the
        model's own state (``model_state``) are kept."""
    def reset(self) -> None:
        """Back to the scenario's initial state, ``t = 0``, latches free, nothing recorded."""
    def result(self) -> RunResult:
        """The run so far as ``Scenario.run()`` would give it for this trajectory: the report
        (objectives and metrics), the signals at the log rate (the rate flown as ``rate``) and
        the MCAP log (``write_mcap``), for this one vehicle, ended at the current state. With
        plain ``step()`` calls to the end it equals ``Scenario.run()`` of that vehicle
        exactly."""
    def guidance(self) -> Guidance:
        """The vehicle's guidance law (for your own evaluations)."""
    @property
    def live_port(self) -> Optional[int]:
        """The TCP port of the live view (``live=``), or ``None`` when not serving."""
    def wait_for_viewer(self, timeout: Optional[float] = None) -> bool:
        """Waits until a client of the live view subscribes (so that it sees the run from its
        start), at most ``timeout`` seconds (``None``: for ever; Ctrl-C interrupts); whether
        one did. Without ``live=``: ``ValueError``."""
    def trajectory(self) -> Dict[str, npt.NDArray[np.float64]]:
        """The steps taken so far: ``t``, ``x``, ``y``, ``psi`` (the state at each step's start,
        then the current state) and ``rate`` (the rate applied at each step's start; one entry
        fewer)."""
    @property
    def t(self) -> float:
        """The time ``t = step_index · dt``, s."""
    @property
    def step_index(self) -> int:
        """Steps taken."""
    @property
    def steps(self) -> int:
        """The scenario's number of steps, ``round(duration / dt)``."""
    @property
    def done(self) -> bool:
        """Whether the scenario's duration is reached (stepping further is allowed)."""
    @property
    def dt(self) -> float:
        """The step ``dt``, s."""
    @property
    def state(self) -> Tuple[float, float, float]:
        """The state ``(x, y, psi)``: m, m, rad."""
    @property
    def model(self) -> str:
        """The vehicle model: ``"unicycle"``, ``"fixed-wing"`` or ``"boat"``."""
    @property
    def model_state(self) -> float:
        """The model's own state: a fixed-wing's bank angle (rad), a boat's yaw rate (rad/s); 0
        for the unicycle."""
    @property
    def latches(self) -> List[int]:
        """The ``"auto"`` circulation latches held, per obstacle: ``1`` ccw, ``-1`` cw, ``0``
        free."""
    @property
    def modes(self) -> List[str]:
        """The avoidance mode per obstacle: ``"circulate"`` for a ``"hybrid"`` obstacle
        circulating, else ``"blend"``."""
    @property
    def vehicle(self) -> str:
        """The vehicle's name."""

@final
class _Sweep:
    """The engine under ``gvf.Sweep`` (``gvf/sweep.py``): a scenario with a ``[sweep]`` table,
    its runs over an index range with the GIL released, interruptible by Ctrl-C."""

    def __new__(cls, text: str, base_dir: Optional[str] = None) -> Self: ...
    @staticmethod
    def dict_to_toml(d: Any) -> str:
        """The TOML text of a dict with the structure of the file (``sweep`` included)."""
    @property
    def text(self) -> str:
        """The TOML text it was made from, its ``base`` merged in (so that it needs no other file)."""
    def __len__(self) -> int: ...
    @property
    def keys(self) -> List[str]:
        """The varied entries' columns: each entry's ``name`` or its one key."""
    @property
    def columns(self) -> List[Tuple[str, str]]:
        """``(name, kind)`` of every column, kind one of ``float``, ``int``, ``bool``, ``str``."""
    def scenario_toml(self, i: int) -> str:
        """The scenario of run ``i`` as TOML text."""
    def validate(self, threads: Optional[int] = None) -> None:
        """Validates every run (the error names the key and the run's values)."""
    def run_range(
        self, start: int, end: int, threads: Optional[int] = None, progress: Optional[Any] = None
    ) -> Tuple[Dict[str, Any], str]:
        """Runs ``start..end``: the columns (1-D arrays, lists for text) and the summary
        accumulator as JSON."""
    def summary(self, accumulators: List[str]) -> str:
        """The summary JSON of the accumulators of consecutive ranges, in order."""
    def __reduce__(self) -> Tuple[Any, Tuple[str]]: ...
