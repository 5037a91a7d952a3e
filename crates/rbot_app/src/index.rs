//! The lesson index: the side list grouped by chapter, and the home page with every lesson's title
//! and summary. Both come from the registry (`rbot_lessons::all_lessons`), so a registered lesson
//! appears here by itself.

use egui::{RichText, Ui};
use rbot_lessons::Chapter;

use crate::RbotApp;

impl RbotApp {
    /// Indices of the lessons of `chapter`, in registry order.
    pub(crate) fn lessons_in(&self, chapter: Chapter) -> Vec<usize> {
        (0..self.lessons.len())
            .filter(|&i| self.lessons[i].chapter() == chapter)
            .collect()
    }

    pub(crate) fn index_ui(&mut self, ui: &mut Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            for chapter in Chapter::ALL {
                let in_chapter = self.lessons_in(chapter);
                if in_chapter.is_empty() {
                    continue;
                }
                egui::CollapsingHeader::new(chapter.heading())
                    .default_open(true)
                    .show(ui, |ui| {
                        for i in in_chapter {
                            let lesson = &self.lessons[i];
                            let response = ui
                                .selectable_label(self.current == Some(i), lesson.title())
                                .on_hover_text(lesson.summary());
                            if response.clicked() {
                                self.open(Some(i));
                            }
                        }
                    });
            }
        });
    }

    pub(crate) fn home_ui(&mut self, ui: &mut Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            ui.heading("rbot — robot motion planning, manipulation and control");
            ui.label(
                "Interactive lessons for the course: move the sliders, watch the mathematics respond, \
                 and check your answers. Every view has a link that reproduces it exactly.",
            );
            ui.add_space(8.0);
            for chapter in Chapter::ALL {
                let in_chapter = self.lessons_in(chapter);
                if in_chapter.is_empty() {
                    continue;
                }
                ui.add_space(6.0);
                ui.label(RichText::new(chapter.heading()).heading().size(18.0));
                for i in in_chapter {
                    let lesson = &self.lessons[i];
                    let (title, summary) = (lesson.title(), lesson.summary());
                    ui.group(|ui| {
                        ui.set_width(ui.available_width().min(640.0));
                        if ui.link(RichText::new(title).strong()).clicked() {
                            self.open(Some(i));
                        }
                        ui.label(summary);
                    });
                }
            }
        });
    }
}
