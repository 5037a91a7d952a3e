//! Self-checking exercises: the student answers, the lesson checks with `rbot_core`.

use egui::{RichText, Ui};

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
    fn lists_of_numbers_are_read_with_any_separator() {
        assert_eq!(
            parse_numbers("[0, 0, 1; 0 −3 2]"),
            Some(vec![0.0, 0.0, 1.0, 0.0, -3.0, 2.0])
        );
        assert_eq!(parse_numbers("1, a"), None);
    }
}
