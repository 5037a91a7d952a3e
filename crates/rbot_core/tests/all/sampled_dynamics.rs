//! The dynamics checks of `common::dynamics` on seeded random chains (1–7 revolute or prismatic
//! joints, links with off-frame centres of mass; and chains with helical joints and inertias that
//! are no rigid body's): runs natively and, through
//! `wasm-pack test --headless --chrome`, in a real browser (where proptest is not used).

use crate::common;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use common::SplitMix64;
use common::dynamics::{self as checks, State};
use rbot_core::dynamics::Chain;

const SAMPLES: usize = 200;

fn for_samples(seed: u64, check: impl Fn(&Chain, &State) -> Result<(), String>) {
    common::for_samples(seed, SAMPLES, |rng: &mut SplitMix64| {
        let (chain, kinds) = rng.chain();
        let state = checks::state(rng, &chain);
        check(&chain, &state).map_err(|e| format!("{kinds} chain: {e}"))
    });
}

/// The checks that hold for any symmetric positive-definite link inertia and any screw, on
/// [`SplitMix64::general_chain`]s: the algorithms' paths for helical joints and for inertias that
/// are no rigid body's (the book's functions accept any `Gᵢ`).
#[test]
fn general_inertias_and_helical_joints_give_the_same_dynamics_every_way() {
    common::for_samples(311, SAMPLES, |rng: &mut SplitMix64| {
        let (chain, kinds) = rng.general_chain();
        let state = checks::state(rng, &chain);
        checks::mass_matrix_is_symmetric_positive_definite(&chain, &state.0)
            .and_then(|()| checks::mass_matrix_three_ways(&chain, &state.0))
            .and_then(|()| checks::inverse_dynamics_inverts_forward_dynamics(&chain, &state))
            .and_then(|()| checks::aba_matches_cholesky(&chain, &state))
            .and_then(|()| checks::kinetic_energy_is_the_mass_matrix_form(&chain, &state))
            .map_err(|e| format!("{kinds} chain with general inertias: {e}"))
    });
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    for_samples(301, |c, s| {
        checks::mass_matrix_is_symmetric_positive_definite(c, &s.0)
    });
}

#[test]
fn mass_matrix_by_crba_by_jacobians_and_by_rnea_agree() {
    for_samples(302, |c, s| checks::mass_matrix_three_ways(c, &s.0));
}

#[test]
fn inverse_dynamics_inverts_forward_dynamics() {
    for_samples(303, checks::inverse_dynamics_inverts_forward_dynamics);
}

#[test]
fn articulated_body_algorithm_matches_cholesky() {
    for_samples(304, checks::aba_matches_cholesky);
}

#[test]
fn kinetic_energy_is_half_qdot_m_qdot() {
    for_samples(305, checks::kinetic_energy_is_the_mass_matrix_form);
}

#[test]
fn kinetic_energy_changes_by_the_power_of_the_forces() {
    for_samples(306, checks::power_balance_holds);
}

#[test]
fn mass_matrix_derivatives_match_finite_differences() {
    for_samples(307, |c, s| {
        checks::mass_matrix_derivatives_match_finite_differences(c, &s.0)
    });
}

#[test]
fn coriolis_matrix_gives_c_and_mdot_minus_2c_is_skew() {
    for_samples(308, checks::coriolis_matrix_is_consistent);
}

#[test]
fn gravity_torques_are_the_gradient_of_the_potential_energy() {
    for_samples(309, checks::gravity_is_the_gradient_of_the_potential);
}
