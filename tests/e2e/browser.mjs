// Shared helpers of the browser tests: launching Debian's Chromium, opening rbot pages, reading the
// canvas back as pixels, and finding egui widgets through the app's AccessKit inspection.
import { mkdir, writeFile } from "node:fs/promises";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { PNG } from "pngjs";

export const SITE_DIR = process.env.SITE_DIR ?? fileURLToPath(new URL("../../target/site", import.meta.url));
export const ARTIFACTS_DIR = process.env.ARTIFACTS_DIR ?? fileURLToPath(new URL("../../target/e2e-artifacts", import.meta.url));
const CHROMIUM = process.env.CHROMIUM ?? "/usr/bin/chromium";

export function launch() {
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: [
      "--no-sandbox",
      "--use-angle=swiftshader",
      "--enable-unsafe-swiftshader",
      "--ignore-gpu-blocklist",
      "--disable-dev-shm-usage",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      "--no-first-run",
      "--disable-quic",
    ],
  });
}

/** Opens `url` in a fresh 1200 × 800 page, collecting console errors and page errors. */
export async function open(browser, url, { viewport = { width: 1200, height: 800 } } = {}) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const problems = [];
  page.on("console", (m) => {
    if (m.type() === "error") problems.push(`console.error: ${m.text()}`);
  });
  page.on("pageerror", (e) => problems.push(`uncaught: ${e.message}`));
  page.on("requestfailed", (r) => problems.push(`request failed: ${r.url()} (${r.failure()?.errorText})`));
  await page.goto(url, { waitUntil: "load" });
  return { page, context, problems };
}

/** Waits until the page's main handle exists (the app started). */
export async function waitForApp(page) {
  await page.waitForFunction(() => window.rbotHandle !== undefined, null, { timeout: 90_000 });
}

/** Statistics of a PNG: how many distinct colours, and the share of pixels unlike the first one. */
export function pixelStats(png) {
  const img = PNG.sync.read(png);
  const colours = new Set();
  const [r0, g0, b0] = img.data;
  let different = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    const [r, g, b] = [img.data[i], img.data[i + 1], img.data[i + 2]];
    colours.add((r >> 3) << 10 | (g >> 3) << 5 | (b >> 3));
    if (Math.abs(r - r0) + Math.abs(g - g0) + Math.abs(b - b0) > 24) different++;
  }
  return { width: img.width, height: img.height, colours: colours.size, nonBackground: different / (img.width * img.height) };
}

/** Number of pixels that differ between two PNGs of the same size. */
export function pixelDiff(a, b) {
  const ia = PNG.sync.read(a);
  const ib = PNG.sync.read(b);
  if (ia.width !== ib.width || ia.height !== ib.height) return Infinity;
  let n = 0;
  for (let i = 0; i < ia.data.length; i += 4) {
    const d = Math.abs(ia.data[i] - ib.data[i]) + Math.abs(ia.data[i + 1] - ib.data[i + 1]) + Math.abs(ia.data[i + 2] - ib.data[i + 2]);
    if (d > 24) n++;
  }
  return n;
}

/** Screenshots `locator` until it shows a drawn picture (many colours), or times out. */
export async function waitForDrawn(locator, { timeout = 60_000 } = {}) {
  const start = Date.now();
  let stats;
  for (;;) {
    const png = await locator.screenshot();
    stats = pixelStats(png);
    if (stats.colours >= 24 && stats.nonBackground > 0.005) return png;
    if (Date.now() - start > timeout) throw new Error(`the canvas stayed blank: ${JSON.stringify(stats)}`);
    await new Promise((ok) => setTimeout(ok, 250));
  }
}

export async function saveArtifact(name, png) {
  await mkdir(ARTIFACTS_DIR, { recursive: true });
  await writeFile(join(ARTIFACTS_DIR, name), png);
}

/** Turns on the app's widget inspection and returns a function that reads the widgets. */
export async function inspect(page, handleExpr = "window.rbotHandle") {
  await page.evaluate((expr) => eval(expr).enable_inspection(), handleExpr);
  // Nudge a frame so that egui emits its AccessKit tree.
  await page.mouse.move(5, 5);
  await page.mouse.move(6, 6);
  return async () => {
    for (let i = 0; i < 200; i++) {
      const list = JSON.parse(await page.evaluate((expr) => eval(expr).widgets(), handleExpr));
      if (list.length > 0) return list;
      await page.mouse.move(5 + (i % 2), 5);
      await new Promise((ok) => setTimeout(ok, 100));
    }
    throw new Error("the app reported no widgets");
  };
}

/** The widget with this role and label (exactly one). */
export function findWidget(widgets, role, label) {
  const found = widgets.filter((w) => w.role === role && w.label === label);
  if (found.length !== 1) {
    const roles = widgets.filter((w) => w.role === role).map((w) => w.label);
    throw new Error(`expected one ${role} "${label}", found ${found.length}; ${role}s: ${JSON.stringify(roles)}`);
  }
  return found[0];
}
