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

use std::borrow::Cow;

use egui::{RichText, Ui, Vec2 as EVec2};
use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Vector3, Vector6};
use rbot_core::kinematics::{self, ChainState};
use rbot_core::robot::presets::Preset;
use rbot_core::robot::{JointKind, Robot, Shape};
use rbot_core::rotation::{EulerOrder, matrix_to_euler, rx, ry, rz};
use rbot_core::se3;
use rbot_core::urdf::{self, UrdfError};
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{OrbitCamera, PickId, PickShape, Scene3d, Viewport3d};

use crate::exercise::{ExerciseState, Feedback, list_exercise_ui, parse_numbers};
use crate::files::{self, FileInbox, ReadFile};
use crate::format::compact;
use crate::layout::{self, SidePanel};
use crate::robot_view::{self, RobotSource, RobotStyle};
use crate::space::{self, SEED_KEY, SplitMix64, matrix_grid, vector_text};
use crate::url_state::{ParamIssue, Query};
use crate::widgets::{Notice, matrix_ui, notice_ui, value_row};
use crate::{Chapter, Lesson};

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

/// One movable joint as the file places it, recovered from the robot [`urdf::parse`] built: the
/// joint frame relative to the previous movable joint's frame (any fixed joints in between folded
/// in), the axis in the joint frame and in the space frame, and the limits.
#[derive(Clone, Debug, PartialEq)]
pub struct JointRow {
    /// The joint's name in the file.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Limits (radians or metres), `None` when unlimited.
    pub limits: Option<(f64, f64)>,
    /// Origin of the joint frame in the previous joint's frame (the base frame for joint 1), metres.
    pub xyz: Vector3<f64>,
    /// Roll, pitch, yaw (radians) of the joint frame in the previous one: `R = Rz(y) Ry(p) Rx(r)`.
    pub rpy: Vector3<f64>,
    /// The unit axis in the joint frame (what `<axis xyz>` says, normalised).
    pub axis: Vector3<f64>,
    /// The axis in the space frame at home: `ω` (revolute) or `v` (prismatic).
    pub axis_space: Vector3<f64>,
    /// The joint frame's origin at home in the space frame, `q`.
    pub point: Vector3<f64>,
}

impl JointRow {
    /// The joint type as URDF names it. An unlimited revolute joint is shown as `continuous` (the
    /// parser reads `continuous` joints, and revolute ones without `<limit>`, as unlimited).
    pub fn type_name(&self) -> &'static str {
        match (self.kind, self.limits) {
            (JointKind::Revolute, Some(_)) => "revolute",
            (JointKind::Revolute, None) => "continuous",
            (JointKind::Prismatic, _) => "prismatic",
        }
    }
}

/// Roll, pitch, yaw (radians) of a rotation, `R = Rz(yaw) Ry(pitch) Rx(roll)` as in URDF (the ZYX
/// Euler angles, reversed); at pitch ±90° one of the equivalent triples.
pub fn rpy_of(r: &Matrix3<f64>) -> Vector3<f64> {
    matrix_to_euler(EulerOrder::Zyx, r)
        .first()
        .map_or_else(Vector3::zeros, |[yaw, pitch, roll]| {
            Vector3::new(roll, pitch, yaw)
        })
}

/// The chain of `robot`, joint by joint, as the file places it (see [`JointRow`]).
pub fn joint_rows(robot: &Robot) -> Vec<JointRow> {
    let frames = robot.link_homes();
    robot
        .joints()
        .iter()
        .enumerate()
        .map(|(i, joint)| {
            let parent = frames.get(i).copied().unwrap_or_else(Matrix4::identity);
            let frame = frames.get(i + 1).copied().unwrap_or(parent);
            let (rel_r, rel_p) = se3::parts(&(se3::inverse(&parent) * frame));
            let (r, _) = se3::parts(&frame);
            let s = robot.space_screw(i);
            let axis_space = match joint.kind {
                JointKind::Revolute => se3::angular(&s),
                JointKind::Prismatic => se3::linear(&s),
            };
            JointRow {
                name: joint.name.clone(),
                kind: joint.kind,
                limits: joint.limits,
                xyz: rel_p,
                rpy: rpy_of(&rel_r),
                axis: r.transpose() * axis_space,
                axis_space,
                point: joint.point,
            }
        })
        .collect()
}

/// The tool frame `M` relative to the frame of the last movable joint's child link: the fixed
/// joints after the last movable one, folded (identity when the tool is that link).
pub fn tool_offset(robot: &Robot) -> Matrix4<f64> {
    let last = robot
        .link_homes()
        .last()
        .copied()
        .unwrap_or_else(Matrix4::identity);
    se3::inverse(&last) * robot.home()
}

