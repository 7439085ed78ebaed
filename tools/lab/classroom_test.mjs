// The classroom path in a real browser: JupyterLab from the venv, every chapter opened, Run All.
//
// Starts JupyterLab (loopback, random port, random token, throw-away settings and workspaces: no
// autosave, so the chapters on disk are never rewritten), drives Debian's headless Chromium
// (playwright-core of tools/browser) and, per chapter, asserts:
//   - no error output except in cells tagged raises-exception;
//   - every widget view rendered (no "Loading widget", no "Error displaying widget", no model errors);
//   - the first slider of every panel, moved with the keyboard, changes the panel's figure;
//   - no raw MyST visible ({dropdown}, :class:, {footcite}, glue roles shown as keys, unknown directives);
//   - no console errors or page errors (known jupyterlab-myst messages are listed, not counted);
//   - no request to another host.
// JupyterLab's front end is loaded once; each chapter is opened in it (JupyterLab's open command), run, and
// closed without saving. One kernel at a time: each chapter's session is deleted (and its kernel gone) before
// the next opens.
// Screenshots: <shots>/NN-name.png (the whole notebook after Run All, plus one per moved slider).
// The server and any kernel it started are stopped by process id at the end, also on failure.
//
// usage: node tools/lab/classroom_test.mjs [--shots DIR] [notebooks/NN-*.ipynb ...]
// Run it under the notebook lock: flock /tmp/stiffkit-nb.lock node tools/lab/classroom_test.mjs
import { createRequire } from "node:module";
import { spawn } from "node:child_process";
import crypto from "node:crypto";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, "../..");
const require = createRequire(path.join(repo, "tools/browser/package.json"));
const { chromium } = require("playwright-core");

const args = process.argv.slice(2);
let shots = path.join(repo, "_build/screenshots/lab");
const si = args.indexOf("--shots");
if (si >= 0) { shots = path.resolve(args[si + 1]); args.splice(si, 2); }
const chapters = (args.length ? args.map((a) => path.relative(repo, path.resolve(a)))
  : fs.readdirSync(path.join(repo, "notebooks")).filter((f) => /^\d\d-.*\.ipynb$/.test(f)).sort()
    .map((f) => `notebooks/${f}`));
const RUN_TIMEOUT = Number(process.env.LAB_RUN_TIMEOUT ?? 420) * 1000;
const SLIDER_TIMEOUT = 20000;
// LAB_SHOTS=full (make lab-check): each chapter's screenshot is the whole notebook (a viewport as tall as
// it, up to 32000 px: seconds per chapter); LAB_SHOTS=top (make test): the first 900 px; panels always
const FULL_SHOTS = (process.env.LAB_SHOTS ?? "full") !== "top";
const chromiumPath = process.env.CHROMIUM ?? "/usr/bin/chromium";

// jupyterlab-myst logs these while it renders cell by cell; the rendered page is right (MARKUP.md)
const KNOWN_NOISE = [
  // (a same-notebook {ref} logged before its target cell renders: accepted only when the label is in the notebook)
  /^(Could not dispose of renderer|Unable to detach expression renderer) for `/, // {eval} re-render
  /^Failed to load resource: the server responded with a status of 404 .*(\/lab\/api\/(news|listings)|translations)/,
];
// raw MyST that must not be visible in rendered markdown
const RAW = [/\{dropdown\}/, /:class:/, /\{footcite/, /\{cite[:}]/, /\{glue[:}]/, /\{footbibliography\}/,
  /\{bibliography\}/, /```\{/, /\{\{.*\}\}/, /\{admonition\}/, /\{eval\}/, /\{ref\}/, /\{doc\}/, /\{numref\}/,
  /Unknown Directive/i, /Unknown Role/i];

function freePort() { return 20000 + Math.floor(Math.random() * 20000); }
const token = crypto.randomBytes(16).toString("hex");
const port = freePort();
const origin = `http://127.0.0.1:${port}`;
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "stiffkit-lab-"));

