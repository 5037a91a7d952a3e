//! Lesson `rotation_composition`: a rotation built from up to six elementary rotations, each about
//! the fixed (space) or the current (body) x, y or z axis (chapter 3, homework 7 and 9 of the notes;
//! erratum (3.4.29)).
//!
//! A fixed-axis step pre-multiplies (`R ← R_step · R`), a current-axis step post-multiplies
//! (`R ← R · R_step`); all products come from [`rbot_core::rotation`].
//!
//! URL parameters: `steps=` the step list, comma separated, each `<axis><frame><angle°>` with axis
//! `x|y|z`, frame `f` (fixed) or `c` (current) and the angle in degrees in [−180, 180] (e.g.
//! `steps=xc45,zc30`; empty for no step; at most [`MAX_STEPS`]); `at=` how many steps are applied in
//! the view (0 to the number of steps; default all); `reverse=1` shows the reversed order side by
//! side; `goal=1` draws exercise 1's goal frame; `cam=` the 3D camera (only when moved); `seed=` the
//! exercise instance.

use std::ops::RangeInclusive;

use egui::{Color32, RichText, Slider, Ui, Vec2 as EVec2};
use nalgebra::{Matrix3, Vector3};
use rbot_core::rotation::{Axis, ElementaryRotation, Frame, compose, compose_steps, elementary};
use rbot_core::{errata, so3};
use rbot_scene::glam;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{AXIS_COLORS, OrbitCamera, Scene3d, TriadStyle, Viewport3d};

use crate::exercise::{ExerciseState, Feedback, state_exercise_ui};
use crate::format;
use crate::layout::{self, SidePanel};
use crate::space::{self, SEED_KEY, SplitMix64};
use crate::url_state::{ParamIssue, Query, format_number, parse_number, read_flag};
use crate::widgets::{Notice, blocks_in_rows, notice_ui, value_row};
use crate::{Chapter, Lesson};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "rotation_composition";
/// Most steps in a sequence (UI and URL).
pub const MAX_STEPS: usize = 6;
/// Allowed step angles in degrees (sliders and URL).
pub const STEP_ANGLE_RANGE_DEG: RangeInclusive<f64> = -180.0..=180.0;
/// How long Play takes to apply one step, seconds.
pub const SECONDS_PER_STEP: f64 = 1.2;
/// Two rotations count as equal when the angle of `R₁ᵀR₂` (from [`so3::log`]) is below this (rad,
/// about 0.06°).
pub const SAME_ROTATION_TOLERANCE: f64 = 1e-3;

/// Where the reversed result is drawn when it is shown side by side.
const REVERSED_ORIGIN: [f64; 3] = [0.0, 1.9, 0.0];

/// The step a new "Add step" button press appends: 30° about the current z axis.
fn new_step() -> ElementaryRotation {
    ElementaryRotation {
        axis: Axis::Z,
        angle: 30f64.to_radians(),
        frame: Frame::Current,
    }
}

/// The default sequence: the notes' example (3.4.29), `R = R_x(45°) · R_z(30°)` about current axes.
fn default_steps() -> Vec<ElementaryRotation> {
    vec![
        ElementaryRotation {
            axis: Axis::X,
            angle: 45f64.to_radians(),
            frame: Frame::Current,
        },
        ElementaryRotation {
            axis: Axis::Z,
            angle: 30f64.to_radians(),
            frame: Frame::Current,
        },
    ]
}

const AXES: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

/// The URL token of a step: `zc30` (axis, `f`/`c`, degrees with up to 4 decimals).
pub fn step_token(step: &ElementaryRotation) -> String {
    format!(
        "{}{}{}",
        step.axis.name(),
        frame_letter(step.frame),
        format_number(step.angle.to_degrees(), 4)
    )
}

fn frame_letter(frame: Frame) -> &'static str {
    match frame {
        Frame::Fixed => "f",
        Frame::Current => "c",
    }
}

fn frame_word(frame: Frame) -> &'static str {
    match frame {
        Frame::Fixed => "fixed",
        Frame::Current => "current",
    }
}

/// Reads a step token (see [`step_token`]).
///
/// # Errors
/// Why the token is not a step, as a sentence fragment.
pub fn parse_step_token(token: &str) -> Result<ElementaryRotation, String> {
    let t = token.trim();
    let mut chars = t.chars();
    let axis = match chars.next().map(|c| c.to_ascii_lowercase()) {
        Some('x') => Axis::X,
        Some('y') => Axis::Y,
        Some('z') => Axis::Z,
        _ => {
            return Err(format!(
                "“{t}” must start with the axis x, y or z (e.g. zc30)"
            ));
        }
    };
    let frame = match chars.next().map(|c| c.to_ascii_lowercase()) {
        Some('f') => Frame::Fixed,
        Some('c') => Frame::Current,
        _ => {
            return Err(format!(
                "“{t}”: the axis must be followed by f (fixed) or c (current), e.g. zc30"
            ));
        }
    };
    let angle = parse_number(chars.as_str(), STEP_ANGLE_RANGE_DEG)
        .map_err(|e| format!("“{t}”: angle in degrees: {e}"))?;
    Ok(ElementaryRotation {
        axis,
        angle: angle.to_radians(),
        frame,
    })
}

/// `R_z(30°)`: the symbol of a step's matrix.
pub fn step_symbol(step: &ElementaryRotation) -> String {
    format!(
        "R_{}({}°)",
        step.axis.name(),
        format_number(step.angle.to_degrees(), 2)
    )
}

/// The order in which the steps' matrices appear in the product, left to right: a fixed-axis step
/// goes in front of everything so far, a current-axis step behind (the rule behind
/// [`ElementaryRotation::apply`]).
pub fn factor_order(steps: &[ElementaryRotation]) -> Vec<usize> {
    let mut order = std::collections::VecDeque::with_capacity(steps.len());
    for (k, s) in steps.iter().enumerate() {
        match s.frame {
            Frame::Fixed => order.push_front(k),
            Frame::Current => order.push_back(k),
        }
    }
    order.into()
}

