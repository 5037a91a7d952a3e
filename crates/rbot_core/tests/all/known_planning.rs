//! Known cases of the planning module, worked out by hand: grid text errors, the four
//! connectivities around corners, costs with weights, unreachable goals, graphs, mazes. Run natively
//! and in the browser.

#![allow(
    clippy::float_cmp,
    reason = "integer-valued path costs are exact in f64"
)]

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use std::f64::consts::SQRT_2;

use rbot_core::planning::cspace::{CSpace, CSpaceError, MAX_RESOLUTION, Obstacle, segment_hits};
use rbot_core::planning::graph::{Graph, GraphError};
use rbot_core::planning::grid::{
    self, Connectivity, Grid, GridError, MAX_CELLS, MAX_SIDE, shortest_path, try_shortest_path,
};
use rbot_core::planning::{self, Algorithm, Heuristic, Outcome, Search, SearchEvent, Status, maze};

#[test]
fn bad_grid_text_gives_the_right_error() {
    assert_eq!(Grid::parse(""), Err(GridError::Empty));
    assert_eq!(Grid::parse("\n\n"), Err(GridError::Empty));
    assert_eq!(
        Grid::parse("...\n.a."),
        Err(GridError::BadChar {
            row: 1,
            col: 1,
            ch: 'a'
        })
    );
    assert_eq!(
        Grid::parse("..0"),
        Err(GridError::BadChar {
            row: 0,
            col: 2,
            ch: '0'
        })
    );
    assert_eq!(
        Grid::parse("...\n..\n..."),
        Err(GridError::Ragged {
            row: 1,
            expected: 3,
            found: 2
        })
    );
    assert_eq!(
        Grid::parse("..\n...."),
        Err(GridError::Ragged {
            row: 1,
            expected: 2,
            found: 4
        })
    );
    let wide = ".".repeat(MAX_SIDE + 1);
    assert_eq!(
        Grid::parse(&wide),
        Err(GridError::TooLarge {
            rows: 1,
            cols: MAX_SIDE + 1
        })
    );
    let square = format!("{}\n", ".".repeat(2049)).repeat(2049);
    const { assert!(2049 * 2049 > MAX_CELLS) };
    assert!(matches!(
        Grid::parse(&square),
        Err(GridError::TooLarge { .. })
    ));
    // CRLF line ends and trailing empty lines are fine.
    let g = Grid::parse(".#\r\n9.\r\n\r\n").unwrap();
    assert_eq!((g.rows(), g.cols()), (2, 2));
    assert_eq!(g.weight((1, 0)), Some(9));
    assert!(g.has_weights());
    assert_eq!(g.to_text(), ".#\n9.\n");
}

#[test]
fn start_and_goal_are_validated() {
    let g = Grid::parse("..\n.#").unwrap();
    let alg = Algorithm::Dijkstra;
    let four = Connectivity::Four;
    assert_eq!(
        try_shortest_path(&g, (2, 0), (0, 0), four, alg),
        Err(GridError::OutOfBounds {
            cell: (2, 0),
            rows: 2,
            cols: 2
        })
    );
    assert_eq!(
        try_shortest_path(&g, (0, 0), (1, 1), four, alg),
        Err(GridError::Wall { cell: (1, 1) })
    );
    assert_eq!(shortest_path(&g, (0, 0), (1, 1), four, alg), None);
    assert_eq!(shortest_path(&g, (0, 0), (0, 5), four, alg), None);
    let p = shortest_path(&g, (0, 0), (0, 0), four, alg).unwrap();
    assert_eq!((p.cells, p.cost), (vec![(0, 0)], 0.0));
}

