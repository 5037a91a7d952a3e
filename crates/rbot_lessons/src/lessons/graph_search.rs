//! Graph search on a grid (chapter 6): edit an occupancy grid, pick a queue policy, a heuristic and
//! a connectivity, and step through the generic forward search event by event, with the cells
//! coloured unvisited / alive / dead, the queue listed in order and the line of the algorithm
//! being executed highlighted. Exercise: predict the next cell the search expands.
//!
//! Every search is `rbot_core::planning::Search`; the lesson only replays its events. It records
//! the whole search once per problem and brings the cell statuses and colours forward event by
//! event (the grid view then uploads only the rows those events touched). The queue with g, h and
//! f and the plan need the search's own state: a search borrows its problem, so the lesson keeps
//! no live search between frames and replays the first `step` events when the step changes —
//! always when paused, while playing only where that replay is cheap ([`DETAIL_WHILE_PLAYING`]).

use egui::{Color32, RichText, Ui};
use rbot_core::planning::grid::{Connectivity, Grid, GridError};
use rbot_core::planning::{Algorithm, Heuristic, Outcome, Plan, Search, SearchEvent, Status, maze};
use rbot_scene::Camera2d;
use rbot_scene::cell_grid::{CellColors, CellGrid, cell_center, fit_camera, fit_camera_in};
use rbot_scene::glam::Vec2;

use crate::exercise::{ExerciseState, Feedback, list_exercise_ui, parse_numbers};
use crate::layout::{self, SidePanel};
use crate::space::{SplitMix64, next_seed, read_seed};
use crate::url_state::{MAX_VALUE_LEN, ParamIssue, Query, format_number, parse_list, read_param};
use crate::widgets::{Notice, legend_ui, notice_ui, table_ui, value_row};
use crate::{Chapter, Lesson};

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

/// How the grid was made: a seeded generator (written to the URL as such).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GenSpec {
    /// `maze::generate(rows, cols, seed)`.
    Maze {
        /// Generator seed.
        seed: u64,
        /// Rows.
        rows: usize,
        /// Columns.
        cols: usize,
    },
    /// `Grid::random(rows, cols, percent / 100, seed)`.
    Random {
        /// Generator seed.
        seed: u64,
        /// Rows.
        rows: usize,
        /// Columns.
        cols: usize,
        /// Wall probability in percent.
        percent: u8,
    },
}

impl GenSpec {
    /// The grid it makes.
    pub fn generate(self) -> Grid {
        match self {
            Self::Maze { seed, rows, cols } => maze::generate(rows, cols, seed),
            Self::Random {
                seed,
                rows,
                cols,
                percent,
            } => Grid::random(rows, cols, f64::from(percent) / 100.0, seed),
        }
    }

    fn size(self) -> (usize, usize) {
        match self {
            Self::Maze { rows, cols, .. } | Self::Random { rows, cols, .. } => (rows, cols),
        }
    }

    fn with_size(self, (r, c): (usize, usize)) -> Self {
        match self {
            Self::Maze { seed, .. } => Self::Maze {
                seed,
                rows: r,
                cols: c,
            },
            Self::Random { seed, percent, .. } => Self::Random {
                seed,
                rows: r,
                cols: c,
                percent,
            },
        }
    }

    fn param(self) -> (String, String) {
        match self {
            Self::Maze { seed, rows, cols } => ("maze".to_owned(), format!("{seed},{rows},{cols}")),
            Self::Random {
                seed,
                rows,
                cols,
                percent,
            } => (
                "random".to_owned(),
                format!(
                    "{seed},{rows},{cols},{}",
                    format_number(f64::from(percent) / 100.0, 2)
                ),
            ),
        }
    }
}

/// The policies offered, in picker order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AlgKind {
    /// Breadth-first.
    Bfs,
    /// Depth-first.
    Dfs,
    /// Dijkstra.
    Dijkstra,
    /// A*.
    AStar,
    /// Weighted A* (w = 2).
    WeightedAStar,
    /// Greedy best-first.
    Greedy,
    /// Bidirectional breadth-first.
    BiBfs,
}

impl AlgKind {
    /// Every policy.
    pub const ALL: [Self; 7] = [
        Self::Bfs,
        Self::Dfs,
        Self::Dijkstra,
        Self::AStar,
        Self::WeightedAStar,
        Self::Greedy,
        Self::BiBfs,
    ];

    /// The name shown in the picker.
    pub fn name(self) -> &'static str {
        match self {
            Self::Bfs => "Breadth-first (BFS)",
            Self::Dfs => "Depth-first (DFS)",
            Self::Dijkstra => "Dijkstra",
            Self::AStar => "A*",
            Self::WeightedAStar => "Weighted A* (w = 2)",
            Self::Greedy => "Greedy best-first",
            Self::BiBfs => "Bidirectional BFS",
        }
    }

    /// The URL key of the policy.
    pub(crate) fn key(self) -> &'static str {
        match self {
            Self::Bfs => "bfs",
            Self::Dfs => "dfs",
            Self::Dijkstra => "dijkstra",
            Self::AStar => "astar",
            Self::WeightedAStar => "wastar",
            Self::Greedy => "greedy",
            Self::BiBfs => "bibfs",
        }
    }

    /// The `rbot_core` policy with heuristic `h`.
    pub fn algorithm(self, h: Heuristic) -> Algorithm {
        match self {
            Self::Bfs => Algorithm::BreadthFirst,
            Self::Dfs => Algorithm::DepthFirst,
            Self::Dijkstra => Algorithm::Dijkstra,
            Self::AStar => Algorithm::AStar(h),
            Self::WeightedAStar => Algorithm::WeightedAStar(h, WEIGHTED_A_STAR_W),
            Self::Greedy => Algorithm::GreedyBestFirst(h),
            Self::BiBfs => Algorithm::BidirectionalBreadthFirst,
        }
    }

    /// Whether the policy uses a heuristic.
    pub(crate) fn uses_heuristic(self) -> bool {
        matches!(self, Self::AStar | Self::WeightedAStar | Self::Greedy)
    }

    /// How the policy orders Q.
    pub(crate) fn order(self) -> &'static str {
        match self {
            Self::Bfs => "first in, first out",
            Self::Dfs => "last in, first out",
            Self::Dijkstra => "smallest f = g",
            Self::AStar => "smallest f = g + h",
            Self::WeightedAStar => "smallest f = g + 2h",
            Self::Greedy => "smallest f = h",
            Self::BiBfs => "two FIFO queues (from start, from goal)",
        }
    }
}

const HEURISTICS: [(Heuristic, &str, &str); 5] = [
    (Heuristic::Manhattan, "manhattan", "Manhattan"),
    (Heuristic::Euclidean, "euclidean", "Euclidean"),
    (Heuristic::Octile, "octile", "Octile"),
    (Heuristic::Chebyshev, "chebyshev", "Chebyshev"),
    (Heuristic::Zero, "zero", "Zero"),
];

const CONNECTIVITIES: [(Connectivity, &str, &str); 4] = [
    (Connectivity::Four, "4", "4 neighbours"),
    (
        Connectivity::EightNoCornerCut,
        "8nc",
        "8, no corner cutting",
    ),
    (
        Connectivity::EightAtMostOneObstacle,
        "8one",
        "8, at most one corner blocked",
    ),
    (Connectivity::EightAlways, "8all", "8, always"),
];

fn heuristic_name(h: Heuristic) -> &'static str {
    HEURISTICS
        .iter()
        .find(|(x, _, _)| *x == h)
        .map_or("", |(_, _, n)| n)
}

fn connectivity_name(c: Connectivity) -> &'static str {
    CONNECTIVITIES
        .iter()
        .find(|(x, _, _)| *x == c)
        .map_or("", |(_, _, n)| n)
}

/// What a primary drag on the grid does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tool {
    /// Paint walls.
    Walls,
    /// Make cells free (weight 1).
    Erase,
    /// Paint the brush weight.
    Weight,
    /// Put the start on the cell.
    MoveStart,
    /// Put the goal on the cell.
    MoveGoal,
}

