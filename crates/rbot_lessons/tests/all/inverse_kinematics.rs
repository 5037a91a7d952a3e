//! Behaviour of the `inverse_kinematics` lesson, driven through AccessKit: 2R targets inside, on the
//! edges of and outside the workspace (and the base with l₁ = l₂) show rbot_core's solutions; a drag
//! in the 2D view moves the target; the elbow manipulator shows its eight solutions (or why there is
//! none); the numerical solvers step, converge for a reachable UR5 target and fail visibly for an
//! unreachable one; the exercises accept right answers and hint at wrong ones; bad URLs are reported.

#![allow(
    clippy::float_cmp,
    reason = "the values shown are compared exactly on purpose"
)]

use crate::common;

use common::{answer, click, from_url, harness, harness_with, shown};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use rbot_core::ik::{self, Planar2rIk, StopReason};
use rbot_core::kinematics::planar_fk;
use rbot_lessons::lessons::inverse_kinematics::{
    AnglesExercise, CountExercise, InverseKinematics, MAX_ITERATIONS, Method, Mode, joint_text,
    pose_matrix,
};
use rbot_lessons::{Lesson as _, Query, format};
use rbot_test_support::{NARROW, WIDE, drag};

fn lesson_harness(url: &str) -> Harness<'static, InverseKinematics> {
    let mut h = harness_with(from_url::<InverseKinematics>(url), WIDE);
    h.run();
    h
}

/// An angle as the lesson shows it.
fn deg(rad: f64) -> String {
    let s = format::degrees(rad);
    if s == "-0.0°" { "0.0°".to_owned() } else { s }
}

/// Checks that the 2R values shown are rbot_core's for the lesson's current arm and target.
fn assert_planar_shown(h: &Harness<'_, InverseKinematics>) -> Planar2rIk {
    let [l1, l2] = h.state().lengths();
    let [x, y] = h.state().target();
    let ik = ik::planar_2r(l1, l2, x, y);
    let count = shown(h, "solutions");
    match &ik {
        Planar2rIk::Unreachable => assert_eq!(count, "0 (no solution)", "unreachable"),
        Planar2rIk::Infinite => assert_eq!(count, "∞ (infinitely many)", "infinite"),
        Planar2rIk::Solutions(s) => assert_eq!(count, s.len().to_string(), "finite"),
    }
    for (k, s) in ik.solutions().iter().enumerate() {
        let which = if k == 0 {
            "solution 1"
        } else {
            "solution 2 (flipped)"
        };
        assert_eq!(shown(h, &format!("θ1 of {which}")), deg(s[0]), "{which}");
        assert_eq!(shown(h, &format!("θ2 of {which}")), deg(s[1]), "{which}");
    }
    ik
}

#[test]
fn a_target_inside_the_ring_has_two_solutions_and_typed_values_update_them() {
    let mut h = harness::<InverseKinematics>();
    h.run();
    assert_eq!(h.state().mode(), Mode::Planar2r);
    let ik = assert_planar_shown(&h);
    assert_eq!(ik.solutions().len(), 2);
    assert!(ik.solutions()[0][1] > 0.0 && ik.solutions()[1][1] < 0.0);
    h.get_by_role_and_label(Role::Slider, "x")
        .set_value_accesskit(-0.5);
    h.get_by_role_and_label(Role::Slider, "y")
        .set_value_accesskit(0.9);
    h.run();
    assert_eq!(h.state().target(), [-0.5, 0.9]);
    let ik = assert_planar_shown(&h);
    assert_eq!(ik.solutions().len(), 2);
    h.get_by_label_contains("Two solutions");
    assert!(shown(&h, "β (at the base)").ends_with('°'));
}

