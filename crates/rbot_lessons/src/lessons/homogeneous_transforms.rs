//! Lesson `homogeneous_transforms`: points and vectors in homogeneous coordinates, chains of frames
//! `g_s1 g_12 g_23 …`, inverses `g⁻¹ = [[Rᵀ, −Rᵀp], [0, 1]]`, a point seen from every frame, the
//! order of the factors (homeworks 8 and 9 of the notes), and a checker that says whether a typed
//! matrix is a rotation or a rigid transform — and if not, why.
//!
//! Each frame `{i}` of the chain is given relative to the previous one by
//! `g_{i−1,i} = [[R_a(θᵢ), pᵢ], [0, 1]]`: an elementary rotation about the axis `a ∈ {x, y, z}` by
//! `θᵢ` and a translation `pᵢ`; then `g_si = g_s1 g_12 ⋯ g_{i−1,i}`.
//!
//! URL parameters: `f=` the frames, `;`-separated, each `axis,θ°,px,py,pz` (1 to 6 frames, θ in
//! ±180°, p components in ±5), `sel=` the frame shown in detail (1-based), `pt=x,y,z` the point (±10)
//! and `in=` the frame it is given in (`s` or 1…6), `vec=1` to show it also as a free vector,
//! `rev=1` to show the reversed product, `m=` the matrix checker's text (rows separated by `;`,
//! entries by `,`), `seed=` the exercise instance, `cam=` the 3D camera (only when moved).

use std::ops::RangeInclusive;

use egui::{Color32, RichText, Slider, Ui, Vec2 as EVec2};
use nalgebra::{Matrix3, Matrix4, SMatrix, Vector3};
use rbot_core::errata;
use rbot_core::rotation::{self, Axis};
use rbot_core::se3;
use rbot_core::so3;
use rbot_scene::glam::Vec3;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{AXIS_COLORS, OrbitCamera, Scene3d, TriadStyle, Viewport3d};

use crate::exercise::{ExerciseState, Feedback};
use crate::format;
use crate::layout::{self, SidePanel};
use crate::space::{self, SEED_KEY, SplitMix64, matrix_grid, vector_edit, vector_text};
use crate::url_state::{
    MAX_VALUE_LEN, ParamIssue, Query, format_list, format_number, parse_list, parse_number,
    read_flag, read_vec3,
};
use crate::widgets::{Notice, notice_ui, value_row};
use crate::{Chapter, Lesson};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "homogeneous_transforms";

/// Most frames in the chain (the six joints of homework 8).
pub const MAX_FRAMES: usize = 6;
/// Allowed frame angles in degrees (sliders and URL).
pub const ANGLE_RANGE_DEG: RangeInclusive<f64> = -180.0..=180.0;
/// Largest absolute translation component of a frame (editor and URL).
pub const OFFSET_LIMIT: f64 = 5.0;
/// Largest absolute coordinate of the point (editor and URL).
pub const POINT_LIMIT: f64 = 10.0;
/// Longest matrix text the checker reads, bytes.
pub const MAX_MATRIX_TEXT: usize = 2048;
/// Tolerance of the checker: typed entries have few decimals, so `‖RᵀR − I‖`, `|det R|` and the
/// bottom row are judged to within this.
pub const CHECK_TOLERANCE: f64 = 1e-3;
/// Tolerance of the exercise answer (distance between the typed and the true point).
pub const ANSWER_TOLERANCE: f64 = 0.02;

/// The point of homework 8, in the base frame.
pub const HW8_POINT: [f64; 3] = [-2.0, 3.0, 1.0];
/// The joint angles of homework 8, degrees.
pub const HW8_ANGLES_DEG: [f64; 6] = [-90.0, 60.0, 30.0, 45.0, 90.0, 125.0];
/// The joint axes and fixed offsets of this lesson's six-joint chain (the notes' robot is not
/// defined in the notes): joint `i` turns about `axis` after moving by `offset` along the previous
/// frame — a base yaw, a shoulder and an elbow pitch, and a roll–pitch–roll wrist.
pub const HW8_JOINTS: [(Axis, [f64; 3]); 6] = [
    (Axis::Z, [0.0, 0.0, 0.5]),
    (Axis::Y, [0.0, 0.0, 0.3]),
    (Axis::Y, [0.0, 0.0, 1.0]),
    (Axis::Z, [0.0, 0.0, 0.4]),
    (Axis::Y, [0.0, 0.0, 0.4]),
    (Axis::Z, [0.0, 0.0, 0.2]),
];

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

fn default_frames() -> Vec<FrameSpec> {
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

// ---- matrix checker ----------------------------------------------------------------------------

/// A matrix typed into the checker.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TypedMatrix {
    /// A 3 × 3 matrix (checked as a rotation).
    M3(Matrix3<f64>),
    /// A 4 × 4 matrix (checked as a rigid transform).
    M4(Matrix4<f64>),
}

/// Reads a 3 × 3 or 4 × 4 matrix: one row per line (or rows separated by `;`), entries separated by
/// spaces or commas; `−` is read as a minus sign. `inf` and `NaN` are read (the checks say why they
/// are not allowed).
///
/// # Errors
/// A sentence for the student: too long, empty, a row of the wrong length, an entry that is not a
/// number, or a shape other than 3 × 3 and 4 × 4.
pub fn parse_matrix(text: &str) -> Result<TypedMatrix, String> {
    if text.len() > MAX_MATRIX_TEXT {
        return Err(format!(
            "The text is {} bytes long; the checker reads at most {MAX_MATRIX_TEXT}.",
            text.len()
        ));
    }
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for (i, line) in text
        .split(['\n', ';'])
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .enumerate()
    {
        if i >= 4 {
            return Err(
                "There are more than 4 rows: type a 3 × 3 or a 4 × 4 matrix, one row per line."
                    .to_owned(),
            );
        }
        let mut row = Vec::new();
        for (j, entry) in line
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|e| !e.is_empty())
            .enumerate()
        {
            if j >= 4 {
                return Err(format!(
                    "Row {} has more than 4 entries: a 3 × 3 or 4 × 4 matrix has 3 or 4 per row.",
                    i + 1
                ));
            }
            let cleaned = entry.replace('−', "-");
            let value: f64 = cleaned.parse().map_err(|_| {
                let shown: String = entry.chars().take(16).collect();
                format!("Row {}, entry {}: “{shown}” is not a number.", i + 1, j + 1)
            })?;
            row.push(value);
        }
        rows.push(row);
    }
    let n = rows.len();
    if n == 0 {
        return Err("Type a matrix: one row per line, entries separated by spaces.".to_owned());
    }
    if n < 3 {
        return Err(format!(
            "Only {n} row{} found: a 3 × 3 or a 4 × 4 matrix is needed.",
            if n == 1 { "" } else { "s" }
        ));
    }
    if let Some((i, r)) = rows.iter().enumerate().find(|(_, r)| r.len() != n) {
        return Err(format!(
            "Row {} has {} entries but there are {n} rows: the matrix must be square ({n} × {n}).",
            i + 1,
            r.len()
        ));
    }
    Ok(if n == 3 {
        TypedMatrix::M3(Matrix3::from_fn(|r, c| rows[r][c]))
    } else {
        TypedMatrix::M4(Matrix4::from_fn(|r, c| rows[r][c]))
    })
}