impl Tool {
    const ALL: [(Self, &'static str); 5] = [
        (Self::Walls, "Walls"),
        (Self::Erase, "Erase"),
        (Self::Weight, "Weight"),
        (Self::MoveStart, "Move start"),
        (Self::MoveGoal, "Move goal"),
    ];
}

/// The lines of the generic forward search, in our wording.
pub const ALGORITHM_LINES: [&str; 11] = [
    "1  Q ← [x_I]; mark x_I visited",
    "2  while Q is not empty:",
    "3    x ← take the first of Q",
    "4    if x ∈ X_G: return success",
    "5    for each u ∈ U(x):",
    "6      x' ← f(x, u)",
    "7      if x' is not visited:",
    "8        mark x'; insert x' in Q",
    "9      else:",
    "10       resolve the duplicate x'",
    "11 return failure",
];

/// The algorithm lines (0-based) the last event (`None`: none yet) executes.
pub fn lines_of(kind: Option<EventKind>) -> &'static [usize] {
    match kind {
        None => &[0],
        Some(EventKind::Expanded) => &[2],
        Some(EventKind::Discovered) => &[5, 6, 7],
        Some(EventKind::Resolved) => &[5, 8, 9],
        Some(EventKind::Found) => &[3],
        Some(EventKind::NotFound) => &[10],
    }
}

/// The generic search's pseudo-code ([`ALGORITHM_LINES`]) with the lines that `last` (the event
/// just played) executed highlighted.
pub(crate) fn algorithm_listing_ui(ui: &mut Ui, last: Option<EventKind>) {
    let lines = lines_of(last);
    for (i, text) in ALGORITHM_LINES.iter().enumerate() {
        let mut t = RichText::new(*text).monospace();
        if lines.contains(&i) {
            t = t.strong().background_color(ALIVE).color(Color32::BLACK);
        }
        ui.label(t);
    }
}

/// The kind of a [`LoggedEvent`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EventKind {
    /// A state taken from Q and expanded.
    Expanded,
    /// An unvisited successor marked visited and put in Q.
    Discovered,
    /// A visited successor: relaxed or left alone.
    Resolved,
    /// The search ended at a goal.
    Found,
    /// Q ran empty.
    NotFound,
}

impl EventKind {
    /// The kind of a search event.
    pub(crate) fn of(e: &SearchEvent) -> Self {
        match e {
            SearchEvent::Expanded { .. } => Self::Expanded,
            SearchEvent::Discovered { .. } => Self::Discovered,
            SearchEvent::Relaxed { .. } | SearchEvent::AlreadyVisited { .. } => Self::Resolved,
            SearchEvent::Done(Outcome::Found { .. }) => Self::Found,
            SearchEvent::Done(Outcome::NotFound) => Self::NotFound,
        }
    }
}

/// One event of a search as recorded for playback: the state it concerns and the status the
/// search reports for it right after the event.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LoggedEvent {
    /// The state (`u32::MAX` for the final event).
    pub state: u32,
    /// `Search::status(state)` after the event.
    pub status: Status,
    /// What happened.
    pub kind: EventKind,
}

/// The most events recorded for playback (a 500 × 500 grid needs under 2.5 million).
pub const MAX_LOGGED_EVENTS: usize = 4_000_000;

/// The whole search, recorded once per problem, so that playing it forward costs only the events
/// played (the statuses are the search's own, read after each event).
#[derive(Clone, Debug, PartialEq)]
pub struct EventLog {
    /// The states not unvisited before the first event, with their status.
    pub initial: Vec<(usize, Status)>,
    /// The events in order.
    pub events: Vec<LoggedEvent>,
    /// Whether recording stopped at [`MAX_LOGGED_EVENTS`].
    pub truncated: bool,
    /// The length of Q after the last event (a goal taken from Q keeps the status alive: it is
    /// not expanded).
    pub final_queue_len: usize,
}

/// Records the search of `algorithm` on `grid` from `start` to `goal`.
///
/// # Errors
/// The grid error if the start or the goal is outside the grid or on a wall.
pub fn record(
    grid: &Grid,
    start: (usize, usize),
    goal: (usize, usize),
    conn: Connectivity,
    algorithm: Algorithm,
) -> Result<EventLog, GridError> {
    let problem = grid.problem(start, goal, conn)?;
    let mut search = Search::new(&problem, algorithm);
    let mut initial = Vec::new();
    for x in [grid.index(start), grid.index(goal)] {
        let st = search.status(x);
        if st != Status::Unvisited && !initial.iter().any(|(y, _)| *y == x) {
            initial.push((x, st));
        }
    }
    let mut out = Vec::new();
    let mut truncated = false;
    while let Some(e) = search.next() {
        if out.len() >= MAX_LOGGED_EVENTS {
            truncated = true;
            break;
        }
        let state = match e {
            SearchEvent::Expanded { state }
            | SearchEvent::Discovered { state, .. }
            | SearchEvent::Relaxed { state, .. }
            | SearchEvent::AlreadyVisited { state } => Some(state),
            SearchEvent::Done(_) => None,
        };
        out.push(LoggedEvent {
            state: state
                .and_then(|x| u32::try_from(x).ok())
                .unwrap_or(u32::MAX),
            status: state.map_or(Status::Unvisited, |x| search.status(x)),
            kind: EventKind::of(&e),
        });
    }
    let final_queue_len = search.queue().len();
    Ok(EventLog {
        initial,
        events: out,
        truncated,
        final_queue_len,
    })
}

/// The statuses after the first `at` events of a log, kept up to date incrementally.
#[derive(Clone, Debug, Default)]
struct StatusView {
    statuses: Vec<Status>,
    at: usize,
    expanded: usize,
    alive: usize,
    peak: usize,
    current: Option<usize>,
    last: Option<EventKind>,
    log_version: u64,
}

impl StatusView {
    fn reset(&mut self, n: usize, log: Option<&EventLog>, log_version: u64) {
        self.statuses.clear();
        self.statuses.resize(n, Status::Unvisited);
        self.at = 0;
        self.expanded = 0;
        self.alive = 0;
        self.current = None;
        self.last = None;
        self.log_version = log_version;
        if let Some(log) = log {
            for &(x, st) in &log.initial {
                if x < n {
                    self.statuses[x] = st;
                    self.alive += usize::from(st == Status::Alive);
                }
            }
        }
        self.peak = self.alive;
    }

    /// Applies one event; returns the cells whose colour may have changed.
    fn apply(&mut self, e: LoggedEvent) -> [Option<usize>; 2] {
        let before = self.current;
        self.last = Some(e.kind);
        self.at += 1;
        let x = usize::try_from(e.state)
            .ok()
            .filter(|&x| x < self.statuses.len());
        match e.kind {
            EventKind::Expanded => {
                self.expanded += 1;
                self.current = x;
            }
            EventKind::Found | EventKind::NotFound => self.current = None,
            EventKind::Discovered | EventKind::Resolved => {}
        }
        if let Some(x) = x {
            let old = self.statuses[x];
            if old == Status::Alive && e.status != Status::Alive {
                self.alive -= 1;
            } else if old != Status::Alive && e.status == Status::Alive {
                self.alive += 1;
            }
            self.statuses[x] = e.status;
            self.peak = self.peak.max(self.alive);
        }
        [x, if before == self.current { None } else { before }]
    }
}

fn cell_color(grid: &Grid, status: Status, current: bool, x: usize) -> Color32 {
    let Some(w) = grid.weight(grid.cell(x)) else {
        return WALL;
    };
    if current {
        return CURRENT;
    }
    let base = free_color(w);
    match status {
        Status::Unvisited => base,
        Status::Alive => tint(base, ALIVE, w),
        Status::Dead => tint(base, DEAD, w),
    }
}

/// The most work (grid cells plus events, what a replay of the search from the start costs) for
/// which the queue, costs and plan are listed while playing or while the timeline is dragged:
/// every frame of those changes the step and so needs a new replay. Beyond it they are listed
/// once paused (a 40 × 40 grid is listed through 48 000 events, a 500 × 500 one never while
/// playing).
pub const DETAIL_WHILE_PLAYING: usize = 50_000;

/// What is shown after `step` events, replayed once per change.
#[derive(Clone, Debug)]
pub struct Frame {
    /// Events replayed (at most the step asked for).
    pub step: usize,
    /// Cell colours.
    pub colors: CellColors,
    /// The last event replayed.
    pub last: Option<SearchEvent>,
    /// States expanded so far.
    pub expanded: usize,
    /// Alive states now.
    pub queue_len: usize,
    /// The most alive states at once so far.
    pub queue_peak: usize,
    /// The first queue entries in policy order: state, g, h, f.
    pub queue_top: Vec<(usize, f64, f64, f64)>,
    /// The state being expanded.
    pub current: Option<usize>,
    /// The outcome if the search has ended.
    pub outcome: Option<Outcome>,
    /// The plan, once found.
    pub plan: Option<Plan>,
    /// From the start to the current state along parents.
    pub branch: Vec<usize>,
}

