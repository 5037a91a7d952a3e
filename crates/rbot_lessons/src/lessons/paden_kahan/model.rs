//! What the lesson computes with [`rbot_core::ik`]: the modes, the subproblems' inputs and their
//! solutions, the elbow manipulator's walk-through (how far it can go for a target), and why a
//! subproblem has no solution, in words.

use nalgebra::{Matrix4, Vector3};
use rbot_core::ik::{self, ElbowIk, IkError, Infeasible, Subproblem1, Subproblem2, Subproblem3};
use rbot_core::robot::Robot;
use rbot_core::rotation::{EulerOrder, euler_to_matrix};
use rbot_core::se3;

use super::{POINT_LIMIT, PadenKahan, STEP_JOINTS, STEPS};
use crate::format;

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
    pub(super) fn input_index(self) -> Option<usize> {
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

    pub(super) fn axis1_v(&self) -> Vector3<f64> {
        Vector3::from(self.axis1)
    }

    pub(super) fn axis2_v(&self) -> Vector3<f64> {
        Vector3::from(self.axis2)
    }

    pub(super) fn p_v(&self) -> Vector3<f64> {
        Vector3::from(self.p)
    }

    pub(super) fn q_v(&self) -> Vector3<f64> {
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

/// The step (1 … 4) of the elbow solution that solves `joint` (1-based).
pub fn step_of_joint(joint: usize) -> usize {
    STEP_JOINTS
        .iter()
        .position(|js| js.contains(&joint))
        .map_or(1, |i| i + 1)
}

/// A joint list in words: "joint 3", "joints 1 and 2".
pub(super) fn joints_text(joints: &[usize]) -> String {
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

/// Where the walk-through can go for a target: the solutions and, when there are none, the step
/// that fails and why.
pub(super) struct Walk {
    pub(super) ik: Result<ElbowIk, IkError>,
    /// The last step that can be shown.
    pub(super) last_step: usize,
}

impl Walk {
    pub(super) fn new(robot: &Robot, target: &Matrix4<f64>) -> Self {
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

    pub(super) fn solutions(&self) -> usize {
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
        self.seed.get()
    }

    pub(super) fn walk(&self) -> Walk {
        Walk::new(&self.robot, &self.target())
    }

    pub(super) fn step_within(&self, walk: &Walk) -> usize {
        self.step.clamp(1, walk.last_step)
    }

    pub(super) fn branch_within(&self, walk: &Walk) -> usize {
        self.branch.min(walk.solutions().saturating_sub(1))
    }

    pub(super) fn set_mode(&mut self, mode: Mode) {
        if mode != self.mode {
            self.mode = mode;
            self.camera = None;
        }
    }
}

pub(super) fn round3(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}

pub(super) fn clamp_point(x: &Vector3<f64>) -> [f64; 3] {
    [0, 1, 2].map(|k| x[k].clamp(-POINT_LIMIT, POINT_LIMIT))
}

/// Step 1 of the elbow solution (subproblem 3 for joint 3), recomputed from the solver's structure:
/// the same call [`rbot_core::ik::elbow`] makes, for drawing a step that has no solution.
pub(super) fn elbow_step1(ik: &ElbowIk) -> Result<Subproblem3, IkError> {
    let s = &ik.structure;
    ik::subproblem3(&s.omegas[2], &s.points[2], &s.c5, &s.c0, ik.delta)
}
