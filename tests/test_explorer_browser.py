"""The explorer page (book/explorer.md) in headless Chromium, served from 127.0.0.1.

Chromium is driven through its DevTools protocol (a websocket, websocket-client),
with every host but 127.0.0.1 made unresolvable (--host-resolver-rules): the page
must work with the network off. Checked:

- it loads with no console error or uncaught exception, no failed local request
  and no request leaving the machine; plotly.js is fetched once, from _static/;
- the numbers it shows (read back from the DOM) are the package's at the pose and
  design read back from its controls, to the digits shown; at the opening pose
  the input angles are Table 1's first row as printed;
- dragging a slider (mouse events), typing a design value and switching a
  branch's mode change the drawing (plotly's trace data and the pixels) and the
  numbers, which stay the package's;
- an unreachable pose shows the package's message naming the branch (every branch that
  cannot reach, when several cannot), greys the view at the last reachable pose and
  strikes its numbers out;
- the copied command lines (``ik`` and ``lti``), run through the CLI with --json, give
  every number on the page to the digits shown;
- the two columns stack at 420 px without horizontal scrolling; at 1400 and 420 px the
  number table is in sight, not covered, while any slider is dragged (at 420 it sticks to
  the top of the window);
- the view labels the joints B1-B4, A1-A4 at the package's points, and the mechanism
  fills its box (the bounding box of its coloured pixels, measured at 1400 and 420 px);
- a number field refuses a value its slider cannot show, says the bound, and sets the
  slider's end when the value is entered;
- the presets (the package's: Table 1's poses, Table 2 as printed, §5's singular poses)
  set the controls, and the numbers are the package's there;
- the state lives in the page's address: a crafted address opens that state, and a moved
  slider rewrites the address;
- the update time (performance.now() in the page): the computation and the DOM,
  and the whole update with plotly's redraw (written to book/_build/screenshots/).

Skipped when the book (with its explorer page) is not built or Chromium is missing,
unless URR2RRU_REQUIRE_BROWSER=1, which turns a skip into a failure.
"""

from __future__ import annotations

import base64
import http.server
import io
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from functools import partial
from pathlib import Path
from urllib.parse import urlsplit

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "book" / "_build" / "html"
PAGE = "book/explorer.html"
SHOTS = ROOT / "book" / "_build" / "screenshots"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
REQUIRE = os.environ.get("URR2RRU_REQUIRE_BROWSER") == "1"

if not (HTML / PAGE).is_file() or CHROMIUM is None:
    why = f"{PAGE} not built" if not (HTML / PAGE).is_file() else "chromium not installed"
    if REQUIRE:
        pytest.fail(f"browser test required but {why}", pytrace=False)
    pytest.skip(why, allow_module_level=True)

import websocket  # noqa: E402  (websocket-client, in the lock)

from urr2rru.errors import UnreachablePoseError  # noqa: E402
from urr2rru.geometry import Design  # noqa: E402
from urr2rru.geometry import branch_chords  # noqa: E402
from urr2rru.geometry import tool_tip  # noqa: E402
from urr2rru.paper.position import TABLE1_PRINTED  # noqa: E402
from urr2rru.position import inverse_kinematics  # noqa: E402
from urr2rru.singularity import stretched_height  # noqa: E402
from urr2rru.transmission import local_transmission_index  # noqa: E402

# As tests/test_book_browser.py (Chromium's autofill service, which sends the form
# signatures of any page with input fields to Google, off), plus: the remote-debugging
# websocket, software WebGL opted into (there is no GPU; the fallback is otherwise
# deprecated with a warning), and no name resolution except 127.0.0.1 (the network is
# off for the page).
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run",
         "--disable-default-apps", "--disable-extensions", "--hide-scrollbars",
         "--disable-features=AutofillServerCommunication",
         "--enable-unsafe-swiftshader", "--remote-debugging-port=0",
         "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1"]
# Console messages that are not the page's: the browser's own favicon request, and
# pydata-sphinx-theme's notice on a first visit (no stored light/dark mode yet).
FOREIGN_CONSOLE = (re.compile(r"favicon\.ico"), re.compile(r"^Got invalid theme mode: \."))


class _Handler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


