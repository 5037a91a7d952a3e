//! Lesson `paden_kahan`: the three Paden–Kahan subproblems, drawn in 3D and solved by
//! [`rbot_core::ik`], then chained into the closed-form inverse kinematics of the elbow manipulator
//! one step at a time (course notes §4.7.1, Example 3).
//!
//! For each subproblem the student drags the points `p` and `q` in the view (or types them), turns
//! the axes, and for subproblem 3 sets the distance `δ`; the view shows the axes, the projections
//! onto the plane ⊥ ω, the circles, where they meet and the rotated points, and the panel lists the
//! solutions (none with the reason, one, two, or infinitely many). The elbow section takes a target
//! pose (position and roll, pitch, yaw) and walks through the four steps — subproblem 3 for joint 3,
//! subproblem 2 for joints 1–2, subproblem 2 for joints 4–5, subproblem 1 for joint 6 — for any of
//! the (up to eight) solutions, ending with the forward-kinematics residual; an unreachable target
//! stops at the step that fails, with its reason.
//!
//! URL parameters (defaults are left out):
//! - `sub=1|2|3|elbow` what is shown (default 1);
//! - `p=x,y,z` and `q=x,y,z` the points of the subproblem shown (m, each coordinate within ±2;
//!   `sub=1|2|3` only);
//! - `w=x,y,z` the axis direction of subproblems 1 and 3, `w1=x,y,z` and `w2=x,y,z` the two axes of
//!   subproblem 2 (each component within ±1, normalised by the solver; a zero vector is kept and
//!   explained). Every axis passes through the origin `r = 0`;
//! - `delta=` the distance `δ` of subproblem 3 (m, 0 to 4);
//! - `target=x,y,z` the elbow manipulator's target position (m, each within ±1.5) and `rpy=r,p,y` its
//!   roll, pitch and yaw (degrees, each within ±180; `R = R_z(yaw) R_y(pitch) R_x(roll)`); `step=1…4`
//!   the step of the walk-through (at most the failing step of an unreachable target) and
//!   `branch=1…N` the solution followed (N solutions of that target) — `sub=elbow` only;
//! - `seed=` the exercise instance (whole number 0 to 10⁹), `cam=` the 3D camera (only when moved).
//!
//! A parameter that does not belong to the `sub` shown is reported, not silently dropped.

use std::f64::consts::TAU;
use std::ops::RangeInclusive;

use egui::{Color32, RichText, Slider, Ui, Vec2 as EVec2};
use nalgebra::{DVector, Matrix4, Vector3};
use rbot_core::angles::wrap_to_pi;
use rbot_core::ik::{
    self, Circle, ElbowIk, IkError, Infeasible, Solutions, Subproblem1, Subproblem2, Subproblem3,
    SubproblemStep,
};
use rbot_core::kinematics;
use rbot_core::robot::{Robot, presets, rotation_about};
use rbot_core::rotation::{EulerOrder, euler_to_matrix};
use rbot_core::se3;
use rbot_scene::glam::Vec3;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{OrbitCamera, PickId, Scene3d, TriadStyle, Viewport3d};

use crate::exercise::{ExerciseState, Feedback, list_exercise_ui, parse_answer};
use crate::format::{self, compact};
use crate::layout::{self, SidePanel};
use crate::robot_view::{self, RobotStyle};
use crate::space::{self, SEED_KEY, SplitMix64, v3, vector_edit, vector_text};
use crate::url_state::{ParamIssue, Query, format_list, format_number, read_param};
use crate::widgets::{Notice, notice_ui, value_row};
use crate::{Chapter, Lesson};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "paden_kahan";

/// Largest absolute coordinate of the points `p` and `q` (m).
pub const POINT_LIMIT: f64 = 2.0;
/// Largest absolute component of an axis direction (it is normalised by the solver).
pub const AXIS_LIMIT: f64 = 1.0;
/// Allowed distances `δ` of subproblem 3 (m).
pub const DELTA_RANGE: RangeInclusive<f64> = 0.0..=4.0;
/// Largest absolute coordinate of the elbow manipulator's target position (m).
pub const TARGET_LIMIT: f64 = 1.5;
/// Largest absolute roll, pitch or yaw of the target (degrees).
pub const ANGLE_LIMIT_DEG: f64 = 180.0;
/// The number of steps of the elbow manipulator's solution.
pub const STEPS: usize = 4;
/// How far (degrees, modulo 360°) a typed angle may be from the exercise's answer.
pub const ANSWER_TOLERANCE_DEG: f64 = 0.5;

/// The equations of the four steps, in the notes' order (the same text as
/// [`rbot_core::ik::ElbowStep::equation`], so that a step that fails can show it too).
pub const STEP_EQUATIONS: [&str; STEPS] = [
    "‖e^[ξ₃]θ₃ c₅ − c₀‖ = ‖g c₅ − c₀‖",
    "e^[ξ₁]θ₁ e^[ξ₂]θ₂ (e^[ξ₃]θ₃ c₅) = g c₅",
    "e^[ξ₄]θ₄ e^[ξ₅]θ₅ p₆ = (e^[ξ₁]θ₁ e^[ξ₂]θ₂ e^[ξ₃]θ₃)⁻¹ g p₆",
    "e^[ξ₆]θ₆ p = (e^[ξ₁]θ₁ ⋯ e^[ξ₅]θ₅)⁻¹ g p",
];

/// The joints each step solves (1-based), in the notes' order.
pub const STEP_JOINTS: [&[usize]; STEPS] = [&[3], &[1, 2], &[4, 5], &[6]];

/// The default target of the elbow section: position (m).
pub const DEFAULT_TARGET: [f64; 3] = [0.3, 0.6, 0.7];
/// The default target of the elbow section: roll, pitch, yaw (degrees).
pub const DEFAULT_RPY_DEG: [f64; 3] = [0.0, -30.0, 20.0];
/// A target out of the elbow manipulator's reach (the wrist centre would be 2 m from the shoulder).
pub const UNREACHABLE_TARGET: [f64; 3] = [1.5, 1.5, 1.0];

const DEFAULT_SEED: u64 = 1;
const PICK_P: PickId = PickId(1);
const PICK_Q: PickId = PickId(2);
const CIRCLE_SEGMENTS: u32 = 96;
const ARC_SEGMENTS: u32 = 48;

const COLOR_P: Color32 = Color32::from_rgb(255, 160, 60);
const COLOR_Q: Color32 = Color32::from_rgb(90, 210, 120);
const COLOR_AXIS1: Color32 = Color32::from_rgb(90, 150, 255);
const COLOR_AXIS2: Color32 = Color32::from_rgb(200, 120, 255);
const COLOR_SOLUTION: Color32 = Color32::from_rgb(255, 90, 200);
const COLOR_OTHER: Color32 = Color32::from_rgb(150, 110, 140);
const COLOR_PROJECTION: Color32 = Color32::from_rgb(200, 200, 120);
const COLOR_DELTA: Color32 = Color32::from_rgb(80, 210, 220);
const COLOR_GHOST: Color32 = Color32::from_rgba_unmultiplied_const(150, 160, 200, 80);

/// What the lesson shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Subproblem 1: one axis, `e^{[ξ]θ} p = q`.
    One,
    /// Subproblem 2: two axes meeting at a point, `e^{[ξ₁]θ₁} e^{[ξ₂]θ₂} p = q`.
    Two,
    /// Subproblem 3: one axis and a distance, `‖e^{[ξ]θ} p − q‖ = δ`.
    Three,
    /// The elbow manipulator solved step by step.
    Elbow,
}

impl Mode {
    /// Every mode, in the order of the picker.
    pub const ALL: [Self; 4] = [Self::One, Self::Two, Self::Three, Self::Elbow];

    /// The `sub=` value.
    pub fn param(self) -> &'static str {
        match self {
            Self::One => "1",
            Self::Two => "2",
            Self::Three => "3",
            Self::Elbow => "elbow",
        }
    }

    /// The mode of a `sub=` value.
    pub fn from_param(value: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.param() == value.trim())
    }

    /// The picker's label.
    pub fn name(self) -> &'static str {
        match self {
            Self::One => "Subproblem 1",
            Self::Two => "Subproblem 2",
            Self::Three => "Subproblem 3",
            Self::Elbow => "Elbow manipulator",
        }
    }

    /// The index of a subproblem's input (`None` for the elbow section).
    fn input_index(self) -> Option<usize> {
        match self {
            Self::One => Some(0),
            Self::Two => Some(1),
            Self::Three => Some(2),
            Self::Elbow => None,
        }
    }
}

/// The data of one subproblem as the student set it (every axis passes through the origin).
#[derive(Clone, Debug, PartialEq)]
pub struct SubproblemInput {
    /// `ω` of subproblems 1 and 3, `ω₁` (the outer axis, applied last) of subproblem 2.
    pub axis1: [f64; 3],
    /// `ω₂` of subproblem 2 (the inner axis, applied first); unused otherwise.
    pub axis2: [f64; 3],
    /// The point `p` to rotate (m).
    pub p: [f64; 3],
    /// The point `q` to reach, or to keep at distance `δ` (m).
    pub q: [f64; 3],
    /// The distance `δ` of subproblem 3 (m); unused otherwise.
    pub delta: f64,
}

impl SubproblemInput {
    /// The hand-made case shown first for subproblem `number` (1, 2 or 3): one solution for 1, two
    /// for 2 and 3.
    pub fn default_for(number: u8) -> Self {
        match number {
            1 => Self {
                axis1: [0.0, 0.0, 1.0],
                axis2: [1.0, 0.0, 0.0],
                p: [1.0, 0.0, 0.5],
                q: [-0.6, 0.8, 0.5],
                delta: 1.0,
            },
            2 => Self {
                axis1: [0.0, 0.0, 1.0],
                axis2: [1.0, 0.0, 0.0],
                p: [0.0, 0.8, 0.6],
                q: [0.6, 0.0, 0.8],
                delta: 1.0,
            },
            _ => Self {
                axis1: [0.0, 0.0, 1.0],
                axis2: [1.0, 0.0, 0.0],
                p: [1.0, 0.0, 0.3],
                q: [0.0, 1.2, 0.8],
                delta: 1.2,
            },
        }
    }

    fn axis1_v(&self) -> Vector3<f64> {
        Vector3::from(self.axis1)
    }

    fn axis2_v(&self) -> Vector3<f64> {
        Vector3::from(self.axis2)
    }

    fn p_v(&self) -> Vector3<f64> {
        Vector3::from(self.p)
    }

    fn q_v(&self) -> Vector3<f64> {
        Vector3::from(self.q)
    }
}

/// The target pose `T_d` from a position (m) and roll, pitch, yaw (degrees):
/// `R = R_z(yaw) R_y(pitch) R_x(roll)`.
pub fn target_pose(position: &[f64; 3], rpy_deg: &[f64; 3]) -> Matrix4<f64> {
    let r = euler_to_matrix(
        EulerOrder::Zyx,
        [
            rpy_deg[2].to_radians(),
            rpy_deg[1].to_radians(),
            rpy_deg[0].to_radians(),
        ],
    );
    se3::from_parts(&r, &Vector3::from(*position))
}

