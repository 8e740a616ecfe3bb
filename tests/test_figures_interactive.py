"""The interactive figures' specs (urr2rru.figures.interactive): strict JSON, deterministic
HTML, and data equal to the package's arrays recomputed here by other routes (the pose-wise
functions rather than the grids the builders slice, the joints of the inverse kinematics).
The browser side is tests/test_figures_browser.py."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from test_figure_captions import HYPHEN_MINUS
from urr2rru import singularity
from urr2rru import workspace as W
from urr2rru.figures.interactive import position
from urr2rru.figures.interactive import singularity as interactive_singularity
from urr2rru.figures.interactive import transmission
from urr2rru.figures.interactive import workspace
from urr2rru.figures.interactive.display import LOADER
from urr2rru.figures.interactive.display import InteractiveFigure
from urr2rru.figures.interactive.display import rounded
from urr2rru.geometry import PAPER_DESIGN as PAPER
from urr2rru.geometry import base_points
from urr2rru.geometry import tool_tip
from urr2rru.grid import pose_axes
from urr2rru.position import examples
from urr2rru.position import inverse_kinematics
from urr2rru.transmission import local_transmission_index
from urr2rru.transmission import lti_atlas

ROOT = Path(__file__).resolve().parents[1]


def _as_array(nested):
    return np.array([[np.nan if v is None else v for v in row] for row in nested], dtype=float)


def _shown_texts(node, key=None):
    """The texts a reader sees in a plotly spec: every "text", "label" and "name" string or
    list of strings (titles, annotations, slider steps, colour-bar titles, legend entries,
    labels drawn at points)."""
    if isinstance(node, str):
        return [node] if key in ("text", "label", "name") else []
    if isinstance(node, dict):
        return [t for k, v in node.items() for t in _shown_texts(v, k)]
    if isinstance(node, list):
        return [t for v in node for t in _shown_texts(v, key)]
    return []


def test_the_shown_texts_of_a_spec():
    spec = {"layout": {"title": {"text": "A"}, "annotations": [{"text": "β = -8.32°"}],
                       "sliders": [{"steps": [{"label": "z0 = 5"}]}]},
            "data": [{"name": "base", "x": [-1], "hovertemplate": "%{x}", "text": ["B1"]}]}
    assert _shown_texts(spec) == ["A", "β = -8.32°", "z0 = 5", "base", "B1"]
    assert [t for t in _shown_texts(spec) if HYPHEN_MINUS.search(t)] == ["β = -8.32°"]


def _check_display(fig, name):
    hyphens = [t for t in _shown_texts(fig.spec) if HYPHEN_MINUS.search(t)]
    assert not hyphens, f"{name}: a hyphen for a minus sign in {hyphens[:3]}"
    text = json.dumps(fig.spec, allow_nan=False)  # strict JSON: NaN would raise
    assert "NaN" not in text
    assert "Infinity" not in text
    bundle = fig._repr_mimebundle_()
    assert set(bundle) == {"text/html", "text/plain"}
    assert bundle["text/plain"] == "Interactive version: in the HTML book."
    html = bundle["text/html"]
    assert f'id="urr-fig-{name}"' in html
    assert f'id="urr-fig-{name}-spec"' in html
    assert f'from "{LOADER}"' in html
    assert LOADER == "../_static/interactive-figures.mjs"
    assert (ROOT / "book" / "theme" / "interactive-figures.mjs").is_file()
    start = html.index('type="application/json"')
    body = html[html.index(">", start) + 1:html.index("</script>", start)]
    assert "<" not in body  # nothing in the spec can close the script element
    assert json.loads(body) == json.loads(text)
    assert fig._repr_mimebundle_() == bundle  # deterministic
    return html


def test_rounded_is_strict_json():
    out = rounded([[1.23456, np.nan], [-0.0001, np.inf]], 3)
    assert out == [[1.235, None], [0.0, None]]
    assert math.copysign(1.0, out[1][0]) == 1.0  # no -0.0
    with pytest.raises(ValueError, match="Out of range float"):
        InteractiveFigure("bad", [{"type": "scatter", "x": [float("nan")]}], {})
    with pytest.raises(TypeError):
        InteractiveFigure("bad", [{"type": "scatter", "x": np.zeros(2)}], {})
    with pytest.raises(ValueError, match="name"):
        InteractiveFigure("Bad id", [], {})


def test_figure10_frames_are_the_atlas():
    heights = [300.0, 620.0]
    fig = transmission.figure10(PAPER, heights=heights, n=11)
    _check_display(fig, "fig10")
    frames = fig.spec["frames"]
    assert [f["name"] for f in frames] == ["z0=300", "z0=620"]
    steps = fig.spec["layout"]["sliders"][0]["steps"]
    assert [s["args"][0] for s in steps] == [["z0=300"], ["z0=620"]]
    beta = np.radians(fig.spec["data"][0]["x"])
    gamma = np.radians(fig.spec["data"][0]["y"])
    assert np.allclose(beta, np.radians(np.linspace(-50, 50, 11)), atol=1e-6)
    for frame, z in zip(frames, heights, strict=True):
        for trace, reading in zip(frame["data"][:2], ("paper", "best-combination"),
                                  strict=True):
            G = _as_array(trace["z"])  # rows: gamma, columns: beta
            assert G.shape == (11, 11)
            for ig, ib in np.ndindex(G.shape):
                try:
                    want = float(local_transmission_index(beta[ib], gamma[ig], z, PAPER,
                                                          reading=reading)["Gamma"])
                except Exception:  # noqa: BLE001 (out of reach: blank in the map)
                    want = np.nan
                if np.isnan(want):
                    assert np.isnan(G[ig, ib]), (z, reading, ib, ig)
                else:
                    assert abs(G[ig, ib] - want) <= 0.0005 + 1e-12, (z, reading, ib, ig)
    assert frames[0]["data"][0]["z"] == fig.spec["data"][0]["z"]
    # the titles' shares of Γ > 0.7 are those of the book's 201 × 201 atlas
    for frame, z in zip(frames, heights, strict=True):
        for title, reading in zip(frame["layout"]["annotations"][:2],
                                  ("paper", "best-combination"), strict=True):
            G = lti_atlas(z, PAPER, n=201, reading=reading)[2]
            share = np.mean(G[np.isfinite(G)] > 0.7)
            assert title["text"].endswith(f"Γ > 0.7 on {100 * share:.1f} %"), title["text"]


def test_atlas_heights_span_eq37():
    heights = transmission.atlas_heights(PAPER)
    assert heights[0] == 300.0
    assert len(heights) == 13
    assert heights[-1] == round(np.sqrt(4 * PAPER.l ** 2 - (PAPER.e2 - PAPER.e1) ** 2))


@pytest.fixture(scope="module")
def search():
    box = {"beta": (-np.radians(40), np.radians(40)), "gamma": (-np.radians(30), np.radians(30)),
           "z0": (300.0, 620.0)}
    return singularity.search_box(PAPER, box=box, step=(np.radians(5.0), np.radians(5.0), 40.0))


def test_sigma_maps_are_the_search_slices(search):
    w_star = singularity.parallelogram_height(PAPER)
    fig = interactive_singularity.sigma_maps(search, self_motion_height=w_star, count=4, stride=2)
    _check_display(fig, "sigma-maps")
    ks = interactive_singularity.slice_indices(search, 4)
    assert ks == [0, 3, 5, 8]
    assert search.z0.size == 9
    gamma = np.radians(fig.spec["data"][0]["x"])
    beta = np.radians(fig.spec["data"][0]["y"])
    assert np.allclose(beta, search.beta[::2], atol=1e-6)
    assert np.allclose(gamma, search.gamma[::2], atol=1e-6)
    bb, gg = np.meshgrid(beta, gamma, indexing="ij")
    for frame, k in zip(fig.spec["frames"], ks, strict=True):
        z = search.z0[k]
        measures = singularity.forward_measures(bb, gg, np.full(bb.shape, z), PAPER)
        for trace, key in zip(frame["data"][:2], interactive_singularity.KEYS, strict=True):
            got, want = _as_array(trace["z"]), measures[key][..., -1]
            assert got.shape == want.shape
            assert np.array_equal(np.isnan(got), np.isnan(want))
            ok = ~np.isnan(want)
            assert np.all(np.abs(got[ok] - want[ok]) <= 0.00005 + 1e-12)
        lines = frame["data"][2]
        if z <= w_star:
            b = np.degrees(np.arccos(z / w_star))
            assert lines["y"][0] == pytest.approx(b, abs=1e-3)
            assert lines["y"][3] == pytest.approx(-b, abs=1e-3)
        else:
            assert lines["y"] == []


@pytest.fixture(scope="module")
def workspace_result():
    box = W.eq37_box(PAPER)
    return W.search(*pose_axes(box, np.radians(5.0), 20.0), PAPER)


def test_figure9_points_are_the_workspace(workspace_result):
    res = workspace_result
    fig = workspace.figure9(res, "ends", rng=np.random.default_rng(9), max_points=10 ** 6)
    _check_display(fig, "fig9")
    grey, coloured = fig.spec["data"]
    mask = res.mask("ends")
    ib, ig, iz = np.nonzero(mask)  # every pose: the subset is the whole set here
    tips = tool_tip(PAPER, res.beta[ib], res.gamma[ig], res.z0[iz])
    got = np.column_stack([coloured[c] for c in "xyz"])
    assert got.shape == tips.shape
    assert tips.shape[0] > 10
    order = lambda a: a[np.lexsort(np.round(a, 1).T[::-1])]  # noqa: E731
    assert np.allclose(order(got), order(tips), atol=0.05 + 1e-9)
    margin = np.degrees(PAPER.joint_limit - res.largest["ends"][mask].astype(float))
    assert np.allclose(np.sort(coloured["marker"]["color"]), np.sort(margin), atol=0.005 + 1e-9)
    assert min(coloured["marker"]["color"]) >= 0.0  # inside the limit
    assert len(grey["x"]) == int(res.mask("reach").sum()) > len(coloured["x"])
    assert fig.spec["layout"]["scene"]["zaxis"]["autorange"] == "reversed"  # Z down


def test_figure9_subset_size(workspace_result):
    fig = workspace.figure9(workspace_result, "ends", rng=np.random.default_rng(1), max_points=7)
    assert [len(t["x"]) for t in fig.spec["data"]] == [7, 7]
    again = workspace.figure9(workspace_result, "ends", rng=np.random.default_rng(1), max_points=7)
    assert again.to_html() == fig.to_html()


def test_figure5_draws_the_inverse_kinematics_joints():
    rows = examples.table2_analysis()
    fig = position.figure5(rows)
    _check_display(fig, "fig5")
    scenes = [key for key in fig.spec["layout"] if key.startswith("scene")]
    assert len(scenes) == len(rows) == 4
    consistent = [t for t in fig.spec["data"] if t["name"] == "consistent with Table 1"]
    base = [t for t in fig.spec["data"] if t["name"] == "base"]
    assert len(consistent) == len(base) == 4
    for trace, b, row in zip(consistent, base, rows, strict=True):
        s = row.solutions[0]
        sol = inverse_kinematics(s.beta, s.gamma, s.z0, PAPER)
        pts = np.array([[np.nan if v is None else v for v in trace[c]] for c in "xyz"]).T
        assert np.isnan(pts[:, 0]).sum() == 4  # platform square + 4 branches
        pieces = np.split(pts, np.flatnonzero(np.isnan(pts[:, 0])))
        pieces = [p[~np.isnan(p[:, 0])] for p in pieces]
        assert [len(p) for p in pieces] == [5, 3, 3, 3, 3]
        for i in range(4):
            assert np.allclose(pieces[1 + i][1], sol.elbows[i], atol=0.005 + 1e-9)
            assert np.allclose(pieces[1 + i][2], sol.platform[i], atol=0.005 + 1e-9)
        assert np.allclose(np.column_stack([b[c] for c in "xyz"])[:4],
                           base_points(PAPER)[[0, 2, 1, 3]], atol=0.005 + 1e-9)
    printed = [t for t in fig.spec["data"] if t["name"] == "Table 2 as printed"]
    assert len(printed) == sum(max(r.printed_reach) <= 1 for r in rows)


def _bilinear(x, y, z, px, py):
    """z (indexed [iy, ix], NaN allowed) at the points (px, py) of the grid x, y."""
    ix = np.clip(np.searchsorted(x, px) - 1, 0, len(x) - 2)
    iy = np.clip(np.searchsorted(y, py) - 1, 0, len(y) - 2)
    tx = (px - x[ix]) / (x[ix + 1] - x[ix])
    ty = (py - y[iy]) / (y[iy + 1] - y[iy])
    return ((1 - tx) * (1 - ty) * z[iy, ix] + tx * (1 - ty) * z[iy, ix + 1]
            + (1 - tx) * ty * z[iy + 1, ix] + tx * ty * z[iy + 1, ix + 1])


def test_figure10_draws_the_threshold_contour_and_says_when_nothing_is_reachable():
    heights = [300.0, 800.0]   # 800 mm: above eq 37's bound, no pose reachable
    fig = transmission.figure10(PAPER, heights=heights, n=21, threshold=0.7)
    spec = fig.spec
    x = np.array(spec["data"][0]["x"])
    y = np.array(spec["data"][0]["y"])
    first, last = spec["frames"]
    for k in (0, 1):   # both readings: a white Γ = 0.7 line where the map crosses 0.7
        z = _as_array(first["data"][k]["z"])
        line = first["data"][2 + k]
        px = np.array([np.nan if v is None else v for v in line["x"]])
        py = np.array([np.nan if v is None else v for v in line["y"]])
        ok = np.isfinite(px)
        assert ok.sum() > 10
        assert np.allclose(_bilinear(x, y, z, px[ok], py[ok]), 0.7, atol=2e-3)
    lines = [t for t in spec["data"] if t.get("mode") == "lines"]
    assert len(lines) == 2
    assert "Γ = 0.7" in lines[0]["name"]
    # one colour axis 0..1, a trace keeps its colour bar on an empty frame
    assert spec["layout"]["coloraxis"]["cmin"] == 0.0
    assert spec["layout"]["coloraxis"]["cmax"] == 1.0
    assert all(t.get("coloraxis") == "coloraxis" for t in spec["data"]
               if t["type"] == "heatmap")
    assert any(t["type"] == "scatter" and t.get("marker", {}).get("coloraxis")
               for t in spec["data"])
    assert all(v is None for row in last["data"][0]["z"] for v in row)
    note = last["layout"]["annotations"][-1]
    assert note["visible"]
    assert "z0 = 800 mm" in note["text"]
    assert not first["layout"]["annotations"][-1]["visible"]
    # fixed ranges: the layout does not reflow on an empty frame
    for axis in ("xaxis", "yaxis", "xaxis2", "yaxis2"):
        assert spec["layout"][axis]["autorange"] is False
    # a phone layout: the panels stacked (one above the other, full width)
    narrow = spec["narrow"]["layout"]
    assert narrow["xaxis"]["domain"] == narrow["xaxis2"]["domain"] == [0.0, 1.0]
    assert narrow["yaxis2"]["domain"][1] < narrow["yaxis"]["domain"][0]
    # the reader's symbols in hover labels and colour-bar titles
    text = json.dumps(spec, ensure_ascii=False)
    assert "G_paper" not in text
    assert "best-combination</extra>" not in text


def test_sigma_maps_share_one_colour_scale(search):
    fig = interactive_singularity.sigma_maps(search, count=4, stride=2)
    spec = fig.spec
    top = max(float(np.nanmax(search.sigma[k])) for k in interactive_singularity.KEYS)
    assert spec["layout"]["coloraxis"]["cmax"] == pytest.approx(top, abs=1e-4)
    maps = [t for t in spec["data"] if t["type"] == "heatmap"]
    assert len(maps) == 2
    assert all(t["coloraxis"] == "coloraxis" and "zmax" not in t for t in maps)
    assert "G_paper" not in json.dumps(spec)
    assert "G_actuated" not in json.dumps(spec)
    assert spec["narrow"]["layout"]["xaxis2"]["domain"] == [0.0, 1.0]


def test_figure9_is_drawn_in_true_aspect(workspace_result):
    fig = workspace.figure9(workspace_result, "ends", rng=np.random.default_rng(1),
                            max_points=50)
    assert fig.spec["layout"]["scene"]["aspectmode"] == "data"
    bar = fig.spec["data"][1]["marker"]["colorbar"]["title"]["text"]
    assert "_" not in bar
    assert "θ<sub>Timax</sub>" in bar
