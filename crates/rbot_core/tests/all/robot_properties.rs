//! Property tests (proptest, native only) of the serial-chain kinematics on random presets at random
//! configurations: the tool pose is a rigid transform (`RᵀR = I`, `det R = 1`), `fk_space` equals an
//! independent product of joint motions and `fk_body`, both Jacobians equal central finite
//! differences of the forward kinematics, and `Jˢ = Ad_T Jᵇ`. The same checks run in the browser on
//! seeded samples (`sampled_robots.rs`).

#![cfg(not(target_arch = "wasm32"))]

use crate::common;

use common::robots;
use nalgebra::DVector;
use proptest::prelude::*;
use rbot_core::robot::Robot;
use rbot_core::robot::presets::Preset;

/// A random preset and a configuration uniform in its joints' slider ranges.
fn robot_and_configuration() -> impl Strategy<Value = (Robot, DVector<f64>)> {
    (
        0..Preset::ALL.len(),
        proptest::collection::vec(0.0f64..1.0, 7),
    )
        .prop_map(|(k, units)| {
            let robot = Preset::ALL[k].robot();
            let theta = robots::configuration_from_units(&robot, &units);
            (robot, theta)
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn fk_rotation_is_orthonormal_with_det_one((robot, theta) in robot_and_configuration()) {
        robots::fk_is_rigid(&robot, &theta).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn fk_space_equals_fk_body_and_the_independent_product(
        (robot, theta) in robot_and_configuration()
    ) {
        robots::fk_body_equals_fk_space(&robot, &theta).map_err(TestCaseError::fail)?;
        robots::fk_matches_independent_product(&robot, &theta).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn jacobians_match_finite_differences((robot, theta) in robot_and_configuration()) {
        robots::space_jacobian_matches_finite_differences(&robot, &theta)
            .map_err(TestCaseError::fail)?;
        robots::body_jacobian_matches_finite_differences(&robot, &theta)
            .map_err(TestCaseError::fail)?;
    }

    #[test]
    fn space_jacobian_is_the_adjoint_of_the_body_jacobian(
        (robot, theta) in robot_and_configuration()
    ) {
        robots::space_jacobian_is_adjoint_of_body(&robot, &theta).map_err(TestCaseError::fail)?;
    }
}
