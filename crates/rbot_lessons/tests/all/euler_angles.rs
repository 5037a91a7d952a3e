//! Behaviour of the `euler_angles` lesson, driven through AccessKit: sliders, the order combo box,
//! gimbal lock and its family, dragging the body, the readings (both solutions, ±q) and the exercise.

#![allow(
    clippy::float_cmp,
    reason = "the values shown are compared exactly on purpose"
)]

use crate::common;

use common::{click, from_url, harness, harness_with, shown};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use rbot_core::rotation::{EulerOrder, euler_to_matrix, matrix_to_euler};
use rbot_lessons::Lesson as _;
use rbot_lessons::lessons::euler_angles::EulerAngles;
use rbot_test_support::{NARROW, WIDE, drag};

#[test]
fn default_readings_show_both_solutions_and_both_quaternions() {
    let mut h = harness::<EulerAngles>();
    h.run();
    assert_eq!(shown(&h, "ZYZ solution 1"), "(30.0°, 45.0°, 60.0°)");
    assert_eq!(shown(&h, "ZYZ solution 2"), "(-150.0°, -45.0°, -120.0°)");
    h.get_by_label("ZYX solution 2");
    h.get_by_label("YZX solution 1");
    let q = shown(&h, "q");
    let neg = shown(&h, "−q");
    assert!(q.starts_with('('), "{q}");
    // −q is q with every sign flipped.
    let flip: String = q
        .trim_matches(|c| c == '(' || c == ')')
        .split(", ")
        .map(|x| {
            let x = x.trim();
            x.strip_prefix('-')
                .map_or_else(|| format!("-{x}"), str::to_owned)
        })
        .collect::<Vec<_>>()
        .join(", ");
    assert_eq!(neg, format!("({flip})"));
    h.get_by_label("order (w, x, y, z), scalar first");
}

#[test]
fn beta_zero_locks_the_sum_and_beta_pi_the_difference() {
    let mut h = harness::<EulerAngles>();
    h.run();
    h.get_by_role_and_label(Role::Slider, "β (about y)")
        .set_value_accesskit(0.0);
    h.run();
    assert_eq!(shown(&h, "ZYZ α + γ"), "90.0°");
    assert_eq!(shown(&h, "distance to gimbal lock"), "0.00°");
    h.get_by_label_contains("only their sum is determined");
    h.get_by_role_and_label(Role::Slider, "β (about y)")
        .set_value_accesskit(180.0);
    h.run();
    assert_eq!(shown(&h, "ZYZ α − γ"), "-30.0°");
    h.get_by_label_contains("only their difference is determined");
}

#[test]
fn sliding_along_the_family_keeps_the_matrix() {
    let mut h = harness_with(from_url::<EulerAngles>("angles=30,0,60"), WIDE);
    h.run();
    let r = h.state().matrix();
    h.get_by_role_and_label(Role::Slider, "slide along the family")
        .set_value_accesskit(-20.0);
    h.run();
    let a = h.state().angles();
    assert!((a[2].to_degrees() + 20.0).abs() < 1e-9, "{a:?}");
    assert!(
        (a[0].to_degrees() - 110.0).abs() < 1e-9,
        "α + γ stays 90°: {a:?}"
    );
    assert!((h.state().matrix() - r).norm() < 1e-12);
    assert_eq!(shown(&h, "R moved by"), "0");
}

#[test]
fn go_to_gimbal_lock_and_switch_order_keeping_r() {
    let mut h = harness::<EulerAngles>();
    h.run();
    click(&mut h, "Go to gimbal lock");
    assert_eq!(h.state().angles()[1], 0.0);
    assert_eq!(shown(&h, "distance to gimbal lock"), "0.00°");
    click(&mut h, "Reset");
    let r = h.state().matrix();
    h.get_by_label("Euler order").click();
    h.run();
    h.get_by_label("ZYX").click();
    h.run();
    assert_eq!(h.state().order(), EulerOrder::Zyx);
    assert!(
        (h.state().matrix() - r).norm() < 1e-12,
        "the rotation is kept: {:?} {r:?} {:?}",
        h.state().angles(),
        h.state().matrix()
    );
    h.get_by_role_and_label(Role::Slider, "β (about y)");
    h.get_by_role_and_label(Role::Slider, "γ (about x)");
    click(&mut h, "Go to gimbal lock");
    assert_eq!(h.state().angles()[1].to_degrees().abs(), 90.0);
    let query = h.state().to_query();
    assert_eq!(query[0], ("order".to_owned(), "zyx".to_owned()));
}

