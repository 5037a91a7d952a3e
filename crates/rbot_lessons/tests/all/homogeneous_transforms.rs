//! Behaviour of the `homogeneous_transforms` lesson, driven through AccessKit: edit a frame, load
//! homework 8, type matrices into the checker, answer the exercise, read the values shown.

#![allow(
    clippy::float_cmp,
    reason = "values read back from a URL or set by a slider are compared exactly on purpose"
)]

use crate::common;

use common::{click, from_url, harness, harness_with, scroll_to, shown};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use rbot_core::se3;
use rbot_lessons::Lesson as _;
use rbot_lessons::lessons::homogeneous_transforms::{HW8_POINT, HomogeneousTransforms};
use rbot_lessons::space::vector_text;
use rbot_test_support::{NARROW, WIDE};

#[test]
fn moving_a_frame_slider_moves_the_point_coordinates_and_the_inverse_checks_out() {
    let mut h = harness::<HomogeneousTransforms>();
    h.run();
    // Frame {3} is selected: its θ slider is the one on screen.
    h.get_by_role_and_label(Role::Slider, "θ")
        .set_value_accesskit(0.0);
    h.run();
    assert_eq!(h.state().frames()[2].angle_deg, 0.0);
    let g = h.state().frames()[2].transform();
    let (r, _) = se3::parts(&g);
    assert!((r - nalgebra::Matrix3::identity()).norm() < 1e-15);
    let residual: f64 = shown(&h, "‖g g⁻¹ − I‖").parse().unwrap_or(1.0);
    assert!(residual < 1e-12, "{residual}");
    let notes: f64 = shown(&h, "with the notes' (3.6.8)").parse().unwrap();
    assert!(notes > 0.1, "the notes' inverse fails when p ≠ 0: {notes}");
    // The point is given in {3}: its coordinates there are as typed.
    scroll_to(&mut h, "in {3}");
    assert_eq!(shown(&h, "in {3}"), vector_text(&[0.4, 0.3, 0.5]));
}

#[test]
fn homework_8_shows_q0_in_every_frame() {
    let mut h = harness::<HomogeneousTransforms>();
    h.run();
    click(&mut h, "Homework 8");
    assert_eq!(h.state().frames().len(), 6);
    assert_eq!(h.state().selected(), 6);
    let coords = h.state().point_in_frames();
    scroll_to(&mut h, "in {s}");
    assert_eq!(shown(&h, "in {s}"), vector_text(&HW8_POINT));
    assert_eq!(shown(&h, "in {6}"), vector_text(coords[6].as_slice()));
    let query = h.state().to_query();
    assert!(
        query
            .iter()
            .any(|(k, v)| k == "f" && v.starts_with("z,-90,")),
        "{query:?}"
    );
}

#[test]
fn points_move_with_the_translation_and_vectors_do_not() {
    let mut h = harness::<HomogeneousTransforms>();
    h.run();
    scroll_to(&mut h, "difference");
    let lesson = h.state();
    let poses = rbot_lessons::lessons::homogeneous_transforms::chain_poses(lesson.frames());
    let (_, p) = se3::parts(&poses[3]);
    assert_eq!(shown(&h, "difference"), vector_text(p.as_slice()));
}

#[test]
fn the_order_of_the_factors_matters_and_inverses_map_back() {
    let mut h = harness::<HomogeneousTransforms>();
    h.run();
    scroll_to(&mut h, "inverses back");
    let diff: f64 = shown(&h, "‖reversed − g‖").parse().unwrap();
    assert!(diff > 0.1, "{diff}");
    assert_eq!(shown(&h, "inverses back"), vector_text(&[0.4, 0.3, 0.5]));
}

