//! Self-checking exercises: the student answers, the lesson checks with `rbot_core`.

use egui::{RichText, Ui};

use crate::space::{self, SEED_KEY, SplitMix64};
use crate::url_state::{ParamIssue, Query};

/// Longest answer a student can type (or paste) into an exercise box.
pub const MAX_ANSWER_CHARS: usize = 40;

/// The verdict on an answer.
#[derive(Clone, Debug, PartialEq)]
pub enum Feedback {
    /// Right, with an explanation.
    Correct(String),
    /// Wrong, with a hint (never the bare answer).
    Incorrect(String),
    /// The answer could not be read (e.g. not a number).
    Invalid(String),
}

impl Feedback {
    /// `true` for [`Feedback::Correct`].
    pub fn is_correct(&self) -> bool {
        matches!(self, Self::Correct(_))
    }
}

/// State of one exercise: the typed answer and the last verdict.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ExerciseState {
    /// What the student typed (for numeric exercises).
    pub input: String,
    /// The verdict of the last check, cleared when the input changes.
    pub feedback: Option<Feedback>,
}

/// The seed of a lesson's seeded exercises: the same seed always draws the same instance, it is kept
/// in the URL as `seed=` (left out while it equals the lesson's default, so a first visit's link stays
/// short), and "New exercise" draws the next one with [`space::next_seed`].
///
/// ```
/// use rbot_lessons::exercise::ExerciseSeed;
/// use rbot_lessons::Query;
/// let mut seed = ExerciseSeed::new(1);
/// let mut out = Vec::new();
/// seed.push_param(&mut out);
/// assert!(out.is_empty(), "the default seed is not written");
/// seed.advance();
/// seed.push_param(&mut out);
/// let mut read = ExerciseSeed::new(1);
/// let mut issues = Vec::new();
/// read.read_param(&Query::from_pairs(out), &mut issues);
/// assert_eq!((read, issues.len()), (seed, 0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ExerciseSeed {
    value: u64,
    default: u64,
}

impl ExerciseSeed {
    /// The seed of a first visit, `default`.
    pub const fn new(default: u64) -> Self {
        Self {
            value: default,
            default,
        }
    }

    /// The current seed.
    pub fn get(self) -> u64 {
        self.value
    }

    /// Sets the seed (a test, or a lesson restoring a state).
    pub fn set(&mut self, seed: u64) {
        self.value = seed;
    }

    /// Draws the next exercise: the seed becomes [`space::next_seed`] of itself.
    pub fn advance(&mut self) {
        self.value = space::next_seed(self.value);
    }

    /// A generator for this seed's instance.
    pub fn rng(self) -> SplitMix64 {
        SplitMix64::new(self.value)
    }

    /// Appends `seed=` to a lesson's URL state unless the seed is the default.
    pub fn push_param(self, out: &mut Vec<(String, String)>) {
        if self.value != self.default {
            out.push((SEED_KEY.to_owned(), self.value.to_string()));
        }
    }

    /// Applies `seed=` of `query` (if any), or reports why it was ignored ([`space::parse_seed`]).
    pub fn read_param(&mut self, query: &Query, issues: &mut Vec<ParamIssue>) {
        space::read_seed(query, &mut self.value, issues);
    }

    /// A "New exercise" button (with `hover` as its tooltip, if not empty); when pressed the seed
    /// advances and `true` is returned, so the lesson clears its answers.
    pub fn new_exercise_button(&mut self, ui: &mut Ui, text: &str, hover: &str) -> bool {
        let mut button = ui.button(text);
        if !hover.is_empty() {
            button = button.on_hover_text(hover);
        }
        let pressed = button.clicked();
        if pressed {
            self.advance();
        }
        pressed
    }

    /// The heading row of a lesson's exercises: `title` in bold, the `button` ("New exercise") with
    /// `hover` as its tooltip, and the seed (`seed 42`) that a link reproduces ([`Self::heading_row`]
    /// in a horizontal row). Returns `true` when the button was pressed: the seed has advanced and
    /// the lesson clears its answers.
    pub fn heading_ui(&mut self, ui: &mut Ui, title: &str, button: &str, hover: &str) -> bool {
        ui.horizontal(|ui| self.heading_row(ui, title, button, hover))
            .inner
    }

    /// The widgets of [`Self::heading_ui`] added to the current layout, for a lesson that puts more
    /// buttons on the same row.
    pub fn heading_row(&mut self, ui: &mut Ui, title: &str, button: &str, hover: &str) -> bool {
        ui.label(RichText::new(title).strong());
        let pressed = self.new_exercise_button(ui, button, hover);
        ui.label(RichText::new(format!("seed {}", self.value)).weak());
        pressed
    }
}

