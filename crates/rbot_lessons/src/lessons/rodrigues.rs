//! Lesson `rodrigues`: exponential coordinates of rotations (chapter 3, Rodrigues' formula).
//!
//! The student picks an axis `a` (normalised to the unit `ω = a/‖a‖`) and an angle `θ`, and sees the
//! skew matrix `[ω]`, `[ω]²`, the closed form `R = e^{[ω]θ} = I + sin θ [ω] + (1 − cos θ) [ω]²` term
//! by term, the partial sums `S_N = Σ_{k=0}^{N} ([ω]θ)^k / k!` of the exponential series converging to
//! it (with a log-scale plot of `‖R − S_N‖`), and the logarithm back: `tr R`,
//! `θ = acos((tr R − 1)/2) ∈ [0, 180°]`, the recovered axis and the branch `rbot_core` used.
//!
//! URL parameters: `axis=x,y,z` (each in ±10; a zero axis is kept and explained), `theta=` degrees in
//! −360..360, `n=` the highest power `N` of the series (0..40), `seed=` the exercise instance, `cam=`
//! the 3D camera (only when moved).

use std::ops::RangeInclusive;

use egui::{Color32, RichText, Slider, Ui, Vec2 as EVec2};
use egui_plot::{GridMark, HoverPosition, Line, Plot, PlotPoints, Points, VLine};
use nalgebra::{Matrix3, Vector3};
use rbot_core::angles::wrap_to_pi;
use rbot_core::so3::{self, AxisError, LogBranch, LogDetails, RodriguesTerms};
use rbot_scene::glam::Vec3;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{OrbitCamera, Scene3d, TriadStyle, Viewport3d};

use crate::exercise::{ExerciseState, Feedback, numeric_exercise_ui, state_exercise_ui};
use crate::format;
use crate::layout::{self, SidePanel};
use crate::space::{
    self, SEED_KEY, SplitMix64, ground_and_world_frame, matrix_grid, vector_edit, vector_text,
};
use crate::url_state::{ParamIssue, Query, format_list, format_number, read_number, read_vec3};
use crate::widgets::{Notice, notice_ui, value_row};
use crate::{Chapter, Lesson};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "rodrigues";

/// Allowed angles in degrees (slider and URL): two full turns, so that `θ` and `θ + 360°` can be
/// compared.
pub const ANGLE_RANGE_DEG: RangeInclusive<f64> = -360.0..=360.0;
/// Largest absolute value of an axis component (editor and URL).
pub const AXIS_LIMIT: f64 = 10.0;
/// Largest highest power `N` of the series shown (slider and URL); below `so3::MAX_SERIES_TERMS`.
pub const MAX_TERMS: usize = 40;
/// Tolerance of the "build this rotation" exercise: `‖R − R_target‖_F`, about 1° of rotation.
pub const TARGET_TOLERANCE: f64 = 0.025;
/// Tolerance of the "angle of R" exercise, degrees.
pub const ANGLE_TOLERANCE_DEG: f64 = 0.5;
/// Errors below this are drawn at this value on the log plot (rounding level of `f64`).
const PLOT_FLOOR: f64 = 1e-17;

const DEFAULT_AXIS: [f64; 3] = [1.0, 1.0, 1.0];
const DEFAULT_THETA_DEG: f64 = 60.0;
const DEFAULT_TERMS: usize = 4;
const DEFAULT_SEED: u64 = 1;

/// A point fixed in the body, whose path as `θ` grows is drawn as an arc.
const BODY_POINT: [f64; 3] = [0.5, -0.5, 0.4];

/// Axes (before normalising) used by the "build this rotation" exercise: simple integer directions.
const NICE_AXES: [[f64; 3]; 12] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 1.0, 0.0],
    [0.0, 1.0, 1.0],
    [1.0, 0.0, 1.0],
    [1.0, 1.0, 1.0],
    [1.0, -1.0, 0.0],
    [0.0, 1.0, -1.0],
    [-1.0, 0.0, 1.0],
    [1.0, 2.0, 2.0],
    [2.0, -1.0, 2.0],
];

/// One seeded instance of the two exercises.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExerciseInstance {
    /// Exercise 1: the rotation whose angle is asked.
    pub angle_rotation: Matrix3<f64>,
    /// Exercise 1: its angle `θ ∈ [5°, 175°]`, radians.
    pub angle: f64,
    /// Exercise 2: the axis used to build the target (integer components, not normalised).
    pub target_axis: Vector3<f64>,
    /// Exercise 2: the angle used to build the target, radians (a multiple of 15°).
    pub target_angle: f64,
    /// Exercise 2: the rotation to reproduce with the controls.
    pub target: Matrix3<f64>,
}

