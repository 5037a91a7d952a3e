//! Discrete feasible planning (chapter 6): a small editable graph that shows the model
//! `(X, U(x), f, x_I, X_G)` explicitly — the named states, the action sets as labelled outgoing
//! edges with costs, the transition function as a table, the initial state and a goal set — and
//! the generic forward search of `rbot_core::planning` stepped event by event on it.
//!
//! The graph is an `rbot_core::planning::graph::Graph`; the search is `planning::Search` over its
//! `GraphProblem`, seen through a thin adapter that replaces the single goal by the goal set
//! `X_G` (the search itself is the core's). The graph is tiny (≤ 12 nodes, ≤ 40 edges), so the
//! lesson replays the first `step` events whenever it draws.

use egui::{Color32, RichText, Stroke, Ui};
use rbot_core::planning::graph::{Graph, GraphProblem};
use rbot_core::planning::{Heuristic, Outcome, Plan, Problem, Search, SearchEvent, Status};
use rbot_scene::glam::Vec2;
use rbot_scene::{Camera2d, View2d};

use crate::exercise::{ExerciseState, Feedback, numeric_exercise_ui};
use crate::layout::{self, SidePanel};
use crate::lessons::graph_search::{
    ALIVE, AlgKind, CURRENT, DEAD, EventKind, GOAL, PATH, START, algorithm_listing_ui,
};
use crate::space::{SplitMix64, next_seed, read_seed};
use crate::url_state::{ParamIssue, Query, format_number, read_param};
use crate::widgets::{Notice, legend_ui, notice_ui, table_ui, value_row};
use crate::{Chapter, Lesson};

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

/// A state of the graph: its name and where it is drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// One to three letters or digits.
    pub name: String,
    /// The drawing position (also used by the Euclidean heuristic).
    pub pos: (f64, f64),
}

/// A directed edge: an action of `from` leading to `to` with a cost.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    /// The node the action is applied in.
    pub from: usize,
    /// `f(from, u)`.
    pub to: usize,
    /// `l(from, u) ≥ 0`.
    pub cost: f64,
}

/// An editable graph (the lesson's copy of the `Graph` it builds).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Model {
    /// The states, numbered in order.
    pub nodes: Vec<Node>,
    /// The actions, in order (the action number `u` of an edge is its rank among the edges
    /// leaving the same node).
    pub edges: Vec<Edge>,
}

/// The preset graphs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// A small graph in the spirit of the notes' example.
    Notes,
    /// A graph where the plan with fewest actions is not the cheapest (BFS ≠ Dijkstra).
    Trap,
    /// A graph whose goal cannot be reached.
    Unreachable,
}

impl Preset {
    /// Every preset.
    pub const ALL: [Self; 3] = [Self::Notes, Self::Trap, Self::Unreachable];