class DevTools:
    """A minimal DevTools-protocol client: one page target, events kept in a list."""

    def __init__(self, extra_flags=(), url_timeout=30):
        self.profile = tempfile.TemporaryDirectory()
        self.proc = subprocess.Popen(
            [CHROMIUM, *FLAGS, *extra_flags, f"--user-data-dir={self.profile.name}",
             "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
            text=True)
        self.stderr, found = [], threading.Event()

        def drain():
            for line in self.proc.stderr:
                self.stderr.append(line)
                if "DevTools listening on" in line:
                    found.set()
        threading.Thread(target=drain, daemon=True).start()
        if not found.wait(url_timeout):
            self.close()
            raise RuntimeError("chromium did not start: " + "".join(self.stderr)[-2000:])
        ws_url = re.search(r"ws://\S+", "".join(self.stderr)).group(0)
        self.ws = websocket.create_connection(ws_url, timeout=60, suppress_origin=True)
        self.next_id, self.events = 0, []
        target = self.send("Target.createTarget", url="about:blank")["targetId"]
        self.session = self.send("Target.attachToTarget", targetId=target,
                                 flatten=True)["sessionId"]

    def send(self, method, session=None, **params):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params}
        if session:
            message["sessionId"] = session
        self.ws.send(json.dumps(message))
        while True:
            reply = json.loads(self.ws.recv())
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply["result"]
            if "method" in reply:
                self.events.append(reply)

    def page(self, method, **params):
        return self.send(method, self.session, **params)

    def js(self, expression):
        """Evaluate in the page (promises awaited), return the JSON-able value."""
        result = self.page("Runtime.evaluate", expression=expression, awaitPromise=True,
                           returnByValue=True)
        if "exceptionDetails" in result:
            raise RuntimeError(f"{expression[:80]}: {result['exceptionDetails']}")
        return result["result"].get("value")

    # What Runtime.evaluate answers while the page navigates (a click on a link, a
    # reload): the old document is gone and the new one has no context yet.
    _NAVIGATING = ("navigated or closed", "context was destroyed", "Cannot find context")

    def wait(self, expression, timeout=30.0):
        """Poll until the expression is truthy; an evaluation cut by a navigation is
        polled again (the expression is then asked of the new document)."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            try:
                if self.js(expression):
                    return
            except RuntimeError as error:
                if not any(s in str(error) for s in self._NAVIGATING):
                    raise
            time.sleep(0.05)
        raise AssertionError(f"timed out waiting for {expression}")

    def screenshot(self, selector=None):
        clip = {}
        if selector:
            r = self.js(f"(() => {{ const r = document.querySelector('{selector}')"
                        ".getBoundingClientRect(); return {x: r.x + scrollX, y: r.y + scrollY,"
                        " width: r.width, height: r.height}; })()")
            clip = {"clip": {**r, "scale": 1}}
        data = self.page("Page.captureScreenshot", format="png", captureBeyondViewport=True,
                         **clip)["data"]
        return base64.b64decode(data)

    def close(self):
        try:
            self.send("Browser.close")
        except Exception:  # noqa: BLE001 (already gone)
            pass
        if getattr(self, "ws", None) is not None:
            self.ws.close()
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.proc.stderr.close()  # the drain thread ends at EOF; no file left open
        self.profile.cleanup()


def test_wait_polls_again_when_a_navigation_cuts_an_evaluation():
    """A click on a link navigates while ``wait`` polls: the evaluation cut by it is asked
    again of the new document; any other error of the page is raised."""
    class Navigating(DevTools):
        def __init__(self, error):  # no browser: js() answers as the page would
            self.calls, self.error = 0, error

        def js(self, expression):
            self.calls += 1
            if self.calls == 1:
                raise RuntimeError(f"Runtime.evaluate: {{'code': -32000, 'message': "
                                   f"'{self.error}'}}")
            return self.calls >= 3

    b = Navigating("Inspected target navigated or closed")
    b.wait("location.href === 'x'", 5)
    assert b.calls == 3
    with pytest.raises(RuntimeError, match="ReferenceError"):
        Navigating("ReferenceError: x is not defined").wait("x", 5)


@pytest.fixture(scope="module")
def server():
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0),
                                            partial(_Handler, directory=str(HTML)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()
    httpd.server_close()


def open_explorer(server, extra_flags=(), fragment="", width=1280, height=1000):
    b = DevTools(extra_flags)
    for domain in ("Runtime", "Log", "Network", "Page"):
        b.page(f"{domain}.enable")
    b.page("Emulation.setDeviceMetricsOverride", width=width, height=height,
           deviceScaleFactor=1, mobile=False)
    b.page("Page.navigate", url=f"{server}/{PAGE}{fragment}")
    b.wait("document.getElementById('urr-explorer')?.dataset.view === 'ready'", 60)
    b.wait("document.readyState === 'complete'")
    return b


@pytest.fixture(scope="module")
def browser(server):
    b = open_explorer(server)
    SHOTS.mkdir(parents=True, exist_ok=True)
    (SHOTS / "explorer_wide.png").write_bytes(b.screenshot())
    yield b
    b.close()


# ---------------------------------------------------------------------------
# Reading the page back, and the package's answer at the page's state
# ---------------------------------------------------------------------------

def state(b):
    """Pose [deg, mm], design [mm] and modes as the page's controls hold them."""
    return b.js("""(() => { const v = (k) => Number(document.getElementById(`urr-${k}-value`).value);
      return {beta: v('beta'), gamma: v('gamma'), z0: v('z0'), l: v('l'), e1: v('e1'),
              e2: v('e2'), H: v('H'),
              modes: [1, 2, 3, 4].map((k) => document.getElementById(`urr-mode-${k}`).value)};
    })()""")


def shown(b):
    """Every number cell of the page (data-q -> text) and the explorer's data attributes."""
    return b.js("""(() => { const root = document.getElementById('urr-explorer');
      const q = {}; root.querySelectorAll('[data-q]').forEach((e) => {
        q[e.dataset.q] = e.textContent.replace(/\u2212/g, '-'); });  // read as Python floats
      return {q, data: {...root.dataset}, status: document.getElementById('urr-status').textContent,
              command: document.getElementById('urr-command').textContent,
              stale: root.classList.contains('urr-is-stale')}; })()""")


def drawing(b):
    """The plotly traces' coordinates and line colour scales, as drawn."""
    return b.js("""(() => document.getElementById('urr-view').data.map((t) => ({
      x: t.x, y: t.y, z: t.z, colorscale: t.line ? t.line.colorscale : null,
      facecolor: t.facecolor || null})))()""")


