import matplotlib

matplotlib.use("Agg")  # tests only; the notebooks keep the inline backend

import re  # noqa: E402

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from _helpers import design_figure_builders  # noqa: E402
from urr2rru import constraint  # noqa: E402
from urr2rru import singularity  # noqa: E402
from urr2rru import transmission as tr  # noqa: E402
from urr2rru import workspace as W  # noqa: E402
from urr2rru.figures import constraint as figures_constraint  # noqa: E402
from urr2rru.figures import mechanism as figures_mechanism  # noqa: E402
from urr2rru.figures import mobility as figures_mobility  # noqa: E402
from urr2rru.figures import position as figures_position  # noqa: E402
from urr2rru.figures import singularity as figures_singularity  # noqa: E402
from urr2rru.figures import stiffness as figures_stiffness  # noqa: E402
from urr2rru.figures import transmission as figures_transmission  # noqa: E402
from urr2rru.figures import velocity as figures_velocity  # noqa: E402
from urr2rru.figures import workspace as figures_workspace  # noqa: E402
from urr2rru.geometry import PAPER_DESIGN  # noqa: E402
from urr2rru.geometry import Design  # noqa: E402
from urr2rru.grid import pose_axes  # noqa: E402
from urr2rru.position import examples  # noqa: E402
from urr2rru.velocity import velocity_matrices  # noqa: E402

FIGURE_MODULES = (figures_mechanism, figures_mobility, figures_position, figures_velocity,
                  figures_singularity, figures_workspace, figures_transmission,
                  figures_constraint, figures_stiffness)
# Public names of the figure modules that are not figures: helpers that draw onto a given
# axis, and the compared tables.
HELPERS = {"draw_mechanism", "draw_branch1_screws"}
TABLES = {"BRANCH_LABELS", "table1", "table2", "table3", "roots_frame", "LEVELS"}


# --- cheap but real inputs (coarse grids), built with the package's own functions ---

def _coarse_workspace(design=PAPER_DESIGN, readings=W.READINGS):
    # eq 37's box at 10 deg x 10 deg x 40 mm: 11 x 11 x 8 poses
    axes = pose_axes(W.eq37_box(design), np.radians(10.0), 40.0)
    return W.search(*axes, design, readings=readings)


def _figure_mechanism():
    return figures_mechanism.figure_mechanism()


def _figure5():
    return figures_position.figure5(examples.table2_analysis())


def _atlases():
    atlases = []
    for z in (300.0, 650.0):
        for reading in ("paper", "best-combination"):
            b, g, G = tr.lti_atlas(z, PAPER_DESIGN, reading=reading, n=9)
            atlases.append({"z0": z, "reading": reading, "beta": b, "gamma": g, "Gamma": G})
    return atlases


def _figure10():
    return figures_transmission.figure10(_atlases()[:3])  # one reading misses a height


def _figure10_with_blank_panel():
    # 2 readings x 2 heights: every panel drawn
    return figures_transmission.figure10(_atlases())


def _figure3():
    return figures_mobility.figure3((0.0, 0.0, 550.0), (np.radians(20.0), np.radians(10.0), 500.0),
                            PAPER_DESIGN)


def _figure7():
    return figures_workspace.figure7()


def _figure8():
    return figures_workspace.figure8()


def _figure9():
    return figures_workspace.figure9(_coarse_workspace(), "ends", rng=np.random.default_rng(9),
                            max_points=300)


def _figure_variants():
    return figures_workspace.figure_variants(_coarse_workspace())


def _figure_y_extent():
    H_values = np.array([0.0, 100.0, 200.0])
    y_extent, predicted = [], []
    for H in H_values:
        s = _coarse_workspace(Design(H=H), readings=("ends",)).summary("ends")
        y_extent.append(s["tool_tip_mm"]["y"][1] - s["tool_tip_mm"]["y"][0])
        predicted.append(H * (np.sin(np.radians(s["gamma_deg"][1]))
                              - np.sin(np.radians(s["gamma_deg"][0]))))
    return figures_workspace.figure_y_extent(H_values, y_extent, predicted)


def _figure6():
    return figures_singularity.figure6(singularity.singular_poses(PAPER_DESIGN), PAPER_DESIGN)


def _sigma_slices():
    # the paper's box at 10 deg x 10 deg x 50 mm: 11 x 11 x 9 poses
    search = singularity.search_box(PAPER_DESIGN, step=(np.radians(10.0), np.radians(10.0), 50.0),
                           threads=1)
    return figures_singularity.sigma_slices(search, "G_paper", [300.0, 450.0, 600.0],
                                 self_motion_height=singularity.parallelogram_height(PAPER_DESIGN))


