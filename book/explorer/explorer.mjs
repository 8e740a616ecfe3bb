// The explorer page (book/explorer.md): sliders -> kinematics.mjs -> numbers and a 3-D view.
//
// Every number on the page comes from kinematics.mjs (held to the Python package by
// tests/test_explorer_parity.py); this module only reads the controls, formats and draws.
// Degrees at the controls, radians inside. The view is drawn with the book's own
// plotly.js (plotly-loader.mjs). The presets (and the opening pose, Table 1's first row)
// are the package's, embedded in the page at build time (book/_ext/explorer_data.py, the
// JSON element #urr-explorer-data). The state (pose, design, modes) is kept in the page's
// address (#beta=…&gamma=…&z0=…&l=…&e1=…&e2=…&H=…&modes=…), so that a link restores it.
// Test hooks: the root element's data-update-ms (the last update, computation + DOM +
// Plotly.react), data-updates (how many so far) and data-fill (the share of the view's
// ranges the mechanism spans).

import * as K from "./kinematics.mjs";
import { hasWebGL, loadPlotly } from "./plotly-loader.mjs";

const DEG = Math.PI / 180;

// The controls' ranges and steps (the page's choice); their opening values are the
// package's (the opening preset), set in start().
const POSE = [
  { key: "beta", label: "β", unit: "°", min: -60, max: 60, step: 0.001,
    title: "β: rotation of the platform about Y [deg]" },
  { key: "gamma", label: "γ", unit: "°", min: -60, max: 60, step: 0.001,
    title: "γ: rotation of the platform about its u axis [deg]" },
  { key: "z0", label: "z₀", unit: "mm", min: 10, max: 1300, step: 0.001,
    title: "z0: height of the platform origin o below the base [mm]" },
];
const DESIGN = [
  { key: "l", label: "l", unit: "mm", min: 150, max: 700, step: 0.1,
    title: "l: length of every link [mm]" },
  { key: "e1", label: "e₁", unit: "mm", min: 50, max: 500, step: 0.1,
    title: "e1: half-diagonal of the platform square, oAᵢ [mm]" },
  { key: "e2", label: "e₂", unit: "mm", min: 100, max: 700, step: 0.1,
    title: "e2: half-diagonal of the base square, OBᵢ [mm]" },
  { key: "H", label: "H", unit: "mm", min: 0, max: 200, step: 0.1,
    title: "H: tool length, from o along w to the tool tip D [mm]" },
];
const SPECS = [...POSE, ...DESIGN];
const SPEC = Object.fromEntries(SPECS.map((s) => [s.key, s]));
const INPUT_NAMES = ["θ₁₃", "θ₂₃", "θ₃₂", "θ₄₂"];
const BRANCH_COLORS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7"]; // Okabe-Ito
const GREY = "#b9c0c8";

const root = document.getElementById("urr-explorer");
const $ = (selector) => root.querySelector(selector);
const state = {};
let last = null; // the last reachable pose: {result, design}
let plot = null; // {Plotly, div} once plotly.js is loaded and WebGL works
let updates = 0;
let data = { presets: [] }; // the package's presets (#urr-explorer-data)
let opening = null; // the opening state (the package's opening preset)
let ranges = null; // the view's axis ranges (kept while the mechanism fits them well)

// ---------------------------------------------------------------------------
// Controls
// ---------------------------------------------------------------------------

function decimals(step) {
  const text = String(step);
  return text.includes(".") ? text.length - text.indexOf(".") - 1 : 0;
}

