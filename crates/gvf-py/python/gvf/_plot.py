"""``gvf.plot``: the figure of ``gvf-cli run --plot`` drawn with matplotlib (optional).

It draws ``RunResult.figure()``, the figure model the CLI draws (gvf-sim's): the world panel at
equal scale (trajectories with their start and any hybrid-mode switches, the path at a few
instants when the target moves, the target's track, each obstacle's reactive and repulsive
circles) and the φ panel (``|φ|`` and the distance estimate ``|φ| / ‖∇φ‖`` over time on a log
scale, the tolerance, each convergence time and, for one vehicle, the time inside an area).
"""

from __future__ import annotations

from typing import Any, Dict, Optional, Sequence

import numpy as np

def _fading(n: int) -> Sequence[float]:
    """Opacities for ``n`` instants, the latest darkest."""
    return [0.35 + 0.65 * (k + 1) / n for k in range(n)]


def world(result: Any, ax: Any, instants: Optional[Sequence[float]] = None, fig: Optional[Dict[str, Any]] = None) -> Any:
    """Draws the world panel of ``result`` into the matplotlib axes ``ax``; returns ``ax``."""
    import matplotlib.patches as patches

    fig = result.figure() if fig is None else fig
    if fig["target_moves"]:
        track = fig["target_track"]
        ax.plot(track[:, 0], track[:, 1], color="black", ls="--", lw=0.8, label="target track")
    if instants is None:
        instants, paths = fig["instants"] if fig["target_moves"] else [0.0], fig["paths"]
    else:  # the path and the moving obstacles at other instants than the model's
        paths = [result.scenario.path_polylines(t) for t in instants]
        for o, core in zip(fig["obstacles"], result.scenario.guidance().obstacles):
            o["centres"] = [core.center_at(t) for t in instants] if o["moving"] else o["centres"]
    for (t, lines), a in zip(zip(instants, paths), _fading(len(paths))):
        for j, line in enumerate(lines):
            label = (f"path at t = {t:g} s" if len(paths) > 1 else "path") if j == 0 else None
            ax.plot(line[:, 0], line[:, 1], color="green", alpha=a, lw=1.0, label=label)
    for o in fig["obstacles"]:
        centres = o["centres"]
        for c, a in zip(centres, _fading(len(centres)) if o["moving"] else [1.0]):
            ax.add_patch(patches.Circle(c, o["reactive"], fill=False, color="orange", alpha=a))
            ax.add_patch(patches.Circle(c, o["repulsive"], color="red", alpha=0.25 * a, lw=0))
        ax.annotate(o["name"], tuple(centres[-1]), ha="center", va="center", fontsize=8)
    ax.plot([], [], color="orange", label="reactive circle R1")
    ax.plot([], [], color="red", alpha=0.4, lw=6, label="repulsive disc R2")
    for i, v in enumerate(fig["vehicles"]):
        xy, colour = v["xy"], v["colour"]
        ax.plot(xy[:, 0], xy[:, 1], color=colour, lw=1.2, label=f"vehicle {v['name']}")
        ax.plot(xy[:1, 0], xy[:1, 1], "o", color=colour, ms=4)
        s, first = v["switches"], not any(v["switches"].size for v in fig["vehicles"][:i])
        if len(s):
            label = "hybrid mode switch" if first else None
            ax.plot(s[:, 0], s[:, 1], "s", mfc="none", color="black", ms=5, label=label)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    return ax


def phi(result: Any, ax: Any, fig: Optional[Dict[str, Any]] = None) -> Any:
    """Draws ``|φ|`` and the distance estimate over time (log scale) into ``ax``; returns it."""
    fig = result.figure() if fig is None else fig
    vehicles = fig["vehicles"]
    if len(vehicles) == 1:  # with several vehicles the spans would overlap
        for t0, t1, region in vehicles[0]["inside"]:
            colour = "red" if region == "repulsive" else "orange"
            ax.axvspan(t0, t1, color=colour, alpha=0.12, lw=0)
    ax.axhline(fig["tolerance"], color="black", ls="--", lw=0.8, label=f"tolerance {fig['tolerance']:g} m")
    for v in vehicles:
        colour = v["colour"]
        ax.semilogy(v["t"], np.abs(v["phi"]), color=colour, lw=1.0, label=f"|phi| {v['name']}")
        ax.semilogy(v["t"], v["distance"], color=colour, lw=1.0, ls=":", label=f"distance {v['name']} (m)")
        if v["convergence_time"] is not None:
            ax.axvline(v["convergence_time"], color=colour, lw=0.8, alpha=0.6)
    ax.set_xlabel("t (s)")
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    return ax


def plot(result: Any, ax: Any = None, instants: Optional[Sequence[float]] = None) -> Any:
    """The CLI's figure of a run (``gvf-cli run --plot``) with matplotlib.

    With ``ax=None``: a new figure with the world panel above the φ panel, titled with the
    scenario and each vehicle's O1 / O2 verdict; returns the figure. With ``ax``: the world
    panel only, drawn into ``ax``; returns ``ax``. ``instants`` (s) overrides the times at
    which the path and moving obstacles are drawn.
    """
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("gvf.plot needs matplotlib (pip install matplotlib)") from e
    if ax is not None:
        return world(result, ax, instants)
    model = result.figure()
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 10), gridspec_kw={"height_ratios": [3, 1]})
    world(result, top, instants, model)
    phi(result, bottom, model)
    verdict = lambda ok: "PASS" if ok else "FAIL"  # noqa: E731
    verdicts = ", ".join(f"{v['name']}: O1 {verdict(v['o1'])} O2 {verdict(v['o2'])}" for v in model["vehicles"])
    fig.suptitle(f"{model['title']} ({verdicts})")
    top.set_title(model["subtitle"], fontsize=9, wrap=True)
    fig.tight_layout()
    return fig


#: Every law a scenario can choose (``[guidance] law``).
LAWS = ("gvf", "l1", "npfg", "nelson", "carrot")


def plot_comparison(scenario: Any, laws: Sequence[str] = LAWS, vehicle: int = 0, ax: Any = None) -> Any:
    """Each law's trajectory from the same start on one figure (as ``gvf-cli run --plot`` draws
    a scenario with one vehicle per law).

    ``scenario`` is a ``gvf.Scenario``; its vehicle ``vehicle`` is flown once per law of
    ``laws``, each copy named and flown by its law (its ``[guidance]`` tables kept). Returns
    ``(result, figure_or_ax)``: the run of the comparison scenario and what :func:`plot` returns.
    """
    from . import Scenario

    d = scenario.to_dict()
    base = d["vehicles"][vehicle]
    d["vehicles"] = [{**base, "name": law, "law": law} for law in laws]
    d.setdefault("guidance", {})
    d["guidance"].setdefault("law", "gvf")
    result = Scenario.from_dict(d).run()
    return result, plot(result, ax=ax)
