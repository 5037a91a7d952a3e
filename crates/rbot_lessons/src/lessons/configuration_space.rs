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

use std::f64::consts::PI;
use std::ops::RangeInclusive;

use egui::{Align2, Color32, RichText, Slider, Stroke, Ui, Vec2 as EVec2};
use rbot_core::angles::wrap_to_pi;
use rbot_core::planning::cspace::{CSpace, CSpaceError, CSpacePath, Obstacle, segment_hits};
use rbot_core::planning::grid::Connectivity;
use rbot_core::planning::{Algorithm, Heuristic};
use rbot_scene::cell_grid::{CellColors, CellGrid};
use rbot_scene::glam::Vec2;
use rbot_scene::palette::Palette;
use rbot_scene::{Camera2d, Painter2d, View2d, convert};

use crate::cspace_view::{c_world, clip_to_picture, draw_obstacle};
use crate::exercise::Feedback;
use crate::format;
use crate::layout::{self, SidePanel};
use crate::space::{SEED_KEY, SplitMix64, next_seed, read_seed};
use crate::url_state::{
    ParamIssue, Query, format_list, format_number, parse_number, read_list, read_param,
};
use crate::widgets::{Notice, notice_ui, value_row};
use crate::{Chapter, Lesson};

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

fn algorithm(index: usize) -> Algorithm {
    Algorithm::all(Heuristic::Octile)[index.min(ALGORITHMS.len() - 1)]
}

/// What a click in the C-space sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tool {
    /// Clicking poses the arm (sets the current configuration).
    Pose,
    /// Clicking sets the start configuration.
    Start,
    /// Clicking sets the goal configuration.
    Goal,
}

/// A named obstacle layout.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// Two discs on either side of the base.
    TwoCircles,
    /// Two blocks leaving a narrow gap.
    NarrowPassage,
    /// A wall above the base that the upper arm cannot pass.
    Wall,
}

impl Preset {
    /// All presets, in button order.
    pub const ALL: [Self; 3] = [Self::TwoCircles, Self::NarrowPassage, Self::Wall];

