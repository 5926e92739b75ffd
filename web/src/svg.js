// An SVG file's outline as a vertex list, read by the browser's own SVG engine (no parser of
// ours): the markup goes into an offscreen <svg>, the largest closed shape is flattened with
// SVGGeometryElement.getTotalLength()/getPointAtLength(), its transforms applied, and y flipped
// (SVG's y runs down, the polygon's up). The `polygon` command then cleans the result.
const NS = "http://www.w3.org/2000/svg";

/** Flattening tolerance, as a fraction of the shape's bounding-box diagonal. */
export const SVG_TOLERANCE = 1e-3;

const SHAPES = "path, polygon, rect, circle, ellipse";
/** Containers whose shapes are templates, not drawn where they stand. */
const NOT_DRAWN = "defs, clipPath, mask, symbol, pattern, marker";

const NUMBER = /^[\s,]*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)/;

/**
 * The subpaths of a path's `d`, each a `d` of its own that draws the same points: a relative
 * moveto (`m`) is made absolute from where the previous subpath left the pen (its start, after
 * a `Z`, or its last point, which only the browser knows: such a subpath is dropped), and
 * the moveto's implicit linetos keep their meaning. `[{ d, closed }]`.
 */
function subpaths(d) {
  const parts = d.trim().split(/(?=[Mm])/).filter((p) => p.trim());
  const out = [];
  let start = null; // absolute start of the previous subpath
  let prevClosed = false;
  for (const part of parts) {
    const abs = part[0] === "M";
    let rest = part.slice(1);
    const nums = [];
    for (let k = 0; k < 2; k += 1) {
      const m = NUMBER.exec(rest);
      if (!m) break;
      nums.push(Number(m[1]));
      rest = rest.slice(m[0].length);
    }
    if (nums.length < 2) break; // a malformed moveto: the browser stops drawing here too
    const closed = /[Zz]\s*$/.test(part);
    let p0;
    if (abs || start === null) p0 = nums; // a path's first `m` is absolute
    else if (prevClosed) p0 = [start[0] + nums[0], start[1] + nums[1]];
    else p0 = null;
    if (p0) {
      // Numbers straight after a moveto's pair are linetos of the same kind.
      const implicit = NUMBER.test(rest) ? (abs ? "L" : "l") : "";
      out.push({ d: `M${p0[0]} ${p0[1]}${implicit}${rest}`, closed });
      start = p0;
    } else {
      start = null;
    }
    prevClosed = closed;
    if (!p0) break; // its successors' relative starts are unknown too
  }
  return out;
}

/** Whether point p is inside the vertex list (even-odd ray test). */
function inside(p, pts) {
  let c = false;
  for (let i = 0, j = pts.length - 1; i < pts.length; j = i, i += 1) {
    const [a, b] = [pts[i], pts[j]];
    if ((a[1] > p[1]) !== (b[1] > p[1]) && p[0] < ((b[0] - a[0]) * (p[1] - a[1])) / (b[1] - a[1]) + a[0]) c = !c;
  }
  return c;
}

