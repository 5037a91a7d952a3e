//! Discrete feasible planning (chapter 6 of the notes): the model `(X, U(x), f, x_I, X_G)` as the
//! [`Problem`] trait, and one generic forward search whose queue policy is chosen by an
//! [`Algorithm`].
//!
//! ## The model
//! States are indices `0 … n − 1` (`n = `[`Problem::state_count`]), so that the search keeps its
//! bookkeeping (status, `g`, parent) in flat arrays instead of hash maps. A world maps its own
//! states to indices: a grid cell `(r, c)` is `r · cols + c`, a graph node is its insertion number,
//! a C-space cell `(i, j)` is `i · N + j`. For each state the problem lists its actions `u ∈ U(x)`
//! with their costs `l(x, u) ≥ 0` through a callback (no allocation per expansion), and
//! [`Problem::apply`] is the transition `x' = f(x, u)`.
//!
//! ## The search
//! The submodules build worlds on it: [`grid`] (occupancy grids), [`maze`], [`graph`] (named
//! weighted graphs) and [`cspace`] (the 2R arm's discretised configuration space); [`sampling`]
//! has the continuous sampling-based planners (RRT, RRT-connect, PRM).
//!
//! The forward search keeps a queue `Q` of *alive* states, starting with `Q = {x_I}`:
//!
//! 1. take the first state `x` of `Q` under the policy (an empty `Q` means failure);
//! 2. if `x ∈ X_G`, stop with success (the goal test is made when a state is taken, not when it
//!    is discovered, which is what makes the cost-ordered policies optimal);
//! 3. otherwise `x` becomes *dead*; for every `u ∈ U(x)` with `x' = f(x, u)`: an *unvisited* `x'`
//!    is marked visited (alive), gets `g(x') = g(x) + l(x, u)` and parent `x`, and joins `Q`; a
//!    visited `x'` is a duplicate to *resolve*: the cost-ordered policies lower `g(x')` and re-parent
//!    it when the new route is cheaper (and re-insert it: a lazy decrease-key), the others leave it.
//!
//! | [`Algorithm`] | `Q` is ordered by | duplicate resolution |
//! |---|---|---|
//! | `BreadthFirst` | first in, first out | none (optimal in number of steps) |
//! | `DepthFirst` | last in, first out | none |
//! | `Dijkstra` | `f = g` | relax |
//! | `AStar(h)` | `f = g + h` | relax (optimal if `h` is admissible) |
//! | `WeightedAStar(h, w)` | `f = g + w·h` | relax, dead states reopened (cost ≤ `w` × optimal for admissible `h`) |
//! | `GreedyBestFirst(h)` | `f = h` | relax while alive (the order does not change) |
//! | `BidirectionalBreadthFirst` | two FIFO queues, from `x_I` and from `X_G` | none |
//!
//! Ties in `f` go to the larger `g` (deeper state), then to the earlier insertion.
//!
//! ## Step-through
//! A [`Search`] is an iterator of [`SearchEvent`]s, one per change: a state taken from the queue,
//! then each of its successors resolved in turn, and finally the outcome. After any event the
//! status of every state ([`Status`]), the queue in policy order ([`Search::queue`]), parents and
//! `g`, `h`, `f` can be read. [`Search::run`] makes the same transitions without reporting them, so
//! both give the same result.

pub mod cspace;
pub mod graph;
pub mod grid;
pub mod maze;
pub mod sampling;

use std::cmp::Ordering;
use std::collections::{BinaryHeap, VecDeque};

/// Marks "no parent" in the parent arrays.
const NONE: usize = usize::MAX;

/// A distance estimate `h(x)` to the goal set, evaluated by the problem
/// ([`Problem::heuristic`]) from its own geometry. With `Δ = (Δ₁, Δ₂)` the offset to the goal in
/// steps (grid cells, C-space cells):
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Heuristic {
    /// `|Δ₁| + |Δ₂|`: exact for 4-connected unweighted grids, overestimates on 8-connected ones.
    Manhattan,
    /// `√(Δ₁² + Δ₂²)`: admissible on every connectivity.
    Euclidean,
    /// `max(|Δ₁|, |Δ₂|) + (√2 − 1) min(|Δ₁|, |Δ₂|)`: exact for 8-connected unweighted grids without
    /// walls, admissible on every connectivity.
    Octile,
    /// `max(|Δ₁|, |Δ₂|)`: admissible on every connectivity (the cost of diagonal moves counted as 1).
    Chebyshev,
    /// `0`: turns A* into Dijkstra's algorithm.
    Zero,
}

