//! The two views: the arm among its obstacles in the workspace (dragging an obstacle moves it, the
//! hovered configuration shows as a faint arm) and the C-space picture with its C-obstacles, the
//! path (cut where it goes round through ±180°), start, goal and the arm's configuration (clicking
//! sets the start, the goal or the pose).

use std::f64::consts::PI;

use egui::{Align2, Color32, Stroke, Ui, Vec2 as EVec2};
use rbot_core::angles::wrap_to_pi;
use rbot_core::planning::cspace::{CSpace, segment_hits};
use rbot_scene::cell_grid::{CellColors, CellGrid};
use rbot_scene::glam::Vec2;
use rbot_scene::palette::Palette;
use rbot_scene::{Camera2d, Painter2d, View2d, convert};

use super::model::{deg_wrapped, rad};
use super::{ConfigurationSpace, MAX_OBSTACLES};
use crate::cspace_view::{self, c_world, clip_to_picture, draw_obstacle};
use crate::widgets::{Notice, notice_ui};

/// What a click in the C-space sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tool {
    /// Clicking poses the arm (sets the current configuration).
    Pose,
    /// Clicking sets the start configuration.
    Start,
    /// Clicking sets the goal configuration.
    Goal,
}

/// Distinct colours for the obstacles (and their C-obstacles).
const OBSTACLE_COLORS: [Color32; MAX_OBSTACLES] = [
    Color32::from_rgb(70, 130, 200),
    Color32::from_rgb(220, 150, 40),
    Color32::from_rgb(150, 90, 200),
    Color32::from_rgb(60, 170, 140),
    Color32::from_rgb(200, 110, 150),
    Color32::from_rgb(140, 150, 60),
    Color32::from_rgb(90, 160, 220),
    Color32::from_rgb(180, 120, 80),
];
const COLLIDING: Color32 = Color32::from_rgb(225, 50, 50);

impl ConfigurationSpace {
    fn work_home(&self) -> Camera2d {
        Camera2d::new(Vec2::ZERO, convert::f(1.15 * self.reach().max(0.5)))
    }

    fn c_home(&self) -> Camera2d {
        cspace_view::home_camera(self.resolution)
    }

    pub(super) fn views_ui(&mut self, ui: &mut Ui, side_by_side: bool) {
        self.ensure_planned();
        if let Some(e) = &self.build_error {
            notice_ui(ui, Notice::Error, &format!("The scene is invalid: {e}"));
            return;
        }
        let avail = ui.available_size();
        if side_by_side {
            let w = ((avail.x - 12.0) / 2.0).max(150.0);
            let h = w.min(avail.y - 8.0).max(150.0);
            ui.horizontal(|ui| {
                self.workspace_ui(ui, EVec2::new(w, h));
                self.cspace_ui(ui, EVec2::new(w, h));
            });
            Self::legend_ui(ui);
        } else {
            let w = avail.x;
            let h = (0.85 * w).clamp(220.0, 440.0);
            self.workspace_ui(ui, EVec2::new(w, h));
            self.cspace_ui(ui, EVec2::new(w, h));
            Self::legend_ui(ui);
        }
    }

    fn legend_ui(ui: &mut Ui) {
        ui.with_layout(egui::Layout::top_down(egui::Align::Min), |ui| {
            ui.label(
                "Each C-obstacle has the colour of its obstacle; an obstacle turns red while the arm \
                touches it. In C-space the white line is the planned path (it leaves through one \
                edge and comes back through the opposite one when it goes round through ±180°), S \
                and G are the start and goal, and the ringed dot is the arm's configuration. Hover \
                the C-space to see a faint arm in that pose; click to set the start, the goal or the \
                pose (the tool above).",
            );
        });
    }