fn shape_name(shape: &Shape) -> &'static str {
    match shape {
        Shape::Box { .. } => "box",
        Shape::Cylinder { .. } => "cylinder",
        Shape::Sphere { .. } => "sphere",
        Shape::Capsule { .. } => "capsule",
    }
}

/// The shapes drawn with link `link`, e.g. `"2 cylinders, 1 box"` (or `"no shapes"`).
fn link_shapes(robot: &Robot, link: usize) -> String {
    let mut counts: Vec<(&str, usize)> = Vec::new();
    for v in robot.visuals().iter().filter(|v| v.link == link) {
        let name = shape_name(&v.shape);
        match counts.iter_mut().find(|(n, _)| *n == name) {
            Some((_, c)) => *c += 1,
            None => counts.push((name, 1)),
        }
    }
    if counts.is_empty() {
        return "no shapes".to_owned();
    }
    counts
        .iter()
        .map(|(n, c)| format!("{c} {n}{}", if *c == 1 { "" } else { "s" }))
        .collect::<Vec<_>>()
        .join(", ")
}

fn degrees_vector(v: &Vector3<f64>) -> String {
    format!(
        "({}°, {}°, {}°)",
        crate::url_state::format_number(v.x.to_degrees(), 1),
        crate::url_state::format_number(v.y.to_degrees(), 1),
        crate::url_state::format_number(v.z.to_degrees(), 1)
    )
}

fn limits_text(kind: JointKind, limits: Option<(f64, f64)>) -> String {
    match (kind, limits) {
        (_, None) => "no limits".to_owned(),
        (JointKind::Revolute, Some((lo, hi))) => format!(
            "{}° to {}°",
            crate::url_state::format_number(lo.to_degrees(), 1),
            crate::url_state::format_number(hi.to_degrees(), 1)
        ),
        (JointKind::Prismatic, Some((lo, hi))) => format!(
            "{} m to {} m",
            crate::url_state::format_number(lo, 3),
            crate::url_state::format_number(hi, 3)
        ),
    }
}

/// The robot of a bundled example, read from its URDF file (the preset itself if the file could
/// not be read, which the core's tests rule out).
fn preset_robot(preset: Preset) -> Robot {
    urdf::parse(preset.urdf()).unwrap_or_else(|_| preset.robot())
}

/// An exercise: a generated `<joint>` hanging from the base link (whose frame is the space frame),
/// with an origin `xyz`/`rpy` and an axis; the answer is its space screw axis `S = [ω; v]`.
#[derive(Clone, Debug, PartialEq)]
pub struct JointExercise {
    /// `"revolute"`, `"continuous"` or `"prismatic"`.
    pub joint_type: &'static str,
    /// The origin's `xyz` (m).
    pub xyz: Vector3<f64>,
    /// The origin's `rpy` as written (radians, multiples of 1.5708).
    pub rpy: Vector3<f64>,
    /// The `<axis xyz>` (a unit coordinate axis, possibly negative).
    pub axis: Vector3<f64>,
}

/// A quarter turn as written in the exercise's files: π/2 rounded to 4 decimals, as people type it.
#[expect(
    clippy::approx_constant,
    reason = "the rounded value is what the file shows and what is parsed"
)]
const QUARTER: f64 = 1.5708;

fn urdf_number(x: f64) -> String {
    crate::url_state::format_number(x, 4)
}

fn urdf_vector(v: &Vector3<f64>) -> String {
    format!(
        "{} {} {}",
        urdf_number(v.x),
        urdf_number(v.y),
        urdf_number(v.z)
    )
}

impl JointExercise {
    /// The instance of `seed`: one or two quarter turns in `rpy`, an axis that they turn, and (for a
    /// revolute joint) an origin off the axis, so that every usual slip gives a different answer.
    pub fn new(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let u = rng.unit();
        let joint_type = if u < 0.55 {
            "revolute"
        } else if u < 0.8 {
            "continuous"
        } else {
            "prismatic"
        };
        let mut rpy = Vector3::zeros();
        let first = usize::try_from(rng.int(0, 2)).unwrap_or(0);
        rpy[first] = if rng.unit() < 0.5 { QUARTER } else { -QUARTER };
        if rng.unit() < 0.4 {
            let second = (first + usize::try_from(rng.int(1, 2)).unwrap_or(1)) % 3;
            rpy[second] = if rng.unit() < 0.5 { QUARTER } else { -QUARTER };
        }
        let sign = if rng.unit() < 0.7 { 1.0 } else { -1.0 };
        let start = usize::try_from(rng.int(0, 2)).unwrap_or(0);
        let r = Self::rotation_of(&rpy);
        // An axis the rotation moves (one always exists: R is not the identity).
        let axis = (0..3)
            .map(|k| {
                let mut a = Vector3::zeros();
                a[(start + k) % 3] = sign;
                a
            })
            .find(|a| (r * a - a).amax() > 0.5)
            .unwrap_or_else(Vector3::x);
        let w = r * axis;
        let mut half = || f64::from(u8::try_from(rng.int(0, 4)).unwrap_or(2)) * 0.5 - 1.0;
        let mut xyz = Vector3::new(half(), half(), half());
        for _ in 0..16 {
            if w.cross(&xyz).amax() > 0.4 {
                break;
            }
            xyz = Vector3::new(half(), half(), half());
        }
        if w.cross(&xyz).amax() <= 0.4 {
            // Off the axis for certain: one unit along a direction perpendicular to it.
            xyz = w.cross(&Vector3::new(w.z, w.x, w.y)).map(f64::round);
        }
        Self {
            joint_type,
            xyz,
            rpy,
            axis,
        }
    }

