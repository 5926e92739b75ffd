// The playground in a real headless Chromium (Debian's /usr/bin/chromium, driven by
// playwright-core): web/dist served on 127.0.0.1, grasp2d.run against the native CLI on
// documents of every command (numbers equal to 1e-12, errors the same line), a finger
// dragged with pointer events and moved with the keyboard (the shown Q against the native Q
// for the new position), friction mode, synthesize, loading a polygon (with holes too); any console error,
// page error or request off 127.0.0.1 fails it. `make web-test` runs it.
// GRASP2D_SCREENSHOTS=DIR also writes the screenshots of the main states into DIR.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { mkdtempSync, rmSync, mkdirSync, writeFileSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { serve } from "./serve.mjs";
import { GOOD, BAD, OCTAGON } from "./documents.mjs";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const DIST = path.join(ROOT, "web/dist");
const CLI = process.env.GRASP2D_CLI ?? path.join(ROOT, ".venv/bin/grasp2d");
const CHROMIUM = process.env.CHROMIUM ?? "/usr/bin/chromium";
const SHOTS = process.env.GRASP2D_SCREENSHOTS;
const TOL = 1e-12;

let server;
let context;
let page;
let profile;
let url;
const problems = [];
const offsite = [];
const report = {};

/** The native CLI's answer (stdout parsed), or its status and error line. */
function native(command, text) {
  const r = spawnSync(CLI, [command, "-"], { input: text, encoding: "utf8" });
  if (r.error) throw r.error;
  return { status: r.status, stdout: r.stdout, stderr: r.stderr.trim() };
}

function nativeAnswer(command, doc) {
  const r = native(command, JSON.stringify(doc));
  assert.equal(r.status, 0, `native ${command} failed: ${r.stderr}`);
  return JSON.parse(r.stdout);
}

/** The parts of an answer that record how a search went, not what it found: wall-clock
 * seconds, and synthesize's `stats` (boxes opened) and `trace` (the bounds against time). The
 * branch and bound's path follows the last bit of sin and cos, where the wasm build's libm and
 * glibc may differ; what it found (quality, bound, contacts, wrenches) is compared. */
const SEARCH_PATH = new Set(["seconds", "stats", "trace"]);

/** Deep equality with numbers equal to TOL (relative above 1); SEARCH_PATH keys skipped. */
function assertClose(a, b, where = "answer") {
  if (typeof a === "number" && typeof b === "number") {
    const scale = Math.max(1, Math.abs(a), Math.abs(b));
    report.numbersCompared = (report.numbersCompared ?? 0) + 1;
    if (a !== b) report.numbersNotBitEqual = (report.numbersNotBitEqual ?? 0) + 1;
    assert.ok(Math.abs(a - b) <= TOL * scale, `${where}: ${a} (browser) vs ${b} (native)`);
  } else if (Array.isArray(a) && Array.isArray(b)) {
    assert.equal(a.length, b.length, `${where}: lengths`);
    a.forEach((x, i) => {
      // A later grasp of synthesize's `grasps` that is not certified is the best found so far
      // on its edges when the search stopped: the search's path again, not what it proved.
      if (where.endsWith(".grasps") && i > 0 && x && "certified" in x && !(x.certified && b[i].certified)) {
        assert.deepEqual(Object.keys(x).sort(), Object.keys(b[i]).sort(), `${where}[${i}]: keys`);
        for (const g of [x, b[i]]) assert.ok(g.quality <= g.upper_bound * (1 + 1e-12), `${where}[${i}]: Q above its bound`);
        return;
      }
      assertClose(x, b[i], `${where}[${i}]`);
    });
  } else if (a && b && typeof a === "object" && typeof b === "object") {
    assert.deepEqual(Object.keys(a).sort(), Object.keys(b).sort(), `${where}: keys`);
    for (const k of Object.keys(a)) {
      if (SEARCH_PATH.has(k)) continue;
      assertClose(a[k], b[k], `${where}.${k}`);
    }
  } else {
    assert.deepEqual(a, b, where);
  }
}

/** What the page shows: the readout's data attributes. */
async function shown() {
  return page.$eval("#readout", (el) => ({ ...el.dataset }));
}

async function screenshot(name) {
  if (!SHOTS) return;
  mkdirSync(SHOTS, { recursive: true });
  await page.screenshot({ path: path.join(SHOTS, `${name}.png`) });
}

/** The shown Q against the native fourth-finger answer for the shown fingers (frictionless). */
async function assertShownQuality(polygon, centerOfMass) {
  const s = await shown();
  assert.equal(s.mode, "frictionless");
  const doc = { polygon, fingers: JSON.parse(s.fingers), fourth_edge: Number(s.fourthEdge), lambda: JSON.parse(s.lambda) };
  if (centerOfMass) doc.center_of_mass = centerOfMass;
  const a = nativeAnswer("fourth-finger", doc);
  assertClose(JSON.parse(s.q), a.quality, "shown Q");
  assertClose(JSON.parse(s.tauOpt), a.tau_opt, "shown τ4");
  return { s, a };
}

