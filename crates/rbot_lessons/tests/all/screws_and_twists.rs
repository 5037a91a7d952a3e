//! Behaviour of the `screws_and_twists` lesson, driven through AccessKit like a student would: move
//! the pitch and angle sliders, press the presets and Play, type exercise answers, read the values.

#![allow(
    clippy::float_cmp,
    reason = "the values shown are compared exactly on purpose"
)]

use crate::common;

use common::{answer, click, from_url, harness, harness_with, shown, typed_numbers};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use rbot_core::screw::{Pitch, Twist};
use rbot_lessons::Lesson as _;
use rbot_lessons::lessons::screws_and_twists::{Instance, ScrewsAndTwists};
use rbot_test_support::{NARROW, WIDE};

#[test]
fn default_screw_shows_its_twist_pitch_and_axis() {
    let mut h = harness::<ScrewsAndTwists>();
    h.run();
    // Axis through the origin along z with h = 0.2: S = [0, 0, 1; 0, 0, 0.2].
    assert_eq!(shown(&h, "ω"), "(   0.000,    0.000,    1.000)");
    assert_eq!(shown(&h, "v"), "(   0.000,    0.000,    0.200)");
    assert_eq!(shown(&h, "h = ωᵀv/‖ω‖²"), "0.2000");
    assert_eq!(shown(&h, "‖S‖"), "1.000");
    assert_eq!(shown(&h, "θ"), "270.0° (4.712 rad)");
}

#[test]
fn pitch_slider_and_presets_change_the_screw() {
    let mut h = harness::<ScrewsAndTwists>();
    h.run();
    h.get_by_role_and_label(Role::Slider, "h")
        .set_value_accesskit(0.5);
    h.run();
    assert_eq!(shown(&h, "h = ωᵀv/‖ω‖²"), "0.5000");
    click(&mut h, "Pure rotation (h = 0)");
    assert_eq!(shown(&h, "h = ωᵀv/‖ω‖²"), "0");
    h.get_by_label_contains("Pure rotation: h = 0");
    click(&mut h, "Pure translation (h = ∞)");
    assert!(h.state().is_infinite());
    assert_eq!(h.state().screw().unwrap().pitch(), Pitch::Infinite);
    assert_eq!(shown(&h, "h = ωᵀv/‖ω‖²"), "∞ (ω = 0)");
    assert_eq!(shown(&h, "ω"), "(   0.000,    0.000,    0.000)");
    assert_eq!(shown(&h, "θ"), "1.500 m");
    assert_eq!(shown(&h, "moment"), "not defined");
    // The translation distance slider replaces the angle.
    assert!(h.query_by_role_and_label(Role::Slider, "θ").is_none());
    h.get_by_role_and_label(Role::Slider, "d")
        .set_value_accesskit(-2.0);
    h.run();
    assert_eq!(shown(&h, "θ"), "-2.000 m");
    let q = h.state().to_query();
    assert!(q.contains(&("inf".to_owned(), "1".to_owned())), "{q:?}");
    assert!(q.contains(&("d".to_owned(), "-2".to_owned())), "{q:?}");
}

#[test]
fn an_offset_axis_has_a_moment_and_a_closest_point() {
    let mut h = harness_with(from_url::<ScrewsAndTwists>("q=1,2,0&s=0,0,2&h=0"), WIDE);
    h.run();
    // ŝ = z, q = (1, 2, 0): v = q × ŝ = (2, −1, 0); the moment q × ŝ is the same.
    assert_eq!(shown(&h, "v"), "(   2.000,   -1.000,    0.000)");
    assert_eq!(shown(&h, "moment q × ŝ"), "(   2.000,   -1.000,    0.000)");
    assert_eq!(shown(&h, "closest point"), "(   1.000,    2.000,    0.000)");
    h.get_by_label_contains("s is not a unit vector");
}

#[test]
fn zero_direction_gives_a_message_not_nan() {
    let mut h = harness_with(from_url::<ScrewsAndTwists>("s=0,0,0"), WIDE);
    h.run();
    assert!(
        h.get_all_by_label_contains("The direction s is the zero vector")
            .count()
            >= 1
    );
    assert!(h.query_by_label_contains("NaN").is_none());
}

#[test]
fn play_animates_and_the_time_slider_pauses() {
    let mut h = harness::<ScrewsAndTwists>();
    h.run();
    click(&mut h, "Play");
    assert!(h.state().is_playing());
    assert_eq!(h.state().time(), 0.0, "play from the end starts over");
    assert!(h.state_mut().step(1.0));
    assert!((h.state().time() - 0.25).abs() < 1e-12);
    h.run();
    click(&mut h, "Pause");
    assert!(!h.state().is_playing());
    assert!(!h.state_mut().step(1.0));
    h.get_by_role_and_label(Role::Slider, "t")
        .set_value_accesskit(0.5);
    h.run();
    assert_eq!(shown(&h, "θ t (now)"), "135.0° (2.356 rad)");
}

