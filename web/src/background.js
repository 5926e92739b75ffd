// grasp2d.run in a Web Worker (worker.js, a second instance of the module the page compiled),
// so a long command leaves the page live; cancel() terminates the worker and the next call
// starts a fresh one. The main thread's grasp2d.run stays synchronous.
import grasp2d from "./grasp2d.js";

let worker = null;
let nextId = 1;

function spawn() {
  const w = new Worker(new URL("worker.js", import.meta.url), { type: "module" });
  w.postMessage({ module: grasp2d.module });
  return w;
}

/** Start a worker now (after grasp2d.ready), so the first call does not wait for it. */
export function warm() {
  worker ??= spawn();
}

/**
 * Run `command` on `documentText` in the worker: `{ answer, cancel }`, where `answer` is a
 * Promise of the answer text (rejected with an Error carrying the CLI's line, `field`,
 * `reason` and `status` when the document is refused, or `cancelled: true` after cancel()).
 */
export function runInWorker(command, documentText) {
  warm();
  const w = worker;
  const id = nextId++;
  let cancel;
  const answer = new Promise((resolve, reject) => {
    const settle = (fn, value) => {
      w.removeEventListener("message", onMessage);
      w.removeEventListener("error", onError);
      fn(value);
    };
    const onMessage = (ev) => {
      if (ev.data.id !== id) return;
      if (ev.data.error) settle(reject, Object.assign(new Error(ev.data.error.message), ev.data.error));
      else settle(resolve, ev.data.answer);
    };
    const onError = (ev) => settle(reject, new Error(`grasp2d: error: the worker failed: ${ev.message}`));
    w.addEventListener("message", onMessage);
    w.addEventListener("error", onError);
    cancel = () => {
      w.terminate();
      if (worker === w) worker = null;
      settle(reject, Object.assign(new Error("cancelled"), { cancelled: true }));
    };
  });
  w.postMessage({ id, command, text: documentText });
  return { answer, cancel };
}
