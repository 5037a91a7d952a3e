//! The side panel: the graph editor (presets, picking, adding and removing edges and nodes, `x_I`
//! and `X_G`) and the edits it makes, the policy, the stepping controls with the outcome, the model
//! `(X, U(x), f, x_I, X_G)` as sets and a table, and the search's pseudo-code and queue (shared
//! with `graph_search`).

use egui::{RichText, Ui};
use rbot_core::planning::Outcome;

use crate::lessons::graph_search::{
    ALIVE, AlgKind, CURRENT, DEAD, EventKind, GOAL, START, algorithm_listing_ui, queue_table_ui,
};
use crate::playback::PlaybackUi;
use crate::url_state::format_number;
use crate::widgets::{Notice, legend_ui, notice_ui, table_ui, value_row};

use super::model::{Edge, Node, Preset, Replay, round1};
use super::{MAX_COST, MAX_EDGES, MAX_NODES, UNVISITED};

impl super::DiscretePlanning {
    /// Adds the edge `picked[0] → picked[1]` with `new_cost`.
    pub fn add_edge(&mut self) {
        let [a, b] = self.picked[..] else {
            self.message = Some("Pick two nodes first (click them in the graph).".to_owned());
            return;
        };
        if self.model.edges.len() >= MAX_EDGES {
            self.message = Some(format!("The graph already has {MAX_EDGES} edges."));
            return;
        }
        self.model.edges.push(Edge {
            from: a,
            to: b,
            cost: round1(self.new_cost.clamp(0.0, MAX_COST)),
        });
        self.edited();
    }

    /// Removes every edge `picked[0] → picked[1]`.
    pub fn remove_edge(&mut self) {
        let [a, b] = self.picked[..] else {
            self.message = Some("Pick two nodes first (click them in the graph).".to_owned());
            return;
        };
        let before = self.model.edges.len();
        self.model.edges.retain(|e| (e.from, e.to) != (a, b));
        if self.model.edges.len() == before {
            self.message = Some(format!(
                "There is no edge {} → {}.",
                self.model.nodes[a].name, self.model.nodes[b].name
            ));
        } else {
            self.edited();
        }
    }

    /// Adds a node with the first free name.
    pub fn add_node(&mut self) {
        if self.model.nodes.len() >= MAX_NODES {
            self.message = Some(format!("The graph already has {MAX_NODES} nodes."));
            return;
        }
        let name = ('A'..='Z')
            .map(String::from)
            .find(|s| self.model.nodes.iter().all(|n| &n.name != s))
            .unwrap_or_else(|| "Z9".to_owned());
        #[expect(clippy::cast_precision_loss, reason = "≤ 12 nodes")]
        let x = 1.0 + self.model.nodes.len() as f64 % 8.0;
        self.model.nodes.push(Node {
            name,
            pos: (x, 7.0),
        });
        self.goals.push(false);
        self.edited();
    }

    /// Picks node `i` (keeps the last two picked).
    pub fn pick(&mut self, i: usize) {
        if i >= self.model.nodes.len() {
            return;
        }
        if let Some(k) = self.picked.iter().position(|&j| j == i) {
            self.picked.remove(k);
            return;
        }
        self.picked.push(i);
        if self.picked.len() > 2 {
            self.picked.remove(0);
        }
    }

    fn picked_text(&self) -> String {
        let name = |i: usize| self.model.nodes[i].name.clone();
        match self.picked[..] {
            [] => "none".to_owned(),
            [a] => name(a),
            [a, b] => format!("{} → {}", name(a), name(b)),
            _ => String::new(),
        }
    }

    pub(super) fn intro_ui(ui: &mut Ui) {
        ui.heading("Discrete feasible planning");
        ui.label(
            "A planning problem on a finite graph: the states X are the nodes, the actions U(x) \
             of a state are its outgoing edges, and the transition f(x, u) is the node an edge \
             leads to. A plan is a sequence of actions from the initial state x_I to any state \
             of the goal set X_G; each action has a cost l(x, u).",
        );
        legend_ui(
            ui,
            &[
                (UNVISITED, "unvisited"),
                (ALIVE, "alive (in Q)"),
                (DEAD, "dead"),
                (CURRENT, "expanding"),
                (START, "x_I ring"),
                (GOAL, "X_G ring"),
            ],
        );
    }

