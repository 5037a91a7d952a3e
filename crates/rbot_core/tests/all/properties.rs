//! Property tests (proptest, native only) of the planar kinematics and manipulability identities.
//! The same checks run in the browser on seeded samples (`sampled_properties.rs`).

#![allow(
    clippy::float_cmp,
    reason = "exact zeros and infinities at singularities are the contract under test"
)]
#![cfg(not(target_arch = "wasm32"))]

use crate::common;

use proptest::prelude::*;

fn arm() -> impl Strategy<Value = (Vec<f64>, Vec<f64>)> {
    (1usize..=6).prop_flat_map(|n| {
        (
            prop::collection::vec(0.1f64..3.0, n),
            prop::collection::vec(-std::f64::consts::TAU..std::f64::consts::TAU, n),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn jacobian_matches_finite_differences((lengths, q) in arm()) {
        common::jacobian_matches_finite_differences(&lengths, &q).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn jacobian_columns_are_lever_arms((lengths, q) in arm()) {
        common::jacobian_columns_are_perpendicular_lever_arms(&lengths, &q).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn ellipse_axes_are_singular_values((lengths, q) in arm()) {
        common::ellipse_axes_are_singular_values(&lengths, &q).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn yoshikawa_is_sqrt_det_and_cauchy_binet((lengths, q) in arm()) {
        common::yoshikawa_matches_determinant_and_cauchy_binet(&lengths, &q).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn measures_are_consistent((lengths, q) in arm()) {
        common::measures_are_consistent_and_base_invariant(&lengths, &q).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn stretched_and_folded_poses_are_exactly_singular(
        lengths in prop::collection::vec(0.1f64..3.0, 1..=6),
        theta1 in -std::f64::consts::TAU..std::f64::consts::TAU,
        folds in prop::collection::vec(any::<bool>(), 5),
    ) {
        common::collinear_poses_are_exactly_singular(&lengths, theta1, &folds).map_err(TestCaseError::fail)?;
    }
}
