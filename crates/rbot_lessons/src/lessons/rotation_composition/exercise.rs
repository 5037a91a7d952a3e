//! The seeded exercises of `rotation_composition`: 1. build a described sequence in the step list
//! (any sequence giving the same frame counts), 2. pick the product of a sequence among the usual
//! mistakes; the instances drawn from the seed and the checks.

use egui::{RichText, Ui};
use nalgebra::Matrix3;
use rbot_core::rotation::{ElementaryRotation, Frame, compose, elementary};

use super::model::{
    AXES, angle_between, factor_order, frame_word, frames_swapped, product_expression, reversed,
    step_symbol,
};
use super::{RotationComposition, SAME_ROTATION_TOLERANCE};
use crate::exercise::{ExerciseState, Feedback, feedback_ui, state_exercise_ui};
use crate::format;
use crate::space::SplitMix64;
use crate::url_state::format_number;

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

/// A uniform index in `0..n` from `rng`.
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

impl RotationComposition {
    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed.get()
    }

    /// Exercise 1's sequence.
    pub fn build_task(&self) -> Vec<ElementaryRotation> {
        random_task(self.seed.get(), 1)
    }

    /// Exercise 2's sequence.
    pub fn product_task(&self) -> Vec<ElementaryRotation> {
        random_task(self.seed.get(), 2)
    }

    /// Exercise 2's candidates, in the order shown.
    pub fn product_choices(&self) -> Vec<ProductChoice> {
        product_choices(&self.product_task(), self.seed.get())
    }

    /// The exercises: the seed with "New exercise", exercise 1 (build the rotation, with the goal
    /// frame toggle) and exercise 2 (pick the product).
    pub(super) fn exercises_ui(&mut self, ui: &mut Ui) {
        if self.seed.heading_ui(
            ui,
            "Exercises",
            "New exercise",
            "Draw another random instance",
        ) {
            self.build = ExerciseState::default();
            self.product = ExerciseState::default();
            self.product_choice = None;
        }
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
            feedback_ui(ui, self.product.feedback.as_ref());
        });
    }
}

/// Exercise 1's check: `steps` (composing to `mine`) against the goal `goal` of `task`; any
/// sequence giving the same frame is right, and the usual mistakes get their own hint.
pub(super) fn check_build(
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

/// Exercise 2's check: whether the chosen product is the rotation of `task`.
pub(super) fn check_product(task: &[ElementaryRotation], choice: &ProductChoice) -> Feedback {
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