    pub(super) fn editor_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Graph").strong());
        ui.horizontal_wrapped(|ui| {
            for p in Preset::ALL {
                if ui
                    .selectable_label(self.preset == Some(p), p.name())
                    .clicked()
                {
                    self.load_preset(p);
                }
            }
        });
        ui.label("Click nodes to pick them (from, then to); drag a node to move it.");
        egui::Grid::new("dp_pick").num_columns(2).show(ui, |ui| {
            value_row(
                ui,
                "picked",
                &self.picked_text(),
                "The nodes the edit buttons act on",
            );
        });
        ui.horizontal_wrapped(|ui| {
            let l = ui.label("edge cost");
            ui.add(
                egui::DragValue::new(&mut self.new_cost)
                    .range(0.0..=MAX_COST)
                    .speed(0.1)
                    .max_decimals(1),
            )
            .labelled_by(l.id);
            if ui.button("Add edge").clicked() {
                self.add_edge();
            }
            if ui.button("Remove edge").clicked() {
                self.remove_edge();
            }
        });
        ui.horizontal_wrapped(|ui| {
            if ui.button("Set as x_I").clicked() {
                if let Some(&i) = self.picked.first() {
                    self.start = i;
                    self.message = None;
                } else {
                    self.message = Some("Pick a node first.".to_owned());
                }
            }
            if ui.button("Toggle goal").clicked() {
                if let Some(&i) = self.picked.first() {
                    self.goals[i] = !self.goals[i];
                    self.message = None;
                } else {
                    self.message = Some("Pick a node first.".to_owned());
                }
            }
            if ui.button("Add node").clicked() {
                self.add_node();
            }
        });
        if let Some(m) = &self.message {
            notice_ui(ui, Notice::Info, m);
        }
    }

    pub(super) fn search_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Search").strong());
        ui.horizontal_wrapped(|ui| {
            for k in [
                AlgKind::Bfs,
                AlgKind::Dfs,
                AlgKind::Dijkstra,
                AlgKind::AStar,
                AlgKind::WeightedAStar,
                AlgKind::Greedy,
                AlgKind::BiBfs,
            ] {
                if ui.selectable_label(self.kind == k, k.name()).clicked() {
                    self.kind = k;
                }
            }
        });
        let h = if self.kind.uses_heuristic() {
            " with h = straight-line distance to the nearest goal (admissible only if no edge costs less than its length)"
        } else {
            ""
        };
        ui.label(format!("Q is served by {}{h}.", self.kind.order()));
    }

    /// Step back, Step, Reset search, To the end and the event timeline, then the events played,
    /// the expansions and the outcome.
    pub(super) fn playback_ui(&mut self, ui: &mut Ui, r: &Replay) {
        // An edit may have shortened the search: step from the last event there is.
        self.playback.clamp(r.total);
        let options = PlaybackUi::new("event")
            .rewind(Some("Reset search"))
            .without_play();
        self.playback.ui(ui, r.total, &options);
        egui::Grid::new("dp_ev").num_columns(2).show(ui, |ui| {
            value_row(
                ui,
                "event",
                &format!("{} of {}", r.at, r.total),
                "Search events played so far",
            );
            value_row(
                ui,
                "expanded",
                &r.expansions.to_string(),
                "States taken from Q",
            );
        });
        let text = match (r.outcome, &r.plan) {
            (Some(Outcome::Found { cost, .. }), Some(plan)) => {
                let names: Vec<&str> = plan
                    .states
                    .iter()
                    .map(|&x| self.model.nodes[x].name.as_str())
                    .collect();
                Some((
                    Notice::Info,
                    format!(
                        "Goal reached: plan {} with cost {}.",
                        names.join(" → "),
                        format_number(cost, 1)
                    ),
                ))
            }
            (Some(Outcome::NotFound), _) => Some((
                Notice::Warning,
                "No plan: Q ran empty before any goal state was reached.".to_owned(),
            )),
            _ => None,
        };
        if !self.goals.iter().any(|&g| g) {
            notice_ui(
                ui,
                Notice::Warning,
                "X_G is empty: pick a node and toggle it as a goal.",
            );
        }
        if let Some((k, t)) = text {
            notice_ui(ui, k, &t);
        }
    }

    pub(super) fn model_ui(&self, ui: &mut Ui) {
        let names: Vec<&str> = self.model.nodes.iter().map(|n| n.name.as_str()).collect();
        ui.label(RichText::new("The model").strong());
        ui.label(format!("X = {{{}}}", names.join(", ")));
        ui.label(format!("x_I = {}", names.get(self.start).unwrap_or(&"?")));
        let goals: Vec<&str> = (0..names.len())
            .filter(|&i| self.goals[i])
            .map(|i| names[i])
            .collect();
        ui.label(format!("X_G = {{{}}}", goals.join(", ")));
        for (i, n) in names.iter().enumerate() {
            let us: Vec<String> = (1..=self.model.edges.iter().filter(|e| e.from == i).count())
                .map(|k| format!("u{k}"))
                .collect();
            ui.label(RichText::new(format!("U({n}) = {{{}}}", us.join(", "))).monospace());
        }
        ui.label(RichText::new("Transition function f and cost l").strong());
        let rows = self.model.edges.iter().enumerate().map(|(k, e)| {
            [
                names[e.from].to_string(),
                format!("u{}", self.model.action_of(k) + 1),
                names[e.to].to_string(),
                format_number(e.cost, 1),
            ]
        });
        table_ui(ui, "dp_f", &["x", "u", "x' = f(x, u)", "l(x, u)"], rows);
        if self.model.edges.is_empty() {
            ui.label("No actions yet: add an edge.");
        }
    }

    pub(super) fn algorithm_ui(ui: &mut Ui, r: &Replay) {
        algorithm_listing_ui(ui, "Forward search", r.last.as_ref().map(EventKind::of));
    }

    pub(super) fn queue_ui(&self, ui: &mut Ui, r: &Replay) {
        ui.label(RichText::new(format!("Queue Q ({} in order)", r.queue.len())).strong());
        let name = |i: usize| self.model.nodes[i].name.clone();
        let rows = r
            .queue
            .iter()
            .map(|&x| {
                [
                    name(x),
                    format_number(r.g[x], 1),
                    format_number(r.h[x], 2),
                    r.parent[x].map_or_else(|| "–".to_owned(), name),
                ]
            })
            .collect();
        queue_table_ui(ui, "dp_queue", &["state", "g", "h", "parent"], rows);
    }
}
