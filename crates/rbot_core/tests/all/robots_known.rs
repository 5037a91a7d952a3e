//! Known values of the preset robots and the URDF reader, run natively and in the browser:
//! forward kinematics against an independent product of joint motions, Jacobians against finite
//! differences, hand-derived poses (each derivation in a comment), the UR5 of Modern Robotics
//! Example 4.5, the Panda against its Denavit–Hartenberg chain, every preset's URDF file against the
//! preset, the URDF rules, and malformed files that must give a named error.

#![allow(
    clippy::float_cmp,
    reason = "exact zeros and copies of constants are the contract under test"
)]

use crate::common;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use std::f64::consts::{FRAC_PI_2, PI};

use common::SplitMix64;
use common::robots;
use nalgebra::{DVector, Matrix3, Matrix4, Rotation3, Vector3, Vector6};
use rbot_core::kinematics::{fk_space, jacobian_space};
use rbot_core::robot::presets::{self, Preset};
use rbot_core::robot::{JointKind, MAX_JOINTS, Robot, Shape};
use rbot_core::se3;
use rbot_core::urdf::{self, MAX_URDF_BYTES, UrdfError};

fn theta(values: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(values)
}

fn pose(robot: &Robot, values: &[f64]) -> Matrix4<f64> {
    fk_space(robot, &theta(values)).expect("a configuration of the right length")
}

fn transform(r: Matrix3<f64>, p: [f64; 3]) -> Matrix4<f64> {
    se3::from_parts(&r, &Vector3::from(p))
}

fn rot(axis: Vector3<f64>, angle: f64) -> Matrix3<f64> {
    Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle).into_inner()
}

fn assert_pose(robot: &Robot, values: &[f64], expected: &Matrix4<f64>) {
    let t = pose(robot, values);
    let err = (t - expected).norm();
    assert!(
        err < 1e-12,
        "{} at {values:?}: got {t}, expected {expected} (error {err:e})",
        robot.name()
    );
}

fn for_presets(
    seed: u64,
    samples: usize,
    check: impl Fn(&Robot, &DVector<f64>) -> Result<(), String>,
) {
    let mut rng = SplitMix64::new(seed);
    for preset in Preset::ALL {
        let robot = preset.robot();
        for k in 0..samples {
            let q = rng.configuration(&robot);
            if let Err(e) = check(&robot, &q) {
                panic!("{} sample {k} (seed {seed}): {e}", preset.id());
            }
        }
    }
}

// ───────────────────────────── presets ─────────────────────────────

#[test]
fn preset_ids_are_the_url_slugs() {
    let ids: Vec<&str> = Preset::ALL.iter().map(|p| p.id()).collect();
    assert_eq!(
        ids,
        [
            "planar_2r",
            "planar_3r",
            "elbow",
            "scara",
            "stanford",
            "ur5",
            "panda",
            "torobo_like",
            "youbot"
        ]
    );
    for preset in Preset::ALL {
        assert_eq!(Preset::from_id(preset.id()), Some(preset));
        let robot = preset.robot();
        assert_eq!(robot.name(), preset.name());
        assert!(
            !robot.description().is_empty(),
            "{} has no description",
            preset.id()
        );
        // The skeleton: a base disc, a base column up to joint 1 when it is above the base, and one
        // capsule per link.
        let column = usize::from(robot.joints()[0].point.norm() > 0.03);
        assert!(
            robot.visuals().len() > robot.dof()
                && robot.visuals().len() <= robot.dof() + 1 + column,
            "skeleton of {}",
            preset.id()
        );
    }
    assert_eq!(Preset::from_id("UR5"), None);
    assert_eq!(Preset::from_id(""), None);
    assert_eq!(Preset::from_id("ur5 "), None);
}

#[test]
fn preset_kinds_and_joint_counts() {
    let expected = [
        (Preset::Planar2R, "RR"),
        (Preset::Planar3R, "RRR"),
        (Preset::Elbow, "RRRRRR"),
        (Preset::Scara, "RRPR"),
        (Preset::Stanford, "RRPRRR"),
        (Preset::Ur5, "RRRRRR"),
        (Preset::Panda, "RRRRRRR"),
        (Preset::ToroboLike, "RRRRRRR"),
        (Preset::Youbot, "RRRRR"),
    ];
    for (preset, kinds) in expected {
        assert_eq!(preset.robot().kinds(), kinds, "{}", preset.id());
    }
}

#[test]
fn screws_match_the_joint_points() {
    for preset in Preset::ALL {
        robots::screws_match_joints(&preset.robot()).unwrap();
    }
}

#[test]
fn fk_space_equals_an_independent_product_of_joint_motions() {
    for_presets(11, 60, |robot, q| {
        robots::fk_is_rigid(robot, q)?;
        robots::fk_matches_independent_product(robot, q)
    });
}

#[test]
fn fk_body_equals_fk_space() {
    for_presets(12, 60, robots::fk_body_equals_fk_space);
}

#[test]
fn space_jacobian_matches_finite_differences() {
    for_presets(13, 20, robots::space_jacobian_matches_finite_differences);
}

#[test]
fn body_jacobian_matches_finite_differences() {
    for_presets(14, 20, robots::body_jacobian_matches_finite_differences);
}

#[test]
fn space_jacobian_is_the_adjoint_of_the_body_jacobian() {
    for_presets(15, 40, robots::space_jacobian_is_adjoint_of_body);
}

