// The book's own script (book/_config.yml: html_js_files). It only rearranges what the
// page already holds; without it every table still reads (and the PDF never runs it).
//
// - A table cell whose text is a number gets .urr-num (the CSS keeps it on one line).
// - A table's <caption> inside a box that scrolls sideways is shown above that box
//   (.urr-table-caption), so it is not cut or wrapped to the table's first columns.
// - A static figure (a PNG of a cell's output) opens full size on a tap: the <img> is put
//   inside a link to its file.
// - A box that scrolls a table sideways says so: data-urr-more="right|left|both" (a fade
//   on the hidden side, in the CSS) and, once, a line "scroll sideways for more columns".
(() => {
  "use strict";
  // a number: sign, digits, decimal point or comma, exponent (e or ×10^), a unit sign,
  // an interval or a list of them in brackets; "—" (no value) too
  const NUM = String.raw`[+\-−±]?(?:\d[\d,]*(?:\.\d*)?|\.\d+)(?:[eE][+\-−]?\d+|\s?×\s?10[⁰¹²³⁴⁵⁶⁷⁸⁹⁻]+)?\s?[%°]?`;
  const NUMERIC = new RegExp(String.raw`^(?:[\[(]?\s*${NUM}(?:\s*[,;…–]\s*${NUM})*\s*[\])]?|—|−|0/0|÷0)$`);
  const isNumeric = text => NUMERIC.test(text.replace(/[\u00a0\u202f\u2009]/g, " ").trim());
  window.urr2rruIsNumeric = isNumeric;

  const SCROLLERS = "div.cell_output .output.text_html, div.cell_output .output.text_markdown, " +
    "div.urr-scroll, div.urr2rru-table-scroll, div.pst-scrollable-table-container, " +
    "div.table-wrapper";

  function markNumbers(root) {
    for (const cell of root.querySelectorAll("td, th")) {
      if (cell.querySelector("mjx-container, table")) continue;
      if (isNumeric(cell.textContent || "")) cell.classList.add("urr-num");
    }
  }

  function scroller(el) {
    for (let p = el.parentElement; p && p !== document.body; p = p.parentElement) {
      if (/(auto|scroll)/.test(getComputedStyle(p).overflowX)) return p;
    }
    return null;
  }

  function liftCaptions(root) {
    for (const caption of root.querySelectorAll("table > caption")) {
      const box = scroller(caption.parentElement);
      if (!box || caption.dataset.urrLifted) continue;
      const shown = document.createElement("div");
      shown.className = "urr-table-caption";
      shown.innerHTML = caption.innerHTML;
      box.parentElement.insertBefore(shown, box);
      caption.dataset.urrLifted = "1";
      caption.style.display = "none";
    }
  }

  function cue(box) {
    const more = box.scrollWidth - box.clientWidth;
    if (more <= 1) {
      delete box.dataset.urrMore;
      return;
    }
    const left = box.scrollLeft > 1;
    const right = box.scrollLeft < more - 1;
    box.dataset.urrMore = left && right ? "both" : left ? "left" : "right";
    if (!box.nextElementSibling || !box.nextElementSibling.classList.contains("urr-scroll-cue")) {
      const hint = document.createElement("p");
      hint.className = "urr-scroll-cue";
      hint.textContent = "⟷ scroll sideways for more columns";
      box.parentElement.insertBefore(hint, box.nextSibling);
    }
  }

  function cues(root) {
    const boxes = new Set();
    for (const table of root.querySelectorAll("article table")) {
      const box = scroller(table);
      if (box) boxes.add(box);
    }
    for (const box of boxes) {
      cue(box);
      if (!box.dataset.urrWatched) {
        box.dataset.urrWatched = "1";
        box.addEventListener("scroll", () => cue(box), {passive: true});
      }
    }
  }

  function linkFigures(root) {
    for (const img of root.querySelectorAll("article div.cell_output img, article figure img")) {
      if (img.closest("a") || !img.getAttribute("src") || img.src.startsWith("data:")) continue;
      const a = document.createElement("a");
      a.href = img.getAttribute("src");
      a.className = "urr-figure-full";
      a.title = "Open the figure at full size";
      img.parentElement.insertBefore(a, img);
      a.appendChild(img);
    }
  }

  // a severity badge (urr2rru.errata.render: typo, formula, result, conclusion, ambiguity)
  // gets a hue of its own (.urr-sev-*, in the CSS): the theme's colours give two blues and
  // two oranges to the five
  const SEVERITIES = ["typo", "formula", "result", "conclusion", "ambiguity"];
  function markSeverities(root) {
    for (const badge of root.querySelectorAll(".sd-badge")) {
      const word = (badge.textContent || "").trim();
      if (SEVERITIES.includes(word)) badge.classList.add("urr-sev-" + word);
    }
  }

  function run() {
    markSeverities(document);
    markNumbers(document);
    linkFigures(document);
    liftCaptions(document);
    cues(document);
  }
  window.urr2rruLayout = run;
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", run);
  else run();
  window.addEventListener("load", () => cues(document));
  let pending = null;
  window.addEventListener("resize", () => {
    clearTimeout(pending);
    pending = setTimeout(() => cues(document), 100);
  });
})();
