//! One module per lesson.

pub mod manipulability_planar;
pub mod rodrigues;
pub mod screws_and_twists;
