"""Change a number and rerun a chapter (issue 31).

Two parts:

- a lint of the chapters' sources (``notebooks/*.py``, jupytext percent): every chapter
  about the design opens with one code cell tagged ``parameters`` whose design is the
  paper's printed one, and no other code cell types a design number (a length, an angle, a
  pose: ``/ 800``, ``np.radians(10.0)``, ``560.0``) — those belong in the parameters cell;
- reruns: each chapter executed by papermill with other parameters (another design, and
  another grid or threshold where the chapter has one), small enough for ``make test``
  (all together a few minutes on two cores). Each asserts that the chapter ran to its end,
  that it shows the injected parameters, and that its headline values equal what the package
  computes for those parameters here, independently of the notebook. They run under
  ``make rerun`` (``URR2RRU_RERUN=1``), which ``make test`` calls; elsewhere they are skipped.
"""

from __future__ import annotations

import ast
import html
import os
import re
from pathlib import Path

import numpy as np
import pytest

from urr2rru.geometry import Design
from urr2rru.paper.mechanism import DIMENSIONS_PRINTED

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
CHAPTERS = ("mobility", "position", "velocity", "singularity", "workspace", "transmission",
            "design")
"""The chapters about the design under study: each has a parameters cell."""
WITHOUT_PARAMETERS = ("errata", "provenance")
"""About the paper's printed text and the build: no design to change, no parameters cell."""


# ---------------------------------------------------------------- the chapters' sources

def code_cells(path):
    """(header, source) of each code cell of a jupytext percent script, in order."""
    parts = re.split(r"^# %%(.*)$", path.read_text(), flags=re.M)
    cells = [(parts[i], parts[i + 1]) for i in range(1, len(parts), 2)]
    return [(h, src) for h, src in cells if "[markdown]" not in h]


def is_parameters(header):
    return re.search(r"tags=\[[^\]]*\"parameters\"", header) is not None


ALLOWED = {0.0, 1.0, 2.0, 3.0, 4.0, 90.0, 180.0, 360.0}
"""Numbers that are not design numbers wherever they stand (right angles, small counts)."""
SIZE_KEYWORDS = {"digits", "max_points", "n", "count", "size", "decimals", "ncol", "stride",
                 "chunk", "axis", "start"}
"""Keyword arguments that take sizes, counts or display precision, never a design number."""


def _power_of_ten(v):
    return v > 0 and float(np.log10(v)).is_integer()


def _is_design_number(value):
    """A literal that reads as a length, angle or threshold of the design or its poses:
    anything of magnitude 5 or more that is not a power of ten or a right angle."""
    v = abs(float(value))
    return v >= 5 and v not in ALLOWED and not _power_of_ten(v)


def _exempt_nodes(tree):
    """Literal nodes that are sizes, seeds, indices or precisions: the arguments of
    random-generator seeds, range(), reshape(), np.delete(), sympy's Rational (exact test
    values), the sample-size argument of rng.uniform/normal/integers and the point count of
    linspace, round()'s digits, size keywords, slice bounds and subscripts."""
    out = set()

    def mark(node):
        out.update(id(n) for n in ast.walk(node))

    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            name = node.func.attr if isinstance(node.func, ast.Attribute) else getattr(
                node.func, "id", "")
            if name in ("default_rng", "range", "reshape", "seed", "delete", "R", "Rational"):
                for a in node.args:
                    mark(a)
            starred = any(isinstance(a, ast.Starred) for a in node.args)
            if name in ("uniform", "normal", "integers", "linspace") and (
                    len(node.args) >= 3 or starred):
                mark(node.args[-1])          # the sample size, the number of points
            if name == "round" and len(node.args) == 2:
                mark(node.args[1])
            for kw in node.keywords:
                if kw.arg in SIZE_KEYWORDS:
                    mark(kw.value)
        if isinstance(node, ast.Subscript):
            mark(node.slice)
        if isinstance(node, ast.JoinedStr):  # format specs inside f-strings
            for v in node.values:
                if isinstance(v, ast.FormattedValue) and v.format_spec is not None:
                    mark(v.format_spec)
    return out


