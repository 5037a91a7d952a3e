//! The seeded exercise: a random mechanism (`rbot_core::mobility::random_mechanism`) drawn as its
//! graph, the check of a typed `M` with hints for the usual slips, and its UI.

use egui::{Sense, Ui};
use rbot_core::mobility::{Mechanism, MobilityReport, analyze, grubler, random_mechanism};

use crate::exercise::{ExerciseState, Feedback, numeric_exercise_ui};

use super::scene::draw_graph;
use super::{EXERCISE_TITLE, Mobility, general_formula, loop_formula};

/// A seeded exercise: a random mechanism and its analysis.
#[derive(Clone, Debug)]
pub struct ExerciseInstance {
    /// The mechanism asked about.
    pub mechanism: Mechanism,
    /// Its analysis (`None` only if the generator ever produced an invalid mechanism).
    pub report: Option<MobilityReport>,
}

impl ExerciseInstance {
    /// The exercise of `seed`: `rbot_core::mobility::random_mechanism(seed)`.
    pub fn from_seed(seed: u64) -> Self {
        let mechanism = random_mechanism(seed);
        let report = analyze(&mechanism).ok();
        Self { mechanism, report }
    }

    /// Checks a typed `M`.
    pub fn check(&self, answer: f64) -> Feedback {
        let Some(r) = &self.report else {
            return Feedback::Invalid(
                "This exercise could not be generated; press New exercise.".to_owned(),
            );
        };
        if answer.fract() != 0.0 || answer.abs() > 1e6 {
            return Feedback::Incorrect(
                "M counts freedoms, so it is a whole number (it may be zero or negative)."
                    .to_owned(),
            );
        }
        #[expect(
            clippy::cast_possible_truncation,
            reason = "a whole number within ±10⁶"
        )]
        let a = answer as i64;
        let (d, n, j, sum) = (r.d, r.bodies, r.joints, r.sum_freedoms);
        if a == r.mobility {
            return Feedback::Correct(format!(
                "{} ({} loop{}: {}).",
                general_formula(r),
                r.loops,
                if r.loops == 1 { "" } else { "s" },
                loop_formula(r)
            ));
        }
        let other_d = if d == 3 { 6 } else { 3 };
        let hint = if a == grubler(other_d, n, j, sum) {
            format!(
                "That is the count with d = {other_d}; this mechanism is {}, so d = {d}.",
                r.space.name()
            )
        } else if a == r.mobility - i64::from(d) {
            "Did you leave out the ground? N counts every body, the ground (body 0) included."
                .to_owned()
        } else if u32::try_from(j).is_ok_and(|j| j != sum)
            && a == grubler(d, n, j, u32::try_from(j).unwrap_or(0))
        {
            "Each joint adds its own f, not 1: look up f of every letter in the table.".to_owned()
        } else {
            format!(
                "Count N (ground included) and J, add up f of every joint, and use d = {d} for a {} mechanism in M = d(N − 1 − J) + Σf.",
                r.space.name()
            )
        };
        Feedback::Incorrect(hint)
    }
}

impl Mobility {
    pub(super) fn exercise_ui(&mut self, ui: &mut Ui) {
        let inst = ExerciseInstance::from_seed(self.seed.get());
        let m = &inst.mechanism;
        let w = ui.available_width().min(420.0);
        let (resp, painter) = ui.allocate_painter(egui::vec2(w, 190.0), Sense::hover());
        draw_graph(&painter, resp.rect, m, None);
        let prompt = format!(
            "A {} mechanism of bodies 0 (the ground) to {} with the joints {}. What is its mobility M by the Grübler–Kutzbach criterion?",
            m.space.name(),
            m.bodies.saturating_sub(1),
            m.joint_list(", ")
        );
        numeric_exercise_ui(
            ui,
            EXERCISE_TITLE,
            &prompt,
            "M =",
            &mut self.exercise,
            |v| inst.check(v),
        );
        if self.seed.new_exercise_button(ui, "New exercise", "") {
            self.exercise = ExerciseState::default();
        }
    }
}