impl Heuristic {
    /// The heuristic of an offset `(d1, d2)` (signs ignored), in units of one orthogonal step.
    ///
    /// ```
    /// use rbot_core::planning::Heuristic;
    /// assert_eq!(Heuristic::Manhattan.of_offset(3.0, -4.0), 7.0);
    /// assert_eq!(Heuristic::Euclidean.of_offset(3.0, -4.0), 5.0);
    /// assert_eq!(Heuristic::Chebyshev.of_offset(3.0, -4.0), 4.0);
    /// assert!((Heuristic::Octile.of_offset(3.0, -4.0) - (1.0 + 3.0 * 2f64.sqrt())).abs() < 1e-12);
    /// ```
    #[inline]
    pub fn of_offset(self, d1: f64, d2: f64) -> f64 {
        let (a, b) = (d1.abs(), d2.abs());
        match self {
            Self::Manhattan => a + b,
            Self::Euclidean => a.hypot(b),
            Self::Octile => {
                let (lo, hi) = if a < b { (a, b) } else { (b, a) };
                hi + (std::f64::consts::SQRT_2 - 1.0) * lo
            }
            Self::Chebyshev => a.max(b),
            Self::Zero => 0.0,
        }
    }
}

/// The queue policy of the generic forward search (see the [module documentation](self)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Algorithm {
    /// FIFO queue: the first plan found has the fewest steps.
    BreadthFirst,
    /// LIFO queue: explores deep first; plans are feasible, not optimal.
    DepthFirst,
    /// Ordered by the cost-to-come `g`: optimal for non-negative costs.
    Dijkstra,
    /// Ordered by `g + h`: optimal for an admissible `h`.
    AStar(Heuristic),
    /// Ordered by `g + w·h` with `w ≥ 1` (a `w` below 1, or not finite, is read as 1).
    WeightedAStar(Heuristic, f64),
    /// Ordered by `h` alone: fast, not optimal.
    GreedyBestFirst(Heuristic),
    /// Two breadth-first searches, from `x_I` forward and from the goal states backward, expanding
    /// whole layers of the smaller frontier; the plan has the fewest steps. Needs
    /// [`Problem::goal_states`] and [`Problem::predecessors`]; a problem without goal states is
    /// searched with [`Algorithm::BreadthFirst`].
    BidirectionalBreadthFirst,
}

impl Algorithm {
    /// Every policy, with `h` for those that take one and weight 2 for weighted A*.
    pub fn all(h: Heuristic) -> [Self; 7] {
        [
            Self::BreadthFirst,
            Self::DepthFirst,
            Self::Dijkstra,
            Self::AStar(h),
            Self::WeightedAStar(h, 2.0),
            Self::GreedyBestFirst(h),
            Self::BidirectionalBreadthFirst,
        ]
    }

    /// The heuristic the policy evaluates, if any.
    pub fn heuristic(self) -> Option<Heuristic> {
        match self {
            Self::AStar(h) | Self::WeightedAStar(h, _) | Self::GreedyBestFirst(h) => Some(h),
            _ => None,
        }
    }

    /// Whether the policy returns minimum-cost plans (for non-negative costs and, for A*, an
    /// admissible heuristic).
    pub fn is_cost_optimal(self) -> bool {
        matches!(self, Self::Dijkstra | Self::AStar(_))
    }
}

/// The discrete feasible planning model `(X, U(x), f, x_I, X_G)` with costs, over the index states
/// `0 … state_count() − 1`.
pub trait Problem {
    /// An action `u ∈ U(x)` (a move direction, an edge number…).
    type Action: Copy;

    /// `|X|`: states are `0 … state_count() − 1`.
    fn state_count(&self) -> usize;

    /// The initial state `x_I`.
    fn initial(&self) -> usize;

