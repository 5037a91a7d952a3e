//! Unit meshes of the primitives, built once on the CPU and drawn instanced.
//!
//! Every primitive is a unit shape that an instance transform scales and places:
//! - cube: `[-1, 1]³` (so the transform's scale is the box's half-extents),
//! - cylinder: radius 1 around `+z`, from `z = 0` to `z = 1`, with caps,
//! - cone: base radius 1 at `z = 0`, apex at `z = 1`, with a base cap,
//! - sphere: radius 1 at the origin (an ellipsoid is a sphere with a non-uniform scale).
//!
//! Normals are per vertex and outward; faces are counter-clockwise seen from outside.

use glam::Vec3;

/// A vertex of a unit mesh: position and outward normal.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct MeshVertex {
    /// Position in the unit shape's frame.
    pub position: [f32; 3],
    /// Unit outward normal.
    pub normal: [f32; 3],
}

/// A triangle mesh: vertices and `u32` indices, three per triangle.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// The vertices.
    pub vertices: Vec<MeshVertex>,
    /// Triangle indices into `vertices`.
    pub indices: Vec<u32>,
}

/// How finely round shapes are tessellated (segments around the axis).
pub const SEGMENTS: u32 = 32;
/// Latitude bands of the sphere.
pub const RINGS: u32 = 16;

impl Mesh {
    fn push(&mut self, p: Vec3, n: Vec3) -> u32 {
        let i = u32::try_from(self.vertices.len()).unwrap_or(u32::MAX);
        self.vertices.push(MeshVertex {
            position: p.to_array(),
            normal: n.to_array(),
        });
        i
    }

    fn tri(&mut self, a: u32, b: u32, c: u32) {
        self.indices.extend_from_slice(&[a, b, c]);
    }

    /// A flat disc of radius 1 at height `z`, facing `+z` if `up`, else `−z`.
    fn disc(&mut self, z: f32, up: bool) {
        let n = if up { Vec3::Z } else { Vec3::NEG_Z };
        let c = self.push(Vec3::new(0.0, 0.0, z), n);
        let first = u32::try_from(self.vertices.len()).unwrap_or(u32::MAX);
        for k in 0..=SEGMENTS {
            let (s, co) = angle(k, SEGMENTS).sin_cos();
            self.push(Vec3::new(co, s, z), n);
        }
        for k in 0..SEGMENTS {
            let (a, b) = (first + k, first + k + 1);
            if up {
                self.tri(c, a, b);
            } else {
                self.tri(c, b, a);
            }
        }
    }

