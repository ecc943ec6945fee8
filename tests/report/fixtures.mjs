// SPDX-License-Identifier: BSD-3-Clause
// What every browser test of `rrr-sim report` shares: the result folders the pages are made
// of (made once, before the tests), the browser, and helpers that read what a page draws.
import { before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync, spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";


// Debian's chromium; RRR_CHROMIUM names another (tests/CMakeLists.txt points it nowhere to
// check that a missing browser reads as a skip).
const CHROMIUM = process.env.RRR_CHROMIUM || "/usr/bin/chromium";
export const RRR_SIM = process.env.RRR_SIM || "build/rrr-sim";
export const SCRATCH = path.resolve(process.env.RRR_SCRATCH || "build/tests/tmp/report");
const CI = process.env.CI === "true";
// The paper's run's page stays small enough to mail or attach (interface.md).
export const MAX_PAPER_BYTES = 3_000_000;
// The mechanism is drawn in metres; one pixel of the 640 px wide drawing.
export const PIXEL = 1;
// Short settings (as tests/cli/test_pareto.cpp's) so that a tune takes a second.
export const FAST = ["--set", "trajectory.duration=0.5", "--set", "simulation.output_dt=2e-3",
  "--population", "8", "--generations", "2", "--threads", "1"];
let chromium = null, browser = null, why = "";
try {
  ({ chromium } = await import("playwright-core"));
} catch (e) {
  why = "playwright-core is not installed (scripts/setup.sh --test runs npm ci in tests/report)";
}
if (!why && !fs.existsSync(CHROMIUM)) why = CHROMIUM + " is missing (apt-get install chromium)";
if (why && CI) throw new Error("report browser tests: " + why + " (CI=true)");
export const skip = why ? "report browser tests skipped: " + why : false;
if (skip) console.log(skip);
export function rrr(args) {
  return execFileSync(RRR_SIM, args, { encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });
}

export function readCsv(file) {
  const lines = fs.readFileSync(file, "utf8").trim().split("\n");
  const header = lines[0].split(",");
  const rows = lines.slice(1).map((l) => l.split(",").map(Number));
  const col = (name) => rows.map((r) => r[header.indexOf(name)]);
  return { header, rows, col };
}

/// Linear interpolation of trajectory column v at time t (the full, undecimated samples).
export function at(t, ts, vs) {
  let k = 1;
  while (k < ts.length - 1 && ts[k] < t) k++;
  const w = (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
  return vs[k - 1] + Math.max(0, Math.min(1, w)) * (vs[k] - vs[k - 1]);
}
export const folders = {};
before(async () => {
  if (skip) return;
  fs.rmSync(SCRATCH, { recursive: true, force: true });
  fs.mkdirSync(path.join(SCRATCH, "screenshots"), { recursive: true });
  folders.run = path.join(SCRATCH, "run");
  rrr(["run", "-q", "-o", folders.run]);
  rrr(["report", folders.run]);
  folders.scenarios = path.join(SCRATCH, "scenarios");
  rrr(["run", "-q", "configs/robust.yaml", "--scenarios", "--set", "trajectory.duration=0.5",
    "-o", folders.scenarios]);
  rrr(["report", folders.scenarios]);
  // A run cut short: too few solver steps for 2 s, so a controller stops early (exit 1) and
  // its row's status says where and when.
  folders.failed = path.join(SCRATCH, "failed");
  const failed = spawnSync(RRR_SIM, ["run", "-q", "--set", "simulation.max_steps=450", "-o", folders.failed], { encoding: "utf8" });
  assert.equal(failed.status, 1, "run --set simulation.max_steps=450 fails: " + failed.stderr);
  rrr(["report", folders.failed]);
  folders.tune = path.join(SCRATCH, "tune");
  rrr(["tune", "-q", ...FAST, "-o", folders.tune]);
  rrr(["report", folders.tune, "-o", path.join(SCRATCH, "tune.html")]);
  folders.pareto = path.join(SCRATCH, "pareto");
  rrr(["tune", "-q", ...FAST, "--pareto", "3", "-o", folders.pareto]);
  rrr(["report", folders.pareto]);
  // A tune of the imported controller (Gaussian sets, configs/my_flc.fis): the page draws its
  // own sets and surface.
  folders.flc = path.join(SCRATCH, "flc");
  rrr(["tune", "-q", "configs/my_flc.yaml", ...FAST, "-o", folders.flc]);
  rrr(["report", folders.flc]);
  folders.flcPareto = path.join(SCRATCH, "flc-pareto");
  rrr(["tune", "-q", "configs/my_flc.yaml", ...FAST, "--pareto", "2", "-o", folders.flcPareto]);
  rrr(["report", folders.flcPareto]);
  // Tunes of a fuzzy system's own sets (the paper's fuzzy PD) and rules (the all-middle rule
  // table of configs/rules_middle.yaml), over 1 s (0.5 s leaves no candidate feasible), no
  // hybrid polls (two per gene); population 10: of the rules tune's first 10 candidates one
  // beats the start (of 8, none). The pages draw the tuned sets and rules against the start.
  const SHORT = ["--set", "trajectory.duration=1.0", "--set", "simulation.output_dt=2e-3",
    "--population", "10", "--generations", "2", "--threads", "1", "--set", "tuning.hybrid=none"];
  folders.tuneMf = path.join(SCRATCH, "tune-mf");
  // scaling: auto: the sets are tuned at level 1's scaling (S_ref), as the paper's tune, where
  // the default config's Table 2 scaling leaves no candidate of this short case feasible.
  rrr(["tune", "-q", ...SHORT, "--set", "tuning.genes=mf", "--set", "controllers.1.scaling=auto",
    "-o", folders.tuneMf]);
  rrr(["report", folders.tuneMf]);
  folders.tuneRules = path.join(SCRATCH, "tune-rules");
  rrr(["tune", "-q", "configs/rules_middle.yaml", ...SHORT, "-o", folders.tuneRules]);
  rrr(["report", folders.tuneRules]);
  browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
      "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  });
});
after(async () => { if (browser) await browser.close(); });

/// Opens a page and records every page error, console error and request.
export async function open(file) {
  const page = await browser.newPage({ viewport: { width: 1300, height: 1000 } });
  const problems = [], requests = [];
  page.on("pageerror", (e) => problems.push("page error: " + e.message));
  page.on("console", (m) => { if (m.type() === "error") problems.push("console error: " + m.text()); });
  page.on("request", (r) => requests.push(r.url()));
  await page.goto(pathToFileURL(file).href);
  await page.waitForSelector("table#summary tbody tr");
  return { page, problems, requests };
}

export function clean(o, file) {
  assert.deepEqual(o.problems, [], "errors on " + file);
  const foreign = o.requests.filter((u) => !u.startsWith("file://"));
  assert.deepEqual(foreign, [], "requests other than file:// from " + file);
}

/// The number of drawn paths with a non-empty d in a container.
export async function paths(page, selector) {
  return page.$$eval(selector + " path", (ps) => ps.filter((p) => (p.getAttribute("d") || "").length > 10).length);
}

/// In the page: shows run k of select#run at each of the times ts and returns the drawn
/// mechanism at each, in metres (the drawing's y is -y): legs[i] = [O_i, E_i, C_i], the
/// platform centre P, and the metres a screen pixel is (from the drawing's screen transform).
export async function mechanismAt(page, k, ts) {
  return page.evaluate(([k, ts]) => {
    const select = document.querySelector("select#run"), slider = document.querySelector("input#time");
    if (Number(select.value) !== k) { select.value = String(k); select.dispatchEvent(new Event("change")); }
    const xy = (s) => { const v = s.split(",").map(Number); return [v[0], -v[1]]; };
    return ts.map((t) => {
      slider.value = String(t); slider.dispatchEvent(new Event("input"));
      const legs = [...document.querySelectorAll("svg#mechanism polyline.leg")].map((l) => l.getAttribute("points").trim().split(/\s+/).map(xy));
      const c = document.querySelector("svg#mechanism #platform_centre");
      const m = document.querySelector("svg#mechanism").getScreenCTM();
      return { t, legs, P: [Number(c.getAttribute("cx")), -Number(c.getAttribute("cy"))], metrePerPixel: 1 / Math.hypot(m.a, m.b) };
    });
  }, [k, ts]);
}

/// The runs of select#run: their names (a run folder's NAME/) in the page's order.
export async function runNames(page) {
  return page.$$eval("select#run option", (os) => os.map((o) => o.textContent.replace(/ \(failed\)$/, "")));
}

/// A CSV file with cells set: edit[row][column] = value, a row named by its first cell or its
/// index; the cells set lie left of any quoted cell (split at commas, joined again).
export function editCsv(file, edit) {
  const [header, ...rows] = fs.readFileSync(file, "utf8").trim().split("\n").map((l) => l.split(","));
  rows.forEach((r, k) => {
    const e = edit[r[0]] || edit[k] || {};
    for (const c in e) { assert.ok(header.includes(c), file + ": no column " + c); r[header.indexOf(c)] = String(e[c]); }
  });
  fs.writeFileSync(file, [header, ...rows].map((r) => r.join(",")).join("\n") + "\n");
}

/// Whether two boxes {x, y, width, height} overlap.
export function overlap(a, b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}