def _jacobian_comparison():
    sweep = np.radians(np.linspace(-40, 40, 9))
    gamma, z0 = np.radians(10.0), 400.0
    mm = velocity_matrices(sweep, gamma, z0, PAPER_DESIGN)
    return figures_velocity.jacobian_comparison(sweep, mm.J, mm.J_actuated, gamma, z0)


def _constraint_maps():
    panels = []
    for z in (300.0, 650.0):
        b, g, G = tr.lti_atlas(z, PAPER_DESIGN, n=9)
        _, _, M = constraint.constraint_map(z, PAPER_DESIGN, n=9)
        panels += [{"row": "Γ", "z0": z, "beta": b, "gamma": g, "values": G},
                   {"row": "Θ", "z0": z, "beta": b, "gamma": g, "values": M["Theta"]["paper"]}]
    return figures_constraint.figure_maps(panels)


def _constraint_distribution():
    b, g, z = np.zeros(5), np.linspace(-0.3, 0.3, 5), np.full(5, 560.0)
    theta = constraint.constraint_indices(b, g, z)["Theta"]["paper"]
    return figures_constraint.figure_distribution(
        [{"label": "Θ", "values": theta, "weights": np.ones(5)}])


def _constraint_atlas():
    from dataclasses import replace

    from urr2rru.design import PoseGrid
    from urr2rru.design import sweep
    spec = replace(sweep.BOOK_LIMIT_ATLAS, n=2, grid=PoseGrid(angle_step=float(np.radians(8.0)),
                                                                length_step=0.08))
    return figures_constraint.figure_atlas_shift(sweep.atlas(spec), "ends", paper=(0.6, 1.0))


def _figure_maps():
    from urr2rru.stiffness import stiffness_maps
    axis = np.radians(np.arange(-12.0, 12.1, 3.0))
    return figures_stiffness.figure_maps(stiffness_maps(axis, axis, 700.0))


def _figure_poses():
    # three consistent poses of Table 1 and one beyond every branch's reach
    poses = [(s[0].beta, s[0].gamma, s[0].z0) for _, _, s in examples.table1_analysis()][:3]
    return figures_position.figure_poses(poses + [(0.0, 0.0, 4 * PAPER_DESIGN.l)], PAPER_DESIGN)


# (function name, builder, expected paper figure text or None)
CASES = [
    ("figure_mechanism", _figure_mechanism, "Figs. 1, 2, 4"),
    ("figure5", _figure5, "Fig. 5"),
    ("figure_poses", _figure_poses, None),
    ("figure10", _figure10, "Fig. 10"),
    ("figure10", _figure10_with_blank_panel, "Fig. 10"),
    ("figure3", _figure3, "Fig. 3"),
    ("figure7", _figure7, "Fig. 7"),
    ("figure8", _figure8, "Fig. 8"),
    ("figure9", _figure9, "Fig. 9"),
    ("figure_variants", _figure_variants, None),
    ("figure_y_extent", _figure_y_extent, None),
    ("figure6", _figure6, "Fig. 6"),
    ("sigma_slices", _sigma_slices, None),
    ("jacobian_comparison", _jacobian_comparison, None),
    ("figure_maps", _constraint_maps, None),
    ("figure_distribution", _constraint_distribution, None),
    ("figure_atlas_shift", _constraint_atlas, None),
    ("figure_maps", _figure_maps, None),
]


def _titles(fig):
    texts = []
    if fig._suptitle is not None:
        texts.append(fig._suptitle.get_text())
    texts += [ax.get_title() for ax in fig.axes]
    return texts


def _is_colorbar(ax):
    return getattr(ax, "_colorbar", None) is not None


def _is_off(ax):
    # Axes3D hides its 2-D frame (axison is False) and keeps its own switch
    return not (ax._axis3don if ax.name == "3d" else ax.axison)


@pytest.mark.parametrize(("name", "build", "fig_number"), CASES,
                         ids=[f"{c[0]}-{c[1].__name__.lstrip('_')}" for c in CASES])