/// The home camera of the subproblem views (the elbow view uses [`robot_view::home_camera`]).
pub fn subproblem_camera() -> OrbitCamera {
    OrbitCamera::new(
        Vec3::new(0.0, 0.0, 0.3),
        5.2,
        35_f32.to_radians(),
        24_f32.to_radians(),
    )
}

/// The home camera of the elbow view: it frames the arm and the construction of every step (the
/// points the solver uses for steps 3 and 4 are 1 m from the wrist centre).
pub fn elbow_camera() -> OrbitCamera {
    OrbitCamera::new(
        Vec3::new(0.1, 0.35, 0.5),
        4.0,
        35_f32.to_radians(),
        22_f32.to_radians(),
    )
}

/// The step (1 … 4) of the elbow solution that solves `joint` (1-based).
pub fn step_of_joint(joint: usize) -> usize {
    STEP_JOINTS
        .iter()
        .position(|js| js.contains(&joint))
        .map_or(1, |i| i + 1)
}

/// A joint list in words: "joint 3", "joints 1 and 2".
fn joints_text(joints: &[usize]) -> String {
    let list: Vec<String> = joints.iter().map(ToString::to_string).collect();
    if joints.len() == 1 {
        format!("joint {}", list.join(""))
    } else {
        format!("joints {}", list.join(" and "))
    }
}

/// Why a subproblem has no solution, in the lesson's words with rounded numbers.
pub fn reason_text(why: &Infeasible) -> String {
    let n = |x: f64| format::number(x, 3);
    match *why {
        Infeasible::HeightsDiffer { p, q } => format!(
            "p and q are at different heights along ω (ωᵀu = {}, ωᵀv = {}). A turn about the axis never \
             changes a point's height, so no θ takes p to q.",
            n(p),
            n(q)
        ),
        Infeasible::RadiiDiffer { p, q } => format!(
            "p and q are at different distances from the axis (‖u′‖ = {}, ‖v′‖ = {}): they lie on \
             different circles about it, and a turn keeps p on its own.",
            n(p),
            n(q)
        ),
        Infeasible::DistancesDiffer { p, q } => format!(
            "p and q are at different distances from r, where the axes meet (‖u‖ = {}, ‖v‖ = {}). \
             Turns about axes through r keep that distance.",
            n(p),
            n(q)
        ),
        Infeasible::CirclesApart { gamma_squared } => format!(
            "the circles do not meet: the circle of p about ω₂ and the circle of q about ω₁ have no \
             common point (γ² = {} < 0).",
            n(gamma_squared)
        ),
        Infeasible::DistanceOutOfRange { delta, min, max } => format!(
            "the circles do not meet: as p turns, its distance from q stays between {} and {}, and \
             δ = {} is outside that range.",
            n(min),
            n(max),
            n(delta)
        ),
    }
}

/// One exercise instance.
#[derive(Clone, Debug, PartialEq)]
pub enum PkExercise {
    /// Subproblem 1 about a coordinate axis through the origin with whole-number points: type `θ`.
    Angle {
        /// The unit axis `ω` (±x, ±y or ±z).
        axis: Vector3<f64>,
        /// The point to rotate.
        p: Vector3<f64>,
        /// Where it must go.
        q: Vector3<f64>,
    },
    /// Subproblem 3 about the z axis through the origin: how many solutions?
    Count {
        /// The point to rotate.
        p: Vector3<f64>,
        /// The point to keep at distance `δ`.
        q: Vector3<f64>,
        /// The distance.
        delta: f64,
    },
}

fn small_int(rng: &mut SplitMix64, lo: i64, hi: i64) -> f64 {
    f64::from(i32::try_from(rng.int(lo, hi)).unwrap_or(0))
}

/// `x` with every coordinate rounded to a whole number (removes the rounding of a quarter turn).
fn rounded(x: &Vector3<f64>) -> Vector3<f64> {
    x.map(f64::round)
}

impl PkExercise {
    /// The instance of `seed`.
    pub fn new(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        if rng.unit() < 0.6 {
            let k = usize::try_from(rng.int(0, 2)).unwrap_or(0);
            let sign = if rng.unit() < 0.3 { -1.0 } else { 1.0 };
            let axis = [Vector3::x(), Vector3::y(), Vector3::z()][k] * sign;
            let mut p = Vector3::new(
                small_int(&mut rng, -2, 2),
                small_int(&mut rng, -2, 2),
                small_int(&mut rng, -2, 2),
            );
            if p[(k + 1) % 3] == 0.0 && p[(k + 2) % 3] == 0.0 {
                p[(k + 1) % 3] = 1.0;
            }
            let turn = [90.0_f64, 180.0, -90.0][usize::try_from(rng.int(0, 2)).unwrap_or(0)];
            let q = rounded(&(rotation_about(&axis, turn.to_radians()) * p));
            Self::Angle { axis, p, q }
        } else {
            let (ai, bi) = (rng.int(1, 3), rng.int(1, 3));
            let to_f = |k: i64| f64::from(i32::try_from(k).unwrap_or(1));
            let (a, b) = (to_f(ai), to_f(bi));
            let h = small_int(&mut rng, -1, 1);
            let case = rng.int(0, 2);
            let lift = if case != 1 && rng.unit() < 0.5 {
                1.0
            } else {
                0.0
            };
            let turn_p = f64::from(i32::try_from(rng.int(0, 3)).unwrap_or(0)) * 90.0;
            let turn_q = f64::from(i32::try_from(rng.int(0, 3)).unwrap_or(0)) * 90.0;
            let p = rounded(
                &(rotation_about(&Vector3::z(), turn_p.to_radians()) * Vector3::new(a, 0.0, h)),
            );
            let q = rounded(
                &(rotation_about(&Vector3::z(), turn_q.to_radians())
                    * Vector3::new(0.0, b, h + lift)),
            );
            let delta = match case {
                0 => a + b + 1.0,
                1 if ai != bi && rng.unit() < 0.5 => (a - b).abs(),
                1 => a + b,
                _ => a.max(b) + 0.5,
            };
            Self::Count { p, q, delta }
        }
    }

    /// The name of the answer box.
    pub fn answer_name(&self) -> &'static str {
        match self {
            Self::Angle { .. } => "θ (degrees)",
            Self::Count { .. } => "number of solutions",
        }
    }

    /// The question, in words.
    pub fn prompt(&self) -> String {
        match self {
            Self::Angle { axis, p, q } => format!(
                "Subproblem 1 about the axis ω = {} through the origin: p = {}, q = {}. By which angle θ \
                 must p turn about ω to land on q? (Right-hand rule about ω; any angle modulo 360° is \
                 accepted.)",
                compact(axis.as_slice()),
                compact(p.as_slice()),
                compact(q.as_slice())
            ),
            Self::Count { p, q, delta } => format!(
                "Subproblem 3 about the z axis through the origin: p = {}, q = {}, δ = {}. How many angles \
                 θ in (−180°, 180°] put e^[ξ]θ p at distance δ from q?",
                compact(p.as_slice()),
                compact(q.as_slice()),
                format_number(*delta, 3)
            ),
        }
    }

    /// The answer computed by [`rbot_core::ik`]: `θ` in degrees (subproblem 1) or the number of
    /// solutions (subproblem 3); `None` if the solver has no single answer (never for a seeded
    /// instance).
    pub fn answer(&self) -> Option<f64> {
        match self {
            Self::Angle { axis, p, q } => {
                let sp = ik::subproblem1(axis, &Vector3::zeros(), p, q).ok()?;
                match sp.solutions {
                    Solutions::Finite(t) => t.first().map(|t| t.to_degrees()),
                    Solutions::NoSolution(_) | Solutions::Infinite(_) => None,
                }
            }
            Self::Count { p, q, delta } => {
                let sp = ik::subproblem3(&Vector3::z(), &Vector3::zeros(), p, q, *delta).ok()?;
                sp.solutions
                    .count()
                    .and_then(|c| u32::try_from(c).ok())
                    .map(f64::from)
            }
        }
    }

    /// Checks a typed answer.
    pub fn check(&self, input: &str) -> Feedback {
        let Some(typed) = parse_answer(input) else {
            return Feedback::Invalid(format!("“{}” is not a number.", input.trim()));
        };
        let Some(want) = self.answer() else {
            return Feedback::Invalid(
                "This instance has no single answer; draw another.".to_owned(),
            );
        };
        match self {
            Self::Angle { .. } => {
                let off = wrap_to_pi((typed - want).to_radians()).abs().to_degrees();
                if off <= ANSWER_TOLERANCE_DEG {
                    return Feedback::Correct(format!(
                        "θ = {} (θ = atan2(ωᵀ(u′ × v′), u′ᵀv′); adding 360° gives the same rotation).",
                        format::degrees(want.to_radians())
                    ));
                }
                let reversed = wrap_to_pi((typed + want).to_radians()).abs().to_degrees();
                let hint = if reversed <= ANSWER_TOLERANCE_DEG {
                    "That angle turns p the other way (it takes q back to p). Look down the axis from \
                     the tip of ω: a positive θ turns counter-clockwise."
                } else {
                    "Drop the ω component of p and q (their projections u′ and v′ onto the plane ⊥ ω) and \
                     find the turn from u′ to v′ about ω."
                };
                Feedback::Incorrect(hint.to_owned())
            }
            Self::Count { p, q, delta } => {
                if (typed - want).abs() < 1e-9 {
                    let detail = ik::subproblem3(&Vector3::z(), &Vector3::zeros(), p, q, *delta)
                        .map(|sp| {
                            let (a, b) = (sp.u_proj.norm(), sp.v_proj.norm());
                            format!(
                                " δ′² = δ² − (ωᵀ(p − q))² = {}, to compare with (‖u′‖ − ‖v′‖)² = {} and \
                                 (‖u′‖ + ‖v′‖)² = {}.",
                                format_number(sp.delta_proj_squared, 3),
                                format_number((a - b).powi(2), 3),
                                format_number((a + b).powi(2), 3)
                            )
                        })
                        .unwrap_or_default();
                    return Feedback::Correct(format!("{want} solution(s).{detail}"));
                }
                Feedback::Incorrect(
                    "p moves on a circle of radius ‖u′‖ about the axis; the points at distance δ from q \
                     cut that circle's plane in a circle of radius δ′ = √(δ² − (ωᵀ(p − q))²). Count where \
                     the two circles meet: compare δ′ with |‖u′‖ − ‖v′‖| and ‖u′‖ + ‖v′‖ (equal to \
                     either: they touch once)."
                        .to_owned(),
                )
            }
        }
    }
}

/// The lesson's state.
#[derive(Clone, Debug)]
pub struct PadenKahan {
    mode: Mode,
    inputs: [SubproblemInput; 3],
    target: [f64; 3],
    rpy_deg: [f64; 3],
    /// The step of the walk-through, 1 … [`STEPS`].
    step: usize,
    /// The solution followed, 0-based.
    branch: usize,
    robot: Robot,
    camera: Option<OrbitCamera>,
    seed: u64,
    exercise: ExerciseState,
}