function sliderRow(spec) {
  const row = document.createElement("div");
  row.className = "urr-slider";
  const id = `urr-${spec.key}`;
  row.innerHTML = `
    <label for="${id}" title="${spec.title}">${spec.label}</label>
    <input type="range" id="${id}" min="${spec.min}" max="${spec.max}" step="any"
           value="${spec.value}" aria-label="${spec.title}" autocomplete="off">
    <input type="number" id="${id}-value" min="${spec.min}" max="${spec.max}"
           step="${spec.step}" value="${spec.value}" aria-label="${spec.title}, value"
           autocomplete="off">
    <span class="urr-unit">${spec.unit}</span>`;
  const range = row.querySelector('input[type="range"]');
  const number = row.querySelector('input[type="number"]');
  range.addEventListener("input", () => {
    // rounded to the step shown, so that the numbers, the field and the command line
    // are all of one pose
    number.value = Number(range.value).toFixed(decimals(spec.step));
    state[spec.key] = Number(number.value);
    fieldMessage(spec.key, "");
    changedByHand();
    update();
  });
  // A value the slider cannot show is refused while it is typed (the numbers stay those
  // of the last value in range, the field is marked and the message says the bound) and
  // set to the slider's end when it is entered (Enter or leaving the field).
  number.addEventListener("input", () => {
    const value = Number(number.value);
    if (number.value === "" || !Number.isFinite(value)) {
      fieldMessage(spec.key, `${spec.label} must be a number from ${spec.min} to ${spec.max} ` +
        `${spec.unit}; the numbers are those of ${spec.label} = ${shownValue(spec.key)}.`);
      return;
    }
    if (value < spec.min || value > spec.max) {
      fieldMessage(spec.key, outOfRange(spec, value, false));
      return;
    }
    fieldMessage(spec.key, "");
    state[spec.key] = roundToStep(spec, value);
    range.value = String(state[spec.key]);
    changedByHand();
    update();
  });
  number.addEventListener("change", () => {
    const value = Number(number.value);
    if (number.value === "" || !Number.isFinite(value)) {
      setControl(spec.key, state[spec.key]);
      fieldMessage(spec.key, "");
      return;
    }
    const clamped = Math.min(Math.max(value, spec.min), spec.max);
    if (clamped !== value) {
      setControl(spec.key, clamped);
      fieldMessage(spec.key, outOfRange(spec, value, true), true);
      changedByHand();
      update();
      return;
    }
    setControl(spec.key, roundToStep(spec, value)); // the field shows the value used
  });
  return row;
}

function roundToStep(spec, value) {
  return Number(Number(value).toFixed(decimals(spec.step)));
}

function shownValue(key) {
  return Number(state[key]).toFixed(decimals(SPEC[key].step));
}

function outOfRange(spec, value, entered) {
  const bound = value > spec.max ? `at most ${spec.max}` : `at least ${spec.min}`;
  const end = value > spec.max ? spec.max : spec.min;
  return entered
    ? `${spec.label} is ${bound} ${spec.unit} (the end of its slider): ${value} was set to ${end}.`
    : `${spec.label} is ${bound} ${spec.unit} (the end of its slider): ${value} is refused; ` +
      `press Enter to set ${end}. The numbers are those of ${spec.label} = ${shownValue(spec.key)}.`;
}

/** A message about one field (empty: none); the field is marked invalid while it shows,
 * unless the value was corrected (``corrected``: clamped to the bound, now valid). */
function fieldMessage(key, text, corrected = false) {
  const note = $("#urr-field-message");
  const field = $(`#urr-${key}-value`);
  if (text) {
    note.textContent = text;
    note.dataset.key = key;
  } else if (note.dataset.key === key) {
    note.textContent = "";
    delete note.dataset.key;
  }
  if (text && !corrected) field.setAttribute("aria-invalid", "true");
  else field.removeAttribute("aria-invalid");
}

function setControl(key, value) {
  const spec = SPEC[key];
  state[key] = roundToStep(spec, value);
  $(`#urr-${key}`).value = String(state[key]);
  $(`#urr-${key}-value`).value = state[key].toFixed(decimals(spec.step));
}

function branchRows() {
  const body = $("#urr-branches");
  for (let i = 0; i < 4; i++) {
    const k = i + 1;
    const row = document.createElement("tr");
    row.innerHTML = `
      <th scope="row"><span class="urr-swatch" style="background:${BRANCH_COLORS[i]}"></span>${k}
        <span class="urr-sub">${INPUT_NAMES[i]}</span></th>
      <td><select id="urr-mode-${k}" aria-label="assembly mode of branch ${k}" autocomplete="off">
        <option value="out">out</option><option value="in">in</option></select></td>
      <td class="urr-stale-able" data-q="theta-${k}"></td>
      <td data-q="margin-${k}"></td>
      <td data-q="stretch-${k}"></td>
      <td class="urr-stale-able" data-q="lambda-${k}"></td>`;
    row.querySelector("select").addEventListener("change", (event) => {
      state.modes[i] = event.target.value;
      changedByHand();
      update();
    });
    body.appendChild(row);
  }
  state.modes = [...K.DEFAULT_MODES];
}