/// The checker's text in URL form: rows joined by `;`, entries by `,`.
pub fn matrix_text_to_param(text: &str) -> String {
    text.split(['\n', ';'])
        .map(|line| {
            line.split(|c: char| c == ',' || c.is_whitespace())
                .filter(|e| !e.is_empty())
                .collect::<Vec<_>>()
                .join(",")
        })
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(";")
}

/// The checker's text from its URL form: one row per line, entries separated by spaces.
pub fn matrix_text_from_param(param: &str) -> String {
    param
        .split(';')
        .map(|row| {
            row.split(',')
                .map(str::trim)
                .filter(|e| !e.is_empty())
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Preset matrices of the checker: button label, hover text, matrix text.
const MATRIX_PRESETS: [(&str, &str, &str); 7] = [
    (
        "Lab (3.4.28)",
        "The notes' lab matrix diag(1, −1, 0): det 0, not a rotation",
        "1 0 0\n0 -1 0\n0 0 0",
    ),
    (
        "diag(1, −1, −1)",
        "A half turn about x: a rotation",
        "1 0 0\n0 -1 0\n0 0 -1",
    ),
    (
        "Mirror",
        "diag(1, 1, −1): orthogonal but a reflection",
        "1 0 0\n0 1 0\n0 0 -1",
    ),
    (
        "Rounded",
        "Rz(45°) typed with one decimal: not quite orthogonal",
        "0.7 -0.7 0\n0.7 0.7 0\n0 0 1",
    ),
    (
        "Scaled",
        "2 I: orthogonal directions but lengths doubled",
        "2 0 0\n0 2 0\n0 0 2",
    ),
    (
        "4×4 rigid",
        "Rz(90°) with the translation (1, 2, 3)",
        "0 -1 0 1\n1 0 0 2\n0 0 1 3\n0 0 0 1",
    ),
    (
        "4×4 bad row",
        "A transform whose bottom row is not [0 0 0 1]",
        "1 0 0 1\n0 1 0 2\n0 0 1 3\n0 0 1 1",
    ),
];

// ---- exercise ----------------------------------------------------------------------------------

/// One seeded instance of the exercise: a transform `g`, a point, and which way to map it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExerciseInstance {
    /// The transform.
    pub g: Matrix4<f64>,
    /// The point's coordinates.
    pub point: Vector3<f64>,
    /// `true`: give `g⁻¹·p`; `false`: give `g·p`.
    pub inverse: bool,
}

impl ExerciseInstance {
    /// The instance drawn from `seed`.
    pub fn from_seed(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let axis = rng.unit_vector();
        #[expect(clippy::cast_precision_loss, reason = "small whole numbers")]
        let angle = (rng.int(-170, 170) as f64).to_radians();
        #[expect(clippy::cast_precision_loss, reason = "small whole numbers")]
        let mut small = || rng.int(-3, 3) as f64;
        let p = Vector3::new(small(), small(), small());
        let point = Vector3::new(small(), small(), small());
        let inverse = rng.unit() < 0.5;
        Self {
            g: se3::from_parts(&so3::exp(&(axis * angle)), &p),
            point,
            inverse,
        }
    }

    /// The right answer: [`se3::transform_point`] with `g` or [`se3::inverse`]`(g)`.
    pub fn answer(&self) -> Vector3<f64> {
        if self.inverse {
            se3::transform_point(&se3::inverse(&self.g), &self.point)
        } else {
            se3::transform_point(&self.g, &self.point)
        }
    }

    /// Checks a typed answer; hints name the likely mistake, never the coordinates.
    pub fn check(&self, answer: &Vector3<f64>) -> Feedback {
        let close = |v: &Vector3<f64>| (answer - v).norm() <= ANSWER_TOLERANCE;
        if close(&self.answer()) {
            return Feedback::Correct(if self.inverse {
                "g⁻¹ = [[Rᵀ, −Rᵀp], [0, 1]], so g⁻¹·q = Rᵀ(q − p): undo the move, then the turn."
                    .to_owned()
            } else {
                "g·(q, 1) = R q + p: the point is turned, then moved.".to_owned()
            });
        }
        let (r, p) = se3::parts(&self.g);
        let q = self.point;
        let hint = if self.inverse {
            if close(&se3::transform_point(&self.g, &q)) {
                "That is g·q, the other direction. Here q is given in the moved frame's outside \
                 coordinates: apply g⁻¹."
            } else if close(&se3::transform_vector(&se3::inverse(&self.g), &q)) {
                "You treated q as a vector (w = 0): a point has w = 1, so the translation part of \
                 g⁻¹ applies too."
            } else if close(&(r.transpose() * q + r.transpose() * p)) {
                "That is the notes' inverse (3.6.8) without its minus sign: the translation of g⁻¹ \
                 is −Rᵀp."
            } else {
                "Build g⁻¹ = [[Rᵀ, −Rᵀp], [0, 1]] first (transpose the rotation block), then \
                 multiply (q, 1) row by row."
            }
        } else if close(&se3::transform_point(&se3::inverse(&self.g), &q)) {
            "That is g⁻¹·q, the other direction: multiply by g itself."
        } else if close(&se3::transform_vector(&self.g, &q)) {
            "You treated q as a vector (w = 0): a point has w = 1, so the last column (the \
             translation) is added."
        } else {
            "Write q as (q, 1) and multiply by g row by row: the first coordinate is \
             r₁₁ x + r₁₂ y + r₁₃ z + p_x."
        };
        Feedback::Incorrect(hint.to_owned())
    }
}

/// Reads three numbers separated by commas, spaces or semicolons (`−` read as a minus sign).
pub fn parse_point_answer(input: &str) -> Option<Vector3<f64>> {
    let v: Vec<f64> = input
        .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|e| !e.is_empty())
        .map(|e| e.replace('−', "-").trim_matches(['(', ')']).parse::<f64>())
        .collect::<Result<_, _>>()
        .ok()?;
    (v.len() == 3 && v.iter().all(|x| x.is_finite())).then(|| Vector3::new(v[0], v[1], v[2]))
}

// ---- the lesson --------------------------------------------------------------------------------

const DEFAULT_POINT: [f64; 3] = [0.4, 0.3, 0.5];
const DEFAULT_POINT_FRAME: usize = 3;
const DEFAULT_SELECTED: usize = 3;
const DEFAULT_SEED: u64 = 1;

/// The lesson state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct HomogeneousTransforms {
    frames: Vec<FrameSpec>,
    /// Frame shown in detail, 1-based.
    selected: usize,
    point: [f64; 3],
    /// The frame the point is given in (0 = `{s}`).
    point_frame: usize,
    show_vector: bool,
    show_reversed: bool,
    matrix_text: String,
    seed: u64,
    /// `None` follows the home view (fitted to the chain).
    camera: Option<OrbitCamera>,
    exercise: ExerciseState,
}

