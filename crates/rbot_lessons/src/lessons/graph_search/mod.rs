//! Lesson `graph_search`: graph search on a grid (chapter 6): edit an occupancy grid, pick a queue
//! policy, a heuristic and a connectivity, and step through the generic forward search event by
//! event, with the cells coloured unvisited / alive / dead, the queue listed in order and the line
//! of the algorithm being executed highlighted. Exercise: predict the next cell the search expands.
//!
//! Every search is `rbot_core::planning::Search`; the lesson only replays its events. It records
//! the whole search once per problem and brings the cell statuses and colours forward event by
//! event (the grid view then uploads only the rows those events touched). The queue with g, h and
//! f and the plan need the search's own state: a search borrows its problem, so the lesson keeps
//! no live search between frames and replays the first `step` events when the step changes —
//! always when paused, while playing only where that replay is cheap ([`DETAIL_WHILE_PLAYING`]).
//!
//! URL parameters (each left out while it has its default):
//! - `grid=` an edited grid cell by cell ([`encode_grid`]: rows joined by `_`, runs
//!   `<count><cell>` with `.` free, `x` wall, `b`–`i` weights 2–9), at most [`MAX_URL_SIDE`] rows
//!   and columns; a larger edited grid is written as its generator.
//! - `maze=seed,rows,cols` or `random=seed,rows,cols,fraction`: a generated grid, rows and columns
//!   from [`MIN_GEN_SIDE`] to [`MAX_GEN_SIDE`], the wall fraction from 0 to 0.9 (default
//!   `random=7,20,30,0.25`); only one of `grid`, `maze`, `random`.
//! - `start=row,col`, `goal=row,col`: free cells of the grid (default the first free cell from the
//!   top left, the last one from the bottom right).
//! - `alg=` `bfs`, `dfs`, `dijkstra`, `astar` (default), `wastar`, `greedy` or `bibfs`; `h=`
//!   `manhattan` (default), `euclidean`, `octile`, `chebyshev` or `zero`; `conn=` `4` (default),
//!   `8nc`, `8one` or `8all`; `cmp=` a second algorithm shown beside the first.
//! - `step=` events played, a whole number up to 100 000 000 (default 150; past the end shows the
//!   end); `speed=` events per second within [`SPEED_RANGE`] (default 20).
//! - `view=x,y,half`: the grid view's centre and half extent (0.01 to 10 000), when moved.
//! - `seed=` the exercise's seed (default 1).
//!
//! Files:
//! - `model.rs`: the grid generators, the policies, heuristics and moves, the recorded search
//!   ([`EventLog`]), a replay of its first events ([`Frame`]) and the cell colours.
//! - `replay.rs`: the cache that brings the statuses and colours to the play head event by event.
//! - `state.rs`: the URL state (`query_pairs` / `read_query`), the grid's link form and the
//!   policy reader shared with `discrete_planning`.
//! - `panel.rs`: the side panel: pickers, playback, values, and the pseudo-code listing and queue
//!   (the listing and the queue table shared with `discrete_planning`).
//! - `editor.rs`: the grid editor: its drag tools ([`Tool`]), generators and size presets.
//! - `scene.rs`: the grid views (main and compared) and their overlay.
//! - `exercise.rs`: the "next expansion" exercise ([`ExerciseInstance`]).

use egui::{Color32, Ui};
use rbot_core::planning::grid::{Connectivity, Grid};
use rbot_core::planning::{Algorithm, Heuristic};
use rbot_scene::Camera2d;
use rbot_scene::cell_grid::fit_camera;

use crate::exercise::{ExerciseSeed, ExerciseState};
use crate::layout::{self, SidePanel};
use crate::playback::Playback;
use crate::url_state::{ParamIssue, Query};
use crate::{Chapter, Lesson};

mod editor;
mod exercise;
mod model;
mod panel;
mod replay;
mod scene;
mod state;

pub use editor::Tool;
pub use exercise::ExerciseInstance;
pub use model::{
    AlgKind, EventKind, EventLog, Frame, GenSpec, LoggedEvent, MAX_LOGGED_EVENTS, record, replay,
    total_events,
};
pub use panel::{ALGORITHM_LINES, lines_of};
pub(crate) use panel::{algorithm_listing_ui, queue_table_ui};
pub use replay::DETAIL_WHILE_PLAYING;
pub(crate) use state::parse_alg;
pub use state::{decode_grid, encode_grid};

use model::nearest_free;
use replay::Cache;