#[test]
fn ur5_screw_table_and_home_are_the_books() {
    // Modern Robotics Example 4.5, with W1 = 0.109, W2 = 0.082, L1 = 0.425, L2 = 0.392,
    // H1 = 0.089, H2 = 0.095.
    let (w1, w2, l1, l2, h1, h2) = (0.109, 0.082, 0.425, 0.392, 0.089, 0.095);
    let robot = presets::ur5();
    let table = [
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, -h1, 0.0, 0.0],
        [0.0, 1.0, 0.0, -h1, 0.0, l1],
        [0.0, 1.0, 0.0, -h1, 0.0, l1 + l2],
        [0.0, 0.0, -1.0, -w1, l1 + l2, 0.0],
        [0.0, 1.0, 0.0, h2 - h1, 0.0, l1 + l2],
    ];
    for (i, row) in table.iter().enumerate() {
        let err = (robot.space_screw(i) - Vector6::from_row_slice(row)).norm();
        assert!(
            err < 1e-15,
            "S{} = {:?}",
            i + 1,
            robot.space_screw(i).as_slice()
        );
    }
    let m = Matrix4::new(
        -1.0,
        0.0,
        0.0,
        l1 + l2,
        0.0,
        0.0,
        1.0,
        w1 + w2,
        0.0,
        1.0,
        0.0,
        h1 - h2,
        0.0,
        0.0,
        0.0,
        1.0,
    );
    assert!((robot.home() - m).norm() < 1e-15, "M = {}", robot.home());
    for j in robot.joints() {
        assert_eq!(j.limits, Some((-2.0 * PI, 2.0 * PI)), "{}", j.name);
    }
    // At home the space Jacobian is the screw table itself.
    assert_eq!(
        &jacobian_space(&robot, &robot.zero()).unwrap(),
        robot.space_screws()
    );
}

#[test]
fn ur5_at_the_books_configuration() {
    // θ2 = −π/2, θ5 = π/2, the others 0 (Modern Robotics Example 4.5), derived by hand:
    // joint 5 (ω = −z through (L1 + L2, W1)) turns the tool offset (0, W2) about that vertical line
    // by −π/2 about +z: (0, W2) → (W2, 0), so the tool is at (L1 + L2 + W2, W1, H1 − H2) with
    // R = Rz(−π/2) M_R = [[0, 0, 1], [1, 0, 0], [0, 1, 0]]. Joint 2 (ω = y through (0, 0, H1)) by
    // −π/2: Ry(−π/2) = [[0, 0, −1], [0, 1, 0], [1, 0, 0]] takes the offset from (0, 0, H1),
    // (L1 + L2 + W2, W1, −H2), to (H2, W1, L1 + L2 + W2), and R to [[0, −1, 0], [1, 0, 0], [0, 0, 1]].
    // Tool: (H2, W1, H1 + L1 + L2 + W2) = (0.095, 0.109, 0.988), the book's printed result.
    let robot = presets::ur5();
    let expected = Matrix4::new(
        0.0, -1.0, 0.0, 0.095, 1.0, 0.0, 0.0, 0.109, 0.0, 0.0, 1.0, 0.988, 0.0, 0.0, 0.0, 1.0,
    );
    assert_pose(
        &robot,
        &[0.0, -FRAC_PI_2, 0.0, 0.0, FRAC_PI_2, 0.0],
        &expected,
    );
    // θ1 = π/2 alone turns the whole arm a quarter turn about z: M → Rz(π/2) M.
    let rz = rot(Vector3::z(), FRAC_PI_2);
    let (mr, mp) = se3::parts(robot.home());
    assert_pose(
        &robot,
        &[FRAC_PI_2, 0.0, 0.0, 0.0, 0.0, 0.0],
        &se3::from_parts(&(rz * mr), &(rz * mp)),
    );
}

#[test]
fn planar_arms_at_hand_derived_poses() {
    let r2 = presets::planar_2r();
    // θ = (π/2, −π/2): link 1 points along y to (0, 1), link 2 along x: tip (0.8, 1.0), R = I.
    assert_pose(
        &r2,
        &[FRAC_PI_2, -FRAC_PI_2],
        &transform(Matrix3::identity(), [0.8, 1.0, 0.0]),
    );
    // θ = (0, π): folded back, tip at 1.0 − 0.8 = 0.2, R = Rz(π).
    assert_pose(
        &r2,
        &[0.0, PI],
        &transform(rot(Vector3::z(), PI), [0.2, 0.0, 0.0]),
    );
    // 3R with every joint at π/2: absolute angles 90°, 180°, 270°: (0, 1) + (−0.8, 0) + (0, −0.5).
    let r3 = presets::planar_3r();
    assert_pose(
        &r3,
        &[FRAC_PI_2; 3],
        &transform(rot(Vector3::z(), 1.5 * PI), [-0.8, 0.5, 0.0]),
    );
}

