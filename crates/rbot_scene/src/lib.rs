//! # rbot_scene — the drawing layer shared by rbot's lessons
//!
//! Lessons compute geometry with `rbot_core` (in `f64`) and hand it to this crate in `f32` world
//! coordinates to draw. This crate knows nothing about robots: it draws points, segments, thick links,
//! ellipses, grids and labels, and it owns the camera that maps world to screen.
//!
//! - [`view2d`]: a planar view (y up, metres) with pan, zoom and a fixed aspect ratio, drawn with egui's
//!   painter. The transform `screen_from_world` is a [`glam::Affine2`].
//! - [`palette`]: the colours every lesson uses for the same meaning (links, joints, velocity and force
//!   ellipses, singular states), for dark and light themes.
//!
//! The 3D viewport (wgpu inside egui, depth buffer, orbit camera) lands with the chapter-3 lessons.

pub mod convert;
pub mod fonts;
pub mod palette;
pub mod view2d;

/// The f32 vector library of the render transforms, re-exported so lessons use the same version.
pub use glam;
pub use view2d::{Camera2d, Painter2d, View2d, ViewResponse};
