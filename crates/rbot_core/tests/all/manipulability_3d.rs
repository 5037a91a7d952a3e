//! Known values of the spatial manipulability: ellipsoids from the SVD of the 3 × n blocks, the UR5's
//! singular configurations, meshes and resolved-rate control. Run natively and in the browser.

#![allow(
    clippy::float_cmp,
    reason = "exact zeros and infinities at singularities are the contract under test"
)]

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use approx::assert_relative_eq;
use nalgebra::{DMatrix, DVector, Matrix3, Matrix3xX, Matrix4, Matrix6xX, Vector3, Vector6};
use rbot_core::kinematics::{fk_space, geometric_jacobian, jacobian_space, planar_jacobian};
use rbot_core::manipulability::{
    BlockManipulability, Ellipsoid3, JacobianFrame, MAX_MESH_RINGS, MAX_MESH_SEGMENTS,
    ManipulabilityError, analyze, ellipsoid_mesh, resolved_rate, spatial_report, ur5_singularities,
};

use crate::common;

use common::arms::{H1, H2, L1, L2, W1, planar_3r, seven_r, ur5};

fn dv(x: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(x)
}

fn generic_ur5() -> DVector<f64> {
    dv(&[0.3, -0.9, 1.1, -0.6, 0.8, 0.4])
}

/// The factors of the UR5's det J: sin θ₃ (elbow), sin θ₅ (wrist) and the shoulder term
/// L₁ cos θ₂ + L₂ cos(θ₂ + θ₃) − H₂ sin(θ₂ + θ₃ + θ₄), the x coordinate, in the frame turned by θ₁,
/// of the point where axes 5 and 6 meet. (Rotation by θ about y maps (x, 0, z) to
/// (x cos θ + z sin θ, 0, −x sin θ + z cos θ); that point is (L₁ + L₂, W₁, H₁ − H₂) at home, i.e.
/// (0, W₁, −H₂) from the point of joint 4.)
fn ur5_factors(t: &DVector<f64>) -> [f64; 3] {
    [
        t[2].sin(),
        t[4].sin(),
        L1 * t[1].cos() + L2 * (t[1] + t[2]).cos() - H2 * (t[1] + t[2] + t[3]).sin(),
    ]
}

fn jacobian_dmatrix(j: &Matrix6xX<f64>) -> DMatrix<f64> {
    DMatrix::from_column_slice(6, j.ncols(), j.as_slice())
}

fn blocks(
    r: &rbot_core::manipulability::SpatialManipulability,
) -> [(Matrix3xX<f64>, BlockManipulability); 2] {
    let linear = match r.frame {
        JacobianFrame::Space => {
            let p = Vector3::new(r.tool[(0, 3)], r.tool[(1, 3)], r.tool[(2, 3)]);
            rbot_core::kinematics::geometric_split(&r.jacobian, &p).linear
        }
        JacobianFrame::Body => r.jacobian.fixed_rows::<3>(3).into_owned(),
    };
    let angular = r.jacobian.fixed_rows::<3>(0).into_owned();
    [(linear, r.linear), (angular, r.angular)]
}

#[test]
fn ur5_matches_modern_robotics_example_4_5() {
    // MR Example 4.5: θ = (0, −π/2, 0, 0, π/2, 0) gives T = [[0, −1, 0, 0.095], [1, 0, 0, 0.109],
    // [0, 0, 1, 0.988], [0, 0, 0, 1]].
    use std::f64::consts::FRAC_PI_2;
    let t = fk_space(&ur5(), &dv(&[0.0, -FRAC_PI_2, 0.0, 0.0, FRAC_PI_2, 0.0])).unwrap();
    let expected = Matrix4::new(
        0.0, -1.0, 0.0, 0.095, 1.0, 0.0, 0.0, 0.109, 0.0, 0.0, 1.0, 0.988, 0.0, 0.0, 0.0, 1.0,
    );
    assert_relative_eq!(t, expected, epsilon = 1e-12);
}

