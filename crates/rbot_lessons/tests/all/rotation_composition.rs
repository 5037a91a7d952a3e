//! Behaviour of the `rotation_composition` lesson, driven through AccessKit: edit the steps, scrub
//! and play, compare the reversed order, answer the exercises.

#![allow(
    clippy::float_cmp,
    reason = "the values shown are compared exactly on purpose"
)]

use crate::common;

use common::{click, from_url, harness, harness_with, shown};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use rbot_core::rotation::{Axis, ElementaryRotation, Frame, compose};
use rbot_lessons::Lesson as _;
use rbot_lessons::lessons::rotation_composition::{
    RotationComposition, angle_between, as_current_axes, as_fixed_axes, factor_order,
    frames_swapped, reversed,
};
use rbot_test_support::{NARROW, WIDE};

#[test]
fn the_default_is_the_notes_example_written_in_multiplication_order() {
    let mut h = harness::<RotationComposition>();
    h.run();
    h.get_by_label("R₂ = R_x(45°) · R_z(30°)");
    h.get_by_role(Role::Canvas);
    // The product (3.4.29) with the corrected second row: r₂₁ = cos 45° sin 30° = 0.354.
    click(&mut h, "Erratum in the notes: (3.4.29)");
    h.get_by_label_contains("rbot computes r₂₁ = 0.354");
}

