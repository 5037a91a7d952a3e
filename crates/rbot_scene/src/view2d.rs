//! A planar view: world coordinates with `y` up (metres, or whatever length unit the lesson uses)
//! drawn into an egui rectangle, with pan, zoom and reset.
//!
//! The mapping is `screen = screen_from_world · world`, a [`glam::Affine2`] made of a uniform scale
//! (pixels per world unit), a flip of `y` (screens grow downwards) and a translation. Aspect ratio is
//! always 1:1, so circles stay circles and an ellipse's shape on screen is its true shape.
//!
//! Input: drag with the primary (unless turned off), middle or secondary button to pan, pinch or
//! ctrl/⌘ + scroll to zoom about the pointer,
//! double-click (or the ⟲ button) to return to the lesson's home view. Plain scrolling is left to the
//! page so that a view embedded in a long lesson does not trap the scroll wheel.

use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Shape, Stroke, Ui, Vec2 as EVec2};
use glam::{Affine2, Vec2};

/// Which part of the world a [`View2d`] shows: the point at the centre and how much of the world fits
/// between the centre and the nearer edge of the view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera2d {
    /// World point at the centre of the view.
    pub center: Vec2,
    /// World distance from the centre to the nearer edge (half the shorter side); `> 0`.
    pub half_extent: f32,
}

impl Camera2d {
    /// The smallest and largest `half_extent` a user can zoom to.
    pub const EXTENT_RANGE: (f32, f32) = (1e-3, 1e4);

    /// How far from the origin the centre can be panned, per coordinate.
    pub const CENTER_LIMIT: f32 = 1e6;

    /// A camera centred on `center` showing `half_extent` to the nearer edge. The extent is clamped to
    /// [`Self::EXTENT_RANGE`] and each centre coordinate to ±[`Self::CENTER_LIMIT`]; non-finite values
    /// become 1 and 0.
    pub fn new(center: Vec2, half_extent: f32) -> Self {
        let half_extent = if half_extent.is_finite() {
            half_extent.clamp(Self::EXTENT_RANGE.0, Self::EXTENT_RANGE.1)
        } else {
            1.0
        };
        let center = if center.is_finite() {
            center.clamp(
                Vec2::splat(-Self::CENTER_LIMIT),
                Vec2::splat(Self::CENTER_LIMIT),
            )
        } else {
            Vec2::ZERO
        };
        Self {
            center,
            half_extent,
        }
    }

    /// Pixels per world unit in a view rectangle of `size` points.
    pub fn pixels_per_unit(&self, size: EVec2) -> f32 {
        0.5 * size.x.min(size.y).max(1.0) / self.half_extent
    }

    /// The transform from world to screen for a view occupying `rect`.
    pub fn screen_from_world(&self, rect: Rect) -> Affine2 {
        let s = self.pixels_per_unit(rect.size());
        let c = rect.center();
        // screen = (c.x + s (x − cx), c.y − s (y − cy))
        Affine2::from_cols_array(&[
            s,
            0.0,
            0.0,
            -s,
            c.x - s * self.center.x,
            c.y + s * self.center.y,
        ])
    }
}

impl Default for Camera2d {
    fn default() -> Self {
        Self::new(Vec2::ZERO, 1.0)
    }
}

/// A planar view widget; see the [module documentation](self).
pub struct View2d<'a> {
    camera: &'a mut Camera2d,
    home: Camera2d,
    size: EVec2,
    background: Option<Color32>,
    primary_pans: bool,
}

/// What happened in a [`View2d`] this frame.
pub struct ViewResponse {
    /// The egui response of the whole view (hover, drag, click).
    pub response: egui::Response,
    /// The pointer position in world coordinates, if the pointer is over the view.
    pub hover_world: Option<Vec2>,
    /// `true` if the camera moved this frame (pan, zoom or reset).
    pub camera_changed: bool,
}

impl<'a> View2d<'a> {
    /// A view showing `camera`, which the user can pan and zoom; `home` is where reset returns.
    pub fn new(camera: &'a mut Camera2d, home: Camera2d) -> Self {
        Self {
            camera,
            home,
            size: EVec2::new(400.0, 400.0),
            background: None,
            primary_pans: true,
        }
    }

    /// Whether a primary-button (or one-finger) drag pans the view (default `true`). Editors that
    /// paint with the primary button turn it off; the middle and secondary buttons always pan.
    #[must_use]
    pub fn primary_drag_pans(mut self, pans: bool) -> Self {
        self.primary_pans = pans;
        self
    }

