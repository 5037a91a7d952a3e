//! Behaviour of the `paden_kahan` lesson, driven through AccessKit: each subproblem read from a URL
//! with a hand-made case shows rbot_core's solutions (two, one, none with the reason, infinitely
//! many), dragging p in the 3D view changes them, the picker switches subproblems, the elbow
//! manipulator's walk-through goes through its four steps to a tiny FK residual (or stops at the
//! failing step of an unreachable target), the branch picker follows another solution, the
//! exercise checks answers, and bad URLs are reported.

#![allow(
    clippy::float_cmp,
    reason = "the values shown are compared exactly on purpose"
)]

use crate::common;

use common::{answer, click, from_url, harness, harness_with, scroll_to, shown};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use nalgebra::Vector3;
use rbot_core::ik::{self, Solutions};
use rbot_core::robot::presets;
use rbot_lessons::format;
use rbot_lessons::lessons::paden_kahan::{
    Mode, PadenKahan, PkExercise, STEPS, UNREACHABLE_TARGET, subproblem_camera, target_pose,
};
use rbot_lessons::{Lesson as _, Query};
use rbot_test_support::{NARROW, WIDE, drag};

fn lesson_harness(url: &str) -> Harness<'static, PadenKahan> {
    let mut h = harness_with(from_url::<PadenKahan>(url), WIDE);
    h.run();
    h
}

/// The angles rbot_core finds, as the lesson shows them.
fn degrees(ts: &[f64]) -> Vec<String> {
    ts.iter().map(|t| format::degrees(*t)).collect()
}

#[test]
fn subproblem_1_from_a_url_shows_rbot_cores_angle() {
    let mut h = lesson_harness("sub=1&w=0,0,1&p=1,0,0.5&q=0,1,0.5");
    let sp = ik::subproblem1(
        &Vector3::z(),
        &Vector3::zeros(),
        &Vector3::new(1.0, 0.0, 0.5),
        &Vector3::new(0.0, 1.0, 0.5),
    )
    .expect("posed");
    let Solutions::Finite(ts) = sp.solutions else {
        panic!("one solution")
    };
    scroll_to(&mut h, "solutions");
    assert_eq!(shown(&h, "solutions"), "1");
    assert_eq!(shown(&h, "θ (solution 1)"), degrees(&ts)[0]);
    assert_eq!(shown(&h, "θ (solution 1)"), "90.0°");
    h.get_by_label_contains("3D view: subproblem 1, one solution");
}

#[test]
fn subproblem_2_from_a_url_shows_both_pairs() {
    // Axes z (outer) and y (inner) through the origin; x̂ to (0, 0.6, 0.8): α = 0.8, β = 0, γ² = 0.36.
    let mut h = lesson_harness("sub=2&w1=0,0,1&w2=0,1,0&p=1,0,0&q=0,0.6,0.8");
    let sp = ik::subproblem2(
        &Vector3::z(),
        &Vector3::y(),
        &Vector3::zeros(),
        &Vector3::x(),
        &Vector3::new(0.0, 0.6, 0.8),
    )
    .expect("posed");
    let Solutions::Finite(pairs) = sp.solutions else {
        panic!("finite")
    };
    assert_eq!(pairs.len(), 2);
    scroll_to(&mut h, "solutions");
    assert_eq!(shown(&h, "solutions"), "2");
    assert_eq!(shown(&h, "γ²"), format::number(sp.gamma_squared, 4));
    for (k, [t1, t2]) in pairs.iter().enumerate() {
        assert_eq!(
            shown(&h, &format!("solution {}", k + 1)),
            format!(
                "θ₁ = {}, θ₂ = {}",
                format::degrees(*t1),
                format::degrees(*t2)
            )
        );
    }
}

