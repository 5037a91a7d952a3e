//! The configuration space of the planar 2R arm, discretised into cells and searched with any
//! [`Algorithm`].
//!
//! ## Discretisation
//! A configuration is `(θ₁, θ₂) ∈ (−π, π]²` (joint angles, radians, as in [`crate::kinematics`]).
//! Each axis is cut into `N` equal intervals of width `Δ = 2π/N`: cell `i` holds the angles in
//! `(−π + iΔ, −π + (i + 1)Δ]` and its *centre* is `−π + (i + ½)Δ`. Cell `(i, j)` (state `i·N + j`)
//! is the square of `θ₁` cell `i` and `θ₂` cell `j`.
//!
//! ## C-obstacles
//! Obstacles live in the workspace plane: circles and convex polygons. The arm is two segments,
//! base → elbow and elbow → tip ([`crate::kinematics::planar_joint_positions`]). A cell is a
//! C-obstacle when, **at its centre configuration**, either segment meets an obstacle (touching
//! counts). This is a sampling choice: a cell whose centre is free may still hold colliding
//! configurations near its border, and thin obstacles can slip between centres; a finer `N`
//! shrinks the gap (every configuration of a cell is within `Δ/2` in each joint, `Δ/√2` in
//! joint-space distance, of its checked centre).
//!
//! ## Moves
//! Neighbouring cells differ by one in `i`, `j` or both, **modulo `N`**: `θ = π` and `θ = −π` are the
//! same joint angle, so the cells next to the ±π boundary are neighbours (a wrap-around, not a wall).
//! Diagonal moves follow the grid's [`Connectivity`] rules; an orthogonal move costs `Δ`, a diagonal
//! one `√2 Δ` (the joint-space length of the step, radians). Heuristics take the shorter way round on
//! each axis; as on grids, Manhattan is admissible on [`Connectivity::Four`] only.

use std::f64::consts::{PI, SQRT_2, TAU};

use super::grid::Connectivity;
use super::{Algorithm, Heuristic, Problem, Search};
use crate::angles::wrap_to_pi;
use crate::kinematics::planar_joint_positions;

/// The largest resolution `N` per joint (`N² ≤ 1 048 576` cells).
pub const MAX_RESOLUTION: usize = 1024;

/// An obstacle in the workspace plane.
#[derive(Clone, Debug, PartialEq)]
pub enum Obstacle {
    /// The closed disc of centre `center` and radius `radius > 0`.
    Circle {
        /// Centre `(x, y)`.
        center: (f64, f64),
        /// Radius.
        radius: f64,
    },
    /// A closed convex polygon: at least 3 vertices in order (either orientation), no three
    /// consecutive ones collinear.
    Polygon(Vec<(f64, f64)>),
}

/// Why a C-space or a query on it was rejected.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CSpaceError {
    /// `N` outside `2 … MAX_RESOLUTION`.
    #[error("the resolution must be between 2 and {MAX_RESOLUTION} cells per joint, got {0}")]
    BadResolution(usize),
    /// A link length that is not positive and finite.
    #[error("link {index} has length {value}, but lengths must be positive finite numbers")]
    BadLength {
        /// 1-based link number.
        index: usize,
        /// The value given.
        value: f64,
    },
    /// An obstacle that is not a valid circle or convex polygon.
    #[error("obstacle {index} is invalid: {reason}")]
    BadObstacle {
        /// 0-based position in the list.
        index: usize,
        /// What is wrong.
        reason: &'static str,
    },
    /// A joint angle that is not finite.
    #[error("joint angle {0} is not a finite number")]
    BadAngle(f64),
    /// The start or goal configuration is in a C-obstacle cell.
    #[error("configuration ({0}, {1}) is in collision")]
    InCollision(f64, f64),
}

