//! The web entry point: a `#[wasm_bindgen]` handle that starts the app on a canvas.
//!
//! JavaScript (`web/rbot.js`) creates one [`WebHandle`] per canvas and calls
//! [`WebHandle::start`] with the URL query. A panic anywhere shows an overlay with the message (the
//! hook is installed before anything else runs), instead of leaving a frozen canvas.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::Arc;

use egui::mutex::Mutex;
use wasm_bindgen::prelude::*;

use crate::inspect::Inspector;
use crate::{AppOptions, HostFlags, RbotApp};

/// Id of the overlay element the panic hook creates.
const PANIC_OVERLAY_ID: &str = "rbot-panic-overlay";

/// Shows `message` in a fixed overlay at the top of the page (creating it once).
fn show_panic_overlay(message: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    let Some(body) = document.body() else { return };
    let overlay = if let Some(existing) = document.get_element_by_id(PANIC_OVERLAY_ID) {
        existing
    } else {
        let Ok(el) = document.create_element("div") else {
            return;
        };
        el.set_id(PANIC_OVERLAY_ID);
        el.set_class_name("rbot-error-overlay");
        el.set_attribute("role", "alert").ok();
        // Inline style as a fallback when the page does not load rbot.css.
        el.set_attribute(
            "style",
            "position:fixed;left:0;right:0;top:0;z-index:2147483647;padding:12px 16px;\
             background:#5c1a1a;color:#fff;font:14px/1.4 system-ui,sans-serif;white-space:pre-wrap",
        )
        .ok();
        body.append_child(&el).ok();
        el
    };
    overlay.set_text_content(Some(&format!(
        "rbot stopped because of an internal error (a bug — please report it):\n{message}\n\
         Reload the page to start again; a link with your view is in the address bar."
    )));
}

fn install_panic_overlay_hook() {
    static INSTALLED: std::sync::Once = std::sync::Once::new();
    INSTALLED.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            show_panic_overlay(&info.to_string());
            previous(info);
        }));
    });
}

/// A running rbot app on one canvas.
#[wasm_bindgen]
pub struct WebHandle {
    runner: eframe::WebRunner,
    query: Rc<RefCell<String>>,
    flags: Rc<RefCell<Option<Rc<RefCell<HostFlags>>>>>,
    ctx: Rc<RefCell<Option<egui::Context>>>,
    widgets: Arc<Mutex<String>>,
    first_frame_ms: Rc<std::cell::Cell<f64>>,
    base_url: RefCell<String>,
}

