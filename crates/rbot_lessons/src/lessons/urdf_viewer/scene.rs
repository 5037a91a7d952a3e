//! The 3D view: the robot drawn from its `<visual>` shapes with its joint axes and frames (the
//! joint hovered or selected highlighted), the joints pickable (hover to highlight, click to
//! select), and the home camera fitted to the robot at home.

use egui::{RichText, Ui, Vec2 as EVec2};
use nalgebra::Vector3;
use rbot_core::robot::Robot;
use rbot_core::se3;
use rbot_scene::view3d::{OrbitCamera, PickId, PickShape, Viewport3d};

use super::UrdfViewer;
use crate::robot_view::{self, RobotStyle};
use crate::space::{self, vector_text};

impl UrdfViewer {
    pub(super) fn home_camera(&self) -> OrbitCamera {
        fitted_camera(&self.robot)
    }

    pub(super) fn scene_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let Some(state) = self.state() else {
            robot_view::invalid_pose_notice(ui);
            return;
        };
        let mut scene = robot_view::robot_scene(
            ui,
            &self.robot,
            &state,
            &RobotStyle {
                highlight: self.highlight(),
                ..RobotStyle::default()
            },
        );
        let radius = 0.06 * rbot_scene::convert::f(robot_view::reach(&self.robot));
        for (i, p) in state.joint_points.iter().enumerate() {
            if let Ok(id) = u32::try_from(i) {
                scene.pickable(
                    PickId(id),
                    PickShape::Sphere {
                        center: space::v3(p),
                        radius,
                    },
                );
            }
        }
        let home = self.home_camera();
        let mut camera = self.camera.unwrap_or(home);
        let p = se3::parts(&state.tool).1;
        let view = Viewport3d::new("urdf_view", &mut camera, home)
            .size(size)
            .label(format!(
                "3D view: {} from its URDF file, {} movable joints; the tool at {}",
                self.robot.name(),
                self.robot.dof(),
                vector_text(p.as_slice())
            ))
            .show(ui, &scene);
        let picked = view
            .hovered
            .and_then(|id| usize::try_from(id.0).ok())
            .filter(|&i| i < self.robot.dof());
        if let Some(d) = view.drag {
            // A drag that starts on a joint still turns the view.
            camera.orbit(d.pointer_delta);
        }
        if view.response.clicked()
            && let Some(i) = picked
        {
            self.selected = Some(i);
        }
        if picked.is_some() {
            self.hover_seen = picked;
        }
        if camera != self.camera.unwrap_or(home) {
            self.camera = if camera == home { None } else { Some(camera) };
        }
        ui.label(
            RichText::new(
                "Blue: revolute joints, teal: prismatic, orange: the joint hovered or selected; each line \
                 is a joint's screw axis. {s} is the base frame, {b} the tool frame.",
            )
            .small(),
        );
    }
}

/// A camera that frames the robot at home (θ = 0, the pose the file describes, often stretched
/// out): aimed at the middle of the base, the joints and the tool, far enough to see them all, from
/// the right front (mostly from +y, so that an arm stretched along x is seen from its side), above.
fn fitted_camera(robot: &Robot) -> OrbitCamera {
    let mut points: Vec<Vector3<f64>> = vec![Vector3::zeros(), se3::parts(robot.home()).1];
    points.extend(robot.joints().iter().map(|j| j.point));
    points.extend(robot.link_homes().iter().map(|l| se3::parts(l).1));
    let lo = points.iter().fold(points[0], |a, p| a.inf(p));
    let hi = points.iter().fold(points[0], |a, p| a.sup(p));
    let centre = (lo + hi) * 0.5;
    let radius = points
        .iter()
        .map(|p| (p - centre).norm())
        .fold(0.2, f64::max);
    OrbitCamera::new(
        space::v3(&centre),
        rbot_scene::convert::f(4.5 * radius),
        55_f32.to_radians(),
        25_f32.to_radians(),
    )
}
