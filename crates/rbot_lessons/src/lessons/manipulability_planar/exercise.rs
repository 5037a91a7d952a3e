//! The exercises of `manipulability_planar` (homework 16): the θ2 of the largest ellipse, w of the
//! arm stretched upwards, and a singular pose that is not at full reach, checked on the sliders.

use egui::{RichText, Ui};
use rbot_core::manipulability::{PlanarReport, planar_best_angle};

use super::ManipulabilityPlanar;
use crate::exercise::{ExerciseState, Feedback, numeric_exercise_ui, state_exercise_ui};
use crate::format;

impl ManipulabilityPlanar {
    pub(super) fn exercises_ui(&mut self, ui: &mut Ui, report: &PlanarReport) {
        ui.label(RichText::new("Exercises (homework 16)").strong());
        let lengths = self.lengths().to_vec();
        let [ex1, ex2, ex3] = &mut self.exercises;
        exercise_largest_ellipse(ui, ex1, &lengths);
        exercise_stretched_measure(ui, ex2, &lengths);
        exercise_folded_pose(ui, ex3, report);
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