before(async () => {
  server = await serve(DIST);
  url = `http://127.0.0.1:${server.address().port}/`;
  profile = mkdtempSync(path.join(os.tmpdir(), "grasp2d-chromium-"));
  context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 1180, height: 860 },
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
      "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  });
  // Nothing but the local server: the page must work offline.
  await context.route("**/*", (route) => {
    const u = new URL(route.request().url());
    if (u.hostname === "127.0.0.1" || u.protocol === "data:") return route.continue();
    offsite.push(u.href);
    return route.abort();
  });
  page = context.pages()[0] ?? (await context.newPage());
  page.on("console", (m) => {
    if (m.type() === "error") problems.push(`console error: ${m.text()}`);
  });
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  const t0 = Date.now();
  await page.goto(url);
  report.loadMs = await page.evaluate(() => globalThis.grasp2d.ready.then((g) => g.loadMs));
  await page.waitForFunction(() => document.body.dataset.ready === "true");
  report.navigationToPageReadyMs = Date.now() - t0;
});

after(async () => {
  console.log(`playground measurements: ${JSON.stringify(report)}`);
  await context?.close();
  server?.close();
  if (profile) rmSync(profile, { recursive: true, force: true });
  if (svgDir) rmSync(svgDir, { recursive: true, force: true });
});

test("grasp2d.run answers every command as the native CLI does", async () => {
  const commands = await page.evaluate(() => grasp2d.commands());
  assert.deepEqual(commands, ["fourth-finger", "regions", "check", "polygon", "synthesize"]);
  assert.deepEqual(new Set(GOOD.map(([c]) => c)), new Set(commands));
  report.perCallMs = {};
  for (const [i, [command, doc]] of GOOD.entries()) {
    const text = JSON.stringify(doc);
    const { answer, ms } = await page.evaluate(([c, t]) => {
      // Warmed up first (V8 compiles the module in tiers), then the mean over calls
      // repeated for 300 ms (at least 3).
      let answer = grasp2d.run(c, t);
      const warm = performance.now();
      while (performance.now() - warm < 100) grasp2d.run(c, t);
      const t0 = performance.now();
      let reps = 0;
      do {
        answer = grasp2d.run(c, t);
        reps += 1;
      } while (reps < 3 || performance.now() - t0 < 300);
      return { answer, ms: (performance.now() - t0) / reps };
    }, [command, text]);
    const n = native(command, text);
    assert.equal(n.status, 0, `native ${command}: ${n.stderr}`);
    assertClose(JSON.parse(answer), JSON.parse(n.stdout), `${command} ${text.slice(0, 60)}`);
    report.perCallMs[`${i + 1} ${command}${doc.polygon ? " (polygon)" : ""}${Array.isArray(doc) ? " (array)" : ""}`] = Number(ms.toFixed(4));
  }
});

test("bad documents throw the CLI's error line and status", async () => {
  for (const [command, text] of BAD) {
    const e = await page.evaluate(([c, t]) => {
      try {
        grasp2d.run(c, t);
        return null;
      } catch (err) {
        return { message: err.message, name: err.name, field: err.field, reason: err.reason, status: err.status };
      }
    }, [command, text]);
    assert.ok(e, `${command} ${text} answered`);
    const n = native(command, text);
    assert.equal(e.message, n.stderr, `${command} ${text}`);
    assert.equal(e.status, n.status);
    assert.equal(e.name, "Grasp2dError");
    assert.ok(e.message.includes(e.reason));
  }
  const typeError = await page.evaluate(() => {
    try {
      grasp2d.run("check", { contacts: [] });
    } catch (err) {
      return err instanceof TypeError;
    }
    return false;
  });
  assert.ok(typeError, "a non-string document is a TypeError");
});

test("the default page: the octagon, Q of the README's example", async () => {
  const { s } = await assertShownQuality(OCTAGON, [0, 0]);
  assert.deepEqual(JSON.parse(s.fingers), [{ edge: 0, t: 0.5 }, { edge: 4, t: 0.5 }, { edge: 6, t: 0.4 }]);
  assert.equal(s.fourthEdge, "5");
  assert.ok(Math.abs(Number(s.q) - 0.06356240120467184) < 1e-12);
  assert.ok(await page.isVisible("#chart path.curve.q"), "the D curves are drawn");
  await screenshot("playground-default");
});

test("dragging finger 1 with pointer events: the shown Q is the native Q there", async () => {
  const before = await shown();
  const box = await page.locator('[data-finger="1"] circle').boundingBox();
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(x, y);
  await page.mouse.down();
  // Down E0 (the left edge) to V1, then round the corner along E7, where Q > 0 again.
  await page.mouse.move(x, y + 67, { steps: 30 });
  await page.mouse.move(x + 75, y + 142, { steps: 30 });
  await page.mouse.up();
  const { s, a } = await assertShownQuality(OCTAGON, [0, 0]);
  assert.notEqual(s.fingers, before.fingers, "the finger moved");
  assert.equal(JSON.parse(s.fingers)[0].edge, 7, `round the corner onto E7: ${s.fingers}`);
  assert.ok(a.quality > 0, "a force-closure position");
  report.dragEnd = { fingers: JSON.parse(s.fingers), q: a.quality };
  assert.ok(Number(s.eventCount) >= 50, `drag events counted: ${s.eventCount}`);
  report.dragEvents = Number(s.eventCount);
  report.dragMedianMs = Number(s.eventMedianMs);
  report.dragMaxMs = Number(s.eventMaxMs);
});

