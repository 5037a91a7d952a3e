//! Behaviour of the `discrete_planning` lesson through AccessKit: the model shown explicitly, the
//! search stepped forwards and back, BFS and Dijkstra disagreeing on the shortcut trap, an
//! unreachable goal, graph edits, the plan-cost exercise, and bad links rejected with a reason.

use crate::common;

use common::{answer, click, from_url, harness, harness_with, shown};
use egui_kittest::kittest::Queryable as _;
use rbot_core::planning::Algorithm;
use rbot_lessons::lessons::discrete_planning::{
    DiscretePlanning, ExerciseInstance, Preset, decode_edges, decode_nodes,
};
use rbot_lessons::lessons::graph_search::ALGORITHM_LINES;
use rbot_lessons::{Lesson as _, Query};
use rbot_test_support::{NARROW, WIDE};

fn event_of(h: &egui_kittest::Harness<'_, DiscretePlanning>) -> (usize, usize) {
    let text = shown(h, "event");
    let (a, b) = text.split_once(" of ").expect("event k of n");
    (a.parse().expect("k"), b.parse().expect("n"))
}

#[test]
fn the_default_state_shows_the_model_and_a_partial_search() {
    let mut h = harness::<DiscretePlanning>();
    h.run();
    let (k, n) = event_of(&h);
    assert_eq!(k, 6);
    assert!(n > k);
    h.get_by_label("X = {A, B, C, D, E, G}");
    h.get_by_label("x_I = A");
    h.get_by_label("X_G = {G}");
    h.get_by_label("U(A) = {u1, u2}");
    h.get_by_label("x' = f(x, u)");
    h.get_by_label_contains("Queue Q");
    h.get_by_label(ALGORITHM_LINES[0]);
}

#[test]
fn step_back_reset_and_end() {
    let mut h = harness::<DiscretePlanning>();
    h.run();
    click(&mut h, "Step");
    assert_eq!(event_of(&h).0, 7);
    click(&mut h, "Step back");
    click(&mut h, "Step back");
    assert_eq!(event_of(&h).0, 5);
    click(&mut h, "Reset search");
    assert_eq!(event_of(&h).0, 0);
    assert_eq!(shown(&h, "expanded"), "0");
    click(&mut h, "To the end");
    let (k, n) = event_of(&h);
    assert_eq!(k, n);
    h.get_by_label_contains("Goal reached: plan A → B → D → G with cost 9");
}

#[test]
fn bfs_and_dijkstra_differ_on_the_trap() {
    let mut h = harness_with(
        from_url::<DiscretePlanning>("preset=trap&alg=bfs&step=1000"),
        WIDE,
    );
    h.run();
    h.get_by_label_contains("plan S → T with cost 12");
    click(&mut h, "Dijkstra");
    click(&mut h, "To the end");
    h.get_by_label_contains("plan S → A → B → T with cost 11");
}

#[test]
fn an_unreachable_goal_is_reported() {
    let mut h = harness::<DiscretePlanning>();
    h.run();
    click(&mut h, "Unreachable goal");
    click(&mut h, "To the end");
    h.get_by_label_contains("No plan: Q ran empty");
}

#[test]
fn every_policy_ends_on_every_preset() {
    for p in Preset::ALL {
        for alg in [
            "bfs", "dfs", "dijkstra", "astar", "wastar", "greedy", "bibfs",
        ] {
            let l =
                from_url::<DiscretePlanning>(&format!("preset={}&alg={alg}&step=100000", key(p)));
            let r = l.replay();
            assert_eq!(r.at, r.total);
            assert!(r.outcome.is_some());
        }
    }
}

fn key(p: Preset) -> &'static str {
    match p {
        Preset::Notes => "notes",
        Preset::Trap => "trap",
        Preset::Unreachable => "unreachable",
    }
}

#[test]
fn edits_change_the_model() {
    let mut h = harness::<DiscretePlanning>();
    h.run();
    // Pick G then A and add G → A.
    h.state_mut().pick(5);
    h.state_mut().pick(0);
    h.run();
    assert_eq!(shown(&h, "picked"), "G → A");
    click(&mut h, "Add edge");
    h.get_by_label("U(G) = {u1}");
    click(&mut h, "Remove edge");
    h.get_by_label("U(G) = {}");
    click(&mut h, "Toggle goal");
    h.get_by_label("X_G = {}");
    h.state_mut().pick(5);
    h.run();
    assert_eq!(shown(&h, "picked"), "A");
    click(&mut h, "Toggle goal");
    h.get_by_label("X_G = {A}");
    click(&mut h, "To the end");
    h.get_by_label_contains("Goal reached: plan A with cost 0");
    let q = h.state().to_query();
    assert!(q.iter().any(|(k, v)| k == "goals" && v == "A"), "{q:?}");
}