#[test]
fn edges_outside_and_the_base_are_shown_as_such() {
    // Outside: no solution, said clearly.
    let h = lesson_harness("target=3,0");
    assert!(matches!(assert_planar_shown(&h), Planar2rIk::Unreachable));
    h.get_by_label_contains(
        "No solution: the target is r = 3.000 m from the base, beyond the reach",
    );
    // In the hole near the base.
    let h = lesson_harness("target=0.1,0");
    assert!(matches!(assert_planar_shown(&h), Planar2rIk::Unreachable));
    h.get_by_label_contains("closer than |l₁ − l₂| = 0.200 m");
    // On the outer edge: one solution, stretched.
    let h = lesson_harness("target=0,1.8");
    let ik = assert_planar_shown(&h);
    assert_eq!(ik.solutions().len(), 1);
    assert_eq!(shown(&h, "θ2 of solution 1"), "0.0°");
    assert_eq!(shown(&h, "θ1 of solution 1"), "90.0°");
    h.get_by_label_contains("on the outer edge, the arm is stretched");
    // On the inner edge: one solution, folded.
    let h = lesson_harness("target=0.2,0");
    assert_eq!(assert_planar_shown(&h).solutions().len(), 1);
    assert_eq!(shown(&h, "θ2 of solution 1"), "180.0°");
    // The base with l₁ = l₂: infinitely many.
    let h = lesson_harness("l=0.7,0.7&target=0,0");
    assert!(matches!(assert_planar_shown(&h), Planar2rIk::Infinite));
    h.get_by_label_contains("Infinitely many solutions");
    // The same base with l₁ ≠ l₂ is out of reach.
    let h = lesson_harness("target=0,0");
    assert!(matches!(assert_planar_shown(&h), Planar2rIk::Unreachable));
}

#[test]
fn the_quick_buttons_put_the_target_on_the_edges_and_the_base() {
    let mut h = harness::<InverseKinematics>();
    h.run();
    click(&mut h, "on the outer edge");
    assert_eq!(assert_planar_shown(&h).solutions().len(), 1);
    click(&mut h, "on the inner edge");
    assert_eq!(assert_planar_shown(&h).solutions().len(), 1);
    click(&mut h, "out of reach");
    assert!(matches!(assert_planar_shown(&h), Planar2rIk::Unreachable));
    click(&mut h, "at the base, l₂ = l₁");
    assert!(matches!(assert_planar_shown(&h), Planar2rIk::Infinite));
    assert_eq!(h.state().lengths(), [1.0, 1.0]);
}

#[test]
fn dragging_in_the_2d_view_moves_the_target() {
    let mut h = harness::<InverseKinematics>();
    h.run();
    let from = h
        .state()
        .screen_of_point(1.2, 0.6)
        .expect("the view was drawn");
    let to = h
        .state()
        .screen_of_point(0.4, 1.1)
        .expect("the view was drawn");
    drag(&mut h, from, to);
    let [x, y] = h.state().target();
    assert!((x - 0.4).abs() < 0.02 && (y - 1.1).abs() < 0.02, "{x}, {y}");
    assert_planar_shown(&h);
    let q = h.state().to_query();
    assert!(q.iter().any(|(k, _)| k == "target"), "{q:?}");
    assert!(
        !q.iter().any(|(k, _)| k == "view"),
        "a primary drag moves the target, not the camera: {q:?}"
    );
    // A drag out of the ring makes the target unreachable, shown as such.
    let far = h
        .state()
        .screen_of_point(2.0, -0.4)
        .expect("the view was drawn");
    drag(&mut h, to, far);
    assert!(matches!(assert_planar_shown(&h), Planar2rIk::Unreachable));
}

#[test]
fn the_elbow_manipulator_shows_eight_solutions_and_picks_one() {
    let mut h = lesson_harness("mode=elbow");
    let lesson = h.state();
    let want = ik::elbow(lesson.elbow_robot(), &pose_matrix(&lesson.elbow_pose())).unwrap();
    assert_eq!(want.solutions.len(), 8);
    assert_eq!(shown(&h, "solutions"), "8");
    for (k, s) in want.solutions.iter().enumerate() {
        let text = shown(&h, &format!("solution {}", k + 1));
        assert!(
            text.starts_with(&joint_text(h.state().elbow_robot(), &s.theta)),
            "{k}: {text}"
        );
        assert!(s.residual < 1e-9, "{k}: {}", s.residual);
    }
    h.get_by_role_and_label(Role::Button, "3").click();
    h.run();
    assert_eq!(h.state().selected_solution(), 2);
    assert!(
        h.state()
            .to_query()
            .iter()
            .any(|(k, v)| k == "sol" && v == "3")
    );
    h.get_by_label("How solution 3 was found");
    h.get_by_label_contains("3D view: the elbow manipulator, 8 solutions");
}

#[test]
fn an_unreachable_elbow_target_says_which_subproblem_fails() {
    let h = lesson_harness("mode=elbow&pose=1.5,0,0.4,0,0,0");
    let lesson = h.state();
    let want = ik::elbow(lesson.elbow_robot(), &pose_matrix(&lesson.elbow_pose())).unwrap();
    let reason = want.unreachable_reason().expect("out of reach");
    assert_eq!(shown(&h, "solutions"), "0");
    h.get_by_label_contains(&format!(
        "No solution: this pose cannot be reached — {reason}"
    ));
    assert!(reason.contains("subproblem 3"), "{reason}");
    assert!(h.query_by_role_and_label(Role::Button, "1").is_none());
}