def typed_design_numbers(source):
    """(line, text) of each literal of ``source`` that types a design number: a literal
    inside np.radians()/np.deg2rad() (a typed angle), or a design-sized number
    (:func:`_is_design_number`) that is not exempt (:func:`_exempt_nodes`)."""
    tree = ast.parse(source)
    exempt = _exempt_nodes(tree)
    angle_args = set()
    for node in ast.walk(tree):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                and node.func.attr in ("radians", "deg2rad")):
            for a in node.args:
                angle_args.update(id(n) for n in ast.walk(a)
                                  if isinstance(n, ast.Constant))
    found = []
    for node in ast.walk(tree):
        if not (isinstance(node, ast.Constant) and type(node.value) in (int, float)):
            continue
        if id(node) in exempt:
            continue
        if (id(node) in angle_args and abs(node.value) not in ALLOWED) or _is_design_number(
                node.value):
            found.append((node.lineno, ast.get_source_segment(source, node)))
    return found


def test_the_lint_finds_typed_design_numbers():
    """The lint itself: it flags the typed numbers of issue 31 and passes their fixes."""
    flagged = typed_design_numbers(
        "r = chords[:, 0] / 800\npose = (np.radians(10.0), np.radians(-15.0), 560.0)\n"
        "heights = [300.0, round(z_low + 36), 650.0]\nb = np.arange(-50, 51, 1.0)\n")
    assert sorted(t for _, t in flagged) == sorted(["800", "10.0", "15.0", "560.0", "300.0",
                                                    "36", "650.0", "50", "51"])
    assert typed_design_numbers(
        "r = chords[:, 0] / (2 * design.l)\nrng = np.random.default_rng(2018)\n"
        "b = rng.uniform(-0.5, 0.5, 300)[:200]\nx = f'{v:.3f}'\nt = frame_table(f, digits=6)\n"
        "w = np.linspace(-a, a, 81)\n") == []


@pytest.mark.parametrize("name", CHAPTERS + WITHOUT_PARAMETERS)
def test_no_design_number_typed_outside_the_parameters_cell(name):
    path = NOTEBOOKS / f"{name}.py"
    offenders = []
    for k, (header, source) in enumerate(code_cells(path)):
        if is_parameters(header):
            continue
        offenders += [f"cell {k}, line {line}: {text}" for line, text in
                      typed_design_numbers(source)]
    assert not offenders, (f"{path.name}: design numbers typed outside the parameters cell "
                           "(move them into it, or compute them):\n" + "\n".join(offenders))


@pytest.mark.parametrize("name", CHAPTERS)
def test_the_first_code_cell_holds_the_parameters(name):
    """One parameters cell, the first code cell, visible (no hide/remove tag), holding the
    design as l, e1, e2, H, limit_deg with the paper's printed values as defaults."""
    cells = code_cells(NOTEBOOKS / f"{name}.py")
    tagged = [k for k, (h, _) in enumerate(cells) if is_parameters(h)]
    assert tagged == [0], f"{name}: the parameters cell must be the one first code cell"
    header, source = cells[0]
    assert "hide-" not in header, f"{name}: the parameters cell is hidden"
    assert "remove-" not in header, f"{name}: the parameters cell is removed"
    values = {}
    exec(compile(source, f"{name}: parameters", "exec"), {}, values)  # literals only
    paper = (DIMENSIONS_PRINTED["l"], DIMENSIONS_PRINTED["e1"], DIMENSIONS_PRINTED["e2"],
             DIMENSIONS_PRINTED["H"], DIMENSIONS_PRINTED["joint_limit_deg"])
    assert tuple(values[k] for k in ("l", "e1", "e2", "H", "limit_deg")) == paper


@pytest.mark.parametrize("name", WITHOUT_PARAMETERS)
def test_the_chapters_about_the_paper_text_have_no_parameters(name):
    assert not any(is_parameters(h) for h, _ in code_cells(NOTEBOOKS / f"{name}.py"))


# ---------------------------------------------------------------- the parameters reach the code

