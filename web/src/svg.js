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

/** The first subpath of a path's `d` (up to its second moveto), and whether it is closed. */
function firstSubpath(d) {
  const s = d.trim();
  const second = s.slice(1).search(/[Mm]/);
  const first = second < 0 ? s : s.slice(0, second + 1);
  return { d: first, closed: /[Zz]\s*$/.test(first) };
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

/** The shape's own corners where it has them (polygon, rect without rounded corners). */
function corners(el) {
  const tag = el.localName;
  if (tag === "polygon") return [...el.points].map((p) => [p.x, p.y]);
  if (tag === "rect" && !el.rx.baseVal.value && !el.ry.baseVal.value) {
    const [x, y, w, h] = ["x", "y", "width", "height"].map((k) => el[k].baseVal.value);
    return [[x, y], [x + w, y], [x + w, y + h], [x, y + h]];
  }
  return null;
}

/**
 * The outline of the largest closed shape of an SVG document (path — its first subpath —,
 * polygon, rect, circle, ellipse), in the root's user units (its viewBox) with the shapes'
 * transforms applied and y flipped: `{ polygon, shape, tolerance, shapes }`. Curves are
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
    for (const el of svg.querySelectorAll(SHAPES)) {
      if (el.closest(NOT_DRAWN)) continue;
      let shape = el;
      if (el.localName === "path") {
        const sub = firstSubpath(el.getAttribute("d") || "");
        if (!sub.closed) continue;
        shape = document.createElementNS(NS, "path");
        shape.setAttribute("d", sub.d);
        if (el.getAttribute("transform")) shape.setAttribute("transform", el.getAttribute("transform"));
        el.parentNode.insertBefore(shape, el);
      }
      // Shapes that are not rendered (in <defs>, <clipPath>, display: none) have no CTM.
      const ctm = shape.getScreenCTM();
      const box = ctm && shape.getBBox();
      const tol = ctm ? SVG_TOLERANCE * Math.hypot(box.width, box.height) : 0;
      if (!(tol > 0)) {
        if (shape !== el) shape.remove();
        continue;
      }
      const m = rootCTM.multiply(ctm);
      // Flattened in the shape's own units; its transform's largest scale bounds the error after.
      const local = corners(shape) ?? flatten(shape, tol);
      const pts = local.map(([x, y]) => {
        const p = new DOMPoint(x, y).matrixTransform(m);
        return [p.x, -p.y];
      });
      if (shape !== el) shape.remove();
      count += 1;
      const a = area(pts);
      const scale = Math.max(Math.hypot(m.a, m.b), Math.hypot(m.c, m.d));
      if (!best || a > best.area) {
        best = { polygon: pts, area: a, shape: el.localName, tolerance: tol * scale };
      }
    }
    if (!best) throw new Error("svg: no closed shape (path ending in Z, polygon, rect, circle or ellipse)");
    return { polygon: best.polygon, shape: best.shape, tolerance: best.tolerance, shapes: count };
  } finally {
    host.remove();
  }
}
