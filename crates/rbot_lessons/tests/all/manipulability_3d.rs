//! Behaviour of the `manipulability_3d` lesson, driven through AccessKit: a joint slider changes
//! Yoshikawa's w to the value rbot_core computes, the singularity buttons show w = 0, κ = ∞ and a
//! warning, the frame toggle changes the singular values but not the rank, the drive moves the tool
//! as commanded and records joint speeds (which blow up near the elbow singularity without damping
//! and stay bounded with it), the exercise accepts a singular pose and hints otherwise, and bad URLs
//! are reported.

#![allow(
    clippy::float_cmp,
    reason = "the values shown are compared exactly on purpose"
)]

use crate::common;

use common::{click, from_url, harness, harness_with, scroll_to, shown};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use nalgebra::DVector;
use rbot_core::kinematics;
use rbot_core::manipulability::{JacobianFrame, spatial_report, ur5_singularities};
use rbot_core::robot::presets::Preset;
use rbot_core::se3;
use rbot_lessons::format;
use rbot_lessons::lessons::manipulability_3d::{
    LINEAR_SPEED, MAX_JOINT_SPEED, Manipulability3d, SingularPoseExercise,
};
use rbot_lessons::{Lesson as _, Query};
use rbot_test_support::{NARROW, WIDE};

const W: &str = "w = √det(J Jᵀ)";
const KAPPA: &str = "κ = σ₁/σ₆";

fn core_w(lesson: &Manipulability3d) -> String {
    let r = spatial_report(lesson.robot(), lesson.theta(), lesson.frame()).expect("valid pose");
    format::number(r.yoshikawa(), 4)
}

fn tool_position(lesson: &Manipulability3d) -> nalgebra::Vector3<f64> {
    let t = kinematics::fk_space(lesson.robot(), lesson.theta()).expect("valid pose");
    se3::parts(&t).1
}

#[test]
fn a_joint_slider_changes_w_to_the_value_rbot_core_computes() {
    let mut h = harness::<Manipulability3d>();
    h.run();
    assert_eq!(h.state().preset(), Some(Preset::Ur5));
    let before = shown(&h, W);
    assert_eq!(before, core_w(h.state()));
    assert_ne!(before, "0", "the first pose is regular");
    h.get_by_label_contains("Regular configuration");
    h.get_by_role_and_label(Role::Slider, "θ3 (elbow)")
        .set_value_accesskit(45.0);
    h.run();
    assert!((h.state().theta()[2] - 45_f64.to_radians()).abs() < 1e-12);
    let after = shown(&h, W);
    assert_ne!(after, before, "bending the elbow changes w");
    assert_eq!(after, core_w(h.state()));
    assert!(
        h.state()
            .to_query()
            .iter()
            .any(|(k, v)| k == "q" && v == "45,-60,45,-120,-90,0"),
        "{:?}",
        h.state().to_query()
    );
}

#[test]
fn each_singularity_button_shows_w_zero_kappa_infinite_and_a_warning() {
    for (name, q) in ur5_singularities() {
        let mut h = harness::<Manipulability3d>();
        h.run();
        click(&mut h, &format!("{name} singularity"));
        assert!(
            (h.state().theta() - &q).amax() < 1e-12,
            "{name}: {} vs {}",
            h.state().theta(),
            q
        );
        scroll_to(&mut h, W);
        assert_eq!(shown(&h, W), "0", "{name}: w is exactly zero");
        assert_eq!(shown(&h, KAPPA), "∞", "{name}");
        assert_eq!(shown(&h, "rank J"), "5", "{name}");
        assert_eq!(shown(&h, "isotropy 1/κ"), "0", "{name}");
        h.get_by_label_contains("Twists the tool cannot perform");
        h.get_by_label_contains("Singular configuration");
    }
}

#[test]
fn close_to_the_elbow_singularity_a_warning_says_so() {
    let mut h = harness_with(from_url::<Manipulability3d>("q=0,-45,1,-45,90,0"), WIDE);
    h.run();
    h.get_by_label_contains("Close to a singularity");
    assert_ne!(shown(&h, W), "0", "not singular yet");
}

#[test]
fn toggling_the_frame_changes_the_singular_values_but_not_the_rank() {
    let mut h = harness::<Manipulability3d>();
    h.run();
    scroll_to(&mut h, "σ₁");
    let sigma_space = shown(&h, "σ₁");
    let w_space = shown(&h, W);
    click(&mut h, "body Jacobian J_b");
    assert_eq!(h.state().frame(), JacobianFrame::Body);
    scroll_to(&mut h, "σ₁");
    assert_ne!(shown(&h, "σ₁"), sigma_space, "Ad_T is not orthogonal");
    assert_eq!(shown(&h, "rank J"), "6");
    assert_eq!(shown(&h, W), core_w(h.state()));
    assert_eq!(
        shown(&h, W),
        w_space,
        "w = |det J| for six joints: det Ad_T = 1"
    );
    // The blocks have the same singular values in both frames (rotated coordinates).
    let body =
        spatial_report(h.state().robot(), h.state().theta(), JacobianFrame::Body).expect("valid");
    let space =
        spatial_report(h.state().robot(), h.state().theta(), JacobianFrame::Space).expect("valid");
    assert!((body.linear.singular_values - space.linear.singular_values).amax() < 1e-12);
    assert!(
        h.state()
            .to_query()
            .contains(&("frame".to_owned(), "body".to_owned()))
    );
}