    /// `Rz(yaw) Ry(pitch) Rx(roll)` of `rpy`.
    fn rotation_of(rpy: &Vector3<f64>) -> Matrix3<f64> {
        rz(rpy.z) * ry(rpy.y) * rx(rpy.x)
    }

    /// `true` for a prismatic joint.
    pub fn is_prismatic(&self) -> bool {
        self.joint_type == "prismatic"
    }

    /// The `<joint>` element shown to the student.
    pub fn snippet(&self) -> String {
        let limit = match self.joint_type {
            "revolute" => {
                "\n  <limit lower=\"-3.1416\" upper=\"3.1416\" effort=\"10\" velocity=\"1\"/>"
            }
            "prismatic" => "\n  <limit lower=\"0\" upper=\"0.5\" effort=\"10\" velocity=\"1\"/>",
            _ => "",
        };
        format!(
            "<joint name=\"j1\" type=\"{}\">\n  <parent link=\"base\"/>\n  <child link=\"link1\"/>\n  \
             <origin xyz=\"{}\" rpy=\"{}\"/>\n  <axis xyz=\"{}\"/>{limit}\n</joint>",
            self.joint_type,
            urdf_vector(&self.xyz),
            urdf_vector(&self.rpy),
            urdf_vector(&self.axis),
        )
    }

    /// A whole file around [`JointExercise::snippet`] (what "See this joint in the viewer" loads).
    pub fn urdf(&self) -> String {
        format!(
            "<robot name=\"exercise\">\n<link name=\"base\"/>\n{}\n<link name=\"link1\"/>\n</robot>\n",
            self.snippet()
        )
    }

    /// The answer, `S` of the file's one joint as [`urdf::parse`] reads it.
    ///
    /// # Errors
    /// The parser's error (the generated files are always read; a test checks it).
    pub fn try_answer(&self) -> Result<Vector6<f64>, UrdfError> {
        urdf::parse(&self.urdf()).map(|r| r.space_screw(0))
    }

    /// The answer `S = [ω; v]`: `ω = R(rpy)·axis`, `v = −ω × xyz` (revolute, continuous), or
    /// `S = [0; R(rpy)·axis]` (prismatic), as [`urdf::parse`] reads the file.
    pub fn answer(&self) -> Vector6<f64> {
        self.try_answer().unwrap_or_else(|_| {
            let w = Self::rotation_of(&self.rpy) * self.axis;
            self.screw_for(&w)
        })
    }

    fn screw_for(&self, w: &Vector3<f64>) -> Vector6<f64> {
        if self.is_prismatic() {
            rbot_core::robot::prismatic_screw(w)
        } else {
            rbot_core::robot::revolute_screw(w, &self.xyz)
        }
    }

    /// The question, in words.
    pub fn prompt(&self) -> String {
        format!(
            "This {} joint hangs from the base link, whose frame is the space frame {{s}}. \
             1.5708 stands for π/2 (a quarter turn). Type its space screw axis S = [ω; v]: six \
             numbers, angular part first.",
            self.joint_type
        )
    }

