//! Behaviour of the `rigid_body_velocity` lesson, driven through AccessKit like a student would: move
//! the twist sliders, switch the constant frame, press the presets and Play, drag the point in the 3D
//! view, type exercise answers, read the values.

#![allow(
    clippy::float_cmp,
    reason = "the values shown are compared exactly on purpose"
)]

use crate::common;

use common::{answer, click, from_url, harness_with, shown, typed_numbers};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use rbot_lessons::Lesson as _;
use rbot_lessons::lessons::rigid_body_velocity::{Instance, RigidBodyVelocity, TwistFrame};
use rbot_test_support::{NARROW, WIDE, drag};

#[test]
fn homework_12_preset_shows_equal_twists_and_the_point_velocity() {
    let mut h = harness_with(RigidBodyVelocity::default(), WIDE);
    h.run();
    click(&mut h, "Homework 12: rotation about x");
    assert_eq!(shown(&h, "ω_s"), "(   1.000,    0.000,    0.000)");
    assert_eq!(shown(&h, "ω_b"), "(   1.000,    0.000,    0.000)");
    assert_eq!(shown(&h, "v_s"), "(   0.000,    0.000,    0.000)");
    // p = (0, 1, 0) at t = 0: ṗ = x × y = z in both frames.
    assert_eq!(
        shown(&h, "ṗ_s = ω_s × p_s + v_s"),
        "(   0.000,    0.000,    1.000)"
    );
    assert_eq!(
        shown(&h, "ṗ in {b} = ω_b × p_b + v_b"),
        "(   0.000,    0.000,    1.000)"
    );
    h.get_by_label_contains("Homework 12: the body turns about the x axis");
    // A quarter turn later the point is at (0, 0, 1) and moves along −y in space, still along z in
    // body coordinates.
    h.get_by_role_and_label(Role::Slider, "t")
        .set_value_accesskit(std::f64::consts::FRAC_PI_2);
    h.run();
    assert_eq!(
        shown(&h, "ṗ_s = ω_s × p_s + v_s"),
        "(   0.000,   -1.000,    0.000)"
    );
    assert_eq!(
        shown(&h, "ṗ in {b} = ω_b × p_b + v_b"),
        "(   0.000,    0.000,    1.000)"
    );
    assert_eq!(shown(&h, "speed"), "1.000 m/s");
}

#[test]
fn an_offset_spin_has_a_spatial_linear_velocity() {
    let mut h = harness_with(RigidBodyVelocity::default(), WIDE);
    h.run();
    click(&mut h, "Spin away from {s}");
    // Spinning about z at p = (1, 0, 0.5): v_s = p × ω = (0, −1, 0), v_b = 0.
    assert_eq!(shown(&h, "v_s"), "(   0.000,   -1.000,    0.000)");
    assert_eq!(shown(&h, "v_b"), "(   0.000,    0.000,    0.000)");
    h.get_by_role_and_label(Role::Slider, "vx")
        .set_value_accesskit(1.0);
    h.run();
    assert_eq!(shown(&h, "v_b"), "(   1.000,    0.000,    0.000)");
}

#[test]
fn finite_differences_match_the_twists() {
    let mut h = harness_with(RigidBodyVelocity::default(), WIDE);
    h.run();
    let w_b = shown(&h, "ω_b");
    assert_eq!(shown(&h, "(Rᵀ dR/dt)^∨"), w_b);
    assert_eq!(shown(&h, "(dR/dt Rᵀ)^∨"), shown(&h, "ω_s"));
    let off = shown(&h, "(dT/dt T⁻¹)^∨ vs V_s");
    assert!(
        off.starts_with("off by ") && off.contains('e'),
        "tiny: {off}"
    );
}

#[test]
fn space_frame_twist_is_held_constant() {
    let mut h = harness_with(RigidBodyVelocity::default(), WIDE);
    h.run();
    click(&mut h, "Space frame V_s");
    assert_eq!(h.state().frame(), TwistFrame::Space);
    assert_eq!(shown(&h, "ω_s"), "(   0.000,    0.000,    0.600)");
    assert_eq!(shown(&h, "v_s"), "(   0.400,    0.000,    0.100)");
    let q = h.state().to_query();
    assert!(
        q.contains(&("frame".to_owned(), "space".to_owned())),
        "{q:?}"
    );
}

#[test]
fn play_animates_and_the_slider_pauses() {
    let mut h = harness_with(RigidBodyVelocity::default(), WIDE);
    h.run();
    click(&mut h, "Play");
    assert!(h.state().is_playing());
    assert!(h.state_mut().step(0.5));
    assert!((h.state().time() - 2.5).abs() < 1e-12);
    h.run();
    click(&mut h, "Pause");
    assert!(!h.state_mut().step(0.5));
}