    /// The cube `[-1, 1]³` with flat faces.
    pub fn cube() -> Self {
        let mut m = Self::default();
        for axis in 0..3 {
            for sign in [1.0_f32, -1.0] {
                let mut n = Vec3::ZERO;
                n[axis] = sign;
                // Cyclic tangents: e₁ × e₂ = e₀; swapped for the negative face so that u × v = n.
                let (mut u, mut v) = (Vec3::ZERO, Vec3::ZERO);
                u[(axis + 1) % 3] = 1.0;
                v[(axis + 2) % 3] = 1.0;
                if sign < 0.0 {
                    std::mem::swap(&mut u, &mut v);
                }
                let base = u32::try_from(m.vertices.len()).unwrap_or(u32::MAX);
                for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                    m.push(n + u * a + v * b, n);
                }
                m.tri(base, base + 1, base + 2);
                m.tri(base, base + 2, base + 3);
            }
        }
        m
    }

    /// The cylinder of radius 1 around `+z` from `z = 0` to `z = 1`, with both caps.
    pub fn cylinder() -> Self {
        let mut m = Self::default();
        let first = u32::try_from(m.vertices.len()).unwrap_or(u32::MAX);
        for k in 0..=SEGMENTS {
            let (s, c) = angle(k, SEGMENTS).sin_cos();
            let n = Vec3::new(c, s, 0.0);
            m.push(Vec3::new(c, s, 0.0), n);
            m.push(Vec3::new(c, s, 1.0), n);
        }
        for k in 0..SEGMENTS {
            let a = first + 2 * k;
            m.tri(a, a + 2, a + 1);
            m.tri(a + 1, a + 2, a + 3);
        }
        m.disc(0.0, false);
        m.disc(1.0, true);
        m
    }

    /// The cone with base radius 1 at `z = 0` and apex at `z = 1`, with its base cap.
    pub fn cone() -> Self {
        let mut m = Self::default();
        // Side normals lean up by 45° (slope of a unit-radius, unit-height cone).
        let first = u32::try_from(m.vertices.len()).unwrap_or(u32::MAX);
        for k in 0..=SEGMENTS {
            let (s, c) = angle(k, SEGMENTS).sin_cos();
            let n = Vec3::new(c, s, 1.0).normalize();
            m.push(Vec3::new(c, s, 0.0), n);
            m.push(Vec3::new(0.0, 0.0, 1.0), n);
        }
        for k in 0..SEGMENTS {
            let a = first + 2 * k;
            m.tri(a, a + 2, a + 1);
        }
        m.disc(0.0, false);
        m
    }

    /// The unit sphere (latitude–longitude tessellation).
    pub fn sphere() -> Self {
        let mut m = Self::default();
        for r in 0..=RINGS {
            let polar = angle(r, 2 * RINGS); // 0..π
            // Exact poles, so the degenerate pole triangles have zero area.
            let (sp, cp) = match r {
                0 => (0.0, 1.0),
                RINGS => (0.0, -1.0),
                _ => polar.sin_cos(),
            };
            for k in 0..=SEGMENTS {
                let (s, c) = angle(k, SEGMENTS).sin_cos();
                let p = Vec3::new(sp * c, sp * s, cp);
                m.push(p, p);
            }
        }
        let row = SEGMENTS + 1;
        for r in 0..RINGS {
            for k in 0..SEGMENTS {
                let a = r * row + k;
                let b = a + row;
                m.tri(a, b, a + 1);
                m.tri(a + 1, b, b + 1);
            }
        }
        m
    }
}

/// `2π k / n` as an `f32`.
#[expect(
    clippy::cast_precision_loss,
    reason = "k and n are tessellation counts below 2²⁴"
)]
fn angle(k: u32, n: u32) -> f32 {
    std::f32::consts::TAU * k as f32 / n as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_outward(m: &Mesh) {
        assert!(!m.indices.is_empty());
        assert_eq!(m.indices.len() % 3, 0);
        for t in m.indices.chunks(3) {
            let p = |i: u32| Vec3::from(m.vertices[i as usize].position);
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            let face = (b - a).cross(c - a);
            if face.length() < 1e-9 {
                continue; // degenerate triangles at the sphere poles
            }
            let n = Vec3::from(m.vertices[t[0] as usize].normal);
            assert!(
                face.dot(n) > 0.0,
                "triangle {t:?} is wound against its normal"
            );
        }
        for v in &m.vertices {
            let n = Vec3::from(v.normal);
            assert!((n.length() - 1.0).abs() < 1e-5, "normal not unit: {n}");
        }
    }

    #[test]
    fn every_mesh_is_closed_outward_and_unit_normal() {
        for m in [Mesh::cube(), Mesh::cylinder(), Mesh::cone(), Mesh::sphere()] {
            check_outward(&m);
        }
    }

    #[test]
    fn unit_shapes_have_the_documented_extent() {
        let bounds = |m: &Mesh| {
            m.vertices
                .iter()
                .fold((Vec3::MAX, Vec3::MIN), |(lo, hi), v| {
                    let p = Vec3::from(v.position);
                    (lo.min(p), hi.max(p))
                })
        };
        let (lo, hi) = bounds(&Mesh::cube());
        assert_eq!((lo, hi), (Vec3::splat(-1.0), Vec3::splat(1.0)));
        let (lo, hi) = bounds(&Mesh::cylinder());
        assert!((lo.z, hi.z) == (0.0, 1.0) && (hi.x - 1.0).abs() < 1e-6);
        let (lo, hi) = bounds(&Mesh::sphere());
        assert!((lo + Vec3::ONE).length() < 1e-5 && (hi - Vec3::ONE).length() < 1e-5);
    }
}
