//! Lesson `screws_and_twists`: place a screw axis (point `q`, direction `s`, pitch `h` or `h = ∞`),
//! watch the screw motion `e^{[S]θ}` of a body, read the twist coordinates `S = [ω; v]`, the pitch,
//! the Plücker coordinates of the axis and the 4 × 4 transform; add a wrench `F = [m; f]` and see its
//! own axis and pitch and the reciprocal product `Fᵀ S` (homework 2 and 3 of the notes; erratum
//! (3.1.1b)).
//!
//! URL parameters (defaults are left out):
//! - `q=x,y,z` a point on the axis (m, each within ±5), `s=x,y,z` its direction (each within ±10; a
//!   zero vector is kept and explained, a non-unit one normalised);
//! - `h=` the finite pitch (m/rad, −2 to 2), `inf=0|1` the pitch is infinite (pure translation);
//! - `theta=` the rotation angle in degrees (−720 to 720, finite pitch), `d=` the translation distance
//!   in metres (−3 to 3, infinite pitch), `t=` the animation time as a fraction of the motion (0 to 1);
//! - `m=x,y,z` and `f=x,y,z` the wrench's moment (N·m) and force (N), each within ±10;
//! - `seed=` the exercise instance (whole number 0 to 10⁹), `cam=` the 3D camera (only when moved).
//!
//! Playing is not written to the URL: a link opens paused at its time `t`.

use std::ops::RangeInclusive;

use egui::{RichText, Slider, Ui, Vec2 as EVec2};
use nalgebra::{Matrix4, Vector3, Vector6};
use rbot_core::screw::{Pitch, ScrewAxis, ScrewError, Twist, Wrench, reciprocal_product};
use rbot_core::se3;
use rbot_scene::glam::Vec3;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{OrbitCamera, Scene3d, TriadStyle, Viewport3d};

use crate::exercise::{ExerciseState, Feedback, list_exercise_ui, parse_numbers};
use crate::format::{self, compact};
use crate::layout::{self, SidePanel};
use crate::space::{
    self, SEED_KEY, SplitMix64, ground_and_world_frame, matrix_grid, v3, vector_edit, vector_text,
};
use crate::url_state::{
    ParamIssue, Query, format_list, format_number, read_flag, read_number, read_vec3,
};
use crate::widgets::{Notice, notice_ui, value_row};
use crate::{Chapter, Lesson};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "screws_and_twists";

/// Largest absolute coordinate of the point `q` (m).
pub const POINT_LIMIT: f64 = 5.0;
/// Largest absolute component of the direction `s`.
pub const DIRECTION_LIMIT: f64 = 10.0;
/// Allowed finite pitches (m/rad).
pub const PITCH_RANGE: RangeInclusive<f64> = -2.0..=2.0;
/// Allowed rotation angles θ in degrees (finite pitch).
pub const THETA_RANGE_DEG: RangeInclusive<f64> = -720.0..=720.0;
/// Allowed translation distances (m, infinite pitch).
pub const DISTANCE_RANGE: RangeInclusive<f64> = -3.0..=3.0;
/// The animation time, as a fraction of the whole motion.
pub const TIME_RANGE: RangeInclusive<f64> = 0.0..=1.0;
/// Largest absolute component of the wrench's moment (N·m) and force (N).
pub const WRENCH_LIMIT: f64 = 10.0;
/// Seconds one play-through of the motion takes.
pub const ANIMATION_SECS: f64 = 4.0;
/// Tolerance on each typed component of an exercise answer.
pub const ANSWER_TOL: f64 = 0.01;
/// |Fᵀ S| below which the wrench and the screw are called reciprocal.
pub const RECIPROCAL_TOL: f64 = 1e-9;
/// Samples of the traced helix.
const HELIX_SAMPLES: usize = 160;
/// The seed of a first visit.
const DEFAULT_SEED: u64 = 1;

/// The home pose of the body frame `{b}`: no rotation, origin at (1.2, 0, 0.3) m.
pub fn body_home() -> Matrix4<f64> {
    se3::from_parts(&nalgebra::Matrix3::identity(), &Vector3::new(1.2, 0.0, 0.3))
}

fn home_camera() -> OrbitCamera {
    OrbitCamera::new(
        Vec3::new(0.3, 0.0, 0.6),
        6.5,
        35_f32.to_radians(),
        24_f32.to_radians(),
    )
}

/// The lesson state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct ScrewsAndTwists {
    q: [f64; 3],
    s: [f64; 3],
    h: f64,
    infinite: bool,
    theta_deg: f64,
    distance: f64,
    t: f64,
    playing: bool,
    moment: [f64; 3],
    force: [f64; 3],
    camera: OrbitCamera,
    seed: u64,
    ex_screw: ExerciseState,
    ex_pitch: ExerciseState,
}

impl Default for ScrewsAndTwists {
    fn default() -> Self {
        Self {
            q: [0.0, 0.0, 0.0],
            s: [0.0, 0.0, 1.0],
            h: 0.2,
            infinite: false,
            theta_deg: 270.0,
            distance: 1.5,
            t: 1.0,
            playing: false,
            // A unit weight on the vertical line through (−1, 1, 0): m = p × f.
            moment: [-1.0, -1.0, 0.0],
            force: [0.0, 0.0, -1.0],
            camera: home_camera(),
            seed: DEFAULT_SEED,
            ex_screw: ExerciseState::default(),
            ex_pitch: ExerciseState::default(),
        }
    }
}