#[test]
fn a_fixed_axis_step_goes_to_the_left_and_the_scrubber_shows_partial_products() {
    let mut h = harness::<RotationComposition>();
    h.run();
    // Make step 2 a fixed-axis turn: its matrix moves in front.
    let n = h.get_all_by_label("fixed").count();
    h.get_all_by_label("fixed")
        .nth(1)
        .expect("step 2 has a fixed button")
        .click_accesskit();
    h.run();
    assert_eq!(
        h.state().steps()[1].frame,
        Frame::Fixed,
        "{n} {:?}",
        h.state().steps()
    );
    h.get_by_label("R₂ = R_z(30°) · R_x(45°)");
    h.get_by_role_and_label(Role::Slider, "steps applied")
        .set_value_accesskit(1.0);
    h.run();
    assert_eq!(h.state().shown(), 1);
    h.get_by_label("R₁ = R_x(45°)");
    assert!(
        h.state()
            .to_query()
            .contains(&("at".to_owned(), "1".to_owned()))
    );
    // Angles are degrees on the sliders, radians inside.
    h.get_by_role_and_label(Role::Slider, "angle 1")
        .set_value_accesskit(-90.0);
    h.run();
    assert!((h.state().steps()[0].angle + std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    h.get_by_label("R₁ = R_x(-90°)");
}

#[test]
fn add_move_and_remove_steps() {
    let mut h = harness::<RotationComposition>();
    h.run();
    click(&mut h, "Add step");
    assert_eq!(h.state().steps().len(), 3);
    h.get_by_label("R₃ = R_x(45°) · R_z(30°) · R_z(30°)");
    for _ in 0..5 {
        click(&mut h, "Add step");
    }
    assert_eq!(h.state().steps().len(), 6, "at most six steps");
    click(&mut h, "Clear");
    assert!(h.state().steps().is_empty());
    h.get_by_label("R₀ = I");
    h.state_mut().set_steps(&[
        ElementaryRotation {
            axis: Axis::X,
            angle: 0.5,
            frame: Frame::Current,
        },
        ElementaryRotation {
            axis: Axis::Y,
            angle: 0.25,
            frame: Frame::Fixed,
        },
    ]);
    h.run();
    h.get_all_by_label("↓")
        .next()
        .expect("a move-down button")
        .click();
    h.run();
    assert_eq!(h.state().steps()[0].axis, Axis::Y);
    h.get_all_by_label("✕")
        .next()
        .expect("a remove button")
        .click();
    h.run();
    assert_eq!(h.state().steps().len(), 1);
    assert_eq!(h.state().steps()[0].axis, Axis::X);
}

#[test]
fn reversing_the_order_changes_the_result_but_swapping_the_frames_restores_it() {
    let mut h = harness::<RotationComposition>();
    h.run();
    h.get_by_label("Reverse order: compare side by side")
        .click();
    h.run();
    // x then z about current axes does not commute.
    let steps = h.state().steps().to_vec();
    let apart = angle_between(&compose(&steps), &compose(&reversed(&steps)));
    assert!(apart > 0.1);
    assert_eq!(
        shown(&h, "R′ vs R"),
        format!("differ by a rotation of {:.1}°", apart.to_degrees())
    );
    assert!(shown(&h, "R″ vs R").starts_with("the same rotation"));
    h.get_by_label("R″ = R_x(45°) · R_z(30°)").scroll_to_me();
    h.get_by_label("R′ = R_z(30°) · R_x(45°)");
    // Two turns about the same axis commute.
    h.state_mut().set_steps(&[
        ElementaryRotation {
            axis: Axis::Z,
            angle: 0.5,
            frame: Frame::Current,
        },
        ElementaryRotation {
            axis: Axis::Z,
            angle: 1.0,
            frame: Frame::Fixed,
        },
    ]);
    h.run();
    assert_eq!(shown(&h, "R′ vs R"), "the same rotation");
}

#[test]
fn fixed_steps_equal_current_steps_in_reverse_for_every_list() {
    let s = from_url::<RotationComposition>("steps=xf30,yc-20,zf40,xc90,yf15");
    let steps = s.steps();
    assert!((compose(&as_current_axes(steps)) - compose(steps)).norm() < 1e-14);
    assert!((compose(&as_fixed_axes(steps)) - compose(steps)).norm() < 1e-14);
    // All fixed: the same turns about current axes in reverse order.
    let fixed = from_url::<RotationComposition>("steps=xf30,yf-20,zf40");
    let mut current = reversed(fixed.steps());
    for s in &mut current {
        s.frame = Frame::Current;
    }
    assert!((compose(&current) - compose(fixed.steps())).norm() < 1e-14);
    assert_eq!(factor_order(steps), vec![4, 2, 0, 1, 3]);
}

#[test]
fn play_animates_step_by_step() {
    let mut h = harness::<RotationComposition>();
    h.run();
    click(&mut h, "Play");
    assert!(h.state().is_playing());
    assert_eq!(
        h.state().shown(),
        0,
        "play starts from the beginning when all were applied"
    );
    h.get_by_label("Pause");
    let mut ticks = 0;
    while h.state_mut().step(0.2) {
        ticks += 1;
        assert!(ticks < 50);
    }
    h.run();
    assert_eq!(h.state().shown(), 2);
    h.get_by_label("Play");
}

fn check_build(h: &mut Harness<'_, RotationComposition>) {
    click(h, "Check 1");
}

#[test]
fn exercise_one_accepts_the_sequence_and_its_equivalent_and_hints_otherwise() {
    let mut h = harness::<RotationComposition>();
    h.run();
    let task = h.state().build_task();
    h.state_mut().set_steps(&frames_swapped(&task));
    h.run();
    check_build(&mut h);
    h.get_by_label_contains("✘ Not yet.");
    h.state_mut().set_steps(&task);
    h.run();
    check_build(&mut h);
    h.get_by_label_contains("✔ Correct. Your frame is {g}");
    // Same frame, other sequence: the product's factors as current-axis turns.
    h.state_mut().set_steps(&as_current_axes(&task));
    h.run();
    check_build(&mut h);
    h.get_by_label_contains("A different sequence, but the same frame");
}

#[test]
fn exercise_two_accepts_the_right_product_only_and_new_exercise_redraws() {
    let mut h = harness::<RotationComposition>();
    h.run();
    let choices = h.state().product_choices();
    let task = h.state().product_task();
    let target = compose(&task);
    let right = choices
        .iter()
        .position(|c| (c.matrix() - target).norm() < 1e-9)
        .expect("a right choice");
    let wrong = choices
        .iter()
        .position(|c| (c.matrix() - target).norm() > 1e-6)
        .expect("a wrong choice");
    let label = |i: usize| format!("R = {}", choices[i].text());
    click(&mut h, &label(wrong));
    click(&mut h, "Check 2");
    h.get_by_label_contains("✘ Not yet.");
    click(&mut h, &label(right));
    click(&mut h, "Check 2");
    h.get_by_label_contains("✔ Correct.");
    let seed = h.state().seed();
    click(&mut h, "New exercise");
    assert_ne!(h.state().seed(), seed);
    assert!(h.query_by_label_contains("✔ Correct.").is_none());
    let query = h.state().to_query();
    assert!(query.iter().any(|(k, _)| k == "seed"), "{query:?}");
}

#[test]
fn a_link_reproduces_the_exercise() {
    let a = from_url::<RotationComposition>("seed=4242");
    let b = from_url::<RotationComposition>("seed=4242");
    assert_eq!(a.build_task(), b.build_task());
    assert_eq!(a.product_choices(), b.product_choices());
    assert_ne!(
        a.build_task(),
        from_url::<RotationComposition>("seed=4243").build_task()
    );
}

#[test]
fn bad_links_give_issues() {
    let mut lesson = RotationComposition::default();
    let (query, _) = rbot_lessons::Query::parse("steps=xc10,qq&at=9&reverse=2&seed=x");
    let issues = lesson.apply_query(&query);
    let names: Vec<&str> = issues.iter().map(|i| i.name.as_str()).collect();
    assert_eq!(names, ["steps", "at", "reverse", "seed"], "{issues:?}");
    assert!(issues[0].reason.contains("step 2"), "{}", issues[0].reason);
}

/// Reverse comparison with a fixed-axis sequence, partway through: ghosts, the step axis and its
/// arc, and the reversed frame beside it.
#[test]
fn reverse_snapshot() {
    let lesson = from_url::<RotationComposition>("steps=xf30,yf20,zf40&at=2&reverse=1&goal=0");
    let mut h = harness_with(lesson, WIDE);
    h.run();
    h.snapshot("lessons/rotation_composition_reverse");
}

#[test]
fn narrow_layout_shows_the_view_and_the_steps() {
    let mut h = harness_with(RotationComposition::default(), NARROW);
    h.run();
    h.get_by_role(Role::Canvas);
    h.get_by_label("R₂ = R_x(45°) · R_z(30°)");
}
