//! Explicit weighted graphs with named nodes, searched with any [`Algorithm`].
//!
//! Nodes are numbered in the order they are added (that number is the search state); edges are
//! directed with a weight `w ≥ 0`, and an undirected edge is a pair of directed ones. A node may
//! carry a position `(x, y)`; the heuristics then use the offset between a node's position and the
//! goal's (`0` when either has none). They are admissible only when no edge is shorter than the
//! straight-line distance between its ends (for [`Heuristic::Euclidean`]; the other norms need the
//! corresponding distance).

use std::collections::HashMap;

use super::{Algorithm, Heuristic, Plan, Problem, Search};

/// Why a graph edit or query was rejected.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum GraphError {
    /// A node name used twice.
    #[error("there is already a node named {0:?}")]
    DuplicateNode(String),
    /// A name that is not a node.
    #[error("there is no node named {0:?}")]
    UnknownNode(String),
    /// A node number that is not below the node count.
    #[error("there is no node number {0}")]
    NoSuchIndex(usize),
    /// An edge weight that is negative or not finite.
    #[error("edge weights must be finite and non-negative, got {0}")]
    BadWeight(f64),
}

/// A directed weighted graph with named nodes.
///
/// ```
/// use rbot_core::planning::{graph::Graph, Algorithm};
/// let mut g = Graph::new();
/// for name in ["a", "b", "c"] {
///     g.add_node(name).unwrap();
/// }
/// g.add_undirected_edge_by_name("a", "b", 1.0).unwrap();
/// g.add_undirected_edge_by_name("b", "c", 1.0).unwrap();
/// g.add_edge_by_name("a", "c", 5.0).unwrap();
/// let (names, cost) = g.shortest_path("a", "c", Algorithm::Dijkstra).unwrap().unwrap();
/// assert_eq!(names, ["a", "b", "c"]);
/// assert_eq!(cost, 2.0);
/// ```
#[derive(Clone, Debug, Default)]
pub struct Graph {
    names: Vec<String>,
    by_name: HashMap<String, usize>,
    positions: Vec<Option<(f64, f64)>>,
    out: Vec<Vec<(usize, f64)>>,
    into: Vec<Vec<(usize, f64)>>,
}

impl Graph {
    /// An empty graph.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a node and returns its number.
    ///
    /// # Errors
    /// [`GraphError::DuplicateNode`] if the name is taken.
    pub fn add_node(&mut self, name: &str) -> Result<usize, GraphError> {
        self.add(name, None)
    }

    /// Adds a node with a position (for the heuristics) and returns its number.
    ///
    /// # Errors
    /// [`GraphError::DuplicateNode`] if the name is taken.
    pub fn add_node_at(&mut self, name: &str, position: (f64, f64)) -> Result<usize, GraphError> {
        self.add(name, Some(position))
    }

    fn add(&mut self, name: &str, position: Option<(f64, f64)>) -> Result<usize, GraphError> {
        if self.by_name.contains_key(name) {
            return Err(GraphError::DuplicateNode(name.to_owned()));
        }
        let i = self.names.len();
        self.names.push(name.to_owned());
        self.by_name.insert(name.to_owned(), i);
        self.positions.push(position);
        self.out.push(Vec::new());
        self.into.push(Vec::new());
        Ok(i)
    }

    /// Adds the directed edge `from → to` with weight `w`.
    ///
    /// # Errors
    /// [`GraphError::NoSuchIndex`] or [`GraphError::BadWeight`].
    pub fn add_edge(&mut self, from: usize, to: usize, w: f64) -> Result<(), GraphError> {
        for i in [from, to] {
            if i >= self.names.len() {
                return Err(GraphError::NoSuchIndex(i));
            }
        }
        if !(w.is_finite() && w >= 0.0) {
            return Err(GraphError::BadWeight(w));
        }
        self.out[from].push((to, w));
        self.into[to].push((from, w));
        Ok(())
    }

    /// Adds `a → b` and `b → a`, both with weight `w`.
    ///
    /// # Errors
    /// As [`Graph::add_edge`].
    pub fn add_undirected_edge(&mut self, a: usize, b: usize, w: f64) -> Result<(), GraphError> {
        self.add_edge(a, b, w)?;
        self.add_edge(b, a, w)
    }

    /// [`Graph::add_edge`] by node names.
    ///
    /// # Errors
    /// [`GraphError::UnknownNode`] or [`GraphError::BadWeight`].
    pub fn add_edge_by_name(&mut self, from: &str, to: &str, w: f64) -> Result<(), GraphError> {
        let (a, b) = (self.node(from)?, self.node(to)?);
        self.add_edge(a, b, w)
    }

