"use strict";
// The report's behaviour: sorting, filtering and pages of the gallery, the detail view of an
// input (opened by a click, Enter or the address's #input=NAME), segments that tell what they
// are when pointed at or focused, the history slider, and the keyboard.
(function () {
  const table = document.getElementById("inputs");
  if (!table) return;
  const body = table.tBodies[0];
  const rows = Array.from(body.rows);
  const filter = document.getElementById("filter");
  const shown = document.getElementById("shown");
  const prev = document.getElementById("prev");
  const next = document.getElementById("next");
  const detail = document.getElementById("detail");
  const view = document.getElementById("detail-view");
  const state = { key: null, dir: 1, page: 0, open: null };

  function value(row, key, type) {
    const v = row.dataset[key] || "";
    if (type === "text") return v.toLowerCase();
    const n = parseFloat(v);
    return Number.isFinite(n) ? n : -Infinity;
  }

  function visible() {
    const q = (filter.value || "").trim().toLowerCase();
    return rows.filter(function (r) {
      if (!q) return true;
      const text = (r.dataset.name + " " + r.dataset.words + " " + r.dataset.status).toLowerCase();
      return text.indexOf(q) >= 0;
    });
  }

  function render() {
    let list = visible();
    if (state.key) {
      const th = table.querySelector('th[data-key="' + state.key + '"]');
      const type = th ? th.dataset.type : "";
      list = list.slice().sort(function (a, b) {
        const x = value(a, state.key, type), y = value(b, state.key, type);
        if (x < y) return -state.dir;
        if (x > y) return state.dir;
        return Number(a.dataset.index) - Number(b.dataset.index);
      });
    }
    const pages = Math.max(1, Math.ceil(list.length / PAGE_ROWS));
    state.page = Math.min(state.page, pages - 1);
    const from = state.page * PAGE_ROWS, to = Math.min(list.length, from + PAGE_ROWS);
    const order = new Set(list);
    rows.forEach(function (r) { if (!order.has(r)) r.hidden = true; });
    list.forEach(function (r, k) {
      body.appendChild(r);
      r.hidden = k < from || k >= to;
    });
    shown.textContent = list.length ? "rows " + (from + 1) + "-" + to + " of " + list.length : "no rows";
    prev.disabled = state.page === 0;
    next.disabled = state.page >= pages - 1;
    prev.hidden = next.hidden = pages === 1;
  }

  table.querySelectorAll("th[data-key] button").forEach(function (button) {
    button.addEventListener("click", function () {
      const th = button.parentElement;
      const key = th.dataset.key;
      state.dir = state.key === key ? -state.dir : 1;
      state.key = key;
      table.querySelectorAll("th[data-key]").forEach(function (h) { h.removeAttribute("aria-sort"); });
      th.setAttribute("aria-sort", state.dir > 0 ? "ascending" : "descending");
      render();
    });
  });
  filter.addEventListener("input", function () { state.page = 0; render(); });
  prev.addEventListener("click", function () { state.page -= 1; render(); });
  next.addEventListener("click", function () { state.page += 1; render(); });

  function showSegment(shape) {
    const reading = shape.closest(".reading");
    if (!reading) return;
    const k = shape.getAttribute("data-segment") || shape.getAttribute("data-also");
    reading.querySelectorAll(".lit").forEach(function (e) { e.classList.remove("lit"); });
    reading.querySelectorAll('[data-segment="' + k + '"], [data-also="' + k + '"]').forEach(function (e) { e.classList.add("lit"); });
    const row = reading.querySelector('tr[data-row="' + k + '"]');
    if (row) row.classList.add("lit");
    const info = reading.querySelector(".info");
    if (info) info.textContent = "segment " + k + ": " + (row ? row.title : shape.getAttribute("data-primitive"));
  }

  function history(input) {
    const steps = JSON.parse(input.dataset.history);
    const samples = Math.max(2, Number(input.dataset.samples));
    const box = input.closest(".history");
    const ticks = box.querySelector(".ticks");
    const points = box.querySelector(".points");
    const out = box.querySelector("output");
    function draw() {
      const step = steps[Number(input.value) - 1] || [];
      out.textContent = input.value;
      points.textContent = "decomposition points: " + step.join(", ");
      while (ticks.firstChild) ticks.removeChild(ticks.firstChild);
      step.forEach(function (p) {
        const line = document.createElementNS("http://www.w3.org/2000/svg", "line");
        const x = (1000 * p) / (samples - 1);
        line.setAttribute("x1", x); line.setAttribute("x2", x);
        line.setAttribute("y1", 0); line.setAttribute("y2", 20);
        line.setAttribute("stroke", "#0072b2"); line.setAttribute("stroke-width", "3");
        ticks.appendChild(line);
      });
    }
    input.addEventListener("input", draw);
    draw();
  }

  function open(row, focusDetail) {
    const template = document.getElementById("detail-" + row.dataset.index);
    if (!template) return;
    if (state.open) state.open.classList.remove("open");
    state.open = row;
    row.classList.add("open");
    view.textContent = "";
    view.appendChild(template.content.cloneNode(true));
    view.querySelectorAll("[data-segment], [data-also]").forEach(function (shape) {
      shape.addEventListener("mouseenter", function () { showSegment(shape); });
      shape.addEventListener("focus", function () { showSegment(shape); });
    });
    view.querySelectorAll("input[data-history]").forEach(history);
    detail.hidden = false;
    const hash = "#input=" + encodeURIComponent(row.dataset.input);
    if (location.hash !== hash) history_replace(hash);
    if (focusDetail) {
      const first = view.querySelector("[data-segment]");
      if (first) first.focus();
    }
  }

  function history_replace(hash) {
    try { window.history.replaceState(null, "", hash); } catch (e) { /* file: pages may refuse */ }
  }

  function close() {
    detail.hidden = true;
    view.textContent = "";
    history_replace("#");
    if (state.open) { state.open.classList.remove("open"); state.open.focus(); }
    state.open = null;
  }

  function step(row, by) {
    const list = Array.from(body.rows).filter(function (r) { return !r.hidden; });
    const k = list.indexOf(row);
    return list[k + by] || null;
  }

  rows.forEach(function (row) {
    row.addEventListener("click", function (e) {
      e.preventDefault();
      open(row, false);
    });
    row.addEventListener("keydown", function (e) {
      if (e.key === "Enter" || e.key === " ") { e.preventDefault(); open(row, true); }
      else if (e.key === "ArrowDown" || e.key === "j") { e.preventDefault(); const n = step(row, 1); if (n) n.focus(); }
      else if (e.key === "ArrowUp" || e.key === "k") { e.preventDefault(); const p = step(row, -1); if (p) p.focus(); }
    });
  });
  document.getElementById("close").addEventListener("click", close);
  document.addEventListener("keydown", function (e) {
    if (detail.hidden) return;
    if (e.key === "Escape") { e.preventDefault(); close(); }
    else if ((e.key === "n" || e.key === "p") && state.open && e.target.tagName !== "INPUT") {
      const other = step(state.open, e.key === "n" ? 1 : -1);
      if (other) { e.preventDefault(); open(other, false); }
    }
  });

  render();
  const wanted = decodeURIComponent((location.hash.match(/^#input=(.*)$/) || [])[1] || "");
  if (wanted) {
    const row = rows.find(function (r) { return r.dataset.input === wanted; });
    if (row) open(row, false);
  }
})();
