//! Known values derived by hand (derivations in the comments), run natively and in the browser.

#![allow(
    clippy::float_cmp,
    reason = "exact zeros and infinities at singularities are the contract under test"
)]

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use approx::assert_relative_eq;
use nalgebra::DMatrix;
use rbot_core::kinematics::{planar_fk, planar_jacobian};
use rbot_core::manipulability::{analyze, planar_sweep, yoshikawa};

fn deg(d: f64) -> f64 {
    d.to_radians()
}

/// 2R: w = √det(JJᵀ) = |det J| = l₁ l₂ |sin θ₂| (expand the 2 × 2 determinant), whatever θ₁.
#[test]
fn two_link_measure_is_l1_l2_sin_theta2() {
    for &(l1, l2, t1, t2, w) in &[
        (1.0, 1.0, 0.0, 90.0, 1.0),
        (1.0, 1.0, 123.0, 90.0, 1.0),
        (2.0, 0.5, -40.0, 30.0, 0.5),
        (1.5, 1.0, 10.0, -150.0, 0.75),
    ] {
        let measured = yoshikawa(&planar_jacobian(&[l1, l2], &[deg(t1), deg(t2)]));
        assert_relative_eq!(measured, w, epsilon = 1e-12);
    }
}

/// 2R, l₁ = l₂ = 1, θ = (0, 90°): J = [[−1, −1], [1, 0]], J Jᵀ = [[2, −1], [−1, 1]] with eigenvalues
/// (3 ± √5)/2, so σ₁ = (1 + √5)/2 (the golden ratio ϕ), σ₂ = 1/ϕ, κ = ϕ², isotropy 1/ϕ².
#[test]
fn two_link_singular_values_are_the_golden_ratio() {
    let m = analyze(&planar_jacobian(&[1.0, 1.0], &[0.0, deg(90.0)])).unwrap();
    let phi = 0.5 * (1.0 + 5f64.sqrt());
    assert_relative_eq!(m.singular_values[0], phi, epsilon = 1e-12);
    assert_relative_eq!(m.singular_values[1], 1.0 / phi, epsilon = 1e-12);
    assert_relative_eq!(m.condition_number, phi * phi, epsilon = 1e-12);
    assert_relative_eq!(m.isotropy, 1.0 / (phi * phi), epsilon = 1e-12);
    // The force ellipse is the dual: semi-axes 1/σ along the same directions.
    let f = m.force_ellipsoid();
    assert_relative_eq!(f.semi_axes[0], 1.0 / phi, epsilon = 1e-12);
    assert_relative_eq!(f.semi_axes[1], phi, epsilon = 1e-12);
    let e = m.velocity_ellipsoid().ellipse().unwrap();
    assert_relative_eq!(
        e.area(),
        std::f64::consts::PI * m.yoshikawa,
        epsilon = 1e-12
    );
}

/// Salisbury & Craig's isotropic 2R arm: l₁ = √2 l₂ at θ₂ = 135°. With θ₁ = 0 the lever arms are
/// r₀ = (√2/2, √2/2) and r₁ = (−√2/2, √2/2), so the columns ẑ × rᵢ are orthonormal and J Jᵀ = I.
#[test]
fn the_isotropic_two_link_arm_has_a_round_ellipse() {
    let m = analyze(&planar_jacobian(
        &[2f64.sqrt(), 1.0],
        &[deg(20.0), deg(135.0)],
    ))
    .unwrap();
    assert_relative_eq!(m.isotropy, 1.0, epsilon = 1e-12);
    assert_relative_eq!(m.condition_number, 1.0, epsilon = 1e-12);
    assert_relative_eq!(m.yoshikawa, 1.0, epsilon = 1e-12);
}

/// 3R with unit links and θ₁ = θ₃ = 0 (homework 16, first part): the lever arms are
/// r₀ = (1 + 2c₂, 2s₂), r₁ = (2c₂, 2s₂), r₂ = (c₂, s₂), and by Cauchy–Binet
/// w² = (r₀×r₁)² + (r₀×r₂)² + (r₁×r₂)² = (2s₂)² + s₂² + 0, so w = √5 |sin θ₂|.
#[test]
fn three_link_measure_along_theta2() {
    for t2 in [-170.0, -90.0, -20.0, 0.0, 45.0, 90.0, 179.0] {
        let w = yoshikawa(&planar_jacobian(&[1.0; 3], &[0.0, deg(t2), 0.0]));
        assert_relative_eq!(w, 5f64.sqrt() * deg(t2).sin().abs(), epsilon = 1e-12);
    }
}

