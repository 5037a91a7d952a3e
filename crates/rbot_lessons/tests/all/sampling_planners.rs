//! Behaviour of the `sampling_planners` lesson through AccessKit: the planner and world pickers,
//! the seed, the sliders, replaying the seeded run (step slider, Play, Step, To the end), the
//! statistics, the arm's motion along the path, the exercise, bad URL parameters and snapshots.

use crate::common;

use common::{click, from_url, harness, harness_with, shown};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use rbot_core::planning::sampling::{Planner, SampleSpace as _, rrt};
use rbot_lessons::lessons::sampling_planners::{
    Preset, SamplingPlanners, Space, World, start_goal,
};
use rbot_lessons::{Lesson as _, Query};
use rbot_test_support::WIDE;

const ARM_URL: &str = "world=arm&obs=narrow";

#[test]
fn the_default_run_finds_a_path_and_the_stats_say_so() {
    let mut h = harness::<SamplingPlanners>();
    h.run();
    let t = h.state_mut().trace().unwrap().clone();
    let found = t.found_at.expect("RRT finds a path in the default plane");
    assert_eq!(shown(&h, "path found at"), format!("iteration {found}"));
    assert_eq!(
        shown(&h, "steps shown"),
        format!("{} of {}", t.steps, t.steps)
    );
    assert_eq!(shown(&h, "tree nodes"), t.nodes.len().to_string());
    let cost = t.path.as_ref().unwrap().cost;
    assert!(shown(&h, "path length").starts_with(&format!("{cost:.2}")));
    // The path is made of free motions, checked by the core.
    let space = h.state().space();
    let points = &t.path.as_ref().unwrap().points;
    assert!(points.windows(2).all(|w| space.motion_is_free(w[0], w[1])));
}

#[test]
fn the_run_is_reproducible_from_the_seed_and_new_seed_changes_it() {
    let mut a = SamplingPlanners::default();
    let mut b = SamplingPlanners::default();
    assert_eq!(a.trace(), b.trace());
    let mut h = harness::<SamplingPlanners>();
    h.run();
    let before = h.state_mut().trace().cloned();
    click(&mut h, "New seed");
    assert_ne!(h.state().plan_seed(), 1);
    assert_ne!(h.state_mut().trace().cloned(), before);
    let url = rbot_lessons::url_state::encode(&h.state().to_query());
    let mut again: SamplingPlanners = from_url(&url);
    assert_eq!(again.trace().cloned(), h.state_mut().trace().cloned());
}

#[test]
fn stepping_replays_the_trace() {
    let mut h = harness::<SamplingPlanners>();
    h.run();
    h.get_by_role_and_label(Role::Slider, "iteration")
        .set_value_accesskit(0.0);
    h.run();
    assert_eq!(h.state_mut().shown_steps(), 0);
    assert_eq!(shown(&h, "tree nodes"), "1");
    assert_eq!(shown(&h, "path found at"), "not yet");
    click(&mut h, "Step");
    click(&mut h, "Step");
    assert_eq!(h.state_mut().shown_steps(), 2);
    assert_eq!(shown(&h, "samples"), "2");
    assert!(
        h.state()
            .to_query()
            .contains(&("it".to_owned(), "2".to_owned()))
    );
    click(&mut h, "To the end");
    let total = h.state_mut().trace().unwrap().steps;
    assert_eq!(h.state_mut().shown_steps(), total);
    assert!(h.state().to_query().iter().all(|(k, _)| k != "it"));
    // Play from the end restarts and runs to the end again, a bounded number of steps per frame.
    click(&mut h, "Play");
    assert!(h.state().is_playing());
    assert_eq!(h.state_mut().shown_steps(), 0);
    let mut frames = 0;
    while h.state_mut().step(0.1) && frames < 1000 {
        frames += 1;
    }
    assert!(frames < 1000 && frames > 10, "{frames}");
    assert_eq!(h.state_mut().shown_steps(), total);
}