/// From (0, 0) to (1, 1) past the corners (0, 1) and (1, 0).
#[test]
fn connectivities_at_a_corner() {
    let cost = |text: &str, conn| {
        let g = Grid::parse(text).unwrap();
        shortest_path(
            &g,
            (0, 0),
            (1, 1),
            conn,
            Algorithm::AStar(Heuristic::Octile),
        )
        .map(|p| p.cost)
    };
    // Both corners free: every eight-connectivity cuts the diagonal.
    for conn in &Connectivity::ALL[1..] {
        assert_eq!(cost("..\n..", *conn), Some(SQRT_2));
    }
    assert_eq!(cost("..\n..", Connectivity::Four), Some(2.0));
    // One corner a wall.
    assert_eq!(cost(".#\n..", Connectivity::EightNoCornerCut), Some(2.0));
    assert_eq!(
        cost(".#\n..", Connectivity::EightAtMostOneObstacle),
        Some(SQRT_2)
    );
    assert_eq!(cost(".#\n..", Connectivity::EightAlways), Some(SQRT_2));
    // Both corners walls: only EightAlways squeezes through.
    assert_eq!(cost(".#\n#.", Connectivity::EightNoCornerCut), None);
    assert_eq!(cost(".#\n#.", Connectivity::EightAtMostOneObstacle), None);
    assert_eq!(cost(".#\n#.", Connectivity::EightAlways), Some(SQRT_2));
    assert_eq!(cost(".#\n#.", Connectivity::Four), None);
}

/// Entering a cell costs its weight: around the 9 (cost 1 + 1 + 1 + 1) beats through it (9 + 1).
#[test]
fn weights_multiply_the_cost_of_entering() {
    let g = Grid::parse("...\n.9.\n...").unwrap();
    let p = shortest_path(&g, (1, 0), (1, 2), Connectivity::Four, Algorithm::Dijkstra).unwrap();
    assert_eq!(p.cost, 4.0);
    assert!(!p.cells.contains(&(1, 1)));
    let g = Grid::parse("...\n.2.\n...").unwrap();
    let p = shortest_path(&g, (1, 0), (1, 2), Connectivity::Four, Algorithm::Dijkstra).unwrap();
    assert_eq!(p.cost, 3.0, "2 + 1 through the middle");
    // Diagonally into a 2 costs 2√2 ≈ 2.83, less than 1 + 2 around.
    let g = Grid::parse(".2\n..").unwrap();
    let p = shortest_path(
        &g,
        (1, 0),
        (0, 1),
        Connectivity::EightAlways,
        Algorithm::Dijkstra,
    )
    .unwrap();
    assert_eq!(p.cells, vec![(1, 0), (0, 1)]);
    assert!((p.cost - 2.0 * SQRT_2).abs() < 1e-12);
}

#[test]
#[allow(
    unused_qualifications,
    reason = "the names are spelled out as the issue requires them"
)]
fn the_required_names_work() {
    let g = Grid::parse("....\n.##.\n....").unwrap();
    for alg in [
        Algorithm::Dijkstra,
        Algorithm::AStar(planning::Heuristic::Octile),
    ] {
        let p =
            grid::shortest_path(&g, (0, 0), (2, 3), Connectivity::EightNoCornerCut, alg).unwrap();
        // No corner cutting: along the top row and down the right column.
        assert_eq!(p.cost, 5.0, "{alg:?}");
    }
}

/// A wall splits the grid: every algorithm exhausts the start's side and reports no path.
#[test]
fn unreachable_goals_end_after_exhausting_the_space() {
    let g = Grid::parse("..#..\n..#..\n..#..").unwrap();
    let problem = g
        .problem((0, 0), (2, 4), Connectivity::EightNoCornerCut)
        .unwrap();
    for alg in Algorithm::all(Heuristic::Octile) {
        let mut search = Search::new(&problem, alg);
        assert_eq!(search.run(), Outcome::NotFound, "{alg:?}");
        assert_eq!(search.plan(), None);
        // Weighted A* may reopen states, and the bidirectional search stops at the smaller side.
        if !matches!(
            alg,
            Algorithm::BidirectionalBreadthFirst | Algorithm::WeightedAStar(..)
        ) {
            assert_eq!(
                search.expansions(),
                6,
                "{alg:?}: the six cells left of the wall"
            );
        }
    }
}

#[test]
fn breadth_first_events_on_a_corridor() {
    let g = Grid::parse("...").unwrap();
    let problem = g.problem((0, 0), (0, 2), Connectivity::Four).unwrap();
    let mut search = Search::new(&problem, Algorithm::BreadthFirst);
    assert_eq!(search.queue(), vec![0]);
    assert_eq!(search.status(0), Status::Alive);
    assert_eq!(search.next(), Some(SearchEvent::Expanded { state: 0 }));
    assert_eq!(search.status(0), Status::Dead);
    assert_eq!(
        search.next(),
        Some(SearchEvent::Discovered {
            state: 1,
            parent: 0
        })
    );
    assert_eq!(search.queue(), vec![1]);
    assert_eq!(search.next(), Some(SearchEvent::Expanded { state: 1 }));
    assert_eq!(
        search.next(),
        Some(SearchEvent::AlreadyVisited { state: 0 })
    );
    assert_eq!(
        search.next(),
        Some(SearchEvent::Discovered {
            state: 2,
            parent: 1
        })
    );
    assert_eq!(
        search.next(),
        Some(SearchEvent::Done(Outcome::Found { goal: 2, cost: 2.0 }))
    );
    assert_eq!(search.next(), None);
    assert_eq!(search.plan().unwrap().states, vec![0, 1, 2]);
    assert_eq!((search.g(2), search.f(2)), (2.0, 2.0));
}

