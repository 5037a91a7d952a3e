//! Lesson `paden_kahan`: the three Paden–Kahan subproblems, drawn in 3D and solved by
//! [`rbot_core::ik`], then chained into the closed-form inverse kinematics of the elbow manipulator
//! one step at a time (course notes §4.7.1, Example 3).
//!
//! For each subproblem the student drags the points `p` and `q` in the view (or types them), turns
//! the axes, and for subproblem 3 sets the distance `δ`; the view shows the axes, the projections
//! onto the plane ⊥ ω, the circles, where they meet and the rotated points, and the panel lists the
//! solutions (none with the reason, one, two, or infinitely many). The elbow section takes a target
//! pose (position and roll, pitch, yaw) and walks through the four steps — subproblem 3 for joint 3,
//! subproblem 2 for joints 1–2, subproblem 2 for joints 4–5, subproblem 1 for joint 6 — for any of
//! the (up to eight) solutions, ending with the forward-kinematics residual; an unreachable target
//! stops at the step that fails, with its reason.
//!
//! URL parameters (defaults are left out):
//! - `sub=1|2|3|elbow` what is shown (default 1);
//! - `p=x,y,z` and `q=x,y,z` the points of the subproblem shown (m, each coordinate within ±2;
//!   `sub=1|2|3` only);
//! - `w=x,y,z` the axis direction of subproblems 1 and 3, `w1=x,y,z` and `w2=x,y,z` the two axes of
//!   subproblem 2 (each component within ±1, normalised by the solver; a zero vector is kept and
//!   explained). Every axis passes through the origin `r = 0`;
//! - `delta=` the distance `δ` of subproblem 3 (m, 0 to 4);
//! - `target=x,y,z` the elbow manipulator's target position (m, each within ±1.5) and `rpy=r,p,y` its
//!   roll, pitch and yaw (degrees, each within ±180; `R = R_z(yaw) R_y(pitch) R_x(roll)`); `step=1…4`
//!   the step of the walk-through (at most the failing step of an unreachable target) and
//!   `branch=1…N` the solution followed (N solutions of that target) — `sub=elbow` only;
//! - `seed=` the exercise instance (whole number 0 to 10⁹), `cam=` the 3D camera (only when moved).
//!
//! A parameter that does not belong to the `sub` shown is reported, not silently dropped.
//!
//! The folder:
//! - `mod.rs`: the constants, the lesson's state and its [`Lesson`] implementation (layout only);
//! - `model.rs`: the modes, the subproblems' inputs and what is solved from them (the three
//!   subproblems, the elbow manipulator's walk-through, why a subproblem has no solution);
//! - `state.rs`: the URL state (`to_query` / `apply_query`, the parameters that belong to one mode);
//! - `panel.rs`: the side panel (the mode picker, the subproblems' controls and values);
//! - `values.rs`: the values and notices of each subproblem, shared by the panel and the walk-through;
//! - `elbow.rs`: the elbow manipulator's section (the target, the solutions, the step-by-step walk);
//! - `scene.rs`: the 3D view (cameras, the subproblem and elbow scenes, dragging `p` and `q`);
//! - `construction.rs`: the geometry of each subproblem drawn in the view (axes, circles, arcs);
//! - `exercise.rs`: the seeded exercises ([`PkExercise`]);
//! - `tests.rs`: the unit tests.

use std::ops::RangeInclusive;

use egui::{Ui, Vec2 as EVec2};
use rbot_core::robot::{Robot, presets};
use rbot_scene::view3d::OrbitCamera;

use crate::exercise::{ExerciseSeed, ExerciseState};
use crate::layout::{self, SidePanel};
use crate::space::{self, SEED_KEY};
use crate::url_state::{ParamIssue, Query};
use crate::{Chapter, Lesson};

mod construction;
mod elbow;
mod exercise;
mod model;
mod panel;
mod scene;
mod state;
mod values;

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests;

pub use exercise::PkExercise;
pub use model::{Mode, SubproblemInput, reason_text, step_of_joint, target_pose};
pub use scene::{elbow_camera, subproblem_camera};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "paden_kahan";

/// Largest absolute coordinate of the points `p` and `q` (m).
pub const POINT_LIMIT: f64 = 2.0;
/// Largest absolute component of an axis direction (it is normalised by the solver).
pub const AXIS_LIMIT: f64 = 1.0;
/// Allowed distances `δ` of subproblem 3 (m).
pub const DELTA_RANGE: RangeInclusive<f64> = 0.0..=4.0;
/// Largest absolute coordinate of the elbow manipulator's target position (m).
pub const TARGET_LIMIT: f64 = 1.5;
/// Largest absolute roll, pitch or yaw of the target (degrees).
pub const ANGLE_LIMIT_DEG: f64 = 180.0;
/// The number of steps of the elbow manipulator's solution.
pub const STEPS: usize = 4;
/// How far (degrees, modulo 360°) a typed angle may be from the exercise's answer.
pub const ANSWER_TOLERANCE_DEG: f64 = 0.5;

