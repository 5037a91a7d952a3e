//! Known values of the inverse kinematics (`rbot_core::ik`, `mr::ikin_body`/`ikin_space`): 2R cases
//! derived by hand, the Modern Robotics library's `IKinBody`/`IKinSpace` examples and the book's
//! Example 6.1, each Paden–Kahan subproblem on hand-made geometry (0, 1, 2 and infinitely many
//! solutions), the elbow manipulator's round trip and solution count, and Newton–Raphson / damped
//! least squares on the UR5. Runs natively and in the browser.

#![allow(
    clippy::float_cmp,
    reason = "exact values on the boundary are the contract under test"
)]

use crate::common;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, FRAC_PI_6, PI};

use common::SplitMix64;
use common::ik as checks;
use nalgebra::{DMatrix, DVector, Matrix4, Matrix6xX, Vector3};
use rbot_core::ik::{
    self, DlsOptions, ErrorFrame, IkError, IkMethod, IkOptions, Infeasible, Planar2rIk,
    RestartOptions, Solutions, StopReason,
};
use rbot_core::kinematics::{fk_space, jacobian_space};
use rbot_core::mr;
use rbot_core::robot::{JointKind, Robot, presets};
use rbot_core::se3;

fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

fn v(x: f64, y: f64, z: f64) -> Vector3<f64> {
    Vector3::new(x, y, z)
}

// ---- 2R ------------------------------------------------------------------------------------

#[test]
fn planar_2r_inside_has_two_solutions_elbow_positive_first() {
    // l₁ = l₂ = 1, target (1, 1): the elbow at (1, 0) or at (0, 1).
    let Planar2rIk::Solutions(s) = ik::planar_2r(1.0, 1.0, 1.0, 1.0) else {
        panic!("two solutions expected");
    };
    assert_eq!(s.len(), 2);
    assert!(close(&s[0], &[0.0, FRAC_PI_2], 1e-12), "{s:?}");
    assert!(close(&s[1], &[FRAC_PI_2, -FRAC_PI_2], 1e-12), "{s:?}");
    // The notes' geometric form agrees; its triangle has α = π/2 and the corrected β = π/4, while
    // the β printed in (4.7.4), acos((r² + l₁² − l₂²)/(2 l₁ l₂)) = acos(1) = 0, does not.
    let g = ik::planar_2r_beta(1.0, 1.0, 1.0, 1.0);
    assert!(close(&g.solutions()[0], &s[0], 1e-12) && close(&g.solutions()[1], &s[1], 1e-12));
    let tri = ik::planar_2r_triangle(1.0, 1.0, 1.0, 1.0).unwrap();
    assert!((tri.alpha - FRAC_PI_2).abs() < 1e-12 && (tri.beta - FRAC_PI_4).abs() < 1e-12);
    let printed = ((tri.r * tri.r + 1.0 - 1.0) / 2.0_f64)
        .clamp(-1.0, 1.0)
        .acos();
    assert!(
        printed.abs() < 1e-7,
        "the printed β is 0 here, got {printed}"
    );
}

#[test]
fn planar_2r_boundary_has_one_solution() {
    assert_eq!(
        ik::planar_2r(1.0, 1.0, 2.0, 0.0),
        Planar2rIk::Solutions(vec![[0.0, 0.0]])
    );
    let Planar2rIk::Solutions(s) = ik::planar_2r(0.7, 0.3, 0.0, 1.0) else {
        panic!("outer boundary");
    };
    assert!(
        s.len() == 1 && close(&s[0], &[FRAC_PI_2, 0.0], 1e-12),
        "{s:?}"
    );
    // Within the tolerance of the outer boundary: still one, straight.
    let Planar2rIk::Solutions(s) = ik::planar_2r(1.0, 1.0, 2.0 + 1e-12, 0.0) else {
        panic!("within tolerance");
    };
    assert_eq!(s, vec![[0.0, 0.0]]);
    // Inner boundary r = |l₁ − l₂| > 0: folded, θ₂ = π. With l₁ > l₂ link 1 points at the target,
    // with l₁ < l₂ away from it.
    assert_eq!(
        ik::planar_2r(1.0, 0.4, 0.6, 0.0),
        Planar2rIk::Solutions(vec![[0.0, PI]])
    );
    let Planar2rIk::Solutions(s) = ik::planar_2r(0.4, 1.0, 0.6, 0.0) else {
        panic!("inner boundary");
    };
    assert!(s.len() == 1 && close(&s[0], &[PI, PI], 1e-12), "{s:?}");
    let (x, y) = checks::planar_tip(0.4, 1.0, s[0][0], s[0][1]);
    assert!((x - 0.6).abs() < 1e-12 && y.abs() < 1e-12);
}

