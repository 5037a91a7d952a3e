//! The two seeded exercises on the 2R arm — type one solution (checked by forward kinematics, with
//! hints for the usual slips and the printed erratum), and count the solutions of a target (0, 1, 2
//! or ∞) — and their UI under the 2R part.

use std::f64::consts::PI;

use egui::Ui;
use rbot_core::angles::wrap_to_pi;
use rbot_core::errata;
use rbot_core::ik::{Planar2rIk, planar_2r};
use rbot_core::kinematics::planar_fk;

use super::model::{deg, round_to};
use super::{ANSWER_TOLERANCE_M, InverseKinematics};
use crate::exercise::{Feedback, list_exercise_ui, parse_answer, parse_numbers};
use crate::space::SplitMix64;
use crate::url_state::format_number;

fn tenth(k: i64) -> f64 {
    k as f64 / 10.0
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

impl InverseKinematics {
    pub(super) fn exercises_ui(&mut self, ui: &mut Ui) {
        if self.seed.heading_ui(
            ui,
            "Exercises",
            "New exercises",
            "Draw other arms and targets (the seed is in the link)",
        ) {
            self.exercises = Default::default();
        }
        let angles = AnglesExercise::new(self.seed.get());
        let count = CountExercise::new(self.seed.get());
        let [e1, e2] = &mut self.exercises;
        list_exercise_ui(ui, "1", &angles.prompt(), "θ1, θ2 (°)", e1, |input| {
            angles.check(input)
        });
        list_exercise_ui(ui, "2", &count.prompt(), "solutions", e2, |input| {
            count.check(input)
        });
    }
}