// settings: no autosave (the chapters on disk stay as they are), every cell rendered (no windowing),
// timings recorded, no news or update checks (no request to another host)
function settings(dir) {
  const put = (plugin, file, obj) => {
    fs.mkdirSync(path.join(dir, plugin), { recursive: true });
    fs.writeFileSync(path.join(dir, plugin, file), JSON.stringify(obj));
  };
  put("@jupyterlab/docmanager-extension", "plugin.jupyterlab-settings", { autosave: false });
  put("@jupyterlab/notebook-extension", "tracker.jupyterlab-settings", { windowingMode: "none", recordTiming: true });
  put("@jupyterlab/apputils-extension", "notification.jupyterlab-settings", { fetchNews: "false", checkForUpdates: false });
  put("@jupyterlab/extensionmanager-extension", "plugin.jupyterlab-settings", { enabled: false });
}
settings(path.join(tmp, "settings"));

const labArgs = ["lab", "--no-browser", "--ip=127.0.0.1", `--port=${port}`, "--ServerApp.port_retries=0",
  `--IdentityProvider.token=${token}`, `--ServerApp.root_dir=${repo}`, `--LabApp.workspaces_dir=${path.join(tmp, "ws")}`,
  `--LabApp.user_settings_dir=${path.join(tmp, "settings")}`, "--LabApp.expose_app_in_browser=True",
  "--LabApp.news_url=", "--LabApp.extension_manager=readonly"];
if (process.getuid && process.getuid() === 0) labArgs.push("--allow-root");
const logFile = path.join(tmp, "lab.log");
const server = spawn(path.join(repo, ".venv/bin/jupyter"), labArgs, {
  cwd: repo, stdio: ["ignore", fs.openSync(logFile, "w"), fs.openSync(logFile, "a")],
  env: { ...process.env, JUPYTER_CONFIG_DIR: path.join(tmp, "config") },
});

// every process the server started (kernels run in their own sessions, but their parent is the server)
function childPids(pid) {
  const out = [];
  for (const d of fs.readdirSync("/proc")) {
    if (!/^\d+$/.test(d)) continue;
    try {
      const stat = fs.readFileSync(`/proc/${d}/stat`, "utf8");
      const ppid = Number(stat.slice(stat.lastIndexOf(")") + 2).split(" ")[1]);
      if (ppid === pid) out.push(Number(d), ...childPids(Number(d)));
    } catch { /* gone */ }
  }
  return out;
}
function stopAll() {
  const pids = server.pid ? childPids(server.pid) : [];
  for (const p of [...pids, server.pid]) { try { process.kill(p, "SIGTERM"); } catch { /* gone */ } }
  const deadline = Date.now() + 5000;
  while (Date.now() < deadline && [...pids, server.pid].some((p) => { try { process.kill(p, 0); return true; } catch { return false; } })) {
    Atomics.wait(new Int32Array(new SharedArrayBuffer(4)), 0, 0, 100);
  }
  for (const p of [...pids, server.pid]) { try { process.kill(p, "SIGKILL"); } catch { /* gone */ } }
  fs.rmSync(tmp, { recursive: true, force: true });
}
let stopped = false;
function cleanup() { if (!stopped) { stopped = true; stopAll(); } }
process.on("exit", cleanup);
for (const sig of ["SIGINT", "SIGTERM", "SIGHUP"]) process.on(sig, () => { cleanup(); process.exit(130); });

