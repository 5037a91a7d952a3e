//! Lesson `rigid_body_velocity`: a body moves with a constant twist (set in the body frame or in the
//! space frame) from a start pose `T0`; the lesson shows the spatial twist `V_s = Ad_T V_b` next to
//! the body twist `V_b`, the 6 × 6 adjoint `Ad_T = [[R, 0], [[p]R, R]]` (twists in `[ω; v]` order),
//! the angular velocities `[ω_s] = dR/dt Rᵀ` and `[ω_b] = Rᵀ dR/dt` recovered from finite differences
//! of `T(t)`, and the velocity `ṗ = ω_s × p + v_s` of a point the student picks on the body
//! (homework 12 and 13 of the notes; errata (3.7.11)–(3.7.13)).
//!
//! URL parameters (defaults are left out):
//! - `frame=body|space` which twist is held constant, `w=x,y,z` its angular part (rad/s, each within
//!   ±2), `v=x,y,z` its linear part (m/s, each within ±2);
//! - `axis=x,y,z` (each within ±10) and `angle=` (degrees, −360 to 360) the rotation of `T0`,
//!   `p0=x,y,z` its translation (m, each within ±3);
//! - `t=` the time in seconds (0 to 8), `pt=x,y,z` the picked point in body coordinates (m, ±3);
//! - `seed=` the exercise instance (whole number 0 to 10⁹), `cam=` the 3D camera (only when moved).
//!
//! Playing is not written to the URL: a link opens paused at its time `t`.
//!
//! The folder:
//! - `model.rs` — the motion `T(t)`, the twists in both frames, the adjoint, the finite differences
//!   and the picked point's velocity (`rbot_core::velocity`), and the presets;
//! - `state.rs` — the URL state;
//! - `panel.rs` — the side panel: the twist, start pose and point controls, the animation, the
//!   twists and the adjoint, the point's velocity, the finite-difference checks and the errata;
//! - `scene.rs` — the 3D view: the body at `t = 0` and at `t`, the point's path, velocity and
//!   handle, `ω`;
//! - `exercise.rs` — the seeded exercises: `V_s` from `V_b`, the speed of a body point;
//! - `tests.rs` — the unit tests.

mod exercise;
mod model;
mod panel;
mod scene;
mod state;
#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests;

pub use exercise::{Instance, check_speed_answer, check_twist_answer};
pub use model::{PoseError, Report, TwistFrame};

use std::ops::RangeInclusive;

use egui::{Ui, Vec2 as EVec2};
use nalgebra::{Vector3, Vector6};
use rbot_core::se3;
use rbot_scene::glam::Vec3;
use rbot_scene::view3d::{OrbitCamera, PickId};

use crate::exercise::{ExerciseSeed, ExerciseState};
use crate::layout::{self, SidePanel};
use crate::lessons::screws_and_twists::narrow_view_size;
use crate::playback::{AtEnd, Clock};
use crate::space::SEED_KEY;
use crate::url_state::{ParamIssue, Query};
use crate::{Chapter, Lesson};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "rigid_body_velocity";

/// Largest absolute component of the twist sliders (rad/s and m/s).
pub const TWIST_LIMIT: f64 = 2.0;
/// Largest absolute component of the rotation axis of `T0`.
pub const AXIS_LIMIT: f64 = 10.0;
/// Allowed rotation angles of `T0`, degrees.
pub const ANGLE_RANGE_DEG: RangeInclusive<f64> = -360.0..=360.0;
/// Largest absolute coordinate of the translation of `T0` and of the picked point (m).
pub const POSITION_LIMIT: f64 = 3.0;
/// The time range of the motion (s).
pub const TIME_RANGE: RangeInclusive<f64> = 0.0..=8.0;
/// Step of the central finite differences of `T(t)` (s).
pub const FD_STEP: f64 = 1e-5;
/// Tolerance on each typed component of an exercise answer.
pub const ANSWER_TOL: f64 = 0.01;
/// Tolerance of the live errata checks: above rounding (≈1e-15).
const ERRATA_TOL: f64 = 1e-9;
/// The handle of the picked point in the 3D view.
const POINT_HANDLE: PickId = PickId(1);
/// Half extents of the drawn body (m); the default picked point is a corner.
const BODY_HALF: [f64; 3] = [0.3, 0.2, 0.1];
/// Samples of the drawn trajectory of the point.
const PATH_SAMPLES: usize = 160;
/// The seed of a first visit.
const DEFAULT_SEED: u64 = 1;