impl ExerciseInstance {
    /// The instance drawn from `seed` (the same seed always gives the same instance).
    pub fn from_seed(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let axis = rng.unit_vector();
        #[expect(
            clippy::cast_precision_loss,
            reason = "a small whole number of degrees"
        )]
        let angle = (rng.int(5, 175) as f64).to_radians();
        let nice = NICE_AXES[usize::try_from(rng.int(0, 11)).unwrap_or(0)];
        let sign = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
        let target_axis = Vector3::new(nice[0], nice[1], nice[2]) * sign;
        let mut k = rng.int(-11, 10);
        if k >= 0 {
            k += 1;
        }
        #[expect(clippy::cast_precision_loss, reason = "a small whole number")]
        let target_angle = (15.0 * k as f64).to_radians();
        // The axis is one of the non-zero NICE_AXES, so it has a direction.
        let unit = so3::unit_axis(&target_axis).unwrap_or_else(|_| Vector3::z());
        Self {
            angle_rotation: so3::exp(&(axis * angle)),
            angle,
            target_axis,
            target_angle,
            target: so3::exp(&(unit * target_angle)),
        }
    }
}

/// Checks an answer (degrees) to exercise 1: the rotation angle of the seeded `R`. Every angle of
/// the same rotation is accepted: `θ`, and (with the axis flipped) `−θ`, each modulo 360°.
pub fn check_angle_answer(instance: &ExerciseInstance, answer_deg: f64) -> Feedback {
    let a = answer_deg.to_radians();
    let tol = ANGLE_TOLERANCE_DEG.to_radians();
    let d = so3::log_details(&instance.angle_rotation);
    let same = wrap_to_pi(a - d.theta).abs() <= tol;
    let flipped = wrap_to_pi(a + d.theta).abs() <= tol;
    if same || flipped {
        let note = if (0.0..=180.0).contains(&answer_deg) {
            "This is the θ ∈ [0°, 180°] the logarithm returns."
        } else {
            "Right as an angle of this rotation; the logarithm would report the equivalent angle in \
             [0°, 180°] (turning the other way about the flipped axis, or one full turn less)."
        };
        Feedback::Correct(format!(
            "tr R = {}, so cos θ = (tr R − 1)/2 = {}. {note}",
            format::number(d.trace, 4),
            format::number(d.cos_theta, 4)
        ))
    } else {
        Feedback::Incorrect(format!(
            "Add up the diagonal: tr R = 1 + 2 cos θ. With your angle, 1 + 2 cos θ = {}, but this R has \
             tr R = {}.",
            format::number(1.0 + 2.0 * a.cos(), 4),
            format::number(d.trace, 4)
        ))
    }
}

/// The lesson state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct Rodrigues {
    /// The axis as entered (normalised for the formulas).
    axis: [f64; 3],
    /// The angle, degrees.
    theta_deg: f64,
    /// Highest power `N` in the partial sum `S_N`.
    terms: usize,
    /// Seed of the exercise instance.
    seed: u64,
    /// The 3D camera.
    camera: OrbitCamera,
    /// Typed answers and verdicts of the two exercises.
    exercises: [ExerciseState; 2],
}

impl Default for Rodrigues {
    fn default() -> Self {
        Self {
            axis: DEFAULT_AXIS,
            theta_deg: DEFAULT_THETA_DEG,
            terms: DEFAULT_TERMS,
            seed: DEFAULT_SEED,
            camera: home_camera(),
            exercises: Default::default(),
        }
    }
}

/// The home view of the 3D scene.
pub fn home_camera() -> OrbitCamera {
    OrbitCamera::new(
        Vec3::new(0.0, 0.0, 0.15),
        3.4,
        35_f32.to_radians(),
        24_f32.to_radians(),
    )
}

/// Everything the lesson computes from its state (all by `rbot_core`).
struct Computed {
    terms: RodriguesTerms,
    hat: Matrix3<f64>,
    hat_sq: Matrix3<f64>,
    partial_sums: Vec<Matrix3<f64>>,
    log: LogDetails,
}

impl Rodrigues {
    /// The axis as entered (not normalised).
    pub fn axis(&self) -> [f64; 3] {
        self.axis
    }

    /// Sets the axis as entered (components clamped to ±[`AXIS_LIMIT`]; non-finite ones ignored).
    pub fn set_axis(&mut self, axis: [f64; 3]) {
        if axis.iter().all(|x| x.is_finite()) {
            self.axis = axis.map(|x| x.clamp(-AXIS_LIMIT, AXIS_LIMIT));
        }
    }

    /// The angle, degrees.
    pub fn theta_deg(&self) -> f64 {
        self.theta_deg
    }

    /// Sets the angle in degrees (clamped to [`ANGLE_RANGE_DEG`]; non-finite values ignored).
    pub fn set_theta_deg(&mut self, deg: f64) {
        if deg.is_finite() {
            self.theta_deg = deg.clamp(*ANGLE_RANGE_DEG.start(), *ANGLE_RANGE_DEG.end());
        }
    }

