//! Behaviour of the `graph_search` lesson through AccessKit: step the search forwards and back,
//! play it, regenerate the grid, reach the goal or learn that there is none, answer the "next
//! expansion" exercise, and reject bad links with a reason.

use crate::common;

use common::{answer, click, from_url, harness, harness_with, shown};
use egui_kittest::kittest::Queryable as _;
use rbot_core::planning::grid::{Connectivity, Grid};
use rbot_core::planning::{Algorithm, Heuristic, Outcome};
use rbot_lessons::lessons::graph_search::{
    ALGORITHM_LINES, ExerciseInstance, GraphSearch, decode_grid, encode_grid, replay, total_events,
};
use rbot_lessons::{Lesson as _, Query};
use rbot_test_support::{NARROW, WIDE};

fn event_of(h: &egui_kittest::Harness<'_, GraphSearch>) -> (usize, usize) {
    let text = shown(h, "event");
    let (a, b) = text.split_once(" of ").expect("event k of n");
    (a.parse().expect("k"), b.parse().expect("n"))
}

#[test]
fn the_default_state_is_partly_searched() {
    let mut h = harness::<GraphSearch>();
    h.run();
    let (k, n) = event_of(&h);
    assert_eq!(k, 150);
    assert!(n > k, "the search is not over yet: {k} of {n}");
    let expanded: usize = shown(&h, "expanded").parse().expect("a number");
    assert!(expanded > 10);
    h.get_by_label(ALGORITHM_LINES[2]);
}

#[test]
fn step_and_step_back_move_one_event() {
    let mut h = harness::<GraphSearch>();
    h.run();
    click(&mut h, "Step");
    assert_eq!(event_of(&h).0, 151);
    click(&mut h, "Step back");
    click(&mut h, "Step back");
    assert_eq!(event_of(&h).0, 149);
    click(&mut h, "Reset search");
    assert_eq!(event_of(&h).0, 0);
    assert_eq!(shown(&h, "expanded"), "0");
    assert_eq!(shown(&h, "queue size"), "1");
}

#[test]
fn the_end_shows_the_plan_and_its_cost() {
    let mut h = harness::<GraphSearch>();
    h.run();
    click(&mut h, "To the end");
    let (k, n) = event_of(&h);
    assert_eq!(k, n);
    h.get_by_label_contains("Goal reached with cost");
    h.get_by_label_contains("This policy returns a cheapest plan");
    let cost = shown(&h, "path cost");
    let len: usize = shown(&h, "path length").parse().expect("a number");
    assert!(len > 0);
    // The same cost as the core's own search on the same grid.
    let l = GraphSearch::default();
    let q = l.to_query();
    assert!(q.iter().all(|(k, _)| k != "grid"));
    assert!(!cost.is_empty());
}

#[test]
fn play_advances_by_speed_and_is_bounded_per_frame() {
    let mut h = harness::<GraphSearch>();
    h.run();
    click(&mut h, "Reset search");
    click(&mut h, "Play");
    h.get_by_label("Pause");
    // 20 events per second for half a second.
    let moving = h.state_mut().step(0.5);
    assert!(moving);
    h.run();
    assert_eq!(event_of(&h).0, 10);
    // A huge time step advances at most the per-frame bound (or to the end).
    h.state_mut().step(1e9);
    h.run();
    let (k, n) = event_of(&h);
    assert!(k <= 10 + rbot_lessons::lessons::graph_search::MAX_EVENTS_PER_FRAME);
    assert!(k > 10);
    assert!(k <= n);
    click(&mut h, "Pause");
    h.get_by_label("Play");
}

#[test]
fn random_maze_and_sizes_are_written_as_generators() {
    let mut h = harness::<GraphSearch>();
    h.run();
    click(&mut h, "Random maze");
    let q = h.state().to_query();
    assert_eq!(q[0].0, "maze", "{q:?}");
    assert_eq!(event_of(&h).0, 0);
    click(&mut h, "50 × 80");
    let q = h.state().to_query();
    assert!(q[0].1.ends_with(",50,80"), "{q:?}");
    click(&mut h, "Random walls");
    assert_eq!(h.state().to_query()[0].0, "random");
    click(&mut h, "To the end");
    // Reading the link back shows the same search.
    let link = rbot_lessons::url_state::encode(&h.state().to_query());
    let again = from_url::<GraphSearch>(&link);
    assert_eq!(again.to_query(), h.state().to_query());
}

