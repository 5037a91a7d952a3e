//! The 3D view of `rotation_composition`: the frames after each step, the body on the current
//! frame, the axis and arc of the step being applied, exercise 1's goal frame and the reversed
//! result side by side.

use egui::{Color32, Ui, Vec2 as EVec2};
use nalgebra::{Matrix3, Vector3};
use rbot_core::rotation::{ElementaryRotation, Frame, compose};
use rbot_core::so3;
use rbot_scene::glam;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{AXIS_COLORS, OrbitCamera, Scene3d, TriadStyle};

use super::RotationComposition;
use super::model::{frame_word, reversed};
use crate::space;

/// Where the reversed result is drawn when it is shown side by side.
const REVERSED_ORIGIN: [f64; 3] = [0.0, 1.9, 0.0];

impl RotationComposition {
    /// The camera the view starts from (and returns to): wider when the reversed result is shown.
    pub(super) fn home_camera(&self) -> OrbitCamera {
        if self.show_reverse {
            OrbitCamera::new(
                glam::Vec3::new(0.0, 0.95, 0.3),
                4.4,
                30f32.to_radians(),
                24f32.to_radians(),
            )
        } else {
            OrbitCamera::new(
                glam::Vec3::new(0.0, 0.0, 0.25),
                3.6,
                35f32.to_radians(),
                25f32.to_radians(),
            )
        }
    }

    /// The 3D view: the earlier frames faint, the current frame with its body, the step's axis and
    /// arc, exercise 1's goal and the reversed result if shown; the camera follows the student.
    pub(super) fn scene_ui(&mut self, ui: &mut Ui, frames: &[Matrix3<f64>], size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = self.home_camera();
        let mut scene = Scene3d::new();
        space::ground_and_world_frame(&mut scene, &palette, 1.5);
        let origin = Vector3::zeros();
        // Earlier frames, faint.
        for (j, r) in frames
            .iter()
            .enumerate()
            .take(self.playback.position.min(frames.len()))
            .skip(1)
        {
            scene.triad(
                space::placement(r, &origin),
                &TriadStyle {
                    length: 0.85,
                    opacity: 0.25,
                    name: j.to_string(),
                    axis_labels: false,
                },
            );
        }
        let current = self.shown_rotation(frames);
        // A flat body riding on the current frame.
        scene.cuboid(
            space::placement(&current, &origin),
            glam::Vec3::new(0.42, 0.24, 0.05),
            Color32::from_rgba_unmultiplied(210, 180, 120, 90),
        );
        scene.triad(
            space::placement(&current, &origin),
            &TriadStyle {
                length: 1.0,
                opacity: 1.0,
                name: if self.playback.is_playing() {
                    String::new()
                } else {
                    self.playback.position.to_string()
                },
                axis_labels: true,
            },
        );
        if let Some(k) = self.highlighted_step() {
            draw_step_axis(&mut scene, &self.steps[k], &frames[k]);
        }
        if self.show_goal {
            let goal = compose(&self.build_task());
            scene.triad(
                space::placement(&goal, &origin),
                &TriadStyle {
                    length: 1.15,
                    opacity: 0.55,
                    name: "g".to_owned(),
                    axis_labels: true,
                },
            );
        }
        if self.show_reverse {
            let at = Vector3::from(REVERSED_ORIGIN);
            let r_rev = compose(&reversed(&self.steps));
            scene.triad(
                space::placement(&Matrix3::identity(), &at),
                &TriadStyle {
                    length: 0.55,
                    opacity: 0.35,
                    name: String::new(),
                    axis_labels: false,
                },
            );
            scene.cuboid(
                space::placement(&r_rev, &at),
                glam::Vec3::new(0.42, 0.24, 0.05),
                Color32::from_rgba_unmultiplied(150, 190, 230, 90),
            );
            scene.triad(
                space::placement(&r_rev, &at),
                &TriadStyle {
                    length: 1.0,
                    opacity: 1.0,
                    name: "rev".to_owned(),
                    axis_labels: true,
                },
            );
            scene.label(
                space::v3(&(at + Vector3::new(0.0, 0.0, -0.25))),
                "reversed order",
                palette.text,
            );
        }
        space::show_view(ui, "rc_view", &mut self.camera, home, &scene, |v| {
            v.size(size).label("Frames after each step")
        });
    }
}

/// The step's axis through the origin (dashed) and the arc swept by the frame axis it moves most.
fn draw_step_axis(scene: &mut Scene3d, step: &ElementaryRotation, before: &Matrix3<f64>) {
    let e = step.axis.unit();
    let axis = match step.frame {
        Frame::Fixed => e,
        Frame::Current => before * e,
    };
    let color = AXIS_COLORS[step.axis.index()];
    scene.dashed_line(
        space::v3(&(-axis * 1.35)),
        space::v3(&(axis * 1.35)),
        color,
        2.0,
        0.06,
    );
    scene.label(
        space::v3(&(axis * 1.45)),
        &format!("{} {} axis", frame_word(step.frame), step.axis.name()),
        color,
    );
    // The column of the previous frame farthest from the axis traces the turn.
    let moving = (0..3)
        .map(|c| before.column(c).into_owned())
        .max_by(|a, b| {
            let off = |v: &Vector3<f64>| (v - axis * axis.dot(v)).norm();
            off(a).total_cmp(&off(b))
        })
        .unwrap_or_else(Vector3::x);
    let points: Vec<glam::Vec3> = (0..=32)
        .map(|i| {
            let t = f64::from(i) / 32.0;
            space::v3(&(so3::exp(&(axis * (step.angle * t))) * moving * 0.7))
        })
        .collect();
    scene.polyline(&points, color, 2.5);
}
