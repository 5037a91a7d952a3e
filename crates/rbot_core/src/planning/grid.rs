//! Occupancy grids: parsing, seeded random grids, neighbours under four connectivities, and
//! shortest paths with any [`Algorithm`].
//!
//! ## Cells and text
//! A grid has `rows × cols` cells `(row, col)`, row 0 first (the first line of the text), column 0
//! leftmost; the state index of a cell is `row · cols + col`. In the text, one line per row:
//! `.` is a free cell, `#` a wall, and a digit `1`–`9` a free cell with that *weight* (`.` is weight
//! 1). Line ends may be `\n` or `\r\n`; empty lines at the end are ignored. Every row must have the
//! same length, and the grid is at most [`MAX_SIDE`] × [`MAX_SIDE`] and [`MAX_CELLS`] cells.
//!
//! ## Moves and costs
//! A move goes to one of the 8 neighbouring cells; the target cell must be inside the grid and free.
//! An orthogonal move costs `1`, a diagonal one `√2`, each multiplied by the weight of the *target*
//! cell (so entering a `3` costs 3 or 3√2). A diagonal move cuts past the two cells orthogonally
//! adjacent to both ends; [`Connectivity`] says how many of them must be free. The moves are
//! symmetric: if `a → b` is allowed so is `b → a` (with the weight of `a`).
//!
//! ## Heuristics
//! [`Heuristic`]s are evaluated on the offset `(Δrow, Δcol)` to the goal cell, in units of one
//! orthogonal step. Weights are at least 1, so each heuristic that is admissible on the unweighted
//! grid stays admissible: Manhattan on [`Connectivity::Four`] only; Euclidean, Octile, Chebyshev and
//! Zero on every connectivity.

use std::fmt;

use super::{Algorithm, Heuristic, Problem, Search, SplitMix64};

/// The largest number of rows or columns of a [`Grid`].
pub const MAX_SIDE: usize = 4096;

/// The largest number of cells of a [`Grid`] (4 Mi = 2048 × 2048).
pub const MAX_CELLS: usize = 1 << 22;

/// Why a grid, or a start or goal cell on it, was rejected. Rows and columns are 0-based, as cells are.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum GridError {
    /// The text has no rows (or the size asked for is zero).
    #[error("the grid is empty")]
    Empty,
    /// More than [`MAX_SIDE`] rows or columns, or more than [`MAX_CELLS`] cells.
    #[error(
        "a grid of {rows} × {cols} is too large (at most {MAX_SIDE} rows, {MAX_SIDE} columns and {MAX_CELLS} cells)"
    )]
    TooLarge {
        /// Rows asked for (as far as counted).
        rows: usize,
        /// Columns asked for.
        cols: usize,
    },
    /// A row whose length differs from the first row's.
    #[error("row {row} has {found} cells but row 0 has {expected}")]
    Ragged {
        /// The offending row.
        row: usize,
        /// The length of row 0.
        expected: usize,
        /// Its length.
        found: usize,
    },
    /// A character other than `.`, `#` and `1`–`9`.
    #[error("unexpected character {ch:?} at row {row}, column {col} (use '.', '#' or a digit 1-9)")]
    BadChar {
        /// Its row.
        row: usize,
        /// Its column (in characters).
        col: usize,
        /// The character.
        ch: char,
    },
    /// A start or goal cell outside the grid.
    #[error("cell {cell:?} is outside the {rows} × {cols} grid")]
    OutOfBounds {
        /// The cell given.
        cell: (usize, usize),
        /// Rows of the grid.
        rows: usize,
        /// Columns of the grid.
        cols: usize,
    },
    /// A start or goal cell on a wall.
    #[error("cell {cell:?} is a wall")]
    Wall {
        /// The cell given.
        cell: (usize, usize),
    },
}

/// Which diagonal moves are allowed. A diagonal move from `(r, c)` to `(r + dr, c + dc)` cuts past
/// the corner cells `(r + dr, c)` and `(r, c + dc)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Connectivity {
    /// Orthogonal moves only.
    Four,
    /// Diagonals only when both corner cells are free (no corner cutting).
    EightNoCornerCut,
    /// Diagonals when at least one corner cell is free (squeezing between two walls is not allowed).
    EightAtMostOneObstacle,
    /// Diagonals whatever the corner cells are.
    EightAlways,
}

