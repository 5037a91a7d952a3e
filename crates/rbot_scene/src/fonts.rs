//! Fonts: egui's defaults plus a fallback with the course's notation.
//!
//! egui's default fonts cover Latin text; the lessons also write `‖θ̇‖`, `Jᵀ`, `√`, `∞`, `σ₁`, arrows
//! and the like. [`install`] adds `assets/fonts/rbot-symbols.ttf` (a DejaVu Sans subset, see
//! `assets/fonts/README.md`) as the last fallback of both the proportional and the monospace family.

use std::sync::Arc;

/// The name under which the symbol font is registered.
pub const SYMBOLS_FONT: &str = "rbot-symbols";

/// The embedded symbol font (a subset of DejaVu Sans).
pub static SYMBOLS_TTF: &[u8] = include_bytes!("../../../assets/fonts/rbot-symbols.ttf");

/// egui's default fonts with [`SYMBOLS_TTF`] appended as a fallback to every family.
pub fn definitions() -> egui::FontDefinitions {
    let mut fonts = egui::FontDefinitions::default();
    fonts.font_data.insert(
        SYMBOLS_FONT.to_owned(),
        Arc::new(egui::FontData::from_static(SYMBOLS_TTF)),
    );
    for family in [egui::FontFamily::Proportional, egui::FontFamily::Monospace] {
        fonts
            .families
            .entry(family)
            .or_default()
            .push(SYMBOLS_FONT.to_owned());
    }
    fonts
}

/// Installs [`definitions`] into `ctx` (call once at start-up).
pub fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
}