/// The equations of the four steps, in the notes' order (the same text as
/// [`rbot_core::ik::ElbowStep::equation`], so that a step that fails can show it too).
pub const STEP_EQUATIONS: [&str; STEPS] = [
    "‖e^[ξ₃]θ₃ c₅ − c₀‖ = ‖g c₅ − c₀‖",
    "e^[ξ₁]θ₁ e^[ξ₂]θ₂ (e^[ξ₃]θ₃ c₅) = g c₅",
    "e^[ξ₄]θ₄ e^[ξ₅]θ₅ p₆ = (e^[ξ₁]θ₁ e^[ξ₂]θ₂ e^[ξ₃]θ₃)⁻¹ g p₆",
    "e^[ξ₆]θ₆ p = (e^[ξ₁]θ₁ ⋯ e^[ξ₅]θ₅)⁻¹ g p",
];

/// The joints each step solves (1-based), in the notes' order.
pub const STEP_JOINTS: [&[usize]; STEPS] = [&[3], &[1, 2], &[4, 5], &[6]];

/// The default target of the elbow section: position (m).
pub const DEFAULT_TARGET: [f64; 3] = [0.3, 0.6, 0.7];
/// The default target of the elbow section: roll, pitch, yaw (degrees).
pub const DEFAULT_RPY_DEG: [f64; 3] = [0.0, -30.0, 20.0];
/// A target out of the elbow manipulator's reach (the wrist centre would be 2 m from the shoulder).
pub const UNREACHABLE_TARGET: [f64; 3] = [1.5, 1.5, 1.0];

const DEFAULT_SEED: u64 = 1;

/// The lesson's state.
#[derive(Clone, Debug)]
pub struct PadenKahan {
    mode: Mode,
    inputs: [SubproblemInput; 3],
    target: [f64; 3],
    rpy_deg: [f64; 3],
    /// The step of the walk-through, 1 … [`STEPS`].
    step: usize,
    /// The solution followed, 0-based.
    branch: usize,
    robot: Robot,
    camera: Option<OrbitCamera>,
    seed: ExerciseSeed,
    exercise: ExerciseState,
}

impl Default for PadenKahan {
    fn default() -> Self {
        Self {
            mode: Mode::One,
            inputs: [1, 2, 3].map(SubproblemInput::default_for),
            target: DEFAULT_TARGET,
            rpy_deg: DEFAULT_RPY_DEG,
            step: 1,
            branch: 0,
            robot: presets::elbow(),
            camera: None,
            seed: ExerciseSeed::new(DEFAULT_SEED),
            exercise: ExerciseState::default(),
        }
    }
}

impl Lesson for PadenKahan {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Paden–Kahan subproblems"
    }

    fn chapter(&self) -> Chapter {
        Chapter::ManipulatorKinematics
    }

    fn summary(&self) -> &'static str {
        "Rotate a point about one axis, about two, or to a given distance: drag p and q in 3D, see the \
         circles meet (or not), then solve the elbow manipulator with these three pieces, step by step."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "pk",
            &SidePanel::within(480.0, 360.0..=620.0),
            |l, ui| l.side_ui(ui, None),
            |l, ui, ()| {
                let avail = ui.available_size();
                if l.mode == Mode::Elbow {
                    // The walk-through under the view, so that a step and its drawing are seen together.
                    l.scene_ui(ui, EVec2::new(avail.x, (avail.y * 0.56).max(260.0)));
                    ui.separator();
                    egui::ScrollArea::vertical()
                        .id_salt("pk_walk_scroll")
                        .show(ui, |ui| l.walk_section_ui(ui));
                } else {
                    l.scene_ui(ui, avail - EVec2::new(0.0, 44.0));
                }
            },
            |l, ui| {
                let width = ui.available_width();
                l.side_ui(ui, Some(width));
            },
        );
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &[
            "sub",
            "p",
            "q",
            "w",
            "w1",
            "w2",
            "delta",
            "target",
            "rpy",
            "step",
            "branch",
            SEED_KEY,
            space::CAMERA_KEY,
        ]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        self.query_pairs()
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.read_query(query)
    }
}
