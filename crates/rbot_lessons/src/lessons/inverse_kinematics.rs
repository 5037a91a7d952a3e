//! Lesson `inverse_kinematics`: from a desired tool pose back to joint values, in three parts chosen
//! with the tabs at the top.
//!
//! 1. **The 2R arm in closed form.** Drag (or click, or touch) the target in the plane, or type
//!    `x, y`; both solutions are drawn (the second, "flipped" one as a ghost) with the triangle
//!    base–elbow–target (`r`, `α`, `β`, with the corrected `β` of erratum (4.7.4)), inside the
//!    workspace ring. The special cases are shown as such: one solution on the ring's edges, none
//!    outside it, infinitely many at the base when `l₁ = l₂`.
//! 2. **The elbow manipulator.** Set a target pose with sliders (or drag its origin in 3D): every
//!    closed-form solution (up to eight, from the Paden–Kahan subproblems) is drawn as a ghost arm,
//!    the selected one solid, each with its joint values and forward-kinematics residual; an
//!    unreachable pose says which subproblem fails and why.
//! 3. **Numerical IK.** Newton–Raphson (the book form, body error twist) or damped least squares with
//!    joint limits, on any bundled robot, from the joint values set on the sliders towards a target
//!    frame; stepped one iterate at a time with the error twist `V = [ω; v]`, `‖ω‖`, `‖v‖`, `Δθ` and
//!    a plot of the errors per iteration. Both solvers are bounded ([`MAX_ITERATIONS`]); a target
//!    out of reach ends visibly with the stop reason.
//!
//! Two seeded exercises on the 2R arm: type one solution (either is accepted, checked by forward
//! kinematics), and count the solutions of a target (0, 1, 2 or ∞). All mathematics comes from
//! `rbot_core::ik`, `rbot_core::kinematics` and `rbot_core::errata`.
//!
//! URL parameters:
//! - `mode=2r|elbow|numerical` — the part shown;
//! - 2R: `l=l1,l2` link lengths (m), `target=x,y` (m), `view=cx,cy,half_extent` the 2D camera (only
//!   when moved);
//! - elbow: `pose=x,y,z,roll,pitch,yaw` the target (metres; degrees, `R = Rz(yaw) Ry(pitch)
//!   Rx(roll)`), `sol=` the solution drawn solid (1–8);
//! - numerical: `robot=` a preset id, `q=` the start joints (degrees, metres for prismatic joints),
//!   `goal=x,y,z,roll,pitch,yaw` the target frame (as `pose`), `method=nr|dls`, `lambda=` the
//!   damping of DLS, `iter=` the iterate shown (clamped to the last one of the run);
//! - `seed=` the exercises, `cam=` the 3D camera of the elbow or numerical part, whichever is shown.

use std::f64::consts::PI;
use std::ops::RangeInclusive;
use std::sync::Arc;

use egui::{Align2, Color32, RichText, Slider, Stroke, Ui, Vec2 as EVec2};
use egui_plot::{Corner, HLine, Legend, Line, Plot, PlotPoints, Points, VLine};
use nalgebra::{DVector, Matrix4, Vector3};
use rbot_core::angles::wrap_to_pi;
use rbot_core::errata;
use rbot_core::ik::{
    self, DlsOptions, ElbowIk, IkOptions, IkRun, Planar2rIk, StopReason, planar_2r,
    planar_2r_triangle,
};
use rbot_core::kinematics::{self, planar_fk, planar_joint_positions};
use rbot_core::robot::presets::Preset;
use rbot_core::robot::{JointKind, Robot};
use rbot_core::rotation::{EulerOrder, euler_to_matrix, matrix_to_euler};
use rbot_core::se3;
use rbot_scene::glam::Vec2;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{OrbitCamera, PickId, Scene3d, TriadStyle, Viewport3d};
use rbot_scene::{Camera2d, Painter2d, View2d, convert};

use crate::exercise::{ExerciseState, Feedback, list_exercise_ui, parse_answer, parse_numbers};
use crate::format;
use crate::layout::{self, SidePanel};
use crate::robot_view::{self, RobotStyle};
use crate::space::{self, SEED_KEY, SplitMix64};
use crate::url_state::{
    ParamIssue, Query, format_list, format_number, parse_list, read_list, read_number,
};
use crate::widgets::{Notice, notice_ui, value_row};
use crate::{Chapter, Lesson};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "inverse_kinematics";

/// Allowed 2R link lengths (sliders and URL), metres.
pub const LENGTH_RANGE: RangeInclusive<f64> = 0.1..=3.0;
/// Allowed 2R target coordinates (sliders and URL), metres: beyond the longest arm's reach.
pub const TARGET_RANGE: RangeInclusive<f64> = -7.0..=7.0;
/// Allowed coordinates of the elbow manipulator's target origin, metres.
pub const ELBOW_POSITION_RANGE: RangeInclusive<f64> = -1.5..=1.5;
/// Allowed coordinates of the numerical target's origin, metres.
pub const GOAL_POSITION_RANGE: RangeInclusive<f64> = -2.5..=2.5;
/// Allowed roll, pitch and yaw angles, degrees.
pub const ANGLE_RANGE_DEG: RangeInclusive<f64> = -180.0..=180.0;
/// Allowed damping `λ` of damped least squares.
pub const LAMBDA_RANGE: RangeInclusive<f64> = 0.001..=1.0;
/// The iteration cap of both numerical solvers here.
pub const MAX_ITERATIONS: usize = 200;
/// Default 2R link lengths `l₁, l₂`, metres.
pub const DEFAULT_LENGTHS: [f64; 2] = [1.0, 0.8];
/// Default 2R target `(x, y)`, metres.
pub const DEFAULT_TARGET: [f64; 2] = [1.2, 0.6];
/// Default target of the elbow manipulator `(x, y, z, roll, pitch, yaw)`: a generic pose with eight
/// distinct solutions.
pub const DEFAULT_ELBOW_POSE: [f64; 6] = [0.3, 0.4, 0.7, 30.0, 20.0, -40.0];
/// Default numerical target for the UR5: the tool pointing down at `(0.3, 0.3, 0.3)`.
pub const UR5_GOAL: [f64; 6] = [0.3, 0.3, 0.3, 180.0, 0.0, 0.0];
/// How far (m) the tip of a typed exercise answer may be from the target.
pub const ANSWER_TOLERANCE_M: f64 = 0.01;
/// The most solutions of the elbow manipulator (2 × 2 × 2).
pub const MAX_ELBOW_SOLUTIONS: usize = 8;

const DEFAULT_SEED: u64 = 1;
const DEFAULT_LAMBDA: f64 = 0.01;
const TARGET_HANDLE: PickId = PickId(1);
/// Ghost arms of the 2R view and of the 3D views.
const GHOST: Color32 = Color32::from_rgba_unmultiplied_const(150, 160, 178, 80);
const GHOST_3D: Color32 = Color32::from_rgba_unmultiplied_const(120, 165, 255, 55);
const TRIANGLE: Color32 = Color32::from_rgb(120, 200, 240);

/// The part of the lesson shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// The 2R arm in closed form.
    Planar2r,
    /// The elbow manipulator's closed-form solutions.
    Elbow,
    /// Numerical inverse kinematics, stepped.
    Numerical,
}

impl Mode {
    /// Every part, in tab order.
    pub const ALL: [Self; 3] = [Self::Planar2r, Self::Elbow, Self::Numerical];

    /// The `mode=` value.
    pub fn param(self) -> &'static str {
        match self {
            Self::Planar2r => "2r",
            Self::Elbow => "elbow",
            Self::Numerical => "numerical",
        }
    }

    /// The part with this `mode=` value.
    pub fn from_param(value: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.param() == value)
    }

    /// The tab's text.
    pub fn label(self) -> &'static str {
        match self {
            Self::Planar2r => "2R closed form",
            Self::Elbow => "Elbow manipulator",
            Self::Numerical => "Numerical IK",
        }
    }
}

/// The numerical method.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Newton–Raphson, `Δθ = J_b⁺ V_b` (Modern Robotics §6.2).
    NewtonRaphson,
    /// Damped least squares, `Δθ = J_bᵀ(J_b J_bᵀ + λ² I)⁻¹ V_b`, clamped to the joint limits.
    DampedLeastSquares,
}

impl Method {
    /// The `method=` value.
    pub fn param(self) -> &'static str {
        match self {
            Self::NewtonRaphson => "nr",
            Self::DampedLeastSquares => "dls",
        }
    }

    /// The button's text.
    pub fn label(self) -> &'static str {
        match self {
            Self::NewtonRaphson => "Newton–Raphson",
            Self::DampedLeastSquares => "Damped least squares",
        }
    }
}

/// The pose `(x, y, z, roll, pitch, yaw)` — metres and degrees — as a transform with
/// `R = Rz(yaw) Ry(pitch) Rx(roll)` (roll about the fixed `x` axis first).
pub fn pose_matrix(pose: &[f64; 6]) -> Matrix4<f64> {
    let r = euler_to_matrix(
        EulerOrder::Zyx,
        [
            pose[5].to_radians(),
            pose[4].to_radians(),
            pose[3].to_radians(),
        ],
    );
    se3::from_parts(&r, &Vector3::new(pose[0], pose[1], pose[2]))
}

/// The inverse of [`pose_matrix`] (the Euler solution with `|pitch| ≤ 90°`).
pub fn pose_from_matrix(t: &Matrix4<f64>) -> [f64; 6] {
    let (r, p) = se3::parts(t);
    let [yaw, pitch, roll] = matrix_to_euler(EulerOrder::Zyx, &r)
        .first()
        .unwrap_or([0.0; 3]);
    [
        p.x,
        p.y,
        p.z,
        roll.to_degrees(),
        pitch.to_degrees(),
        yaw.to_degrees(),
    ]
}

/// An angle in degrees with one decimal, `-0.0°` written `0.0°`.
fn deg(rad: f64) -> String {
    let s = format::degrees(rad);
    if s == "-0.0°" { "0.0°".to_owned() } else { s }
}

/// Joint values as shown: `(θ₁, …, θₙ)` in degrees with one decimal (metres for prismatic joints).
pub fn joint_text(robot: &Robot, theta: &DVector<f64>) -> String {
    let parts: Vec<String> = theta
        .iter()
        .enumerate()
        .map(|(i, &x)| match robot.joints().get(i).map(|j| j.kind) {
            Some(JointKind::Prismatic) => format!("{} m", format_number(x, 3)),
            _ => deg(x),
        })
        .collect();
    format!("({})", parts.join(", "))
}