function setModes(modes) {
  state.modes = [...modes];
  for (let k = 1; k <= 4; k++) $(`#urr-mode-${k}`).value = state.modes[k - 1];
}

function etaRows() {
  const body = $("#urr-eta");
  K.COMBINATIONS.forEach(([i, j], c) => {
    const drive = [1, 2, 3, 4].filter((k) => k !== i && k !== j);
    const row = document.createElement("tr");
    row.innerHTML = `<th scope="row">${i}, ${j}</th>
      <td>η${drive[0]} = <span class="urr-stale-able" data-q="eta-${c}-0"></span></td>
      <td>η${drive[1]} = <span class="urr-stale-able" data-q="eta-${c}-1"></span></td>`;
    body.appendChild(row);
  });
}

// ---------------------------------------------------------------------------
// Numbers
// ---------------------------------------------------------------------------

// A number as the book prints it: no -0, the minus sign U+2212 (the copied commands keep
// ASCII: plain() below).
const fixed = (x, n) => (Number.isFinite(x)
  ? x.toFixed(n).replace(/^-(0\.?0*)$/, "$1").replace("-", "\u2212") : "—");
const put = (q, text) => { $(`[data-q="${q}"]`).textContent = text; };

function plain(x, n) {
  return String(Number(x.toFixed(n)));
}

/** The command lines that print every number shown: `ik` the input angles, the tool tip,
 * 2l - r and the descent to stretch; `lti` lambda, eta and Gamma (mode-independent). */
function command() {
  const pose = `${plain(state.beta, 4)} ${plain(state.gamma, 4)} ${plain(state.z0, 4)}`;
  const design = `--l ${plain(state.l, 4)} --e1 ${plain(state.e1, 4)} ` +
    `--e2 ${plain(state.e2, 4)} --H ${plain(state.H, 4)}`;
  return `urr2rru ik ${pose} --modes ${state.modes.join(",")} ${design}\n` +
    `urr2rru lti ${pose} ${design}`;
}

function showNumbers(result, stale) {
  root.classList.toggle("urr-is-stale", stale);
  if (!result) return;
  const t = result.transmission;
  for (let i = 0; i < 4; i++) {
    put(`theta-${i + 1}`, fixed(result.theta[i] / DEG, 2));
    put(`lambda-${i + 1}`, fixed(t.lambda[i], 3));
  }
  t.eta.forEach((pair, c) => pair.forEach((v, k) => put(`eta-${c}-${k}`, fixed(v, 3))));
  put("Gamma", fixed(t.Gamma, 3));
  put("tip", result.points.toolTip.map((v) => fixed(v, 1)).join(", "));
}

/** Reach margin and distance to the stretched singularity at the current pose: they need
 * no inverse kinematics, so they follow the sliders even where a branch cannot reach. */
function showMargins(pose, design) {
  let margin = [NaN, NaN, NaN, NaN], stretch = margin;
  try {
    const d = K.checkDesign(design), p = K.checkPose(pose);
    margin = K.reachMargins(p, d);
    stretch = [1, 2, 3, 4].map((k) => K.stretchedHeight(p.beta, p.gamma, k, d) - p.z0);
  } catch (error) {
    if (!(error instanceof K.KinematicsError)) throw error;
  }
  for (let i = 0; i < 4; i++) {
    const cell = $(`[data-q="margin-${i + 1}"]`);
    cell.textContent = fixed(margin[i], 1);
    cell.classList.toggle("urr-negative", margin[i] < 0);
    put(`stretch-${i + 1}`, fixed(stretch[i], 1));
  }
}