/// Dijkstra resolves a duplicate: b is discovered through the expensive edge first, then relaxed.
#[test]
fn dijkstra_relaxes_a_duplicate() {
    let mut g = Graph::new();
    for n in ["s", "a", "b", "t"] {
        g.add_node(n).unwrap();
    }
    g.add_edge_by_name("s", "b", 5.0).unwrap();
    g.add_edge_by_name("s", "a", 1.0).unwrap();
    g.add_edge_by_name("a", "b", 1.0).unwrap();
    g.add_edge_by_name("b", "t", 1.0).unwrap();
    let problem = g.problem(0, 3).unwrap();
    let events: Vec<SearchEvent> = Search::new(&problem, Algorithm::Dijkstra).collect();
    assert!(events.contains(&SearchEvent::Relaxed {
        state: 2,
        old_g: 5.0,
        new_g: 2.0
    }));
    assert_eq!(
        events.last(),
        Some(&SearchEvent::Done(Outcome::Found { goal: 3, cost: 3.0 }))
    );
    let (names, cost) = g
        .shortest_path("s", "t", Algorithm::Dijkstra)
        .unwrap()
        .unwrap();
    assert_eq!((names, cost), (vec!["s", "a", "b", "t"], 3.0));
    // Breadth-first takes the fewest edges instead.
    let (names, _) = g
        .shortest_path("s", "t", Algorithm::BreadthFirst)
        .unwrap()
        .unwrap();
    assert_eq!(names, ["s", "b", "t"]);
    let (names, cost) = g
        .shortest_path("s", "t", Algorithm::BidirectionalBreadthFirst)
        .unwrap()
        .unwrap();
    assert_eq!((names, cost), (vec!["s", "b", "t"], 6.0));
}

#[test]
fn graph_errors_and_directed_edges() {
    let mut g = Graph::new();
    g.add_node_at("a", (0.0, 0.0)).unwrap();
    g.add_node_at("b", (3.0, 4.0)).unwrap();
    assert_eq!(g.add_node("a"), Err(GraphError::DuplicateNode("a".into())));
    assert_eq!(
        g.add_edge_by_name("a", "z", 1.0),
        Err(GraphError::UnknownNode("z".into()))
    );
    assert_eq!(g.add_edge(0, 1, -1.0), Err(GraphError::BadWeight(-1.0)));
    assert!(g.add_edge(0, 1, f64::NAN).is_err());
    g.add_edge(0, 1, 5.0).unwrap();
    for alg in Algorithm::all(Heuristic::Euclidean) {
        assert_eq!(
            g.shortest_path("b", "a", alg).unwrap(),
            None,
            "{alg:?}: one-way edge"
        );
        let (names, cost) = g.shortest_path("a", "b", alg).unwrap().unwrap();
        assert_eq!((names, cost), (vec!["a", "b"], 5.0), "{alg:?}");
    }
    let problem = g.problem(0, 1).unwrap();
    let search = Search::new(&problem, Algorithm::AStar(Heuristic::Euclidean));
    assert_eq!(search.h(0), 5.0);
}

#[test]
fn mazes_are_seeded_and_connected() {
    let m = maze::generate(21, 31, 42);
    assert_eq!(m, maze::generate(21, 31, 42));
    assert_ne!(m, maze::generate(21, 31, 43));
    let p = shortest_path(
        &m,
        (1, 1),
        (19, 29),
        Connectivity::Four,
        Algorithm::BreadthFirst,
    );
    assert!(p.is_some());
    // Rooms: 10 × 15 = 150 cells, joined by 149 knocked-down walls.
    assert_eq!(m.free_count(), 150 + 149);
    assert_eq!(
        maze::generate(2, 5, 1).free_count(),
        10,
        "too small for walls"
    );
}

