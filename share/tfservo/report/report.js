// report.html's script: the tables of class "sortable" (the verdict, the
// statistics per group) sorted by a column's heading, and the runs table:
// every run of the campaign from the page's data (#tfservo-data, written by
// tfservo-campaign), sorted, filtered and paged here, the view kept in the
// address's #fragment so that a link opens it.
"use strict";
(function () {
  // A column heading made a button (reached and pressed from the keyboard).
  function sortButton(th, sort) {
    const button = document.createElement("button");
    button.type = "button";
    button.className = "sort";
    button.textContent = th.textContent;
    button.title = "Sort by " + th.textContent;
    th.textContent = "";
    th.appendChild(button);
    button.addEventListener("click", sort);
  }

  // A heading's button sorts the rows by its column, again the other way:
  // numbers by their value (data-value), a cell of none last; text by its
  // words; ties in the order they stood.
  function sortable(table) {
    const heads = Array.from(table.tHead.rows[0].cells);
    heads.forEach((th, column) => {
      th.setAttribute("aria-sort", "none");
      sortButton(th, () => {
        const dir = th.getAttribute("aria-sort") === "ascending" ? "descending" : "ascending";
        for (const other of heads) other.setAttribute("aria-sort", "none");
        th.setAttribute("aria-sort", dir);
        const sign = dir === "ascending" ? 1 : -1;
        const body = table.tBodies[0];
        const rows = Array.from(body.rows, (row, index) => ({ row, index, cell: row.cells[column] }));
        const numeric = rows.some((r) => r.cell.dataset.value !== undefined);
        const value = (r) => (r.cell.dataset.value === undefined ? NaN : Number(r.cell.dataset.value));
        rows.sort((a, b) => {
          if (!numeric) return sign * a.cell.textContent.localeCompare(b.cell.textContent) || a.index - b.index;
          const x = value(a),
            y = value(b);
          if (Number.isNaN(x) || Number.isNaN(y)) return Number.isNaN(x) - Number.isNaN(y) || a.index - b.index;
          return sign * (x - y) || a.index - b.index;
        });
        for (const r of rows) body.appendChild(r.row);
      });
    });
  }
  for (const table of document.querySelectorAll("table.sortable")) sortable(table);

  const data = JSON.parse(document.getElementById("tfservo-data").textContent);
  const n = data.name.length;
  const numbers = (a) => Float64Array.from(a, (v) => (v === null ? NaN : v));
  const numeric = {
    frames: Float64Array.from(data.frames),
    err: numbers(data.err),
    margin: numbers(data.margin),
    scale: numbers(data.scale),
    wall: numbers(data.wall),
  };
  const columnNames = {
    frames: "frames",
    err: "final error (px)",
    margin: "min limit margin",
    scale: "task scale min",
    wall: "wall (s)",
  };
  const group = Int32Array.from(data.group);
  const statuses = Array.from(new Set(data.status)).sort();

  // The runs of each group in plan order: the s-th is its start s.
  const groupRuns = data.groups.map(() => []);
  for (let i = 0; i < n; i++) groupRuns[group[i]].push(i);

  function overrides(i) {
    const words = data.command[i];
    const out = [];
    for (let k = 1; k < words.length; k++)
      out.push(words[k] < 0 ? "experiment.name=" + data.name[i] : data.strings[words[k]]);
    return out;
  }
  function visibleOverrides(i) {
    return overrides(i)
      .filter((o) => !o.startsWith("experiment.name="))
      .join(" ");
  }
  // The overrides column: those that tell a run from the others of its
  // group (its start), the group's own in the cell's title.
  const shared = groupRuns.map((runs) => {
    if (!runs.length) return new Set();
    const common = new Set(data.command[runs[0]].slice(1));
    for (const i of runs) {
      const own = new Set(data.command[i].slice(1));
      for (const k of common) if (!own.has(k)) common.delete(k);
    }
    return common;
  });
  function ownOverrides(i) {
    const common = shared[group[i]];
    return data.command[i]
      .slice(1)
      .filter((k) => k >= 0 && !common.has(k))
      .map((k) => data.strings[k])
      .filter((o) => !o.startsWith("experiment.name="))
      .join(" ");
  }
  function sharedOverrides(g) {
    return Array.from(shared[g], (k) => data.strings[k]).join(" ");
  }
  // As tfservo's shellWord: plain when no shell treats a character of it
  // specially, else in single quotes; a string with a control character or
  // a byte that is not UTF-8 comes with its word (data.words: $'...').
  function shellWord(s) {
    if (/^[A-Za-z0-9_\-./=:,+@%]+$/.test(s)) return s;
    return "'" + s.replace(/'/g, "'\\''") + "'";
  }
  function rerunCommand(i) {
    const words = data.command[i];
    const quoted = (k, text) => data.words[k] ?? shellWord(text);
    let command = "tfservo-run " + quoted(words[0], data.strings[words[0]]);
    const texts = overrides(i);
    for (let k = 1; k < words.length; k++) command += " --set " + quoted(words[k], texts[k - 1]);
    return command;
  }

  const escapes = { "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" };
  const escaped = (s) => String(s).replace(/[&<>"']/g, (c) => escapes[c]);
  const fixed = (v, digits) => (Number.isNaN(v) ? "" : v.toFixed(digits));
  const path = (s) => encodeURIComponent(s);

  // Sort keys of the text columns, made on first use.
  const textKeys = {};
  function textKey(key) {
    if (!textKeys[key]) {
      if (key === "name") textKeys[key] = data.name;
      else if (key === "group") textKeys[key] = Array.from(group, (g) => data.groups[g].short);
      else if (key === "status") textKeys[key] = data.status;
      else if (key === "limits") textKeys[key] = data.limits;
      else if (key === "overrides") textKeys[key] = Array.from({ length: n }, (_, i) => visibleOverrides(i));
    }
    return textKeys[key];
  }
  // A search word matches a run when its name or one of its overrides
  // holds it: each distinct override is searched once, not once per run.
  let lowerNames = null,
    lowerStrings = null;
  function matcher(words) {
    if (!lowerNames) {
      lowerNames = data.name.map((s) => s.toLowerCase());
      lowerStrings = data.strings.map((s) => (s.startsWith("experiment.name=") ? "" : s.toLowerCase()));
    }
    const holds = words.map((w) => Uint8Array.from(lowerStrings, (s) => s.indexOf(w) >= 0));
    return (i) => {
      const command = data.command[i];
      for (let k = 0; k < words.length; k++) {
        if (lowerNames[i].indexOf(words[k]) >= 0) continue;
        let found = false;
        for (let j = 1; j < command.length && !found; j++) found = command[j] >= 0 && holds[k][command[j]] === 1;
        if (!found) return false;
      }
      return true;
    };
  }

  const defaults = {
    group: "",
    status: "",
    q: "",
    col: "",
    min: "",
    max: "",
    sort: "",
    dir: "asc",
    page: "1",
    size: "100",
    pair: "",
  };
  let state = Object.assign({}, defaults);
  let view = [];

  function isStateHash(hash) {
    return hash.indexOf("=") >= 0;
  }
  function readHash() {
    state = Object.assign({}, defaults);
    if (!isStateHash(location.hash)) return;
    const params = new URLSearchParams(location.hash.slice(1));
    for (const key of Object.keys(defaults)) if (params.has(key)) state[key] = params.get(key);
  }
  function writeHash() {
    const params = new URLSearchParams();
    for (const key of Object.keys(defaults)) if (state[key] !== defaults[key]) params.set(key, state[key]);
    const text = params.toString();
    history.replaceState(null, "", text ? "#" + text : location.pathname + location.search);
  }

  // The runs of a paired comparison's list: each start's run in both groups.
  function pairMask() {
    const m = /^(\d+)([ab])$/.exec(state.pair);
    if (!m || !data.pairs[+m[1]]) return null;
    const p = data.pairs[+m[1]];
    const mask = new Uint8Array(n);
    for (const s of m[2] === "a" ? p.a_only : p.b_only) {
      mask[groupRuns[p.a][s]] = 1;
      mask[groupRuns[p.b][s]] = 1;
    }
    return mask;
  }

  function pairNote() {
    const m = /^(\d+)([ab])$/.exec(state.pair);
    const p = m && data.pairs[+m[1]];
    if (!p) return "";
    const [solver, other] = m[2] === "a" ? [p.a, p.b] : [p.b, p.a];
    return ` (the starts ${data.groups[solver].short} solves and ${data.groups[other].short} does not, in both)`;
  }

  function filter() {
    const g = state.group === "" ? -1 : Number(state.group);
    const status = state.status;
    const words = state.q.toLowerCase().split(/\s+/).filter(Boolean);
    const matches = words.length ? matcher(words) : null;
    const column = numeric[state.col] || null;
    const low = state.min === "" ? -Infinity : Number(state.min);
    const high = state.max === "" ? Infinity : Number(state.max);
    const mask = pairMask();
    const out = [];
    for (let i = 0; i < n; i++) {
      if (g >= 0 && group[i] !== g) continue;
      if (status && data.status[i] !== status) continue;
      if (mask && !mask[i]) continue;
      if (column) {
        const v = column[i];
        if (!(v >= low && v <= high)) continue;
      }
      if (matches && !matches(i)) continue;
      out.push(i);
    }
    return out;
  }

  function sort(rows) {
    if (!state.sort) return rows;
    const sign = state.dir === "desc" ? -1 : 1;
    const column = numeric[state.sort];
    if (column)
      // Unknown values last, whichever the direction; ties in plan order.
      return rows.sort((a, b) => {
        const x = column[a],
          y = column[b];
        if (Number.isNaN(x) || Number.isNaN(y)) return Number.isNaN(x) - Number.isNaN(y) || a - b;
        return sign * (x - y) || a - b;
      });
    const key = textKey(state.sort);
    if (!key) return rows;
    return rows.sort((a, b) => (key[a] < key[b] ? -sign : key[a] > key[b] ? sign : a - b));
  }

  function runLinks(i) {
    if (!data.full) return "";
    const run = path(data.name[i]);
    let links =
      `<a href="${run}/summary.json">summary.json</a> <a href="${run}/trace.csv">trace.csv</a> ` +
      `<a href="${run}/effective.ini">effective.ini</a>`;
    if (data.files[i] & 1)
      links += " figures: " + data.figures.map((f) => `<a href="${run}/plots/${f}.png">${f}</a>`).join(" ");
    if (data.files[i] & 2) links += ` <a href="${run}/${run}.rawlog">rawlog</a>`;
    return `<p>${links}</p>`;
  }

  function row(i) {
    const name = escaped(data.name[i]);
    const g = data.groups[group[i]];
    const status = data.status[i] + (data.error[i] ? ": " + data.error[i] : "");
    return (
      `<tr data-run="${i}"><th scope="row">${data.full ? `<a href="${path(data.name[i])}/">${name}</a>` : name}</th>` +
      `<td title="${escaped(g.label)}">${escaped(g.short)}</td>` +
      `<td class="ovr" title="${escaped("and the group's " + sharedOverrides(group[i]))}">${escaped(ownOverrides(i))}</td>` +
      `<td>${escaped(status)}</td><td class="num">${data.frames[i]}</td>` +
      `<td class="num">${fixed(numeric.err[i], 3)}</td><td class="num">${fixed(numeric.margin[i], 4)}</td>` +
      `<td>${escaped(data.limits[i])}</td><td class="num">${fixed(numeric.scale[i], 4)}</td>` +
      `<td class="num">${fixed(numeric.wall[i], 3)}</td>` +
      `<td><details><summary>rerun</summary><div><code class="rerun">${escaped(rerunCommand(i))}</code>` +
      `<button type="button" class="copy" data-run="${i}">Copy</button>` +
      `<p>config hash <code>${data.hash[i]}</code></p>${runLinks(i)}</div></details></td></tr>`
    );
  }

  const body = document.querySelector("#runs-table tbody");
  const count = document.getElementById("runs-count");
  const $ = (id) => document.getElementById(id);

  function render() {
    const size = Math.max(1, Number(state.size) || 100);
    const pages = Math.max(1, Math.ceil(view.length / size));
    const page = Math.min(pages, Math.max(1, Math.floor(Number(state.page)) || 1));
    state.page = String(page);
    const from = (page - 1) * size,
      to = Math.min(view.length, from + size);
    const html = [];
    for (let k = from; k < to; k++) html.push(row(view[k]));
    body.innerHTML = html.join("");
    const filtered = view.length !== n;
    count.textContent =
      (filtered
        ? `${view.length.toLocaleString("en")} of ${n.toLocaleString("en")} runs match`
        : `${n.toLocaleString("en")} runs`) +
      pairNote() +
      (view.length ? `; rows ${from + 1} to ${to} shown.` : ".");
    $("p-page").value = page;
    $("p-page").max = pages;
    $("p-pages").textContent = `of ${pages}`;
    $("p-first").disabled = $("p-prev").disabled = page === 1;
    $("p-next").disabled = $("p-last").disabled = page === pages;
    for (const th of document.querySelectorAll("#runs-table th[data-key]"))
      th.setAttribute(
        "aria-sort",
        th.dataset.key === state.sort ? (state.dir === "desc" ? "descending" : "ascending") : "none"
      );
  }

  function showControls() {
    $("f-group").value = state.group;
    $("f-status").value = state.status;
    $("f-q").value = state.q;
    $("f-col").value = state.col;
    $("f-min").value = state.min;
    $("f-max").value = state.max;
    $("f-size").value = state.size;
  }

  // A new filter or order: the view again, from its first page.
  function update(changes, keepPage) {
    Object.assign(state, changes);
    if (!keepPage) state.page = "1";
    view = sort(filter());
    render();
    writeHash();
  }

  function setUp() {
    for (let k = 0; k < data.groups.length; k++) {
      const o = new Option(data.groups[k].short, String(k));
      o.title = data.groups[k].label;
      $("f-group").add(o);
    }
    for (const s of statuses) $("f-status").add(new Option(s, s));
    for (const [key, label] of Object.entries(columnNames)) $("f-col").add(new Option(label, key));
    for (const th of document.querySelectorAll("#runs-table th[data-key]"))
      sortButton(th, () => {
        const key = th.dataset.key;
        update({ sort: key, dir: state.sort === key && state.dir === "asc" ? "desc" : "asc" });
      });
    $("f-group").addEventListener("change", (e) => update({ group: e.target.value, pair: "" }));
    $("f-status").addEventListener("change", (e) => update({ status: e.target.value }));
    $("f-size").addEventListener("change", (e) => update({ size: e.target.value }));
    $("f-col").addEventListener("change", (e) => update({ col: e.target.value }));
    let timer = 0;
    const later = (changes) => {
      clearTimeout(timer);
      timer = setTimeout(() => update(changes), 120);
    };
    $("f-q").addEventListener("input", (e) => later({ q: e.target.value }));
    $("f-min").addEventListener("input", (e) => later({ min: e.target.value }));
    $("f-max").addEventListener("input", (e) => later({ max: e.target.value }));
    $("f-reset").addEventListener("click", () => {
      state = Object.assign({}, defaults);
      showControls();
      update({});
    });
    const page = (p) => update({ page: String(p) }, true);
    $("p-first").addEventListener("click", () => page(1));
    $("p-prev").addEventListener("click", () => page(Number(state.page) - 1));
    $("p-next").addEventListener("click", () => page(Number(state.page) + 1));
    $("p-last").addEventListener("click", () => page(Number.MAX_SAFE_INTEGER));
    $("p-page").addEventListener("change", (e) => page(e.target.value));
    body.addEventListener("click", (e) => {
      const button = e.target.closest("button.copy");
      if (!button) return;
      copy(rerunCommand(Number(button.dataset.run))).then(
        () => (button.textContent = "Copied"),
        () => (button.textContent = "Select the command to copy it")
      );
    });
    // A link of the page that carries a view (a paired list's) opens it;
    // the contents' anchors leave the view as it is.
    window.addEventListener("hashchange", () => {
      if (!isStateHash(location.hash)) return;
      readHash();
      showControls();
      update({}, true);
      document.getElementById("runs").scrollIntoView();
    });
    $("filters").hidden = false;
    $("pager").hidden = false;
  }

  function copy(text) {
    if (navigator.clipboard && window.isSecureContext) return navigator.clipboard.writeText(text);
    return new Promise((resolve, reject) => {
      const area = document.createElement("textarea");
      area.value = text;
      document.body.appendChild(area);
      area.select();
      const done = document.execCommand("copy");
      area.remove();
      (done ? resolve : reject)();
    });
  }

  setUp();
  readHash();
  showControls();
  view = sort(filter());
  render();
})();
