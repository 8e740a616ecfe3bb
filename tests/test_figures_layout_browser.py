"""The interactive figures (urr2rru.figures.interactive) as a reader meets them, at a
desktop (1400 px) and a phone (420 px) width, in headless Chromium (the DevTools client and
server of tests/test_explorer_browser.py, the network off).

- On a phone each figure is drawn in its narrow layout (the panels of a pair of maps
  stacked, one above the other), on a desktop in its wide one.
- No two of its titles, annotations, colour bars, legend and modebar overlap; no colour bar
  lies over a plot; none of them is clipped by the figure's box.
- Every step of every slider (Fig. 10, the σ_min maps): the knob at its step's label, the
  colour bar(s) and the plot areas as at the first step, and a step whose maps are empty
  says so on the plot.
- The 3-D scenes of Fig. 5 and Fig. 9 at both widths: every axis tick label and title
  plotly draws lies inside the figure's div (nothing dark on a scene's outermost pixels).
- The σ_min maps on one colour scale; Fig. 10 draws its Γ = threshold contour; Fig. 9 in
  true aspect; hover labels and colour-bar titles in the reader's symbols (no ``G_paper``,
  no ``θ_Timax``).

Skipped without a built book or Chromium, unless URR2RRU_REQUIRE_BROWSER=1.
"""

from __future__ import annotations

import json
import re

import pytest

from test_explorer_browser import DevTools
from test_explorer_browser import console_errors
from test_explorer_browser import server  # noqa: F401 (the fixture)

PAGES = {"notebooks/position.html": ("fig5",),
         "notebooks/singularity.html": ("sigma-maps",),
         "notebooks/workspace.html": ("fig9",),
         "notebooks/transmission.html": ("fig10",)}
SLIDERS = ("fig10", "sigma-maps")
WIDTHS = (1400, 420)


@pytest.fixture(scope="module")
def browser():
    b = DevTools()
    for domain in ("Runtime", "Log", "Page"):
        b.page(f"{domain}.enable")
    yield b
    b.close()


_OPENED = {}


def _open(browser, server, page, width):  # noqa: F811 (the imported fixture's name)
    if _OPENED.get("at") != (page, width):
        browser.events.clear()
        browser.page("Emulation.setDeviceMetricsOverride", width=width, height=900,
                     deviceScaleFactor=1, mobile=width < 600)
        browser.page("Page.navigate", url=f"{server}/{page}")
        ready = " && ".join(f"document.getElementById('urr-fig-{i}')?.dataset.rendered"
                            " === 'true'" for i in PAGES[page])
        browser.wait(f"document.readyState === 'complete' && {ready}", 300)
        _OPENED["at"] = (page, width)


# The boxes of what a reader reads on a figure, in page coordinates.
_BOXES_JS = r"""(id) => {
  const gd = document.getElementById(id);
  const box = el => { const r = el.getBoundingClientRect();
                      return {x: r.left, y: r.top, r: r.right, b: r.bottom}; };
  const out = {div: box(gd), layout: gd.dataset.layout || null, items: []};
  const add = (kind, el, label) => {
    if (!el) return;
    const b = box(el);
    if (b.r - b.x < 1 || b.b - b.y < 1) return;
    out.items.push({kind, label: (label || '').trim().slice(0, 60), ...b});
  };
  gd.querySelectorAll('.g-gtitle .gtitle').forEach(e => add('title', e, e.textContent));
  gd.querySelectorAll('.annotation').forEach(e => {
    const t = e.querySelector('.annotation-text');
    if (t && t.textContent.trim()) add('annotation', e.querySelector('.annotation-text-g'),
                                       t.textContent);
  });
  gd.querySelectorAll('.colorbar').forEach(e => add('colorbar', e, 'colour bar'));
  gd.querySelectorAll('.legend').forEach(e => add('legend', e.querySelector('.bg'), 'legend'));
  gd.querySelectorAll('.nsewdrag').forEach(e => add('plot', e, e.dataset.subplot));
  add('modebar', gd.querySelector('.modebar'), 'modebar');
  return out;
}"""

_TEXT = ("title", "annotation", "colorbar", "legend", "modebar")


def _overlap(a, b, tol=1.0):
    return (min(a["r"], b["r"]) - max(a["x"], b["x"]) > tol
            and min(a["b"], b["b"]) - max(a["y"], b["y"]) > tol)


def _boxes(browser, name):
    return browser.js(f"({_BOXES_JS})('urr-fig-{name}')")


