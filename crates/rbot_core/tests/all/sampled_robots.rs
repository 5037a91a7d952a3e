//! The serial-chain checks of `common::robots` on seeded samples (random presets at random
//! configurations): runs natively and, through `wasm-pack test --headless --chrome`, in a real
//! browser (where proptest is not used).

use crate::common;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use common::SplitMix64;
use common::robots;
use nalgebra::DVector;
use rbot_core::robot::Robot;

const SAMPLES: usize = 300;

fn for_samples(seed: u64, check: impl Fn(&Robot, &DVector<f64>) -> Result<(), String>) {
    common::for_samples(seed, SAMPLES, |rng| {
        let preset = rng.preset();
        let robot = preset.robot();
        let theta = rng.configuration(&robot);
        check(&robot, &theta).map_err(|e| format!("{}: {e}", preset.id()))
    });
}

#[test]
fn fk_is_a_rigid_transform() {
    for_samples(201, robots::fk_is_rigid);
}

#[test]
fn fk_space_equals_the_independent_product() {
    for_samples(202, robots::fk_matches_independent_product);
}

#[test]
fn fk_body_equals_fk_space() {
    for_samples(203, robots::fk_body_equals_fk_space);
}

#[test]
fn space_jacobian_matches_finite_differences() {
    for_samples(204, robots::space_jacobian_matches_finite_differences);
}

#[test]
fn body_jacobian_matches_finite_differences() {
    for_samples(205, robots::body_jacobian_matches_finite_differences);
}

#[test]
fn space_jacobian_is_the_adjoint_of_the_body_jacobian() {
    for_samples(206, robots::space_jacobian_is_adjoint_of_body);
}

#[test]
fn preset_urdfs_read_back_as_the_presets() {
    let mut rng = SplitMix64::new(207);
    for preset in rbot_core::robot::presets::Preset::ALL {
        if let Err(e) = robots::urdf_matches_preset(preset, &mut rng, 20) {
            panic!("{e}");
        }
    }
}