    /// Whether `x ∈ X_G`.
    fn is_goal(&self, x: usize) -> bool;

    /// Calls `visit(u, l(x, u))` for every `u ∈ U(x)`, with the cost `l(x, u) ≥ 0`.
    fn actions(&self, x: usize, visit: impl FnMut(Self::Action, f64));

    /// The transition `f(x, u)` for `u ∈ U(x)`.
    fn apply(&self, x: usize, u: Self::Action) -> usize;

    /// Calls `visit(f(x, u), l(x, u))` for every `u ∈ U(x)`: what the search uses. The default
    /// combines [`Problem::actions`] and [`Problem::apply`]; worlds may compute both at once.
    #[inline]
    fn successors(&self, x: usize, mut visit: impl FnMut(usize, f64)) {
        self.actions(x, |u, cost| visit(self.apply(x, u), cost));
    }

    /// The estimate `h(x)` of the cost from `x` to the goal set. The default is 0 (no geometry).
    fn heuristic(&self, x: usize, h: Heuristic) -> f64 {
        let _ = (x, h);
        0.0
    }

    /// The goal states listed, for the backward half of
    /// [`Algorithm::BidirectionalBreadthFirst`]; `None` (the default) if the problem cannot list them.
    fn goal_states(&self) -> Option<Vec<usize>> {
        None
    }

    /// Calls `visit(y, l(y, u))` for every state `y` with an action `u` such that `f(y, u) = x`
    /// (backward search). Required when [`Problem::goal_states`] is `Some`.
    fn predecessors(&self, x: usize, visit: impl FnMut(usize, f64)) {
        let _ = (x, visit);
    }
}

/// The notes' three kinds of state during a search.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    /// Not reached yet.
    Unvisited,
    /// Reached and waiting in the queue: its successors are not all visited yet.
    Alive,
    /// Taken from the queue and expanded: every successor has been visited.
    Dead,
}

/// How a search ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
    /// A goal state was taken from the queue: `goal` and its cost-to-come `cost`.
    Found {
        /// The goal state reached (the meeting state for the bidirectional search).
        goal: usize,
        /// The cost of the plan (sum of action costs along it).
        cost: f64,
    },
    /// The queue ran empty: no goal state is reachable.
    NotFound,
}

/// One step of a [`Search`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SearchEvent {
    /// `state` was taken from the queue; it is not a goal, so it is now dead.
    Expanded {
        /// The state taken.
        state: usize,
    },
    /// An unvisited `state` was reached from `parent` and joined the queue.
    Discovered {
        /// The new state.
        state: usize,
        /// The state it was reached from.
        parent: usize,
    },
    /// A visited `state` was reached by a cheaper route: `g` lowered from `old_g` to `new_g`.
    Relaxed {
        /// The state whose cost-to-come dropped.
        state: usize,
        /// Its previous `g`.
        old_g: f64,
        /// Its new `g`.
        new_g: f64,
    },
    /// A visited `state` was reached again with no improvement (or under a policy that does not
    /// resolve duplicates).
    AlreadyVisited {
        /// The state reached again.
        state: usize,
    },
    /// The search ended; no further events follow.
    Done(Outcome),
}

/// A plan: the states from `x_I` to a goal, and its cost.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// `x_I, …, x_G`.
    pub states: Vec<usize>,
    /// The sum of the action costs along the plan.
    pub cost: f64,
}

/// A heap entry: key `f`, tie-break on larger `g`, then on insertion order.
#[derive(Clone, Copy, Debug)]
struct Entry {
    f: f64,
    g: f64,
    seq: u32,
    state: u32,
}

impl PartialEq for Entry {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    /// "Greater" is "taken first" (BinaryHeap is a max-heap): smaller `f`, then larger `g`, then
    /// smaller `seq`.
    #[inline]
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .f
            .total_cmp(&self.f)
            .then_with(|| self.g.total_cmp(&other.g))
            .then_with(|| other.seq.cmp(&self.seq))
    }
}

enum Queue {
    Fifo(VecDeque<usize>),
    Lifo(Vec<usize>),
    Heap(BinaryHeap<Entry>),
}

