//! Lesson `forward_kinematics`: the product of exponentials on real robots. Pick a bundled robot
//! (or paste / drop a URDF file), move the joints, and see each joint's screw axis as a line in 3D,
//! the screw table `[ω; v]` of the space or body form, the product built factor by factor, and the
//! tool pose `T(θ)` live. Homework 15 (a 7-DOF pose) and homework 8 (a point seen from the sixth
//! joint) are one click away.
//!
//! URL parameters: `robot=` a preset id, `q=` joint values (degrees, metres for prismatic joints),
//! `form=space|body`, `step=` how many factors of the product are applied (0 … n; absent: all),
//! `home=1` ghost arm at home, `hw8=1` the homework-8 point, `seed=` the exercise, `cam=` the camera.

use egui::{Color32, RichText, Ui, Vec2 as EVec2};
use nalgebra::{DMatrix, DVector, Matrix4, Vector3, Vector6};
use rbot_core::kinematics::{self, ChainState};
use rbot_core::robot::presets::Preset;
use rbot_core::robot::{JointKind, Robot};
use rbot_core::{se3, urdf};
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{OrbitCamera, Scene3d, TriadStyle, Viewport3d};

use crate::exercise::{ExerciseState, Feedback, list_exercise_ui, parse_numbers};
use crate::files::{self, FileInbox};
use crate::layout::{self, SidePanel};
use crate::robot_view::{self, RobotSource, RobotStyle};
use crate::space::{self, SEED_KEY, SplitMix64, matrix_grid, vector_text};
use crate::url_state::{ParamIssue, Query, read_flag};
use crate::widgets::{Notice, matrix_ui, notice_ui, value_row};
use crate::{Chapter, Lesson};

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

/// Which product of exponentials is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// `T = e^{[S₁]θ₁}⋯e^{[Sₙ]θₙ} M`, axes in the space frame.
    Space,
    /// `T = M e^{[B₁]θ₁}⋯e^{[Bₙ]θₙ}`, axes in the tool frame at home.
    Body,
}

impl Form {
    fn param(self) -> &'static str {
        match self {
            Self::Space => "space",
            Self::Body => "body",
        }
    }
}

/// One exercise instance: a joint given by its axis and a point (or direction), and for the body
/// variant a home pose `M`; the answer is the screw axis.
#[derive(Clone, Debug, PartialEq)]
pub struct ScrewExercise {
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Unit axis (rotation axis or slide direction).
    pub axis: Vector3<f64>,
    /// A point on the axis (revolute joints).
    pub point: Vector3<f64>,
    /// `Some(M)` asks for the body axis `B = Ad_{M⁻¹} S`; `None` for the space axis `S`.
    pub home: Option<Matrix4<f64>>,
}

impl ScrewExercise {
    /// The instance of `seed`.
    pub fn new(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let axes = [Vector3::x(), Vector3::y(), Vector3::z()];
        let sign = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
        let axis = axes[usize::try_from(rng.int(0, 2)).unwrap_or(0)] * sign;
        let kind = if rng.unit() < 0.8 {
            JointKind::Revolute
        } else {
            JointKind::Prismatic
        };
        let mut half = || f64::from(u8::try_from(rng.int(0, 8)).unwrap_or(0)) * 0.5 - 2.0;
        let point = Vector3::new(half(), half(), half());
        let home = if rng.unit() < 0.5 {
            None
        } else {
            let mut m = Matrix4::identity();
            m[(0, 3)] = f64::from(u8::try_from(rng.int(1, 4)).unwrap_or(1)) * 0.5;
            m[(2, 3)] = f64::from(u8::try_from(rng.int(0, 4)).unwrap_or(0)) * 0.5;
            Some(m)
        };
        Self {
            kind,
            axis,
            point,
            home,
        }
    }

    /// The space axis `S = [ω; −ω × q]` or `[0; v]`.
    pub fn space_axis(&self) -> Vector6<f64> {
        match self.kind {
            JointKind::Revolute => rbot_core::robot::revolute_screw(&self.axis, &self.point),
            JointKind::Prismatic => rbot_core::robot::prismatic_screw(&self.axis),
        }
    }

