//! Lesson `configuration_space`: the 2R arm among workspace obstacles beside its configuration space
//! `(θ1, θ2) ∈ (−180°, 180°]²` (chapter 6, the C-space of a manipulator and planning in it).
//!
//! URL parameters: `obs=` the obstacles (`c:x,y,r` circles and `p:x1,y1,x2,y2,…` convex polygons,
//! separated by `;`, or `none`), `l=` link lengths, `n=` cells per joint (64, 128 or 256),
//! `start=` and `goal=` configurations in degrees, `alg=` the search (`bfs`, `dfs`, `dijkstra`,
//! `astar`, `wastar`, `greedy`, `bibfs`), `q=` the current configuration in degrees, `t=` the
//! playback position along the path (0 to 1), `seed=` the exercise instance.
//!
//! The C-space is rebuilt only when the obstacles, the link lengths or `N` change (while an obstacle
//! is dragged, that is every frame of the drag): `CSpace::new` at 256 × 256 with three obstacles
//! takes about 20 ms in the release build and 50 ms unoptimised (measured by the test
//! `building_a_256_by_256_c_space_is_fast_enough`); the plan is recomputed only when the C-space,
//! the start, the goal or the algorithm change.
//!
//! The folder:
//! - `model.rs`: the obstacle presets, the C-space and the plan (cached), the motion along the path,
//!   editing the obstacles;
//! - `state.rs`: the URL state and the obstacle-list parameter;
//! - `panel.rs`: the side panel — sliders, obstacles, planning, values and the motion controls;
//! - `scene.rs`: the workspace and C-space views, dragging obstacles and clicking configurations;
//! - `exercise.rs`: the seeded "is this configuration in collision?" exercise.

use std::ops::RangeInclusive;

use egui::Ui;
use rbot_core::planning::cspace::Obstacle;
use rbot_scene::Camera2d;
use rbot_scene::glam::Vec2;

use crate::exercise::{ExerciseSeed, Feedback};
use crate::layout::{self, SidePanel};
use crate::playback::{AtEnd, Clock};
use crate::space::SEED_KEY;
use crate::url_state::{ParamIssue, Query};
use crate::{Chapter, Lesson};

mod exercise;
mod model;
mod panel;
mod scene;
mod state;

pub use exercise::ExerciseInstance;
pub use model::Preset;
use model::{Built, Planned};
pub use scene::Tool;
pub(crate) use scene::draw_arm;
pub use state::{obstacles_from_param, obstacles_to_param};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "configuration_space";

/// Allowed link lengths (sliders and URL).
pub const LENGTH_RANGE: RangeInclusive<f64> = 0.2..=2.0;
/// Allowed joint angles in degrees (sliders and URL).
pub const ANGLE_RANGE_DEG: RangeInclusive<f64> = -180.0..=180.0;
/// Obstacle coordinates stay within `±COORD_LIMIT` (URL and dragging).
pub const COORD_LIMIT: f64 = 5.0;
/// Allowed circle radii.
pub const RADIUS_RANGE: RangeInclusive<f64> = 0.05..=3.0;
/// The most obstacles a scene holds.
pub const MAX_OBSTACLES: usize = 8;
/// The most vertices a polygon obstacle has.
pub const MAX_VERTICES: usize = 8;
/// The C-space resolutions offered (cells per joint).
pub const RESOLUTIONS: [usize; 3] = [64, 128, 256];
/// Seconds a played motion takes at the least.
const MIN_PLAY_SECS: f64 = 2.0;

/// The searches offered, with their URL slug and name.
pub const ALGORITHMS: [(&str, &str); 7] = [
    ("bfs", "Breadth-first"),
    ("dfs", "Depth-first"),
    ("dijkstra", "Dijkstra"),
    ("astar", "A* (octile)"),
    ("wastar", "Weighted A* (w = 2)"),
    ("greedy", "Greedy best-first"),
    ("bibfs", "Bidirectional BFS"),
];

/// The lesson state; see the [module documentation](self) for its URL form.
pub struct ConfigurationSpace {
    obstacles: Vec<Obstacle>,
    lengths: [f64; 2],
    resolution: usize,
    start_deg: (f64, f64),
    goal_deg: (f64, f64),
    algorithm: usize,
    q_deg: (f64, f64),
    /// The motion along the path: `t` from 0 (start) to 1 (goal), stopping at the goal.
    clock: Clock,
    seed: ExerciseSeed,
    tool: Tool,
    hovered_q: Option<(f64, f64)>,
    dragging: Option<(usize, Vec2)>,
    selected: Option<usize>,
    exercise: Option<Feedback>,
    work_camera: Option<Camera2d>,
    c_camera: Option<Camera2d>,
    built: Option<Built>,
    build_error: Option<String>,
    next_version: u64,
    planned: Option<Planned>,
    /// Where the two views were drawn last (screen rectangle and camera), for tests and hit-testing.
    drawn: [Option<(egui::Rect, Camera2d)>; 2],
}

impl Default for ConfigurationSpace {
    fn default() -> Self {
        Self {
            obstacles: Preset::TwoCircles.obstacles(),
            lengths: [1.0, 1.0],
            resolution: 128,
            start_deg: (-45.0, 90.0),
            goal_deg: (120.0, -60.0),
            algorithm: 3,
            q_deg: (-45.0, 90.0),
            clock: Clock::new(0.0..=1.0, MIN_PLAY_SECS, AtEnd::Stop),
            seed: ExerciseSeed::new(1),
            tool: Tool::Start,
            hovered_q: None,
            dragging: None,
            selected: None,
            exercise: None,
            work_camera: None,
            c_camera: None,
            built: None,
            build_error: None,
            next_version: 1,
            planned: None,
            drawn: [None, None],
        }
    }
}

impl Lesson for ConfigurationSpace {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Configuration space of a 2R arm"
    }

    fn chapter(&self) -> Chapter {
        Chapter::MotionPlanning
    }

    fn summary(&self) -> &'static str {
        "Drag obstacles around a two-link arm and watch their images in the (θ1, θ2) torus, then plan \
         and play a collision-free motion — wrapping round through ±180° when that is shorter."
    }

    fn ui(&mut self, ui: &mut Ui) {
        self.ensure_planned();
        layout::two_pane(
            ui,
            self,
            "cs",
            &SidePanel::at_least(360.0, 300.0),
            |l, ui| {
                Self::intro_ui(ui);
                ui.separator();
                l.controls_ui(ui);
                ui.separator();
                l.collision_ui(ui);
                l.plan_ui(ui);
                ui.separator();
                l.exercise_ui(ui);
            },
            |l, ui, ()| l.views_ui(ui, true),
            |l, ui| {
                Self::intro_ui(ui);
                l.views_ui(ui, false);
                l.controls_ui(ui);
                l.collision_ui(ui);
                l.plan_ui(ui);
                l.exercise_ui(ui);
            },
        );
    }

    fn step(&mut self, dt_secs: f64) -> bool {
        if !self.clock.is_playing() {
            return false;
        }
        self.ensure_planned();
        if self.current_path().is_none() || !dt_secs.is_finite() {
            self.clock.pause();
            return false;
        }
        self.clock.set_secs_per_unit(self.play_secs());
        self.clock.advance(dt_secs.max(0.0));
        self.set_t(self.clock.t);
        self.clock.is_playing()
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &["obs", "l", "n", "start", "goal", "alg", "q", "t", SEED_KEY]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        self.query_pairs()
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        self.read_query(query)
    }
}
