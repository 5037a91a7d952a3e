//! Property tests (proptest, native only) of the rigid-body identities: so(3)/se(3) exponentials and
//! logarithms (including angles within 1e-6 of 0 and π), adjoints, screws, projection, Euler angles,
//! quaternions, composition and velocities. The same checks run in the browser on seeded samples
//! (`sampled_rigid.rs`).

#![cfg(not(target_arch = "wasm32"))]

use crate::common;

use common::rigid;
use nalgebra::{Matrix3, Matrix4, Vector3, Vector6};
use proptest::prelude::*;
use rbot_core::rotation::EulerOrder;
use rbot_core::{se3, so3};

fn unit_vector() -> impl Strategy<Value = Vector3<f64>> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
        .prop_map(|(x, y, z)| Vector3::new(x, y, z))
        .prop_filter("not too short", |v| v.norm() > 0.1)
        .prop_map(|v| v.normalize())
}

/// Angles in [0, π], with explicit strategies near 0, near π, exactly 0 and π, and log-uniform tiny.
fn angle() -> impl Strategy<Value = f64> {
    (0..rigid::ANGLE_REGIMES, 0.0f64..1.0).prop_map(|(regime, u)| rigid::angle_of_regime(regime, u))
}

fn vector(scale: f64) -> impl Strategy<Value = Vector3<f64>> {
    (-scale..scale, -scale..scale, -scale..scale).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

fn rotation() -> impl Strategy<Value = Matrix3<f64>> {
    (unit_vector(), 0.0..std::f64::consts::PI).prop_map(|(a, t)| so3::exp(&(a * t)))
}

fn transform() -> impl Strategy<Value = Matrix4<f64>> {
    (rotation(), vector(3.0)).prop_map(|(r, p)| se3::from_parts(&r, &p))
}

fn twist() -> impl Strategy<Value = Vector6<f64>> {
    (vector(2.0), vector(2.0)).prop_map(|(w, v)| se3::stack(&w, &v))
}

fn euler_case() -> impl Strategy<Value = (EulerOrder, [f64; 3])> {
    use std::f64::consts::PI;
    (
        0usize..12,
        0..rigid::MIDDLE_REGIMES,
        -PI..PI,
        -PI..PI,
        0.0f64..1.0,
        0.0f64..1.0,
    )
        .prop_map(|(o, regime, a0, a2, u, v)| {
            let order = EulerOrder::ALL[o];
            (order, rigid::euler_angles(order, regime, a0, a2, u, v))
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn so3_exp_log_round_trip(axis in unit_vector(), theta in angle()) {
        rigid::so3_exp_log_round_trip(&axis, theta).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn se3_exp_log_round_trip(axis in unit_vector(), theta in angle(), v in vector(3.0)) {
        rigid::se3_exp_log_round_trip(&axis, theta, &v).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn adjoint_identities(t1 in transform(), t2 in transform(), v in twist()) {
        rigid::adjoint_identities(&t1, &t2, &v).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn reciprocal_product_is_invariant(t in transform(), v in twist(), f in twist()) {
        rigid::reciprocal_product_is_invariant(&t, &v, &f).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn screw_axis_round_trip(q in vector(3.0), s in vector(2.0).prop_filter("non-zero", |s| s.norm() > 0.1),
                             h in -2.0f64..2.0, theta in -4.0f64..4.0) {
        rigid::screw_axis_round_trip(&q, &s, h, theta).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn projection_properties(r in rotation(), e in prop::array::uniform9(-0.3f64..0.3)) {
        rigid::projection_properties(&r, &Matrix3::from_row_slice(&e)).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn bad_inputs_are_errors_not_panics(x in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)],
                                        i in 0usize..9) {
        let mut m = Matrix3::identity();
        m[i] = x;
        prop_assert!(so3::check_rotation(&m).is_err());
        prop_assert!(so3::distance(&m).is_nan());
        let _ = so3::project(&m);
        let _ = so3::log(&m);
        let mut t = Matrix4::identity();
        t[i] = x;
        prop_assert!(se3::check_transform(&t).is_err());
        let _ = se3::log(&t);
        prop_assert!(rbot_core::screw::Twist::from_axis(&Vector3::zeros(), &Vector3::new(x, 0.0, 0.0), 0.0).is_err());
    }

    #[test]
    fn euler_round_trip((order, angles) in euler_case()) {
        rigid::euler_round_trip(order, angles).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn quaternion_round_trip(axis in unit_vector(), theta in angle()) {
        rigid::quaternion_round_trip(&axis, theta).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn composition_matches_euler((order, angles) in euler_case()) {
        rigid::composition_matches_euler(order, angles).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn velocity_identities(t0 in transform(), vb in twist(), time in -1.0f64..1.0, p in vector(2.0)) {
        rigid::velocity_identities(&t0, &vb, time, &p).map_err(TestCaseError::fail)?;
    }
}
