// The playground: state, events and the panel. Every quantity of the papers shown is an
// answer of grasp2d.run (the CLI's JSON front end in WebAssembly); the page computes only
// where to draw.
import grasp2d from "./grasp2d.js";
import { boundary, nearest, along, polygonOf } from "./geometry.js";
import { ObjectView } from "./view.js";
import { drawChart } from "./chart.js";
import { runInWorker, warm } from "./background.js";

// The papers' octagon (crates/grasp2d/src/examples.rs, PAPER_VERTICES; centre of mass at the
// origin) with the README's geometric example: fingers on E0, E4, E6, the fourth on E5.
const OCTAGON = {
  polygon: [[-1.403, -0.352], [-1.402, 0.647], [-0.276, 0.975], [0.296, 2.247],
    [0.797, 1.447], [0.295, 0.148], [2.195, -1.154], [-0.604, -1.151]],
  center_of_mass: [0, 0],
  // The papers' torque scale (λ = 1), so the numbers are theirs; a loaded polygon gets the
  // documents' default, "auto" = 1/r_max, which does not depend on the unit of length.
  lambda: 1,
};
const DEFAULT_FINGERS = [{ edge: 0, t: 0.5 }, { edge: 4, t: 0.5 }, { edge: 6, t: 0.4 }];
const SAMPLES = 161;

const $ = (id) => document.getElementById(id);
const state = {
  polygonAnswer: null,
  b: null,
  fingers: DEFAULT_FINGERS.map((f) => ({ ...f })),
  fourthEdge: 5,
  mode: "frictionless",
  mu: 0.3,
  // Issue 23: the robust lower bound beside Q (friction mode): contact δ and μ ± h.
  delta: 0.05,
  muHalf: 0,
  answers: {},
  regionsKey: null,
  timings: [],
  busyTimings: [],
  lambda: "auto",
  sketch: null,
};
let view;
let job = null;

function call(command, doc) {
  return JSON.parse(grasp2d.run(command, JSON.stringify(doc)));
}

function polygonDoc() {
  return { polygon: polygonOf(state.b), center_of_mass: state.b.com, lambda: state.lambda };
}

function fmt(x, digits = 5) {
  if (x === null || x === undefined) return "—";
  if (x === Infinity) return "+∞";
  if (x === -Infinity) return "−∞";
  return Number(x).toPrecision(digits).replace(/^-/, "−");
}

function setStatus(text, isError = false) {
  const s = $("status");
  s.textContent = text;
  s.classList.toggle("error", isError);
}

/** Solve for the current state: the fourth finger (frictionless) or check + regions (friction). */
function solve() {
  const fingers = state.fingers.map(({ edge, t }) => ({ edge, t }));
  if (state.mode === "frictionless") {
    state.answers.fourth = call("fourth-finger", {
      ...polygonDoc(), fingers, fourth_edge: state.fourthEdge, samples: SAMPLES,
    });
  } else {
    state.answers.check = call("check", { ...polygonDoc(), mu: state.mu, contacts: fingers });
    const doc = JSON.stringify({ ...polygonDoc(), mu: state.mu, contacts: fingers });
    state.answers.robust = JSON.parse(grasp2d.robust(doc, state.delta, state.muHalf));
    const edges = fingers.map((f) => f.edge);
    const key = JSON.stringify([edges, state.mu]);
    if (key !== state.regionsKey) {
      state.answers.regions = call("regions", { ...polygonDoc(), mu: state.mu, edges });
      state.regionsKey = key;
    }
  }
}

function row(name, value, unit = "", title = "") {
  return `<tr${title ? ` title="${title}"` : ""}><th scope="row">${name}</th><td>${value}</td><td class="unit">${unit}</td></tr>`;
}

