//! Property tests (proptest, native only) of the planning module on random small grids, weighted
//! and unweighted, under every connectivity and every algorithm: a path exactly when the goal is
//! reachable (flood fill), optimal costs against Bellman–Ford, fewest steps for breadth-first,
//! statuses consistent with the queue after every event, stepping equal to running, termination on
//! unreachable goals. The same checks run in the browser on seeded samples (`sampled_planning.rs`).

#![cfg(not(target_arch = "wasm32"))]

use crate::common;

use common::SplitMix64;
use common::planning::{self as checks, algorithms};
use proptest::prelude::*;
use rbot_core::planning::cspace::CSpace;
use rbot_core::planning::grid::{Connectivity, Grid};
use rbot_core::planning::maze;
use rbot_core::planning::{Algorithm, Heuristic};

/// A grid of 1–8 × 1–8 cells (about a quarter walls; weights 1, 3, 6 or 9 if `weighted`) with a
/// free start and goal.
fn case(weighted: bool) -> impl Strategy<Value = (Grid, (usize, usize), (usize, usize))> {
    (1usize..=8, 1usize..=8)
        .prop_flat_map(|(rows, cols)| {
            (
                Just(rows),
                Just(cols),
                proptest::collection::vec(0u8..12, rows * cols),
                (0..rows, 0..cols),
                (0..rows, 0..cols),
            )
        })
        .prop_map(move |(rows, cols, codes, start, goal)| {
            let mut text = String::new();
            for r in 0..rows {
                for c in 0..cols {
                    let code = codes[r * cols + c];
                    let free = (r, c) == start || (r, c) == goal;
                    text.push(match code {
                        0..3 if !free => '#',
                        0..9 => '.',
                        _ if weighted => char::from(b'0' + 3 * (code - 8)),
                        _ => '.',
                    });
                }
                text.push('\n');
            }
            (Grid::parse(&text).expect("valid text"), start, goal)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn paths_exist_exactly_when_reachable_and_are_optimal((g, s, t) in case(false)) {
        for conn in Connectivity::ALL {
            for alg in algorithms(conn) {
                prop_assert!(checks::check_path(&g, s, t, conn, alg).is_ok(), "{}", checks::check_path(&g, s, t, conn, alg).unwrap_err());
            }
        }
    }

    #[test]
    fn weighted_paths_are_optimal((g, s, t) in case(true)) {
        for conn in Connectivity::ALL {
            for alg in algorithms(conn) {
                let r = checks::check_path(&g, s, t, conn, alg);
                prop_assert!(r.is_ok(), "{}", r.unwrap_err());
            }
        }
    }

    #[test]
    fn statuses_follow_the_queue_and_stepping_equals_running((g, s, t) in case(true)) {
        for conn in Connectivity::ALL {
            for alg in algorithms(conn) {
                let r = checks::check_grid_stepping(&g, s, t, conn, alg);
                prop_assert!(r.is_ok(), "{}", r.unwrap_err());
            }
        }
    }

    #[test]
    fn grid_text_round_trips((g, _, _) in case(true)) {
        prop_assert_eq!(Grid::parse(&g.to_text()).expect("own text"), g);
    }

    #[test]
    fn cspace_cells_agree_with_direct_collision_checks(seed in any::<u64>(), n in 2usize..200) {
        let mut rng = SplitMix64::new(seed);
        let (lengths, obstacles) = checks::random_scene(&mut rng);
        let c = CSpace::new(lengths, n, obstacles).expect("valid scene");
        for _ in 0..50 {
            let q = (rng.uniform(-7.0, 7.0), rng.uniform(-7.0, 7.0));
            let r = checks::check_cspace_cell(&c, q);
            prop_assert!(r.is_ok(), "{}", r.unwrap_err());
        }
    }

    #[test]
    fn cspace_plans_are_valid_and_optimal(seed in any::<u64>(), n in 4usize..14) {
        let mut rng = SplitMix64::new(seed);
        let (lengths, obstacles) = checks::random_scene(&mut rng);
        let c = CSpace::new(lengths, n, obstacles).expect("valid scene");
        let pi = std::f64::consts::PI;
        let start = (rng.uniform(-pi, pi), rng.uniform(-pi, pi));
        let goal = (rng.uniform(-pi, pi), rng.uniform(-pi, pi));
        for conn in [Connectivity::Four, Connectivity::EightNoCornerCut] {
            for alg in [
                Algorithm::BreadthFirst,
                Algorithm::Dijkstra,
                Algorithm::AStar(Heuristic::Octile),
                Algorithm::WeightedAStar(Heuristic::Euclidean, 2.0),
                Algorithm::BidirectionalBreadthFirst,
            ] {
                let r = checks::check_cspace_plan(&c, start, goal, conn, alg);
                prop_assert!(r.is_ok(), "{}", r.unwrap_err());
            }
        }
    }

    #[test]
    fn mazes_are_perfect(rows in 3usize..40, cols in 3usize..40, seed in any::<u64>()) {
        let r = checks::check_maze(&maze::generate(rows, cols, seed));
        prop_assert!(r.is_ok(), "{}", r.unwrap_err());
    }
}
