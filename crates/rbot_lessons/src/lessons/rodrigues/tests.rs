//! Unit tests of the lesson: the URL parameters, a zero axis, and the two exercises' checks.

#![allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]

use rbot_core::so3::AxisError;

use super::*;
use crate::exercise::Feedback;

fn apply(s: &str) -> (Rodrigues, Vec<ParamIssue>) {
    let mut lesson = Rodrigues::default();
    let (query, mut issues) = Query::parse(s);
    issues.extend(lesson.apply_query(&query));
    (lesson, issues)
}

#[test]
fn malformed_parameters_are_reported_and_defaults_kept() {
    for (url, name) in [
        ("axis=1,2", "axis"),
        ("axis=1,NaN,0", "axis"),
        ("axis=1,0,11", "axis"),
        ("theta=400", "theta"),
        ("theta=abc", "theta"),
        ("n=41", "n"),
        ("n=-1", "n"),
        ("seed=-3", SEED_KEY),
        ("seed=1e12", SEED_KEY),
        ("seed=2000000000", SEED_KEY),
        ("cam=1,2", space::CAMERA_KEY),
    ] {
        let (lesson, issues) = apply(url);
        assert_eq!(issues.len(), 1, "{url}: {issues:?}");
        assert_eq!(issues[0].name, name, "{url}");
        assert_eq!(lesson.to_query(), Rodrigues::default().to_query(), "{url}");
    }
}

#[test]
fn a_zero_axis_is_kept_and_gives_no_rotation() {
    let (lesson, issues) = apply("axis=0,0,0&theta=30");
    assert!(issues.is_empty(), "{issues:?}");
    assert_eq!(lesson.rotation(), Err(AxisError::Zero));
    assert!(matches!(lesson.check_target(), Feedback::Invalid(_)));
}

#[test]
fn exercise_one_accepts_every_angle_of_the_rotation() {
    for seed in [1, 2, 3, 99, 123_456] {
        let inst = ExerciseInstance::from_seed(seed);
        let deg = inst.angle.to_degrees();
        for answer in [deg, -deg, deg + 360.0, 360.0 - deg, deg + 0.3] {
            assert!(
                check_angle_answer(&inst, answer).is_correct(),
                "seed {seed}: {answer} for {deg}"
            );
        }
        for answer in [deg + 5.0, 180.0 - deg + 3.0, deg / 2.0 + 3.0] {
            if (answer - deg).abs() > 1.0 && (answer + deg - 360.0).abs() > 1.0 {
                assert!(
                    !check_angle_answer(&inst, answer).is_correct(),
                    "seed {seed}: {answer} for {deg}"
                );
            }
        }
    }
}

#[test]
fn exercise_two_accepts_every_pair_that_gives_the_target() {
    for seed in [1, 5, 77] {
        let inst = ExerciseInstance::from_seed(seed);
        let mut lesson = Rodrigues::default();
        lesson.seed.set(seed);
        let a = inst.target_axis;
        let d = inst.target_angle.to_degrees();
        for (axis, theta) in [
            ([a.x, a.y, a.z], d),
            ([-a.x, -a.y, -a.z], -d),
            ([2.0 * a.x, 2.0 * a.y, 2.0 * a.z], d),
            ([a.x, a.y, a.z], if d > 0.0 { d - 360.0 } else { d + 360.0 }),
        ] {
            lesson.set_axis(axis);
            lesson.set_theta_deg(theta);
            assert!(lesson.check_target().is_correct(), "seed {seed}");
        }
        lesson.set_theta_deg(d + 20.0);
        assert!(!lesson.check_target().is_correct(), "seed {seed}");
    }
}