#[test]
fn subproblem_3_from_a_url_shows_two_angles() {
    // (cos θ, sin θ, 0) is √(2 − 2 sin θ) from ŷ: at distance 1 for θ = 30° and 150°.
    let mut h = lesson_harness("sub=3&w=0,0,1&p=1,0,0&q=0,1,0&delta=1");
    let sp = ik::subproblem3(
        &Vector3::z(),
        &Vector3::zeros(),
        &Vector3::x(),
        &Vector3::y(),
        1.0,
    )
    .expect("posed");
    let want = degrees(&sp.solutions.values());
    scroll_to(&mut h, "solutions");
    assert_eq!(shown(&h, "solutions"), "2");
    assert_eq!(shown(&h, "θ (solution 1)"), want[0]);
    assert_eq!(shown(&h, "θ (solution 2)"), want[1]);
    let mut got = [shown(&h, "θ (solution 1)"), shown(&h, "θ (solution 2)")];
    got.sort();
    assert_eq!(got, ["150.0°", "30.0°"]);
}

#[test]
fn no_solution_cases_say_why() {
    let mut h = lesson_harness("sub=1&p=1,0,0&q=0,1,0.5");
    scroll_to(&mut h, "solutions");
    assert_eq!(shown(&h, "solutions"), "none");
    h.get_by_label_contains("p and q are at different heights along ω");
    h.get_by_label_contains("3D view: subproblem 1, no solution");

    let mut h = lesson_harness("sub=3&p=1,0,0&q=0,1,0&delta=3");
    scroll_to(&mut h, "solutions");
    assert_eq!(shown(&h, "solutions"), "none");
    h.get_by_label_contains("the circles do not meet");

    let mut h = lesson_harness("sub=2&w1=0,0,1&w2=1,0,0&p=0,1,0&q=0,1,0.5");
    scroll_to(&mut h, "solutions");
    assert_eq!(shown(&h, "solutions"), "none");
    h.get_by_label_contains("different distances from r");

    let h = lesson_harness("sub=2&w1=0,0,1&w2=0,0,1");
    h.get_by_label_contains("the two axes of subproblem 2 are parallel");
}

#[test]
fn a_point_on_the_axis_has_infinitely_many_solutions() {
    let mut h = lesson_harness("sub=1&p=0,0,1&q=0,0,1");
    scroll_to(&mut h, "solutions");
    assert_eq!(shown(&h, "solutions"), "infinitely many");
    h.get_by_label_contains("Infinitely many: p is on the axis");
}

#[test]
fn dragging_p_in_the_view_changes_the_solutions() {
    let mut h = lesson_harness("sub=3");
    let before = h.state().subproblem3().expect("posed").solutions;
    scroll_to(&mut h, "θ (solution 1)");
    let shown_before = shown(&h, "θ (solution 1)");
    let view = h.get_by_label_contains("3D view: subproblem 3").rect();
    let p = Vector3::from(h.state().input(3).p);
    let ndc = subproblem_camera()
        .view_projection(view.width() / view.height())
        .project_point3(rbot_lessons::space::v3(&p));
    let at = egui::pos2(
        view.min.x + (ndc.x + 1.0) * 0.5 * view.width(),
        view.min.y + (1.0 - ndc.y) * 0.5 * view.height(),
    );
    drag(&mut h, at, at + egui::vec2(-60.0, 0.0));
    let moved = Vector3::from(h.state().input(3).p);
    assert!((moved - p).norm() > 0.1, "{p} → {moved}");
    let after = h.state().subproblem3().expect("posed").solutions;
    assert_ne!(before, after, "the solutions follow p");
    scroll_to(&mut h, "solutions");
    if let Some(t) = after.values().first() {
        assert_eq!(shown(&h, "θ (solution 1)"), format::degrees(*t));
        assert_ne!(shown(&h, "θ (solution 1)"), shown_before);
    }
    let q = h.state().to_query();
    assert!(q.iter().any(|(k, _)| k == "p"), "{q:?}");
    assert!(
        !q.iter().any(|(k, _)| k == "cam"),
        "the camera stayed: {q:?}"
    );
}

