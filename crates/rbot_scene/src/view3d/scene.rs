//! What a lesson draws: a list of lit mesh instances, lines, labels and pickable shapes in world
//! coordinates (`f32`, `z` up). Build a [`Scene3d`] every frame and hand it to
//! [`super::Viewport3d::show`].

use egui::Color32;
use glam::{Affine3A, Mat3, Mat4, Quat, Vec3};

use super::camera::Ray;

/// The unit meshes an instance can use (see [`super::mesh`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Primitive {
    /// The cube `[-1, 1]³`.
    Cube,
    /// Radius 1 around `+z`, `z ∈ [0, 1]`.
    Cylinder,
    /// Base radius 1 at `z = 0`, apex at `z = 1`.
    Cone,
    /// The unit sphere.
    Sphere,
}

impl Primitive {
    /// Every primitive, in the order the renderer stores their meshes.
    pub const ALL: [Self; 4] = [Self::Cube, Self::Cylinder, Self::Cone, Self::Sphere];

    pub(crate) fn index(self) -> usize {
        match self {
            Self::Cube => 0,
            Self::Cylinder => 1,
            Self::Cone => 2,
            Self::Sphere => 3,
        }
    }
}

/// Identifies something the student can point at or drag; lessons choose the numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PickId(pub u32);

/// One lit mesh: a unit primitive placed by `model`, in one colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshInstance {
    /// Which unit mesh.
    pub primitive: Primitive,
    /// World from unit-shape transform (may scale non-uniformly, even to zero along an axis).
    pub model: Mat4,
    /// Colour; alpha < 255 draws it translucent, after the opaque ones.
    pub color: Color32,
    /// The pickable this mesh belongs to (highlighted while hovered or dragged).
    pub pick: Option<PickId>,
}

/// A straight line with a constant width on screen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line3d {
    /// Start.
    pub a: Vec3,
    /// End.
    pub b: Vec3,
    /// Colour.
    pub color: Color32,
    /// Width in points.
    pub width: f32,
}

/// Text drawn on top of the view at a projected world point.
#[derive(Clone, Debug, PartialEq)]
pub struct Label3d {
    /// World position of the anchor.
    pub at: Vec3,
    /// The text.
    pub text: String,
    /// Colour.
    pub color: Color32,
}

/// A shape that [`super::Viewport3d`] ray-casts for hovering and dragging.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PickShape {
    /// A ball.
    Sphere {
        /// Centre.
        center: Vec3,
        /// Radius.
        radius: f32,
    },
    /// An oriented box: `world_from_box` maps `[-h, h]` (per axis) into the world.
    Box {
        /// Rigid placement of the box centre.
        world_from_box: Affine3A,
        /// Half extents.
        half_extents: Vec3,
    },
}

impl PickShape {
    /// The ray parameter of the first hit, if any (`t ≥ 0`).
    pub fn hit(&self, ray: &Ray) -> Option<f32> {
        match *self {
            Self::Sphere { center, radius } => {
                // |o + t d − c|² = r²  →  t² + 2 b t + c = 0 with b = d·(o − c).
                let oc = ray.origin - center;
                let b = ray.direction.dot(oc);
                let c = oc.length_squared() - radius * radius;
                let disc = b * b - c;
                if !disc.is_finite() || disc < 0.0 {
                    return None;
                }
                let s = disc.sqrt();
                [-b - s, -b + s].into_iter().find(|t| *t >= 0.0)
            }
            Self::Box {
                world_from_box,
                half_extents,
            } => {
                // Slab test in the box frame.
                let inv = world_from_box.inverse();
                let o = inv.transform_point3(ray.origin);
                let d = inv.transform_vector3(ray.direction);
                let (mut t0, mut t1) = (0.0_f32, f32::INFINITY);
                for k in 0..3 {
                    if d[k].abs() < 1e-12 {
                        if o[k].abs() > half_extents[k] {
                            return None;
                        }
                        continue;
                    }
                    let a = (-half_extents[k] - o[k]) / d[k];
                    let b = (half_extents[k] - o[k]) / d[k];
                    t0 = t0.max(a.min(b));
                    t1 = t1.min(a.max(b));
                }
                (t0 <= t1 && t0.is_finite()).then_some(t0)
            }
        }
    }
}

/// How a coordinate frame is drawn by [`Scene3d::triad`].
#[derive(Clone, Debug, PartialEq)]
pub struct TriadStyle {
    /// Axis length in world units.
    pub length: f32,
    /// Opacity in `[0, 1]` (ghost frames of earlier steps are faint).
    pub opacity: f32,
    /// The frame's name, drawn at its origin (empty: none). Axis tips get `x`, `y`, `z` with this name
    /// as a subscript-like suffix, e.g. `x₁` for a frame named `1`.
    pub name: String,
    /// Whether to label the axis tips.
    pub axis_labels: bool,
}