    /// Button text.
    pub fn name(self) -> &'static str {
        match self {
            Self::TwoCircles => "Two circles",
            Self::NarrowPassage => "Narrow passage",
            Self::Wall => "Wall",
        }
    }

    /// The obstacles.
    pub fn obstacles(self) -> Vec<Obstacle> {
        let rect = |x0: f64, y0: f64, x1: f64, y1: f64| {
            Obstacle::Polygon(vec![(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
        };
        match self {
            Self::TwoCircles => vec![
                Obstacle::Circle {
                    center: (1.2, 0.9),
                    radius: 0.3,
                },
                Obstacle::Circle {
                    center: (-0.7, -1.2),
                    radius: 0.35,
                },
            ],
            Self::NarrowPassage => vec![
                rect(0.6, 0.55, 1.9, 1.7),
                rect(0.6, -1.7, 1.9, 0.25),
                Obstacle::Circle {
                    center: (-1.3, 0.2),
                    radius: 0.25,
                },
            ],
            Self::Wall => vec![rect(-0.15, 0.7, 0.15, 2.1)],
        }
    }
}

/// One obstacle as a URL item: `c:x,y,r` or `p:x1,y1,…`.
fn obstacle_to_param(o: &Obstacle) -> String {
    match o {
        Obstacle::Circle { center, radius } => {
            format!("c:{}", format_list([center.0, center.1, *radius], 3))
        }
        Obstacle::Polygon(v) => {
            format!("p:{}", format_list(v.iter().flat_map(|&(x, y)| [x, y]), 3))
        }
    }
}

/// Writes the obstacle list for the URL (`none` when empty).
pub fn obstacles_to_param(obstacles: &[Obstacle]) -> String {
    if obstacles.is_empty() {
        return "none".to_owned();
    }
    obstacles
        .iter()
        .map(obstacle_to_param)
        .collect::<Vec<_>>()
        .join(";")
}

/// Reads an obstacle list written by [`obstacles_to_param`].
///
/// # Errors
/// Which item is wrong and why (unknown kind, bad numbers, too many, not convex).
pub fn obstacles_from_param(value: &str) -> Result<Vec<Obstacle>, String> {
    let value = value.trim();
    if value == "none" {
        return Ok(Vec::new());
    }
    let items: Vec<&str> = value.split(';').collect();
    if items.len() > MAX_OBSTACLES {
        return Err(format!("at most {MAX_OBSTACLES} obstacles"));
    }
    let coord = -COORD_LIMIT..=COORD_LIMIT;
    let mut out = Vec::with_capacity(items.len());
    for (k, item) in items.iter().enumerate() {
        let n = k + 1;
        let (kind, numbers) = item
            .split_once(':')
            .ok_or_else(|| format!("obstacle {n}: write c:x,y,r or p:x1,y1,x2,y2,…"))?;
        let parts: Vec<&str> = numbers.split(',').collect();
        match kind.trim() {
            "c" => {
                if parts.len() != 3 {
                    return Err(format!("obstacle {n}: a circle is c:x,y,r"));
                }
                let x = parse_number(parts[0], coord.clone())
                    .map_err(|e| format!("obstacle {n}: {e}"))?;
                let y = parse_number(parts[1], coord.clone())
                    .map_err(|e| format!("obstacle {n}: {e}"))?;
                let r = parse_number(parts[2], RADIUS_RANGE)
                    .map_err(|e| format!("obstacle {n}, radius: {e}"))?;
                out.push(Obstacle::Circle {
                    center: (x, y),
                    radius: r,
                });
            }
            "p" => {
                if !parts.len().is_multiple_of(2)
                    || parts.len() < 6
                    || parts.len() > 2 * MAX_VERTICES
                {
                    return Err(format!(
                        "obstacle {n}: a polygon has 3 to {MAX_VERTICES} vertices x,y"
                    ));
                }
                let mut v = Vec::with_capacity(parts.len() / 2);
                for pair in parts.chunks(2) {
                    let x = parse_number(pair[0], coord.clone())
                        .map_err(|e| format!("obstacle {n}: {e}"))?;
                    let y = parse_number(pair[1], coord.clone())
                        .map_err(|e| format!("obstacle {n}: {e}"))?;
                    v.push((x, y));
                }
                out.push(Obstacle::Polygon(v));
            }
            _ => {
                return Err(format!(
                    "obstacle {n}: the kind must be c (circle) or p (polygon)"
                ));
            }
        }
    }
    // The core validates the shapes (convexity, winding).
    CSpace::new([1.0, 1.0], 2, out.clone()).map_err(|e| match e {
        CSpaceError::BadObstacle { index, reason } => format!("obstacle {}: {reason}", index + 1),
        other => other.to_string(),
    })?;
    Ok(out)
}

/// The built C-space and its cell colours, for one set of obstacles, lengths and `N`.
struct Built {
    key: (Vec<Obstacle>, [f64; 2], usize),
    space: CSpace,
    colors: CellColors,
    version: u64,
}

/// The last plan, for one C-space version, start, goal and algorithm.
struct Planned {
    key: (u64, (f64, f64), (f64, f64), usize),
    result: Result<Option<CSpacePath>, CSpaceError>,
}

/// The exercise instance of a seed: a configuration in degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExerciseInstance {
    /// `θ1` in degrees (a whole number).
    pub theta1_deg: f64,
    /// `θ2` in degrees (a whole number).
    pub theta2_deg: f64,
}

impl ExerciseInstance {
    /// The instance drawn from `seed`.
    pub fn from_seed(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        #[expect(clippy::cast_precision_loss, reason = "small whole numbers")]
        let (a, b) = (rng.int(-179, 180) as f64, rng.int(-179, 180) as f64);
        Self {
            theta1_deg: a,
            theta2_deg: b,
        }
    }
}

/// The lesson state; see the [module documentation](self) for its URL form.
pub struct ConfigurationSpace {
    obstacles: Vec<Obstacle>,
    lengths: [f64; 2],
    resolution: usize,
    start_deg: (f64, f64),
    goal_deg: (f64, f64),
    algorithm: usize,
    q_deg: (f64, f64),
    t: f64,
    seed: u64,
    tool: Tool,
    playing: bool,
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
            t: 0.0,
            seed: 1,
            tool: Tool::Start,
            playing: false,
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

fn rad(q: (f64, f64)) -> (f64, f64) {
    (q.0.to_radians(), q.1.to_radians())
}

fn deg_wrapped(q: (f64, f64)) -> (f64, f64) {
    (wrap_to_pi(q.0).to_degrees(), wrap_to_pi(q.1).to_degrees())
}

/// Distinct colours for the obstacles (and their C-obstacles).
const OBSTACLE_COLORS: [Color32; MAX_OBSTACLES] = [
    Color32::from_rgb(70, 130, 200),
    Color32::from_rgb(220, 150, 40),
    Color32::from_rgb(150, 90, 200),
    Color32::from_rgb(60, 170, 140),
    Color32::from_rgb(200, 110, 150),
    Color32::from_rgb(140, 150, 60),
    Color32::from_rgb(90, 160, 220),
    Color32::from_rgb(180, 120, 80),
];
const COLLIDING: Color32 = Color32::from_rgb(225, 50, 50);

impl ConfigurationSpace {
    /// The obstacles.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// The current configuration in degrees.
    pub fn configuration_deg(&self) -> (f64, f64) {
        self.q_deg
    }

    /// The start configuration in degrees.
    pub fn start_deg(&self) -> (f64, f64) {
        self.start_deg
    }

    /// The goal configuration in degrees.
    pub fn goal_deg(&self) -> (f64, f64) {
        self.goal_deg
    }

    /// Cells per joint.
    pub fn resolution(&self) -> usize {
        self.resolution
    }

    /// The playback position along the path (0 to 1).
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Whether the motion is playing.
    pub fn is_playing(&self) -> bool {
        self.playing
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The exercise instance of the current seed.
    pub fn exercise_instance(&self) -> ExerciseInstance {
        ExerciseInstance::from_seed(self.seed)
    }

    /// Replaces the obstacles (at most [`MAX_OBSTACLES`]).
    pub fn set_obstacles(&mut self, obstacles: Vec<Obstacle>) {
        self.obstacles = obstacles;
        self.obstacles.truncate(MAX_OBSTACLES);
        self.selected = None;
    }

    /// The C-space of the current scene (built on first use and when the obstacles, the lengths or
    /// `N` change).
    ///
    /// # Errors
    /// The core's reason when the scene is invalid.
    pub fn space(&mut self) -> Result<&CSpace, String> {
        self.ensure_built();
        match &self.built {
            Some(b) => Ok(&b.space),
            None => Err(self
                .build_error
                .clone()
                .unwrap_or_else(|| "no C-space".to_owned())),
        }
    }

    /// The plan between start and goal: `Ok(None)` when no path exists.
    ///
    /// # Errors
    /// Why planning was impossible (start or goal in collision, invalid scene).
    pub fn plan(&mut self) -> Result<Option<CSpacePath>, String> {
        self.ensure_planned();
        match &self.planned {
            Some(p) => p.result.clone().map_err(|e| e.to_string()),
            None => Err(self
                .build_error
                .clone()
                .unwrap_or_else(|| "no C-space".to_owned())),
        }
    }

    fn ensure_built(&mut self) {
        let key = (self.obstacles.clone(), self.lengths, self.resolution);
        if self.built.as_ref().is_some_and(|b| b.key == key) {
            return;
        }
        self.built = None;
        self.planned = None;
        match CSpace::new(self.lengths, self.resolution, self.obstacles.clone()) {
            Ok(space) => {
                let colors = c_obstacle_colors(&space);
                let version = self.next_version;
                self.next_version += 1;
                self.build_error = None;
                self.built = Some(Built {
                    key,
                    space,
                    colors,
                    version,
                });
            }
            Err(e) => self.build_error = Some(e.to_string()),
        }
    }

    fn ensure_planned(&mut self) {
        self.ensure_built();
        let Some(built) = &self.built else {
            self.planned = None;
            return;
        };
        let key = (built.version, self.start_deg, self.goal_deg, self.algorithm);
        if self.planned.as_ref().is_some_and(|p| p.key == key) {
            return;
        }
        let result = built.space.plan(
            rad(self.start_deg),
            rad(self.goal_deg),
            Connectivity::EightNoCornerCut,
            algorithm(self.algorithm),
        );
        self.planned = Some(Planned { key, result });
    }

    fn current_path(&self) -> Option<&CSpacePath> {
        match &self.planned {
            Some(Planned {
                result: Ok(Some(p)),
                ..
            }) => Some(p),
            _ => None,
        }
    }

    /// The configuration (radians, unwrapped between cells) a fraction `t` along the path.
    fn path_at(path: &CSpacePath, t: f64) -> (f64, f64) {
        let n = path.angles.len();
        if n == 0 {
            return (0.0, 0.0);
        }
        #[expect(clippy::cast_precision_loss, reason = "path lengths are small")]
        let s = t.clamp(0.0, 1.0) * (n - 1) as f64;
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "s is within 0..n-1"
        )]
        let k = (s.floor() as usize).min(n - 1);
        #[expect(clippy::cast_precision_loss, reason = "path lengths are small")]
        let f = s - k as f64;
        let a = path.angles[k];
        let b = path.angles[(k + 1).min(n - 1)];
        (
            wrap_to_pi(a.0 + f * wrap_to_pi(b.0 - a.0)),
            wrap_to_pi(a.1 + f * wrap_to_pi(b.1 - a.1)),
        )
    }

    fn set_t(&mut self, t: f64) {
        self.t = t.clamp(0.0, 1.0);
        if let Some(path) = self.current_path() {
            let q = Self::path_at(path, self.t);
            self.q_deg = deg_wrapped(q);
        }
    }

    /// Moves the playback to `t` (0 to 1) along the path, posing the arm there.
    pub fn set_time(&mut self, t: f64) {
        self.ensure_planned();
        if t.is_finite() {
            self.set_t(t);
        }
    }

    /// Presses Play (from the start if the motion had ended) or Pause.
    pub fn toggle_play(&mut self) {
        if self.playing {
            self.playing = false;
        } else if self.current_path().is_some() {
            if self.t >= 1.0 {
                self.set_t(0.0);
            }
            self.playing = true;
        }
    }

    fn play_secs(&self) -> f64 {
        #[expect(clippy::cast_precision_loss, reason = "path lengths are small")]
        self.current_path().map_or(MIN_PLAY_SECS, |p| {
            (0.02 * p.angles.len() as f64).max(MIN_PLAY_SECS)
        })
    }

    fn add_circle(&mut self) {
        if self.obstacles.len() >= MAX_OBSTACLES {
            return;
        }
        let spots = [
            (1.3, -0.6),
            (-1.2, 0.8),
            (0.2, 1.6),
            (0.0, -1.6),
            (1.6, 1.2),
            (-1.6, -0.4),
            (-0.8, 1.6),
            (1.0, -1.5),
        ];
        let center = spots[self.obstacles.len() % spots.len()];
        self.obstacles.push(Obstacle::Circle {
            center,
            radius: 0.25,
        });
        self.selected = Some(self.obstacles.len() - 1);
    }

    fn remove_obstacle(&mut self) {
        let k = self
            .selected
            .filter(|&k| k < self.obstacles.len())
            .or(self.obstacles.len().checked_sub(1));
        if let Some(k) = k {
            self.obstacles.remove(k);
        }
        self.selected = None;
    }

    /// Moves obstacle `k` by `(dx, dy)`, keeping it within `±COORD_LIMIT`.
    pub fn move_obstacle(&mut self, k: usize, dx: f64, dy: f64) {
        let Some(o) = self.obstacles.get_mut(k) else {
            return;
        };
        let (dx, dy) = (
            if dx.is_finite() { dx } else { 0.0 },
            if dy.is_finite() { dy } else { 0.0 },
        );
        let points: Vec<(f64, f64)> = match o {
            Obstacle::Circle { center, .. } => vec![*center],
            Obstacle::Polygon(v) => v.clone(),
        };
        let clamp_d = |d: f64, values: &mut dyn Iterator<Item = f64>| {
            let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
            d.clamp(-COORD_LIMIT - lo, COORD_LIMIT - hi)
        };
        let dx = clamp_d(dx, &mut points.iter().map(|p| p.0));
        let dy = clamp_d(dy, &mut points.iter().map(|p| p.1));
        match o {
            Obstacle::Circle { center, .. } => {
                center.0 += dx;
                center.1 += dy;
            }
            Obstacle::Polygon(v) => {
                for p in v.iter_mut() {
                    p.0 += dx;
                    p.1 += dy;
                }
            }
        }
    }

    fn reach(&self) -> f64 {
        self.lengths[0] + self.lengths[1]
    }

    fn work_home(&self) -> Camera2d {
        Camera2d::new(Vec2::ZERO, convert::f(1.15 * self.reach().max(0.5)))
    }

    fn c_home(&self) -> Camera2d {
        #[expect(clippy::cast_precision_loss, reason = "N ≤ 256")]
        let n = self.resolution as f32;
        Camera2d::new(Vec2::new(0.45 * n, -0.55 * n), 0.6 * n)
    }

    // ---- UI -------------------------------------------------------------------------------------

    fn intro_ui(ui: &mut Ui) {
        ui.label(
            "A configuration of this arm is the pair of joint angles (θ1, θ2). Every pair is one \
             point of the C-space square next to the arm; its left and right edges are the same angle \
             (−180° = 180°), and so are its top and bottom, so it is really a torus. A point is \
             coloured when the arm in that pose touches an obstacle: that region is the obstacle's \
             image in C-space, the C-obstacle. Planning a collision-free motion of the arm is \
             planning a path for a single point among the C-obstacles.",
        );
    }

    fn controls_ui(&mut self, ui: &mut Ui) {
        ui.spacing_mut().slider_width = (ui.available_width() - 150.0).clamp(100.0, 220.0);
        ui.label(RichText::new("Configuration").strong());
        let (mut a, mut b) = self.q_deg;
        let r1 = ui.add(
            Slider::new(&mut a, ANGLE_RANGE_DEG)
                .text("θ1")
                .suffix("°")
                .max_decimals(1),
        );
        let r2 = ui.add(
            Slider::new(&mut b, ANGLE_RANGE_DEG)
                .text("θ2")
                .suffix("°")
                .max_decimals(1),
        );
        if (r1.changed() || r2.changed()) && a.is_finite() && b.is_finite() {
            self.q_deg = deg_wrapped(rad((a, b)));
            self.playing = false;
        }
        ui.label(RichText::new("Link lengths").strong());
        for i in 0..2 {
            ui.add(
                Slider::new(&mut self.lengths[i], LENGTH_RANGE)
                    .text(format!("l{}", i + 1))
                    .suffix(" m")
                    .max_decimals(2),
            );
        }

        ui.add_space(4.0);
        ui.label(RichText::new("Obstacles").strong()).on_hover_text(
            "Drag an obstacle in the workspace to move it; right-drag pans the view.",
        );
        ui.horizontal_wrapped(|ui| {
            for preset in Preset::ALL {
                if ui.button(preset.name()).clicked() {
                    self.set_obstacles(preset.obstacles());
                }
            }
        });
        ui.horizontal_wrapped(|ui| {
            if ui
                .add_enabled(
                    self.obstacles.len() < MAX_OBSTACLES,
                    egui::Button::new("Add circle"),
                )
                .clicked()
            {
                self.add_circle();
            }
            if ui
                .add_enabled(!self.obstacles.is_empty(), egui::Button::new("Remove"))
                .on_hover_text("Removes the obstacle last dragged, or the last one")
                .clicked()
            {
                self.remove_obstacle();
            }
        });
        ui.horizontal(|ui| {
            ui.label("Cells per joint N:");
            for n in RESOLUTIONS {
                ui.selectable_value(&mut self.resolution, n, n.to_string());
            }
        });

        ui.add_space(4.0);
        ui.label(RichText::new("Planning").strong());
        ui.horizontal(|ui| {
            ui.label("Click in C-space sets:");
            ui.selectable_value(&mut self.tool, Tool::Start, "Start");
            ui.selectable_value(&mut self.tool, Tool::Goal, "Goal");
            ui.selectable_value(&mut self.tool, Tool::Pose, "Pose");
        });
        let before = self.algorithm;
        egui::ComboBox::from_label("Algorithm")
            .selected_text(ALGORITHMS[self.algorithm].1)
            .show_ui(ui, |ui| {
                for (k, (_, name)) in ALGORITHMS.iter().enumerate() {
                    ui.selectable_value(&mut self.algorithm, k, *name);
                }
            });
        if before != self.algorithm {
            self.playing = false;
        }
        ui.horizontal(|ui| {
            if ui
                .button("Start here")
                .on_hover_text("Start = current configuration")
                .clicked()
            {
                self.start_deg = self.q_deg;
            }
            if ui
                .button("Goal here")
                .on_hover_text("Goal = current configuration")
                .clicked()
            {
                self.goal_deg = self.q_deg;
            }
        });
    }

    fn plan_ui(&mut self, ui: &mut Ui) {
        self.ensure_planned();
        let result = match &self.planned {
            Some(p) => p.result.clone(),
            None => return,
        };
        egui::Grid::new("cs_plan").num_columns(2).show(ui, |ui| {
            value_row(
                ui,
                "start",
                &pair_text(self.start_deg),
                "The start configuration (θ1, θ2)",
            );
            value_row(
                ui,
                "goal",
                &pair_text(self.goal_deg),
                "The goal configuration (θ1, θ2)",
            );
        });
        match result {
            Err(CSpaceError::InCollision(a, b)) => {
                let which = if (a, b) == rad(self.start_deg) {
                    "start"
                } else {
                    "goal"
                };
                notice_ui(
                    ui,
                    Notice::Error,
                    &format!(
                        "The {which} configuration {} is in a C-obstacle: the arm touches an \
                         obstacle there. Pick a free cell for it.",
                        pair_text(deg_wrapped((a, b)))
                    ),
                );
            }
            Err(e) => {
                notice_ui(ui, Notice::Error, &e.to_string());
            }
            Ok(None) => {
                notice_ui(
                    ui,
                    Notice::Warning,
                    "No path: the start and the goal lie in different free regions of the C-space \
                     (even going round through ±180°), so no collision-free motion joins them at \
                     this resolution.",
                );
            }
            Ok(Some(path)) => {
                let wraps = path
                    .angles
                    .windows(2)
                    .any(|w| (w[1].0 - w[0].0).abs() > PI || (w[1].1 - w[0].1).abs() > PI);
                egui::Grid::new("cs_path").num_columns(2).show(ui, |ui| {
                    value_row(
                        ui,
                        "path cells",
                        &path.cells.len().to_string(),
                        "Cells visited from start to goal",
                    );
                    value_row(
                        ui,
                        "joint-space length",
                        &format::degrees(path.cost),
                        "Sum of the joint-space steps (one cell Δ orthogonally, √2 Δ diagonally)",
                    );
                    value_row(
                        ui,
                        "crosses ±180°",
                        if wraps { "yes" } else { "no" },
                        "Whether the path goes round through the edge of the square",
                    );
                });
                ui.horizontal(|ui| {
                    let text = if self.playing { "Pause" } else { "Play" };
                    if ui.button(text).clicked() {
                        self.toggle_play();
                    }
                    let mut t = self.t;
                    if ui
                        .add(Slider::new(&mut t, 0.0..=1.0).text("t").max_decimals(3))
                        .changed()
                    {
                        self.playing = false;
                        self.set_t(t);
                    }
                });
            }
        }
    }

    fn collision_ui(&mut self, ui: &mut Ui) {
        let (a, b) = rad(self.q_deg);
        let Ok(space) = self.space() else { return };
        let hit = space.collides(a, b);
        let blocked_pct = 100.0 * space.blocked_fraction();
        egui::Grid::new("cs_values").num_columns(2).show(ui, |ui| {
            value_row(
                ui,
                "arm",
                if hit { "in collision" } else { "free" },
                "Whether a link of the arm at the current configuration touches an obstacle",
            );
            value_row(
                ui,
                "C-obstacle share",
                &format!("{blocked_pct:.1} %"),
                "Share of the cells whose centre configuration collides",
            );
        });
    }

    fn exercise_ui(&mut self, ui: &mut Ui) {
        let inst = self.exercise_instance();
        let answer = {
            let Ok(space) = self.space() else { return };
            space.collides(inst.theta1_deg.to_radians(), inst.theta2_deg.to_radians())
        };
        ui.group(|ui| {
            ui.set_width(ui.available_width());
            ui.label(RichText::new("Exercise").strong());
            ui.label(format!(
                "With the obstacles shown, is the configuration θ1 = {}°, θ2 = {}° in collision? \
                 Read it off the C-space (θ1 across, θ2 up) before posing the arm.",
                format_number(inst.theta1_deg, 0),
                format_number(inst.theta2_deg, 0)
            ));
            let mut said = None;
            ui.horizontal_wrapped(|ui| {
                if ui.button("In collision").clicked() {
                    said = Some(true);
                }
                if ui.button("Free").clicked() {
                    said = Some(false);
                }
                if ui.button("New exercise").clicked() {
                    self.seed = next_seed(self.seed);
                    self.exercise = None;
                }
            });
            if let Some(said) = said {
                let how = if answer {
                    "a link of the arm touches an obstacle there, so the point is inside a \
                     C-obstacle"
                } else {
                    "neither link touches an obstacle, so the point is in free C-space"
                };
                self.exercise = Some(if said == answer {
                    Feedback::Correct(format!("Yes: {how}."))
                } else {
                    Feedback::Incorrect(
                        "Find the point in the C-space picture (hover there to see the arm), or \
                         set the sliders to it and look at the links."
                            .to_owned(),
                    )
                });
            }
            crate::exercise::feedback_ui(ui, self.exercise.as_ref());
        });
    }

    fn views_ui(&mut self, ui: &mut Ui, side_by_side: bool) {
        self.ensure_planned();
        if let Some(e) = &self.build_error {
            notice_ui(ui, Notice::Error, &format!("The scene is invalid: {e}"));
            return;
        }
        let avail = ui.available_size();
        if side_by_side {
            let w = ((avail.x - 12.0) / 2.0).max(150.0);
            let h = w.min(avail.y - 8.0).max(150.0);
            ui.horizontal(|ui| {
                self.workspace_ui(ui, EVec2::new(w, h));
                self.cspace_ui(ui, EVec2::new(w, h));
            });
            Self::legend_ui(ui);
        } else {
            let w = avail.x;
            let h = (0.85 * w).clamp(220.0, 440.0);
            self.workspace_ui(ui, EVec2::new(w, h));
            self.cspace_ui(ui, EVec2::new(w, h));
            Self::legend_ui(ui);
        }
    }

    fn legend_ui(ui: &mut Ui) {
        ui.with_layout(egui::Layout::top_down(egui::Align::Min), |ui| {
            ui.label(
                "Each C-obstacle has the colour of its obstacle; an obstacle turns red while the arm \
                touches it. In C-space the white line is the planned path (it leaves through one \
                edge and comes back through the opposite one when it goes round through ±180°), S \
                and G are the start and goal, and the ringed dot is the arm's configuration. Hover \
                the C-space to see a faint arm in that pose; click to set the start, the goal or the \
                pose (the tool above).",
            );
        });
    }

    fn workspace_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = self.work_home();
        let mut camera = self.work_camera.unwrap_or(home);
        let Some(built) = &self.built else { return };
        let space = &built.space;
        let q = rad(self.q_deg);
        let arm = space.arm_points(q.0, q.1);
        let ghost = self.hovered_q.map(|(a, b)| space.arm_points(a, b));
        let ghost_hit = self.hovered_q.is_some_and(|(a, b)| space.collides(a, b));
        let obstacles = &self.obstacles;
        let reach = convert::f(self.reach());
        let (view, ()) = View2d::new(&mut camera, home)
            .size(size)
            .primary_drag_pans(false)
            .show(ui, |p| {
                p.grid(40.0, palette.grid, palette.grid_axis);
                p.dashed_circle(Vec2::ZERO, reach, Stroke::new(1.0, palette.workspace), 6.0);
                for (k, o) in obstacles.iter().enumerate() {
                    let hit = segment_hits(arm[0], arm[1], o) || segment_hits(arm[1], arm[2], o);
                    let fill = if hit { COLLIDING } else { OBSTACLE_COLORS[k] };
                    draw_obstacle(p, o, fill, Stroke::new(1.0, palette.link_outline));
                }
                if let Some(g) = ghost {
                    let c = if ghost_hit {
                        Color32::from_rgba_unmultiplied(225, 50, 50, 110)
                    } else {
                        Color32::from_rgba_unmultiplied(200, 200, 200, 90)
                    };
                    draw_arm(p, &g, c, Stroke::new(1.0, c), &palette, false);
                }
                draw_arm(
                    p,
                    &arm,
                    palette.link,
                    Stroke::new(1.0, palette.link_outline),
                    &palette,
                    true,
                );
                p.overlay_text(
                    Align2::LEFT_TOP,
                    "Workspace · drag an obstacle to move it",
                    palette.text,
                );
            });
        if view.camera_changed {
            self.work_camera = Some(camera);
        }
        self.drawn[0] = Some((view.response.rect, camera));
        let response = &view.response;
        let origin = ui.input(|i| i.pointer.press_origin()).map(|o| {
            camera
                .screen_from_world(response.rect)
                .inverse()
                .transform_point2(Vec2::new(o.x, o.y))
        });
        if response.drag_started_by(egui::PointerButton::Primary)
            && let Some(w) = origin
        {
            let pt = (f64::from(w.x), f64::from(w.y));
            self.dragging = self
                .obstacles
                .iter()
                .rposition(|o| segment_hits(pt, pt, o))
                .map(|k| (k, w));
            self.selected = self.dragging.map(|d| d.0).or(self.selected);
        }
        if let Some((k, last)) = self.dragging {
            if response.dragged_by(egui::PointerButton::Primary) {
                if let Some(w) = view.hover_world {
                    let d = w - last;
                    self.move_obstacle(k, f64::from(d.x), f64::from(d.y));
                    self.dragging = Some((k, w));
                }
            } else {
                self.dragging = None;
            }
        }
    }

    fn cspace_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = self.c_home();
        let mut camera = self.c_camera.unwrap_or(home);
        let Some(built) = &self.built else { return };
        let n = built.space.resolution();
        let path = self.current_path();
        let marks = [
            (self.start_deg, "S", Color32::from_rgb(60, 200, 90)),
            (self.goal_deg, "G", Color32::from_rgb(240, 200, 60)),
        ];
        let q = self.q_deg;
        let (out, ()) = CellGrid::new("cs_grid", &mut camera, home).size(size).show(
            ui,
            &built.colors,
            built.version,
            |p| {
                let to_w = |a: f64, b: f64| c_world(n, a, b);
                #[expect(clippy::cast_precision_loss, reason = "N ≤ 256")]
                let nf = n as f32;
                let bottom = -nf;
                // Axes: ticks every 90° (−180° and 180° are the two edges).
                for (k, deg) in [-180, -90, 0, 90, 180].into_iter().enumerate() {
                    #[expect(clippy::cast_precision_loss, reason = "k ≤ 4")]
                    let frac = k as f32 / 4.0;
                    let (x, y) = (frac * nf, bottom + frac * nf);
                    p.segment(
                        Vec2::new(x, bottom),
                        Vec2::new(x, bottom - 0.02 * nf),
                        Stroke::new(1.0, palette.text),
                    );
                    p.label(
                        Vec2::new(x, bottom),
                        EVec2::new(0.0, 14.0),
                        &format!("{deg}°"),
                        palette.text,
                    );
                    p.segment(
                        Vec2::new(0.0, y),
                        Vec2::new(-0.02 * nf, y),
                        Stroke::new(1.0, palette.text),
                    );
                    p.label(
                        Vec2::new(0.0, y),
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
                if let Some(path) = path {
                    let stroke = Stroke::new(2.5, Color32::WHITE);
                    for piece in split_at_wrap(&path.angles, n) {
                        p.polyline(&piece, stroke);
                    }
                }
                for ((a, b), name, color) in marks {
                    let w = to_w(a.to_radians(), b.to_radians());
                    p.disc(w, 6.0, color, Stroke::new(1.0, Color32::BLACK));
                    p.label(w, EVec2::new(10.0, -10.0), name, color);
                }
                let w = to_w(q.0.to_radians(), q.1.to_radians());
                p.disc(w, 5.0, palette.tip, Stroke::new(2.0, Color32::BLACK));
                p.overlay_text(Align2::RIGHT_BOTTOM, "C-space (θ1, θ2)", palette.text);
            },
        );
        if out.camera_changed {
            self.c_camera = Some(camera);
        }
        self.drawn[1] = Some((out.response.rect, camera));
        let hovered = out
            .hovered
            .map(|(row, col)| built.space.centre((col, n - 1 - row)));
        if hovered != self.hovered_q {
            self.hovered_q = hovered;
            ui.ctx().request_repaint();
        }
        if out.response.clicked()
            && let Some(h) = hovered
        {
            let d = deg_wrapped(h);
            match self.tool {
                Tool::Start => self.start_deg = d,
                Tool::Goal => self.goal_deg = d,
                Tool::Pose => {
                    self.q_deg = d;
                    self.playing = false;
                }
            }
        }
    }

    /// Where the workspace point `(x, y)` was on screen in the last frame drawn.
    pub fn screen_of_point(&self, x: f64, y: f64) -> Option<egui::Pos2> {
        let (rect, camera) = self.drawn[0]?;
        let s = camera
            .screen_from_world(rect)
            .transform_point2(convert::vec2(x, y));
        Some(egui::pos2(s.x, s.y))
    }

    /// Where the configuration `(θ1, θ2)` (degrees) was in the C-space view in the last frame drawn.
    pub fn screen_of_configuration(&self, theta1_deg: f64, theta2_deg: f64) -> Option<egui::Pos2> {
        let (rect, camera) = self.drawn[1]?;
        let w = c_world(
            self.resolution,
            theta1_deg.to_radians(),
            theta2_deg.to_radians(),
        );
        let s = camera.screen_from_world(rect).transform_point2(w);
        Some(egui::pos2(s.x, s.y))
    }

    /// Sets the tool used by clicks in the C-space.
    pub fn set_tool(&mut self, tool: Tool) {
        self.tool = tool;
    }
}

/// The path's world polyline, cut where a step crosses ±180°: each crossing step is drawn as two
/// pieces, out to one edge and in from the opposite one.
fn split_at_wrap(angles: &[(f64, f64)], n: usize) -> Vec<Vec<Vec2>> {
    let mut pieces: Vec<Vec<Vec2>> = Vec::new();
    let mut current: Vec<Vec2> = Vec::new();
    for (k, &(a, b)) in angles.iter().enumerate() {
        let here = c_world(n, a, b);
        if k > 0 {
            let (pa, pb) = angles[k - 1];
            let wraps = (a - pa).abs() > PI || (b - pb).abs() > PI;
            if wraps {
                let prev = c_world(n, pa, pb);
                #[expect(clippy::cast_precision_loss, reason = "N ≤ 256")]
                let cell = convert::f(std::f64::consts::TAU / n as f64);
                let step = convert::vec2(wrap_to_pi(a - pa), wrap_to_pi(b - pb)) / cell;
                // The half steps end at the picture's edge.
                let out = clip_to_picture(n, prev, prev + step).map_or(prev, |(_, e)| e);
                let back = clip_to_picture(n, here - step, here).map_or(here, |(s, _)| s);
                current.push(out);
                pieces.push(std::mem::take(&mut current));
                current.push(back);
            }
        }
        current.push(here);
    }
    if !current.is_empty() {
        pieces.push(current);
    }
    pieces
}

fn c_obstacle_colors(space: &CSpace) -> CellColors {
    let n = space.resolution();
    let free = Color32::from_rgb(34, 36, 40);
    let mut colors = CellColors::filled(n, n, free);
    for i in 0..n {
        for j in 0..n {
            if !space.is_blocked((i, j)) {
                continue;
            }
            let (a, b) = space.centre((i, j));
            let [base, elbow, tip] = space.arm_points(a, b);
            let k = space
                .obstacles()
                .iter()
                .position(|o| segment_hits(base, elbow, o) || segment_hits(elbow, tip, o))
                .unwrap_or(0);
            colors.set(n - 1 - j, i, OBSTACLE_COLORS[k % MAX_OBSTACLES]);
        }
    }
    colors
}

fn pair_text(q: (f64, f64)) -> String {
    format!(
        "({}, {})",
        format::degrees(q.0.to_radians()),
        format::degrees(q.1.to_radians())
    )
}

fn draw_arm(
    p: &Painter2d,
    arm: &[(f64, f64); 3],
    fill: Color32,
    outline: Stroke,
    palette: &Palette,
    solid: bool,
) {
    let pts: Vec<Vec2> = arm.iter().map(|&(x, y)| convert::vec2(x, y)).collect();
    if solid {
        p.ground(Vec2::ZERO, 12.0, palette.base);
    }
    for w in pts.windows(2) {
        p.link(w[0], w[1], 12.0, fill, outline);
    }
    if solid {
        for &pt in &pts[..2] {
            p.disc(pt, 5.0, palette.joint, outline);
        }
        p.disc(pts[2], 4.0, palette.tip, outline);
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
        if !self.playing {
            return false;
        }
        self.ensure_planned();
        if self.current_path().is_none() || !dt_secs.is_finite() {
            self.playing = false;
            return false;
        }
        let t = self.t + dt_secs.max(0.0) / self.play_secs();
        self.set_t(t);
        if self.t >= 1.0 {
            self.playing = false;
        }
        self.playing
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &["obs", "l", "n", "start", "goal", "alg", "q", "t", SEED_KEY]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        let d = Self::default();
        let mut out = Vec::new();
        let obs = obstacles_to_param(&self.obstacles);
        if obs != obstacles_to_param(&d.obstacles) {
            out.push(("obs".to_owned(), obs));
        }
        let push_list =
            |out: &mut Vec<(String, String)>, key: &str, v: &[f64], dv: &[f64], dec: usize| {
                // −180° and 180° are one angle, read back as 180°.
                let text = |v: &[f64]| {
                    v.iter()
                        .map(|&x| match format_number(x, dec).as_str() {
                            "-180" => "180".to_owned(),
                            s => s.to_owned(),
                        })
                        .collect::<Vec<_>>()
                        .join(",")
                };
                let s = text(v);
                if s != text(dv) {
                    out.push((key.to_owned(), s));
                }
            };
        push_list(&mut out, "l", &self.lengths, &d.lengths, 3);
        push_list(
            &mut out,
            "n",
            &[f64::from(u32::try_from(self.resolution).unwrap_or(128))],
            &[128.0],
            0,
        );
        push_list(
            &mut out,
            "start",
            &[self.start_deg.0, self.start_deg.1],
            &[d.start_deg.0, d.start_deg.1],
            3,
        );
        push_list(
            &mut out,
            "goal",
            &[self.goal_deg.0, self.goal_deg.1],
            &[d.goal_deg.0, d.goal_deg.1],
            3,
        );
        if self.algorithm != d.algorithm {
            out.push(("alg".to_owned(), ALGORITHMS[self.algorithm].0.to_owned()));
        }
        push_list(
            &mut out,
            "q",
            &[self.q_deg.0, self.q_deg.1],
            &[d.q_deg.0, d.q_deg.1],
            3,
        );
        let t = format_number(self.t, 4);
        if t != "0" {
            out.push(("t".to_owned(), t));
        }
        if self.seed != d.seed {
            out.push((SEED_KEY.to_owned(), self.seed.to_string()));
        }
        out
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(o) = read_param(query, "obs", &mut issues, obstacles_from_param) {
            self.obstacles = o;
        }
        if let Some(l) = read_list(query, "l", 2, LENGTH_RANGE, "link lengths (m)", &mut issues) {
            self.lengths = [l[0], l[1]];
        }
        if let Some(v) = query.get("n") {
            match v.trim().parse::<usize>() {
                Ok(n) if RESOLUTIONS.contains(&n) => self.resolution = n,
                _ => issues.push(ParamIssue::new("n", v, "N must be 64, 128 or 256")),
            }
        }
        let read_q = |key: &str, what: &str, issues: &mut Vec<ParamIssue>| {
            read_list(query, key, 2, ANGLE_RANGE_DEG, what, issues)
                .map(|v| deg_wrapped(rad((v[0], v[1]))))
        };
        if let Some(q) = read_q("start", "start θ1, θ2 (degrees)", &mut issues) {
            self.start_deg = q;
        }
        if let Some(q) = read_q("goal", "goal θ1, θ2 (degrees)", &mut issues) {
            self.goal_deg = q;
        }
        if let Some(v) = query.get("alg") {
            match ALGORITHMS.iter().position(|(slug, _)| *slug == v.trim()) {
                Some(k) => self.algorithm = k,
                None => issues.push(ParamIssue::new(
                    "alg",
                    v,
                    "the algorithm must be bfs, dfs, dijkstra, astar, wastar, greedy or bibfs",
                )),
            }
        }
        if let Some(q) = read_q("q", "θ1, θ2 (degrees)", &mut issues) {
            self.q_deg = q;
        }
        if let Some(t) = read_param(query, "t", &mut issues, |v| {
            parse_number(v, 0.0..=1.0).map_err(|e| format!("t along the path: {e}"))
        }) {
            self.t = t;
        }
        read_seed(query, &mut self.seed, &mut issues);
        issues
    }
}
