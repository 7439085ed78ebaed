// Open every page of the built book in headless Chromium and fail on:
// a request to another host, a failed request, math that MathJax did not
// typeset, a missing figure, a widget that did not render, or a script error.
// Saves a full-page screenshot of each page under _build/screenshots/.
//
// usage: node check.mjs <html dir> <screenshot dir>
import { chromium } from "playwright-core";
import { spawn } from "node:child_process";
import fs from "node:fs";
import path from "node:path";

const root = path.resolve(process.argv[2] ?? "_build/html");
const shots = path.resolve(process.argv[3] ?? "_build/screenshots");
const chromiumPath = process.env.CHROMIUM ?? "/usr/bin/chromium";
const port = 8000 + Math.floor(Math.random() * 1000);
const origin = `http://127.0.0.1:${port}`;

function pages(dir, rel = "") {
  const out = [];
  for (const entry of fs.readdirSync(path.join(dir, rel), { withFileTypes: true })) {
    const r = path.join(rel, entry.name);
    if (entry.isDirectory()) {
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

const server = spawn("python3", ["-m", "http.server", String(port), "--bind", "127.0.0.1", "--directory", root],
  { stdio: "ignore" });
let failures = 0;
try {
  await waitForServer();
  fs.mkdirSync(shots, { recursive: true });
  const browser = await chromium.launch({
    executablePath: chromiumPath,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
      "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage"],
  });
  const list = pages(root);
  for (const rel of list) {
    const problems = [];
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const page = await context.newPage();
    await page.route("**/*", (route) => {
      const url = new URL(route.request().url());
      if (url.origin !== origin && url.protocol !== "data:" && url.protocol !== "blob:") {
        problems.push(`request to another host: ${route.request().url()}`);
        return route.abort();
      }
      return route.continue();
    });
    page.on("requestfailed", (req) => {
      if (new URL(req.url()).origin === origin) problems.push(`failed request: ${req.url()} (${req.failure()?.errorText})`);
    });
    page.on("response", (res) => { if (res.status() >= 400) problems.push(`HTTP ${res.status()}: ${res.url()}`); });
    page.on("pageerror", (err) => problems.push(`script error: ${err.message}`));
    await page.goto(`${origin}/${rel}`, { waitUntil: "load" });
    await page.waitForLoadState("networkidle");
    const report = await page.evaluate(async () => {
      const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
      const hasMath = document.querySelector("span.math, div.math") !== null;
      // MathJax is a deferred script: wait until it has replaced its config object
      for (let i = 0; hasMath && i < 200 && !window.MathJax?.startup?.promise; i++) await sleep(50);
      if (window.MathJax?.startup?.promise) await window.MathJax.startup.promise;
      const images = [...document.querySelectorAll("article img, main img")];
      const broken = images.filter((i) => !(i.complete && i.naturalWidth > 0)).map((i) => i.src);
      const views = document.querySelectorAll('script[type="application/vnd.jupyter.widget-view+json"]').length;
      // the widget manager renders asynchronously
      for (let i = 0; i < 100 && document.querySelectorAll(".jupyter-widgets.widget-container, .jupyter-widgets.widget-box").length < views; i++) {
        await new Promise((r) => setTimeout(r, 100));
      }
      if (window.MathJax?.startup?.promise) await window.MathJax.startup.promise;
      const rendered = document.querySelectorAll(".jupyter-widgets.widget-container, .jupyter-widgets.widget-box").length;
      const maths = [...document.querySelectorAll("span.math, div.math")];
      const untypeset = maths.filter((m) => !m.querySelector("mjx-container")).map((m) => m.textContent.slice(0, 60));
      const mathErrors = [...document.querySelectorAll("mjx-merror")].map((e) => e.textContent.slice(0, 60));
      const sliders = document.querySelectorAll(".widget-slider, .widget-hslider").length;
      return { maths: maths.length, untypeset, mathErrors, images: images.length, broken, views, rendered, sliders };
    });
    for (const m of report.untypeset) problems.push(`math not typeset: ${m}`);
    for (const m of report.mathErrors) problems.push(`MathJax error: ${m}`);
    for (const src of report.broken) problems.push(`missing figure: ${src}`);
    if (report.rendered < report.views) problems.push(`widgets: ${report.views} in page, ${report.rendered} rendered`);
    const name = rel.replace(/\.html$/, "").replace(/[\\/]/g, "__");
    await page.screenshot({ path: path.join(shots, `${name}.png`), fullPage: true });
    await context.close();
    const summary = `${report.maths} math, ${report.images} figures, ${report.rendered}/${report.views} widgets (${report.sliders} sliders)`;
    if (problems.length) {
      failures += 1;
      console.log(`FAIL ${rel}: ${summary}`);
      for (const p of [...new Set(problems)]) console.log(`     ${p}`);
    } else {
      console.log(`ok   ${rel}: ${summary}`);
    }
  }
  await browser.close();
  console.log(`${list.length - failures} passed, ${failures} failed`);
} finally {
  server.kill();
}
process.exit(failures ? 1 : 0);
