// rbot web loader (an ES module; no build step).
//
// Full app:      import { startApp } from "./web/rbot.js"; startApp(canvas);
// One widget:    import { mount } from "https://…/rbot/web/rbot.js";
//                mount("#here", { lesson: "manipulability_planar", state: { robot: "3r", q: [0, 90, 0] } });
// Declaratively: <div data-rbot-lesson="manipulability_planar" data-rbot-state="robot=3r&q=0,90,0"></div>
//                + mountAll()   (or add data-rbot-auto to the <script> tag that loads this file).
// In an iframe:  <iframe src="…/rbot/web/embed.html?lesson=manipulability_planar&q=0,90,0"></iframe>
//
// The wasm module is loaded once per page and shared by every widget on it.

const pkgUrl = new URL("../pkg/rbot_app.js", import.meta.url);
const wasmUrl = new URL("../pkg/rbot_app_bg.wasm", import.meta.url);
let modulePromise = null;

/** Loads and initialises the wasm module (once; a failed load is retried on the next call). */
export function loadModule() {
  if (!modulePromise) {
    modulePromise = import(pkgUrl.href)
      .then(async (m) => {
        await m.default({ module_or_path: wasmUrl });
        return m;
      })
      .catch((e) => {
        modulePromise = null;
        throw e;
      });
  }
  return modulePromise;
}

/** The full app's page, where a widget's "Copy link" points. */
export const appUrl = new URL("../index.html", import.meta.url).href;

/** Shows an error box inside `host` (or over the page), with `message`. */
export function showError(host, message) {
  const box = document.createElement("div");
  box.className = "rbot-error-overlay";
  box.setAttribute("role", "alert");
  box.textContent = `rbot could not start: ${message}`;
  (host ?? document.body).appendChild(box);
  return box;
}

/**
 * Starts rbot on `canvas`. `query` is a URL query ("?lesson=…&…" or without "?"); `embed` shows a
 * single widget without the index; `updateUrl` keeps the page's address bar in sync with the view;
 * `baseUrl` is where "Copy link" points (default: this page).
 * Resolves to the WebHandle (with `current_query()`, `destroy()`, `has_panicked()`,
 * `panic_message()` …).
 */
export async function startApp(canvas, { query = location.search, embed = false, updateUrl = !embed, baseUrl } = {}) {
  const m = await loadModule();
  const handle = new m.WebHandle();
  await handle.start(canvas, query, embed, updateUrl, baseUrl ?? undefined);
  canvas.dataset.rbotStarted = "1";
  return handle;
}

/** Turns widget state into a query string: an object { q: [0, 90, 0], robot: "3r" } or a string. */
export function stateToQuery(state) {
  if (!state) return "";
  if (typeof state === "string") return state.replace(/^\?/, "");
  return Object.entries(state)
    .map(([k, v]) => `${encodeURIComponent(k)}=${Array.isArray(v) ? v.map(encodeURIComponent).join(",") : encodeURIComponent(v)}`)
    .join("&");
}

/**
 * Mounts one widget (a lesson, by id) with its state into `target` (an element or a selector).
 * The element gets a canvas; size it with CSS (default 100% × 560 px, see rbot.css) or pass
 * `width` / `height` (CSS lengths).
 */
export async function mount(target, { lesson, state = "", width, height } = {}) {
  const host = typeof target === "string" ? document.querySelector(target) : target;
  if (!host) throw new Error(`rbot.mount: no element matches ${target}`);
  if (!lesson) throw new Error("rbot.mount: say which lesson to show ({ lesson: \"…\" })");
  host.classList.add("rbot-embed");
  if (width) host.style.width = width;
  if (height) host.style.height = height;
  let canvas = host.querySelector("canvas");
  if (!canvas) {
    canvas = document.createElement("canvas");
    canvas.setAttribute("aria-label", `rbot widget: ${lesson}`);
    host.appendChild(canvas);
  }
  const extra = stateToQuery(state);
  const query = `lesson=${encodeURIComponent(lesson)}&embed=1${extra ? `&${extra}` : ""}`;
  // Mounting again replaces the widget instead of stacking a second app on the same canvas.
  host.rbotHandle?.destroy();
  host.rbotHandle = undefined;
  try {
    const handle = await startApp(canvas, { query, embed: true, updateUrl: false, baseUrl: appUrl });
    host.rbotHandle = handle;
    return handle;
  } catch (e) {
    showError(host, e?.message ?? String(e));
    throw e;
  }
}

/** Mounts every element with a `data-rbot-lesson` attribute under `root`. */
export function mountAll(root = document) {
  const hosts = [...root.querySelectorAll("[data-rbot-lesson]")];
  return Promise.all(
    hosts.map((el) => mount(el, { lesson: el.dataset.rbotLesson, state: el.dataset.rbotState ?? "" }).catch((e) => e)),
  );
}

// <script type="module" src="…/rbot.js" data-rbot-auto></script> mounts the page's widgets.
const self = document.querySelector('script[type="module"][data-rbot-auto]');
if (self && new URL(self.src, location.href).href === import.meta.url) {
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", () => mountAll());
  } else {
    mountAll();
  }
}