#[test]
fn pickers_and_sliders_change_the_planner() {
    let mut h = harness::<SamplingPlanners>();
    h.run();
    click(&mut h, "RRT-connect");
    assert_eq!(h.state().planner(), Planner::RrtConnect);
    click(&mut h, "PRM");
    assert_eq!(h.state().planner(), Planner::Prm);
    h.get_by_role_and_label(Role::Slider, "samples")
        .set_value_accesskit(200.0);
    h.run();
    h.get_by_role_and_label(Role::Slider, "neighbours k")
        .set_value_accesskit(5.0);
    h.run();
    let params = h.state().params();
    assert_eq!((params.max_samples, params.neighbours), (200, 5));
    assert_eq!(
        shown(&h, "roadmap nodes"),
        h.state_mut().trace().unwrap().nodes.len().to_string()
    );
    h.get_by_role_and_label(Role::Slider, "step size")
        .set_value_accesskit(5.0);
    h.run();
    assert!(
        (h.state().params().step - 2.0).abs() < 1e-12,
        "bounded by the slider"
    );
    click(&mut h, "Narrow passage");
    assert_eq!(h.state().preset(), Preset::Narrow);
    click(&mut h, "Arm C-space");
    assert_eq!(h.state().world(), World::Arm);
    let q = h.state().to_query();
    for (k, v) in [
        ("planner", "prm"),
        ("world", "arm"),
        ("obs", "narrow"),
        ("n", "200"),
        ("k", "5"),
        ("eps", "2"),
    ] {
        assert!(q.contains(&(k.to_owned(), v.to_owned())), "{k} in {q:?}");
    }
}

#[test]
fn the_arm_world_plans_on_the_torus_and_plays_the_motion() {
    let mut lesson: SamplingPlanners = from_url(ARM_URL);
    let arm = match lesson.space() {
        Space::Arm(a) => a,
        Space::Plane(_) => panic!("arm world"),
    };
    let (s, g) = start_goal(World::Arm);
    let direct = rrt(&arm, s, g, &lesson.params());
    let t = lesson.trace().unwrap().clone();
    assert_eq!(t.path, direct);
    let path = t.path.expect("RRT finds a way through");
    assert!(
        path.points
            .windows(2)
            .all(|w| arm.motion_is_free(w[0], w[1]))
    );
    // Sampling paths are not optimal: longer than (or about) the grid optimum.
    let opt = lesson.grid_optimum().expect("the grid finds the way round");
    assert!(path.cost > 0.9 * opt, "{} vs {opt}", path.cost);
    let mut h = harness_with(lesson, WIDE);
    h.run();
    assert!(!shown(&h, "grid optimum").is_empty());
    click(&mut h, "Play motion");
    let mut frames = 0;
    while h.state_mut().step(0.1) && frames < 1000 {
        frames += 1;
    }
    assert!(frames < 1000);
    h.run();
    h.get_by_role_and_label(Role::Slider, "t")
        .set_value_accesskit(0.5);
    h.run();
    h.snapshot("lessons/sampling_planners_arm_path");
}

#[test]
fn the_exercise_checks_the_edge_with_the_core() {
    for world in ["plane", "arm"] {
        for seed in [1u64, 2, 3, 4, 5, 6] {
            let lesson: SamplingPlanners = from_url(&format!("world={world}&seed={seed}"));
            let edge = lesson.exercise_edge();
            let free = lesson.space().motion_is_free(edge.a, edge.b);
            let (right, wrong) = if free {
                ("Collision-free", "Blocked")
            } else {
                ("Blocked", "Collision-free")
            };
            let mut h = harness_with(lesson, WIDE);
            h.run();
            click(&mut h, wrong);
            assert!(h.query_by_label_contains("Not yet").is_some());
            click(&mut h, right);
            assert!(h.query_by_label_contains("Correct").is_some());
        }
    }
    let mut h = harness::<SamplingPlanners>();
    h.run();
    click(&mut h, "New exercise");
    assert_ne!(h.state().seed(), 1);
}

#[test]
fn bad_url_parameters_give_issues() {
    for (url, key) in [
        ("planner=astar", "planner"),
        ("world=moon", "world"),
        ("obs=maze", "obs"),
        ("pseed=-1", "pseed"),
        ("eps=0", "eps"),
        ("eps=nan", "eps"),
        ("n=1000000", "n"),
        ("k=0", "k"),
        ("it=99999", "it"),
        ("it=x", "it"),
        ("seed=1.5", "seed"),
    ] {
        let (q, _) = Query::parse(url);
        let mut l = SamplingPlanners::default();
        let issues = l.apply_query(&q);
        assert_eq!(issues.len(), 1, "{url}: {issues:?}");
        assert_eq!(issues[0].name, key, "{url}");
        assert!(!issues[0].reason.is_empty());
        assert!(l.to_query().is_empty(), "{url} leaves the defaults");
    }
}

#[test]
fn every_preset_has_a_free_start_and_goal() {
    for world in [World::Plane, World::Arm] {
        for p in Preset::ALL {
            let s = Space::new(world, p);
            let (a, b) = start_goal(world);
            assert!(s.is_free(a) && s.is_free(b), "{world:?} {p:?}");
        }
    }
}