/** |area| of a vertex list (shoelace). */
function area(pts) {
  let a = 0;
  for (let i = 0; i < pts.length; i += 1) {
    const [p, q] = [pts[i], pts[(i + 1) % pts.length]];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return Math.abs(a / 2);
}

function distToChord(p, a, b) {
  const [dx, dy] = [b[0] - a[0], b[1] - a[1]];
  const len = Math.hypot(dx, dy);
  if (len === 0) return Math.hypot(p[0] - a[0], p[1] - a[1]);
  return Math.abs((p[0] - a[0]) * dy - (p[1] - a[1]) * dx) / len;
}

/** Points of a closed geometry element along its length: 64 equal steps, each chord split in
 * two until the outline's point at mid-length is within `tol` of it (user units). */
function flatten(el, tol) {
  const total = el.getTotalLength();
  const at = (s) => {
    const p = el.getPointAtLength(s);
    return [p.x, p.y];
  };
  const out = [];
  const split = (s0, p0, s1, p1, depth) => {
    const sm = (s0 + s1) / 2;
    const pm = at(sm);
    if (depth < 16 && distToChord(pm, p0, p1) > tol) {
      split(s0, p0, sm, pm, depth + 1);
      split(sm, pm, s1, p1, depth + 1);
    } else {
      out.push(p0);
    }
  };
  const n = 64;
  let [s0, p0] = [0, at(0)];
  for (let k = 1; k <= n; k += 1) {
    const s1 = (total * k) / n;
    const p1 = at(s1);
    split(s0, p0, s1, p1, 0);
    [s0, p0] = [s1, p1];
  }
  return out;
}

/**
 * The vertices of a subpath `d` made only of straight commands (M, L, H, V, Z, absolute or
 * relative, implicit linetos after a moveto), in its own units; null when it has a curve or an
 * arc (then it is flattened). Its own vertices: not re-sampled, so no corner is cut.
 */
function straight(d) {
  const tokens = d.match(/[A-Za-z]|[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?/g) || [];
  if (tokens.some((t) => /^[A-Za-z]$/.test(t) && !/^[MmLlHhVvZz]$/.test(t))) return null;
  const pts = [];
  let [x, y] = [0, 0];
  let cmd = null;
  for (let i = 0; i < tokens.length; ) {
    if (/^[A-Za-z]$/.test(tokens[i])) {
      cmd = tokens[i];
      i += 1;
      if (cmd === "Z" || cmd === "z") break;
      continue;
    }
    if (!cmd) return null;
    const num = (k) => Number(tokens[i + k]);
    const rel = cmd === cmd.toLowerCase();
    switch (cmd.toUpperCase()) {
      case "M":
      case "L":
        if (i + 1 >= tokens.length) return null;
        [x, y] = rel ? [x + num(0), y + num(1)] : [num(0), num(1)];
        i += 2;
        if (cmd === "M") cmd = "L";
        else if (cmd === "m") cmd = "l";
        break;
      case "H":
        x = rel ? x + num(0) : num(0);
        i += 1;
        break;
      case "V":
        y = rel ? y + num(0) : num(0);
        i += 1;
        break;
      default:
        return null;
    }
    if (!Number.isFinite(x) || !Number.isFinite(y)) return null;
    pts.push([x, y]);
  }
  // A closing repeat of the first vertex is not a vertex of its own.
  if (pts.length > 1 && pts[0][0] === pts.at(-1)[0] && pts[0][1] === pts.at(-1)[1]) pts.pop();
  return pts.length >= 3 ? pts : null;
}

/** Twice the signed area of a vertex list (shoelace): its orientation. */
function signedArea(pts) {
  let a = 0;
  for (let i = 0; i < pts.length; i += 1) {
    const [p, q] = [pts[i], pts[(i + 1) % pts.length]];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return a;
}

/** The shape's own corners where it has them (polygon, rect without rounded corners). */
function corners(el) {
  const tag = el.localName;
  if (tag === "path") return straight(el.getAttribute("d") || "");
  if (tag === "polygon") return [...el.points].map((p) => [p.x, p.y]);
  if (tag === "rect" && !el.rx.baseVal.value && !el.ry.baseVal.value) {
    const [x, y, w, h] = ["x", "y", "width", "height"].map((k) => el[k].baseVal.value);
    return [[x, y], [x + w, y], [x + w, y + h], [x, y + h]];
  }
  return null;
}

/**
 * The outline of the largest closed shape of an SVG document (path — its largest closed
 * subpath, with the others inside it that its fill rule leaves empty as holes —, polygon,
 * rect, circle, ellipse), in the
 * root's user units (its viewBox) with the shapes' transforms applied and y flipped:
 * `{ polygon, shape, tolerance, shapes, holes }` (`polygon` is `{exterior, holes}` with holes). Curves are
 * flattened to `SVG_TOLERANCE` of the shape's bounding-box diagonal. Throws an Error saying
 * why when the file is not SVG or has no closed shape.
 */
export function polygonFromSvg(text) {
  const parsed = new DOMParser().parseFromString(text, "image/svg+xml");
  const root = parsed.documentElement;
  if (parsed.querySelector("parsererror") || root.localName !== "svg" || root.namespaceURI !== NS) {
    throw new Error("svg: not an SVG document (its root must be <svg> in the SVG namespace)");
  }
  // Offscreen but laid out (display: none would leave no geometry to measure).
  const host = document.createElementNS(NS, "svg");
  host.setAttribute("style", "position:fixed;left:-10000px;top:0;width:10px;height:10px;visibility:hidden");
  const svg = document.importNode(root, true);
  host.appendChild(svg);
  document.body.appendChild(host);
  try {
    const rootCTM = svg.getScreenCTM().inverse();
    let best = null;
    let count = 0;
    // One geometry element, flattened and mapped to the root's units with y flipped.
    const outline = (shape) => {
      // Shapes that are not rendered (in <defs>, <clipPath>, display: none) have no CTM.
      const ctm = shape.getScreenCTM();
      const box = ctm && shape.getBBox();
      const tol = ctm ? SVG_TOLERANCE * Math.hypot(box.width, box.height) : 0;
      if (!(tol > 0)) return null;
      const m = rootCTM.multiply(ctm);
      // Flattened in the shape's own units; its transform's largest scale bounds the error after.
      const local = corners(shape) ?? flatten(shape, tol);
      const pts = local.map(([x, y]) => {
        const p = new DOMPoint(x, y).matrixTransform(m);
        return [p.x, -p.y];
      });
      const scale = Math.max(Math.hypot(m.a, m.b), Math.hypot(m.c, m.d));
      return { pts, tolerance: tol * scale };
    };
    // A subpath of a path as an element of its own beside it (same transform).
    const sibling = (el, d) => {
      const shape = document.createElementNS(NS, "path");
      shape.setAttribute("d", d);
      if (el.getAttribute("transform")) shape.setAttribute("transform", el.getAttribute("transform"));
      el.parentNode.insertBefore(shape, el);
      return shape;
    };
    for (const el of svg.querySelectorAll(SHAPES)) {
      if (el.closest(NOT_DRAWN)) continue;
      let o;
      let holes = [];
      if (el.localName === "path") {
        // Every closed subpath; the largest is the outline (a glyph may list its counter
        // first), the others inside it are its holes where the fill rule leaves them empty:
        // always under evenodd, under nonzero when wound the other way (a renderer fills a
        // same-wound one). The others are not read; `polygon` checks the holes are disjoint.
        const rings = [];
        for (const sub of subpaths(el.getAttribute("d") || "")) {
          if (!sub.closed) continue;
          const shape = sibling(el, sub.d);
          const r = outline(shape);
          shape.remove();
          if (r && r.pts.length >= 3) rings.push(r);
        }
        if (!rings.length) continue;
        rings.sort((a, b) => area(b.pts) - area(a.pts));
        o = rings[0];
        const evenodd = getComputedStyle(el).fillRule === "evenodd";
        const turn = Math.sign(signedArea(o.pts));
        for (const h of rings.slice(1)) {
          const empty = evenodd || Math.sign(signedArea(h.pts)) !== turn;
          if (empty && inside(h.pts[0], o.pts)) holes.push(h.pts);
        }
      } else {
        o = outline(el);
      }
      if (!o) continue;
      count += 1;
      const a = area(o.pts) - holes.reduce((sum, h) => sum + area(h), 0);
      if (!best || a > best.area) {
        const polygon = holes.length ? { exterior: o.pts, holes } : o.pts;
        best = { polygon, area: a, shape: el.localName, tolerance: o.tolerance, holes: holes.length };
      }
    }
    if (!best) throw new Error("svg: no closed shape (path ending in Z, polygon, rect, circle or ellipse)");
    return { polygon: best.polygon, shape: best.shape, tolerance: best.tolerance, shapes: count, holes: best.holes };
  } finally {
    host.remove();
  }
}
