//! Sampling-based planning in two-dimensional continuous spaces: RRT, RRT-connect and PRM, seeded
//! and reproducible (the same seed gives the same tree, roadmap and path on every platform).
//!
//! A [`SampleSpace`] says how to draw a configuration, measure distances, steer towards a target and
//! check states and straight motions. Two are provided: [`Plane`] (a point robot in a rectangle with
//! workspace obstacles) and [`ArmSpace`] (the 2R arm's C-space, a torus: angles wrap at ±π).
//!
//! - **RRT**: repeat — draw `q_rand` (the goal with probability `goal_bias`), find the tree's nearest
//!   node, step at most `step` towards `q_rand`; keep the new node if the motion is free; stop when a
//!   node within `goal_tolerance` of the goal joins it by a free motion.
//! - **RRT-connect**: two trees, from the start and from the goal; each round extends one tree by a
//!   step towards `q_rand` and then pulls the other tree towards the new node step by step until it
//!   reaches it (success) or is blocked; then the trees swap roles.
//! - **PRM**: draw `max_samples` free configurations, add the start and the goal, join each node to
//!   its `neighbours` nearest ones by free straight motions, and search the roadmap with Dijkstra.
//!
//! Nearest neighbours are found by a linear scan (`O(n)` per query), which is plenty for the few
//! thousand samples of a lesson; `max_samples` is bounded by [`MAX_SAMPLES`].

use std::f64::consts::{PI, TAU};

use super::cspace::{Obstacle, segment_hits};
use super::{Algorithm, Problem, Search, SplitMix64};
use crate::angles::wrap_to_pi;
use crate::kinematics::planar_joint_positions;

/// A point of a two-dimensional configuration space.
pub type Point = (f64, f64);

/// The largest number of samples (iterations) a planner accepts.
pub const MAX_SAMPLES: usize = 100_000;

/// The most steps one "connect" of RRT-connect takes (a guard; a connect needs about
/// distance / step of them).
const MAX_CONNECT_STEPS: usize = 100_000;

/// A continuous configuration space for the sampling planners.
pub trait SampleSpace {
    /// The configuration for a uniform draw `u ∈ [0, 1)²`.
    fn sample(&self, u: Point) -> Point;
    /// The distance between two configurations.
    fn distance(&self, a: Point, b: Point) -> f64;
    /// The configuration at most `step` from `from` along the shortest way to `to` (`to` itself if
    /// it is that close).
    fn steer(&self, from: Point, to: Point, step: f64) -> Point;
    /// Whether a configuration is free.
    fn is_free(&self, q: Point) -> bool;
    /// Whether the straight (shortest) motion from `a` to `b` is free.
    fn motion_is_free(&self, a: Point, b: Point) -> bool;
}

fn lerp_toward(from: Point, d: Point, dist: f64, step: f64) -> Point {
    if dist <= step || dist == 0.0 {
        (from.0 + d.0, from.1 + d.1)
    } else {
        let s = step / dist;
        (from.0 + s * d.0, from.1 + s * d.1)
    }
}

/// A point robot in the rectangle `[min, max]` among obstacles; motions are segments, free when no
/// obstacle touches them.
#[derive(Clone, Debug, PartialEq)]
pub struct Plane {
    /// Lower-left corner.
    pub min: Point,
    /// Upper-right corner.
    pub max: Point,
    /// The obstacles (see [`segment_hits`]).
    pub obstacles: Vec<Obstacle>,
}

impl SampleSpace for Plane {
    fn sample(&self, u: Point) -> Point {
        (
            self.min.0 + u.0 * (self.max.0 - self.min.0),
            self.min.1 + u.1 * (self.max.1 - self.min.1),
        )
    }

    fn distance(&self, a: Point, b: Point) -> f64 {
        (b.0 - a.0).hypot(b.1 - a.1)
    }

    fn steer(&self, from: Point, to: Point, step: f64) -> Point {
        let d = (to.0 - from.0, to.1 - from.1);
        lerp_toward(from, d, d.0.hypot(d.1), step)
    }

    fn is_free(&self, q: Point) -> bool {
        q.0 >= self.min.0
            && q.0 <= self.max.0
            && q.1 >= self.min.1
            && q.1 <= self.max.1
            && !self.obstacles.iter().any(|o| segment_hits(q, q, o))
    }

    fn motion_is_free(&self, a: Point, b: Point) -> bool {
        self.is_free(a) && self.is_free(b) && !self.obstacles.iter().any(|o| segment_hits(a, b, o))
    }
}