impl Default for PadenKahan {
    fn default() -> Self {
        Self {
            mode: Mode::One,
            inputs: [1, 2, 3].map(SubproblemInput::default_for),
            target: DEFAULT_TARGET,
            rpy_deg: DEFAULT_RPY_DEG,
            step: 1,
            branch: 0,
            robot: presets::elbow(),
            camera: None,
            seed: DEFAULT_SEED,
            exercise: ExerciseState::default(),
        }
    }
}

/// Where the walk-through can go for a target: the solutions and, when there are none, the step
/// that fails and why.
struct Walk {
    ik: Result<ElbowIk, IkError>,
    /// The last step that can be shown.
    last_step: usize,
}

impl Walk {
    fn new(robot: &Robot, target: &Matrix4<f64>) -> Self {
        let ik = ik::elbow(robot, target);
        let last_step = match &ik {
            Ok(r) if r.solutions.is_empty() => r
                .failures
                .first()
                .and_then(|f| f.joints.first())
                .map_or(1, |&j| step_of_joint(j)),
            Ok(_) => STEPS,
            Err(_) => 1,
        };
        Self { ik, last_step }
    }

    fn solutions(&self) -> usize {
        self.ik.as_ref().map_or(0, |r| r.solutions.len())
    }
}

impl PadenKahan {
    /// What is shown.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The input of subproblem `number` (1, 2 or 3; other numbers are clamped to that range).
    pub fn input(&self, number: u8) -> &SubproblemInput {
        &self.inputs[usize::from(number.clamp(1, 3) - 1)]
    }

    /// Subproblem 1 for the current input, solved by [`rbot_core::ik::subproblem1`].
    ///
    /// # Errors
    /// The solver's [`IkError`] (a zero axis).
    pub fn subproblem1(&self) -> Result<Subproblem1, IkError> {
        let i = &self.inputs[0];
        ik::subproblem1(&i.axis1_v(), &Vector3::zeros(), &i.p_v(), &i.q_v())
    }

    /// Subproblem 2 for the current input, solved by [`rbot_core::ik::subproblem2`].
    ///
    /// # Errors
    /// The solver's [`IkError`] (a zero axis, parallel axes).
    pub fn subproblem2(&self) -> Result<Subproblem2, IkError> {
        let i = &self.inputs[1];
        ik::subproblem2(
            &i.axis1_v(),
            &i.axis2_v(),
            &Vector3::zeros(),
            &i.p_v(),
            &i.q_v(),
        )
    }

    /// Subproblem 3 for the current input, solved by [`rbot_core::ik::subproblem3`].
    ///
    /// # Errors
    /// The solver's [`IkError`] (a zero axis).
    pub fn subproblem3(&self) -> Result<Subproblem3, IkError> {
        let i = &self.inputs[2];
        ik::subproblem3(&i.axis1_v(), &Vector3::zeros(), &i.p_v(), &i.q_v(), i.delta)
    }

    /// The elbow manipulator's target pose `T_d`.
    pub fn target(&self) -> Matrix4<f64> {
        target_pose(&self.target, &self.rpy_deg)
    }

    /// The elbow manipulator (the preset [`rbot_core::robot::presets::elbow`]).
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// Every closed-form solution of the target, by [`rbot_core::ik::elbow`].
    ///
    /// # Errors
    /// The solver's [`IkError`].
    pub fn elbow_ik(&self) -> Result<ElbowIk, IkError> {
        ik::elbow(&self.robot, &self.target())
    }

    /// The step of the walk-through shown, 1 … [`STEPS`] (never beyond a failing step).
    pub fn step(&self) -> usize {
        self.step_within(&self.walk())
    }

