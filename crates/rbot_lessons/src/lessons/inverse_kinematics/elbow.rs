//! The elbow part: its introduction (the Paden–Kahan subproblems), the target pose controls, the
//! table of the up to eight closed-form solutions with their residuals and how the selected one was
//! found, and the 3D view of every solution (the selected one solid) and the wrist centre's target.

use egui::{RichText, Ui, Vec2 as EVec2};
use rbot_core::ik::{self, ElbowIk};
use rbot_core::kinematics;
use rbot_scene::convert;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::Scene3d;

use super::model::joint_text;
use super::target::{drag_target, ghost_style, pose_sliders, solid_style, target_frame};
use super::{DEFAULT_ELBOW_POSE, ELBOW_POSITION_RANGE, InverseKinematics};
use crate::format;
use crate::robot_view;
use crate::space;
use crate::widgets::{Notice, notice_ui, value_row};

impl InverseKinematics {
    pub(super) fn elbow_intro(ui: &mut Ui) {
        ui.heading("The elbow manipulator: eight closed-form solutions");
        ui.label(
            "When the first two axes of a 6R arm meet at the shoulder c₀ and the last three meet at the \
             wrist centre c₅, the equation T(θ) = T_d splits into small geometric problems (the \
             Paden–Kahan subproblems). The wrist joints do not move c₅, and joints 1–2 do not move c₀, \
             so the distance from c₀ to where c₅ must go fixes the elbow θ₃ (subproblem 3). Then θ₁, θ₂ \
             swing the wrist centre into place (subproblem 2), θ₄, θ₅ point the last axis (subproblem 2) \
             and θ₆ turns about it (subproblem 1). Each of the first three steps has two answers in \
             general: up to 2 × 2 × 2 = 8 configurations reach the same pose.",
        );
    }

    pub(super) fn elbow_controls(&mut self, ui: &mut Ui) {
        ui.label(
            RichText::new("Target pose T_d (drag its ball in the view, or set it here)").strong(),
        );
        pose_sliders(ui, &mut self.pose, &ELBOW_POSITION_RANGE);
        ui.horizontal_wrapped(|ui| {
            if ui.button("Default target").clicked() {
                self.pose = DEFAULT_ELBOW_POSE;
            }
            if ui
                .button("Out of reach")
                .on_hover_text("x = 1.1 m at shoulder height: farther than the arm reaches")
                .clicked()
            {
                self.pose = [1.1, 0.0, 0.4, 0.0, 0.0, 0.0];
            }
        });
    }

    pub(super) fn elbow_solutions_ui(&mut self, ui: &mut Ui, ik: &Result<ElbowIk, String>) {
        let ik = match ik {
            Ok(ik) => ik,
            Err(e) => {
                notice_ui(ui, Notice::Error, e);
                return;
            }
        };
        let n = ik.solutions.len();
        egui::Grid::new("ik_elbow_values")
            .num_columns(2)
            .show(ui, |ui| {
                value_row(
                    ui,
                    "solutions",
                    &n.to_string(),
                    "How many closed-form solutions reach T_d (rbot_core::ik::elbow).",
                );
                value_row(
                    ui,
                    "δ = ‖g c₅ − c₀‖",
                    &format!("{} m", format::number(ik.delta, 4)),
                    "g = T_d M⁻¹ moves the wrist centre c₅ to g c₅; its distance from the shoulder c₀ is \
                     what subproblem 3 must produce with θ₃.",
                );
            });
        if let Some(reason) = ik.unreachable_reason() {
            notice_ui(
                ui,
                Notice::Error,
                &format!("No solution: this pose cannot be reached — {reason}."),
            );
            return;
        }
        let sel = self.selected.min(n.saturating_sub(1));
        ui.horizontal_wrapped(|ui| {
            ui.label("Draw solid:");
            for k in 0..n {
                if ui
                    .add(egui::Button::new((k + 1).to_string()).selected(k == sel))
                    .on_hover_text(format!("Draw solution {} solid", k + 1))
                    .clicked()
                {
                    self.selected = k;
                }
            }
        });
        ui.label(
            RichText::new(
                "θ₁ … θ₆ and the FK residual ‖T(θ) − T_d‖ (Frobenius norm) of each solution:",
            )
            .small(),
        );
        egui::Grid::new("ik_elbow_table")
            .num_columns(2)
            .show(ui, |ui| {
                for (k, s) in ik.solutions.iter().enumerate() {
                    let residual = format::residual(s.residual);
                    let relation = if residual.starts_with('<') { "" } else { "= " };
                    let mut text = format!(
                        "{}\n‖T(θ) − T_d‖ {relation}{residual}",
                        joint_text(&self.elbow_robot, &s.theta),
                    );
                    if !s.within_limits {
                        text.push_str("  (outside the joint limits)");
                    }
                    value_row(
                        ui,
                        &format!("solution {}", k + 1),
                        &text,
                        "The joint values in degrees, and how far their forward kinematics lands from T_d.",
                    );
                }
            });
        if let Some(s) = ik.solutions.get(sel) {
            Self::elbow_steps_ui(ui, sel, s);
        }
    }

