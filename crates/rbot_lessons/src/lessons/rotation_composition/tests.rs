//! Unit tests of `rotation_composition`: the factor order against the core composition, bad URL
//! parameters, the seeded tasks and choices, the build check and Play.

#![allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]

use nalgebra::Matrix3;
use rbot_core::rotation::{Frame, compose};

use super::exercise::{check_build, check_product};
use super::*;
use crate::exercise::Feedback;

fn apply(s: &str) -> (RotationComposition, Vec<ParamIssue>) {
    let mut lesson = RotationComposition::default();
    let (query, mut issues) = Query::parse(s);
    issues.extend(lesson.apply_query(&query));
    (lesson, issues)
}

#[test]
fn the_factor_order_matches_the_core_composition() {
    let (lesson, issues) = apply("steps=zf30,xc45,yf-60,zc90,xf10");
    assert!(issues.is_empty(), "{issues:?}");
    let steps = lesson.steps();
    assert_eq!(factor_order(steps), vec![4, 2, 0, 1, 3]);
    let product = factor_order(steps)
        .into_iter()
        .fold(Matrix3::identity(), |r, k| r * steps[k].matrix());
    assert!((product - lesson.result()).norm() < 1e-14);
    assert!((compose(&as_current_axes(steps)) - lesson.result()).norm() < 1e-14);
    assert!((compose(&as_fixed_axes(steps)) - lesson.result()).norm() < 1e-14);
    let fixed = &steps[..1];
    assert_eq!(as_current_axes(fixed)[0].frame, Frame::Current);
    assert_eq!(
        product_expression("R", &default_steps()),
        "R = R_x(45°) · R_z(30°)"
    );
}

#[test]
fn bad_parameters_are_reported() {
    for (url, name) in [
        ("steps=zc30,xf45,yc1,zc1,xc1,yc1,zc1", "steps"),
        ("steps=wc30", "steps"),
        ("steps=zq30", "steps"),
        ("steps=zc200", "steps"),
        ("steps=zcNaN", "steps"),
        ("steps=zc", "steps"),
        ("at=3", "at"),
        ("at=-1", "at"),
        ("reverse=maybe", "reverse"),
        ("seed=-4", "seed"),
        ("seed=99999999999", "seed"),
        ("cam=1,2", "cam"),
    ] {
        let (lesson, issues) = apply(url);
        assert_eq!(issues.len(), 1, "{url}: {issues:?}");
        assert_eq!(issues[0].name, name, "{url}");
        assert_eq!(lesson.steps(), default_steps().as_slice(), "{url}");
    }
    let (lesson, issues) = apply("steps=");
    assert!(issues.is_empty() && lesson.steps().is_empty());
    assert!(
        lesson
            .to_query()
            .contains(&("steps".to_owned(), String::new()))
    );
}

#[test]
fn tasks_are_seeded_mixed_and_choices_contain_the_answer() {
    for seed in 0..200 {
        let t = random_task(seed, 1);
        assert_eq!(t, random_task(seed, 1));
        assert!((2..=3).contains(&t.len()));
        assert!(t.iter().any(|s| s.frame == Frame::Fixed));
        assert!(t.iter().any(|s| s.frame == Frame::Current));
        let choices = product_choices(&t, seed);
        assert!(choices.len() >= 3, "{seed} {t:?} {choices:?}");
        let right = choices
            .iter()
            .filter(|c| check_product(&t, c).is_correct())
            .count();
        assert!(right >= 1, "seed {seed}");
        assert!(right < choices.len(), "seed {seed}: a wrong choice exists");
    }
}

#[test]
fn build_check_accepts_equivalent_sequences() {
    let task = random_task(7, 1);
    let goal = compose(&task);
    let swapped = as_current_axes(&task);
    assert!(check_build(&task, &goal, &task, &goal).is_correct());
    assert!(check_build(&task, &goal, &swapped, &compose(&swapped)).is_correct());
    let wrong = frames_swapped(&task);
    let f = check_build(&task, &goal, &wrong, &compose(&wrong));
    assert!(!f.is_correct());
    assert!(matches!(f, Feedback::Incorrect(t) if t.contains("wrong way round")));
}

#[test]
fn play_advances_through_the_steps() {
    let mut lesson = RotationComposition::default();
    let steps = lesson.shown();
    lesson.playback.play(steps);
    assert_eq!(
        lesson.shown(),
        0,
        "all steps were applied, so Play starts from the first"
    );
    let mut frames = 0;
    while lesson.step(0.1) {
        frames += 1;
        assert!(frames < 100);
    }
    assert_eq!(lesson.shown(), 2);
    assert!(!lesson.is_playing());
}
