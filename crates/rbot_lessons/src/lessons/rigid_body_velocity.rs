//! Lesson `rigid_body_velocity`: a body moves with a constant twist (set in the body frame or in the
//! space frame) from a start pose `T0`; the lesson shows the spatial twist `V_s = Ad_T V_b` next to
//! the body twist `V_b`, the 6 × 6 adjoint `Ad_T = [[R, 0], [[p]R, R]]` (twists in `[ω; v]` order),
//! the angular velocities `[ω_s] = dR/dt Rᵀ` and `[ω_b] = Rᵀ dR/dt` recovered from finite differences
//! of `T(t)`, and the velocity `ṗ = ω_s × p + v_s` of a point the student picks on the body
//! (homework 12 and 13 of the notes; errata (3.7.11)–(3.7.13)).
//!
//! URL parameters (defaults are left out):
//! - `frame=body|space` which twist is held constant, `w=x,y,z` its angular part (rad/s, each within
//!   ±2), `v=x,y,z` its linear part (m/s, each within ±2);
//! - `axis=x,y,z` (each within ±10) and `angle=` (degrees, −360 to 360) the rotation of `T0`,
//!   `p0=x,y,z` its translation (m, each within ±3);
//! - `t=` the time in seconds (0 to 8), `pt=x,y,z` the picked point in body coordinates (m, ±3);
//! - `seed=` the exercise instance (whole number 0 to 10⁹), `cam=` the 3D camera (only when moved).
//!
//! Playing is not written to the URL: a link opens paused at its time `t`.

use std::ops::RangeInclusive;

use egui::{RichText, Slider, Ui, Vec2 as EVec2};
use nalgebra::{Matrix3, Matrix4, Vector3, Vector6};
use rbot_core::{errata, se3, so3, velocity};
use rbot_scene::glam::Vec3;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{OrbitCamera, PickId, Scene3d, TriadStyle, Viewport3d};

use crate::exercise::{ExerciseState, Feedback, list_exercise_ui, parse_numbers};
use crate::format::{self, compact};
use crate::layout::{self, SidePanel};
use crate::space::{
    self, SEED_KEY, SplitMix64, ground_and_world_frame, matrix_grid, v3, vector_edit, vector_text,
};
use crate::url_state::{ParamIssue, Query, format_list, format_number, read_number, read_vec3};
use crate::widgets::{Notice, notice_ui, value_row};
use crate::{Chapter, Lesson};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "rigid_body_velocity";

/// Largest absolute component of the twist sliders (rad/s and m/s).
pub const TWIST_LIMIT: f64 = 2.0;
/// Largest absolute component of the rotation axis of `T0`.
pub const AXIS_LIMIT: f64 = 10.0;
/// Allowed rotation angles of `T0`, degrees.
pub const ANGLE_RANGE_DEG: RangeInclusive<f64> = -360.0..=360.0;
/// Largest absolute coordinate of the translation of `T0` and of the picked point (m).
pub const POSITION_LIMIT: f64 = 3.0;
/// The time range of the motion (s).
pub const TIME_RANGE: RangeInclusive<f64> = 0.0..=8.0;
/// Step of the central finite differences of `T(t)` (s).
pub const FD_STEP: f64 = 1e-5;
/// Tolerance on each typed component of an exercise answer.
pub const ANSWER_TOL: f64 = 0.01;
/// Tolerance of the live errata checks: above rounding (≈1e-15).
const ERRATA_TOL: f64 = 1e-9;
/// The handle of the picked point in the 3D view.
const POINT_HANDLE: PickId = PickId(1);
/// Half extents of the drawn body (m); the default picked point is a corner.
const BODY_HALF: [f64; 3] = [0.3, 0.2, 0.1];
/// Samples of the drawn trajectory of the point.
const PATH_SAMPLES: usize = 160;
/// The seed of a first visit.
const DEFAULT_SEED: u64 = 1;

/// Which twist the sliders hold constant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TwistFrame {
    /// `V_b` is constant: `T(t) = T0 e^{[V_b] t}`.
    Body,
    /// `V_s` is constant: `T(t) = e^{[V_s] t} T0`.
    Space,
}

impl TwistFrame {
    fn slug(self) -> &'static str {
        match self {
            Self::Body => "body",
            Self::Space => "space",
        }
    }
}

fn home_camera() -> OrbitCamera {
    OrbitCamera::new(
        Vec3::new(0.6, 0.2, 0.5),
        4.2,
        40_f32.to_radians(),
        28_f32.to_radians(),
    )
}

/// The lesson state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct RigidBodyVelocity {
    frame: TwistFrame,
    omega: [f64; 3],
    vel: [f64; 3],
    axis: [f64; 3],
    angle_deg: f64,
    p0: [f64; 3],
    t: f64,
    playing: bool,
    point: [f64; 3],
    camera: OrbitCamera,
    seed: u64,
    ex_twist: ExerciseState,
    ex_speed: ExerciseState,
}

