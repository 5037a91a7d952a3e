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

use std::ops::RangeInclusive;

use egui::{Color32, RichText, Ui, Vec2 as EVec2};
use egui_plot::{Line, Plot, PlotPoints};
use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Matrix6xX, Vector3, Vector6};
use rbot_core::kinematics;
use rbot_core::manipulability::{
    BlockManipulability, Ellipsoid3, JacobianFrame, ResolvedRate, SpatialManipulability,
    resolved_rate, spatial_report, ur5_singularities,
};
use rbot_core::robot::presets::Preset;
use rbot_core::robot::{JointKind, Robot, prismatic_screw, revolute_screw};
use rbot_core::se3;
use rbot_scene::glam::Vec3;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{OrbitCamera, Scene3d, Viewport3d};

use crate::exercise::{ExerciseState, Feedback, state_exercise_ui};
use crate::format;
use crate::layout::{self, SidePanel};
use crate::robot_view::{self, RobotSource, RobotStyle};
use crate::space::{self, SEED_KEY, SplitMix64, vector_text};
use crate::url_state::{ParamIssue, Query, format_number, parse_number, read_flag, read_param};
use crate::widgets::{Notice, matrix_ui, notice_ui, value_row};
use crate::{Chapter, Lesson};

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
/// A joint counts as changed in the exercise when it moved more than this, degrees.
const CHANGED_DEG: f64 = 0.05;
const DEFAULT_SEED: u64 = 1;

const LINEAR_FILL: Color32 = Color32::from_rgba_unmultiplied_const(70, 150, 255, 120);
const LINEAR_EDGE: Color32 = Color32::from_rgb(90, 170, 255);
const ANGULAR_FILL: Color32 = Color32::from_rgba_unmultiplied_const(190, 110, 255, 45);
const ANGULAR_EDGE: Color32 = Color32::from_rgb(200, 130, 255);
const FORCE_FILL: Color32 = Color32::from_rgba_unmultiplied_const(255, 150, 60, 55);
const FORCE_EDGE: Color32 = Color32::from_rgb(255, 160, 70);
const SINGULAR_LINEAR: Color32 = Color32::from_rgb(255, 80, 80);
const SINGULAR_ANGULAR: Color32 = Color32::from_rgb(255, 120, 190);

/// Which velocity ellipsoids are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ellipsoids {
    /// The linear and the angular one.
    Both,
    /// The tool point's linear velocity ellipsoid only.
    Linear,
    /// The angular velocity ellipsoid only.
    Angular,
    /// Neither.
    None,
}

impl Ellipsoids {
    const ALL: [Self; 4] = [Self::Both, Self::Linear, Self::Angular, Self::None];

    /// The `show=` value.
    pub fn param(self) -> &'static str {
        match self {
            Self::Both => "both",
            Self::Linear => "linear",
            Self::Angular => "angular",
            Self::None => "none",
        }
    }

    fn label(self) -> &'static str {
        match self {
            Self::Both => "both",
            Self::Linear => "linear",
            Self::Angular => "angular",
            Self::None => "none",
        }
    }

    fn linear(self) -> bool {
        matches!(self, Self::Both | Self::Linear)
    }

    fn angular(self) -> bool {
        matches!(self, Self::Both | Self::Angular)
    }
}

/// A commanded tool motion: a linear velocity ([`LINEAR_SPEED`]) along, or an angular velocity
/// ([`ANGULAR_SPEED`]) about, one coordinate axis through the tool point. The axes are those of the
/// space frame `{s}` when the space Jacobian is used and of the tool frame `{b}` with the body one.
/// The default is `+vx`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DriveDirection {
    /// `true` for a rotation, `false` for a translation.
    pub angular: bool,
    /// The axis: 0, 1, 2 for x, y, z.
    pub axis: usize,
    /// Along the negative axis.
    pub negative: bool,
}

impl DriveDirection {
    /// All twelve directions: `+vx, −vx, +vy, …, −ωz`.
    pub fn all() -> Vec<Self> {
        let mut out = Vec::with_capacity(12);
        for angular in [false, true] {
            for axis in 0..3 {
                for negative in [false, true] {
                    out.push(Self {
                        angular,
                        axis,
                        negative,
                    });
                }
            }
        }
        out
    }

    /// The `drive=` value: `vx`, `-vx`, …, `wz`, `-wz`.
    pub fn param(self) -> String {
        format!(
            "{}{}{}",
            if self.negative { "-" } else { "" },
            if self.angular { "w" } else { "v" },
            ["x", "y", "z"][self.axis.min(2)]
        )
    }

    /// Reads a `drive=` value (see [`Self::param`]); a leading `+` is accepted.
    pub fn from_param(s: &str) -> Option<Self> {
        let s = s.trim();
        let (negative, rest) = match s.strip_prefix('-') {
            Some(r) => (true, r),
            None => (false, s.strip_prefix('+').unwrap_or(s)),
        };
        let mut chars = rest.chars();
        let angular = match chars.next()? {
            'v' => false,
            'w' => true,
            _ => return None,
        };
        let axis = match chars.next()? {
            'x' => 0,
            'y' => 1,
            'z' => 2,
            _ => return None,
        };
        if chars.next().is_some() {
            return None;
        }
        Some(Self {
            angular,
            axis,
            negative,
        })
    }

    /// The button text: `+vx`, `−ωz`.
    pub fn label(self) -> String {
        format!(
            "{}{}{}",
            if self.negative { "−" } else { "+" },
            if self.angular { "ω" } else { "v" },
            ["x", "y", "z"][self.axis.min(2)]
        )
    }

    /// The commanded twist `V = [ω; v]` in the coordinates of `frame`, for the tool pose `tool`: a
    /// translation `[0; e]` times [`LINEAR_SPEED`], or a rotation about the axis `e` through the tool
    /// point times [`ANGULAR_SPEED`] — in the space frame that is the screw `[e; −e × p]` through the
    /// tool position `p`, in the body frame `[e; 0]` (the tool frame's origin is the tool point).
    pub fn twist(self, frame: JacobianFrame, tool: &Matrix4<f64>) -> Vector6<f64> {
        let mut e = Vector3::zeros();
        e[self.axis.min(2)] = if self.negative { -1.0 } else { 1.0 };
        if !self.angular {
            return prismatic_screw(&e) * LINEAR_SPEED;
        }
        let centre = match frame {
            JacobianFrame::Space => se3::parts(tool).1,
            JacobianFrame::Body => Vector3::zeros(),
        };
        revolute_screw(&e, &centre) * ANGULAR_SPEED
    }
}

/// One recorded step of the drive.
#[derive(Clone, Debug, PartialEq)]
pub struct DriveSample {
    /// Drive time, s.
    pub time: f64,
    /// `|dθᵢ/dt|` of each joint (rad/s; m/s for a prismatic joint).
    pub speeds: Vec<f64>,
    /// `max |dθᵢ/dt|`.
    pub max: f64,
}