    /// The expected answer: `S`, or `B = Ad_{M⁻¹} S`.
    pub fn answer(&self) -> Vector6<f64> {
        let s = self.space_axis();
        match &self.home {
            None => s,
            Some(m) => se3::adjoint(&se3::inverse(m)) * s,
        }
    }

    /// The question, in words.
    pub fn prompt(&self) -> String {
        let joint = match self.kind {
            JointKind::Revolute => format!(
                "A revolute joint turns about ω = {} through the point q = {}.",
                vector_text(self.axis.as_slice()),
                vector_text(self.point.as_slice())
            ),
            JointKind::Prismatic => format!(
                "A prismatic joint slides along v = {}.",
                vector_text(self.axis.as_slice())
            ),
        };
        match &self.home {
            None => format!("{joint} Type its space screw axis S = [ω; v] (six numbers)."),
            Some(m) => format!(
                "{joint} The tool's home pose M is a pure translation to {} (no rotation). Type the \
                 body screw axis B = Ad_(M⁻¹) S = [ω; v] (six numbers).",
                vector_text(se3::parts(m).1.as_slice())
            ),
        }
    }

    /// Checks six typed numbers.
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
        if (typed - want).amax() <= ANSWER_TOLERANCE {
            return Feedback::Correct(format!(
                "{} = {}.",
                if self.home.is_some() { "B" } else { "S" },
                vector_text(want.as_slice())
            ));
        }
        let s = self.space_axis();
        let hint = if (typed - (-want)).amax() <= ANSWER_TOLERANCE {
            "Every sign is flipped: v = −ω × q, i.e. q × ω, not ω × q."
        } else if self.kind == JointKind::Revolute
            && (Vector3::new(typed[3], typed[4], typed[5]) - self.point).amax() <= ANSWER_TOLERANCE
        {
            "The bottom half is not the point q itself (that is the notes' erratum (4.1.3)): it is v = −ω × q."
        } else if self.home.is_some() && (typed - s).amax() <= ANSWER_TOLERANCE {
            "That is the space axis S. Seen from the tool at home, the axis passes through q − p_M: apply Ad_(M⁻¹)."
        } else if (typed.fixed_rows::<3>(0) - want.fixed_rows::<3>(0)).amax() <= ANSWER_TOLERANCE {
            "ω is right; check v."
        } else {
            "Start with ω: the unit rotation axis (zero for a prismatic joint)."
        };
        Feedback::Incorrect(hint.to_owned())
    }
}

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
    seed: u64,
    exercise: ExerciseState,
}

impl Default for ForwardKinematics {
    fn default() -> Self {
        let preset = Preset::Ur5;
        let robot = preset.robot();
        let theta = default_pose(&robot);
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
            seed: DEFAULT_SEED,
            exercise: ExerciseState::default(),
        }
    }
}

