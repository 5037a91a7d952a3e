//! Behaviour of the `forward_kinematics` lesson, driven through AccessKit: joint sliders move the
//! tool pose shown, the homework buttons set their robots and poses, the product view applies
//! factors one by one, URDF text loads (or is rejected with the previous robot kept), the exercise
//! checks screw axes, and bad URLs are reported.

use crate::common;

use common::{answer, click, from_url, harness, harness_with, scroll_to, shown};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use nalgebra::{DVector, Vector3};
use rbot_core::kinematics;
use rbot_core::robot::presets::Preset;
use rbot_core::se3;
use rbot_lessons::lessons::forward_kinematics::{
    ForwardKinematics, HW8_ANGLES_DEG, HW8_POINT, HW15_ANGLES_DEG, ScrewExercise,
};
use rbot_lessons::space::vector_text;
use rbot_lessons::widgets::Notice;
use rbot_lessons::{Lesson as _, Query};
use rbot_test_support::NARROW;

fn tool_position(lesson: &ForwardKinematics) -> String {
    let t = kinematics::fk_space(lesson.robot(), lesson.theta()).expect("valid configuration");
    vector_text(se3::parts(&t).1.as_slice())
}

#[test]
fn a_joint_slider_moves_the_tool_and_both_forms_agree() {
    let mut h = harness::<ForwardKinematics>();
    h.run();
    assert_eq!(h.state().robot().name(), Preset::Ur5.robot().name());
    let before = shown(&h, "tool position p");
    assert_eq!(before, tool_position(h.state()));
    h.get_by_role_and_label(Role::Slider, "θ1 (shoulder_pan)")
        .set_value_accesskit(90.0);
    h.run();
    assert!((h.state().theta()[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    let after = shown(&h, "tool position p");
    assert_ne!(before, after, "turning the base moves the tool");
    assert_eq!(after, tool_position(h.state()));
    assert_eq!(
        shown(&h, "‖T_space − T_body‖"),
        "< 1e-12 (equal up to rounding)",
        "the space and body forms agree"
    );
}

#[test]
fn homework_15_and_homework_8_set_their_robots_and_poses() {
    let mut h = harness::<ForwardKinematics>();
    h.run();
    click(&mut h, "Homework 15: the 7-DOF pose");
    let robot = Preset::ToroboLike.robot();
    assert_eq!(h.state().robot().name(), robot.name());
    let want = DVector::from_iterator(7, HW15_ANGLES_DEG.iter().map(|d| d.to_radians()));
    assert!((h.state().theta() - want).norm() < 1e-12);
    scroll_to(&mut h, "tool position p");
    assert_eq!(shown(&h, "tool position p"), tool_position(h.state()));

    click(&mut h, "Homework 8: a point seen from joint 6");
    assert_eq!(h.state().robot().name(), Preset::Ur5.robot().name());
    let want = DVector::from_iterator(6, HW8_ANGLES_DEG.iter().map(|d| d.to_radians()));
    assert!((h.state().theta() - want).norm() < 1e-12);
    let t = kinematics::fk_space(h.state().robot(), h.state().theta()).expect("valid");
    let qb = se3::transform_point(&se3::inverse(&t), &Vector3::from(HW8_POINT));
    let text = format!("q_b = T⁻¹ q₀ = {}", vector_text(qb.as_slice()));
    scroll_to(&mut h, "Homework 8: a point seen from joint 6");
    assert!(
        h.query_by_label_contains(&text).is_some(),
        "the homework-8 point in the tool frame is shown: {text}"
    );
    assert!(
        h.state()
            .to_query()
            .iter()
            .any(|(k, v)| k == "hw8" && v == "1")
    );
}

#[test]
fn the_product_applies_factors_one_by_one() {
    let lesson = from_url::<ForwardKinematics>("robot=scara&step=2");
    let robot = lesson.robot().clone();
    let mut theta = lesson.theta().clone();
    theta[2] = 0.0;
    theta[3] = 0.0;
    let want = kinematics::fk_space(&robot, &theta).expect("valid");
    assert!((lesson.partial_pose(2) - want).norm() < 1e-12);
    let mut h = harness_with(lesson, rbot_test_support::WIDE);
    h.run();
    h.get_by_role_and_label(Role::Slider, "factors applied")
        .scroll_to_me();
    h.run();
    h.get_by_role_and_label(Role::Slider, "factors applied")
        .set_value_accesskit(4.0);
    h.run();
    assert!(
        !h.state().to_query().iter().any(|(k, _)| k == "step"),
        "all factors applied is the default"
    );
    let body = from_url::<ForwardKinematics>("robot=scara&step=2&form=body");
    assert!(
        (body.partial_pose(2) - want).norm() < 1e-12,
        "both forms agree factor by factor"
    );
}

#[test]
fn urdf_text_loads_and_a_broken_file_keeps_the_robot() {
    let mut lesson = ForwardKinematics::default();
    lesson.load_urdf_text(Preset::Stanford.urdf());
    assert_eq!(lesson.robot().dof(), 6);
    assert!(matches!(lesson.urdf_status(), Some((Notice::Info, _))));
    let loaded = lesson.robot().clone();
    lesson.load_urdf_text("<robot name=\"x\"><joint name=\"j\" type=\"floating\"/></robot>");
    assert!(
        matches!(lesson.urdf_status(), Some((Notice::Error, t)) if t.contains("previous robot is kept"))
    );
    assert_eq!(lesson.robot(), &loaded, "nothing else lost");
    assert!(
        lesson
            .to_query()
            .iter()
            .any(|(k, v)| k == "robot" && v == "urdf"),
        "a loaded robot is marked in the link"
    );
    let mut h = harness_with(lesson, NARROW);
    h.run();
    assert!(h.query_by_label_contains("was not loaded").is_some());
}

#[test]
fn the_exercise_accepts_the_screw_axis_and_explains_a_wrong_one() {
    let lesson = from_url::<ForwardKinematics>("seed=3");
    let inst = ScrewExercise::new(3);
    let right: Vec<String> = inst.answer().iter().map(|x| format!("{x:.3}")).collect();
    let name = if inst.home.is_some() { "B" } else { "S" };
    let mut h = harness_with(lesson, rbot_test_support::WIDE);
    h.run();
    let wrong: Vec<String> = inst
        .answer()
        .iter()
        .map(|x| format!("{:.3}", x + 0.5))
        .collect();
    answer(&mut h, name, &wrong.join(", "), "Check 1");
    assert!(h.query_by_label_contains("Not yet").is_some());
    let mut fresh = harness_with(
        from_url::<ForwardKinematics>("seed=3"),
        rbot_test_support::WIDE,
    );
    fresh.run();
    answer(&mut fresh, name, &right.join(", "), "Check 1");
    assert!(fresh.query_by_label_contains("Correct").is_some());
}

#[test]
fn every_exercise_instance_accepts_its_answer_and_rejects_the_notes_form() {
    for seed in 0..200 {
        let inst = ScrewExercise::new(seed);
        let text: Vec<String> = inst.answer().iter().map(|x| format!("{x}")).collect();
        assert!(inst.check(&text.join(",")).is_correct(), "seed {seed}");
        if inst.home.is_none() && inst.kind == rbot_core::robot::JointKind::Revolute {
            // The notes' (4.1.3): the point q in place of v.
            let s = inst.answer();
            let notes = [s[0], s[1], s[2], inst.point.x, inst.point.y, inst.point.z];
            let differs = (Vector3::new(s[3], s[4], s[5]) - inst.point).amax() > 0.01;
            let notes: Vec<String> = notes.iter().map(|x| format!("{x}")).collect();
            assert_eq!(
                !inst.check(&notes.join(",")).is_correct(),
                differs,
                "seed {seed}"
            );
        }
    }
}

#[test]
fn bad_urls_are_reported_and_ignored() {
    let mut lesson = ForwardKinematics::default();
    let (q, _) = Query::parse("robot=r2d2&q=1,2&form=sideways&step=99");
    let issues = lesson.apply_query(&q);
    let keys: Vec<&str> = issues.iter().map(|i| i.name.as_str()).collect();
    assert_eq!(keys, ["robot", "q", "form", "step"], "{issues:?}");
    assert_eq!(
        lesson.robot().name(),
        Preset::Ur5.robot().name(),
        "the default robot stays"
    );
    let (q, _) = Query::parse("robot=panda&q=0,0,0,0,0,0,400");
    let issues = lesson.apply_query(&q);
    assert_eq!(issues.len(), 1, "{issues:?}");
    assert!(issues[0].reason.contains("outside its range"), "{issues:?}");
    let (q, _) = Query::parse("robot=urdf");
    let issues = lesson.apply_query(&q);
    assert!(
        issues[0].reason.contains("load the file again"),
        "{issues:?}"
    );
}

#[test]
fn the_readme_example_opens_without_issues() {
    let lesson =
        from_url::<ForwardKinematics>("robot=panda&q=0,-30,0,-120,0,90,45&form=body&step=3");
    assert_eq!(lesson.robot().name(), Preset::Panda.robot().name());
    assert!(lesson.robot().within_limits(lesson.theta()));
}