test("a touch drag (real touch input through the DevTools protocol) moves finger 3", async () => {
  const before = JSON.parse((await shown()).fingers);
  const cdp = await context.newCDPSession(page);
  await cdp.send("Emulation.setTouchEmulationEnabled", { enabled: true, maxTouchPoints: 1 });
  const box = await page.locator('[data-finger="3"] circle').boundingBox();
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [{ x, y }] });
  for (let i = 1; i <= 10; i += 1) {
    await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: [{ x: x - 6 * i, y }] });
  }
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  await cdp.send("Emulation.setTouchEmulationEnabled", { enabled: false });
  await cdp.detach();
  const { s } = await assertShownQuality(OCTAGON, [0, 0]);
  const after = JSON.parse(s.fingers);
  assert.equal(after[2].edge, 6);
  assert.ok(after[2].t > before[2].t + 0.05, `finger 3 moved along E6: ${before[2].t} → ${after[2].t}`);
});

test("keyboard: arrow keys move the focused finger", async () => {
  const before = JSON.parse((await shown()).fingers);
  await page.focus('[data-finger="2"]');
  for (let i = 0; i < 5; i += 1) await page.keyboard.press("ArrowRight");
  await page.keyboard.press("Shift+ArrowLeft");
  const { s } = await assertShownQuality(OCTAGON, [0, 0]);
  const after = JSON.parse(s.fingers);
  assert.deepEqual(after[0], before[0]);
  assert.notDeepEqual(after[1], before[1]);
});

test("the fourth finger's edge is chosen from the list", async () => {
  await page.selectOption("#fourth-edge", "7");
  const { s } = await assertShownQuality(OCTAGON, [0, 0]);
  assert.equal(s.fourthEdge, "7");
  await page.selectOption("#fourth-edge", "5");
  await assertShownQuality(OCTAGON, [0, 0]);
});

test("friction mode: check with μ from the slider, the regions of the fingers' edges", async () => {
  await page.click("#reset");
  await page.check("#mode-friction");
  await page.focus("#mu");
  for (let i = 0; i < 20; i += 1) await page.keyboard.press("ArrowRight");
  const s = await shown();
  assert.equal(s.mode, "friction");
  assert.ok(Math.abs(Number(s.mu) - 0.5) < 1e-9, `μ = ${s.mu}`);
  const contacts = JSON.parse(s.fingers);
  const c = nativeAnswer("check", { polygon: OCTAGON, center_of_mass: [0, 0], lambda: JSON.parse(s.lambda), mu: Number(s.mu), contacts });
  assertClose(JSON.parse(s.q), c.quality, "shown Q (friction)");
  assert.equal(s.forceClosure, String(c.force_closure));
  const r = nativeAnswer("regions", { polygon: OCTAGON, center_of_mass: [0, 0], lambda: JSON.parse(s.lambda), mu: Number(s.mu), edges: contacts.map((f) => f.edge) });
  const rows = await page.$$eval("#numbers tr", (trs) => trs.map((tr) => tr.textContent));
  assert.ok(rows.some((t) => t.includes(r.best.grasp.join(" "))), `best grasp ${r.best.grasp} shown`);
  assert.equal(await page.locator(".layer line.region").count(), 3);
  assert.equal(await page.locator(".layer path.cone").count(), 3);
  // Into the regions: force closure, as paper 001 promises for any contacts inside them.
  await page.click("#into-regions");
  const inside = await shown();
  const regions = r.best.t.map((pair) => [Math.min(...pair), Math.max(...pair)]);
  JSON.parse(inside.fingers).forEach((f, k) => assert.ok(regions[k][0] <= f.t && f.t <= regions[k][1]));
  const c2 = nativeAnswer("check", { polygon: OCTAGON, center_of_mass: [0, 0], lambda: JSON.parse(s.lambda), mu: Number(s.mu), contacts: JSON.parse(inside.fingers) });
  assert.equal(c2.force_closure, true);
  assert.equal(inside.forceClosure, "true");
  assertClose(JSON.parse(inside.q), c2.quality, "shown Q in the regions");
  await screenshot("playground-friction");
  await page.check("#mode-frictionless");
});