fn free_color(w: u8) -> Color32 {
    // Heavier cells are darker browns.
    let t = f32::from(w.saturating_sub(1)) / 8.0;
    let lerp = |a: u8, b: u8| {
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "between two u8 values"
        )]
        let v = (f32::from(a) + (f32::from(b) - f32::from(a)) * t).round() as u8;
        v
    };
    Color32::from_rgb(lerp(236, 150), lerp(238, 110), lerp(242, 70))
}

fn tint(base: Color32, over: Color32, weight: u8) -> Color32 {
    if weight <= 1 {
        return over;
    }
    let mix = |a: u8, b: u8| {
        #[expect(clippy::cast_possible_truncation, reason = "mean of two u8")]
        let v = ((u16::from(a) * 2 + u16::from(b)) / 3) as u8;
        v
    };
    Color32::from_rgb(
        mix(over.r(), base.r()),
        mix(over.g(), base.g()),
        mix(over.b(), base.b()),
    )
}

/// Replays the first `step` events of `algorithm` on `grid` from `start` to `goal`.
///
/// # Errors
/// The grid error if the start or the goal is outside the grid or on a wall.
pub fn replay(
    grid: &Grid,
    start: (usize, usize),
    goal: (usize, usize),
    conn: Connectivity,
    algorithm: Algorithm,
    step: usize,
) -> Result<Frame, GridError> {
    replay_with(grid, (start, goal), conn, algorithm, step, true)
}

/// [`replay`], with the cell colours only if `colors` (else a 1 × 1 placeholder: the lesson keeps
/// its own colours up to date event by event, and colouring every cell of a large grid costs more
/// than the replay).
fn replay_with(
    grid: &Grid,
    (start, goal): ((usize, usize), (usize, usize)),
    conn: Connectivity,
    algorithm: Algorithm,
    step: usize,
    colors: bool,
) -> Result<Frame, GridError> {
    let problem = grid.problem(start, goal, conn)?;
    let mut search = Search::new(&problem, algorithm);
    let n = grid.len();
    let mut mirror = vec![Status::Unvisited; n];
    let s = grid.index(start);
    mirror[s] = search.status(s);
    let mut alive = usize::from(mirror[s] == Status::Alive);
    if let Some(b) = problem_goal_alive(&search, grid.index(goal)) {
        mirror[b] = Status::Alive;
        alive += usize::from(b != s);
    }
    let mut peak = alive;
    let mut last = None;
    let mut done = 0;
    while done < step {
        let Some(e) = search.next() else { break };
        done += 1;
        let state = match e {
            SearchEvent::Expanded { state }
            | SearchEvent::Discovered { state, .. }
            | SearchEvent::Relaxed { state, .. }
            | SearchEvent::AlreadyVisited { state } => Some(state),
            SearchEvent::Done(_) => None,
        };
        if let Some(x) = state {
            let now = search.status(x);
            if mirror[x] == Status::Alive && now != Status::Alive {
                alive -= 1;
            } else if mirror[x] != Status::Alive && now == Status::Alive {
                alive += 1;
            }
            mirror[x] = now;
            peak = peak.max(alive);
        }
        last = Some(e);
    }
    let current = search.current();
    let colors = if colors {
        cell_colors(grid, &search, current)
    } else {
        CellColors::filled(1, 1, WALL)
    };
    let queue = search.queue();
    let queue_top = queue
        .iter()
        .take(QUEUE_SHOWN)
        .map(|&x| (x, search.g(x), search.h(x), search.f(x)))
        .collect();
    let mut branch = Vec::new();
    if let Some(mut x) = current {
        branch.push(x);
        while let Some(p) = search.parent(x) {
            branch.push(p);
            x = p;
            if branch.len() > n {
                break;
            }
        }
        branch.reverse();
    }
    Ok(Frame {
        step: done,
        colors,
        last,
        expanded: search.expansions(),
        queue_len: queue.len(),
        queue_peak: peak,
        queue_top,
        current,
        outcome: search.outcome(),
        plan: search.plan(),
        branch,
    })
}

/// Every cell's colour for the search's statuses (walls, weights, alive, dead, current).
fn cell_colors<P: rbot_core::planning::Problem>(
    grid: &Grid,
    search: &Search<'_, P>,
    current: Option<usize>,
) -> CellColors {
    let mut colors = CellColors::filled(grid.rows(), grid.cols(), WALL);
    for i in 0..grid.len() {
        let cell = grid.cell(i);
        let Some(w) = grid.weight(cell) else { continue };
        let base = free_color(w);
        let c = match search.status(i) {
            Status::Unvisited => base,
            Status::Alive => tint(base, ALIVE, w),
            Status::Dead => tint(base, DEAD, w),
        };
        colors.set(cell.0, cell.1, c);
    }
    if let Some(x) = current {
        let (r, c) = grid.cell(x);
        colors.set(r, c, CURRENT);
    }
    colors
}

/// The goal, if the search starts with it alive too (the bidirectional search).
fn problem_goal_alive<P: rbot_core::planning::Problem>(
    search: &Search<'_, P>,
    goal: usize,
) -> Option<usize> {
    (search.status(goal) == Status::Alive).then_some(goal)
}

/// The number of events of the whole search (`None` if the start or goal is unusable).
pub fn total_events(
    grid: &Grid,
    start: (usize, usize),
    goal: (usize, usize),
    conn: Connectivity,
    algorithm: Algorithm,
) -> Option<usize> {
    let problem = grid.problem(start, goal, conn).ok()?;
    Some(Search::new(&problem, algorithm).count())
}

/// The grid in the URL's compact form: rows joined by `_`, each row as runs `<count><cell>` (count
/// omitted when 1) with `.` free, `x` wall, `b`–`i` weights 2–9.
pub fn encode_grid(grid: &Grid) -> String {
    let mut out = String::new();
    for r in 0..grid.rows() {
        if r > 0 {
            out.push('_');
        }
        let mut c = 0;
        while c < grid.cols() {
            let ch = cell_char(grid.weight((r, c)));
            let mut n = 1;
            while c + n < grid.cols() && cell_char(grid.weight((r, c + n))) == ch {
                n += 1;
            }
            if n > 1 {
                out.push_str(&n.to_string());
            }
            out.push(ch);
            c += n;
        }
    }
    out
}

fn cell_char(w: Option<u8>) -> char {
    match w {
        None => 'x',
        Some(1) => '.',
        Some(w) => char::from(b'a' + w.clamp(2, 9) - 1),
    }
}

/// Reads [`encode_grid`]'s form (at most [`MAX_URL_SIDE`] rows and columns).
///
/// # Errors
/// The reason, naming the row.
pub fn decode_grid(text: &str) -> Result<Grid, String> {
    let rows: Vec<&str> = text.split('_').collect();
    if rows.len() > MAX_URL_SIDE {
        return Err(format!(
            "{} rows: a grid in the link has at most {MAX_URL_SIDE} rows",
            rows.len()
        ));
    }
    let mut plain = String::new();
    for (r, row) in rows.iter().enumerate() {
        let mut count = String::new();
        let mut len = 0usize;
        for ch in row.chars() {
            if ch.is_ascii_digit() {
                if count.len() >= 2 {
                    return Err(format!("row {r}: a run longer than {MAX_URL_SIDE} cells"));
                }
                count.push(ch);
                continue;
            }
            let cell = match ch {
                '.' => '.',
                'x' => '#',
                'b'..='i' => char::from(b'2' + (ch as u8 - b'b')),
                _ => {
                    return Err(format!(
                        "row {r}: {ch:?} is not a cell (use . free, x wall, b–i weight 2–9, a number before a cell repeats it)"
                    ));
                }
            };
            let n = if count.is_empty() {
                1
            } else {
                count.parse::<usize>().unwrap_or(0)
            };
            count.clear();
            if n == 0 {
                return Err(format!("row {r}: a run of 0 cells"));
            }
            len += n;
            if len > MAX_URL_SIDE {
                return Err(format!(
                    "row {r} is longer than {MAX_URL_SIDE} cells (larger grids go in the link as maze= or random=)"
                ));
            }
            plain.extend(std::iter::repeat_n(cell, n));
        }
        if !count.is_empty() {
            return Err(format!("row {r} ends with a count and no cell"));
        }
        plain.push('\n');
    }
    Grid::parse(&plain).map_err(|e| e.to_string())
}

/// The first free cell at or after `cell` in row-major order (before it, searching backwards),
/// wrapping around.
fn nearest_free(grid: &Grid, cell: (usize, usize), backwards: bool) -> Option<(usize, usize)> {
    let n = grid.len();
    let at = grid.index((cell.0.min(grid.rows() - 1), cell.1.min(grid.cols() - 1)));
    (0..n)
        .map(|k| {
            if backwards {
                (at + n - k) % n
            } else {
                (at + k) % n
            }
        })
        .map(|i| grid.cell(i))
        .find(|&c| grid.is_free(c))
}

