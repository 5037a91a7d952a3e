//! The exercise of `manipulability_3d`: from a seeded regular UR5 pose, change one joint so that
//! the Jacobian loses rank ([`SingularPoseExercise`]), with its check, hints and panel section.

use egui::Ui;
use nalgebra::DVector;
use rbot_core::manipulability::{JacobianFrame, spatial_report};
use rbot_core::robot::presets::Preset;

use super::model::deg_to_rad;
use super::{DEFAULT_UR5_DEG, EXERCISE_ISOTROPY, Manipulability3d, NEAR_SINGULAR_ISOTROPY};
use crate::exercise::{ExerciseState, Feedback, state_exercise_ui};
use crate::format;
use crate::space::SplitMix64;
use crate::url_state::format_number;

/// A joint counts as changed in the exercise when it moved more than this, degrees.
const CHANGED_DEG: f64 = 0.05;

/// The exercise: from a seeded regular UR5 pose, change exactly one joint so that the Jacobian
/// loses rank. Every singular pose that differs from the start in one joint is accepted (the elbow,
/// the wrist and the shoulder singularities alike).
#[derive(Clone, Debug, PartialEq)]
pub struct SingularPoseExercise {
    /// The start pose, degrees (multiples of 15°, regular: isotropy above
    /// [`NEAR_SINGULAR_ISOTROPY`]).
    pub start_deg: [f64; 6],
}

impl SingularPoseExercise {
    /// The instance of `seed`.
    pub fn new(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let ur5 = Preset::Ur5.robot();
        for _ in 0..64 {
            let mut pick = |lo: i64, hi: i64| 15.0 * rng.int(lo, hi) as f64;
            let signed = |rng: &mut SplitMix64| {
                let sign = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
                sign * 15.0 * rng.int(2, 10) as f64
            };
            let t1 = pick(-12, 12);
            let t2 = pick(-10, -2);
            let t4 = pick(-12, 0);
            let t6 = pick(-12, 12);
            let t3 = signed(&mut rng);
            let t5 = signed(&mut rng);
            let start_deg = [t1, t2, t3, t4, t5, t6];
            let theta = deg_to_rad(&start_deg);
            if spatial_report(&ur5, &theta, JacobianFrame::Space)
                .is_ok_and(|r| r.isotropy() > NEAR_SINGULAR_ISOTROPY)
            {
                return Self { start_deg };
            }
        }
        Self {
            start_deg: DEFAULT_UR5_DEG,
        }
    }

    /// The start pose, radians.
    pub fn start(&self) -> DVector<f64> {
        deg_to_rad(&self.start_deg)
    }

    /// The question, in words.
    pub fn prompt(&self) -> String {
        let angles: Vec<String> = self
            .start_deg
            .iter()
            .map(|d| format_number(*d, 1))
            .collect();
        format!(
            "The UR5 at θ = ({})° is regular (press Set up). Change exactly one joint so that J loses \
             rank, then press Check 1. Type exact values into the number box beside a slider.",
            angles.join(", ")
        )
    }

    /// Checks the lesson's robot and pose.
    pub fn check(&self, preset: Option<Preset>, theta: &DVector<f64>) -> Feedback {
        if preset != Some(Preset::Ur5) || theta.len() != 6 {
            return Feedback::Incorrect(
                "The exercise is about the UR5: press Set up to put it in the start pose."
                    .to_owned(),
            );
        }
        let changed: Vec<usize> = (0..6)
            .filter(|&i| (theta[i].to_degrees() - self.start_deg[i]).abs() > CHANGED_DEG)
            .collect();
        let Ok(report) = spatial_report(&Preset::Ur5.robot(), theta, JacobianFrame::Space) else {
            return Feedback::Invalid("These joint values cannot be analysed.".to_owned());
        };
        let singular = report.is_singular() || report.isotropy() <= EXERCISE_ISOTROPY;
        match changed.as_slice() {
            [] => Feedback::Incorrect(
                "Nothing has changed yet: move one joint away from the start pose.".to_owned(),
            ),
            [k] if singular => Feedback::Correct(format!(
                "{} Here rank J = {} and κ = {}.",
                why_singular(*k),
                report.rank(),
                format::number(report.condition_number(), 3)
            )),
            [k] => Feedback::Incorrect(format!(
                "κ = {}: still regular. {}",
                format::number(report.condition_number(), 3),
                hint_for_joint(*k)
            )),
            many => {
                let names: Vec<String> = many.iter().map(|i| format!("θ{}", i + 1)).collect();
                Feedback::Incorrect(format!(
                    "You changed {}; change only one joint (Set up starts again).",
                    names.join(", ")
                ))
            }
        }
    }
}

/// Why changing joint `k` (0-based) of the UR5 made it singular.
fn why_singular(k: usize) -> &'static str {
    match k {
        2 => {
            "Elbow singularity: with θ₃ at 0° or 180° the forearm lies on the line of the upper arm, \
             axes 2, 3 and 4 are parallel and in one plane, and the wrist cannot move along the arm."
        }
        4 => {
            "Wrist singularity: with θ₅ at 0° or 180° axis 6 is parallel to axis 4, and four parallel \
             axes give only three independent twists."
        }
        1 | 3 => {
            "Shoulder singularity: the wrist centre is now in the plane through axis 1 parallel to \
             axis 2, where nothing can push it along axis 2."
        }
        _ => "J has lost rank.",
    }
}

/// A hint after changing joint `k` (0-based) of the UR5 without reaching a singularity.
fn hint_for_joint(k: usize) -> &'static str {
    match k {
        0 | 5 => {
            "Joints 1 and 6 turn everything after them without changing how the other axes sit \
             relative to each other, so neither can make J singular. Try another joint."
        }
        2 => "Which value of θ₃ puts the forearm in line with the upper arm?",
        4 => "Which value of θ₅ makes axis 6 parallel to axis 4?",
        _ => {
            "This joint can only reach the shoulder singularity, at angles that are not round numbers: \
             watch w while you move it and home in where it passes 0."
        }
    }
}

impl Manipulability3d {
    /// The exercise instance shown.
    pub fn exercise(&self) -> SingularPoseExercise {
        SingularPoseExercise::new(self.seed.get())
    }

    pub(super) fn exercise_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            if self.seed.heading_row(
                ui,
                "Exercise",
                "New exercise",
                "Another start pose (the seed is in the link)",
            ) {
                self.exercise = ExerciseState::default();
            }
            if ui
                .button("Set up")
                .on_hover_text("Put the UR5 in the exercise's start pose")
                .clicked()
            {
                let start = self.exercise().start_deg;
                self.jump_ur5(&start);
                self.exercise = ExerciseState::default();
            }
        });
        let inst = self.exercise();
        let preset = self.preset();
        let theta = self.theta.clone();
        state_exercise_ui(ui, "1", &inst.prompt(), &mut self.exercise, || {
            inst.check(preset, &theta)
        });
    }
}
