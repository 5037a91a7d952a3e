//! The 3D view: the body (a box and its frame) turned by `R`, the axis `ω` through the origin, and
//! the arc a body point traces as the angle grows; the home view.

use egui::{Color32, Ui, Vec2 as EVec2};
use nalgebra::{Matrix3, Vector3};
use rbot_core::so3;
use rbot_scene::glam::Vec3;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{OrbitCamera, Scene3d, TriadStyle, Viewport3d};

use super::model::Computed;
use crate::format;
use crate::space::{self, ground_and_world_frame, vector_text};

/// A point fixed in the body, whose path as `θ` grows is drawn as an arc.
const BODY_POINT: [f64; 3] = [0.5, -0.5, 0.4];

/// The home view of the 3D scene.
pub fn home_camera() -> OrbitCamera {
    OrbitCamera::new(
        Vec3::new(0.0, 0.0, 0.15),
        3.4,
        35_f32.to_radians(),
        24_f32.to_radians(),
    )
}

impl super::Rodrigues {
    pub(super) fn scene_ui(&mut self, ui: &mut Ui, c: Option<&Computed>, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let mut scene = Scene3d::new();
        ground_and_world_frame(&mut scene, &palette, 1.2);
        let axis_color = Color32::from_rgb(240, 200, 70);
        let (r, label) = match c {
            Some(c) => {
                let w = c.terms.axis;
                let tip = space::v3(&(w * 1.45));
                scene.dashed_line(-tip, tip, axis_color, 1.5, 0.06);
                scene.arrow(Vec3::ZERO, space::v3(&(w * 1.15)), 0.018, axis_color);
                scene.label(space::v3(&(w * 1.25)), "ω", axis_color);
                draw_arc(&mut scene, &w, self.theta_deg.to_radians(), &palette);
                (
                    c.terms.sum,
                    format!(
                        "3D view: body frame rotated by {} about ω = {}",
                        format::degrees(self.theta_deg.to_radians()),
                        vector_text(w.as_slice())
                    ),
                )
            }
            None => (
                Matrix3::identity(),
                "3D view: no rotation (the axis is zero)".to_owned(),
            ),
        };
        let body = space::placement(&r, &Vector3::zeros());
        scene.cuboid(
            body,
            Vec3::new(0.32, 0.2, 0.1),
            Color32::from_rgba_unmultiplied(150, 160, 180, 150),
        );
        scene.triad(
            body,
            &TriadStyle {
                length: 0.75,
                name: "b".to_owned(),
                ..TriadStyle::default()
            },
        );
        let home = home_camera();
        Viewport3d::new("rd_view", &mut self.camera, home)
            .size(size)
            .label(label)
            .show(ui, &scene);
    }
}

/// The arc a body point traces as the angle grows from 0 to `theta` about the unit `w`, with the
/// point at both ends and the full circle faint.
fn draw_arc(scene: &mut Scene3d, w: &Vector3<f64>, theta: f64, palette: &Palette) {
    let p0 = Vector3::new(BODY_POINT[0], BODY_POINT[1], BODY_POINT[2]);
    let at = |t: f64| space::v3(&(so3::exp(&(w * t)) * p0));
    let circle: Vec<Vec3> = (0..=96)
        .map(|k| at(f64::from(k) / 96.0 * std::f64::consts::TAU))
        .collect();
    scene.polyline(&circle, palette.grid_axis, 1.0);
    let steps = 96;
    let arc: Vec<Vec3> = (0..=steps)
        .map(|k| at(theta * f64::from(k) / f64::from(steps)))
        .collect();
    scene.polyline(&arc, palette.tip, 2.5);
    scene.sphere(at(0.0), 0.03, palette.grid_axis);
    scene.label(at(0.0) + Vec3::new(0.0, 0.0, 0.07), "p(0)", palette.text);
    scene.sphere(at(theta), 0.04, palette.tip);
    scene.label(at(theta) + Vec3::new(0.0, 0.0, 0.08), "p(θ)", palette.tip);
    // The body point is attached to the box by a thin rod from the origin.
    scene.line(Vec3::ZERO, at(theta), palette.tip.gamma_multiply(0.6), 1.0);
}