/// The exercise: from a seeded regular UR5 pose, change exactly one joint so that the Jacobian
/// loses rank. Every singular pose that differs from the start in one joint is accepted (the elbow,
/// the wrist and the shoulder singularities alike).
#[derive(Clone, Debug, PartialEq)]
pub struct SingularPoseExercise {
    /// The start pose, degrees (multiples of 15°, regular: isotropy above
    /// [`NEAR_SINGULAR_ISOTROPY`]).
    pub start_deg: [f64; 6],
}

impl SingularPoseExercise {
    /// The instance of `seed`.
    pub fn new(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let ur5 = Preset::Ur5.robot();
        for _ in 0..64 {
            let mut pick = |lo: i64, hi: i64| 15.0 * rng.int(lo, hi) as f64;
            let signed = |rng: &mut SplitMix64| {
                let sign = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
                sign * 15.0 * rng.int(2, 10) as f64
            };
            let t1 = pick(-12, 12);
            let t2 = pick(-10, -2);
            let t4 = pick(-12, 0);
            let t6 = pick(-12, 12);
            let t3 = signed(&mut rng);
            let t5 = signed(&mut rng);
            let start_deg = [t1, t2, t3, t4, t5, t6];
            let theta = deg_to_rad(&start_deg);
            if spatial_report(&ur5, &theta, JacobianFrame::Space)
                .is_ok_and(|r| r.isotropy() > NEAR_SINGULAR_ISOTROPY)
            {
                return Self { start_deg };
            }
        }
        Self {
            start_deg: DEFAULT_UR5_DEG,
        }
    }

    /// The start pose, radians.
    pub fn start(&self) -> DVector<f64> {
        deg_to_rad(&self.start_deg)
    }

    /// The question, in words.
    pub fn prompt(&self) -> String {
        let angles: Vec<String> = self
            .start_deg
            .iter()
            .map(|d| format_number(*d, 1))
            .collect();
        format!(
            "The UR5 at θ = ({})° is regular (press Set up). Change exactly one joint so that J loses \
             rank, then press Check 1. Type exact values into the number box beside a slider.",
            angles.join(", ")
        )
    }

    /// Checks the lesson's robot and pose.
    pub fn check(&self, preset: Option<Preset>, theta: &DVector<f64>) -> Feedback {
        if preset != Some(Preset::Ur5) || theta.len() != 6 {
            return Feedback::Incorrect(
                "The exercise is about the UR5: press Set up to put it in the start pose."
                    .to_owned(),
            );
        }
        let changed: Vec<usize> = (0..6)
            .filter(|&i| (theta[i].to_degrees() - self.start_deg[i]).abs() > CHANGED_DEG)
            .collect();
        let Ok(report) = spatial_report(&Preset::Ur5.robot(), theta, JacobianFrame::Space) else {
            return Feedback::Invalid("These joint values cannot be analysed.".to_owned());
        };
        let singular = report.is_singular() || report.isotropy() <= EXERCISE_ISOTROPY;
        match changed.as_slice() {
            [] => Feedback::Incorrect(
                "Nothing has changed yet: move one joint away from the start pose.".to_owned(),
            ),
            [k] if singular => Feedback::Correct(format!(
                "{} Here rank J = {} and κ = {}.",
                why_singular(*k),
                report.rank(),
                format::number(report.condition_number(), 3)
            )),
            [k] => Feedback::Incorrect(format!(
                "κ = {}: still regular. {}",
                format::number(report.condition_number(), 3),
                hint_for_joint(*k)
            )),
            many => {
                let names: Vec<String> = many.iter().map(|i| format!("θ{}", i + 1)).collect();
                Feedback::Incorrect(format!(
                    "You changed {}; change only one joint (Set up starts again).",
                    names.join(", ")
                ))
            }
        }
    }
}

/// Why changing joint `k` (0-based) of the UR5 made it singular.
fn why_singular(k: usize) -> &'static str {
    match k {
        2 => {
            "Elbow singularity: with θ₃ at 0° or 180° the forearm lies on the line of the upper arm, \
             axes 2, 3 and 4 are parallel and in one plane, and the wrist cannot move along the arm."
        }
        4 => {
            "Wrist singularity: with θ₅ at 0° or 180° axis 6 is parallel to axis 4, and four parallel \
             axes give only three independent twists."
        }
        1 | 3 => {
            "Shoulder singularity: the wrist centre is now in the plane through axis 1 parallel to \
             axis 2, where nothing can push it along axis 2."
        }
        _ => "J has lost rank.",
    }
}

/// A hint after changing joint `k` (0-based) of the UR5 without reaching a singularity.
fn hint_for_joint(k: usize) -> &'static str {
    match k {
        0 | 5 => {
            "Joints 1 and 6 turn everything after them without changing how the other axes sit \
             relative to each other, so neither can make J singular. Try another joint."
        }
        2 => "Which value of θ₃ puts the forearm in line with the upper arm?",
        4 => "Which value of θ₅ makes axis 6 parallel to axis 4?",
        _ => {
            "This joint can only reach the shoulder singularity, at angles that are not round numbers: \
             watch w while you move it and home in where it passes 0."
        }
    }
}

fn deg_to_rad(deg: &[f64]) -> DVector<f64> {
    DVector::from_iterator(deg.len(), deg.iter().map(|d| d.to_radians()))
}

/// A pose to start from: for the UR5 [`DEFAULT_UR5_DEG`], for the others every joint bent a little
/// (±30° or 0.1 m, within the limits), since the home pose `θ = 0` of many arms is singular.
fn default_pose(preset: Preset, robot: &Robot) -> DVector<f64> {
    if preset == Preset::Ur5 {
        return deg_to_rad(&DEFAULT_UR5_DEG);
    }
    DVector::from_iterator(
        robot.dof(),
        (0..robot.dof()).map(|i| {
            let (lo, hi) = robot.slider_range(i);
            let x = match robot.joints()[i].kind {
                JointKind::Revolute => if i % 2 == 0 { 30_f64 } else { -30_f64 }.to_radians(),
                JointKind::Prismatic => 0.1,
            };
            x.clamp(lo, hi)
        }),
    )
}

