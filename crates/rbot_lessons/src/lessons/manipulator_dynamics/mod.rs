//! Lesson `manipulator_dynamics` (§5.2 of the notes): the terms of `M(θ)θ̈ + C(θ, θ̇)θ̇ + g(θ) = τ`
//! for a real arm. The arm makes a quintic move from home to the pose on the joint sliders; at the
//! instant shown the lesson lists `M`, one slice `Γᵢ` of the Christoffel symbols (5.2.5) at a time
//! and `C` (5.2.9) with their numbers, the gravity torques that holding the arm still takes, the
//! equation with the numbers substituted, and plots one joint's torque along the move split into
//! its inertial, velocity-product and gravity parts, stacked (positive parts upward from zero,
//! negative ones downward) under the total. The 3D view draws the arm with each joint's
//! torque as an arrow along its axis. Every number is `rbot_core::dynamics`; the link bodies are
//! the presets' (published for the UR5, Panda and youBot arm, rods for the others).
//!
//! URL parameters (defaults are left out):
//! - `robot=` a preset id (as in the kinematics lessons), `q=` the target pose (degrees, or metres
//!   for a prismatic joint, one per joint);
//! - `T=` the move's duration (s, 0.5 to 5), `t=` the instant shown (s, 0 to `T`);
//! - `g=0|1` gravity (along −z, or −y for the planar arms);
//! - `slice=` which `Γᵢ` is listed and `joint=` which joint's torque is plotted (1 to n);
//! - `cam=` the 3D camera (only when moved), `seed=` the exercise instance (0 to 10⁹).
//!
//! The folder:
//! - `model.rs` — the chain, the move, one instant's terms and the torque's parts;
//! - `state.rs` — the URL state;
//! - `panel.rs` — the side panel: the robot and pose, the instant, the tables and the equation;
//! - `scene.rs` — the 3D view (the arm, the torque arrows) and the plot of the parts;
//! - `exercise.rs` — the seeded exercise: the 2R arm's holding torque at joint 1;
//! - `tests.rs` — the unit tests.

mod exercise;
mod model;
mod panel;
mod scene;
mod state;
#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests;

pub use exercise::{Instance, check_holding_answer};
pub use model::{Instant, Model, PLOT_SAMPLES, gravity};

use std::ops::RangeInclusive;

use egui::{Ui, Vec2 as EVec2};
use nalgebra::DVector;
use rbot_core::robot::presets::Preset;
use rbot_scene::view3d::OrbitCamera;

use crate::exercise::{ExerciseSeed, ExerciseState};
use crate::layout::{self, SidePanel};
use crate::playback::{AtEnd, Clock};
use crate::robot_view;
use crate::url_state::{ParamIssue, Query};
use crate::{Chapter, Lesson};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "manipulator_dynamics";

/// The move's duration range (s).
pub const DURATION_RANGE: RangeInclusive<f64> = 0.5..=5.0;
/// The seed of a first visit.
const DEFAULT_SEED: u64 = 1;

/// The lesson state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct ManipulatorDynamics {
    model: Result<Model, String>,
    target: DVector<f64>,
    duration: f64,
    clock: Clock,
    gravity_on: bool,
    slice: usize,
    joint: usize,
    camera: Option<OrbitCamera>,
    /// The plotted parts and what they were computed for (robot, target, duration, gravity, joint).
    curve: Option<(CurveKey, model::PartsCurve)>,
    seed: ExerciseSeed,
    ex_hold: ExerciseState,
}

/// What the plotted curve depends on.
type CurveKey = (Preset, Vec<f64>, f64, bool, usize);

impl Default for ManipulatorDynamics {
    fn default() -> Self {
        let mut lesson = Self {
            model: Err(String::new()),
            target: DVector::zeros(0),
            duration: 2.0,
            clock: Clock::new(0.0..=2.0, 1.0, AtEnd::Stop),
            gravity_on: true,
            slice: 0,
            joint: 0,
            camera: None,
            curve: None,
            seed: ExerciseSeed::new(DEFAULT_SEED),
            ex_hold: ExerciseState::default(),
        };
        lesson.set_preset(Preset::Ur5);
        lesson.clock.t = 1.0;
        lesson
    }
}

impl ManipulatorDynamics {
    /// Switches to `preset` with its bent pose as the target.
    fn set_preset(&mut self, preset: Preset) {
        self.model = Model::new(preset);
        if let Ok(m) = &self.model {
            self.target = robot_view::bent_pose(&m.robot);
        }
        self.slice = 0;
        self.joint = 0;
        self.camera = None;
    }

    /// The preset shown.
    pub fn preset(&self) -> Option<Preset> {
        self.model.as_ref().ok().map(|m| m.preset)
    }

    /// The target pose (rad, or m for a prismatic joint).
    pub fn target(&self) -> &DVector<f64> {
        &self.target
    }

    /// The instant shown (s).
    pub fn time(&self) -> f64 {
        self.clock.t
    }

    /// Gravity as simulated (zero when switched off).
    pub fn gravity_vector(&self) -> nalgebra::Vector3<f64> {
        match (&self.model, self.gravity_on) {
            (Ok(m), true) => gravity(m.preset),
            _ => nalgebra::Vector3::zeros(),
        }
    }

    /// The terms at the instant shown.
    ///
    /// # Errors
    /// What the core refuses.
    pub fn instant(&self) -> Result<Instant, String> {
        let m = self.model.as_ref().map_err(Clone::clone)?;
        m.instant(
            &self.target,
            self.duration,
            self.clock.t,
            &self.gravity_vector(),
        )
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed.get()
    }

    /// Keeps the clock's range on the move's duration.
    fn sync_clock(&mut self) {
        self.clock.set_end(self.duration);
    }
}

impl Lesson for ManipulatorDynamics {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Manipulator dynamics: M, Γ, C and the gravity torques"
    }

    fn chapter(&self) -> Chapter {
        Chapter::Dynamics
    }

    fn summary(&self) -> &'static str {
        "Move a UR5, Panda or planar arm and read M(θ), the Christoffel symbols, C(θ, θ') and the \
         gravity torques live, and the torque of a move split into its parts."
    }

    fn ui(&mut self, ui: &mut Ui) {
        self.sync_clock();
        layout::two_pane(
            ui,
            self,
            "md",
            &SidePanel::within(450.0, 330.0..=560.0),
            |l, ui| {
                Self::intro_ui(ui);
                ui.separator();
                l.controls_ui(ui);
                ui.separator();
                l.terms_ui(ui);
                ui.separator();
                l.exercise_ui(ui);
            },
            |l, ui, ()| {
                let avail = ui.available_size();
                l.scene_ui(ui, EVec2::new(avail.x, (avail.y * 0.6).max(260.0)));
                l.plot_ui(ui, (ui.available_height() - 30.0).max(130.0));
            },
            |l, ui| {
                Self::intro_ui(ui);
                l.controls_ui(ui);
                let w = ui.available_width();
                l.scene_ui(ui, EVec2::new(w, w.min(400.0)));
                l.plot_ui(ui, 170.0);
                l.terms_ui(ui);
                l.exercise_ui(ui);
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
            robot_view::ROBOT_KEY,
            robot_view::JOINTS_KEY,
            "T",
            "t",
            "g",
            "slice",
            "joint",
            "cam",
            "seed",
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