/// `R = R_x(45°) · R_z(30°)` for the steps (or `R = I` without steps).
pub fn product_expression(name: &str, steps: &[ElementaryRotation]) -> String {
    if steps.is_empty() {
        return format!("{name} = I");
    }
    let factors: Vec<String> = factor_order(steps)
        .into_iter()
        .map(|k| step_symbol(&steps[k]))
        .collect();
    format!("{name} = {}", factors.join(" · "))
}

/// The steps in reverse order, each keeping its frame (homework 9).
pub fn reversed(steps: &[ElementaryRotation]) -> Vec<ElementaryRotation> {
    steps.iter().rev().copied().collect()
}

/// The steps with every frame swapped (fixed ↔ current), in the same order (a common mistake).
pub fn frames_swapped(steps: &[ElementaryRotation]) -> Vec<ElementaryRotation> {
    steps
        .iter()
        .map(|s| ElementaryRotation {
            frame: match s.frame {
                Frame::Fixed => Frame::Current,
                Frame::Current => Frame::Fixed,
            },
            ..*s
        })
        .collect()
}

/// The same rotation as turns about current axes only: the factors of the product, left to right.
/// (For a list of fixed-axis turns this is the list reversed.)
pub fn as_current_axes(steps: &[ElementaryRotation]) -> Vec<ElementaryRotation> {
    factor_order(steps)
        .into_iter()
        .map(|k| ElementaryRotation {
            frame: Frame::Current,
            ..steps[k]
        })
        .collect()
}

/// The same rotation as turns about fixed axes only: the factors of the product, right to left.
/// (For a list of current-axis turns this is the list reversed.)
pub fn as_fixed_axes(steps: &[ElementaryRotation]) -> Vec<ElementaryRotation> {
    factor_order(steps)
        .into_iter()
        .rev()
        .map(|k| ElementaryRotation {
            frame: Frame::Fixed,
            ..steps[k]
        })
        .collect()
}

/// The angle (radians) of the rotation taking `a` to `b`: `‖log(aᵀb)‖` ([`so3::log`]).
pub fn angle_between(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    so3::log(&(a.transpose() * b)).norm()
}

/// A seeded random sequence of 2–3 steps about different consecutive axes, with nice angles and
/// both kinds of frame; `salt` tells the exercises apart.
pub fn random_task(seed: u64, salt: u64) -> Vec<ElementaryRotation> {
    let mut rng = SplitMix64::new(seed.wrapping_mul(0x2545_F491_4F6C_DD1D) ^ salt);
    let n = if rng.int(0, 1) == 0 { 2 } else { 3 };
    let angles: [f64; 9] = [30.0, 45.0, 60.0, 90.0, 120.0, -30.0, -45.0, -60.0, -90.0];
    let mut steps: Vec<ElementaryRotation> = Vec::with_capacity(n);
    for _ in 0..n {
        let mut axis = AXES[pick(&mut rng, 3)];
        while steps.last().is_some_and(|s| s.axis == axis) {
            axis = AXES[pick(&mut rng, 3)];
        }
        steps.push(ElementaryRotation {
            axis,
            angle: angles[pick(&mut rng, angles.len())].to_radians(),
            frame: if rng.int(0, 1) == 0 {
                Frame::Fixed
            } else {
                Frame::Current
            },
        });
    }
    if steps.iter().all(|s| s.frame == steps[0].frame) {
        let k = pick(&mut rng, n);
        steps[k].frame = match steps[k].frame {
            Frame::Fixed => Frame::Current,
            Frame::Current => Frame::Fixed,
        };
    }
    steps
}

fn pick(rng: &mut SplitMix64, n: usize) -> usize {
    let hi = i64::try_from(n).unwrap_or(1) - 1;
    usize::try_from(rng.int(0, hi)).unwrap_or(0)
}

/// One candidate answer of exercise 2: matrices multiplied left to right.
#[derive(Clone, Debug, PartialEq)]
pub struct ProductChoice {
    /// The factors, left to right.
    pub factors: Vec<ElementaryRotation>,
}

impl ProductChoice {
    /// `R_z(30°) · R_x(45°)`.
    pub fn text(&self) -> String {
        self.factors
            .iter()
            .map(step_symbol)
            .collect::<Vec<_>>()
            .join(" · ")
    }

    /// The product of the factors' elementary matrices.
    pub fn matrix(&self) -> Matrix3<f64> {
        self.factors
            .iter()
            .fold(Matrix3::identity(), |r, f| r * elementary(f.axis, f.angle))
    }
}

/// The candidate products of exercise 2 for `task` (the right one, and the usual mistakes: the
/// listed order, its reverse, the right order reversed), shuffled by `seed`, without duplicates.
pub fn product_choices(task: &[ElementaryRotation], seed: u64) -> Vec<ProductChoice> {
    let right: Vec<ElementaryRotation> = factor_order(task).into_iter().map(|k| task[k]).collect();
    let mut candidates = vec![
        right.clone(),
        task.to_vec(),
        reversed(task),
        right.iter().rev().copied().collect(),
    ];
    // Fixed and current mixed up, and sign slips, if the others coincide.
    let swapped = frames_swapped(task);
    candidates.push(
        factor_order(&swapped)
            .into_iter()
            .map(|k| swapped[k])
            .collect(),
    );
    for k in [0, right.len() - 1] {
        let mut slip = right.clone();
        slip[k].angle = -slip[k].angle;
        candidates.push(slip);
    }
    let mut choices: Vec<ProductChoice> = Vec::new();
    for factors in candidates {
        let c = ProductChoice { factors };
        if choices.iter().all(|o| o.text() != c.text()) && choices.len() < 4 {
            choices.push(c);
        }
    }
    let mut rng = SplitMix64::new(seed ^ 0x5EED);
    for i in (1..choices.len()).rev() {
        let j = pick(&mut rng, i + 1);
        choices.swap(i, j);
    }
    choices
}