impl Default for HomogeneousTransforms {
    fn default() -> Self {
        Self {
            frames: default_frames(),
            selected: DEFAULT_SELECTED,
            point: DEFAULT_POINT,
            point_frame: DEFAULT_POINT_FRAME,
            show_vector: false,
            show_reversed: false,
            matrix_text: MATRIX_PRESETS[0].2.to_owned(),
            seed: DEFAULT_SEED,
            camera: None,
            exercise: ExerciseState::default(),
        }
    }
}

impl HomogeneousTransforms {
    /// The frames of the chain.
    pub fn frames(&self) -> &[FrameSpec] {
        &self.frames
    }

    /// Replaces the chain (1 to [`MAX_FRAMES`] frames; values clamped to their ranges).
    pub fn set_frames(&mut self, frames: &[FrameSpec]) {
        if (1..=MAX_FRAMES).contains(&frames.len()) {
            self.frames = frames
                .iter()
                .map(|f| FrameSpec {
                    axis: f.axis,
                    angle_deg: clamp_finite(f.angle_deg, ANGLE_RANGE_DEG, 0.0),
                    p: f.p
                        .map(|x| clamp_finite(x, -OFFSET_LIMIT..=OFFSET_LIMIT, 0.0)),
                })
                .collect();
            self.selected = self.selected.clamp(1, self.frames.len());
            self.point_frame = self.point_frame.min(self.frames.len());
        }
    }

    /// The point's coordinates and the frame they are given in (0 = `{s}`).
    pub fn point(&self) -> ([f64; 3], usize) {
        (self.point, self.point_frame)
    }

    /// Sets the point and its frame (coordinates clamped to ±[`POINT_LIMIT`]).
    pub fn set_point(&mut self, point: [f64; 3], frame: usize) {
        self.point = point.map(|x| clamp_finite(x, -POINT_LIMIT..=POINT_LIMIT, 0.0));
        self.point_frame = frame.min(self.frames.len());
    }

    /// The frame shown in detail (1-based).
    pub fn selected(&self) -> usize {
        self.selected
    }

    /// The checker's text.
    pub fn matrix_text(&self) -> &str {
        &self.matrix_text
    }

