//! The unit tests of the lesson: every seeded instance accepts its own answers, pitches are read,
//! a zero direction is an error, and the animation steps only while it plays.

use rbot_core::screw::{Pitch, ScrewError, Twist};

use super::*;

#[test]
fn every_seeded_instance_accepts_its_own_answers() {
    for seed in 0..300 {
        let inst = Instance::from_seed(seed);
        let s = inst.screw().unwrap();
        assert!(
            check_screw_answer(&inst, s.0.as_slice()).is_correct(),
            "{seed}"
        );
        let rounded: Vec<f64> = s.0.iter().map(|x| (x * 1000.0).round() / 1000.0).collect();
        assert!(check_screw_answer(&inst, &rounded).is_correct(), "{seed}");
        let flipped: Vec<f64> = s.0.iter().map(|x| -x).collect();
        assert!(!check_screw_answer(&inst, &flipped).is_correct(), "{seed}");
        let answer = match Twist(inst.twist).pitch() {
            Pitch::Finite(h) => Some(h),
            Pitch::Infinite => None,
        };
        assert!(check_pitch_answer(&inst, answer).is_correct(), "{seed}");
        assert!(
            !check_pitch_answer(&inst, Some(99.0)).is_correct(),
            "{seed}"
        );
    }
}

#[test]
fn pitches_are_read_as_numbers_or_infinity() {
    assert_eq!(parse_pitch("∞"), Some(None));
    assert_eq!(parse_pitch(" INF "), Some(None));
    assert_eq!(parse_pitch("0.5"), Some(Some(0.5)));
    assert_eq!(parse_pitch("x"), None);
}

#[test]
fn zero_direction_is_an_error_not_a_nan() {
    let mut l = ScrewsAndTwists::default();
    let (q, _) = Query::parse("s=0,0,0");
    assert!(l.apply_query(&q).is_empty());
    assert_eq!(l.screw(), Err(ScrewError::ZeroDirection));
}

#[test]
fn step_advances_only_while_playing() {
    let mut l = ScrewsAndTwists::default();
    assert!(!l.step(0.1));
    l.clock.play();
    l.clock.t = 0.0;
    assert!(l.step(1.0));
    assert!((l.clock.t - 0.25).abs() < 1e-12);
}
