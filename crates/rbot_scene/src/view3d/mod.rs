//! The 3D viewport: a wgpu renderer drawn inside egui through egui-wgpu paint callbacks.
//!
//! A lesson builds a [`Scene3d`] each frame — lit meshes (boxes, cylinders, capsules, spheres, cones
//! and arrows, ellipsoids), coordinate-frame triads, lines, a ground grid, labels, pickable handles —
//! and shows it with [`Viewport3d::show`], which also runs the [`OrbitCamera`]:
//!
//! | input | effect |
//! |---|---|
//! | drag (mouse, one finger) | orbit about the target |
//! | right- or middle-drag, shift + drag, two-finger drag | pan |
//! | pinch, ctrl/⌘ + scroll | zoom |
//! | double-click, the ⟲ button | back to the lesson's home view |
//! | arrows (after clicking the view) | orbit; with shift: pan; `+`/`-`: zoom; Home: reset |
//!
//! Dragging a pickable (a [`Scene3d::handle`] or any [`Scene3d::pickable`] shape) does not move the
//! camera: the drag is reported in [`View3dResponse::drag`] for the lesson to act on. Plain scrolling
//! is left to the page, as in [`crate::view2d`].
//!
//! The world is right-handed with `z` up; lengths are whatever the lesson uses (metres). Rendering
//! (see [`render`]) needs [`install`] to have been called once with the egui-wgpu render state; the app
//! and the test harness do that.

mod camera;
pub mod mesh;
pub mod render;
mod scene;

pub use camera::{OrbitCamera, Ray};
pub use render::{install, install_for_pass};
pub use scene::{
    AXIS_COLORS, Label3d, Line3d, MeshInstance, PickId, PickShape, Primitive, Scene3d, TriadStyle,
    subscript,
};

use egui::{Color32, Pos2, Rect, Sense, Ui, Vec2 as EVec2};
use glam::{Vec2, Vec3};

/// `a` wrapped to `(−π, π]`.
pub(crate) fn wrap_angle(a: f32) -> f32 {
    use std::f32::consts::{PI, TAU};
    let r = (a + PI).rem_euclid(TAU) - PI;
    if r <= -PI { r + TAU } else { r }
}

/// A drag that started on a pickable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PickDrag {
    /// What is being dragged.
    pub id: PickId,
    /// Pointer movement this frame, in points (screen `y` down).
    pub pointer_delta: Vec2,
    /// Movement this frame of the grabbed point within the plane through it facing the camera.
    pub world_delta: Vec3,
    /// Where the grabbed point is now.
    pub point: Vec3,
    /// `true` on the first frame of the drag.
    pub started: bool,
}

/// What happened in a [`Viewport3d`] this frame.
pub struct View3dResponse {
    /// The egui response of the whole view.
    pub response: egui::Response,
    /// The pickable under the pointer (or being dragged).
    pub hovered: Option<PickId>,
    /// A drag of a pickable in progress.
    pub drag: Option<PickDrag>,
    /// `true` if the camera moved this frame.
    pub camera_changed: bool,
}

#[derive(Clone, Copy, Debug)]
struct ActiveDrag {
    id: PickId,
    point: Vec3,
}

/// A 3D view of a [`Scene3d`] seen through an [`OrbitCamera`].
pub struct Viewport3d<'a> {
    id_salt: egui::IdSalt,
    camera: &'a mut OrbitCamera,
    home: OrbitCamera,
    size: EVec2,
    background: Option<Color32>,
    label: String,
}

impl<'a> Viewport3d<'a> {
    /// A view identified by `id_salt` (unique within the lesson) looking through `camera`; `home` is
    /// where reset returns.
    pub fn new(
        id_salt: impl egui::AsIdSalt,
        camera: &'a mut OrbitCamera,
        home: OrbitCamera,
    ) -> Self {
        Self {
            id_salt: egui::IdSalt::new(id_salt),
            camera,
            home,
            size: EVec2::new(480.0, 360.0),
            background: None,
            label: "3D view".to_owned(),
        }
    }

    /// Size in points (default 480 × 360); non-finite or tiny sizes are raised to 32.
    #[must_use]
    pub fn size(mut self, size: EVec2) -> Self {
        let fix = |v: f32| if v.is_finite() { v.max(32.0) } else { 32.0 };
        self.size = EVec2::new(fix(size.x), fix(size.y));
        self
    }

    /// Background colour (default: the palette's).
    #[must_use]
    pub fn background(mut self, color: Color32) -> Self {
        self.background = Some(color);
        self
    }

    /// The accessible name of the view (screen readers, AccessKit tests).
    #[must_use]
    pub fn label(mut self, label: impl Into<String>) -> Self {
        self.label = label.into();
        self
    }

