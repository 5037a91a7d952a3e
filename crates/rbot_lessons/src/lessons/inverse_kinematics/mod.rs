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
//!
//! The folder:
//! - `model.rs`: the parts and methods, poses, the texts of results, the default start and target,
//!   and the solving: the 2R and elbow solutions, the numerical run (cached until its inputs change);
//! - `state.rs`: the URL state (`query_pairs` / `read_query`) and the pose parameter;
//! - `planar.rs`: the 2R part: its controls, values and formulas, and the 2D view;
//! - `target.rs`: what the elbow and numerical parts share: the pose sliders, the target frame `d`
//!   with its draggable ball, the arm styles and the 3D home cameras;
//! - `elbow.rs`: the elbow part: its controls, the table of solutions and the 3D view;
//! - `numerical.rs`: the numerical part: its controls, the iterate-by-iterate stepping (a
//!   [`Playback`] over the run's iterates), the errors plot and the 3D view;
//! - `exercise.rs`: the two seeded 2R exercises and their UI.

mod elbow;
mod exercise;
mod model;
mod numerical;
mod planar;
mod state;
mod target;

use std::ops::RangeInclusive;
use std::sync::Arc;

use egui::{Ui, Vec2 as EVec2};
use nalgebra::DVector;
use rbot_core::ik::IkRun;
use rbot_core::robot::Robot;
use rbot_core::robot::presets::Preset;
use rbot_scene::Camera2d;
use rbot_scene::view3d::OrbitCamera;

use crate::exercise::{ExerciseSeed, ExerciseState};
use crate::layout::{self, SidePanel};
use crate::playback::Playback;
use crate::robot_view;
use crate::space::{self, SEED_KEY};
use crate::url_state::{ParamIssue, Query};
use crate::{Chapter, Lesson};

pub use exercise::{AnglesExercise, CountExercise};
use model::RunKey;
pub use model::{
    Method, Mode, default_goal, default_start, joint_text, pose_from_matrix, pose_matrix,
    solution_count_text, stop_text, unreachable_reason,
};
pub use state::parse_pose;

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
/// The playback's speed (unused: the run is stepped by hand, without Play).
const ITERATES_PER_SECOND: f64 = 10.0;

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
    /// The iterate shown: the play head over the run's iterates (the start θ⁰ is iterate 0).
    playback: Playback,
    run: Option<(RunKey, Arc<Result<IkRun, String>>)>,
    numerical_camera: Option<OrbitCamera>,
    // Exercises.
    seed: ExerciseSeed,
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
            playback: Playback::new(0, ITERATES_PER_SECOND),
            run: None,
            numerical_camera: None,
            seed: ExerciseSeed::new(DEFAULT_SEED),
            exercises: Default::default(),
        }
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

    /// The elbow manipulator's target `(x, y, z, roll, pitch, yaw)`.
    pub fn elbow_pose(&self) -> [f64; 6] {
        self.pose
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
}

// ---- Layout and the Lesson trait ----------------------------------------------------------------

impl InverseKinematics {
    fn mode_tabs(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            for m in Mode::ALL {
                ui.selectable_value(&mut self.mode, m, m.label());
            }
        });
    }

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
        self.query_pairs()
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        self.read_query(query)
    }
}
