// Open every page of the built book in headless Chromium (1280 px) and fail on:
//   request      a request to another host, a failed request, an HTTP error
//   math         math that MathJax did not typeset, a MathJax error
//   figure       a missing figure
//   widget       a widget that did not render
//   script       a script error
// and on the rules of rules.mjs, which read the rendered page:
//   raw-markdown, raw-math, overflow, traceback, path, objectives, summary, budget
// and on
//   slider       a slider whose movement changes no figure: the page's first <input type=range> (the
//                precomputed players of stiffkit.player) and its first ipywidgets slider are moved with
//                the keyboard, one step and then to the end, and the images of their panel compared.
// Every violation is printed under its page with the offending text. A full-page screenshot of each page
// (as a reader first sees it, dropdowns closed) is saved under the screenshot folder; the source listings
// of sphinx.ext.viewcode (_modules/) are checked by every rule but get no screenshot.
//
// usage: node check.mjs <html dir> <screenshot dir> [--json FILE] [--chapters PREFIX] [--only REGEX] [--jobs N]
//   --json FILE       also write {page: [{rule, text}, ...]} to FILE
//   --chapters PREFIX pages whose path starts with PREFIX are chapters (default "notebooks/"; several
//                     prefixes separated by commas)
//   --only REGEX      check only the pages whose path matches REGEX (e.g. "notebooks/04")
//   --skip REGEX      leave out the pages whose path matches REGEX (make test: "^_modules/", checked apart)
//   --jobs N          pages open at once (default 2: this machine has two cores)
// batch mode (tests/test_browser_check.py: the good and the bad fixture sites in one browser session):
//   node check.mjs <dir holding the sites> --no-screenshots --chapters good/notebooks/,bad/notebooks/ --json FILE
//   --no-screenshots  take no screenshots (the screenshot dir may then be left out)
import { chromium } from "playwright-core";
import { spawn } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { inspectPage, panelFigures } from "./rules.mjs";

const argv = process.argv.slice(2);
const option = (name, fallback) => {
  const i = argv.indexOf(name);
  if (i < 0) return fallback;
  const value = argv[i + 1];
  argv.splice(i, 2);
  return value;
};
const jsonOut = option("--json", null);
const chapterPrefixes = option("--chapters", "notebooks/").split(",").filter(Boolean);
const noShots = argv.includes("--no-screenshots");
if (noShots) argv.splice(argv.indexOf("--no-screenshots"), 1);
const only = option("--only", null);
const skip = option("--skip", null);
const jobs = Math.max(1, Number(option("--jobs", "2")));
const root = path.resolve(argv[0] ?? "_build/html");
const shots = path.resolve(argv[1] ?? "_build/screenshots");
const chromiumPath = process.env.CHROMIUM ?? "/usr/bin/chromium";
const port = 8000 + Math.floor(Math.random() * 1000);
const origin = `http://127.0.0.1:${port}`;
const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
// paths of this machine that no page may show (generic ones -- /tmp, /root, /home ... -- are in rules.mjs)
const forbidden = [...new Set([repo, root, process.cwd(), os.homedir(), os.tmpdir()])]
  .filter((p) => p && p !== "/" && p.length > 4)
  .sort((a, b) => b.length - a.length);

function pages(dir, rel = "") {
  const out = [];
  for (const entry of fs.readdirSync(path.join(dir, rel), { withFileTypes: true })) {
    const r = path.join(rel, entry.name);
    if (entry.isDirectory() || (entry.isSymbolicLink() && fs.statSync(path.join(dir, r)).isDirectory())) {
      if (!["_static", "_sources", "_images", ".doctrees"].includes(entry.name)) out.push(...pages(dir, r));
    } else if (entry.name.endsWith(".html")) out.push(r);
  }
  return out.sort();
}

async function waitForServer() {
  for (let i = 0; i < 100; i++) {
    try { await fetch(origin + "/"); return; } catch { await new Promise((r) => setTimeout(r, 100)); }
  }
  throw new Error("local http server did not start");
}

// ------------------------------------------------------------------ the slider rule
const SLIDERS = [
  { kind: "player slider", selector: "input[type=range]" },
  { kind: "ipywidgets slider", selector: ".widget-slider .noUi-handle, .widget-hslider .noUi-handle" },
];

async function sliderState(handle) {
  return handle.evaluate((el) => {
    if (el.tagName === "INPUT") {
      const label = (el.id && document.querySelector(`label[for="${CSS.escape(el.id)}"]`)?.textContent) ||
        el.getAttribute("aria-label") || el.id || "slider";
      return { value: el.value, min: el.min || "0", max: el.max || "100", label: label.trim() };
    }
    const box = el.closest(".widget-slider, .widget-hslider");
    return {
      value: el.getAttribute("aria-valuenow"), min: el.getAttribute("aria-valuemin"),
      max: el.getAttribute("aria-valuemax"), label: box?.querySelector(".widget-label")?.textContent?.trim() || "slider",
    };
  });
}