test("friction mode: the robust lower bound, live beside Q, is grasp2d check's", async () => {
  await page.click("#reset");
  await page.check("#mode-friction");
  await page.$eval("#mu", (el) => {
    el.value = "0.5";
    el.dispatchEvent(new Event("input"));
  });
  await page.click("#into-regions");
  await page.focus("#delta");
  for (let i = 0; i < 4; i += 1) await page.keyboard.press("ArrowRight");
  await page.focus("#mu-half");
  for (let i = 0; i < 2; i += 1) await page.keyboard.press("ArrowRight");
  const s = await page.$eval("#readout", (el) => ({ ...el.dataset }));
  assert.ok(Math.abs(Number(s.delta) - 0.07) < 1e-9, `δ = ${s.delta}`);
  assert.ok(Math.abs(Number(s.muHalf) - 0.02) < 1e-9, `h = ${s.muHalf}`);
  const [mu, h, delta] = [Number(s.mu), Number(s.muHalf), Number(s.delta)];
  const doc = { polygon: OCTAGON, center_of_mass: [0, 0], lambda: JSON.parse(s.lambda), mu, contacts: JSON.parse(s.fingers),
    uncertainty: { contact: delta, mu: [Math.max(0, mu - h), mu + h] } };
  const c = nativeAnswer("check", doc);
  assertClose(JSON.parse(s.robustLower), c.robust.quality_lower, "shown robust Q");
  assertClose(JSON.parse(s.robustUpper), c.robust.quality_upper, "shown worst Q");
  assert.ok(JSON.parse(s.robustLower) > 0, `a force-closure grasp keeps Q > 0 within δ = ${delta}: ${s.fingers} ${s.mu} ${s.q}`);
  assert.ok(JSON.parse(s.robustLower) <= JSON.parse(s.q));
  // Live: a wider δ moves the bound down (or keeps it), the same as the CLI's again.
  await page.focus("#delta");
  for (let i = 0; i < 6; i += 1) await page.keyboard.press("ArrowRight");
  const s2 = await page.$eval("#readout", (el) => ({ ...el.dataset }));
  doc.uncertainty.contact = Number(s2.delta);
  assertClose(JSON.parse(s2.robustLower), nativeAnswer("check", doc).robust.quality_lower, "shown robust Q, wider δ");
  assert.ok(JSON.parse(s2.robustLower) <= JSON.parse(s.robustLower) + 1e-15);
  // The screenshot at δ = 0.07 (the wider δ back off).
  for (let i = 0; i < 6; i += 1) await page.keyboard.press("ArrowLeft");
  const rows = await page.$$eval("#numbers tr", (trs) => trs.map((tr) => tr.textContent));
  assert.ok(rows.some((t) => t.startsWith("robust Q ≥")), "the robust row is shown");
  await screenshot("playground-robust");
  await page.check("#mode-frictionless");
});

test("synthesize: the certified best grasp, then finger 4's optimum on its edge", async () => {
  await page.click("#synthesize");
  await page.waitForFunction(() => document.getElementById("readout").dataset.synthesizedQ, null, { timeout: 120_000 });
  const s = await shown();
  const a = nativeAnswer("synthesize", { polygon: OCTAGON, center_of_mass: [0, 0], lambda: JSON.parse(s.lambda), time_limit: 30 });
  assertClose(Number(s.synthesizedQ), a.quality, "synthesized Q");
  assert.deepEqual(JSON.parse(s.fingers).map((f) => f.edge), a.contacts.slice(0, 3).map((f) => f.edge));
  const { s: after } = await assertShownQuality(OCTAGON, [0, 0]);
  // The optimum on finger 4's edge is at least the synthesized grasp's Q.
  assert.ok(Number(after.q) >= a.quality - 1e-9, `${after.q} < ${a.quality}`);
  await screenshot("playground-synthesize");
});

test("a pasted WKT polygon is loaded, cleaned and solved", async () => {
  const wkt = "POLYGON ((0 0, 4 0, 4 1, 1 1, 1 3, 0 3, 0 0))";
  await page.click("summary");
  await page.fill("#polygon-text", wkt);
  await page.click("#load");
  assert.match(await page.textContent("#status"), /loaded a polygon of 6 edges/);
  await assertShownQuality(wkt, null);
  await page.fill("#polygon-text", "POLYGON ((0 0, 1 1, 0 0))");
  await page.click("#load");
  assert.match(await page.textContent("#status"), /^grasp2d: error: polygon/);
  assert.equal(await page.$eval("#status", (el) => el.classList.contains("error")), true);
  // A refused polygon leaves the last one.
  await assertShownQuality(wkt, null);
  await page.click("#reset");
  await assertShownQuality(OCTAGON, [0, 0]);
});

// A square plate with a square hole: edges E0–E3 on the outside, E4–E7 on the hole.
const PLATE = "POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 1 3, 3 3, 3 1, 1 1))";
const PLATE_DOC = { exterior: [[0, 0], [4, 0], [4, 4], [0, 4]], holes: [[[1, 1], [1, 3], [3, 3], [3, 1]]] };

test("a polygon with a hole: drawn blank, fingers on the hole's edges, keys stay on their ring", async () => {
  await page.evaluate(() => { document.getElementById("polygon-text").closest("details").open = true; });
  await page.fill("#polygon-text", PLATE);
  await page.click("#load");
  assert.match(await page.textContent("#status"), /loaded a polygon of 8 edges \(1 hole: edges E4… are on it\)/);
  const s0 = await shown();
  assert.equal(s0.holes, "1");
  assert.equal(Number(s0.area), 12);
  assert.deepEqual(JSON.parse(s0.polygon).polygon, PLATE_DOC);
  // The object is one even-odd path of both rings (the hole left blank).
  assert.equal(await page.$eval(".base path.object", (e) => [e.getAttribute("fill-rule"), (e.getAttribute("d").match(/M/g) || []).length].join()), "evenodd,2");
  // Default fingers on E0, E2 and E5 (on the hole), the fourth on E1: the native answer.
  assert.deepEqual(JSON.parse(s0.fingers).map((f) => f.edge), [0, 2, 5]);
  await assertShownQuality(PLATE, null);
  // Finger 3 walks round the hole with the keys, never onto the outside ring.
  await page.focus('[data-finger="3"]');
  const seen = new Set();
  for (let i = 0; i < 60; i += 1) {
    await page.keyboard.press("ArrowRight");
    seen.add(JSON.parse((await shown()).fingers)[2].edge);
  }
  assert.deepEqual([...seen].sort(), [4, 5, 6, 7], `finger 3 went over ${[...seen]}`);
  await assertShownQuality(PLATE, null);
  // The fourth finger on the hole (E7): the answer is the CLI's.
  await page.selectOption("#fourth-edge", "7");
  await assertShownQuality(PLATE, null);
  // Synthesize on the plate: the search runs over both rings, the answer is the native one.
  await page.click("#synthesize");
  await page.waitForFunction(() => document.getElementById("readout").dataset.synthesizedQ, null, { timeout: 120_000 });
  const s = await shown();
  const a = nativeAnswer("synthesize", { polygon: PLATE_DOC, lambda: JSON.parse(s.lambda), time_limit: 30 });
  assertClose(Number(s.synthesizedQ), a.quality, "synthesized Q on the plate");
  await page.evaluate(() => window.scrollTo(0, 0));
  await screenshot("playground-hole");
  await page.click("#reset");
  await assertShownQuality(OCTAGON, [0, 0]);
});

