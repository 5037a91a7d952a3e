//! What the views of `manipulability_planar` draw: the 2D view of the arm (workspace circles, the
//! velocity and force ellipses at the tip, the directions a singular arm cannot move, the joint
//! labels, the legend) and the plot of Yoshikawa's w swept over one joint, which sets that joint
//! when clicked.

use egui::{Align2, RichText, Stroke, Ui, Vec2 as EVec2};
use egui_plot::{Line, Plot, PlotPoints, Points, VLine};
use rbot_core::kinematics::workspace_radii;
use rbot_core::manipulability::{Ellipse2, Manipulability, PlanarReport, planar_sweep};
use rbot_scene::glam::Vec2;
use rbot_scene::palette::Palette;
use rbot_scene::{Camera2d, Painter2d, View2d, convert};

use super::{ANGLE_RANGE_DEG, EllipseMode, ManipulabilityPlanar};
use crate::url_state::format_number;

/// Samples in the sweep plot (one per degree, both ends included).
const SWEEP_SAMPLES: usize = 361;

impl ManipulabilityPlanar {
    pub(super) fn home_camera(&self) -> Camera2d {
        let (_, reach) = workspace_radii(self.lengths());
        Camera2d::new(Vec2::ZERO, convert::f(1.6 * reach))
    }

    pub(super) fn scene_ui(&mut self, ui: &mut Ui, report: &PlanarReport, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = self.home_camera();
        let mut camera = self.camera.unwrap_or(home);
        let scene = Scene::new(self, report, palette);
        let (view, ()) = View2d::new(&mut camera, home)
            .size(size)
            .show(ui, |p| scene.draw(p));
        if let Some(w) = view.hover_world {
            ui.painter().text(
                view.response.rect.left_bottom() + EVec2::new(8.0, -8.0),
                Align2::LEFT_BOTTOM,
                format!(
                    "({}, {})",
                    format_number(f64::from(w.x), 2),
                    format_number(f64::from(w.y), 2)
                ),
                egui::FontId::monospace(12.0),
                palette.text,
            );
        }
        if view.camera_changed {
            self.camera = if camera == home { None } else { Some(camera) };
        }
    }

    pub(super) fn plot_ui(&mut self, ui: &mut Ui, report: &PlanarReport, height: f32) {
        let dof = self.robot.dof();
        ui.horizontal(|ui| {
            ui.label("Sweep:");
            for j in 0..dof {
                ui.selectable_value(&mut self.sweep_joint, j, format!("θ{}", j + 1));
            }
            ui.label(RichText::new("(click the plot to set the angle)").weak());
        });
        let joint = self.sweep_joint.min(dof - 1);
        let lengths = self.lengths().to_vec();
        let q = self.joint_angles_rad().to_vec();
        let sweep: Vec<[f64; 2]> = planar_sweep(&lengths, &q, joint, SWEEP_SAMPLES)
            .into_iter()
            .map(|[theta, w]| [theta.to_degrees(), w])
            .collect();
        let current_deg = q[joint].to_degrees();
        let current_w = report.manipulability.yoshikawa;
        let palette = Palette::for_ui(ui);
        let response = Plot::new("mp_sweep_plot")
            .height(height)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .allow_double_click_reset(false)
            .include_x(-180.0)
            .include_x(180.0)
            .include_y(0.0)
            .x_axis_label(format!("θ{} (°)", joint + 1))
            .y_axis_label("w")
            .show(ui, |plot_ui| {
                plot_ui.line(
                    Line::new(format!("w(θ{})", joint + 1), PlotPoints::from(sweep))
                        .color(palette.velocity)
                        .width(2.0),
                );
                plot_ui.vline(VLine::new("current", current_deg).color(palette.joint));
                plot_ui.points(
                    Points::new("pose", vec![[current_deg, current_w]])
                        .radius(4.0)
                        .color(palette.joint),
                );
                let pressed = plot_ui.response().clicked() || plot_ui.response().dragged();
                if pressed {
                    plot_ui.pointer_coordinate()
                } else {
                    None
                }
            });
        if let Some(point) = response.inner {
            let deg = point
                .x
                .clamp(*ANGLE_RANGE_DEG.start(), *ANGLE_RANGE_DEG.end());
            if deg.is_finite() {
                self.arm_mut().q_rad[joint] = deg.to_radians();
            }
        }
    }
}

/// Screen direction (unit, y down) in which to put the label of joint `k`: away from the links that
/// meet there, so that the label never sits on the arm.
fn label_offset(points: &[Vec2], k: usize) -> EVec2 {
    let towards = |from: Vec2, to: Vec2| (to - from).normalize_or_zero();
    let mut links = Vec2::ZERO;
    if k > 0 {
        links += towards(points[k], points[k - 1]);
    } else {
        // The base: pretend a link comes in from below, where the ground symbol is.
        links += Vec2::new(0.0, -1.0);
    }
    if let Some(&next) = points.get(k + 1) {
        links += towards(points[k], next);
    }
    let away = if links.length() > 1e-3 {
        -links.normalize()
    } else {
        // Two links folded straight back on each other: go across them.
        let along = points
            .get(k + 1)
            .map_or(Vec2::X, |&n| towards(points[k], n));
        Vec2::new(-along.y, along.x)
    };
    EVec2::new(away.x, -away.y)
}

/// What the 2D view draws, converted to render precision once per frame.
struct Scene<'a> {
    palette: Palette,
    manipulability: &'a Manipulability,
    points: Vec<Vec2>,
    tip: Vec2,
    reach: f32,
    inner_reach: f32,
    ellipse: EllipseMode,
    force_scale: f32,
    show_workspace: bool,
    hovered_joint: Option<usize>,
}