fn check_obstacle(index: usize, o: &Obstacle) -> Result<(), CSpaceError> {
    let bad = |reason| Err(CSpaceError::BadObstacle { index, reason });
    match o {
        Obstacle::Circle { center, radius } => {
            if !(center.0.is_finite() && center.1.is_finite()) {
                return bad("the centre is not finite");
            }
            if !(radius.is_finite() && *radius > 0.0) {
                return bad("the radius must be positive and finite");
            }
        }
        Obstacle::Polygon(v) => {
            if v.len() < 3 {
                return bad("a polygon needs at least 3 vertices");
            }
            if v.iter().any(|p| !(p.0.is_finite() && p.1.is_finite())) {
                return bad("a vertex is not finite");
            }
            let n = v.len();
            let mut orientation: Option<bool> = None;
            let mut turning = 0.0;
            for k in 0..n {
                let (a, b, c) = (v[k], v[(k + 1) % n], v[(k + 2) % n]);
                let (e1, e2) = ((b.0 - a.0, b.1 - a.1), (c.0 - b.0, c.1 - b.1));
                let cross = e1.0 * e2.1 - e1.1 * e2.0;
                let dot = e1.0 * e2.0 + e1.1 * e2.1;
                let positive = cross > 0.0;
                if cross == 0.0 || orientation.is_some_and(|o| o != positive) {
                    return bad("the polygon is not strictly convex");
                }
                orientation = Some(positive);
                turning += cross.atan2(dot);
            }
            if (turning.abs() - TAU).abs() > 1e-6 {
                return bad("the polygon winds more than once");
            }
        }
    }
    Ok(())
}

