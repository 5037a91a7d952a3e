//! The seeded exercises: subproblem 1 about a coordinate axis (type the angle `θ`) or subproblem 3
//! about the z axis (count the solutions), their answers computed by [`rbot_core::ik`], the checks
//! with their hints, and the exercise box of the panel.

use egui::Ui;
use nalgebra::Vector3;
use rbot_core::angles::wrap_to_pi;
use rbot_core::ik::{self, Solutions};
use rbot_core::robot::rotation_about;

use super::{ANSWER_TOLERANCE_DEG, PadenKahan};
use crate::exercise::{ExerciseState, Feedback, list_exercise_ui, parse_answer};
use crate::format::{self, compact};
use crate::space::SplitMix64;
use crate::url_state::format_number;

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

impl PadenKahan {
    pub(super) fn exercise_ui(&mut self, ui: &mut Ui) {
        if self.seed.heading_ui(
            ui,
            "Exercise",
            "New exercise",
            "Draw another instance (the seed is in the link)",
        ) {
            self.exercise = ExerciseState::default();
        }
        let inst = PkExercise::new(self.seed.get());
        list_exercise_ui(
            ui,
            "1",
            &inst.prompt(),
            inst.answer_name(),
            &mut self.exercise,
            |input| inst.check(input),
        );
    }
}