    fn workspace_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = self.work_home();
        let mut camera = self.work_camera.unwrap_or(home);
        let Some(built) = &self.built else { return };
        let space = &built.space;
        let q = rad(self.q_deg);
        let arm = space.arm_points(q.0, q.1);
        let ghost = self.hovered_q.map(|(a, b)| space.arm_points(a, b));
        let ghost_hit = self.hovered_q.is_some_and(|(a, b)| space.collides(a, b));
        let obstacles = &self.obstacles;
        let reach = convert::f(self.reach());
        let (view, ()) = View2d::new(&mut camera, home)
            .size(size)
            .primary_drag_pans(false)
            .show(ui, |p| {
                p.grid(40.0, palette.grid, palette.grid_axis);
                p.dashed_circle(Vec2::ZERO, reach, Stroke::new(1.0, palette.workspace), 6.0);
                for (k, o) in obstacles.iter().enumerate() {
                    let hit = segment_hits(arm[0], arm[1], o) || segment_hits(arm[1], arm[2], o);
                    let fill = if hit { COLLIDING } else { OBSTACLE_COLORS[k] };
                    draw_obstacle(p, o, fill, Stroke::new(1.0, palette.link_outline));
                }
                if let Some(g) = ghost {
                    let c = if ghost_hit {
                        Color32::from_rgba_unmultiplied(225, 50, 50, 110)
                    } else {
                        Color32::from_rgba_unmultiplied(200, 200, 200, 90)
                    };
                    draw_arm(p, &g, c, Stroke::new(1.0, c), &palette, false);
                }
                draw_arm(
                    p,
                    &arm,
                    palette.link,
                    Stroke::new(1.0, palette.link_outline),
                    &palette,
                    true,
                );
                p.overlay_text(
                    Align2::LEFT_TOP,
                    "Workspace · drag an obstacle to move it",
                    palette.text,
                );
            });
        if view.camera_changed {
            self.work_camera = Some(camera);
        }
        self.drawn[0] = Some((view.response.rect, camera));
        let response = &view.response;
        let origin = ui.input(|i| i.pointer.press_origin()).map(|o| {
            camera
                .screen_from_world(response.rect)
                .inverse()
                .transform_point2(Vec2::new(o.x, o.y))
        });
        if response.drag_started_by(egui::PointerButton::Primary)
            && let Some(w) = origin
        {
            let pt = (f64::from(w.x), f64::from(w.y));
            self.dragging = self
                .obstacles
                .iter()
                .rposition(|o| segment_hits(pt, pt, o))
                .map(|k| (k, w));
            self.selected = self.dragging.map(|d| d.0).or(self.selected);
        }
        if let Some((k, last)) = self.dragging {
            if response.dragged_by(egui::PointerButton::Primary) {
                if let Some(w) = view.hover_world {
                    let d = w - last;
                    self.move_obstacle(k, f64::from(d.x), f64::from(d.y));
                    self.dragging = Some((k, w));
                }
            } else {
                self.dragging = None;
            }
        }
    }

    fn cspace_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = self.c_home();
        let mut camera = self.c_camera.unwrap_or(home);
        let Some(built) = &self.built else { return };
        let n = built.space.resolution();
        let path = self.current_path();
        let marks = [
            (self.start_deg, "S", Color32::from_rgb(60, 200, 90)),
            (self.goal_deg, "G", Color32::from_rgb(240, 200, 60)),
        ];
        let q = self.q_deg;
        let (out, ()) = CellGrid::new("cs_grid", &mut camera, home).size(size).show(
            ui,
            &built.colors,
            built.version,
            |p| {
                let to_w = |a: f64, b: f64| c_world(n, a, b);
                cspace_view::draw_axes(p, n, palette.text);
                if let Some(path) = path {
                    let stroke = Stroke::new(2.5, Color32::WHITE);
                    for piece in split_at_wrap(&path.angles, n) {
                        p.polyline(&piece, stroke);
                    }
                }
                for ((a, b), name, color) in marks {
                    let w = to_w(a.to_radians(), b.to_radians());
                    p.disc(w, 6.0, color, Stroke::new(1.0, Color32::BLACK));
                    p.label(w, EVec2::new(10.0, -10.0), name, color);
                }
                let w = to_w(q.0.to_radians(), q.1.to_radians());
                p.disc(w, 5.0, palette.tip, Stroke::new(2.0, Color32::BLACK));
                p.overlay_text(Align2::RIGHT_BOTTOM, "C-space (θ1, θ2)", palette.text);
            },
        );
        if out.camera_changed {
            self.c_camera = Some(camera);
        }
        self.drawn[1] = Some((out.response.rect, camera));
        let hovered = out
            .hovered
            .map(|(row, col)| built.space.centre((col, n - 1 - row)));
        if hovered != self.hovered_q {
            self.hovered_q = hovered;
            ui.ctx().request_repaint();
        }
        if out.response.clicked()
            && let Some(h) = hovered
        {
            let d = deg_wrapped(h);
            match self.tool {
                Tool::Start => self.start_deg = d,
                Tool::Goal => self.goal_deg = d,
                Tool::Pose => {
                    self.q_deg = d;
                    self.clock.pause();
                }
            }
        }
    }

    /// Where the workspace point `(x, y)` was on screen in the last frame drawn.
    pub fn screen_of_point(&self, x: f64, y: f64) -> Option<egui::Pos2> {
        let (rect, camera) = self.drawn[0]?;
        let s = camera
            .screen_from_world(rect)
            .transform_point2(convert::vec2(x, y));
        Some(egui::pos2(s.x, s.y))
    }

    /// Where the configuration `(θ1, θ2)` (degrees) was in the C-space view in the last frame drawn.
    pub fn screen_of_configuration(&self, theta1_deg: f64, theta2_deg: f64) -> Option<egui::Pos2> {
        let (rect, camera) = self.drawn[1]?;
        let w = c_world(
            self.resolution,
            theta1_deg.to_radians(),
            theta2_deg.to_radians(),
        );
        let s = camera.screen_from_world(rect).transform_point2(w);
        Some(egui::pos2(s.x, s.y))
    }

    /// Sets the tool used by clicks in the C-space.
    pub fn set_tool(&mut self, tool: Tool) {
        self.tool = tool;
    }
}