    /// The solution followed, 0-based (0 when there is none).
    pub fn branch(&self) -> usize {
        self.branch_within(&self.walk())
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    fn walk(&self) -> Walk {
        Walk::new(&self.robot, &self.target())
    }

    fn step_within(&self, walk: &Walk) -> usize {
        self.step.clamp(1, walk.last_step)
    }

    fn branch_within(&self, walk: &Walk) -> usize {
        self.branch.min(walk.solutions().saturating_sub(1))
    }

    fn home_camera(&self) -> OrbitCamera {
        match self.mode {
            Mode::Elbow => elbow_camera(),
            Mode::One | Mode::Two | Mode::Three => subproblem_camera(),
        }
    }

    fn set_mode(&mut self, mode: Mode) {
        if mode != self.mode {
            self.mode = mode;
            self.camera = None;
        }
    }

    // -----------------------------------------------------------------------------------------
    // Panels
    // -----------------------------------------------------------------------------------------

    fn intro_ui(ui: &mut Ui) {
        ui.heading("Paden–Kahan subproblems");
        ui.label(
            "A closed-form inverse kinematics splits T(θ) = T_d into small geometric questions about \
             turning a point about one or two fixed axes. Paden and Kahan singled out three of them. Each \
             is answered with distances and projections only, because a rotation keeps distances to its \
             axis — and each has no solution, one, two, or infinitely many.",
        );
    }

    fn mode_picker_ui(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            for m in Mode::ALL {
                if ui.selectable_label(self.mode == m, m.name()).clicked() {
                    self.set_mode(m);
                }
            }
        });
    }

    fn axis_ui(ui: &mut Ui, name: &str, axis: &mut [f64; 3]) {
        vector_edit(ui, name, axis, AXIS_LIMIT, 0.01);
        ui.horizontal(|ui| {
            ui.label(RichText::new(format!("{name} along")).weak());
            for (k, label) in ["x", "y", "z"].iter().enumerate() {
                if ui
                    .button(format!("{name} {label}"))
                    .on_hover_text(format!("Point {name} along the {label} axis"))
                    .clicked()
                {
                    *axis = [0.0; 3];
                    axis[k] = 1.0;
                }
            }
            if ui
                .button(format!("{name} tilted"))
                .on_hover_text(format!("{name} = (1, 0, 1)/√2"))
                .clicked()
            {
                let h = (0.5_f64).sqrt();
                *axis = [round3(h), 0.0, round3(h)];
            }
        });
    }

    fn points_ui(ui: &mut Ui, input: &mut SubproblemInput) {
        vector_edit(ui, "p", &mut input.p, POINT_LIMIT, 0.01);
        vector_edit(ui, "q", &mut input.q, POINT_LIMIT, 0.01);
        ui.label(RichText::new("Or drag the orange p and the green q in the view.").weak());
    }

    fn subproblem_controls_ui(&mut self, ui: &mut Ui) {
        match self.mode {
            Mode::One => {
                ui.label(
                    "Subproblem 1: turn p about one axis until it lands on q. The turn keeps p's height \
                     along ω and its distance from the axis, so q must share both — p and q on one circle. \
                     Then θ is the angle from u′ to v′, the projections of u = p − r and v = q − r onto the \
                     plane ⊥ ω through r.",
                );
                Self::axis_ui(ui, "ω", &mut self.inputs[0].axis1);
                Self::points_ui(ui, &mut self.inputs[0]);
                if let Ok(sp) = self.subproblem1()
                    && ui
                        .button("Move q onto the circle of p")
                        .on_hover_text(
                            "Keep q's direction about the axis; take p's height and radius",
                        )
                        .clicked()
                    && sp.v_proj.norm() > 0.0
                {
                    let q = sp.circle_p.centre + sp.v_proj.normalize() * sp.circle_p.radius;
                    self.inputs[0].q = clamp_point(&q);
                }
            }
            Mode::Two => {
                ui.label(
                    "Subproblem 2: turn p first about ω₂, then about ω₁ (both axes through r), to reach q. \
                     Where the first turn ends, at c, p's circle about ω₂ meets q's circle about ω₁. \
                     Writing c − r = αω₁ + βω₂ + γ(ω₁ × ω₂), the heights give α and β, the length ‖u‖ \
                     gives γ² — then two subproblems 1 give θ₂ (p to c) and θ₁ (c to q).",
                );
                Self::axis_ui(ui, "ω₁", &mut self.inputs[1].axis1);
                Self::axis_ui(ui, "ω₂", &mut self.inputs[1].axis2);
                Self::points_ui(ui, &mut self.inputs[1]);
                let (p, q) = (self.inputs[1].p_v(), self.inputs[1].q_v());
                if ui
                    .button("Scale q to the length of p")
                    .on_hover_text("q keeps its direction from r; its distance becomes ‖p − r‖")
                    .clicked()
                    && q.norm() > 0.0
                {
                    self.inputs[1].q = clamp_point(&(q * (p.norm() / q.norm())));
                }
            }
            Mode::Three => {
                ui.label(
                    "Subproblem 3: turn p about the axis until it is at distance δ from q. p stays on its \
                     circle; the points at distance δ from q form a sphere, which cuts the circle's plane \
                     in a circle of radius δ′ = √(δ² − (ωᵀ(p − q))²). The two circles meet in 0, 1 or 2 \
                     points: θ = θ₀ ± φ.",
                );
                Self::axis_ui(ui, "ω", &mut self.inputs[2].axis1);
                Self::points_ui(ui, &mut self.inputs[2]);
                ui.add(
                    Slider::new(&mut self.inputs[2].delta, DELTA_RANGE)
                        .text("δ (m)")
                        .fixed_decimals(3),
                );
            }
            Mode::Elbow => {}
        }
    }

    fn subproblem_values_ui(&self, ui: &mut Ui) {
        match self.mode {
            Mode::One => match self.subproblem1() {
                Ok(sp) => {
                    equation_ui(ui, "e^[ξ]θ p = q, i.e. r + e^[ω]θ (p − r) = q");
                    equation_ui(ui, "θ = atan2(ωᵀ(u′ × v′), u′ᵀv′)");
                    sp1_values_ui(ui, "pk_sp1_values", &sp, "θ");
                    sp1_notice_ui(ui, &sp);
                }
                Err(e) => error_notice(ui, &e),
            },
            Mode::Two => match self.subproblem2() {
                Ok(sp) => {
                    equation_ui(ui, "e^[ξ₁]θ₁ e^[ξ₂]θ₂ p = q");
                    equation_ui(ui, "c = r + αω₁ + βω₂ ± γ(ω₁ × ω₂)");
                    sp2_values_ui(ui, "pk_sp2_values", &sp, ["θ₁", "θ₂"]);
                    sp2_notice_ui(ui, &sp);
                }
                Err(e) => error_notice(ui, &e),
            },
            Mode::Three => match self.subproblem3() {
                Ok(sp) => {
                    equation_ui(ui, "‖e^[ξ]θ p − q‖ = δ");
                    equation_ui(
                        ui,
                        "θ = θ₀ ± φ,  θ₀ = atan2(ωᵀ(u′ × v′), u′ᵀv′),  cos φ = (‖u′‖² + ‖v′‖² − δ′²)/(2‖u′‖‖v′‖)",
                    );
                    sp3_values_ui(ui, "pk_sp3_values", &sp, "θ");
                    sp3_notice_ui(ui, &sp);
                }
                Err(e) => error_notice(ui, &e),
            },
            Mode::Elbow => {}
        }
    }

    fn elbow_intro_ui(ui: &mut Ui) {
        ui.label(RichText::new("The elbow manipulator, solved step by step").strong());
        ui.label(
            "The elbow manipulator's first two axes meet at the shoulder c₀ and its last three at the \
             wrist centre c₅. A point on an axis does not move when that joint turns, and rigid motions \
             keep distances: with g = T_d M⁻¹ (so that e^[ξ₁]θ₁ ⋯ e^[ξ₆]θ₆ = g) that reduces the six \
             unknowns to four subproblems, solved in the order below. Each can have two solutions, so up \
             to 2 × 2 × 2 = 8 arms reach the same pose.",
        );
        ui.label(
            RichText::new(
                "About the notes' Example 3: they count the joints from 0 (ξ₀ … ξ₅, θ₀ … θ₅); here they \
                 are 1 … 6, so their ξ₂ is axis 3. Their list of axes {ξ₀, ξ₂, …, ξ₅} leaves out ξ₁ by a \
                 slip — all six axes are meant.",
            )
            .weak(),
        );
    }

    fn target_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Target pose T_d").strong());
        let mut changed = false;
        egui::Grid::new("pk_target")
            .num_columns(2)
            .spacing([8.0, 4.0])
            .show(ui, |ui| {
                for (k, name) in ["x", "y", "z"].iter().enumerate() {
                    changed |= ui
                        .add(
                            Slider::new(&mut self.target[k], -TARGET_LIMIT..=TARGET_LIMIT)
                                .text(format!("target {name} (m)"))
                                .fixed_decimals(3),
                        )
                        .changed();
                    ui.end_row();
                }
                for (k, name) in ["roll", "pitch", "yaw"].iter().enumerate() {
                    changed |= ui
                        .add(
                            Slider::new(&mut self.rpy_deg[k], -ANGLE_LIMIT_DEG..=ANGLE_LIMIT_DEG)
                                .text(*name)
                                .suffix("°")
                                .fixed_decimals(1),
                        )
                        .changed();
                    ui.end_row();
                }
            });
        ui.horizontal_wrapped(|ui| {
            if ui.button("A reachable target").clicked() {
                self.target = DEFAULT_TARGET;
                self.rpy_deg = DEFAULT_RPY_DEG;
                changed = true;
            }
            if ui
                .button("An unreachable target")
                .on_hover_text("The wrist centre would have to be 2 m from the shoulder")
                .clicked()
            {
                self.target = UNREACHABLE_TARGET;
                self.rpy_deg = [0.0; 3];
                changed = true;
            }
        });
        if changed {
            let walk = self.walk();
            self.step = self.step_within(&walk);
            self.branch = self.branch_within(&walk);
        }
    }

    fn elbow_ui(&mut self, ui: &mut Ui) {
        let walk = self.walk();
        let ik = match &walk.ik {
            Ok(ik) => ik,
            Err(e) => {
                error_notice(ui, e);
                return;
            }
        };
        egui::Grid::new("pk_elbow_setup")
            .num_columns(2)
            .show(ui, |ui| {
                value_row(
                    ui,
                    "g c₅",
                    &vector_text(ik.wrist_target.as_slice()),
                    "Where the wrist centre c₅ must go: g = T_d M⁻¹ applied to c₅.",
                );
                value_row(
                    ui,
                    "δ = ‖g c₅ − c₀‖",
                    &format::number(ik.delta, 4),
                    "The distance from the shoulder to the wrist centre that joint 3 must produce.",
                );
                let count = ik.solutions.len();
                value_row(
                    ui,
                    "solutions of the elbow",
                    &if count == 0 {
                        "none".to_owned()
                    } else {
                        count.to_string()
                    },
                    "How many joint vectors reach T_d (up to 8).",
                );
            });
        if !ik.solutions.is_empty() {
            self.branch_ui(ui, ik);
        }
    }

    fn walk_section_ui(&mut self, ui: &mut Ui) {
        let walk = self.walk();
        if let Ok(ik) = &walk.ik {
            self.walk_ui(ui, &walk, ik);
        }
    }

    fn branch_ui(&mut self, ui: &mut Ui, ik: &ElbowIk) {
        ui.label("Follow one solution (each is a choice of branch at steps 1, 2 and 3):");
        ui.horizontal_wrapped(|ui| {
            for k in 0..ik.solutions.len() {
                ui.selectable_value(&mut self.branch, k, format!("Solution {}", k + 1));
            }
        });
        let branch = self.branch.min(ik.solutions.len() - 1);
        let sol = &ik.solutions[branch];
        let degrees: Vec<String> = sol
            .theta
            .iter()
            .map(|t| format_number(t.to_degrees(), 1))
            .collect();
        egui::Grid::new("pk_branch_values")
            .num_columns(2)
            .show(ui, |ui| {
                value_row(
                    ui,
                    "θ of this solution (°)",
                    &format!("({})", degrees.join(", ")),
                    "θ₁ … θ₆ in degrees, each in (−180°, 180°].",
                );
                if !sol.free_joints.is_empty() {
                    value_row(
                        ui,
                        "free joints",
                        &format!("{:?} (set to 0)", sol.free_joints),
                        "At a singular target a whole family of angles works for these joints.",
                    );
                }
                value_row(
                    ui,
                    "within the joint limits",
                    if sol.within_limits { "yes" } else { "no" },
                    "Whether every θᵢ is inside the robot's limits (±180° here).",
                );
            });
    }

    fn walk_ui(&mut self, ui: &mut Ui, walk: &Walk, ik: &ElbowIk) {
        let step = self.step_within(walk);
        let index = step - 1;
        let joints = STEP_JOINTS[index];
        let number = [3, 2, 2, 1][index];
        ui.horizontal(|ui| {
            ui.label(
                RichText::new(format!(
                    "Step {step} of {STEPS}: subproblem {number} for {}",
                    joints_text(joints)
                ))
                .strong(),
            );
        });
        ui.horizontal(|ui| {
            if ui
                .add_enabled(step > 1, egui::Button::new("Back"))
                .clicked()
            {
                self.step = step - 1;
            }
            if ui
                .add_enabled(step < walk.last_step, egui::Button::new("Next"))
                .clicked()
            {
                self.step = step + 1;
            }
        });
        equation_ui(ui, STEP_EQUATIONS[index]);
        ui.label(step_explanation(step));
        if ik.solutions.is_empty() {
            Self::failed_step_ui(ui, ik, step);
            return;
        }
        let branch = self.branch.min(ik.solutions.len() - 1);
        let sol = &ik.solutions[branch];
        let Some(s) = sol.steps.get(index) else {
            return;
        };
        let names = step_joint_names(index);
        match &s.subproblem {
            SubproblemStep::One(sp) => sp1_values_ui(ui, "pk_step_values", sp, names[0]),
            SubproblemStep::Two(sp) => {
                sp2_values_ui(ui, "pk_step_values", sp, [names[0], names[1]]);
            }
            SubproblemStep::Three(sp) => sp3_values_ui(ui, "pk_step_values", sp, names[0]),
        }
        let count = match &s.subproblem {
            SubproblemStep::One(sp) => sp.solutions.count(),
            SubproblemStep::Two(sp) => sp.solutions.count(),
            SubproblemStep::Three(sp) => sp.solutions.count(),
        };
        let branch_text = match count {
            None => "one of infinitely many (the free angle is set to 0)".to_owned(),
            Some(1) => "the only solution of this subproblem".to_owned(),
            Some(n) => format!("branch {} of this subproblem's {n}", s.branch + 1),
        };
        egui::Grid::new("pk_step_branch")
            .num_columns(2)
            .show(ui, |ui| {
                value_row(
                    ui,
                    "branch taken",
                    &branch_text,
                    "Which of the subproblem's solutions this solution of the elbow follows.",
                );
                let fixed: Vec<String> = joints
                    .iter()
                    .map(|&j| {
                        format!(
                            "θ{} = {}",
                            robot_view::subscript_digits(j),
                            format::degrees(sol.theta[j - 1])
                        )
                    })
                    .collect();
                value_row(
                    ui,
                    "this step fixes",
                    &fixed.join(", "),
                    "The joint values this step found for the solution followed.",
                );
                if step == STEPS {
                    value_row(
                        ui,
                        "FK residual ‖T(θ) − T_d‖",
                        &format::residual(sol.residual),
                        "The forward kinematics of the six angles found, compared with the target \
                         (Frobenius norm): rounding only.",
                    );
                }
            });
        if step == STEPS {
            ui.label(
                RichText::new(
                    "All six angles are known: the solid arm reaches the target frame {d}. Pick another \
                     solution above to see a different arm reach the same pose.",
                )
                .weak(),
            );
        }
    }

    fn failed_step_ui(ui: &mut Ui, ik: &ElbowIk, step: usize) {
        let Some(f) = ik.failures.first() else {
            notice_ui(ui, Notice::Warning, "No branch produced a solution.");
            return;
        };
        if step_of_joint(f.joints.first().copied().unwrap_or(1)) == step {
            if f.subproblem == 3
                && let Ok(sp) = elbow_step1(ik)
            {
                sp3_values_ui(ui, "pk_step_values", &sp, "θ₃");
            }
            notice_ui(
                ui,
                Notice::Warning,
                &format!(
                    "Unreachable: subproblem {} for {} has no solution — {} The walk-through stops here; \
                     no joint values reach this target.",
                    f.subproblem,
                    joints_text(&f.joints),
                    reason_text(&f.reason)
                ),
            );
        } else {
            ui.label("This step still has solutions; press Next to reach the step that fails.");
        }
    }

    fn exercise_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("Exercise").strong());
            if ui
                .button("New exercise")
                .on_hover_text("Draw another instance (the seed is in the link)")
                .clicked()
            {
                self.seed = space::next_seed(self.seed);
                self.exercise = ExerciseState::default();
            }
        });
        let inst = PkExercise::new(self.seed);
        list_exercise_ui(
            ui,
            "1",
            &inst.prompt(),
            inst.answer_name(),
            &mut self.exercise,
            |input| inst.check(input),
        );
    }

    // -----------------------------------------------------------------------------------------
    // The 3D view
    // -----------------------------------------------------------------------------------------

    fn scene_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let mut scene = Scene3d::new();
        let (label, caption) = match self.mode {
            Mode::Elbow => self.elbow_scene(&mut scene, &palette),
            Mode::One | Mode::Two | Mode::Three => self.subproblem_scene(&mut scene, &palette),
        };
        let home = self.home_camera();
        let mut camera = self.camera.unwrap_or(home);
        let view = Viewport3d::new("pk_view", &mut camera, home)
            .size(size)
            .label(label)
            .show(ui, &scene);
        if view.camera_changed {
            self.camera = if camera == home { None } else { Some(camera) };
        }
        if let (Some(d), Some(k)) = (view.drag, self.mode.input_index()) {
            let delta = Vector3::new(
                f64::from(d.world_delta.x),
                f64::from(d.world_delta.y),
                f64::from(d.world_delta.z),
            );
            let input = &mut self.inputs[k];
            let target = if d.id == PICK_P {
                Some(&mut input.p)
            } else if d.id == PICK_Q {
                Some(&mut input.q)
            } else {
                None
            };
            if let Some(point) = target
                && delta.iter().all(|x| x.is_finite())
            {
                let moved = Vector3::from(*point) + delta;
                *point = clamp_point(&moved);
            }
        }
        ui.label(RichText::new(caption).weak());
    }

    fn subproblem_scene(&self, scene: &mut Scene3d, palette: &Palette) -> (String, &'static str) {
        scene.grid(2.0, 0.25, palette.grid, palette.grid_axis);
        scene.triad(
            rbot_scene::glam::Affine3A::IDENTITY,
            &TriadStyle {
                length: 0.4,
                name: "s".to_owned(),
                axis_labels: true,
                opacity: 0.8,
            },
        );
        let mut d = Draw::new(scene, Matrix4::identity(), 1.0);
        let (number, summary) = match self.mode {
            Mode::One => (
                1,
                self.subproblem1().ok().map(|sp| {
                    draw_sp1(&mut d, &sp, &Sp1Labels::subproblem(), true, true);
                    sp.solutions.count()
                }),
            ),
            Mode::Two => (
                2,
                self.subproblem2().ok().map(|sp| {
                    draw_sp2(&mut d, &sp, &Sp2Labels::subproblem(), None, true);
                    sp.solutions.count()
                }),
            ),
            Mode::Three | Mode::Elbow => (
                3,
                self.subproblem3().ok().map(|sp| {
                    draw_sp3(&mut d, &sp, &Sp3Labels::subproblem(), None, true);
                    sp.solutions.count()
                }),
            ),
        };
        let label = if let Some(count) = summary {
            format!("3D view: subproblem {number}, {}", solutions_summary(count))
        } else {
            draw_handles(&mut d, &self.inputs[number - 1]);
            format!("3D view: subproblem {number}, the axes are not valid")
        };
        (
            label,
            "Orange p and green q can be dragged. Coloured lines: the axes (through r = 0); circles: where \
             a point can go; pink: the solutions and the arcs turned through θ.",
        )
    }

    fn elbow_scene(&self, scene: &mut Scene3d, palette: &Palette) -> (String, &'static str) {
        robot_view::ground_and_base_frame(scene, palette, &self.robot);
        let reach = rbot_scene::convert::f(robot_view::reach(&self.robot));
        let target = self.target();
        scene.triad(
            space::pose(&target),
            &TriadStyle {
                length: 0.18 * reach,
                name: "d".to_owned(),
                axis_labels: false,
                opacity: 0.9,
            },
        );
        let walk = self.walk();
        let step = self.step_within(&walk);
        let caption = "Faint arm: the joints found so far (the others at 0). The construction of the step \
                       is drawn where it happens on the arm; pink: the branch followed. {d}: the target.";
        let Ok(ik) = &walk.ik else {
            return ("3D view: the elbow manipulator".to_owned(), caption);
        };
        let point_scale = 0.7;
        if ik.solutions.is_empty() {
            let known: Vec<(usize, f64)> = ik
                .failures
                .first()
                .map(|f| f.known.clone())
                .unwrap_or_default();
            let mut theta = self.robot.zero();
            for (j, t) in known {
                if (1..=6).contains(&j) {
                    theta[j - 1] = t;
                }
            }
            self.draw_arm(scene, &theta, true);
            if step == 1
                && let Ok(sp) = elbow_step1(ik)
            {
                let mut d = Draw::new(scene, Matrix4::identity(), point_scale);
                draw_sp3(&mut d, &sp, &Sp3Labels::elbow(), None, false);
                d.point(&ik.wrist_target, COLOR_Q, "g c₅");
                d.dashed(&ik.structure.c0, &ik.wrist_target, COLOR_DELTA);
            }
            return (
                format!("3D view: the elbow manipulator, unreachable target, step {step}"),
                caption,
            );
        }
        let branch = self.branch_within(&walk);
        let sol = &ik.solutions[branch];
        let index = step - 1;
        let mut theta = self.robot.zero();
        for &j in STEP_JOINTS.iter().take(step).flat_map(|js| js.iter()) {
            theta[j - 1] = sol.theta[j - 1];
        }
        self.draw_arm(scene, &theta, step < STEPS);
        let place = kinematics::chain_state(&self.robot, &theta)
            .ok()
            .map_or_else(Matrix4::identity, |s| match index {
                2 => s.partials[3],
                3 => s.partials[5],
                _ => Matrix4::identity(),
            });
        if let Some(s) = sol.steps.get(index) {
            let mut d = Draw::new(scene, place, point_scale);
            match &s.subproblem {
                SubproblemStep::Three(sp) => {
                    draw_sp3(&mut d, sp, &Sp3Labels::elbow(), Some(s.branch), false);
                    d.point(&ik.wrist_target, COLOR_Q, "g c₅");
                    d.dashed(&ik.structure.c0, &ik.wrist_target, COLOR_DELTA);
                }
                SubproblemStep::Two(sp) => {
                    let labels = if index == 1 {
                        Sp2Labels::shoulder()
                    } else {
                        Sp2Labels::wrist()
                    };
                    draw_sp2(&mut d, sp, &labels, Some(s.branch), false);
                }
                SubproblemStep::One(sp) => {
                    draw_sp1(&mut d, sp, &Sp1Labels::roll(), false, false);
                }
            }
        }
        (
            format!(
                "3D view: the elbow manipulator, solution {} of {}, step {step}",
                branch + 1,
                ik.solutions.len()
            ),
            caption,
        )
    }

    fn draw_arm(&self, scene: &mut Scene3d, theta: &DVector<f64>, ghost: bool) {
        let Ok(state) = kinematics::chain_state(&self.robot, theta) else {
            return;
        };
        let style = if ghost {
            RobotStyle {
                link: COLOR_GHOST,
                axes: false,
                tool_frame: false,
                ..RobotStyle::default()
            }
        } else {
            RobotStyle {
                axes: false,
                ..RobotStyle::default()
            }
        };
        robot_view::draw_robot(scene, &self.robot, &state, &style);
    }

    /// The side panel (wide layout, `narrow_scene = None`) or the whole column (narrow layout, the
    /// view `narrow_scene` points wide placed after the controls).
    fn side_ui(&mut self, ui: &mut Ui, narrow_scene: Option<f32>) {
        Self::intro_ui(ui);
        self.mode_picker_ui(ui);
        ui.separator();
        if self.mode == Mode::Elbow {
            Self::elbow_intro_ui(ui);
            self.target_ui(ui);
        } else {
            self.subproblem_controls_ui(ui);
        }
        if let Some(width) = narrow_scene {
            let size = EVec2::new(width, (0.85 * width).clamp(240.0, 440.0));
            self.scene_ui(ui, size);
        }
        ui.separator();
        if self.mode == Mode::Elbow {
            self.elbow_ui(ui);
            if narrow_scene.is_some() {
                ui.separator();
                self.walk_section_ui(ui);
            }
        } else {
            self.subproblem_values_ui(ui);
        }
        ui.separator();
        self.exercise_ui(ui);
    }
}