/// How a 2R result is counted in the UI: `0 (no solution)`, `1`, `2` or `∞ (infinitely many)`.
pub fn solution_count_text(ik: &Planar2rIk) -> String {
    match ik {
        Planar2rIk::Unreachable => "0 (no solution)".to_owned(),
        Planar2rIk::Solutions(s) => s.len().to_string(),
        Planar2rIk::Infinite => "∞ (infinitely many)".to_owned(),
    }
}

/// Why a 2R target has no solution, in words (for a target [`planar_2r`] calls unreachable).
pub fn unreachable_reason(l1: f64, l2: f64, x: f64, y: f64) -> String {
    let r = x.hypot(y);
    if r > l1 + l2 {
        format!(
            "No solution: the target is r = {} from the base, beyond the reach l₁ + l₂ = {}.",
            metres(r),
            metres(l1 + l2)
        )
    } else {
        format!(
            "No solution: the target is r = {} from the base, closer than |l₁ − l₂| = {} — the \
             shorter link cannot fold back that far.",
            metres(r),
            metres((l1 - l2).abs())
        )
    }
}

/// A length with three decimals and its unit: `1.342 m`.
fn metres(x: f64) -> String {
    format!("{} m", format::fixed(x, 3).trim())
}

fn tenth(k: i64) -> f64 {
    k as f64 / 10.0
}

fn round_to(x: f64, decimals: i32) -> f64 {
    let s = 10_f64.powi(decimals);
    (x * s).round() / s
}

fn angle_close(typed_deg: f64, rad: f64, tol_deg: f64) -> bool {
    rad.is_finite() && wrap_to_pi(typed_deg.to_radians() - rad).abs() <= tol_deg.to_radians()
}

/// Exercise 1: a 2R arm and a reachable target; the student types one solution `θ₁, θ₂` (degrees).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnglesExercise {
    /// Link 1, metres.
    pub l1: f64,
    /// Link 2, metres.
    pub l2: f64,
    /// Target `x`, metres (two decimals).
    pub x: f64,
    /// Target `y`, metres (two decimals).
    pub y: f64,
}

impl AnglesExercise {
    /// The instance of `seed`: lengths in tenths of a metre, the target the tip of a random
    /// configuration with the elbow bent 25°–155° (well inside the ring), rounded to centimetres.
    pub fn new(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        for _ in 0..32 {
            let l1 = tenth(rng.int(5, 15));
            let l2 = tenth(rng.int(4, 12));
            let t1 = (rng.int(-170, 170) as f64).to_radians();
            let sign = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
            let t2 = sign * (rng.int(25, 155) as f64).to_radians();
            let (x, y, _) = planar_fk(&[l1, l2], &[t1, t2]);
            let (x, y) = (round_to(x, 2), round_to(y, 2));
            if planar_2r(l1, l2, x, y).solutions().len() == 2 {
                return Self { l1, l2, x, y };
            }
        }
        Self {
            l1: 1.0,
            l2: 0.8,
            x: 1.2,
            y: 0.6,
        }
    }

    /// Both solutions, from `rbot_core`.
    pub fn solutions(&self) -> Vec<[f64; 2]> {
        planar_2r(self.l1, self.l2, self.x, self.y)
            .solutions()
            .to_vec()
    }

    /// The question, in words.
    pub fn prompt(&self) -> String {
        format!(
            "A 2R arm has l₁ = {} m and l₂ = {} m. Find joint angles that put its tip on the target \
             (x, y) = ({}, {}) m. Type θ₁, θ₂ in degrees (either solution).",
            format_number(self.l1, 2),
            format_number(self.l2, 2),
            format_number(self.x, 2),
            format_number(self.y, 2)
        )
    }

    fn tip_error(&self, t1: f64, t2: f64) -> f64 {
        let (px, py, _) = planar_fk(&[self.l1, self.l2], &[t1, t2]);
        (px - self.x).hypot(py - self.y)
    }

    /// Checks two typed angles (degrees) by forward kinematics: correct when the tip is within
    /// [`ANSWER_TOLERANCE_M`] of the target.
    pub fn check(&self, input: &str) -> Feedback {
        let Some(v) = parse_numbers(input) else {
            return Feedback::Invalid(
                "Type two angles in degrees, θ₁ first, e.g. 30, -45.".to_owned(),
            );
        };
        let [a, b] = v[..] else {
            return Feedback::Invalid(format!(
                "Type two numbers, θ₁ and θ₂; you typed {}.",
                v.len()
            ));
        };
        let sols = self.solutions();
        let error = self.tip_error(a.to_radians(), b.to_radians());
        if error <= ANSWER_TOLERANCE_M {
            let other = sols
                .iter()
                .max_by(|s, t| {
                    let d = |q: &[f64; 2]| wrap_to_pi(b.to_radians() - q[1]).abs();
                    d(s).total_cmp(&d(t))
                })
                .map_or_else(String::new, |o| {
                    format!(" The other solution is ({}, {}).", deg(o[0]), deg(o[1]))
                });
            return Feedback::Correct(format!(
                "With θ = ({}°, {}°) the tip is {} mm from the target.{other}",
                format_number(a, 2),
                format_number(b, 2),
                format_number(error * 1000.0, 1)
            ));
        }
        Feedback::Incorrect(self.hint(a, b, &sols))
    }

    fn hint(&self, a: f64, b: f64, sols: &[[f64; 2]]) -> String {
        if self.tip_error(a, b) <= ANSWER_TOLERANCE_M {
            return "Those numbers work as radians; type the angles in degrees.".to_owned();
        }
        let printed = errata::notes_ik_2r(self.l1, self.l2, self.x, self.y, true);
        for (i, s) in sols.iter().enumerate() {
            if !angle_close(b, s[1], 1.0) {
                continue;
            }
            let other = sols[1 - i.min(1)];
            if angle_close(a, other[0], 1.0) {
                return "θ₂ is right, but that θ₁ belongs to the other solution: in θ₁ = atan2(y, x) ∓ β \
                        the sign must match the sign of θ₂."
                    .to_owned();
            }
            if printed.get(i).is_some_and(|p| angle_close(a, p[0], 1.0)) {
                return "θ₂ is right, but θ₁ uses β with 2 l₁ l₂ under the fraction, as the notes print it \
                        (erratum (4.7.4)). In the triangle with sides l₁, l₂ and r the law of cosines \
                        puts 2 l₁ r there."
                    .to_owned();
            }
            return "θ₂ is right. Now θ₁ = atan2(y, x) − atan2(l₂ sin θ₂, l₁ + l₂ cos θ₂)."
                .to_owned();
        }
        if sols
            .iter()
            .any(|s| angle_close(b.abs(), PI - s[1].abs(), 1.0))
        {
            return "θ₂ is measured from the direction of link 1 to link 2, so it is 180° − α, not the \
                    triangle's interior angle α at the elbow."
                .to_owned();
        }
        "Start with θ₂ from the law of cosines: cos θ₂ = (x² + y² − l₁² − l₂²)/(2 l₁ l₂); either sign \
         works. Then θ₁ follows."
            .to_owned()
    }
}

/// Exercise 2: a 2R arm and a target that may be inside, on the edge of, or outside the workspace
/// ring (or the base); the student says how many solutions there are.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CountExercise {
    /// Link 1, metres.
    pub l1: f64,
    /// Link 2, metres.
    pub l2: f64,
    /// Target `x`, metres (three decimals).
    pub x: f64,
    /// Target `y`, metres (three decimals).
    pub y: f64,
}

impl CountExercise {
    /// Directions with short exact decimals (3–4–5 triangles), so that boundary targets are exact.
    const DIRECTIONS: [(f64, f64); 8] = [
        (1.0, 0.0),
        (0.0, 1.0),
        (-1.0, 0.0),
        (0.0, -1.0),
        (0.6, 0.8),
        (-0.8, 0.6),
        (0.8, -0.6),
        (-0.6, -0.8),
    ];

    /// The instance of `seed`: one of six cases (outside, on the outer edge, inside, on the inner
    /// edge, in the hole, at the base with `l₁ = l₂`) along a direction with exact decimals.
    pub fn new(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed ^ 0x2545_F491_4F6C_DD1D);
        let kind = rng.int(0, 5);
        let l1 = tenth(rng.int(6, 15));
        let mut l2 = tenth(rng.int(3, 12));
        if (l1 - l2).abs() < 0.15 {
            l2 = round_to(l1 - 0.3, 1);
        }
        let (inner, outer) = ((l1 - l2).abs(), l1 + l2);
        let r = match kind {
            0 => outer + tenth(rng.int(1, 5)),
            1 => outer,
            2 => round_to(0.5 * (inner + outer), 1),
            3 => inner,
            4 => round_to(0.5 * inner, 2),
            _ => {
                l2 = l1;
                0.0
            }
        };
        let k = usize::try_from(rng.int(0, 7)).unwrap_or(0);
        let (dx, dy) = Self::DIRECTIONS[k % Self::DIRECTIONS.len()];
        Self {
            l1,
            l2,
            x: round_to(r * dx, 3) + 0.0,
            y: round_to(r * dy, 3) + 0.0,
        }
    }

    /// The answer, from `rbot_core`.
    pub fn answer(&self) -> Planar2rIk {
        planar_2r(self.l1, self.l2, self.x, self.y)
    }

    /// The question, in words.
    pub fn prompt(&self) -> String {
        format!(
            "A 2R arm has l₁ = {} m and l₂ = {} m. How many configurations (θ₁, θ₂) put its tip on \
             (x, y) = ({}, {}) m? Type 0, 1, 2 or ∞ (or inf).",
            format_number(self.l1, 2),
            format_number(self.l2, 2),
            format_number(self.x, 3),
            format_number(self.y, 3)
        )
    }

    fn ring(&self) -> String {
        format!(
            "r = √(x² + y²) = {} m; the reachable ring is |l₁ − l₂| = {} m ≤ r ≤ l₁ + l₂ = {} m",
            format_number(self.x.hypot(self.y), 3),
            format_number((self.l1 - self.l2).abs(), 3),
            format_number(self.l1 + self.l2, 3)
        )
    }

    /// Checks a typed count: `0`, `1`, `2`, or `∞` / `inf` / `infinite`.
    pub fn check(&self, input: &str) -> Feedback {
        let text = input.trim().to_lowercase();
        let typed = if [
            "∞",
            "inf",
            "infinite",
            "infinity",
            "infinitely many",
            "many",
        ]
        .contains(&text.as_str())
        {
            None
        } else {
            let count = parse_answer(&text)
                .and_then(|v| [0.0, 1.0, 2.0].iter().position(|c| (v - c).abs() < 1e-9));
            let Some(count) = count else {
                return Feedback::Invalid("Type 0, 1, 2 or ∞ (inf).".to_owned());
            };
            Some(count)
        };
        let answer = self.answer();
        let want = match &answer {
            Planar2rIk::Unreachable => Some(0),
            Planar2rIk::Solutions(s) => Some(s.len()),
            Planar2rIk::Infinite => None,
        };
        if typed == want {
            let why = match &answer {
                Planar2rIk::Unreachable => {
                    "the target is outside it, so no triangle base–elbow–tip exists"
                }
                Planar2rIk::Solutions(s) if s.len() == 1 => {
                    "the target is on an edge, where the triangle is flat and the two solutions coincide"
                }
                Planar2rIk::Solutions(_) => {
                    "the target is strictly inside, and the triangle can be folded either way"
                }
                Planar2rIk::Infinite => {
                    "the target is the base and l₁ = l₂: with θ₂ = 180° the tip is at the base for every θ₁"
                }
            };
            return Feedback::Correct(format!("{}: {why}.", self.ring()));
        }
        let hint = if want.is_none() {
            "Look at the base itself: the arm folded back with θ₂ = 180° — which θ₁ work?"
        } else if typed.is_none() {
            "Infinitely many needs a whole family of θ₁ — that happens only when the target is the base and l₁ = l₂."
        } else {
            "Compare r with the ring's radii: outside there is none, on an edge the two solutions meet, inside there are two."
        };
        Feedback::Incorrect(format!("{}. {hint}", self.ring()))
    }
}

