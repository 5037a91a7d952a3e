//! The chain of frames: each frame's factor `g_{i−1,i}`, the poses `g_si` multiplied out factor by
//! factor, the reversed product, the point's coordinates in every frame, and the clamps the setters
//! use.

use std::ops::RangeInclusive;

use nalgebra::{Matrix4, Vector3};
use rbot_core::rotation::{self, Axis};
use rbot_core::se3;

use super::{HW8_ANGLES_DEG, HW8_JOINTS};

/// One link of the chain: `g_{i−1,i} = [[R_axis(angle), p], [0, 1]]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameSpec {
    /// The axis of the elementary rotation, in the previous frame.
    pub axis: Axis,
    /// The angle, degrees.
    pub angle_deg: f64,
    /// The origin of this frame in the previous frame.
    pub p: [f64; 3],
}

impl FrameSpec {
    /// `g_{i−1,i}` from [`rotation::elementary`] and [`se3::from_parts`].
    pub fn transform(&self) -> Matrix4<f64> {
        se3::from_parts(
            &rotation::elementary(self.axis, self.angle_deg.to_radians()),
            &Vector3::from(self.p),
        )
    }
}

pub(super) fn default_frames() -> Vec<FrameSpec> {
    vec![
        FrameSpec {
            axis: Axis::Z,
            angle_deg: 30.0,
            p: [1.0, 0.5, 0.3],
        },
        FrameSpec {
            axis: Axis::X,
            angle_deg: 45.0,
            p: [0.8, 0.0, 0.4],
        },
        FrameSpec {
            axis: Axis::Y,
            angle_deg: -60.0,
            p: [0.0, 0.7, 0.2],
        },
    ]
}

/// The frames of homework 8: [`HW8_JOINTS`] at [`HW8_ANGLES_DEG`].
pub fn hw8_frames() -> Vec<FrameSpec> {
    HW8_JOINTS
        .iter()
        .zip(HW8_ANGLES_DEG)
        .map(|(&(axis, p), angle_deg)| FrameSpec { axis, angle_deg, p })
        .collect()
}

/// The name of frame `i` (0 is the base `s`).
pub fn frame_name(i: usize) -> String {
    if i == 0 {
        "s".to_owned()
    } else {
        i.to_string()
    }
}

/// `g_s0 = I, g_s1, …, g_sn`: the pose of every frame in `{s}`, multiplied out factor by factor.
pub fn chain_poses(frames: &[FrameSpec]) -> Vec<Matrix4<f64>> {
    let mut out = vec![Matrix4::identity()];
    for f in frames {
        let last = out[out.len() - 1];
        out.push(last * f.transform());
    }
    out
}

/// The product of the factors in reverse order, `g_{n−1,n} ⋯ g_12 g_s1` (homework 9).
pub fn reversed_product(frames: &[FrameSpec]) -> Matrix4<f64> {
    frames
        .iter()
        .rev()
        .fold(Matrix4::identity(), |acc, f| acc * f.transform())
}

impl super::HomogeneousTransforms {
    /// The point's coordinates in every frame `{s}, {1}, …`: `p_j = g_sj⁻¹ g_sk (p_k, 1)`.
    pub fn point_in_frames(&self) -> Vec<Vector3<f64>> {
        let poses = chain_poses(&self.frames);
        let k = self.point_frame.min(self.frames.len());
        let world = se3::transform_point(&poses[k], &Vector3::from(self.point));
        poses
            .iter()
            .map(|g| se3::transform_point(&se3::inverse(g), &world))
            .collect()
    }
}

pub(super) fn clamp_finite(x: f64, range: RangeInclusive<f64>, fallback: f64) -> f64 {
    if x.is_finite() {
        x.clamp(*range.start(), *range.end())
    } else {
        fallback
    }
}

pub(super) fn truncate_bytes(s: &str, max: usize) -> &str {
    if s.len() <= max {
        return s;
    }
    let mut end = max;
    while !s.is_char_boundary(end) {
        end -= 1;
    }
    &s[..end]
}