#[test]
fn driving_along_x_moves_the_tool_along_x_and_records_joint_speeds() {
    let mut h = harness::<Manipulability3d>();
    h.run();
    click(&mut h, "+vx");
    let start = h.state().theta().clone();
    let p0 = tool_position(h.state());
    let rates = h.state().drive_rates().expect("valid").theta_dot;
    click(&mut h, "Play");
    assert!(h.state().is_playing());
    for _ in 0..4 {
        assert!(h.state_mut().step(0.05), "still driving");
        // Frames between steps leave the joint values alone (the sliders do not round them).
        h.run();
    }
    let t = 0.2;
    let moved = tool_position(h.state()) - p0;
    assert!(
        (moved.x - LINEAR_SPEED * t).abs() < 1e-4,
        "the tool moved along +x at the commanded speed: {moved:?}"
    );
    assert!(moved.y.abs() < 1e-4 && moved.z.abs() < 1e-4, "{moved:?}");
    let dtheta = h.state().theta() - &start;
    for i in 0..6 {
        if rates[i].abs() > 1e-3 {
            assert!(
                dtheta[i] * rates[i] > 0.0,
                "joint {i} moved the way J⁺V says: {dtheta:?} vs {rates:?}"
            );
        }
    }
    assert!((dtheta - rates * t).amax() < 0.01, "to first order θ̇ t");
    let history = h.state().drive_history();
    assert_eq!(history.len(), 20, "one sample per 0.01 s step");
    assert!(history.iter().all(|s| s.speeds.len() == 6 && s.max > 0.0));
    click(&mut h, "Pause");
    assert!(!h.state().is_playing());
    assert!(!h.state_mut().step(0.05), "paused: nothing moves");
}

/// Straightens the UR5's elbow with damping `lambda`, stepping at most `frames` frames of 0.05 s;
/// returns the lesson.
fn straighten_elbow(lambda: &str, frames: usize) -> Manipulability3d {
    let url = if lambda == "0" {
        String::new()
    } else {
        format!("lambda={lambda}")
    };
    let mut h = harness_with(from_url::<Manipulability3d>(&url), WIDE);
    h.run();
    click(&mut h, "Try it: straighten the UR5's elbow");
    click(&mut h, "Play");
    let mut n = 0;
    while n < frames && h.state_mut().step(0.05) {
        n += 1;
    }
    h.run();
    h.state().clone()
}

#[test]
fn without_damping_the_joint_speeds_blow_up_at_the_elbow_singularity() {
    let lesson = straighten_elbow("0", 400);
    assert!(!lesson.is_playing(), "the drive stopped by itself");
    let message = lesson.drive_message().expect("a reason is given");
    assert!(message.contains("bound"), "{message}");
    let history = lesson.drive_history();
    let first = history.first().expect("recorded").max;
    let peak = history.iter().map(|s| s.max).fold(0.0, f64::max);
    assert!(first < 1.0, "slow at the start: {first}");
    assert!(peak > MAX_JOINT_SPEED, "blown up: {peak}");
    assert!(
        lesson.theta()[2].to_degrees().abs() < 10.0,
        "the elbow is almost straight: {}",
        lesson.theta()[2].to_degrees()
    );
}

#[test]
fn with_damping_the_joint_speeds_stay_bounded() {
    let lambda = 0.05;
    let lesson = straighten_elbow("0.05", 200);
    let history = lesson.drive_history();
    assert!(
        history.len() > 100,
        "it drove for a while: {}",
        history.len()
    );
    let peak = history.iter().map(|s| s.max).fold(0.0, f64::max);
    // σ/(σ² + λ²) ≤ 1/(2λ): the speeds stay below ‖V‖/(2λ).
    assert!(peak <= LINEAR_SPEED / (2.0 * lambda) + 1e-9, "{peak}");
    assert!(
        lesson.drive_message().is_none_or(|m| !m.contains("bound")),
        "{:?}",
        lesson.drive_message()
    );
}

