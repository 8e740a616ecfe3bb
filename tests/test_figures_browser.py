"""The interactive figures of the chapters (urr2rru.figures.interactive) in headless
Chromium, served from 127.0.0.1 with every other host unresolvable (the DevTools client
and flags of tests/test_explorer_browser.py). For each chapter page with such a figure:

- every interactive figure is drawn by plotly (``.js-plotly-plot`` with its SVG, and a
  WebGL canvas for the 3-D ones), with no console error or uncaught exception, no failed
  local request and no request leaving the machine; plotly.min.js is fetched once per page
  (the cache off, so that each page's own requests are seen), from _static/;
- a z0 slider (Fig. 10, the σ_min maps) changes the plotted data, to the spec's frame for
  that height: by a slider step through Plotly.animate, and by a click on the slider;
- a 3-D figure (Figs. 5, 9) takes a camera change (Plotly.relayout of scene.camera).

A screenshot of each figure (figure_<name>.png), the page sizes and the time from the
navigation to the last figure drawn (figures_timing.json: measured, not asserted) go to
book/_build/screenshots/. Skipped, as the explorer's test, when the book or Chromium is
missing, unless URR2RRU_REQUIRE_BROWSER=1.
"""

from __future__ import annotations

import json
import re

import pytest

from test_explorer_browser import HTML
from test_explorer_browser import SHOTS
from test_explorer_browser import DevTools
from test_explorer_browser import assert_local_requests_and_one_plotly
from test_explorer_browser import console_errors
from test_explorer_browser import server  # noqa: F401 (the fixture)

PAGES = {"notebooks/position.html": ("fig5",),
         "notebooks/singularity.html": ("sigma-maps",),
         "notebooks/workspace.html": ("fig9",),
         "notebooks/transmission.html": ("fig10",)}
SLIDERS = ("fig10", "sigma-maps")
THREE_D = {"fig5": ("scene", "scene2", "scene3", "scene4"), "fig9": ("scene",)}
TIMES = {}


@pytest.fixture(scope="module")
def browser():
    b = DevTools()
    for domain in ("Runtime", "Log", "Network", "Page"):
        b.page(f"{domain}.enable")
    b.page("Network.setCacheDisabled", cacheDisabled=True)
    b.page("Emulation.setDeviceMetricsOverride", width=1280, height=1000, deviceScaleFactor=1,
           mobile=False)
    yield b
    b.close()
    SHOTS.mkdir(parents=True, exist_ok=True)
    (SHOTS / "figures_timing.json").write_text(json.dumps(TIMES, indent=1))
    print("interactive figures:", json.dumps(TIMES))


@pytest.fixture(scope="module", params=sorted(PAGES))
def page(request, browser, server):  # noqa: F811 (the imported fixture)
    name = request.param
    browser.events.clear()
    browser.page("Page.navigate", url=f"{server}/{name}")
    ids = PAGES[name]
    ready = " && ".join(f"document.getElementById('urr-fig-{i}')?.dataset.rendered === 'true'"
                        for i in ids)
    failed = " || ".join(f"document.getElementById('urr-fig-{i}')?.dataset.rendered === 'error'"
                         for i in ids)
    browser.wait(f"({ready}) || ({failed})", 60)
    browser.wait("document.readyState === 'complete'")
    TIMES[name] = {"bytes": (HTML / name).stat().st_size,
                   "ms_to_figures_drawn": round(browser.js("performance.now()"), 1)}
    SHOTS.mkdir(parents=True, exist_ok=True)
    for i in ids:
        browser.js(f"document.getElementById('urr-fig-{i}').scrollIntoView()")
        shot = browser.screenshot(f"#urr-fig-{i}")
        (SHOTS / f"figure_{i}.png").write_bytes(shot)
    return name, ids


def test_figures_render_offline_without_errors(browser, page):
    name, ids = page
    for i in ids:
        drawn = browser.js(f"""(() => {{ const el = document.getElementById('urr-fig-{i}');
          return {{state: el.dataset.rendered, plot: el.classList.contains('js-plotly-plot'),
                   svg: el.querySelectorAll('svg.main-svg').length,
                   canvas: el.querySelectorAll('canvas').length,
                   traces: el.data ? el.data.length : 0}}; }})()""")
        assert drawn["state"] == "true", (i, drawn)
        assert drawn["plot"], (i, drawn)
        assert drawn["svg"] > 0, (i, drawn)
        assert drawn["traces"] > 0, (i, drawn)
        if i in THREE_D:
            assert drawn["canvas"] > 0, (i, drawn)
    assert not console_errors(browser.events), console_errors(browser.events)
    assert_local_requests_and_one_plotly(browser, name)