/// What a numerical run depends on, compared bit for bit to know when to solve again.
#[derive(Clone, Debug, PartialEq, Eq)]
struct RunKey {
    preset: Preset,
    start: Vec<u64>,
    goal: [u64; 6],
    method: Method,
    lambda: u64,
}

/// The lesson's state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct InverseKinematics {
    mode: Mode,
    // The 2R arm.
    lengths: [f64; 2],
    target: [f64; 2],
    view: Option<Camera2d>,
    /// Where the 2D view was drawn in the last frame (for tests and pointer mapping).
    drawn: Option<(egui::Rect, Camera2d)>,
    // The elbow manipulator.
    elbow_robot: Robot,
    pose: [f64; 6],
    /// The solution drawn solid, 0-based (clamped to the solutions there are when shown).
    selected: usize,
    elbow_camera: Option<OrbitCamera>,
    // Numerical IK.
    preset: Preset,
    robot: Robot,
    start: DVector<f64>,
    goal: [f64; 6],
    method: Method,
    lambda: f64,
    /// Iterates recorded so far (revealed by Step), and the one shown.
    revealed: usize,
    shown: usize,
    run: Option<(RunKey, Arc<Result<IkRun, String>>)>,
    numerical_camera: Option<OrbitCamera>,
    // Exercises.
    seed: u64,
    exercises: [ExerciseState; 2],
}

impl Default for InverseKinematics {
    fn default() -> Self {
        let preset = Preset::Ur5;
        let robot = preset.robot();
        Self {
            mode: Mode::Planar2r,
            lengths: DEFAULT_LENGTHS,
            target: DEFAULT_TARGET,
            view: None,
            drawn: None,
            elbow_robot: Preset::Elbow.robot(),
            pose: DEFAULT_ELBOW_POSE,
            selected: 0,
            elbow_camera: None,
            start: default_start(&robot),
            goal: default_goal(preset, &robot),
            preset,
            robot,
            method: Method::NewtonRaphson,
            lambda: DEFAULT_LAMBDA,
            revealed: 0,
            shown: 0,
            run: None,
            numerical_camera: None,
            seed: DEFAULT_SEED,
            exercises: Default::default(),
        }
    }
}

/// The default start of the numerical solvers: every joint bent a little (±30° alternating, 0.1 m for
/// prismatic joints), within the limits.
pub fn default_start(robot: &Robot) -> DVector<f64> {
    DVector::from_iterator(
        robot.dof(),
        (0..robot.dof()).map(|i| {
            let (lo, hi) = robot.slider_range(i);
            let x = match robot.joints()[i].kind {
                JointKind::Revolute => if i % 2 == 0 { 30_f64 } else { -30_f64 }.to_radians(),
                JointKind::Prismatic => 0.1,
            };
            x.clamp(lo, hi)
        }),
    )
}

/// The default target of the numerical solvers: [`UR5_GOAL`] for the UR5, else the tool pose at a
/// configuration away from the start (so that every robot's default target is reachable).
pub fn default_goal(preset: Preset, robot: &Robot) -> [f64; 6] {
    const DEGREES: [f64; 7] = [50.0, -40.0, 60.0, -50.0, 40.0, -30.0, 20.0];
    if preset == Preset::Ur5 {
        return UR5_GOAL;
    }
    let theta = DVector::from_iterator(
        robot.dof(),
        (0..robot.dof()).map(|i| {
            let (lo, hi) = robot.slider_range(i);
            let x = match robot.joints()[i].kind {
                JointKind::Revolute => DEGREES[i % DEGREES.len()].to_radians(),
                JointKind::Prismatic => lo + 0.6 * (hi - lo),
            };
            x.clamp(lo, hi)
        }),
    );
    kinematics::fk_space(robot, &theta).map_or(UR5_GOAL, |t| {
        let mut g = pose_from_matrix(&t);
        for x in &mut g[..3] {
            *x = x.clamp(*GOAL_POSITION_RANGE.start(), *GOAL_POSITION_RANGE.end());
        }
        g
    })
}

/// Reads a pose `x,y,z,roll,pitch,yaw`: the position within `position`, the angles within
/// [`ANGLE_RANGE_DEG`].
///
/// # Errors
/// The reason for a [`ParamIssue`].
pub fn parse_pose(value: &str, position: &RangeInclusive<f64>) -> Result<[f64; 6], String> {
    let v = parse_list(value, 6, -1e6..=1e6)
        .map_err(|e| format!("a pose x, y, z (m), roll, pitch, yaw (°): {e}"))?;
    for (i, name) in ["x", "y", "z"].iter().enumerate() {
        if !position.contains(&v[i]) {
            return Err(format!(
                "{name} = {} m is outside {} to {} m",
                format_number(v[i], 6),
                format_number(*position.start(), 3),
                format_number(*position.end(), 3)
            ));
        }
    }
    for (i, name) in ["roll", "pitch", "yaw"].iter().enumerate() {
        if !ANGLE_RANGE_DEG.contains(&v[i + 3]) {
            return Err(format!(
                "{name} = {}° is outside −180° to 180°",
                format_number(v[i + 3], 6)
            ));
        }
    }
    let mut out = [0.0; 6];
    out.copy_from_slice(&v);
    Ok(out)
}

fn pose_param(pose: &[f64; 6]) -> String {
    format_list(pose.iter().copied(), 3)
}

/// The solver's verdict in words, after `run` has ended.
pub fn stop_text(run: &IkRun) -> String {
    let n = run.iterations();
    let (w, v) = run.last().map_or((f64::NAN, f64::NAN), |it| {
        (it.error_angular, it.error_linear)
    });
    let errors = format!(
        "‖ω‖ = {} rad, ‖v‖ = {} m",
        format::number(w, 3),
        format::number(v, 3)
    );
    match run.stop {
        StopReason::Converged => {
            format!("Converged after {n} iterations: {errors}, both within the tolerance 10⁻⁶.")
        }
        StopReason::MaxIterations => format!(
            "No solution after {n} iterations: the cap of {MAX_ITERATIONS} was reached with {errors}. \
             The target may be out of reach, or the iteration is cycling."
        ),
        StopReason::Stalled => format!(
            "No solution after {n} iterations: the solver stalled (its steps became negligible) with \
             {errors} — the target is out of reach, the arm is at a singularity, or joints are held at \
             their limits."
        ),
        StopReason::NonFinite => format!(
            "No solution after {n} iterations: a value became non-finite; the last finite iterate is kept."
        ),
    }
}

impl InverseKinematics {
    /// The part shown.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// Shows another part.
    pub fn set_mode(&mut self, mode: Mode) {
        self.mode = mode;
    }

    /// The 2R link lengths `l₁, l₂` (m).
    pub fn lengths(&self) -> [f64; 2] {
        self.lengths
    }

    /// The 2R target `(x, y)` (m).
    pub fn target(&self) -> [f64; 2] {
        self.target
    }

    /// Moves the 2R target (clamped to [`TARGET_RANGE`]; non-finite values are ignored).
    pub fn set_target(&mut self, x: f64, y: f64) {
        if x.is_finite() && y.is_finite() {
            let (lo, hi) = (*TARGET_RANGE.start(), *TARGET_RANGE.end());
            self.target = [x.clamp(lo, hi), y.clamp(lo, hi)];
        }
    }

    /// The 2R solutions of the current target, from `rbot_core`.
    pub fn planar_solutions(&self) -> Planar2rIk {
        let ([l1, l2], [x, y]) = (self.lengths, self.target);
        planar_2r(l1, l2, x, y)
    }

    /// Where the world point `(x, y)` of the 2R view was on screen in the last frame drawn.
    pub fn screen_of_point(&self, x: f64, y: f64) -> Option<egui::Pos2> {
        let (rect, camera) = self.drawn?;
        let s = camera
            .screen_from_world(rect)
            .transform_point2(convert::vec2(x, y));
        Some(egui::pos2(s.x, s.y))
    }

    /// The elbow manipulator's target `(x, y, z, roll, pitch, yaw)`.
    pub fn elbow_pose(&self) -> [f64; 6] {
        self.pose
    }

    /// Every closed-form solution of the elbow manipulator for the current target.
    ///
    /// # Errors
    /// `rbot_core`'s error in words (the sliders cannot produce one).
    pub fn elbow_solutions(&self) -> Result<ElbowIk, String> {
        ik::elbow(&self.elbow_robot, &pose_matrix(&self.pose)).map_err(|e| e.to_string())
    }

    /// The elbow manipulator (the preset).
    pub fn elbow_robot(&self) -> &Robot {
        &self.elbow_robot
    }

    /// The solution drawn solid (0-based), as chosen; the view clamps it to the solutions there are.
    pub fn selected_solution(&self) -> usize {
        self.selected
    }

    /// The robot of the numerical part.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// The start `θ⁰` of the numerical solvers.
    pub fn start(&self) -> &DVector<f64> {
        &self.start
    }

    /// The numerical target `(x, y, z, roll, pitch, yaw)`.
    pub fn goal(&self) -> [f64; 6] {
        self.goal
    }

    /// The numerical method.
    pub fn method(&self) -> Method {
        self.method
    }

    /// The damping `λ` of damped least squares.
    pub fn lambda(&self) -> f64 {
        self.lambda
    }

    /// The iterate shown and the number of iterates recorded so far (the start counts as 0).
    pub fn shown_iterate(&self) -> (usize, usize) {
        (self.shown, self.revealed)
    }