def _check_boxes(r, where):
    items = r["items"]
    text = [i for i in items if i["kind"] in _TEXT]
    assert any(i["kind"] == "title" for i in items), (where, "no title")
    bad = [(a["label"], b["label"]) for n, a in enumerate(text) for b in text[n + 1:]
           if _overlap(a, b)]
    assert not bad, f"{where}: overlapping {bad}"
    bars = [i for i in items if i["kind"] == "colorbar"]
    plots = [i for i in items if i["kind"] == "plot"]
    bad = [(b["label"], p["label"]) for b in bars for p in plots if _overlap(b, p)]
    assert not bad, f"{where}: colour bar over a plot {bad}"
    d = r["div"]
    clipped = [i["label"] for i in items
               if i["x"] < d["x"] - 1 or i["r"] > d["r"] + 1 or i["y"] < d["y"] - 1
               or i["b"] > d["b"] + 1]
    assert not clipped, f"{where}: clipped by the figure's box {clipped}"


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("page", sorted(PAGES))
def test_layout_fits_the_width(browser, server, page, width):  # noqa: F811
    _open(browser, server, page, width)
    for name in PAGES[page]:
        r = _boxes(browser, name)
        where = f"{name} at {width} px"
        assert r["layout"] == ("narrow" if width < 640 else "wide"), (where, r["layout"])
        _check_boxes(r, where)
        plots = [i for i in r["items"] if i["kind"] == "plot"]
        if width < 640 and len(plots) > 1:   # stacked: each plot below the one before
            plots.sort(key=lambda p: p["y"])
            for a, b in zip(plots, plots[1:]):
                assert a["b"] <= b["y"] + 1, (where, "panels not stacked", a, b)
    assert not console_errors(browser.events), console_errors(browser.events)


_STEP_JS = r"""async (id, i) => {
  const gd = document.getElementById(id);
  const step = gd._fullLayout.sliders[0].steps[i];
  await Plotly.animate(gd, ...step.args);
  await new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
  const grip = gd.querySelector('.slider-grip-rect').getBoundingClientRect();
  const labels = Array.from(gd.querySelectorAll('.slider-label-group text'))
    .map(t => { const r = t.getBoundingClientRect();
                return {text: t.textContent, x: r.left + r.width / 2}; });
  const centre = grip.left + grip.width / 2;
  const ticks = Array.from(gd.querySelectorAll('.slider-tick-rect'))
    .map(t => { const r = t.getBoundingClientRect(); return r.left + r.width / 2; });
  labels.sort((a, b) => Math.abs(a.x - centre) - Math.abs(b.x - centre));
  const axes = Object.keys(gd._fullLayout).filter(k => /^[xy]axis\d*$/.test(k)).sort()
    .map(k => [k, Math.round(gd._fullLayout[k]._offset), Math.round(gd._fullLayout[k]._length)]);
  const maps = gd.data.filter(t => t.type === 'heatmap');
  const empty = maps.length > 0 && maps.every(t => t.z.every(row => row.every(v => v === null)));
  return {active: gd._fullLayout.sliders[0].active, label: step.label, knob: labels[0].text,
          off: Math.abs(ticks[i] - centre), shown: labels.map(l => l.text),
          current: (gd.querySelector('.slider-group > .slider-label') || {}).textContent || '',
          bars: gd.querySelectorAll('.colorbar').length, axes, empty};
}"""


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("page", [p for p, names in sorted(PAGES.items())
                                  if any(n in SLIDERS for n in names)])
def test_every_slider_step_keeps_the_layout(browser, server, page, width):  # noqa: F811
    _open(browser, server, page, width)
    for name in (n for n in PAGES[page] if n in SLIDERS):
        count = browser.js(f"document.getElementById('urr-fig-{name}')"
                           "._fullLayout.sliders[0].steps.length")
        assert count >= 9
        first = None
        for i in range(count):
            r = browser.js(f"({_STEP_JS})('urr-fig-{name}', {i})")
            where = f"{name} at {width} px, step {i} ({r['label']})"
            assert r["active"] == i, where
            # the knob on its step's tick, and at its label where the label is drawn
            assert r["off"] <= 2, f"{where}: knob {r['off']:.1f} px off its tick"
            if r["label"] in r["shown"]:
                assert r["knob"] == r["label"], f"{where}: knob at {r['knob']}"
            assert r["label"] in r["current"], (where, r["current"])
            first = first or r
            assert r["bars"] >= 1, f"{where}: no colour bar"
            assert r["bars"] == first["bars"], where
            assert r["axes"] == first["axes"], f"{where}: the plots moved"
            boxes = _boxes(browser, name)
            _check_boxes(boxes, where)
            if r["empty"]:
                notes = [i["label"] for i in boxes["items"] if i["kind"] == "annotation"
                         and "reachable" in i["label"]]
                assert notes, f"{where}: every map empty and nothing says so"
        browser.js(f"({_STEP_JS})('urr-fig-{name}', 0)")
    assert not console_errors(browser.events), console_errors(browser.events)


_RAW = re.compile(r"[A-Za-zθ]_[A-Za-z]")


