//! The seeded exercise: a joint given by its axis and a point (or direction), sometimes with a home
//! pose `M`; the student types its space screw axis `S` or body screw axis `B`, checked with hints
//! for the usual slips.

use egui::Ui;
use nalgebra::{Matrix4, Vector3, Vector6};
use rbot_core::robot::JointKind;
use rbot_core::se3;

use super::{ANSWER_TOLERANCE, ForwardKinematics};
use crate::exercise::{ExerciseState, Feedback, list_exercise_ui, parse_numbers};
use crate::space::{SplitMix64, vector_text};

/// One exercise instance: a joint given by its axis and a point (or direction), and for the body
/// variant a home pose `M`; the answer is the screw axis.
#[derive(Clone, Debug, PartialEq)]
pub struct ScrewExercise {
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Unit axis (rotation axis or slide direction).
    pub axis: Vector3<f64>,
    /// A point on the axis (revolute joints).
    pub point: Vector3<f64>,
    /// `Some(M)` asks for the body axis `B = Ad_{M⁻¹} S`; `None` for the space axis `S`.
    pub home: Option<Matrix4<f64>>,
}

impl ScrewExercise {
    /// The instance of `seed`.
    pub fn new(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let axes = [Vector3::x(), Vector3::y(), Vector3::z()];
        let sign = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
        let axis = axes[usize::try_from(rng.int(0, 2)).unwrap_or(0)] * sign;
        let kind = if rng.unit() < 0.8 {
            JointKind::Revolute
        } else {
            JointKind::Prismatic
        };
        let mut half = || f64::from(u8::try_from(rng.int(0, 8)).unwrap_or(0)) * 0.5 - 2.0;
        let point = Vector3::new(half(), half(), half());
        let home = if rng.unit() < 0.5 {
            None
        } else {
            let mut m = Matrix4::identity();
            m[(0, 3)] = f64::from(u8::try_from(rng.int(1, 4)).unwrap_or(1)) * 0.5;
            m[(2, 3)] = f64::from(u8::try_from(rng.int(0, 4)).unwrap_or(0)) * 0.5;
            Some(m)
        };
        Self {
            kind,
            axis,
            point,
            home,
        }
    }

    /// The space axis `S = [ω; −ω × q]` or `[0; v]`.
    pub fn space_axis(&self) -> Vector6<f64> {
        match self.kind {
            JointKind::Revolute => rbot_core::robot::revolute_screw(&self.axis, &self.point),
            JointKind::Prismatic => rbot_core::robot::prismatic_screw(&self.axis),
        }
    }

    /// The expected answer: `S`, or `B = Ad_{M⁻¹} S`.
    pub fn answer(&self) -> Vector6<f64> {
        let s = self.space_axis();
        match &self.home {
            None => s,
            Some(m) => se3::adjoint(&se3::inverse(m)) * s,
        }
    }

    /// The question, in words.
    pub fn prompt(&self) -> String {
        let joint = match self.kind {
            JointKind::Revolute => format!(
                "A revolute joint turns about ω = {} through the point q = {}.",
                vector_text(self.axis.as_slice()),
                vector_text(self.point.as_slice())
            ),
            JointKind::Prismatic => format!(
                "A prismatic joint slides along v = {}.",
                vector_text(self.axis.as_slice())
            ),
        };
        match &self.home {
            None => format!("{joint} Type its space screw axis S = [ω; v] (six numbers)."),
            Some(m) => format!(
                "{joint} The tool's home pose M is a pure translation to {} (no rotation). Type the \
                 body screw axis B = Ad_(M⁻¹) S = [ω; v] (six numbers).",
                vector_text(se3::parts(m).1.as_slice())
            ),
        }
    }

    /// Checks six typed numbers.
    pub fn check(&self, input: &str) -> Feedback {
        let Some(v) = parse_numbers(input) else {
            return Feedback::Invalid("Type six numbers separated by commas, ω first.".to_owned());
        };
        if v.len() != 6 {
            return Feedback::Invalid(format!(
                "A screw axis has six entries; you typed {}.",
                v.len()
            ));
        }
        let typed = Vector6::from_column_slice(&v);
        let want = self.answer();
        if (typed - want).amax() <= ANSWER_TOLERANCE {
            return Feedback::Correct(format!(
                "{} = {}.",
                if self.home.is_some() { "B" } else { "S" },
                vector_text(want.as_slice())
            ));
        }
        let s = self.space_axis();
        let hint = if (typed - (-want)).amax() <= ANSWER_TOLERANCE {
            "Every sign is flipped: v = −ω × q, i.e. q × ω, not ω × q."
        } else if self.kind == JointKind::Revolute
            && (Vector3::new(typed[3], typed[4], typed[5]) - self.point).amax() <= ANSWER_TOLERANCE
        {
            "The bottom half is not the point q itself (that is the notes' erratum (4.1.3)): it is v = −ω × q."
        } else if self.home.is_some() && (typed - s).amax() <= ANSWER_TOLERANCE {
            "That is the space axis S. Seen from the tool at home, the axis passes through q − p_M: apply Ad_(M⁻¹)."
        } else if (typed.fixed_rows::<3>(0) - want.fixed_rows::<3>(0)).amax() <= ANSWER_TOLERANCE {
            "ω is right; check v."
        } else {
            "Start with ω: the unit rotation axis (zero for a prismatic joint)."
        };
        Feedback::Incorrect(hint.to_owned())
    }
}

impl ForwardKinematics {
    pub(super) fn exercise_ui(&mut self, ui: &mut Ui) {
        if self.seed.heading_ui(
            ui,
            "Exercise",
            "New exercise",
            "Draw another random joint (the seed is in the link)",
        ) {
            self.exercise = ExerciseState::default();
        }
        let inst = ScrewExercise::new(self.seed.get());
        list_exercise_ui(
            ui,
            "1",
            &inst.prompt(),
            if inst.home.is_some() { "B" } else { "S" },
            &mut self.exercise,
            |input| inst.check(input),
        );
    }
}