#[test]
fn planar_3r_as_a_spatial_chain_matches_the_planar_analysis() {
    let lengths = [1.0, 0.8, 0.5];
    let arm = planar_3r(lengths);
    for q in [[0.3, 0.9, -0.4], [-1.2, 2.0, 0.7], [0.0, 0.0, 0.0]] {
        let planar = analyze(&planar_jacobian(&lengths, &q)).unwrap();
        // The space-frame tool-point Jacobian's x and y rows are the planar Jacobian; its z row is 0.
        let g = geometric_jacobian(&arm, &dv(&q)).unwrap();
        let pj = planar_jacobian(&lengths, &q);
        for c in 0..3 {
            assert_relative_eq!(g.linear[(0, c)], pj[(0, c)], epsilon = 1e-12);
            assert_relative_eq!(g.linear[(1, c)], pj[(1, c)], epsilon = 1e-12);
            assert_eq!(g.linear[(2, c)], 0.0, "no motion out of the plane");
        }
        for frame in [JacobianFrame::Space, JacobianFrame::Body] {
            let r = spatial_report(&arm, &dv(&q), frame).unwrap();
            let lin = r.linear;
            // σ₁, σ₂ are the planar ones; the out-of-plane axis has length exactly 0.
            assert_relative_eq!(
                lin.singular_values[0],
                planar.singular_values[0],
                epsilon = 1e-12
            );
            assert_relative_eq!(
                lin.singular_values[1],
                planar.singular_values[1],
                epsilon = 1e-12
            );
            assert_eq!(lin.rank, planar.rank);
            assert_eq!(lin.velocity.semi_axes[2], 0.0);
            assert_eq!(lin.force.semi_axes[2], f64::INFINITY);
            assert_eq!(lin.yoshikawa, 0.0, "a flat ellipsoid has no volume");
            assert_eq!(lin.condition_number, f64::INFINITY);
            assert_eq!(lin.isotropy, 0.0);
            // Its in-plane axes are the planar ones (up to sign) and the flat axis is ±z, in the
            // space frame; in the tool frame (turned about z by Σθ) too, as z is shared.
            let axes = lin.velocity.axes();
            assert_relative_eq!(axes[2].z.abs(), 1.0, epsilon = 1e-12);
            if frame == JacobianFrame::Space {
                for (i, axis) in axes.iter().take(planar.rank).enumerate() {
                    let dot = axis.x * planar.axes[(0, i)] + axis.y * planar.axes[(1, i)];
                    assert_relative_eq!(dot.abs(), 1.0, epsilon = 1e-9);
                }
            }
            // Planar measures from the in-plane singular values: w = σ₁σ₂, κ = σ₁/σ₂.
            if planar.rank == 2 {
                assert_relative_eq!(
                    lin.singular_values[0] * lin.singular_values[1],
                    planar.yoshikawa,
                    epsilon = 1e-12
                );
                assert_relative_eq!(
                    lin.singular_values[0] / lin.singular_values[1],
                    planar.condition_number,
                    max_relative = 1e-12
                );
            }
            // Every joint turns about z: the angular block is [z z z], σ₁ = √3 and rank 1.
            assert_relative_eq!(r.angular.singular_values[0], 3f64.sqrt(), epsilon = 1e-12);
            assert_eq!(r.angular.rank, 1);
            // Three joints cannot give a 6-dimensional twist: w = 0, κ = ∞. The columns [z; vᵢ]
            // span one dimension more than the planar Jacobian (3 in general, 2 stretched out).
            assert_eq!(r.rank(), planar.rank + 1);
            assert_eq!(r.yoshikawa(), 0.0);
            assert_eq!(r.condition_number(), f64::INFINITY);
            assert_eq!(r.isotropy(), 0.0);
            assert_eq!(r.singular_directions.len(), 6 - r.rank());
            assert_eq!(r.joint_null_directions.len(), 3 - r.rank());
            // ω_x, ω_y and v_z are always among what the arm cannot do: those unit twists lie in
            // the span of the missing ones (stretched out, v_x joins them).
            for axis in [0, 1, 5] {
                let inside: f64 = r
                    .singular_directions
                    .iter()
                    .map(|d| d[axis] * d[axis])
                    .sum();
                assert_relative_eq!(inside, 1.0, epsilon = 1e-12);
            }
        }
    }
}

