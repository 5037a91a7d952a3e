//! Lesson `manipulability_planar`: joint sliders and the manipulability ellipse of planar 2R and 3R
//! arms (chapter 4, singularities and the manipulability ellipsoid; homework 16 of the notes).
//!
//! URL parameters: `robot=2r|3r`, `l=` link lengths, `q=` joint angles in degrees, `ellipse=velocity|
//! force|both|none`, `fscale=` force-ellipse drawing scale, `sweep=` the joint swept in the plot
//! (1-based), `workspace=0|1`, `view=cx,cy,half_extent` (the 2D camera, only when moved).

use std::ops::RangeInclusive;

use egui::{Align2, RichText, Slider, Stroke, Ui, Vec2 as EVec2};
use egui_plot::{Line, Plot, PlotPoints, Points, VLine};
use rbot_core::errata;
use rbot_core::kinematics::{PlanarArm, workspace_radii};
use rbot_core::manipulability::{
    Ellipse2, Manipulability, PlanarReport, planar_best_angle, planar_report, planar_sweep,
};
use rbot_scene::glam::Vec2;
use rbot_scene::palette::Palette;
use rbot_scene::{Camera2d, Painter2d, View2d, convert};

use crate::exercise::{ExerciseState, Feedback, numeric_exercise_ui, state_exercise_ui};
use crate::format;
use crate::layout::{self, SidePanel};
use crate::url_state::{
    ParamIssue, Query, format_list, format_number, parse_list, parse_number, read_flag, read_list,
    read_param,
};
use crate::widgets::{Notice, matrix_ui, notice_ui, value_row};
use crate::{Chapter, Lesson};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "manipulability_planar";

/// Allowed link lengths (sliders and URL).
pub const LENGTH_RANGE: RangeInclusive<f64> = 0.1..=3.0;
/// Allowed joint angles in degrees (sliders and URL).
pub const ANGLE_RANGE_DEG: RangeInclusive<f64> = -180.0..=180.0;
/// Allowed force-ellipse drawing scale.
pub const FORCE_SCALE_RANGE: RangeInclusive<f64> = 0.05..=5.0;
/// Isotropy below which the lesson warns that the arm is close to a singularity (κ > 20).
pub const NEAR_SINGULAR_ISOTROPY: f64 = 0.05;
/// Samples in the sweep plot (one per degree, both ends included).
const SWEEP_SAMPLES: usize = 361;

/// Which planar arm is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Robot {
    /// Two revolute joints.
    TwoR,
    /// Three revolute joints (the arm of homework 16).
    ThreeR,
}

impl Robot {
    /// URL value.
    pub fn slug(self) -> &'static str {
        match self {
            Self::TwoR => "2r",
            Self::ThreeR => "3r",
        }
    }

    /// Parses a URL value.
    pub fn from_slug(s: &str) -> Option<Self> {
        match s.to_ascii_lowercase().as_str() {
            "2r" => Some(Self::TwoR),
            "3r" => Some(Self::ThreeR),
            _ => None,
        }
    }

    /// Number of joints.
    pub fn dof(self) -> usize {
        match self {
            Self::TwoR => 2,
            Self::ThreeR => 3,
        }
    }

    /// Name shown in the UI.
    pub fn name(self) -> &'static str {
        match self {
            Self::TwoR => "2R arm",
            Self::ThreeR => "3R arm",
        }
    }

    fn index(self) -> usize {
        match self {
            Self::TwoR => 0,
            Self::ThreeR => 1,
        }
    }

    fn default_arm(self) -> ArmState {
        match self {
            Self::TwoR => ArmState {
                lengths: vec![1.0, 1.0],
                q_rad: vec![30f64.to_radians(), 60f64.to_radians()],
            },
            Self::ThreeR => ArmState {
                lengths: vec![1.0, 1.0, 1.0],
                q_rad: vec![20f64.to_radians(), 50f64.to_radians(), 40f64.to_radians()],
            },
        }
    }
}

/// Which ellipse(s) to draw at the tip.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EllipseMode {
    /// The velocity ellipse only.
    Velocity,
    /// The force ellipse only.
    Force,
    /// Both.
    Both,
    /// Neither.
    None,
}

impl EllipseMode {
    const ALL: [Self; 4] = [Self::Velocity, Self::Force, Self::Both, Self::None];

    fn slug(self) -> &'static str {
        match self {
            Self::Velocity => "velocity",
            Self::Force => "force",
            Self::Both => "both",
            Self::None => "none",
        }
    }

    fn label(self) -> &'static str {
        match self {
            Self::Velocity => "Velocity",
            Self::Force => "Force",
            Self::Both => "Both",
            Self::None => "None",
        }
    }

    fn velocity(self) -> bool {
        matches!(self, Self::Velocity | Self::Both)
    }

    fn force(self) -> bool {
        matches!(self, Self::Force | Self::Both)
    }
}

/// Link lengths and joint angles of one arm.
#[derive(Clone, Debug, PartialEq)]
struct ArmState {
    lengths: Vec<f64>,
    q_rad: Vec<f64>,
}