impl Default for TriadStyle {
    fn default() -> Self {
        Self {
            length: 1.0,
            opacity: 1.0,
            name: String::new(),
            axis_labels: true,
        }
    }
}

/// The axis colours of triads: `x` red, `y` green, `z` blue (as in every robotics tool).
pub const AXIS_COLORS: [Color32; 3] = [
    Color32::from_rgb(228, 72, 72),
    Color32::from_rgb(86, 196, 98),
    Color32::from_rgb(72, 132, 240),
];

/// Everything one frame of a 3D view shows.
#[derive(Clone, Debug, Default)]
pub struct Scene3d {
    pub(crate) meshes: Vec<MeshInstance>,
    pub(crate) lines: Vec<Line3d>,
    pub(crate) labels: Vec<Label3d>,
    pub(crate) picks: Vec<(PickId, PickShape)>,
    pub(crate) current_pick: Option<PickId>,
    /// Items dropped because they had non-finite coordinates (reported by the viewport).
    pub(crate) rejected: usize,
}

/// The rotation taking `+z` to the unit vector `dir` (shortest arc).
fn z_to(dir: Vec3) -> Quat {
    Quat::from_rotation_arc(Vec3::Z, dir)
}

fn finite_mat(m: &Mat4) -> bool {
    m.is_finite()
}

impl Scene3d {
    /// An empty scene.
    pub fn new() -> Self {
        Self::default()
    }

    /// The number of items refused so far because of non-finite coordinates.
    pub fn rejected(&self) -> usize {
        self.rejected
    }

    /// `true` if nothing has been added.
    pub fn is_empty(&self) -> bool {
        self.meshes.is_empty() && self.lines.is_empty() && self.labels.is_empty()
    }

    /// The mesh instances added so far (for tests and statistics).
    pub fn meshes(&self) -> &[MeshInstance] {
        &self.meshes
    }

    /// The lines added so far.
    pub fn lines(&self) -> &[Line3d] {
        &self.lines
    }

    /// The labels added so far.
    pub fn labels(&self) -> &[Label3d] {
        &self.labels
    }

    /// Runs `add` with every mesh it adds belonging to the pickable `id` (highlighted on hover).
    pub fn with_pick(&mut self, id: PickId, add: impl FnOnce(&mut Self)) {
        let before = self.current_pick.replace(id);
        add(self);
        self.current_pick = before;
    }

    /// Registers a pickable shape: hovering or dragging it is reported by the viewport.
    pub fn pickable(&mut self, id: PickId, shape: PickShape) {
        let ok = match shape {
            PickShape::Sphere { center, radius } => center.is_finite() && radius.is_finite(),
            PickShape::Box {
                world_from_box,
                half_extents,
            } => world_from_box.is_finite() && half_extents.is_finite(),
        };
        if ok {
            self.picks.push((id, shape));
        } else {
            self.rejected += 1;
        }
    }

    /// Adds one unit primitive placed by `model`.
    pub fn mesh(&mut self, primitive: Primitive, model: Mat4, color: Color32) {
        if finite_mat(&model) {
            self.meshes.push(MeshInstance {
                primitive,
                model,
                color,
                pick: self.current_pick,
            });
        } else {
            self.rejected += 1;
        }
    }

    /// A box with the given half extents, placed (rigidly) by `world_from_box`.
    pub fn cuboid(&mut self, world_from_box: Affine3A, half_extents: Vec3, color: Color32) {
        let model = Mat4::from(world_from_box) * Mat4::from_scale(half_extents);
        self.mesh(Primitive::Cube, model, color);
    }

    /// A ball.
    pub fn sphere(&mut self, center: Vec3, radius: f32, color: Color32) {
        let model =
            Mat4::from_scale_rotation_translation(Vec3::splat(radius), Quat::IDENTITY, center);
        self.mesh(Primitive::Sphere, model, color);
    }

    /// An ellipsoid with semi-axes `radii` along the columns of `rotation`, centred at `center`. Zero
    /// radii are drawn flat (a disc or a segment), as a collapsed ellipsoid at a singularity should be.
    pub fn ellipsoid(&mut self, center: Vec3, rotation: Mat3, radii: Vec3, color: Color32) {
        let model =
            Mat4::from_translation(center) * Mat4::from_mat3(rotation) * Mat4::from_scale(radii);
        self.mesh(Primitive::Sphere, model, color);
    }

