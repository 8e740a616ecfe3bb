"""The explorer page's data (book/explorer.md): its presets, computed from the package.

The page (book/explorer/explorer.mjs) computes every number itself; what it cannot
compute is which poses are worth a look. Those come from here, embedded in the page at
build time by book/_ext/explorer_data.py (a ``<script type="application/json">``):

- Table 1's four rows: the pose that reproduces each row's printed inputs
  (:func:`urr2rru.position.examples.table1_analysis`, the paper's printed angles of
  :data:`urr2rru.paper.position.TABLE1_PRINTED`);
- Table 2's four rows as printed (:data:`urr2rru.paper.position.TABLE2_PRINTED`), with the
  verdict of :func:`urr2rru.position.examples.table2_analysis`;
- §5's singular poses: one inverse singularity per branch
  (:func:`urr2rru.singularity.singular_poses`), the self-motion surface of the paper's
  inputs at β = 0 (:func:`urr2rru.singularity.parallelogram_height`), the line β = 0,
  z0 = z* (:func:`urr2rru.singularity.tilt_stationary_heights`) and its end on the reach
  boundary, a combined singularity (:func:`urr2rru.singularity.tilt_line_reach_limit`).

A preset's state is what the page's controls hold: degrees and millimetres rounded to the
controls' steps (0.001° and 0.001 mm for the pose), so that the page, its URL and its command
line are of one pose (0.001° and 0.001 mm: Table 1's rows then give their printed inputs to
the 0.01° printed; at 0.01 row 4's θ42 would be 0.02° off). A pose on the reach boundary is
rounded to the reachable side (the largest z0 on the step that every branch reaches at the
rounded angles): within 0.001 mm of the singularity.
"""

from __future__ import annotations

import math

import numpy as np

from ..geometry import PAPER_DESIGN
from ..geometry import Design
from ..paper.position import TABLE1_PRINTED
from ..paper.position import TABLE2_PRINTED
from ..position import examples
from ..singularity import parallelogram_height
from ..singularity import reach_ratio
from ..singularity import singular_poses
from ..singularity import tilt_line_reach_limit
from ..singularity import tilt_stationary_heights

__all__ = ["POSE_STEP", "page_data", "presets"]

POSE_STEP = {"beta": 0.001, "gamma": 0.001, "z0": 0.001}
"""The steps of the page's pose fields [deg, deg, mm]: a preset is rounded to them."""

_MODES = ("out", "out", "out", "out")


def _reachable(b_deg, g_deg, z0, design):
    return bool(np.all(reach_ratio(np.radians(b_deg), np.radians(g_deg), z0, design)
                       <= 1.0 + 1e-12))


def _state(beta, gamma, z0, design, modes=_MODES, boundary=False):
    """The controls' state of a pose [rad, rad, mm]: rounded to :data:`POSE_STEP`; on the
    reach boundary (``boundary``) z0 is the largest on the step that every branch reaches."""
    b = round(math.degrees(float(beta)), 3)
    g = round(math.degrees(float(gamma)), 3)
    z = math.floor(float(z0) * 1000) / 1000 if boundary else round(float(z0), 3)
    if boundary:  # the largest z0 on the step that every branch reaches at the rounded angles
        step = POSE_STEP["z0"]
        for _ in range(1000):
            if not _reachable(b, g, round(z + step, 3), design):
                break
            z = round(z + step, 3)
        for _ in range(1000):
            if _reachable(b, g, z, design):
                break
            z = round(z - step, 3)
    return {"beta": b, "gamma": g, "z0": z, "l": design.l, "e1": design.e1, "e2": design.e2,
            "H": design.H, "modes": list(modes)}


def _fmt(values):
    return ", ".join(f"{v:g}°" for v in values)