def package(s):
    design = Design(l=s["l"], e1=s["e1"], e2=s["e2"], H=s["H"])
    b, g, z, modes = np.radians(s["beta"]), np.radians(s["gamma"]), s["z0"], tuple(s["modes"])
    chords = branch_chords(design, b, g, z)
    margin = 2 * design.l - np.hypot(chords[:, 0], chords[:, 1])
    stretch = np.array([stretched_height(b, g, k, design) for k in (1, 2, 3, 4)]) - z
    try:
        sol = inverse_kinematics(b, g, z, design, modes=modes)
    except UnreachablePoseError as exc:
        return {"error": exc, "margin": margin, "stretch": stretch}
    lti = local_transmission_index(b, g, z, design)
    return {"theta": np.degrees(sol.theta), "margin": margin, "stretch": stretch,
            "lambda": lti["lambda"], "eta": lti["eta"], "Gamma": float(lti["Gamma"]),
            "tip": tool_tip(design, b, g, z)}


def assert_numbers_are_the_package(q, p, stale=False):
    """Each shown number equals the package's to the digits shown (half a unit of the last
    digit); the margins always, the rest unless they are the stale last reachable pose."""
    def close(text, value, what):
        digits = len(text.split(".")[1]) if "." in text else 0
        assert abs(float(text) - value) <= 0.5 * 10.0 ** -digits + 1e-9, (what, text, value)
    for i in range(4):
        close(q[f"margin-{i + 1}"], p["margin"][i], f"2l - r, branch {i + 1}")
        if np.isfinite(p["stretch"][i]):
            close(q[f"stretch-{i + 1}"], p["stretch"][i], f"stretch, branch {i + 1}")
        else:
            assert q[f"stretch-{i + 1}"] == "—"
    if stale:
        return
    for i in range(4):
        close(q[f"theta-{i + 1}"], p["theta"][i], f"theta, branch {i + 1}")
        close(q[f"lambda-{i + 1}"], p["lambda"][i], f"lambda, branch {i + 1}")
    for c in range(6):
        for k in range(2):
            close(q[f"eta-{c}-{k}"], p["eta"][c, k], f"eta {c} {k}")
    close(q["Gamma"], p["Gamma"], "Gamma")
    for text, value in zip(q["tip"].split(","), p["tip"], strict=True):
        close(text.strip(), value, "tool tip")


def set_value(b, key, value):
    """Type a value into a control's number field (an 'input' event, as typing does)."""
    before = int(b.js("document.getElementById('urr-explorer').dataset.updates"))
    b.js(f"""(() => {{ const e = document.getElementById('urr-{key}-value'); e.value = '{value}';
      e.dispatchEvent(new Event('input', {{bubbles: true}})); }})()""")
    b.wait(f"Number(document.getElementById('urr-explorer').dataset.updates) > {before}")


def set_mode(b, branch, mode):
    b.js(f"""(() => {{ const e = document.getElementById('urr-mode-{branch}'); e.value = '{mode}';
      e.dispatchEvent(new Event('change', {{bubbles: true}})); }})()""")


def changed_pixels(png_a, png_b):
    import matplotlib.image as mpimg
    a, c = (mpimg.imread(io.BytesIO(p), format="png")[..., :3] for p in (png_a, png_b))
    assert a.shape == c.shape
    return float(np.mean(np.any(np.abs(a - c) > 0.05, axis=-1)))


# ---------------------------------------------------------------------------
# Tests
# ---------------------------------------------------------------------------

def assert_local_requests_and_one_plotly(browser, page):
    """What ``browser`` recorded loading ``page``: every request on 127.0.0.1 (data: and
    blob: aside), none failed (the browser's own favicon aside), and plotly.js fetched once,
    from the book's static path, by one script tag (also used by test_figures_browser)."""
    urls = [e["params"]["request"]["url"] for e in browser.events
            if e["method"] == "Network.requestWillBeSent"]
    assert any(u.endswith(page) for u in urls), "the requests were not recorded"
    outside = [u for u in urls if urlsplit(u).hostname not in ("127.0.0.1", None)
               and not u.startswith(("data:", "blob:"))]
    assert not outside, outside
    failed = [(e["params"]["response"]["url"], e["params"]["response"]["status"])
              for e in browser.events if e["method"] == "Network.responseReceived"
              and e["params"]["response"]["status"] >= 400
              and not e["params"]["response"]["url"].endswith("/favicon.ico")]
    assert not failed, failed
    plotly = [u for u in urls if u.endswith("/plotly.min.js")]
    assert len(plotly) == 1, plotly
    assert "/_static/plotly/plotly.min.js" in plotly[0], plotly
    assert browser.js("document.querySelectorAll('script[src*=\"plotly.min.js\"]').length") == 1


def console_errors(events):
    """The page's errors among DevTools events: uncaught exceptions, console errors and
    assertions, and logged errors (failed loads), less the browser's own
    (:data:`FOREIGN_CONSOLE`)."""
    out = []
    for e in events:
        m, p = e["method"], e.get("params", {})
        if m == "Runtime.exceptionThrown":
            out.append(p["exceptionDetails"].get("exception", {}).get("description")
                       or p["exceptionDetails"]["text"])
        elif m == "Runtime.consoleAPICalled" and p["type"] in ("error", "assert"):
            out.append(" ".join(str(a.get("value", a.get("description"))) for a in p["args"]))
        elif m == "Log.entryAdded" and p["entry"]["level"] == "error":
            out.append(f"{p['entry']['text']} {p['entry'].get('url', '')}")
    return [e for e in out if not any(r.search(e) for r in FOREIGN_CONSOLE)]


def test_loads_offline_without_errors(browser):
    errors = console_errors(browser.events)
    assert not errors, errors
    assert_local_requests_and_one_plotly(browser, PAGE)
    assert browser.js("document.querySelectorAll('#urr-view canvas').length") > 0


