//! What the view of `manipulability_3d` draws: the arm with the hovered joint's screw axis, the
//! linear, angular and force ellipsoids at the tool (clipped to [`CLIP_REACH`] × the reach), the
//! twists a singular arm cannot perform as red arrows, the legend; and under it the plot of the
//! joint speeds the drive recorded.

use egui::{Color32, RichText, Ui, Vec2 as EVec2};
use egui_plot::{Line, Plot, PlotPoints};
use nalgebra::{Matrix3, Matrix6xX, Vector3};
use rbot_core::kinematics;
use rbot_core::manipulability::{Ellipsoid3, JacobianFrame, SpatialManipulability};
use rbot_core::robot::JointKind;
use rbot_core::se3;
use rbot_scene::glam::Vec3;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{OrbitCamera, Scene3d};

use super::{CLIP_REACH, Manipulability3d};
use crate::robot_view::{self, RobotStyle};
use crate::space::{self, vector_text};
use crate::url_state::format_number;

const LINEAR_FILL: Color32 = Color32::from_rgba_unmultiplied_const(70, 150, 255, 120);
const LINEAR_EDGE: Color32 = Color32::from_rgb(90, 170, 255);
const ANGULAR_FILL: Color32 = Color32::from_rgba_unmultiplied_const(190, 110, 255, 45);
const ANGULAR_EDGE: Color32 = Color32::from_rgb(200, 130, 255);
const FORCE_FILL: Color32 = Color32::from_rgba_unmultiplied_const(255, 150, 60, 55);
const FORCE_EDGE: Color32 = Color32::from_rgb(255, 160, 70);
const SINGULAR_LINEAR: Color32 = Color32::from_rgb(255, 80, 80);
const SINGULAR_ANGULAR: Color32 = Color32::from_rgb(255, 120, 190);

impl Manipulability3d {
    /// The robot's usual home view, a little farther away to leave room for the ellipsoids.
    pub(super) fn home_camera(&self) -> OrbitCamera {
        let mut camera = robot_view::home_camera(&self.robot);
        camera.distance *= 1.2;
        camera
    }