    /// The highest power `N` of the partial sum shown.
    pub fn terms(&self) -> usize {
        self.terms
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The exercise instance of the current seed.
    pub fn exercise(&self) -> ExerciseInstance {
        ExerciseInstance::from_seed(self.seed)
    }

    /// The rotation `e^{[ω]θ}` of the current axis and angle.
    ///
    /// # Errors
    /// [`AxisError`] for a zero axis.
    pub fn rotation(&self) -> Result<Matrix3<f64>, AxisError> {
        so3::rodrigues_terms(&self.axis_vector(), self.theta_deg.to_radians()).map(|t| t.sum)
    }

    /// Checks exercise 2: does the current axis and angle give the seeded target rotation? Any pair
    /// that does is right (`θ + 360°`, `−θ` about `−ω`, a longer axis).
    pub fn check_target(&self) -> Feedback {
        let target = self.exercise().target;
        let Ok(r) = self.rotation() else {
            return Feedback::Invalid("The axis is zero: give it a direction first.".to_owned());
        };
        let off = (r - target).norm();
        if off <= TARGET_TOLERANCE {
            Feedback::Correct(format!(
                "‖R − R_target‖ = {}. Try another pair that gives the same R: −θ about −ω, or θ + 360°.",
                format::number(off, 2)
            ))
        } else {
            // How far apart the two rotations are: the angle of Rᵀ R_target.
            let apart = so3::log_details(&(r.transpose() * target)).theta;
            Feedback::Incorrect(format!(
                "Your R is {} away from the target (the angle of Rᵀ R_target). Read the angle from the \
                 trace of the target and the axis from its skew part (R − Rᵀ)/2.",
                format::degrees(apart)
            ))
        }
    }

    fn axis_vector(&self) -> Vector3<f64> {
        Vector3::new(self.axis[0], self.axis[1], self.axis[2])
    }

    fn compute(&self) -> Result<Computed, AxisError> {
        let theta = self.theta_deg.to_radians();
        let terms = so3::rodrigues_terms(&self.axis_vector(), theta)?;
        let hat = so3::hat(&terms.axis);
        let partial_sums = so3::exp_series_partial_sums(&terms.axis, theta, MAX_TERMS);
        let log = so3::log_details(&terms.sum);
        Ok(Computed {
            hat,
            hat_sq: hat * hat,
            partial_sums,
            log,
            terms,
        })
    }

    // ---- UI -------------------------------------------------------------------------------------

    fn intro_ui(ui: &mut Ui) {
        ui.label(
            "Every rotation turns space by some angle θ about some axis ω. The pair, packed into one \
             vector ωθ, is the rotation's exponential coordinates: R = exp([ω]θ), where [ω] is the \
             skew-symmetric matrix with [ω] p = ω × p. Rodrigues' formula sums the infinite series \
             of this matrix exponential in closed form, and the logarithm undoes it.",
        );
    }

    fn controls_ui(&mut self, ui: &mut Ui) {
        ui.spacing_mut().slider_width = (ui.available_width() - 120.0).clamp(100.0, 240.0);
        ui.label(RichText::new("Axis and angle").strong());
        let mut axis = self.axis;
        if vector_edit(ui, "axis a", &mut axis, AXIS_LIMIT, 0.01) {
            self.set_axis(axis);
        }
        ui.horizontal_wrapped(|ui| {
            ui.label("Axis:");
            for (label, a) in [
                ("x", [1.0, 0.0, 0.0]),
                ("y", [0.0, 1.0, 0.0]),
                ("z", [0.0, 0.0, 1.0]),
                ("(1, 1, 1)", [1.0, 1.0, 1.0]),
                ("zero", [0.0, 0.0, 0.0]),
            ] {
                if ui
                    .button(label)
                    .on_hover_text(format!("Set the axis to {}", vector_text(&a)))
                    .clicked()
                {
                    self.axis = a;
                }
            }
        });
        let mut deg = self.theta_deg;
        let response = ui.add(
            Slider::new(&mut deg, ANGLE_RANGE_DEG)
                .text("θ")
                .suffix("°")
                .max_decimals(3),
        );
        if response.changed() {
            self.set_theta_deg(deg);
        }
        ui.horizontal_wrapped(|ui| {
            ui.label("Angle:");
            for (label, hint, d) in [
                ("0°", "No rotation: R = I and the axis is undefined", 0.0),
                (
                    "0.001°",
                    "A tiny angle: the logarithm switches to its series",
                    0.001,
                ),
                ("90°", "A quarter turn", 90.0),
                ("179°", "Close to a half turn", 179.0),
                ("180°", "A half turn: θ = π", 180.0),
            ] {
                if ui.button(label).on_hover_text(hint).clicked() {
                    self.theta_deg = d;
                }
            }
            if ui
                .button("θ + 360°")
                .on_hover_text("Add a full turn (within the slider's range): R does not change")
                .clicked()
            {
                let d = if self.theta_deg <= 0.0 {
                    self.theta_deg + 360.0
                } else {
                    self.theta_deg - 360.0
                };
                self.set_theta_deg(d);
            }
            if ui
                .button("Reset")
                .on_hover_text("Back to this lesson's starting state")
                .clicked()
            {
                self.reset();
            }
        });
    }

    fn axis_notice_ui(&self, ui: &mut Ui, c: Option<&Computed>) {
        match c {
            None => {
                notice_ui(
                    ui,
                    Notice::Error,
                    "The axis is the zero vector, which has no direction, so there is no rotation to \
                     show. Give at least one component a value (or press one of the axis buttons).",
                );
            }
            Some(c) => {
                let norm = self.axis_vector().norm();
                let text = if (norm - 1.0).abs() < 1e-9 {
                    format!(
                        "The axis is a unit vector: ω = a = {}.",
                        vector_text(c.terms.axis.as_slice())
                    )
                } else {
                    format!(
                        "The formulas need a unit axis, so a is normalised: ω = a/‖a‖ = {} (‖a‖ = {}). \
                         Only the direction of the axis matters; the angle says how far to turn.",
                        vector_text(c.terms.axis.as_slice()),
                        format::number(norm, 4)
                    )
                };
                notice_ui(ui, Notice::Info, &text);
            }
        }
    }

    fn hat_ui(ui: &mut Ui, c: &Computed) {
        ui.label(RichText::new("The skew matrix of ω").strong())
            .on_hover_text("[ω] p = ω × p for every p; [ω]² = ωωᵀ − I for a unit ω.");
        matrix_rows(
            ui,
            &[("rd_hat", "[ω]", &c.hat), ("rd_hat_sq", "[ω]²", &c.hat_sq)],
        );
    }

    fn closed_form_ui(&self, ui: &mut Ui, c: &Computed) {
        ui.label(RichText::new("Rodrigues' formula, term by term").strong());
        let theta = self.theta_deg.to_radians();
        ui.label(format!(
            "R = I + sin θ [ω] + (1 − cos θ) [ω]², with sin θ = {} and 1 − cos θ = {}:",
            format::number(theta.sin(), 4),
            format::number(1.0 - theta.cos(), 4)
        ));
        matrix_rows(
            ui,
            &[
                ("rd_i", "I", &c.terms.identity),
                ("rd_sin", "+ sin θ [ω]", &c.terms.sin_term),
                ("rd_cos", "+ (1 − cos θ) [ω]²", &c.terms.cos_term),
                ("rd_r", "= R", &c.terms.sum),
            ],
        );
    }

    fn series_ui(&mut self, ui: &mut Ui, c: &Computed, plot_height: Option<f32>) {
        ui.label(RichText::new("The series it sums").strong());
        ui.label(
            "exp([ω]θ) is defined by the power series Σₖ ([ω]θ)ᵏ / k!. Because [ω]³ = −[ω], the odd powers \
             collect into sin θ [ω] and the even ones into (1 − cos θ) [ω]². Add terms one at a time:",
        );
        let mut n = self.terms;
        ui.add(Slider::new(&mut n, 0..=MAX_TERMS).text("N"))
            .on_hover_text(
                "The highest power k in the partial sum S_N = Σ ([ω]θ)ᵏ / k! over k = 0 … N",
            );
        self.terms = n.min(MAX_TERMS);
        let s = c.partial_sums[self.terms.min(c.partial_sums.len() - 1)];
        let error = (c.terms.sum - s).norm();
        let caption = format!("S_{}", self.terms);
        matrix_rows(ui, &[("rd_sn", caption.as_str(), &s)]);
        egui::Grid::new("rd_series_values")
            .num_columns(2)
            .show(ui, |ui| {
                value_row(
                    ui,
                    "‖R − S_N‖",
                    &format::number(error, 3),
                    "Frobenius norm of the difference between the closed form and the partial sum",
                );
            });
        if let Some(height) = plot_height {
            self.plot_ui(ui, c, height);
        }
        ui.label(
            RichText::new(
                "The terms grow while k < |θ| (in radians) and then shrink fast, so a larger angle needs \
                 more terms: compare θ with θ + 360°, which gives the same R but a slower series.",
            )
            .weak(),
        );
    }

    fn plot_ui(&mut self, ui: &mut Ui, c: &Computed, height: f32) {
        let palette = Palette::for_ui(ui);
        #[expect(clippy::cast_precision_loss, reason = "k ≤ 40")]
        let errors: Vec<[f64; 2]> = c
            .partial_sums
            .iter()
            .enumerate()
            .map(|(k, s)| [k as f64, (c.terms.sum - s).norm().max(PLOT_FLOOR).log10()])
            .collect();
        let current = errors[self.terms.min(errors.len() - 1)];
        let top = errors.iter().map(|p| p[1]).fold(0.0_f64, f64::max).ceil();
        let response = Plot::new("rd_series_plot")
            .height(height)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .allow_double_click_reset(false)
            .include_x(0.0)
            .include_x(MAX_TERMS as f64)
            .include_y(PLOT_FLOOR.log10())
            .include_y(top)
            .x_axis_label("N (highest power in the partial sum)")
            .y_axis_label("‖R − S_N‖")
            .y_grid_spacer(egui_plot::uniform_grid_spacer(|_| [1.0, 4.0, 8.0]))
            .y_axis_formatter(|mark: GridMark, _range: &RangeInclusive<f64>| {
                if (mark.value - mark.value.round()).abs() < 1e-9 {
                    format!("1e{}", format_number(mark.value, 0))
                } else {
                    String::new()
                }
            })
            .label_formatter(|hover| {
                let p = match hover {
                    HoverPosition::NearDataPoint { position, .. }
                    | HoverPosition::Elsewhere { position } => position,
                };
                Some(format!(
                    "N = {}\n‖R − S_N‖ ≈ {}",
                    format_number(p.x.round(), 0),
                    format::number(10_f64.powf(p.y), 2)
                ))
            })
            .show(ui, |plot_ui| {
                plot_ui.line(
                    Line::new("‖R − S_N‖ (log scale)", PlotPoints::from(errors))
                        .color(palette.velocity)
                        .width(2.0),
                );
                plot_ui.vline(VLine::new("N", current[0]).color(palette.joint));
                plot_ui.points(
                    Points::new("S_N", vec![current])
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
        if let Some(p) = response.inner
            && p.x.is_finite()
        {
            #[expect(
                clippy::cast_possible_truncation,
                clippy::cast_sign_loss,
                reason = "clamped to 0..=MAX_TERMS first"
            )]
            let n = p.x.round().clamp(0.0, MAX_TERMS as f64) as usize;
            self.terms = n;
        }
    }

    fn log_ui(&self, ui: &mut Ui, c: &Computed) {
        let d = &c.log;
        ui.label(RichText::new("Back again: the logarithm of R").strong());
        ui.label(
            "The trace of R is 1 + 2 cos θ whatever the axis, so θ = acos((tr R − 1)/2) ∈ [0°, 180°]; \
             the skew part (R − Rᵀ)/2 is sin θ [ω], which gives the axis. (rbot_core takes θ as \
             atan2(sin θ, cos θ), the same angle but accurate near 0 and near 180°.)",
        );
        egui::Grid::new("rd_log_values")
            .num_columns(2)
            .show(ui, |ui| {
                value_row(
                    ui,
                    "tr R",
                    &format::number(d.trace, 4),
                    "The sum of the diagonal entries",
                );
                value_row(
                    ui,
                    "cos θ = (tr R − 1)/2",
                    &format::number(d.cos_theta, 4),
                    "Clamped to [−1, 1] against rounding",
                );
                value_row(
                    ui,
                    "sin θ = ‖vee((R − Rᵀ)/2)‖",
                    &format::number(d.sin_theta, 4),
                    "The length of the vector of the skew part, never negative",
                );
                value_row(
                    ui,
                    "θ recovered",
                    &format::degrees(d.theta),
                    "The angle the logarithm returns, always in [0°, 180°]",
                );
                value_row(
                    ui,
                    "axis recovered",
                    &d.axis.map_or_else(
                        || "undefined (θ = 0)".to_owned(),
                        |a| vector_text(a.as_slice()),
                    ),
                    "The unit axis the logarithm returns",
                );
                value_row(
                    ui,
                    "branch",
                    d.branch.describe(),
                    "Which formula rbot_core's so3::log_details used",
                );
            });
        let wrapped = wrap_to_pi(self.theta_deg.to_radians());
        let relation = if d.axis.is_none() {
            "Your θ is a whole number of turns: R = I, and the logarithm returns 0.".to_owned()
        } else if wrapped < 0.0 && d.branch != LogBranch::NearPi {
            format!(
                "Your θ = {} is the same rotation as {} about ω, that is {} about −ω: the logarithm \
                 keeps θ in [0°, 180°] by flipping the axis.",
                format::degrees(self.theta_deg.to_radians()),
                format::degrees(wrapped),
                format::degrees(-wrapped)
            )
        } else if (self.theta_deg.to_radians() - wrapped).abs() > 1e-9 {
            format!(
                "Your θ = {} differs from the recovered {} by whole turns: exp([ω]θ) only sees θ \
                 modulo 360°.",
                format::degrees(self.theta_deg.to_radians()),
                format::degrees(d.theta)
            )
        } else {
            "The logarithm gives back your axis and angle.".to_owned()
        };
        ui.label(relation);
        branch_notice_ui(ui, d.branch);
    }

    fn exercises_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("Exercises").strong());
            if ui
                .button("New exercise")
                .on_hover_text("Draw another random instance (the seed is in the link)")
                .clicked()
            {
                self.seed = space::next_seed(self.seed);
                self.exercises = Default::default();
            }
        });
        let instance = self.exercise();
        let verdict = self.check_target();
        let [ex1, ex2] = &mut self.exercises;
        ui.group(|ui| {
            ui.set_width(ui.available_width());
            ui.label("Exercise 1 uses this rotation:");
            matrix_grid(ui, "rd_ex1_r", &instance.angle_rotation, 3);
        });
        numeric_exercise_ui(
            ui,
            "1",
            "By how many degrees does the R above rotate? Give θ ∈ [0°, 180°], as the logarithm would.",
            "θ in degrees",
            ex1,
            |answer| check_angle_answer(&instance, answer),
        );
        ui.group(|ui| {
            ui.set_width(ui.available_width());
            ui.label("Exercise 2 asks for this rotation:");
            matrix_grid(ui, "rd_ex2_r", &instance.target, 3);
        });
        state_exercise_ui(
            ui,
            "2",
            "Set the axis and θ above so that R equals this matrix, then press Check. Every axis–angle \
             pair that gives it counts.",
            ex2,
            || verdict,
        );
    }

    fn scene_ui(&mut self, ui: &mut Ui, c: Option<&Computed>, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let mut scene = Scene3d::new();
        ground_and_world_frame(&mut scene, &palette, 1.2);
        let axis_color = Color32::from_rgb(240, 200, 70);
        let (r, label) = match c {
            Some(c) => {
                let w = c.terms.axis;
                let tip = space::v3(&(w * 1.45));
                scene.dashed_line(-tip, tip, axis_color, 1.5, 0.06);
                scene.arrow(Vec3::ZERO, space::v3(&(w * 1.15)), 0.018, axis_color);
                scene.label(space::v3(&(w * 1.25)), "ω", axis_color);
                draw_arc(&mut scene, &w, self.theta_deg.to_radians(), &palette);
                (
                    c.terms.sum,
                    format!(
                        "3D view: body frame rotated by {} about ω = {}",
                        format::degrees(self.theta_deg.to_radians()),
                        vector_text(w.as_slice())
                    ),
                )
            }
            None => (
                Matrix3::identity(),
                "3D view: no rotation (the axis is zero)".to_owned(),
            ),
        };
        let body = space::placement(&r, &Vector3::zeros());
        scene.cuboid(
            body,
            Vec3::new(0.32, 0.2, 0.1),
            Color32::from_rgba_unmultiplied(150, 160, 180, 150),
        );
        scene.triad(
            body,
            &TriadStyle {
                length: 0.75,
                name: "b".to_owned(),
                ..TriadStyle::default()
            },
        );
        let home = home_camera();
        Viewport3d::new("rd_view", &mut self.camera, home)
            .size(size)
            .label(label)
            .show(ui, &scene);
    }
}

