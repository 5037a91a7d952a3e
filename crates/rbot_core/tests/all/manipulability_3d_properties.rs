//! Property tests (proptest, native only) of the spatial manipulability on random configurations of
//! the UR5, a 7R arm and planar 3R arms, including configurations within 1e-12 of the UR5's elbow and
//! wrist singularities: Yoshikawa's measure as a product of singular values equals √det(J Jᵀ) where
//! the Jacobian is well conditioned, the measures stay in range, and nothing is ever `NaN`.

#![allow(
    clippy::float_cmp,
    reason = "exact zeros and infinities at singularities are the contract under test"
)]
#![cfg(not(target_arch = "wasm32"))]

use crate::common;
use nalgebra::{DMatrix, DVector, Matrix3, Matrix3xX, Vector3, Vector6};
use proptest::prelude::*;
use rbot_core::manipulability::{
    BlockManipulability, Ellipsoid3, JacobianFrame, SpatialManipulability, ellipsoid_mesh,
    resolved_rate, spatial_report,
};

use common::arms::{planar_3r, seven_r, ur5};

fn angles(n: usize) -> impl Strategy<Value = DVector<f64>> {
    prop::collection::vec(-std::f64::consts::TAU..std::f64::consts::TAU, n)
        .prop_map(DVector::from_vec)
}

fn frame() -> impl Strategy<Value = JacobianFrame> {
    prop_oneof![Just(JacobianFrame::Space), Just(JacobianFrame::Body)]
}

/// A UR5 configuration, sometimes moved to within `10⁻ᵏ` of the elbow (θ₃ = 0) or wrist (θ₅ = 0)
/// singularity, or exactly onto it.
fn ur5_configuration() -> impl Strategy<Value = DVector<f64>> {
    (angles(6), 0usize..3, 0i32..=13).prop_map(|(mut theta, which, k)| {
        let near = if k == 13 { 0.0 } else { 10f64.powi(-k) };
        match which {
            1 => theta[2] = near,
            2 => theta[4] = near,
            _ => {}
        }
        theta
    })
}

fn twist() -> impl Strategy<Value = Vector6<f64>> {
    prop::collection::vec(-2.0f64..2.0, 6).prop_map(|v| Vector6::from_column_slice(&v))
}

/// `w = Πσᵢ` against `√det(M Mᵀ)` for an `m × n` matrix with `κ` below `1e3`, where forming `M Mᵀ`
/// loses at most about `κ² ε` of relative accuracy.
fn check_yoshikawa_is_sqrt_det(
    what: &str,
    m: &DMatrix<f64>,
    w: f64,
    kappa: f64,
) -> Result<(), TestCaseError> {
    if kappa < 1e3 {
        let det = (m * m.transpose()).determinant();
        let expected = det.max(0.0).sqrt();
        prop_assert!(
            (w - expected).abs() <= 1e-8 * expected,
            "{what}: w = {w}, √det(JJᵀ) = {expected}, κ = {kappa}"
        );
    }
    Ok(())
}

fn check_measures(
    what: &str,
    rank: usize,
    dim: usize,
    w: f64,
    kappa: f64,
    iso: f64,
) -> Result<(), TestCaseError> {
    prop_assert!(
        !w.is_nan() && !kappa.is_nan() && !iso.is_nan(),
        "{what}: NaN"
    );
    prop_assert!((0.0..=1.0).contains(&iso), "{what}: isotropy {iso}");
    prop_assert!(kappa >= 1.0, "{what}: κ = {kappa}");
    prop_assert!(w >= 0.0 && w.is_finite(), "{what}: w = {w}");
    if rank < dim {
        prop_assert!(
            w == 0.0 && kappa == f64::INFINITY && iso == 0.0,
            "{what}: singular but w = {w}, κ = {kappa}"
        );
    } else {
        prop_assert!(
            w > 0.0 && kappa.is_finite() && iso > 0.0,
            "{what}: regular but w = {w}, κ = {kappa}"
        );
        prop_assert!((iso * kappa - 1.0).abs() < 1e-12, "{what}: isotropy is 1/κ");
    }
    Ok(())
}

