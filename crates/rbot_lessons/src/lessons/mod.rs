//! One module per lesson.

pub mod manipulability_planar;
