//! # rbot_lessons — the teaching content of rbot
//!
//! Every lesson is one module behind the [`Lesson`] trait and is listed once in [`registry`]. A lesson
//! owns its state, draws its own UI into an [`egui::Ui`], and turns its state into URL parameters and
//! back. All mathematics comes from `rbot_core`; all drawing helpers from `rbot_scene`. This crate
//! depends on egui and egui_plot but never on eframe, so the same lessons run in the app, in an
//! embedded widget and in `egui_kittest` tests.
//!
//! ## Conventions
//! - Shown to students: angles in degrees (radians inside), twists and screws as `[ω; v]`, angular
//!   part first — said wherever one is shown.
//! - A lesson's whole state is in its struct (`Default` is a first visit) and round-trips through
//!   the URL: `apply_query(to_query())` on a fresh lesson reproduces it with no issue. A bad
//!   parameter becomes a [`ParamIssue`] with the reason, never a panic, and the default is kept.
//! - Singular and degenerate cases are shown as what they are (exact zeros, `∞`, "no solution"),
//!   never hidden `NaN`s; sizes a student can type are bounded with a message.
//! - A lesson module is one file until it passes about 800 lines, then a folder with the same parts
//!   in every folder: `mod.rs` (doc with the URL parameters, struct, `impl Lesson`), `model.rs`,
//!   `state.rs` (URL state), `panel.rs` (controls and values), `scene.rs` (the view),
//!   `exercise.rs`, `tests.rs`, and a file named for any further large concern. No file under
//!   [`lessons`] keeps more than about 1 000 lines.
//! - What two lessons need is written once, in the shared modules below.
//!
//! ## Modules
//! - [`lessons`]: one module per lesson (see [`registry::all_lessons`] for the list, in course order).
//! - [`registry`]: the one list; the app's index, the URL router, the embed loader and the snapshot
//!   test all read it.
//! - [`url_state`]: bounded query parsing ([`Query`], [`ParamIssue`]) and the readers and writer of
//!   numbers, vectors, angles in degrees, choices and flags.
//! - [`playback`]: [`playback::Playback`], the play head of a recorded run (searches, planners,
//!   simulations), and [`playback::Clock`], a continuous animation time.
//! - [`exercise`]: self-checking exercises and [`exercise::ExerciseSeed`] (`seed=`, "New exercise").
//! - [`widgets`] and [`format`](mod@format): matrices, equations with live numbers, labelled values, tables,
//!   legends, notices; how numbers are written.
//! - [`layout`]: the two-pane layout (side panel and view when wide, one column when narrow).
//! - [`space`]: the 3D lessons' conversions to `rbot_scene`, the camera parameter and
//!   [`space::show_view`], the seeded generator.
//! - [`robot_view`]: the chapter-4 lessons' robot picker, joint sliders, `robot=` / `q=` and the
//!   robot's 3D drawing.
//! - `cspace_view` (crate-private): the chapter-6 lessons' C-space picture of the 2R arm.
//! - [`files`]: dropped, pasted or picked files, bounded, for the URDF lessons.

pub(crate) mod cspace_view;
pub mod exercise;
pub mod files;
pub mod format;
pub mod layout;
pub mod lessons;
pub mod playback;
pub mod registry;
pub mod robot_view;
pub mod space;
pub mod url_state;
pub mod widgets;

pub use registry::{all_lessons, lesson_by_id};
pub use url_state::{ParamIssue, Query};

/// The chapters of the course, in order; lessons are grouped by these in the index.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Chapter {
    /// Chapter 2: mechanisms, mobility, kinematic chains.
    Mechanisms,
    /// Chapter 3: motion of rigid bodies.
    RigidBodyMotion,
    /// Chapter 4: manipulator kinematics.
    ManipulatorKinematics,
    /// Chapter 5: dynamics and control.
    Dynamics,
    /// Chapter 6: motion planning.
    MotionPlanning,
    /// Chapter 7: SLAM.
    Slam,
    /// Appendices: errata and reference material.
    Appendix,
}

impl Chapter {
    /// Every chapter, in course order.
    pub const ALL: [Self; 7] = [
        Self::Mechanisms,
        Self::RigidBodyMotion,
        Self::ManipulatorKinematics,
        Self::Dynamics,
        Self::MotionPlanning,
        Self::Slam,
        Self::Appendix,
    ];

    /// The chapter number in the course notes (`None` for the appendix).
    pub fn number(self) -> Option<u8> {
        match self {
            Self::Mechanisms => Some(2),
            Self::RigidBodyMotion => Some(3),
            Self::ManipulatorKinematics => Some(4),
            Self::Dynamics => Some(5),
            Self::MotionPlanning => Some(6),
            Self::Slam => Some(7),
            Self::Appendix => None,
        }
    }

    /// The chapter title.
    pub fn title(self) -> &'static str {
        match self {
            Self::Mechanisms => "Mechanisms and mobility",
            Self::RigidBodyMotion => "Motion of rigid bodies",
            Self::ManipulatorKinematics => "Manipulator kinematics",
            Self::Dynamics => "Dynamics and control",
            Self::MotionPlanning => "Motion planning",
            Self::Slam => "Localization and mapping",
            Self::Appendix => "Appendix",
        }
    }

    /// "Chapter 4 · Manipulator kinematics", or "Appendix".
    pub fn heading(self) -> String {
        match self.number() {
            Some(n) => format!("Chapter {n} · {}", self.title()),
            None => self.title().to_owned(),
        }
    }
}

/// One interactive lesson (or embeddable widget).
///
/// Implementations keep all their state in the struct (so `Default` is the state a first visit shows),
/// draw everything in [`Lesson::ui`], and round-trip that state through URL parameters: for any state,
/// `apply_query(to_query())` on a fresh lesson reproduces it and reports no issues.
pub trait Lesson {
    /// Stable identifier: the URL slug (`?lesson=<id>`), the snapshot name and the embed name.
    /// Never change it once published; links in course pages depend on it.
    fn id(&self) -> &'static str;

    /// Title shown in the index and the header.
    fn title(&self) -> &'static str;

    /// The chapter the lesson belongs to.
    fn chapter(&self) -> Chapter;

    /// One sentence for the index.
    fn summary(&self) -> &'static str;

    /// Draws the lesson into the available space.
    fn ui(&mut self, ui: &mut egui::Ui);

    /// Advances animations by `dt_secs`; returns `true` while something is still moving (the app then
    /// keeps repainting). Lessons without animation keep the default.
    fn step(&mut self, dt_secs: f64) -> bool {
        let _ = dt_secs;
        false
    }

    /// Returns to the state of a first visit.
    fn reset(&mut self);

    /// The URL parameters this lesson reads (the app reports any other parameter as unknown).
    fn query_keys(&self) -> &'static [&'static str];

    /// The current state as URL parameters (without `lesson=`), in a fixed order. Parameters equal
    /// to their default may be left out.
    fn to_query(&self) -> Vec<(String, String)>;

    /// Resets, then applies every usable parameter of `query` among [`Lesson::query_keys`]; returns
    /// one [`ParamIssue`] per parameter that was ignored, with the reason. Never panics.
    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue>;
}