#[test]
fn ur5_named_singularities_are_exactly_singular_for_their_stated_reason() {
    let robot = ur5();
    let names: Vec<&str> = ur5_singularities().iter().map(|(n, _)| *n).collect();
    assert_eq!(names, ["shoulder", "elbow", "wrist"]);
    for (k, (name, theta)) in ur5_singularities().into_iter().enumerate() {
        let factors = ur5_factors(&theta);
        for (i, f) in factors.iter().enumerate() {
            if i == [2, 0, 1][k] {
                assert!(f.abs() < 1e-15, "{name}: its factor is {f}");
            } else {
                assert!(
                    f.abs() > 0.05,
                    "{name}: factor {i} = {f} should be far from 0"
                );
            }
        }
        for frame in [JacobianFrame::Space, JacobianFrame::Body] {
            let r = spatial_report(&robot, &theta, frame).unwrap();
            assert_eq!(r.rank(), 5, "{name} {frame:?}");
            assert!(r.is_singular());
            assert_eq!(r.yoshikawa(), 0.0, "{name} {frame:?}");
            assert_eq!(r.condition_number(), f64::INFINITY, "{name} {frame:?}");
            assert_eq!(r.isotropy(), 0.0, "{name} {frame:?}");
            // One twist the tool cannot perform, one joint motion the tool does not feel.
            assert_eq!(r.singular_directions.len(), 1);
            assert_eq!(r.joint_null_directions.len(), 1);
            let u = r.singular_directions[0];
            assert_relative_eq!(u.norm(), 1.0, epsilon = 1e-12);
            assert!(
                (r.jacobian.transpose() * u).amax() < 1e-12,
                "{name}: Jᵀu = 0"
            );
            let n = &r.joint_null_directions[0];
            assert_relative_eq!(n.norm(), 1.0, epsilon = 1e-12);
            assert!((&r.jacobian * n).amax() < 1e-12, "{name}: J n = 0");
            // The tiniest singular value is really tiny, and counted as exactly zero.
            assert!(r.full.singular_values[5] < 1e-14, "{name}");
            assert_eq!(r.full.effective_singular_values()[5], 0.0);
        }
    }
    // What each singular direction means, in the space frame.
    let singular = |name: &str| {
        let theta = ur5_singularities()
            .into_iter()
            .find(|(n, _)| *n == name)
            .unwrap()
            .1;
        spatial_report(&robot, &theta, JacobianFrame::Space).unwrap()
    };
    // Wrist: joints 2, 3, 4, 6 about parallel axes; the joint motion that cancels involves only them.
    let wrist = singular("wrist");
    let n = &wrist.joint_null_directions[0];
    assert!(n[0].abs() < 1e-12 && n[4].abs() < 1e-12, "{n}");
    // Shoulder: the wrist centre (where axes 5 and 6 meet, the home point of joint 6) is in the
    // plane x = 0 (θ₁ = 0), W₁ beside axis 1, and no joint can move it along axis 2 (y): its
    // velocity for the space twist [ω; v] of each joint is v + ω × p.
    let shoulder = singular("shoulder");
    let theta = &ur5_singularities()[0].1;
    let state = rbot_core::kinematics::chain_state(&robot, theta).unwrap();
    let wrist_centre = state.joint_points[5];
    assert_relative_eq!(wrist_centre.x, 0.0, epsilon = 1e-14);
    assert_relative_eq!(wrist_centre.y, W1, epsilon = 1e-14);
    assert!(wrist_centre.z > H1, "above the shoulder: {wrist_centre}");
    for c in 0..6 {
        let col = shoulder.jacobian.column(c);
        let (w, v) = (
            Vector3::new(col[0], col[1], col[2]),
            Vector3::new(col[3], col[4], col[5]),
        );
        let velocity = v + w.cross(&wrist_centre);
        assert!(velocity.y.abs() < 1e-14, "joint {} moves it along y", c + 1);
    }
}

#[test]
fn ur5_determinant_is_the_product_of_the_three_factors() {
    // |det J| = L₁ L₂ |sin θ₃ sin θ₅ · shoulder term|, the same for Jˢ and Jᵇ (det Ad_T = 1).
    let robot = ur5();
    for theta in [
        generic_ur5(),
        dv(&[-1.0, 0.4, -2.1, 2.5, -0.3, 1.7]),
        dv(&[2.0, -2.0, 0.5, 0.1, 2.8, -0.9]),
    ] {
        let [s3, s5, shoulder] = ur5_factors(&theta);
        let expected = (L1 * L2 * s3 * s5 * shoulder).abs();
        let j = jacobian_dmatrix(&jacobian_space(&robot, &theta).unwrap());
        assert_relative_eq!(j.determinant().abs(), expected, max_relative = 1e-10);
        let r = spatial_report(&robot, &theta, JacobianFrame::Body).unwrap();
        assert_relative_eq!(r.yoshikawa(), expected, max_relative = 1e-10);
    }
}