/// "1. Turn 30° about the fixed z axis." for each step.
pub fn describe_steps(steps: &[ElementaryRotation]) -> String {
    steps
        .iter()
        .enumerate()
        .map(|(k, s)| {
            format!(
                "{}. Turn {}° about the {} {} axis.",
                k + 1,
                format_number(s.angle.to_degrees(), 2),
                frame_word(s.frame),
                s.axis.name()
            )
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The lesson state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct RotationComposition {
    steps: Vec<ElementaryRotation>,
    /// How many steps are applied in the view (the scrubber), `0..=steps.len()`.
    shown: usize,
    /// While playing: the progress in `[0, 1)` of step `shown + 1`.
    playing: Option<f64>,
    show_reverse: bool,
    show_goal: bool,
    camera: Option<OrbitCamera>,
    seed: u64,
    build: ExerciseState,
    product: ExerciseState,
    product_choice: Option<usize>,
}

impl Default for RotationComposition {
    fn default() -> Self {
        let steps = default_steps();
        Self {
            shown: steps.len(),
            steps,
            playing: None,
            show_reverse: false,
            show_goal: false,
            camera: None,
            seed: 1,
            build: ExerciseState::default(),
            product: ExerciseState::default(),
            product_choice: None,
        }
    }
}

impl RotationComposition {
    /// The step list.
    pub fn steps(&self) -> &[ElementaryRotation] {
        &self.steps
    }

    /// Replaces the step list (at most [`MAX_STEPS`]; angles must be finite and are clamped to
    /// ±180°) and shows all steps applied. Returns `false` (changing nothing) for a bad list.
    pub fn set_steps(&mut self, steps: &[ElementaryRotation]) -> bool {
        if steps.len() > MAX_STEPS || steps.iter().any(|s| !s.angle.is_finite()) {
            return false;
        }
        self.steps = steps
            .iter()
            .map(|s| ElementaryRotation {
                angle: s.angle.clamp(-std::f64::consts::PI, std::f64::consts::PI),
                ..*s
            })
            .collect();
        self.shown = self.steps.len();
        self.playing = None;
        true
    }

    /// How many steps are applied in the view.
    pub fn shown(&self) -> usize {
        self.shown
    }

    /// `true` while Play animates.
    pub fn is_playing(&self) -> bool {
        self.playing.is_some()
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The composition of all steps, [`compose`].
    pub fn result(&self) -> Matrix3<f64> {
        compose(&self.steps)
    }

    /// Exercise 1's sequence.
    pub fn build_task(&self) -> Vec<ElementaryRotation> {
        random_task(self.seed, 1)
    }

    /// Exercise 2's sequence.
    pub fn product_task(&self) -> Vec<ElementaryRotation> {
        random_task(self.seed, 2)
    }

    /// Exercise 2's candidates, in the order shown.
    pub fn product_choices(&self) -> Vec<ProductChoice> {
        product_choices(&self.product_task(), self.seed)
    }

    /// The frame shown in the view: `R` after `shown` steps, plus the part of the next step played
    /// so far, and the index of the step being applied (if any).
    fn shown_rotation(&self, frames: &[Matrix3<f64>]) -> Matrix3<f64> {
        let base = frames[self.shown.min(frames.len() - 1)];
        match (self.playing, self.steps.get(self.shown)) {
            (Some(t), Some(step)) => ElementaryRotation {
                angle: step.angle * t,
                ..*step
            }
            .apply(&base),
            _ => base,
        }
    }

    /// The step whose axis is drawn: the one playing, else the last one applied.
    fn highlighted_step(&self) -> Option<usize> {
        if self.playing.is_some() && self.shown < self.steps.len() {
            Some(self.shown)
        } else {
            self.shown.checked_sub(1)
        }
    }

    fn home_camera(&self) -> OrbitCamera {
        if self.show_reverse {
            OrbitCamera::new(
                glam::Vec3::new(0.0, 0.95, 0.3),
                4.4,
                30f32.to_radians(),
                24f32.to_radians(),
            )
        } else {
            OrbitCamera::new(
                glam::Vec3::new(0.0, 0.0, 0.25),
                3.6,
                35f32.to_radians(),
                25f32.to_radians(),
            )
        }
    }

    fn new_exercise(&mut self) {
        self.seed = space::next_seed(self.seed);
        self.build = ExerciseState::default();
        self.product = ExerciseState::default();
        self.product_choice = None;
    }

    fn play(&mut self) {
        if self.steps.is_empty() {
            return;
        }
        if self.shown >= self.steps.len() {
            self.shown = 0;
        }
        self.playing = Some(0.0);
    }

    // ---- UI -------------------------------------------------------------------------------------

    fn intro_ui(ui: &mut Ui) {
        ui.label(
            "Build a rotation from turns about x, y or z. A turn about a fixed axis (of the space \
             frame {s}) multiplies from the left, R ← R_step · R; a turn about a current axis (of the \
             frame as it is now) multiplies from the right, R ← R · R_step.",
        );
    }

    fn steps_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Steps").strong());
        ui.spacing_mut().slider_width = (ui.available_width() - 200.0).clamp(90.0, 200.0);
        let mut action: Option<(usize, RowAction)> = None;
        let n = self.steps.len();
        for k in 0..n {
            if let Some(a) = self.step_row_ui(ui, k) {
                action = Some((k, a));
            }
        }
        if n == 0 {
            ui.label(RichText::new("No steps: R = I. Add one.").weak());
        }
        if let Some((k, a)) = action {
            match a {
                RowAction::Up => self.steps.swap(k, k - 1),
                RowAction::Down => self.steps.swap(k, k + 1),
                RowAction::Remove => {
                    self.steps.remove(k);
                }
            }
            self.shown = self.steps.len();
            self.playing = None;
        }
        ui.horizontal_wrapped(|ui| {
            if ui
                .add_enabled(self.steps.len() < MAX_STEPS, egui::Button::new("Add step"))
                .on_hover_text(format!(
                    "Append 30° about the current z axis (at most {MAX_STEPS} steps)"
                ))
                .clicked()
            {
                self.steps.push(new_step());
                self.shown = self.steps.len();
                self.playing = None;
            }
            if ui
                .add_enabled(!self.steps.is_empty(), egui::Button::new("Clear"))
                .clicked()
            {
                self.steps.clear();
                self.shown = 0;
                self.playing = None;
            }
            if ui
                .button("Reset")
                .on_hover_text("Back to this lesson's starting state")
                .clicked()
            {
                let seed = self.seed;
                self.reset();
                self.seed = seed;
            }
        });
        self.examples_ui(ui);
    }

    /// One step's controls; returns the row button pressed, if any.
    fn step_row_ui(&mut self, ui: &mut Ui, k: usize) -> Option<RowAction> {
        let n = self.steps.len();
        let mut action: Option<(usize, RowAction)> = None;
        let applied = k < self.shown;
        ui.horizontal(|ui| {
            let number = RichText::new(format!("{}.", k + 1)).monospace();
            ui.label(if applied {
                number.strong()
            } else {
                number.weak()
            });
            let step = &mut self.steps[k];
            for axis in AXES {
                ui.selectable_value(&mut step.axis, axis, axis.name())
                    .on_hover_text(format!("Step {}: turn about {}", k + 1, axis.name()));
            }
            ui.add_space(4.0);
            for frame in [Frame::Fixed, Frame::Current] {
                ui.selectable_value(&mut step.frame, frame, frame_word(frame))
                    .on_hover_text(match frame {
                        Frame::Fixed => "About the axis of the fixed frame {s}: pre-multiply",
                        Frame::Current => "About the axis of the frame as it is now: post-multiply",
                    });
            }
        });
        let mut deg = self.steps[k].angle.to_degrees();
        let r = ui
            .horizontal(|ui| {
                let r = ui.add(
                    Slider::new(&mut deg, STEP_ANGLE_RANGE_DEG)
                        .text(format!("angle {}", k + 1))
                        .suffix("°")
                        .step_by(1.0)
                        .max_decimals(1),
                );
                if ui
                    .add_enabled(k > 0, egui::Button::new("↑").small())
                    .on_hover_text(format!("Move step {} up", k + 1))
                    .clicked()
                {
                    action = Some((k, RowAction::Up));
                }
                if ui
                    .add_enabled(k + 1 < n, egui::Button::new("↓").small())
                    .on_hover_text(format!("Move step {} down", k + 1))
                    .clicked()
                {
                    action = Some((k, RowAction::Down));
                }
                if ui
                    .add(egui::Button::new("✕").small())
                    .on_hover_text(format!("Remove step {}", k + 1))
                    .clicked()
                {
                    action = Some((k, RowAction::Remove));
                }
                r
            })
            .inner;
        if r.changed() && deg.is_finite() {
            self.steps[k].angle = deg
                .clamp(*STEP_ANGLE_RANGE_DEG.start(), *STEP_ANGLE_RANGE_DEG.end())
                .to_radians();
        }
        action.map(|(_, a)| a)
    }

    fn examples_ui(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label("Examples:");
            let preset =
                |ui: &mut Ui, label: &str, hint: &str| ui.button(label).on_hover_text(hint);
            let step = |axis, deg: f64, frame| ElementaryRotation {
                axis,
                angle: deg.to_radians(),
                frame,
            };
            if preset(
                ui,
                "(3.4.29)",
                "The notes' example: x by 45°, then z by 30°, both about current axes",
            )
            .clicked()
            {
                self.set_steps(&default_steps());
            }
            if preset(
                ui,
                "Fixed x, y, z",
                "Roll 30° about fixed x, pitch 20° about fixed y, yaw 40° about fixed z",
            )
            .clicked()
            {
                self.set_steps(&[
                    step(Axis::X, 30.0, Frame::Fixed),
                    step(Axis::Y, 20.0, Frame::Fixed),
                    step(Axis::Z, 40.0, Frame::Fixed),
                ]);
            }
            if preset(
                ui,
                "Current z, y, x",
                "The same three turns about current axes in reverse order: yaw, pitch, roll (ZYX)",
            )
            .clicked()
            {
                self.set_steps(&[
                    step(Axis::Z, 40.0, Frame::Current),
                    step(Axis::Y, 20.0, Frame::Current),
                    step(Axis::X, 30.0, Frame::Current),
                ]);
            }
        });
    }

    fn scrubber_ui(&mut self, ui: &mut Ui) {
        let n = self.steps.len();
        ui.label(RichText::new("Step through").strong());
        ui.horizontal_wrapped(|ui| {
            let mut shown = self.shown;
            let r = ui.add_enabled(
                n > 0,
                Slider::new(&mut shown, 0..=n)
                    .text("steps applied")
                    .integer(),
            );
            if r.changed() {
                self.shown = shown.min(n);
                self.playing = None;
            }
        });
        ui.horizontal(|ui| {
            if self.playing.is_some() {
                if ui.button("Pause").clicked() {
                    self.playing = None;
                }
            } else if ui
                .add_enabled(n > 0, egui::Button::new("Play"))
                .on_hover_text(
                    "Animate the steps one after the other (from the start if all are applied)",
                )
                .clicked()
            {
                self.play();
            }
            if ui
                .add_enabled(self.shown > 0, egui::Button::new("Step back"))
                .clicked()
            {
                self.shown -= 1;
                self.playing = None;
            }
            if ui
                .add_enabled(self.shown < n, egui::Button::new("Step forward"))
                .clicked()
            {
                self.shown += 1;
                self.playing = None;
            }
        });
        ui.checkbox(
            &mut self.show_reverse,
            "Reverse order: compare side by side",
        )
        .on_hover_text("Homework 9: apply the same steps in reverse order and compare the results");
    }

    fn step_explanation(&self) -> String {
        let Some(k) = self.highlighted_step() else {
            return "Before the first step the frame is {s} itself: R₀ = I.".to_owned();
        };
        let s = &self.steps[k];
        let side = match s.frame {
            Frame::Fixed => format!(
                "it turns about the fixed {} axis of {{s}}, so {} multiplies R{} from the left",
                s.axis.name(),
                step_symbol(s),
                subscript(k)
            ),
            Frame::Current => format!(
                "it turns about the current {} axis (of frame {{{k}}}), so {} multiplies R{} from the right",
                s.axis.name(),
                step_symbol(s),
                subscript(k)
            ),
        };
        format!("Step {}: {side}.", k + 1)
    }

    /// The product written out: the factors of `R_k` in order, then `R_k`.
    fn product_ui(&self, ui: &mut Ui, frames: &[Matrix3<f64>]) {
        let k = self.shown;
        let partial = &self.steps[..k];
        ui.label(
            RichText::new(product_expression(&format!("R{}", subscript(k)), partial)).strong(),
        )
        .on_hover_text(
            "The rotation after the steps applied so far, factors in multiplication order",
        );
        ui.label(RichText::new(self.step_explanation()).weak());
        let order = factor_order(partial);
        let count = order.len() + 1;
        blocks_in_rows(ui, count, BLOCK_WIDTH, |ui, i| {
            if let Some(&idx) = order.get(i) {
                let op = if i + 1 == order.len() { "=" } else { "·" };
                ui.label(format!("{} (step {})", step_symbol(&partial[idx]), idx + 1));
                ui.horizontal(|ui| {
                    space::matrix_grid(ui, &format!("rc_factor_{i}"), &partial[idx].matrix(), 3);
                    ui.label(RichText::new(op).size(18.0));
                });
            } else {
                ui.label(format!("R{}", subscript(k)));
                space::matrix_grid(ui, "rc_product", &frames[k], 3);
            }
        });
        if k == 0 {
            ui.label(RichText::new("No step applied yet: the identity.").weak());
        }
    }

    fn reverse_ui(&self, ui: &mut Ui) {
        let r = compose(&self.steps);
        let rev = reversed(&self.steps);
        let r_rev = compose(&rev);
        let uniform = self.steps.iter().all(|s| s.frame == Frame::Fixed)
            || self.steps.iter().all(|s| s.frame == Frame::Current);
        let all_fixed = self.steps.iter().all(|s| s.frame == Frame::Fixed);
        let swapped = if all_fixed {
            as_current_axes(&self.steps)
        } else {
            as_fixed_axes(&self.steps)
        };
        let r_swapped = compose(&swapped);
        let swapped_title = if all_fixed {
            "Same turns, current axes"
        } else {
            "Same turns, fixed axes"
        };
        ui.label(RichText::new("Reverse order (homework 9)").strong());
        let columns = [
            ("rc_rev_r", "As listed", "R", &self.steps, &r),
            ("rc_rev_rev", "Reversed order", "R′", &rev, &r_rev),
            ("rc_rev_swapped", swapped_title, "R″", &swapped, &r_swapped),
        ];
        blocks_in_rows(ui, columns.len(), BLOCK_WIDTH, |ui, i| {
            let (id, title, name, steps, m) = columns[i];
            ui.label(RichText::new(title).strong());
            ui.label(product_expression(name, steps));
            space::matrix_grid(ui, id, m, 3);
        });
        let apart = angle_between(&r, &r_rev);
        let same = apart < SAME_ROTATION_TOLERANCE;
        egui::Grid::new("rc_rev_values")
            .num_columns(2)
            .show(ui, |ui| {
                value_row(
                    ui,
                    "R′ vs R",
                    &if same {
                        "the same rotation".to_owned()
                    } else {
                        format!("differ by a rotation of {}", format::degrees(apart))
                    },
                    "The angle of R ᵀR′ (from the matrix logarithm): 0 when the two orders agree",
                );
                value_row(
                    ui,
                    "R″ vs R",
                    &format!(
                        "the same rotation (off by {})",
                        format::number(angle_between(&r, &r_swapped), 2)
                    ),
                    "The product's factors read as turns about the other kind of axis: always the same rotation",
                );
            });
        let verdict = if same {
            "Here the reversed order happens to give the same rotation: turns about one and the same \
             axis (or fewer than two steps, or half turns that happen to commute) can be swapped."
        } else {
            "Rotations do not commute: the same turns in the opposite order give a different frame."
        };
        ui.label(verdict);
        let fact = "k turns about fixed axes give the same rotation as the same k turns about current \
             axes taken in reverse order: the product R_k ⋯ R_2 R_1 is both “R_1 first, about fixed \
             axes” and “R_k first, about current axes”.";
        let text = if uniform {
            format!("{fact} The third column shows it for this list.")
        } else {
            format!(
                "{fact} With mixed frames, read the product: left to right it is a list of \
                 current-axis turns, right to left a list of fixed-axis turns (third column)."
            )
        };
        notice_ui(ui, Notice::Info, &text);
    }

    fn erratum_ui(&self, ui: &mut Ui) {
        let erratum = errata::RX_RZ_PRODUCT;
        egui::CollapsingHeader::new("Erratum in the notes: (3.4.29)")
            .id_salt("rc_erratum")
            .show(ui, |ui| {
                ui.label(
                    "The notes multiply R_x(θ) R_z(ψ): x first, then z about the current axis. The \
                     printed product has a wrong second row.",
                );
                ui.label(format!("Notes: {}", erratum.notes_say));
                ui.label(format!("Correct: {}", erratum.correct));
                let pattern = self.steps.len() == 2
                    && self.steps[0].axis == Axis::X
                    && self.steps[1].axis == Axis::Z
                    && self.steps[1].frame == Frame::Current
                    && self.steps[0].frame == Frame::Current;
                if pattern {
                    let (theta, psi) = (self.steps[0].angle, self.steps[1].angle);
                    let r = compose(&self.steps);
                    let check = errata::check_rx_rz(theta, psi);
                    ui.label(format!(
                        "With the current steps (θ = {}, ψ = {}), rbot computes r₂₁ = {}; the \
                         printed matrix is off by {}, the corrected one by {}.",
                        format::degrees(theta),
                        format::degrees(psi),
                        format::fixed(r[(1, 0)], 3).trim(),
                        format::number(check.notes_deviation, 3),
                        format::number(check.corrected_deviation, 3)
                    ));
                    if !check.confirms(1e-9) {
                        ui.label(
                            RichText::new(
                                "At these angles cθ sψ = 0, so the printed row happens to be right. \
                                 Move the angles away from multiples of 90°.",
                            )
                            .weak(),
                        );
                    }
                } else {
                    ui.label(
                        RichText::new("Press the (3.4.29) example to check it on the product.")
                            .weak(),
                    );
                }
            });
    }

    fn exercises_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("Exercises").strong());
            ui.label(RichText::new(format!("(instance {})", self.seed)).weak());
            if ui
                .button("New exercise")
                .on_hover_text("Draw another random instance")
                .clicked()
            {
                self.new_exercise();
            }
        });
        let task = self.build_task();
        let goal = compose(&task);
        let mine = compose(&self.steps);
        let steps = self.steps.clone();
        state_exercise_ui(
            ui,
            "1",
            &format!(
                "Build this rotation in the step list (any sequence that gives the same frame \
                 counts), then check:\n{}",
                describe_steps(&task)
            ),
            &mut self.build,
            || check_build(&task, &goal, &steps, &mine),
        );
        ui.checkbox(
            &mut self.show_goal,
            "Show exercise 1's goal frame {g} in the view",
        );

        let task2 = self.product_task();
        let choices = self.product_choices();
        ui.group(|ui| {
            ui.set_width(ui.available_width());
            ui.label(RichText::new("2").strong());
            ui.label(format!(
                "Which product is the rotation of this sequence?\n{}",
                describe_steps(&task2)
            ));
            for (i, c) in choices.iter().enumerate() {
                if ui
                    .radio(self.product_choice == Some(i), format!("R = {}", c.text()))
                    .clicked()
                {
                    self.product_choice = Some(i);
                    self.product.feedback = None;
                }
            }
            if ui.button("Check 2").clicked() {
                self.product.feedback =
                    Some(match self.product_choice.and_then(|i| choices.get(i)) {
                        None => Feedback::Invalid("Pick one of the products first.".to_owned()),
                        Some(c) => check_product(&task2, c),
                    });
            }
            feedback_label(ui, self.product.feedback.as_ref());
        });
    }

    fn scene_ui(&mut self, ui: &mut Ui, frames: &[Matrix3<f64>], size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = self.home_camera();
        let mut camera = self.camera.unwrap_or(home);
        let mut scene = Scene3d::new();
        space::ground_and_world_frame(&mut scene, &palette, 1.5);
        let origin = Vector3::zeros();
        // Earlier frames, faint.
        for (j, r) in frames
            .iter()
            .enumerate()
            .take(self.shown.min(frames.len()))
            .skip(1)
        {
            scene.triad(
                space::placement(r, &origin),
                &TriadStyle {
                    length: 0.85,
                    opacity: 0.25,
                    name: j.to_string(),
                    axis_labels: false,
                },
            );
        }
        let current = self.shown_rotation(frames);
        // A flat body riding on the current frame.
        scene.cuboid(
            space::placement(&current, &origin),
            glam::Vec3::new(0.42, 0.24, 0.05),
            Color32::from_rgba_unmultiplied(210, 180, 120, 90),
        );
        scene.triad(
            space::placement(&current, &origin),
            &TriadStyle {
                length: 1.0,
                opacity: 1.0,
                name: if self.playing.is_some() {
                    String::new()
                } else {
                    self.shown.to_string()
                },
                axis_labels: true,
            },
        );
        if let Some(k) = self.highlighted_step() {
            draw_step_axis(&mut scene, &self.steps[k], &frames[k]);
        }
        if self.show_goal {
            let goal = compose(&self.build_task());
            scene.triad(
                space::placement(&goal, &origin),
                &TriadStyle {
                    length: 1.15,
                    opacity: 0.55,
                    name: "g".to_owned(),
                    axis_labels: true,
                },
            );
        }
        if self.show_reverse {
            let at = Vector3::from(REVERSED_ORIGIN);
            let r_rev = compose(&reversed(&self.steps));
            scene.triad(
                space::placement(&Matrix3::identity(), &at),
                &TriadStyle {
                    length: 0.55,
                    opacity: 0.35,
                    name: String::new(),
                    axis_labels: false,
                },
            );
            scene.cuboid(
                space::placement(&r_rev, &at),
                glam::Vec3::new(0.42, 0.24, 0.05),
                Color32::from_rgba_unmultiplied(150, 190, 230, 90),
            );
            scene.triad(
                space::placement(&r_rev, &at),
                &TriadStyle {
                    length: 1.0,
                    opacity: 1.0,
                    name: "rev".to_owned(),
                    axis_labels: true,
                },
            );
            scene.label(
                space::v3(&(at + Vector3::new(0.0, 0.0, -0.25))),
                "reversed order",
                palette.text,
            );
        }
        let view = Viewport3d::new("rc_view", &mut camera, home)
            .size(size)
            .label("Frames after each step")
            .show(ui, &scene);
        if view.camera_changed {
            self.camera = if camera == home { None } else { Some(camera) };
        }
    }

    fn side_ui(&mut self, ui: &mut Ui) {
        Self::intro_ui(ui);
        ui.separator();
        self.steps_ui(ui);
        ui.separator();
        self.scrubber_ui(ui);
        ui.separator();
        self.exercises_ui(ui);
        self.erratum_ui(ui);
    }
}