fn frame_param(frame: JacobianFrame) -> &'static str {
    match frame {
        JacobianFrame::Space => "space",
        JacobianFrame::Body => "body",
    }
}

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
    seed: u64,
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
            seed: DEFAULT_SEED,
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

    /// `true` while the drive is playing.
    pub fn is_playing(&self) -> bool {
        self.playing
    }

    /// Starts (or continues) the drive; after an automatic stop a new run starts with a fresh plot.
    pub fn play(&mut self) {
        if self.drive_notice.take().is_some() {
            self.clear_drive();
        }
        self.playing = true;
    }

    /// Pauses the drive.
    pub fn pause(&mut self) {
        self.playing = false;
    }

    /// The joint speeds recorded by the drive, oldest first.
    pub fn drive_history(&self) -> &[DriveSample] {
        &self.history
    }

    /// Why the drive stopped by itself, if it did.
    pub fn drive_message(&self) -> Option<&str> {
        self.drive_notice.as_ref().map(|(_, m)| m.as_str())
    }

    /// The exercise instance shown.
    pub fn exercise(&self) -> SingularPoseExercise {
        SingularPoseExercise::new(self.seed)
    }

    /// The manipulability at the current pose, in the frame shown.
    ///
    /// # Errors
    /// The message of [`spatial_report`]'s error (only for joint values that the sliders and the URL
    /// parser do not produce).
    pub fn report(&self) -> Result<SpatialManipulability, String> {
        spatial_report(&self.robot, &self.theta, self.frame).map_err(|e| e.to_string())
    }

    /// The joint rates `dθ/dt = J⁺V` (damped by λ) that the drive would use at the current pose.
    ///
    /// # Errors
    /// As [`Self::report`].
    pub fn drive_rates(&self) -> Result<ResolvedRate, String> {
        let (j, twist) = self.drive_problem()?;
        Ok(resolved_rate(&j, &twist, self.lambda))
    }

    fn drive_problem(&self) -> Result<(Matrix6xX<f64>, Vector6<f64>), String> {
        let j = match self.frame {
            JacobianFrame::Space => kinematics::jacobian_space(&self.robot, &self.theta),
            JacobianFrame::Body => kinematics::jacobian_body(&self.robot, &self.theta),
        }
        .map_err(|e| e.to_string())?;
        let tool = kinematics::fk_space(&self.robot, &self.theta).map_err(|e| e.to_string())?;
        Ok((j, self.drive.twist(self.frame, &tool)))
    }

    fn set_preset(&mut self, preset: Preset) {
        self.source = RobotSource::Preset(preset);
        self.robot = preset.robot();
        self.theta = default_pose(preset, &self.robot);
        self.camera = None;
        self.hovered_joint = None;
        self.playing = false;
        self.clear_drive();
    }

    /// Puts the UR5 (switching to it if needed) at `deg` and pauses the drive.
    fn jump_ur5(&mut self, deg: &[f64]) {
        if self.preset() != Some(Preset::Ur5) {
            self.set_preset(Preset::Ur5);
        }
        self.theta = deg_to_rad(deg);
        self.playing = false;
    }

    fn clear_drive(&mut self) {
        self.history.clear();
        self.drive_time = 0.0;
        self.drive_notice = None;
    }

    fn stop(&mut self, kind: Notice, message: String) {
        self.playing = false;
        self.drive_notice = Some((kind, message));
    }

    /// One integration step of `h` seconds: `θ ← θ + h J⁺V`, clamped to the slider ranges.
    fn drive_substep(&mut self, h: f64) {
        let (j, twist) = match self.drive_problem() {
            Ok(problem) => problem,
            Err(e) => {
                self.stop(Notice::Error, format!("Stopped: {e}."));
                return;
            }
        };
        let rates = resolved_rate(&j, &twist, self.lambda);
        if !rates.max_joint_speed.is_finite() {
            self.stop(
                Notice::Error,
                "Stopped: the joint rates are not finite numbers.".to_owned(),
            );
            return;
        }
        self.history.push(DriveSample {
            time: self.drive_time,
            speeds: rates.theta_dot.iter().map(|x| x.abs()).collect(),
            max: rates.max_joint_speed,
        });
        if rates.max_joint_speed > MAX_JOINT_SPEED {
            let joint = rates.theta_dot.iamax();
            self.stop(
                Notice::Warning,
                format!(
                    "Stopped at t = {} s: joint {} would have to turn at {} (the bound is {}). The arm \
                     is at or near a singularity, where J⁺ divides by a vanishing singular value. \
                     Raise λ to trade accuracy for bounded speeds.",
                    format::fixed(self.drive_time, 2).trim(),
                    joint + 1,
                    speed_text(&self.robot, joint, rates.max_joint_speed),
                    speed_text(&self.robot, joint, MAX_JOINT_SPEED)
                ),
            );
            return;
        }
        let asked = twist.norm();
        if rates.residual.norm() >= STALL_FRACTION * asked {
            self.stop(
                Notice::Warning,
                format!(
                    "Stopped at t = {} s: {}% of the commanded twist is not produced — the tool no \
                     longer moves as asked ({}).",
                    format::fixed(self.drive_time, 2).trim(),
                    format::fixed(100.0 * rates.residual.norm() / asked, 0).trim(),
                    if self.robot.dof() < 6 {
                        "an arm with fewer than six joints cannot move its tool in every direction"
                    } else {
                        "the arm has reached a singularity"
                    }
                ),
            );
            return;
        }
        let next = &self.theta + &rates.theta_dot * h;
        for i in 0..next.len() {
            let (lo, hi) = self.robot.slider_range(i);
            if !(lo..=hi).contains(&next[i]) {
                self.theta = DVector::from_iterator(
                    next.len(),
                    next.iter().enumerate().map(|(k, &x)| {
                        let (lo, hi) = self.robot.slider_range(k);
                        x.clamp(lo, hi)
                    }),
                );
                self.stop(
                    Notice::Warning,
                    format!(
                        "Stopped at t = {} s: joint {} ({}) reached the end of its range.",
                        format::fixed(self.drive_time, 2).trim(),
                        i + 1,
                        self.robot.joints()[i].name
                    ),
                );
                return;
            }
        }
        self.theta = next;
        self.drive_time += h;
        if self.drive_time >= MAX_DRIVE_TIME - 1e-9 {
            self.stop(
                Notice::Info,
                format!("Stopped after {MAX_DRIVE_TIME} s of driving."),
            );
        }
    }

    /// The robot's usual home view, a little farther away to leave room for the ellipsoids.
    fn home_camera(&self) -> OrbitCamera {
        let mut camera = robot_view::home_camera(&self.robot);
        camera.distance *= 1.2;
        camera
    }

    // ---- UI -------------------------------------------------------------------------------------

    fn intro_ui(ui: &mut Ui) {
        ui.heading("Manipulability in 3D");
        ui.label(
            "The Jacobian turns joint speeds into the tool's twist, V = J dθ/dt, written [ω; v] with the \
             angular rows first; column i is joint i's screw axis in the current pose. If the joint \
             speeds are bounded by ‖dθ/dt‖ ≤ 1, the velocities the tool can reach fill ellipsoids: one \
             for the tool point's linear velocity ṗ and one for the angular velocity ω, with the \
             singular values σ of the two 3 × n blocks of J as semi-axes. Where the columns of J stop \
             spanning all six directions the arm is singular: w = √det(J Jᵀ) is exactly 0 and \
             κ = σ_max/σ_min is ∞. A block's ellipsoid flattens only when the lost twist is purely \
             linear or purely angular; for the UR5 it mixes both, as the red arrows show.",
        );
    }

    fn robot_ui(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            let mut current = self.preset();
            if robot_view::preset_picker(ui, "m3d_robot", &mut current, None)
                && let Some(p) = current
            {
                self.set_preset(p);
            }
            if ui
                .button("Home (θ = 0)")
                .on_hover_text("Every joint at zero: for many arms (the UR5 too) a singular pose")
                .clicked()
            {
                self.theta = self.robot.zero();
            }
        });
        let desc = self.robot.description();
        if !desc.is_empty() {
            ui.label(RichText::new(desc).small());
        }
    }

    fn joints_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Joints").strong());
        let outcome =
            robot_view::joint_sliders(ui, &self.robot, &mut self.theta, self.hovered_joint);
        self.hovered_joint = outcome.hovered;
    }

    fn status_ui(&self, ui: &mut Ui, r: &SpatialManipulability) {
        let n = self.robot.dof();
        let full = n.min(6);
        let sigma = &r.full.singular_values;
        let spread = if full > 0 && sigma[0] > 0.0 {
            sigma[full - 1] / sigma[0]
        } else {
            0.0
        };
        if r.rank() < full {
            let text = if n >= 6 {
                format!(
                    "Singular configuration: rank J = {} < 6. Some twists of the tool (the red arrows \
                     in the view) cannot be produced by any joint speeds, so w = 0 and κ = ∞.",
                    r.rank()
                )
            } else {
                format!(
                    "Singular configuration: rank J = {} although the arm has {n} joints, so its tool \
                     has lost one more direction of motion.",
                    r.rank()
                )
            };
            notice_ui(ui, Notice::Warning, &text);
        } else if spread < NEAR_SINGULAR_ISOTROPY {
            notice_ui(
                ui,
                Notice::Warning,
                &format!(
                    "Close to a singularity: σ_min is {} of σ_max. Some tool motion needs joint \
                     speeds {} times larger than the easiest one.",
                    format::number(spread, 2),
                    format::number(1.0 / spread, 3)
                ),
            );
        } else if n < 6 {
            notice_ui(
                ui,
                Notice::Info,
                &format!(
                    "This arm has {n} joints, so its 6 × {n} Jacobian has rank {n} at most: w = 0 and \
                     κ = ∞ in every pose, and the tool can move in {n} independent ways only. It is \
                     regular here (rank {n})."
                ),
            );
        } else if n > 6 {
            notice_ui(
                ui,
                Notice::Info,
                &format!(
                    "Regular and redundant: rank 6 with {n} joints leaves {} joint motion(s) that do \
                     not move the tool at all (the self-motions below).",
                    n - 6
                ),
            );
        } else {
            notice_ui(
                ui,
                Notice::Info,
                "Regular configuration: rank 6, the tool can move with any twist.",
            );
        }
    }

    fn singularities_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Singularities of the UR5").strong());
        let why = [
            (
                "shoulder",
                "The wrist centre lies in the plane through axis 1 parallel to axis 2, so no joint \
                 can push it along axis 2.",
            ),
            (
                "elbow",
                "θ₃ = 0 puts the forearm in line with the upper arm, so the wrist cannot move along \
                 the arm.",
            ),
            (
                "wrist",
                "θ₅ = 0 makes axes 4 and 6 parallel, and four parallel axes give only three \
                 independent twists.",
            ),
        ];
        egui::Grid::new("m3d_singularities")
            .num_columns(2)
            .spacing([8.0, 6.0])
            .show(ui, |ui| {
                for (name, q) in ur5_singularities() {
                    let text = why.iter().find(|(n, _)| *n == name).map_or("", |(_, t)| *t);
                    if ui.button(format!("{name} singularity")).clicked() {
                        let deg: Vec<f64> = q.iter().map(|x| x.to_degrees()).collect();
                        self.jump_ur5(&deg);
                    }
                    ui.add(egui::Label::new(RichText::new(text).small()).wrap());
                    ui.end_row();
                }
            });
    }

    fn jacobian_ui(&mut self, ui: &mut Ui, r: &SpatialManipulability) {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("Jacobian").strong());
            ui.selectable_value(&mut self.frame, JacobianFrame::Space, "space Jacobian J_s");
            ui.selectable_value(&mut self.frame, JacobianFrame::Body, "body Jacobian J_b");
        });
        ui.label(match self.frame {
            JacobianFrame::Space => {
                "V_s = J_s dθ/dt, coordinates of the base frame {s}. Rows [ω; v], angular rows first \
                 (ωx, ωy, ωz, vx, vy, vz); hover a joint slider to find its column and its joint."
            }
            JacobianFrame::Body => {
                "V_b = J_b dθ/dt, coordinates of the tool frame {b}; J_s = Ad_T J_b. Rows [ω; v], \
                 angular rows first (ωx, ωy, ωz, vx, vy, vz); hover a joint slider to find its column."
            }
        });
        let n = r.jacobian.ncols();
        let dm = DMatrix::from_column_slice(6, n, r.jacobian.as_slice());
        ui.label(
            RichText::new(match self.frame {
                JacobianFrame::Space => "J_s (6 × n) =",
                JacobianFrame::Body => "J_b (6 × n) =",
            })
            .monospace(),
        );
        egui::ScrollArea::horizontal()
            .id_salt("m3d_jacobian_scroll")
            .show(ui, |ui| {
                matrix_ui(ui, "m3d_jacobian", &dm, self.hovered_joint);
            });
    }

    fn measures_ui(ui: &mut Ui, r: &SpatialManipulability) {
        ui.label(RichText::new("Measures").strong());
        ui.label(
            RichText::new(
                "Yoshikawa's w = √det(J Jᵀ) is the product of the singular values (the notes' (4.5.5) \
                 is only the bound ‖dθ/dt‖ ≤ 1); the velocity ellipsoid is vᵀ(J Jᵀ)⁻¹v ≤ 1, which \
                 unlike (4.5.6)'s J⁻ᵀJ⁻¹ needs no square J. Values below the rank tolerance count as 0. \
                 Switching between J_s and J_b changes the σ's and κ but not the rank, nor w for six \
                 joints (then w = |det J| and det Ad_T = 1).",
            )
            .small(),
        );
        ui.columns(2, |cols| {
            cols[0].label(RichText::new("whole J (6 × n)").underline());
            egui::Grid::new("m3d_full").num_columns(2).show(&mut cols[0], |ui| {
                for (i, s) in r.full.singular_values.iter().enumerate() {
                    value_row(
                        ui,
                        &format!("σ{}", robot_view::subscript_digits(i + 1)),
                        &sigma_text(*s, i < r.full.rank),
                        "A singular value of J: how much twist a unit of joint speed buys along one \
                         principal direction",
                    );
                }
                value_row(
                    ui,
                    "rank J",
                    &r.rank().to_string(),
                    "How many singular values are not (numerically) zero",
                );
                value_row(
                    ui,
                    "w = √det(J Jᵀ)",
                    &format::number(r.yoshikawa(), 4),
                    "Yoshikawa's measure σ₁⋯σ₆: exactly 0 when J has lost rank (always for n < 6)",
                );
                value_row(
                    ui,
                    "κ = σ₁/σ₆",
                    &format::number(r.condition_number(), 4),
                    "Condition number: 1 when every twist is equally easy, ∞ at a singularity",
                );
                value_row(
                    ui,
                    "isotropy 1/κ",
                    &format::number(r.isotropy(), 4),
                    "Between 0 (singular) and 1 (isotropic)",
                );
            });
            block_ui(&mut cols[1], "angular block J_ω", "ω", &r.angular);
            cols[1].add_space(4.0);
            block_ui(&mut cols[1], "linear block J_v (ṗ)", "v", &r.linear);
        });
    }

    fn directions_ui(&self, ui: &mut Ui, r: &SpatialManipulability) {
        let n = self.robot.dof();
        let frame = match self.frame {
            JacobianFrame::Space => "{s}",
            JacobianFrame::Body => "{b}",
        };
        if !r.singular_directions.is_empty() {
            let title = if n >= 6 {
                format!(
                    "Twists the tool cannot perform ([ω; v] in {frame}; red arrows at the tool):"
                )
            } else {
                format!(
                    "Twists the tool cannot perform ([ω; v] in {frame}; an arm with {n} joints always \
                     misses {} of them):",
                    6 - r.rank().min(6)
                )
            };
            ui.label(title);
            for (i, d) in r.singular_directions.iter().enumerate() {
                ui.label(
                    RichText::new(format!("  u{} = {}", i + 1, vector_text(d.as_slice())))
                        .monospace()
                        .small(),
                );
            }
        }
        if !r.joint_null_directions.is_empty() {
            ui.label(if n > 6 {
                "Self-motions: joint speeds along these directions leave the tool still (to first \
                 order), J dθ/dt = 0:"
            } else {
                "Joint motions the tool does not feel (to first order), J dθ/dt = 0:"
            });
            for d in &r.joint_null_directions {
                ui.label(
                    RichText::new(format!("  dθ/dt ∝ {}", vector_text(d.as_slice())))
                        .monospace()
                        .small(),
                );
            }
        }
    }

    fn ellipsoid_controls_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Ellipsoids at the tool").strong());
        ui.horizontal_wrapped(|ui| {
            ui.label("velocity ellipsoids:");
            for e in Ellipsoids::ALL {
                ui.selectable_value(&mut self.show, e, e.label());
            }
        });
        ui.add(
            egui::Slider::new(&mut self.scale, SCALE_RANGE)
                .logarithmic(true)
                .max_decimals(3)
                .text("drawing scale"),
        )
        .on_hover_text(
            "Metres drawn per m/s (linear), per rad/s (angular) and per N or N·m (force) of a \
             semi-axis",
        );
        ui.checkbox(
            &mut self.force,
            "force ellipsoid of the tool point (semi-axes 1/σ of J_v)",
        );
        ui.label(
            RichText::new(format!(
                "Blue: ṗ for ‖dθ/dt‖ ≤ 1; purple: ω; orange: the forces at the tool point that joint \
                 torques ‖τ‖ ≤ 1 can hold. Axes longer than {} × the reach are clipped, so an infinite \
                 force axis at a singularity shows as a clipped one. The shapes are the same in both \
                 frames; only the numbers differ.",
                format_number(CLIP_REACH, 1)
            ))
            .small(),
        );
    }

    fn drive_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Drive the tool (homework 17)").strong());
        ui.label(
            "Instead of solving for θ, ask for a tool velocity and let the joints follow: dθ/dt = J⁺V, \
             here damped, Jᵀ(J Jᵀ + λ²I)⁻¹V. The notes' (4.6.10) writes J⁻¹, which exists only for a \
             square, non-singular J; the pseudo-inverse (λ = 0) also serves redundant arms and drops \
             what J cannot do. Near a singularity some joint must spin ever faster; λ > 0 keeps the \
             speeds below about ‖V‖/(2λ) and lets the tool lag instead.",
        );
        ui.label(
            RichText::new(format!(
                "Move: {} m/s along an axis; turn: {} rad/s about an axis through the tool point. Axes \
                 of {}.",
                format_number(LINEAR_SPEED, 2),
                format_number(ANGULAR_SPEED, 2),
                match self.frame {
                    JacobianFrame::Space => "the base frame {s} (space Jacobian)",
                    JacobianFrame::Body => "the tool frame {b} (body Jacobian)",
                }
            ))
            .small(),
        );
        let all = DriveDirection::all();
        for row in all.chunks(6) {
            ui.horizontal(|ui| {
                for &d in row {
                    ui.selectable_value(&mut self.drive, d, d.label());
                }
            });
        }
        ui.add(
            egui::Slider::new(&mut self.lambda, LAMBDA_RANGE)
                .max_decimals(3)
                .text("damping λ"),
        );
        ui.horizontal_wrapped(|ui| {
            if self.playing {
                if ui.button("Pause").clicked() {
                    self.pause();
                }
            } else if ui.button("Play").clicked() {
                self.play();
            }
            if ui.button("Clear plot").clicked() {
                self.clear_drive();
            }
            if ui
                .button("Try it: straighten the UR5's elbow")
                .on_hover_text(
                    "The UR5 with its elbow at 90°, driven along +x: the arm stretches towards the \
                     elbow singularity",
                )
                .clicked()
            {
                self.jump_ur5(&ELBOW_DRIVE_DEG);
                self.drive = DriveDirection::default();
                self.clear_drive();
            }
        });
        self.drive_values_ui(ui);
        if let Some((kind, text)) = &self.drive_notice {
            notice_ui(ui, *kind, text);
        }
    }

    fn drive_values_ui(&self, ui: &mut Ui) {
        let r = match self.drive_rates() {
            Ok(r) => r,
            Err(e) => {
                notice_ui(ui, Notice::Error, &e);
                return;
            }
        };
        let tool =
            kinematics::fk_space(&self.robot, &self.theta).unwrap_or_else(|_| Matrix4::identity());
        let twist = self.drive.twist(self.frame, &tool);
        // The vectors wrap (seven joints do not fit one line of a narrow column).
        ui.label(format!(
            "At this pose: V = [ω; v] = {} asks for dθ/dt = J⁺V = {} ({}).",
            format::compact(twist.as_slice()),
            format::compact(r.theta_dot.as_slice()),
            if self
                .robot
                .joints()
                .iter()
                .any(|j| j.kind == JointKind::Prismatic)
            {
                "rad/s; m/s for prismatic joints"
            } else {
                "rad/s"
            }
        ));
        egui::Grid::new("m3d_drive_values")
            .num_columns(2)
            .show(ui, |ui| {
                value_row(
                    ui,
                    "max |dθᵢ/dt|",
                    &format::number(r.max_joint_speed, 4),
                    "The fastest joint at the current pose",
                );
                value_row(
                    ui,
                    "‖V − J dθ/dt‖",
                    &format::residual(r.residual.norm()),
                    "The part of V that is not produced: 0 away from singularities without damping",
                );
                value_row(
                    ui,
                    "drive time t",
                    &format!("{} s", format::fixed(self.drive_time, 2).trim()),
                    "Simulated time since the drive started",
                );
            });
    }

    fn exercise_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("Exercise").strong());
            if ui
                .button("New exercise")
                .on_hover_text("Another start pose (the seed is in the link)")
                .clicked()
            {
                self.seed = space::next_seed(self.seed);
                self.exercise = ExerciseState::default();
            }
            if ui
                .button("Set up")
                .on_hover_text("Put the UR5 in the exercise's start pose")
                .clicked()
            {
                let start = self.exercise().start_deg;
                self.jump_ur5(&start);
                self.exercise = ExerciseState::default();
            }
        });
        let inst = self.exercise();
        let preset = self.preset();
        let theta = self.theta.clone();
        state_exercise_ui(ui, "1", &inst.prompt(), &mut self.exercise, || {
            inst.check(preset, &theta)
        });
    }

    fn scene_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let (Ok(state), Ok(report)) = (
            kinematics::chain_state(&self.robot, &self.theta),
            self.report(),
        ) else {
            notice_ui(
                ui,
                Notice::Error,
                "The joint values are not valid for this robot.",
            );
            return;
        };
        let mut scene = Scene3d::new();
        robot_view::ground_and_base_frame(&mut scene, &palette, &self.robot);
        robot_view::draw_robot(
            &mut scene,
            &self.robot,
            &state,
            &RobotStyle {
                highlight: self.hovered_joint,
                axes: false,
                ..RobotStyle::default()
            },
        );
        // Only the hovered joint's screw axis (its column of J) is drawn, to keep the view clear.
        if let Some(i) = self.hovered_joint
            && let (Some(q), Some(w)) = (state.joint_points.get(i), state.joint_axes.get(i))
        {
            let half = space::v3(&(w.normalize() * (0.45 * robot_view::reach(&self.robot))));
            let q = space::v3(q);
            scene.line(q - half, q + half, robot_view::HIGHLIGHT, 3.0);
            scene.label(
                q + half * 1.08,
                &format!("S{}", robot_view::subscript_digits(i + 1)),
                robot_view::HIGHLIGHT,
            );
        }
        let legend = self.draw_ellipsoids(&mut scene, &report);
        let home = self.home_camera();
        let mut camera = self.camera.unwrap_or(home);
        let p = se3::parts(&report.tool).1;
        let view = Viewport3d::new("m3d_view", &mut camera, home)
            .size(size)
            .label(format!(
                "3D view: {} with its velocity ellipsoids at the tool {}",
                self.robot.name(),
                vector_text(p.as_slice())
            ))
            .show(ui, &scene);
        if view.camera_changed {
            self.camera = if camera == home { None } else { Some(camera) };
        }
        let rect = view.response.rect;
        let font = egui::FontId::proportional(12.0);
        let bg = ui.visuals().extreme_bg_color.gamma_multiply(0.8);
        let painter = ui.painter_at(rect);
        let galley = painter.layout_no_wrap(legend.join("\n"), font, palette.text);
        let at = rect.left_top() + EVec2::new(8.0, 8.0);
        painter.rect_filled(
            egui::Rect::from_min_size(at, galley.size()).expand(4.0),
            4.0,
            bg,
        );
        painter.galley(at, galley, palette.text);
    }

    /// Adds the ellipsoids and the singular directions at the tool; returns the legend lines.
    fn draw_ellipsoids(&self, scene: &mut Scene3d, report: &SpatialManipulability) -> Vec<String> {
        let reach = robot_view::reach(&self.robot);
        let clip = CLIP_REACH * reach;
        let (r_sb, p) = se3::parts(&report.tool);
        // Ellipsoids of the body Jacobian are in tool coordinates: turn them into {s} to draw.
        let to_world = |e: &Ellipsoid3| match self.frame {
            JacobianFrame::Space => *e,
            JacobianFrame::Body => e.rotated(&r_sb),
        };
        let centre = space::v3(&p);
        let mut legend = Vec::new();
        let mut clipped = false;
        if self.force {
            clipped |= draw_ellipsoid(
                scene,
                centre,
                &to_world(&report.linear.force),
                self.scale,
                clip,
                (FORCE_FILL, FORCE_EDGE),
                "f",
            );
            legend.push("orange: force ellipsoid (forces at the tool point)".to_owned());
        }
        if self.show.angular() {
            clipped |= draw_ellipsoid(
                scene,
                centre,
                &to_world(&report.angular.velocity),
                self.scale,
                clip,
                (ANGULAR_FILL, ANGULAR_EDGE),
                "ω",
            );
            legend.push("purple: angular velocity ellipsoid ω".to_owned());
        }
        if self.show.linear() {
            clipped |= draw_ellipsoid(
                scene,
                centre,
                &to_world(&report.linear.velocity),
                self.scale,
                clip,
                (LINEAR_FILL, LINEAR_EDGE),
                "ṗ",
            );
            legend.push("blue: linear velocity ellipsoid ṗ of the tool point".to_owned());
        }
        if !legend.is_empty() {
            legend.push(format!(
                "drawn × {} (‖dθ/dt‖ ≤ 1){}",
                format_number(self.scale, 3),
                if clipped { "; long axes clipped" } else { "" }
            ));
        }
        if self.robot.dof() >= 6 && report.is_singular() {
            self.draw_singular_directions(scene, report, &r_sb, &p, reach);
            legend.push("red: a twist the tool cannot perform (ṗ; pink: ω)".to_owned());
        }
        legend
    }

    fn draw_singular_directions(
        &self,
        scene: &mut Scene3d,
        report: &SpatialManipulability,
        r_sb: &Matrix3<f64>,
        p: &Vector3<f64>,
        reach: f64,
    ) {
        let centre = space::v3(p);
        let length = 0.4 * reach;
        let radius = rbot_scene::convert::f(0.008 * reach);
        for d in &report.singular_directions {
            // The twist as the tool point's velocity and the angular velocity, in {s}.
            let (omega, pdot) = match self.frame {
                JacobianFrame::Space => {
                    let split =
                        kinematics::geometric_split(&Matrix6xX::from_column_slice(d.as_slice()), p);
                    (
                        split.angular.column(0).into_owned(),
                        split.linear.column(0).into_owned(),
                    )
                }
                JacobianFrame::Body => (
                    r_sb * Vector3::new(d[0], d[1], d[2]),
                    r_sb * Vector3::new(d[3], d[4], d[5]),
                ),
            };
            let total = (omega.norm_squared() + pdot.norm_squared()).sqrt();
            if total.is_nan() || total <= 0.0 {
                continue;
            }
            for (part, color, name) in [
                (pdot, SINGULAR_LINEAR, "cannot: ṗ"),
                (omega, SINGULAR_ANGULAR, "cannot: ω"),
            ] {
                let share = part.norm() / total;
                if share < 0.1 {
                    continue;
                }
                let tip = space::v3(&(part / total * length));
                scene.arrow(centre, centre + tip, radius, color);
                scene.arrow(centre, centre - tip, radius, color);
                scene.label(centre + tip * 1.08, name, color);
            }
        }
    }

    fn plot_ui(&self, ui: &mut Ui, height: f32) {
        ui.label(
            RichText::new(format!(
                "Joint speeds |dθᵢ/dt| while driving ({}; press Play under Drive the tool)",
                if self
                    .robot
                    .joints()
                    .iter()
                    .any(|j| j.kind == JointKind::Prismatic)
                {
                    "rad/s, m/s for prismatic joints"
                } else {
                    "rad/s"
                }
            ))
            .small(),
        );
        let n = self.robot.dof();
        let strong = ui.visuals().strong_text_color();
        ui.horizontal(|ui| {
            let legend_width = 70.0;
            Plot::new("m3d_speed_plot")
                .height(height)
                .width((ui.available_width() - legend_width).max(120.0))
                .allow_drag(false)
                .allow_zoom(false)
                .allow_scroll(false)
                .allow_boxed_zoom(false)
                .include_x(0.0)
                .include_x(1.0)
                .include_y(0.0)
                .include_y(1.0)
                .x_axis_label("t (s)")
                .show(ui, |plot_ui| {
                    for i in 0..n {
                        let points: Vec<[f64; 2]> = self
                            .history
                            .iter()
                            .filter_map(|s| s.speeds.get(i).map(|v| [s.time, *v]))
                            .collect();
                        plot_ui.line(
                            Line::new(format!("joint {}", i + 1), PlotPoints::from(points))
                                .color(joint_color(i))
                                .width(1.5),
                        );
                    }
                    let max: Vec<[f64; 2]> = self.history.iter().map(|s| [s.time, s.max]).collect();
                    plot_ui.line(
                        Line::new("max", PlotPoints::from(max))
                            .color(strong)
                            .width(2.5),
                    );
                });
            ui.vertical(|ui| {
                for i in 0..n {
                    ui.label(
                        RichText::new(format!("— joint {}", i + 1))
                            .small()
                            .color(joint_color(i)),
                    );
                }
                ui.label(RichText::new("— max").small().strong().color(strong));
            });
        });
    }

    fn side_ui(&mut self, ui: &mut Ui, narrow_scene: Option<f32>) {
        Self::intro_ui(ui);
        ui.separator();
        self.robot_ui(ui);
        ui.separator();
        self.joints_ui(ui);
        let report = self.report();
        match &report {
            Ok(r) => self.status_ui(ui, r),
            Err(e) => {
                notice_ui(ui, Notice::Error, e);
            }
        }
        if let Some(width) = narrow_scene {
            let size = EVec2::new(width, (0.85 * width).clamp(240.0, 440.0));
            self.scene_ui(ui, size);
        }
        ui.separator();
        self.singularities_ui(ui);
        ui.separator();
        if let Ok(r) = &report {
            self.jacobian_ui(ui, r);
            // The frame may have changed: show the measures of the Jacobian now shown.
            let r = self.report().unwrap_or_else(|_| r.clone());
            ui.separator();
            Self::measures_ui(ui, &r);
            self.directions_ui(ui, &r);
        }
        ui.separator();
        self.ellipsoid_controls_ui(ui);
        ui.separator();
        self.drive_ui(ui);
        if narrow_scene.is_some() {
            self.plot_ui(ui, 150.0);
        }
        ui.separator();
        self.exercise_ui(ui);
    }
}

