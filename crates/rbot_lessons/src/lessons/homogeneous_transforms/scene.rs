//! The 3D view: the chain's frames joined by dashed lines, the point with its coordinates along the
//! selected frame's axes as three coloured steps, the free vector and the reversed product's frame
//! when asked for, and the home view fitted to them all.

use egui::{Color32, Ui, Vec2 as EVec2};
use nalgebra::{Matrix4, Vector3};
use rbot_core::se3;
use rbot_scene::glam::Vec3;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{AXIS_COLORS, OrbitCamera, Scene3d, TriadStyle};

use super::model::{chain_poses, frame_name, reversed_product};
use crate::space::{self, vector_text};

impl super::HomogeneousTransforms {
    fn extent(&self) -> f64 {
        let poses = chain_poses(&self.frames);
        let world = self.point_in_frames()[0];
        poses
            .iter()
            .map(|g| se3::parts(g).1.norm())
            .chain(std::iter::once(world.norm()))
            .fold(1.0_f64, f64::max)
            .min(30.0)
    }

    /// The home view: looking at the middle of the chain and the point, far enough to see them all.
    pub fn home_camera(&self) -> OrbitCamera {
        let poses = chain_poses(&self.frames);
        let points: Vec<Vector3<f64>> = poses
            .iter()
            .map(|g| se3::parts(g).1)
            .chain(std::iter::once(self.point_in_frames()[0]))
            .collect();
        let lo = points.iter().fold(points[0], |a, b| a.inf(b));
        let hi = points.iter().fold(points[0], |a, b| a.sup(b));
        let centre = (lo + hi) / 2.0;
        let radius = points
            .iter()
            .map(|p| (p - centre).norm())
            .fold(0.6_f64, f64::max);
        OrbitCamera::new(
            space::v3(&centre),
            // Far enough that a portrait-shaped view still shows everything.
            rbot_scene::convert::f(4.2 * radius),
            35_f32.to_radians(),
            24_f32.to_radians(),
        )
    }

    pub(super) fn scene_ui(&mut self, ui: &mut Ui, poses: &[Matrix4<f64>], size: EVec2) {
        let palette = Palette::for_ui(ui);
        let mut scene = Scene3d::new();
        let extent = self.extent();
        let e = rbot_scene::convert::f(extent);
        let spacing = if extent > 6.0 {
            1.0
        } else if extent > 2.0 {
            0.5
        } else {
            0.25
        };
        scene.grid((1.3 * e).ceil(), spacing, palette.grid, palette.grid_axis);
        let triad_len = (0.18 * e).clamp(0.25, 0.6);
        let chain_color = Color32::from_rgb(200, 200, 120);
        for (i, g) in poses.iter().enumerate() {
            let selected = i == self.selected;
            scene.triad(
                space::pose(g),
                &TriadStyle {
                    length: if i == 0 { triad_len * 1.4 } else { triad_len },
                    name: frame_name(i),
                    axis_labels: selected || i == 0,
                    opacity: if selected || i == 0 { 1.0 } else { 0.75 },
                },
            );
            if i > 0 {
                scene.dashed_line(
                    space::v3(&se3::parts(&poses[i - 1]).1),
                    space::v3(&se3::parts(g).1),
                    chain_color,
                    1.5,
                    0.05 * e.max(1.0),
                );
            }
        }
        // The point, and its coordinates along the axes of the selected frame as three steps.
        let coords = self.point_in_frames();
        let world = coords[0];
        let k = self.selected.min(poses.len() - 1);
        let (r, o) = se3::parts(&poses[k]);
        let mut at = o;
        for (axis, color) in AXIS_COLORS.iter().enumerate() {
            let next = at + r.column(axis) * coords[k][axis];
            scene.line(space::v3(&at), space::v3(&next), *color, 2.5);
            at = next;
        }
        scene.sphere(space::v3(&world), 0.025 * e.max(1.0), palette.tip);
        scene.label(
            space::v3(&world) + Vec3::new(0.0, 0.0, 0.08 * e.max(1.0)),
            &format!(
                "p in {{{}}}: {}",
                frame_name(k),
                vector_text(coords[k].as_slice())
            ),
            palette.tip,
        );
        let own = self.point_frame.min(poses.len() - 1);
        scene.dashed_line(
            space::v3(&se3::parts(&poses[own]).1),
            space::v3(&world),
            palette.tip.gamma_multiply(0.7),
            1.0,
            0.04 * e.max(1.0),
        );
        if self.show_vector {
            let v = se3::transform_vector(&poses[k], &Vector3::from(self.point));
            let vector_color = Color32::from_rgb(190, 120, 255);
            let from = space::v3(&se3::parts(&poses[k]).1);
            let radius = 0.012 * e.max(1.0);
            scene.arrow(from, from + space::v3(&v), radius, vector_color);
            scene.arrow(Vec3::ZERO, space::v3(&v), radius, vector_color);
            scene.label(space::v3(&v) * 1.05, "v (w = 0)", vector_color);
        }
        if self.show_reversed {
            let g = reversed_product(&self.frames);
            scene.triad(
                space::pose(&g),
                &TriadStyle {
                    length: triad_len,
                    name: "rev".to_owned(),
                    axis_labels: false,
                    opacity: 0.5,
                },
            );
        }
        let home = self.home_camera();
        space::show_view(ui, "ht_view", &mut self.camera, home, &scene, |v| {
            v.size(size).label(format!(
                "3D view: {} frames, the point at {} in {{s}}",
                poses.len(),
                vector_text(world.as_slice())
            ))
        });
    }
}