/// The lesson state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct ManipulabilityPlanar {
    /// The arm shown.
    robot: Robot,
    /// State of the 2R and the 3R arm (switching keeps each arm's pose).
    arms: [ArmState; 2],
    /// Which ellipses are drawn.
    ellipse: EllipseMode,
    /// Drawing scale of the force ellipse (its semi-axes are 1/σ, in a different unit than lengths).
    force_scale: f64,
    /// Draw the workspace boundary circles.
    show_workspace: bool,
    /// Joint swept in the plot, 0-based.
    sweep_joint: usize,
    /// The 2D camera; `None` follows the home view (fitted to the arm's reach).
    camera: Option<Camera2d>,
    /// Exercise answers and verdicts.
    exercises: [ExerciseState; 3],
    /// Joint whose slider is hovered (highlighted in the scene and in J); not part of the state.
    hovered_joint: Option<usize>,
}

impl Default for ManipulabilityPlanar {
    fn default() -> Self {
        Self {
            robot: Robot::ThreeR,
            arms: [Robot::TwoR.default_arm(), Robot::ThreeR.default_arm()],
            ellipse: EllipseMode::Velocity,
            force_scale: 0.5,
            show_workspace: true,
            sweep_joint: 1,
            camera: None,
            exercises: Default::default(),
            hovered_joint: None,
        }
    }
}

impl ManipulabilityPlanar {
    /// The current robot.
    pub fn robot(&self) -> Robot {
        self.robot
    }

    /// Link lengths of the current arm.
    pub fn lengths(&self) -> &[f64] {
        &self.arms[self.robot.index()].lengths
    }

    /// Joint angles of the current arm, radians.
    pub fn joint_angles_rad(&self) -> &[f64] {
        &self.arms[self.robot.index()].q_rad
    }

    /// Sets the joint angles of the current arm (radians), wrapped to (−π, π] like the sliders; wrong
    /// lengths or non-finite values are ignored.
    pub fn set_joint_angles_rad(&mut self, q: &[f64]) {
        let arm = &mut self.arms[self.robot.index()];
        if q.len() == arm.q_rad.len() && q.iter().all(|a| a.is_finite()) {
            arm.q_rad = q
                .iter()
                .map(|&a| rbot_core::angles::wrap_to_pi(a))
                .collect();
        }
    }

    /// Forward kinematics, Jacobian and manipulability at the current state.
    ///
    /// # Errors
    /// Only if the state holds a non-finite number, which the controls and the URL parser prevent.
    pub fn report(&self) -> Result<PlanarReport, String> {
        let arm = &self.arms[self.robot.index()];
        let planar = PlanarArm::new(arm.lengths.clone()).map_err(|e| e.to_string())?;
        planar
            .check_configuration(&arm.q_rad)
            .map_err(|e| e.to_string())?;
        planar_report(&arm.lengths, &arm.q_rad).map_err(|e| e.to_string())
    }

    fn home_camera(&self) -> Camera2d {
        let (_, reach) = workspace_radii(self.lengths());
        Camera2d::new(Vec2::ZERO, convert::f(1.6 * reach))
    }

    fn arm_mut(&mut self) -> &mut ArmState {
        &mut self.arms[self.robot.index()]
    }

    fn set_pose_deg(&mut self, q_deg: &[f64]) {
        let q: Vec<f64> = q_deg.iter().map(|d| d.to_radians()).collect();
        self.set_joint_angles_rad(&q);
    }

    // ---- UI -------------------------------------------------------------------------------------

    fn intro_ui(ui: &mut Ui) {
        ui.label(
            "Each joint adds one column to the Jacobian J: the velocity the tip gets when that joint \
             alone turns at 1 rad/s. Limit the joint speeds to ‖dθ/dt‖ ≤ 1 and the tip velocities you can \
             reach fill an ellipse whose half-axes are the singular values σ of J. A large, round \
             ellipse means the tip moves easily in every direction; a thin one means one direction is \
             hard; a collapsed one is a singularity.",
        );
    }