/// Width of one matrix block (a 3 × 3 grid with 3 decimals, its title and an operator).
const BLOCK_WIDTH: f32 = 230.0;

#[derive(Clone, Copy)]
enum RowAction {
    Up,
    Down,
    Remove,
}

fn subscript(k: usize) -> String {
    rbot_scene::view3d::subscript(&k.to_string())
}

/// The step's axis through the origin (dashed) and the arc swept by the frame axis it moves most.
fn draw_step_axis(scene: &mut Scene3d, step: &ElementaryRotation, before: &Matrix3<f64>) {
    let e = step.axis.unit();
    let axis = match step.frame {
        Frame::Fixed => e,
        Frame::Current => before * e,
    };
    let color = AXIS_COLORS[step.axis.index()];
    scene.dashed_line(
        space::v3(&(-axis * 1.35)),
        space::v3(&(axis * 1.35)),
        color,
        2.0,
        0.06,
    );
    scene.label(
        space::v3(&(axis * 1.45)),
        &format!("{} {} axis", frame_word(step.frame), step.axis.name()),
        color,
    );
    // The column of the previous frame farthest from the axis traces the turn.
    let moving = (0..3)
        .map(|c| before.column(c).into_owned())
        .max_by(|a, b| {
            let off = |v: &Vector3<f64>| (v - axis * axis.dot(v)).norm();
            off(a).total_cmp(&off(b))
        })
        .unwrap_or_else(Vector3::x);
    let points: Vec<glam::Vec3> = (0..=32)
        .map(|i| {
            let t = f64::from(i) / 32.0;
            space::v3(&(so3::exp(&(axis * (step.angle * t))) * moving * 0.7))
        })
        .collect();
    scene.polyline(&points, color, 2.5);
}