    /// The whole numerical run for the current robot, start, target and method (solved afresh).
    ///
    /// # Errors
    /// `rbot_core`'s error in words.
    pub fn numerical_run(&self) -> Result<IkRun, String> {
        solve(
            &self.robot,
            &self.start,
            &self.goal,
            self.method,
            self.lambda,
        )
    }

    fn run_key(&self) -> RunKey {
        RunKey {
            preset: self.preset,
            start: self.start.iter().map(|x| x.to_bits()).collect(),
            goal: self.goal.map(f64::to_bits),
            method: self.method,
            lambda: self.lambda.to_bits(),
        }
    }

    /// The run for the current inputs, solved again when they changed (which returns the stepping
    /// to the start).
    fn ensure_run(&mut self) -> Arc<Result<IkRun, String>> {
        let key = self.run_key();
        if let Some((k, run)) = &self.run
            && *k == key
        {
            return Arc::clone(run);
        }
        let changed = self.run.is_some();
        let run = Arc::new(self.numerical_run());
        self.run = Some((key, Arc::clone(&run)));
        if changed {
            self.revealed = 0;
            self.shown = 0;
        }
        run
    }

    fn last_iterate(&mut self) -> usize {
        self.ensure_run()
            .as_ref()
            .as_ref()
            .map_or(0, IkRun::iterations)
    }

    /// Reveals the next iterate and shows it.
    pub fn step_once(&mut self) {
        let last = self.last_iterate();
        self.revealed = (self.revealed + 1).min(last);
        self.shown = self.revealed;
    }

    /// Reveals every iterate and shows the last.
    pub fn run_to_end(&mut self) {
        self.revealed = self.last_iterate();
        self.shown = self.revealed;
    }

    /// Back to the start of the iteration.
    pub fn restart(&mut self) {
        self.revealed = 0;
        self.shown = 0;
    }

    fn set_preset(&mut self, preset: Preset) {
        self.preset = preset;
        self.robot = preset.robot();
        self.start = default_start(&self.robot);
        self.goal = default_goal(preset, &self.robot);
        self.numerical_camera = None;
        self.restart();
    }

    fn elbow_home_camera(&self) -> OrbitCamera {
        drawn_back(robot_view::home_camera(&self.elbow_robot))
    }

    fn numerical_home_camera(&self) -> OrbitCamera {
        drawn_back(robot_view::home_camera(&self.robot))
    }

    fn planar_home_camera(&self) -> Camera2d {
        let reach = self.lengths[0] + self.lengths[1];
        Camera2d::new(Vec2::ZERO, convert::f(1.4 * reach))
    }
}

/// A robot's home camera drawn back a little, so that targets just out of reach are in view.
fn drawn_back(c: OrbitCamera) -> OrbitCamera {
    OrbitCamera::new(c.target, 1.3 * c.distance, c.yaw, c.pitch)
}

fn solve(
    robot: &Robot,
    start: &DVector<f64>,
    goal: &[f64; 6],
    method: Method,
    lambda: f64,
) -> Result<IkRun, String> {
    let target = pose_matrix(goal);
    let options = IkOptions {
        max_iterations: MAX_ITERATIONS,
        ..IkOptions::default()
    };
    match method {
        Method::NewtonRaphson => ik::newton_raphson(robot, &target, start, &options),
        Method::DampedLeastSquares => ik::damped_least_squares(
            robot,
            &target,
            start,
            &options,
            &DlsOptions {
                damping: lambda,
                ..DlsOptions::default()
            },
        ),
    }
    .map_err(|e| e.to_string())
}

// ---- The 2R arm ---------------------------------------------------------------------------------

impl InverseKinematics {
    fn mode_tabs(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            for m in Mode::ALL {
                ui.selectable_value(&mut self.mode, m, m.label());
            }
        });
    }

    fn planar_intro(ui: &mut Ui) {
        ui.heading("Inverse kinematics: the 2R arm in closed form");
        ui.label(
            "Forward kinematics turns joint values into a tool position; inverse kinematics asks the way \
             back: which joint values put the tip on a given target? For the planar 2R arm the answer is \
             a triangle. The base, the elbow and the target have sides l₁, l₂ and r = √(x² + y²), so \
             the law of cosines fixes the elbow angle, and the triangle can be folded two ways — the \
             elbow on either side of the line from the base to the target. Outside the ring \
             |l₁ − l₂| ≤ r ≤ l₁ + l₂ no such triangle exists; on its edges it is flat and both ways \
             coincide.",
        );
    }

    fn planar_controls(&mut self, ui: &mut Ui) {
        ui.spacing_mut().slider_width = (ui.available_width() - 150.0).clamp(100.0, 240.0);
        ui.label(RichText::new("The arm").strong());
        for (i, name) in ["l1", "l2"].iter().enumerate() {
            ui.add(
                Slider::new(&mut self.lengths[i], LENGTH_RANGE)
                    .text(*name)
                    .suffix(" m")
                    .max_decimals(3),
            );
        }
        ui.label(RichText::new("Target (drag it in the view, or type here)").strong());
        for (i, name) in ["x", "y"].iter().enumerate() {
            ui.add(
                Slider::new(&mut self.target[i], TARGET_RANGE)
                    .text(*name)
                    .suffix(" m")
                    .max_decimals(3),
            );
        }
        let [l1, l2] = self.lengths;
        ui.horizontal_wrapped(|ui| {
            ui.label("Put it:");
            if ui
                .button("on the outer edge")
                .on_hover_text("x = l₁ + l₂, y = 0: the arm stretched out")
                .clicked()
            {
                self.set_target(l1 + l2, 0.0);
            }
            if ui
                .button("on the inner edge")
                .on_hover_text("x = |l₁ − l₂|, y = 0: the arm folded back")
                .clicked()
            {
                self.set_target((l1 - l2).abs(), 0.0);
            }
            if ui
                .button("at the base, l₂ = l₁")
                .on_hover_text("Makes both links equal and puts the target on the base")
                .clicked()
            {
                self.lengths[1] = l1;
                self.set_target(0.0, 0.0);
            }
            if ui
                .button("out of reach")
                .on_hover_text("0.3 m beyond the outer edge")
                .clicked()
            {
                self.set_target(round_to(l1 + l2 + 0.3, 3), 0.0);
            }
        });
    }

    fn planar_values(&self, ui: &mut Ui) {
        let ([l1, l2], [x, y]) = (self.lengths, self.target);
        let ik = self.planar_solutions();
        let r = x.hypot(y);
        egui::Grid::new("ik_2r_values")
            .num_columns(2)
            .show(ui, |ui| {
                value_row(
                    ui,
                    "r = √(x² + y²)",
                    &metres(r),
                    "The distance from the base to the target.",
                );
                value_row(
                    ui,
                    "workspace",
                    &format!("{} ≤ r ≤ {}", metres((l1 - l2).abs()), metres(l1 + l2)),
                    "The tip reaches exactly the ring |l₁ − l₂| ≤ r ≤ l₁ + l₂.",
                );
                value_row(
                    ui,
                    "solutions",
                    &solution_count_text(&ik),
                    "How many (θ₁, θ₂) put the tip on the target (from rbot_core::ik::planar_2r).",
                );
                for (k, s) in ik.solutions().iter().enumerate() {
                    let which = if k == 0 {
                        "solution 1".to_owned()
                    } else {
                        "solution 2 (flipped)".to_owned()
                    };
                    value_row(
                        ui,
                        &format!("θ1 of {which}"),
                        &deg(s[0]),
                        "The shoulder angle, from the x axis to link 1.",
                    );
                    value_row(
                        ui,
                        &format!("θ2 of {which}"),
                        &deg(s[1]),
                        "The elbow angle, from the direction of link 1 to link 2.",
                    );
                }
                if let Some(tri) = planar_2r_triangle(l1, l2, x, y) {
                    value_row(
                        ui,
                        "α (at the elbow)",
                        &deg(tri.alpha),
                        "The triangle's interior angle at the elbow: θ₂ = 180° ∓ α.",
                    );
                    value_row(
                        ui,
                        "β (at the base)",
                        &deg(tri.beta),
                        "The angle between link 1 and the line to the target: θ₁ = atan2(y, x) ∓ β.",
                    );
                }
                let worst = ik
                    .solutions()
                    .iter()
                    .map(|s| {
                        let (px, py, _) = planar_fk(&[l1, l2], s);
                        (px - x).hypot(py - y)
                    })
                    .fold(None, |a: Option<f64>, e| Some(a.map_or(e, |a| a.max(e))));
                if let Some(worst) = worst {
                    value_row(
                        ui,
                        "FK check",
                        &{
                            let w = format::residual(worst);
                            if w.starts_with('<') {
                                format!("tip {w} m from the target")
                            } else {
                                format!("tip within {w} m")
                            }
                        },
                        "Each solution put back through the forward kinematics lands on the target.",
                    );
                }
            });
        let (kind, text) = planar_notice(&ik, self.lengths, self.target);
        notice_ui(ui, kind, &text);
    }

    fn planar_formulas(&self, ui: &mut Ui) {
        egui::CollapsingHeader::new("The formulas, and erratum (4.7.4)")
            .id_salt("ik_2r_formulas")
            .show(ui, |ui| {
                for line in [
                    "θ₂ = ± acos((r² − l₁² − l₂²)/(2 l₁ l₂))        (= 180° ∓ α)",
                    "θ₁ = atan2(y, x) − atan2(l₂ sin θ₂, l₁ + l₂ cos θ₂)",
                    "   = atan2(y, x) ∓ β,   β = acos((r² + l₁² − l₂²)/(2 l₁ r))",
                ] {
                    ui.label(RichText::new(line).monospace());
                }
                ui.label(
                    "Take the same sign in θ₂ and in θ₁. The notes' (4.7.4) prints 2 l₁ l₂ under β; β is an \
                     angle of the triangle with sides l₁, l₂ and r, so the law of cosines needs 2 l₁ r there \
                     (the two agree only when r = l₂).",
                );
                let ([l1, l2], [x, y]) = (self.lengths, self.target);
                let check = errata::check_ik_2r_beta(l1, l2, x, y);
                egui::Grid::new("ik_2r_erratum")
                    .num_columns(2)
                    .show(ui, |ui| {
                        value_row(
                            ui,
                            "tip error, β as printed",
                            &format!("{} m", format::number(check.notes_deviation, 3)),
                            "Both branches of the notes' formula through the forward kinematics (NaN: the acos has no angle).",
                        );
                        value_row(
                            ui,
                            "tip error, β corrected",
                            &format!("{} m", format::number(check.corrected_deviation, 3)),
                            "The same with 2 l₁ r.",
                        );
                    });
            });
    }

    fn exercises_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("Exercises").strong());
            if ui
                .button("New exercises")
                .on_hover_text("Draw other arms and targets (the seed is in the link)")
                .clicked()
            {
                self.seed = space::next_seed(self.seed);
                self.exercises = Default::default();
            }
        });
        let angles = AnglesExercise::new(self.seed);
        let count = CountExercise::new(self.seed);
        let [e1, e2] = &mut self.exercises;
        list_exercise_ui(ui, "1", &angles.prompt(), "θ1, θ2 (°)", e1, |input| {
            angles.check(input)
        });
        list_exercise_ui(ui, "2", &count.prompt(), "solutions", e2, |input| {
            count.check(input)
        });
    }

    fn planar_view(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = self.planar_home_camera();
        let mut camera = self.view.unwrap_or(home);
        let ([l1, l2], target) = (self.lengths, self.target);
        let (view, ()) = View2d::new(&mut camera, home)
            .size(size)
            .primary_drag_pans(false)
            .show(ui, |p| draw_planar(p, &palette, [l1, l2], target));
        if view.camera_changed {
            self.view = if camera == home { None } else { Some(camera) };
        }
        let rect = view.response.rect;
        self.drawn = Some((rect, camera));
        let primary = ui.input(|i| i.pointer.primary_down());
        if primary
            && view.response.is_pointer_button_down_on()
            && let Some(pos) = view.response.interact_pointer_pos()
        {
            let w = camera
                .screen_from_world(rect)
                .inverse()
                .transform_point2(Vec2::new(pos.x, pos.y));
            self.set_target(round_to(f64::from(w.x), 3), round_to(f64::from(w.y), 3));
        }
    }
}