/// One seeded exercise instance.
#[derive(Clone, Debug, PartialEq)]
pub struct Instance {
    /// A point on the axis.
    pub q: Vector3<f64>,
    /// The direction given (not always unit length).
    pub s: Vector3<f64>,
    /// The pitch, `Pitch::Infinite` for a pure translation.
    pub pitch: Pitch,
    /// A twist `[ω; v]` (not unit) whose pitch the second exercise asks for.
    pub twist: Vector6<f64>,
}

impl Instance {
    /// The instance drawn from `seed`.
    #[expect(
        clippy::cast_precision_loss,
        reason = "small whole numbers (|k| ≤ 3) are exact in f64"
    )]
    pub fn from_seed(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let axis = usize::try_from(rng.int(0, 2)).unwrap_or(0);
        let scale = [1.0, 2.0, -1.0][usize::try_from(rng.int(0, 2)).unwrap_or(0)];
        let mut s = Vector3::zeros();
        s[axis] = scale;
        let q = Vector3::new(
            rng.int(-2, 2) as f64,
            rng.int(-2, 2) as f64,
            rng.int(-1, 1) as f64,
        );
        let pitch = match rng.int(0, 5) {
            0 => Pitch::Finite(0.0),
            1 => Pitch::Finite(0.5),
            2 => Pitch::Finite(-0.5),
            3 => Pitch::Finite(1.0),
            4 => Pitch::Finite(2.0),
            _ => Pitch::Infinite,
        };
        let pure_translation = rng.int(0, 4) == 0;
        let mut twist = Vector6::zeros();
        for k in 0..3 {
            if !pure_translation {
                twist[k] = rng.int(-2, 2) as f64;
            }
            twist[k + 3] = rng.int(-3, 3) as f64;
        }
        if twist.fixed_rows::<3>(0).norm() == 0.0 && !pure_translation {
            twist[2] = 2.0;
        }
        if twist.fixed_rows::<3>(3).norm() == 0.0 {
            twist[3] = 1.0;
        }
        Self { q, s, pitch, twist }
    }

    /// The unit screw `S = [ω; v]` of the axis (`ω = s/‖s‖`, or `[0; s/‖s‖]` for `h = ∞`).
    ///
    /// # Errors
    /// Never for a drawn instance (its `s` is not zero).
    pub fn screw(&self) -> Result<Twist, ScrewError> {
        match self.pitch {
            Pitch::Finite(h) => Twist::from_axis(&self.q, &self.s, h),
            Pitch::Infinite => Twist::pure_translation(&self.s),
        }
    }
}

/// The verdict on a typed `S = [ω; v]` for the axis of `inst`.
pub fn check_screw_answer(inst: &Instance, answer: &[f64]) -> Feedback {
    let Ok(expected) = inst.screw() else {
        return Feedback::Invalid("This instance has no axis; draw a new exercise.".to_owned());
    };
    if answer.len() != 6 {
        return Feedback::Invalid(format!(
            "Type six numbers ω₁, ω₂, ω₃, v₁, v₂, v₃ (angular part first); got {}.",
            answer.len()
        ));
    }
    let a = Vector6::from_column_slice(answer);
    let e = expected.0;
    let off = |x: &Vector6<f64>| (x - e).amax();
    if off(&a) <= ANSWER_TOL {
        return Feedback::Correct(
            "That is the unit screw: ω = ŝ (zero for h = ∞) and v = −ŝ × q + h ŝ (just ŝ for a pure \
             translation)."
                .to_owned(),
        );
    }
    if (a + e).amax() <= ANSWER_TOL {
        return Feedback::Incorrect(
            "Your screw describes the same line traversed the other way. The direction s is given, so \
             the unit screw points along it: its sign is fixed."
                .to_owned(),
        );
    }
    let (ae, aa) = (e.fixed_rows::<3>(0), a.fixed_rows::<3>(0));
    if (aa - ae).amax() > ANSWER_TOL {
        let hint = if inst.pitch.is_infinite() {
            "A pure translation does not rotate: its angular part ω is zero."
        } else if (aa - inst.s).amax() <= ANSWER_TOL {
            "The angular part must have length 1: divide s by ‖s‖ first."
        } else {
            "The angular part ω is the unit direction ŝ = s/‖s‖ of the axis."
        };
        return Feedback::Incorrect(hint.to_owned());
    }
    let hint = if inst.pitch.is_infinite() {
        "For h = ∞ the linear part is the unit direction of the translation, v = ŝ."
    } else {
        "ω is right. For v use v = −ŝ × q + h ŝ (that is q × ŝ + h ŝ): check the order of the cross \
         product and the pitch term."
    };
    Feedback::Incorrect(hint.to_owned())
}

/// The verdict on a typed pitch for the twist of `inst` (`None`: the student typed ∞).
pub fn check_pitch_answer(inst: &Instance, answer: Option<f64>) -> Feedback {
    let twist = Twist(inst.twist);
    match (twist.pitch(), answer) {
        (Pitch::Infinite, None) => Feedback::Correct(
            "ω = 0: the body does not turn at all, so the pitch (translation per radian) is infinite \
             — a pure translation."
                .to_owned(),
        ),
        (Pitch::Infinite, Some(_)) => Feedback::Incorrect(
            "Look at the angular part before dividing by ‖ω‖².".to_owned(),
        ),
        (Pitch::Finite(_), None) => Feedback::Incorrect(
            "This twist does rotate (ω ≠ 0), so its pitch is a finite number.".to_owned(),
        ),
        (Pitch::Finite(h), Some(x)) => {
            let w = twist.angular();
            if (x - h).abs() <= ANSWER_TOL {
                Feedback::Correct(format!(
                    "h = ωᵀv/‖ω‖² = {}/{} — the same for every multiple of the twist.",
                    format_number(w.dot(&twist.linear()), 3),
                    format_number(w.norm_squared(), 3)
                ))
            } else if (x - w.dot(&twist.linear())).abs() <= ANSWER_TOL {
                Feedback::Incorrect(
                    "You have ωᵀv; the pitch divides it by ‖ω‖² so that it does not depend on how \
                     fast the body moves."
                        .to_owned(),
                )
            } else {
                Feedback::Incorrect(
                    "Use h = ωᵀv/‖ω‖² with ω the first three and v the last three entries.".to_owned(),
                )
            }
        }
    }
}