fn home_camera() -> OrbitCamera {
    OrbitCamera::new(
        Vec3::new(0.6, 0.2, 0.5),
        4.2,
        40_f32.to_radians(),
        28_f32.to_radians(),
    )
}

/// The lesson state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct RigidBodyVelocity {
    frame: TwistFrame,
    omega: [f64; 3],
    vel: [f64; 3],
    axis: [f64; 3],
    angle_deg: f64,
    p0: [f64; 3],
    clock: Clock,
    point: [f64; 3],
    camera: OrbitCamera,
    seed: ExerciseSeed,
    ex_twist: ExerciseState,
    ex_speed: ExerciseState,
}

impl Default for RigidBodyVelocity {
    fn default() -> Self {
        let mut clock = Clock::new(TIME_RANGE, 1.0, AtEnd::Loop);
        clock.t = 2.0;
        Self {
            frame: TwistFrame::Body,
            omega: [0.0, 0.0, 0.6],
            vel: [0.4, 0.0, 0.1],
            axis: [1.0, 0.0, 0.0],
            angle_deg: 30.0,
            p0: [0.5, -0.5, 0.4],
            clock,
            point: BODY_HALF,
            camera: home_camera(),
            seed: ExerciseSeed::new(DEFAULT_SEED),
            ex_twist: ExerciseState::default(),
            ex_speed: ExerciseState::default(),
        }
    }
}

impl RigidBodyVelocity {
    /// Which twist is held constant.
    pub fn frame(&self) -> TwistFrame {
        self.frame
    }

    /// The twist on the sliders `[ω; v]` (of the frame in [`Self::frame`]).
    pub fn twist(&self) -> Vector6<f64> {
        se3::stack(&Vector3::from(self.omega), &Vector3::from(self.vel))
    }

    /// The time (s).
    pub fn time(&self) -> f64 {
        self.clock.t
    }

    /// `true` while the motion plays.
    pub fn is_playing(&self) -> bool {
        self.clock.is_playing()
    }

    /// The picked point in body coordinates.
    pub fn point(&self) -> Vector3<f64> {
        Vector3::from(self.point)
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed.get()
    }
}

impl Lesson for RigidBodyVelocity {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Rigid-body velocity: spatial and body twists"
    }

    fn chapter(&self) -> Chapter {
        Chapter::RigidBodyMotion
    }

    fn summary(&self) -> &'static str {
        "Move a body with a constant twist and compare V_s and V_b through the adjoint, check \
         dR/dt Rᵀ numerically, and pick a point to see its velocity."
    }

    fn ui(&mut self, ui: &mut Ui) {
        let report = self.report();
        layout::two_pane(
            ui,
            self,
            "rbv",
            &SidePanel::at_least(390.0, 320.0),
            |l, ui| {
                Self::intro_ui(ui);
                ui.separator();
                l.controls_ui(ui);
                if report.is_err() {
                    Self::pose_error_ui(ui);
                }
                ui.separator();
                l.animation_ui(ui);
                ui.separator();
                l.exercises_ui(ui);
                if let Ok(r) = &report {
                    Self::errata_ui(ui, r);
                }
            },
            |l, ui, ()| {
                let avail = ui.available_size();
                let view = EVec2::new(avail.x, (avail.y * 0.46).max(240.0));
                l.scene_ui(ui, report.as_ref().ok(), view);
                egui::ScrollArea::vertical()
                    .id_salt("rbv_values_scroll")
                    .show(ui, |ui| match &report {
                        Ok(r) => l.values_ui(ui, r, true),
                        Err(_) => Self::pose_error_ui(ui),
                    });
            },
            |l, ui| {
                Self::intro_ui(ui);
                l.controls_ui(ui);
                if report.is_err() {
                    Self::pose_error_ui(ui);
                }
                l.animation_ui(ui);
                l.scene_ui(ui, report.as_ref().ok(), narrow_view_size(ui));
                if let Ok(r) = &report {
                    l.values_ui(ui, r, false);
                }
                l.exercises_ui(ui);
                if let Ok(r) = &report {
                    Self::errata_ui(ui, r);
                }
            },
        );
    }

    fn step(&mut self, dt_secs: f64) -> bool {
        self.clock.advance(dt_secs)
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &[
            "frame", "w", "v", "axis", "angle", "p0", "t", "pt", SEED_KEY, "cam",
        ]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        self.query_pairs()
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        self.read_query(query)
    }
}