def _netlog_requests(path):
    """URLs requested on behalf of the page, from Chromium's net log (as
    tests/test_book_browser.py reads it: the request's network isolation key or its
    initiator is the local server). It sees what the browser fetches for the page outside
    the page's own DevTools view, e.g. services triggered by its content."""
    log = json.loads(Path(path).read_text(errors="replace"))
    names = {v: k for k, v in log["constants"]["logEventTypes"].items()}
    urls = set()
    for event in log["events"]:
        params = event.get("params") or {}
        if names.get(event["type"]) != "URL_REQUEST_START_JOB" or "url" not in params:
            continue
        if "127.0.0.1" in str(params.get("network_isolation_key", "")) + str(
                params.get("initiator", "")):
            urls.add(params["url"])
    return urls


def test_no_request_leaves_the_machine(server, tmp_path):
    """Loaded and used (a slider moved, a mode switched) in a browser of its own that logs
    its network activity: nothing but 127.0.0.1 is requested."""
    netlog = tmp_path / "net.json"
    b = open_explorer(server, [f"--log-net-log={netlog}"])
    try:
        set_value(b, "z0", 640)
        set_mode(b, 3, "in")
        b.wait("document.getElementById('urr-command').textContent.includes('out,out,in,out')")
    finally:
        b.close()
    urls = _netlog_requests(netlog)
    assert any(u.endswith(PAGE) for u in urls), "the net log did not record the page"
    outside = sorted(u for u in urls if urlsplit(u).hostname not in ("127.0.0.1", None))
    assert not outside, outside


def test_opening_pose_is_table1_row1(browser):
    s, page = state(browser), shown(browser)
    assert browser.js("location.hash") == ""  # the plain address until the reader moves
    assert page["data"]["reachable"] == "true"
    assert "All four branches reach" in page["status"]
    printed = TABLE1_PRINTED[0]
    for i in range(4):
        assert abs(float(page["q"][f"theta-{i + 1}"]) - printed[i]) <= 0.01, (i, page["q"])
    assert_numbers_are_the_package(page["q"], package(s))


def test_slider_drag_changes_drawing_and_numbers(browser):
    before = shown(browser), drawing(browser), browser.screenshot("#urr-view")
    updates = int(before[0]["data"]["updates"])
    r = browser.js("""(() => { const e = document.getElementById('urr-beta'); e.scrollIntoView({block: 'center'});
      const r = e.getBoundingClientRect(); return {x: r.x, y: r.y + r.height / 2, w: r.width}; })()""")
    for kind, frac in (("mousePressed", 0.54), ("mouseMoved", 0.56), ("mouseMoved", 0.58),
                       ("mouseReleased", 0.58)):
        browser.page("Input.dispatchMouseEvent", type=kind, x=r["x"] + frac * r["w"], y=r["y"],
                     button="left", buttons=0 if kind == "mouseReleased" else 1, clickCount=1)
    browser.wait(f"Number(document.getElementById('urr-explorer').dataset.updates) > {updates}")
    browser.js("new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)))")
    s, page = state(browser), shown(browser)
    assert s["beta"] > 0, s  # the thumb went right of the middle (beta from -8.32 deg)
    assert page["q"]["theta-1"] != before[0]["q"]["theta-1"]
    assert page["q"]["Gamma"] != before[0]["q"]["Gamma"]
    assert page["command"] != before[0]["command"]
    assert drawing(browser) != before[1]
    assert changed_pixels(before[2], browser.screenshot("#urr-view")) > 0.002
    assert_numbers_are_the_package(page["q"], package(s))
    browser.wait("location.hash.includes('beta=')", 5)  # the drag is in the address
    fields = dict(kv.split("=") for kv in browser.js("location.hash")[1:].split("&"))
    assert float(fields["beta"]) == s["beta"], (fields, s)
    assert fields["modes"].split(",") == s["modes"]


def test_design_and_mode_change_numbers(browser):
    set_value(browser, "l", 450)
    s, page = state(browser), shown(browser)
    assert s["l"] == 450
    assert_numbers_are_the_package(page["q"], package(s))
    theta23 = page["q"]["theta-2"]
    set_mode(browser, 2, "in")
    browser.wait("document.getElementById('urr-command').textContent.includes('out,in,out,out')")
    s, page = state(browser), shown(browser)
    assert page["q"]["theta-2"] != theta23
    assert_numbers_are_the_package(page["q"], package(s))
    set_mode(browser, 2, "out")
    set_value(browser, "l", 400)


def test_unreachable_pose_names_the_branch(browser):
    reachable, z_before = drawing(browser), state(browser)["z0"]
    set_value(browser, "z0", 1250)
    s, page = state(browser), shown(browser)
    p = package(s)
    assert "error" in p, "the test pose should be out of reach"
    assert page["data"]["reachable"] == "false"
    failing = [k for k in (1, 2, 3, 4) if p["margin"][k - 1] < 0]
    assert p["error"].branch in failing
    for k in failing:  # every branch that cannot reach is named, with its chord
        assert f"|B{k}A{k}| = " in page["status"], (k, page["status"])
    assert page["stale"]
    failing = browser.js(f"document.querySelector('[data-q=\"margin-{p['error'].branch}\"]')"
                         ".classList.contains('urr-negative')")
    assert failing
    assert_numbers_are_the_package(page["q"], p, stale=True)
    grey = drawing(browser)
    for now, then in zip(grey, reachable, strict=True):  # the last reachable pose, greyed
        assert (now["x"], now["y"], now["z"]) == (then["x"], then["y"], then["z"])
        if now["colorscale"]:
            assert {c for _, c in now["colorscale"]} == {"#b9c0c8"}
        if now["facecolor"]:
            assert set(now["facecolor"]) == {"#b9c0c8"}
    (SHOTS / "explorer_unreachable.png").write_bytes(browser.screenshot())
    set_value(browser, "z0", z_before)
    assert shown(browser)["data"]["reachable"] == "true"
    assert drawing(browser) == reachable