/// Whether the segment `p → q` meets the obstacle (touching counts).
///
/// Circle: the point of the segment closest to the centre, `p + t(q − p)` with
/// `t = clamp((c − p)·(q − p)/|q − p|², 0, 1)`, is within the radius. Convex polygon: no
/// separating axis among the polygon's edge normals and the segment's normal (the separating axis
/// theorem).
///
/// ```
/// use rbot_core::planning::cspace::{Obstacle, segment_hits};
/// let disc = Obstacle::Circle { center: (1.0, 1.0), radius: 0.5 };
/// assert!(segment_hits((0.0, 1.2), (2.0, 1.2), &disc));
/// assert!(!segment_hits((0.0, 2.0), (2.0, 2.0), &disc));
/// let square = Obstacle::Polygon(vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]);
/// assert!(segment_hits((0.5, 0.5), (0.6, 0.6), &square)); // inside
/// assert!(!segment_hits((1.5, 0.0), (2.5, 1.0), &square));
/// ```
pub fn segment_hits(p: (f64, f64), q: (f64, f64), obstacle: &Obstacle) -> bool {
    match obstacle {
        Obstacle::Circle { center, radius } => {
            let d = (q.0 - p.0, q.1 - p.1);
            let len2 = d.0 * d.0 + d.1 * d.1;
            let t = if len2 > 0.0 {
                (((center.0 - p.0) * d.0 + (center.1 - p.1) * d.1) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let (x, y) = (p.0 + t * d.0 - center.0, p.1 + t * d.1 - center.1);
            x * x + y * y <= radius * radius
        }
        Obstacle::Polygon(v) => {
            let separated = |axis: (f64, f64)| {
                let proj = |a: (f64, f64)| a.0 * axis.0 + a.1 * axis.1;
                let (s0, s1) = (proj(p), proj(q));
                let (smin, smax) = (s0.min(s1), s0.max(s1));
                let (mut pmin, mut pmax) = (f64::INFINITY, f64::NEG_INFINITY);
                for &a in v {
                    let s = proj(a);
                    pmin = pmin.min(s);
                    pmax = pmax.max(s);
                }
                smax < pmin || pmax < smin
            };
            let n = v.len();
            for k in 0..n {
                let (a, b) = (v[k], v[(k + 1) % n]);
                if separated((b.1 - a.1, a.0 - b.0)) {
                    return false;
                }
            }
            !separated((q.1 - p.1, p.0 - q.0))
        }
    }
}

/// The discretised C-space of a 2R arm among workspace obstacles (see the
/// [module documentation](self)).
#[derive(Clone, Debug, PartialEq)]
pub struct CSpace {
    lengths: [f64; 2],
    n: usize,
    obstacles: Vec<Obstacle>,
    blocked: Vec<bool>,
}

impl CSpace {
    /// Builds the C-space: validates the arm, the resolution and the obstacles, then checks every
    /// cell's centre configuration (`N²` collision checks of 2 segments against each obstacle).
    ///
    /// # Errors
    /// [`CSpaceError::BadLength`], [`CSpaceError::BadResolution`], [`CSpaceError::BadObstacle`].
    ///
    /// ```
    /// use rbot_core::planning::cspace::{CSpace, Obstacle};
    /// let wall = Obstacle::Circle { center: (1.5, 0.0), radius: 0.2 };
    /// let c = CSpace::new([1.0, 1.0], 36, vec![wall]).unwrap();
    /// assert!(c.collides(0.0, 0.0));      // stretched along x: the forearm crosses the disc
    /// assert!(!c.collides(1.5, 0.0));
    /// assert!(c.blocked_fraction() > 0.0 && c.blocked_fraction() < 0.5);
    /// ```
    pub fn new(
        lengths: [f64; 2],
        resolution: usize,
        obstacles: Vec<Obstacle>,
    ) -> Result<Self, CSpaceError> {
        for (i, &value) in lengths.iter().enumerate() {
            if !(value.is_finite() && value > 0.0) {
                return Err(CSpaceError::BadLength {
                    index: i + 1,
                    value,
                });
            }
        }
        if !(2..=MAX_RESOLUTION).contains(&resolution) {
            return Err(CSpaceError::BadResolution(resolution));
        }
        for (i, o) in obstacles.iter().enumerate() {
            check_obstacle(i, o)?;
        }
        let mut c = Self {
            lengths,
            n: resolution,
            obstacles,
            blocked: Vec::new(),
        };
        let n = resolution;
        c.blocked = (0..n * n)
            .map(|k| {
                let (t1, t2) = c.centre((k / n, k % n));
                c.collides(t1, t2)
            })
            .collect();
        Ok(c)
    }

    /// The link lengths `(l₁, l₂)`.
    pub fn lengths(&self) -> [f64; 2] {
        self.lengths
    }

    /// The obstacles.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// `N`, cells per joint.
    pub fn resolution(&self) -> usize {
        self.n
    }

    /// `Δ = 2π/N`, the width of a cell in radians.
    pub fn cell_size(&self) -> f64 {
        TAU / self.n as f64
    }

    /// The centre `−π + (i + ½)Δ` of cell `i` on one axis.
    pub fn angle_of(&self, i: usize) -> f64 {
        -PI + (i as f64 + 0.5) * self.cell_size()
    }

    /// The cell `i` of one joint angle: `θ` is wrapped to `(−π, π]` and
    /// `i = ⌈(θ + π)/Δ⌉ − 1`; `None` for a non-finite angle.
    pub fn cell_of_angle(&self, theta: f64) -> Option<usize> {
        let t = wrap_to_pi(theta);
        if t.is_nan() {
            return None;
        }
        let k = ((t + PI) / self.cell_size()).ceil();
        #[allow(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "k is in [0, N] for t in (−π, π], and clamped"
        )]
        let i = (k as usize).saturating_sub(1).min(self.n - 1);
        Some(i)
    }

    /// The cell `(i, j)` of a configuration.
    pub fn cell_of(&self, theta1: f64, theta2: f64) -> Option<(usize, usize)> {
        Some((self.cell_of_angle(theta1)?, self.cell_of_angle(theta2)?))
    }

    /// The centre configuration of a cell.
    pub fn centre(&self, (i, j): (usize, usize)) -> (f64, f64) {
        (self.angle_of(i), self.angle_of(j))
    }

    /// Whether the cell is a C-obstacle (its centre configuration collides); `true` outside.
    pub fn is_blocked(&self, (i, j): (usize, usize)) -> bool {
        i >= self.n || j >= self.n || self.blocked[i * self.n + j]
    }

    /// The fraction of cells that are C-obstacles.
    pub fn blocked_fraction(&self) -> f64 {
        self.blocked.iter().filter(|&&b| b).count() as f64 / self.blocked.len() as f64
    }

    /// The base, elbow and tip at a configuration.
    pub fn arm_points(&self, theta1: f64, theta2: f64) -> [(f64, f64); 3] {
        let p = planar_joint_positions(&self.lengths, &[theta1, theta2]);
        [p[0], p[1], p[2]]
    }

    /// The direct collision check: whether either link at `(θ₁, θ₂)` meets an obstacle.
    pub fn collides(&self, theta1: f64, theta2: f64) -> bool {
        let [base, elbow, tip] = self.arm_points(theta1, theta2);
        self.obstacles
            .iter()
            .any(|o| segment_hits(base, elbow, o) || segment_hits(elbow, tip, o))
    }

    /// The problem of going from the cell of `start` to the cell of `goal`.
    ///
    /// # Errors
    /// [`CSpaceError::BadAngle`] or [`CSpaceError::InCollision`] (the cell of the start or goal is a
    /// C-obstacle).
    pub fn problem(
        &self,
        start: (f64, f64),
        goal: (f64, f64),
        connectivity: Connectivity,
    ) -> Result<CSpaceProblem<'_>, CSpaceError> {
        let mut cells = [(0, 0); 2];
        for (k, q) in [start, goal].into_iter().enumerate() {
            for t in [q.0, q.1] {
                if !t.is_finite() {
                    return Err(CSpaceError::BadAngle(t));
                }
            }
            let Some(cell) = self.cell_of(q.0, q.1) else {
                return Err(CSpaceError::BadAngle(q.0));
            };
            if self.is_blocked(cell) {
                return Err(CSpaceError::InCollision(q.0, q.1));
            }
            cells[k] = cell;
        }
        Ok(CSpaceProblem {
            space: self,
            start: cells[0].0 * self.n + cells[0].1,
            goal: cells[1],
            connectivity,
        })
    }

    /// Plans from `start` to `goal` in C-space with `algorithm`; `Ok(None)` if no free path of
    /// cells joins them.
    ///
    /// # Errors
    /// As [`CSpace::problem`].
    ///
    /// ```
    /// use rbot_core::planning::cspace::{CSpace, Obstacle};
    /// use rbot_core::planning::{grid::Connectivity, Algorithm, Heuristic};
    /// let post = Obstacle::Circle { center: (0.0, 1.5), radius: 0.3 };
    /// let c = CSpace::new([1.0, 1.0], 64, vec![post]).unwrap();
    /// let path = c.plan((0.0, 0.0), (3.0, 0.0), Connectivity::EightNoCornerCut,
    ///     Algorithm::AStar(Heuristic::Octile)).unwrap().unwrap();
    /// assert!(path.angles.iter().all(|&(a, b)| !c.collides(a, b)));
    /// ```
    pub fn plan(
        &self,
        start: (f64, f64),
        goal: (f64, f64),
        connectivity: Connectivity,
        algorithm: Algorithm,
    ) -> Result<Option<CSpacePath>, CSpaceError> {
        let problem = self.problem(start, goal, connectivity)?;
        let plan = Search::new(&problem, algorithm).run_to_plan();
        Ok(plan.map(|p| {
            let cells: Vec<(usize, usize)> =
                p.states.iter().map(|&k| (k / self.n, k % self.n)).collect();
            let angles: Vec<(f64, f64)> = cells.iter().map(|&c| self.centre(c)).collect();
            let (elbows, tips) = angles
                .iter()
                .map(|&(a, b)| {
                    let [_, e, t] = self.arm_points(a, b);
                    (e, t)
                })
                .unzip();
            CSpacePath {
                cells,
                angles,
                elbows,
                tips,
                cost: p.cost,
            }
        }))
    }
}

