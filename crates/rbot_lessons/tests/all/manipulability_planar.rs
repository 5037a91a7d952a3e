//! Behaviour of the `manipulability_planar` lesson, driven through AccessKit like a student would:
//! find the sliders by their labels, move them, read the values shown.

#![allow(
    clippy::float_cmp,
    reason = "the values shown are compared exactly on purpose"
)]

use crate::common;

use common::{click, from_url, harness, harness_with, shown};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use rbot_lessons::Lesson as _;
use rbot_lessons::lessons::manipulability_planar::{ManipulabilityPlanar, Robot};
use rbot_test_support::WIDE;

#[test]
fn moving_the_elbow_slider_to_zero_shows_a_singular_configuration() {
    let mut h = harness::<ManipulabilityPlanar>();
    h.run();
    assert!(
        h.query_by_label_contains("Singular configuration")
            .is_none(),
        "the default pose is regular"
    );
    let w_before = shown(&h, "w = √det(J Jᵀ)");
    assert_ne!(w_before, "0");

    h.get_by_role_and_label(Role::Slider, "θ2")
        .set_value_accesskit(0.0);
    h.get_by_role_and_label(Role::Slider, "θ3")
        .set_value_accesskit(0.0);
    h.run();

    assert!(h.state().joint_angles_rad()[1].abs() < 1e-12, "θ2 is 0");
    assert_eq!(
        shown(&h, "w = √det(J Jᵀ)"),
        "0",
        "stretched: w is exactly zero"
    );
    assert_eq!(shown(&h, "κ = σ1/σ2"), "∞");
    assert_eq!(shown(&h, "rank J"), "1");
    h.get_by_label_contains("Singular configuration");
}

#[test]
fn two_link_arm_at_a_right_angle_has_unit_measure() {
    let mut h = harness::<ManipulabilityPlanar>();
    h.run();
    h.get_by_label("2R arm").click();
    h.run();
    assert_eq!(h.state().robot(), Robot::TwoR);
    assert!(
        h.query_by_role_and_label(Role::Slider, "θ3").is_none(),
        "a 2R arm has two joint sliders"
    );
    h.get_by_role_and_label(Role::Slider, "l1")
        .set_value_accesskit(1.0);
    h.get_by_role_and_label(Role::Slider, "l2")
        .set_value_accesskit(1.0);
    h.get_by_role_and_label(Role::Slider, "θ2")
        .set_value_accesskit(90.0);
    h.run();
    // w = l1 l2 |sin θ2| = 1 and σ = (golden ratio, its inverse).
    assert_eq!(shown(&h, "w = √det(J Jᵀ)"), "1.000");
    assert_eq!(shown(&h, "σ1"), "1.618");
    assert_eq!(shown(&h, "σ2"), "0.6180");
    let query = h.state().to_query();
    assert!(
        query.contains(&("robot".to_owned(), "2r".to_owned())),
        "{query:?}"
    );
    assert!(
        query.contains(&("q".to_owned(), "30,90".to_owned())),
        "{query:?}"
    );
}

#[test]
fn slider_angles_are_degrees_and_the_state_radians() {
    let mut h = harness::<ManipulabilityPlanar>();
    h.run();
    h.get_by_role_and_label(Role::Slider, "θ1")
        .set_value_accesskit(45.0);
    h.run();
    let q = h.state().joint_angles_rad()[0];
    assert!(
        (q - std::f64::consts::FRAC_PI_4).abs() < 1e-12,
        "θ1 = {q} rad"
    );
    // The tip moved: x is the sum of l cos φ with φ = 45°, 95°, 135° for the default 3R pose.
    let expected_x: f64 = [45.0f64, 95.0, 135.0]
        .iter()
        .map(|d| d.to_radians().cos())
        .sum();
    assert_eq!(shown(&h, "x"), format!("{expected_x:.4}"));
}

#[test]
fn exercise_two_accepts_the_right_measure_and_rejects_a_wrong_one() {
    let mut h = harness::<ManipulabilityPlanar>();
    h.run();
    h.get_by_label("w").scroll_to_me();
    h.run();
    let input = h.get_by_label("w");
    input.focus();
    input.type_text("2");
    h.run();
    click(&mut h, "Check 2");
    h.get_by_label_contains("Not yet.");

    // Start again from a fresh lesson (clears the typed answer).
    h.state_mut().reset();
    h.run();
    h.get_by_label("w").scroll_to_me();
    h.run();
    let input = h.get_by_label("w");
    input.focus();
    input.type_text("0");
    h.run();
    click(&mut h, "Check 2");
    h.get_by_label_contains("✔ Correct.");
}

#[test]
fn exercise_three_checks_the_pose_on_the_sliders() {
    let mut h = harness::<ManipulabilityPlanar>();
    h.run();
    click(&mut h, "Check 3");
    h.get_by_label_contains("not singular");
    // Fold the second and third links back: θ = (0, 180°, 180°).
    h.get_by_role_and_label(Role::Slider, "θ1")
        .set_value_accesskit(0.0);
    h.get_by_role_and_label(Role::Slider, "θ2")
        .set_value_accesskit(180.0);
    h.get_by_role_and_label(Role::Slider, "θ3")
        .set_value_accesskit(180.0);
    h.run();
    click(&mut h, "Check 3");
    h.get_by_label_contains("✔ Correct.");
}

/// The singular pose of homework 16 (stretched straight up) with both ellipses: the velocity ellipse
/// is a segment, the force ellipse is unbounded along the arm, the red arrows mark the lost direction.
#[test]
fn singular_pose_snapshot() {
    let lesson = from_url::<ManipulabilityPlanar>("robot=3r&q=90,0,0&ellipse=both&fscale=0.8");
    let mut h = harness_with(lesson, WIDE);
    h.run();
    h.get_by_label_contains("Singular configuration");
    h.snapshot("lessons/manipulability_planar_singular");
}

#[test]
fn the_errata_panel_checks_the_notes_at_the_current_pose() {
    let mut h = harness::<ManipulabilityPlanar>();
    h.run();
    let header = "Errata in the notes, §4.5 (checked live)";
    h.get_by_label(header).scroll_to_me();
    h.run();
    h.get_by_label(header).click();
    h.run();
    // Default 3R pose: FK and Jacobian errata confirmed, and the 2 × 3 J has no inverse.
    assert_eq!(
        h.get_all_by_label_contains("Confirmed at this pose")
            .count(),
        2
    );
    h.get_by_label_contains("the notes' form does not exist for this non-square J");

    // Stretched out (θ = 0) the notes' FK and Jacobian happen to be right and the ellipsoid is not
    // checkable: the panel says so instead of "confirming" anything.
    click(&mut h, "Stretched");
    assert_eq!(h.state().joint_angles_rad(), &[0.0, 0.0, 0.0]);
    // Back down to the panel (widgets scrolled out of view are not in the AccessKit tree).
    h.get_by_label(header).scroll_to_me();
    h.run();
    h.get_by_label_contains("Not checked at this pose")
        .scroll_to_me();
    h.run();
    assert!(
        h.query_by_label_contains("Confirmed at this pose")
            .is_none()
    );
    assert_eq!(
        h.get_all_by_label_contains("At this pose both forms agree")
            .count(),
        2
    );
    h.get_by_label_contains("Not checked at this pose");
}