/// The notice under the 2R values: why there is no solution, or what kind of case this is.
fn planar_notice(ik: &Planar2rIk, [l1, l2]: [f64; 2], [x, y]: [f64; 2]) -> (Notice, String) {
    match ik {
        Planar2rIk::Unreachable => (Notice::Error, unreachable_reason(l1, l2, x, y)),
        Planar2rIk::Infinite => (
            Notice::Warning,
            "Infinitely many solutions: with l₁ = l₂ and the target on the base, θ₂ = 180° folds the \
             arm back onto the base for every θ₁ (a few are drawn)."
                .to_owned(),
        ),
        Planar2rIk::Solutions(s) if s.len() == 1 => (
            Notice::Warning,
            if s[0][1].abs() < 1.0 {
                "One solution: the target is on the outer edge, the arm is stretched (θ₂ = 0°) and \
                 the two solutions coincide."
                    .to_owned()
            } else {
                "One solution: the target is on the inner edge, the arm is folded (θ₂ = 180°) and \
                 the two solutions coincide."
                    .to_owned()
            },
        ),
        Planar2rIk::Solutions(_) => (
            Notice::Info,
            "Two solutions: solid, θ₂ > 0 (the elbow bent counter-clockwise); faint, the flipped one \
             with θ₂ < 0."
                .to_owned(),
        ),
    }
}

fn planar_point(p: (f64, f64)) -> Vec2 {
    convert::vec2(p.0, p.1)
}

/// A filled ring between the radii `inner` and `outer` about the origin.
fn annulus(p: &Painter2d, inner: f32, outer: f32, color: Color32) {
    const SEGMENTS: u32 = 120;
    let mut mesh = egui::Mesh::default();
    for k in 0..=SEGMENTS {
        let a = std::f32::consts::TAU * k as f32 / SEGMENTS as f32;
        let d = Vec2::new(a.cos(), a.sin());
        mesh.colored_vertex(p.to_screen(d * inner), color);
        mesh.colored_vertex(p.to_screen(d * outer), color);
    }
    for k in 0..SEGMENTS {
        let i = 2 * k;
        mesh.add_triangle(i, i + 1, i + 2);
        mesh.add_triangle(i + 1, i + 3, i + 2);
    }
    p.egui_painter().add(egui::Shape::mesh(mesh));
}

/// An arc about `center` from the direction `from` turning by `sweep` (radians).
fn arc(p: &Painter2d, center: Vec2, radius: f32, from: f32, sweep: f32, stroke: Stroke) {
    let points: Vec<Vec2> = (0..=24_u8)
        .map(|k| {
            let a = from + sweep * f32::from(k) / 24.0;
            center + Vec2::new(a.cos(), a.sin()) * radius
        })
        .collect();
    p.polyline(&points, stroke);
}

fn draw_planar_arm(p: &Painter2d, lengths: [f64; 2], q: [f64; 2], fill: Color32, outline: Stroke) {
    let pts: Vec<Vec2> = planar_joint_positions(&lengths, &q)
        .into_iter()
        .map(planar_point)
        .collect();
    for w in pts.windows(2) {
        p.link(w[0], w[1], 12.0, fill, outline);
    }
    for &pt in pts.iter().take(2) {
        p.disc(pt, 5.0, fill, outline);
    }
}

/// The 2R view: grid, workspace ring, the solutions (or the closest reach), the triangle and the
/// target.
fn draw_planar(p: &Painter2d, palette: &Palette, lengths: [f64; 2], target: [f64; 2]) {
    let ([l1, l2], [x, y]) = (lengths, target);
    let (inner, outer) = (convert::f((l1 - l2).abs()), convert::f(l1 + l2));
    p.grid(40.0, palette.grid, palette.grid_axis);
    annulus(p, inner, outer, palette.workspace.gamma_multiply(0.35));
    let ring = Stroke::new(1.0, palette.workspace);
    p.dashed_circle(Vec2::ZERO, outer, ring, 6.0);
    if inner > 0.0 {
        p.dashed_circle(Vec2::ZERO, inner, ring, 6.0);
    }
    p.axes(0.2 * outer, palette.axis_x, palette.axis_y);
    p.ground(Vec2::ZERO, 12.0, palette.base);
    let ik = planar_2r(l1, l2, x, y);
    let solid = Stroke::new(1.0, palette.link_outline);
    let ghost = Stroke::new(1.0, GHOST.gamma_multiply(1.5));
    let t = convert::vec2(x, y);
    match &ik {
        Planar2rIk::Solutions(s) => {
            if let Some(second) = s.get(1) {
                draw_planar_arm(p, lengths, *second, GHOST, ghost);
                let elbow = planar_point(planar_joint_positions(&lengths, second)[1]);
                p.label(elbow, EVec2::new(0.0, -16.0), "flipped", palette.text);
            }
            if s.len() == 2
                && let Some(tri) = planar_2r_triangle(l1, l2, x, y)
            {
                draw_triangle(p, lengths, s[0], &tri, t);
            }
            draw_planar_arm(p, lengths, s[0], palette.link, solid);
            let pts = planar_joint_positions(&lengths, &s[0]);
            p.label(
                planar_point(pts[0]),
                EVec2::new(16.0, 14.0),
                "θ₁",
                palette.text,
            );
            p.label(
                planar_point(pts[1]),
                EVec2::new(16.0, 14.0),
                "θ₂",
                palette.text,
            );
        }
        Planar2rIk::Infinite => {
            for k in 1..8_u8 {
                let q = [f64::from(k) * PI / 4.0, PI];
                draw_planar_arm(p, lengths, q, GHOST, ghost);
            }
            draw_planar_arm(p, lengths, [0.0, PI], palette.link, solid);
        }
        Planar2rIk::Unreachable => {
            // The closest the arm gets: stretched towards the target, or folded back from it.
            let toward = y.atan2(x);
            let q = if x.hypot(y) > l1 + l2 {
                [toward, 0.0]
            } else if l1 >= l2 {
                [toward, PI]
            } else {
                [toward + PI, PI]
            };
            let red = palette.singular.gamma_multiply(0.45);
            draw_planar_arm(p, lengths, q, red, Stroke::new(1.0, palette.singular));
            p.segment(Vec2::ZERO, t, Stroke::new(1.0, palette.singular));
            p.label(t, EVec2::new(0.0, -22.0), "no solution", palette.singular);
        }
    }
    let color = if matches!(ik, Planar2rIk::Unreachable) {
        palette.singular
    } else {
        palette.tip
    };
    p.disc(t, 7.0, Color32::TRANSPARENT, Stroke::new(2.0, color));
    p.segment(
        t - Vec2::new(0.0, 10.0 / p.pixels_per_unit()),
        t + Vec2::new(0.0, 10.0 / p.pixels_per_unit()),
        Stroke::new(1.0, color),
    );
    p.segment(
        t - Vec2::new(10.0 / p.pixels_per_unit(), 0.0),
        t + Vec2::new(10.0 / p.pixels_per_unit(), 0.0),
        Stroke::new(1.0, color),
    );
    p.label(t, EVec2::new(0.0, 20.0), "target", color);
    p.overlay_text(
        Align2::LEFT_TOP,
        "Drag or click to move the target · right-drag pans · ctrl + scroll zooms\n\
         green ring: the workspace · blue: the triangle r, α, β of the solid solution",
        palette.text,
    );
}

/// The triangle base–elbow–target of solution `q` with `r`, the angle `β` at the base and `α` at the
/// elbow.
fn draw_triangle(
    p: &Painter2d,
    lengths: [f64; 2],
    q: [f64; 2],
    tri: &ik::Planar2rTriangle,
    t: Vec2,
) {
    let stroke = Stroke::new(1.5, TRIANGLE);
    let elbow = planar_point(planar_joint_positions(&lengths, &q)[1]);
    p.segment(Vec2::ZERO, t, stroke);
    p.label(t * 0.5, EVec2::new(-12.0, -12.0), "r", TRIANGLE);
    let size = 0.22 * convert::f(lengths[0].min(lengths[1]).min(tri.r));
    // β at the base, from the line to the target to link 1 (θ₁ = atan2(y, x) − β for θ₂ > 0).
    let direction = convert::f(tri.direction);
    let beta = convert::f(tri.beta);
    arc(p, Vec2::ZERO, size, direction, -beta, stroke);
    let mid = direction - 0.5 * beta;
    p.label(
        Vec2::new(mid.cos(), mid.sin()) * size * 1.6,
        EVec2::ZERO,
        "β",
        TRIANGLE,
    );
    // α at the elbow, between the links (from the elbow towards the base and the target).
    let to_base = (-elbow).y.atan2((-elbow).x);
    let to_target = (t - elbow).y.atan2((t - elbow).x);
    let sweep = convert::f(wrap_to_pi(f64::from(to_target - to_base)));
    arc(p, elbow, size, to_base, sweep, stroke);
    let mid = to_base + 0.5 * sweep;
    p.label(
        elbow + Vec2::new(mid.cos(), mid.sin()) * size * 1.6,
        EVec2::ZERO,
        "α",
        TRIANGLE,
    );
}

// ---- 3D pieces shared by the elbow and numerical parts -------------------------------------------

