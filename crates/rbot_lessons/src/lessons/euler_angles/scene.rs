//! The 3D view of `euler_angles`: the gimbal's three rings (in one plane at gimbal lock) and the
//! body on the rotation, which the student drags to turn it.

use egui::{Color32, Ui, Vec2 as EVec2};
use nalgebra::Vector3;
use rbot_core::rotation::{Axis, EulerOrder, elementary, matrix_to_euler};
use rbot_core::so3;
use rbot_scene::glam;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{AXIS_COLORS, OrbitCamera, PickId, PickShape, Scene3d, TriadStyle};

use super::EulerAngles;
use crate::space;

/// The pick id of the body (dragging it turns it).
const BODY: PickId = PickId(1);
/// Half the body's size along its x, y, z axes.
const BODY_HALF: [f32; 3] = [0.45, 0.28, 0.08];

impl EulerAngles {
    /// The camera the view starts from (and returns to).
    pub(super) fn home_camera() -> OrbitCamera {
        OrbitCamera::new(
            glam::Vec3::new(0.0, 0.0, 0.2),
            4.0,
            35f32.to_radians(),
            24f32.to_radians(),
        )
    }

    /// The 3D view: the gimbal, the body on the rotation with its frame; dragging the body turns
    /// it (the angles are read back), the camera follows the student.
    pub(super) fn scene_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = Self::home_camera();
        let mut scene = Scene3d::new();
        space::ground_and_world_frame(&mut scene, &palette, 1.6);
        let r = self.matrix();
        let d = matrix_to_euler(self.order, &r);
        draw_gimbal(&mut scene, self.order, self.angles, d.is_singular());
        let place = space::placement(&r, &Vector3::zeros());
        let half = glam::Vec3::from(BODY_HALF);
        scene.with_pick(BODY, |s| {
            s.cuboid(place, half, Color32::from_rgb(205, 175, 120));
        });
        scene.pickable(
            BODY,
            PickShape::Box {
                world_from_box: place,
                half_extents: half,
            },
        );
        scene.triad(
            place,
            &TriadStyle {
                length: 0.75,
                name: "b".to_owned(),
                ..TriadStyle::default()
            },
        );
        let view = space::show_view(ui, "ea_view", &mut self.camera, home, &scene, |v| {
            v.size(size)
                .label("Body and gimbal (drag the body to turn it)")
        });
        if let Some(drag) = view.drag.filter(|d| d.id == BODY) {
            let camera = self.camera.unwrap_or(home);
            let q = camera.drag_rotation(drag.pointer_delta);
            let (axis, angle) = q.to_axis_angle();
            let w = Vector3::new(f64::from(axis.x), f64::from(axis.y), f64::from(axis.z))
                * f64::from(angle);
            if w.iter().all(|x| x.is_finite()) {
                let turned = so3::exp(&w) * r;
                self.set_rotation(&turned);
            }
        }
    }
}

/// The three rings of a gimbal for `order`: the outer ring turns about the first axis (of {s}), the
/// middle one about the second axis of the outer ring, the inner one about the third axis of the
/// middle ring. Each ring holds its own pivot axis and the next ring's pivot as diameters, so at
/// gimbal lock two rings lie in one plane.
fn draw_gimbal(scene: &mut Scene3d, order: EulerOrder, angles: [f64; 3], locked: bool) {
    let axes = order.axes();
    let f1 = elementary(axes[0], angles[0]);
    let f2 = f1 * elementary(axes[1], angles[1]);
    let f3 = f2 * elementary(axes[2], angles[2]);
    let frames = [f1, f2, f3];
    let radii = [1.35, 1.18, 1.01];
    let other = |a: Axis, b: Axis| {
        [Axis::X, Axis::Y, Axis::Z]
            .into_iter()
            .find(|c| *c != a && *c != b)
            .unwrap_or(Axis::X)
    };
    for n in 0..3 {
        let own = axes[n];
        let next = if n < 2 {
            axes[n + 1]
        } else {
            other(axes[2], axes[1])
        };
        let next = if next == own {
            other(own, axes[1])
        } else {
            next
        };
        let u = frames[n] * own.unit();
        let v = frames[n] * next.unit();
        let color = AXIS_COLORS[own.index()];
        let points: Vec<glam::Vec3> = (0..=72)
            .map(|s| {
                let t = f64::from(s) / 72.0 * std::f64::consts::TAU;
                space::v3(&((u * t.cos() + v * t.sin()) * radii[n]))
            })
            .collect();
        scene.polyline(&points, color, if locked { 4.0 } else { 3.0 });
        // Pivots on the ring's own axis.
        for sign in [-1.0, 1.0] {
            scene.sphere(space::v3(&(u * (sign * radii[n]))), 0.035, color);
        }
        let at = [1.9_f64, 1.2, 0.45][n];
        scene.label(
            space::v3(&((u * at.cos() + v * at.sin()) * (radii[n] + 0.1))),
            &format!("{} ring ({})", ["outer", "middle", "inner"][n], own.name()),
            color,
        );
    }
}
