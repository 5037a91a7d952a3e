//! Lesson `discrete_planning`: discrete feasible planning (chapter 6): a small editable graph that
//! shows the model `(X, U(x), f, x_I, X_G)` explicitly — the named states, the action sets as
//! labelled outgoing edges with costs, the transition function as a table, the initial state and a
//! goal set — and the generic forward search of `rbot_core::planning` stepped event by event on it.
//!
//! The graph is an `rbot_core::planning::graph::Graph`; the search is `planning::Search` over its
//! `GraphProblem`, seen through a thin adapter that replaces the single goal by the goal set
//! `X_G` (the search itself is the core's). The graph is tiny (≤ 12 nodes, ≤ 40 edges), so the
//! lesson replays the first `step` events whenever it draws.
//!
//! URL parameters (each left out while it has its default):
//! - `preset=` `notes` (default), `trap` or `unreachable`; or an edited graph as
//!   `nodes=name:x,y;…` (at most [`MAX_NODES`], names of 1 to 3 letters or digits, coordinates
//!   from 0 to [`MAX_COORD`] to 0.1) with `edges=from>to:cost;…` (node numbers, at most
//!   [`MAX_EDGES`], costs from 0 to [`MAX_COST`] to 0.1); not both a preset and nodes.
//! - `start=` the name of `x_I` (default the first node); `goals=` the names in `X_G`, comma
//!   separated, or `none` (default the last node).
//! - `alg=` `bfs`, `dfs`, `dijkstra` (default), `astar`, `wastar`, `greedy` or `bibfs`.
//! - `step=` events played, a whole number up to 100 000 (default 6; past the end shows the end).
//! - `seed=` the exercise's seed (default 1).
//!
//! Files:
//! - `model.rs`: the graph ([`Model`], [`Preset`]), the goal-set problem and the search replayed
//!   to a step ([`Replay`]).
//! - `state.rs`: the URL state (`query_pairs` / `read_query`) and the graph's link form.
//! - `panel.rs`: the side panel: the graph editor and its edits, the policy, the playback, the
//!   model's sets and table, the pseudo-code and the queue.
//! - `scene.rs`: the graph view: nodes, edges with their action labels, the search tree and plan;
//!   picking and dragging nodes.
//! - `exercise.rs`: the optimal plan cost exercise ([`ExerciseInstance`]).

use egui::{Color32, Ui};
use rbot_scene::Camera2d;
use rbot_scene::glam::Vec2;

use crate::exercise::{ExerciseSeed, ExerciseState};
use crate::layout::{self, SidePanel};
use crate::lessons::graph_search::AlgKind;
use crate::playback::Playback;
use crate::url_state::{ParamIssue, Query};
use crate::{Chapter, Lesson};

mod exercise;
mod model;
mod panel;
mod scene;
mod state;

pub use exercise::ExerciseInstance;
pub use model::{Edge, GoalSetProblem, Model, Node, Preset, Replay, replay};
pub use state::{decode_edges, decode_nodes};

use scene::home_of;

/// The lesson id (URL slug).
pub const ID: &str = "discrete_planning";
/// The most nodes a graph may have.
pub const MAX_NODES: usize = 12;
/// The most edges a graph may have.
pub const MAX_EDGES: usize = 40;
/// Node coordinates are within `0 ..= MAX_COORD`.
pub const MAX_COORD: f64 = 20.0;
/// Edge costs are within `0 ..= MAX_COST`.
pub const MAX_COST: f64 = 99.9;

const DEFAULT_STEP: usize = 6;
const DEFAULT_SEED: u64 = 1;
const DEFAULT_ALG: AlgKind = AlgKind::Dijkstra;
const MAX_STEP: usize = 100_000;
const NODE_PX: f32 = 13.0;

const KEYS: &[&str] = &[
    "preset", "nodes", "edges", "start", "goals", "alg", "step", "seed",
];

const UNVISITED: Color32 = Color32::from_rgb(225, 228, 234);
const EDGE: Color32 = Color32::from_rgb(120, 125, 135);
const TREE: Color32 = Color32::from_rgb(40, 60, 110);

