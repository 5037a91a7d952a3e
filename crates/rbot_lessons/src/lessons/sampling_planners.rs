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

use std::f64::consts::PI;
use std::ops::RangeInclusive;

use egui::{Align2, Color32, RichText, Slider, Stroke, Ui, Vec2 as EVec2};
use rbot_core::angles::wrap_to_pi;
use rbot_core::planning::cspace::{CSpace, Obstacle};
use rbot_core::planning::grid::Connectivity;
use rbot_core::planning::sampling::{
    ArmSpace, Plane, Planner, Point, SampleSpace, SamplingParams, SamplingTrace, trace,
};
use rbot_core::planning::{Algorithm, Heuristic};
use rbot_scene::cell_grid::{CellColors, CellGrid};
use rbot_scene::glam::Vec2;
use rbot_scene::palette::Palette;
use rbot_scene::{Camera2d, Painter2d, View2d, convert};

use crate::cspace_view::{self, draw_obstacle};
use crate::exercise::Feedback;
use crate::format;
use crate::layout::{self, SidePanel};
use crate::space::{SEED_KEY, SplitMix64, next_seed, parse_seed, read_seed};
use crate::url_state::{ParamIssue, Query, format_number, parse_number, read_param};
use crate::widgets::{Notice, notice_ui, value_row};
use crate::{Chapter, Lesson};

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

/// Where the robot lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum World {
    /// A point robot in the square `[0, 10]²`.
    Plane,
    /// The 2R arm (links of 1 m); the planners work in its C-space `(θ1, θ2)`.
    Arm,
}

impl World {
    /// URL slug.
    pub fn slug(self) -> &'static str {
        match self {
            Self::Plane => "plane",
            Self::Arm => "arm",
        }
    }

    /// Button text.
    pub fn name(self) -> &'static str {
        match self {
            Self::Plane => "Plane (point robot)",
            Self::Arm => "Arm C-space",
        }
    }
}

/// A named obstacle layout (one for each world).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Preset {
    /// Circles (and a triangle in the plane).
    Circles,
    /// Two blocks leaving a narrow gap.
    Narrow,
    /// A wall to go round.
    Wall,
}

impl Preset {
    /// All presets, in button order.
    pub const ALL: [Self; 3] = [Self::Circles, Self::Narrow, Self::Wall];