/** The branches that cannot reach the pose (the test of kinematics.mjs, every branch). */
function unreachableBranches(pose, design) {
  try {
    const d = K.checkDesign(design), p = K.checkPose(pose);
    return K.branchChords(p, d).map(([h, v], i) => ({ k: i + 1, r: Math.hypot(h, v), l: d.l }))
      .filter(({ r, l }) => r / (2 * l) > 1 + K.STRETCH_TOLERANCE || r === 0);
  } catch (error) {
    if (!(error instanceof K.KinematicsError)) throw error;
    return [];
  }
}

const and = (items) => (items.length > 1
  ? `${items.slice(0, -1).join(", ")} and ${items[items.length - 1]}` : items[0]);

/** The package's message for one branch; for several, one sentence naming them all. */
function unreachableMessage(error, failing) {
  if (failing.length < 2) return error.message;
  const l = failing[0].l;
  const far = failing.filter(({ r }) => r > 0);
  const parts = far.map(({ k, r }) => `|B${k}A${k}| = ${r.toFixed(3)} mm`);
  const zero = failing.filter(({ r }) => r === 0).map(({ k }) => `A${k} coincides with B${k}`);
  return `branches ${and(failing.map(({ k }) => String(k)))} cannot reach the pose: ` +
    [parts.length ? `${and(parts)} > 2l = ${K.formatG(2 * l)} mm, the two links cannot ` +
      `span ${parts.length > 1 ? "them" : "it"}` : "", ...zero].filter(Boolean).join("; ");
}

function showStatus(error, failing = []) {
  const status = $("#urr-status");
  status.classList.toggle("urr-error", Boolean(error));
  if (!error) {
    status.textContent = "All four branches reach this pose.";
    return;
  }
  const message = error instanceof K.UnreachablePoseError
    ? unreachableMessage(error, failing) : error.message;
  const text = message.charAt(0).toUpperCase() + message.slice(1);
  status.textContent = last
    ? `${text}. The view and the greyed numbers are those of the last reachable pose.`
    : `${text}.`;
}

// ---------------------------------------------------------------------------
// 3-D view (plotly.js); Z points down as in the paper, so the camera's up is -Z
// ---------------------------------------------------------------------------

const add = (p, v, s) => [p[0] + s * v[0], p[1] + s * v[1], p[2] + s * v[2]];
// Z points down (the paper's frame). The view shows (X, -Y, -Z), O-XYZ turned by 180 deg
// about X: a rotation, so the mechanism is not mirrored, with the base at the top; the
// tick labels of the Y and Z axes show the true coordinates. (plotly's turntable rotation
// keeps its display z axis vertical, so turning the camera's up vector would not last.)
const show = (p) => [p[0], -p[1], -p[2]];
const mm = (p) => `(${p.map((v) => fixed(v, 1)).join(", ")}) mm`;

// One colour index per polyline vertex, mapped through a stepped colour scale: a segment
// whose two ends have the same index is drawn in that colour. Three WebGL traces in all
// (plates, thick lines, thin lines; the joints are the lines' markers, the frame labels are
// scene annotations): the redraw time grows with the number of traces.
const LINE_COLORS = [...BRANCH_COLORS, "#5b6770", "#b06f00", "#d62728", "#2ca02c", "#1f77b4",
  "#222222"];
const [C_BASE, C_PLATFORM, C_X, C_Y, C_Z, C_TOOL] = [4, 5, 6, 7, 8, 9];

/** A scatter3d trace of polylines [[points, colour index, marker sizes?], ...]. */
function polylines(segments, width, grey) {
  const x = [], y = [], z = [], color = [], size = [], text = [];
  for (const [points, c, sizes = [], labels = []] of segments) {
    points.forEach((p, k) => {
      const q = show(p);
      x.push(q[0]); y.push(q[1]); z.push(q[2]); color.push(c);
      size.push(sizes[k] ?? 0); text.push(labels[k] ? `${labels[k]} ${mm(p)}` : "");
    });
    x.push(null); y.push(null); z.push(null); color.push(c); size.push(0); text.push("");
  }
  const n = LINE_COLORS.length - 1;
  const colorscale = LINE_COLORS.map((c, k) => [k / n, grey ? GREY : c]);
  const scale = { cmin: 0, cmax: n, colorscale };
  return { type: "scatter3d", mode: "lines+markers", x, y, z, text, hoverinfo: "text",
    line: { width, color, ...scale }, marker: { size, color, ...scale, line: { width: 0 } } };
}