#[test]
fn planar_2r_outside_and_bad_input_are_unreachable() {
    assert_eq!(ik::planar_2r(1.0, 1.0, 2.1, 0.0), Planar2rIk::Unreachable);
    // Inside the hole of the annulus.
    assert_eq!(ik::planar_2r(1.0, 0.4, 0.5, 0.0), Planar2rIk::Unreachable);
    assert_eq!(ik::planar_2r(1.0, 0.4, 0.0, 0.0), Planar2rIk::Unreachable);
    for (l1, l2, x, y) in [
        (1.0, 1.0, f64::NAN, 0.0),
        (1.0, 1.0, 0.0, f64::INFINITY),
        (f64::NAN, 1.0, 0.5, 0.5),
        (0.0, 1.0, 0.5, 0.5),
        (-1.0, 1.0, 0.5, 0.5),
        (1.0, f64::INFINITY, 0.5, 0.5),
    ] {
        assert_eq!(ik::planar_2r(l1, l2, x, y), Planar2rIk::Unreachable);
        assert_eq!(ik::planar_2r_beta(l1, l2, x, y), Planar2rIk::Unreachable);
        assert_eq!(ik::planar_2r_triangle(l1, l2, x, y), None);
    }
}

#[test]
fn planar_2r_base_with_equal_links_is_infinite() {
    assert_eq!(ik::planar_2r(0.5, 0.5, 0.0, 0.0), Planar2rIk::Infinite);
    assert_eq!(ik::planar_2r_beta(0.5, 0.5, 0.0, 0.0), Planar2rIk::Infinite);
    assert!(ik::planar_2r(0.5, 0.5, 0.0, 0.0).solutions().is_empty());
}

#[test]
fn planar_2r_seeded_round_trips() {
    let mut rng = SplitMix64::new(71);
    for _ in 0..200 {
        let (l1, l2) = (rng.uniform(0.1, 2.0), rng.uniform(0.1, 2.0));
        let (t1, t2) = (rng.uniform(-PI, PI), rng.uniform(-PI, PI));
        checks::planar_2r_round_trip(l1, l2, t1, t2).unwrap();
    }
}

// ---- Subproblem 1 ----------------------------------------------------------------------------

#[test]
fn subproblem1_quarter_and_half_turns() {
    let (w, r) = (Vector3::z(), Vector3::x());
    let s = ik::subproblem1(&w, &r, &v(2.0, 0.0, 5.0), &v(1.0, 1.0, 5.0)).unwrap();
    assert_eq!(s.solutions.count(), Some(1));
    assert!((s.solutions.values()[0] - FRAC_PI_2).abs() < 1e-12);
    assert_eq!(s.u_proj, v(1.0, 0.0, 0.0));
    assert_eq!(s.v_proj, v(0.0, 1.0, 0.0));
    assert_eq!(s.circle_p.centre, v(1.0, 0.0, 5.0));
    assert_eq!(s.circle_p.radius, 1.0);
    // A half turn is π (not −π), and an axis of any length is normalised.
    let s = ik::subproblem1(&(w * 3.0), &r, &v(2.0, 0.0, 0.0), &v(0.0, 0.0, 0.0)).unwrap();
    assert_eq!(s.solutions, Solutions::Finite(vec![PI]));
    // Clockwise.
    let s = ik::subproblem1(&w, &r, &v(2.0, 0.0, 0.0), &v(1.0, -1.0, 0.0)).unwrap();
    assert!((s.solutions.values()[0] + FRAC_PI_2).abs() < 1e-12);
}

#[test]
fn subproblem1_no_solution_and_continuum() {
    let (w, r, p) = (Vector3::z(), Vector3::x(), v(2.0, 0.0, 5.0));
    let s = ik::subproblem1(&w, &r, &p, &v(1.0, 1.0, 6.0)).unwrap();
    assert_eq!(
        s.solutions,
        Solutions::NoSolution(Infeasible::HeightsDiffer { p: 5.0, q: 6.0 })
    );
    let s = ik::subproblem1(&w, &r, &p, &v(1.0, 2.0, 5.0)).unwrap();
    assert_eq!(
        s.solutions,
        Solutions::NoSolution(Infeasible::RadiiDiffer { p: 1.0, q: 2.0 })
    );
    // p on the axis and q = p: every θ.
    let s = ik::subproblem1(&w, &r, &v(1.0, 0.0, 3.0), &v(1.0, 0.0, 3.0)).unwrap();
    assert_eq!(s.solutions, Solutions::Infinite(0.0));
    assert_eq!(s.solutions.count(), None);
    // Bad input is an error, not a solution.
    assert!(matches!(
        ik::subproblem1(&Vector3::zeros(), &r, &p, &p),
        Err(IkError::ZeroAxis { .. })
    ));
    assert!(matches!(
        ik::subproblem1(&w, &r, &v(f64::NAN, 0.0, 0.0), &p),
        Err(IkError::NonFinite { .. })
    ));
}

// ---- Subproblem 2 ----------------------------------------------------------------------------