    fn controls_ui(&mut self, ui: &mut Ui) {
        ui.spacing_mut().slider_width = (ui.available_width() - 150.0).clamp(100.0, 220.0);
        ui.horizontal(|ui| {
            ui.label("Robot:");
            for robot in [Robot::TwoR, Robot::ThreeR] {
                if ui
                    .selectable_label(self.robot == robot, robot.name())
                    .clicked()
                {
                    self.robot = robot;
                    self.sweep_joint = self.sweep_joint.min(robot.dof() - 1);
                }
            }
        });

        ui.add_space(4.0);
        ui.label(RichText::new("Link lengths").strong());
        let dof = self.robot.dof();
        for i in 0..dof {
            let arm = self.arm_mut();
            ui.add(
                Slider::new(&mut arm.lengths[i], LENGTH_RANGE)
                    .text(format!("l{}", i + 1))
                    .suffix(" m")
                    .max_decimals(3),
            );
        }

        ui.add_space(4.0);
        ui.label(RichText::new("Joint angles").strong());
        self.hovered_joint = None;
        for i in 0..dof {
            let mut deg = self.joint_angles_rad()[i].to_degrees();
            let response = ui.add(
                Slider::new(&mut deg, ANGLE_RANGE_DEG)
                    .text(format!("θ{}", i + 1))
                    .suffix("°")
                    .max_decimals(2),
            );
            if response.changed() && deg.is_finite() {
                self.arm_mut().q_rad[i] = deg.to_radians();
            }
            if response.hovered() || response.dragged() {
                self.hovered_joint = Some(i);
            }
        }

        ui.horizontal_wrapped(|ui| {
            ui.label("Poses:");
            // Every joint at 0° except θ2.
            for (label, hint, theta2_deg) in [
                (
                    "Stretched",
                    "Every joint at 0°: the arm points along x",
                    0.0,
                ),
                (
                    "Folded",
                    "θ2 = 180°: the second link folds back onto the first",
                    180.0,
                ),
                ("Elbow 90°", "θ2 = 90°, all other joints at 0°", 90.0),
            ] {
                if ui.button(label).on_hover_text(hint).clicked() {
                    let mut pose = vec![0.0; dof];
                    pose[1] = theta2_deg;
                    self.set_pose_deg(&pose);
                }
            }
            if ui
                .button("Reset")
                .on_hover_text("Back to this lesson's starting state")
                .clicked()
            {
                self.reset();
            }
        });

        ui.add_space(4.0);
        ui.horizontal_wrapped(|ui| {
            ui.label("Ellipse:");
            for mode in EllipseMode::ALL {
                ui.selectable_value(&mut self.ellipse, mode, mode.label());
            }
        });
        if self.ellipse.force() {
            ui.add(
                Slider::new(&mut self.force_scale, FORCE_SCALE_RANGE)
                    .logarithmic(true)
                    .text("force scale")
                    .max_decimals(2),
            )
            .on_hover_text(
                "The force ellipse has semi-axes 1/σ (force per unit joint torque), a different unit \
                 than lengths, so it is drawn at this scale.",
            );
        }
        ui.checkbox(&mut self.show_workspace, "Show workspace boundary");
    }

    fn values_ui(&self, ui: &mut Ui, report: &PlanarReport) {
        let m = &report.manipulability;
        let (tip_x, tip_y, phi) = report.tip;
        let tip = (tip_x, tip_y);

        ui.label(RichText::new("Tip").strong());
        egui::Grid::new("mp_tip").num_columns(2).show(ui, |ui| {
            value_row(
                ui,
                "x",
                format::fixed(tip.0, 4).trim(),
                "Tip position along the base x axis (m)",
            );
            value_row(
                ui,
                "y",
                format::fixed(tip.1, 4).trim(),
                "Tip position along the base y axis (m)",
            );
            value_row(
                ui,
                "φ",
                &format::degrees(rbot_core::angles::wrap_to_pi(phi)),
                "Orientation of the last link: θ1 + … + θn, wrapped to (−180°, 180°]",
            );
        });

        ui.add_space(4.0);
        ui.label(RichText::new("Jacobian J (rows ẋ, ẏ; one column per joint)").strong())
            .on_hover_text(
                "Column j is the tip velocity when joint j turns at 1 rad/s: ẑ × (p_tip − p_j).",
            );
        matrix_ui(ui, "mp_jacobian", &report.jacobian, self.hovered_joint);

        ui.add_space(4.0);
        ui.label(RichText::new("Manipulability").strong());
        egui::Grid::new("mp_measures").num_columns(2).show(ui, |ui| {
            for (i, s) in m.singular_values.iter().enumerate() {
                let below = i >= m.rank;
                let text = if below {
                    format!("{} (rank tolerance: counts as 0)", format::number(*s, 3))
                } else {
                    format::number(*s, 4)
                };
                value_row(
                    ui,
                    &format!("σ{}", i + 1),
                    &text,
                    "Singular value of J: a half-axis of the velocity ellipse",
                );
            }
            value_row(
                ui,
                "w = √det(J Jᵀ)",
                &format::number(m.yoshikawa, 4),
                "Yoshikawa's measure: the product of the singular values, proportional to the ellipse's area",
            );
            value_row(
                ui,
                "κ = σ1/σ2",
                &format::number(m.condition_number, 4),
                "Condition number: 1 for a circle, ∞ at a singularity",
            );
            value_row(
                ui,
                "isotropy 1/κ",
                &format::number(m.isotropy, 4),
                "Isotropy index between 0 (singular) and 1 (round ellipse)",
            );
            value_row(ui, "rank J", &m.rank.to_string(), "Numerical rank of J");
        });

        ui.add_space(4.0);
        if m.is_singular() {
            notice_ui(
                ui,
                Notice::Warning,
                "Singular configuration: the joints and the tip lie on one line, so J has rank 1 and no \
                 joint speeds can move the tip along the red direction — the ellipse has collapsed to a \
                 segment and w = 0.",
            );
        } else if m.isotropy < NEAR_SINGULAR_ISOTROPY {
            notice_ui(
                ui,
                Notice::Warning,
                &format!(
                    "Close to a singularity: κ = {}, so moving the tip along the ellipse's short axis needs \
                     {} times the joint speed that the long axis needs.",
                    format::number(m.condition_number, 3),
                    format::number(m.condition_number, 3)
                ),
            );
        } else {
            notice_ui(
                ui,
                Notice::Info,
                "Regular configuration: the tip can move in every direction.",
            );
        }
    }