#[test]
fn dragging_the_point_moves_it_on_the_body() {
    let mut h = harness_with(RigidBodyVelocity::default(), WIDE);
    h.run();
    let before = h.state().point();
    // Find the handle on screen by hovering along a grid of positions inside the 3D view.
    let view = h
        .get_by_label("3D view: the moving body and the picked point")
        .rect();
    let report = h.state().report().unwrap();
    let cam = rbot_scene::view3d::OrbitCamera::new(
        rbot_scene::glam::Vec3::new(0.6, 0.2, 0.5),
        4.2,
        40_f32.to_radians(),
        28_f32.to_radians(),
    );
    let p = rbot_lessons::space::v3(&report.point_s);
    let ndc = cam
        .view_projection(view.width() / view.height())
        .project_point3(p);
    let at = egui::pos2(
        view.min.x + (ndc.x + 1.0) * 0.5 * view.width(),
        view.min.y + (1.0 - ndc.y) * 0.5 * view.height(),
    );
    let to = at + egui::vec2(40.0, -20.0);
    drag(&mut h, at, to);
    let after = h.state().point();
    assert!((after - before).norm() > 0.1, "{before} → {after}");
    let q = h.state().to_query();
    assert!(q.iter().any(|(k, _)| k == "pt"), "{q:?}");
    assert!(
        !q.iter().any(|(k, _)| k == "cam"),
        "the camera stayed put: {q:?}"
    );
}

#[test]
fn exercise_one_accepts_v_s_and_hints_on_v_b() {
    let inst = Instance::from_seed(5);
    let mut h = harness_with(from_url::<RigidBodyVelocity>("seed=5"), WIDE);
    h.run();
    answer(
        &mut h,
        "V_s",
        &typed_numbers(inst.body.as_slice()),
        "Check 1",
    );
    if inst.spatial() != inst.body {
        h.get_by_label_contains("Not yet.");
    }
    let mut h = harness_with(from_url::<RigidBodyVelocity>("seed=5"), WIDE);
    h.run();
    answer(
        &mut h,
        "V_s",
        &typed_numbers(inst.spatial().as_slice()),
        "Check 1",
    );
    h.get_by_label_contains("✔ Correct.");
}

#[test]
fn exercise_two_accepts_the_speed() {
    let inst = Instance::from_seed(3);
    let mut h = harness_with(from_url::<RigidBodyVelocity>("seed=3"), WIDE);
    h.run();
    answer(&mut h, "speed", &format!("{:.3}", inst.speed()), "Check 2");
    h.get_by_label_contains("✔ Correct.");
    let mut h = harness_with(from_url::<RigidBodyVelocity>("seed=3"), WIDE);
    h.run();
    answer(&mut h, "speed", "-1", "Check 2");
    h.get_by_label_contains("never negative");
}

#[test]
fn zero_axis_gives_a_message() {
    let mut h = harness_with(from_url::<RigidBodyVelocity>("axis=0,0,0"), WIDE);
    h.run();
    assert!(
        h.get_all_by_label_contains("The rotation axis of T0 is the zero vector")
            .count()
            >= 1
    );
    assert!(h.query_by_label_contains("NaN").is_none());
}

#[test]
fn the_errata_panel_confirms_the_corrections() {
    let mut h = harness_with(RigidBodyVelocity::default(), WIDE);
    h.run();
    click(
        &mut h,
        "Errata in the notes, (3.7.11)–(3.7.13) (checked live)",
    );
    assert_eq!(
        h.get_all_by_label_contains("Confirmed at this pose")
            .count(),
        2
    );
}

#[test]
fn bad_url_parameters_are_reported() {
    common::assert_each_bad_param_is_reported::<RigidBodyVelocity>(&[
        ("frame=world", "frame"),
        ("w=1,2", "w"),
        ("v=0,0,5", "v"),
        ("axis=a,0,0", "axis"),
        ("angle=400", "angle"),
        ("p0=0,0,NaN", "p0"),
        ("t=-1", "t"),
        ("pt=9,0,0", "pt"),
        ("seed=0.5", "seed"),
        ("cam=x", "cam"),
    ]);
}

/// Homework 12 a quarter turn in, narrow layout.
#[test]
fn homework_12_narrow_snapshot() {
    let mut h = harness_with(
        from_url::<RigidBodyVelocity>("w=1,0,0&v=0,0,0&angle=0&p0=0,0,0&pt=0,1,0&t=1"),
        NARROW,
    );
    h.run();
    h.get_by_label_contains("Homework 12: the body turns");
    h.snapshot("lessons/rigid_body_velocity_hw12_narrow");
}

/// A space-frame twist: the body sweeps around the fixed screw axis.
#[test]
fn space_frame_snapshot() {
    let mut h = harness_with(
        from_url::<RigidBodyVelocity>("frame=space&w=0,0,0.8&v=0,-0.4,0.15&t=3&pt=0.3,-0.2,0.1"),
        WIDE,
    );
    h.run();
    h.snapshot("lessons/rigid_body_velocity_space");
}
