//! The mecanum base of `rbot_core::mecanum`: the wheel-geometry derivation against the Modern
//! Robotics closed form of the youBot's `H` and `F`, the wheel patterns of pure forward, sideways and
//! turning motions worked out by hand, round trips, slip, and the refused layouts. Runs natively and
//! in the browser.

use crate::common;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use nalgebra::{Matrix3, Vector3, Vector4};
use rbot_core::mecanum::{Mecanum, MecanumError};

#[test]
fn the_derivation_gives_the_youbot_closed_form() {
    let derived = Mecanum::youbot(0.235, 0.15, 0.0475).expect("valid");
    let closed = Mecanum::youbot_default();
    assert!(
        (derived.h_matrix() - closed.h_matrix()).norm() < 1e-12,
        "{} vs {}",
        derived.h_matrix(),
        closed.h_matrix()
    );
    assert!(
        (derived.f_matrix() - closed.f_matrix()).norm() < 1e-12,
        "{} vs {}",
        derived.f_matrix(),
        closed.f_matrix()
    );
    assert!(
        (derived.f_matrix() * derived.h_matrix() - Matrix3::identity()).norm() < 1e-12,
        "F H = I"
    );
}

/// With `k = l + w`: driving forward at v turns every wheel at v/r; sliding left at v turns them
/// (−1, 1, −1, 1) v/r (front-left and rear-right backwards); turning at ω gives (−k, k, k, −k) ω/r.
#[test]
fn forward_sideways_and_turning_wheel_patterns() {
    let (l, w, r) = (0.3, 0.2, 0.05);
    let base = Mecanum::youbot(l, w, r).expect("valid");
    let k = l + w;
    let cases = [
        (
            Vector3::new(0.0, 0.4, 0.0),
            Vector4::new(1.0, 1.0, 1.0, 1.0) * 0.4 / r,
        ),
        (
            Vector3::new(0.0, 0.0, 0.4),
            Vector4::new(-1.0, 1.0, -1.0, 1.0) * 0.4 / r,
        ),
        (
            Vector3::new(0.7, 0.0, 0.0),
            Vector4::new(-k, k, k, -k) * 0.7 / r,
        ),
    ];
    for (twist, wheels) in cases {
        let u = base.wheel_speeds(&twist);
        assert!((u - wheels).norm() < 1e-12, "{twist}: {u} vs {wheels}");
        assert!(
            (base.body_twist(&wheels) - twist).norm() < 1e-12,
            "back to {twist}"
        );
        assert!(base.slip(&wheels) < 1e-12, "no slip");
    }
}

#[test]
fn random_twists_round_trip_and_a_single_wheel_slips() {
    let mut rng = common::SplitMix64::new(601);
    for _ in 0..200 {
        let base = Mecanum::youbot(
            rng.uniform(0.05, 1.0),
            rng.uniform(0.05, 1.0),
            rng.uniform(0.01, 0.3),
        )
        .expect("valid");
        let twist = Vector3::new(
            rng.uniform(-2.0, 2.0),
            rng.uniform(-2.0, 2.0),
            rng.uniform(-2.0, 2.0),
        );
        let back = base.body_twist(&base.wheel_speeds(&twist));
        assert!(
            (back - twist).norm() < 1e-10 * (1.0 + twist.norm()),
            "{twist} → {back}"
        );
    }
    let base = Mecanum::youbot_default();
    let one = Vector4::new(1.0, 0.0, 0.0, 0.0);
    assert!(
        base.slip(&one) > 0.4,
        "one wheel alone cannot move the base without slipping: {}",
        base.slip(&one)
    );
}

#[test]
fn bad_bases_are_refused() {
    assert!(matches!(
        Mecanum::youbot(0.2, 0.1, 0.0),
        Err(MecanumError::NotPositive { .. })
    ));
    assert!(matches!(
        Mecanum::youbot(-0.2, 0.1, 0.05),
        Err(MecanumError::NotPositive { .. })
    ));
    let square = [(1.0, 1.0), (1.0, -1.0), (-1.0, -1.0), (-1.0, 1.0)];
    assert_eq!(
        Mecanum::new(square, [0.0, 0.0, 0.0, 90f64.to_radians()], 0.05),
        Err(MecanumError::BadRoller {
            wheel: 4,
            degrees: 90.0
        })
    );
    // Ordinary wheels (rollers along the driving direction) cannot move the base sideways.
    assert_eq!(
        Mecanum::new(square, [0.0; 4], 0.05),
        Err(MecanumError::Degenerate)
    );
    let message = MecanumError::Degenerate.to_string();
    assert!(message.contains("cannot determine"), "{message}");
}