def test_the_threshold_of_good_transmission_is_an_argument():
    """evaluate(..., good=): GTW is {Γ >= good}; its share is 1 at good = 0, 0 above the
    largest Γ, and at 0.6 the share of the kept poses' cell weights with Γ >= 0.6 (the
    weights are those of a uniform grid here: one z0 step, so equal per pose)."""
    from urr2rru import design as D
    from urr2rru.design.sweep import AtlasSpec
    from urr2rru.design.sweep import atlas

    grid = D.PoseGrid(float(np.radians(8.0)), 0.08)
    design = study(e1=200.0)
    at = {g: D.evaluate(design, grid, ("ends",), good=g, keep_poses=True)["ends"]
          for g in (0.0, 0.6, 0.7, 1.01)}
    gam = at[0.6].poses_data["Gamma"]
    for r in D.GAMMA_READINGS:
        assert at[0.0].gtw_share[r] == pytest.approx(1.0)
        assert at[1.01].gtw_share[r] == 0.0
        assert at[0.6].gtw_share[r] >= at[0.7].gtw_share[r]
        assert (at[0.6].gtw_share[r] > 0) == bool(np.any(gam[r] >= 0.6))
    assert D.evaluate(design, grid, ("ends",))["ends"].gtw_share == at[0.7].gtw_share
    spec = AtlasSpec(n=2, grid=grid, readings=("ends",), good=0.6)
    first = atlas(spec).metrics[0][0]["ends"]
    again = D.evaluate(first.design, grid, ("ends",), good=0.6)["ends"]
    assert first.gtw_share == again.gtw_share
    assert spec.describe()["good"] == 0.6


def test_tables_1_and_2_at_another_design_say_that_no_pose_reproduces_a_row():
    """At l = 420 mm the printed inputs of Table 1 (four inputs, three degrees of freedom)
    are inconsistent: the compared tables say so instead of failing."""
    from urr2rru.figures import position as figures_position
    from urr2rru.paper.position import TABLE1_PRINTED
    from urr2rru.position import forward_kinematics

    design = study(l=420.0)
    empty = [not forward_kinematics(np.radians(r), design, tol=np.radians(0.01))
             for r in TABLE1_PRINTED]
    assert any(empty)
    text = html.unescape(figures_position.table1(design)._repr_html_())
    assert text.count("no pose of this design reproduces the four inputs") == sum(empty)
    assert html.unescape(figures_position.table2(design)._repr_html_()).count(
        "no pose reproduces the four printed inputs") == sum(empty)


def test_the_banner_says_which_design_and_where_the_paper_is_compared():
    from urr2rru.formatting import design_banner
    from urr2rru.geometry import PAPER_DESIGN

    assert design_banner(PAPER_DESIGN).startswith("The design under study is the paper's")
    text = design_banner(study(l=450.0))
    assert "not the paper's" in text
    assert "l 400 mm → 450 mm" in text
    assert "compared at the paper's design" in text


# ---------------------------------------------------------------- the reruns

RERUN = os.environ.get("URR2RRU_RERUN") == "1"
rerun = pytest.mark.skipif(not RERUN, reason="papermill reruns: `make rerun` (URR2RRU_RERUN=1)")


def execute(name, tmp_path, **parameters):
    """Run notebooks/NAME.ipynb by papermill with ``parameters``; returns (the executed
    notebook, all its output text: plain, Markdown and HTML, unescaped)."""
    import nbformat
    import papermill

    out = tmp_path / f"{name}.ipynb"
    papermill.execute_notebook(str(NOTEBOOKS / f"{name}.ipynb"), str(out),
                               parameters=parameters, kernel_name="python3",
                               cwd=str(NOTEBOOKS), progress_bar=False, log_output=False)
    nb = nbformat.read(out, as_version=4)
    texts = []
    for cell in nb.cells:
        for o in cell.get("outputs", []):
            if o.get("output_type") == "stream":
                texts.append(o.get("text", ""))
            if o.get("output_type") == "error":
                texts.append("ERROR " + o.get("ename", ""))
            for mime in ("text/plain", "text/markdown", "text/html"):
                data = o.get("data", {}).get(mime)
                if data:
                    texts.append(data if isinstance(data, str) else "".join(data))
    text = html.unescape("\n".join(texts)).replace("\u2212", "-")
    return nb, text


def injected(nb):
    """The source of papermill's injected-parameters cell."""
    cells = [c for c in nb.cells if "injected-parameters" in c.metadata.get("tags", [])]
    assert len(cells) == 1
    return cells[0].source


def study(**changes):
    from urr2rru.formatting import chapter_design
    values = dict(l=DIMENSIONS_PRINTED["l"], e1=DIMENSIONS_PRINTED["e1"],
                  e2=DIMENSIONS_PRINTED["e2"], H=DIMENSIONS_PRINTED["H"],
                  limit_deg=DIMENSIONS_PRINTED["joint_limit_deg"])
    values.update(changes)
    return chapter_design(**values)


