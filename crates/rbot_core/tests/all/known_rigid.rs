//! Known values of the rigid-body modules, derived by hand or taken from the examples in the Modern
//! Robotics library's documentation (quoted to 8 digits there), run natively and in the browser.

#![allow(
    clippy::float_cmp,
    reason = "exact zeros and identities are the contract under test"
)]

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use std::f64::consts::{FRAC_PI_2, PI};

use approx::assert_relative_eq;
use nalgebra::{Matrix3, Matrix4, Matrix6, Vector3, Vector6};
use rbot_core::mr;
use rbot_core::rotation::{
    Axis, AxisAngle, ElementaryRotation, EulerOrder, Frame, LockedCombination, compose,
    compose_steps, distance_to_singularity, euler_to_matrix, matrix_to_euler, quaternion_pair, rx,
    rz,
};
use rbot_core::screw::{Pitch, Twist, Wrench, reciprocal_product};
use rbot_core::se3;
use rbot_core::so3::{self, LogBranch, NotRotation};

/// Rodrigues with ω = ẑ, θ = π/2: sin θ = 1, 1 − cos θ = 1, [ẑ] = [[0,−1,0],[1,0,0],[0,0,0]],
/// [ẑ]² = diag(−1, −1, 0), so R = I + [ẑ] + [ẑ]² = [[0,−1,0],[1,0,0],[0,0,1]].
#[test]
fn quarter_turn_about_z() {
    let r = so3::exp(&(Vector3::z() * FRAC_PI_2));
    let expected = Matrix3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    assert_relative_eq!(r, expected, epsilon = 1e-15);
    assert_relative_eq!(
        mr::matrix_exp3(&so3::hat(&(Vector3::z() * FRAC_PI_2))),
        expected,
        epsilon = 1e-15
    );
}

/// MR's MatrixExp3 example: [ωθ] = [[0,−3,2],[3,0,−1],[−2,1,0]].
#[test]
fn mr_matrix_exp3_example() {
    let so3mat = Matrix3::new(0.0, -3.0, 2.0, 3.0, 0.0, -1.0, -2.0, 1.0, 0.0);
    let expected = Matrix3::new(
        -0.694_920_56,
        0.713_520_99,
        0.089_292_86,
        -0.192_006_97,
        -0.303_785_04,
        0.933_192_35,
        0.692_978_17,
        0.631_349_7,
        0.348_107_48,
    );
    assert_relative_eq!(mr::matrix_exp3(&so3mat), expected, epsilon = 1e-8);
}

/// The cyclic permutation x→y→z→x is a rotation by 2π/3 about (1,1,1)/√3, so every entry of ωθ is
/// (2π/3)/√3 = 1.20919958 (MR's MatrixLog3 example).
#[test]
fn mr_matrix_log3_example() {
    let r = Matrix3::new(0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    let a = 2.0 * PI / 3.0 / 3f64.sqrt();
    assert_relative_eq!(so3::log(&r), Vector3::repeat(a), epsilon = 1e-14);
    let expected = Matrix3::new(0.0, -a, a, a, 0.0, -a, -a, a, 0.0);
    assert_relative_eq!(mr::matrix_log3(&r), expected, epsilon = 1e-14);
    let (axis, theta) = mr::axis_ang3(&Vector3::new(1.0, 2.0, 3.0));
    assert_relative_eq!(theta, 14f64.sqrt(), epsilon = 1e-15);
    assert_relative_eq!(
        axis,
        Vector3::new(1.0, 2.0, 3.0) / 14f64.sqrt(),
        epsilon = 1e-15
    );
}

/// diag(1, −1, −1) = Rx(π): tr = −1 so cos θ = −1, θ = π; the axis is ±x (the skew part is zero,
/// the symmetric part (R + I)/2 = diag(1, 0, 0) = x xᵀ).
#[test]
fn half_turn_about_x_has_a_true_log() {
    let r = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0));
    assert!(so3::check_rotation(&r).is_ok());
    let d = so3::log_details(&r);
    assert_eq!(d.theta, PI);
    assert_eq!(d.branch, LogBranch::NearPi);
    assert_eq!(d.trace, -1.0);
    let axis = d.axis.unwrap();
    assert_relative_eq!(axis.x.abs(), 1.0, epsilon = 1e-15);
    assert_relative_eq!(so3::exp(&d.omega_theta), r, epsilon = 1e-15);
    assert!(mr::matrix_log3(&r).norm() > 4.0, "never a zero matrix");
}

