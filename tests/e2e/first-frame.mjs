// Speed of the web app in headless Chromium (WebGL2 on SwiftShader), run by `cargo xtask bench`:
// - time from navigation to the first rendered frame, median of 5, for a 2D lesson and a 3D lesson;
// - frames per second while the student orbits a 3D view by dragging (the whole app redraws every
//   frame: UI, the 3D scene through wgpu, the copy into egui's pass).
// - frames per second and the app's CPU per frame while graph_search plays a search on a 500 × 500 grid.
// Prints "first-frame …", "drag-fps …" and "play-fps …" lines for BENCHMARKS.md.
import { startServer } from "./server.mjs";
import { SITE_DIR, inspect, launch, open } from "./browser.mjs";

const server = await startServer(SITE_DIR);
const browser = await launch();
const base = `http://127.0.0.1:${server.port}/index.html`;

async function firstFrame(lesson) {
  const times = [];
  for (let i = 0; i < 5; i++) {
    const { page, context } = await open(browser, `${base}?lesson=${lesson}`);
    // first_frame_ms() is performance.now() (ms since navigation) at the end of the first frame's UI
    // pass, recorded inside the app, so polling here adds nothing to it.
    await page.waitForFunction(() => window.rbotHandle && window.rbotHandle.frame_count() >= 1, null, { timeout: 90_000 });
    times.push(await page.evaluate(() => window.rbotHandle.first_frame_ms()));
    await context.close();
  }
  times.sort((a, b) => a - b);
  console.log(`runs (ms) ${lesson}: ${times.map((t) => t.toFixed(0)).join(", ")}`);
  console.log(`first-frame ${lesson} (navigation → end of the first frame's UI pass, median of 5) | ${times[2].toFixed(0)} ms`);
}

async function dragFps(lesson) {
  const { page, context } = await open(browser, `${base}?lesson=${lesson}`);
  await page.waitForFunction(() => window.rbotHandle && window.rbotHandle.frame_count() >= 3, null, { timeout: 90_000 });
  const view = (await (await inspect(page))()).find((w) => w.role === "Canvas");
  const box = await page.locator("#rbot-canvas").boundingBox();
  const x0 = box.x + view.x + view.w * 0.15;
  const y0 = box.y + view.y + view.h * 0.2;
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  const frames0 = await page.evaluate(() => window.rbotHandle.frame_count());
  const t0 = Date.now();
  // Sweep back and forth for about 3 s, one small move per animation frame.
  let k = 0;
  const cpu = [];
  while (Date.now() - t0 < 3000) {
    const dx = 120 * Math.sin(k / 20);
    await page.mouse.move(x0 + 150 + dx, y0 + 20);
    cpu.push(await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => ok(window.rbotHandle.last_frame_cpu_ms())))));
    k++;
  }
  const finite = cpu.filter(Number.isFinite).sort((a, b) => a - b);
  const cpuMedian = finite.length ? finite[Math.floor(finite.length / 2)] : NaN;
  const frames = (await page.evaluate(() => window.rbotHandle.frame_count())) - frames0;
  const seconds = (Date.now() - t0) / 1000;
  await page.mouse.up();
  await context.close();
  console.log(`drag-fps ${lesson} (frames per second while orbiting the 3D view; median CPU ms of the app per frame) | ${(frames / seconds).toFixed(1)} fps, ${cpuMedian.toFixed(1)} ms CPU`);
}

/** Frames per second and the app's CPU per frame while `lesson` plays (its "Play" button pressed). */
async function playFps(lesson, query) {
  const { page, context } = await open(browser, `${base}?lesson=${lesson}&${query}`);
  await page.waitForFunction(() => window.rbotHandle && window.rbotHandle.frame_count() >= 3, null, { timeout: 90_000 });
  const play = (await (await inspect(page))()).find((w) => w.role === "Button" && (w.label ?? w.value) === "Play");
  const box = await page.locator("#rbot-canvas").boundingBox();
  await page.mouse.click(box.x + play.x + play.w / 2, box.y + play.y + play.h / 2);
  await page.mouse.move(box.x + 5, box.y + 5);
  const frames0 = await page.evaluate(() => window.rbotHandle.frame_count());
  const t0 = Date.now();
  const cpu = [];
  while (Date.now() - t0 < 3000) {
    cpu.push(await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => ok(window.rbotHandle.last_frame_cpu_ms())))));
  }
  const frames = (await page.evaluate(() => window.rbotHandle.frame_count())) - frames0;
  const seconds = (Date.now() - t0) / 1000;
  const finite = cpu.filter(Number.isFinite).sort((a, b) => a - b);
  const median = finite.length ? finite[Math.floor(finite.length / 2)] : NaN;
  await context.close();
  console.log(`play-fps ${lesson} ${query} (frames per second while playing; median CPU ms of the app per frame) | ${(frames / seconds).toFixed(1)} fps, ${median.toFixed(1)} ms CPU`);
}

await firstFrame("manipulability_planar");
await firstFrame("euler_angles");
await dragFps("euler_angles");
await dragFps("rigid_body_velocity");
await dragFps("homogeneous_transforms");
await playFps("graph_search", "random=1,500,500,0.25&alg=dijkstra&speed=20000");
await browser.close();
await server.close();