/// The 2R arm's configuration space `(θ₁, θ₂) ∈ (−π, π]²` as a torus: distances and motions take
/// the shorter way round each joint. A configuration is free when neither link meets an obstacle; a
/// motion is checked at configurations at most `check_step` apart (joint-space distance), ends
/// included — a resolution choice, as in the discretised [`super::cspace`].
#[derive(Clone, Debug, PartialEq)]
pub struct ArmSpace {
    /// Link lengths `(l₁, l₂)`.
    pub lengths: [f64; 2],
    /// The workspace obstacles.
    pub obstacles: Vec<Obstacle>,
    /// The largest joint-space gap between checked configurations of a motion (radians).
    pub check_step: f64,
}

impl ArmSpace {
    fn delta(a: Point, b: Point) -> Point {
        (wrap_to_pi(b.0 - a.0), wrap_to_pi(b.1 - a.1))
    }
}

impl SampleSpace for ArmSpace {
    fn sample(&self, u: Point) -> Point {
        (wrap_to_pi(-PI + TAU * u.0), wrap_to_pi(-PI + TAU * u.1))
    }

    fn distance(&self, a: Point, b: Point) -> f64 {
        let d = Self::delta(a, b);
        d.0.hypot(d.1)
    }

    fn steer(&self, from: Point, to: Point, step: f64) -> Point {
        let d = Self::delta(from, to);
        let q = lerp_toward(from, d, d.0.hypot(d.1), step);
        (wrap_to_pi(q.0), wrap_to_pi(q.1))
    }

    fn is_free(&self, q: Point) -> bool {
        let p = planar_joint_positions(&self.lengths, &[q.0, q.1]);
        !self
            .obstacles
            .iter()
            .any(|o| segment_hits(p[0], p[1], o) || segment_hits(p[1], p[2], o))
    }

    fn motion_is_free(&self, a: Point, b: Point) -> bool {
        let d = Self::delta(a, b);
        let len = d.0.hypot(d.1);
        let step = if self.check_step.is_finite() && self.check_step > 1e-6 {
            self.check_step
        } else {
            1e-2
        };
        #[allow(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "len ≤ π√2 and step ≥ 1e-6, so the count is small and non-negative"
        )]
        let count = (len / step).ceil() as usize;
        (0..=count.max(1)).all(|k| {
            let t = k as f64 / count.max(1) as f64;
            self.is_free((a.0 + t * d.0, a.1 + t * d.1))
        })
    }
}

/// The settings of the sampling planners.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SamplingParams {
    /// Iterations (RRT, RRT-connect) or roadmap samples (PRM), at most [`MAX_SAMPLES`].
    pub max_samples: usize,
    /// The longest edge a tree grows in one step.
    pub step: f64,
    /// RRT: the probability of drawing the goal instead of a random configuration.
    pub goal_bias: f64,
    /// RRT: how close a node must be to the goal to try joining it.
    pub goal_tolerance: f64,
    /// PRM: how many nearest nodes each node is joined to.
    pub neighbours: usize,
    /// The seed of the SplitMix64 stream.
    pub seed: u64,
}

impl Default for SamplingParams {
    /// 2000 samples, step 0.2, goal bias 0.05, tolerance 0.2, 10 neighbours, seed 1.
    fn default() -> Self {
        Self {
            max_samples: 2000,
            step: 0.2,
            goal_bias: 0.05,
            goal_tolerance: 0.2,
            neighbours: 10,
            seed: 1,
        }
    }
}

/// A path found by a sampling planner.
#[derive(Clone, Debug, PartialEq)]
pub struct SampledPath {
    /// `start, …, goal`; consecutive points are joined by free motions.
    pub points: Vec<Point>,
    /// The sum of the distances along the path.
    pub cost: f64,
    /// The nodes of the tree(s) or roadmap built.
    pub nodes: usize,
    /// The edges of the tree(s) or roadmap: pairs of node positions (for drawing).
    pub edges: Vec<(Point, Point)>,
}

struct Tree {
    points: Vec<Point>,
    parents: Vec<usize>,
}

impl Tree {
    fn new(root: Point) -> Self {
        Self {
            points: vec![root],
            parents: vec![usize::MAX],
        }
    }

    fn nearest<S: SampleSpace>(&self, space: &S, q: Point) -> usize {
        let mut best = (f64::INFINITY, 0);
        for (i, &p) in self.points.iter().enumerate() {
            let d = space.distance(p, q);
            if d < best.0 {
                best = (d, i);
            }
        }
        best.1
    }