fn round3(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}

fn clamp_point(x: &Vector3<f64>) -> [f64; 3] {
    [0, 1, 2].map(|k| x[k].clamp(-POINT_LIMIT, POINT_LIMIT))
}

fn solutions_summary(count: Option<usize>) -> String {
    match count {
        None => "infinitely many solutions".to_owned(),
        Some(0) => "no solution".to_owned(),
        Some(1) => "one solution".to_owned(),
        Some(n) => format!("{n} solutions"),
    }
}

fn count_text(count: Option<usize>) -> String {
    match count {
        None => "infinitely many".to_owned(),
        Some(0) => "none".to_owned(),
        Some(n) => n.to_string(),
    }
}

fn equation_ui(ui: &mut Ui, text: &str) {
    ui.label(RichText::new(text).monospace());
}

fn error_notice(ui: &mut Ui, e: &IkError) {
    notice_ui(
        ui,
        Notice::Error,
        &format!("The subproblem cannot be posed: {e}."),
    );
}

fn step_joint_names(index: usize) -> [&'static str; 2] {
    match index {
        0 => ["θ₃", ""],
        1 => ["θ₁", "θ₂"],
        2 => ["θ₄", "θ₅"],
        _ => ["θ₆", ""],
    }
}

fn step_explanation(step: usize) -> &'static str {
    match step {
        1 => {
            "Joints 4, 5 and 6 turn about axes through c₅, so none of them moves c₅: only joints 1–3 carry it \
             to g c₅. Joints 1 and 2 turn about axes through c₀ and so keep distances from c₀. What is left \
             is a distance that joint 3 alone must produce — subproblem 3 about axis 3, with p = c₅, q = c₀ \
             and δ = ‖g c₅ − c₀‖ (drawn with joints 1 and 2 at 0)."
        }
        2 => {
            "With θ₃ known, the wrist centre sits at e^[ξ₃]θ₃ c₅; joints 1 and 2, whose axes meet at c₀, must \
             carry it to g c₅ — subproblem 2 with r = c₀."
        }
        3 => {
            "Joint 6 does not move a point p₆ on its own axis (the notes' (4.7.10) takes such a point on \
             their ξ₅, axis 6 here, other than c₅; here p₆ = c₅ + ω₆). Axes 4 and 5 meet at c₅, so \
             subproblem 2 gives θ₄ and θ₅. It is drawn moved by e^[ξ₁]θ₁ e^[ξ₂]θ₂ e^[ξ₃]θ₃, on the arm: \
             there its right-hand side is g p₆."
        }
        _ => {
            "Only joint 6 is left. A point p that is not on axis 6 must be turned onto where the target \
             puts it — subproblem 1 about axis 6 (drawn moved by the first five joints, where its target \
             is g p). This is what the notes mean before (4.7.11) by \"applying O₅ ≠ ξ₅\": a point not on \
             their ξ₅, axis 6 here (on the axis, subproblem 1 would have infinitely many solutions)."
        }
    }
}

/// Step 1 of the elbow solution (subproblem 3 for joint 3), recomputed from the solver's structure:
/// the same call [`rbot_core::ik::elbow`] makes, for drawing a step that has no solution.
fn elbow_step1(ik: &ElbowIk) -> Result<Subproblem3, IkError> {
    let s = &ik.structure;
    ik::subproblem3(&s.omegas[2], &s.points[2], &s.c5, &s.c0, ik.delta)
}

// ---------------------------------------------------------------------------------------------
// Values and notices of each subproblem
// ---------------------------------------------------------------------------------------------

fn scalar(x: f64) -> String {
    format::number(x, 4)
}