#[test]
fn subproblem2_two_solutions_by_hand() {
    // Axes z (outer) and x (inner) through the origin; ŷ to (x̂ + ẑ)/√2. The circles meet at
    // c = (0, ±1/√2, 1/√2): θ₂ = π/4 then θ₁ = −π/2, or θ₂ = 3π/4 then θ₁ = π/2.
    let h = 0.5f64.sqrt();
    let q = v(h, 0.0, h);
    let s = ik::subproblem2(
        &Vector3::z(),
        &Vector3::x(),
        &Vector3::zeros(),
        &Vector3::y(),
        &q,
    )
    .unwrap();
    assert!((s.alpha - h).abs() < 1e-12 && s.beta.abs() < 1e-12);
    assert!((s.gamma_squared - 0.5).abs() < 1e-12);
    let values = s.solutions.values();
    assert_eq!(values.len(), 2);
    assert!(
        close(&values[0], &[-FRAC_PI_2, FRAC_PI_4], 1e-12),
        "{values:?}"
    );
    assert!(
        close(&values[1], &[FRAC_PI_2, 3.0 * FRAC_PI_4], 1e-12),
        "{values:?}"
    );
    assert!((s.intersections[0] - v(0.0, h, h)).norm() < 1e-12);
    assert!((s.intersections[1] - v(0.0, -h, h)).norm() < 1e-12);
    assert_eq!(s.steps.len(), 2);
    for [inner, outer] in &s.steps {
        assert_eq!(inner.omega, Vector3::x());
        assert_eq!(outer.omega, Vector3::z());
    }
}

#[test]
fn subproblem2_tangent_apart_and_infinite() {
    let (w1, w2, r) = (Vector3::z(), Vector3::x(), Vector3::zeros());
    // Tangent: u = (0.6, 0.8, 0), v = (0.6, 0, 0.8): α = 0.8, β = 0.6, γ² = 0; one solution,
    // θ₂ = π/2 (about x), θ₁ = 0.
    let s = ik::subproblem2(&w1, &w2, &r, &v(0.6, 0.8, 0.0), &v(0.6, 0.0, 0.8)).unwrap();
    assert_eq!(s.solutions.count(), Some(1), "{:?}", s.solutions);
    assert!(close(&s.solutions.values()[0], &[0.0, FRAC_PI_2], 1e-7));
    // Apart: α = β = 0.8, α² + β² > ‖u‖² = 1.
    let s = ik::subproblem2(&w1, &w2, &r, &v(0.8, 0.6, 0.0), &v(0.0, 0.6, 0.8)).unwrap();
    assert!(
        matches!(
            s.solutions,
            Solutions::NoSolution(Infeasible::CirclesApart { gamma_squared }) if (gamma_squared + 0.28).abs() < 1e-12
        ),
        "{:?}",
        s.solutions
    );
    assert!(s.intersections.is_empty());
    // Different distances from the common point.
    let s = ik::subproblem2(&w1, &w2, &r, &Vector3::y(), &v(0.0, 2.0, 0.0)).unwrap();
    assert_eq!(
        s.solutions,
        Solutions::NoSolution(Infeasible::DistancesDiffer { p: 1.0, q: 2.0 })
    );
    // p on axis 2: θ₂ is free, θ₁ = π/2 takes x̂ to ŷ.
    let s = ik::subproblem2(&w1, &w2, &r, &Vector3::x(), &Vector3::y()).unwrap();
    let Solutions::Infinite([t1, t2]) = s.solutions else {
        panic!("{:?}", s.solutions);
    };
    assert!((t1 - FRAC_PI_2).abs() < 1e-12 && t2 == 0.0);
    // Parallel axes are rejected.
    assert!(matches!(
        ik::subproblem2(&w1, &(w1 * 2.0), &r, &Vector3::x(), &Vector3::y()),
        Err(IkError::ParallelAxes { .. })
    ));
}

#[test]
fn subproblem2_off_origin_and_oblique() {
    // Axes through r = (1, 2, 3), not perpendicular (60° apart); q from known angles.
    let r = v(1.0, 2.0, 3.0);
    let w1 = v(0.0, 0.0, 1.0);
    let w2 = v(3f64.sqrt() / 2.0, 0.0, 0.5);
    let p = r + v(0.3, -0.7, 0.2);
    checks::subproblem2_round_trip(&w1, &w2, &r, &p, 0.8, -1.9).unwrap();
}

// ---- Subproblem 3 ----------------------------------------------------------------------------

#[test]
fn subproblem3_two_one_none() {
    let (w, r, p, q) = (Vector3::z(), Vector3::zeros(), Vector3::x(), Vector3::y());
    // (cos θ, sin θ, 0) is √(2 − 2 sin θ) from ŷ.
    let s = ik::subproblem3(&w, &r, &p, &q, 2f64.sqrt()).unwrap();
    assert!((s.theta0 - FRAC_PI_2).abs() < 1e-12);
    assert!((s.phi.unwrap() - FRAC_PI_2).abs() < 1e-12);
    let t = s.solutions.values();
    assert!(close(&t, &[PI, 0.0], 1e-12), "{t:?}");
    assert!((s.points[0] - v(-1.0, 0.0, 0.0)).norm() < 1e-12);
    // The farthest point, δ = 2, at θ = −π/2; the nearest, δ = 0, at θ = π/2.
    let s = ik::subproblem3(&w, &r, &p, &q, 2.0).unwrap();
    assert!(close(&s.solutions.values(), &[-FRAC_PI_2], 1e-12));
    let s = ik::subproblem3(&w, &r, &p, &q, 0.0).unwrap();
    assert!(close(&s.solutions.values(), &[FRAC_PI_2], 1e-12));
    // Too far.
    let s = ik::subproblem3(&w, &r, &p, &q, 2.5).unwrap();
    assert_eq!(
        s.solutions,
        Solutions::NoSolution(Infeasible::DistanceOutOfRange {
            delta: 2.5,
            min: 0.0,
            max: 2.0
        })
    );
}