/// The path's world polyline, cut where a step crosses ±180°: each crossing step is drawn as two
/// pieces, out to one edge and in from the opposite one.
fn split_at_wrap(angles: &[(f64, f64)], n: usize) -> Vec<Vec<Vec2>> {
    let mut pieces: Vec<Vec<Vec2>> = Vec::new();
    let mut current: Vec<Vec2> = Vec::new();
    for (k, &(a, b)) in angles.iter().enumerate() {
        let here = c_world(n, a, b);
        if k > 0 {
            let (pa, pb) = angles[k - 1];
            let wraps = (a - pa).abs() > PI || (b - pb).abs() > PI;
            if wraps {
                let prev = c_world(n, pa, pb);
                #[expect(clippy::cast_precision_loss, reason = "N ≤ 256")]
                let cell = convert::f(std::f64::consts::TAU / n as f64);
                let step = convert::vec2(wrap_to_pi(a - pa), wrap_to_pi(b - pb)) / cell;
                // The half steps end at the picture's edge.
                let out = clip_to_picture(n, prev, prev + step).map_or(prev, |(_, e)| e);
                let back = clip_to_picture(n, here - step, here).map_or(here, |(s, _)| s);
                current.push(out);
                pieces.push(std::mem::take(&mut current));
                current.push(back);
            }
        }
        current.push(here);
    }
    if !current.is_empty() {
        pieces.push(current);
    }
    pieces
}

/// The C-space picture: each C-obstacle cell in the colour of the first obstacle it collides with.
pub(super) fn c_obstacle_colors(space: &CSpace) -> CellColors {
    let n = space.resolution();
    let free = Color32::from_rgb(34, 36, 40);
    let mut colors = CellColors::filled(n, n, free);
    for i in 0..n {
        for j in 0..n {
            if !space.is_blocked((i, j)) {
                continue;
            }
            let (a, b) = space.centre((i, j));
            let [base, elbow, tip] = space.arm_points(a, b);
            let k = space
                .obstacles()
                .iter()
                .position(|o| segment_hits(base, elbow, o) || segment_hits(elbow, tip, o))
                .unwrap_or(0);
            colors.set(n - 1 - j, i, OBSTACLE_COLORS[k % MAX_OBSTACLES]);
        }
    }
    colors
}

/// The 2R arm given by its base, elbow and tip (world points): links filled with `fill` and
/// outlined with `outline`; `solid` adds the ground at the base and the joints and tip discs (a
/// faint "ghost" arm leaves them out). The `sampling_planners` lesson draws its arm with it too.
pub(crate) fn draw_arm(
    p: &Painter2d,
    arm: &[(f64, f64); 3],
    fill: Color32,
    outline: Stroke,
    palette: &Palette,
    solid: bool,
) {
    let pts: Vec<Vec2> = arm.iter().map(|&(x, y)| convert::vec2(x, y)).collect();
    if solid {
        p.ground(Vec2::ZERO, 12.0, palette.base);
    }
    for w in pts.windows(2) {
        p.link(w[0], w[1], 12.0, fill, outline);
    }
    if solid {
        for &pt in &pts[..2] {
            p.disc(pt, 5.0, palette.joint, outline);
        }
        p.disc(pts[2], 4.0, palette.tip, outline);
    }
}