def assert_banner(text, design: Design):
    from urr2rru.formatting import design_text
    assert "The design under study is not the paper's" in text
    assert design_text(design) in text
    assert "compared at the paper's design" in text


def fmt(v, digits):
    return f"{v:.{digits}f}".replace("\u2212", "-")


@rerun
@pytest.mark.parametrize("l", [420.0, 380.0])
def test_position_rerun(tmp_path, l):
    """l = 420 mm: every evidence pose reachable, the design's inverse kinematics shown; l =
    380 mm: some Table 1 poses unreachable, named, and the chapter goes on."""
    from urr2rru.geometry import PAPER_DESIGN
    from urr2rru.paper.position import TABLE1_PRINTED
    from urr2rru.position import forward_kinematics
    from urr2rru.position import inverse_kinematics

    nb, text = execute("position", tmp_path, l=l)
    assert f"l = {l}" in injected(nb)
    design = study(l=l)
    assert_banner(text, design)
    # the evidence poses: the poses that reproduce Table 1 at the paper's design (found
    # here by the forward kinematics of the printed inputs)
    poses = np.array([[(s.beta, s.gamma, s.z0) for s in forward_kinematics(
        np.radians(row), PAPER_DESIGN, tol=np.radians(0.01))][0] for row in TABLE1_PRINTED])
    theta = inverse_kinematics(*poses.T, design, on_unreachable="nan").theta
    reach = np.isfinite(theta).all(-1)
    assert f"{int(reach.sum())} of 4 evidence poses are reachable" in text
    for k in np.flatnonzero(reach):
        for v in np.degrees(theta[k]):
            assert fmt(v, 2) in text
    if not reach.all():
        assert "cannot be computed" in text
        assert ", ".join(str(k + 1) for k in np.flatnonzero(~reach)) in text
    # Table 1 stays at the paper's design: its verdict holds whatever l is
    assert "reproduces all four inputs" in text


@rerun
def test_workspace_rerun(tmp_path):
    """l = 450 mm on a 4°, 8 mm grid: the ranges of the design's workspace, the stretched
    branch at |B1A1| / 2l = 1 (not 450/400), the grid in the prose."""
    from urr2rru import workspace as W
    from urr2rru.grid import pose_axes

    params = dict(l=450.0, step_deg=4.0, step_mm=8.0, wide_step_deg=8.0, wide_step_mm=16.0,
                  tool_lengths_mm=[0.0, 100.0, 50.0])
    nb, text = execute("workspace", tmp_path, **params)
    assert "step_deg = 4.0" in injected(nb)
    design = study(l=450.0)
    assert_banner(text, design)
    res = W.search(*pose_axes(W.eq37_box(design), np.radians(4.0), 8.0), design)
    ends = res.summary("ends")
    assert (f"β ∈ ±{ends['beta_deg'][1]:.0f}°, γ ∈ ±{ends['gamma_deg'][1]:.0f}°, z0 ∈ "
            f"[{ends['z0_mm'][0]:.1f}, {ends['z0_mm'][1]:.1f}] mm") in text
    assert f"{res.regular.size} + " in text
    assert "Fig. 9's grid: 4°, 8 mm" in text
    assert "1.000000" in text
    assert "1.125000" not in text
    assert "1° and 2 mm" not in text


@rerun
def test_transmission_rerun(tmp_path):
    """e1 = 200 mm, the pose (5°, −10°, 600 mm), Γ ≥ 0.6, 41 × 41 atlases: the indices at
    that pose; the paper's claim stays at the paper's design and its threshold."""
    from urr2rru import transmission
    from urr2rru.geometry import PAPER_DESIGN

    params = dict(e1=200.0, pose_deg=[5.0, -10.0, 600.0], good=0.6, atlas_n=41)
    nb, text = execute("transmission", tmp_path, **params)
    assert "good = 0.6" in injected(nb)
    design = study(e1=200.0)
    assert_banner(text, design)
    b, g = np.radians(5.0), np.radians(-10.0)
    assert "The pose: β = 5.0°, γ = -10.0°, z0 = 600.0 mm." in text
    for r in ("paper", "best-combination"):
        gam = transmission.local_transmission_index(b, g, 600.0, design, reading=r)["Gamma"]
        assert f"Γ ({r}) = **{float(gam):.4f}**" in text
    share = transmission.good_transmission_share(300.0, PAPER_DESIGN, 0.7, reading="paper")
    assert f"covers {100 * share:.1f} % of the atlas" in text       # the paper's claim
    own = transmission.good_transmission_share(300.0, design, 0.6, 41, reading="paper")
    assert f"covers {100 * own:.1f} % of the 41 × 41 atlas" in text
    assert "At β = 10°, γ = −15°, z0 = 560 mm" not in text


