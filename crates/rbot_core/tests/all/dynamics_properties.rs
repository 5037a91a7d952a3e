//! Property tests (proptest, native only) of the dynamics identities on random chains drawn from a
//! proptest-chosen seed: `M(θ)` symmetric positive definite, the mass matrix by CRBA = `Σ JᵀGJ` =
//! RNEA columns, `RNEA(FD(τ)) = τ`, ABA = Cholesky, `K = ½ θ̇ᵀMθ̇`, the power balance, `∂M/∂θ`
//! against finite differences, `C θ̇ = c` with `Ṁ − 2C` skew, and `g = ∂V/∂θ`. The
//! same checks run in the browser on fixed seeds (`sampled_dynamics.rs`).

#![cfg(not(target_arch = "wasm32"))]

use crate::common;

use common::SplitMix64;
use common::dynamics as checks;
use proptest::prelude::*;

fn run(
    seed: u64,
    check: impl Fn(&rbot_core::dynamics::Chain, &checks::State) -> Result<(), String>,
) -> Result<(), TestCaseError> {
    let mut rng = SplitMix64::new(seed);
    let (chain, kinds) = rng.chain();
    let state = checks::state(&mut rng, &chain);
    check(&chain, &state)
        .map_err(|e| TestCaseError::fail(format!("seed {seed}, {kinds} chain: {e}")))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn mass_matrix_is_symmetric_positive_definite(seed in any::<u64>()) {
        run(seed, |c, s| checks::mass_matrix_is_symmetric_positive_definite(c, &s.0))?;
    }

    #[test]
    fn mass_matrix_three_ways(seed in any::<u64>()) {
        run(seed, |c, s| checks::mass_matrix_three_ways(c, &s.0))?;
    }

    #[test]
    fn inverse_dynamics_inverts_forward_dynamics(seed in any::<u64>()) {
        run(seed, checks::inverse_dynamics_inverts_forward_dynamics)?;
    }

    #[test]
    fn aba_matches_cholesky(seed in any::<u64>()) {
        run(seed, checks::aba_matches_cholesky)?;
    }

    #[test]
    fn power_balance_holds(seed in any::<u64>()) {
        run(seed, checks::power_balance_holds)?;
    }

    #[test]
    fn christoffel_symbols_come_from_the_true_derivative_of_m(seed in any::<u64>()) {
        run(seed, |c, s| checks::mass_matrix_derivatives_match_finite_differences(c, &s.0))?;
    }

    #[test]
    fn mdot_minus_2c_is_skew_symmetric(seed in any::<u64>()) {
        run(seed, checks::coriolis_matrix_is_consistent)?;
    }

    #[test]
    fn gravity_is_the_gradient_of_the_potential(seed in any::<u64>()) {
        run(seed, checks::gravity_is_the_gradient_of_the_potential)?;
    }
}
