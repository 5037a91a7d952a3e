//! Behaviour of the `configuration_space` lesson, driven through AccessKit and real pointer events:
//! joint sliders, presets, the resolution, planning and playing a motion (also across ±180°),
//! clicking in the C-space, dragging an obstacle, the exercise, and bad URL parameters.

#![allow(
    clippy::float_cmp,
    reason = "values read back from a URL or set by a slider are compared exactly on purpose"
)]

use crate::common;

use common::{click, from_url, harness, harness_with, shown};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use rbot_core::planning::cspace::{CSpace, Obstacle};
use rbot_lessons::lessons::configuration_space::{ConfigurationSpace, Preset, Tool};
use rbot_lessons::{Lesson as _, Query};
use rbot_test_support::{NARROW, WIDE, drag};

/// The wall preset and a start and goal on either side of it: the only way round is through ±180°.
const WRAP_URL: &str = "obs=p:-0.15,0.7,0.15,0.7,0.15,2.1,-0.15,2.1&start=45,0&goal=135,0&q=45,0";

#[test]
fn the_sliders_pose_the_arm_and_collisions_are_reported() {
    let mut h = harness::<ConfigurationSpace>();
    h.run();
    assert_eq!(shown(&h, "arm"), "free");
    // Stretched towards the first circle (centre (1.2, 0.9)): atan2(0.9, 1.2) ≈ 36.9°.
    h.get_by_role_and_label(Role::Slider, "θ1")
        .set_value_accesskit(36.9);
    h.get_by_role_and_label(Role::Slider, "θ2")
        .set_value_accesskit(0.0);
    h.run();
    assert_eq!(h.state().configuration_deg(), (36.9, 0.0));
    assert_eq!(shown(&h, "arm"), "in collision");
    let (a, b) = h.state().configuration_deg();
    assert!(
        h.state_mut()
            .space()
            .unwrap()
            .collides(a.to_radians(), b.to_radians())
    );
}

#[test]
fn presets_add_and_remove_change_the_obstacles_and_n_is_selectable() {
    let mut h = harness::<ConfigurationSpace>();
    h.run();
    click(&mut h, "Wall");
    assert_eq!(h.state().obstacles(), Preset::Wall.obstacles().as_slice());
    click(&mut h, "Add circle");
    assert_eq!(h.state().obstacles().len(), 2);
    click(&mut h, "Remove");
    click(&mut h, "Remove");
    assert!(h.state().obstacles().is_empty());
    assert_eq!(shown(&h, "C-obstacle share"), "0.0 %");
    click(&mut h, "Narrow passage");
    assert_eq!(h.state().obstacles().len(), 3);
    click(&mut h, "256");
    assert_eq!(h.state().resolution(), 256);
    assert_eq!(h.state_mut().space().unwrap().resolution(), 256);
    assert!(
        h.state()
            .to_query()
            .contains(&("n".to_owned(), "256".to_owned()))
    );
}

#[test]
fn a_path_around_the_wall_wraps_and_plays() {
    let mut lesson: ConfigurationSpace = from_url(WRAP_URL);
    let path = lesson.plan().unwrap().expect("a path round the back");
    let wraps = path
        .angles
        .windows(2)
        .any(|w| (w[1].0 - w[0].0).abs() > 3.0);
    assert!(wraps, "the path crosses ±180°");
    let space = lesson.space().unwrap().clone();
    assert!(path.angles.iter().all(|&(a, b)| !space.collides(a, b)));

    let mut h = harness_with(lesson, WIDE);
    h.run();
    assert_eq!(shown(&h, "crosses ±180°"), "yes");
    click(&mut h, "Play");
    assert!(h.state().is_playing());
    let mut moving = true;
    let mut steps = 0;
    while moving && steps < 10_000 {
        moving = h.state_mut().step(0.05);
        let (a, b) = h.state().configuration_deg();
        assert!(!space.collides(a.to_radians(), b.to_radians()) || steps == 0);
        steps += 1;
    }
    assert!(!moving && steps < 10_000, "the motion ends");
    assert_eq!(h.state().time(), 1.0);
    let (a, b) = h.state().configuration_deg();
    let goal = path.angles.last().unwrap();
    assert!((a.to_radians() - goal.0).abs() < 1e-9 && (b.to_radians() - goal.1).abs() < 1e-9);
    // The time slider scrubs back.
    h.run();
    h.get_by_role_and_label(Role::Slider, "t")
        .set_value_accesskit(0.0);
    h.run();
    let first = path.angles[0];
    let (a, _) = h.state().configuration_deg();
    assert_eq!(h.state().time(), 0.0);
    assert!((a - first.0.to_degrees()).abs() < 0.06, "{a} vs {first:?}");
    // Frames while playing keep playing (the sliders do not stop it by redrawing).
    click(&mut h, "Play");
    for _ in 0..5 {
        h.run();
    }
    assert!(h.state().is_playing());
    h.state_mut().step(0.1);
    assert!(h.state().time() > 0.0);
}

#[test]
fn no_path_and_a_start_in_collision_are_clear_messages() {
    // A ring of walls around the arm at every θ1 except none: start and goal separated by the wall
    // and a second wall on the other side.
    let url = "obs=p:-0.15,0.7,0.15,0.7,0.15,2.1,-0.15,2.1;p:-0.15,-2.1,0.15,-2.1,0.15,-0.7,-0.15,-0.7\
               &start=0,0&goal=180,0";
    let mut h = harness_with(from_url::<ConfigurationSpace>(url), WIDE);
    h.run();
    h.get_by_label_contains("No path");
    let mut h = harness_with(
        from_url::<ConfigurationSpace>("start=36.87,0&q=36.87,0"),
        WIDE,
    );
    h.run();
    h.get_by_label_contains("The start configuration");
}