/// A C-space path, with its configurations mapped back to the workspace.
#[derive(Clone, Debug, PartialEq)]
pub struct CSpacePath {
    /// The cells `(i, j)` from start to goal.
    pub cells: Vec<(usize, usize)>,
    /// The centre configuration `(θ₁, θ₂)` of each cell, each angle in `(−π, π]` (a step across the
    /// ±π boundary shows as a jump of almost 2π).
    pub angles: Vec<(f64, f64)>,
    /// The elbow position at each configuration.
    pub elbows: Vec<(f64, f64)>,
    /// The tip position at each configuration.
    pub tips: Vec<(f64, f64)>,
    /// The joint-space length of the path, radians (`Δ` per orthogonal step, `√2 Δ` per diagonal).
    pub cost: f64,
}

/// Planning between two cells of a [`CSpace`]; states are `i·N + j`, actions are the cell offsets
/// `(di, dj) ∈ {−1, 0, 1}²`.
#[derive(Clone, Copy, Debug)]
pub struct CSpaceProblem<'c> {
    space: &'c CSpace,
    start: usize,
    goal: (usize, usize),
    connectivity: Connectivity,
}

impl CSpaceProblem<'_> {
    #[inline]
    fn neighbours(&self, x: usize, mut visit: impl FnMut((i8, i8), usize, f64)) {
        let n = self.space.n;
        let d = self.space.cell_size();
        let blocked = &self.space.blocked;
        let (i, j) = (x / n, x % n);
        let (ip, im) = ((i + 1) % n, (i + n - 1) % n);
        let (jp, jm) = ((j + 1) % n, (j + n - 1) % n);
        let free = |a: usize, b: usize| !blocked[a * n + b];
        let (fu, fd, fl, fr) = (free(im, j), free(ip, j), free(i, jm), free(i, jp));
        for (ok, a, b, m) in [
            (fu, im, j, (-1, 0)),
            (fd, ip, j, (1, 0)),
            (fl, i, jm, (0, -1)),
            (fr, i, jp, (0, 1)),
        ] {
            if ok {
                visit(m, a * n + b, d);
            }
        }
        if self.connectivity == Connectivity::Four {
            return;
        }
        for (a, b, ca, cb, m) in [
            (im, jm, fu, fl, (-1, -1)),
            (im, jp, fu, fr, (-1, 1)),
            (ip, jm, fd, fl, (1, -1)),
            (ip, jp, fd, fr, (1, 1)),
        ] {
            if free(a, b) && self.connectivity.diagonal_allowed(ca, cb) {
                visit(m, a * n + b, SQRT_2 * d);
            }
        }
    }
}

