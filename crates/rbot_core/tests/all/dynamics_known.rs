//! Known values of the dynamics (`rbot_core::dynamics`, `mr::inverse_dynamics` and friends) and the
//! trajectories: the Modern Robotics library's documented dynamics example (a UR5-like 3-joint arm;
//! the values below were reproduced with the `modern_robotics` package from PyPI, to 12 digits), a
//! planar 2R arm with point masses against its Lagrangian closed form derived by hand, and the
//! arguments every function must refuse. Runs natively and in the browser.

#![allow(
    clippy::unreadable_literal,
    reason = "digits as printed by the Modern Robotics library"
)]

use crate::common;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use common::dynamics::{State, mr_example};
use nalgebra::{DMatrix, DVector, Matrix3, Matrix6, Matrix6xX, Vector3, Vector6};
use rbot_core::dynamics::{Chain, DynamicsError};
use rbot_core::{mr, se3, trajectory};

fn v(x: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(x)
}

fn close(a: &DVector<f64>, b: &[f64], tol: f64) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() <= tol * (1.0 + y.abs()))
}

/// The library example's state: θ = (0.1, 0.1, 0.1), θ̇ = (0.1, 0.2, 0.3), θ̈ = (2, 1.5, 1),
/// g = (0, 0, −9.8), F_tip = (1, 1, 1, 1, 1, 1) (θ̈ where a `State` has τ).
fn example_state() -> State {
    (
        v(&[0.1, 0.1, 0.1]),
        v(&[0.1, 0.2, 0.3]),
        v(&[2.0, 1.5, 1.0]),
        Vector3::new(0.0, 0.0, -9.8),
        Vector6::from_element(1.0),
    )
}

#[test]
fn modern_robotics_example_inverse_dynamics_and_its_parts() {
    let (mlist, glist, slist) = mr_example();
    let (th, dth, ddth, g, ftip) = example_state();
    let tau = mr::inverse_dynamics(&th, &dth, &ddth, &g, &ftip, &mlist, &glist, &slist);
    assert!(
        close(
            &tau,
            &[74.696161552875, -33.067660158515, -3.230573137901],
            1e-11
        ),
        "{tau}"
    );
    let c = mr::vel_quadratic_forces(&th, &dth, &mlist, &glist, &slist);
    assert!(
        close(
            &c,
            &[0.264531180545, -0.055051568289, -0.006891320068],
            1e-11
        ),
        "{c}"
    );
    let grav = mr::gravity_forces(&th, &g, &mlist, &glist, &slist);
    assert!(
        close(
            &grav,
            &[28.40331261822, -37.640948171771, -5.441589199968],
            1e-11
        ),
        "{grav}"
    );
    let tip = mr::end_effector_forces(&th, &ftip, &mlist, &glist, &slist);
    assert!(
        close(&tip, &[1.409546078264, 1.857714972318, 1.392409], 1e-11),
        "{tip}"
    );
    // τ = M θ̈ + c + g + Jᵀ F_tip, term by term.
    let m = mr::mass_matrix(&th, &mlist, &glist, &slist);
    let sum = &m * &ddth + c + grav + tip;
    assert!((sum - &tau).norm() < 1e-11, "the parts add up to τ");
}

#[test]
fn modern_robotics_example_mass_matrix_and_forward_dynamics() {
    let (mlist, glist, slist) = mr_example();
    let (th, dth, _, g, ftip) = example_state();
    let m = mr::mass_matrix(&th, &mlist, &glist, &slist);
    let expected = DMatrix::from_row_slice(
        3,
        3,
        &[
            22.54333803555,
            -0.3071467542247,
            -0.007184263909441, //
            -0.3071467542247,
            1.968507166256,
            0.4321573682932, //
            -0.007184263909441,
            0.4321573682932,
            0.1916308575143,
        ],
    );
    assert!((&m - expected).norm() < 1e-10, "{m}");
    let dd = mr::forward_dynamics(
        &th,
        &dth,
        &v(&[0.5, 0.6, 0.7]),
        &g,
        &ftip,
        &mlist,
        &glist,
        &slist,
    );
    assert!(
        close(
            &dd,
            &[-0.973929067086, 25.584667840341, -32.914992124781],
            1e-10
        ),
        "{dd}"
    );
    let chain = Chain::new(&mlist, &glist, &slist).expect("the example is a valid chain");
    let aba = chain
        .forward_dynamics_aba(&th, &dth, &v(&[0.5, 0.6, 0.7]), &g, &ftip)
        .expect("ABA");
    assert!(
        (aba - dd).norm() < 1e-10,
        "ABA gives the same accelerations"
    );
}