#[test]
fn clicking_a_node_picks_it_and_dragging_moves_it() {
    let mut h = harness::<DiscretePlanning>();
    h.run();
    let at = h.state().screen_of(1).expect("B is drawn");
    h.hover_at(at);
    h.run();
    h.drag_at(at);
    h.run();
    h.drop_at(at);
    h.run();
    assert_eq!(shown(&h, "picked"), "B");
    let before = h.state().model.nodes[1].pos;
    h.drag_at(at);
    h.run();
    h.hover_at(at + egui::vec2(40.0, 30.0));
    h.run();
    h.hover_at(at + egui::vec2(60.0, 40.0));
    h.run();
    h.drop_at(at + egui::vec2(60.0, 40.0));
    h.run();
    let after = h.state().model.nodes[1].pos;
    assert!(
        after.0 > before.0 && after.1 < before.1,
        "{before:?} → {after:?}"
    );
    assert!(h.state().to_query().iter().any(|(k, _)| k == "nodes"));
}

#[test]
fn the_exercise_accepts_the_cheapest_cost_only() {
    let inst = ExerciseInstance::from_seed(1);
    let mut h = harness::<DiscretePlanning>();
    h.run();
    answer(&mut h, "cost", "1000", "Check Exercise: optimal plan cost");
    h.get_by_label_contains("Not yet");
    let mut h = harness::<DiscretePlanning>();
    h.run();
    answer(
        &mut h,
        "cost",
        &format!("{}", inst.cost),
        "Check Exercise: optimal plan cost",
    );
    h.get_by_label_contains("Correct");
    for seed in 0..40 {
        let inst = ExerciseInstance::from_seed(seed);
        let (_, cost) = inst
            .model
            .graph()
            .shortest_path(
                "A",
                "F",
                Algorithm::AStar(rbot_core::planning::Heuristic::Zero),
            )
            .expect("names")
            .expect("reachable");
        assert!(inst.check(cost).is_correct());
        assert!(!inst.check(cost + 1.0).is_correct());
        assert!(!inst.check(cost - 0.5).is_correct());
    }
}

#[test]
fn new_exercise_changes_the_seed() {
    let mut h = harness::<DiscretePlanning>();
    h.run();
    click(&mut h, "New exercise");
    assert!(h.state().to_query().iter().any(|(k, _)| k == "seed"));
}

#[test]
fn bad_links_give_reasons() {
    for (url, key) in [
        ("preset=maze", "preset"),
        ("nodes=A:1,1;A:2,2", "nodes"),
        ("nodes=A:1,1;B:99,2", "nodes"),
        ("nodes=A!:1,1", "nodes"),
        ("nodes=A:1,1;B:2,2&edges=0>5:1", "edges"),
        ("nodes=A:1,1;B:2,2&edges=0>1:-1", "edges"),
        ("edges=0>1:1", "edges"),
        ("start=Q", "start"),
        ("goals=A,Q", "goals"),
        ("alg=fast", "alg"),
        ("step=-3", "step"),
        ("seed=x", "seed"),
    ] {
        let (q, _) = Query::parse(url);
        let mut l = DiscretePlanning::default();
        let issues = l.apply_query(&q);
        assert!(issues.iter().any(|i| i.name == key), "{url}: {issues:?}");
    }
    let big: Vec<String> = (0..13).map(|i| format!("N{i}:1,1")).collect();
    assert!(decode_nodes(&big.join(";")).is_err());
    let many: Vec<String> = (0..41).map(|_| "0>0:1".to_owned()).collect();
    assert!(decode_edges(&many.join(";"), 1).is_err());
}

#[test]
fn narrow_layout_shows_the_graph_and_the_queue() {
    let mut h = harness_with(DiscretePlanning::default(), NARROW);
    h.run();
    assert_eq!(event_of(&h).0, 6);
}

#[test]
fn trap_snapshot() {
    let mut h = harness_with(
        from_url::<DiscretePlanning>("preset=trap&alg=bfs&step=1000"),
        WIDE,
    );
    h.run();
    h.snapshot("lessons/discrete_planning_trap_bfs");
}
