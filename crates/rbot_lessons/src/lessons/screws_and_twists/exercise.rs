//! The seeded exercises: the instance drawn from the seed (an axis with a pitch, and a twist), the
//! checks of a typed unit screw and of a typed pitch with their hints, and their UI — with the
//! exercises' heading row `rigid_body_velocity` shares.

use egui::Ui;
use nalgebra::{Vector3, Vector6};
use rbot_core::screw::{Pitch, ScrewError, Twist};

use crate::exercise::{ExerciseState, Feedback, list_exercise_ui, parse_numbers};
use crate::format::compact;
use crate::space::SplitMix64;
use crate::url_state::format_number;

use super::{ANSWER_TOL, ScrewsAndTwists};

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

impl ScrewsAndTwists {
    pub(super) fn exercises_ui(&mut self, ui: &mut Ui) {
        if self.seed.heading_ui(
            ui,
            "Exercises",
            "New exercise",
            "Draw another random instance (the seed is kept in the link)",
        ) {
            self.ex_screw = ExerciseState::default();
            self.ex_pitch = ExerciseState::default();
        }
        let inst = Instance::from_seed(self.seed.get());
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
}