/// The lesson state.
pub struct DiscretePlanning {
    /// The graph.
    pub model: Model,
    preset: Option<Preset>,
    /// `x_I`.
    pub start: usize,
    /// Membership of `X_G`.
    pub goals: Vec<bool>,
    /// The policy.
    pub kind: AlgKind,
    /// The search's play head (stepped by hand): `position` events are played.
    pub playback: Playback,
    /// The exercise seed.
    pub seed: ExerciseSeed,
    /// The nodes picked (at most two: from, to).
    pub picked: Vec<usize>,
    /// The cost of an edge to add.
    pub new_cost: f64,
    camera: Camera2d,
    ex_camera: Camera2d,
    dragging: Option<usize>,
    drawn: Vec<egui::Pos2>,
    message: Option<String>,
    exercise: ExerciseState,
    instance: Option<(u64, ExerciseInstance)>,
}

impl Default for DiscretePlanning {
    fn default() -> Self {
        let mut l = Self {
            model: Model::default(),
            preset: None,
            start: 0,
            goals: Vec::new(),
            kind: DEFAULT_ALG,
            // Stepped by hand: there is no Play, so the speed is never used.
            playback: Playback::new(DEFAULT_STEP, 1.0),
            seed: ExerciseSeed::new(DEFAULT_SEED),
            picked: Vec::new(),
            new_cost: 2.0,
            camera: Camera2d::new(Vec2::ZERO, 1.0),
            ex_camera: Camera2d::new(Vec2::ZERO, 1.0),
            dragging: None,
            drawn: Vec::new(),
            message: None,
            exercise: ExerciseState::default(),
            instance: None,
        };
        l.load_preset(Preset::Notes);
        l.playback.position = DEFAULT_STEP;
        l
    }
}

impl DiscretePlanning {
    /// Loads a preset graph (first node `x_I`, last node the only goal).
    pub fn load_preset(&mut self, preset: Preset) {
        self.model = preset.model();
        self.preset = Some(preset);
        self.default_markers();
        self.camera = home_of(&self.model);
        self.playback.rewind();
        self.picked.clear();
        self.message = None;
    }

    pub(super) fn default_markers(&mut self) {
        let n = self.model.nodes.len();
        self.start = 0;
        self.goals = vec![false; n];
        if let Some(g) = self.goals.last_mut() {
            *g = true;
        }
    }

    pub(super) fn edited(&mut self) {
        self.preset = None;
        self.message = None;
    }

    /// The search state now.
    pub fn replay(&self) -> Replay {
        replay(
            &self.model,
            self.start,
            &self.goals,
            self.kind,
            self.playback.position,
        )
    }

    fn main_ui(&mut self, ui: &mut Ui) {
        let r = self.replay();
        self.playback_ui(ui, &r);
        let r = self.replay();
        let w = ui.available_width().max(120.0);
        let h = (w * 0.5).min(ui.available_height() * 0.5).max(160.0);
        self.view_ui(ui, egui::vec2(w, h), &r);
        let r = self.replay();
        ui.separator();
        egui::ScrollArea::vertical()
            .id_salt("dp_main_scroll")
            .show(ui, |ui| {
                ui.columns(2, |c| {
                    self.model_ui(&mut c[0]);
                    Self::algorithm_ui(&mut c[1], &r);
                    c[1].separator();
                    self.queue_ui(&mut c[1], &r);
                });
            });
    }
}

impl Lesson for DiscretePlanning {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Discrete feasible planning"
    }

    fn chapter(&self) -> Chapter {
        Chapter::MotionPlanning
    }

    fn summary(&self) -> &'static str {
        "States, actions, transitions, x_I and X_G on a small graph, searched step by step."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "dp",
            &SidePanel::within(400.0, 340.0..=560.0),
            |l, ui| {
                Self::intro_ui(ui);
                ui.separator();
                l.editor_ui(ui);
                ui.separator();
                l.search_ui(ui);
                ui.separator();
                l.exercise_ui(ui);
            },
            |l, ui, ()| l.main_ui(ui),
            |l, ui| {
                Self::intro_ui(ui);
                let r = l.replay();
                l.playback_ui(ui, &r);
                let r = l.replay();
                let w = ui.available_width();
                l.view_ui(ui, egui::vec2(w, (w * 0.6).clamp(160.0, 360.0)), &r);
                let r = l.replay();
                ui.separator();
                l.editor_ui(ui);
                ui.separator();
                l.search_ui(ui);
                ui.separator();
                l.model_ui(ui);
                ui.separator();
                Self::algorithm_ui(ui, &r);
                ui.separator();
                l.queue_ui(ui, &r);
                ui.separator();
                l.exercise_ui(ui);
            },
        );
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
