//! The 3D view: its home cameras, the subproblem shown (with `p` and `q` dragged in the view) or the
//! elbow manipulator at the step of the walk-through, with that step's construction drawn on the arm.

use egui::{Color32, RichText, Ui, Vec2 as EVec2};
use nalgebra::{DVector, Matrix4, Vector3};
use rbot_core::ik::{ElbowIk, Subproblem3, SubproblemStep};
use rbot_core::kinematics;
use rbot_scene::glam::Vec3;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{OrbitCamera, Scene3d, TriadStyle};

use super::construction::{
    COLOR_DELTA, COLOR_Q, Draw, Labels, PICK_P, PICK_Q, draw_handles, draw_sp1, draw_sp2, draw_sp3,
};
use super::model::{clamp_point, elbow_step1};
use super::{Mode, PadenKahan, STEP_JOINTS, STEPS};
use crate::robot_view::{self, RobotStyle};
use crate::space;

const COLOR_GHOST: Color32 = Color32::from_rgba_unmultiplied_const(150, 160, 200, 80);

/// The home camera of the subproblem views (the elbow view uses [`elbow_camera`]).
pub fn subproblem_camera() -> OrbitCamera {
    OrbitCamera::new(
        Vec3::new(0.0, 0.0, 0.3),
        5.2,
        35_f32.to_radians(),
        24_f32.to_radians(),
    )
}

/// The home camera of the elbow view: it frames the arm and the construction of every step (the
/// points the solver uses for steps 3 and 4 are 1 m from the wrist centre).
pub fn elbow_camera() -> OrbitCamera {
    OrbitCamera::new(
        Vec3::new(0.1, 0.35, 0.5),
        4.0,
        35_f32.to_radians(),
        22_f32.to_radians(),
    )
}

impl PadenKahan {
    pub(super) fn home_camera(&self) -> OrbitCamera {
        match self.mode {
            Mode::Elbow => elbow_camera(),
            Mode::One | Mode::Two | Mode::Three => subproblem_camera(),
        }
    }

