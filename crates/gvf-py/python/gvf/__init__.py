"""gvf: guiding-vector-field guidance for moving path following with collision avoidance.

The guidance law (Rust, ``gvf-core``) on one state or on NumPy batches, the built-in and formula
paths, and the scenarios, runs, reports and Foxglove MCAP logs shared with ``gvf-cli``::

    import gvf
    result = gvf.Scenario.from_toml("scenarios/paper-case2-moving-circle.toml").run()
    print(result.report_text)
    x = result["uav1"].signals["x"]
"""

from ._gvf import (
    Blend,
    Circle,
    Ellipse,
    Evaluation,
    Expr,
    FrameState,
    Gains,
    Guidance,
    Line,
    Obstacle,
    ObstacleEvaluation,
    Parametric,
    Path,
    RunResult,
    Scenario,
    ScenarioError,
    Simulator,
    Sinusoid,
    Target,
    VehicleResult,
    __version__,
)
from ._plot import plot, plot_comparison
from .sweep import Sweep, SweepResult

__all__ = [
    "Blend",
    "Circle",
    "Ellipse",
    "Evaluation",
    "Expr",
    "FrameState",
    "Gains",
    "Guidance",
    "Line",
    "Obstacle",
    "ObstacleEvaluation",
    "Parametric",
    "Path",
    "RunResult",
    "Scenario",
    "ScenarioError",
    "Simulator",
    "Sinusoid",
    "Sweep",
    "SweepResult",
    "Target",
    "VehicleResult",
    "__version__",
    "plot",
    "plot_comparison",
]