const api = async (p, opts = {}) => {
  const r = await fetch(`${origin}${p}`, { ...opts, headers: { Authorization: `token ${token}`, ...(opts.headers ?? {}) } });
  if (!r.ok && r.status !== 204) throw new Error(`${opts.method ?? "GET"} ${p}: HTTP ${r.status}`);
  return r.status === 204 ? null : r.json();
};
async function waitForServer() {
  for (let i = 0; i < 600; i++) {
    if (server.exitCode !== null) break;
    try { await api("/api/status"); return; } catch { await new Promise((r) => setTimeout(r, 100)); }
  }
  throw new Error(`JupyterLab did not start:\n${fs.readFileSync(logFile, "utf8").slice(-2000)}`);
}
async function shutdownKernels() {
  for (const s of await api("/api/sessions")) await api(`/api/sessions/${s.id}`, { method: "DELETE" });
  for (const k of await api("/api/kernels")) await api(`/api/kernels/${k.id}`, { method: "DELETE" });
  for (let i = 0; i < 100; i++) {
    if ((await api("/api/kernels")).length === 0) return;
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error("a kernel did not shut down");
}

// the state of the open notebook, read from JupyterLab's own models
const readNotebook = () => {
  const nb = window.jupyterapp.shell.currentWidget.content;
  return nb.widgets.map((cell, index) => {
    const m = cell.model;
    const tags = m.getMetadata?.("tags") ?? [];
    const outputs = m.type === "code" ? m.outputs.toJSON() : [];
    const ex = m.getMetadata?.("execution") ?? {};
    const t0 = Date.parse(ex["iopub.execute_input"] ?? ""), t1 = Date.parse(ex["shell.execute_reply"] ?? "");
    return {
      index, type: m.type, tags, plain: m.sharedModel.getSource().replace(/^\(.*\)=\s*$/gm, "").trim().length, first: m.sharedModel.getSource().split("\n").find((l) => l.trim()) ?? "",
      errors: outputs.filter((o) => o.output_type === "error").map((o) => `${o.ename}: ${o.evalue}`.slice(0, 200)),
      widgets: outputs.filter((o) => o.data && o.data["application/vnd.jupyter.widget-view+json"]).length,
      seconds: Number.isFinite(t0) && Number.isFinite(t1) ? (t1 - t0) / 1000 : null,
      // jupyterlab-myst renders a markdown cell into a .myst block (plain JupyterLab: .jp-RenderedMarkdown); the
      // text as shown, without KaTeX's hidden MathML copy of the TeX source
      text: m.type === "markdown" ? (() => {
        const el = cell.node.querySelector(".jp-RenderedMySTMarkdown, .myst, .jp-RenderedMarkdown");
        if (!el) return "";
        const copy = el.cloneNode(true);
        copy.querySelectorAll(".katex-mathml, annotation, script, style").forEach((e) => e.remove());
        return copy.textContent;
      })() : "",
      evalErrors: [...cell.node.querySelectorAll(".myst-RenderedExpressionError")].map((e) => e.innerText.trim().slice(0, 160)),
      mathErrors: [...cell.node.querySelectorAll(".katex-error, mjx-merror")]
        .map((e) => (e.getAttribute("title") || e.innerText).trim().slice(0, 160)),
      prompt: cell.node.querySelector(".jp-InputPrompt")?.innerText ?? "",
    };
  });
};

function figureState(panel) {
  // what the panel shows apart from its controls: images, SVG, canvases, HTML outputs
  return panel.evaluate((el) => {
    const parts = [];
    for (const img of el.querySelectorAll("img")) parts.push(img.currentSrc || img.src);
    for (const svg of el.querySelectorAll("svg")) parts.push(svg.outerHTML.length + ":" + svg.outerHTML.slice(0, 4000));
    for (const c of el.querySelectorAll("canvas")) { try { parts.push(c.toDataURL()); } catch { parts.push("canvas"); } }
    for (const o of el.querySelectorAll(".widget-output, .widget-html-content")) parts.push(o.innerText);
    return parts.join("|");
  });
}

// One page for the whole run: JupyterLab's front end loads once (about 10 s of JavaScript on this machine),
// then every chapter is opened in it with JupyterLab's own "open" command, as a student opens files from
// the file browser. Console messages and page errors go to the chapter that is open.
let current = null;
async function openLab(browser) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  // requests to other hosts: Chromium resolves no host but the server (--host-resolver-rules at launch), so
  // such a request fails at once; it is reported here (no request interception: it slows every request)
  page.on("request", (req) => {
    const url = new URL(req.url());
    if (url.origin !== origin && !["data:", "blob:"].includes(url.protocol)) {
      (current?.problems ?? startupProblems).push(`request to another host: ${url.href}`);
    }
  });
  page.on("console", (msg) => {
    if (msg.type() !== "error") return;
    const text = msg.text();
    const problems = current?.problems ?? startupProblems, noise = current?.noise ?? [];
    const xref = text.match(/^Cross reference target was not found: (\S+)/);
    if (xref) {
      if (current?.labels.has(xref[1])) noise.push(text.slice(0, 160));
      else problems.push(`unresolved cross-reference in JupyterLab: ${xref[1]} (a label in another page: link the file, MARKUP.md rule 6)`);
    } else if (KNOWN_NOISE.some((re) => re.test(text))) noise.push(text.slice(0, 160));
    else problems.push(`console error: ${text.slice(0, 300)}`);
  });
  page.on("pageerror", (err) => (current?.problems ?? startupProblems).push(`page error: ${String(err).slice(0, 300)}`));
  page.on("dialog", (d) => d.dismiss());
  const t0 = Date.now();
  await page.goto(`${origin}/lab?reset&token=${token}`);
  await page.waitForFunction(() => window.jupyterapp?.shell && window.jupyterapp.commands.hasCommand("docmanager:open"),
    null, { timeout: 120000 });
  await page.evaluate(() => window.jupyterapp.started);
  await page.evaluate(() => window.jupyterapp.shell.collapseLeft());   // the notebook at full width, as in the book
  const autosave = await page.evaluate(async () =>
    (await window.jupyterapp.serviceManager.settings.fetch("@jupyterlab/docmanager-extension:plugin")).settings?.autosave);
  if (autosave !== false) throw new Error(`autosave is ${autosave}: the test would write outputs into the chapters; stopping`);
  console.log(`JupyterLab's front end loaded in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  return { context, page };
}
const startupProblems = [];

async function runChapter(page, rel) {
  const name = path.basename(rel, ".ipynb");
  const problems = [], noise = [];
  const source = JSON.parse(fs.readFileSync(path.join(repo, rel), "utf8"));
  const md = source.cells.filter((c) => c.cell_type === "markdown").map((c) => [].concat(c.source).join(""));
  const labels = new Set(md.flatMap((s) => [...s.matchAll(/^\((\S+)\)=\s*$/gm)].map((m) => m[1])));
  current = { problems, noise, labels };
  // roles and directives that jupyterlab-myst shows as bare keys or error boxes (measured, MARKUP.md)
  source.cells.forEach((c, i) => {
    if (c.cell_type !== "markdown") return;
    const s = [].concat(c.source).join("");
    for (const m of s.matchAll(/\{(footcite|cite|cite:p|cite:t|footcite:t|glue|glue:text|glue:math|glue:md|doc|numref|footbibliography|bibliography)\}`?([^`\n]*)`?/g))
      problems.push(`cell ${i}: {${m[1]}} is not rendered by JupyterLab (shows "${m[2] || m[1]}"): use the portable form (MARKUP.md)`);
    for (const m of s.matchAll(/\{ref\}`([^`]*)`/g)) {
      const label = (m[1].match(/<([^>]+)>$/) ?? [null, m[1]])[1];
      if (!labels.has(label)) problems.push(`cell ${i}: {ref}\`${m[1]}\` points outside the notebook: JupyterLab cannot resolve it (MARKUP.md rule 6)`);
    }
  });
  const t0 = Date.now();
  await page.setViewportSize({ width: 1280, height: 900 });
  await page.evaluate((p) => window.jupyterapp.commands.execute("docmanager:open", { path: p, factory: "Notebook" }), rel);
  await page.waitForFunction((p) => {
    const w = window.jupyterapp.shell.currentWidget;
    return w?.context?.path === p && w.sessionContext?.session?.kernel?.status === "idle" && w.content?.widgets?.length > 0;
  }, rel, { timeout: 120000 });
  const opened = Date.now();
  const kernelName = await page.evaluate(() => window.jupyterapp.shell.currentWidget.sessionContext.session.kernel.name);
  await page.evaluate(() => window.jupyterapp.commands.execute("notebook:run-all-cells"));
  try {
    // Done = kernel idle, no [*] prompt, and in the notebook MODEL every code cell has run (an execution
    // count) unless an untagged error stopped Run All. The kernel goes idle for a moment between two
    // cells, and cells outside the view may not show their prompt: neither alone says "finished".
    await page.waitForFunction(() => {
      const w = window.jupyterapp.shell.currentWidget;
      if (w.sessionContext.session?.kernel?.status !== "idle") return false;
      if ([...w.content.node.querySelectorAll(".jp-InputPrompt")].some((p) => p.innerText.includes("*"))) return false;
      const cells = w.content.model.cells;
      let pending = 0, stopped = false;
      for (let i = 0; i < cells.length; i++) {
        const c = cells.get(i);
        if (c.type !== "code") continue;
        if (c.executionCount == null) pending++;
        const tags = (c.getMetadata ? c.getMetadata("tags") : c.metadata?.tags) || [];
        for (let k = 0; k < c.outputs.length; k++)
          if (c.outputs.get(k).type === "error" && !tags.includes("raises-exception")) stopped = true;
      }
      return pending === 0 || stopped;
    }, null, { timeout: RUN_TIMEOUT, polling: 500 });
  } catch {
    problems.push(`Run All did not finish within ${RUN_TIMEOUT / 1000} s`);
  }
  const ran = Date.now();
  // widget views and markdown re-render: wait until no widget says "Loading widget" (at most 3 s)
  await page.waitForTimeout(300);
  await page.waitForFunction(() => !window.jupyterapp.shell.currentWidget.content.node.innerText.includes("Loading widget"),
    null, { timeout: 3000, polling: 100 }).catch(() => {});
  const cells = await page.evaluate(readNotebook);

  for (const c of cells) {
    if (c.errors.length && !c.tags.includes("raises-exception")) problems.push(`cell ${c.index} (${c.first.slice(0, 60)}): ${c.errors.join("; ")}`);
    if (c.type === "code" && c.prompt.includes("[ ]") && !problems.some((p) => p.startsWith("Run All")))
      problems.push(`cell ${c.index} did not run (${c.first.slice(0, 60)})`);
    if (c.type === "markdown" && c.plain > 0 && !c.text.trim()) problems.push(`cell ${c.index}: markdown not rendered (${c.first.slice(0, 60)})`);
    for (const re of RAW) {
      const m = c.text.match(re);
      if (m) problems.push(`cell ${c.index}: raw MyST visible: "${c.text.slice(Math.max(0, m.index - 30), m.index + 40).replace(/\s+/g, " ")}"`);
    }
    for (const e of c.evalErrors) problems.push(`cell ${c.index}: an {eval} number failed in JupyterLab: ${e}`);
    for (const e of c.mathErrors) problems.push(`cell ${c.index}: math JupyterLab (KaTeX) cannot typeset: ${e}`);
  }
  const bodyText = await page.evaluate(() => window.jupyterapp.shell.currentWidget.content.node.innerText);
  for (const bad of ["Loading widget", "Error displaying widget", "model not found", "Failed to load model class"]) {
    if (bodyText.includes(bad)) problems.push(`widget not rendered: "${bad}" visible`);
  }

  // panels: every widget view with a slider; move its first slider with the keyboard
  const areas = page.locator(".jp-Cell .jp-OutputArea-output:has(.jupyter-widgets)");
  const nAreas = await areas.count();
  const sliderReport = [];
  for (let i = 0; i < nAreas; i++) {
    const area = areas.nth(i);
    const slider = area.locator(".widget-slider [role='slider'], .widget-slider .noUi-handle, input[type='range']").first();
    if ((await slider.count()) === 0) continue;
    await area.scrollIntoViewIfNeeded();
    const before = await figureState(area);
    const value = area.locator(".widget-readout").first();
    const readBefore = (await value.count()) ? await value.innerText().catch(() => "") : "";
    await slider.focus();
    const t = Date.now();
    await page.keyboard.press("ArrowRight");
    let changed = false;
    while (Date.now() - t < SLIDER_TIMEOUT) {
      await page.waitForTimeout(100);
      if ((await figureState(area)) !== before) { changed = true; break; }
    }
    const dt = Date.now() - t;
    const readAfter = (await value.count()) ? await value.innerText().catch(() => "") : "";
    await area.screenshot({ path: path.join(shots, `${name}-panel${i + 1}.png`) }).catch(() => {});
    sliderReport.push(`panel ${i + 1}: ${changed ? `figure changed after ${dt} ms` : "figure did NOT change"} (readout ${readBefore} -> ${readAfter})`);
    if (!changed) problems.push(`panel ${i + 1}: moving its first slider with the keyboard did not change its figure within ${SLIDER_TIMEOUT / 1000} s`);
  }

  // the whole notebook in one picture: a viewport as tall as the notebook (LAB_SHOTS=top: its first screen)
  const h = await page.evaluate(() => {
    const nb = window.jupyterapp.shell.currentWidget.content.node;
    const cands = [nb, nb.closest(".jp-WindowedPanel-outer"), nb.querySelector(".jp-WindowedPanel-outer"),
      nb.querySelector(".jp-WindowedPanel-inner"), nb.parentElement].filter(Boolean);
    for (const e of cands) e.scrollTop = 0;  // from the top: the title first
    return Math.max(...cands.map((e) => e.scrollHeight));
  });
  if (FULL_SHOTS) {
    await page.setViewportSize({ width: 1280, height: Math.min(Math.max(900, h + 150), 32000) });
    await page.waitForTimeout(800);
  }
  await page.screenshot({ path: path.join(shots, `${name}.png`) });
  const checked = Date.now();

  const slow = cells.filter((c) => c.seconds !== null && c.seconds > 5).map((c) => `cell ${c.index} ${c.seconds.toFixed(1)} s (${c.first.slice(0, 50)})`);
  // close the notebook without saving (autosave is off; its outputs are not written) and stop its kernel
  await page.evaluate(async () => {
    const w = window.jupyterapp.shell.currentWidget;
    w.context.model.dirty = false;
    w.dispose();
  });
  await shutdownKernels();
  current = null;
  return { name, kernelName, problems, noise, sliderReport, slow, openS: (opened - t0) / 1000, runS: (ran - opened) / 1000,
    checkS: (checked - ran) / 1000, closeS: (Date.now() - checked) / 1000 };
}