#[test]
fn the_picker_switches_subproblems() {
    let mut h = harness::<PadenKahan>();
    h.run();
    assert_eq!(h.state().mode(), Mode::One);
    click(&mut h, "Subproblem 2");
    assert_eq!(h.state().mode(), Mode::Two);
    h.get_by_label_contains("3D view: subproblem 2, 2 solutions");
    click(&mut h, "Subproblem 3");
    h.get_by_label_contains("3D view: subproblem 3, 2 solutions");
    click(&mut h, "Elbow manipulator");
    assert_eq!(h.state().mode(), Mode::Elbow);
    assert_eq!(
        h.state().to_query(),
        [("sub".to_owned(), "elbow".to_owned())]
    );
}

#[test]
fn the_helper_buttons_make_subproblems_1_and_2_solvable() {
    let mut h = lesson_harness("sub=1&p=1,0,0&q=0,1.5,1");
    click(&mut h, "Move q onto the circle of p");
    let sp = h.state().subproblem1().expect("posed");
    assert_eq!(sp.solutions.count(), Some(1), "{:?}", sp.solutions);
    let mut h = lesson_harness("sub=2&p=0,1,0&q=0.3,0,0.9");
    click(&mut h, "Scale q to the length of p");
    let sp = h.state().subproblem2().expect("posed");
    assert!(sp.solutions.infeasible().is_none(), "{:?}", sp.solutions);
}

#[test]
fn the_elbow_walk_through_reaches_a_tiny_residual() {
    let mut h = lesson_harness("sub=elbow");
    let ik = h.state().elbow_ik().expect("posed");
    assert_eq!(ik.solutions.len(), 8);
    scroll_to(&mut h, "solutions of the elbow");
    assert_eq!(shown(&h, "solutions of the elbow"), "8");
    let theta: Vec<String> = ik.solutions[0]
        .theta
        .iter()
        .map(|t| rbot_lessons::url_state::format_number(t.to_degrees(), 1))
        .collect();
    assert_eq!(
        shown(&h, "θ of this solution (°)"),
        format!("({})", theta.join(", "))
    );
    let titles = [
        "Step 1 of 4: subproblem 3 for joint 3",
        "Step 2 of 4: subproblem 2 for joints 1 and 2",
        "Step 3 of 4: subproblem 2 for joints 4 and 5",
        "Step 4 of 4: subproblem 1 for joint 6",
    ];
    for (k, title) in titles.iter().enumerate() {
        scroll_to(&mut h, title);
        assert_eq!(h.state().step(), k + 1);
        let fixes = shown(&h, "this step fixes");
        assert!(fixes.starts_with('θ'), "{fixes}");
        h.get_by_label_contains(&format!("solution 1 of 8, step {}", k + 1));
        if k + 1 < STEPS {
            click(&mut h, "Next");
        }
    }
    assert!(
        ik.solutions[0].residual < 1e-9,
        "{}",
        ik.solutions[0].residual
    );
    assert_eq!(
        shown(&h, "FK residual ‖T(θ) − T_d‖"),
        format::residual(ik.solutions[0].residual)
    );
    click(&mut h, "Next");
    assert_eq!(h.state().step(), STEPS, "Next stops at the last step");
    click(&mut h, "Back");
    assert_eq!(h.state().step(), 3);
    assert!(
        h.state()
            .to_query()
            .contains(&("step".to_owned(), "3".to_owned()))
    );
}

#[test]
fn the_branch_picker_follows_another_solution() {
    let mut h = lesson_harness("sub=elbow&step=4");
    click(&mut h, "Solution 3");
    assert_eq!(h.state().branch(), 2);
    let ik = h.state().elbow_ik().expect("posed");
    assert!(
        ik.solutions[2].residual < 1e-9,
        "{}",
        ik.solutions[2].residual
    );
    assert_eq!(
        shown(&h, "FK residual ‖T(θ) − T_d‖"),
        format::residual(ik.solutions[2].residual)
    );
    let want = format!("θ₆ = {}", format::degrees(ik.solutions[2].theta[5]));
    assert_eq!(shown(&h, "this step fixes"), want);
    assert!(
        h.state()
            .to_query()
            .contains(&("branch".to_owned(), "3".to_owned()))
    );
    h.get_by_label_contains("solution 3 of 8, step 4");
}