/// The generic forward search on a [`Problem`], stepped as an iterator of [`SearchEvent`]s or
/// driven to the end by [`Search::run`].
///
/// Memory is `O(|X|)`: a status, `g` and parent per state (twice for the bidirectional search).
/// State indices must fit in `u32` for the cost-ordered policies (at most 4 294 967 295 states).
///
/// ```
/// use rbot_core::planning::{Algorithm, Heuristic, Search, Status};
/// use rbot_core::planning::grid::{Connectivity, Grid};
/// let grid = Grid::parse("...\n.#.\n...").unwrap();
/// let problem = grid.problem((0, 0), (2, 2), Connectivity::Four).unwrap();
/// let mut search = Search::new(&problem, Algorithm::AStar(Heuristic::Manhattan));
/// search.next(); // expands (0, 0): it is dead, its successors are not resolved yet
/// assert_eq!(search.status(0), Status::Dead);
/// assert!(search.queue().is_empty());
/// search.next(); // discovers (1, 0)
/// search.next(); // discovers (0, 1)
/// assert_eq!(search.queue().len(), 2);
/// assert_eq!(search.parent(1), Some(0));
/// let plan = search.run_to_plan().unwrap();
/// assert_eq!(plan.cost, 4.0);
/// ```
pub struct Search<'p, P: Problem> {
    problem: &'p P,
    algorithm: Algorithm,
    weight: f64,
    status: Vec<Status>,
    g: Vec<f64>,
    parent: Vec<usize>,
    queue: Queue,
    seq: u32,
    /// The state being expanded and its successors not yet resolved (stepping only).
    current: usize,
    pending: VecDeque<(usize, f64)>,
    outcome: Option<Outcome>,
    done_reported: bool,
    expansions: usize,
    bi: Option<Backward>,
}

/// The backward half of the bidirectional search, and the layer bookkeeping.
struct Backward {
    status: Vec<Status>,
    g: Vec<f64>,
    /// The next state towards the goal.
    child: Vec<usize>,
    queue: VecDeque<usize>,
    /// Which side expands now (`false`: forward) and how many states of its current layer remain.
    reverse_turn: bool,
    layer_left: usize,
    meet: usize,
}

impl<'p, P: Problem> Search<'p, P> {
    /// A search at its start: `Q = {x_I}` (and the goal states in the backward queue for the
    /// bidirectional policy), every other state unvisited.
    ///
    /// # Panics
    /// If `x_I` is not below [`Problem::state_count`].
    pub fn new(problem: &'p P, algorithm: Algorithm) -> Self {
        let n = problem.state_count();
        let start = problem.initial();
        assert!(start < n, "the initial state {start} is not below {n}");
        let weight = match algorithm {
            Algorithm::WeightedAStar(_, w) if w.is_finite() && w > 1.0 => w,
            _ => 1.0,
        };
        let mut status = vec![Status::Unvisited; n];
        let mut g = vec![f64::INFINITY; n];
        status[start] = Status::Alive;
        g[start] = 0.0;
        let goals = match algorithm {
            Algorithm::BidirectionalBreadthFirst => problem.goal_states(),
            _ => None,
        };
        let queue = match algorithm {
            Algorithm::BreadthFirst | Algorithm::BidirectionalBreadthFirst => {
                Queue::Fifo(VecDeque::from([start]))
            }
            Algorithm::DepthFirst => Queue::Lifo(vec![start]),
            _ => Queue::Heap(BinaryHeap::new()),
        };
        let mut bi = goals.map(|goals| {
            let mut b = Backward {
                status: vec![Status::Unvisited; n],
                g: vec![f64::INFINITY; n],
                child: vec![NONE; n],
                queue: VecDeque::new(),
                reverse_turn: false,
                layer_left: 1,
                meet: NONE,
            };
            for x in goals {
                if x < n && b.status[x] == Status::Unvisited {
                    b.status[x] = Status::Alive;
                    b.g[x] = 0.0;
                    b.queue.push_back(x);
                }
            }
            if b.status[start] == Status::Alive {
                b.meet = start;
            }
            b
        });
        if bi.as_ref().is_some_and(|b| b.queue.is_empty()) {
            // No goal state listed: the forward breadth-first search alone.
            bi = None;
        }
        let mut search = Self {
            problem,
            algorithm,
            weight,
            status,
            g,
            parent: vec![NONE; n],
            queue,
            seq: 0,
            current: NONE,
            pending: VecDeque::new(),
            outcome: None,
            done_reported: false,
            expansions: 0,
            bi,
        };
        if let Queue::Heap(_) = search.queue {
            let f = search.key(start, 0.0);
            search.push_heap(start, f, 0.0);
        }
        search
    }