def run_commands(text):
    """Each line of the page's command text through the CLI with --json: {"ik": ..., "lti": ...}."""
    out = {}
    for line in text.splitlines():
        argv = shlex.split(line)
        assert argv[0] == "urr2rru", line
        run = subprocess.run([sys.executable, "-m", "urr2rru", *argv[1:], "--json"],
                             capture_output=True, text=True, timeout=60, check=False)
        assert run.returncode == 0, (line, run.stderr)
        out[argv[1]] = json.loads(run.stdout)
    return out


def assert_numbers_are_the_commands(q, out):
    """Every number the page shows equals the CLI's (``run_commands``) to the digits shown."""
    def close(text, value, what):
        if value is None:
            assert text == "—", (what, text)
            return
        digits = len(text.split(".")[1]) if "." in text else 0
        assert abs(float(text) - value) <= 0.5 * 10.0 ** -digits + 1e-9, (what, text, value)
    ik, lti = out["ik"], out["lti"]
    combos = [(1, 2), (1, 3), (1, 4), (2, 3), (2, 4), (3, 4)]
    for i in range(4):
        close(q[f"theta-{i + 1}"], ik["theta_deg"][i], f"theta {i + 1}")
        close(q[f"margin-{i + 1}"], ik["reach_margin_mm"][i], f"2l - r {i + 1}")
        close(q[f"stretch-{i + 1}"], ik["stretch_distance_mm"][i], f"stretch {i + 1}")
        close(q[f"lambda-{i + 1}"], lti["lambda"][i], f"lambda {i + 1}")
    for c, (i, j) in enumerate(combos):
        drive = [k for k in (1, 2, 3, 4) if k not in (i, j)]
        for n, k in enumerate(drive):
            close(q[f"eta-{c}-{n}"], lti["eta"][f"locked {i},{j}"][f"branch {k}"], f"eta {c} {k}")
    close(q["Gamma"], lti["Gamma"], "Gamma")
    for text, value in zip(q["tip"].split(","), ik["tool_tip_mm"], strict=True):
        close(text.strip(), value, "tool tip")


def test_command_line_is_equivalent(browser):
    """The copied lines are `ik` (with the modes) and `lti`; run through the CLI with --json,
    they print every number the page shows, here at a changed pose, design and modes."""
    set_value(browser, "gamma", 12.5)
    set_value(browser, "e1", 230.5)
    set_mode(browser, 4, "in")
    browser.wait("document.getElementById('urr-command').textContent.includes('out,out,out,in')")
    page, s = shown(browser), state(browser)
    lines = page["command"].splitlines()
    assert [shlex.split(x)[1] for x in lines] == ["ik", "lti"], lines
    out = run_commands(page["command"])
    assert out["ik"]["modes"] == s["modes"]
    assert out["ik"]["design"]["e1"] == 230.5
    assert_numbers_are_the_commands(page["q"], out)
    set_mode(browser, 4, "out")
    set_value(browser, "e1", 250)
    browser.page("Browser.grantPermissions", permissions=["clipboardReadWrite",
                                                          "clipboardSanitizedWrite"])
    browser.js("document.getElementById('urr-copy').click()")
    browser.wait("document.getElementById('urr-copied').textContent !== ''")
    note = browser.js("document.getElementById('urr-copied').textContent")
    assert note in ("Copied.", "Selected: press Ctrl+C."), note
    set_value(browser, "gamma", 30.99)


def test_columns_stack_when_narrow(browser):
    boxes = """(() => { scrollTo(0, 0); const r = (s) => document.querySelector(s).getBoundingClientRect();
      const v = r('.urr-viewbox'), c = r('.urr-controls'), n = r('.urr-numbers');
      return {view: [v.left, v.right, v.top, v.bottom], controls: [c.left, c.right, c.top, c.bottom],
              numbers: [n.left, n.right, n.top, n.bottom], scroll: document.documentElement.scrollWidth,
              width: innerWidth}; })()"""
    wide = browser.js(boxes)
    assert wide["controls"][0] >= wide["view"][1] - 1, wide  # side by side
    try:
        browser.page("Emulation.setDeviceMetricsOverride", width=420, height=900,
                     deviceScaleFactor=1, mobile=False)
        browser.js("new Promise((done) => setTimeout(done, 300))")
        narrow = browser.js(boxes)
        assert narrow["numbers"][2] >= narrow["view"][3] - 1, narrow  # stacked
        assert narrow["controls"][2] >= narrow["numbers"][3] - 1, narrow
        assert narrow["scroll"] <= narrow["width"] + 1, narrow  # no horizontal scrolling
        (SHOTS / "explorer_narrow.png").write_bytes(browser.screenshot())
    finally:
        browser.page("Emulation.setDeviceMetricsOverride", width=1280, height=1000,
                     deviceScaleFactor=1, mobile=False)
        browser.js("new Promise((done) => setTimeout(done, 300))")