@rerun
def test_design_rerun(tmp_path):
    """e1 = 200 mm, Γ ≥ 0.6, 5 × 5 atlases on coarse grids: the design's metrics with its
    threshold, its ratios; the paper's claims stay at the paper's design."""
    from urr2rru import design as D
    from urr2rru.figures.design import metrics_frame

    params = dict(e1=200.0, good=0.6, atlas_n=5, atlas_step_deg=6.0, atlas_step_l=0.06,
                  raised_n=4, raised_step_deg=8.0, raised_step_l=0.08, step_deg=6.0,
                  step_l=0.06, convergence_grids=[[8.0, 0.08], [6.0, 0.06]],
                  limits_deg=[50.0, 70.0])
    nb, text = execute("design", tmp_path, **params)
    assert "good = 0.6" in injected(nb)
    design = study(e1=200.0)
    assert_banner(text, design)
    assert "sits at e1/l = 0.500, e2/l = 1.000" in text
    grid = D.PoseGrid(float(np.radians(6.0)), 0.06)
    metrics = D.evaluate(design, grid, good=0.6)
    frame = metrics_frame([(r, m) for r, m in metrics.items()])
    for r in metrics:
        assert frame.loc[r, "GTW share [%] (paper's Γ / best comb.)"] in text
        assert frame.loc[r, "GTI (paper's Γ / best comb.)"] in text
    assert "GTW share (Γ ≥ 0.6)" in text or "Γ ≥ 0.6" in text
    assert "The paper's design sits at" not in text


@rerun
def test_mobility_rerun(tmp_path):
    """l = 450 mm, another tilted pose: the common constraint at that pose, the command."""
    from urr2rru import mobility as mo
    from urr2rru import screws as sc

    nb, text = execute("mobility", tmp_path, l=450.0, tilted_deg=[15.0, -5.0, 560.0])
    assert "tilted_deg" in injected(nb)
    design = study(l=450.0)
    assert_banner(text, design)
    pose = (np.radians(15.0), np.radians(-5.0), 560.0)
    W_ = mo.branch_constraint_wrenches(mo.branch_joint_twists(*pose, design), design)
    common = sc.normalize(sc.span_intersection([W_[i] for i in range(4)], design.l))[0]
    common = common * np.sign(common[5])
    assert f"a couple {np.degrees(np.arccos(common[5])):.1f}° from Z" in text
    assert "`urr2rru mobility 15 -5 560 --l 450" in text


@rerun
def test_velocity_rerun(tmp_path):
    """l = 450 mm, another evidence pose: J at that pose."""
    from urr2rru.velocity import velocity_matrices

    nb, text = execute("velocity", tmp_path, l=450.0, pose_deg=[-6.0, 9.0, 560.0])
    assert "pose_deg" in injected(nb)
    design = study(l=450.0)
    assert_banner(text, design)
    one = velocity_matrices(np.radians(-6.0), np.radians(9.0), 560.0, design)
    assert "At β = -6°, γ = 9°, z0 = 560 mm:" in text
    for v in (one.J[0, 0], one.J[2, 2], one.J_actuated[3, 1]):
        assert fmt(v, 5) in text


@rerun
def test_singularity_rerun(tmp_path):
    """e2 = 380 mm (no self-motion) on a 2°, 4 mm grid of §5's box: the reachable share and
    the smallest σ_min of the search."""
    from urr2rru import singularity as sg

    nb, text = execute("singularity", tmp_path, e2=380.0, step_deg=2.0, step_mm=4.0)
    assert "step_mm = 4.0" in injected(nb)
    design = study(e2=380.0)
    assert_banner(text, design)
    step = (float(np.radians(2.0)), float(np.radians(2.0)), 4.0)
    search = sg.search_box(design, None, step)
    assert f"**{100 * search.reachable_share:.1f}%** of the box is reachable" in text
    for v in search.summary()["measures"].values():
        assert fmt(v["sigma_min"], 4) in text
    assert "no self-motion for this design" in text