/// A planar 2R arm, joints about z at the origin and at (L₁, 0, 0), point masses m₁ at the elbow
/// and m₂ at the tip, gravity g₀ along −y. From the Lagrangian K = ½ m₁ L₁² θ̇₁² + ½ m₂ ‖ṗ₂‖²,
/// V = m₁ g₀ L₁ s₁ + m₂ g₀ (L₁ s₁ + L₂ s₁₂):
/// M = [[m₁L₁² + m₂(L₁² + 2L₁L₂c₂ + L₂²), m₂(L₁L₂c₂ + L₂²)], [m₂(L₁L₂c₂ + L₂²), m₂L₂²]],
/// c = (−m₂L₁L₂s₂(2θ̇₁θ̇₂ + θ̇₂²), m₂L₁L₂s₂θ̇₁²), g = ((m₁ + m₂)g₀L₁c₁ + m₂g₀L₂c₁₂, m₂g₀L₂c₁₂).
#[test]
fn planar_2r_point_masses_match_the_lagrangian_closed_form() {
    let (l1, l2, m1, m2, g0) = (0.7, 0.4, 1.3, 0.6, 9.81);
    let translation = |x: f64| se3::from_parts(&Matrix3::identity(), &Vector3::new(x, 0.0, 0.0));
    let point = |m: f64| Matrix6::from_diagonal(&Vector6::new(0.0, 0.0, 0.0, m, m, m));
    let mlist = [translation(l1), translation(l2), translation(0.0)];
    let glist = [point(m1), point(m2)];
    let slist =
        Matrix6xX::from_column_slice(&[0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -l1, 0.0]);
    let chain = Chain::new(&mlist, &glist, &slist).expect("valid");
    let gravity = Vector3::new(0.0, -g0, 0.0);
    for (q1, q2, w1, w2) in [
        (0.3, -1.1, 0.8, -0.4),
        (-2.0, 2.5, -1.5, 2.0),
        (0.0, 0.0, 1.0, 1.0),
    ] {
        let (c2, s2) = (f64::cos(q2), f64::sin(q2));
        let (c1, c12) = (f64::cos(q1), f64::cos(q1 + q2));
        let m12 = m2 * (l1 * l2 * c2 + l2 * l2);
        let m_expected = DMatrix::from_row_slice(
            2,
            2,
            &[
                m1 * l1 * l1 + m2 * (l1 * l1 + 2.0 * l1 * l2 * c2 + l2 * l2),
                m12, //
                m12,
                m2 * l2 * l2,
            ],
        );
        let th = v(&[q1, q2]);
        let dth = v(&[w1, w2]);
        let m = chain.mass_matrix(&th).expect("M");
        assert!(
            (&m - &m_expected).norm() < 1e-13,
            "M at {th}: {m} vs {m_expected}"
        );
        let c = chain.vel_quadratic_forces(&th, &dth).expect("c");
        let h = m2 * l1 * l2 * s2;
        assert!(
            close(&c, &[-h * (2.0 * w1 * w2 + w2 * w2), h * w1 * w1], 1e-13),
            "c at {th}: {c}"
        );
        let g = chain.gravity_forces(&th, &gravity).expect("g");
        let g2 = m2 * g0 * l2 * c12;
        assert!(
            close(&g, &[(m1 + m2) * g0 * l1 * c1 + g2, g2], 1e-13),
            "g at {th}: {g}"
        );
        let pot = chain.potential_energy(&th, &gravity).expect("V");
        let pot_expected =
            m1 * g0 * l1 * f64::sin(q1) + m2 * g0 * (l1 * f64::sin(q1) + l2 * f64::sin(q1 + q2));
        assert!(
            (pot - pot_expected).abs() < 1e-13,
            "V at {th}: {pot} vs {pot_expected}"
        );
        let k = chain.kinetic_energy(&th, &dth).expect("K");
        let p1 = l1 * w1;
        let tip = Vector3::new(
            -l1 * f64::sin(q1) * w1 - l2 * f64::sin(q1 + q2) * (w1 + w2),
            l1 * c1 * w1 + l2 * c12 * (w1 + w2),
            0.0,
        );
        let k_expected = 0.5 * m1 * p1 * p1 + 0.5 * m2 * tip.norm_squared();
        assert!(
            (k - k_expected).abs() < 1e-13,
            "K at {th}: {k} vs {k_expected}"
        );
    }
}