#[test]
fn an_unreachable_target_stops_at_the_failing_step_with_its_reason() {
    let url = format!(
        "sub=elbow&target={},{},{}",
        UNREACHABLE_TARGET[0], UNREACHABLE_TARGET[1], UNREACHABLE_TARGET[2]
    );
    let mut h = lesson_harness(&format!("{url}&rpy=0,0,0"));
    let ik = ik::elbow(
        &presets::elbow(),
        &target_pose(&UNREACHABLE_TARGET, &[0.0; 3]),
    )
    .expect("posed");
    assert!(ik.solutions.is_empty());
    scroll_to(&mut h, "solutions of the elbow");
    assert_eq!(shown(&h, "solutions of the elbow"), "none");
    scroll_to(&mut h, "Next");
    h.get_by_label_contains("Unreachable: subproblem 3 for joint 3 has no solution");
    h.get_by_label_contains("the circles do not meet");
    click(&mut h, "Next");
    assert_eq!(h.state().step(), 1, "the walk-through stops at step 1");
    h.get_by_label_contains("unreachable target, step 1");

    // The same from the UI: the preset button.
    let mut h = lesson_harness("sub=elbow&step=3");
    click(&mut h, "An unreachable target");
    assert_eq!(h.state().step(), 1);
    assert!(
        !h.state().to_query().iter().any(|(k, _)| k == "step"),
        "{:?}",
        h.state().to_query()
    );
}

#[test]
fn the_target_sliders_change_the_solutions() {
    let mut h = lesson_harness("sub=elbow");
    h.get_by_role_and_label(Role::Slider, "target z (m)")
        .set_value_accesskit(0.9);
    h.run();
    let ik = h.state().elbow_ik().expect("posed");
    scroll_to(&mut h, "solutions of the elbow");
    assert_eq!(ik.solutions.len(), 8);
    assert_eq!(shown(&h, "solutions of the elbow"), "8");
    assert!(
        h.state()
            .to_query()
            .iter()
            .any(|(k, v)| k == "target" && v == "0.3,0.6,0.9")
    );
}

fn seed_where(kind_is_angle: bool) -> u64 {
    (0..1000)
        .find(|&s| matches!(PkExercise::new(s), PkExercise::Angle { .. }) == kind_is_angle)
        .expect("both kinds occur")
}

#[test]
fn the_angle_exercise_accepts_equivalent_angles_and_hints_otherwise() {
    let seed = seed_where(true);
    let inst = PkExercise::new(seed);
    let want = inst.answer().expect("an angle");
    let url = format!("seed={seed}");
    let mut h = harness_with(from_url::<PadenKahan>(&url), WIDE);
    h.run();
    answer(
        &mut h,
        inst.answer_name(),
        &format!("{}", want + 45.0),
        "Check 1",
    );
    h.get_by_label_contains("Not yet.");
    let mut h = harness_with(from_url::<PadenKahan>(&url), WIDE);
    h.run();
    answer(
        &mut h,
        inst.answer_name(),
        &format!("{}", want - 360.0),
        "Check 1",
    );
    h.get_by_label_contains("Correct.");
}

#[test]
fn the_count_exercise_checks_the_number_of_solutions() {
    let seed = seed_where(false);
    let inst = PkExercise::new(seed);
    let want = inst.answer().expect("a count");
    let url = format!("sub=3&seed={seed}");
    let mut h = harness_with(from_url::<PadenKahan>(&url), WIDE);
    h.run();
    answer(
        &mut h,
        inst.answer_name(),
        &format!("{}", want + 1.0),
        "Check 1",
    );
    h.get_by_label_contains("Count where the two circles meet");
    let mut h = harness_with(from_url::<PadenKahan>(&url), WIDE);
    h.run();
    answer(&mut h, inst.answer_name(), &format!("{want}"), "Check 1");
    h.get_by_label_contains("Correct.");
    // "New exercise" draws another seed.
    click(&mut h, "New exercise");
    assert_ne!(h.state().seed(), seed);
}

