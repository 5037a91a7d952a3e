//! The seeded exercise: is the straight motion between two configurations drawn from the seed
//! collision-free? Checked with the core's motion check in the world shown.

use std::f64::consts::PI;

use egui::{RichText, Ui};
use rbot_core::angles::wrap_to_pi;
use rbot_core::planning::sampling::Point;

use super::{SamplingPlanners, Space, World};
use crate::exercise::Feedback;
use crate::format;
use crate::space::SplitMix64;
use crate::url_state::format_number;

/// The exercise of a seed: is the straight motion from `a` to `b` free?
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExerciseEdge {
    /// One end (metres, or radians on the arm).
    pub a: Point,
    /// The other end.
    pub b: Point,
}

impl ExerciseEdge {
    /// The edge drawn from `seed` in `space` (both ends free when a few draws find such ends).
    pub fn from_seed(seed: u64, space: &Space, world: World) -> Self {
        let mut rng = SplitMix64::new(seed);
        let mut edge = Self {
            a: (0.0, 0.0),
            b: (0.0, 0.0),
        };
        for _ in 0..64 {
            let a = space.sample((rng.unit(), rng.unit()));
            let angle = rng.range(-PI, PI);
            let len = match world {
                World::Plane => rng.range(2.0, 4.0),
                World::Arm => rng.range(0.6, 1.4),
            };
            let target = (a.0 + len * angle.cos(), a.1 + len * angle.sin());
            let b = match world {
                World::Plane => (target.0.clamp(0.0, 10.0), target.1.clamp(0.0, 10.0)),
                World::Arm => space.steer(a, (wrap_to_pi(target.0), wrap_to_pi(target.1)), len),
            };
            edge = Self { a, b };
            if space.is_free(a) && space.is_free(b) {
                break;
            }
        }
        edge
    }
}

impl SamplingPlanners {
    /// The exercise edge of the current seed.
    pub fn exercise_edge(&self) -> ExerciseEdge {
        ExerciseEdge::from_seed(self.seed.get(), &self.space(), self.world)
    }

    pub(super) fn exercise_ui(&mut self, ui: &mut Ui) {
        let space = self.space();
        let edge = ExerciseEdge::from_seed(self.seed.get(), &space, self.world);
        let answer = space.motion_is_free(edge.a, edge.b);
        let pt = |p: Point| match self.world {
            World::Plane => format!("({}, {})", format_number(p.0, 2), format_number(p.1, 2)),
            World::Arm => format!("({}, {})", format::degrees(p.0), format::degrees(p.1)),
        };
        ui.group(|ui| {
            ui.set_width(ui.available_width());
            ui.label(RichText::new("Exercise").strong());
            ui.label(format!(
                "A planner wants to add the magenta edge from A = {} to B = {}. Is this straight \
                 motion collision-free? {}",
                pt(edge.a),
                pt(edge.b),
                match self.world {
                    World::Plane => "Look at the obstacles it passes.",
                    World::Arm =>
                        "On the torus it takes the shorter way round each joint; look at the \
                         C-obstacles it crosses.",
                }
            ));
            let mut said = None;
            ui.horizontal_wrapped(|ui| {
                if ui.button("Collision-free").clicked() {
                    said = Some(true);
                }
                if ui.button("Blocked").clicked() {
                    said = Some(false);
                }
                if self.seed.new_exercise_button(ui, "New exercise", "") {
                    self.exercise = None;
                }
            });
            if let Some(said) = said {
                self.exercise = Some(if said == answer {
                    Feedback::Correct(
                        if answer {
                            "The collision checker finds no obstacle along the edge."
                        } else {
                            "The edge runs into an obstacle, so the planner would drop it."
                        }
                        .to_owned(),
                    )
                } else {
                    Feedback::Incorrect(
                        "Follow the edge from A to B (zoom in where it passes close to an \
                         obstacle)."
                            .to_owned(),
                    )
                });
            }
            crate::exercise::feedback_ui(ui, self.exercise.as_ref());
        });
    }
}