#[test]
fn bad_arguments_are_errors_and_the_book_functions_return_empty() {
    let (mlist, glist, slist) = mr_example();
    let (th, dth, ddth, g, ftip) = example_state();
    let chain = Chain::new(&mlist, &glist, &slist).expect("valid");
    assert_eq!(
        chain.inverse_dynamics(&v(&[0.1, 0.2]), &dth, &ddth, &g, &ftip),
        Err(DynamicsError::Dimension {
            what: "θ",
            got: 2,
            expected: 3
        })
    );
    assert_eq!(
        chain.inverse_dynamics(&th, &v(&[0.0, f64::NAN, 0.0]), &ddth, &g, &ftip),
        Err(DynamicsError::NotFinite {
            what: "θ̇",
            index: 1
        })
    );
    assert_eq!(
        Chain::new(&mlist[..3], &glist, &slist),
        Err(DynamicsError::Dimension {
            what: "mlist",
            got: 3,
            expected: 4
        })
    );
    assert_eq!(
        Chain::new(&mlist, &glist, &Matrix6xX::zeros(0)),
        Err(DynamicsError::NoJoints)
    );
    let mut skewed = mlist.clone();
    skewed[1][(0, 0)] = 2.0;
    assert!(matches!(
        Chain::new(&skewed, &glist, &slist),
        Err(DynamicsError::NotTransform { index: 1, .. })
    ));
    assert!(
        mr::inverse_dynamics(&v(&[0.1]), &dth, &ddth, &g, &ftip, &mlist, &glist, &slist).is_empty()
    );
    assert_eq!(
        mr::mass_matrix(&th, &skewed, &glist, &slist).shape(),
        (0, 0)
    );
    // Massless links: M = 0, so the accelerations are not determined.
    let massless = vec![Matrix6::zeros(); 3];
    let tau = v(&[1.0, 0.0, 0.0]);
    let chain = Chain::new(&mlist, &massless, &slist).expect("valid geometry");
    assert_eq!(
        chain.forward_dynamics(&th, &dth, &tau, &g, &ftip),
        Err(DynamicsError::SingularMassMatrix)
    );
    assert_eq!(
        chain.forward_dynamics_aba(&th, &dth, &tau, &g, &ftip),
        Err(DynamicsError::SingularMassMatrix)
    );
    assert!(mr::forward_dynamics(&th, &dth, &tau, &g, &ftip, &mlist, &massless, &slist).is_empty());
    let message = DynamicsError::SingularMassMatrix.to_string();
    assert!(message.contains("not positive definite"), "{message}");
}

#[test]
fn time_scalings_and_the_modern_robotics_trajectory_example() {
    assert!(
        (mr::cubic_time_scaling(2.0, 0.6) - 0.216).abs() < 1e-15,
        "3(0.3)² − 2(0.3)³"
    );
    assert!(
        (mr::quintic_time_scaling(2.0, 0.6) - 0.16308).abs() < 1e-15,
        "10(0.3)³ − 15(0.3)⁴ + 6(0.3)⁵"
    );
    for f in [trajectory::cubic, trajectory::quintic] {
        assert_eq!(
            (f(2.0, -1.0), f(2.0, 0.0), f(2.0, 2.0), f(2.0, 5.0)),
            (0.0, 0.0, 1.0, 1.0),
            "held outside [0, T]"
        );
        assert!((f(2.0, 1.0) - 0.5).abs() < 1e-15, "symmetric about T/2");
        assert_eq!(
            (
                f(0.0, 1.0),
                f(-1.0, -0.5),
                f(f64::NAN, 1.0),
                f(2.0, f64::NAN)
            ),
            (1.0, 0.0, 1.0, 0.0)
        );
    }
    let start = v(&[1.0, 0.0, 0.0, 1.0, 1.0, 0.2, 0.0, 1.0]);
    let end = v(&[1.2, 0.5, 0.6, 1.1, 2.0, 2.0, 0.9, 1.0]);
    let traj = mr::joint_trajectory(&start, &end, 4.0, 6, 3);
    let expected = DMatrix::from_row_slice(
        6,
        8,
        &[
            1.0, 0.0, 0.0, 1.0, 1.0, 0.2, 0.0, 1.0, //
            1.0208, 0.052, 0.0624, 1.0104, 1.104, 0.3872, 0.0936, 1.0, //
            1.0704, 0.176, 0.2112, 1.0352, 1.352, 0.8336, 0.3168, 1.0, //
            1.1296, 0.324, 0.3888, 1.0648, 1.648, 1.3664, 0.5832, 1.0, //
            1.1792, 0.448, 0.5376, 1.0896, 1.896, 1.8128, 0.8064, 1.0, //
            1.2, 0.5, 0.6, 1.1, 2.0, 2.0, 0.9, 1.0,
        ],
    );
    assert!((&traj - expected).norm() < 1e-12, "{traj}");
    let quintic = mr::joint_trajectory(&v(&[1.0, 0.0]), &v(&[1.2, 0.5]), 4.0, 6, 5);
    assert!(
        (quintic[(1, 0)] - 1.011584).abs() < 1e-12 && (quintic[(3, 1)] - 0.34128).abs() < 1e-12,
        "{quintic}"
    );
    assert_eq!(
        mr::joint_trajectory(&start, &end, 4.0, 0, 3).shape(),
        (0, 8)
    );
    assert_eq!(
        mr::joint_trajectory(&start, &end, 4.0, 1, 3)
            .row(0)
            .transpose(),
        start
    );
    assert_eq!(
        mr::joint_trajectory(&start, &end, 4.0, usize::MAX, 3).nrows(),
        trajectory::MAX_SAMPLES
    );
}