    /// URL slug.
    pub fn slug(self) -> &'static str {
        match self {
            Self::Circles => "circles",
            Self::Narrow => "narrow",
            Self::Wall => "wall",
        }
    }

    /// Button text.
    pub fn name(self) -> &'static str {
        match self {
            Self::Circles => "Circles",
            Self::Narrow => "Narrow passage",
            Self::Wall => "Wall",
        }
    }

    /// The obstacles of this preset in `world`.
    pub fn obstacles(self, world: World) -> Vec<Obstacle> {
        let rect = |x0: f64, y0: f64, x1: f64, y1: f64| {
            Obstacle::Polygon(vec![(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
        };
        let circle = |x: f64, y: f64, r: f64| Obstacle::Circle {
            center: (x, y),
            radius: r,
        };
        match (world, self) {
            (World::Plane, Self::Circles) => vec![
                circle(3.5, 6.0, 1.3),
                circle(6.5, 3.5, 1.6),
                Obstacle::Polygon(vec![(5.0, 7.5), (8.0, 6.5), (7.0, 9.0)]),
                circle(2.0, 2.8, 0.7),
            ],
            (World::Plane, Self::Narrow) => {
                vec![rect(4.0, 0.0, 6.0, 4.6), rect(4.0, 5.4, 6.0, 10.0)]
            }
            (World::Plane, Self::Wall) => vec![rect(0.0, 4.5, 8.5, 5.5), circle(7.0, 8.0, 0.8)],
            (World::Arm, Self::Circles) => vec![circle(1.2, 0.9, 0.3), circle(-0.7, -1.2, 0.35)],
            (World::Arm, Self::Narrow) => vec![
                rect(0.6, 0.55, 1.9, 1.7),
                rect(0.6, -1.7, 1.9, 0.25),
                circle(-1.3, 0.2, 0.25),
            ],
            (World::Arm, Self::Wall) => vec![rect(-0.15, 0.7, 0.15, 2.1)],
        }
    }
}

/// The start and goal of `world` (metres, or radians `(θ1, θ2)`).
pub fn start_goal(world: World) -> (Point, Point) {
    match world {
        World::Plane => ((1.0, 1.0), (9.0, 9.0)),
        World::Arm => (
            ((-90f64).to_radians(), 0.0),
            (150f64.to_radians(), 30f64.to_radians()),
        ),
    }
}

/// The space a world's planners sample.
pub enum Space {
    /// See [`Plane`].
    Plane(Plane),
    /// See [`ArmSpace`].
    Arm(ArmSpace),
}

impl Space {
    /// The space of `world` with `preset`'s obstacles.
    pub fn new(world: World, preset: Preset) -> Self {
        let obstacles = preset.obstacles(world);
        match world {
            World::Plane => Self::Plane(Plane {
                min: (0.0, 0.0),
                max: (10.0, 10.0),
                obstacles,
            }),
            World::Arm => Self::Arm(ArmSpace {
                lengths: [1.0, 1.0],
                obstacles,
                check_step: 0.02,
            }),
        }
    }

    /// Whether the straight (shortest) motion from `a` to `b` is free (checked by the core).
    pub fn motion_is_free(&self, a: Point, b: Point) -> bool {
        match self {
            Self::Plane(s) => s.motion_is_free(a, b),
            Self::Arm(s) => s.motion_is_free(a, b),
        }
    }

    /// Whether `q` is free.
    pub fn is_free(&self, q: Point) -> bool {
        match self {
            Self::Plane(s) => s.is_free(q),
            Self::Arm(s) => s.is_free(q),
        }
    }

    fn sample(&self, u: Point) -> Point {
        match self {
            Self::Plane(s) => s.sample(u),
            Self::Arm(s) => s.sample(u),
        }
    }

    fn steer(&self, a: Point, b: Point, step: f64) -> Point {
        match self {
            Self::Plane(s) => s.steer(a, b, step),
            Self::Arm(s) => s.steer(a, b, step),
        }
    }

    fn obstacles(&self) -> &[Obstacle] {
        match self {
            Self::Plane(s) => &s.obstacles,
            Self::Arm(s) => &s.obstacles,
        }
    }

    fn run(
        &self,
        planner: Planner,
        params: &SamplingParams,
        world: World,
    ) -> Option<SamplingTrace> {
        let (s, g) = start_goal(world);
        match self {
            Self::Plane(sp) => trace(planner, sp, s, g, params),
            Self::Arm(sp) => trace(planner, sp, s, g, params),
        }
    }
}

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

struct Cached {
    key: (Planner, World, Preset, u64, u64, usize, usize),
    trace: Option<SamplingTrace>,
}

struct ArmPicture {
    preset: Preset,
    colors: CellColors,
    version: u64,
    optimum: Option<f64>,
}

/// The lesson state; see the [module documentation](self) for its URL form.
pub struct SamplingPlanners {
    planner: Planner,
    world: World,
    preset: Preset,
    plan_seed: u64,
    step_size: f64,
    samples: usize,
    neighbours: usize,
    shown: Option<usize>,
    seed: u64,
    playing: bool,
    play_pos: f64,
    motion_t: f64,
    motion_playing: bool,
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
            shown: None,
            seed: 1,
            playing: false,
            play_pos: 0.0,
            motion_t: 0.0,
            motion_playing: false,
            exercise: None,
            cached: None,
            picture: None,
            next_version: 1,
            camera: None,
            work_camera: None,
        }
    }
}

const TREE_COLORS: [Color32; 2] = [
    Color32::from_rgb(80, 170, 230),
    Color32::from_rgb(240, 150, 60),
];
const PATH_COLOR: Color32 = Color32::from_rgb(250, 230, 90);
const EXERCISE_COLOR: Color32 = Color32::from_rgb(230, 80, 200);
const START_COLOR: Color32 = Color32::from_rgb(60, 200, 90);
const GOAL_COLOR: Color32 = Color32::from_rgb(240, 200, 60);

fn planner_index(p: Planner) -> usize {
    PLANNERS.iter().position(|e| e.0 == p).unwrap_or(0)
}

impl SamplingPlanners {
    /// The planner shown.
    pub fn planner(&self) -> Planner {
        self.planner
    }

    /// The world shown.
    pub fn world(&self) -> World {
        self.world
    }

    /// The obstacle preset.
    pub fn preset(&self) -> Preset {
        self.preset
    }

