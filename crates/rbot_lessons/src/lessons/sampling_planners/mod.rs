//! Lesson `sampling_planners`: RRT, RRT-connect and PRM growing step by step, in a plane with
//! obstacles (a point robot) and in the 2R arm's C-space torus (chapter 6, sampling-based planning).
//!
//! URL parameters: `planner=` (`rrt`, `connect`, `prm`), `world=` (`plane`, `arm`), `obs=` the
//! obstacle preset (`circles`, `narrow`, `wall`), `pseed=` the planner's seed, `eps=` the step size
//! (0.1 to 2; metres in the plane, radians on the arm), `n=` samples or iterations (10 to 1000),
//! `k=` PRM neighbours (1 to 30), `it=` how many steps of the run are shown (left out: the whole
//! run), `seed=` the exercise instance.
//!
//! The whole run is computed once per setting with `planning::sampling::trace` (the growth history,
//! equal to the planners' own result) and replayed: moving the step slider or playing only changes
//! how much of the recorded history is drawn.
//!
//! The folder:
//! - `model.rs`: the worlds, presets and sampled space, the recorded run (cached), the arm world's
//!   C-space picture and grid optimum, the configuration along the path;
//! - `state.rs`: the URL state;
//! - `panel.rs`: the side panel — pickers, sliders, the replay controls, statistics, the motion;
//! - `scene.rs`: the plane, workspace and C-space views of the run;
//! - `exercise.rs`: the seeded "is this edge collision-free?" exercise.

use std::ops::RangeInclusive;

use egui::Ui;
use rbot_core::planning::sampling::Planner;
use rbot_scene::Camera2d;

use crate::exercise::{ExerciseSeed, Feedback};
use crate::layout::{self, SidePanel};
use crate::playback::{AtEnd, Clock, Playback};
use crate::space::SEED_KEY;
use crate::url_state::{ParamIssue, Query};
use crate::{Chapter, Lesson};

mod exercise;
mod model;
mod panel;
mod scene;
mod state;

pub use exercise::ExerciseEdge;
use model::{ArmPicture, Cached};
pub use model::{Preset, Space, World, start_goal};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "sampling_planners";

/// Allowed step sizes (metres in the plane, radians on the arm).
pub const STEP_RANGE: RangeInclusive<f64> = 0.1..=2.0;
/// Allowed numbers of samples (iterations).
pub const SAMPLES_RANGE: RangeInclusive<usize> = 10..=1000;
/// Allowed numbers of PRM neighbours.
pub const NEIGHBOURS_RANGE: RangeInclusive<usize> = 1..=30;
/// The largest `it=` accepted (more than any run has steps).
pub const MAX_SHOWN: usize = 3000;
/// Cells per joint of the C-space picture.
const RESOLUTION: usize = 128;
/// Seconds a whole run takes to play.
const PLAY_SECS: f64 = 6.0;
/// Seconds the arm takes along the path.
const MOTION_SECS: f64 = 3.0;

/// The planners offered: core planner, URL slug, name.
pub const PLANNERS: [(Planner, &str, &str); 3] = [
    (Planner::Rrt, "rrt", "RRT"),
    (Planner::RrtConnect, "connect", "RRT-connect"),
    (Planner::Prm, "prm", "PRM"),
];

/// The lesson state; see the [module documentation](self) for its URL form.
pub struct SamplingPlanners {
    planner: Planner,
    world: World,
    preset: Preset,
    plan_seed: u64,
    step_size: f64,
    samples: usize,
    neighbours: usize,
    /// The replay of the recorded run: its position is the number of steps shown, and a position
    /// at or past the run's end shows the whole run (`usize::MAX`: the whole run of settings not
    /// recorded yet; recording clamps the position to the run).
    playback: Playback,
    seed: ExerciseSeed,
    /// The arm along the found path, `t` from 0 (start) to 1 (goal).
    motion: Clock,
    exercise: Option<Feedback>,
    cached: Option<Cached>,
    picture: Option<ArmPicture>,
    next_version: u64,
    camera: Option<Camera2d>,
    work_camera: Option<Camera2d>,
}

impl Default for SamplingPlanners {
    fn default() -> Self {
        Self {
            planner: Planner::Rrt,
            world: World::Plane,
            preset: Preset::Circles,
            plan_seed: 1,
            step_size: 0.5,
            samples: 500,
            neighbours: 10,
            playback: Playback::new(usize::MAX, 5.0),
            seed: ExerciseSeed::new(1),
            motion: Clock::new(0.0..=1.0, MOTION_SECS, AtEnd::Stop),
            exercise: None,
            cached: None,
            picture: None,
            next_version: 1,
            camera: None,
            work_camera: None,
        }
    }
}

impl Lesson for SamplingPlanners {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Sampling planners: RRT, RRT-connect, PRM"
    }

    fn chapter(&self) -> Chapter {
        Chapter::MotionPlanning
    }

    fn summary(&self) -> &'static str {
        "Watch random trees and roadmaps grow, sample by sample, around obstacles in the plane and \
         in a 2R arm's C-space; the same seed replays the same run."
    }

    fn ui(&mut self, ui: &mut Ui) {
        self.ensure_trace();
        layout::two_pane(
            ui,
            self,
            "sp",
            &SidePanel::at_least(370.0, 300.0),
            |l, ui| {
                Self::intro_ui(ui);
                ui.separator();
                l.controls_ui(ui);
                ui.separator();
                l.playback_ui(ui);
                l.stats_ui(ui);
                l.motion_ui(ui);
                ui.separator();
                l.exercise_ui(ui);
            },
            |l, ui, ()| l.views_ui(ui, true),
            |l, ui| {
                Self::intro_ui(ui);
                l.views_ui(ui, false);
                l.controls_ui(ui);
                l.playback_ui(ui);
                l.stats_ui(ui);
                l.motion_ui(ui);
                l.exercise_ui(ui);
            },
        );
    }

    fn step(&mut self, dt_secs: f64) -> bool {
        if !dt_secs.is_finite() || dt_secs <= 0.0 {
            return self.playback.is_playing() || self.motion.is_playing();
        }
        if self.playback.is_playing() {
            let total = self.total_steps();
            #[expect(clippy::cast_precision_loss, reason = "at most a few thousand steps")]
            let rate = (total as f64 / PLAY_SECS).max(5.0);
            self.playback.speed = rate;
            self.playback.advance(dt_secs.min(0.5), total, usize::MAX);
        }
        self.motion.advance(dt_secs.min(0.5));
        self.playback.is_playing() || self.motion.is_playing()
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &[
            "planner", "world", "obs", "pseed", "eps", "n", "k", "it", SEED_KEY,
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