    /// Sets the checker's text (cut at [`MAX_MATRIX_TEXT`] bytes).
    pub fn set_matrix_text(&mut self, text: &str) {
        truncate_bytes(text, MAX_MATRIX_TEXT).clone_into(&mut self.matrix_text);
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The exercise instance of the current seed.
    pub fn exercise(&self) -> ExerciseInstance {
        ExerciseInstance::from_seed(self.seed)
    }

    /// Loads homework 8: [`hw8_frames`], the point [`HW8_POINT`] in `{s}`, frame 6 selected.
    pub fn load_homework_8(&mut self) {
        self.frames = hw8_frames();
        self.point = HW8_POINT;
        self.point_frame = 0;
        self.selected = MAX_FRAMES;
        self.camera = None;
    }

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

    fn extent(&self) -> f64 {
        let poses = chain_poses(&self.frames);
        let world = self.point_in_frames()[0];
        poses
            .iter()
            .map(|g| se3::parts(g).1.norm())
            .chain(std::iter::once(world.norm()))
            .fold(1.0_f64, f64::max)
            .min(30.0)
    }

    /// The home view: looking at the middle of the chain and the point, far enough to see them all.
    pub fn home_camera(&self) -> OrbitCamera {
        let poses = chain_poses(&self.frames);
        let points: Vec<Vector3<f64>> = poses
            .iter()
            .map(|g| se3::parts(g).1)
            .chain(std::iter::once(self.point_in_frames()[0]))
            .collect();
        let lo = points.iter().fold(points[0], |a, b| a.inf(b));
        let hi = points.iter().fold(points[0], |a, b| a.sup(b));
        let centre = (lo + hi) / 2.0;
        let radius = points
            .iter()
            .map(|p| (p - centre).norm())
            .fold(0.6_f64, f64::max);
        OrbitCamera::new(
            space::v3(&centre),
            // Far enough that a portrait-shaped view still shows everything.
            rbot_scene::convert::f(4.2 * radius),
            35_f32.to_radians(),
            24_f32.to_radians(),
        )
    }

    // ---- UI -------------------------------------------------------------------------------------

    fn intro_ui(ui: &mut Ui) {
        ui.label(
            "A rigid motion g = [[R, p], [0, 1]] turns by R and moves by p. Written as a 4 × 4 matrix it \
             acts on homogeneous coordinates: a point is (x, y, z, 1) and is turned and moved; a free \
             vector (a direction, a velocity, the difference of two points) is (x, y, z, 0) and is \
             only turned. Chains of frames multiply: g_s3 = g_s1 g_12 g_23.",
        );
    }

    fn chain_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("The chain of frames").strong());
        ui.label(
            "Each frame sits in the one before it: its factor g turns about one axis of the previous \
             frame by θ and puts the new origin at p (coordinates in the previous frame).",
        );
        ui.horizontal_wrapped(|ui| {
            ui.label("Frame:");
            for i in 1..=self.frames.len() {
                ui.selectable_value(&mut self.selected, i, format!("{{{i}}}"));
            }
            if self.frames.len() < MAX_FRAMES
                && ui
                    .button("Add frame")
                    .on_hover_text("Append a frame to the end of the chain")
                    .clicked()
            {
                self.frames.push(FrameSpec {
                    axis: Axis::Z,
                    angle_deg: 0.0,
                    p: [0.0, 0.0, 0.5],
                });
                self.selected = self.frames.len();
            }
            if self.frames.len() > 1
                && ui
                    .button("Remove last")
                    .on_hover_text("Drop the last frame of the chain")
                    .clicked()
            {
                self.frames.pop();
                self.selected = self.selected.min(self.frames.len());
                self.point_frame = self.point_frame.min(self.frames.len());
            }
        });
        ui.horizontal_wrapped(|ui| {
            if ui
                .button("Homework 8")
                .on_hover_text(
                    "The six-joint chain of this lesson at θ = (−90, 60, 30, 45, 90, 125)° with \
                     q₀ = (−2, 3, 1) in {s}",
                )
                .clicked()
            {
                self.load_homework_8();
            }
            if ui
                .button("Reset")
                .on_hover_text("Back to this lesson's starting state")
                .clicked()
            {
                self.reset();
            }
        });
        let k = self.selected.clamp(1, self.frames.len());
        let spec = &mut self.frames[k - 1];
        ui.spacing_mut().slider_width = (ui.available_width() - 130.0).clamp(100.0, 220.0);
        ui.horizontal(|ui| {
            ui.label(format!("g_{}{} turns about", frame_name(k - 1), k));
            for axis in [Axis::X, Axis::Y, Axis::Z] {
                ui.selectable_value(&mut spec.axis, axis, axis.name());
            }
        });
        let mut deg = spec.angle_deg;
        if ui
            .add(
                Slider::new(&mut deg, ANGLE_RANGE_DEG)
                    .text("θ")
                    .suffix("°")
                    .max_decimals(2),
            )
            .changed()
        {
            spec.angle_deg = clamp_finite(deg, ANGLE_RANGE_DEG, spec.angle_deg);
        }
        let mut p = spec.p;
        if vector_edit(ui, "origin p", &mut p, OFFSET_LIMIT, 0.01) {
            spec.p = p.map(|x| clamp_finite(x, -OFFSET_LIMIT..=OFFSET_LIMIT, 0.0));
        }
    }

    fn frame_detail_ui(&self, ui: &mut Ui, poses: &[Matrix4<f64>]) {
        let k = self.selected.clamp(1, self.frames.len());
        let (a, b) = (frame_name(k - 1), frame_name(k));
        let factor = self.frames[k - 1].transform();
        let g = poses[k];
        let inv = se3::inverse(&g);
        ui.label(RichText::new(format!("Frame {{{b}}} factor by factor")).strong());
        matrix_rows(
            ui,
            &[
                (format!("g_s{a}"), poses[k - 1]),
                (format!("· g_{a}{b}"), factor),
                (format!("= g_s{b}"), g),
            ],
        );
        ui.label(
            RichText::new(format!(
                "Its inverse g_s{b}⁻¹ = [[Rᵀ, −Rᵀp], [0, 1]] (maps {{s}} to {{{b}}})"
            ))
            .strong(),
        );
        matrix_rows(ui, &[(format!("g_s{b}⁻¹"), inv)]);
        let (r, p) = se3::parts(&g);
        let check = errata::check_transform_inverse(&so3::log(&r), &p);
        egui::Grid::new("ht_inverse_check")
            .num_columns(2)
            .show(ui, |ui| {
                value_row(
                    ui,
                    "‖g g⁻¹ − I‖",
                    &format::number((g * inv - Matrix4::identity()).norm(), 3),
                    "Frobenius norm: rounding-sized when g⁻¹ is right",
                );
                value_row(
                    ui,
                    "with the notes' (3.6.8)",
                    &format::number(check.notes_deviation, 3),
                    "‖g g⁻¹ − I‖ with the notes' inverse (Rᵀp, Rᵀ), which lacks the minus sign",
                );
            });
        ui.label(
            RichText::new(format!(
                "Erratum {}: the notes print {}; the inverse is {}. Without the minus sign g g⁻¹ is \
                 the identity only when p = 0.",
                errata::TRANSFORM_INVERSE.location,
                errata::TRANSFORM_INVERSE.notes_say,
                errata::TRANSFORM_INVERSE.correct
            ))
            .weak(),
        );
    }

    fn product_ui(&self, ui: &mut Ui, poses: &[Matrix4<f64>]) {
        let n = self.frames.len();
        let names: Vec<String> = (1..=n)
            .map(|i| format!("g_{}{}", frame_name(i - 1), i))
            .collect();
        egui::CollapsingHeader::new(format!("The whole chain: g_s{n} = {}", names.join(" ")))
            .id_salt("ht_chain_product")
            .show(ui, |ui| {
                let mut items: Vec<(String, Matrix4<f64>)> = self
                    .frames
                    .iter()
                    .zip(&names)
                    .enumerate()
                    .map(|(i, (f, name))| {
                        (
                            format!("{}{name}", if i == 0 { "" } else { "· " }),
                            f.transform(),
                        )
                    })
                    .collect();
                items.push((format!("= g_s{n}"), poses[n]));
                matrix_rows(ui, &items);
            });
    }

    fn point_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("A point seen from every frame").strong());
        let n = self.frames.len();
        ui.horizontal_wrapped(|ui| {
            ui.label("The point is given in");
            for i in 0..=n {
                ui.selectable_value(&mut self.point_frame, i, format!("{{{}}}", frame_name(i)));
            }
        });
        let mut p = self.point;
        if vector_edit(ui, "point", &mut p, POINT_LIMIT, 0.01) {
            self.set_point(p, self.point_frame);
        }
        let coords = self.point_in_frames();
        egui::Grid::new("ht_point_table")
            .num_columns(2)
            .show(ui, |ui| {
                for (i, c) in coords.iter().enumerate() {
                    let name = frame_name(i);
                    let how = if i == self.point_frame {
                        "as typed".to_owned()
                    } else {
                        format!("g_s{name}⁻¹ g_s{} (p, 1)", frame_name(self.point_frame))
                    };
                    value_row(
                        ui,
                        &format!("in {{{name}}}"),
                        &vector_text(c.as_slice()),
                        &format!("The point's coordinates in frame {{{name}}}: {how}"),
                    );
                }
            });
        ui.label(
            RichText::new(
                "The point does not move: only its coordinates change from frame to frame. In the 3D \
                 view the coloured steps from the selected frame's origin are its coordinates along \
                 that frame's axes.",
            )
            .weak(),
        );
    }

    fn point_vs_vector_ui(&mut self, ui: &mut Ui, poses: &[Matrix4<f64>]) {
        let k = self.selected.clamp(1, self.frames.len());
        let name = frame_name(k);
        ui.label(RichText::new("Points (w = 1) and vectors (w = 0)").strong());
        ui.label(format!(
            "Read the typed numbers x = {} as coordinates in the selected frame {{{name}}}, once as a \
             point and once as a vector, and map both to {{s}}:",
            vector_text(&self.point)
        ));
        let x = Vector3::from(self.point);
        let g = poses[k];
        let as_point = se3::transform_point(&g, &x);
        let as_vector = se3::transform_vector(&g, &x);
        let (_, p) = se3::parts(&g);
        egui::Grid::new("ht_point_vector")
            .num_columns(2)
            .show(ui, |ui| {
                value_row(
                    ui,
                    &format!("g_s{name} (x, 1)"),
                    &vector_text(as_point.as_slice()),
                    "The typed numbers as a point: R x + p",
                );
                value_row(
                    ui,
                    &format!("g_s{name} (x, 0)"),
                    &vector_text(as_vector.as_slice()),
                    "The same numbers as a free vector: R x, no translation",
                );
                value_row(
                    ui,
                    "difference",
                    &vector_text((as_point - as_vector).as_slice()),
                    "Always the translation p of g: only points are moved by it",
                );
            });
        ui.label(format!(
            "The difference is the translation p = {} of g_s{name}: the zero in the fourth coordinate \
             switches it off. (That is also why the bottom row of a transform is [0 0 0 1], a single 1 \
             — the notes' (3.3.12) prints a block I there.)",
            vector_text(p.as_slice())
        ));
        ui.checkbox(
            &mut self.show_vector,
            "Show the numbers as a vector too (arrows in the 3D view)",
        );
    }

    fn order_ui(&mut self, ui: &mut Ui, poses: &[Matrix4<f64>]) {
        let n = self.frames.len();
        ui.label(RichText::new("Order matters (homework 9)").strong());
        let forward = poses[n];
        let reversed = reversed_product(&self.frames);
        let inverse_chain = self
            .frames
            .iter()
            .rev()
            .fold(Matrix4::identity(), |acc, f| {
                acc * se3::inverse(&f.transform())
            });
        let x = Vector3::from(self.point);
        let moved = se3::transform_point(&forward, &x);
        let back = se3::transform_point(&inverse_chain, &moved);
        ui.label(format!(
            "Multiplying the same factors in reverse order, g_{}{n} ⋯ g_s1, gives another motion: matrix \
             products do not commute. Undoing the chain also reverses the order: g_s{n}⁻¹ = g_{}{n}⁻¹ ⋯ \
             g_s1⁻¹ — take the last step back first.",
            frame_name(n - 1),
            frame_name(n - 1)
        ));
        matrix_rows(ui, &[("reversed product".to_owned(), reversed)]);
        egui::Grid::new("ht_order").num_columns(2).show(ui, |ui| {
            value_row(
                ui,
                "‖reversed − g‖",
                &format::number((reversed - forward).norm(), 3),
                "Frobenius norm of the difference between the two products",
            );
            value_row(
                ui,
                "g (x, 1)",
                &vector_text(moved.as_slice()),
                "The typed numbers as a point, moved by the whole chain",
            );
            value_row(
                ui,
                "reversed (x, 1)",
                &vector_text(se3::transform_point(&reversed, &x).as_slice()),
                "The same point moved by the reversed product",
            );
            value_row(
                ui,
                "inverses back",
                &vector_text(back.as_slice()),
                "The inverse factors in reverse order applied to g (x, 1): the typed numbers again",
            );
        });
        ui.checkbox(
            &mut self.show_reversed,
            "Show the frame of the reversed product in the 3D view",
        );
    }

    fn checker_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Matrix checker").strong());
        ui.label(
            "Type or paste a 3 × 3 or 4 × 4 matrix, one row per line, entries separated by spaces or \
             commas. The checker says whether it is a rotation (3 × 3) or a rigid transform (4 × 4), \
             and if not, why — and shows the nearest one.",
        );
        ui.horizontal_wrapped(|ui| {
            for (label, hint, text) in MATRIX_PRESETS {
                if ui.button(label).on_hover_text(hint).clicked() {
                    text.clone_into(&mut self.matrix_text);
                }
            }
        });
        let name = ui.label("matrix");
        ui.add(
            egui::TextEdit::multiline(&mut self.matrix_text)
                .code_editor()
                .desired_rows(4)
                .desired_width(ui.available_width())
                .char_limit(MAX_MATRIX_TEXT),
        )
        .labelled_by(name.id);
        if self.matrix_text.len() > MAX_MATRIX_TEXT {
            let cut = truncate_bytes(&self.matrix_text, MAX_MATRIX_TEXT).to_owned();
            self.matrix_text = cut;
        }
        if matrix_text_to_param(&self.matrix_text).len() > MAX_VALUE_LEN {
            notice_ui(
                ui,
                Notice::Info,
                &format!(
                    "This text is too long for a link (more than {MAX_VALUE_LEN} bytes), so “Copy \
                     link” will leave it out."
                ),
            );
        }
        match parse_matrix(&self.matrix_text) {
            Err(e) => {
                notice_ui(ui, Notice::Error, &e);
            }
            Ok(TypedMatrix::M3(m)) => rotation_verdict_ui(ui, &m),
            Ok(TypedMatrix::M4(m)) => transform_verdict_ui(ui, &m),
        }
    }

    fn exercise_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("Exercise").strong());
            if ui
                .button("New exercise")
                .on_hover_text("Draw another random instance (the seed is in the link)")
                .clicked()
            {
                self.seed = space::next_seed(self.seed);
                self.exercise = ExerciseState::default();
            }
        });
        let inst = self.exercise();
        let state = &mut self.exercise;
        ui.group(|ui| {
            ui.set_width(ui.available_width());
            ui.label(RichText::new("1").strong());
            ui.label(format!(
                "For this g and the point q = {}, what are the coordinates of {}? Type x, y, z.",
                vector_text(inst.point.as_slice()),
                if inst.inverse { "g⁻¹·q" } else { "g·q" }
            ));
            matrix_grid(ui, "ht_ex_g", &inst.g, 3);
            let mut submitted = false;
            ui.horizontal(|ui| {
                let edit = ui.add(
                    egui::TextEdit::singleline(&mut state.input)
                        .char_limit(crate::exercise::MAX_ANSWER_CHARS)
                        .desired_width(160.0)
                        .hint_text("x, y, z"),
                );
                let edit = edit.labelled_by(ui.label("coordinates").id);
                if edit.changed() {
                    state.feedback = None;
                }
                if edit.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                    submitted = true;
                }
                if ui.button("Check 1").clicked() {
                    submitted = true;
                }
            });
            if submitted {
                state.feedback = Some(match parse_point_answer(&state.input) {
                    Some(v) => inst.check(&v),
                    None => Feedback::Invalid(
                        "Type three numbers separated by commas, like 1.5, -2, 0.25.".to_owned(),
                    ),
                });
            }
            if let Some(f) = &state.feedback {
                let (text, color) = match f {
                    Feedback::Correct(t) => {
                        (format!("✔ Correct. {t}"), Color32::from_rgb(60, 170, 90))
                    }
                    Feedback::Incorrect(t) => {
                        (format!("✘ Not yet. {t}"), ui.visuals().warn_fg_color)
                    }
                    Feedback::Invalid(t) => (format!("? {t}"), ui.visuals().error_fg_color),
                };
                ui.label(RichText::new(text).color(color));
            }
        });
    }

    fn hw8_ui(ui: &mut Ui) {
        egui::CollapsingHeader::new("Homework 8: the six-joint chain of this lesson")
            .id_salt("ht_hw8")
            .show(ui, |ui| {
                ui.label(
                    "The notes ask for q₀ = (−2, 3, 1), given in the base frame, in the frame of the \
                     sixth joint at joint angles (−90, 60, 30, 45, 90, 125)°. The notes never define \
                     their robot, so this lesson uses a six-joint chain with these frames (each offset \
                     in the previous frame, then the joint's turn):",
                );
                for (i, ((axis, p), q)) in HW8_JOINTS.iter().zip(HW8_ANGLES_DEG).enumerate() {
                    ui.label(
                        RichText::new(format!(
                            "g_{}{} = R{}({}°) at {}",
                            frame_name(i),
                            i + 1,
                            axis.name(),
                            format_number(q, 0),
                            vector_text(p)
                        ))
                        .monospace(),
                    );
                }
                ui.label(
                    "Press “Homework 8” above, then read q₀ in {6} from the table of the point; every \
                     other frame is shown too.",
                );
            });
    }

    fn scene_ui(&mut self, ui: &mut Ui, poses: &[Matrix4<f64>], size: EVec2) {
        let palette = Palette::for_ui(ui);
        let mut scene = Scene3d::new();
        let extent = self.extent();
        let e = rbot_scene::convert::f(extent);
        let spacing = if extent > 6.0 {
            1.0
        } else if extent > 2.0 {
            0.5
        } else {
            0.25
        };
        scene.grid((1.3 * e).ceil(), spacing, palette.grid, palette.grid_axis);
        let triad_len = (0.18 * e).clamp(0.25, 0.6);
        let chain_color = Color32::from_rgb(200, 200, 120);
        for (i, g) in poses.iter().enumerate() {
            let selected = i == self.selected;
            scene.triad(
                space::pose(g),
                &TriadStyle {
                    length: if i == 0 { triad_len * 1.4 } else { triad_len },
                    name: frame_name(i),
                    axis_labels: selected || i == 0,
                    opacity: if selected || i == 0 { 1.0 } else { 0.75 },
                },
            );
            if i > 0 {
                scene.dashed_line(
                    space::v3(&se3::parts(&poses[i - 1]).1),
                    space::v3(&se3::parts(g).1),
                    chain_color,
                    1.5,
                    0.05 * e.max(1.0),
                );
            }
        }
        // The point, and its coordinates along the axes of the selected frame as three steps.
        let coords = self.point_in_frames();
        let world = coords[0];
        let k = self.selected.min(poses.len() - 1);
        let (r, o) = se3::parts(&poses[k]);
        let mut at = o;
        for (axis, color) in AXIS_COLORS.iter().enumerate() {
            let next = at + r.column(axis) * coords[k][axis];
            scene.line(space::v3(&at), space::v3(&next), *color, 2.5);
            at = next;
        }
        scene.sphere(space::v3(&world), 0.025 * e.max(1.0), palette.tip);
        scene.label(
            space::v3(&world) + Vec3::new(0.0, 0.0, 0.08 * e.max(1.0)),
            &format!(
                "p in {{{}}}: {}",
                frame_name(k),
                vector_text(coords[k].as_slice())
            ),
            palette.tip,
        );
        let own = self.point_frame.min(poses.len() - 1);
        scene.dashed_line(
            space::v3(&se3::parts(&poses[own]).1),
            space::v3(&world),
            palette.tip.gamma_multiply(0.7),
            1.0,
            0.04 * e.max(1.0),
        );
        if self.show_vector {
            let v = se3::transform_vector(&poses[k], &Vector3::from(self.point));
            let vector_color = Color32::from_rgb(190, 120, 255);
            let from = space::v3(&se3::parts(&poses[k]).1);
            let radius = 0.012 * e.max(1.0);
            scene.arrow(from, from + space::v3(&v), radius, vector_color);
            scene.arrow(Vec3::ZERO, space::v3(&v), radius, vector_color);
            scene.label(space::v3(&v) * 1.05, "v (w = 0)", vector_color);
        }
        if self.show_reversed {
            let g = reversed_product(&self.frames);
            scene.triad(
                space::pose(&g),
                &TriadStyle {
                    length: triad_len,
                    name: "rev".to_owned(),
                    axis_labels: false,
                    opacity: 0.5,
                },
            );
        }
        let home = self.home_camera();
        let mut camera = self.camera.unwrap_or(home);
        let view = Viewport3d::new("ht_view", &mut camera, home)
            .size(size)
            .label(format!(
                "3D view: {} frames, the point at {} in {{s}}",
                poses.len(),
                vector_text(world.as_slice())
            ))
            .show(ui, &scene);
        if view.camera_changed {
            self.camera = if camera == home { None } else { Some(camera) };
        }
    }

    fn side_ui(&mut self, ui: &mut Ui, narrow_scene: Option<f32>) {
        Self::intro_ui(ui);
        ui.separator();
        self.chain_ui(ui);
        let poses = chain_poses(&self.frames);
        if let Some(width) = narrow_scene {
            let size = EVec2::new(width, (0.8 * width).clamp(220.0, 420.0));
            self.scene_ui(ui, &poses, size);
        }
        ui.separator();
        self.frame_detail_ui(ui, &poses);
        self.product_ui(ui, &poses);
        Self::hw8_ui(ui);
        ui.separator();
        self.point_ui(ui);
        ui.separator();
        self.point_vs_vector_ui(ui, &poses);
        ui.separator();
        self.order_ui(ui, &poses);
        ui.separator();
        self.checker_ui(ui);
        ui.separator();
        self.exercise_ui(ui);
    }
}