fn check_build(
    task: &[ElementaryRotation],
    goal: &Matrix3<f64>,
    steps: &[ElementaryRotation],
    mine: &Matrix3<f64>,
) -> Feedback {
    if steps.is_empty() {
        return Feedback::Invalid("The step list is empty: add steps first.".to_owned());
    }
    let off = angle_between(mine, goal);
    if off < SAME_ROTATION_TOLERANCE {
        let same_list = steps.len() == task.len()
            && steps.iter().zip(task).all(|(a, b)| {
                a.axis == b.axis
                    && a.frame == b.frame
                    && (a.angle - b.angle).abs() < SAME_ROTATION_TOLERANCE
            });
        return Feedback::Correct(if same_list {
            format!("Your frame is {{g}}: {}.", product_expression("R", steps))
        } else {
            format!(
                "A different sequence, but the same frame {{g}}: {}.",
                product_expression("R", steps)
            )
        });
    }
    if angle_between(mine, &compose(&frames_swapped(task))) < SAME_ROTATION_TOLERANCE {
        return Feedback::Incorrect(
            "Fixed and current are the wrong way round: a fixed-axis turn multiplies from the left, a \
             current-axis turn from the right."
                .to_owned(),
        );
    }
    if angle_between(mine, &compose(&reversed(task))) < SAME_ROTATION_TOLERANCE {
        return Feedback::Incorrect(
            "The right turns, applied in the opposite order. Read the sequence from step 1."
                .to_owned(),
        );
    }
    Feedback::Incorrect(format!(
        "Your frame is {} away from {{g}}. Tick “show the goal frame” and step through your list \
         to see where it leaves the goal's path.",
        format::degrees(off)
    ))
}