#[test]
fn elbow_at_hand_derived_poses() {
    let robot = presets::elbow();
    // Home: tool at (0, l1 + l2 + l3, l0) = (0, 1.0, 0.4), R = I.
    assert_pose(
        &robot,
        &[0.0; 6],
        &transform(Matrix3::identity(), [0.0, 1.0, 0.4]),
    );
    // Waist π/2 turns the arm from +y to −x: (−1.0, 0, 0.4), R = Rz(π/2).
    assert_pose(
        &robot,
        &[FRAC_PI_2, 0.0, 0.0, 0.0, 0.0, 0.0],
        &transform(rot(Vector3::z(), FRAC_PI_2), [-1.0, 0.0, 0.4]),
    );
    // Shoulder π/2 about −x through (0, 0, 0.4): Rx(−π/2) takes +y to −z, so the arm hangs down:
    // tool at (0, 0, 0.4 − 1.0), R = Rx(−π/2).
    assert_pose(
        &robot,
        &[0.0, FRAC_PI_2, 0.0, 0.0, 0.0, 0.0],
        &transform(rot(Vector3::x(), -FRAC_PI_2), [0.0, 0.0, -0.6]),
    );
    // Elbow −π/2 about −x through (0, 0.5, 0.4): Rx(π/2) takes +y to +z: the forearm and tool point
    // up from the elbow: (0, 0.5, 0.4 + 0.5), R = Rx(π/2).
    assert_pose(
        &robot,
        &[0.0, 0.0, -FRAC_PI_2, 0.0, 0.0, 0.0],
        &transform(rot(Vector3::x(), FRAC_PI_2), [0.0, 0.5, 0.9]),
    );
}

/// The point `p` lies on the axis of the zero-pitch screw `[ω; v]` iff its velocity `v + ω × p` is 0.
fn on_axis(s: &Vector6<f64>, p: &Vector3<f64>) -> bool {
    let w = Vector3::new(s[0], s[1], s[2]);
    let v = Vector3::new(s[3], s[4], s[5]);
    (v + w.cross(p)).norm() < 1e-15
}

#[test]
fn elbow_axes_intersect_where_documented() {
    let robot = presets::elbow();
    let (l0, l1, l2) = (presets::ELBOW_L0, presets::ELBOW_L1, presets::ELBOW_L2);
    let shoulder = Vector3::new(0.0, 0.0, l0);
    let wrist = Vector3::new(0.0, l1 + l2, l0);
    assert!(
        on_axis(&robot.space_screw(0), &shoulder),
        "S1 through the shoulder"
    );
    assert!(
        on_axis(&robot.space_screw(1), &shoulder),
        "S2 through the shoulder"
    );
    for i in 3..6 {
        assert!(
            on_axis(&robot.space_screw(i), &wrist),
            "S{} through the wrist",
            i + 1
        );
    }
    // S1 and S2 are not parallel, so they meet in exactly one point; so do S4, S5, S6.
    let w = |i: usize| {
        Vector3::new(
            robot.space_screw(i)[0],
            robot.space_screw(i)[1],
            robot.space_screw(i)[2],
        )
    };
    assert!(w(0).cross(&w(1)).norm() > 0.5, "S1 ∦ S2");
    assert!(
        w(3).cross(&w(4)).dot(&w(5)).abs() > 0.5,
        "wrist axes independent"
    );
    assert_eq!(w(1), w(2), "S2 ∥ S3");
    // Hence the wrist centre, carried by the tool (c = T(θ) M⁻¹ c_home), does not depend on θ4..θ6.
    let mut rng = SplitMix64::new(16);
    let m_inv = se3::inverse(robot.home());
    for _ in 0..50 {
        let mut q = rng.configuration(&robot);
        let c1 = se3::transform_point(&(fk_space(&robot, &q).unwrap() * m_inv), &wrist);
        for i in 3..6 {
            q[i] = rng.uniform(-PI, PI);
        }
        let c2 = se3::transform_point(&(fk_space(&robot, &q).unwrap() * m_inv), &wrist);
        assert!((c1 - c2).norm() < 1e-12, "wrist centre moved: {c1} → {c2}");
    }
}

#[test]
fn scara_and_stanford_at_hand_derived_poses() {
    let scara = presets::scara();
    // Home: tool at (l1 + l2, 0, h − d − t) = (0.65, 0, 0.2).
    assert_pose(
        &scara,
        &[0.0; 4],
        &transform(Matrix3::identity(), [0.65, 0.0, 0.2]),
    );
    // The quill moves down: θ3 = 0.1 lowers the tool to z = 0.1 without turning it.
    assert_pose(
        &scara,
        &[0.0, 0.0, 0.1, 0.0],
        &transform(Matrix3::identity(), [0.65, 0.0, 0.1]),
    );
    // Elbow π/2 about the vertical through (0.35, 0): link 2 points along +y: (0.35, 0.3, 0.2).
    assert_pose(
        &scara,
        &[0.0, FRAC_PI_2, 0.0, 0.0],
        &transform(rot(Vector3::z(), FRAC_PI_2), [0.35, 0.3, 0.2]),
    );
    let stanford = presets::stanford();
    // Boom out by 0.2: tool from (0, 0.6, 0.4) to (0, 0.8, 0.4).
    assert_pose(
        &stanford,
        &[0.0, 0.0, 0.2, 0.0, 0.0, 0.0],
        &transform(Matrix3::identity(), [0.0, 0.8, 0.4]),
    );
    // Shoulder π/2 about +x through (0, 0, 0.4): Rx(π/2) takes +y to +z: tool straight up at
    // (0, 0, 0.4 + 0.6), R = Rx(π/2).
    assert_pose(
        &stanford,
        &[0.0, FRAC_PI_2, 0.0, 0.0, 0.0, 0.0],
        &transform(rot(Vector3::x(), FRAC_PI_2), [0.0, 0.0, 1.0]),
    );
}