fn rotation_verdict_ui(ui: &mut Ui, m: &Matrix3<f64>) {
    match so3::check_rotation_with(m, CHECK_TOLERANCE) {
        Ok(()) => {
            let d = so3::log_details(m);
            let axis = d
                .axis
                .map_or_else(|| "none (R = I)".to_owned(), |a| vector_text(a.as_slice()));
            notice_ui(
                ui,
                Notice::Info,
                &format!(
                    "A rotation (to within {}): RᵀR = I and det R = {}. It turns by {} about {axis}.",
                    format_number(CHECK_TOLERANCE, 6),
                    format::number(m.determinant(), 4),
                    format::degrees(d.theta)
                ),
            );
        }
        Err(e) => {
            notice_ui(ui, Notice::Warning, &format!("Not a rotation: {e}."));
            if *m == errata::notes_lab_matrix() {
                ui.label(
                    RichText::new(format!(
                        "Erratum {}: the notes say “{}”. {}.",
                        errata::LAB_MATRIX.location,
                        errata::LAB_MATRIX.notes_say,
                        errata::LAB_MATRIX.correct
                    ))
                    .weak(),
                );
            }
            nearest_ui(ui, m, &so3::project(m), so3::distance(m), "rotation");
        }
    }
}

fn transform_verdict_ui(ui: &mut Ui, m: &Matrix4<f64>) {
    match se3::check_transform_with(m, CHECK_TOLERANCE) {
        Ok(()) => {
            let (r, p) = se3::parts(m);
            let d = so3::log_details(&r);
            notice_ui(
                ui,
                Notice::Info,
                &format!(
                    "A rigid transform (to within {}): it turns by {} and moves the origin to {}.",
                    format_number(CHECK_TOLERANCE, 6),
                    format::degrees(d.theta),
                    vector_text(p.as_slice())
                ),
            );
        }
        Err(e) => {
            notice_ui(ui, Notice::Warning, &format!("Not a rigid transform: {e}."));
            nearest_ui(ui, m, &se3::project(m), se3::distance(m), "rigid transform");
        }
    }
}

