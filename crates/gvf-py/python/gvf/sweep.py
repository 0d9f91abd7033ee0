"""Sweeps from Python: ``gvf.Sweep`` runs a scenario's ``[sweep]`` table (``scenarios/README.md``,
"Sweeps") on every core, or in chunks on a Dask cluster, and returns the same table as
``gvf-cli sweep``, one NumPy array per column::

    import gvf
    result = gvf.Sweep.from_toml("scenarios/sweeps/case2-random-starts.toml").run()
    result.summary["outcomes"]          # counts, rates, 95 % Wilson intervals
    result.table["outcome"]             # one entry per run
    result.scenario(17).run()           # run 17 again, with its signals

With ``client=`` a ``dask.distributed.Client`` (``pip install "gvf[dask]"``), the runs go out in
chunks (the sweep's text and an index range in, NumPy arrays out) and come back as the table a
local run gives, bit for bit.
"""

from __future__ import annotations

import json
import os
import sys
import time
from typing import Any, Callable, Dict, List, Optional, Tuple, Union

import numpy as np

from ._gvf import Scenario, _Sweep

#: Most runs per Dask task.
CHUNK = 2000


def _column(values: Any, kind: str) -> np.ndarray:
    if kind == "str":
        return np.array(values, dtype=str)
    return np.asarray(values)


def _concat(parts: List[Dict[str, Any]], columns: List[Tuple[str, str]]) -> Dict[str, np.ndarray]:
    out = {}
    for name, kind in columns:
        arrays = [_column(p[name], kind) for p in parts]
        if arrays:
            out[name] = np.concatenate(arrays)
        else:
            out[name] = _column([], kind)
    return out


def _run_chunk(text: str, start: int, end: int) -> Tuple[Dict[str, Any], str]:
    """One Dask task: runs ``start..end`` of the sweep given by its TOML text, on one thread."""
    columns, acc = _Sweep(text).run_range(start, end, 1)
    return columns, acc


class _Progress:
    """``done/total runs, rate, ETA`` on stderr when it is a terminal."""

    def __init__(self, total: int, enabled: bool) -> None:
        self.total = total
        self.enabled = enabled and sys.stderr.isatty()
        self.started = time.monotonic()

    def __call__(self, done: int) -> None:
        if not self.enabled:
            return
        elapsed = time.monotonic() - self.started
        rate = done / elapsed if elapsed > 0 else 0.0
        eta = (self.total - done) / rate if rate > 0 else float("inf")
        sys.stderr.write(f"\r{done}/{self.total} runs, {rate:.0f} runs/s, ETA {eta:.0f} s   ")
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")


class SweepResult:
    """The table of a sweep: ``table`` (a dict of 1-D NumPy arrays, one per column of
    ``gvf-cli sweep``'s CSV), ``summary`` (its summary JSON as a dict), ``to_pandas()`` and
    ``scenario(i)``."""

    def __init__(self, sweep: "Sweep", table: Dict[str, np.ndarray], summary: Dict[str, Any]) -> None:
        self._sweep = sweep
        self.table = table
        self.summary = summary

    def __len__(self) -> int:
        return len(self.table["index"])

    def to_pandas(self) -> Any:
        """The table as a pandas DataFrame (pandas is needed)."""
        from ._tables import _require

        return _require("pandas").DataFrame(self.table)

    def scenario(self, i: int) -> Scenario:
        """The scenario of run ``i`` (to run it again with its signals)."""
        return self._sweep.scenario(i)

    def __repr__(self) -> str:
        s = self.summary
        counts = ", ".join(f"{c['outcome']} {c['count']}" for c in s["outcomes"] if c["count"])
        return f"<gvf.SweepResult {s['scenario']!r}: {s['completed']} of {s['runs']} runs: {counts}>"


