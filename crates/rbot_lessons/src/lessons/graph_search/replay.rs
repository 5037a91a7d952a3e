//! The recorded search brought to the play head: the statuses and cell colours after the events
//! shown, kept up to date event by event ([`Cache`], with the rows each frame changes), and the
//! replayed [`Frame`] (queue, costs, plan) when it is affordable.

use crate::url_state::format_number;
use rbot_core::planning::grid::{Connectivity, Grid};
use rbot_core::planning::{Algorithm, Status};
use rbot_scene::cell_grid::CellColors;

use super::WALL;
use super::model::{EventKind, EventLog, Frame, LoggedEvent, cell_color, record, replay_with};

/// The statuses after the first `at` events of a log, kept up to date incrementally.
#[derive(Clone, Debug, Default)]
pub(super) struct StatusView {
    statuses: Vec<Status>,
    pub(super) at: usize,
    pub(super) expanded: usize,
    pub(super) alive: usize,
    pub(super) peak: usize,
    pub(super) current: Option<usize>,
    pub(super) last: Option<EventKind>,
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

/// The most work (grid cells plus events, what a replay of the search from the start costs) for
/// which the queue, costs and plan are listed while playing or while the timeline is dragged:
/// every frame of those changes the step and so needs a new replay. Beyond it they are listed
/// once paused (a 40 × 40 grid is listed through 48 000 events, a 500 × 500 one never while
/// playing).
pub const DETAIL_WHILE_PLAYING: usize = 50_000;

/// Cached results for the current problem.
#[derive(Clone, Debug)]
pub(super) struct Cache {
    /// The problem version the log was recorded for.
    log_version: u64,
    pub(super) log: Option<Result<EventLog, String>>,
    pub(super) view: StatusView,
    /// Set when the grid changed without a new log (while painting): recolour everything.
    pub(super) recolour: bool,
    pub(super) frame: Option<Frame>,
    pub(super) frame_key: (u64, usize),
    pub(super) colors_version: u64,
    pub(super) colors: CellColors,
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
pub(super) struct World<'a> {
    pub(super) grid: &'a Grid,
    pub(super) start: (usize, usize),
    pub(super) goal: (usize, usize),
    pub(super) conn: Connectivity,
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

    pub(super) fn frame(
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
    pub(super) fn summary(&self, name: &str, key: (u64, usize)) -> String {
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

impl super::GraphSearch {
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
            self.playback.clamp(t);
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

    pub(super) fn total(&mut self) -> Option<usize> {
        self.ensure_log();
        self.total_now()
    }

    /// Brings the statuses and the colours to the current step.
    pub(super) fn update_view(&mut self) {
        self.ensure_log();
        self.cache.update_view(&self.grid, self.playback.position);
        if self.compare {
            self.cache2.update_view(&self.grid, self.playback.position);
        }
    }

    pub(super) fn detail_allowed(&self) -> bool {
        let moving = self.playback.is_moving();
        !(self.dragging
            || (moving && self.grid.len() + self.playback.position > DETAIL_WHILE_PLAYING))
    }

    /// The queue, costs and plan at the current step (a replay of the search), when affordable:
    /// always when paused, while playing or scrubbing only within [`DETAIL_WHILE_PLAYING`].
    pub(super) fn frame(&mut self) -> Option<&Frame> {
        let allowed = self.detail_allowed();
        let w = World {
            grid: &self.grid,
            start: self.start,
            goal: self.goal,
            conn: self.conn,
        };
        let a = self.kind.algorithm(self.heuristic);
        self.cache
            .frame(&w, a, self.version, self.playback.position, allowed)
    }
}
