// The object view: the polygon, its numbered edges, the three fingers (persistent SVG
// groups, so focus and pointer capture survive a redraw), and a layer redrawn on every
// update: the fourth finger, R_fc4 on its edge, friction cones, independent regions.
import { pointAt, tAtTau } from "./geometry.js";

const NS = "http://www.w3.org/2000/svg";
export const SIZE = 600;
const MARGIN = 50;
export const FINGER_COLORS = ["#1f77b4", "#e07b00", "#7b3fa0"];
export const FOURTH_COLOR = "#c8102e";

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (parent) parent.appendChild(e);
  return e;
}

const f3 = (x) => x.toFixed(2);

export class ObjectView {
  constructor(svg) {
    this.svg = svg;
    svg.setAttribute("viewBox", `0 0 ${SIZE} ${SIZE}`);
    this.base = el("g", { class: "base" }, svg);
    this.layer = el("g", { class: "layer" }, svg);
    this.fingerLayer = el("g", { class: "fingers" }, svg);
    this.sketchLayer = el("g", { class: "sketch" }, svg);
    this.fingers = [];
  }

  /** Fit the view to a new boundary and draw what does not move; `yDown`: its y runs down
   * the screen (an SVG file's user units), else up. */
  setBoundary(b, yDown = false) {
    this.b = b;
    this.yDown = yDown;
    const xs = b.vertices.map((v) => v[0]);
    const ys = b.vertices.map((v) => v[1]);
    const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
    const s = Math.min((SIZE - 2 * MARGIN) / (x1 - x0 || 1), (SIZE - 2 * MARGIN) / (y1 - y0 || 1));
    const ox = (SIZE - s * (x1 - x0)) / 2;
    const oy = (SIZE - s * (y1 - y0)) / 2;
    this.scale = s;
    this.toScreen = yDown ? (p) => [ox + (p[0] - x0) * s, oy + (p[1] - y0) * s]
      : (p) => [ox + (p[0] - x0) * s, SIZE - oy - (p[1] - y0) * s];
    this.toWorld = yDown ? (q) => [x0 + (q[0] - ox) / s, y0 + (q[1] - oy) / s]
      : (q) => [x0 + (q[0] - ox) / s, y0 + (SIZE - oy - q[1]) / s];
    /** A direction (a normal) on the screen. */
    this.dir = (n) => [n[0], yDown ? n[1] : -n[1]];
    this.base.replaceChildren();
    // Every ring in one path, filled even-odd: the holes stay blank.
    const ring = (vs) => `M${vs.map((v) => this.toScreen(v).map(f3).join(",")).join("L")}Z`;
    el("path", { d: [b.vertices, ...b.holes].map(ring).join(""), class: "object", "fill-rule": "evenodd" }, this.base);
    for (const e of b.edges) {
      const m = this.toScreen(pointAt(e, 0.5));
      // Inside the object, along the inward normal (screen y points down): outside are the
      // fingers' force arrows.
      const lx = m[0] + 24 * e.normal[0];
      const ly = m[1] + 24 * this.dir(e.normal)[1];
      const t = el("text", { x: f3(lx), y: f3(ly), class: "edge-label" }, this.base);
      t.textContent = `E${e.index}`;
    }
    const c = this.toScreen(b.com);
    el("path", { d: `M${f3(c[0] - 7)},${f3(c[1])}h14M${f3(c[0])},${f3(c[1] - 7)}v14`, class: "com" }, this.base);
  }

  /** The persistent finger groups (created once; `onKey` and `onDown` are wired by the app). */
  makeFingers(n) {
    for (let i = 0; i < n; i += 1) {
      const g = el("g", {
        class: "finger",
        tabindex: 0,
        role: "slider",
        "data-finger": i + 1,
        "aria-label": `finger ${i + 1}: arrow keys move it along the boundary (Shift: finely)`,
      }, this.fingerLayer);
      el("line", { class: "force", stroke: FINGER_COLORS[i] }, g);
      el("circle", { r: 11, fill: FINGER_COLORS[i], class: "knob" }, g);
      const label = el("text", { class: "finger-label", "text-anchor": "middle", dy: "0.35em" }, g);
      label.textContent = String(i + 1);
      this.fingers.push(g);
    }
    return this.fingers;
  }

