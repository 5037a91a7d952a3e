//! The planning checks of `common::planning` on seeded random grids: runs natively and, through
//! `wasm-pack test --headless --chrome`, in a real browser (where proptest is not used).

use crate::common;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use common::SplitMix64;
use common::planning::{self as checks, algorithms, random_case};
use rbot_core::planning::cspace::CSpace;
use rbot_core::planning::grid::Connectivity;
use rbot_core::planning::maze;
use rbot_core::planning::{Algorithm, Heuristic};

const SAMPLES: usize = 30;

fn for_samples(seed: u64, check: impl FnMut(&mut SplitMix64) -> Result<(), String>) {
    common::for_samples(seed, SAMPLES, check);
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

/// On random scenes, every path a sampling planner returns joins start and goal by free motions,
/// and the same seed gives the same path.
#[test]
fn sampling_planners_return_free_reproducible_paths() {
    use rbot_core::planning::sampling::{
        ArmSpace, Plane, SampleSpace, SampledPath, SamplingParams, prm, rrt, rrt_connect,
    };
    fn valid<S: SampleSpace>(space: &S, s: (f64, f64), g: (f64, f64), p: &SampledPath) -> bool {
        p.points.first() == Some(&s)
            && p.points.last() == Some(&g)
            && p.points
                .windows(2)
                .all(|w| space.motion_is_free(w[0], w[1]))
    }
    let mut rng = SplitMix64::new(206);
    for k in 0..6 {
        let (lengths, obstacles) = checks::random_scene(&mut rng);
        let params = SamplingParams {
            max_samples: 400,
            step: 0.3,
            goal_tolerance: 0.3,
            seed: rng.next_u64(),
            ..SamplingParams::default()
        };
        let plane = Plane {
            min: (-3.0, -3.0),
            max: (3.0, 3.0),
            obstacles: obstacles.clone(),
        };
        let arm = ArmSpace {
            lengths,
            obstacles,
            check_step: 0.05,
        };
        let pi = std::f64::consts::PI;
        let s = (rng.uniform(-pi, pi), rng.uniform(-pi, pi));
        let g = (rng.uniform(-pi, pi), rng.uniform(-pi, pi));
        for planner in [rrt::<Plane>, rrt_connect::<Plane>, prm::<Plane>] {
            if let Some(p) = planner(&plane, s, g, &params) {
                assert!(valid(&plane, s, g, &p), "sample {k}: plane path invalid");
                assert_eq!(
                    Some(p),
                    planner(&plane, s, g, &params),
                    "sample {k}: seeded"
                );
            }
        }
        for planner in [rrt::<ArmSpace>, rrt_connect::<ArmSpace>, prm::<ArmSpace>] {
            if let Some(p) = planner(&arm, s, g, &params) {
                assert!(valid(&arm, s, g, &p), "sample {k}: arm path invalid");
            }
        }
    }
}
