// The explorer page (book/explorer.md): sliders -> kinematics.mjs -> numbers and a 3-D view.
//
// Every number on the page comes from kinematics.mjs (held to the Python package by
// tests/test_explorer_parity.py); this module only reads the controls, formats and draws.
// Degrees at the controls, radians inside. The view is drawn with the book's own
// plotly.js (plotly-loader.mjs). Test hooks: the root element's data-update-ms (the last
// update, computation + DOM + Plotly.react) and data-updates (how many so far).

import * as K from "./kinematics.mjs";
import { hasWebGL, loadPlotly } from "./plotly-loader.mjs";

const DEG = Math.PI / 180;

const POSE = [
  { key: "beta", label: "β", unit: "°", min: -60, max: 60, step: 0.01, value: -8.32,
    title: "β: rotation of the platform about Y [deg]" },
  { key: "gamma", label: "γ", unit: "°", min: -60, max: 60, step: 0.01, value: 30.99,
    title: "γ: rotation of the platform about its u axis [deg]" },
  { key: "z0", label: "z₀", unit: "mm", min: 10, max: 1300, step: 0.01, value: 610.94,
    title: "z0: height of the platform origin o below the base [mm]" },
];
const DESIGN = [
  { key: "l", label: "l", unit: "mm", min: 150, max: 700, step: 0.1, value: 400,
    title: "l: length of every link [mm]" },
  { key: "e1", label: "e₁", unit: "mm", min: 50, max: 500, step: 0.1, value: 250,
    title: "e1: half-diagonal of the platform square, oAᵢ [mm]" },
  { key: "e2", label: "e₂", unit: "mm", min: 100, max: 700, step: 0.1, value: 400,
    title: "e2: half-diagonal of the base square, OBᵢ [mm]" },
  { key: "H", label: "H", unit: "mm", min: 0, max: 200, step: 0.1, value: 50,
    title: "H: tool length, from o along w to the tool tip D [mm]" },
];
const INPUT_NAMES = ["θ₁₃", "θ₂₃", "θ₃₂", "θ₄₂"];
const BRANCH_COLORS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7"]; // Okabe-Ito
const GREY = "#b9c0c8";

const root = document.getElementById("urr-explorer");
const $ = (selector) => root.querySelector(selector);
const state = {};
let last = null; // the last reachable pose: {result, design}
let plot = null; // {Plotly, div} once plotly.js is loaded and WebGL works
let updates = 0;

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
    update();
  });
  number.addEventListener("input", () => {
    if (number.value === "" || !Number.isFinite(Number(number.value))) return;
    state[spec.key] = Number(number.value);
    range.value = number.value;
    update();
  });
  state[spec.key] = spec.value;
  return row;
}

function setControl(key, value) {
  state[key] = value;
  $(`#urr-${key}`).value = value;
  const spec = [...POSE, ...DESIGN].find((s) => s.key === key);
  $(`#urr-${key}-value`).value = Number(value).toFixed(decimals(spec.step));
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
      update();
    });
    body.appendChild(row);
  }
  state.modes = [...K.DEFAULT_MODES];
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

const fixed = (x, n) => (Number.isFinite(x) ? x.toFixed(n).replace(/^-(0\.?0*)$/, "$1") : "—");
const put = (q, text) => { $(`[data-q="${q}"]`).textContent = text; };

function plain(x, n) {
  return String(Number(x.toFixed(n)));
}