    /// The button label.
    pub fn name(self) -> &'static str {
        match self {
            Self::Notes => "Notes' example",
            Self::Trap => "Weighted shortcut trap",
            Self::Unreachable => "Unreachable goal",
        }
    }

    fn key(self) -> &'static str {
        match self {
            Self::Notes => "notes",
            Self::Trap => "trap",
            Self::Unreachable => "unreachable",
        }
    }

    /// The graph of the preset.
    pub fn model(self) -> Model {
        type Spec = (
            &'static [(&'static str, f64, f64)],
            &'static [(usize, usize, f64)],
        );
        let (nodes, edges): Spec = match self {
            Self::Notes => (
                &[
                    ("A", 1.0, 3.0),
                    ("B", 3.0, 5.0),
                    ("C", 3.0, 1.0),
                    ("D", 6.0, 5.0),
                    ("E", 6.0, 1.0),
                    ("G", 8.0, 3.0),
                ],
                &[
                    (0, 1, 3.0),
                    (0, 2, 3.0),
                    (1, 3, 3.0),
                    (1, 2, 4.0),
                    (2, 4, 3.0),
                    (3, 1, 3.0),
                    (3, 5, 3.0),
                    (4, 3, 5.0),
                    (4, 5, 4.0),
                ],
            ),
            Self::Trap => (
                &[
                    ("S", 1.0, 1.0),
                    ("A", 3.0, 4.0),
                    ("B", 6.0, 4.0),
                    ("T", 8.0, 1.0),
                ],
                &[(0, 3, 12.0), (0, 1, 4.0), (1, 2, 3.0), (2, 3, 4.0)],
            ),
            Self::Unreachable => (
                &[
                    ("A", 1.0, 3.0),
                    ("B", 3.0, 5.0),
                    ("C", 3.0, 1.0),
                    ("D", 6.0, 3.0),
                    ("G", 8.0, 3.0),
                ],
                &[
                    (0, 1, 3.0),
                    (1, 2, 4.0),
                    (2, 0, 3.0),
                    (3, 4, 2.0),
                    (4, 3, 2.0),
                ],
            ),
        };
        Model {
            nodes: nodes
                .iter()
                .map(|&(n, x, y)| Node {
                    name: n.to_owned(),
                    pos: (x, y),
                })
                .collect(),
            edges: edges
                .iter()
                .map(|&(from, to, cost)| Edge { from, to, cost })
                .collect(),
        }
    }
}

impl Model {
    /// The `rbot_core` graph: the nodes with their positions, then the edges in order.
    pub fn graph(&self) -> Graph {
        let mut g = Graph::new();
        for n in &self.nodes {
            // Names are unique by construction; a duplicate would only drop the node.
            let _ = g.add_node_at(&n.name, n.pos);
        }
        for e in &self.edges {
            let _ = g.add_edge(e.from, e.to, e.cost);
        }
        g
    }

    /// The action number of edge `k` (its rank among the edges leaving the same node).
    pub fn action_of(&self, k: usize) -> usize {
        let from = self.edges[k].from;
        self.edges[..k].iter().filter(|e| e.from == from).count()
    }

    /// `"A:1,3;B:3,5"`.
    pub fn encode_nodes(&self) -> String {
        self.nodes
            .iter()
            .map(|n| {
                format!(
                    "{}:{},{}",
                    n.name,
                    format_number(n.pos.0, 1),
                    format_number(n.pos.1, 1)
                )
            })
            .collect::<Vec<_>>()
            .join(";")
    }

    /// `"0>1:3;0>2:2.5"` (node numbers).
    pub fn encode_edges(&self) -> String {
        self.edges
            .iter()
            .map(|e| format!("{}>{}:{}", e.from, e.to, format_number(e.cost, 1)))
            .collect::<Vec<_>>()
            .join(";")
    }
}

fn round1(x: f64) -> f64 {
    (x * 10.0).round() / 10.0
}

fn valid_name(name: &str) -> bool {
    (1..=3).contains(&name.len()) && name.chars().all(|c| c.is_ascii_alphanumeric())
}

/// Reads the `nodes=` value.
///
/// # Errors
/// A reason: a bad entry, a repeated name, too many nodes.
pub fn decode_nodes(text: &str) -> Result<Vec<Node>, String> {
    let parts: Vec<&str> = text.split(';').filter(|p| !p.trim().is_empty()).collect();
    if parts.is_empty() {
        return Err("the graph needs at least one node (name:x,y)".to_owned());
    }
    if parts.len() > MAX_NODES {
        return Err(format!("at most {MAX_NODES} nodes, got {}", parts.len()));
    }
    let mut nodes: Vec<Node> = Vec::new();
    for (i, p) in parts.iter().enumerate() {
        let (name, xy) = p
            .split_once(':')
            .ok_or_else(|| format!("node {}: write name:x,y", i + 1))?;
        let name = name.trim();
        if !valid_name(name) {
            return Err(format!(
                "node {}: a name is 1 to 3 letters or digits, got {name:?}",
                i + 1
            ));
        }
        if nodes.iter().any(|n| n.name == name) {
            return Err(format!("the node name {name} is used twice"));
        }
        let v = crate::url_state::parse_list(xy, 2, 0.0..=MAX_COORD)
            .map_err(|e| format!("node {name} position: {e}"))?;
        nodes.push(Node {
            name: name.to_owned(),
            pos: (round1(v[0]), round1(v[1])),
        });
    }
    Ok(nodes)
}