async function checkSliders(page) {
  const problems = [];
  const moved = [];
  for (const { kind, selector } of SLIDERS) {
    const handle = (await page.$$(selector))[0];
    if (!handle) continue;
    await handle.scrollIntoViewIfNeeded();
    const before = await handle.evaluate(panelFigures);
    const s0 = await sliderState(handle);
    if (!before.length) {
      problems.push({ rule: "slider", text: `${kind} "${s0.label}": no figure in its panel` });
      continue;
    }
    const atMax = Number(s0.value) >= Number(s0.max);
    let changed = false, s1 = s0;
    const visited = [];
    for (const key of atMax ? ["ArrowLeft", "Home"] : ["ArrowRight", "End"]) {
      await handle.focus();
      await page.keyboard.press(key);
      await page.waitForTimeout(400);
      s1 = await sliderState(handle);
      if (!visited.includes(s1.value)) visited.push(s1.value);
      const after = await handle.evaluate(panelFigures);
      if (after.length !== before.length || after.some((a, i) => a !== before[i])) { changed = true; break; }
    }
    if (s1.value === s0.value) {
      problems.push({ rule: "slider", text: `${kind} "${s0.label}": the keyboard did not move it (value ${s0.value})` });
    } else if (!changed) {
      problems.push({ rule: "slider",
        text: `${kind} "${s0.label}" moved from ${s0.value} to ${visited.join(" and ")}: no figure of its panel changed` });
    } else {
      moved.push(kind);
    }
  }
  return { problems, moved };
}

// ------------------------------------------------------------------ one page
async function checkPage(context, rel) {
  const problems = [];
  const started = Date.now();
  const page = await context.newPage();
  // requests to other hosts: Chromium resolves no host but the local server (--host-resolver-rules below),
  // so such a request fails at once; it is reported here (no request interception: it slowed every page)
  page.on("request", (req) => {
    const url = new URL(req.url());
    if (url.origin !== origin && url.protocol !== "data:" && url.protocol !== "blob:") {
      problems.push({ rule: "request", text: `request to another host: ${req.url()}` });
    }
  });
  page.on("requestfailed", (req) => {
    if (new URL(req.url()).origin === origin) {
      problems.push({ rule: "request", text: `failed request: ${req.url()} (${req.failure()?.errorText})` });
    }
  });
  page.on("response", (res) => {
    if (res.status() >= 400) problems.push({ rule: "request", text: `HTTP ${res.status()}: ${res.url()}` });
  });
  page.on("pageerror", (err) => problems.push({ rule: "script", text: `script error: ${err.message}` }));
  // wait for the network to be quiet (as "networkidle", without its fixed 500 ms)
  let inflight = 0, lastActivity = Date.now();
  const busy = () => { inflight += 1; lastActivity = Date.now(); };
  const done = () => { inflight -= 1; lastActivity = Date.now(); };
  page.on("request", busy);
  page.on("requestfinished", done);
  page.on("requestfailed", done);
  await page.goto(`${origin}/${rel}`, { waitUntil: "load" });
  for (let t = Date.now(); Date.now() - t < 15000 && (inflight > 0 || Date.now() - lastActivity < 150);) {
    await page.waitForTimeout(50);
  }
  const report = await page.evaluate(async () => {
    const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
    const hasMath = document.querySelector("span.math, div.math") !== null;
    // MathJax is a deferred script: wait until it has replaced its config object
    for (let i = 0; hasMath && i < 200 && !window.MathJax?.startup?.promise; i++) await sleep(50);
    if (window.MathJax?.startup?.promise) await window.MathJax.startup.promise;
    const images = [...document.querySelectorAll("article img, main img")];
    for (let i = 0; i < 50 && images.some((im) => !im.complete); i++) await sleep(50);
    const broken = images.filter((i) => !(i.complete && i.naturalWidth > 0)).map((i) => i.src.slice(0, 120));
    const views = document.querySelectorAll('script[type="application/vnd.jupyter.widget-view+json"]').length;
    const sel = ".jupyter-widgets.widget-container, .jupyter-widgets.widget-box, .jupyter-widgets.widget-inline-hbox";
    // the widget manager renders asynchronously
    for (let i = 0; i < 100 && document.querySelectorAll(sel).length < views; i++) await sleep(100);
    if (window.MathJax?.startup?.promise) await window.MathJax.startup.promise;
    const rendered = Math.min(views, document.querySelectorAll(sel).length);
    const maths = [...document.querySelectorAll("span.math, div.math")];
    const untypeset = maths.filter((m) => !m.querySelector("mjx-container")).map((m) => m.textContent.slice(0, 60));
    const mathErrors = [...document.querySelectorAll("mjx-merror")].map((e) => e.textContent.slice(0, 60));
    const players = document.querySelectorAll("input[type=range]").length;
    const sliders = document.querySelectorAll(".widget-slider, .widget-hslider").length;
    return { maths: maths.length, untypeset, mathErrors, images: images.length, broken, views, rendered, sliders, players };
  });
  for (const m of report.untypeset) problems.push({ rule: "math", text: `math not typeset: ${m}` });
  for (const m of report.mathErrors) problems.push({ rule: "math", text: `MathJax error: ${m}` });
  for (const src of report.broken) problems.push({ rule: "figure", text: `missing figure: ${src}` });
  if (report.rendered < report.views) {
    problems.push({ rule: "widget", text: `widgets: ${report.views} in page, ${report.rendered} rendered` });
  }
  const tLoaded = Date.now();
  const name = rel.replace(/\.html$/, "").replace(/[\\/]/g, "__");
  // the highlighted source listings of sphinx.ext.viewcode (_modules/) get every rule but no screenshot:
  // about 60 pages of code, half the check's time, nothing on them a screenshot would show that the rules miss
  const listing = rel.split(path.sep).join("/").startsWith("_modules/");
  if (!noShots && !listing) await page.screenshot({ path: path.join(shots, `${name}.png`), fullPage: true });

  // the rules read everything a reader can open: unfold dropdowns and hidden cells first
  await page.evaluate(async () => {
    document.querySelectorAll("details").forEach((d) => { d.open = true; });
    document.querySelectorAll(".toggle-hidden").forEach((e) => e.classList.remove("toggle-hidden"));
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  });
  const tShot = Date.now();
  const isChapter = chapterPrefixes.some((prefix) => rel.split(path.sep).join("/").startsWith(prefix));
  problems.push(...await page.evaluate(inspectPage, { isChapter, forbidden }));
  const tRules = Date.now();
  const sliders = await checkSliders(page);
  problems.push(...sliders.problems);
  await page.close();
  const summary = `${report.maths} math, ${report.images} figures, ${report.rendered}/${report.views} widgets ` +
    `(${report.sliders} sliders, ${report.players} players; moved: ${sliders.moved.join(", ") || "none"}), ` +
    `${((Date.now() - started) / 1000).toFixed(1)} s (load ${((tLoaded - started) / 1000).toFixed(1)}, ` +
    `screenshot ${((tShot - tLoaded) / 1000).toFixed(1)}, rules ${((tRules - tShot) / 1000).toFixed(1)})`;
  const seen = new Set();
  const unique = problems.filter((p) => { const k = p.rule + p.text; return seen.has(k) ? false : seen.add(k); });
  return { summary, problems: unique };
}

