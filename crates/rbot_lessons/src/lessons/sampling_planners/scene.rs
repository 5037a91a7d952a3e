//! The views: the plane with its obstacles, or the arm in its workspace beside its C-space torus,
//! each with the part of the recorded run shown (samples, tree or roadmap edges and nodes, the path
//! once found) and the exercise edge.

use egui::{Align2, Color32, Stroke, Ui, Vec2 as EVec2};
use rbot_core::planning::sampling::{Point, SamplingTrace};
use rbot_scene::cell_grid::CellGrid;
use rbot_scene::glam::Vec2;
use rbot_scene::palette::Palette;
use rbot_scene::{Camera2d, Painter2d, View2d, convert};

use super::model::arm_points;
use super::{ExerciseEdge, RESOLUTION, SamplingPlanners, World, start_goal};
use crate::cspace_view::{self, draw_obstacle};
use crate::lessons::configuration_space::draw_arm;

const TREE_COLORS: [Color32; 2] = [
    Color32::from_rgb(80, 170, 230),
    Color32::from_rgb(240, 150, 60),
];
const PATH_COLOR: Color32 = Color32::from_rgb(250, 230, 90);
const EXERCISE_COLOR: Color32 = Color32::from_rgb(230, 80, 200);
const START_COLOR: Color32 = Color32::from_rgb(60, 200, 90);
const GOAL_COLOR: Color32 = Color32::from_rgb(240, 200, 60);

impl SamplingPlanners {
    pub(super) fn views_ui(&mut self, ui: &mut Ui, side_by_side: bool) {
        self.ensure_trace();
        self.ensure_picture();
        let avail = ui.available_size();
        match self.world {
            World::Plane => {
                let s = if side_by_side {
                    avail.x.min(avail.y - 60.0).max(200.0)
                } else {
                    avail.x
                };
                self.plane_ui(ui, EVec2::new(avail.x.max(200.0), s));
            }
            World::Arm => {
                if side_by_side {
                    let w = ((avail.x - 12.0) / 2.0).max(150.0);
                    let h = w.min(avail.y - 60.0).max(150.0);
                    ui.horizontal(|ui| {
                        self.arm_ui(ui, EVec2::new(w, h));
                        self.cspace_ui(ui, EVec2::new(w, h));
                    });
                } else {
                    let w = avail.x;
                    let h = (0.85 * w).clamp(220.0, 440.0);
                    self.arm_ui(ui, EVec2::new(w, h));
                    self.cspace_ui(ui, EVec2::new(w, h));
                }
            }
        }
        ui.label(
            "Blue: the tree from the start (PRM: the roadmap); orange: RRT-connect's tree from the \
             goal; grey dots: the samples drawn, the newest one ringed; yellow: the path once found; \
             magenta: the exercise edge A–B.",
        );
    }