    /// Size of the view in points (default 400 × 400). Non-finite or tiny sizes are raised to 32.
    #[must_use]
    pub fn size(mut self, size: EVec2) -> Self {
        let fix = |v: f32| if v.is_finite() { v.max(32.0) } else { 32.0 };
        self.size = EVec2::new(fix(size.x), fix(size.y));
        self
    }

    /// Fill the view with this colour before drawing (default: the palette's background).
    #[must_use]
    pub fn background(mut self, color: Color32) -> Self {
        self.background = Some(color);
        self
    }

    /// Allocates the view, handles pan and zoom, then calls `draw` with a painter in world coordinates.
    pub fn show<R>(self, ui: &mut Ui, draw: impl FnOnce(&Painter2d) -> R) -> (ViewResponse, R) {
        let Self {
            camera,
            home,
            size,
            background,
            primary_pans,
        } = self;
        let (response, painter) = ui.allocate_painter(size, Sense::click_and_drag());
        let rect = response.rect;
        let before = *camera;

        if (primary_pans && response.dragged_by(egui::PointerButton::Primary))
            || response.dragged_by(egui::PointerButton::Middle)
            || response.dragged_by(egui::PointerButton::Secondary)
        {
            let delta = response.drag_delta();
            let s = camera.pixels_per_unit(rect.size());
            *camera = Camera2d::new(
                camera.center - Vec2::new(delta.x / s, -delta.y / s),
                camera.half_extent,
            );
        }
        if response.hovered() {
            let zoom = ui.input(egui::InputState::zoom_delta);
            if zoom.is_finite() && zoom > 0.0 && (zoom - 1.0).abs() > f32::EPSILON {
                // Zoom about the pointer: keep the world point under it fixed.
                if let Some(pointer) = response.hover_pos() {
                    let world_before = to_world(camera, rect, pointer);
                    *camera = Camera2d::new(camera.center, camera.half_extent / zoom);
                    let world_after = to_world(camera, rect, pointer);
                    *camera = Camera2d::new(
                        camera.center + world_before - world_after,
                        camera.half_extent,
                    );
                }
            }
        }
        if response.double_clicked() {
            *camera = home;
        }
        let palette = crate::palette::Palette::for_ui(ui);
        painter.rect_filled(rect, 0.0, background.unwrap_or(palette.background));
        let painter = painter.with_clip_rect(rect);
        let p = Painter2d {
            painter,
            rect,
            screen_from_world: camera.screen_from_world(rect),
            world_from_screen: camera.screen_from_world(rect).inverse(),
            pixels_per_unit: camera.pixels_per_unit(rect.size()),
        };
        let result = draw(&p);
        // A small reset button in the top-right corner.
        let button_rect = Rect::from_min_size(
            Pos2::new(rect.max.x - 26.0, rect.min.y + 4.0),
            EVec2::splat(22.0),
        );
        // A child Ui, so that the button does not move the parent's cursor.
        let mut button_ui = ui.new_child(egui::UiBuilder::new().max_rect(button_rect));
        let reset = button_ui
            .add(egui::Button::new("⟲").small())
            .on_hover_text("Reset the view (or double-click the view)");
        if reset.clicked() {
            *camera = home;
            ui.ctx().request_repaint();
        }

        let hover_world = response.hover_pos().map(|pos| p.to_world(pos));
        (
            ViewResponse {
                response,
                hover_world,
                camera_changed: *camera != before,
            },
            result,
        )
    }
}

fn to_world(camera: &Camera2d, rect: Rect, pos: Pos2) -> Vec2 {
    camera
        .screen_from_world(rect)
        .inverse()
        .transform_point2(Vec2::new(pos.x, pos.y))
}

/// Draws in world coordinates into a [`View2d`]; sizes ending in `_px` are screen points, the others
/// world units.
pub struct Painter2d {
    painter: egui::Painter,
    rect: Rect,
    screen_from_world: Affine2,
    world_from_screen: Affine2,
    pixels_per_unit: f32,
}

impl Painter2d {
    /// The egui painter underneath, clipped to the view.
    pub fn egui_painter(&self) -> &egui::Painter {
        &self.painter
    }

    /// The screen rectangle of the view.
    pub fn rect(&self) -> Rect {
        self.rect
    }

    /// Pixels (points) per world unit.
    pub fn pixels_per_unit(&self) -> f32 {
        self.pixels_per_unit
    }