    /// Checks six typed numbers, with a hint for the usual slips.
    pub fn check(&self, input: &str) -> Feedback {
        let Some(v) = parse_numbers(input) else {
            return Feedback::Invalid("Type six numbers separated by commas, ω first.".to_owned());
        };
        if v.len() != 6 {
            return Feedback::Invalid(format!(
                "A screw axis has six entries; you typed {}.",
                v.len()
            ));
        }
        let typed = Vector6::from_column_slice(&v);
        let want = self.answer();
        let near = |x: &Vector6<f64>| (typed - x).amax() <= ANSWER_TOLERANCE;
        if near(&want) {
            return Feedback::Correct(format!("S = {}.", vector_text(want.as_slice())));
        }
        let w = se3::angular(&want);
        let lin = se3::linear(&want);
        let swapped = se3::stack(&lin, &w);
        let unrotated = self.screw_for(&self.axis);
        let wrong_order =
            self.screw_for(&(rx(self.rpy.x) * ry(self.rpy.y) * rz(self.rpy.z) * self.axis));
        let hint = if near(&swapped) {
            "The halves are swapped: a screw axis here is [ω; v], the angular part first."
        } else if near(&unrotated) {
            "The <axis> is written in the joint frame, which the origin's rpy turns: ω = R(rpy)·axis \
             with R = Rz(yaw)·Ry(pitch)·Rx(roll)."
        } else if near(&wrong_order) {
            "URDF's rpy are turns about the fixed x, y, z axes: roll first, so R = Rz(yaw)·Ry(pitch)·Rx(roll), \
             not Rx·Ry·Rz."
        } else if near(&-want) {
            "Every sign is flipped: ω points along R(rpy)·axis, the positive sense the file gives."
        } else if !self.is_prismatic() && near(&se3::stack(&w, &-lin)) {
            "ω is right, but v has the wrong sign: v = −ω × q (= q × ω), not ω × q."
        } else if !self.is_prismatic()
            && (Vector3::new(typed[3], typed[4], typed[5]) - self.xyz).amax() <= ANSWER_TOLERANCE
        {
            "The bottom half is not the point q itself: it is v = −ω × q, with q the origin's xyz."
        } else if self.is_prismatic()
            && (Vector3::new(typed[0], typed[1], typed[2])).amax() > ANSWER_TOLERANCE
        {
            "A prismatic joint does not rotate: ω = 0, and v is the slide direction R(rpy)·axis."
        } else if (Vector3::new(typed[0], typed[1], typed[2]) - w).amax() <= ANSWER_TOLERANCE {
            if self.is_prismatic() {
                "ω = 0 is right; v is the slide direction R(rpy)·axis (the origin's xyz does not matter)."
            } else {
                "ω is right; check v = −ω × q with q the origin's xyz."
            }
        } else {
            "Start with ω: turn the <axis> by the origin's rpy (zero for a prismatic joint)."
        };
        Feedback::Incorrect(hint.to_owned())
    }
}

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
    seed: u64,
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
            seed: DEFAULT_SEED,
            exercise: ExerciseState::default(),
        }
    }
}

