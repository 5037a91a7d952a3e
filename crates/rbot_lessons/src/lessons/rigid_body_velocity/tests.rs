//! The unit tests of the lesson: every seeded instance accepts its own answers, the finite
//! differences agree with the twists, and the animation steps only while it plays (wrapping at the
//! end).

use super::*;

#[test]
fn every_seeded_instance_accepts_its_own_answers() {
    for seed in 0..300 {
        let inst = Instance::from_seed(seed);
        let vs = inst.spatial();
        assert!(
            check_twist_answer(&inst, vs.as_slice()).is_correct(),
            "{seed}"
        );
        let rounded: Vec<f64> = vs.iter().map(|x| (x * 1000.0).round() / 1000.0).collect();
        assert!(check_twist_answer(&inst, &rounded).is_correct(), "{seed}");
        let wrong: Vec<f64> = vs.iter().map(|x| x + 0.5).collect();
        assert!(!check_twist_answer(&inst, &wrong).is_correct(), "{seed}");
        assert!(
            check_speed_answer(&inst, inst.speed()).is_correct(),
            "{seed}"
        );
        assert!(
            !check_speed_answer(&inst, inst.speed() + 0.3).is_correct(),
            "{seed}"
        );
    }
}

#[test]
fn finite_differences_agree_with_the_twists() {
    let l = RigidBodyVelocity::default();
    let r = l.report().unwrap();
    assert!((r.spatial_fd.unwrap() - r.spatial).norm() < 1e-8);
    assert!((r.body_fd.unwrap() - r.body).norm() < 1e-8);
    assert!((r.omega_b_fd.unwrap() - se3::angular(&r.body)).norm() < 1e-8);
}

#[test]
fn step_advances_only_while_playing() {
    let mut l = RigidBodyVelocity::default();
    assert!(!l.step(0.1));
    l.clock.play();
    l.clock.t = 7.5;
    assert!(l.step(1.0));
    assert!(
        (l.clock.t - 0.5).abs() < 1e-12,
        "wraps at the end: {}",
        l.clock.t
    );
}