    /// The planner's seed.
    pub fn plan_seed(&self) -> u64 {
        self.plan_seed
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Whether the growth is playing.
    pub fn is_playing(&self) -> bool {
        self.playing
    }

    /// The space of the current world and preset.
    pub fn space(&self) -> Space {
        Space::new(self.world, self.preset)
    }

    /// The parameters handed to the planner.
    pub fn params(&self) -> SamplingParams {
        SamplingParams {
            max_samples: self.samples,
            step: self.step_size,
            goal_bias: 0.05,
            goal_tolerance: self.step_size,
            neighbours: self.neighbours,
            seed: self.plan_seed,
        }
    }

    /// The recorded run of the current settings (`None`: invalid input).
    pub fn trace(&mut self) -> Option<&SamplingTrace> {
        self.ensure_trace();
        self.cached.as_ref().and_then(|c| c.trace.as_ref())
    }

    /// How many steps of the run are shown.
    pub fn shown_steps(&mut self) -> usize {
        let total = self.trace().map_or(0, |t| t.steps);
        self.shown.map_or(total, |k| k.min(total))
    }

    /// The exercise edge of the current seed.
    pub fn exercise_edge(&self) -> ExerciseEdge {
        ExerciseEdge::from_seed(self.seed, &self.space(), self.world)
    }

    /// The grid optimum (A* on the 128 × 128 C-space, 8-connected) in the arm world.
    pub fn grid_optimum(&mut self) -> Option<f64> {
        self.ensure_picture();
        self.picture.as_ref().and_then(|p| p.optimum)
    }

    fn ensure_trace(&mut self) {
        let key = (
            self.planner,
            self.world,
            self.preset,
            self.plan_seed,
            self.step_size.to_bits(),
            self.samples,
            self.neighbours,
        );
        if self.cached.as_ref().is_some_and(|c| c.key == key) {
            return;
        }
        let trace = self.space().run(self.planner, &self.params(), self.world);
        self.cached = Some(Cached { key, trace });
    }

    fn ensure_picture(&mut self) {
        if self.world != World::Arm
            || self
                .picture
                .as_ref()
                .is_some_and(|p| p.preset == self.preset)
        {
            return;
        }
        let Ok(space) = CSpace::new([1.0, 1.0], RESOLUTION, self.preset.obstacles(World::Arm))
        else {
            self.picture = None;
            return;
        };
        let n = space.resolution();
        let mut colors = CellColors::filled(n, n, Color32::from_rgb(34, 36, 40));
        for i in 0..n {
            for j in 0..n {
                if space.is_blocked((i, j)) {
                    colors.set(n - 1 - j, i, Color32::from_rgb(90, 100, 130));
                }
            }
        }
        let (s, g) = start_goal(World::Arm);
        let optimum = space
            .plan(
                s,
                g,
                Connectivity::EightNoCornerCut,
                Algorithm::AStar(Heuristic::Octile),
            )
            .ok()
            .flatten()
            .map(|p| p.cost);
        let version = self.next_version;
        self.next_version += 1;
        self.picture = Some(ArmPicture {
            preset: self.preset,
            colors,
            version,
            optimum,
        });
    }

    /// Sets how many steps are shown (`None` or more than the run: all of it).
    pub fn set_shown(&mut self, k: Option<usize>) {
        let total = self.trace().map_or(0, |t| t.steps);
        self.shown = k.filter(|&k| k < total);
        self.play_pos = k.unwrap_or(total).min(total) as f64;
    }

    /// Presses Play (from the beginning if the whole run is shown) or Pause.
    pub fn toggle_play(&mut self) {
        if self.playing {
            self.playing = false;
            return;
        }
        if self.shown.is_none() {
            self.set_shown(Some(0));
        }
        self.play_pos = self.shown.unwrap_or(0) as f64;
        self.playing = true;
    }

    /// Shows one more step.
    pub fn step_once(&mut self) {
        self.playing = false;
        let k = self.shown_steps();
        self.set_shown(Some(k + 1));
    }

    fn changed_settings(&mut self) {
        self.playing = false;
        self.shown = None;
        self.motion_t = 0.0;
        self.motion_playing = false;
        self.exercise = None;
    }

    /// Selects a planner.
    pub fn set_planner(&mut self, planner: Planner) {
        if planner != self.planner {
            self.planner = planner;
            self.changed_settings();
        }
    }

    /// Selects a world.
    pub fn set_world(&mut self, world: World) {
        if world != self.world {
            self.world = world;
            self.camera = None;
            self.changed_settings();
        }
    }

    /// The configuration (radians) a fraction `t` along the found path, by joint-space length.
    fn path_at(points: &[Point], t: f64) -> Point {
        let d = |a: Point, b: Point| (wrap_to_pi(b.0 - a.0), wrap_to_pi(b.1 - a.1));
        let total: f64 = points
            .windows(2)
            .map(|w| {
                let v = d(w[0], w[1]);
                v.0.hypot(v.1)
            })
            .sum();
        let mut left = t.clamp(0.0, 1.0) * total;
        for w in points.windows(2) {
            let v = d(w[0], w[1]);
            let len = v.0.hypot(v.1);
            if left <= len && len > 0.0 {
                let f = left / len;
                return (wrap_to_pi(w[0].0 + f * v.0), wrap_to_pi(w[0].1 + f * v.1));
            }
            left -= len;
        }
        points.last().copied().unwrap_or((0.0, 0.0))
    }

    // ---- UI -------------------------------------------------------------------------------------

    fn intro_ui(ui: &mut Ui) {
        ui.label(
            "Grid planners cut the space into cells; sampling planners never build the free space \
             at all. They only ask the collision checker about single configurations and straight \
             motions, and grow a graph from random samples:",
        );
        ui.label(
            "• RRT keeps one tree rooted at the start. Each iteration draws a random point (now and \
             then the goal itself), finds the tree node nearest to it and grows one short edge from \
             there towards it, if that edge is free. It stops when a new node can see the goal.",
        );
        ui.label(
            "• RRT-connect grows one tree from the start and one from the goal. After one tree \
             takes a step towards a random point, the other tree keeps stepping straight at the new \
             node until it reaches it (the trees are connected) or hits an obstacle; then they swap.",
        );
        ui.label(
            "• PRM first scatters free samples over the whole space, then links each one to its k \
             nearest neighbours by free straight edges, and finally searches that roadmap (with \
             Dijkstra) for the start and the goal.",
        );
        ui.label(
            "The samples come from a pseudo-random generator: the same seed gives the same numbers, \
             so the same tree and path, every time and on every computer. A new seed gives another \
             random run. None of the three looks for the shortest path: they stop at the first one \
             they find, which is usually longer and more jagged than the best one.",
        );
    }

    fn controls_ui(&mut self, ui: &mut Ui) {
        ui.spacing_mut().slider_width = (ui.available_width() - 170.0).clamp(100.0, 200.0);
        ui.horizontal_wrapped(|ui| {
            ui.label("Planner:");
            for (p, _, name) in PLANNERS {
                if ui.selectable_label(self.planner == p, name).clicked() {
                    self.set_planner(p);
                }
            }
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("World:");
            for w in [World::Plane, World::Arm] {
                if ui.selectable_label(self.world == w, w.name()).clicked() {
                    self.set_world(w);
                }
            }
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("Obstacles:");
            for p in Preset::ALL {
                if ui.selectable_label(self.preset == p, p.name()).clicked() && p != self.preset {
                    self.preset = p;
                    self.changed_settings();
                }
            }
        });
        ui.horizontal_wrapped(|ui| {
            ui.label(format!("Planner seed: {}", self.plan_seed));
            if ui
                .button("New seed")
                .on_hover_text("Another pseudo-random run with the same settings")
                .clicked()
            {
                self.plan_seed = next_seed(self.plan_seed);
                self.changed_settings();
            }
        });
        let unit = match self.world {
            World::Plane => " m",
            World::Arm => " rad",
        };
        let before = (self.step_size, self.samples, self.neighbours);
        ui.add(
            Slider::new(&mut self.step_size, STEP_RANGE)
                .text("step size")
                .suffix(unit)
                .max_decimals(2),
        )
        .on_hover_text("The longest edge a tree grows in one step (also the goal tolerance)");
        let samples_text = if self.planner == Planner::Prm {
            "samples"
        } else {
            "iterations"
        };
        ui.add(Slider::new(&mut self.samples, SAMPLES_RANGE).text(samples_text));
        ui.add_enabled(
            self.planner == Planner::Prm,
            Slider::new(&mut self.neighbours, NEIGHBOURS_RANGE).text("neighbours k"),
        )
        .on_hover_text("PRM: each sample is linked to this many nearest ones");
        if before != (self.step_size, self.samples, self.neighbours) {
            if !self.step_size.is_finite() {
                self.step_size = 0.5;
            }
            self.step_size = self.step_size.clamp(*STEP_RANGE.start(), *STEP_RANGE.end());
            self.changed_settings();
        }
    }

    fn playback_ui(&mut self, ui: &mut Ui) {
        let Some(total) = self.trace().map(|t| t.steps) else {
            return;
        };
        ui.label(RichText::new("Replay").strong());
        let mut k = self.shown_steps();
        if ui
            .add(Slider::new(&mut k, 0..=total).text("iteration"))
            .on_hover_text("How many steps of the recorded run are drawn")
            .changed()
        {
            self.playing = false;
            self.set_shown(Some(k));
        }
        ui.horizontal_wrapped(|ui| {
            if ui
                .button(if self.playing { "Pause" } else { "Play" })
                .clicked()
            {
                self.toggle_play();
            }
            if ui.button("Step").clicked() {
                self.step_once();
            }
            if ui.button("To the end").clicked() {
                self.playing = false;
                self.set_shown(None);
            }
        });
    }

    fn stats_ui(&mut self, ui: &mut Ui) {
        let k = self.shown_steps();
        let planner = self.planner;
        let world = self.world;
        let optimum = if world == World::Arm {
            self.grid_optimum()
        } else {
            None
        };
        let Some(t) = self.trace() else {
            notice_ui(
                ui,
                Notice::Error,
                "The start or the goal is in collision with these obstacles, so there is nothing to \
                 plan. Pick another preset.",
            );
            return;
        };
        let samples = t.samples.iter().filter(|s| s.0 <= k).count();
        let nodes = t.nodes.iter().filter(|n| n.step <= k).count();
        let edges = t.edges.iter().filter(|e| e.step <= k).count();
        let found = t.found_at.filter(|&f| f <= k);
        let unit = |x: f64| match world {
            World::Plane => format!("{} m", format_number(x, 2)),
            World::Arm => format!("{} rad ({})", format_number(x, 2), format::degrees(x)),
        };
        let what = if planner == Planner::Prm {
            "roadmap"
        } else {
            "tree"
        };
        egui::Grid::new("sp_stats").num_columns(2).show(ui, |ui| {
            value_row(
                ui,
                "steps shown",
                &format!("{k} of {}", t.steps),
                "Steps of the recorded run drawn so far",
            );
            value_row(
                ui,
                "samples",
                &samples.to_string(),
                "Random configurations drawn so far",
            );
            value_row(
                ui,
                &format!("{what} nodes"),
                &nodes.to_string(),
                "Nodes in the tree(s) or roadmap (start and goal included)",
            );
            value_row(
                ui,
                &format!("{what} edges"),
                &edges.to_string(),
                "Free straight edges added so far",
            );
            let found_text = match (t.found_at, found) {
                (Some(f), Some(_)) => format!("iteration {f}"),
                (Some(_), None) => "not yet".to_owned(),
                (None, _) => format!("no path in {} steps", t.steps),
            };
            value_row(
                ui,
                "path found at",
                &found_text,
                "How many iterations (PRM: sampling and linking steps) had run when the path was found",
            );
            if let (Some(p), Some(_)) = (&t.path, found) {
                value_row(
                    ui,
                    "path length",
                    &unit(p.cost),
                    "The sum of the path's straight pieces",
                );
                if let Some(opt) = optimum {
                    value_row(
                        ui,
                        "grid optimum",
                        &unit(opt),
                        "A* on the 128 × 128 C-space grid, 8-connected: close to the shortest path",
                    );
                    value_row(
                        ui,
                        "length / optimum",
                        &format!("{:.2}", p.cost / opt),
                        "How much longer the sampled path is than the grid's",
                    );
                }
            }
        });
        if t.path.is_none() {
            notice_ui(
                ui,
                Notice::Warning,
                "No path within this many samples. Try more samples, a larger step or another seed: \
                 a sampling planner can only say it has not found a path yet, never that none exists.",
            );
        }
    }

    fn motion_ui(&mut self, ui: &mut Ui) {
        if self.world != World::Arm {
            return;
        }
        let k = self.shown_steps();
        let has_path = self
            .trace()
            .is_some_and(|t| t.path.is_some() && t.found_at.is_some_and(|f| f <= k));
        if !has_path {
            return;
        }
        ui.horizontal(|ui| {
            let text = if self.motion_playing {
                "Pause motion"
            } else {
                "Play motion"
            };
            if ui.button(text).clicked() {
                if self.motion_playing {
                    self.motion_playing = false;
                } else {
                    if self.motion_t >= 1.0 {
                        self.motion_t = 0.0;
                    }
                    self.motion_playing = true;
                }
            }
            let mut t = self.motion_t;
            if ui
                .add(Slider::new(&mut t, 0.0..=1.0).text("t").max_decimals(3))
                .changed()
            {
                self.motion_playing = false;
                self.motion_t = t.clamp(0.0, 1.0);
            }
        });
    }

    fn exercise_ui(&mut self, ui: &mut Ui) {
        let space = self.space();
        let edge = ExerciseEdge::from_seed(self.seed, &space, self.world);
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
                if ui.button("New exercise").clicked() {
                    self.seed = next_seed(self.seed);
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

    fn views_ui(&mut self, ui: &mut Ui, side_by_side: bool) {
        self.ensure_trace();
        self.ensure_picture();
        let avail = ui.available_size();
        match self.world {
            World::Plane => {
                let s = if side_by_side {
                    avail.x.min(avail.y - 60.0).max(200.0)
                } else {
                    avail.x
                };
                self.plane_ui(ui, EVec2::new(avail.x.max(200.0), s));
            }
            World::Arm => {
                if side_by_side {
                    let w = ((avail.x - 12.0) / 2.0).max(150.0);
                    let h = w.min(avail.y - 60.0).max(150.0);
                    ui.horizontal(|ui| {
                        self.arm_ui(ui, EVec2::new(w, h));
                        self.cspace_ui(ui, EVec2::new(w, h));
                    });
                } else {
                    let w = avail.x;
                    let h = (0.85 * w).clamp(220.0, 440.0);
                    self.arm_ui(ui, EVec2::new(w, h));
                    self.cspace_ui(ui, EVec2::new(w, h));
                }
            }
        }
        ui.label(
            "Blue: the tree from the start (PRM: the roadmap); orange: RRT-connect's tree from the \
             goal; grey dots: the samples drawn, the newest one ringed; yellow: the path once found; \
             magenta: the exercise edge A–B.",
        );
    }

    /// What is drawn of the trace at step count `k`.
    fn visible(&self, k: usize) -> Visible<'_> {
        let t = self.cached.as_ref().and_then(|c| c.trace.as_ref());
        Visible { trace: t, k }
    }

    fn plane_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = Camera2d::new(Vec2::new(5.0, 5.0), 5.6);
        let mut camera = self.camera.unwrap_or(home);
        let k = self.shown_steps();
        let vis = self.visible(k);
        let space = self.space();
        let edge = ExerciseEdge::from_seed(self.seed, &space, self.world);
        let (start, goal) = start_goal(World::Plane);
        let (view, ()) = View2d::new(&mut camera, home).size(size).show(ui, |p| {
            let v = |q: Point| convert::vec2(q.0, q.1);
            let border = Stroke::new(1.5, palette.text);
            let corners = [
                (0.0, 0.0),
                (10.0, 0.0),
                (10.0, 10.0),
                (0.0, 10.0),
                (0.0, 0.0),
            ];
            p.polyline(&corners.map(v), border);
            for o in space.obstacles() {
                draw_obstacle(
                    p,
                    o,
                    Color32::from_rgb(90, 100, 130),
                    Stroke::new(1.0, palette.text),
                );
            }
            vis.draw(p, &|a, b| vec![(v(a), v(b))]);
            p.segment(v(edge.a), v(edge.b), Stroke::new(2.0, EXERCISE_COLOR));
            p.label(v(edge.a), EVec2::new(8.0, -8.0), "A", EXERCISE_COLOR);
            p.label(v(edge.b), EVec2::new(8.0, -8.0), "B", EXERCISE_COLOR);
            for (q, name, color) in [(start, "S", START_COLOR), (goal, "G", GOAL_COLOR)] {
                p.disc(v(q), 6.0, color, Stroke::new(1.0, Color32::BLACK));
                p.label(v(q), EVec2::new(10.0, 10.0), name, color);
            }
            p.overlay_text(Align2::RIGHT_BOTTOM, "Plane · point robot", palette.text);
        });
        if view.camera_changed {
            self.camera = Some(camera);
        }
    }

    fn arm_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = Camera2d::new(Vec2::ZERO, 2.3);
        let mut camera = self.work_camera.unwrap_or(home);
        let k = self.shown_steps();
        let q = {
            let vis = self.visible(k);
            match vis.path() {
                Some(points) => Self::path_at(points, self.motion_t),
                None => start_goal(World::Arm).0,
            }
        };
        let space = self.space();
        let arm = arm_points(q);
        let (view, ()) = View2d::new(&mut camera, home).size(size).show(ui, |p| {
            p.grid(40.0, palette.grid, palette.grid_axis);
            for o in space.obstacles() {
                draw_obstacle(
                    p,
                    o,
                    Color32::from_rgb(90, 100, 130),
                    Stroke::new(1.0, palette.text),
                );
            }
            let (s, g) = start_goal(World::Arm);
            for (c, color) in [(s, START_COLOR), (g, GOAL_COLOR)] {
                let pts = arm_points(c).map(|(x, y)| convert::vec2(x, y));
                p.polyline(&pts, Stroke::new(1.5, color));
            }
            let pts = arm.map(|(x, y)| convert::vec2(x, y));
            p.ground(Vec2::ZERO, 12.0, palette.base);
            for w in pts.windows(2) {
                p.link(
                    w[0],
                    w[1],
                    12.0,
                    palette.link,
                    Stroke::new(1.0, palette.link_outline),
                );
            }
            for &pt in &pts[..2] {
                p.disc(
                    pt,
                    5.0,
                    palette.joint,
                    Stroke::new(1.0, palette.link_outline),
                );
            }
            p.disc(
                pts[2],
                4.0,
                palette.tip,
                Stroke::new(1.0, palette.link_outline),
            );
            p.overlay_text(
                Align2::LEFT_TOP,
                "Workspace · start green, goal yellow",
                palette.text,
            );
        });
        if view.camera_changed {
            self.work_camera = Some(camera);
        }
    }