function drawNumbers() {
  const out = $("readout");
  const rows = [];
  const fingersText = state.fingers.map((f, i) => `${i + 1}: E${f.edge}, t = ${f.t.toFixed(3)}`).join("; ");
  let q = null;
  if (state.mode === "frictionless") {
    const a = state.answers.fourth;
    q = a.quality;
    rows.push(row("Q", fmt(a.quality), "× F", "Ferrari–Canny quality of the four fingers, finger 4 at its optimum"));
    rows.push(row("τ₄ optimal", fmt(a.tau_opt), "u"));
    rows.push(row("finger 4 at", a.t === null ? "—" : `E${a.fourth_edge}, t = ${fmt(a.t, 4)}`, ""));
    rows.push(row("case", a.feasible ? `${a.case}${a.degenerate ? " (degenerate)" : ""}` : "infeasible", "", "Proposition 3"));
    rows.push(row("R_fc4", a.fc_range ? `[${fmt(a.fc_range[0] ?? -Infinity)}, ${fmt(a.fc_range[1] ?? Infinity)}]` : "empty", "u", a.fc_range_type));
    rows.push(row("Q_f", fmt(a.q_f), "× F", "bound of the force subspace (eq. 12)"));
    for (const c of a.internal_bounds) rows.push(row(`C${c.fingers[0]}${c.fingers[1]}`, fmt(c.value), "× F", "internal bound (Definition 1)"));
    if (a.face_distances) rows.push(row("D₁, D₂, D₃", a.face_distances.map((d) => fmt(d, 4)).join(", "), "× F"));
    if (a.reason) rows.push(row("why", a.reason, ""));
    out.dataset.tauOpt = JSON.stringify(a.tau_opt);
    out.dataset.tOpt = JSON.stringify(a.t);
    delete out.dataset.forceClosure;
    for (const k of ["robustLower", "robustUpper", "delta", "muHalf"]) delete out.dataset[k];
  } else {
    const c = state.answers.check;
    const r = state.answers.regions;
    q = c.quality;
    rows.push(row("force closure", c.force_closure ? "yes" : "no", "", "exact decision (check)"));
    rows.push(row("Q", fmt(c.quality), "× F", "quality of the primitive wrenches of the three friction contacts"));
    rows.push(row("μ", state.mu.toFixed(2), ""));
    const rb = state.answers.robust;
    rows.push(row("robust Q ≥", fmt(rb.quality_lower), "× F",
      `proved: every grasp with each contact within δ = ${state.delta} u along the boundary` +
      `${state.muHalf > 0 ? ` and μ in [${Math.max(0, state.mu - state.muHalf).toFixed(2)}, ${(state.mu + state.muHalf).toFixed(2)}]` : ""} has at least this Q`));
    rows.push(row("worst found", `${fmt(rb.quality_upper)}${rb.certified ? " (certified)" : ""}`, "× F", "Q of the worst grasp of the set found"));
    out.dataset.robustLower = JSON.stringify(rb.quality_lower);
    out.dataset.robustUpper = JSON.stringify(rb.quality_upper);
    out.dataset.delta = String(state.delta);
    out.dataset.muHalf = String(state.muHalf);
    if (r && r.best) {
      rows.push(row("best grasp", r.best.grasp.join(" "), "", "primitive wrenches: r/l = right/left edge of a friction cone"));
      rows.push(row("shortest region", fmt(r.best.min_length), "u", "the best grasp's shortest independent region, as τ length"));
      r.best.regions.forEach((reg, k) => rows.push(row(`region ${k + 1}`, `[${fmt(reg[0])}, ${fmt(reg[1])}]`, "u")));
      rows.push(row("grasps", String(r.grasps.length), "", "non-redundant force-closure grasps"));
    } else if (r) {
      rows.push(row("regions", r.reason || "none", ""));
    }
    out.dataset.forceClosure = String(c.force_closure);
    delete out.dataset.tauOpt;
    delete out.dataset.tOpt;
  }
  const used = state.mode === "frictionless" ? state.answers.fourth.lambda : state.answers.check.lambda;
  rows.push(row("λ", `${fmt(used)}${state.lambda === "auto" ? " (auto: 1/r_max)" : ""}`, "1/u", "torque scale of the wrenches"));
  rows.push(row("fingers", fingersText, ""));
  $("numbers").innerHTML = rows.join("");
  out.dataset.mode = state.mode;
  out.dataset.q = JSON.stringify(q);
  out.dataset.fingers = JSON.stringify(state.fingers);
  out.dataset.fourthEdge = String(state.fourthEdge);
  out.dataset.mu = String(state.mu);
  out.dataset.lambda = JSON.stringify(state.lambda);
}