/// Sliders for a pose `(x, y, z, roll, pitch, yaw)`; `true` if one changed.
fn pose_sliders(ui: &mut Ui, pose: &mut [f64; 6], position: &RangeInclusive<f64>) -> bool {
    ui.spacing_mut().slider_width = (ui.available_width() - 150.0).clamp(100.0, 240.0);
    let mut changed = false;
    for (i, (name, unit)) in [
        ("x", " m"),
        ("y", " m"),
        ("z", " m"),
        ("roll", "°"),
        ("pitch", "°"),
        ("yaw", "°"),
    ]
    .into_iter()
    .enumerate()
    {
        let range = if i < 3 {
            position.clone()
        } else {
            ANGLE_RANGE_DEG
        };
        changed |= ui
            .add(
                Slider::new(&mut pose[i], range)
                    .text(name)
                    .suffix(unit)
                    .max_decimals(3),
            )
            .changed();
    }
    ui.label(
        RichText::new("Orientation: R = Rz(yaw) Ry(pitch) Rx(roll), in the base frame {s}.")
            .small(),
    );
    changed
}

/// The target frame `d` with a draggable ball at its origin.
fn target_frame(scene: &mut Scene3d, pose: &[f64; 6], reach: f32, palette: &Palette) {
    let t = pose_matrix(pose);
    scene.triad(
        space::pose(&t),
        &TriadStyle {
            length: 0.2 * reach,
            name: "d".to_owned(),
            axis_labels: false,
            opacity: 1.0,
        },
    );
    scene.handle(
        TARGET_HANDLE,
        space::v3(&se3::parts(&t).1),
        0.035 * reach,
        palette.joint,
    );
}

/// Moves the origin of `pose` by a drag of the target handle, within `range`.
fn drag_target(
    pose: &mut [f64; 6],
    drag: Option<rbot_scene::view3d::PickDrag>,
    range: &RangeInclusive<f64>,
) {
    if let Some(d) = drag
        && d.id == TARGET_HANDLE
    {
        let delta = [d.world_delta.x, d.world_delta.y, d.world_delta.z];
        for (x, dx) in pose.iter_mut().zip(delta) {
            let moved = *x + f64::from(dx);
            if moved.is_finite() {
                *x = moved.clamp(*range.start(), *range.end());
            }
        }
    }
}

fn solid_style() -> RobotStyle {
    RobotStyle {
        axes: false,
        ..RobotStyle::default()
    }
}

fn ghost_style() -> RobotStyle {
    RobotStyle {
        link: GHOST_3D,
        axes: false,
        tool_frame: false,
        ..RobotStyle::default()
    }
}

// ---- The elbow manipulator ----------------------------------------------------------------------

impl InverseKinematics {
    fn elbow_intro(ui: &mut Ui) {
        ui.heading("The elbow manipulator: eight closed-form solutions");
        ui.label(
            "When the first two axes of a 6R arm meet at the shoulder c₀ and the last three meet at the \
             wrist centre c₅, the equation T(θ) = T_d splits into small geometric problems (the \
             Paden–Kahan subproblems). The wrist joints do not move c₅, and joints 1–2 do not move c₀, \
             so the distance from c₀ to where c₅ must go fixes the elbow θ₃ (subproblem 3). Then θ₁, θ₂ \
             swing the wrist centre into place (subproblem 2), θ₄, θ₅ point the last axis (subproblem 2) \
             and θ₆ turns about it (subproblem 1). Each of the first three steps has two answers in \
             general: up to 2 × 2 × 2 = 8 configurations reach the same pose.",
        );
    }

    fn elbow_controls(&mut self, ui: &mut Ui) {
        ui.label(
            RichText::new("Target pose T_d (drag its ball in the view, or set it here)").strong(),
        );
        pose_sliders(ui, &mut self.pose, &ELBOW_POSITION_RANGE);
        ui.horizontal_wrapped(|ui| {
            if ui.button("Default target").clicked() {
                self.pose = DEFAULT_ELBOW_POSE;
            }
            if ui
                .button("Out of reach")
                .on_hover_text("x = 1.1 m at shoulder height: farther than the arm reaches")
                .clicked()
            {
                self.pose = [1.1, 0.0, 0.4, 0.0, 0.0, 0.0];
            }
        });
    }

    fn elbow_solutions_ui(&mut self, ui: &mut Ui, ik: &Result<ElbowIk, String>) {
        let ik = match ik {
            Ok(ik) => ik,
            Err(e) => {
                notice_ui(ui, Notice::Error, e);
                return;
            }
        };
        let n = ik.solutions.len();
        egui::Grid::new("ik_elbow_values")
            .num_columns(2)
            .show(ui, |ui| {
                value_row(
                    ui,
                    "solutions",
                    &n.to_string(),
                    "How many closed-form solutions reach T_d (rbot_core::ik::elbow).",
                );
                value_row(
                    ui,
                    "δ = ‖g c₅ − c₀‖",
                    &format!("{} m", format::number(ik.delta, 4)),
                    "g = T_d M⁻¹ moves the wrist centre c₅ to g c₅; its distance from the shoulder c₀ is \
                     what subproblem 3 must produce with θ₃.",
                );
            });
        if let Some(reason) = ik.unreachable_reason() {
            notice_ui(
                ui,
                Notice::Error,
                &format!("No solution: this pose cannot be reached — {reason}."),
            );
            return;
        }
        let sel = self.selected.min(n.saturating_sub(1));
        ui.horizontal_wrapped(|ui| {
            ui.label("Draw solid:");
            for k in 0..n {
                if ui
                    .add(egui::Button::new((k + 1).to_string()).selected(k == sel))
                    .on_hover_text(format!("Draw solution {} solid", k + 1))
                    .clicked()
                {
                    self.selected = k;
                }
            }
        });
        ui.label(
            RichText::new(
                "θ₁ … θ₆ and the FK residual ‖T(θ) − T_d‖ (Frobenius norm) of each solution:",
            )
            .small(),
        );
        egui::Grid::new("ik_elbow_table")
            .num_columns(2)
            .show(ui, |ui| {
                for (k, s) in ik.solutions.iter().enumerate() {
                    let residual = format::residual(s.residual);
                    let relation = if residual.starts_with('<') { "" } else { "= " };
                    let mut text = format!(
                        "{}\n‖T(θ) − T_d‖ {relation}{residual}",
                        joint_text(&self.elbow_robot, &s.theta),
                    );
                    if !s.within_limits {
                        text.push_str("  (outside the joint limits)");
                    }
                    value_row(
                        ui,
                        &format!("solution {}", k + 1),
                        &text,
                        "The joint values in degrees, and how far their forward kinematics lands from T_d.",
                    );
                }
            });
        if let Some(s) = ik.solutions.get(sel) {
            Self::elbow_steps_ui(ui, sel, s);
        }
    }

    fn elbow_steps_ui(ui: &mut Ui, sel: usize, s: &ik::ElbowSolution) {
        egui::CollapsingHeader::new(format!("How solution {} was found", sel + 1))
            .id_salt("ik_elbow_steps")
            .default_open(true)
            .show(ui, |ui| {
                for step in &s.steps {
                    let joints: Vec<String> = step
                        .joints
                        .iter()
                        .map(|j| format!("θ{}", robot_view::subscript_digits(*j)))
                        .collect();
                    ui.label(format!(
                        "Subproblem {} for {} (answer {}):",
                        step.subproblem.number(),
                        joints.join(", "),
                        step.branch + 1
                    ));
                    ui.label(RichText::new(format!("    {}", step.equation)).monospace());
                }
                if !s.free_joints.is_empty() {
                    let free: Vec<String> = s.free_joints.iter().map(ToString::to_string).collect();
                    ui.label(format!(
                        "At this target joints {} are free (a continuum of solutions); they are shown at 0.",
                        free.join(", ")
                    ));
                }
            });
    }

    fn elbow_view(&mut self, ui: &mut Ui, size: EVec2, ik: &Result<ElbowIk, String>) {
        let palette = Palette::for_ui(ui);
        let robot = &self.elbow_robot;
        let reach = convert::f(robot_view::reach(robot));
        let mut scene = Scene3d::new();
        robot_view::ground_and_base_frame(&mut scene, &palette, robot);
        let mut count = 0;
        if let Ok(ik) = ik {
            count = ik.solutions.len();
            let sel = self.selected.min(count.saturating_sub(1));
            // Solutions whose joints sit at the same points (they differ by a half turn of the waist
            // with the shoulder mirrored, or by a flipped wrist) look alike: one label "1, 2" at
            // their elbow, and no ghost over the solid arm.
            let states: Vec<_> = ik
                .solutions
                .iter()
                .map(|s| kinematics::chain_state(robot, &s.theta).ok())
                .collect();
            let alike = |a: &kinematics::ChainState, b: &kinematics::ChainState| {
                a.joint_points
                    .iter()
                    .zip(&b.joint_points)
                    .all(|(p, q)| (p - q).norm() < 1e-6)
            };
            let solid = states.get(sel).and_then(Option::as_ref);
            let mut groups: Vec<(&kinematics::ChainState, Vec<usize>)> = Vec::new();
            for (k, state) in states.iter().enumerate() {
                let Some(state) = state else { continue };
                if k == sel {
                    robot_view::draw_robot(&mut scene, robot, state, &solid_style());
                } else if !solid.is_some_and(|s| alike(s, state)) {
                    robot_view::draw_robot(&mut scene, robot, state, &ghost_style());
                }
                match groups.iter_mut().find(|(g, _)| alike(g, state)) {
                    Some((_, ks)) => ks.push(k),
                    None => groups.push((state, vec![k])),
                }
            }
            for (state, ks) in &groups {
                let Some(elbow) = state.joint_points.get(2) else {
                    continue;
                };
                let text: Vec<String> = ks.iter().map(|k| (k + 1).to_string()).collect();
                let color = if ks.contains(&sel) {
                    palette.text
                } else {
                    palette.text.gamma_multiply(0.6)
                };
                scene.label(space::v3(elbow), &text.join(", "), color);
            }
            if count == 0
                && let Ok(home) = kinematics::chain_state(robot, &robot.zero())
            {
                robot_view::draw_robot(&mut scene, robot, &home, &ghost_style());
            }
            let c5 = space::v3(&ik.wrist_target);
            let c0 = space::v3(&ik.structure.c0);
            scene.sphere(c5, 0.018 * reach, palette.tip);
            scene.label(
                c5 + rbot_scene::glam::Vec3::Z * 0.05 * reach,
                "g c₅",
                palette.tip,
            );
            scene.dashed_line(c0, c5, palette.tip, 1.0, 0.03 * reach);
        }
        target_frame(&mut scene, &self.pose, reach, &palette);
        let home = self.elbow_home_camera();
        let mut camera = self.elbow_camera.unwrap_or(home);
        let view = Viewport3d::new("ik_elbow_view", &mut camera, home)
            .size(size)
            .label(format!(
                "3D view: the elbow manipulator, {count} solutions to the target frame d"
            ))
            .show(ui, &scene);
        if view.camera_changed {
            self.elbow_camera = if camera == home { None } else { Some(camera) };
        }
        drag_target(&mut self.pose, view.drag, &ELBOW_POSITION_RANGE);
        ui.label(
            RichText::new(
                "Solid: the selected solution; faint: the others. Solutions that differ only by a half \
                 turn of the waist (shoulder mirrored) or a flipped wrist put every joint at the same \
                 point: they share a label at the elbow. d: the target frame (drag its yellow ball); \
                 white ball: g c₅, where the wrist centre must go.",
            )
            .weak(),
        );
    }
}