    /// Allocates the view, handles camera input and picking, and paints `scene`.
    #[expect(
        clippy::too_many_lines,
        reason = "input, picking and painting of one widget"
    )]
    pub fn show(self, ui: &mut Ui, scene: &Scene3d) -> View3dResponse {
        let Self {
            id_salt,
            camera,
            home,
            size,
            background,
            label,
        } = self;
        let id = ui.make_persistent_id(id_salt);
        let (rect, _) = ui.allocate_exact_size(size, Sense::hover());
        let response = ui.interact(rect, id, Sense::click_and_drag());
        response
            .widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, ui.is_enabled(), &label));
        let before = *camera;
        let aspect = rect.width() / rect.height().max(1.0);
        let ray_at = |camera: &OrbitCamera, pos: Pos2| {
            let ndc = Vec2::new(
                (pos.x - rect.min.x) / rect.width() * 2.0 - 1.0,
                1.0 - (pos.y - rect.min.y) / rect.height() * 2.0,
            );
            camera.ray(ndc, aspect)
        };
        let drag_key = id.with("pick_drag");

        // Picking and drags.
        let mut drag = None;
        let mut active: Option<ActiveDrag> = ui.data(|d| d.get_temp(drag_key));
        if response.drag_started_by(egui::PointerButton::Primary)
            && let Some(pos) = response.interact_pointer_pos()
        {
            // egui reports a drag only after the pointer has moved a few points: pick where the
            // button went down, then catch up to where the pointer is now.
            let origin = ui.input(|i| i.pointer.press_origin()).unwrap_or(pos);
            if let Some((pid, _, grabbed)) = scene.pick(&ray_at(camera, origin)) {
                let point = ray_at(camera, pos)
                    .intersect_plane(grabbed, camera.back())
                    .unwrap_or(grabbed);
                active = Some(ActiveDrag { id: pid, point });
                drag = Some(PickDrag {
                    id: pid,
                    pointer_delta: Vec2::new(pos.x - origin.x, pos.y - origin.y),
                    world_delta: point - grabbed,
                    point,
                    started: true,
                });
            }
        } else if let Some(a) = active
            && response.dragged()
            && let Some(pos) = response.interact_pointer_pos()
        {
            let ray = ray_at(camera, pos);
            let normal = camera.back();
            let point = ray.intersect_plane(a.point, normal).unwrap_or(a.point);
            let d = response.drag_delta();
            drag = Some(PickDrag {
                id: a.id,
                pointer_delta: Vec2::new(d.x, d.y),
                world_delta: point - a.point,
                point,
                started: false,
            });
            active = Some(ActiveDrag { id: a.id, point });
        }
        if !response.dragged() && !response.drag_started() {
            active = None;
        }
        ui.data_mut(|d| {
            if let Some(a) = active {
                d.insert_temp(drag_key, a);
            } else {
                d.remove::<ActiveDrag>(drag_key);
            }
        });

        // Camera.
        let touch = ui.input(egui::InputState::multi_touch);
        if let Some(t) = touch.filter(|_| response.hovered() || response.dragged()) {
            camera.pan(
                Vec2::new(t.translation_delta.x, t.translation_delta.y),
                rect.height(),
            );
        } else if active.is_none() && response.dragged() {
            let d = response.drag_delta();
            let d = Vec2::new(d.x, d.y);
            let shift = ui.input(|i| i.modifiers.shift);
            if response.dragged_by(egui::PointerButton::Secondary)
                || response.dragged_by(egui::PointerButton::Middle)
                || shift
            {
                camera.pan(d, rect.height());
            } else {
                camera.orbit(d);
            }
        }
        if response.hovered() {
            let zoom = ui.input(egui::InputState::zoom_delta);
            if zoom.is_finite() && zoom > 0.0 && (zoom - 1.0).abs() > f32::EPSILON {
                camera.zoom(zoom);
            }
        }
        if response.clicked() || response.drag_started() {
            response.request_focus();
        }
        if response.has_focus() {
            ui.memory_mut(|m| {
                m.set_focus_lock_filter(
                    id,
                    egui::EventFilter {
                        horizontal_arrows: true,
                        vertical_arrows: true,
                        ..egui::EventFilter::default()
                    },
                );
            });
            keyboard(ui, camera, home, rect.height());
        }
        if response.double_clicked() {
            *camera = home;
        }

        let hovered = drag.map(|d| d.id).or_else(|| {
            response
                .hover_pos()
                .and_then(|pos| scene.pick(&ray_at(camera, pos)))
                .map(|p| p.0)
        });

        // Paint.
        let palette = crate::palette::Palette::for_ui(ui);
        let background = background.unwrap_or(palette.background);
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 0.0, background);
        let ppp = ui.ctx().pixels_per_point();
        let clip_from_world = camera.view_projection(aspect);
        let eye = camera.eye();
        let (right, up) = camera.right_up();
        let light = camera.back() * 0.6 + up * 0.7 + right * 0.35;
        let px = |v: f32| (v * ppp).round().max(0.0);
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "rounded, non-negative pixel sizes of an on-screen rectangle"
        )]
        let size_px = [px(rect.width()) as u32, px(rect.height()) as u32];
        let frame = render::Frame {
            id,
            size_px,
            origin_px: [px(rect.min.x), px(rect.min.y)],
            pixels_per_point: ppp,
            camera: render::camera_uniform(
                clip_from_world,
                eye,
                light,
                [px(rect.width()), px(rect.height())],
                ppp,
            ),
            clear: render::clear_color(background),
            content: render::Content::new(scene, eye, hovered),
        };
        painter.add(egui_wgpu::Callback::new_paint_callback(
            rect,
            render::ViewCallback(frame),
        ));

        // Labels on top, at projected points in front of the eye.
        let font = egui::FontId::proportional(13.0);
        for l in &scene.labels {
            let clip = clip_from_world * l.at.extend(1.0);
            if clip.w <= 1e-6 {
                continue;
            }
            let ndc = clip.truncate() / clip.w;
            if ndc.z > 1.0 || ndc.x.abs() > 1.0 || ndc.y.abs() > 1.0 {
                continue;
            }
            let pos = Pos2::new(
                rect.min.x + (ndc.x + 1.0) * 0.5 * rect.width(),
                rect.min.y + (1.0 - ndc.y) * 0.5 * rect.height(),
            );
            // A dark halo keeps labels readable over bright meshes.
            let galley = painter.layout_no_wrap(l.text.clone(), font.clone(), l.color);
            // Centred on its point, but kept inside the view so that text near an edge stays whole.
            let r = egui::Align2::CENTER_CENTER.anchor_size(pos, galley.size());
            let inner = rect.shrink(3.0);
            let shift = EVec2::new(
                (inner.min.x - r.min.x).max(0.0) + (inner.max.x - r.max.x).min(0.0),
                (inner.min.y - r.min.y).max(0.0) + (inner.max.y - r.max.y).min(0.0),
            );
            let r = r.translate(shift);
            painter.rect_filled(r.expand(1.0), 3.0, background.gamma_multiply(0.55));
            painter.galley(r.min, galley, l.color);
        }
        if scene.rejected > 0 {
            painter.text(
                rect.left_bottom() + EVec2::new(6.0, -6.0),
                egui::Align2::LEFT_BOTTOM,
                format!(
                    "{} item(s) not drawn: their coordinates are not finite (NaN or ∞)",
                    scene.rejected
                ),
                egui::FontId::proportional(12.0),
                palette.singular,
            );
        }
        if response.has_focus() {
            painter.rect_stroke(
                rect.shrink(1.0),
                0.0,
                ui.visuals().selection.stroke,
                egui::StrokeKind::Inside,
            );
        }
        let button_rect = Rect::from_min_size(
            Pos2::new(rect.max.x - 26.0, rect.min.y + 4.0),
            EVec2::splat(22.0),
        );
        let mut button_ui = ui.new_child(egui::UiBuilder::new().max_rect(button_rect));
        let reset = button_ui.add(egui::Button::new("⟲").small()).on_hover_text(
            "Reset the view (or double-click it). Drag to orbit, right-drag or shift-drag to \
                 pan, pinch or ctrl + scroll to zoom; after a click, arrow keys orbit.",
        );
        if reset.clicked() {
            *camera = home;
        }
        let camera_changed = *camera != before;
        if camera_changed {
            ui.ctx().request_repaint();
        }
        View3dResponse {
            response,
            hovered,
            drag,
            camera_changed,
        }
    }
}

fn keyboard(ui: &Ui, camera: &mut OrbitCamera, home: OrbitCamera, height: f32) {
    use egui::Key;
    let (shift, pressed) = ui.input(|i| {
        let keys = [
            Key::ArrowLeft,
            Key::ArrowRight,
            Key::ArrowUp,
            Key::ArrowDown,
            Key::Plus,
            Key::Equals,
            Key::Minus,
            Key::Home,
        ];
        (i.modifiers.shift, keys.map(|k| i.key_pressed(k)))
    });
    let step = 30.0;
    let dirs = [
        Vec2::new(-step, 0.0),
        Vec2::new(step, 0.0),
        Vec2::new(0.0, -step),
        Vec2::new(0.0, step),
    ];
    for (k, d) in dirs.iter().enumerate() {
        if pressed[k] {
            if shift {
                camera.pan(*d, height);
            } else {
                camera.orbit(*d * (5.0_f32.to_radians() / (step * 0.01)));
            }
        }
    }
    if pressed[4] || pressed[5] {
        camera.zoom(1.15);
    }
    if pressed[6] {
        camera.zoom(1.0 / 1.15);
    }
    if pressed[7] {
        *camera = home;
    }
}
