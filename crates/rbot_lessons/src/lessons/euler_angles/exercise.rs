//! The seeded exercise of `euler_angles`: a matrix made from whole-degree angles in ZYZ or ZYX
//! (exactly singular about one time in four), the student's three angles checked by rebuilding
//! the matrix, with hints for the usual mistakes.

use egui::Ui;
use nalgebra::Matrix3;
use rbot_core::rotation::{EulerOrder, euler_to_matrix, matrix_to_euler};

use super::model::NAMES;
use super::{ANSWER_TOLERANCE, EulerAngles};
use crate::exercise::{ExerciseState, Feedback, MAX_ANSWER_CHARS, feedback_ui, parse_answer};
use crate::format;
use crate::lessons::rotation_composition::angle_between;
use crate::space::{self, SplitMix64};

/// The exercise instance of a seed: an order (ZYZ or ZYX) and a rotation from random whole-degree
/// angles, exactly singular about one time in four.
#[derive(Clone, Debug, PartialEq)]
pub struct EulerTask {
    /// The order the student answers in.
    pub order: EulerOrder,
    /// The angles the matrix was made from (degrees; one of many right answers).
    pub angles_deg: [f64; 3],
    /// The matrix shown.
    pub matrix: Matrix3<f64>,
}

/// The seeded exercise instance.
pub fn euler_task(seed: u64) -> EulerTask {
    let mut rng = SplitMix64::new(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0xE01E);
    let order = if rng.int(0, 1) == 0 {
        EulerOrder::Zyz
    } else {
        EulerOrder::Zyx
    };
    let whole = |rng: &mut SplitMix64, lo: i64, hi: i64| {
        // Multiples of 5° keep the numbers friendly.
        #[expect(clippy::cast_precision_loss, reason = "small whole numbers")]
        let v = (rng.int(lo / 5, hi / 5) * 5) as f64;
        v
    };
    let first = whole(&mut rng, -175, 175);
    let last = whole(&mut rng, -175, 175);
    let singular = rng.int(0, 3) == 0;
    let middle = if singular {
        let [a, b] = order.singular_middle_angles();
        if rng.int(0, 1) == 0 { a } else { b }.to_degrees()
    } else if order.is_proper() {
        whole(&mut rng, 10, 170)
    } else {
        whole(&mut rng, -80, 80)
    };
    let angles_deg = [first, middle, last];
    EulerTask {
        order,
        angles_deg,
        matrix: euler_to_matrix(order, angles_deg.map(f64::to_radians)),
    }
}

impl EulerAngles {
    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed.get()
    }

    /// The current exercise.
    pub fn task(&self) -> EulerTask {
        euler_task(self.seed.get())
    }

    /// The exercise: the seed with "New exercise", the matrix, three answer boxes and the check.
    pub(super) fn exercise_ui(&mut self, ui: &mut Ui) {
        let task = self.task();
        if self.seed.heading_ui(
            ui,
            "Exercise",
            "New exercise",
            "Draw another random rotation",
        ) {
            self.answer = Default::default();
            self.exercise = ExerciseState::default();
        }
        ui.group(|ui| {
            ui.set_width(ui.available_width());
            let [i, j, k] = task.order.axes();
            ui.label(format!(
                "Find {} angles (degrees) of this rotation, R = R_{}(α) R_{}(β) R_{}(γ). Any right \
                 answer counts.",
                task.order.name(),
                i.name(),
                j.name(),
                k.name()
            ));
            space::matrix_grid(ui, "ea_task_matrix", &task.matrix, 3);
            let mut submitted = false;
            ui.horizontal(|ui| {
                for (label, text) in NAMES.iter().zip(self.answer.iter_mut()) {
                    let name = ui.label(*label);
                    let edit = ui
                        .add(
                            egui::TextEdit::singleline(text)
                                .char_limit(MAX_ANSWER_CHARS)
                                .desired_width(56.0)
                                .hint_text("°"),
                        )
                        .labelled_by(name.id);
                    if edit.changed() {
                        self.exercise.feedback = None;
                    }
                    if edit.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                        submitted = true;
                    }
                }
            });
            if ui.button("Check angles").clicked() {
                submitted = true;
            }
            if submitted {
                let parsed: Vec<Option<f64>> =
                    self.answer.iter().map(|s| parse_answer(s)).collect();
                self.exercise.feedback = Some(match parsed.as_slice() {
                    [Some(a), Some(b), Some(c)] => check_euler_answer(&task, [*a, *b, *c]),
                    _ => {
                        Feedback::Invalid("Type three numbers in degrees (α, β and γ).".to_owned())
                    }
                });
            }
            feedback_ui(ui, self.exercise.feedback.as_ref());
        });
    }
}

/// Checks typed angles (degrees) by rebuilding the matrix: any triple whose matrix is within
/// [`ANSWER_TOLERANCE`] of the task's is right (either solution, angles modulo 360°, any member of
/// the family at a gimbal lock).
pub fn check_euler_answer(task: &EulerTask, answer_deg: [f64; 3]) -> Feedback {
    let mine = euler_to_matrix(task.order, answer_deg.map(f64::to_radians));
    let off = angle_between(&mine, &task.matrix);
    let d = matrix_to_euler(task.order, &task.matrix);
    if off < ANSWER_TOLERANCE {
        let note = if d.is_singular() {
            "This R is at gimbal lock, so a whole family of angles is right; yours is one of them."
        } else {
            "The other solution would have been right too."
        };
        return Feedback::Correct(format!(
            "Your angles rebuild R to within {}. {note}",
            format::degrees(off)
        ));
    }
    for other in EulerOrder::ALL {
        if other != task.order
            && angle_between(
                &euler_to_matrix(other, answer_deg.map(f64::to_radians)),
                &task.matrix,
            ) < ANSWER_TOLERANCE
        {
            return Feedback::Incorrect(format!(
                "These are right in the order {}, but the task asks for {}.",
                other.name(),
                task.order.name()
            ));
        }
    }
    let [_, _, k] = task.order.axes();
    let col_mine = mine.column(k.index()).into_owned();
    let col_task = task.matrix.column(k.index()).into_owned();
    if (col_mine - col_task).norm() < 0.02 {
        return Feedback::Incorrect(format!(
            "α and β already put the {} axis where R puts it (column {} matches); γ is off.",
            k.name(),
            k.index() + 1
        ));
    }
    let hint = if d.is_singular() {
        "Look at column k of R (k the last axis): here it lies along the first axis, which tells you β; \
         then only one combination of α and γ matters."
    } else {
        "Start from the column of R that belongs to the last axis: it does not depend on γ and gives \
         β (and then α). γ comes last."
    };
    Feedback::Incorrect(format!(
        "Your angles give a matrix {} away from R. {hint}",
        format::degrees(off)
    ))
}