def test_symbols_scales_contour_and_aspect(browser, server):  # noqa: F811
    shown = {}
    for page, names in sorted(PAGES.items()):
        _open(browser, server, page, WIDTHS[0])
        for name in names:
            shown[name] = browser.js(f"""(() => {{
              const gd = document.getElementById('urr-fig-{name}');
              const L = gd._fullLayout;
              const bars = Array.from(gd.querySelectorAll('.colorbar .cbtitle'))
                .map(e => e.textContent);
              const maps = gd._fullData.filter(t => t.type === 'heatmap');
              const ranges = c => {{ const v = gd._fullData.flatMap(t => (t[c] || []))
                                      .filter(x => x !== null && x !== undefined);
                                    return v.length ? Math.max(...v) - Math.min(...v) : 0; }};
              return {{hover: gd._fullData.map(t => t.hovertemplate || '').join(' | '),
                       bars,
                       scales: maps.map(t => t.coloraxis ||
                                        (t.zmin + ':' + t.zmax)),
                       lines: gd._fullData.filter(t => t.mode === 'lines' && t.x.some(
                                v => v !== null)).map(t => t.name),
                       aspect: L.scene ? L.scene.aspectratio : null,
                       extent: [ranges('x'), ranges('y'), ranges('z')]}}; }})()""")
    for name, r in shown.items():
        for text in [r["hover"], *r["bars"]]:
            assert "G_paper" not in text, (name, text)
            assert "G_actuated" not in text, (name, text)
            assert not _RAW.search(text), (name, text)
    assert len(shown["sigma-maps"]["scales"]) == 2
    assert len(set(shown["sigma-maps"]["scales"])) == 1, shown["sigma-maps"]["scales"]
    assert len(shown["sigma-maps"]["bars"]) == 1
    assert any("Γ = 0.7" in n for n in shown["fig10"]["lines"]), shown["fig10"]["lines"]
    a, (dx, dy, dz) = shown["fig9"]["aspect"], shown["fig9"]["extent"]
    assert a["x"] / a["y"] == pytest.approx(dx / dy, rel=0.03), (a, dx, dy)
    assert a["z"] / a["y"] == pytest.approx(dz / dy, rel=0.03), (a, dz, dy)
    print("\ninteractive figures:", json.dumps({k: v["lines"] for k, v in shown.items()}))


# ------------------------------------------------------------- 3-D scenes at 420 px

SCENES = {"notebooks/position.html": "urr-fig-fig5", "notebooks/workspace.html": "urr-fig-fig9"}

_SCENES_JS = r"""(id) => {
  const gd = document.getElementById(id);
  const box = el => { const r = el.getBoundingClientRect();
                      return {x: r.left + scrollX, y: r.top + scrollY, w: r.width, h: r.height}; };
  return {div: box(gd), layout: gd.dataset.layout,
          scenes: Array.from(gd.querySelectorAll('.gl-container > div[id^="scene"]'))
                  .map(s => ({id: s.id, ...box(s)}))};
}"""


def _ink_at_edges(png, div, scenes, strip=2, dark=0.7):
    """{scene: pixels darker than ``dark`` (0..1) in the ``strip`` px along each edge of
    the scene's viewport}: text or lines drawn across the edge, clipped by WebGL."""
    import io

    import matplotlib.image as mpimg
    pixels = mpimg.imread(io.BytesIO(png))[..., :3].min(axis=2)
    out = {}
    for s in scenes:
        x0, y0 = round(s["x"] - div["x"]), round(s["y"] - div["y"])
        x1, y1 = x0 + int(s["w"]), y0 + int(s["h"])
        view = pixels[y0:y1, x0:x1]
        edges = {"left": view[:, :strip], "right": view[:, -strip:], "top": view[:strip],
                 "bottom": view[-strip:]}
        ink = {side: int((e < dark).sum()) for side, e in edges.items() if (e < dark).any()}
        if ink:
            out[s["id"]] = ink
    return out


@pytest.mark.parametrize("width", [420, 1400])
@pytest.mark.parametrize("page", sorted(SCENES))
def test_3d_scenes_fit_their_div_with_their_labels(server, browser, page, width):  # noqa: F811
    """The scenes' tick labels and axis titles are WebGL text, which plotly's SVG does not
    hold: nothing dark may be drawn on the outermost pixels of a scene's viewport (the
    browser's DevTools client runs software WebGL, test_explorer_browser.FLAGS)."""
    fid = SCENES[page]
    b = browser
    b.page("Emulation.setDeviceMetricsOverride", width=width, height=900, deviceScaleFactor=1,
           mobile=width < 600)
    b.page("Page.navigate", url=f"{server}/{page}")
    b.wait(f"document.readyState === 'complete' && "
           f"document.getElementById('{fid}')?.dataset.rendered === 'true'", 300)
    b.js("new Promise(r => setTimeout(() => requestAnimationFrame(() => r(true)), 500))")
    r = b.js(f"({_SCENES_JS})('{fid}')")
    assert r["layout"] == ("narrow" if width < 640 else "wide"), r
    d = r["div"]
    assert r["scenes"], r
    for s in r["scenes"]:  # every scene's viewport inside the div
        assert s["x"] >= d["x"] - 0.5, (s, d)
        assert s["x"] + s["w"] <= d["x"] + d["w"] + 0.5, (s, d)
        assert s["y"] >= d["y"] - 0.5, (s, d)
        assert s["y"] + s["h"] <= d["y"] + d["h"] + 0.5, (s, d)
    ink = _ink_at_edges(b.screenshot(f"#{fid}"), d, r["scenes"])
    assert not ink, f"{page} at {width} px: drawn across a scene's edge (clipped): {ink}"