/// The colour of joint `i`'s curve in the speed plot.
fn joint_color(i: usize) -> Color32 {
    const COLORS: [Color32; 7] = [
        Color32::from_rgb(240, 90, 90),
        Color32::from_rgb(250, 170, 60),
        Color32::from_rgb(220, 220, 80),
        Color32::from_rgb(90, 200, 110),
        Color32::from_rgb(80, 190, 230),
        Color32::from_rgb(120, 130, 250),
        Color32::from_rgb(220, 110, 230),
    ];
    COLORS[i % COLORS.len()]
}

/// A singular value, with those below the rank tolerance shown as 0 and their raw value.
fn sigma_text(s: f64, counted: bool) -> String {
    if counted {
        format::number(s, 4)
    } else if s == 0.0 {
        "0".to_owned()
    } else {
        format!("0 ({})", format::number(s, 2))
    }
}

/// A speed with its unit for joint `i`.
fn speed_text(robot: &Robot, i: usize, speed: f64) -> String {
    let unit = match robot.joints().get(i).map(|j| j.kind) {
        Some(JointKind::Prismatic) => "m/s",
        _ => "rad/s",
    };
    format!("{} {unit}", format::number(speed, 3))
}

/// The measures of one 3 × n block, in a grid whose names end in `suffix`.
fn block_ui(ui: &mut Ui, title: &str, suffix: &str, b: &BlockManipulability) {
    ui.label(RichText::new(title).underline());
    egui::Grid::new(format!("m3d_block_{suffix}"))
        .num_columns(2)
        .show(ui, |ui| {
            let sigmas: Vec<String> = b
                .singular_values
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    if i < b.rank {
                        format::number(*s, 3)
                    } else {
                        "0".to_owned()
                    }
                })
                .collect();
            value_row(
                ui,
                &format!("σ(J_{suffix})"),
                &sigmas.join(", "),
                "The semi-axes of this block's velocity ellipsoid",
            );
            value_row(
                ui,
                &format!("rank J_{suffix}"),
                &b.rank.to_string(),
                "In how many independent directions this part of the motion can go",
            );
            value_row(
                ui,
                &format!("w_{suffix}"),
                &format::number(b.yoshikawa, 4),
                "σ₁σ₂σ₃: proportional to the ellipsoid's volume",
            );
            value_row(
                ui,
                &format!("κ_{suffix}"),
                &format::number(b.condition_number, 4),
                "σ₁/σ₃: 1 for a ball, ∞ for a flat ellipsoid",
            );
            value_row(
                ui,
                &format!("1/κ_{suffix}"),
                &format::number(b.isotropy, 4),
                "Isotropy of this block",
            );
        });
}

