//! The issue banner: every URL parameter the app had to ignore, with the reason, above the lesson
//! (dismissable); and in embed mode the notice for a widget name that does not exist.

use egui::Ui;
use rbot_lessons::widgets::{Notice, notice_ui};

use crate::RbotApp;

impl RbotApp {
    pub(crate) fn issues_ui(&mut self, ui: &mut Ui) {
        if self.issues.is_empty() {
            return;
        }
        let mut text = String::from("Some URL parameters could not be used; defaults were kept:");
        for issue in &self.issues {
            text.push_str("\n• ");
            text.push_str(&issue.to_string());
        }
        ui.horizontal(|ui| {
            notice_ui(ui, Notice::Error, &text);
        });
        if ui.small_button("Dismiss").clicked() {
            self.issues.clear();
        }
        ui.add_space(4.0);
    }

    /// Embed mode without a lesson: which name was not found, and the names that exist.
    pub(crate) fn unknown_widget_ui(&self, ui: &mut Ui) {
        let ids: Vec<&str> = self.lessons.iter().map(|l| l.id()).collect();
        let what = self.unknown_lesson.as_deref().map_or_else(
            || "No widget was named".to_owned(),
            |id| format!("There is no widget “{id}”"),
        );
        notice_ui(
            ui,
            Notice::Error,
            &format!("{what}. Available widgets: {}.", ids.join(", ")),
        );
    }
}