impl Default for RigidBodyVelocity {
    fn default() -> Self {
        Self {
            frame: TwistFrame::Body,
            omega: [0.0, 0.0, 0.6],
            vel: [0.4, 0.0, 0.1],
            axis: [1.0, 0.0, 0.0],
            angle_deg: 30.0,
            p0: [0.5, -0.5, 0.4],
            t: 2.0,
            playing: false,
            point: BODY_HALF,
            camera: home_camera(),
            seed: DEFAULT_SEED,
            ex_twist: ExerciseState::default(),
            ex_speed: ExerciseState::default(),
        }
    }
}

/// Everything shown at the current time, from `rbot_core`.
#[derive(Clone, Debug)]
pub struct Report {
    /// `T(t)`.
    pub t: Matrix4<f64>,
    /// `V_s` at `t`.
    pub spatial: Vector6<f64>,
    /// `V_b` at `t`.
    pub body: Vector6<f64>,
    /// `Ad_{T(t)}`.
    pub adjoint: nalgebra::Matrix6<f64>,
    /// `dT/dt` by central finite differences.
    pub t_dot_fd: Matrix4<f64>,
    /// `ω_s = (dR/dt Rᵀ)^∨` from the finite differences.
    pub omega_s_fd: Result<Vector3<f64>, velocity::VelocityError>,
    /// `ω_b = (Rᵀ dR/dt)^∨` from the finite differences.
    pub omega_b_fd: Result<Vector3<f64>, velocity::VelocityError>,
    /// `(dT/dt T⁻¹)^∨` from the finite differences.
    pub spatial_fd: Result<Vector6<f64>, velocity::VelocityError>,
    /// `(T⁻¹ dT/dt)^∨` from the finite differences.
    pub body_fd: Result<Vector6<f64>, velocity::VelocityError>,
    /// The picked point in space coordinates.
    pub point_s: Vector3<f64>,
    /// Its velocity in space coordinates, `ω_s × p_s + v_s`.
    pub point_vel_s: Vector3<f64>,
    /// Its velocity in body coordinates, `ω_b × p_b + v_b`.
    pub point_vel_b: Vector3<f64>,
}

/// Why the start pose cannot be built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PoseError {
    /// The rotation axis of `T0` is zero or not finite.
    ZeroAxis,
}

/// One seeded exercise instance.
#[derive(Clone, Debug, PartialEq)]
pub struct Instance {
    /// The pose `T`.
    pub t: Matrix4<f64>,
    /// The rotation axis of `T` (a coordinate axis) and its angle in degrees, for the prompt.
    pub axis: Vector3<f64>,
    /// The angle of `T`'s rotation in degrees.
    pub angle_deg: f64,
    /// The translation of `T`.
    pub p: Vector3<f64>,
    /// The body twist `V_b`.
    pub body: Vector6<f64>,
    /// A point in body coordinates whose speed the second exercise asks for.
    pub point: Vector3<f64>,
}

impl Instance {
    /// The instance drawn from `seed`.
    #[expect(
        clippy::cast_precision_loss,
        reason = "small whole numbers (|k| ≤ 180) are exact in f64"
    )]
    pub fn from_seed(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let mut axis = Vector3::zeros();
        axis[usize::try_from(rng.int(0, 2)).unwrap_or(0)] = 1.0;
        let angle_deg = [90.0, -90.0, 180.0][usize::try_from(rng.int(0, 2)).unwrap_or(0)];
        let p = Vector3::new(
            rng.int(-2, 2) as f64,
            rng.int(-2, 2) as f64,
            rng.int(0, 2) as f64,
        );
        let t = se3::from_parts(&so3::exp(&(axis * f64::to_radians(angle_deg))), &p);
        let mut body = Vector6::zeros();
        body[usize::try_from(rng.int(0, 2)).unwrap_or(0)] =
            [1.0, -1.0, 2.0][usize::try_from(rng.int(0, 2)).unwrap_or(0)];
        for k in 3..6 {
            body[k] = rng.int(-2, 2) as f64;
        }
        let point = Vector3::new(
            rng.int(-1, 1) as f64,
            rng.int(-1, 1) as f64,
            rng.int(0, 1) as f64,
        );
        Self {
            t,
            axis,
            angle_deg,
            p,
            body,
            point,
        }
    }

    /// The spatial twist `V_s = Ad_T V_b`.
    pub fn spatial(&self) -> Vector6<f64> {
        velocity::spatial_from_body(&self.t, &self.body)
    }

    /// The speed of the point, `‖ω_b × p_b + v_b‖` (the same in every frame).
    pub fn speed(&self) -> f64 {
        velocity::point_velocity(&self.body, &self.point).norm()
    }
}