fn bundled_path(preset: Preset) -> String {
    format!("assets/robots/{}.urdf", preset.id())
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

    /// Loads URDF text coming from `origin` ("the pasted text", a file name); on error the robot
    /// shown stays and the status says why.
    pub fn load_urdf_text(&mut self, text: &str, origin: &str) {
        match urdf::parse(text) {
            Ok(robot) => {
                self.status = Some((
                    Notice::Info,
                    format!(
                        "Loaded {} from {origin}: {} movable joints ({}).",
                        robot.name(),
                        robot.dof(),
                        robot.kinds()
                    ),
                ));
                self.theta = robot.zero();
                self.source = RobotSource::Loaded(Box::new(robot.clone()));
                self.robot = robot;
                self.text = Cow::Owned(text.to_owned());
                origin.clone_into(&mut self.origin);
                self.selected = None;
                self.hovered = None;
                self.camera = None;
            }
            Err(e) => self.reject(origin, &e.to_string()),
        }
    }

    /// Loads a file read from disk or the browser (`files::ReadFile`): its bytes must be at most
    /// [`urdf::MAX_URDF_BYTES`] and UTF-8 text.
    pub fn load_file(&mut self, (name, bytes): ReadFile) {
        match bytes {
            Err(e) => self.reject(&name, &format!("it could not be read: {e}")),
            Ok(bytes) if bytes.len() > urdf::MAX_URDF_BYTES => {
                let e = UrdfError::TooLarge {
                    bytes: bytes.len(),
                    max: urdf::MAX_URDF_BYTES,
                };
                self.reject(&name, &e.to_string());
            }
            Ok(bytes) => match String::from_utf8(bytes) {
                Ok(text) => self.load_urdf_text(&text, &name),
                Err(e) => self.reject(
                    &name,
                    &format!(
                        "it is not UTF-8 text (byte {} is not), and a URDF file is XML text",
                        e.utf8_error().valid_up_to()
                    ),
                ),
            },
        }
    }

    fn reject(&mut self, origin: &str, why: &str) {
        self.status = Some((
            Notice::Error,
            format!(
                "{origin} was not loaded: {why}. The robot shown before ({}) is kept.",
                self.robot.name()
            ),
        ));
    }

    fn set_preset(&mut self, preset: Preset) {
        *self = Self {
            source: RobotSource::Preset(preset),
            robot: preset_robot(preset),
            text: Cow::Borrowed(preset.urdf()),
            origin: bundled_path(preset),
            paste: std::mem::take(&mut self.paste),
            seed: self.seed,
            exercise: std::mem::take(&mut self.exercise),
            ..Self::default()
        };
        self.theta = self.robot.zero();
    }

    fn state(&self) -> Option<ChainState> {
        kinematics::chain_state(&self.robot, &self.theta).ok()
    }

    fn highlight(&self) -> Option<usize> {
        self.hovered.or(self.selected)
    }

    fn home_camera(&self) -> OrbitCamera {
        fitted_camera(&self.robot)
    }

    fn handle_files(&mut self, ui: &Ui) {
        let inbox = FileInbox::global(ui.ctx());
        inbox.collect_dropped(ui.ctx());
        while let Some(file) = inbox.take() {
            self.load_file(file);
        }
    }

    fn intro_ui(ui: &mut Ui) {
        ui.heading("URDF: a robot described in a file");
        ui.label(
            "A URDF file (the Unified Robot Description Format of ROS) lists links and the joints \
             between them. Each <joint> names a parent and a child link, places the joint frame in the \
             parent's frame with <origin xyz rpy> (rpy: roll, pitch, yaw about the fixed x, y, z axes, \
             so R = Rz(yaw)·Ry(pitch)·Rx(roll)), and gives the <axis> in that joint frame. Multiplying \
             the origins from the base outwards gives every joint frame at home, and from it the \
             screw axes of the product of exponentials.",
        );
    }

    fn load_ui(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            let mut current = self.preset();
            let loaded = match &self.source {
                RobotSource::Loaded(r) => Some(r.name().to_owned()),
                RobotSource::Preset(_) => None,
            };
            if robot_view::preset_picker(ui, "urdf_robot", &mut current, loaded.as_deref())
                && let Some(p) = current
            {
                self.set_preset(p);
            }
            if files::picker_available(ui.ctx())
                && ui
                    .button("Open a URDF file…")
                    .on_hover_text("Choose a .urdf file on this computer")
                    .clicked()
            {
                files::request_pick(ui.ctx(), ACCEPTED_FILES);
            }
        });
        ui.collapsing("Paste or drop a URDF file", |ui| {
            ui.label(
                "Drop a .urdf file anywhere on the window, or paste its text here. Revolute, continuous, \
                 prismatic and fixed joints of one serial chain are read; meshes are drawn as capsules.",
            );
            ui.add(
                egui::TextEdit::multiline(&mut self.paste)
                    .desired_rows(3)
                    .desired_width(f32::INFINITY)
                    .hint_text("<robot name=\"…\"> … </robot>"),
            );
            if ui.button("Load the pasted URDF").clicked() {
                let text = std::mem::take(&mut self.paste);
                self.load_urdf_text(&text, "the pasted text");
                if matches!(self.status, Some((Notice::Error, _))) {
                    self.paste = text;
                }
            }
        });
        if let Some((kind, text)) = &self.status {
            notice_ui(ui, *kind, text);
        }
    }

    fn summary_ui(&self, ui: &mut Ui) {
        egui::Grid::new("urdf_summary")
            .num_columns(2)
            .spacing([12.0, 2.0])
            .show(ui, |ui| {
                value_row(
                    ui,
                    "robot name",
                    self.robot.name(),
                    "The file's <robot name>.",
                );
                value_row(
                    ui,
                    "file",
                    &self.origin,
                    "Where the text under View source came from.",
                );
                value_row(
                    ui,
                    "movable joints",
                    &format!("{} ({})", self.robot.dof(), self.robot.kinds()),
                    "Revolute (R) and prismatic (P) joints of the chain, base first; continuous joints are \
                     revolute without limits. Fixed joints are folded into the frames after them.",
                );
                value_row(
                    ui,
                    "shapes drawn",
                    &self.robot.visuals().len().to_string(),
                    "Boxes, cylinders and spheres from the <visual> elements; a mesh becomes a capsule.",
                );
            });
    }

    fn tree_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("The chain in the file").strong());
        ui.label(
            "Links and movable joints from the base outwards. Fixed joints are not listed: the parser \
             folds each into the frames after it (so an origin below can be several origins of the \
             file multiplied), and link names are not kept — link i is what joint i moves, with \
             everything fixed to it. Click a joint to select it; hover to find its axis in the view.",
        );
        let rows = joint_rows(&self.robot);
        let highlight = self.highlight();
        let mut hovered = None;
        egui::Frame::group(ui.style()).show(ui, |ui| {
            ui.set_width(ui.available_width());
            ui.label(
                RichText::new(format!(
                    "link 0 (the base, frame {{s}}): {}",
                    link_shapes(&self.robot, 0)
                ))
                .weak(),
            );
            for (i, row) in rows.iter().enumerate() {
                let symbol = match row.kind {
                    JointKind::Revolute => "θ",
                    JointKind::Prismatic => "d",
                };
                let title = format!("joint {}: {}", i + 1, row.name);
                let mut text = RichText::new(&title).strong();
                if highlight == Some(i) {
                    text = text.color(robot_view::HIGHLIGHT);
                }
                let response = ui.horizontal_wrapped(|ui| {
                    let r = ui.selectable_label(self.selected == Some(i), text);
                    ui.label(format!(
                        "{}, {symbol}{}, {}",
                        row.type_name(),
                        i + 1,
                        limits_text(row.kind, row.limits)
                    ));
                    r
                });
                let r = response.inner;
                if r.clicked() {
                    self.selected = if self.selected == Some(i) {
                        None
                    } else {
                        Some(i)
                    };
                }
                let details = ui
                    .indent(("urdf_joint_details", i), |ui| {
                        ui.label(format!(
                            "origin xyz {} m, rpy {} in {}; axis {} in the joint frame",
                            compact(row.xyz.as_slice()),
                            degrees_vector(&row.rpy),
                            if i == 0 {
                                "the base frame".to_owned()
                            } else {
                                format!("joint {i}'s frame")
                            },
                            compact(row.axis.as_slice()),
                        ))
                    })
                    .inner;
                if r.hovered() || details.hovered() || response.response.hovered() {
                    hovered = Some(i);
                }
                ui.label(
                    RichText::new(format!(
                        "link {}: {}",
                        i + 1,
                        link_shapes(&self.robot, i + 1)
                    ))
                    .weak(),
                );
            }
            let tool = tool_offset(&self.robot);
            let (r, p) = se3::parts(&tool);
            ui.label(
                RichText::new(format!(
                    "tool frame {{b}} (M): xyz {} m, rpy {} in joint {}'s frame",
                    compact(p.as_slice()),
                    degrees_vector(&rpy_of(&r)),
                    self.robot.dof()
                ))
                .weak(),
            );
        });
        if hovered.is_some() {
            self.hover_seen = hovered;
        }
    }

    fn selected_ui(&self, ui: &mut Ui) {
        let Some(i) = self.selected.filter(|&i| i < self.robot.dof()) else {
            return;
        };
        let rows = joint_rows(&self.robot);
        let row = &rows[i];
        let s = self.robot.space_screw(i);
        let b = self.robot.body_screws().column(i).into_owned();
        ui.label(RichText::new(format!("Selected: joint {} ({})", i + 1, row.name)).strong());
        egui::Grid::new("urdf_selected")
            .num_columns(2)
            .spacing([12.0, 2.0])
            .show(ui, |ui| {
                let (name, explanation) = match row.kind {
                    JointKind::Revolute => (
                        "ω (axis in {s})",
                        "The joint frame's rotation at home applied to the file's <axis>.",
                    ),
                    JointKind::Prismatic => (
                        "v (slide direction in {s})",
                        "The joint frame's rotation at home applied to the file's <axis>.",
                    ),
                };
                value_row(ui, name, &compact(row.axis_space.as_slice()), explanation);
                value_row(
                    ui,
                    "q (joint origin in {s})",
                    &compact(row.point.as_slice()),
                    "The product of the origins from the base down to this joint, at home.",
                );
                value_row(
                    ui,
                    "selected S",
                    &compact(s.as_slice()),
                    "[ω; v] with v = −ω × q (revolute), or [0; v] (prismatic).",
                );
                value_row(
                    ui,
                    "selected B",
                    &compact(b.as_slice()),
                    "The same axis seen from the tool at home: B = Ad_(M⁻¹) S.",
                );
            });
    }

    fn screws_ui(&self, ui: &mut Ui) {
        let n = self.robot.dof();
        let highlight = self.highlight();
        ui.label(RichText::new("Screw axes extracted from the file").strong());
        ui.label(
            "One column per movable joint, angular part first: rows ωx, ωy, ωz, then vx, vy, vz. A \
             revolute joint about ω through q has S = [ω; −ω × q]; a prismatic joint along v has \
             S = [0; v]. All at home (θ = 0), in the base frame {s}.",
        );
        let last = robot_view::subscript_digits(n);
        let table = |ui: &mut Ui, id: &str, name: &str, m: &nalgebra::Matrix6xX<f64>| {
            let dm = DMatrix::from_column_slice(6, m.ncols(), m.as_slice());
            egui::ScrollArea::horizontal()
                .id_salt(format!("{id}_scroll"))
                .show(ui, |ui| {
                    ui.horizontal(|ui| {
                        ui.label(RichText::new(format!("[{name}₁ … {name}{last}] =")).monospace());
                        matrix_ui(ui, id, &dm, highlight);
                    });
                });
        };
        table(ui, "urdf_space", "S", self.robot.space_screws());
        ui.label("The tool frame at home, M (the tool-named link, or the last link):");
        matrix_grid(ui, "urdf_home", self.robot.home(), 3);
        ui.label(
            "The body screw axes, Bᵢ = Ad_(M⁻¹) Sᵢ (the same axes seen from the tool at home):",
        );
        table(ui, "urdf_body", "B", self.robot.body_screws());
    }

    fn pose_ui(&self, ui: &mut Ui) {
        match kinematics::fk_space(&self.robot, &self.theta) {
            Ok(t) => {
                ui.label(RichText::new("Tool pose T(θ) = e^[S₁]θ₁ ⋯ e^[Sₙ]θₙ M").strong());
                matrix_grid(ui, "urdf_t", &t, 3);
                egui::Grid::new("urdf_pose")
                    .num_columns(2)
                    .spacing([12.0, 2.0])
                    .show(ui, |ui| {
                        value_row(
                            ui,
                            "tool position p",
                            &vector_text(se3::parts(&t).1.as_slice()),
                            "Where the tool frame's origin is, in {s}, metres.",
                        );
                    });
            }
            Err(e) => {
                notice_ui(ui, Notice::Error, &e.to_string());
            }
        }
    }

    fn source_ui(&self, ui: &mut Ui) {
        let lines = self.text.lines().count();
        egui::CollapsingHeader::new(format!(
            "View source ({lines} lines, {} bytes)",
            self.text.len()
        ))
        .id_salt("urdf_source")
        .show(ui, |ui| {
            let shown = shown_prefix(&self.text, MAX_SOURCE_SHOWN);
            egui::ScrollArea::both()
                .id_salt("urdf_source_scroll")
                .max_height(320.0)
                .show(ui, |ui| {
                    let mut view: &str = shown;
                    ui.add(
                        egui::TextEdit::multiline(&mut view)
                            .code_editor()
                            .desired_width(f32::INFINITY),
                    );
                });
            if shown.len() < self.text.len() {
                ui.label(format!(
                    "Only the first {} of {} bytes are shown.",
                    shown.len(),
                    self.text.len()
                ));
            }
        });
    }

    fn exercise_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("Exercise").strong());
            if ui
                .button("New exercise")
                .on_hover_text("Generate another joint (the seed is in the link)")
                .clicked()
            {
                self.seed = space::next_seed(self.seed);
                self.exercise = ExerciseState::default();
            }
        });
        let inst = JointExercise::new(self.seed);
        egui::Frame::group(ui.style()).show(ui, |ui| {
            ui.set_width(ui.available_width());
            egui::ScrollArea::horizontal()
                .id_salt("urdf_exercise_snippet")
                .show(ui, |ui| {
                    ui.add(egui::Label::new(RichText::new(inst.snippet()).monospace()).extend());
                });
        });
        list_exercise_ui(ui, "1", &inst.prompt(), "S", &mut self.exercise, |input| {
            inst.check(input)
        });
        if self
            .exercise
            .feedback
            .as_ref()
            .is_some_and(Feedback::is_correct)
            && ui
                .button("See this joint in the viewer")
                .on_hover_text("Read the exercise's file as a robot (it replaces the robot shown)")
                .clicked()
        {
            self.load_urdf_text(&inst.urdf(), "the exercise");
        }
    }

    fn scene_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let Some(state) = self.state() else {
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
                highlight: self.highlight(),
                ..RobotStyle::default()
            },
        );
        let radius = 0.06 * rbot_scene::convert::f(robot_view::reach(&self.robot));
        for (i, p) in state.joint_points.iter().enumerate() {
            if let Ok(id) = u32::try_from(i) {
                scene.pickable(
                    PickId(id),
                    PickShape::Sphere {
                        center: space::v3(p),
                        radius,
                    },
                );
            }
        }
        let home = self.home_camera();
        let mut camera = self.camera.unwrap_or(home);
        let p = se3::parts(&state.tool).1;
        let view = Viewport3d::new("urdf_view", &mut camera, home)
            .size(size)
            .label(format!(
                "3D view: {} from its URDF file, {} movable joints; the tool at {}",
                self.robot.name(),
                self.robot.dof(),
                vector_text(p.as_slice())
            ))
            .show(ui, &scene);
        let picked = view
            .hovered
            .and_then(|id| usize::try_from(id.0).ok())
            .filter(|&i| i < self.robot.dof());
        if let Some(d) = view.drag {
            // A drag that starts on a joint still turns the view.
            camera.orbit(d.pointer_delta);
        }
        if view.response.clicked()
            && let Some(i) = picked
        {
            self.selected = Some(i);
        }
        if picked.is_some() {
            self.hover_seen = picked;
        }
        if camera != self.camera.unwrap_or(home) {
            self.camera = if camera == home { None } else { Some(camera) };
        }
        ui.label(
            RichText::new(
                "Blue: revolute joints, teal: prismatic, orange: the joint hovered or selected; each line \
                 is a joint's screw axis. {s} is the base frame, {b} the tool frame.",
            )
            .small(),
        );
    }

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