    fn add(&mut self, q: Point, parent: usize) -> usize {
        self.points.push(q);
        self.parents.push(parent);
        self.points.len() - 1
    }

    /// Root → node `i`.
    fn branch(&self, mut i: usize) -> Vec<Point> {
        let mut out = vec![self.points[i]];
        while self.parents[i] != usize::MAX {
            i = self.parents[i];
            out.push(self.points[i]);
        }
        out.reverse();
        out
    }

    fn edges(&self) -> impl Iterator<Item = (Point, Point)> + '_ {
        self.parents
            .iter()
            .enumerate()
            .filter(|&(_, &p)| p != usize::MAX)
            .map(|(i, &p)| (self.points[p], self.points[i]))
    }
}

fn valid(params: &SamplingParams) -> bool {
    params.max_samples <= MAX_SAMPLES
        && params.step.is_finite()
        && params.step > 0.0
        && params.goal_tolerance.is_finite()
        && params.goal_tolerance >= 0.0
}

fn finish<S: SampleSpace>(
    space: &S,
    points: Vec<Point>,
    nodes: usize,
    edges: Vec<(Point, Point)>,
) -> SampledPath {
    let cost = points.windows(2).map(|w| space.distance(w[0], w[1])).sum();
    SampledPath {
        points,
        cost,
        nodes,
        edges,
    }
}

/// Rapidly-exploring random tree from `start` to `goal` (see the [module documentation](self)).
/// `None` if the start or goal is not free, the parameters are invalid (a step that is not positive
/// and finite, more than [`MAX_SAMPLES`]), or no path was found within `max_samples` iterations.
///
/// ```
/// use rbot_core::planning::sampling::{Plane, SamplingParams, rrt};
/// use rbot_core::planning::cspace::Obstacle;
/// let plane = Plane { min: (0.0, 0.0), max: (4.0, 4.0),
///     obstacles: vec![Obstacle::Circle { center: (2.0, 2.0), radius: 1.0 }] };
/// let p = rrt(&plane, (0.5, 0.5), (3.5, 3.5), &SamplingParams::default()).unwrap();
/// assert_eq!(p, rrt(&plane, (0.5, 0.5), (3.5, 3.5), &SamplingParams::default()).unwrap());
/// assert_eq!((p.points[0], *p.points.last().unwrap()), ((0.5, 0.5), (3.5, 3.5)));
/// ```
pub fn rrt<S: SampleSpace>(
    space: &S,
    start: Point,
    goal: Point,
    params: &SamplingParams,
) -> Option<SampledPath> {
    run(Planner::Rrt, space, start, goal, params, &mut NoRecord)?.0
}

/// What a planner does, step by step (steps numbered as in [`SamplingTrace`]): the planners are
/// written once over this, [`NoRecord`] for [`rrt`], [`rrt_connect`] and [`prm`] (its empty
/// methods compile away) and [`SamplingTrace`] for [`trace`].
trait Recorder {
    /// Step `step` (from 1) drew `q`.
    fn sample(&mut self, step: usize, q: Point);
    /// A node at `point` joined tree `tree` once `step` steps had run.
    fn node(&mut self, point: Point, tree: u8, step: usize);
    /// An edge `from → to` joined tree `tree` once `step` steps had run.
    fn edge(&mut self, from: Point, to: Point, tree: u8, step: usize);
}

/// Records nothing.
struct NoRecord;

impl Recorder for NoRecord {
    #[inline]
    fn sample(&mut self, _: usize, _: Point) {}
    #[inline]
    fn node(&mut self, _: Point, _: u8, _: usize) {}
    #[inline]
    fn edge(&mut self, _: Point, _: Point, _: u8, _: usize) {}
}

impl Recorder for SamplingTrace {
    fn sample(&mut self, step: usize, q: Point) {
        self.samples.push((step, q));
    }
    fn node(&mut self, point: Point, tree: u8, step: usize) {
        self.nodes.push(TraceNode { point, tree, step });
    }
    fn edge(&mut self, from: Point, to: Point, tree: u8, step: usize) {
        self.edges.push(TraceEdge {
            from,
            to,
            tree,
            step,
        });
    }
}