/// The notes' lab matrix diag(1, −1, 0) has det 0: rejected as singular, with a message saying so.
#[test]
fn the_lab_matrix_is_singular() {
    let m = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 0.0));
    let e = so3::check_rotation(&m).unwrap_err();
    assert_eq!(e, NotRotation::Singular { det: 0.0 });
    assert!(e.to_string().contains("singular"), "{e}");
    assert!(!mr::test_if_so3(&m));
    assert_eq!(mr::distance_to_so3(&m), f64::INFINITY);
    let r =
        so3::check_rotation(&Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0))).unwrap_err();
    assert!(r.to_string().contains("reflection"), "{r}");
    let n = so3::check_rotation(&(Matrix3::identity() * 2.0)).unwrap_err();
    assert!(matches!(n, NotRotation::NotOrthogonal { .. }), "{n}");
}

/// A 1e-7 rad rotation: MR's code returns I below NearZero; ours keeps R ≈ I + [ω].
#[test]
fn tiny_rotation_is_not_dropped() {
    let r = mr::matrix_exp3(&so3::hat(&Vector3::new(0.0, 1e-7, 0.0)));
    assert_relative_eq!(r[(0, 2)], 1e-7, max_relative = 1e-12);
    assert_relative_eq!(so3::log(&r).y, 1e-7, max_relative = 1e-12);
}

fn mr_t() -> Matrix4<f64> {
    Matrix4::new(
        1.0, 0.0, 0.0, 0.0, //
        0.0, 0.0, -1.0, 0.0, //
        0.0, 1.0, 0.0, 3.0, //
        0.0, 0.0, 0.0, 1.0,
    )
}

/// MR's MatrixExp6 / MatrixLog6 examples: a quarter turn about x with v = (0, 1.5, 1.5)·(π/2)
/// (angles quoted as 1.5708 and 2.3562 in the docs, so compare to 1e-4 there).
#[test]
#[allow(
    clippy::approx_constant,
    reason = "the docs' example is quoted with π/2 rounded to 1.5708"
)]
fn mr_matrix_exp6_and_log6_examples() {
    let se3mat = Matrix4::new(
        0.0, 0.0, 0.0, 0.0, //
        0.0, 0.0, -1.5708, 2.3562, //
        0.0, 1.5708, 0.0, 2.3562, //
        0.0, 0.0, 0.0, 0.0,
    );
    assert_relative_eq!(mr::matrix_exp6(&se3mat), mr_t(), epsilon = 1e-4);
    let exact = Vector6::new(FRAC_PI_2, 0.0, 0.0, 0.0, 1.5 * FRAC_PI_2, 1.5 * FRAC_PI_2);
    assert_relative_eq!(se3::log(&mr_t()), exact, epsilon = 1e-14);
    assert_relative_eq!(mr::matrix_log6(&mr_t()), se3::hat(&exact), epsilon = 1e-14);
    assert_relative_eq!(mr::se3_to_vec(&mr::vec_to_se3(&exact)), exact);
}

/// MR's TransInv and Adjoint examples for the same T (R = Rx(π/2), p = (0, 0, 3)).
#[test]
fn mr_trans_inv_and_adjoint_examples() {
    let inv = Matrix4::new(
        1.0, 0.0, 0.0, 0.0, //
        0.0, 0.0, 1.0, -3.0, //
        0.0, -1.0, 0.0, 0.0, //
        0.0, 0.0, 0.0, 1.0,
    );
    assert_eq!(mr::trans_inv(&mr_t()), inv);
    let ad = Matrix6::from_row_slice(&[
        1.0, 0.0, 0.0, 0.0, 0.0, 0.0, //
        0.0, 0.0, -1.0, 0.0, 0.0, 0.0, //
        0.0, 1.0, 0.0, 0.0, 0.0, 0.0, //
        0.0, 0.0, 3.0, 1.0, 0.0, 0.0, //
        3.0, 0.0, 0.0, 0.0, 0.0, -1.0, //
        0.0, 0.0, 0.0, 0.0, 1.0, 0.0,
    ]);
    assert_eq!(mr::adjoint(&mr_t()), ad);
    let (r, p) = mr::trans_to_rp(&mr_t());
    assert_eq!(mr::rp_to_trans(&r, &p), mr_t());
    assert_eq!(mr::rot_inv(&r), r.transpose());
}