    /// A solid cylinder of `radius` from `a` to `b` (nothing if `a = b`).
    pub fn cylinder(&mut self, a: Vec3, b: Vec3, radius: f32, color: Color32) {
        let d = b - a;
        let len = d.length();
        if !(len.is_finite() && a.is_finite() && radius.is_finite()) {
            self.rejected += 1;
            return;
        }
        if len < 1e-9 {
            return;
        }
        let model =
            Mat4::from_scale_rotation_translation(Vec3::new(radius, radius, len), z_to(d / len), a);
        self.mesh(Primitive::Cylinder, model, color);
    }

    /// A capsule (a cylinder with hemispherical ends) of `radius` from `a` to `b`.
    pub fn capsule(&mut self, a: Vec3, b: Vec3, radius: f32, color: Color32) {
        self.cylinder(a, b, radius, color);
        self.sphere(a, radius, color);
        self.sphere(b, radius, color);
    }

    /// A cone with base radius `radius` centred at `base` and its apex at `apex`.
    pub fn cone(&mut self, base: Vec3, apex: Vec3, radius: f32, color: Color32) {
        let d = apex - base;
        let len = d.length();
        if !(len.is_finite() && base.is_finite() && radius.is_finite()) {
            self.rejected += 1;
            return;
        }
        if len < 1e-9 {
            return;
        }
        let model = Mat4::from_scale_rotation_translation(
            Vec3::new(radius, radius, len),
            z_to(d / len),
            base,
        );
        self.mesh(Primitive::Cone, model, color);
    }

    /// An arrow from `from` to `to`: a shaft of `radius` and a cone head 2.2× as wide, at most a
    /// third of the length long.
    pub fn arrow(&mut self, from: Vec3, to: Vec3, radius: f32, color: Color32) {
        let d = to - from;
        let len = d.length();
        if !(len.is_finite() && from.is_finite()) {
            self.rejected += 1;
            return;
        }
        if len < 1e-9 {
            return;
        }
        let head = (radius * 5.0).min(len / 3.0);
        let neck = to - d / len * head;
        self.cylinder(from, neck, radius, color);
        self.cone(neck, to, radius * 2.2, color);
    }

    /// A coordinate frame: three arrows along the columns of the rotation part of `world_from_frame`
    /// (`x` red, `y` green, `z` blue), a small ball at the origin and optional labels.
    pub fn triad(&mut self, world_from_frame: Affine3A, style: &TriadStyle) {
        let o = Vec3::from(world_from_frame.translation);
        let r = style.length * 0.035;
        let alpha = style.opacity.clamp(0.0, 1.0);
        let fade = |c: Color32| c.gamma_multiply(alpha);
        let names = ["x", "y", "z"];
        for k in 0..3 {
            let axis = Vec3::from(world_from_frame.matrix3.col(k));
            let tip = o + axis * style.length;
            self.arrow(o, tip, r, fade(AXIS_COLORS[k]));
            if style.axis_labels {
                let text = format!("{}{}", names[k], subscript(&style.name));
                self.label(
                    o + axis * (style.length * 1.12),
                    &text,
                    fade(AXIS_COLORS[k]),
                );
            }
        }
        self.sphere(o, r * 1.6, fade(Color32::from_gray(210)));
        if !style.name.is_empty() {
            self.label(
                o - (Vec3::from(world_from_frame.matrix3.col(0))
                    + Vec3::from(world_from_frame.matrix3.col(1)))
                    * (style.length * 0.12),
                &format!("{{{}}}", style.name),
                fade(Color32::from_gray(220)),
            );
        }
    }

    /// A line of constant on-screen `width` (points).
    pub fn line(&mut self, a: Vec3, b: Vec3, color: Color32, width: f32) {
        if a.is_finite() && b.is_finite() && width.is_finite() {
            self.lines.push(Line3d { a, b, color, width });
        } else {
            self.rejected += 1;
        }
    }

    /// Consecutive points joined by lines.
    pub fn polyline(&mut self, points: &[Vec3], color: Color32, width: f32) {
        for w in points.windows(2) {
            self.line(w[0], w[1], color, width);
        }
    }

