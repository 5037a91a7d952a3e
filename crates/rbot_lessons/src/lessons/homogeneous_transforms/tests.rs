//! Unit tests of the lesson: the URL parameters, the matrix parser and its URL form, homework 8's
//! point in every frame, the order of the factors, and the exercise's check.

#![allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]

use nalgebra::Vector3;
use rbot_core::se3;
use rbot_core::so3;

use super::*;
use crate::exercise::Feedback;

fn apply(s: &str) -> (HomogeneousTransforms, Vec<ParamIssue>) {
    let mut lesson = HomogeneousTransforms::default();
    let (query, mut issues) = Query::parse(s);
    issues.extend(lesson.apply_query(&query));
    (lesson, issues)
}

#[test]
fn malformed_parameters_are_reported() {
    for (url, name) in [
        ("f=w,0,0,0,0", "f"),
        ("f=z,400,0,0,0", "f"),
        ("f=z,0,0,0", "f"),
        ("f=z,0,0,0,9", "f"),
        (
            "f=z,0,0,0,0;z,0,0,0,0;z,0,0,0,0;z,0,0,0,0;z,0,0,0,0;z,0,0,0,0;z,0,0,0,0",
            "f",
        ),
        ("sel=4", "sel"),
        ("sel=0", "sel"),
        ("pt=1,2", "pt"),
        ("pt=1,2,inf", "pt"),
        ("in=7", "in"),
        ("vec=2", "vec"),
        ("rev=yes", "rev"),
        ("seed=x", SEED_KEY),
        ("cam=0", space::CAMERA_KEY),
    ] {
        let (lesson, issues) = apply(url);
        assert_eq!(issues.len(), 1, "{url}: {issues:?}");
        assert_eq!(issues[0].name, name, "{url}");
        assert_eq!(
            lesson.to_query(),
            HomogeneousTransforms::default().to_query(),
            "{url}"
        );
    }
}

#[test]
fn the_matrix_parser_says_what_is_wrong() {
    assert!(matches!(
        parse_matrix("1 0 0\n0 -1 0\n0 0 0"),
        Ok(TypedMatrix::M3(_))
    ));
    assert!(matches!(
        parse_matrix("1,0,0;0,1,0;0,0,1"),
        Ok(TypedMatrix::M3(_))
    ));
    assert!(matches!(
        parse_matrix("1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1"),
        Ok(TypedMatrix::M4(_))
    ));
    assert!(parse_matrix("").unwrap_err().contains("Type a matrix"));
    assert!(
        parse_matrix("1 0\n0 1")
            .unwrap_err()
            .contains("Only 2 rows")
    );
    assert!(
        parse_matrix("1 0 0\n0 1\n0 0 1")
            .unwrap_err()
            .contains("Row 2 has 2")
    );
    assert!(
        parse_matrix("1 0 0\n0 x 0\n0 0 1")
            .unwrap_err()
            .contains("not a number")
    );
    assert!(
        parse_matrix(&"1 ".repeat(2000))
            .unwrap_err()
            .contains("bytes")
    );
    assert!(
        parse_matrix("1 2 3 4 5\n1\n1")
            .unwrap_err()
            .contains("more than 4")
    );
    // A non-finite entry is read and then rejected by the check, which names the entry.
    let Ok(TypedMatrix::M3(m)) = parse_matrix("1 0 0\n0 NaN 0\n0 0 1") else {
        panic!("NaN is read");
    };
    assert!(
        so3::check_rotation(&m)
            .unwrap_err()
            .to_string()
            .contains("(2, 2)")
    );
    assert!(matches!(
        parse_matrix("1 0 0\n0 −1 0\n0 0 −1"),
        Ok(TypedMatrix::M3(_))
    ));
}

#[test]
fn matrix_text_round_trips_through_the_url_form() {
    let text = "1 0 0\n0 -1 0\n0 0 0";
    let param = matrix_text_to_param(text);
    assert_eq!(param, "1,0,0;0,-1,0;0,0,0");
    assert_eq!(matrix_text_from_param(&param), text);
}

#[test]
fn homework_8_point_is_consistent_in_every_frame() {
    let mut lesson = HomogeneousTransforms::default();
    lesson.load_homework_8();
    let coords = lesson.point_in_frames();
    assert_eq!(coords.len(), 7);
    assert!((coords[0] - Vector3::from(HW8_POINT)).norm() < 1e-12);
    let poses = chain_poses(lesson.frames());
    for (g, c) in poses.iter().zip(&coords) {
        assert!((se3::transform_point(g, c) - coords[0]).norm() < 1e-12);
    }
}

#[test]
fn reversing_the_factors_changes_the_product() {
    let frames = default_frames();
    let forward = chain_poses(&frames)[3];
    assert!((reversed_product(&frames) - forward).norm() > 0.1);
}

#[test]
fn the_exercise_accepts_the_answer_and_names_mistakes() {
    for seed in [1, 2, 3, 4, 5, 6] {
        let inst = ExerciseInstance::from_seed(seed);
        assert!(inst.check(&inst.answer()).is_correct());
        assert!(
            inst.check(&(inst.answer() + Vector3::repeat(0.005)))
                .is_correct()
        );
        let wrong = inst.check(&(inst.answer() + Vector3::new(1.0, 0.0, 0.0)));
        assert!(!wrong.is_correct());
        let (r, _) = se3::parts(&inst.g);
        let as_vector = if inst.inverse {
            r.transpose() * inst.point
        } else {
            r * inst.point
        };
        if (as_vector - inst.answer()).norm() > 0.1
            && let Feedback::Incorrect(h) = inst.check(&as_vector)
        {
            assert!(h.contains("vector"), "{h}");
        }
    }
    assert_eq!(
        parse_point_answer("(1, -2.5, 3)"),
        Some(Vector3::new(1.0, -2.5, 3.0))
    );
    assert_eq!(parse_point_answer("1 2"), None);
    assert_eq!(parse_point_answer("1, 2, NaN"), None);
}