/// The lesson id (URL slug).
pub const ID: &str = "graph_search";

/// The largest grid side a generator accepts (a 500 × 500 grid is the largest preset).
pub const MAX_GEN_SIDE: usize = 500;
/// The smallest grid side a generator accepts.
pub const MIN_GEN_SIDE: usize = 3;
/// The largest side of a grid written cell by cell in the URL (`grid=`).
pub const MAX_URL_SIDE: usize = 64;
/// The most events the search advances in one frame while playing.
pub const MAX_EVENTS_PER_FRAME: usize = 1000;
/// Playing speeds, events per second.
pub const SPEED_RANGE: std::ops::RangeInclusive<f64> = 1.0..=20_000.0;
/// How many queue entries are listed.
pub const QUEUE_SHOWN: usize = 10;
/// The weight of weighted A*.
pub const WEIGHTED_A_STAR_W: f64 = 2.0;

const DEFAULT_STEP: usize = 150;
const DEFAULT_SPEED: f64 = 20.0;
const DEFAULT_SEED: u64 = 1;
const DEFAULT_GEN: GenSpec = GenSpec::Random {
    seed: 7,
    rows: 20,
    cols: 30,
    percent: 25,
};

/// Grid size presets (rows, columns).
pub const SIZE_PRESETS: [(usize, usize); 4] = [(20, 30), (50, 80), (200, 300), (500, 500)];

const KEYS: &[&str] = &[
    "grid", "maze", "random", "start", "goal", "alg", "h", "conn", "cmp", "step", "speed", "view",
    "seed",
];

const WALL: Color32 = Color32::from_rgb(48, 52, 60);
const FREE: Color32 = Color32::from_rgb(236, 238, 242);
// The search's colours, shared with discrete_planning: alive (in Q), dead (expanded), the state
// being expanded, the start, the goal and the plan.
pub(crate) const ALIVE: Color32 = Color32::from_rgb(250, 214, 90);
pub(crate) const DEAD: Color32 = Color32::from_rgb(130, 170, 225);
pub(crate) const CURRENT: Color32 = Color32::from_rgb(240, 120, 40);
pub(crate) const START: Color32 = Color32::from_rgb(40, 170, 80);
pub(crate) const GOAL: Color32 = Color32::from_rgb(215, 50, 50);
pub(crate) const PATH: Color32 = Color32::from_rgb(200, 30, 160);

/// The lesson state.
#[expect(
    clippy::struct_excessive_bools,
    reason = "independent flags: edited, camera moved, compare, dragging"
)]
pub struct GraphSearch {
    generator: GenSpec,
    grid: Grid,
    edited: bool,
    start: (usize, usize),
    goal: (usize, usize),
    kind: AlgKind,
    heuristic: Heuristic,
    conn: Connectivity,
    /// The play head: `position` events of the recorded search are shown.
    playback: Playback,
    tool: Tool,
    brush: u8,
    camera: Camera2d,
    camera_moved: bool,
    version: u64,
    cache: Cache,
    compare: bool,
    kind2: AlgKind,
    cache2: Cache,
    camera2: Camera2d,
    drawn: [Option<(egui::Pos2, f32)>; 2],
    dragging: bool,
    seed: ExerciseSeed,
    exercise: ExerciseState,
    instance: Option<(u64, ExerciseInstance)>,
    ex_camera: Camera2d,
}

impl Default for GraphSearch {
    fn default() -> Self {
        let grid = DEFAULT_GEN.generate();
        let (rows, cols) = DEFAULT_GEN.size();
        let mut s = Self {
            generator: DEFAULT_GEN,
            grid,
            edited: false,
            start: (0, 0),
            goal: (rows - 1, cols - 1),
            kind: AlgKind::AStar,
            heuristic: Heuristic::Manhattan,
            conn: Connectivity::Four,
            playback: Playback::new(DEFAULT_STEP, DEFAULT_SPEED),
            tool: Tool::Walls,
            brush: 5,
            camera: fit_camera(rows, cols),
            camera_moved: false,
            version: 1,
            cache: Cache::default(),
            compare: false,
            kind2: AlgKind::Dijkstra,
            cache2: Cache::default(),
            camera2: fit_camera(rows, cols),
            drawn: [None; 2],
            dragging: false,
            seed: ExerciseSeed::new(DEFAULT_SEED),
            exercise: ExerciseState::default(),
            instance: None,
            ex_camera: fit_camera(ExerciseInstance::ROWS, ExerciseInstance::COLS),
        };
        s.place_markers();
        s
    }
}

