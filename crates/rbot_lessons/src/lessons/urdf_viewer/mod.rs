//! Lesson `urdf_viewer`: what a URDF file says about a serial arm. Load a file — one of the bundled
//! examples, the browser's file dialog, a file dropped on the window, or pasted text — and see the
//! chain it describes (joint by joint: type, origin relative to the previous joint frame, axis,
//! limits), the screw axes extracted from it (the space table `[ω; v]`, `M`, the body table), the
//! robot drawn from its `<visual>` shapes with its joint axes and frames, and the file itself. A
//! seeded exercise asks for the space screw axis of a generated `<joint>` element.
//!
//! Reading the file is [`rbot_core::urdf::parse`]'s job (its rules: fixed joints folded, serial
//! chains only, meshes drawn as capsules, the tool-named link as `M`, at most 5 MB and 64 joints). A
//! file that cannot be read is reported with the parser's message, which names the element at fault,
//! and the robot shown before stays.
//!
//! URL parameters: `robot=` a bundled example's id ([`Preset::id`]; a loaded file cannot travel in a
//! link, so such a state writes `robot=urdf`, which reads back as an issue saying to load the file
//! again), `q=` joint values (degrees, metres for prismatic joints, base first), `sel=` the selected
//! joint (1 … n), `seed=` the exercise, `cam=` the camera. A state with a loaded file writes only
//! `robot=urdf` and `seed=`: its joint values, selection and camera belong to a robot the link
//! cannot carry.
//!
//! The folder:
//! - `model.rs`: what is read from the file — the chain joint by joint ([`JointRow`]), the tool
//!   offset, the shapes per link — and loading a file, pasted text or a bundled example;
//! - `state.rs`: the URL state (`query_pairs` / `read_query`);
//! - `panel.rs`: the side panel: loading, the summary, the chain, the selected joint, the screw
//!   tables and `M`, the tool pose, the source;
//! - `scene.rs`: the 3D view (the robot, its joints pickable) and the camera fitted to the robot;
//! - `exercise.rs`: the seeded exercise on a generated `<joint>` and its UI;
//! - `tests.rs`: the unit tests.

mod exercise;
mod model;
mod panel;
mod scene;
mod state;

use std::borrow::Cow;

use egui::{RichText, Ui, Vec2 as EVec2};
use nalgebra::DVector;
use rbot_core::robot::Robot;
use rbot_core::robot::presets::Preset;
use rbot_scene::view3d::OrbitCamera;

use crate::exercise::{ExerciseSeed, ExerciseState};
use crate::layout::{self, SidePanel};
use crate::robot_view::{self, RobotSource};
use crate::space::{self, SEED_KEY};
use crate::url_state::{ParamIssue, Query};
use crate::widgets::Notice;
use crate::{Chapter, Lesson};

pub use exercise::JointExercise;
pub use model::{JointRow, joint_rows, rpy_of, tool_offset};
use model::{bundled_path, preset_robot};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "urdf_viewer";
/// URL key of the selected joint (1-based, as joints are numbered on screen).
pub const SELECTED_KEY: &str = "sel";
/// The bundled example shown on a first visit.
pub const DEFAULT_PRESET: Preset = Preset::Ur5;
/// The most bytes of a file shown under "View source" (cut at a character boundary; the rest is
/// only counted).
pub const MAX_SOURCE_SHOWN: usize = 60_000;
/// Tolerance of an exercise entry (typed numbers have few decimals; 1.5708 stands for π/2).
pub const ANSWER_TOLERANCE: f64 = 0.01;
/// The file types offered by the file dialog.
pub const ACCEPTED_FILES: &str = ".urdf,.xml";

const DEFAULT_SEED: u64 = 1;

/// The lesson's state.
#[derive(Clone, Debug)]
pub struct UrdfViewer {
    source: RobotSource,
    robot: Robot,
    /// The text of the file shown (a bundled example's is static).
    text: Cow<'static, str>,
    /// Where the file came from, for messages ("assets/robots/ur5.urdf", a file name, …).
    origin: String,
    theta: DVector<f64>,
    selected: Option<usize>,
    /// The joint hovered in the previous frame (what is highlighted now).
    hovered: Option<usize>,
    /// The joint hovered so far this frame.
    hover_seen: Option<usize>,
    camera: Option<OrbitCamera>,
    paste: String,
    status: Option<(Notice, String)>,
    seed: ExerciseSeed,
    exercise: ExerciseState,
}