#[test]
fn torobo_like_and_youbot_at_hand_derived_poses() {
    let torobo = presets::torobo_like();
    // Home: straight up, tool at l0 + l1 + l2 + l3 = 1.22.
    assert_pose(
        &torobo,
        &[0.0; 7],
        &transform(Matrix3::identity(), [0.0, 0.0, 1.22]),
    );
    // Joint 2 by π/2 about +y through (0, 0, 0.35): Ry(π/2) takes +z to +x; the 0.87 m above the
    // shoulder lie along +x: (0.87, 0, 0.35), R = Ry(π/2).
    assert_pose(
        &torobo,
        &[0.0, FRAC_PI_2, 0.0, 0.0, 0.0, 0.0, 0.0],
        &transform(rot(Vector3::y(), FRAC_PI_2), [0.87, 0.0, 0.35]),
    );
    // Joint 4 by −π/2 through (0, 0, 0.75): the 0.47 m above it point along −x.
    assert_pose(
        &torobo,
        &[0.0, 0.0, 0.0, -FRAC_PI_2, 0.0, 0.0, 0.0],
        &transform(rot(Vector3::y(), -FRAC_PI_2), [-0.47, 0.0, 0.75]),
    );
    let youbot = presets::youbot();
    // Candle: tool at (0.033, 0, 0.147 + 0.155 + 0.135 + 0.2175) = (0.033, 0, 0.6545).
    assert_pose(
        &youbot,
        &[0.0; 5],
        &transform(Matrix3::identity(), [0.033, 0.0, 0.6545]),
    );
    // Joint 2 by π/2 about +y through (0.033, 0, 0.147): the 0.5075 m above it lie along +x:
    // (0.5405, 0, 0.147), R = Ry(π/2).
    assert_pose(
        &youbot,
        &[0.0, FRAC_PI_2, 0.0, 0.0, 0.0],
        &transform(rot(Vector3::y(), FRAC_PI_2), [0.5405, 0.0, 0.147]),
    );
    // Joint 1 by π/2: the 0.033 m offset turns from +x to +y.
    assert_pose(
        &youbot,
        &[FRAC_PI_2, 0.0, 0.0, 0.0, 0.0],
        &transform(rot(Vector3::z(), FRAC_PI_2), [0.0, 0.033, 0.6545]),
    );
}

/// Franka's modified DH chain `Π Rot_x(α) Trans_x(a) Rot_z(θ) Trans_z(d)`, then the flange.
fn panda_dh(q: &DVector<f64>) -> Matrix4<f64> {
    let rows = [
        (0.0, 0.333, 0.0),
        (0.0, 0.0, -FRAC_PI_2),
        (0.0, 0.316, FRAC_PI_2),
        (0.0825, 0.0, FRAC_PI_2),
        (-0.0825, 0.384, -FRAC_PI_2),
        (0.0, 0.0, FRAC_PI_2),
        (0.088, 0.0, FRAC_PI_2),
        (0.0, 0.107, 0.0),
    ];
    let mut t = Matrix4::identity();
    for (i, &(a, d, alpha)) in rows.iter().enumerate() {
        let angle = if i < 7 { q[i] } else { 0.0 };
        let rx = se3::from_parts(&rot(Vector3::x(), alpha), &Vector3::zeros());
        let tx = se3::from_parts(&Matrix3::identity(), &Vector3::new(a, 0.0, 0.0));
        let rz = se3::from_parts(&rot(Vector3::z(), angle), &Vector3::zeros());
        let tz = se3::from_parts(&Matrix3::identity(), &Vector3::new(0.0, 0.0, d));
        t = t * rx * tx * rz * tz;
    }
    t
}

#[test]
fn panda_matches_its_denavit_hartenberg_chain() {
    let robot = presets::panda();
    // Home: the flange points down (R = diag(1, −1, −1)) at (a7, 0, d1 + d3 + d5 − d_F).
    let home = transform(
        Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0)),
        [0.088, 0.0, 0.926],
    );
    assert!((robot.home() - home).norm() < 1e-12, "M = {}", robot.home());
    assert!(
        (panda_dh(&robot.zero()) - home).norm() < 1e-12,
        "DH at zero"
    );
    let mut rng = SplitMix64::new(17);
    for _ in 0..100 {
        let q = rng.configuration(&robot);
        let err = (fk_space(&robot, &q).unwrap() - panda_dh(&q)).norm();
        assert!(
            err < 1e-12,
            "Panda FK ≠ DH chain at {:?}: {err:e}",
            q.as_slice()
        );
    }
    // The published joint-4 range excludes 0: the home configuration is outside the limits.
    assert_eq!(robot.joints()[3].limits, Some((-3.0718, -0.0698)));
    assert!(!robot.within_limits(&robot.zero()), "home within limits");
}

// ───────────────────────────── URDF: the presets ─────────────────────────────

#[test]
fn every_preset_urdf_reads_back_as_the_preset() {
    let mut rng = SplitMix64::new(18);
    for preset in Preset::ALL {
        robots::urdf_matches_preset(preset, &mut rng, 30).unwrap();
    }
}

#[test]
fn preset_urdfs_have_primitive_shapes_on_valid_links() {
    for preset in Preset::ALL {
        let robot = urdf::parse(preset.urdf()).unwrap();
        assert!(!robot.visuals().is_empty(), "{} has no shapes", preset.id());
        for v in robot.visuals() {
            assert!(v.link <= robot.dof(), "{}", preset.id());
            assert!(
                !matches!(v.shape, Shape::Capsule { .. }),
                "{}: a capsule means a mesh",
                preset.id()
            );
        }
        // The link frames are where the joints are at home.
        for (i, j) in robot.joints().iter().enumerate() {
            let (_, p) = se3::parts(&robot.link_homes()[i + 1]);
            assert!(
                (p - j.point).norm() < 1e-12,
                "{} link {}",
                preset.id(),
                i + 1
            );
        }
    }
}