    pub(super) fn scene_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let mut scene = Scene3d::new();
        let (label, caption) = match self.mode {
            Mode::Elbow => self.elbow_scene(&mut scene, &palette),
            Mode::One | Mode::Two | Mode::Three => self.subproblem_scene(&mut scene, &palette),
        };
        let home = self.home_camera();
        let view = space::show_view(ui, "pk_view", &mut self.camera, home, &scene, |v| {
            v.size(size).label(label)
        });
        if let (Some(d), Some(k)) = (view.drag, self.mode.input_index()) {
            let delta = Vector3::new(
                f64::from(d.world_delta.x),
                f64::from(d.world_delta.y),
                f64::from(d.world_delta.z),
            );
            let input = &mut self.inputs[k];
            let target = if d.id == PICK_P {
                Some(&mut input.p)
            } else if d.id == PICK_Q {
                Some(&mut input.q)
            } else {
                None
            };
            if let Some(point) = target
                && delta.iter().all(|x| x.is_finite())
            {
                let moved = Vector3::from(*point) + delta;
                *point = clamp_point(&moved);
            }
        }
        ui.label(RichText::new(caption).weak());
    }

    fn subproblem_scene(&self, scene: &mut Scene3d, palette: &Palette) -> (String, &'static str) {
        scene.grid(2.0, 0.25, palette.grid, palette.grid_axis);
        scene.triad(
            rbot_scene::glam::Affine3A::IDENTITY,
            &TriadStyle {
                length: 0.4,
                name: "s".to_owned(),
                axis_labels: true,
                opacity: 0.8,
            },
        );
        let mut d = Draw::new(scene, Matrix4::identity(), 1.0);
        let (number, summary) = match self.mode {
            Mode::One => (
                1,
                self.subproblem1().ok().map(|sp| {
                    draw_sp1(&mut d, &sp, &Labels::SUBPROBLEM1, true, true);
                    sp.solutions.count()
                }),
            ),
            Mode::Two => (
                2,
                self.subproblem2().ok().map(|sp| {
                    draw_sp2(&mut d, &sp, &Labels::SUBPROBLEM2, None, true);
                    sp.solutions.count()
                }),
            ),
            Mode::Three | Mode::Elbow => (
                3,
                self.subproblem3().ok().map(|sp| {
                    draw_sp3(&mut d, &sp, &Labels::SUBPROBLEM3, None, true);
                    sp.solutions.count()
                }),
            ),
        };
        let label = if let Some(count) = summary {
            format!("3D view: subproblem {number}, {}", solutions_summary(count))
        } else {
            draw_handles(&mut d, &self.inputs[number - 1]);
            format!("3D view: subproblem {number}, the axes are not valid")
        };
        (
            label,
            "Orange p and green q can be dragged. Coloured lines: the axes (through r = 0); circles: where \
             a point can go; pink: the solutions and the arcs turned through θ.",
        )
    }

    fn elbow_scene(&self, scene: &mut Scene3d, palette: &Palette) -> (String, &'static str) {
        robot_view::ground_and_base_frame(scene, palette, &self.robot);
        let reach = rbot_scene::convert::f(robot_view::reach(&self.robot));
        let target = self.target();
        scene.triad(
            space::pose(&target),
            &TriadStyle {
                length: 0.18 * reach,
                name: "d".to_owned(),
                axis_labels: false,
                opacity: 0.9,
            },
        );
        let walk = self.walk();
        let step = self.step_within(&walk);
        let caption = "Faint arm: the joints found so far (the others at 0). The construction of the step \
                       is drawn where it happens on the arm; pink: the branch followed. {d}: the target.";
        let Ok(ik) = &walk.ik else {
            return ("3D view: the elbow manipulator".to_owned(), caption);
        };
        let point_scale = 0.7;
        if ik.solutions.is_empty() {
            let known: Vec<(usize, f64)> = ik
                .failures
                .first()
                .map(|f| f.known.clone())
                .unwrap_or_default();
            let mut theta = self.robot.zero();
            for (j, t) in known {
                if (1..=6).contains(&j) {
                    theta[j - 1] = t;
                }
            }
            self.draw_arm(scene, &theta, true);
            if step == 1
                && let Ok(sp) = elbow_step1(ik)
            {
                let mut d = Draw::new(scene, Matrix4::identity(), point_scale);
                draw_elbow_step1(&mut d, &sp, ik, None);
            }
            return (
                format!("3D view: the elbow manipulator, unreachable target, step {step}"),
                caption,
            );
        }
        let branch = self.branch_within(&walk);
        let sol = &ik.solutions[branch];
        let index = step - 1;
        let mut theta = self.robot.zero();
        for &j in STEP_JOINTS.iter().take(step).flat_map(|js| js.iter()) {
            theta[j - 1] = sol.theta[j - 1];
        }
        self.draw_arm(scene, &theta, step < STEPS);
        let place = kinematics::chain_state(&self.robot, &theta)
            .ok()
            .map_or_else(Matrix4::identity, |s| match index {
                2 => s.partials[3],
                3 => s.partials[5],
                _ => Matrix4::identity(),
            });
        if let Some(s) = sol.steps.get(index) {
            let mut d = Draw::new(scene, place, point_scale);
            match &s.subproblem {
                SubproblemStep::Three(sp) => draw_elbow_step1(&mut d, sp, ik, Some(s.branch)),
                SubproblemStep::Two(sp) => {
                    let labels = if index == 1 {
                        Labels::SHOULDER
                    } else {
                        Labels::WRIST
                    };
                    draw_sp2(&mut d, sp, &labels, Some(s.branch), false);
                }
                SubproblemStep::One(sp) => {
                    draw_sp1(&mut d, sp, &Labels::ROLL, false, false);
                }
            }
        }
        (
            format!(
                "3D view: the elbow manipulator, solution {} of {}, step {step}",
                branch + 1,
                ik.solutions.len()
            ),
            caption,
        )
    }

    fn draw_arm(&self, scene: &mut Scene3d, theta: &DVector<f64>, ghost: bool) {
        let Ok(state) = kinematics::chain_state(&self.robot, theta) else {
            return;
        };
        let style = if ghost {
            RobotStyle {
                link: COLOR_GHOST,
                axes: false,
                tool_frame: false,
                ..RobotStyle::default()
            }
        } else {
            RobotStyle {
                axes: false,
                ..RobotStyle::default()
            }
        };
        robot_view::draw_robot(scene, &self.robot, &state, &style);
    }
}

fn solutions_summary(count: Option<usize>) -> String {
    match count {
        None => "infinitely many solutions".to_owned(),
        Some(0) => "no solution".to_owned(),
        Some(1) => "one solution".to_owned(),
        Some(n) => format!("{n} solutions"),
    }
}

/// Step 1 of the elbow manipulator (subproblem 3 about axis 3, branch `chosen`), with where the wrist
/// centre must go and its distance from the shoulder.
fn draw_elbow_step1(d: &mut Draw<'_>, sp: &Subproblem3, ik: &ElbowIk, chosen: Option<usize>) {
    draw_sp3(d, sp, &Labels::ELBOW, chosen, false);
    d.point(&ik.wrist_target, COLOR_Q, "g c₅");
    d.dashed(&ik.structure.c0, &ik.wrist_target, COLOR_DELTA);
}