    /// What is drawn of the trace at step count `k`.
    fn visible(&self, k: usize) -> Visible<'_> {
        let t = self.cached.as_ref().and_then(|c| c.trace.as_ref());
        Visible { trace: t, k }
    }

    fn plane_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = Camera2d::new(Vec2::new(5.0, 5.0), 5.6);
        let mut camera = self.camera.unwrap_or(home);
        let k = self.shown_steps();
        let vis = self.visible(k);
        let space = self.space();
        let edge = ExerciseEdge::from_seed(self.seed.get(), &space, self.world);
        let (start, goal) = start_goal(World::Plane);
        let (view, ()) = View2d::new(&mut camera, home).size(size).show(ui, |p| {
            let v = |q: Point| convert::vec2(q.0, q.1);
            let border = Stroke::new(1.5, palette.text);
            let corners = [
                (0.0, 0.0),
                (10.0, 0.0),
                (10.0, 10.0),
                (0.0, 10.0),
                (0.0, 0.0),
            ];
            p.polyline(&corners.map(v), border);
            for o in space.obstacles() {
                draw_obstacle(
                    p,
                    o,
                    Color32::from_rgb(90, 100, 130),
                    Stroke::new(1.0, palette.text),
                );
            }
            vis.draw(p, &|a, b| vec![(v(a), v(b))]);
            p.segment(v(edge.a), v(edge.b), Stroke::new(2.0, EXERCISE_COLOR));
            p.label(v(edge.a), EVec2::new(8.0, -8.0), "A", EXERCISE_COLOR);
            p.label(v(edge.b), EVec2::new(8.0, -8.0), "B", EXERCISE_COLOR);
            for (q, name, color) in [(start, "S", START_COLOR), (goal, "G", GOAL_COLOR)] {
                p.disc(v(q), 6.0, color, Stroke::new(1.0, Color32::BLACK));
                p.label(v(q), EVec2::new(10.0, 10.0), name, color);
            }
            p.overlay_text(Align2::RIGHT_BOTTOM, "Plane · point robot", palette.text);
        });
        if view.camera_changed {
            self.camera = Some(camera);
        }
    }

    fn arm_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = Camera2d::new(Vec2::ZERO, 2.3);
        let mut camera = self.work_camera.unwrap_or(home);
        let k = self.shown_steps();
        let q = {
            let vis = self.visible(k);
            match vis.path() {
                Some(points) => Self::path_at(points, self.motion.t),
                None => start_goal(World::Arm).0,
            }
        };
        let space = self.space();
        let arm = arm_points(q);
        let (view, ()) = View2d::new(&mut camera, home).size(size).show(ui, |p| {
            p.grid(40.0, palette.grid, palette.grid_axis);
            for o in space.obstacles() {
                draw_obstacle(
                    p,
                    o,
                    Color32::from_rgb(90, 100, 130),
                    Stroke::new(1.0, palette.text),
                );
            }
            let (s, g) = start_goal(World::Arm);
            for (c, color) in [(s, START_COLOR), (g, GOAL_COLOR)] {
                let pts = arm_points(c).map(|(x, y)| convert::vec2(x, y));
                p.polyline(&pts, Stroke::new(1.5, color));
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
                "Workspace · start green, goal yellow",
                palette.text,
            );
        });
        if view.camera_changed {
            self.work_camera = Some(camera);
        }
    }

    fn cspace_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = cspace_view::home_camera(RESOLUTION);
        let mut camera = self.camera.unwrap_or(home);
        let k = self.shown_steps();
        let space = self.space();
        let edge = ExerciseEdge::from_seed(self.seed.get(), &space, self.world);
        let motion_q = self
            .visible(k)
            .path()
            .map(|points| Self::path_at(points, self.motion.t));
        let vis = self.visible(k);
        let Some(picture) = &self.picture else {
            return;
        };
        let (s, g) = start_goal(World::Arm);
        let (out, ()) = CellGrid::new("sp_grid", &mut camera, home).size(size).show(
            ui,
            &picture.colors,
            picture.version,
            |p| {
                cspace_view::draw_axes(p, RESOLUTION, palette.text);
                vis.draw(p, &torus_pieces);
                for (a, b) in torus_pieces(edge.a, edge.b) {
                    p.segment(a, b, Stroke::new(2.0, EXERCISE_COLOR));
                }
                p.label(c_world(edge.a), EVec2::new(8.0, -8.0), "A", EXERCISE_COLOR);
                p.label(c_world(edge.b), EVec2::new(8.0, -8.0), "B", EXERCISE_COLOR);
                for (q, name, color) in [(s, "S", START_COLOR), (g, "G", GOAL_COLOR)] {
                    p.disc(c_world(q), 6.0, color, Stroke::new(1.0, Color32::BLACK));
                    p.label(c_world(q), EVec2::new(10.0, 10.0), name, color);
                }
                if let Some(q) = motion_q {
                    p.disc(
                        c_world(q),
                        5.0,
                        palette.tip,
                        Stroke::new(2.0, Color32::BLACK),
                    );
                }
                p.overlay_text(Align2::RIGHT_BOTTOM, "C-space (θ1, θ2)", palette.text);
            },
        );
        if out.camera_changed {
            self.camera = Some(camera);
        }
    }
}

/// The part of a trace drawn at step count `k`.
struct Visible<'a> {
    trace: Option<&'a SamplingTrace>,
    k: usize,
}

impl Visible<'_> {
    fn path(&self) -> Option<&[Point]> {
        let t = self.trace?;
        t.found_at.filter(|&f| f <= self.k)?;
        t.path.as_ref().map(|p| p.points.as_slice())
    }

    /// Draws samples, edges, nodes and the path; `pieces` maps an edge to world segments.
    fn draw(&self, p: &Painter2d, pieces: &dyn Fn(Point, Point) -> Vec<(Vec2, Vec2)>) {
        let Some(t) = self.trace else { return };
        let k = self.k;
        // Clip to the square (edges cut at ±180° poke out of it by half a step).
        let sample_color = Color32::from_gray(150);
        let mut last = None;
        for &(step, q) in t.samples.iter().take_while(|s| s.0 <= k) {
            last = Some((step, q));
            for (a, _) in pieces(q, q) {
                p.disc(a, 1.5, sample_color, Stroke::NONE);
            }
        }
        for e in t.edges.iter().take_while(|e| e.step <= k) {
            let stroke = Stroke::new(1.2, TREE_COLORS[usize::from(e.tree.min(1))]);
            for (a, b) in pieces(e.from, e.to) {
                p.segment(a, b, stroke);
            }
        }
        for n in t.nodes.iter().take_while(|n| n.step <= k) {
            for (a, _) in pieces(n.point, n.point) {
                p.disc(
                    a,
                    2.0,
                    TREE_COLORS[usize::from(n.tree.min(1))],
                    Stroke::NONE,
                );
            }
        }
        if let Some((_, q)) = last {
            for (a, _) in pieces(q, q) {
                p.disc(
                    a,
                    4.0,
                    Color32::TRANSPARENT,
                    Stroke::new(1.5, Color32::WHITE),
                );
            }
        }
        if let Some(points) = self.path() {
            let stroke = Stroke::new(3.0, PATH_COLOR);
            for w in points.windows(2) {
                for (a, b) in pieces(w[0], w[1]) {
                    p.segment(a, b, stroke);
                }
            }
        }
    }
}

/// The world point of configuration `q` (radians) in the C-space picture.
fn c_world(q: Point) -> Vec2 {
    cspace_view::c_world(RESOLUTION, q.0, q.1)
}

/// The shortest motion from `a` to `b` on the torus as C-space picture segments.
fn torus_pieces(a: Point, b: Point) -> Vec<(Vec2, Vec2)> {
    cspace_view::torus_pieces(RESOLUTION, a, b)
}
