//! The rigid-body checks of `common::rigid` on seeded samples: runs natively and, through
//! `wasm-pack test --headless --chrome`, in a real browser (where proptest is not used).

mod common;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;
#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

use common::SplitMix64;
use common::rigid;
use nalgebra::Matrix3;

const SAMPLES: usize = 500;

fn for_samples(seed: u64, mut check: impl FnMut(&mut SplitMix64) -> Result<(), String>) {
    let mut rng = SplitMix64::new(seed);
    for k in 0..SAMPLES {
        if let Err(e) = check(&mut rng) {
            panic!("sample {k} (seed {seed}): {e}");
        }
    }
}

#[test]
fn so3_exp_log_round_trip() {
    for_samples(101, |rng| {
        let (axis, theta) = (rng.unit_vector(), rng.angle());
        rigid::so3_exp_log_round_trip(&axis, theta)
    });
}

#[test]
fn se3_exp_log_round_trip() {
    for_samples(102, |rng| {
        let (axis, theta, v) = (rng.unit_vector(), rng.angle(), rng.vector(3.0));
        rigid::se3_exp_log_round_trip(&axis, theta, &v)
    });
}

#[test]
fn adjoint_identities() {
    for_samples(103, |rng| {
        let (t1, t2, v) = (rng.transform(), rng.transform(), rng.twist());
        rigid::adjoint_identities(&t1, &t2, &v)
    });
}

#[test]
fn reciprocal_product_is_invariant() {
    for_samples(104, |rng| {
        let (t, v, f) = (rng.transform(), rng.twist(), rng.twist());
        rigid::reciprocal_product_is_invariant(&t, &v, &f)
    });
}

#[test]
fn screw_axis_round_trip() {
    for_samples(105, |rng| {
        let (q, s) = (rng.vector(3.0), rng.unit_vector() * rng.uniform(0.2, 2.0));
        let (h, theta) = (rng.uniform(-2.0, 2.0), rng.uniform(-4.0, 4.0));
        rigid::screw_axis_round_trip(&q, &s, h, theta)
    });
}

#[test]
fn projection_properties() {
    for_samples(106, |rng| {
        let r = rng.rotation();
        let e = Matrix3::from_fn(|_, _| rng.uniform(-0.3, 0.3));
        rigid::projection_properties(&r, &e)
    });
}

#[test]
fn euler_round_trip() {
    for_samples(107, |rng| {
        let (order, angles) = rng.euler_case();
        rigid::euler_round_trip(order, angles)
    });
}

#[test]
fn quaternion_round_trip() {
    for_samples(108, |rng| {
        let (axis, theta) = (rng.unit_vector(), rng.angle());
        rigid::quaternion_round_trip(&axis, theta)
    });
}

#[test]
fn composition_matches_euler() {
    for_samples(109, |rng| {
        let (order, angles) = rng.euler_case();
        rigid::composition_matches_euler(order, angles)
    });
}

#[test]
fn velocity_identities() {
    for_samples(110, |rng| {
        let (t0, vb) = (rng.transform(), rng.twist());
        let (time, p) = (rng.uniform(-1.0, 1.0), rng.vector(2.0));
        rigid::velocity_identities(&t0, &vb, time, &p)
    });
}