def test_update_times_are_recorded(browser):
    """Each update as a reader makes it (an input event on a slider), timed in the page:
    computation + DOM, the whole synchronous update with Plotly.react, and until the next
    animation frame (software WebGL here, no GPU). Speed is measured, not asserted (the
    machine is shared and its load varies): the times go to
    book/_build/screenshots/explorer_timing.json and the log; the test checks that every
    update was timed and that the page's own work is reported."""
    times = browser.js("""(async () => {
      const root = document.getElementById('urr-explorer'), out = [];
      const frame = () => new Promise((done) => requestAnimationFrame(done));
      for (let i = 0; i < 40; i++) {
        const key = ['z0', 'beta', 'gamma', 'l'][i % 4];
        const value = {z0: 560 + 3 * i, beta: -8 + 0.4 * i, gamma: 30 - 0.5 * i, l: 400 + i}[key];
        const e = document.getElementById(`urr-${key}`);
        const t0 = performance.now();
        e.value = value; e.dispatchEvent(new Event('input', {bubbles: true}));
        const t1 = performance.now();
        await frame();
        out.push({compute: Number(root.dataset.computeMs), draw: Number(root.dataset.drawMs),
                  update: t1 - t0, frame: performance.now() - t0});
      }
      return out; })()""")
    summary = {k: {"median": float(np.median([t[k] for t in times])),
                   "max": float(np.max([t[k] for t in times]))}
               for k in ("compute", "draw", "update", "frame")}
    (SHOTS / "explorer_timing.json").write_text(json.dumps({"summary": summary, "updates": times},
                                                           indent=1))
    print("explorer update times [ms]:", json.dumps(summary))
    assert len(times) == 40
    assert all(np.isfinite(t[k]) and t[k] >= 0 for t in times for k in summary), summary


# ---------------------------------------------------------------------------
# The reader's second pass (issue 21, item 7)
# ---------------------------------------------------------------------------

WIDTHS = {1400: 1000, 420: 900}
SLIDERS = ("beta", "gamma", "z0", "l", "e1", "e2", "H")


def at_width(b, width):
    """The window at 1400 x 1000, or a phone's 420 x 900 (mobile emulation)."""
    b.page("Emulation.setDeviceMetricsOverride", width=width, height=WIDTHS[width],
           deviceScaleFactor=1, mobile=width < 640)
    b.js("new Promise((done) => setTimeout(done, 500))")


def restore_width(b):
    b.page("Emulation.setDeviceMetricsOverride", width=1280, height=1000, deviceScaleFactor=1,
           mobile=False)
    b.js("new Promise((done) => setTimeout(done, 300))")


IN_SIGHT = """((key) => {
  const slider = document.getElementById(`urr-${key}`), table = document.querySelector('.urr-numbers table');
  const s = slider.getBoundingClientRect(), t = table.getBoundingClientRect();
  const seen = (x, y) => { const e = document.elementFromPoint(x, y); return Boolean(e && table.contains(e)); };
  const cells = [...table.querySelectorAll('tbody td:last-child, thead th')].map((c) => c.getBoundingClientRect());
  return {slider: [s.top, s.bottom], table: [t.top, t.bottom], height: innerHeight,
          sliderSeen: document.elementFromPoint(s.left + s.width / 2, s.top + s.height / 2) === slider,
          cellsSeen: cells.every((c) => seen(c.left + c.width / 2, c.top + c.height / 2)),
          overlap: !(s.bottom <= t.top || s.top >= t.bottom)}; })"""


@pytest.mark.parametrize("width", [1400, 420])
def test_numbers_in_sight_while_dragging(browser, width):
    """With the explorer scrolled to its top and then any slider scrolled into sight (just,
    or to the middle of the window, as a reader does to drag it), the whole number table is in the window, not covered by
    anything and not under the slider: beside or under the view at 1400 px, sticking to
    the top at 420 px. At 1400 px the table and the pose sliders are in sight as the page
    opens, with no scrolling."""
    at_width(browser, width)
    try:
        if width == 1400:
            browser.js("scrollTo(0, 0)")
            browser.js("new Promise((done) => setTimeout(done, 100))")
            for key in ("beta", "gamma", "z0"):
                r = browser.js(f"{IN_SIGHT}('{key}')")
                assert 0 <= r["table"][0], (key, r)
                assert r["table"][1] <= r["height"], (key, r)
                assert r["sliderSeen"], (key, r)
                assert r["cellsSeen"], (key, r)
        for key, block in ((k, b) for k in SLIDERS for b in ("nearest", "center")):
            browser.js("document.getElementById('urr-explorer').scrollIntoView({block: 'start'})")
            browser.js(f"document.getElementById('urr-{key}').scrollIntoView({{block: '{block}'}})")
            browser.js("new Promise((done) => requestAnimationFrame(() => setTimeout(done, 50)))")
            r = browser.js(f"{IN_SIGHT}('{key}')")
            assert 0 <= r["table"][0], (width, key, r)
            assert r["table"][1] <= r["height"], (width, key, r)
            assert r["sliderSeen"], (width, key, r)
            assert r["cellsSeen"], (width, key, r)
            assert not r["overlap"], (width, key, r)
        (SHOTS / f"explorer_dragging_{width}.png").write_bytes(
            base64.b64decode(browser.page("Page.captureScreenshot", format="png")["data"]))
    finally:
        browser.js("scrollTo(0, 0)")
        restore_width(browser)


def mechanism_fill(png):
    """The bounding box of the mechanism's coloured pixels (saturated: the branches, the
    platform, the frames; the background, the axes and their labels are grey) over the
    view: (width share, height share, area share), the 0.5 % outliers at each side cut."""
    import matplotlib.image as mpimg
    a = mpimg.imread(io.BytesIO(png), format="png")[..., :3]
    top, low = a.max(-1), a.min(-1)
    coloured = ((top - low) / np.maximum(top, 1e-6) > 0.35) & (top > 0.2)
    ys, xs = np.nonzero(coloured)
    assert xs.size > 100, "no mechanism drawn"
    x0, x1 = np.percentile(xs, [0.5, 99.5])
    y0, y1 = np.percentile(ys, [0.5, 99.5])
    h, w = coloured.shape
    return (x1 - x0) / w, (y1 - y0) / h, (x1 - x0) * (y1 - y0) / (w * h)


