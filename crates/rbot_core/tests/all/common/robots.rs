//! Shared checks of the serial-chain kinematics on the preset robots, run by proptest natively
//! (`robot_properties.rs`), by the seeded sampler natively and in the browser (`sampled_robots.rs`)
//! and on fixed seeds in `robots_known.rs`.
//!
//! The reference for the product of exponentials is built without `se3::exp`: each joint's motion is
//! nalgebra's `Translation3(q) · Rotation3::from_axis_angle(ω, θ) · Translation3(−q)` (revolute) or
//! `Translation3(vθ)` (prismatic), and the tool is their product times `M`.

use nalgebra::{
    DVector, IsometryMatrix3, Matrix4, Matrix6xX, Rotation3, Translation3, Unit, Vector3, Vector6,
};
use rbot_core::kinematics::{fk_body, fk_space, jacobian_body, jacobian_space};
use rbot_core::robot::presets::Preset;
use rbot_core::robot::{JointKind, Robot};
use rbot_core::{se3, urdf};

use super::SplitMix64;
use super::rigid::{ensure, is_transform};

/// Step of the central differences (the error is `O(h²)` plus rounding of order `ε/h`).
pub const FD_STEP: f64 = 1e-5;

/// Tolerance of a Jacobian column against central differences (per entry, on robots of a metre).
pub const FD_TOL: f64 = 1e-8;

/// Tolerance of two exact computations of the same pose or Jacobian (rounding only).
pub const TOL: f64 = 1e-9;

impl SplitMix64 {
    /// A configuration with every joint uniform in its slider range (its limits, or `[−π, π]` /
    /// `[−1, 1]` m when unlimited).
    pub fn configuration(&mut self, robot: &Robot) -> DVector<f64> {
        let units: Vec<f64> = (0..robot.dof()).map(|_| self.uniform(0.0, 1.0)).collect();
        configuration_from_units(robot, &units)
    }

    /// One of the presets, uniformly.
    pub fn preset(&mut self) -> Preset {
        Preset::ALL[self.int(0, Preset::ALL.len() - 1)]
    }
}

/// Maps unit samples `u ∈ [0, 1)` to joint values `lo + u (hi − lo)` in each joint's slider range
/// (the samples are reused cyclically if there are fewer than joints).
pub fn configuration_from_units(robot: &Robot, units: &[f64]) -> DVector<f64> {
    DVector::from_iterator(
        robot.dof(),
        (0..robot.dof()).map(|i| {
            let (lo, hi) = robot.slider_range(i);
            let u = units.get(i % units.len().max(1)).copied().unwrap_or(0.5);
            lo + u * (hi - lo)
        }),
    )
}

fn context(robot: &Robot, theta: &DVector<f64>) -> String {
    format!("{} at θ = {:?}", robot.name(), theta.as_slice())
}

/// Each screw agrees with its joint: a revolute joint has a unit `ω` and `v = −ω × q` for its
/// stored point `q`; a prismatic joint has `ω = 0` and a unit `v`.
pub fn screws_match_joints(robot: &Robot) -> Result<(), String> {
    for (i, joint) in robot.joints().iter().enumerate() {
        let s = robot.space_screw(i);
        let w = Vector3::new(s[0], s[1], s[2]);
        let v = Vector3::new(s[3], s[4], s[5]);
        let err = match joint.kind {
            JointKind::Revolute => (w.norm() - 1.0).abs() + (v + w.cross(&joint.point)).norm(),
            JointKind::Prismatic => w.norm() + (v.norm() - 1.0).abs(),
        };
        ensure(err < 1e-12, || {
            format!(
                "{} joint {} ({}): screw {:?} does not match its point {:?}",
                robot.name(),
                i + 1,
                joint.name,
                s.as_slice(),
                joint.point.as_slice()
            )
        })?;
    }
    Ok(())
}

