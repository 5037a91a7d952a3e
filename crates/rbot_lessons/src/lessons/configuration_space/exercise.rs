//! The seeded exercise: is the configuration drawn from the seed in collision? Checked with the
//! core's collision test of the arm against the obstacles shown.

use egui::{RichText, Ui};

use super::ConfigurationSpace;
use crate::exercise::Feedback;
use crate::space::SplitMix64;
use crate::url_state::format_number;

/// The exercise instance of a seed: a configuration in degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExerciseInstance {
    /// `θ1` in degrees (a whole number).
    pub theta1_deg: f64,
    /// `θ2` in degrees (a whole number).
    pub theta2_deg: f64,
}

impl ExerciseInstance {
    /// The instance drawn from `seed`.
    pub fn from_seed(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        #[expect(clippy::cast_precision_loss, reason = "small whole numbers")]
        let (a, b) = (rng.int(-179, 180) as f64, rng.int(-179, 180) as f64);
        Self {
            theta1_deg: a,
            theta2_deg: b,
        }
    }
}

impl ConfigurationSpace {
    /// The exercise instance of the current seed.
    pub fn exercise_instance(&self) -> ExerciseInstance {
        ExerciseInstance::from_seed(self.seed.get())
    }

    pub(super) fn exercise_ui(&mut self, ui: &mut Ui) {
        let inst = self.exercise_instance();
        let answer = {
            let Ok(space) = self.space() else { return };
            space.collides(inst.theta1_deg.to_radians(), inst.theta2_deg.to_radians())
        };
        ui.group(|ui| {
            ui.set_width(ui.available_width());
            ui.label(RichText::new("Exercise").strong());
            ui.label(format!(
                "With the obstacles shown, is the configuration θ1 = {}°, θ2 = {}° in collision? \
                 Read it off the C-space (θ1 across, θ2 up) before posing the arm.",
                format_number(inst.theta1_deg, 0),
                format_number(inst.theta2_deg, 0)
            ));
            let mut said = None;
            ui.horizontal_wrapped(|ui| {
                if ui.button("In collision").clicked() {
                    said = Some(true);
                }
                if ui.button("Free").clicked() {
                    said = Some(false);
                }
                if self.seed.new_exercise_button(ui, "New exercise", "") {
                    self.exercise = None;
                }
            });
            if let Some(said) = said {
                let how = if answer {
                    "a link of the arm touches an obstacle there, so the point is inside a \
                     C-obstacle"
                } else {
                    "neither link touches an obstacle, so the point is in free C-space"
                };
                self.exercise = Some(if said == answer {
                    Feedback::Correct(format!("Yes: {how}."))
                } else {
                    Feedback::Incorrect(
                        "Find the point in the C-space picture (hover there to see the arm), or \
                         set the sliders to it and look at the links."
                            .to_owned(),
                    )
                });
            }
            crate::exercise::feedback_ui(ui, self.exercise.as_ref());
        });
    }
}
