//! Lesson `manipulability_3d`: the manipulability of spatial arms (chapter 4, §4.5–4.6 of the notes,
//! homework 17). Pick a bundled robot, move its joints and read the 6 × n Jacobian (space or body
//! form, `[ω; v]` with the angular rows first), the singular values, rank, Yoshikawa's measure, the
//! condition number and the isotropy of the whole Jacobian and of its angular and linear blocks; see
//! the linear and angular velocity ellipsoids (and optionally the force ellipsoid) at the tool, the
//! twists a singular arm cannot perform and the self-motions of a redundant one. Buttons jump to the
//! UR5's shoulder, elbow and wrist singularities. "Drive the tool" integrates resolved-rate control
//! `dθ/dt = J⁺V` (damped least squares) for a chosen tool velocity and plots the joint speeds as
//! they blow up near a singularity. The exercise asks for a singular UR5 pose reached by changing one
//! joint.
//!
//! URL parameters: `robot=` a preset id, `q=` joint values (degrees, metres for prismatic joints),
//! `frame=space|body` the Jacobian shown (and the axes of the drive command), `scale=` the drawing
//! scale of the ellipsoids ([`SCALE_RANGE`]), `show=both|linear|angular|none` which velocity
//! ellipsoids are drawn, `force=1` the force ellipsoid, `drive=` the commanded tool motion (`vx`,
//! `-vx`, `vy`, … `wz`, `-wz`: a linear velocity along, or an angular velocity about, an axis),
//! `lambda=` the damping λ ([`LAMBDA_RANGE`]), `seed=` the exercise, `cam=` the camera. Whether the
//! drive is playing and its recorded speeds are not part of a link.
//!
//! The folder:
//! - `model.rs`: the manipulability report of the current pose, the start poses, switching robots.
//! - `state.rs`: the URL state (`query_pairs` / `read_query`) and the `show=` and `frame=` values.
//! - `drive.rs`: the resolved-rate drive — the commanded tool motion, its integration with the
//!   automatic stops, and the recorded joint speeds.
//! - `panel.rs`: the side panel — robot and joints, status, singularity buttons, the Jacobian and
//!   its measures, the ellipsoid and drive controls.
//! - `scene.rs`: the 3D view with the ellipsoids and the twists the tool cannot perform, and the
//!   plot of the joint speeds.
//! - `exercise.rs`: the singular-pose exercise.
//! - `tests.rs`: unit tests.

use std::ops::RangeInclusive;

use egui::{Ui, Vec2 as EVec2};
use nalgebra::DVector;
use rbot_core::manipulability::JacobianFrame;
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

mod drive;
mod exercise;
mod model;
mod panel;
mod scene;
mod state;
#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests;

pub use drive::{DriveDirection, DriveSample};
pub use exercise::SingularPoseExercise;
pub use state::Ellipsoids;

use model::default_pose;

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "manipulability_3d";

/// Drawing scale of the ellipsoids: metres drawn per m/s (linear) or per rad/s (angular) of a
/// semi-axis, and per N or N·m of force per N·m of joint torque (force ellipsoid).
pub const SCALE_RANGE: RangeInclusive<f64> = 0.02..=2.0;
/// The drawing scale of a first visit.
pub const DEFAULT_SCALE: f64 = 0.2;
/// Range of the damping λ of resolved-rate control (units of the Jacobian's entries).
pub const LAMBDA_RANGE: RangeInclusive<f64> = 0.0..=0.2;
/// Speed of a commanded linear tool motion, m/s.
pub const LINEAR_SPEED: f64 = 0.1;
/// Speed of a commanded angular tool motion, rad/s.
pub const ANGULAR_SPEED: f64 = 0.5;
/// The drive stops when a joint would have to move faster than this (rad/s, or m/s for a prismatic
/// joint).
pub const MAX_JOINT_SPEED: f64 = 5.0;
/// The drive stops after this much simulated time, s.
pub const MAX_DRIVE_TIME: f64 = 30.0;
/// The integration step of the drive, s (a frame's time is cut into steps this long or shorter).
pub const DRIVE_SUBSTEP: f64 = 0.01;
/// The most time one call of [`Lesson::step`] integrates, s (a stalled browser tab does not make
/// the arm jump).
pub const MAX_FRAME_DT: f64 = 0.1;
/// The drive stops when this fraction of the commanded twist (or more) is not produced: the tool
/// no longer moves as asked.
pub const STALL_FRACTION: f64 = 0.9;
/// Isotropy `1/κ` below which a regular configuration is called close to a singularity (κ > 50).
pub const NEAR_SINGULAR_ISOTROPY: f64 = 0.02;
/// Isotropy at or below which the exercise accepts a pose as singular (within what typed joint
/// values with one decimal can reach).
pub const EXERCISE_ISOTROPY: f64 = 1e-3;
/// The UR5's pose on a first visit, degrees: regular, elbow up, tool pointing down.
pub const DEFAULT_UR5_DEG: [f64; 6] = [45.0, -60.0, 90.0, -120.0, -90.0, 0.0];
/// "Straighten the elbow": the UR5 with its elbow bent 90°; driving the tool along +x stretches it.
pub const ELBOW_DRIVE_DEG: [f64; 6] = [0.0, -60.0, 90.0, -30.0, 90.0, 0.0];
/// Longest drawn semi-axis, as a multiple of the robot's reach: longer (and infinite) ones are
/// clipped to it.
const CLIP_REACH: f64 = 1.2;
const DEFAULT_SEED: u64 = 1;