function redraw() {
  state.fingers.forEach((f, i) => view.placeFinger(i, f));
  view.drawLayer(state, state.answers);
  drawChart($("chart"), state.mode === "frictionless" ? state.answers.fourth : null);
  $("chart-box").hidden = state.mode !== "frictionless";
  drawNumbers();
}

function update() {
  try {
    solve();
    redraw();
    setStatus("");
  } catch (e) {
    setStatus(e.message, true);
  }
}

/** One drag or key event: solve + redraw, timed with performance.now(). */
function moveFinger(i, contact) {
  const t0 = performance.now();
  state.fingers[i] = contact;
  update();
  const ms = performance.now() - t0;
  const out = $("readout");
  const stats = (list, prefix) => {
    list.push(ms);
    const sorted = [...list].sort((a, b) => a - b);
    const median = sorted[Math.floor(sorted.length / 2)];
    const max = sorted[sorted.length - 1];
    out.dataset[`${prefix}Count`] = String(sorted.length);
    out.dataset[`${prefix}MedianMs`] = median.toFixed(3);
    out.dataset[`${prefix}MaxMs`] = max.toFixed(3);
    return `median ${median.toFixed(2)} ms, max ${max.toFixed(2)} ms over ${sorted.length}`;
  };
  const all = stats(state.timings, "event");
  // The events during a synthesis in the worker, apart (reset when one starts).
  const busy = job ? `; during synthesis: ${stats(state.busyTimings, "busyEvent")}` : "";
  $("timing").textContent = `event (solve + redraw): ${ms.toFixed(2)} ms; ${all}${busy}`;
  out.dataset.eventMs = ms.toFixed(3);
}

function fillEdgeSelect() {
  const sel = $("fourth-edge");
  sel.innerHTML = state.b.edges.map((e) => `<option value="${e.index}">E${e.index}</option>`).join("");
  sel.value = String(state.fourthEdge);
}

/** A new polygon: the `polygon` command cleans it and numbers its edges. */
function loadPolygon(doc, fingers = null, fourthEdge = null) {
  const { lambda = "auto", ...polygon } = doc;
  const answer = call("polygon", polygon);
  if (state.sketch) stopDrawing(); // its vertices were in the old view's coordinates
  state.lambda = lambda;
  state.polygonAnswer = answer;
  state.b = boundary(answer);
  const n = state.b.edges.length;
  state.fingers = fingers || [0, Math.floor(n / 3), Math.floor((2 * n) / 3)].map((edge) => ({ edge, t: 0.5 }));
  const used = new Set(state.fingers.map((f) => f.edge));
  state.fourthEdge = fourthEdge ?? [...Array(n).keys()].find((e) => !used.has(e)) ?? 0;
  state.regionsKey = null;
  // An SVG file's coordinates run down the page, as it draws them (source.units).
  view.setBoundary(state.b, answer.source?.format === "svg");
  fillEdgeSelect();
  const out = $("readout");
  out.dataset.polygon = JSON.stringify({ polygon: polygonOf(state.b), center_of_mass: state.b.com });
  out.dataset.holes = String(state.b.holes.length);
  out.dataset.source = JSON.stringify(answer.source ?? null);
  out.dataset.area = String(answer.area);
  update();
}

/** Pasted or dropped text: a JSON polygon (vertex array or a document with `polygon`) or WKT. */
function polygonFromText(text) {
  const s = text.trim();
  if (s.startsWith("{")) {
    const doc = JSON.parse(s);
    const out = { polygon: doc.polygon ?? doc };
    if (doc.center_of_mass) out.center_of_mass = doc.center_of_mass;
    return out;
  }
  if (s.startsWith("[")) return { polygon: JSON.parse(s) };
  return { polygon: s };
}