def presets(design: Design = PAPER_DESIGN):
    """The explorer's presets: a list of dicts ``{"id", "group", "label", "note", "state"}``,
    ``state`` = ``{"beta", "gamma" [deg], "z0", "l", "e1", "e2", "H" [mm], "modes"}``.

    Tables 1 and 2 are the paper's, at the paper's design whatever ``design`` is; the
    singular poses are those of ``design`` (the self-motion only where e2 = l)."""
    out = []
    for k, inputs, sols in examples.table1_analysis(PAPER_DESIGN):
        if not sols:
            continue
        s = sols[0]
        out.append({
            "id": f"table1-row{k}", "group": "Table 1: the pose of the paper's inputs",
            "label": f"Row {k}: θ = {_fmt(inputs)}",
            "note": (f"Table 1, row {k}: the pose whose input angles are the printed "
                     f"{_fmt(inputs)} (forward kinematics; {len(sols)} pose"
                     f"{'s' if len(sols) > 1 else ''} within Table 1's rounding)."),
            "state": _state(s.beta, s.gamma, s.z0, PAPER_DESIGN, s.modes)})
    for row, printed in zip(examples.table2_analysis(PAPER_DESIGN), TABLE2_PRINTED,
                            strict=True):
        b, g, z = printed
        out.append({
            "id": f"table2-row{row.row}", "group": "Table 2 as printed (see the errata)",
            "label": f"Row {row.row}: (β, γ, z₀) = ({b:g}°, {g:g}°, {z:g} mm)",
            "note": f"Table 2, row {row.row} as printed: {row.verdict}.",
            "state": _state(*np.radians([b, g]), z, PAPER_DESIGN)})
    for i, (b, g, z) in enumerate(singular_poses(design)):
        out.append({
            "id": f"inverse-singular-{i + 1}", "group": "§5: singular poses",
            "label": f"Branch {i + 1} stretched (T{i + 1}{i + 1} = 0)",
            "note": (f"An inverse singularity (§5): branch {i + 1} fully stretched, "
                     "|B{0}A{0}| = 2l, within 0.001 mm (its λ is 0 and its Δz₀ to stretch "
                     "0.0); every other branch reaches.").format(i + 1),
            "state": _state(b, g, z, design, boundary=True)})
    heights = tilt_stationary_heights(design)
    if np.isclose(design.e2, design.l, rtol=1e-12) and design.e1 < design.l:
        w = parallelogram_height(design)
        out.append({
            "id": "self-motion", "group": "§5: singular poses",
            "label": f"Self-motion: β = 0, z₀ = w* = {w:.2f} mm",
            "note": ("A forward singularity of the paper's inputs (§5): on the surface "
                     "z₀ = w*·cos β, w* = √(l² − e₁²), the four inputs θ13, θ23, θ32, θ42 stay "
                     "constant while β changes (the actuated middle joints of branches 3 "
                     "and 4 do turn). Drag β and set z₀ = w*·cos β to see it."),
            "state": _state(0.0, 0.0, w, design)})
        heights = [h for h in heights if not np.isclose(h, w)]
    if len(heights):
        z_line = float(heights[0])
        out.append({
            "id": "tilt-line", "group": "§5: singular poses",
            "label": f"Rank-2 line: β = 0, z₀ = z* = {z_line:.2f} mm",
            "note": ("A forward singularity of the paper's inputs (§5): at β = 0, "
                     "z₀ = z*, a tilt β' leaves all four inputs unchanged to first order "
                     "(rank G = 2) at every reachable γ."),
            "state": _state(0.0, 0.0, z_line, design)})
        g_end = float(tilt_line_reach_limit(z_line, design))
        if np.isfinite(g_end):
            out.append({
                "id": "combined-singular", "group": "§5: singular poses",
                "label": f"Combined: z₀ = z*, γ = {math.degrees(g_end):.2f}°",
                "note": ("A combined singularity (§5): on the line β = 0, z₀ = z*, where "
                         "branch 2 is fully stretched (T22 = 0) while rank G = 2, against "
                         "the paper's conclusion; within 0.001 mm."),
                "state": _state(0.0, g_end, z_line, design, boundary=True)})
    return out


def page_data(design: Design = PAPER_DESIGN):
    """What book/_ext/explorer_data.py embeds in the explorer page: ``{"presets": [...],
    "opening": id}`` (the page opens at Table 1's first row)."""
    items = presets(design)
    return {"presets": items, "opening": items[0]["id"],
            "printed_table1_deg": [list(r) for r in TABLE1_PRINTED]}