    /// The policy.
    pub fn algorithm(&self) -> Algorithm {
        self.algorithm
    }

    /// The problem searched.
    pub fn problem(&self) -> &'p P {
        self.problem
    }

    /// The status of state `x`: for the bidirectional search, dead if dead in either direction,
    /// else alive if alive in either, else unvisited.
    pub fn status(&self, x: usize) -> Status {
        let forward = self.status[x];
        match &self.bi {
            None => forward,
            Some(b) => match (forward, b.status[x]) {
                (Status::Dead, _) | (_, Status::Dead) => Status::Dead,
                (Status::Alive, _) | (_, Status::Alive) => Status::Alive,
                _ => Status::Unvisited,
            },
        }
    }

    /// The status of state `x` in the forward search alone.
    pub fn forward_status(&self, x: usize) -> Status {
        self.status[x]
    }

    /// The cost-to-come `g(x)` of the forward search (`∞` while unvisited).
    pub fn g(&self, x: usize) -> f64 {
        self.g[x]
    }

    /// `h(x)` of the policy's heuristic (0 for policies without one).
    pub fn h(&self, x: usize) -> f64 {
        self.algorithm
            .heuristic()
            .map_or(0.0, |h| self.problem.heuristic(x, h))
    }

    /// The priority `f(x)` the policy orders by: `g`, `g + h`, `g + w·h` or `h`; for the FIFO and
    /// LIFO policies, `g`.
    pub fn f(&self, x: usize) -> f64 {
        self.key(x, self.g[x])
    }

    /// The parent of `x` in the forward search tree (`None` for `x_I` and unvisited states).
    pub fn parent(&self, x: usize) -> Option<usize> {
        let p = self.parent[x];
        (p != NONE).then_some(p)
    }

    /// The state being expanded while its successors are reported one event at a time.
    pub fn current(&self) -> Option<usize> {
        (self.current != NONE).then_some(self.current)
    }

    /// The number of states expanded so far (both directions; a reopened state counts again).
    pub fn expansions(&self) -> usize {
        self.expansions
    }

    /// The outcome, once the search has ended.
    pub fn outcome(&self) -> Option<Outcome> {
        self.outcome
    }

    /// The alive states in the order the policy will take them: FIFO order, LIFO order (top
    /// first), or increasing `f` with the heap's tie-breaks (stale entries of the lazy
    /// decrease-key left out). For the bidirectional search, the forward queue then the backward one.
    pub fn queue(&self) -> Vec<usize> {
        let mut out: Vec<usize> = match &self.queue {
            Queue::Fifo(q) => q.iter().copied().collect(),
            Queue::Lifo(q) => q.iter().rev().copied().collect(),
            Queue::Heap(h) => {
                let mut entries: Vec<Entry> =
                    h.iter().filter(|e| self.is_current(e)).copied().collect();
                entries.sort_by(|a, b| b.cmp(a));
                entries.into_iter().map(|e| e.state as usize).collect()
            }
        };
        if let Some(b) = &self.bi {
            out.extend(b.queue.iter().copied());
        }
        out
    }

    /// The plan to the goal found (parents followed back from it), once [`Outcome::Found`].
    pub fn plan(&self) -> Option<Plan> {
        let Some(Outcome::Found { goal, cost }) = self.outcome else {
            return None;
        };
        let mut states = vec![goal];
        let mut x = goal;
        while self.parent[x] != NONE {
            x = self.parent[x];
            states.push(x);
        }
        states.reverse();
        if let Some(b) = &self.bi {
            let mut x = goal;
            while b.child[x] != NONE {
                x = b.child[x];
                states.push(x);
            }
        }
        Some(Plan { states, cost })
    }

    /// Runs to the end without recording events; the same transitions as stepping with the
    /// iterator (it continues a search already stepped part-way).
    pub fn run(&mut self) -> Outcome {
        while let Some((y, cost)) = self.pending.pop_front() {
            self.visit(self.current, y, cost);
        }
        loop {
            if let Some(o) = self.outcome {
                return o;
            }
            match self.take() {
                Err(o) => self.outcome = Some(o),
                Ok(x) => {
                    let problem = self.problem;
                    if self.reverse_turn() {
                        problem.predecessors(x, |y, cost| {
                            self.visit(x, y, cost);
                        });
                    } else {
                        problem.successors(x, |y, cost| {
                            self.visit(x, y, cost);
                        });
                    }
                }
            }
        }
    }

    /// [`Search::run`], then [`Search::plan`].
    pub fn run_to_plan(&mut self) -> Option<Plan> {
        self.run();
        self.plan()
    }

    #[inline]
    fn reverse_turn(&self) -> bool {
        self.bi.as_ref().is_some_and(|b| b.reverse_turn)
    }

    #[inline]
    fn key(&self, x: usize, g: f64) -> f64 {
        match self.algorithm {
            Algorithm::AStar(h) => g + self.problem.heuristic(x, h),
            Algorithm::WeightedAStar(h, _) => g + self.weight * self.problem.heuristic(x, h),
            Algorithm::GreedyBestFirst(h) => self.problem.heuristic(x, h),
            _ => g,
        }
    }

    #[inline]
    fn is_current(&self, e: &Entry) -> bool {
        let x = e.state as usize;
        self.status[x] == Status::Alive && e.g.to_bits() == self.g[x].to_bits()
    }

    #[inline]
    fn push_heap(&mut self, x: usize, f: f64, g: f64) {
        if let Queue::Heap(h) = &mut self.queue {
            #[allow(
                clippy::cast_possible_truncation,
                reason = "state indices are documented to fit in u32; seq wraps only after 4e9 pushes, which changes tie order only"
            )]
            h.push(Entry {
                f,
                g,
                seq: self.seq,
                state: x as u32,
            });
            self.seq = self.seq.wrapping_add(1);
        }
    }

    /// Takes the next state from the queue: `Err` with the outcome if the queue is empty or the
    /// state is a goal, else marks it dead and returns it.
    fn take(&mut self) -> Result<usize, Outcome> {
        self.current = NONE;
        if self.bi.is_some() {
            return self.take_bidirectional();
        }
        let x = self.pop().ok_or(Outcome::NotFound)?;
        if self.problem.is_goal(x) {
            return Err(Outcome::Found {
                goal: x,
                cost: self.g[x],
            });
        }
        self.status[x] = Status::Dead;
        self.expansions += 1;
        self.current = x;
        Ok(x)
    }

    /// The next alive state of the (forward) queue, skipping stale heap entries.
    #[inline]
    fn pop(&mut self) -> Option<usize> {
        match &mut self.queue {
            Queue::Fifo(q) => q.pop_front(),
            Queue::Lifo(q) => q.pop(),
            Queue::Heap(h) => loop {
                let e = h.pop()?;
                let x = e.state as usize;
                if self.status[x] == Status::Alive && e.g.to_bits() == self.g[x].to_bits() {
                    return Some(x);
                }
            },
        }
    }

    fn take_bidirectional(&mut self) -> Result<usize, Outcome> {
        let (Some(b), Queue::Fifo(fq)) = (self.bi.as_mut(), &mut self.queue) else {
            return Err(Outcome::NotFound);
        };
        if b.meet != NONE {
            let meet = b.meet;
            return Err(Outcome::Found {
                goal: meet,
                cost: self.g[meet] + b.g[meet],
            });
        }
        if fq.is_empty() || b.queue.is_empty() {
            return Err(Outcome::NotFound);
        }
        if b.layer_left == 0 {
            // Next layer: the side with the smaller frontier (forward on ties).
            b.reverse_turn = b.queue.len() < fq.len();
            b.layer_left = if b.reverse_turn {
                b.queue.len()
            } else {
                fq.len()
            };
        }
        b.layer_left -= 1;
        let x = if b.reverse_turn {
            b.queue.pop_front()
        } else {
            fq.pop_front()
        }
        .ok_or(Outcome::NotFound)?;
        if b.reverse_turn {
            b.status[x] = Status::Dead;
        } else {
            self.status[x] = Status::Dead;
        }
        self.expansions += 1;
        self.current = x;
        Ok(x)
    }

    /// Resolves one successor `y` of the expanded `x` reached at `cost` (one predecessor, on the
    /// backward turn of the bidirectional search), and says what happened.
    #[inline]
    fn visit(&mut self, x: usize, y: usize, cost: f64) -> SearchEvent {
        if let Some(b) = self.bi.as_mut() {
            let backward = b.reverse_turn;
            let (status, g, other) = if backward {
                (&mut b.status, &mut b.g, &self.status)
            } else {
                (&mut self.status, &mut self.g, &b.status)
            };
            if status[y] != Status::Unvisited {
                return SearchEvent::AlreadyVisited { state: y };
            }
            status[y] = Status::Alive;
            g[y] = g[x] + cost;
            if other[y] != Status::Unvisited && b.meet == NONE {
                b.meet = y;
            }
            if backward {
                b.child[y] = x;
                b.queue.push_back(y);
            } else {
                self.parent[y] = x;
                if let Queue::Fifo(q) = &mut self.queue {
                    q.push_back(y);
                }
            }
            return SearchEvent::Discovered {
                state: y,
                parent: x,
            };
        }
        let new_g = self.g[x] + cost;
        match self.status[y] {
            Status::Unvisited => {
                self.status[y] = Status::Alive;
                self.g[y] = new_g;
                self.parent[y] = x;
                match &mut self.queue {
                    Queue::Fifo(q) => q.push_back(y),
                    Queue::Lifo(q) => q.push(y),
                    Queue::Heap(_) => {
                        let f = self.key(y, new_g);
                        self.push_heap(y, f, new_g);
                    }
                }
                SearchEvent::Discovered {
                    state: y,
                    parent: x,
                }
            }
            s if new_g < self.g[y]
                && match self.algorithm {
                    Algorithm::BreadthFirst
                    | Algorithm::DepthFirst
                    | Algorithm::BidirectionalBreadthFirst => false,
                    Algorithm::WeightedAStar(..) => true,
                    _ => s == Status::Alive,
                } =>
            {
                let old_g = self.g[y];
                self.g[y] = new_g;
                self.parent[y] = x;
                self.status[y] = Status::Alive;
                let f = self.key(y, new_g);
                self.push_heap(y, f, new_g);
                SearchEvent::Relaxed {
                    state: y,
                    old_g,
                    new_g,
                }
            }
            _ => SearchEvent::AlreadyVisited { state: y },
        }
    }
}

