//! Property tests (proptest, native only) of the inverse kinematics: the 2R solutions reach their
//! target, the Paden–Kahan subproblems' solutions satisfy their equations, the elbow manipulator's
//! solutions round-trip, and no input — degenerate geometry, non-finite numbers, unreachable poses —
//! makes a solver panic or run unbounded. The same checks run in the browser on seeded samples
//! (`sampled_ik.rs`).

#![cfg(not(target_arch = "wasm32"))]

use crate::common;

use std::f64::consts::PI;

use common::ik;
use nalgebra::{DVector, Matrix4, Vector3};
use proptest::prelude::*;
use rbot_core::ik as solver;
use rbot_core::robot::presets;
use rbot_core::{se3, so3};

fn unit_vector() -> impl Strategy<Value = Vector3<f64>> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
        .prop_map(|(x, y, z)| Vector3::new(x, y, z))
        .prop_filter("not too short", |v| v.norm() > 0.1)
        .prop_map(|v| v.normalize())
}

fn vector(scale: f64) -> impl Strategy<Value = Vector3<f64>> {
    (-scale..scale, -scale..scale, -scale..scale).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

fn angle() -> impl Strategy<Value = f64> {
    -PI..PI
}

fn angles6() -> impl Strategy<Value = DVector<f64>> {
    prop::collection::vec(-PI..PI, 6).prop_map(DVector::from_vec)
}

/// Any number, including the awkward ones.
fn any_number() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -3.0f64..3.0,
        1 => Just(0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(-1e-300),
        1 => Just(1e300),
    ]
}

