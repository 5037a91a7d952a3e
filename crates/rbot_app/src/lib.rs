//! # rbot_app — the thin shell around the lessons
//!
//! [`RbotApp`] is an [`eframe::App`]: a header, the lesson index grouped by chapter, and the current
//! lesson from `rbot_lessons`. It routes the URL query (`?lesson=<id>&…`) to the lesson, reports every
//! parameter it had to ignore, and tells its host (the web page or a test) whenever the state's query
//! changes so that the address bar always reproduces what is on screen.
//!
//! The same app runs natively (`src/main.rs`), on the web (`web.rs`, a `#[wasm_bindgen]` handle that
//! starts it on a canvas) and in `egui_kittest` tests.
//!
//! App-level URL parameters: `lesson=<id>` (which lesson; none shows the index), `embed=1` (a single
//! widget without the index, for course pages), `backend=webgl|webgpu` (the web renderer, WebGL2 by
//! default; read by the web handle before start, validated and kept in links here).
//!
//! ## Conventions
//! - The shell owns no mathematics and no lesson state: lessons come from the registry
//!   (`rbot_lessons::all_lessons`), and what a lesson shows is the lesson's business.
//! - Bad input in the URL never panics: it becomes a [`ParamIssue`] shown in the banner, and the
//!   lesson keeps its defaults. The only deliberate panic is the host's test of its error overlay.
//!
//! ## Modules, one concern each
//! - this file: [`RbotApp`] (its state, [`RbotApp::new`], the frame layout [`RbotApp::frame_ui`]),
//!   [`AppOptions`], [`HostFlags`] and the [`eframe::App`] impl;
//! - `routing`: the URL query → lesson and parameters ([`RbotApp::apply_query`]) and back
//!   ([`RbotApp::query`], [`RbotApp::link`], [`share_link`], [`APP_KEYS`]);
//! - `header`: the header bar (index toggle, where the lesson sits, theme, "Copy link", "Reset");
//! - `index`: the lesson index by chapter and the home page;
//! - `banner`: the ignored-parameter banner and embed mode's unknown-widget notice;
//! - `web` (wasm only): the bridge to the page — the `WebHandle` that starts the app on a canvas,
//!   the address bar, the panic overlay, the file dialog and the test hooks; `inspect` (wasm only):
//!   the AccessKit tree as JSON for the browser tests.

use std::cell::RefCell;
use std::rc::Rc;

use egui::Ui;
use rbot_lessons::{Lesson, ParamIssue};

mod banner;
mod header;
mod index;
#[cfg(target_arch = "wasm32")]
mod inspect;
mod routing;
#[cfg(target_arch = "wasm32")]
mod web;

pub use routing::{APP_KEYS, share_link};

/// Below this width (points) the index is hidden while a lesson is open, unless asked for.
const NARROW_WIDTH: f32 = 700.0;

/// Called with the new query (without `?`) whenever the view's query changes.
pub type QueryCallback = Box<dyn FnMut(&str)>;

/// How the app is started.
pub struct AppOptions {
    /// The URL query to start from (with or without `?`).
    pub query: String,
    /// Single-widget mode for course pages: no index, a compact header. Also set by `embed=1`.
    pub embed: bool,
    /// The address the "Copy link" button prefixes to the query, e.g.
    /// `https://example.org/rbot/index.html`.
    pub base_url: String,
    /// Called with the new query (without `?`) whenever the state's query changes.
    pub on_query_change: Option<QueryCallback>,
}

impl Default for AppOptions {
    fn default() -> Self {
        Self {
            query: String::new(),
            embed: false,
            base_url: "index.html".to_owned(),
            on_query_change: None,
        }
    }
}

/// State shared with the host (the web handle's test and benchmark hooks).
#[derive(Default)]
pub struct HostFlags {
    /// Panic on the next frame (to test the panic overlay end to end).
    pub panic_next_frame: bool,
    /// Frames drawn so far (the first-frame benchmark waits for 1).
    pub frames: u64,
    /// Called once, at the end of the first frame's UI pass (just before it is painted).
    pub on_first_frame: Option<Box<dyn FnOnce()>>,
    /// Milliseconds of CPU the previous frame took in the app (eframe's `cpu_usage`: the UI pass,
    /// tessellation and handing the frame to the GPU), `NaN` until known — for the benchmarks.
    pub last_frame_cpu_ms: f32,
}