#[test]
fn subproblem3_heights_and_axis_points() {
    let (w, r, p) = (Vector3::z(), Vector3::zeros(), Vector3::x());
    // q one unit above the plane of p's circle: distances from 1 to √5.
    let q = v(0.0, 1.0, 1.0);
    let s = ik::subproblem3(&w, &r, &p, &q, 1.0).unwrap();
    assert!((s.delta_proj_squared).abs() < 1e-15);
    assert!(close(&s.solutions.values(), &[FRAC_PI_2], 1e-12));
    assert_eq!(s.q_proj, v(0.0, 1.0, 0.0));
    let s = ik::subproblem3(&w, &r, &p, &q, 0.5).unwrap();
    assert!(matches!(
        s.solutions,
        Solutions::NoSolution(Infeasible::DistanceOutOfRange { min, .. }) if (min - 1.0).abs() < 1e-12
    ));
    // p on the axis: the distance is √5 whatever θ is.
    let s = ik::subproblem3(&w, &r, &v(0.0, 0.0, 2.0), &Vector3::y(), 5f64.sqrt()).unwrap();
    assert_eq!(s.solutions, Solutions::Infinite(0.0));
    let s = ik::subproblem3(&w, &r, &v(0.0, 0.0, 2.0), &Vector3::y(), 1.0).unwrap();
    assert_eq!(s.solutions.count(), Some(0));
    for bad in [-1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            ik::subproblem3(&w, &r, &p, &q, bad),
            Err(IkError::BadDistance(_))
        ));
    }
}

#[test]
fn subproblems_seeded_round_trips() {
    let mut rng = SplitMix64::new(72);
    for _ in 0..200 {
        let (w, r, p) = (rng.unit_vector(), rng.vector(2.0), rng.vector(2.0));
        checks::subproblem1_round_trip(&w, &r, &p, rng.uniform(-PI, PI)).unwrap();
        let w2 = rng.unit_vector();
        checks::subproblem2_round_trip(&w, &w2, &r, &p, rng.uniform(-PI, PI), rng.uniform(-PI, PI))
            .unwrap();
        let q = rng.vector(2.0);
        checks::subproblem3_round_trip(&w, &r, &p, &q, rng.uniform(-PI, PI)).unwrap();
    }
}

// ---- The elbow manipulator -------------------------------------------------------------------

#[test]
fn elbow_structure_of_the_preset() {
    let robot = presets::elbow();
    let s = ik::elbow_structure(&robot).unwrap();
    assert!((s.c0 - v(0.0, 0.0, 0.4)).norm() < 1e-12, "{}", s.c0);
    assert!((s.c5 - v(0.0, 0.9, 0.4)).norm() < 1e-12, "{}", s.c5);
    // The hand-built copy has the same screws and home pose.
    let hand = checks::elbow_by_hand();
    assert!((hand.space_screws() - robot.space_screws()).norm() < 1e-15);
    assert_eq!(hand.home(), robot.home());
}

#[test]
fn elbow_rejects_other_robots_with_the_reason() {
    let message = |r: &Robot| match ik::elbow(r, r.home()) {
        Err(IkError::NotElbow(m)) => m,
        other => panic!("expected NotElbow, got {other:?}"),
    };
    let ur5 = message(&presets::ur5());
    assert!(ur5.contains("axis 6 misses"), "{ur5}");
    assert!(message(&presets::panda()).contains("6 joints"));
    assert!(message(&presets::stanford()).contains("prismatic"));
    // Axes 1 and 2 that do not meet.
    let mut axes = axes_of(&checks::elbow_by_hand());
    axes[1].2 += v(0.0, 0.1, 0.0);
    axes[2].2 += v(0.0, 0.1, 0.0);
    let offset = Robot::from_axes("offset shoulder", &axes, *presets::elbow().home()).unwrap();
    assert!(message(&offset).contains("axes 1 and 2 do not meet"));
    // A skewed elbow axis.
    let mut axes = axes_of(&checks::elbow_by_hand());
    axes[2].1 = v(-1.0, 0.3, 0.0);
    let skew = Robot::from_axes("skewed elbow axis", &axes, *presets::elbow().home()).unwrap();
    assert!(message(&skew).contains("axis 3 is not parallel to axis 2"));
}

fn axes_of(robot: &Robot) -> Vec<(JointKind, Vector3<f64>, Vector3<f64>)> {
    robot
        .joints()
        .iter()
        .enumerate()
        .map(|(i, j)| (j.kind, se3::angular(&robot.space_screw(i)), j.point))
        .collect()
}