    /// [`Graph::add_undirected_edge`] by node names.
    ///
    /// # Errors
    /// [`GraphError::UnknownNode`] or [`GraphError::BadWeight`].
    pub fn add_undirected_edge_by_name(
        &mut self,
        a: &str,
        b: &str,
        w: f64,
    ) -> Result<(), GraphError> {
        let (a, b) = (self.node(a)?, self.node(b)?);
        self.add_undirected_edge(a, b, w)
    }

    /// The number of a node.
    ///
    /// # Errors
    /// [`GraphError::UnknownNode`].
    pub fn node(&self, name: &str) -> Result<usize, GraphError> {
        self.by_name
            .get(name)
            .copied()
            .ok_or_else(|| GraphError::UnknownNode(name.to_owned()))
    }

    /// The name of node `i` (`None` if there is no such node).
    pub fn name(&self, i: usize) -> Option<&str> {
        self.names.get(i).map(String::as_str)
    }

    /// The position of node `i`, if it has one.
    pub fn position(&self, i: usize) -> Option<(f64, f64)> {
        self.positions.get(i).copied().flatten()
    }

    /// Number of nodes.
    pub fn node_count(&self) -> usize {
        self.names.len()
    }

    /// The edges leaving node `i`, as `(to, weight)`, in insertion order.
    pub fn edges_from(&self, i: usize) -> &[(usize, f64)] {
        self.out.get(i).map_or(&[], Vec::as_slice)
    }

    /// The problem of going from node `start` to node `goal`.
    ///
    /// # Errors
    /// [`GraphError::NoSuchIndex`].
    pub fn problem(&self, start: usize, goal: usize) -> Result<GraphProblem<'_>, GraphError> {
        for i in [start, goal] {
            if i >= self.names.len() {
                return Err(GraphError::NoSuchIndex(i));
            }
        }
        Ok(GraphProblem {
            graph: self,
            start,
            goal,
        })
    }

    /// The plan from `start` to `goal` by node names, as names and cost; `Ok(None)` if unreachable.
    ///
    /// # Errors
    /// [`GraphError::UnknownNode`].
    pub fn shortest_path(
        &self,
        start: &str,
        goal: &str,
        algorithm: Algorithm,
    ) -> Result<Option<(Vec<&str>, f64)>, GraphError> {
        let problem = self.problem(self.node(start)?, self.node(goal)?)?;
        let plan: Option<Plan> = Search::new(&problem, algorithm).run_to_plan();
        Ok(plan.map(|p| {
            (
                p.states.iter().map(|&i| self.names[i].as_str()).collect(),
                p.cost,
            )
        }))
    }
}

/// Planning from one node of a [`Graph`] to another; the action is the edge's position in the
/// node's out-list ([`Graph::edges_from`]).
#[derive(Clone, Copy, Debug)]
pub struct GraphProblem<'g> {
    graph: &'g Graph,
    start: usize,
    goal: usize,
}

impl Problem for GraphProblem<'_> {
    type Action = usize;

    fn state_count(&self) -> usize {
        self.graph.node_count()
    }

    fn initial(&self) -> usize {
        self.start
    }

    fn is_goal(&self, x: usize) -> bool {
        x == self.goal
    }

    fn actions(&self, x: usize, mut visit: impl FnMut(usize, f64)) {
        for (k, &(_, w)) in self.graph.out[x].iter().enumerate() {
            visit(k, w);
        }
    }

    fn apply(&self, x: usize, u: usize) -> usize {
        self.graph.out[x].get(u).map_or(x, |&(y, _)| y)
    }

    fn successors(&self, x: usize, mut visit: impl FnMut(usize, f64)) {
        for &(y, w) in &self.graph.out[x] {
            visit(y, w);
        }
    }

    fn heuristic(&self, x: usize, h: Heuristic) -> f64 {
        match (self.graph.position(x), self.graph.position(self.goal)) {
            (Some(a), Some(b)) => h.of_offset(a.0 - b.0, a.1 - b.1),
            _ => 0.0,
        }
    }

    fn goal_states(&self) -> Option<Vec<usize>> {
        Some(vec![self.goal])
    }

    fn predecessors(&self, x: usize, mut visit: impl FnMut(usize, f64)) {
        for &(y, w) in &self.graph.into[x] {
            visit(y, w);
        }
    }
}