/// MR's ad example: V = (1, 2, 3, 4, 5, 6) gives [[ [ω], 0 ], [ [v], [ω] ]].
#[test]
fn small_adjoint_example() {
    let ad = Matrix6::from_row_slice(&[
        0.0, -3.0, 2.0, 0.0, 0.0, 0.0, //
        3.0, 0.0, -1.0, 0.0, 0.0, 0.0, //
        -2.0, 1.0, 0.0, 0.0, 0.0, 0.0, //
        0.0, -6.0, 5.0, 0.0, -3.0, 2.0, //
        6.0, 0.0, -4.0, 3.0, 0.0, -1.0, //
        -5.0, 4.0, 0.0, -2.0, 1.0, 0.0,
    ]);
    assert_eq!(
        se3::small_adjoint(&Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0)),
        ad
    );
}

/// ScrewToAxis: q = (3, 0, 0), s = ẑ, h = 2: q × s = (0, −3, 0), plus h s = (0, 0, 2).
#[test]
fn screw_to_axis_example() {
    let s = mr::screw_to_axis(&Vector3::new(3.0, 0.0, 0.0), &Vector3::z(), 2.0);
    assert_eq!(s, Vector6::new(0.0, 0.0, 1.0, 0.0, -3.0, 2.0));
    let (unit, theta) = mr::axis_ang6(&Vector6::new(1.0, 0.0, 0.0, 1.0, 2.0, 3.0));
    assert_eq!(
        (unit, theta),
        (Vector6::new(1.0, 0.0, 0.0, 1.0, 2.0, 3.0), 1.0)
    );
    let t = Twist(s);
    assert_eq!(t.pitch(), Pitch::Finite(2.0));
    assert_eq!(t.magnitude(), 1.0);
}

/// MR's ProjectToSO3, DistanceToSO3 and DistanceToSE3 examples.
#[test]
fn mr_projection_and_distance_examples() {
    let m = Matrix3::new(
        0.675, 0.150, 0.720, 0.370, 0.771, -0.511, -0.630, 0.619, 0.472,
    );
    let expected = Matrix3::new(
        0.679_011_36,
        0.148_945_16,
        0.718_859_45,
        0.373_207_08,
        0.773_195_84,
        -0.512_722_79,
        -0.632_186_72,
        0.616_428_04,
        0.469_421_37,
    );
    assert_relative_eq!(mr::project_to_so3(&m), expected, epsilon = 1e-8);
    let d = Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.1, -0.95, 0.0, 1.0, 0.1);
    assert_relative_eq!(mr::distance_to_so3(&d), 0.088_352_985, epsilon = 1e-8);
    assert!(!mr::test_if_so3(&d));
    let t = Matrix4::new(
        1.0, 0.0, 0.0, 1.2, //
        0.0, 0.1, -0.95, 1.5, //
        0.0, 1.0, 0.1, -0.9, //
        0.0, 0.0, 0.1, 0.98,
    );
    assert_relative_eq!(mr::distance_to_se3(&t), 0.134_930_537, epsilon = 1e-8);
    assert!(!mr::test_if_se3(&t));
    assert!(mr::test_if_se3(&mr::project_to_se3(&t)));
}

/// A half turn about the vertical line through (1, 0, 0) takes the origin to (2, 0, 0); with pitch
/// 0.5 it also rises by 0.5 π.
#[test]
fn screw_motion_about_an_offset_axis() {
    let s = Twist::from_axis(&Vector3::x(), &Vector3::z(), 0.5).unwrap();
    let t = s.exp(PI);
    assert_relative_eq!(
        se3::transform_point(&t, &Vector3::zeros()),
        Vector3::new(2.0, 0.0, 0.5 * PI),
        epsilon = 1e-15
    );
    assert_relative_eq!(
        se3::transform_vector(&t, &Vector3::x()),
        -Vector3::x(),
        epsilon = 1e-15
    );
}

/// A force ẑ along the line x = 1 has moment (1,0,0) × ẑ = (0, −1, 0). On a spin about the z axis
/// through the origin (ω = ẑ, v = 0) its power is m·ω + f·v = 0 + 0: the screws are reciprocal. A
/// couple ẑ on the same spin delivers power 1.
#[test]
fn reciprocal_screws() {
    let spin = Twist::new(Vector3::z(), Vector3::zeros());
    let push = Wrench::new(Vector3::new(0.0, -1.0, 0.0), Vector3::z());
    assert_eq!(reciprocal_product(&spin, &push), 0.0);
    let couple = Wrench::new(Vector3::z(), Vector3::zeros());
    assert_eq!(couple.power(&spin), 1.0);
    assert_eq!(couple.pitch(), Pitch::Infinite);
}