#[test]
fn elbow_generic_configuration_has_eight_distinct_solutions() {
    let robot = presets::elbow();
    let theta = DVector::from_vec(vec![0.3, -0.4, 0.9, 0.5, 0.7, -1.1]);
    let distinct = checks::elbow_round_trip(&robot, &theta, 1e-9).unwrap();
    assert_eq!(distinct, 8);
    let target = fk_space(&robot, &theta).unwrap();
    let result = ik::elbow(&robot, &target).unwrap();
    assert_eq!(result.solutions.len(), 8);
    assert!(result.failures.is_empty());
    // The steps say which subproblem solved which joints, in the notes' order.
    let joints: Vec<Vec<usize>> = result.solutions[0]
        .steps
        .iter()
        .map(|s| s.joints.clone())
        .collect();
    assert_eq!(joints, vec![vec![3], vec![1, 2], vec![4, 5], vec![6]]);
    assert!((result.delta - (result.wrist_target - result.structure.c0).norm()).abs() < 1e-15);
    // Two elbow angles, each used by four solutions.
    let elbows: Vec<usize> = result.solutions.iter().map(|s| s.steps[0].branch).collect();
    assert_eq!(elbows.iter().filter(|&&b| b == 0).count(), 4);
}

#[test]
fn elbow_round_trips_at_seeded_configurations() {
    let mut rng = SplitMix64::new(73);
    for robot in [presets::elbow(), checks::skewed_elbow()] {
        let mut eight = 0;
        for _ in 0..100 {
            let theta = checks::random_configuration(&mut rng, &robot);
            let distinct = checks::elbow_round_trip(&robot, &theta, 1e-9)
                .unwrap_or_else(|e| panic!("{}: {e}", robot.name()));
            eight += usize::from(distinct == 8);
        }
        if robot.name() == "Elbow manipulator" {
            assert!(
                eight >= 95,
                "only {eight} of 100 generic targets had 8 solutions"
            );
        }
    }
}

#[test]
fn elbow_home_pose_includes_zero() {
    let robot = presets::elbow();
    let result = ik::elbow(&robot, robot.home()).unwrap();
    assert!(result.solutions.iter().any(|s| checks::same_configuration(
        s.theta.as_slice(),
        &[0.0; 6],
        1e-6
    )));
    // Stretched out, the elbow is on the boundary of subproblem 3: one elbow angle.
    assert_eq!(result.solutions[0].steps[0].subproblem.number(), 3);
    let ik::SubproblemStep::Three(sp3) = &result.solutions[0].steps[0].subproblem else {
        panic!("the first step is subproblem 3");
    };
    assert_eq!(sp3.solutions.count(), Some(1));
    for s in &result.solutions {
        assert!(s.residual < 1e-9, "{}", s.residual);
    }
}

#[test]
fn elbow_unreachable_target_has_no_solution_and_says_why() {
    let robot = presets::elbow();
    let mut far = *robot.home();
    far[(0, 3)] = 3.0;
    #[cfg(not(target_arch = "wasm32"))]
    let start = std::time::Instant::now();
    let result = ik::elbow(&robot, &far).unwrap();
    #[cfg(not(target_arch = "wasm32"))]
    assert!(
        start.elapsed().as_millis() < 100,
        "took {:?}",
        start.elapsed()
    );
    assert!(result.solutions.is_empty());
    assert_eq!(result.failures.len(), 1);
    assert_eq!(result.failures[0].subproblem, 3);
    assert!(matches!(
        result.failures[0].reason,
        Infeasible::DistanceOutOfRange { .. }
    ));
    let why = result.unreachable_reason().unwrap();
    assert!(why.starts_with("subproblem 3 for joint 3"), "{why}");
    // Not a transform, or not finite: an error.
    let mut bad = *robot.home();
    bad[(0, 0)] = 2.0;
    assert!(matches!(
        ik::elbow(&robot, &bad),
        Err(IkError::NotTransform { .. })
    ));
    bad[(0, 0)] = f64::NAN;
    assert!(matches!(
        ik::elbow(&robot, &bad),
        Err(IkError::NonFinite { .. })
    ));
}

#[test]
fn skewed_elbow_records_branches_without_a_wrist_solution() {
    // Its wrist axes are not orthogonal: for some targets a branch of the shoulder cannot orient
    // the tool. The failures name the wrist subproblem.
    let robot = checks::skewed_elbow();
    let mut rng = SplitMix64::new(74);
    let mut wrist_failures = 0;
    for _ in 0..50 {
        let theta = checks::random_configuration(&mut rng, &robot);
        let target = fk_space(&robot, &theta).unwrap();
        let result = ik::elbow(&robot, &target).unwrap();
        assert!(!result.solutions.is_empty());
        wrist_failures += result
            .failures
            .iter()
            .filter(|f| f.joints == [4, 5] && f.subproblem == 2)
            .count();
    }
    assert!(
        wrist_failures > 0,
        "expected some branches without a wrist solution"
    );
}

// ---- Numerical ------------------------------------------------------------------------------