/// Parses a typed number, accepting a trailing degree sign and a comma as decimal separator.
pub fn parse_answer(input: &str) -> Option<f64> {
    let cleaned = input.trim().trim_end_matches('°').trim().replace(',', ".");
    cleaned.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// An exercise answered by typing a number: prompt, text box, "Check" button, verdict.
/// `check` is called with the parsed number when the student presses Check (or Enter).
pub fn numeric_exercise_ui(
    ui: &mut Ui,
    title: &str,
    prompt: &str,
    unit: &str,
    state: &mut ExerciseState,
    check: impl FnOnce(f64) -> Feedback,
) {
    ui.group(|ui| {
        ui.set_width(ui.available_width());
        ui.label(RichText::new(title).strong());
        ui.label(prompt);
        let mut submitted = false;
        ui.horizontal(|ui| {
            let edit = ui.add(
                egui::TextEdit::singleline(&mut state.input)
                    .char_limit(MAX_ANSWER_CHARS)
                    .desired_width(90.0)
                    .hint_text("answer"),
            );
            let edit = edit.labelled_by(ui.label(unit).id);
            submitted = check_button(ui, &edit, state, title);
        });
        if submitted {
            state.feedback = Some(match parse_answer(&state.input) {
                Some(v) => check(v),
                None => Feedback::Invalid(format!("“{}” is not a number.", state.input.trim())),
            });
        }
        feedback_ui(ui, state.feedback.as_ref());
    });
}

/// An exercise answered by putting the lesson into some state, then pressing "Check".
pub fn state_exercise_ui(
    ui: &mut Ui,
    title: &str,
    prompt: &str,
    state: &mut ExerciseState,
    check: impl FnOnce() -> Feedback,
) {
    ui.group(|ui| {
        ui.set_width(ui.available_width());
        ui.label(RichText::new(title).strong());
        ui.label(prompt);
        if ui.button(format!("Check {title}")).clicked() {
            state.feedback = Some(check());
        }
        feedback_ui(ui, state.feedback.as_ref());
    });
}

/// Reads a list of numbers separated by commas, semicolons or spaces (brackets allowed).
pub fn parse_numbers(input: &str) -> Option<Vec<f64>> {
    let cleaned: String = input
        .chars()
        .map(|c| if "[]();,".contains(c) { ' ' } else { c })
        .collect();
    let values: Option<Vec<f64>> = cleaned
        .split_whitespace()
        .map(|p| {
            p.replace('−', "-")
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
        })
        .collect();
    values.filter(|v| !v.is_empty())
}

/// An exercise answered by typing text (a list of numbers, or a pitch): prompt, text box labelled
/// `name =`, "Check" button, verdict.
pub fn list_exercise_ui(
    ui: &mut Ui,
    title: &str,
    prompt: &str,
    name: &str,
    state: &mut ExerciseState,
    check: impl FnOnce(&str) -> Feedback,
) {
    ui.group(|ui| {
        ui.set_width(ui.available_width());
        ui.label(RichText::new(format!("Exercise {title}")).strong());
        ui.label(prompt);
        let mut submitted = false;
        ui.horizontal(|ui| {
            let name = ui.label(format!("{name} ="));
            let edit = ui
                .add(
                    egui::TextEdit::singleline(&mut state.input)
                        .char_limit(80)
                        .desired_width(200.0)
                        .hint_text("answer"),
                )
                .labelled_by(name.id);
            submitted = check_button(ui, &edit, state, title);
        });
        if submitted {
            state.feedback = Some(check(&state.input));
        }
        feedback_ui(ui, state.feedback.as_ref());
    });
}

/// What follows an answer box `edit`: the verdict is cleared when the text changes, then the
/// "Check `title`" button; `true` if the answer was submitted (Enter in the box, or the button).
fn check_button(
    ui: &mut Ui,
    edit: &egui::Response,
    state: &mut ExerciseState,
    title: &str,
) -> bool {
    if edit.changed() {
        state.feedback = None;
    }
    let entered = edit.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
    let clicked = ui.button(format!("Check {title}")).clicked();
    entered || clicked
}

/// The verdict of a checked answer: "✔ Correct. …" in green, "✘ Not yet. …" in the warning
/// colour, "? …" (unreadable input) in the error colour; nothing before the first check.
pub fn feedback_ui(ui: &mut Ui, feedback: Option<&Feedback>) {
    let Some(feedback) = feedback else { return };
    let (text, color) = match feedback {
        Feedback::Correct(t) => (
            format!("✔ Correct. {t}"),
            egui::Color32::from_rgb(60, 170, 90),
        ),
        Feedback::Incorrect(t) => (format!("✘ Not yet. {t}"), ui.visuals().warn_fg_color),
        Feedback::Invalid(t) => (format!("? {t}"), ui.visuals().error_fg_color),
    };
    ui.label(RichText::new(text).color(color));
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;

    #[test]
    fn answers_are_read_leniently_but_not_wrongly() {
        assert_eq!(parse_answer(" 90° "), Some(90.0));
        assert_eq!(parse_answer("2,236"), Some(2.236));
        assert_eq!(parse_answer("-1e-3"), Some(-0.001));
        assert_eq!(parse_answer("ninety"), None);
        assert_eq!(parse_answer("NaN"), None);
        assert_eq!(parse_answer(""), None);
    }

    #[test]
    fn a_seed_round_trips_and_bad_seeds_are_reported() {
        let mut seed = ExerciseSeed::new(7);
        seed.advance();
        assert_ne!(seed.get(), 7);
        let mut out = Vec::new();
        seed.push_param(&mut out);
        assert_eq!(out, vec![(SEED_KEY.to_owned(), seed.get().to_string())]);
        let mut back = ExerciseSeed::new(7);
        let mut issues = Vec::new();
        back.read_param(&Query::from_pairs(out), &mut issues);
        assert!(issues.is_empty(), "{issues:?}");
        assert_eq!(back, seed);
        let (q, _) = Query::parse("seed=-3");
        back.read_param(&q, &mut issues);
        assert_eq!(issues.len(), 1, "a negative seed is reported");
        assert_eq!(back, seed, "and the seed kept");
    }

    #[test]
    fn lists_of_numbers_are_read_with_any_separator() {
        assert_eq!(
            parse_numbers("[0, 0, 1; 0 −3 2]"),
            Some(vec![0.0, 0.0, 1.0, 0.0, -3.0, 2.0])
        );
        assert_eq!(parse_numbers("1, a"), None);
    }
}