#[wasm_bindgen]
impl WebHandle {
    /// Installs the panic overlay hook (first), the console logger and eframe's panic handler.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Self {
        install_panic_overlay_hook();
        eframe::WebLogger::init(log::LevelFilter::Warn).ok();
        Self {
            runner: eframe::WebRunner::new(),
            query: Rc::default(),
            flags: Rc::default(),
            ctx: Rc::default(),
            widgets: Arc::default(),
            first_frame_ms: Rc::new(std::cell::Cell::new(f64::NAN)),
            base_url: RefCell::new(String::new()),
        }
    }

    /// Starts the app on `canvas` with a URL `query` (e.g. `location.search`). `embed` shows a single
    /// widget; `update_url` keeps the page's address bar in sync with the view (for the full app);
    /// `base_url` is the page that "Copy link" points at (default: this page — a course page that
    /// mounts a widget passes the rbot app's own `index.html`).
    ///
    /// The renderer is WebGL2 unless the query has `backend=webgpu`.
    ///
    /// # Errors
    /// If the graphics context cannot be created.
    pub async fn start(
        &self,
        canvas: web_sys::HtmlCanvasElement,
        query: String,
        embed: bool,
        update_url: bool,
        base_url: Option<String>,
    ) -> Result<(), JsValue> {
        let mut web_options = eframe::WebOptions::default();
        let webgpu = rbot_lessons::Query::parse(&query).0.get("backend") == Some("webgpu");
        let mut setup = eframe::egui_wgpu::WgpuSetupCreateNew::without_display_handle();
        setup.instance_descriptor.backends = if webgpu {
            eframe::wgpu::Backends::BROWSER_WEBGPU
        } else {
            eframe::wgpu::Backends::GL
        };
        web_options.wgpu_options.wgpu_setup = eframe::egui_wgpu::WgpuSetup::CreateNew(setup);

        let base_url = base_url
            .or_else(|| {
                let l = web_sys::window()?.location();
                Some(format!("{}{}", l.origin().ok()?, l.pathname().ok()?))
            })
            .unwrap_or_else(|| "index.html".to_owned());
        self.base_url.replace(base_url.clone());
        let query_cell = Rc::clone(&self.query);
        let flags_cell = Rc::clone(&self.flags);
        let ctx_cell = Rc::clone(&self.ctx);
        let widgets = Arc::clone(&self.widgets);
        let first_frame_cell = Rc::clone(&self.first_frame_ms);
        self.runner
            .start(
                canvas,
                web_options,
                Box::new(move |cc| {
                    cc.egui_ctx.add_plugin(Inspector { json: widgets });
                    if let Some(render_state) = cc.wgpu_render_state.as_ref() {
                        rbot_scene::view3d::install(render_state);
                    }
                    ctx_cell.replace(Some(cc.egui_ctx.clone()));
                    install_file_picker(&cc.egui_ctx);
                    let on_change_cell = Rc::clone(&query_cell);
                    let app = RbotApp::new(
                        &cc.egui_ctx,
                        AppOptions {
                            query,
                            embed,
                            base_url,
                            on_query_change: Some(Box::new(move |q| {
                                on_change_cell.replace(q.to_owned());
                                if update_url {
                                    replace_url_query(q);
                                }
                            })),
                        },
                    );
                    query_cell.replace(app.query());
                    if update_url {
                        replace_url_query(&app.query());
                    }
                    let flags = app.host_flags();
                    let first_frame = Rc::clone(&first_frame_cell);
                    flags.borrow_mut().on_first_frame = Some(Box::new(move || {
                        if let Some(p) = web_sys::window().and_then(|w| w.performance()) {
                            first_frame.set(p.now());
                        }
                    }));
                    flags_cell.replace(Some(flags));
                    Ok(Box::new(app))
                }),
            )
            .await
    }

    /// Stops the app and releases the canvas.
    pub fn destroy(&self) {
        self.runner.destroy();
    }

    /// `true` once the app has panicked.
    pub fn has_panicked(&self) -> bool {
        self.runner.has_panicked()
    }

    /// The panic message, if the app has panicked.
    pub fn panic_message(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.message())
    }

    /// The query (without `?`) that reproduces the current view.
    pub fn current_query(&self) -> String {
        self.query.borrow().clone()
    }

    /// The link "Copy link" copies: the base URL given to [`Self::start`] and [`Self::current_query`].
    pub fn share_link(&self) -> String {
        crate::share_link(&self.base_url.borrow(), &self.query.borrow())
    }

    /// Turns on widget inspection (egui's AccessKit output) for tests; see [`Self::widgets`].
    pub fn enable_inspection(&self) {
        if let Some(ctx) = self.ctx.borrow().as_ref() {
            ctx.enable_accesskit();
            ctx.request_repaint();
        }
    }

    /// The widgets of the last frame as JSON (`[]` until [`Self::enable_inspection`]): role, label,
    /// value, numeric value, and bounds `x, y, w, h` in CSS pixels relative to the canvas.
    pub fn widgets(&self) -> String {
        let json = self.widgets.lock().clone();
        if json.is_empty() {
            "[]".to_owned()
        } else {
            json
        }
    }

    /// Frames drawn so far (0 until the first frame).
    pub fn frame_count(&self) -> u32 {
        self.flags
            .borrow()
            .as_ref()
            .map_or(0, |f| u32::try_from(f.borrow().frames).unwrap_or(u32::MAX))
    }

    /// Milliseconds of CPU the app spent on the previous frame (UI pass, tessellation, submitting the
    /// GPU work; not the browser's rasterization), `NaN` before the second frame.
    pub fn last_frame_cpu_ms(&self) -> f32 {
        self.flags
            .borrow()
            .as_ref()
            .map_or(f32::NAN, |f| f.borrow().last_frame_cpu_ms)
    }

    /// `performance.now()` (ms since navigation) at the end of the first frame's UI pass, just before
    /// it is painted; `NaN` until then.
    pub fn first_frame_ms(&self) -> f64 {
        self.first_frame_ms.get()
    }

    /// Test hook: makes the app panic on its next frame, to check the error overlay end to end.
    pub fn panic_on_next_frame(&self) {
        if let Some(flags) = self.flags.borrow().as_ref() {
            flags.borrow_mut().panic_next_frame = true;
        }
        if let Some(ctx) = self.ctx.borrow().as_ref() {
            ctx.request_repaint();
        }
    }
}