/// Reads the `edges=` value for a graph of `n` nodes.
///
/// # Errors
/// A reason: a bad entry, an unknown node number, a bad cost, too many edges.
pub fn decode_edges(text: &str, n: usize) -> Result<Vec<Edge>, String> {
    let parts: Vec<&str> = text.split(';').filter(|p| !p.trim().is_empty()).collect();
    if parts.len() > MAX_EDGES {
        return Err(format!("at most {MAX_EDGES} edges, got {}", parts.len()));
    }
    let mut edges = Vec::new();
    for (i, p) in parts.iter().enumerate() {
        let bad = || format!("edge {}: write from>to:cost with node numbers", i + 1);
        let (ends, cost) = p.split_once(':').ok_or_else(bad)?;
        let (a, b) = ends.split_once('>').ok_or_else(bad)?;
        let (Ok(from), Ok(to)) = (a.trim().parse::<usize>(), b.trim().parse::<usize>()) else {
            return Err(bad());
        };
        if from >= n || to >= n {
            return Err(format!(
                "edge {}: node numbers go from 0 to {}",
                i + 1,
                n.saturating_sub(1)
            ));
        }
        let cost = crate::url_state::parse_number(cost, 0.0..=MAX_COST)
            .map_err(|e| format!("edge {} cost: {e}", i + 1))?;
        edges.push(Edge {
            from,
            to,
            cost: round1(cost),
        });
    }
    Ok(edges)
}

/// The graph problem with a goal set `X_G` instead of one goal: every question but "is `x` a
/// goal?" (and the heuristic, the nearest goal's) goes to the core's `GraphProblem`.
pub struct GoalSetProblem<'g> {
    inner: GraphProblem<'g>,
    graph: &'g Graph,
    goals: &'g [bool],
}

impl<'g> GoalSetProblem<'g> {
    /// The problem from `start` to the nodes marked in `goals`; `None` if `start` is not a node.
    pub fn new(graph: &'g Graph, start: usize, goals: &'g [bool]) -> Option<Self> {
        let inner = graph.problem(start, start).ok()?;
        Some(Self {
            inner,
            graph,
            goals,
        })
    }
}

impl Problem for GoalSetProblem<'_> {
    type Action = usize;

    fn state_count(&self) -> usize {
        self.inner.state_count()
    }

    fn initial(&self) -> usize {
        self.inner.initial()
    }

    fn is_goal(&self, x: usize) -> bool {
        self.goals.get(x).copied().unwrap_or(false)
    }

    fn actions(&self, x: usize, visit: impl FnMut(usize, f64)) {
        self.inner.actions(x, visit);
    }

    fn apply(&self, x: usize, u: usize) -> usize {
        self.inner.apply(x, u)
    }

    fn successors(&self, x: usize, visit: impl FnMut(usize, f64)) {
        self.inner.successors(x, visit);
    }

    fn heuristic(&self, x: usize, h: Heuristic) -> f64 {
        let Some(a) = self.graph.position(x) else {
            return 0.0;
        };
        let best = (0..self.graph.node_count())
            .filter(|&y| self.is_goal(y))
            .filter_map(|y| self.graph.position(y))
            .map(|b| h.of_offset(a.0 - b.0, a.1 - b.1))
            .fold(f64::INFINITY, f64::min);
        if best.is_finite() { best } else { 0.0 }
    }

    fn goal_states(&self) -> Option<Vec<usize>> {
        Some(
            (0..self.state_count())
                .filter(|&y| self.is_goal(y))
                .collect(),
        )
    }

    fn predecessors(&self, x: usize, visit: impl FnMut(usize, f64)) {
        self.inner.predecessors(x, visit);
    }
}