/// The start and goal a grid gets when the link names none: the first free cell from the top
/// left and the last free cell from the bottom right.
fn default_markers(grid: &Grid) -> ((usize, usize), (usize, usize)) {
    let corner = (grid.rows() - 1, grid.cols() - 1);
    (
        nearest_free(grid, (0, 0), false).unwrap_or((0, 0)),
        nearest_free(grid, corner, true).unwrap_or(corner),
    )
}

fn parse_cell(v: &str, grid: &Grid) -> Result<(usize, usize), String> {
    let x = parse_list(v, 2, 0.0..=4096.0)?;
    if x.iter().any(|v| v.fract() != 0.0) {
        return Err("a cell is two whole numbers row,col".to_owned());
    }
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "whole numbers in 0..=4096"
    )]
    let cell = (x[0] as usize, x[1] as usize);
    if !grid.contains(cell) {
        return Err(format!(
            "({}, {}) is outside the {} × {} grid",
            cell.0,
            cell.1,
            grid.rows(),
            grid.cols()
        ));
    }
    if !grid.is_free(cell) {
        return Err(format!(
            "({}, {}) is a wall; start and goal must be free cells",
            cell.0, cell.1
        ));
    }
    Ok(cell)
}

fn parse_gen(key: &str, v: &str) -> Result<GenSpec, String> {
    let random = key == "random";
    let n = if random { 4 } else { 3 };
    let x = parse_list(v, n, 0.0..=1e9)?;
    if x[..3].iter().any(|v| v.fract() != 0.0) {
        return Err("seed, rows and columns are whole numbers".to_owned());
    }
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "whole numbers in 0..=1e9"
    )]
    let (seed, rows, cols) = (x[0] as u64, x[1] as usize, x[2] as usize);
    let side = MIN_GEN_SIDE..=MAX_GEN_SIDE;
    if !side.contains(&rows) || !side.contains(&cols) {
        return Err(format!(
            "rows and columns must be from {MIN_GEN_SIDE} to {MAX_GEN_SIDE}"
        ));
    }
    if random {
        if !(0.0..=0.9).contains(&x[3]) {
            return Err("the wall fraction must be from 0 to 0.9".to_owned());
        }
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "in 0..=90"
        )]
        let percent = (x[3] * 100.0).round() as u8;
        Ok(GenSpec::Random {
            seed,
            rows,
            cols,
            percent,
        })
    } else {
        Ok(GenSpec::Maze { seed, rows, cols })
    }
}

/// The seeded "predict the next expanded cell" instance.
#[derive(Clone, Debug)]
pub struct ExerciseInstance {
    /// The small grid.
    pub grid: Grid,
    /// Start cell.
    pub start: (usize, usize),
    /// Goal cell.
    pub goal: (usize, usize),
    /// The policy (Dijkstra, A* or greedy, Manhattan, 4-connected).
    pub kind: AlgKind,
    /// Events replayed before the question.
    pub step: usize,
    /// The state the search expands next.
    pub answer: usize,
    /// Every alive state tied in priority with the answer (accepted).
    pub accepted: Vec<usize>,
    /// Alive states in row-major order with g and h.
    pub alive: Vec<(usize, f64, f64)>,
    /// The colours at that step.
    pub colors: CellColors,
}

impl ExerciseInstance {
    const ROWS: usize = 7;
    const COLS: usize = 10;

    /// The instance of `seed` (the same seed, the same instance).
    pub fn from_seed(seed: u64) -> Self {
        let mut s = seed;
        for _ in 0..32 {
            if let Some(e) = Self::try_seed(s) {
                return e;
            }
            s = next_seed(s);
        }
        // An open grid always works.
        Self::build(
            Grid::random(Self::ROWS, Self::COLS, 0.0, 0),
            AlgKind::AStar,
            3,
        )
        .unwrap_or_else(|| unreachable!("an open grid has a next expansion"))
    }

    fn try_seed(seed: u64) -> Option<Self> {
        let mut rng = SplitMix64::new(seed);
        let mut grid = Grid::random(Self::ROWS, Self::COLS, 0.2, rng.next_u64());
        for i in 0..grid.len() {
            let cell = grid.cell(i);
            if grid.is_free(cell) && rng.unit() < 0.15 {
                #[expect(
                    clippy::cast_possible_truncation,
                    clippy::cast_sign_loss,
                    reason = "2..=4"
                )]
                grid.set(cell, Some(rng.int(2, 4) as u8));
            }
        }
        let kind = [AlgKind::Dijkstra, AlgKind::AStar, AlgKind::Greedy]
            [usize::try_from(rng.int(0, 2)).unwrap_or(0)];
        let expansions = usize::try_from(rng.int(3, 9)).unwrap_or(3);
        Self::build(grid, kind, expansions)
    }

    fn build(mut grid: Grid, kind: AlgKind, expansions: usize) -> Option<Self> {
        let start = (0, 0);
        let goal = (Self::ROWS - 1, Self::COLS - 1);
        grid.set(start, Some(1));
        grid.set(goal, Some(1));
        let algorithm = kind.algorithm(Heuristic::Manhattan);
        let problem = grid.problem(start, goal, Connectivity::Four).ok()?;
        let mut search = Search::new(&problem, algorithm);
        let mut seen = 0;
        let mut step = 0;
        // Events up to (not including) expansion number `expansions + 1`.
        let answer = loop {
            let e = search.next()?;
            if let SearchEvent::Expanded { state } = e {
                if seen == expansions {
                    break state;
                }
                seen += 1;
            }
            if matches!(e, SearchEvent::Done(_)) {
                return None;
            }
            step += 1;
        };
        let frame = replay(&grid, start, goal, Connectivity::Four, algorithm, step).ok()?;
        let problem = grid.problem(start, goal, Connectivity::Four).ok()?;
        let mut before = Search::new(&problem, algorithm);
        for _ in 0..step {
            before.next();
        }
        let f = before.f(answer);
        let alive: Vec<(usize, f64, f64)> = (0..grid.len())
            .filter(|&x| before.status(x) == Status::Alive)
            .map(|x| (x, before.g(x), before.h(x)))
            .collect();
        #[expect(clippy::float_cmp, reason = "ties are exact: sums of small integers")]
        let accepted = alive
            .iter()
            .map(|a| a.0)
            .filter(|&x| before.f(x) == f)
            .collect();
        Some(Self {
            grid,
            start,
            goal,
            kind,
            step,
            answer,
            accepted,
            alive,
            colors: frame.colors,
        })
    }

    /// Checks the typed answer `row, col`.
    pub fn check(&self, input: &str) -> Feedback {
        let Some(v) = parse_numbers(input).filter(|v| v.len() == 2) else {
            return Feedback::Invalid("Type the cell as row, col (for example 2, 3).".to_owned());
        };
        if v.iter().any(|x| x.fract() != 0.0 || *x < 0.0) {
            return Feedback::Invalid("Rows and columns are whole numbers from 0.".to_owned());
        }
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "non-negative whole numbers"
        )]
        let cell = (v[0] as usize, v[1] as usize);
        if !self.grid.contains(cell) {
            return Feedback::Invalid(format!(
                "({}, {}) is outside the {} × {} grid.",
                cell.0,
                cell.1,
                Self::ROWS,
                Self::COLS
            ));
        }
        let x = self.grid.index(cell);
        if self.accepted.contains(&x) {
            let tie = if self.accepted.len() > 1 {
                " (it is tied with other alive cells; any of them counts here)"
            } else {
                ""
            };
            return Feedback::Correct(format!(
                "({}, {}) has the smallest priority among the alive cells{tie}.",
                cell.0, cell.1
            ));
        }
        match self.alive.iter().find(|a| a.0 == x) {
            None => Feedback::Incorrect(
                "Only an alive cell (yellow, in the queue) can be taken next.".to_owned(),
            ),
            Some(_) => Feedback::Incorrect(format!(
                "That cell is in the queue, but another alive cell has a smaller {}.",
                self.kind.order().trim_start_matches("smallest ")
            )),
        }
    }
}