/// `planner` on `start → goal` after checking the input (`None`: a start or goal that is not free,
/// or parameters out of range): the path if one was found, and how many steps ran.
fn run<S: SampleSpace, R: Recorder>(
    planner: Planner,
    space: &S,
    start: Point,
    goal: Point,
    params: &SamplingParams,
    rec: &mut R,
) -> Option<(Option<SampledPath>, usize)> {
    if !valid(params) || !space.is_free(start) || !space.is_free(goal) {
        return None;
    }
    Some(match planner {
        Planner::Rrt => run_rrt(space, start, goal, params, rec),
        Planner::RrtConnect => run_connect(space, start, goal, params, rec),
        Planner::Prm => run_prm(space, start, goal, params, rec),
    })
}

/// RRT on valid input: the path if one was found, and how many steps ran.
fn run_rrt<S: SampleSpace, R: Recorder>(
    space: &S,
    start: Point,
    goal: Point,
    params: &SamplingParams,
    rec: &mut R,
) -> (Option<SampledPath>, usize) {
    let mut rng = SplitMix64::new(params.seed);
    let mut tree = Tree::new(start);
    rec.node(start, 0, 0);
    for step in 1..=params.max_samples {
        let q_rand = if rng.unit() < params.goal_bias {
            goal
        } else {
            space.sample((rng.unit(), rng.unit()))
        };
        rec.sample(step, q_rand);
        let near = tree.nearest(space, q_rand);
        let q_new = space.steer(tree.points[near], q_rand, params.step);
        if !space.motion_is_free(tree.points[near], q_new) {
            continue;
        }
        let i = tree.add(q_new, near);
        rec.node(q_new, 0, step);
        rec.edge(tree.points[near], q_new, 0, step);
        if space.distance(q_new, goal) <= params.goal_tolerance.max(1e-12)
            && space.motion_is_free(q_new, goal)
        {
            let mut points = tree.branch(i);
            if points.last() != Some(&goal) {
                points.push(goal);
            }
            let edges = tree.edges().collect();
            return (Some(finish(space, points, tree.points.len(), edges)), step);
        }
    }
    (None, params.max_samples)
}

/// RRT-connect (two trees grown towards each other; see the [module documentation](self)). `None`
/// as for [`rrt`].
///
/// ```
/// use rbot_core::planning::sampling::{ArmSpace, SamplingParams, rrt_connect};
/// use rbot_core::planning::cspace::Obstacle;
/// let arm = ArmSpace { lengths: [1.0, 1.0], check_step: 0.02,
///     obstacles: vec![Obstacle::Circle { center: (0.0, 1.5), radius: 0.3 }] };
/// let p = rrt_connect(&arm, (0.0, 0.0), (3.0, 0.0), &SamplingParams::default()).unwrap();
/// assert!(p.points.windows(2).all(|w| rbot_core::planning::sampling::SampleSpace::motion_is_free(&arm, w[0], w[1])));
/// ```
pub fn rrt_connect<S: SampleSpace>(
    space: &S,
    start: Point,
    goal: Point,
    params: &SamplingParams,
) -> Option<SampledPath> {
    run(
        Planner::RrtConnect,
        space,
        start,
        goal,
        params,
        &mut NoRecord,
    )?
    .0
}

/// RRT-connect on valid input: the path if one was found, and how many steps ran.
fn run_connect<S: SampleSpace, R: Recorder>(
    space: &S,
    start: Point,
    goal: Point,
    params: &SamplingParams,
    rec: &mut R,
) -> (Option<SampledPath>, usize) {
    let mut rng = SplitMix64::new(params.seed);
    let mut trees = [Tree::new(start), Tree::new(goal)];
    rec.node(start, 0, 0);
    rec.node(goal, 1, 0);
    if space.motion_is_free(start, goal) && space.distance(start, goal) <= params.step {
        rec.edge(start, goal, 0, 1);
        let path = finish(space, vec![start, goal], 2, vec![(start, goal)]);
        return (Some(path), 1);
    }
    #[expect(clippy::cast_possible_truncation, reason = "a and b are 0 or 1")]
    let tag = |t: usize| t as u8;
    for step in 1..=params.max_samples {
        let (a, b) = if step % 2 == 1 { (0, 1) } else { (1, 0) };
        let q_rand = space.sample((rng.unit(), rng.unit()));
        rec.sample(step, q_rand);
        let near = trees[a].nearest(space, q_rand);
        let q_new = space.steer(trees[a].points[near], q_rand, params.step);
        if !space.motion_is_free(trees[a].points[near], q_new) {
            continue;
        }
        let ia = trees[a].add(q_new, near);
        rec.node(q_new, tag(a), step);
        rec.edge(trees[a].points[near], q_new, tag(a), step);
        // Connect: pull tree b towards q_new until it arrives or is blocked.
        let mut ib = trees[b].nearest(space, q_new);
        for _ in 0..MAX_CONNECT_STEPS {
            let from = trees[b].points[ib];
            let q = space.steer(from, q_new, params.step);
            if !space.motion_is_free(from, q) {
                break;
            }
            ib = trees[b].add(q, ib);
            rec.node(q, tag(b), step);
            rec.edge(from, q, tag(b), step);
            if space.distance(q, q_new) <= 1e-9 {
                let mut from_a = trees[a].branch(ia);
                let mut from_b = trees[b].branch(ib);
                from_b.pop(); // q_new is already the end of from_a
                from_b.reverse();
                from_a.extend(from_b);
                if a == 1 {
                    from_a.reverse();
                }
                let nodes = trees[0].points.len() + trees[1].points.len();
                let edges = trees[0].edges().chain(trees[1].edges()).collect();
                return (Some(finish(space, from_a, nodes, edges)), step);
            }
        }
    }
    (None, params.max_samples)
}

