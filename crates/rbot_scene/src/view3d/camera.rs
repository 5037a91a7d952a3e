//! The orbit camera: a point it looks at, a distance, and two angles, with `z` up (the robotics
//! convention: the ground is the `xy` plane).
//!
//! The eye sits at `target + distance · (cos φ cos ψ, cos φ sin ψ, sin φ)` with azimuth (yaw) `ψ`
//! about `+z` and elevation (pitch) `φ` above the ground plane. The projection is perspective with a
//! vertical field of view `fov_y`, right-handed, depth in `[0, 1]` (wgpu's convention).

use glam::{Mat4, Quat, Vec2, Vec3};

/// An orbit camera around `target`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// The point the camera looks at and orbits around.
    pub target: Vec3,
    /// Distance from the eye to the target, in world units (clamped to [`Self::DISTANCE_RANGE`]).
    pub distance: f32,
    /// Azimuth `ψ` about world `+z`, radians.
    pub yaw: f32,
    /// Elevation `φ` above the `xy` plane, radians, within ±[`Self::MAX_PITCH`].
    pub pitch: f32,
    /// Vertical field of view, radians.
    pub fov_y: f32,
}

/// A ray `origin + t · direction`, `t ≥ 0`, with a unit `direction`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Where the ray starts (the eye).
    pub origin: Vec3,
    /// Unit direction.
    pub direction: Vec3,
}

impl Ray {
    /// The point at parameter `t`.
    pub fn at(&self, t: f32) -> Vec3 {
        self.origin + self.direction * t
    }

    /// Where the ray meets the plane through `point` with normal `normal`, if it does in front of the
    /// origin: `t = n·(p − o) / n·d`.
    pub fn intersect_plane(&self, point: Vec3, normal: Vec3) -> Option<Vec3> {
        let denom = normal.dot(self.direction);
        if denom.abs() < 1e-8 {
            return None;
        }
        let t = normal.dot(point - self.origin) / denom;
        (t.is_finite() && t >= 0.0).then(|| self.at(t))
    }
}

impl OrbitCamera {
    /// The closest and farthest the eye may be from the target.
    pub const DISTANCE_RANGE: (f32, f32) = (0.05, 500.0);
    /// The largest elevation, just short of straight up or down (where "up" would be undefined).
    pub const MAX_PITCH: f32 = 1.55;
    /// How far the target may be panned from the origin, per coordinate.
    pub const TARGET_LIMIT: f32 = 1e3;

    /// A camera looking at `target` from `distance`, azimuth `yaw` and elevation `pitch` (radians),
    /// with a 40° field of view. Values are clamped to the documented ranges; non-finite ones are
    /// replaced by the defaults.
    pub fn new(target: Vec3, distance: f32, yaw: f32, pitch: f32) -> Self {
        let d = Self::default_view();
        let finite_or = |v: f32, or: f32| if v.is_finite() { v } else { or };
        Self {
            target: if target.is_finite() {
                target.clamp(
                    Vec3::splat(-Self::TARGET_LIMIT),
                    Vec3::splat(Self::TARGET_LIMIT),
                )
            } else {
                d.target
            },
            distance: finite_or(distance, d.distance)
                .clamp(Self::DISTANCE_RANGE.0, Self::DISTANCE_RANGE.1),
            yaw: crate::view3d::wrap_angle(finite_or(yaw, d.yaw)),
            pitch: finite_or(pitch, d.pitch).clamp(-Self::MAX_PITCH, Self::MAX_PITCH),
            fov_y: 40_f32.to_radians(),
        }
    }

    /// The default: looking at the origin from 3 units away, from the `+x, +y` quadrant, 25° up.
    pub fn default_view() -> Self {
        Self {
            target: Vec3::ZERO,
            distance: 3.0,
            yaw: 35_f32.to_radians(),
            pitch: 25_f32.to_radians(),
            fov_y: 40_f32.to_radians(),
        }
    }

    /// Unit vector from the target towards the eye.
    pub fn back(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        Vec3::new(cp * cy, cp * sy, sp)
    }

    /// The eye position.
    pub fn eye(&self) -> Vec3 {
        self.target + self.back() * self.distance
    }

    /// The camera's right and up directions (world), forming a right-handed frame with `−back`.
    pub fn right_up(&self) -> (Vec3, Vec3) {
        let back = self.back();
        let right = Vec3::Z.cross(back).normalize_or(Vec3::X);
        let up = back.cross(right);
        (right, up)
    }

    /// `view = look_at(eye, target, +z)` (right-handed).
    pub fn view(&self) -> Mat4 {
        glam::camera::rh::view::look_at_mat4(self.eye(), self.target, Vec3::Z)
    }