def test_figure_caption_and_labels(name, build, fig_number):
    fig = build()
    try:
        assert isinstance(fig, matplotlib.figure.Figure)
        titles = _titles(fig)
        caption = " | ".join(titles)
        # the caption in the book names the function; the title names no module path
        assert "urr2rru." not in caption, caption
        if fig_number is not None:
            # "Fig. 1" must not be satisfied by "Fig. 10"
            assert re.search(re.escape(fig_number) + r"(?!\d)", caption), caption
        checked = 0
        for ax in fig.axes:
            if _is_colorbar(ax) or _is_off(ax):
                continue  # colorbars carry their own label; flow charts/blank panels are off
            if not ax.has_data():
                continue
            checked += 1
            assert ax.get_xlabel().strip(), (name, ax.get_title())
            assert ax.get_ylabel().strip(), (name, ax.get_title())
            if ax.name == "3d":
                assert ax.get_zlabel().strip(), (name, ax.get_title())
        if name != "figure8":  # the flow chart is the only figure without data axes
            assert checked, f"{name}: no data axes were checked"
    finally:
        plt.close(fig)


def test_caption_cases_cover_every_figure_function():
    public = {n for m in FIGURE_MODULES for n in m.__all__}
    figure_functions = public - HELPERS - TABLES
    # a new public function of a figure module must be a figure with a case here or a helper
    assert {c[0] for c in CASES} == figure_functions
    assert HELPERS | TABLES <= public


def test_custom_titles_carry_no_module_path():
    """A caller's own title reaches the figure without a module path (a credit it carries
    is taken out: the book's caption names the function that regenerates the figure)."""
    from urr2rru.figures.style import credited
    assert credited("σ_min", "singularity.sigma_slices") == "σ_min"
    assert credited("x — urr2rru.figures.singularity.sigma_slices",
                    "singularity.sigma_slices") == "x"


# --- legibility at the book's column width -------------------------------------------------
# Assumption (the book's theme, sphinx-book-theme, read at 1400 px): the text column of a
# chapter is about 750 px wide and the body text 16 px. A figure is shown at its natural
# pixel width (saved with bbox_inches="tight", as the inline backend does) scaled down to
# the column, never up beyond its natural size; a text of s pt in a figure saved at d dpi
# is s·d/72 px at natural size. Every text must show at >= 80 % of the body text.
COLUMN_PX = 750
BODY_PX = 16
SMALLEST_SHARE = 0.8
CREDIT = re.compile(r"urr2rru\.figures\.\w+\.\w+")


def _png_width(fig):
    import io

    from PIL import Image
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", bbox_inches="tight")
    buffer.seek(0)
    with Image.open(buffer) as image:
        return image.size[0]


def _texts(fig):
    from matplotlib.text import Text
    return [t for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip()
            and t.get_figure() is not None]


@pytest.mark.parametrize(("name", "build", "fig_number"), CASES,
                         ids=[f"{c[0]}-{c[1].__name__.lstrip('_')}" for c in CASES])
def test_figure_text_is_legible_at_the_column_width(name, build, fig_number):
    fig = build()
    try:
        dpi = fig.get_dpi()
        assert dpi >= 200, (name, dpi)
        width = _png_width(fig)  # draws the figure: tick labels exist from here on
        scale = min(1.0, COLUMN_PX / width)
        small = sorted({(round(t.get_fontsize() * dpi / 72 * scale, 1), t.get_text()[:40])
                        for t in _texts(fig)
                        if t.get_fontsize() * dpi / 72 * scale < SMALLEST_SHARE * BODY_PX})
        assert not small, f"{name} ({width} px wide): text below 80 % of the body: {small[:8]}"
    finally:
        plt.close(fig)


HYPHEN_MINUS = re.compile(r"(?<![\w.\-\u2212])-(?=\.?\d)")
"""A hyphen written for a number's minus sign outside math text ("γ = -15°"; matplotlib's
tick labels and mathtext print U+2212, a plain string its hyphen)."""


def _hyphen_minus(texts):
    return [t.get_text() for t in texts
            if HYPHEN_MINUS.search(re.sub(r"\$[^$]*\$", "", t.get_text().replace(r"\$", "")))]


def test_the_hyphen_minus_rule_sees_a_hyphen_for_a_minus():
    from matplotlib.text import Text
    texts = [Text(text=t) for t in ("γ = -15°", "$-15$°", "β = \u221215°", "eqs 29-30",
                                    "2018-01")]
    assert _hyphen_minus(texts) == ["γ = -15°"]


@pytest.mark.parametrize(("name", "build", "fig_number"), CASES,
                         ids=[f"{c[0]}-{c[1].__name__.lstrip('_')}" for c in CASES])