function traces(result, design, grey) {
  const { base, elbows, platform, origin, toolTip } = result.points;
  const f = result.frame;
  const ring = (p) => [p[0], p[3], p[1], p[2], p[0]]; // P1 P4 P2 P3: the square's edges
  const LO = 0.55 * design.e2, Lo = 0.45 * design.e1;
  const X = [1, 0, 0], Y = [0, 1, 0], Z = [0, 0, 1], O = [0, 0, 0];
  const plates = [...base, ...platform].map(show);
  return [
    { type: "mesh3d", name: "base and platform", x: plates.map((p) => p[0]),
      y: plates.map((p) => p[1]), z: plates.map((p) => p[2]),
      i: [0, 0, 4, 4], j: [3, 1, 7, 5], k: [1, 2, 5, 6], flatshading: true,
      facecolor: grey ? [GREY, GREY, GREY, GREY] : ["#7d8a97", "#7d8a97", "#E69F00", "#E69F00"],
      opacity: grey ? 0.15 : 0.4, hoverinfo: "skip" },
    polylines([0, 1, 2, 3].map((i) => [[base[i], elbows[i], platform[i]], i, [7, 10, 7],
      [`B${i + 1}`, `E${i + 1} (actuated joint)`, `A${i + 1}`]]), 8, grey),
    polylines([
      [ring(base), C_BASE], [ring(platform), C_PLATFORM],
      [[O, add(O, X, LO)], C_X], [[O, add(O, Y, LO)], C_Y], [[O, add(O, Z, LO)], C_Z],
      [[origin, add(origin, f.u, Lo)], C_X], [[origin, add(origin, f.v, Lo)], C_Y],
      [[origin, add(origin, f.w, Lo)], C_Z], [[origin, toolTip], C_TOOL, [0, 5], ["", "D (tool tip)"]],
    ], 4, grey),
  ];
}

/** Frame labels and the paper's joint labels (B_i on the base, A_i on the platform, §1)
 * as scene annotations (drawn in SVG over the WebGL canvas). */
function labels(result, design, grey) {
  const { origin, base, platform } = result.points;
  const f = result.frame;
  const LO = 0.55 * design.e2 + 20, Lo = 0.45 * design.e1 + 20;
  const O = [0, 0, 0];
  const at = [[O, "O"], [add(O, [1, 0, 0], LO), "X"], [add(O, [0, 1, 0], LO), "Y"],
    [add(O, [0, 0, 1], LO), "Z"], [origin, "o"], [add(origin, f.u, Lo), "u"],
    [add(origin, f.v, Lo), "v"], [add(origin, f.w, Lo), "w"]];
  const frame = at.map(([p, text]) => ({ x: p[0], y: -p[1], z: -p[2], text, showarrow: false,
    font: { size: 13, color: grey ? GREY : "#333333" }, xanchor: "left", yanchor: "bottom" }));
  const joint = (p, text, i, above) => ({ x: p[0], y: -p[1], z: -p[2], text: `<b>${text}</b>`,
    showarrow: false, font: { size: 13, color: grey ? GREY : BRANCH_COLORS[i] },
    xanchor: "center", yanchor: above ? "bottom" : "top", yshift: above ? 5 : -5,
    bgcolor: grey ? "rgba(0,0,0,0)" : "rgba(255,255,255,0.6)", name: text });
  return [...frame, ...base.map((p, i) => joint(p, `B${i + 1}`, i, true)),
    ...platform.map((p, i) => joint(p, `A${i + 1}`, i, false))];
}

/** Axis ranges [display x, y, z] that hold the mechanism with a margin. They are kept
 * while the mechanism fits them and spans at least FILL_KEEP of each (so that the view
 * does not jump at every step of a slider), and otherwise drawn again around it. */