/// Reads a pitch: a number, or `∞` / `inf` / `infinity` (`Some(None)`).
pub fn parse_pitch(input: &str) -> Option<Option<f64>> {
    let t = input.trim().to_lowercase();
    if matches!(t.as_str(), "∞" | "inf" | "infinity" | "+∞" | "+inf") {
        return Some(None);
    }
    crate::exercise::parse_answer(&t).map(Some)
}

/// Everything the lesson shows, computed from the state by `rbot_core`.
struct Report {
    screw: Twist,
    axis: ScrewAxis,
    /// θ in radians (finite pitch) or the distance in metres (infinite pitch) at the current time.
    now: f64,
    /// The whole motion's θ or distance.
    total: f64,
    transform: Matrix4<f64>,
}

impl ScrewsAndTwists {
    /// The point on the axis.
    pub fn q(&self) -> Vector3<f64> {
        Vector3::from(self.q)
    }

    /// The direction as entered.
    pub fn s(&self) -> Vector3<f64> {
        Vector3::from(self.s)
    }

    /// The finite pitch on the slider (m/rad).
    pub fn h(&self) -> f64 {
        self.h
    }

    /// `true` when the pitch is set to ∞.
    pub fn is_infinite(&self) -> bool {
        self.infinite
    }

    /// The animation time in `[0, 1]`.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// `true` while the animation plays.
    pub fn is_playing(&self) -> bool {
        self.playing
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The wrench `F = [m; f]`.
    pub fn wrench(&self) -> Wrench {
        Wrench::new(Vector3::from(self.moment), Vector3::from(self.force))
    }

    /// The pitch of the screw as set: `Pitch::Infinite` when the toggle is on.
    pub fn pitch(&self) -> Pitch {
        if self.infinite {
            Pitch::Infinite
        } else {
            Pitch::Finite(self.h)
        }
    }

    /// The unit screw `S = [ω; v]` from `(q, s, h)` via `rbot_core::screw`.
    ///
    /// # Errors
    /// A zero or non-finite direction.
    pub fn screw(&self) -> Result<Twist, ScrewError> {
        match self.pitch() {
            Pitch::Finite(h) => Twist::from_axis(&self.q(), &self.s(), h),
            Pitch::Infinite => Twist::pure_translation(&self.s()),
        }
    }

    /// The motion's total magnitude: θ in radians, or the distance in metres for `h = ∞`.
    pub fn total_magnitude(&self) -> f64 {
        if self.infinite {
            self.distance
        } else {
            self.theta_deg.to_radians()
        }
    }

    fn report(&self) -> Result<Report, ScrewError> {
        let screw = self.screw()?;
        let axis = screw.axis()?;
        let total = self.total_magnitude();
        let now = total * self.t;
        Ok(Report {
            screw,
            axis,
            now,
            total,
            transform: screw.exp(now),
        })
    }

    fn set_preset_rotation(&mut self) {
        self.infinite = false;
        self.h = 0.0;
        self.t = 1.0;
    }

    fn set_preset_translation(&mut self) {
        self.infinite = true;
        self.t = 1.0;
    }

    fn new_exercise(&mut self) {
        let mut rng = SplitMix64::new(self.seed);
        // MAX_SEED is 10⁹, far below u64::MAX.
        self.seed = rng.next_u64() % 1_000_000_000;
        self.ex_screw = ExerciseState::default();
        self.ex_pitch = ExerciseState::default();
    }

    // ---- UI -------------------------------------------------------------------------------------

    fn intro_ui(ui: &mut Ui) {
        ui.label(
            "Every rigid motion is a screw motion: a turn about a line together with a slide along \
             it. The line is the screw axis, the pitch h is how far the body slides per radian of \
             turning. h = 0 is a pure rotation; a pure translation has no turning at all, so its \
             pitch is infinite. Twists and screws are written S = [ω; v], angular part first.",
        );
    }

    fn axis_controls_ui(&mut self, ui: &mut Ui) {
        ui.spacing_mut().slider_width = (ui.available_width() - 150.0).clamp(100.0, 220.0);
        ui.label(RichText::new("Screw axis").strong());
        vector_edit(ui, "q (m)", &mut self.q, POINT_LIMIT, 0.02);
        vector_edit(ui, "s", &mut self.s, DIRECTION_LIMIT, 0.02);
        ui.add_enabled(
            !self.infinite,
            Slider::new(&mut self.h, PITCH_RANGE)
                .text("h")
                .suffix(" m/rad")
                .max_decimals(3),
        )
        .on_hover_text("Pitch: translation along the axis per radian of rotation");
        ui.checkbox(&mut self.infinite, "h = ∞ (pure translation)")
            .on_hover_text(
                "An infinite pitch, not a large number: the body does not turn, ω = 0, and slides \
                 along s by the distance d.",
            );
        if self.infinite {
            ui.add(
                Slider::new(&mut self.distance, DISTANCE_RANGE)
                    .text("d")
                    .suffix(" m")
                    .max_decimals(3),
            )
            .on_hover_text("Magnitude of a pure translation: the distance slid along s");
        } else {
            ui.add(
                Slider::new(&mut self.theta_deg, THETA_RANGE_DEG)
                    .text("θ")
                    .suffix("°")
                    .max_decimals(1),
            )
            .on_hover_text("Magnitude of the screw motion: the angle turned about the axis");
        }
        ui.horizontal_wrapped(|ui| {
            ui.label("Presets:");
            if ui
                .button("Pure rotation (h = 0)")
                .on_hover_text("Keep the axis, set the pitch to 0")
                .clicked()
            {
                self.set_preset_rotation();
            }
            if ui
                .button("Pure translation (h = ∞)")
                .on_hover_text("Keep the direction, set the pitch to ∞")
                .clicked()
            {
                self.set_preset_translation();
            }
            if ui
                .button("Reset")
                .on_hover_text("Back to this lesson's starting state")
                .clicked()
            {
                self.reset();
            }
        });
    }

    fn animation_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            let label = if self.playing { "Pause" } else { "Play" };
            if ui
                .button(label)
                .on_hover_text("Run the motion from the home pose")
                .clicked()
            {
                if !self.playing && self.t >= 1.0 {
                    self.t = 0.0;
                }
                self.playing = !self.playing;
            }
            let r = ui.add(
                Slider::new(&mut self.t, TIME_RANGE)
                    .text("t")
                    .max_decimals(3),
            );
            if r.changed() {
                self.playing = false;
            }
        });
        ui.label(
            RichText::new(
                "t runs from 0 (home pose) to 1 (the whole motion); the body is shown at e^{[S]θt}.",
            )
            .weak(),
        );
    }

    fn direction_notices_ui(&self, ui: &mut Ui) {
        let s = self.s();
        let n = s.norm();
        if n > rbot_core::NEAR_ZERO && (n - 1.0).abs() > 1e-9 && n.is_finite() {
            notice_ui(
                ui,
                Notice::Info,
                &format!(
                    "s is not a unit vector (‖s‖ = {}); it is normalised to ŝ = {} before the screw \
                     is built.",
                    format::number(n, 4),
                    vector_text((s / n).as_slice())
                ),
            );
        }
    }

    fn error_ui(ui: &mut Ui, e: ScrewError) {
        let text = match e {
            ScrewError::ZeroDirection => {
                "The direction s is the zero vector, so there is no axis: a line needs a direction. \
                 Enter a non-zero s."
            }
            ScrewError::NonFinite => "An entry is not a finite number.",
            ScrewError::ZeroScrew => "The screw is zero, so it has no axis.",
        };
        notice_ui(ui, Notice::Error, text);
    }

    fn magnitude_text(&self, x: f64) -> String {
        if self.infinite {
            format!("{} m", format::number(x, 4))
        } else {
            format!("{} ({} rad)", format::degrees(x), format::number(x, 4))
        }
    }

    fn values_ui(&self, ui: &mut Ui, r: &Report, two_columns: bool) {
        // Side by side only where both columns fit (each needs about 330 points for its vectors),
        // e.g. not in the app at 1200 px with the lesson index open.
        if two_columns && ui.available_width() >= 660.0 {
            ui.columns(2, |cols| {
                self.twist_values_ui(&mut cols[0], r);
                self.motion_values_ui(&mut cols[1], r);
            });
        } else {
            self.twist_values_ui(ui, r);
            self.motion_values_ui(ui, r);
        }
    }

    fn twist_values_ui(&self, ui: &mut Ui, r: &Report) {
        ui.label(RichText::new("Twist coordinates S = [ω; v] (angular first)").strong());
        egui::Grid::new("st_twist").num_columns(2).show(ui, |ui| {
            value_row(
                ui,
                "ω",
                &vector_text(r.screw.angular().as_slice()),
                "Angular part: the unit direction of the axis (zero for a pure translation)",
            );
            value_row(
                ui,
                "v",
                &vector_text(r.screw.linear().as_slice()),
                "Linear part: −ŝ × q + h ŝ, the velocity of the body point at the origin per unit \
                 speed (ŝ for a pure translation)",
            );
            let pitch = match r.screw.pitch() {
                Pitch::Finite(h) => format::number(h, 4),
                Pitch::Infinite => "∞ (ω = 0)".to_owned(),
            };
            value_row(
                ui,
                "h = ωᵀv/‖ω‖²",
                &pitch,
                "The pitch read back from S (3.1.6); infinite when ω = 0",
            );
            value_row(
                ui,
                "‖S‖",
                &format::number(r.screw.magnitude(), 4),
                "Magnitude of S (3.1.7): ‖ω‖, or ‖v‖ when ω = 0. A unit screw has magnitude 1.",
            );
            value_row(
                ui,
                "θ",
                &self.magnitude_text(r.total),
                "The magnitude of the motion: radians for a rotation, metres for a pure translation",
            );
            value_row(
                ui,
                "θ t (now)",
                &self.magnitude_text(r.now),
                "How far the animated body has gone",
            );
        });

        ui.add_space(4.0);
        ui.label(RichText::new("Axis as a Plücker line").strong());
        egui::Grid::new("st_plucker").num_columns(2).show(ui, |ui| {
            value_row(
                ui,
                "direction",
                &vector_text(r.axis.direction.as_slice()),
                "Unit direction of the axis",
            );
            if r.axis.pitch.is_infinite() {
                value_row(
                    ui,
                    "moment",
                    "not defined",
                    "A pure translation has a direction but no particular line: every parallel line \
                     gives the same motion",
                );
                value_row(
                    ui,
                    "closest point",
                    "not defined",
                    "Only the direction of a pure translation matters",
                );
            } else {
                value_row(
                    ui,
                    "moment q × ŝ",
                    &vector_text(r.axis.moment.as_slice()),
                    "The moment of the line about the origin; the same for every point q on the line",
                );
                value_row(
                    ui,
                    "closest point",
                    &vector_text(r.axis.point.as_slice()),
                    "The point of the axis nearest to the origin, ω × v/‖ω‖²",
                );
            }
        });
    }

    fn motion_values_ui(&self, ui: &mut Ui, r: &Report) {
        ui.label(RichText::new("e^{[S]θt} (4 × 4, at the current time)").strong());
        matrix_grid(ui, "st_exp", &r.transform, 3);
        self.case_notice_ui(ui, r);
    }

    fn case_notice_ui(&self, ui: &mut Ui, r: &Report) {
        let text = if self.infinite {
            "Pure translation: ω = 0, so e^{[S]θ} = [[I, ŝθ], [0, 1]] — every point of the body moves \
             by the same vector and the helix is a straight segment. θ is a distance here (metres), \
             not an angle."
                .to_owned()
        } else if self.h == 0.0 {
            "Pure rotation: h = 0, so v = −ŝ × q is perpendicular to ω and every point of the body \
             moves on a circle about the axis; the helix closes into a circle."
                .to_owned()
        } else if r.total.abs() < 1e-9 {
            "θ = 0: e^{[S]0} = I whatever the axis — the body stays home.".to_owned()
        } else {
            format!(
                "Screw motion: the body turns by θ and slides h θ = {} m along the axis at the same \
                 time.",
                format::number(self.h * r.total, 4)
            )
        };
        notice_ui(ui, Notice::Info, &text);
        let home = se3::parts(&body_home()).1;
        let on_axis = if self.infinite {
            false
        } else {
            (home - r.axis.point).cross(&r.axis.direction).norm() < 1e-6
        };
        if on_axis {
            notice_ui(
                ui,
                Notice::Warning,
                "The traced point lies on the axis: it only slides along the axis, so its path is a \
                 segment (or a single point for h = 0).",
            );
        }
    }

    fn wrench_ui(&mut self, ui: &mut Ui, screw: Option<&Twist>) {
        ui.label(RichText::new("A wrench F = [m; f] (moment first)").strong());
        ui.label(
            "A wrench is a force f with a moment m about the origin. It too has an axis — the line of \
             action — and a pitch m·f/‖f‖² (∞ for a pure couple).",
        );
        vector_edit(ui, "m (N·m)", &mut self.moment, WRENCH_LIMIT, 0.02);
        vector_edit(ui, "f (N)", &mut self.force, WRENCH_LIMIT, 0.02);
        let wrench = self.wrench();
        egui::Grid::new("st_wrench").num_columns(2).show(ui, |ui| {
            let pitch = match wrench.pitch() {
                Pitch::Finite(h) => format!("{} m", format::number(h, 4)),
                Pitch::Infinite => "∞ (a pure couple)".to_owned(),
            };
            value_row(
                ui,
                "wrench pitch",
                &pitch,
                "m·f/‖f‖²: the moment about the line of action per unit force",
            );
            match wrench.axis() {
                Ok(a) => {
                    value_row(
                        ui,
                        "wrench direction",
                        &vector_text(a.direction.as_slice()),
                        "f/‖f‖ (m/‖m‖ for a pure couple)",
                    );
                    if !a.pitch.is_infinite() {
                        value_row(
                            ui,
                            "line of action through",
                            &vector_text(a.point.as_slice()),
                            "The point of the line of action nearest to the origin, f × m/‖f‖²",
                        );
                    }
                }
                Err(_) => value_row(
                    ui,
                    "wrench axis",
                    "none (F = 0)",
                    "A zero wrench has no axis",
                ),
            }
            if let Some(screw) = screw {
                let power = reciprocal_product(screw, &wrench);
                value_row(
                    ui,
                    "m·ω",
                    &format::number(wrench.moment().dot(&screw.angular()), 4),
                    "Power of the moment on the rotation",
                );
                value_row(
                    ui,
                    "f·v",
                    &format::number(wrench.force().dot(&screw.linear()), 4),
                    "Power of the force on the velocity of the point at the origin",
                );
                value_row(
                    ui,
                    "Fᵀ S = m·ω + f·v",
                    &format::number(power, 4),
                    "The reciprocal product: power (W) the wrench delivers when the body moves along \
                     the screw at unit speed",
                );
            }
        });
        if let Some(screw) = screw {
            let power = reciprocal_product(screw, &wrench);
            if power.abs() <= RECIPROCAL_TOL {
                notice_ui(
                    ui,
                    Notice::Info,
                    "Fᵀ S = 0: the wrench and the screw are reciprocal. The wrench does no work on \
                     this motion, so a joint that allows only this motion can carry it without a \
                     motor.",
                );
            } else {
                ui.label(
                    RichText::new(
                        "Fᵀ S ≠ 0: the wrench does work on this motion. They are reciprocal when \
                         Fᵀ S = 0.",
                    )
                    .weak(),
                );
            }
            self.wrench_presets_ui(ui, screw);
        }
    }

    fn wrench_presets_ui(&mut self, ui: &mut Ui, screw: &Twist) {
        ui.horizontal_wrapped(|ui| {
                ui.label("Wrench presets:");
                let dir = screw_direction(screw);
                let q = self.q();
                if ui
                    .button("Force ⊥ through the axis")
                    .on_hover_text("A unit force through q, perpendicular to the axis: reciprocal to every pitch")
                    .clicked()
                {
                    let f = perpendicular(&dir);
                    self.force = f.into();
                    self.moment = q.cross(&f).into();
                }
                if ui
                    .button("Force along the axis")
                    .on_hover_text("A unit force along the axis through q: its power is the pitch (1 for a pure translation)")
                    .clicked()
                {
                    self.force = dir.into();
                    self.moment = q.cross(&dir).into();
                }
                if ui
                    .button("Couple about the axis")
                    .on_hover_text("A unit moment about the axis and no force")
                    .clicked()
                {
                    self.force = [0.0; 3];
                    self.moment = dir.into();
                }
            });
    }

    fn exercises_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("Exercises").strong());
            if ui
                .button("New exercise")
                .on_hover_text("Draw another random instance (the seed is kept in the link)")
                .clicked()
            {
                self.new_exercise();
            }
            ui.label(RichText::new(format!("seed {}", self.seed)).weak());
        });
        let inst = Instance::from_seed(self.seed);
        let pitch = match inst.pitch {
            Pitch::Finite(h) => format_number(h, 3),
            Pitch::Infinite => "∞".to_owned(),
        };
        let prompt = format!(
            "An axis passes through q = {} with direction s = {} and pitch h = {}. Type its unit \
             screw S = [ω; v] as six numbers (angular part first).",
            compact(inst.q.as_slice()),
            compact(inst.s.as_slice()),
            pitch
        );
        list_exercise_ui(ui, "1", &prompt, "S = [ω; v]", &mut self.ex_screw, |text| {
            match parse_numbers(text) {
                Some(v) => check_screw_answer(&inst, &v),
                None => Feedback::Invalid("Type six numbers separated by commas.".to_owned()),
            }
        });
        let prompt = format!(
            "A body moves with the twist V = [ω; v] = {}. What is the pitch of its screw? (Type ∞ or \
             inf for an infinite pitch.)",
            compact(inst.twist.as_slice())
        );
        list_exercise_ui(
            ui,
            "2",
            &prompt,
            "h",
            &mut self.ex_pitch,
            |text| match parse_pitch(text) {
                Some(p) => check_pitch_answer(&inst, p),
                None => Feedback::Invalid("Type a number, or ∞.".to_owned()),
            },
        );
    }

    fn notes_ui(&self, ui: &mut Ui) {
        let erratum = rbot_core::errata::PLUCKER_MOMENT;
        egui::CollapsingHeader::new("About the notes: erratum (3.1.1b)")
            .id_salt("st_errata")
            .show(ui, |ui| {
                ui.label(format!("Notes: {}", erratum.notes_say));
                ui.label(format!("Correct: {}", erratum.correct));
                ui.label(
                    "The moment part of the axis is v − hω, coordinate by coordinate; the printed \
                     middle entry mixes the first linear coordinate with the second angular one.",
                );
                let check = if self.infinite {
                    None
                } else {
                    rbot_core::errata::check_plucker_moment(&self.q(), &self.s(), self.h).ok()
                };
                let text = match check {
                    Some(c) => format!(
                        "Checked on the current axis: the printed form is off by {}, the corrected \
                         form by {} ({}).",
                        format::number(c.notes_deviation, 3),
                        format::number(c.corrected_deviation, 3),
                        c.what
                    ),
                    None => "Not checked: the axis needs a non-zero direction and a finite pitch."
                        .to_owned(),
                };
                ui.label(RichText::new(text).weak());
            });
    }

    fn scene_ui(&mut self, ui: &mut Ui, r: Option<&Report>, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let mut scene = Scene3d::new();
        ground_and_world_frame(&mut scene, &palette, 3.0);
        let home = body_home();
        let body_color = egui::Color32::from_rgb(200, 140, 80);
        let half = Vec3::new(0.25, 0.15, 0.1);
        let axis_color = egui::Color32::from_rgb(236, 200, 90);
        // The home pose, faint.
        scene.cuboid(
            space::pose(&home),
            half,
            egui::Color32::from_rgba_unmultiplied(200, 140, 80, 60),
        );
        scene.triad(
            space::pose(&home),
            &TriadStyle {
                length: 0.4,
                opacity: 0.35,
                axis_labels: false,
                ..TriadStyle::default()
            },
        );
        if let Some(r) = r {
            let d = r.axis.direction;
            let through = if r.axis.pitch.is_infinite() {
                self.q()
            } else {
                r.axis.point
            };
            scene.line(
                v3(&(through - d * 6.0)),
                v3(&(through + d * 6.0)),
                axis_color,
                2.5,
            );
            scene.label(v3(&(through + d * 2.6)), "screw axis", axis_color);
            if !r.axis.pitch.is_infinite() {
                scene.sphere(v3(&self.q()), 0.05, axis_color);
                scene.label(v3(&self.q()) + Vec3::new(0.0, 0.0, -0.15), "q", axis_color);
                if r.axis.point.norm() > 1e-6 {
                    scene.dashed_line(
                        Vec3::ZERO,
                        v3(&r.axis.point),
                        egui::Color32::from_gray(170),
                        1.5,
                        0.06,
                    );
                }
            }
            // The helix traced by the body origin.
            let origin = se3::parts(&home).1;
            #[expect(
                clippy::cast_precision_loss,
                reason = "sample counts are small integers"
            )]
            let path: Vec<Vec3> = (0..=HELIX_SAMPLES)
                .map(|k| {
                    let x = r.total * (k as f64) / (HELIX_SAMPLES as f64);
                    v3(&se3::transform_point(&r.screw.exp(x), &origin))
                })
                .collect();
            scene.polyline(&path, palette.velocity.gamma_multiply(0.45), 1.5);
            let done = {
                #[expect(
                    clippy::cast_possible_truncation,
                    clippy::cast_sign_loss,
                    reason = "t ∈ [0, 1] times a small count"
                )]
                let n = (self.t.clamp(0.0, 1.0) * HELIX_SAMPLES as f64).round() as usize;
                n
            };
            let mut travelled: Vec<Vec3> = path[..=done.min(HELIX_SAMPLES)].to_vec();
            travelled.push(v3(&se3::transform_point(&r.transform, &origin)));
            scene.polyline(&travelled, palette.velocity, 3.0);
            // The body at θ t.
            let now = r.transform * home;
            scene.cuboid(space::pose(&now), half, body_color);
            scene.triad(
                space::pose(&now),
                &TriadStyle {
                    length: 0.5,
                    name: "b".to_owned(),
                    ..TriadStyle::default()
                },
            );
        }
        self.draw_wrench(&mut scene, &palette);
        let label = "3D view: screw axis, helix and body";
        let response = Viewport3d::new("st_view", &mut self.camera, home_camera())
            .size(size)
            .label(label)
            .show(ui, &scene);
        let _ = response;
        ui.label(
            RichText::new(
                "Yellow: the screw axis. Blue: the helix traced by the origin of {b}. Orange arrow: \
                 the wrench's force on its line of action.",
            )
            .weak(),
        );
    }

    fn draw_wrench(&self, scene: &mut Scene3d, palette: &Palette) {
        let wrench = self.wrench();
        let Ok(a) = wrench.axis() else { return };
        match a.pitch {
            Pitch::Finite(_) => {
                let f = wrench.force();
                let len = (0.8 * f.norm()).clamp(0.4, 2.0);
                scene.dashed_line(
                    v3(&(a.point - a.direction * 5.0)),
                    v3(&(a.point + a.direction * 5.0)),
                    palette.force.gamma_multiply(0.6),
                    1.5,
                    0.1,
                );
                // The arrow ends at the line's point nearest to the origin, pushing on it.
                let tail = a.point - a.direction * len;
                scene.arrow(v3(&tail), v3(&a.point), 0.025, palette.force);
                scene.label(v3(&tail) + Vec3::new(0.0, 0.0, 0.12), "F", palette.force);
            }
            Pitch::Infinite => {
                let len = (0.5 * wrench.moment().norm()).clamp(0.3, 2.0);
                let tip = a.direction * len;
                scene.arrow(Vec3::ZERO, v3(&tip), 0.025, palette.force);
                scene.label(
                    v3(&tip) + Vec3::new(0.0, 0.0, 0.12),
                    "couple m",
                    palette.force,
                );
            }
        }
    }

    fn side_ui(&mut self, ui: &mut Ui, report: Result<&Report, ScrewError>) {
        Self::intro_ui(ui);
        ui.separator();
        self.axis_controls_ui(ui);
        self.direction_notices_ui(ui);
        if let Err(e) = report {
            Self::error_ui(ui, e);
        }
        ui.separator();
        self.animation_ui(ui);
    }

    fn lower_ui(&mut self, ui: &mut Ui, report: Option<&Report>) {
        ui.separator();
        let screw = report.map(|r| r.screw);
        self.wrench_ui(ui, screw.as_ref());
        ui.separator();
        self.exercises_ui(ui);
        self.notes_ui(ui);
    }
}

