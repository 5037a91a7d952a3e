//! What the 3D lessons share: nalgebra → scene conversion (through [`rbot_scene::convert`], the one
//! place where `f64` becomes `f32`), the camera as a URL parameter, matrix and vector widgets, a
//! seeded random generator for exercises, and the standard scene furniture (grid, world frame).

use egui::Ui;
use nalgebra::{Matrix3, Matrix4, SMatrix, Vector3};
use rbot_scene::convert;
use rbot_scene::glam::{Affine3A, Mat3, Vec3};
use rbot_scene::view3d::{OrbitCamera, Scene3d, TriadStyle, View3dResponse, Viewport3d};

use crate::format;
use crate::url_state::{ParamIssue, format_list, parse_list};

/// A nalgebra vector as a scene point.
pub fn v3(v: &Vector3<f64>) -> Vec3 {
    convert::vec3([v.x, v.y, v.z])
}

/// A nalgebra rotation matrix as a scene matrix.
pub fn m3(r: &Matrix3<f64>) -> Mat3 {
    let mut cols = [0.0; 9];
    cols.copy_from_slice(r.as_slice());
    convert::mat3(&cols)
}

/// A placement `(R, p)` for the scene.
pub fn placement(r: &Matrix3<f64>, p: &Vector3<f64>) -> Affine3A {
    let mut cols = [0.0; 9];
    cols.copy_from_slice(r.as_slice());
    convert::affine3(&cols, [p.x, p.y, p.z])
}

/// A homogeneous transform as a scene placement.
pub fn pose(t: &Matrix4<f64>) -> Affine3A {
    let mut cols = [0.0; 16];
    cols.copy_from_slice(t.as_slice());
    convert::pose(&cols)
}

/// The URL key under which 3D lessons store their camera (only when moved from the home view).
pub const CAMERA_KEY: &str = "cam";

/// `cam=` value: azimuth and elevation in degrees, distance, target `x,y,z`.
pub fn camera_to_param(c: &OrbitCamera) -> String {
    // The azimuth lives in (−180°, 180°]; one that rounds to −180 is written as 180 so that it reads
    // back to the same value.
    let yaw = f64::from(c.yaw).to_degrees();
    let yaw = if yaw < -179.9995 { 180.0 } else { yaw };
    format_list(
        [
            yaw,
            f64::from(c.pitch).to_degrees(),
            f64::from(c.distance),
            f64::from(c.target.x),
            f64::from(c.target.y),
            f64::from(c.target.z),
        ],
        3,
    )
}

/// Reads a `cam=` value (see [`camera_to_param`]); out-of-range values are clamped by the camera.
///
/// # Errors
/// The [`ParamIssue`] to report when the value cannot be read.
pub fn camera_from_param(value: &str) -> Result<OrbitCamera, ParamIssue> {
    let v = parse_list(value, 6, -1e4..=1e4).map_err(|e| {
        ParamIssue::new(
            CAMERA_KEY,
            value,
            format!("camera (azimuth°, elevation°, distance, target x, y, z): {e}"),
        )
    })?;
    let f = convert::f;
    Ok(OrbitCamera::new(
        convert::vec3([v[3], v[4], v[5]]),
        f(v[2]),
        f(v[0].to_radians()),
        f(v[1].to_radians()),
    ))
}

/// Reads the `cam=` parameter of `query` (see [`camera_from_param`]), if any; a bad value is added to
/// `issues` and `None` returned.
pub fn read_camera(
    query: &crate::url_state::Query,
    issues: &mut Vec<ParamIssue>,
) -> Option<OrbitCamera> {
    let value = query.get(CAMERA_KEY)?;
    match camera_from_param(value) {
        Ok(c) => Some(c),
        Err(issue) => {
            issues.push(issue);
            None
        }
    }
}

/// Reads `cam=` like [`read_camera`], but returns the camera only if it differs from `home` (as
/// written in the URL), for lessons that keep `None` while the view is at home.
pub fn read_moved_camera(
    query: &crate::url_state::Query,
    home: &OrbitCamera,
    issues: &mut Vec<ParamIssue>,
) -> Option<OrbitCamera> {
    read_camera(query, issues).filter(|c| camera_to_param(c) != camera_to_param(home))
}