#[test]
fn random_grids_are_seeded() {
    let a = Grid::random(50, 40, 0.3, 9);
    assert_eq!(a, Grid::random(50, 40, 0.3, 9));
    let walls = a.len() - a.free_count();
    assert!((450..750).contains(&walls), "about 30 % of 2000: {walls}");
    assert_eq!(Grid::random(3, 3, 0.0, 1).free_count(), 9);
    assert_eq!(Grid::random(3, 3, 1.0, 1).free_count(), 0);
    assert_eq!(Grid::random(0, 0, f64::NAN, 1).len(), 1);
}

#[test]
fn cspace_cells_and_wrap_around() {
    use std::f64::consts::PI;
    let c = CSpace::new([1.0, 1.0], 4, vec![]).unwrap();
    assert_eq!(c.cell_size(), PI / 2.0);
    // Cell i holds (−π + iΔ, −π + (i + 1)Δ]: π is in the last cell, −π (= π) too.
    assert_eq!(c.cell_of_angle(PI), Some(3));
    assert_eq!(c.cell_of_angle(-PI), Some(3));
    assert_eq!(c.cell_of_angle(-PI + 1e-9), Some(0));
    assert_eq!(c.cell_of_angle(0.0), Some(1));
    assert_eq!(c.cell_of_angle(1e-9), Some(2));
    assert_eq!(c.cell_of_angle(f64::NAN), None);
    assert_eq!(c.centre((0, 3)), (-0.75 * PI, 0.75 * PI));
    // From θ₁ cell 0 to cell 3 is one step across ±π, not three.
    let p = c
        .plan(
            (-0.75 * PI, 0.0),
            (0.75 * PI, 0.0),
            Connectivity::Four,
            Algorithm::BreadthFirst,
        )
        .unwrap()
        .unwrap();
    assert_eq!(p.cells, vec![(0, 1), (3, 1)]);
    assert_eq!(p.cost, PI / 2.0);
    assert_eq!(p.tips.len(), 2);
}

#[test]
fn cspace_errors() {
    let disc = Obstacle::Circle {
        center: (2.0, 0.0),
        radius: 0.4,
    };
    assert_eq!(
        CSpace::new([1.0, 1.0], 1, vec![]),
        Err(CSpaceError::BadResolution(1))
    );
    assert_eq!(
        CSpace::new([1.0, 1.0], MAX_RESOLUTION + 1, vec![]),
        Err(CSpaceError::BadResolution(MAX_RESOLUTION + 1))
    );
    assert!(matches!(
        CSpace::new([0.0, 1.0], 8, vec![]),
        Err(CSpaceError::BadLength { index: 1, .. })
    ));
    let star = Obstacle::Polygon(vec![(0.0, 0.0), (1.0, 0.0), (0.5, 0.1), (0.5, 1.0)]);
    assert!(matches!(
        CSpace::new([1.0, 1.0], 8, vec![disc.clone(), star]),
        Err(CSpaceError::BadObstacle { index: 1, .. })
    ));
    assert!(matches!(
        CSpace::new(
            [1.0, 1.0],
            8,
            vec![Obstacle::Polygon(vec![(0.0, 0.0), (1.0, 0.0)])]
        ),
        Err(CSpaceError::BadObstacle { index: 0, .. })
    ));
    let c = CSpace::new([1.0, 1.0], 32, vec![disc]).unwrap();
    // Near the stretched configuration the tip is inside the disc around (2, 0).
    let start = c.centre(c.cell_of(0.0, 0.0).unwrap());
    assert!(c.collides(0.0, 0.0));
    assert!(matches!(
        c.problem(start, (1.0, 1.0), Connectivity::Four),
        Err(CSpaceError::InCollision(..))
    ));
    assert!(matches!(
        c.problem((f64::NAN, 0.0), (1.0, 1.0), Connectivity::Four),
        Err(CSpaceError::BadAngle(a)) if a.is_nan()
    ));
}