#[test]
fn the_checker_rejects_the_lab_matrix_and_accepts_the_half_turn() {
    let mut h = harness::<HomogeneousTransforms>();
    h.run();
    click(&mut h, "Lab (3.4.28)");
    scroll_to(&mut h, "matrix");
    h.get_by_label_contains("Not a rotation: det R = 0.000e0 ≈ 0");
    h.get_by_label_contains("Erratum (3.4.28) lab");
    assert_eq!(shown(&h, "distance (MR)"), "∞");
    click(&mut h, "diag(1, −1, −1)");
    h.get_by_label_contains("A rotation (to within 0.001)");
    h.get_by_label_contains("180.0°");
    click(&mut h, "Mirror");
    h.get_by_label_contains("reflection");
    click(&mut h, "4×4 bad row");
    h.get_by_label_contains("the bottom row is [0 0 1 1]");
    click(&mut h, "4×4 rigid");
    h.get_by_label_contains("A rigid transform");
}

#[test]
fn typed_matrices_get_clear_messages() {
    let mut h = harness::<HomogeneousTransforms>();
    h.run();
    for (text, message) in [
        ("1 0\n0 1", "Only 2 rows"),
        ("1 0 0\n0 one 0\n0 0 1", "“one” is not a number"),
        ("1 0 0\n0 1 0 0\n0 0 1", "Row 2 has 4 entries"),
        ("1 0 0\n0 inf 0\n0 0 1", "not a finite number"),
        ("0.7 -0.7 0\n0.7 0.7 0\n0 0 1", "not orthonormal"),
    ] {
        h.state_mut().set_matrix_text(text);
        h.run();
        scroll_to(&mut h, "matrix");
        h.get_by_label_contains(message);
    }
    let query = h.state().to_query();
    assert!(
        query.contains(&("m".to_owned(), "0.7,-0.7,0;0.7,0.7,0;0,0,1".to_owned())),
        "{query:?}"
    );
}

#[test]
fn the_exercise_accepts_the_answer_within_tolerance_and_hints_otherwise() {
    let inst = HomogeneousTransforms::default().exercise();
    let a = inst.answer();
    for (typed, right) in [
        (format!("{:.3}, {:.3}, {:.3}", a.x, a.y, a.z), true),
        (format!("{:.3} {:.3} {:.3}", a.x + 1.0, a.y, a.z), false),
        ("1, 2".to_owned(), false),
    ] {
        let mut h = harness::<HomogeneousTransforms>();
        h.run();
        scroll_to(&mut h, "coordinates");
        let input = h.get_by_label("coordinates");
        input.focus();
        input.type_text(&typed);
        h.run();
        click(&mut h, "Check 1");
        if right {
            h.get_by_label_contains("✔ Correct.");
        } else if typed == "1, 2" {
            h.get_by_label_contains("Type three numbers");
        } else {
            let hint = h.get_by_label_contains("Not yet.").value().unwrap();
            assert!(
                !hint.contains(&format!("{:.3}", a.y)),
                "no bare answer: {hint}"
            );
        }
    }
    let mut h = harness::<HomogeneousTransforms>();
    h.run();
    let before = h.state().seed();
    click(&mut h, "New exercise");
    assert_ne!(h.state().seed(), before);
}

/// Homework 8 loaded: six frames, q₀ and the coordinate steps along frame {6}, the vector arrows on.
#[test]
fn homework_8_snapshot() {
    let mut lesson = HomogeneousTransforms::default();
    lesson.load_homework_8();
    let mut h = harness_with(lesson, WIDE);
    h.run();
    scroll_to(&mut h, "in {6}");
    h.snapshot("lessons/homogeneous_transforms_hw8");
}

/// The checker with the notes' lab matrix in the narrow layout (scrolled to it).
#[test]
fn lab_matrix_narrow_snapshot() {
    let mut h = harness_with(from_url::<HomogeneousTransforms>("rev=1&vec=1"), NARROW);
    h.run();
    h.get_by_label_contains("Erratum (3.4.28) lab")
        .scroll_to_me();
    h.run();
    h.snapshot("lessons/homogeneous_transforms_lab_matrix_narrow");
}