impl<P: Problem> Iterator for Search<'_, P> {
    type Item = SearchEvent;

    /// The next event: one resolved successor of the state being expanded, or the next expansion,
    /// or [`SearchEvent::Done`]; `None` after `Done`. The statuses, queue and costs read after an
    /// event include exactly the changes reported so far.
    fn next(&mut self) -> Option<SearchEvent> {
        if let Some((y, cost)) = self.pending.pop_front() {
            return Some(self.visit(self.current, y, cost));
        }
        if let Some(o) = self.outcome {
            if self.done_reported {
                return None;
            }
            self.done_reported = true;
            return Some(SearchEvent::Done(o));
        }
        match self.take() {
            Err(o) => {
                self.outcome = Some(o);
                self.done_reported = true;
                Some(SearchEvent::Done(o))
            }
            Ok(x) => {
                let problem = self.problem;
                let pending = &mut self.pending;
                if self.bi.as_ref().is_some_and(|b| b.reverse_turn) {
                    problem.predecessors(x, |y, cost| pending.push_back((y, cost)));
                } else {
                    problem.successors(x, |y, cost| pending.push_back((y, cost)));
                }
                Some(SearchEvent::Expanded { state: x })
            }
        }
    }
}

/// Runs `algorithm` on `problem` to the end and returns the plan, if a goal is reachable.
///
/// ```
/// use rbot_core::planning::{self, Algorithm};
/// use rbot_core::planning::grid::{Connectivity, Grid};
/// let grid = Grid::parse("..#\n...").unwrap();
/// let problem = grid.problem((0, 0), (0, 1), Connectivity::Four).unwrap();
/// assert_eq!(planning::plan(&problem, Algorithm::Dijkstra).unwrap().states, vec![0, 1]);
/// ```
pub fn plan<P: Problem>(problem: &P, algorithm: Algorithm) -> Option<Plan> {
    Search::new(problem, algorithm).run_to_plan()
}

