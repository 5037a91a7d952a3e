//! Lesson `rodrigues`: exponential coordinates of rotations (chapter 3, Rodrigues' formula).
//!
//! The student picks an axis `a` (normalised to the unit `ω = a/‖a‖`) and an angle `θ`, and sees the
//! skew matrix `[ω]`, `[ω]²`, the closed form `R = e^{[ω]θ} = I + sin θ [ω] + (1 − cos θ) [ω]²` term
//! by term, the partial sums `S_N = Σ_{k=0}^{N} ([ω]θ)^k / k!` of the exponential series converging to
//! it (with a log-scale plot of `‖R − S_N‖`), and the logarithm back: `tr R`,
//! `θ = acos((tr R − 1)/2) ∈ [0, 180°]`, the recovered axis and the branch `rbot_core` used.
//!
//! URL parameters: `axis=x,y,z` (each in ±10; a zero axis is kept and explained), `theta=` degrees in
//! −360..360, `n=` the highest power `N` of the series (0..40), `seed=` the exercise instance, `cam=`
//! the 3D camera (only when moved).
//!
//! The folder: `model.rs` what is computed from the axis and angle (the terms of the formula, the
//! partial sums, the logarithm); `state.rs` the URL state; `panel.rs` the side panel (with the plot
//! of the series' error); `scene.rs` the 3D view; `exercise.rs` the two seeded exercises;
//! `tests.rs` the unit tests.

use std::ops::RangeInclusive;

use egui::{Ui, Vec2 as EVec2};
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

pub use exercise::{ExerciseInstance, check_angle_answer};
pub use scene::home_camera;

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "rodrigues";

/// Allowed angles in degrees (slider and URL): two full turns, so that `θ` and `θ + 360°` can be
/// compared.
pub const ANGLE_RANGE_DEG: RangeInclusive<f64> = -360.0..=360.0;
/// Largest absolute value of an axis component (editor and URL).
pub const AXIS_LIMIT: f64 = 10.0;
/// Largest highest power `N` of the series shown (slider and URL); below `so3::MAX_SERIES_TERMS`.
pub const MAX_TERMS: usize = 40;
/// Tolerance of the "build this rotation" exercise: `‖R − R_target‖_F`, about 1° of rotation.
pub const TARGET_TOLERANCE: f64 = 0.025;
/// Tolerance of the "angle of R" exercise, degrees.
pub const ANGLE_TOLERANCE_DEG: f64 = 0.5;

const DEFAULT_AXIS: [f64; 3] = [1.0, 1.0, 1.0];
const DEFAULT_THETA_DEG: f64 = 60.0;
const DEFAULT_TERMS: usize = 4;
const DEFAULT_SEED: u64 = 1;

/// The lesson state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct Rodrigues {
    /// The axis as entered (normalised for the formulas).
    axis: [f64; 3],
    /// The angle, degrees.
    theta_deg: f64,
    /// Highest power `N` in the partial sum `S_N`.
    terms: usize,
    /// Seed of the exercise instance.
    seed: ExerciseSeed,
    /// The 3D camera.
    camera: OrbitCamera,
    /// Typed answers and verdicts of the two exercises.
    exercises: [ExerciseState; 2],
}

impl Default for Rodrigues {
    fn default() -> Self {
        Self {
            axis: DEFAULT_AXIS,
            theta_deg: DEFAULT_THETA_DEG,
            terms: DEFAULT_TERMS,
            seed: ExerciseSeed::new(DEFAULT_SEED),
            camera: home_camera(),
            exercises: Default::default(),
        }
    }
}

impl Rodrigues {
    /// The axis as entered (not normalised).
    pub fn axis(&self) -> [f64; 3] {
        self.axis
    }

    /// Sets the axis as entered (components clamped to ±[`AXIS_LIMIT`]; non-finite ones ignored).
    pub fn set_axis(&mut self, axis: [f64; 3]) {
        if axis.iter().all(|x| x.is_finite()) {
            self.axis = axis.map(|x| x.clamp(-AXIS_LIMIT, AXIS_LIMIT));
        }
    }

    /// The angle, degrees.
    pub fn theta_deg(&self) -> f64 {
        self.theta_deg
    }

    /// Sets the angle in degrees (clamped to [`ANGLE_RANGE_DEG`]; non-finite values ignored).
    pub fn set_theta_deg(&mut self, deg: f64) {
        if deg.is_finite() {
            self.theta_deg = deg.clamp(*ANGLE_RANGE_DEG.start(), *ANGLE_RANGE_DEG.end());
        }
    }

    /// The highest power `N` of the partial sum shown.
    pub fn terms(&self) -> usize {
        self.terms
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed.get()
    }

    /// The exercise instance of the current seed.
    pub fn exercise(&self) -> ExerciseInstance {
        ExerciseInstance::from_seed(self.seed.get())
    }
}

impl Lesson for Rodrigues {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Rodrigues' formula and exponential coordinates"
    }

    fn chapter(&self) -> Chapter {
        Chapter::RigidBodyMotion
    }

    fn summary(&self) -> &'static str {
        "Turn a body about any axis: the skew matrix [ω], Rodrigues' closed form term by term, the \
         exponential series converging to it, and the logarithm back, including θ ≈ 0 and θ ≈ 180°."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "rd",
            &SidePanel::within(440.0, 320.0..=520.0),
            |l, ui| {
                Self::intro_ui(ui);
                ui.separator();
                l.controls_ui(ui);
                // The controls may have changed the state.
                let c = l.compute().ok();
                l.axis_notice_ui(ui, c.as_ref());
                if let Some(c) = &c {
                    ui.separator();
                    Self::hat_ui(ui, c);
                    ui.separator();
                    l.closed_form_ui(ui, c);
                    ui.separator();
                    l.series_ui(ui, c, None);
                    ui.separator();
                    l.log_ui(ui, c);
                }
                ui.separator();
                l.exercises_ui(ui);
            },
            |l, ui, ()| {
                let computed = l.compute().ok();
                let plot_height = 190.0;
                let avail = ui.available_size();
                let size = EVec2::new(avail.x, (avail.y - plot_height - 12.0).max(220.0));
                l.scene_ui(ui, computed.as_ref(), size);
                if let Some(c) = &computed {
                    l.plot_ui(ui, c, plot_height);
                }
            },
            |l, ui| {
                Self::intro_ui(ui);
                l.controls_ui(ui);
                let c = l.compute().ok();
                l.axis_notice_ui(ui, c.as_ref());
                let width = ui.available_width();
                let size = EVec2::new(width, (0.8 * width).clamp(220.0, 400.0));
                l.scene_ui(ui, c.as_ref(), size);
                if let Some(c) = &c {
                    Self::hat_ui(ui, c);
                    l.closed_form_ui(ui, c);
                    l.series_ui(ui, c, Some(150.0));
                    l.log_ui(ui, c);
                }
                l.exercises_ui(ui);
            },
        );
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &["axis", "theta", "n", SEED_KEY, space::CAMERA_KEY]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        self.query_pairs()
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.read_query(query)
    }
}
