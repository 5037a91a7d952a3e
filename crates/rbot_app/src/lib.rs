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

use std::cell::RefCell;
use std::rc::Rc;

use egui::{RichText, Ui};
use rbot_lessons::url_state::{Query, encode};
use rbot_lessons::widgets::{Notice, notice_ui};
use rbot_lessons::{Chapter, Lesson, ParamIssue};

#[cfg(target_arch = "wasm32")]
mod inspect;
#[cfg(target_arch = "wasm32")]
mod web;

/// Below this width (points) the index is hidden while a lesson is open, unless asked for.
const NARROW_WIDTH: f32 = 700.0;

/// URL parameters the app itself reads (lessons read the rest).
pub const APP_KEYS: &[&str] = &["lesson", "embed", "backend"];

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

    /// Routes a URL query: picks the lesson, applies its parameters, and collects every parameter
    /// that was ignored (malformed, out of range, unknown) with the reason.
    pub fn apply_query(&mut self, query: &str) {
        let (query, mut issues) = Query::parse(query);
        self.unknown_lesson = None;
        if let Some(v) = query.get("embed") {
            match v {
                "1" | "true" => self.embed = true,
                "0" | "false" => self.embed = false,
                _ => issues.push(ParamIssue::new("embed", v, "must be 0 or 1")),
            }
        }
        self.backend = match query.get("backend") {
            None => None,
            Some("webgl") => Some("webgl"),
            Some("webgpu") => Some("webgpu"),
            Some(v) => {
                issues.push(ParamIssue::new(
                    "backend",
                    v,
                    "must be webgl or webgpu; WebGL2 is used",
                ));
                None
            }
        };
        self.current = match query.get("lesson") {
            None | Some("") => None,
            Some(id) => {
                let found = self.lessons.iter().position(|l| l.id() == id);
                if found.is_none() {
                    self.unknown_lesson = Some(id.to_owned());
                    issues.push(ParamIssue::new(
                        "lesson",
                        id,
                        "there is no lesson with this id",
                    ));
                }
                found
            }
        };
        let lesson_keys: &[&str] = match self.current {
            Some(i) => {
                let lesson = &mut self.lessons[i];
                issues.extend(lesson.apply_query(&query));
                lesson.query_keys()
            }
            None => &[],
        };
        for (key, value) in query.pairs() {
            if !APP_KEYS.contains(&key.as_str()) && !lesson_keys.contains(&key.as_str()) {
                let reason = if self.current.is_some() {
                    "this lesson has no such parameter"
                } else {
                    "no lesson is open, so lesson parameters do not apply"
                };
                issues.push(ParamIssue::new(key, value, reason));
            }
        }
        self.issues = issues;
    }

    /// The query reproducing what is on screen: `lesson=<id>&<lesson state>` (plus `embed=1` in
    /// embed mode and the `backend` if one was chosen), or empty on the index page.
    pub fn query(&self) -> String {
        let Some(i) = self.current else {
            return self.backend.map_or_else(String::new, |b| {
                encode(&[("backend".to_owned(), b.to_owned())])
            });
        };
        let lesson = &self.lessons[i];
        let mut pairs = vec![("lesson".to_owned(), lesson.id().to_owned())];
        if self.embed {
            pairs.push(("embed".to_owned(), "1".to_owned()));
        }
        if let Some(backend) = self.backend {
            pairs.push(("backend".to_owned(), backend.to_owned()));
        }
        pairs.extend(lesson.to_query());
        encode(&pairs)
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

    fn open(&mut self, index: Option<usize>) {
        self.show_index_narrow = false;
        if self.current != index {
            self.current = index;
            self.issues.clear();
            self.unknown_lesson = None;
        }
    }

    /// The link the "Copy link" button copies: [`share_link`] of the base URL and [`Self::query`].
    pub fn link(&self) -> String {
        share_link(&self.base_url, &self.query())
    }

    fn header_ui(&mut self, ui: &mut Ui, narrow: bool) {
        ui.horizontal(|ui| {
            if !self.embed {
                let open = if narrow && self.current.is_some() {
                    &mut self.show_index_narrow
                } else {
                    &mut self.show_index
                };
                if ui
                    .selectable_label(*open, "☰")
                    .on_hover_text("Show or hide the lesson index")
                    .clicked()
                {
                    *open = !*open;
                }
                if ui
                    .link(RichText::new("rbot").strong())
                    .on_hover_text("Home: all lessons")
                    .clicked()
                {
                    self.open(None);
                }
            }
            if let Some(i) = self.current {
                let lesson = &self.lessons[i];
                if !self.embed {
                    ui.label(RichText::new("›").weak());
                    ui.label(RichText::new(lesson.chapter().heading()).weak());
                    ui.label(RichText::new("›").weak());
                }
                ui.label(RichText::new(lesson.title()).strong());
            }
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                theme_ui(ui);
                if self.current.is_some() {
                    let link = self.link();
                    if ui
                        .button("Copy link")
                        .on_hover_text(format!("Copy a link to exactly this view:\n{link}"))
                        .clicked()
                    {
                        ui.ctx().copy_text(link);
                    }
                    if ui
                        .button("Reset")
                        .on_hover_text("Return this lesson to its starting state")
                        .clicked()
                        && let Some(i) = self.current
                    {
                        self.lessons[i].reset();
                        self.issues.clear();
                    }
                }
            });
        });
    }

    /// Indices of the lessons of `chapter`, in registry order.
    fn lessons_in(&self, chapter: Chapter) -> Vec<usize> {
        (0..self.lessons.len())
            .filter(|&i| self.lessons[i].chapter() == chapter)
            .collect()
    }

    fn index_ui(&mut self, ui: &mut Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            for chapter in Chapter::ALL {
                let in_chapter = self.lessons_in(chapter);
                if in_chapter.is_empty() {
                    continue;
                }
                egui::CollapsingHeader::new(chapter.heading())
                    .default_open(true)
                    .show(ui, |ui| {
                        for i in in_chapter {
                            let lesson = &self.lessons[i];
                            let response = ui
                                .selectable_label(self.current == Some(i), lesson.title())
                                .on_hover_text(lesson.summary());
                            if response.clicked() {
                                self.open(Some(i));
                            }
                        }
                    });
            }
        });
    }

    fn home_ui(&mut self, ui: &mut Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            ui.heading("rbot — robot motion planning, manipulation and control");
            ui.label(
                "Interactive lessons for the course: move the sliders, watch the mathematics respond, \
                 and check your answers. Every view has a link that reproduces it exactly.",
            );
            ui.add_space(8.0);
            for chapter in Chapter::ALL {
                let in_chapter = self.lessons_in(chapter);
                if in_chapter.is_empty() {
                    continue;
                }
                ui.add_space(6.0);
                ui.label(RichText::new(chapter.heading()).heading().size(18.0));
                for i in in_chapter {
                    let lesson = &self.lessons[i];
                    let (title, summary) = (lesson.title(), lesson.summary());
                    ui.group(|ui| {
                        ui.set_width(ui.available_width().min(640.0));
                        if ui.link(RichText::new(title).strong()).clicked() {
                            self.open(Some(i));
                        }
                        ui.label(summary);
                    });
                }
            }
        });
    }

    fn issues_ui(&mut self, ui: &mut Ui) {
        if self.issues.is_empty() {
            return;
        }
        let mut text = String::from("Some URL parameters could not be used; defaults were kept:");
        for issue in &self.issues {
            text.push_str("\n• ");
            text.push_str(&issue.to_string());
        }
        ui.horizontal(|ui| {
            notice_ui(ui, Notice::Error, &text);
        });
        if ui.small_button("Dismiss").clicked() {
            self.issues.clear();
        }
        ui.add_space(4.0);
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
                None if self.embed => {
                    let ids: Vec<&str> = self.lessons.iter().map(|l| l.id()).collect();
                    let what = self.unknown_lesson.as_deref().map_or_else(
                        || "No widget was named".to_owned(),
                        |id| format!("There is no widget “{id}”"),
                    );
                    notice_ui(
                        ui,
                        Notice::Error,
                        &format!("{what}. Available widgets: {}.", ids.join(", ")),
                    );
                }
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

/// A link to a view: `base?query`, or just `base` for the index page (empty query).
///
/// ```
/// assert_eq!(rbot_app::share_link("https://x/index.html", "lesson=a"), "https://x/index.html?lesson=a");
/// assert_eq!(rbot_app::share_link("index.html", ""), "index.html");
/// ```
pub fn share_link(base_url: &str, query: &str) -> String {
    if query.is_empty() {
        base_url.to_owned()
    } else {
        format!("{base_url}?{query}")
    }
}

/// Light / dark / follow-the-system buttons (text only: the course fonts have no emoji).
fn theme_ui(ui: &mut Ui) {
    let mut preference = ui.ctx().options(|o| o.theme_preference);
    let before = preference;
    for (value, label) in [
        (egui::ThemePreference::System, "System"),
        (egui::ThemePreference::Light, "Light"),
        (egui::ThemePreference::Dark, "Dark"),
    ]
    .into_iter()
    .rev()
    {
        ui.selectable_value(&mut preference, value, label)
            .on_hover_text("Colour theme");
    }
    if preference != before {
        ui.ctx().set_theme(preference);
    }
}

impl eframe::App for RbotApp {
    fn ui(&mut self, ui: &mut Ui, frame: &mut eframe::Frame) {
        self.flags.borrow_mut().last_frame_cpu_ms =
            frame.info().cpu_usage.map_or(f32::NAN, |s| s * 1000.0);
        self.frame_ui(ui);
    }
}