def test_plotly_is_loaded_once(browser, page):
    """A second figure on the page (the loader imported again, as another figure's module
    script does) shares the first's plotly.js: one <script>, one request."""
    name, ids = page
    before = sum(1 for e in browser.events if e["method"] == "Network.requestWillBeSent"
                 and e["params"]["request"]["url"].endswith("/plotly.min.js"))
    same = browser.js(f"""(async () => {{
      const m = await import(new URL('../_static/plotly-loader.mjs', location.href).href);
      const [a, b] = await Promise.all([m.loadPlotly(), m.loadPlotly()]);
      const el = document.createElement('div');
      el.id = 'urr-fig-second';
      document.getElementById('urr-fig-{ids[0]}').after(el);
      const spec = JSON.parse(document.getElementById('urr-fig-{ids[0]}-spec').textContent);
      await a.newPlot(el, spec);
      const ok = a === b && a === window.Plotly && el.classList.contains('js-plotly-plot');
      a.purge(el); el.remove();
      return ok; }})()""")
    assert same
    assert browser.js("document.querySelectorAll('script[src*=\"plotly.min.js\"]').length") == 1
    after = sum(1 for e in browser.events if e["method"] == "Network.requestWillBeSent"
                and e["params"]["request"]["url"].endswith("/plotly.min.js"))
    assert after == before == 1, (name, before, after)
    assert not console_errors(browser.events), console_errors(browser.events)


def _z(browser, i, trace=0):
    return browser.js(f"document.getElementById('urr-fig-{i}').data[{trace}].z")


def test_slider_changes_the_data(browser, page):
    _, ids = page
    for i in (i for i in ids if i in SLIDERS):
        frames = browser.js(f"JSON.parse(document.getElementById('urr-fig-{i}-spec')"
                            ".textContent).frames.map((f) => f.data[0].z)")
        assert len(frames) >= 9
        assert _z(browser, i) == frames[0]
        # a slider step, as the slider itself runs it
        browser.js(f"""(async () => {{ const gd = document.getElementById('urr-fig-{i}');
          const step = gd.layout.sliders[0].steps.at(-1);
          await Plotly.animate(gd, ...step.args); }})()""")
        assert _z(browser, i) == frames[-1]
        # a click on the slider's rail near its middle: the slider moves and the data follow
        rail = browser.js(f"""(() => {{ const el = document.getElementById('urr-fig-{i}');
          el.scrollIntoView({{block: 'center'}});
          const r = el.querySelector('.slider-rail-rect').getBoundingClientRect();
          return {{x: r.x, y: r.y + r.height / 2, w: r.width}}; }})()""")
        x = rail["x"] + 0.5 * rail["w"]
        for kind in ("mousePressed", "mouseReleased"):
            browser.page("Input.dispatchMouseEvent", type=kind, x=x, y=rail["y"], button="left",
                         buttons=1 if kind == "mousePressed" else 0, clickCount=1)
        browser.wait(f"document.getElementById('urr-fig-{i}')._fullLayout.sliders[0].active"
                     f" !== {len(frames) - 1}")
        active = browser.js(f"document.getElementById('urr-fig-{i}')"
                            "._fullLayout.sliders[0].active")
        browser.wait(f"JSON.stringify(document.getElementById('urr-fig-{i}').data[0].z) === "
                     f"JSON.stringify(JSON.parse(document.getElementById('urr-fig-{i}-spec')"
                     f".textContent).frames[{active}].data[0].z)")
        assert 0 < active < len(frames) - 1
        assert _z(browser, i) != frames[-1]
    assert not console_errors(browser.events), console_errors(browser.events)


def test_camera_turns(browser, page):
    _, ids = page
    for i in (i for i in ids if i in THREE_D):
        for scene in THREE_D[i]:
            eye = browser.js(f"""(async () => {{ const gd = document.getElementById('urr-fig-{i}');
              await Plotly.relayout(gd, {{'{scene}.camera.eye': {{x: 2.0, y: 0.5, z: 1.0}}}});
              return gd._fullLayout['{scene}'].camera.eye; }})()""")
            assert eye == {"x": 2.0, "y": 0.5, "z": 1.0}, (i, scene, eye)
    assert not console_errors(browser.events), console_errors(browser.events)


def test_pages_stay_small(page):
    name, _ = page
    size = (HTML / name).stat().st_size
    assert size < 3_000_000, (name, size)
    text = (HTML / name).read_text()
    assert len(re.findall(r'type="module"', text)) >= len(PAGES[name])
