// The boundary of the cleaned polygon as the `polygon` command answers it: contacts as
// (edge, t), their points and torques, the nearest boundary point and moves along the
// boundary by arc length. Display only: every number shown comes from grasp2d.run.

/** Edges of a `polygon` answer, with the torque of a unit normal force at each end. */
export function boundary(answer) {
  const com = answer.center_of_mass;
  const edges = answer.edges.map((e) => ({
    index: e.index,
    from: e.from,
    to: e.to,
    alpha: e.alpha,
    normal: e.normal,
    length: e.length,
    tauStart: torque(e.from, com, e.alpha),
    tauEnd: torque(e.to, com, e.alpha),
  }));
  const starts = [];
  let s = 0;
  for (const e of edges) {
    starts.push(s);
    s += e.length;
  }
  return { edges, com, starts, perimeter: s, vertices: edges.map((e) => e.from) };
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

/** The contact `ds` further along the boundary (arc length, either sign), wrapping round. */
export function along(b, contact, ds) {
  const P = b.perimeter;
  let s = b.starts[contact.edge] + contact.t * b.edges[contact.edge].length + ds;
  s = ((s % P) + P) % P;
  let i = b.edges.length - 1;
  while (i > 0 && b.starts[i] > s) i -= 1;
  const t = Math.min(1, Math.max(0, (s - b.starts[i]) / b.edges[i].length));
  return { edge: i, t };
}
