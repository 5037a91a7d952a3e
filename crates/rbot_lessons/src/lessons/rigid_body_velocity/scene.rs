//! The 3D view: the body at `t = 0` (faint) and at `t`, the picked point's path over the whole time
//! range, its velocity and its handle (dragged to move the point on the body), and `ω` at the
//! origin of `{b}`.

use egui::{RichText, Ui, Vec2 as EVec2};
use nalgebra::Vector3;
use rbot_core::se3;
use rbot_scene::glam::Vec3;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{Scene3d, TriadStyle, Viewport3d};

use crate::lessons::screws_and_twists::faint_body;
use crate::space::{self, ground_and_world_frame, v3};

use super::model::Report;
use super::{
    BODY_HALF, PATH_SAMPLES, POINT_HANDLE, POSITION_LIMIT, RigidBodyVelocity, TIME_RANGE,
    home_camera,
};

impl RigidBodyVelocity {
    pub(super) fn scene_ui(&mut self, ui: &mut Ui, r: Option<&Report>, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let mut scene = Scene3d::new();
        ground_and_world_frame(&mut scene, &palette, 3.0);
        let half = v3(&Vector3::from(BODY_HALF));
        if let Ok(t0) = self.start_pose() {
            faint_body(
                &mut scene,
                &t0,
                half,
                egui::Color32::from_rgba_unmultiplied(120, 170, 230, 50),
                0.35,
            );
        }
        if let Some(r) = r {
            // The point's path over the whole time range.
            let p_b = self.point();
            #[expect(
                clippy::cast_precision_loss,
                reason = "sample counts are small integers"
            )]
            let path: Vec<Vec3> = (0..=PATH_SAMPLES)
                .filter_map(|k| {
                    let time = TIME_RANGE.end() * (k as f64) / (PATH_SAMPLES as f64);
                    self.pose_at(time)
                        .ok()
                        .map(|t| v3(&se3::transform_point(&t, &p_b)))
                })
                .collect();
            scene.polyline(&path, palette.joint.gamma_multiply(0.5), 1.5);
            scene.cuboid(
                space::pose(&r.t),
                half,
                egui::Color32::from_rgb(120, 170, 230),
            );
            scene.triad(
                space::pose(&r.t),
                &TriadStyle {
                    length: 0.55,
                    name: "b".to_owned(),
                    ..TriadStyle::default()
                },
            );
            let tip = r.point_s + r.point_vel_s;
            scene.arrow(
                v3(&r.point_s),
                v3(&tip),
                0.02,
                egui::Color32::from_gray(235),
            );
            scene.label(
                v3(&tip) + Vec3::new(0.0, 0.0, 0.1),
                "ṗ",
                egui::Color32::from_gray(235),
            );
            // The angular velocity ω_s drawn at the origin of {b}.
            let origin = se3::parts(&r.t).1;
            let w = se3::angular(&r.spatial);
            if w.norm() > rbot_core::NEAR_ZERO {
                scene.arrow(v3(&origin), v3(&(origin + w)), 0.02, palette.velocity);
                scene.label(v3(&(origin + w * 1.1)), "ω", palette.velocity);
            }
            scene.handle(POINT_HANDLE, v3(&r.point_s), 0.06, palette.joint);
        }
        let response = Viewport3d::new("rbv_view", &mut self.camera, home_camera())
            .size(size)
            .label("3D view: the moving body and the picked point")
            .show(ui, &scene);
        if let (Some(d), Some(r)) = (response.drag, r)
            && d.id == POINT_HANDLE
        {
            let moved = r.point_s
                + Vector3::new(
                    f64::from(d.world_delta.x),
                    f64::from(d.world_delta.y),
                    f64::from(d.world_delta.z),
                );
            let p_b = se3::transform_point(&se3::inverse(&r.t), &moved);
            if p_b.iter().all(|x| x.is_finite()) {
                for k in 0..3 {
                    self.point[k] = p_b[k].clamp(-POSITION_LIMIT, POSITION_LIMIT);
                }
                self.clock.pause();
            }
        }
        ui.label(
            RichText::new(
                "Blue box: the body at time t (faint: at t = 0). Yellow ball: the picked point, with \
                 its path and its velocity (white arrow, 1 s long). Blue arrow: ω.",
            )
            .weak(),
        );
    }
}