#[test]
fn dragging_the_body_turns_it_and_the_angles_follow() {
    let mut h = harness::<EulerAngles>();
    h.run();
    let before = h.state().matrix();
    let view = h.get_by_role(Role::Canvas).rect();
    // The body sits at the origin, which the home camera looks at (slightly below the centre).
    let centre = view.center() + egui::vec2(0.0, 10.0);
    drag(&mut h, centre, centre + egui::vec2(60.0, 0.0));
    let after = h.state().matrix();
    assert!((after - before).norm() > 0.1, "the body turned");
    assert!(
        h.state().to_query().iter().all(|(k, _)| k != "cam"),
        "the camera stayed"
    );
    // The angles on the sliders describe the new matrix.
    let a = h.state().angles();
    assert!((euler_to_matrix(EulerOrder::Zyz, a) - after).norm() < 1e-12);
}

fn fresh_answers(h: &mut Harness<'_, EulerAngles>) {
    let seed = h.state().seed();
    let mut l = EulerAngles::default();
    let (q, _) = rbot_lessons::Query::parse(&format!("seed={seed}"));
    assert!(
        l.apply_query(&q).is_empty(),
        "a seed from the lesson is valid"
    );
    *h.state_mut() = l;
    h.run();
}

fn answer(h: &mut Harness<'_, EulerAngles>, deg: [f64; 3]) {
    for (name, v) in ["α", "β", "γ"].iter().zip(deg) {
        let node = h.get_by_role_and_label(Role::TextInput, name);
        node.scroll_to_me();
        h.run();
        let node = h.get_by_role_and_label(Role::TextInput, name);
        node.focus();
        node.type_text(&format!("{v}"));
        h.run();
    }
    click(h, "Check angles");
}

#[test]
fn the_exercise_accepts_either_solution_and_angles_mod_360_and_hints_otherwise() {
    let mut h = harness::<EulerAngles>();
    h.run();
    let task = h.state().task();
    let d = matrix_to_euler(task.order, &task.matrix);
    let other = d
        .solutions()
        .last()
        .copied()
        .expect("a solution")
        .map(f64::to_degrees);
    answer(&mut h, [other[0] + 360.0, other[1], other[2] - 360.0]);
    h.get_by_label_contains("✔ Correct.");
    fresh_answers(&mut h);
    answer(
        &mut h,
        [
            task.angles_deg[0] + 25.0,
            task.angles_deg[1],
            task.angles_deg[2],
        ],
    );
    h.get_by_label_contains("✘ Not yet.");
    fresh_answers(&mut h);
    answer(&mut h, [1.0, 2.0, 3.0]);
    h.get_by_label_contains("✘ Not yet.");
}

#[test]
fn at_a_singular_instance_any_family_member_is_accepted() {
    let seed = (1..500)
        .find(|s| {
            let t = from_url::<EulerAngles>(&format!("seed={s}")).task();
            matrix_to_euler(t.order, &t.matrix).is_singular()
        })
        .expect("a singular instance");
    let mut h = harness_with(from_url::<EulerAngles>(&format!("seed={seed}")), WIDE);
    h.run();
    let task = h.state().task();
    let lock = *matrix_to_euler(task.order, &task.matrix)
        .gimbal_lock()
        .expect("locked");
    let member = lock
        .solution_with_last(77f64.to_radians())
        .map(f64::to_degrees);
    answer(&mut h, member);
    h.get_by_label_contains("a whole family of angles is right");
}

#[test]
fn new_exercise_draws_another_seed_and_links_reproduce_it() {
    let mut h = harness::<EulerAngles>();
    h.run();
    click(&mut h, "New exercise");
    let seed = h.state().seed();
    assert_ne!(seed, 1);
    let link = rbot_lessons::url_state::encode(&h.state().to_query());
    assert_eq!(from_url::<EulerAngles>(&link).task(), h.state().task());
}

#[test]
fn bad_links_give_issues() {
    let mut lesson = EulerAngles::default();
    let (query, _) = rbot_lessons::Query::parse("order=abc&angles=1,2,3,4&seed=-1&cam=1");
    let names: Vec<String> = lesson
        .apply_query(&query)
        .into_iter()
        .map(|i| i.name)
        .collect();
    assert_eq!(names, ["order", "angles", "cam", "seed"]);
}

/// Gimbal lock in ZYZ: two rings in one plane, the family and the warnings.
#[test]
fn gimbal_lock_snapshot() {
    let mut h = harness_with(from_url::<EulerAngles>("angles=40,0,-10"), WIDE);
    h.run();
    h.snapshot("lessons/euler_angles_gimbal_lock");
}

#[test]
fn narrow_layout_has_the_view_and_the_sliders() {
    let mut h = harness_with(EulerAngles::default(), NARROW);
    h.run();
    h.get_by_role(Role::Canvas);
    h.get_by_role_and_label(Role::Slider, "α (about z)");
}