fn mr_example() -> (Matrix6xX<f64>, Matrix6xX<f64>, Matrix4<f64>, Matrix4<f64>) {
    let blist = Matrix6xX::from_column_slice(&[
        0.0, 0.0, -1.0, 2.0, 0.0, 0.0, //
        0.0, 0.0, 0.0, 0.0, 1.0, 0.0, //
        0.0, 0.0, 1.0, 0.0, 0.0, 0.1,
    ]);
    let slist = Matrix6xX::from_column_slice(&[
        0.0, 0.0, 1.0, 4.0, 0.0, 0.0, //
        0.0, 0.0, 0.0, 0.0, 1.0, 0.0, //
        0.0, 0.0, -1.0, -6.0, 0.0, -0.1,
    ]);
    #[rustfmt::skip]
    let m = Matrix4::new(
        -1.0, 0.0, 0.0, 0.0,
        0.0, 1.0, 0.0, 6.0,
        0.0, 0.0, -1.0, 2.0,
        0.0, 0.0, 0.0, 1.0,
    );
    #[rustfmt::skip]
    let t = Matrix4::new(
        0.0, 1.0, 0.0, -5.0,
        1.0, 0.0, 0.0, 4.0,
        0.0, 0.0, -1.0, 1.6858,
        0.0, 0.0, 0.0, 1.0,
    );
    (blist, slist, m, t)
}

#[test]
fn mr_ikin_body_and_space_examples() {
    // The Modern Robotics library's IKinBody and IKinSpace docstring examples.
    let (blist, slist, m, t) = mr_example();
    let theta0 = DVector::from_vec(vec![1.5, 2.5, 3.0]);
    let (theta, ok) = mr::ikin_body(&blist, &m, &t, &theta0, 0.01, 0.001);
    assert!(ok);
    assert!(
        close(
            theta.as_slice(),
            &[1.570_738_19, 2.999_667, 3.141_539_13],
            1e-6
        ),
        "{theta}"
    );
    let (theta, ok) = mr::ikin_space(&slist, &m, &t, &theta0, 0.01, 0.001);
    assert!(ok);
    assert!(
        close(
            theta.as_slice(),
            &[1.570_737_83, 2.999_663_84, 3.141_534_2],
            1e-6
        ),
        "{theta}"
    );
    // Never a panic: a θ₀ of the wrong length, NaN, a non-transform.
    let (back, ok) = mr::ikin_body(&blist, &m, &t, &DVector::from_vec(vec![1.0]), 0.01, 0.001);
    assert!(!ok && back.len() == 1);
    let (_, ok) = mr::ikin_space(&slist, &m, &(t * f64::NAN), &theta0, 0.01, 0.001);
    assert!(!ok);
    let (_, ok) = mr::ikin_body(&blist, &(m * 2.0), &t, &theta0, 0.01, 0.001);
    assert!(!ok);
}

#[test]
fn mr_ikin_stops_after_twenty_iterations() {
    // A target 100 m away from a 3-joint arm: never converges, and the book's loop stops at 20.
    let (blist, _, m, mut t) = mr_example();
    t[(0, 3)] = 100.0;
    let theta0 = DVector::from_vec(vec![1.5, 2.5, 3.0]);
    let (_, ok) = mr::ikin_body(&blist, &m, &t, &theta0, 0.01, 0.001);
    assert!(!ok);
    let options = IkOptions {
        eomg: 0.01,
        ev: 0.001,
        max_iterations: 20,
        rcond: 1e-15,
        stall_step: 0.0,
        frame: ErrorFrame::Body,
    };
    let run = ik::newton_raphson_screws(&blist, &m, &t, &theta0, &options).unwrap();
    assert_eq!(run.stop, StopReason::MaxIterations);
    assert_eq!(run.iterations(), 20);
    assert_eq!(run.iterates.len(), 21);
}

fn planar_2r_spatial() -> Robot {
    let mut m = Matrix4::identity();
    m[(0, 3)] = 2.0;
    Robot::from_axes(
        "2R",
        &[
            (JointKind::Revolute, Vector3::z(), Vector3::zeros()),
            (JointKind::Revolute, Vector3::z(), Vector3::x()),
        ],
        m,
    )
    .expect("a valid 2R arm")
}

#[test]
fn modern_robotics_example_6_1() {
    // The book's Example 6.1: a 2R arm with unit links, T_sd with the rounded entries 0.366, 1.366,
    // 0.866, θ⁰ = (0, 30°), ε_ω = 0.001, ε_v = 10⁻⁴; the solution is θ = (30°, 90°).
    let robot = planar_2r_spatial();
    #[rustfmt::skip]
    let t_sd = Matrix4::new(
        -0.5, -0.866, 0.0, 0.366,
        0.866, -0.5, 0.0, 1.366,
        0.0, 0.0, 1.0, 0.0,
        0.0, 0.0, 0.0, 1.0,
    );
    let options = IkOptions {
        eomg: 0.001,
        ev: 1e-4,
        ..IkOptions::default()
    };
    let start = DVector::from_vec(vec![0.0, FRAC_PI_6]);
    let run = ik::newton_raphson(&robot, &t_sd, &start, &options).unwrap();
    assert!(run.converged, "{:?}", run.stop);
    assert!(run.iterations() <= 5, "{} iterations", run.iterations());
    assert!(
        close(run.theta.as_slice(), &[FRAC_PI_6, FRAC_PI_2], 1e-3),
        "{}",
        run.theta
    );
    // The first iterate is the start; its error twist is the body twist of T_sb(θ⁰)⁻¹ T_sd.
    assert_eq!(run.iterates[0].theta, start);
    let t0 = fk_space(&robot, &start).unwrap();
    let vb = ik::body_error_twist(&t0, &se3::project(&t_sd));
    assert!((run.iterates[0].error_twist - vb).norm() < 1e-12);
}