impl Connectivity {
    /// All four.
    pub const ALL: [Self; 4] = [
        Self::Four,
        Self::EightNoCornerCut,
        Self::EightAtMostOneObstacle,
        Self::EightAlways,
    ];

    /// Whether diagonal moves exist at all.
    pub fn has_diagonals(self) -> bool {
        self != Self::Four
    }

    /// Whether a diagonal move is allowed given whether its two corner cells are free.
    #[inline]
    pub fn diagonal_allowed(self, corner_a_free: bool, corner_b_free: bool) -> bool {
        match self {
            Self::Four => false,
            Self::EightNoCornerCut => corner_a_free && corner_b_free,
            Self::EightAtMostOneObstacle => corner_a_free || corner_b_free,
            Self::EightAlways => true,
        }
    }
}

/// A move to a neighbouring cell: the action of a [`GridProblem`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Move {
    /// Row change, −1, 0 or 1.
    pub dr: i8,
    /// Column change, −1, 0 or 1.
    pub dc: i8,
}

/// An occupancy grid with optional cell weights (see the [module documentation](self)).
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Grid {
    rows: usize,
    cols: usize,
    /// 0 for a wall, else the weight 1–9, row-major.
    cells: Vec<u8>,
}

impl fmt::Debug for Grid {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "Grid {} × {}:", self.rows, self.cols)?;
        f.write_str(&self.to_text())
    }
}

impl fmt::Display for Grid {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_text())
    }
}

fn check_size(rows: usize, cols: usize) -> Result<(), GridError> {
    if rows == 0 || cols == 0 {
        return Err(GridError::Empty);
    }
    if rows > MAX_SIDE || cols > MAX_SIDE || rows * cols > MAX_CELLS {
        return Err(GridError::TooLarge { rows, cols });
    }
    Ok(())
}

impl Grid {
    /// A grid of free cells (weight 1).
    ///
    /// # Errors
    /// [`GridError::Empty`] for a zero size, [`GridError::TooLarge`] above the bounds.
    pub fn new(rows: usize, cols: usize) -> Result<Self, GridError> {
        check_size(rows, cols)?;
        Ok(Self {
            rows,
            cols,
            cells: vec![1; rows * cols],
        })
    }

    /// Reads a grid from text: one line per row, `.` free, `#` wall, `1`–`9` free with that weight.
    ///
    /// # Errors
    /// [`GridError::Empty`] (no rows, or an empty first row), [`GridError::BadChar`] (with its row,
    /// column and character), [`GridError::Ragged`], [`GridError::TooLarge`].
    ///
    /// ```
    /// use rbot_core::planning::grid::{Grid, GridError};
    /// let g = Grid::parse("..#\n.3.\n").unwrap();
    /// assert_eq!((g.rows(), g.cols()), (2, 3));
    /// assert!(!g.is_free((0, 2)));
    /// assert_eq!(g.weight((1, 1)), Some(3));
    /// assert_eq!(Grid::parse("..\n.x"), Err(GridError::BadChar { row: 1, col: 1, ch: 'x' }));
    /// ```
    pub fn parse(text: &str) -> Result<Self, GridError> {
        let lines: Vec<&str> = text.lines().collect();
        let used = lines
            .iter()
            .rposition(|l| !l.is_empty())
            .map_or(0, |i| i + 1);
        let lines = &lines[..used];
        let Some(first) = lines.first() else {
            return Err(GridError::Empty);
        };
        let cols = first.chars().count();
        if cols == 0 {
            return Err(GridError::Empty);
        }
        if lines.len() > MAX_SIDE || cols > MAX_SIDE || lines.len() * cols > MAX_CELLS {
            return Err(GridError::TooLarge {
                rows: lines.len(),
                cols,
            });
        }
        let mut cells = Vec::with_capacity(lines.len() * cols);
        for (row, line) in lines.iter().enumerate() {
            let mut found = 0;
            for (col, ch) in line.chars().enumerate() {
                let cell = match ch {
                    '.' => 1,
                    '#' => 0,
                    '1'..='9' => ch as u8 - b'0',
                    _ => return Err(GridError::BadChar { row, col, ch }),
                };
                if col < cols {
                    cells.push(cell);
                }
                found += 1;
            }
            if found != cols {
                return Err(GridError::Ragged {
                    row,
                    expected: cols,
                    found,
                });
            }
        }
        Ok(Self {
            rows: lines.len(),
            cols,
            cells,
        })
    }