/// The rbot app: lesson index and current lesson.
pub struct RbotApp {
    lessons: Vec<Box<dyn Lesson>>,
    current: Option<usize>,
    embed: bool,
    backend: Option<&'static str>,
    issues: Vec<ParamIssue>,
    unknown_lesson: Option<String>,
    base_url: String,
    last_query: String,
    on_query_change: Option<QueryCallback>,
    show_index: bool,
    /// On narrow screens the index covers the lesson, so it is closed until asked for.
    show_index_narrow: bool,
    flags: Rc<RefCell<HostFlags>>,
}

impl RbotApp {
    /// Creates the app, installs rbot's fonts and applies `options.query`.
    pub fn new(ctx: &egui::Context, options: AppOptions) -> Self {
        rbot_scene::fonts::install(ctx);
        let AppOptions {
            query,
            embed,
            base_url,
            on_query_change,
        } = options;
        let mut app = Self {
            lessons: rbot_lessons::all_lessons(),
            current: None,
            embed,
            backend: None,
            issues: Vec::new(),
            unknown_lesson: None,
            base_url,
            last_query: String::new(),
            on_query_change,
            show_index: true,
            show_index_narrow: false,
            flags: Rc::new(RefCell::new(HostFlags {
                last_frame_cpu_ms: f32::NAN,
                ..HostFlags::default()
            })),
        };
        app.apply_query(&query);
        app.last_query = app.query();
        app
    }

    /// The flags a host can set (see [`HostFlags`]).
    pub fn host_flags(&self) -> Rc<RefCell<HostFlags>> {
        Rc::clone(&self.flags)
    }

    /// The parameters ignored when the current query was applied.
    pub fn issues(&self) -> &[ParamIssue] {
        &self.issues
    }

    /// The id of the open lesson, if any.
    pub fn current_lesson_id(&self) -> Option<&'static str> {
        self.current.map(|i| self.lessons[i].id())
    }

    /// `true` in single-widget (embed) mode.
    pub fn is_embed(&self) -> bool {
        self.embed
    }

    /// Draws one frame of the app into `ui` (everything [`eframe::App::ui`] does, without eframe, so
    /// that tests and hosts can embed it).
    ///
    /// # Panics
    /// Only on purpose: when the host set [`HostFlags::panic_next_frame`] to test its error overlay.
    pub fn frame_ui(&mut self, ui: &mut Ui) {
        {
            let mut flags = self.flags.borrow_mut();
            if std::mem::take(&mut flags.panic_next_frame) {
                drop(flags);
                panic!("rbot test panic: the host asked for a panic to check the error overlay");
            }
            flags.frames += 1;
        }
        self.frame_contents(ui);
        if let Some(hook) = self.flags.borrow_mut().on_first_frame.take() {
            hook();
        }
    }

    fn frame_contents(&mut self, ui: &mut Ui) {
        let dt = f64::from(ui.input(|i| i.stable_dt)).min(0.1);
        if let Some(i) = self.current
            && self.lessons[i].step(dt)
        {
            ui.ctx().request_repaint();
        }

        let narrow = ui.available_width() < NARROW_WIDTH;
        egui::Panel::top("rbot_header").show(ui, |ui| self.header_ui(ui, narrow));
        let show_index = if narrow && self.current.is_some() {
            self.show_index_narrow
        } else {
            self.show_index
        };
        if !self.embed && show_index {
            egui::Panel::left("rbot_index")
                .resizable(true)
                .default_size(230.0)
                .show(ui, |ui| self.index_ui(ui));
        }
        egui::CentralPanel::default().show(ui, |ui| {
            self.issues_ui(ui);
            match self.current {
                Some(i) => self.lessons[i].ui(ui),
                None if self.embed => self.unknown_widget_ui(ui),
                None => self.home_ui(ui),
            }
        });

        let query = self.query();
        if query != self.last_query {
            if let Some(callback) = &mut self.on_query_change {
                callback(&query);
            }
            self.last_query = query;
        }
    }
}

impl eframe::App for RbotApp {
    fn ui(&mut self, ui: &mut Ui, frame: &mut eframe::Frame) {
        self.flags.borrow_mut().last_frame_cpu_ms =
            frame.info().cpu_usage.map_or(f32::NAN, |s| s * 1000.0);
        self.frame_ui(ui);
    }
}
