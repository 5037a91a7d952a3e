//! # rbot_scene — the drawing layer shared by rbot's lessons
//!
//! Lessons compute geometry with `rbot_core` (in `f64`) and hand it to this crate in `f32` world
//! coordinates to draw. This crate knows nothing about robots: it draws points, segments, thick links,
//! ellipses, grids, meshes and labels, and it owns the cameras that map world to screen.
//!
//! ## Conventions
//! - World coordinates are metres, `f32`; the 2D view has `y` up, the 3D view `z` up. Transforms are
//!   named `screen_from_world`, `clip_from_world`, `world_from_box`, … and are [`glam`] types.
//! - `f64` becomes `f32` only in [`convert`] (matrices arrive column-major, nalgebra's order), so this
//!   crate needs no nalgebra and no `rbot_core`.
//! - Non-finite geometry is never drawn as garbage: the 3D scene drops and counts items with a `NaN`
//!   or infinite coordinate (the viewport says how many), the 2D painter skips ellipses whose axes
//!   are not finite, so a lesson can tell the student why something is missing.
//! - The 3D shader keeps to what WebGL2 runs (uniforms, vertex and instance buffers; no storage
//!   buffers, no compute); a test translates it to GLSL ES 3.00.
//!
//! ## Modules
//! - [`view2d`]: a planar view (y up, metres) with pan, zoom and a fixed aspect ratio, drawn with
//!   egui's painter. The transform `screen_from_world` is a [`glam::Affine2`].
//! - [`cell_grid`]: a grid of coloured cells (occupancy grids, C-spaces) drawn as one texture in a 2D
//!   view, re-uploaded only where it changed, with hover and painting by drag.
//! - [`view3d`]: the 3D viewport — a wgpu renderer inside egui (paint callbacks, its own depth buffer
//!   and 4× MSAA), an orbit camera, lit meshes, triads, lines, a ground grid, labels and picking.
//! - [`palette`]: the colours every lesson uses for the same meaning (links, joints, velocity and force
//!   ellipses, singular states), for dark and light themes.
//! - [`fonts`]: egui's default fonts plus the DejaVu Sans subset with the course's notation.
//! - [`convert`]: the one place where the core's `f64` becomes the renderer's `f32` (2D and 3D).

pub mod cell_grid;
pub mod convert;
pub mod fonts;
pub mod palette;
pub mod view2d;
pub mod view3d;

/// The f32 vector library of the render transforms, re-exported so lessons use the same version.
pub use glam;
pub use view2d::{Camera2d, Painter2d, View2d, ViewResponse};
pub use view3d::{OrbitCamera, Scene3d, View3dResponse, Viewport3d};