    /// A seeded random grid: each cell is a wall with probability `wall_fraction` (clamped to
    /// `[0, 1]`, `NaN` read as 0), independently, from a SplitMix64 stream seeded with `seed` (the
    /// same on every platform). The size is clamped to `1 … MAX_SIDE` per side, and the rows are
    /// reduced until the grid has at most [`MAX_CELLS`] cells.
    ///
    /// ```
    /// use rbot_core::planning::grid::Grid;
    /// let a = Grid::random(20, 30, 0.25, 7);
    /// assert_eq!(a, Grid::random(20, 30, 0.25, 7));
    /// assert_eq!((a.rows(), a.cols()), (20, 30));
    /// ```
    pub fn random(rows: usize, cols: usize, wall_fraction: f64, seed: u64) -> Self {
        let cols = cols.clamp(1, MAX_SIDE);
        let rows = rows.clamp(1, MAX_SIDE).min(MAX_CELLS / cols);
        let p = if wall_fraction.is_nan() {
            0.0
        } else {
            wall_fraction.clamp(0.0, 1.0)
        };
        let mut rng = SplitMix64::new(seed);
        let cells = (0..rows * cols)
            .map(|_| u8::from(rng.unit() >= p))
            .collect();
        Self { rows, cols, cells }
    }

    /// The grid as text in the format [`Grid::parse`] reads (one `\n` after each row).
    pub fn to_text(&self) -> String {
        let mut s = String::with_capacity(self.rows * (self.cols + 1));
        for row in self.cells.chunks(self.cols) {
            for &w in row {
                s.push(match w {
                    0 => '#',
                    1 => '.',
                    w => char::from(b'0' + w),
                });
            }
            s.push('\n');
        }
        s
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Number of cells, `rows · cols`.
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// Always `false`: a grid has at least one cell.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// Whether `cell` is inside the grid.
    pub fn contains(&self, (r, c): (usize, usize)) -> bool {
        r < self.rows && c < self.cols
    }

    /// The state index `row · cols + col` of a cell (not checked).
    #[inline]
    pub fn index(&self, (r, c): (usize, usize)) -> usize {
        r * self.cols + c
    }

    /// The cell `(index / cols, index % cols)` of a state index.
    #[inline]
    pub fn cell(&self, index: usize) -> (usize, usize) {
        (index / self.cols, index % self.cols)
    }

    /// Whether `cell` is inside the grid and free.
    pub fn is_free(&self, cell: (usize, usize)) -> bool {
        self.weight(cell).is_some()
    }

    /// The weight 1–9 of a free cell; `None` for a wall or a cell outside.
    pub fn weight(&self, cell: (usize, usize)) -> Option<u8> {
        if !self.contains(cell) {
            return None;
        }
        let w = self.cells[self.index(cell)];
        (w != 0).then_some(w)
    }

    /// Makes `cell` a wall (`weight = None`) or free with weight `w` clamped to `1 … 9`; does
    /// nothing outside the grid.
    pub fn set(&mut self, cell: (usize, usize), weight: Option<u8>) {
        if self.contains(cell) {
            let i = self.index(cell);
            self.cells[i] = weight.map_or(0, |w| w.clamp(1, 9));
        }
    }

    /// Whether any free cell has a weight other than 1.
    pub fn has_weights(&self) -> bool {
        self.cells.iter().any(|&w| w > 1)
    }

    /// Number of free cells.
    pub fn free_count(&self) -> usize {
        self.cells.iter().filter(|&&w| w != 0).count()
    }

    /// Calls `visit(move, neighbour, cost)` for every move allowed from `cell` (which need not be
    /// free), orthogonal moves first (up, down, left, right), then diagonals.
    pub fn for_each_neighbour(
        &self,
        cell: (usize, usize),
        connectivity: Connectivity,
        mut visit: impl FnMut(Move, (usize, usize), f64),
    ) {
        if self.contains(cell) {
            self.neighbours(self.index(cell), connectivity, |m, y, cost| {
                visit(m, self.cell(y), cost);
            });
        }
    }

    /// The neighbours of index `x` (inside the grid) as `(move, index, cost)`.
    #[inline]
    fn neighbours(
        &self,
        x: usize,
        connectivity: Connectivity,
        mut visit: impl FnMut(Move, usize, f64),
    ) {
        const D: f64 = std::f64::consts::SQRT_2;
        let cols = self.cols;
        let (r, c) = (x / cols, x % cols);
        let w = &self.cells[..];
        let (up, down, left, right) = (r > 0, r + 1 < self.rows, c > 0, c + 1 < cols);
        let fu = up && w[x - cols] != 0;
        let fd = down && w[x + cols] != 0;
        let fl = left && w[x - 1] != 0;
        let fr = right && w[x + 1] != 0;
        if fu {
            visit(Move { dr: -1, dc: 0 }, x - cols, f64::from(w[x - cols]));
        }
        if fd {
            visit(Move { dr: 1, dc: 0 }, x + cols, f64::from(w[x + cols]));
        }
        if fl {
            visit(Move { dr: 0, dc: -1 }, x - 1, f64::from(w[x - 1]));
        }
        if fr {
            visit(Move { dr: 0, dc: 1 }, x + 1, f64::from(w[x + 1]));
        }
        if connectivity == Connectivity::Four {
            return;
        }
        let mut diagonal = |y: usize, a: bool, b: bool, m: Move| {
            if w[y] != 0 && connectivity.diagonal_allowed(a, b) {
                visit(m, y, D * f64::from(w[y]));
            }
        };
        if up && left {
            diagonal(x - cols - 1, fu, fl, Move { dr: -1, dc: -1 });
        }
        if up && right {
            diagonal(x - cols + 1, fu, fr, Move { dr: -1, dc: 1 });
        }
        if down && left {
            diagonal(x + cols - 1, fd, fl, Move { dr: 1, dc: -1 });
        }
        if down && right {
            diagonal(x + cols + 1, fd, fr, Move { dr: 1, dc: 1 });
        }
    }

    /// The search problem from `start` to `goal` on this grid.
    ///
    /// # Errors
    /// [`GridError::OutOfBounds`] or [`GridError::Wall`] for the start (checked first) or the goal.
    pub fn problem(
        &self,
        start: (usize, usize),
        goal: (usize, usize),
        connectivity: Connectivity,
    ) -> Result<GridProblem<'_>, GridError> {
        for cell in [start, goal] {
            if !self.contains(cell) {
                return Err(GridError::OutOfBounds {
                    cell,
                    rows: self.rows,
                    cols: self.cols,
                });
            }
            if !self.is_free(cell) {
                return Err(GridError::Wall { cell });
            }
        }
        Ok(GridProblem {
            grid: self,
            start: self.index(start),
            goal: self.index(goal),
            goal_cell: goal,
            connectivity,
        })
    }
}