// ---- Numerical inverse kinematics ---------------------------------------------------------------

/// A twist `[ω; v]` written with three significant digits per entry, `v` on a second line.
fn twist_text(v: &nalgebra::Vector6<f64>) -> String {
    let part = |r: std::ops::Range<usize>| {
        r.map(|i| format::number(v[i], 3))
            .collect::<Vec<_>>()
            .join(", ")
    };
    format!("[{};\n {}]", part(0..3), part(3..6))
}

impl InverseKinematics {
    fn numerical_intro(ui: &mut Ui) {
        ui.heading("Numerical inverse kinematics, one iterate at a time");
        ui.label(format!(
            "For a general arm, solve T(θ) = T_d by iteration. At the guess θᵏ the error twist \
             V_b = log(T(θᵏ)⁻¹ T_d) is the body twist that would carry the tool onto the target in unit \
             time; it is written V = [ω; v], angular part first, as everywhere in rbot. Newton–Raphson \
             (the book form, Modern Robotics §6.2) steps Δθ = J_b⁺ V_b with the pseudo-inverse of the \
             body Jacobian. Damped least squares steps Δθ = J_bᵀ(J_b J_bᵀ + λ² I)⁻¹ V_b: bounded near \
             singularities, slower close to the answer; here its steps are also at most 0.5 long and \
             the joints are kept within their limits. Both stop when ‖ω‖ ≤ 10⁻⁶ rad and ‖v‖ ≤ 10⁻⁶ m, \
             or after {MAX_ITERATIONS} iterations."
        ));
    }

    fn numerical_controls(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            let mut current = Some(self.preset);
            if robot_view::preset_picker(ui, "ik_robot", &mut current, None)
                && let Some(p) = current
            {
                self.set_preset(p);
            }
        });
        if self.robot.dof() < 6 {
            ui.label(
                RichText::new(format!(
                    "{} has {} joints, fewer than the six numbers of a pose: most target frames cannot be \
                     reached exactly.",
                    self.robot.name(),
                    self.robot.dof()
                ))
                .small(),
            );
        }
        ui.horizontal_wrapped(|ui| {
            ui.label("Method:");
            for m in [Method::NewtonRaphson, Method::DampedLeastSquares] {
                ui.selectable_value(&mut self.method, m, m.label());
            }
        });
        if self.method == Method::DampedLeastSquares {
            ui.add(
                Slider::new(&mut self.lambda, LAMBDA_RANGE)
                    .logarithmic(true)
                    .text("λ")
                    .max_decimals(4),
            )
            .on_hover_text(
                "The damping: larger λ gives shorter, safer steps and slower convergence.",
            );
        }
    }

    fn stepping_ui(&mut self, ui: &mut Ui) {
        let run = self.ensure_run();
        let last = run.as_ref().as_ref().map_or(0, IkRun::iterations);
        ui.horizontal_wrapped(|ui| {
            if ui
                .add_enabled(self.revealed < last, egui::Button::new("Step"))
                .on_hover_text("Record the next iterate and show it")
                .clicked()
            {
                self.step_once();
            }
            if ui
                .add_enabled(self.revealed < last, egui::Button::new("Run to end"))
                .on_hover_text("Record every iterate until the solver stops")
                .clicked()
            {
                self.run_to_end();
            }
            if ui
                .button("Reset")
                .on_hover_text("Back to the start θ⁰")
                .clicked()
            {
                self.restart();
            }
        });
        let mut k = self.shown.min(self.revealed);
        if ui
            .add(Slider::new(&mut k, 0..=self.revealed).text("shown iterate"))
            .changed()
        {
            self.shown = k;
        }
        let Ok(run) = run.as_ref() else {
            return;
        };
        let Some(it) = run.iterates.get(self.shown.min(last)) else {
            return;
        };
        ui.label(
            RichText::new(
                "At this iterate: the error twist V_b = [ω; v], angular part ω first (rad), then v (m).",
            )
            .small(),
        );
        egui::Grid::new("ik_iterate").num_columns(2).show(ui, |ui| {
            value_row(
                ui,
                "iterate k",
                &self.shown.min(last).to_string(),
                "0 is the start θ⁰.",
            );
            value_row(
                ui,
                "V = [ω; v]",
                &twist_text(&it.error_twist),
                "The body error twist V_b = log(T(θᵏ)⁻¹ T_d): ω in rad, then v in m.",
            );
            value_row(
                ui,
                "‖ω‖ (rad)",
                &format::number(it.error_angular, 3),
                "The angular error.",
            );
            value_row(
                ui,
                "‖v‖ (m)",
                &format::number(it.error_linear, 3),
                "The linear error.",
            );
            value_row(
                ui,
                "Δθ",
                &joint_text(&self.robot, &it.step),
                "The step taken from this iterate (zero at the last one).",
            );
            value_row(
                ui,
                "θᵏ",
                &joint_text(&self.robot, &it.theta),
                "The joint values of this iterate.",
            );
        });
        if self.shown > 0
            && ui
                .button("Start from the shown iterate")
                .on_hover_text("Copy θᵏ into the start (angles wrapped into the joint ranges)")
                .clicked()
        {
            let theta = ik::normalize_angles(&self.robot, &it.theta);
            let clamped = DVector::from_iterator(
                theta.len(),
                theta.iter().enumerate().map(|(i, &x)| {
                    let (lo, hi) = self.robot.slider_range(i);
                    x.clamp(lo, hi)
                }),
            );
            self.start = clamped;
        }
    }

    fn numerical_inputs_ui(&mut self, ui: &mut Ui) {
        ui.label(
            RichText::new("Target frame T_d (drag its ball in the view, or set it here)").strong(),
        );
        pose_sliders(ui, &mut self.goal, &GOAL_POSITION_RANGE);
        if ui.button("Default target").clicked() {
            self.goal = default_goal(self.preset, &self.robot);
        }
        egui::CollapsingHeader::new("Start θ⁰: the joint values the iteration starts from")
            .id_salt("ik_start")
            .default_open(true)
            .show(ui, |ui| {
                robot_view::joint_sliders(ui, &self.robot, &mut self.start, None);
                if ui.button("Default start").clicked() {
                    self.start = default_start(&self.robot);
                }
            });
    }

    fn status_ui(&mut self, ui: &mut Ui) {
        let run = self.ensure_run();
        match run.as_ref() {
            Err(e) => {
                notice_ui(ui, Notice::Error, e);
            }
            Ok(run) if self.revealed < run.iterations() => {
                notice_ui(
                    ui,
                    Notice::Info,
                    &format!(
                        "Iterate {} shown; iterates 0 to {} recorded so far. Step for the next one, or \
                         Run to end.",
                        self.shown, self.revealed
                    ),
                );
            }
            Ok(run) => {
                let kind = if run.converged {
                    Notice::Info
                } else {
                    Notice::Error
                };
                notice_ui(ui, kind, &stop_text(run));
            }
        }
    }

    fn plot_ui(&mut self, ui: &mut Ui, height: f32) {
        let run = self.ensure_run();
        let Ok(run) = run.as_ref() else {
            return;
        };
        let upto = self.revealed.min(run.iterations());
        let series = |f: fn(&ik::IkIterate) -> f64| -> Vec<[f64; 2]> {
            run.iterates[..=upto]
                .iter()
                .enumerate()
                .map(|(k, it)| [k as f64, f(it).max(1e-16).log10()])
                .collect()
        };
        let w = series(|it| it.error_angular);
        let v = series(|it| it.error_linear);
        let shown = self.shown.min(upto);
        let palette = Palette::for_ui(ui);
        let current: Vec<[f64; 2]> = [&w, &v]
            .iter()
            .filter_map(|s| s.get(shown).copied())
            .collect();
        Plot::new("ik_errors")
            .height(height)
            .legend(Legend::default().position(Corner::LeftBottom))
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .allow_double_click_reset(false)
            .include_x(0.0)
            .include_x(upto.max(5) as f64)
            .include_y(-8.0)
            .include_y(1.0)
            .x_axis_label("iteration k")
            .y_axis_label("log₁₀ of the error")
            .show(ui, |plot_ui| {
                plot_ui.line(
                    Line::new("log₁₀ ‖ω‖ (rad)", PlotPoints::from(w))
                        .color(palette.velocity)
                        .width(2.0),
                );
                plot_ui.line(
                    Line::new("log₁₀ ‖v‖ (m)", PlotPoints::from(v))
                        .color(palette.force)
                        .width(2.0),
                );
                plot_ui.hline(HLine::new("tolerance 10⁻⁶", -6.0).color(palette.workspace));
                plot_ui.vline(VLine::new("", shown as f64).color(palette.joint));
                plot_ui.points(Points::new("", current).radius(4.0).color(palette.joint));
            });
    }

    fn numerical_view(&mut self, ui: &mut Ui, size: EVec2) {
        let run = self.ensure_run();
        let palette = Palette::for_ui(ui);
        let robot = &self.robot;
        let reach = convert::f(robot_view::reach(robot));
        let mut scene = Scene3d::new();
        robot_view::ground_and_base_frame(&mut scene, &palette, robot);
        let mut k = 0;
        if let Ok(run) = run.as_ref() {
            k = self.shown.min(run.iterations());
            if k > 0
                && let Ok(state) = kinematics::chain_state(robot, &run.iterates[0].theta)
            {
                robot_view::draw_robot(&mut scene, robot, &state, &ghost_style());
            }
            if let Some(it) = run.iterates.get(k)
                && let Ok(state) = kinematics::chain_state(robot, &it.theta)
            {
                robot_view::draw_robot(&mut scene, robot, &state, &solid_style());
            }
            let path: Vec<_> = run.iterates[..=self.revealed.min(run.iterations())]
                .iter()
                .filter_map(|it| kinematics::fk_space(robot, &it.theta).ok())
                .map(|t| space::v3(&se3::parts(&t).1))
                .collect();
            scene.polyline(&path, palette.joint, 1.5);
        }
        target_frame(&mut scene, &self.goal, reach, &palette);
        let home = self.numerical_home_camera();
        let mut camera = self.numerical_camera.unwrap_or(home);
        let view = Viewport3d::new("ik_numerical_view", &mut camera, home)
            .size(size)
            .label(format!(
                "3D view: {} at iterate {k}, and the target frame d",
                robot.name()
            ))
            .show(ui, &scene);
        if view.camera_changed {
            self.numerical_camera = if camera == home { None } else { Some(camera) };
        }
        drag_target(&mut self.goal, view.drag, &GOAL_POSITION_RANGE);
        ui.label(
            RichText::new(
                "Solid: the arm at the shown iterate; faint: at the start θ⁰; yellow line: the tool's path \
                 over the recorded iterates; d: the target frame (drag its ball).",
            )
            .weak(),
        );
    }
}