/// Rz(π/2) in ZYX is yaw π/2, pitch 0, roll 0 (or the other branch (−π/2, π, π)); XYZ of the same
/// matrix: a rotation about z only is (0, 0, π/2).
#[test]
fn euler_angles_of_a_quarter_turn_about_z() {
    let r = rz(FRAC_PI_2);
    let d = matrix_to_euler(EulerOrder::Zyx, &r);
    let s = d.solutions();
    assert_relative_eq!(s[0][0], FRAC_PI_2, epsilon = 1e-15);
    assert_relative_eq!(s[0][1], 0.0, epsilon = 1e-15);
    assert_relative_eq!(s[1][0], -FRAC_PI_2, epsilon = 1e-15);
    assert_relative_eq!(s[1][1], PI, epsilon = 1e-15);
    let xyz = matrix_to_euler(EulerOrder::Xyz, &r).solutions()[0];
    assert_relative_eq!(xyz[2], FRAC_PI_2, epsilon = 1e-15);
    // ZYZ: β = 0 is the gimbal lock, α + γ = π/2.
    let lock = *matrix_to_euler(EulerOrder::Zyz, &r).gimbal_lock().unwrap();
    assert_eq!(lock.combination, LockedCombination::Sum);
    assert_relative_eq!(lock.value, FRAC_PI_2, epsilon = 1e-15);
    assert_eq!(distance_to_singularity(EulerOrder::Zyx, &r), FRAC_PI_2);
}

/// Pitch ±π/2 locks ZYX: Rz(a)Ry(π/2)Rx(c) = Rz(a − c)Ry(π/2) (roll turns about the same line as
/// yaw but in the opposite sense), and Rz(a)Ry(−π/2)Rx(c) = Rz(a + c)Ry(−π/2).
#[test]
fn zyx_gimbal_lock_at_pitch_plus_minus_half_pi() {
    let up = matrix_to_euler(
        EulerOrder::Zyx,
        &euler_to_matrix(EulerOrder::Zyx, [0.5, FRAC_PI_2, 0.2]),
    );
    let lock = up.gimbal_lock().unwrap();
    assert_eq!(
        (lock.middle, lock.combination),
        (FRAC_PI_2, LockedCombination::Difference)
    );
    assert_relative_eq!(lock.value, 0.3, epsilon = 1e-15);
    let down = matrix_to_euler(
        EulerOrder::Zyx,
        &euler_to_matrix(EulerOrder::Zyx, [0.5, -FRAC_PI_2, 0.2]),
    );
    let lock = down.gimbal_lock().unwrap();
    assert_eq!(
        (lock.middle, lock.combination),
        (-FRAC_PI_2, LockedCombination::Sum)
    );
    assert_relative_eq!(lock.value, 0.7, epsilon = 1e-15);
    assert_eq!(down.solutions(), vec![[lock.value, -FRAC_PI_2, 0.0]]);
}

/// Rx(π/2) has q = (cos π/4, sin π/4, 0, 0) and −q.
#[test]
fn quaternion_of_a_quarter_turn_about_x() {
    let [q, n] = quaternion_pair(&rx(FRAC_PI_2));
    let h = std::f64::consts::FRAC_1_SQRT_2;
    for (a, b) in q.iter().zip([h, h, 0.0, 0.0]) {
        assert_relative_eq!(*a, b, epsilon = 1e-15);
    }
    assert_eq!(n, q.map(|x| -x));
}

/// Fixed versus current axes: first Rz(π/2), then a quarter turn about x. About the fixed x the
/// product is Rx Rz; about the new x (which is the old y) it is Rz Rx — different matrices.
#[test]
fn fixed_and_current_axes_differ() {
    let steps = |frame| {
        [
            ElementaryRotation {
                axis: Axis::Z,
                angle: FRAC_PI_2,
                frame,
            },
            ElementaryRotation {
                axis: Axis::X,
                angle: FRAC_PI_2,
                frame,
            },
        ]
    };
    let fixed = compose(&steps(Frame::Fixed));
    let current = compose(&steps(Frame::Current));
    assert_relative_eq!(fixed, rx(FRAC_PI_2) * rz(FRAC_PI_2), epsilon = 1e-15);
    assert_relative_eq!(current, rz(FRAC_PI_2) * rx(FRAC_PI_2), epsilon = 1e-15);
    assert!((fixed - current).norm() > 1.0);
    // The body x axis after both steps about current axes: Rz Rx maps x to Rz x = y.
    assert_relative_eq!(current * Vector3::x(), Vector3::y(), epsilon = 1e-15);
    assert_eq!(compose_steps(&steps(Frame::Current)).len(), 3);
    let aa = AxisAngle::from_matrix(&current).unwrap();
    assert_relative_eq!(aa.to_matrix(), current, epsilon = 1e-15);
    assert_relative_eq!(aa.angle, 2.0 * PI / 3.0, epsilon = 1e-15);
}