    /// Maps a world point to the screen.
    pub fn to_screen(&self, world: Vec2) -> Pos2 {
        let p = self.screen_from_world.transform_point2(world);
        Pos2::new(p.x, p.y)
    }

    /// Maps a screen point to the world.
    pub fn to_world(&self, screen: Pos2) -> Vec2 {
        self.world_from_screen
            .transform_point2(Vec2::new(screen.x, screen.y))
    }

    /// The world rectangle visible in the view, as (min, max) corners.
    pub fn visible_world(&self) -> (Vec2, Vec2) {
        let a = self.to_world(self.rect.left_bottom());
        let b = self.to_world(self.rect.right_top());
        (a.min(b), a.max(b))
    }

    /// A grid with "nice" spacing (1, 2 or 5 × 10ᵏ world units, at least `min_spacing_px` apart), the
    /// two lines through the origin emphasised.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "grid indices of the visible window are small integers"
    )]
    pub fn grid(&self, min_spacing_px: f32, color: Color32, axis_color: Color32) {
        let spacing = nice_spacing(min_spacing_px / self.pixels_per_unit);
        let (lo, hi) = self.visible_world();
        let thin = Stroke::new(1.0, color);
        let axis = Stroke::new(1.0, axis_color);
        let mut lines = Vec::new();
        // Vertical lines (x = k·spacing), then horizontal ones (y = k·spacing).
        for (from, to, along_x) in [(lo.x, hi.x, true), (lo.y, hi.y, false)] {
            for k in (from / spacing).floor() as i64..=(to / spacing).ceil() as i64 {
                let c = k as f32 * spacing;
                let (a, b) = if along_x {
                    (Vec2::new(c, lo.y), Vec2::new(c, hi.y))
                } else {
                    (Vec2::new(lo.x, c), Vec2::new(hi.x, c))
                };
                let stroke = if k == 0 { axis } else { thin };
                lines.push(Shape::line_segment(
                    [self.to_screen(a), self.to_screen(b)],
                    stroke,
                ));
            }
        }
        self.painter.extend(lines);
    }

    /// The world frame at the origin: an `x` and a `y` arrow of `length` world units, labelled.
    pub fn axes(&self, length: f32, x_color: Color32, y_color: Color32) {
        let o = Vec2::ZERO;
        self.arrow(o, Vec2::new(length, 0.0), Stroke::new(2.0, x_color));
        self.arrow(o, Vec2::new(0.0, length), Stroke::new(2.0, y_color));
        self.label(Vec2::new(length, 0.0), EVec2::new(4.0, 10.0), "x", x_color);
        self.label(Vec2::new(0.0, length), EVec2::new(10.0, -4.0), "y", y_color);
    }

    /// A straight segment between two world points.
    pub fn segment(&self, a: Vec2, b: Vec2, stroke: Stroke) {
        self.painter
            .line_segment([self.to_screen(a), self.to_screen(b)], stroke);
    }

    /// A polyline through world points.
    pub fn polyline(&self, points: &[Vec2], stroke: Stroke) {
        let points: Vec<Pos2> = points.iter().map(|&p| self.to_screen(p)).collect();
        self.painter.add(Shape::line(points, stroke));
    }

    /// A link drawn as a capsule (a thick bar with round ends) `width_px` wide from `a` to `b`.
    pub fn link(&self, a: Vec2, b: Vec2, width_px: f32, fill: Color32, outline: Stroke) {
        let (sa, sb) = (self.to_screen(a), self.to_screen(b));
        let r = 0.5 * width_px;
        let d = sb - sa;
        let len = d.length();
        let points: Vec<Pos2> = if len < 1e-3 {
            circle_points(sa, r, 24)
        } else {
            // Half circle around b then around a, in screen space.
            let dir = d / len;
            let angle = dir.y.atan2(dir.x);
            let half = 12;
            let mut pts = Vec::with_capacity(2 * (half + 1));
            for (center, start) in [
                (sb, angle - std::f32::consts::FRAC_PI_2),
                (sa, angle + std::f32::consts::FRAC_PI_2),
            ] {
                for k in 0..=half {
                    let t = start + std::f32::consts::PI * k as f32 / half as f32;
                    pts.push(center + r * EVec2::new(t.cos(), t.sin()));
                }
            }
            pts
        };
        self.painter
            .add(Shape::convex_polygon(points, fill, outline));
    }

    /// A disc of screen radius `radius_px` at a world point.
    pub fn disc(&self, center: Vec2, radius_px: f32, fill: Color32, stroke: Stroke) {
        self.painter
            .circle(self.to_screen(center), radius_px, fill, stroke);
    }

    /// A circle of world radius `radius` (e.g. a workspace boundary), outline only.
    pub fn circle(&self, center: Vec2, radius: f32, stroke: Stroke) {
        self.painter.circle_stroke(
            self.to_screen(center),
            radius * self.pixels_per_unit,
            stroke,
        );
    }

    /// A dashed circle of world radius `radius`.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "the dash count is clamped to 8..=2048 right after the cast"
    )]
    pub fn dashed_circle(&self, center: Vec2, radius: f32, stroke: Stroke, dash_px: f32) {
        let c = self.to_screen(center);
        let r = radius * self.pixels_per_unit;
        let n =
            ((std::f32::consts::TAU * r / (2.0 * dash_px.max(1.0))).ceil() as usize).clamp(8, 2048);
        let mut shapes = Vec::with_capacity(n);
        for k in 0..n {
            let t0 = std::f32::consts::TAU * k as f32 / n as f32;
            let t1 = t0 + 0.5 * std::f32::consts::TAU / n as f32;
            shapes.push(Shape::line_segment(
                [
                    c + r * EVec2::new(t0.cos(), -t0.sin()),
                    c + r * EVec2::new(t1.cos(), -t1.sin()),
                ],
                stroke,
            ));
        }
        self.painter.extend(shapes);
    }

    /// A filled ellipse centred at `center` with semi-axes `semi_major` along the world direction
    /// `major_angle` (radians from `x`, counter-clockwise) and `semi_minor` across it. Both semi-axes
    /// must be finite; a zero semi-axis draws a segment.
    pub fn ellipse(
        &self,
        center: Vec2,
        semi_major: f32,
        semi_minor: f32,
        major_angle: f32,
        fill: Color32,
        stroke: Stroke,
    ) {
        if !(semi_major.is_finite() && semi_minor.is_finite()) {
            return;
        }
        let (s, c) = major_angle.sin_cos();
        let e1 = Vec2::new(c, s);
        let e2 = Vec2::new(-s, c);
        let n = 96;
        let points: Vec<Pos2> = (0..n)
            .map(|k| {
                let t = std::f32::consts::TAU * k as f32 / n as f32;
                self.to_screen(center + e1 * (semi_major * t.cos()) + e2 * (semi_minor * t.sin()))
            })
            .collect();
        self.painter
            .add(Shape::convex_polygon(points, fill, stroke));
    }

    /// A line through `point` along `direction`, long enough to cross the whole view (for unbounded
    /// things such as an infinite ellipse axis).
    pub fn line_through(&self, point: Vec2, direction: Vec2, stroke: Stroke) {
        let dir = direction.normalize_or_zero();
        if dir == Vec2::ZERO {
            return;
        }
        let (lo, hi) = self.visible_world();
        let reach = (hi - lo).length() + (point - 0.5 * (lo + hi)).length();
        self.segment(point - dir * reach, point + dir * reach, stroke);
    }

    /// An arrow from `from` along the world vector `vector`, with a head sized in screen points.
    pub fn arrow(&self, from: Vec2, vector: Vec2, stroke: Stroke) {
        let a = self.to_screen(from);
        let b = self.to_screen(from + vector);
        let d = b - a;
        let len = d.length();
        self.painter.line_segment([a, b], stroke);
        if len > 1.0 {
            let dir = d / len;
            let head = (4.0 + 3.0 * stroke.width).min(0.5 * len);
            let normal = EVec2::new(-dir.y, dir.x);
            let tip = b;
            let left = b - dir * head + normal * (0.5 * head);
            let right = b - dir * head - normal * (0.5 * head);
            self.painter.add(Shape::convex_polygon(
                vec![tip, left, right],
                stroke.color,
                Stroke::NONE,
            ));
        }
    }

    /// A ground symbol (a filled wedge with hatching) under a fixed base at `at`.
    pub fn ground(&self, at: Vec2, size_px: f32, color: Color32) {
        let c = self.to_screen(at);
        let h = size_px;
        let tri = vec![c, c + EVec2::new(-0.6 * h, h), c + EVec2::new(0.6 * h, h)];
        self.painter
            .add(Shape::convex_polygon(tri, color, Stroke::NONE));
        let y = c.y + h;
        let stroke = Stroke::new(1.0, color);
        self.painter.line_segment(
            [Pos2::new(c.x - 0.9 * h, y), Pos2::new(c.x + 0.9 * h, y)],
            stroke,
        );
        for k in 0..5 {
            let x = c.x - 0.8 * h + 0.4 * h * k as f32;
            self.painter.line_segment(
                [Pos2::new(x, y), Pos2::new(x - 0.3 * h, y + 0.35 * h)],
                stroke,
            );
        }
    }

    /// Text at a world point, shifted by `offset_px` on screen, centred there.
    pub fn label(&self, at: Vec2, offset_px: EVec2, text: &str, color: Color32) {
        self.painter.text(
            self.to_screen(at) + offset_px,
            Align2::CENTER_CENTER,
            text,
            FontId::proportional(13.0),
            color,
        );
    }

    /// Text anchored to a corner of the view (e.g. a legend), `anchor` choosing the corner.
    pub fn overlay_text(&self, anchor: Align2, text: &str, color: Color32) {
        let margin = 8.0;
        let pos = match anchor {
            Align2::LEFT_TOP => self.rect.left_top() + EVec2::splat(margin),
            Align2::RIGHT_TOP => self.rect.right_top() + EVec2::new(-margin - 28.0, margin),
            Align2::LEFT_BOTTOM => self.rect.left_bottom() + EVec2::new(margin, -margin),
            Align2::RIGHT_BOTTOM => self.rect.right_bottom() + EVec2::new(-margin, -margin),
            _ => self.rect.center(),
        };
        self.painter
            .text(pos, anchor, text, FontId::proportional(13.0), color);
    }
}