fn sp1_values_ui(ui: &mut Ui, id: &str, sp: &Subproblem1, name: &str) {
    egui::Grid::new(id).num_columns(2).show(ui, |ui| {
        value_row(
            ui,
            "ω (unit)",
            &vector_text(sp.omega.as_slice()),
            "The axis direction, normalised.",
        );
        value_row(
            ui,
            "ωᵀu, ωᵀv",
            &format!(
                "{}, {}",
                scalar(sp.omega.dot(&sp.u)),
                scalar(sp.omega.dot(&sp.v))
            ),
            "The heights of p and q along the axis (u = p − r, v = q − r): they must be equal.",
        );
        value_row(
            ui,
            "‖u′‖, ‖v′‖",
            &format!("{}, {}", scalar(sp.u_proj.norm()), scalar(sp.v_proj.norm())),
            "The distances of p and q from the axis: they must be equal too.",
        );
        value_row(
            ui,
            "solutions",
            &count_text(sp.solutions.count()),
            "How many angles θ in (−180°, 180°] solve the equation.",
        );
        scalar_solutions_rows(ui, &sp.solutions, name);
    });
}

fn scalar_solutions_rows(ui: &mut Ui, solutions: &Solutions<f64>, name: &str) {
    match solutions {
        Solutions::Finite(ts) => {
            for (k, t) in ts.iter().enumerate() {
                value_row(
                    ui,
                    &format!("{name} (solution {})", k + 1),
                    &format::degrees(*t),
                    "In degrees, wrapped to (−180°, 180°].",
                );
            }
        }
        Solutions::Infinite(_) => {
            value_row(
                ui,
                name,
                "any angle (0° is used)",
                "Every angle solves the equation.",
            );
        }
        Solutions::NoSolution(_) => {}
    }
}

fn sp1_notice_ui(ui: &mut Ui, sp: &Subproblem1) {
    match &sp.solutions {
        Solutions::NoSolution(why) => {
            notice_ui(
                ui,
                Notice::Warning,
                &format!("No solution: {}", reason_text(why)),
            );
        }
        Solutions::Infinite(_) => {
            notice_ui(
                ui,
                Notice::Info,
                "Infinitely many: p is on the axis (u′ = 0) and so is q, at the same point; every θ leaves p \
                 where it is.",
            );
        }
        Solutions::Finite(_) => {}
    }
}

fn sp2_values_ui(ui: &mut Ui, id: &str, sp: &Subproblem2, names: [&str; 2]) {
    egui::Grid::new(id).num_columns(2).show(ui, |ui| {
        value_row(
            ui,
            "ω₁ᵀω₂",
            &scalar(sp.omega1.dot(&sp.omega2)),
            "The cosine of the angle between the (normalised) axes.",
        );
        value_row(
            ui,
            "‖u‖, ‖v‖",
            &format!("{}, {}", scalar(sp.u.norm()), scalar(sp.v.norm())),
            "The distances of p and q from r, where the axes meet: they must be equal.",
        );
        value_row(
            ui,
            "α, β",
            &format!("{}, {}", scalar(sp.alpha), scalar(sp.beta)),
            "α = ((ω₁ᵀω₂) ω₂ᵀu − ω₁ᵀv)/((ω₁ᵀω₂)² − 1), β = ((ω₁ᵀω₂) ω₁ᵀv − ω₂ᵀu)/((ω₁ᵀω₂)² − 1).",
        );
        value_row(
            ui,
            "γ²",
            &scalar(sp.gamma_squared),
            "γ² = (‖u‖² − α² − β² − 2αβ ω₁ᵀω₂)/‖ω₁ × ω₂‖²: negative when the circles do not meet, zero when \
             they touch.",
        );
        value_row(
            ui,
            "solutions",
            &count_text(sp.solutions.count()),
            "How many pairs of angles solve the equation.",
        );
        let pair = |t: &[f64; 2]| {
            format!(
                "{} = {}, {} = {}",
                names[0],
                format::degrees(t[0]),
                names[1],
                format::degrees(t[1])
            )
        };
        match &sp.solutions {
            Solutions::Finite(ts) => {
                for (k, t) in ts.iter().enumerate() {
                    value_row(
                        ui,
                        &format!("solution {}", k + 1),
                        &pair(t),
                        "In degrees, wrapped to (−180°, 180°]; the intermediate point c of the same number.",
                    );
                }
            }
            Solutions::Infinite(t) => {
                value_row(
                    ui,
                    "one of them",
                    &pair(t),
                    "A continuum of solutions; the free angle is set to 0.",
                );
            }
            Solutions::NoSolution(_) => {}
        }
    });
}

fn sp2_notice_ui(ui: &mut Ui, sp: &Subproblem2) {
    match &sp.solutions {
        Solutions::NoSolution(why) => {
            notice_ui(
                ui,
                Notice::Warning,
                &format!("No solution: {}", reason_text(why)),
            );
        }
        Solutions::Infinite(_) => {
            notice_ui(
                ui,
                Notice::Info,
                "Infinitely many: p is on ω₂ (so θ₂ does nothing) or q is on ω₁ (so θ₁ does nothing); the \
                 free angle is shown at 0.",
            );
        }
        Solutions::Finite(ts) if ts.len() == 1 => {
            notice_ui(
                ui,
                Notice::Info,
                "One solution: the two circles touch (γ² = 0), so both intermediate points coincide.",
            );
        }
        Solutions::Finite(_) => {}
    }
}

fn sp3_values_ui(ui: &mut Ui, id: &str, sp: &Subproblem3, name: &str) {
    egui::Grid::new(id).num_columns(2).show(ui, |ui| {
        value_row(
            ui,
            "‖u′‖, ‖v′‖",
            &format!("{}, {}", scalar(sp.u_proj.norm()), scalar(sp.v_proj.norm())),
            "The distances of p and q from the axis.",
        );
        value_row(
            ui,
            "ωᵀ(p − q)",
            &scalar(sp.omega.dot(&(sp.p - sp.q))),
            "The height difference along the axis, which no turn changes.",
        );
        value_row(
            ui,
            "δ, δ′²",
            &format!("{}, {}", scalar(sp.delta), scalar(sp.delta_proj_squared)),
            "δ′² = δ² − (ωᵀ(p − q))²: the squared distance left in the plane of p's circle.",
        );
        value_row(
            ui,
            "θ₀",
            &format::degrees(sp.theta0),
            "θ₀ = atan2(ωᵀ(u′ × v′), u′ᵀv′): the turn that points u′ at v′.",
        );
        value_row(
            ui,
            "φ",
            &sp.phi.map_or_else(|| "—".to_owned(), format::degrees),
            "φ = acos((‖u′‖² + ‖v′‖² − δ′²)/(2‖u′‖‖v′‖)) (law of cosines), when it exists.",
        );
        value_row(
            ui,
            "solutions",
            &count_text(sp.solutions.count()),
            "How many angles θ in (−180°, 180°] solve the equation.",
        );
        scalar_solutions_rows(ui, &sp.solutions, name);
    });
}

fn sp3_notice_ui(ui: &mut Ui, sp: &Subproblem3) {
    match &sp.solutions {
        Solutions::NoSolution(why) => {
            notice_ui(
                ui,
                Notice::Warning,
                &format!("No solution: {}", reason_text(why)),
            );
        }
        Solutions::Infinite(_) => {
            notice_ui(
                ui,
                Notice::Info,
                "Infinitely many: p or q is on the axis, so the distance does not depend on θ — and it \
                 equals δ.",
            );
        }
        Solutions::Finite(ts) if ts.len() == 1 => {
            notice_ui(
                ui,
                Notice::Info,
                "One solution: the circles touch (φ = 0° or 180°).",
            );
        }
        Solutions::Finite(_) => {}
    }
}

// ---------------------------------------------------------------------------------------------
// Drawing the constructions
// ---------------------------------------------------------------------------------------------

/// Draws construction geometry moved by `place` (a rigid motion), with points of size `scale`.
struct Draw<'a> {
    scene: &'a mut Scene3d,
    place: Matrix4<f64>,
    scale: f64,
}

impl<'a> Draw<'a> {
    fn new(scene: &'a mut Scene3d, place: Matrix4<f64>, scale: f64) -> Self {
        Self {
            scene,
            place,
            scale,
        }
    }

    fn at(&self, x: &Vector3<f64>) -> Vec3 {
        v3(&se3::transform_point(&self.place, x))
    }

    fn radius(&self) -> f32 {
        rbot_scene::convert::f(0.05 * self.scale)
    }

    fn lift(&self) -> Vec3 {
        Vec3::Z * rbot_scene::convert::f(0.14 * self.scale)
    }

    fn point(&mut self, x: &Vector3<f64>, color: Color32, label: &str) {
        let at = self.at(x);
        self.scene.sphere(at, self.radius(), color);
        if !label.is_empty() {
            self.scene.label(at + self.lift(), label, color);
        }
    }

    fn handle(&mut self, id: PickId, x: &Vector3<f64>, color: Color32, label: &str) {
        let at = self.at(x);
        self.scene.handle(id, at, self.radius() * 1.5, color);
        self.scene.label(at + self.lift() * 1.2, label, color);
    }

    fn axis(&mut self, point: &Vector3<f64>, dir: &Vector3<f64>, color: Color32, label: &str) {
        let half = 1.6 * self.scale;
        let (a, b) = (point - dir * half, point + dir * half);
        self.scene.line(self.at(&a), self.at(&b), color, 2.0);
        let tip = point + dir * (half * 0.92);
        self.scene.cone(
            self.at(&(tip - dir * (0.12 * self.scale))),
            self.at(&tip),
            self.radius() * 0.8,
            color,
        );
        self.scene
            .label(self.at(&(point + dir * (half * 1.05))), label, color);
    }

    fn line(&mut self, a: &Vector3<f64>, b: &Vector3<f64>, color: Color32, width: f32) {
        self.scene.line(self.at(a), self.at(b), color, width);
    }

    fn dashed(&mut self, a: &Vector3<f64>, b: &Vector3<f64>, color: Color32) {
        let dash = rbot_scene::convert::f(0.05 * self.scale);
        self.scene
            .dashed_line(self.at(a), self.at(b), color, 1.5, dash);
    }

    fn arrow(&mut self, a: &Vector3<f64>, b: &Vector3<f64>, color: Color32, label: &str) {
        let r = self.radius() * 0.3;
        self.scene.arrow(self.at(a), self.at(b), r, color);
        if !label.is_empty() {
            self.scene
                .label(self.at(&((a + b) * 0.5)) + self.lift() * 0.6, label, color);
        }
    }

    fn circle(&mut self, c: &Circle, color: Color32, width: f32) {
        if !(c.radius.is_finite() && c.radius > 0.0) {
            return;
        }
        let (a, b) = plane_basis(&c.normal);
        let points: Vec<Vec3> = (0..=CIRCLE_SEGMENTS)
            .map(|k| {
                let t = TAU * f64::from(k) / f64::from(CIRCLE_SEGMENTS);
                self.at(&(c.centre + (a * t.cos() + b * t.sin()) * c.radius))
            })
            .collect();
        self.scene.polyline(&points, color, width);
    }

