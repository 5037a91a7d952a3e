//! The 3D view: the home pose, the screw axis through `q`, the helix traced by the origin of `{b}`
//! (the travelled part brighter), the body at `e^{[S]θt}` and the wrench on its line of action —
//! with the faint start-pose body and the narrow layout's view size `rigid_body_velocity` shares.

use egui::{Color32, RichText, Ui, Vec2 as EVec2};
use nalgebra::Matrix4;
use rbot_core::screw::Pitch;
use rbot_core::se3;
use rbot_scene::glam::Vec3;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{Scene3d, TriadStyle, Viewport3d};

use crate::space::{self, ground_and_world_frame, v3};

use super::model::Report;
use super::{HELIX_SAMPLES, ScrewsAndTwists, body_home, home_camera};

/// The 3D view's size in the narrow layout: the whole width, 0.8 of it high (220 to 420 points).
pub(crate) fn narrow_view_size(ui: &Ui) -> EVec2 {
    let width = ui.available_width();
    EVec2::new(width, (0.8 * width).clamp(220.0, 420.0))
}

/// A body at its start pose, faint: a translucent box (`fill`) of half extents `half` and a faded
/// frame of axes `axis_length` long, without axis labels.
pub(crate) fn faint_body(
    scene: &mut Scene3d,
    pose: &Matrix4<f64>,
    half: Vec3,
    fill: Color32,
    axis_length: f32,
) {
    scene.cuboid(space::pose(pose), half, fill);
    scene.triad(
        space::pose(pose),
        &TriadStyle {
            length: axis_length,
            opacity: 0.35,
            axis_labels: false,
            ..TriadStyle::default()
        },
    );
}

impl ScrewsAndTwists {
    pub(super) fn scene_ui(&mut self, ui: &mut Ui, r: Option<&Report>, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let mut scene = Scene3d::new();
        ground_and_world_frame(&mut scene, &palette, 3.0);
        let home = body_home();
        let body_color = Color32::from_rgb(200, 140, 80);
        let half = Vec3::new(0.25, 0.15, 0.1);
        let axis_color = Color32::from_rgb(236, 200, 90);
        // The home pose, faint.
        faint_body(
            &mut scene,
            &home,
            half,
            Color32::from_rgba_unmultiplied(200, 140, 80, 60),
            0.4,
        );
        if let Some(r) = r {
            let d = r.axis.direction;
            let through = if r.axis.pitch.is_infinite() {
                self.q()
            } else {
                r.axis.point
            };
            scene.line(
                v3(&(through - d * 6.0)),
                v3(&(through + d * 6.0)),
                axis_color,
                2.5,
            );
            scene.label(v3(&(through + d * 2.6)), "screw axis", axis_color);
            if !r.axis.pitch.is_infinite() {
                scene.sphere(v3(&self.q()), 0.05, axis_color);
                scene.label(v3(&self.q()) + Vec3::new(0.0, 0.0, -0.15), "q", axis_color);
                if r.axis.point.norm() > 1e-6 {
                    scene.dashed_line(
                        Vec3::ZERO,
                        v3(&r.axis.point),
                        Color32::from_gray(170),
                        1.5,
                        0.06,
                    );
                }
            }
            // The helix traced by the body origin.
            let origin = se3::parts(&home).1;
            #[expect(
                clippy::cast_precision_loss,
                reason = "sample counts are small integers"
            )]
            let path: Vec<Vec3> = (0..=HELIX_SAMPLES)
                .map(|k| {
                    let x = r.total * (k as f64) / (HELIX_SAMPLES as f64);
                    v3(&se3::transform_point(&r.screw.exp(x), &origin))
                })
                .collect();
            scene.polyline(&path, palette.velocity.gamma_multiply(0.45), 1.5);
            let done = {
                #[expect(
                    clippy::cast_possible_truncation,
                    clippy::cast_sign_loss,
                    reason = "t ∈ [0, 1] times a small count"
                )]
                let n = (self.clock.t.clamp(0.0, 1.0) * HELIX_SAMPLES as f64).round() as usize;
                n
            };
            let mut travelled: Vec<Vec3> = path[..=done.min(HELIX_SAMPLES)].to_vec();
            travelled.push(v3(&se3::transform_point(&r.transform, &origin)));
            scene.polyline(&travelled, palette.velocity, 3.0);
            // The body at θ t.
            let now = r.transform * home;
            scene.cuboid(space::pose(&now), half, body_color);
            scene.triad(
                space::pose(&now),
                &TriadStyle {
                    length: 0.5,
                    name: "b".to_owned(),
                    ..TriadStyle::default()
                },
            );
        }
        self.draw_wrench(&mut scene, &palette);
        let label = "3D view: screw axis, helix and body";
        let response = Viewport3d::new("st_view", &mut self.camera, home_camera())
            .size(size)
            .label(label)
            .show(ui, &scene);
        let _ = response;
        ui.label(
            RichText::new(
                "Yellow: the screw axis. Blue: the helix traced by the origin of {b}. Orange arrow: \
                 the wrench's force on its line of action.",
            )
            .weak(),
        );
    }

    fn draw_wrench(&self, scene: &mut Scene3d, palette: &Palette) {
        let wrench = self.wrench();
        let Ok(a) = wrench.axis() else { return };
        match a.pitch {
            Pitch::Finite(_) => {
                let f = wrench.force();
                let len = (0.8 * f.norm()).clamp(0.4, 2.0);
                scene.dashed_line(
                    v3(&(a.point - a.direction * 5.0)),
                    v3(&(a.point + a.direction * 5.0)),
                    palette.force.gamma_multiply(0.6),
                    1.5,
                    0.1,
                );
                // The arrow ends at the line's point nearest to the origin, pushing on it.
                let tail = a.point - a.direction * len;
                scene.arrow(v3(&tail), v3(&a.point), 0.025, palette.force);
                scene.label(v3(&tail) + Vec3::new(0.0, 0.0, 0.12), "F", palette.force);
            }
            Pitch::Infinite => {
                let len = (0.5 * wrench.moment().norm()).clamp(0.3, 2.0);
                let tip = a.direction * len;
                scene.arrow(Vec3::ZERO, v3(&tip), 0.025, palette.force);
                scene.label(
                    v3(&tip) + Vec3::new(0.0, 0.0, 0.12),
                    "couple m",
                    palette.force,
                );
            }
        }
    }
}