/// Planning from one cell to another on a [`Grid`]; states are cell indices `row · cols + col`.
#[derive(Clone, Copy, Debug)]
pub struct GridProblem<'g> {
    grid: &'g Grid,
    start: usize,
    goal: usize,
    goal_cell: (usize, usize),
    connectivity: Connectivity,
}

impl GridProblem<'_> {
    /// The grid.
    pub fn grid(&self) -> &Grid {
        self.grid
    }

    /// The connectivity.
    pub fn connectivity(&self) -> Connectivity {
        self.connectivity
    }
}

impl Problem for GridProblem<'_> {
    type Action = Move;

    fn state_count(&self) -> usize {
        self.grid.len()
    }

    fn initial(&self) -> usize {
        self.start
    }

    #[inline]
    fn is_goal(&self, x: usize) -> bool {
        x == self.goal
    }

    fn actions(&self, x: usize, mut visit: impl FnMut(Move, f64)) {
        self.grid
            .neighbours(x, self.connectivity, |m, _, cost| visit(m, cost));
    }

    /// `f(x, u)`: the cell `u` leads to. A move off the grid leaves the state unchanged.
    fn apply(&self, x: usize, u: Move) -> usize {
        let (r, c) = self.grid.cell(x);
        match (
            r.checked_add_signed(isize::from(u.dr)),
            c.checked_add_signed(isize::from(u.dc)),
        ) {
            (Some(r2), Some(c2)) if self.grid.contains((r2, c2)) => self.grid.index((r2, c2)),
            _ => x,
        }
    }

    #[inline]
    fn successors(&self, x: usize, mut visit: impl FnMut(usize, f64)) {
        self.grid
            .neighbours(x, self.connectivity, |_, y, cost| visit(y, cost));
    }

    #[inline]
    fn heuristic(&self, x: usize, h: Heuristic) -> f64 {
        let cols = self.grid.cols;
        let (r, c) = (x / cols, x % cols);
        let dr = r.abs_diff(self.goal_cell.0) as f64;
        let dc = c.abs_diff(self.goal_cell.1) as f64;
        h.of_offset(dr, dc)
    }

    fn goal_states(&self) -> Option<Vec<usize>> {
        Some(vec![self.goal])
    }

    /// The moves are symmetric, so the predecessors of `x` are its neighbours; entering `x` costs
    /// the step length times the weight of `x`.
    fn predecessors(&self, x: usize, mut visit: impl FnMut(usize, f64)) {
        let wx = f64::from(self.grid.cells[x]);
        self.grid.neighbours(x, self.connectivity, |m, y, _| {
            let step = if m.dr != 0 && m.dc != 0 {
                std::f64::consts::SQRT_2
            } else {
                1.0
            };
            visit(y, step * wx);
        });
    }
}