/// The values shown for the current iterate.
fn iterate_errors(h: &Harness<'_, InverseKinematics>) -> (usize, f64, f64) {
    let k = shown(h, "iterate k").parse().expect("a count");
    let w = shown(h, "‖ω‖ (rad)").parse().expect("a number");
    let v = shown(h, "‖v‖ (m)").parse().expect("a number");
    (k, w, v)
}

#[test]
fn stepping_newton_raphson_shrinks_the_error_and_converges() {
    let mut h = lesson_harness("mode=numerical");
    let run = h.state().numerical_run().unwrap();
    assert!(run.converged, "{:?}", run.stop);
    let (k0, w0, v0) = iterate_errors(&h);
    assert_eq!(k0, 0);
    assert_eq!(
        shown(&h, "‖ω‖ (rad)"),
        format::number(run.iterates[0].error_angular, 3)
    );
    assert!(
        shown(&h, "V = [ω; v]").starts_with('['),
        "the twist is shown"
    );
    let mut last = (w0, v0);
    for step in 1..=3 {
        click(&mut h, "Step");
        let (k, w, v) = iterate_errors(&h);
        assert_eq!(k, step);
        assert!(
            w < last.0 && v < last.1,
            "step {step}: {last:?} → ({w}, {v})"
        );
        assert_eq!(
            shown(&h, "‖v‖ (m)"),
            format::number(run.iterates[step].error_linear, 3)
        );
        last = (w, v);
    }
    assert!(h.query_by_label_contains("Converged after").is_none());
    click(&mut h, "To the end");
    let (k, w, v) = iterate_errors(&h);
    assert_eq!(k, run.iterations());
    assert!(w <= 1e-6 && v <= 1e-6, "{w}, {v}");
    h.get_by_label_contains(&format!("Converged after {} iterations", run.iterations()));
    assert!(
        h.state()
            .to_query()
            .iter()
            .any(|(k, v)| k == "iter" && *v == run.iterations().to_string())
    );
    click(&mut h, "Reset");
    assert_eq!(h.state().shown_iterate(), (0, 0));
}

#[test]
fn an_unreachable_ur5_target_fails_visibly_with_both_methods() {
    for method in ["nr", "dls"] {
        let mut h = lesson_harness(&format!(
            "mode=numerical&goal=1.5,0,0.3,0,0,0&method={method}&lambda=0.05"
        ));
        let run = h.state().numerical_run().unwrap();
        assert!(!run.converged, "{method}");
        assert!(run.iterations() <= MAX_ITERATIONS, "{method}: bounded");
        click(&mut h, "To the end");
        h.get_by_label_contains(&format!(
            "No solution after {} iterations",
            run.iterations()
        ));
        let reason = match run.stop {
            StopReason::MaxIterations => "the cap of 200 was reached",
            StopReason::Stalled => "the solver stalled",
            StopReason::NonFinite => "non-finite",
            StopReason::Converged => unreachable!("not converged"),
        };
        h.get_by_label_contains(reason);
        let (k, _, v) = iterate_errors(&h);
        assert_eq!(k, run.iterations());
        assert!(v > 0.1, "{method}: still far: {v}");
    }
}

#[test]
fn the_method_and_damping_are_used_and_written() {
    let mut h = lesson_harness("mode=numerical");
    click(&mut h, "Damped least squares");
    assert_eq!(h.state().method(), Method::DampedLeastSquares);
    h.get_by_role_and_label(Role::Slider, "λ")
        .set_value_accesskit(0.2);
    h.run();
    assert!((h.state().lambda() - 0.2).abs() < 1e-9);
    let q = h.state().to_query();
    assert!(q.iter().any(|(k, v)| k == "method" && v == "dls"), "{q:?}");
    assert!(q.iter().any(|(k, v)| k == "lambda" && v == "0.2"), "{q:?}");
    let run = h.state().numerical_run().unwrap();
    let want = ik::damped_least_squares(
        h.state().robot(),
        &pose_matrix(&h.state().goal()),
        h.state().start(),
        &ik::IkOptions {
            max_iterations: MAX_ITERATIONS,
            ..ik::IkOptions::default()
        },
        &ik::DlsOptions {
            damping: 0.2,
            ..ik::DlsOptions::default()
        },
    )
    .unwrap();
    assert_eq!(run, want);
    // Changing the target starts the stepping over.
    click(&mut h, "Step");
    assert_eq!(h.state().shown_iterate(), (1, 1));
    h.get_by_role_and_label(Role::Slider, "z").scroll_to_me();
    h.run();
    h.get_by_role_and_label(Role::Slider, "z")
        .set_value_accesskit(0.4);
    h.run();
    h.run();
    assert_eq!(h.state().shown_iterate(), (0, 0));
}