function holesText() {
  const n = state.b.holes.length;
  return n ? ` (${n} hole${n > 1 ? "s" : ""}: edges E${state.b.rings[1].edges[0]}… are on ${n > 1 ? "them" : "it"})` : "";
}

function tryLoad(text) {
  try {
    loadPolygon(polygonFromText(text));
    setStatus(`loaded a polygon of ${state.b.edges.length} edges${holesText()}`);
  } catch (e) {
    setStatus(e instanceof SyntaxError ? `not JSON: ${e.message}` : e.message, true);
  }
}

/** A dropped or chosen file: SVG (by name, type or content), else JSON or WKT text. */
async function loadFile(file) {
  const text = await file.text();
  const isSvg = /\.svg$/i.test(file.name) || file.type === "image/svg+xml" || /^\s*(<\?xml|<svg|<!--)/.test(text);
  if (!isSvg) {
    tryLoad(text);
    return;
  }
  try {
    // The CLI's reader in WebAssembly: the filled area as resvg draws it, in the file's user
    // units (y down, so the view draws it y down too), the same polygon as `grasp2d polygon`.
    const form = JSON.parse(grasp2d.svgPolygon(text, file.name));
    loadPolygon({ polygon: form });
    const s = form.source;
    const parts = s.parts > 1 ? `the largest of ${s.parts} filled parts` : "the filled area";
    const warned = s.warnings.length ? `; ${s.warnings.join(" ")}` : "";
    setStatus(`${file.name}: ${parts}, curves within ${fmt(s.tolerance, 2)} u, in its user units (y down): ` +
      `${state.b.edges.length} edges${holesText()}${warned}`);
  } catch (e) {
    setStatus(e.message, true);
  }
}

function setMode(mode) {
  state.mode = mode;
  $(`mode-${mode}`).checked = true;
  document.body.dataset.mode = mode;
}

/** Apply synthesize's answer: the fingers at its contacts (and the fourth finger's edge). */
function applySynthesis(a, doc, ms) {
  const friction = doc.fingers === 3;
  const out = $("readout");
  if (!a.contacts || a.contacts.length !== (friction ? 3 : 4)) {
    setStatus(`synthesize: ${a.reason || "no grasp"} (${ms.toFixed(0)} ms)`);
    return;
  }
  if (friction) {
    setMode("friction");
    state.mu = doc.mu;
    $("mu").value = String(doc.mu);
    $("mu-value").textContent = doc.mu.toFixed(2);
  } else {
    setMode("frictionless");
  }
  state.fingers = a.contacts.slice(0, 3).map((c) => ({ edge: c.edge, t: c.t }));
  if (!friction) {
    state.fourthEdge = a.contacts[3].edge;
    $("fourth-edge").value = String(state.fourthEdge);
  }
  update();
  setStatus(`synthesize${friction ? ` (3 fingers, μ = ${doc.mu.toFixed(2)})` : ""}: Q = ${fmt(a.quality)} × F ` +
    `(bound ${fmt(a.upper_bound)}, ${a.certified ? "certified" : "not certified"}, gap ${fmt(a.gap, 2)}) ` +
    `in ${ms.toFixed(0)} ms`);
  out.dataset.synthesizedQ = String(a.quality);
  out.dataset.synthesizedContacts = JSON.stringify(a.contacts.map(({ edge, t }) => ({ edge, t })));
}

/** Synthesize in the worker (the page stays live): four frictionless fingers, or three with
 * friction μ in friction mode; the elapsed time ticks in the status line; Cancel terminates it. */
