// A second instance of the same WebAssembly module, in a Web Worker, for the long commands
// (synthesize): the page posts the compiled WebAssembly.Module once, then { id, command, text };
// the worker answers { id, answer } or { id, error } with the error's fields (docs/playground.md).
import init, * as core from "./grasp2d_wasm.js";

let ready = null;

self.onmessage = async (ev) => {
  const { module, id, command, text } = ev.data;
  if (module) {
    ready = init({ module_or_path: module });
    return;
  }
  try {
    await ready;
    self.postMessage({ id, answer: core.run(command, text) });
  } catch (e) {
    const { message, name, field, reason, status } = e;
    self.postMessage({ id, error: { message, name, field, reason, status } });
  }
};