    fn elbow_steps_ui(ui: &mut Ui, sel: usize, s: &ik::ElbowSolution) {
        egui::CollapsingHeader::new(format!("How solution {} was found", sel + 1))
            .id_salt("ik_elbow_steps")
            .default_open(true)
            .show(ui, |ui| {
                for step in &s.steps {
                    let joints: Vec<String> = step
                        .joints
                        .iter()
                        .map(|j| format!("θ{}", robot_view::subscript_digits(*j)))
                        .collect();
                    ui.label(format!(
                        "Subproblem {} for {} (answer {}):",
                        step.subproblem.number(),
                        joints.join(", "),
                        step.branch + 1
                    ));
                    ui.label(RichText::new(format!("    {}", step.equation)).monospace());
                }
                if !s.free_joints.is_empty() {
                    let free: Vec<String> = s.free_joints.iter().map(ToString::to_string).collect();
                    ui.label(format!(
                        "At this target joints {} are free (a continuum of solutions); they are shown at 0.",
                        free.join(", ")
                    ));
                }
            });
    }

    pub(super) fn elbow_view(&mut self, ui: &mut Ui, size: EVec2, ik: &Result<ElbowIk, String>) {
        let palette = Palette::for_ui(ui);
        let robot = &self.elbow_robot;
        let reach = convert::f(robot_view::reach(robot));
        let mut scene = Scene3d::new();
        robot_view::ground_and_base_frame(&mut scene, &palette, robot);
        let mut count = 0;
        if let Ok(ik) = ik {
            count = ik.solutions.len();
            let sel = self.selected.min(count.saturating_sub(1));
            // Solutions whose joints sit at the same points (they differ by a half turn of the waist
            // with the shoulder mirrored, or by a flipped wrist) look alike: one label "1, 2" at
            // their elbow, and no ghost over the solid arm.
            let states: Vec<_> = ik
                .solutions
                .iter()
                .map(|s| kinematics::chain_state(robot, &s.theta).ok())
                .collect();
            let alike = |a: &kinematics::ChainState, b: &kinematics::ChainState| {
                a.joint_points
                    .iter()
                    .zip(&b.joint_points)
                    .all(|(p, q)| (p - q).norm() < 1e-6)
            };
            let solid = states.get(sel).and_then(Option::as_ref);
            let mut groups: Vec<(&kinematics::ChainState, Vec<usize>)> = Vec::new();
            for (k, state) in states.iter().enumerate() {
                let Some(state) = state else { continue };
                if k == sel {
                    robot_view::draw_robot(&mut scene, robot, state, &solid_style());
                } else if !solid.is_some_and(|s| alike(s, state)) {
                    robot_view::draw_robot(&mut scene, robot, state, &ghost_style());
                }
                match groups.iter_mut().find(|(g, _)| alike(g, state)) {
                    Some((_, ks)) => ks.push(k),
                    None => groups.push((state, vec![k])),
                }
            }
            for (state, ks) in &groups {
                let Some(elbow) = state.joint_points.get(2) else {
                    continue;
                };
                let text: Vec<String> = ks.iter().map(|k| (k + 1).to_string()).collect();
                let color = if ks.contains(&sel) {
                    palette.text
                } else {
                    palette.text.gamma_multiply(0.6)
                };
                scene.label(space::v3(elbow), &text.join(", "), color);
            }
            if count == 0
                && let Ok(home) = kinematics::chain_state(robot, &robot.zero())
            {
                robot_view::draw_robot(&mut scene, robot, &home, &ghost_style());
            }
            let c5 = space::v3(&ik.wrist_target);
            let c0 = space::v3(&ik.structure.c0);
            scene.sphere(c5, 0.018 * reach, palette.tip);
            scene.label(
                c5 + rbot_scene::glam::Vec3::Z * 0.05 * reach,
                "g c₅",
                palette.tip,
            );
            scene.dashed_line(c0, c5, palette.tip, 1.0, 0.03 * reach);
        }
        target_frame(&mut scene, &self.pose, reach, &palette);
        let home = self.elbow_home_camera();
        let view = space::show_view(
            ui,
            "ik_elbow_view",
            &mut self.elbow_camera,
            home,
            &scene,
            |v| {
                v.size(size).label(format!(
                    "3D view: the elbow manipulator, {count} solutions to the target frame d"
                ))
            },
        );
        drag_target(&mut self.pose, view.drag, &ELBOW_POSITION_RANGE);
        ui.label(
            RichText::new(
                "Solid: the selected solution; faint: the others. Solutions that differ only by a half \
                 turn of the waist (shoulder mirrored) or a flipped wrist put every joint at the same \
                 point: they share a label at the elbow. d: the target frame (drag its yellow ball); \
                 white ball: g c₅, where the wrist centre must go.",
            )
            .weak(),
        );
    }
}