impl Default for UrdfViewer {
    fn default() -> Self {
        let robot = preset_robot(DEFAULT_PRESET);
        Self {
            source: RobotSource::Preset(DEFAULT_PRESET),
            theta: robot.zero(),
            robot,
            text: Cow::Borrowed(DEFAULT_PRESET.urdf()),
            origin: bundled_path(DEFAULT_PRESET),
            selected: None,
            hovered: None,
            hover_seen: None,
            camera: None,
            paste: String::new(),
            status: None,
            seed: ExerciseSeed::new(DEFAULT_SEED),
            exercise: ExerciseState::default(),
        }
    }
}

impl UrdfViewer {
    /// The robot shown.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// The joint values (radians, metres for prismatic joints).
    pub fn theta(&self) -> &DVector<f64> {
        &self.theta
    }

    /// The selected joint (0-based).
    pub fn selected(&self) -> Option<usize> {
        self.selected
    }

    /// The joint whose axis is highlighted in the view (0-based): the one hovered in the chain, the
    /// sliders or the view, else the selected one.
    pub fn highlighted(&self) -> Option<usize> {
        self.highlight()
    }

    /// The camera of the 3D view (its home view unless the student moved it).
    pub fn camera(&self) -> OrbitCamera {
        self.camera.unwrap_or_else(|| self.home_camera())
    }

    /// The text of the file shown under "View source".
    pub fn source_text(&self) -> &str {
        &self.text
    }

    /// The bundled example shown, if the robot is one.
    pub fn preset(&self) -> Option<Preset> {
        match self.source {
            RobotSource::Preset(p) => Some(p),
            RobotSource::Loaded(_) => None,
        }
    }

    /// The last load message, if any.
    pub fn status(&self) -> Option<&(Notice, String)> {
        self.status.as_ref()
    }
}

// ---- Layout and the Lesson trait ----------------------------------------------------------------

impl UrdfViewer {
    fn side_ui(&mut self, ui: &mut Ui, narrow_scene: Option<f32>) {
        self.handle_files(ui);
        Self::intro_ui(ui);
        ui.separator();
        self.load_ui(ui);
        self.summary_ui(ui);
        ui.separator();
        ui.horizontal(|ui| {
            ui.label(RichText::new("Joints").strong());
            if ui.button("Home (θ = 0)").clicked() {
                self.theta = self.robot.zero();
            }
        });
        let highlight = self.highlight();
        let outcome = robot_view::joint_sliders(ui, &self.robot, &mut self.theta, highlight);
        if outcome.hovered.is_some() {
            self.hover_seen = outcome.hovered;
        }
        if let Some(width) = narrow_scene {
            let size = EVec2::new(width, (0.85 * width).clamp(240.0, 440.0));
            self.scene_ui(ui, size);
        }
        ui.separator();
        self.tree_ui(ui);
        self.selected_ui(ui);
        ui.separator();
        self.screws_ui(ui);
        ui.separator();
        self.pose_ui(ui);
        ui.separator();
        self.source_ui(ui);
        ui.separator();
        self.exercise_ui(ui);
    }
}

impl Lesson for UrdfViewer {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "URDF viewer"
    }

    fn chapter(&self) -> Chapter {
        Chapter::ManipulatorKinematics
    }

    fn summary(&self) -> &'static str {
        "Open a URDF file (a bundled robot, your own file, or pasted text): its chain joint by joint, the \
         screw axes and M extracted from it, the robot drawn in 3D, and the file itself."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "urdf",
            &SidePanel::within(480.0, 360.0..=620.0),
            |l, ui| l.side_ui(ui, None),
            |l, ui, ()| {
                let size = ui.available_size() - EVec2::new(0.0, 28.0);
                l.scene_ui(ui, size);
            },
            |l, ui| {
                let width = ui.available_width();
                l.side_ui(ui, Some(width));
            },
        );
        // Hovering is seen while drawing; it is shown from the next frame on, so that the table, the
        // sliders and the view (drawn in either order) agree.
        let seen = self.hover_seen.take();
        if seen != self.hovered {
            self.hovered = seen;
            ui.ctx().request_repaint();
        }
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &[
            robot_view::ROBOT_KEY,
            robot_view::JOINTS_KEY,
            SELECTED_KEY,
            SEED_KEY,
            space::CAMERA_KEY,
        ]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        self.query_pairs()
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        self.read_query(query)
    }
}

#[cfg(test)]
mod tests;