// ------------------------------------------------------------------ main
const server = spawn("python3", ["-m", "http.server", String(port), "--bind", "127.0.0.1", "--directory", root],
  { stdio: "ignore" });
let failures = 0, violations = 0;
const results = {};
try {
  await waitForServer();
  if (!noShots) fs.mkdirSync(shots, { recursive: true });
  const browser = await chromium.launch({
    executablePath: chromiumPath,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
      "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage",
      "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1"],
  });
  const list = pages(root).filter((p) => (!only || new RegExp(only).test(p)) && (!skip || !new RegExp(skip).test(p)));
  const byRule = {};
  // check `jobs` pages at a time, print in page order
  const pending = list.map(() => null);
  let next = 0;
  const worker = async () => {
    // one browser context per worker, a new page for each check: the pages share the HTTP cache
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    for (let i = next++; i < list.length; i = next++) {
      try {
        pending[i] = await checkPage(context, list[i]);
      } catch (err) {
        pending[i] = { summary: "the check itself failed", problems: [{ rule: "check", text: String(err).slice(0, 300) }] };
      }
      while (printed < list.length && pending[printed]) report(list[printed], pending[printed++]);
    }
    await context.close();
  };
  let printed = 0;
  const report = (rel, result) => {
    results[rel] = result.problems;
    if (result.problems.length) {
      failures += 1;
      violations += result.problems.length;
      console.log(`FAIL ${rel}: ${result.summary}`);
      for (const p of result.problems) {
        console.log(`     [${p.rule}] ${p.text}`);
        byRule[p.rule] = (byRule[p.rule] ?? 0) + 1;
      }
    } else {
      console.log(`ok   ${rel}: ${result.summary}`);
    }
  };
  await Promise.all(Array.from({ length: Math.min(jobs, list.length) }, worker));
  await browser.close();
  const rules = Object.entries(byRule).map(([r, n]) => `${r} ${n}`).join(", ");
  console.log(`${list.length - failures} passed, ${failures} failed` + (violations ? ` (${violations} violations: ${rules})` : ""));
} finally {
  server.kill();
  if (jsonOut) fs.writeFileSync(jsonOut, JSON.stringify(results, null, 1));
}
process.exit(failures ? 1 : 0);