const FILL_KEEP = 0.7;
function viewRanges(result, design) {
  const { base, elbows, platform, origin, toolTip } = result.points;
  const pts = [...base, ...elbows, ...platform, origin, toolTip, [0, 0, 0]].map(show);
  const lo = [0, 1, 2].map((k) => Math.min(...pts.map((p) => p[k])));
  const hi = [0, 1, 2].map((k) => Math.max(...pts.map((p) => p[k])));
  const pad = 0.06 * Math.max(...hi.map((h, k) => h - lo[k])) + 0.05 * design.l;
  const fits = ranges && [0, 1, 2].every((k) => lo[k] >= ranges[k][0] && hi[k] <= ranges[k][1]
    && (hi[k] - lo[k] + 2 * pad) >= FILL_KEEP * (ranges[k][1] - ranges[k][0]));
  if (!fits) ranges = [0, 1, 2].map((k) => [lo[k] - pad, hi[k] + pad]);
  root.dataset.fill = [0, 1, 2].map((k) => ((hi[k] - lo[k]) /
    (ranges[k][1] - ranges[k][0])).toFixed(3)).join(",");
  return ranges;
}

/** Ticks every 200 mm (or 100, 500) over a display range, labelled with true values. */
function ticks(range, sign) {
  const span = range[1] - range[0];
  const step = span > 2400 ? 500 : span > 900 ? 200 : 100;
  const values = [];
  for (let v = Math.ceil(range[0] / step) * step; v <= range[1]; v += step) values.push(v);
  return { tickvals: values, ticktext: values.map((v) => String(sign * v || 0)) };
}

function layout(result, design, grey) {
  const [xRange, yRange, zRange] = viewRanges(result, design);
  const span = (r) => r[1] - r[0];
  const big = Math.max(span(xRange), span(yRange), span(zRange));
  const axis = (title, range, sign) => ({ title: { text: title, font: { size: 11 } }, range,
    ...ticks(range, sign), zeroline: false, showbackground: true,
    backgroundcolor: "rgba(230,234,238,0.35)", gridcolor: "#d5dbe1", showspikes: false,
    tickfont: { size: 9, color: "#6b7785" } });
  return {
    uirevision: "explorer", // keeps the reader's camera when the pose changes
    margin: { l: 0, r: 0, t: 0, b: 0 },
    paper_bgcolor: "rgba(0,0,0,0)",
    showlegend: false,
    scene: {
      xaxis: axis("X [mm]", xRange, 1), yaxis: axis("Y [mm]", yRange, -1),
      zaxis: axis("Z [mm], down", zRange, -1),
      // true aspect: one millimetre is as long along every axis
      aspectmode: "manual", aspectratio: { x: span(xRange) / big, y: span(yRange) / big,
        z: span(zRange) / big },
      camera: { eye: { x: 0.74, y: 0.6, z: 0.39 }, center: { x: 0, y: 0, z: 0 } },
      annotations: labels(result, design, grey),
    },
  };
}

const CONFIG = { displaylogo: false, responsive: true, typesetMath: false,
  plotGlPixelRatio: Math.min(2, window.devicePixelRatio || 1) };

function draw(grey) {
  if (!plot || !last) return 0;
  const t0 = performance.now();
  const { Plotly, div } = plot;
  const { result, design } = last;
  const data = traces(result, design, grey), view = layout(result, design, grey);
  if (plot.drawn) Plotly.react(div, data, view);
  else Plotly.newPlot(div, data, view, CONFIG);
  plot.drawn = true;
  div.classList.toggle("urr-greyed", grey);
  return performance.now() - t0;
}

// ---------------------------------------------------------------------------
// One update: read the state, compute, show, draw
// ---------------------------------------------------------------------------