// ───────────────────────────── URDF: the rules ─────────────────────────────

fn urdf_text(body: &str) -> String {
    format!(r#"<?xml version="1.0"?><robot name="test">{body}</robot>"#)
}

fn link(name: &str) -> String {
    format!(r#"<link name="{name}"/>"#)
}

fn joint(name: &str, kind: &str, parent: &str, child: &str, inner: &str) -> String {
    format!(
        r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>{inner}</joint>"#
    )
}

/// A chain base → j1 … jn → ln of `kind` joints about z, 0.1 m apart.
fn chain(n: usize, kind: &str) -> String {
    let mut body = link("l0");
    for i in 1..=n {
        body += &link(&format!("l{i}"));
        body += &joint(
            &format!("j{i}"),
            kind,
            &format!("l{}", i - 1),
            &format!("l{i}"),
            r#"<origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>"#,
        );
    }
    urdf_text(&body)
}

#[test]
fn rpy_is_fixed_axis_roll_pitch_yaw() {
    let (roll, pitch, yaw) = (0.3, -0.7, 1.1);
    let t = urdf::rpy_transform(
        &Vector3::new(1.0, 2.0, 3.0),
        &Vector3::new(roll, pitch, yaw),
    );
    let expected = rot(Vector3::z(), yaw) * rot(Vector3::y(), pitch) * rot(Vector3::x(), roll);
    let (r, p) = se3::parts(&t);
    assert!((r - expected).norm() < 1e-15, "R = {r}");
    // nalgebra's roll-pitch-yaw constructor is the same convention.
    let nalgebra_rpy = Rotation3::from_euler_angles(roll, pitch, yaw).into_inner();
    assert!((r - nalgebra_rpy).norm() < 1e-15, "R = {r}");
    assert_eq!(p, Vector3::new(1.0, 2.0, 3.0));
}

#[test]
fn fixed_joints_fold_and_axes_map_to_the_space_frame() {
    // base → (fixed: up 1, pitched by π/2) → mid → (revolute at x = 0.5 in mid, about mid's z) → tip.
    // mid's frame: R = Ry(π/2), p = (0, 0, 1). The joint frame: p = (0, 0, 1) + Ry(π/2)(0.5, 0, 0)
    // = (0, 0, 0.5); ω = Ry(π/2) z = (1, 0, 0); v = −ω × q = −(1, 0, 0) × (0, 0, 0.5) = (0, 0.5, 0).
    let text = urdf_text(
        &(link("base")
            + &link("mid")
            + &link("tip")
            + &joint(
                "mount",
                "fixed",
                "base",
                "mid",
                r#"<origin xyz="0 0 1" rpy="0 1.5707963267948966 0"/>"#,
            )
            + &joint(
                "hinge",
                "revolute",
                "mid",
                "tip",
                r#"<origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="2"/>"#,
            )),
    );
    let robot = urdf::parse(&text).unwrap();
    assert_eq!(robot.dof(), 1);
    assert_eq!(robot.name(), "test");
    let s = robot.space_screw(0);
    let expected = Vector6::new(1.0, 0.0, 0.0, 0.0, 0.5, 0.0);
    assert!((s - expected).norm() < 1e-15, "S = {:?}", s.as_slice());
    assert!((robot.joints()[0].point - Vector3::new(0.0, 0.0, 0.5)).norm() < 1e-15);
    assert_eq!(robot.joints()[0].limits, Some((-1.0, 2.0)));
    // No tool-named link: M is the tip's frame, the joint frame.
    let m = transform(rot(Vector3::y(), FRAC_PI_2), [0.0, 0.0, 0.5]);
    assert!((robot.home() - m).norm() < 1e-15, "M = {}", robot.home());
}

#[test]
fn joint_types_axes_and_limits() {
    let text = urdf_text(
        &(link("a")
            + &link("b")
            + &link("c")
            + &link("d")
            + &link("e")
            + &joint(
                "spin",
                "continuous",
                "a",
                "b",
                r#"<limit lower="-1" upper="1"/>"#,
            )
            + &joint(
                "slide",
                "prismatic",
                "b",
                "c",
                r#"<axis xyz="0 2 0"/><limit lower="0" upper="0.3"/>"#,
            )
            + &joint("free", "revolute", "c", "d", r#"<axis xyz="0 0 1"/>"#)
            + &joint(
                "half",
                "revolute",
                "d",
                "e",
                r#"<axis xyz="0 0 1"/><limit upper="1" effort="1" velocity="1"/>"#,
            )),
    );
    let robot = urdf::parse(&text).unwrap();
    assert_eq!(robot.kinds(), "RPRR");
    // No <axis>: the specification's default (1, 0, 0). Continuous: no limits.
    assert_eq!(
        robot.space_screw(0),
        Vector6::new(1.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    );
    assert_eq!(robot.joints()[0].limits, None);
    // A prismatic axis is normalised: S = [0; v].
    assert_eq!(
        robot.space_screw(1),
        Vector6::new(0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    );
    assert_eq!(robot.joints()[1].kind, JointKind::Prismatic);
    assert_eq!(robot.joints()[1].limits, Some((0.0, 0.3)));
    // A revolute joint without <limit> is read as unlimited; a missing lower is 0.
    assert_eq!(robot.joints()[2].limits, None);
    assert_eq!(robot.joints()[3].limits, Some((0.0, 1.0)));
}

fn tool_test(extra: &str) -> Robot {
    let text = urdf_text(
        &(link("base")
            + &link("arm")
            + &joint("j1", "revolute", "base", "arm", r#"<axis xyz="0 0 1"/>"#)
            + extra),
    );
    urdf::parse(&text).expect("a valid one-joint file")
}

fn home_z(robot: &Robot) -> f64 {
    robot.home()[(2, 3)]
}

#[test]
fn the_tool_frame_rule() {
    // Fixed children that are not named like a tool: M stays at the last movable joint's child.
    let plain = tool_test(
        &(link("camera")
            + &link("gripper")
            + &joint("c", "fixed", "arm", "camera", r#"<origin xyz="0 0 0.3"/>"#)
            + &joint("g", "fixed", "arm", "gripper", r#"<origin xyz="0 0 0.2"/>"#)),
    );
    assert_eq!(home_z(&plain), 0.0);
    // A link named like a tool beyond it (here beside a camera) is the tool.
    let named = tool_test(
        &(link("camera")
            + &link("tool0")
            + &joint("c", "fixed", "arm", "camera", r#"<origin xyz="0 0 0.3"/>"#)
            + &joint("t", "fixed", "arm", "tool0", r#"<origin xyz="0 0 0.2"/>"#)),
    );
    assert_eq!(home_z(&named), 0.2);
    // The deepest tool-named link wins: flange, then a TCP beyond it.
    let deepest = tool_test(
        &(link("flange")
            + &link("hand_tcp")
            + &joint("f", "fixed", "arm", "flange", r#"<origin xyz="0 0 0.1"/>"#)
            + &joint(
                "t",
                "fixed",
                "flange",
                "hand_tcp",
                r#"<origin xyz="0 0 0.05"/>"#,
            )),
    );
    assert!((home_z(&deepest) - 0.15).abs() < 1e-15);
    // "ee" counts only as a whole part of the name: ee_link yes, "steel" no.
    let ee = tool_test(
        &(link("steel")
            + &link("ee_link")
            + &joint("s", "fixed", "arm", "steel", r#"<origin xyz="0 0 0.4"/>"#)
            + &joint(
                "e",
                "fixed",
                "arm",
                "ee_link",
                r#"<origin xyz="0 0 0.25"/>"#,
            )),
    );
    assert_eq!(home_z(&ee), 0.25);
}

#[test]
fn fixed_only_branches_are_ignored_but_drawn() {
    // l1 carries a camera on a fixed joint beside the joint j2 that continues the chain.
    let text = urdf_text(
        &(link("base")
            + r#"<link name="l1"><visual><origin xyz="0.15 0 0"/><geometry><mesh filename="package://x/arm.stl"/></geometry></visual></link>"#
            + r#"<link name="camera"><visual><geometry><box size="0.1 0.05 0.05"/></geometry></visual></link>"#
            + &link("l2")
            + &joint("j1", "revolute", "base", "l1", r#"<axis xyz="0 0 1"/>"#)
            + &joint(
                "cam",
                "fixed",
                "l1",
                "camera",
                r#"<origin xyz="0 0.2 0.1"/>"#,
            )
            + &joint(
                "j2",
                "revolute",
                "l1",
                "l2",
                r#"<origin xyz="0.3 0 0"/><axis xyz="0 0 1"/>"#,
            )),
    );
    let robot = urdf::parse(&text).unwrap();
    assert_eq!(robot.dof(), 2);
    let visuals = robot.visuals();
    assert_eq!(visuals.len(), 2);
    // The mesh is a capsule from l1's origin to the next joint on the chain (j2), not to the camera.
    assert!(visuals.iter().any(|v| v.link == 1
        && v.shape
            == Shape::Capsule {
                a: Vector3::zeros(),
                b: Vector3::new(0.3, 0.0, 0.0),
                radius: urdf::MESH_CAPSULE_RADIUS
            }));
    // The camera's box moves with link 1, placed at the camera's frame in link 1's frame.
    let camera = visuals
        .iter()
        .find(|v| matches!(v.shape, Shape::Box { .. }))
        .unwrap();
    assert_eq!(camera.link, 1);
    assert_eq!(se3::parts(&camera.origin).1, Vector3::new(0.0, 0.2, 0.1));
}

#[test]
fn exactly_max_joints_are_accepted() {
    let robot = urdf::parse(&chain(MAX_JOINTS, "revolute")).unwrap();
    assert_eq!(robot.dof(), MAX_JOINTS);
    assert!((home_z(&robot) - 0.1 * MAX_JOINTS as f64).abs() < 1e-12);
}

#[test]
fn a_long_chain_of_fixed_joints_is_read_without_recursion() {
    // 20 000 fixed joints then one revolute joint: everything is iterative.
    let n = 20_000;
    let mut body = link("l0");
    for i in 1..=n {
        body += &link(&format!("l{i}"));
        body += &joint(
            &format!("f{i}"),
            "fixed",
            &format!("l{}", i - 1),
            &format!("l{i}"),
            r#"<origin xyz="0 0 0.001"/>"#,
        );
    }
    body += &link("end");
    body += &joint(
        "hinge",
        "revolute",
        &format!("l{n}"),
        "end",
        r#"<axis xyz="0 0 1"/>"#,
    );
    let text = urdf_text(&body);
    assert!(text.len() < MAX_URDF_BYTES);
    let robot = urdf::parse(&text).unwrap();
    assert_eq!(robot.dof(), 1);
    assert!((robot.joints()[0].point.z - 20.0).abs() < 1e-9);
}

// ───────────────────────────── URDF: malformed files ─────────────────────────────

fn error(text: &str) -> UrdfError {
    match urdf::parse(text) {
        Ok(robot) => panic!("accepted a malformed file as {}", robot.name()),
        Err(e) => e,
    }
}

fn assert_names(e: &UrdfError, names: &[&str]) {
    let message = e.to_string();
    for name in names {
        assert!(message.contains(name), "{message:?} does not name {name}");
    }
}

#[test]
fn not_xml() {
    let e = error("this is not a URDF file");
    assert!(matches!(e, UrdfError::Xml(_)), "{e:?}");
    let e = error(r#"<robot name="x"><link name="a"></robot>"#);
    assert!(matches!(e, UrdfError::Xml(_)), "{e:?}");
    assert_names(&e, &["link", "1:"]);
    // A DTD (entity expansion) is refused by the XML parser.
    let e = error(r#"<?xml version="1.0"?><!DOCTYPE r [<!ENTITY a "aaaa">]><robot name="&a;"/>"#);
    assert!(matches!(e, UrdfError::Xml(_)), "{e:?}");
    let e = error(r#"<sdf version="1.6"/>"#);
    assert_eq!(e, UrdfError::NotRobot("sdf".to_owned()));
    assert_names(&e, &["<sdf>"]);
}

#[test]
fn a_cycle_is_named() {
    // base → a is fine; b → c → b is a loop that the root never reaches.
    let text = urdf_text(
        &(link("base")
            + &link("a")
            + &link("b")
            + &link("c")
            + &joint("j0", "revolute", "base", "a", "")
            + &joint("jb", "revolute", "b", "c", "")
            + &joint("jc", "revolute", "c", "b", "")),
    );
    let e = error(&text);
    assert!(matches!(e, UrdfError::Cycle { .. }), "{e:?}");
    assert_names(&e, &["\"jb\"", "\"jc\"", "cycle"]);
    // A loop with no root at all.
    let text = urdf_text(
        &(link("a")
            + &link("b")
            + &joint("ab", "revolute", "a", "b", "")
            + &joint("ba", "revolute", "b", "a", "")),
    );
    let e = error(&text);
    assert!(matches!(e, UrdfError::Cycle { .. }), "{e:?}");
    assert_names(&e, &["\"ab\"", "\"ba\""]);
    // A joint that is its own loop.
    let text =
        urdf_text(&(link("base") + &link("a") + &joint("j", "revolute", "base", "base", "")));
    let e = error(&text);
    assert!(
        matches!(e, UrdfError::Cycle { .. } | UrdfError::SeveralRoots { .. }),
        "{e:?}"
    );
}

#[test]
fn unknown_joint_types_are_named() {
    for kind in ["floating", "planar", "spherical", ""] {
        let text = urdf_text(&(link("a") + &link("b") + &joint("hover", kind, "a", "b", "")));
        let e = error(&text);
        assert_eq!(
            e,
            UrdfError::UnsupportedJointType {
                joint: "hover".to_owned(),
                kind: kind.to_owned()
            }
        );
        assert_names(&e, &["joint \"hover\"", &format!("\"{kind}\"")]);
    }
}

#[test]
fn a_zero_axis_is_named() {
    let text = urdf_text(
        &(link("a") + &link("b") + &joint("elbow", "revolute", "a", "b", r#"<axis xyz="0 0 0"/>"#)),
    );
    let e = error(&text);
    assert!(matches!(e, UrdfError::ZeroAxis { .. }), "{e:?}");
    assert_eq!(
        e.to_string(),
        "joint \"elbow\": axis (0 0 0) has no direction"
    );
}

#[test]
fn missing_links_and_elements_are_named() {
    let text = urdf_text(&(link("a") + &joint("j", "revolute", "a", "ghost", "")));
    let e = error(&text);
    assert_eq!(
        e,
        UrdfError::UnknownLink {
            joint: "j".to_owned(),
            role: "child".to_owned(),
            link: "ghost".to_owned()
        }
    );
    assert_names(&e, &["\"j\"", "\"ghost\""]);
    let text = urdf_text(
        &(link("a") + &link("b") + r#"<joint name="j" type="revolute"><child link="b"/></joint>"#),
    );
    let e = error(&text);
    assert!(matches!(e, UrdfError::MissingElement { .. }), "{e:?}");
    assert_names(&e, &["joint \"j\"", "<parent>"]);
    let e = error(r#"<robot><link name="a"/></robot>"#);
    assert!(matches!(e, UrdfError::MissingAttribute { .. }), "{e:?}");
    assert_names(&e, &["<robot>", "\"name\""]);
    let e = error(&urdf_text(&(link("a") + "<link/>")));
    assert_names(&e, &["the 2nd <link>", "\"name\""]);
    let e = error(&urdf_text(""));
    assert_eq!(e, UrdfError::NoLinks);
    let e = error(&urdf_text(&(link("a") + &link("a"))));
    assert_names(&e, &["two links", "\"a\""]);
}

#[test]
fn trees_that_are_not_chains_are_named() {
    // Two parents.
    let text = urdf_text(
        &(link("a")
            + &link("b")
            + &link("c")
            + &joint("ab", "revolute", "a", "b", "")
            + &joint("cb", "revolute", "c", "b", "")),
    );
    let e = error(&text);
    assert!(matches!(e, UrdfError::TwoParents { .. }), "{e:?}");
    assert_names(&e, &["\"b\"", "\"ab\"", "\"cb\""]);
    // Two roots.
    let text = urdf_text(
        &(link("a")
            + &link("b")
            + &link("c")
            + &link("d")
            + &joint("ab", "revolute", "a", "b", "")
            + &joint("cd", "revolute", "c", "d", "")),
    );
    let e = error(&text);
    assert!(
        matches!(e, UrdfError::SeveralRoots { count: 2, .. }),
        "{e:?}"
    );
    assert_names(&e, &["\"a\"", "\"c\""]);
    // A branch with movable joints on both sides (a two-armed robot), behind a fixed joint.
    let text = urdf_text(
        &(link("base")
            + &link("torso")
            + &link("left")
            + &link("right")
            + &joint("waist", "fixed", "base", "torso", "")
            + &joint("left_shoulder", "revolute", "torso", "left", "")
            + &joint("right_shoulder", "revolute", "torso", "right", "")),
    );
    let e = error(&text);
    assert_eq!(
        e,
        UrdfError::Branch {
            link: "torso".to_owned(),
            first: "left_shoulder".to_owned(),
            second: "right_shoulder".to_owned()
        }
    );
    assert_names(&e, &["\"torso\""]);
    // Nothing moves.
    let text = urdf_text(&(link("a") + &link("b") + &joint("weld", "fixed", "a", "b", "")));
    assert_eq!(error(&text), UrdfError::NoMovableJoints);
}

#[test]
fn more_than_max_joints_is_an_error() {
    let e = error(&chain(MAX_JOINTS + 1, "revolute"));
    assert_eq!(
        e,
        UrdfError::TooManyJoints {
            joint: format!("j{}", MAX_JOINTS + 1),
            got: MAX_JOINTS + 1,
            max: MAX_JOINTS
        }
    );
    assert_names(&e, &["\"j65\"", "64"]);
    // Counted over the whole file, also with continuous and prismatic joints mixed in.
    let e = error(&chain(200, "continuous"));
    assert!(
        matches!(e, UrdfError::TooManyJoints { got: 65, .. }),
        "{e:?}"
    );
}

#[test]
fn more_than_five_megabytes_is_an_error() {
    let small = chain(2, "revolute");
    let padding = "<!-- padding -->".repeat(MAX_URDF_BYTES / 16 + 1);
    let text = small.replacen("<link", &format!("{padding}<link"), 1);
    assert!(text.len() > MAX_URDF_BYTES);
    let e = error(&text);
    assert_eq!(
        e,
        UrdfError::TooLarge {
            bytes: text.len(),
            max: MAX_URDF_BYTES
        }
    );
    assert_names(&e, &["5 MB"]);
    assert_eq!(MAX_URDF_BYTES, 5_000_000);
}

#[test]
fn bad_numbers_and_limits_are_named() {
    let with = |inner: &str| {
        urdf_text(&(link("a") + &link("b") + &joint("shoulder", "revolute", "a", "b", inner)))
    };
    for inner in [
        r#"<origin xyz="1 2"/>"#,
        r#"<origin xyz="1 2 3 4"/>"#,
        r#"<origin rpy="nan 0 0"/>"#,
        r#"<origin xyz="inf 0 0"/>"#,
        r#"<origin xyz="one 0 0"/>"#,
        r#"<axis xyz="0 0 x"/>"#,
        r#"<limit lower="-1e999" upper="1"/>"#,
    ] {
        let e = error(&with(inner));
        assert!(matches!(e, UrdfError::BadNumber { .. }), "{inner}: {e:?}");
        assert_names(&e, &["joint \"shoulder\""]);
    }
    let e = error(&with(r#"<limit lower="1" upper="-1"/>"#));
    assert_eq!(
        e,
        UrdfError::BadLimits {
            joint: "shoulder".to_owned(),
            lower: 1.0,
            upper: -1.0
        }
    );
    // Shapes: a negative radius, a box with two sides, a visual without geometry.
    let shaped = |visual: &str| {
        urdf_text(
            &(format!(r#"<link name="a"><visual>{visual}</visual></link>"#)
                + &link("b")
                + &joint("j", "revolute", "a", "b", "")),
        )
    };
    let e = error(&shaped(
        r#"<geometry><cylinder radius="-1" length="1"/></geometry>"#,
    ));
    assert!(matches!(e, UrdfError::BadNumber { .. }), "{e:?}");
    assert_names(&e, &["link \"a\"", "radius"]);
    let e = error(&shaped(r#"<geometry><box size="1 1"/></geometry>"#));
    assert_names(&e, &["link \"a\"", "size"]);
    let e = error(&shaped(r#"<origin xyz="0 0 0"/>"#));
    assert!(matches!(e, UrdfError::MissingElement { .. }), "{e:?}");
    assert_names(&e, &["link \"a\"", "<geometry>"]);
    let e = error(&shaped("<geometry/>"));
    assert!(matches!(e, UrdfError::BadGeometry { .. }), "{e:?}");
    // Origins that overflow f64 when chained.
    let text = urdf_text(
        &(link("a")
            + &link("b")
            + &link("c")
            + &joint("f", "fixed", "a", "b", r#"<origin xyz="1e308 0 0"/>"#)
            + &joint("g", "revolute", "b", "c", r#"<origin xyz="1e308 0 0"/>"#)),
    );
    let e = error(&text);
    assert!(matches!(e, UrdfError::BadGeometry { .. }), "{e:?}");
    assert_names(&e, &["link \"c\""]);
}
