//! The planning workload timed natively (criterion, `benches/planning.rs`) and in wasm under node
//! (`crates/rbot_bench_wasm`): this one file is included by both with `#[path]`, so both measure
//! exactly the same code on the same grid.
//!
//! The grid is `Grid::random(SIDE, SIDE, WALL_FRACTION, SEED)` with the two corners made free; the
//! first workload is one A* search (octile heuristic, no corner cutting) from `(0, 0)` to
//! `(SIDE − 1, SIDE − 1)`. With this seed a path exists. The second rebuilds the 2R arm's C-space at
//! 256 × 256 cells among three obstacles.

use std::hint::black_box;

use rbot_core::planning::cspace::{CSpace, Obstacle};
use rbot_core::planning::grid::{Connectivity, Grid};
use rbot_core::planning::{Algorithm, Heuristic, Outcome, Search};

/// Rows and columns of the grid.
pub const SIDE: usize = 1000;
/// Probability that a cell is a wall.
pub const WALL_FRACTION: f64 = 0.2;
/// The seed of the grid (one for which the corners are connected).
pub const SEED: u64 = 1;
/// The connectivity searched.
pub const CONNECTIVITY: Connectivity = Connectivity::EightNoCornerCut;

/// The grid, built once.
pub struct PlanningInputs {
    /// The seeded grid with free corners.
    pub grid: Grid,
}

impl PlanningInputs {
    /// Builds the grid.
    pub fn new() -> Self {
        let mut grid = Grid::random(SIDE, SIDE, WALL_FRACTION, SEED);
        grid.set((0, 0), Some(1));
        grid.set((SIDE - 1, SIDE - 1), Some(1));
        Self { grid }
    }
}

impl Default for PlanningInputs {
    fn default() -> Self {
        Self::new()
    }
}

/// One rbot_core A* search corner to corner: `(cost, expansions)`.
pub fn astar(inputs: &PlanningInputs) -> (f64, usize) {
    let Ok(problem) = inputs
        .grid
        .problem((0, 0), (SIDE - 1, SIDE - 1), CONNECTIVITY)
    else {
        return (f64::NAN, 0);
    };
    let mut search = Search::new(black_box(&problem), Algorithm::AStar(Heuristic::Octile));
    let cost = match search.run() {
        Outcome::Found { cost, .. } => cost,
        Outcome::NotFound => f64::INFINITY,
    };
    (cost, search.expansions())
}

/// Cells per joint of the C-space workload (the `configuration_space` lesson's finest setting).
pub const CSPACE_RESOLUTION: usize = 256;

/// The obstacles of the C-space workload: two circles and a square, like the lesson's presets.
pub fn cspace_obstacles() -> Vec<Obstacle> {
    vec![
        Obstacle::Circle {
            center: (1.2, 0.9),
            radius: 0.3,
        },
        Obstacle::Circle {
            center: (-0.7, -1.2),
            radius: 0.35,
        },
        Obstacle::Polygon(vec![(-1.6, 0.4), (-1.1, 0.4), (-1.1, 0.9), (-1.6, 0.9)]),
    ]
}

/// One rebuild of the 2R arm's C-space at [`CSPACE_RESOLUTION`]² cells (what the lesson does on every
/// frame of an obstacle drag): the blocked fraction, to keep the work observable.
pub fn cspace_rebuild() -> f64 {
    CSpace::new([1.0, 1.0], CSPACE_RESOLUTION, black_box(cspace_obstacles()))
        .map_or(f64::NAN, |c| c.blocked_fraction())
}

/// One timed planning workload.
pub struct PlanningWorkload {
    /// Criterion's benchmark id.
    pub name: &'static str,
    /// One search.
    pub run: fn(&PlanningInputs),
}

/// The planning workloads.
pub const PLANNING_WORKLOADS: [PlanningWorkload; 2] = [
    PlanningWorkload {
        name: "astar_octile_1000",
        run: |x| {
            black_box(astar(x));
        },
    },
    PlanningWorkload {
        name: "cspace_256",
        run: |_| {
            black_box(cspace_rebuild());
        },
    },
];