/// The tool pose as a product of each joint's motion built directly with nalgebra (see the module
/// docs), times the home pose.
pub fn independent_fk(robot: &Robot, theta: &DVector<f64>) -> Matrix4<f64> {
    let mut t = IsometryMatrix3::identity();
    for (i, joint) in robot.joints().iter().enumerate() {
        let s = robot.space_screw(i);
        let motion: IsometryMatrix3<f64> = match joint.kind {
            JointKind::Revolute => {
                let axis = Unit::new_normalize(Vector3::new(s[0], s[1], s[2]));
                let q = joint.point;
                Translation3::from(q)
                    * Rotation3::from_axis_angle(&axis, theta[i])
                    * Translation3::from(-q)
            }
            JointKind::Prismatic => IsometryMatrix3::from_parts(
                Translation3::from(Vector3::new(s[3], s[4], s[5]) * theta[i]),
                Rotation3::identity(),
            ),
        };
        t *= motion;
    }
    t.to_homogeneous() * robot.home()
}

fn pose(robot: &Robot, theta: &DVector<f64>) -> Result<Matrix4<f64>, String> {
    fk_space(robot, theta).map_err(|e| e.to_string())
}

/// `fk_space` equals the independent product of joint motions.
pub fn fk_matches_independent_product(robot: &Robot, theta: &DVector<f64>) -> Result<(), String> {
    let t = pose(robot, theta)?;
    let reference = independent_fk(robot, theta);
    let err = (t - reference).norm();
    ensure(err < TOL, || {
        format!(
            "{}: ‖fk_space − Π joint motions · M‖ = {err:e}",
            context(robot, theta)
        )
    })
}

/// `fk_body` (`M e^{[B₁]θ₁}⋯`) equals `fk_space` (`e^{[S₁]θ₁}⋯ M`).
pub fn fk_body_equals_fk_space(robot: &Robot, theta: &DVector<f64>) -> Result<(), String> {
    let s = pose(robot, theta)?;
    let b = fk_body(robot, theta).map_err(|e| e.to_string())?;
    let err = (s - b).norm();
    ensure(err < TOL, || {
        format!("{}: ‖fk_space − fk_body‖ = {err:e}", context(robot, theta))
    })
}

/// The tool pose is a rigid transform: `RᵀR = I`, `det R = 1`, bottom row `[0 0 0 1]`.
pub fn fk_is_rigid(robot: &Robot, theta: &DVector<f64>) -> Result<(), String> {
    is_transform(&pose(robot, theta)?, &context(robot, theta))
}

/// The twist taking `T(θ − h eᵢ)` to `T(θ + h eᵢ)`, divided by `2h`: in the space frame
/// `log(T₊ T₋⁻¹)/2h`, in the body frame `log(T₋⁻¹ T₊)/2h`.
fn finite_difference_column(
    robot: &Robot,
    theta: &DVector<f64>,
    i: usize,
    space: bool,
) -> Result<Vector6<f64>, String> {
    let mut plus = theta.clone();
    let mut minus = theta.clone();
    plus[i] += FD_STEP;
    minus[i] -= FD_STEP;
    let tp = pose(robot, &plus)?;
    let tm = pose(robot, &minus)?;
    let step = if space {
        tp * se3::inverse(&tm)
    } else {
        se3::inverse(&tm) * tp
    };
    Ok(se3::log(&step) / (2.0 * FD_STEP))
}

fn jacobian_vs_finite_differences(
    robot: &Robot,
    theta: &DVector<f64>,
    j: &Matrix6xX<f64>,
    space: bool,
) -> Result<(), String> {
    let frame = if space { "space" } else { "body" };
    for i in 0..robot.dof() {
        let fd = finite_difference_column(robot, theta, i, space)?;
        let column = j.column(i).into_owned();
        let err = (column - fd).amax();
        ensure(err < FD_TOL, || {
            format!(
                "{}: {frame} Jacobian column {} = {:?}, finite differences {:?} (max error {err:e})",
                context(robot, theta),
                i + 1,
                j.column(i).as_slice(),
                fd.as_slice()
            )
        })?;
    }
    Ok(())
}

/// Every column of `Jˢ(θ)` equals the central difference `log(T(θ + h eᵢ) T(θ − h eᵢ)⁻¹)/2h`.
pub fn space_jacobian_matches_finite_differences(
    robot: &Robot,
    theta: &DVector<f64>,
) -> Result<(), String> {
    let j = jacobian_space(robot, theta).map_err(|e| e.to_string())?;
    jacobian_vs_finite_differences(robot, theta, &j, true)
}

