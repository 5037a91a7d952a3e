//! The page layout the lessons share: on a wide screen a resizable side panel (controls, text) beside
//! the central view; on a narrow one (a phone, an embedded widget) everything in one scrolling
//! column.

use std::ops::RangeInclusive;

use egui::Ui;

/// The narrowest available width (points) at which a lesson is laid out in two panes.
pub const WIDE_MIN_WIDTH: f32 = 780.0;

/// The side panel of the wide layout: its width when first shown and the range it can be resized
/// in (points, margins included).
#[derive(Clone, Debug, PartialEq)]
pub struct SidePanel {
    /// Width when first shown.
    pub default_width: f32,
    /// Widths the student can resize it to.
    pub width_range: RangeInclusive<f32>,
}

impl SidePanel {
    /// A panel `default_width` wide that can be made as narrow as `min_width` and arbitrarily wide.
    pub fn at_least(default_width: f32, min_width: f32) -> Self {
        Self {
            default_width,
            width_range: min_width..=f32::INFINITY,
        }
    }

    /// A panel `default_width` wide that can be resized within `width_range`.
    pub fn within(default_width: f32, width_range: RangeInclusive<f32>) -> Self {
        Self {
            default_width,
            width_range,
        }
    }
}

/// Lays a lesson out in two panes if `ui` is at least [`WIDE_MIN_WIDTH`] wide, else in one column.
///
/// Wide: a resizable left panel `{id}_side` whose content `side` scrolls (`{id}_side_scroll`), then
/// `main` in the central panel, given what `side` returned. Narrow: `narrow` in one vertical scroll
/// area (`{id}_narrow_scroll`). `state` (usually the lesson) is handed to whichever closures run.
pub fn two_pane<T, S>(
    ui: &mut Ui,
    state: &mut T,
    id: &str,
    panel: &SidePanel,
    side: impl FnOnce(&mut T, &mut Ui) -> S,
    main: impl FnOnce(&mut T, &mut Ui, S),
    narrow: impl FnOnce(&mut T, &mut Ui),
) {
    if ui.available_width() >= WIDE_MIN_WIDTH {
        let from_side = egui::Panel::left(format!("{id}_side"))
            .resizable(true)
            .default_size(panel.default_width)
            .size_range(panel.width_range.clone())
            .show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .id_salt(format!("{id}_side_scroll"))
                    .show(ui, |ui| side(state, ui))
                    .inner
            })
            .inner;
        egui::CentralPanel::no_frame().show(ui, |ui| main(state, ui, from_side));
    } else {
        egui::ScrollArea::vertical()
            .id_salt(format!("{id}_narrow_scroll"))
            .show(ui, |ui| narrow(state, ui));
    }
}