@pytest.mark.parametrize("width", [1400, 420])
def test_joint_labels_and_mechanism_fills_its_box(browser, width):
    """B1-B4 and A1-A4 (the paper's §1: B_i the joints on the base, A_i on the platform)
    are labelled at the package's points, and the mechanism's bounding box uses most of
    the view (at least 60 % of its width and of its height; 34 % and 32 % before)."""
    at_width(browser, width)
    try:
        browser.js("document.getElementById('urr-view').scrollIntoView({block: 'center'})")
        browser.js("new Promise((done) => setTimeout(done, 300))")
        notes = browser.js("""document.getElementById('urr-view').layout.scene.annotations
          .map((a) => ({text: a.text.replace(/<[^>]+>/g, ''), x: a.x, y: a.y, z: a.z}))""")
        s = state(browser)
        design = Design(l=s["l"], e1=s["e1"], e2=s["e2"], H=s["H"])
        sol = inverse_kinematics(np.radians(s["beta"]), np.radians(s["gamma"]), s["z0"],
                                 design, modes=tuple(s["modes"]))
        base = np.array([[0, -design.e2, 0], [0, design.e2, 0], [-design.e2, 0, 0],
                         [design.e2, 0, 0]])  # eq 15, typed from the paper's frame (§1)
        by_text = {n["text"]: np.array([n["x"], -n["y"], -n["z"]]) for n in notes}
        for i in range(4):
            assert np.allclose(by_text[f"B{i + 1}"], base[i], atol=1e-9), by_text
            assert np.allclose(by_text[f"A{i + 1}"], sol.platform[i], atol=1e-6), by_text
        drawn = browser.js("[...document.querySelectorAll('#urr-view .annotation-text')]"
                           ".map((e) => e.textContent)")
        assert {f"{c}{i}" for c in "AB" for i in (1, 2, 3, 4)} <= set(drawn), drawn
        w, h, area = mechanism_fill(browser.screenshot("#urr-view"))
        print(f"mechanism fill at {width} px: width {w:.2f}, height {h:.2f}, area {area:.2f}")
        assert w >= 0.6, (width, w, h, area)
        assert h >= 0.6, (width, w, h, area)
        (SHOTS / f"explorer_view_{width}.png").write_bytes(browser.screenshot("#urr-view"))
    finally:
        restore_width(browser)


def test_unreachable_names_every_branch(browser):
    """Where three branches cannot reach, the status names all three (and not the one that
    reaches), each with its chord as the package computes it."""
    set_value(browser, "z0", 860)
    try:
        s, page = state(browser), shown(browser)
        p = package(s)
        failing = [k for k in (1, 2, 3, 4) if p["margin"][k - 1] < 0]
        assert 1 < len(failing) < 4, failing  # the test pose: several, not all
        design = Design(l=s["l"], e1=s["e1"], e2=s["e2"], H=s["H"])
        chords = branch_chords(design, np.radians(s["beta"]), np.radians(s["gamma"]), s["z0"])
        status = page["status"]
        assert status.startswith("Branches "), status
        for k in (1, 2, 3, 4):
            named = f"|B{k}A{k}| = {np.hypot(*chords[k - 1]):.3f} mm" in status
            assert named == (k in failing), (k, failing, status)
        assert page["stale"]
    finally:
        set_value(browser, "z0", 610.94)


def test_number_field_refuses_what_its_slider_cannot_show(browser):
    """Typing 5000 into z0's field (its slider ends at 1300) is refused while typed (the
    numbers stay those of the last value, the field is marked, a message says the bound)
    and set to 1300 when entered; 1300 is then what the numbers are computed at."""
    before = shown(browser)
    slider_max = float(browser.js("document.getElementById('urr-z0').max"))
    browser.js("""(() => { const e = document.getElementById('urr-z0-value'); e.value = '5000';
      e.dispatchEvent(new Event('input', {bubbles: true})); })()""")
    message = browser.js("document.getElementById('urr-field-message').textContent")
    assert f"{slider_max:g}" in message, message
    assert "5000" in message, message
    assert browser.js("document.getElementById('urr-z0-value').getAttribute('aria-invalid')") \
        == "true"
    assert shown(browser)["q"] == before["q"]  # not taken
    assert shown(browser)["command"] == before["command"]
    browser.js("""document.getElementById('urr-z0-value').dispatchEvent(
      new Event('change', {bubbles: true}))""")
    s, page = state(browser), shown(browser)
    assert s["z0"] == slider_max, s
    assert float(browser.js("document.getElementById('urr-z0').value")) == slider_max
    message = browser.js("document.getElementById('urr-field-message').textContent")
    assert f"set to {slider_max:g}" in message, message
    assert f" {slider_max:g} " in page["command"].splitlines()[0] + " "
    assert_numbers_are_the_package(page["q"], package(s), stale="error" in package(s))
    browser.js("""(() => { const e = document.getElementById('urr-z0-value'); e.value = '5';
      e.dispatchEvent(new Event('input', {bubbles: true}));
      e.dispatchEvent(new Event('change', {bubbles: true})); })()""")
    assert state(browser)["z0"] == float(browser.js("document.getElementById('urr-z0').min"))
    assert "at least" in browser.js("document.getElementById('urr-field-message').textContent")
    set_value(browser, "z0", 610.94)
    assert browser.js("document.getElementById('urr-field-message').textContent") == ""