/// Draws an ellipsoid (axes in world coordinates) at `centre`, semi-axes × `scale`, clipped to
/// `clip`, with its principal axes as lines and `name` at the end of the longest; returns `true` if
/// an axis was clipped.
fn draw_ellipsoid(
    scene: &mut Scene3d,
    centre: Vec3,
    e: &Ellipsoid3,
    scale: f64,
    clip: f64,
    (fill, edge): (Color32, Color32),
    name: &str,
) -> bool {
    let radii = e.semi_axes.map(|a| (a * scale).min(clip));
    let clipped = e.semi_axes.iter().any(|a| a * scale > clip);
    scene.ellipsoid(centre, space::m3(&e.rotation), space::v3(&radii), fill);
    for (i, axis) in e.axes().iter().enumerate() {
        if radii[i] > 0.0 {
            let half = space::v3(&(axis * radii[i]));
            scene.line(centre - half, centre + half, edge, 1.5);
            if i == 0 {
                scene.label(centre + half * 1.06, name, edge);
            }
        }
    }
    clipped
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
        let d = Self::default();
        let mut out = Vec::new();
        if self.source != d.source {
            out.push((
                robot_view::ROBOT_KEY.to_owned(),
                self.source.param().to_owned(),
            ));
        }
        let q = robot_view::joints_to_param(&self.robot, &self.theta);
        let default_q = self
            .preset()
            .map(|p| robot_view::joints_to_param(&self.robot, &default_pose(p, &self.robot)));
        if default_q.as_ref() != Some(&q) {
            out.push((robot_view::JOINTS_KEY.to_owned(), q));
        }
        if self.frame != d.frame {
            out.push(("frame".to_owned(), frame_param(self.frame).to_owned()));
        }
        let scale = format_number(self.scale, 3);
        if scale != format_number(d.scale, 3) {
            out.push(("scale".to_owned(), scale));
        }
        if self.show != d.show {
            out.push(("show".to_owned(), self.show.param().to_owned()));
        }
        if self.force {
            out.push(("force".to_owned(), "1".to_owned()));
        }
        if self.drive != d.drive {
            out.push(("drive".to_owned(), self.drive.param()));
        }
        let lambda = format_number(self.lambda, 3);
        if lambda != format_number(d.lambda, 3) {
            out.push(("lambda".to_owned(), lambda));
        }
        if self.seed != DEFAULT_SEED {
            out.push((SEED_KEY.to_owned(), self.seed.to_string()));
        }
        if let Some(c) = &self.camera {
            space::push_camera(&mut out, c, &self.home_camera());
        }
        out
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(p) = robot_view::read_robot(query, &mut issues) {
            self.set_preset(p);
        }
        robot_view::read_joints(query, &self.robot, &mut self.theta, &mut issues);
        if let Some(v) = query.get("frame") {
            match v.trim() {
                "space" => self.frame = JacobianFrame::Space,
                "body" => self.frame = JacobianFrame::Body,
                _ => issues.push(ParamIssue::new("frame", v, "must be space or body")),
            }
        }
        if let Some(s) = read_param(query, "scale", &mut issues, |v| {
            parse_number(v, SCALE_RANGE).map_err(|e| format!("ellipsoid drawing scale: {e}"))
        }) {
            self.scale = s;
        }
        if let Some(v) = query.get("show") {
            match Ellipsoids::ALL.iter().find(|e| e.param() == v.trim()) {
                Some(&e) => self.show = e,
                None => issues.push(ParamIssue::new(
                    "show",
                    v,
                    "must be both, linear, angular or none",
                )),
            }
        }
        read_flag(query, "force", &mut self.force, &mut issues);
        if let Some(v) = query.get("drive") {
            match DriveDirection::from_param(v) {
                Some(d) => self.drive = d,
                None => issues.push(ParamIssue::new(
                    "drive",
                    v,
                    "must be vx, vy, vz (move along an axis) or wx, wy, wz (turn about one), \
                     optionally with a leading -",
                )),
            }
        }
        if let Some(l) = read_param(query, "lambda", &mut issues, |v| {
            parse_number(v, LAMBDA_RANGE).map_err(|e| format!("damping λ: {e}"))
        }) {
            self.lambda = l;
        }
        space::read_seed(query, &mut self.seed, &mut issues);
        let home = self.home_camera();
        self.camera = space::read_moved_camera(query, &home, &mut issues);
        issues
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;

    fn apply(s: &str) -> (Manipulability3d, Vec<ParamIssue>) {
        let mut lesson = Manipulability3d::default();
        let (query, mut issues) = Query::parse(s);
        issues.extend(lesson.apply_query(&query));
        (lesson, issues)
    }

    #[test]
    fn the_default_pose_is_regular() {
        let lesson = Manipulability3d::default();
        let r = lesson.report().expect("valid");
        assert!(!r.is_singular(), "rank {}", r.rank());
        assert!(r.isotropy() > NEAR_SINGULAR_ISOTROPY, "{}", r.isotropy());
        assert!(lesson.to_query().is_empty(), "{:?}", lesson.to_query());
    }

    #[test]
    fn drive_directions_read_back() {
        for d in DriveDirection::all() {
            assert_eq!(DriveDirection::from_param(&d.param()), Some(d), "{d:?}");
        }
        assert_eq!(DriveDirection::all().len(), 12);
        for bad in ["", "v", "vq", "ux", "vxx", "--vx", "+-vx"] {
            assert_eq!(DriveDirection::from_param(bad), None, "{bad}");
        }
        assert_eq!(
            DriveDirection::from_param("+wz").map(DriveDirection::param),
            Some("wz".to_owned())
        );
    }

    #[test]
    fn a_rotation_command_turns_about_the_tool_point() {
        let lesson = Manipulability3d::default();
        let tool = kinematics::fk_space(lesson.robot(), lesson.theta()).expect("valid");
        let d = DriveDirection::from_param("wz").expect("valid");
        let v = d.twist(JacobianFrame::Space, &tool);
        // The tool point p has velocity v + ω × p = 0.
        let p = se3::parts(&tool).1;
        let w = Vector3::new(v[0], v[1], v[2]);
        let lin = Vector3::new(v[3], v[4], v[5]);
        assert!((lin + w.cross(&p)).norm() < 1e-15);
        assert_eq!(w.norm(), ANGULAR_SPEED);
    }

    #[test]
    fn every_exercise_start_is_regular_and_one_joint_makes_it_singular() {
        for seed in 0..60 {
            let inst = SingularPoseExercise::new(seed);
            let start = inst.start();
            assert!(
                !inst.check(Some(Preset::Ur5), &start).is_correct(),
                "seed {seed}"
            );
            let mut elbow = start.clone();
            elbow[2] = 0.0;
            assert!(
                inst.check(Some(Preset::Ur5), &elbow).is_correct(),
                "seed {seed}"
            );
            let mut wrist = start.clone();
            wrist[4] = std::f64::consts::PI;
            assert!(
                inst.check(Some(Preset::Ur5), &wrist).is_correct(),
                "seed {seed}"
            );
            let mut base = start.clone();
            base[0] += 0.5;
            assert!(
                !inst.check(Some(Preset::Ur5), &base).is_correct(),
                "seed {seed}"
            );
        }
    }

    #[test]
    fn malformed_parameters_are_reported_and_defaults_kept() {
        for (url, name) in [
            ("robot=r2d2", "robot"),
            ("q=1,2", "q"),
            ("frame=sideways", "frame"),
            ("scale=0", "scale"),
            ("scale=NaN", "scale"),
            ("show=all", "show"),
            ("force=maybe", "force"),
            ("drive=up", "drive"),
            ("lambda=-1", "lambda"),
            ("lambda=1e400", "lambda"),
            ("seed=-3", "seed"),
            ("cam=1,2", "cam"),
        ] {
            let (lesson, issues) = apply(url);
            assert_eq!(issues.len(), 1, "{url}: {issues:?}");
            assert_eq!(issues[0].name, name, "{url}");
            assert!(lesson.to_query().is_empty(), "{url}: defaults kept");
        }
    }

    #[test]
    fn step_is_bounded_and_stops_at_the_speed_bound() {
        let (mut lesson, issues) = apply("q=0,-45,2,-45,90,0");
        assert!(issues.is_empty(), "{issues:?}");
        lesson.play();
        let mut frames = 0;
        while lesson.step(1e9) && frames < 10_000 {
            frames += 1;
        }
        assert!(!lesson.is_playing());
        assert!(
            lesson.drive_message().is_some_and(|m| m.contains("bound")),
            "{:?}",
            lesson.drive_message()
        );
        assert!(lesson.drive_history().iter().all(|s| s.max.is_finite()));
        assert!(!lesson.step(f64::NAN), "stopped stays stopped");
    }
}