/// A small deterministic generator (SplitMix64) for the seeded worlds: the same seed gives the same
/// grid, maze or roadmap on every platform.
#[derive(Clone, Debug)]
pub(crate) struct SplitMix64(u64);

impl SplitMix64 {
    pub(crate) fn new(seed: u64) -> Self {
        Self(seed)
    }

    pub(crate) fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub(crate) fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `0 … n − 1` (`n > 0`).
    pub(crate) fn below(&mut self, n: usize) -> usize {
        #[allow(
            clippy::cast_possible_truncation,
            reason = "the product is below n · 2^64 >> 64, i.e. below n"
        )]
        let r = ((u128::from(self.next_u64()) * n as u128) >> 64) as usize;
        r
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "exact keys are the contract under test")]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn entry(f: f64, g: f64, seq: u32) -> Entry {
        Entry {
            f,
            g,
            seq,
            state: 0,
        }
    }

    #[test]
    fn heap_order_is_smaller_f_then_larger_g_then_earlier() {
        let mut h = BinaryHeap::from(vec![
            entry(2.0, 0.0, 0),
            entry(1.0, 0.5, 1),
            entry(1.0, 0.9, 2),
            entry(1.0, 0.9, 3),
        ]);
        let order: Vec<u32> = std::iter::from_fn(|| h.pop().map(|e| e.seq)).collect();
        assert_eq!(order, vec![2, 3, 1, 0]);
    }

    #[test]
    fn split_mix_below_stays_in_range_and_is_seeded() {
        let mut a = SplitMix64::new(5);
        let mut b = SplitMix64::new(5);
        for n in 1..200 {
            let x = a.below(n);
            assert!(x < n, "{x} < {n}");
            assert_eq!(x, b.below(n), "same seed, same stream");
        }
        let u = SplitMix64::new(1).unit();
        assert!((0.0..1.0).contains(&u), "unit in [0, 1)");
    }

    #[test]
    fn weighted_a_star_reads_bad_weights_as_one() {
        struct Line;
        impl Problem for Line {
            type Action = ();
            fn state_count(&self) -> usize {
                3
            }
            fn initial(&self) -> usize {
                0
            }
            fn is_goal(&self, x: usize) -> bool {
                x == 2
            }
            fn actions(&self, x: usize, mut visit: impl FnMut((), f64)) {
                if x < 2 {
                    visit((), 1.0);
                }
            }
            fn apply(&self, x: usize, (): ()) -> usize {
                x + 1
            }
            fn heuristic(&self, x: usize, _: Heuristic) -> f64 {
                (2 - x) as f64
            }
        }
        for w in [f64::NAN, 0.5, -3.0, f64::INFINITY] {
            let s = Search::new(&Line, Algorithm::WeightedAStar(Heuristic::Zero, w));
            assert_eq!(s.f(0), 2.0, "w = {w} is read as 1");
        }
        let s = Search::new(&Line, Algorithm::WeightedAStar(Heuristic::Zero, 3.0));
        assert_eq!(s.f(0), 6.0, "g + 3h");
        // The default `successors` goes through `actions` and `apply`.
        assert_eq!(
            plan(&Line, Algorithm::BreadthFirst).map(|p| p.states),
            Some(vec![0, 1, 2])
        );
        // No goal states listed: the bidirectional policy runs forward only and still succeeds.
        let p = plan(&Line, Algorithm::BidirectionalBreadthFirst).map(|p| p.cost);
        assert_eq!(p, Some(2.0), "forward breadth-first fallback");
    }
}