/// The branch to the state being expanded, the plan once found, and the start and goal markers.
fn draw_overlay(
    p: &rbot_scene::Painter2d,
    frame: Option<&Frame>,
    start: (usize, usize),
    goal: (usize, usize),
    center: &dyn Fn(usize) -> Vec2,
) {
    let cell_px = p.pixels_per_unit();
    if let Some(f) = frame {
        if f.branch.len() > 1 {
            let pts: Vec<Vec2> = f.branch.iter().map(|&x| center(x)).collect();
            p.polyline(&pts, egui::Stroke::new(1.5, CURRENT));
        }
        if let Some(plan) = &f.plan {
            let pts: Vec<Vec2> = plan.states.iter().map(|&x| center(x)).collect();
            p.polyline(
                &pts,
                egui::Stroke::new((cell_px * 0.25).clamp(1.5, 4.0), PATH),
            );
        }
    }
    let radius = (cell_px * 0.4).clamp(2.5, 12.0);
    for (cell, color) in [(start, START), (goal, GOAL)] {
        p.disc(
            cell_center(cell.0, cell.1),
            radius,
            color,
            egui::Stroke::new(1.0, Color32::WHITE),
        );
    }
}

/// Cached results for the current problem.
#[derive(Clone, Debug)]
struct Cache {
    /// The problem version the log was recorded for.
    log_version: u64,
    log: Option<Result<EventLog, String>>,
    view: StatusView,
    /// Set when the grid changed without a new log (while painting): recolour everything.
    recolour: bool,
    frame: Option<Frame>,
    frame_key: (u64, usize),
    colors_version: u64,
    colors: CellColors,
}

impl Default for Cache {
    fn default() -> Self {
        Self {
            log_version: 0,
            log: None,
            view: StatusView::default(),
            recolour: true,
            frame: None,
            frame_key: (0, usize::MAX),
            colors_version: 0,
            colors: CellColors::filled(1, 1, WALL),
        }
    }
}

/// The grid, start, goal and moves of a search.
struct World<'a> {
    grid: &'a Grid,
    start: (usize, usize),
    goal: (usize, usize),
    conn: Connectivity,
}

impl Cache {
    fn ensure_log(&mut self, w: &World<'_>, algorithm: Algorithm, version: u64, dragging: bool) {
        if (self.log.is_none() || self.log_version != version) && !dragging {
            self.log =
                Some(record(w.grid, w.start, w.goal, w.conn, algorithm).map_err(|e| e.to_string()));
            self.log_version = version;
        }
    }

    fn total(&self) -> Option<usize> {
        match &self.log {
            Some(Ok(log)) => Some(log.events.len()),
            _ => None,
        }
    }

    /// Brings the statuses and the colours to `step`: only the events since the last frame when
    /// moving forward, a replay of the log when moving back or after a change.
    fn update_view(&mut self, grid: &Grid, step: usize) {
        let n = grid.len();
        let log = match &self.log {
            Some(Ok(log)) => Some(log),
            _ => None,
        };
        let view = &mut self.view;
        let target = step.min(log.map_or(0, |l| l.events.len()));
        let stale =
            view.log_version != self.log_version || view.statuses.len() != n || target < view.at;
        let full = stale || self.recolour;
        if stale {
            view.reset(n, log, self.log_version);
        }
        let colors = &mut self.colors;
        if colors.rows != grid.rows() || colors.cols != grid.cols() {
            *colors = CellColors::filled(grid.rows(), grid.cols(), WALL);
        }
        let mut changed = full;
        if full || view.at < target {
            // A new colour version: record the rows it changes, so the view uploads only those.
            colors.begin_changes();
        }
        if let Some(log) = log {
            while view.at < target {
                let e = log.events[view.at];
                let touched = view.apply(e);
                if matches!(e.kind, EventKind::Found | EventKind::NotFound) {
                    view.alive = log.final_queue_len;
                }
                if !full {
                    for x in touched.into_iter().flatten() {
                        let (r, c) = grid.cell(x);
                        let cur = view.current == Some(x);
                        colors.set(r, c, cell_color(grid, view.statuses[x], cur, x));
                    }
                    changed = true;
                }
            }
        }
        if full {
            for x in 0..n {
                let (r, c) = grid.cell(x);
                let cur = view.current == Some(x);
                colors.set(r, c, cell_color(grid, view.statuses[x], cur, x));
            }
            self.recolour = false;
        }
        if changed {
            self.colors_version += 1;
        }
    }

    fn frame(
        &mut self,
        w: &World<'_>,
        algorithm: Algorithm,
        version: u64,
        step: usize,
        allowed: bool,
    ) -> Option<&Frame> {
        if !allowed {
            return None;
        }
        let key = (version, step);
        if self.frame_key != key {
            self.frame =
                replay_with(w.grid, (w.start, w.goal), w.conn, algorithm, step, false).ok();
            self.frame_key = key;
        }
        self.frame.as_ref()
    }

    /// "A*: 38 expanded, Q peak 27, cost 41" for the compare headings (the cost once the detail
    /// for `key` = (version, step) is known).
    fn summary(&self, name: &str, key: (u64, usize)) -> String {
        let v = &self.view;
        let cost = self
            .frame
            .as_ref()
            .filter(|_| self.frame_key == key)
            .and_then(|f| f.plan.as_ref())
            .map_or(String::new(), |p| {
                format!(", cost {}", format_number(p.cost, 3))
            });
        let end = match v.last {
            Some(EventKind::NotFound) => ", no path",
            _ => "",
        };
        format!(
            "{name}: {} expanded, Q peak {}{cost}{end}",
            v.expanded, v.peak
        )
    }
}

/// The lesson state.
#[expect(
    clippy::struct_excessive_bools,
    reason = "independent flags: edited, playing, camera moved, dragging"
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
    step: usize,
    speed: f64,
    playing: bool,
    play_acc: f64,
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
    /// The timeline slider is being dragged.
    scrubbing: bool,
    seed: u64,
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
            step: DEFAULT_STEP,
            speed: DEFAULT_SPEED,
            playing: false,
            play_acc: 0.0,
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
            scrubbing: false,
            seed: DEFAULT_SEED,
            exercise: ExerciseState::default(),
            instance: None,
            ex_camera: fit_camera(ExerciseInstance::ROWS, ExerciseInstance::COLS),
        };
        s.place_markers();
        s
    }
}

impl GraphSearch {
    /// Where the centre of `cell` was drawn in the last frame, on the main grid (`exercise`
    /// false) or on the exercise's grid: for pointer tests.
    pub fn screen_of(&self, cell: (usize, usize), exercise: bool) -> Option<egui::Pos2> {
        let (origin, ppu) = self.drawn[usize::from(exercise)]?;
        let c = cell_center(cell.0, cell.1);
        Some(origin + egui::vec2(c.x, -c.y) * ppu)
    }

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

    fn set_generator(&mut self, generator: GenSpec) {
        let old = (self.grid.rows(), self.grid.cols());
        self.generator = generator;
        self.grid = generator.generate();
        self.edited = false;
        if old != (self.grid.rows(), self.grid.cols()) {
            self.start = (1, 1);
            self.goal = (self.grid.rows() - 2, self.grid.cols() - 2);
            self.camera = self.home();
            self.camera_moved = false;
        }
        self.place_markers();
        self.step = 0;
        self.playing = false;
        self.changed();
    }

    /// Records the searches again if the problem changed (not while a stroke is being painted).
    fn ensure_log(&mut self) {
        let w = World {
            grid: &self.grid,
            start: self.start,
            goal: self.goal,
            conn: self.conn,
        };
        let a1 = self.kind.algorithm(self.heuristic);
        let a2 = self.kind2.algorithm(self.heuristic);
        self.cache.ensure_log(&w, a1, self.version, self.dragging);
        if self.compare {
            self.cache2.ensure_log(&w, a2, self.version, self.dragging);
        }
        if let Some(t) = self.total_now() {
            self.step = self.step.min(t);
        }
    }

    fn total_now(&self) -> Option<usize> {
        let a = self.cache.total();
        let b = if self.compare {
            self.cache2.total()
        } else {
            None
        };
        match (a, b) {
            (Some(a), Some(b)) => Some(a.max(b)),
            (a, b) => a.or(b),
        }
    }

    fn total(&mut self) -> Option<usize> {
        self.ensure_log();
        self.total_now()
    }

    /// Brings the statuses and the colours to the current step.
    fn update_view(&mut self) {
        self.ensure_log();
        self.cache.update_view(&self.grid, self.step);
        if self.compare {
            self.cache2.update_view(&self.grid, self.step);
        }
    }

    fn detail_allowed(&self) -> bool {
        let moving = self.playing || self.scrubbing;
        !(self.dragging || (moving && self.grid.len() + self.step > DETAIL_WHILE_PLAYING))
    }