#[test]
fn the_angles_exercise_accepts_either_solution_and_hints_otherwise() {
    let inst = AnglesExercise::new(3);
    let sols = inst.solutions();
    assert_eq!(sols.len(), 2);
    let typed = |s: [f64; 2]| format!("{:.2}, {:.2}", s[0].to_degrees(), s[1].to_degrees());
    for s in &sols {
        let mut h = harness_with(from_url::<InverseKinematics>("seed=3"), WIDE);
        h.run();
        answer(&mut h, "θ1, θ2 (°)", &typed(*s), "Check 1");
        h.get_by_label_contains("Correct");
    }
    // θ₁ of one solution with θ₂ of the other.
    let mut h = harness_with(from_url::<InverseKinematics>("seed=3"), WIDE);
    h.run();
    answer(
        &mut h,
        "θ1, θ2 (°)",
        &typed([sols[1][0], sols[0][1]]),
        "Check 1",
    );
    h.get_by_label_contains("belongs to the other solution");
}

#[test]
fn every_exercise_instance_is_consistent_with_rbot_core() {
    let mut printed_hints = 0;
    for seed in 0..300 {
        let inst = AnglesExercise::new(seed);
        for s in inst.solutions() {
            let (x, y, _) = planar_fk(&[inst.l1, inst.l2], &s);
            assert!((x - inst.x).hypot(y - inst.y) < 1e-9, "seed {seed}");
            let text = format!("{}, {}", s[0].to_degrees(), s[1].to_degrees());
            assert!(inst.check(&text).is_correct(), "seed {seed}");
            let radians = format!("{}, {}", s[0], s[1]);
            assert!(!inst.check(&radians).is_correct(), "seed {seed}: radians");
        }
        // The notes' printed β, where it gives an angle that misses.
        let notes = rbot_core::errata::notes_ik_2r(inst.l1, inst.l2, inst.x, inst.y, true);
        let (px, py, _) = planar_fk(&[inst.l1, inst.l2], &notes[0]);
        if notes[0][0].is_finite() && (px - inst.x).hypot(py - inst.y) > 0.05 {
            let text = format!("{}, {}", notes[0][0].to_degrees(), notes[0][1].to_degrees());
            let rbot_lessons::exercise::Feedback::Incorrect(hint) = inst.check(&text) else {
                panic!("seed {seed}: the printed β is not accepted");
            };
            assert!(hint.contains("(4.7.4)"), "seed {seed}: {hint}");
            printed_hints += 1;
        }
        let count = CountExercise::new(seed);
        let want = match count.answer() {
            Planar2rIk::Unreachable => "0".to_owned(),
            Planar2rIk::Solutions(s) => s.len().to_string(),
            Planar2rIk::Infinite => "∞".to_owned(),
        };
        assert!(count.check(&want).is_correct(), "seed {seed}: {want}");
        let wrong = if want == "2" { "1" } else { "2" };
        assert!(!count.check(wrong).is_correct(), "seed {seed}");
        assert!(
            matches!(
                count.check("many ways"),
                rbot_lessons::exercise::Feedback::Invalid(_)
            ),
            "seed {seed}"
        );
    }
    assert!(printed_hints > 10, "the erratum hint is exercised");
    // Every kind of answer occurs.
    let kinds: std::collections::HashSet<String> = (0..300)
        .map(|s| format!("{:?}", CountExercise::new(s).answer().solutions().len()))
        .collect();
    assert!(kinds.len() >= 3, "{kinds:?}");
    assert!(
        (0..300).any(|s| matches!(CountExercise::new(s).answer(), Planar2rIk::Infinite)),
        "the base case occurs"
    );
    assert!(
        (0..300).any(|s| CountExercise::new(s).answer().solutions().len() == 1),
        "the edge cases occur"
    );
}