test("friction mode: synthesize three fingers with μ from the slider, cones on the result", async () => {
  await page.check("#mode-friction");
  const s0 = await shown();
  assert.ok(Math.abs(Number(s0.mu) - 0.5) < 1e-9, `μ = ${s0.mu}`);
  await page.click("#synthesize");
  await page.waitForFunction(() => document.getElementById("readout").dataset.synthesizedQ, null, { timeout: 120_000 });
  const s = await shown();
  assert.equal(s.mode, "friction");
  const doc = { polygon: OCTAGON, center_of_mass: [0, 0], lambda: JSON.parse(s.lambda), time_limit: 30, fingers: 3, mu: 0.5 };
  const a = nativeAnswer("synthesize", doc);
  assertClose(Number(s.synthesizedQ), a.quality, "synthesized Q (friction)");
  const contacts = JSON.parse(s.synthesizedContacts);
  assert.equal(contacts.length, 3);
  contacts.forEach((c, k) => {
    assert.equal(c.edge, a.contacts[k].edge);
    assertClose(c.t, a.contacts[k].t, `contact ${k} t`);
  });
  // The fingers sit at the contacts; check (exact) agrees they are force closure.
  const c = nativeAnswer("check", { polygon: OCTAGON, center_of_mass: [0, 0], lambda: JSON.parse(s.lambda), mu: 0.5, contacts: JSON.parse(s.fingers) });
  assert.equal(c.force_closure, true);
  assert.equal(s.forceClosure, "true");
  assertClose(JSON.parse(s.q), c.quality, "shown Q at the synthesized grasp");
  assert.ok(c.quality >= a.quality - 1e-9);
  assert.equal(await page.locator(".layer path.cone").count(), 3);
  assert.match(await page.textContent("#status"), /synthesize \(3 fingers, μ = 0\.50\): Q = /);
  await page.click("#reset");
  await page.check("#mode-frictionless");
});

// A rectangle 60 × 60 with one corner rounded (radius 20, an arc), scaled by 2 and moved by
// nested transforms, beside a smaller rect, an open stroked path and a larger rect in <defs>
// (the smaller rect is a second part, the stroke and the template are not drawn fills).
const SVG_SHAPE = `<?xml version="1.0"?>
<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200" width="200" height="200">
  <defs><rect id="unused" width="500" height="500"/></defs>
  <rect x="150" y="150" width="10" height="10"/>
  <path d="M0 0 L100 100" stroke="black" fill="none"/>
  <g transform="translate(20 30)"><path transform="scale(2)" d="M0 0 H60 V40 A20 20 0 0 1 40 60 H0 Z"/></g>
</svg>`;
const SVG_AREA = 4 * (60 * 60 - 20 * 20 + Math.PI * 20 * 20 / 4);

let svgDir;
/** `grasp2d polygon FILE` on `text` written as FILE (named `name`): its answer or error line. */
function nativeFile(name, text) {
  svgDir ??= mkdtempSync(path.join(os.tmpdir(), "grasp2d-web-svg-"));
  const file = path.join(svgDir, name);
  writeFileSync(file, text);
  const r = spawnSync(CLI, ["polygon", file], { encoding: "utf8" });
  if (r.error) throw r.error;
  return { status: r.status, answer: r.status === 0 ? JSON.parse(r.stdout) : null, stderr: r.stderr.trim() };
}

/** The rings of a `polygon` answer's edges, each the `from` of its edges in order. */
function ringsOf(answer) {
  const rings = [];
  for (const e of answer.edges) (rings[e.ring ?? 0] ??= []).push(e.from);
  return rings;
}

/**
 * An SVG file chosen (or dropped) on the page, against `grasp2d polygon FILE` of the native CLI:
 * the same refusal line, or the same polygon, vertex for vertex (area, edges, holes, every
 * vertex to TOL), the same `source`. The page's polygon answer and the native one.
 */
