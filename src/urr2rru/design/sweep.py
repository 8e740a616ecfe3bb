"""The atlas: the metrics of every design of an n x n grid of ratios (e1/l, e2/l), computed
in process or on any :class:`concurrent.futures.Executor`.

Each design is independent (embarrassingly parallel): the sweep cuts the list of designs
into chunks and submits ``evaluate_chunk(chunk, grid, readings)`` for each, so a
:class:`~concurrent.futures.ProcessPoolExecutor` or the executor of a Dask cluster
(``distributed.Client(...).get_executor()``) runs them where it likes; the results come
back in the order of the designs, whatever the executor.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from dataclasses import field

import numpy as np

from ..checks import check_choice
from ..checks import check_count
from ..checks import check_executor
from ..checks import check_instance
from ..checks import check_real
from ..checks import check_threads
from ..errors import GridTooLargeError
from ..errors import InvalidOptionError
from ..geometry import Design
from ..grid import format_count
from ..parallel import fan_out
from ..parallel import serial
from ..workspace import READINGS as WORKSPACE_READINGS_ALL
from .indices import INDICES
from .indices import index_by_name
from .metrics import DEFAULT_GRID
from .metrics import GOOD_TRANSMISSION
from .metrics import WORKSPACE_READINGS
from .metrics import PoseGrid
from .metrics import evaluate
from .metrics import lattice_size
from .space import DESIGN_BOX
from .space import HELD
from .space import PAPER_RATIOS
from .space import design_from_ratios
from .space import ratio_axes

__all__ = ["BOOK_ATLAS", "BOOK_LIMIT_ATLAS", "DEFAULT_MAX_ATLAS_POSES", "FLAGS", "Atlas",
           "AtlasSpec", "atlas", "check_atlas_work", "evaluate_chunk", "fields", "sweep"]


@dataclass(frozen=True)
class AtlasSpec:
    """What an atlas computes: ``n`` x ``n`` designs over ``box`` (ratios to l), each on
    the pose grid ``grid``, under the joint-angle ``readings``, with the joint limit
    ``joint_limit`` [rad] (default: the paper's) and H/l held; GTW is Γ >= ``good``."""

    n: int = 30
    grid: PoseGrid = DEFAULT_GRID
    box: dict = field(default_factory=lambda: dict(DESIGN_BOX))
    readings: tuple = WORKSPACE_READINGS
    joint_limit: float = HELD["joint_limit"]
    good: float = GOOD_TRANSMISSION

    def __post_init__(self):
        check_count(self.n, "atlas: n")
        check_instance(self.grid, "atlas: grid", PoseGrid)
        box = self.box
        if not hasattr(box, "keys") or any(k not in box for k in DESIGN_BOX):
            raise InvalidOptionError(f"atlas: box must map {', '.join(DESIGN_BOX)} to (low, "
                                     f"high), got {box!r:.80}")
        for key in DESIGN_BOX:
            pair = box[key]
            if isinstance(pair, (str, bytes)) or not hasattr(pair, "__len__") or len(pair) != 2:
                raise InvalidOptionError(f"atlas: box[{key!r}] must be a pair (low, high), "
                                         f"got {pair!r:.80}")
            low = check_real(pair[0], f"atlas: box[{key!r}] low", 0.0, low_open=True)
            check_real(pair[1], f"atlas: box[{key!r}] high", low)
        if isinstance(self.readings, str) or not isinstance(self.readings, (tuple, list)):
            raise InvalidOptionError(f"atlas: readings must be a tuple of "
                                     f"{WORKSPACE_READINGS_ALL}, got {self.readings!r:.80}")
        for r in self.readings:
            check_choice(r, "atlas: reading", WORKSPACE_READINGS_ALL)
        check_real(self.joint_limit, "atlas: joint_limit [rad]", 0.0, np.pi / 2, True, True)

    def work(self):
        """The estimated total work: designs x the poses of each design's lattice box
        (:func:`~urr2rru.design.metrics.lattice_size` at the paper's l, an upper bound of
        what each design's search visits). A float (inf if huge)."""
        design = design_from_ratios(*PAPER_RATIOS, joint_limit=self.joint_limit)
        return float(self.n) ** 2 * lattice_size(design, self.grid)

    def describe(self):
        """JSON-ready."""
        return {"n": int(self.n), "grid": self.grid.describe(),
                "box": {k: list(v) for k, v in self.box.items()},
                "readings": list(self.readings),
                "joint_limit_deg": float(np.degrees(self.joint_limit)),
                "good": float(self.good)}


BOOK_ATLAS = AtlasSpec(n=30, grid=PoseGrid(angle_step=float(np.radians(3.0)), length_step=0.03))
"""The atlas the book computes at the paper's joint limit (30 x 30 designs, 3° and 0.03 l
per pose-grid step, readings "ends" and "ujoint"): with :data:`BOOK_LIMIT_ATLAS`, the
constants to raise when the transmission kernel allows a finer grid."""

BOOK_LIMIT_ATLAS = AtlasSpec(n=30, grid=PoseGrid(angle_step=float(np.radians(4.0)),
                                                 length_step=0.04),
                             readings=("ends",), joint_limit=float(np.radians(70.0)))
"""The atlas the book computes with the joint limit raised to 70° (varied explicitly: 30 x 30
designs, 4° and 0.04 l, cones at both ends)."""


def evaluate_chunk(designs, grid=DEFAULT_GRID, readings=WORKSPACE_READINGS,
                   good=GOOD_TRANSMISSION):
    """:func:`~urr2rru.design.metrics.evaluate` of each design of a list (the unit of work
    the sweep submits; a module-level function, so that it pickles)."""
    return [evaluate(d, grid, readings, good=good) for d in designs]


def _evaluate_chunk_serial(designs, grid, readings, good=GOOD_TRANSMISSION):
    """:func:`evaluate_chunk` with the kernels in the calling thread (a worker of the
    in-process fan-out over designs)."""
    with serial():
        return evaluate_chunk(designs, grid, readings, good)


def sweep(designs, grid: PoseGrid = DEFAULT_GRID, readings=WORKSPACE_READINGS, executor=None,
          chunk=4, timeout=None, threads=None, progress=False, good=GOOD_TRANSMISSION):
    """The metrics of every design (a list of {reading: DesignMetrics}, in the order of
    ``designs``), in process (``executor`` None) or on ``executor``, ``chunk`` designs a
    task; ``timeout`` [s] bounds the wait for each task's result (the executor's
    TimeoutError is raised past it).

    In process, the tasks go to ``threads`` worker threads (default
    :func:`urr2rru.parallel.default_threads`: 2 on this project's machines, 1 inside a
    Jupyter kernel), each design's kernels in its worker's thread: the compiled kernels
    and numpy release the GIL, and a design's arrays (~10^4 poses) are too small to be
    worth splitting. The results do not depend on the thread count (tested). ``progress``:
    a progress bar (tqdm) on stderr, True, False (default) or None (when stderr is a
    terminal)."""
    if isinstance(designs, (str, bytes, Design)) or not hasattr(designs, "__iter__"):
        raise InvalidOptionError(f"sweep: designs must be a sequence of Design objects, got "
                                 f"{designs!r:.80}")
    designs = list(designs)
    for d in designs:
        if not isinstance(d, Design):
            raise InvalidOptionError(f"sweep: designs must be Design objects, got {d!r:.80}")
    check_instance(grid, "sweep: grid", PoseGrid)
    chunk = check_count(chunk, "sweep: chunk")
    threads = check_threads(threads)
    executor = check_executor(executor)
    if timeout is not None:
        timeout = check_real(timeout, "sweep: timeout [s]", 0.0, low_open=True)
    parts = [designs[i:i + chunk] for i in range(0, len(designs), chunk)]
    bar = _progress_bar(len(designs), progress)
    try:
        if executor is None:
            def work(part):
                result = _evaluate_chunk_serial(part[0], grid, readings, good)
                if bar is not None:
                    bar.update(len(part[0]))
                return result
            done = fan_out(work, parts, threads, dynamic=True)
        else:
            futures = [executor.submit(evaluate_chunk, p, grid, readings, good) for p in parts]
            done = []
            for p, f in zip(parts, futures):
                done.append(f.result(timeout=timeout))
                if bar is not None:
                    bar.update(len(p))
    finally:
        if bar is not None:
            bar.close()
    return [m for part in done for m in part]


def _progress_bar(total, progress):
    """A tqdm bar on stderr counting designs when ``progress`` is True, or when it is
    None ("auto") and stderr is a terminal; else None (silent)."""
    if progress is None:
        stream = sys.stderr
        progress = bool(stream is not None and hasattr(stream, "isatty") and stream.isatty())
    if not progress or sys.stderr is None:
        return None
    from tqdm import tqdm
    return tqdm(total=total, unit="design", file=sys.stderr, leave=False, dynamic_ncols=True)


FLAGS = ("self_motion", "rank_drop")
"""The yes/no metrics :meth:`Atlas.field` maps besides the indices (as 0 or 1)."""


def fields():
    """What :meth:`Atlas.field` maps: every index of
    :data:`urr2rru.design.indices.INDICES`, then :data:`FLAGS`."""
    return tuple(ix.name for ix in INDICES) + FLAGS


@dataclass
class Atlas:
    """The metrics over an n1 x n2 grid of ratios: ``metrics[i][j]`` is the
    {reading: DesignMetrics} of the design (e1_over_l[i], e2_over_l[j])."""

    e1_over_l: np.ndarray
    e2_over_l: np.ndarray
    metrics: list
    spec: AtlasSpec

    def field(self, name, reading, gamma_reading=None, scale_free=False):
        """An index (or a flag of :data:`FLAGS`) as an (n1, n2) float array (NaN where it has
        no value); an index with readings of Γ needs ``gamma_reading``. With ``scale_free``,
        each value over l**scaling (the index's scaling law)."""
        index = index_by_name(name)
        if index is None and name not in FLAGS:
            raise InvalidOptionError(f"atlas field must be one of {fields()}, got {name!r}")
        if index is not None and index.readings is not None \
                and gamma_reading not in index.readings:
            raise InvalidOptionError(f"atlas field {name!r} needs gamma_reading, one of "
                                     f"{index.readings}")
        out = np.full((self.e1_over_l.size, self.e2_over_l.size), np.nan)
        for i, row in enumerate(self.metrics):
            for j, by_reading in enumerate(row):
                m = by_reading[reading]
                if index is None:
                    out[i, j] = float(getattr(m, name))
                    continue
                value = m.indices[name]
                if index.readings is not None:
                    value = value[gamma_reading]
                if value is None:
                    continue
                if scale_free:
                    value = value / m.design.l ** index.scaling
                out[i, j] = float(value)
        return out

    def records(self, reading):
        """The DesignMetrics of every design under ``reading``, row by row."""
        return [by_reading[reading] for row in self.metrics for by_reading in row]


DEFAULT_MAX_ATLAS_POSES = 500_000_000
"""Largest total work an atlas does unless told otherwise (``max_total_poses=``,
``atlas --max-total-poses``): designs x lattice poses (:meth:`AtlasSpec.work`), 5e8. The
book's atlas (30 x 30 designs, 3 deg, 0.03 l) is 8.3e7, about a minute on two cores."""


def check_atlas_work(spec, max_total_poses=None):
    """Refuse an atlas whose estimated work (:meth:`AtlasSpec.work`) exceeds
    ``max_total_poses`` (default :data:`DEFAULT_MAX_ATLAS_POSES`) with
    :class:`GridTooLargeError` naming the estimate; returns the estimate."""
    limit = (DEFAULT_MAX_ATLAS_POSES if max_total_poses is None
             else check_count(max_total_poses, "max_total_poses"))
    work = spec.work()
    if not work <= limit:
        per = work / float(spec.n) ** 2
        raise GridTooLargeError(
            f"atlas: {spec.n} x {spec.n} designs x up to {format_count(per)} poses each = "
            f"about {format_count(work)} pose evaluations, which exceeds the limit of "
            f"{format_count(limit)}; use a smaller --n or a coarser step, or raise the limit "
            "(max_total_poses=, or --max-total-poses on the command line)", poses=work,
            limit=limit)
    return work


def atlas(spec: AtlasSpec = BOOK_ATLAS, executor=None, chunk=4, timeout=None, threads=None,
          max_total_poses=None, progress=False):
    """Compute the atlas of ``spec`` (in process on ``threads`` threads, or on ``executor``:
    :func:`sweep`). Designs at the paper's link length with H/l and the joint limit held
    (:mod:`.space`). The estimated work is bounded first (:func:`check_atlas_work`);
    ``progress`` as :func:`sweep`'s."""
    check_instance(spec, "atlas: spec", AtlasSpec)
    check_atlas_work(spec, max_total_poses)
    e1, e2 = ratio_axes(spec.n, spec.box)
    designs = [design_from_ratios(a, b, joint_limit=spec.joint_limit) for a in e1 for b in e2]
    flat = sweep(designs, spec.grid, spec.readings, executor, chunk, timeout, threads,
                 progress, spec.good)
    metrics = [flat[i * e2.size:(i + 1) * e2.size] for i in range(e1.size)]
    return Atlas(e1, e2, metrics, spec)