def test_figure_text_has_no_raw_underscores_and_no_hyphen_minus(name, build, fig_number):
    """Subscripts are math text ($\\sigma_{\\min}$), not a raw "σ_min" (the credit, a
    Python name, excepted); a negative number has the minus sign, not a hyphen."""
    fig = build()
    try:
        fig.canvas.draw()
        raw = [t.get_text() for t in _texts(fig)
               if "_" in re.sub(r"\$[^$]*\$", "", CREDIT.sub("", t.get_text()).replace(r"\$", ""))]
        assert not raw, f"{name}: {raw[:5]}"
        assert not _hyphen_minus(_texts(fig)), f"{name}: {_hyphen_minus(_texts(fig))[:5]}"
    finally:
        plt.close(fig)


@pytest.fixture(scope="module")
def tiny_atlas():
    from urr2rru.design import PoseGrid
    from urr2rru.design.sweep import AtlasSpec
    from urr2rru.design.sweep import atlas
    return atlas(AtlasSpec(n=2, grid=PoseGrid(angle_step=float(np.radians(8.0)),
                                             length_step=0.08), readings=("ends",)))


@pytest.mark.parametrize("name", ["figure_atlas", "figure_workspace_atlas", "figure_fronts",
                                  "figure_mechanisms"])
def test_design_figure_text_is_legible_with_no_raw_underscores_or_hyphen_minus(tiny_atlas, name):
    fig = design_figure_builders(tiny_atlas)[name]()
    try:
        dpi = fig.get_dpi()
        assert dpi >= 200
        scale = min(1.0, COLUMN_PX / _png_width(fig))
        texts = _texts(fig)
        small = sorted({(round(t.get_fontsize() * dpi / 72 * scale, 1), t.get_text()[:40])
                        for t in texts
                        if t.get_fontsize() * dpi / 72 * scale < SMALLEST_SHARE * BODY_PX})
        assert not small, f"{name}: text below 80 % of the body: {small[:8]}"
        raw = [t.get_text() for t in texts
               if "_" in re.sub(r"\$[^$]*\$", "", CREDIT.sub("", t.get_text()))]
        assert not raw, f"{name}: {raw[:5]}"
        assert not _hyphen_minus(texts), f"{name}: {_hyphen_minus(texts)[:5]}"
    finally:
        plt.close(fig)


def _label_boxes(fig):
    """(what, window extent) of every axis label and tick label of every axes."""
    out = []
    for ax in fig.axes:
        axes = [ax.xaxis, ax.yaxis] + ([ax.zaxis] if ax.name == "3d" else [])
        for axis in axes:
            for t in [axis.label, *axis.get_ticklabels()]:
                if t.get_visible() and t.get_text().strip():
                    out.append((f"{ax.get_title() or '(untitled)'}: {t.get_text()!r}",
                                t.get_window_extent()))
    return out


def _figure9_book_grid():
    """Fig. 9 on a grid close to the book's (2°, 4 mm; the coarse one above puts every
    pose of the workspace on X = 0, and the 3-D panel's box is a needle)."""
    design = Design(l=400.0, e1=250.0, e2=400.0, H=50.0, joint_limit=np.radians(50.0))
    res = W.search(*pose_axes(W.eq37_box(design), np.radians(2.0), 4.0), design,
                   np.radians(5.0))
    return figures_workspace.figure9(res, "ends", rng=np.random.default_rng(9),
                                     max_points=3000)


LAYOUT_CASES = [c for c in CASES if c[0] != "figure9"] + [
    ("figure9", _figure9_book_grid, "Fig. 9")]


@pytest.mark.parametrize(("name", "build", "fig_number"), LAYOUT_CASES,
                         ids=[f"{c[0]}-{c[1].__name__.lstrip('_')}" for c in LAYOUT_CASES])
def test_no_axis_label_over_a_panel_title(name, build, fig_number):
    """An axis label or tick label (a 3-D axis' short Y axis reaches below its panel) never
    lies on another panel's title (issue 32: Fig. 9's "Y [mm]" on "YZ projection")."""
    fig = build()
    try:
        fig.canvas.draw()
        titles = [(ax.get_title(), ax.title.get_window_extent()) for ax in fig.axes
                  if ax.get_title().strip()]
        hits = [f"{what} on the title {title!r}" for what, box in _label_boxes(fig)
                for title, tbox in titles if box.overlaps(tbox)
                and not what.startswith(f"{title}:")]
        assert not hits, f"{name}: " + "; ".join(hits)
    finally:
        plt.close(fig)
