//! A* (octile heuristic, no corner cutting) on a seeded 1000 × 1000 grid with 20 % walls, corner to
//! corner: rbot_core's search against the `pathfinding` crate's `astar` on the same grid, with the
//! same moves, costs and heuristic. The rbot_core workload lives in `shared/planning_workloads.rs`,
//! which `crates/rbot_bench_wasm` compiles to wasm for node.
//!
//! `pathfinding` needs a totally ordered cost type; both sides use `f64` costs, wrapped for
//! `pathfinding` in [`native::Cost`] (ordered by `f64::total_cmp`), so the two searches add the
//! same numbers. Run: `cargo bench -p rbot_core --bench planning`, or `cargo xtask bench`.

#![allow(
    missing_docs,
    reason = "criterion's macros generate undocumented items"
)]

#[cfg(not(target_arch = "wasm32"))]
#[path = "shared/planning_workloads.rs"]
mod workloads;

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use std::cell::Cell;
    use std::cmp::Ordering;
    use std::hint::black_box;
    use std::ops::Add;
    use std::time::Duration;

    use criterion::{Criterion, criterion_group};
    use rbot_core::planning::Heuristic;
    use rbot_core::planning::grid::Grid;

    use super::workloads::{CONNECTIVITY, PLANNING_WORKLOADS, PlanningInputs, SIDE, astar};

    /// An `f64` cost with the total order `pathfinding` requires.
    #[derive(Clone, Copy, Debug, Default)]
    pub struct Cost(pub f64);

    impl PartialEq for Cost {
        fn eq(&self, other: &Self) -> bool {
            self.0.total_cmp(&other.0) == Ordering::Equal
        }
    }
    impl Eq for Cost {}
    impl PartialOrd for Cost {
        fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
            Some(self.cmp(other))
        }
    }
    impl Ord for Cost {
        fn cmp(&self, other: &Self) -> Ordering {
            self.0.total_cmp(&other.0)
        }
    }
    impl Add for Cost {
        type Output = Self;
        fn add(self, other: Self) -> Self {
            Self(self.0 + other.0)
        }
    }
    impl num_traits::Zero for Cost {
        fn zero() -> Self {
            Self(0.0)
        }
        fn is_zero(&self) -> bool {
            self.0 == 0.0
        }
    }

    /// `pathfinding::directed::astar::astar` on the same grid: states are cell indices, the
    /// successors are rbot_core's neighbour rule copied into a fixed array (no allocation).
    fn pathfinding_astar(grid: &Grid, expansions: &Cell<usize>) -> Option<f64> {
        let goal = grid.index((SIDE - 1, SIDE - 1));
        let (gr, gc) = grid.cell(goal);
        let result = pathfinding::directed::astar::astar(
            &grid.index((0, 0)),
            |&x| {
                expansions.set(expansions.get() + 1);
                let mut out = [None; 8];
                let mut n = 0;
                grid.for_each_neighbour(grid.cell(x), CONNECTIVITY, |_, y, cost| {
                    out[n] = Some((grid.index(y), Cost(cost)));
                    n += 1;
                });
                out.into_iter().flatten()
            },
            |&x| {
                let (r, c) = grid.cell(x);
                Cost(Heuristic::Octile.of_offset(r.abs_diff(gr) as f64, c.abs_diff(gc) as f64))
            },
            |&x| x == goal,
        );
        result.map(|(_, cost)| cost.0)
    }

    fn planning(c: &mut Criterion) {
        let inputs = PlanningInputs::new();
        let (cost, expansions) = astar(&inputs);
        let count = Cell::new(0);
        let theirs = pathfinding_astar(&inputs.grid, &count);
        eprintln!(
            "planning: rbot_core A* cost {cost:.3} after {expansions} expansions; pathfinding A* cost {:.3} after {} expansions",
            theirs.unwrap_or(f64::NAN),
            count.get()
        );
        assert!(cost.is_finite(), "the seeded grid must have a path");
        assert!(
            theirs.is_some_and(|t| (t - cost).abs() < 1e-6),
            "both find the optimal cost"
        );
        let mut group = c.benchmark_group("planning");
        group
            .warm_up_time(Duration::from_secs(1))
            .measurement_time(Duration::from_secs(6))
            .sample_size(20);
        for w in &PLANNING_WORKLOADS {
            group.bench_function(w.name, |b| b.iter(|| (w.run)(&inputs)));
        }
        group.bench_function("pathfinding_astar_1000", |b| {
            b.iter(|| {
                let count = Cell::new(0);
                black_box(pathfinding_astar(black_box(&inputs.grid), &count));
            });
        });
        group.finish();
    }

    criterion_group!(benches, planning);
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::benches);

/// criterion is native-only; on wasm32 (clippy `--all-targets`) the bench is empty.
#[cfg(target_arch = "wasm32")]
fn main() {}
