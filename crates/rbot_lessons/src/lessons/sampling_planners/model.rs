//! What the lesson computes with `rbot_core`: the worlds and their obstacle presets, the sampled
//! space, the recorded run of the planner (computed once per setting with
//! `planning::sampling::trace`, the growth history, equal to the planners' own result), the C-space
//! picture and grid optimum of the arm world, and the arm's configuration along the found path.

use egui::Color32;
use rbot_core::angles::wrap_to_pi;
use rbot_core::planning::cspace::{CSpace, Obstacle};
use rbot_core::planning::grid::Connectivity;
use rbot_core::planning::sampling::{
    ArmSpace, Plane, Planner, Point, SampleSpace, SamplingParams, SamplingTrace, trace,
};
use rbot_core::planning::{Algorithm, Heuristic};
use rbot_scene::cell_grid::CellColors;

use super::{RESOLUTION, SamplingPlanners};
use crate::lessons::configuration_space::Preset as ArmPreset;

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
            // The arm's scenes are those of the `configuration_space` lesson.
            (World::Arm, Self::Circles) => ArmPreset::TwoCircles.obstacles(),
            (World::Arm, Self::Narrow) => ArmPreset::NarrowPassage.obstacles(),
            (World::Arm, Self::Wall) => ArmPreset::Wall.obstacles(),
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

    pub(super) fn sample(&self, u: Point) -> Point {
        match self {
            Self::Plane(s) => s.sample(u),
            Self::Arm(s) => s.sample(u),
        }
    }

    pub(super) fn steer(&self, a: Point, b: Point, step: f64) -> Point {
        match self {
            Self::Plane(s) => s.steer(a, b, step),
            Self::Arm(s) => s.steer(a, b, step),
        }
    }

    pub(super) fn obstacles(&self) -> &[Obstacle] {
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

/// The recorded run of one setting.
pub(super) struct Cached {
    key: TraceKey,
    pub(super) trace: Option<SamplingTrace>,
}

/// What a recorded run depends on: planner, world, preset, planner seed, step size (bits), samples
/// and neighbours.
type TraceKey = (Planner, World, Preset, u64, u64, usize, usize);

/// The arm world's C-space picture and grid optimum, for one preset.
pub(super) struct ArmPicture {
    preset: Preset,
    pub(super) colors: CellColors,
    pub(super) version: u64,
    optimum: Option<f64>,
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
        self.seed.get()
    }

    /// Whether the growth is playing.
    pub fn is_playing(&self) -> bool {
        self.playback.is_playing()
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
        self.ensure_trace();
        self.playback.position
    }

    /// How many steps the recorded run has (0 without a run).
    pub(super) fn total_steps(&mut self) -> usize {
        self.trace().map_or(0, |t| t.steps)
    }

    /// How many steps the run of the current settings has, if it is recorded already (0 without a
    /// run).
    pub(super) fn recorded_steps(&self) -> Option<usize> {
        self.cached
            .as_ref()
            .filter(|c| c.key == self.trace_key())
            .map(|c| c.trace.as_ref().map_or(0, |t| t.steps))
    }

    /// The grid optimum (A* on the 128 × 128 C-space, 8-connected) in the arm world.
    pub fn grid_optimum(&mut self) -> Option<f64> {
        self.ensure_picture();
        self.picture.as_ref().and_then(|p| p.optimum)
    }

    fn trace_key(&self) -> TraceKey {
        (
            self.planner,
            self.world,
            self.preset,
            self.plan_seed,
            self.step_size.to_bits(),
            self.samples,
            self.neighbours,
        )
    }

    /// Records the run of the current settings unless it is recorded already, and keeps the replay
    /// within it.
    pub(super) fn ensure_trace(&mut self) {
        let key = self.trace_key();
        if !self.cached.as_ref().is_some_and(|c| c.key == key) {
            let trace = self.space().run(self.planner, &self.params(), self.world);
            self.cached = Some(Cached { key, trace });
        }
        let total = self.recorded_steps().unwrap_or(0);
        self.playback.clamp(total);
    }

    pub(super) fn ensure_picture(&mut self) {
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

    /// Pauses and shows `k` steps (`None` or more than the run: all of it).
    pub fn set_shown(&mut self, k: Option<usize>) {
        let total = self.total_steps();
        self.playback.seek(k.unwrap_or(total), total);
    }

    /// Presses Play (from the beginning if the whole run is shown) or Pause.
    pub fn toggle_play(&mut self) {
        let total = self.total_steps();
        self.playback.toggle(total);
    }

    /// Shows one more step.
    pub fn step_once(&mut self) {
        let total = self.total_steps();
        self.playback.step_forward(total);
    }

    pub(super) fn changed_settings(&mut self) {
        // The whole run of the new settings, however long it is.
        self.playback.to_end(usize::MAX);
        self.motion.seek(0.0);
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
    pub(super) fn path_at(points: &[Point], t: f64) -> Point {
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
}

/// The arm's base, elbow and tip at `q` (links of 1 m).
pub(super) fn arm_points(q: Point) -> [Point; 3] {
    let e = (q.0.cos(), q.0.sin());
    [
        (0.0, 0.0),
        e,
        (e.0 + (q.0 + q.1).cos(), e.1 + (q.0 + q.1).sin()),
    ]
}