/// Why the θ ≈ 0 and θ ≈ π branches of the logarithm need care.
fn branch_notice_ui(ui: &mut Ui, branch: LogBranch) {
    match branch {
        LogBranch::SmallAngle => {
            notice_ui(
                ui,
                Notice::Warning,
                &format!(
                    "θ ≈ 0 (below {} rad): sin θ and the skew part are both tiny, and dividing one \
                         by the other to get the axis would amplify rounding. rbot_core returns ωθ \
                         directly with the series θ/sin θ = 1 + θ²/6 + …. At θ = 0 exactly R = I, \
                         which is a rotation by 0 about every axis: the axis is undefined, and no \
                         formula can recover the one you typed.",
                    format_number(so3::LOG_SERIES_THRESHOLD, 6)
                ),
            );
        }
        LogBranch::Regular => {}
        LogBranch::NearPi => {
            notice_ui(
                ui,
                Notice::Warning,
                "θ ≈ 180°: sin θ → 0, so the skew part vanishes and no longer shows the axis. The \
                     symmetric part still does: (R + Rᵀ)/2 = cos θ I + (1 − cos θ) ωωᵀ. rbot_core \
                     solves for ωωᵀ and takes its column with the largest diagonal entry ωᵢ² (the \
                     largest component of ω, so never a column of zeros), normalised. But ωωᵀ is the \
                     same for ω and −ω: the sign comes from the small skew part while it is non-zero, \
                     and at exactly 180° both signs are right, because a half turn one way equals a \
                     half turn the other way.",
            );
        }
    }
}