/// A path on a grid: the cells from start to goal, and its cost.
#[derive(Clone, Debug, PartialEq)]
pub struct Path {
    /// `start, …, goal`; consecutive cells are neighbours under the connectivity used.
    pub cells: Vec<(usize, usize)>,
    /// The sum of the move costs (see the [module documentation](self)).
    pub cost: f64,
}

/// A path from `start` to `goal` found by `algorithm`, or `None` when the goal is unreachable —
/// and also when `start` or `goal` is outside the grid or on a wall (use [`try_shortest_path`] to
/// tell these apart). The path is the shortest one for [`Algorithm::Dijkstra`] and
/// [`Algorithm::AStar`] with an admissible heuristic (see the [module documentation](self)), the
/// one with the fewest moves for the breadth-first policies, and a feasible one otherwise.
///
/// ```
/// use rbot_core::planning::{grid::{self, Connectivity, Grid}, Algorithm, Heuristic};
/// let g = Grid::parse("....\n.##.\n....").unwrap();
/// let p = grid::shortest_path(&g, (0, 0), (2, 3), Connectivity::EightNoCornerCut,
///     Algorithm::AStar(Heuristic::Octile)).unwrap();
/// assert_eq!(p.cells.first(), Some(&(0, 0)));
/// assert_eq!(p.cells.last(), Some(&(2, 3)));
/// assert_eq!(p.cost, 5.0); // no diagonal may cut past a wall's corner
/// let p = grid::shortest_path(&g, (0, 0), (2, 3), Connectivity::EightAlways,
///     Algorithm::AStar(Heuristic::Octile)).unwrap();
/// assert!((p.cost - (3.0 + 2f64.sqrt())).abs() < 1e-12); // one diagonal past a corner
/// assert_eq!(grid::shortest_path(&g, (0, 0), (1, 1), Connectivity::Four, Algorithm::Dijkstra), None);
/// ```
pub fn shortest_path(
    grid: &Grid,
    start: (usize, usize),
    goal: (usize, usize),
    connectivity: Connectivity,
    algorithm: Algorithm,
) -> Option<Path> {
    try_shortest_path(grid, start, goal, connectivity, algorithm)
        .ok()
        .flatten()
}

/// [`shortest_path`] with the start and goal checked.
///
/// # Errors
/// [`GridError::OutOfBounds`] or [`GridError::Wall`] for the start (checked first) or the goal.
pub fn try_shortest_path(
    grid: &Grid,
    start: (usize, usize),
    goal: (usize, usize),
    connectivity: Connectivity,
    algorithm: Algorithm,
) -> Result<Option<Path>, GridError> {
    let problem = grid.problem(start, goal, connectivity)?;
    let plan = Search::new(&problem, algorithm).run_to_plan();
    Ok(plan.map(|p| Path {
        cells: p.states.iter().map(|&x| grid.cell(x)).collect(),
        cost: p.cost,
    }))
}
