// The errata page's filter (book/_config.yml: html_js_files). It runs only on a page with
// the filter's place (urr2rru.errata.render.filter_html: div.urr-errata-filter) and needs
// nothing but the page: no network, no library. Without it every entry shows.
//
// - Each entry (its head paragraph, anchored #erratum-<id>, with the list and the test's
//   dropdown that follow it) is wrapped in div.urr-erratum, with its severity (the text of
//   its badge) and its section (the section anchor #errata-section-… above it).
// - The controls: a checkbox per severity (its badge, in the legend's order), a choice of
//   section, "show all", and a line that counts what is shown. Unticked severities and the
//   other sections are hidden, in the index (its rows or cards) and among the entries; a
//   section with nothing left loses its heading too.
// - The choice is kept in the address (?severity=…&section=…), so that a filtered view can be
//   shared; following a link to an entry that is hidden shows everything again.
(() => {
  "use strict";
  const ENTRY = 'span[id^="erratum-"]';
  const SECTION = 'span[id^="errata-section-"]';

  function headOf(p) {  // the erratum id of an entry's head paragraph, or null
    const first = p.firstElementChild;
    return p.tagName === "P" && first && first.matches(ENTRY)
      ? first.id.slice("erratum-".length) : null;
  }

  function sectionOf(el) {  // the section anchor above el, in the document's order
    const all = Array.from(document.querySelectorAll("article " + SECTION));
    let found = null;
    for (const a of all) {
      if (a.compareDocumentPosition(el) & Node.DOCUMENT_POSITION_FOLLOWING) found = a.id;
    }
    return found;
  }

  function badgeWord(el) {
    const b = el.querySelector(".sd-badge");
    return b ? b.textContent.trim() : "";
  }

  function wrapEntries(root) {
    const entries = [];
    for (const span of root.querySelectorAll("article p > " + ENTRY)) {
      const p = span.parentElement;
      if (headOf(p) === null || p.parentElement.classList.contains("urr-erratum")) continue;
      const box = document.createElement("div");
      box.className = "urr-erratum";
      box.dataset.id = headOf(p);
      box.dataset.severity = badgeWord(p);
      box.dataset.section = sectionOf(p) || "";
      const parts = [p];
      for (let n = p.nextElementSibling; n; n = n.nextElementSibling) {
        if (n.matches("h1, h2, h3, section") || (n.tagName === "P" && (headOf(n) !== null
            || n.querySelector(SECTION)))) break;
        parts.push(n);
      }
      p.parentElement.insertBefore(box, p);
      for (const part of parts) box.appendChild(part);
      entries.push(box);
    }
    return entries;
  }

  function sectionHeads(root) {  // section id -> [its anchor paragraph, its heading]
    const heads = new Map();
    for (const span of root.querySelectorAll("article p > " + SECTION)) {
      const p = span.parentElement;
      const h = p.nextElementSibling && p.nextElementSibling.matches("h1, h2, h3")
        ? p.nextElementSibling : null;
      heads.set(span.id, {anchor: p, heading: h, title: h ? h.textContent.trim() : span.id});
    }
    return heads;
  }

  function indexRows(root) {
    return Array.from(root.querySelectorAll("div.urr-errata-index tbody tr")).map(tr => {
      const a = tr.querySelector('a[href^="#errata-section-"]');
      tr.dataset.severity = badgeWord(tr);
      tr.dataset.section = a ? a.getAttribute("href").slice(1) : "";
      return tr;
    });
  }

  function build(place) {
    const severities = (place.dataset.severities || "").split(/\s+/).filter(Boolean);
    const entries = wrapEntries(document);
    const rows = indexRows(document);
    const heads = sectionHeads(document);
    const badges = new Map();
    for (const b of document.querySelectorAll(".urr-severity-legend .sd-badge")) {
      badges.set(b.textContent.trim(), b);
    }

    place.innerHTML = "";
    const form = document.createElement("form");
    form.className = "urr-errata-filter-form";
    form.setAttribute("aria-label", "Filter the errata");
    form.addEventListener("submit", e => e.preventDefault());
    const title = document.createElement("p");
    title.className = "urr-errata-filter-title";
    title.innerHTML = "<b>Filter</b> the index and the entries:";
    form.appendChild(title);

    const sev = document.createElement("fieldset");
    sev.className = "urr-errata-filter-severity";
    sev.innerHTML = "<legend>Severity</legend>";
    const boxes = new Map();
    for (const s of severities) {
      const label = document.createElement("label");
      const box = document.createElement("input");
      box.type = "checkbox";
      box.name = "severity";
      box.value = s;
      box.checked = true;
      const count = entries.filter(e => e.dataset.severity === s).length;
      label.appendChild(box);
      const badge = badges.get(s) ? badges.get(s).cloneNode(true) : document.createElement("span");
      if (!badges.get(s)) badge.textContent = s;
      badge.classList.add("urr-sev-" + s);
      label.appendChild(badge);
      label.appendChild(document.createTextNode(` ${count}`));
      sev.appendChild(label);
      boxes.set(s, box);
    }
    form.appendChild(sev);

    const secLabel = document.createElement("label");
    secLabel.className = "urr-errata-filter-section";
    secLabel.textContent = "Section ";
    const select = document.createElement("select");
    select.name = "section";
    const all = document.createElement("option");
    all.value = "";
    all.textContent = "all sections";
    select.appendChild(all);
    for (const [id, h] of heads) {
      const o = document.createElement("option");
      o.value = id;
      o.textContent = `${h.title} (${entries.filter(e => e.dataset.section === id).length})`;
      select.appendChild(o);
    }
    secLabel.appendChild(select);
    form.appendChild(secLabel);

    const reset = document.createElement("button");
    reset.type = "button";
    reset.textContent = "show all";
    form.appendChild(reset);

    const status = document.createElement("p");
    status.className = "urr-errata-filter-status";
    status.setAttribute("aria-live", "polite");
    form.appendChild(status);
    place.appendChild(form);

    function apply(keepAddress) {
      const wanted = new Set(severities.filter(s => boxes.get(s).checked));
      const section = select.value;
      const shows = el => wanted.has(el.dataset.severity) && (!section || el.dataset.section === section);
      let shown = 0;
      for (const e of entries) {
        e.hidden = !shows(e);
        if (!e.hidden) shown += 1;
      }
      for (const r of rows) r.hidden = !shows(r);
      for (const [id, h] of heads) {
        const any = entries.some(e => e.dataset.section === id && !e.hidden);
        for (const el of [h.anchor, h.heading]) if (el) el.hidden = !any;
      }
      status.textContent = shown === entries.length
        ? `Showing all ${entries.length} entries.`
        : `Showing ${shown} of ${entries.length} entries.`;
      if (!keepAddress) {
        const url = new URL(location.href);
        if (wanted.size === severities.length) url.searchParams.delete("severity");
        else url.searchParams.set("severity", Array.from(wanted).join(",") || "none");
        if (section) url.searchParams.set("section", section.replace(/^errata-section-/, ""));
        else url.searchParams.delete("section");
        history.replaceState(history.state, "", url);
      }
      if (window.urr2rruLayout) window.urr2rruLayout();
    }

    function showAll() {
      for (const b of boxes.values()) b.checked = true;
      select.value = "";
      apply(false);
    }

    // the choice in the address, if any
    const params = new URL(location.href).searchParams;
    if (params.has("severity")) {
      const want = new Set(params.get("severity").split(","));
      for (const [s, b] of boxes) b.checked = want.has(s);
    }
    if (params.has("section")) {
      const id = "errata-section-" + params.get("section");
      if (heads.has(id)) select.value = id;
    }
    form.addEventListener("change", () => apply(false));
    reset.addEventListener("click", showAll);

    // a link to an entry that the filter hides shows everything first
    function reveal() {
      const id = decodeURIComponent(location.hash.slice(1));
      const target = id && document.getElementById(id);
      if (target && target.closest("[hidden]")) {
        showAll();
        target.scrollIntoView();
      }
    }
    window.addEventListener("hashchange", reveal);
    apply(true);
    reveal();
  }

  function run() {
    const place = document.querySelector("div.urr-errata-filter");
    if (place && !place.dataset.built) {
      place.dataset.built = "1";
      build(place);
    }
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", run);
  else run();
})();