def expected_presets():
    """The presets as the package gives them, computed here from the package's own
    functions (the paper's Table 1 through forward kinematics, §5's singular poses)."""
    from urr2rru.geometry import PAPER_DESIGN
    from urr2rru.paper.position import TABLE2_PRINTED
    from urr2rru.position import examples
    from urr2rru.singularity import singular_poses
    out = {}
    for k, _, sols in examples.table1_analysis(PAPER_DESIGN):
        sol = sols[0]
        out[f"table1-row{k}"] = (np.degrees(sol.beta), np.degrees(sol.gamma), sol.z0)
    for k, row in enumerate(TABLE2_PRINTED, start=1):
        out[f"table2-row{k}"] = row
    for i, (b, g, z) in enumerate(singular_poses(PAPER_DESIGN)):
        out[f"inverse-singular-{i + 1}"] = (np.degrees(b), np.degrees(g), z)
    return out


def pick_preset(b, preset):
    before = int(b.js("document.getElementById('urr-explorer').dataset.updates"))
    b.js(f"""(() => {{ const e = document.getElementById('urr-preset'); e.value = '{preset}';
      e.dispatchEvent(new Event('change', {{bubbles: true}})); }})()""")
    b.wait(f"Number(document.getElementById('urr-explorer').dataset.updates) > {before}")


def test_presets_set_the_package_poses(browser):
    """Each preset of the menu sets the controls; Table 1's rows and the singular poses
    are the package's to the controls' step (0.001), and the numbers are the package's.
    At Table 1's rows the inputs are the printed ones (to Table 1's 0.01°); at an inverse
    singularity the stretched branch has 2l - r = 0.0 and λ = 0.000 (to the digits shown)."""
    ids = browser.js("[...document.querySelectorAll('#urr-preset option')].map((o) => o.value)"
                     ".filter(Boolean)")
    expected = expected_presets()
    assert set(expected) <= set(ids), ids
    assert {"self-motion", "tilt-line", "combined-singular"} <= set(ids), ids
    for preset in ids:
        pick_preset(browser, preset)
        s, page = state(browser), shown(browser)
        assert browser.js("document.getElementById('urr-preset-note').textContent"), preset
        assert (s["l"], s["e1"], s["e2"], s["H"]) == (400, 250, 400, 50), (preset, s)
        if preset in expected:
            b, g, z = expected[preset]
            assert abs(s["beta"] - b) <= 0.0005 + 1e-9, (preset, s)
            assert abs(s["gamma"] - g) <= 0.0005 + 1e-9, (preset, s)
            if preset.startswith("inverse-singular-"):  # z0 on the step, in reach, at the
                z = float(stretched_height(np.radians(s["beta"]), np.radians(s["gamma"]),
                                           int(preset[-1]), Design()))  # rounded angles
                assert s["z0"] <= z + 1e-9, (preset, s, z)
            assert abs(s["z0"] - z) <= 0.001 + 1e-9, (preset, s, z)
        p = package(s)
        assert_numbers_are_the_package(page["q"], p, stale="error" in p)
        if preset.startswith("table1-"):
            row = TABLE1_PRINTED[int(preset[-1]) - 1]
            assert s["modes"] == ["out"] * 4
            for i in range(4):
                assert abs(float(page["q"][f"theta-{i + 1}"]) - row[i]) <= 0.01 + 1e-9
        if preset.startswith("inverse-singular-"):
            k = preset[-1]
            assert page["data"]["reachable"] == "true", (preset, page["status"])
            assert page["q"][f"margin-{k}"] == "0.0", page["q"]
            assert float(page["q"][f"lambda-{k}"]) <= 0.01, page["q"]
        if preset == "combined-singular":
            assert page["q"]["margin-2"] == "0.0", page["q"]
    pick_preset(browser, "table1-row1")
    assert abs(state(browser)["z0"] - expected["table1-row1"][2]) <= 0.0005 + 1e-9


def test_state_in_the_address(server):
    """A crafted address opens its state (pose, design, modes: the controls and the numbers
    are the package's there); moving a slider rewrites the address, and opening that
    address in a new page gives the same numbers."""
    fragment = "#beta=5.5&gamma=-10.25&z0=650&l=420&e1=240&e2=410.5&H=60&modes=in,out,out,in"
    b = open_explorer(server, fragment=fragment)
    try:
        s, page = state(b), shown(b)
        assert s == {"beta": 5.5, "gamma": -10.25, "z0": 650, "l": 420, "e1": 240,
                     "e2": 410.5, "H": 60, "modes": ["in", "out", "out", "in"]}, s
        assert_numbers_are_the_package(page["q"], package(s))
        assert_numbers_are_the_commands(page["q"], run_commands(page["command"]))
        assert not console_errors(b.events), console_errors(b.events)
        set_value(b, "z0", 655.5)
        b.wait("location.hash.includes('z0=655.5')", 5)
        new = b.js("location.hash")
        for part in ("beta=5.5", "e2=410.5", "modes=in,out,out,in"):
            assert part in new, new
        set_mode(b, 2, "in")
        b.wait("location.hash.includes('modes=in,in,out,in')", 5)
        url, numbers = b.js("location.href"), shown(b)["q"]
    finally:
        b.close()
    b = open_explorer(server, fragment="#" + url.split("#", 1)[1])
    try:
        assert shown(b)["q"] == numbers
        assert state(b)["modes"] == ["in", "in", "out", "in"]
    finally:
        b.close()
    b = open_explorer(server, fragment="#z0=5000&modes=up")  # out of range: said, clamped
    try:
        assert state(b)["z0"] == 1300
        message = b.js("document.getElementById('urr-field-message').textContent")
        assert "1300" in message, message
        assert "modes" in message, message
    finally:
        b.close()