/// The verdict on a typed `V_s = [ω_s; v_s]` for `inst`.
pub fn check_twist_answer(inst: &Instance, answer: &[f64]) -> Feedback {
    if answer.len() != 6 {
        return Feedback::Invalid(format!(
            "Type six numbers: ω_s first, then v_s; got {}.",
            answer.len()
        ));
    }
    let a = Vector6::from_column_slice(answer);
    let e = inst.spatial();
    if (a - e).amax() <= ANSWER_TOL {
        return Feedback::Correct(
            "V_s = Ad_T V_b: ω_s = R ω_b, and v_s = R v_b + p × (R ω_b).".to_owned(),
        );
    }
    if (a - inst.body).amax() <= ANSWER_TOL {
        return Feedback::Incorrect(
            "That is V_b itself. Change frames with Ad_T = [[R, 0], [[p]R, R]].".to_owned(),
        );
    }
    let swapped = se3::stack(&se3::linear(&e), &se3::angular(&e));
    if (a - swapped).amax() <= ANSWER_TOL {
        return Feedback::Incorrect(
            "The parts are in the other order: this lesson writes twists as [ω; v], angular first."
                .to_owned(),
        );
    }
    if (se3::angular(&a) - se3::angular(&e)).amax() > ANSWER_TOL {
        return Feedback::Incorrect(
            "Start with the angular part: ω_s = R ω_b, the body's angular velocity turned into space \
             coordinates."
                .to_owned(),
        );
    }
    Feedback::Incorrect(
        "ω_s is right. The linear part has two terms: R v_b, plus p × ω_s because the space origin \
         is not where the body frame is."
            .to_owned(),
    )
}

/// The verdict on a typed speed of the exercise point.
pub fn check_speed_answer(inst: &Instance, answer: f64) -> Feedback {
    let speed = inst.speed();
    if (answer - speed).abs() <= ANSWER_TOL {
        Feedback::Correct(
            "‖ω_b × p_b + v_b‖: the speed is the same whether you compute it in body or in space \
             coordinates."
                .to_owned(),
        )
    } else if answer < 0.0 {
        Feedback::Incorrect("A speed is a length: it is never negative.".to_owned())
    } else {
        Feedback::Incorrect(
            "In body coordinates the point's velocity is ω_b × p_b + v_b; its length is the speed. \
             No rotation by R is needed for a length."
                .to_owned(),
        )
    }
}

impl RigidBodyVelocity {
    /// Which twist is held constant.
    pub fn frame(&self) -> TwistFrame {
        self.frame
    }

    /// The twist on the sliders `[ω; v]` (of the frame in [`Self::frame`]).
    pub fn twist(&self) -> Vector6<f64> {
        se3::stack(&Vector3::from(self.omega), &Vector3::from(self.vel))
    }

    /// The time (s).
    pub fn time(&self) -> f64 {
        self.t
    }

    /// `true` while the animation plays.
    pub fn is_playing(&self) -> bool {
        self.playing
    }