fn check_product(task: &[ElementaryRotation], choice: &ProductChoice) -> Feedback {
    let target = compose(task);
    if angle_between(&choice.matrix(), &target) < SAME_ROTATION_TOLERANCE {
        Feedback::Correct(
            "Each fixed-axis turn went to the left of everything before it, each current-axis turn to \
             the right."
                .to_owned(),
        )
    } else {
        Feedback::Incorrect(
            "Go through the sequence in order and place each new matrix: on the left for a fixed axis, \
             on the right for a current axis. You can build it in the step list to compare."
                .to_owned(),
        )
    }
}

fn feedback_label(ui: &mut Ui, feedback: Option<&Feedback>) {
    let Some(feedback) = feedback else { return };
    let (text, color) = match feedback {
        Feedback::Correct(t) => (format!("✔ Correct. {t}"), Color32::from_rgb(60, 170, 90)),
        Feedback::Incorrect(t) => (format!("✘ Not yet. {t}"), ui.visuals().warn_fg_color),
        Feedback::Invalid(t) => (format!("? {t}"), ui.visuals().error_fg_color),
    };
    ui.label(RichText::new(text).color(color));
}

impl Lesson for RotationComposition {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Composing rotations: fixed vs current axes"
    }

    fn chapter(&self) -> Chapter {
        Chapter::RigidBodyMotion
    }

    fn summary(&self) -> &'static str {
        "Chain turns about fixed or current x, y, z axes, watch the frame move step by step, and see \
         which side each matrix multiplies from — and what reversing the order does."
    }

    fn ui(&mut self, ui: &mut Ui) {
        let frames = compose_steps(&self.steps);
        self.shown = self.shown.min(self.steps.len());
        layout::two_pane(
            ui,
            self,
            "rc",
            &SidePanel::at_least(340.0, 300.0),
            Self::side_ui,
            |l, ui, ()| {
                let frames = compose_steps(&l.steps);
                let avail = ui.available_size();
                let share = if l.show_reverse { 0.44 } else { 0.6 };
                let h = (avail.y * share).max(260.0);
                l.scene_ui(ui, &frames, EVec2::new(avail.x, h));
                egui::ScrollArea::vertical()
                    .id_salt("rc_central_scroll")
                    .show(ui, |ui| {
                        l.product_ui(ui, &frames);
                        if l.show_reverse {
                            ui.separator();
                            l.reverse_ui(ui);
                        }
                    });
            },
            |l, ui| {
                Self::intro_ui(ui);
                let width = ui.available_width();
                l.scene_ui(
                    ui,
                    &frames,
                    EVec2::new(width, (0.8 * width).clamp(240.0, 420.0)),
                );
                l.scrubber_ui(ui);
                let frames = compose_steps(&l.steps);
                l.product_ui(ui, &frames);
                ui.separator();
                l.steps_ui(ui);
                if l.show_reverse {
                    ui.separator();
                    l.reverse_ui(ui);
                }
                ui.separator();
                l.exercises_ui(ui);
                l.erratum_ui(ui);
            },
        );
    }

    fn step(&mut self, dt_secs: f64) -> bool {
        let Some(t) = self.playing else {
            return false;
        };
        if self.shown >= self.steps.len() || !dt_secs.is_finite() {
            self.playing = None;
            return false;
        }
        let t = t + dt_secs.max(0.0) / SECONDS_PER_STEP;
        if t >= 1.0 {
            self.shown += 1;
            if self.shown >= self.steps.len() {
                self.playing = None;
                return false;
            }
            self.playing = Some(0.0);
        } else {
            self.playing = Some(t);
        }
        true
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &[
            "steps",
            "at",
            "reverse",
            "goal",
            space::CAMERA_KEY,
            SEED_KEY,
        ]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        let defaults = Self::default();
        let mut out = Vec::new();
        let tokens: Vec<String> = self.steps.iter().map(step_token).collect();
        let default_tokens: Vec<String> = defaults.steps.iter().map(step_token).collect();
        if tokens != default_tokens {
            out.push(("steps".to_owned(), tokens.join(",")));
        }
        if self.shown != self.steps.len() {
            out.push(("at".to_owned(), self.shown.to_string()));
        }
        if self.show_reverse {
            out.push(("reverse".to_owned(), "1".to_owned()));
        }
        if self.show_goal {
            out.push(("goal".to_owned(), "1".to_owned()));
        }
        if let Some(c) = &self.camera {
            space::push_camera(&mut out, c, &self.home_camera());
        }
        if self.seed != defaults.seed {
            out.push((SEED_KEY.to_owned(), self.seed.to_string()));
        }
        out
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(v) = query.get("steps") {
            match parse_steps(v) {
                Ok(steps) => {
                    self.set_steps(&steps);
                }
                Err(e) => issues.push(ParamIssue::new("steps", v, e)),
            }
        }
        if let Some(v) = query.get("at") {
            let n = self.steps.len();
            match v.trim().parse::<usize>() {
                Ok(k) if k <= n => self.shown = k,
                _ => issues.push(ParamIssue::new(
                    "at",
                    v,
                    format!("the number of steps applied must be a whole number from 0 to {n}"),
                )),
            }
        }
        for (key, flag) in [
            ("reverse", &mut self.show_reverse),
            ("goal", &mut self.show_goal),
        ] {
            read_flag(query, key, flag, &mut issues);
        }
        if let Some(c) = space::read_moved_camera(query, &self.home_camera(), &mut issues) {
            self.camera = Some(c);
        }
        space::read_seed(query, &mut self.seed, &mut issues);
        issues
    }
}