#[test]
fn ur5_newton_raphson_and_dls_round_trip() {
    let robot = presets::ur5();
    let mut rng = SplitMix64::new(75);
    for _ in 0..30 {
        let theta = checks::random_configuration(&mut rng, &robot);
        let offset = DVector::from_iterator(6, (0..6).map(|_| rng.uniform(-0.1, 0.1)));
        checks::numerical_round_trip(&robot, &theta, &offset).unwrap();
    }
}

#[test]
fn ur5_unreachable_target_stops_within_the_bound() {
    let robot = presets::ur5();
    let mut far = *robot.home();
    far[(0, 3)] = 5.0;
    for frame in [ErrorFrame::Body, ErrorFrame::Space] {
        let options = IkOptions {
            frame,
            max_iterations: 50,
            ..IkOptions::default()
        };
        let start = DVector::from_element(6, 0.3);
        let nr = ik::newton_raphson(&robot, &far, &start, &options).unwrap();
        assert!(!nr.converged && nr.iterations() <= 50, "{:?}", nr.stop);
        assert!(
            nr.iterates
                .iter()
                .all(|i| i.theta.iter().all(|x| x.is_finite()))
        );
        let dls = ik::damped_least_squares(&robot, &far, &start, &options, &DlsOptions::default())
            .unwrap();
        assert!(!dls.converged && dls.iterations() <= 50, "{:?}", dls.stop);
        assert!(robot.within_limits(&dls.theta));
    }
}

#[test]
fn dls_respects_limits_and_step_length() {
    let robot = presets::ur5();
    let target = fk_space(
        &robot,
        &DVector::from_vec(vec![0.5, -0.5, 1.0, 0.2, -0.3, 0.4]),
    )
    .unwrap();
    let dls = DlsOptions {
        damping: 0.05,
        max_step: Some(0.1),
        clamp_to_limits: true,
    };
    let run = ik::damped_least_squares(
        &robot,
        &target,
        &robot.zero(),
        &IkOptions {
            max_iterations: 1000,
            ..IkOptions::default()
        },
        &dls,
    )
    .unwrap();
    assert!(run.converged, "{:?} after {}", run.stop, run.iterations());
    for it in &run.iterates {
        assert!(it.step.norm() <= 0.1 + 1e-12);
        assert!(robot.within_limits(&it.theta));
    }
    // Bad options are errors.
    for bad in [0.0, -1.0, f64::NAN] {
        let e = ik::damped_least_squares(
            &robot,
            &target,
            &robot.zero(),
            &IkOptions::default(),
            &DlsOptions {
                damping: bad,
                ..dls
            },
        );
        assert!(matches!(e, Err(IkError::BadOption(_))));
    }
}

#[test]
fn bad_numerical_input_is_an_error() {
    let robot = presets::ur5();
    let target = *robot.home();
    let opts = IkOptions::default();
    let nan = DVector::from_element(6, f64::NAN);
    assert!(matches!(
        ik::newton_raphson(&robot, &target, &nan, &opts),
        Err(IkError::Robot(_))
    ));
    assert!(matches!(
        ik::newton_raphson(&robot, &target, &DVector::zeros(5), &opts),
        Err(IkError::Robot(_))
    ));
    assert!(matches!(
        ik::newton_raphson(&robot, &(target * f64::NAN), &robot.zero(), &opts),
        Err(IkError::NonFinite { .. })
    ));
    assert!(matches!(
        ik::newton_raphson(
            &robot,
            &target,
            &robot.zero(),
            &IkOptions {
                max_iterations: ik::MAX_IK_ITERATIONS + 1,
                ..opts
            }
        ),
        Err(IkError::BadOption(_))
    ));
    assert!(matches!(
        ik::newton_raphson(
            &robot,
            &target,
            &robot.zero(),
            &IkOptions { eomg: -1.0, ..opts }
        ),
        Err(IkError::BadOption(_))
    ));
}

#[test]
fn newton_raphson_at_a_singularity_stalls_instead_of_nan() {
    // The 2R arm stretched out (θ₂ = 0) asked to move along its own length: J_b⁺ V_b = 0.
    let robot = planar_2r_spatial();
    let mut target = *robot.home();
    target[(0, 3)] = 2.5;
    let run = ik::newton_raphson(&robot, &target, &robot.zero(), &IkOptions::default()).unwrap();
    assert_eq!(run.stop, StopReason::Stalled);
    assert!(!run.converged);
    assert!(
        run.iterates
            .iter()
            .all(|i| i.step.iter().all(|x| x.is_finite()))
    );
}