fn nearest_ui<const N: usize>(
    ui: &mut Ui,
    m: &SMatrix<f64, N, N>,
    nearest: &SMatrix<f64, N, N>,
    distance: f64,
    what: &str,
) {
    if !m.iter().all(|x| x.is_finite()) {
        ui.label("With a non-finite entry there is no nearest one to show.");
        return;
    }
    ui.label(format!(
        "The nearest {what} (rotation block projected by the SVD):"
    ));
    matrix_grid(ui, &format!("ht_nearest_{N}"), nearest, 3);
    egui::Grid::new(format!("ht_nearest_values_{N}"))
        .num_columns(2)
        .show(ui, |ui| {
            value_row(
                ui,
                "‖M − nearest‖",
                &format::number((m - nearest).norm(), 3),
                "Frobenius distance to the nearest one",
            );
            value_row(
                ui,
                "distance (MR)",
                &format::number(distance, 3),
                "Modern Robotics' DistanceToSO3/SE3: ‖RᵀR − I‖ (and bottom row), ∞ when det R ≤ 0 — \
                 no path of rotations reaches a matrix whose determinant is not positive",
            );
        });
}

/// Captioned matrices, as many side by side as fit.
fn matrix_rows(ui: &mut Ui, items: &[(String, Matrix4<f64>)]) {
    const WIDTH: f32 = 300.0;
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "a small positive count of matrices"
    )]
    let per_row = ((ui.available_width() / WIDTH).floor().max(1.0)) as usize;
    for (r, row) in items.chunks(per_row).enumerate() {
        ui.horizontal(|ui| {
            for (c, (caption, m)) in row.iter().enumerate() {
                ui.vertical(|ui| {
                    ui.label(caption.as_str());
                    matrix_grid(ui, &format!("ht_m_{caption}_{r}_{c}"), m, 3);
                });
            }
        });
    }
}

