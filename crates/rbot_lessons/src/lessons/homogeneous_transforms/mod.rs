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
//!
//! The folder: `model.rs` the chain (its frames, their poses and products, the point in every
//! frame); `checker.rs` the matrix checker (the typed matrix read, its URL form, the presets, the
//! verdicts); `state.rs` the URL state; `panel.rs` the side panel; `scene.rs` the 3D view;
//! `exercise.rs` the seeded exercise; `tests.rs` the unit tests.

use std::ops::RangeInclusive;

use egui::Ui;
use rbot_core::rotation::Axis;
use rbot_scene::view3d::OrbitCamera;

use crate::exercise::{ExerciseSeed, ExerciseState};
use crate::layout::{self, SidePanel};
use crate::space::{self, SEED_KEY};
use crate::url_state::{ParamIssue, Query};
use crate::{Chapter, Lesson};

mod checker;
mod exercise;
mod model;
mod panel;
mod scene;
mod state;
#[cfg(test)]
mod tests;

pub use checker::{TypedMatrix, matrix_text_from_param, matrix_text_to_param, parse_matrix};
pub use exercise::{ExerciseInstance, parse_point_answer};
pub use model::{FrameSpec, chain_poses, frame_name, hw8_frames, reversed_product};

use checker::MATRIX_PRESETS;
use model::{clamp_finite, default_frames, truncate_bytes};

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
    seed: ExerciseSeed,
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
            seed: ExerciseSeed::new(DEFAULT_SEED),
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
        self.seed.get()
    }

    /// The exercise instance of the current seed.
    pub fn exercise(&self) -> ExerciseInstance {
        ExerciseInstance::from_seed(self.seed.get())
    }

    /// Loads homework 8: [`hw8_frames`], the point [`HW8_POINT`] in `{s}`, frame 6 selected.
    pub fn load_homework_8(&mut self) {
        self.frames = hw8_frames();
        self.point = HW8_POINT;
        self.point_frame = 0;
        self.selected = MAX_FRAMES;
        self.camera = None;
    }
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
        self.query_pairs()
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.read_query(query)
    }
}