fn any_vector() -> impl Strategy<Value = Vector3<f64>> {
    (any_number(), any_number(), any_number()).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn planar_2r_solutions_reach_the_target(l1 in 0.05f64..3.0, l2 in 0.05f64..3.0, t1 in angle(), t2 in angle()) {
        ik::planar_2r_round_trip(l1, l2, t1, t2).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn planar_2r_never_panics(l1 in any_number(), l2 in any_number(), x in any_number(), y in any_number()) {
        let result = solver::planar_2r(l1, l2, x, y);
        for s in result.solutions() {
            prop_assert!(s.iter().all(|a| a.is_finite()));
        }
        let _ = solver::planar_2r_beta(l1, l2, x, y);
    }

    #[test]
    fn subproblem1_satisfies_its_equation(w in unit_vector(), r in vector(3.0), p in vector(3.0), theta in angle()) {
        ik::subproblem1_round_trip(&w, &r, &p, theta).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn subproblem2_satisfies_its_equation(w1 in unit_vector(), w2 in unit_vector(), r in vector(3.0),
                                          p in vector(3.0), t1 in angle(), t2 in angle()) {
        ik::subproblem2_round_trip(&w1, &w2, &r, &p, t1, t2).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn subproblem3_satisfies_its_equation(w in unit_vector(), r in vector(3.0), p in vector(3.0),
                                          q in vector(3.0), theta in angle()) {
        ik::subproblem3_round_trip(&w, &r, &p, &q, theta).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn subproblems_never_panic_and_their_solutions_hold(w1 in any_vector(), w2 in any_vector(), r in any_vector(),
                                                        p in any_vector(), q in any_vector(), delta in any_number()) {
        // The scale of the problem (coordinates up to 10³⁰⁰): errors are judged relative to it, and
        // in coordinates relative to the axis point r, as the subproblems are posed (adding r back
        // to a rotated offset would round away offsets far below |r|·ε, which is the check's
        // error, not the solver's).
        let scale = 1.0 + (p - r).amax().max((q - r).amax()).max(delta.abs());
        let origin = Vector3::zeros();
        let (u, v) = (p - r, q - r);
        if let Ok(s) = solver::subproblem1(&w1, &r, &p, &q) {
            for t in s.solutions.values() {
                prop_assert!(t.is_finite());
                if let solver::Solutions::Finite(_) = s.solutions {
                    let reached = ik::rotate(&s.omega, &origin, &u, t);
                    prop_assert!(ik::distance(&reached, &v) < 1e-6 * scale);
                }
            }
        }
        if let Ok(s) = solver::subproblem2(&w1, &w2, &r, &p, &q) {
            for [t1, t2] in s.solutions.values() {
                prop_assert!(t1.is_finite() && t2.is_finite());
                let reached = ik::rotate(&s.omega1, &origin, &ik::rotate(&s.omega2, &origin, &u, t2), t1);
                prop_assert!(ik::distance(&reached, &v) < 1e-6 * scale);
            }
        }
        if let Ok(s) = solver::subproblem3(&w1, &r, &p, &q, delta) {
            for t in s.solutions.values() {
                prop_assert!(t.is_finite());
                let d = ik::distance(&ik::rotate(&s.omega, &origin, &u, t), &v);
                prop_assert!((d - delta).abs() < 1e-6 * scale, "distance {} for δ = {}", d, delta);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn elbow_solutions_round_trip(theta in angles6()) {
        ik::elbow_round_trip(&presets::elbow(), &theta, 1e-8).map_err(TestCaseError::fail)?;
        ik::elbow_round_trip(&ik::skewed_elbow(), &theta, 1e-8).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn elbow_on_any_pose_never_panics(axis in unit_vector(), angle in 0.0f64..PI, p in vector(2.0)) {
        // Reachable or not: every solution returned reaches the pose, and an empty result says why.
        let robot = presets::elbow();
        let target = se3::from_parts(&so3::exp(&(axis * angle)), &p);
        let result = solver::elbow(&robot, &target).map_err(|e| TestCaseError::fail(e.to_string()))?;
        for s in &result.solutions {
            prop_assert!(s.residual < 1e-8, "residual {}", s.residual);
        }
        prop_assert_eq!(result.solutions.is_empty(), result.unreachable_reason().is_some());
    }

    #[test]
    fn numerical_ik_is_bounded_on_any_pose(axis in unit_vector(), angle in 0.0f64..PI, p in vector(3.0),
                                           start in angles6()) {
        let robot = presets::ur5();
        let target: Matrix4<f64> = se3::from_parts(&so3::exp(&(axis * angle)), &p);
        let options = solver::IkOptions { max_iterations: 40, ..solver::IkOptions::default() };
        let nr = solver::newton_raphson(&robot, &target, &start, &options).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert!(nr.iterations() <= 40);
        prop_assert!(nr.iterates.iter().all(|i| i.theta.iter().all(|x| x.is_finite())));
        let dls = solver::damped_least_squares(&robot, &target, &start, &options, &solver::DlsOptions::default())
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert!(dls.iterations() <= 40);
        prop_assert!(robot.within_limits(&dls.theta));
    }
}

/// The case proptest found on 2026-12-18 (`r`, `p`, `q` near 10³⁰⁰ in x, offsets of about 2.5): the
/// solver is right in coordinates relative to `r`; checking in absolute coordinates rounded the
/// rotated offset's x away and reported a distance of 0.37 for δ = 1.36.
#[test]
fn subproblem3_far_from_the_origin_is_judged_relative_to_r() {
    let w = Vector3::new(0.0, 0.0, -0.751_115_598_846_529_2);
    let r = Vector3::new(1e300, -2.517_181_358_693_674_7, -1e-300);
    let p = Vector3::new(1e300, 0.0, -1e-300);
    let q = Vector3::new(1e300, -1e-300, 0.0);
    let delta = 1.361_516_029_268_479_6;
    let s = solver::subproblem3(&w, &r, &p, &q, delta).expect("valid input");
    let solutions: Vec<f64> = s.solutions.values();
    assert_eq!(solutions.len(), 2, "two solutions: {solutions:?}");
    for t in solutions {
        let d = ik::distance(
            &ik::rotate(&s.omega, &Vector3::zeros(), &(p - r), t),
            &(q - r),
        );
        assert!((d - delta).abs() < 1e-9, "distance {d} for δ = {delta}");
    }
}
