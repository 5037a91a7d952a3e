//! The seeded exercises: the instance drawn from the seed (a pose, a body twist and a body point),
//! the checks of a typed spatial twist and of a typed speed with their hints, and their UI.

use egui::Ui;
use nalgebra::{Matrix4, Vector3, Vector6};
use rbot_core::{se3, so3, velocity};

use crate::exercise::{ExerciseState, Feedback, list_exercise_ui, parse_numbers};
use crate::format::compact;
use crate::space::SplitMix64;
use crate::url_state::format_number;

use super::{ANSWER_TOL, RigidBodyVelocity};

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
    pub(super) fn exercises_ui(&mut self, ui: &mut Ui) {
        if self.seed.heading_ui(
            ui,
            "Exercises",
            "New exercise",
            "Draw another random instance (the seed is kept in the link)",
        ) {
            self.ex_twist = ExerciseState::default();
            self.ex_speed = ExerciseState::default();
        }
        let inst = Instance::from_seed(self.seed.get());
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
}