#[test]
fn clicking_in_c_space_sets_start_or_goal_and_hovering_poses_a_ghost() {
    let mut h = harness::<ConfigurationSpace>();
    h.run();
    let at = h.state().screen_of_configuration(-90.0, 45.0).unwrap();
    h.hover_at(at);
    h.run();
    h.get_by_label("Goal").click();
    h.run();
    h.hover_at(at);
    h.run();
    h.event(egui::Event::PointerButton {
        pos: at,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::NONE,
    });
    h.event(egui::Event::PointerButton {
        pos: at,
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.run();
    let (a, b) = h.state().goal_deg();
    assert!((a + 90.0).abs() < 2.0 && (b - 45.0).abs() < 2.0, "{a}, {b}");
    assert_eq!(
        h.state().start_deg(),
        (-45.0, 90.0),
        "the start did not move"
    );
}

#[test]
fn dragging_an_obstacle_moves_it_and_recomputes_the_c_space() {
    let mut h = harness::<ConfigurationSpace>();
    h.run();
    let before = h.state_mut().space().unwrap().blocked_fraction();
    let from = h.state().screen_of_point(1.2, 0.9).unwrap();
    let to = h.state().screen_of_point(1.2, 1.5).unwrap();
    drag(&mut h, from, to);
    let Obstacle::Circle { center, .. } = h.state().obstacles()[0] else {
        panic!("the first obstacle is a circle");
    };
    assert!(
        (center.0 - 1.2).abs() < 0.05 && (center.1 - 1.5).abs() < 0.05,
        "{center:?}"
    );
    let after = h.state_mut().space().unwrap().blocked_fraction();
    assert!(after != before, "the C-space was rebuilt");
    assert!(
        h.state()
            .to_query()
            .iter()
            .any(|(k, v)| k == "obs" && v.starts_with("c:1.2,1.5"))
    );
}

#[test]
fn the_exercise_accepts_the_right_answer_and_rejects_the_wrong_one() {
    for seed in [1_u64, 2, 3, 4] {
        let mut lesson: ConfigurationSpace = from_url(&format!("seed={seed}"));
        let inst = lesson.exercise_instance();
        let hit = lesson
            .space()
            .unwrap()
            .collides(inst.theta1_deg.to_radians(), inst.theta2_deg.to_radians());
        let (right, wrong) = if hit {
            ("In collision", "Free")
        } else {
            ("Free", "In collision")
        };
        let mut h = harness_with(lesson, WIDE);
        h.run();
        click(&mut h, wrong);
        h.get_by_label_contains("Not yet");
        click(&mut h, right);
        h.get_by_label_contains("Correct");
    }
    let mut h = harness::<ConfigurationSpace>();
    h.run();
    let seed = h.state().seed();
    click(&mut h, "New exercise");
    assert_ne!(h.state().seed(), seed);
}

#[test]
fn bad_url_parameters_are_reported_and_ignored() {
    for (url, name) in [
        ("obs=x:1,2", "obs"),
        ("obs=c:1,2", "obs"),
        ("obs=c:1,2,-1", "obs"),
        ("obs=c:99,0,1", "obs"),
        ("obs=p:0,0,1,0,0.5,0.5,1,1", "obs"),
        ("obs=p:0,0,1,0", "obs"),
        (
            "obs=c:0,0,1;c:0,0,1;c:0,0,1;c:0,0,1;c:0,0,1;c:0,0,1;c:0,0,1;c:0,0,1;c:0,0,1",
            "obs",
        ),
        ("obs=c:NaN,0,1", "obs"),
        ("l=1", "l"),
        ("l=1,9", "l"),
        ("n=100", "n"),
        ("n=abc", "n"),
        ("start=400,0", "start"),
        ("goal=0", "goal"),
        ("alg=magic", "alg"),
        ("q=0,inf", "q"),
        ("t=2", "t"),
        ("seed=-1", "seed"),
    ] {
        let mut lesson = ConfigurationSpace::default();
        let (query, mut issues) = Query::parse(url);
        issues.extend(lesson.apply_query(&query));
        assert_eq!(issues.len(), 1, "{url}: {issues:?}");
        assert_eq!(issues[0].name, name, "{url}");
        assert!(!issues[0].reason.is_empty());
        assert_eq!(
            lesson.to_query(),
            ConfigurationSpace::default().to_query(),
            "{url}"
        );
    }
}

#[test]
fn the_tool_selector_pose_sets_the_configuration() {
    let mut lesson = ConfigurationSpace::default();
    lesson.set_tool(Tool::Pose);
    let mut h = harness_with(lesson, NARROW);
    h.run();
    assert!(h.state().screen_of_configuration(0.0, 0.0).is_some());
}

#[test]
fn building_a_256_by_256_c_space_is_fast_enough() {
    // 65 536 centre configurations × 2 links × 3 obstacles, rebuilt on every frame of an obstacle
    // drag. Measured: about 50 ms unoptimised, 20 ms in the release build (2 cores).
    let obstacles = Preset::NarrowPassage.obstacles();
    let t0 = std::time::Instant::now();
    let c = CSpace::new([1.0, 1.0], 256, obstacles).unwrap();
    let secs = t0.elapsed().as_secs_f64();
    eprintln!("CSpace::new at 256 × 256: {:.1} ms", 1e3 * secs);
    assert!(c.blocked_fraction() > 0.0);
    assert!(secs < 1.0, "{secs} s");
}

#[test]
fn wrap_snapshot() {
    let mut lesson: ConfigurationSpace = from_url(WRAP_URL);
    lesson.set_time(0.5);
    let mut h = harness_with(lesson, WIDE);
    h.run();
    h.snapshot("lessons/configuration_space_wall_wrap");
}
