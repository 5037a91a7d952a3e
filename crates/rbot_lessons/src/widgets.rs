//! Small UI pieces shared by lessons: matrices, labelled values, notices.

use egui::{Color32, RichText, Ui};

use crate::format;

/// Shows a matrix as a grid of right-aligned monospace numbers with a fixed number of decimals (so
/// rounding noise such as `1e-16` reads as `0.000`), optionally highlighting one column.
pub fn matrix_ui(
    ui: &mut Ui,
    id_salt: &str,
    m: &nalgebra::DMatrix<f64>,
    highlight_col: Option<usize>,
) {
    let highlight = ui.visuals().selection.bg_fill;
    egui::Frame::group(ui.style()).show(ui, |ui| {
        egui::Grid::new(id_salt)
            .num_columns(m.ncols())
            .spacing([10.0, 2.0])
            .show(ui, |ui| {
                for r in 0..m.nrows() {
                    for c in 0..m.ncols() {
                        let text = RichText::new(format::fixed(m[(r, c)], 3)).monospace();
                        if highlight_col == Some(c) {
                            egui::Frame::NONE
                                .fill(highlight)
                                .show(ui, |ui| ui.label(text));
                        } else {
                            ui.label(text);
                        }
                    }
                    ui.end_row();
                }
            });
    });
}

/// A "name = value" row inside a two-column [`egui::Grid`], with a hover explanation on the name.
pub fn value_row(ui: &mut Ui, name: &str, value: &str, explanation: &str) {
    let name = ui.label(name).on_hover_text(explanation);
    ui.label(RichText::new(value).monospace())
        .labelled_by(name.id);
    ui.end_row();
}

/// A striped table: bold `headers`, then one row of monospace cells per item of `rows` (each row
/// as many cells as there are headers).
pub fn table_ui<R>(ui: &mut Ui, id: &str, headers: &[&str], rows: impl IntoIterator<Item = R>)
where
    R: IntoIterator<Item = String>,
{
    egui::Grid::new(id)
        .num_columns(headers.len())
        .striped(true)
        .show(ui, |ui| {
            for h in headers {
                ui.label(RichText::new(*h).strong());
            }
            ui.end_row();
            for row in rows {
                for cell in row {
                    ui.label(RichText::new(cell).monospace());
                }
                ui.end_row();
            }
        });
}

/// A colour key: a small swatch and its meaning per entry, wrapped on one line.
pub fn legend_ui(ui: &mut Ui, entries: &[(Color32, &str)]) {
    ui.horizontal_wrapped(|ui| {
        for &(color, name) in entries {
            let (rect, _) = ui.allocate_exact_size(egui::vec2(12.0, 12.0), egui::Sense::hover());
            ui.painter().rect_filled(rect, 2.0, color);
            ui.label(name);
        }
    });
}

/// Kinds of notice, by colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Notice {
    /// Something the student should look at (a singularity).
    Warning,
    /// An error in input (a rejected URL parameter).
    Error,
    /// A neutral hint.
    Info,
}

/// A coloured box with a message.
pub fn notice_ui(ui: &mut Ui, kind: Notice, text: &str) -> egui::Response {
    let dark = ui.visuals().dark_mode;
    let (fill, stroke) = match (kind, dark) {
        (Notice::Warning, true) => (
            Color32::from_rgb(70, 48, 20),
            Color32::from_rgb(240, 170, 60),
        ),
        (Notice::Warning, false) => (
            Color32::from_rgb(255, 243, 220),
            Color32::from_rgb(200, 120, 0),
        ),
        (Notice::Error, true) => (
            Color32::from_rgb(72, 28, 28),
            Color32::from_rgb(240, 90, 90),
        ),
        (Notice::Error, false) => (
            Color32::from_rgb(255, 232, 232),
            Color32::from_rgb(200, 40, 40),
        ),
        (Notice::Info, true) => (
            Color32::from_rgb(26, 44, 66),
            Color32::from_rgb(100, 160, 230),
        ),
        (Notice::Info, false) => (
            Color32::from_rgb(230, 240, 255),
            Color32::from_rgb(40, 100, 200),
        ),
    };
    egui::Frame::NONE
        .fill(fill)
        .stroke(egui::Stroke::new(1.0, stroke))
        .corner_radius(4.0)
        .inner_margin(8.0)
        .show(ui, |ui| {
            ui.set_width(ui.available_width());
            ui.label(text);
        })
        .response
}