    fn scene_ui(&mut self, ui: &mut Ui, report: &PlanarReport, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = self.home_camera();
        let mut camera = self.camera.unwrap_or(home);
        let scene = Scene::new(self, report, palette);
        let (view, ()) = View2d::new(&mut camera, home)
            .size(size)
            .show(ui, |p| scene.draw(p));
        if let Some(w) = view.hover_world {
            ui.painter().text(
                view.response.rect.left_bottom() + EVec2::new(8.0, -8.0),
                Align2::LEFT_BOTTOM,
                format!(
                    "({}, {})",
                    format_number(f64::from(w.x), 2),
                    format_number(f64::from(w.y), 2)
                ),
                egui::FontId::monospace(12.0),
                palette.text,
            );
        }
        if view.camera_changed {
            self.camera = if camera == home { None } else { Some(camera) };
        }
    }

    fn plot_ui(&mut self, ui: &mut Ui, report: &PlanarReport, height: f32) {
        let dof = self.robot.dof();
        ui.horizontal(|ui| {
            ui.label("Sweep:");
            for j in 0..dof {
                ui.selectable_value(&mut self.sweep_joint, j, format!("θ{}", j + 1));
            }
            ui.label(RichText::new("(click the plot to set the angle)").weak());
        });
        let joint = self.sweep_joint.min(dof - 1);
        let lengths = self.lengths().to_vec();
        let q = self.joint_angles_rad().to_vec();
        let sweep: Vec<[f64; 2]> = planar_sweep(&lengths, &q, joint, SWEEP_SAMPLES)
            .into_iter()
            .map(|[theta, w]| [theta.to_degrees(), w])
            .collect();
        let current_deg = q[joint].to_degrees();
        let current_w = report.manipulability.yoshikawa;
        let palette = Palette::for_ui(ui);
        let response = Plot::new("mp_sweep_plot")
            .height(height)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .allow_double_click_reset(false)
            .include_x(-180.0)
            .include_x(180.0)
            .include_y(0.0)
            .x_axis_label(format!("θ{} (°)", joint + 1))
            .y_axis_label("w")
            .show(ui, |plot_ui| {
                plot_ui.line(
                    Line::new(format!("w(θ{})", joint + 1), PlotPoints::from(sweep))
                        .color(palette.velocity)
                        .width(2.0),
                );
                plot_ui.vline(VLine::new("current", current_deg).color(palette.joint));
                plot_ui.points(
                    Points::new("pose", vec![[current_deg, current_w]])
                        .radius(4.0)
                        .color(palette.joint),
                );
                let pressed = plot_ui.response().clicked() || plot_ui.response().dragged();
                if pressed {
                    plot_ui.pointer_coordinate()
                } else {
                    None
                }
            });
        if let Some(point) = response.inner {
            let deg = point
                .x
                .clamp(*ANGLE_RANGE_DEG.start(), *ANGLE_RANGE_DEG.end());
            if deg.is_finite() {
                self.arm_mut().q_rad[joint] = deg.to_radians();
            }
        }
    }

    fn exercises_ui(&mut self, ui: &mut Ui, report: &PlanarReport) {
        ui.label(RichText::new("Exercises (homework 16)").strong());
        let lengths = self.lengths().to_vec();
        let [ex1, ex2, ex3] = &mut self.exercises;
        exercise_largest_ellipse(ui, ex1, &lengths);
        exercise_stretched_measure(ui, ex2, &lengths);
        exercise_folded_pose(ui, ex3, report);
    }

    fn errata_ui(&self, ui: &mut Ui) {
        egui::CollapsingHeader::new("Errata in the notes, §4.5 (checked live)")
            .id_salt("mp_errata")
            .show(ui, |ui| {
                let l = self.lengths();
                let q = self.joint_angles_rad();
                ui.label(
                    RichText::new(
                        "Checked at the current pose; the first two use links 1 and 2 of the arm. \
                         Deviations are distances from an independent reference.",
                    )
                    .weak(),
                );
                let checks = [
                    Some(errata::check_fk_2r(l[0], l[1], q[0], q[1])),
                    Some(errata::check_jacobian_2r(l[0], l[1], q[0], q[1], 1.0)),
                    errata::check_ellipsoid(l, q, 64),
                ];
                for (erratum, check) in errata::SECTION_4_5.iter().zip(checks) {
                    ui.group(|ui| {
                        ui.set_width(ui.available_width());
                        ui.label(RichText::new(erratum.location).strong());
                        ui.label(format!("Notes: {}", erratum.notes_say));
                        ui.label(format!("Correct: {}", erratum.correct));
                        ui.label(RichText::new(erratum_verdict(check.as_ref())).weak());
                    });
                }
            });
    }
}

/// Tolerance of the live errata checks: above rounding (≈1e-15) and finite differences (≈1e-9).
const ERRATA_TOL: f64 = 1e-6;