/// Replaces the page's query string without reloading or adding a history entry.
fn replace_url_query(query: &str) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let Ok(history) = window.history() else {
        return;
    };
    let location = window.location();
    let path = location.pathname().unwrap_or_default();
    let url = if query.is_empty() {
        path
    } else {
        format!("{path}?{query}")
    };
    history
        .replace_state_with_url(&JsValue::NULL, "", Some(&url))
        .ok();
}

/// Gives the lessons a file dialog: a hidden `<input type=file>` is created and clicked on request
/// (within the user's click, which browsers require), and the chosen file is read asynchronously
/// into the context's [`rbot_lessons::files::FileInbox`] — files over
/// [`rbot_lessons::files::MAX_FILE_BYTES`] are refused before reading.
fn install_file_picker(ctx: &egui::Context) {
    let ctx_for_handler = ctx.clone();
    let handler: rbot_lessons::files::PickHandler = Arc::new(move |accept: &'static str| {
        open_file_dialog(&ctx_for_handler, accept);
    });
    rbot_lessons::files::set_pick_handler(ctx, handler);
}

fn open_file_dialog(ctx: &egui::Context, accept: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    let Ok(input) = document.create_element("input").and_then(|e| {
        e.dyn_into::<web_sys::HtmlInputElement>()
            .map_err(Into::into)
    }) else {
        return;
    };
    input.set_type("file");
    input.set_accept(accept);
    // Attached (but invisible) so that every browser opens the dialog for it.
    let _ = input.style().set_property("display", "none");
    if let Some(body) = document.body() {
        let _ = body.append_child(&input);
    }
    let ctx = ctx.clone();
    let picked = input.clone();
    let on_change = Closure::once(move || {
        picked.remove();
        let Some(file) = picked.files().and_then(|f| f.get(0)) else {
            return;
        };
        let name = file.name();
        let inbox = rbot_lessons::files::FileInbox::global(&ctx);
        let limit = rbot_lessons::files::MAX_FILE_BYTES;
        if file.size() > limit as f64 {
            inbox.push((
                name,
                Err(format!(
                    "the file has {} bytes; the limit is {limit} (5 MB)",
                    file.size()
                )),
            ));
            ctx.request_repaint();
            return;
        }
        wasm_bindgen_futures::spawn_local(async move {
            let bytes = wasm_bindgen_futures::JsFuture::from(file.array_buffer())
                .await
                .map(|buffer| js_sys::Uint8Array::new(&buffer).to_vec())
                .map_err(|e| format!("the browser could not read it ({e:?})"));
            inbox.push((name, rbot_lessons::files::bounded(bytes)));
            ctx.request_repaint();
        });
    });
    input.set_onchange(Some(on_change.as_ref().unchecked_ref()));
    on_change.forget();
    input.click();
}