function synthesize() {
  if (job) return;
  const friction = state.mode === "friction";
  const limit = Number($("time-limit").value);
  const doc = { ...polygonDoc(), time_limit: limit > 0 ? limit : 30 };
  if (friction) Object.assign(doc, { fingers: 3, mu: state.mu });
  const out = $("readout");
  delete out.dataset.synthesizedQ;
  delete out.dataset.synthesizedContacts;
  out.dataset.synthesizing = "true";
  state.busyTimings = [];
  const t0 = performance.now();
  const b = state.b;
  job = runInWorker("synthesize", JSON.stringify(doc));
  $("synthesize").disabled = true;
  $("cancel").hidden = false;
  const label = friction ? `synthesizing (3 fingers, μ = ${state.mu.toFixed(2)})` : "synthesizing (4 frictionless fingers)";
  const elapsed = () => ((performance.now() - t0) / 1000).toFixed(1);
  const tick = () => setStatus(`${label}… ${elapsed()} s (the page stays live; Cancel stops it)`);
  tick();
  const timer = setInterval(tick, 100);
  job.answer.then(
    (text) => {
      if (state.b !== b) setStatus("synthesize: the polygon changed meanwhile; its answer is dropped");
      else applySynthesis(JSON.parse(text), doc, performance.now() - t0);
    },
    (e) => setStatus(e.cancelled ? `synthesize cancelled after ${elapsed()} s` : e.message, !e.cancelled),
  ).finally(() => {
    clearInterval(timer);
    job = null;
    delete out.dataset.synthesizing;
    $("synthesize").disabled = false;
    $("cancel").hidden = true;
  });
}

/** Draw mode: clicks add vertices, double-click or Enter closes, Escape cancels. */
function startDrawing() {
  state.sketch = [];
  document.body.classList.add("drawing");
  $("draw").setAttribute("aria-pressed", "true");
  setStatus("Draw: click to add vertices; double-click, Enter or a click on the first vertex closes the polygon, Escape cancels");
}

function stopDrawing() {
  state.sketch = null;
  view.drawSketch([]);
  document.body.classList.remove("drawing");
  $("draw").setAttribute("aria-pressed", "false");
}

function finishDrawing() {
  // Drawn over an SVG file (y down), the new polygon is y up, as every polygon without a file.
  const points = state.sketch.map((p) => view.toWorld(p)).map(([x, y]) => (view.yDown ? [x, -y] : [x, y]));
  stopDrawing();
  if (points.length < 3) {
    setStatus(`draw: a polygon needs at least 3 vertices (${points.length} clicked)`, true);
    return;
  }
  try {
    loadPolygon({ polygon: points });
    setStatus(`drew a polygon of ${state.b.edges.length} edges`);
  } catch (e) {
    setStatus(e.message, true);
  }
}

/** Friction: each finger to the middle of its independent region (best grasp): force closure
 * follows for any contacts inside the regions (paper 001). */
function intoRegions() {
  const best = state.answers.regions && state.answers.regions.best;
  if (!best) {
    setStatus("no independent regions on these edges", true);
    return;
  }
  state.fingers = state.fingers.map((f, k) => ({ edge: f.edge, t: (best.t[k][0] + best.t[k][1]) / 2 }));
  update();
}