/// One sentence on what an erratum check found at the current pose.
fn erratum_verdict(check: Option<&errata::ErratumCheck>) -> String {
    let Some(c) = check else {
        return "Not checked at this pose: it is (nearly) singular, so J Jᵀ has no trustworthy inverse."
            .to_owned();
    };
    let numbers = format!(
        "notes' form off by {}, corrected form off by {}",
        format::number(c.notes_deviation, 3),
        format::number(c.corrected_deviation, 3)
    );
    if c.corrected_deviation > ERRATA_TOL {
        format!("Unexpected: the corrected form disagrees with the reference here ({numbers}).")
    } else if c.notes_deviation.is_infinite() {
        format!(
            "Confirmed: the notes' form does not exist for this non-square J; the corrected form holds ({numbers})."
        )
    } else if c.confirms(ERRATA_TOL) {
        format!("Confirmed at this pose: {numbers} ({}).", c.what)
    } else {
        format!(
            "At this pose both forms agree ({numbers}); the notes' form is only right in special \
             cases (a stretched arm, a square J). Move the joints to see it fail."
        )
    }
}

/// Yoshikawa's measure of the arm with `lengths` at `q_deg` (degrees).
fn measure_at_deg(lengths: &[f64], q_deg: &[f64]) -> f64 {
    let q: Vec<f64> = q_deg.iter().map(|d| d.to_radians()).collect();
    rbot_core::manipulability::yoshikawa(&rbot_core::kinematics::planar_jacobian(lengths, &q))
}

/// Homework 16, first part: the θ2 that maximises w with every other joint at 0.
fn exercise_largest_ellipse(ui: &mut Ui, ex1: &mut ExerciseState, lengths: &[f64]) {
    let dof = lengths.len();
    numeric_exercise_ui(
        ui,
        "1",
        "Hold every joint except θ2 at 0° and vary θ2 between 0° and 180°. At which θ2 is the \
         ellipse largest (w maximal) for the current link lengths?",
        "°",
        ex1,
        |answer| {
            if !(0.0..=180.0).contains(&answer) {
                return Feedback::Incorrect("Give an angle between 0° and 180°.".to_owned());
            }
            let pose = |t2_deg: f64| {
                let mut p = vec![0.0; dof];
                p[1] = t2_deg;
                p
            };
            let (best_rad, best) =
                planar_best_angle(lengths, &vec![0.0; dof], 1, 0.0..=std::f64::consts::PI);
            let best_deg = best_rad.to_degrees();
            // Accept anything at least as good as 1° either side of the optimum.
            let good_enough = measure_at_deg(lengths, &pose((best_deg - 1.0).max(0.0)))
                .min(measure_at_deg(lengths, &pose((best_deg + 1.0).min(180.0))));
            let w = measure_at_deg(lengths, &pose(answer));
            if best > 0.0 && w >= good_enough {
                Feedback::Correct(format!(
                    "w({}) = {}; the maximum is w = {} at θ2 = {}. The ellipse is largest when the \
                     links are closest to perpendicular, and shrinks to a segment at 0° and 180°.",
                    format::degrees(answer.to_radians()),
                    format::number(w, 4),
                    format::number(best, 4),
                    format::degrees(best_rad)
                ))
            } else {
                Feedback::Incorrect(format!(
                    "w = {} there, but the sweep reaches {}. Set θ2 with the slider and watch the plot.",
                    format::number(w, 4),
                    format::number(best, 4)
                ))
            }
        },
    );
}

/// Homework 16, second part: w with θ1 = 90° and the rest 0 (stretched upwards).
fn exercise_stretched_measure(ui: &mut Ui, ex2: &mut ExerciseState, lengths: &[f64]) {
    let dof = lengths.len();
    numeric_exercise_ui(
        ui,
        "2",
        "Set θ1 = 90° and every other joint to 0°. What is w, and what does the ellipse look like?",
        "w",
        ex2,
        |answer| {
            let mut pose = vec![0.0; dof];
            pose[0] = 90.0;
            let w = measure_at_deg(lengths, &pose);
            if (answer - w).abs() <= 1e-3 + 1e-2 * w.abs() {
                Feedback::Correct(
                    "The arm is stretched straight up: every column of J is horizontal, the tip \
                     cannot move along the arm, and the ellipse is a horizontal segment."
                        .to_owned(),
                )
            } else {
                Feedback::Incorrect(
                    "Press the pose buttons or set the sliders and read w from the table."
                        .to_owned(),
                )
            }
        },
    );
}

/// Homework 16, third part: a singular pose that is not fully stretched, checked on the sliders.
fn exercise_folded_pose(ui: &mut Ui, ex3: &mut ExerciseState, report: &PlanarReport) {
    state_exercise_ui(
        ui,
        "3",
        "Find a singular pose in which the tip is not at full reach (for the 3R arm: two joints at \
         180°, one at 0°, or any other fold). Pose the arm with the sliders, then press Check.",
        ex3,
        || {
            let m = &report.manipulability;
            if !m.is_singular() {
                Feedback::Incorrect(format!(
                    "w = {} here: this pose is not singular.",
                    format::number(m.yoshikawa, 3)
                ))
            } else if report.at_full_reach() {
                Feedback::Incorrect(
                    "Singular, but the arm is fully stretched. Fold a joint back instead."
                        .to_owned(),
                )
            } else {
                Feedback::Correct(format!(
                    "w = 0 with the tip {} from the base (reach {}): folded links are collinear too.",
                    format::number(report.tip_distance, 3),
                    format::number(report.workspace.1, 3)
                ))
            }
        },
    );
}