let failures = 0;
const started = Date.now();
try {
  fs.mkdirSync(shots, { recursive: true });
  await waitForServer();
  const browser = await chromium.launch({
    executablePath: chromiumPath,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
      "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage",
      "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1"],
  });
  const { page } = await openLab(browser);
  for (const p of startupProblems) { console.log(`FAIL JupyterLab start: ${p}`); failures++; }
  for (const rel of chapters) {
    let r;
    try {
      r = await runChapter(page, rel);
    } catch (err) {
      r = { name: path.basename(rel), problems: [`test error: ${String(err).slice(0, 400)}`], noise: [], sliderReport: [], slow: [], openS: 0, runS: 0 };
      await page.evaluate(() => {
        for (const w of [...window.jupyterapp.shell.widgets("main")]) { if (w.context) w.context.model.dirty = false; w.dispose(); }
      }).catch(() => {});
      await shutdownKernels().catch(() => {});
      current = null;
    }
    const ok = r.problems.length === 0;
    if (!ok) failures++;
    console.log(`${ok ? "ok  " : "FAIL"} ${r.name}: opened in ${r.openS.toFixed(1)} s, Run All ${r.runS.toFixed(1)} s, ` +
      `checks and screenshots ${(r.checkS ?? 0).toFixed(1)} s, closed in ${(r.closeS ?? 0).toFixed(1)} s, kernel ${r.kernelName ?? "?"}`);
    for (const s of r.sliderReport) console.log(`       ${s}`);
    if (r.slow.length) console.log(`       cells over 5 s: ${r.slow.join("; ")}`);
    for (const p of r.problems) console.log(`     - ${p}`);
    if (r.noise.length) console.log(`       (${r.noise.length} known jupyterlab-myst console messages ignored, e.g. "${r.noise[0]}")`);
  }
  await browser.close();
} catch (err) {
  console.log(`FAIL classroom test: ${err.stack ?? err}`);
  failures++;
} finally {
  cleanup();
}
console.log(`classroom test: ${chapters.length - failures} passed, ${failures} failed (${((Date.now() - started) / 1000).toFixed(0)} s; screenshots in ${path.relative(repo, shots)}/)`);
process.exit(failures ? 1 : 0);