#[test]
fn ellipsoid_axes_are_eigenvectors_of_b_bt_and_right_handed() {
    for (robot, theta) in [
        (ur5(), generic_ur5()),
        (seven_r(), dv(&[0.3, 0.7, -0.4, -1.2, 0.5, 0.9, -0.2])),
    ] {
        for frame in [JacobianFrame::Space, JacobianFrame::Body] {
            let r = spatial_report(&robot, &theta, frame).unwrap();
            for (b, m) in blocks(&r) {
                let a = &b * b.transpose();
                let rot = m.velocity.rotation;
                assert_relative_eq!(rot.transpose() * rot, Matrix3::identity(), epsilon = 1e-12);
                assert_relative_eq!(rot.determinant(), 1.0, epsilon = 1e-12);
                for (i, axis) in m.velocity.axes().iter().enumerate() {
                    let s = m.velocity.semi_axes[i];
                    assert_relative_eq!(a * axis, axis * (s * s), epsilon = 1e-12);
                    assert_relative_eq!(m.force.semi_axes[i], 1.0 / s, max_relative = 1e-12);
                }
                assert_eq!(m.force.rotation, rot, "force and velocity share their axes");
                assert!(m.velocity.semi_axes[0] >= m.velocity.semi_axes[1]);
                assert!(m.velocity.semi_axes[1] >= m.velocity.semi_axes[2]);
                // w = σ₁σ₂σ₃ = √det(B Bᵀ) away from singularities.
                assert_relative_eq!(m.yoshikawa, a.determinant().sqrt(), max_relative = 1e-10);
                assert_relative_eq!(m.velocity.shape_matrix().unwrap(), a, epsilon = 1e-12);
            }
        }
    }
}

#[test]
fn body_blocks_are_the_space_blocks_seen_from_the_tool() {
    let robot = ur5();
    let theta = generic_ur5();
    let s = spatial_report(&robot, &theta, JacobianFrame::Space).unwrap();
    let b = spatial_report(&robot, &theta, JacobianFrame::Body).unwrap();
    let rot = s.tool.fixed_view::<3, 3>(0, 0).into_owned();
    for (space, body) in [(s.linear, b.linear), (s.angular, b.angular)] {
        assert_relative_eq!(space.singular_values, body.singular_values, epsilon = 1e-12);
        assert_relative_eq!(
            body.velocity.rotated(&rot).shape_matrix().unwrap(),
            space.velocity.shape_matrix().unwrap(),
            epsilon = 1e-12
        );
    }
    // The whole-Jacobian measures differ between frames (Ad_T is not orthogonal), the rank does not.
    assert_eq!(s.rank(), b.rank());
    assert!(
        (s.yoshikawa() - b.yoshikawa()).abs() < 1e-12,
        "det Ad_T = 1"
    );
}

#[test]
fn seven_dof_arm_has_one_self_motion() {
    let robot = seven_r();
    let theta = dv(&[0.3, 0.7, -0.4, -1.2, 0.5, 0.9, -0.2]);
    for frame in [JacobianFrame::Space, JacobianFrame::Body] {
        let r = spatial_report(&robot, &theta, frame).unwrap();
        assert_eq!(r.rank(), 6);
        assert!(!r.is_singular());
        assert!(r.yoshikawa() > 0.0 && r.condition_number().is_finite());
        assert!(r.singular_directions.is_empty());
        assert_eq!(r.joint_null_directions.len(), 1);
        let n = &r.joint_null_directions[0];
        assert_relative_eq!(n.norm(), 1.0, epsilon = 1e-12);
        assert!(
            (&r.jacobian * n).amax() < 1e-12,
            "a self-motion does not move the tool"
        );
    }
    // Stretched straight up (θ = 0) it is singular: the null space grows.
    let r = spatial_report(&robot, &robot.zero(), JacobianFrame::Space).unwrap();
    assert!(r.is_singular());
    assert_eq!(r.yoshikawa(), 0.0);
    assert_eq!(r.joint_null_directions.len(), 7 - r.rank());
    assert_eq!(r.singular_directions.len(), 6 - r.rank());
}

