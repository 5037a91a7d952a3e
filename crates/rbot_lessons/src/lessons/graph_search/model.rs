//! What the lesson computes for its grid: the seeded grid generators, the policies, heuristics and
//! connectivities offered, the default start and goal, the whole search recorded event by event
//! ([`EventLog`]), a replay of its first events ([`Frame`]) and the cell colours of a search state.

use egui::Color32;
use rbot_core::planning::grid::{Connectivity, Grid, GridError};
use rbot_core::planning::{Algorithm, Heuristic, Outcome, Plan, Search, SearchEvent, Status, maze};
use rbot_scene::cell_grid::CellColors;

use super::{ALIVE, CURRENT, DEAD, QUEUE_SHOWN, WALL, WEIGHTED_A_STAR_W};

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

    /// The generator's seed.
    pub(super) fn seed(self) -> u64 {
        match self {
            Self::Maze { seed, .. } | Self::Random { seed, .. } => seed,
        }
    }

    pub(super) fn size(self) -> (usize, usize) {
        match self {
            Self::Maze { rows, cols, .. } | Self::Random { rows, cols, .. } => (rows, cols),
        }
    }

    pub(super) fn with_size(self, (r, c): (usize, usize)) -> Self {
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

pub(super) const HEURISTICS: [(Heuristic, &str, &str); 5] = [
    (Heuristic::Manhattan, "manhattan", "Manhattan"),
    (Heuristic::Euclidean, "euclidean", "Euclidean"),
    (Heuristic::Octile, "octile", "Octile"),
    (Heuristic::Chebyshev, "chebyshev", "Chebyshev"),
    (Heuristic::Zero, "zero", "Zero"),
];

pub(super) const CONNECTIVITIES: [(Connectivity, &str, &str); 4] = [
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

pub(super) fn heuristic_name(h: Heuristic) -> &'static str {
    HEURISTICS
        .iter()
        .find(|(x, _, _)| *x == h)
        .map_or("", |(_, _, n)| n)
}

pub(super) fn connectivity_name(c: Connectivity) -> &'static str {
    CONNECTIVITIES
        .iter()
        .find(|(x, _, _)| *x == c)
        .map_or("", |(_, _, n)| n)
}

/// The first free cell at or after `cell` in row-major order (before it, searching backwards),
/// wrapping around.
pub(super) fn nearest_free(
    grid: &Grid,
    cell: (usize, usize),
    backwards: bool,
) -> Option<(usize, usize)> {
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
pub(super) fn default_markers(grid: &Grid) -> ((usize, usize), (usize, usize)) {
    let corner = (grid.rows() - 1, grid.cols() - 1);
    (
        nearest_free(grid, (0, 0), false).unwrap_or((0, 0)),
        nearest_free(grid, corner, true).unwrap_or(corner),
    )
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

/// The state an event concerns (`None` for the final event).
fn event_state(e: &SearchEvent) -> Option<usize> {
    match *e {
        SearchEvent::Expanded { state }
        | SearchEvent::Discovered { state, .. }
        | SearchEvent::Relaxed { state, .. }
        | SearchEvent::AlreadyVisited { state } => Some(state),
        SearchEvent::Done(_) => None,
    }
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
        let state = event_state(&e);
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

pub(super) fn cell_color(grid: &Grid, status: Status, current: bool, x: usize) -> Color32 {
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
pub(super) fn replay_with(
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
        let state = event_state(&e);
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
