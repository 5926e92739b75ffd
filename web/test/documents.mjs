// The documents the browser test sends through grasp2d.run and the native CLI: every command,
// wrench-level and on a polygon, with their options, and bad input of each kind.
export const OCTAGON = [[-1.403, -0.352], [-1.402, 0.647], [-0.276, 0.975], [0.296, 2.247],
  [0.797, 1.447], [0.295, 0.148], [2.195, -1.154], [-0.604, -1.151]];
const P = { polygon: OCTAGON, center_of_mass: [0, 0] };

const CASE3 = {
  fingers: [{ alpha: 0.0, tau: 0.2 }, { alpha: 2.774, tau: 1.0 }, { alpha: 1.5708, tau: 0.4 }],
  fourth: { alpha: 4.112, tau_min: -2.463, tau_max: -0.16 },
};

export const GOOD = [
  ["fourth-finger", CASE3],
  ["fourth-finger", { ...CASE3, samples: 50, lambda: 0.8, margin: 0.01 }],
  ["fourth-finger", [CASE3, { ...CASE3, fourth: { alpha: 0.785, tau_min: -0.743, tau_max: 0.387 } }]],
  ["fourth-finger", { ...P, fingers: [{ edge: 0, t: 0.5 }, { edge: 4, t: 0.5 }, { edge: 6, t: 0.4 }], fourth_edge: 5, samples: 161 }],
  ["fourth-finger", { polygon: "POLYGON ((0 0, 4 0, 4 1, 1 1, 1 3, 0 3, 0 0))", fingers: [{ point: [0, 1.5] }, { point: [2, 0] }, { point: [2.5, 1] }], fourth_edge: 4 }],
  ["regions", { mu: 0.3, contacts: [
    { theta: 1.570, tau_min: -0.603, tau_max: 2.196, tau_t: 0.331 },
    { theta: 4.112, tau_min: -2.463, tau_max: -0.160, tau_t: 0.083 },
    { theta: 4.957, tau_min: 0.032, tau_max: 1.204, tau_t: 0.278 }] }],
  ["regions", { ...P, mu: 0.3, edges: [0, 4, 6] }],
  ["check", { contacts: [{ theta: 0.0, tau: 0.2 }, { theta: 2.774, tau: 1.0 }, { theta: 1.5708, tau: 0.4 }, { theta: 4.112, tau: -0.9384 }] }],
  ["check", { ...P, mu: 0.5, contacts: [{ edge: 0, t: 0.5 }, { edge: 4, t: 0.5 }, { edge: 6, t: 0.4 }] }],
  ["check", { wrenches: [[1, 0, 0.2], [-0.933, 0.359, 1.0], [0, 1, 0.4], [-0.565, -0.825, -0.938]],
    metrics: ["l1", "linf", "volume", "min_singular", "isotropy", "task"], task_wrench: [0, -0.5, 0] }],
  ["polygon", P],
  ["polygon", { polygon: { type: "Polygon", coordinates: [[[0, 0], [2, 0], [2, 1], [1, 1.0000000001], [0, 1], [0, 0]]] } }],
  ["synthesize", { polygon: [[0, 0], [1, 0], [1, 1], [0, 1]], margin: 0.05 }],
  ["synthesize", { ...P, top: 2 }],
];

export const BAD = [
  ["fourth-finger", '{"fingers": [{"alpha": 0, "tau": 0}], "fourth": {"alpha": 1, "tau_min": 0, "tau_max": 1}}'],
  ["fourth-finger", '{"fingers": '],
  ["check", '{"contacts": [], "contacts": []}'],
  ["regions", JSON.stringify({ ...P, mu: -1, edges: [0, 4, 6] })],
  ["polygon", '{"polygon": [[0, 0], [1, 1], [0, 0]]}'],
  ["polygon", '{"polygon": "POLYGON ((0 0, 1 0, \u001b[31m"}'],
  ["synthesize", JSON.stringify({ ...P, fingers: 5 })],
];
