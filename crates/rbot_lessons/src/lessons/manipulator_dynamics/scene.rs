//! What the views of `manipulator_dynamics` draw: the arm at the instant shown with each joint's
//! torque as an arrow along its axis, and the plot of one joint's torque along the move, split
//! into its parts, stacked under the total.

use egui::{Color32, Ui, Vec2 as EVec2};
use egui_plot::{FilledArea, Legend, Line, Plot, PlotPoints, VLine};
use rbot_core::kinematics;
use rbot_scene::palette::Palette;

use super::ManipulatorDynamics;
use crate::robot_view::{self, RobotStyle};
use crate::space;

/// A positive torque's colour, and a negative one's.
const POSITIVE: Color32 = Color32::from_rgb(240, 140, 40);
const NEGATIVE: Color32 = Color32::from_rgb(80, 170, 250);

impl ManipulatorDynamics {
    pub(super) fn scene_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let Ok(m) = &self.model else { return };
        let robot = m.robot.clone();
        let Ok(inst) = self.instant() else {
            robot_view::invalid_pose_notice(ui);
            return;
        };
        let Ok(state) = kinematics::chain_state(&robot, &inst.theta) else {
            robot_view::invalid_pose_notice(ui);
            return;
        };
        let mut scene = robot_view::robot_scene(ui, &robot, &state, &RobotStyle::default());
        let reach = robot_view::reach(&robot);
        let biggest = inst.torque.amax().max(1e-9);
        for (i, tau) in inst.torque.iter().enumerate() {
            let (Some(p), Some(axis)) = (state.joint_points.get(i), state.joint_axes.get(i)) else {
                continue;
            };
            let length = 0.35 * reach * tau / biggest;
            if length.abs() < 1e-6 {
                continue;
            }
            let colour = if *tau >= 0.0 { POSITIVE } else { NEGATIVE };
            let from = space::v3(p);
            let to = space::v3(&(p + axis * length));
            scene.arrow(from, to, rbot_scene::convert::f(0.012 * reach), colour);
            scene.label(to, &format!("τ{} {:.1}", i + 1, tau), colour);
        }
        let home = robot_view::home_camera(&robot);
        space::show_view(ui, "md_view", &mut self.camera, home, &scene, |v| {
            v.size(size)
        });
        ui.label(
            egui::RichText::new(
                "Arrows: each joint's torque along its axis (orange positive, blue negative, \
                 scaled to the largest).",
            )
            .weak(),
        );
    }

    pub(super) fn plot_ui(&mut self, ui: &mut Ui, height: f32) {
        let Ok(m) = &self.model else { return };
        let n = m.robot.dof();
        ui.horizontal_wrapped(|ui| {
            ui.label("Torque of joint");
            for j in 0..n {
                ui.selectable_value(&mut self.joint, j, format!("{}", j + 1));
            }
            ui.label("along the move:");
        });
        let joint = self.joint.min(n.saturating_sub(1));
        let key = (
            m.preset,
            self.target.iter().copied().collect::<Vec<_>>(),
            self.duration,
            self.gravity_on,
            joint,
        );
        if self.curve.as_ref().is_none_or(|(k, _)| *k != key) {
            let g = self.gravity_vector();
            let Ok(m) = &self.model else { return };
            let curve = m.parts(&self.target, self.duration, &g, joint);
            self.curve = Some((key, curve));
        }
        let Some((_, curve)) = &self.curve else {
            return;
        };
        let palette = Palette::for_ui(ui);
        let series = |k: usize| -> PlotPoints<'static> {
            curve
                .iter()
                .map(|p| [p[0], p[k]])
                .collect::<Vec<_>>()
                .into()
        };
        let t = self.clock.t;
        Plot::new("md_parts")
            .height(height)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .legend(Legend::default())
            .x_axis_label("t (s)")
            .y_axis_label(format!("τ{} (N m)", joint + 1))
            .show(ui, |p| {
                // The parts stacked, positive ones upward from 0 and negative ones downward, so
                // that the bands of one instant add up to τ (the line on top).
                let xs: Vec<f64> = curve.iter().map(|q| q[0]).collect();
                let mut up = vec![0.0; curve.len()];
                let mut down = vec![0.0; curve.len()];
                for (k, name, color) in [
                    (1, "M θ''", palette.force),
                    (2, "C θ'", palette.velocity),
                    (3, "g(θ)", palette.singular),
                ] {
                    let fill = color.gamma_multiply(0.6);
                    let (up_lo, down_hi) = (up.clone(), down.clone());
                    for ((u, d), q) in up.iter_mut().zip(down.iter_mut()).zip(curve) {
                        *u += q[k].max(0.0);
                        *d += q[k].min(0.0);
                    }
                    p.add(FilledArea::new(name, &xs, &up_lo, &up).fill_color(fill));
                    p.add(FilledArea::new(name, &xs, &down, &down_hi).fill_color(fill));
                }
                p.line(Line::new("τ", series(4)).color(palette.text).width(2.0));
                p.vline(VLine::new("now", t).color(palette.joint));
            });
    }
}