#[test]
fn the_exercise_accepts_a_singular_pose_and_hints_otherwise() {
    let inst = SingularPoseExercise::new(3);
    let mut h = harness_with(from_url::<Manipulability3d>("seed=3"), WIDE);
    h.run();
    click(&mut h, "Set up");
    let start = DVector::from_iterator(6, inst.start_deg.iter().map(|d| d.to_radians()));
    assert!((h.state().theta() - start).amax() < 1e-12);
    let slider = h.get_by_role_and_label(Role::Slider, "θ1 (shoulder_pan)");
    slider.scroll_to_me();
    h.run();
    h.get_by_role_and_label(Role::Slider, "θ1 (shoulder_pan)")
        .set_value_accesskit(inst.start_deg[0] + 40.0);
    h.run();
    click(&mut h, "Check 1");
    h.get_by_label_contains("Not yet");
    h.get_by_label_contains("Joints 1 and 6");

    click(&mut h, "Set up");
    let slider = h.get_by_role_and_label(Role::Slider, "θ5 (wrist_2)");
    slider.scroll_to_me();
    h.run();
    h.get_by_role_and_label(Role::Slider, "θ5 (wrist_2)")
        .set_value_accesskit(0.0);
    h.run();
    click(&mut h, "Check 1");
    h.get_by_label_contains("Correct");
    h.get_by_label_contains("Wrist singularity");
}

#[test]
fn a_redundant_arm_lists_its_self_motion_and_a_short_arm_says_why_w_is_zero() {
    let mut h = harness_with(from_url::<Manipulability3d>("robot=panda"), WIDE);
    h.run();
    h.get_by_label_contains("redundant");
    scroll_to(&mut h, W);
    h.get_by_label_contains("Self-motions");
    let mut h = harness_with(from_url::<Manipulability3d>("robot=planar_2r"), NARROW);
    h.run();
    h.get_by_label_contains("has 2 joints");
    scroll_to(&mut h, W);
    assert_eq!(shown(&h, W), "0");
    assert_eq!(shown(&h, "rank J"), "2");
}

#[test]
fn the_narrow_layout_shows_everything_in_one_column() {
    let mut h = harness_with(
        from_url::<Manipulability3d>("force=1&frame=body&drive=-wz"),
        NARROW,
    );
    h.run();
    h.get_by_label_contains("3D view: UR5");
    scroll_to(&mut h, "−ωz");
    click(&mut h, "Play");
    assert!(h.state_mut().step(0.05));
    h.run();
    assert_eq!(h.state().drive_history().len(), 5);
}

#[test]
fn bad_urls_are_reported_and_ignored() {
    let mut lesson = Manipulability3d::default();
    let (q, _) = Query::parse(
        "robot=r2d2&q=1,2&frame=x&scale=9&show=all&force=2&drive=up&lambda=1&seed=x&cam=1",
    );
    let issues = lesson.apply_query(&q);
    let keys: Vec<&str> = issues.iter().map(|i| i.name.as_str()).collect();
    assert_eq!(
        keys,
        [
            "robot", "q", "frame", "scale", "show", "force", "drive", "lambda", "seed", "cam"
        ],
        "{issues:?}"
    );
    assert!(lesson.to_query().is_empty(), "every default kept");
    let (q, _) = Query::parse("q=0,0,0,0,0,400");
    let issues = lesson.apply_query(&q);
    assert_eq!(issues.len(), 1, "{issues:?}");
    assert!(issues[0].reason.contains("outside its range"), "{issues:?}");
    let (q, _) = Query::parse("robot=urdf");
    let issues = lesson.apply_query(&q);
    assert!(
        issues[0].reason.contains("load the file again"),
        "{issues:?}"
    );
    let (q, _) = Query::parse("drive=%2Bwy&lambda=0.2&scale=2");
    assert!(lesson.apply_query(&q).is_empty());
    assert_eq!(lesson.lambda(), 0.2);
    assert_eq!(lesson.drive_direction().param(), "wy");
}

#[test]
fn elbow_singularity_snapshot() {
    let mut h = harness_with(from_url::<Manipulability3d>("force=1"), WIDE);
    h.run();
    click(&mut h, "elbow singularity");
    scroll_to(&mut h, "isotropy 1/κ");
    h.snapshot("lessons/manipulability_3d_elbow");
}

#[test]
fn drive_blow_up_snapshot() {
    let mut h = harness::<Manipulability3d>();
    h.run();
    click(&mut h, "Try it: straighten the UR5's elbow");
    click(&mut h, "Play");
    while h.state_mut().step(0.05) {}
    scroll_to(&mut h, "max |dθᵢ/dt|");
    h.snapshot("lessons/manipulability_3d_drive");
}

#[test]
fn exercise_snapshot_narrow() {
    let mut h = harness_with(from_url::<Manipulability3d>("seed=3&robot=panda"), NARROW);
    h.run();
    click(&mut h, "Check 1");
    h.get_by_label_contains("Not yet").scroll_to_me();
    h.run();
    h.snapshot("lessons/manipulability_3d_exercise_narrow");
}
