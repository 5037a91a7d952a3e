//! What the lesson computes with [`rbot_core::kinematics`]: the product form shown, the pose the arm
//! starts in, the partial products `T₍k₎` (the first `k` factors), and a robot loaded from URDF text
//! (or the reason it was not).

use nalgebra::{DVector, Matrix4};
use rbot_core::kinematics::{self, ChainState};
use rbot_core::robot::Robot;
use rbot_core::robot::presets::Preset;
use rbot_core::urdf;

use super::{ForwardKinematics, HW8_ANGLES_DEG, MAX_URDF_BYTES};
use crate::robot_view::{self, RobotSource};
use crate::widgets::Notice;

/// Which product of exponentials is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// `T = e^{[S₁]θ₁}⋯e^{[Sₙ]θₙ} M`, axes in the space frame.
    Space,
    /// `T = M e^{[B₁]θ₁}⋯e^{[Bₙ]θₙ}`, axes in the tool frame at home.
    Body,
}

impl Form {
    pub(super) fn param(self) -> &'static str {
        match self {
            Self::Space => "space",
            Self::Body => "body",
        }
    }
}

pub(super) fn degrees_to_theta(robot: &Robot, deg: &[f64]) -> DVector<f64> {
    DVector::from_iterator(
        deg.len(),
        deg.iter()
            .enumerate()
            .map(|(i, &d)| robot_view::internal_value(robot, i, d)),
    )
}

impl ForwardKinematics {
    /// The robot shown.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// The joint values (radians, metres for prismatic joints).
    pub fn theta(&self) -> &DVector<f64> {
        &self.theta
    }

    /// The product form shown.
    pub fn form(&self) -> Form {
        self.form
    }

    /// The last URDF load message, if any.
    pub fn urdf_status(&self) -> Option<&(Notice, String)> {
        self.urdf_status.as_ref()
    }

    /// Loads a URDF text as if pasted (keeps the previous robot on error).
    pub fn load_urdf_text(&mut self, text: &str) {
        self.load_urdf(text, "the pasted text");
    }

    /// The pose after the first `k` factors of the shown form.
    pub fn partial_pose(&self, k: usize) -> Matrix4<f64> {
        self.partial_tool(k)
    }

    pub(super) fn set_preset(&mut self, preset: Preset) {
        self.source = RobotSource::Preset(preset);
        self.robot = preset.robot();
        self.theta = robot_view::bent_pose(&self.robot);
        self.step = None;
        self.camera = None;
        self.show_hw8 = false;
    }

    pub(super) fn state(&self) -> Option<ChainState> {
        kinematics::chain_state(&self.robot, &self.theta).ok()
    }

    pub(super) fn steps(&self) -> usize {
        self.step.unwrap_or(self.robot.dof()).min(self.robot.dof())
    }

    /// The pose after the first `k` factors: `e^{[S₁]θ₁}⋯e^{[Sₖ]θₖ} M = M e^{[B₁]θ₁}⋯e^{[Bₖ]θₖ}`
    /// (the two forms agree factor by factor: both are the tool pose with joints `k+1 … n` at zero).
    pub(super) fn partial_tool(&self, k: usize) -> Matrix4<f64> {
        let mut t = self.theta.clone();
        for i in k..t.len() {
            t[i] = 0.0;
        }
        match self.form {
            Form::Space => kinematics::poe_space(self.robot.home(), self.robot.space_screws(), &t),
            Form::Body => kinematics::poe_body(self.robot.home(), self.robot.body_screws(), &t),
        }
    }

    pub(super) fn load_urdf(&mut self, text: &str, origin: &str) {
        if text.len() > MAX_URDF_BYTES {
            self.urdf_status = Some((
                Notice::Error,
                format!(
                    "{origin} has {} bytes; the limit is {MAX_URDF_BYTES} (5 MB). The previous robot is kept.",
                    text.len()
                ),
            ));
            return;
        }
        match urdf::parse(text) {
            Ok(robot) => {
                self.urdf_status = Some((
                    Notice::Info,
                    format!(
                        "Loaded {} from {origin}: {} joints ({}).",
                        robot.name(),
                        robot.dof(),
                        robot.kinds()
                    ),
                ));
                self.theta = robot.zero();
                self.robot = robot.clone();
                self.source = RobotSource::Loaded(Box::new(robot));
                self.step = None;
                self.camera = None;
                self.show_hw8 = false;
            }
            Err(e) => {
                self.urdf_status = Some((
                    Notice::Error,
                    format!("{origin} was not loaded: {e}. The previous robot is kept."),
                ));
            }
        }
    }

    pub(super) fn is_hw8_pose(&self) -> bool {
        self.robot.dof() == 6
            && degrees_to_theta(&self.robot, &HW8_ANGLES_DEG)
                .iter()
                .zip(self.theta.iter())
                .all(|(a, b)| (a - b).abs() < 1e-9)
    }
}
