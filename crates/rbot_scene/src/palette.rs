//! One colour per meaning, so that "blue ellipse" means the same thing in every lesson.

use egui::Color32;

/// Colours for drawing a scene, chosen for the current theme.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Palette {
    /// Scene background.
    pub background: Color32,
    /// Minor grid lines.
    pub grid: Color32,
    /// Grid lines through the origin.
    pub grid_axis: Color32,
    /// The world `x` axis arrow (red, as in every robotics tool).
    pub axis_x: Color32,
    /// The world `y` axis arrow (green).
    pub axis_y: Color32,
    /// Robot links.
    pub link: Color32,
    /// Link outline.
    pub link_outline: Color32,
    /// Joint discs.
    pub joint: Color32,
    /// The base (ground) symbol.
    pub base: Color32,
    /// The tip (end effector) marker.
    pub tip: Color32,
    /// Velocity manipulability ellipse stroke.
    pub velocity: Color32,
    /// Velocity ellipse fill (translucent).
    pub velocity_fill: Color32,
    /// Force ellipse stroke.
    pub force: Color32,
    /// Force ellipse fill (translucent).
    pub force_fill: Color32,
    /// Anything singular: collapsed ellipses, warnings.
    pub singular: Color32,
    /// Workspace boundary circles.
    pub workspace: Color32,
    /// Text drawn in the scene.
    pub text: Color32,
}

impl Palette {
    /// The palette for a dark or light theme.
    pub fn new(dark_mode: bool) -> Self {
        if dark_mode {
            Self {
                background: Color32::from_rgb(24, 26, 30),
                grid: Color32::from_rgb(44, 47, 54),
                grid_axis: Color32::from_rgb(78, 82, 92),
                axis_x: Color32::from_rgb(230, 80, 80),
                axis_y: Color32::from_rgb(90, 200, 110),
                link: Color32::from_rgb(150, 160, 178),
                link_outline: Color32::from_rgb(70, 76, 88),
                joint: Color32::from_rgb(236, 200, 90),
                base: Color32::from_rgb(120, 126, 138),
                tip: Color32::from_rgb(240, 240, 240),
                velocity: Color32::from_rgb(80, 160, 255),
                velocity_fill: Color32::from_rgba_unmultiplied(80, 160, 255, 48),
                force: Color32::from_rgb(255, 150, 60),
                force_fill: Color32::from_rgba_unmultiplied(255, 150, 60, 36),
                singular: Color32::from_rgb(255, 90, 90),
                workspace: Color32::from_rgb(70, 110, 90),
                text: Color32::from_rgb(220, 222, 228),
            }
        } else {
            Self {
                background: Color32::from_rgb(250, 250, 252),
                grid: Color32::from_rgb(226, 228, 234),
                grid_axis: Color32::from_rgb(180, 184, 194),
                axis_x: Color32::from_rgb(200, 40, 40),
                axis_y: Color32::from_rgb(30, 150, 60),
                link: Color32::from_rgb(96, 106, 126),
                link_outline: Color32::from_rgb(50, 56, 70),
                joint: Color32::from_rgb(220, 160, 20),
                base: Color32::from_rgb(90, 96, 108),
                tip: Color32::from_rgb(20, 20, 24),
                velocity: Color32::from_rgb(20, 100, 220),
                velocity_fill: Color32::from_rgba_unmultiplied(20, 100, 220, 40),
                force: Color32::from_rgb(220, 110, 10),
                force_fill: Color32::from_rgba_unmultiplied(220, 110, 10, 32),
                singular: Color32::from_rgb(210, 30, 30),
                workspace: Color32::from_rgb(120, 170, 140),
                text: Color32::from_rgb(30, 32, 38),
            }
        }
    }

    /// The palette matching `ui`'s theme.
    pub fn for_ui(ui: &egui::Ui) -> Self {
        Self::new(ui.visuals().dark_mode)
    }
}