#[test]
fn the_count_exercise_is_checked_in_the_ui() {
    let inst = CountExercise::new(5);
    let want = match inst.answer() {
        Planar2rIk::Unreachable => "0".to_owned(),
        Planar2rIk::Solutions(s) => s.len().to_string(),
        Planar2rIk::Infinite => "inf".to_owned(),
    };
    let mut h = harness_with(from_url::<InverseKinematics>("seed=5"), NARROW);
    h.run();
    answer(&mut h, "solutions", &want, "Check 2");
    h.get_by_label_contains("Correct");
    click(&mut h, "New exercises");
    assert!(
        h.state().to_query().iter().any(|(k, _)| k == "seed"),
        "the new seed is in the link"
    );
}

#[test]
fn bad_urls_are_reported_and_ignored() {
    let mut lesson = InverseKinematics::default();
    let (q, _) = Query::parse(
        "mode=3d&l=1,-1&target=9,0&view=0,0,0&pose=1,2&sol=9&robot=r2d2&q=1,2&goal=0,0,0,0,0,400\
         &method=gauss&lambda=0&iter=-1&seed=x&cam=1,2,3,4,5,6",
    );
    let issues = lesson.apply_query(&q);
    let keys: Vec<&str> = issues.iter().map(|i| i.name.as_str()).collect();
    assert_eq!(
        keys,
        [
            "mode", "l", "target", "view", "pose", "sol", "robot", "q", "goal", "method", "lambda",
            "iter", "seed", "cam"
        ],
        "{issues:?}"
    );
    assert!(issues.iter().all(|i| !i.reason.is_empty()));
    let fresh = InverseKinematics::default();
    assert_eq!(lesson.to_query(), fresh.to_query(), "every default kept");
    for url in [
        "l=1e400,1",
        "target=NaN,0",
        "pose=0,0,0,0,0,1e308",
        "pose=9,0,0,0,0,0",
        "goal=0,0,0,0,0",
        "iter=100000",
        "sol=0",
        "lambda=2",
        "mode=numerical&q=0,0,0,0,0,9999",
    ] {
        let (q, parse_issues) = Query::parse(url);
        let issues = lesson.apply_query(&q);
        assert_eq!(issues.len() + parse_issues.len(), 1, "{url}: {issues:?}");
    }
    // An iterate past the end of the run is clamped to the last one, not an error.
    let lesson = from_url::<InverseKinematics>("mode=numerical&iter=150");
    let run = lesson.numerical_run().unwrap();
    assert_eq!(lesson.shown_iterate().0, run.iterations());
}

#[test]
fn elbow_snapshot() {
    let mut h = harness_with(from_url::<InverseKinematics>("mode=elbow&sol=4"), WIDE);
    h.run();
    h.snapshot("lessons/inverse_kinematics_elbow");
}

#[test]
fn failed_numerical_run_snapshot() {
    let mut h = harness_with(
        from_url::<InverseKinematics>(
            "mode=numerical&goal=1.2,0,0.3,0,0,0&method=dls&lambda=0.05&iter=200",
        ),
        WIDE,
    );
    h.run();
    h.snapshot("lessons/inverse_kinematics_numerical_failed");
}

#[test]
fn no_text_overlaps_in_any_part_wide_or_narrow() {
    use egui_kittest::kittest::{By, NodeT as _};
    for size in [WIDE, NARROW] {
        for url in [
            "mode=2r",
            "mode=2r&target=3,0",
            "mode=elbow",
            "mode=elbow&pose=1.1,0,0.4,0,0,0",
            "mode=numerical&iter=3",
            "mode=numerical&robot=panda&method=dls",
        ] {
            let mut h = harness_with(from_url::<InverseKinematics>(url), size);
            h.run();
            let labels: Vec<(String, egui::Rect)> = h
                .query_all(By::new().predicate(|n| {
                    n.role() == Role::Label && n.value().is_some_and(|v| !v.trim().is_empty())
                }))
                .map(|n| (n.accesskit_node().value().unwrap_or_default(), n.rect()))
                .collect();
            for (i, (a_text, a)) in labels.iter().enumerate() {
                if a.min.y < size.y && a.max.y > 0.0 {
                    assert!(
                        a.max.x <= size.x + 1.0,
                        "{url} {size:?}: “{a_text}” runs off the right edge ({a:?})"
                    );
                }
                for (b_text, b) in &labels[i + 1..] {
                    let overlap = a.intersect(*b);
                    assert!(
                        !(overlap.width() > 2.0 && overlap.height() > 2.0),
                        "{url} {size:?}: “{a_text}” {a:?} overlaps “{b_text}” {b:?}"
                    );
                }
            }
        }
    }
}
