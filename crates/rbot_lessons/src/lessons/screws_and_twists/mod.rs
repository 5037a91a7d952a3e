//! Lesson `screws_and_twists`: place a screw axis (point `q`, direction `s`, pitch `h` or `h = ∞`),
//! watch the screw motion `e^{[S]θ}` of a body, read the twist coordinates `S = [ω; v]`, the pitch,
//! the Plücker coordinates of the axis and the 4 × 4 transform; add a wrench `F = [m; f]` and see its
//! own axis and pitch and the reciprocal product `Fᵀ S` (homework 2 and 3 of the notes; erratum
//! (3.1.1b)).
//!
//! URL parameters (defaults are left out):
//! - `q=x,y,z` a point on the axis (m, each within ±5), `s=x,y,z` its direction (each within ±10; a
//!   zero vector is kept and explained, a non-unit one normalised);
//! - `h=` the finite pitch (m/rad, −2 to 2), `inf=0|1` the pitch is infinite (pure translation);
//! - `theta=` the rotation angle in degrees (−720 to 720, finite pitch), `d=` the translation distance
//!   in metres (−3 to 3, infinite pitch), `t=` the animation time as a fraction of the motion (0 to 1);
//! - `m=x,y,z` and `f=x,y,z` the wrench's moment (N·m) and force (N), each within ±10;
//! - `seed=` the exercise instance (whole number 0 to 10⁹), `cam=` the 3D camera (only when moved).
//!
//! Playing is not written to the URL: a link opens paused at its time `t`.
//!
//! The folder:
//! - `model.rs` — the screw, its axis and the transform at the current time (`rbot_core::screw`);
//! - `state.rs` — the URL state;
//! - `panel.rs` — the side panel: axis and pitch controls, the animation, the twist, axis and motion
//!   values, the wrench, the erratum;
//! - `scene.rs` — the 3D view: the axis, the helix, the body and the wrench;
//! - `exercise.rs` — the seeded exercises: the unit screw of an axis, the pitch of a twist;
//! - `tests.rs` — the unit tests.
//!
//! `rigid_body_velocity` uses from here (`pub(crate)`) the faint start-pose body and the narrow
//! view size.

mod exercise;
mod model;
mod panel;
mod scene;
mod state;
#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests;

pub use exercise::{Instance, check_pitch_answer, check_screw_answer, parse_pitch};
// What `rigid_body_velocity` shares.
pub(crate) use scene::{faint_body, narrow_view_size};

use std::ops::RangeInclusive;

use egui::{Ui, Vec2 as EVec2};
use nalgebra::{Matrix4, Vector3};
use rbot_core::screw::Wrench;
use rbot_core::se3;
use rbot_scene::glam::Vec3;
use rbot_scene::view3d::OrbitCamera;

use crate::exercise::{ExerciseSeed, ExerciseState};
use crate::layout::{self, SidePanel};
use crate::playback::{AtEnd, Clock};
use crate::space::SEED_KEY;
use crate::url_state::{ParamIssue, Query};
use crate::{Chapter, Lesson};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "screws_and_twists";

/// Largest absolute coordinate of the point `q` (m).
pub const POINT_LIMIT: f64 = 5.0;
/// Largest absolute component of the direction `s`.
pub const DIRECTION_LIMIT: f64 = 10.0;
/// Allowed finite pitches (m/rad).
pub const PITCH_RANGE: RangeInclusive<f64> = -2.0..=2.0;
/// Allowed rotation angles θ in degrees (finite pitch).
pub const THETA_RANGE_DEG: RangeInclusive<f64> = -720.0..=720.0;
/// Allowed translation distances (m, infinite pitch).
pub const DISTANCE_RANGE: RangeInclusive<f64> = -3.0..=3.0;
/// The animation time, as a fraction of the whole motion.
pub const TIME_RANGE: RangeInclusive<f64> = 0.0..=1.0;
/// Largest absolute component of the wrench's moment (N·m) and force (N).
pub const WRENCH_LIMIT: f64 = 10.0;
/// Seconds one play-through of the motion takes.
pub const ANIMATION_SECS: f64 = 4.0;
/// Tolerance on each typed component of an exercise answer.
pub const ANSWER_TOL: f64 = 0.01;
/// |Fᵀ S| below which the wrench and the screw are called reciprocal.
pub const RECIPROCAL_TOL: f64 = 1e-9;
/// Samples of the traced helix.
const HELIX_SAMPLES: usize = 160;
/// The seed of a first visit.
const DEFAULT_SEED: u64 = 1;