#[test]
fn mesh_vertices_satisfy_the_ellipsoid_equation() {
    let robot = ur5();
    let theta = generic_ur5();
    let r = spatial_report(&robot, &theta, JacobianFrame::Space).unwrap();
    let centre = Vector3::new(r.tool[(0, 3)], r.tool[(1, 3)], r.tool[(2, 3)]);
    for (b, m) in blocks(&r) {
        let a_inv = (&b * b.transpose()).try_inverse().unwrap();
        let (vertices, triangles) = ellipsoid_mesh(&m.velocity, &centre, 12, 24);
        assert_eq!(vertices.len(), 2 + 11 * 24);
        assert_eq!(triangles.len(), 2 * 11 * 24);
        for x in &vertices {
            let d = x - centre;
            assert_relative_eq!((d.transpose() * a_inv * d)[0], 1.0, epsilon = 1e-10);
        }
        let count = u32::try_from(vertices.len()).unwrap();
        assert!(triangles.iter().flatten().all(|&i| i < count));
        // Counter-clockwise from outside: each face's normal points away from the centre.
        for t in &triangles {
            let [p, q, s] = t.map(|i| vertices[i as usize] - centre);
            let normal = (q - p).cross(&(s - p));
            assert!(normal.dot(&(p + q + s)) > 0.0, "inward face {t:?}");
        }
    }
}

#[test]
fn mesh_sizes_are_clamped_and_degenerate_ellipsoids_stay_finite() {
    let round = Ellipsoid3 {
        semi_axes: Vector3::new(1.0, 1.0, 1.0),
        rotation: Matrix3::identity(),
    };
    let (v, t) = ellipsoid_mesh(&round, &Vector3::zeros(), 0, 0);
    assert_eq!((v.len(), t.len()), (2 + 3, 2 * 3));
    let (v, t) = ellipsoid_mesh(&round, &Vector3::zeros(), usize::MAX, usize::MAX);
    assert_eq!(
        (v.len(), t.len()),
        (
            2 + (MAX_MESH_RINGS - 1) * MAX_MESH_SEGMENTS,
            2 * (MAX_MESH_RINGS - 1) * MAX_MESH_SEGMENTS
        )
    );
    // The flat linear ellipsoid of a planar arm is a disc in the plane z = 0.
    let arm = planar_3r([1.0, 0.8, 0.5]);
    let r = spatial_report(&arm, &dv(&[0.3, 0.9, -0.4]), JacobianFrame::Space).unwrap();
    let (v, _) = ellipsoid_mesh(&r.linear.velocity, &Vector3::new(0.0, 0.0, 2.0), 8, 16);
    assert!(v.iter().all(|p| p.iter().all(|x| x.is_finite())));
    assert!(v.iter().all(|p| (p.z - 2.0).abs() < 1e-12), "a flat disc");
    // Its angular ellipsoid (rank 1) is a segment along z; its force ellipsoid is unbounded but
    // drawn finite.
    let (v, _) = ellipsoid_mesh(&r.angular.velocity, &Vector3::zeros(), 8, 16);
    assert!(v.iter().all(|p| p.x.abs() < 1e-12 && p.y.abs() < 1e-12));
    let (v, _) = ellipsoid_mesh(&r.angular.force, &Vector3::zeros(), 8, 16);
    assert!(v.iter().all(|p| p.iter().all(|x| x.is_finite())));
    // A point, NaN semi-axes: finite; a NaN centre: nothing to draw.
    let odd = Ellipsoid3 {
        semi_axes: Vector3::new(f64::NAN, 0.0, f64::INFINITY),
        rotation: Matrix3::identity(),
    };
    let (v, _) = ellipsoid_mesh(&odd, &Vector3::zeros(), 8, 16);
    assert!(v.iter().all(|p| p.iter().all(|x| x.is_finite())));
    let (v, t) = ellipsoid_mesh(&round, &Vector3::new(f64::NAN, 0.0, 0.0), 8, 16);
    assert!(v.is_empty() && t.is_empty());
}

