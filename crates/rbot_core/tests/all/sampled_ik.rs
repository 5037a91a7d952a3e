//! The inverse-kinematics checks of `common::ik` on seeded samples: runs natively and, through
//! `wasm-pack test --headless --chrome`, in a real browser (where proptest is not used).

use crate::common;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use std::f64::consts::PI;

use common::SplitMix64;
use common::ik;
use nalgebra::DVector;
use rbot_core::robot::presets;

const SAMPLES: usize = 300;

fn for_samples(seed: u64, check: impl FnMut(&mut SplitMix64) -> Result<(), String>) {
    common::for_samples(seed, SAMPLES, check);
}

#[test]
fn planar_2r_round_trip() {
    for_samples(201, |rng| {
        let (l1, l2) = (rng.uniform(0.05, 3.0), rng.uniform(0.05, 3.0));
        ik::planar_2r_round_trip(l1, l2, rng.uniform(-PI, PI), rng.uniform(-PI, PI))
    });
}

#[test]
fn subproblem1_round_trip() {
    for_samples(202, |rng| {
        let (w, r, p) = (rng.unit_vector(), rng.vector(3.0), rng.vector(3.0));
        ik::subproblem1_round_trip(&w, &r, &p, rng.uniform(-PI, PI))
    });
}

#[test]
fn subproblem2_round_trip() {
    for_samples(203, |rng| {
        let (w1, w2, r, p) = (
            rng.unit_vector(),
            rng.unit_vector(),
            rng.vector(3.0),
            rng.vector(3.0),
        );
        ik::subproblem2_round_trip(&w1, &w2, &r, &p, rng.uniform(-PI, PI), rng.uniform(-PI, PI))
    });
}

#[test]
fn subproblem3_round_trip() {
    for_samples(204, |rng| {
        let (w, r, p, q) = (
            rng.unit_vector(),
            rng.vector(3.0),
            rng.vector(3.0),
            rng.vector(3.0),
        );
        ik::subproblem3_round_trip(&w, &r, &p, &q, rng.uniform(-PI, PI))
    });
}

#[test]
fn elbow_round_trip() {
    let robots = [presets::elbow(), ik::skewed_elbow()];
    for (i, robot) in robots.iter().enumerate() {
        common::for_samples(205 + i as u64, 100, |rng| {
            let theta = ik::random_configuration(rng, robot);
            ik::elbow_round_trip(robot, &theta, 1e-9).map(|_| ())
        });
    }
}

#[test]
fn ur5_numerical_round_trip() {
    let robot = presets::ur5();
    common::for_samples(207, 20, |rng| {
        let theta = ik::random_configuration(rng, &robot);
        let offset = DVector::from_iterator(6, (0..6).map(|_| rng.uniform(-0.1, 0.1)));
        ik::numerical_round_trip(&robot, &theta, &offset)
    });
}

#[test]
fn ur5_restarts_reach_random_targets() {
    let robot = presets::ur5();
    let mut rng = SplitMix64::new(208);
    let mut reached = 0;
    for k in 0..10 {
        let theta = ik::random_configuration(&mut rng, &robot);
        reached += usize::from(ik::restarts_reach(&robot, &theta, k).unwrap());
    }
    assert!(reached >= 9, "only {reached} of 10 targets reached");
}
