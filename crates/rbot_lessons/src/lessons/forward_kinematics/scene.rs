//! The 3D view: the arm with its joint axes (the one hovered in the panel highlighted), the ghost arm
//! at home with `M`, the frame `T₍k₎` of a partial product, and the homework-8 point.

use egui::{Color32, Ui, Vec2 as EVec2};
use nalgebra::Vector3;
use rbot_core::kinematics;
use rbot_core::se3;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{OrbitCamera, Scene3d, TriadStyle};

use super::{ForwardKinematics, HW8_POINT};
use crate::robot_view::{self, RobotStyle};
use crate::space::{self, vector_text};

impl ForwardKinematics {
    pub(super) fn home_camera(&self) -> OrbitCamera {
        robot_view::home_camera(&self.robot)
    }

    pub(super) fn scene_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let mut scene = Scene3d::new();
        let reach = rbot_scene::convert::f(robot_view::reach(&self.robot));
        robot_view::ground_and_base_frame(&mut scene, &palette, &self.robot);
        let Some(state) = self.state() else {
            robot_view::invalid_pose_notice(ui);
            return;
        };
        if self.show_home
            && let Ok(home_state) = kinematics::chain_state(&self.robot, &self.robot.zero())
        {
            robot_view::draw_robot(
                &mut scene,
                &self.robot,
                &home_state,
                &RobotStyle {
                    link: Color32::from_rgba_unmultiplied(150, 160, 200, 70),
                    tool_frame: false,
                    ..RobotStyle::default()
                },
            );
            scene.triad(
                space::pose(self.robot.home()),
                &TriadStyle {
                    length: 0.15 * reach,
                    name: "M".to_owned(),
                    axis_labels: false,
                    opacity: 0.5,
                },
            );
        }
        robot_view::draw_robot(
            &mut scene,
            &self.robot,
            &state,
            &RobotStyle {
                highlight: self.hovered_joint,
                ..RobotStyle::default()
            },
        );
        let k = self.steps();
        if k < self.robot.dof() {
            scene.triad(
                space::pose(&self.partial_tool(k)),
                &TriadStyle {
                    length: 0.18 * reach,
                    name: format!("T{}", robot_view::subscript_digits(k)),
                    axis_labels: false,
                    opacity: 0.55,
                },
            );
        }
        if self.show_hw8 {
            let q0 = Vector3::from(HW8_POINT);
            scene.sphere(space::v3(&q0), 0.03 * reach.max(1.0), palette.tip);
            scene.label(
                space::v3(&q0) + rbot_scene::glam::Vec3::Z * 0.08,
                "q₀",
                palette.tip,
            );
            scene.dashed_line(
                space::v3(&se3::parts(&state.tool).1),
                space::v3(&q0),
                palette.tip,
                1.0,
                0.05,
            );
        }
        let home = self.home_camera();
        let p = se3::parts(&state.tool).1;
        space::show_view(ui, "fk_view", &mut self.camera, home, &scene, |v| {
            v.size(size).label(format!(
                "3D view: {} with {} joints; the tool at {}",
                self.robot.name(),
                self.robot.dof(),
                vector_text(p.as_slice())
            ))
        });
        ui.horizontal(|ui| {
            ui.checkbox(&mut self.show_home, "ghost arm at home (θ = 0) and M");
        });
    }
}