fn clamp_finite(x: f64, range: RangeInclusive<f64>, fallback: f64) -> f64 {
    if x.is_finite() {
        x.clamp(*range.start(), *range.end())
    } else {
        fallback
    }
}

fn truncate_bytes(s: &str, max: usize) -> &str {
    if s.len() <= max {
        return s;
    }
    let mut end = max;
    while !s.is_char_boundary(end) {
        end -= 1;
    }
    &s[..end]
}

fn axis_from_name(s: &str) -> Option<Axis> {
    match s.trim().to_ascii_lowercase().as_str() {
        "x" => Some(Axis::X),
        "y" => Some(Axis::Y),
        "z" => Some(Axis::Z),
        _ => None,
    }
}

fn frames_to_param(frames: &[FrameSpec]) -> String {
    frames
        .iter()
        .map(|f| {
            format!(
                "{},{},{}",
                f.axis.name(),
                format_number(f.angle_deg, 4),
                f.p.iter()
                    .map(|x| format_number(*x, 4))
                    .collect::<Vec<_>>()
                    .join(",")
            )
        })
        .collect::<Vec<_>>()
        .join(";")
}

fn frames_from_param(v: &str) -> Result<Vec<FrameSpec>, String> {
    let parts: Vec<&str> = v.split(';').collect();
    if !(1..=MAX_FRAMES).contains(&parts.len()) {
        return Err(format!(
            "expected 1 to {MAX_FRAMES} frames separated by ';', got {}",
            parts.len()
        ));
    }
    parts
        .iter()
        .enumerate()
        .map(|(i, part)| {
            let fields: Vec<&str> = part.split(',').collect();
            if fields.len() != 5 {
                return Err(format!(
                    "frame {}: expected axis,θ,px,py,pz (5 values), got {}",
                    i + 1,
                    fields.len()
                ));
            }
            let axis = axis_from_name(fields[0])
                .ok_or_else(|| format!("frame {}: the axis must be x, y or z", i + 1))?;
            let angle = parse_number(fields[1], ANGLE_RANGE_DEG)
                .map_err(|e| format!("frame {}: angle (degrees): {e}", i + 1))?;
            let p = parse_list(&fields[2..].join(","), 3, -OFFSET_LIMIT..=OFFSET_LIMIT)
                .map_err(|e| format!("frame {}: origin p: {e}", i + 1))?;
            Ok(FrameSpec {
                axis,
                angle_deg: angle,
                p: [p[0], p[1], p[2]],
            })
        })
        .collect()
}

