// globalThis.grasp2d: the Rust core's JSON front end in the browser (docs/playground.md).
//
//   await grasp2d.ready;                       // the WebAssembly module is compiled and started
//   const answer = grasp2d.run("fourth-finger", documentText);   // answer text, as the CLI prints
//   const form = grasp2d.svgPolygon(svgText, "part.svg");   // the CLI's reading of an SVG file
//
// A document the front end refuses throws an Error whose message is the CLI's line
// ("grasp2d: error: <field>: <problem>"), with `field`, `reason` and `status` (2: bad input,
// 1: a solver failure) — the same answers as `grasp2d COMMAND FILE`, from the same Rust code.
import init, * as core from "./grasp2d_wasm.js";

let started = false;

function run(command, documentText) {
  if (!started) {
    throw new Error("grasp2d: error: the WebAssembly module is not ready yet (await grasp2d.ready)");
  }
  if (typeof command !== "string" || typeof documentText !== "string") {
    throw new TypeError("grasp2d.run(command, documentText) takes two strings");
  }
  return core.run(command, documentText);
}

/** The `robust` block of check on a polygon document with contact δ and μ ± muHalf (issue 23):
 * the same Rust code as `grasp2d check` with "uncertainty" (crates/grasp2d-wasm/src/robust.rs). */
function robust(documentText, delta, muHalf) {
  if (!started) throw new Error("grasp2d: error: the WebAssembly module is not ready yet (await grasp2d.ready)");
  return core.robust(documentText, delta, muHalf);
}

/** An SVG file's `polygon` form (`{exterior, holes, source}`) as JSON text, read by the CLI's
 * own reader (crates/grasp2d-svg): what `grasp2d polygon FILE` reads. Throws as `run`. */
function svgPolygon(text, fileName) {
  if (!started) run("", "");
  return core.svgPolygon(text, String(fileName));
}

const api = {
  run,
  robust,
  svgPolygon,
  /** The commands that take a document, as the CLI's. */
  commands: () => (started ? core.commands() : []),
  /** The crate version. */
  version: () => (started ? core.version() : null),
  /** Milliseconds from this script's start to the module being ready (performance.now()). */
  loadMs: null,
  ready: null,
  /** The compiled WebAssembly.Module (after ready), for a second instance in a worker. */
  module: null,
};

const t0 = performance.now();
/** The module compiled once; the page's instance and the workers' are made from it. */
async function compile() {
  const url = new URL("grasp2d_wasm_bg.wasm", import.meta.url);
  const response = await fetch(url);
  if (!response.ok) throw new Error(`grasp2d: error: ${url}: HTTP ${response.status}`);
  return WebAssembly.compile(await response.arrayBuffer());
}

api.ready = compile().then(async (module) => {
  await init({ module_or_path: module });
  api.module = module;
  started = true;
  api.loadMs = performance.now() - t0;
  return api;
});

globalThis.grasp2d = api;
export default api;