    /// The queue, costs and plan at the current step (a replay of the search), when affordable:
    /// always when paused, while playing or scrubbing only within [`DETAIL_WHILE_PLAYING`].
    fn frame(&mut self) -> Option<&Frame> {
        let allowed = self.detail_allowed();
        let w = World {
            grid: &self.grid,
            start: self.start,
            goal: self.goal,
            conn: self.conn,
        };
        let a = self.kind.algorithm(self.heuristic);
        self.cache.frame(&w, a, self.version, self.step, allowed)
    }

    fn instance(&mut self) -> &ExerciseInstance {
        if self.instance.as_ref().is_none_or(|(s, _)| *s != self.seed) {
            self.instance = Some((self.seed, ExerciseInstance::from_seed(self.seed)));
        }
        &self.instance.as_ref().unwrap_or_else(|| unreachable!()).1
    }

    fn intro_ui(ui: &mut Ui) {
        ui.heading("Graph search on a grid");
        ui.label(
            "Each free cell is a state; a move to a neighbouring cell is an action whose cost is the \
             weight of the cell entered (diagonal moves cost √2 times more). One forward search \
             explores the grid: only the order in which it takes states from its queue Q differs \
             between the algorithms.",
        );
        legend_ui(
            ui,
            &[
                (FREE, "unvisited"),
                (ALIVE, "alive (in Q)"),
                (DEAD, "dead (expanded)"),
                (CURRENT, "being expanded"),
                (WALL, "wall"),
            ],
        );
    }

