//! What `manipulability_3d` computes for its state: the manipulability report of the current pose
//! (from `rbot_core::manipulability`), the start pose of each robot, and switching robots or poses.

use nalgebra::DVector;
use rbot_core::manipulability::{SpatialManipulability, spatial_report};
use rbot_core::robot::Robot;
use rbot_core::robot::presets::Preset;

use super::{DEFAULT_UR5_DEG, Manipulability3d};
use crate::robot_view::{self, RobotSource};

pub(super) fn deg_to_rad(deg: &[f64]) -> DVector<f64> {
    DVector::from_iterator(deg.len(), deg.iter().map(|d| d.to_radians()))
}

/// A pose to start from: for the UR5 [`DEFAULT_UR5_DEG`], for the others every joint bent a little
/// (±30° or 0.1 m, within the limits), since the home pose `θ = 0` of many arms is singular.
pub(super) fn default_pose(preset: Preset, robot: &Robot) -> DVector<f64> {
    if preset == Preset::Ur5 {
        return deg_to_rad(&DEFAULT_UR5_DEG);
    }
    robot_view::bent_pose(robot)
}

impl Manipulability3d {
    /// The manipulability at the current pose, in the frame shown.
    ///
    /// # Errors
    /// The message of [`spatial_report`]'s error (only for joint values that the sliders and the URL
    /// parser do not produce).
    pub fn report(&self) -> Result<SpatialManipulability, String> {
        spatial_report(&self.robot, &self.theta, self.frame).map_err(|e| e.to_string())
    }

    pub(super) fn set_preset(&mut self, preset: Preset) {
        self.source = RobotSource::Preset(preset);
        self.robot = preset.robot();
        self.theta = default_pose(preset, &self.robot);
        self.camera = None;
        self.hovered_joint = None;
        self.playing = false;
        self.clear_drive();
    }

    /// Puts the UR5 (switching to it if needed) at `deg` and pauses the drive.
    pub(super) fn jump_ur5(&mut self, deg: &[f64]) {
        if self.preset() != Some(Preset::Ur5) {
            self.set_preset(Preset::Ur5);
        }
        self.theta = deg_to_rad(deg);
        self.playing = false;
    }
}
