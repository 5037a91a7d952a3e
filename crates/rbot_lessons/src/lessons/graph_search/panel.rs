//! The side panel: the introduction and legend, the search pickers, the playback controls, the
//! values and outcome of the search, and the generic search's pseudo-code and queue (the listing
//! and the queue table are shared with `discrete_planning`).

use egui::{Color32, RichText, Ui};
use rbot_core::planning::Heuristic;
use rbot_core::planning::Outcome;
use rbot_core::planning::grid::Connectivity;

use crate::playback::PlaybackUi;
use crate::url_state::format_number;
use crate::widgets::{Notice, legend_ui, notice_ui, table_ui, value_row};

use super::model::{
    AlgKind, CONNECTIVITIES, EventKind, HEURISTICS, connectivity_name, heuristic_name,
};
use super::{ALIVE, CURRENT, DEAD, FREE, MAX_LOGGED_EVENTS, QUEUE_SHOWN, SPEED_RANGE, WALL};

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

/// The heading `title` and the generic search's pseudo-code ([`ALGORITHM_LINES`]) with the lines
/// that `last` (the event just played) executed highlighted.
pub(crate) fn algorithm_listing_ui(ui: &mut Ui, title: &str, last: Option<EventKind>) {
    ui.label(RichText::new(title).strong());
    let lines = lines_of(last);
    for (i, text) in ALGORITHM_LINES.iter().enumerate() {
        let mut t = RichText::new(*text).monospace();
        if lines.contains(&i) {
            t = t.strong().background_color(ALIVE).color(Color32::BLACK);
        }
        ui.label(t);
    }
}

/// The queue Q in the order it is served, one row of `columns` per state (table `id`), or "Q is
/// empty.".
pub(crate) fn queue_table_ui<const N: usize>(
    ui: &mut Ui,
    id: &str,
    columns: &[&str; N],
    rows: Vec<[String; N]>,
) {
    if rows.is_empty() {
        ui.label("Q is empty.");
    } else {
        table_ui(ui, id, columns, rows);
    }
}

impl super::GraphSearch {
    pub(super) fn intro_ui(ui: &mut Ui) {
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

    pub(super) fn search_ui(&mut self, ui: &mut Ui) {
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

    /// Play/Pause, Step back, Step, Reset search, To the end, the speed and the event timeline.
    pub(super) fn playback_ui(&mut self, ui: &mut Ui) {
        let total = self.total().unwrap_or(0);
        let options = PlaybackUi::new("event")
            .rewind(Some("Reset search"))
            .speed(SPEED_RANGE, "events/s");
        self.playback.ui(ui, total, &options);
    }

    #[expect(
        clippy::too_many_lines,
        reason = "one panel: the values and the outcome"
    )]
    pub(super) fn stats_ui(&mut self, ui: &mut Ui) {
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

    pub(super) fn algorithm_ui(&mut self, ui: &mut Ui) {
        self.update_view();
        if !matches!(self.cache.log, Some(Ok(_))) {
            return;
        }
        let title = if self.compare {
            format!("Forward search ({})", self.kind.name())
        } else {
            "Forward search".to_owned()
        };
        algorithm_listing_ui(ui, &title, self.cache.view.last);
    }

    pub(super) fn queue_ui(&mut self, ui: &mut Ui) {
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
        let rows = frame
            .queue_top
            .iter()
            .map(|&(x, g, h, f)| {
                [
                    cell(x),
                    format_number(g, 2),
                    format_number(h, 2),
                    format_number(f, 2),
                ]
            })
            .collect();
        queue_table_ui(ui, "gs_queue", &["cell", "g", "h", "f"], rows);
        // More than QUEUE_SHOWN alive states: the table above is not empty.
        if frame.queue_len > QUEUE_SHOWN {
            ui.label(format!("… and {} more", frame.queue_len - QUEUE_SHOWN));
        }
    }
}