#[test]
fn resolved_rate_produces_the_twist_at_regular_configurations() {
    let v = Vector6::new(0.1, -0.2, 0.3, 0.05, 0.1, -0.15);
    // UR5: square and invertible, so θ̇ = J⁻¹ V.
    let j = jacobian_space(&ur5(), &generic_ur5()).unwrap();
    let rr = resolved_rate(&j, &v, 0.0);
    assert!((&j * &rr.theta_dot - v).amax() < 1e-12);
    assert!(rr.residual.amax() < 1e-12);
    let direct = jacobian_dmatrix(&j)
        .lu()
        .solve(&DVector::from_column_slice(v.as_slice()));
    assert_relative_eq!(rr.theta_dot, direct.unwrap(), epsilon = 1e-10);
    assert_eq!(rr.max_joint_speed, rr.theta_dot.amax());
    // 7R: any of infinitely many θ̇ would do; the pseudo-inverse gives the one with no self-motion.
    let robot = seven_r();
    let theta = dv(&[0.3, 0.7, -0.4, -1.2, 0.5, 0.9, -0.2]);
    let r = spatial_report(&robot, &theta, JacobianFrame::Space).unwrap();
    let rr = resolved_rate(&r.jacobian, &v, 0.0);
    assert!((&r.jacobian * &rr.theta_dot - v).amax() < 1e-12);
    assert!(rr.theta_dot.dot(&r.joint_null_directions[0]).abs() < 1e-12);
    // Damping costs a residual but never increases the speed.
    let damped = resolved_rate(&r.jacobian, &v, 0.1);
    assert!(damped.residual.norm() > 1e-6);
    assert!(damped.theta_dot.norm() < rr.theta_dot.norm());
    // Odd input: no joints; a non-finite twist.
    let none = resolved_rate(&Matrix6xX::zeros(0), &v, 0.0);
    assert!(none.theta_dot.is_empty() && none.max_joint_speed == 0.0 && none.residual == v);
    let bad = resolved_rate(&j, &Vector6::repeat(f64::NAN), 0.0);
    assert!(
        bad.max_joint_speed.is_nan(),
        "non-finite input is visibly NaN"
    );
}

#[test]
fn joint_speeds_blow_up_approaching_the_elbow_singularity_unless_damped() {
    let robot = ur5();
    let elbow = ur5_singularities()
        .into_iter()
        .find(|(n, _)| *n == "elbow")
        .unwrap()
        .1;
    // Ask for the one twist the stretched arm cannot make.
    let at = spatial_report(&robot, &elbow, JacobianFrame::Space).unwrap();
    let v = at.singular_directions[0];
    let lambda = 0.05;
    let mut previous = 0.0;
    for k in 1..=8 {
        let mut theta = elbow.clone();
        theta[2] = 10f64.powi(-k);
        let j = jacobian_space(&robot, &theta).unwrap();
        let free = resolved_rate(&j, &v, 0.0);
        // σ_min ∝ θ₃, so the speed grows tenfold per step.
        assert!(free.max_joint_speed > 5.0 * previous, "k = {k}");
        assert!(free.residual.amax() < 1e-6, "still reachable at k = {k}");
        previous = free.max_joint_speed;
        let damped = resolved_rate(&j, &v, lambda);
        assert!(damped.max_joint_speed <= v.norm() / (2.0 * lambda) * (1.0 + 1e-12));
        assert!(damped.theta_dot.iter().all(|x| x.is_finite()));
    }
    assert!(previous > 1e6, "without damping: {previous} rad/s");
    // At the singularity itself the pseudo-inverse drops the unreachable twist.
    let j = jacobian_space(&robot, &elbow).unwrap();
    let stuck = resolved_rate(&j, &v, 0.0);
    assert!(stuck.max_joint_speed < 1e-9, "{}", stuck.max_joint_speed);
    assert_relative_eq!(stuck.residual, v, epsilon = 1e-9);
    // Tiny damping does not amplify the rounding noise left in the zero singular value either.
    let barely = resolved_rate(&j, &v, 1e-20);
    assert!(barely.max_joint_speed < 1e-9, "{}", barely.max_joint_speed);
}

#[test]
fn bad_configurations_are_errors() {
    let robot = ur5();
    assert!(matches!(
        spatial_report(&robot, &dv(&[0.0; 5]), JacobianFrame::Space),
        Err(ManipulabilityError::Robot(_))
    ));
    let mut theta = generic_ur5();
    theta[3] = f64::NAN;
    assert!(matches!(
        spatial_report(&robot, &theta, JacobianFrame::Body),
        Err(ManipulabilityError::Robot(_))
    ));
}