/// The arc a body point traces as the angle grows from 0 to `theta` about the unit `w`, with the
/// point at both ends and the full circle faint.
fn draw_arc(scene: &mut Scene3d, w: &Vector3<f64>, theta: f64, palette: &Palette) {
    let p0 = Vector3::new(BODY_POINT[0], BODY_POINT[1], BODY_POINT[2]);
    let at = |t: f64| space::v3(&(so3::exp(&(w * t)) * p0));
    let circle: Vec<Vec3> = (0..=96)
        .map(|k| at(f64::from(k) / 96.0 * std::f64::consts::TAU))
        .collect();
    scene.polyline(&circle, palette.grid_axis, 1.0);
    let steps = 96;
    let arc: Vec<Vec3> = (0..=steps)
        .map(|k| at(theta * f64::from(k) / f64::from(steps)))
        .collect();
    scene.polyline(&arc, palette.tip, 2.5);
    scene.sphere(at(0.0), 0.03, palette.grid_axis);
    scene.label(at(0.0) + Vec3::new(0.0, 0.0, 0.07), "p(0)", palette.text);
    scene.sphere(at(theta), 0.04, palette.tip);
    scene.label(at(theta) + Vec3::new(0.0, 0.0, 0.08), "p(θ)", palette.tip);
    // The body point is attached to the box by a thin rod from the origin.
    scene.line(Vec3::ZERO, at(theta), palette.tip.gamma_multiply(0.6), 1.0);
}