async function assertSvgAsCli(name, text, drop = false) {
  if (drop) await dropFile(name, "image/svg+xml", text);
  else await page.setInputFiles("#file", { name, mimeType: "image/svg+xml", buffer: Buffer.from(text) });
  await page.waitForFunction((n) => document.getElementById("status").textContent.includes(n), name);
  const nat = nativeFile(name, text);
  const status = await page.textContent("#status");
  if (nat.status !== 0) {
    assert.equal(nat.status, 2, `${name}: native ${nat.stderr}`);
    assert.equal(status, nat.stderr, `${name}: the page's error line is the CLI's`);
    return { native: nat };
  }
  const s = await shown();
  const doc = JSON.parse(s.polygon);
  const rings = doc.polygon.exterior ? [doc.polygon.exterior, ...doc.polygon.holes] : [doc.polygon];
  const want = ringsOf(nat.answer);
  assert.equal(rings.length, want.length, `${name}: rings (exterior and holes)`);
  assert.equal(Number(s.holes), want.length - 1, `${name}: holes`);
  assert.equal(rings.flat().length, nat.answer.edges.length, `${name}: vertices`);
  assertClose(rings, want, `${name}: vertices`);
  assertClose(Number(s.area), nat.answer.area, `${name}: area`);
  assertClose(JSON.parse(s.source), nat.answer.source, `${name}: source`);
  assert.match(status, new RegExp(`^${name.replace(".", "\\.")}: .*user units \\(y down\\): ${nat.answer.edges.length} edges`));
  report.svg ??= {};
  report.svg[name] = { area: nat.answer.area, edges: nat.answer.edges.length, holes: want.length - 1 };
  return { native: nat, shown: s, doc };
}

