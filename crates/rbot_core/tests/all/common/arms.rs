//! The arms the spatial manipulability tests use, built here from their axes (independently of
//! `robot::presets`): the UR5 of Modern Robotics Example 4.5, a 7R arm with alternating axes and
//! planar 3R arms. Shared by `manipulability_3d.rs` and `manipulability_3d_properties.rs`.

use nalgebra::{Matrix4, Vector3};
use rbot_core::robot::{JointKind, Robot};

/// The UR5's dimensions of Example 4.5 (m): W₁, W₂ offsets along y, L₁, L₂ the upper arm and
/// forearm, H₁, H₂ heights.
pub const W1: f64 = 0.109;
/// W₂ (see [`W1`]).
pub const W2: f64 = 0.082;
/// L₁ (see [`W1`]).
pub const L1: f64 = 0.425;
/// L₂ (see [`W1`]).
pub const L2: f64 = 0.392;
/// H₁ (see [`W1`]).
pub const H1: f64 = 0.089;
/// H₂ (see [`W1`]).
pub const H2: f64 = 0.095;

/// The UR5 of Modern Robotics Example 4.5: at home the arm points along x, joint 1 about z, joints
/// 2–4 about y, joint 5 about −z and joint 6 about y; M = [[−1, 0, 0, L₁+L₂], [0, 0, 1, W₁+W₂],
/// [0, 1, 0, H₁−H₂]].
pub fn ur5() -> Robot {
    let r = JointKind::Revolute;
    let axes = [
        (r, Vector3::z(), Vector3::zeros()),
        (r, Vector3::y(), Vector3::new(0.0, 0.0, H1)),
        (r, Vector3::y(), Vector3::new(L1, 0.0, H1)),
        (r, Vector3::y(), Vector3::new(L1 + L2, 0.0, H1)),
        (r, -Vector3::z(), Vector3::new(L1 + L2, W1, H1)),
        (r, Vector3::y(), Vector3::new(L1 + L2, W1, H1 - H2)),
    ];
    let m = Matrix4::new(
        -1.0,
        0.0,
        0.0,
        L1 + L2,
        0.0,
        0.0,
        1.0,
        W1 + W2,
        0.0,
        1.0,
        0.0,
        H1 - H2,
        0.0,
        0.0,
        0.0,
        1.0,
    );
    Robot::from_axes("UR5", &axes, m).expect("the UR5 of Example 4.5 is a valid robot")
}

/// A 7R arm with alternating z and y axes (shoulder, elbow and wrist like a KUKA iiwa).
pub fn seven_r() -> Robot {
    let r = JointKind::Revolute;
    let axes = [
        (r, Vector3::z(), Vector3::zeros()),
        (r, Vector3::y(), Vector3::new(0.0, 0.0, 0.34)),
        (r, Vector3::z(), Vector3::new(0.0, 0.0, 0.34)),
        (r, -Vector3::y(), Vector3::new(0.0, 0.0, 0.74)),
        (r, Vector3::z(), Vector3::new(0.0, 0.0, 0.74)),
        (r, Vector3::y(), Vector3::new(0.0, 0.0, 1.14)),
        (r, Vector3::z(), Vector3::new(0.0, 0.0, 1.14)),
    ];
    let mut m = Matrix4::identity();
    m[(2, 3)] = 1.266;
    Robot::from_axes("7R", &axes, m).expect("a valid 7R arm")
}

/// A planar 3R arm in the xy plane (axes along z) with these link lengths.
pub fn planar_3r(lengths: [f64; 3]) -> Robot {
    let r = JointKind::Revolute;
    let axes = [
        (r, Vector3::z(), Vector3::zeros()),
        (r, Vector3::z(), Vector3::new(lengths[0], 0.0, 0.0)),
        (
            r,
            Vector3::z(),
            Vector3::new(lengths[0] + lengths[1], 0.0, 0.0),
        ),
    ];
    let mut m = Matrix4::identity();
    m[(0, 3)] = lengths.iter().sum();
    Robot::from_axes("3R", &axes, m).expect("a valid planar 3R arm")
}