/// What the search looks like after some events.
#[derive(Clone, Debug, Default)]
pub struct Replay {
    /// Events in the whole search.
    pub total: usize,
    /// Events played.
    pub at: usize,
    /// Status of each node.
    pub status: Vec<Status>,
    /// Parent of each node in the search tree.
    pub parent: Vec<Option<usize>>,
    /// Cost-to-come of each node.
    pub g: Vec<f64>,
    /// Heuristic of each node.
    pub h: Vec<f64>,
    /// The queue, in the order it will be served.
    pub queue: Vec<usize>,
    /// The last event played.
    pub last: Option<SearchEvent>,
    /// The state being expanded.
    pub current: Option<usize>,
    /// How the search ended, if it did.
    pub outcome: Option<Outcome>,
    /// The plan, once found.
    pub plan: Option<Plan>,
    /// Expansions so far.
    pub expansions: usize,
}

/// Replays the first `step` events of `kind` on `model` from `start` to `goals`.
pub fn replay(model: &Model, start: usize, goals: &[bool], kind: AlgKind, step: usize) -> Replay {
    let graph = model.graph();
    let Some(problem) = GoalSetProblem::new(&graph, start, goals) else {
        return Replay::default();
    };
    let mut search = Search::new(&problem, kind.algorithm(Heuristic::Euclidean));
    let mut last = None;
    let mut at = 0;
    while at < step {
        let Some(e) = search.next() else { break };
        last = Some(e);
        at += 1;
    }
    let n = model.nodes.len();
    let mut r = Replay {
        total: 0,
        at,
        status: (0..n).map(|x| search.status(x)).collect(),
        parent: (0..n).map(|x| search.parent(x)).collect(),
        g: (0..n).map(|x| search.g(x)).collect(),
        h: (0..n).map(|x| search.h(x)).collect(),
        queue: search.queue(),
        last,
        current: search.current(),
        outcome: search.outcome(),
        plan: search.plan(),
        expansions: search.expansions(),
    };
    r.total = at + search.count();
    r
}

/// The seeded exercise: a random graph and the cost of its optimal plan from `A` to `F`.
#[derive(Clone, Debug)]
pub struct ExerciseInstance {
    /// The graph.
    pub model: Model,
    /// The optimal cost (Dijkstra, from `rbot_core`).
    pub cost: f64,
}

impl ExerciseInstance {
    /// The number of nodes.
    pub const NODES: usize = 6;

    /// The instance drawn from `seed` (always solvable).
    pub fn from_seed(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let mut model = Model::default();
        for _ in 0..1000 {
            model = Model::default();
            for (i, name) in ["A", "B", "C", "D", "E", "F"].iter().enumerate() {
                // A on the left, F on the right, the others around them.
                let a = std::f64::consts::PI
                    * [1.0, 2.0 / 3.0, 1.0 / 3.0, -1.0 / 3.0, -2.0 / 3.0, 0.0][i];
                model.nodes.push(Node {
                    name: (*name).to_owned(),
                    pos: (round1(5.0 + 4.0 * a.cos()), round1(4.0 + 3.0 * a.sin())),
                });
            }
            for a in 0..Self::NODES {
                for b in 0..Self::NODES {
                    if a != b && (a, b) != (0, Self::NODES - 1) && rng.unit() < 0.3 {
                        #[expect(clippy::cast_precision_loss, reason = "small whole numbers")]
                        let cost = rng.int(1, 9) as f64;
                        model.edges.push(Edge {
                            from: a,
                            to: b,
                            cost,
                        });
                    }
                }
            }
            let graph = model.graph();
            if let Ok(Some((names, cost))) =
                graph.shortest_path("A", "F", rbot_core::planning::Algorithm::Dijkstra)
                && names.len() >= 3
            {
                return Self { model, cost };
            }
        }
        // Practically never reached: a chain A → B → … → F of unit cost (a valid instance).
        model.edges = (1..Self::NODES)
            .map(|b| Edge {
                from: b - 1,
                to: b,
                cost: 1.0,
            })
            .collect();
        #[expect(clippy::cast_precision_loss, reason = "6 nodes")]
        let cost = (Self::NODES - 1) as f64;
        Self { model, cost }
    }