    /// The picked point in body coordinates.
    pub fn point(&self) -> Vector3<f64> {
        Vector3::from(self.point)
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The start pose `T0 = [[e^{[ŵ]angle}, p0], [0, 1]]`.
    ///
    /// # Errors
    /// [`PoseError::ZeroAxis`] for a zero or non-finite rotation axis.
    pub fn start_pose(&self) -> Result<Matrix4<f64>, PoseError> {
        let axis = so3::unit_axis(&Vector3::from(self.axis)).map_err(|_| PoseError::ZeroAxis)?;
        let r = so3::exp(&(axis * self.angle_deg.to_radians()));
        Ok(se3::from_parts(&r, &Vector3::from(self.p0)))
    }

    /// `T(t)` at time `time`.
    ///
    /// # Errors
    /// As [`Self::start_pose`].
    pub fn pose_at(&self, time: f64) -> Result<Matrix4<f64>, PoseError> {
        let t0 = self.start_pose()?;
        let v = self.twist();
        Ok(match self.frame {
            TwistFrame::Body => velocity::motion_with_body_twist(&t0, &v, time),
            TwistFrame::Space => velocity::motion_with_spatial_twist(&t0, &v, time),
        })
    }

    /// Everything shown at the current time.
    ///
    /// # Errors
    /// As [`Self::start_pose`].
    pub fn report(&self) -> Result<Report, PoseError> {
        let t = self.pose_at(self.t)?;
        let v = self.twist();
        let (spatial, body) = match self.frame {
            TwistFrame::Body => (velocity::spatial_from_body(&t, &v), v),
            TwistFrame::Space => (v, velocity::body_from_spatial(&t, &v)),
        };
        let t_dot_fd =
            (self.pose_at(self.t + FD_STEP)? - self.pose_at(self.t - FD_STEP)?) / (2.0 * FD_STEP);
        let (r, _) = se3::parts(&t);
        let (r_dot, _) = se3::parts(&t_dot_fd);
        let p_b = self.point();
        let point_s = se3::transform_point(&t, &p_b);
        Ok(Report {
            t,
            spatial,
            body,
            adjoint: se3::adjoint(&t),
            t_dot_fd,
            omega_s_fd: velocity::spatial_angular_velocity(&r, &r_dot),
            omega_b_fd: velocity::body_angular_velocity(&r, &r_dot),
            spatial_fd: velocity::spatial_twist(&t, &t_dot_fd),
            body_fd: velocity::body_twist(&t, &t_dot_fd),
            point_s,
            point_vel_s: velocity::point_velocity(&spatial, &point_s),
            point_vel_b: velocity::point_velocity(&body, &p_b),
        })
    }

    /// Homework 12: a point on the body turning about the `x` axis of `{s}` at 1 rad/s.
    pub fn preset_homework_12(&mut self) {
        self.frame = TwistFrame::Body;
        self.omega = [1.0, 0.0, 0.0];
        self.vel = [0.0; 3];
        self.axis = [1.0, 0.0, 0.0];
        self.angle_deg = 0.0;
        self.p0 = [0.0; 3];
        self.point = [0.0, 1.0, 0.0];
        self.t = 0.0;
    }

    fn preset_offset_spin(&mut self) {
        self.frame = TwistFrame::Body;
        self.omega = [0.0, 0.0, 1.0];
        self.vel = [0.0; 3];
        self.axis = [0.0, 0.0, 1.0];
        self.angle_deg = 0.0;
        self.p0 = [1.0, 0.0, 0.5];
        self.point = BODY_HALF;
        self.t = 0.0;
    }

    fn preset_translation(&mut self) {
        self.omega = [0.0; 3];
        self.vel = [0.3, 0.2, 0.05];
        self.t = 2.0;
    }

    fn new_exercise(&mut self) {
        self.seed = space::next_seed(self.seed);
        self.ex_twist = ExerciseState::default();
        self.ex_speed = ExerciseState::default();
    }

    // ---- UI -------------------------------------------------------------------------------------

    fn intro_ui(ui: &mut Ui) {
        ui.label(
            "A moving body has one velocity but two common ways to write it. The body twist V_b is \
             measured in the body's own frame {b}; the spatial twist V_s in the fixed frame {s}, \
             where v_s is the velocity of the body point passing through the origin of {s}. The \
             adjoint of the pose converts one into the other. Twists are [ω; v], angular first.",
        );
    }

    fn controls_ui(&mut self, ui: &mut Ui) {
        ui.spacing_mut().slider_width = (ui.available_width() - 150.0).clamp(100.0, 200.0);
        ui.horizontal(|ui| {
            ui.label("Constant twist:");
            ui.selectable_value(&mut self.frame, TwistFrame::Body, "Body frame V_b")
                .on_hover_text("T(t) = T0 e^{[V_b] t}: the twist is fixed in the moving body");
            ui.selectable_value(&mut self.frame, TwistFrame::Space, "Space frame V_s")
                .on_hover_text("T(t) = e^{[V_s] t} T0: the twist is fixed in space");
        });
        let sub = match self.frame {
            TwistFrame::Body => "b",
            TwistFrame::Space => "s",
        };
        for (k, name) in ["x", "y", "z"].iter().enumerate() {
            ui.add(
                Slider::new(&mut self.omega[k], -TWIST_LIMIT..=TWIST_LIMIT)
                    .text(format!("ω{name}"))
                    .suffix(" rad/s")
                    .max_decimals(3),
            )
            .on_hover_text(format!("Angular velocity ω_{sub}, {name} component"));
        }
        for (k, name) in ["x", "y", "z"].iter().enumerate() {
            ui.add(
                Slider::new(&mut self.vel[k], -TWIST_LIMIT..=TWIST_LIMIT)
                    .text(format!("v{name}"))
                    .suffix(" m/s")
                    .max_decimals(3),
            )
            .on_hover_text(format!("Linear part v_{sub}, {name} component"));
        }
        ui.add_space(4.0);
        ui.label(RichText::new("Start pose T0 (a rotation, then a translation)").strong());
        vector_edit(ui, "axis", &mut self.axis, AXIS_LIMIT, 0.02);
        ui.add(
            Slider::new(&mut self.angle_deg, ANGLE_RANGE_DEG)
                .text("angle")
                .suffix("°")
                .max_decimals(1),
        );
        vector_edit(ui, "p0 (m)", &mut self.p0, POSITION_LIMIT, 0.02);
        ui.add_space(4.0);
        ui.label(RichText::new("Picked point (body coordinates)").strong());
        vector_edit(ui, "p_b (m)", &mut self.point, POSITION_LIMIT, 0.01);
        ui.label(RichText::new("Or drag the yellow ball in the 3D view.").weak());
        ui.horizontal_wrapped(|ui| {
            ui.label("Presets:");
            if ui
                .button("Homework 12: rotation about x")
                .on_hover_text(
                    "A point at (0, 1, 0) turning about the x axis of {s} at 1 rad/s, starting at the \
                     origin",
                )
                .clicked()
            {
                self.preset_homework_12();
            }
            if ui
                .button("Spin away from {s}")
                .on_hover_text("The body spins about its own z axis, 1 m from the origin of {s}")
                .clicked()
            {
                self.preset_offset_spin();
            }
            if ui
                .button("Pure translation")
                .on_hover_text("ω = 0: V_s and V_b differ only by the rotation R")
                .clicked()
            {
                self.preset_translation();
            }
            if ui.button("Reset").clicked() {
                self.reset();
            }
        });
    }

    fn animation_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            let label = if self.playing { "Pause" } else { "Play" };
            if ui.button(label).on_hover_text("Run the motion").clicked() {
                if !self.playing && self.t >= *TIME_RANGE.end() {
                    self.t = 0.0;
                }
                self.playing = !self.playing;
            }
            let r = ui.add(
                Slider::new(&mut self.t, TIME_RANGE)
                    .text("t")
                    .suffix(" s")
                    .max_decimals(3),
            );
            if r.changed() {
                self.playing = false;
            }
        });
    }

    fn twists_ui(ui: &mut Ui, r: &Report, two_columns: bool) {
        let spatial = |ui: &mut Ui| {
            ui.label(RichText::new("Spatial twist V_s = Ad_T V_b").strong());
            egui::Grid::new("rbv_vs").num_columns(2).show(ui, |ui| {
                value_row(
                    ui,
                    "ω_s",
                    &vector_text(se3::angular(&r.spatial).as_slice()),
                    "Angular velocity in space coordinates (rad/s)",
                );
                value_row(
                    ui,
                    "v_s",
                    &vector_text(se3::linear(&r.spatial).as_slice()),
                    "Velocity of the body point that is passing through the origin of {s} (m/s)",
                );
            });
        };
        let body = |ui: &mut Ui| {
            ui.label(RichText::new("Body twist V_b = Ad_T⁻¹ V_s").strong());
            egui::Grid::new("rbv_vb").num_columns(2).show(ui, |ui| {
                value_row(
                    ui,
                    "ω_b",
                    &vector_text(se3::angular(&r.body).as_slice()),
                    "Angular velocity in body coordinates (rad/s)",
                );
                value_row(
                    ui,
                    "v_b",
                    &vector_text(se3::linear(&r.body).as_slice()),
                    "Velocity of the origin of {b}, in body coordinates (m/s)",
                );
            });
        };
        // Side by side only where both fit (each needs about 310 points for its vectors).
        if two_columns && ui.available_width() >= 640.0 {
            ui.columns(2, |cols| {
                spatial(&mut cols[0]);
                body(&mut cols[1]);
            });
        } else {
            spatial(ui);
            body(ui);
        }
        ui.label(
            RichText::new("Ad_T = [[R, 0], [[p]R, R]] (6 × 6, for twists in [ω; v] order)")
                .strong(),
        )
        .on_hover_text("R and p are the rotation and the position of {b} in {s} at this time");
        matrix_grid(ui, "rbv_adjoint", &r.adjoint, 3);
    }

    fn finite_difference_ui(ui: &mut Ui, r: &Report) {
        ui.label(RichText::new("Checked from finite differences of T(t)").strong())
            .on_hover_text(format!(
                "dT/dt ≈ (T(t + δ) − T(t − δ))/(2δ) with δ = {FD_STEP} s"
            ));
        let show3 = |x: &Result<Vector3<f64>, velocity::VelocityError>| match x {
            Ok(v) => vector_text(v.as_slice()),
            Err(e) => e.to_string(),
        };
        let deviation =
            |x: &Result<Vector6<f64>, velocity::VelocityError>, y: &Vector6<f64>| match x {
                Ok(v) => format!("off by {}", format::number((v - y).norm(), 2)),
                Err(e) => e.to_string(),
            };
        egui::Grid::new("rbv_fd").num_columns(2).show(ui, |ui| {
            value_row(
                ui,
                "(dR/dt Rᵀ)^∨",
                &show3(&r.omega_s_fd),
                "The spatial angular velocity ω_s from the skew-symmetric matrix dR/dt Rᵀ",
            );
            value_row(
                ui,
                "(Rᵀ dR/dt)^∨",
                &show3(&r.omega_b_fd),
                "The body angular velocity ω_b from the skew-symmetric matrix Rᵀ dR/dt",
            );
            value_row(
                ui,
                "(dT/dt T⁻¹)^∨ vs V_s",
                &deviation(&r.spatial_fd, &r.spatial),
                "The spatial twist recovered from the motion, compared with Ad_T V_b",
            );
            value_row(
                ui,
                "(T⁻¹ dT/dt)^∨ vs V_b",
                &deviation(&r.body_fd, &r.body),
                "The body twist recovered from the motion, compared with V_b",
            );
        });
        egui::CollapsingHeader::new("The matrices dR/dt Rᵀ and Rᵀ dR/dt")
            .id_salt("rbv_skew")
            .show(ui, |ui| {
                let (rot, _) = se3::parts(&r.t);
                let (rot_dot, _) = se3::parts(&r.t_dot_fd);
                let a: Matrix3<f64> = rot_dot * rot.transpose();
                let b: Matrix3<f64> = rot.transpose() * rot_dot;
                ui.label("dR/dt Rᵀ = [ω_s] (skew-symmetric):");
                matrix_grid(ui, "rbv_ws_hat", &a, 3);
                ui.label("Rᵀ dR/dt = [ω_b]:");
                matrix_grid(ui, "rbv_wb_hat", &b, 3);
            });
    }

    fn point_ui(ui: &mut Ui, r: &Report, p_b: &Vector3<f64>) {
        ui.label(RichText::new("Velocity of the picked point").strong());
        egui::Grid::new("rbv_point").num_columns(2).show(ui, |ui| {
            value_row(
                ui,
                "p_b",
                &vector_text(p_b.as_slice()),
                "The point in body coordinates (fixed in the body)",
            );
            value_row(
                ui,
                "p_s = T p_b",
                &vector_text(r.point_s.as_slice()),
                "The point in space coordinates at this time",
            );
            value_row(
                ui,
                "ṗ_s = ω_s × p_s + v_s",
                &vector_text(r.point_vel_s.as_slice()),
                "Its velocity in space coordinates (m/s), drawn as the white arrow",
            );
            value_row(
                ui,
                "ṗ in {b} = ω_b × p_b + v_b",
                &vector_text(r.point_vel_b.as_slice()),
                "The same velocity in body coordinates: Rᵀ ṗ_s",
            );
            value_row(
                ui,
                "speed",
                &format!("{} m/s", format::number(r.point_vel_s.norm(), 4)),
                "The length of the velocity, the same in both frames",
            );
        });
    }

    fn case_notice_ui(ui: &mut Ui, r: &Report) {
        let w = se3::angular(&r.body);
        if w.norm() <= rbot_core::NEAR_ZERO {
            notice_ui(
                ui,
                Notice::Info,
                "No rotation (ω = 0): every point has the same velocity. V_s and V_b have the same \
                 length but different coordinates: v_s = R v_b.",
            );
        } else if is_rotation_about_x_through_origin(&r.spatial) {
            notice_ui(
                ui,
                Notice::Info,
                "Homework 12: the body turns about the x axis through the origin, so the twist is \
                 [1, 0, 0; 0, 0, 0] in both frames (Ad_T leaves it unchanged). The point's velocity \
                 ω × p is perpendicular to x and to the point's offset: in body coordinates it \
                 stays the same vector, in space coordinates it turns with the body.",
            );
        }
    }

    fn errata_ui(ui: &mut Ui, r: &Report) {
        egui::CollapsingHeader::new("Errata in the notes, (3.7.11)–(3.7.13) (checked live)")
            .id_salt("rbv_errata")
            .show(ui, |ui| {
                let checks = [
                    errata::check_body_twist(&r.t, &r.body, 0.0).ok(),
                    Some(errata::check_adjoint_blocks(&r.t, &r.body, 0.0)),
                ];
                for (erratum, check) in [errata::BODY_TWIST, errata::ADJOINT_BLOCKS]
                    .iter()
                    .zip(checks)
                {
                    ui.group(|ui| {
                        ui.set_width(ui.available_width());
                        ui.label(RichText::new(erratum.location).strong());
                        ui.label(format!("Notes: {}", erratum.notes_say));
                        ui.label(format!("Correct: {}", erratum.correct));
                        let verdict = match check {
                            None => "Not checked: the pose is not a rigid transform.".to_owned(),
                            Some(c) => {
                                let numbers = format!(
                                    "notes' form off by {}, corrected form off by {}",
                                    format::number(c.notes_deviation, 3),
                                    format::number(c.corrected_deviation, 3)
                                );
                                if c.confirms(ERRATA_TOL) {
                                    format!("Confirmed at this pose: {numbers}.")
                                } else {
                                    format!(
                                        "Here both forms agree ({numbers}); move the body or \
                                         change the twist to see the notes' form fail."
                                    )
                                }
                            }
                        };
                        ui.label(RichText::new(verdict).weak());
                    });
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
        let axis_name = if inst.axis.x != 0.0 {
            "x"
        } else if inst.axis.y != 0.0 {
            "y"
        } else {
            "z"
        };
        let pose = format!(
            "The body frame is turned by {}° about the {axis_name} axis of {{s}} and placed at p = {}. \
             Its body twist is V_b = {}.",
            format_number(inst.angle_deg, 0),
            compact(inst.p.as_slice()),
            compact(inst.body.as_slice())
        );
        let prompt = format!("{pose} Type the spatial twist V_s = [ω_s; v_s] (six numbers).");
        list_exercise_ui(
            ui,
            "1",
            &prompt,
            "V_s",
            &mut self.ex_twist,
            |text| match parse_numbers(text) {
                Some(v) => check_twist_answer(&inst, &v),
                None => Feedback::Invalid("Type six numbers separated by commas.".to_owned()),
            },
        );
        let prompt = format!(
            "Same body. What is the speed of the body point with body coordinates p_b = {} (m/s)?",
            compact(inst.point.as_slice())
        );
        list_exercise_ui(ui, "2", &prompt, "speed", &mut self.ex_speed, |text| {
            match crate::exercise::parse_answer(text) {
                Some(x) => check_speed_answer(&inst, x),
                None => Feedback::Invalid("Type a number.".to_owned()),
            }
        });
    }

    fn scene_ui(&mut self, ui: &mut Ui, r: Option<&Report>, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let mut scene = Scene3d::new();
        ground_and_world_frame(&mut scene, &palette, 3.0);
        let half = v3(&Vector3::from(BODY_HALF));
        if let Ok(t0) = self.start_pose() {
            scene.cuboid(
                space::pose(&t0),
                half,
                egui::Color32::from_rgba_unmultiplied(120, 170, 230, 50),
            );
            scene.triad(
                space::pose(&t0),
                &TriadStyle {
                    length: 0.35,
                    opacity: 0.35,
                    axis_labels: false,
                    ..TriadStyle::default()
                },
            );
        }
        if let Some(r) = r {
            // The point's path over the whole time range.
            let p_b = self.point();
            #[expect(
                clippy::cast_precision_loss,
                reason = "sample counts are small integers"
            )]
            let path: Vec<Vec3> = (0..=PATH_SAMPLES)
                .filter_map(|k| {
                    let time = TIME_RANGE.end() * (k as f64) / (PATH_SAMPLES as f64);
                    self.pose_at(time)
                        .ok()
                        .map(|t| v3(&se3::transform_point(&t, &p_b)))
                })
                .collect();
            scene.polyline(&path, palette.joint.gamma_multiply(0.5), 1.5);
            scene.cuboid(
                space::pose(&r.t),
                half,
                egui::Color32::from_rgb(120, 170, 230),
            );
            scene.triad(
                space::pose(&r.t),
                &TriadStyle {
                    length: 0.55,
                    name: "b".to_owned(),
                    ..TriadStyle::default()
                },
            );
            let tip = r.point_s + r.point_vel_s;
            scene.arrow(
                v3(&r.point_s),
                v3(&tip),
                0.02,
                egui::Color32::from_gray(235),
            );
            scene.label(
                v3(&tip) + Vec3::new(0.0, 0.0, 0.1),
                "ṗ",
                egui::Color32::from_gray(235),
            );
            // The angular velocity ω_s drawn at the origin of {b}.
            let origin = se3::parts(&r.t).1;
            let w = se3::angular(&r.spatial);
            if w.norm() > rbot_core::NEAR_ZERO {
                scene.arrow(v3(&origin), v3(&(origin + w)), 0.02, palette.velocity);
                scene.label(v3(&(origin + w * 1.1)), "ω", palette.velocity);
            }
            scene.handle(POINT_HANDLE, v3(&r.point_s), 0.06, palette.joint);
        }
        let response = Viewport3d::new("rbv_view", &mut self.camera, home_camera())
            .size(size)
            .label("3D view: the moving body and the picked point")
            .show(ui, &scene);
        if let (Some(d), Some(r)) = (response.drag, r)
            && d.id == POINT_HANDLE
        {
            let moved = r.point_s
                + Vector3::new(
                    f64::from(d.world_delta.x),
                    f64::from(d.world_delta.y),
                    f64::from(d.world_delta.z),
                );
            let p_b = se3::transform_point(&se3::inverse(&r.t), &moved);
            if p_b.iter().all(|x| x.is_finite()) {
                for k in 0..3 {
                    self.point[k] = p_b[k].clamp(-POSITION_LIMIT, POSITION_LIMIT);
                }
                self.playing = false;
            }
        }
        ui.label(
            RichText::new(
                "Blue box: the body at time t (faint: at t = 0). Yellow ball: the picked point, with \
                 its path and its velocity (white arrow, 1 s long). Blue arrow: ω.",
            )
            .weak(),
        );
    }

    fn pose_error_ui(ui: &mut Ui) {
        notice_ui(
            ui,
            Notice::Error,
            "The rotation axis of T0 is the zero vector, so there is no rotation to build. Give it any \
             non-zero direction (with angle 0 the direction does not matter).",
        );
    }

    fn values_ui(&self, ui: &mut Ui, r: &Report, two_columns: bool) {
        Self::twists_ui(ui, r, two_columns);
        Self::case_notice_ui(ui, r);
        Self::point_ui(ui, r, &self.point());
        Self::finite_difference_ui(ui, r);
    }
}