/// Screen direction (unit, y down) in which to put the label of joint `k`: away from the links that
/// meet there, so that the label never sits on the arm.
fn label_offset(points: &[Vec2], k: usize) -> EVec2 {
    let towards = |from: Vec2, to: Vec2| (to - from).normalize_or_zero();
    let mut links = Vec2::ZERO;
    if k > 0 {
        links += towards(points[k], points[k - 1]);
    } else {
        // The base: pretend a link comes in from below, where the ground symbol is.
        links += Vec2::new(0.0, -1.0);
    }
    if let Some(&next) = points.get(k + 1) {
        links += towards(points[k], next);
    }
    let away = if links.length() > 1e-3 {
        -links.normalize()
    } else {
        // Two links folded straight back on each other: go across them.
        let along = points
            .get(k + 1)
            .map_or(Vec2::X, |&n| towards(points[k], n));
        Vec2::new(-along.y, along.x)
    };
    EVec2::new(away.x, -away.y)
}

/// What the 2D view draws, converted to render precision once per frame.
struct Scene<'a> {
    palette: Palette,
    manipulability: &'a Manipulability,
    points: Vec<Vec2>,
    tip: Vec2,
    reach: f32,
    inner_reach: f32,
    ellipse: EllipseMode,
    force_scale: f32,
    show_workspace: bool,
    hovered_joint: Option<usize>,
}

fn axis(e: &Ellipse2) -> (Vec2, Vec2) {
    (
        convert::vec2(e.major_axis.x, e.major_axis.y),
        convert::vec2(e.minor_axis.x, e.minor_axis.y),
    )
}

impl<'a> Scene<'a> {
    fn new(lesson: &ManipulabilityPlanar, report: &'a PlanarReport, palette: Palette) -> Self {
        let points: Vec<Vec2> = report
            .joint_positions
            .iter()
            .map(|&(x, y)| convert::vec2(x, y))
            .collect();
        Self {
            palette,
            manipulability: &report.manipulability,
            tip: points.last().copied().unwrap_or(Vec2::ZERO),
            points,
            reach: convert::f(report.workspace.1),
            inner_reach: convert::f(report.workspace.0),
            ellipse: lesson.ellipse,
            force_scale: convert::f(lesson.force_scale),
            show_workspace: lesson.show_workspace,
            hovered_joint: lesson.hovered_joint,
        }
    }

    fn draw(&self, p: &Painter2d) {
        let palette = &self.palette;
        p.grid(40.0, palette.grid, palette.grid_axis);
        if self.show_workspace {
            let stroke = Stroke::new(1.0, palette.workspace);
            p.dashed_circle(Vec2::ZERO, self.reach, stroke, 6.0);
            if self.inner_reach > 0.0 {
                p.dashed_circle(Vec2::ZERO, self.inner_reach, stroke, 6.0);
            }
        }
        p.axes(0.25 * self.reach, palette.axis_x, palette.axis_y);
        // Ellipses under the arm so that the links stay visible.
        if self.ellipse.force() {
            self.draw_force_ellipse(p);
        }
        if self.ellipse.velocity() {
            self.draw_velocity_ellipse(p);
        }
        for d in self.manipulability.singular_directions() {
            let dir = convert::vec2(d[0], d[1]) * (0.3 * self.reach);
            let stroke = Stroke::new(2.5, palette.singular);
            p.arrow(self.tip, dir, stroke);
            p.arrow(self.tip, -dir, stroke);
        }
        self.draw_arm(p);
        p.overlay_text(Align2::LEFT_TOP, &self.legend(), palette.text);
    }

    fn draw_force_ellipse(&self, p: &Painter2d) {
        let palette = &self.palette;
        let Some(e) = self.manipulability.force_ellipsoid().ellipse() else {
            return;
        };
        let (major, minor) = axis(&e);
        let stroke = Stroke::new(2.0, palette.force);
        if e.semi_major.is_finite() {
            p.ellipse(
                self.tip,
                self.force_scale * convert::f(e.semi_major),
                self.force_scale * convert::f(e.semi_minor),
                convert::f(e.angle()),
                palette.force_fill,
                stroke,
            );
            return;
        }
        // Unbounded along the singular direction: the structure holds any force there.
        p.line_through(self.tip, major, stroke);
        if e.semi_minor.is_finite() {
            let half = self.force_scale * convert::f(e.semi_minor);
            p.segment(self.tip - minor * half, self.tip + minor * half, stroke);
        }
        p.label(
            self.tip + major * (0.45 * self.reach),
            EVec2::new(62.0, 0.0),
            "force ellipse: ∞",
            palette.force,
        );
    }

    fn draw_velocity_ellipse(&self, p: &Painter2d) {
        let palette = &self.palette;
        let Some(e) = self.manipulability.velocity_ellipsoid().ellipse() else {
            return;
        };
        let (major, minor) = axis(&e);
        p.ellipse(
            self.tip,
            convert::f(e.semi_major),
            convert::f(e.semi_minor),
            convert::f(e.angle()),
            palette.velocity_fill,
            Stroke::new(2.0, palette.velocity),
        );
        let (major, minor) = (
            major * convert::f(e.semi_major),
            minor * convert::f(e.semi_minor),
        );
        let thin = Stroke::new(1.0, palette.velocity);
        p.segment(self.tip - major, self.tip + major, thin);
        p.segment(self.tip - minor, self.tip + minor, thin);
    }