    /// Checks a typed cost.
    pub fn check(&self, answer: f64) -> Feedback {
        if (answer - self.cost).abs() < 1e-6 {
            Feedback::Correct(format!(
                "No plan from A to F costs less than {}.",
                format_number(self.cost, 1)
            ))
        } else if answer < self.cost {
            Feedback::Incorrect(
                "No plan is that cheap: check that each action you used exists, in its direction."
                    .to_owned(),
            )
        } else {
            Feedback::Incorrect(
                "There is a cheaper plan: a route with more actions can cost less.".to_owned(),
            )
        }
    }
}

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
    /// Events played.
    pub step: usize,
    /// The exercise seed.
    pub seed: u64,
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
            step: DEFAULT_STEP,
            seed: DEFAULT_SEED,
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
        l.step = DEFAULT_STEP;
        l
    }
}

fn home_of(model: &Model) -> Camera2d {
    let (mut lo, mut hi) = (Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY));
    for n in &model.nodes {
        #[expect(clippy::cast_possible_truncation, reason = "coordinates ≤ 20")]
        let p = Vec2::new(n.pos.0 as f32, n.pos.1 as f32);
        lo = lo.min(p);
        hi = hi.max(p);
    }
    if !lo.is_finite() {
        return Camera2d::new(Vec2::ZERO, 5.0);
    }
    let c = 0.5 * (lo + hi);
    Camera2d::new(c, (0.5 * (hi - lo).max_element()).max(1.0) * 0.62 + 1.0)
}

fn world(p: (f64, f64)) -> Vec2 {
    #[expect(clippy::cast_possible_truncation, reason = "coordinates ≤ 20")]
    Vec2::new(p.0 as f32, p.1 as f32)
}

fn node_color(r: Option<&Replay>, x: usize) -> Color32 {
    let Some(r) = r else { return UNVISITED };
    if r.current == Some(x) {
        return CURRENT;
    }
    match r.status.get(x) {
        Some(Status::Alive) => ALIVE,
        Some(Status::Dead) => DEAD,
        _ => UNVISITED,
    }
}

