//! The two seeded exercises: the angle of a rotation read from its trace (typed, every angle of
//! the same rotation accepted), and a target rotation to build with the axis and angle controls;
//! the instance drawn from the seed, the checks, their UI.

use egui::Ui;
use nalgebra::{Matrix3, Vector3};
use rbot_core::angles::wrap_to_pi;
use rbot_core::so3;

use super::{ANGLE_TOLERANCE_DEG, TARGET_TOLERANCE};
use crate::exercise::{Feedback, numeric_exercise_ui, state_exercise_ui};
use crate::format;
use crate::space::{SplitMix64, matrix_grid};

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

impl super::Rodrigues {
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

    pub(super) fn exercises_ui(&mut self, ui: &mut Ui) {
        if self.seed.heading_ui(
            ui,
            "Exercises",
            "New exercise",
            "Draw another random instance (the seed is in the link)",
        ) {
            self.exercises = Default::default();
        }
        let instance = self.exercise();
        let verdict = self.check_target();
        let [ex1, ex2] = &mut self.exercises;
        rotation_box(
            ui,
            "Exercise 1 uses this rotation:",
            "rd_ex1_r",
            &instance.angle_rotation,
        );
        numeric_exercise_ui(
            ui,
            "1",
            "By how many degrees does the R above rotate? Give θ ∈ [0°, 180°], as the logarithm would.",
            "θ in degrees",
            ex1,
            |answer| check_angle_answer(&instance, answer),
        );
        rotation_box(
            ui,
            "Exercise 2 asks for this rotation:",
            "rd_ex2_r",
            &instance.target,
        );
        state_exercise_ui(
            ui,
            "2",
            "Set the axis and θ above so that R equals this matrix, then press Check. Every axis–angle \
             pair that gives it counts.",
            ex2,
            || verdict,
        );
    }
}

/// A full-width box with `text` above the rotation `m` an exercise is about.
fn rotation_box(ui: &mut Ui, text: &str, id: &str, m: &Matrix3<f64>) {
    ui.group(|ui| {
        ui.set_width(ui.available_width());
        ui.label(text);
        matrix_grid(ui, id, m, 3);
    });
}