function wire() {
  const svg = $("view");
  const fingers = view.makeFingers(3);
  fingers.forEach((g, i) => {
    g.addEventListener("pointerdown", (ev) => {
      ev.preventDefault();
      g.setPointerCapture(ev.pointerId);
      g.focus();
      g.classList.add("dragging");
    });
    g.addEventListener("pointermove", (ev) => {
      if (!g.hasPointerCapture(ev.pointerId)) return;
      const pt = new DOMPoint(ev.clientX, ev.clientY).matrixTransform(svg.getScreenCTM().inverse());
      moveFinger(i, nearest(state.b, view.toWorld([pt.x, pt.y])));
    });
    const end = (ev) => {
      if (g.hasPointerCapture(ev.pointerId)) g.releasePointerCapture(ev.pointerId);
      g.classList.remove("dragging");
    };
    g.addEventListener("pointerup", end);
    g.addEventListener("pointercancel", end);
    g.addEventListener("keydown", (ev) => {
      const step = (ev.shiftKey ? 0.001 : 0.01) * state.b.perimeter;
      const dir = { ArrowRight: 1, ArrowUp: 1, ArrowLeft: -1, ArrowDown: -1 }[ev.key];
      if (!dir) return;
      ev.preventDefault();
      moveFinger(i, along(state.b, state.fingers[i], dir * step));
    });
  });
  $("fourth-edge").addEventListener("change", (ev) => {
    state.fourthEdge = Number(ev.target.value);
    update();
  });
  for (const id of ["mode-frictionless", "mode-friction"]) {
    $(id).addEventListener("change", (ev) => {
      setMode(ev.target.value);
      update();
    });
  }
  $("mu").addEventListener("input", (ev) => {
    state.mu = Number(ev.target.value);
    $("mu-value").textContent = state.mu.toFixed(2);
    update();
  });
  $("delta").addEventListener("input", (ev) => {
    state.delta = Number(ev.target.value);
    $("delta-value").textContent = state.delta.toFixed(3);
    update();
  });
  $("mu-half").addEventListener("input", (ev) => {
    state.muHalf = Number(ev.target.value);
    $("mu-half-value").textContent = state.muHalf.toFixed(2);
    update();
  });
  $("synthesize").addEventListener("click", synthesize);
  $("cancel").addEventListener("click", () => job && job.cancel());
  $("draw").addEventListener("click", () => (state.sketch ? stopDrawing() : startDrawing()));
  svg.addEventListener("click", (ev) => {
    if (!state.sketch) return;
    const p = new DOMPoint(ev.clientX, ev.clientY).matrixTransform(svg.getScreenCTM().inverse());
    const [first, last] = [state.sketch[0], state.sketch[state.sketch.length - 1]];
    // The second click of a double-click adds nothing; a click on the first vertex closes
    // (for touch, where there is no double-click or Enter).
    if (last && Math.hypot(p.x - last[0], p.y - last[1]) < 3) return;
    if (state.sketch.length >= 3 && Math.hypot(p.x - first[0], p.y - first[1]) < 8) {
      finishDrawing();
      return;
    }
    state.sketch.push([p.x, p.y]);
    view.drawSketch(state.sketch);
  });
  svg.addEventListener("dblclick", (ev) => {
    if (!state.sketch) return;
    ev.preventDefault();
    finishDrawing();
  });
  document.addEventListener("keydown", (ev) => {
    if (!state.sketch) return;
    if (ev.key === "Enter") {
      ev.preventDefault();
      finishDrawing();
    } else if (ev.key === "Escape") {
      stopDrawing();
      setStatus("draw: cancelled");
    }
  });
  $("file").addEventListener("change", (ev) => {
    const file = ev.target.files[0];
    if (file) loadFile(file).finally(() => ($("file").value = ""));
  });
  $("into-regions").addEventListener("click", intoRegions);
  $("load").addEventListener("click", () => tryLoad($("polygon-text").value));
  $("reset").addEventListener("click", () => {
    loadPolygon(OCTAGON, DEFAULT_FINGERS.map((f) => ({ ...f })), 5);
    setStatus("the papers' octagon");
  });
  const drop = $("object-pane");
  drop.addEventListener("dragover", (ev) => {
    ev.preventDefault();
    drop.classList.add("drop");
  });
  drop.addEventListener("dragleave", () => drop.classList.remove("drop"));
  drop.addEventListener("drop", async (ev) => {
    ev.preventDefault();
    drop.classList.remove("drop");
    const file = ev.dataTransfer.files[0];
    if (file) await loadFile(file);
  });
}

async function main() {
  view = new ObjectView($("view"));
  try {
    await grasp2d.ready;
  } catch (e) {
    setStatus(`the WebAssembly module did not load: ${e.message}`, true);
    throw e;
  }
  wire();
  document.body.dataset.mode = state.mode;
  loadPolygon(OCTAGON, state.fingers, state.fourthEdge);
  $("version").textContent = `grasp2d ${grasp2d.version()} · WebAssembly ready in ${grasp2d.loadMs.toFixed(0)} ms`;
  warm();
  document.body.dataset.ready = "true";
}

main();
