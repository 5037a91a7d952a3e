//! Behaviour of the `rodrigues` lesson, driven through AccessKit like a student would: move the θ
//! and N sliders, press the axis and angle buttons, answer the exercises, read the values shown.

#![allow(
    clippy::float_cmp,
    reason = "values read back from a URL or set by a slider are compared exactly on purpose"
)]

use crate::common;

use common::{click, from_url, harness, harness_with, scroll_to, shown};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use rbot_lessons::Lesson as _;
use rbot_lessons::lessons::rodrigues::{ExerciseInstance, Rodrigues};
use rbot_test_support::{NARROW, WIDE};

#[test]
fn the_theta_slider_is_in_degrees_and_the_log_recovers_it() {
    let mut h = harness::<Rodrigues>();
    h.run();
    h.get_by_role_and_label(Role::Slider, "θ")
        .set_value_accesskit(90.0);
    h.run();
    assert!((h.state().theta_deg() - 90.0).abs() < 1e-9);
    assert_eq!(shown(&h, "tr R"), "1.0000", "tr R = 1 + 2 cos 90°");
    assert_eq!(shown(&h, "θ recovered"), "90.0°");
    assert_eq!(
        shown(&h, "axis recovered"),
        "(   0.577,    0.577,    0.577)"
    );
    assert_eq!(
        shown(&h, "branch"),
        "regular: axis from the skew part (R − Rᵀ)/2"
    );

    // −90° is 90° about the flipped axis.
    h.get_by_role_and_label(Role::Slider, "θ")
        .set_value_accesskit(-90.0);
    h.run();
    assert_eq!(shown(&h, "θ recovered"), "90.0°");
    assert_eq!(
        shown(&h, "axis recovered"),
        "(  -0.577,   -0.577,   -0.577)"
    );
    h.get_by_label_contains("by flipping the axis");

    // θ and θ + 360° are the same rotation.
    h.get_by_role_and_label(Role::Slider, "θ")
        .set_value_accesskit(300.0);
    h.run();
    let r300 = h.state().rotation().unwrap();
    h.get_by_role_and_label(Role::Slider, "θ")
        .set_value_accesskit(-60.0);
    h.run();
    let r_minus_60 = h.state().rotation().unwrap();
    assert!((r300 - r_minus_60).norm() < 1e-12);
    assert_eq!(shown(&h, "θ recovered"), "60.0°");
}

#[test]
fn more_series_terms_shrink_the_error() {
    let mut h = harness::<Rodrigues>();
    h.run();
    let slider = "N";
    h.get_by_role_and_label(Role::Slider, slider)
        .set_value_accesskit(1.0);
    h.run();
    let coarse: f64 = shown(&h, "‖R − S_N‖").parse().unwrap();
    h.get_by_role_and_label(Role::Slider, slider)
        .set_value_accesskit(20.0);
    h.run();
    assert_eq!(h.state().terms(), 20);
    let fine = shown(&h, "‖R − S_N‖");
    let fine: f64 = fine.parse().unwrap_or_else(|_| panic!("{fine}"));
    assert!(coarse > 0.1, "{coarse}");
    assert!(fine < 1e-12, "{fine}");
    let query = h.state().to_query();
    assert!(
        query.contains(&("n".to_owned(), "20".to_owned())),
        "{query:?}"
    );
}

#[test]
fn a_zero_axis_gets_a_message_and_no_numbers() {
    let mut h = harness::<Rodrigues>();
    h.run();
    click(&mut h, "zero");
    h.get_by_label_contains("The axis is the zero vector");
    assert!(h.query_by_label("tr R").is_none(), "no log of a missing R");
    assert!(h.query_by_label_contains("NaN").is_none());
    click(&mut h, "z");
    assert!(
        h.query_by_label_contains("The axis is the zero vector")
            .is_none()
    );
    h.get_by_label_contains("The axis is a unit vector");
}