impl Problem for CSpaceProblem<'_> {
    type Action = (i8, i8);

    fn state_count(&self) -> usize {
        self.space.n * self.space.n
    }

    fn initial(&self) -> usize {
        self.start
    }

    fn is_goal(&self, x: usize) -> bool {
        x == self.goal.0 * self.space.n + self.goal.1
    }

    fn actions(&self, x: usize, mut visit: impl FnMut((i8, i8), f64)) {
        self.neighbours(x, |m, _, cost| visit(m, cost));
    }

    fn apply(&self, x: usize, (di, dj): (i8, i8)) -> usize {
        let n = self.space.n;
        let wrap = |k: usize, d: i8| (k + n).wrapping_add_signed(isize::from(d)) % n;
        wrap(x / n, di) * n + wrap(x % n, dj)
    }

    fn successors(&self, x: usize, mut visit: impl FnMut(usize, f64)) {
        self.neighbours(x, |_, y, cost| visit(y, cost));
    }

    fn heuristic(&self, x: usize, h: Heuristic) -> f64 {
        let n = self.space.n;
        let around = |a: usize, b: usize| {
            let d = a.abs_diff(b);
            d.min(n - d) as f64
        };
        let (i, j) = (x / n, x % n);
        self.space.cell_size() * h.of_offset(around(i, self.goal.0), around(j, self.goal.1))
    }

    fn goal_states(&self) -> Option<Vec<usize>> {
        Some(vec![self.goal.0 * self.space.n + self.goal.1])
    }

    /// The moves are symmetric with costs that depend on the step only: the predecessors are the
    /// successors.
    fn predecessors(&self, x: usize, visit: impl FnMut(usize, f64)) {
        self.successors(x, visit);
    }
}