fn check_ellipsoid(what: &str, e: &Ellipsoid3, allow_infinite: bool) -> Result<(), TestCaseError> {
    prop_assert!(
        e.rotation.iter().all(|x| x.is_finite()),
        "{what}: rotation {}",
        e.rotation
    );
    prop_assert!(
        (e.rotation.transpose() * e.rotation - Matrix3::identity()).amax() < 1e-10,
        "{what}: axes not orthonormal"
    );
    prop_assert!(
        (e.rotation.determinant() - 1.0).abs() < 1e-10,
        "{what}: left-handed"
    );
    for &a in e.semi_axes.iter() {
        prop_assert!(!a.is_nan() && a >= 0.0, "{what}: semi-axis {a}");
        prop_assert!(allow_infinite || a.is_finite(), "{what}: semi-axis {a}");
    }
    let (vertices, _) = ellipsoid_mesh(e, &Vector3::new(0.1, -0.2, 0.3), 6, 10);
    prop_assert!(
        vertices.iter().all(|v| v.iter().all(|x| x.is_finite())),
        "{what}: non-finite mesh vertex"
    );
    Ok(())
}

fn check_block(
    what: &str,
    b: &Matrix3xX<f64>,
    m: &BlockManipulability,
) -> Result<(), TestCaseError> {
    prop_assert!(
        m.singular_values.iter().all(|s| s.is_finite() && *s >= 0.0),
        "{what}: σ = {}",
        m.singular_values
    );
    check_measures(what, m.rank, 3, m.yoshikawa, m.condition_number, m.isotropy)?;
    check_ellipsoid(what, &m.velocity, false)?;
    check_ellipsoid(what, &m.force, true)?;
    let dm = DMatrix::from_column_slice(3, b.ncols(), b.as_slice());
    check_yoshikawa_is_sqrt_det(what, &dm, m.yoshikawa, m.condition_number)
}

fn check_report(r: &SpatialManipulability) -> Result<(), TestCaseError> {
    prop_assert!(
        r.jacobian.iter().all(|x| x.is_finite()),
        "non-finite Jacobian"
    );
    let full = &r.full;
    prop_assert!(
        full.singular_values.iter().all(|s| s.is_finite()),
        "σ = {}",
        full.singular_values
    );
    check_measures(
        "J",
        r.rank(),
        6,
        r.yoshikawa(),
        r.condition_number(),
        r.isotropy(),
    )?;
    let j = DMatrix::from_column_slice(6, r.jacobian.ncols(), r.jacobian.as_slice());
    check_yoshikawa_is_sqrt_det("J", &j, r.yoshikawa(), r.condition_number())?;
    let linear = match r.frame {
        JacobianFrame::Space => {
            let p = Vector3::new(r.tool[(0, 3)], r.tool[(1, 3)], r.tool[(2, 3)]);
            rbot_core::kinematics::geometric_split(&r.jacobian, &p).linear
        }
        JacobianFrame::Body => r.jacobian.fixed_rows::<3>(3).into_owned(),
    };
    check_block("linear", &linear, &r.linear)?;
    check_block(
        "angular",
        &r.jacobian.fixed_rows::<3>(0).into_owned(),
        &r.angular,
    )?;
    prop_assert_eq!(r.singular_directions.len(), 6 - r.rank());
    prop_assert_eq!(r.joint_null_directions.len(), r.jacobian.ncols() - r.rank());
    for u in &r.singular_directions {
        prop_assert!((u.norm() - 1.0).abs() < 1e-10, "|u| = {}", u.norm());
        prop_assert!((r.jacobian.transpose() * u).amax() < 1e-9, "Jᵀu ≠ 0");
    }
    for n in &r.joint_null_directions {
        prop_assert!((n.norm() - 1.0).abs() < 1e-10, "|n| = {}", n.norm());
        prop_assert!((&r.jacobian * n).amax() < 1e-9, "J n ≠ 0");
    }
    Ok(())
}