fn circle_points(center: Pos2, r: f32, n: usize) -> Vec<Pos2> {
    (0..n)
        .map(|k| {
            let t = std::f32::consts::TAU * k as f32 / n as f32;
            center + r * EVec2::new(t.cos(), t.sin())
        })
        .collect()
}

/// The smallest of 1, 2 or 5 × 10ᵏ that is at least `min` (for grid spacing); `min` must be positive.
pub fn nice_spacing(min: f32) -> f32 {
    if !(min.is_finite() && min > 0.0) {
        return 1.0;
    }
    let exp = min.log10().floor();
    let base = 10f32.powf(exp);
    for m in [1.0, 2.0, 5.0, 10.0] {
        if m * base >= min {
            return m * base;
        }
    }
    10.0 * base
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;

    #[test]
    fn world_to_screen_flips_y_and_round_trips() {
        let cam = Camera2d::new(Vec2::new(1.0, 2.0), 2.0);
        let rect = Rect::from_min_size(Pos2::new(10.0, 20.0), EVec2::new(200.0, 100.0));
        let t = cam.screen_from_world(rect);
        // The camera centre lands on the rectangle centre.
        let c = t.transform_point2(cam.center);
        assert!((c - Vec2::new(110.0, 70.0)).length() < 1e-4, "{c}");
        // Half the shorter side (50 px) is 2 world units: 25 px per unit; y goes up.
        let p = t.transform_point2(cam.center + Vec2::new(1.0, 1.0));
        assert!((p - Vec2::new(135.0, 45.0)).length() < 1e-4, "{p}");
        let back = t.inverse().transform_point2(p);
        assert!((back - (cam.center + Vec2::ONE)).length() < 1e-5, "{back}");
    }

    #[test]
    fn camera_rejects_bad_values() {
        let cam = Camera2d::new(Vec2::new(f32::NAN, 0.0), f32::INFINITY);
        assert_eq!(cam, Camera2d::new(Vec2::ZERO, 1.0));
        let far = Camera2d::new(Vec2::new(1e9, -1e9), 1.0);
        assert_eq!(
            far.center,
            Vec2::new(Camera2d::CENTER_LIMIT, -Camera2d::CENTER_LIMIT)
        );
        assert_eq!(
            Camera2d::new(Vec2::ZERO, 0.0).half_extent,
            Camera2d::EXTENT_RANGE.0
        );
    }

    #[test]
    fn grid_spacing_is_nice() {
        assert_eq!(nice_spacing(0.3), 0.5);
        assert_eq!(nice_spacing(1.0), 1.0);
        assert_eq!(nice_spacing(1.1), 2.0);
        assert!((nice_spacing(0.011) - 0.02).abs() < 1e-7);
        assert_eq!(nice_spacing(f32::NAN), 1.0);
    }
}