    fn draw_arm(&self, p: &Painter2d) {
        let palette = &self.palette;
        let outline = Stroke::new(1.0, palette.link_outline);
        p.ground(Vec2::ZERO, 12.0, palette.base);
        for (k, w) in self.points.windows(2).enumerate() {
            let fill = if self.hovered_joint == Some(k) {
                palette.joint
            } else {
                palette.link
            };
            p.link(w[0], w[1], 12.0, fill, outline);
        }
        let joints = self.points.len().saturating_sub(1);
        for (k, &pt) in self.points.iter().enumerate().take(joints) {
            let r = if self.hovered_joint == Some(k) {
                7.0
            } else {
                5.0
            };
            p.disc(pt, r, palette.joint, outline);
            p.label(
                pt,
                label_offset(&self.points, k) * 16.0,
                &format!("θ{}", k + 1),
                palette.text,
            );
        }
        p.disc(self.tip, 4.0, palette.tip, outline);
    }

    fn legend(&self) -> String {
        let mut lines = Vec::new();
        if self.ellipse.velocity() {
            lines.push("blue: velocity ellipse, ‖dθ/dt‖ ≤ 1 rad/s, to scale (m/s)".to_owned());
        }
        if self.ellipse.force() {
            lines.push(format!(
                "orange: force ellipse, ‖τ‖ ≤ 1 N·m, scale ×{}",
                format_number(f64::from(self.force_scale), 2)
            ));
        }
        if self.manipulability.is_singular() {
            lines.push("red: direction the tip cannot move".to_owned());
        }
        lines.join("\n")
    }
}