    fn cspace_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        #[expect(clippy::cast_precision_loss, reason = "N = 128")]
        let nf = RESOLUTION as f32;
        let home = Camera2d::new(Vec2::new(0.45 * nf, -0.55 * nf), 0.6 * nf);
        let mut camera = self.camera.unwrap_or(home);
        let k = self.shown_steps();
        let space = self.space();
        let edge = ExerciseEdge::from_seed(self.seed, &space, self.world);
        let motion_q = self
            .visible(k)
            .path()
            .map(|points| Self::path_at(points, self.motion_t));
        let vis = self.visible(k);
        let Some(picture) = &self.picture else {
            return;
        };
        let (s, g) = start_goal(World::Arm);
        let (out, ()) = CellGrid::new("sp_grid", &mut camera, home).size(size).show(
            ui,
            &picture.colors,
            picture.version,
            |p| {
                for (kk, deg) in [-180, -90, 0, 90, 180].into_iter().enumerate() {
                    #[expect(clippy::cast_precision_loss, reason = "kk ≤ 4")]
                    let frac = kk as f32 / 4.0;
                    p.label(
                        Vec2::new(frac * nf, -nf),
                        EVec2::new(0.0, 14.0),
                        &format!("{deg}°"),
                        palette.text,
                    );
                    p.label(
                        Vec2::new(0.0, -nf + frac * nf),
                        EVec2::new(-24.0, 0.0),
                        &format!("{deg}°"),
                        palette.text,
                    );
                }
                p.label(
                    Vec2::new(nf / 2.0, -nf),
                    EVec2::new(0.0, 30.0),
                    "θ1 →",
                    palette.text,
                );
                p.label(
                    Vec2::new(0.0, -0.375 * nf),
                    EVec2::new(-26.0, 0.0),
                    "θ2 ↑",
                    palette.text,
                );
                vis.draw(p, &torus_pieces);
                for (a, b) in torus_pieces(edge.a, edge.b) {
                    p.segment(a, b, Stroke::new(2.0, EXERCISE_COLOR));
                }
                p.label(c_world(edge.a), EVec2::new(8.0, -8.0), "A", EXERCISE_COLOR);
                p.label(c_world(edge.b), EVec2::new(8.0, -8.0), "B", EXERCISE_COLOR);
                for (q, name, color) in [(s, "S", START_COLOR), (g, "G", GOAL_COLOR)] {
                    p.disc(c_world(q), 6.0, color, Stroke::new(1.0, Color32::BLACK));
                    p.label(c_world(q), EVec2::new(10.0, 10.0), name, color);
                }
                if let Some(q) = motion_q {
                    p.disc(
                        c_world(q),
                        5.0,
                        palette.tip,
                        Stroke::new(2.0, Color32::BLACK),
                    );
                }
                p.overlay_text(Align2::RIGHT_BOTTOM, "C-space (θ1, θ2)", palette.text);
            },
        );
        if out.camera_changed {
            self.camera = Some(camera);
        }
    }
}