/// The home pose of the body frame `{b}`: no rotation, origin at (1.2, 0, 0.3) m.
pub fn body_home() -> Matrix4<f64> {
    se3::from_parts(&nalgebra::Matrix3::identity(), &Vector3::new(1.2, 0.0, 0.3))
}

fn home_camera() -> OrbitCamera {
    OrbitCamera::new(
        Vec3::new(0.3, 0.0, 0.6),
        6.5,
        35_f32.to_radians(),
        24_f32.to_radians(),
    )
}

/// The lesson state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct ScrewsAndTwists {
    q: [f64; 3],
    s: [f64; 3],
    h: f64,
    infinite: bool,
    theta_deg: f64,
    distance: f64,
    clock: Clock,
    moment: [f64; 3],
    force: [f64; 3],
    camera: OrbitCamera,
    seed: ExerciseSeed,
    ex_screw: ExerciseState,
    ex_pitch: ExerciseState,
}

impl Default for ScrewsAndTwists {
    fn default() -> Self {
        let mut clock = Clock::new(TIME_RANGE, ANIMATION_SECS, AtEnd::Loop);
        clock.t = 1.0;
        Self {
            q: [0.0, 0.0, 0.0],
            s: [0.0, 0.0, 1.0],
            h: 0.2,
            infinite: false,
            theta_deg: 270.0,
            distance: 1.5,
            clock,
            // A unit weight on the vertical line through (−1, 1, 0): m = p × f.
            moment: [-1.0, -1.0, 0.0],
            force: [0.0, 0.0, -1.0],
            camera: home_camera(),
            seed: ExerciseSeed::new(DEFAULT_SEED),
            ex_screw: ExerciseState::default(),
            ex_pitch: ExerciseState::default(),
        }
    }
}

impl ScrewsAndTwists {
    /// The point on the axis.
    pub fn q(&self) -> Vector3<f64> {
        Vector3::from(self.q)
    }

    /// The direction as entered.
    pub fn s(&self) -> Vector3<f64> {
        Vector3::from(self.s)
    }

    /// The finite pitch on the slider (m/rad).
    pub fn h(&self) -> f64 {
        self.h
    }

    /// `true` when the pitch is set to ∞.
    pub fn is_infinite(&self) -> bool {
        self.infinite
    }

    /// The animation time in `[0, 1]`.
    pub fn time(&self) -> f64 {
        self.clock.t
    }

    /// `true` while the animation plays.
    pub fn is_playing(&self) -> bool {
        self.clock.is_playing()
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed.get()
    }

    /// The wrench `F = [m; f]`.
    pub fn wrench(&self) -> Wrench {
        Wrench::new(Vector3::from(self.moment), Vector3::from(self.force))
    }
}

impl Lesson for ScrewsAndTwists {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Screws, twists and wrenches"
    }

    fn chapter(&self) -> Chapter {
        Chapter::RigidBodyMotion
    }

    fn summary(&self) -> &'static str {
        "Place a screw axis with a pitch, animate the screw motion e^{[S]θ} of a body, read S = [ω; v], \
         the pitch and the Plücker line, and test a wrench for reciprocity."
    }

    fn ui(&mut self, ui: &mut Ui) {
        let report = self.report();
        layout::two_pane(
            ui,
            self,
            "st",
            &SidePanel::at_least(400.0, 320.0),
            |l, ui| {
                l.side_ui(ui, report.as_ref().map_err(|e| *e));
                l.lower_ui(ui, report.as_ref().ok());
            },
            |l, ui, ()| {
                let avail = ui.available_size();
                let view = EVec2::new(avail.x, (avail.y * 0.55).max(260.0));
                l.scene_ui(ui, report.as_ref().ok(), view);
                egui::ScrollArea::vertical()
                    .id_salt("st_values_scroll")
                    .show(ui, |ui| match &report {
                        Ok(r) => l.values_ui(ui, r, true),
                        Err(e) => Self::error_ui(ui, *e),
                    });
            },
            |l, ui| {
                l.side_ui(ui, report.as_ref().map_err(|e| *e));
                l.scene_ui(ui, report.as_ref().ok(), narrow_view_size(ui));
                if let Ok(r) = &report {
                    l.values_ui(ui, r, false);
                }
                l.lower_ui(ui, report.as_ref().ok());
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
            "q", "s", "h", "inf", "theta", "d", "t", "m", "f", SEED_KEY, "cam",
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