#[test]
fn segments_against_obstacles() {
    let tri = Obstacle::Polygon(vec![(0.0, 0.0), (2.0, 0.0), (0.0, 2.0)]);
    assert!(
        segment_hits((-1.0, 0.5), (3.0, 0.5), &tri),
        "crosses two edges"
    );
    assert!(segment_hits((0.2, 0.2), (0.3, 0.3), &tri), "inside");
    assert!(
        !segment_hits((1.5, 1.5), (3.0, 3.0), &tri),
        "beyond the hypotenuse"
    );
    assert!(
        segment_hits((1.0, 1.0), (3.0, 3.0), &tri),
        "touches the hypotenuse"
    );
    let disc = Obstacle::Circle {
        center: (0.0, 0.0),
        radius: 1.0,
    };
    assert!(!segment_hits((2.0, -1.0), (2.0, 1.0), &disc));
    assert!(segment_hits((1.0, -1.0), (1.0, 1.0), &disc), "tangent");
    assert!(
        segment_hits((0.1, 0.1), (0.1, 0.1), &disc),
        "a point inside"
    );
}

mod sampled_planners {
    use rbot_core::planning::cspace::Obstacle;
    use rbot_core::planning::sampling::{
        ArmSpace, Plane, SampleSpace, SampledPath, SamplingParams, prm, rrt, rrt_connect,
    };

    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn check<S: SampleSpace>(space: &S, start: (f64, f64), goal: (f64, f64), p: &SampledPath) {
        assert_eq!(p.points.first(), Some(&start), "starts at the start");
        assert_eq!(p.points.last(), Some(&goal), "ends at the goal");
        for w in p.points.windows(2) {
            assert!(
                space.motion_is_free(w[0], w[1]),
                "{:?} → {:?} collides",
                w[0],
                w[1]
            );
        }
        let cost: f64 = p
            .points
            .windows(2)
            .map(|w| space.distance(w[0], w[1]))
            .sum();
        assert!((cost - p.cost).abs() < 1e-9, "cost {} vs {cost}", p.cost);
    }

    fn plane() -> Plane {
        Plane {
            min: (0.0, 0.0),
            max: (4.0, 4.0),
            obstacles: vec![
                Obstacle::Polygon(vec![(1.0, 0.0), (1.5, 0.0), (1.5, 3.0), (1.0, 3.0)]),
                Obstacle::Circle {
                    center: (3.0, 2.5),
                    radius: 0.5,
                },
            ],
        }
    }

    #[test]
    fn planners_find_free_reproducible_paths_in_the_plane() {
        let space = plane();
        let (s, g) = ((0.5, 0.5), (3.5, 0.5));
        let params = SamplingParams::default();
        for planner in [rrt::<Plane>, rrt_connect::<Plane>, prm::<Plane>] {
            let p = planner(&space, s, g, &params).expect("a path around the wall");
            check(&space, s, g, &p);
            assert!(p.cost > 5.0, "it must go round the wall: {}", p.cost);
            assert_eq!(Some(p), planner(&space, s, g, &params), "seeded");
        }
        // The start inside an obstacle: no plan.
        assert_eq!(rrt(&space, (1.2, 1.0), g, &params), None);
        // A goal walled in: nothing is found, and the planners stop.
        let mut closed = space.clone();
        closed.obstacles.push(Obstacle::Polygon(vec![
            (2.0, 0.0),
            (2.2, 0.0),
            (2.2, 4.0),
            (2.0, 4.0),
        ]));
        let few = SamplingParams {
            max_samples: 300,
            ..params
        };
        assert_eq!(rrt(&closed, s, g, &few), None);
        assert_eq!(rrt_connect(&closed, s, g, &few), None);
        assert_eq!(prm(&closed, s, g, &few), None);
    }

    #[test]
    fn planners_work_in_the_arm_cspace() {
        let space = ArmSpace {
            lengths: [1.0, 1.0],
            obstacles: vec![Obstacle::Circle {
                center: (0.0, 1.5),
                radius: 0.3,
            }],
            check_step: 0.02,
        };
        let (s, g) = ((0.0, 0.0), (3.0, 0.0));
        let params = SamplingParams {
            step: 0.3,
            goal_tolerance: 0.3,
            ..SamplingParams::default()
        };
        for planner in [rrt::<ArmSpace>, rrt_connect::<ArmSpace>, prm::<ArmSpace>] {
            let p = planner(&space, s, g, &params).expect("a path");
            check(&space, s, g, &p);
        }
        // Across ±π the distance goes the short way round.
        assert!(
            (space.distance((3.0, 0.0), (-3.0, 0.0)) - (2.0 * std::f64::consts::PI - 6.0)).abs()
                < 1e-12
        );
    }
}
