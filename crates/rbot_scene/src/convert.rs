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