/// The part of a trace drawn at step count `k`.
struct Visible<'a> {
    trace: Option<&'a SamplingTrace>,
    k: usize,
}

impl Visible<'_> {
    fn path(&self) -> Option<&[Point]> {
        let t = self.trace?;
        t.found_at.filter(|&f| f <= self.k)?;
        t.path.as_ref().map(|p| p.points.as_slice())
    }

    /// Draws samples, edges, nodes and the path; `pieces` maps an edge to world segments.
    fn draw(&self, p: &Painter2d, pieces: &dyn Fn(Point, Point) -> Vec<(Vec2, Vec2)>) {
        let Some(t) = self.trace else { return };
        let k = self.k;
        // Clip to the square (edges cut at ±180° poke out of it by half a step).
        let sample_color = Color32::from_gray(150);
        let mut last = None;
        for &(step, q) in t.samples.iter().take_while(|s| s.0 <= k) {
            last = Some((step, q));
            for (a, _) in pieces(q, q) {
                p.disc(a, 1.5, sample_color, Stroke::NONE);
            }
        }
        for e in t.edges.iter().take_while(|e| e.step <= k) {
            let stroke = Stroke::new(1.2, TREE_COLORS[usize::from(e.tree.min(1))]);
            for (a, b) in pieces(e.from, e.to) {
                p.segment(a, b, stroke);
            }
        }
        for n in t.nodes.iter().take_while(|n| n.step <= k) {
            for (a, _) in pieces(n.point, n.point) {
                p.disc(
                    a,
                    2.0,
                    TREE_COLORS[usize::from(n.tree.min(1))],
                    Stroke::NONE,
                );
            }
        }
        if let Some((_, q)) = last {
            for (a, _) in pieces(q, q) {
                p.disc(
                    a,
                    4.0,
                    Color32::TRANSPARENT,
                    Stroke::new(1.5, Color32::WHITE),
                );
            }
        }
        if let Some(points) = self.path() {
            let stroke = Stroke::new(3.0, PATH_COLOR);
            for w in points.windows(2) {
                for (a, b) in pieces(w[0], w[1]) {
                    p.segment(a, b, stroke);
                }
            }
        }
    }
}