/// Every column of `Jᵇ(θ)` equals the central difference `log(T(θ − h eᵢ)⁻¹ T(θ + h eᵢ))/2h`.
pub fn body_jacobian_matches_finite_differences(
    robot: &Robot,
    theta: &DVector<f64>,
) -> Result<(), String> {
    let j = jacobian_body(robot, theta).map_err(|e| e.to_string())?;
    jacobian_vs_finite_differences(robot, theta, &j, false)
}

/// `Jˢ(θ) = Ad_{T(θ)} Jᵇ(θ)`.
pub fn space_jacobian_is_adjoint_of_body(
    robot: &Robot,
    theta: &DVector<f64>,
) -> Result<(), String> {
    let t = pose(robot, theta)?;
    let js = jacobian_space(robot, theta).map_err(|e| e.to_string())?;
    let jb = jacobian_body(robot, theta).map_err(|e| e.to_string())?;
    let err = (&js - se3::adjoint(&t) * &jb).norm();
    ensure(err < TOL, || {
        format!("{}: ‖Jˢ − Ad_T Jᵇ‖ = {err:e}", context(robot, theta))
    })
}

/// All the kinematic checks at one configuration.
pub fn all_kinematics(robot: &Robot, theta: &DVector<f64>) -> Result<(), String> {
    fk_is_rigid(robot, theta)?;
    fk_matches_independent_product(robot, theta)?;
    fk_body_equals_fk_space(robot, theta)?;
    space_jacobian_matches_finite_differences(robot, theta)?;
    body_jacobian_matches_finite_differences(robot, theta)?;
    space_jacobian_is_adjoint_of_body(robot, theta)
}

/// The preset's URDF file reads back as the same robot: name, joint names, kinds, limits, points,
/// screws, home pose (within [`TOL`]), and the same FK at `samples` seeded configurations.
pub fn urdf_matches_preset(
    preset: Preset,
    rng: &mut SplitMix64,
    samples: usize,
) -> Result<(), String> {
    let robot = preset.robot();
    let read = urdf::parse(preset.urdf()).map_err(|e| format!("{}.urdf: {e}", preset.id()))?;
    let id = preset.id();
    ensure(read.name() == robot.name(), || {
        format!("{id}.urdf: name {:?} ≠ {:?}", read.name(), robot.name())
    })?;
    ensure(read.kinds() == robot.kinds(), || {
        format!("{id}.urdf: kinds {} ≠ {}", read.kinds(), robot.kinds())
    })?;
    for (a, b) in read.joints().iter().zip(robot.joints()) {
        ensure(a.name == b.name, || {
            format!("{id}.urdf: joint {:?} ≠ {:?}", a.name, b.name)
        })?;
        let limits_agree = match (a.limits, b.limits) {
            (None, None) => true,
            (Some((a0, a1)), Some((b0, b1))) => (a0 - b0).abs() < 1e-12 && (a1 - b1).abs() < 1e-12,
            _ => false,
        };
        ensure(limits_agree, || {
            format!(
                "{id}.urdf: joint {}: limits {:?} ≠ {:?}",
                a.name, a.limits, b.limits
            )
        })?;
        ensure((a.point - b.point).norm() < TOL, || {
            format!(
                "{id}.urdf: joint {}: point {:?} ≠ {:?}",
                a.name,
                a.point.as_slice(),
                b.point.as_slice()
            )
        })?;
    }
    let screws = (read.space_screws() - robot.space_screws()).norm();
    ensure(screws < TOL, || {
        format!(
            "{id}.urdf: screws differ by {screws:e}:\n{}\nvs\n{}",
            read.space_screws(),
            robot.space_screws()
        )
    })?;
    let home = (read.home() - robot.home()).norm();
    ensure(home < TOL, || {
        format!(
            "{id}.urdf: M differs by {home:e}:\n{}\nvs\n{}",
            read.home(),
            robot.home()
        )
    })?;
    for _ in 0..samples {
        let theta = rng.configuration(&robot);
        let err = (pose(&read, &theta)? - pose(&robot, &theta)?).norm();
        ensure(err < TOL, || {
            format!(
                "{id}.urdf: FK differs by {err:e} at θ = {:?}",
                theta.as_slice()
            )
        })?;
    }
    Ok(())
}