/// Homework 16, second part: θ = (90°, 0, 0) is the arm stretched straight up. Every column of J is
/// horizontal, the tip cannot move along the arm (radially, ±y), and w = 0 exactly.
#[test]
fn stretched_upwards_is_singular_with_a_radial_singular_direction() {
    let j = planar_jacobian(&[1.0; 3], &[deg(90.0), 0.0, 0.0]);
    let m = analyze(&j).unwrap();
    assert_eq!(m.yoshikawa, 0.0);
    assert_eq!(m.rank, 1);
    let d = &m.singular_directions()[0];
    assert_relative_eq!(d[0], 0.0, epsilon = 1e-12);
    assert_relative_eq!(d[1].abs(), 1.0, epsilon = 1e-12);
    // The tip can still move sideways at the speed of a 3-link lever: σ₁ = √(3² + 2² + 1²).
    assert_relative_eq!(m.singular_values[0], 14f64.sqrt(), epsilon = 1e-12);
}

/// Homework 16, third part: two joints at 180° and one at 0 fold the links onto one line: singular.
#[test]
fn two_joints_at_180_degrees_fold_the_arm_onto_a_line() {
    for q in [
        [180.0, 180.0, 0.0],
        [180.0, 0.0, 180.0],
        [0.0, 180.0, 180.0],
    ] {
        let q: Vec<f64> = q.iter().map(|&d| deg(d)).collect();
        let m = analyze(&planar_jacobian(&[1.0; 3], &q)).unwrap();
        assert_eq!(m.yoshikawa, 0.0, "q = {q:?}");
        assert!(m.is_singular());
    }
}

/// 2R with l₁ = l₂ folded (θ₂ = 180°): the tip sits on the base, joint 1 cannot move it at all, and
/// J = [[0, l₂ s₁], [0, −l₂ c₁]] has σ = (l₂, 0).
#[test]
fn folded_equal_links_put_the_tip_on_the_base() {
    let (x, y, _) = planar_fk(&[0.8, 0.8], &[deg(30.0), deg(180.0)]);
    assert_relative_eq!(x, 0.0, epsilon = 1e-12);
    assert_relative_eq!(y, 0.0, epsilon = 1e-12);
    let m = analyze(&planar_jacobian(&[0.8, 0.8], &[deg(30.0), deg(180.0)])).unwrap();
    assert_relative_eq!(m.singular_values[0], 0.8, epsilon = 1e-12);
    assert_eq!(m.yoshikawa, 0.0);
}

/// 3R unit links at (90°, −90°, 90°): link directions 90°, 0°, 90° → tip (1, 2), pointing up.
#[test]
fn three_link_forward_kinematics() {
    let (x, y, phi) = planar_fk(&[1.0; 3], &[deg(90.0), deg(-90.0), deg(90.0)]);
    assert_relative_eq!(x, 1.0, epsilon = 1e-12);
    assert_relative_eq!(y, 2.0, epsilon = 1e-12);
    assert_relative_eq!(phi, deg(90.0), epsilon = 1e-12);
}

/// The sweep of θ₂ for the 2R arm peaks at ±90° with w = l₁ l₂ and vanishes at 0 and ±180°.
#[test]
fn sweep_of_the_elbow() {
    let sweep = planar_sweep(&[1.0, 0.5], &[0.3, 0.0], 1, 361);
    assert_eq!(sweep.len(), 361);
    let (best_theta, best_w) =
        sweep
            .iter()
            .map(|p| (p[0], p[1]))
            .fold(
                (0.0, f64::NEG_INFINITY),
                |a, b| if b.1 > a.1 { b } else { a },
            );
    assert_relative_eq!(best_w, 0.5, epsilon = 1e-12);
    assert_relative_eq!(best_theta.abs(), deg(90.0), epsilon = 1e-9);
    assert_eq!(sweep[180][1], 0.0, "θ₂ = 0 is singular");
    assert_eq!(sweep[0][1], 0.0, "θ₂ = −180° is singular");
}

/// √det(J Jᵀ) is 0 for a tall J (more task dimensions than joints) and for a zero J.
#[test]
fn degenerate_shapes() {
    assert_eq!(
        yoshikawa(&DMatrix::from_row_slice(
            3,
            2,
            &[1.0, 0.0, 0.0, 1.0, 1.0, 1.0]
        )),
        0.0
    );
    assert_eq!(yoshikawa(&DMatrix::zeros(2, 2)), 0.0);
    assert!(
        yoshikawa(&DMatrix::zeros(0, 2)).is_nan(),
        "no task space: no number"
    );
}