/// The lesson's state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct Manipulability3d {
    source: RobotSource,
    robot: Robot,
    theta: DVector<f64>,
    frame: JacobianFrame,
    scale: f64,
    show: Ellipsoids,
    force: bool,
    drive: DriveDirection,
    lambda: f64,
    seed: ExerciseSeed,
    camera: Option<OrbitCamera>,
    hovered_joint: Option<usize>,
    playing: bool,
    drive_time: f64,
    history: Vec<DriveSample>,
    drive_notice: Option<(Notice, String)>,
    exercise: ExerciseState,
}

impl Default for Manipulability3d {
    fn default() -> Self {
        let preset = Preset::Ur5;
        let robot = preset.robot();
        let theta = default_pose(preset, &robot);
        Self {
            source: RobotSource::Preset(preset),
            robot,
            theta,
            frame: JacobianFrame::Space,
            scale: DEFAULT_SCALE,
            show: Ellipsoids::Both,
            force: false,
            drive: DriveDirection::default(),
            lambda: 0.0,
            seed: ExerciseSeed::new(DEFAULT_SEED),
            camera: None,
            hovered_joint: None,
            playing: false,
            drive_time: 0.0,
            history: Vec::new(),
            drive_notice: None,
            exercise: ExerciseState::default(),
        }
    }
}

impl Manipulability3d {
    /// The robot shown.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// The preset shown.
    pub fn preset(&self) -> Option<Preset> {
        match &self.source {
            RobotSource::Preset(p) => Some(*p),
            RobotSource::Loaded(_) => None,
        }
    }

    /// The joint values (radians, metres for prismatic joints).
    pub fn theta(&self) -> &DVector<f64> {
        &self.theta
    }

    /// The Jacobian shown (space or body).
    pub fn frame(&self) -> JacobianFrame {
        self.frame
    }

    /// The damping λ of the drive.
    pub fn lambda(&self) -> f64 {
        self.lambda
    }

    /// The commanded tool motion.
    pub fn drive_direction(&self) -> DriveDirection {
        self.drive
    }
}

impl Lesson for Manipulability3d {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Manipulability in 3D"
    }

    fn chapter(&self) -> Chapter {
        Chapter::ManipulatorKinematics
    }

    fn summary(&self) -> &'static str {
        "The 6 × n Jacobian of real arms, their velocity and force ellipsoids in 3D, the UR5's \
         shoulder, elbow and wrist singularities, and driving the tool with dθ/dt = J⁺V until the \
         joint speeds blow up."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "m3d",
            &SidePanel::within(520.0, 380.0..=680.0),
            |l, ui| l.side_ui(ui, None),
            |l, ui, ()| {
                let plot_height = 150.0;
                let avail = ui.available_size();
                let size = EVec2::new(avail.x, (avail.y - plot_height - 30.0).max(200.0));
                l.scene_ui(ui, size);
                l.plot_ui(ui, plot_height);
            },
            |l, ui| {
                let width = ui.available_width();
                l.side_ui(ui, Some(width));
            },
        );
    }

    fn step(&mut self, dt_secs: f64) -> bool {
        if !self.playing {
            return false;
        }
        let mut left = if dt_secs.is_finite() {
            dt_secs.clamp(0.0, MAX_FRAME_DT)
        } else {
            0.0
        };
        while left > 1e-12 && self.playing {
            let h = left.min(DRIVE_SUBSTEP);
            self.drive_substep(h);
            left -= h;
        }
        self.playing
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &[
            robot_view::ROBOT_KEY,
            robot_view::JOINTS_KEY,
            "frame",
            "scale",
            "show",
            "force",
            "drive",
            "lambda",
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
