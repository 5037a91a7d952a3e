//! Lesson `forward_kinematics`: the product of exponentials on real robots. Pick a bundled robot
//! (or paste / drop a URDF file), move the joints, and see each joint's screw axis as a line in 3D,
//! the screw table `[ω; v]` of the space or body form, the product built factor by factor, and the
//! tool pose `T(θ)` live. Homework 15 (a 7-DOF pose) and homework 8 (a point seen from the sixth
//! joint) are one click away.
//!
//! URL parameters: `robot=` a preset id, `q=` joint values (degrees, metres for prismatic joints),
//! `form=space|body`, `step=` how many factors of the product are applied (0 … n; absent: all),
//! `home=1` ghost arm at home, `hw8=1` the homework-8 point, `seed=` the exercise, `cam=` the camera.
//!
//! The folder:
//! - `mod.rs`: the constants, the lesson's state and its [`Lesson`] implementation (layout only);
//! - `model.rs`: the product form, the robot and joint values, the partial products, loading a URDF;
//! - `state.rs`: the URL state (`to_query` / `apply_query`);
//! - `panel.rs`: the side panel (robot, joints, tool pose, screw table, the product factor by factor,
//!   the homework, dropped files);
//! - `scene.rs`: the 3D view (the arm, its ghost at home, the partial pose, the homework-8 point);
//! - `exercise.rs`: the seeded exercise ([`ScrewExercise`]).

use egui::{Ui, Vec2 as EVec2};
use nalgebra::DVector;
use rbot_core::robot::Robot;
use rbot_core::robot::presets::Preset;
use rbot_core::urdf;
use rbot_scene::view3d::OrbitCamera;

use crate::exercise::{ExerciseSeed, ExerciseState};
use crate::layout::{self, SidePanel};
use crate::robot_view::{self, RobotSource};
use crate::space::{self, SEED_KEY};
use crate::url_state::{ParamIssue, Query};
use crate::widgets::Notice;
use crate::{Chapter, Lesson};

mod exercise;
mod model;
mod panel;
mod scene;
mod state;

pub use exercise::ScrewExercise;
pub use model::Form;

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "forward_kinematics";

/// Homework 15: the 7-DOF arm's joint angles, degrees.
pub const HW15_ANGLES_DEG: [f64; 7] = [0.0, 0.0, -90.0, 90.0, 0.0, 0.0, 0.0];
/// Homework 8: the point in the base frame.
pub const HW8_POINT: [f64; 3] = [-2.0, 3.0, 1.0];
/// Homework 8: the six joint angles, degrees (applied to the UR5 here: the notes do not define the
/// class robot's geometry).
pub const HW8_ANGLES_DEG: [f64; 6] = [-90.0, 60.0, 30.0, 45.0, 90.0, 125.0];
/// Largest URDF text accepted from a paste or a dropped file, bytes (the parser's bound).
pub const MAX_URDF_BYTES: usize = urdf::MAX_URDF_BYTES;
/// Tolerance of an exercise entry (typed numbers have few decimals).
pub const ANSWER_TOLERANCE: f64 = 0.01;

const DEFAULT_SEED: u64 = 1;

/// The lesson's state.
#[derive(Clone, Debug)]
pub struct ForwardKinematics {
    source: RobotSource,
    robot: Robot,
    theta: DVector<f64>,
    form: Form,
    /// Factors applied in the product view (`n` = all).
    step: Option<usize>,
    show_home: bool,
    show_hw8: bool,
    camera: Option<OrbitCamera>,
    urdf_text: String,
    urdf_status: Option<(Notice, String)>,
    hovered_joint: Option<usize>,
    seed: ExerciseSeed,
    exercise: ExerciseState,
}

impl Default for ForwardKinematics {
    fn default() -> Self {
        let preset = Preset::Ur5;
        let robot = preset.robot();
        let theta = robot_view::bent_pose(&robot);
        Self {
            source: RobotSource::Preset(preset),
            robot,
            theta,
            form: Form::Space,
            step: None,
            show_home: false,
            show_hw8: false,
            camera: None,
            urdf_text: String::new(),
            urdf_status: None,
            hovered_joint: None,
            seed: ExerciseSeed::new(DEFAULT_SEED),
            exercise: ExerciseState::default(),
        }
    }
}

impl Lesson for ForwardKinematics {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Forward kinematics"
    }

    fn chapter(&self) -> Chapter {
        Chapter::ManipulatorKinematics
    }

    fn summary(&self) -> &'static str {
        "The product of exponentials on real robots (UR5, Panda, Stanford arm, SCARA, … or your own URDF): \
         screw axes drawn in 3D, the space and body forms factor by factor, the tool pose live."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "fk",
            &SidePanel::within(470.0, 360.0..=600.0),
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
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &[
            robot_view::ROBOT_KEY,
            robot_view::JOINTS_KEY,
            "form",
            "step",
            "home",
            "hw8",
            SEED_KEY,
            space::CAMERA_KEY,
        ]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        self.query_pairs()
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.read_query(query)
    }
}