  /** Put finger i at its contact; the arrow is its force, along the inward normal. */
  placeFinger(i, contact) {
    const e = this.b.edges[contact.edge];
    const p = this.toScreen(pointAt(e, contact.t));
    const g = this.fingers[i];
    g.setAttribute("transform", `translate(${f3(p[0])},${f3(p[1])})`);
    const line = g.querySelector("line");
    line.setAttribute("x1", f3(-40 * e.normal[0]));
    line.setAttribute("y1", f3(-40 * this.dir(e.normal)[1]));
    line.setAttribute("x2", "0");
    line.setAttribute("y2", "0");
    g.setAttribute("aria-valuetext", `edge ${contact.edge}, t = ${contact.t.toFixed(3)}`);
  }

  /** Draw mode: the vertices clicked so far (screen coordinates of the view) and the edge
   * that would close them. */
  drawSketch(points) {
    const L = this.sketchLayer;
    L.replaceChildren();
    if (!points.length) return;
    const pts = points.map((p) => p.map(f3).join(",")).join(" ");
    el("polyline", { points: pts, class: "sketch-line" }, L);
    if (points.length > 2) {
      const [a, b] = [points[points.length - 1], points[0]];
      el("line", { x1: f3(a[0]), y1: f3(a[1]), x2: f3(b[0]), y2: f3(b[1]), class: "sketch-close" }, L);
    }
    for (const p of points) el("circle", { cx: f3(p[0]), cy: f3(p[1]), r: 4, class: "sketch-vertex" }, L);
  }

  /** Redraw the changing layer from the state and the answers. */
  drawLayer(state, answers) {
    const L = this.layer;
    L.replaceChildren();
    const b = this.b;
    const seg = (e, ta, tb, cls, extra = {}) => {
      const [a, c] = [this.toScreen(pointAt(e, ta)), this.toScreen(pointAt(e, tb))];
      return el("line", { x1: f3(a[0]), y1: f3(a[1]), x2: f3(c[0]), y2: f3(c[1]), class: cls, ...extra }, L);
    };
    if (state.mode === "frictionless") {
      const e4 = b.edges[state.fourthEdge];
      seg(e4, 0, 1, "fourth-edge");
      const ff = answers.fourth;
      if (ff && ff.fc_range) {
        // R_fc4 (in τ) as t on the fourth edge, clipped to it.
        const lo = ff.fc_range[0] ?? -Infinity;
        const hi = ff.fc_range[1] ?? Infinity;
        const ts = [tAtTau(e4, lo), tAtTau(e4, hi)].map((t) => (Number.isFinite(t) ? t : Math.sign(t) * 1e9));
        const [ta, tb] = [Math.max(0, Math.min(...ts)), Math.min(1, Math.max(...ts))];
        if (ta < tb) seg(e4, ta, tb, "fc-range");
      }
      if (ff && ff.point) {
        const p = this.toScreen(ff.point);
        const g = el("g", { class: "fourth", transform: `translate(${f3(p[0])},${f3(p[1])})` }, L);
        el("line", { x1: f3(-40 * e4.normal[0]), y1: f3(-40 * this.dir(e4.normal)[1]), x2: 0, y2: 0, class: "force", stroke: FOURTH_COLOR }, g);
        el("rect", { x: -9, y: -9, width: 18, height: 18, fill: FOURTH_COLOR, transform: "rotate(45)" }, g);
        const t = el("text", { class: "finger-label", "text-anchor": "middle", dy: "0.35em" }, g);
        t.textContent = "4";
      }
    } else {
      const reg = answers.regions && answers.regions.best;
      if (reg) {
        reg.t.forEach((pair, k) => {
          const e = b.edges[state.fingers[k].edge];
          seg(e, Math.min(...pair), Math.max(...pair), "region", { stroke: FINGER_COLORS[k] });
        });
      }
      // Friction cones: the two edges of each cone, half-angle atan(μ) about the inward normal.
      const half = Math.atan(state.mu);
      const R = 70;
      state.fingers.forEach((c, k) => {
        const e = b.edges[c.edge];
        const p = this.toScreen(pointAt(e, c.t));
        const a = Math.atan2(this.dir(e.normal)[1], e.normal[0]); // screen angle of the inward normal
        const u = [Math.cos(a - half), Math.sin(a - half)];
        const v = [Math.cos(a + half), Math.sin(a + half)];
        const d = `M${f3(p[0])},${f3(p[1])}L${f3(p[0] + R * u[0])},${f3(p[1] + R * u[1])}` +
          `L${f3(p[0] + R * v[0])},${f3(p[1] + R * v[1])}Z`;
        el("path", { d, class: "cone", fill: FINGER_COLORS[k], stroke: FINGER_COLORS[k] }, L);
      });
    }
  }
}