function update() {
  const t0 = performance.now();
  const pose = { beta: state.beta * DEG, gamma: state.gamma * DEG, z0: state.z0 };
  const design = { l: state.l, e1: state.e1, e2: state.e2, H: state.H };
  let result = null, error = null;
  try {
    result = K.evaluate(pose, design, state.modes);
  } catch (caught) {
    if (!(caught instanceof K.KinematicsError)) throw caught;
    error = caught;
  }
  if (result) last = { result, design };
  showNumbers(result || last?.result, !result);
  showMargins(pose, design);
  showStatus(error, error ? unreachableBranches(pose, design) : []);
  $("#urr-command").textContent = command();
  scheduleAddress();
  const t1 = performance.now();
  const drawMs = draw(!result);
  root.dataset.reachable = String(Boolean(result));
  root.dataset.updates = String(++updates);
  root.dataset.computeMs = (t1 - t0).toFixed(3);
  root.dataset.drawMs = drawMs.toFixed(3);
  root.dataset.updateMs = (performance.now() - t0).toFixed(3);
}

async function copyText(text, selectable) {
  const note = $("#urr-copied");
  try {
    await navigator.clipboard.writeText(text);
    note.textContent = "Copied.";
  } catch {
    if (!selectable) {
      note.textContent = "The address bar holds the link to this view.";
      setTimeout(() => { note.textContent = ""; }, 2500);
      return;
    }
    const range = document.createRange();
    range.selectNodeContents(selectable);
    const selection = window.getSelection();
    selection.removeAllRanges();
    selection.addRange(range);
    note.textContent = document.execCommand?.("copy") ? "Copied." : "Selected: press Ctrl+C.";
  }
  setTimeout(() => { note.textContent = ""; }, 2500);
}

const copyCommand = () => copyText(command(), $("#urr-command"));

// ---------------------------------------------------------------------------
// The state in the address: #beta=…&gamma=…&z0=…&l=…&e1=…&e2=…&H=…&modes=out,in,out,out
// ---------------------------------------------------------------------------

function address() {
  const params = new URLSearchParams();
  for (const spec of SPECS) params.set(spec.key, plain(state[spec.key], decimals(spec.step)));
  params.set("modes", state.modes.join(","));
  return `#${params.toString().replaceAll("%2C", ",")}`;
}

// Written a moment after the last change (browsers limit how often a page may rewrite
// its address; a slider drag sends many updates), once the reader has changed something
// or the address held a state: the page opens at its plain address.
let addressTimer = null;
let addressLive = false;
function scheduleAddress() {
  if (!addressLive) return;
  clearTimeout(addressTimer);
  addressTimer = setTimeout(writeAddress, 150);
}
function writeAddress() {
  addressTimer = null;
  const hash = address();
  if (location.hash !== hash) history.replaceState(history.state, "", hash);
  root.dataset.address = hash;
}

/** The state an address asks for, checked as the fields check what is typed: a value
 * beyond a slider's range is set to its end and said; one that is not a number, or modes
 * that are not four of out/in, are ignored and said. Returns whether the address held a
 * state. */