/// Draws `model` with the search state `r`; returns the nodes' screen positions.
fn draw_graph(
    p: &rbot_scene::Painter2d,
    model: &Model,
    start: usize,
    goals: &[bool],
    r: Option<&Replay>,
    picked: &[usize],
) -> Vec<egui::Pos2> {
    let ppu = p.pixels_per_unit().max(1e-3);
    let rad = NODE_PX / ppu;
    let plan_edges: Vec<(usize, usize)> = r
        .and_then(|r| r.plan.as_ref())
        .map(|pl| pl.states.windows(2).map(|w| (w[0], w[1])).collect())
        .unwrap_or_default();
    // Screen rectangles already taken by nodes and edge labels: each label goes to the first free
    // spot along its edge (midpoint first), so labels of crossing edges do not cover each other.
    let node_box = egui::Vec2::splat(2.0 * (NODE_PX + 5.0));
    let mut taken: Vec<egui::Rect> = model
        .nodes
        .iter()
        .map(|n| egui::Rect::from_center_size(p.to_screen(world(n.pos)), node_box))
        .collect();
    for (k, e) in model.edges.iter().enumerate() {
        let (a, b) = (world(model.nodes[e.from].pos), world(model.nodes[e.to].pos));
        let d = b - a;
        if e.from == e.to || d.length() < 1e-4 {
            p.circle(
                a + Vec2::new(0.0, rad * 1.6),
                rad * 0.7,
                Stroke::new(1.5, EDGE),
            );
            continue;
        }
        let dir = d.normalize();
        let normal = Vec2::new(-dir.y, dir.x);
        let both = model.edges.iter().any(|f| f.from == e.to && f.to == e.from);
        let off = if both {
            normal * (5.0 / ppu)
        } else {
            Vec2::ZERO
        };
        let from = a + dir * rad + off;
        let to = b - dir * (rad + 1.0 / ppu) + off;
        let on_plan = plan_edges.contains(&(e.from, e.to));
        let in_tree = r.is_some_and(|r| r.parent.get(e.to).copied().flatten() == Some(e.from));
        let stroke = if on_plan {
            Stroke::new(4.0, PATH)
        } else if in_tree {
            Stroke::new(3.0, TREE)
        } else {
            Stroke::new(1.5, EDGE)
        };
        p.arrow(from, to - from, stroke);
        let label = format!("u{}:{}", model.action_of(k) + 1, format_number(e.cost, 1));
        let color = Color32::from_rgb(70, 70, 80);
        let size = p
            .egui_painter()
            .layout_no_wrap(label.clone(), egui::FontId::proportional(13.0), color)
            .size()
            + egui::Vec2::splat(2.0);
        let spot = |t: f32| {
            let at = from + (to - from) * t + normal * (11.0 / ppu);
            (at, egui::Rect::from_center_size(p.to_screen(at), size))
        };
        let (at, rect) = [0.5, 0.38, 0.62, 0.28, 0.72]
            .into_iter()
            .map(spot)
            .find(|(_, r)| !taken.iter().any(|q| q.intersects(*r)))
            .unwrap_or_else(|| spot(0.5));
        taken.push(rect);
        p.label(at, egui::Vec2::ZERO, &label, color);
    }
    let mut out = Vec::new();
    for (i, n) in model.nodes.iter().enumerate() {
        let c = world(n.pos);
        let stroke = if picked.contains(&i) {
            Stroke::new(3.0, Color32::from_rgb(20, 120, 220))
        } else {
            Stroke::new(1.0, Color32::from_rgb(60, 60, 70))
        };
        if goals.get(i).copied().unwrap_or(false) {
            p.disc(c, NODE_PX + 5.0, GOAL, Stroke::NONE);
        }
        if i == start {
            p.disc(c, NODE_PX + 3.0, START, Stroke::NONE);
        }
        p.disc(c, NODE_PX, node_color(r, i), stroke);
        p.label(c, egui::Vec2::ZERO, &n.name, Color32::BLACK);
        out.push(p.to_screen(c));
    }
    out
}

impl DiscretePlanning {
    /// Loads a preset graph (first node `x_I`, last node the only goal).
    pub fn load_preset(&mut self, preset: Preset) {
        self.model = preset.model();
        self.preset = Some(preset);
        self.default_markers();
        self.camera = home_of(&self.model);
        self.step = 0;
        self.picked.clear();
        self.message = None;
    }

    fn default_markers(&mut self) {
        let n = self.model.nodes.len();
        self.start = 0;
        self.goals = vec![false; n];
        if let Some(g) = self.goals.last_mut() {
            *g = true;
        }
    }

    fn edited(&mut self) {
        self.preset = None;
        self.message = None;
    }

    /// The search state now.
    pub fn replay(&self) -> Replay {
        replay(&self.model, self.start, &self.goals, self.kind, self.step)
    }

    /// Where node `i` was last drawn on screen.
    pub fn screen_of(&self, i: usize) -> Option<egui::Pos2> {
        self.drawn.get(i).copied()
    }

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

    fn instance(&mut self) -> ExerciseInstance {
        if self.instance.as_ref().is_none_or(|(s, _)| *s != self.seed) {
            self.instance = Some((self.seed, ExerciseInstance::from_seed(self.seed)));
            if let Some((_, inst)) = &self.instance {
                self.ex_camera = home_of(&inst.model);
            }
        }
        self.instance.as_ref().map_or_else(
            || ExerciseInstance::from_seed(self.seed),
            |(_, i)| i.clone(),
        )
    }