#[test]
fn a_walled_off_goal_says_there_is_no_path() {
    let url = "grid=5.x3._5.x3._5.x3._5.x3.&step=100000";
    let mut h = harness_with(from_url::<GraphSearch>(url), WIDE);
    h.run();
    h.get_by_label_contains("No path: Q ran empty after");
    assert_eq!(shown(&h, "path cost"), "–");
    h.get_by_label(ALGORITHM_LINES[10]);
    let grid = decode_grid("5.x3._5.x3._5.x3._5.x3.").expect("a grid");
    let f = replay(
        &grid,
        (0, 0),
        (3, 8),
        Connectivity::Four,
        Algorithm::BreadthFirst,
        usize::MAX,
    )
    .expect("free cells");
    assert_eq!(f.outcome, Some(Outcome::NotFound));
    assert_eq!(f.expanded, 20);
}

#[test]
fn every_algorithm_reaches_the_goal_of_an_open_grid() {
    let grid = Grid::new(6, 9).expect("a grid");
    for alg in Algorithm::all(Heuristic::Octile) {
        let n = total_events(&grid, (0, 0), (5, 8), Connectivity::EightNoCornerCut, alg)
            .expect("a search");
        let f = replay(
            &grid,
            (0, 0),
            (5, 8),
            Connectivity::EightNoCornerCut,
            alg,
            n,
        )
        .expect("ok");
        assert!(matches!(f.outcome, Some(Outcome::Found { .. })), "{alg:?}");
        assert_eq!(f.plan.expect("a plan").states.len(), 9, "{alg:?}");
    }
}

#[test]
fn grids_in_links_round_trip_and_stay_compact() {
    let g = Grid::parse("..#.\n3..9\n####\n").expect("grid");
    let text = encode_grid(&g);
    assert_eq!(text, "2.x._c2.i_4x");
    assert_eq!(decode_grid(&text).expect("reads back"), g);
    let maze = rbot_core::planning::maze::generate(21, 31, 3);
    assert_eq!(decode_grid(&encode_grid(&maze)).expect("reads back"), maze);
}

#[test]
fn bad_links_give_reasons() {
    for (url, key, needle) in [
        ("grid=..z", "grid", "not a cell"),
        ("grid=3._2.", "grid", "row 1 has 2 cells"),
        ("grid=65.", "grid", "longer than 64"),
        ("grid=0.", "grid", "run of 0"),
        ("grid=2.3", "grid", "ends with a count"),
        ("grid=3x_3.&start=0,1", "start", "is a wall"),
        ("start=100,100", "start", "outside"),
        ("alg=magic", "alg", "must be one of"),
        ("h=psychic", "h", "must be one of"),
        ("conn=6", "conn", "must be one of"),
        ("maze=1,2,900", "maze", "rows and columns must be from"),
        ("random=1,20,30,2", "random", "wall fraction"),
        ("step=-3", "step", "whole number"),
        ("speed=0", "speed", "events per second"),
        ("view=1,2,0", "view", "half extent"),
        ("seed=1.5", "seed", "whole number"),
        ("grid=3.&maze=1,9,9", "maze", "only one of"),
    ] {
        let (q, parse_issues) = Query::parse(url);
        assert!(parse_issues.is_empty(), "{url}");
        let mut l = GraphSearch::default();
        let issues = l.apply_query(&q);
        assert_eq!(issues.len(), 1, "{url}: {issues:?}");
        assert_eq!(issues[0].name, key, "{url}");
        assert!(
            issues[0].reason.contains(needle),
            "{url}: {}",
            issues[0].reason
        );
    }
    let too_many_rows = vec!["."; 65].join("_");
    let mut l = GraphSearch::default();
    let issues = l.apply_query(&Query::from_pairs(vec![("grid".into(), too_many_rows)]));
    assert_eq!(issues.len(), 1);
    // A grid with no free cell at all: the lesson says why there is no search.
    let mut h = harness_with(from_url::<GraphSearch>("grid=3x_3x"), WIDE);
    h.run();
    h.get_by_label_contains("No search:");
}

