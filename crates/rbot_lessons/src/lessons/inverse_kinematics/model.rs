//! What the lesson computes from `rbot_core`, with no egui: the part shown and the numerical method,
//! target poses as transforms, the texts of results (joint values, solution counts, why a 2R target
//! is out of reach, the solver's verdict), the default start and target of the numerical solvers,
//! and the solving itself — the 2R and elbow solutions, and the numerical run, kept until its inputs
//! change.

use std::sync::Arc;

use nalgebra::{DVector, Matrix4, Vector3};
use rbot_core::ik::{
    self, DlsOptions, ElbowIk, IkOptions, IkRun, Planar2rIk, StopReason, planar_2r,
};
use rbot_core::kinematics;
use rbot_core::robot::presets::Preset;
use rbot_core::robot::{JointKind, Robot};
use rbot_core::rotation::{EulerOrder, euler_to_matrix, matrix_to_euler};
use rbot_core::se3;

use super::{GOAL_POSITION_RANGE, InverseKinematics, MAX_ITERATIONS, UR5_GOAL};
use crate::format;
use crate::robot_view;
use crate::url_state::format_number;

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
pub(super) fn deg(rad: f64) -> String {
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
pub(super) fn metres(x: f64) -> String {
    format!("{} m", format::fixed(x, 3).trim())
}

pub(super) fn round_to(x: f64, decimals: i32) -> f64 {
    let s = 10_f64.powi(decimals);
    (x * s).round() / s
}

/// What a numerical run depends on, compared bit for bit to know when to solve again.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) struct RunKey {
    preset: Preset,
    start: Vec<u64>,
    goal: [u64; 6],
    method: Method,
    lambda: u64,
}

/// The default start of the numerical solvers: [`robot_view::bent_pose`] (every joint bent a
/// little, within the limits).
pub fn default_start(robot: &Robot) -> DVector<f64> {
    robot_view::bent_pose(robot)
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
    /// The 2R solutions of the current target, from `rbot_core`.
    pub fn planar_solutions(&self) -> Planar2rIk {
        let ([l1, l2], [x, y]) = (self.lengths, self.target);
        planar_2r(l1, l2, x, y)
    }

    /// Every closed-form solution of the elbow manipulator for the current target.
    ///
    /// # Errors
    /// `rbot_core`'s error in words (the sliders cannot produce one).
    pub fn elbow_solutions(&self) -> Result<ElbowIk, String> {
        ik::elbow(&self.elbow_robot, &pose_matrix(&self.pose)).map_err(|e| e.to_string())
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
    pub(super) fn ensure_run(&mut self) -> Arc<Result<IkRun, String>> {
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
            self.playback.rewind();
        }
        run
    }

    pub(super) fn last_iterate(&mut self) -> usize {
        self.ensure_run()
            .as_ref()
            .as_ref()
            .map_or(0, IkRun::iterations)
    }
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