/// The arm's base, elbow and tip at `q` (links of 1 m).
fn arm_points(q: Point) -> [Point; 3] {
    let e = (q.0.cos(), q.0.sin());
    [
        (0.0, 0.0),
        e,
        (e.0 + (q.0 + q.1).cos(), e.1 + (q.0 + q.1).sin()),
    ]
}

/// The world point of configuration `q` (radians) in the C-space picture.
fn c_world(q: Point) -> Vec2 {
    cspace_view::c_world(RESOLUTION, q.0, q.1)
}

/// The shortest motion from `a` to `b` on the torus as C-space picture segments.
fn torus_pieces(a: Point, b: Point) -> Vec<(Vec2, Vec2)> {
    cspace_view::torus_pieces(RESOLUTION, a, b)
}

fn parse_count(v: &str, range: &RangeInclusive<usize>, what: &str) -> Result<usize, String> {
    v.trim()
        .parse::<usize>()
        .ok()
        .filter(|n| range.contains(n))
        .ok_or_else(|| {
            format!(
                "{what} must be a whole number from {} to {}",
                range.start(),
                range.end()
            )
        })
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
            return self.playing || self.motion_playing;
        }
        if self.playing {
            let total = self.trace().map_or(0, |t| t.steps);
            #[expect(clippy::cast_precision_loss, reason = "at most a few thousand steps")]
            let rate = (total as f64 / PLAY_SECS).max(5.0);
            self.play_pos += rate * dt_secs.min(0.5);
            #[expect(
                clippy::cast_possible_truncation,
                clippy::cast_sign_loss,
                reason = "play_pos is within 0..=total"
            )]
            let k = self.play_pos.floor() as usize;
            if k >= total {
                self.playing = false;
                self.set_shown(None);
            } else {
                self.shown = Some(k);
            }
        }
        if self.motion_playing {
            self.motion_t = (self.motion_t + dt_secs.min(0.5) / MOTION_SECS).min(1.0);
            if self.motion_t >= 1.0 {
                self.motion_playing = false;
            }
        }
        self.playing || self.motion_playing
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
        let d = Self::default();
        let mut out = Vec::new();
        let mut push = |key: &str, value: String, default: String| {
            if value != default {
                out.push((key.to_owned(), value));
            }
        };
        push(
            "planner",
            PLANNERS[planner_index(self.planner)].1.to_owned(),
            PLANNERS[planner_index(d.planner)].1.to_owned(),
        );
        push(
            "world",
            self.world.slug().to_owned(),
            d.world.slug().to_owned(),
        );
        push(
            "obs",
            self.preset.slug().to_owned(),
            d.preset.slug().to_owned(),
        );
        push("pseed", self.plan_seed.to_string(), d.plan_seed.to_string());
        push(
            "eps",
            format_number(self.step_size, 3),
            format_number(d.step_size, 3),
        );
        push("n", self.samples.to_string(), d.samples.to_string());
        push("k", self.neighbours.to_string(), d.neighbours.to_string());
        if let Some(k) = self.shown {
            out.push(("it".to_owned(), k.to_string()));
        }
        if self.seed != d.seed {
            out.push((SEED_KEY.to_owned(), self.seed.to_string()));
        }
        out
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(p) = read_param(query, "planner", &mut issues, |v| {
            PLANNERS
                .iter()
                .find(|e| e.1 == v.trim())
                .map(|e| e.0)
                .ok_or_else(|| "the planner must be rrt, connect or prm".to_owned())
        }) {
            self.planner = p;
        }
        if let Some(w) = read_param(query, "world", &mut issues, |v| {
            [World::Plane, World::Arm]
                .into_iter()
                .find(|w| w.slug() == v.trim())
                .ok_or_else(|| "the world must be plane or arm".to_owned())
        }) {
            self.world = w;
        }
        if let Some(p) = read_param(query, "obs", &mut issues, |v| {
            Preset::ALL
                .into_iter()
                .find(|p| p.slug() == v.trim())
                .ok_or_else(|| "the obstacle preset must be circles, narrow or wall".to_owned())
        }) {
            self.preset = p;
        }
        if let Some(s) = read_param(query, "pseed", &mut issues, |v| {
            parse_seed(v).map_err(|e| e.replace("exercise", "planner"))
        }) {
            self.plan_seed = s;
        }
        if let Some(e) = read_param(query, "eps", &mut issues, |v| {
            parse_number(v, STEP_RANGE).map_err(|e| format!("step size: {e}"))
        }) {
            self.step_size = e;
        }
        if let Some(n) = read_param(query, "n", &mut issues, |v| {
            parse_count(v, &SAMPLES_RANGE, "the number of samples")
        }) {
            self.samples = n;
        }
        if let Some(k) = read_param(query, "k", &mut issues, |v| {
            parse_count(v, &NEIGHBOURS_RANGE, "the number of neighbours")
        }) {
            self.neighbours = k;
        }
        if let Some(k) = read_param(query, "it", &mut issues, |v| {
            parse_count(v, &(0..=MAX_SHOWN), "the step shown")
        }) {
            self.shown = Some(k);
            #[expect(clippy::cast_precision_loss, reason = "k ≤ MAX_SHOWN")]
            let pos = k as f64;
            self.play_pos = pos;
        }
        read_seed(query, &mut self.seed, &mut issues);
        issues
    }
}