/// `true` when the spatial twist is a pure rotation about the `x` axis of `{s}` (homework 12):
/// `ω_s ∥ x` and `v_s = 0` (the axis passes through the origin).
fn is_rotation_about_x_through_origin(spatial: &Vector6<f64>) -> bool {
    let w = se3::angular(spatial);
    w.x.abs() > rbot_core::NEAR_ZERO
        && w.y.abs().max(w.z.abs()) <= rbot_core::NEAR_ZERO
        && se3::linear(spatial).norm() <= rbot_core::NEAR_ZERO
}

impl Lesson for RigidBodyVelocity {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Rigid-body velocity: spatial and body twists"
    }

    fn chapter(&self) -> Chapter {
        Chapter::RigidBodyMotion
    }

    fn summary(&self) -> &'static str {
        "Move a body with a constant twist and compare V_s and V_b through the adjoint, check \
         dR/dt Rᵀ numerically, and pick a point to see its velocity."
    }

    fn ui(&mut self, ui: &mut Ui) {
        let report = self.report();
        layout::two_pane(
            ui,
            self,
            "rbv",
            &SidePanel::at_least(390.0, 320.0),
            |l, ui| {
                Self::intro_ui(ui);
                ui.separator();
                l.controls_ui(ui);
                if report.is_err() {
                    Self::pose_error_ui(ui);
                }
                ui.separator();
                l.animation_ui(ui);
                ui.separator();
                l.exercises_ui(ui);
                if let Ok(r) = &report {
                    Self::errata_ui(ui, r);
                }
            },
            |l, ui, ()| {
                let avail = ui.available_size();
                let view = EVec2::new(avail.x, (avail.y * 0.46).max(240.0));
                l.scene_ui(ui, report.as_ref().ok(), view);
                egui::ScrollArea::vertical()
                    .id_salt("rbv_values_scroll")
                    .show(ui, |ui| match &report {
                        Ok(r) => l.values_ui(ui, r, true),
                        Err(_) => Self::pose_error_ui(ui),
                    });
            },
            |l, ui| {
                Self::intro_ui(ui);
                l.controls_ui(ui);
                if report.is_err() {
                    Self::pose_error_ui(ui);
                }
                l.animation_ui(ui);
                let width = ui.available_width();
                let view = EVec2::new(width, (0.8 * width).clamp(220.0, 420.0));
                l.scene_ui(ui, report.as_ref().ok(), view);
                if let Ok(r) = &report {
                    l.values_ui(ui, r, false);
                }
                l.exercises_ui(ui);
                if let Ok(r) = &report {
                    Self::errata_ui(ui, r);
                }
            },
        );
    }

    fn step(&mut self, dt_secs: f64) -> bool {
        if !self.playing {
            return false;
        }
        if dt_secs.is_finite() && dt_secs > 0.0 {
            let end = *TIME_RANGE.end();
            self.t += dt_secs;
            if self.t > end {
                self.t %= end;
            }
        }
        true
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &[
            "frame", "w", "v", "axis", "angle", "p0", "t", "pt", SEED_KEY, "cam",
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
        push(
            "frame",
            self.frame.slug().to_owned(),
            d.frame.slug().to_owned(),
        );
        push("w", list(&self.omega), list(&d.omega));
        push("v", list(&self.vel), list(&d.vel));
        push("axis", list(&self.axis), list(&d.axis));
        push(
            "angle",
            format_number(self.angle_deg, 4),
            format_number(d.angle_deg, 4),
        );
        push("p0", list(&self.p0), list(&d.p0));
        push("t", format_number(self.t, 4), format_number(d.t, 4));
        push("pt", list(&self.point), list(&d.point));
        push(SEED_KEY, self.seed.to_string(), d.seed.to_string());
        space::push_camera(&mut out, &self.camera, &home_camera());
        out
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(v) = query.get("frame") {
            match v {
                "body" => self.frame = TwistFrame::Body,
                "space" => self.frame = TwistFrame::Space,
                _ => issues.push(ParamIssue::new("frame", v, "must be body or space")),
            }
        }
        read_vec3(
            query,
            "w",
            -TWIST_LIMIT..=TWIST_LIMIT,
            "angular velocity (rad/s)",
            &mut self.omega,
            &mut issues,
        );
        read_vec3(
            query,
            "v",
            -TWIST_LIMIT..=TWIST_LIMIT,
            "linear velocity (m/s)",
            &mut self.vel,
            &mut issues,
        );
        read_vec3(
            query,
            "axis",
            -AXIS_LIMIT..=AXIS_LIMIT,
            "rotation axis of T0",
            &mut self.axis,
            &mut issues,
        );
        read_vec3(
            query,
            "p0",
            -POSITION_LIMIT..=POSITION_LIMIT,
            "position of T0 (m)",
            &mut self.p0,
            &mut issues,
        );
        read_vec3(
            query,
            "pt",
            -POSITION_LIMIT..=POSITION_LIMIT,
            "picked point (m)",
            &mut self.point,
            &mut issues,
        );
        read_number(
            query,
            "angle",
            ANGLE_RANGE_DEG,
            "angle of T0 (degrees)",
            &mut self.angle_deg,
            &mut issues,
        );
        read_number(query, "t", TIME_RANGE, "time (s)", &mut self.t, &mut issues);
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
            let vs = inst.spatial();
            assert!(
                check_twist_answer(&inst, vs.as_slice()).is_correct(),
                "{seed}"
            );
            let rounded: Vec<f64> = vs.iter().map(|x| (x * 1000.0).round() / 1000.0).collect();
            assert!(check_twist_answer(&inst, &rounded).is_correct(), "{seed}");
            let wrong: Vec<f64> = vs.iter().map(|x| x + 0.5).collect();
            assert!(!check_twist_answer(&inst, &wrong).is_correct(), "{seed}");
            assert!(
                check_speed_answer(&inst, inst.speed()).is_correct(),
                "{seed}"
            );
            assert!(
                !check_speed_answer(&inst, inst.speed() + 0.3).is_correct(),
                "{seed}"
            );
        }
    }

    #[test]
    fn finite_differences_agree_with_the_twists() {
        let l = RigidBodyVelocity::default();
        let r = l.report().unwrap();
        assert!((r.spatial_fd.unwrap() - r.spatial).norm() < 1e-8);
        assert!((r.body_fd.unwrap() - r.body).norm() < 1e-8);
        assert!((r.omega_b_fd.unwrap() - se3::angular(&r.body)).norm() < 1e-8);
    }

    #[test]
    fn step_advances_only_while_playing() {
        let mut l = RigidBodyVelocity::default();
        assert!(!l.step(0.1));
        l.playing = true;
        l.t = 7.5;
        assert!(l.step(1.0));
        assert!((l.t - 0.5).abs() < 1e-12, "wraps at the end: {}", l.t);
    }
}
