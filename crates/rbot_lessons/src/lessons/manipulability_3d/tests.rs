//! Unit tests of `manipulability_3d`: the first pose, the drive commands and their URL values, the
//! exercise instances, malformed parameters and the bounded drive.

use nalgebra::Vector3;
use rbot_core::kinematics;
use rbot_core::manipulability::JacobianFrame;
use rbot_core::robot::presets::Preset;
use rbot_core::se3;

use super::*;

fn apply(s: &str) -> (Manipulability3d, Vec<ParamIssue>) {
    let mut lesson = Manipulability3d::default();
    let (query, mut issues) = Query::parse(s);
    issues.extend(lesson.apply_query(&query));
    (lesson, issues)
}

#[test]
fn the_default_pose_is_regular() {
    let lesson = Manipulability3d::default();
    let r = lesson.report().expect("valid");
    assert!(!r.is_singular(), "rank {}", r.rank());
    assert!(r.isotropy() > NEAR_SINGULAR_ISOTROPY, "{}", r.isotropy());
    assert!(lesson.to_query().is_empty(), "{:?}", lesson.to_query());
}

#[test]
fn drive_directions_read_back() {
    for d in DriveDirection::all() {
        assert_eq!(DriveDirection::from_param(&d.param()), Some(d), "{d:?}");
    }
    assert_eq!(DriveDirection::all().len(), 12);
    for bad in ["", "v", "vq", "ux", "vxx", "--vx", "+-vx"] {
        assert_eq!(DriveDirection::from_param(bad), None, "{bad}");
    }
    assert_eq!(
        DriveDirection::from_param("+wz").map(DriveDirection::param),
        Some("wz".to_owned())
    );
}

#[test]
fn a_rotation_command_turns_about_the_tool_point() {
    let lesson = Manipulability3d::default();
    let tool = kinematics::fk_space(lesson.robot(), lesson.theta()).expect("valid");
    let d = DriveDirection::from_param("wz").expect("valid");
    let v = d.twist(JacobianFrame::Space, &tool);
    // The tool point p has velocity v + ω × p = 0.
    let p = se3::parts(&tool).1;
    let w = Vector3::new(v[0], v[1], v[2]);
    let lin = Vector3::new(v[3], v[4], v[5]);
    assert!((lin + w.cross(&p)).norm() < 1e-15);
    assert_eq!(w.norm(), ANGULAR_SPEED);
}

#[test]
fn every_exercise_start_is_regular_and_one_joint_makes_it_singular() {
    for seed in 0..60 {
        let inst = SingularPoseExercise::new(seed);
        let start = inst.start();
        assert!(
            !inst.check(Some(Preset::Ur5), &start).is_correct(),
            "seed {seed}"
        );
        let mut elbow = start.clone();
        elbow[2] = 0.0;
        assert!(
            inst.check(Some(Preset::Ur5), &elbow).is_correct(),
            "seed {seed}"
        );
        let mut wrist = start.clone();
        wrist[4] = std::f64::consts::PI;
        assert!(
            inst.check(Some(Preset::Ur5), &wrist).is_correct(),
            "seed {seed}"
        );
        let mut base = start.clone();
        base[0] += 0.5;
        assert!(
            !inst.check(Some(Preset::Ur5), &base).is_correct(),
            "seed {seed}"
        );
    }
}

#[test]
fn malformed_parameters_are_reported_and_defaults_kept() {
    for (url, name) in [
        ("robot=r2d2", "robot"),
        ("q=1,2", "q"),
        ("frame=sideways", "frame"),
        ("scale=0", "scale"),
        ("scale=NaN", "scale"),
        ("show=all", "show"),
        ("force=maybe", "force"),
        ("drive=up", "drive"),
        ("lambda=-1", "lambda"),
        ("lambda=1e400", "lambda"),
        ("seed=-3", "seed"),
        ("cam=1,2", "cam"),
    ] {
        let (lesson, issues) = apply(url);
        assert_eq!(issues.len(), 1, "{url}: {issues:?}");
        assert_eq!(issues[0].name, name, "{url}");
        assert!(lesson.to_query().is_empty(), "{url}: defaults kept");
    }
}

#[test]
fn step_is_bounded_and_stops_at_the_speed_bound() {
    let (mut lesson, issues) = apply("q=0,-45,2,-45,90,0");
    assert!(issues.is_empty(), "{issues:?}");
    lesson.play();
    let mut frames = 0;
    while lesson.step(1e9) && frames < 10_000 {
        frames += 1;
    }
    assert!(!lesson.is_playing());
    assert!(
        lesson.drive_message().is_some_and(|m| m.contains("bound")),
        "{:?}",
        lesson.drive_message()
    );
    assert!(lesson.drive_history().iter().all(|s| s.max.is_finite()));
    assert!(!lesson.step(f64::NAN), "stopped stays stopped");
}