/// A camera that frames the robot at home (θ = 0, the pose the file describes, often stretched
/// out): aimed at the middle of the base, the joints and the tool, far enough to see them all, from
/// the right front (mostly from +y, so that an arm stretched along x is seen from its side), above.
fn fitted_camera(robot: &Robot) -> OrbitCamera {
    let mut points: Vec<Vector3<f64>> = vec![Vector3::zeros(), se3::parts(robot.home()).1];
    points.extend(robot.joints().iter().map(|j| j.point));
    points.extend(robot.link_homes().iter().map(|l| se3::parts(l).1));
    let lo = points.iter().fold(points[0], |a, p| a.inf(p));
    let hi = points.iter().fold(points[0], |a, p| a.sup(p));
    let centre = (lo + hi) * 0.5;
    let radius = points
        .iter()
        .map(|p| (p - centre).norm())
        .fold(0.2, f64::max);
    OrbitCamera::new(
        space::v3(&centre),
        rbot_scene::convert::f(4.5 * radius),
        55_f32.to_radians(),
        25_f32.to_radians(),
    )
}

/// The longest prefix of `text` of at most `max` bytes that ends at a character boundary.
fn shown_prefix(text: &str, max: usize) -> &str {
    if text.len() <= max {
        return text;
    }
    let mut end = max;
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    &text[..end]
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
        let mut out = Vec::new();
        let loaded = matches!(self.source, RobotSource::Loaded(_));
        if self.source != RobotSource::Preset(DEFAULT_PRESET) {
            out.push((
                robot_view::ROBOT_KEY.to_owned(),
                self.source.param().to_owned(),
            ));
        }
        if !loaded {
            let q = robot_view::joints_to_param(&self.robot, &self.theta);
            if q != robot_view::joints_to_param(&self.robot, &self.robot.zero()) {
                out.push((robot_view::JOINTS_KEY.to_owned(), q));
            }
            if let Some(i) = self.selected {
                out.push((SELECTED_KEY.to_owned(), (i + 1).to_string()));
            }
        }
        if self.seed != DEFAULT_SEED {
            out.push((SEED_KEY.to_owned(), self.seed.to_string()));
        }
        if !loaded && let Some(c) = &self.camera {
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
        if let Some(v) = query.get(SELECTED_KEY) {
            let n = self.robot.dof();
            match v.trim().parse::<usize>() {
                Ok(k) if (1..=n).contains(&k) => self.selected = Some(k - 1),
                _ => issues.push(ParamIssue::new(
                    SELECTED_KEY,
                    v,
                    format!(
                        "the selected joint must be a whole number from 1 to {n} ({} has {n} movable joints)",
                        self.robot.name()
                    ),
                )),
            }
        }
        space::read_seed(query, &mut self.seed, &mut issues);
        let home = self.home_camera();
        self.camera = space::read_moved_camera(query, &home, &mut issues);
        issues
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_bundled_example_reads_and_its_rows_rebuild_the_screws() {
        for p in Preset::ALL {
            let robot = urdf::parse(p.urdf()).expect("bundled files read");
            let rows = joint_rows(&robot);
            assert_eq!(rows.len(), robot.dof());
            // Rebuild the home frames from the rows: the product of the relative origins.
            let mut frame = Matrix4::identity();
            for (i, row) in rows.iter().enumerate() {
                frame *= urdf::rpy_transform(&row.xyz, &row.rpy);
                let (r, q) = se3::parts(&frame);
                let w = r * row.axis;
                let s = match row.kind {
                    JointKind::Revolute => rbot_core::robot::revolute_screw(&w, &q),
                    JointKind::Prismatic => rbot_core::robot::prismatic_screw(&w),
                };
                assert!(
                    (s - robot.space_screw(i)).amax() < 1e-9,
                    "{} joint {i}",
                    p.id()
                );
                assert!((q - row.point).amax() < 1e-9);
            }
            let m = frame * tool_offset(&robot);
            assert!((m - robot.home()).amax() < 1e-9, "{}", p.id());
        }
    }

    #[test]
    fn exercise_files_read_and_the_answer_is_the_formula() {
        for seed in 0..300 {
            let inst = JointExercise::new(seed);
            let s = inst.try_answer().expect("the generated file reads");
            let w = JointExercise::rotation_of(&inst.rpy) * inst.axis;
            assert!((s - inst.screw_for(&w)).amax() < 1e-9, "seed {seed}");
            // The rpy turn the axis, and a revolute joint's origin is off its axis.
            assert!((w - inst.axis).amax() > 0.5, "seed {seed}");
            if !inst.is_prismatic() {
                assert!(w.cross(&inst.xyz).amax() > 0.3, "seed {seed}: {inst:?}");
            }
        }
    }

    #[test]
    fn the_source_shown_is_cut_at_a_character_boundary() {
        let text = "αβγ".repeat(10);
        let shown = shown_prefix(&text, 5);
        assert_eq!(shown, "αβ");
        assert_eq!(shown_prefix("abc", 10), "abc");
    }
}
