// The D curves of paper 000's Figures 4–8 from a fourth-finger answer's `profile`: the face
// distances D1–D3 and the fixed face D0 over the fourth edge's torque range, Q = their
// minimum on R_fc4 (0 elsewhere), R_fc4 shaded and the optimum marked.
const W = 520;
const H = 300;
const PAD = { l: 52, r: 14, t: 14, b: 40 };
export const CURVE_COLORS = ["#1f77b4", "#2ca02c", "#d62728"];

const f2 = (x) => x.toFixed(2);

function niceTicks(lo, hi, n) {
  const span = hi - lo || 1;
  const step0 = span / n;
  const mag = 10 ** Math.floor(Math.log10(step0));
  const step = [1, 2, 5, 10].map((k) => k * mag).find((s) => s >= step0);
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-12; v += step) out.push(Math.abs(v) < 1e-12 ? 0 : v);
  return out;
}

export function drawChart(svg, answer) {
  svg.setAttribute("viewBox", `0 0 ${W} ${H}`);
  const prof = answer && answer.profile;
  if (!prof) {
    svg.innerHTML = "";
    return;
  }
  const tau = prof.tau;
  const [x0, x1] = [tau[0], tau[tau.length - 1]];
  let top = 0;
  for (const row of prof.faces) for (const d of row) if (d !== null && Number.isFinite(d)) top = Math.max(top, d);
  const y1 = 1.15 * (top || 1);
  const X = (x) => PAD.l + ((x - x0) / (x1 - x0 || 1)) * (W - PAD.l - PAD.r);
  const Y = (y) => H - PAD.b - (Math.min(y, y1) / y1) * (H - PAD.t - PAD.b);
  const parts = [];
  // R_fc4 band.
  if (answer.fc_range) {
    const lo = Math.max(x0, answer.fc_range[0] ?? -Infinity);
    const hi = Math.min(x1, answer.fc_range[1] ?? Infinity);
    if (lo < hi) parts.push(`<rect class="band" x="${f2(X(lo))}" y="${PAD.t}" width="${f2(X(hi) - X(lo))}" height="${H - PAD.t - PAD.b}"/>`);
  }
  // Axes and ticks.
  parts.push(`<path class="axis" d="M${PAD.l},${PAD.t}V${H - PAD.b}H${W - PAD.r}"/>`);
  for (const v of niceTicks(x0, x1, 6)) {
    parts.push(`<path class="tick" d="M${f2(X(v))},${H - PAD.b}v5"/><text class="tick-label" x="${f2(X(v))}" y="${H - PAD.b + 17}" text-anchor="middle">${+v.toFixed(6)}</text>`);
  }
  for (const v of niceTicks(0, y1, 5)) {
    parts.push(`<path class="tick" d="M${PAD.l},${f2(Y(v))}h-5"/><text class="tick-label" x="${PAD.l - 8}" y="${f2(Y(v) + 4)}" text-anchor="end">${+v.toFixed(6)}</text>`);
  }
  parts.push(`<text class="axis-label" x="${(W + PAD.l) / 2}" y="${H - 4}" text-anchor="middle">τ₄ (u)</text>`);
  const line = (ys, cls, color) => {
    let d = "";
    let pen = "M";
    ys.forEach((y, i) => {
      if (y === null || !Number.isFinite(y)) {
        pen = "M";
        return;
      }
      d += `${pen}${f2(X(tau[i]))},${f2(Y(y))}`;
      pen = "L";
    });
    return `<path class="${cls}" d="${d}"${color ? ` stroke="${color}"` : ""}/>`;
  };
  for (let k = 0; k < 3; k += 1) parts.push(line(prof.faces.map((r) => r[k]), "curve", CURVE_COLORS[k]));
  parts.push(line(prof.faces.map((r) => r[3]), "curve d0", null));
  parts.push(line(prof.quality, "curve q", null));
  if (answer.tau_opt !== null) {
    const x = X(answer.tau_opt);
    parts.push(`<path class="opt" d="M${f2(x)},${PAD.t}V${H - PAD.b}"/><circle class="opt-dot" cx="${f2(x)}" cy="${f2(Y(answer.quality))}" r="4.5"/>`);
  }
  svg.innerHTML = parts.join("");
}
