// Time from navigation to the first rendered frame of index.html in headless Chromium, median of 5.
// Run by `cargo xtask bench`; prints "first-frame …" for BENCHMARKS.md.
import { startServer } from "./server.mjs";
import { SITE_DIR, launch, open } from "./browser.mjs";

const server = await startServer(SITE_DIR);
const browser = await launch();
const times = [];
for (let i = 0; i < 5; i++) {
  const { page, context } = await open(browser, `http://127.0.0.1:${server.port}/index.html?lesson=manipulability_planar`);
  // frame_count() becomes 1 during the first painted frame; the next animation frame follows its paint.
  const ms = await page.evaluate(
    () =>
      new Promise((resolve) => {
        const poll = () => {
          if (window.rbotHandle && window.rbotHandle.frame_count() >= 1) {
            requestAnimationFrame(() => resolve(performance.now()));
          } else {
            requestAnimationFrame(poll);
          }
        };
        poll();
      }),
  );
  times.push(ms);
  await context.close();
}
await browser.close();
await server.close();
times.sort((a, b) => a - b);
console.log(`runs (ms): ${times.map((t) => t.toFixed(0)).join(", ")}`);
console.log(`first-frame (navigation → first rendered frame, median of 5) | ${times[2].toFixed(0)} ms`);