    /// The perspective projection (right-handed, depth in `[0, 1]`, the WebGPU/wgpu convention) for a viewport of `aspect = width / height`; near and far planes
    /// scale with the distance so that depth precision follows the zoom.
    pub fn projection(&self, aspect: f32) -> Mat4 {
        let aspect = if aspect.is_finite() && aspect > 0.0 {
            aspect
        } else {
            1.0
        };
        glam::camera::rh::proj::directx::perspective(
            self.fov_y,
            aspect,
            self.distance * 0.01,
            self.distance * 100.0,
        )
    }

    /// `clip_from_world = projection · view`.
    pub fn view_projection(&self, aspect: f32) -> Mat4 {
        self.projection(aspect) * self.view()
    }

    /// Orbit by a pointer movement of `delta` points (drag right turns the scene right, drag down
    /// tilts it towards the viewer): 0.01 rad per point.
    pub fn orbit(&mut self, delta: Vec2) {
        *self = Self::new(
            self.target,
            self.distance,
            self.yaw - delta.x * 0.01,
            self.pitch + delta.y * 0.01,
        );
    }

    /// Pan so that the target follows a pointer movement of `delta` points in a view `height` points
    /// tall: the world moves with the pointer in the plane through the target facing the camera.
    pub fn pan(&mut self, delta: Vec2, height: f32) {
        let world_per_point = 2.0 * self.distance * (0.5 * self.fov_y).tan() / height.max(1.0);
        let (right, up) = self.right_up();
        let target = self.target - (right * delta.x - up * delta.y) * world_per_point;
        *self = Self::new(target, self.distance, self.yaw, self.pitch);
    }

    /// Zoom by `factor` (> 1 moves closer).
    pub fn zoom(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            *self = Self::new(self.target, self.distance / factor, self.yaw, self.pitch);
        }
    }

    /// The ray from the eye through the point `ndc` (normalised device coordinates, `x` right and `y`
    /// up in `[-1, 1]`) of a viewport with aspect ratio `aspect`.
    pub fn ray(&self, ndc: Vec2, aspect: f32) -> Ray {
        let inv = self.view_projection(aspect).inverse();
        let near = inv.project_point3(ndc.extend(0.0));
        let far = inv.project_point3(ndc.extend(1.0));
        let direction = (far - near).normalize_or(-self.back());
        Ray {
            origin: self.eye(),
            direction,
        }
    }

    /// A trackball rotation (world frame) for a pointer drag of `delta` points: dragging right turns
    /// things about the camera's up axis, dragging down about its right axis, 0.01 rad per point.
    /// A lesson applies it as `R ← ΔR · R` to let the student turn a body directly.
    pub fn drag_rotation(&self, delta: Vec2) -> Quat {
        let (right, up) = self.right_up();
        let axis = up * delta.x + right * delta.y;
        let angle = delta.length() * 0.01;
        if angle < 1e-9 || !angle.is_finite() {
            return Quat::IDENTITY;
        }
        Quat::from_axis_angle(axis.normalize_or(Vec3::Z), angle)
    }
}

impl Default for OrbitCamera {
    fn default() -> Self {
        Self::default_view()
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "clamped values are exact copies of the limits"
)]
mod tests {
    use super::*;

    #[test]
    fn eye_is_at_distance_and_projects_target_to_centre() {
        let c = OrbitCamera::new(Vec3::new(1.0, 2.0, 0.5), 4.0, 0.3, 0.4);
        assert!(((c.eye() - c.target).length() - 4.0).abs() < 1e-5);
        let p = c.view_projection(1.5).project_point3(c.target);
        assert!(p.x.abs() < 1e-5 && p.y.abs() < 1e-5 && p.z > 0.0 && p.z < 1.0);
    }

    #[test]
    fn centre_ray_hits_the_target() {
        let c = OrbitCamera::new(Vec3::new(0.2, -0.1, 0.3), 2.0, -1.0, 0.7);
        let r = c.ray(Vec2::ZERO, 1.0);
        let to_target = (c.target - r.origin).normalize();
        assert!(r.direction.dot(to_target) > 0.999_99);
    }

    #[test]
    fn clamps_and_replaces_bad_values() {
        let c = OrbitCamera::new(Vec3::splat(f32::NAN), f32::INFINITY, f32::NAN, 10.0);
        assert_eq!(c.target, Vec3::ZERO);
        assert_eq!(c.distance, OrbitCamera::default_view().distance);
        assert_eq!(
            OrbitCamera::new(Vec3::ZERO, 1e9, 0.0, 0.0).distance,
            OrbitCamera::DISTANCE_RANGE.1
        );
        assert_eq!(c.pitch, OrbitCamera::MAX_PITCH);
        assert!(c.yaw.is_finite());
    }

    #[test]
    fn pan_moves_the_target_with_the_pointer() {
        let mut c = OrbitCamera::default_view();
        let before = c.view_projection(1.0).project_point3(Vec3::ZERO);
        c.pan(Vec2::new(50.0, 0.0), 400.0);
        // The world origin moves right on screen when the pointer drags right.
        let after = c.view_projection(1.0).project_point3(Vec3::ZERO);
        assert!(after.x > before.x + 0.1, "{before} → {after}");
    }
}
