//! From the core's `f64` to the renderer's `f32`, in one place.
//!
//! The mathematics is done in `f64` by `rbot_core`; drawing uses `f32` (what GPUs and egui take).
//! The narrowing loses nothing visible (about 7 significant digits, far below a pixel) and maps
//! values beyond `f32`'s range to ±∞, which the painters treat as unbounded.

/// `x` as an `f32` for drawing.
#[expect(
    clippy::cast_possible_truncation,
    reason = "render precision: f32 keeps ~7 digits, far below a pixel"
)]
pub fn f(x: f64) -> f32 {
    x as f32
}

/// A world point or vector `(x, y)` for drawing.
pub fn vec2(x: f64, y: f64) -> glam::Vec2 {
    glam::Vec2::new(f(x), f(y))
}

/// A world point or vector `(x, y, z)` for drawing.
pub fn vec3(v: [f64; 3]) -> glam::Vec3 {
    glam::Vec3::new(f(v[0]), f(v[1]), f(v[2]))
}

/// A 3 × 3 matrix given by its entries in column-major order (nalgebra's storage order).
pub fn mat3(cols: &[f64; 9]) -> glam::Mat3 {
    glam::Mat3::from_cols_array(&cols.map(f))
}

/// A rigid placement from a rotation (column-major entries) and a translation.
pub fn affine3(rotation: &[f64; 9], translation: [f64; 3]) -> glam::Affine3A {
    glam::Affine3A::from_mat3_translation(mat3(rotation), vec3(translation))
}

/// A 4 × 4 homogeneous transform given column-major (nalgebra's storage order) as a placement:
/// its rotation block and translation column (the bottom row is assumed to be `[0 0 0 1]`).
pub fn pose(cols: &[f64; 16]) -> glam::Affine3A {
    let m = glam::Mat4::from_cols_array(&cols.map(f));
    glam::Affine3A::from_mat3_translation(glam::Mat3::from_mat4(m), m.w_axis.truncate())
}