/// Adds the camera to `out` if it differs from `home` (as written in the URL).
pub fn push_camera(out: &mut Vec<(String, String)>, camera: &OrbitCamera, home: &OrbitCamera) {
    let now = camera_to_param(camera);
    if now != camera_to_param(home) {
        out.push((CAMERA_KEY.to_owned(), now));
    }
}

/// Shows `scene` in a 3D viewport whose camera is kept in `camera` only while it differs from `home`:
/// `None` until the student orbits, pans or zooms (so the URL gets `cam=` only then, through
/// [`push_camera`]), and `None` again after a reset to home. `configure` sets the viewport's size,
/// label and so on (`|v| v.size(size).label("…")`).
pub fn show_view(
    ui: &mut Ui,
    id_salt: &str,
    camera: &mut Option<OrbitCamera>,
    home: OrbitCamera,
    scene: &Scene3d,
    configure: impl FnOnce(Viewport3d<'_>) -> Viewport3d<'_>,
) -> View3dResponse {
    let mut shown = camera.unwrap_or(home);
    let view = configure(Viewport3d::new(id_salt, &mut shown, home)).show(ui, scene);
    if view.camera_changed {
        *camera = (shown != home).then_some(shown);
    }
    view
}

/// The ground grid and the world (space) frame `{s}` at the origin.
pub fn ground_and_world_frame(
    scene: &mut Scene3d,
    palette: &rbot_scene::palette::Palette,
    extent: f32,
) {
    scene.grid(extent, extent / 8.0, palette.grid, palette.grid_axis);
    scene.triad(
        Affine3A::IDENTITY,
        &TriadStyle {
            length: extent * 0.45,
            name: "s".to_owned(),
            ..TriadStyle::default()
        },
    );
}

/// A fixed-size matrix as a grid of numbers with `decimals` decimals; entries that are not finite
/// are shown as they are (`NaN`, `inf`), never hidden.
pub fn matrix_grid<const R: usize, const C: usize>(
    ui: &mut Ui,
    id_salt: &str,
    m: &SMatrix<f64, R, C>,
    decimals: usize,
) {
    crate::widgets::matrix_grid_ui(ui, id_salt, m, decimals, None);
}

/// A vector written `(x, y, z)` with 3 decimals.
pub fn vector_text(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|x| format::fixed(*x, 3)).collect();
    format!("({})", parts.join(", "))
}

/// Three drag values editing a vector (e.g. an axis), labelled `x`, `y`, `z`; returns `true` if it
/// changed. Values are kept within `±limit`.
pub fn vector_edit(ui: &mut Ui, label: &str, v: &mut [f64; 3], limit: f64, speed: f64) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        let name = ui.label(label);
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            let r = ui.add(
                egui::DragValue::new(&mut v[k])
                    .speed(speed)
                    .range(-limit..=limit)
                    .max_decimals(3)
                    .prefix(format!("{axis} ")),
            );
            let r = r.labelled_by(name.id);
            changed |= r.changed();
        }
    });
    changed
}

/// A small deterministic random generator (SplitMix64) for seeded exercise instances, so that the
/// `seed` in a link reproduces the same exercise.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator started from `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    #[expect(
        clippy::cast_precision_loss,
        reason = "53 random bits fit an f64 mantissa exactly"
    )]
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1_u64 << 53) as f64
    }

    /// Uniform in `[lo, hi)`.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// A whole number in `[lo, hi]` (for "nice" angles in degrees).
    pub fn int(&mut self, lo: i64, hi: i64) -> i64 {
        let span = u64::try_from(hi - lo + 1).unwrap_or(1).max(1);
        lo + i64::try_from(self.next_u64() % span).unwrap_or(0)
    }

    /// A uniformly distributed unit vector.
    pub fn unit_vector(&mut self) -> Vector3<f64> {
        loop {
            let v = Vector3::new(
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            );
            let n = v.norm();
            if n > 0.1 && n <= 1.0 {
                return v / n;
            }
        }
    }
}