function readAddress() {
  const params = new URLSearchParams(location.hash.replace(/^#/, ""));
  const found = SPECS.some((s) => params.has(s.key)) || params.has("modes");
  if (!found) return false;
  addressLive = true;
  const said = [];
  for (const spec of SPECS) {
    if (!params.has(spec.key)) continue;
    const raw = params.get(spec.key), value = Number(raw);
    if (raw.trim() === "" || !Number.isFinite(value)) {
      said.push(`${spec.label} = "${raw}" is not a number (kept ${shownValue(spec.key)})`);
      continue;
    }
    const clamped = Math.min(Math.max(value, spec.min), spec.max);
    if (clamped !== value) said.push(outOfRange(spec, value, true).replace(/\.$/, ""));
    setControl(spec.key, clamped);
  }
  if (params.has("modes")) {
    const modes = params.get("modes").split(",");
    if (modes.length === 4 && modes.every((m) => K.MODES.includes(m))) setModes(modes);
    else said.push(`modes "${params.get("modes")}" are not four of out/in (kept ${state.modes.join(",")})`);
  }
  const note = $("#urr-field-message");
  note.textContent = said.length ? `The link's ${said.join("; ")}.` : "";
  delete note.dataset.key;
  return true;
}

const copyLink = () => {
  writeAddress();
  return copyText(location.href, null);
};

// ---------------------------------------------------------------------------
// Presets: the package's (#urr-explorer-data), a menu that sets the controls
// ---------------------------------------------------------------------------

function readData() {
  const element = document.getElementById("urr-explorer-data");
  try {
    const parsed = JSON.parse(element?.textContent || "null");
    if (parsed && Array.isArray(parsed.presets)) return parsed;
  } catch { /* reported below */ }
  return null;
}

function presetMenu() {
  const select = $("#urr-preset");
  const groups = new Map();
  for (const preset of data.presets) {
    if (!groups.has(preset.group)) {
      const group = document.createElement("optgroup");
      group.label = preset.group;
      groups.set(preset.group, group);
      select.appendChild(group);
    }
    const option = document.createElement("option");
    option.value = preset.id;
    option.textContent = preset.label;
    groups.get(preset.group).appendChild(option);
  }
  select.addEventListener("change", () => {
    const preset = data.presets.find((p) => p.id === select.value);
    if (preset) applyPreset(preset);
  });
}

function applyState(s) {
  for (const spec of SPECS) setControl(spec.key, s[spec.key]);
  setModes(s.modes);
}

function applyPreset(preset) {
  addressLive = true;
  applyState(preset.state);
  $("#urr-preset").value = preset.id;
  $("#urr-preset-note").textContent = preset.note;
  const note = $("#urr-field-message");
  note.textContent = "";
  delete note.dataset.key;
  for (const spec of SPECS) $(`#urr-${spec.key}-value`).removeAttribute("aria-invalid");
  update();
}

/** A control moved by hand: the state is no longer the preset's. */
function changedByHand() {
  addressLive = true;
  const select = $("#urr-preset");
  if (select.value) {
    select.value = "";
    $("#urr-preset-note").textContent = "";
  }
}

function reset() {
  const preset = data.presets.find((p) => p.id === data.opening);
  if (preset) applyPreset(preset);
}

async function startView() {
  const div = $("#urr-view");
  if (!hasWebGL()) {
    div.innerHTML = '<p class="urr-note">This browser does not offer WebGL, so the 3-D view ' +
      "cannot be drawn; the numbers still follow the controls.</p>";
    return;
  }
  try {
    plot = { Plotly: await loadPlotly(), div };
  } catch (error) {
    div.innerHTML = `<p class="urr-note">The 3-D view could not start: ${error.message}</p>`;
    return;
  }
  update();
  root.dataset.view = "ready";
}

/** The height of the theme's bars that stick to the top of the window (its header, the
 * article's header at narrow widths): the numbers stick under them, not behind them. */
function stickyTop() {
  let top = 0;
  for (const bar of document.querySelectorAll(".bd-header, .bd-header-article")) {
    const style = getComputedStyle(bar);
    if (!["sticky", "fixed"].includes(style.position) || style.display === "none") continue;
    const height = bar.getBoundingClientRect().height;
    if (height > 0) top = Math.max(top, (parseFloat(style.top) || 0) + height);
  }
  root.style.setProperty("--urr-sticky-top", `${Math.ceil(top)}px`);
}

function start() {
  stickyTop();
  addEventListener("resize", stickyTop);
  const pose = $("#urr-pose"), design = $("#urr-design");
  POSE.forEach((spec) => pose.appendChild(sliderRow(spec)));
  DESIGN.forEach((spec) => design.appendChild(sliderRow(spec)));
  branchRows();
  etaRows();
  data = readData();
  if (!data) {
    $("#urr-status").textContent = "This page lacks the explorer's data (the presets the " +
      "book's build embeds, book/_ext/explorer_data.py), so it cannot open.";
    return;
  }
  presetMenu();
  opening = data.presets.find((p) => p.id === data.opening);
  applyState(opening.state);
  if (!readAddress()) {
    $("#urr-preset").value = opening.id;
    $("#urr-preset-note").textContent = opening.note;
  }
  addEventListener("hashchange", () => {
    if (location.hash === root.dataset.address) return;
    if (readAddress()) {
      changedByHand();
      update();
    }
  });
  $("#urr-copy").addEventListener("click", copyCommand);
  $("#urr-link").addEventListener("click", copyLink);
  $("#urr-reset").addEventListener("click", reset);
  root.classList.add("urr-ready");
  update();
  startView();
}

if (root) start();