/// The unit direction of a unit screw's motion: `ω`, or `v` for a pure translation.
fn screw_direction(screw: &Twist) -> Vector3<f64> {
    if screw.is_pure_translation() {
        screw.linear()
    } else {
        screw.angular()
    }
}

/// A unit vector perpendicular to the unit vector `d`.
fn perpendicular(d: &Vector3<f64>) -> Vector3<f64> {
    let other = if d.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    d.cross(&other).normalize()
}

impl Lesson for ScrewsAndTwists {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Screws, twists and wrenches"
    }

    fn chapter(&self) -> Chapter {
        Chapter::RigidBodyMotion
    }

    fn summary(&self) -> &'static str {
        "Place a screw axis with a pitch, animate the screw motion e^{[S]θ} of a body, read S = [ω; v], \
         the pitch and the Plücker line, and test a wrench for reciprocity."
    }

    fn ui(&mut self, ui: &mut Ui) {
        let report = self.report();
        layout::two_pane(
            ui,
            self,
            "st",
            &SidePanel::at_least(400.0, 320.0),
            |l, ui| {
                l.side_ui(ui, report.as_ref().map_err(|e| *e));
                l.lower_ui(ui, report.as_ref().ok());
            },
            |l, ui, ()| {
                let avail = ui.available_size();
                let view = EVec2::new(avail.x, (avail.y * 0.55).max(260.0));
                l.scene_ui(ui, report.as_ref().ok(), view);
                egui::ScrollArea::vertical()
                    .id_salt("st_values_scroll")
                    .show(ui, |ui| match &report {
                        Ok(r) => l.values_ui(ui, r, true),
                        Err(e) => Self::error_ui(ui, *e),
                    });
            },
            |l, ui| {
                l.side_ui(ui, report.as_ref().map_err(|e| *e));
                let width = ui.available_width();
                let view = EVec2::new(width, (0.8 * width).clamp(220.0, 420.0));
                l.scene_ui(ui, report.as_ref().ok(), view);
                if let Ok(r) = &report {
                    l.values_ui(ui, r, false);
                }
                l.lower_ui(ui, report.as_ref().ok());
            },
        );
    }

    fn step(&mut self, dt_secs: f64) -> bool {
        if !self.playing {
            return false;
        }
        if dt_secs.is_finite() && dt_secs > 0.0 {
            self.t += dt_secs / ANIMATION_SECS;
            if self.t > 1.0 {
                self.t = self.t.fract();
            }
        }
        true
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &[
            "q", "s", "h", "inf", "theta", "d", "t", "m", "f", SEED_KEY, "cam",
        ]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        let d = Self::default();
        let mut out = Vec::new();
        let mut push = |key: &str, now: String, default: String| {
            if now != default {
                out.push((key.to_owned(), now));
            }
        };
        let list = |v: &[f64; 3]| format_list(v.iter().copied(), 4);
        push("q", list(&self.q), list(&d.q));
        push("s", list(&self.s), list(&d.s));
        push("h", format_number(self.h, 4), format_number(d.h, 4));
        push(
            "inf",
            u8::from(self.infinite).to_string(),
            u8::from(d.infinite).to_string(),
        );
        push(
            "theta",
            format_number(self.theta_deg, 4),
            format_number(d.theta_deg, 4),
        );
        push(
            "d",
            format_number(self.distance, 4),
            format_number(d.distance, 4),
        );
        push("t", format_number(self.t, 4), format_number(d.t, 4));
        push("m", list(&self.moment), list(&d.moment));
        push("f", list(&self.force), list(&d.force));
        push(SEED_KEY, self.seed.to_string(), d.seed.to_string());
        space::push_camera(&mut out, &self.camera, &home_camera());
        out
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        read_vec3(
            query,
            "q",
            -POINT_LIMIT..=POINT_LIMIT,
            "point on the axis (m)",
            &mut self.q,
            &mut issues,
        );
        read_vec3(
            query,
            "s",
            -DIRECTION_LIMIT..=DIRECTION_LIMIT,
            "axis direction",
            &mut self.s,
            &mut issues,
        );
        read_vec3(
            query,
            "m",
            -WRENCH_LIMIT..=WRENCH_LIMIT,
            "moment of the wrench (N·m)",
            &mut self.moment,
            &mut issues,
        );
        read_vec3(
            query,
            "f",
            -WRENCH_LIMIT..=WRENCH_LIMIT,
            "force of the wrench (N)",
            &mut self.force,
            &mut issues,
        );
        read_number(
            query,
            "h",
            PITCH_RANGE,
            "pitch (m/rad)",
            &mut self.h,
            &mut issues,
        );
        read_number(
            query,
            "theta",
            THETA_RANGE_DEG,
            "angle (degrees)",
            &mut self.theta_deg,
            &mut issues,
        );
        read_number(
            query,
            "d",
            DISTANCE_RANGE,
            "distance (m)",
            &mut self.distance,
            &mut issues,
        );
        read_number(
            query,
            "t",
            TIME_RANGE,
            "animation time",
            &mut self.t,
            &mut issues,
        );
        read_flag(query, "inf", &mut self.infinite, &mut issues);
        space::read_seed(query, &mut self.seed, &mut issues);
        if let Some(c) = space::read_camera(query, &mut issues) {
            self.camera = c;
        }
        issues
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;

    #[test]
    fn every_seeded_instance_accepts_its_own_answers() {
        for seed in 0..300 {
            let inst = Instance::from_seed(seed);
            let s = inst.screw().unwrap();
            assert!(
                check_screw_answer(&inst, s.0.as_slice()).is_correct(),
                "{seed}"
            );
            let rounded: Vec<f64> = s.0.iter().map(|x| (x * 1000.0).round() / 1000.0).collect();
            assert!(check_screw_answer(&inst, &rounded).is_correct(), "{seed}");
            let flipped: Vec<f64> = s.0.iter().map(|x| -x).collect();
            assert!(!check_screw_answer(&inst, &flipped).is_correct(), "{seed}");
            let answer = match Twist(inst.twist).pitch() {
                Pitch::Finite(h) => Some(h),
                Pitch::Infinite => None,
            };
            assert!(check_pitch_answer(&inst, answer).is_correct(), "{seed}");
            assert!(
                !check_pitch_answer(&inst, Some(99.0)).is_correct(),
                "{seed}"
            );
        }
    }

    #[test]
    fn pitches_are_read_as_numbers_or_infinity() {
        assert_eq!(parse_pitch("∞"), Some(None));
        assert_eq!(parse_pitch(" INF "), Some(None));
        assert_eq!(parse_pitch("0.5"), Some(Some(0.5)));
        assert_eq!(parse_pitch("x"), None);
    }

    #[test]
    fn zero_direction_is_an_error_not_a_nan() {
        let mut l = ScrewsAndTwists::default();
        let (q, _) = Query::parse("s=0,0,0");
        assert!(l.apply_query(&q).is_empty());
        assert_eq!(l.screw(), Err(ScrewError::ZeroDirection));
    }

    #[test]
    fn step_advances_only_while_playing() {
        let mut l = ScrewsAndTwists::default();
        assert!(!l.step(0.1));
        l.playing = true;
        l.t = 0.0;
        assert!(l.step(1.0));
        assert!((l.t - 0.25).abs() < 1e-12);
    }
}