impl Lesson for HomogeneousTransforms {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Homogeneous transforms and chains of frames"
    }

    fn chapter(&self) -> Chapter {
        Chapter::RigidBodyMotion
    }

    fn summary(&self) -> &'static str {
        "Points and vectors in homogeneous coordinates, a chain of frames multiplied factor by factor, \
         inverses, a point seen from every frame (homeworks 8 and 9), and a checker that tells whether \
         a typed matrix is a rotation or a rigid transform — and why not."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "ht",
            &SidePanel::within(460.0, 340.0..=560.0),
            |l, ui| l.side_ui(ui, None),
            |l, ui, ()| {
                let poses = chain_poses(&l.frames);
                let size = ui.available_size();
                l.scene_ui(ui, &poses, size);
            },
            |l, ui| {
                let width = ui.available_width();
                l.side_ui(ui, Some(width));
            },
        );
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &[
            "f",
            "sel",
            "pt",
            "in",
            "vec",
            "rev",
            "m",
            SEED_KEY,
            space::CAMERA_KEY,
        ]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        let d = Self::default();
        let mut out = Vec::new();
        let frames = frames_to_param(&self.frames);
        if frames != frames_to_param(&d.frames) {
            out.push(("f".to_owned(), frames));
        }
        if self.selected != d.selected {
            out.push(("sel".to_owned(), self.selected.to_string()));
        }
        let pt = format_list(self.point, 4);
        if pt != format_list(d.point, 4) {
            out.push(("pt".to_owned(), pt));
        }
        if self.point_frame != d.point_frame {
            out.push(("in".to_owned(), frame_name(self.point_frame)));
        }
        if self.show_vector {
            out.push(("vec".to_owned(), "1".to_owned()));
        }
        if self.show_reversed {
            out.push(("rev".to_owned(), "1".to_owned()));
        }
        let m = matrix_text_to_param(&self.matrix_text);
        if m != matrix_text_to_param(&d.matrix_text) && m.len() <= MAX_VALUE_LEN {
            out.push(("m".to_owned(), m));
        }
        if self.seed != DEFAULT_SEED {
            out.push((SEED_KEY.to_owned(), self.seed.to_string()));
        }
        if let Some(c) = &self.camera {
            space::push_camera(&mut out, c, &self.home_camera());
        }
        out
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(v) = query.get("f") {
            match frames_from_param(v) {
                Ok(f) => {
                    self.frames = f;
                    self.selected = self.selected.min(self.frames.len());
                    self.point_frame = self.point_frame.min(self.frames.len());
                }
                Err(e) => issues.push(ParamIssue::new("f", v, format!("frames: {e}"))),
            }
        }
        let n = self.frames.len();
        if let Some(v) = query.get("sel") {
            match v.trim().parse::<usize>() {
                Ok(k) if (1..=n).contains(&k) => self.selected = k,
                _ => issues.push(ParamIssue::new(
                    "sel",
                    v,
                    format!("the selected frame must be a number from 1 to {n}"),
                )),
            }
        }
        read_vec3(
            query,
            "pt",
            -POINT_LIMIT..=POINT_LIMIT,
            "point x, y, z",
            &mut self.point,
            &mut issues,
        );
        if let Some(v) = query.get("in") {
            let k = if v.trim() == "s" {
                Some(0)
            } else {
                v.trim()
                    .parse::<usize>()
                    .ok()
                    .filter(|k| (1..=n).contains(k))
            };
            match k {
                Some(k) => self.point_frame = k,
                None => issues.push(ParamIssue::new(
                    "in",
                    v,
                    format!("the point's frame must be s or a number from 1 to {n}"),
                )),
            }
        }
        for (key, flag) in [
            ("vec", &mut self.show_vector),
            ("rev", &mut self.show_reversed),
        ] {
            read_flag(query, key, flag, &mut issues);
        }
        if let Some(v) = query.get("m") {
            // Any text is kept (the checker explains what is wrong with it), within the size bound
            // that Query already enforces.
            self.matrix_text = matrix_text_from_param(v);
        }
        space::read_seed(query, &mut self.seed, &mut issues);
        if let Some(c) = space::read_camera(query, &mut issues) {
            self.camera = Some(c);
        }
        issues
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;

    fn apply(s: &str) -> (HomogeneousTransforms, Vec<ParamIssue>) {
        let mut lesson = HomogeneousTransforms::default();
        let (query, mut issues) = Query::parse(s);
        issues.extend(lesson.apply_query(&query));
        (lesson, issues)
    }

    #[test]
    fn malformed_parameters_are_reported() {
        for (url, name) in [
            ("f=w,0,0,0,0", "f"),
            ("f=z,400,0,0,0", "f"),
            ("f=z,0,0,0", "f"),
            ("f=z,0,0,0,9", "f"),
            (
                "f=z,0,0,0,0;z,0,0,0,0;z,0,0,0,0;z,0,0,0,0;z,0,0,0,0;z,0,0,0,0;z,0,0,0,0",
                "f",
            ),
            ("sel=4", "sel"),
            ("sel=0", "sel"),
            ("pt=1,2", "pt"),
            ("pt=1,2,inf", "pt"),
            ("in=7", "in"),
            ("vec=2", "vec"),
            ("rev=yes", "rev"),
            ("seed=x", SEED_KEY),
            ("cam=0", space::CAMERA_KEY),
        ] {
            let (lesson, issues) = apply(url);
            assert_eq!(issues.len(), 1, "{url}: {issues:?}");
            assert_eq!(issues[0].name, name, "{url}");
            assert_eq!(
                lesson.to_query(),
                HomogeneousTransforms::default().to_query(),
                "{url}"
            );
        }
    }

    #[test]
    fn the_matrix_parser_says_what_is_wrong() {
        assert!(matches!(
            parse_matrix("1 0 0\n0 -1 0\n0 0 0"),
            Ok(TypedMatrix::M3(_))
        ));
        assert!(matches!(
            parse_matrix("1,0,0;0,1,0;0,0,1"),
            Ok(TypedMatrix::M3(_))
        ));
        assert!(matches!(
            parse_matrix("1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1"),
            Ok(TypedMatrix::M4(_))
        ));
        assert!(parse_matrix("").unwrap_err().contains("Type a matrix"));
        assert!(
            parse_matrix("1 0\n0 1")
                .unwrap_err()
                .contains("Only 2 rows")
        );
        assert!(
            parse_matrix("1 0 0\n0 1\n0 0 1")
                .unwrap_err()
                .contains("Row 2 has 2")
        );
        assert!(
            parse_matrix("1 0 0\n0 x 0\n0 0 1")
                .unwrap_err()
                .contains("not a number")
        );
        assert!(
            parse_matrix(&"1 ".repeat(2000))
                .unwrap_err()
                .contains("bytes")
        );
        assert!(
            parse_matrix("1 2 3 4 5\n1\n1")
                .unwrap_err()
                .contains("more than 4")
        );
        // A non-finite entry is read and then rejected by the check, which names the entry.
        let Ok(TypedMatrix::M3(m)) = parse_matrix("1 0 0\n0 NaN 0\n0 0 1") else {
            panic!("NaN is read");
        };
        assert!(
            so3::check_rotation(&m)
                .unwrap_err()
                .to_string()
                .contains("(2, 2)")
        );
        assert!(matches!(
            parse_matrix("1 0 0\n0 −1 0\n0 0 −1"),
            Ok(TypedMatrix::M3(_))
        ));
    }

    #[test]
    fn matrix_text_round_trips_through_the_url_form() {
        let text = "1 0 0\n0 -1 0\n0 0 0";
        let param = matrix_text_to_param(text);
        assert_eq!(param, "1,0,0;0,-1,0;0,0,0");
        assert_eq!(matrix_text_from_param(&param), text);
    }

    #[test]
    fn homework_8_point_is_consistent_in_every_frame() {
        let mut lesson = HomogeneousTransforms::default();
        lesson.load_homework_8();
        let coords = lesson.point_in_frames();
        assert_eq!(coords.len(), 7);
        assert!((coords[0] - Vector3::from(HW8_POINT)).norm() < 1e-12);
        let poses = chain_poses(lesson.frames());
        for (g, c) in poses.iter().zip(&coords) {
            assert!((se3::transform_point(g, c) - coords[0]).norm() < 1e-12);
        }
    }

    #[test]
    fn reversing_the_factors_changes_the_product() {
        let frames = default_frames();
        let forward = chain_poses(&frames)[3];
        assert!((reversed_product(&frames) - forward).norm() > 0.1);
    }

    #[test]
    fn the_exercise_accepts_the_answer_and_names_mistakes() {
        for seed in [1, 2, 3, 4, 5, 6] {
            let inst = ExerciseInstance::from_seed(seed);
            assert!(inst.check(&inst.answer()).is_correct());
            assert!(
                inst.check(&(inst.answer() + Vector3::repeat(0.005)))
                    .is_correct()
            );
            let wrong = inst.check(&(inst.answer() + Vector3::new(1.0, 0.0, 0.0)));
            assert!(!wrong.is_correct());
            let (r, _) = se3::parts(&inst.g);
            let as_vector = if inst.inverse {
                r.transpose() * inst.point
            } else {
                r * inst.point
            };
            if (as_vector - inst.answer()).norm() > 0.1
                && let Feedback::Incorrect(h) = inst.check(&as_vector)
            {
                assert!(h.contains("vector"), "{h}");
            }
        }
        assert_eq!(
            parse_point_answer("(1, -2.5, 3)"),
            Some(Vector3::new(1.0, -2.5, 3.0))
        );
        assert_eq!(parse_point_answer("1 2"), None);
        assert_eq!(parse_point_answer("1, 2, NaN"), None);
    }
}
