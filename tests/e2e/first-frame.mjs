// Time from navigation to the first rendered frame of index.html in headless Chromium, median of 5.
// Run by `cargo xtask bench`; prints "first-frame …" for BENCHMARKS.md.
import { startServer } from "./server.mjs";
import { SITE_DIR, launch, open } from "./browser.mjs";

const server = await startServer(SITE_DIR);
const browser = await launch();
const times = [];
for (let i = 0; i < 5; i++) {
  const { page, context } = await open(browser, `http://127.0.0.1:${server.port}/index.html?lesson=manipulability_planar`);
  // first_frame_ms() is performance.now() (ms since navigation) at the end of the first frame's UI
  // pass, recorded inside the app, so polling here adds nothing to it.
  await page.waitForFunction(() => window.rbotHandle && window.rbotHandle.frame_count() >= 1, null, { timeout: 90_000 });
  const ms = await page.evaluate(() => window.rbotHandle.first_frame_ms());
  times.push(ms);
  await context.close();
}
await browser.close();
await server.close();
times.sort((a, b) => a - b);
console.log(`runs (ms): ${times.map((t) => t.toFixed(0)).join(", ")}`);
console.log(`first-frame (navigation → end of the first frame's UI pass, median of 5) | ${times[2].toFixed(0)} ms`);