    fn editor_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Grid").strong());
        ui.horizontal_wrapped(|ui| {
            ui.label("Drag on the grid:");
            for (t, name) in Tool::ALL {
                ui.selectable_value(&mut self.tool, t, name);
            }
        });
        if self.tool == Tool::Weight {
            ui.add(egui::Slider::new(&mut self.brush, 2..=9).text("weight"));
        }
        ui.horizontal_wrapped(|ui| {
            let size = self.generator.size();
            if ui.button("Random maze").clicked() {
                let seed = next_seed(match self.generator {
                    GenSpec::Maze { seed, .. } | GenSpec::Random { seed, .. } => seed,
                });
                self.set_generator(GenSpec::Maze {
                    seed,
                    rows: size.0,
                    cols: size.1,
                });
            }
            if ui.button("Random walls").clicked() {
                let seed = next_seed(match self.generator {
                    GenSpec::Maze { seed, .. } | GenSpec::Random { seed, .. } => seed,
                });
                self.set_generator(GenSpec::Random {
                    seed,
                    rows: size.0,
                    cols: size.1,
                    percent: 25,
                });
            }
            if ui.button("Clear").clicked() {
                let seed = match self.generator {
                    GenSpec::Maze { seed, .. } | GenSpec::Random { seed, .. } => seed,
                };
                self.set_generator(GenSpec::Random {
                    seed,
                    rows: size.0,
                    cols: size.1,
                    percent: 0,
                });
            }
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("Size:");
            for preset in SIZE_PRESETS {
                let on = (self.grid.rows(), self.grid.cols()) == preset;
                if ui
                    .selectable_label(on, format!("{} × {}", preset.0, preset.1))
                    .clicked()
                    && !on
                {
                    self.set_generator(self.generator.with_size(preset));
                }
            }
        });
    }

    fn search_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Search").strong());
        let before = (self.kind, self.heuristic, self.conn);
        egui::Grid::new("gs_pickers").num_columns(2).show(ui, |ui| {
            let gs_alg_label = ui.label("Algorithm");
            egui::ComboBox::from_id_salt("gs_alg")
                .selected_text(self.kind.name())
                .show_ui(ui, |ui| {
                    for k in AlgKind::ALL {
                        ui.selectable_value(&mut self.kind, k, k.name());
                    }
                })
                .response
                .labelled_by(gs_alg_label.id);
            ui.end_row();
            let gs_h_label = ui.label("Heuristic");
            ui.add_enabled_ui(self.kind.uses_heuristic(), |ui| {
                egui::ComboBox::from_id_salt("gs_h")
                    .selected_text(heuristic_name(self.heuristic))
                    .show_ui(ui, |ui| {
                        for (h, _, name) in HEURISTICS {
                            ui.selectable_value(&mut self.heuristic, h, name);
                        }
                    })
                    .response
                    .labelled_by(gs_h_label.id);
            });
            ui.end_row();
            let gs_conn_label = ui.label("Moves");
            egui::ComboBox::from_id_salt("gs_conn")
                .selected_text(connectivity_name(self.conn))
                .show_ui(ui, |ui| {
                    for (c, _, name) in CONNECTIVITIES {
                        ui.selectable_value(&mut self.conn, c, name);
                    }
                })
                .response
                .labelled_by(gs_conn_label.id);
            ui.end_row();
        });
        ui.label(format!("Q is ordered by: {}.", self.kind.order()));
        let before2 = (self.compare, self.kind2);
        ui.horizontal(|ui| {
            ui.checkbox(&mut self.compare, "Compare with");
            ui.add_enabled_ui(self.compare, |ui| {
                egui::ComboBox::from_id_salt("gs_alg2")
                    .selected_text(self.kind2.name())
                    .show_ui(ui, |ui| {
                        for k in AlgKind::ALL {
                            ui.selectable_value(&mut self.kind2, k, k.name());
                        }
                    })
                    .response
                    .on_hover_text(
                        "The second algorithm, on the same grid, at the same event count.",
                    );
            });
        });
        if (self.kind, self.heuristic, self.conn) != before || (self.compare, self.kind2) != before2
        {
            self.changed();
        }
    }

    fn playback_ui(&mut self, ui: &mut Ui) {
        let total = self.total();
        ui.horizontal_wrapped(|ui| {
            let label = if self.playing { "Pause" } else { "Play" };
            if ui.button(label).clicked() {
                if !self.playing && total.is_some_and(|t| self.step >= t) {
                    self.step = 0;
                }
                self.playing = !self.playing;
                self.play_acc = 0.0;
            }
            if ui.button("Step back").clicked() {
                self.playing = false;
                self.step = self.step.saturating_sub(1);
            }
            if ui.button("Step").clicked() {
                self.playing = false;
                self.step = (self.step + 1).min(total.unwrap_or(0));
            }
            if ui.button("Reset search").clicked() {
                self.playing = false;
                self.step = 0;
            }
            if ui.button("To the end").clicked() {
                self.playing = false;
                self.step = total.unwrap_or(0);
            }
        });
        let max = total.unwrap_or(0);
        ui.spacing_mut().slider_width = (ui.available_width() - 140.0).clamp(60.0, 200.0);
        ui.add(
            egui::Slider::new(&mut self.speed, SPEED_RANGE)
                .logarithmic(true)
                .integer()
                .text("events/s"),
        );
        ui.spacing_mut().slider_width = (ui.available_width() - 120.0).max(80.0);
        let timeline = ui.add(egui::Slider::new(&mut self.step, 0..=max).text("event"));
        if timeline.changed() {
            self.playing = false;
        }
        self.scrubbing = timeline.dragged();
    }

    fn grid_view_ui(&mut self, ui: &mut Ui, size: egui::Vec2) {
        self.update_view();
        self.frame();
        let home = fit_camera_in(self.grid.rows(), self.grid.cols(), size);
        if !self.camera_moved {
            self.camera = home;
        }
        let cols = self.grid.cols();
        let frame = if self.cache.frame_key == (self.version, self.step) {
            self.cache.frame.as_ref()
        } else {
            None
        };
        let colors = &self.cache.colors;
        let version = self.cache.colors_version;
        let (start, goal) = (self.start, self.goal);
        let center = |x: usize| cell_center(x / cols, x % cols);
        let (r, drawn) = CellGrid::new("gs_grid", &mut self.camera, home)
            .size(size)
            .show(ui, colors, version, |p| {
                draw_overlay(p, frame, start, goal, &center);
                (p.to_screen(Vec2::ZERO), p.pixels_per_unit())
            });
        self.drawn[0] = Some(drawn);
        if r.camera_changed {
            self.camera_moved = self.camera != home;
        }
        if r.stroke_started {
            self.dragging = true;
        }
        if !r.painted.is_empty() {
            self.paint(&r.painted);
        }
        if !ui.input(|i| i.pointer.primary_down()) && self.dragging {
            self.dragging = false;
        }
        let hover = r.hovered.map_or_else(
            || "Drag on the grid to edit it; right-drag pans, ctrl + scroll zooms.".to_owned(),
            |(row, col)| {
                let what = match self.grid.weight((row, col)) {
                    None => "wall".to_owned(),
                    Some(w) => format!("free, weight {w}"),
                };
                format!("cell ({row}, {col}): {what}")
            },
        );
        ui.label(hover);
    }

    /// The second search's grid (no editing: it shows the same grid).
    fn compare_view_ui(&mut self, ui: &mut Ui, size: egui::Vec2) {
        self.update_view();
        let allowed = self.detail_allowed();
        let a2 = self.kind2.algorithm(self.heuristic);
        let w = World {
            grid: &self.grid,
            start: self.start,
            goal: self.goal,
            conn: self.conn,
        };
        self.cache2.frame(&w, a2, self.version, self.step, allowed);
        let key = (self.version, self.step);
        ui.label(self.cache2.summary(self.kind2.name(), key));
        let home = fit_camera_in(self.grid.rows(), self.grid.cols(), size);
        self.camera2 = home;
        let cols = self.grid.cols();
        let frame = if self.cache2.frame_key == key {
            self.cache2.frame.as_ref()
        } else {
            None
        };
        let (start, goal) = (self.start, self.goal);
        let center = |x: usize| cell_center(x / cols, x % cols);
        CellGrid::new("gs_grid2", &mut self.camera2, home)
            .size(size)
            .show(ui, &self.cache2.colors, self.cache2.colors_version, |p| {
                draw_overlay(p, frame, start, goal, &center);
            });
    }

    fn paint(&mut self, cells: &[(usize, usize)]) {
        let mut changed = false;
        for &cell in cells {
            if !self.grid.contains(cell) {
                continue;
            }
            match self.tool {
                Tool::MoveStart | Tool::MoveGoal => {
                    let other = if self.tool == Tool::MoveStart {
                        self.goal
                    } else {
                        self.start
                    };
                    if self.grid.is_free(cell) && cell != other {
                        let target = if self.tool == Tool::MoveStart {
                            &mut self.start
                        } else {
                            &mut self.goal
                        };
                        if *target != cell {
                            *target = cell;
                            changed = true;
                        }
                    }
                }
                tool => {
                    if cell == self.start || cell == self.goal {
                        continue;
                    }
                    let w = match tool {
                        Tool::Walls => None,
                        Tool::Erase => Some(1),
                        _ => Some(self.brush),
                    };
                    if self.grid.weight(cell) != w {
                        self.grid.set(cell, w);
                        self.edited = true;
                        changed = true;
                    }
                }
            }
        }
        if changed {
            self.changed();
            self.cache.recolour = true;
            self.cache2.recolour = true;
        }
    }

    #[expect(
        clippy::too_many_lines,
        reason = "one panel: the values and the outcome"
    )]
    fn stats_ui(&mut self, ui: &mut Ui) {
        let total = self.total();
        self.update_view();
        if let Some(Err(e)) = &self.cache.log {
            notice_ui(
                ui,
                Notice::Error,
                &format!("No search: {e}. Move the start or goal onto a free cell."),
            );
            return;
        }
        if let Some(Ok(log)) = &self.cache.log
            && log.truncated
        {
            notice_ui(
                ui,
                Notice::Warning,
                &format!(
                    "This search has more than {MAX_LOGGED_EVENTS} events; only the first ones can be played."
                ),
            );
        }
        let frame = self.frame().cloned();
        let view = &self.cache.view;
        let cols = self.grid.cols();
        let cell = |x: usize| format!("({}, {})", x / cols, x % cols);
        egui::Grid::new("gs_stats").num_columns(2).show(ui, |ui| {
            value_row(
                ui,
                "event",
                &format!(
                    "{} of {}",
                    view.at,
                    total.map_or("?".to_owned(), |t| t.to_string())
                ),
                "Events played: each expansion and each successor resolved is one event.",
            );
            value_row(
                ui,
                "expanded",
                &view.expanded.to_string(),
                "States taken from Q and expanded so far (dead).",
            );
            value_row(
                ui,
                "queue size",
                &view.alive.to_string(),
                "Alive states waiting in Q now.",
            );
            value_row(
                ui,
                "queue peak",
                &view.peak.to_string(),
                "The largest Q so far: the memory the search needs.",
            );
            let (cost, len) = match frame.as_ref().and_then(|f| f.plan.as_ref()) {
                Some(p) => (
                    format_number(p.cost, 3),
                    p.states.len().saturating_sub(1).to_string(),
                ),
                None => ("–".to_owned(), "–".to_owned()),
            };
            value_row(
                ui,
                "path cost",
                &cost,
                "The sum of the move costs along the plan.",
            );
            value_row(ui, "path length", &len, "The number of moves in the plan.");
            value_row(
                ui,
                "current",
                &view.current.map_or("–".to_owned(), cell),
                "The state being expanded.",
            );
        });
        match (view.last, frame.and_then(|f| f.outcome)) {
            (Some(EventKind::NotFound), _) => {
                notice_ui(
                    ui,
                    Notice::Warning,
                    &format!(
                        "No path: Q ran empty after {} expansions, so the goal cannot be reached from the start.",
                        view.expanded
                    ),
                );
            }
            (_, Some(Outcome::Found { cost, .. })) => {
                let note = if self.kind == AlgKind::AStar
                    && matches!(self.heuristic, Heuristic::Manhattan)
                    && self.conn != Connectivity::Four
                {
                    " Manhattan overestimates diagonal moves, so this A* plan need not be the cheapest."
                } else if self.algorithm().is_cost_optimal() {
                    " This policy returns a cheapest plan."
                } else {
                    ""
                };
                notice_ui(
                    ui,
                    Notice::Info,
                    &format!("Goal reached with cost {}.{note}", format_number(cost, 3)),
                );
            }
            _ => {}
        }
    }

    fn algorithm_ui(&mut self, ui: &mut Ui) {
        self.update_view();
        if !matches!(self.cache.log, Some(Ok(_))) {
            return;
        }
        let title = if self.compare {
            format!("Forward search ({})", self.kind.name())
        } else {
            "Forward search".to_owned()
        };
        ui.label(RichText::new(title).strong());
        algorithm_listing_ui(ui, self.cache.view.last);
    }

    fn queue_ui(&mut self, ui: &mut Ui) {
        let cols = self.grid.cols();
        let cell = |x: usize| format!("({}, {})", x / cols, x % cols);
        self.update_view();
        if !matches!(self.cache.log, Some(Ok(_))) {
            return;
        }
        let alive = self.cache.view.alive;
        ui.label(RichText::new(format!("Queue Q ({alive} alive, in order)")).strong());
        let Some(frame) = self.frame().cloned() else {
            ui.label("Pause to list the queue with g, h and f.");
            return;
        };
        if frame.queue_top.is_empty() {
            ui.label("Q is empty.");
        } else {
            let rows = frame.queue_top.iter().map(|&(x, g, h, f)| {
                [
                    cell(x),
                    format_number(g, 2),
                    format_number(h, 2),
                    format_number(f, 2),
                ]
            });
            table_ui(ui, "gs_queue", &["cell", "g", "h", "f"], rows);
            if frame.queue_len > QUEUE_SHOWN {
                ui.label(format!("… and {} more", frame.queue_len - QUEUE_SHOWN));
            }
        }
    }

    fn exercise_ui(&mut self, ui: &mut Ui) {
        let inst = self.instance().clone();
        let cols = inst.grid.cols();
        ui.label(RichText::new("Exercise: the next expansion").strong());
        ui.label(format!(
            "{} (Manhattan heuristic, 4 neighbours) from the green cell (0, 0) to the red cell ({}, {}) has run {} events. Which cell does it take from Q next? Click it or type row, col. Any cell tied in priority counts.",
            inst.kind.name(),
            inst.goal.0,
            inst.goal.1,
            inst.step
        ));
        let w = ui.available_width().min(360.0);
        let size = egui::vec2(w, w * 0.72);
        let home = fit_camera_in(ExerciseInstance::ROWS, ExerciseInstance::COLS, size);
        let (start, goal) = (inst.start, inst.goal);
        if self.ex_camera == fit_camera(ExerciseInstance::ROWS, ExerciseInstance::COLS) {
            self.ex_camera = home;
        }
        let (r, drawn) = CellGrid::new("gs_ex_grid", &mut self.ex_camera, home)
            .size(size)
            .show(ui, &inst.colors, self.seed, |p| {
                let drawn = (p.to_screen(Vec2::ZERO), p.pixels_per_unit());
                let radius = (p.pixels_per_unit() * 0.3).clamp(2.5, 10.0);
                p.disc(
                    cell_center(start.0, start.1),
                    radius,
                    START,
                    egui::Stroke::NONE,
                );
                p.disc(
                    cell_center(goal.0, goal.1),
                    radius,
                    GOAL,
                    egui::Stroke::NONE,
                );
                drawn
            });
        self.drawn[1] = Some(drawn);
        if r.stroke_started
            && let Some(&(row, col)) = r.painted.first()
        {
            self.exercise.input = format!("{row}, {col}");
            self.exercise.feedback = None;
        }
        ui.label("Alive cells (row-major), with g and h:");
        let text: Vec<String> = inst
            .alive
            .iter()
            .map(|&(x, g, h)| {
                format!(
                    "({}, {}) g={} h={}",
                    x / cols,
                    x % cols,
                    format_number(g, 2),
                    format_number(h, 2)
                )
            })
            .collect();
        ui.label(RichText::new(text.join("; ")).monospace());
        list_exercise_ui(
            ui,
            "next cell",
            "Tie-break of the search (not asked here): the larger g first, then the earlier insertion.",
            "next cell",
            &mut self.exercise,
            |input| inst.check(input),
        );
        if ui.button("New exercise").clicked() {
            self.seed = next_seed(self.seed);
            self.exercise = ExerciseState::default();
        }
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
                let key = (self.version, self.step);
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
                    let key = (l.version, l.step);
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
        if !self.playing {
            return false;
        }
        let Some(total) = self.total() else {
            self.playing = false;
            return false;
        };
        self.play_acc += dt_secs.max(0.0) * self.speed;
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "non-negative, bounded below"
        )]
        let n = (self.play_acc.floor() as usize).min(MAX_EVENTS_PER_FRAME);
        self.play_acc = (self.play_acc - self.play_acc.floor()).min(1.0);
        self.step = (self.step + n).min(total);
        if self.step >= total {
            self.playing = false;
        }
        self.playing
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        KEYS
    }

    fn to_query(&self) -> Vec<(String, String)> {
        let mut out = Vec::new();
        let text = self.edited.then(|| encode_grid(&self.grid));
        match text {
            Some(t)
                if t.len() <= MAX_VALUE_LEN
                    && self.grid.rows() <= MAX_URL_SIDE
                    && self.grid.cols() <= MAX_URL_SIDE =>
            {
                out.push(("grid".to_owned(), t));
            }
            _ => {
                if self.generator != DEFAULT_GEN {
                    out.push(self.generator.param());
                }
            }
        }
        let in_url = out.first().is_some_and(|(k, _)| k == "grid");
        // The grid the link reproduces: the current one, unless it was edited but is too large for
        // the link (then the generator's; generating is the expensive part, and this runs every
        // frame).
        let generated;
        let url_grid = if in_url || !self.edited {
            &self.grid
        } else {
            generated = self.generator.generate();
            &generated
        };
        let (default_start, default_goal) = default_markers(url_grid);
        for (key, cell, default) in [
            ("start", self.start, default_start),
            ("goal", self.goal, default_goal),
        ] {
            if cell != default && url_grid.is_free(cell) {
                out.push((key.to_owned(), format!("{},{}", cell.0, cell.1)));
            }
        }
        if self.kind != AlgKind::AStar {
            out.push(("alg".to_owned(), self.kind.key().to_owned()));
        }
        if self.heuristic != Heuristic::Manhattan {
            let key = HEURISTICS
                .iter()
                .find(|(h, _, _)| *h == self.heuristic)
                .map_or("manhattan", |(_, k, _)| k);
            out.push(("h".to_owned(), key.to_owned()));
        }
        if self.conn != Connectivity::Four {
            let key = CONNECTIVITIES
                .iter()
                .find(|(c, _, _)| *c == self.conn)
                .map_or("4", |(_, k, _)| k);
            out.push(("conn".to_owned(), key.to_owned()));
        }
        if self.compare {
            out.push(("cmp".to_owned(), self.kind2.key().to_owned()));
        }
        if self.step != DEFAULT_STEP {
            out.push(("step".to_owned(), self.step.to_string()));
        }
        if self.speed.to_bits() != DEFAULT_SPEED.to_bits() {
            out.push(("speed".to_owned(), format_number(self.speed, 0)));
        }
        if self.camera_moved {
            out.push((
                "view".to_owned(),
                format!(
                    "{},{},{}",
                    format_number(f64::from(self.camera.center.x), 3),
                    format_number(f64::from(self.camera.center.y), 3),
                    format_number(f64::from(self.camera.half_extent), 3)
                ),
            ));
        }
        if self.seed != DEFAULT_SEED {
            out.push(("seed".to_owned(), self.seed.to_string()));
        }
        out
    }

    #[expect(clippy::too_many_lines, reason = "one reader per URL key, in order")]
    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        let mut have_grid = false;
        if let Some(g) = read_param(query, "grid", &mut issues, decode_grid) {
            self.grid = g;
            self.edited = true;
            have_grid = true;
            self.generator = DEFAULT_GEN.with_size((
                self.grid.rows().max(MIN_GEN_SIDE),
                self.grid.cols().max(MIN_GEN_SIDE),
            ));
        }
        for key in ["maze", "random"] {
            let Some(v) = query.get(key) else { continue };
            if have_grid {
                issues.push(ParamIssue::new(
                    key,
                    v,
                    "ignored: the link already has a grid (give only one of grid, maze, random)",
                ));
                continue;
            }
            match parse_gen(key, v) {
                Ok(spec) => {
                    self.generator = spec;
                    self.grid = spec.generate();
                    have_grid = true;
                }
                Err(e) => issues.push(ParamIssue::new(key, v, e)),
            }
        }
        (self.start, self.goal) = default_markers(&self.grid);
        self.camera = self.home();
        let grid = &self.grid;
        if let Some(c) = read_param(query, "start", &mut issues, |v| parse_cell(v, grid)) {
            self.start = c;
        }
        if let Some(c) = read_param(query, "goal", &mut issues, |v| parse_cell(v, grid)) {
            self.goal = c;
        }
        if let Some(k) = read_param(query, "alg", &mut issues, |v| {
            AlgKind::ALL
                .into_iter()
                .find(|k| k.key() == v)
                .ok_or_else(|| {
                    "the algorithm must be one of bfs, dfs, dijkstra, astar, wastar, greedy, bibfs"
                        .to_owned()
                })
        }) {
            self.kind = k;
        }
        if let Some(h) = read_param(query, "h", &mut issues, |v| {
            HEURISTICS
                .iter()
                .find(|(_, k, _)| *k == v)
                .map(|(h, _, _)| *h)
                .ok_or_else(|| {
                    "the heuristic must be one of manhattan, euclidean, octile, chebyshev, zero"
                        .to_owned()
                })
        }) {
            self.heuristic = h;
        }
        if let Some(c) = read_param(query, "conn", &mut issues, |v| {
            CONNECTIVITIES
                .iter()
                .find(|(_, k, _)| *k == v)
                .map(|(c, _, _)| *c)
                .ok_or_else(|| "the connectivity must be one of 4, 8nc, 8one, 8all".to_owned())
        }) {
            self.conn = c;
        }
        if let Some(k) = read_param(query, "cmp", &mut issues, |v| {
            AlgKind::ALL
                .into_iter()
                .find(|k| k.key() == v)
                .ok_or_else(|| {
                    "the second algorithm must be one of bfs, dfs, dijkstra, astar, wastar, greedy, bibfs"
                        .to_owned()
                })
        }) {
            self.compare = true;
            self.kind2 = k;
        }
        if let Some(s) = read_param(query, "step", &mut issues, |v| {
            v.trim()
                .parse::<usize>()
                .ok()
                .filter(|s| *s <= 100_000_000)
                .ok_or_else(|| {
                    "the step must be a whole number from 0 (a step past the end shows the end)"
                        .to_owned()
                })
        }) {
            self.step = s;
        }
        if let Some(s) = read_param(query, "speed", &mut issues, |v| {
            crate::url_state::parse_number(v, SPEED_RANGE)
                .map(f64::round)
                .map_err(|e| format!("events per second: {e}"))
        }) {
            self.speed = s;
        }
        if let Some(v) = read_param(query, "view", &mut issues, |v| {
            parse_list(v, 3, -1e5..=1e5)
                .and_then(|x| {
                    if (0.01..=1e4).contains(&x[2]) {
                        Ok(x)
                    } else {
                        Err("the half extent (third number) must be from 0.01 to 10000".to_owned())
                    }
                })
                .map_err(|e| format!("view centre x, y and half extent: {e}"))
        }) {
            #[expect(clippy::cast_possible_truncation, reason = "view coordinates")]
            let cam = Camera2d::new(Vec2::new(v[0] as f32, v[1] as f32), v[2] as f32);
            self.camera = cam;
            self.camera_moved = true;
        }
        read_seed(query, &mut self.seed, &mut issues);
        self.changed();
        // A step past the end shows the end.
        self.total();
        issues
    }
}