/// A pose that shows every joint bent a little (30° or 0.1 m each, within the limits): the home pose
/// `θ = 0` of most arms hides what the joints do.
fn default_pose(robot: &Robot) -> DVector<f64> {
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

fn degrees_to_theta(robot: &Robot, deg: &[f64]) -> DVector<f64> {
    DVector::from_iterator(
        deg.len(),
        deg.iter()
            .enumerate()
            .map(|(i, &d)| robot_view::internal_value(robot, i, d)),
    )
}

impl ForwardKinematics {
    /// The robot shown.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// The joint values (radians, metres for prismatic joints).
    pub fn theta(&self) -> &DVector<f64> {
        &self.theta
    }

    /// The product form shown.
    pub fn form(&self) -> Form {
        self.form
    }

    /// The last URDF load message, if any.
    pub fn urdf_status(&self) -> Option<&(Notice, String)> {
        self.urdf_status.as_ref()
    }

    /// Loads a URDF text as if pasted (keeps the previous robot on error).
    pub fn load_urdf_text(&mut self, text: &str) {
        self.load_urdf(text, "the pasted text");
    }

    /// The pose after the first `k` factors of the shown form.
    pub fn partial_pose(&self, k: usize) -> Matrix4<f64> {
        self.partial_tool(k)
    }

    fn set_preset(&mut self, preset: Preset) {
        self.source = RobotSource::Preset(preset);
        self.robot = preset.robot();
        self.theta = default_pose(&self.robot);
        self.step = None;
        self.camera = None;
        self.show_hw8 = false;
    }

    fn state(&self) -> Option<ChainState> {
        kinematics::chain_state(&self.robot, &self.theta).ok()
    }

    fn steps(&self) -> usize {
        self.step.unwrap_or(self.robot.dof()).min(self.robot.dof())
    }

    /// The pose after the first `k` factors: `e^{[S₁]θ₁}⋯e^{[Sₖ]θₖ} M = M e^{[B₁]θ₁}⋯e^{[Bₖ]θₖ}`
    /// (the two forms agree factor by factor: both are the tool pose with joints `k+1 … n` at zero).
    fn partial_tool(&self, k: usize) -> Matrix4<f64> {
        let mut t = self.theta.clone();
        for i in k..t.len() {
            t[i] = 0.0;
        }
        match self.form {
            Form::Space => kinematics::poe_space(self.robot.home(), self.robot.space_screws(), &t),
            Form::Body => kinematics::poe_body(self.robot.home(), self.robot.body_screws(), &t),
        }
    }

    fn home_camera(&self) -> OrbitCamera {
        robot_view::home_camera(&self.robot)
    }

    fn load_urdf(&mut self, text: &str, origin: &str) {
        if text.len() > MAX_URDF_BYTES {
            self.urdf_status = Some((
                Notice::Error,
                format!(
                    "{origin} has {} bytes; the limit is {MAX_URDF_BYTES} (5 MB). The previous robot is kept.",
                    text.len()
                ),
            ));
            return;
        }
        match urdf::parse(text) {
            Ok(robot) => {
                self.urdf_status = Some((
                    Notice::Info,
                    format!(
                        "Loaded {} from {origin}: {} joints ({}).",
                        robot.name(),
                        robot.dof(),
                        robot.kinds()
                    ),
                ));
                self.theta = robot.zero();
                self.robot = robot.clone();
                self.source = RobotSource::Loaded(Box::new(robot));
                self.step = None;
                self.camera = None;
                self.show_hw8 = false;
            }
            Err(e) => {
                self.urdf_status = Some((
                    Notice::Error,
                    format!("{origin} was not loaded: {e}. The previous robot is kept."),
                ));
            }
        }
    }

    fn handle_dropped_files(&mut self, ui: &Ui) {
        let inbox = FileInbox::global(ui.ctx());
        inbox.collect_dropped(ui.ctx());
        if let Some((name, bytes)) = inbox.take() {
            match bytes.map(String::from_utf8) {
                Ok(Ok(text)) => self.load_urdf(&text, &name),
                Ok(Err(_)) => {
                    self.urdf_status = Some((
                        Notice::Error,
                        format!(
                            "{name} is not UTF-8 text (a URDF file is XML). The previous robot is kept."
                        ),
                    ));
                }
                Err(e) => {
                    self.urdf_status = Some((
                        Notice::Error,
                        format!("{name} could not be read: {e}. The previous robot is kept."),
                    ));
                }
            }
        }
    }

    fn intro_ui(ui: &mut Ui) {
        ui.heading("Forward kinematics: the product of exponentials");
        ui.label(
            "Each joint of a serial arm moves everything beyond it by a screw motion about its own axis. \
             Write the axes once, at the home configuration (all joints zero), and the tool pose for any \
             joint values is a product of matrix exponentials: T(θ) = e^[S₁]θ₁ ⋯ e^[Sₙ]θₙ M in the space \
             form, or T(θ) = M e^[B₁]θ₁ ⋯ e^[Bₙ]θₙ in the body form, with Bᵢ = Ad_(M⁻¹) Sᵢ. \
             Screw axes are written [ω; v], angular part first: a revolute joint about the unit axis ω \
             through q has v = −ω × q; a prismatic joint along v has ω = 0.",
        );
    }

    fn robot_ui(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            let mut current = match &self.source {
                RobotSource::Preset(p) => Some(*p),
                RobotSource::Loaded(_) => None,
            };
            let loaded = match &self.source {
                RobotSource::Loaded(r) => Some(r.name().to_owned()),
                RobotSource::Preset(_) => None,
            };
            if robot_view::preset_picker(ui, "fk_robot", &mut current, loaded.as_deref())
                && let Some(p) = current
            {
                self.set_preset(p);
            }
            if ui.button("Home (θ = 0)").clicked() {
                self.theta = self.robot.zero();
            }
        });
        let desc = self.robot.description();
        if !desc.is_empty() {
            ui.label(RichText::new(desc).small());
        }
        ui.collapsing("Load a URDF file", |ui| {
            ui.label(
                "Drop a .urdf file on the window, or paste its text here. Revolute, continuous, prismatic and \
                 fixed joints of one serial chain are read; meshes are drawn as capsules.",
            );
            ui.add(
                egui::TextEdit::multiline(&mut self.urdf_text)
                    .desired_rows(3)
                    .desired_width(f32::INFINITY)
                    .hint_text("<robot name=\"…\"> … </robot>"),
            );
            if files::picker_available(ui.ctx()) && ui.button("Open a URDF file…").clicked() {
                files::request_pick(ui.ctx(), ".urdf,.xml");
            }
            if ui.button("Load the pasted URDF").clicked() {
                let text = std::mem::take(&mut self.urdf_text);
                self.load_urdf(&text, "the pasted text");
                self.urdf_text = text;
            }
        });
        if let Some((kind, text)) = &self.urdf_status {
            notice_ui(ui, *kind, text);
        }
    }

    fn joints_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Joints").strong());
        let outcome =
            robot_view::joint_sliders(ui, &self.robot, &mut self.theta, self.hovered_joint);
        if outcome.changed {
            self.show_hw8 = self.show_hw8 && self.is_hw8_pose();
        }
        self.hovered_joint = outcome.hovered;
    }

    fn is_hw8_pose(&self) -> bool {
        self.robot.dof() == 6
            && degrees_to_theta(&self.robot, &HW8_ANGLES_DEG)
                .iter()
                .zip(self.theta.iter())
                .all(|(a, b)| (a - b).abs() < 1e-9)
    }

    fn screw_table_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("Screw axes").strong());
            ui.selectable_value(&mut self.form, Form::Space, "space form (Sᵢ)");
            ui.selectable_value(&mut self.form, Form::Body, "body form (Bᵢ)");
        });
        let (m, name) = match self.form {
            Form::Space => (self.robot.space_screws(), "S"),
            Form::Body => (self.robot.body_screws(), "B"),
        };
        ui.label(format!(
            "One column per joint, [ω; v] (rows ωx, ωy, ωz, vx, vy, vz); {}. Hover a column's joint slider name to find it in the view.",
            match self.form {
                Form::Space => "expressed in the base frame {s} at home",
                Form::Body => "expressed in the tool frame {b} at home: Bᵢ = Ad_(M⁻¹) Sᵢ",
            }
        ));
        let dm = DMatrix::from_column_slice(6, m.ncols(), m.as_slice());
        egui::ScrollArea::horizontal()
            .id_salt("fk_screws_scroll")
            .show(ui, |ui| {
                ui.horizontal(|ui| {
                    ui.label(
                        RichText::new(format!(
                            "[{name}₁ … {name}{}] =",
                            robot_view::subscript_digits(m.ncols())
                        ))
                        .monospace(),
                    );
                    matrix_ui(ui, "fk_screws", &dm, self.hovered_joint);
                });
            });
        ui.label("Home pose M (the tool frame at θ = 0):");
        matrix_grid(ui, "fk_home", self.robot.home(), 3);
    }

    fn product_ui(&mut self, ui: &mut Ui) {
        let n = self.robot.dof();
        ui.label(RichText::new("The product, factor by factor").strong());
        let mut k = self.steps();
        let slider = egui::Slider::new(&mut k, 0..=n).text("factors applied");
        if ui.add(slider).changed() {
            self.step = if k == n { None } else { Some(k) };
        }
        let text = match self.form {
            Form::Space => {
                let mut s: Vec<String> = (1..=k)
                    .map(|i| {
                        format!(
                            "e^[S{}]θ{}",
                            robot_view::subscript_digits(i),
                            robot_view::subscript_digits(i)
                        )
                    })
                    .collect();
                s.push("M".to_owned());
                s.join(" ")
            }
            Form::Body => {
                let mut s = vec!["M".to_owned()];
                s.extend((1..=k).map(|i| {
                    format!(
                        "e^[B{}]θ{}",
                        robot_view::subscript_digits(i),
                        robot_view::subscript_digits(i)
                    )
                }));
                s.join(" ")
            }
        };
        ui.label(RichText::new(format!("T₍{k}₎ = {text}")).monospace());
        ui.label(
            "Applying only the first k factors gives the tool pose with joints k+1 … n still at zero — in \
             both forms (the faint frame in the view). In the space form each new factor is on the left of M \
             and moves the tool about an axis fixed in {s}; in the body form it is on the right and turns about \
             an axis fixed in the tool.",
        );
        if k > 0 {
            let factor = match self.form {
                Form::Space => kinematics::space_factors(&self.robot, &self.theta),
                Form::Body => kinematics::body_factors(&self.robot, &self.theta),
            };
            if let Ok(f) = factor {
                ui.label(format!(
                    "Factor {k}: e^[{}{}]θ{} with θ{} = {}{}",
                    if self.form == Form::Space { "S" } else { "B" },
                    robot_view::subscript_digits(k),
                    robot_view::subscript_digits(k),
                    robot_view::subscript_digits(k),
                    crate::format::fixed(
                        robot_view::display_value(&self.robot, k - 1, self.theta[k - 1]),
                        2
                    ),
                    robot_view::display_unit(&self.robot, k - 1)
                ));
                matrix_grid(ui, "fk_factor", &f[k - 1], 3);
            }
        }
        ui.label(format!("T₍{k}₎ ="));
        matrix_grid(ui, "fk_partial", &self.partial_tool(k), 3);
    }

    fn pose_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Tool pose T(θ)").strong());
        match (
            kinematics::fk_space(&self.robot, &self.theta),
            kinematics::fk_body(&self.robot, &self.theta),
        ) {
            (Ok(ts), Ok(tb)) => {
                matrix_grid(ui, "fk_t", &ts, 3);
                let (r, p) = se3::parts(&ts);
                egui::Grid::new("fk_pose_values").num_columns(2).show(ui, |ui| {
                    value_row(ui, "tool position p", &vector_text(p.as_slice()), "The last column of T: where the tool frame's origin is, in {s}, metres.");
                    let (axis, angle) = rbot_core::mr::axis_ang3(&rbot_core::so3::log(&r));
                    value_row(
                        ui,
                        "tool rotation",
                        &format!("{} about {}", crate::format::degrees(angle), vector_text(axis.as_slice())),
                        "The rotation part of T as an angle about a unit axis (its matrix logarithm).",
                    );
                    value_row(
                        ui,
                        "‖T_space − T_body‖",
                        &{
                            // Rounding noise (~1e-16) would make the number flicker between
                            // builds; below 1e-12 the forms agree to rounding.
                            let gap = (ts - tb).norm();
                            if gap < 1e-12 {
                                "< 1e-12 (equal up to rounding)".to_owned()
                            } else {
                                crate::format::number(gap, 2)
                            }
                        },
                        "The two forms of the product of exponentials give the same pose (up to rounding).",
                    );
                });
            }
            (Err(e), _) | (_, Err(e)) => {
                notice_ui(ui, Notice::Error, &e.to_string());
            }
        }
    }

    fn homework_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Homework").strong());
        ui.horizontal_wrapped(|ui| {
            if ui
                .button("Homework 15: the 7-DOF pose")
                .on_hover_text(
                    "The 7-DOF arm (our Torobo-like arm) at θ = (0, 0, −90°, 90°, 0, 0, 0)",
                )
                .clicked()
            {
                self.set_preset(Preset::ToroboLike);
                self.theta = degrees_to_theta(&self.robot, &HW15_ANGLES_DEG);
            }
            if ui
                .button("Homework 8: a point seen from joint 6")
                .on_hover_text(
                    "The UR5 at (−90°, 60°, 30°, 45°, 90°, 125°) and the point q₀ = (−2, 3, 1)",
                )
                .clicked()
            {
                self.set_preset(Preset::Ur5);
                self.theta = degrees_to_theta(&self.robot, &HW8_ANGLES_DEG);
                self.show_hw8 = true;
            }
        });
        if matches!(self.source, RobotSource::Preset(Preset::ToroboLike)) {
            ui.label(
                "The notes' Table 4.1 for this arm is inconsistent (every axis along z through the base, ω and v \
                 swapped), so its arm could not leave its own axis; this preset alternates its axes as real \
                 7-DOF arms do and states its own screw table (see the Errata lesson).",
            );
        }
        if self.show_hw8
            && let Some(state) = self.state()
        {
            let q0 = Vector3::from(HW8_POINT);
            // Frame 6 is the frame of the link moved by joint 6, here the tool flange frame.
            let t6 = state.links.last().copied().unwrap_or(state.tool);
            let t = state.tool;
            let in_tool = se3::transform_point(&se3::inverse(&t), &q0);
            let in_link6 = se3::transform_point(&se3::inverse(&t6), &q0);
            ui.label(format!(
                "q₀ = {} in {{s}}. In the tool frame: q_b = T⁻¹ q₀ = {}. In the frame of link 6 (at joint 6): {}.",
                vector_text(&HW8_POINT),
                vector_text(in_tool.as_slice()),
                vector_text(in_link6.as_slice())
            ));
        }
    }

    fn exercise_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("Exercise").strong());
            if ui
                .button("New exercise")
                .on_hover_text("Draw another random joint (the seed is in the link)")
                .clicked()
            {
                self.seed = space::next_seed(self.seed);
                self.exercise = ExerciseState::default();
            }
        });
        let inst = ScrewExercise::new(self.seed);
        list_exercise_ui(
            ui,
            "1",
            &inst.prompt(),
            if inst.home.is_some() { "B" } else { "S" },
            &mut self.exercise,
            |input| inst.check(input),
        );
    }

    fn scene_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let mut scene = Scene3d::new();
        let reach = rbot_scene::convert::f(robot_view::reach(&self.robot));
        robot_view::ground_and_base_frame(&mut scene, &palette, &self.robot);
        let Some(state) = self.state() else {
            notice_ui(
                ui,
                Notice::Error,
                "The joint values are not valid for this robot.",
            );
            return;
        };
        if self.show_home
            && let Ok(home_state) = kinematics::chain_state(&self.robot, &self.robot.zero())
        {
            robot_view::draw_robot(
                &mut scene,
                &self.robot,
                &home_state,
                &RobotStyle {
                    link: Color32::from_rgba_unmultiplied(150, 160, 200, 70),
                    tool_frame: false,
                    ..RobotStyle::default()
                },
            );
            scene.triad(
                space::pose(self.robot.home()),
                &TriadStyle {
                    length: 0.15 * reach,
                    name: "M".to_owned(),
                    axis_labels: false,
                    opacity: 0.5,
                },
            );
        }
        robot_view::draw_robot(
            &mut scene,
            &self.robot,
            &state,
            &RobotStyle {
                highlight: self.hovered_joint,
                ..RobotStyle::default()
            },
        );
        let k = self.steps();
        if k < self.robot.dof() {
            scene.triad(
                space::pose(&self.partial_tool(k)),
                &TriadStyle {
                    length: 0.18 * reach,
                    name: format!("T{}", robot_view::subscript_digits(k)),
                    axis_labels: false,
                    opacity: 0.55,
                },
            );
        }
        if self.show_hw8 {
            let q0 = Vector3::from(HW8_POINT);
            scene.sphere(space::v3(&q0), 0.03 * reach.max(1.0), palette.tip);
            scene.label(
                space::v3(&q0) + rbot_scene::glam::Vec3::Z * 0.08,
                "q₀",
                palette.tip,
            );
            scene.dashed_line(
                space::v3(&se3::parts(&state.tool).1),
                space::v3(&q0),
                palette.tip,
                1.0,
                0.05,
            );
        }
        let home = self.home_camera();
        let mut camera = self.camera.unwrap_or(home);
        let p = se3::parts(&state.tool).1;
        let view = Viewport3d::new("fk_view", &mut camera, home)
            .size(size)
            .label(format!(
                "3D view: {} with {} joints; the tool at {}",
                self.robot.name(),
                self.robot.dof(),
                vector_text(p.as_slice())
            ))
            .show(ui, &scene);
        if view.camera_changed {
            self.camera = if camera == home { None } else { Some(camera) };
        }
        ui.horizontal(|ui| {
            ui.checkbox(&mut self.show_home, "ghost arm at home (θ = 0) and M");
        });
    }

    fn side_ui(&mut self, ui: &mut Ui, narrow_scene: Option<f32>) {
        self.handle_dropped_files(ui);
        Self::intro_ui(ui);
        ui.separator();
        self.robot_ui(ui);
        ui.separator();
        self.joints_ui(ui);
        if let Some(width) = narrow_scene {
            let size = EVec2::new(width, (0.85 * width).clamp(240.0, 440.0));
            self.scene_ui(ui, size);
        }
        ui.separator();
        self.pose_ui(ui);
        ui.separator();
        self.screw_table_ui(ui);
        ui.separator();
        self.product_ui(ui);
        ui.separator();
        self.homework_ui(ui);
        ui.separator();
        self.exercise_ui(ui);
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
        let d = Self::default();
        let mut out = Vec::new();
        if self.source != d.source {
            out.push((
                robot_view::ROBOT_KEY.to_owned(),
                self.source.param().to_owned(),
            ));
        }
        let q = robot_view::joints_to_param(&self.robot, &self.theta);
        if q != robot_view::joints_to_param(&self.robot, &default_pose(&self.robot)) {
            out.push((robot_view::JOINTS_KEY.to_owned(), q));
        }
        if self.form != d.form {
            out.push(("form".to_owned(), self.form.param().to_owned()));
        }
        if let Some(k) = self.step.filter(|&k| k < self.robot.dof()) {
            out.push(("step".to_owned(), k.to_string()));
        }
        if self.show_home {
            out.push(("home".to_owned(), "1".to_owned()));
        }
        if self.show_hw8 {
            out.push(("hw8".to_owned(), "1".to_owned()));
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
        if let Some(v) = query.get("form") {
            match v.trim() {
                "space" => self.form = Form::Space,
                "body" => self.form = Form::Body,
                _ => issues.push(ParamIssue::new("form", v, "must be space or body")),
            }
        }
        if let Some(v) = query.get("step") {
            let n = self.robot.dof();
            match v.trim().parse::<usize>() {
                Ok(k) if k <= n => self.step = if k == n { None } else { Some(k) },
                _ => issues.push(ParamIssue::new(
                    "step",
                    v,
                    format!("the number of factors must be 0 to {n}"),
                )),
            }
        }
        read_flag(query, "home", &mut self.show_home, &mut issues);
        read_flag(query, "hw8", &mut self.show_hw8, &mut issues);
        space::read_seed(query, &mut self.seed, &mut issues);
        let home = self.home_camera();
        self.camera = space::read_moved_camera(query, &home, &mut issues);
        issues
    }
}
