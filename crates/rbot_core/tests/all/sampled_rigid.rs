//! The rigid-body checks of `common::rigid` on seeded samples: runs natively and, through
//! `wasm-pack test --headless --chrome`, in a real browser (where proptest is not used).

use crate::common;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use common::SplitMix64;
use common::rigid;
use nalgebra::Matrix3;

const SAMPLES: usize = 500;

fn for_samples(seed: u64, check: impl FnMut(&mut SplitMix64) -> Result<(), String>) {
    common::for_samples(seed, SAMPLES, check);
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

/// Every chapter-3 correction holds on random inputs (the notes' forms may coincide by chance, so
/// only the corrected side is asserted here; the unit tests confirm each erratum).
#[test]
fn chapter_3_corrections_hold() {
    use rbot_core::errata;
    for_samples(111, |rng| {
        let (q, s, w) = (
            rng.vector(2.0),
            rng.unit_vector(),
            rng.unit_vector() * rng.uniform(0.0, 3.0),
        );
        let (t0, vb) = (rng.transform(), rng.twist());
        let (a, b, g) = (
            rng.uniform(-3.0, 3.0),
            rng.uniform(0.1, 3.0),
            rng.uniform(-3.0, 3.0),
        );
        let checks = [
            errata::check_plucker_moment(&q, &s, rng.uniform(-2.0, 2.0))
                .map_err(|e| e.to_string())?,
            errata::check_se3_exponential(&s, &q, rng.uniform(-3.0, 3.0))
                .map_err(|e| e.to_string())?,
            errata::check_inner_product(&w, &q, &s),
            errata::check_rx_rz(a, g),
            errata::check_rodrigues_entry(&s, b).map_err(|e| e.to_string())?,
            errata::check_zyz_beta(a, b, g).ok_or("β singular")?,
            errata::check_zyz_second_solution(a, b, g).ok_or("β singular")?,
            errata::check_zyz_singularity(a, g, rng.uniform(-3.0, 3.0)),
            errata::check_transform_inverse(&w, &q),
            errata::check_body_twist(&t0, &vb, rng.uniform(-1.0, 1.0))
                .map_err(|e| e.to_string())?,
            errata::check_adjoint_blocks(&t0, &vb, rng.uniform(-1.0, 1.0)),
        ];
        for c in checks {
            rigid::ensure(c.corrected_deviation < 1e-8, || format!("{c:?}"))?;
        }
        Ok(())
    });
}