function command() {
  const modes = state.modes.join(",");
  return `urr2rru ik ${plain(state.beta, 4)} ${plain(state.gamma, 4)} ${plain(state.z0, 4)} ` +
    `--modes ${modes} --l ${plain(state.l, 4)} --e1 ${plain(state.e1, 4)} ` +
    `--e2 ${plain(state.e2, 4)} --H ${plain(state.H, 4)}`;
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

function showStatus(error) {
  const status = $("#urr-status");
  status.classList.toggle("urr-error", Boolean(error));
  if (!error) {
    status.textContent = "All four branches reach this pose.";
    return;
  }
  const text = error.message.charAt(0).toUpperCase() + error.message.slice(1);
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
const mm = (p) => `(${p.map((v) => v.toFixed(1)).join(", ")}) mm`;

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

/** Frame labels as scene annotations (drawn in SVG over the WebGL canvas). */
function labels(result, design, grey) {
  const { origin } = result.points;
  const f = result.frame;
  const LO = 0.55 * design.e2 + 20, Lo = 0.45 * design.e1 + 20;
  const O = [0, 0, 0];
  const at = [[O, "O"], [add(O, [1, 0, 0], LO), "X"], [add(O, [0, 1, 0], LO), "Y"],
    [add(O, [0, 0, 1], LO), "Z"], [origin, "o"], [add(origin, f.u, Lo), "u"],
    [add(origin, f.v, Lo), "v"], [add(origin, f.w, Lo), "w"]];
  return at.map(([p, text]) => ({ x: p[0], y: -p[1], z: -p[2], text, showarrow: false,
    font: { size: 13, color: grey ? GREY : "#333333" }, xanchor: "left", yanchor: "bottom" }));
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
  const R = design.e2 + design.l;
  const down = [-0.6 * design.l, 2 * design.l + design.H]; // range of Z shown
  const zRange = [-down[1], -down[0]];
  const axis = (title, range, sign) => ({ title: { text: title, font: { size: 12 } }, range,
    ...ticks(range, sign), zeroline: false, showbackground: true,
    backgroundcolor: "rgba(230,234,238,0.35)", gridcolor: "#d5dbe1", showspikes: false,
    tickfont: { size: 10, color: "#6b7785" } });
  return {
    uirevision: "explorer", // keeps the reader's camera when the pose changes
    margin: { l: 0, r: 0, t: 0, b: 0 },
    paper_bgcolor: "rgba(0,0,0,0)",
    showlegend: false,
    scene: {
      xaxis: axis("X [mm]", [-R, R], 1), yaxis: axis("Y [mm]", [-R, R], -1),
      zaxis: axis("Z [mm], down", zRange, -1),
      aspectmode: "manual", aspectratio: { x: 1, y: 1, z: (zRange[1] - zRange[0]) / (2 * R) },
      camera: { eye: { x: 1.25, y: 1.0, z: 0.7 }, center: { x: 0, y: 0, z: -0.1 } },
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
  showStatus(error);
  $("#urr-command").textContent = command();
  const t1 = performance.now();
  const drawMs = draw(!result);
  root.dataset.reachable = String(Boolean(result));
  root.dataset.updates = String(++updates);
  root.dataset.computeMs = (t1 - t0).toFixed(3);
  root.dataset.drawMs = drawMs.toFixed(3);
  root.dataset.updateMs = (performance.now() - t0).toFixed(3);
}

async function copyCommand() {
  const text = command();
  const note = $("#urr-copied");
  try {
    await navigator.clipboard.writeText(text);
    note.textContent = "Copied.";
  } catch {
    const range = document.createRange();
    range.selectNodeContents($("#urr-command"));
    const selection = window.getSelection();
    selection.removeAllRanges();
    selection.addRange(range);
    note.textContent = document.execCommand?.("copy") ? "Copied." : "Selected: press Ctrl+C.";
  }
  setTimeout(() => { note.textContent = ""; }, 2500);
}

function reset() {
  for (const spec of [...POSE, ...DESIGN]) setControl(spec.key, spec.value);
  state.modes = [...K.DEFAULT_MODES];
  for (let k = 1; k <= 4; k++) $(`#urr-mode-${k}`).value = "out";
  update();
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

function start() {
  const pose = $("#urr-pose"), design = $("#urr-design");
  POSE.forEach((spec) => pose.appendChild(sliderRow(spec)));
  DESIGN.forEach((spec) => design.appendChild(sliderRow(spec)));
  branchRows();
  etaRows();
  $("#urr-copy").addEventListener("click", copyCommand);
  $("#urr-reset").addEventListener("click", reset);
  root.classList.add("urr-ready");
  update();
  startView();
}

if (root) start();
