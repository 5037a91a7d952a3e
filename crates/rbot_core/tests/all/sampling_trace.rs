//! `planning::sampling::trace` replays the planners exactly: the same path as `rrt`, `rrt_connect`
//! and `prm` for the same seed, and a growth history whose edges join recorded nodes in order.

#![allow(
    clippy::unwrap_used,
    clippy::missing_assert_message,
    reason = "the shared check below is test code, called by the #[test] functions"
)]

use rbot_core::planning::cspace::Obstacle;
use rbot_core::planning::sampling::{
    ArmSpace, Plane, Planner, SampleSpace, SamplingParams, prm, rrt, rrt_connect, trace,
};

fn plane() -> Plane {
    Plane {
        min: (0.0, 0.0),
        max: (10.0, 10.0),
        obstacles: vec![
            Obstacle::Circle {
                center: (4.0, 5.0),
                radius: 1.5,
            },
            Obstacle::Polygon(vec![(6.0, 1.0), (8.0, 1.0), (8.0, 6.0), (6.0, 6.0)]),
        ],
    }
}

fn check<S: SampleSpace>(space: &S, start: (f64, f64), goal: (f64, f64), seed: u64) {
    let params = SamplingParams {
        max_samples: 400,
        step: 0.5,
        goal_tolerance: 0.5,
        seed,
        ..SamplingParams::default()
    };
    for planner in [Planner::Rrt, Planner::RrtConnect, Planner::Prm] {
        let t = trace(planner, space, start, goal, &params).unwrap();
        let direct = match planner {
            Planner::Rrt => rrt(space, start, goal, &params),
            Planner::RrtConnect => rrt_connect(space, start, goal, &params),
            Planner::Prm => prm(space, start, goal, &params),
        };
        assert_eq!(t.path, direct, "{planner:?} seed {seed}");
        assert_eq!(t.path.is_some(), t.found_at.is_some());
        if let Some(k) = t.found_at {
            assert!(k >= 1 && k <= t.steps);
        }
        // Steps never decrease along the insertion order, and every edge is free and joins nodes.
        assert!(t.edges.windows(2).all(|w| w[0].step <= w[1].step));
        assert!(t.nodes.windows(2).all(|w| w[0].step <= w[1].step));
        for e in &t.edges {
            assert!(space.motion_is_free(e.from, e.to));
            assert!(t.nodes.iter().any(|n| n.point == e.to));
        }
        if planner != Planner::Prm {
            // A tree: one edge per node that is not a root.
            let roots = if planner == Planner::Rrt { 1 } else { 2 };
            assert_eq!(t.edges.len() + roots, t.nodes.len());
        }
    }
}

#[test]
fn traces_match_the_planners_in_the_plane() {
    for seed in [1, 2, 3, 42] {
        check(&plane(), (1.0, 1.0), (9.0, 9.0), seed);
    }
}

#[test]
fn traces_match_the_planners_on_the_arm_torus() {
    let arm = ArmSpace {
        lengths: [1.0, 1.0],
        obstacles: vec![Obstacle::Circle {
            center: (0.0, 1.5),
            radius: 0.3,
        }],
        check_step: 0.02,
    };
    for seed in [1, 5] {
        check(&arm, (0.0, 0.0), (3.0, 0.0), seed);
    }
}

#[test]
fn invalid_input_gives_no_trace() {
    let p = plane();
    let params = SamplingParams::default();
    assert!(trace(Planner::Rrt, &p, (4.0, 5.0), (9.0, 9.0), &params).is_none());
    let bad = SamplingParams {
        step: 0.0,
        ..params
    };
    assert!(trace(Planner::Prm, &p, (1.0, 1.0), (9.0, 9.0), &bad).is_none());
}
