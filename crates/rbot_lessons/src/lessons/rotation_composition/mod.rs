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
//!
//! The folder: `model.rs` the step list and what it composes to (factor order, products, the frame
//! shown while playing); `state.rs` the URL state (`steps=` tokens, `at=`, flags, camera, seed);
//! `panel.rs` the side panel (step editor, examples, scrubber, the product with live matrices, the
//! reversed order, the erratum); `scene.rs` the 3D view (frames, body, the step's axis and arc);
//! `exercise.rs` the two seeded exercises (build a rotation, pick the product) and their checks;
//! `tests.rs` the unit tests.

use std::ops::RangeInclusive;

use egui::{Ui, Vec2 as EVec2};
use rbot_core::rotation::{ElementaryRotation, compose_steps};
use rbot_scene::view3d::OrbitCamera;

use crate::exercise::{ExerciseSeed, ExerciseState};
use crate::layout::{self, SidePanel};
use crate::playback::Playback;
use crate::space::{self, SEED_KEY};
use crate::url_state::{ParamIssue, Query};
use crate::{Chapter, Lesson};

mod exercise;
mod model;
mod panel;
mod scene;
mod state;
#[cfg(test)]
mod tests;

pub use exercise::{ProductChoice, describe_steps, product_choices, random_task};
pub use model::{
    angle_between, as_current_axes, as_fixed_axes, factor_order, frames_swapped,
    product_expression, reversed, step_symbol,
};
pub use state::{parse_step_token, parse_steps, step_token};

use model::default_steps;

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "rotation_composition";
/// Most steps in a sequence (UI and URL).
pub const MAX_STEPS: usize = 6;
/// Allowed step angles in degrees (sliders and URL).
pub const STEP_ANGLE_RANGE_DEG: RangeInclusive<f64> = -180.0..=180.0;
/// How long Play takes to apply one step, seconds.
pub const SECONDS_PER_STEP: f64 = 1.2;
/// Two rotations count as equal when the angle of `R₁ᵀR₂` (from
/// [`so3::log`](rbot_core::so3::log)) is below this (rad, about 0.06°).
pub const SAME_ROTATION_TOLERANCE: f64 = 1e-3;

/// The lesson state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct RotationComposition {
    steps: Vec<ElementaryRotation>,
    /// How many steps are applied in the view (`0..=steps.len()`), and while playing how far the
    /// next one has turned ([`Playback::phase`]).
    playback: Playback,
    show_reverse: bool,
    show_goal: bool,
    camera: Option<OrbitCamera>,
    seed: ExerciseSeed,
    build: ExerciseState,
    product: ExerciseState,
    product_choice: Option<usize>,
}

impl Default for RotationComposition {
    fn default() -> Self {
        let steps = default_steps();
        Self {
            playback: Playback::new(steps.len(), 1.0 / SECONDS_PER_STEP),
            steps,
            show_reverse: false,
            show_goal: false,
            camera: None,
            seed: ExerciseSeed::new(1),
            build: ExerciseState::default(),
            product: ExerciseState::default(),
            product_choice: None,
        }
    }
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
        self.playback.clamp(self.steps.len());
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
        self.playback.advance(dt_secs, self.steps.len(), 1)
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
        self.query_pairs()
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.read_query(query)
    }
}
