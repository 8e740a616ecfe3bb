// The snippets of the search page without raw TeX or code source (book/_config.yml:
// html_js_files; issue 21, item 6). Sphinx 7.4's search page (searchtools.js) shows under
// each result 240 characters of the result page's text, which it gets from
// `Search.htmlToText`: the page's HTML parsed, only .headerlink, <script> and <style>
// taken out, so a snippet reads "\(\theta_{13}\)" and the source of hidden code cells.
// This replaces `Search.htmlToText` (searchtools.js calls it through `Search` at each
// result, so replacing it before the results come in is enough) with one that also takes
// out the code cells' source and their "show code" toggles and the copy buttons, writes
// inline TeX as plain text (θ13, z0 secβ) and a display formula as "…", and folds runs
// of white space. What the index finds is book/_ext/search_text.py's.
(() => {
  "use strict";
  const GREEK = {
    alpha: "α", beta: "β", gamma: "γ", delta: "δ", epsilon: "ε", varepsilon: "ε", zeta: "ζ",
    eta: "η", theta: "θ", vartheta: "ϑ", iota: "ι", kappa: "κ", lambda: "λ", mu: "μ", nu: "ν",
    xi: "ξ", pi: "π", rho: "ρ", sigma: "σ", tau: "τ", phi: "φ", varphi: "φ", chi: "χ",
    psi: "ψ", omega: "ω", Gamma: "Γ", Delta: "Δ", Theta: "Θ", Lambda: "Λ", Pi: "Π",
    Sigma: "Σ", Phi: "Φ", Psi: "Ψ", Omega: "Ω",
  };
  const SYMBOLS = {
    cdot: "·", times: "×", pm: "±", mp: "∓", le: "≤", leq: "≤", ge: "≥", geq: "≥",
    ne: "≠", neq: "≠", approx: "≈", to: "→", rightarrow: "→", infty: "∞", in: "∈",
    partial: "∂", nabla: "∇", ldots: "…", dots: "…", cdots: "⋯", prime: "′", circ: "°",
  };
  const WORDS = new Set(["sin", "cos", "tan", "sec", "csc", "cot", "arcsin", "arccos",
    "arctan", "atan2", "max", "min", "log", "ln", "exp", "det", "rank", "sqrt", "tr"]);

  /** Inline TeX as plain text: Greek letters and operators as their signs, function names
   * as words, every other command, brace, sub- and superscript mark dropped. */
  function texToText(tex) {
    return tex
      .replace(/\\(?:mathrm|mathbf|mathit|mathsf|mathcal|text|textrm|operatorname|boldsymbol|bm)\s*\{([^{}]*)\}/g, "$1")
      .replace(/\\frac\s*\{([^{}]*)\}\s*\{([^{}]*)\}/g, "$1/$2")
      .replace(/\\([A-Za-z]+)/g, (m, name) => GREEK[name] || SYMBOLS[name]
        || (WORDS.has(name) ? ` ${name} ` : " "))
      .replace(/\\[,;:! ]/g, " ")
      .replace(/[{}_^&]|\\\\/g, "")
      .replace(/\s+/g, " ")
      .trim();
  }
  window.urr2rruTexToText = texToText;

  // what a reader does not read as the page's text: code cells' source and their toggles,
  // closed <details>, Python source blocks, buttons, the page's header bar (download
  // buttons), its tables of contents (the print one too), the previous/next links,
  // display formulas
  const REMOVE = [".headerlink", "script", "style", "div.cell_input", "details",
    "div.highlight-python", "button", ".bd-header-article", ".bd-sidebar-secondary",
    ".prev-next-area", ".bd-footer-article", ".onlyprint", "#jb-print-toc", "div.math",
    "mjx-container[display='true']"];

  function pageText(htmlString, anchor) {
    const doc = new DOMParser().parseFromString(htmlString, "text/html");
    for (const query of REMOVE) doc.querySelectorAll(query).forEach(el => el.remove());
    let root = null;
    if (anchor) root = doc.querySelector(`[role="main"] ${anchor}`);
    if (!root) root = doc.querySelector('[role="main"]');
    if (!root) return "";
    // display formulas left in the text (raw HTML outputs): "…"; inline ones: plain text
    return (root.textContent || "")
      .replace(/\$\$[\s\S]*?\$\$|\\\[[\s\S]*?\\\]/g, " … ")
      .replace(/\\\(([\s\S]*?)\\\)/g, (m, tex) => texToText(tex))
      .replace(/(^|[^\\$\w])\$(?!\s)([^$\n]*?[\\_^{][^$\n]*?)\$/g, (m, lead, tex) => lead + texToText(tex))
      .replace(/\s+/g, " ")
      .trim();
  }
  window.urr2rruSearchText = pageText;

  function install() {
    // `Search` is searchtools.js's top-level const (loaded after this file on the search
    // page only): a global binding, not a property of window
    if (typeof Search === "undefined" || Search.htmlToText === pageText) return;
    Search.htmlToText = pageText;
  }
  install();
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", install);
  window.addEventListener("load", install);
})();
