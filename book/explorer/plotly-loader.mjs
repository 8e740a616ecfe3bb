// The book's one copy of plotly.js, loaded at most once per page, from the book itself.
//
// plotly.min.js is served from _static/plotly/ (book/_vendor/plotly, copied from the
// plotly Python package of environment.lock by tools/fetch_plotly.sh, sha256-checked);
// this module is served from _static/ too, so the URL is resolved against the module's
// own and works from any page of the book:
//
//   import { loadPlotly } from "../_static/plotly-loader.mjs";
//   const Plotly = await loadPlotly();
//
// Every caller on a page shares one <script> element and one promise (an ES module is
// evaluated once per page; the promise is also kept on window in case two URLs of this
// module are ever imported). No CDN: nothing is fetched from outside the book.

const SOURCE = new URL("./plotly/plotly.min.js", import.meta.url).href;
const KEY = "__urr2rruPlotly";

/** @returns {Promise<object>} window.Plotly, once the book's plotly.min.js has run. */
export function loadPlotly() {
  if (globalThis.Plotly) return Promise.resolve(globalThis.Plotly);
  if (!globalThis[KEY]) {
    globalThis[KEY] = new Promise((resolve, reject) => {
      const script = document.createElement("script");
      script.src = SOURCE;
      script.async = true;
      script.dataset.urr2rru = "plotly";
      script.addEventListener("load", () => (globalThis.Plotly
        ? resolve(globalThis.Plotly)
        : reject(new Error(`${SOURCE} loaded but did not define Plotly`))));
      script.addEventListener("error", () => reject(new Error(`could not load ${SOURCE}`)));
      document.head.appendChild(script);
    });
  }
  return globalThis[KEY];
}

/** Whether this browser can draw plotly's 3-D (WebGL) traces. */
export function hasWebGL() {
  try {
    const canvas = document.createElement("canvas");
    return Boolean(canvas.getContext("webgl2") || canvas.getContext("webgl"));
  } catch {
    return false;
  }
}