impl Lesson for ManipulabilityPlanar {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Manipulability of planar arms"
    }

    fn chapter(&self) -> Chapter {
        Chapter::ManipulatorKinematics
    }

    fn summary(&self) -> &'static str {
        "Move the joints of a 2R or 3R arm and watch the velocity and force ellipses, the Jacobian and the \
         manipulability measures — and what happens at a singularity."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "mp",
            &SidePanel::at_least(370.0, 300.0),
            |l, ui| {
                Self::intro_ui(ui);
                ui.separator();
                l.controls_ui(ui);
                ui.separator();
                let report = l.report();
                match &report {
                    Ok(r) => {
                        l.values_ui(ui, r);
                        ui.separator();
                        l.exercises_ui(ui, r);
                        l.errata_ui(ui);
                    }
                    Err(e) => {
                        notice_ui(ui, Notice::Error, e);
                    }
                }
                report
            },
            |l, ui, report| {
                let Ok(report) = report else { return };
                let plot_height = 170.0;
                let avail = ui.available_size();
                let scene = EVec2::new(avail.x, (avail.y - plot_height - 36.0).max(200.0));
                l.scene_ui(ui, &report, scene);
                l.plot_ui(ui, &report, plot_height);
            },
            |l, ui| {
                Self::intro_ui(ui);
                l.controls_ui(ui);
                let report = match l.report() {
                    Ok(r) => r,
                    Err(e) => {
                        notice_ui(ui, Notice::Error, &e);
                        return;
                    }
                };
                let width = ui.available_width();
                let scene = EVec2::new(width, (0.8 * width).clamp(220.0, 420.0));
                l.scene_ui(ui, &report, scene);
                l.plot_ui(ui, &report, 150.0);
                l.values_ui(ui, &report);
                l.exercises_ui(ui, &report);
                l.errata_ui(ui);
            },
        );
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &[
            "robot",
            "l",
            "q",
            "ellipse",
            "fscale",
            "sweep",
            "workspace",
            "view",
        ]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        let defaults = Self::default();
        let mut out = vec![
            ("robot".to_owned(), self.robot.slug().to_owned()),
            (
                "l".to_owned(),
                format_list(self.lengths().iter().copied(), 4),
            ),
            (
                "q".to_owned(),
                format_list(self.joint_angles_rad().iter().map(|a| a.to_degrees()), 4),
            ),
        ];
        if self.ellipse != defaults.ellipse {
            out.push(("ellipse".to_owned(), self.ellipse.slug().to_owned()));
        }
        let force_scale = format_number(self.force_scale, 4);
        if force_scale != format_number(defaults.force_scale, 4) {
            out.push(("fscale".to_owned(), force_scale));
        }
        if self.sweep_joint != defaults.sweep_joint {
            out.push(("sweep".to_owned(), (self.sweep_joint + 1).to_string()));
        }
        if self.show_workspace != defaults.show_workspace {
            out.push((
                "workspace".to_owned(),
                u8::from(self.show_workspace).to_string(),
            ));
        }
        if let Some(c) = self.camera {
            out.push((
                "view".to_owned(),
                format_list(
                    [
                        f64::from(c.center.x),
                        f64::from(c.center.y),
                        f64::from(c.half_extent),
                    ],
                    // Six decimals write every f32 camera value so that it reads back unchanged.
                    6,
                ),
            ));
        }
        out
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(v) = query.get("robot") {
            match Robot::from_slug(v) {
                Some(r) => self.robot = r,
                None => issues.push(ParamIssue::new("robot", v, "the robot must be 2r or 3r")),
            }
        }
        let dof = self.robot.dof();
        if let Some(l) = read_list(
            query,
            "l",
            dof,
            LENGTH_RANGE,
            "link lengths (m)",
            &mut issues,
        ) {
            self.arm_mut().lengths = l;
        }
        if let Some(q) = read_list(
            query,
            "q",
            dof,
            ANGLE_RANGE_DEG,
            "joint angles (degrees)",
            &mut issues,
        ) {
            self.set_pose_deg(&q);
        }
        if let Some(v) = query.get("ellipse") {
            match EllipseMode::ALL.iter().find(|m| m.slug() == v) {
                Some(&m) => self.ellipse = m,
                None => issues.push(ParamIssue::new(
                    "ellipse",
                    v,
                    "must be velocity, force, both or none",
                )),
            }
        }
        if let Some(s) = read_param(query, "fscale", &mut issues, |v| {
            parse_number(v, FORCE_SCALE_RANGE)
        }) {
            self.force_scale = s;
        }
        if let Some(v) = query.get("sweep") {
            match v.parse::<usize>() {
                Ok(j) if (1..=dof).contains(&j) => self.sweep_joint = j - 1,
                _ => issues.push(ParamIssue::new(
                    "sweep",
                    v,
                    format!("must be a joint number from 1 to {dof}"),
                )),
            }
        }
        read_flag(query, "workspace", &mut self.show_workspace, &mut issues);
        if let Some(v) = query.get("view") {
            // Centre and zoom are clamped to what the camera allows (never rejected for being big),
            // so that every link the app writes is read back.
            match parse_list(v, 3, f64::MIN..=f64::MAX) {
                Ok(c) if c[2] > 0.0 => {
                    self.camera = Some(Camera2d::new(convert::vec2(c[0], c[1]), convert::f(c[2])));
                }
                Ok(_) => issues.push(ParamIssue::new(
                    "view",
                    v,
                    "the half extent (third number) must be positive",
                )),
                Err(e) => issues.push(ParamIssue::new(
                    "view",
                    v,
                    format!("view centre x, y and half extent: {e}"),
                )),
            }
        }
        issues
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;

    fn apply(s: &str) -> (ManipulabilityPlanar, Vec<ParamIssue>) {
        let mut lesson = ManipulabilityPlanar::default();
        let (query, mut issues) = Query::parse(s);
        issues.extend(lesson.apply_query(&query));
        (lesson, issues)
    }

    #[test]
    fn the_issue_example_url_applies() {
        let (lesson, issues) = apply("lesson=manipulability_planar&robot=3r&q=0,90,0");
        assert!(issues.is_empty(), "{issues:?}");
        assert_eq!(lesson.robot(), Robot::ThreeR);
        let q: Vec<f64> = lesson
            .joint_angles_rad()
            .iter()
            .map(|a| a.to_degrees())
            .collect();
        assert!(
            (q[1] - 90.0).abs() < 1e-12 && q[0] == 0.0 && q[2] == 0.0,
            "{q:?}"
        );
    }

    #[test]
    fn malformed_parameters_are_reported_and_defaults_kept() {
        let defaults = ManipulabilityPlanar::default();
        for (url, name) in [
            ("robot=4r", "robot"),
            ("q=0,90", "q"),
            ("q=0,NaN,0", "q"),
            ("q=0,1e400,0", "q"),
            ("q=0,720,0", "q"),
            ("l=1,1,-1", "l"),
            ("l=1,1,1e9", "l"),
            ("ellipse=round", "ellipse"),
            ("fscale=0", "fscale"),
            ("sweep=9", "sweep"),
            ("workspace=maybe", "workspace"),
            ("view=0,0,0", "view"),
            ("view=a,b,c", "view"),
        ] {
            let (lesson, issues) = apply(url);
            assert_eq!(issues.len(), 1, "{url}: {issues:?}");
            assert_eq!(issues[0].name, name, "{url}");
            assert!(!issues[0].reason.is_empty(), "{url}: a reason is given");
            if name == "q" || name == "l" {
                assert_eq!(lesson.lengths(), defaults.lengths(), "{url}");
                assert_eq!(
                    lesson.joint_angles_rad(),
                    defaults.joint_angles_rad(),
                    "{url}"
                );
            }
        }
    }

    #[test]
    fn a_2r_url_uses_two_values() {
        let (lesson, issues) =
            apply("robot=2r&l=1.5,0.5&q=-45,135&ellipse=both&fscale=1.25&sweep=1&workspace=0");
        assert!(issues.is_empty(), "{issues:?}");
        assert_eq!(lesson.lengths(), &[1.5, 0.5]);
        let round = lesson.to_query();
        let (again, issues) = apply(&crate::url_state::encode(&round));
        assert!(issues.is_empty(), "{issues:?}");
        assert_eq!(again.to_query(), round);
    }

    #[test]
    fn report_is_singular_when_stretched() {
        let (lesson, _) = apply("robot=3r&q=90,0,0");
        let report = lesson.report().unwrap();
        assert!(report.manipulability.is_singular());
        assert_eq!(report.manipulability.yoshikawa, 0.0);
    }
}