/// The URL key of an exercise's seed.
pub const SEED_KEY: &str = "seed";
/// The largest seed accepted from a URL.
pub const MAX_SEED: f64 = 1e9;

/// Reads a `seed=` value: a whole number from 0 to [`MAX_SEED`].
///
/// # Errors
/// The reason for the [`ParamIssue`].
pub fn parse_seed(value: &str) -> Result<u64, String> {
    crate::url_state::parse_number(value, 0.0..=MAX_SEED)
        .ok()
        .filter(|s| s.fract() == 0.0)
        .and_then(|_| value.trim().parse::<u64>().ok())
        .ok_or_else(|| {
            format!(
                "the exercise seed must be a whole number from 0 to {}",
                crate::url_state::format_number(MAX_SEED, 0)
            )
        })
}

/// Applies the `seed=` parameter of `query` (if any) to `seed`, or reports why it was ignored.
pub fn read_seed(query: &crate::url_state::Query, seed: &mut u64, issues: &mut Vec<ParamIssue>) {
    if let Some(s) = crate::url_state::read_param(query, SEED_KEY, issues, parse_seed) {
        *seed = s;
    }
}

/// The seed after `seed`: what a "New exercise" button draws (always within `0..=MAX_SEED`).
pub fn next_seed(seed: u64) -> u64 {
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "MAX_SEED is a small positive whole number"
    )]
    let max = MAX_SEED as u64;
    SplitMix64::new(seed).next_u64() % (max + 1)
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "exact round trips are the point")]
mod tests {
    use super::*;

    #[test]
    fn camera_param_round_trips() {
        let c = OrbitCamera::new(Vec3::new(0.5, -0.25, 0.125), 2.5, 0.5, 0.25);
        let back = camera_from_param(&camera_to_param(&c)).unwrap();
        assert_eq!(camera_to_param(&back), camera_to_param(&c));
        assert!(camera_from_param("1,2,3").is_err());
        // An azimuth a hair above −180° is written so that it reads back to itself.
        let edge = OrbitCamera::new(Vec3::ZERO, 2.0, (-179.9996_f32).to_radians(), 0.2);
        let written = camera_to_param(&edge);
        assert_eq!(
            camera_to_param(&camera_from_param(&written).unwrap()),
            written
        );
        assert!(camera_from_param("a,b,c,d,e,f").is_err());
    }

    #[test]
    fn pose_conversion_keeps_the_columns() {
        let t = Matrix4::new(
            0.0, -1.0, 0.0, 1.0, //
            1.0, 0.0, 0.0, 2.0, //
            0.0, 0.0, 1.0, 3.0, //
            0.0, 0.0, 0.0, 1.0,
        );
        let a = pose(&t);
        assert_eq!(Vec3::from(a.translation), Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(
            Vec3::from(a.matrix3.x_axis),
            Vec3::Y,
            "first column is R e₁"
        );
    }

    #[test]
    fn seeds_read_from_urls_and_advance_within_range() {
        assert_eq!(parse_seed("42"), Ok(42));
        assert_eq!(parse_seed(" 1000000000 "), Ok(1_000_000_000));
        for bad in ["-1", "1.5", "1e10", "NaN", "x", ""] {
            assert!(parse_seed(bad).is_err(), "{bad}");
        }
        let mut s = 7;
        for _ in 0..1000 {
            let n = next_seed(s);
            assert!(n <= 1_000_000_000 && n != s);
            s = n;
        }
    }

    #[test]
    fn seeded_generator_is_reproducible_and_in_range() {
        let mut a = SplitMix64::new(42);
        let mut b = SplitMix64::new(42);
        for _ in 0..100 {
            let x = a.range(-2.0, 3.0);
            assert_eq!(x, b.range(-2.0, 3.0));
            assert!((-2.0..3.0).contains(&x));
            let k = a.int(-3, 3);
            b.int(-3, 3);
            assert!((-3..=3).contains(&k));
            assert!((a.unit_vector().norm() - 1.0).abs() < 1e-12);
            b.unit_vector();
        }
    }
}
