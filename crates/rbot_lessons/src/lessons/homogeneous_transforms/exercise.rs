//! The seeded exercise: a transform `g` and a point drawn from the seed, the answer `g·q` or
//! `g⁻¹·q` typed as three coordinates, its check with hints that name the likely mistake, and its UI.

use egui::{RichText, Ui};
use nalgebra::{Matrix4, Vector3};
use rbot_core::se3;
use rbot_core::so3;

use super::ANSWER_TOLERANCE;
use crate::exercise::{ExerciseState, Feedback, feedback_ui};
use crate::space::{SplitMix64, matrix_grid, vector_text};

/// One seeded instance of the exercise: a transform `g`, a point, and which way to map it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExerciseInstance {
    /// The transform.
    pub g: Matrix4<f64>,
    /// The point's coordinates.
    pub point: Vector3<f64>,
    /// `true`: give `g⁻¹·p`; `false`: give `g·p`.
    pub inverse: bool,
}

impl ExerciseInstance {
    /// The instance drawn from `seed`.
    pub fn from_seed(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let axis = rng.unit_vector();
        #[expect(clippy::cast_precision_loss, reason = "small whole numbers")]
        let angle = (rng.int(-170, 170) as f64).to_radians();
        #[expect(clippy::cast_precision_loss, reason = "small whole numbers")]
        let mut small = || rng.int(-3, 3) as f64;
        let p = Vector3::new(small(), small(), small());
        let point = Vector3::new(small(), small(), small());
        let inverse = rng.unit() < 0.5;
        Self {
            g: se3::from_parts(&so3::exp(&(axis * angle)), &p),
            point,
            inverse,
        }
    }

    /// The right answer: [`se3::transform_point`] with `g` or [`se3::inverse`]`(g)`.
    pub fn answer(&self) -> Vector3<f64> {
        if self.inverse {
            se3::transform_point(&se3::inverse(&self.g), &self.point)
        } else {
            se3::transform_point(&self.g, &self.point)
        }
    }

    /// Checks a typed answer; hints name the likely mistake, never the coordinates.
    pub fn check(&self, answer: &Vector3<f64>) -> Feedback {
        let close = |v: &Vector3<f64>| (answer - v).norm() <= ANSWER_TOLERANCE;
        if close(&self.answer()) {
            return Feedback::Correct(if self.inverse {
                "g⁻¹ = [[Rᵀ, −Rᵀp], [0, 1]], so g⁻¹·q = Rᵀ(q − p): undo the move, then the turn."
                    .to_owned()
            } else {
                "g·(q, 1) = R q + p: the point is turned, then moved.".to_owned()
            });
        }
        let (r, p) = se3::parts(&self.g);
        let q = self.point;
        let hint = if self.inverse {
            if close(&se3::transform_point(&self.g, &q)) {
                "That is g·q, the other direction. Here q is given in the moved frame's outside \
                 coordinates: apply g⁻¹."
            } else if close(&se3::transform_vector(&se3::inverse(&self.g), &q)) {
                "You treated q as a vector (w = 0): a point has w = 1, so the translation part of \
                 g⁻¹ applies too."
            } else if close(&(r.transpose() * q + r.transpose() * p)) {
                "That is the notes' inverse (3.6.8) without its minus sign: the translation of g⁻¹ \
                 is −Rᵀp."
            } else {
                "Build g⁻¹ = [[Rᵀ, −Rᵀp], [0, 1]] first (transpose the rotation block), then \
                 multiply (q, 1) row by row."
            }
        } else if close(&se3::transform_point(&se3::inverse(&self.g), &q)) {
            "That is g⁻¹·q, the other direction: multiply by g itself."
        } else if close(&se3::transform_vector(&self.g, &q)) {
            "You treated q as a vector (w = 0): a point has w = 1, so the last column (the \
             translation) is added."
        } else {
            "Write q as (q, 1) and multiply by g row by row: the first coordinate is \
             r₁₁ x + r₁₂ y + r₁₃ z + p_x."
        };
        Feedback::Incorrect(hint.to_owned())
    }
}

/// Reads three numbers separated by commas, spaces or semicolons (`−` read as a minus sign).
pub fn parse_point_answer(input: &str) -> Option<Vector3<f64>> {
    let v: Vec<f64> = input
        .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|e| !e.is_empty())
        .map(|e| e.replace('−', "-").trim_matches(['(', ')']).parse::<f64>())
        .collect::<Result<_, _>>()
        .ok()?;
    (v.len() == 3 && v.iter().all(|x| x.is_finite())).then(|| Vector3::new(v[0], v[1], v[2]))
}

impl super::HomogeneousTransforms {
    pub(super) fn exercise_ui(&mut self, ui: &mut Ui) {
        if self.seed.heading_ui(
            ui,
            "Exercise",
            "New exercise",
            "Draw another random instance (the seed is in the link)",
        ) {
            self.exercise = ExerciseState::default();
        }
        let inst = self.exercise();
        let state = &mut self.exercise;
        ui.group(|ui| {
            ui.set_width(ui.available_width());
            ui.label(RichText::new("1").strong());
            ui.label(format!(
                "For this g and the point q = {}, what are the coordinates of {}? Type x, y, z.",
                vector_text(inst.point.as_slice()),
                if inst.inverse { "g⁻¹·q" } else { "g·q" }
            ));
            matrix_grid(ui, "ht_ex_g", &inst.g, 3);
            let mut submitted = false;
            ui.horizontal(|ui| {
                let edit = ui.add(
                    egui::TextEdit::singleline(&mut state.input)
                        .char_limit(crate::exercise::MAX_ANSWER_CHARS)
                        .desired_width(160.0)
                        .hint_text("x, y, z"),
                );
                let edit = edit.labelled_by(ui.label("coordinates").id);
                if edit.changed() {
                    state.feedback = None;
                }
                if edit.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                    submitted = true;
                }
                if ui.button("Check 1").clicked() {
                    submitted = true;
                }
            });
            if submitted {
                state.feedback = Some(match parse_point_answer(&state.input) {
                    Some(v) => inst.check(&v),
                    None => Feedback::Invalid(
                        "Type three numbers separated by commas, like 1.5, -2, 0.25.".to_owned(),
                    ),
                });
            }
            feedback_ui(ui, state.feedback.as_ref());
        });
    }
}