impl GraphSearch {
    fn home(&self) -> Camera2d {
        fit_camera(self.grid.rows(), self.grid.cols())
    }

    fn algorithm(&self) -> Algorithm {
        self.kind.algorithm(self.heuristic)
    }

    /// Moves the start and goal onto free cells (nearest in scan order).
    fn place_markers(&mut self) {
        let (rows, cols) = (self.grid.rows(), self.grid.cols());
        let s = (self.start.0.min(rows - 1), self.start.1.min(cols - 1));
        let g = (self.goal.0.min(rows - 1), self.goal.1.min(cols - 1));
        self.start = if self.grid.is_free(s) {
            s
        } else {
            nearest_free(&self.grid, s, false).unwrap_or(s)
        };
        if !self.grid.is_free(g) || g == self.start {
            self.goal = nearest_free(&self.grid, g, true).unwrap_or(g);
        } else {
            self.goal = g;
        }
    }

    fn changed(&mut self) {
        self.version += 1;
    }

    fn main_ui(&mut self, ui: &mut Ui) {
        self.playback_ui(ui);
        let w = ui.available_width().max(120.0);
        #[expect(clippy::cast_precision_loss, reason = "grid sides ≤ 4096")]
        let aspect = self.grid.rows() as f32 / self.grid.cols() as f32;
        if self.compare {
            let half = ((w - 8.0) / 2.0).max(60.0);
            let h = (half * aspect).min(ui.available_height() * 0.55).max(80.0);
            ui.columns(2, |c| {
                let key = (self.version, self.playback.position);
                self.update_view();
                self.frame();
                c[0].label(self.cache.summary(self.kind.name(), key));
                self.grid_view_ui(&mut c[0], egui::vec2(half, h));
                self.compare_view_ui(&mut c[1], egui::vec2(half, h));
            });
        } else {
            let h = (w * aspect).min(ui.available_height() * 0.6).max(120.0);
            self.grid_view_ui(ui, egui::vec2(w, h));
        }
        ui.separator();
        egui::ScrollArea::vertical()
            .id_salt("gs_main_scroll")
            .show(ui, |ui| {
                ui.columns(2, |c| {
                    self.algorithm_ui(&mut c[0]);
                    self.queue_ui(&mut c[1]);
                });
            });
    }
}

impl Lesson for GraphSearch {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Graph search on a grid"
    }

    fn chapter(&self) -> Chapter {
        Chapter::MotionPlanning
    }

    fn summary(&self) -> &'static str {
        "BFS, DFS, Dijkstra, A* and friends as one forward search: edit a grid and step through the queue."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "gs",
            &SidePanel::within(430.0, 340.0..=560.0),
            |l, ui| {
                Self::intro_ui(ui);
                ui.separator();
                l.editor_ui(ui);
                ui.separator();
                l.search_ui(ui);
                ui.separator();
                l.stats_ui(ui);
                ui.separator();
                l.exercise_ui(ui);
            },
            |l, ui, ()| l.main_ui(ui),
            |l, ui| {
                Self::intro_ui(ui);
                l.playback_ui(ui);
                let w = ui.available_width();
                #[expect(clippy::cast_precision_loss, reason = "grid sides ≤ 500")]
                let aspect = l.grid.rows() as f32 / l.grid.cols() as f32;
                let size = egui::vec2(w, (w * aspect).clamp(160.0, 420.0));
                if l.compare {
                    let key = (l.version, l.playback.position);
                    l.update_view();
                    l.frame();
                    ui.label(l.cache.summary(l.kind.name(), key));
                }
                l.grid_view_ui(ui, size);
                if l.compare {
                    l.compare_view_ui(ui, size);
                }
                ui.separator();
                l.editor_ui(ui);
                ui.separator();
                l.search_ui(ui);
                ui.separator();
                l.stats_ui(ui);
                ui.separator();
                l.algorithm_ui(ui);
                ui.separator();
                l.queue_ui(ui);
                ui.separator();
                l.exercise_ui(ui);
            },
        );
    }

    fn step(&mut self, dt_secs: f64) -> bool {
        if !self.playback.is_playing() {
            return false;
        }
        let Some(total) = self.total() else {
            self.playback.pause();
            return false;
        };
        self.playback.advance(dt_secs, total, MAX_EVENTS_PER_FRAME)
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        KEYS
    }

    fn to_query(&self) -> Vec<(String, String)> {
        self.query_pairs()
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.read_query(query)
    }
}