    pub(super) fn scene_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let (Ok(state), Ok(report)) = (
            kinematics::chain_state(&self.robot, &self.theta),
            self.report(),
        ) else {
            robot_view::invalid_pose_notice(ui);
            return;
        };
        let mut scene = robot_view::robot_scene(
            ui,
            &self.robot,
            &state,
            &RobotStyle {
                highlight: self.hovered_joint,
                axes: false,
                ..RobotStyle::default()
            },
        );
        // Only the hovered joint's screw axis (its column of J) is drawn, to keep the view clear.
        if let Some(i) = self.hovered_joint
            && let (Some(q), Some(w)) = (state.joint_points.get(i), state.joint_axes.get(i))
        {
            let half = space::v3(&(w.normalize() * (0.45 * robot_view::reach(&self.robot))));
            let q = space::v3(q);
            scene.line(q - half, q + half, robot_view::HIGHLIGHT, 3.0);
            scene.label(
                q + half * 1.08,
                &format!("S{}", robot_view::subscript_digits(i + 1)),
                robot_view::HIGHLIGHT,
            );
        }
        let legend = self.draw_ellipsoids(&mut scene, &report);
        let home = self.home_camera();
        let p = se3::parts(&report.tool).1;
        let view = space::show_view(ui, "m3d_view", &mut self.camera, home, &scene, |v| {
            v.size(size).label(format!(
                "3D view: {} with its velocity ellipsoids at the tool {}",
                self.robot.name(),
                vector_text(p.as_slice())
            ))
        });
        let rect = view.response.rect;
        let font = egui::FontId::proportional(12.0);
        let bg = ui.visuals().extreme_bg_color.gamma_multiply(0.8);
        let painter = ui.painter_at(rect);
        let galley = painter.layout_no_wrap(legend.join("\n"), font, palette.text);
        let at = rect.left_top() + EVec2::new(8.0, 8.0);
        painter.rect_filled(
            egui::Rect::from_min_size(at, galley.size()).expand(4.0),
            4.0,
            bg,
        );
        painter.galley(at, galley, palette.text);
    }

    /// Adds the ellipsoids and the singular directions at the tool; returns the legend lines.
    fn draw_ellipsoids(&self, scene: &mut Scene3d, report: &SpatialManipulability) -> Vec<String> {
        let reach = robot_view::reach(&self.robot);
        let clip = CLIP_REACH * reach;
        let (r_sb, p) = se3::parts(&report.tool);
        // Ellipsoids of the body Jacobian are in tool coordinates: turn them into {s} to draw.
        let to_world = |e: &Ellipsoid3| match self.frame {
            JacobianFrame::Space => *e,
            JacobianFrame::Body => e.rotated(&r_sb),
        };
        let centre = space::v3(&p);
        let mut legend = Vec::new();
        let mut clipped = false;
        if self.force {
            clipped |= draw_ellipsoid(
                scene,
                centre,
                &to_world(&report.linear.force),
                self.scale,
                clip,
                (FORCE_FILL, FORCE_EDGE),
                "f",
            );
            legend.push("orange: force ellipsoid (forces at the tool point)".to_owned());
        }
        if self.show.angular() {
            clipped |= draw_ellipsoid(
                scene,
                centre,
                &to_world(&report.angular.velocity),
                self.scale,
                clip,
                (ANGULAR_FILL, ANGULAR_EDGE),
                "ω",
            );
            legend.push("purple: angular velocity ellipsoid ω".to_owned());
        }
        if self.show.linear() {
            clipped |= draw_ellipsoid(
                scene,
                centre,
                &to_world(&report.linear.velocity),
                self.scale,
                clip,
                (LINEAR_FILL, LINEAR_EDGE),
                "ṗ",
            );
            legend.push("blue: linear velocity ellipsoid ṗ of the tool point".to_owned());
        }
        if !legend.is_empty() {
            legend.push(format!(
                "drawn × {} (‖dθ/dt‖ ≤ 1){}",
                format_number(self.scale, 3),
                if clipped { "; long axes clipped" } else { "" }
            ));
        }
        if self.robot.dof() >= 6 && report.is_singular() {
            self.draw_singular_directions(scene, report, &r_sb, &p, reach);
            legend.push("red: a twist the tool cannot perform (ṗ; pink: ω)".to_owned());
        }
        legend
    }

    fn draw_singular_directions(
        &self,
        scene: &mut Scene3d,
        report: &SpatialManipulability,
        r_sb: &Matrix3<f64>,
        p: &Vector3<f64>,
        reach: f64,
    ) {
        let centre = space::v3(p);
        let length = 0.4 * reach;
        let radius = rbot_scene::convert::f(0.008 * reach);
        for d in &report.singular_directions {
            // The twist as the tool point's velocity and the angular velocity, in {s}.
            let (omega, pdot) = match self.frame {
                JacobianFrame::Space => {
                    let split =
                        kinematics::geometric_split(&Matrix6xX::from_column_slice(d.as_slice()), p);
                    (
                        split.angular.column(0).into_owned(),
                        split.linear.column(0).into_owned(),
                    )
                }
                JacobianFrame::Body => (
                    r_sb * Vector3::new(d[0], d[1], d[2]),
                    r_sb * Vector3::new(d[3], d[4], d[5]),
                ),
            };
            let total = (omega.norm_squared() + pdot.norm_squared()).sqrt();
            if total.is_nan() || total <= 0.0 {
                continue;
            }
            for (part, color, name) in [
                (pdot, SINGULAR_LINEAR, "cannot: ṗ"),
                (omega, SINGULAR_ANGULAR, "cannot: ω"),
            ] {
                let share = part.norm() / total;
                if share < 0.1 {
                    continue;
                }
                let tip = space::v3(&(part / total * length));
                scene.arrow(centre, centre + tip, radius, color);
                scene.arrow(centre, centre - tip, radius, color);
                scene.label(centre + tip * 1.08, name, color);
            }
        }
    }

    pub(super) fn plot_ui(&self, ui: &mut Ui, height: f32) {
        ui.label(
            RichText::new(format!(
                "Joint speeds |dθᵢ/dt| while driving ({}; press Play under Drive the tool)",
                if self
                    .robot
                    .joints()
                    .iter()
                    .any(|j| j.kind == JointKind::Prismatic)
                {
                    "rad/s, m/s for prismatic joints"
                } else {
                    "rad/s"
                }
            ))
            .small(),
        );
        let n = self.robot.dof();
        let strong = ui.visuals().strong_text_color();
        ui.horizontal(|ui| {
            let legend_width = 70.0;
            Plot::new("m3d_speed_plot")
                .height(height)
                .width((ui.available_width() - legend_width).max(120.0))
                .allow_drag(false)
                .allow_zoom(false)
                .allow_scroll(false)
                .allow_boxed_zoom(false)
                .include_x(0.0)
                .include_x(1.0)
                .include_y(0.0)
                .include_y(1.0)
                .x_axis_label("t (s)")
                .show(ui, |plot_ui| {
                    for i in 0..n {
                        let points: Vec<[f64; 2]> = self
                            .history
                            .iter()
                            .filter_map(|s| s.speeds.get(i).map(|v| [s.time, *v]))
                            .collect();
                        plot_ui.line(
                            Line::new(format!("joint {}", i + 1), PlotPoints::from(points))
                                .color(joint_color(i))
                                .width(1.5),
                        );
                    }
                    let max: Vec<[f64; 2]> = self.history.iter().map(|s| [s.time, s.max]).collect();
                    plot_ui.line(
                        Line::new("max", PlotPoints::from(max))
                            .color(strong)
                            .width(2.5),
                    );
                });
            ui.vertical(|ui| {
                for i in 0..n {
                    ui.label(
                        RichText::new(format!("— joint {}", i + 1))
                            .small()
                            .color(joint_color(i)),
                    );
                }
                ui.label(RichText::new("— max").small().strong().color(strong));
            });
        });
    }
}