#[test]
fn wrench_presets_show_reciprocity() {
    let mut h = harness::<ScrewsAndTwists>();
    h.run();
    click(&mut h, "Force ⊥ through the axis");
    assert_eq!(shown(&h, "Fᵀ S = m·ω + f·v"), "0");
    h.get_by_label_contains("the wrench and the screw are reciprocal");
    click(&mut h, "Force along the axis");
    // The power of a unit force along the axis is the pitch.
    assert_eq!(shown(&h, "Fᵀ S = m·ω + f·v"), "0.2000");
    assert_eq!(shown(&h, "wrench pitch"), "0 m");
    click(&mut h, "Couple about the axis");
    assert_eq!(shown(&h, "wrench pitch"), "∞ (a pure couple)");
    assert_eq!(shown(&h, "Fᵀ S = m·ω + f·v"), "1.000");
}

#[test]
fn exercise_one_accepts_the_unit_screw_and_hints_on_the_flipped_one() {
    let lesson = from_url::<ScrewsAndTwists>("seed=7");
    let inst = Instance::from_seed(7);
    let s = inst.screw().unwrap();
    let mut h = harness_with(lesson.clone(), WIDE);
    h.run();
    let flipped: Vec<f64> = s.0.iter().map(|x| -x).collect();
    answer(&mut h, "S = [ω; v]", &typed_numbers(&flipped), "Check 1");
    h.get_by_label_contains("Not yet.");
    let mut h = harness_with(lesson, WIDE);
    h.run();
    answer(
        &mut h,
        "S = [ω; v]",
        &typed_numbers(s.0.as_slice()),
        "Check 1",
    );
    h.get_by_label_contains("✔ Correct.");
}

#[test]
fn exercise_two_accepts_the_pitch_or_infinity() {
    // Find a seed with an infinite pitch and one with a finite one.
    let infinite = (0..200)
        .find(|&k| Twist(Instance::from_seed(k).twist).pitch().is_infinite())
        .expect("some instance is a pure translation");
    let finite = (0..200)
        .find(|&k| !Twist(Instance::from_seed(k).twist).pitch().is_infinite())
        .unwrap();
    let mut h = harness_with(
        from_url::<ScrewsAndTwists>(&format!("seed={infinite}")),
        WIDE,
    );
    h.run();
    answer(&mut h, "h", "∞", "Check 2");
    h.get_by_label_contains("✔ Correct.");
    let mut h = harness_with(from_url::<ScrewsAndTwists>(&format!("seed={finite}")), WIDE);
    h.run();
    answer(&mut h, "h", "inf", "Check 2");
    h.get_by_label_contains("Not yet.");
    let Pitch::Finite(p) = Twist(Instance::from_seed(finite).twist).pitch() else {
        unreachable!()
    };
    let mut h = harness_with(from_url::<ScrewsAndTwists>(&format!("seed={finite}")), WIDE);
    h.run();
    answer(&mut h, "h", &format!("{p:.4}"), "Check 2");
    h.get_by_label_contains("✔ Correct.");
}

#[test]
fn new_exercise_draws_another_seed() {
    let mut h = harness::<ScrewsAndTwists>();
    h.run();
    let before = h.state().seed();
    click(&mut h, "New exercise");
    assert_ne!(h.state().seed(), before);
    let q = h.state().to_query();
    assert!(q.iter().any(|(k, _)| k == "seed"), "{q:?}");
}

#[test]
fn bad_url_parameters_are_reported() {
    common::assert_each_bad_param_is_reported::<ScrewsAndTwists>(&[
        ("q=1,2", "q"),
        ("q=9,0,0", "q"),
        ("s=a,b,c", "s"),
        ("h=5", "h"),
        ("h=NaN", "h"),
        ("inf=maybe", "inf"),
        ("theta=1000", "theta"),
        ("d=-9", "d"),
        ("t=2", "t"),
        ("m=1,1,1,1", "m"),
        ("f=0,0,1e9", "f"),
        ("seed=1.5", "seed"),
        ("seed=-1", "seed"),
        ("cam=1,2", "cam"),
    ]);
}

/// A pure translation along a slanted direction, half-way through, with a wrench: the helix is a
/// straight segment and the axis has only a direction.
#[test]
fn pure_translation_snapshot() {
    let mut h = harness_with(
        from_url::<ScrewsAndTwists>("s=1,-1,0.5&inf=1&d=2.5&t=0.6&m=0,0,1&f=0,0,0"),
        WIDE,
    );
    h.run();
    h.get_by_label_contains("Pure translation: ω = 0");
    h.snapshot("lessons/screws_and_twists_translation");
}

/// A pure rotation about an offset axis in the narrow layout.
#[test]
fn pure_rotation_narrow_snapshot() {
    let mut h = harness_with(
        from_url::<ScrewsAndTwists>("q=0.5,0.5,0&h=0&theta=120&f=1,0,0&m=0,0,-0.5"),
        NARROW,
    );
    h.run();
    h.get_by_label_contains("Pure rotation: h = 0");
    h.snapshot("lessons/screws_and_twists_rotation_narrow");
}

#[test]
fn the_erratum_panel_checks_the_plucker_moment_live() {
    let mut h = harness_with(from_url::<ScrewsAndTwists>("q=1,2,0&h=0.5"), WIDE);
    h.run();
    click(&mut h, "About the notes: erratum (3.1.1b)");
    h.get_by_label_contains("Q = S5 − pS2");
    // v = (2, −1, 0.5): the printed Q = S4 − hS2 = 2 instead of −1, off by 3.
    h.get_by_label_contains("the printed form is off by 3.00, the corrected form by 0");
}
