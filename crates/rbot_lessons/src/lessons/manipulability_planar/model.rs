//! What `manipulability_planar` computes for its state: the two arms (2R and 3R, each keeping its
//! own link lengths and joint angles) and the report of the current pose from
//! `rbot_core::manipulability::planar_report`.

use rbot_core::kinematics::PlanarArm;
use rbot_core::manipulability::{PlanarReport, planar_report};

use super::ManipulabilityPlanar;

/// Which planar arm is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Robot {
    /// Two revolute joints.
    TwoR,
    /// Three revolute joints (the arm of homework 16).
    ThreeR,
}

impl Robot {
    /// URL value.
    pub fn slug(self) -> &'static str {
        match self {
            Self::TwoR => "2r",
            Self::ThreeR => "3r",
        }
    }

    /// Parses a URL value.
    pub fn from_slug(s: &str) -> Option<Self> {
        match s.to_ascii_lowercase().as_str() {
            "2r" => Some(Self::TwoR),
            "3r" => Some(Self::ThreeR),
            _ => None,
        }
    }

    /// Number of joints.
    pub fn dof(self) -> usize {
        match self {
            Self::TwoR => 2,
            Self::ThreeR => 3,
        }
    }

    /// Name shown in the UI.
    pub fn name(self) -> &'static str {
        match self {
            Self::TwoR => "2R arm",
            Self::ThreeR => "3R arm",
        }
    }

    pub(super) fn index(self) -> usize {
        match self {
            Self::TwoR => 0,
            Self::ThreeR => 1,
        }
    }

    pub(super) fn default_arm(self) -> ArmState {
        match self {
            Self::TwoR => ArmState {
                lengths: vec![1.0, 1.0],
                q_rad: vec![30f64.to_radians(), 60f64.to_radians()],
            },
            Self::ThreeR => ArmState {
                lengths: vec![1.0, 1.0, 1.0],
                q_rad: vec![20f64.to_radians(), 50f64.to_radians(), 40f64.to_radians()],
            },
        }
    }
}

/// Link lengths and joint angles of one arm.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct ArmState {
    pub(super) lengths: Vec<f64>,
    pub(super) q_rad: Vec<f64>,
}

impl ManipulabilityPlanar {
    /// The current robot.
    pub fn robot(&self) -> Robot {
        self.robot
    }

    /// Link lengths of the current arm.
    pub fn lengths(&self) -> &[f64] {
        &self.arms[self.robot.index()].lengths
    }

    /// Joint angles of the current arm, radians.
    pub fn joint_angles_rad(&self) -> &[f64] {
        &self.arms[self.robot.index()].q_rad
    }

    /// Sets the joint angles of the current arm (radians), wrapped to (−π, π] like the sliders; wrong
    /// lengths or non-finite values are ignored.
    pub fn set_joint_angles_rad(&mut self, q: &[f64]) {
        let arm = &mut self.arms[self.robot.index()];
        if q.len() == arm.q_rad.len() && q.iter().all(|a| a.is_finite()) {
            arm.q_rad = q
                .iter()
                .map(|&a| rbot_core::angles::wrap_to_pi(a))
                .collect();
        }
    }

    /// Forward kinematics, Jacobian and manipulability at the current state.
    ///
    /// # Errors
    /// Only if the state holds a non-finite number, which the controls and the URL parser prevent.
    pub fn report(&self) -> Result<PlanarReport, String> {
        let arm = &self.arms[self.robot.index()];
        let planar = PlanarArm::new(arm.lengths.clone()).map_err(|e| e.to_string())?;
        planar
            .check_configuration(&arm.q_rad)
            .map_err(|e| e.to_string())?;
        planar_report(&arm.lengths, &arm.q_rad).map_err(|e| e.to_string())
    }

    pub(super) fn arm_mut(&mut self) -> &mut ArmState {
        &mut self.arms[self.robot.index()]
    }

    pub(super) fn set_pose_deg(&mut self, q_deg: &[f64]) {
        let q: Vec<f64> = q_deg.iter().map(|d| d.to_radians()).collect();
        self.set_joint_angles_rad(&q);
    }
}