/// The colour of joint `i`'s curve in the speed plot.
fn joint_color(i: usize) -> Color32 {
    const COLORS: [Color32; 7] = [
        Color32::from_rgb(240, 90, 90),
        Color32::from_rgb(250, 170, 60),
        Color32::from_rgb(220, 220, 80),
        Color32::from_rgb(90, 200, 110),
        Color32::from_rgb(80, 190, 230),
        Color32::from_rgb(120, 130, 250),
        Color32::from_rgb(220, 110, 230),
    ];
    COLORS[i % COLORS.len()]
}

/// Draws an ellipsoid (axes in world coordinates) at `centre`, semi-axes × `scale`, clipped to
/// `clip`, with its principal axes as lines and `name` at the end of the longest; returns `true` if
/// an axis was clipped.
fn draw_ellipsoid(
    scene: &mut Scene3d,
    centre: Vec3,
    e: &Ellipsoid3,
    scale: f64,
    clip: f64,
    (fill, edge): (Color32, Color32),
    name: &str,
) -> bool {
    let radii = e.semi_axes.map(|a| (a * scale).min(clip));
    let clipped = e.semi_axes.iter().any(|a| a * scale > clip);
    scene.ellipsoid(centre, space::m3(&e.rotation), space::v3(&radii), fill);
    for (i, axis) in e.axes().iter().enumerate() {
        if radii[i] > 0.0 {
            let half = space::v3(&(axis * radii[i]));
            scene.line(centre - half, centre + half, edge, 1.5);
            if i == 0 {
                scene.label(centre + half * 1.06, name, edge);
            }
        }
    }
    clipped
}