fn axis(e: &Ellipse2) -> (Vec2, Vec2) {
    (
        convert::vec2(e.major_axis.x, e.major_axis.y),
        convert::vec2(e.minor_axis.x, e.minor_axis.y),
    )
}

impl<'a> Scene<'a> {
    fn new(lesson: &ManipulabilityPlanar, report: &'a PlanarReport, palette: Palette) -> Self {
        let points: Vec<Vec2> = report
            .joint_positions
            .iter()
            .map(|&(x, y)| convert::vec2(x, y))
            .collect();
        Self {
            palette,
            manipulability: &report.manipulability,
            tip: points.last().copied().unwrap_or(Vec2::ZERO),
            points,
            reach: convert::f(report.workspace.1),
            inner_reach: convert::f(report.workspace.0),
            ellipse: lesson.ellipse,
            force_scale: convert::f(lesson.force_scale),
            show_workspace: lesson.show_workspace,
            hovered_joint: lesson.hovered_joint,
        }
    }

    fn draw(&self, p: &Painter2d) {
        let palette = &self.palette;
        p.grid(40.0, palette.grid, palette.grid_axis);
        if self.show_workspace {
            let stroke = Stroke::new(1.0, palette.workspace);
            p.dashed_circle(Vec2::ZERO, self.reach, stroke, 6.0);
            if self.inner_reach > 0.0 {
                p.dashed_circle(Vec2::ZERO, self.inner_reach, stroke, 6.0);
            }
        }
        p.axes(0.25 * self.reach, palette.axis_x, palette.axis_y);
        // Ellipses under the arm so that the links stay visible.
        if self.ellipse.force() {
            self.draw_force_ellipse(p);
        }
        if self.ellipse.velocity() {
            self.draw_velocity_ellipse(p);
        }
        for d in self.manipulability.singular_directions() {
            let dir = convert::vec2(d[0], d[1]) * (0.3 * self.reach);
            let stroke = Stroke::new(2.5, palette.singular);
            p.arrow(self.tip, dir, stroke);
            p.arrow(self.tip, -dir, stroke);
        }
        self.draw_arm(p);
        p.overlay_text(Align2::LEFT_TOP, &self.legend(), palette.text);
    }

    fn draw_force_ellipse(&self, p: &Painter2d) {
        let palette = &self.palette;
        let Some(e) = self.manipulability.force_ellipsoid().ellipse() else {
            return;
        };
        let (major, minor) = axis(&e);
        let stroke = Stroke::new(2.0, palette.force);
        if e.semi_major.is_finite() {
            p.ellipse(
                self.tip,
                self.force_scale * convert::f(e.semi_major),
                self.force_scale * convert::f(e.semi_minor),
                convert::f(e.angle()),
                palette.force_fill,
                stroke,
            );
            return;
        }
        // Unbounded along the singular direction: the structure holds any force there.
        p.line_through(self.tip, major, stroke);
        if e.semi_minor.is_finite() {
            let half = self.force_scale * convert::f(e.semi_minor);
            p.segment(self.tip - minor * half, self.tip + minor * half, stroke);
        }
        p.label(
            self.tip + major * (0.45 * self.reach),
            EVec2::new(62.0, 0.0),
            "force ellipse: ∞",
            palette.force,
        );
    }

    fn draw_velocity_ellipse(&self, p: &Painter2d) {
        let palette = &self.palette;
        let Some(e) = self.manipulability.velocity_ellipsoid().ellipse() else {
            return;
        };
        let (major, minor) = axis(&e);
        p.ellipse(
            self.tip,
            convert::f(e.semi_major),
            convert::f(e.semi_minor),
            convert::f(e.angle()),
            palette.velocity_fill,
            Stroke::new(2.0, palette.velocity),
        );
        let (major, minor) = (
            major * convert::f(e.semi_major),
            minor * convert::f(e.semi_minor),
        );
        let thin = Stroke::new(1.0, palette.velocity);
        p.segment(self.tip - major, self.tip + major, thin);
        p.segment(self.tip - minor, self.tip + minor, thin);
    }

    fn draw_arm(&self, p: &Painter2d) {
        let palette = &self.palette;
        let outline = Stroke::new(1.0, palette.link_outline);
        p.ground(Vec2::ZERO, 12.0, palette.base);
        for (k, w) in self.points.windows(2).enumerate() {
            let fill = if self.hovered_joint == Some(k) {
                palette.joint
            } else {
                palette.link
            };
            p.link(w[0], w[1], 12.0, fill, outline);
        }
        let joints = self.points.len().saturating_sub(1);
        for (k, &pt) in self.points.iter().enumerate().take(joints) {
            let r = if self.hovered_joint == Some(k) {
                7.0
            } else {
                5.0
            };
            p.disc(pt, r, palette.joint, outline);
            p.label(
                pt,
                label_offset(&self.points, k) * 16.0,
                &format!("θ{}", k + 1),
                palette.text,
            );
        }
        p.disc(self.tip, 4.0, palette.tip, outline);
    }

    fn legend(&self) -> String {
        let mut lines = Vec::new();
        if self.ellipse.velocity() {
            lines.push("blue: velocity ellipse, ‖dθ/dt‖ ≤ 1 rad/s, to scale (m/s)".to_owned());
        }
        if self.ellipse.force() {
            lines.push(format!(
                "orange: force ellipse, ‖τ‖ ≤ 1 N·m, scale ×{}",
                format_number(f64::from(self.force_scale), 2)
            ));
        }
        if self.manipulability.is_singular() {
            lines.push("red: direction the tip cannot move".to_owned());
        }
        lines.join("\n")
    }
}