#[test]
fn the_branches_near_zero_and_near_pi_are_explained() {
    let mut h = harness::<Rodrigues>();
    h.run();
    click(&mut h, "179°");
    scroll_to(&mut h, "branch");
    assert_eq!(
        shown(&h, "branch"),
        "near π: axis from the symmetric part (R + Rᵀ)/2"
    );
    h.get_by_label_contains("largest diagonal entry");
    click(&mut h, "0.001°");
    scroll_to(&mut h, "branch");
    assert_eq!(shown(&h, "branch"), "small angle: series for θ/sin θ");
    click(&mut h, "0°");
    scroll_to(&mut h, "axis recovered");
    assert_eq!(shown(&h, "axis recovered"), "undefined (θ = 0)");
    h.get_by_label_contains("the axis is undefined");
}

#[test]
fn exercise_one_accepts_theta_and_its_equivalents_and_hints_otherwise() {
    let instance = ExerciseInstance::from_seed(1);
    let deg = instance.angle.to_degrees();
    for (answer, right) in [
        (format!("{deg:.1}"), true),
        (format!("{:.1}", 360.0 - deg), true),
        (format!("{:.1}", deg + 20.0), false),
    ] {
        let mut h = harness::<Rodrigues>();
        h.run();
        scroll_to(&mut h, "θ in degrees");
        let input = h.get_by_label("θ in degrees");
        input.focus();
        input.type_text(&answer);
        h.run();
        click(&mut h, "Check 1");
        if right {
            h.get_by_label_contains("✔ Correct.");
        } else {
            let hint = h.get_by_label_contains("Not yet.").value().unwrap();
            assert!(hint.contains("tr R"), "{hint}");
            assert!(
                !hint.contains(&format!("{deg:.0}°")),
                "no bare answer: {hint}"
            );
        }
    }
}

#[test]
fn exercise_two_checks_the_controls_and_new_exercise_changes_the_seed() {
    let mut h = harness::<Rodrigues>();
    h.run();
    click(&mut h, "Check 2");
    h.get_by_label_contains("Not yet.");
    let instance = h.state().exercise();
    let a = instance.target_axis;
    // The flipped axis with the opposite angle is the same rotation.
    h.state_mut().set_axis([-a.x, -a.y, -a.z]);
    h.state_mut()
        .set_theta_deg(-instance.target_angle.to_degrees());
    h.run();
    click(&mut h, "Check 2");
    h.get_by_label_contains("✔ Correct.");

    let before = h.state().seed();
    click(&mut h, "New exercise");
    assert_ne!(h.state().seed(), before);
    assert!(h.query_by_label_contains("✔ Correct.").is_none());
    let query = h.state().to_query();
    assert!(query.iter().any(|(k, _)| k == "seed"), "{query:?}");
}

#[test]
fn a_link_reproduces_the_state() {
    let lesson = from_url::<Rodrigues>("axis=0,0,2&theta=-120&n=7&seed=42");
    assert_eq!(lesson.axis(), [0.0, 0.0, 2.0]);
    assert_eq!(lesson.theta_deg(), -120.0);
    assert_eq!(lesson.terms(), 7);
    assert_eq!(lesson.seed(), 42);
    let mut lesson = Rodrigues::default();
    let (query, _) = rbot_lessons::Query::parse("theta=9999&axis=a,b,c&n=x&seed=-1&cam=1");
    let issues = lesson.apply_query(&query);
    assert_eq!(issues.len(), 5, "{issues:?}");
    assert!(issues.iter().all(|i| !i.reason.is_empty()));
}

/// The half turn about x (θ = 180°, the delicate branch of the logarithm), in the wide layout.
#[test]
fn half_turn_snapshot() {
    let mut h = harness_with(from_url::<Rodrigues>("axis=1,0,0&theta=180&n=10"), WIDE);
    h.run();
    h.get_by_label_contains("θ ≈ 180°").scroll_to_me();
    h.run();
    h.snapshot("lessons/rodrigues_half_turn");
}

/// A zero axis in the narrow layout: the message instead of matrices.
#[test]
fn zero_axis_narrow_snapshot() {
    let mut h = harness_with(from_url::<Rodrigues>("axis=0,0,0"), NARROW);
    h.run();
    h.get_by_label_contains("The axis is the zero vector");
    h.snapshot("lessons/rodrigues_zero_axis_narrow");
}