    /// The arc that `x` sweeps turning by `theta` about the axis through `r` along `omega`, labelled
    /// at its middle.
    fn arc(
        &mut self,
        omega: &Vector3<f64>,
        r: &Vector3<f64>,
        x: &Vector3<f64>,
        theta: f64,
        label: &str,
    ) {
        let along = |t: f64| r + rotation_about(omega, t) * (x - r);
        let points: Vec<Vec3> = (0..=ARC_SEGMENTS)
            .map(|k| self.at(&along(theta * f64::from(k) / f64::from(ARC_SEGMENTS))))
            .collect();
        self.scene.polyline(&points, COLOR_SOLUTION, 3.0);
        if !label.is_empty() {
            let mid = self.at(&along(theta / 2.0));
            self.scene
                .label(mid + self.lift() * 0.7, label, COLOR_SOLUTION);
        }
    }

    /// A faint square in the plane through `r` normal to `normal`.
    fn plane(&mut self, r: &Vector3<f64>, normal: &Vector3<f64>) {
        let (a, b) = plane_basis(normal);
        let h = 1.5 * self.scale;
        let corners = [
            (1.0, 1.0),
            (-1.0, 1.0),
            (-1.0, -1.0),
            (1.0, -1.0),
            (1.0, 1.0),
        ];
        let points: Vec<Vec3> = corners
            .iter()
            .map(|(s, t)| self.at(&(r + (a * *s + b * *t) * h)))
            .collect();
        self.scene
            .polyline(&points, Color32::from_rgb(110, 110, 80), 1.0);
    }
}

/// Two unit vectors spanning the plane normal to the unit vector `n`.
fn plane_basis(n: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let e = if n.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let a = (e - n * n.dot(&e)).normalize();
    (a, n.cross(&a))
}

/// The plane through `r` normal to `omega`, the projections `u′`, `v′` drawn from `r`, and dashed
/// lines from `p` and `q` down to them (along `omega`).
fn draw_projections(
    d: &mut Draw<'_>,
    r: &Vector3<f64>,
    omega: &Vector3<f64>,
    [p, q]: [&Vector3<f64>; 2],
    [u_proj, v_proj]: [&Vector3<f64>; 2],
) {
    d.plane(r, omega);
    d.arrow(r, &(r + u_proj), COLOR_PROJECTION, "u′");
    d.arrow(r, &(r + v_proj), COLOR_PROJECTION, "v′");
    d.dashed(p, &(r + u_proj), COLOR_PROJECTION);
    d.dashed(q, &(r + v_proj), COLOR_PROJECTION);
}

fn draw_handles(d: &mut Draw<'_>, input: &SubproblemInput) {
    d.handle(PICK_P, &input.p_v(), COLOR_P, "p");
    d.handle(PICK_Q, &input.q_v(), COLOR_Q, "q");
}

struct Sp1Labels {
    p: &'static str,
    q: &'static str,
    axis: &'static str,
    angle: &'static str,
}

impl Sp1Labels {
    fn subproblem() -> Self {
        Self {
            p: "p",
            q: "q",
            axis: "ω",
            angle: "θ",
        }
    }

    fn roll() -> Self {
        Self {
            p: "p",
            q: "g p",
            axis: "ξ₆",
            angle: "θ₆",
        }
    }
}

fn draw_sp1(d: &mut Draw<'_>, sp: &Subproblem1, labels: &Sp1Labels, handles: bool, plane: bool) {
    let r = sp.point;
    d.axis(&r, &sp.omega, COLOR_AXIS1, labels.axis);
    if plane {
        draw_projections(d, &r, &sp.omega, [&sp.p, &sp.q], [&sp.u_proj, &sp.v_proj]);
    }
    d.circle(&sp.circle_p, COLOR_P, 2.0);
    let same = (sp.circle_p.centre - sp.circle_q.centre).norm()
        + (sp.circle_p.radius - sp.circle_q.radius).abs()
        <= 1e-9 * sp.u.norm().max(1.0);
    if !same {
        // q's own circle about the axis; the two coincide exactly when there is a solution.
        d.circle(&sp.circle_q, COLOR_Q, 1.5);
    }
    d.dashed(&sp.circle_p.centre, &sp.p, COLOR_P);
    d.dashed(&sp.circle_q.centre, &sp.q, COLOR_Q);
    if let Solutions::Finite(ts) = &sp.solutions
        && let Some(&t) = ts.first()
    {
        // The arc ends at e^[ξ]θ p, which is q.
        d.arc(&sp.omega, &r, &sp.p, t, labels.angle);
    }
    if handles {
        d.handle(PICK_P, &sp.p, COLOR_P, labels.p);
        d.handle(PICK_Q, &sp.q, COLOR_Q, labels.q);
    } else {
        d.point(&sp.p, COLOR_P, labels.p);
        d.point(&sp.q, COLOR_Q, labels.q);
    }
}

