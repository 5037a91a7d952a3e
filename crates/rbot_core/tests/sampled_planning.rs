//! The planning checks of `common::planning` on seeded random grids: runs natively and, through
//! `wasm-pack test --headless --chrome`, in a real browser (where proptest is not used).

#![cfg_attr(
    target_arch = "wasm32",
    allow(
        clippy::unwrap_used,
        clippy::missing_assert_message,
        reason = "clippy does not see wasm_bindgen_test functions as tests, where these are allowed"
    )
)]

mod common;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

use common::SplitMix64;
use common::planning::{self as checks, algorithms, random_case};
use rbot_core::planning::cspace::CSpace;
use rbot_core::planning::grid::Connectivity;
use rbot_core::planning::maze;
use rbot_core::planning::{Algorithm, Heuristic};

const SAMPLES: usize = 30;

fn for_samples(seed: u64, mut check: impl FnMut(&mut SplitMix64) -> Result<(), String>) {
    let mut rng = SplitMix64::new(seed);
    for k in 0..SAMPLES {
        if let Err(e) = check(&mut rng) {
            panic!("sample {k} (seed {seed}): {e}");
        }
    }
}

#[test]
fn paths_exist_exactly_when_reachable_and_are_optimal() {
    for_samples(201, |rng| {
        let weighted = rng.int(0, 1) == 1;
        let (g, s, t) = random_case(rng, 9, weighted);
        for conn in Connectivity::ALL {
            for alg in algorithms(conn) {
                checks::check_path(&g, s, t, conn, alg)?;
            }
        }
        Ok(())
    });
}

#[test]
fn statuses_follow_the_queue_and_stepping_equals_running() {
    for_samples(202, |rng| {
        let (g, s, t) = random_case(rng, 7, true);
        for conn in Connectivity::ALL {
            for alg in algorithms(conn) {
                checks::check_grid_stepping(&g, s, t, conn, alg)?;
            }
        }
        Ok(())
    });
}

#[test]
fn mazes_are_perfect() {
    for_samples(203, |rng| {
        let (rows, cols) = (rng.int(3, 41), rng.int(3, 41));
        checks::check_maze(&maze::generate(rows, cols, rng.next_u64()))
    });
}

#[test]
fn cspace_cells_agree_with_direct_collision_checks() {
    for_samples(204, |rng| {
        let (lengths, obstacles) = checks::random_scene(rng);
        let c = CSpace::new(lengths, rng.int(2, 120), obstacles).map_err(|e| e.to_string())?;
        for _ in 0..40 {
            let q = (rng.uniform(-7.0, 7.0), rng.uniform(-7.0, 7.0));
            checks::check_cspace_cell(&c, q)?;
        }
        Ok(())
    });
}

#[test]
fn cspace_plans_are_valid_and_optimal() {
    for_samples(205, |rng| {
        let (lengths, obstacles) = checks::random_scene(rng);
        let c = CSpace::new(lengths, rng.int(4, 12), obstacles).map_err(|e| e.to_string())?;
        let pi = std::f64::consts::PI;
        let start = (rng.uniform(-pi, pi), rng.uniform(-pi, pi));
        let goal = (rng.uniform(-pi, pi), rng.uniform(-pi, pi));
        for alg in [
            Algorithm::Dijkstra,
            Algorithm::AStar(Heuristic::Octile),
            Algorithm::BidirectionalBreadthFirst,
        ] {
            checks::check_cspace_plan(&c, start, goal, Connectivity::EightNoCornerCut, alg)?;
        }
        Ok(())
    });
}