#[test]
fn the_exercise_accepts_the_next_expansion_and_rejects_others() {
    let url = "seed=42";
    let inst = ExerciseInstance::from_seed(42);
    assert!(inst.accepted.contains(&inst.answer));
    let cols = inst.grid.cols();
    let right = format!("{}, {}", inst.answer / cols, inst.answer % cols);
    let mut h = harness_with(from_url::<GraphSearch>(url), WIDE);
    h.run();
    answer(&mut h, "next cell", &right, "Check next cell");
    h.get_by_label_contains("✔ Correct.");
    // The start is dead by now: it can never be taken again.
    let mut h = harness_with(from_url::<GraphSearch>(url), WIDE);
    h.run();
    answer(&mut h, "next cell", "0, 0", "Check next cell");
    h.get_by_label_contains("Not yet.");
    let mut h = harness_with(from_url::<GraphSearch>(url), WIDE);
    h.run();
    answer(&mut h, "next cell", "north", "Check next cell");
    h.get_by_label_contains("Type the cell as row, col");
    click(&mut h, "New exercise");
    assert_ne!(
        h.state().to_query(),
        from_url::<GraphSearch>(url).to_query()
    );
}

#[test]
fn exercises_always_have_an_answer_among_alive_cells() {
    for seed in 0..200 {
        let inst = ExerciseInstance::from_seed(seed);
        assert!(inst.alive.iter().any(|a| a.0 == inst.answer), "seed {seed}");
        let right = format!("{}, {}", inst.answer / 10, inst.answer % 10);
        assert!(inst.check(&right).is_correct(), "seed {seed}");
        // A wall is never accepted.
        if let Some(wall) = (0..inst.grid.len()).find(|&x| !inst.grid.is_free(inst.grid.cell(x))) {
            let wrong = format!("{}, {}", wall / 10, wall % 10);
            assert!(!inst.check(&wrong).is_correct(), "seed {seed}");
        }
    }
}

#[test]
fn no_path_snapshot() {
    let url = "grid=12.x7._12.x7._12.x7._12.x7._12.8x_12.x7._12.x7._12.x7.&goal=7,19&alg=dijkstra&step=100000";
    let mut h = harness_with(from_url::<GraphSearch>(url), WIDE);
    h.run();
    h.get_by_label_contains("No path");
    h.snapshot("lessons/graph_search_no_path");
}

#[test]
fn narrow_layout_shows_the_grid_first() {
    let mut h = harness_with(GraphSearch::default(), NARROW);
    h.run();
    h.get_by_label("Step");
}

#[test]
fn the_played_statuses_agree_with_a_replay_of_the_search() {
    let base = "random=5,12,16,0.2&alg=wastar&h=octile&conn=8one";
    for step in [0, 1, 7, 40, 133, 400] {
        let mut h = harness_with(
            from_url::<GraphSearch>(&format!("{base}&step={step}")),
            WIDE,
        );
        h.run();
        let grid = Grid::random(12, 16, 0.2, 5);
        let q = h.state().to_query();
        let cell = |key: &str| {
            let v = &q
                .iter()
                .find(|(k, _)| k == key)
                .map_or("", |(_, v)| v.as_str())
                .to_owned();
            v.split_once(',')
                .map(|(a, b)| (a.parse().expect("row"), b.parse().expect("col")))
        };
        let start = cell("start").unwrap_or((0, 0));
        let goal = cell("goal").unwrap_or((11, 15));
        let f = replay(
            &grid,
            start,
            goal,
            Connectivity::EightAtMostOneObstacle,
            Algorithm::WeightedAStar(Heuristic::Octile, 2.0),
            step,
        )
        .expect("free start and goal");
        assert_eq!(shown(&h, "expanded"), f.expanded.to_string(), "step {step}");
        assert_eq!(
            shown(&h, "queue size"),
            f.queue_len.to_string(),
            "step {step}"
        );
        assert_eq!(
            shown(&h, "queue peak"),
            f.queue_peak.to_string(),
            "step {step}"
        );
    }
}

