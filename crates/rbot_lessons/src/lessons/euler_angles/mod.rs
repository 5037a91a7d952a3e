//! Lesson `euler_angles`: three angles in any of the twelve intrinsic Euler orders, the matrix they
//! give and its other readings (ZYZ, ZYX, YZX, axis–angle, quaternion ±q), a gimbal in 3D and the
//! distance to gimbal lock (chapter 3, homework 10 and 11; errata (3.5.3), (3.5.9a), (3.5.10b,c) and
//! "after HW 11").
//!
//! All decompositions come from [`rbot_core::rotation`] and [`rbot_core::so3`].
//!
//! URL parameters: `order=` one of the twelve orders (`zyz`, `zxz`, …, `zyx`, `yzx`, `xyz`, …;
//! default `zyz`); `angles=` the three angles in degrees, each in [−180, 180] (default `30,45,60`);
//! `cam=` the 3D camera (only when moved); `seed=` the exercise instance.
//!
//! The folder: `model.rs` the angles and the rotation they give (order switch, set from a matrix,
//! gimbal lock) and their texts; `state.rs` the URL state (`order=`, `angles=`, camera, seed);
//! `panel.rs` the side panel (order and sliders, distance to gimbal lock and the family, the other
//! readings, the errata checked live); `scene.rs` the 3D view (gimbal rings, the body dragged to
//! turn it); `exercise.rs` the seeded exercise (read Euler angles off a matrix) and its check;
//! `tests.rs` the unit tests.

use std::f64::consts::PI;
use std::ops::RangeInclusive;

use egui::{Ui, Vec2 as EVec2};
use rbot_core::rotation::EulerOrder;
use rbot_scene::view3d::OrbitCamera;

use crate::exercise::{ExerciseSeed, ExerciseState};
use crate::layout::{self, SidePanel};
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

pub use exercise::{EulerTask, check_euler_answer, euler_task};
pub use model::{deg_text, lock_text, triple_text};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "euler_angles";
/// Allowed angles in degrees (sliders and URL).
pub const ANGLE_RANGE_DEG: RangeInclusive<f64> = -180.0..=180.0;
/// An exercise answer is right when its matrix is within this angle of the given one (rad, 0.5°:
/// the matrix is shown with 3 decimals).
pub const ANSWER_TOLERANCE: f64 = 0.5 * PI / 180.0;
/// Closer than this to gimbal lock (degrees) the lesson warns that the angles become ill-determined.
pub const NEAR_LOCK_DEG: f64 = 10.0;

/// The lesson state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct EulerAngles {
    order: EulerOrder,
    /// The three angles of `order`, radians.
    angles: [f64; 3],
    camera: Option<OrbitCamera>,
    seed: ExerciseSeed,
    answer: [String; 3],
    exercise: ExerciseState,
}

impl Default for EulerAngles {
    fn default() -> Self {
        Self {
            order: EulerOrder::Zyz,
            angles: [30f64.to_radians(), 45f64.to_radians(), 60f64.to_radians()],
            camera: None,
            seed: ExerciseSeed::new(1),
            answer: Default::default(),
            exercise: ExerciseState::default(),
        }
    }
}

impl Lesson for EulerAngles {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Euler angles and gimbal lock"
    }

    fn chapter(&self) -> Chapter {
        Chapter::RigidBodyMotion
    }

    fn summary(&self) -> &'static str {
        "Turn a body with three Euler angles in any of the twelve orders, read the same rotation as \
         ZYZ, ZYX, YZX, axis–angle and ±q, and see what is lost at gimbal lock."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "ea",
            &SidePanel::at_least(350.0, 300.0),
            Self::side_ui,
            |l, ui, ()| {
                let avail = ui.available_size();
                let h = (avail.y * 0.56).max(260.0);
                l.scene_ui(ui, EVec2::new(avail.x, h));
                egui::ScrollArea::vertical()
                    .id_salt("ea_central_scroll")
                    .show(ui, |ui| l.readings_ui(ui));
            },
            |l, ui| {
                Self::intro_ui(ui);
                let width = ui.available_width();
                l.scene_ui(ui, EVec2::new(width, (0.8 * width).clamp(240.0, 420.0)));
                l.controls_ui(ui);
                ui.separator();
                l.lock_ui(ui);
                ui.separator();
                l.readings_ui(ui);
                ui.separator();
                l.exercise_ui(ui);
                l.errata_ui(ui);
            },
        );
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &["order", "angles", space::CAMERA_KEY, SEED_KEY]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        self.query_pairs()
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.read_query(query)
    }
}