#[test]
fn bad_urls_are_reported_and_ignored() {
    let names = |url: &str| -> Vec<String> {
        let mut lesson = PadenKahan::default();
        let (q, issues) = Query::parse(url);
        assert!(issues.is_empty(), "{issues:?}");
        lesson
            .apply_query(&q)
            .into_iter()
            .map(|i| format!("{}: {}", i.name, i.reason))
            .collect()
    };
    let issues = names("sub=4&p=3,0,0&q=a,b,c&w=1,2&seed=-1&cam=1,2");
    let keys: Vec<&str> = issues
        .iter()
        .map(|s| s.split(':').next().unwrap_or(""))
        .collect();
    assert_eq!(keys, ["sub", "p", "q", "w", "seed", "cam"], "{issues:?}");
    assert!(
        issues[1].contains("outside the allowed range"),
        "{issues:?}"
    );

    let issues = names("sub=elbow&p=1,0,0&w1=0,0,1&delta=1");
    assert_eq!(issues.len(), 3, "{issues:?}");
    assert!(
        issues[0].contains("belongs to the subproblems"),
        "{issues:?}"
    );

    let issues = names("sub=2&w=0,0,1&delta=1&target=0,0,0");
    assert_eq!(issues.len(), 3, "{issues:?}");
    assert!(issues[0].contains("w1 and w2"), "{issues:?}");

    let issues = names("sub=3&delta=-1");
    assert!(issues[0].contains("distance δ"), "{issues:?}");

    let issues = names("sub=elbow&target=2,0,0&rpy=0,0,999&step=0&branch=9");
    assert_eq!(issues.len(), 4, "{issues:?}");
    assert!(issues[3].contains("1 to 8"), "{issues:?}");

    let issues = names("sub=elbow&target=1.5,1.5,1&step=3&branch=2");
    assert_eq!(issues.len(), 2, "{issues:?}");
    assert!(issues[0].contains("unreachable"), "{issues:?}");
    assert!(issues[1].contains("no solution"), "{issues:?}");

    // A bad value leaves the default, and the lesson still draws.
    let mut lesson = PadenKahan::default();
    let (q, _) = Query::parse("sub=2&w1=0,0,0&p=NaN,0,0");
    let issues = lesson.apply_query(&q);
    assert_eq!(
        issues.len(),
        1,
        "a zero axis is kept and explained: {issues:?}"
    );
    let mut h = harness_with(lesson, NARROW);
    h.run();
    h.get_by_label_contains("has no direction");
}

/// The narrow layout of the elbow section, at step 2 (the shoulder subproblem).
#[test]
fn narrow_layout_shows_the_view_among_the_controls() {
    let mut h = harness_with(from_url::<PadenKahan>("sub=elbow&step=2"), NARROW);
    h.run();
    h.get_by_role(Role::Canvas);
    h.get_by_label_contains("Step 2 of 4");
    h.snapshot("lessons/paden_kahan_elbow_step2_narrow");
}

/// Subproblem 2 with both intersection points and the arcs of solution 1.
#[test]
fn subproblem_2_snapshot() {
    let mut h = lesson_harness("sub=2");
    h.snapshot("lessons/paden_kahan_subproblem2");
}

/// Step 3 of the elbow manipulator's walk-through: the wrist subproblem drawn on the arm.
#[test]
fn elbow_step_snapshot() {
    let mut h = lesson_harness("sub=elbow&step=3&branch=2");
    h.snapshot("lessons/paden_kahan_elbow_step3");
}

/// Subproblem 3 with no solution, in the narrow layout.
#[test]
fn subproblem_3_no_solution_narrow_snapshot() {
    let mut h = harness_with(from_url::<PadenKahan>("sub=3&delta=2.5"), NARROW);
    h.run();
    h.snapshot("lessons/paden_kahan_subproblem3_none_narrow");
}