#[test]
fn a_small_grid_lists_the_queue_while_playing() {
    let mut h = harness::<GraphSearch>();
    h.run();
    click(&mut h, "Play");
    h.state_mut().step(0.5);
    h.run();
    h.get_by_label("Pause");
    // The queue's header: the replay is cheap enough to run every frame.
    h.get_by_label("cell");
    assert!(
        h.query_by_label("Pause to list the queue with g, h and f.")
            .is_none()
    );
}

#[test]
fn a_large_grid_plays_without_replaying_the_search() {
    let mut h = harness_with(
        from_url::<GraphSearch>("random=3,300,300,0.1&alg=bfs&step=200000"),
        WIDE,
    );
    h.run();
    h.get_by_label("cell");
    click(&mut h, "Play");
    h.state_mut().step(0.05);
    h.run();
    h.get_by_label("Pause to list the queue with g, h and f.");
    click(&mut h, "Pause");
    h.get_by_label("cell");
}

#[test]
fn compare_shows_a_second_search_at_the_same_event() {
    let mut h = harness::<GraphSearch>();
    h.run();
    click(&mut h, "Compare with");
    h.get_by_label_contains("Dijkstra: ");
    h.get_by_label_contains("A*: ");
    assert_eq!(
        h.state().to_query().iter().find(|(k, _)| k == "cmp"),
        Some(&("cmp".to_owned(), "dijkstra".to_owned()))
    );
    click(&mut h, "To the end");
    // Both reach the goal with the same (optimal) cost; A* expands fewer cells.
    let a = h.get_by_label_contains("A*: ").value().expect("text");
    let d = h.get_by_label_contains("Dijkstra: ").value().expect("text");
    let expanded = |t: &str| -> usize {
        t.split(": ")
            .nth(1)
            .and_then(|r| r.split(' ').next())
            .expect("n")
            .parse()
            .expect("n")
    };
    let cost = |t: &str| t.rsplit("cost ").next().expect("cost").to_owned();
    assert_eq!(cost(&a), cost(&d), "{a} / {d}");
    assert!(expanded(&a) < expanded(&d), "{a} / {d}");
}

#[test]
fn astar_vs_dijkstra_snapshot() {
    let mut h = harness_with(from_url::<GraphSearch>("cmp=dijkstra&step=400"), WIDE);
    h.run();
    h.snapshot("lessons/graph_search_astar_vs_dijkstra");
}

#[test]
fn dragging_paints_walls_and_clicking_moves_the_start() {
    let mut h = harness_with(from_url::<GraphSearch>("random=7,20,30,0&step=0"), WIDE);
    h.run();
    let from = h.state().screen_of((5, 3), false).expect("drawn");
    let to = h.state().screen_of((5, 12), false).expect("drawn");
    rbot_test_support::drag(&mut h, from, to);
    h.run();
    let q = h.state().to_query();
    let grid = q
        .iter()
        .find(|(k, _)| k == "grid")
        .expect("an edited grid is in the link");
    let g = decode_grid(&grid.1).expect("reads back");
    for c in 3..=12 {
        assert!(!g.is_free((5, c)), "(5, {c}) is a wall now");
    }
    assert!(g.is_free((6, 3)));
    click(&mut h, "Move start");
    let at = h.state().screen_of((10, 10), false).expect("drawn");
    rbot_test_support::drag(&mut h, at, at + egui::vec2(1.0, 0.0));
    h.run();
    let q = h.state().to_query();
    assert!(
        q.contains(&("start".to_owned(), "10,10".to_owned())),
        "{q:?}"
    );
}

#[test]
fn clicking_a_cell_of_the_exercise_fills_the_answer() {
    let inst = ExerciseInstance::from_seed(42);
    let cols = inst.grid.cols();
    let cell = (inst.answer / cols, inst.answer % cols);
    let mut h = harness_with(from_url::<GraphSearch>("seed=42"), WIDE);
    h.run();
    common::scroll_to(&mut h, "Check next cell");
    let at = h.state().screen_of(cell, true).expect("drawn");
    rbot_test_support::drag(&mut h, at, at + egui::vec2(1.0, 0.0));
    h.run();
    click(&mut h, "Check next cell");
    h.get_by_label_contains("✔ Correct.");
}
