//! The header bar: the index toggle and the home link, where the open lesson sits in the course, and
//! on the right the theme switch, "Copy link" and "Reset".

use egui::{RichText, Ui};

use crate::RbotApp;

impl RbotApp {
    pub(crate) fn header_ui(&mut self, ui: &mut Ui, narrow: bool) {
        ui.horizontal(|ui| {
            if !self.embed {
                let open = if narrow && self.current.is_some() {
                    &mut self.show_index_narrow
                } else {
                    &mut self.show_index
                };
                if ui
                    .selectable_label(*open, "☰")
                    .on_hover_text("Show or hide the lesson index")
                    .clicked()
                {
                    *open = !*open;
                }
                if ui
                    .link(RichText::new("rbot").strong())
                    .on_hover_text("Home: all lessons")
                    .clicked()
                {
                    self.open(None);
                }
            }
            if let Some(i) = self.current {
                let lesson = &self.lessons[i];
                if !self.embed {
                    ui.label(RichText::new("›").weak());
                    ui.label(RichText::new(lesson.chapter().heading()).weak());
                    ui.label(RichText::new("›").weak());
                }
                ui.label(RichText::new(lesson.title()).strong());
            }
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                theme_ui(ui);
                if self.current.is_some() {
                    let link = self.link();
                    if ui
                        .button("Copy link")
                        .on_hover_text(format!("Copy a link to exactly this view:\n{link}"))
                        .clicked()
                    {
                        ui.ctx().copy_text(link);
                    }
                    if ui
                        .button("Reset")
                        .on_hover_text("Return this lesson to its starting state")
                        .clicked()
                        && let Some(i) = self.current
                    {
                        self.lessons[i].reset();
                        self.issues.clear();
                    }
                }
            });
        });
    }
}

/// Light / dark / follow-the-system buttons (text only: the course fonts have no emoji).
fn theme_ui(ui: &mut Ui) {
    let mut preference = ui.ctx().options(|o| o.theme_preference);
    let before = preference;
    for (value, label) in [
        (egui::ThemePreference::System, "System"),
        (egui::ThemePreference::Light, "Light"),
        (egui::ThemePreference::Dark, "Dark"),
    ]
    .into_iter()
    .rev()
    {
        ui.selectable_value(&mut preference, value, label)
            .on_hover_text("Colour theme");
    }
    if preference != before {
        ui.ctx().set_theme(preference);
    }
}