#[test]
fn pseudo_inverse_of_rank_deficient_jacobians() {
    // The UR5 at home is singular (joints 2–4 parallel and the wrist aligned).
    let robot = presets::ur5();
    let j = jacobian_space(&robot, &robot.zero()).unwrap();
    let j = DMatrix::from_column_slice(6, 6, j.as_slice());
    let p = ik::pseudo_inverse(&j, 1e-10).unwrap();
    assert!(p.iter().all(|x| x.is_finite()));
    // The Moore–Penrose conditions J J⁺ J = J and J⁺ J J⁺ = J⁺.
    assert!((&j * &p * &j - &j).norm() < 1e-9);
    assert!((&p * &j * &p - &p).norm() < 1e-9);
    assert_eq!(
        ik::pseudo_inverse(&DMatrix::zeros(6, 7), 1e-10).unwrap(),
        DMatrix::zeros(7, 6)
    );
    assert!(ik::pseudo_inverse(&DMatrix::from_element(2, 2, f64::NAN), 1e-10).is_err());
    assert!(ik::pseudo_inverse(&j, -1.0).is_err());
}

#[test]
fn restarts_are_deterministic_and_reach_ur5_targets() {
    let robot = presets::ur5();
    let mut rng = SplitMix64::new(76);
    let mut reached = 0;
    for k in 0..20 {
        let theta = checks::random_configuration(&mut rng, &robot);
        reached += usize::from(checks::restarts_reach(&robot, &theta, k).unwrap());
    }
    assert!(reached >= 19, "only {reached} of 20");
    // The same seed gives the same attempts.
    let target = fk_space(
        &robot,
        &DVector::from_vec(vec![1.0, -1.2, 0.8, 0.3, 2.0, -0.7]),
    )
    .unwrap();
    let solve = || {
        ik::solve_with_restarts(
            &robot,
            &target,
            &DVector::from_element(6, 3.0),
            &IkOptions {
                max_iterations: 5,
                ..IkOptions::default()
            },
            &IkMethod::NewtonRaphson,
            &RestartOptions {
                restarts: 4,
                seed: 9,
                within_limits: true,
            },
        )
        .unwrap()
    };
    assert_eq!(solve(), solve());
    // An unreachable target: every attempt fails, the best one is returned.
    let mut far = target;
    far[(2, 3)] = 9.0;
    let result = ik::solve_with_restarts(
        &robot,
        &far,
        &robot.zero(),
        &IkOptions {
            max_iterations: 30,
            ..IkOptions::default()
        },
        &IkMethod::DampedLeastSquares(DlsOptions::default()),
        &RestartOptions {
            restarts: 5,
            seed: 1,
            within_limits: true,
        },
    )
    .unwrap();
    assert!(result.solution.is_none());
    assert_eq!(result.attempts.len(), 6);
    assert!(
        result
            .attempts
            .iter()
            .all(|a| !a.accepted && a.iterations <= 30)
    );
}

/// The success rate of the restarts solver (20 restarts, limits respected) on seeded random
/// reachable targets (forward kinematics of random configurations within the slider ranges):
/// Newton–Raphson on 100 UR5 targets and damped least squares on 40 targets of the 7-DOF Panda (whose
/// limits Newton–Raphson ignores, so more of its solutions are rejected; 40 keeps the debug build's
/// run short). Printed with `--nocapture`.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn restarts_success_rates() {
    let cases = [
        (presets::ur5(), IkMethod::NewtonRaphson, 100, 100),
        (
            presets::panda(),
            IkMethod::DampedLeastSquares(DlsOptions::default()),
            300,
            40,
        ),
    ];
    for (robot, method, max_iterations, targets) in cases {
        let mut rng = SplitMix64::new(77);
        let (mut reached, mut attempts) = (0, 0);
        for k in 0..targets {
            let theta = checks::random_configuration(&mut rng, &robot);
            let target = fk_space(&robot, &theta).unwrap();
            let result = ik::solve_with_restarts(
                &robot,
                &target,
                &robot.zero(),
                &IkOptions {
                    max_iterations,
                    ..IkOptions::default()
                },
                &method,
                &RestartOptions {
                    restarts: 20,
                    seed: k,
                    within_limits: true,
                },
            )
            .unwrap();
            attempts += result.attempts.len();
            if let Some(t) = result.solution {
                let err = (fk_space(&robot, &t).unwrap() - target).norm();
                assert!(err < 1e-5, "accepted solution off by {err}");
                assert!(robot.within_limits(&t));
                reached += 1;
            }
        }
        eprintln!(
            "{} ({method:?}): {reached}/{targets} targets reached in {attempts} attempts",
            robot.name()
        );
        assert!(
            reached * 100 >= targets * 97,
            "{}: only {reached}/{targets}",
            robot.name()
        );
    }
}
