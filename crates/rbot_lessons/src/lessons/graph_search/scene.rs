//! What the grid views draw: the main grid (edited by dragging on it) and the compared search's
//! grid, the cell colours of the play head with the branch being expanded, the plan and the start
//! and goal markers on top.

use egui::{Color32, Ui};
use rbot_scene::cell_grid::{CellGrid, cell_center, fit_camera_in};
use rbot_scene::glam::Vec2;

use super::model::Frame;
use super::replay::World;
use super::{CURRENT, GOAL, PATH, START};

/// The branch to the state being expanded, the plan once found, and the start and goal markers.
fn draw_overlay(
    p: &rbot_scene::Painter2d,
    frame: Option<&Frame>,
    start: (usize, usize),
    goal: (usize, usize),
    center: &dyn Fn(usize) -> Vec2,
) {
    let cell_px = p.pixels_per_unit();
    if let Some(f) = frame {
        if f.branch.len() > 1 {
            let pts: Vec<Vec2> = f.branch.iter().map(|&x| center(x)).collect();
            p.polyline(&pts, egui::Stroke::new(1.5, CURRENT));
        }
        if let Some(plan) = &f.plan {
            let pts: Vec<Vec2> = plan.states.iter().map(|&x| center(x)).collect();
            p.polyline(
                &pts,
                egui::Stroke::new((cell_px * 0.25).clamp(1.5, 4.0), PATH),
            );
        }
    }
    let radius = (cell_px * 0.4).clamp(2.5, 12.0);
    for (cell, color) in [(start, START), (goal, GOAL)] {
        p.disc(
            cell_center(cell.0, cell.1),
            radius,
            color,
            egui::Stroke::new(1.0, Color32::WHITE),
        );
    }
}

impl super::GraphSearch {
    /// Where the centre of `cell` was drawn in the last frame, on the main grid (`exercise`
    /// false) or on the exercise's grid: for pointer tests.
    pub fn screen_of(&self, cell: (usize, usize), exercise: bool) -> Option<egui::Pos2> {
        let (origin, ppu) = self.drawn[usize::from(exercise)]?;
        let c = cell_center(cell.0, cell.1);
        Some(origin + egui::vec2(c.x, -c.y) * ppu)
    }

    pub(super) fn grid_view_ui(&mut self, ui: &mut Ui, size: egui::Vec2) {
        self.update_view();
        self.frame();
        let home = fit_camera_in(self.grid.rows(), self.grid.cols(), size);
        if !self.camera_moved {
            self.camera = home;
        }
        let cols = self.grid.cols();
        let frame = if self.cache.frame_key == (self.version, self.playback.position) {
            self.cache.frame.as_ref()
        } else {
            None
        };
        let colors = &self.cache.colors;
        let version = self.cache.colors_version;
        let (start, goal) = (self.start, self.goal);
        let center = |x: usize| cell_center(x / cols, x % cols);
        let (r, drawn) = CellGrid::new("gs_grid", &mut self.camera, home)
            .size(size)
            .show(ui, colors, version, |p| {
                draw_overlay(p, frame, start, goal, &center);
                (p.to_screen(Vec2::ZERO), p.pixels_per_unit())
            });
        self.drawn[0] = Some(drawn);
        if r.camera_changed {
            self.camera_moved = self.camera != home;
        }
        if r.stroke_started {
            self.dragging = true;
        }
        if !r.painted.is_empty() {
            self.paint(&r.painted);
        }
        if !ui.input(|i| i.pointer.primary_down()) && self.dragging {
            self.dragging = false;
        }
        let hover = r.hovered.map_or_else(
            || "Drag on the grid to edit it; right-drag pans, ctrl + scroll zooms.".to_owned(),
            |(row, col)| {
                let what = match self.grid.weight((row, col)) {
                    None => "wall".to_owned(),
                    Some(w) => format!("free, weight {w}"),
                };
                format!("cell ({row}, {col}): {what}")
            },
        );
        ui.label(hover);
    }

    /// The second search's grid (no editing: it shows the same grid).
    pub(super) fn compare_view_ui(&mut self, ui: &mut Ui, size: egui::Vec2) {
        self.update_view();
        let allowed = self.detail_allowed();
        let a2 = self.kind2.algorithm(self.heuristic);
        let w = World {
            grid: &self.grid,
            start: self.start,
            goal: self.goal,
            conn: self.conn,
        };
        self.cache2
            .frame(&w, a2, self.version, self.playback.position, allowed);
        let key = (self.version, self.playback.position);
        ui.label(self.cache2.summary(self.kind2.name(), key));
        let home = fit_camera_in(self.grid.rows(), self.grid.cols(), size);
        self.camera2 = home;
        let cols = self.grid.cols();
        let frame = if self.cache2.frame_key == key {
            self.cache2.frame.as_ref()
        } else {
            None
        };
        let (start, goal) = (self.start, self.goal);
        let center = |x: usize| cell_center(x / cols, x % cols);
        CellGrid::new("gs_grid2", &mut self.camera2, home)
            .size(size)
            .show(ui, &self.cache2.colors, self.cache2.colors_version, |p| {
                draw_overlay(p, frame, start, goal, &center);
            });
    }
}