    fn intro_ui(ui: &mut Ui) {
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

    fn editor_ui(&mut self, ui: &mut Ui) {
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

    fn search_ui(&mut self, ui: &mut Ui) {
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

    fn playback_ui(&mut self, ui: &mut Ui, r: &Replay) {
        ui.horizontal_wrapped(|ui| {
            if ui.button("Step back").clicked() {
                self.step = r.at.saturating_sub(1);
            }
            if ui.button("Step").clicked() {
                self.step = (r.at + 1).min(r.total);
            }
            if ui.button("Reset search").clicked() {
                self.step = 0;
            }
            if ui.button("To the end").clicked() {
                self.step = r.total;
            }
        });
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

    fn view_ui(&mut self, ui: &mut Ui, size: egui::Vec2, r: &Replay) {
        let home = home_of(&self.model);
        let (vr, drawn) = View2d::new(&mut self.camera, home)
            .size(size)
            .primary_drag_pans(false)
            .background(Color32::WHITE)
            .show(ui, |p| {
                let drawn = draw_graph(
                    p,
                    &self.model,
                    self.start,
                    &self.goals,
                    Some(r),
                    &self.picked,
                );
                (drawn, p.to_world(egui::Pos2::ZERO), p.pixels_per_unit())
            });
        let (screens, _, _) = &drawn;
        self.drawn.clone_from(screens);
        let hit = |pos: egui::Pos2| {
            screens
                .iter()
                .position(|s| s.distance(pos) <= NODE_PX + 3.0)
        };
        let resp = &vr.response;
        if resp.drag_started_by(egui::PointerButton::Primary) {
            let origin = ui.input(|i| i.pointer.press_origin());
            self.dragging = origin.or_else(|| resp.interact_pointer_pos()).and_then(hit);
        }
        if let (Some(i), Some(w)) = (self.dragging, vr.hover_world)
            && resp.dragged_by(egui::PointerButton::Primary)
        {
            let x = round1(f64::from(w.x).clamp(0.0, MAX_COORD));
            let y = round1(f64::from(w.y).clamp(0.0, MAX_COORD));
            if self.model.nodes[i].pos != (x, y) {
                self.model.nodes[i].pos = (x, y);
                self.edited();
            }
        }
        if resp.drag_stopped() {
            self.dragging = None;
        }
        if resp.clicked()
            && let Some(i) = resp.interact_pointer_pos().and_then(hit)
        {
            self.pick(i);
        }
    }

    fn model_ui(&self, ui: &mut Ui) {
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

    fn algorithm_ui(ui: &mut Ui, r: &Replay) {
        ui.label(RichText::new("Forward search").strong());
        algorithm_listing_ui(ui, r.last.as_ref().map(EventKind::of));
    }

    fn queue_ui(&self, ui: &mut Ui, r: &Replay) {
        ui.label(RichText::new(format!("Queue Q ({} in order)", r.queue.len())).strong());
        if r.queue.is_empty() {
            ui.label("Q is empty.");
            return;
        }
        let name = |i: usize| self.model.nodes[i].name.clone();
        let rows = r.queue.iter().map(|&x| {
            [
                name(x),
                format_number(r.g[x], 1),
                format_number(r.h[x], 2),
                r.parent[x].map_or_else(|| "–".to_owned(), name),
            ]
        });
        table_ui(ui, "dp_queue", &["state", "g", "h", "parent"], rows);
    }

    fn exercise_ui(&mut self, ui: &mut Ui) {
        let inst = self.instance();
        let w = ui.available_width().min(340.0);
        let home = home_of(&inst.model);
        let goals: Vec<bool> = (0..ExerciseInstance::NODES)
            .map(|i| i == ExerciseInstance::NODES - 1)
            .collect();
        View2d::new(&mut self.ex_camera, home)
            .size(egui::vec2(w, w * 0.7))
            .background(Color32::WHITE)
            .show(ui, |p| draw_graph(p, &inst.model, 0, &goals, None, &[]));
        numeric_exercise_ui(
            ui,
            "Exercise: optimal plan cost",
            "What is the cost of a cheapest plan from x_I = A to X_G = {F} in this graph? Each arrow is labelled action:cost.",
            "cost =",
            &mut self.exercise,
            |v| inst.check(v),
        );
        if ui.button("New exercise").clicked() {
            self.seed = next_seed(self.seed);
            self.exercise = ExerciseState::default();
        }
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
        let mut out = Vec::new();
        match self.preset {
            Some(Preset::Notes) => {}
            Some(p) => out.push(("preset".to_owned(), p.key().to_owned())),
            None => {
                out.push(("nodes".to_owned(), self.model.encode_nodes()));
                out.push(("edges".to_owned(), self.model.encode_edges()));
            }
        }
        if self.start != 0 {
            out.push((
                "start".to_owned(),
                self.model.nodes[self.start].name.clone(),
            ));
        }
        let n = self.model.nodes.len();
        let default_goals: Vec<bool> = (0..n).map(|i| i + 1 == n).collect();
        if self.goals != default_goals {
            let names: Vec<&str> = (0..n)
                .filter(|&i| self.goals[i])
                .map(|i| self.model.nodes[i].name.as_str())
                .collect();
            let v = if names.is_empty() {
                "none".to_owned()
            } else {
                names.join(",")
            };
            out.push(("goals".to_owned(), v));
        }
        if self.kind != DEFAULT_ALG {
            out.push(("alg".to_owned(), self.kind.key().to_owned()));
        }
        if self.step != DEFAULT_STEP {
            out.push(("step".to_owned(), self.step.to_string()));
        }
        if self.seed != DEFAULT_SEED {
            out.push(("seed".to_owned(), self.seed.to_string()));
        }
        out
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(p) = read_param(query, "preset", &mut issues, |v| {
            Preset::ALL
                .into_iter()
                .find(|p| p.key() == v)
                .ok_or_else(|| "the preset must be one of notes, trap, unreachable".to_owned())
        }) {
            self.load_preset(p);
            self.step = DEFAULT_STEP;
        }
        if let Some(nodes) = read_param(query, "nodes", &mut issues, decode_nodes) {
            let n = nodes.len();
            let edges = read_param(query, "edges", &mut issues, |v| decode_edges(v, n));
            if query.get("preset").is_some() {
                issues.push(ParamIssue::new(
                    "nodes",
                    query.get("nodes").unwrap_or(""),
                    "ignored: the link already names a preset (give a preset or nodes and edges)",
                ));
            } else {
                self.model = Model {
                    nodes,
                    edges: edges.unwrap_or_default(),
                };
                self.preset = None;
                self.default_markers();
                self.camera = home_of(&self.model);
            }
        } else if let Some(v) = query.get("edges") {
            issues.push(ParamIssue::new(
                "edges",
                v,
                "ignored: edges need a nodes= list to refer to",
            ));
        }
        let names: Vec<String> = self.model.nodes.iter().map(|n| n.name.clone()).collect();
        let find = |v: &str| {
            names
                .iter()
                .position(|n| n == v.trim())
                .ok_or_else(|| format!("there is no node named {:?}", v.trim()))
        };
        if let Some(s) = read_param(query, "start", &mut issues, find) {
            self.start = s;
        }
        if let Some(g) = read_param(query, "goals", &mut issues, |v| {
            let mut goals = vec![false; names.len()];
            if v.trim() != "none" {
                for part in v.split(',') {
                    goals[find(part)?] = true;
                }
            }
            Ok(goals)
        }) {
            self.goals = g;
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
        if let Some(s) = read_param(query, "step", &mut issues, |v| {
            v.trim()
                .parse::<usize>()
                .ok()
                .filter(|s| *s <= MAX_STEP)
                .ok_or_else(|| format!("the step must be a whole number from 0 to {MAX_STEP}"))
        }) {
            self.step = s;
        }
        read_seed(query, &mut self.seed, &mut issues);
        // A step past the end shows the end.
        self.step = self.step.min(self.replay().total);
        issues
    }
}