/// A probabilistic roadmap as a search problem: node `i` joined to its neighbour list.
struct Roadmap {
    adjacency: Vec<Vec<(usize, f64)>>,
}

impl Problem for Roadmap {
    type Action = usize;
    fn state_count(&self) -> usize {
        self.adjacency.len()
    }
    /// The start is node 0.
    fn initial(&self) -> usize {
        0
    }
    /// The goal is node 1.
    fn is_goal(&self, x: usize) -> bool {
        x == 1
    }
    fn actions(&self, x: usize, mut visit: impl FnMut(usize, f64)) {
        for (k, &(_, w)) in self.adjacency[x].iter().enumerate() {
            visit(k, w);
        }
    }
    fn apply(&self, x: usize, u: usize) -> usize {
        self.adjacency[x].get(u).map_or(x, |&(y, _)| y)
    }
}

/// A probabilistic roadmap (see the [module documentation](self)), searched with Dijkstra's
/// algorithm. `None` as for [`rrt`], or when the start and goal are in different components.
///
/// ```
/// use rbot_core::planning::sampling::{Plane, SamplingParams, prm};
/// let plane = Plane { min: (0.0, 0.0), max: (1.0, 1.0), obstacles: vec![] };
/// let p = prm(&plane, (0.1, 0.1), (0.9, 0.9), &SamplingParams { max_samples: 200, ..Default::default() }).unwrap();
/// assert!(p.cost >= 0.8 * 2f64.sqrt() - 1e-12);
/// ```
pub fn prm<S: SampleSpace>(
    space: &S,
    start: Point,
    goal: Point,
    params: &SamplingParams,
) -> Option<SampledPath> {
    run(Planner::Prm, space, start, goal, params, &mut NoRecord)?.0
}

/// PRM on valid input: the path if one was found, and how many steps ran (the samples, then one
/// connection step per node).
fn run_prm<S: SampleSpace, R: Recorder>(
    space: &S,
    start: Point,
    goal: Point,
    params: &SamplingParams,
    rec: &mut R,
) -> (Option<SampledPath>, usize) {
    let mut rng = SplitMix64::new(params.seed);
    let mut nodes = vec![start, goal];
    rec.node(start, 0, 0);
    rec.node(goal, 0, 0);
    for step in 1..=params.max_samples {
        let q = space.sample((rng.unit(), rng.unit()));
        rec.sample(step, q);
        if space.is_free(q) {
            nodes.push(q);
            rec.node(q, 0, step);
        }
    }
    let n = nodes.len();
    let k = params.neighbours.max(1).min(n - 1);
    let mut adjacency = vec![Vec::new(); n];
    let mut edges = Vec::new();
    let mut order: Vec<(f64, usize)> = Vec::with_capacity(n);
    for i in 0..n {
        order.clear();
        order.extend(
            (0..n)
                .filter(|&j| j != i)
                .map(|j| (space.distance(nodes[i], nodes[j]), j)),
        );
        order.sort_by(|a, b| a.0.total_cmp(&b.0));
        for &(d, j) in order.iter().take(k) {
            // Each pair once (the lower index checks it), joined both ways.
            if adjacency[i].iter().any(|&(y, _)| y == j) {
                continue;
            }
            if space.motion_is_free(nodes[i], nodes[j]) {
                adjacency[i].push((j, d));
                adjacency[j].push((i, d));
                edges.push((nodes[i], nodes[j]));
                rec.edge(nodes[i], nodes[j], 0, params.max_samples + i + 1);
            }
        }
    }
    let roadmap = Roadmap { adjacency };
    let steps = params.max_samples + n;
    let path = Search::new(&roadmap, Algorithm::Dijkstra)
        .run_to_plan()
        .map(|plan| {
            let points = plan.states.iter().map(|&i| nodes[i]).collect();
            finish(space, points, n, edges)
        });
    (path, steps)
}

