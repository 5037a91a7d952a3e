//! The property checks of `common` on seeded random arms: runs natively and, through
//! `wasm-pack test --headless --chrome`, in a real browser (where proptest is not used).

#![allow(
    clippy::float_cmp,
    reason = "exact zeros and infinities at singularities are the contract under test"
)]

use crate::common;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use common::SplitMix64;

const SAMPLES: usize = 500;

fn for_random_arms(seed: u64, check: impl Fn(&[f64], &[f64]) -> Result<(), String>) {
    common::for_samples(seed, SAMPLES, |rng| {
        let (lengths, q) = rng.arm();
        check(&lengths, &q)
    });
}

#[test]
fn jacobian_matches_finite_differences() {
    for_random_arms(1, common::jacobian_matches_finite_differences);
}

#[test]
fn jacobian_columns_are_lever_arms() {
    for_random_arms(2, common::jacobian_columns_are_perpendicular_lever_arms);
}

#[test]
fn ellipse_axes_are_singular_values() {
    for_random_arms(3, common::ellipse_axes_are_singular_values);
}

#[test]
fn yoshikawa_is_sqrt_det_and_cauchy_binet() {
    for_random_arms(4, common::yoshikawa_matches_determinant_and_cauchy_binet);
}

#[test]
fn measures_are_consistent() {
    for_random_arms(5, common::measures_are_consistent_and_base_invariant);
}

#[test]
fn stretched_and_folded_poses_are_exactly_singular() {
    let mut rng = SplitMix64::new(6);
    for k in 0..SAMPLES {
        let (lengths, q) = rng.arm();
        let folds: Vec<bool> = (0..5).map(|_| rng.next_u64() & 1 == 1).collect();
        if let Err(e) = common::collinear_poses_are_exactly_singular(&lengths, q[0], &folds) {
            panic!("sample {k}: {e}");
        }
    }
}