class Sweep:
    """A validated sweep: a scenario file with a ``[sweep]`` table (``scenarios/README.md``,
    "Sweeps"). Errors are ``gvf.ScenarioError`` naming the key."""

    def __init__(self, inner: _Sweep) -> None:
        self._inner = inner

    @staticmethod
    def from_toml(source: Union[str, "os.PathLike[str]"]) -> "Sweep":
        """A sweep from a TOML file (a path; its ``base`` is found relative to the file) or
        TOML text (its ``base`` relative to the working directory)."""
        text = os.fspath(source)
        base_dir = None
        if "\n" not in text and os.path.isfile(text):
            base_dir = os.path.dirname(os.path.abspath(text))
            with open(text, encoding="utf-8") as f:
                text = f.read()
        return Sweep(_Sweep(text, base_dir))

    @staticmethod
    def from_dict(
        d: Dict[str, Any], base_dir: Optional[Union[str, "os.PathLike[str]"]] = None
    ) -> "Sweep":
        """A sweep from a dict with the structure of the file, ``"sweep"`` included; its
        ``"base"`` is found relative to ``base_dir`` (the working directory when ``None``)."""
        return Sweep(_Sweep(_Sweep.dict_to_toml(d), None if base_dir is None else os.fspath(base_dir)))

    def __len__(self) -> int:
        return len(self._inner)

    @property
    def keys(self) -> List[str]:
        """The varied entries' columns (after ``index``): each entry's ``name`` or its key."""
        return self._inner.keys

    @property
    def columns(self) -> List[Tuple[str, str]]:
        """``(name, kind)`` of every column of the table."""
        return self._inner.columns

    @property
    def text(self) -> str:
        """The TOML text of the sweep, its ``base`` merged in."""
        return self._inner.text

    def scenario(self, i: int) -> Scenario:
        """The scenario of run ``i``."""
        return Scenario.from_toml(self._inner.scenario_toml(int(i)))

    def run(
        self,
        threads: Optional[int] = None,
        progress: Union[bool, Callable[[int, int], None]] = True,
        client: Any = None,
        chunk: Optional[int] = None,
    ) -> SweepResult:
        """Validates every run, then runs them: on ``threads`` cores (``None``: all), or with
        ``client`` (a ``dask.distributed.Client``) in tasks of ``chunk`` runs (``None``: at most
        ``CHUNK``, and at least four tasks per worker so that the workers finish together).
        ``progress``: ``True`` shows done/total, rate and ETA on a terminal; a callable gets
        ``(done, total)``. Ctrl-C raises ``KeyboardInterrupt``."""
        n = len(self)
        self._inner.validate(threads)
        if client is not None:
            table, accs = self._run_dask(client, chunk)
        else:
            bar = progress if callable(progress) else _Progress(n, bool(progress))
            tick = (lambda done: bar(done, n)) if callable(progress) else bar
            try:
                columns, acc = self._inner.run_range(0, n, threads, tick)
            finally:
                if isinstance(bar, _Progress):
                    bar.close()
            table = _concat([columns], self.columns)
            accs = [acc]
        return SweepResult(self, table, json.loads(self._inner.summary(accs)))

    def _run_dask(self, client: Any, chunk: Optional[int]) -> Tuple[Dict[str, np.ndarray], List[str]]:
        n = len(self)
        if chunk is None:
            workers = max(1, len(client.scheduler_info().get("workers", {})))
            chunk = min(CHUNK, max(1, -(-n // (4 * workers))))
        if chunk < 1:
            raise ValueError("chunk: must be at least 1")
        starts = list(range(0, n, chunk))
        ends = [min(s + chunk, n) for s in starts]
        text = client.scatter(self.text, broadcast=True)
        futures = client.map(_run_chunk, [text] * len(starts), starts, ends, pure=False)
        try:
            results = client.gather(futures)
        except BaseException:
            client.cancel(futures)
            raise
        return _concat([r[0] for r in results], self.columns), [r[1] for r in results]

    def __repr__(self) -> str:
        return f"<gvf.Sweep: {len(self)} runs over {', '.join(self.keys)}>"
