//! What the lesson computes from `rbot_core` for its graph: the editable model and its presets, the
//! core `Graph` it builds, the problem with a goal set `X_G`, and the search replayed to a step.

use rbot_core::planning::graph::{Graph, GraphProblem};
use rbot_core::planning::{Heuristic, Outcome, Plan, Problem, Search, SearchEvent, Status};

use crate::lessons::graph_search::AlgKind;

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

    pub(super) fn key(self) -> &'static str {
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
}

/// `x` rounded to one decimal (coordinates and costs).
pub(super) fn round1(x: f64) -> f64 {
    (x * 10.0).round() / 10.0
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