async function dropFile(name, type, text) {
  await page.evaluate(([n, t, x]) => {
    const dt = new DataTransfer();
    dt.items.add(new File([x], n, { type: t }));
    document.getElementById("object-pane").dispatchEvent(new DragEvent("drop", { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, [name, type, text]);
}

test("an SVG file (chosen or dropped) is read by the CLI's reader in WebAssembly and loaded", async () => {
  for (const [name, drop] of [["rounded.svg", false], ["rounded-dropped.svg", true]]) {
    const { native: nat, doc } = await assertSvgAsCli(name, SVG_SHAPE, drop);
    // Within the flattening tolerance below the exact area (chords cut inside a convex arc);
    // y down, as in the file: x = 20 + 2x', y = 30 + 2y'.
    const { area, source } = nat.answer;
    assert.ok(area <= SVG_AREA + 1e-6 && area >= SVG_AREA - 1e-3 * SVG_AREA, `${name}: area ${area} vs ${SVG_AREA}`);
    assert.equal(source.parts, 2, "the small rect is a second part");
    for (const [x, y] of doc.polygon) {
      assert.ok(x >= 20 - 1e-4 && x <= 140 + 1e-4 && y >= 30 - 1e-4 && y <= 150 + 1e-4, `${name}: vertex ${x}, ${y}`);
    }
    await assertShownQuality(doc.polygon, doc.center_of_mass);
    await page.click("#reset");
  }
  await assertSvgAsCli("rounded.svg", SVG_SHAPE);
  // The fourth finger on the first edge from the last where this grasp closes (Q > 10⁻³).
  const edges = await page.$$eval("#fourth-edge option", (os) => os.map((o) => o.value));
  for (const e of edges.reverse()) {
    await page.selectOption("#fourth-edge", e);
    if (JSON.parse((await shown()).q) > 1e-3) break;
  }
  assert.ok(JSON.parse((await shown()).q) > 1e-3, "some fourth edge closes the grasp");
  await screenshot("playground-svg");
  // A polygon JSON file dropped; an SVG with no filled area refused with the CLI's line.
  await dropFile("l.json", "application/json", JSON.stringify({ polygon: [[0, 0], [3, 0], [3, 1], [0, 1]], center_of_mass: [1, 0.5] }));
  await page.waitForFunction(() => /loaded a polygon of 4 edges/.test(document.getElementById("status").textContent));
  const s = await shown();
  assert.equal(Number(s.area), 3);
  assert.deepEqual(JSON.parse(s.polygon).center_of_mass, [1, 0.5]);
  await assertShownQuality([[0, 0], [3, 0], [3, 1], [0, 1]], [1, 0.5]);
  const open = '<svg xmlns="http://www.w3.org/2000/svg"><path d="M0 0 L10 10 L0 10" fill="none" stroke="black"/></svg>';
  const refused = await assertSvgAsCli("open.svg", open);
  assert.match(refused.native.stderr, /^grasp2d: error: polygon\.file: open\.svg: /);
  assert.equal((await shown()).polygon, s.polygon, "a refused file leaves the polygon");
  await page.click("#reset");
});

// Issue 21's SVG reproducers, each with the area resvg fills, and holes by the fill rule.
const SVG = (body, attrs = 'width="100" height="100"') => `<svg xmlns="http://www.w3.org/2000/svg" ${attrs}>${body}</svg>`;
const REPRODUCERS = [
  ["stacked.svg", SVG('<rect width="100" height="100"/><circle cx="50" cy="50" r="20"/>'), 10000, 0],
  ["nonzero.svg", SVG('<path fill-rule="nonzero" d="M0 0 H100 V100 H0 Z M30 30 H70 V70 H30 Z"/>'), 10000, 0],
  ["evenodd.svg", SVG('<path fill-rule="evenodd" d="M0 0 H100 V100 H0 Z M30 30 H70 V70 H30 Z"/>'), 8400, 1],
  ["clip.svg", SVG('<clipPath id="c"><circle cx="100" cy="100" r="50"/></clipPath><rect width="200" height="200" clip-path="url(#c)"/>',
    'width="200" height="200"'), Math.PI * 2500, 0],
  ["symbol.svg", SVG('<symbol id="s"><rect width="100" height="100"/></symbol><circle cx="50" cy="50" r="20"/>'), Math.PI * 400, 0],
  ["symbol-viewbox.svg", SVG('<symbol id="s" viewBox="0 0 10 10"><rect width="10" height="10"/></symbol><use href="#s" width="80" height="80"/>',
    'width="160" height="160"'), 6400, 0],
  ["em.svg", SVG('<rect width="8em" height="1em"/>', 'width="400" height="400" font-size="20"'), 3200, 0],
  ["viewbox.svg", SVG('<path d="M 0,0 L 1,0 L 1,1 L 0,1 Z"/>', 'viewBox="-1 -1 3 3"'), 1, 0],
  ["plate.svg", SVG('<path fill-rule="evenodd" d="m0 0 h40 v40 h-40 z m10 10 v20 h20 v-20 z"/>', 'viewBox="0 0 100 100"'), 1200, 1],
];

test("SVG files: the page's outline is `grasp2d polygon FILE`'s (issue 21's reproducers)", async () => {
  for (const [name, text, area, holes] of REPRODUCERS) {
    const { native: nat, doc } = await assertSvgAsCli(name, text);
    assert.equal(nat.status, 0, `${name}: ${nat.stderr}`);
    assert.ok(Math.abs(nat.answer.area - area) <= 5e-3 * area, `${name}: area ${nat.answer.area} vs ${area}`);
    assert.equal(ringsOf(nat.answer).length - 1, holes, `${name}: holes`);
    if (name === "viewbox.svg") {
      // viewBox="-1 -1 3 3" with no size: the square stays at (0, 0)–(1, 1), the file's
      // units; the transform to the renderer's pixels is in source.
      const xs = doc.polygon.flat();
      assert.deepEqual([Math.min(...xs), Math.max(...xs)], [0, 1]);
      const m = nat.answer.source.viewport_transform.map((v) => Math.round(v * 1e6) / 1e6);
      assert.deepEqual(m, [1, 0, 0, 1, 1, 1]);
    }
  }
  await page.click("#reset");
});

/** DejaVu Sans's '&' as matplotlib writes it (a glyph path in <defs>, drawn by a <use>; its
 * counters come first in the path), made by the .venv's matplotlib. */
function glyphSvg(ch) {
  const py = path.join(ROOT, ".venv/bin/python");
  const code = `import io, sys, matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
plt.rcParams["svg.fonttype"] = "path"
fig = plt.figure(figsize=(1, 1))
fig.text(0.5, 0.5, sys.argv[1], fontsize=60, ha="center", va="center", family="DejaVu Sans")
buf = io.StringIO()
fig.savefig(buf, format="svg", transparent=True)
sys.stdout.write(buf.getvalue())`;
  const r = spawnSync(py, ["-c", code, ch], { encoding: "utf8" });
  assert.equal(r.status, 0, r.stderr);
  return r.stdout;
}

test("a real glyph: DejaVu '&' from matplotlib loads with its counters as holes, as the CLI reads it", async () => {
  const text = glyphSvg("&");
  const { native: nat } = await assertSvgAsCli("ampersand.svg", text);
  assert.equal(nat.status, 0, nat.stderr);
  const rings = ringsOf(nat.answer);
  assert.ok(rings.length >= 2, `the counters are holes (${rings.length - 1})`);
  // The outline is the glyph, not its counter: larger than every hole together.
  assert.ok(nat.answer.area > 0 && nat.answer.source.total_area >= nat.answer.area);
  report.ampersand = { area: nat.answer.area, edges: nat.answer.edges.length, holes: rings.length - 1 };
  const doc = JSON.parse((await shown()).polygon);
  await assertShownQuality(doc.polygon, doc.center_of_mass);
  await screenshot("playground-svg-glyph");
  await page.click("#reset");
});

test("draw mode: clicks add vertices; double-click, Enter or the first vertex closes; Escape cancels", async () => {
  const box = await page.locator("#view").boundingBox();
  const at = (fx, fy) => [box.x + fx * box.width, box.y + fy * box.height];
  const octagon = (await shown()).polygon;
  // Escape: nothing changes.
  await page.click("#draw");
  for (const [fx, fy] of [[0.2, 0.2], [0.8, 0.2]]) await page.mouse.click(...at(fx, fy));
  assert.equal(await page.locator(".sketch circle").count(), 2);
  await page.keyboard.press("Escape");
  assert.match(await page.textContent("#status"), /draw: cancelled/);
  assert.equal((await shown()).polygon, octagon);
  assert.equal(await page.locator(".sketch circle").count(), 0);
  // A self-crossing quadrilateral (a bow tie), closed with Enter: the polygon command's error.
  await page.click("#draw");
  for (const [fx, fy] of [[0.2, 0.2], [0.8, 0.8], [0.8, 0.2], [0.2, 0.8]]) await page.mouse.click(...at(fx, fy));
  await page.keyboard.press("Enter");
  assert.match(await page.textContent("#status"), /^grasp2d: error: polygon: is not simple/);
  assert.equal(await page.$eval("#status", (el) => el.classList.contains("error")), true);
  assert.equal((await shown()).polygon, octagon);
  // A pentagon, closed with a double-click on its last vertex.
  await page.click("#draw");
  const pts = [[0.2, 0.75], [0.8, 0.75], [0.85, 0.4], [0.5, 0.15]];
  for (const p of pts) await page.mouse.click(...at(...p));
  await screenshot("playground-draw");
  await page.mouse.dblclick(...at(0.15, 0.4));
  assert.match(await page.textContent("#status"), /drew a polygon of 5 edges/);
  const s = await shown();
  const doc = JSON.parse(s.polygon);
  assert.equal(doc.polygon.length, 5);
  // The drawn polygon is the clicked one, in the previous view's units: y up (a click lower
  // on the screen has the smaller y).
  assert.ok(doc.polygon.every(([, y]) => Number.isFinite(y)));
  const ys = doc.polygon.map(([, y]) => y);
  assert.ok(Math.min(...ys) < Math.max(...ys));
  await assertShownQuality(doc.polygon, doc.center_of_mass);
  // A triangle closed by a click on its first vertex (touch has no double-click or Enter).
  await page.click("#draw");
  for (const p of [[0.3, 0.7], [0.7, 0.7], [0.5, 0.3], [0.3, 0.7]]) await page.mouse.click(...at(...p));
  assert.match(await page.textContent("#status"), /drew a polygon of 3 edges/);
  assert.equal(await page.getAttribute("#draw", "aria-pressed"), "false");
  await page.click("#reset");
});

test("synthesize runs in a worker: a drag meanwhile updates Q; Cancel stops it", async () => {
  // A regular 100-gon: millions of near-equal edge sets, so the search runs to its time limit.
  const n = 100;
  const poly = [...Array(n).keys()].map((k) => [Math.cos((2 * Math.PI * k) / n), Math.sin((2 * Math.PI * k) / n)]);
  await page.fill("#polygon-text", JSON.stringify(poly));
  await page.click("#load");
  await page.fill("#time-limit", "20");
  await page.click("#synthesize");
  await page.waitForFunction(() => document.getElementById("readout").dataset.synthesizing === "true");
  // Frame gaps on the main thread while the worker searches.
  await page.evaluate(() => {
    globalThis.frameGaps = [];
    let last = performance.now();
    const loop = (now) => {
      globalThis.frameGaps.push(now - last);
      last = now;
      if (document.getElementById("readout").dataset.synthesizing) requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  });
  const before = (await shown()).fingers;
  const box = await page.locator('[data-finger="1"] circle').boundingBox();
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x - 30, y + 90, { steps: 40 });
  await page.mouse.up();
  const s = await shown();
  assert.equal(s.synthesizing, "true", "the search still runs after the drag");
  assert.notEqual(s.fingers, before, "the finger moved during the synthesis");
  assert.ok(Number(s.busyEventCount) >= 30, `events during the synthesis: ${s.busyEventCount}`);
  await assertShownQuality(poly, null);
  const gaps = await page.evaluate(() => globalThis.frameGaps.slice(1));
  report.duringSynthesis = {
    dragEvents: Number(s.busyEventCount), dragMedianMs: Number(s.busyEventMedianMs), dragMaxMs: Number(s.busyEventMaxMs),
    frames: gaps.length, maxFrameGapMs: Number(Math.max(...gaps).toFixed(1)),
  };
  // The drag's own update clears the status line until the search's next tick (100 ms).
  await page.waitForFunction(() => /synthesizing \(4 frictionless fingers\)… \d+\.\d s/.test(document.getElementById("status").textContent));
  await page.click("#cancel");
  assert.match(await page.textContent("#status"), /synthesize cancelled after \d+\.\d s/);
  assert.equal((await shown()).synthesizing, undefined);
  assert.equal(await page.isEnabled("#synthesize"), true);
  assert.equal(await page.isVisible("#cancel"), false);
  // A fresh worker answers the next one: the octagon's, as the native CLI does.
  await page.click("#reset");
  await page.fill("#time-limit", "30");
  await page.click("#synthesize");
  await page.waitForFunction(() => document.getElementById("readout").dataset.synthesizedQ, null, { timeout: 120_000 });
  const done = await shown();
  const a = nativeAnswer("synthesize", { polygon: OCTAGON, center_of_mass: [0, 0], lambda: JSON.parse(done.lambda), time_limit: 30 });
  assertClose(Number(done.synthesizedQ), a.quality, "synthesized Q after a cancel");
  // The worker's instance answers and refuses as the CLI does (background.js, directly).
  const [good, bad] = [GOOD.find(([c]) => c === "check"), BAD.find(([c]) => c === "synthesize")];
  const w = await page.evaluate(async ([g, b]) => {
    const { runInWorker } = await import("./background.js");
    const answer = await runInWorker(g[0], JSON.stringify(g[1])).answer;
    const error = await runInWorker(b[0], b[1]).answer.then(() => null, (e) => ({ message: e.message, name: e.name, status: e.status }));
    return { answer, error };
  }, [good, bad]);
  const ng = native(good[0], JSON.stringify(good[1]));
  assertClose(JSON.parse(w.answer), JSON.parse(ng.stdout), "the worker's check");
  const nb = native(bad[0], bad[1]);
  assert.deepEqual(w.error, { message: nb.stderr, name: "Grasp2dError", status: nb.status });
  await page.fill("#time-limit", "30");
  await page.click("#reset");
});

test("no console error, no page error, no request off 127.0.0.1", () => {
  assert.deepEqual(problems, []);
  assert.deepEqual(offsite, []);
});