// ---- Layout and the Lesson trait ----------------------------------------------------------------

impl InverseKinematics {
    fn side_ui(&mut self, ui: &mut Ui, narrow: Option<f32>) {
        self.mode_tabs(ui);
        ui.separator();
        let view_size = narrow.map(|w| EVec2::new(w, (0.85 * w).clamp(260.0, 460.0)));
        match self.mode {
            Mode::Planar2r => {
                Self::planar_intro(ui);
                ui.separator();
                self.planar_controls(ui);
                if let Some(size) = view_size {
                    self.planar_view(ui, size);
                }
                ui.separator();
                self.planar_values(ui);
                self.planar_formulas(ui);
                ui.separator();
                self.exercises_ui(ui);
            }
            Mode::Elbow => {
                Self::elbow_intro(ui);
                ui.separator();
                self.elbow_controls(ui);
                let ik = self.elbow_solutions();
                if let Some(size) = view_size {
                    self.elbow_view(ui, size, &ik);
                }
                ui.separator();
                self.elbow_solutions_ui(ui, &ik);
            }
            Mode::Numerical => {
                Self::numerical_intro(ui);
                ui.separator();
                self.numerical_controls(ui);
                ui.separator();
                self.stepping_ui(ui);
                if let Some(size) = view_size {
                    self.numerical_view(ui, size);
                    self.status_ui(ui);
                    self.plot_ui(ui, 170.0);
                }
                ui.separator();
                self.numerical_inputs_ui(ui);
            }
        }
    }

    fn main_ui(&mut self, ui: &mut Ui) {
        let avail = ui.available_size();
        match self.mode {
            Mode::Planar2r => self.planar_view(ui, avail),
            Mode::Elbow => {
                let ik = self.elbow_solutions();
                self.elbow_view(ui, avail - EVec2::new(0.0, 80.0), &ik);
            }
            Mode::Numerical => {
                let plot = 180.0;
                let size = EVec2::new(avail.x, (avail.y - plot - 130.0).max(200.0));
                self.numerical_view(ui, size);
                self.status_ui(ui);
                self.plot_ui(ui, plot);
            }
        }
    }
}

impl Lesson for InverseKinematics {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Inverse kinematics"
    }

    fn chapter(&self) -> Chapter {
        Chapter::ManipulatorKinematics
    }

    fn summary(&self) -> &'static str {
        "From a pose back to joint values: the 2R arm's two solutions (or one, none, infinitely many), the \
         elbow manipulator's eight from the Paden–Kahan subproblems, and Newton–Raphson or damped least \
         squares stepped iterate by iterate."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "ik",
            &SidePanel::within(470.0, 360.0..=620.0),
            |l, ui| l.side_ui(ui, None),
            |l, ui, ()| l.main_ui(ui),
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
            "mode",
            "l",
            "target",
            "view",
            "pose",
            "sol",
            robot_view::ROBOT_KEY,
            robot_view::JOINTS_KEY,
            "goal",
            "method",
            "lambda",
            "iter",
            SEED_KEY,
            space::CAMERA_KEY,
        ]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        let d = Self::default();
        let mut out = Vec::new();
        let mut push = |k: &str, v: String| out.push((k.to_owned(), v));
        if self.mode != d.mode {
            push("mode", self.mode.param().to_owned());
        }
        let lengths = format_list(self.lengths, 3);
        if lengths != format_list(d.lengths, 3) {
            push("l", lengths);
        }
        let target = format_list(self.target, 3);
        if target != format_list(d.target, 3) {
            push("target", target);
        }
        if let Some(c) = self.view {
            // Six decimals write every f32 camera value so that it reads back unchanged.
            let values = [
                f64::from(c.center.x),
                f64::from(c.center.y),
                f64::from(c.half_extent),
            ];
            push("view", format_list(values, 6));
        }
        if pose_param(&self.pose) != pose_param(&d.pose) {
            push("pose", pose_param(&self.pose));
        }
        if self.selected != 0 {
            push("sol", (self.selected + 1).to_string());
        }
        if self.preset != d.preset {
            push(robot_view::ROBOT_KEY, self.preset.id().to_owned());
        }
        let q = robot_view::joints_to_param(&self.robot, &self.start);
        if q != robot_view::joints_to_param(&self.robot, &default_start(&self.robot)) {
            push(robot_view::JOINTS_KEY, q);
        }
        if pose_param(&self.goal) != pose_param(&default_goal(self.preset, &self.robot)) {
            push("goal", pose_param(&self.goal));
        }
        if self.method != d.method {
            push("method", self.method.param().to_owned());
        }
        if format_number(self.lambda, 6) != format_number(d.lambda, 6) {
            push("lambda", format_number(self.lambda, 6));
        }
        if self.shown != 0 {
            push("iter", self.shown.to_string());
        }
        if self.seed != d.seed {
            push(SEED_KEY, self.seed.to_string());
        }
        match self.mode {
            Mode::Elbow => {
                if let Some(c) = &self.elbow_camera {
                    space::push_camera(&mut out, c, &self.elbow_home_camera());
                }
            }
            Mode::Numerical => {
                if let Some(c) = &self.numerical_camera {
                    space::push_camera(&mut out, c, &self.numerical_home_camera());
                }
            }
            Mode::Planar2r => {}
        }
        out
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(v) = query.get("mode") {
            match Mode::from_param(v.trim()) {
                Some(m) => self.mode = m,
                None => issues.push(ParamIssue::new("mode", v, "must be 2r, elbow or numerical")),
            }
        }
        self.apply_planar_query(query, &mut issues);
        self.apply_elbow_query(query, &mut issues);
        self.apply_numerical_query(query, &mut issues);
        space::read_seed(query, &mut self.seed, &mut issues);
        match self.mode {
            Mode::Elbow => {
                let home = self.elbow_home_camera();
                self.elbow_camera = space::read_moved_camera(query, &home, &mut issues);
            }
            Mode::Numerical => {
                let home = self.numerical_home_camera();
                self.numerical_camera = space::read_moved_camera(query, &home, &mut issues);
            }
            Mode::Planar2r => {
                if let Some(v) = query.get(space::CAMERA_KEY) {
                    issues.push(ParamIssue::new(
                        space::CAMERA_KEY,
                        v,
                        "the 3D camera belongs to mode=elbow or mode=numerical; the 2R view's camera is view=",
                    ));
                }
            }
        }
        issues
    }
}

impl InverseKinematics {
    fn apply_planar_query(&mut self, query: &Query, issues: &mut Vec<ParamIssue>) {
        if let Some(l) = read_list(
            query,
            "l",
            2,
            LENGTH_RANGE,
            "link lengths l1, l2 (m)",
            issues,
        ) {
            self.lengths = [l[0], l[1]];
        }
        if let Some(t) = read_list(
            query,
            "target",
            2,
            TARGET_RANGE,
            "the 2R target x, y (m)",
            issues,
        ) {
            self.target = [t[0], t[1]];
        }
        if let Some(v) = query.get("view") {
            // Centre and zoom are clamped to what the camera allows (never rejected for being big),
            // so that every link the app writes is read back.
            match parse_list(v, 3, -1e9..=1e9) {
                Ok(c) if c[2] > 0.0 => {
                    self.view = Some(Camera2d::new(convert::vec2(c[0], c[1]), convert::f(c[2])));
                }
                Ok(_) => issues.push(ParamIssue::new(
                    "view",
                    v,
                    "the half extent (third number) must be positive",
                )),
                Err(e) => issues.push(ParamIssue::new(
                    "view",
                    v,
                    format!("the 2D view's centre x, y and half extent: {e}"),
                )),
            }
        }
    }

    fn apply_elbow_query(&mut self, query: &Query, issues: &mut Vec<ParamIssue>) {
        if let Some(v) = query.get("pose") {
            match parse_pose(v, &ELBOW_POSITION_RANGE) {
                Ok(p) => self.pose = p,
                Err(e) => issues.push(ParamIssue::new("pose", v, e)),
            }
        }
        if let Some(v) = query.get("sol") {
            match v.trim().parse::<usize>() {
                Ok(k) if (1..=MAX_ELBOW_SOLUTIONS).contains(&k) => self.selected = k - 1,
                _ => issues.push(ParamIssue::new(
                    "sol",
                    v,
                    format!(
                        "the solution shown must be a whole number from 1 to {MAX_ELBOW_SOLUTIONS}"
                    ),
                )),
            }
        }
    }

    fn apply_numerical_query(&mut self, query: &Query, issues: &mut Vec<ParamIssue>) {
        if let Some(p) = robot_view::read_robot(query, issues) {
            self.set_preset(p);
        }
        robot_view::read_joints(query, &self.robot, &mut self.start, issues);
        if let Some(v) = query.get("goal") {
            match parse_pose(v, &GOAL_POSITION_RANGE) {
                Ok(p) => self.goal = p,
                Err(e) => issues.push(ParamIssue::new("goal", v, e)),
            }
        }
        if let Some(v) = query.get("method") {
            match v.trim() {
                "nr" => self.method = Method::NewtonRaphson,
                "dls" => self.method = Method::DampedLeastSquares,
                _ => issues.push(ParamIssue::new("method", v, "must be nr or dls")),
            }
        }
        read_number(
            query,
            "lambda",
            LAMBDA_RANGE,
            "the damping λ",
            &mut self.lambda,
            issues,
        );
        let last = self.last_iterate();
        if let Some(v) = query.get("iter") {
            match v.trim().parse::<usize>() {
                Ok(k) if k <= MAX_ITERATIONS => {
                    self.shown = k.min(last);
                    self.revealed = self.shown;
                }
                _ => issues.push(ParamIssue::new(
                    "iter",
                    v,
                    format!("the iterate shown must be a whole number from 0 to {MAX_ITERATIONS}"),
                )),
            }
        }
    }
}