/// Reads a `steps=` value: empty for no step, else up to [`MAX_STEPS`] comma-separated tokens.
///
/// # Errors
/// Why the list was rejected (too long, or which token is bad and why).
pub fn parse_steps(value: &str) -> Result<Vec<ElementaryRotation>, String> {
    if value.trim().is_empty() {
        return Ok(Vec::new());
    }
    let tokens: Vec<&str> = value.split(',').collect();
    if tokens.len() > MAX_STEPS {
        return Err(format!(
            "{} steps given; at most {MAX_STEPS} are allowed",
            tokens.len()
        ));
    }
    tokens
        .iter()
        .enumerate()
        .map(|(i, t)| parse_step_token(t).map_err(|e| format!("step {}: {e}", i + 1)))
        .collect()
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;

    fn apply(s: &str) -> (RotationComposition, Vec<ParamIssue>) {
        let mut lesson = RotationComposition::default();
        let (query, mut issues) = Query::parse(s);
        issues.extend(lesson.apply_query(&query));
        (lesson, issues)
    }

    #[test]
    fn the_factor_order_matches_the_core_composition() {
        let (lesson, issues) = apply("steps=zf30,xc45,yf-60,zc90,xf10");
        assert!(issues.is_empty(), "{issues:?}");
        let steps = lesson.steps();
        assert_eq!(factor_order(steps), vec![4, 2, 0, 1, 3]);
        let product = factor_order(steps)
            .into_iter()
            .fold(Matrix3::identity(), |r, k| r * steps[k].matrix());
        assert!((product - lesson.result()).norm() < 1e-14);
        assert!((compose(&as_current_axes(steps)) - lesson.result()).norm() < 1e-14);
        assert!((compose(&as_fixed_axes(steps)) - lesson.result()).norm() < 1e-14);
        let fixed = &steps[..1];
        assert_eq!(as_current_axes(fixed)[0].frame, Frame::Current);
        assert_eq!(
            product_expression("R", &default_steps()),
            "R = R_x(45°) · R_z(30°)"
        );
    }

    #[test]
    fn bad_parameters_are_reported() {
        for (url, name) in [
            ("steps=zc30,xf45,yc1,zc1,xc1,yc1,zc1", "steps"),
            ("steps=wc30", "steps"),
            ("steps=zq30", "steps"),
            ("steps=zc200", "steps"),
            ("steps=zcNaN", "steps"),
            ("steps=zc", "steps"),
            ("at=3", "at"),
            ("at=-1", "at"),
            ("reverse=maybe", "reverse"),
            ("seed=-4", "seed"),
            ("seed=99999999999", "seed"),
            ("cam=1,2", "cam"),
        ] {
            let (lesson, issues) = apply(url);
            assert_eq!(issues.len(), 1, "{url}: {issues:?}");
            assert_eq!(issues[0].name, name, "{url}");
            assert_eq!(lesson.steps(), default_steps().as_slice(), "{url}");
        }
        let (lesson, issues) = apply("steps=");
        assert!(issues.is_empty() && lesson.steps().is_empty());
        assert!(
            lesson
                .to_query()
                .contains(&("steps".to_owned(), String::new()))
        );
    }

    #[test]
    fn tasks_are_seeded_mixed_and_choices_contain_the_answer() {
        for seed in 0..200 {
            let t = random_task(seed, 1);
            assert_eq!(t, random_task(seed, 1));
            assert!((2..=3).contains(&t.len()));
            assert!(t.iter().any(|s| s.frame == Frame::Fixed));
            assert!(t.iter().any(|s| s.frame == Frame::Current));
            let choices = product_choices(&t, seed);
            assert!(choices.len() >= 3, "{seed} {t:?} {choices:?}");
            let right = choices
                .iter()
                .filter(|c| check_product(&t, c).is_correct())
                .count();
            assert!(right >= 1, "seed {seed}");
            assert!(right < choices.len(), "seed {seed}: a wrong choice exists");
        }
    }

    #[test]
    fn build_check_accepts_equivalent_sequences() {
        let task = random_task(7, 1);
        let goal = compose(&task);
        let swapped = as_current_axes(&task);
        assert!(check_build(&task, &goal, &task, &goal).is_correct());
        assert!(check_build(&task, &goal, &swapped, &compose(&swapped)).is_correct());
        let wrong = frames_swapped(&task);
        let f = check_build(&task, &goal, &wrong, &compose(&wrong));
        assert!(!f.is_correct());
        assert!(matches!(f, Feedback::Incorrect(t) if t.contains("wrong way round")));
    }

    #[test]
    fn play_advances_through_the_steps() {
        let mut lesson = RotationComposition::default();
        lesson.play();
        assert_eq!(lesson.shown(), 0);
        let mut frames = 0;
        while lesson.step(0.1) {
            frames += 1;
            assert!(frames < 100);
        }
        assert_eq!(lesson.shown(), 2);
        assert!(!lesson.is_playing());
    }
}