/// Width of one captioned 3 × 3 matrix with 3 decimals, points (with spacing).
const MATRIX_WIDTH: f32 = 232.0;

/// Captioned 3 × 3 matrices side by side, as many per row as fit (at least one).
fn matrix_rows(ui: &mut Ui, items: &[(&str, &str, &Matrix3<f64>)]) {
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "a small positive count of matrices"
    )]
    let per_row = ((ui.available_width() / MATRIX_WIDTH).floor().max(1.0)) as usize;
    for row in items.chunks(per_row) {
        ui.horizontal(|ui| {
            for (id, caption, m) in row {
                ui.vertical(|ui| {
                    ui.label(*caption);
                    matrix_grid(ui, id, m, 3);
                });
            }
        });
    }
}

impl Lesson for Rodrigues {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Rodrigues' formula and exponential coordinates"
    }

    fn chapter(&self) -> Chapter {
        Chapter::RigidBodyMotion
    }

    fn summary(&self) -> &'static str {
        "Turn a body about any axis: the skew matrix [ω], Rodrigues' closed form term by term, the \
         exponential series converging to it, and the logarithm back, including θ ≈ 0 and θ ≈ 180°."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "rd",
            &SidePanel::within(440.0, 320.0..=520.0),
            |l, ui| {
                Self::intro_ui(ui);
                ui.separator();
                l.controls_ui(ui);
                // The controls may have changed the state.
                let c = l.compute().ok();
                l.axis_notice_ui(ui, c.as_ref());
                if let Some(c) = &c {
                    ui.separator();
                    Self::hat_ui(ui, c);
                    ui.separator();
                    l.closed_form_ui(ui, c);
                    ui.separator();
                    l.series_ui(ui, c, None);
                    ui.separator();
                    l.log_ui(ui, c);
                }
                ui.separator();
                l.exercises_ui(ui);
            },
            |l, ui, ()| {
                let computed = l.compute().ok();
                let plot_height = 190.0;
                let avail = ui.available_size();
                let size = EVec2::new(avail.x, (avail.y - plot_height - 12.0).max(220.0));
                l.scene_ui(ui, computed.as_ref(), size);
                if let Some(c) = &computed {
                    l.plot_ui(ui, c, plot_height);
                }
            },
            |l, ui| {
                Self::intro_ui(ui);
                l.controls_ui(ui);
                let c = l.compute().ok();
                l.axis_notice_ui(ui, c.as_ref());
                let width = ui.available_width();
                let size = EVec2::new(width, (0.8 * width).clamp(220.0, 400.0));
                l.scene_ui(ui, c.as_ref(), size);
                if let Some(c) = &c {
                    Self::hat_ui(ui, c);
                    l.closed_form_ui(ui, c);
                    l.series_ui(ui, c, Some(150.0));
                    l.log_ui(ui, c);
                }
                l.exercises_ui(ui);
            },
        );
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &["axis", "theta", "n", SEED_KEY, space::CAMERA_KEY]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        let mut out = Vec::new();
        let axis = format_list(self.axis, 4);
        if axis != format_list(DEFAULT_AXIS, 4) {
            out.push(("axis".to_owned(), axis));
        }
        let theta = format_number(self.theta_deg, 4);
        if theta != format_number(DEFAULT_THETA_DEG, 4) {
            out.push(("theta".to_owned(), theta));
        }
        if self.terms != DEFAULT_TERMS {
            out.push(("n".to_owned(), self.terms.to_string()));
        }
        if self.seed != DEFAULT_SEED {
            out.push((SEED_KEY.to_owned(), self.seed.to_string()));
        }
        space::push_camera(&mut out, &self.camera, &home_camera());
        out
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        read_vec3(
            query,
            "axis",
            -AXIS_LIMIT..=AXIS_LIMIT,
            "axis x, y, z",
            &mut self.axis,
            &mut issues,
        );
        read_number(
            query,
            "theta",
            ANGLE_RANGE_DEG,
            "angle (degrees)",
            &mut self.theta_deg,
            &mut issues,
        );
        if let Some(v) = query.get("n") {
            match v.trim().parse::<usize>() {
                Ok(n) if n <= MAX_TERMS => self.terms = n,
                _ => issues.push(ParamIssue::new(
                    "n",
                    v,
                    format!(
                        "the number of series terms must be a whole number from 0 to {MAX_TERMS}"
                    ),
                )),
            }
        }
        space::read_seed(query, &mut self.seed, &mut issues);
        if let Some(c) = space::read_camera(query, &mut issues) {
            self.camera = c;
        }
        issues
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;

    fn apply(s: &str) -> (Rodrigues, Vec<ParamIssue>) {
        let mut lesson = Rodrigues::default();
        let (query, mut issues) = Query::parse(s);
        issues.extend(lesson.apply_query(&query));
        (lesson, issues)
    }

    #[test]
    fn malformed_parameters_are_reported_and_defaults_kept() {
        for (url, name) in [
            ("axis=1,2", "axis"),
            ("axis=1,NaN,0", "axis"),
            ("axis=1,0,11", "axis"),
            ("theta=400", "theta"),
            ("theta=abc", "theta"),
            ("n=41", "n"),
            ("n=-1", "n"),
            ("seed=-3", SEED_KEY),
            ("seed=1e12", SEED_KEY),
            ("seed=2000000000", SEED_KEY),
            ("cam=1,2", space::CAMERA_KEY),
        ] {
            let (lesson, issues) = apply(url);
            assert_eq!(issues.len(), 1, "{url}: {issues:?}");
            assert_eq!(issues[0].name, name, "{url}");
            assert_eq!(lesson.to_query(), Rodrigues::default().to_query(), "{url}");
        }
    }

    #[test]
    fn a_zero_axis_is_kept_and_gives_no_rotation() {
        let (lesson, issues) = apply("axis=0,0,0&theta=30");
        assert!(issues.is_empty(), "{issues:?}");
        assert_eq!(lesson.rotation(), Err(AxisError::Zero));
        assert!(matches!(lesson.check_target(), Feedback::Invalid(_)));
    }

    #[test]
    fn exercise_one_accepts_every_angle_of_the_rotation() {
        for seed in [1, 2, 3, 99, 123_456] {
            let inst = ExerciseInstance::from_seed(seed);
            let deg = inst.angle.to_degrees();
            for answer in [deg, -deg, deg + 360.0, 360.0 - deg, deg + 0.3] {
                assert!(
                    check_angle_answer(&inst, answer).is_correct(),
                    "seed {seed}: {answer} for {deg}"
                );
            }
            for answer in [deg + 5.0, 180.0 - deg + 3.0, deg / 2.0 + 3.0] {
                if (answer - deg).abs() > 1.0 && (answer + deg - 360.0).abs() > 1.0 {
                    assert!(
                        !check_angle_answer(&inst, answer).is_correct(),
                        "seed {seed}: {answer} for {deg}"
                    );
                }
            }
        }
    }

    #[test]
    fn exercise_two_accepts_every_pair_that_gives_the_target() {
        for seed in [1, 5, 77] {
            let inst = ExerciseInstance::from_seed(seed);
            let mut lesson = Rodrigues {
                seed,
                ..Rodrigues::default()
            };
            let a = inst.target_axis;
            let d = inst.target_angle.to_degrees();
            for (axis, theta) in [
                ([a.x, a.y, a.z], d),
                ([-a.x, -a.y, -a.z], -d),
                ([2.0 * a.x, 2.0 * a.y, 2.0 * a.z], d),
                ([a.x, a.y, a.z], if d > 0.0 { d - 360.0 } else { d + 360.0 }),
            ] {
                lesson.set_axis(axis);
                lesson.set_theta_deg(theta);
                assert!(lesson.check_target().is_correct(), "seed {seed}");
            }
            lesson.set_theta_deg(d + 20.0);
            assert!(!lesson.check_target().is_correct(), "seed {seed}");
        }
    }
}