fn check_resolved_rate(
    r: &SpatialManipulability,
    v: &Vector6<f64>,
    damping: f64,
) -> Result<(), TestCaseError> {
    let rr = resolved_rate(&r.jacobian, v, damping);
    prop_assert!(
        rr.theta_dot.iter().all(|x| x.is_finite()),
        "θ̇ = {}",
        rr.theta_dot
    );
    prop_assert!(
        rr.residual.iter().all(|x| x.is_finite()),
        "residual = {}",
        rr.residual
    );
    prop_assert!(rr.max_joint_speed.is_finite() && rr.max_joint_speed >= 0.0);
    // The residual is what J θ̇ misses.
    let miss = v - &r.jacobian * &rr.theta_dot;
    prop_assert!(
        (miss - rr.residual).amax() <= 1e-9 * (1.0 + rr.max_joint_speed),
        "residual ≠ V − Jθ̇"
    );
    if damping > 0.0 {
        prop_assert!(
            rr.theta_dot.norm() <= v.norm() / (2.0 * damping) * (1.0 + 1e-9),
            "‖θ̇‖ = {} above ‖V‖/(2λ)",
            rr.theta_dot.norm()
        );
    } else if !r.is_singular() && r.condition_number() < 1e8 {
        // Regular with room to spare: the SVD's σ are then accurate to ε·κ ≤ 2e-8 relative, so
        // J J⁺ V = V to that accuracy. (Closer to the rank tolerance — κ up to 1e12 — a singular
        // value is known only to ε σ₁ absolute, and J θ̇ may miss V by a visible fraction: that is
        // what a near-singular configuration is, not an error of the solver.)
        prop_assert!(
            rr.residual.amax() <= 1e-9 * (1.0 + rr.max_joint_speed),
            "regular but residual {}",
            rr.residual
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn ur5_reports_are_consistent(theta in ur5_configuration(), frame in frame(), v in twist(), damping in prop_oneof![Just(0.0), 1e-6f64..1.0]) {
        let r = spatial_report(&ur5(), &theta, frame).unwrap();
        check_report(&r)?;
        check_resolved_rate(&r, &v, damping)?;
    }

    #[test]
    fn seven_r_reports_are_consistent(theta in angles(7), frame in frame(), v in twist(), damping in prop_oneof![Just(0.0), 1e-6f64..1.0]) {
        let r = spatial_report(&seven_r(), &theta, frame).unwrap();
        check_report(&r)?;
        prop_assert!(!r.joint_null_directions.is_empty(), "a 7R arm always has a self-motion");
        check_resolved_rate(&r, &v, damping)?;
    }

    #[test]
    fn planar_3r_reports_are_consistent(
        lengths in prop::array::uniform3(0.1f64..2.0),
        theta in angles(3),
        frame in frame(),
        v in twist(),
    ) {
        let r = spatial_report(&planar_3r(lengths), &theta, frame).unwrap();
        check_report(&r)?;
        prop_assert!(r.linear.velocity.semi_axes[2] == 0.0, "a planar arm's ellipsoid is flat");
        check_resolved_rate(&r, &v, 0.0)?;
    }

    #[test]
    fn meshes_of_any_ellipsoid_are_finite(
        semi in prop::array::uniform3(prop_oneof![Just(0.0), Just(f64::INFINITY), Just(f64::NAN), 0.0f64..1e9]),
        theta in angles(6),
        rings in 0usize..100,
        segments in 0usize..200,
    ) {
        // Any rotation: the tool orientation of the UR5.
        let t = rbot_core::kinematics::fk_space(&ur5(), &theta).unwrap();
        let e = Ellipsoid3 { semi_axes: Vector3::from(semi), rotation: t.fixed_view::<3, 3>(0, 0).into_owned() };
        let (vertices, triangles) = ellipsoid_mesh(&e, &Vector3::new(1.0, 2.0, 3.0), rings, segments);
        prop_assert!(vertices.iter().all(|v| v.iter().all(|x| x.is_finite())));
        let count = u32::try_from(vertices.len()).unwrap();
        prop_assert!(triangles.iter().flatten().all(|&i| i < count));
    }
}