struct Sp2Labels {
    p: &'static str,
    q: &'static str,
    r: &'static str,
    axes: [&'static str; 2],
    c: [&'static str; 2],
    angles: [&'static str; 2],
}

impl Sp2Labels {
    fn subproblem() -> Self {
        Self {
            p: "p",
            q: "q",
            r: "r",
            axes: ["ω₁", "ω₂"],
            c: ["c₁", "c₂"],
            angles: ["θ₁", "θ₂"],
        }
    }

    fn shoulder() -> Self {
        Self {
            p: "e^[ξ₃]θ₃ c₅",
            q: "g c₅",
            r: "c₀",
            axes: ["ξ₁", "ξ₂"],
            c: ["c₁", "c₂"],
            angles: ["θ₁", "θ₂"],
        }
    }

    fn wrist() -> Self {
        Self {
            p: "p₆",
            q: "g p₆",
            r: "c₅",
            axes: ["ξ₄", "ξ₅"],
            c: ["c₁", "c₂"],
            angles: ["θ₄", "θ₅"],
        }
    }
}

fn draw_sp2(
    d: &mut Draw<'_>,
    sp: &Subproblem2,
    labels: &Sp2Labels,
    chosen: Option<usize>,
    handles: bool,
) {
    let r = sp.point;
    d.axis(&r, &sp.omega1, COLOR_AXIS1, labels.axes[0]);
    d.axis(&r, &sp.omega2, COLOR_AXIS2, labels.axes[1]);
    d.point(&r, Color32::from_gray(220), labels.r);
    d.circle(&sp.circle_p, COLOR_AXIS2, 2.0);
    d.circle(&sp.circle_q, COLOR_AXIS1, 2.0);
    d.dashed(&sp.circle_p.centre, &sp.p, COLOR_AXIS2);
    d.dashed(&sp.circle_q.centre, &sp.q, COLOR_AXIS1);
    let pairs = sp.solutions.values();
    for (k, c) in sp.intersections.iter().enumerate() {
        let picked = chosen.is_none_or(|b| b == k);
        let color = if picked { COLOR_SOLUTION } else { COLOR_OTHER };
        d.dashed(&r, c, color);
        d.point(c, color, labels.c.get(k).copied().unwrap_or(""));
        if picked && let Some([t1, t2]) = pairs.get(k) {
            let named = chosen.unwrap_or(0) == k;
            let name = |i: usize| if named { labels.angles[i] } else { "" };
            d.arc(&sp.omega2, &r, &sp.p, *t2, name(1));
            d.arc(&sp.omega1, &r, c, *t1, name(0));
        }
    }
    if handles {
        d.handle(PICK_P, &sp.p, COLOR_P, labels.p);
        d.handle(PICK_Q, &sp.q, COLOR_Q, labels.q);
    } else {
        d.point(&sp.p, COLOR_P, labels.p);
        d.point(&sp.q, COLOR_Q, labels.q);
    }
}

struct Sp3Labels {
    p: &'static str,
    q: &'static str,
    axis: &'static str,
    solution: [&'static str; 2],
    angles: [&'static str; 2],
}

impl Sp3Labels {
    fn subproblem() -> Self {
        Self {
            p: "p",
            q: "q",
            axis: "ω",
            solution: ["e^[ξ]θ₁ p", "e^[ξ]θ₂ p"],
            angles: ["θ₁", "θ₂"],
        }
    }

    fn elbow() -> Self {
        Self {
            p: "c₅",
            q: "c₀",
            axis: "ξ₃",
            solution: ["", ""],
            angles: ["θ₃", "θ₃"],
        }
    }
}

fn draw_sp3(
    d: &mut Draw<'_>,
    sp: &Subproblem3,
    labels: &Sp3Labels,
    chosen: Option<usize>,
    handles: bool,
) {
    let r = sp.point;
    d.axis(&r, &sp.omega, COLOR_AXIS1, labels.axis);
    if handles {
        draw_projections(d, &r, &sp.omega, [&sp.p, &sp.q], [&sp.u_proj, &sp.v_proj]);
    }
    d.circle(&sp.circle_p, COLOR_P, 2.0);
    d.dashed(&sp.circle_p.centre, &sp.p, COLOR_P);
    if sp.delta_proj_squared >= 0.0 {
        d.circle(
            &Circle {
                centre: sp.q_proj,
                normal: sp.omega,
                radius: sp.delta_proj_squared.sqrt(),
            },
            COLOR_DELTA,
            1.5,
        );
    }
    d.line(&sp.q, &sp.q_proj, COLOR_DELTA, 1.0);
    if handles && sp.delta <= 1.6 {
        // The sphere of points at distance δ from q (left out when it would fill the view).
        let fill = Color32::from_rgba_unmultiplied(80, 210, 220, 28);
        let at = d.at(&sp.q);
        d.scene
            .sphere(at, rbot_scene::convert::f(sp.delta * d.scale), fill);
    }
    let values = sp.solutions.values();
    for (k, x) in sp.points.iter().enumerate() {
        let picked = chosen.is_none_or(|b| b == k);
        let color = if picked { COLOR_SOLUTION } else { COLOR_OTHER };
        d.dashed(&sp.q, x, COLOR_DELTA);
        d.point(x, color, labels.solution.get(k).copied().unwrap_or(""));
        if picked && let Some(t) = values.get(k) {
            d.arc(
                &sp.omega,
                &r,
                &sp.p,
                *t,
                labels.angles.get(k).copied().unwrap_or(""),
            );
        }
    }
    if handles {
        d.handle(PICK_P, &sp.p, COLOR_P, labels.p);
        d.handle(PICK_Q, &sp.q, COLOR_Q, labels.q);
    } else {
        d.point(&sp.p, COLOR_P, labels.p);
        d.point(&sp.q, COLOR_Q, labels.q);
    }
}

// ---------------------------------------------------------------------------------------------
// URL state
// ---------------------------------------------------------------------------------------------

fn vec_param(v: &[f64; 3]) -> String {
    format_list(v.iter().copied(), 3)
}

fn parse_vec3(value: &str, limit: f64, what: &str) -> Result<[f64; 3], String> {
    let v = crate::url_state::parse_list(value, 3, -limit..=limit)
        .map_err(|e| format!("{what}: {e}"))?;
    Ok([v[0], v[1], v[2]])
}

/// Reads a key that belongs only to some modes: applied when `applies`, else reported.
fn read_for_mode<T>(
    query: &Query,
    key: &str,
    applies: bool,
    belongs: &str,
    issues: &mut Vec<ParamIssue>,
    parse: impl FnOnce(&str) -> Result<T, String>,
) -> Option<T> {
    if applies {
        read_param(query, key, issues, parse)
    } else {
        if let Some(v) = query.get(key) {
            issues.push(ParamIssue::new(
                key,
                v,
                format!("{key}= belongs to {belongs}; it is not used by the sub= shown"),
            ));
        }
        None
    }
}

impl PadenKahan {
    /// Reads `p`, `q`, `w`, `w1`, `w2` and `delta` for the subproblem shown (reported otherwise).
    fn read_subproblem_params(&mut self, query: &Query, issues: &mut Vec<ParamIssue>) {
        let index = self.mode.input_index();
        let sub = index.is_some();
        let subs = "the subproblems (sub=1, 2 or 3)";
        let point = |what: &'static str| move |v: &str| parse_vec3(v, POINT_LIMIT, what);
        let axis = |what: &'static str| move |v: &str| parse_vec3(v, AXIS_LIMIT, what);
        let k = index.unwrap_or(0);
        if let Some(p) = read_for_mode(query, "p", sub, subs, issues, point("point p (m)")) {
            self.inputs[k].p = p;
        }
        if let Some(q) = read_for_mode(query, "q", sub, subs, issues, point("point q (m)")) {
            self.inputs[k].q = q;
        }
        let one_axis = matches!(self.mode, Mode::One | Mode::Three);
        let two = self.mode == Mode::Two;
        if let Some(w) = read_for_mode(
            query,
            "w",
            one_axis,
            "subproblems 1 and 3 (subproblem 2 uses w1 and w2)",
            issues,
            axis("axis direction ω"),
        ) {
            self.inputs[k].axis1 = w;
        }
        if let Some(w) = read_for_mode(
            query,
            "w1",
            two,
            "subproblem 2 (sub=2)",
            issues,
            axis("first axis ω₁"),
        ) {
            self.inputs[1].axis1 = w;
        }
        if let Some(w) = read_for_mode(
            query,
            "w2",
            two,
            "subproblem 2 (sub=2)",
            issues,
            axis("second axis ω₂"),
        ) {
            self.inputs[1].axis2 = w;
        }
        if let Some(x) = read_for_mode(
            query,
            "delta",
            self.mode == Mode::Three,
            "subproblem 3 (sub=3)",
            issues,
            |v| {
                crate::url_state::parse_number(v, DELTA_RANGE)
                    .map_err(|e| format!("distance δ (m): {e}"))
            },
        ) {
            self.inputs[2].delta = x;
        }
    }

    /// Reads `target`, `rpy`, `step` and `branch` for the elbow section (reported otherwise).
    fn read_elbow_params(&mut self, query: &Query, issues: &mut Vec<ParamIssue>) {
        let elbow = self.mode == Mode::Elbow;
        let elbow_only = "the elbow manipulator (sub=elbow)";
        if let Some(t) = read_for_mode(query, "target", elbow, elbow_only, issues, |v| {
            parse_vec3(v, TARGET_LIMIT, "target position (m)")
        }) {
            self.target = t;
        }
        if let Some(t) = read_for_mode(query, "rpy", elbow, elbow_only, issues, |v| {
            parse_vec3(v, ANGLE_LIMIT_DEG, "roll, pitch, yaw (degrees)")
        }) {
            self.rpy_deg = t;
        }
        let walk = self.walk();
        if let Some(s) = read_for_mode(query, "step", elbow, elbow_only, issues, |v| {
            let last = walk.last_step;
            match v.trim().parse::<usize>() {
                Ok(s) if (1..=last).contains(&s) => Ok(s),
                _ if last < STEPS => Err(format!(
                    "the step must be 1 to {last}: this target is unreachable and the walk-through stops \
                     at step {last}"
                )),
                _ => Err(format!("the step must be 1 to {STEPS}")),
            }
        }) {
            self.step = s;
        }
        if let Some(b) = read_for_mode(query, "branch", elbow, elbow_only, issues, |v| {
            let n = walk.solutions();
            match v.trim().parse::<usize>() {
                Ok(b) if (1..=n.max(1)).contains(&b) => Ok(b - 1),
                _ if n == 0 => {
                    Err("this target has no solution; only branch=1 is possible".to_owned())
                }
                _ => Err(format!(
                    "the solution must be 1 to {n} (this target has {n} solutions)"
                )),
            }
        }) {
            self.branch = b;
        }
    }
}

impl Lesson for PadenKahan {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Paden–Kahan subproblems"
    }

    fn chapter(&self) -> Chapter {
        Chapter::ManipulatorKinematics
    }

    fn summary(&self) -> &'static str {
        "Rotate a point about one axis, about two, or to a given distance: drag p and q in 3D, see the \
         circles meet (or not), then solve the elbow manipulator with these three pieces, step by step."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "pk",
            &SidePanel::within(480.0, 360.0..=620.0),
            |l, ui| l.side_ui(ui, None),
            |l, ui, ()| {
                let avail = ui.available_size();
                if l.mode == Mode::Elbow {
                    // The walk-through under the view, so that a step and its drawing are seen together.
                    l.scene_ui(ui, EVec2::new(avail.x, (avail.y * 0.56).max(260.0)));
                    ui.separator();
                    egui::ScrollArea::vertical()
                        .id_salt("pk_walk_scroll")
                        .show(ui, |ui| l.walk_section_ui(ui));
                } else {
                    l.scene_ui(ui, avail - EVec2::new(0.0, 44.0));
                }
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
            "sub",
            "p",
            "q",
            "w",
            "w1",
            "w2",
            "delta",
            "target",
            "rpy",
            "step",
            "branch",
            SEED_KEY,
            space::CAMERA_KEY,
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
        push(
            "sub",
            self.mode.param().to_owned(),
            d.mode.param().to_owned(),
        );
        if let Some(k) = self.mode.input_index() {
            let (now, def) = (&self.inputs[k], &d.inputs[k]);
            push("p", vec_param(&now.p), vec_param(&def.p));
            push("q", vec_param(&now.q), vec_param(&def.q));
            if self.mode == Mode::Two {
                push("w1", vec_param(&now.axis1), vec_param(&def.axis1));
                push("w2", vec_param(&now.axis2), vec_param(&def.axis2));
            } else {
                push("w", vec_param(&now.axis1), vec_param(&def.axis1));
            }
            if self.mode == Mode::Three {
                push(
                    "delta",
                    format_number(now.delta, 3),
                    format_number(def.delta, 3),
                );
            }
        } else {
            push("target", vec_param(&self.target), vec_param(&d.target));
            push("rpy", vec_param(&self.rpy_deg), vec_param(&d.rpy_deg));
            // The walk is computed for the target as written (rounded), which is what a link reads.
            let mut written = self.clone();
            written.target = self.target.map(round3);
            written.rpy_deg = self.rpy_deg.map(round3);
            let walk = written.walk();
            push(
                "step",
                written.step_within(&walk).to_string(),
                "1".to_owned(),
            );
            push(
                "branch",
                (written.branch_within(&walk) + 1).to_string(),
                "1".to_owned(),
            );
        }
        push(SEED_KEY, self.seed.to_string(), d.seed.to_string());
        if let Some(c) = &self.camera {
            space::push_camera(&mut out, c, &self.home_camera());
        }
        out
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(m) = read_param(query, "sub", &mut issues, |v| {
            Mode::from_param(v).ok_or_else(|| "must be 1, 2, 3 or elbow".to_owned())
        }) {
            self.mode = m;
        }
        self.read_subproblem_params(query, &mut issues);
        self.read_elbow_params(query, &mut issues);
        space::read_seed(query, &mut self.seed, &mut issues);
        let home = self.home_camera();
        self.camera = space::read_moved_camera(query, &home, &mut issues);
        issues
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;

    #[test]
    fn step_equations_are_the_solvers() {
        let lesson = PadenKahan::default();
        let ik = lesson
            .elbow_ik()
            .expect("the elbow preset is an elbow manipulator");
        assert_eq!(ik.solutions.len(), 8, "the default target has 8 solutions");
        for sol in &ik.solutions {
            for (k, step) in sol.steps.iter().enumerate() {
                assert_eq!(step.equation, STEP_EQUATIONS[k]);
                assert_eq!(step.joints, STEP_JOINTS[k]);
            }
            assert!(sol.residual < 1e-9, "{}", sol.residual);
        }
    }

    #[test]
    fn the_unreachable_example_fails_at_step_1() {
        let t = target_pose(&UNREACHABLE_TARGET, &[0.0; 3]);
        let ik = ik::elbow(&presets::elbow(), &t).expect("posed");
        assert!(ik.solutions.is_empty());
        let f = ik.failures.first().expect("a failure");
        assert_eq!(f.subproblem, 3);
        assert_eq!(step_of_joint(f.joints[0]), 1);
    }

    #[test]
    fn default_subproblems_have_the_advertised_solutions() {
        let l = PadenKahan::default();
        assert_eq!(l.subproblem1().unwrap().solutions.count(), Some(1));
        assert_eq!(l.subproblem2().unwrap().solutions.count(), Some(2));
        assert_eq!(l.subproblem3().unwrap().solutions.count(), Some(2));
    }

    #[test]
    fn every_seeded_exercise_accepts_its_answer() {
        let mut counts = [0_usize; 3];
        let mut angles = 0;
        for seed in 0..300 {
            let inst = PkExercise::new(seed);
            let want = inst
                .answer()
                .unwrap_or_else(|| panic!("seed {seed}: {inst:?}"));
            assert!(inst.check(&format!("{want}")).is_correct(), "seed {seed}");
            match inst {
                PkExercise::Angle { .. } => {
                    angles += 1;
                    assert!(inst.check(&format!("{}", want + 360.0)).is_correct());
                    assert!(!inst.check(&format!("{}", want + 30.0)).is_correct());
                }
                PkExercise::Count { .. } => {
                    #[expect(
                        clippy::cast_possible_truncation,
                        clippy::cast_sign_loss,
                        reason = "a count of 0, 1 or 2"
                    )]
                    let n = want as usize;
                    counts[n] += 1;
                    assert!(!inst.check(&format!("{}", want + 1.0)).is_correct());
                }
            }
        }
        assert!(
            angles > 0 && counts.iter().all(|&c| c > 0),
            "{angles} {counts:?}"
        );
    }

    #[test]
    fn modes_read_their_own_names() {
        for m in Mode::ALL {
            assert_eq!(Mode::from_param(m.param()), Some(m));
        }
        assert_eq!(Mode::from_param("4"), None);
    }
}