    /// A dashed line: dashes of `dash` world units with equal gaps.
    pub fn dashed_line(&mut self, a: Vec3, b: Vec3, color: Color32, width: f32, dash: f32) {
        let len = (b - a).length();
        if !(len.is_finite() && dash.is_finite() && dash > 0.0) {
            self.line(a, b, color, width);
            return;
        }
        let n = (len / dash).ceil().min(400.0);
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "n is a small positive count (≤ 400)"
        )]
        let n = n as u32;
        let step = 1.0 / n.max(1) as f32;
        for k in (0..n).step_by(2) {
            let t0 = k as f32 * step;
            let t1 = ((k + 1) as f32 * step).min(1.0);
            self.line(a.lerp(b, t0), a.lerp(b, t1), color, width);
        }
    }

    /// The ground grid in the `z = 0` plane: lines every `spacing` out to ±`half_size`, the lines
    /// through the origin drawn in `axis_color`.
    pub fn grid(&mut self, half_size: f32, spacing: f32, color: Color32, axis_color: Color32) {
        if !(half_size.is_finite() && spacing.is_finite() && spacing > 0.0 && half_size > 0.0) {
            self.rejected += 1;
            return;
        }
        let n = (half_size / spacing).floor().min(200.0);
        #[expect(
            clippy::cast_possible_truncation,
            reason = "n is a small count (≤ 200)"
        )]
        let n = n as i32;
        let h = n as f32 * spacing;
        for k in -n..=n {
            let c = k as f32 * spacing;
            let (col, w) = if k == 0 {
                (axis_color, 1.5)
            } else {
                (color, 1.0)
            };
            self.line(Vec3::new(c, -h, 0.0), Vec3::new(c, h, 0.0), col, w);
            self.line(Vec3::new(-h, c, 0.0), Vec3::new(h, c, 0.0), col, w);
        }
    }

    /// Text anchored at a world point (drawn in screen space, on top).
    pub fn label(&mut self, at: Vec3, text: &str, color: Color32) {
        if at.is_finite() {
            self.labels.push(Label3d {
                at,
                text: text.to_owned(),
                color,
            });
        } else {
            self.rejected += 1;
        }
    }

    /// A draggable handle: a ball registered as pickable under `id`.
    pub fn handle(&mut self, id: PickId, center: Vec3, radius: f32, color: Color32) {
        self.with_pick(id, |s| s.sphere(center, radius, color));
        self.pickable(id, PickShape::Sphere { center, radius });
    }

    /// The nearest pickable hit by `ray`: its id, the ray parameter and the world point.
    pub fn pick(&self, ray: &Ray) -> Option<(PickId, f32, Vec3)> {
        self.picks
            .iter()
            .filter_map(|(id, shape)| shape.hit(ray).map(|t| (*id, t)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(id, t)| (id, t, ray.at(t)))
    }
}

/// `name` in Unicode subscript digits and letters where they exist (e.g. `"1"` → `"₁"`), else `_name`.
pub fn subscript(name: &str) -> String {
    let map = |c: char| -> Option<char> {
        Some(match c {
            '0' => '₀',
            '1' => '₁',
            '2' => '₂',
            '3' => '₃',
            '4' => '₄',
            '5' => '₅',
            '6' => '₆',
            '7' => '₇',
            '8' => '₈',
            '9' => '₉',
            _ => return None,
        })
    };
    if name.is_empty() {
        return String::new();
    }
    name.chars()
        .map(map)
        .collect::<Option<String>>()
        .unwrap_or_else(|| format!("_{name}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_and_box_picking() {
        let ray = Ray {
            origin: Vec3::new(0.0, 0.0, 5.0),
            direction: Vec3::NEG_Z,
        };
        let s = PickShape::Sphere {
            center: Vec3::ZERO,
            radius: 1.0,
        };
        assert!((s.hit(&ray).unwrap() - 4.0).abs() < 1e-5);
        let b = PickShape::Box {
            world_from_box: Affine3A::from_translation(Vec3::new(0.0, 0.0, 1.0)),
            half_extents: Vec3::splat(0.5),
        };
        assert!((b.hit(&ray).unwrap() - 3.5).abs() < 1e-5);
        let miss = PickShape::Sphere {
            center: Vec3::new(3.0, 0.0, 0.0),
            radius: 1.0,
        };
        assert_eq!(miss.hit(&ray), None);
        let mut scene = Scene3d::new();
        scene.pickable(PickId(1), s);
        scene.pickable(PickId(2), b);
        assert_eq!(
            scene.pick(&ray).map(|p| p.0),
            Some(PickId(2)),
            "nearest wins"
        );
    }

    #[test]
    fn non_finite_items_are_counted_not_drawn() {
        let mut s = Scene3d::new();
        s.sphere(Vec3::new(f32::NAN, 0.0, 0.0), 1.0, Color32::RED);
        s.line(Vec3::ZERO, Vec3::splat(f32::INFINITY), Color32::RED, 1.0);
        s.arrow(Vec3::ZERO, Vec3::X, 0.1, Color32::RED);
        assert_eq!(s.rejected(), 2);
        assert_eq!(s.meshes().len(), 2, "the arrow is a shaft and a head");
    }

    #[test]
    fn subscripts() {
        assert_eq!(subscript("12"), "₁₂");
        assert_eq!(subscript("tool"), "_tool");
        assert_eq!(subscript(""), "");
    }
}