/// Which sampling planner a [`trace`] replays.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Planner {
    /// [`rrt`].
    Rrt,
    /// [`rrt_connect`].
    RrtConnect,
    /// [`prm`].
    Prm,
}

/// One node of a [`SamplingTrace`], in the order the planner added it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceNode {
    /// Where the node is.
    pub point: Point,
    /// The tree it belongs to: 0 grows from the start, 1 from the goal (RRT-connect); always 0 for
    /// RRT and PRM.
    pub tree: u8,
    /// How many steps must have run for it to exist: 0 for the roots, `k + 1` for what step `k`
    /// (counted from 0) added (see [`SamplingTrace::steps`]).
    pub step: usize,
}

/// One edge of a [`SamplingTrace`], in the order the planner added it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceEdge {
    /// The end already in the tree (RRT) or the lower-numbered node (PRM).
    pub from: Point,
    /// The new end.
    pub to: Point,
    /// As [`TraceNode::tree`].
    pub tree: u8,
    /// As [`TraceNode::step`].
    pub step: usize,
}

/// The growth history of one run of a sampling planner, for replaying it step by step.
///
/// Steps, counted from 0: for RRT and RRT-connect, step `k` is iteration `k` (one random draw, an
/// extension and, for RRT-connect, the connect that follows it). For PRM, steps
/// `0 … max_samples − 1` draw the samples, then step `max_samples + i` joins node `i` to its nearest
/// neighbours (nodes 0 and 1 are the start and goal), and the roadmap is searched after the last
/// step. Every recorded item carries how many steps must have run for it to exist (`k + 1` for
/// step `k`), so the state after `m` steps is every item with `step ≤ m`.
#[derive(Clone, Debug, PartialEq)]
pub struct SamplingTrace {
    /// The configuration drawn at each step, with `k + 1` for step `k` (RRT: the goal when the goal
    /// bias picked it); PRM's connection steps draw none.
    pub samples: Vec<(usize, Point)>,
    /// Every node, in insertion order (the roots first, at step 0).
    pub nodes: Vec<TraceNode>,
    /// Every edge, in insertion order.
    pub edges: Vec<TraceEdge>,
    /// How many steps the planner ran (it stops at the step that finds a path).
    pub steps: usize,
    /// How many steps had run when the path was known (`None`: no path).
    pub found_at: Option<usize>,
    /// The path, equal to what [`rrt`], [`rrt_connect`] or [`prm`] return for the same input.
    pub path: Option<SampledPath>,
}

/// Runs `planner` as [`rrt`], [`rrt_connect`] or [`prm`] do — the same code, so the same random
/// stream and the same result — and records how the tree(s) or the roadmap grew. `None` when the
/// input is invalid (start or goal not free, parameters out of range); a trace whose `path` is
/// `None` when no path was found.
///
/// ```
/// use rbot_core::planning::sampling::{Plane, Planner, SamplingParams, rrt, trace};
/// let plane = Plane { min: (0.0, 0.0), max: (4.0, 4.0), obstacles: vec![] };
/// let params = SamplingParams { seed: 7, ..Default::default() };
/// let t = trace(Planner::Rrt, &plane, (0.5, 0.5), (3.5, 3.5), &params).unwrap();
/// assert_eq!(t.path, rrt(&plane, (0.5, 0.5), (3.5, 3.5), &params));
/// assert_eq!(t.found_at, Some(t.steps));
/// ```
pub fn trace<S: SampleSpace>(
    planner: Planner,
    space: &S,
    start: Point,
    goal: Point,
    params: &SamplingParams,
) -> Option<SamplingTrace> {
    let mut out = SamplingTrace {
        samples: Vec::new(),
        nodes: Vec::new(),
        edges: Vec::new(),
        steps: 0,
        found_at: None,
        path: None,
    };
    let (path, steps) = run(planner, space, start, goal, params, &mut out)?;
    out.steps = steps;
    out.found_at = path.is_some().then_some(steps);
    out.path = path;
    Some(out)
}
