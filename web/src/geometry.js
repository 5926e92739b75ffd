// The boundary of the cleaned polygon as the `polygon` command answers it: contacts as
// (edge, t), their points and torques, the nearest boundary point and moves along the
// boundary by arc length. Display only: every number shown comes from grasp2d.run.
//
// A polygon with holes has several rings (the exterior, then each hole, as the core numbers
// its edges): a finger moves along its own ring and wraps round it, never jumps to another.

/** Edges of a `polygon` answer, with the torque of a unit normal force at each end, grouped
 * into rings: `{ edges, rings: [{ edges: [index…], start, perimeter }], vertices, holes }`. */
export function boundary(answer) {
  const com = answer.center_of_mass;
  const edges = answer.edges.map((e) => ({
    index: e.index,
    ring: e.ring ?? 0,
    from: e.from,
    to: e.to,
    alpha: e.alpha,
    normal: e.normal,
    length: e.length,
    tauStart: torque(e.from, com, e.alpha),
    tauEnd: torque(e.to, com, e.alpha),
  }));
  const rings = [];
  const starts = [];
  for (const e of edges) {
    if (!rings[e.ring]) rings[e.ring] = { edges: [], perimeter: 0 };
    const r = rings[e.ring];
    starts.push(r.perimeter); // arc length from the ring's first vertex
    r.edges.push(e.index);
    r.perimeter += e.length;
  }
  const ringVertices = rings.map((r) => r.edges.map((i) => edges[i].from));
  return {
    edges,
    com,
    starts,
    rings,
    perimeter: rings[0].perimeter,
    vertices: ringVertices[0],
    holes: ringVertices.slice(1),
  };
}

/** The `polygon` of a document for this boundary: the vertex list, or `{exterior, holes}`. */
export function polygonOf(b) {
  return b.holes.length ? { exterior: b.vertices, holes: b.holes } : b.vertices;
}

/** Torque of a unit force along direction alpha at p about c (the core's `torque`). */
export function torque(p, c, alpha) {
  return (p[0] - c[0]) * Math.sin(alpha) - (p[1] - c[1]) * Math.cos(alpha);
}

export function pointAt(edge, t) {
  return [edge.from[0] + t * (edge.to[0] - edge.from[0]), edge.from[1] + t * (edge.to[1] - edge.from[1])];
}

/** The t on `edge` whose contact has torque tau (off [0, 1] when outside the edge). */
export function tAtTau(edge, tau) {
  return (tau - edge.tauStart) / (edge.tauEnd - edge.tauStart);
}

/** The boundary point nearest to q, as { edge, t }. */
export function nearest(b, q) {
  let best = { edge: 0, t: 0, d: Infinity };
  for (const e of b.edges) {
    const dx = e.to[0] - e.from[0];
    const dy = e.to[1] - e.from[1];
    const len2 = dx * dx + dy * dy;
    let t = ((q[0] - e.from[0]) * dx + (q[1] - e.from[1]) * dy) / len2;
    t = Math.min(1, Math.max(0, t));
    const p = pointAt(e, t);
    const d = Math.hypot(p[0] - q[0], p[1] - q[1]);
    if (d < best.d) best = { edge: e.index, t, d };
  }
  return { edge: best.edge, t: best.t };
}

/** The contact `ds` further along its ring (arc length, either sign), wrapping round it. */
export function along(b, contact, ds) {
  const ring = b.rings[b.edges[contact.edge].ring];
  const P = ring.perimeter;
  let s = b.starts[contact.edge] + contact.t * b.edges[contact.edge].length + ds;
  s = ((s % P) + P) % P;
  let k = ring.edges.length - 1;
  while (k > 0 && b.starts[ring.edges[k]] > s) k -= 1;
  const i = ring.edges[k];
  const t = Math.min(1, Math.max(0, (s - b.starts[i]) / b.edges[i].length));
  return { edge: i, t };
}
